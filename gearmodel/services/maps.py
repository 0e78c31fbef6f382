"""Two-parameter regime maps: the regime and the maximal Lyapunov exponent over mesh
frequencies w_h* (columns) times a second parameter (rows): ``k_w``, ``mu0``,
``bearing`` (all four bearing stiffness ratios) or any other real field of
:class:`GearParams`.

Method: each row is the paper's 1-D analysis at the row's parameters, from the same
initial state at every point (no continuation): the stroboscopic samples
(:func:`gearmodel.bifurcation`) classified with the Benettin exponent
(:func:`gearmodel.lyapunov_curve`) by :func:`gearmodel.regime`. A row is one task and one
cache entry (kind "regime_row"): rows run in this process or on a dask cluster
(:mod:`gearmodel.services.distributed`) with bitwise identical results, and an interrupted map
resumes from the rows already stored. A perturbed model uses the same root seed in every
row (common random numbers: rows differ by the parameter, not by the draw); the seed is
stored with the map.
"""

import functools
from dataclasses import asdict, dataclass, field, fields

import numpy as np

from ..dynamics import checks as v
from .. import api
from . import cache, distributed
from ..dynamics.classify import REGIMES
from ..model.params import GearParams

#: the axes named in the book; any real GearParams field works as well
AXES = {"k_w": "temperature term k_w of the mesh stiffness",
        "mu0": "mean friction coefficient mu0 (needs a friction law)",
        "bearing": "bearing stiffness ratio (all four eta_p/g,x/y)"}

DIVERGED = REGIMES.index("diverged")


@dataclass(frozen=True)
class MapSettings:
    """Sweep lengths of every map point (mesh periods) and the chaos threshold."""
    n_transient: int = 1000
    n_points: int = 48
    lyap_transient: int = 500
    lyap_periods: int = 600
    h_max: float = 0.05
    chaos_threshold: float = api.CHAOS_THRESHOLD
    seed: int = None
    engine: str = "auto"

    def __post_init__(self):
        v.integer("n_transient", self.n_transient, 0)
        v.integer("n_points", self.n_points, 2)
        v.integer("lyap_transient", self.lyap_transient, 0)
        v.integer("lyap_periods", self.lyap_periods, 1)
        v.positive("h_max", self.h_max)
        v.positive("chaos_threshold", self.chaos_threshold)
        v.seed("seed", self.seed)
        if isinstance(self.seed, np.random.SeedSequence):
            raise TypeError("MapSettings.seed must be None or a non-negative integer")
        api.sweep_engine(self.engine)


@dataclass(frozen=True)
class RegimeMap:
    """axis (name), values (m,), omega (n,) w_h*; per point: code (m, n) index into
    :data:`gearmodel.dynamics.classify.REGIMES`, period (m, n) (0 if not periodic), lam
    (m, n) maximal exponent (NaN where diverged), lam_err (m, n) its standard error by
    batch means (:mod:`gearmodel.dynamics.blocks`; NaN where diverged or too few blocks);
    params (base parameters, dict), settings (dict, with the root seed). ``rows_cached``
    says how many rows came from the cache (not part of the result)."""
    axis: str
    values: np.ndarray
    omega: np.ndarray
    code: np.ndarray
    period: np.ndarray
    lam: np.ndarray
    lam_err: np.ndarray
    params: dict
    settings: dict
    rows_cached: int = field(default=0, compare=False)

    labels = REGIMES

    @property
    def diverged(self):
        """Boolean (m, n): the points whose trajectory diverged.

        Returns
        -------
        numpy.ndarray, shape (m, n), bool
            True where ``code`` is "diverged".
        """
        return self.code == DIVERGED

    def counts(self):
        """Returns {regime label: number of points} over the whole map.

        Returns
        -------
        dict of str to int
            One entry per label of :data:`gearmodel.dynamics.classify.REGIMES`, in that
            order (0 for a regime the map does not show).
        """
        return {lab: int(np.sum(self.code == i)) for i, lab in enumerate(REGIMES)}

    def fraction(self, *labels):
        """Returns (m,): per row, the fraction of frequencies in any of ``labels``.

        Parameters
        ----------
        *labels : str
            Regime labels, each one of :data:`gearmodel.dynamics.classify.REGIMES`
            (e.g. "chaotic", "quasi-periodic"); none gives 0 in every row.

        Returns
        -------
        numpy.ndarray, shape (m,), float64
            Per row, the fraction in [0, 1] of its n points whose regime is one of
            ``labels`` (diverged points count in the denominator).

        Raises
        ------
        ValueError
            If a label is not one of the regimes.
        """
        idx = [REGIMES.index(v.choice("label", lab, REGIMES)) for lab in labels]
        return np.isin(self.code, idx).mean(axis=1)

    def arrays(self):
        """Returns the map as a dict of arrays (for .npz files); JSON in "meta".

        Returns
        -------
        dict of str to numpy.ndarray
            values, omega, code, period, lam, lam_err, and "meta": a 0-d string array
            holding the
            JSON of axis, params, settings and the regime labels.
        """
        import json
        return dict(values=self.values, omega=self.omega, code=self.code,
                    period=self.period, lam=self.lam, lam_err=self.lam_err,
                    meta=np.array(json.dumps(dict(axis=self.axis, params=self.params,
                                                  settings=self.settings,
                                                  labels=list(REGIMES)))))


