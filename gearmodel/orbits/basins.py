"""Basins of attraction of the gear model (:func:`basins`): the attractor reached from
every state of a 2-D grid, labelled by the centroid of its section points."""

import math
from dataclasses import dataclass, field

import numpy as np

from .. import api
from .. import dynamics as dyn
from ..dynamics import checks as v
from ..model import ensemble
from ..model.gear import gear_rhs
from .forcing import _model, forcing_periods


@dataclass(frozen=True)
class Basins:
    """:func:`basins`' result: ``labels`` (n_v, n_u) int, the attractor reached from the
    initial state with x[components[0]] = u[c], x[components[1]] = v[r] (-1: diverged);
    ``attractors`` a tuple of dicts (label, period, point (10,) the last sample of its
    most settled member, centroid (10,), count, points (period, 10)); ``period`` (n_v, n_u) the section period of each end state (0: not
    periodic up to ``max_period``); ``omega``, ``u``, ``v``, ``components``,
    ``settings``."""
    omega: float
    u: np.ndarray = field(repr=False)
    v: np.ndarray = field(repr=False)
    components: tuple
    labels: np.ndarray = field(repr=False)
    period: np.ndarray = field(repr=False)
    attractors: tuple
    settings: dict = field(default_factory=dict)


def basins(p, omega, grid, components=(8, 9), x0=None, n_transient=600, n_points=None,
           h_max=0.05, tol=1e-2, period_tol=1e-3, max_period=32, engine="auto"):
    """Returns :class:`Basins`: the attractor reached from every initial state of a 2-D
    grid of two state components at ``omega``, the others fixed.

    Method: every grid state is integrated ``n_transient`` mesh periods (rounded up to a
    multiple of the forcing period Z) and ``n_points`` more are sampled, in parallel
    over the states: on the ensemble lanes (:mod:`gearmodel.model.ensemble`; every lane
    at the same omega, so all share one forcing table), or one row per state of
    :func:`gearmodel.dynamics.sweep_stroboscopic` (``engine``). Each end sequence gets
    its section period (the least q <= ``max_period`` with |x_{i+q} - x_i| <=
    ``period_tol`` on (delta, delta') over the samples; 0 if none). Sequences are
    labelled by their centroid in (delta, delta'), which settles long before the points
    do when the transient spirals in slowly (per-mesh-period multipliers of 0.99 near
    the Neimark-Sacker point): the most settled sequence left founds an attractor, and
    every sequence whose centroid lies within ``tol`` (max norm) of its centroid joins
    it; an attractor's period is the most frequent non-zero period of its members (0:
    none periodic within ``period_tol``: a torus, chaos, or a transient not yet settled;
    lengthen ``n_transient`` to tell them apart).

    Parameters
    ----------
    p : GearParams
        The unperturbed model.
    omega : float > 0
    grid : pair (u, v) of 1-D array_likes, the values of components[0] and
        components[1] (finite)
    components : pair of distinct ints in [0, 10) (default (8, 9): delta, delta')
    x0 : None or (10,) array_like, the other components (default the paper's state)
    n_transient : int >= 0 (default 600)
    n_points : None or int >= 1, samples per state (default 2 Z, at least 2 max_period)
    h_max : float > 0 (default 0.05)
    tol : float > 0, the clustering distance of centroids (default 1e-2)
    period_tol : float > 0, the period test's tolerance (default 1e-3)
    max_period : int >= 1 (default 32)
    engine : {"auto", "ensemble", "direct"}
        As for :func:`gearmodel.bifurcation` (default "auto": the ensemble lanes when the
        model allows them).

    Returns
    -------
    Basins
    """
    p = _model(p)
    omega = v.positive("omega", omega)
    try:
        gu, gv = grid
    except (TypeError, ValueError):
        raise ValueError("grid must be a pair (u, v) of 1-D arrays") from None
    gu = np.asarray(gu, dtype=np.float64).ravel()
    gv = np.asarray(gv, dtype=np.float64).ravel()
    if gu.size == 0 or gv.size == 0 or not (np.all(np.isfinite(gu))
                                            and np.all(np.isfinite(gv))):
        raise ValueError("grid must hold two non-empty, finite 1-D arrays")
    ci, cj = components
    if not (0 <= ci < 10 and 0 <= cj < 10 and ci != cj):
        raise ValueError(f"components must be two distinct indices in [0, 10), got "
                         f"{components!r}")
    tol = v.positive("tol", tol)
    period_tol = v.positive("period_tol", period_tol)
    max_period = v.integer("max_period", max_period, 1)
    Z = forcing_periods(p)
    n_tr = -(-v.integer("n_transient", n_transient, 0) // Z) * Z
    n_points = max(2 * Z, 2 * max_period) if n_points is None else \
        v.integer("n_points", n_points, 1)
    base = api.initial_state(x0)
    X = np.tile(base, (gv.size * gu.size, 1))
    U, V = np.meshgrid(gu, gv)
    X[:, ci] = U.ravel()
    X[:, cj] = V.ravel()
    T = 2.0 * math.pi / omega
    api.mesh_steps(omega, h_max)
    if api.uses_tabulated_lanes(p, engine):
        pts, codes, _ = ensemble.section(p, np.full(X.shape[0], omega), n_tr, n_points,
                                         h_max, X, p.bound)
        status = [dyn.STATUS_NAMES[int(c)] for c in codes]
    else:
        P = np.tile(p.pack(omega), (X.shape[0], 1))
        pts, status, _ = dyn.sweep_stroboscopic(gear_rhs, X, P, np.full(X.shape[0], T),
                                                n_tr, n_points, h_max, bound=p.bound)
    labels, period, attractors = _label(pts, status, tol, period_tol, max_period)
    settings = dict(n_transient=n_tr, n_points=n_points, h_max=float(h_max), tol=tol,
                    period_tol=period_tol, max_period=max_period, x0=base,
                    engine=engine)
    return Basins(omega, gu, gv, (ci, cj), labels.reshape(gv.size, gu.size),
                  period.reshape(gv.size, gu.size), tuple(attractors), settings)


def _label(pts, status, tol, period_tol, max_period):
    """Returns (labels, periods, attractors) of the sample sequences ``pts`` (n, m, 10)."""
    n, m, _ = pts.shape
    q = pts[:, :, 8:10]
    period = np.zeros(n, dtype=np.int64)
    for per in range(min(max_period, m - 1), 0, -1):
        ok = np.all(np.abs(q[:, per:] - q[:, :-per]) <= period_tol, axis=(1, 2))
        period[ok] = per
    labels = np.full(n, -1, dtype=np.int64)
    alive = np.array([s == "ok" for s in status]) & np.all(np.isfinite(q), axis=(1, 2))
    cen = np.where(alive[:, None], q.mean(axis=1) if m else 0.0, np.nan)      # (n, 2)
    spread = np.max(np.abs(q - cen[:, None, :]), axis=(1, 2))
    attractors = []
    todo = np.nonzero(alive)[0]
    while todo.size:
        # the most settled sequence left founds an attractor; every sequence whose
        # centroid lies within tol of its centroid joins it
        j = todo[np.argmin(spread[todo])]
        d = np.max(np.abs(cen[todo] - cen[j]), axis=1)
        mine = todo[d <= tol]
        lab = len(attractors)
        labels[mine] = lab
        pers = period[mine][period[mine] > 0]
        per = int(np.bincount(pers).argmax()) if pers.size else 0
        attractors.append(dict(label=lab, period=per, point=pts[j, -1].copy(),
                               centroid=pts[j].mean(axis=0), count=int(mine.size),
                               points=pts[j, -max(per, 1):].copy()))
        todo = np.setdiff1d(todo, mine, assume_unique=True)
    return labels, period, attractors
