"""The chapters' composite figures of given results: the friction law in time, a regime map
with its rows' onsets of chaos, stacked bifurcation panels, the sampling comparison, a
figure shown with its caption, and a series of phase portraits shown one after the other
with their captions.

They draw what they are given (the paper's study computes it, :mod:`gearmodel.paper`);
the panels are those of :mod:`gearmodel.viz.plotting`, in its style.
"""

import matplotlib.pyplot as plt
import numpy as np

from .. import api
from . import plotting


def friction_figure(curves, omega_ref, title=None, ncol=1):
    """Returns ``(figure, t, traces)``: friction coefficients mu(t) over three mesh
    periods at the paper's w = 200 (figures 21 and 31), one line per curve.

    Parameters
    ----------
    curves : sequence of (GearParams, str or None, dict)
        Per line: the parameters (their friction law), the legend label (None: no
        label) and keyword arguments of ``Axes.plot`` (e.g. ``dict(lw=0.5)``).
    omega_ref : float
        The paper's axis per unit w_h* (:func:`gearmodel.paper.study.omega_ref`).
    title : str, optional
        Axes title.
    ncol : int
        Columns of the legend (drawn only if some curve has a label), below the axes.

    Returns
    -------
    figure : matplotlib.figure.Figure
    t : ndarray (3001,)
        Dimensionless time, 0 to three mesh periods.
    traces : list of ndarray (3001,)
        mu(t) of each curve, in order.
    """
    w = 200 / omega_ref
    T = 2 * np.pi / w
    t = np.linspace(0, 3 * T, 3001)
    fig, ax = plt.subplots(figsize=(7.5, 2.8))
    ax.ticklabel_format(useOffset=False)
    traces = []
    for p, label, style in curves:
        mu = api.friction_trace(p, w, t)
        traces.append(mu)
        if label is None:
            ax.plot(t / T, mu, **style)
        else:
            ax.plot(t / T, mu, label=plotting.tex(label), **style)
    ax.set_xlabel("time / mesh period (dimensionless)")
    ax.set_ylabel(r"$\mu(t)$ (dimensionless)")
    if title:
        ax.set_title(plotting.tex(title))
    if any(label is not None for _, label, _ in curves):
        # below the axes: the curves fill the whole time range
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.28), ncol=ncol, frameon=False)
    return fig, t, traces


def map_figure(rmap, label, omega_ref, chaos):
    """Returns the figure of a regime map: (a) the regime over the paper's axis and the
    map's parameter, (b) its maximal exponent, each row's onset of sustained chaos marked
    by a triangle (chapter 9).

    Parameters
    ----------
    rmap : gearmodel.services.maps.RegimeMap
        The map (rows: parameter values, columns: frequencies).
    label : str
        The name of the map's parameter (the y-axis label).
    omega_ref : float
        The paper's axis per unit w_h*.
    chaos : ndarray (m,)
        Per row, the onset of sustained chaos on the paper's axis (NaN where none:
        :func:`gearmodel.paper.maps.onsets`).

    Returns
    -------
    matplotlib.figure.Figure
        Two axes (a), (b) and the colour bar of (b).
    """
    fig, (a, b) = plt.subplots(2, 1, figsize=(7.5, 7.4), sharex=True)
    label = plotting.tex(label)
    plotting.regime_map(a, rmap, omega_ref, label,
                        title=f"(a) regime over $\\omega$ and {label}")
    a.plot(chaos, rmap.values, "w^", ms=4, mec="k", mew=0.5, label="onset of sustained chaos")
    mesh = plotting.exponent_map(b, rmap, omega_ref, label,
                                 title="(b) maximal Lyapunov exponent", top_axis=False)
    fig.colorbar(mesh, ax=b, label=r"$\lambda_{max}$")
    b.plot(chaos, rmap.values, "k^", ms=4, mfc="none", mew=0.7)
    a.set_xlabel("")
    return fig


