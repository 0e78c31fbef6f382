"""What the model does where each of the paper's claims is made, in the language of
bifurcation theory, read from chapter 10's computations (:mod:`gearmodel.paper.scenario`):
the :class:`Facts` (the period-1 branch of the baseline over the mesh map and its events,
the period-4 branch born at a fold, the rotation numbers and locked windows on the torus,
the period-1 branches of the k_w, Coulomb and smoothed-Coulomb cases), the readers the
claims' explanations share, and :func:`explain`, which calls each claim's explanation
(registered with its judge, :func:`gearmodel.paper.claims.registry.claim`).

Every number is computed (from the cached scenario); nothing is typed in, so the text
follows a rerun with other parameters. :func:`gearmodel.paper.claims.markdown` puts the
explanations in the scorecard's table.
"""

from dataclasses import dataclass, field

import numpy as np

from ...model.params import GearParams
from ...services import cache
from .. import scenario, study
from . import sentences
from .registry import CLAIMS
from .rules import N

#: the diagrams whose runs the explanations count (divergence, boundedness)
RUNS_OF = ("baseline", "kw_0.248", "coulomb", "smoothed")

#: the cases whose period-1 branch the claims of sections 3.2 and 3.3 are read from
#: (friction switching with the mesh stands in for the passage-time cases: a passage
#: time t > 0 makes the forcing aperiodic with the mesh, so no branch is continued there)
CASE_OF = {"K1": "kw_0.248", "K2": "kw_0.248", "K3": "kw_0.32",
           "C1": "coulomb", "C2": "coulomb", "C3": "coulomb", "C4": "coulomb",
           "S1": "smoothed", "S2": "smoothed", "S3": "smoothed"}


@dataclass(frozen=True)
class Explanation:
    """What the model does where claim ``id`` is made (``does``) and, for a claim not
    reproduced, what it would need for the claim to hold (``needs``; "" otherwise)."""
    id: str
    does: str
    needs: str


@dataclass(frozen=True)
class Facts:
    """The computed numbers the explanations are read from: ``ref`` (the paper's axis
    per unit w_h*), the baseline :class:`gearmodel.paper.scenario.Scenario` ``sc`` and
    its transition ``rows``, the ``locking`` facts
    (:func:`gearmodel.paper.scenario.locking_facts`) and ``cases``: case name ->
    (OrbitBranch, rows) of its period-1 branch over w_h* 1.0-3.1; ``runs``: case ->
    (paper_omega, diverged, regime labels) of its diagram (:data:`RUNS_OF`; empty: no
    run counted)."""
    ref: float
    sc: object
    rows: list
    locking: dict
    cases: dict
    runs: dict = field(default_factory=dict)


def facts(quick=False, omega_ref=None, params=None):
    """Returns the :class:`Facts` of chapter 10 (everything from the results cache when
    chapter 10 or an earlier call computed it).

    Parameters
    ----------
    quick : bool
        The book's reduced resolution (:func:`gearmodel.paper.scenario.settings`).
    omega_ref : None or float
        The paper's axis per unit w_h* (default: ``params.omega_ref``).
    params : None or GearParams
        The baseline model (default the paper's).

    Returns
    -------
    Facts
    """
    p = GearParams.paper() if params is None else params
    ref = p.omega_ref if omega_ref is None else float(omega_ref)
    sc = scenario.compute(p, scenario.settings(quick))
    rows = scenario.transitions(sc, ref)
    cases = {}
    for case in sorted(set(CASE_OF.values())):
        br = cache.continuation(study.case_params(case), 1.0, 3.1)
        cases[case] = (br, scenario.branch_rows(br, ref))
    s = study.settings(quick)
    runs = {}
    for case in RUNS_OF:
        d = study.diagram(case, s, omega_ref=ref)
        runs[case] = (np.asarray(d.paper_omega), np.asarray(d.bif.diverged, dtype=bool),
                      tuple(r.label for r in d.regimes))
    return Facts(ref, sc, rows, scenario.locking_facts(sc, rows), cases, runs)


def fact_lines(f):
    """Returns the transitions and locked windows of ``f`` as the scorecard prints them.

    Parameters
    ----------
    f : Facts

    Returns
    -------
    str
        One line per transition, then one per locked window, each ending in a newline.
    """
    lines = [f"{r['label']:5s} {r['kind']:16s} {r['branch']:9s} paper {r['paper']:.1f}"
             for r in f.rows]
    lines += [f"locked {w['p']}/{w['q']}: paper {w['lo'] * f.ref:.1f}-{w['hi'] * f.ref:.1f}"
              for w in f.locking["windows"]]
    return "".join(line + "\n" for line in lines)


# --------------------------------------------------------------------------------------
# the readers of a branch the explanations share
#: the events' names in the text
NAMES = {"fold": "fold", "period-doubling": "period doubling",
         "neimark-sacker": "Neimark–Sacker", "grazing": "grazing"}


