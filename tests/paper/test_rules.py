"""The rules fixed in advance: for every kind of rule a synthetic diagram that must give
"reproduced", one that must give "not reproduced" and the case at the threshold; for every
mend of V2 an input on which V1 gives the old verdict and V2 the new one; the inputs
wrapped for confirmed tori; the versions in words; the scorecard's columns."""

import re
import sys
import types
from types import SimpleNamespace as NS

import numpy as np
import pytest

from gearmodel.dynamics import Regime
from gearmodel.paper import claims, study
from gearmodel.paper.claims import report
from gearmodel.paper.stability.result import ClaimStability
from tests.paper.test_claims import (CH, DV, P1, P4, P9, QP, FakeInputs, fake_relabel,  # noqa: F401
                                     paper, tori_module)

R, Q, N, U = claims.R, claims.Q, claims.N, claims.U
V1, V2 = claims.V1, claims.V2
A64 = Regime("aperiodic", 0, 64)          # an aperiodic cloud of 64 distinct points
A63 = Regime("chaotic", 0, 63)


def grid(regs, lam=None, w=None):
    """A diagram on the paper's axis 0.5, 1.5, ... (omega_ref = 1) with regimes ``regs``,
    exponents ``lam`` (default 0.05 where chaotic, NaN where diverged, -0.01 elsewhere)."""
    w = np.arange(0.5, len(regs)) if w is None else np.asarray(w, float)
    if lam is None:
        lam = [0.05 if r.label == "chaotic" else np.nan if r.label == "diverged" else -0.01
               for r in regs]
    bif = NS(omega=w, diverged=np.array([r.label == "diverged" for r in regs]),
             points=np.zeros((w.size, 2, 10)))
    return study.Diagram("synthetic", bif, NS(lam=np.asarray(lam, float)), list(regs), 1.0)


def chaos_box(k_in, run_out=0, start_out=110):
    """200 grid points, k_in of the 100 in [0, 100] chaotic (spread out), ``run_out``
    consecutive chaotic points from index ``start_out``."""
    regs = [P1] * 200
    for j in range(k_in):
        regs[2 * j if k_in <= 50 else j] = CH
    for j in range(start_out, start_out + run_out):
        regs[j] = CH
    return grid(regs)


def interval(d, rules=V2):
    return claims.interval_claim(d, 0, 100, lambda r: r.label == "chaotic", "chaos", rules)[0]


# each kind of rule: R, N and the threshold --------------------------------------------------
@pytest.mark.parametrize("rules", [V1, V2])
def test_interval_rule(rules):
    assert interval(chaos_box(100), rules) == R and interval(chaos_box(0), rules) == N
    assert interval(chaos_box(70), rules) == R and interval(chaos_box(69), rules) == Q
    assert interval(chaos_box(25), rules) == Q and interval(chaos_box(24), rules) == N
    assert interval(chaos_box(1, 5), rules) == Q and interval(chaos_box(1, 4), rules) == N


def test_exponent_rule():
    def d(f_below, f_above):
        lam = np.full(200, -0.01)
        lam[:round(100 * (1 - f_below))] = 0.05
        lam[100:100 + round(100 * f_above)] = 0.05
        return grid([P1] * 200, lam)
    rule = lambda fb, fa: claims.exponent_claim(d(fb, fa), 100)[0]  # noqa: E731
    assert rule(1.0, 1.0) == R and rule(0.0, 0.0) == N
    assert rule(0.7, 0.7) == R and rule(0.69, 0.7) == Q
    assert rule(0.4, 0.4) == Q and rule(0.39, 0.4) == N


def test_divergence_rule():
    rule = lambda k: claims.divergence_claim(grid([DV] * k + [P1] * (100 - k)), 0)[0]  # noqa: E731
    assert rule(100) == R and rule(0) == N
    assert rule(70) == R and rule(69) == N


def test_chaos_everywhere_rule():
    rule = lambda k: claims.chaos_everywhere_claim(  # noqa: E731
        grid([CH] * k + [P1] * (100 - k)), "t")[0]
    assert rule(100) == R and rule(0) == N
    assert rule(70) == R and rule(69) == Q and rule(40) == Q and rule(39) == N


