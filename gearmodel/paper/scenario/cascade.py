"""The period-doubling cascade after the period-4 orbit's doubling (:func:`cascade`):
each period-2k branch switched onto at the first period doubling of the period-k branch
(:func:`gearmodel.orbits.branches.doubled`) and continued, each doubling located, the
stable intervals of every period, the ratios of successive doubling intervals
(Feigenbaum's delta = 4.669... is their limit for a smooth map; :func:`ratios`) and the
brute-force windows of the same periods (:func:`windows`)."""

import dataclasses
from dataclasses import dataclass

import numpy as np

from ...orbits import BRANCH_SETTINGS
from .switching import doubled
from .crossings import located_intervals
from .. import analysis

#: Feigenbaum's constant delta, the limit of the ratios of successive doubling intervals
FEIGENBAUM = 4.669201609


@dataclass(frozen=True)
class CascadeSettings:
    """How far the cascade is followed: each doubled branch is continued to
    ``omega_end`` (w_h*) with steps ``ds`` (also the first point's distance from the
    doubling), at most ``generations`` doublings."""
    omega_end: float = 1.86
    ds: float = 0.02
    generations: int = 4

    def __post_init__(self):
        if not self.omega_end > 0:
            raise ValueError(f"omega_end must be > 0, got {self.omega_end!r}")
        if not self.ds > 0:
            raise ValueError(f"ds must be > 0, got {self.ds!r}")
        if not (isinstance(self.generations, int) and self.generations >= 1):
            raise ValueError(f"generations must be an int >= 1, got {self.generations!r}")


@dataclass(frozen=True)
class Cascade:
    """:func:`cascade`'s result: ``branches`` (the period-k branch first, then each
    doubled one), ``doublings`` (``(k, omega)``: the period-doubling of the period-k
    branch that gives birth to period 2k, w_h*), ``stable`` (per branch, its stable
    intervals, w_h*: :func:`gearmodel.paper.scenario.crossings.located_intervals`) and
    ``stop`` (why the cascade ended: "no period doubling on the period-k branch", the
    last switch's status, or "generations")."""
    branches: tuple
    doublings: tuple
    stable: tuple
    stop: str


def _first_doubling(br):
    pd = [e for e in br.events if e.kind == "period-doubling"]
    if not pd:
        return None
    stable = np.asarray(br.stable, bool)
    # the doubling that ends the branch's first stable stretch (the one a stable
    # orbit passes through), else the lowest
    iv = located_intervals(br)
    ends = {round(b, 9) for _, b in iv} | {round(a, 9) for a, _ in iv}
    on_edge = [e for e in pd if round(e.value, 9) in ends]
    return min(on_edge or pd, key=lambda e: e.value) if stable.size else None


def cascade(p, br, s=CascadeSettings()):
    """Returns the :class:`Cascade` grown from the period-k branch ``br``: at the
    period doubling of each branch (the one at an end of a stable interval, else the
    lowest) the doubled branch is switched onto and continued to ``s.omega_end``.

    Parameters
    ----------
    p : GearParams
        The model of ``br``.
    br : OrbitBranch
        A branch continued in omega on the mesh map with a period doubling.
    s : CascadeSettings

    Returns
    -------
    Cascade
    """
    if not isinstance(s, CascadeSettings):
        raise TypeError(f"s must be a CascadeSettings, got {type(s).__name__}")
    settings = BRANCH_SETTINGS.replace(ds=s.ds, ds_max=s.ds, ds_min=1e-6)
    branches, doublings, stop = [br], [], "generations"
    for _ in range(s.generations):
        e = _first_doubling(branches[-1])
        if e is None:
            stop = f"no period doubling on the period-{branches[-1].k} branch"
            break
        nb = doubled(p, branches[-1], e, s.omega_end, settings=settings)
        doublings.append((branches[-1].k, float(e.value)))
        if not nb.values.size:
            stop = f"no period-{2 * branches[-1].k} branch found ({nb.status})"
            break
        branches.append(nb)
    return Cascade(tuple(branches), tuple(doublings),
                   tuple(tuple(sorted(located_intervals(b))) for b in branches), stop)


def ratios(doublings):
    """Returns the ratios (w_n - w_{n-1}) / (w_{n+1} - w_n) of successive intervals
    between doublings (one fewer than the intervals; empty with fewer than three
    doublings).

    Parameters
    ----------
    doublings : sequence of (int, float)
        As :attr:`Cascade.doublings`.

    Returns
    -------
    list of float
    """
    w = [x for _, x in doublings]
    d = np.diff(w)
    return [float(d[i] / d[i + 1]) for i in range(len(d) - 1)]


def windows(omega, regimes, period):
    """Returns the intervals ``(lo, hi)`` of a brute-force diagram where its regime is
    period-``period`` (:func:`gearmodel.paper.analysis.segments`).

    Parameters
    ----------
    omega : numpy.ndarray
        The diagram's frequencies (on the axis the intervals are wanted on).
    regimes : sequence of gearmodel.dynamics.Regime
        One per frequency.
    period : int

    Returns
    -------
    list of (float, float)
    """
    return [(float(lo), float(hi)) for lo, hi, lab in analysis.segments(omega, regimes)
            if lab == f"period-{period}"]


def scenario_cascade(sc, s=CascadeSettings()):
    """Returns the :func:`cascade` grown from the scenario's first extra branch that has
    a period doubling (None without one).

    Parameters
    ----------
    sc : Scenario
        Its ``extra`` branches and ``params``.
    s : CascadeSettings

    Returns
    -------
    Cascade or None
    """
    start = [b for b in sc.extra if any(e.kind == "period-doubling" for e in b.events)]
    if not start:
        return None
    c = cascade(sc.params, start[0], s)
    # the first period's stable intervals over all its extra branches (continued down
    # and up from the basins' frequency)
    first = sorted(iv for b in sc.extra if b.k == start[0].k for iv in located_intervals(b))
    return dataclasses.replace(c, stable=(tuple(first),) + c.stable[1:])
