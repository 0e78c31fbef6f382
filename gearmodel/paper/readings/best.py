"""The best readings of a search, recomputed: which readings chapter 11 picks (the
default, the best over every searched claim, the best on section 3.1) and their diagrams
and verdicts computed again from their values in the file, through the results cache."""

from dataclasses import dataclass

from .. import claims
from .reading import AXIS_FALLBACK, RULES, CachedReadingInputs, ReadingInputs, Score, score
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
    but the default scored on the sections it was judged on, under the rules and the
    axis fallback the file records (files that record none: the search's own,
    :data:`RULES` and :data:`AXIS_FALLBACK`), then the default's diagrams (their sweeps
    read from the results cache when this code computed them before).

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
    rules = claims.rules_of(res.rules_version or RULES.version)
    fb = res.meta.get("axis_fallback", AXIS_FALLBACK)
    done = {}
    for i in indices[1:]:
        secs = ("3.1", "3.2", "3.3") if res.held()[i] >= 0 else ("3.1",)
        inp = CachedReadingInputs(res.readings[i], fallback=fb)
        done[i] = Recomputed(i, inp, score(res.readings[i], secs, inputs=inp, rules=rules))
    done[0] = Recomputed(0, CachedReadingInputs(res.readings[0], fallback=fb))
    return tuple(done[i] for i in indices)