def test_sequence_rule():
    parts = [(0, 20, lambda r: r.period == 1, "period-1"),
             (20, 40, lambda r: r.period == 4, "period-4"),
             (40, 60, lambda r: r.period == 9, "period-9")]

    def rule(regs):
        return claims.sequence_claim(grid(regs), parts, 80)[0]
    good = [P1] * 20 + [P4] * 20 + [P9] * 20 + [CH] * 20 + [DV] * 20
    assert rule(good) == R
    # two parts wrong (period-4 and period-9 gone): at the allowance of 2 misses
    assert rule([P1] * 20 + [CH] * 40 + [CH] * 20 + [DV] * 20) == Q
    # three parts wrong
    assert rule([CH] * 80 + [DV] * 20) == N


def count(regs, rules):
    return claims.count_claim(grid(regs), 0, len(regs), rules)


def test_count_rule():
    assert count([P4] * 5 + [P9] * 5, V2)[0] == R          # two settled counts
    assert count([P4] * 10, V2)[0] == N                     # one count
    # at the threshold: exactly two settled periodic orbits, different counts
    assert count([P4] + [A64] * 8 + [P9], V2)[0] == R
    v = count([P4] + [A64] * 9, V2)                         # one: no change can be seen
    assert v[0] == U and "fewer than two settled periodic orbits" in v[1]
    period33 = Regime("period-n", 33, 33)                   # longer than 32: not settled
    assert count([P4, period33], V2)[0] == U


def test_mend_b3_an_aperiodic_cloud_is_not_a_point_count():
    # the committed search's B3: counts [4, 63, 64], two of them clouds
    regs = [P4] * 3 + [A63] * 3 + [A64] * 3
    old, new = count(regs, V1), count(regs, V2)
    assert old[0] == R and "[4, 63, 64]" in old[1]
    assert new[0] == N and "[4]" in new[1] and "3 settled periodic orbits" in new[1]
    assert count([P4] * 3 + [A64] * 3 + [P9], V2)[0] == R   # the clouds are ignored


def test_spread_rule_of_r1():
    def v(shift):
        return claims.judge(claims.CLAIMS["R1"], FakeInputs(
            sections=[dict(w_paper=110.0, regime="period-1", shift=shift)])).verdict
    assert v(0.0) == R and v(0.9) == N
    assert v(0.0999) == R and v(0.1) == Q and v(0.2999) == Q and v(0.3) == N


def test_halves_of_r2():
    def r2(same, more, rules):
        sp = dict(same_peaks=same, fluct_clean=1.31, fluct_perturbed=1.31 + more,
                  peaks_clean=[0.3], peaks_perturbed=[0.3])
        return claims.judge(claims.CLAIMS["R2"], FakeInputs(spectra=sp), rules)
    assert r2(True, 0.5, V2).verdict == R and r2(False, -0.5, V2).verdict == N
    # at the threshold: the same fluctuation is not "more"
    assert [p[1] for p in r2(True, 0.0, V2).parts] == [R, N]
    # the mend: the book's own numbers (1.31 without, 0.74 with perturbation)
    old, new = r2(True, 0.74 - 1.31, V1), r2(True, 0.74 - 1.31, V2)
    assert old.verdict == Q and new.verdict == N
    assert [p[:2] for p in new.parts] == [("same trend", R), ("more fluctuation", N)]
    assert "not more with perturbation" in new.parts[1][2]


def test_band_rule_of_r3_with_the_rule_first_stated_beside():
    def r3(sd):
        return claims.judge(claims.CLAIMS["R3"], FakeInputs(
            structure={"sigmaF_0.01": 0.0, "sigmaF_0.12": sd}))
    assert r3(0.5).verdict == R and r3(0.0).verdict == N
    assert r3(0.25).verdict == R and r3(0.2499).verdict == Q
    assert r3(0.125).verdict == Q and r3(0.1249).verdict == N
    # both verdicts shown: the ratio 0.17 of the book was "not reproduced" as first stated
    v = r3(0.17)
    assert v.verdict == Q
    assert [p[1] for p in v.parts] == [Q, N]
    assert "first stated" in v.parts[1][0] and "0.17" in v.parts[1][2]
    assert [p[1] for p in r3(0.2).parts] == [Q, Q] and r3(0.5).parts[1][1] == R


# the mends of V2 on K2's box and B6 -------------------------------------------------------
def test_mend_k2_the_nearby_band_needs_the_regime_in_the_box():
    # chaos all over 215-240 (as the model), quasi-periodic just outside it
    kw = paper([(200, 215, CH), (215, 240, CH), (240.5, 250, QP), (250, 300, DV)])
    old = verdict_on("K2", {"kw_0.248": kw}, V1)
    new = verdict_on("K2", {"kw_0.248": kw}, V2)
    parts_old = [s.verdict for s in old.spans]
    parts_new = [s.verdict for s in new.spans]
    assert parts_old[1] == Q and parts_new[1] == N
    assert "at no grid point of the interval itself" in new.evidence


