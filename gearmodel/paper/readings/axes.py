"""The axis a reading is judged on, by the axis rule its rules version goes with
(:data:`RULE_OF`), and where each reading's axis came from (its source).

- "grid cell" (rules V1, the committed file's): the reading's first period-4 grid point
  mapped onto 163.3; without one the named fallback
  :data:`gearmodel.paper.study.GRID_CELL_FALLBACK` (source "fallback").
- "located fold" (rules V2, the book's rule): the fold where the reading's own period-4
  orbit is born, by the book's locator (:func:`gearmodel.paper.axis.located`: the
  period-4 attractors of a basin picture at w_h* = 1.7, here 8 x 8, continued down to
  their fold; without one, its baseline diagram's first genuine period-4 cell), mapped
  onto 163.3 (source "located fold").
  Without such a fold the reading is judged at its most favourable scale of the book's
  plausible band (:func:`profile`, source "profiled"): never at a silent default.

The band (:class:`Profile`) is the book's, computed once for a search
(:func:`book_profile`): the scales of :func:`gearmodel.paper.claims.axis_band.grid`
across the hull of the scales that map the paper's named boundaries onto located events
of the baseline scenario, and the book's fitted scale (the tie-breaker).
"""

import functools
import math
from dataclasses import dataclass

import numpy as np

from .. import axis, claims, study
from ..claims import axis_band

GRID_CELL, FALLBACK = study.GRID_CELL, study.FALLBACK
LOCATED, PROFILED = "located fold", "profiled"
#: the axis rule of each rules version
RULE_OF = {claims.V1.version: GRID_CELL, claims.V2.version: LOCATED}
#: the sources of a reading's axis under each axis rule (the fitted one first)
SOURCES = {GRID_CELL: (GRID_CELL, FALLBACK), LOCATED: (LOCATED, PROFILED)}
#: the axis rules in words (what chapter 11 says each rule fits)
WORDS = {GRID_CELL: "its first period-4 grid point onto 163.3",
         LOCATED: "the located fold where its own period-4 orbit is born onto 163.3"}


@dataclass(frozen=True)
class Profile:
    """The scales a reading without a located fold is judged at (``scales``, sorted,
    each finite and > 0) and the book's fitted scale ``fitted`` (ties go to the scale
    nearest it)."""
    scales: tuple
    fitted: float

    def __post_init__(self):
        s = np.asarray(self.scales, dtype=float)
        if s.ndim != 1 or s.size == 0 or not np.all(np.isfinite(s)) or np.any(s <= 0):
            raise ValueError(f"scales must be a non-empty sequence of finite numbers > 0, "
                             f"got {self.scales!r}")
        if not (isinstance(self.fitted, (int, float)) and math.isfinite(self.fitted)
                and self.fitted > 0):
            raise ValueError(f"fitted must be a finite number > 0, got {self.fitted!r}")
        object.__setattr__(self, "scales", tuple(float(x) for x in np.sort(s)))
        object.__setattr__(self, "fitted", float(self.fitted))


@functools.lru_cache(maxsize=None)
def book_profile(n=axis_band.N_SCALES):
    """Returns the :class:`Profile` of the book: the scales of
    :func:`gearmodel.paper.claims.axis_band.grid` across the band of the book's fitted
    axis (the located fold of the baseline scenario, full resolution; results cache).

    Parameters
    ----------
    n : int
        Evenly spaced scales across the band, >= 2.

    Returns
    -------
    Profile

    Raises
    ------
    ValueError
        If the baseline scenario locates no period-4 fold (the band has no fitted scale).
    """
    fit = axis.located(study.case_params("baseline"), False)
    if not fit.found:
        raise ValueError("the baseline scenario locates no period-4 fold: the band of "
                         "profiled scales has no fitted scale")
    return Profile(tuple(axis_band.grid(axis_band.band(fit.value), n)), fit.value)


