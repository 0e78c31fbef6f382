"""Pseudo-arclength continuation (dynamics/continuation.py): branches through folds, and
the fold, period-doubling and Neimark-Sacker points at analytic and published values."""

import dataclasses
import math

import numpy as np
import pytest
import scipy.integrate
import scipy.optimize
import scipy.special

from gearmodel import dynamics as dyn
from gearmodel.dynamics import ContinuationSettings as Settings
from gearmodel.model.textbook import (dead_zone_jac, dead_zone_rhs, duffing_jac, duffing_rhs,
                                forced_oscillator_jac, forced_oscillator_rhs, linear_jac,
                                linear_rhs, mathieu_duffing_jac, mathieu_duffing_rhs,
                                mathieu_jac, mathieu_rhs, saddle_node_jac, saddle_node_rhs)


def test_the_branch_passes_the_saddle_node_fold_at_lambda_zero():
    # x' = lambda - x^2: the stable branch +sqrt(lambda) turns at the fold (0, 0) into the
    # unstable one -sqrt(lambda); continued from lambda = 1 "toward" -1 it comes back
    br = dyn.continuation(saddle_node_rhs, saddle_node_jac, [0.8], [1.0], 0, 1.0, -1.0,
                          1.0, 100, settings=Settings(ds=0.05, ds_max=0.2, event_tol=1e-10))
    assert br.status == "completed"
    assert br.values[0] == 1.0 and br.values[-1] == 1.0
    assert br.x[0, 0] == pytest.approx(1.0, abs=1e-10)
    assert br.x[-1, 0] == pytest.approx(-1.0, abs=1e-10)
    # every point lies on x^2 = lambda (the equilibria are exact fixed points of RK4)
    np.testing.assert_allclose(br.x[:, 0] ** 2, br.values, atol=1e-9)
    np.testing.assert_array_equal(br.stable, br.x[:, 0] > 0)
    assert [e.kind for e in br.events] == ["fold"]
    fold = br.events[0]
    assert fold.value == pytest.approx(0.0, abs=1e-9)
    assert fold.x[0] == pytest.approx(0.0, abs=1e-4)        # x ~ sqrt(lambda) at a fold
    assert fold.multipliers[0].real == pytest.approx(1.0, abs=1e-4)


def test_mathieu_tongue_boundaries_are_period_doublings_and_branch_points():
    # the trivial branch y = 0 of y'' + (a - 2q cos 2t) y = 0 in a, q = 1: a multiplier
    # passes -1 at b_1(q), a_1(q) (the edges of the first tongue) and +1 at b_2(q), a_2(q)
    # (Abramowitz & Stegun 1964, table 20.1; scipy.special.mathieu_a/b)
    q = 1.0
    br = dyn.continuation(mathieu_rhs, mathieu_jac, [0.0, 0.0], [0.0, q], 0, -0.3, 4.6,
                          math.pi, 400, settings=Settings(ds=0.05, ds_max=0.1))
    assert br.status == "completed"
    kinds = [e.kind for e in br.events]
    assert kinds == ["period-doubling", "period-doubling", "branch-point", "branch-point"]
    published = [scipy.special.mathieu_b(1, q), scipy.special.mathieu_a(1, q),
                 scipy.special.mathieu_b(2, q), scipy.special.mathieu_a(2, q)]
    np.testing.assert_allclose([e.value for e in br.events], published, rtol=0, atol=1e-6)
    for e, target in zip(br.events, (-1, -1, 1, 1)):
        assert np.min(np.abs(e.multipliers - target)) < 1e-3
    # inside the tongues the trivial solution is unstable (a real multiplier |mu| > 1)
    inside = ((br.values > published[0]) & (br.values < published[1])) | (
        (br.values > published[2]) & (br.values < published[3]))
    assert np.all(np.abs(br.multipliers[inside, 0]) > 1.0 + 1e-6)
    assert np.all(np.abs(br.multipliers[~inside, 0]) < 1.0 + 1e-6)


