"""The figures of the search over the paper's readings (chapter 11), drawn from what the
caller passes in: the claims counted per reading, the unknowns searched, the settled
shares of each claim, the diagrams of the best readings. Nothing here knows the search
itself (:mod:`gearmodel.paper.readings` computes it and calls these)."""

import matplotlib.pyplot as plt
import numpy as np

from . import plotting


def histogram(panels):
    """Returns a figure: the number of claims that hold per reading, one panel per group
    of claims, with the default reading (row 0) marked.

    Parameters
    ----------
    panels : sequence of (numpy.ndarray, int, str)
        Per panel: the claims that hold per reading (-1 where some were not judged; those
        readings are left out), how many claims the group has, and what it is (the
        title's start, e.g. "section 3.1's claims").

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, axes = plt.subplots(1, len(panels), figsize=(7.5, 3.4), constrained_layout=True)
    for ax, (held, n, what) in zip(axes, panels):
        ok = held >= 0
        bins = np.arange(n + 2) - 0.5
        ax.hist(held[ok], bins=bins, color="#4c72b0", edgecolor="white")
        ax.axvline(held[0], color="#c44e52", lw=2, label=f"default reading: {held[0]}")
        ax.set_xlabel(f"claims that hold (of {n})")
        ax.set_ylabel("readings")
        ax.set_title(f"{what}, {int(ok.sum())} readings", fontsize=10)
        ax.set_xlim(-0.5, n + 0.5)
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.22), frameon=False)
    return fig


def parameters(held, n, space, values):
    """Returns a figure: the claims that hold per reading against each unknown searched
    (a scatter for a range, the mean and the spread per level for a choice).

    Parameters
    ----------
    held : numpy.ndarray of int
        The claims that hold per reading (-1 where some were not judged: left out).
    n : int
        How many claims are counted (the y label).
    space : sequence
        The unknowns, each with a ``name``; a choice has ``levels``, a range has ``log``
        (drawn log-uniformly: a log axis) and ``default`` (a red line).
    values : callable
        ``values(name)``: the unknown over the readings, as ``held`` (floats for a range,
        level names for a choice).

    Returns
    -------
    matplotlib.figure.Figure
    """
    ok = held >= 0
    count = len(space)
    cols = 3
    rows = -(-count // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(7.5, 2.4 * rows), constrained_layout=True,
                             sharey=True, squeeze=False)
    rng = np.random.default_rng(0)          # jitter of the integer scores, for the eye only
    for ax, d in zip(axes.flat, space):
        v = values(d.name)[ok]
        h = held[ok]
        if not hasattr(d, "levels"):
            ax.scatter(v, h + rng.uniform(-0.2, 0.2, h.size), s=4, alpha=0.4,
                       color="#4c72b0")
            if d.log:
                ax.set_xscale("log")
                # the 2x/3x minor labels of a short decade overlap: major labels only
                ax.xaxis.set_minor_formatter(plt.NullFormatter())
            ax.axvline(d.default, color="#c44e52", lw=1)
        else:
            for k, lev in enumerate(d.levels):
                hk = h[v == lev]
                if hk.size:
                    ax.errorbar(k, hk.mean(), yerr=hk.std(), fmt="o", color="#4c72b0",
                                capsize=4)
                    ax.text(k, hk.max() + 0.3, f"n={hk.size}", ha="center", fontsize=9)
            ax.set_xticks(range(len(d.levels)), d.levels)
            ax.set_xlim(-0.6, len(d.levels) - 0.4)
        ax.set_title(d.name, fontsize=9.5)
        ax.set_xlabel(d.name)
    for ax in axes.flat[count:]:
        ax.axis("off")
    for ax in axes[:, 0]:
        ax.set_ylabel(f"claims that hold (of {n})")
    return fig


def claim_shares(settled):
    """Returns a figure: for each claim, the share of the readings that judged it under
    which it is reproduced and reproduced qualitatively.

    Parameters
    ----------
    settled : sequence
        One record per claim, top to bottom, with ``id``, ``judged``, ``reproduced`` and
        ``qualitative`` (numbers of readings).

    Returns
    -------
    matplotlib.figure.Figure
    """
    st = settled
    fig, ax = plt.subplots(figsize=(7.5, 4.2), constrained_layout=True)
    y = np.arange(len(st))[::-1]
    r = np.array([s.reproduced / s.judged for s in st])
    q = np.array([s.qualitative / s.judged for s in st])
    ax.barh(y, r, color="#55a868", label="reproduced")
    ax.barh(y, q, left=r, color="#dd8452", label="reproduced qualitatively")
    for yi, s in zip(y, st):
        ax.text(1.01, yi, f"{s.reproduced + s.qualitative}/{s.judged}", va="center",
                fontsize=9)
    ax.set_yticks(y, [s.id for s in st])
    ax.set_ylabel("claim")
    ax.set_xlim(0, 1.12)
    ax.set_xlabel("share of the readings searched (fraction)")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2, frameon=False)
    return fig


def diagrams(panels, threshold):
    """Returns a figure: side by side, the bifurcation diagram (top) and the largest
    Lyapunov exponent (bottom) of each reading.

    Parameters
    ----------
    panels : sequence of (str, gearmodel.api.Bifurcation, gearmodel.api.LyapunovCurve, float)
        Per column: its title, the diagram, the exponent curve and the reading's
        ``omega_ref`` (the frequency axis).
    threshold : float
        The exponent above which a non-periodic orbit is chaos (a line on the bottom row).

    Returns
    -------
    matplotlib.figure.Figure
    """
    ncol = len(panels)
    fig, axes = plt.subplots(2, ncol, figsize=(7.5, 6.0), sharex="col", sharey="row",
                             constrained_layout=True, squeeze=False)
    for k, (title, bif, curve, ref) in enumerate(panels):
        plotting.bifurcation(axes[0, k], bif, ref, size=0.3,
                             title=plotting.tex(title).replace("omega_ref", r"$\omega_{ref}$"))
        plotting.lyapunov(axes[1, k], curve, ref, threshold=threshold, top_axis=False)
        axes[0, k].set_xlabel("")
        axes[1, k].set_xlabel(r"paper axis $\omega$")
        for ax in axes[:, k]:
            # one legend for the figure, under it: a legend beside each narrow column
            # leaves its axes no width
            if ax.get_legend() is not None:
                ax.get_legend().remove()
            if k:
                ax.set_ylabel("")
                for child in ax.child_axes:
                    child.set_xlabel(r"$\omega_h^*$")
    handles, labels = axes[1, -1].get_legend_handles_labels()
    if labels:
        fig.legend(handles, labels, loc="outside lower center", ncol=len(labels))
    return fig
