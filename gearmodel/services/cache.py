"""The public analyses, cached: :func:`bifurcation`, :func:`lyapunov_curve` and
:func:`bifurcation_and_lyapunov` return :func:`gearmodel.bifurcation`,
:func:`gearmodel.lyapunov_curve` and :func:`gearmodel.bifurcation_and_lyapunov` from the
on-disk store (:mod:`gearmodel.services.store`) when an identical computation is
stored; so do :func:`periodic_orbit`, :func:`continuation`, :func:`rotation_number`,
:func:`rotation_numbers`, :func:`basins` and :func:`sweep_carried` for those of
:mod:`gearmodel.orbits`.

Each cached function takes the arguments of the function it wraps, with the same names,
defaults and order (tests/services/test_cache.py compares the signatures). The store's
functions (:func:`directory`, :func:`clear`, :func:`lookup`, :func:`store`,
:func:`code_version`) are re-exported here. The module passes 500 lines because its nine
wrappers share one keying and one packing of results, which a split would expose.
"""

import dataclasses
import inspect
import json

import numpy as np

from .. import api
from ..dynamics import ContinuationSettings
from ..model.params import PAPER_X0
from .. import orbits as _orbit_module
from .store import clear, code_version, directory, files_version, lookup, store

__all__ = ["basins", "bifurcation", "bifurcation_and_lyapunov", "clear", "code_version",
           "continuation", "directory", "files_version", "lookup", "lyapunov_curve",
           "periodic_orbit", "rotation_number", "rotation_numbers", "store",
           "sweep_carried"]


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
    return _cached("bifurcation", p, omegas,
                   _bif_key(p, n_transient, n_points, h_max, seed, x0, engine), compute,
                   _bif_arrays, lambda z: _bif_rebuild(p, z))


def _bif_key(p, n_transient, n_points, h_max, seed, x0, engine):
    return _settings(seed, x0, n_transient=int(n_transient), n_points=int(n_points),
                     h_max=float(h_max), engine=api.engine_used(p, engine))


def _bif_arrays(b):
    return dict(omega=b.omega, points=b.points, status=np.array(b.status), h=b.h,
                settings=np.array(json.dumps(b.settings)))


def _bif_rebuild(p, z):
    return api.Bifurcation(z["omega"], z["points"], list(z["status"]), z["h"], p.to_dict(),
                           json.loads(str(z["settings"])))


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
    return _cached("lyapunov_curve", p, omegas,
                   _curve_key(p, n_transient, n_periods, h_max, seed, x0, renorm_periods,
                              d0, engine),
                   compute, _curve_arrays, lambda z: _curve_rebuild(p, z))


def _curve_key(p, n_transient, n_periods, h_max, seed, x0, renorm_periods, d0, engine):
    return _settings(seed, x0, n_transient=int(n_transient), n_periods=int(n_periods),
                     h_max=float(h_max), renorm_periods=int(renorm_periods), d0=float(d0),
                     engine=api.engine_used(p, engine, renorm_periods))


def _curve_arrays(c):
    return dict(omega=c.omega, lam=c.lam, status=np.array(c.status),
                settings=np.array(json.dumps(c.settings)),
                err=np.full(c.lam.shape, np.nan) if c.err is None else c.err)


def _curve_rebuild(p, z):
    return api.LyapunovCurve(z["omega"], z["lam"], list(z["status"]), p.to_dict(),
                             json.loads(str(z["settings"])), z["err"])


