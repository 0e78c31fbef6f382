"""Summaries of sweep results that chapters and the scorecard share: regime intervals,
transitions, the fit of the paper's frequency axis, and interval statistics."""

import math
from collections import Counter

import numpy as np


#: how a frequency that does not exist on the grid (a NaN from :func:`first`,
#: :func:`chaotic_band`, :func:`chaos_onset`) is written in tables and sentences
NONE_FOUND = "none in the range"


def w_text(value, fmt=".1f"):
    """Returns ``value`` formatted with ``fmt``, or :data:`NONE_FOUND` for a NaN.

    Parameters
    ----------
    value : float
        A frequency (or any number) that is NaN where nothing was found.
    fmt : str
        A format specification, e.g. ".1f".

    Returns
    -------
    str
    """
    v = float(value)
    return NONE_FOUND if math.isnan(v) else format(v, fmt)


def labels(regimes):
    """Returns the display labels ("period-4", "chaotic", ...) of a list of Regimes."""
    return [str(r) for r in regimes]


def segments(omega, regimes):
    """Returns ``[(w_start, w_end, label), ...]``: runs of equal labels along ``omega``."""
    labs = labels(regimes)
    out = []
    start = 0
    for j in range(1, len(labs) + 1):
        if j == len(labs) or labs[j] != labs[start]:
            out.append((float(omega[start]), float(omega[j - 1]), labs[start]))
            start = j
    return out


def first(omega, regimes, predicate):
    """Returns the first frequency whose Regime satisfies ``predicate`` (or NaN)."""
    for w, r in zip(omega, regimes):
        if predicate(r):
            return float(w)
    return float("nan")


def first_period(omega, regimes, n):
    """Returns the first frequency with a period-n orbit (NaN if none)."""
    return first(omega, regimes, lambda r: r.period == n)


def composition(omega, regimes, lo, hi):
    """Returns a Counter of the regime labels of the frequencies in [lo, hi]
    (``omega`` on the same axis as lo, hi), and the number of frequencies."""
    w = np.asarray(omega)
    sel = [r for wj, r in zip(w, regimes) if lo <= wj <= hi]
    return Counter(labels(sel)), len(sel)


def describe_composition(counter, n, top=4):
    """Returns e.g. "chaotic 62%, quasi-periodic 20%, period-9 8% (of 150)"."""
    if n == 0:
        return "no grid point in the interval"
    parts = [f"{k} {100 * c / n:.0f}%" for k, c in counter.most_common(top)]
    rest = n - sum(c for _, c in counter.most_common(top))
    if rest:
        parts.append(f"other {100 * rest / n:.0f}%")
    return ", ".join(parts) + f" (of {n})"


def fraction(omega, regimes, lo, hi, predicate):
    """Returns the fraction of frequencies in [lo, hi] whose Regime satisfies
    ``predicate`` (NaN if the interval holds no grid point)."""
    w = np.asarray(omega)
    sel = [predicate(r) for wj, r in zip(w, regimes) if lo <= wj <= hi]
    return float(np.mean(sel)) if sel else float("nan")


def chaotic_band(omega, regimes):
    """Returns (first, last) frequency classified chaotic (NaNs if none)."""
    w = [float(x) for x, r in zip(omega, regimes) if r.label == "chaotic"]
    return (w[0], w[-1]) if w else (float("nan"), float("nan"))


def chaos_onset(omega, regimes, window=10, share=0.5):
    """Returns the onset of sustained chaos: the first frequency that is chaotic and from
    which at least ``share`` of the next ``window`` grid frequencies are chaotic (isolated
    chaotic points inside quasi-periodic bands do not count). NaN if none."""
    chaotic = np.array([r.label == "chaotic" for r in regimes])
    for j in np.flatnonzero(chaotic):
        if chaotic[j:j + window].mean() >= share and j + window <= chaotic.size:
            return float(np.asarray(omega)[j])
    return float("nan")


def map_onsets(omega, rmap, window=10, share=0.5):
    """Returns (chaos (m,), divergence (m,)): per row of a RegimeMap, the onset of
    sustained chaos (:func:`chaos_onset`, on the axis ``omega``) and the first diverged
    frequency (NaN where none)."""
    from ..dynamics.classify import Regime
    chaos = np.full(rmap.values.size, np.nan)
    div = np.full(rmap.values.size, np.nan)
    w = np.asarray(omega)
    for i, row in enumerate(rmap.code):
        regs = [Regime(rmap.labels[c], 0, 0) for c in row]
        chaos[i] = chaos_onset(w, regs, window, share)
        bad = np.flatnonzero(rmap.diverged[i])
        if bad.size:
            div[i] = float(w[bad[0]])
    return chaos, div

