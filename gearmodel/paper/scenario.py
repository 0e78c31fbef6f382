"""The bifurcation scenario of a chapter (notebooks/10_scenario.py): the continued
period-1 branch over the book's frequency range, the period-k branches of the extra
attractors a basin picture finds, carried up/down sweeps (hysteresis), rotation numbers
on the torus past the Neimark-Sacker point, the table of every transition, and their
figures. Everything is computed with :mod:`gearmodel.orbits` (via ``gearmodel``)."""

import math
from dataclasses import dataclass

import matplotlib.pyplot as plt
import numpy as np

from .. import api, orbits
from ..services import cache
from . import study
from ..api import X10

#: the marker and the short label of each kind of transition on the figures
EVENT_STYLE = {"fold": ("v", "F"), "period-doubling": ("s", "PD"),
               "neimark-sacker": ("o", "NS"), "grazing": ("D", "G"),
               "branch-point": ("x", "BP")}
#: what each kind of transition means, for the table
EVENT_MEANING = {
    "fold": "fold (saddle-node): a multiplier +1; the branch turns, a jump with hysteresis",
    "period-doubling": "period doubling: a multiplier -1",
    "neimark-sacker": "Neimark-Sacker: a complex pair crosses |mu| = 1 (a torus)",
    "grazing": "grazing: the orbit touches a clearance boundary (contact lost or regained)",
    "branch-point": "branch point",
}


@dataclass(frozen=True)
class Settings:
    """The resolution of the scenario chapter: ``n_omega`` frequencies of the carried
    sweeps with ``n_transient`` mesh periods and ``n_points`` samples each; the basin
    grid ``grid`` x ``grid`` with ``basin_transient`` periods; ``rotation_omegas`` and
    their ``rotation_transient``/``rotation_points``; ``span`` the half-width of the
    interval over which the extra attractors' branches are continued; the locking scan
    runs ``lock_span`` into the torus side of each Neimark–Sacker point every
    ``lock_step`` (:func:`lock_scan_omegas`)."""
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


#: the full and the quick resolutions
FULL = Settings(211, 600, 40, 80, 3000, tuple(np.round(np.linspace(1.798, 1.84, 8), 4)),
                3000, 3000)
QUICK = Settings(71, 300, 30, 24, 3000, tuple(np.round(np.linspace(1.798, 1.84, 5), 4)),
                 1500, 1500, lock_step=0.005)


def settings(quick=False):
    """Returns the :class:`Settings` of the chapter.

    Parameters
    ----------
    quick : bool
        The reduced resolution (:data:`QUICK`) instead of :data:`FULL`.

    Returns
    -------
    Settings
    """
    return QUICK if quick else FULL


@dataclass(frozen=True)
class Scenario:
    """:func:`compute`'s result: the period-1 ``branch`` (an
    :class:`gearmodel.orbits.OrbitBranch`), the ``extra`` branches (tuple of
    OrbitBranch: each extra attractor of the basin picture continued down and up),
    the carried sweeps ``up`` and ``down`` (:class:`gearmodel.Bifurcation`), the
    ``basins`` (:class:`gearmodel.orbits.Basins`) at ``omega_basins``, the
    ``rotations`` (tuple of :class:`gearmodel.orbits.Rotation`) and the ``params``."""
    branch: object
    extra: tuple
    up: object
    down: object
    basins: object
    omega_basins: float
    rotations: tuple
    params: object
    lock_scan: tuple = ()


def compute(p, s, w_min=1.0, w_max=3.1, omega_basins=1.7):
    """Returns the :class:`Scenario` of the model ``p`` on [w_min, w_max].

    Method: the period-1 branch is continued from ``w_min`` to ``w_max``
    (:func:`gearmodel.continuation`, the mesh-period map); the basins at
    ``omega_basins`` (:func:`gearmodel.basins` on the (delta, delta') plane, the other
    components those of the period-1 orbit continued from ``w_min``); every attractor of
    period > 1 found there is continued with its period ``s.span`` down and up; the
    carried sweeps (:func:`gearmodel.sweep_carried`) run over ``s.n_omega`` frequencies
    from the paper's initial state; the rotation numbers
    (:func:`gearmodel.rotation_numbers`) at ``s.rotation_omegas``: the period-1 orbit
    is shot from the branch's last pass through each frequency (:func:`last_pass`) and
    the run starts :data:`OFFSET` off it in delta (on the torus born at the
    Neimark-Sacker point, not on whatever the paper's initial state reaches); the same
    at the frequencies of the locking scan (:func:`lock_scan_omegas`). Every
    one of these is served from the results cache when stored
    (:mod:`gearmodel.services.cache`: keyed by the parameters, the settings and the
    code version), so a warm rebuild recomputes none of them.

    Parameters
    ----------
    p : GearParams
        The unperturbed model.
    s : Settings
        The resolution (:func:`settings`).
    w_min, w_max : float
        The frequency range (w_h*; default the book's 1.0 - 3.1).
    omega_basins : float
        The frequency of the basin picture (default 1.7, between the folds).

    Returns
    -------
    Scenario
    """
    branch = cache.continuation(p, w_min, w_max)
    start = cache.periodic_orbit(p, w_min)
    lower = cache.periodic_orbit(p, omega_basins, x_guess=start.x)
    grid = (np.linspace(0.5, 1.6, s.grid), np.linspace(-0.6, 0.6, s.grid))
    b = cache.basins(p, omega_basins, grid, x0=lower.x, n_transient=s.basin_transient)
    extra = []
    for a in b.attractors:
        if a["period"] > 1:
            for end in (max(w_min, omega_basins - s.span), min(w_max, omega_basins + s.span)):
                extra.append(cache.continuation(p, omega_basins, end, k=a["period"],
                                                 x_guess=a["point"]))
    omegas = np.linspace(w_min, w_max, s.n_omega)
    up = cache.sweep_carried(p, omegas, "up", n_transient=s.n_transient,
                              n_points=s.n_points)
    down = cache.sweep_carried(p, omegas, "down", n_transient=s.n_transient,
                                n_points=s.n_points)
    rot = rotation_scan(p, branch, s.rotation_omegas, s)
    scan = rotation_scan(p, branch, lock_scan_omegas(branch, s), s)
    return Scenario(branch, tuple(extra), up, down, b, float(omega_basins), rot, p, scan)


