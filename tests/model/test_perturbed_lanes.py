"""The lanes with the forcing evaluated per lane (gearmodel.model.perturbed_lanes) against the
direct path: perturbed models, nearest-step sampling, non-integer tooth numbers."""

import numba
import numpy as np
import pytest

import gearmodel as gm
from gearmodel import api
from gearmodel.model import perturbed_lanes
from gearmodel.model.perturbation import Perturbation

P = gm.GearParams.paper()
PP = gm.GearParams.paper_perturbed()
OMS = np.linspace(1.0, 3.1, 24)

CASES = {
    "section_3_4": PP,
    "load_0.12": PP.replace(sigma_F=0.12),
    # a frequency perturbation 100 times the paper's: the phase far off the tables' grid
    "frequency_only": P.replace(sigma_omega=5e-3),
    "coulomb": PP.replace(friction="coulomb"),
    "smoothed": PP.replace(friction="smoothed"),
    "kw_phase": PP.replace(k_w=0.248, kw_mode="phase"),
    "kw_amplitude": PP.replace(k_w=0.32),
    "literal_eccentric": PP.replace(eccentric="literal"),
    "unequal_teeth": PP.replace(z2=37.0),
    "per_run": PP.replace(noise_mode="per_run", sigma_F=0.05),
    # unperturbed models the tables cannot run: h = h_max and the step nearest to kT,
    # and an eccentric angle theta / z with no finite period
    "nearest": P.replace(sampling="nearest"),
    "nearest_perturbed": PP.replace(sampling="nearest"),
    "non_integer_teeth": P.replace(z2=37.5),
}


@pytest.mark.parametrize("name", CASES)
def test_section_equals_the_direct_path_to_rounding(name):
    # the same noise (child j of the seed drives frequency j on both engines); the only
    # differences are sincos against libm (2 ulp) and no FMA contraction
    p = CASES[name]
    a = gm.bifurcation(p, OMS, 22, 8, seed=11, engine="direct")
    b = gm.bifurcation(p, OMS, 22, 8, seed=11, engine="ensemble")
    assert b.settings["engine"] == "ensemble"
    if p.perturbed:
        assert b.settings["seed_entropy"] == a.settings["seed_entropy"]
    assert np.array_equal(a.h, b.h) and a.status == b.status
    scale = 1.0 + np.max(np.abs(a.points))
    # 30 mesh periods: the ulps of the first grow with the dynamics, fastest at k_w = 0.32
    # (chaotic over the whole range, claim K3) where they reach 1e-10
    assert np.max(np.abs(a.points - b.points)) / scale < 1e-9


@pytest.mark.parametrize("name", CASES)
def test_one_mesh_period_equals_the_direct_path_within_1e_13(name):
    # the map itself, from the paper's state: a few ulps of the forcing and the step
    p = CASES[name]
    a = gm.bifurcation(p, OMS, 0, 2, seed=11, engine="direct")
    b = gm.bifurcation(p, OMS, 0, 2, seed=11, engine="ensemble")
    assert np.array_equal(a.points[:, 0], b.points[:, 0])      # the initial state
    assert np.max(np.abs(a.points[:, 1] - b.points[:, 1])) < 1e-13


def test_passage_time_friction_equals_the_direct_path_to_rounding():
    p = PP.replace(friction="coulomb", t_pass=0.054)
    h = p.t_pass / 10
    a = gm.bifurcation(p, OMS[::4], 12, 4, h_max=h, seed=2, engine="direct")
    b = gm.bifurcation(p, OMS[::4], 12, 4, h_max=h, seed=2, engine="ensemble")
    assert a.status == b.status
    assert np.max(np.abs(a.points - b.points)) / (1.0 + np.max(np.abs(a.points))) < 1e-11


def test_long_runs_agree_on_attracting_orbits():
    # 300 mesh periods of noise: on an attracting period-1 orbit the two runs, driven by
    # the same noise, stay within rounding of each other (the sensitive regimes separate,
    # as any two runs differing by rounding do)
    om = np.linspace(1.0, 1.3, 8)
    a = gm.bifurcation(PP, om, 300, 6, seed=4, engine="direct")
    b = gm.bifurcation(PP, om, 300, 6, seed=4, engine="ensemble")
    assert np.max(np.abs(a.points - b.points)) < 1e-9
    # and the noise is felt: the sections differ from the unperturbed ones
    c = gm.bifurcation(P, om, 300, 6, engine="ensemble")
    assert np.max(np.abs(b.points - c.points)) > 1e-6


def _noises(p, omegas, seed, h_max=0.05):
    hs = api._steps(p, omegas, h_max)[0]
    kids = np.random.SeedSequence(seed).spawn(omegas.size)
    return [Perturbation(p, h, s, omega=w) for h, s, w in zip(hs, kids, omegas)]


def _section(p, omegas, seed, **kw):
    return perturbed_lanes.section(p, omegas, 15, 5, 0.05, gm.PAPER_X0, p.bound,
                                   _noises(p, omegas, seed), **kw)


