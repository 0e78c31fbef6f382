"""Shooting for periodic orbits (dynamics/shooting.py) against analytic orbits."""

import math

import numpy as np
import pytest

from gearmodel import dynamics as dyn
from gearmodel.model.textbook import (dead_zone_jac, dead_zone_rhs, forced_oscillator_amplitude,
                                forced_oscillator_jac, forced_oscillator_rhs,
                                saddle_node_jac, saddle_node_rhs)

ZETA, FORCE, OMEGA = 0.05, 0.7, 1.4
P = np.array([ZETA, FORCE, OMEGA])
T = 2 * math.pi / OMEGA


def _analytic_section_point():
    # x(t) = Re(X exp(i W t)), X = F / (1 - W^2 + 2 i z W): x(0) = Re X, x'(0) = -W Im X
    X = FORCE / (1.0 - OMEGA**2 + 2j * ZETA * OMEGA)
    return np.array([X.real, -OMEGA * X.imag])


def _analytic_multipliers(k):
    # eigenvalues of A = [[0, 1], [-1, -2 z]] are -z +- i sqrt(1 - z^2)
    lam = -ZETA + 1j * math.sqrt(1.0 - ZETA**2)
    mu = np.exp(np.array([lam, np.conj(lam)]) * k * T)
    return mu[np.argsort(-mu.imag)]


def test_shooting_recovers_the_forced_oscillators_periodic_solution():
    orbit = dyn.shoot(forced_oscillator_rhs, forced_oscillator_jac, [0.0, 0.0], P, T, 400)
    assert orbit.status == "converged" and orbit.converged
    # the map is affine: Newton lands in one step, a second confirms the residual
    assert orbit.iterations <= 2
    assert orbit.residual < 1e-12
    np.testing.assert_allclose(orbit.x, _analytic_section_point(), rtol=0, atol=1e-9)
    assert math.hypot(*orbit.x[:1], orbit.x[1] / OMEGA) == pytest.approx(
        forced_oscillator_amplitude(ZETA, FORCE, OMEGA), rel=1e-8)
    np.testing.assert_allclose(orbit.multipliers, _analytic_multipliers(1), atol=1e-9)
    assert orbit.stable


def test_shooting_over_two_periods_finds_the_same_orbit_with_squared_multipliers():
    orbit = dyn.shoot(forced_oscillator_rhs, forced_oscillator_jac, [0.5, 0.5], P, T, 400,
                      k=2)
    assert orbit.converged and orbit.k == 2
    np.testing.assert_allclose(orbit.x, _analytic_section_point(), rtol=0, atol=1e-9)
    np.testing.assert_allclose(orbit.multipliers, _analytic_multipliers(2), atol=1e-9)


@pytest.mark.parametrize("guess, root", [(0.8, 1.0), (5.0, 1.0), (-0.8, -1.0)])
def test_shooting_a_nonlinear_map_converges_to_the_equilibria(guess, root):
    # x' = 1 - x^2: equilibria +-1, multipliers exp(-+2 T) over T = 1
    orbit = dyn.shoot(saddle_node_rhs, saddle_node_jac, [guess], [1.0], 1.0, 200)
    assert orbit.status == "converged"
    # |x - root| <= residual / |mu - 1| with residual <= tol (1 + |x|) = 2e-10
    assert orbit.x[0] == pytest.approx(root, abs=2e-10)
    assert orbit.multipliers[0].real == pytest.approx(math.exp(-2.0 * root), rel=1e-9)
    assert orbit.stable == (root > 0)


def test_no_periodic_orbit_is_a_status_not_an_exception():
    # x' = -1 - x^2 has no equilibrium: Newton stalls
    orbit = dyn.shoot(saddle_node_rhs, saddle_node_jac, [0.0], [-1.0], 1.0, 100)
    assert orbit.status == "not converged"
    assert orbit.residual > 0.1 and np.isfinite(orbit.x).all()
    # and from x = -10 the trajectory escapes to -inf within the period
    orbit = dyn.shoot(saddle_node_rhs, saddle_node_jac, [-10.0], [-1.0], 1.0, 100)
    assert orbit.status == "diverged" and np.isnan(orbit.x).all()


def test_max_iter_bounds_the_newton_steps():
    orbit = dyn.shoot(saddle_node_rhs, saddle_node_jac, [5.0], [1.0], 1.0, 200, max_iter=1)
    assert orbit.status == "not converged" and orbit.iterations == 1


def test_shooting_with_switching_surfaces_gets_the_multipliers_of_a_dead_zone_orbit():
    # the orbit crosses both dead-zone boundaries; split steps make T/256 as good as T/4096
    p = [0.05, 0.5, 0.3, 0.8]
    T = 2 * math.pi / 0.8
    switch = (np.array([[1.0, 0.0], [1.0, 0.0]]), np.array([0.5, -0.5]))
    fine = dyn.shoot(dead_zone_rhs, dead_zone_jac, [1.0, 0.0], p, T, 4096, switch=switch)
    split = dyn.shoot(dead_zone_rhs, dead_zone_jac, [1.0, 0.0], p, T, 256, switch=switch)
    plain = dyn.shoot(dead_zone_rhs, dead_zone_jac, [1.0, 0.0], p, T, 256)
    assert fine.converged and split.converged and plain.converged
    np.testing.assert_allclose(split.multipliers, fine.multipliers, atol=1e-7)
    np.testing.assert_allclose(split.x, fine.x, atol=1e-7)
    assert np.max(np.abs(plain.multipliers - fine.multipliers)) > 1e-3


@pytest.mark.parametrize("kwargs, message", [
    (dict(k=0), "k must be an integer >= 1"),
    (dict(tol=-1.0), "tol must be > 0"),
    (dict(max_iter=-1), "max_iter must be an integer >= 0"),
    (dict(period=-T), "period must be > 0"),
    (dict(x_guess=[[0.0, 0.0]]), "x_guess must be a non-empty 1-D array"),
])
def test_shoot_rejects_bad_arguments(kwargs, message):
    args = dict(x_guess=[0.0, 0.0], p=P, period=T, n_steps=100)
    args.update(kwargs)
    with pytest.raises(ValueError, match=message):
        dyn.shoot(forced_oscillator_rhs, forced_oscillator_jac, **args)
