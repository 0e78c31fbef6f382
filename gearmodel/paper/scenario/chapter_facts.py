"""The facts chapter 10's sentences are drawn from (:class:`ChapterFacts`, read by
:func:`chapter_facts`): the numbers and the booleans each conclusion of
:mod:`.text` depends on, so that a sentence is emitted only when its fact holds and a
test can feed the opposite fact. Frequencies are on the paper's axis."""

from dataclasses import dataclass, field

import numpy as np

from .crossings import located_intervals, stability_changes
from .locking import locking_facts
from .transitions import band_regimes, ns_turns, of_kind

#: the paper's band of claim B2 ("four periodic points"), on its axis
B2_LO, B2_HI = 163.3, 186.5
#: the paper's band of claim B4 ("nine periodic points") and its divergence threshold (B7)
B4_LO, B4_HI, B7_FROM = 190.0, 213.0, 264.7


@dataclass(frozen=True)
class Continued:
    """A continuation's extent as a fact: its ``status`` ("completed", "max points",
    "step too small", ...) and the paper-axis ``lo``-``hi`` of its computed points."""
    status: str
    lo: float
    hi: float

    @property
    def complete(self):
        """Returns True when the branch reached the end of its interval.

        Returns
        -------
        bool
        """
        return self.status == "completed"


@dataclass(frozen=True)
class Regain:
    """How the period-1 branch regains stability past the last Neimark–Sacker point
    ``ns``: ``at`` the first stable point after it (of the refined branch when
    ``refined``, else of the coarse one); ``smooth`` the change of stability lies in the
    step that holds the Neimark–Sacker point (the pair returns inside the unit circle
    there); ``grazing`` a grazing between ``ns`` and the coarse branch's first stable
    point ``coarse_at`` (None without); ``grazing_changes`` a change of stability lies
    at that grazing; ``modulus`` the largest |mu| at ``at``."""
    ns: float
    at: float
    smooth: bool
    grazing: object
    grazing_changes: bool
    refined: bool
    coarse_at: float
    modulus: float


@dataclass(frozen=True)
class ChapterFacts:
    """The facts of chapter 10's sentences (paper axis): the period-1 ``folds``, its
    first ``graze``, the carried sweeps ``apart`` at ``between`` frequencies between the
    folds, the Neimark–Sacker points ``ns`` and the first one's angle ``turns``, the
    ``stable`` intervals, ``branch`` (:class:`Continued`), ``regain`` (:class:`Regain` or
    None), the extra attractor's period ``four_k``, birth fold ``four_fold`` and first
    period doubling ``four_pd`` (None when absent), ``lock_read`` (the locking scan has
    frequencies), ``quarter_windows`` (its 1/4 windows, None when 1/4 is not between
    the angles) and ``quarter_closest``, ``b4`` (band regimes per run), ``div`` of
    ``n_runs`` runs diverged."""
    folds: tuple = ()
    graze: object = None
    apart: int = 0
    between: int = 0
    ns: tuple = ()
    turns: object = None
    stable: tuple = ()
    branch: Continued = Continued("completed", np.nan, np.nan)
    regain: object = None
    four_k: object = None
    four_fold: object = None
    four_pd: object = None
    lock_read: bool = False
    quarter_windows: object = None
    quarter_closest: float = np.nan
    b4: dict = field(default_factory=dict)
    div: int = 0
    n_runs: int = 0

    @property
    def torus_after_b2(self):
        """Returns True when the first Neimark–Sacker point lies above the B2 band's start: the
        orbits the period-4 orbit coexists with at B2_LO are still stable, no torus.

        Returns
        -------
        bool
        """
        return bool(self.ns) and self.ns[0] > B2_LO

    @property
    def b4_inside_torus(self):
        """Returns True when the B4 band lies between the two Neimark–Sacker points.

        Returns
        -------
        bool
        """
        return len(self.ns) >= 2 and self.ns[0] < B4_LO and self.ns[-1] > B4_HI

    @property
    def b7_stable(self):
        """Returns True when the last stable interval contains the B7 threshold.

        Returns
        -------
        bool
        """
        return bool(self.stable) and self.stable[-1][0] < B7_FROM < self.stable[-1][1]


def _gain(br, w_ns):
    gains = [c for c in stability_changes(br) if c.gained and c.hi >= w_ns - 1e-9]
    return gains[0] if gains else None


