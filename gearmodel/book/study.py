"""The paper study: the named parameter cases of every chapter and the sweep settings,
defined once so that chapters and the scorecard share (cached) results.

A case is a :class:`GearParams` plus the largest step it needs; a :class:`Settings` holds
the frequency grid and the transient/averaging lengths. ``diagram(case, settings)``
returns the bifurcation data, the exponent curve and the regimes, computed once and then
read from the cache (:mod:`gearmodel.services.cache`).
"""

import dataclasses
from dataclasses import dataclass

import numpy as np

from ..dynamics import checks
from . import analysis
from ..model import axis
from ..services import cache
from ..model.params import GearParams

#: exponents above this (per unit time) count as chaos; below it (and not periodic) as
#: quasi-periodic. Finite-time estimates of a zero exponent over 1000 mesh periods scatter
#: by a few 1e-4 here, the weakest chaos in the baseline is ~5e-3.
CHAOS_THRESHOLD = 2e-3

#: the sweeps' engine: the ensemble (tabulated forcing, :mod:`gearmodel.model.ensemble`) for
#: every unperturbed case, the direct path for the perturbed ones; equal to the direct
#: path to rounding (tests/test_ensemble.py; chapter 7 compares the two on a diagram)
ENGINE = "auto"


@dataclass(frozen=True)
class Settings:
    """Frequency grid (w_h*) and sweep lengths (in mesh periods)."""
    w_min: float = 1.0
    w_max: float = 3.1
    n_omega: int = 1051
    n_transient: int = 2000
    n_points: int = 64
    lyap_transient: int = 1000
    lyap_periods: int = 1000
    h_max: float = 0.05
    seed: int = 20240611

    @property
    def omegas(self):
        return np.linspace(self.w_min, self.w_max, self.n_omega)

    def coarser(self, factor):
        """Returns settings with ``factor`` times fewer frequencies."""
        return Settings(self.w_min, self.w_max, (self.n_omega - 1) // factor + 1,
                        self.n_transient, self.n_points, self.lyap_transient,
                        self.lyap_periods, self.h_max, self.seed)


FULL = Settings()
QUICK = Settings(n_omega=106, n_transient=600, n_points=32, lyap_transient=300,
                 lyap_periods=300)
#: the sensitivity sweeps of the readings: a third of the frequencies, shorter runs
SENS_FULL = Settings(n_omega=351, n_transient=1500, n_points=48, lyap_transient=500,
                     lyap_periods=600)
SENS_QUICK = Settings(n_omega=71, n_transient=400, n_points=24, lyap_transient=200,
                      lyap_periods=200)
#: sweeps that resolve a friction passage time t of 0.05-0.1 (h <= t/10)
TPASS_FULL = Settings(n_omega=141, n_transient=600, n_points=32, lyap_transient=200,
                      lyap_periods=300)
TPASS_QUICK = Settings(n_omega=36, n_transient=300, n_points=20, lyap_transient=100,
                       lyap_periods=150)


def settings(quick=False, kind="main", n_omega=None, n_transient=None, n_points=None,
             seed=None):
    """Returns the Settings of a sweep kind, with the chapters' resolution parameters.

    Parameters
    ----------
    quick : bool
        The reduced resolution of the kind.
    kind : {"main", "sensitivity", "tpass"}
        The sweep kind.
    n_omega, n_transient, n_points : int or None
        Number of frequencies (>= 2), transient mesh periods (>= 1) and section points
        (>= 2); None keeps the kind's value for ``quick``.
    seed : int or None
        Seed of the random perturbations (>= 0); None keeps :attr:`Settings.seed`.

    Returns
    -------
    Settings
    """
    table = {"main": (FULL, QUICK), "sensitivity": (SENS_FULL, SENS_QUICK),
             "tpass": (TPASS_FULL, TPASS_QUICK)}
    if kind not in table:
        raise ValueError(f"kind must be one of {', '.join(table)}; got {kind!r}")
    s = table[kind][1 if quick else 0]
    changes = {}
    for name, value, minimum in (("n_omega", n_omega, 2), ("n_transient", n_transient, 1),
                                 ("n_points", n_points, 2), ("seed", seed, 0)):
        if value is not None:
            changes[name] = checks.integer(name, value, minimum)
    return dataclasses.replace(s, **changes) if changes else s


_P = GearParams.paper()
_PP = GearParams.paper_perturbed()

