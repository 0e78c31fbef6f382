"""The figures of chapter 10's bifurcation scenario: continued branches over a
brute-force diagram with their transitions marked (:func:`scenario_figure`,
:func:`cases_figure`, :func:`branch_figure`), the rotation numbers on the torus
(:func:`rotation_figure`) and the basins of attraction (:func:`basin_figure`). Each
draws computed results (the scenario, the rows of its table of transitions) and returns
the Figure; nothing here computes a transition."""

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import ListedColormap
from matplotlib.text import Text

from .. import api
from ..api import X10
from ..model.params import PAPER_X0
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


#: the event labels: their font size (pt), the height of one row of labels and the gap
#: between two labels of a row (pt), and the gid that marks them (:func:`label_boxes`)
LABEL_SIZE = 9
_ROW_PT = 13.0
_GAP_PT = 5.0
LABEL_GID = "event-label"


def _spread(xs, widths, lo, hi):
    """Returns label centres near ``xs`` such that neighbours (in x order) are at least
    the half sum of their ``widths`` apart, inside [lo, hi] where they fit: labels that
    would overlap are merged into a group laid side by side, centred on its events."""
    order = sorted(range(len(xs)), key=lambda i: xs[i])
    groups = [[i] for i in order]

    def start(g):
        total = sum(widths[i] for i in g)
        return min(max(float(np.mean([xs[i] for i in g])) - total / 2, lo), hi - total)

    merged = True
    while merged:
        merged = False
        for k in range(len(groups) - 1):
            if start(groups[k]) + sum(widths[i] for i in groups[k]) > start(groups[k + 1]):
                groups[k:k + 2] = [groups[k] + groups[k + 1]]
                merged = True
                break
    centres = np.empty(len(xs))
    for g in groups:
        x = start(g)
        for i in g:
            centres[i] = x + widths[i] / 2
            x += widths[i]
    return centres


def label_events(ax, xs, ys, labels, color="C3"):
    """Writes ``labels`` in rows in a band above the data of ``ax`` (the y-range is
    raised to make room), each joined by a leader line to its event at (x, y): labels
    that would overlap are laid side by side, and on further rows when a row is full.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Its x- and y-limits already drawn (the data's range).
    xs, ys : sequence of float
        The events, in data coordinates.
    labels : sequence of str
    color : str

    Returns
    -------
    list of matplotlib.text.Annotation
        One per label, with gid :data:`LABEL_GID`.
    """
    if not len(labels):
        return []
    fig = ax.figure
    pos = ax.get_position()
    # the axes' size in points before the layout; the layout shrinks it a little, so the
    # widths are estimated generously (0.7 em per character)
    width_pt = 0.92 * pos.width * fig.get_figwidth() * 72
    height_pt = pos.height * fig.get_figheight() * 72
    x0, x1 = ax.get_xlim()
    per_pt = (x1 - x0) / width_pt
    widths = [(0.7 * LABEL_SIZE * len(t) + _GAP_PT) * per_pt for t in labels]
    n_rows = max(1, int(np.ceil(sum(widths) / (0.95 * (x1 - x0)))))
    order = sorted(range(len(xs)), key=lambda i: xs[i])
    centres, rows = np.empty(len(xs)), np.empty(len(xs), dtype=int)
    for row in range(n_rows):
        members = order[row::n_rows]
        c = _spread([xs[i] for i in members], [widths[i] for i in members], x0, x1)
        centres[members], rows[members] = c, row
    band = min(0.6, (n_rows * _ROW_PT + 4.0) / height_pt)
    ylo, yhi = ax.get_ylim()
    ax.set_ylim(ylo, ylo + (yhi - ylo) / (1.0 - band))
    out = []
    for x, y, t, c, row in zip(xs, ys, labels, centres, rows):
        ya = 1.0 - (2.0 + (row + 0.5) * _ROW_PT) / height_pt
        out.append(ax.annotate(
            t, (x, y), xytext=(c, ya), textcoords=ax.get_xaxis_transform(), ha="center",
            va="center", fontsize=LABEL_SIZE, color=color, gid=LABEL_GID,
            annotation_clip=False,
            arrowprops=dict(arrowstyle="-", color=color, lw=0.6, alpha=0.7, shrinkA=1,
                            shrinkB=4)))
    return out


def label_boxes(fig):
    """Returns the window extents of the event labels of ``fig`` (those of
    :func:`label_events`), after drawing it: the text boxes, without their leader lines.

    Parameters
    ----------
    fig : matplotlib.figure.Figure

    Returns
    -------
    list of matplotlib.transforms.Bbox
        In display pixels, axes by axes, in the order the labels were written.
    """
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    return [Text.get_window_extent(t, renderer) for ax in fig.axes for t in ax.texts
            if t.get_gid() == LABEL_GID]


