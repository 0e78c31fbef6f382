"""One figure style for the whole book, and the plots every chapter shares.

Every frequency axis is the paper's (w = omega_ref * w_h*) with w_h* on a secondary axis;
diverged frequencies are marked, never silently dropped.
"""

import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np

from .api import X10

STYLE = {
    "figure.figsize": (7.5, 3.4), "figure.dpi": 110, "savefig.dpi": 110,
    "font.size": 9.5, "axes.titlesize": 10, "axes.labelsize": 9.5, "legend.fontsize": 8.5,
    "axes.grid": True, "grid.alpha": 0.25, "axes.spines.top": False,
    "axes.spines.right": False, "lines.linewidth": 1.0, "figure.constrained_layout.use": True,
}
COLORS = {"period-1": "#1f77b4", "period-n": "#2ca02c", "quasi-periodic": "#ff7f0e",
          "chaotic": "#d62728", "aperiodic": "#9467bd", "diverged": "#000000"}
SYMBOLS = {i: s for i, s in enumerate([r"$x_1=y_p$", r"$x_2=\dot y_p$", r"$x_3=x_p$",
                                       r"$x_4=\dot x_p$", r"$x_5=y_g$", r"$x_6=\dot y_g$",
                                       r"$x_7=x_g$", r"$x_8=\dot x_g$", r"$x_9=\delta$",
                                       r"$x_{10}=\dot\delta$"])}
OMEGA_LABEL = r"paper axis $\omega = \omega_{ref}\,\omega_h^*$"


def use():
    """Applies the book's matplotlib style."""
    mpl.rcParams.update(STYLE)


def _secondary(ax, omega_ref):
    sec = ax.secondary_xaxis("top", functions=(lambda w: w / omega_ref,
                                               lambda w: w * omega_ref))
    sec.set_xlabel(r"$\omega_h^*$ (dimensionless mesh frequency)")
    return sec


def bifurcation(ax, bif, omega_ref, component=X10, color="k", size=0.15, title=None):
    """Plots stroboscopic samples of ``component`` against the paper's axis; marks
    diverged frequencies with red ticks at the bottom. Returns the number diverged."""
    w = bif.omega * omega_ref
    y = bif.points[:, :, component]
    ax.plot(np.repeat(w, y.shape[1]), y.ravel(), linestyle="none", marker=".",
            ms=size * 4, color=color, rasterized=True)
    bad = bif.diverged
    if bad.any():
        lo = np.nanmin(y) if np.isfinite(y).any() else 0.0
        ax.plot(w[bad], np.full(bad.sum(), lo), "|", color="red", ms=8,
                label=f"diverged ({bad.sum()})")
        ax.legend(loc="upper left")
    ax.set_xlabel(OMEGA_LABEL)
    ax.set_ylabel(SYMBOLS[component] + " at $t = kT$")
    ax.set_xlim(w[0], w[-1])
    _secondary(ax, omega_ref)
    if title:
        ax.set_title(title)
    return int(bad.sum())


def lyapunov(ax, curve, omega_ref, title=None, threshold=None):
    """Plots the maximal exponent against the paper's axis (NaN = diverged, marked)."""
    w = curve.omega * omega_ref
    ax.plot(w, curve.lam, "-", color="#333333", lw=0.8)
    ax.axhline(0.0, color="k", lw=0.6)
    if threshold is not None:
        ax.axhline(threshold, color="#d62728", lw=0.6, ls="--",
                   label=f"chaos threshold {threshold:g}")
        ax.legend(loc="upper left")
    bad = ~np.isfinite(curve.lam)
    if bad.any():
        ax.plot(w[bad], np.zeros(bad.sum()), "x", color="red", label="diverged")
    ax.set_xlabel(OMEGA_LABEL)
    ax.set_ylabel(r"$\lambda_{max}$ (per unit time)")
    ax.set_xlim(w[0], w[-1])
    _secondary(ax, omega_ref)
    if title:
        ax.set_title(title)


def regime_strip(ax, omega, regimes, omega_ref):
    """Draws a colour strip of the regime labels along the paper's axis."""
    w = np.asarray(omega) * omega_ref
    edges = np.concatenate(([w[0]], 0.5 * (w[1:] + w[:-1]), [w[-1]]))
    for j, r in enumerate(regimes):
        ax.axvspan(edges[j], edges[j + 1], color=COLORS[r.label], lw=0)
    ax.set_yticks([])
    ax.set_xlim(w[0], w[-1])
    handles = [mpl.patches.Patch(color=c, label=k) for k, c in COLORS.items()
               if any(r.label == k for r in regimes)]
    ax.legend(handles=handles, ncol=len(handles), loc="upper center",
              bbox_to_anchor=(0.5, -0.35), frameon=False)