def test_a_complex_pair_leaving_the_unit_circle_is_a_neimark_sacker_point():
    # dx/dt = A(lam) x with eigenvalues lam +- 2i and -1; the time-1 map has multipliers
    # exp(lam) exp(+-2i), exp(-1): a Neimark-Sacker point at lam = 0 (a callable parameter)
    def params(lam):
        return np.array([[lam, -2.0, 0.0], [2.0, lam, 0.0], [0.0, 0.0, -1.0]]).ravel()

    br = dyn.continuation(linear_rhs, linear_jac, [0.0, 0.0, 0.0], params(0.0), params,
                          -0.5, 0.5, 1.0, 100, settings=Settings(ds=0.05, ds_max=0.1))
    assert br.status == "completed" and br.values[-1] == 0.5
    assert [e.kind for e in br.events] == ["neimark-sacker"]
    ns = br.events[0]
    assert ns.value == pytest.approx(0.0, abs=1e-8)
    np.testing.assert_allclose(np.abs(ns.multipliers[:2]), 1.0, atol=1e-8)
    assert ns.multipliers[0] == pytest.approx(np.exp(2j), abs=1e-8)
    np.testing.assert_array_equal(br.stable, br.values < 0)


def test_a_forced_oscillators_branch_in_the_forcing_frequency_is_the_analytic_orbit():
    # the period depends on the parameter (T = 2 pi / W) and the section point moves
    zeta, force = 0.05, 0.7

    def section_point(w):
        X = force / (1.0 - w**2 + 2j * zeta * w)
        return [X.real, -w * X.imag]

    br = dyn.continuation(forced_oscillator_rhs, forced_oscillator_jac, [0.0, 0.0],
                          [zeta, force, 0.6], 2, 0.6, 1.6, lambda w: 2 * math.pi / w, 400,
                          settings=Settings(ds=0.05, ds_max=0.5))
    assert br.status == "completed" and br.values[-1] == 1.6
    assert len(br.values) > 10 and np.all(np.diff(br.values) > 0)
    np.testing.assert_allclose(br.x, [section_point(w) for w in br.values], rtol=0,
                               atol=1e-7)
    assert br.stable.all() and br.events == ()


@pytest.mark.parametrize("kwargs, error, message", [
    (dict(parameter=5), ValueError, "parameter must be an index 0 <= i < 1"),
    (dict(parameter="lambda"), TypeError, "parameter must be an index into p"),
    (dict(end=1.0), ValueError, "end must differ from start"),
    (dict(settings=dict(ds=0.05)), TypeError, "settings must be a ContinuationSettings"),
])
def test_continuation_rejects_bad_arguments(kwargs, error, message):
    args = dict(x_guess=[1.0], p=[1.0], parameter=0, start=1.0, end=0.5, period=1.0,
                n_steps=50)
    args.update(kwargs)
    with pytest.raises(error, match=message):
        dyn.continuation(saddle_node_rhs, saddle_node_jac, **args)


@pytest.mark.parametrize("kwargs, error, message", [
    (dict(ds=1.0), ValueError, r"ds must lie in \[ds_min, ds_max\]"),
    (dict(ds_min=0.0), ValueError, "ds_min must be > 0"),
    (dict(max_points=1), ValueError, "max_points must be an integer >= 2"),
    (dict(max_points=2.0), TypeError, "max_points"),
    (dict(tol=-1.0), ValueError, "tol must be > 0"),
    (dict(max_iter=0), ValueError, "max_iter must be an integer >= 1"),
    (dict(event_tol=0.0), ValueError, "event_tol must be > 0"),
    (dict(jump_tol=float("nan")), ValueError, "jump_tol must be"),
])
def test_settings_reject_a_field_out_of_its_range_naming_it(kwargs, error, message):
    with pytest.raises(error, match=message):
        Settings(**kwargs)
    with pytest.raises(error, match=message):
        Settings().replace(**kwargs)


def test_settings_are_one_frozen_value_with_the_defaults_of_the_engine():
    s = Settings()
    assert (s.ds, s.ds_min, s.ds_max, s.max_points, s.tol, s.max_iter, s.event_tol,
            s.jump_tol) == (0.01, 1e-6, 0.1, 1000, 1e-10, 8, 1e-8, 1e-3)
    with pytest.raises(dataclasses.FrozenInstanceError):
        s.ds = 0.02
    t = s.replace(ds=0.05, ds_max=0.2)
    assert (t.ds, t.ds_max, t.max_points) == (0.05, 0.2, 1000) and s.ds == 0.01
    assert Settings(ds=1, ds_max=1).ds == 1.0 and type(Settings(ds=1, ds_max=1).ds) is float
    assert Settings(ds=0.05, ds_max=0.2) == t
    with pytest.raises(TypeError):
        s.replace(step=0.1)


