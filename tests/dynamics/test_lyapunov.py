"""Lyapunov exponents against published and analytic values."""

import numpy as np
import pytest

import gearmodel as gm
from gearmodel import dynamics as dyn
from gearmodel.paper import verification as ver
from gearmodel.model.textbook import linear_jac, linear_rhs

# the checks of chapter 7 (07_verification) are the functions of gearmodel.paper.verification;
# the known answers are written here, not taken from that module
LAMBDA1 = 0.9056          # Sprott (2003), table A.1
SUM = -(10.0 + 1.0 + 8.0 / 3.0)


@pytest.mark.slow
def test_lorenz_maximal_exponent_benettin():
    lam = ver.lorenz_max_lyapunov(np.array([10.0, 28.0, 8.0 / 3.0]))
    assert lam == pytest.approx(LAMBDA1, rel=0.03)


@pytest.mark.slow
def test_lorenz_spectrum_qr():
    spec = ver.lorenz_spectrum(np.array([10.0, 28.0, 8.0 / 3.0]))
    assert spec[0] == pytest.approx(LAMBDA1, rel=0.03)
    assert abs(spec[1]) < 0.02
    assert spec.sum() == pytest.approx(SUM, rel=0.005)


@pytest.mark.slow
def test_lorenz_stable_setting_has_no_positive_exponent():
    # rho = 20 < 24.74: the fixed points C+- are stable attractors
    p = np.array([10.0, 20.0, 8.0 / 3.0])
    assert ver.lorenz_max_lyapunov(p, 20000, 50000) <= 0.0


def test_linear_system_exponents_are_the_real_parts_of_the_eigenvalues():
    A = np.array([[-0.5, 2.0, 0.3], [0.0, -1.0, 1.0], [0.0, 0.0, -2.0]])
    spec = ver.linear_spectrum(A)
    np.testing.assert_allclose(spec, [-0.5, -1.0, -2.0], atol=2e-3)
    # the finite-time bias of the non-normal A decays like 1/T: average over T = 2000
    lam = dyn.max_lyapunov(linear_rhs, [1.0, 1.0, 1.0], A.ravel(), 0.01, 1000, 200000)
    assert lam == pytest.approx(-0.5, abs=2e-3)
    lam_jac = dyn.max_lyapunov(linear_rhs, [1.0, 1.0, 1.0], A.ravel(), 0.01, 0, 50000,
                               jac=linear_jac)
    assert lam_jac == pytest.approx(-0.5, abs=2e-3)


def test_gear_spectrum_sum_equals_the_mean_trace():
    p = gm.GearParams.paper()
    spec = gm.lyapunov_spectrum(p, 1.2, n_transient=300, n_periods=600)
    trace = -2 * (p.gamma_px + p.gamma_py + p.gamma_gx + p.gamma_gy + p.gamma_h1
                  + p.gamma_h2 + p.gamma_h3)
    assert ver.damping_trace(p) == pytest.approx(trace, rel=1e-12)
    assert spec.sum() == pytest.approx(ver.damping_trace(p), rel=1e-6)
    # a stable period-1 orbit: every exponent negative
    assert spec[0] < 0


@pytest.mark.slow
def test_gear_benettin_agrees_with_the_linearised_flow():
    p = gm.GearParams.paper()
    # periodic: the two slowest exponents (-0.0028, -0.0029) are nearly degenerate, so
    # Benettin's estimate converges slowly to the top one; both must be clearly negative
    lam = gm.max_lyapunov(p, 1.2, n_transient=300, n_periods=600)
    spec = gm.lyapunov_spectrum(p, 1.2, n_transient=300, n_periods=600)
    assert lam < 0 and spec[0] < 0 and abs(lam - spec[0]) < 1e-3
    # chaotic (w_h* = 2.3): finite-time estimates of the same positive exponent
    lam = gm.max_lyapunov(p, 2.3, n_transient=1000, n_periods=3000)
    spec = gm.lyapunov_spectrum(p, 2.3, n_transient=1000, n_periods=3000)
    assert spec[0] > 0.01 and lam == pytest.approx(spec[0], rel=0.15)


def test_sweep_equals_single_calls():
    p = gm.GearParams.paper()
    oms = np.array([1.0, 1.9, 2.3])
    curve = gm.lyapunov_curve(p, oms, 200, 200, engine="direct")   # the bitwise reference
    for w, lam in zip(oms, curve.lam):
        assert gm.max_lyapunov(p, w, 200, 200) == lam