def verdict_on(cid, diagrams, rules, **kw):
    return claims.judge(claims.CLAIMS[cid], FakeInputs(diagrams=diagrams, **kw), rules)


def test_mend_b6_both_readings_the_torus_the_headline():
    # B6's box: period-1 at 55 %, no quasi-periodic point, quasi-periodic filling a run
    # beside the box: the nearby band made it "qualitatively"
    base = paper([(240, 253.3, P1), (253.3, 264.7, CH), (265, 275, QP)])
    old = verdict_on("B6", {"baseline": base}, V1)
    new = verdict_on("B6", {"baseline": base}, V2)
    assert old.verdict == Q and not old.parts
    assert [(p[0][:4], p[1]) for p in new.parts] == [("(ii)", N), ("(i) ", Q)]
    assert new.verdict == N and "reading (ii), a torus" in new.evidence
    # with 15 % quasi-periodic inside the box the band counts under both versions
    some = paper([(240, 253.3, P1), (253.3, 257, QP), (257, 264.7, CH), (265, 275, QP)])
    assert verdict_on("B6", {"baseline": some}, V2).verdict == Q
    # a period-1 box: reading (i) holds, the headline (ii) does not
    p1 = verdict_on("B6", {"baseline": paper()}, V2)
    assert (p1.verdict, p1.parts[1][1]) == (N, R)
    tor = verdict_on("B6", {"baseline": paper([(240, 264.7, QP)])}, V2)
    assert (tor.verdict, tor.parts[0][1], tor.parts[1][1]) == (R, R, N)


def test_mend_tori_quasi_periodic_only_where_confirmed():
    base = paper([(240, 264.7, QP)])
    assert verdict_on("B6", {"baseline": base}, V1, unconfirmed=("baseline",)).verdict == R
    new = verdict_on("B6", {"baseline": base}, V2, unconfirmed=("baseline",))
    assert new.verdict == N and "aperiodic (unresolved)" in new.evidence
    assert verdict_on("B6", {"baseline": base}, V2).verdict == R      # confirmed: holds


# the inputs wrapped for confirmed tori -----------------------------------------------------
def test_the_registry_relabels_through_the_torus_check(monkeypatch):
    calls = []

    def relabel(d, check):
        calls.append((d.case, tuple(check.confirmed), tuple(check.unresolved)))
        return fake_relabel(d, check)
    mod = types.ModuleType("gearmodel.paper.tori")
    mod.relabel = relabel
    import gearmodel.paper
    monkeypatch.setitem(sys.modules, "gearmodel.paper.tori", mod)
    monkeypatch.setattr(gearmodel.paper, "tori", mod, raising=False)
    d = grid([P1, QP, QP, CH])
    d = study.Diagram("baseline", d.bif, d.curve, d.regimes, 1.0)

    class Fake:
        ref = 1.0

        def __init__(self):
            self.checked = []

        def diagram(self, case, kind="main"):
            return d

        def torus_check(self, case, kind="main"):
            self.checked.append((case, kind))
            return NS(confirmed=np.array([False, True, False, False]),
                      unresolved=np.array([False, False, True, False]))
    fake = Fake()
    wrapped = claims.judged_on(fake, V2)
    assert claims.judged_on(fake, V1) is fake and claims.judged_on(wrapped, V2) is wrapped
    out = wrapped.diagram("baseline", "tpass")
    assert [r.label for r in out.regimes] == ["period-1", "quasi-periodic",
                                              "aperiodic (unresolved)", "chaotic"]
    assert wrapped.diagram("baseline", "tpass") is out              # relabelled once
    assert fake.checked == [("baseline", "tpass")]
    assert calls == [("baseline", (False, True, False, False), (False, False, True, False))]
    assert wrapped.ref == 1.0                                       # the rest delegated


# the versions and their words ---------------------------------------------------------------
def test_the_versions():
    assert V1.version == "V1" and claims.BOOK is V2 and V2.version == "V2"
    assert V1.mends(V2) == ("count", "nearby", "limit_cycle", "halves", "tori")
    assert (V1.count, V1.nearby, V1.limit_cycle, V1.halves, V1.tori) == (
        "any regime", "anywhere", "torus", "either half", "labelled")
    # the thresholds are the same: only the rule choices moved
    same = {f: getattr(V1, f) for f in ("reproduced", "qualitative", "chaos", "nearby_run")}
    assert same == {f: getattr(V2, f) for f in same}


