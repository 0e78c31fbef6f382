"""The locking-window readers of gearmodel.paper.scenario and the claims' explanations of
gearmodel.paper.claims.explain: explain.explain on fake facts, each conclusion against a
fact for which it holds and one for which it changes, and explain.facts on cheap fakes."""

from types import SimpleNamespace

import numpy as np

from gearmodel.paper import claims, scenario
from gearmodel.paper.claims import explain


def _rotation(omega, rho, q=None, n=400, periods=1, radius=0.1):
    """A fake Rotation: points on a circle turning by rho per iterate (exactly periodic
    with period q when rho = p/q)."""
    k = np.arange(n)
    pts = np.zeros((n, 10))
    pts[:, 8] = radius * np.cos(2 * np.pi * rho * k)
    pts[:, 9] = radius * np.sin(2 * np.pi * rho * k)
    return SimpleNamespace(omega=omega, rho=rho, status="ok", points=pts,
                           radius=np.full(n, radius),
                           orbit=SimpleNamespace(periods=periods))


def test_every_claim_has_an_explanation():
    assert list(claims.EXPLAIN) == list(claims.CLAIMS)
    assert all(callable(c.explain) for c in claims.CLAIMS.values())


def test_fact_lines_are_the_transitions_then_the_locked_windows():
    f = SimpleNamespace(ref=2.0, rows=[dict(label="F1", kind="fold", branch="period-1",
                                            paper=170.04)],
                        locking={"windows": [dict(p=2, q=9, lo=100.0, hi=100.5)]})
    assert explain.fact_lines(f) == ("F1    fold             period-1  paper 170.0\n"
                                     "locked 2/9: paper 200.0-201.0\n")
    assert explain.fact_lines(SimpleNamespace(ref=1.0, rows=[], locking={"windows": []})) == ""


def test_rationals_between():
    assert scenario.rationals_between(0.22, 0.2645, 4) == [(1, 4)]
    assert scenario.rationals_between(0.22, 0.2645, 9) == [(2, 9)]
    assert scenario.rationals_between(0.22, 0.2645, 13) == [(3, 13)]
    assert scenario.rationals_between(0.3, 0.32, 4) == []


def test_locked_windows_are_runs_of_one_rational():
    rots = [_rotation(1.0, 0.2637), _rotation(1.1, 0.25), _rotation(1.2, 0.25),
            _rotation(1.3, 0.253), _rotation(1.4, 2 / 9), _rotation(1.5, 0.26)]
    assert scenario.locked_ratio(rots[1]) == (1, 4)
    assert scenario.locked_ratio(rots[3]) is None          # drifts: not locked
    ws = scenario.locked_windows(rots)
    assert [(w["p"], w["q"], w["n"]) for w in ws] == [(1, 4, 2), (2, 9, 1)]
    assert np.isclose(ws[0]["width"], 0.1) and ws[1]["width"] == 0.0
    # the repetition is tested over lcm(q, Z) iterates: Z = 30 for the gear model
    assert scenario.repeat_gap(_rotation(1.0, 0.25, periods=30), 4) < 1e-12


# -- explain.explain and explain.facts on fake facts --------------------------------------
def _fake_branch(mu_at_280=0.99, status="completed"):
    """A period-1 branch over w_h* 1.0-3.0 (paper 100-300 with ref 100): stable except
    between its Neimark–Sacker points at 176 and 237; |mu| ``mu_at_280`` at 280."""
    w = np.round(np.arange(1.0, 3.0001, 0.02), 4)
    mu = np.where((w > 1.76) & (w < 2.37), 1.05, 0.95)
    mu[np.isclose(w, 2.8)] = mu_at_280
    m = np.zeros((w.size, 10), complex)
    m[:, 0] = mu
    return SimpleNamespace(values=w, multipliers_per_mesh_period=m, multipliers=m,
                           stable=mu < 1, status=status, events=(),
                           x=np.zeros((w.size, 10)))


def _ns(paper, other=0.97):
    m = np.zeros(10, complex)
    m[:3] = (np.exp(0.5j), np.exp(-0.5j), other)
    return dict(label="NS", kind="neimark-sacker", k=1, branch="period-1", paper=paper,
                event=SimpleNamespace(multipliers_per_mesh_period=m))


def _fake_facts(br=None, runs_diverged=0, other=0.97, labels=None):
    br = _fake_branch() if br is None else br
    rows = [_ns(176.0), _ns(237.0, other)]
    locking = dict(windows=[], step=0.001, counts={4: [], 9: [], 13: []}, rho_lo=0.22,
                   rho_hi=0.26, ranges=[], angles=[0.26, 0.22], n=0)
    w = np.linspace(100, 300, 201)
    div = np.zeros(w.size, bool)
    div[np.argmin(np.abs(w - 280))] = runs_diverged > 0
    return explain.Facts(100.0, SimpleNamespace(branch=br, lock_scan=[]), rows, locking,
                         {}, {"baseline": (w, div, labels or ("period-1",) * w.size)})


def _explain(cid, f):
    return explain.explain([SimpleNamespace(id=cid, verdict=claims.N)], f)[0]


