"""The facts on the torus of the claims' explanations and their sentences (split from
:mod:`gearmodel.paper.claims.sentences`, which re-exports them): the locking scan over an
interval, the 1:4 windows, the birth of the period-4 orbit against the torus, the end of
the torus, where the torus is, the rotation number and where a p/q window lies. A
sentence is emitted only when its fact holds; the opposite fact picks the opposite
template of :data:`TEMPLATES`.
"""

from dataclasses import dataclass

import numpy as np

from .. import scenario

#: the sentences, one per fact and outcome; fields are filled from the fact record
TEMPLATES = {
    # Lock: the locking scan over an interval
    "lock.unlocked": "the locked windows of the scan cover {share:.0%} of {lo:.1f}–{hi:.1f}, "
                     "so the torus does not lock over it",
    "lock.locked": "the locked windows of the scan cover {share:.0%} of {lo:.1f}–{hi:.1f}, "
                   "so the torus locks over most of it",
    "lock.broken": "; {off} of the scan's {n} points in it do not lie on a circle around "
                   "the orbit: there the torus has broken up",
    "lock.whole": "; every one of the scan's {n} points in it lies on a circle around the "
                  "orbit: the torus persists there",
    "lock.unscanned": "; the scan has no point in it",
    # Q4: the 1:4 locking windows of the scan
    "q4.none": "none is found on the scan",
    "q4.found": "the widest 1/4 window found is {width:.2f} wide",
    # Birth: the period-4 orbit against the torus
    "birth.before": "not a locking on the torus: it is born at {fold:.1f}, before the torus "
                    "exists (the first Neimark–Sacker point is at {ns:.1f})",
    "birth.inside": "born at {fold:.1f}, where the torus exists (from the Neimark–Sacker "
                    "point at {ns:.1f}), as a 1:4 locking window would be",
    "birth.no_torus": "born at {fold:.1f} on a branch with no Neimark–Sacker point: no "
                      "torus for it to lock on",
    # End: the last Neimark–Sacker point of a branch
    "end.regains": "the torus ends at the Neimark–Sacker point at {ns:.1f}, where the branch "
                   "regains stability (its other multipliers there have |mu| at most "
                   "{other:.4f})",
    "end.unstable": "the torus's Neimark–Sacker point at {ns:.1f} leaves the branch unstable "
                    "(another multiplier there has |mu| = {other:.4f}); it is stable again "
                    "from {next:.1f}",
    # Torus: is there a torus where the branch is unstable
    "torus.between": "between its Neimark–Sacker points at {a:.1f} and {b:.1f}",
    "torus.past": "past its Neimark–Sacker point at {a:.1f}",
    "torus.none": "where no Neimark–Sacker point bounds it",
    "torus.attractor": ", where the attractor is the torus born there or what it breaks into",
    "torus.other": ", where the attractor is not born at a Neimark–Sacker point",
    # Rotation: does the torus's rotation number vary on the scan
    "rotation.varies": "the point count changes as the torus's rotation number does "
                       "({lo:.4f}–{hi:.4f} turns per mesh period on the scan)",
    "rotation.fixed": "the torus's rotation number does not vary on the scan ({lo:.4f} "
                      "turns per mesh period), so it does not change the point count",
    "rotation.none": "no point of the scan lies on a torus, so no rotation number is read",
    # Place: where a p/q window lies against the paper's interval
    "place.elsewhere": "window lies elsewhere ({at})",
    "place.inside": "window lies inside {lo:.0f}–{hi:.0f} ({at}), narrower than it",
    "place.never": "is never locked on the scan",
}


def _t(key, **fields):
    return TEMPLATES[key].format(**fields)


@dataclass(frozen=True)
class Lock:
    """The locking scan over ``lo``-``hi`` (paper axis): ``share`` of it covered by
    locked windows, ``n`` scan points in it, ``off`` of them not on a circle around the
    orbit."""
    lo: float
    hi: float
    share: float
    n: int
    off: int


def lock(locking, scan, ref, lo, hi):
    """Returns the :class:`Lock` of the locking scan over [lo, hi].

    Parameters
    ----------
    locking : dict
        :func:`gearmodel.paper.scenario.locking_facts` (its ``windows``, w_h*).
    scan : sequence of gearmodel.orbits.Rotation
        The scan (``omega`` w_h*; :func:`gearmodel.paper.scenario.winds`).
    ref : float
    lo, hi : float
        On the paper's axis, hi > lo.

    Returns
    -------
    Lock
    """
    if not hi > lo:
        raise ValueError(f"hi must be > lo; got lo={lo}, hi={hi}")
    cover = sum(max(0.0, min(w["hi"] * ref, hi) - max(w["lo"] * ref, lo))
                for w in locking["windows"])
    pts = [r for r in scan if lo <= r.omega * ref <= hi]
    return Lock(float(lo), float(hi), cover / (hi - lo), len(pts),
                sum(not scenario.winds(r) for r in pts))