class MapInterrupted(KeyboardInterrupt):
    """Ctrl-C during :func:`regime_map`: ``done`` of ``total`` rows had finished (and are
    in the cache when ``cached``, so a rerun resumes from them)."""

    def __init__(self, done, total, cached):
        super().__init__(f"{done} of {total} rows finished")
        self.done, self.total, self.cached = done, total, cached


def row_params(p, axis, value):
    """Returns ``p`` with the map axis set to ``value`` (``bearing`` sets all four).

    Parameters
    ----------
    p : GearParams
        The model.
    axis : str
        A real field of :class:`GearParams`, or "bearing".
    value : float
        The row's value of ``axis``, within the field's range.

    Returns
    -------
    GearParams

    Raises
    ------
    ValueError
        If ``axis`` is not a field or ``value`` is out of its range
        (:meth:`GearParams.replace`).
    """
    return p.replace(**{axis: value})


def _check_axis(p, axis):
    real = [f.name for f in fields(GearParams) if f.metadata.get("kind") != "choice"]
    if axis not in real and axis != "bearing":
        import difflib
        close = difflib.get_close_matches(str(axis), real + ["bearing"], n=1)
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        raise ValueError(f"axis must be 'bearing' or a real GearParams field such as "
                         f"'k_w' or 'mu0'; got {axis!r}{hint}")
    if axis == "mu0" and p.friction == "none":
        raise ValueError("axis 'mu0' needs a friction law: set p.friction to 'coulomb' or "
                         "'smoothed'")
    return axis


def compute_row(p, omegas, s):
    """Returns the arrays of one map row (code, period, lam, lam_err) for parameters ``p`` over
    ``omegas`` with MapSettings ``s``: bifurcation samples + Benettin exponents.

    Parameters
    ----------
    p : GearParams
        The row's model (the base model with the axis set, :func:`row_params`).
    omegas : array_like, shape (n,)
        Mesh frequencies w_h* (dimensionless), strictly increasing and > 0.
    s : MapSettings
        The sweep lengths, step, threshold, seed and engine of every point.

    Returns
    -------
    dict
        code : numpy.ndarray, shape (n,), int8
            Index into :data:`gearmodel.dynamics.classify.REGIMES`.
        period : numpy.ndarray, shape (n,), int16
            The period (0 if not periodic).
        lam : numpy.ndarray, shape (n,), float64
            The maximal exponent (NaN where diverged).
        lam_err : numpy.ndarray, shape (n,), float64
            Its standard error by batch means (NaN where diverged).

    Raises
    ------
    TypeError, ValueError
        As :func:`gearmodel.bifurcation` and :func:`gearmodel.lyapunov_curve`.
    """
    # one run of the lanes for both (gearmodel.bifurcation_and_lyapunov)
    bif, curve = api.bifurcation_and_lyapunov(p, omegas, s.n_transient, s.n_points,
                                              s.lyap_transient, s.lyap_periods,
                                              h_max=s.h_max, seed=s.seed, engine=s.engine)
    regs = bif.regimes(curve.lam, chaos_threshold=s.chaos_threshold)
    code = np.array([REGIMES.index(r.label) for r in regs], dtype=np.int8)
    lam = np.where(code == DIVERGED, np.nan, curve.lam)
    err = np.where(code == DIVERGED, np.nan, curve.err)
    return dict(code=code, period=np.array([r.period for r in regs], dtype=np.int16),
                lam=lam, lam_err=err)


