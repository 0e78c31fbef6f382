"""The facts the claims' explanations conclude from, and the sentences they give: each
conclusion of :mod:`gearmodel.paper.claims.explain` is a template of
:data:`TEMPLATES`, chosen by a small frozen fact record read from chapter 10's
computations (a branch over an interval, the runs of a diagram over an interval, the
stable passes past a fold, the first chaos against the first loss of stability; the
torus's facts are in :mod:`gearmodel.paper.claims.sentences_torus`, re-exported here).

A sentence is emitted only when its fact holds; the opposite fact picks the opposite
template (``tests/paper/test_sentences.py`` feeds both).
"""

from dataclasses import dataclass

import numpy as np

from . import sentences_torus as _torus
# the torus's facts and sentences, re-exported so the explanations read one namespace
from .sentences_torus import (Lock, birth_text, end_text, lock, lock_text,  # noqa: F401
                              q4_text, regains, rotation_text, torus_text,
                              window_place_text)

#: the sentences, one per fact and outcome; fields are filled from the fact record
TEMPLATES = {
    # Span: the branch over an interval
    "span.truncated": " (the continuation stopped at {end:.1f} with status '{status}': the "
                      "branch is not computed beyond it)",
    "span.short": " (the branch is continued only up to {end:.1f})",
    "span.inside": "no multiplier of the branch leaves the unit circle on {lo:.1f}–{top:.1f} "
                   "(largest |mu| per mesh period {mu:.4f}, at {at:.1f}, over its {n} "
                   "computed points there), so the period-1 branch gives no route to "
                   "divergence there",
    "span.outside": "a multiplier of the branch leaves the unit circle on {lo:.1f}–{top:.1f} "
                    "(|mu| per mesh period {mu:.4f} at {at:.1f}): a parametric instability, "
                    "a route to divergence if no bounded attractor takes over",
    "span.empty": "the branch has no computed point on {lo:.1f}–{hi:.1f}, so its "
                  "multipliers there are unknown",
    # Runs: the runs of a diagram over an interval
    "runs.bounded": "none of the diagram's {n} runs at {lo:.1f}–{hi:.1f} diverges (the "
                    "attractors there are bounded)",
    "runs.diverged": "{k} of the diagram's {n} runs at {lo:.1f}–{hi:.1f} diverge",
    "runs.empty": "the diagram has no run at {lo:.1f}–{hi:.1f}",
    # Stable: is the branch stable on all of an interval
    "stable.all": "the attractor is a stable period-1 orbit",
    "stable.part": "where it is stable, the attractor is a stable period-1 orbit; where it "
                   "is not ({unstable}), the attractor is something else",
    "stable.none": "the attractor is not the period-1 orbit",
    # Others: the runs of a diagram finding a regime other than the stable orbit's
    "others.none": "the sweeps find {label} at every one of their {n} runs there",
    "others.some": "{k} of the sweeps' {n} runs there find another regime (the evidence): "
                   "attractors coexisting with it, or long transients",
    "others.empty": "",
    # Follows: does the diagram's first chaos follow the first loss of stability
    "follows.yes": "the early chaos follows it: the diagram's first chaotic run, at "
                   "{chaos:.1f}, lies where the branch is unstable ({a:.1f}–{b:.1f})",
    "follows.no": "the diagram's first chaotic run, at {chaos:.1f}, is not in the branch's "
                  "first unstable interval ({a:.1f}–{b:.1f})",
    "follows.none": "the diagram has no chaotic run",
    # Fold: how many stable period-1 orbits coexist past the first fold
    "fold.hysteresis": "the branch folds at {fold:.1f}, so from there {n} stable period-1 "
                       "orbits coexist (hysteresis)",
    "fold.unique": "the branch folds at {fold:.1f}, but only {n} of its passes beyond the "
                   "fold is stable: no hysteresis",
    # Born: where the first period-4 orbit is born against the paper's boundary
    "born.at": "a period-{k} orbit is born at a fold at {at:.1f}, the paper's {paper:.1f}",
    "born.off": "a period-{k} orbit is born at a fold at {at:.1f}, {gap:.1f} {side} the "
                "paper's {paper:.1f}",
}
#: every template of the explanations, those of :mod:`.sentences_torus` included
ALL_TEMPLATES = {**TEMPLATES, **_torus.TEMPLATES}


def _t(key, **fields):
    return TEMPLATES[key].format(**fields)


