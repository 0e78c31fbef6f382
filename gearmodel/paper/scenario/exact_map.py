"""The events of the exact map against those of the one-mesh-period surrogate
(:func:`exact_events`): the chapter's branches are continued on the first mesh
period's map ("mesh"), while the model's forcing repeats only after lcm(k, 30) mesh
periods ("exact", :mod:`gearmodel.orbits.forcing`). Every branch that holds an event of
the table of transitions is continued again over its whole interval on the exact map, by
multiple shooting with one segment per mesh period
(:func:`gearmodel.services.cache.continuation`, ``forcing="exact"``, ``segments`` the
periods shot over), which passes the folds where single shooting over 30 periods stalls,
and each event is set against the exact branch's nearest event of the same kind."""

import math

import numpy as np

from ...orbits import BRANCH_SETTINGS, forcing_periods
from ...services import cache

#: the continuation settings of the exact branches: the book's branch settings with the
#: arclength steps times sqrt(30) (the arclength norm weighs every segment's state, so
#: that the steps in the parameter stay those of the mesh branches)
STEP_SCALE = math.sqrt(30.0)
#: how far (w_h*) the exact branch's interval reaches past the mesh branch's extreme, so
#: that a fold of the exact map a little beyond the mesh map's is still passed
MARGIN = 0.002


def _interval(br):
    """(start, end) of the exact branch: from the mesh branch's first point, in the
    direction of its first step, to its extreme on that side plus :data:`MARGIN`."""
    start = float(br.values[0])
    down = br.values.size > 1 and br.values[1] < br.values[0]
    end = float(br.values.min()) - MARGIN if down else float(br.values.max()) + MARGIN
    return start, end


def exact_branch(p, br, settings=None):
    """Returns the exact map's :class:`gearmodel.orbits.OrbitBranch` continued by
    multiple shooting with one segment per mesh period (cached), from the first point of
    the mesh-map branch ``br`` in the direction of its first step, to :data:`MARGIN` past
    its extreme on that side (a branch that turns at a fold and comes back is followed
    back as far as the continuation's interval allows).

    Parameters
    ----------
    p : GearParams
    br : gearmodel.orbits.OrbitBranch
        A branch of the mesh map (``forcing="mesh"``), with at least one point.
    settings : gearmodel.ContinuationSettings, optional
        Default: :data:`gearmodel.orbits.BRANCH_SETTINGS` with ``ds``, ``ds_min`` and
        ``ds_max`` times :data:`STEP_SCALE`.

    Returns
    -------
    gearmodel.orbits.OrbitBranch
    """
    if br.values.size == 0:
        raise ValueError("br must have at least one point")
    if settings is None:
        b = BRANCH_SETTINGS
        settings = b.replace(ds=b.ds * STEP_SCALE, ds_min=b.ds_min * STEP_SCALE,
                             ds_max=b.ds_max * STEP_SCALE)
    periods = math.lcm(br.k, forcing_periods(p))
    start, end = _interval(br)
    return cache.continuation(p, start, end, k=br.k, x_guess=br.x[0], forcing="exact",
                              segments=periods, settings=settings)


def exact_events(p, rows, branches, settings=None):
    """Returns one dict per row of the table of transitions: its ``label``, ``kind``,
    ``k``, ``mesh`` (w_h*, the surrogate's), ``exact`` (the exact branch's nearest event
    of the same kind, NaN without one), ``status`` (the exact branch's continuation
    status), ``n`` (its points), ``folds`` (the folds it passed) and ``branch`` (the
    index in ``branches`` of the branch the event lies on).

    Parameters
    ----------
    p : GearParams
    rows : list of dict
        From :func:`~.transitions.transitions` (``event``, ``k``, ``label``).
    branches : sequence of OrbitBranch
        The branches the rows' events lie on (the period-1 branch and the extra ones).
    settings : gearmodel.ContinuationSettings, optional
        As for :func:`exact_branch`.

    Returns
    -------
    list of dict
    """
    where = {}
    for br in branches:
        for e in br.events:
            where.setdefault(id(e), br)
    exact = {}
    order = {id(br): i for i, br in enumerate(branches)}
    out = []
    for r in rows:
        e = r["event"]
        if id(e) not in where:
            raise ValueError(f"the event of row {r['label']!r} lies on none of the branches")
        br = where[id(e)]
        if id(br) not in exact:
            exact[id(br)] = exact_branch(p, br, settings)
        ex = exact[id(br)]
        same = [x.value for x in ex.events if x.kind == e.kind]
        near = min(same, key=lambda v: abs(v - e.value)) if same else float("nan")
        out.append(dict(label=r["label"], kind=e.kind, k=br.k, mesh=float(e.value),
                        exact=float(near), status=ex.status, n=int(ex.values.size),
                        folds=sum(x.kind == "fold" for x in ex.events),
                        branch=order[id(br)]))
    return out


def exact_table(found, omega_ref):
    """Returns the cells and header of the table comparing the two maps' events.

    Parameters
    ----------
    found : list of dict
        From :func:`exact_events`.
    omega_ref : float

    Returns
    -------
    cells : list of tuple
    header : tuple of str
    """
    cells = []
    for f in found:
        ok = np.isfinite(f["exact"])
        cells.append((f["label"], f["kind"], f"period-{f['k']}", f"{f['mesh']:.6f}",
                      f"{f['exact']:.6f}" if ok else "not found",
                      f"{(f['exact'] - f['mesh']) * omega_ref:+.3f}" if ok else "—",
                      f"{f['status']} ({f['n']} points)"))
    return cells, ("", "transition", "branch", "mesh map (w_h*)", "exact map (w_h*)",
                   "difference (paper axis)", "exact branch")


def exact_text(found, omega_ref):
    """Returns the sentence summing up the comparison: the folds the exact branches pass,
    how many events the exact map locates and their largest distance from the
    surrogate's, on the paper's axis; the branches that stopped before their interval's
    end and the events not located, when there are any.

    Parameters
    ----------
    found : list of dict
        From :func:`exact_events`.
    omega_ref : float

    Returns
    -------
    str
    """
    if not found:
        return "No transition of the table to compare."
    ok = [f for f in found if np.isfinite(f["exact"])]
    miss = [f["label"] for f in found if not np.isfinite(f["exact"])]
    per_branch = {f["branch"]: f for f in found}
    folds = sum(f["folds"] for f in per_branch.values())
    passes = f"passes {folds} fold{'s' if folds != 1 else ''}" if folds else \
        "passes no fold"
    out = ("Continued over each branch by multiple shooting (one segment per mesh "
           f"period), the exact map {passes}")
    if not ok:
        out += " and locates none of the events"
    else:
        worst = max(ok, key=lambda f: abs(f["exact"] - f["mesh"]))
        gap = abs(worst["exact"] - worst["mesh"]) * omega_ref
        out += (f" and locates {len(ok)} of the {len(found)} events; the largest distance "
                f"from the surrogate's is {gap:.2f} on the paper's axis ({worst['label']})")
    short = [f for f in per_branch.values() if f["status"] != "completed"]
    if short:
        out += "; stopped before the end of its interval: " + ", ".join(
            f"the branch of {f['label']} ({f['status']})" for f in short)
    if miss:
        out += "; not located: " + ", ".join(miss)
    return out + "."