def profiled_fit(scale):
    """Returns the :class:`gearmodel.paper.axis.AxisFit` of a profiled axis: ``scale``
    with source "profiled" and no event.

    Parameters
    ----------
    scale : float
        The scale, finite and > 0.

    Returns
    -------
    gearmodel.paper.axis.AxisFit
    """
    if not (np.isfinite(scale) and scale > 0):
        raise ValueError(f"scale must be a finite number > 0, got {scale!r}")
    return axis.AxisFit(float(scale), PROFILED, float("nan"),
                        "most favourable scale of the band (no period-4 fold located)",
                        float("nan"))


def favour(verdicts):
    """Returns how favourable a set of verdicts is: (number reproduced, number reproduced
    qualitatively), compared lexicographically.

    Parameters
    ----------
    verdicts : iterable of str

    Returns
    -------
    (int, int)
    """
    v = list(verdicts)
    return sum(x == claims.R for x in v), sum(x == claims.Q for x in v)


def profile(inputs, ids, rules, prof):
    """Returns the most favourable scale of ``prof`` for ``inputs``: the claims ``ids``
    judged at every scale (the diagrams rescaled, :class:`axis_band.Rescaled`, each with
    a profiled :class:`~gearmodel.paper.axis.AxisFit`), the scale with the most claims
    reproduced, then the most reproduced qualitatively; ties to the scale nearest
    ``prof.fitted`` (then the smaller).

    Parameters
    ----------
    inputs : object
        The interface of :class:`gearmodel.paper.claims.Inputs` (``diagram``,
        ``torus_check``, ``ref``).
    ids : collection of str
        The claims judged.
    rules : Rules
    prof : Profile

    Returns
    -------
    float
    """
    best = None
    for s in prof.scales:
        r = axis_band.Rescaled(inputs, s)
        r.axis_fit = profiled_fit(s)
        key = favour(v.verdict for v in claims.judge_all(r, rules, ids))
        key = key + (-abs(s - prof.fitted),)
        if best is None or key > best[0]:
            best = (key, s)
    return float(best[1])


#: where a reading's axis came from, in words ({n}: the search's number of frequencies)
_SOURCE_WORDS = {
    "grid cell": "its first period-4 grid cell at {n} frequencies",
    "fallback": "the grid-cell rule's fallback: no period-4 grid cell at {n} frequencies",
    "located fold": "the located fold of its own period-4 orbit, continued from a period-4 "
                    "attractor of its basin picture or a period-4 cell of its diagram at "
                    "{n} frequencies",
    "profiled": "profiled: its most favourable scale of the band, no period-4 fold located "
                "from its basin picture or its diagram at {n} frequencies",
}


def default_axis_line(res, book_ref):
    """Returns the line comparing the default reading's axis in the search (with where it
    came from, read from the file) with the book's and, for a located fold, whether the
    two folds are one.

    Parameters
    ----------
    res : SearchResult
    book_ref : float
        The book's fitted scale (:func:`gearmodel.paper.study.omega_ref`).

    Returns
    -------
    str
    """
    src = str(res.axis_source[0])
    n = res.meta["grid"]["n_omega"]
    how = _SOURCE_WORDS.get(src, src or "unrecorded").format(n=n)
    line = (f"the default reading's omega_ref in the search ({how}): "
            f"{res.omega_ref[0]:.2f}; the book's, from the located fold of the period-4 "
            f"orbit: {book_ref:.4f}")
    if src != "located fold":
        return line
    search, book = axis.PAPER_VALUE / res.omega_ref[0], axis.PAPER_VALUE / book_ref
    if abs(search - book) <= 1e-4 * book:       # the folds are located to 1e-6
        return line + " (the same fold)"
    return (line + f". The two folds differ (w_h* = {search:.4f} in the search, {book:.4f} "
            f"in the book): on its coarser basin picture or from its {n}-frequency "
            f"diagram, the search reaches another fold than the one where the book's "
            f"period-4 orbit is born, so it judges the default reading on another axis "
            f"than the scorecard")
