"""How the scorecard's verdicts depend on the rules' own thresholds: every claim judged
again under :class:`Rules` whose shares and chaos threshold are moved over a grid of
values (:func:`verdicts`), so a reader sees which verdicts are robust."""

import dataclasses
import itertools

from .inputs import Inputs
from .registry import judge_all
from .rules import BOOK

#: the thresholds moved: the share for "reproduced", the share for "qualitatively" (the
#: interval rule's share scaled with it, 0.25 at 0.4) and the exponent of chaos
GRID = dict(reproduced=(0.6, 0.7, 0.8), qualitative=(0.3, 0.4, 0.5),
            chaos=(1e-3, 2e-3, 5e-3))


class _Rethresholded:
    """An Inputs whose diagrams' regimes are relabelled with another chaos threshold
    (periodic orbits keep their labels; chaos and quasi-periodicity swap at it). Its
    torus check is the wrapped inputs': under rules with confirmed tori a frequency that
    turns quasi-periodic only at the new threshold was never checked, so it counts as
    "aperiodic (unresolved)"."""

    def __init__(self, inputs, chaos):
        self._inputs, self._chaos = inputs, chaos
        self.ref, self.quick = inputs.ref, getattr(inputs, "quick", False)
        self._relabelled = {}

    def diagram(self, case, kind="main"):
        # relabelled once per diagram: the judges of every share combination at this
        # threshold ask for the same diagrams again
        key = (case, kind)
        if key not in self._relabelled:
            d = self._inputs.diagram(case, kind)
            lam = None if d.curve is None else d.curve.lam
            self._relabelled[key] = dataclasses.replace(
                d, regimes=d.bif.regimes(lam, chaos_threshold=self._chaos))
        return self._relabelled[key]

    def __getattr__(self, name):            # compare_sections, spectra, structure
        return getattr(self._inputs, name)


def at(inputs, chaos):
    """Returns ``inputs`` with every diagram's regimes relabelled at the chaos threshold
    ``chaos``.

    Parameters
    ----------
    inputs : gearmodel.paper.claims.Inputs
        Or any object with its interface (:class:`gearmodel.paper.readings.ReadingInputs`).
    chaos : float
        The exponent above which a non-periodic orbit is chaotic, > 0.

    Returns
    -------
    object
        The same interface as ``inputs``.
    """
    return _Rethresholded(inputs, chaos)


def rules_at(reproduced, qualitative, chaos):
    """Returns the book's rules with the shares and chaos threshold of one combination of
    the grid, the interval rule's share scaled with ``qualitative`` as the book's is.

    Parameters
    ----------
    reproduced, qualitative : float
        The shares for "reproduced" and for "qualitatively".
    chaos : float
        The chaos threshold.

    Returns
    -------
    Rules
    """
    qi = BOOK.qualitative_interval * qualitative / BOOK.qualitative
    return BOOK.replace(reproduced=reproduced, qualitative=qualitative,
                        qualitative_interval=qi, chaos=chaos)


def verdicts(inputs=None, grid=None, quick=False, ids=None):
    """Returns every claim's verdict at every combination of thresholds of ``grid``.

    Parameters
    ----------
    inputs : gearmodel.paper.claims.Inputs, optional
        What the claims are judged on (default ``Inputs(quick)``: the book's).
    grid : dict, optional
        Values of "reproduced", "qualitative" and "chaos" (default :data:`GRID`).
    quick : bool, optional
        The book's reduced resolution, when ``inputs`` is None.
    ids : sequence of str, optional
        The claims judged (default all 22, in the registry's order).

    Returns
    -------
    list of (dict, list of gearmodel.paper.claims.Verdict)
        One entry per combination: the thresholds and the verdicts.
    """
    inputs = Inputs(quick) if inputs is None else inputs
    g = GRID if grid is None else grid
    relabelled = {chaos: at(inputs, chaos) for chaos in g["chaos"]}
    return [(dict(reproduced=rep, qualitative=qual, chaos=chaos),
             judge_all(relabelled[chaos], rules_at(rep, qual, chaos), ids))
            for rep, qual, chaos in itertools.product(g["reproduced"], g["qualitative"],
                                                      g["chaos"])]


def table(runs):
    """Returns per claim: its verdict at the book's thresholds and how many combinations
    of ``runs`` give each verdict, with "robust" when all give the same.

    Parameters
    ----------
    runs : list
        As :func:`verdicts` returns (it must contain the book's own thresholds).

    Returns
    -------
    list of tuple
        ``(id, verdict at the book's thresholds, "n x verdict, ...", "robust" or "depends
        on the thresholds")``, in the claims' order.
    """
    own = dict(reproduced=BOOK.reproduced, qualitative=BOOK.qualitative, chaos=BOOK.chaos)
    base = next(vs for th, vs in runs if th == own)
    rows = []
    for j, v in enumerate(base):
        counts = {}
        for _, vs in runs:
            counts[vs[j].verdict] = counts.get(vs[j].verdict, 0) + 1
        text = ", ".join(f"{n} x {k}" for k, n in sorted(counts.items(), key=lambda kv: -kv[1]))
        rows.append((v.id, v.verdict, text,
                     "robust" if len(counts) == 1 else "depends on the thresholds"))
    return rows
