"""What the model does where each of the paper's 22 claims is made, in the language of
bifurcation theory, read from chapter 10's computations (:mod:`gearmodel.paper.scenario`):
the period-1 branch of the baseline over the mesh map and its events (folds,
Neimark–Sacker points, grazings), the period-4 branch born at a fold and its period
doubling, the rotation numbers and locked windows on the torus, and the period-1
branches of the k_w, Coulomb and smoothed-Coulomb cases. For each claim that is not
reproduced it also says what the model would need for the claim to hold.

Every number is computed (from the cached scenario); nothing is typed in, so the text
follows a rerun with other parameters. :func:`explain` returns one
:class:`Explanation` per verdict; :func:`gearmodel.paper.claims.markdown` puts them in
the scorecard's table.
"""

from dataclasses import dataclass

import numpy as np

from ..model.params import GearParams
from ..services import cache
from . import claims
from . import perturbation as perturbation_study
from . import scenario, study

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
    (OrbitBranch, rows) of its period-1 branch over w_h* 1.0-3.1."""
    ref: float
    sc: object
    rows: list
    locking: dict
    cases: dict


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
    return Facts(ref, sc, rows, scenario.locking_facts(sc, rows), cases)


# --------------------------------------------------------------------------------------
# small readers of a branch
_NAMES = {"fold": "fold", "period-doubling": "period doubling",
          "neimark-sacker": "Neimark–Sacker", "grazing": "grazing"}
#: where a stable branch and other regimes of the sweeps meet
_COEXIST = ("the other regimes the sweeps find there (the evidence) belong to attractors "
            "coexisting with it, or to long transients")


def _w(f, x):
    """A w_h* on the paper's axis, one decimal."""
    return f"{x * f.ref:.1f}"


def _intervals(f, br, lo=None, hi=None):
    """The stable intervals of ``br`` on the paper's axis, clipped to [lo, hi]."""
    out = []
    for a, b in scenario.stable_intervals(br):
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


def _iv_text(ivs):
    return ", ".join(f"{a:.1f}–{b:.1f}" for a, b in ivs) if ivs else "no part"


def _on(f, br, lo, hi):
    """ "on all of lo–hi", "on no part of lo–hi" or "on a–b, c–d of lo–hi"."""
    ivs = _intervals(f, br, lo, hi)
    whole = f"{lo:.1f}–{hi:.1f}"
    if len(ivs) == 1 and f"{ivs[0][0]:.1f}–{ivs[0][1]:.1f}" == whole:
        return f"on all of {whole}"
    return f"on {_iv_text(ivs)} of {whole}"


def _events_in(rows, lo, hi, kinds=("fold", "period-doubling", "neimark-sacker")):
    return [r for r in rows if lo <= r["paper"] <= hi and r["kind"] in kinds]


def _ev_text(rows):
    return ", ".join(f"{_NAMES[r['kind']]} at {r['paper']:.1f}" for r in rows) or "none"


def _stable_share(f, br, lo, hi):
    """The share of [lo, hi] (paper axis) on which ``br`` is stable."""
    ivs = _intervals(f, br, lo, hi)
    return sum(b - a for a, b in ivs) / (hi - lo) if hi > lo else float("nan")


def _range(f, br):
    return float(np.min(br.values) * f.ref), float(np.max(br.values) * f.ref)


def _max_mu_at(br, omega):
    """max |mu| per mesh period of the branch's last pass through ``omega``."""
    w = np.asarray(br.values)
    hit = np.nonzero((w[:-1] - omega) * (w[1:] - omega) <= 0)[0]
    if hit.size == 0:
        return float("nan"), None
    i = hit[-1]
    j = i if abs(w[i] - omega) <= abs(w[i + 1] - omega) else i + 1
    return float(np.max(np.abs(br.multipliers_per_mesh_period[j]))), bool(br.stable[j])


def _ns(rows):
    return scenario.of_kind(rows, "neimark-sacker")


