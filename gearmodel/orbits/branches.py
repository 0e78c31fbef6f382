"""Branches of periodic orbits of the gear model: :func:`continuation` in omega or in a
model parameter, on the engine's pseudo-arclength continuation
(:func:`gearmodel.dynamics.continuation`), with its transitions as :class:`BranchEvent`."""

import math
from dataclasses import dataclass, field

import numpy as np

from .. import api
from .. import dynamics as dyn
from ..dynamics import checks as v
from ..dynamics.continuation_settings import ContinuationSettings, check_settings
from ..model import layout as L
from ..model.gear import gear_jac, gear_rhs
from ..model.params import PAPER_X0
from .forcing import (CLEARANCES, SURFACES, _model, _periods, per_mesh_period,
                      switching_surfaces)

#: parameters that may be continued besides "omega": real fields packed into p
#: (the tooth numbers and t_pass change the forcing period and are excluded)
CONTINUABLE = tuple(sorted(set(L.FIELD_INDEX) - {"z1", "z2", "t_pass"})) + ("bearing",)
_BEARING = ("eta_px", "eta_py", "eta_gx", "eta_gy")
#: the default settings of :func:`continuation`: the engine's, with up to 2000 points
BRANCH_SETTINGS = ContinuationSettings(max_points=2000)


@dataclass(frozen=True)
class BranchEvent:
    """A transition on an :class:`OrbitBranch`: ``kind`` (fold, branch-point,
    period-doubling, neimark-sacker, grazing), the parameter ``value``, the section
    point ``x``, the ``multipliers`` (of the map over ``periods`` mesh periods) and
    ``multipliers_per_mesh_period``, ``residual`` (distance of the critical multiplier
    or extreme from its critical value), and for a grazing the ``surface`` index into
    :data:`SURFACES`, its name ``surface_name``, the ``clearance`` and ``extreme``
    ("min" or "max": which extreme of x_i -+ 1 along the orbit passes 0)."""
    kind: str
    value: float
    x: np.ndarray
    multipliers: np.ndarray
    multipliers_per_mesh_period: np.ndarray
    residual: float
    surface: int = -1
    surface_name: str = ""
    clearance: str = ""
    extreme: str = ""


@dataclass(frozen=True)
class OrbitBranch:
    """A continued branch of periodic orbits (:func:`continuation`).

    ``parameter`` its name; ``values`` (n,); ``x`` (n, 10); ``multipliers`` (n, 10) of the
    map over ``periods`` mesh periods; ``multipliers_per_mesh_period`` (n, 10) their
    principal ``periods``-th roots;
    ``stable`` (n,); ``events`` tuple of :class:`BranchEvent`; ``extremes`` (n, 10, 2)
    min and max of each x_i -+ 1 along each orbit; ``status`` why it stopped (as
    :class:`gearmodel.dynamics.Branch`); ``omega`` (the fixed frequency, or NaN when
    omega is continued); ``k``, ``periods``, ``n_steps``, ``forcing``, ``params``;
    ``guess`` where the first Newton started: "given", "transient" (the section point
    after the transient) or "paper's state" (the transient diverged: said, not silent).
    """
    parameter: str
    values: np.ndarray = field(repr=False)
    x: np.ndarray = field(repr=False)
    multipliers: np.ndarray = field(repr=False)
    multipliers_per_mesh_period: np.ndarray = field(repr=False)
    stable: np.ndarray = field(repr=False)
    events: tuple
    extremes: np.ndarray = field(repr=False)
    status: str
    omega: float
    k: int
    periods: int
    n_steps: int
    forcing: str
    params: dict = field(default_factory=dict)
    guess: str = "given"


def _parameter(parameter):
    """Returns the indices into ``p.pack`` of a continued parameter name."""
    if parameter == "omega":
        return [L.OMEGA]
    if parameter not in CONTINUABLE:
        raise ValueError(f"parameter must be 'omega' or one of {', '.join(CONTINUABLE)}; "
                         f"got {parameter!r}")
    names = _BEARING if parameter == "bearing" else (parameter,)
    return [L.FIELD_INDEX[nm] for nm in names]


