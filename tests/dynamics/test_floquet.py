"""Monodromy matrices (dynamics/floquet.py) against closed forms and published values."""

import math

import numpy as np
import pytest
import scipy.linalg
import scipy.optimize
import scipy.special

from gearmodel import dynamics as dyn
from gearmodel.model.textbook import (dead_zone_jac, dead_zone_rhs, forced_oscillator_jac,
                                forced_oscillator_rhs, mathieu_duffing_jac,
                                mathieu_duffing_rhs, mathieu_jac, mathieu_rhs,
                                saddle_node_jac, saddle_node_rhs)


def _mathieu_trace(a, q, n_steps):
    _, M = dyn.monodromy(mathieu_rhs, mathieu_jac, [1.0, 0.0], [a, q], 0.0, math.pi,
                         n_steps)
    return np.trace(M)


def test_damped_linear_oscillator_monodromy_is_the_matrix_exponential():
    zeta, T = 0.1, 2.0
    A = np.array([[0.0, 1.0], [-1.0, -2.0 * zeta]])
    x0 = np.array([0.3, -0.1])
    # F = 0: the forced oscillator is the free damped one, dx/dt = A x
    x, M = dyn.monodromy(forced_oscillator_rhs, forced_oscillator_jac, x0,
                         [zeta, 0.0, 1.0], 0.0, T, 400)
    E = scipy.linalg.expm(A * T)
    np.testing.assert_allclose(M, E, rtol=0, atol=1e-10)
    np.testing.assert_allclose(x, E @ x0, rtol=0, atol=1e-10)
    # the multipliers of a linear autonomous system are exp(eig(A) T), largest first
    mu = dyn.multipliers(M)
    expected = np.exp(np.linalg.eigvals(A) * T)
    expected = expected[np.lexsort((-expected.imag, -expected.real, -np.abs(expected)))]
    np.testing.assert_allclose(mu, expected, atol=1e-10)


@pytest.mark.parametrize("q", [1.0, 5.0])
def test_mathieu_monodromy_trace_is_plus_minus_two_at_the_characteristic_values(q):
    # Abramowitz & Stegun (1964) table 20.1 / scipy.special: a_r(q) and b_r(q) are the
    # values of a with a pi- (r even) or 2 pi-periodic (r odd) solution: trace M(pi) = +-2
    for r in range(4):
        sign = 1.0 if r % 2 == 0 else -1.0
        tr = _mathieu_trace(scipy.special.mathieu_a(r, q), q, 3200)
        assert tr == pytest.approx(2.0 * sign, abs=1e-9), (r, "a")
        if r >= 1:
            tr = _mathieu_trace(scipy.special.mathieu_b(r, q), q, 3200)
            assert tr == pytest.approx(2.0 * sign, abs=1e-9), (r, "b")


def test_mathieu_tongue_boundaries_at_q1_from_the_trace():
    # the edges of the first two instability tongues, as roots of trace - (+-2)
    q = 1.0
    a0 = scipy.optimize.brentq(lambda a: _mathieu_trace(a, q, 800) - 2.0, -1.0, -0.2,
                               xtol=1e-13)
    b1 = scipy.optimize.brentq(lambda a: _mathieu_trace(a, q, 800) + 2.0, -0.3, 0.5,
                               xtol=1e-13)
    assert a0 == pytest.approx(scipy.special.mathieu_a(0, q), abs=1e-8)
    assert b1 == pytest.approx(scipy.special.mathieu_b(1, q), abs=1e-8)


def test_monodromy_converges_with_order_four_on_a_smooth_system():
    # Mathieu's equation with a time-dependent Jacobian evaluated at the RK4 stage times
    a, q = 0.7, 1.0
    _, ref = dyn.monodromy(mathieu_rhs, mathieu_jac, [1.0, 0.0], [a, q], 0.0, math.pi, 6400)
    errs = []
    for n in (25, 50, 100, 200):
        _, M = dyn.monodromy(mathieu_rhs, mathieu_jac, [1.0, 0.0], [a, q], 0.0, math.pi, n)
        errs.append(np.max(np.abs(M - ref)))
    orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(np.abs(orders - 4.0) < 0.2), orders


def test_monodromy_across_a_dead_zone_converges_only_at_first_order():
    # the documented caveat: a Jacobian that jumps inside a step costs the order
    p = [0.05, 0.5, 0.3, 0.8]
    T = 2 * math.pi / 0.8
    ref = dyn.shoot(dead_zone_rhs, dead_zone_jac, [1.0, 0.0], p, T, 2**17)
    assert ref.converged
    errs = {}
    for n in (64, 2048):
        _, M = dyn.monodromy(dead_zone_rhs, dead_zone_jac, ref.x, p, 0.0, T, n)
        errs[n] = np.max(np.abs(dyn.multipliers(M) - ref.multipliers))
    assert errs[2048] <= 2 * (64 / 2048) * errs[64]        # at least first order
    assert errs[2048] > 1e3 * (64 / 2048) ** 4 * errs[64]  # far from fourth order


