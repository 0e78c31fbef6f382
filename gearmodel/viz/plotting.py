"""One figure style for the whole book, and the plots every chapter shares.

Every frequency axis is the paper's (w = omega_ref * w_h*) with w_h* on a secondary axis;
diverged frequencies are marked, never silently dropped.

The style and the drawing primitives that every figure module composes (diagrams,
exponent curves, regime strips, spectra, tables) stay in one module, past the house's
~500 lines, so that the one style and the axes it governs change in one place.
"""

import re

import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np

from ..api import X10

#: the book's and the CLI's style: the page is 7.5 in wide, so figures are drawn at that
#: width with no font under 9 pt; tick labels are never shifted by an offset
STYLE = {
    "figure.figsize": (7.5, 3.4), "figure.dpi": 110, "savefig.dpi": 110,
    "font.size": 9.5, "axes.titlesize": 10, "axes.labelsize": 9.5, "legend.fontsize": 9,
    "xtick.labelsize": 9, "ytick.labelsize": 9, "legend.title_fontsize": 9,
    "axes.formatter.useoffset": False, "axes.grid": True, "grid.alpha": 0.25,
    "axes.spines.top": False, "axes.spines.right": False, "lines.linewidth": 1.0,
    "figure.constrained_layout.use": True,
}
COLORS = {"period-1": "#1f77b4", "period-n": "#2ca02c", "quasi-periodic": "#ff7f0e",
          "chaotic": "#d62728", "aperiodic": "#9467bd",
          # labelled quasi-periodic, the torus not confirmed (gearmodel.paper.tori)
          "aperiodic (unresolved)": "#c5b0d5", "diverged": "#000000"}
SYMBOLS = {i: s for i, s in enumerate([r"$x_1=y_p$", r"$x_2=\dot y_p$", r"$x_3=x_p$",
                                       r"$x_4=\dot x_p$", r"$x_5=y_g$", r"$x_6=\dot y_g$",
                                       r"$x_7=x_g$", r"$x_8=\dot x_g$", r"$x_9=\delta$",
                                       r"$x_{10}=\dot\delta$"])}
OMEGA_LABEL = r"paper axis $\omega = \omega_{ref}\,\omega_h^*$ (paper's frequency units)"
#: the state coordinates are dimensionless (the paper's scaling)
UNIT = " (dimensionless)"

#: ASCII notation of the case descriptions and their mathtext, in the order replaced
_TEX = ((re.compile(r"delta_F\* ~ N\(0, ([0-9.]+)\^2\)"), r"$\\delta_F^* \\sim N(0, \1^2)$"),
        (re.compile(r"\bmu0\b"), r"$\\mu_0$"), (re.compile(r"\bk_w\b"), r"$k_w$"),
        (re.compile(r"\bkappa\b"), r"$\\kappa$"), (re.compile(r"\bS_avg\b"), r"$S_{avg}$"),
        (re.compile(r"\be_v\*"), r"$e_v^*$"), (re.compile(r"(?<!\$)\be_v\b"), r"$e_v$"),
        (re.compile(r"\bb_c\b"), r"$b_c$"), (re.compile(r"\bx10\b"), r"$x_{10}$"),
        (re.compile(r"\bw = "), r"$\\omega$ = "))


def tex(text):
    """Returns ``text`` with the ASCII notation of the case descriptions written in
    mathtext ("delta_F* ~ N(0, 0.01^2)", "mu0", "k_w", "kappa", "x10", "w = "); what is
    already between ``$`` signs is left as it is.

    Parameters
    ----------
    text : str
        A title or legend label.

    Returns
    -------
    str
    """
    parts = str(text).split("$")
    for k in range(0, len(parts), 2):           # the even parts are outside mathtext
        for pattern, repl in _TEX:
            parts[k] = pattern.sub(repl, parts[k])
    return "$".join(parts)


def axis_label(i):
    """Returns the axis label of state coordinate ``i``: its symbol and "(dimensionless)".

    Parameters
    ----------
    i : int
        0-9 (x1-x10).

    Returns
    -------
    str
    """
    return SYMBOLS[i] + UNIT


