"""The axis as an uncertainty: every claim judged at every scale of a plausible band of
the paper's axis, ``w = omega_ref * w_h*``.

The band (:func:`band`): every scale that maps one of the paper's named section-3.1
boundaries onto a located event of the baseline scenario's branches of the same nature
(:data:`PAIRS`, each with its reason); the band is their hull, the pair scales are marked.
The diagrams are in w_h*, so judging at another scale only moves their paper axis: the
claims are judged again on inputs that share the diagrams and change ``ref``
(:class:`Rescaled`). R1 and R2 simulate at paper frequencies (w_h* = w / omega_ref): they
are judged at the pair scales only (:data:`AT_PAIRS`), which the rows say.

:func:`verdicts` returns per claim an :class:`AxisVerdict` (its verdict at the fitted
scale, the most favourable in the band and where, and whether it is "not reproduced" at
every scale judged); :func:`never` lists the claims not reproduced under any axis in the
band and :func:`summary` says it in words.
"""

import dataclasses
from dataclasses import dataclass

import numpy as np

from .. import scenario, study
from ..axis import scenario_branches
from .inputs import Inputs
from .registry import CLAIMS, judge_all
from .rules import BOOK, N, Q, R, U

#: the claims that simulate at paper frequencies: judged at the pair scales only
AT_PAIRS = ("R1", "R2")
#: most favourable first: a claim's best verdict in the band is the first it reaches
FAVOUR = (R, Q, U, N)
#: the number of evenly spaced scales across the band (the pair scales are added)
N_SCALES = 25


@dataclass(frozen=True)
class Pair:
    """A named boundary of the paper's section 3.1 (``paper``, on its axis) paired with a
    located event of the baseline scenario: its ``kind``, the period ``k`` of its branch
    and which of them (``nth`` in order of frequency, -1 the last); ``reason`` why they are
    of one nature."""
    paper: float
    kind: str
    k: int
    nth: int
    reason: str


#: the pairings of the paper's boundaries with located events
PAIRS = (
    Pair(163.3, "fold", 4, 0, "one periodic point becomes four: the period-4 orbit is born "
         "(the fitted axis)"),
    Pair(186.5, "period-doubling", 4, 0, "the four points end and their number changes: the "
         "period-4 orbit loses stability by a period doubling"),
    Pair(213.0, "neimark-sacker", 1, 0, "periodic motion gives way to chaos: the period-1 "
         "orbit loses stability to a torus, the model's road out of periodic motion"),
    Pair(240.0, "neimark-sacker", 1, -1, "chaos ends in a limit cycle: the period-1 orbit "
         "regains stability at the second Neimark–Sacker point"),
)
#: the paper's boundaries left unpaired, and why
UNPAIRED = {
    190.0: "no located event: the scenario continues no period-9 orbit",
    264.7: "no located event: divergence is not an event of a continued branch (no "
           "multiplier crossing marks it)",
}


@dataclass(frozen=True)
class Band:
    """:func:`band`'s result: ``pairs`` (tuple of (Pair, event row, scale); the row as
    :func:`gearmodel.paper.scenario.transition_rows` gives it), the hull ``lo``, ``hi``
    of the pair scales, the ``fitted`` scale and what it is fitted to, ``fit`` (a
    :class:`gearmodel.paper.axis.AxisFit`, or None)."""
    pairs: tuple
    lo: float
    hi: float
    fitted: float
    fit: object = None

    @property
    def scales(self):
        """Returns the pair scales, in the order of :data:`PAIRS`.

        Returns
        -------
        tuple of float
        """
        return tuple(s for _, _, s in self.pairs)


@dataclass(frozen=True)
class AxisVerdict:
    """One claim against the axis: ``fitted`` (its verdict at the fitted scale),
    ``best`` (the most favourable verdict of :data:`FAVOUR` in the band), ``best_at``
    (the scale giving it, the nearest to the fitted one), ``never`` ("not reproduced" at
    every scale judged), ``n_axes`` (scales judged), ``scales`` (every scale of the band's
    grid) and ``row`` (the verdict at each, "" where not judged)."""
    fitted: str
    best: str
    best_at: float
    never: bool
    n_axes: int
    scales: tuple = ()
    row: tuple = ()

    @property
    def holds(self):
        """Returns (at the fitted scale, at some scale, at every scale judged) whether the
        claim is reproduced or reproduced qualitatively.

        Returns
        -------
        (bool, bool, bool)
        """
        ok = [v in (R, Q) for v in self.row if v]
        return self.fitted in (R, Q), any(ok), bool(ok) and all(ok)