def regain(br, rows, omega_ref, fine=None):
    """Returns the :class:`Regain` of the branch past its last Neimark–Sacker point
    (None without one, or when the branch is not stable again after it).

    Parameters
    ----------
    br : OrbitBranch
        The period-1 branch.
    rows : list of dict
        Its transitions (:func:`~.transitions.transitions`).
    omega_ref : float
    fine : None or OrbitBranch
        The branch refined around the point (:func:`~.refine.refined`); when given, the
        change of stability is read from it.

    Returns
    -------
    Regain or None
    """
    ns = of_kind(rows, "neimark-sacker")
    if not ns:
        return None
    w_ns = ns[-1]["omega"]
    coarse = _gain(br, w_ns)
    if coarse is None:
        return None
    c = _gain(fine, w_ns) if fine is not None else None
    use = c if c is not None else coarse
    src = fine if c is not None else br
    smooth = use.event is not None and use.event.kind == "neimark-sacker" and \
        use.lo - 1e-9 <= w_ns <= use.hi + 1e-9
    graze = [e.value for e in br.events if e.kind == "grazing" and
             min(w_ns, coarse.after) - 1e-9 <= e.value <= max(w_ns, coarse.after) + 1e-9]
    g = graze[0] if graze else None
    changes = stability_changes(src)
    at_graze = g is not None and any(x.lo - 1e-9 <= g <= x.hi + 1e-9 and x.event is None
                                     for x in changes)
    mod = float(np.max(np.abs(src.multipliers[use.index + 1])))
    return Regain(w_ns * omega_ref, use.after * omega_ref, bool(smooth),
                  None if g is None else g * omega_ref, bool(at_graze), c is not None,
                  coarse.after * omega_ref, mod)


def chapter_facts(sc, rows, bif, omega_ref):
    """Returns the :class:`ChapterFacts` of the scenario.

    Parameters
    ----------
    sc : Scenario
        From :func:`~.compute.compute`.
    rows : list of dict
        Its transitions (:func:`~.transitions.transitions`).
    bif : gearmodel.Bifurcation
        The brute-force diagram of the same model.
    omega_ref : float
        The paper's axis per unit w_h*.

    Returns
    -------
    ChapterFacts
    """
    ref = omega_ref
    folds = of_kind(rows, "fold")
    graze = of_kind(rows, "grazing")
    ns = of_kind(rows, "neimark-sacker")
    extra = [r for r in rows if r["k"] > 1]
    fold4 = [r for r in extra if r["kind"] == "fold"]
    pd4 = [r for r in extra if r["kind"] == "period-doubling"]
    apart = between = 0
    if len(folds) >= 2:
        inside = (sc.up.omega > folds[0]["omega"]) & (sc.up.omega < folds[-1]["omega"])
        far = np.abs(sc.up.points[:, -1, 9] - sc.down.points[:, -1, 9]) > 1e-2
        apart, between = int(np.sum(far & inside)), int(np.sum(inside))
    lock = locking_facts(sc, rows)
    quarter = [c for c in lock["counts"].get(4, []) if c["p"] == 1]
    w = np.asarray(sc.branch.values, float)
    runs = (bif, sc.up, sc.down)
    return ChapterFacts(
        folds=tuple(r["paper"] for r in folds),
        graze=graze[0]["paper"] if graze else None, apart=apart, between=between,
        ns=tuple(r["paper"] for r in ns), turns=ns_turns(rows),
        stable=tuple((a * ref, b * ref) for a, b in located_intervals(sc.branch)),
        branch=Continued(sc.branch.status, float(w.min() * ref) if w.size else np.nan,
                         float(w.max() * ref) if w.size else np.nan),
        regain=regain(sc.branch, rows, ref, getattr(sc, "regain", None)),
        four_k=fold4[0]["k"] if fold4 else None,
        four_fold=fold4[0]["paper"] if fold4 else None,
        four_pd=pd4[0]["paper"] if pd4 else None,
        lock_read=lock["n"] > 0,
        quarter_windows=len(quarter[0]["windows"]) if quarter else None,
        quarter_closest=quarter[0]["closest"] if quarter else np.nan,
        b4={name: band_regimes(s, B4_LO, B4_HI, ref)
            for name, s in (("brute force", bif), ("up", sc.up), ("down", sc.down))},
        div=diverged_runs(*runs), n_runs=sum(len(s.status) for s in runs))


def diverged_runs(*sweeps):
    """Returns how many runs of ``sweeps`` diverged: statuses "diverged (bound)" and
    "diverged (non-finite)" (:data:`gearmodel.dynamics.STATUS_NAMES`).

    Parameters
    ----------
    *sweeps : objects with a ``status`` sequence of str
        E.g. a :class:`gearmodel.api.Bifurcation` and the carried sweeps of a
        :class:`~.compute.Scenario`.

    Returns
    -------
    int
    """
    return sum(str(s).startswith("diverged") for sw in sweeps for s in sw.status)