def legend_outside(ax, **kw):
    """Draws ``ax``'s legend to the right of the axes, outside the data.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    **kw
        Further arguments of ``Axes.legend`` (e.g. ``handles``, ``ncol``).

    Returns
    -------
    matplotlib.legend.Legend
    """
    kw.setdefault("loc", "upper left")
    kw.setdefault("bbox_to_anchor", (1.01, 1.0))
    kw.setdefault("borderaxespad", 0.0)
    kw.setdefault("frameon", False)
    return ax.legend(**kw)


def use():
    """Applies the book's matplotlib style (:data:`STYLE`) to ``matplotlib.rcParams``.

    Returns
    -------
    None
    """
    mpl.rcParams.update(STYLE)


def _secondary(ax, omega_ref):
    sec = ax.secondary_xaxis("top", functions=(lambda w: w / omega_ref,
                                               lambda w: w * omega_ref))
    sec.set_xlabel(r"$\omega_h^*$ (dimensionless mesh frequency)")
    return sec


def bifurcation(ax, bif, omega_ref, component=X10, color="k", size=0.15, title=None,
                top_axis=True):
    """Plots stroboscopic samples of ``component`` against the paper's axis; marks
    diverged frequencies with red ticks at the bottom. Returns the number diverged.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    bif : gearmodel.api.Bifurcation
        ``omega`` (n,) in w_h*, ``points`` (n, m, 10), ``diverged`` (n,).
    omega_ref : float
        The paper's axis per unit w_h*.
    component : int
        State coordinate plotted (default x10).
    color : str
        Colour of the points.
    size : float
        Marker size / 4.
    title : str, optional
        Axes title.
    top_axis : bool
        Draw the w_h* axis on top (small multiples draw it on their top panel only).

    Returns
    -------
    int
        The number of diverged frequencies.
    """
    w = bif.omega * omega_ref
    y = bif.points[:, :, component]
    ax.plot(np.repeat(w, y.shape[1]), y.ravel(), linestyle="none", marker=".",
            ms=size * 4, color=color, rasterized=True)
    bad = bif.diverged
    if bad.any():
        lo = np.nanmin(y) if np.isfinite(y).any() else 0.0
        ax.plot(w[bad], np.full(bad.sum(), lo), "|", color="red", ms=8,
                label=f"diverged ({bad.sum()})")
        legend_outside(ax)
    ax.set_xlabel(OMEGA_LABEL)
    ax.set_ylabel(SYMBOLS[component] + " at $t = kT$" + UNIT)
    _xlim(ax, w)
    if top_axis:
        _secondary(ax, omega_ref)
    if title:
        ax.set_title(title)
    return int(bad.sum())


def lyapunov(ax, curve, omega_ref, title=None, threshold=None, top_axis=True):
    """Plots the maximal exponent against the paper's axis (NaN = diverged, marked), with
    a band of two standard errors either side where the curve has them.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    curve : gearmodel.api.LyapunovCurve
        ``omega`` (n,) in w_h*, ``lam`` (n,) and ``err`` (n,) or None.
    omega_ref : float
        The paper's axis per unit w_h*.
    title : str, optional
        Axes title.
    threshold : float, optional
        A chaos threshold drawn as a dashed line (with a legend).
    top_axis : bool
        Draw the w_h* axis on top (a figure draws it once, on its top panel).

    Returns
    -------
    None
    """
    w = curve.omega * omega_ref
    err = getattr(curve, "err", None)
    if err is not None and np.isfinite(err).any():
        # two standard errors by batch means either side (gearmodel.dynamics.blocks)
        ax.fill_between(w, curve.lam - 2 * err, curve.lam + 2 * err, color="#999999",
                        alpha=0.5, lw=0, label=r"$\pm 2$ standard errors")
    ax.plot(w, curve.lam, "-", color="#333333", lw=0.8)
    ax.axhline(0.0, color="k", lw=0.6)
    if threshold is not None:
        ax.axhline(threshold, color="#d62728", lw=0.6, ls="--",
                   label=f"chaos threshold {threshold:g}")
    bad = ~np.isfinite(curve.lam)
    if bad.any():
        ax.plot(w[bad], np.zeros(bad.sum()), "x", color="red", label="diverged")
    if ax.get_legend_handles_labels()[1]:
        legend_outside(ax)
    ax.set_xlabel(OMEGA_LABEL)
    ax.set_ylabel(r"$\lambda_{max}$ (per unit dimensionless time)")
    _xlim(ax, w)
    if top_axis:
        _secondary(ax, omega_ref)
    if title:
        ax.set_title(title)


