"""The verdicts against the axis (chapter 8): one row per claim, the axis scale
omega_ref along x, each cell coloured by the claim's verdict at that scale, the fitted
scale and the scales of the paired boundaries marked."""

import matplotlib.pyplot as plt
import numpy as np

from . import plotting
from .scorecard import VERDICT_COLORS, VERDICT_MARKS

#: the colour of a cell where the claim is not judged at that scale
NOT_JUDGED = "white"


def _edges(x):
    x = np.asarray(x, dtype=np.float64)
    mid = 0.5 * (x[1:] + x[:-1])
    first = x[0] - (mid[0] - x[0]) if x.size > 1 else x[0] - 0.5
    last = x[-1] + (x[-1] - mid[-1]) if x.size > 1 else x[-1] + 0.5
    return np.concatenate(([first], mid, [last]))


def axis_band(ids, scales, rows, fitted, pairs, width=7.5):
    """Returns the figure of the verdicts against the axis scale.

    Parameters
    ----------
    ids : sequence of str
        The claims, one row each, top to bottom.
    scales : (m,) array_like
        The scales judged, increasing.
    rows : sequence of sequence of str
        Per claim, its verdict at each scale (a key of
        :data:`gearmodel.viz.scorecard.VERDICT_COLORS`, or "" where not judged).
    fitted : float
        The fitted scale (a solid line; NaN draws none).
    pairs : sequence of (float, str)
        The scale of each paired boundary and its label (dashed lines, labelled on top).
    width : float
        Figure width in inches.

    Returns
    -------
    matplotlib.figure.Figure
    """
    x = np.asarray(scales, dtype=np.float64)
    if x.ndim != 1 or x.size < 1 or np.any(np.diff(x) <= 0):
        raise ValueError(f"scales must be a non-empty increasing 1-D array, got {scales!r}")
    if len(rows) != len(ids) or any(len(r) != x.size for r in rows):
        raise ValueError(f"rows must have one row per id ({len(ids)}) of one verdict per "
                         f"scale ({x.size})")
    unknown = {v for r in rows for v in r if v and v not in VERDICT_COLORS}
    if unknown:
        raise ValueError(f"rows hold unknown verdicts {sorted(unknown)}; known: "
                         f"{', '.join(VERDICT_COLORS)}")
    plotting.use()
    fig, ax = plt.subplots(figsize=(width, 1.6 + 0.26 * len(ids)), layout="constrained")
    e = _edges(x)
    for i, r in enumerate(rows):
        for j, v in enumerate(r):
            ax.add_patch(plt.Rectangle((e[j], i - 0.45), e[j + 1] - e[j], 0.9,
                                       color=VERDICT_COLORS.get(v, NOT_JUDGED), lw=0))
    for s, _ in pairs:
        ax.axvline(s, color="black", lw=0.8, ls="--")
    if np.isfinite(fitted):
        ax.axvline(fitted, color="black", lw=1.6)
    ax.set_xlim(e[0], e[-1])
    ax.set_ylim(len(ids) - 0.5, -0.5)
    top = ax.twiny()
    top.set_xlim(ax.get_xlim())
    top.set_xticks([s for s, _ in pairs])
    top.set_xticklabels([t for _, t in pairs], rotation=35, ha="left", fontsize=7)
    top.tick_params(length=0, pad=1)
    ax.set_yticks(range(len(ids)))
    ax.set_yticklabels(ids)
    ax.set_xlabel("axis scale $\\omega_{ref}$ (paper's $\\omega$ per unit $\\omega_h^*$)")
    handles = [plt.Rectangle((0, 0), 1, 1, color=c, label=f"{VERDICT_MARKS[v]} {v}")
               for v, c in VERDICT_COLORS.items()]
    handles.append(plt.Rectangle((0, 0), 1, 1, facecolor=NOT_JUDGED, edgecolor="grey",
                                 label="not judged at this scale"))
    fig.legend(handles=handles, loc="outside lower center", ncol=3, fontsize=7, frameon=False)
    return fig
