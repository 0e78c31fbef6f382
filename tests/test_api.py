"""The gear analyses: bad inputs, determinism, threads, seeds and divergence."""

import numba
import numpy as np
import pytest

import gearmodel as gm
from gearmodel.model.perturbation import Perturbation, hold_window, root_sequence

P = gm.GearParams.paper()


@pytest.mark.parametrize("call,exc,message", [
    (lambda: gm.simulate(P, -1.0, 10), ValueError, "omega must be > 0"),
    (lambda: gm.simulate(P, float("nan"), 10), ValueError, "omega must be finite"),
    (lambda: gm.simulate(P, 1.0, 0), ValueError, "n_periods must be an integer >= 1"),
    (lambda: gm.simulate(P, 1.0, 2.5), TypeError, "n_periods must be an integer"),
    (lambda: gm.simulate(P, 1.0, 10, h_max=0.0), ValueError, "h_max must be > 0"),
    (lambda: gm.simulate(P, 1.0, 10, h_max=7.0), ValueError, "h_max must be <= the mesh"),
    (lambda: gm.simulate(P, 1.0, 10, x0=[0.0] * 9), ValueError, r"x0 must have shape \(10,\)"),
    (lambda: gm.simulate(P, 1.0, 10, x0=[np.nan] * 10), ValueError, "x0 must be finite"),
    (lambda: gm.simulate(P, 1.0, 10, seed=1.5), TypeError, "seed must be None"),
    (lambda: gm.simulate(P, 1.0, 10, seed=-3), ValueError, "seed must be a non-negative"),
    (lambda: gm.simulate({"k_w": 0}, 1.0, 10), TypeError, "p must be a GearParams"),
    (lambda: gm.poincare(P, 1.0, 10, 0), ValueError, "n_points must be an integer >= 1"),
    (lambda: gm.poincare(P, 1.0, -1, 5), ValueError, "n_transient must be an integer >= 0"),
    (lambda: gm.bifurcation(P, [], 10, 5), ValueError, "omegas must be a non-empty"),
    (lambda: gm.bifurcation(P, [1.0, 0.9], 10, 5), ValueError, "strictly increasing"),
    (lambda: gm.bifurcation(P, [0.0, 1.0], 10, 5), ValueError, "omegas must be > 0"),
    (lambda: gm.bifurcation(P, [[1.0, 2.0]], 10, 5), ValueError, "1-D grid"),
    (lambda: gm.lyapunov_curve(P, [1.0], 10, 0), ValueError, "n_periods must be"),
    (lambda: gm.max_lyapunov(P, 1.0, 10, 10, d0=0), ValueError, "d0 must be > 0"),
    (lambda: gm.lyapunov_spectrum(gm.GearParams.paper_perturbed(), 1.0), ValueError,
     "unperturbed"),
    (lambda: gm.regime(np.zeros((5, 3))), ValueError, r"shape \(n_points, 10\).*\(5, 3\)"),
    (lambda: gm.regime(np.zeros(10)), ValueError, r"shape \(n_points, 10\)"),
    (lambda: gm.regime([["a"] * 10] * 3), TypeError, "points must be"),
])
def test_bad_inputs_raise_clear_errors(call, exc, message):
    with pytest.raises(exc, match=message):
        call()


def test_the_shared_argument_checks_and_the_meaning_of_engine():
    a = gm.api.arguments
    # the orbit analyses' step count is the exact rule of the trajectories and sweeps
    for w in (0.9, 1.85, 2.3):
        assert a.mesh_steps(w, 0.05) == int(a.steps(P, np.array([w]), 0.05)[1][0])
    with pytest.raises(ValueError, match="h_max must be <= the mesh period"):
        a.mesh_steps(1.0, 7.0)
    with pytest.raises(ValueError, match="omegas must be > 0"):
        a.frequency_grid([0.0, 1.0])
    with pytest.raises(ValueError, match="engine must be one of"):
        a.sweep_engine("lanes")
    # the analyses that have only the tabulated lanes: "auto" falls back, "ensemble" insists
    pp = gm.GearParams.paper_perturbed()
    assert a.uses_tabulated_lanes(P, "auto") and a.uses_tabulated_lanes(P, "ensemble")
    assert not a.uses_tabulated_lanes(P, "direct") and not a.uses_tabulated_lanes(pp, "auto")
    with pytest.raises(ValueError, match="engine 'ensemble' cannot run this model"):
        a.uses_tabulated_lanes(pp, "ensemble")


def test_bifurcation_row_equals_a_single_poincare_call():
    # the direct engine is the bitwise reference (the default "auto" runs the ensemble,
    # equal to it to rounding: tests/model/test_ensemble.py)
    oms = np.array([0.9, 1.85, 2.3])
    b = gm.bifurcation(P, oms, 50, 8, engine="direct")
    for j, w in enumerate(oms):
        assert np.array_equal(b.points[j], gm.poincare(P, w, 50, 8))


