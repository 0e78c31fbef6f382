"""The search over readings: the design's balance and ranges, a reading's parameters, the
scores' bookkeeping, the settled verdicts on a synthetic result, the robustness of the
verdicts to the thresholds, and (slow) the committed result recomputed."""

import dataclasses
import json

import numpy as np
import pytest

from gearmodel.paper import claims, readings
from gearmodel.paper.claims import robustness
from gearmodel.model.params import GearParams
from tests.paper.test_claims import tori_module  # noqa: F401  (the torus check's module)


def test_design_is_seeded_balanced_and_in_range():
    a, b = readings.design(64, 7), readings.design(64, 7)
    assert a == b                                       # seeded
    assert a != readings.design(64, 8)
    assert a[0] == readings.defaults() and len(a) == 65   # the default reading first
    for d in readings.SPACE:
        vals = [r[d.name] for r in a[1:]]
        if isinstance(d, readings.Range):
            assert min(vals) >= d.lo and max(vals) <= d.hi
            # a scrambled Sobol prefix of 2^6 points puts one point in each 1/64 stratum
            # of every coordinate: in particular 32 below and 32 above the (log) middle
            mid = np.sqrt(d.lo * d.hi) if d.log else (d.lo + d.hi) / 2
            assert abs(sum(v < mid for v in vals) - 32) <= (1 if d.integer else 0)
        else:
            for lev, share in zip(d.levels, d.shares):
                assert sum(v == lev for v in vals) == round(64 * share)


def test_params_of_a_reading():
    assert readings.params(readings.defaults()) == GearParams.paper()
    r = dict(readings.defaults(), bearing=0.7, gamma_bearing=0.02, gamma_mesh=0.03,
             mesh_sign="literal", sampling="nearest")
    p = readings.params(r)
    assert (p.eta_px, p.eta_py, p.eta_gx, p.eta_gy) == (0.7,) * 4
    assert (p.gamma_px, p.gamma_gy, p.gamma_h1, p.gamma_h3) == (0.02, 0.02, 0.03, 0.03)
    assert p.mesh_sign == "literal" and p.sampling == "nearest"
    with pytest.raises(ValueError, match="unknown reading names"):
        readings.params({"bearings": 1.0})
    with pytest.raises(ValueError, match="mesh_sign must be one of"):
        readings.params({"mesh_sign": "printed"})
    with pytest.raises(ValueError, match=r"e_v must be in \[0.02, 0.5\]"):
        readings.params({"e_v": 0.9})


def test_case_changes_apply_on_top_of_a_reading():
    inp = object.__new__(readings.ReadingInputs)          # no diagrams computed
    inp.p = readings.params(dict(readings.defaults(), kw_mode="phase", mu0=0.3))
    p = readings.ReadingInputs.case_params(inp, "kw_0.32")
    assert (p.k_w, p.kw_mode) == (0.32, "phase")        # the reading's k_w mode is kept
    p = readings.ReadingInputs.case_params(inp, "coulomb_t0.054")
    assert (p.friction, p.t_pass, p.mu0) == ("coulomb", 0.054, 0.3)


def _synthetic(codes):
    codes = np.array(codes, dtype=np.int8)
    rows = [readings.defaults()] * codes.shape[0]
    return readings.SearchResult(rows, codes, np.full(codes.shape[0], 97.0),
                               dict(claims=list(claims.CLAIMS), n=codes.shape[0] - 1,
                                    seed=0, n_full=1))


def test_held_rank_and_settle_on_a_synthetic_result():
    n = len(claims.CLAIMS)
    ids = list(claims.CLAIMS)
    c = np.full((3, n), readings.NOT_JUDGED)
    for cid in readings.SEARCHED:
        c[0, ids.index(cid)] = 0                        # default: nothing holds
        c[1, ids.index(cid)] = 1 if cid in ("B2", "K2") else 0
    for cid in readings.SECTIONS["3.1"]:
        c[2, ids.index(cid)] = 2 if cid == "B2" else 0  # 3.1 only: B2 reproduced
    res = _synthetic(c)
    assert list(res.held()) == [0, 2, -1]
    assert list(res.held(readings.SECTIONS["3.1"])) == [0, 1, 1]
    assert list(readings.rank(res)) == [1, 0]
    st = {s.id: s for s in readings.settle(res)}
    assert (st["B2"].reproduced, st["B2"].qualitative, st["B2"].best) == (1, 1, 2)
    assert st["K2"].judged == 2 and st["K2"].best == 1
    assert st["B4"].text == "holds under none of the 3 readings searched"
    assert st["K1"].text == "holds under none of the 2 readings searched"
    assert "hold under no reading: B1, B3" in readings.summary(res)


