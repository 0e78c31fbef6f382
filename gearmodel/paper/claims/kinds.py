"""The rules of the claims' kinds, each a function of a diagram and a :class:`Rules`: a
regime on an interval, an exponent's sign change at a boundary, divergence, chaos over
the whole range, a sequence of regimes; and the regime predicates the judges pass them."""

import numpy as np

from .. import analysis, study
from .findings import Finding, Span, finding
from .rules import BOOK, N, Q, R, U

#: the longest period a settled periodic orbit may have to count its points (B3)
MAX_SETTLED_PERIOD = 32


def is_period(n):
    """Returns the predicate "the regime has period ``n``".

    Parameters
    ----------
    n : int

    Returns
    -------
    callable
        ``pred(regime) -> bool``.
    """
    return lambda r: r.period == n


def is_label(lab):
    """Returns the predicate "the regime is labelled ``lab``".

    Parameters
    ----------
    lab : str
        E.g. "period-1", "chaotic", "quasi-periodic".

    Returns
    -------
    callable
        ``pred(regime) -> bool``.
    """
    return lambda r: r.label == lab


def periodic(r):
    """Returns whether regime ``r`` is periodic (of any period).

    Parameters
    ----------
    r : gearmodel.dynamics.Regime

    Returns
    -------
    bool
    """
    return r.period > 0


def _nearby_band(w, regimes, lo, hi, pred, margin=25.0, run=5):
    best = cur = 0
    for wj, r in zip(w, regimes):
        if lo - margin <= wj <= hi + margin and pred(r):
            cur += 1
            best = max(best, cur)
        else:
            cur = 0
    return best >= run


def interval_claim(d, lo, hi, pred, what, rules=BOOK):
    """Returns (verdict, evidence) for "the regime is ``what`` for lo < w < hi" (the
    "interval" rule of :data:`gearmodel.paper.claims.RULES`).

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
    lo, hi : float
        The paper's interval, on the paper's axis.
    pred : callable
        ``pred(regime) -> bool``: the claimed regime.
    what : str
        The claimed regime in words (evidence and span).
    rules : Rules, optional
        The thresholds (default the book's).

    Returns
    -------
    Finding
        One :class:`Span` [lo, hi].
    """
    w = d.paper_omega
    f = analysis.fraction(w, d.regimes, lo, hi, pred)
    comp, n = analysis.composition(w, d.regimes, lo, hi)
    ev = f"{what} at {100 * f:.0f}% of w in [{lo:.1f}, {hi:.1f}]; model: " + \
        analysis.describe_composition(comp, n)
    if f >= rules.reproduced:
        v = R
    elif f >= rules.qualitative_interval:
        v = Q
    else:
        band = _nearby_band(w, d.regimes, lo, hi, pred, rules.nearby_margin,
                            rules.nearby_run)
        # "in the box": a band beside a box whose own grid never shows the regime says
        # nothing about the box
        refused = band and rules.nearby == "in the box" and not f > 0
        v = Q if band and not refused else N
        if band:
            ev += (f"; {what} fills >= {rules.nearby_run} consecutive grid points within "
                   f"{rules.nearby_margin:g} of the interval"
                   + (", but at no grid point of the interval itself: no nearby band"
                      if refused else " (the nearby band)"))
    return finding(d, lo, hi, what, v, ev)


def exponent_claim(d, boundary, lo=None, hi=None, rules=BOOK):
    """Returns (verdict, evidence) for "lambda <= ~0 below ``boundary``, > 0 above" (the
    "exponent" rule of :data:`gearmodel.paper.claims.RULES`; diverged frequencies, NaN
    exponents, are left out).

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
        With an exponent curve.
    boundary : float
        The paper's boundary, on the paper's axis.
    lo, hi : float, optional
        The range judged (default the whole grid).
    rules : Rules, optional
        The thresholds and the chaos threshold (default the book's).

    Returns
    -------
    Finding
        Two :class:`Span` s, [lo, boundary] and [boundary, hi].
    """
    w = d.paper_omega
    lam = d.curve.lam
    lo = w[0] if lo is None else lo
    hi = w[-1] if hi is None else hi
    thr = rules.chaos
    below = (w >= lo) & (w < boundary) & np.isfinite(lam)
    above = (w > boundary) & (w <= hi) & np.isfinite(lam)
    fb = float(np.mean(lam[below] <= thr)) if below.any() else float("nan")
    fa = float(np.mean(lam[above] > thr)) if above.any() else float("nan")
    first_pos = w[np.argmax(lam > thr)] if np.any(lam > thr) else float("nan")
    ev = (f"lambda <= {thr:g} at {100 * fb:.0f}% of w < {boundary:g}, lambda > {thr:g} at "
          f"{100 * fa:.0f}% of {boundary:g} < w <= {hi:.0f}; first positive exponent at "
          f"w = {analysis.w_text(first_pos)}")
    v = R if fb >= rules.reproduced and fa >= rules.reproduced else (
        Q if fb >= rules.qualitative and fa >= rules.qualitative else N)
    return Finding(v, ev, [Span(d, float(lo), float(boundary), f"lambda <= {thr:g}", v),
                           Span(d, float(boundary), float(hi), f"lambda > {thr:g}", v)])