#: name -> (description, params, h_max or None for the settings' own)
CASES = {
    "baseline": ("no perturbation, k_w = 0 (fig. 6)", _P, None),
    "kw_0.248": ("k_w = 0.248 as an amplitude (fig. 13)", _P.replace(k_w=0.248), None),
    "kw_0.32": ("k_w = 0.32 as an amplitude (fig. 20)", _P.replace(k_w=0.32), None),
    "kw_0.248_phase": ("k_w = 0.248 as a phase (literal formula)",
                       _P.replace(k_w=0.248, kw_mode="phase"), None),
    "kw_0.32_phase": ("k_w = 0.32 as a phase (literal formula)",
                      _P.replace(k_w=0.32, kw_mode="phase"), None),
    "coulomb": ("Coulomb friction, mu0 = 0.05, switching with the mesh (fig. 22)",
                _P.replace(friction="coulomb"), None),
    "coulomb_t0.054": ("Coulomb, passage time t = 0.054 (middle of [0.05, 0.0581])",
                       _P.replace(friction="coulomb", t_pass=0.054), 0.0054),
    "coulomb_t0.0795": ("Coulomb, passage time t = 0.0795 (middle of [0.0581, 0.1009], "
                        "fig. 30)", _P.replace(friction="coulomb", t_pass=0.0795), 0.00795),
    "coulomb_mu0.991": ("Coulomb with the literal S_avg = 0.991 as mu0",
                        _P.replace(friction="coulomb", mu0=0.991), None),
    "smoothed": ("smoothed Coulomb, mu0 = 0.05, kappa = 50 (fig. 32)",
                 _P.replace(friction="smoothed"), None),
    "smoothed_t0.0549": ("smoothed Coulomb, t = 0.0549 (middle of [0.05, 0.0597])",
                         _P.replace(friction="smoothed", t_pass=0.0549), 0.00549),
    "smoothed_t0.0759": ("smoothed Coulomb, t = 0.0759 (middle of [0.0597, 0.0921], "
                         "fig. 39)", _P.replace(friction="smoothed", t_pass=0.0759),
                         0.00759),
    "perturbed": ("all section-3.4 perturbations", _PP, None),
    "sigmaF_0.01": ("section-3.4 perturbations with delta_F* ~ N(0, 0.01^2) (fig. 47)",
                    _PP.replace(sigma_F=0.01), None),
    "sigmaF_0.12": ("section-3.4 perturbations with delta_F* ~ N(0, 0.12^2) (fig. 48)",
                    _PP.replace(sigma_F=0.12), None),
    "bearing_0.8": ("bearing stiffness ratio 0.8", _P.replace(bearing=0.8), None),
    "bearing_1.5": ("bearing stiffness ratio 1.5", _P.replace(bearing=1.5), None),
    "ev_0.5": ("e_v* = 0.5 (= e_v / b_c)", _P.replace(e_v=0.5), None),
    "mesh_mean_1.0": ("mean mesh stiffness ratio 1.0", _P.replace(eta_h=1.0), None),
    "literal_signs": ("signs and eccentric factors as printed",
                      _P.replace(mesh_sign="literal", eccentric="literal"), None),
    "nearest": ("fixed h = 0.05, nearest-step sampling (the paper's literal scheme)",
                _P.replace(sampling="nearest"), None),
}


@dataclass(frozen=True)
class Diagram:
    """A case's bifurcation data, exponent curve and regimes on one grid."""
    case: str
    bif: object
    curve: object
    regimes: list
    omega_ref: float

    @property
    def paper_omega(self):
        return self.bif.omega * self.omega_ref


def case_params(case):
    """Returns the GearParams of a named case (ValueError for an unknown name)."""
    if case not in CASES:
        raise ValueError(f"unknown case {case!r}; known: {', '.join(CASES)}")
    return CASES[case][1]


def diagram(case, s, lyapunov=True, n_transient=None, omega_ref=None, params=None,
            engine=ENGINE):
    """Returns the :class:`Diagram` of ``case`` under Settings ``s`` (cached).

    ``n_transient`` overrides the transient; ``params`` overrides the case's parameters;
    ``omega_ref`` defaults to the fitted :func:`omega_ref`; ``engine`` as for
    :func:`gearmodel.bifurcation` (default :data:`ENGINE`).
    """
    _, p, _ = CASES[case]
    p = params if params is not None else p
    h = step(case, s, p)
    ntr = s.n_transient if n_transient is None else n_transient
    seed = s.seed if p.perturbed else None
    bif = cache.bifurcation(p, s.omegas, ntr, s.n_points, h, seed, engine=engine)
    curve = None
    lam = None
    if lyapunov:
        curve = cache.lyapunov_curve(p, s.omegas, s.lyap_transient, s.lyap_periods, h,
                                     seed, engine=engine)
        lam = curve.lam
    regimes = bif.regimes(lam, chaos_threshold=CHAOS_THRESHOLD)
    return Diagram(case, bif, curve, regimes, omega_ref or p.omega_ref)