def test_best_picks_and_the_lines_printed_about_them():
    n = len(claims.CLAIMS)
    ids = list(claims.CLAIMS)
    c = np.full((3, n), readings.NOT_JUDGED)
    for cid in readings.SEARCHED:
        c[0, ids.index(cid)] = 0
        c[1, ids.index(cid)] = 1 if cid == "K2" else 0
    for cid in readings.SECTIONS["3.1"]:
        c[2, ids.index(cid)] = 2 if cid == "B2" else 0
    res = _synthetic(c)
    assert readings.picks(res) == [0, 1, 2]          # best overall, then best on 3.1
    assert readings.compare_columns([0, 2]) == ["id", "default", "reading 2"]
    assert readings.picked(res, [0]) == "reading 0: the book's default reading"
    other = c[2].astype(np.int8)
    other[ids.index("B2")] = 0
    done = (readings.Recomputed(0, None),
            readings.Recomputed(1, None, readings.Score({}, c[1].astype(np.int8), 97.0)),
            readings.Recomputed(2, None, readings.Score({}, other, 97.0)))
    assert readings.agreement(res, done) == (
        "reading 1: recomputed verdicts identical to the file; 1 claims hold\n"
        "reading 2: recomputed verdicts DIFFER from the file; 0 claims hold\n")
    assert readings.agreement(res, done[:1]) == ""      # only the default: nothing
    rows = [("B1", "", "", "robust"), ("B2", "", "", "depends on the thresholds")]
    assert readings.robust_count(rows) == "robust verdicts: 1 of 2"


def test_figures_of_a_synthetic_result():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    n = len(claims.CLAIMS)
    c = np.zeros((3, n), dtype=np.int8)
    c[1, list(claims.CLAIMS).index("B2")] = 2
    res = _synthetic(c)
    fig = readings.figures.histogram(res)
    assert [ax.get_title() for ax in fig.axes] == ["section 3.1's claims, 3 readings",
                                                   "all searched claims, 3 readings"]
    fig = readings.figures.parameters(res)
    assert [ax.get_title() for ax in fig.axes[:len(readings.SPACE)]] == list(readings.NAMES)
    fig = readings.figures.claim_shares(res)
    assert [t.get_text() for t in fig.axes[0].get_yticklabels()] == list(readings.SEARCHED)
    plt.close("all")


def test_committed_search_is_package_data():
    from importlib import resources
    path = resources.files("gearmodel.paper.readings") / "data" / "search.npz"
    assert readings.COMMITTED == path and path.is_file()


def test_save_and_load_round_trip(tmp_path):
    rows = readings.design(4, 1)
    c = np.random.default_rng(0).integers(-1, 3, (5, len(claims.CLAIMS))).astype(np.int8)
    res = readings.SearchResult(rows, c, np.linspace(80, 120, 5),
                              dict(claims=list(claims.CLAIMS), seed=1, n=4, n_full=1))
    back = readings.load(res.save(tmp_path / "s.npz"))
    assert back.readings == rows and np.array_equal(back.codes, c)
    assert np.array_equal(back.omega_ref, res.omega_ref) and back.meta == res.meta
    with np.load(tmp_path / "s.npz", allow_pickle=False) as z:     # no pickled objects
        assert json.loads(str(z["meta"]))["seed"] == 1


