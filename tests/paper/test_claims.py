"""The claims' registry and each claim's rule on synthetic diagrams with known verdicts
(nothing here integrates: the claims read a fake of :class:`claims.Inputs`)."""

import dataclasses
import re
from types import SimpleNamespace

import numpy as np
import pytest

from gearmodel.paper import claims, study
from gearmodel.dynamics import Regime

R, Q, N, U = claims.R, claims.Q, claims.N, claims.U
P1, P4, P9, P13 = (Regime("period-1", 1, 1), Regime("period-n", 4, 4),
                   Regime("period-n", 9, 9), Regime("period-n", 13, 13))
QP, CH, DV = (Regime("quasi-periodic", 0, 64), Regime("chaotic", 0, 64),
              Regime("diverged", 0, 0))

#: the claims of /work/shared/paper-claims.md (id -> section), in the paper's order
PAPER_CLAIMS = {**{f"B{i}": "3.1" for i in range(1, 9)},
                **{k: "3.2" for k in ("K1", "K2", "K3")},
                **{k: "3.3" for k in ("C1", "C2", "C3", "C4", "S1", "S2", "S3")},
                **{k: "3.4" for k in ("R1", "R2", "R3")}, "X1": "4"}

#: the paper's axis of the synthetic diagrams: no grid point on a claimed boundary
W = np.arange(100.25, 300.0, 0.5)


def paper(segments=(), default=P1, amp=1.0, w=W):
    """A diagram on the paper's axis ``w`` (omega_ref = 1): ``default`` everywhere, then
    each (lo, hi, regime) of ``segments`` over lo <= w <= hi (later ones win); exponent
    0.05 where chaotic, NaN where diverged, -0.01 elsewhere; |x10| up to ``amp``."""
    w = np.asarray(w, float)
    regs = [default] * w.size
    for lo, hi, r in segments:
        for j in np.flatnonzero((w >= lo) & (w <= hi)):
            regs[j] = r
    lam = np.array([0.05 if r.label == "chaotic" else np.nan if r.label == "diverged"
                    else -0.01 for r in regs])
    points = np.zeros((w.size, 2, 10))
    points[:, 0, 9] = amp
    bif = SimpleNamespace(omega=w, diverged=np.array([r.label == "diverged" for r in regs]),
                          points=points)
    return study.Diagram("synthetic", bif, SimpleNamespace(lam=lam), regs, 1.0)


def fake_relabel(d, check):
    """The relabelling of :mod:`gearmodel.paper.tori` as the helpers agreed it (IFACE):
    a "quasi-periodic" regime not confirmed becomes "aperiodic (unresolved)"."""
    regs = [Regime("aperiodic (unresolved)", 0, r.n_distinct)
            if r.label == "quasi-periodic" and not c else r
            for r, c in zip(d.regimes, check.confirmed)]
    return dataclasses.replace(d, regimes=regs)


@pytest.fixture(autouse=True)
def tori_module(monkeypatch):
    """The torus check's module: the real one where it exists, else a stand-in with the
    agreed ``relabel`` (the rules' tests judge under rules with confirmed tori)."""
    import importlib
    import sys
    import types

    import gearmodel.paper
    try:
        return importlib.import_module("gearmodel.paper.tori")
    except ImportError:
        mod = types.ModuleType("gearmodel.paper.tori")
        mod.relabel = fake_relabel
        monkeypatch.setitem(sys.modules, "gearmodel.paper.tori", mod)
        monkeypatch.setattr(gearmodel.paper, "tori", mod, raising=False)
        return mod


