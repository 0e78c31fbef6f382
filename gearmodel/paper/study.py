"""The paper study's computations: a case's diagram under sweep settings, its summary,
the fitted frequency axis, the engines compared, the readings of a case, the regime maps.

The catalogue they run on (the named cases, the sweep settings, the maps) is
:mod:`gearmodel.paper.cases`; its names are re-exported here, so ``study.CASES``,
``study.settings`` and ``study.QUICK`` keep working. ``diagram(case, settings)`` returns
the bifurcation data, the exponent curve and the regimes, computed once and then read from
the cache (:mod:`gearmodel.services.cache`).
"""

import dataclasses
from dataclasses import dataclass

import numpy as np

from .. import api
from ..dynamics import checks
from . import analysis
from ..model import axis
from ..services import cache
from ..model.params import GearParams
from .cases import lookup
# the catalogue, re-exported: chapters and tests read it as study.CASES, study.settings ...
from .cases import (CASES, FULL, KINDS, MAP_FULL, MAP_QUICK, MAPS, QUICK,  # noqa: F401
                    SENS_FULL, SENS_QUICK, TPASS_FULL, TPASS_QUICK, Case, MapCase,
                    Settings, settings)

#: the gear model's chaos threshold (:data:`gearmodel.api.CHAOS_THRESHOLD`)
CHAOS_THRESHOLD = api.CHAOS_THRESHOLD

#: the sweeps' engine: the ensemble for every case (tabulated forcing,
#: :mod:`gearmodel.model.ensemble`, for the unperturbed ones; the forcing per lane,
#: :mod:`gearmodel.model.perturbed_lanes`, for the perturbed diagrams); equal to the direct
#: path to rounding (tests/model/; chapter 7 compares the two on diagrams)
ENGINE = "auto"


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
        """Returns the grid on the paper's axis.

        Returns
        -------
        numpy.ndarray
            w = omega_ref * w_h* at every frequency of the diagram.
        """
        return self.bif.omega * self.omega_ref


def case_params(case):
    """Returns the GearParams of a named case.

    Parameters
    ----------
    case : str
        A key of :data:`CASES`; ValueError naming the known cases otherwise.

    Returns
    -------
    GearParams
        ``CASES[case].params``.
    """
    return lookup(case).params


def diagram(case, s, lyapunov=True, n_transient=None, omega_ref=None, params=None,
            engine=ENGINE):
    """Returns the :class:`Diagram` of ``case`` under Settings ``s`` (cached).

    Parameters
    ----------
    case : str
        A key of :data:`CASES`; ValueError naming the known cases otherwise.
    s : Settings
        Frequency grid and sweep lengths.
    lyapunov : bool
        Also compute the exponent curve (else ``curve`` is None and the regimes are
        judged from the section points alone).
    n_transient : int, optional
        Overrides ``s.n_transient`` for the bifurcation sweep.
    omega_ref : float, optional
        The scale of the paper's axis; default ``params.omega_ref`` (chapters pass the
        fitted :func:`omega_ref`).
    params : GearParams, optional
        Overrides the case's parameters (the case still fixes the step bound).
    engine : {"auto", "ensemble", "direct"}
        As for :func:`gearmodel.bifurcation` (default :data:`ENGINE`).

    Returns
    -------
    Diagram
    """
    p = lookup(case).params if params is None else params
    h = step(case, s, p)
    ntr = s.n_transient if n_transient is None else n_transient
    seed = s.seed if p.perturbed else None
    curve = None
    lam = None
    if lyapunov:
        # one run for both where the lanes allow (the exponent's fiducial is the diagram's)
        bif, curve = cache.bifurcation_and_lyapunov(p, s.omegas, ntr, s.n_points,
                                                    s.lyap_transient, s.lyap_periods,
                                                    h_max=h, seed=seed, engine=engine)
        lam = curve.lam
    else:
        bif = cache.bifurcation(p, s.omegas, ntr, s.n_points, h_max=h, seed=seed,
                                engine=engine)
    regimes = bif.regimes(lam, chaos_threshold=CHAOS_THRESHOLD)
    return Diagram(case, bif, curve, regimes, omega_ref or p.omega_ref)