def _branches(quick):
    # the scenario's period-1 branch (as scenario.compute continues it) and its extra
    # branches, from the results cache, without the scenario's sweeps
    from ...services import cache
    p = study.case_params("baseline")
    return (cache.continuation(p, 1.0, 3.1),) + scenario_branches(p, scenario.settings(quick))


def band(fitted, branches=None, quick=False):
    """Returns the :class:`Band`: each pair of :data:`PAIRS` whose event the branches
    have, with the scale mapping the event onto the paper's boundary, and their hull.

    Parameters
    ----------
    fitted : float
        The fitted scale (:attr:`gearmodel.paper.axis.AxisFit.value`).
    branches : sequence of OrbitBranch, optional
        The period-1 branch first, then the extra ones (default the baseline scenario's).
    quick : bool
        The scenario's reduced resolution (for the default branches).

    Returns
    -------
    Band
    """
    brs = _branches(quick) if branches is None else tuple(branches)
    rows = scenario.transition_rows(brs, 1.0)
    pairs = []
    for pr in PAIRS:
        ev = scenario.of_kind(rows, pr.kind, pr.k)
        # "the last" (nth = -1) is a second event: with one event it is the first one's
        if (pr.nth >= 0 and pr.nth < len(ev)) or (pr.nth == -1 and len(ev) > 1):
            r = ev[pr.nth]
            pairs.append((pr, r, pr.paper / r["omega"]))
    sc = [s for _, _, s in pairs] + ([fitted] if np.isfinite(fitted) else [])
    if not sc:
        return Band((), float("nan"), float("nan"), float(fitted))
    return Band(tuple(pairs), float(min(sc)), float(max(sc)), float(fitted))


def grid(b, n=N_SCALES):
    """Returns the scales the claims are judged at: ``n`` evenly spaced across the band,
    the pair scales and the fitted one, sorted.

    Parameters
    ----------
    b : Band
    n : int
        Evenly spaced scales, >= 2.

    Returns
    -------
    numpy.ndarray
    """
    if isinstance(n, bool) or not isinstance(n, int) or n < 2:
        raise ValueError(f"n must be an integer >= 2, got {n!r}")
    extra = list(b.scales) + ([b.fitted] if np.isfinite(b.fitted) else [])
    if not np.isfinite(b.lo):
        return np.array(sorted(set(extra)))
    s = np.concatenate([np.linspace(b.lo, b.hi, n), extra])
    s = np.sort(s)
    # scales equal to rounding are one scale (a pair scale is the fitted one)
    keep = np.concatenate(([True], ~np.array([_same(a, b) for a, b in zip(s[1:], s[:-1])],
                                             dtype=bool)))
    return s[keep]


class Rescaled:
    """What the claims are judged on at another axis scale: the diagrams of ``inputs``
    (shared) with their ``omega_ref`` set to ``ref``; R1's and R2's measurements at that
    scale (computed, once per scale); everything else from ``inputs``.

    Parameters
    ----------
    inputs : Inputs
        Or any object with its interface.
    ref : float
        The axis scale, > 0.
    """

    _measured = {}

    def __init__(self, inputs, ref):
        if not (np.isfinite(ref) and ref > 0):
            raise ValueError(f"ref must be a finite number > 0, got {ref!r}")
        self._inputs, self.ref = inputs, float(ref)
        self.quick = getattr(inputs, "quick", False)
        self._diagrams = {}

    def diagram(self, case, kind="main"):
        """Returns the diagram of ``inputs`` with ``omega_ref`` set to this scale.

        Parameters
        ----------
        case : str
        kind : str

        Returns
        -------
        gearmodel.paper.study.Diagram
        """
        key = (case, kind)
        if key not in self._diagrams:
            self._diagrams[key] = dataclasses.replace(self._inputs.diagram(case, kind),
                                                      omega_ref=self.ref)
        return self._diagrams[key]

    def _at(self, name, compute):
        if _same(self.ref, getattr(self._inputs, "ref", float("nan"))):
            return getattr(self._inputs, name)()
        key = (name, self.quick, self.ref)
        if key not in Rescaled._measured:
            Rescaled._measured[key] = compute()
        return Rescaled._measured[key]

    def compare_sections(self):
        """Returns :func:`gearmodel.paper.perturbation.compare_sections` at this scale.

        Returns
        -------
        list of dict
        """
        from .. import perturbation as ps
        return self._at("compare_sections", lambda: ps.compare_sections(self.quick, self.ref))

    def spectra(self):
        """Returns :func:`gearmodel.paper.perturbation.spectra` at this scale.

        Returns
        -------
        dict
        """
        from .. import perturbation as ps
        return self._at("spectra", lambda: ps.spectra(self.quick, self.ref))

    def __getattr__(self, name):            # structure, axis_fit, torus_check, ...
        return getattr(self._inputs, name)