def _unstable_between_ns(f, rows):
    ns = _ns(rows)
    if len(ns) >= 2:
        return f"between its Neimark–Sacker points at {ns[0]['paper']:.1f} and " \
               f"{ns[-1]['paper']:.1f}"
    if ns:
        return f"past its Neimark–Sacker point at {ns[0]['paper']:.1f}"
    return ""


def _count_text(f, q):
    """What the locking scan says about a q-point band."""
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


def _widest(f):
    ws = f.locking["windows"]
    if not ws:
        return "no locked window"
    x = max(ws, key=lambda x: x["width"])
    return (f"the widest locked window, {x['p']}/{x['q']} at {_w(f, x['lo'])}–"
            f"{_w(f, x['hi'])}, is {x['width'] * f.ref:.2f} wide")


def _first_instability(rows):
    for r in rows:
        if r["kind"] in ("fold", "period-doubling", "neimark-sacker"):
            return r
    return None


def _case_does(f, case, lo, hi):
    br, rows = f.cases[case]
    a, b = _range(f, br)
    lo, hi = max(lo, a), min(hi, b)
    return (f"its period-1 branch is stable {_on(f, br, lo, hi)} "
            f"({100 * _stable_share(f, br, lo, hi):.0f}%); "
            f"transitions there: {_ev_text(_events_in(rows, lo, hi))}")


# --------------------------------------------------------------------------------------
# the claims
def _b1(f, v):
    rows, br = f.rows, f.sc.branch
    lo = _range(f, br)[0]
    folds = scenario.of_kind(rows, "fold")
    p4 = [r for r in rows if r["k"] > 1 and r["kind"] == "fold"]
    does = (f"a stable period-1 orbit (a fixed point of the mesh-period map) "
            f"{_on(f, br, lo, 163.3)}")
    if folds:
        does += (f"; the branch folds at {folds[0]['paper']:.1f}, so from there a second "
                 f"stable period-1 orbit (mesh contact lost) coexists with it (hysteresis)")
    if p4:
        does += (f"; a period-{p4[0]['k']} orbit is born at a fold at "
                 f"{p4[0]['paper']:.1f}, {163.3 - p4[0]['paper']:.1f} below the paper's "
                 f"163.3")
    return does, "a unique period-1 attractor below 163.3: no fold below it"


def _b2(f, v):
    rows = f.rows
    p4f = [r for r in rows if r["k"] > 1 and r["kind"] == "fold"]
    p4d = [r for r in rows if r["k"] > 1 and r["kind"] == "period-doubling"]
    ns = _ns(rows)
    if not p4f:
        return ("no attractor of period > 1 is found by the basins", "a period-4 orbit")
    k = p4f[0]["k"]
    end = p4d[0]["paper"] if p4d else float("nan")
    does = (f"a stable period-{k} branch born at the fold at {p4f[0]['paper']:.1f}"
            + (f", losing stability by a period doubling at {end:.1f}" if p4d else "")
            + f"; it coexists with the stable period-1 orbits"
            + (f" (the torus appears only at the Neimark–Sacker point at "
               f"{ns[0]['paper']:.1f})" if ns else "")
            + f"; not a locking window: {_count_text(f, 4)}")
    needs = (f"the period-{k} orbit stable over all of 163.3–186.5: its period doubling "
             f"moved from {end:.1f} to beyond 186.5 ({186.5 - end:.1f} later), or a 1:4 "
             f"locking window {186.5 - 163.3:.1f} wide on the torus (none is found; "
             f"{_widest(f)})")
    return does, needs


def _inside_torus(f, lo, hi, q=None):
    rows, br = f.rows, f.sc.branch
    does = (f"the period-1 branch is stable {_on(f, br, lo, hi)}: it is unstable "
            f"{_unstable_between_ns(f, rows)}, where the "
            f"attractor is the torus born there or what it breaks into")
    if q is not None:
        does += f"; for {q} points: {_count_text(f, q)}"
    return does