def bifurcation_and_lyapunov(p, omegas, n_transient, n_points, lyap_transient=2000,
                             lyap_periods=2000, *, h_max=0.05, seed=None, x0=None,
                             renorm_periods=1, d0=1e-8, engine="auto"):
    """Returns :func:`gearmodel.bifurcation_and_lyapunov` (same arguments): the pair
    :func:`bifurcation`, :func:`lyapunov_curve`, stored under their own entries.

    When neither is stored both come from one run of the lanes (the function's shared
    fiducial trajectory); when one is, only the other is computed. Either way a later
    :func:`bifurcation` or :func:`lyapunov_curve` of the same arguments is a hit.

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
    lyap_transient : int, optional
        Mesh periods before the companion starts, >= 0 (default 2000).
    lyap_periods : int, optional
        Mesh periods the exponent averages over, >= 1 (default 2000).
    h_max : float, optional
        Largest RK4 step in dimensionless time (default 0.05).
    seed : None or int, optional
        Root of the perturbations, as for :func:`bifurcation` (None: a perturbed model is
        computed every time, uncached).
    x0 : array_like, shape (10,), optional
        Initial state in backlash units (default None: the paper's).
    renorm_periods : int, optional
        Mesh periods between renormalisations, >= 1 (default 1).
    d0 : float, optional
        Initial separation of Benettin's companion, > 0 (default 1e-8).
    engine : {"direct", "ensemble", "auto"}, optional
        The sweep engine (default "auto"); entries keyed by the engine used.

    Returns
    -------
    gearmodel.api.Bifurcation
    gearmodel.api.LyapunovCurve

    Raises
    ------
    TypeError, ValueError
        As :func:`gearmodel.bifurcation_and_lyapunov` (and
        :func:`gearmodel.services.store.lookup`).
    """
    both = dict(h_max=h_max, seed=seed, x0=x0, engine=engine)
    one = dict(both, renorm_periods=renorm_periods, d0=d0)
    if p.perturbed and seed is None:
        return api.bifurcation_and_lyapunov(p, omegas, n_transient, n_points, lyap_transient,
                                            lyap_periods, **one)
    kb = _bif_key(p, n_transient, n_points, h_max, seed, x0, engine)
    kc = _curve_key(p, lyap_transient, lyap_periods, h_max, seed, x0, renorm_periods, d0,
                    engine)
    hb, hc = lookup("bifurcation", p, omegas, kb), lookup("lyapunov_curve", p, omegas, kc)
    if hb is not None or hc is not None:
        # one is stored: the other alone (its own cached function stores it)
        bif = _bif_rebuild(p, hb) if hb is not None else \
            bifurcation(p, omegas, n_transient, n_points, **both)
        curve = _curve_rebuild(p, hc) if hc is not None else \
            lyapunov_curve(p, omegas, lyap_transient, lyap_periods, **one)
        return bif, curve
    bif, curve = api.bifurcation_and_lyapunov(p, omegas, n_transient, n_points,
                                              lyap_transient, lyap_periods, **one)
    store("bifurcation", p, omegas, kb, _bif_arrays(bif))
    store("lyapunov_curve", p, omegas, kc, _curve_arrays(curve))
    return bif, curve


# --------------------------------------------------------------------------------------
# periodic orbits, branches, rotation numbers, basins, carried sweeps (gearmodel.orbits)
#
# These results are dataclasses of arrays and JSON-able scalars. Each is stored as its
# arrays plus one JSON string ("meta") holding the scalars, the nesting (a Rotation's
# Orbit, a branch's events, the basins' attractors) and which fields were None, so that
# a stored result rebuilds field for field (floats round-trip exactly through JSON).
# Their key adds the hash of the gearmodel/orbits/ package (:data:`ORBIT_SOURCES`) to the
# code version, so editing the orbit code recomputes them without invalidating the other
# entries (orbits/ is not in :data:`gearmodel.services.store.COMPUTATIONAL`).

#: the source files, besides the store's code version, that orbit results are keyed by:
#: every module of gearmodel/orbits/ (tests/services/test_cache_orbits.py checks it)
ORBIT_SOURCES = ("orbits/__init__.py", "orbits/basins.py", "orbits/branches.py",
                 "orbits/carried.py", "orbits/forcing.py", "orbits/rotation.py",
                 "orbits/shooting.py")


def _orbits():
    return _orbit_module


def _jsonable(x):
    """``x`` as plain JSON (numpy scalars and arrays to Python numbers and lists)."""
    if isinstance(x, dict):
        return {str(k): _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, np.ndarray):
        return {"__array__": _jsonable(x.tolist()), "dtype": str(x.dtype)}
    if isinstance(x, np.bool_):
        return bool(x)
    if isinstance(x, np.integer):
        return int(x)
    if isinstance(x, np.floating):
        return float(x)
    return x


def _unjson(x):
    if isinstance(x, dict):
        if "__array__" in x:
            return np.array(x["__array__"], dtype=x["dtype"])
        return {k: _unjson(v) for k, v in x.items()}
    if isinstance(x, list):
        return [_unjson(v) for v in x]
    return x


def _flat(obj, prefix, arrays, skip=()):
    """Puts the array fields of the dataclass ``obj`` into ``arrays`` (as
    ``prefix + name``) and returns the other fields as a JSON-able dict."""
    meta = {}
    for f in dataclasses.fields(obj):
        if f.name in skip:
            continue
        val = getattr(obj, f.name)
        if isinstance(val, np.ndarray) and val.dtype != object:
            arrays[prefix + f.name] = val
        else:
            meta[f.name] = _jsonable(val)
    return meta