def stacked_bifurcations(diagrams, titles, omega_ref, height=4.6, size=0.2):
    """Returns a figure of bifurcation panels stacked top to bottom on one shared axis,
    the axis label under the last one only.

    Parameters
    ----------
    diagrams : sequence of gearmodel.paper.study.Diagram
        Each drawn from its ``bif``.
    titles : sequence of str
        One panel title per diagram.
    omega_ref : float
        The paper's axis per unit w_h*.
    height : float
        Figure height in inches (the width is 7.5).
    size : float
        Marker size of the points, as for :func:`gearmodel.viz.plotting.bifurcation`.

    Returns
    -------
    matplotlib.figure.Figure
        One axes per diagram, in order.
    """
    fig, axes = plt.subplots(len(diagrams), 1, figsize=(7.5, height), sharex=True,
                             squeeze=False)
    axes = axes[:, 0]
    for k, (ax, d, title) in enumerate(zip(axes, diagrams, titles)):
        plotting.bifurcation(ax, d.bif, omega_ref, size=size, title=plotting.tex(title),
                             top_axis=k == 0)
    for ax in axes[:-1]:
        ax.set_xlabel("")
    return fig


def sampling_figure(exact, near):
    """Returns the two section panels of chapter 6 in the (x9, x10) plane: the orbit
    sampled exactly at t = kT (left) and at the nearest step of a fixed h = 0.05 (right).

    Parameters
    ----------
    exact, near : ndarray (n, 10)
        The two Poincare sections of one orbit.

    Returns
    -------
    matplotlib.figure.Figure
        Two axes on one scale (shared x and y), titled by the regime of ``exact`` and
        the number of distinct points of ``near``
        (:func:`gearmodel.api.distinct_points`).
    """
    # one scale for both: the exact samples' spread (~1e-8) is then seen beside the
    # nearest-step cloud's instead of being zoomed into its own cloud
    fig, (a, b) = plt.subplots(1, 2, figsize=(7.5, 3.2), sharex=True, sharey=True)
    a.plot(exact[:, 8], exact[:, 9], "o", ms=4)
    a.set_title(f"exact sampling: {api.regime(exact)}")
    spread = np.ptp(exact[:, 8:10], axis=0)
    a.text(0.03, 0.03, f"all {len(exact)} points within\n{spread[0]:.1e} \u00d7 {spread[1]:.1e}",
           transform=a.transAxes, fontsize=9, va="bottom", color="#444444")
    b.plot(near[:, 8], near[:, 9], ".", ms=3, color="tab:red")
    b.set_title(f"nearest step of $h$ = 0.05: {api.distinct_points(near)} distinct points")
    for ax in (a, b):
        ax.set_xlabel(plotting.axis_label(8))
        ax.set_ylabel(plotting.axis_label(9))
        ax.ticklabel_format(useOffset=False)        # the points differ by ~1e-8
    return fig


def show_with_caption(number, text):
    """Shows the figure drawn so far (``plt.show()``) and returns its caption, which a
    chapter's cell ends with so that the caption is displayed under the figure.

    Parameters
    ----------
    number : str or int
        The figure's number or label, as for :func:`gearmodel.viz.plotting.caption`.
    text : str
        The caption.

    Returns
    -------
    IPython.display.Markdown
        ``plotting.caption(number, text)``.
    """
    plt.show()
    return plotting.caption(number, text)


def show_portraits(portraits, title, caption, **fields):
    """Draws, shows and captions each portrait in turn (a chapter's figures of phase
    trajectories and Poincare maps): :func:`gearmodel.viz.plotting.phase_and_poincare`,
    ``plt.show()``, then the caption displayed under it.

    Parameters
    ----------
    portraits : iterable of gearmodel.paper.figures.Portrait
        ``number``, ``w`` (the paper's axis), ``w_h``, ``trajectory``, ``section`` and
        ``reference`` (a section drawn over panel (b), or None).
    title, caption : str
        Format strings of each figure's title and caption, filled with ``number``, ``w``,
        ``w_h``, ``regime`` (of the section, :func:`gearmodel.api.regime`), ``status``
        (of the trajectory) and ``fields``.
    **fields
        Further values the format strings name (e.g. ``k_w=0.248``).

    Returns
    -------
    None
    """
    from IPython.display import display
    for pt in portraits:
        values = dict(fields, number=pt.number, w=pt.w, w_h=pt.w_h,
                      regime=api.regime(pt.section), status=pt.trajectory.status)
        plotting.phase_and_poincare(pt.trajectory, pt.section, title.format(**values),
                                    reference=pt.reference)
        plt.show()
        display(plotting.caption(pt.number, caption.format(**values)))