def test_a_start_without_orbit_is_a_status():
    br = dyn.continuation(saddle_node_rhs, saddle_node_jac, [0.0], [-1.0], 0, -1.0, -0.5,
                          1.0, 50)
    assert br.status == "start not converged" and br.values.size == 0


def _damped_mathieu_period_doublings(q, zeta):
    """The period doublings of y = 0 in y'' + 2 z y' + (a - 2q cos 2t) y = 0, computed
    independently: y = exp(-z t) u turns it into Mathieu's equation for u at a - z^2, so
    the multipliers are exp(-z pi) times u's (whose product is 1, Liouville) and one
    passes -1 where trace_u(a - z^2) = -2 cosh(z pi); trace_u by scipy's DOP853."""
    def trace_u(a):
        def f(t, y):
            c = a - 2.0 * q * math.cos(2.0 * t)
            return [y[1], -c * y[0], y[3], -c * y[2]]
        sol = scipy.integrate.solve_ivp(f, (0.0, math.pi), [1.0, 0.0, 0.0, 1.0],
                                        method="DOP853", rtol=1e-13, atol=1e-14)
        return sol.y[0, -1] + sol.y[3, -1]

    target = -2.0 * math.cosh(zeta * math.pi)
    return [scipy.optimize.brentq(lambda a: trace_u(a - zeta**2) - target, lo, hi,
                                  xtol=1e-14) for lo, hi in ((-0.3, 0.3), (1.0, 2.5))]


def test_period_doubling_of_a_damped_oscillator_and_the_doubled_branch():
    # a simple multiplier through -1 in a dissipative system (the other stays inside)
    q, zeta = 1.0, 0.05
    p = [0.0, q, zeta, 1.0]
    br = dyn.continuation(mathieu_duffing_rhs, mathieu_duffing_jac, [0.0, 0.0], p, 0,
                          -0.5, 2.5, math.pi, 400, settings=Settings(ds=0.05, ds_max=0.1))
    pd = [e for e in br.events if e.kind == "period-doubling"]
    assert [e.kind for e in br.events] == ["branch-point", "period-doubling",
                                           "period-doubling"]
    np.testing.assert_allclose([e.value for e in pd],
                               _damped_mathieu_period_doublings(q, zeta), rtol=0, atol=1e-8)
    for e in pd:
        assert e.multipliers[0].real == pytest.approx(-1.0, abs=1e-6)
        assert abs(e.multipliers[1]) < 0.9
    # branch switching: the period-2 orbits born at the upper edge enter the tongue
    # (a < a_PD) and are stable, their amplitude growing like sqrt(a_PD - a)
    upper = pd[1]
    b2 = dyn.period_doubled_branch(mathieu_duffing_rhs, mathieu_duffing_jac, upper, p, 0,
                                   -0.5, 2.5, math.pi, 400,
                                   settings=Settings(ds=0.02, ds_max=0.1))
    assert b2.k == 2 and b2.status == "completed" and len(b2.values) > 5
    assert np.all(b2.values < upper.value) and b2.stable[:5].all()
    ratio = np.sum(b2.x[:4] ** 2, axis=1) / (upper.value - b2.values[:4])
    np.testing.assert_allclose(ratio, ratio[0], rtol=0.01)
    for x, a in zip(b2.x[:4], b2.values[:4]):
        x2, _ = dyn.monodromy(mathieu_duffing_rhs, mathieu_duffing_jac, x, [a, q, zeta, 1.0],
                              0.0, 2 * math.pi, 800)
        x1, _ = dyn.monodromy(mathieu_duffing_rhs, mathieu_duffing_jac, x, [a, q, zeta, 1.0],
                              0.0, math.pi, 400)
        assert np.max(np.abs(x2 - x)) < 1e-9          # period 2 ...
        assert np.max(np.abs(x1 - x)) > 1e-2          # ... and not period 1
    # at the lower edge they leave the tongue (a < a_PD) unstable: a subcritical doubling
    b2 = dyn.period_doubled_branch(mathieu_duffing_rhs, mathieu_duffing_jac, pd[0], p, 0,
                                   -0.5, 2.5, math.pi, 400,
                                   settings=Settings(ds=0.02, ds_max=0.1))
    assert b2.values[0] < pd[0].value and not b2.stable[:5].any()