@pytest.mark.skipif(numba.config.NUMBA_NUM_THREADS < 2,
                    reason="one thread only: there is no other thread count to compare")
def test_results_do_not_depend_on_the_thread_count():
    oms = np.linspace(1.0, 2.6, 9)
    pp = gm.GearParams.paper_perturbed()
    old = numba.get_num_threads()
    try:
        out = {}
        for n in (1, 2):
            numba.set_num_threads(n)
            b = gm.bifurcation(pp, oms, 40, 6, seed=11)
            c = gm.lyapunov_curve(P, oms, 40, 40)
            out[n] = (b.points, c.lam)
    finally:
        numba.set_num_threads(old)
    a, b2 = out.values()
    assert np.array_equal(a[0], b2[0], equal_nan=True)
    assert np.array_equal(a[1], b2[1], equal_nan=True)


def test_same_seed_same_result_different_seed_different_result():
    pp = gm.GearParams.paper_perturbed()
    a = gm.poincare(pp, 1.7, 30, 10, seed=5)
    b = gm.poincare(pp, 1.7, 30, 10, seed=5)
    c = gm.poincare(pp, 1.7, 30, 10, seed=6)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)
    # and the unperturbed run differs from both
    assert not np.array_equal(a, gm.poincare(P, 1.7, 30, 10))


def test_a_seed_sequence_is_not_consumed():
    ss = np.random.SeedSequence(99)
    pp = gm.GearParams.paper_perturbed()
    b1 = gm.bifurcation(pp, [1.0, 2.0], 20, 4, seed=ss)
    b2 = gm.bifurcation(pp, [1.0, 2.0], 20, 4, seed=ss)
    assert np.array_equal(b1.points, b2.points)
    assert b1.settings["seed_entropy"] == "99"


@pytest.mark.parametrize("mode,div", [("per_step", 1), ("held", 1), ("held", 3)])
def test_noise_stream_does_not_depend_on_the_block_size(mode, div):
    # with h = tau / 3 the block edges 7 and 500 fall inside a hold window
    pp = gm.GearParams.paper_perturbed(noise_mode=mode)
    h = hold_window(pp, 1.7) / div
    whole = Perturbation(pp, h, root_sequence(3), omega=1.7).block(0, 1000)
    src = Perturbation(pp, h, root_sequence(3), omega=1.7)
    parts = np.concatenate([src.block(a, b) for a, b in [(0, 7), (7, 500), (500, 1000)]])
    assert np.array_equal(whole, parts)
    assert np.all(whole[:, :10].std(axis=0) > 0)
    with pytest.raises(RuntimeError, match="in order"):
        src.block(0, 10)


@pytest.mark.parametrize("omega", [0.7, 1.7, 2.9])
def test_held_noise_is_the_per_step_noise_at_the_book_step(omega):
    # the window is the book's exact-sampling step, so nothing the book drew changes
    pp = gm.GearParams.paper_perturbed()
    h, _ = gm.api.arguments.step(pp, omega, pp.noise_hold)
    assert h == hold_window(pp, omega)
    held = Perturbation(pp, h, root_sequence(5), t0=2 * h, omega=omega).block(0, 800)
    step = Perturbation(pp.replace(noise_mode="per_step"), h, root_sequence(5),
                        t0=2 * h).block(0, 800)
    assert np.array_equal(held, step)


@pytest.mark.parametrize("div", [2, 3])
def test_held_noise_does_not_depend_on_the_step(div):
    # h = tau / div: every draw is read by div consecutive steps, the draws those of h = tau
    pp = gm.GearParams.paper_perturbed()
    tau = hold_window(pp, 1.3)
    coarse = Perturbation(pp, tau, root_sequence(6), omega=1.3).block(0, 300)
    fine = Perturbation(pp, tau / div, root_sequence(6), omega=1.3).block(0, 300 * div)
    assert np.array_equal(fine[:, :10], np.repeat(coarse[:, :10], div, axis=0))
    # the phase sums the same frequency deltas over the same time (to rounding)
    tk = np.arange(300) * tau
    assert np.allclose(fine[::div, 10] + fine[::div, 9] * tk,
                       coarse[:, 10] + coarse[:, 9] * tk, rtol=0, atol=1e-15)


def test_held_noise_needs_the_mesh_frequency():
    with pytest.raises(ValueError, match="omega must be > 0"):
        Perturbation(gm.GearParams.paper_perturbed(), 0.05, root_sequence(1))
    with pytest.raises(ValueError, match="noise_hold must be > 0"):
        gm.GearParams.paper_perturbed(noise_hold=0.0)