@dataclass(frozen=True)
class Span:
    """A branch over the interval ``lo``-``hi`` (paper axis): ``end`` the branch's
    largest frequency, ``status`` its continuation's, ``n`` its computed points in the
    interval, ``mu`` the largest |multiplier| per mesh period over them at ``at`` (NaN
    without points)."""
    lo: float
    hi: float
    end: float
    status: str
    n: int
    mu: float
    at: float

    @property
    def complete(self):
        """Returns whether the continuation completed.

        Returns
        -------
        bool
            ``status == "completed"`` (not stopped at "max points" or "step too small").
        """
        return self.status == "completed"

    @property
    def covers(self):
        """Returns whether the branch is computed up to ``hi``.

        Returns
        -------
        bool
            ``end >= hi``.
        """
        return self.end >= self.hi


def span(br, ref, lo, hi=None):
    """Returns the :class:`Span` of branch ``br`` over [lo, hi] (paper axis).

    Parameters
    ----------
    br : gearmodel.orbits.OrbitBranch
        Or any object with ``values``, ``multipliers_per_mesh_period``, ``status``.
    ref : float
        The paper's axis per unit w_h* (> 0).
    lo : float
    hi : None or float
        Default the branch's largest frequency.

    Returns
    -------
    Span
    """
    if not ref > 0:
        raise ValueError(f"ref must be > 0; got {ref}")
    w = np.asarray(br.values, dtype=float) * ref
    end = float(np.max(w)) if w.size else float("nan")
    hi = end if hi is None else float(hi)
    inside = (w >= lo) & (w <= hi)
    mus = np.max(np.abs(np.asarray(br.multipliers_per_mesh_period)), axis=1) if w.size \
        else np.empty(0)
    if not inside.any():
        return Span(float(lo), hi, end, str(br.status), 0, float("nan"), float("nan"))
    j = np.flatnonzero(inside)[np.argmax(mus[inside])]
    return Span(float(lo), hi, end, str(br.status), int(inside.sum()), float(mus[j]),
                float(w[j]))


def coverage_text(s):
    """Returns the aside on a branch that does not reach ``s.hi`` or whose continuation
    stopped short before it ("" when neither).

    Parameters
    ----------
    s : Span

    Returns
    -------
    str
    """
    if not s.complete and s.end <= s.hi:
        return _t("span.truncated", end=s.end, status=s.status)
    return "" if s.covers else _t("span.short", end=s.end)


def boundedness_text(s):
    """Returns whether a multiplier of the branch leaves the unit circle on ``s``'s
    interval, from the largest over the whole interval.

    Parameters
    ----------
    s : Span

    Returns
    -------
    str
    """
    if s.n == 0:
        return _t("span.empty", lo=s.lo, hi=s.hi) + coverage_text(s)
    top = min(s.hi, s.end)
    key = "span.inside" if s.mu < 1.0 else "span.outside"
    return _t(key, lo=s.lo, top=top, mu=s.mu, at=s.at, n=s.n) + coverage_text(s)


@dataclass(frozen=True)
class Runs:
    """The runs of a diagram at ``lo``-``hi`` (paper axis): ``n`` of them, ``k``
    diverged."""
    lo: float
    hi: float
    n: int
    k: int


def runs(paper_omega, diverged, lo, hi=None):
    """Returns the :class:`Runs` of a diagram over [lo, hi].

    Parameters
    ----------
    paper_omega : array
        The diagram's frequencies on the paper's axis.
    diverged : bool array
        Per frequency, whether the run diverged.
    lo : float
    hi : None or float
        Default the diagram's largest frequency.

    Returns
    -------
    Runs
    """
    w = np.asarray(paper_omega, dtype=float)
    hi = float(np.max(w)) if hi is None and w.size else (lo if hi is None else hi)
    m = (w >= lo) & (w <= hi)
    return Runs(float(lo), float(hi), int(m.sum()), int(np.asarray(diverged, bool)[m].sum()))


def runs_text(r):
    """Returns whether the runs of ``r`` stay bounded.

    Parameters
    ----------
    r : Runs

    Returns
    -------
    str
    """
    if r.n == 0:
        return _t("runs.empty", lo=r.lo, hi=r.hi)
    return _t("runs.bounded" if r.k == 0 else "runs.diverged", n=r.n, k=r.k, lo=r.lo,
              hi=r.hi)