def _b3(f, v):
    return (_inside_torus(f, 186.5, 190.0) + "; the point count changes as the torus's "
            f"rotation number does ({f.locking['rho_lo']:.4f}–{f.locking['rho_hi']:.4f} "
            f"turns per mesh period on the scan)",
            "a change of the attractor in 186.5–190")


def _b4(f, v):
    cand = f.locking["counts"].get(9, [])
    return (_inside_torus(f, 190.0, 213.0, 9),
            f"a p/9 locking window covering 190–213 ({213 - 190} wide) on a torus that "
            "survives there" + (f"; the model's {cand[0]['p']}/9 = {cand[0]['value']:.4f} window "
                       f"lies elsewhere and {_widest(f)}" if cand else ""))


def _b5(f, v):
    return (_inside_torus(f, 213.0, 240.0) + f"; {_widest(f)}, so the torus breaks up "
            f"rather than locking", "no stable orbit over 213–240")


def _b6(f, v):
    br, rows = f.sc.branch, f.rows
    ns = _ns(rows)
    does = (f"the period-1 branch is stable {_on(f, br, 240.0, 264.7)}: the attractor "
            f"is a stable period-1 orbit, a limit cycle of the flow (one point on the "
            f"section), not a closed curve on the section; " + _COEXIST)
    if ns:
        does += (f"; the torus ends at the Neimark–Sacker point at {ns[-1]['paper']:.1f}, "
                 f"where the branch regains stability")
    return does, (f"the torus (an invariant circle of the section) to persist to 264.7: "
                  f"the last Neimark–Sacker point at 264.7 or beyond instead of "
                  f"{ns[-1]['paper']:.1f}" if ns else "a Neimark–Sacker point")


def _b7(f, v):
    br = f.sc.branch
    a, b = _range(f, br)
    mu, _ = _max_mu_at(br, b / f.ref)
    return (f"the period-1 branch is stable {_on(f, br, 264.7, b)}, bounded (largest "
            f"multiplier per mesh period {mu:.4f} at {b:.1f}); " + _COEXIST,
            "an unbounded solution: in this damped model, with bounded forcing and "
            "restoring forces that grow with the deformation outside the clearances, "
            "that needs a multiplier leaving the unit circle with no bounded attractor to "
            "take over (a parametric instability of the full-contact system); no "
            f"multiplier of the branch leaves the unit circle there (largest {mu:.4f}), "
            "so the model has no route to divergence there")


def _exponent_story(f, br, rows, boundary, what=""):
    rows = [r for r in rows if r["k"] == 1]
    ns = _ns(rows)
    # the attractor itself loses stability at a period doubling or a Neimark-Sacker
    # point (at a fold the orbit jumps to the coexisting one)
    first = _first_instability([r for r in rows if r["kind"] != "fold"]) or \
        _first_instability(rows)
    does = (f"{what}the period-1 branch is stable on "
            f"{_iv_text(_intervals(f, br, *_range(f, br)))}")
    if first is not None:
        does += (f"; the orbit itself first loses stability at the {_NAMES[first['kind']]} "
                 f"point at {first['paper']:.1f}, where the exponent can turn positive")
    needs = (f"the period-1 orbit stable up to {boundary:g} (its first loss of "
             f"stability moved from {first['paper']:.1f} to {boundary:g})"
             if first is not None else f"a loss of stability at {boundary:g}")
    if len(ns) >= 2 and ns[-1]["paper"] > boundary:
        needs += (f", and no restabilisation above it (the branch is stable again "
                  f"from the Neimark–Sacker point at {ns[-1]['paper']:.1f})")
    return does, needs


def _b8(f, v):
    return _exponent_story(f, f.sc.branch, f.rows, 213.0)


def _k1(f, v):
    br, rows = f.cases["kw_0.248"]
    first = _first_instability(rows)
    does = "with k_w = 0.248: " + _case_does(f, "kw_0.248", *_range(f, br))
    if first is not None:
        does += (f"; the early chaos follows the first loss of stability, a "
                 f"{_NAMES[first['kind']]} at {first['paper']:.1f}")
    return does, f"the first loss of stability near 200 instead of " + \
        (f"{first['paper']:.1f}" if first is not None else "none")


