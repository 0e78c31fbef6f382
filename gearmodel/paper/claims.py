"""The paper's 22 claims (B1 ... X1) and the computed verdict on each.

Verdicts: "reproduced", "reproduced qualitatively", "not reproduced", "not checkable".
The rules are the same for every claim of a kind and are stated in :data:`RULES`; the
evidence string says what the model computes. Intervals are on the paper's axis
w = omega_ref * w_h*, with omega_ref fitted to claim B1/B2's first transition (so B1's
boundary agrees by construction, which the evidence says).

Each claim is a small function (``claim_b1`` ... ``claim_x1``) registered in :data:`CLAIMS`
with its id, section and text; it reads its diagrams from an :class:`Inputs` (the study's
cached sweeps on the fitted axis) and returns a :class:`Finding`. :func:`evaluate` loops
over the registry.
"""

import contextlib
import dataclasses
from dataclasses import dataclass, field

import numpy as np

from . import analysis, study
from ..api import X10

R, Q, N, U = ("reproduced", "reproduced qualitatively", "not reproduced", "not checkable")

#: the shares of the rules: a claim holds ("reproduced") on at least REPRODUCED of its
#: frequencies, "qualitatively" on at least QUALITATIVE (an exponent or chaos claim) or
#: QUALITATIVE_INTERVAL (a regime interval, which may also hold by a nearby band)
REPRODUCED, QUALITATIVE, QUALITATIVE_INTERVAL = 0.7, 0.4, 0.25



@contextlib.contextmanager
def thresholds(reproduced=None, qualitative=None, qualitative_interval=None, chaos=None):
    """Context manager: inside it the rules use other shares and another chaos threshold
    (for the robustness of the verdicts; the judges read them when they run).

    Parameters
    ----------
    reproduced, qualitative, qualitative_interval : float, optional
        The shares :data:`REPRODUCED`, :data:`QUALITATIVE`, :data:`QUALITATIVE_INTERVAL`
        (each in (0, 1]; None keeps the rule's own).
    chaos : float, optional
        :data:`gearmodel.paper.study.CHAOS_THRESHOLD` (> 0; None keeps it). Regimes already
        computed keep their labels: rebuild them (:func:`gearmodel.paper.robustness.at`).

    Yields
    ------
    None
    """
    global REPRODUCED, QUALITATIVE, QUALITATIVE_INTERVAL
    old = (REPRODUCED, QUALITATIVE, QUALITATIVE_INTERVAL, study.CHAOS_THRESHOLD)
    for name, x in (("reproduced", reproduced), ("qualitative", qualitative),
                    ("qualitative_interval", qualitative_interval)):
        if x is not None and not 0 < x <= 1:
            raise ValueError(f"{name} must be in (0, 1], got {x!r}")
    if chaos is not None and not chaos > 0:
        raise ValueError(f"chaos must be > 0, got {chaos!r}")
    try:
        REPRODUCED = old[0] if reproduced is None else reproduced
        QUALITATIVE = old[1] if qualitative is None else qualitative
        QUALITATIVE_INTERVAL = old[2] if qualitative_interval is None else qualitative_interval
        study.CHAOS_THRESHOLD = old[3] if chaos is None else chaos
        yield
    finally:
        REPRODUCED, QUALITATIVE, QUALITATIVE_INTERVAL, study.CHAOS_THRESHOLD = old


RULES = {
    "interval": "the fraction f of grid frequencies in the paper's interval that show the "
                "claimed regime: f >= 0.7 reproduced; 0.25 <= f < 0.7, or the regime "
                "filling >= 5 consecutive grid points within 25 axis units of the "
                "interval, reproduced qualitatively; otherwise not reproduced",
    "exponent": "the fraction of frequencies with lambda <= threshold below the paper's "
                "boundary (f_below) and with lambda > threshold above it (f_above): both "
                ">= 0.7 reproduced; both >= 0.4 reproduced qualitatively; otherwise not",
    "divergence": "divergence = a trajectory leaving |x_i| <= bound or turning non-finite; "
                  "the claim is reproduced if >= 70% of the interval diverges",
    "structure": "the width of the 95% noise band (4 sd of x10 at the section, over the "
                 "frequencies where the clean diagram is period-1) relative to the 5-95% "
                 "range of the clean diagram: >= 1 reproduced (nothing of the structure "
                 "stands out), >= 0.5 reproduced qualitatively, otherwise not reproduced",
}