class FakeInputs:
    """The claims' inputs from a dict case -> diagram (``default`` for the others), and the
    section-3.4 measurements as given; records which (case, kind) was asked for. Its torus
    check confirms every quasi-periodic frequency, except those of the cases in
    ``unconfirmed`` (none confirmed there)."""

    def __init__(self, diagrams=None, default=None, ref=81.65, sections=None, spectra=None,
                 structure=None, unconfirmed=()):
        self.diagrams, self.default, self.ref = diagrams or {}, default, ref
        self._sections, self._spectra, self._structure = sections, spectra, structure or {}
        self.unconfirmed = set(unconfirmed)
        self.quick = True
        self.asked = []
        self.checked = []

    def torus_check(self, case, kind="main"):
        self.checked.append((case, kind))
        qp = np.array([r.label == "quasi-periodic" for r in self.diagram(case, kind).regimes])
        self.asked.pop()                   # the check's own look at the diagram
        ok = qp & (case not in self.unconfirmed)
        nan = np.full(qp.size, np.nan)
        return SimpleNamespace(confirmed=ok, unresolved=qp & ~ok, rho_n=nan, rho_2n=nan,
                               tol=1e-3)

    def diagram(self, case, kind="main"):
        self.asked.append((case, kind))
        return self.diagrams.get(case, self.default if self.default is not None else paper())

    def compare_sections(self):
        return self._sections

    def spectra(self):
        return self._spectra

    def structure(self, case):
        return self._structure[case]


def verdict(cid, rules=claims.BOOK, **inputs):
    """The verdict of claim ``cid`` on FakeInputs(**inputs) under ``rules``."""
    return claims.judge(claims.CLAIMS[cid], FakeInputs(**inputs), rules)


# the registry ----------------------------------------------------------------------------
def test_registry_covers_exactly_the_papers_22_claims_in_order():
    assert list(claims.CLAIMS) == list(PAPER_CLAIMS)
    assert len(claims.CLAIMS) == 22
    assert {c.id: c.section for c in claims.CLAIMS.values()} == PAPER_CLAIMS
    assert all(cid == c.id for cid, c in claims.CLAIMS.items())


def test_a_registration_holds_the_values_judged_at_and_the_search_section():
    baseline = {"k_w": 0.0, "bearing": 1.1, "e_v": 0.05, "sampling": "exact"}
    assert claims.JUDGED_AT == {
        **{f"B{i}": baseline for i in range(1, 9)},
        "K1": {"k_w": 0.248, "kw_mode": "amplitude"},
        "K2": {"k_w": 0.248, "kw_mode": "amplitude"},
        "K3": {"k_w_large": 0.32, "kw_mode": "amplitude"},
        **{c: {"mu0": 0.05, "t_pass": 0.0} for c in ("C1", "C2", "C3", "C4")},
        **{c: {"mu0": 0.05, "kappa": 50.0, "t_pass": 0.0} for c in ("S1", "S2", "S3")},
        "R1": {"seed": 20240611}, "R2": {"seed": 20240611},
        "R3": {"seed": 20240611, "sigma_F_small": 0.01, "sigma_F_large": 0.12},
        "X1": baseline}
    assert all(claims.CLAIMS[cid].judged_at is at for cid, at in claims.JUDGED_AT.items())


def test_the_search_sections_are_the_registrys():
    from gearmodel.paper import readings as search
    assert search.SECTIONS == {"3.1": ("B1", "B2", "B3", "B4", "B5", "B6", "B7", "B8", "X1"),
                               "3.2": ("K1", "K2", "K3"),
                               "3.3": ("C1", "C2", "C3", "C4", "S1", "S2", "S3")}
    assert search.SECTIONS == claims.SEARCH_SECTIONS


def test_evaluate_loops_over_the_registry(monkeypatch):
    fake = FakeInputs(sections=[dict(w_paper=110.0, regime="period-1", shift=0.01)],
                      spectra=dict(same_peaks=True, fluct_clean=1.0, fluct_perturbed=2.0,
                                   peaks_clean=[1.0], peaks_perturbed=[1.0]),
                      structure={"sigmaF_0.01": 0.01, "sigmaF_0.12": 0.3})
    monkeypatch.setattr(claims, "Inputs", lambda quick: fake)
    out = claims.evaluate(quick=True)
    assert [v.id for v in out] == list(PAPER_CLAIMS)
    assert [v.claim for v in out] == [c.claim for c in claims.CLAIMS.values()]
    assert [v.id for v in claims.evaluate(True, sections=("3.2", "4"))] == ["K1", "K2", "K3",
                                                                            "X1"]
    (k3,) = [v for v in claims.evaluate(True, ("3.2",), ran={"k_w_large": 0.4})
             if v.id == "K3"]
    assert k3.evidence.startswith("**Judged at the paper's k_w_large = 0.32; you ran "
                                  "k_w_large = 0.4.** ")