def _xlim(ax, w):
    """Sets the x-limits to the grid's ends; a one-frequency grid keeps matplotlib's own
    (equal limits make a singular transform and a warning)."""
    if w[-1] > w[0]:
        ax.set_xlim(w[0], w[-1])


def regime_strip(ax, omega, regimes, omega_ref):
    """Draws a colour strip of the regime labels along the paper's axis.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    omega : array_like (n,)
        Grid frequencies w_h*.
    regimes : sequence of gearmodel.dynamics.Regime
        One per frequency, coloured by :data:`COLORS`.
    omega_ref : float
        The paper's axis per unit w_h*.

    Returns
    -------
    None
    """
    w = np.asarray(omega) * omega_ref
    edges = np.concatenate(([w[0]], 0.5 * (w[1:] + w[:-1]), [w[-1]]))
    for j, r in enumerate(regimes):
        ax.axvspan(edges[j], edges[j + 1], color=COLORS[r.label], lw=0)
    ax.set_yticks([])
    ax.set_ylabel("regime")
    ax.set_xlabel(OMEGA_LABEL)
    _xlim(ax, w)
    handles = [mpl.patches.Patch(color=c, label=k) for k, c in COLORS.items()
               if any(r.label == k for r in regimes)]
    # below the tick labels and the axis label (about 34 pt), whatever the strip's height
    below = mpl.transforms.ScaledTranslation(0, -34 / 72, ax.figure.dpi_scale_trans)
    ax.legend(handles=handles, ncol=len(handles), loc="upper center",
              bbox_to_anchor=(0.5, 0.0), bbox_transform=ax.transAxes + below, frameon=False)


#: a Poincare panel spans at least this fraction of the phase trajectory's range in each
#: coordinate: section points closer than that read as one point, and their spread is
#: written in the panel (a period-1 point is not zoomed into a ring that reads as a torus)
MIN_SECTION_SPAN = 0.05