@pytest.mark.parametrize("sig", [{}, dict(sigma_px=0.0, sigma_F=0.0), dict(sigma_omega=0.0)],
                         ids=["all", "some", "no_frequency"])
def test_noise_rows_are_the_scaled_draws_and_the_summed_phase(sig):
    # the reference: section 3.4's deltas, z sigma, and the phase offset
    # phi[k] = h sum_{j<k} d_w[j] - d_w[k] t_k, computed with numpy from the same stream
    pp = gm.GearParams.paper_perturbed(noise_mode="per_step", **sig)
    h, t0 = 0.05, 2.0
    src = Perturbation(pp, h, root_sequence(4), t0=t0)
    got = np.concatenate([src.block(0, 300), src.block(300, 1000)])
    sigma = np.array([getattr(pp, n) for n in gm.model.layout.SIGMA_FIELDS])
    active = np.flatnonzero(sigma > 0)
    gen = np.random.Generator(np.random.PCG64(root_sequence(4)))
    z = np.concatenate([gen.standard_normal((300, active.size)),
                        gen.standard_normal((700, active.size))])
    want = np.zeros((1000, 11))
    want[:, active] = z * sigma[active]
    if sigma[9] > 0:
        dw = want[:, 9]
        tk = t0 + np.arange(1000) * h
        want[:, 10] = np.cumsum(np.concatenate(([0.0], h * dw)))[:-1] - dw * tk
    assert np.array_equal(got, want)


def test_per_run_noise_is_constant_over_the_run():
    pp = gm.GearParams.paper_perturbed(noise_mode="per_run")
    blk = Perturbation(pp, 0.05, root_sequence(1)).block(0, 50)
    assert np.all(blk == blk[0]) and np.any(blk[0] != 0)


def test_noise_variances_match_the_sigmas():
    pp = gm.GearParams.paper_perturbed(sigma_F=0.12)
    blk = Perturbation(pp, 0.05, root_sequence(8), omega=1.0).block(0, 200000)
    assert blk[:, 8].std() == pytest.approx(0.12, rel=0.01)
    assert blk[:, 9].std() == pytest.approx(5e-5, rel=0.01)


def test_divergence_is_a_result_not_a_crash():
    # a bound inside the attractor of some frequencies makes those rows "diverge"
    # (start both on the w = 1.0 orbit, whose |x_i| stay below 1.36; at 2.3 they reach 1.6)
    x0 = gm.poincare(P, 1.0, 2000, 1)[0]
    p = P.replace(bound=1.5)
    b = gm.bifurcation(p, [1.0, 2.3], 200, 10, x0=x0)
    assert b.status[0] == "ok"
    assert b.status[1] == "diverged (bound)"
    assert np.isnan(b.points[1]).all()
    assert [r.label for r in b.regimes()] == ["period-1", "diverged"]
    assert np.isnan(gm.max_lyapunov(p, 2.3, 200, 100, x0=x0))


def test_nearest_step_sampling_turns_period_one_into_many_points():
    w = 1.2
    exact = gm.poincare(P, w, 1500, 40)
    near = gm.poincare(P.replace(sampling="nearest"), w, 1500, 40)
    r_exact = gm.regime(exact)
    r_near = gm.regime(near)
    assert r_exact.label == "period-1"
    assert r_near.label != "period-1"


def test_contact_growth_rate_is_negative_for_the_model_and_positive_for_printed_signs():
    # the printed sign of the mesh force in (11) makes the contact motion self-amplifying;
    # the corrected one (Newton's third law) is damped
    base = gm.GearParams.paper()
    assert gm.contact_growth_rate(base, 1.5) < 0
    assert gm.contact_growth_rate(base.replace(mesh_sign="literal"), 1.5) > 0
    with pytest.raises(ValueError, match="omega"):
        gm.contact_growth_rate(base, 0.0)
    with pytest.raises(ValueError, match="n_phases"):
        gm.contact_growth_rate(base, 1.0, n_phases=0)