# each claim's rule -----------------------------------------------------------------------
BASELINE = [(163.3, 186.5, P4), (186.5, 188, P4), (188, 190, P9), (190, 213, P9),
            (213, 240, CH), (240, 264.7, QP), (264.7, 300, DV)]


@pytest.mark.parametrize("cid", ["B1", "B2", "B3", "B4", "B5", "B6", "B7"])
def test_baseline_claims_on_the_papers_own_diagram_are_reproduced(cid):
    v = verdict(cid, diagrams={"baseline": paper(BASELINE)})
    assert v.verdict == R, v.evidence
    assert (v.id, v.section) == (cid, "3.1")


@pytest.mark.parametrize("cid, regime", [("B1", QP), ("B2", QP), ("B3", P1), ("B4", QP),
                                         ("B5", QP), ("B6", CH), ("B7", QP)])
def test_baseline_claims_on_a_contrary_diagram_are_not_reproduced(cid, regime):
    assert verdict(cid, diagrams={"baseline": paper(default=regime)}).verdict == N


def test_b1_says_where_the_fit_comes_from():
    v = verdict("B1", diagrams={"baseline": paper(BASELINE)}, ref=81.65)
    assert "first period-4 orbit is at w = 163.8" in v.evidence
    assert "omega_ref = 81.65 (agreement of this boundary is by construction)" in v.evidence
    v = verdict("B1", diagrams={"baseline": paper()}, ref=97.43)
    assert "no period-4 orbit on this grid" in v.evidence and "default 97.43" in v.evidence


def test_b3_not_checkable_without_a_frequency_in_the_interval():
    w = np.concatenate([np.arange(100.25, 186, 0.5), np.arange(191.0, 300.0)])
    assert verdict("B3", diagrams={"baseline": paper(w=w)}).verdict == U


def test_exponent_claims():
    chaos_above = lambda b: paper([(b, 300, CH)])  # noqa: E731
    for cid, case, b in (("B8", "baseline", 213), ("C3", "coulomb", 210),
                         ("S2", "smoothed", 201)):
        assert verdict(cid, diagrams={case: chaos_above(b)}).verdict == R, cid
        assert verdict(cid, diagrams={case: paper()}).verdict == N, cid
        # half of the range above chaotic
        half = paper([(b + (300 - b) / 2, 300, CH)])
        assert verdict(cid, diagrams={case: half}).verdict == Q, cid


def test_k1_amplitude_and_onset():
    base = paper([(213, 300, CH)], amp=1.0)
    near = paper([(200, 300, CH)], amp=2.0)
    assert verdict("K1", diagrams={"baseline": base, "kw_0.248": near}).verdict == R
    early = paper([(180, 300, CH)], amp=2.0)       # earlier, but not near 200
    assert verdict("K1", diagrams={"baseline": base, "kw_0.248": early}).verdict == Q
    smaller = paper([(200, 300, CH)], amp=0.5)     # earlier, smaller amplitude
    assert verdict("K1", diagrams={"baseline": base, "kw_0.248": smaller}).verdict == N


def test_k2_is_the_worst_of_its_parts():
    good = [(200, 215, CH), (215, 239, QP), (239, 300, DV)]
    assert verdict("K2", diagrams={"kw_0.248": paper(good)}).verdict == R
    no_div = [(200, 215, CH), (215, 300, QP)]
    assert verdict("K2", diagrams={"kw_0.248": paper(no_div)}).verdict == N
    half_chaos = [(207.5, 215, CH), (215, 239, QP), (239, 300, DV)]
    assert verdict("K2", diagrams={"kw_0.248": paper(half_chaos)}).verdict == Q