def _unflat(cls, prefix, z, meta, **extra):
    kw = {}
    for f in dataclasses.fields(cls):
        if f.name in extra:
            kw[f.name] = extra[f.name]
        elif f.name in meta:
            kw[f.name] = _unjson(meta[f.name])
        else:
            kw[f.name] = z[prefix + f.name]
    return cls(**kw)


def _orbit_arrays(o, prefix, arrays):
    return _flat(o, prefix, arrays)


def _branch_arrays(br):
    arrays = {}
    meta = _flat(br, "", arrays, skip=("events",))
    meta["events"] = [_flat(e, f"event{i}_", arrays) for i, e in enumerate(br.events)]
    return arrays, meta


def _branch_rebuild(z, meta):
    o = _orbits()
    events = tuple(_unflat(o.BranchEvent, f"event{i}_", z, m)
                   for i, m in enumerate(meta["events"]))
    return _unflat(o.OrbitBranch, "", z, meta, events=events)


def _rotation_arrays(r):
    arrays = {}
    meta = _flat(r, "", arrays, skip=("orbit",))
    meta["orbit"] = _flat(r.orbit, "orbit_", arrays)
    return arrays, meta


def _rotation_rebuild(z, meta):
    o = _orbits()
    orbit = _unflat(o.Orbit, "orbit_", z, meta["orbit"])
    return _unflat(o.Rotation, "", z, meta, orbit=orbit)


def _basins_arrays(b):
    arrays = {}
    meta = _flat(b, "", arrays, skip=("attractors",))
    atts = []
    for i, a in enumerate(b.attractors):
        m = {}
        for key, val in a.items():
            if isinstance(val, np.ndarray):
                arrays[f"attractor{i}_{key}"] = val
                m[key] = "__npz__"
            else:
                m[key] = _jsonable(val)
        atts.append(m)
    meta["attractors"] = atts
    return arrays, meta


def _basins_rebuild(z, meta):
    o = _orbits()
    atts = tuple({key: (z[f"attractor{i}_{key}"] if val == "__npz__" else _unjson(val))
                  for key, val in m.items()} for i, m in enumerate(meta["attractors"]))
    kw = dict(meta)
    kw["components"] = tuple(kw["components"])
    return _unflat(o.Basins, "", z, kw, attractors=atts)


def _sweep_arrays(b):
    return (dict(omega=b.omega, points=b.points, h=b.h),
            dict(status=list(b.status), params=b.params, settings=_jsonable(b.settings)))


def _sweep_rebuild(z, meta):
    return api.Bifurcation(z["omega"], z["points"], list(meta["status"]), z["h"],
                           meta["params"], _unjson(meta["settings"]))


def _cached_orbit(kind, p, grid, settings, compute, pack, rebuild):
    """:func:`_cached` for the results of :mod:`gearmodel.orbits`: ``pack(result)``
    gives (arrays, meta), ``rebuild(arrays, meta)`` the result."""
    return _cached(kind, p, np.asarray(grid, dtype=np.float64).ravel(),
                   _orbit_key(settings), compute, lambda r: _orbit_entry(pack, r),
                   lambda z: rebuild(z, json.loads(str(z["meta"]))))


def _orbit_key(settings):
    return dict(_jsonable(settings), orbits=files_version(*ORBIT_SOURCES))


def _orbit_entry(pack, result):
    arr, meta = pack(result)
    return dict(arr, meta=np.array(json.dumps(meta)))


def _given(fn, args, always=()):
    """Returns the settings key of a call of the cached ``fn`` with the arguments ``args``
    (by name): those that differ from ``fn``'s defaults (the wrapped function's:
    tests/services/test_cache.py checks the signatures), and those named in ``always``; a
    :class:`gearmodel.ContinuationSettings` gives its fields that differ from those of the
    default settings. A call's key is thus the same whether a default is passed or left
    out; a value counts as a default only if it has the default's type and equals it, so
    a doubtful one is keyed (a miss, never a wrong hit)."""
    params = inspect.signature(fn).parameters
    key = {}
    for name, val in args.items():
        default = params[name].default
        if isinstance(val, ContinuationSettings) and isinstance(default,
                                                                 ContinuationSettings):
            fields = dataclasses.asdict(default)
            key.update((f, x) for f, x in dataclasses.asdict(val).items()
                       if not _is_default(x, fields[f]))
        elif name in always or not _is_default(val, default):
            key[name] = val
    return key