def _draw_events(ax, rows, omega_ref):
    """Marks each transition of ``rows`` and labels it above the data
    (:func:`label_events`)."""
    for r in rows:
        m, _ = EVENT_STYLE[r["kind"]]
        ax.plot(r["paper"], r["event"].x[X10], m, color="C3", ms=6, mfc="none", mew=1.4,
                zorder=5)
    label_events(ax, [r["paper"] for r in rows], [r["event"].x[X10] for r in rows],
                 [r["label"] for r in rows])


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
        ax.set_ylabel(plotting.axis_label(X10))
    b.set_title("(b) carried sweeps: up (red) and down (blue)")
    a.set_xlabel("")
    b.set_xlabel(plotting.OMEGA_LABEL)
    for ax in (a, b):
        plotting.legend_outside(ax, markerscale=4)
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
    fig, (a, b) = plt.subplots(1, 2, figsize=(7.5, 3.8))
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
    a.legend(loc="upper center", bbox_to_anchor=(0.5, -0.22), frameon=False)
    r0 = rotations[0]
    if np.all(np.isfinite(r0.points)):
        b.plot(r0.points[:, 8], r0.points[:, 9], ".", ms=0.8, color="C1")
    b.plot(r0.orbit.x[8], r0.orbit.x[9], "k+", ms=8, label="unstable period-1 orbit")
    b.set_xlabel(plotting.axis_label(8))
    b.set_ylabel(plotting.axis_label(9))
    b.set_title(f"(b) section at $\\omega$ = {r0.omega * omega_ref:.1f}")
    b.legend(loc="upper center", bbox_to_anchor=(0.5, -0.22), frameon=False)
    return fig