def lock_text(k):
    """Returns whether the torus locks over ``k``'s interval and whether it persists.

    Parameters
    ----------
    k : Lock

    Returns
    -------
    str
    """
    out = _t("lock.unlocked" if k.share < 0.5 else "lock.locked", share=k.share, lo=k.lo,
             hi=k.hi)
    if k.n == 0:
        return out + _t("lock.unscanned")
    return out + _t("lock.broken" if k.off else "lock.whole", off=k.off, n=k.n)


def q4_text(locking, ref):
    """Returns whether the scan finds a 1:4 locked window, and the widest.

    Parameters
    ----------
    locking : dict
        :func:`gearmodel.paper.scenario.locking_facts`.
    ref : float

    Returns
    -------
    str
    """
    q4 = [w for w in locking["windows"] if w["q"] == 4]
    if not q4:
        return _t("q4.none")
    return _t("q4.found", width=max(w["width"] for w in q4) * ref)


def birth_text(fold, ns):
    """Returns whether the period-4 orbit born at the fold ``fold`` can be a locking on
    the torus born at the first Neimark–Sacker point ``ns``.

    Parameters
    ----------
    fold : float
        The period-4 fold, paper axis.
    ns : None or float
        The period-1 branch's first Neimark–Sacker point (None without one).

    Returns
    -------
    str
    """
    if ns is None:
        return _t("birth.no_torus", fold=fold)
    return _t("birth.before" if fold < ns else "birth.inside", fold=fold, ns=ns)


def end_text(row, next_stable):
    """Returns what happens at the last Neimark–Sacker point ``row``: whether the branch
    is stable past it, from its multipliers other than the critical pair.

    Parameters
    ----------
    row : dict
        A transition row (``paper``, ``event`` with ``multipliers_per_mesh_period``).
    next_stable : float
        Where the next stable interval of the branch starts (paper axis; NaN if none).

    Returns
    -------
    str
    """
    mod = np.sort(np.abs(np.asarray(row["event"].multipliers_per_mesh_period)))[::-1]
    other = float(mod[2]) if mod.size > 2 else 0.0       # past the critical pair
    key = "end.regains" if other < 1.0 else "end.unstable"
    return _t(key, ns=row["paper"], other=other, next=next_stable)


def regains(row):
    """Returns True when the branch is stable past the Neimark–Sacker point ``row``: its
    multipliers other than the critical pair are inside the unit circle there.

    Parameters
    ----------
    row : dict
        A transition row with ``event.multipliers_per_mesh_period``.

    Returns
    -------
    bool
    """
    mod = np.sort(np.abs(np.asarray(row["event"].multipliers_per_mesh_period)))[::-1]
    return bool(mod.size <= 2 or mod[2] < 1.0)


def torus_text(ns):
    """Returns where the period-1 branch is unstable between Neimark–Sacker points, and
    what the attractor is there.

    Parameters
    ----------
    ns : list of dict
        The Neimark–Sacker rows of the branch.

    Returns
    -------
    str
    """
    if len(ns) >= 2:
        return _t("torus.between", a=ns[0]["paper"], b=ns[-1]["paper"]) + \
            _t("torus.attractor")
    if ns:
        return _t("torus.past", a=ns[0]["paper"]) + _t("torus.attractor")
    return _t("torus.none") + _t("torus.other")


def rotation_text(lo, hi, tol=1e-4):
    """Returns whether the torus's rotation number varies on the scan.

    Parameters
    ----------
    lo, hi : float
        The least and largest |rho| of the winding scan points (NaN without any).
    tol : float
        The least spread that counts as varying (turns per mesh period).

    Returns
    -------
    str
    """
    if not np.isfinite(lo):
        return _t("rotation.none")
    return _t("rotation.varies" if hi - lo > tol else "rotation.fixed", lo=lo, hi=hi)


def window_place_text(windows, lo, hi):
    """Returns where the locked windows of one p/q lie against [lo, hi].

    Parameters
    ----------
    windows : list of (float, float)
        The windows on the paper's axis.
    lo, hi : float

    Returns
    -------
    str
    """
    if not windows:
        return _t("place.never")
    at = ", ".join(f"{a:.1f}–{b:.1f}" if f"{a:.1f}" != f"{b:.1f}" else f"at {a:.1f}"
                   for a, b in windows)
    inside = any(b >= lo and a <= hi for a, b in windows)
    return _t("place.inside" if inside else "place.elsewhere", lo=lo, hi=hi, at=at)