def test_chaos_everywhere_claims_read_the_chaotic_fraction():
    for cid, case, kind in (("K3", "kw_0.32", "main"), ("C4", "coulomb_t0.0795", "tpass"),
                            ("S3", "smoothed_t0.0759", "tpass")):
        fake = FakeInputs(diagrams={case: paper(default=CH)})
        assert claims.judge(claims.CLAIMS[cid], fake).verdict == R
        assert fake.asked == [(case, kind)], cid
        assert verdict(cid, diagrams={case: paper()}).verdict == N
        assert verdict(cid, diagrams={case: paper([(200, 300, CH)])}).verdict == Q
        # chaos where the exponent exists, divergence elsewhere: diverged frequencies
        # are left out of the fraction (study.chaotic_fraction)
        v = verdict(cid, diagrams={case: paper([(100, 200, CH)], default=DV)})
        assert v.verdict == R and "at 100% of the grid" in v.evidence


def test_c1_reads_the_passage_time_sweep():
    fake = FakeInputs(diagrams={"coulomb_t0.054": paper([(210, 300, CH)])})
    assert claims.judge(claims.CLAIMS["C1"], fake).verdict == R
    assert ("coulomb_t0.054", "tpass") in fake.asked
    assert verdict("C1", diagrams={"coulomb_t0.054": paper(default=CH)}).verdict == N


@pytest.mark.parametrize("cid, case, b4, b9, bqp, b13", [
    ("C2", "coulomb", 186.5, 203, 210, 230), ("S1", "smoothed", 182, 201, 201, 229)])
def test_sequence_claims(cid, case, b4, b9, bqp, b13):
    seq = [(163.3, b4, P4), (190, b9, P9), (bqp, b13, QP), (b13, 272, P13), (272, 300, DV)]
    assert verdict(cid, diagrams={case: paper(seq)}).verdict == R
    one_wrong = seq[:3] + [(b13, 272, QP), (272, 300, DV)]
    assert verdict(cid, diagrams={case: paper(one_wrong)}).verdict == Q
    assert verdict(cid, diagrams={case: paper(default=CH)}).verdict == N


@pytest.mark.parametrize("shift, expected", [(0.05, R), (0.2, Q), (0.5, N)])
def test_r1_largest_spread(shift, expected):
    sections = [dict(w_paper=110.0, regime="period-1", shift=0.01),
                dict(w_paper=200.0, regime="period-9", shift=shift)]
    v = verdict("R1", sections=sections)
    assert v.verdict == expected
    assert f"w = 200: period-9 -> spread {shift:.3f} of the attractor size" in v.evidence


@pytest.mark.parametrize("same, more, v1, v2", [(True, True, R, R), (True, False, Q, N),
                                               (False, True, Q, N), (False, False, N, N)])
def test_r2_peaks_and_fluctuation(same, more, v1, v2):
    sp = dict(same_peaks=same, fluct_clean=1.0, fluct_perturbed=2.0 if more else 0.5,
              peaks_clean=[0.3], peaks_perturbed=[0.3])
    assert verdict("R2", claims.V1, spectra=sp).verdict == v1
    v = verdict("R2", spectra=sp)
    assert v.verdict == v2
    assert [(label, part) for label, part, _ in v.parts] == [
        ("same trend", R if same else N), ("more fluctuation", R if more else N)]


@pytest.mark.parametrize("sd, expected", [(0.25, R), (0.125, Q), (0.1, N)])
def test_r3_structure_rule(sd, expected):
    v = verdict("R3", structure={"sigmaF_0.01": 0.01, "sigmaF_0.12": sd})
    assert v.verdict == expected and f"{4 * sd:.2f} (sd 0.12)" in v.evidence


@pytest.mark.parametrize("onset, expected", [(213, R), (240, Q), (280, N)])
def test_x1_onset_of_sustained_chaos(onset, expected):
    v = verdict("X1", diagrams={"baseline": paper([(onset, 300, CH)])})
    assert v.verdict == expected, v.evidence


# the thresholds of RULES are the ones applied ---------------------------------------------
def _interval(k_inside, run_outside=0, start_outside=110.5):
    """A grid of 200 points, k of the 100 in [0, 100] chaotic, and ``run_outside``
    consecutive chaotic points from ``start_outside``."""
    w = np.arange(0.5, 200.0)
    regs = [P1] * 200
    for j in range(k_inside):
        regs[2 * j if k_inside <= 50 else j] = CH
    j0 = int(start_outside - 0.5)
    for j in range(j0, j0 + run_outside):
        regs[j] = CH
    return SimpleNamespace(paper_omega=w, regimes=regs)


