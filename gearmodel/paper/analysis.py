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
    """Returns the display labels ("period-4", "chaotic", ...) of a list of Regimes.

    Parameters
    ----------
    regimes : sequence of gearmodel.dynamics.Regime

    Returns
    -------
    list of str
    """
    return [str(r) for r in regimes]


def segments(omega, regimes):
    """Returns ``[(w_start, w_end, label), ...]``: runs of equal labels along ``omega``.

    Parameters
    ----------
    omega : array_like (n,)
        Grid frequencies, increasing (on any axis; the result is on the same one).
    regimes : sequence of gearmodel.dynamics.Regime
        One per frequency.

    Returns
    -------
    list of (float, float, str)
        In grid order; ``w_start``, ``w_end``: the first and last grid frequency of a run.
    """
    labs = labels(regimes)
    out = []
    start = 0
    for j in range(1, len(labs) + 1):
        if j == len(labs) or labs[j] != labs[start]:
            out.append((float(omega[start]), float(omega[j - 1]), labs[start]))
            start = j
    return out


def first(omega, regimes, predicate):
    """Returns the first frequency whose Regime satisfies ``predicate`` (or NaN).

    Parameters
    ----------
    omega : array_like (n,)
        Grid frequencies, increasing (on any axis; the result is on the same one).
    regimes : sequence of gearmodel.dynamics.Regime
        One per frequency.
    predicate : callable
        ``predicate(regime) -> bool``.

    Returns
    -------
    float
        NaN if no regime satisfies it.
    """
    for w, r in zip(omega, regimes):
        if predicate(r):
            return float(w)
    return float("nan")


def first_period(omega, regimes, n):
    """Returns the first frequency with a period-n orbit (NaN if none).

    Parameters
    ----------
    omega : array_like (n,)
        Grid frequencies, increasing (on any axis; the result is on the same one).
    regimes : sequence of gearmodel.dynamics.Regime
        One per frequency.
    n : int
        The period in mesh periods.

    Returns
    -------
    float
    """
    return first(omega, regimes, lambda r: r.period == n)


def composition(omega, regimes, lo, hi):
    """Returns a Counter of the regime labels of the frequencies in [lo, hi]
    (``omega`` on the same axis as lo, hi), and the number of frequencies.

    Parameters
    ----------
    omega : array_like (n,)
        Grid frequencies, increasing (on any axis; the result is on the same one).
    regimes : sequence of gearmodel.dynamics.Regime
        One per frequency.
    lo, hi : float
        The closed interval.

    Returns
    -------
    counter : collections.Counter
        ``{label: count}``.
    n : int
        Grid frequencies in the interval.
    """
    w = np.asarray(omega)
    sel = [r for wj, r in zip(w, regimes) if lo <= wj <= hi]
    return Counter(labels(sel)), len(sel)


def describe_composition(counter, n, top=4):
    """Returns e.g. "chaotic 62%, quasi-periodic 20%, period-9 8% (of 150)".

    Parameters
    ----------
    counter : collections.Counter
        ``{label: count}`` as from :func:`composition`.
    n : int
        The number of frequencies the counts are of (0: "no grid point in the interval").
    top : int
        Labels named; the rest are summed as "other".

    Returns
    -------
    str
    """
    if n == 0:
        return "no grid point in the interval"
    parts = [f"{k} {100 * c / n:.0f}%" for k, c in counter.most_common(top)]
    rest = n - sum(c for _, c in counter.most_common(top))
    if rest:
        parts.append(f"other {100 * rest / n:.0f}%")
    return ", ".join(parts) + f" (of {n})"


def fraction(omega, regimes, lo, hi, predicate):
    """Returns the fraction of frequencies in [lo, hi] whose Regime satisfies
    ``predicate`` (NaN if the interval holds no grid point).

    Parameters
    ----------
    omega : array_like (n,)
        Grid frequencies, increasing (on any axis; the result is on the same one).
    regimes : sequence of gearmodel.dynamics.Regime
        One per frequency.
    lo, hi : float
        The closed interval, on the axis of ``omega``.
    predicate : callable
        ``predicate(regime) -> bool``.

    Returns
    -------
    float
        In [0, 1], or NaN.
    """
    w = np.asarray(omega)
    sel = [predicate(r) for wj, r in zip(w, regimes) if lo <= wj <= hi]
    return float(np.mean(sel)) if sel else float("nan")


