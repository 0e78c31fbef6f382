"""The ensemble engine (tabulated forcing, lanes of frequencies) against the direct path."""

import numba
import numpy as np
import pytest

import gearmodel as gm
from gearmodel.model import ensemble

P = gm.GearParams.paper()
OMS = np.linspace(1.0, 3.1, 40)

CASES = {
    "paper": P,
    "coulomb": P.replace(friction="coulomb"),
    "smoothed": P.replace(friction="smoothed"),
    "kw_phase": P.replace(k_w=0.248, kw_mode="phase"),
    "kw_amplitude": P.replace(k_w=0.32),
    "literal_eccentric": P.replace(eccentric="literal"),
    # the eccentric angle theta / z by the addition theorem with z1 != z2
    "unequal_teeth": P.replace(z2=37.0),
}

#: passage-time friction: mu from each lane's own time, h <= t / 10
TPASS = {"coulomb_t": P.replace(friction="coulomb", t_pass=0.054),
         "smoothed_t": P.replace(friction="smoothed", t_pass=0.0759)}


@pytest.mark.parametrize("name", CASES)
def test_section_equals_the_direct_path_to_rounding(name):
    # the only differences: the phase pi q / N is exact (direct: w * (i h), rounded) and
    # no FMA contraction; over 30 periods they stay at the 1e-12 level
    p = CASES[name]
    a = gm.bifurcation(p, OMS, 22, 8, engine="direct")
    b = gm.bifurcation(p, OMS, 22, 8, engine="ensemble")
    assert np.array_equal(a.h, b.h) and a.status == b.status
    scale = 1.0 + np.max(np.abs(a.points))
    assert np.max(np.abs(a.points - b.points)) / scale < 1e-11


@pytest.mark.parametrize("name", CASES)
def test_one_mesh_period_equals_the_direct_path_within_1e_14(name):
    # the map itself (one mesh period from the paper's state) agrees to a few ulps; the
    # 1e-12 level of longer runs is those ulps grown by the dynamics
    p = CASES[name]
    a = gm.bifurcation(p, OMS, 0, 2, engine="direct")
    b = gm.bifurcation(p, OMS, 0, 2, engine="ensemble")
    assert np.array_equal(a.points[:, 0], b.points[:, 0])      # the initial state
    assert np.max(np.abs(a.points[:, 1] - b.points[:, 1])) < 1e-14


@pytest.mark.parametrize("name", TPASS)
def test_passage_time_friction_equals_the_direct_path_to_rounding(name):
    p = TPASS[name]
    h = p.t_pass / 10
    a = gm.bifurcation(p, OMS[::4], 15, 5, h_max=h, engine="direct")
    b = gm.bifurcation(p, OMS[::4], 15, 5, h_max=h, engine="ensemble")
    assert np.array_equal(a.h, b.h) and a.status == b.status
    assert np.max(np.abs(a.points - b.points)) / (1.0 + np.max(np.abs(a.points))) < 1e-11
    la = gm.lyapunov_curve(p, OMS[::4], 10, 20, h_max=h, engine="direct").lam
    lb = gm.lyapunov_curve(p, OMS[::4], 10, 20, h_max=h, engine="ensemble").lam
    assert np.max(np.abs(la - lb)) < 1e-5


def test_blocks_mix_steps_per_period():
    # a coarse grid: every frequency has its own N, so blocks hold lanes of different N,
    # each sampling and renormalising on its own schedule
    om = np.linspace(1.0, 3.1, 11)
    plan = ensemble.Plan(P, om, 0.05)
    assert len(set(plan.N.tolist())) == om.size and plan.blocks.shape[0] == 2
    a = gm.bifurcation(P, om, 20, 4, engine="direct")
    b = gm.bifurcation(P, om, 20, 4, engine="ensemble")
    assert np.max(np.abs(a.points - b.points)) / (1.0 + np.max(np.abs(a.points))) < 1e-11
    la = gm.lyapunov_curve(P, om, 20, 30, engine="direct").lam
    lb = gm.lyapunov_curve(P, om, 20, 30, engine="ensemble").lam
    assert np.max(np.abs(la - lb)) < 1e-6


