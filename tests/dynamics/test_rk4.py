"""The generic RK4 engine: order of convergence, stroboscopic sampling, divergence."""

import math

import numpy as np
import pytest
from numba import njit

from gearmodel import dynamics as dyn
from gearmodel.model.textbook import (forced_oscillator_amplitude, forced_oscillator_rhs,
                                harmonic_rhs)


def test_rk4_order_is_four_on_the_harmonic_oscillator():
    w = 1.3
    t_end = 10.0
    errs = []
    for n in (100, 200, 400, 800):
        tr = dyn.integrate(harmonic_rhs, [1.0, 0.0], [w], t_end / n, n)
        exact = np.array([math.cos(w * t_end), -w * math.sin(w * t_end)])
        errs.append(np.max(np.abs(tr.x[-1] - exact)))
    orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(np.abs(orders - 4.0) < 0.1), orders


def test_one_stroboscopic_step_equals_integrating_one_period():
    p = np.array([0.05, 0.7, 1.4])
    T = 2 * math.pi / p[2]
    x0 = [0.3, -0.2]
    st = dyn.stroboscopic(forced_oscillator_rhs, x0, p, T, 0, 4, h_max=0.05)
    n = math.ceil(T / 0.05)
    assert st.h == T / n
    for k in range(1, 4):
        tr = dyn.integrate(forced_oscillator_rhs, x0, p, T / n, k * n)
        assert np.array_equal(tr.x[-1], st.x[k])   # bitwise: the same steps
        assert st.t[k] == pytest.approx(k * T, rel=1e-14)


def test_nearest_step_schedule_samples_the_step_nearest_to_each_period():
    T = 2 * math.pi / 1.7
    h, s = dyn.schedule(T, 0.05, 3, 5, mode="nearest")
    assert h == 0.05
    k = np.arange(3, 8)
    assert np.array_equal(s, np.rint(k * T / 0.05).astype(np.int64))
    h, s = dyn.schedule(T, 0.05, 3, 5, mode="exact")
    assert np.all(np.abs(s * h - k * T) < 1e-12)


def test_stroboscopic_map_of_a_damped_forced_oscillator_is_its_periodic_orbit():
    z, F, W = 0.1, 1.0, 0.8
    T = 2 * math.pi / W
    st = dyn.stroboscopic(forced_oscillator_rhs, [0.0, 0.0], [z, F, W], T, 300, 20, 0.01)
    reg = dyn.classify(st.x)
    assert reg.label == "period-1"
    # amplitude of the steady state from a fine trajectory over one period
    tr = dyn.integrate(forced_oscillator_rhs, st.x[-1], [z, F, W], T / 2000, 2000,
                       t0=st.t[-1])
    amp = 0.5 * np.ptp(tr.x[:, 0])
    assert amp == pytest.approx(forced_oscillator_amplitude(z, F, W), rel=1e-6)


@njit
def _blowup_rhs(t, x, p, out):
    out[0] = p[0] * x[0] * x[0]


def test_divergence_is_flagged_and_filled_with_nan():
    # x' = x^2 from x0 = 1 blows up at t = 1
    tr = dyn.integrate(_blowup_rhs, [1.0], [1.0], 0.01, 200, bound=1e6)
    assert tr.status.startswith("diverged")
    assert np.isnan(tr.x[-1, 0])
    good = ~np.isnan(tr.x[:, 0])
    # RK4 overshoots the blow-up time t = 1 by a few steps at most
    assert np.all(tr.t[good] < 1.1) and tr.t[good].max() > 0.9
    assert np.all(np.isfinite(tr.x[good]))


def test_a_sweep_keeps_going_past_a_diverging_row():
    P = np.array([[-1.0], [1.0], [0.5], [-0.5]])   # a > 0 blows up, a < 0 decays
    pts, status, _ = dyn.sweep_stroboscopic(_blowup_rhs, [1.0], P, np.full(4, 0.5), 0, 10,
                                            0.01, bound=1e6)
    assert status[0] == "ok" and status[3] == "ok"
    assert status[1].startswith("diverged") and status[2].startswith("diverged")
    assert np.all(np.isfinite(pts[[0, 3]]))
    assert np.isnan(pts[1, -1, 0]) and np.isnan(pts[2, -1, 0])
    # a decaying row: x(t) = 1 / (1 - a t)
    np.testing.assert_allclose(pts[0, :, 0], 1 / (1 + 0.5 * np.arange(10)), rtol=1e-8)


def test_rhs_must_be_a_numba_function():
    with pytest.raises(TypeError, match="rhs must be a numba"):
        dyn.integrate(lambda t, x, p, out: None, [1.0], [1.0], 0.1, 10)


def test_array_noise_is_loaded_into_p_before_each_step():
    @njit
    def drift(t, x, p, out):
        out[0] = p[1]

    vals = np.arange(10.0)[:, None]          # the drift of step i is i
    tr = dyn.integrate(drift, [0.0], [0.0, 0.0], 0.5, 10, noise=dyn.ArrayNoise(vals),
                       noise_offset=1)
    np.testing.assert_allclose(tr.x[:, 0], 0.5 * np.concatenate(([0], np.cumsum(vals))))
