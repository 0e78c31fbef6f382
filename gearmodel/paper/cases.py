"""The paper study's catalogue: the named parameter cases of every chapter, the sweep
settings and the two-parameter maps, defined once so that chapters and the scorecard share
(cached) results.

A case is a :class:`Case` (what it is, its :class:`GearParams`, the largest step it needs);
a :class:`Settings` holds the frequency grid and the transient/averaging lengths; a
:class:`MapCase` is one regime map of chapter 9. This module only names things: the
computations on them are in :mod:`gearmodel.paper.study`, which re-exports these names.
"""

import dataclasses
from dataclasses import dataclass

import numpy as np

from ..dynamics import checks
from ..model.params import GearParams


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
        """Returns the frequency grid.

        Returns
        -------
        numpy.ndarray
            The ``n_omega`` equally spaced w_h* from ``w_min`` to ``w_max``.
        """
        return np.linspace(self.w_min, self.w_max, self.n_omega)

    def coarser(self, factor):
        """Returns settings with ``factor`` times fewer frequencies.

        Parameters
        ----------
        factor : int
            Keep every ``factor``-th frequency of the grid (same end points when
            ``factor`` divides ``n_omega - 1``).

        Returns
        -------
        Settings
            ``(n_omega - 1) // factor + 1`` frequencies, every other field unchanged.
        """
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

#: sweep kind -> (full, quick) settings, for :func:`settings`
KINDS = {"main": (FULL, QUICK), "sensitivity": (SENS_FULL, SENS_QUICK),
         "tpass": (TPASS_FULL, TPASS_QUICK)}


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
        The kind's own object (:data:`FULL`, :data:`QUICK`, ...) when nothing is
        overridden, else a copy with the overrides.
    """
    if kind not in KINDS:
        raise ValueError(f"kind must be one of {', '.join(KINDS)}; got {kind!r}")
    s = KINDS[kind][1 if quick else 0]
    changes = {}
    for name, value, minimum in (("n_omega", n_omega, 2), ("n_transient", n_transient, 1),
                                 ("n_points", n_points, 2), ("seed", seed, 0)):
        if value is not None:
            changes[name] = checks.integer(name, value, minimum)
    return dataclasses.replace(s, **changes) if changes else s


@dataclass(frozen=True)
class Case:
    """One named case of the study: what it is, its parameters and the largest step it
    needs (None: the sweep settings' own ``h_max``)."""
    description: str
    params: GearParams
    h_max: float = None


_P = GearParams.paper()
_PP = GearParams.paper_perturbed()

#: name -> :class:`Case`
CASES = {
    "baseline": Case("no perturbation, k_w = 0 (fig. 6)", _P),
    "kw_0.248": Case("k_w = 0.248 as an amplitude (fig. 13)", _P.replace(k_w=0.248)),
    "kw_0.32": Case("k_w = 0.32 as an amplitude (fig. 20)", _P.replace(k_w=0.32)),
    "kw_0.248_phase": Case("k_w = 0.248 as a phase (literal formula)",
                           _P.replace(k_w=0.248, kw_mode="phase")),
    "kw_0.32_phase": Case("k_w = 0.32 as a phase (literal formula)",
                          _P.replace(k_w=0.32, kw_mode="phase")),
    "coulomb": Case("Coulomb friction, mu0 = 0.05, switching with the mesh (fig. 22)",
                    _P.replace(friction="coulomb")),
    "coulomb_t0.054": Case("Coulomb, passage time t = 0.054 (middle of [0.05, 0.0581])",
                           _P.replace(friction="coulomb", t_pass=0.054), 0.0054),
    "coulomb_t0.0795": Case("Coulomb, passage time t = 0.0795 (middle of [0.0581, 0.1009], "
                            "fig. 30)", _P.replace(friction="coulomb", t_pass=0.0795),
                            0.00795),
    "coulomb_mu0.991": Case("Coulomb with the literal S_avg = 0.991 as mu0",
                            _P.replace(friction="coulomb", mu0=0.991)),
    "smoothed": Case("smoothed Coulomb, mu0 = 0.05, kappa = 50 (fig. 32)",
                     _P.replace(friction="smoothed")),
    "smoothed_t0.0549": Case("smoothed Coulomb, t = 0.0549 (middle of [0.05, 0.0597])",
                             _P.replace(friction="smoothed", t_pass=0.0549), 0.00549),
    "smoothed_t0.0759": Case("smoothed Coulomb, t = 0.0759 (middle of [0.0597, 0.0921], "
                             "fig. 39)", _P.replace(friction="smoothed", t_pass=0.0759),
                             0.00759),
    "perturbed": Case("all section-3.4 perturbations", _PP),
    "sigmaF_0.01": Case("section-3.4 perturbations with delta_F* ~ N(0, 0.01^2) (fig. 47)",
                        _PP.replace(sigma_F=0.01)),
    "sigmaF_0.12": Case("section-3.4 perturbations with delta_F* ~ N(0, 0.12^2) (fig. 48)",
                        _PP.replace(sigma_F=0.12)),
    "bearing_0.8": Case("bearing stiffness ratio 0.8", _P.replace(bearing=0.8)),
    "bearing_1.5": Case("bearing stiffness ratio 1.5", _P.replace(bearing=1.5)),
    "ev_0.5": Case("e_v* = 0.5 (= e_v / b_c)", _P.replace(e_v=0.5)),
    "mesh_mean_1.0": Case("mean mesh stiffness ratio 1.0", _P.replace(eta_h=1.0)),
    "literal_signs": Case("signs and eccentric factors as printed",
                          _P.replace(mesh_sign="literal", eccentric="literal")),
    "nearest": Case("fixed h = 0.05, nearest-step sampling (the paper's literal scheme)",
                    _P.replace(sampling="nearest")),
}


def lookup(name):
    """Returns the :class:`Case` of a name of :data:`CASES`.

    Parameters
    ----------
    name : str
        A key of :data:`CASES`.

    Returns
    -------
    Case
        ValueError naming the known cases for any other name.
    """
    if name not in CASES:
        raise ValueError(f"unknown case {name!r}; known: {', '.join(CASES)}")
    return CASES[name]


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
                       "paper; 1.1 assumed elsewhere, a reading of the model page)"),
}
#: the maps run on the ensemble engine (equal to the direct path to rounding, several
#: times faster on grids this fine: bench/)
MAP_FULL = dict(omegas=(1.0, 3.1, 281), values_every=1)
MAP_QUICK = dict(omegas=(1.0, 3.1, 36), values_every=4)