#: the offset in delta from the unstable period-1 orbit of the rotation-number runs
OFFSET = 1e-3


def _rotations(p, branch, omegas, s):
    """The rotation numbers at ``omegas``, each from a state OFFSET off the period-1
    orbit shot from the branch's last pass (the brute-force runs together on lanes)."""
    x0s, guesses = [], []
    for w in omegas:
        o = cache.periodic_orbit(p, w, x_guess=last_pass(branch, w))
        x0 = None
        if o.converged:
            x0 = o.x.copy()
            x0[8] += OFFSET
        x0s.append(x0)
        guesses.append(o.x if o.converged else None)
    return cache.rotation_numbers(p, omegas, x0=x0s, x_guess=guesses,
                                  n_transient=s.rotation_transient,
                                  n_points=s.rotation_points)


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
    """Returns the rows of the table of transitions, sorted by frequency: dicts with
    ``kind``, ``branch`` ("period-k"), ``omega`` (w_h*), ``paper`` (omega_ref * omega),
    ``detail`` (the critical multiplier's angle per mesh period for a Neimark-Sacker
    point, the surface for a grazing) and ``event`` (the
    :class:`gearmodel.orbits.BranchEvent`). An event found twice (the extra branches
    continued both ways from one point: same kind, period, surface and frequency to
    1e-6) is listed once.

    Parameters
    ----------
    sc : Scenario
    omega_ref : float
        The paper's axis per unit w_h*.

    Returns
    -------
    list of dict
    """
    rows = []
    for br in (sc.branch,) + sc.extra:
        for e in br.events:
            if any(r["kind"] == e.kind and r["k"] == br.k and abs(r["omega"] - e.value) < 1e-6
                   and r["event"].surface == e.surface for r in rows):
                continue
            if e.kind == "neimark-sacker":
                turns = abs(np.angle(e.multipliers_per_mesh_period[0])) / (2 * np.pi)
                detail = f"angle {turns:.4f} turns per mesh period"
            elif e.kind == "grazing":
                detail = f"{e.clearance} clearance ({e.surface_name}, {e.extreme})"
            elif e.kind == "fold":
                detail = f"mu = {e.multipliers[0].real:.6f}"
            else:
                detail = ""
            rows.append(dict(kind=e.kind, k=br.k, branch=f"period-{br.k}",
                             omega=float(e.value), paper=float(e.value * omega_ref),
                             detail=detail, event=e))
    rows.sort(key=lambda r: r["omega"])
    for i, r in enumerate(rows, 1):
        r["label"] = f"{EVENT_STYLE[r['kind']][1]}{i}"
    return rows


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


def _section_points(p, br, i):
    """Returns the k section points (k, 10) of point i of a period-k branch."""
    if br.k == 1:
        return br.x[i:i + 1]
    return api.poincare(p, float(br.values[i]), 0, br.k, x0=br.x[i])


def _draw_branch(ax, p, br, omega_ref, color, label):
    st = np.asarray(br.stable, dtype=bool)
    y = np.array([_section_points(p, br, i)[:, X10] for i in range(br.values.size)])
    w = br.values * omega_ref
    first = True
    for j in range(y.shape[1]):
        for i in range(w.size - 1):
            ls = "-" if (st[i] and st[i + 1]) else "--"
            ax.plot(w[i:i + 2], y[i:i + 2, j], ls, color=color, lw=1.3,
                    label=label if first else None)
            first = False


def _draw_events(ax, rows, omega_ref):
    ylo, yhi = ax.get_ylim()
    for r in rows:
        e = r["event"]
        m, _ = EVENT_STYLE[r["kind"]]
        ax.plot(r["paper"], e.x[X10], m, color="C3", ms=6, mfc="none", mew=1.4, zorder=5)
        ax.annotate(r["label"], (r["paper"], e.x[X10]), xytext=(3, 6),
                    textcoords="offset points", fontsize=7, color="C3")
    ax.set_ylim(ylo, yhi)


