"""The figures of chapter 10's bifurcation scenario: continued branches over a
brute-force diagram with their transitions marked (:func:`scenario_figure`,
:func:`cases_figure`, :func:`branch_figure`), the rotation numbers on the torus
(:func:`rotation_figure`) and the basins of attraction (:func:`basin_figure`). Each
draws computed results (the scenario, the rows of its table of transitions) and returns
the Figure; nothing here computes a transition."""

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import ListedColormap

from .. import api
from ..api import X10
from . import plotting


#: the marker and the short label of each kind of transition on the figures
EVENT_STYLE = {"fold": ("v", "F"), "period-doubling": ("s", "PD"),
               "neimark-sacker": ("o", "NS"), "grazing": ("D", "G"),
               "branch-point": ("x", "BP")}


def _section_points(p, br, i):
    """Returns the k section points (k, 10) of point i of a period-k branch."""
    if br.k == 1:
        return br.x[i:i + 1]
    return api.poincare(p, float(br.values[i]), 0, br.k, x0=br.x[i])


def _draw_branch(ax, p, br, omega_ref, color, label):
    """Draws x10 of the branch's section points on the paper's axis, stable solid,
    unstable dashed (``label`` on the first segment only)."""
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
    """Marks and labels each transition of ``rows`` (keeping the axis' y-limits)."""
    ylo, yhi = ax.get_ylim()
    for r in rows:
        e = r["event"]
        m, _ = EVENT_STYLE[r["kind"]]
        ax.plot(r["paper"], e.x[X10], m, color="C3", ms=6, mfc="none", mew=1.4, zorder=5)
        ax.annotate(r["label"], (r["paper"], e.x[X10]), xytext=(3, 6),
                    textcoords="offset points", fontsize=7, color="C3")
    ax.set_ylim(ylo, yhi)


def scenario_figure(sc, bif, rows, omega_ref):
    """Returns figure 6a redrawn: (a) the brute-force diagram ``bif`` (grey) with the
    continued branches over it (stable solid, unstable dashed) and every transition of
    ``rows`` marked and labelled; (b) the up (red) and down (blue) carried sweeps with
    the same branches.

    Parameters
    ----------
    sc : gearmodel.paper.scenario.Scenario
        Its ``branch``, ``extra`` branches, ``up`` and ``down`` sweeps and ``params``.
    bif : gearmodel.Bifurcation
        The brute-force diagram (every frequency from the paper's initial state).
    rows : list of dict
        The scenario's transitions (:func:`gearmodel.paper.scenario.transitions`).
    omega_ref : float

    Returns
    -------
    matplotlib.figure.Figure
    """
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


def rotation_figure(rotations, winding, omega_ref, ns_turns=None):
    """Returns the rotation-number figure: (a) the rotation number per mesh period at
    each frequency of ``rotations`` (filled where ``winding``: the section points turn
    around the unstable period-1 orbit), with the Neimark-Sacker angle ``ns_turns`` as
    a dashed line; (b) the section points of the first frequency in the (delta, delta')
    plane around the orbit.

    Parameters
    ----------
    rotations : sequence of gearmodel.orbits.Rotation
    winding : sequence of bool
        Per rotation, whether its points lie on a circle around the orbit
        (:func:`gearmodel.paper.scenario.winds`).
    omega_ref : float
    ns_turns : None or float
        The critical multiplier's angle per mesh period at the Neimark-Sacker point.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, (a, b) = plt.subplots(1, 2, figsize=(7.5, 3.4))
    w = np.array([r.omega for r in rotations]) * omega_ref
    rho = np.array([abs(r.rho) for r in rotations])
    ok = np.array(winding, dtype=bool)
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
    r0 = rotations[0]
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
    sc : gearmodel.paper.scenario.Scenario
        Its ``basins`` and ``omega_basins``.
    omega_ref : float

    Returns
    -------
    matplotlib.figure.Figure
    """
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


def cases_figure(panels, rows, omega_ref):
    """Returns the small multiples of figures 13a, 22a, 32a (or any cases) redrawn: in
    each panel a brute-force diagram (grey) with the case's continued period-1 branch
    (stable solid, unstable dashed) and its transitions marked and labelled.

    Parameters
    ----------
    panels : sequence of (title, bif, branch, params)
        The brute-force :class:`gearmodel.Bifurcation`, the period-1
        :class:`gearmodel.orbits.OrbitBranch` and the GearParams of each panel.
    rows : sequence of list of dict
        Per panel, its branch's transitions
        (:func:`gearmodel.paper.scenario.branch_rows`).
    omega_ref : float

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, axes = plt.subplots(len(panels), 1, figsize=(7.5, 3.0 * len(panels)), sharex=True,
                             squeeze=False)
    for ax, (title, bif, br, p), r in zip(axes[:, 0], panels, rows):
        plotting.bifurcation(ax, bif, omega_ref, color="0.6", size=0.3, title=title)
        _draw_branch(ax, p, br, omega_ref, "k", "period-1 branch")
        _draw_events(ax, r, omega_ref)
        ax.set_ylabel(plotting.SYMBOLS[X10])
    axes[-1, 0].set_xlabel(plotting.OMEGA_LABEL)
    return fig