def _is_default(val, default):
    return type(val) is type(default) and bool(val == default)


def periodic_orbit(p, omega, k=1, x_guess=None, h_max=0.05, forcing="exact",
                   n_transient=600, tol=1e-10, max_iter=30, split=True):
    """Returns :func:`gearmodel.periodic_orbit` (same arguments), from the cache when
    stored (keyed as :func:`bifurcation`, plus the orbit code's hash).

    Parameters
    ----------
    p, omega, k, x_guess, h_max, forcing, n_transient, tol, max_iter, split
        As for :func:`gearmodel.periodic_orbit`; the key holds ``k``, ``x_guess`` and
        the others that differ from their defaults.

    Returns
    -------
    gearmodel.orbits.Orbit
    """
    args = dict(locals())                  # the arguments by name (nothing else is local)
    o = _orbits()
    return _cached_orbit(
        "periodic_orbit", p, [omega],
        _given(periodic_orbit, _without(args, "p", "omega"), always=("k", "x_guess")),
        lambda: o.periodic_orbit(**args),
        lambda r: (lambda a: (a, _orbit_arrays(r, "", a)))({}),
        lambda z, m: _unflat(o.Orbit, "", z, m))


def _without(args, *names):
    return {k: v for k, v in args.items() if k not in names}


def continuation(p, omega_start, omega_end=None, k=1, parameter="omega", omega=None,
                 x_guess=None, h_max=0.05, forcing="mesh", n_transient=600,
                 settings=_orbit_module.BRANCH_SETTINGS, segments=1):
    """Returns :func:`gearmodel.continuation` (same arguments), from the cache when
    stored: the branch round-trips field for field (values, x, multipliers, stable,
    extremes and every event).

    Parameters
    ----------
    p, omega_start, omega_end, k, parameter, omega, x_guess, h_max, forcing, n_transient
        As for :func:`gearmodel.continuation`; the key holds ``k`` and the others that
        differ from their defaults (the interval is the grid).
    segments : int
        As for :func:`gearmodel.continuation` (in the key when not 1).
    settings : gearmodel.ContinuationSettings
        The step control and tolerances (default
        :data:`gearmodel.orbits.BRANCH_SETTINGS`), keyed by the fields that differ from
        the default's.

    Returns
    -------
    gearmodel.orbits.OrbitBranch

    Raises
    ------
    TypeError, ValueError
        As :func:`gearmodel.continuation`.
    """
    args = dict(locals())                  # the arguments by name (nothing else is local)
    o = _orbits()
    return _cached_orbit(
        "continuation", p, [omega_start, np.nan if omega_end is None else omega_end],
        _given(continuation, _without(args, "p", "omega_start", "omega_end"),
               always=("k",)),
        lambda: o.continuation(**args), _branch_arrays, _branch_rebuild)


def rotation_number(p, omega, n_transient=3000, n_points=3000, h_max=0.05,
                    components=(8, 9), x0=None, x_guess=None, forcing="exact",
                    engine="auto"):
    """Returns :func:`gearmodel.rotation_number` (same arguments), from the cache when
    stored (with its orbit and section points).

    Parameters
    ----------
    p, omega, n_transient, n_points, h_max, components, x0, x_guess, forcing, engine
        As for :func:`gearmodel.rotation_number`; the key holds those that differ from
        their defaults.

    Returns
    -------
    gearmodel.orbits.Rotation
    """
    args = dict(locals())                  # the arguments by name (nothing else is local)
    o = _orbits()
    return _cached_orbit("rotation_number", p, [omega], _rotation_key(args),
                         lambda: o.rotation_number(**args),
                         _rotation_arrays, _rotation_rebuild)


def _rotation_key(args):
    """The settings key of a :func:`rotation_number` call, or of one frequency of a
    :func:`rotation_numbers` call (``args`` holding that frequency's ``x0`` and
    ``x_guess``)."""
    return _given(rotation_number, _without(args, "p", "omega", "omegas"))