def test_the_words_follow_the_choices():
    w1, w2 = V1.describe(), V2.describe()
    assert "only for a box whose own grid shows" in w2["interval"]
    assert "only for a box" not in w1["interval"]
    assert "settled periodic orbit" in w2["point count"] and "(any regime)" in w1["point count"]
    assert "conjunction" in w2["two halves"] and "one of the two holds" in w1["two halves"]
    assert "read both ways" in w2["limit cycle"] and "both ways" not in w1["limit cycle"]
    assert "confirmed by" in w2["quasi-periodic"] and "(not confirmed)" in w1["quasi-periodic"]
    assert "first stated" in w2["structure"]
    assert claims.RULES == w2


def test_a_version_by_its_name():
    assert claims.rules_of("V1") is V1 and claims.rules_of("V2") is V2
    with pytest.raises(ValueError, match="version must be one of V1, V2"):
        claims.rules_of("V0")


@pytest.mark.parametrize("field, value", [("count", "settled"), ("nearby", "near"),
                                          ("tori", True), ("version", "")])
def test_a_rule_choice_outside_its_values_is_refused(field, value):
    with pytest.raises(ValueError, match=re.escape(field)):
        V2.replace(**{field: value})


# the scorecard --------------------------------------------------------------------------------
def _v(cid, verdict, parts=()):
    return claims.Verdict(cid, "3.1", f"claim {cid}", verdict, f"evidence {cid}", (), parts)


def test_the_scorecard_columns_from_fakes():
    vs = [_v("B1", R), _v("R2", N, (("same trend", R, "x"), ("more fluctuation", N, "y")))]
    plain = report.markdown(vs).data
    assert "verdict (rules V2)" in plain.splitlines()[0]
    assert "same trend: reproduced; more fluctuation: not reproduced" in plain
    for col in ("stability", "flips it", "axis band", "before"):
        assert col not in plain.splitlines()[0]
    st = {"B1": ClaimStability(R, 17, 18, ("h/2",), False)}
    ax = {"R2": NS(fitted=N, best=N, best_at=97.7, never=True, n_axes=12),
          "B1": NS(fitted=Q, best=R, best_at=101.25, never=False, n_axes=12)}
    table = report.markdown(vs, stability=st, axis=ax,
                            before={"R2": (Q, "R2 judged as the conjunction")}).data
    head, _, b1, r2 = table.splitlines()
    assert all(c in head for c in ("stability", "flips it", "axis band",
                                   "before (rules V1)"))
    assert "17/18 settings, unsettled | h/2" in b1 and "| — | — |" in r2
    assert "at best reproduced (omega_ref = 101.25), over 12 axes" in b1
    assert "not reproduced under any of the 12 axes of the band" in r2
    assert "reproduced qualitatively: R2 judged as the conjunction" in r2
    assert report.markdown(vs, rules=V1).data.startswith(
        "| id | the paper's claim | verdict (rules V1)")


def test_the_stability_cell_follows_the_study_and_the_run():
    vs = [_v("B1", R)]
    same = {"B1": ClaimStability(R, 5, 6, ("h/2",), False, not_run=2)}
    cell = report.markdown(vs, stability=same).data.splitlines()[2]
    assert "| 5/6 settings, unsettled (2 not run) | h/2 |" in cell
    other = {"B1": ClaimStability(N, 6, 6, (), True)}
    cell = report.markdown(vs, stability=other).data.splitlines()[2]
    assert f"of the book's verdict {N}, not this run's: 6/6 settings, settled |" in cell


def test_the_version_sentence_follows_the_changes():
    t = report.version_text(V2, V1, {"R2": (Q, "x"), "B3": (R, "y")})
    assert t.startswith("The verdicts are judged under rules V2. Against rules V1 they mend:")
    assert t.endswith("2 verdicts change (B3 and R2): the table shows the one before and why.")
    assert report.version_text(V2, V1, {}).endswith("No verdict changes with them.")
    assert report.version_text(V1, V1) == "The verdicts are judged under rules V1."


def test_before_names_the_mend_that_moves_a_verdict():
    sp = dict(same_peaks=True, fluct_clean=1.31, fluct_perturbed=0.74, peaks_clean=[0.3],
              peaks_perturbed=[0.3])
    base = paper([(186.5, 188, P4), (188, 190, A64)])
    inp = FakeInputs({"baseline": base}, spectra=sp)
    out = claims.before(inp, ids=("B3", "R2", "B1"))
    assert out == {"B3": (R, claims.MENDS["count"]), "R2": (Q, claims.MENDS["halves"])}