def phase_and_poincare(traj, section, title, i=8, j=9):
    """Returns a figure: (a) the phase trajectory x_i-x_j of ``traj`` (a Trajectory),
    (b) the Poincare section points (n, 10) in the same plane."""
    fig, (a, b) = plt.subplots(1, 2, figsize=(7.5, 3.1))
    x = traj.x[np.all(np.isfinite(traj.x), axis=1)]
    a.plot(x[:, i], x[:, j], "-", lw=0.4, color="#1f77b4")
    a.set_xlabel(SYMBOLS[i])
    a.set_ylabel(SYMBOLS[j])
    a.set_title("(a) phase trajectory")
    s = section[np.all(np.isfinite(section), axis=1)]
    b.plot(s[:, i], s[:, j], ".", ms=3, color="#d62728")
    b.set_xlabel(SYMBOLS[i])
    b.set_ylabel(SYMBOLS[j])
    b.set_title(f"(b) Poincaré map ({len(s)} points)")
    if len(s) < len(section):
        b.text(0.5, 0.5, "diverged", transform=b.transAxes, ha="center", color="red")
    fig.suptitle(title)
    return fig



def caption(number, text):
    """Returns a Markdown caption "**Figure N.** text" to display under a figure."""
    from IPython.display import Markdown
    return Markdown(f"**Figure {number}.** {text}")


def table(rows, header):
    """Returns a Markdown table of ``rows`` (sequences of cells) under ``header``."""
    from IPython.display import Markdown
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in rows:
        lines.append("| " + " | ".join(str(c).replace("|", "\\|") for c in r) + " |")
    return Markdown("\n".join(lines))


def diagram_figure(d, omega_ref, title, threshold=None, strip=True):
    """Returns the standard two-panel figure of a :class:`gearmodel.study.Diagram`:
    (a) the bifurcation diagram of x10, (b) the maximal exponent, and a regime strip."""
    rows = 3 if strip else 2
    ratios = [3, 2, 0.35][:rows]
    fig, axes = plt.subplots(rows, 1, figsize=(7.5, 7.2 if strip else 5.6),
                             height_ratios=ratios)
    bifurcation(axes[0], d.bif, omega_ref, title=f"(a) {title}", size=0.15 if strip else 0.3)
    lyapunov(axes[1], d.curve, omega_ref, title="(b) maximal Lyapunov exponent",
             threshold=threshold)
    if strip:
        regime_strip(axes[2], d.bif.omega, d.regimes, omega_ref)
    return fig


def small_multiples(diagrams, titles, omega_ref):
    """Returns a figure of one bifurcation panel per diagram, sharing the axis."""
    fig, axes = plt.subplots(len(diagrams), 1, figsize=(7.5, 2.1 * len(diagrams) + 0.4),
                             sharex=True, squeeze=False)
    for ax, d, t in zip(axes[:, 0], diagrams, titles):
        bifurcation(ax, d.bif, omega_ref, size=0.25)
        ax.set_title(t, fontsize=9)
        ax.set_xlabel("")
    axes[-1, 0].set_xlabel(OMEGA_LABEL)
    return fig


def _map_edges(x):
    x = np.asarray(x, dtype=np.float64)
    if x.size == 1:
        return np.array([x[0] - 0.5, x[0] + 0.5])
    mid = 0.5 * (x[1:] + x[:-1])
    return np.concatenate(([2 * x[0] - mid[0]], mid, [2 * x[-1] - mid[-1]]))


def _map_axes(ax, omega_ref, ylabel, title):
    ax.set_xlabel(OMEGA_LABEL)
    ax.set_ylabel(ylabel)
    ax.grid(False)
    _secondary(ax, omega_ref)
    if title:
        ax.set_title(title)


def regime_map(ax, rmap, omega_ref, ylabel, title=None):
    """Draws a :class:`gearmodel.maps.RegimeMap` as a categorical image over the paper's
    axis (columns) and the map's parameter (rows); diverged points are black and counted
    in the legend. Returns the number of diverged points."""
    labels = list(rmap.labels)
    cmap = mpl.colors.ListedColormap([COLORS[k] for k in labels])
    norm = mpl.colors.BoundaryNorm(np.arange(len(labels) + 1) - 0.5, len(labels))
    ax.pcolormesh(_map_edges(rmap.omega * omega_ref), _map_edges(rmap.values), rmap.code,
                  cmap=cmap, norm=norm, rasterized=True)
    counts = rmap.counts()
    handles = [mpl.patches.Patch(color=COLORS[k], label=f"{k} ({counts[k]})")
               for k in labels if counts[k]]
    ax.legend(handles=handles, ncol=min(len(handles), 5), loc="upper center",
              bbox_to_anchor=(0.5, -0.22), frameon=False)
    _map_axes(ax, omega_ref, ylabel, title)
    return counts["diverged"]


def exponent_map(ax, rmap, omega_ref, ylabel, title=None, vmax=None):
    """Draws the maximal exponent of a RegimeMap (diverging colours around 0; diverged
    points black) and returns the colour mesh (for a colour bar)."""
    lam = np.ma.masked_invalid(rmap.lam)
    if vmax is None:
        finite = np.isfinite(rmap.lam)
        vmax = float(np.max(np.abs(rmap.lam[finite]))) if finite.any() else 1.0
    cmap = mpl.colormaps["RdBu_r"].copy()
    cmap.set_bad("black")
    mesh = ax.pcolormesh(_map_edges(rmap.omega * omega_ref), _map_edges(rmap.values), lam,
                         cmap=cmap, norm=mpl.colors.TwoSlopeNorm(0.0, -vmax, vmax),
                         rasterized=True)
    _map_axes(ax, omega_ref, ylabel, title)
    return mesh