def recurrence(section, max_lag=60, rtol=1e-3):
    """Returns the smallest lag N >= 2 (in mesh periods) after which the section points
    repeat, ``max|s[k+N] - s[k]| <= rtol * spread``, or None.

    A period-1 orbit of the mesh forcing that the eccentric terms (at w/z) modulate
    comes back only after z mesh periods: its section is a small closed ring of z points.

    Parameters
    ----------
    section : ndarray (n, dim)
        Poincare section points (finite rows).
    max_lag : int
        Largest lag tried (at most n // 2).
    rtol : float
        Tolerance relative to the largest coordinate spread of the points.

    Returns
    -------
    int or None
    """
    s = np.asarray(section, dtype=np.float64)
    if s.ndim != 2 or len(s) < 4:
        return None
    spread = float(np.max(np.ptp(s, axis=0)))
    if spread == 0.0:
        return None
    for lag in range(2, min(max_lag, len(s) // 2) + 1):
        if np.max(np.abs(s[lag:] - s[:-lag])) <= rtol * spread:
            return lag
    return None


def phase_and_poincare(traj, section, title, i=8, j=9, reference=None):
    """Returns a figure: (a) the phase trajectory x_i-x_j of ``traj`` (a Trajectory),
    (b) the Poincare section points (n, 10) in the same plane.

    Panel (b) spans at least :data:`MIN_SECTION_SPAN` of the trajectory's range in each
    coordinate; where its points are closer than that, the panel says how far apart
    they are and, if they repeat after N > 1 mesh periods (:func:`recurrence`), that
    they form a ring closing after N periods (a forcing at w/N), not a torus.

    Parameters
    ----------
    traj : gearmodel.dynamics.Trajectory
        ``x`` (m, 10); non-finite rows (diverged) are left out.
    section : ndarray (n, 10)
        Poincare samples; non-finite rows are left out and the panel says "diverged".
    title : str
        Figure title.
    i, j : int
        The coordinates plotted (default x9, x10).
    reference : ndarray (m, 10), optional
        A second section drawn over panel (b) as black crosses, labelled "without
        perturbation" (figures 40-44: the clean section under the perturbed one).

    Returns
    -------
    matplotlib.figure.Figure
        Two axes, (a) and (b).
    """
    fig, (a, b) = plt.subplots(1, 2, figsize=(7.5, 3.1))
    x = traj.x[np.all(np.isfinite(traj.x), axis=1)]
    a.plot(x[:, i], x[:, j], "-", lw=0.4, color="#1f77b4")
    a.set_xlabel(axis_label(i))
    a.set_ylabel(axis_label(j))
    a.set_title("(a) phase trajectory")
    s = section[np.all(np.isfinite(section), axis=1)]
    b.plot(s[:, i], s[:, j], ".", ms=3, color="#d62728")
    b.set_xlabel(axis_label(i))
    b.set_ylabel(axis_label(j))
    b.set_title(f"(b) Poincaré map ({len(s)} points)")
    if len(s) and len(x):
        rng = np.ptp(x[:, [i, j]], axis=0)
        lo, hi = s[:, [i, j]].min(axis=0), s[:, [i, j]].max(axis=0)
        spread = hi - lo
        narrow = (spread < MIN_SECTION_SPAN * rng) & (rng > 0)
        for k, set_lim in enumerate((b.set_xlim, b.set_ylim)):
            if narrow[k]:
                mid, half = 0.5 * (lo[k] + hi[k]), 0.5 * MIN_SECTION_SPAN * rng[k]
                set_lim(mid - half, mid + half)
        if narrow.all():
            lag = recurrence(s)
            note = (f"all points within {spread[0]:.1e} \u00d7 {spread[1]:.1e}\n"
                    f"(axes: {100 * MIN_SECTION_SPAN:g}% of the trajectory's range)")
            if lag:
                note += (f";\na ring repeating every {lag} mesh periods\n"
                         f"(forcing at \u03c9/{lag}: eccentric terms, \u03c9/z), not a torus")
            b.text(0.03, 0.03, note, transform=b.transAxes, fontsize=9, va="bottom",
                   color="#444444")
    if len(s) < len(section):
        b.text(0.5, 0.5, "diverged", transform=b.transAxes, ha="center", color="red")
    for ax in (a, b):
        ax.ticklabel_format(useOffset=False)        # no "1e-5+1.164" axis offset
    fig.suptitle(tex(title))
    if reference is not None:
        b.plot(reference[:, i], reference[:, j], "k+", ms=6, label="without perturbation")
        b.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), frameon=False)
    return fig



def caption(number, text):
    """Returns a Markdown caption "**Figure N.** text" to display under a figure.

    Parameters
    ----------
    number : str or int
        The figure's number or label ("21", "V1", ...).
    text : str
        The caption.

    Returns
    -------
    IPython.display.Markdown
    """
    from IPython.display import Markdown
    return Markdown(f"**Figure {number}.** {text}")


def table(rows, header):
    """Returns a Markdown table of ``rows`` (sequences of cells) under ``header``.

    Parameters
    ----------
    rows : sequence of sequence
        Cells, written with ``str``; "|" is escaped.
    header : sequence of str
        Column titles.

    Returns
    -------
    IPython.display.Markdown
    """
    from IPython.display import Markdown
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in rows:
        lines.append("| " + " | ".join(str(c).replace("|", "\\|") for c in r) + " |")
    return Markdown("\n".join(lines))


def diagram_figure(d, omega_ref, title, threshold=None, strip=True):
    """Returns the standard two-panel figure of a :class:`gearmodel.paper.study.Diagram`:
    (a) the bifurcation diagram of x10, (b) the maximal exponent, and a regime strip.

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
        ``bif``, ``curve`` and ``regimes``.
    omega_ref : float
        The paper's axis per unit w_h*.
    title : str
        Title of panel (a), after "(a) ".
    threshold : float, optional
        The chaos threshold drawn in panel (b).
    strip : bool
        Add the regime strip as a third panel.

    Returns
    -------
    matplotlib.figure.Figure
        Three axes (two without the strip).
    """
    rows = 3 if strip else 2
    ratios = [3, 2, 0.35][:rows]
    fig, axes = plt.subplots(rows, 1, figsize=(7.5, 7.2 if strip else 5.6),
                             height_ratios=ratios)
    bifurcation(axes[0], d.bif, omega_ref, title=tex(f"(a) {title}"),
                size=0.15 if strip else 0.3)
    lyapunov(axes[1], d.curve, omega_ref, title="(b) maximal Lyapunov exponent",
             threshold=threshold, top_axis=False)
    if strip:
        regime_strip(axes[2], d.bif.omega, d.regimes, omega_ref)
    return fig