def stable_text(ivs, lo, hi):
    """Returns what the attractor is, from where the branch is stable in [lo, hi].

    Parameters
    ----------
    ivs : list of (float, float)
        The stable intervals clipped to [lo, hi] (:func:`gearmodel.paper.claims.explain
        .intervals`).
    lo, hi : float

    Returns
    -------
    str
    """
    if not ivs:
        return _t("stable.none")
    if f"{ivs[0][0]:.1f}–{ivs[-1][1]:.1f}" == f"{lo:.1f}–{hi:.1f}" and len(ivs) == 1:
        return _t("stable.all")
    gaps, a = [], lo
    for x, y in ivs:
        if x > a:
            gaps.append((a, x))
        a = y
    if hi > a:
        gaps.append((a, hi))
    return _t("stable.part", unstable=", ".join(f"{x:.1f}–{y:.1f}" for x, y in gaps))


def born_text(k, at, paper):
    """Returns where the first period-``k`` orbit is born against the paper's boundary.

    Parameters
    ----------
    k : int
    at, paper : float
        The fold and the paper's boundary, paper axis.

    Returns
    -------
    str
    """
    gap = paper - at
    if f"{abs(gap):.1f}" == "0.0":
        return _t("born.at", k=k, at=at, paper=paper)
    return _t("born.off", k=k, at=at, gap=abs(gap), side="below" if gap > 0 else "above",
              paper=paper)


@dataclass(frozen=True)
class Others:
    """The runs of a diagram at ``lo``-``hi`` (paper axis): ``n`` of them, ``k`` with a
    regime other than ``label``."""
    lo: float
    hi: float
    n: int
    k: int
    label: str


def others(paper_omega, labels, lo, hi, label="period-1"):
    """Returns the :class:`Others` of a diagram over [lo, hi].

    Parameters
    ----------
    paper_omega : array
    labels : sequence of str
        The regime label per frequency.
    lo, hi : float
    label : str
        The stable orbit's regime (default "period-1").

    Returns
    -------
    Others
    """
    w = np.asarray(paper_omega, dtype=float)
    m = (w >= lo) & (w <= hi)
    lab = np.asarray(labels, dtype=object)[m]
    return Others(float(lo), float(hi), int(m.sum()), int(np.sum(lab != label)), label)


def others_text(o):
    """Returns what the runs of ``o`` find beside the stable orbit ("" without runs).

    Parameters
    ----------
    o : Others

    Returns
    -------
    str
    """
    key = "others.empty" if o.n == 0 else ("others.none" if o.k == 0 else "others.some")
    return _t(key, n=o.n, k=o.k, label=o.label)


def follows_text(first, chaos, ivs):
    """Returns whether the diagram's first chaotic run lies in the unstable interval the
    branch enters at its first loss of stability ``first``.

    Parameters
    ----------
    first : float
        The first loss of stability, paper axis.
    chaos : None or float
        The diagram's first chaotic frequency (None without one).
    ivs : list of (float, float)
        The branch's stable intervals, paper axis, sorted.

    Returns
    -------
    str
    """
    if chaos is None:
        return _t("follows.none")
    a = max([x for _, x in ivs if x <= first + 1.0] or [first])
    later = [x for x, _ in ivs if x > a]
    b = min(later) if later else float("inf")
    key = "follows.yes" if a <= chaos <= b else "follows.no"
    return _t(key, chaos=chaos, a=a, b=b)


def stable_passes(br, omega):
    """Returns how many times the branch ``br`` passes ``omega`` between two stable
    computed points (the stable period-1 orbits coexisting there).

    Parameters
    ----------
    br : gearmodel.orbits.OrbitBranch
    omega : float
        On the model's axis (w_h*).

    Returns
    -------
    int
    """
    w = np.asarray(br.values, dtype=float)
    st = np.asarray(br.stable, dtype=bool)
    cross = (w[:-1] - omega) * (w[1:] - omega) <= 0
    return int(np.sum(cross & st[:-1] & st[1:]))


def fold_text(fold, n):
    """Returns whether stable period-1 orbits coexist past the fold at ``fold``.

    Parameters
    ----------
    fold : float
        Paper axis.
    n : int
        :func:`stable_passes` between the folds.

    Returns
    -------
    str
    """
    return _t("fold.hysteresis" if n >= 2 else "fold.unique", fold=fold, n=n)