def test_results_do_not_depend_on_block_fill_or_threads():
    ref = ensemble.section(P, OMS, 30, 6, 0.05, gm.PAPER_X0, 1e6)[0]
    for lanes in (1, 3, 5):
        assert np.array_equal(ensemble.section(P, OMS, 30, 6, 0.05, gm.PAPER_X0, 1e6,
                                               lanes=lanes)[0], ref)
    lam = ensemble.max_lyapunov(P, OMS, 20, 30, 0.05, gm.PAPER_X0, 1e-8, 1e6)[0]
    old = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        one = ensemble.section(P, OMS, 30, 6, 0.05, gm.PAPER_X0, 1e6)[0]
        lam1 = ensemble.max_lyapunov(P, OMS, 20, 30, 0.05, gm.PAPER_X0, 1e-8, 1e6)[0]
    finally:
        numba.set_num_threads(old)
    assert np.array_equal(one, ref) and np.array_equal(lam1, lam)
    lam3 = ensemble.max_lyapunov(P, OMS, 20, 30, 0.05, gm.PAPER_X0, 1e-8, 1e6, lanes=3)[0]
    assert np.array_equal(lam3, lam)


def test_exponents_match_the_direct_path():
    a = gm.lyapunov_curve(P, OMS, 50, 100, engine="direct")
    b = gm.lyapunov_curve(P, OMS, 50, 100, engine="ensemble")
    assert a.status == b.status
    # the renormalised separation starts at 1e-8, so rounding differences of 1e-16 in
    # the states show at ~1e-8 relative in the exponent
    assert np.max(np.abs(a.lam - b.lam)) < 1e-6


def test_sampling_from_the_start_and_one_point():
    a = gm.bifurcation(P, OMS[:5], 0, 3, engine="direct")
    b = gm.bifurcation(P, OMS[:5], 0, 3, engine="ensemble")
    assert np.array_equal(b.points[:, 0], a.points[:, 0])        # the initial state
    assert np.max(np.abs(a.points - b.points)) < 1e-12


def test_divergence_is_flagged_like_the_direct_path():
    lit = P.replace(mesh_sign="literal", eccentric="literal")
    a = gm.bifurcation(lit, OMS[::8], 200, 4, engine="direct")
    b = gm.bifurcation(lit, OMS[::8], 200, 4, engine="ensemble")
    assert a.status == b.status and any(s != "ok" for s in b.status)
    assert np.array_equal(np.isnan(a.points), np.isnan(b.points))
    la = gm.lyapunov_curve(lit, OMS[::8], 50, 50, engine="direct").lam
    lb = gm.lyapunov_curve(lit, OMS[::8], 50, 50, engine="ensemble").lam
    assert np.array_equal(np.isnan(la), np.isnan(lb))


def test_every_model_runs_on_lanes_and_the_tables_say_which_they_cannot_run():
    from gearmodel import api
    from gearmodel.model import perturbed_lanes
    pp = gm.GearParams.paper_perturbed()
    nearest = P.replace(sampling="nearest")
    assert "perturbations" in ensemble.supported(pp)
    assert "nearest" in ensemble.supported(nearest)
    assert "tooth" in ensemble.supported(P.replace(z1=20.5))
    assert ensemble.supported(P.replace(friction="coulomb", t_pass=0.05)) is None
    # the tables for what they can run, the forcing per lane for the rest
    assert api._lanes(P, "auto") is ensemble
    for p in (pp, nearest, pp.replace(sampling="nearest"), P.replace(z1=20.5)):
        assert api._lanes(p, "auto") is perturbed_lanes
        assert api._lanes(p, "ensemble") is perturbed_lanes
    assert api._lanes(P, "auto", renorm_periods=2) is perturbed_lanes
    assert api._lanes(P, "direct") is None
    b = gm.bifurcation(nearest, OMS[:3], 5, 2, engine="ensemble")
    assert b.settings["engine"] == "ensemble"
    with pytest.raises(ValueError, match="engine must be one of"):
        gm.bifurcation(P, OMS[:3], 5, 2, engine="simd")
    with pytest.raises(ValueError, match="engine must be one of"):
        api.engine_used(P, "lanes")


