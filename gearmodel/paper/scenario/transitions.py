"""What the continued branches and the sweeps of the scenario show over frequency: the
table of transitions (:func:`transitions`, one row per fold, period doubling,
Neimark–Sacker point or grazing), its selections (:func:`of_kind`, :func:`ns_turns`),
the intervals of stability, a branch's last pass through a frequency and the regimes of a
sweep in a band."""

import numpy as np

from .crossings import critical_multiplier
from ...viz.scenario import EVENT_STYLE


def last_pass(br, omega):
    """Returns the section point of the branch's last pass through ``omega``, linearly
    interpolated between the two branch points around it (None if the branch never
    reaches ``omega``). Past the second fold of the period-1 branch this is the orbit
    that loses mesh contact, the one a Neimark-Sacker point destabilises.

    Parameters
    ----------
    br : OrbitBranch
        A branch continued in omega.
    omega : float

    Returns
    -------
    None or numpy.ndarray, shape (10,)
    """
    w = np.asarray(br.values)
    hit = np.nonzero((w[:-1] - omega) * (w[1:] - omega) <= 0)[0]
    if hit.size == 0:
        return None
    i = hit[-1]
    t = 0.0 if w[i + 1] == w[i] else (omega - w[i]) / (w[i + 1] - w[i])
    return (1 - t) * br.x[i] + t * br.x[i + 1]


def transitions(sc, omega_ref):
    """Returns the rows of the table of transitions of the scenario's period-1 branch and
    its extra branches (:func:`transition_rows`).

    Parameters
    ----------
    sc : Scenario
    omega_ref : float
        The paper's axis per unit w_h*.

    Returns
    -------
    list of dict
    """
    return transition_rows((sc.branch,) + sc.extra, omega_ref)


def transition_rows(branches, omega_ref):
    """Returns the rows of the table of transitions, sorted by frequency: dicts with
    ``kind``, ``branch`` ("period-k"), ``omega`` (w_h*), ``paper`` (omega_ref * omega),
    ``detail`` (the critical multiplier's angle per mesh period for a Neimark-Sacker
    point, the surface for a grazing) and ``event`` (the
    :class:`gearmodel.orbits.BranchEvent`). An event found twice (the extra branches
    continued both ways from one point: same kind, period, surface and frequency to
    1e-6) is listed once.

    Parameters
    ----------
    branches : sequence of OrbitBranch
        The branches, the period-1 branch first.
    omega_ref : float
        The paper's axis per unit w_h*.

    Returns
    -------
    list of dict
    """
    rows = []
    for br in branches:
        for e in br.events:
            if any(r["kind"] == e.kind and r["k"] == br.k and abs(r["omega"] - e.value) < 1e-6
                   and r["event"].surface == e.surface for r in rows):
                continue
            mu, _, mod, turns = critical_multiplier(e)
            if e.kind == "neimark-sacker":
                detail = f"|mu| = {mod:.6f}, angle {turns:.4f} turns per mesh period"
            elif e.kind == "grazing":
                detail = (f"{e.clearance} clearance ({e.surface_name}, {e.extreme}); "
                          f"largest |mu| = {mod:.4f}")
            elif e.kind in ("fold", "period-doubling", "branch-point"):
                detail = f"mu = {mu.real:.6f}" + (f" (period-{br.k} map)" if br.k > 1 else "")
            else:
                detail = ""
            rows.append(dict(kind=e.kind, k=br.k, branch=f"period-{br.k}",
                             omega=float(e.value), paper=float(e.value * omega_ref),
                             detail=detail, event=e, mu=mu, modulus=mod, turns=turns))
    rows.sort(key=lambda r: r["omega"])
    for i, r in enumerate(rows, 1):
        r["label"] = f"{EVENT_STYLE[r['kind']][1]}{i}"
    return rows


def branch_rows(br, omega_ref):
    """Returns the transitions of one branch as :func:`transition_rows` (sorted,
    labelled), without the extra branches.

    Parameters
    ----------
    br : OrbitBranch
    omega_ref : float

    Returns
    -------
    list of dict
    """
    return transition_rows((br,), omega_ref)


def stable_intervals(br):
    """Returns the intervals [a, b] of the continued parameter over which the branch
    ``br`` is stable (consecutive stable points; the ends are computed points).

    Parameters
    ----------
    br : OrbitBranch

    Returns
    -------
    list of (float, float)
    """
    out = []
    i = 0
    st = np.asarray(br.stable, dtype=bool)
    while i < st.size:
        if st[i]:
            j = i
            while j + 1 < st.size and st[j + 1]:
                j += 1
            out.append((float(min(br.values[i], br.values[j])),
                        float(max(br.values[i], br.values[j]))))
            i = j + 1
        else:
            i += 1
    return out


def of_kind(rows, kind, k=1):
    """Returns the rows of :func:`transitions` of one ``kind`` on the period-``k``
    branches, in their order (by frequency).

    Parameters
    ----------
    rows : list of dict
        From :func:`transitions`.
    kind : str
        An event kind ("fold", "period-doubling", "neimark-sacker", "grazing").
    k : int, optional
        The branches' period in mesh periods (default 1).

    Returns
    -------
    list of dict
    """
    return [r for r in rows if r["kind"] == kind and r["k"] == k]


def ns_turns(rows):
    """Returns the angle, in turns per mesh period, of the critical multiplier at the
    first Neimark–Sacker point of the period-1 branch (None without one).

    Parameters
    ----------
    rows : list of dict
        From :func:`transitions`.

    Returns
    -------
    float or None
    """
    ns1 = of_kind(rows, "neimark-sacker")
    return (abs(np.angle(ns1[0]["event"].multipliers_per_mesh_period[0])) / (2 * np.pi)
            if ns1 else None)


def band_regimes(sw, lo, hi, omega_ref):
    """Returns ``{label: count}`` of the regimes (:meth:`gearmodel.Bifurcation.regimes`,
    from the section points alone; "period-n" written "period-q" with its period q) of
    a sweep's frequencies in [lo, hi] on the paper's axis.

    Parameters
    ----------
    sw : gearmodel.Bifurcation
        A diagram or a carried sweep.
    lo, hi : float
        The band on the paper's axis.
    omega_ref : float

    Returns
    -------
    dict
    """
    out = {}
    w = sw.omega * omega_ref
    for wj, r in zip(w, sw.regimes()):
        if lo <= wj <= hi:
            key = f"period-{r.period}" if r.label in ("period-1", "period-n") else r.label
            out[key] = out.get(key, 0) + 1
    return out