@pytest.mark.parametrize("p", [P, gm.GearParams.paper_perturbed()], ids=["plain", "perturbed"])
def test_sweeps_in_blocks_equal_one_block_bitwise(monkeypatch, p):
    # the sweeps run their frequencies block after block (Ctrl-C, progress bars); a block
    # of one thread's worth of rows must give the same bits as the whole grid at once
    # (19 rows: the lanes' first block is one lane block, 8 rows, then blocks of others)
    oms = np.linspace(1.0, 3.0, 19)
    whole = gm.bifurcation(p, oms, 30, 6, seed=4), gm.lyapunov_curve(p, oms, 20, 30, seed=4)
    monkeypatch.setattr(gm.api.sweeps, "BLOCK_STEPS", 1)
    blocks = gm.api.row_blocks(np.full(19, 100.0))
    assert blocks[0] == slice(0, 1) and blocks[-1].stop == 19
    assert all(a.stop == b.start for a, b in zip(blocks, blocks[1:]))
    assert len(blocks) == 1 + -(-18 // max(1, numba.get_num_threads()))
    with gm.api.progress_bars():
        parts = gm.bifurcation(p, oms, 30, 6, seed=4), gm.lyapunov_curve(p, oms, 20, 30, seed=4)
    assert np.array_equal(whole[0].points, parts[0].points, equal_nan=True)
    assert whole[0].status == parts[0].status and np.array_equal(whole[0].h, parts[0].h)
    assert np.array_equal(whole[1].lam, parts[1].lam, equal_nan=True)
    assert whole[1].status == parts[1].status


@pytest.mark.parametrize("first", [1, 3, 8, 40])
def test_blocks_cover_every_row_once_and_a_first_lane_block_takes_the_cheap_end(first):
    # steps falling with the row, as along an increasing frequency grid (N = T / h)
    steps = np.linspace(5000.0, 1500.0, 30)
    blocks = gm.api.row_blocks(steps, 2, first)
    rows = np.concatenate([np.arange(30)[b] for b in blocks])
    assert sorted(rows.tolist()) == list(range(30))            # each row exactly once
    lead = blocks[0]
    assert lead.stop - lead.start == min(first, 30)
    # one row: row 0 (so the kernels load where Ctrl-C can stop them); a lane block:
    # the cheapest end, since it runs alone on the calling thread
    assert lead == (slice(0, 1) if first == 1 else slice(30 - min(first, 30), 30)
                    if first < 30 else slice(0, 30))
    assert all(a.stop == b.start for a, b in zip(blocks[1:], blocks[2:]))


def test_progress_bars_obey_tqdm_disable(monkeypatch):
    # an explicit tqdm(disable=...) overrides tqdm's own reading of $TQDM_DISABLE
    monkeypatch.delenv("TQDM_DISABLE", raising=False)
    assert gm.api.bar_disabled(True) is None and gm.api.bar_disabled(False) is True
    monkeypatch.setenv("TQDM_DISABLE", "1")
    assert gm.api.bar_disabled(True) is True


def test_every_sweep_defaults_to_the_fast_engine_and_its_blocks_change_nothing(monkeypatch):
    # "auto" is the default of the sweeps and of their cached versions; it runs the
    # ensemble engine block after block (Ctrl-C, progress bars), and how the frequencies
    # are split into blocks does not change a bit
    import inspect

    from gearmodel import api
    from gearmodel.services import cache, maps
    for f in (gm.bifurcation, gm.lyapunov_curve, cache.bifurcation, cache.lyapunov_curve):
        assert inspect.signature(f).parameters["engine"].default == "auto"
    assert maps.MapSettings().engine == "auto"
    oms = np.linspace(1.0, 3.1, 23)
    b = gm.bifurcation(P, oms, 40, 6)
    c = gm.lyapunov_curve(P, oms, 20, 40)
    assert b.settings["engine"] == c.settings["engine"] == "ensemble"
    monkeypatch.setattr(api.sweeps, "BLOCK_STEPS", 50)   # blocks of two or three rows
    assert len(api.row_blocks((40 + 6) * np.full(oms.size, 60.0),
                              api.ENSEMBLE_BLOCK_FACTOR)) > 5
    b2 = gm.bifurcation(P, oms, 40, 6)
    c2 = gm.lyapunov_curve(P, oms, 20, 40)
    assert np.array_equal(b.points, b2.points, equal_nan=True) and b.status == b2.status
    assert np.array_equal(c.lam, c2.lam, equal_nan=True) and c.status == c2.status


def test_distinct_points_counts_a_cloud_the_classification_merges():
    pts = np.zeros((100, 10))
    pts[:, 8] = 1.0 + 2e-6 * np.arange(100)      # a line of 100 points 2e-6 apart in x9
    pts[:, 9] = 4e-3
    assert gm.api.distinct_points(pts) == 100
    assert gm.regime(pts).n_distinct < 100      # CLASSIFY's tolerance merges them
    assert gm.api.distinct_points(np.repeat(pts[:1], 5, axis=0)) == 1
    assert gm.api.distinct_points(pts, tol=1.0) == 1
    with pytest.raises(ValueError, match="tol must be >= 0"):
        gm.api.distinct_points(pts, tol=-1.0)
    with pytest.raises(ValueError, match=r"shape \(n, 10\)"):
        gm.api.distinct_points(pts[:, :9])