def test_interval_thresholds():
    assert "f >= 0.7 reproduced; 0.25 <= f < 0.7" in claims.RULES["interval"]
    assert ">= 5 consecutive grid points within 25 axis units" in claims.RULES["interval"]
    rule = lambda d: claims.interval_claim(d, 0, 100, lambda r: r.label == "chaotic",  # noqa: E731
                                           "chaos")[0]
    assert rule(_interval(70)) == R and rule(_interval(69)) == Q
    assert rule(_interval(25)) == Q and rule(_interval(24)) == N
    old = lambda d: claims.interval_claim(d, 0, 100, lambda r: r.label == "chaotic",  # noqa: E731
                                          "chaos", claims.V1)[0]
    assert old(_interval(0, 5, 110.5)) == Q           # 5 in a row within 25 units
    assert old(_interval(0, 4, 110.5)) == N           # 4 are not enough
    assert old(_interval(0, 5, 130.5)) == N           # too far from the interval
    # the book's (V2): a band beside a box that never shows the regime earns nothing;
    # one chaotic point inside the box and the band counts again
    assert rule(_interval(0, 5, 110.5)) == N
    assert rule(_interval(1, 5, 110.5)) == Q and rule(_interval(1, 4, 110.5)) == N


def _exponent(f_below, f_above):
    w = np.arange(0.5, 200.0)
    lam = np.full(200, -0.01)
    lam[:round(100 * (1 - f_below))] = 0.05
    lam[100:100 + round(100 * f_above)] = 0.05
    return SimpleNamespace(paper_omega=w, curve=SimpleNamespace(lam=lam))


def test_exponent_thresholds():
    assert "both >= 0.7 reproduced; both >= 0.4 reproduced qualitatively" in \
        claims.RULES["exponent"]
    rule = lambda fb, fa: claims.exponent_claim(_exponent(fb, fa), 100)[0]  # noqa: E731
    assert rule(0.7, 0.7) == R and rule(0.69, 0.7) == Q and rule(0.7, 0.69) == Q
    assert rule(0.4, 0.4) == Q and rule(0.39, 0.9) == N and rule(0.9, 0.39) == N


def test_divergence_threshold():
    assert ">= 70% of the interval diverges" in claims.RULES["divergence"]
    for k, expected in ((70, R), (69, N)):
        w = np.arange(0.5, 100.0)
        regs = [DV] * k + [P1] * (100 - k)
        d = SimpleNamespace(paper_omega=w, regimes=regs,
                            bif=SimpleNamespace(diverged=np.array([r is DV for r in regs])))
        assert claims.divergence_claim(d, 0)[0] == expected


def test_structure_thresholds():
    assert ">= 1 reproduced" in claims.RULES["structure"]
    assert ">= 0.5 reproduced qualitatively" in claims.RULES["structure"]
    for sd, expected in ((0.25, R), (0.2499, Q), (0.125, Q), (0.1249, N)):
        assert verdict("R3", structure={"sigmaF_0.01": 0.0,
                                        "sigmaF_0.12": sd}).verdict == expected


def test_the_inputs_compute_each_section_3_4_result_once(monkeypatch):
    # the robustness table judges R1-R3 at every combination of thresholds: the inputs
    # serve the same results again instead of recomputing them
    from gearmodel.paper import perturbation as ps
    calls = []
    # the book's settings reach the measurements (ps.BOOK, no variant)
    seen = []
    monkeypatch.setattr(ps, "compare_sections",
                        lambda q, r, numerics: seen.append(numerics) or calls.append("c")
                        or [1])
    monkeypatch.setattr(ps, "spectra",
                        lambda q, r, numerics: seen.append(numerics) or calls.append("s")
                        or {"a": 1})
    monkeypatch.setattr(ps, "structure", lambda q, case: calls.append(case) or 0.5)
    inp = claims.Inputs.__new__(claims.Inputs)         # no diagrams needed
    inp.quick, inp.ref, inp._memo, inp.variant = True, 97.43, {}, None
    for _ in range(3):
        assert inp.compare_sections() == [1] and inp.spectra() == {"a": 1}
        assert inp.structure("sigmaF_0.01") == inp.structure("sigmaF_0.12") == 0.5
    assert sorted(calls) == ["c", "s", "sigmaF_0.01", "sigmaF_0.12"]
    assert seen == [ps.BOOK, ps.BOOK]