def _row_settings(s):
    return asdict(s)


def cached_row(p, omegas, s):
    """Returns :func:`compute_row`, from the cache when stored; stores a computed row.

    Parameters
    ----------
    p : GearParams
        The row's model.
    omegas : array_like, shape (n,)
        Mesh frequencies w_h* (dimensionless), strictly increasing and > 0.
    s : MapSettings
        The sweep lengths, step, threshold, seed and engine of every point.

    Returns
    -------
    dict
        code, period, lam, lam_err as :func:`compute_row` returns them (kind "regime_row" in the
        cache).
    """
    hit = cache.lookup("regime_row", p, omegas, _row_settings(s))
    if hit is not None:
        return hit
    out = compute_row(p, omegas, s)
    cache.store("regime_row", p, omegas, _row_settings(s), out)
    return out


def warm(p=None, engine="auto"):
    """Compiles the sweep kernels a map of ``p`` with ``engine`` runs on, in this process
    (a one-point, few-period map row; both engines when ``p`` is None). Both engines'
    kernels come from numba's disk cache once compiled on the machine (the direct path's
    through :func:`gearmodel.dynamics.kernels`).

    Parameters
    ----------
    p : GearParams, optional
        The map's model (default None: the paper's, on both engines).
    engine : {"direct", "ensemble", "auto"}, optional
        The map's engine (default "auto"): the row runs with it, so it compiles what the
        map's rows run on (the tabulated lanes or the lanes with the forcing per lane,
        :func:`gearmodel.api.engine_used`).

    Raises
    ------
    ValueError
        If ``engine`` is not one of :data:`gearmodel.api.ENGINES`.
    """
    engines = ("direct", "ensemble") if p is None else (engine,)
    q = GearParams.paper() if p is None else p
    for e in engines:
        compute_row(q, np.array([1.5]),
                    MapSettings(n_transient=2, n_points=2, lyap_transient=1, lyap_periods=2,
                                engine=e, seed=0 if q.perturbed else None))