def test_robustness_moves_a_verdict_across_its_threshold(tori_module):
    # B2 on a diagram with period-4 at 65 % of its interval: not reproduced at the share
    # 0.7, reproduced at 0.6; chaos claims follow the exponent threshold
    from tests.paper.test_claims import CH, P4, QP, FakeInputs, paper
    # period-4 at 30 of the 46 grid points in (163.3, 186.5), weak chaos in (250, 260)
    d = paper([(163.3, 178.3, P4), (250.1, 259.9, CH)])
    # the synthetic regimes are relabelled by the exponent: chaotic above the threshold
    d.bif.regimes = lambda lam, chaos_threshold: [
        r if r.period > 0 or np.isnan(l) else
        (CH if l > chaos_threshold else QP) for r, l in zip(d.regimes, lam)]
    d.curve.lam[(d.paper_omega > 250) & (d.paper_omega < 260)] = 3e-3   # weak chaos
    inp = FakeInputs({"baseline": d}, default=d)
    runs = robustness.verdicts(inp, grid=dict(reproduced=(0.6, 0.7), qualitative=(0.4,),
                                              chaos=(2e-3, 5e-3)), ids=("B2", "B1"))
    b2 = [vs[1].verdict for _, vs in runs]
    assert b2 == [claims.R, claims.R, claims.Q, claims.Q]
    assert [vs[0].id for _, vs in runs] == ["B1"] * 4
    rows = {r[0]: r for r in robustness.table(runs)}
    assert rows["B2"][1:] == (claims.Q, "2 x reproduced, 2 x reproduced qualitatively",
                              "depends on the thresholds")
    assert rows["B1"][3] == "robust"
    # the relabelling at 5e-3 turns the weak chaos quasi-periodic
    hi = robustness.at(inp, 5e-3).diagram("baseline").regimes
    lo = robustness.at(inp, 2e-3).diagram("baseline").regimes
    band = (d.paper_omega > 250) & (d.paper_omega < 260)
    assert {r.label for r, b in zip(hi, band) if b} == {"quasi-periodic"}
    assert {r.label for r, b in zip(lo, band) if b} == {"chaotic"}


def _check_recorded(res):
    """A file records its rules version and that version's axis rule, whose sources (and
    only those) its readings carry: the fallback 97.43 under the grid-cell rule, the
    profiled scales (every profiled axis one of them) under the located-fold rule."""
    rules, rule, prof, grid, tpass = readings.judged_as(res)
    assert res.rules_version == rules.version and rule == readings.axes.RULE_OF[rules.version]
    assert set(res.axis_source) <= set(readings.axes.SOURCES[rule])
    if rule == "grid cell":
        assert prof is None and res.meta["axis_fallback"] == readings.AXIS_FALLBACK == 97.43
        assert np.array_equal(res.fallback, res.omega_ref == 97.43)
    else:
        assert not res.fallback.any() and "axis_fallback" not in res.meta
        assert prof.scales == tuple(res.meta["axis_scales"])
        profiled = res.axis_source == "profiled"
        assert np.all(np.isin(np.round(res.omega_ref[profiled], 9),
                              np.round(prof.scales, 9)))


def test_the_search_is_judged_under_the_rules_its_file_records():
    # a file is judged again under what it records; a new search is V2's
    _check_recorded(readings.load(readings.COMMITTED))
    assert readings.RULES == claims.V2 and readings.AXIS_RULE == "located fold"
    v1 = _design_result(2)
    v1.meta.update(rules_version="V1", axis_rule="grid cell", axis_fallback=97.43)
    assert readings.judged_as(v1)[:3] == (claims.V1, "grid cell", None)
    v2 = _design_result(2)
    v2.meta.update(rules_version="V2", axis_rule="located fold", axis_scales=[90.0, 100.0],
                   axis_fitted=95.0)
    assert readings.judged_as(v2)[1:3] == ("located fold",
                                          readings.axes.Profile((90.0, 100.0), 95.0))
    v2.meta["axis_rule"] = "grid cell"
    with pytest.raises(ValueError, match="is not that of its rules V2"):
        readings.judged_as(v2)


def test_the_committed_search_was_judged_by_todays_sources():
    # the file records the hash of what its scores depend on (the computational core, the
    # judges, the rules, the axis, the tori): any change to them makes this fail until the
    # search is run again (`make search`)
    from gearmodel.paper.readings import runner
    from gearmodel.services import store
    res = readings.load(readings.COMMITTED)
    assert res.meta["rules"] == runner.rules_version(), (
        "the judged sources changed since the committed search: run `make search`")
    assert res.meta["code"] == store.code_version()


def test_the_search_judges_the_default_reading_on_the_books_axis():
    # the readings' locator is the book's (axis.located) on a coarser basin picture: for
    # the default reading it must reach the book's fold, so that the search and the
    # scorecard judge the default reading on one axis
    from gearmodel.paper import axis
    from gearmodel.paper.readings import prose
    res = readings.load(readings.COMMITTED)
    assert res.readings[0] == readings.defaults() and res.axis_source[0] == "located fold"
    assert res.omega_ref[0] == pytest.approx(GearParams().omega_ref, rel=1e-5)
    assert axis.PAPER_VALUE / res.omega_ref[0] == pytest.approx(1.67086, abs=1e-5)
    assert prose.default_axis_line(res, GearParams().omega_ref).endswith("(the same fold)")


