"""The paper's frequency axis fitted to a located bifurcation: :class:`AxisFit` and
:func:`located`.

The paper plots against an "w" whose relation to the model's w_h* it does not state
(model note 23); the book maps ``w = omega_ref * w_h*``. The scale is fitted to one
located event, not to a grid hit: the fold (saddle-node) at which the model's period-4
orbit is born, mapped onto the paper's first transition, 163.3 (claims B1/B2: one periodic
point below it, four above). The fold is the continued object of the baseline scenario
(:func:`gearmodel.paper.scenario.compute`: the period-4 attractor of the basin picture
continued down to its fold, located by the continuation's test function); where the
scenario's basins find no period-4 attractor (another model), the period-4 orbit of the
first genuine period-4 grid cell of the model's diagram is continued down to its fold
instead (a grid cell can look period-4 on a slowly spiralling period-1 orbit: that is
checked and skipped).
Where neither gives a fold the fit is ``source="none"`` with a NaN value: nothing falls
back to a default, and callers say so.
"""

import math
from dataclasses import dataclass

import numpy as np

from ..model import axis as model_axis
from ..model.params import GearParams
from ..services import cache

#: the paper's first transition (period-1 -> four points), the value the fold is mapped to
PAPER_VALUE = model_axis.PAPER_FIRST_TRANSITION
#: the period of the orbit whose birth is mapped onto :data:`PAPER_VALUE`
PERIOD = 4
#: how far below the first period-4 grid cell (w_h*) the diagram path continues the orbit
SPAN = 0.15
#: how near (backlash units) a period-1 or period-2 orbit lies to a continued period-4
#: point for the point to be that orbit, and the most period-4 cells a diagram tries
LOWER_TOL = 1e-2
MAX_CELLS = 8
#: the sources of a fit
SOURCES = ("located fold", "profiled", "none")


@dataclass(frozen=True)
class AxisFit:
    """The axis scale and what it is fitted to: ``value`` (omega_ref, NaN when
    ``source`` is "none"), ``source`` (one of :data:`SOURCES`), ``w_event`` (the event's
    w_h*, NaN without one), ``event`` (what the event is, in words), ``residual`` (the
    located test function's distance from its critical value) and ``branch`` (where the
    continued orbit came from: "scenario basins", "period-4 grid cell at w_h* = ..." or
    "")."""
    value: float
    source: str
    w_event: float
    event: str
    residual: float
    branch: str = ""

    def __post_init__(self):
        if self.source not in SOURCES:
            raise ValueError(f"source must be one of {SOURCES}, got {self.source!r}")

    @property
    def found(self):
        """Returns whether a located event fixes the scale.

        Returns
        -------
        bool
            ``source != "none"``.
        """
        return self.source != "none"

    def text(self):
        """Returns the fit in words (what the book prints beside the scale).

        Returns
        -------
        str
            E.g. "the axis scale omega_ref = 97.7341 maps the fold where the period-4 orbit
            is born, at w_h* = 1.6708603, onto the paper's 163.3", or the sentence saying
            that no period-4 fold was found.
        """
        if not self.found:
            return ("no period-4 fold is located for this model: the paper's axis has no "
                    "fitted scale (omega_ref undefined)")
        return (f"the axis scale omega_ref = {self.value:.4f} maps the {self.event}, at "
                f"w_h* = {self.w_event:.7f}, onto the paper's {PAPER_VALUE:g}")


NONE = AxisFit(float("nan"), "none", float("nan"), "", float("nan"))


def _birth_fold(branches):
    # the lowest-frequency fold of the period-4 branches: going up in frequency the orbit
    # appears there (a saddle-node pair is born), which is the paper's "four periodic
    # points from 163.3"
    folds = [e for br in branches if br.k == PERIOD for e in br.events if e.kind == "fold"]
    return min(folds, key=lambda e: e.value) if folds else None


def _fit(e, branch):
    return AxisFit(float(model_axis.fit_omega_ref(e.value)), "located fold", float(e.value),
                   f"fold where the period-{PERIOD} orbit is born", float(e.residual),
                   branch)


def from_branches(branches, branch="scenario basins"):
    """Returns the :class:`AxisFit` of continued branches: the lowest fold of their
    period-4 branches mapped onto 163.3, or the "none" fit without one.

    Parameters
    ----------
    branches : sequence of gearmodel.orbits.OrbitBranch
        E.g. a scenario's ``extra`` branches.
    branch : str
        Where the branches came from (:attr:`AxisFit.branch`).

    Returns
    -------
    AxisFit
    """
    e = _birth_fold(branches)
    return NONE if e is None else _fit(e, branch)


def _lower_period(params, w, x, h_max):
    # a fixed point of the 4-fold map may be a period-1 or period-2 orbit: a slowly
    # spiralling focus whose multipliers turn a quarter per mesh period looks period-4
    # on a grid cell's section points
    for k in (1, 2):
        o = cache.periodic_orbit(params, w, k=k, x_guess=x, h_max=h_max, forcing="mesh")
        if o.status == "converged" and np.max(np.abs(o.x - x)) <= LOWER_TOL:
            return k
    return 0