def test_branch_switching_needs_a_period_doubling_event():
    event = dyn.Event("fold", 0.0, np.zeros(1), np.ones(1, complex), 0)
    with pytest.raises(ValueError, match="event must be a period-doubling Event"):
        dyn.period_doubled_branch(saddle_node_rhs, saddle_node_jac, event, [0.0], 0, -1.0,
                                  1.0, 1.0, 50)


def _harmonic_balance_folds(zeta, beta, force, guesses):
    """The folds of A^2 [(1 - W^2 + 3/4 b A^2)^2 + (2 z W)^2] = F^2 in W: zeros of the
    polynomial and of its derivative in A^2 (Nayfeh & Mook 1979, sect. 4.1)."""
    def equations(v):
        s, w = v
        c = 1.0 - w * w + 0.75 * beta * s
        return [s * (c * c + 4 * zeta**2 * w * w) - force**2,
                c * c + 4 * zeta**2 * w * w + 1.5 * beta * s * c]
    return [scipy.optimize.fsolve(equations, g, xtol=1e-14)[1] for g in guesses]


def test_the_forced_duffing_response_has_two_folds_with_hysteresis_between_them():
    zeta, beta, force = 0.02, 0.1, 0.05
    br = dyn.continuation(duffing_rhs, duffing_jac, [0.0, 0.0], [zeta, beta, force, 0.9],
                          3, 0.9, 1.2, lambda w: 2 * math.pi / w, 200,
                          settings=Settings(ds=0.02, ds_max=0.05))
    assert br.status == "completed" and br.values[-1] == 1.2
    assert [e.kind for e in br.events] == ["fold", "fold"]
    jump_down, jump_up = (e.value for e in br.events)
    # harmonic balance neglects the third harmonic (relative amplitude b A^2 / 32 ~ 0.4 %)
    hb = _harmonic_balance_folds(zeta, beta, force, ([1.3, 1.053], [0.57, 1.046]))
    np.testing.assert_allclose([jump_down, jump_up], hb, rtol=5e-4)
    for e in br.events:
        assert e.multipliers[0] == pytest.approx(1.0, abs=1e-6)
    # between the folds three orbits coexist: the branch crosses W = 1.05 three times,
    # stable, unstable, stable; outside them it is stable
    crossings = np.nonzero(np.diff(np.sign(br.values - 1.05)))[0]
    assert crossings.size == 3
    assert list(br.stable[crossings]) == [True, False, True]
    outside = (br.values < jump_up - 1e-3) | (br.values > jump_down + 1e-3)
    assert br.stable[outside].all()


def test_a_multiplier_jumping_across_one_is_a_jump_not_a_bifurcation():
    # dx/dt = a(lam) x with a jumping from -0.5 to +0.5 at lam = 0.25: det(M - I) changes
    # sign without passing through zero; located, but kept apart from the events
    def params(lam):
        return np.array([-0.5 if lam < 0.25 else 0.5])

    br = dyn.continuation(linear_rhs, linear_jac, [0.0], params(0.0), params, 0.0, 1.0,
                          1.0, 50, settings=Settings(ds=0.05, ds_max=0.1))
    assert br.status == "completed" and br.events == ()
    assert [e.kind for e in br.jumps] == ["branch-point"]
    assert br.jumps[0].value == pytest.approx(0.25, abs=1e-8)
    # the located point lies on one side or the other: mu = exp(-0.5) or exp(0.5)
    assert br.jumps[0].residual >= 1.0 - math.exp(-0.5) - 1e-9


def test_continuation_splits_the_steps_at_switching_surfaces_when_given_them():
    # a dead-zone oscillator's orbit crossing both boundaries, continued in W
    switch = (np.array([[1.0, 0.0], [1.0, 0.0]]), np.array([0.5, -0.5]))
    p = [0.05, 0.5, 0.3, 0.78]
    br = dyn.continuation(dead_zone_rhs, dead_zone_jac, [1.0, 0.0], p, 3, 0.78, 0.82,
                          lambda w: 2 * math.pi / w, 256,
                          settings=Settings(ds=0.01, ds_max=0.02),
                          switch=switch)
    assert br.status == "completed" and br.values[-1] == 0.82
    T = 2 * math.pi / 0.82
    fine = dyn.shoot(dead_zone_rhs, dead_zone_jac, br.x[-1], [0.05, 0.5, 0.3, 0.82], T,
                     4096, switch=switch)
    np.testing.assert_allclose(br.multipliers[-1], fine.multipliers, atol=1e-7)
    np.testing.assert_allclose(br.x[-1], fine.x, atol=1e-7)