def test_a_reading_without_a_period_4_grid_point_gets_the_named_fallback():
    from tests.paper.test_claims import P4, paper
    from gearmodel.paper import study
    none = paper()
    none.bif.omega = none.paper_omega / 97.0
    assert study.grid_cell_omega_ref(none, 97.43)[::2] == (97.43, "fallback")
    one = paper([(163.3, 170, P4)])
    one.bif.omega = one.paper_omega / 97.0
    ref, w4, source = study.grid_cell_omega_ref(one, 97.43)
    assert source == "grid cell" and ref == pytest.approx(163.3 / w4)


def _on_wh(segments):
    """A synthetic baseline diagram in w_h* (the paper's axis / 100: w_h* = 1.0025 ...
    2.9975 in steps of 0.005) with ``segments`` given in w_h*."""
    from tests.paper.test_claims import W, paper
    d = paper([(100 * lo, 100 * hi, r) for lo, hi, r in segments])
    d.bif.omega = W / 100
    return d


def test_the_profiled_axis_is_the_most_favourable_scale():
    from tests.paper.test_claims import P4, FakeInputs
    prof = readings.axes.Profile((110.0, 80.0, 100.0), 80.0)
    assert prof.scales == (80.0, 100.0, 110.0)                 # sorted
    # period-4 over w_h* 1.633-1.865: at scale 100 exactly the paper's 163.3-186.5 (B2
    # reproduced); at 110 it covers 179.6-205.2, 30 % of the interval (qualitatively); at
    # 80 130.6-149.2, none of it (not reproduced: the nearby band needs the box to show
    # period-4 once under V2)
    d = _on_wh([(1.633, 1.865, P4)])
    inp = FakeInputs({"baseline": d}, default=d, ref=float("nan"))
    rows = {s: claims.judge(claims.CLAIMS["B2"], readings.axes.axis_band.Rescaled(inp, s),
                            claims.V2).verdict for s in prof.scales}
    assert rows == {80.0: claims.N, 100.0: claims.R, 110.0: claims.Q}
    assert readings.axes.profile(inp, ("B2",), claims.V2, prof) == 100.0
    # without the scale 100, "qualitatively" at 110 beats "not reproduced" at 80 (though
    # 80 is the fitted one)
    assert readings.axes.profile(inp, ("B2",), claims.V2,
                                 readings.axes.Profile((80.0, 110.0), 80.0)) == 110.0
    # nothing holds anywhere: the scale nearest the fitted one
    flat = _on_wh([])
    inp = FakeInputs({"baseline": flat}, default=flat, ref=float("nan"))
    assert readings.axes.profile(inp, ("B2",), claims.V2,
                                 readings.axes.Profile((90.0, 100.0, 110.0), 104.0)) == 100.0
    assert readings.axes.profile(inp, ("B2",), claims.V2,
                                 readings.axes.Profile((90.0, 100.0, 110.0), 108.0)) == 110.0
    assert readings.axes.profile(inp, ("B2",), claims.V2,                 # equidistant
                                 readings.axes.Profile((90.0, 100.0, 110.0), 105.0)) == 100.0
    assert readings.axes.favour([claims.R, claims.Q, claims.Q, claims.N]) == (1, 2)
    fit = readings.axes.profiled_fit(100.0)
    assert (fit.value, fit.source, fit.found) == (100.0, "profiled", True)
    with pytest.raises(ValueError, match="scales must be"):
        readings.axes.Profile((), 90.0)
    with pytest.raises(ValueError, match="fitted must be"):
        readings.axes.Profile((90.0,), float("nan"))