@dataclass(frozen=True)
class Span:
    """One interval a claim is judged on: [lo, hi] on the paper's axis of ``diagram`` (a
    :class:`gearmodel.paper.study.Diagram`), what the paper claims there and the verdict of that
    part (a claim of several parts has one Span per part, each with its own verdict)."""
    diagram: object = field(repr=False, compare=False)
    lo: float
    hi: float
    claimed: str
    verdict: str


class Finding(tuple):
    """``(verdict, evidence)`` of a rule with the :class:`Span` s it judged as ``.spans``
    (still a 2-tuple, so ``verdict, evidence = finding`` unpacks)."""

    def __new__(cls, verdict, evidence, spans=()):
        self = super().__new__(cls, (verdict, evidence))
        self.spans = tuple(spans)
        return self


def _finding(d, lo, hi, claimed, verdict, evidence):
    return Finding(verdict, evidence, [Span(d, float(lo), float(hi), claimed, verdict)])


@dataclass(frozen=True)
class Verdict:
    """The verdict on one claim: its id, section and text, the verdict (one of R, Q, N,
    U) and the evidence the model computes."""
    id: str
    section: str
    claim: str
    verdict: str
    evidence: str
    #: the intervals judged (:class:`Span`), for the scorecard's picture
    spans: tuple = ()


def _is_period(n):
    return lambda r: r.period == n


def _is_label(lab):
    return lambda r: r.label == lab


def _periodic(r):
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


def interval_claim(d, lo, hi, pred, what):
    """Returns (verdict, evidence) for "the regime is ``what`` for lo < w < hi" (the
    "interval" rule of :data:`RULES`).

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
    lo, hi : float
        The paper's interval, on the paper's axis.
    pred : callable
        ``pred(regime) -> bool``: the claimed regime.
    what : str
        The claimed regime in words (evidence and span).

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
    v = R if f >= REPRODUCED else (Q if f >= QUALITATIVE_INTERVAL or _nearby_band(w, d.regimes, lo, hi, pred)
                            else N)
    return _finding(d, lo, hi, what, v, ev)


def exponent_claim(d, boundary, lo=None, hi=None):
    """Returns (verdict, evidence) for "lambda <= ~0 below ``boundary``, > 0 above" (the
    "exponent" rule of :data:`RULES`; diverged frequencies, NaN exponents, are left out).

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
        With an exponent curve.
    boundary : float
        The paper's boundary, on the paper's axis.
    lo, hi : float, optional
        The range judged (default the whole grid).

    Returns
    -------
    Finding
        Two :class:`Span` s, [lo, boundary] and [boundary, hi].
    """
    w = d.paper_omega
    lam = d.curve.lam
    lo = w[0] if lo is None else lo
    hi = w[-1] if hi is None else hi
    thr = study.CHAOS_THRESHOLD
    below = (w >= lo) & (w < boundary) & np.isfinite(lam)
    above = (w > boundary) & (w <= hi) & np.isfinite(lam)
    fb = float(np.mean(lam[below] <= thr)) if below.any() else float("nan")
    fa = float(np.mean(lam[above] > thr)) if above.any() else float("nan")
    first_pos = w[np.argmax(lam > thr)] if np.any(lam > thr) else float("nan")
    ev = (f"lambda <= {thr:g} at {100 * fb:.0f}% of w < {boundary:g}, lambda > {thr:g} at "
          f"{100 * fa:.0f}% of {boundary:g} < w <= {hi:.0f}; first positive exponent at "
          f"w = {analysis.w_text(first_pos)}")
    v = R if fb >= REPRODUCED and fa >= REPRODUCED else (
        Q if fb >= QUALITATIVE and fa >= QUALITATIVE else N)
    return Finding(v, ev, [Span(d, float(lo), float(boundary), f"lambda <= {thr:g}", v),
                           Span(d, float(boundary), float(hi), f"lambda > {thr:g}", v)])


def divergence_claim(d, lo, hi=None):
    """Returns (verdict, evidence) for "divergence for lo <= w <= hi" (the "divergence"
    rule of :data:`RULES`).

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
    lo : float
        The start of the claimed divergence, on the paper's axis.
    hi : float, optional
        Its end (default the end of the grid).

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
    return _finding(d, lo, hi, "divergence", R if f >= REPRODUCED else N, ev)