def _same(a, b):
    # one scale to rounding (a pair scale and the fitted one are computed apart)
    return bool(abs(a - b) <= 1e-9 * abs(a))


def _best(row, scales, fitted):
    judged = [(v, s) for v, s in zip(row, scales) if v]
    for v in FAVOUR:
        at = [s for w, s in judged if w == v]
        if at:
            return v, float(min(at, key=lambda s: abs(s - fitted)))
    return "", float("nan")


def verdicts(inputs=None, quick=False, rules=BOOK, n=N_SCALES, b=None, ids=None):
    """Returns per claim its :class:`AxisVerdict`: judged at every scale of
    :func:`grid` (R1, R2: at the pair scales and the fitted one only).

    Parameters
    ----------
    inputs : Inputs, optional
        What the claims are judged on at the fitted scale (default ``Inputs(quick)``).
    quick : bool
        The book's reduced resolution (for the default inputs and band).
    rules : Rules
        The rules (default the book's).
    n : int
        Evenly spaced scales across the band (:func:`grid`).
    b : Band, optional
        Default :func:`band` of the inputs' fitted scale.
    ids : collection of str, optional
        The claims (default all).

    Returns
    -------
    dict
        Claim id -> :class:`AxisVerdict`, in the registry's order.
    """
    inputs = Inputs(quick) if inputs is None else inputs
    b = band(inputs.ref, quick=quick) if b is None else b
    scales = grid(b, n)
    ids = [c for c in CLAIMS if ids is None or c in ids]
    pair_scales = set(b.scales) | {b.fitted}
    rows = {c: [] for c in ids}
    for s in scales:
        at_pair = any(_same(s, t) for t in pair_scales)
        judged = [c for c in ids if at_pair or c not in AT_PAIRS]
        res = {v.id: v.verdict for v in judge_all(
            inputs if _same(s, inputs.ref) else Rescaled(inputs, s), rules, judged)}
        for c in ids:
            rows[c].append(res.get(c, ""))
    out = {}
    fi = int(np.argmin(np.abs(scales - b.fitted))) if np.isfinite(b.fitted) else None
    for c in ids:
        row = tuple(rows[c])
        best, best_at = _best(row, scales, b.fitted)
        judged = [v for v in row if v]
        out[c] = AxisVerdict(row[fi] if fi is not None else "", best, best_at,
                             bool(judged) and all(v == N for v in judged), len(judged),
                             tuple(float(s) for s in scales), row)
    return out


def never(av):
    """Returns the claims "not reproduced" at every scale of the band.

    Parameters
    ----------
    av : dict
        From :func:`verdicts`.

    Returns
    -------
    list of str
    """
    return [c for c, a in av.items() if a.never]


def summary(av, b):
    """Returns the sentence on the verdicts against the axis, from the facts of ``av``:
    which claims hold (reproduced or qualitatively) at every scale of the band, which at
    the fitted scale but not at every scale, which only away from the fitted scale, and
    which are not reproduced under any axis in the band.

    Parameters
    ----------
    av : dict
        From :func:`verdicts`.
    b : Band
        Its ``fit``, when given, is said first (:meth:`gearmodel.paper.axis.AxisFit.text`).

    Returns
    -------
    str
    """
    def names(ids):
        return ", ".join(ids) if ids else "none"

    every = [c for c, a in av.items() if a.holds[2]]
    fitted_only = [c for c, a in av.items() if a.holds[0] and not a.holds[2]]
    away = [c for c, a in av.items() if a.holds[1] and not a.holds[0]]
    nev = never(av)
    n_pairs = [c for c, a in av.items() if c in AT_PAIRS]
    fit = b.fit.text() if b.fit is not None else ""
    parts = [fit[0].upper() + fit[1:] + "."] if fit else []
    parts += [f"Across the band of axis scales {b.lo:.2f}–{b.hi:.2f} (the fitted "
             f"{b.fitted:.2f} and {len(b.pairs)} pair scales marked), the claims that hold "
             f"at every scale: {names(every)}; that hold at the fitted scale but not at "
             f"every scale: {names(fitted_only)}; that hold only at another scale of the "
             f"band: {names(away)} (each at the scales the figure shows)."]
    if nev:
        parts.append(f"Not reproduced under any axis in the band: {names(nev)}.")
    else:
        parts.append("Every claim holds, or is not checkable, at some scale of the band.")
    if n_pairs:
        parts.append(f"{names(n_pairs)} simulate at the paper's frequencies and are judged "
                     f"at the {len(set(b.scales) | {b.fitted})} pair scales only.")
    return " ".join(parts)


