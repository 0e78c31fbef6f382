"""The public analyses, cached: :func:`bifurcation` and :func:`lyapunov_curve` return
:func:`gearmodel.bifurcation` and :func:`gearmodel.lyapunov_curve` from the on-disk store
(:mod:`gearmodel.services.store`) when an identical computation is stored.

The store's functions (:func:`directory`, :func:`clear`, :func:`lookup`, :func:`store`,
:func:`code_version`) are re-exported here.
"""

import json

import numpy as np

from .. import api
from .store import clear, code_version, directory, lookup, store

__all__ = ["bifurcation", "clear", "code_version", "directory", "lookup", "lyapunov_curve",
           "store"]


def _cached(kind, p, omegas, settings, compute, arrays, rebuild):
    """Returns ``compute()``, or its stored copy when an identical ``kind`` computation
    (parameters, grid, settings, code version) is in the cache. ``arrays(result)`` gives
    the arrays to store, ``rebuild(stored)`` the result from them."""
    hit = lookup(kind, p, omegas, settings)
    if hit is not None:
        return rebuild(hit)
    result = compute()
    store(kind, p, omegas, settings, arrays(result))
    return result


def _settings(seed, x0, **kw):
    return dict(kw, seed=None if seed is None else int(seed),
                x0=None if x0 is None else [float(v) for v in x0])


def bifurcation(p, omegas, n_transient, n_points, *, h_max=0.05, seed=None, x0=None,
                engine="auto"):
    """Returns :func:`gearmodel.bifurcation` (same arguments), from the cache when stored.

    From the cache when an identical computation (parameters, grid, settings, code version)
    is stored; otherwise computed and stored. ``seed`` must be reproducible (not None) for a
    perturbed model to be cached.

    Parameters
    ----------
    p : GearParams
        The model.
    omegas : array_like, shape (n,)
        Mesh frequencies w_h* (dimensionless), strictly increasing and > 0.
    n_transient : int
        Mesh periods before the first sample, >= 0.
    n_points : int
        Samples per frequency, >= 1.
    h_max : float, optional
        Largest RK4 step in dimensionless time, ``0 < h_max <= 2 pi / max(omegas)``
        (default 0.05).
    seed : None or int, optional
        Root of the perturbations, child j of ``SeedSequence(seed)`` driving frequency j; an
        integer >= 0 to cache a perturbed model (None, the default: a perturbed model is
        computed every time, uncached). A ``SeedSequence`` cannot be keyed.
    x0 : array_like, shape (10,), optional
        Initial state in backlash units (default None: the paper's
        :data:`gearmodel.model.params.PAPER_X0`).
    engine : {"direct", "ensemble", "auto"}, optional
        The sweep engine (default "auto"); entries are keyed by the engine actually used
        (:func:`gearmodel.api.engine_used`), so "auto" shares them.

    Returns
    -------
    gearmodel.api.Bifurcation

    Raises
    ------
    TypeError, ValueError
        As :func:`gearmodel.bifurcation` (and :func:`gearmodel.services.store.lookup`).
    """
    def compute():
        return api.bifurcation(p, omegas, n_transient, n_points, h_max=h_max, seed=seed,
                               x0=x0, engine=engine)

    if p.perturbed and seed is None:
        return compute()
    return _cached(
        "bifurcation", p, omegas,
        _settings(seed, x0, n_transient=int(n_transient), n_points=int(n_points),
                  h_max=float(h_max), engine=api.engine_used(p, engine)),
        compute,
        lambda b: dict(omega=b.omega, points=b.points, status=np.array(b.status), h=b.h,
                       settings=np.array(json.dumps(b.settings))),
        lambda z: api.Bifurcation(z["omega"], z["points"], list(z["status"]), z["h"],
                                  p.to_dict(), json.loads(str(z["settings"]))))


def lyapunov_curve(p, omegas, n_transient=2000, n_periods=2000, *, h_max=0.05, seed=None,
                   x0=None, renorm_periods=1, d0=1e-8, engine="auto"):
    """Returns :func:`gearmodel.lyapunov_curve` (same arguments), cached as :func:`bifurcation`.

    Parameters
    ----------
    p : GearParams
        The model.
    omegas : array_like, shape (n,)
        Mesh frequencies w_h* (dimensionless), strictly increasing and > 0.
    n_transient : int, optional
        Mesh periods before the companion starts, >= 0 (default 2000).
    n_periods : int, optional
        Mesh periods averaged over, >= 1 (default 2000).
    h_max : float, optional
        Largest RK4 step in dimensionless time, ``0 < h_max <= 2 pi / max(omegas)``
        (default 0.05).
    seed : None or int, optional
        Root of the perturbations, child j of ``SeedSequence(seed)`` driving frequency j; an
        integer >= 0 to cache a perturbed model (None, the default: a perturbed model is
        computed every time, uncached). A ``SeedSequence`` cannot be keyed.
    x0 : array_like, shape (10,), optional
        Initial state in backlash units (default None: the paper's
        :data:`gearmodel.model.params.PAPER_X0`).
    renorm_periods : int, optional
        Mesh periods between renormalisations, >= 1 (default 1; the ensemble needs 1).
    d0 : float, optional
        Initial separation of Benettin's companion, > 0 (default 1e-8).
    engine : {"direct", "ensemble", "auto"}, optional
        The sweep engine (default "auto"); entries are keyed by the engine actually used
        (:func:`gearmodel.api.engine_used`), so "auto" shares them.

    Returns
    -------
    gearmodel.api.LyapunovCurve

    Raises
    ------
    TypeError, ValueError
        As :func:`gearmodel.lyapunov_curve` (and :func:`gearmodel.services.store.lookup`).
    """
    def compute():
        return api.lyapunov_curve(p, omegas, n_transient, n_periods, h_max=h_max, seed=seed,
                                  x0=x0, renorm_periods=renorm_periods, d0=d0,
                                  engine=engine)

    if p.perturbed and seed is None:
        return compute()
    return _cached(
        "lyapunov_curve", p, omegas,
        _settings(seed, x0, n_transient=int(n_transient), n_periods=int(n_periods),
                  h_max=float(h_max), renorm_periods=int(renorm_periods), d0=float(d0),
                  engine=api.engine_used(p, engine, renorm_periods)),
        compute,
        lambda c: dict(omega=c.omega, lam=c.lam, status=np.array(c.status),
                       settings=np.array(json.dumps(c.settings))),
        lambda z: api.LyapunovCurve(z["omega"], z["lam"], list(z["status"]), p.to_dict(),
                                    json.loads(str(z["settings"]))))