def _k2(f, v):
    br, rows = f.cases["kw_0.248"]
    a, b = _range(f, br)
    ns = _ns(rows)
    does = "with k_w = 0.248: " + _case_does(f, "kw_0.248", 200.0, 240.0)
    mu, _ = _max_mu_at(br, 240.0 / f.ref)
    return does, ("a torus stable over 215–240 (a supercritical Neimark–Sacker point near "
                  "215 and no breakdown below 240"
                  + (f"; the model's Neimark–Sacker points are at "
                     + ", ".join(f"{r['paper']:.1f}" for r in ns) if ns else "")
                  + f") and, at 240, a divergence, which as for B7 needs a multiplier "
                  f"leaving the unit circle with no bounded attractor to take over "
                  f"(largest multiplier per mesh period on the branch at 240: {mu:.4f}, "
                  f"with the torus and chaos around it bounded)")


def _k3(f, v):
    br, _ = f.cases["kw_0.32"]
    return ("with k_w = 0.32: " + _case_does(f, "kw_0.32", *_range(f, br)),
            "no stable orbit anywhere on the range")


def _friction(case, label):
    def c1(f, v):            # C1: periodic below 210 (smoothed friction has no such claim)
        br, rows = f.cases[case]
        a, _ = _range(f, br)
        ns = _ns(rows)
        hi = 210.0
        does = f"{label} switching with the mesh: " + _case_does(f, case, a, hi)
        needs = (f"a stable orbit on all of {a:.1f}–{hi:.0f}: the Neimark–Sacker point at "
                 f"{ns[0]['paper']:.1f} moved beyond {hi:.0f}, or locked windows covering "
                 f"the torus's interval" if ns else f"a stable orbit up to {hi:.0f}")
        return does, needs

    def c2(f, v):
        br, rows = f.cases[case]
        a, b = _range(f, br)
        ns = _ns(rows)
        does = f"{label} switching with the mesh: " + _case_does(f, case, a, b)
        does += ("; no period-4 branch is continued for this case (the basins are "
                 "computed for the baseline)")
        ang = [abs(np.angle(r["event"].multipliers_per_mesh_period[0])) / (2 * np.pi)
               for r in ns]
        need13 = (", ".join(f"{pp}/{q}" for q in (9, 13) for pp, _ in
                            scenario.rationals_between(min(ang), max(ang), q))
                  if ang else "")
        mu, _ = _max_mu_at(br, b / f.ref)
        needs = ("a stable period-4 orbit over the paper's 4-point band, wide p/9 and p/13 "
                 "locking windows on a torus over the 9- and 13-point bands"
                 + (f" (between this branch's Neimark–Sacker angles: {need13})"
                    if need13 else "")
                 + f", and a divergence at 272, for which (as for B7) no multiplier leaves "
                 f"the unit circle (largest per mesh period at {b:.1f}: {mu:.4f})")
        return does, needs

    def c3(f, v):
        br, rows = f.cases[case]
        boundary = 210.0 if case == "coulomb" else 201.0
        return _exponent_story(f, br, rows, boundary, f"{label} switching with the mesh: ")

    def c4(f, v):
        br, rows = f.cases[case]
        a, b = _range(f, br)
        share = _stable_share(f, br, a, b)
        return (f"the passage time in that range makes the friction aperiodic with the "
                f"mesh, so no branch is continued there; with {label} switching with the "
                f"mesh the period-1 branch is stable on {100 * share:.0f}% of "
                f"{a:.1f}–{b:.1f} ({_iv_text(_intervals(f, br, a, b))})",
                "no stable orbit on the whole range: every orbit unstable, where the "
                f"mesh-synchronous case has a stable period-1 orbit on {100 * share:.0f}% "
                "of it")
    return c1, c2, c3, c4