def chaos_everywhere_claim(d, label):
    """Returns (verdict, evidence) for "max LE > 0 (chaos) over the whole range": the
    :func:`gearmodel.paper.study.chaotic_fraction` f >= 0.7 reproduced, >= 0.4 reproduced
    qualitatively, otherwise not reproduced.

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
        With an exponent curve.
    label : str
        What was run (the evidence starts with it).

    Returns
    -------
    Finding
        One :class:`Span` over the whole grid.
    """
    f = study.chaotic_fraction(d)
    w = d.paper_omega
    return _finding(d, w[0], w[-1], f"lambda > {study.CHAOS_THRESHOLD:g} everywhere",
                    R if f >= REPRODUCED else (Q if f >= QUALITATIVE else N),
                    f"{label}: lambda > {study.CHAOS_THRESHOLD:g} at {100 * f:.0f}% of the grid")


def sequence_claim(d, intervals, divergence_from):
    """Returns (verdict, evidence) for a claimed sequence of regimes: ``intervals`` is a
    list of (lo, hi, predicate, what); the sequence ends in divergence above
    ``divergence_from``. Reproduced if every part is, qualitatively if at most two parts
    are not reproduced.

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
    intervals : list of (float, float, callable, str)
        The parts, each judged by :func:`interval_claim`.
    divergence_from : float
        The last part, judged by :func:`divergence_claim`.

    Returns
    -------
    Finding
        The parts' evidence joined by "; ", their spans in order.
    """
    parts = [interval_claim(d, lo, hi, pred, what) for lo, hi, pred, what in intervals]
    parts.append(divergence_claim(d, divergence_from))
    n_bad = sum(v == N for v, _ in parts)
    verdict = R if all(v == R for v, _ in parts) else (Q if n_bad <= 2 else N)
    return Finding(verdict, "; ".join(ev for _, ev in parts),
                   [s for part in parts for s in part.spans])


def _count_changes(d, lo, hi):
    w = d.paper_omega
    sel = [(wj, r) for wj, r in zip(w, d.regimes) if lo <= wj <= hi]
    nd = [r.n_distinct for _, r in sel]
    return len(set(nd)), nd


#: the values of the chapters' parameters at which each claim is judged (the paper's
#: value where the paper gives one, else the book's reading), and whose they are; a
#: chapter run with another value gets a verdict that says so (:func:`evaluate`)
JUDGED_AT = {
    **{f"B{i}": {"k_w": 0.0, "bearing": 1.1, "e_v": 0.05, "sampling": "exact"}
       for i in range(1, 9)},
    "K1": {"k_w": 0.248, "kw_mode": "amplitude"},
    "K2": {"k_w": 0.248, "kw_mode": "amplitude"},
    "K3": {"k_w_large": 0.32, "kw_mode": "amplitude"},
    **{c: {"mu0": 0.05, "t_pass": 0.0} for c in ("C1", "C2", "C3", "C4")},
    **{c: {"mu0": 0.05, "kappa": 50.0, "t_pass": 0.0} for c in ("S1", "S2", "S3")},
    "R1": {"seed": 20240611}, "R2": {"seed": 20240611},
    "R3": {"seed": 20240611, "sigma_F_small": 0.01, "sigma_F_large": 0.12},
    "X1": {"k_w": 0.0, "bearing": 1.1, "e_v": 0.05, "sampling": "exact"},
}
#: the parameters of :data:`JUDGED_AT` whose value is the paper's (the others are the
#: book's readings of the paper's gaps)
PAPER_GIVEN = ("k_w", "k_w_large", "e_v", "sigma_F_small", "sigma_F_large")
#: resolution parameters of a chapter: a verdict is judged at the book's resolution
RESOLUTION = ("n_omega", "n_transient", "n_points")


def _fmt(v):
    return f"{v:g}" if isinstance(v, float) else repr(v) if isinstance(v, str) else str(v)