# grazing (dynamics/grazing.py): the extremes of g_j = C[j] . x - d[j] along an orbit

def test_surface_extremes_of_the_forced_oscillator_are_plus_minus_its_amplitude():
    zeta, force, w = 0.05, 0.7, 1.4
    X = force / (1.0 - w**2 + 2j * zeta * w)
    amplitude = abs(X)
    switch = (np.array([[1.0, 0.0], [1.0, 0.0]]), np.array([0.1, -0.2]))
    lo, hi = dyn.surface_extremes(forced_oscillator_rhs, [X.real, -w * X.imag],
                                  [zeta, force, w], 0.0, 2 * math.pi / w, 1000, switch)
    np.testing.assert_allclose(lo, -amplitude - switch[1], rtol=0, atol=1e-9)
    np.testing.assert_allclose(hi, amplitude - switch[1], rtol=0, atol=1e-9)


def test_a_grazing_is_located_where_the_orbit_first_touches_the_surface():
    # the orbit x = A cos(W t - phi) touches x = c when A = c: F = c |1 - W^2 + 2 i z W|
    zeta, w, c = 0.05, 1.4, 0.5
    T = 2 * math.pi / w
    switch = (np.array([[1.0, 0.0]]), np.array([c]))

    def top(force):
        orbit = dyn.shoot(forced_oscillator_rhs, forced_oscillator_jac, [0.0, 0.0],
                          [zeta, force, w], T, 500)
        return dyn.surface_extremes(forced_oscillator_rhs, orbit.x, [zeta, force, w], 0.0,
                                    T, 500, switch)[1][0]

    graze = scipy.optimize.brentq(top, 0.1, 2.0, xtol=1e-13)
    assert graze == pytest.approx(c * abs(1.0 - w**2 + 2j * zeta * w), abs=1e-8)


def test_continuation_locates_the_grazing_of_a_growing_orbit():
    # continued in F, the forced oscillator's orbit grows until it touches x = c at
    # F = c |1 - W^2 + 2 i z W| (and never reaches x = -10)
    zeta, w, c = 0.05, 1.4, 0.5
    switch = (np.array([[1.0, 0.0], [1.0, 0.0]]), np.array([c, -10.0]))
    br = dyn.continuation(forced_oscillator_rhs, forced_oscillator_jac, [0.0, 0.0],
                          [zeta, 0.1, w], 1, 0.1, 2.0, 2 * math.pi / w, 500,
                          settings=Settings(ds=0.05, ds_max=0.2), switch=switch)
    assert br.status == "completed"
    assert [(e.kind, e.surface, e.extreme) for e in br.events] == [("grazing", 0, "max")]
    assert br.events[0].value == pytest.approx(c * abs(1.0 - w**2 + 2j * zeta * w),
                                               abs=1e-8)
    # the distance to the surfaces along the branch: max g_0 grows through 0, g_1 > 0
    assert br.extremes.shape == (br.values.size, 2, 2)
    assert np.all(np.diff(br.extremes[:, 0, 1]) > 0)
    assert np.all(br.extremes[:, 1, 0] > 0)


def test_the_stationary_points_are_the_real_zeros_of_the_quadratic():
    from gearmodel.dynamics.grazing import _stationary
    rng = np.random.default_rng(5)
    for a, b, c in rng.normal(size=(200, 3)) * np.array([1.0, 1.0, 1e-3]):
        want = np.roots([a, b, c])
        got = _stationary(a, b, c)
        if np.iscomplexobj(want) and np.any(want.imag != 0):
            assert got == ()
        else:
            np.testing.assert_allclose(sorted(got), sorted(want.real), rtol=1e-12,
                                       atol=0)
    assert _stationary(0.0, 2.0, -1.0) == (0.5,) and _stationary(0.0, 0.0, 1.0) == ()
    assert _stationary(1.0, 0.0, 0.0) == (0.0,)