_C = _friction("coulomb", "Coulomb friction")
_S = _friction("smoothed", "smoothed Coulomb friction")


def _r1(f, v):
    parts = []
    for w in perturbation_study.SECTION_OMEGAS:
        mu, st = _max_mu_at(f.sc.branch, w / f.ref)
        if st is None:
            continue
        parts.append(f"{w:g}: {'stable' if st else 'unstable'} period-1 orbit, "
                     f"|mu| = {mu:.3f}")
    return ("the small perturbations act near these orbits of the period-1 branch "
            "(largest multiplier per mesh period): " + "; ".join(parts)
            + "; a stable orbit damps them by |mu| per mesh period",
            "the attractors to change under perturbations of this size")


def _r2(f, v):
    w = perturbation_study.SPECTRUM_OMEGA
    ns = _ns(f.rows)
    fm = w / f.ref / (2 * np.pi)
    if not ns:
        return f"at {w:g} the mesh frequency is {fm:.3f} per unit time", ""
    turns = scenario.ns_turns(f.rows)
    return (f"at {w:g} the period-1 orbit is {abs(w - ns[0]['paper']):.1f} from its "
            f"Neimark–Sacker point ({ns[0]['paper']:.1f}, angle {turns:.4f} turns per mesh "
            f"period): beside the mesh frequency f_m = {fm:.3f} per unit time and its "
            f"harmonics, the torus adds (1 - {turns:.4f}) f_m = {(1 - turns) * fm:.3f} and "
            f"{turns:.4f} f_m = {turns * fm:.3f}",
            "the same spectral lines in both runs")


def _r3(f, v):
    br = f.sc.branch
    near = np.abs(np.max(np.abs(br.multipliers_per_mesh_period), axis=1) - 1.0) < 0.01
    w = br.values * f.ref
    span = (f"between {w[near].min():.1f} and {w[near].max():.1f}" if near.any()
            else "nowhere")
    folds = scenario.of_kind(f.rows, "fold")
    return ("the structure that the noise hides is the period-1 branch with its folds ("
            + ", ".join(f"{r['paper']:.1f}" for r in folds) + ") and its torus; the "
            f"largest multiplier per mesh period is within 1% of the unit circle at "
            f"{100 * near.mean():.0f}% of the branch's points ({span}), where a "
            f"perturbation decays slowly and can cross to the coexisting orbit",
            "a noise band as wide as the structure")


def _x1(f, v):
    folds = scenario.of_kind(f.rows, "fold")
    ns = _ns(f.rows)
    does = "in bifurcation terms the safe limits are "
    parts = []
    if folds:
        parts.append(f"a unique stable period-1 orbit below the first fold at "
                     f"{folds[0]['paper']:.1f}")
    if ns:
        parts.append(f"a stable period-1 orbit (with hysteresis) up to the first "
                     f"Neimark–Sacker point at {ns[0]['paper']:.1f}")
    does += "; ".join(parts) or "none found"
    if len(ns) >= 2:
        does += (f"; the paper's 213 lies in the torus and chaos interval "
                 f"{ns[0]['paper']:.1f}–{ns[-1]['paper']:.1f}")
    return does, "a first loss of stability at 213"


EXPLAIN = {"B1": _b1, "B2": _b2, "B3": _b3, "B4": _b4, "B5": _b5, "B6": _b6, "B7": _b7,
           "B8": _b8, "K1": _k1, "K2": _k2, "K3": _k3, "C1": _C[0], "C2": _C[1],
           "C3": _C[2], "C4": _C[3], "S1": _S[1], "S2": _S[2], "S3": _S[3], "R1": _r1,
           "R2": _r2, "R3": _r3, "X1": _x1}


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
        does, needs = EXPLAIN[v.id](f, v)
        out.append(Explanation(v.id, does[0].upper() + does[1:] + ".",
                               (needs[0].upper() + needs[1:] + ".")
                               if v.verdict == claims.N else ""))
    return out