def judged_note(cid, ran):
    """Returns "" if claim ``cid`` is judged at the values of ``ran``, else the sentence
    saying at which values it is judged and what was run.

    Parameters
    ----------
    cid : str
        A claim id (B1 ... X1).
    ran : dict or None
        A chapter's parameter values, ``{name: value}`` (e.g. ``Run.values`` of
        :func:`gearmodel.paper.chapters.check`); names the claim does not depend on are ignored.

    Returns
    -------
    str
        E.g. "Judged at the paper's k_w = 0.248; you ran k_w = 0.3."
    """
    if not ran:
        return ""
    at = JUDGED_AT.get(cid, {})
    diff = [n for n in at if n in ran and ran[n] != at[n]]
    res = [n for n in RESOLUTION if ran.get(n) is not None]
    parts = []
    if diff:
        whose = lambda n: "the paper's" if n in PAPER_GIVEN else "the book's"  # noqa: E731
        parts.append("judged at " + ", ".join(f"{whose(n)} {n} = {_fmt(at[n])}"
                                              for n in diff)
                     + "; you ran " + ", ".join(f"{n} = {_fmt(ran[n])}" for n in diff))
    if res:
        parts.append("judged at the book's resolution; you ran "
                     + ", ".join(f"{n} = {ran[n]}" for n in res))
    if not parts:
        return ""
    text = "; ".join(parts)
    return text[0].upper() + text[1:] + "."


@dataclass(frozen=True)
class Claim:
    """One of the paper's claims: its id, section, text and the function that judges it
    (``judge(inputs)`` returns a :class:`Finding`; ``inputs`` an :class:`Inputs`)."""
    id: str
    section: str
    claim: str
    judge: object = field(repr=False)


#: claim id -> :class:`Claim`, in the paper's order (B1 ... X1); :func:`evaluate` judges them
CLAIMS = {}


def _claim(cid, section, text):
    """Registers the decorated judge as claim ``cid`` of ``section``."""
    def register(judge):
        CLAIMS[cid] = Claim(cid, section, text, judge)
        return judge
    return register


class Inputs:
    """What the claims are judged on: the diagrams of the study's cases on the axis of the
    fitted omega_ref, and the section-3.4 measurements, each computed (or loaded) once.

    Parameters
    ----------
    quick : bool
        The book's reduced resolution.
    """

    def __init__(self, quick):
        self.quick = quick
        self._settings = {"main": study.settings(quick), "tpass": study.settings(quick, "tpass")}
        self.ref, _ = study.fit_omega_ref(study.diagram("baseline", self._settings["main"]))
        self._diagrams = {}
        # the section-3.4 results, computed once: the robustness table judges every
        # claim again at 27 combinations of thresholds, and the direct-path section
        # pairs of claim R1 alone took 15 s per chapter when recomputed each time
        self._memo = {}

    def _once(self, key, compute):
        if key not in self._memo:
            self._memo[key] = compute()
        return self._memo[key]

    def diagram(self, case, kind="main"):
        """Returns the :class:`gearmodel.paper.study.Diagram` of ``case`` on the fitted axis.

        Parameters
        ----------
        case : str
            A key of :data:`gearmodel.paper.study.CASES`.
        kind : {"main", "tpass"}
            The sweep settings (:func:`gearmodel.paper.study.settings`).

        Returns
        -------
        gearmodel.paper.study.Diagram
        """
        key = (case, kind)
        if key not in self._diagrams:
            self._diagrams[key] = study.diagram(case, self._settings[kind],
                                                omega_ref=self.ref)
        return self._diagrams[key]

    def compare_sections(self):
        """Returns :func:`gearmodel.paper.perturbation.compare_sections` (claim R1).

        Returns
        -------
        list of dict
        """
        from . import perturbation as ps
        return self._once("compare_sections", lambda: ps.compare_sections(self.quick, self.ref))

    def spectra(self):
        """Returns :func:`gearmodel.paper.perturbation.spectra` (claim R2).

        Returns
        -------
        dict
        """
        from . import perturbation as ps
        return self._once("spectra", lambda: ps.spectra(self.quick, self.ref))

    def structure(self, case):
        """Returns :func:`gearmodel.paper.perturbation.structure` of ``case`` (R3).

        Parameters
        ----------
        case : str
            A perturbed case of :data:`gearmodel.paper.study.CASES`.

        Returns
        -------
        float
        """
        from . import perturbation as ps
        return self._once(("structure", case), lambda: ps.structure(self.quick, case))


