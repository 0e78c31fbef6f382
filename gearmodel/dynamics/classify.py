"""Classification of a Poincaré (stroboscopic) sequence into a dynamical regime.

A sequence is period-n when it repeats after n samples, ``|P[k+n] - P[k]| <= tol`` for
every k (the smallest such n <= ``max_period``); otherwise it is chaotic when the maximal
Lyapunov exponent is above ``chaos_threshold`` and quasi-periodic when it is not (or
"aperiodic" when no exponent is given). A sequence containing NaN, or a trajectory whose
status is not "ok", is "diverged".
"""

from dataclasses import dataclass

import numpy as np

from .. import _validate as v

#: labels in the order used by plots and maps
REGIMES = ("period-1", "period-n", "quasi-periodic", "chaotic", "aperiodic", "diverged")


@dataclass(frozen=True)
class Regime:
    """label: "period-1", "period-n", "quasi-periodic", "chaotic", "aperiodic" or
    "diverged"; period: n for a periodic orbit (else 0); n_distinct: number of distinct
    points within the tolerance (capped at the number of samples)."""
    label: str
    period: int
    n_distinct: int

    def __str__(self):
        return f"period-{self.period}" if self.period > 0 else self.label


def count_distinct(points, tol):
    """Returns the number of points that differ from every earlier kept point by > tol
    (max-norm; greedy clustering)."""
    pts = np.asarray(points, dtype=np.float64)
    if pts.ndim == 1:
        pts = pts[:, None]
    # all pairwise max-norm distances at once (|a - b| == |b - a| exactly, so these are
    # the numbers a point-by-point comparison would compute); the greedy pass then only
    # indexes them (a diagram classifies ~1000 sequences each time it is loaded)
    close = np.max(np.abs(pts[:, None, :] - pts[None, :, :]), axis=2) <= tol
    kept = []
    for i in range(pts.shape[0]):
        if not close[i, kept].any():
            kept.append(i)
    return len(kept)


def classify(points, status="ok", lyapunov=None, rtol=1e-4, atol=1e-6, max_period=32,
             chaos_threshold=5e-3):
    """Returns the :class:`Regime` of a stroboscopic sequence ``points`` (n,) or (n, d).

    The tolerance is ``atol + rtol * (size of the attractor)`` in the max-norm, where the
    size is the largest peak-to-peak range over the coordinates.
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
    n = pts.shape[0]
    for per in range(1, min(max_period, n - 1) + 1):
        if np.max(np.abs(pts[per:] - pts[:-per])) <= tol:
            return Regime("period-1" if per == 1 else "period-n", per, per)
    nd = count_distinct(pts, tol)
    if lyapunov is None or not np.isfinite(lyapunov):
        return Regime("aperiodic", 0, nd)
    return Regime("chaotic" if lyapunov > chaos_threshold else "quasi-periodic", 0, nd)