def test_results_do_not_depend_on_block_fill_segments_or_threads(monkeypatch):
    p = CASES["load_0.12"]
    ref = _section(p, OMS, 9)
    for lanes in (1, 3, 5):
        got = _section(p, OMS, 9, lanes=lanes)
        assert np.array_equal(got[0], ref[0]) and np.array_equal(got[1], ref[1])
    old = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        one = _section(p, OMS, 9)
    finally:
        numba.set_num_threads(old)
    assert np.array_equal(one[0], ref[0])
    # segments of 100 steps: the noise of every frequency is drawn in other pieces
    monkeypatch.setattr(perturbed_lanes, "SEGMENT", 100)
    assert np.array_equal(_section(p, OMS, 9)[0], ref[0])


def test_divergence_is_flagged_like_the_direct_path():
    lit = PP.replace(mesh_sign="literal", eccentric="literal")
    a = gm.bifurcation(lit, OMS[::4], 200, 4, seed=1, engine="direct")
    b = gm.bifurcation(lit, OMS[::4], 200, 4, seed=1, engine="ensemble")
    assert a.status == b.status and any(s != "ok" for s in b.status)
    assert np.array_equal(np.isnan(a.points), np.isnan(b.points))


EXPONENT_CASES = {
    "section_3_4": (PP, 1),
    "nearest": (P.replace(sampling="nearest"), 1),
    "nearest_perturbed_coulomb": (PP.replace(sampling="nearest", friction="coulomb"), 1),
    "non_integer_teeth": (P.replace(z2=37.5), 1),
    # three periods between renormalisations (the tables renormalise every period)
    "renorm_3": (P, 3),
    "renorm_2_nearest": (P.replace(sampling="nearest"), 2),
}


@pytest.mark.parametrize("name", EXPONENT_CASES)
def test_exponents_equal_the_direct_path_to_rounding(name):
    # Benettin's schedule of the direct path (companion start, renormalisation steps,
    # averaging time): a step or an interval off would move the 24-period average by
    # 1e-4 or more; rounding moves it by about 1e-7
    p, r = EXPONENT_CASES[name]
    a = gm.lyapunov_curve(p, OMS, 12, 24, seed=5, renorm_periods=r, engine="direct")
    b = gm.lyapunov_curve(p, OMS, 12, 24, seed=5, renorm_periods=r, engine="ensemble")
    assert b.settings["engine"] == "ensemble" and a.status == b.status
    if p.perturbed:
        assert b.settings["seed_entropy"] == a.settings["seed_entropy"]
    assert b.settings["renorm_periods"] == r
    assert np.max(np.abs(a.lam - b.lam)) < 1e-6


def _exponents(p, omegas, seed, **kw):
    return perturbed_lanes.max_lyapunov(p, omegas, 10, 12, 0.05, gm.PAPER_X0, 1e-8, p.bound,
                                        _noises(p, omegas, seed), **kw)


def test_exponents_do_not_depend_on_block_fill_segments_or_threads(monkeypatch):
    p = CASES["nearest_perturbed"]
    ref = _exponents(p, OMS, 3, renorm_periods=2)
    assert np.all(np.isfinite(ref[0]))
    for lanes in (1, 5):
        got = _exponents(p, OMS, 3, renorm_periods=2, lanes=lanes)
        assert np.array_equal(got[0], ref[0]) and np.array_equal(got[1], ref[1])
    old = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        one = _exponents(p, OMS, 3, renorm_periods=2)
    finally:
        numba.set_num_threads(old)
    assert np.array_equal(one[0], ref[0])
    monkeypatch.setattr(perturbed_lanes, "SEGMENT", 100)
    assert np.array_equal(_exponents(p, OMS, 3, renorm_periods=2)[0], ref[0])


def test_exponent_divergence_is_flagged_like_the_direct_path():
    lit = PP.replace(mesh_sign="literal", eccentric="literal")
    a = gm.lyapunov_curve(lit, OMS[::4], 100, 50, seed=1, engine="direct")
    b = gm.lyapunov_curve(lit, OMS[::4], 100, 50, seed=1, engine="ensemble")
    assert a.status == b.status and any(s != "ok" for s in b.status)
    assert np.array_equal(np.isnan(a.lam), np.isnan(b.lam))


def test_unperturbed_lanes_draw_no_noise():
    # an unperturbed model needs no noise sources; its lanes read zero rows, so the
    # per-lane parameters are the model's own (the same section with and without a
    # source that draws nothing but zeros)
    p = P.replace(sampling="nearest")
    a = perturbed_lanes.section(p, OMS, 15, 5, 0.05, gm.PAPER_X0, p.bound)
    b = perturbed_lanes.section(p, OMS, 15, 5, 0.05, gm.PAPER_X0, p.bound,
                                _noises(p, OMS, 1))
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])


def test_samples_are_the_direct_schedule():
    from gearmodel.dynamics.integrate import schedule
    om = np.array([1.0, 1.37, 2.9])
    for p in (P, P.replace(sampling="nearest")):
        H, S = perturbed_lanes.samples(p, om, 7, 5, 0.05)
        for j, w in enumerate(om):
            h, steps = schedule(2.0 * np.pi / w, 0.05, 7, 5, p.sampling)
            assert H[j] == h and np.array_equal(S[j], steps)