# 3.1 baseline ----------------------------------------------------------------------------
@_claim("B1", "3.1", "one periodic point (period-1) for w < 163.3")
def claim_b1(inputs):
    """Returns the :class:`Finding` of claim B1 (interval rule; the evidence says where the
    first period-4 orbit is, since omega_ref is fitted to it).

    Parameters
    ----------
    inputs : Inputs

    Returns
    -------
    Finding
    """
    base, ref = inputs.diagram("baseline"), inputs.ref
    w4 = analysis.first_period(base.paper_omega, base.regimes, 4)
    b1 = interval_claim(base, base.paper_omega[0], 163.3, _is_label("period-1"), "period-1")
    fit = (f"; the first period-4 orbit is at w = {analysis.w_text(w4)}, used to fit "
           f"omega_ref = {ref:.2f} (agreement of this boundary is by construction)"
           if np.isfinite(w4) else
           f"; no period-4 orbit on this grid ({analysis.NONE_FOUND}): omega_ref keeps "
           f"its default {ref:.2f}")
    return Finding(b1[0], b1[1] + fit, b1.spans)


@_claim("B2", "3.1", "four periodic points for 163.3 < w < 186.5")
def claim_b2(inputs):
    """Returns the :class:`Finding` of claim B2 (interval rule, period-4).

    Parameters
    ----------
    inputs : Inputs

    Returns
    -------
    Finding
    """
    return interval_claim(inputs.diagram("baseline"), 163.3, 186.5, _is_period(4),
                          "period-4")


@_claim("B3", "3.1", "the number of periodic points changes for 186.5 < w < 190")
def claim_b3(inputs):
    """Returns the :class:`Finding` of claim B3: reproduced if more than one point count
    occurs in [186.5, 190], not checkable without a grid frequency there.

    Parameters
    ----------
    inputs : Inputs

    Returns
    -------
    Finding
    """
    base = inputs.diagram("baseline")
    k, nd = _count_changes(base, 186.5, 190)
    return _finding(base, 186.5, 190, "point count changes", (R if k > 1 else N) if nd else U,
                    f"{k} different point counts among {len(nd)} grid frequencies: "
                    f"{sorted(set(nd))}")


@_claim("B4", "3.1", "nine periodic points for 190 < w < 213")
def claim_b4(inputs):
    """Returns the :class:`Finding` of claim B4 (interval rule, period-9).

    Parameters
    ----------
    inputs : Inputs

    Returns
    -------
    Finding
    """
    return interval_claim(inputs.diagram("baseline"), 190, 213, _is_period(9), "period-9")


@_claim("B5", "3.1", "chaos for 213 < w < 240")
def claim_b5(inputs):
    """Returns the :class:`Finding` of claim B5 (interval rule, chaos).

    Parameters
    ----------
    inputs : Inputs

    Returns
    -------
    Finding
    """
    return interval_claim(inputs.diagram("baseline"), 213, 240, _is_label("chaotic"), "chaos")


@_claim("B6", "3.1", "limit cycle (quasi-periodic) for 240 < w < 264.7")
def claim_b6(inputs):
    """Returns the :class:`Finding` of claim B6 (interval rule, quasi-periodic).

    Parameters
    ----------
    inputs : Inputs

    Returns
    -------
    Finding
    """
    return interval_claim(inputs.diagram("baseline"), 240, 264.7,
                          _is_label("quasi-periodic"), "quasi-periodic")


@_claim("B7", "3.1", "divergence for w > 264.7")
def claim_b7(inputs):
    """Returns the :class:`Finding` of claim B7 (divergence rule above 264.7).

    Parameters
    ----------
    inputs : Inputs

    Returns
    -------
    Finding
    """
    return divergence_claim(inputs.diagram("baseline"), 264.7)


@_claim("B8", "3.1", "max LE <= ~0 for w < 213, > 0 above")
def claim_b8(inputs):
    """Returns the :class:`Finding` of claim B8 (exponent rule, boundary 213).

    Parameters
    ----------
    inputs : Inputs

    Returns
    -------
    Finding
    """
    return exponent_claim(inputs.diagram("baseline"), 213)


# 3.2 k_w ---------------------------------------------------------------------------------
@_claim("K1", "3.2", "k_w = 0.248: larger x10 amplitude than k_w = 0; chaos from w ~ 200")
def claim_k1(inputs):
    """Returns the :class:`Finding` of claim K1: reproduced if the x10 amplitude grows and
    sustained chaos starts earlier, within 10 of w = 200; qualitatively if both hold
    elsewhere; otherwise not.

    Parameters
    ----------
    inputs : Inputs

    Returns
    -------
    Finding
    """
    base, kw = inputs.diagram("baseline"), inputs.diagram("kw_0.248")
    a0 = np.nanmax(np.abs(base.bif.points[:, :, X10]))
    a1 = np.nanmax(np.abs(kw.bif.points[:, :, X10]))
    c0 = analysis.chaos_onset(base.paper_omega, base.regimes)
    c1 = analysis.chaos_onset(kw.paper_omega, kw.regimes)
    ok = int(a1 > a0) + int(c1 < c0)
    return Finding(R if ok == 2 and abs(c1 - 200) < 10 else (Q if ok == 2 else N),
                   f"max |x10| {a1:.2f} vs {a0:.2f} (k_w = 0); onset of sustained chaos at "
                   f"w = {analysis.w_text(c1)} vs {analysis.w_text(c0)} (k_w = 0); paper: "
                   "~200 vs 213")