def _band(d, end):
    return analysis.w_text(analysis.chaotic_band(d.paper_omega, d.regimes)[end])


#: the columns :func:`summary` can report for a diagram, with how each is computed (a
#: frequency not found on the grid reads :data:`gearmodel.book.analysis.NONE_FOUND`)
SUMMARY_COLUMNS = {
    "first period-4": lambda d: analysis.w_text(analysis.first_period(d.paper_omega,
                                                                      d.regimes, 4)),
    "first chaos": lambda d: _band(d, 0),
    "last chaos": lambda d: _band(d, 1),
    "chaotic fraction": lambda d: f"{np.mean(d.curve.lam > CHAOS_THRESHOLD):.2f}",
    "periodic fraction": lambda d: f"{np.mean([r.period > 0 for r in d.regimes]):.2f}",
    "diverged": lambda d: int(d.bif.diverged.sum()),
}


def summary(diagrams, columns, names=None):
    """Returns one row ``(name, value, ...)`` per :class:`Diagram`, the values of
    ``columns`` (names of :data:`SUMMARY_COLUMNS`; on the paper's frequency axis, chaos
    as in the regimes: exponent above :data:`CHAOS_THRESHOLD`).

    Parameters
    ----------
    diagrams : sequence of Diagram
    columns : sequence of str
        Keys of :data:`SUMMARY_COLUMNS`.
    names : sequence of str, optional
        The first cell of each row (default: each diagram's case name); a chapter that
        computes a case with its own parameters names the row after them.

    Returns
    -------
    list of tuple
    """
    unknown = [c for c in columns if c not in SUMMARY_COLUMNS]
    if unknown:
        raise ValueError(f"unknown summary column(s) {unknown}; known: "
                         f"{', '.join(SUMMARY_COLUMNS)}")
    names = [d.case for d in diagrams] if names is None else list(names)
    if len(names) != len(diagrams):
        raise ValueError(f"names must have one entry per diagram ({len(diagrams)}), got "
                         f"{len(names)}")
    return [(n, *(SUMMARY_COLUMNS[c](d) for c in columns)) for n, d in zip(names, diagrams)]


def engine_comparison(case, s, tol=1e-8):
    """Returns a dict comparing the ensemble and the direct engine on ``case`` under
    Settings ``s`` (both cached): the number of frequencies, whether the statuses are
    equal, how many regime labels differ; over the frequencies the direct path finds
    periodic, how many have section points equal within ``tol`` (relative to the largest
    |x|), the largest point and exponent differences among those, and the others as
    (w_h*, period, point difference, lambda direct, lambda ensemble)."""
    dd, de = (diagram(case, s, engine=e) for e in ("direct", "ensemble"))
    (bd, cd, rd), (be, ce, re) = (dd.bif, dd.curve, dd.regimes), (de.bif, de.curve,
                                                                  de.regimes)
    periodic = np.flatnonzero([r.period > 0 for r in rd])
    scale = float(np.nanmax(np.abs(bd.points)))
    diff = np.array([np.max(np.abs(bd.points[j] - be.points[j])) / scale for j in periodic])
    same = diff <= tol
    dlam = np.abs(cd.lam - ce.lam)[periodic]
    others = [(float(s.omegas[j]), rd[j].period, float(d), float(cd.lam[j]),
               float(ce.lam[j])) for j, d in zip(periodic[~same], diff[~same])]
    return dict(n=int(s.omegas.size), status_equal=bd.status == be.status,
                labels_differ=int(sum(a.label != b.label for a, b in zip(rd, re))),
                periodic=int(periodic.size), same=int(same.sum()),
                max_point_diff=float(diff[same].max()) if same.any() else float("nan"),
                max_lam_diff=float(dlam[same].max()) if same.any() else float("nan"),
                others=others)


def fit_omega_ref(d):
    """Returns (omega_ref, w_h*): the scale mapping the diagram's first period-4 orbit
    onto the paper's 163.3 (claims B1/B2). Without a period-4 orbit on the grid (a coarse
    grid can miss the narrow window) the default ``GearParams.omega_ref`` and NaN."""
    w4 = analysis.first_period(d.bif.omega, d.regimes, 4)
    if not np.isfinite(w4):
        return GearParams().omega_ref, w4
    return axis.fit_omega_ref(w4), w4


def omega_ref(quick=False):
    """Returns the omega_ref fitted on the paper-setting baseline diagram (cached)."""
    return fit_omega_ref(diagram("baseline", settings(quick), lyapunov=True))[0]


