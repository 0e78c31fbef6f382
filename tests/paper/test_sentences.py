"""Every conclusion of the claims' explanations against its fact: each test feeds a fact
record for which the sentence holds and one for which it must change or vanish
(gearmodel.paper.claims.sentences, gearmodel.paper.claims.explain)."""

from types import SimpleNamespace

import numpy as np
import pytest

from gearmodel.paper.claims import explain
from gearmodel.paper.claims import sentences as S


def _branch(w, mu, stable=None, status="completed"):
    """A fake OrbitBranch: w_h* values, one largest |multiplier| per point."""
    w = np.asarray(w, float)
    m = np.zeros((w.size, 10), complex)
    m[:, 0] = mu
    st = np.asarray(mu) < 1 if stable is None else np.asarray(stable)
    return SimpleNamespace(values=w, multipliers_per_mesh_period=m, multipliers=m,
                           stable=st, status=status, events=(), x=np.zeros((w.size, 10)))


def _row(paper, kind="neimark-sacker", mods=(1.0, 1.0, 0.97), k=1):
    m = np.zeros(10, complex)
    m[:len(mods)] = mods
    return dict(paper=paper, kind=kind, k=k, label="X", branch="period-1",
                event=SimpleNamespace(multipliers_per_mesh_period=m))


# -- Span: boundedness over the whole interval, not at the last point ------------------
def test_boundedness_reads_the_largest_multiplier_over_the_interval():
    inside = S.span(_branch([2.6, 2.8, 3.0], [0.9, 0.95, 0.99]), 100.0, 255.0)
    assert inside.mu == 0.99 and inside.n == 3
    assert "no multiplier of the branch leaves the unit circle" in S.boundedness_text(inside)
    # a multiplier outside the circle in the middle, the last point inside
    outside = S.span(_branch([2.6, 2.8, 3.0], [0.9, 1.3, 0.99]), 100.0, 255.0)
    text = S.boundedness_text(outside)
    assert "no multiplier" not in text and "no route" not in text
    assert "leaves the unit circle on 255.0–300.0" in text and "1.3000 at 280.0" in text


def test_an_empty_interval_says_its_multipliers_are_unknown():
    s = S.span(_branch([1.0, 2.0], [0.5, 0.5]), 100.0, 250.0, 260.0)
    assert s.n == 0 and "unknown" in S.boundedness_text(s)


def test_a_truncated_branch_says_so_and_never_says_on_all_of():
    br = _branch([2.5, 2.6, 2.7], [0.5, 0.5, 0.5], status="max points")
    f = SimpleNamespace(ref=100.0)
    s = S.span(br, 100.0, 250.0, 300.0)
    assert not s.covers and "'max points'" in S.coverage_text(s)
    assert "no multiplier" in S.boundedness_text(s) and "stopped at 270.0" in \
        S.boundedness_text(s)
    assert "on all of" not in explain.on_text(f, br, 250.0, 300.0)
    assert "stopped at 270.0" in explain.on_text(f, br, 250.0, 300.0)
    complete = _branch([2.5, 2.6, 3.0], [0.5, 0.5, 0.5])
    assert explain.on_text(f, complete, 250.0, 300.0) == "on all of 250.0–300.0"
    short = _branch([2.5, 2.6, 2.7], [0.5, 0.5, 0.5])
    assert "continued only up to 270.0" in explain.on_text(f, short, 250.0, 300.0)


# -- Runs --------------------------------------------------------------------------------
def test_runs_count_the_diverged_ones():
    w = np.linspace(230, 250, 11)
    bounded = S.runs(w, np.zeros(11, bool), 235, 245)
    assert (bounded.n, bounded.k) == (5, 0)
    assert S.runs_text(bounded).startswith("none of the diagram's 5 runs")
    div = np.zeros(11, bool)
    div[5] = True
    text = S.runs_text(S.runs(w, div, 235, 245))
    assert text.startswith("1 of the diagram's 5 runs") and "bounded" not in text
    assert "no run" in S.runs_text(S.runs(w, div, 300, 310))


# -- Lock --------------------------------------------------------------------------------
def _scan(omegas, wind):
    k = np.arange(50)
    out = []
    for w, on in zip(omegas, wind):
        r = np.full(50, 0.1) if on else np.where(k % 2, 0.1, 0.0)
        out.append(SimpleNamespace(omega=w, rho=0.2, status="ok", radius=r))
    return out