@_claim("K2", "3.2", "k_w = 0.248: chaos 200-215, limit cycle 215-240, divergence at 240")
def claim_k2(inputs):
    """Returns the :class:`Finding` of claim K2: the worst verdict of its three parts
    (interval rule on chaos and quasi-periodicity, divergence rule at 240).

    Parameters
    ----------
    inputs : Inputs

    Returns
    -------
    Finding
    """
    kw = inputs.diagram("kw_0.248")
    r1 = interval_claim(kw, 200, 215, _is_label("chaotic"), "chaos")
    r2 = interval_claim(kw, 215, 240, _is_label("quasi-periodic"), "quasi-periodic")
    r3 = divergence_claim(kw, 239, 241)
    worst = max((r1[0], r2[0], r3[0]), key=[R, Q, N, U].index)
    return Finding(worst, f"{r1[1]}; {r2[1]}; {r3[1]}", r1.spans + r2.spans + r3.spans)


@_claim("K3", "3.2", "k_w >= 0.32: chaotic (max LE > 0) everywhere")
def claim_k3(inputs):
    """Returns the :class:`Finding` of claim K3 (chaos-everywhere rule, k_w = 0.32).

    Parameters
    ----------
    inputs : Inputs

    Returns
    -------
    Finding
    """
    return chaos_everywhere_claim(inputs.diagram("kw_0.32"), "k_w = 0.32 as an amplitude")


# 3.3 friction ----------------------------------------------------------------------------
@_claim("C1", "3.3", "Coulomb friction periodic for 0.05 < t < 0.0581 and w < 210")
def claim_c1(inputs):
    """Returns the :class:`Finding` of claim C1 (interval rule, periodic, t = 0.054).

    Parameters
    ----------
    inputs : Inputs

    Returns
    -------
    Finding
    """
    co = inputs.diagram("coulomb")
    return interval_claim(inputs.diagram("coulomb_t0.054", "tpass"), co.paper_omega[0], 210,
                          _periodic, "periodic (t = 0.054)")


@_claim("C2", "3.3", "Coulomb: period-1 < 163.3; 4 points 163.3-186.5; 9 points 190-203; "
        "finite 203-210; limit cycle 210-230; 13 points 230-272; divergence >= 272")
def claim_c2(inputs):
    """Returns the :class:`Finding` of claim C2 (sequence rule).

    Parameters
    ----------
    inputs : Inputs

    Returns
    -------
    Finding
    """
    co = inputs.diagram("coulomb")
    return sequence_claim(co, [(co.paper_omega[0], 163.3, _is_label("period-1"), "period-1"),
                               (163.3, 186.5, _is_period(4), "period-4"),
                               (190, 203, _is_period(9), "period-9"),
                               (210, 230, _is_label("quasi-periodic"), "quasi-periodic"),
                               (230, 272, _is_period(13), "period-13")], 272)


@_claim("C3", "3.3", "Coulomb: max LE <= ~0 for w < 210, > 0 above")
def claim_c3(inputs):
    """Returns the :class:`Finding` of claim C3 (exponent rule, boundary 210).

    Parameters
    ----------
    inputs : Inputs

    Returns
    -------
    Finding
    """
    return exponent_claim(inputs.diagram("coulomb"), 210)


@_claim("C4", "3.3", "Coulomb, t in [0.0581, 0.1009]: max LE > 0 (chaos)")
def claim_c4(inputs):
    """Returns the :class:`Finding` of claim C4 (chaos-everywhere rule, t = 0.0795).

    Parameters
    ----------
    inputs : Inputs

    Returns
    -------
    Finding
    """
    return chaos_everywhere_claim(inputs.diagram("coulomb_t0.0795", "tpass"), "t = 0.0795")


