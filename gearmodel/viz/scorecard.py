"""The scorecard picture (chapter 8): per diagram the model's regime strip and, above
it, the paper's claimed intervals coloured by the model's verdict on each."""

import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np

from . import plotting

#: the scorecard's verdict colours (teal to magenta: none is a regime colour of
#: :data:`gearmodel.viz.plotting.COLORS`) and marks (so that a verdict reads without colour too)
VERDICT_COLORS = {"reproduced": "#01665e", "reproduced qualitatively": "#80cdc1",
                  "not reproduced": "#d01c8b", "not checkable": "#bdbdbd"}
_VERDICT_INK = {"reproduced": "white", "reproduced qualitatively": "black",
                "not reproduced": "white", "not checkable": "black"}
VERDICT_MARKS = {"reproduced": "\u2714", "reproduced qualitatively": "\u2248",
                 "not reproduced": "\u2718", "not checkable": "?"}


def _lanes(extents):
    """Returns (lane of each (lo, hi) extent, number of lanes): extents packed so that
    none overlaps another in its lane (touching ends are allowed)."""
    lanes, out = [], []
    for lo, hi in extents:
        for k, lane in enumerate(lanes):
            if all(hi <= a or lo >= b for a, b in lane):
                break
        else:
            k = len(lanes)
            lanes.append([])
        lanes[k].append((lo, hi))
        out.append(k)
    return out, len(lanes)


def _claimed_text(text):
    return text.replace("lambda", "\u03bb").replace("<=", "\u2264")


def _label_runs(omega, regimes):
    """Returns {label: [(start, width), ...]}: runs of equal regime labels on ``omega``,
    each grid point owning the half-way intervals to its neighbours."""
    w = np.asarray(omega, dtype=np.float64)
    edges = np.concatenate(([w[0]], 0.5 * (w[1:] + w[:-1]), [w[-1]]))
    runs = {}
    start = 0
    for j in range(1, len(regimes) + 1):
        if j == len(regimes) or regimes[j].label != regimes[start].label:
            runs.setdefault(regimes[start].label, []).append(
                (edges[start], edges[j] - edges[start]))
            start = j
    return runs


def scorecard(verdicts, titles=None, width=7.5):
    """Returns the scorecard figure: one row (axes) per diagram that claims are judged on,
    in the order the claims first use it; in each row the model's regime strip (bottom)
    and, above it on the same frequency axis, one box per claimed interval
    (:class:`gearmodel.paper.claims.Span`) in its verdict's colour (:data:`VERDICT_COLORS`),
    labelled with the claim's id, its verdict mark and, where it fits, what is claimed.

    Parameters
    ----------
    verdicts : list of gearmodel.paper.claims.Verdict
        As returned by :func:`gearmodel.paper.claims.evaluate`; claims without spans (no
        interval on a diagram) are listed under the rows.
    titles : dict, optional
        ``{case: title}`` of the rows (default: the case names).
    width : float
        Figure width in inches.

    Returns
    -------
    matplotlib.figure.Figure
        The rows are ``fig.axes[:n_rows]``; each row's claim boxes are its ``patches``
        (in span order), the regime strip its ``collections``.
    """
    titles = titles or {}
    rows = {}                                   # case -> (diagram, [(verdict id, span)])
    for v in verdicts:
        for s in v.spans:
            rows.setdefault(s.diagram.case, (s.diagram, []))[1].append((v.id, s))
    if not rows:
        raise ValueError("verdicts must hold at least one claim with spans (from "
                         "gearmodel.paper.claims.evaluate)")
    w_lo = min(float(d.paper_omega[0]) for d, _ in rows.values())
    w_hi = max(float(d.paper_omega[-1]) for d, _ in rows.values())
    # axis units taken by one character of the boxes' 9 pt labels
    units_per_char = (w_hi - w_lo) / (0.85 * width) * 9 * 0.62 / 72

    def extent(cid, s):
        # a box too narrow for its id takes the id's width in its lane, so the id fits
        half = 0.5 * max(s.hi - s.lo, units_per_char * (len(cid) + 1.5))
        mid = 0.5 * (s.lo + s.hi)
        return mid - half, mid + half

    packed = {case: _lanes([extent(cid, s) for cid, s in items])
              for case, (_, items) in rows.items()}
    heights = [1.0 + n for _, n in packed.values()]
    fig, axes = plt.subplots(len(rows), 1, sharex=True, squeeze=False,
                             figsize=(width, 0.9 + 0.34 * sum(heights) + 0.3 * len(rows)),
                             height_ratios=heights, layout="constrained")
    axes = axes[:, 0]
    seen = set()
    for ax, (case, (d, items)) in zip(axes, rows.items()):
        lane_of, n_lanes = packed[case]
        for label, runs in _label_runs(d.paper_omega, d.regimes).items():
            ax.broken_barh(runs, (0.1, 0.8), facecolors=plotting.COLORS[label], lw=0)
            seen.add(label)
        for (cid, s), k in zip(items, lane_of):
            y = 1.1 + k
            ax.add_patch(mpl.patches.Rectangle((s.lo, y), s.hi - s.lo, 0.8, lw=0.5,
                                               facecolor=VERDICT_COLORS[s.verdict],
                                               edgecolor="#333333"))
            short = f"{VERDICT_MARKS[s.verdict]}{cid}"
            text = f"{short} {_claimed_text(s.claimed)}"
            fits = s.hi - s.lo >= units_per_char * (len(text) + 1)
            ax.text(0.5 * (s.lo + s.hi), y + 0.4, text if fits else short, ha="center",
                    va="center", fontsize=9, clip_on=True,
                    color=_VERDICT_INK[s.verdict] if fits or s.hi - s.lo >= units_per_char
                    * (len(short) + 0.5) else "black")
        ax.set_ylim(0, 1.0 + n_lanes)
        ax.set_yticks([0.5] + [1.5 + k for k in range(n_lanes)],
                      ["model"] + ["paper"] * n_lanes, fontsize=9)
        ax.tick_params(axis="y", length=0)
        ax.grid(False)
        ax.set_title(titles.get(case, case), loc="left", fontsize=9.5)
    axes[-1].set_xlim(w_lo, w_hi)
    axes[-1].set_xlabel(plotting.OMEGA_LABEL)
    # the tally in the legend's order (claims.tally's count; viz does not import the claims)
    count = {k: sum(v.verdict == k for v in verdicts) for k in VERDICT_COLORS}
    fig.legend(handles=[mpl.patches.Patch(facecolor=VERDICT_COLORS[k], edgecolor="#333333",
                                          label=f"{VERDICT_MARKS[k]} {k} ({n})")
                        for k, n in count.items()],
               loc="outside upper center", ncol=4, frameon=False, fontsize=9,
               title=f"{len(verdicts)} claims of the paper: boxes = the paper's intervals, "
                     "coloured by the verdict of the model", title_fontsize=9.5)
    loose = [v for v in verdicts if not v.spans]
    regimes = [mpl.patches.Patch(color=c, label=k) for k, c in plotting.COLORS.items()
               if k in seen]
    fig.legend(handles=regimes, loc="outside lower center", ncol=len(regimes),
               frameon=False, fontsize=9,
               title="model: the regime at each grid frequency" + (
                   "; not on a diagram: " + ", ".join(
                       f"{VERDICT_MARKS[v.verdict]}{v.id}" for v in loose) if loose else ""),
               title_fontsize=9)
    return fig