def diagrams(cases, s, omega_ref=None, params=None):
    """Returns the :class:`Diagram` of each case (cached), as :func:`diagram` computes it.

    Parameters
    ----------
    cases : sequence of str
        Keys of :data:`CASES`.
    s : Settings or sequence of Settings
        The settings of every case, or one per case.
    omega_ref : float, optional
        As for :func:`diagram`.
    params : sequence of GearParams, optional
        One per case, overriding the case's parameters (as for :func:`diagram`).

    Returns
    -------
    list of Diagram
        In the order of ``cases``.
    """
    ss = [s] * len(cases) if isinstance(s, Settings) else list(s)
    ps = [None] * len(cases) if params is None else list(params)
    if not len(ss) == len(ps) == len(cases):
        raise ValueError(f"settings and params must have one entry per case "
                         f"({len(cases)}), got {len(ss)} and {len(ps)}")
    return [diagram(c, sj, omega_ref=omega_ref, params=pj) for c, sj, pj in zip(cases, ss, ps)]


def descriptions(cases):
    """Returns what each case is (its :attr:`Case.description`), e.g. for panel titles.

    Parameters
    ----------
    cases : sequence of str
        Keys of :data:`CASES`; ValueError naming the known cases otherwise.

    Returns
    -------
    list of str
    """
    return [lookup(c).description for c in cases]


def chaotic_fraction(d, threshold=CHAOS_THRESHOLD):
    """Returns the fraction of a diagram's frequencies whose maximal exponent is above
    :data:`CHAOS_THRESHOLD`, among those where the exponent is finite.

    A frequency whose trajectory diverges has no attractor and its exponent is NaN: it is
    neither chaotic nor regular, so it is left out of the denominator rather than counted
    as "not chaotic" (which would make a case that diverges over half the range look half
    as chaotic as its attractors are). This is the fraction the claims on chaos "over the
    whole range" (K3, C4, S3) judge, and every chapter prints the same one; how much of
    the grid diverges is reported separately (the "diverged" column of :func:`summary`).

    Parameters
    ----------
    d : Diagram
        With an exponent curve (``diagram(..., lyapunov=True)``).
    threshold : float, optional
        The chaos threshold (default :data:`CHAOS_THRESHOLD`; the claims' rules may move
        it).

    Returns
    -------
    float
        In [0, 1]; NaN when no frequency has a finite exponent.
    """
    lam = np.asarray(d.curve.lam)
    finite = lam[np.isfinite(lam)]
    if finite.size == 0:
        return float("nan")
    return float(np.mean(finite > threshold))


def _band(d, end):
    return analysis.w_text(analysis.chaotic_band(d.paper_omega, d.regimes)[end])


#: the columns :func:`summary` can report for a diagram, with how each is computed (a
#: frequency not found on the grid reads :data:`gearmodel.paper.analysis.NONE_FOUND`)
SUMMARY_COLUMNS = {
    "first period-4": lambda d: analysis.w_text(analysis.first_period(d.paper_omega,
                                                                      d.regimes, 4)),
    "first chaos": lambda d: _band(d, 0),
    "last chaos": lambda d: _band(d, 1),
    "chaotic fraction": lambda d: f"{chaotic_fraction(d):.2f}",
    "periodic fraction": lambda d: f"{np.mean([r.period > 0 for r in d.regimes]):.2f}",
    "diverged": lambda d: int(d.bif.diverged.sum()),
}