def test_score_profiles_a_reading_without_a_fold():
    # score() on inputs whose located-fold rule found no fold: the axis is profiled over
    # the given scales and the source says so; with a fold it is kept
    from tests.paper.test_claims import P4, FakeInputs
    from gearmodel.paper import axis

    class Inputs(FakeInputs):
        def __init__(self, d, fit):
            super().__init__({"baseline": d}, default=d, ref=fit.value)
            self.reading, self.axis_source, self.axis_fit = {}, fit.source, fit

        def set_axis(self, fit):
            self.axis_fit, self.ref, self.axis_source = fit, fit.value, fit.source
            self.diagrams = {k: dataclasses.replace(v, omega_ref=fit.value)
                             for k, v in self.diagrams.items()}
            self.default = self.diagrams["baseline"]

    d = _on_wh([(1.633, 1.865, P4)])
    prof = readings.axes.Profile((90.0, 100.0, 110.0), 90.0)
    sc = readings.score({}, ("3.1",), inputs=Inputs(d, axis.NONE), rules=claims.V2,
                        profile=prof)
    assert (sc.omega_ref, sc.axis_source, sc.fallback) == (100.0, "profiled", False)
    b2 = list(claims.CLAIMS).index("B2")
    assert sc.codes[b2] == readings.CODES[claims.R]
    located = axis.AxisFit(80.0, "located fold", 1.8, "fold", 0.0)
    sc = readings.score({}, ("3.1",), inputs=Inputs(dataclasses.replace(d, omega_ref=80.0),
                                                    located), rules=claims.V2, profile=prof)
    assert (sc.omega_ref, sc.axis_source) == (80.0, "located fold")
    assert sc.codes[b2] == readings.CODES[claims.N]


def test_each_readings_axis_source_is_stored_and_read_back(tmp_path, monkeypatch):
    from gearmodel.paper.readings import runner
    rows = readings.design(3, 1)
    c = np.zeros((4, len(claims.CLAIMS)), dtype=np.int8)
    src = np.array(["located fold", "profiled", "located fold", "profiled"])
    res = readings.SearchResult(rows, c, np.array([97.7, 110.0, 99.1, 97.7]),
                                dict(claims=list(claims.CLAIMS), seed=1, n=3, n_full=0,
                                     axis_rule="located fold"), axis_source=src)
    back = readings.load(res.save(tmp_path / "s.npz"))
    assert list(back.axis_source) == list(src) and not back.fallback.any()
    assert back.sources() == [("located fold", 2), ("profiled", 2)]
    # a score's source goes through the results cache: computed once, then read back
    monkeypatch.setenv("GEARMODEL_CACHE", str(tmp_path / "cache"))
    calls = []

    def fake(reading, sections, grid, tpass, rules, profile):
        calls.append(profile)
        return readings.Score(reading, c[0], 110.0, "profiled")
    monkeypatch.setattr(runner, "score", fake)
    prof = readings.axes.Profile((90.0, 110.0), 97.7)
    first = readings.cached_score(rows[1], ("3.1",), rules="V2", profile=prof)
    again = readings.cached_score(rows[1], ("3.1",), rules="V2", profile=prof)
    assert calls == [prof]                                      # the second from the cache
    assert (again.axis_source, again.omega_ref) == ("profiled", 110.0) == (
        first.axis_source, first.omega_ref)
    other = readings.axes.Profile((90.0, 111.0), 97.7)          # other scales: another key
    readings.cached_score(rows[1], ("3.1",), rules="V2", profile=other)
    assert calls == [prof, other]


def test_the_axis_line_counts_the_located_and_the_profiled():
    from gearmodel.paper.readings import prose
    res = _design_result(4)
    res.meta.update(axis_rule="located fold", rules_version="V2",
                    axis_scales=[97.73, 105.0, 118.55], axis_fitted=97.73)
    res.axis_source = np.array(["located fold", "profiled", "profiled", "located fold",
                                "profiled"])
    line = prose.axis_line(res)
    assert line.startswith("Each reading's axis is fitted by the located fold rule (the "
                           "located fold where its own period-4 orbit is born onto "
                           "163.3): 2 of the 5 readings are judged on such an axis, 3 "
                           "have no located period-4 fold and are profiled: judged at their "
                           "most favourable of the 3 scales of the band 97.73–118.55")
    assert line.endswith("none on a default axis.")
    res.axis_source[:] = "located fold"
    assert prose.axis_line(res).endswith("5 of the 5 readings are judged on such an axis, "
                                         "none profiled, none on a default axis.")
    res.meta["grid"] = {"n_omega": 300}
    res.omega_ref[0] = 97.7
    assert prose.default_axis_line(res, 97.7341) == (
        "the default reading's omega_ref in the search (the located fold of its own "
        "period-4 orbit, continued from a period-4 attractor of its basin picture or a "
        "period-4 cell of its diagram at 300 frequencies): 97.70; the book's, from the "
        "located fold of the period-4 orbit: 97.7341. The two folds differ (w_h* = 1.6714 "
        "in the search, 1.6709 in the book): on its coarser basin picture or from its "
        "300-frequency diagram, the search reaches another fold than the one where the "
        "book's period-4 orbit is born, so it judges the default reading on another axis "
        "than the scorecard")
    res.omega_ref[0] = 97.7341
    assert prose.default_axis_line(res, 97.7341).endswith("97.7341 (the same fold)")
    res.axis_source[0] = "profiled"
    assert "(profiled: its most favourable scale of the band" in prose.default_axis_line(
        res, 97.7341)
    res.axis_source[0] = "grid cell"       # a file written under the rules V1
    assert prose.default_axis_line(res, 97.7341).startswith(
        "the default reading's omega_ref in the search (its first period-4 grid cell at "
        "300 frequencies)")
    committed = readings.load(readings.COMMITTED)
    assert prose.default_axis_line(committed, 97.7341).startswith(
        f"the default reading's omega_ref in the search (the located fold of its own "
        f"period-4 orbit, continued from a period-4 attractor of its basin picture or a "
        f"period-4 cell of its diagram at 300 frequencies): {committed.omega_ref[0]:.2f}")
    res.axis_source[0] = "profiled"
    assert "folds" not in prose.default_axis_line(res, 97.7341)