def test_splitting_the_steps_at_the_dead_zone_boundaries_restores_order_four():
    p = [0.05, 0.5, 0.3, 0.8]
    T = 2 * math.pi / 0.8
    switch = (np.array([[1.0, 0.0], [1.0, 0.0]]), np.array([0.5, -0.5]))   # x = +-b
    x0 = dyn.shoot(dead_zone_rhs, dead_zone_jac, [1.0, 0.0], p, T, 2**17).x
    _, ref = dyn.monodromy(dead_zone_rhs, dead_zone_jac, x0, p, 0.0, T, 4096,
                           switch=switch)
    errs = []
    for n in (64, 128, 256, 512):
        _, M = dyn.monodromy(dead_zone_rhs, dead_zone_jac, x0, p, 0.0, T, n, switch=switch)
        errs.append(np.max(np.abs(M - ref)))
    orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(np.abs(orders - 4.0) < 0.3), orders
    with pytest.raises(ValueError, match=r"switch must be \(C, d\) with C of shape"):
        dyn.monodromy(dead_zone_rhs, dead_zone_jac, x0, p, 0.0, T, 64,
                      switch=(np.ones((2, 3)), np.zeros(2)))


def test_floquet_exponents_equal_the_lyapunov_spectrum_of_the_orbit():
    # on a periodic orbit the Lyapunov exponents are ln|mu| / T (Floquet against QR);
    # here the trivial orbit of the damped Mathieu equation left of a_0(q), a saddle
    p = [-0.6, 1.0, 0.05, 1.0]
    _, M = dyn.monodromy(mathieu_duffing_rhs, mathieu_duffing_jac, [0.0, 0.0], p, 0.0,
                         math.pi, 400)
    mu = dyn.multipliers(M)
    assert mu[0].real > 1.0 > mu[1].real > 0.0 and mu.imag.max() == 0.0
    floquet = np.log(np.abs(mu)) / math.pi
    errs = []
    for periods in (200, 800):
        spec = dyn.lyapunov_spectrum(mathieu_duffing_rhs, mathieu_duffing_jac, [0.0, 0.0],
                                     p, math.pi / 400, 0, 400 * periods,
                                     renorm_time=math.pi)
        # the sum is exact (Liouville: det M = exp(-2 z pi)); each exponent carries the
        # O(1 / (periods T)) bias of the tangent vectors' initial orientation
        assert spec.sum() == pytest.approx(-2 * 0.05, rel=1e-9)
        errs.append(np.abs(spec - floquet))
    assert np.all(errs[0] < 1.0 / (200 * math.pi))
    np.testing.assert_allclose(errs[1], errs[0] / 4, rtol=0.02)


def test_monodromy_of_a_diverging_trajectory_is_nan():
    # x' = -1 - x^2 from x = -10 reaches -inf at t = atan(1/10) < 1
    x, M = dyn.monodromy(saddle_node_rhs, saddle_node_jac, [-10.0], [-1.0], 0.0, 1.0, 100)
    assert np.isnan(x).all() and np.isnan(M).all()


def test_multipliers_are_sorted_by_modulus_largest_first():
    M = np.diag([0.5, -2.0, 1.0])
    np.testing.assert_array_equal(dyn.multipliers(M), [-2.0, 1.0, 0.5])
    R = np.array([[0.0, -1.5], [1.5, 0.0]])          # +-1.5 i: the positive imaginary first
    np.testing.assert_allclose(dyn.multipliers(R), [1.5j, -1.5j])
    with pytest.raises(ValueError, match="M must be a square matrix"):
        dyn.multipliers(np.ones((2, 3)))


@pytest.mark.parametrize("kwargs, message", [
    (dict(period=0.0), "period must be > 0"),
    (dict(n_steps=0), "n_steps must be an integer >= 1"),
    (dict(x0=[np.nan, 0.0]), "x0 must be finite"),
    (dict(t0=math.inf), "t0 must be finite"),
])
def test_monodromy_rejects_bad_arguments(kwargs, message):
    args = dict(x0=[1.0, 0.0], p=[1.0, 1.0], t0=0.0, period=math.pi, n_steps=10)
    args.update(kwargs)
    with pytest.raises(ValueError, match=message):
        dyn.monodromy(mathieu_rhs, mathieu_jac, **args)


def test_the_state_flow_is_the_flow_without_its_derivative():
    # the same split steps: the states agree to rounding, with and without surfaces
    from gearmodel.dynamics.floquet import flow, state_flow
    from gearmodel.model.textbook import dead_zone_jac, dead_zone_rhs
    switch = (np.array([[1.0, 0.0], [1.0, 0.0]]), np.array([0.5, -0.5]))
    p = np.array([0.05, 0.5, 0.3, 0.8])
    h = 2 * np.pi / 0.8 / 256
    for sw in (None, switch):
        a, _, st_a = flow(dead_zone_rhs, dead_zone_jac, np.array([1.0, 0.0]), p, 0.0, h,
                          2560, 1e8, sw)
        b, st_b = state_flow(dead_zone_rhs, dead_zone_jac, np.array([1.0, 0.0]), p, 0.0, h,
                             2560, 1e8, sw)
        assert st_a == st_b == 0
        np.testing.assert_allclose(b, a, rtol=0, atol=1e-12)