@_claim("S1", "3.3", "smoothed Coulomb: period-1 < 163.3; 4 points 163.3-182; 9 points "
        "190-201; limit cycle 201-229; 13 points 229-272; divergence > 272")
def claim_s1(inputs):
    """Returns the :class:`Finding` of claim S1 (sequence rule).

    Parameters
    ----------
    inputs : Inputs

    Returns
    -------
    Finding
    """
    sm = inputs.diagram("smoothed")
    return sequence_claim(sm, [(sm.paper_omega[0], 163.3, _is_label("period-1"), "period-1"),
                               (163.3, 182, _is_period(4), "period-4"),
                               (190, 201, _is_period(9), "period-9"),
                               (201, 229, _is_label("quasi-periodic"), "quasi-periodic"),
                               (229, 272, _is_period(13), "period-13")], 272)


@_claim("S2", "3.3", "smoothed Coulomb: max LE <= ~0 for w < 201, > 0 above")
def claim_s2(inputs):
    """Returns the :class:`Finding` of claim S2 (exponent rule, boundary 201).

    Parameters
    ----------
    inputs : Inputs

    Returns
    -------
    Finding
    """
    return exponent_claim(inputs.diagram("smoothed"), 201)


@_claim("S3", "3.3", "smoothed Coulomb, t in [0.0597, 0.0921]: max LE > 0 (chaos)")
def claim_s3(inputs):
    """Returns the :class:`Finding` of claim S3 (chaos-everywhere rule, t = 0.0759).

    Parameters
    ----------
    inputs : Inputs

    Returns
    -------
    Finding
    """
    return chaos_everywhere_claim(inputs.diagram("smoothed_t0.0759", "tpass"), "t = 0.0759")


# 3.4 perturbations -----------------------------------------------------------------------
@_claim("R1", "3.4", "small perturbations leave the dynamics qualitatively as in figs 7-12")
def claim_r1(inputs):
    """Returns the :class:`Finding` of claim R1: the largest spread of the perturbed
    section, relative to the attractor, < 0.1 reproduced, < 0.3 qualitatively.

    Parameters
    ----------
    inputs : Inputs

    Returns
    -------
    Finding
    """
    r1 = inputs.compare_sections()
    worst = max(r1, key=lambda x: x["shift"])
    return Finding(R if worst["shift"] < 0.1 else (Q if worst["shift"] < 0.3 else N),
                   "; ".join(f"w = {x['w_paper']:.0f}: {x['regime']} -> spread "
                             f"{x['shift']:.3f} of the attractor size" for x in r1))


@_claim("R2", "3.4", "spectra of x10 with and without perturbation have the same trend; "
        "more fluctuation with perturbation")
def claim_r2(inputs):
    """Returns the :class:`Finding` of claim R2: reproduced if the top peaks agree and the
    perturbed log-PSD fluctuates more, qualitatively if one of the two holds.

    Parameters
    ----------
    inputs : Inputs

    Returns
    -------
    Finding
    """
    sp = inputs.spectra()
    same = sp["same_peaks"]
    more = sp["fluct_perturbed"] > sp["fluct_clean"]
    return Finding(R if same and more else (Q if same or more else N),
                   f"top peaks {sp['peaks_clean']} vs {sp['peaks_perturbed']} (1/time); "
                   f"fluctuation of log-PSD {sp['fluct_clean']:.2f} vs "
                   f"{sp['fluct_perturbed']:.2f}")


@_claim("R3", "3.4", "delta_F* ~ N(0, 0.12^2): the bifurcation structure disappears")
def claim_r3(inputs):
    """Returns the :class:`Finding` of claim R3 (structure rule of :data:`RULES`).

    Parameters
    ----------
    inputs : Inputs

    Returns
    -------
    Finding
    """
    lo = 4 * inputs.structure("sigmaF_0.01")
    hi = 4 * inputs.structure("sigmaF_0.12")
    return Finding(R if hi >= 1.0 else (Q if hi >= 0.5 else N),
                   f"width of the 95% noise band (4 sd of x10 at the section, where the "
                   f"clean diagram is period-1) / size of the clean diagram: {lo:.2f} (sd "
                   f"0.01), {hi:.2f} (sd 0.12)")