@pytest.mark.slow
def test_committed_search_reproduces(tmp_path, monkeypatch):
    """Reading 0, a second reading on a fitted axis (grid cell or located fold) and a
    reading on the rule's other source (fallback or profiled) of the committed file,
    recomputed under the rules, the axis rule and the profiled scales the file records
    (:func:`readings.rescore`): the same verdict codes, axis and axis source (the last
    through the cached inputs the book uses, twice: computed, then read back). A file
    profiled over another band than the book's today fails."""
    monkeypatch.setenv("GEARMODEL_CACHE", str(tmp_path))
    assert readings.COMMITTED.exists(), "the committed search is missing: run make search"
    res = readings.load(readings.COMMITTED)
    assert res.meta["n"] >= 1000 and len(res.readings) == res.meta["n"] + 1
    assert res.meta["claims"] == list(claims.CLAIMS)
    rules, rule, prof, _, _ = readings.judged_as(res)
    if prof is not None:
        assert prof == readings.axes.book_profile(), "profiled over another band"
    fit_src, other_src = readings.axes.SOURCES[rule]
    rng = np.random.default_rng(np.random.SeedSequence(15))
    fitted = np.flatnonzero(res.axis_source == fit_src)
    assert res.axis_source[0] == fit_src
    picks = [0, int(rng.choice(fitted[fitted > 0])),
             int(rng.choice(np.flatnonzero(res.axis_source == other_src)))]
    for k, i in enumerate(picks + picks[-1:]):
        sc, _ = readings.rescore(res, i, cached=k >= 2)
        assert np.array_equal(sc.codes, res.codes[i]), (i, res.readings[i])
        assert sc.omega_ref == pytest.approx(res.omega_ref[i], rel=1e-12)
        assert sc.fallback == res.fallback[i] and sc.axis_source == res.axis_source[i]


#: readings of the committed design for the V2 test: the default, two readings with a
#: period-4 grid cell (candidates for a located fold) and one without (profiled)
V2_READINGS = (0, 257, 4, 258)


@pytest.mark.slow
def test_a_v2_search_file_reproduces(tmp_path, monkeypatch):
    """A file of 4 readings written by the runner under V2 (reading 0, two readings whose
    own period-4 fold is located, one without, profiled), each recomputed from the file
    (:func:`readings.rescore`; the profiled one through the book's cached inputs): the
    same codes, axis and source, bitwise."""
    monkeypatch.setenv("GEARMODEL_CACHE", str(tmp_path))
    old = readings.load(readings.COMMITTED)
    rows = [old.readings[i] for i in V2_READINGS]
    res = readings.run(rows=rows, n_full=0, scheduler="serial", progress=False, rules="V2")
    path = res.save(tmp_path / "v2.npz")
    res = readings.load(path)
    assert res.rules_version == "V2" and res.meta["axis_rule"] == "located fold"
    assert res.meta["axis_scales"] == list(readings.axes.book_profile().scales)
    _check_recorded(res)
    src = list(res.axis_source)
    assert src[0] == "located fold" and src.count("located fold") >= 3, src
    assert src.count("profiled") >= 1, src
    assert res.held()[0] >= 0 and all(h == -1 for h in res.held()[1:])
    for i in range(len(rows)):
        sc, _ = readings.rescore(res, i, cached=src[i] == "profiled")
        assert np.array_equal(sc.codes, res.codes[i]), (i, rows[i])
        assert sc.omega_ref == res.omega_ref[i] and sc.axis_source == src[i]