def small_multiples(diagrams, titles, omega_ref):
    """Returns a figure of one bifurcation panel per diagram, sharing the axis.

    Parameters
    ----------
    diagrams : sequence of gearmodel.paper.study.Diagram
    titles : sequence of str
        One panel title per diagram.
    omega_ref : float
        The paper's axis per unit w_h*.

    Returns
    -------
    matplotlib.figure.Figure
        One axes per diagram, top to bottom.
    """
    fig, axes = plt.subplots(len(diagrams), 1, figsize=(7.5, 2.1 * len(diagrams) + 0.4),
                             sharex=True, squeeze=False)
    for k, (ax, d, t) in enumerate(zip(axes[:, 0], diagrams, titles)):
        bifurcation(ax, d.bif, omega_ref, size=0.25, top_axis=k == 0)
        ax.set_title(tex(t), fontsize=9.5)
        ax.set_xlabel("")
    axes[-1, 0].set_xlabel(OMEGA_LABEL)
    return fig


#: the frequency axis of the power spectra (figures 45, 46)
FREQUENCY_LABEL = "frequency (cycles per unit dimensionless time)"
#: the power axis of the spectra: x10 is dimensionless, its density is per unit frequency
PSD_LABEL = "PSD of $x_{10}$\n(per cycle per unit time)"


def spectrum_figure(spectra, names, titles, figsize=(7.5, 3.0), ylim=None):
    """Returns a figure of power spectral densities of x10, one panel per name, stacked
    and sharing the frequency axis (0-3 cycles per unit time).

    Parameters
    ----------
    spectra : dict
        As returned by :func:`gearmodel.paper.perturbation.spectra`: arrays
        ``f_<name>`` and ``psd_<name>`` for each name.
    names : sequence of str
        The spectra to draw, top to bottom (e.g. "perturbed", "clean").
    titles : sequence of str
        One panel title per name.
    figsize : tuple of float
        Figure size in inches.
    ylim : (float, float), optional
        The PSD range, for spectra compared across figures (default: matplotlib's).

    Returns
    -------
    matplotlib.figure.Figure
        One axes per name, in order.
    """
    fig, axes = plt.subplots(len(names), 1, figsize=figsize, sharex=True, sharey=True,
                             squeeze=False)
    for ax, name, title in zip(axes[:, 0], names, titles):
        ax.semilogy(spectra[f"f_{name}"], spectra[f"psd_{name}"], lw=0.6)
        ax.set_ylabel(PSD_LABEL)
        ax.set_title(tex(title))
        ax.set_xlim(0, 3)
        if ylim is not None:
            ax.set_ylim(*ylim)
    axes[-1, 0].set_xlabel(FREQUENCY_LABEL)
    return fig


def common_psd_range(spectra, names, f_max=3.0):
    """Returns the (low, high) range of the positive PSD values of ``names`` up to
    ``f_max``, widened by a factor 2 each way: one y range for spectra compared side by
    side.

    Parameters
    ----------
    spectra : dict
        Arrays ``f_<name>`` and ``psd_<name>`` for each name.
    names : sequence of str
        The spectra compared.
    f_max : float
        The highest frequency drawn (cycles per unit time).

    Returns
    -------
    (float, float)
    """
    vals = np.concatenate([spectra[f"psd_{n}"][(spectra[f"f_{n}"] <= f_max) &
                                               (spectra[f"psd_{n}"] > 0)] for n in names])
    return float(vals.min()) / 2.0, float(vals.max()) * 2.0


