"""The best readings of a search, recomputed: which readings chapter 11 picks (the
default, the best over every searched claim, the best on section 3.1) and their diagrams
and verdicts computed again from their values in the file, through the results cache."""

from dataclasses import dataclass

from . import axes
from .reading import AXIS_FALLBACK, CachedReadingInputs, ReadingInputs, Score
from .report import rank
from .result import SECTIONS


def picks(res):
    """Returns the readings chapter 11 recomputes: the default reading, then the best
    reading over every searched claim and the best on section 3.1 (each once, and only
    when it is not the default).

    Parameters
    ----------
    res : gearmodel.paper.readings.result.SearchResult

    Returns
    -------
    list of int
        Reading indices, 0 (the default) first.
    """
    best = int(rank(res)[0])
    best31 = int(rank(res, SECTIONS["3.1"])[0])
    return [0] + [i for i in dict.fromkeys((best, best31)) if i != 0]


@dataclass(frozen=True)
class Recomputed:
    """One picked reading recomputed: its index in the result, its diagrams on its own
    axis (``inputs``) and, for a reading other than the default, its verdicts
    (``score``, None for the default, whose diagrams only are drawn)."""
    index: int
    inputs: ReadingInputs
    score: Score = None


def recompute(res, indices):
    """Returns the picked readings recomputed from their values in ``res``: every one
    but the default scored on the sections it was judged on, under the rules, the axis
    rule and the profiled scales or fallback the file records
    (:func:`gearmodel.paper.readings.runner.rescore`), then the default's diagrams on its
    axis by the file's rule (their sweeps read from the results cache when this code
    computed them before).

    Parameters
    ----------
    res : gearmodel.paper.readings.result.SearchResult
    indices : sequence of int
        Reading indices, the default (0) first, as :func:`picks` returns them.

    Returns
    -------
    tuple of Recomputed
        In the order of ``indices``.
    """
    from .runner import judged_as, rescore
    done = {}
    for i in indices[1:]:
        sc, inp = rescore(res, i, cached=True)
        done[i] = Recomputed(i, inp, sc)
    _, rule, _, grid, tpass = judged_as(res)
    inp = CachedReadingInputs(res.readings[0], grid, tpass,
                              fallback=res.meta.get("axis_fallback", AXIS_FALLBACK),
                              axis_rule=rule)
    if inp.axis_source == "none":
        # the default's diagrams are drawn, not judged again: on the file's profiled axis
        inp.set_axis(axes.profiled_fit(float(res.omega_ref[0])))
    done[0] = Recomputed(0, inp)
    return tuple(done[i] for i in indices)