def _scored(best_on_all):
    """A synthetic search of three readings: the default holds nothing, reading 1 (judged
    on every section) holds ``best_on_all``, reading 2 (section 3.1 only) holds B2."""
    ids = list(claims.CLAIMS)
    c = np.full((3, len(ids)), readings.NOT_JUDGED)
    for cid in readings.SEARCHED:
        c[0, ids.index(cid)] = 0
        c[1, ids.index(cid)] = 1 if cid in best_on_all else 0
    for cid in readings.SECTIONS["3.1"]:
        c[2, ids.index(cid)] = 2 if cid == "B2" else 0
    return _synthetic(c)


def test_the_opening_sentences_follow_the_search():
    from gearmodel.paper.readings import prose
    assert prose.lead(_scored(("B2", "K2"))) == (
        "Over the 3 readings of the paper searched, the best makes 2 of the 19 searched "
        "claims hold, against 0 under the book's default reading. On section 3.1's 9 "
        "claims the best reading makes 1 hold. B1, B3, B4, B5, B6, B7, B8, X1, K1, K3, C1, "
        "C2, C3, C4, S1, S2, S3 hold under none of them: there the negative verdict is not "
        "an artefact of our readings.")
    every = tuple(readings.SEARCHED)
    assert prose.lead(_scored(every)) == (
        "Over the 3 readings of the paper searched, the best makes 19 of the 19 searched "
        "claims hold, against 0 under the book's default reading. On section 3.1's 9 "
        "claims the best reading makes 9 hold. Every searched claim holds under at least "
        "one reading.")
    assert prose.lead(_scored(tuple(c for c in every if c != "K1"))).endswith(
        "K1 holds under none of them: there the negative verdict is not an artefact of our "
        "readings.")
    assert prose.search_line(_scored(every)) == (
        "3 readings: the book's default and 2 drawn (seed 0); 2 of them judged on all 19 "
        "searched claims, the others on section 3.1's 9")


def test_the_thresholds_paragraph_counts_the_combinations():
    from gearmodel.paper.readings import prose
    assert prose.thresholds_markdown() == (
        "The {ref}`scorecard's <ch-scorecard>` rules have three numbers of their own: the "
        "share of an interval that makes a claim \"reproduced\" (0.7), the share for "
        "\"qualitatively\" (0.4, and 0.25 for an interval), and the exponent above which a "
        "non-periodic orbit is chaos (0.002). Every claim is judged again (on the book's "
        "diagrams) with each moved over 3 values, 27 combinations in all; a verdict that "
        "does not move is robust.")
    two = prose.thresholds_markdown(dict(reproduced=(0.6, 0.7), chaos=(2e-3, 5e-3)))
    assert "each moved over 2 values, 4 combinations in all" in two
    assert prose.robust_columns([None] * 4) == ("id", "at the book's thresholds",
                                                "over the 4 combinations", "")


def test_figure_captions_read_their_counts_from_the_search():
    res = _scored(("B2", "K2"))
    assert readings.figures.histogram_caption(res) == (
        "The number of claims that hold per reading. Left: section 3.1's 9 claims (B1, B2, "
        "B3, B4, B5, B6, B7, B8, X1), judged on every one of the 3 readings. Right: all 19 "
        "searched claims, on the 2 readings judged on every section. Red line: the book's "
        "default reading at the search's resolution (0 and 0 claims hold).")
    assert readings.figures.parameters_caption(res).startswith(
        f"The number of the 9 claims of section 3.1 that hold, over 3 readings, against "
        f"each of the {len(readings.SPACE)} unknowns searched")
    assert "(2 or 3 readings)" in readings.figures.claim_shares_caption(res)
    from types import SimpleNamespace as NS
    rec = [readings.Recomputed(0, NS(ref=97.43)), readings.Recomputed(150, NS(ref=101.2))]
    assert readings.figures.best_readings_caption(rec) == (
        "The paper's figure 6 recomputed under the default reading ($\\omega_{ref}$ = 97.4) "
        "and reading 150 ($\\omega_{ref}$ = 101.2), side by side, each on its own fitted "
        "frequency axis: the bifurcation diagram of $x_{10}$ (top) and the maximal Lyapunov "
        "exponent (bottom) with the chaos threshold 0.002.")
    rec[1] = readings.Recomputed(150, NS(ref=101.2, axis_source="profiled"))
    assert readings.figures.best_readings_caption(rec).startswith(
        "The paper's figure 6 recomputed under the default reading ($\\omega_{ref}$ = 97.4) "
        "and reading 150 ($\\omega_{ref}$ = 101.2, profiled), side by side, each on its own "
        "frequency axis (fitted, or where profiled its most favourable scale of the band)")