def continuation(p, omega_start, omega_end=None, k=1, parameter="omega", omega=None,
                 x_guess=None, h_max=0.05, forcing="mesh", n_transient=600,
                 settings=BRANCH_SETTINGS, segments=1):
    """Returns an :class:`OrbitBranch`: the k-periodic orbits of the gear model continued
    in ``parameter`` from ``omega_start`` to ``omega_end`` (for a parameter other than
    omega these are its start and end values, at the fixed frequency ``omega``), with
    their multipliers, stability and transitions.

    Method: pseudo-arclength continuation of the fixed points of the RK4 map
    (:func:`gearmodel.dynamics.continuation`), the steps split at the ten dead-zone
    boundaries, with fold, period-doubling, Neimark-Sacker and grazing events located by
    test functions. A parameter other than omega is continued as u = lam / |end - start|
    so that ``settings.ds`` is a fraction of the interval. The number of steps per mesh
    period is fixed along the branch: ceil(T / h_max) at the lowest frequency.

    ``forcing`` defaults to "mesh" here (the first mesh period's map). Single shooting
    over the exact 30-period map works on stable and mildly unstable orbits but not on
    the strongly unstable ones past the branch's folds (the corrector converges linearly
    and the step falls to ``ds_min``); with ``segments`` equal to the periods shot over
    (one mesh period per segment, multiple shooting) the exact map is continued past
    them (:mod:`gearmodel.dynamics._multiple`).

    Parameters
    ----------
    p : GearParams
        The unperturbed model; its fields are the values not continued.
    omega_start, omega_end : float
        The interval of the continued parameter (start != end; ``omega_end`` is required).
    k : int >= 1
        Section period in mesh periods (default 1).
    parameter : str
        "omega" (default), a real GearParams field packed into the kernels' vector
        (:data:`CONTINUABLE`, e.g. "k_w", "mu0", "e_v") or "bearing" (the four bearing
        stiffness ratios together).
    omega : None or float > 0
        The fixed mesh frequency when ``parameter`` is not "omega" (required then).
    x_guess : None or (10,) array_like
        Guess of the first section point; default the brute-force section point after
        ``n_transient`` periods (:func:`gearmodel.poincare`).
    h_max : float > 0
        Largest RK4 step at the lowest frequency (default 0.05).
    forcing : {"mesh", "exact"}
        The map continued (default "mesh", see above).
    n_transient : int >= 0
        Mesh periods before the default guess (default 600).
    settings : ContinuationSettings
        Step control and tolerances of :func:`gearmodel.dynamics.continuation` (default
        :data:`BRANCH_SETTINGS`: the engine's defaults with ``max_points=2000``; e.g.
        ``BRANCH_SETTINGS.replace(ds_max=0.05)``).
    segments : int >= 1
        Segments of the orbit shot together (multiple shooting), a divisor of the
        periods shot over (``lcm(k, 30)`` with ``forcing="exact"`` on the paper's
        parameters, ``k`` with "mesh"); default 1, single shooting.

    Returns
    -------
    OrbitBranch

    Raises
    ------
    TypeError
        If ``settings`` is not a :class:`gearmodel.dynamics.ContinuationSettings`.
    ValueError
        If an argument is out of its range (naming it), or ``segments`` does not divide
        the periods shot over.
    """
    p = _model(p)
    settings = check_settings(settings)
    segments = v.integer("segments", segments, 1)
    if omega_end is None:
        raise ValueError("omega_end must be given (the end of the interval)")
    start = v.finite_real("omega_start", omega_start)
    end = v.finite_real("omega_end", omega_end)
    if start == end:
        raise ValueError(f"omega_end must differ from omega_start, got {start!r}")
    idx = _parameter(parameter)
    k, m = _periods(p, k, forcing)
    if m % segments:
        raise ValueError(f"segments must divide the {m} mesh periods shot over, got "
                         f"{segments!r}")
    if parameter == "omega":
        if min(start, end) <= 0:
            raise ValueError(f"omega_start and omega_end must be > 0, got {start!r}, "
                             f"{end!r}")
        w_lo = min(start, end)
        n = api.mesh_steps(w_lo, h_max)
        w0 = start
        base = p
        scale = 1.0
    else:
        if omega is None:
            raise ValueError(f"omega must be given to continue {parameter!r}")
        w0 = v.positive("omega", omega)
        n = api.mesh_steps(w0, h_max)
        names = _BEARING if parameter == "bearing" else (parameter,)
        # both ends must be valid values of the field (GearParams validates them)
        for val in (start, end):
            try:
                p.replace(**{nm: val for nm in names})
            except ValueError as exc:
                raise ValueError(f"omega_start/omega_end: {exc}") from None
        base = p.replace(**{nm: start for nm in names})
        scale = abs(end - start)
    pk = base.pack(w0)
    if x_guess is None:
        n_tr = -(-v.integer("n_transient", n_transient, 0) // m) * m
        x = api.poincare(base, w0, n_tr, 1, h_max=h_max)[0]
        guess = "transient"
        if not np.all(np.isfinite(x)):
            x, guess = PAPER_X0.copy(), "paper's state"
    else:
        x, guess = v.state("x_guess", x_guess, 10), "given"

    def p_of(u):
        q = pk.copy()
        for i in idx:
            q[i] = u * scale
        return q

    if parameter == "omega":
        def period(u):
            # an iterate of the corrector may stray to omega <= 0: keep the period finite
            return 2.0 * math.pi / max(abs(u), 1e-3 * w_lo)
    else:
        period = 2.0 * math.pi / w0
    C, d = switching_surfaces()
    br = dyn.continuation(gear_rhs, gear_jac, x, pk, p_of, start / scale, end / scale,
                          period, n, k=m, settings=settings, bound=p.bound, switch=(C, d),
                          segments=segments)
    values = br.values * scale
    per = np.array([per_mesh_period(mu, m) for mu in br.multipliers]) if values.size \
        else np.empty((0, 10), complex)
    events = tuple(BranchEvent(e.kind, float(e.value * scale), e.x, e.multipliers,
                               per_mesh_period(e.multipliers, m), float(e.residual),
                               e.surface, SURFACES[e.surface] if e.surface >= 0 else "",
                               CLEARANCES[e.surface] if e.surface >= 0 else "", e.extreme)
                   for e in br.events)
    ext = br.extremes if br.extremes is not None else np.empty((0, 10, 2))
    return OrbitBranch(parameter, values, br.x, br.multipliers, per, br.stable, events,
                       ext, br.status, np.nan if parameter == "omega" else w0, k, m, n,
                       forcing, p.to_dict(), guess)