def regime_map(p, axis, values, omegas, settings=None, scheduler=None, *, use_cache=True,
               progress=True, n_workers=None):
    """Returns a :class:`RegimeMap` of ``p`` over ``omegas`` (w_h*, increasing) times
    ``values`` (increasing) of ``axis``.

    ``settings`` is a :class:`MapSettings` (defaults: 1000 transient periods, 48 section
    points, exponent over 600 periods after 500; ``engine="auto"`` runs unperturbed
    models on the ensemble engine, :mod:`gearmodel.model.ensemble`). ``scheduler``: "serial", "local" (a
    LocalCluster, the default unless ``$GEARMODEL_SCHEDULER`` is set), a scheduler address
    or a Client (:mod:`gearmodel.services.distributed`). Rows already in the cache are not
    recomputed (``use_cache=False`` recomputes all and stores nothing). A tqdm bar counts
    rows (off when not on a terminal or when ``TQDM_DISABLE`` is set).

    Parameters
    ----------
    p : GearParams
        The base model; row i is ``row_params(p, axis, values[i])``.
    axis : str
        The row parameter: a real field of :class:`GearParams` (see :data:`AXES`) or
        "bearing" (all four bearing stiffness ratios); "mu0" needs a friction law.
    values : array_like, shape (m,)
        Values of ``axis``, strictly increasing, each within the field's range.
    omegas : array_like, shape (n,)
        Mesh frequencies w_h* (dimensionless), strictly increasing and > 0.
    settings : MapSettings, optional
        Sweep lengths, step, threshold, seed and engine (default None:
        ``MapSettings()``); ``settings.h_max <= 2 pi / max(omegas)``. A perturbed model
        with ``seed=None`` gets a fresh root seed, stored in the result's settings.
    scheduler : None, str or distributed.Client, optional
        "serial", "local", a scheduler address or a Client
        (:func:`gearmodel.services.distributed.resolve`; default None:
        ``$GEARMODEL_SCHEDULER``, else "local").
    use_cache : bool, optional
        Take stored rows from the cache and store new ones (default True); False
        recomputes every row and stores nothing.
    progress : bool, optional
        Show a tqdm bar over rows (default True; on a terminal only, off with
        ``TQDM_DISABLE``).
    n_workers : int, optional
        Worker processes of a "local" cluster, >= 1 (default None: one per core).

    Returns
    -------
    RegimeMap
        code, period, lam of shape (m, n), the settings (with the root seed, n_omega and
        n_values) and ``rows_cached``.

    Raises
    ------
    TypeError
        If ``p`` is not a GearParams, ``settings`` not a MapSettings or ``scheduler`` of
        the wrong type.
    ValueError
        If ``axis`` is not allowed, ``values`` or ``omegas`` is not a strictly increasing
        grid (``omegas`` > 0), a value is outside the axis's range, ``settings.h_max``
        exceeds the shortest mesh period, or ``scheduler`` is not recognised.
    MapInterrupted
        On Ctrl-C (or :data:`gearmodel.api.STOP`): how many rows finished, and whether
        they are cached.
    """
    p = api.gear_params(p)
    axis = _check_axis(p, axis)
    values = v.grid("values", values)
    omegas = api.frequency_grid(omegas)
    s = MapSettings() if settings is None else settings
    if not isinstance(s, MapSettings):
        raise TypeError(f"settings must be a MapSettings, got {type(s).__name__}")
    if s.seed is None and p.perturbed:
        # a fresh root seed, drawn once and stored with the map so it can be rerun
        s = MapSettings(**dict(asdict(s), seed=int(np.random.SeedSequence().entropy)))
    scheduler = distributed.resolve(scheduler)
    rows = [row_params(p, axis, float(x)) for x in values]   # validates every value
    T_min = 2 * np.pi / omegas[-1]
    if s.h_max > T_min:
        raise ValueError(f"settings.h_max must be <= the shortest mesh period "
                         f"2*pi/max(omegas) = {T_min:.6g}, got {s.h_max!r}")

    m, n = values.size, omegas.size
    code = np.full((m, n), DIVERGED, dtype=np.int8)
    period = np.zeros((m, n), dtype=np.int16)
    lam = np.full((m, n), np.nan)
    lam_err = np.full((m, n), np.nan)
    done = np.zeros(m, dtype=bool)
    st = _row_settings(s)
    for i, pr in enumerate(rows):
        hit = cache.lookup("regime_row", pr, omegas, st) if use_cache else None
        if hit is not None:
            code[i], period[i], lam[i] = hit["code"], hit["period"], hit["lam"]
            lam_err[i] = hit["lam_err"]
            done[i] = True
    n_cached = int(done.sum())

    from tqdm import tqdm
    bar = tqdm(total=m, initial=n_cached, desc=f"map w_h* x {axis}", unit="row",
               disable=api.bar_disabled(progress))

    def on_result(i, out):
        code[i], period[i], lam[i] = out["code"], out["period"], out["lam"]
        lam_err[i] = out["lam_err"]
        if use_cache and scheduler != "serial":
            # workers store their rows too (cached_row), but a remote worker's cache is
            # not ours: store each row as it arrives, so a lost client resumes from here
            cache.store("regime_row", rows[i], omegas, st, out)
        bar.update(1)

    fn = cached_row if use_cache else compute_row
    finished = [n_cached]

    def on_row(i, out):
        on_result(i, out)
        finished[0] += 1
        if api.STOP.is_set():       # a stop request whose KeyboardInterrupt was lost
            raise KeyboardInterrupt

    try:
        distributed.run([(i, (rows[i], omegas, s)) for i in range(m) if not done[i]], fn,
                        scheduler, on_row, warm=functools.partial(warm, p, s.engine),
                        n_workers=n_workers)
    except KeyboardInterrupt:
        raise MapInterrupted(finished[0], m, use_cache) from None
    finally:
        bar.close()
    settings_out = dict(st, n_omega=int(n), n_values=int(m))
    return RegimeMap(axis, values, omegas, code, period, lam, lam_err, p.to_dict(),
                     settings_out, rows_cached=n_cached)