def test_b7_concludes_no_route_only_when_no_multiplier_leaves_the_circle():
    e = _explain("B7", _fake_facts())
    assert "no route to divergence" in e.needs and "none of the diagram's" in e.does
    flipped = _explain("B7", _fake_facts(_fake_branch(mu_at_280=1.2), runs_diverged=1))
    assert "no route" not in flipped.needs and "1.2000 at 280.0" in flipped.needs
    assert "1 of the diagram's" in flipped.does and "on all of" not in flipped.does


def test_b7_on_a_truncated_branch_says_it_was_truncated():
    br = _fake_branch()
    keep = br.values <= 2.7
    short = SimpleNamespace(values=br.values[keep], stable=br.stable[keep],
                            multipliers_per_mesh_period=br.multipliers_per_mesh_period[keep],
                            multipliers=br.multipliers[keep], events=(),
                            x=br.x[keep],
                            status="step too small")
    e = _explain("B7", _fake_facts(short))
    assert "'step too small'" in e.needs and "on all of" not in e.does


def test_b6_regains_stability_only_when_the_other_multipliers_are_inside():
    assert "regains stability" in _explain("B6", _fake_facts()).does
    lost = _explain("B6", _fake_facts(other=1.1)).does
    assert "regains" not in lost and "stable again from" in lost


def test_b5_and_b2_read_the_locking_scan():
    f = _fake_facts()
    assert "does not lock" in _explain("B5", f).does
    assert _explain("B2", f).needs == "A period-4 orbit."
    p4 = [dict(label="F", kind="fold", k=4, branch="period-4", paper=163.3),
          dict(label="PD", kind="period-doubling", k=4, branch="period-4", paper=170.0)]
    f = explain.Facts(f.ref, f.sc, p4 + f.rows, f.locking, f.cases, f.runs)
    e = _explain("B2", f)
    assert "none is found on the scan" in e.needs and e.does.count("not a locking") == 1
    locked = dict(f.locking, windows=[dict(p=1, q=4, lo=1.8, hi=1.81, width=0.01, n=2)])
    e = _explain("B2", explain.Facts(f.ref, f.sc, f.rows, locked, f.cases, f.runs))
    assert "none is found" not in e.needs and "1.00 wide" in e.needs


def test_facts_is_assembled_from_the_cached_computations(monkeypatch):
    br = _fake_branch()
    sc = SimpleNamespace(branch=br, lock_scan=[])
    d = SimpleNamespace(paper_omega=np.array([100.0, 200.0]),
                        bif=SimpleNamespace(diverged=np.array([False, True])),
                        regimes=[SimpleNamespace(label="period-1")] * 2)
    monkeypatch.setattr(scenario, "compute", lambda p, s: sc)
    monkeypatch.setattr(scenario, "transitions", lambda s, ref: [_ns(176.0)])
    monkeypatch.setattr(scenario, "branch_rows", lambda b, ref: [])
    monkeypatch.setattr(scenario, "locking_facts", lambda s, rows: {"windows": []})
    monkeypatch.setattr(explain.cache, "continuation", lambda p, a, b: br)
    monkeypatch.setattr(explain.study, "case_params", lambda case: None)
    monkeypatch.setattr(explain.study, "diagram", lambda case, s, omega_ref=None: d)
    f = explain.facts(quick=True, omega_ref=90.0)
    assert f.ref == 90.0 and f.sc is sc and set(f.cases) == set(explain.CASE_OF.values())
    assert set(f.runs) == set(explain.RUNS_OF)
    assert f.runs["baseline"][1].tolist() == [False, True]


def test_k2_and_c2_count_runs_and_read_multipliers_over_the_interval():
    f = _fake_facts()
    w, _, lab = f.runs["baseline"]
    div = (w > 238) & (w < 242)
    cases = {"kw_0.248": (f.sc.branch, []), "coulomb": (_fake_branch(mu_at_280=1.2), [])}
    g = explain.Facts(f.ref, f.sc, f.rows, f.locking, cases,
                      {"kw_0.248": (w, np.zeros(w.size, bool), lab)})
    assert "none of the diagram's 11 runs at 235.0–245.0 diverges" in _explain("K2", g).needs
    g = explain.Facts(f.ref, f.sc, f.rows, f.locking, cases, {"kw_0.248": (w, div, lab)})
    assert "3 of the diagram's 11 runs" in _explain("K2", g).needs
    c2 = _explain("C2", g).needs
    assert "no route" not in c2 and "1.2000 at 280.0" in c2


def test_x1_places_213_against_the_torus_interval():
    assert "213 lies in the torus" in _explain("X1", _fake_facts()).does
    f = _fake_facts()
    g = explain.Facts(f.ref, f.sc, [_ns(220.0), _ns(237.0)], f.locking, f.cases, f.runs)
    assert "213 lies outside the torus" in _explain("X1", g).does


def test_other_regimes_are_called_coexisting_only_when_the_sweeps_find_some():
    e = _explain("B7", _fake_facts())
    assert "the sweeps find period-1 at every one of their" in e.does
    assert "coexisting" not in e.does
    labels = tuple("chaotic" if 270 <= x <= 275 else "period-1"
                   for x in np.linspace(100, 300, 201))
    e = _explain("B7", _fake_facts(labels=labels))
    assert "6 of the sweeps' 36 runs there find another regime" in e.does
    assert "coexisting with it, or long transients" in e.does
