"""The events of the exact map against those of the one-mesh-period surrogate
(:func:`exact_events`): the chapter's branches are continued on the first mesh
period's map ("mesh"), while the model's forcing repeats only after lcm(k, 30) mesh
periods ("exact", :mod:`gearmodel.orbits.forcing`). Around every event of the table of
transitions the exact map is continued again by single shooting over a short window
from the event's point (:func:`gearmodel.services.cache.continuation`,
``forcing="exact"``), and the same event is located on it."""

import math

import numpy as np

from ...orbits import BRANCH_SETTINGS
from ...services import cache
from .crossings import event_steps

#: the half-width of the window around each event (w_h*) and the window's step
HALF, DS = 0.004, 0.002


def _window(br, e, i, half):
    """The (start, end) of the window around event e (step i of br): across the event,
    and for a fold from the side where the branch exists."""
    if e.kind == "fold":
        s = 1.0 if br.values[i] > e.value else -1.0
        return e.value + s * half, e.value - s * half
    return e.value - half, e.value + half


def exact_events(p, rows, branches, half=HALF, ds=DS):
    """Returns one dict per row of the table of transitions: its ``label``, ``kind``,
    ``k``, ``mesh`` (w_h*, the surrogate's), ``exact`` (the exact map's nearest event of
    the same kind in the window, NaN without one), ``status`` (the window's
    continuation status) and ``n`` (its points).

    Parameters
    ----------
    p : GearParams
    rows : list of dict
        From :func:`~.transitions.transitions` (``event``, ``k``, ``label``).
    branches : sequence of OrbitBranch
        The branches the rows' events lie on (the period-1 branch and the extra ones).
    half : float > 0
        The window's half-width (w_h*, default :data:`HALF`).
    ds : float > 0
        The window's continuation step (default :data:`DS`).

    Returns
    -------
    list of dict
    """
    if not half > 0 or not ds > 0:
        raise ValueError(f"half and ds must be > 0, got {half!r}, {ds!r}")
    where = {}
    for br in branches:
        for e, i in zip(br.events, event_steps(br)):
            where.setdefault(id(e), (br, i))
    # near a fold the state moves fast against omega: the step may grow past ds
    settings = BRANCH_SETTINGS.replace(ds=ds, ds_max=5 * ds, max_points=120)
    out = []
    for r in rows:
        e = r["event"]
        br, i = where[id(e)]
        a, b = _window(br, e, i, half)
        h = 2 * math.pi / (min(a, b) * br.n_steps) * (1 - 1e-9)
        ex = cache.continuation(p, a, b, k=br.k, x_guess=e.x, h_max=h, forcing="exact",
                                settings=settings)
        same = [x.value for x in ex.events if x.kind == e.kind]
        near = min(same, key=lambda v: abs(v - e.value)) if same else float("nan")
        out.append(dict(label=r["label"], kind=e.kind, k=br.k, mesh=float(e.value),
                        exact=float(near), status=ex.status, n=int(ex.values.size)))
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
                      f["status"]))
    return cells, ("", "transition", "branch", "mesh map (w_h*)", "exact map (w_h*)",
                   "difference (paper axis)", "exact window")


def exact_text(found, omega_ref):
    """Returns the sentence summing up the comparison: how many events the exact map
    locates and their largest distance from the surrogate's, on the paper's axis.

    Parameters
    ----------
    found : list of dict
        From :func:`exact_events`.
    omega_ref : float

    Returns
    -------
    str
    """
    ok = [f for f in found if np.isfinite(f["exact"])]
    miss = [f["label"] for f in found if not np.isfinite(f["exact"])]
    if not ok:
        return "The exact map locates none of the events in its windows."
    worst = max(ok, key=lambda f: abs(f["exact"] - f["mesh"]))
    gap = abs(worst["exact"] - worst["mesh"]) * omega_ref
    out = (f"The exact map locates {len(ok)} of the {len(found)} events; the largest "
           f"distance from the surrogate's is {gap:.2f} on the paper's axis "
           f"({worst['label']})")
    if miss:
        out += "; not located: " + ", ".join(miss)
    return out + "."