def coexist(f, lo, hi, case="baseline"):
    """Returns what the sweeps of ``case`` find on [lo, hi] beside a stable period-1
    branch (:func:`gearmodel.paper.claims.sentences.others_text`; "" without its runs).

    Parameters
    ----------
    f : Facts
    lo, hi : float
        On the paper's axis.
    case : str
        A key of ``f.runs``.

    Returns
    -------
    str
    """
    if case not in f.runs:
        return ""
    w, _, labels = f.runs[case]
    return sentences.others_text(sentences.others(w, labels, lo, hi))


def _w(f, x):
    """A w_h* on the paper's axis, one decimal."""
    return f"{x * f.ref:.1f}"


def intervals(f, br, lo=None, hi=None):
    """Returns the stable intervals of ``br`` on the paper's axis, clipped to [lo, hi].

    Parameters
    ----------
    f : Facts
    br : gearmodel.orbits.OrbitBranch
    lo, hi : float, optional
        On the paper's axis (default no clipping).

    Returns
    -------
    list of (float, float)
        Merged where the branch folds back and passes a frequency twice.
    """
    out = []
    for a, b in scenario.located_intervals(br):
        a, b = a * f.ref, b * f.ref
        if lo is not None:
            a, b = max(a, lo), min(b, hi)
        if b > a:
            out.append((a, b))
    merged = []                    # a branch that folds back passes a frequency twice
    for a, b in sorted(out):
        if merged and a <= merged[-1][1]:
            merged[-1] = (merged[-1][0], max(merged[-1][1], b))
        else:
            merged.append((a, b))
    return merged


def intervals_text(ivs):
    """Returns "a–b, c–d" ("no part" when empty).

    Parameters
    ----------
    ivs : list of (float, float)

    Returns
    -------
    str
    """
    return ", ".join(f"{a:.1f}–{b:.1f}" for a, b in ivs) if ivs else "no part"


def on_text(f, br, lo, hi):
    """Returns "on all of lo–hi", "on no part of lo–hi" or "on a–b, c–d of lo–hi": where
    ``br`` is stable; "on all of" only when the branch is computed over all of lo–hi,
    else with the aside of :func:`gearmodel.paper.claims.sentences.coverage_text` (a
    truncated continuation says so).

    Parameters
    ----------
    f : Facts
    br : gearmodel.orbits.OrbitBranch
    lo, hi : float
        On the paper's axis.

    Returns
    -------
    str
    """
    ivs = intervals(f, br, lo, hi)
    whole = f"{lo:.1f}–{hi:.1f}"
    cover = sentences.coverage_text(sentences.span(br, f.ref, lo, hi))
    if len(ivs) == 1 and f"{ivs[0][0]:.1f}–{ivs[0][1]:.1f}" == whole and not cover:
        return f"on all of {whole}"
    return f"on {intervals_text(ivs)} of {whole}{cover}"


def _events_in(rows, lo, hi, kinds=("fold", "period-doubling", "neimark-sacker")):
    return [r for r in rows if lo <= r["paper"] <= hi and r["kind"] in kinds]


def _ev_text(rows):
    return ", ".join(f"{NAMES[r['kind']]} at {r['paper']:.1f}" for r in rows) or "none"


def stable_share(f, br, lo, hi):
    """Returns the share of [lo, hi] (paper axis) on which ``br`` is stable.

    Parameters
    ----------
    f : Facts
    br : gearmodel.orbits.OrbitBranch
    lo, hi : float

    Returns
    -------
    float
        NaN for an empty interval.
    """
    ivs = intervals(f, br, lo, hi)
    return sum(b - a for a, b in ivs) / (hi - lo) if hi > lo else float("nan")


def paper_range(f, br):
    """Returns the range of ``br`` on the paper's axis.

    Parameters
    ----------
    f : Facts
    br : gearmodel.orbits.OrbitBranch

    Returns
    -------
    (float, float)
    """
    return float(np.min(br.values) * f.ref), float(np.max(br.values) * f.ref)


def max_mu_at(br, omega):
    """Returns max |mu| per mesh period of the branch's last pass through ``omega``.

    Parameters
    ----------
    br : gearmodel.orbits.OrbitBranch
    omega : float
        On the model's axis (w_h*).

    Returns
    -------
    (float, bool or None)
        The largest multiplier and whether the orbit is stable there; (NaN, None) if the
        branch does not pass ``omega``.
    """
    w = np.asarray(br.values)
    hit = np.nonzero((w[:-1] - omega) * (w[1:] - omega) <= 0)[0]
    if hit.size == 0:
        return float("nan"), None
    i = hit[-1]
    j = i if abs(w[i] - omega) <= abs(w[i + 1] - omega) else i + 1
    return float(np.max(np.abs(br.multipliers_per_mesh_period[j]))), bool(br.stable[j])


def ns_rows(rows):
    """Returns the Neimark–Sacker rows among the transition ``rows``.

    Parameters
    ----------
    rows : list of dict

    Returns
    -------
    list of dict
    """
    return scenario.of_kind(rows, "neimark-sacker")


