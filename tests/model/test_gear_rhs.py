"""The gear right-hand side against an independent transcription; the forcing laws."""

import itertools

import numpy as np
import pytest

import gearmodel as gm
from gearmodel.model import layout as L
from gearmodel.api import friction_trace
from gearmodel.model.gear import dead_zone, gear_jac, gear_rhs

from reference_model import reference_rhs

READINGS = list(itertools.product(("none", "coulomb", "smoothed"), ("amplitude", "phase"),
                                  ("corrected", "literal"), ("z2", "literal"), (0.0, 0.055)))


@pytest.mark.parametrize("friction,kw_mode,mesh_sign,eccentric,t_pass", READINGS)
def test_rhs_matches_independent_transcription(friction, kw_mode, mesh_sign, eccentric,
                                               t_pass):
    rng = np.random.default_rng(12345)
    p = gm.GearParams.paper(friction=friction, kw_mode=kw_mode, mesh_sign=mesh_sign,
                            eccentric=eccentric, t_pass=t_pass, k_w=0.248,
                            bearing=1.3, eta_py=0.9)
    prm = p.to_dict()
    names = ["d_px", "d_py", "d_gx", "d_gy", "d_ch1", "d_ch2", "d_ch3", "d_eps", "d_F",
             "d_omega", "phi"]
    out = np.empty(10)
    for trial in range(40):
        omega = rng.uniform(0.5, 4.0)
        t = rng.uniform(0.0, 500.0)
        x = rng.normal(0.0, 2.0, 10)
        pk = p.pack(omega)
        d = {}
        if trial % 2:
            vals = rng.normal(0.0, 1e-2, 11)
            d = dict(zip(names, vals))
            pk[L.NOISE0:L.NOISE0 + 11] = vals
        gear_rhs(t, x, pk, out)
        ref = reference_rhs(t, x, omega, prm, d)
        np.testing.assert_allclose(out, ref, rtol=1e-12, atol=1e-12)


def test_dead_zone_is_continuous_and_piecewise_linear():
    for u0 in (-1.0, 1.0):
        left, right = dead_zone(u0 - 1e-12), dead_zone(u0 + 1e-12)
        assert abs(left - right) < 1e-11
    assert dead_zone(0.3) == 0.0 and dead_zone(-0.99) == 0.0
    assert dead_zone(2.5) == pytest.approx(1.5) and dead_zone(-3.0) == pytest.approx(-2.0)


def test_coulomb_is_a_square_wave_of_amplitude_mu0():
    p = gm.GearParams.paper(friction="coulomb", mu0=0.07)
    omega = 1.7
    T = 2 * np.pi / omega
    t = np.linspace(0.0, 20 * T, 200001)[:-1]
    mu = friction_trace(p, omega, t)
    assert set(np.unique(np.round(mu, 12))) <= {-0.07, 0.0, 0.07}
    duty = np.mean(mu > 0)
    expected = (p.alpha_C - p.alpha_A) / (p.alpha_D - p.alpha_A)
    assert duty == pytest.approx(expected, abs=1e-3)
    # one switching cycle per mesh period
    switches = np.count_nonzero(np.diff(np.sign(mu)) > 0)
    assert switches in (19, 20)


def test_smoothed_coulomb_tends_to_coulomb_as_kappa_grows():
    omega = 1.7
    t = np.linspace(0.0, 10 * 2 * np.pi / omega, 50001)
    coul = friction_trace(gm.GearParams.paper(friction="coulomb"), omega, t)
    errs = []
    for kappa in (50.0, 500.0, 5e3, 5e4, 5e5):
        sm = friction_trace(gm.GearParams.paper(friction="smoothed", kappa=kappa), omega, t)
        errs.append(np.mean(np.abs(sm - coul)))
        assert np.max(np.abs(sm)) <= 0.05 * (1 + 1e-9) + 0.05 * 1.6 / np.pi
    assert all(b < a for a, b in zip(errs, errs[1:]))
    assert errs[-1] < 1e-3 * 0.05 * 10


def test_jacobian_matches_finite_differences_away_from_kinks():
    rng = np.random.default_rng(7)
    for friction in ("none", "coulomb", "smoothed"):
        p = gm.GearParams.paper(friction=friction, k_w=0.1)
        for _ in range(10):
            x = rng.normal(0.0, 3.0, 10)
            x[[0, 2, 4, 6, 8]] += np.where(np.abs(x[[0, 2, 4, 6, 8]]) < 1.01, 2.5, 0.0)
            t = rng.uniform(0, 100)
            pk = p.pack(1.3)
            J = np.empty((10, 10))
            gear_jac(t, x, pk, J)
            fd = np.empty((10, 10))
            a, b = np.empty(10), np.empty(10)
            for j in range(10):
                e = np.zeros(10)
                e[j] = 1e-6
                gear_rhs(t, x + e, pk, a)
                gear_rhs(t, x - e, pk, b)
                fd[:, j] = (a - b) / 2e-6
            np.testing.assert_allclose(J, fd, atol=1e-7)


def test_friction_switch_on_the_sampling_grid_is_evaluated_consistently():
    # the Coulomb cycle restarts exactly at t = kT, a stage time of every period: without
    # a consistent side of the jump, rounding made the period-1 orbit look "aperiodic"
    p = gm.GearParams.paper(friction="coulomb")
    pts = gm.poincare(p, 1.2, 2000, 64, h_max=0.05)
    assert gm.regime(pts).label == "period-1"
    omega = 1.2
    T = 2 * np.pi / omega
    ks = np.arange(1, 2000)
    vals = friction_trace(p, omega, ks * T)
    assert np.all(vals == p.mu0)          # the right limit, every period