def test_auto_shares_cache_entries_with_the_engine_it_picks(tmp_path, monkeypatch):
    from gearmodel import api
    from gearmodel.services import cache
    monkeypatch.setenv("GEARMODEL_CACHE", str(tmp_path))
    assert api.engine_used(P, "auto") == "ensemble"
    pp = gm.GearParams.paper_perturbed()
    assert api.engine_used(pp, "auto") == "ensemble"
    assert api.engine_used(P, "auto", renorm_periods=2) == "ensemble"
    assert api.engine_used(pp, "direct") == "direct"
    a = cache.bifurcation(P, OMS[:4], 5, 2, engine="auto")
    assert list(tmp_path.glob("*.npz"))
    n = len(list(tmp_path.glob("*.npz")))
    b = cache.bifurcation(P, OMS[:4], 5, 2, engine="ensemble")      # a hit: no new entry
    assert len(list(tmp_path.glob("*.npz"))) == n and np.array_equal(a.points, b.points)


def test_the_plan_fills_whole_blocks_of_one_n_first():
    om = np.linspace(1.0, 3.1, 351)
    plan = ensemble.Plan(P, om, 0.05)
    counts = np.unique(plan.N, return_counts=True)[1]
    n_blocks = plan.N[plan.blocks]
    one_n = (n_blocks == n_blocks[:, :1]).all(axis=1)
    assert one_n.sum() >= (counts // ensemble.LANES).sum()
    # every frequency in exactly one block (a padded block repeats its last one)
    firsts = [j for b in plan.blocks for i, j in enumerate(b) if i == 0 or b[i - 1] != j]
    assert sorted(firsts) == list(range(om.size))
    assert np.all(np.diff(plan.block_n) <= 0)            # costly blocks first


@pytest.mark.parametrize("p", [P, P.replace(friction="coulomb", t_pass=0.054)],
                         ids=["paper", "coulomb_t"])
def test_a_block_of_one_n_equals_a_mixed_block_bitwise(p):
    # seven frequencies with one N and one with another: one mixed block; with lanes=1
    # each runs in a block of its own (one N, forcing evaluated once for all lanes)
    h = 0.005 if p.t_pass else 0.05
    T = 2 * np.pi / np.linspace(1.5, 1.5004, 7)
    n = np.ceil(T / h)
    assert len(set(n.tolist())) == 1
    om = np.append(np.linspace(1.5, 1.5004, 7), 2.2)
    plan = ensemble.Plan(p, om, h)
    assert plan.blocks.shape[0] == 1 and len(set(plan.N[plan.blocks[0]].tolist())) == 2
    mixed = ensemble.section(p, om, 10, 3, h, gm.PAPER_X0, 1e6)
    alone = ensemble.section(p, om, 10, 3, h, gm.PAPER_X0, 1e6, lanes=1)
    assert np.array_equal(mixed[0], alone[0]) and np.array_equal(mixed[1], alone[1])
    lam_m = ensemble.max_lyapunov(p, om, 5, 6, h, gm.PAPER_X0, 1e-8, 1e6)[0]
    lam_a = ensemble.max_lyapunov(p, om, 5, 6, h, gm.PAPER_X0, 1e-8, 1e6, lanes=1)[0]
    assert np.array_equal(lam_m, lam_a)


LIT = P.replace(mesh_sign="literal", eccentric="literal")      # diverges on OMS


@pytest.mark.parametrize("p, sweep, lanes", [
    (P, (300, 20, 100, 150), 8),            # the exponent ends before the samples
    (P, (20, 5, 30, 40), 3),                # ... after them; blocks filled to 3 lanes
    (LIT, (200, 4, 10, 20), 8),             # diverges after the exponent, before the samples
    (LIT, (5, 3, 100, 150), 8),             # ... after the samples, before the exponent ends
    (P.replace(friction="coulomb", t_pass=0.054), (10, 3, 5, 6), 8)],
    ids=["exponent_first", "samples_first_3_lanes", "lit_samples_fail",
         "lit_exponent_fails", "coulomb_t"])
def test_one_run_gives_the_section_and_the_exponents_bitwise(p, sweep, lanes):
    ntr, npt, lt, lp = sweep
    h = 0.005 if p.t_pass else 0.05
    pts, st, H = ensemble.section(p, OMS, ntr, npt, h, gm.PAPER_X0, p.bound, lanes=lanes)
    lam, lst, err = ensemble.max_lyapunov(p, OMS, lt, lp, h, gm.PAPER_X0, 1e-8, p.bound,
                                          lanes=lanes)
    got = ensemble.diagram(p, OMS, ntr, npt, lt, lp, h, gm.PAPER_X0, 1e-8, p.bound,
                           lanes=lanes)
    for a, b in zip((pts, st, H, lam, lst, err), got):
        assert np.array_equal(a, b, equal_nan=True)
    if p is LIT:
        # the case the parametrisation is for: one part fails where the other does not
        assert np.any((st != 0) != (lst != 0))


@pytest.mark.parametrize("p", [P, gm.GearParams.paper_perturbed()], ids=["tables", "perturbed"])
def test_bifurcation_and_lyapunov_equals_the_two_calls(p):
    om = OMS[::4]
    bif, curve = gm.bifurcation_and_lyapunov(p, om, 30, 4, 20, 25, seed=3)
    b = gm.bifurcation(p, om, 30, 4, seed=3)
    c = gm.lyapunov_curve(p, om, 20, 25, seed=3)
    assert np.array_equal(bif.points, b.points) and bif.status == b.status
    assert np.array_equal(bif.h, b.h) and bif.settings == b.settings
    assert np.array_equal(curve.lam, c.lam) and curve.status == c.status
    assert curve.settings == c.settings
    with pytest.raises(ValueError, match="lyap_periods"):
        gm.bifurcation_and_lyapunov(P, om, 30, 4, 20, 0)


def test_the_cached_pair_fills_both_entries(tmp_path, monkeypatch):
    from gearmodel.services import cache
    monkeypatch.setenv("GEARMODEL_CACHE", str(tmp_path))
    om = OMS[:6]
    bif, curve = cache.bifurcation_and_lyapunov(P, om, 10, 3, 5, 8)
    assert len(list(tmp_path.glob("*.npz"))) == 2
    b = cache.bifurcation(P, om, 10, 3)                              # hits
    c = cache.lyapunov_curve(P, om, 5, 8)
    assert len(list(tmp_path.glob("*.npz"))) == 2
    assert np.array_equal(b.points, bif.points) and np.array_equal(c.lam, curve.lam)
    # one stored, the other computed alone and stored
    b2, c2 = cache.bifurcation_and_lyapunov(P, om, 10, 3, 6, 8)
    assert len(list(tmp_path.glob("*.npz"))) == 3 and np.array_equal(b2.points, b.points)
    assert np.array_equal(c2.lam, gm.lyapunov_curve(P, om, 6, 8).lam)


def test_a_one_frequency_sweep_compiles_no_read_only_signature():
    # with one frequency the lanes' initial states were a read-only broadcast view, and
    # each lane kernel compiled (and cached) a second signature on first use
    from gearmodel.model import perturbed_lanes
    from gearmodel.model.ensemble import sweeps
    pp = gm.GearParams.paper_perturbed()
    gm.lyapunov_curve(P, [1.7], 4, 4)
    gm.bifurcation(P, [1.7], 4, 2)
    gm.bifurcation(pp, [1.7], 4, 2, seed=1)
    gm.lyapunov_curve(pp, [1.7], 4, 4, seed=1)
    kernels = [sweeps._benettin_blocks, sweeps._section_blocks, perturbed_lanes._setup]
    assert all(k.signatures for k in kernels)
    ro = [(k.py_func.__name__, t) for k in kernels for sig in k.signatures for t in sig
          if isinstance(t, numba.types.Array) and not t.mutable]
    assert ro == []