def divergence_claim(d, lo, hi=None, rules=BOOK):
    """Returns (verdict, evidence) for "divergence for lo <= w <= hi" (the "divergence"
    rule of :data:`gearmodel.paper.claims.RULES`).

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
    lo : float
        The start of the claimed divergence, on the paper's axis.
    hi : float, optional
        Its end (default the end of the grid).
    rules : Rules, optional
        The thresholds (default the book's).

    Returns
    -------
    Finding
        One :class:`Span` [lo, hi]; NaN fraction, so "not reproduced", without a grid
        frequency in it.
    """
    w = d.paper_omega
    hi = w[-1] if hi is None else hi
    sel = (w >= lo) & (w <= hi)
    div = d.bif.diverged
    f = float(np.mean(div[sel])) if sel.any() else float("nan")
    comp, n = analysis.composition(w, d.regimes, lo, hi)
    ev = (f"{div[sel].sum()} of {sel.sum()} frequencies in [{lo:g}, {hi:.0f}] diverge "
          f"({div.sum()} on the whole grid); model: {analysis.describe_composition(comp, n)}")
    return finding(d, lo, hi, "divergence", R if f >= rules.reproduced else N, ev)




def chaos_everywhere_claim(d, label, rules=BOOK):
    """Returns (verdict, evidence) for "max LE > 0 (chaos) over the whole range": the
    chaotic fraction f (:func:`gearmodel.paper.study.chaotic_fraction`) at least the share ``reproduced``
    reproduced, at least ``qualitative`` reproduced qualitatively, otherwise not
    reproduced.

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
        With an exponent curve.
    label : str
        What was run (the evidence starts with it).
    rules : Rules, optional
        The thresholds and the chaos threshold (default the book's).

    Returns
    -------
    Finding
        One :class:`Span` over the whole grid.
    """
    f = study.chaotic_fraction(d, rules.chaos)
    w = d.paper_omega
    return finding(d, w[0], w[-1], f"lambda > {rules.chaos:g} everywhere",
                   R if f >= rules.reproduced else (Q if f >= rules.qualitative else N),
                   f"{label}: lambda > {rules.chaos:g} at {100 * f:.0f}% of the grid")


def sequence_claim(d, intervals, divergence_from, rules=BOOK):
    """Returns (verdict, evidence) for a claimed sequence of regimes: ``intervals`` is a
    list of (lo, hi, predicate, what); the sequence ends in divergence above
    ``divergence_from``. Reproduced if every part is, qualitatively if at most
    ``rules.sequence_misses`` parts are not reproduced.

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
    intervals : list of (float, float, callable, str)
        The parts, each judged by :func:`interval_claim`.
    divergence_from : float
        The last part, judged by :func:`divergence_claim`.
    rules : Rules, optional
        The thresholds (default the book's).

    Returns
    -------
    Finding
        The parts' evidence joined by "; ", their spans in order.
    """
    parts = [interval_claim(d, lo, hi, pred, what, rules) for lo, hi, pred, what in intervals]
    parts.append(divergence_claim(d, divergence_from, rules=rules))
    n_bad = sum(v == N for v, _ in parts)
    verdict = R if all(v == R for v, _ in parts) else (
        Q if n_bad <= rules.sequence_misses else N)
    return Finding(verdict, "; ".join(ev for _, ev in parts),
                   [s for part in parts for s in part.spans])


def count_changes(d, lo, hi, settled=False):
    """Returns how many different point counts the regimes of ``d`` have in [lo, hi].

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
    lo, hi : float
        On the paper's axis.
    settled : bool, optional
        Count only settled periodic orbits (0 < period <= :data:`MAX_SETTLED_PERIOD`):
        an aperiodic cloud's number of distinct points is not a point count (default
        False: every regime's).

    Returns
    -------
    (int, list of int)
        The number of distinct counts and the count at each grid frequency counted.
    """
    w = d.paper_omega
    sel = [(wj, r) for wj, r in zip(w, d.regimes) if lo <= wj <= hi
           and (not settled or 0 < r.period <= MAX_SETTLED_PERIOD)]
    nd = [r.n_distinct for _, r in sel]
    return len(set(nd)), nd


def count_claim(d, lo, hi, rules=BOOK):
    """Returns (verdict, evidence) for "the number of periodic points changes for
    lo < w < hi" (the "point count" rule of :data:`gearmodel.paper.claims.RULES`).

    Under ``rules.count == "settled periodic"`` only settled periodic orbits count:
    reproduced with two or more different counts, not reproduced with one, not checkable
    with fewer than two settled periodic orbits in the interval (one orbit cannot show a
    change). Under "any regime" every grid frequency counts: reproduced with more than
    one count, not checkable without a grid frequency.

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
    lo, hi : float
        The paper's interval, on the paper's axis.
    rules : Rules, optional
        The rule choice ``count`` (default the book's).

    Returns
    -------
    Finding
        One :class:`Span` [lo, hi].
    """
    settled = rules.count == "settled periodic"
    k, nd = count_changes(d, lo, hi, settled)
    if settled:
        n_all = len(count_changes(d, lo, hi)[1])
        v = U if len(nd) < 2 else (R if k > 1 else N)
        ev = (f"{k} different point counts among the {len(nd)} settled periodic orbits "
              f"(period <= {MAX_SETTLED_PERIOD}) of the {n_all} grid frequencies: "
              f"{sorted(set(nd))}")
        if len(nd) < 2:
            ev += "; fewer than two settled periodic orbits, so no change can be seen"
    else:
        v = (R if k > 1 else N) if nd else U
        ev = f"{k} different point counts among {len(nd)} grid frequencies: {sorted(set(nd))}"
    return finding(d, lo, hi, "point count changes", v, ev)
