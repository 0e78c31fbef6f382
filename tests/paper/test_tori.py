"""The torus check on known answers: an irrational rotation on a circle (and its embedding
in ten dimensions) is a torus; Henon and logistic chaos and a stable period-1 point are
not; a diagram's unconfirmed quasi-periodic frequencies are relabelled."""

import dataclasses

import numpy as np
import pytest

from gearmodel.dynamics.classify import Regime
from gearmodel.paper import tori

N = 256
GOLDEN = (np.sqrt(5) - 1) / 2


def _circle(n, rho=GOLDEN * 0.3, dim=2, seed=0):
    t = 2 * np.pi * rho * np.arange(n)
    # an ellipse off the origin, so the centroid and the principal plane are not given
    xy = np.column_stack([3.0 + 2.0 * np.cos(t), -1.0 + 0.7 * np.sin(t)])
    if dim == 2:
        return xy
    a = np.random.default_rng(seed).normal(size=(2, dim))
    return xy @ a + 0.5


def _henon(n, a=1.4, b=0.3):
    x, y, out = 0.1, 0.1, []
    for _ in range(n + 100):
        x, y = 1 - a * x * x + y, b * x
        out.append((x, y))
    return np.array(out[100:])


def _logistic(n, r=4.0):
    x, xs = 0.2, []
    for _ in range(n + 101):
        x = r * x * (1 - x)
        xs.append(x)
    xs = np.array(xs[100:])
    return np.column_stack([xs[:-1], xs[1:]])


@pytest.mark.parametrize("dim", [2, 10])
def test_an_irrational_rotation_on_a_circle_is_a_confirmed_torus(dim):
    rho = GOLDEN * 0.3
    rn, r2n, mono = tori.winding(_circle(2 * N, rho, dim), N)
    assert mono
    assert tori.locked_period(_circle(2 * N, rho, dim)) == 0
    assert tori.is_torus(rn, r2n, mono, N, tori.locked_period(_circle(2 * N, rho, dim)))
    # the rotation number of the circle (in [0, 1/2]: the plane's sense is arbitrary)
    assert abs(r2n - rho) < 1.0 / N


def test_a_focus_spiralling_in_winds_with_a_converged_rotation_number_but_is_no_torus():
    # a stable focus: a quarter turn and a contraction by 0.995 per section
    i = np.arange(2 * N)
    z = 0.995 ** i * np.exp(2j * np.pi * 0.27 * i)
    pts = np.column_stack([1.0 + z.real, -0.5 + z.imag])
    rn, r2n, mono = tori.winding(pts, N)
    assert mono and abs(r2n - rn) < tori.TOL_FACTOR / N and tori.locked_period(pts) == 0
    assert tori.drift(pts, N) < -0.5
    assert not tori.is_torus(rn, r2n, mono, N, 0, tori.drift(pts, N))
    # the circle of the same rotation does not drift
    circle = _circle(2 * N, 0.27 + 1e-3 * GOLDEN)
    assert abs(tori.drift(circle, N)) < 0.5 * tori.DRIFT_TOL


def test_a_locked_rotation_winds_but_is_a_periodic_orbit_not_a_torus():
    # rotation by 4/17 on the circle: every point returns after 17 sections
    pts = _circle(2 * N, 4 / 17, dim=10)
    rn, r2n, mono = tori.winding(pts, N)
    assert mono and abs(rn - 4 / 17) < 1.0 / N and abs(r2n - 4 / 17) < 1.0 / N
    assert tori.locked_period(pts) == 17
    assert not tori.is_torus(rn, r2n, mono, N, 17)


def test_chaos_is_not_a_torus():
    for pts in (_henon(2 * N), _logistic(2 * N)):
        rn, r2n, mono = tori.winding(pts, N)
        assert tori.locked_period(pts) == 0
        assert not mono
        assert not tori.is_torus(rn, r2n, mono, N)


def test_a_stable_period_1_point_is_not_a_torus():
    pts = np.tile([0.3, -0.2, 1.0], (2 * N, 1))
    rn, r2n, mono = tori.winding(pts, N)
    assert not mono and not tori.is_torus(rn, r2n, mono, N)
    assert tori.locked_period(pts) == 1


def test_a_rotation_number_that_moves_as_the_run_doubles_is_not_confirmed():
    # monotone winding, but the rate changes in the second half: not one rotation number
    assert not tori.is_torus(0.10, 0.10 + 2 * tori.TOL_FACTOR / N, True, N)
    assert tori.is_torus(0.10, 0.10 + 0.5 * tori.TOL_FACTOR / N, True, N)


def test_winding_refuses_a_short_run():
    with pytest.raises(ValueError, match="points"):
        tori.winding(_circle(N), N)
    with pytest.raises(ValueError, match="n must"):
        tori.winding(_circle(2 * N), 1)


def test_relabel_marks_only_the_unconfirmed_quasi_periodic_frequencies():
    regs = [Regime("period-1", 1, 1), Regime("quasi-periodic", 0, 64),
            Regime("quasi-periodic", 0, 64), Regime("chaotic", 0, 64)]
    d = dataclasses.make_dataclass("D", ["regimes"])(regs)
    tc = tori.TorusCheck(np.array([False, True, False, False]),
                         np.array([False, False, True, False]),
                         np.full(4, np.nan), np.full(4, np.nan), np.zeros(4, bool), N,
                         tori.TOL_FACTOR / N)
    out = tori.relabel(d, tc)
    assert [r.label for r in out.regimes] == ["period-1", "quasi-periodic", tori.UNRESOLVED,
                                              "chaotic"]
    assert out.regimes[2].n_distinct == 64
    with pytest.raises(ValueError, match="tc"):
        tori.relabel(dataclasses.replace(d, regimes=regs[:3]), tc)


@pytest.mark.slow
def test_the_check_of_a_diagram_splits_exactly_its_quasi_periodic_frequencies():
    from gearmodel.paper import claims
    inp = claims.Inputs(True)
    d, tc = inp.diagram("baseline"), inp.torus_check("baseline")
    q = np.array([r.label == "quasi-periodic" for r in d.regimes])
    assert tc.confirmed.size == q.size and not np.any(tc.confirmed & tc.unresolved)
    assert np.array_equal(tc.confirmed | tc.unresolved, q)
    assert np.all(np.isfinite(tc.rho_n[q])) and np.all(np.isnan(tc.rho_n[~q]))
    assert tc.n >= tori.N_MIN and inp.torus_check("baseline") is tc
    labels = [r.label for r in tori.relabel(d, tc).regimes]
    assert labels.count("quasi-periodic") == int(tc.confirmed.sum())
    assert labels.count(tori.UNRESOLVED) == int(tc.unresolved.sum())
