"""The prose and table of chapter 10's cascade section, from the facts of
:class:`CascadeFacts` (:func:`cascade_facts`): each doubling, the stable intervals of
each period set against chapter 01's brute-force windows of that period, and the ratio of
successive doubling intervals only when three doublings give one."""

from dataclasses import dataclass

from .cascade import FEIGENBAUM, ratios, windows


@dataclass(frozen=True)
class CascadeFacts:
    """The cascade on the paper's axis: ``periods`` (one per branch), ``doublings``
    (``(k, omega)``), ``stable`` (per branch, its stable intervals), ``brute`` (per
    branch, chapter 01's windows of its period), ``ratios`` and ``stop``."""
    periods: tuple
    doublings: tuple
    stable: tuple
    brute: tuple
    ratios: tuple
    stop: str


def cascade_facts(c, d, omega_ref):
    """Returns the :class:`CascadeFacts` of a cascade against a brute-force diagram.

    Parameters
    ----------
    c : Cascade or None
        From :func:`~.cascade.cascade`; None (no extra branch of the scenario has a period
        doubling, :func:`~.cascade.scenario_cascade`) gives the facts of no cascade.
    d : gearmodel.paper.study.Diagram
        Chapter 01's diagram (``paper_omega``, ``regimes``), on the same axis.
    omega_ref : float

    Returns
    -------
    CascadeFacts
    """
    ref = omega_ref
    if c is None:
        return CascadeFacts((), (), (), (), (), NO_START)
    return CascadeFacts(
        tuple(b.k for b in c.branches),
        tuple((k, w * ref) for k, w in c.doublings),
        tuple(tuple((a * ref, b * ref) for a, b in iv) for iv in c.stable),
        tuple(tuple(windows(d.paper_omega, d.regimes, b.k)) for b in c.branches),
        tuple(ratios([(k, w * ref) for k, w in c.doublings])), c.stop)


#: why there is no cascade when the scenario's extra branches have no period doubling
NO_START = ("no extra branch of the scenario (the attractors of its basin picture, "
            "continued) has a period doubling")


def _iv(intervals):
    return ", ".join(f"{a:.1f}–{b:.1f}" for a, b in intervals) or "none"


def _overlap(a, b):
    return any(x0 <= y1 and y0 <= x1 for x0, x1 in a for y0, y1 in b)


def cascade_table(f):
    """Returns the cells and the header of the cascade's table: per period, where it is
    born, where it doubles, where it is stable and chapter 01's windows of it.

    Parameters
    ----------
    f : CascadeFacts

    Returns
    -------
    cells : list of tuple
    header : tuple of str
    """
    born = {2 * k: w for k, w in f.doublings}
    dbl = dict(f.doublings)
    return ([(f"period-{k}", f"{born[k]:.2f}" if k in born else "—",
              f"{dbl[k]:.2f}" if k in dbl else "—", _iv(st), _iv(bf))
             for k, st, bf in zip(f.periods, f.stable, f.brute)],
            ("orbit", "born at (PD)", "doubles at", "stable on", "chapter 01 windows"))


def cascade_text(f):
    """Returns the cascade section's sentences: the doublings, each period's stable
    intervals against chapter 01's windows, why the cascade ends, and the ratio of
    successive intervals with Feigenbaum's constant only when there is one.

    Parameters
    ----------
    f : CascadeFacts

    Returns
    -------
    str
    """
    if not f.periods:
        return f"No cascade: {f.stop}."
    if not f.doublings:
        return (f"The period-{f.periods[0]} branch has no period doubling to switch at "
                f"({f.stop}): no cascade.")
    out = ["The period doublings located: " + "; ".join(
        f"period {k} → {2 * k} at $\\omega$ = {w:.2f}" for k, w in f.doublings) + "."]
    for k, st, bf in zip(f.periods[1:], f.stable[1:], f.brute[1:]):
        out.append(f"The period-{k} orbit is stable on {_iv(st)}; chapter 01's brute "
                   f"force reads period-{k} at {_iv(bf)}"
                   + ((", overlapping it." if _overlap(st, bf) else ", apart from it.")
                      if st and bf else "."))
    out.append(f"The cascade ends: {f.stop}.")
    n = len(f.doublings)
    if f.ratios:
        out.append("The ratio of successive doubling intervals is "
                   + ", ".join(f"{r:.2f}" for r in f.ratios)
                   + f", against Feigenbaum's {FEIGENBAUM:.3f}, the limit of these ratios "
                   f"over an infinite cascade of a smooth map ({n} doublings give "
                   f"{len(f.ratios)} ratio{'s' if len(f.ratios) > 1 else ''}).")
    else:
        out.append(f"{n} doubling{'s' if n > 1 else ''} give{'' if n > 1 else 's'} "
                   f"{max(n - 1, 0)} interval{'' if n == 2 else 's'} between doublings and "
                   f"no ratio of successive intervals: Feigenbaum's {FEIGENBAUM:.3f} "
                   f"cannot be compared.")
    return " ".join(out)