# the rules as one value ------------------------------------------------------------------
def test_the_books_rules():
    b = claims.Rules()
    assert b == claims.BOOK == claims.V2 and b.version == "V2"
    assert (b.reproduced, b.qualitative, b.qualitative_interval) == (0.7, 0.4, 0.25)
    assert (claims.REPRODUCED, claims.QUALITATIVE, claims.QUALITATIVE_INTERVAL) == \
        (0.7, 0.4, 0.25)
    assert b.chaos == study.CHAOS_THRESHOLD        # one definition, the study's
    assert b.describe() == claims.RULES
    with pytest.raises(dataclasses.FrozenInstanceError):
        b.reproduced = 0.5
    moved = b.replace(reproduced=0.8, nearby_run=7)
    assert "f >= 0.8 reproduced" in moved.describe()["interval"]
    assert ">= 7 consecutive grid points" in moved.describe()["interval"]
    assert ">= 80% of the interval diverges" in moved.describe()["divergence"]


@pytest.mark.parametrize("field, value, message", [
    ("reproduced", 1.5, "reproduced must be in (0, 1]"),
    ("reproduced", 0.0, "reproduced must be in (0, 1]"),
    ("qualitative", -0.1, "qualitative must be in (0, 1]"),
    ("qualitative_interval", 2, "qualitative_interval must be in (0, 1]"),
    ("chaos", 0.0, "chaos must be > 0"),
    ("chaos", float("nan"), "chaos must be a finite number"),
    ("nearby_margin", -1.0, "nearby_margin must be >= 0"),
    ("nearby_run", 0, "nearby_run must be an integer >= 1"),
    ("nearby_run", 2.5, "nearby_run must be an integer >= 1"),
    ("sequence_misses", -1, "sequence_misses must be an integer >= 0"),
    ("onset_within", 0, "onset_within must be > 0"),
    ("spread_qualitative", "0.3", "spread_qualitative must be a finite number"),
    ("band_reproduced", True, "band_reproduced must be a finite number"),
    ("qualitative", 0.8, "qualitative must be <= reproduced"),
    ("limit_reproduced", 0.2, "limit_reproduced must be <= limit_qualitative"),
])
def test_rules_reject_invalid_values_naming_the_field(field, value, message):
    with pytest.raises(ValueError, match=re.escape(message)):
        claims.Rules(**{field: value})
    with pytest.raises(ValueError, match=re.escape(message)):
        claims.BOOK.replace(**{field: value})


def test_other_rules_change_the_verdicts_where_they_must():
    # period-4 at 30 of the 46 grid points in (163.3, 186.5): 65 %
    d = paper([(163.3, 178.3, P4)])
    inp = FakeInputs({"baseline": d, "kw_0.32": paper(default=CH)})
    book = {v.id: v.verdict for v in claims.judge_all(inp, ids=("B2", "K3"))}
    assert book == {"B2": Q, "K3": R}
    lower = claims.judge_all(inp, claims.Rules(reproduced=0.6), ids=("B2", "K3"))
    assert [v.verdict for v in lower] == [R, R]
    # the exponent 0.05 of the synthetic chaos is below a chaos threshold of 0.06
    above = claims.judge_all(inp, claims.Rules(chaos=0.06), ids=("B2", "K3"))
    assert [v.verdict for v in above] == [Q, N]
    assert "lambda > 0.06 at 0% of the grid" in above[1].evidence
    # the margins of single claims: R1's spread, R3's band, X1's limit, K1's onset
    sections = [dict(w_paper=200.0, regime="period-9", shift=0.2)]
    assert verdict("R1", sections=sections).verdict == Q
    assert claims.judge(claims.CLAIMS["R1"], FakeInputs(sections=sections),
                        claims.Rules(spread_reproduced=0.25)).verdict == R
    x1 = FakeInputs({"baseline": paper([(240, 300, CH)])})
    assert claims.judge(claims.CLAIMS["X1"], x1).verdict == Q
    assert claims.judge(claims.CLAIMS["X1"], x1, claims.Rules(limit_qualitative=0.1)).verdict == N