def rotation_numbers(p, omegas, n_transient=3000, n_points=3000, h_max=0.05,
                     components=(8, 9), x0=None, x_guess=None, forcing="exact",
                     engine="auto"):
    """Returns :func:`gearmodel.orbits.rotation_numbers` (same arguments), each
    frequency's :class:`gearmodel.orbits.Rotation` from the cache when stored, the others
    computed together (one run of the lanes) and stored: under the entry of
    :func:`rotation_number` with the frequency's own ``x0`` and ``x_guess``, so either
    function finds what the other stored.

    Parameters
    ----------
    p, omegas, n_transient, n_points, h_max, components, forcing, engine
        As for :func:`gearmodel.orbits.rotation_numbers`.
    x0 : None or sequence of n (None or (10,) array_like)
        Each frequency's initial state (None: the paper's), keyed per frequency.
    x_guess : None or sequence of n (None or (10,) array_like)
        Each frequency's orbit guess (None: the centroid of its points).

    Returns
    -------
    list of gearmodel.orbits.Rotation

    Raises
    ------
    TypeError, ValueError
        As :func:`gearmodel.orbits.rotation_numbers`.
    """
    args = dict(locals())                  # the arguments by name (nothing else is local)
    o = _orbits()
    om = np.atleast_1d(np.asarray(omegas, dtype=np.float64))
    x0s = [None] * om.size if x0 is None else list(x0)
    guesses = [None] * om.size if x_guess is None else list(x_guess)
    if len(x0s) != om.size or len(guesses) != om.size:
        raise ValueError(f"x0 and x_guess must hold one entry per frequency ({om.size})")
    keys = [_orbit_key(_rotation_key(dict(args, x0=x, x_guess=g)))
            for x, g in zip(x0s, guesses)]
    out = []
    for w, key in zip(om, keys):
        hit = lookup("rotation_number", p, np.array([w]), key)
        out.append(None if hit is None else
                   _rotation_rebuild(hit, json.loads(str(hit["meta"]))))
    todo = [j for j, r in enumerate(out) if r is None]
    if todo:
        X0 = np.array([PAPER_X0 if x0s[j] is None else x0s[j] for j in todo],
                      dtype=np.float64)
        new = o.rotation_numbers(**dict(args, omegas=om[todo], x0=X0,
                                        x_guess=[guesses[j] for j in todo]))
        for j, r in zip(todo, new):
            store("rotation_number", p, np.array([om[j]]), keys[j],
                  _orbit_entry(_rotation_arrays, r))
            out[j] = r
    return out


def basins(p, omega, grid, components=(8, 9), x0=None, n_transient=600, n_points=None,
           h_max=0.05, tol=1e-2, period_tol=1e-3, max_period=32, engine="auto"):
    """Returns :func:`gearmodel.basins` (same arguments), from the cache when stored.

    Parameters
    ----------
    p, omega, grid, components, x0, n_transient, n_points, h_max, tol, period_tol
        As for :func:`gearmodel.basins`; the key holds the grid's sizes and the
        arguments that differ from their defaults (omega and the grid are the grid).
    max_period, engine
        As for :func:`gearmodel.basins`.

    Returns
    -------
    gearmodel.orbits.Basins
    """
    args = dict(locals())                  # the arguments by name (nothing else is local)
    o = _orbits()
    gu, gv = (np.asarray(g, dtype=np.float64).ravel() for g in grid)
    return _cached_orbit("basins", p, np.concatenate([[omega], gu, gv]),
                         dict(_given(basins, _without(args, "p", "omega", "grid")),
                              n_u=int(gu.size), n_v=int(gv.size)),
                         lambda: o.basins(**dict(args, grid=(gu, gv))),
                         _basins_arrays, _basins_rebuild)


def sweep_carried(p, omegas, direction="up", n_transient=300, n_points=60, h_max=0.05,
                  x0=None):
    """Returns :func:`gearmodel.sweep_carried` (same arguments), from the cache when
    stored.

    Parameters
    ----------
    p, omegas, direction, n_transient, n_points, h_max, x0
        As for :func:`gearmodel.sweep_carried`; the key holds ``direction`` and the
        others that differ from their defaults (the frequencies are the grid).

    Returns
    -------
    gearmodel.api.Bifurcation
    """
    args = dict(locals())                  # the arguments by name (nothing else is local)
    o = _orbits()
    return _cached_orbit("sweep_carried", p, omegas,
                         _given(sweep_carried, _without(args, "p", "omegas"),
                                always=("direction",)),
                         lambda: o.sweep_carried(**args),
                         _sweep_arrays, _sweep_rebuild)