def test_the_torus_locks_or_breaks_up_as_the_scan_says():
    scan = _scan([2.2, 2.3, 2.4], [True, False, True])
    none = {"windows": []}
    k = S.lock(none, scan, 100.0, 213.0, 240.0)
    assert (k.share, k.n, k.off) == (0.0, 3, 1)
    text = S.lock_text(k)
    assert "does not lock" in text and "1 of the scan's 3 points" in text
    wide = {"windows": [dict(lo=2.13, hi=2.40, q=7, p=1, width=0.27)]}
    text = S.lock_text(S.lock(wide, _scan([2.2], [True]), 100.0, 213.0, 240.0))
    assert "locks over most of it" in text and "persists" in text
    assert "no point" in S.lock_text(S.lock(none, [], 100.0, 213.0, 240.0))


def test_q4_none_is_found_only_without_a_quarter_window():
    assert S.q4_text({"windows": []}, 100.0) == "none is found on the scan"
    text = S.q4_text({"windows": [dict(p=1, q=4, width=0.01)]}, 100.0)
    assert "none" not in text and "1.00 wide" in text


# -- the period-4 orbit, the stable branch, the end of the torus ------------------------
def test_birth_before_the_torus_is_not_a_locking():
    assert S.birth_text(163.3, 175.6).startswith("not a locking")
    assert "as a 1:4 locking window would be" in S.birth_text(180.0, 175.6)
    assert "no torus" in S.birth_text(163.3, None)


def test_the_attractor_is_the_stable_orbit_only_where_the_branch_is_stable():
    assert S.stable_text([(240.0, 264.7)], 240.0, 264.7) == "the attractor is a stable " \
                                                           "period-1 orbit"
    part = S.stable_text([(240.0, 250.0)], 240.0, 264.7)
    assert "where it is not (250.0–264.7)" in part
    assert S.stable_text([], 240.0, 264.7) == "the attractor is not the period-1 orbit"


def test_the_torus_ends_where_the_branch_regains_stability_only_if_it_does():
    assert "regains stability" in S.end_text(_row(236.7), 239.5)
    lost = S.end_text(_row(236.7, mods=(1.0, 1.0, 1.2)), 239.5)
    assert "regains" not in lost and "stable again from 239.5" in lost
    assert S.regains(_row(236.7)) and not S.regains(_row(236.7, mods=(1.0, 1.0, 1.2)))


def test_hysteresis_needs_two_stable_passes():
    # forward 1.0 -> 1.8, back to 1.4 (unstable), forward again (stable)
    w = [1.0, 1.4, 1.8, 1.6, 1.4, 1.6, 2.0]
    two = _branch(w, [0.5] * 7, stable=[1, 1, 1, 0, 1, 1, 1])
    assert S.stable_passes(two, 1.5) == 2
    assert "2 stable period-1 orbits coexist" in S.fold_text(140.0, 2)
    one = _branch(w, [0.5] * 7, stable=[1, 1, 1, 0, 0, 0, 0])
    assert S.stable_passes(one, 1.5) == 1 and "no hysteresis" in S.fold_text(140.0, 1)


def test_rotation_torus_and_window_sentences_follow_their_facts():
    assert "changes as" in S.rotation_text(0.22, 0.26)
    assert "does not vary" in S.rotation_text(0.25, 0.25)
    assert "no rotation number" in S.rotation_text(np.nan, np.nan)
    assert "between its Neimark–Sacker points at 175.6 and 236.7" in \
        S.torus_text([_row(175.6), _row(236.7)])
    assert "torus born there" not in S.torus_text([])
    assert "elsewhere (at 233.5)" in S.window_place_text([(233.5, 233.5)], 190, 213)
    assert "inside 190–213" in S.window_place_text([(200.0, 201.0)], 190, 213)
    assert "never locked" in S.window_place_text([], 190, 213)
    assert S.born_text(4, 163.3, 163.3).endswith("the paper's 163.3")
    assert "2.0 below" in S.born_text(4, 161.3, 163.3)
    assert "2.0 above" in S.born_text(4, 165.3, 163.3)


def test_span_rejects_a_non_positive_axis():
    with pytest.raises(ValueError, match="ref"):
        S.span(_branch([1.0], [0.5]), 0.0, 1.0)


def test_the_early_chaos_follows_the_first_loss_of_stability_only_inside_the_gap():
    ivs = [(97.4, 103.0), (109.0, 168.2)]
    assert S.follows_text(103.3, 104.4, ivs).startswith("the early chaos follows it")
    assert "103.0–109.0" in S.follows_text(103.3, 104.4, ivs)
    assert "is not in the branch's first unstable" in S.follows_text(103.3, 200.0, ivs)
    assert S.follows_text(103.3, None, ivs) == "the diagram has no chaotic run"