def from_diagram(params, d, span=SPAN, h_max=0.05, max_cells=MAX_CELLS):
    """Returns the :class:`AxisFit` found by continuing the period-4 orbit of the first
    period-4 grid cell of diagram ``d`` down to its fold (cached continuations), or the
    "none" fit when no such cell gives a fold.

    Method: the period-4 cells are taken in order of frequency (at most ``max_cells``);
    the orbit through a cell's first section point is continued as a fixed point of the
    4-fold mesh map ``span`` down; a continued orbit that is a period-1 or period-2 orbit
    (shooting that period from it converges within :data:`LOWER_TOL`) is not the
    period-4 orbit and the next cell is tried; the first fold of a genuine period-4
    branch fixes the scale. The mesh map freezes the eccentric terms over the four
    periods, so this fold agrees with the scenario's to about 1e-3 in w_h*.

    Parameters
    ----------
    params : GearParams
        The unperturbed model of the diagram.
    d : gearmodel.paper.study.Diagram
    span : float
        How far below the grid cell (w_h*) the orbit is continued, > 0.
    h_max : float
        The continuation's largest step.
    max_cells : int
        The most period-4 cells tried, >= 1.

    Returns
    -------
    AxisFit
    """
    if not (isinstance(span, (int, float)) and math.isfinite(span) and span > 0):
        raise ValueError(f"span must be a finite number > 0, got {span!r}")
    if isinstance(max_cells, bool) or not isinstance(max_cells, int) or max_cells < 1:
        raise ValueError(f"max_cells must be an integer >= 1, got {max_cells!r}")
    cells = [j for j, r in enumerate(d.regimes) if r.period == PERIOD][:max_cells]
    for j in cells:
        w = float(d.bif.omega[j])
        br = cache.continuation(params, w, max(w - span, 1e-3), k=PERIOD,
                                x_guess=np.asarray(d.bif.points[j][0]), h_max=h_max)
        if len(br.values) == 0 or _lower_period(params, w, np.asarray(br.x[0]), h_max):
            continue
        e = _birth_fold([br])
        if e is not None:
            return _fit(e, f"period-4 grid cell at w_h* = {w:.4f}")
    return NONE


def basin_branches(p, s, w_min=1.0, omega_basins=1.7, w_max=3.1):
    """Returns ``(basins, branches)`` of the bifurcation scenario of ``p``: the basin
    picture at ``omega_basins`` and each of its attractors of period > 1 continued
    ``s.span`` down and up (cached entries; :func:`gearmodel.paper.scenario.compute`
    takes its basins and extra branches from here).

    Parameters
    ----------
    p : GearParams
        The unperturbed model.
    s : gearmodel.paper.cases.ScenarioSettings
        The scenario's resolution (its basin grid, transient and span).
    w_min, omega_basins, w_max : float
        As for :func:`gearmodel.paper.scenario.compute` (its defaults).

    Returns
    -------
    basins : gearmodel.orbits.Basins or None
        None where the period-1 orbit the picture is built on is not finite (it
        diverged at ``w_min`` or at ``omega_basins``): no picture, no branches.
    branches : tuple of gearmodel.orbits.OrbitBranch
    """
    start = cache.periodic_orbit(p, w_min)
    if not np.all(np.isfinite(start.x)):
        return None, ()
    lower = cache.periodic_orbit(p, omega_basins, x_guess=start.x)
    if not np.all(np.isfinite(lower.x)):
        return None, ()
    grid = (np.linspace(0.5, 1.6, s.grid), np.linspace(-0.6, 0.6, s.grid))
    b = cache.basins(p, omega_basins, grid, x0=lower.x, n_transient=s.basin_transient)
    out = []
    for a in b.attractors:
        if a["period"] > 1:
            for end in (max(w_min, omega_basins - s.span), min(w_max, omega_basins + s.span)):
                out.append(cache.continuation(p, omega_basins, end, k=a["period"],
                                              x_guess=a["point"]))
    return b, tuple(out)


def scenario_branches(p, s, w_min=1.0, omega_basins=1.7, w_max=3.1):
    """Returns the extra branches of the bifurcation scenario of ``p``
    (:func:`basin_branches` without the basins).

    Parameters
    ----------
    p : GearParams
        The unperturbed model.
    s : gearmodel.paper.cases.ScenarioSettings
        The scenario's resolution.
    w_min, omega_basins, w_max : float
        As for :func:`basin_branches`.

    Returns
    -------
    tuple of gearmodel.orbits.OrbitBranch
    """
    return basin_branches(p, s, w_min, omega_basins, w_max)[1]


def located(params=None, quick=False, diagram=None, grid=None):
    """Returns the :class:`AxisFit` of a model: the scale mapping the located fold where
    its period-4 orbit is born onto the paper's 163.3.

    Method: the extra branches of the model's bifurcation scenario
    (:func:`scenario_branches` at the scenario's resolution of ``quick``, served from the
    results cache): the lowest fold of a period-4 branch. Without one, and given a
    ``diagram``, :func:`from_diagram` (the period-4 orbit of its first period-4 cell
    continued down to its fold). Otherwise the "none" fit (NaN value).

    Parameters
    ----------
    params : GearParams, optional
        The unperturbed model (default the paper's, :meth:`GearParams.paper`).
    quick : bool
        The scenario's reduced resolution.
    diagram : Diagram or callable, optional
        A diagram of ``params`` (or a function returning it, called only when needed) to
        fall back on.
    grid : int, optional
        The basin grid per side instead of the resolution's (the search's readings use a
        coarser one, :data:`gearmodel.paper.readings.reading.BASINS`).

    Returns
    -------
    AxisFit
    """
    from .cases import scenario_settings as settings
    p = GearParams.paper() if params is None else params
    if p.perturbed:
        raise ValueError("params must be an unperturbed model (the fold is a continued "
                         "orbit), got a perturbed one")
    fit = from_branches(scenario_branches(p, settings(quick, grid)))
    if not fit.found and diagram is not None:
        fit = from_diagram(p, diagram() if callable(diagram) else diagram)
    return fit