@dataclass(frozen=True)
class ScenarioSettings:
    """The resolution of the scenario chapter: ``n_omega`` frequencies of the carried
    sweeps with ``n_transient`` mesh periods and ``n_points`` samples each; the basin
    grid ``grid`` x ``grid`` with ``basin_transient`` periods; ``rotation_omegas`` and
    their ``rotation_transient``/``rotation_points``; ``span`` the half-width of the
    interval over which the extra attractors' branches are continued; the locking scan
    runs ``lock_span`` into the torus side of each Neimark–Sacker point every
    ``lock_step`` (:func:`gearmodel.paper.scenario.lock_scan_omegas`)."""
    n_omega: int
    n_transient: int
    n_points: int
    grid: int
    basin_transient: int
    rotation_omegas: tuple
    rotation_transient: int
    rotation_points: int
    span: float = 0.15
    lock_step: float = 0.001
    lock_span: float = 0.1


#: the scenario's full and quick resolutions
SCENARIO_FULL = ScenarioSettings(211, 600, 40, 80, 3000, tuple(np.round(np.linspace(1.798, 1.84, 8), 4)),
                3000, 3000)
SCENARIO_QUICK = ScenarioSettings(71, 300, 30, 24, 3000, tuple(np.round(np.linspace(1.798, 1.84, 5), 4)),
                 1500, 1500, lock_step=0.005)


def scenario_settings(quick=False, grid=None):
    """Returns the :class:`ScenarioSettings` of the scenario chapter.

    Parameters
    ----------
    quick : bool
        The reduced resolution (:data:`SCENARIO_QUICK`) instead of :data:`SCENARIO_FULL`.
    grid : None or int
        The basin grid per side instead of the resolution's (None: the resolution's).

    Returns
    -------
    ScenarioSettings
    """
    s = SCENARIO_QUICK if quick else SCENARIO_FULL
    return s if grid is None else dataclasses.replace(s, grid=grid)
