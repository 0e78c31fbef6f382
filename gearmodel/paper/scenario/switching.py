"""Branch switching at a period doubling (:func:`doubled`): the branch of 2k-periodic
orbits born at a period doubling of a k-periodic branch, on the engine's
:func:`gearmodel.dynamics.period_doubled_branch`. It lives here, not in
:mod:`gearmodel.orbits`, because every module of that package is hashed into the
results cache's keys of all orbit results (:data:`gearmodel.services.cache.ORBIT_SOURCES`):
a new module there would make every cached branch, basin and rotation cold."""

import math

import numpy as np

from ... import dynamics as dyn
from ...dynamics import checks as v
from ...dynamics.continuation_settings import check_settings
from ...model import layout as L
from ...model.gear import gear_jac, gear_rhs
from ...orbits import BRANCH_SETTINGS, BranchEvent, OrbitBranch
from ...orbits.forcing import (CLEARANCES, SURFACES, _model, per_mesh_period,
                               switching_surfaces)


def doubled(p, br, event, omega_end, settings=BRANCH_SETTINGS):
    """Returns the :class:`OrbitBranch` of 2k-periodic orbits born at the period-doubling
    ``event`` of the omega-branch ``br`` of k-periodic orbits, switched onto along the
    eigenvector of the multiplier -1 and continued from the event toward ``omega_end``
    (:func:`gearmodel.dynamics.period_doubled_branch`; the same map, steps per mesh
    period and switching surfaces as ``br``). The interval followed reaches 5% of its
    length past the event on the other side, where the first point off the event may
    lie.

    Parameters
    ----------
    p : GearParams
        The model ``br`` was continued on.
    br : OrbitBranch
        A branch continued in omega on the mesh map (``forcing="mesh"``), whose
        ``events`` hold ``event``.
    event : BranchEvent
        Of kind "period-doubling".
    omega_end : float > 0
        The end of the interval the new branch is followed in (!= ``event.value``).
    settings : ContinuationSettings
        Step control (default :data:`BRANCH_SETTINGS`); ``settings.ds`` is also the
        distance of the first point from the event.

    Returns
    -------
    OrbitBranch
        Of period ``2 br.k``; empty, with status "no doubled branch", "outside interval"
        or "step too small", when none is found.

    Raises
    ------
    ValueError
        If ``br`` is not an omega-branch of the mesh map, ``event`` is not a period
        doubling, or ``omega_end`` is not > 0 or equals the event's value.
    """
    p = _model(p)
    settings = check_settings(settings)
    if br.parameter != "omega" or br.forcing != "mesh":
        raise ValueError("br must be continued in 'omega' on the 'mesh' map, got "
                         f"{br.parameter!r} on {br.forcing!r}")
    if event.kind != "period-doubling":
        raise ValueError(f"event must be a period doubling, got {event.kind!r}")
    end = v.positive("omega_end", omega_end)
    if end == event.value:
        raise ValueError(f"omega_end must differ from the event's value {event.value!r}")
    pk = p.pack(event.value)
    w_lo = min(event.value, end)

    def p_of(u):
        q = pk.copy()
        q[L.OMEGA] = u
        return q

    def period(u):
        # an iterate of the corrector may stray to omega <= 0: keep the period finite
        return 2.0 * math.pi / max(abs(u), 1e-3 * w_lo)

    C, d = switching_surfaces()
    ev = dyn.Event(event.kind, event.value, np.asarray(event.x, float),
                   np.asarray(event.multipliers), 0, event.residual)
    # the first point off the event (on the hyperplane along the eigenvector) may lie a
    # little on the other side of the event's value: the interval reaches past it
    back = event.value - 0.05 * (end - event.value)
    out = dyn.period_doubled_branch(gear_rhs, gear_jac, ev, pk, p_of, back, end,
                                    period, br.n_steps, k=br.periods, settings=settings,
                                    bound=p.bound, switch=(C, d))
    m = 2 * br.periods
    per = np.array([per_mesh_period(mu, m) for mu in out.multipliers]) if out.values.size \
        else np.empty((0, 10), complex)
    events = tuple(BranchEvent(e.kind, float(e.value), e.x, e.multipliers,
                               per_mesh_period(e.multipliers, m), float(e.residual),
                               e.surface, SURFACES[e.surface] if e.surface >= 0 else "",
                               CLEARANCES[e.surface] if e.surface >= 0 else "", e.extreme)
                   for e in out.events)
    ext = out.extremes if out.extremes is not None else np.empty((0, 10, 2))
    return OrbitBranch("omega", out.values, out.x, out.multipliers, per, out.stable, events,
                       ext, out.status, np.nan, 2 * br.k, m, br.n_steps, "mesh",
                       p.to_dict())