def test_evaluate_judges_under_the_books_rules(monkeypatch):
    d = paper([(163.3, 178.3, P4)])
    monkeypatch.setattr(claims, "Inputs", lambda quick: FakeInputs({"baseline": d}))
    (b2,) = [v for v in claims.evaluate(True, ("3.1",)) if v.id == "B2"]
    assert b2.verdict == Q
    assert "judged" not in b2.evidence


def test_robustness_builds_rules_values():
    from gearmodel.paper.claims import robustness
    assert robustness.rules_at(0.7, 0.4, study.CHAOS_THRESHOLD) == claims.BOOK
    r = robustness.rules_at(0.6, 0.5, 5e-3)
    assert (r.reproduced, r.qualitative, r.chaos) == (0.6, 0.5, 5e-3)
    assert r.qualitative_interval == 0.25 * 0.5 / 0.4
    assert r.replace(reproduced=0.7, qualitative=0.4, qualitative_interval=0.25,
                     chaos=2e-3) == claims.BOOK


# --- the sentences chapters 5 and 8 open with and the scorecard's caption ---

def _verdict(cid, verdict, n_spans=0, case="baseline"):
    span = SimpleNamespace(diagram=SimpleNamespace(case=case))
    return SimpleNamespace(id=cid, verdict=verdict, spans=(span,) * n_spans)


def test_scorecard_opening_counts_the_verdicts():
    from gearmodel.paper.claims import report
    vs = [_verdict("B1", R), _verdict("B2", Q), _verdict("R1", N), _verdict("R2", N)]
    assert report.opening(vs) == (
        "Of the paper's 4 claims the model reproduces 1, reproduces 1 qualitatively and "
        "does not reproduce 2; 0 cannot be checked. The claims not reproduced are R1 and R2.")
    assert report.opening([_verdict("B1", R), _verdict("X1", U)]) == (
        "Of the paper's 2 claims the model reproduces 1, reproduces 0 qualitatively and "
        "does not reproduce 0; 1 cannot be checked. Every claim holds at least qualitatively.")


def test_scorecard_caption_from_the_spans():
    from gearmodel.paper.claims import report
    vs = [_verdict("B1", R, 2), _verdict("K1", Q, 1, "kw_0.248"), _verdict("R2", N)]
    text = report.scorecard_caption(vs)
    assert text.startswith("The paper's claims judged on 2 bifurcation diagrams of the model")
    assert "the 3 boxes above it" in text
    assert text.endswith("The 1 claim about no interval of a diagram (R2) is listed under "
                         "the rows.")
    one = report.scorecard_caption([_verdict("B1", R, 1)])
    assert "judged on 1 bifurcation diagram of the model" in one and "listed" not in one


def test_perturbation_opening_follows_the_facts():
    from gearmodel.paper import perturbation_text as ptext
    rows = [dict(w_paper=110.0, shift=0.012), dict(w_paper=200.0, shift=0.034)]
    sp = dict(same_peaks=True, fluct_clean=0.10, fluct_perturbed=0.50)
    assert ptext.opening(rows, sp, (0.01, 0.12), (0.02, 0.30)) == (
        "With the paper's random perturbations the Poincaré points stay within "
        "0.012–0.034 of the orbit size of the unperturbed section at 2 of the paper's 2 "
        "frequencies. The spectrum of $x_{10}$ at ω = 175 keeps its three peaks; the noise "
        "raises the bin-to-bin fluctuation of its logarithm from 0.10 to 0.50. A load "
        "perturbation of standard deviation 0.01 spreads the section by 0.02 of the "
        "diagram's structure, one of 0.12 by 0.30.")
    rows[1] = dict(w_paper=200.0, shift=np.inf)
    sp = dict(same_peaks=False, fluct_clean=0.40, fluct_perturbed=0.20)
    text = ptext.opening(rows, sp, (0.01, 0.2), (0.05, 0.5))
    assert "at 1 of the paper's 2 frequencies (the run diverged at ω = 200)." in text
    assert "moves its peaks; the noise lowers" in text and "one of 0.2 by 0.50." in text