def figure_data(av, b):
    """Returns the arguments of :func:`gearmodel.viz.axis_band.axis_band`: ids, scales,
    rows, the fitted scale and the labelled pair scales.

    Parameters
    ----------
    av : dict
        From :func:`verdicts`.
    b : Band

    Returns
    -------
    tuple
    """
    ids = list(av)
    scales = next(iter(av.values())).scales if av else ()
    # the events by their labels in the scenario chapter's table of transitions
    pairs = [(s, f"{pr.paper:g} ↔ {r['label']}" + (" (fitted)" if _same(s, b.fitted) else ""))
             for pr, r, s in b.pairs]
    return ids, list(scales), [list(av[c].row) for c in ids], b.fitted, pairs


def evaluate(quick=False, n=N_SCALES, inputs=None):
    """Returns ``(verdicts, band)`` of the book's claims against the axis: the band of
    the book's inputs' fitted scale and :func:`verdicts` across it.

    Parameters
    ----------
    quick : bool
        The book's reduced resolution.
    n : int
        Evenly spaced scales across the band.
    inputs : Inputs, optional
        The inputs the scorecard judged (their diagrams and section-3.4 results are
        reused); default ``Inputs(quick)``.

    Returns
    -------
    (dict, Band)
    """
    inputs = Inputs(quick) if inputs is None else inputs
    b = dataclasses.replace(band(inputs.ref, quick=quick), fit=inputs.axis_fit)
    return verdicts(inputs, quick, n=n, b=b), b


def figure(av, b):
    """Returns the figure of the verdicts against the axis
    (:func:`gearmodel.viz.axis_band.axis_band` of :func:`figure_data`).

    Parameters
    ----------
    av : dict
        From :func:`verdicts`.
    b : Band

    Returns
    -------
    matplotlib.figure.Figure
    """
    from ...viz.axis_band import axis_band
    return axis_band(*figure_data(av, b))


#: the event kinds in the caption's words
_WORDS = {"period-doubling": "period doubling", "neimark-sacker": "Neimark–Sacker point"}


def caption(av, b):
    """Returns the caption of :func:`figure`, from the band and the verdicts.

    Parameters
    ----------
    av : dict
        From :func:`verdicts`.
    b : Band

    Returns
    -------
    str
    """
    n = len(next(iter(av.values())).scales) if av else 0
    pairs = "; ".join(f"{pr.paper:g} onto {r['label']}, the "
                      f"{_WORDS.get(r['kind'], r['kind'])} of the period-{r['k']} branch at "
                      f"$\\omega_h^*$ = {r['omega']:.4f} ({s:.2f})" for pr, r, s in b.pairs)
    unpaired = "; ".join(f"{w:g}: {why}" for w, why in UNPAIRED.items())
    at_pairs = [c for c in av if c in AT_PAIRS]
    text = (f"Every claim (one row each) judged at {n} scales $\\omega_{{ref}}$ of the "
            f"paper's axis $\\omega = \\omega_{{ref}}\\,\\omega_h^*$ across the band "
            f"{b.lo:.2f}–{b.hi:.2f}, the hull of the scales that map one of the paper's "
            f"section-3.1 boundaries onto a located event of the same nature (dashed: "
            f"{pairs}); the solid line is the fitted scale {b.fitted:.2f}. Each cell is "
            f"coloured by the claim's verdict at that scale (✔ reproduced, ≈ reproduced "
            f"qualitatively, ✘ not reproduced). Unpaired boundaries: {unpaired}.")
    if at_pairs:
        text += (f" {', '.join(at_pairs)} simulate at the paper's frequencies and are "
                 f"judged at the pair scales only (white elsewhere).")
    return text