def readings(p, s=None, h_max=None):
    """Returns a one-line statement of the consequential readings of ``p`` (and sweep
    lengths of ``s``), for figure captions."""
    bits = [f"k_w = {p.k_w:g} ({p.kw_mode})",
            f"bearing ratios {p.eta_px:g}/{p.eta_py:g}/{p.eta_gx:g}/{p.eta_gy:g}",
            f"e_v* = {p.e_v:g}", f"mean mesh stiffness {p.eta_h:g}",
            f"friction {p.friction}" + (f" (mu0 = {p.mu0:g}" + (
                f", t = {p.t_pass:g})" if p.t_pass > 0 else ", synchronous with the mesh)")
                if p.friction != "none" else ""),
            f"signs {p.mesh_sign}, eccentric {p.eccentric}",
            f"{p.sampling} sampling"]
    if p.perturbed:
        bits.append(f"perturbed ({p.noise_mode}; sd of delta_F* {p.sigma_F:g})")
    if s is not None:
        bits.append(f"h <= {h_max or s.h_max:g}, {s.n_transient} transient periods, "
                    f"{s.n_points} points, {s.n_omega} frequencies")
    return "; ".join(bits)


def step(case, s, p=None):
    """Returns the step bound of a case under settings ``s``: the case's own, or the
    settings', and never more than a tenth of a friction passage time."""
    p = CASES[case][1] if p is None else p
    h = CASES[case][2] or s.h_max
    return min(h, p.t_pass / 10) if p.t_pass > 0 else h



# --------------------------------------------------------------------------------------
# two-parameter regime maps (chapter 9)
@dataclass(frozen=True)
class MapCase:
    """A regime map: the axis, its values, the base parameters, and what it is for."""
    axis: str
    values: tuple
    params: GearParams
    label: str
    what: str


MAPS = {
    "k_w": MapCase("k_w", tuple(np.round(np.linspace(0.0, 0.4, 21), 4)), _P,
                   r"$k_w$", "the temperature term of the mesh stiffness (conclusion 2)"),
    "mu0": MapCase("mu0", tuple(np.round(np.linspace(0.0, 0.2, 21), 4)),
                   _P.replace(friction="coulomb"), r"$\mu_0$ (Coulomb)",
                   "the mean friction coefficient, Coulomb law synchronous with the mesh "
                   "(conclusion 3)"),
    "bearing": MapCase("bearing", tuple(np.round(np.linspace(0.5, 2.0, 16), 4)), _P,
                       "bearing stiffness ratio",
                       "the four bearing stiffness ratios together (not given in the "
                       "paper; 1.1 assumed elsewhere, note 4)"),
}
#: the maps run on the ensemble engine (equal to the direct path to rounding, several
#: times faster on grids this fine: bench/)
MAP_FULL = dict(omegas=(1.0, 3.1, 281), values_every=1)
MAP_QUICK = dict(omegas=(1.0, 3.1, 36), values_every=4)


def map_settings(quick=False, n_omega=None, n_transient=None, n_points=None):
    """Returns (omegas, MapSettings, values stride) of the chapter-9 maps.

    Parameters
    ----------
    quick : bool
        The reduced resolution (36 frequencies, every 4th value, shorter runs).
    n_omega, n_transient, n_points : int or None
        Frequencies (>= 2), transient mesh periods (>= 1), section points (>= 2); None
        keeps the value for ``quick``.

    Returns
    -------
    (numpy.ndarray, MapSettings, int)
    """
    from ..services.maps import MapSettings
    cfg = MAP_QUICK if quick else MAP_FULL
    s = MapSettings(n_transient=300, n_points=24, lyap_transient=100, lyap_periods=200,
                    engine="auto") if quick else MapSettings(engine="auto")
    lo, hi, n = cfg["omegas"]
    if n_omega is not None:
        n = checks.integer("n_omega", n_omega, 2)
    changes = {}
    for name, value, minimum in (("n_transient", n_transient, 1), ("n_points", n_points, 2)):
        if value is not None:
            changes[name] = checks.integer(name, value, minimum)
    if changes:
        s = dataclasses.replace(s, **changes)
    return np.linspace(lo, hi, n), s, cfg["values_every"]


def regime_map(name, quick=False, scheduler=None, n_omega=None, n_transient=None,
               n_points=None):
    """Returns the :class:`gearmodel.services.maps.RegimeMap` of the named map (cached by rows),
    at the resolution of :func:`map_settings`."""
    from ..services import maps
    if name not in MAPS:
        raise ValueError(f"unknown map {name!r}; known: {', '.join(MAPS)}")
    mc = MAPS[name]
    omegas, s, every = map_settings(quick, n_omega, n_transient, n_points)
    values = np.array(mc.values)[::every]
    return maps.regime_map(mc.params, mc.axis, values, omegas, s, scheduler=scheduler)
