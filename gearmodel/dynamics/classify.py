"""Classification of a Poincaré (stroboscopic) sequence into a dynamical regime.

A sequence is period-n when it repeats after n samples, ``|P[k+n] - P[k]| <= tol`` for
every k (the smallest such n <= ``max_period``); otherwise it is chaotic when the maximal
Lyapunov exponent is above ``chaos_threshold`` and quasi-periodic when it is not (or
"aperiodic" when no exponent is given). A sequence containing NaN, or a trajectory whose
status is not "ok", is "diverged".
"""

from dataclasses import dataclass

import numpy as np
from numba import njit

from . import checks as v

#: labels in the order used by plots and maps
REGIMES = ("period-1", "period-n", "quasi-periodic", "chaotic", "aperiodic", "diverged")


@dataclass(frozen=True)
class Regime:
    """A dynamical regime, as returned by :func:`classify`.

    Attributes
    ----------
    label : str
        "period-1", "period-n", "quasi-periodic", "chaotic", "aperiodic" or "diverged"
        (one of :data:`REGIMES`).
    period : int
        n for a periodic orbit, else 0.
    n_distinct : int
        Number of distinct points within the tolerance (capped at the number of samples).
    """
    label: str
    period: int
    n_distinct: int

    def __str__(self):
        return f"period-{self.period}" if self.period > 0 else self.label


@njit(cache=True, error_model="numpy")
def _first_period(pts, tol, max_period):
    """Returns the smallest n <= max_period with max |pts[k+n] - pts[k]| <= tol over every
    k and coordinate, or 0 (the exact comparisons numpy would make, without its per-call
    cost: a diagram classifies ~1000 sequences each time it is loaded)."""
    n, d = pts.shape
    for per in range(1, max_period + 1):
        ok = True
        for k in range(n - per):
            for j in range(d):
                if not abs(pts[k + per, j] - pts[k, j]) <= tol:
                    ok = False
                    break
            if not ok:
                break
        if ok:
            return per
    return 0


@njit(cache=True, error_model="numpy")
def _count_distinct(pts, tol):
    # greedy clustering in the max-norm: a point is kept if it is farther than tol from
    # every point kept before it
    n, d = pts.shape
    kept = np.empty(n, dtype=np.int64)
    m = 0
    for i in range(n):
        new = True
        for a in range(m):
            q = kept[a]
            close = True
            for j in range(d):
                # "not <=" so that a NaN difference counts as far, as max(...) <= tol does
                if not abs(pts[i, j] - pts[q, j]) <= tol:
                    close = False
                    break
            if close:
                new = False
                break
        if new:
            kept[m] = i
            m += 1
    return m


def count_distinct(points, tol):
    """Returns the number of points that differ from every earlier kept point by > ``tol``.

    Greedy clustering in the max-norm: a point is kept when it is farther than ``tol`` from
    every point kept before it. A NaN difference counts as far.

    Parameters
    ----------
    points : array_like, shape (n,) or (n, d)
        The points, in order (a 1-D array is one coordinate).
    tol : float
        Distance in the max-norm, in the units of ``points``, >= 0 (not checked).

    Returns
    -------
    int
        The number of kept points, between 0 and n.
    """
    pts = np.asarray(points, dtype=np.float64)
    if pts.ndim == 1:
        pts = pts[:, None]
    return int(_count_distinct(np.ascontiguousarray(pts), float(tol)))


def classify(points, status="ok", lyapunov=None, rtol=1e-4, atol=1e-6, max_period=32,
             chaos_threshold=5e-3):
    """Returns the :class:`Regime` of a stroboscopic sequence ``points`` (n,) or (n, d).

    The tolerance is ``atol + rtol * (size of the attractor)`` in the max-norm, where the
    size is the largest peak-to-peak range over the coordinates. The sequence is period-n for
    the smallest ``n <= max_period`` with ``|P[k+n] - P[k]| <= tol`` for every k; otherwise it
    is chaotic when ``lyapunov > chaos_threshold``, quasi-periodic when not, and "aperiodic"
    when no exponent is given. NaN in the points, or a status other than "ok", gives
    "diverged".

    Parameters
    ----------
    points : array_like, shape (n,) or (n, d)
        Stroboscopic samples in time order, ``n >= 2`` (a 1-D array is one coordinate).
    status : str, optional
        Status of the trajectory (default "ok"); any other value gives "diverged".
    lyapunov : float or None, optional
        Maximal Lyapunov exponent of the same trajectory (per unit time), separating chaos
        from quasi-periodicity; None (default) or NaN: "aperiodic".
    rtol : float, optional
        Tolerance relative to the attractor's size, >= 0 (default 1e-4).
    atol : float, optional
        Absolute tolerance in the units of ``points``, >= 0 (default 1e-6).
    max_period : int, optional
        Largest period tested, >= 1 (default 32; at most ``n - 1`` are tested).
    chaos_threshold : float, optional
        Exponent above which an aperiodic sequence is chaotic (default 5e-3).

    Returns
    -------
    Regime
        The label, the period (0 if not periodic) and the number of distinct points.

    Raises
    ------
    ValueError
        If ``points`` holds fewer than 2 samples or has more than 2 dimensions, or
        ``max_period < 1``.
    TypeError
        If ``max_period`` is not an integer.
    """
    pts = np.asarray(points, dtype=np.float64)
    if pts.ndim == 1:
        pts = pts[:, None]
    if pts.ndim != 2 or pts.shape[0] < 2:
        raise ValueError(f"points must hold at least 2 samples, got shape {np.shape(points)}")
    max_period = v.integer("max_period", max_period, 1)
    if status != "ok" or not np.all(np.isfinite(pts)):
        return Regime("diverged", 0, 0)
    size = float(np.max(np.ptp(pts, axis=0)))
    tol = atol + rtol * size
    pts = np.ascontiguousarray(pts)
    per = int(_first_period(pts, tol, min(max_period, pts.shape[0] - 1)))
    if per > 0:
        return Regime("period-1" if per == 1 else "period-n", per, per)
    nd = count_distinct(pts, tol)
    if lyapunov is None or not np.isfinite(lyapunov):
        return Regime("aperiodic", 0, nd)
    return Regime("chaotic" if lyapunov > chaos_threshold else "quasi-periodic", 0, nd)