def basin_figure(sc, omega_ref):
    """Returns the basin picture: the attractor reached from each initial (delta,
    delta') of the grid, one colour per attractor (black: diverged), its section points
    marked; the window is widened to show the paper's initial state
    (:data:`gearmodel.model.params.PAPER_X0`, marked by a cross). Attractors of the
    same period are told apart in the legend ("orbit A", "orbit B") with their x10.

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
    fig, ax = plt.subplots(figsize=(7.5, 4.6))
    du = (b.u[1] - b.u[0]) / 2 if b.u.size > 1 else 0.5
    dv = (b.v[1] - b.v[0]) / 2 if b.v.size > 1 else 0.5
    ax.imshow(b.labels + 1, origin="lower", cmap=cmap, vmin=-0.5, vmax=n + 0.5,
              extent=(b.u[0] - du, b.u[-1] + du, b.v[0] - dv, b.v[-1] + dv),
              aspect="auto", interpolation="nearest")
    names = attractor_names(b.attractors)
    for a, name in zip(b.attractors, names):
        pts = a["points"]
        ax.plot(pts[:, 8], pts[:, 9], "w*", ms=9, mec="k",
                label=None)
        ax.plot([], [], "s", color=f"C{a['label']}",
                label=f"{name} ({100 * a['count'] / b.labels.size:.0f}%)")
    x0, y0 = PAPER_X0[8], PAPER_X0[9]
    ax.plot(x0, y0, "X", color="w", mec="k", ms=9, label="paper's initial state")
    pad_u, pad_v = 0.05 * (b.u[-1] - b.u[0] + 2 * du), 0.05 * (b.v[-1] - b.v[0] + 2 * dv)
    ax.set_xlim(min(b.u[0] - du, x0 - pad_u), max(b.u[-1] + du, x0 + pad_u))
    ax.set_ylim(min(b.v[0] - dv, y0 - pad_v), max(b.v[-1] + dv, y0 + pad_v))
    ax.set_xlabel(plotting.SYMBOLS[8] + " at $t = 0$" + plotting.UNIT)
    ax.set_ylabel(plotting.SYMBOLS[9] + " at $t = 0$" + plotting.UNIT)
    ax.set_title(f"basins at $\\omega_h^*$ = {sc.omega_basins:g} "
                 f"($\\omega$ = {sc.omega_basins * omega_ref:.1f})")
    plotting.legend_outside(ax)
    return fig


def attractor_names(attractors):
    """Returns the legend name of each attractor: "period-k", and where several have the
    same period, "period-k, orbit A ($x_{10}$ = ...)", "orbit B", ... in order.

    Parameters
    ----------
    attractors : sequence of dict
        With ``period`` and ``points`` (period, 10), as in
        :class:`gearmodel.orbits.basins.Basins`.

    Returns
    -------
    list of str
    """
    periods = [a["period"] for a in attractors]
    seen = {}
    out = []
    for a in attractors:
        name = f"period-{a['period']}"
        if periods.count(a["period"]) > 1:
            k = seen.setdefault(a["period"], 0)
            seen[a["period"]] = k + 1
            x10 = float(np.asarray(a["points"])[0, X10])
            name += f", orbit {chr(ord('A') + k)} ($x_{{10}}$ = {x10:.3g})"
        out.append(name)
    return out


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
    fig, ax = plt.subplots(figsize=(7.5, 3.4))
    _draw_branch(ax, p, br, p.omega_ref, "k", f"period-{br.k} branch")
    seen = set()
    for e in br.events:
        m, short = EVENT_STYLE[e.kind]
        ax.plot(e.value * p.omega_ref, e.x[X10], m, color="C3", ms=7, mfc="none", mew=1.4,
                label=None if e.kind in seen else e.kind)
        seen.add(e.kind)
    label_events(ax, [e.value * p.omega_ref for e in br.events], [e.x[X10] for e in br.events],
                 [f"{EVENT_STYLE[e.kind][1]} {e.value * p.omega_ref:.1f}" for e in br.events])
    ax.set_xlabel(plotting.OMEGA_LABEL)
    ax.set_ylabel(plotting.axis_label(X10))
    ax.set_title(title)
    plotting.legend_outside(ax)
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
    for k, (ax, (title, bif, br, p), r) in enumerate(zip(axes[:, 0], panels, rows)):
        plotting.bifurcation(ax, bif, omega_ref, color="0.6", size=0.3,
                             title=plotting.tex(title), top_axis=k == 0)
        _draw_branch(ax, p, br, omega_ref, "k", "period-1 branch")
        _draw_events(ax, r, omega_ref)
        ax.set_ylabel(plotting.axis_label(X10))
        ax.set_xlabel("")
    axes[-1, 0].set_xlabel(plotting.OMEGA_LABEL)
    return fig


def multiplier_figure(panels, omega_ref):
    """Returns the figure of the largest multiplier modulus |mu| along continued branches
    against the paper's axis, one panel per ``panels`` item, the unit circle |mu| = 1
    drawn (a branch is stable below it) and every transition of the panel's rows marked
    at its critical multiplier's modulus and labelled.

    Parameters
    ----------
    panels : sequence of (str, sequence of (int, array, array), list of dict)
        The panel's title, its branches as (period k, w_h* values, largest |mu| of the
        branch's own map at each: over k mesh periods for a period-k branch) and its
        transitions (rows of
        :func:`gearmodel.paper.scenario.transitions`, with ``paper``, ``modulus``,
        ``kind`` and ``label``).
    omega_ref : float
        The paper's axis per unit w_h*.

    Returns
    -------
    matplotlib.figure.Figure
    """
    if not panels:
        raise ValueError("panels must hold at least one panel")
    fig, axes = plt.subplots(len(panels), 1, figsize=(7.5, 3.2 * len(panels)), squeeze=False)
    for ax, (title, branches, rows) in zip(axes[:, 0], panels):
        for j, (k, values, m) in enumerate(branches):
            w = np.asarray(values) * omega_ref
            ax.plot(w, m, "-", color="k" if k == 1 else "C2", lw=1.2,
                    label=f"period-{k} branch" if j == 0 or k != branches[0][0] else None)
            ax.plot(w, m, ".", color="k" if k == 1 else "C2", ms=3)
        ax.axhline(1.0, color="C0", lw=1, ls="--", label="|mu| = 1 (unit circle)")
        for r in rows:
            mk, _ = EVENT_STYLE[r["kind"]]
            ax.plot(r["paper"], r["modulus"], mk, color="C3", ms=6, mfc="none", mew=1.4,
                    zorder=5)
        label_events(ax, [r["paper"] for r in rows], [r["modulus"] for r in rows],
                     [r["label"] for r in rows])
        ax.set_title(title)
        ax.set_ylabel("largest |mu|")
        plotting.legend_outside(ax)
    axes[-1, 0].set_xlabel(plotting.OMEGA_LABEL)
    return fig


def census_figure(omegas, kinds, shares, width=None):
    """Returns the figure of the attractor census: at each frequency a bar stacked by
    attractor type, each part its basin share.

    Parameters
    ----------
    omegas : sequence of float
        The census frequencies (paper axis), increasing.
    kinds : sequence of str
        The attractor types (the stack's parts, bottom first).
    shares : array_like, shape (len(kinds), len(omegas))
        The basin share of each type at each frequency (the fractions of the states).
    width : None or float
        The bars' width (default 0.6 of the smallest gap between frequencies).

    Returns
    -------
    matplotlib.figure.Figure
    """
    shares = np.asarray(shares, float)
    w = np.asarray(omegas, float)
    if shares.shape != (len(kinds), w.size):
        raise ValueError(f"shares must have shape ({len(kinds)}, {w.size}), got "
                         f"{shares.shape}")
    if width is None:
        width = 0.6 * (float(np.min(np.diff(w))) if w.size > 1 else 1.0)
    fig, ax = plt.subplots(figsize=(7.5, 3.4))
    bottom = np.zeros(w.size)
    for j, (k, s) in enumerate(zip(kinds, shares)):
        ax.bar(w, 100 * s, width, bottom=100 * bottom, label=k,
               color="k" if k == "diverged" else f"C{j % 10}")
        bottom += s
    ax.set_ylim(0, 100)
    ax.set_ylabel("basin share (%)")
    ax.set_xlabel(plotting.OMEGA_LABEL)
    plotting.legend_outside(ax)
    return fig