def chaotic_band(omega, regimes):
    """Returns (first, last) frequency classified chaotic (NaNs if none).

    Parameters
    ----------
    omega : array_like (n,)
        Grid frequencies, increasing (on any axis; the result is on the same one).
    regimes : sequence of gearmodel.dynamics.Regime
        One per frequency.

    Returns
    -------
    (float, float)
    """
    w = [float(x) for x, r in zip(omega, regimes) if r.label == "chaotic"]
    return (w[0], w[-1]) if w else (float("nan"), float("nan"))


def chaos_onset(omega, regimes, window=10, share=0.5):
    """Returns the onset of sustained chaos: the first frequency that is chaotic and from
    which at least ``share`` of the next ``window`` grid frequencies are chaotic (isolated
    chaotic points inside quasi-periodic bands do not count). NaN if none.

    Parameters
    ----------
    omega : array_like (n,)
        Grid frequencies, increasing (on any axis; the result is on the same one).
    regimes : sequence of gearmodel.dynamics.Regime
        One per frequency.
    window : int
        Grid frequencies looked at from a chaotic one (itself included).
    share : float
        The fraction of them that must be chaotic.

    Returns
    -------
    float
    """
    chaotic = np.array([r.label == "chaotic" for r in regimes])
    for j in np.flatnonzero(chaotic):
        if chaotic[j:j + window].mean() >= share and j + window <= chaotic.size:
            return float(np.asarray(omega)[j])
    return float("nan")


def map_onsets(omega, rmap, window=10, share=0.5):
    """Returns (chaos (m,), divergence (m,)): per row of a RegimeMap, the onset of
    sustained chaos (:func:`chaos_onset`, on the axis ``omega``) and the first diverged
    frequency (NaN where none).

    Parameters
    ----------
    omega : array_like (n,)
        The map's frequencies on the axis wanted (e.g. the paper's).
    rmap : gearmodel.services.maps.RegimeMap
        m rows (parameter values) of n frequencies.
    window, share
        As for :func:`chaos_onset`.

    Returns
    -------
    chaos : ndarray (m,)
    divergence : ndarray (m,)
    """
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



def regimes_at(d, paper_omegas):
    """Returns ``[(w, regime, lambda), ...]``: the regime and maximal exponent of a diagram
    at the grid frequency nearest to each of the paper's frequencies.

    The chapters quote the model at the paper's frequencies of its figures; the grid holds
    them only approximately, so the nearest grid point is read.

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
        A diagram with its exponent curve (``paper_omega``, ``regimes``, ``curve.lam``).
    paper_omegas : sequence of float
        Frequencies on the paper's axis; each is returned as given.

    Returns
    -------
    list of (float, gearmodel.dynamics.Regime, float)
        ``(w, regime, lambda)`` per frequency of ``paper_omegas``, in order.
    """
    out = []
    for wp in paper_omegas:
        j = int(np.argmin(np.abs(d.paper_omega - wp)))
        out.append((wp, d.regimes[j], d.curve.lam[j]))
    return out


def regime_lines(d, paper_omegas):
    """Returns the lines "w = 110: period-1        lambda = -0.0123 ± 0.0004", one per
    frequency of :func:`regimes_at`, the exponent with its standard error by batch means
    (``d.curve.err``; the lines omit it for a curve without errors). The chapters print
    them as their checked output.

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
        As for :func:`regimes_at`.
    paper_omegas : sequence of float
        Frequencies on the paper's axis.

    Returns
    -------
    list of str
    """
    err = getattr(d.curve, "err", None)
    out = []
    for wp, r, lam in regimes_at(d, paper_omegas):
        line = f"w = {wp}: {r!s:15s} lambda = {lam:+.4f}"
        if err is not None:
            e = err[int(np.argmin(np.abs(d.paper_omega - wp)))]
            line += f" ± {e:.4f}" if np.isfinite(e) else " (no error: too few blocks)"
        out.append(line)
    return out
