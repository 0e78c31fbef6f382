"""The figures of the search over readings (:mod:`gearmodel.paper.search`): how many claims
hold per reading, which unknowns matter, and each claim's share of readings."""

import matplotlib.pyplot as plt
import numpy as np

from . import search, search_report


def histogram(res):
    """Returns a figure: the number of claims that hold per reading, for section 3.1's
    claims over every reading and for all searched claims over the fully judged ones,
    with the default reading marked.

    Parameters
    ----------
    res : gearmodel.paper.search.SearchResult

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.4), constrained_layout=True)
    for ax, ids, what in ((axes[0], search.SECTIONS["3.1"], "section 3.1's claims"),
                          (axes[1], search.SEARCHED, "all searched claims")):
        held = res.held(ids)
        ok = held >= 0
        bins = np.arange(len(ids) + 2) - 0.5
        ax.hist(held[ok], bins=bins, color="#4c72b0", edgecolor="white")
        ax.axvline(held[0], color="#c44e52", lw=2, label=f"default reading: {held[0]}")
        ax.set_xlabel(f"claims that hold (of {len(ids)})")
        ax.set_ylabel("readings")
        ax.set_title(f"{what}, {int(ok.sum())} readings", fontsize=10)
        ax.set_xlim(-0.5, len(ids) + 0.5)
        ax.legend(fontsize=8)
    return fig


def parameters(res, ids=None):
    """Returns a figure: the claims that hold per reading against each unknown of the
    search (a scatter for a range, the mean and the spread per level for a choice).

    Parameters
    ----------
    res : gearmodel.paper.search.SearchResult
    ids : sequence of str, optional
        The claims counted (default section 3.1's, judged on every reading).

    Returns
    -------
    matplotlib.figure.Figure
    """
    ids = search.SECTIONS["3.1"] if ids is None else ids
    held = res.held(ids)
    ok = held >= 0
    n = len(search.SPACE)
    cols = 5
    rows = -(-n // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(13, 2.6 * rows), constrained_layout=True,
                             sharey=True)
    rng = np.random.default_rng(0)          # jitter of the integer scores, for the eye only
    for ax, d in zip(axes.flat, search.SPACE):
        v = res.values(d.name)[ok]
        h = held[ok]
        if isinstance(d, search.Range):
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
                    ax.text(k, hk.max() + 0.3, f"n={hk.size}", ha="center", fontsize=7)
            ax.set_xticks(range(len(d.levels)), d.levels)
            ax.set_xlim(-0.6, len(d.levels) - 0.4)
        ax.set_title(d.name, fontsize=9)
    for ax in axes.flat[n:]:
        ax.axis("off")
    for ax in axes[:, 0]:
        ax.set_ylabel(f"claims that hold (of {len(ids)})")
    return fig


def claim_shares(res):
    """Returns a figure: for each searched claim, the share of the readings that judged it
    under which it is reproduced and reproduced qualitatively.

    Parameters
    ----------
    res : gearmodel.paper.search.SearchResult

    Returns
    -------
    matplotlib.figure.Figure
    """
    st = search_report.settle(res)
    fig, ax = plt.subplots(figsize=(9, 4.2), constrained_layout=True)
    y = np.arange(len(st))[::-1]
    r = np.array([s.reproduced / s.judged for s in st])
    q = np.array([s.qualitative / s.judged for s in st])
    ax.barh(y, r, color="#55a868", label="reproduced")
    ax.barh(y, q, left=r, color="#dd8452", label="reproduced qualitatively")
    for yi, s in zip(y, st):
        ax.text(1.01, yi, f"{s.reproduced + s.qualitative}/{s.judged}", va="center",
                fontsize=8)
    ax.set_yticks(y, [s.id for s in st])
    ax.set_xlim(0, 1.12)
    ax.set_xlabel("share of the readings searched")
    ax.legend(loc="lower right", fontsize=8)
    return fig