# 4 conclusion ----------------------------------------------------------------------------
@_claim("X1", "4", "safe operating limit w < 213 (the text's unit conversions disagree)")
def claim_x1(inputs):
    """Returns the :class:`Finding` of claim X1: the onset of sustained chaos within 5% of
    w = 213 reproduced, within 15% qualitatively, otherwise not.

    Parameters
    ----------
    inputs : Inputs

    Returns
    -------
    Finding
    """
    base = inputs.diagram("baseline")
    c0p = analysis.chaos_onset(base.paper_omega, base.regimes)
    rel = abs(c0p - 213) / 213
    return Finding(R if rel < 0.05 else (Q if rel < 0.15 else N),
                   f"onset of sustained chaos at w = {analysis.w_text(c0p)} ("
                   + (f"{100 * rel:.0f}% from 213" if np.isfinite(rel) else
                      "no onset to compare")
                   + "; first chaotic point "
                   f"{analysis.w_text(analysis.chaotic_band(base.paper_omega, base.regimes)[0])}"
                   "); the conversions 25561.25 r/s, 302.5 r/s, 1.815e3 r/min are not "
                   "checkable")


def judge(claim, inputs):
    """Returns the :class:`Verdict` of one claim.

    Parameters
    ----------
    claim : Claim
        An entry of :data:`CLAIMS`.
    inputs : Inputs
        Or any object with the same methods (``diagram``, ``ref``, ...).

    Returns
    -------
    Verdict
    """
    res = claim.judge(inputs)
    return Verdict(claim.id, claim.section, claim.claim, res[0], res[1],
                   getattr(res, "spans", ()))


def evaluate(quick=False, sections=None, ran=None):
    """Returns the list of :class:`Verdict` of the paper's ``sections``, computing or
    loading every sweep.

    Parameters
    ----------
    quick : bool
        The book's reduced resolution.
    sections : sequence of str, optional
        "3.1", "3.2", "3.3", "3.4", "4"; all 22 claims by default.
    ran : dict, optional
        The parameter values a chapter was run with. Claims are judged at the values of
        :data:`JUDGED_AT`; where ``ran`` differs, the evidence of the verdict starts with
        :func:`judged_note` ("Judged at the paper's k_w = 0.248; you ran k_w = 0.3.").

    Returns
    -------
    list of Verdict
        In the order of :data:`CLAIMS`.
    """
    out = []
    for v in _evaluate(quick, sections):
        note = judged_note(v.id, ran)
        out.append(dataclasses.replace(v, evidence=f"**{note}** {v.evidence}") if note else v)
    return out


def _evaluate(quick, sections):
    # the verdicts without the notes on what was run (tests replace this with a fake)
    inputs = Inputs(quick)
    return [judge(c, inputs) for c in CLAIMS.values()
            if sections is None or c.section in sections]


def tally(verdicts):
    """Returns {verdict: count} over the four verdict kinds.

    Parameters
    ----------
    verdicts : sequence of Verdict

    Returns
    -------
    dict
        Keys R, Q, N, U in that order, zero counts included.
    """
    return {v: sum(x.verdict == v for x in verdicts) for v in (R, Q, N, U)}


def markdown(verdicts, explanations=None, others=None):
    """Returns a Markdown table of verdicts (id, claim, verdict, evidence) and, with
    ``explanations``, the columns "what the model does there" and "what the claim would
    need" (:func:`gearmodel.paper.explain.explain`); with ``others``, the column "under
    other readings" (:func:`gearmodel.paper.readings.scorecard_column`).

    Parameters
    ----------
    verdicts : sequence of Verdict
    explanations : None or sequence of gearmodel.paper.explain.Explanation
        One per verdict, in their order (default None: no extra columns).
    others : None or dict
        Claim id -> the search's settled verdict (default None: no such column).

    Returns
    -------
    IPython.display.Markdown
        As :func:`gearmodel.viz.plotting.table`.
    """
    from ..viz.plotting import table
    head = ("id", "the paper's claim", "verdict", "what the model computes")
    rows = [[v.id, v.claim, f"**{v.verdict}**", v.evidence] for v in verdicts]
    if explanations is not None:
        ex = {e.id: e for e in explanations}
        head += ("what the model does there", "what the claim would need")
        for r, v in zip(rows, verdicts):
            r += [ex[v.id].does, ex[v.id].needs or "—"]
    if others is not None:
        head += ("under other readings (chapter 11)",)
        for r, v in zip(rows, verdicts):
            r.append(others.get(v.id, "—"))
    return table(rows, head)