def summary(diagrams, columns, names=None):
    """Returns one row ``(name, value, ...)`` per :class:`Diagram`, the values of
    ``columns`` (on the paper's frequency axis, chaos as in the regimes: exponent above
    :data:`CHAOS_THRESHOLD`; the chaotic fraction is :func:`chaotic_fraction`).

    Parameters
    ----------
    diagrams : sequence of Diagram
    columns : sequence of str
        Keys of :data:`SUMMARY_COLUMNS`; ValueError naming the known ones otherwise.
    names : sequence of str, optional
        The first cell of each row (default: each diagram's case name); a chapter that
        computes a case with its own parameters names the row after them. One per
        diagram (ValueError otherwise).

    Returns
    -------
    list of tuple
        ``(name, value of columns[0], value of columns[1], ...)``, the values as text
        except "diverged" (an int).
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
    Settings ``s`` (both cached).

    Parameters
    ----------
    case : str
        A key of :data:`CASES`.
    s : Settings
        Frequency grid and sweep lengths.
    tol : float
        Section points are "the same" when they differ by at most ``tol`` relative to
        the largest |x| of the direct diagram.

    Returns
    -------
    dict
        ``n`` (frequencies), ``status_equal``, ``labels_differ`` (regime labels that
        differ); over the frequencies the direct path finds periodic: ``periodic``,
        ``same`` (points equal within ``tol``), ``max_point_diff`` and ``max_lam_diff``
        among those, and ``others`` as (w_h*, period, point difference, lambda direct,
        lambda ensemble).
    """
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


def perturbed_engine_comparison(case, s, tol=1e-8):
    """Returns a dict comparing the lanes and the direct path on the perturbed ``case``
    under Settings ``s`` (both cached; the same seed, so the same noise).

    Parameters
    ----------
    case : str
        A perturbed case of :data:`CASES`.
    s : Settings
        Frequency grid, sweep lengths and seed.
    tol : float
        A frequency's section points are "the same" when they differ by at most ``tol``
        relative to the largest |x| of the direct diagram.

    Returns
    -------
    dict
        ``n`` (frequencies), ``status_equal``, ``same`` (frequencies whose points are the
        same), ``spread`` (direct, ensemble): the median over the frequencies of the
        standard deviation of x10 at the section, the noise spread chapter 5 reads.
    """
    dd, de = (diagram(case, s, lyapunov=False, engine=e) for e in ("direct", "ensemble"))
    a, b = dd.bif.points, de.bif.points
    d = np.abs(a - b)
    d[np.isnan(a) & np.isnan(b)] = 0.0      # diverged on both: the same
    diff = np.max(d, axis=(1, 2)) / float(np.nanmax(np.abs(a)))
    spread = tuple(float(np.nanmedian(np.nanstd(x[:, :, 9], axis=1))) for x in (a, b))
    return dict(n=int(s.omegas.size), status_equal=dd.bif.status == de.bif.status,
                same=int(np.sum(diff <= tol)), spread=spread)


#: the axis a diagram without a period-4 grid point fell back to when the committed search
#: was judged (``GearParams.omega_ref`` of that code; the search's file records it)
GRID_CELL_FALLBACK = 97.43

#: the source of a grid-cell axis: fitted to a period-4 grid point, or the fallback
GRID_CELL, FALLBACK = "grid cell", "fallback"


def grid_cell_omega_ref(d, fallback=None):
    """Returns (omega_ref, w_h*, source): the scale mapping the diagram's first period-4
    grid point onto the paper's 163.3 (claims B1/B2), the "grid cell" axis rule.

    Parameters
    ----------
    d : Diagram
    fallback : float, optional
        The axis without a period-4 grid point (a coarse grid can miss the narrow window);
        default None: ``GearParams.omega_ref``.

    Returns
    -------
    (float, float, str)
        The scale, the w_h* of the first period-4 grid point (NaN without one) and the
        source, :data:`GRID_CELL` (fitted) or :data:`FALLBACK` (``fallback`` returned).
    """
    w4 = analysis.first_period(d.bif.omega, d.regimes, 4)
    if not np.isfinite(w4):
        return (GearParams().omega_ref if fallback is None else float(fallback)), w4, FALLBACK
    return axis.fit_omega_ref(w4), w4, GRID_CELL