def convergence_figure(steps, curves):
    """Returns a log-log figure of errors against step size, one line per curve, and a
    slope-4 guide (RK4's order) through the first curve's first error.

    Parameters
    ----------
    steps : sequence of float
        The step sizes h_max.
    curves : sequence of (str, ndarray, ...)
        Per line: its label and the errors (one per step); further items (e.g. the
        observed orders) are not drawn.

    Returns
    -------
    matplotlib.figure.Figure
    """
    hs = np.asarray(steps, dtype=np.float64)
    fig, ax = plt.subplots(figsize=(7.5, 3.4))
    for name, errs, *_ in curves:
        ax.loglog(hs, errs, "o-", label=name)
    ax.loglog(hs, curves[0][1][0] * (hs / hs[0]) ** 4, "k:", label="slope 4")
    ax.set_xlabel("$h_{max}$ (dimensionless time)")
    ax.set_ylabel("max error of the samples" + UNIT)
    legend_outside(ax)
    return fig


def _map_edges(x):
    x = np.asarray(x, dtype=np.float64)
    if x.size == 1:
        return np.array([x[0] - 0.5, x[0] + 0.5])
    mid = 0.5 * (x[1:] + x[:-1])
    return np.concatenate(([2 * x[0] - mid[0]], mid, [2 * x[-1] - mid[-1]]))


def _map_axes(ax, omega_ref, ylabel, title, top_axis=True):
    ax.set_xlabel(OMEGA_LABEL)
    ax.set_ylabel(ylabel)
    ax.grid(False)
    if top_axis:
        _secondary(ax, omega_ref)
    if title:
        ax.set_title(title)


def regime_map(ax, rmap, omega_ref, ylabel, title=None):
    """Draws a :class:`gearmodel.services.maps.RegimeMap` as a categorical image over the
    paper's axis (columns) and the map's parameter (rows); diverged points are black and
    counted in the legend. Returns the number of diverged points.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    rmap : gearmodel.services.maps.RegimeMap
    omega_ref : float
        The paper's axis per unit w_h*.
    ylabel : str
        The map's parameter.
    title : str, optional
        Axes title.

    Returns
    -------
    int
        The number of diverged points.
    """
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


def exponent_norm(lam):
    """Returns the colour scale of exponents ``lam``: a TwoSlopeNorm centred at 0 from
    the smallest to the largest finite value (each side its own range, so that small
    negative exponents still span the blue half); a side with no value gets a tenth of
    the other side's range.

    Parameters
    ----------
    lam : array_like
        Exponents; NaN (diverged) ignored.

    Returns
    -------
    matplotlib.colors.TwoSlopeNorm
    """
    lam = np.asarray(lam, dtype=np.float64)
    finite = lam[np.isfinite(lam)]
    lo = float(finite.min()) if finite.size else -1.0
    hi = float(finite.max()) if finite.size else 1.0
    span = max(abs(lo), abs(hi)) or 1.0
    lo = lo if lo < 0 else -0.1 * span
    hi = hi if hi > 0 else 0.1 * span
    return mpl.colors.TwoSlopeNorm(0.0, lo, hi)


def exponent_map(ax, rmap, omega_ref, ylabel, title=None, vmax=None, top_axis=True):
    """Draws the maximal exponent of a RegimeMap (diverging colours around 0; diverged
    points black) and returns the colour mesh (for a colour bar).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    rmap : gearmodel.services.maps.RegimeMap
    omega_ref : float
        The paper's axis per unit w_h*.
    ylabel : str
        The map's parameter.
    title : str, optional
        Axes title.
    vmax : float, optional
        The colour scale is [-vmax, vmax] (default: the finite exponents' own range,
        centred at 0, :func:`exponent_norm`).
    top_axis : bool
        Draw the w_h* axis on top (a figure draws it once, on its top panel).

    Returns
    -------
    matplotlib.collections.QuadMesh
    """
    lam = np.ma.masked_invalid(rmap.lam)
    norm = (exponent_norm(rmap.lam) if vmax is None
            else mpl.colors.TwoSlopeNorm(0.0, -vmax, vmax))
    cmap = mpl.colormaps["RdBu_r"].with_extremes(bad="black")
    mesh = ax.pcolormesh(_map_edges(rmap.omega * omega_ref), _map_edges(rmap.values), lam,
                         cmap=cmap, norm=norm, rasterized=True)
    _map_axes(ax, omega_ref, ylabel, title, top_axis)
    return mesh