def scenario_figure(sc, bif, omega_ref):
    """Returns figure 6a redrawn: (a) the brute-force diagram ``bif`` (grey) with the
    continued branches over it (stable solid, unstable dashed) and every transition
    marked and labelled as in :func:`transitions`; (b) the up (red) and down (blue)
    carried sweeps with the same branches.

    Parameters
    ----------
    sc : Scenario
    bif : gearmodel.Bifurcation
        The brute-force diagram (every frequency from the paper's initial state).
    omega_ref : float

    Returns
    -------
    matplotlib.figure.Figure
    """
    from ..viz import plotting
    rows = transitions(sc, omega_ref)
    fig, (a, b) = plt.subplots(2, 1, figsize=(7.5, 7.6), sharex=True)
    plotting.bifurcation(a, bif, omega_ref, color="0.6", size=0.3,
                         title="(a) brute force (grey) and continued branches")
    for ax, sweeps in ((a, ()), (b, ((sc.up, "C3", "up"), (sc.down, "C0", "down")))):
        for sw, col, lab in sweeps:
            w = np.repeat(sw.omega * omega_ref, sw.points.shape[1])
            ax.scatter(w, sw.points[:, :, X10].ravel(), s=0.6, color=col, label=f"{lab} sweep",
                       rasterized=True)
        _draw_branch(ax, sc.params, sc.branch, omega_ref, "k", "period-1 branch")
        for k, br in enumerate(sc.extra):
            _draw_branch(ax, sc.params, br, omega_ref, "C2",
                         f"period-{br.k} branch" if k == 0 else None)
        _draw_events(ax, rows, omega_ref)
        ax.set_ylabel(plotting.SYMBOLS[X10])
    b.set_title("(b) carried sweeps: up (red) and down (blue)")
    b.set_xlabel(plotting.OMEGA_LABEL)
    a.legend(loc="upper left", fontsize=7, markerscale=4)
    b.legend(loc="upper left", fontsize=7, markerscale=4)
    return fig