def count_text(f, q):
    """Returns what the locking scan says about a ``q``-point band.

    Parameters
    ----------
    f : Facts
    q : int

    Returns
    -------
    str
    """
    cand = f.locking["counts"].get(q, [])
    if not cand:
        return (f"no p/{q} lies between the torus's Neimark–Sacker angles, so no "
                f"{q}-point locking exists on it")
    parts = []
    for c in cand:
        if c["windows"]:
            wd = max(c["windows"], key=lambda x: x["width"])
            parts.append(f"the {c['p']}/{q} window at {_w(f, wd['lo'])} is "
                         + (f"{wd['width'] * f.ref:.2f} wide" if wd["width"] > 0 else
                            f"narrower than the scan step "
                            f"{f.locking['step'] * f.ref:.2f}"))
        else:
            parts.append(f"{c['p']}/{q} = {c['value']:.4f} is never locked on the scan "
                         f"(closest |rho - {c['p']}/{q}| = {c['closest']:.1e})")
    return "; ".join(parts)


def widest(f):
    """Returns the sentence on the widest locked window of the scan.

    Parameters
    ----------
    f : Facts

    Returns
    -------
    str
    """
    ws = f.locking["windows"]
    if not ws:
        return "no locked window"
    x = max(ws, key=lambda x: x["width"])
    return (f"the widest locked window, {x['p']}/{x['q']} at {_w(f, x['lo'])}–"
            f"{_w(f, x['hi'])}, is {x['width'] * f.ref:.2f} wide")


def first_instability(rows):
    """Returns the first fold, period doubling or Neimark–Sacker row of ``rows``.

    Parameters
    ----------
    rows : list of dict

    Returns
    -------
    dict or None
    """
    for r in rows:
        if r["kind"] in ("fold", "period-doubling", "neimark-sacker"):
            return r
    return None


def case_does(f, case, lo, hi):
    """Returns where the period-1 branch of ``case`` is stable in [lo, hi] and its
    transitions there.

    Parameters
    ----------
    f : Facts
    case : str
        A key of ``f.cases``.
    lo, hi : float
        On the paper's axis (clipped to the branch's range).

    Returns
    -------
    str
    """
    br, rows = f.cases[case]
    a, b = paper_range(f, br)
    lo, hi = max(lo, a), min(hi, b)
    return (f"its period-1 branch is stable {on_text(f, br, lo, hi)} "
            f"({100 * stable_share(f, br, lo, hi):.0f}%); "
            f"transitions there: {_ev_text(_events_in(rows, lo, hi))}")


def exponent_story(f, br, rows, boundary, what=""):
    """Returns (does, needs) of an exponent claim: where the period-1 branch ``br`` is
    stable and where the orbit first loses stability, against the paper's ``boundary``.

    Parameters
    ----------
    f : Facts
    br : gearmodel.orbits.OrbitBranch
    rows : list of dict
        Its transitions.
    boundary : float
        The paper's boundary, on the paper's axis.
    what : str, optional
        The start of ``does`` (the case).

    Returns
    -------
    (str, str)
    """
    rows = [r for r in rows if r["k"] == 1]
    ns = ns_rows(rows)
    # the attractor itself loses stability at a period doubling or a Neimark-Sacker
    # point (at a fold the orbit jumps to the coexisting one)
    first = first_instability([r for r in rows if r["kind"] != "fold"]) or \
        first_instability(rows)
    does = (f"{what}the period-1 branch is stable on "
            f"{intervals_text(intervals(f, br, *paper_range(f, br)))}")
    if first is not None:
        does += (f"; the orbit itself first loses stability at the {NAMES[first['kind']]} "
                 f"point at {first['paper']:.1f}, where the exponent can turn positive")
    needs = (f"the period-1 orbit stable up to {boundary:g} (its first loss of "
             f"stability moved from {first['paper']:.1f} to {boundary:g})"
             if first is not None else f"a loss of stability at {boundary:g}")
    if len(ns) >= 2 and ns[-1]["paper"] > boundary and sentences.regains(ns[-1]):
        needs += (f", and no restabilisation above it (the branch is stable again "
                  f"from the Neimark–Sacker point at {ns[-1]['paper']:.1f})")
    return does, needs


# --------------------------------------------------------------------------------------
def explain(verdicts, f):
    """Returns one :class:`Explanation` per verdict, in their order: what the model does
    there (always) and, for a verdict "not reproduced", what it would need.

    Parameters
    ----------
    verdicts : sequence of gearmodel.paper.claims.Verdict
    f : Facts
        From :func:`facts`.

    Returns
    -------
    list of Explanation
    """
    out = []
    for v in verdicts:
        does, needs = CLAIMS[v.id].explain(f, v)
        out.append(Explanation(v.id, does[0].upper() + does[1:] + ".",
                               (needs[0].upper() + needs[1:] + ".")
                               if v.verdict == N else ""))
    return out