def _design_result(n=64, seed=3):
    rows = readings.design(n, seed)
    c = np.zeros((len(rows), len(claims.CLAIMS)), dtype=np.int8)
    return readings.SearchResult(rows, c, np.full(len(rows), 97.0),
                                 dict(claims=list(claims.CLAIMS), n=n, seed=seed, n_full=n))


def test_holm_adjusts_step_down():
    from gearmodel.paper.readings import distinguish
    adj = distinguish.holm([0.01, 0.04, 0.03, 0.5])
    # sorted 0.01, 0.03, 0.04, 0.5 times 4, 3, 2, 1 -> 0.04, 0.09, 0.08 -> 0.09 (monotone),
    # 0.5
    assert np.allclose(adj, [0.04, 0.09, 0.09, 0.5])
    assert np.allclose(distinguish.holm([0.3, 0.2]), [0.4, 0.4])


def test_an_unknown_distinguishes_only_a_real_gap():
    from gearmodel.paper.readings import distinguish
    res = _design_result()
    sign = res.values("mesh_sign")
    lit = [i for i in range(1, len(res.readings)) if sign[i] == "literal"]
    t = {x.name: x for x in distinguish.tests(res, lit, n_perm=999)}
    assert len(t) == len(readings.SPACE)
    assert t["mesh_sign"].distinguishes and t["mesh_sign"].p == pytest.approx(1 / 1000)
    assert "literal in 100 % (others 0 %)" in t["mesh_sign"].effect
    assert not any(x.distinguishes for n, x in t.items() if n != "mesh_sign")
    # a group of 5 readings drawn at random: nothing distinguishes it
    rng = np.random.default_rng(np.random.SeedSequence(4))
    noise = rng.choice(np.arange(1, len(res.readings)), 5, replace=False)
    tested = distinguish.tests(res, noise, n_perm=999)
    assert not any(x.distinguishes for x in tested)
    words = distinguish.text(tested, 999)
    assert words.startswith(f"of the {len(readings.SPACE)} unknowns tested (a permutation "
                            "test, 999 permutations, seeded; Holm's correction at 0.05), "
                            "none distinguishes them")
    assert tested == distinguish.tests(res, noise, n_perm=999)          # seeded
    assert "mesh_sign distinguishes them" in distinguish.text(
        distinguish.tests(res, lit, n_perm=999), 999)
    assert distinguish.tests(res, []) == []


def test_the_axis_and_rules_lines_follow_the_file():
    from gearmodel.paper.readings import prose
    res = _design_result(4)
    res.omega_ref[:] = [83.8, 97.43, 97.43, 101.0, 97.43]
    res.meta.update(axis_rule="grid cell", axis_fallback=97.43, rules_version="V1")
    res.fallback = res.axis_source = None
    res.__post_init__()
    line = prose.axis_line(res)
    assert "2 of the 5 readings are judged on such an axis, 3 have no period-4 grid" in line
    res.omega_ref[:] = 90.0
    res.fallback = res.axis_source = None
    res.__post_init__()
    assert prose.axis_line(res).endswith("5 of the 5 readings are judged on such an axis, "
                                         "none on a fallback.")
    text = prose.rules_line(res)
    assert text.startswith("The search's file was judged under rules V1. The scorecard "
                           "judges under rules V2")
    assert claims.MENDS["count"] in text
    assert prose.rules_line(res, claims.V1) == "The search's file was judged under rules V1."


def test_the_divergence_note_counts_b1_from_the_file():
    from gearmodel.paper.readings import prose
    res = _design_result(8)
    ids = list(claims.CLAIMS)
    res.readings = [dict(r, mesh_sign="literal") for r in res.readings]
    res.codes[1:5, ids.index("B7")] = 2
    div = readings.reproducing(res, ("B7",))
    assert prose._divergence_note(res, div).endswith(
        "0 of the 4 keep B1's period-1 regime below 163.3, so none of them gives the "
        "paper's sequence ending in divergence, only the divergence.")
    res.codes[2, ids.index("B1")] = 2
    assert prose._divergence_note(res, div).endswith(
        "1 of the 4 keep B1's period-1 regime below 163.3.")