def omega_ref(quick=False):
    """Returns the omega_ref of the book: the scale mapping the located fold where the
    baseline's period-4 orbit is born onto the paper's 163.3
    (:func:`gearmodel.paper.axis.located`, cached).

    Parameters
    ----------
    quick : bool
        Locate it on the reduced-resolution scenario.

    Returns
    -------
    float
        ``located(case_params("baseline"), quick).value``; NaN when no fold is located
        (the caller says so: :attr:`gearmodel.paper.axis.AxisFit.source` is "none").
    """
    from .axis import located      # axis imports this module
    return located(case_params("baseline"), quick).value


def readings(p, s=None, h_max=None):
    """Returns a one-line statement of the consequential readings of ``p`` (and sweep
    lengths of ``s``), for figure captions.

    Parameters
    ----------
    p : GearParams
    s : Settings, optional
        Adds the step bound, transient, section points and frequencies of the sweep.
    h_max : float, optional
        The step bound to state instead of ``s.h_max`` (a case's own).

    Returns
    -------
    str
        The readings separated by "; ": k_w and its mode, bearing ratios, e_v*, mean mesh
        stiffness, friction (mu0 and passage time), signs and eccentric factors,
        sampling, the perturbations if any, then the sweep.
    """
    bits = [f"k_w = {p.k_w:g} ({p.kw_mode})",
            f"bearing ratios {p.eta_px:g}/{p.eta_py:g}/{p.eta_gx:g}/{p.eta_gy:g}",
            f"e_v* = {p.e_v:g}", f"mean mesh stiffness {p.eta_h:g}",
            f"friction {p.friction}" + (f" (mu0 = {p.mu0:g}" + (
                f", t = {p.t_pass:g})" if p.t_pass > 0 else ", synchronous with the mesh)")
                if p.friction != "none" else ""),
            f"signs {p.mesh_sign}, eccentric {p.eccentric}",
            f"{p.sampling} sampling"]
    if p.perturbed:
        hold = f" over windows <= {p.noise_hold:g}" if p.noise_mode == "held" else ""
        bits.append(f"perturbed ({p.noise_mode}{hold}; sd of delta_F* {p.sigma_F:g})")
    if s is not None:
        bits.append(f"h <= {h_max or s.h_max:g}, {s.n_transient} transient periods, "
                    f"{s.n_points} points, {s.n_omega} frequencies")
    return "; ".join(bits)


def step(case, s, p=None):
    """Returns the step bound of a case under settings ``s``: the case's own, or the
    settings', and never more than a tenth of a friction passage time.

    Parameters
    ----------
    case : str
        A key of :data:`CASES`; ValueError naming the known cases otherwise.
    s : Settings
    p : GearParams, optional
        The parameters run (default the case's); their ``t_pass`` bounds the step.

    Returns
    -------
    float
        ``min(h, p.t_pass / 10)`` if ``p.t_pass > 0``, else ``h``, with ``h`` the case's
        ``h_max`` or, when that is None, ``s.h_max``.
    """
    c = lookup(case)
    p = c.params if p is None else p
    h = c.h_max or s.h_max
    return min(h, p.t_pass / 10) if p.t_pass > 0 else h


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
        The w_h* grid, the sweep settings (ensemble engine) and the stride through the
        map's values.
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
    """Returns the :class:`gearmodel.services.maps.RegimeMap` of the named map (cached by
    rows), at the resolution of :func:`map_settings`.

    Parameters
    ----------
    name : str
        A key of :data:`MAPS`; ValueError naming the known maps otherwise.
    quick : bool
        The reduced resolution of :func:`map_settings`.
    scheduler : str or None
        "serial", "local", a scheduler address, or None for the default, as for
        :func:`gearmodel.services.maps.regime_map`.
    n_omega, n_transient, n_points : int or None
        As for :func:`map_settings`.

    Returns
    -------
    gearmodel.services.maps.RegimeMap
    """
    from ..services import maps
    if name not in MAPS:
        raise ValueError(f"unknown map {name!r}; known: {', '.join(MAPS)}")
    mc = MAPS[name]
    omegas, s, every = map_settings(quick, n_omega, n_transient, n_points)
    values = np.array(mc.values)[::every]
    return maps.regime_map(mc.params, mc.axis, values, omegas, s, scheduler=scheduler)