def rotation_figure(sc, omega_ref, ns_turns=None):
    """Returns the rotation-number figure: (a) the rotation number per mesh period at
    each frequency of ``sc.rotations`` (filled: the section points turn around the
    unstable period-1 orbit), with the Neimark-Sacker angle ``ns_turns`` as a dashed
    line; (b) the section points of the first frequency in the (delta, delta') plane
    around the orbit.

    Parameters
    ----------
    sc : Scenario
    omega_ref : float
    ns_turns : None or float
        The critical multiplier's angle per mesh period at the Neimark-Sacker point.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from ..viz import plotting
    fig, (a, b) = plt.subplots(1, 2, figsize=(7.5, 3.4))
    w = np.array([r.omega for r in sc.rotations]) * omega_ref
    rho = np.array([abs(r.rho) for r in sc.rotations])
    ok = np.array([winds(r) for r in sc.rotations])
    a.plot(w[ok], rho[ok], "o", color="C1", label="on a circle around the orbit")
    if (~ok).any():
        a.plot(w[~ok], rho[~ok], "o", mfc="none", color="0.5",
               label="not on a circle around it")
    if ns_turns is not None:
        a.axhline(ns_turns, ls="--", color="k", lw=0.8, label="NS angle")
    a.set_xlabel(plotting.OMEGA_LABEL)
    a.set_ylabel("|rotation number| (turns / mesh period)")
    a.set_title("(a) rotation number")
    a.legend(fontsize=7)
    r0 = sc.rotations[0]
    if np.all(np.isfinite(r0.points)):
        b.plot(r0.points[:, 8], r0.points[:, 9], ".", ms=0.8, color="C1")
    b.plot(r0.orbit.x[8], r0.orbit.x[9], "k+", ms=8, label="unstable period-1 orbit")
    b.set_xlabel(plotting.SYMBOLS[8])
    b.set_ylabel(plotting.SYMBOLS[9])
    b.set_title(f"(b) section at $\\omega$ = {r0.omega * omega_ref:.1f}")
    b.legend(fontsize=7)
    return fig


def basin_figure(sc, omega_ref):
    """Returns the basin picture: the attractor reached from each initial (delta,
    delta') of the grid, one colour per attractor (black: diverged), its section points
    marked.

    Parameters
    ----------
    sc : Scenario
    omega_ref : float

    Returns
    -------
    matplotlib.figure.Figure
    """
    from matplotlib.colors import ListedColormap

    from ..viz import plotting
    b = sc.basins
    n = len(b.attractors)
    cmap = ListedColormap(["k"] + [f"C{i}" for i in range(n)])
    fig, ax = plt.subplots(figsize=(6.0, 4.6))
    du = (b.u[1] - b.u[0]) / 2 if b.u.size > 1 else 0.5
    dv = (b.v[1] - b.v[0]) / 2 if b.v.size > 1 else 0.5
    ax.imshow(b.labels + 1, origin="lower", cmap=cmap, vmin=-0.5, vmax=n + 0.5,
              extent=(b.u[0] - du, b.u[-1] + du, b.v[0] - dv, b.v[-1] + dv),
              aspect="auto", interpolation="nearest")
    for a in b.attractors:
        pts = a["points"]
        ax.plot(pts[:, 8], pts[:, 9], "w*", ms=9, mec="k",
                label=None)
        ax.plot([], [], "s", color=f"C{a['label']}",
                label=f"period-{a['period']} ({100 * a['count'] / b.labels.size:.0f}%)")
    ax.set_xlim(b.u[0] - du, b.u[-1] + du)
    ax.set_ylim(b.v[0] - dv, b.v[-1] + dv)
    ax.set_xlabel(plotting.SYMBOLS[8] + " at t = 0")
    ax.set_ylabel(plotting.SYMBOLS[9] + " at t = 0")
    ax.set_title(f"basins at $\\omega_h^*$ = {sc.omega_basins:g} "
                 f"($\\omega$ = {sc.omega_basins * omega_ref:.1f})")
    ax.legend(fontsize=7, loc="upper right")
    return fig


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


def winds(rotation, min_turns=1e-2, min_ratio=0.02):
    """Returns True when the section points of a :class:`gearmodel.orbits.Rotation`
    lie on a circle around its unstable period-1 orbit: status "ok", |rho| >
    ``min_turns`` (a rotation number near 0: the attractor reached does not encircle
    the orbit) and the smallest distance from the orbit at least ``min_ratio`` times
    the largest (points that pass close to the orbit are still leaving it, or lie on
    something other than a circle around it).

    Parameters
    ----------
    rotation : gearmodel.orbits.Rotation
    min_turns : float
        The least |rho| that counts as winding (default 0.01 turn per mesh period).
    min_ratio : float
        The least min/max ratio of the distances from the orbit (default 0.02).

    Returns
    -------
    bool
    """
    r = np.asarray(rotation.radius, dtype=float)
    if rotation.status != "ok" or not abs(rotation.rho) > min_turns or r.size == 0 \
            or not np.all(np.isfinite(r)):
        return False
    return bool(r.min() >= min_ratio * r.max())


def branch_figure(br, p, title):
    """Returns the figure of one continued branch over omega (the PNG of
    ``gearmodel continue``): x10 of its section points on the paper's axis, stable
    solid, unstable dashed, each transition marked and named in the legend.

    Parameters
    ----------
    br : gearmodel.orbits.OrbitBranch
        A branch continued in omega.
    p : GearParams
        Its parameters (``omega_ref`` gives the paper's axis).
    title : str

    Returns
    -------
    matplotlib.figure.Figure
    """
    from ..viz import plotting
    fig, ax = plt.subplots()
    _draw_branch(ax, p, br, p.omega_ref, "k", f"period-{br.k} branch")
    seen = set()
    for e in br.events:
        m, short = EVENT_STYLE[e.kind]
        ax.plot(e.value * p.omega_ref, e.x[X10], m, color="C3", ms=7, mfc="none", mew=1.4,
                label=None if e.kind in seen else e.kind)
        seen.add(e.kind)
        ax.annotate(f"{short} {e.value * p.omega_ref:.1f}", (e.value * p.omega_ref,
                                                              e.x[X10]),
                    xytext=(3, 6), textcoords="offset points", fontsize=7, color="C3")
    ax.set_xlabel(plotting.OMEGA_LABEL)
    ax.set_ylabel(plotting.SYMBOLS[X10])
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=7)
    return fig


def branch_rows(br, omega_ref):
    """Returns the transitions of one branch as :func:`transitions` rows (sorted,
    labelled), without the extra branches.

    Parameters
    ----------
    br : OrbitBranch
    omega_ref : float

    Returns
    -------
    list of dict
    """
    return transitions(Scenario(br, (), None, None, None, float("nan"), (), None), omega_ref)


def cases_figure(panels, omega_ref):
    """Returns the small multiples of figures 13a, 22a, 32a (or any cases) redrawn: in
    each panel a brute-force diagram (grey) with the case's continued period-1 branch
    (stable solid, unstable dashed) and its transitions marked and labelled as in
    :func:`branch_rows`.

    Parameters
    ----------
    panels : sequence of (title, bif, branch, params)
        The brute-force :class:`gearmodel.Bifurcation`, the period-1
        :class:`gearmodel.orbits.OrbitBranch` and the GearParams of each panel.
    omega_ref : float

    Returns
    -------
    matplotlib.figure.Figure
    """
    from ..viz import plotting
    fig, axes = plt.subplots(len(panels), 1, figsize=(7.5, 3.0 * len(panels)), sharex=True,
                             squeeze=False)
    for ax, (title, bif, br, p) in zip(axes[:, 0], panels):
        plotting.bifurcation(ax, bif, omega_ref, color="0.6", size=0.3, title=title)
        _draw_branch(ax, p, br, omega_ref, "k", "period-1 branch")
        _draw_events(ax, branch_rows(br, omega_ref), omega_ref)
        ax.set_ylabel(plotting.SYMBOLS[X10])
    axes[-1, 0].set_xlabel(plotting.OMEGA_LABEL)
    return fig


#: the paper's band of claim B2 ("four periodic points"), on its axis
B2_LO, B2_HI = 163.3, 186.5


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


def claims_markdown(sc, rows, bif, omega_ref, omega_basins):
    """Returns the Markdown section "What this means for the paper's claims": hysteresis,
    the torus, and claims B2, B4 and B7 read from the scenario, every number computed and
    every sentence worded only as the numbers support it.

    Parameters
    ----------
    sc : Scenario
        From :func:`compute`.
    rows : list of dict
        Its transitions (:func:`transitions`).
    bif : gearmodel.api.Bifurcation
        The brute-force diagram of the same model (figure 6a).
    omega_ref : float
        The paper's axis scale, w = omega_ref * w_h*.
    omega_basins : float
        The w_h* of the basin picture.

    Returns
    -------
    str
    """
    ref, w_basins = omega_ref, omega_basins
    folds1 = of_kind(rows, "fold")
    ns1 = of_kind(rows, "neimark-sacker")
    graze1 = of_kind(rows, "grazing")
    turns = ns_turns(rows)
    four = [r for r in rows if r["k"] > 1]
    four_fold = [r for r in four if r["kind"] == "fold"]
    four_pd = [r for r in four if r["kind"] == "period-doubling"]
    stable1 = stable_intervals(sc.branch)
    winding = [r for r in sc.rotations if winds(r)]
    near_quarter = min((abs(abs(r.rho) - 0.25) for r in winding), default=float("nan"))
    quarter = [c for c in locking_facts(sc, rows)["counts"].get(4, []) if c["p"] == 1]
    b4 = {name: band_regimes(sw, 190.0, 213.0, ref)
          for name, sw in (("brute force", bif), ("up", sc.up), ("down", sc.down))}
    div = sum(s == "diverged" for sw in (bif, sc.up, sc.down) for s in sw.status)
    last = stable1[-1] if stable1 else (float("nan"), float("nan"))
    if len(folds1) >= 2:
        between = (sc.up.omega > folds1[0]["omega"]) & (sc.up.omega < folds1[-1]["omega"])
        apart = np.abs(sc.up.points[:, -1, 9] - sc.down.points[:, -1, 9]) > 1e-2


    def w(x):
        """A frequency on the paper's axis, one decimal."""
        return f"{x * ref:.1f}"


    lines = []
    if len(folds1) >= 2:
        lines.append(
            f"* **Hysteresis.** The period-1 branch folds at $\\omega$ = {w(folds1[0]['omega'])} "
            f"and {w(folds1[-1]['omega'])}: between them a full-contact orbit and an orbit "
            f"that loses mesh contact coexist (the full-contact orbit grazes the mesh "
            f"clearance at {w(graze1[0]['omega']) if graze1 else '—'}); the up and down "
            f"sweeps of figure S1b end more than 0.01 apart in $x_{{10}}$ at "
            f"{np.sum(apart & between)} of their {np.sum(between)} frequencies there.")
    if ns1:
        lines.append(
            f"* **Torus.** The contact-loss orbit loses stability at a Neimark–Sacker point "
            f"at $\\omega$ = {w(ns1[0]['omega'])} (angle {turns:.4f} turns per mesh "
            f"period) and regains it at a second one at "
            f"{w(ns1[-1]['omega'])}; the last interval on which the computed branch is "
            f"stable is {w(last[0])}–{w(last[1])}.")
    if four_fold:
        pd_text = (f" and loses its stability by a period doubling at $\\omega$ = "
                   f"{w(four_pd[0]['omega'])}" if four_pd else "")
        inside = four_fold[0]["paper"] <= B2_LO <= (four_pd[0]["paper"] if four_pd else np.inf)
        torus_text = (f"the two period-1 orbits it coexists with are still stable there (the torus "
                      f"appears only at {w(ns1[0]['omega'])})" if ns1 and
                      ns1[0]["paper"] > B2_LO else "")
        lines.append(
            f"* **B2 (“four periodic points” for {B2_LO} < $\\omega$ < {B2_HI}).** The "
            f"model's period-4 orbit is an attractor of its own: it is born at a fold at "
            f"$\\omega$ = {four_fold[0]['paper']:.1f}{pd_text}. The paper's "
            f"{B2_LO} lies {'inside' if inside else 'outside'} that interval, and "
            f"{torus_text}: the period-4 band is not a 1:4 locking on a torus"
            + (f"; and the paper's band runs on to {B2_HI}, "
               f"{B2_HI - four_pd[0]['paper']:.1f} past the period doubling"
               if four_pd and four_pd[0]["paper"] < B2_HI else "")
            + ". On the torus "
            f"past the Neimark–Sacker point, "
            + (f"the locking scan finds 1/4 locked at {len(quarter[0]['windows'])} "
               f"window(s) (section “Locked windows on the torus”)."
               if quarter and quarter[0]["windows"] else
               f"the locking scan finds no 1:4 window (closest |rho - 1/4| = "
               f"{quarter[0]['closest'] if quarter else near_quarter:.1e}; section "
               f"“Locked windows on the torus”)."))
    else:
        lines.append(f"* **B2.** The basins at $\\omega_h^*$ = {w_basins:g} find no attractor "
                     f"of period > 1, so no period-q branch is continued here.")
    lines.append(
        "* **B4 (“nine periodic points” for 190 < $\\omega$ < 213).** In that band the regimes "
        "read from the section points are: " + "; ".join(
            f"{name} " + (", ".join(f"{k} {v}" for k, v in sorted(c.items())) or "no frequency")
            for name, c in b4.items())
        + (f". No stable period-1 orbit exists between the Neimark–Sacker points "
           f"({w(ns1[0]['omega'])}–{w(ns1[-1]['omega'])}), which contain the band."
           if len(ns1) >= 2 and ns1[0]["paper"] < 190.0 and ns1[-1]["paper"] > 213.0 else "."))
    lines.append(
        f"* **B7 (divergence for $\\omega$ > 264.7).** The period-1 branch is stable from "
        f"{w(last[0])} to {w(last[1])}, and {div} of the "
        f"{bif.omega.size + 2 * sc.up.omega.size} runs of figure S1 diverge"
        + (": the model has a stable, bounded orbit where the paper reports divergence."
           if last[0] * ref < 264.7 < last[1] * ref else "."))
    return "## What this means for the paper's claims\n\n" + "\n".join(lines)


def case_branches(cases, quick, omega_ref):
    """Returns ``(panels, rows)`` for figure S4 and table S2: for each ``(case, figure)``
    of ``cases``, the brute-force diagram of the study case with its continued period-1
    branch over w_h* 1.0-3.1 (:func:`gearmodel.orbits.continuation`), and the branch's
    transitions.

    Parameters
    ----------
    cases : sequence of (str, str)
        Study case names (:data:`gearmodel.paper.cases.CASES`) and the paper's figure each
        redraws.
    quick : bool
        The book's reduced resolution for the diagrams.
    omega_ref : float
        The paper's axis scale.

    Returns
    -------
    panels : list of (str, Bifurcation, OrbitBranch, GearParams)
        For :func:`cases_figure`.
    rows : dict
        Case name -> the branch's rows (:func:`branch_rows`).
    """
    panels, case_rows = [], {}
    for case, fig_no in cases:
        pc = study.case_params(case)
        brc = cache.continuation(pc, 1.0, 3.1)
        dc = study.diagram(case, study.settings(quick), lyapunov=False)
        panels.append((f"figure {fig_no}: {study.CASES[case].description}", dc.bif, brc, pc))
        case_rows[case] = branch_rows(brc, omega_ref)
    return panels, case_rows


# --------------------------------------------------------------------------------------
# locked windows on the torus

#: the repetition tolerance of :func:`locked_ratio`, relative to the circle's size: a
#: p/q-locked attractor still settling after the run passes; a quasi-periodic circle
#: whose rotation number drifts measurably from p/q does not
LOCK_TOL = 0.05

def rotation_scan(p, branch, omegas, s):
    """Returns the :class:`gearmodel.orbits.Rotation` at each of ``omegas``, each run
    started :data:`OFFSET` off the period-1 orbit shot from the branch's last pass
    (as the rotation numbers of :func:`compute`; cached), the brute-force runs of all
    of them together on the ensemble lanes (:func:`gearmodel.rotation_numbers`).

    Parameters
    ----------
    p : GearParams
    branch : OrbitBranch
        The period-1 branch (its last pass through each frequency is the guess).
    omegas : sequence of float
    s : Settings
        ``rotation_transient`` and ``rotation_points`` are used.

    Returns
    -------
    tuple of Rotation
    """
    return tuple(_rotations(p, branch, [float(w) for w in omegas], s))


def lock_scan_omegas(branch, s):
    """Returns the frequencies of the locking scan: from the first Neimark–Sacker point of
    the period-1 ``branch`` ``s.lock_span`` up, and from its last one ``s.lock_span`` down
    (the sides on which the branch is unstable and a torus can exist), every
    ``s.lock_step`` in w_h*.

    Parameters
    ----------
    branch : OrbitBranch
        The period-1 branch continued in omega.
    s : Settings

    Returns
    -------
    numpy.ndarray
        Increasing, rounded to 1e-6 (so that cache keys are stable).
    """
    ns = sorted(e.value for e in branch.events if e.kind == "neimark-sacker")
    if not ns:
        return np.array([])
    n = int(round(s.lock_span / s.lock_step))
    parts = [ns[0] + s.lock_step * np.arange(1, n + 1)]
    if len(ns) > 1:
        parts.append(ns[-1] - s.lock_step * np.arange(n, 0, -1))
    return np.unique(np.round(np.concatenate(parts), 6))


def locked_ratio(rotation, max_q=30, rel_tol=LOCK_TOL):
    """Returns ``(p, q)`` when the attractor of a :class:`gearmodel.orbits.Rotation` is
    locked at the rational rotation number p/q (q <= ``max_q``), else None.

    Method: a p/q-locked circle carries a period-q orbit of the mesh-period section,
    i.e. (with the eccentric forcing) a fixed point of the L = lcm(q, Z)-fold map, Z =
    the forcing period of the orbit. The candidate p/q is the rational with q <= max_q
    nearest |rho|; the attractor is locked when it winds (:func:`winds`) and its section
    points, over the second half of the run, repeat after L mesh periods to
    ``rel_tol`` times their largest distance from the orbit. This does not depend on the
    precision of rho (about 1 / n_points on a quasi-periodic circle).

    Parameters
    ----------
    rotation : gearmodel.orbits.Rotation
    max_q : int
        The largest denominator tried (default 30).
    rel_tol : float
        The repetition tolerance relative to the circle's size (default
        :data:`LOCK_TOL`).

    Returns
    -------
    None or (int, int)
    """
    from fractions import Fraction
    if not winds(rotation):
        return None
    fr = Fraction(abs(rotation.rho)).limit_denominator(max_q)
    pp, q = fr.numerator, fr.denominator
    if pp == 0:
        return None
    return (pp, q) if repeat_gap(rotation, q) <= rel_tol else None


def repeat_gap(rotation, q):
    """Returns how far the section points of a :class:`gearmodel.orbits.Rotation` are
    from repeating after L = lcm(q, Z) mesh periods (Z the orbit's forcing period): the
    largest change over L periods in (delta, delta') over the second half of the run,
    relative to the largest distance from the orbit (0 on a p/q-locked circle; NaN when
    the run is too short or not finite).

    Parameters
    ----------
    rotation : gearmodel.orbits.Rotation
    q : int >= 1

    Returns
    -------
    float
    """
    Z = rotation.orbit.periods
    L = q * Z // math.gcd(q, Z)
    pts = rotation.points[:, 8:10]
    half = pts[pts.shape[0] // 2:]
    big = np.max(rotation.radius) if np.size(rotation.radius) else np.nan
    if half.shape[0] <= L or not np.all(np.isfinite(half)) or not big > 0:
        return float("nan")
    return float(np.max(np.abs(half[L:] - half[:-L])) / big)


#: the point counts of the paper's bands (B2, B4, C2, S1): 4, 9 and 13
PAPER_COUNTS = (4, 9, 13)


def rationals_between(lo, hi, q):
    """Returns the fractions p/q (as (p, q), in lowest terms with denominator q) in
    [lo, hi].

    Parameters
    ----------
    lo, hi : float
    q : int >= 1

    Returns
    -------
    list of (int, int)
    """
    return [(pp, q) for pp in range(1, q) if math.gcd(pp, q) == 1 and lo <= pp / q <= hi]


def locking_facts(sc, rows, max_q=30):
    """Returns the numbers of the locking section of chapter 10 (and the scorecard):
    ``windows`` (:func:`locked_windows` of the scan), ``step`` (the scan step, w_h*),
    ``ranges`` (the scanned w_h* intervals), ``rho_lo``/``rho_hi`` (the range of |rho|
    of the winding scan points), ``angles`` (the critical angles of the Neimark–Sacker
    points, turns per mesh period), and ``counts``: for each q of
    :data:`PAPER_COUNTS` the fractions p/q between the two extreme angles, with the
    windows found at them and the scan's closest |rho - p/q|.

    Parameters
    ----------
    sc : Scenario
    rows : list of dict
        From :func:`transitions`.
    max_q : int
        The largest denominator (default 30).

    Returns
    -------
    dict
    """
    scan = [r for r in sc.lock_scan]
    windows = locked_windows(scan, max_q)
    wind = [r for r in scan if winds(r)]
    rho = np.array([abs(r.rho) for r in wind])
    angles = [abs(np.angle(r["event"].multipliers_per_mesh_period[0])) / (2 * np.pi)
              for r in of_kind(rows, "neimark-sacker")]
    w = np.array([r.omega for r in scan])
    gaps = np.nonzero(np.diff(w) > 1.5 * np.min(np.diff(w)))[0] if w.size > 1 else []
    cuts = np.split(w, np.asarray(gaps) + 1) if w.size else []
    ranges = [(float(c[0]), float(c[-1])) for c in cuts if c.size]
    step = float(np.min(np.diff(w))) if w.size > 1 else float("nan")
    counts = {}
    lo, hi = (min(angles), max(angles)) if angles else (np.nan, np.nan)
    for q in PAPER_COUNTS:
        fr = rationals_between(lo, hi, q)
        counts[q] = [dict(p=pp, q=qq, value=pp / qq,
                          windows=[x for x in windows if (x["p"], x["q"]) == (pp, qq)],
                          closest=float(np.min(np.abs(rho - pp / qq))) if rho.size
                          else float("nan"))
                     for pp, qq in fr]
    return dict(windows=windows, step=step, ranges=ranges,
                rho_lo=float(rho.min()) if rho.size else float("nan"),
                rho_hi=float(rho.max()) if rho.size else float("nan"),
                angles=angles, counts=counts, n=len(scan))


def locking_markdown(sc, rows, omega_ref):
    """Returns the Markdown of chapter 10's locking section: the scan, every locked
    window p/q with its width, and whether a "4-point", "9-point" or "13-point" band can
    come from locking on this torus, every number computed (:func:`locking_facts`).

    Parameters
    ----------
    sc : Scenario
    rows : list of dict
        From :func:`transitions`.
    omega_ref : float

    Returns
    -------
    str
    """
    f = locking_facts(sc, rows)
    ref = omega_ref
    if not f["n"]:
        return "No Neimark–Sacker point on the period-1 branch: no torus to scan."
    rng = " and ".join(f"{a * ref:.1f}–{b * ref:.1f}" for a, b in f["ranges"])
    out = [f"The rotation number was computed at {f['n']} frequencies, every "
           f"{f['step']:.4g} in $\\omega_h^*$ ({f['step'] * ref:.2f} on the paper's axis) "
           f"over {rng}, on the torus side of each Neimark–Sacker point. A window is "
           f"locked at p/q when the attractor winds around the unstable orbit and its "
           f"section points repeat after lcm(q, 30) mesh periods to "
           f"{100 * LOCK_TOL:g}% of the circle's size (scenario.locked_ratio); its width "
           f"is that of the run of consecutive locked frequencies (0: seen at one "
           f"frequency only, narrower than the step). On the winding points |rho| runs "
           f"from {f['rho_lo']:.4f} to {f['rho_hi']:.4f}; the Neimark–Sacker angles are "
           + ", ".join(f"{a:.4f}" for a in f["angles"]) + " turns per mesh period.", ""]
    if f["windows"]:
        out.append("| p/q | from (w_h*) | to (w_h*) | paper axis | width (w_h*) | "
                   "width (paper) |")
        out.append("|---|---|---|---|---|---|")
        for x in f["windows"]:
            out.append(f"| {x['p']}/{x['q']} | {x['lo']:.4f} | {x['hi']:.4f} | "
                       f"{x['lo'] * ref:.1f}–{x['hi'] * ref:.1f} | {x['width']:.4f} | "
                       f"{x['width'] * ref:.2f} |")
        out.append("")
        out.append("**Table S3.** The locked windows of the scan.")
        out.append("")
    else:
        out.append("No locked window was found.")
    for q in PAPER_COUNTS:
        cand = f["counts"][q]
        if not cand:
            out.append(f"* **{q} points.** No fraction p/{q} lies between the "
                       f"Neimark–Sacker angles: a {q}-point band cannot be a locking on "
                       f"this torus.")
            continue
        parts = []
        for c in cand:
            if c["windows"]:
                wd = max(c["windows"], key=lambda x: x["width"])
                size = (f"width {wd['width'] * ref:.2f} on the paper's axis"
                        if wd["width"] > 0 else
                        f"at one scan frequency only: narrower than the step, "
                        f"{f['step'] * ref:.2f} on the paper's axis")
                parts.append(f"{c['p']}/{q} = {c['value']:.4f} is locked at "
                             f"$\\omega$ = {wd['lo'] * ref:.1f}"
                             + (f"–{wd['hi'] * ref:.1f}" if wd["width"] > 0 else "")
                             + f" ({size})")
            else:
                parts.append(f"{c['p']}/{q} = {c['value']:.4f} is locked at none of the "
                             f"scan's frequencies (closest |rho - {c['p']}/{q}| = "
                             f"{c['closest']:.1e})")
        out.append(f"* **{q} points.** " + "; ".join(parts) + ".")
    sus = [r for r in sc.rotations if winds(r) and abs(abs(r.rho) - 0.25) < 2e-3]
    for r in sus:
        out.append(f"* **The rotation number {abs(r.rho):.4f} at $\\omega_h^*$ = "
                   f"{r.omega:g}** (figure S2) is not a 1:4 locking: its points do not "
                   f"repeat after lcm(4, 30) mesh periods (gap {100 * repeat_gap(r, 4):.0f}% "
                   f"of the circle's size), their distance from the orbit stays below "
                   f"{np.max(r.radius):.1e}, under the offset {OFFSET:g} the run started "
                   f"from (not a settled circle; the orbit is only weakly unstable, largest "
                   f"multiplier per mesh period "
                   f"{np.max(np.abs(r.orbit.multipliers_per_mesh_period)):.4f}), and the "
                   f"scan around it reads "
                   + ", ".join(f"{abs(x.rho):.4f}" for x in sc.lock_scan
                               if abs(x.omega - r.omega) <= 2.5 * f["step"]) + ".")
    return "\n".join(out)


def locked_windows(rotations, max_q=30, rel_tol=LOCK_TOL):
    """Returns the locked windows of a scan of rotation numbers: maximal runs of
    consecutive scan frequencies whose attractors are locked at the same p/q
    (:func:`locked_ratio`), as dicts with ``p``, ``q``, ``lo``, ``hi`` (w_h* of the
    first and last locked frequency), ``width`` (hi - lo: 0 for a window seen at one
    frequency, i.e. narrower than the scan step) and ``n`` (frequencies).

    Parameters
    ----------
    rotations : sequence of gearmodel.orbits.Rotation
        In increasing frequency (:func:`rotation_scan`).
    max_q, rel_tol
        As :func:`locked_ratio`.

    Returns
    -------
    list of dict
    """
    out = []
    cur = None
    for r in rotations:
        lock = locked_ratio(r, max_q, rel_tol)
        if lock is not None and cur is not None and (cur["p"], cur["q"]) == lock:
            cur["hi"], cur["n"] = float(r.omega), cur["n"] + 1
        else:
            if cur is not None:
                out.append(cur)
            cur = None if lock is None else dict(p=lock[0], q=lock[1], lo=float(r.omega),
                                                 hi=float(r.omega), n=1)
    if cur is not None:
        out.append(cur)
    for c in out:
        c["width"] = c["hi"] - c["lo"]
    return out


# --- the chapter's printed summaries (one line per item, as the book shows them) ---

def transitions_text(rows):
    """Returns one line per transition of :func:`transitions`: label, kind, branch, w_h*
    and the paper's axis.

    Parameters
    ----------
    rows : list of dict
        As :func:`transitions` returns them.

    Returns
    -------
    str
    """
    return "\n".join(f"{r['label']:5s} {r['kind']:16s} {r['branch']:9s} w_h* = "
                     f"{r['omega']:.4f}  paper {r['paper']:.4f}" for r in rows)


def rotations_text(sc, omega_ref):
    """Returns one line per rotation of ``sc.rotations``: the frequency, |rho|, the
    radius range and whether the points wind around the orbit (:func:`winds`).

    Parameters
    ----------
    sc : Scenario
        As :func:`compute` returns it.
    omega_ref : float
        The paper's axis per unit w_h*.

    Returns
    -------
    str
    """
    return "\n".join(
        f"w_h* = {r.omega:.4f} (paper {r.omega * omega_ref:.2f}): rho = {abs(r.rho):.4f}, "
        f"radius {np.nanmin(r.radius):.1e}-{np.nanmax(r.radius):.1e}, "
        + ("on a circle around the orbit" if winds(r) else
           f"not on a circle around the orbit (status: {r.status})")
        for r in sc.rotations)


def windows_text(sc, omega_ref):
    """Returns one line per locked window of the locking scan (:func:`locked_windows`):
    p/q, its w_h* and paper-axis range and its width.

    Parameters
    ----------
    sc : Scenario
        As :func:`compute` returns it.
    omega_ref : float
        The paper's axis per unit w_h*.

    Returns
    -------
    str
    """
    return "\n".join(f"{x['p']}/{x['q']}: w_h* {x['lo']:.3f}-{x['hi']:.3f}, paper "
                     f"{x['lo'] * omega_ref:.1f}-{x['hi'] * omega_ref:.1f}, width "
                     f"{x['width'] * omega_ref:.1f}" for x in locked_windows(sc.lock_scan))


def attractors_text(sc):
    """Returns one line per attractor of the basins, by period then delta: its period and
    the delta of its centroid.

    Parameters
    ----------
    sc : Scenario
        As :func:`compute` returns it.

    Returns
    -------
    str
    """
    return "\n".join(f"period-{a['period']} attractor, delta = {a['centroid'][8]:.3f}"
                     for a in sorted(sc.basins.attractors,
                                     key=lambda a: (a["period"], a["point"][8])))


def cases_text(cases, case_rows):
    """Returns one line per redrawn figure of :func:`case_branches`: its transitions on
    the paper's axis.

    Parameters
    ----------
    cases : sequence of (case, figure number)
        The cases, as passed to :func:`case_branches`.
    case_rows : dict of str to list of dict
        Per case, its transitions (the second result of :func:`case_branches`).

    Returns
    -------
    str
    """
    return "\n".join(f"figure {fig_no}: " + ", ".join(f"{r['label']} {r['paper']:.4f}"
                                                    for r in case_rows[case])
                     for case, fig_no in cases)
