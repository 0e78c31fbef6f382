"""Continuation by multiple shooting (dynamics/_multiple.py): the same branches and events
as single shooting where single shooting works, and the branch past a fold where the
k-period derivative is too large for it."""

import math

import numpy as np
import pytest
import scipy.special

from gearmodel import dynamics as dyn
from gearmodel.dynamics import ContinuationSettings as Settings
from gearmodel.dynamics._multiple import _scaled_det
from gearmodel.model.textbook import (duffing_jac, duffing_rhs, forced_oscillator_jac,
                                      forced_oscillator_rhs, mathieu_jac, mathieu_rhs,
                                      saddle_node_jac, saddle_node_rhs)


def _cyclic(blocks, wrap):
    m, n = len(blocks), blocks[0].shape[0]
    J = np.zeros((m * n, m * n))
    for i, B in enumerate(blocks):
        j = (i + 1) % m
        J[i * n:(i + 1) * n, i * n:(i + 1) * n] = B
        J[i * n:(i + 1) * n, j * n:(j + 1) * n] -= np.eye(n)
    J[(m - 1) * n:, :n] += (wrap + 1.0) * np.eye(n)
    return J


@pytest.mark.parametrize("m,n", [(2, 1), (3, 2), (5, 3)])
def test_the_cyclic_determinants_are_those_of_the_product(m, n):
    # det J = +- det(P - I) and, with the wrap-around block +I, +- det(P + I)
    rng = np.random.default_rng(m * 10 + n)
    blocks = [rng.normal(size=(n, n)) for _ in range(m)]
    P = np.eye(n)
    for B in blocks:
        P = B @ P
    for wrap, target in ((-1.0, P - np.eye(n)), (1.0, P + np.eye(n))):
        assert abs(np.linalg.det(_cyclic(blocks, wrap))) == pytest.approx(
            abs(np.linalg.det(target)), rel=1e-9)
    assert _scaled_det(np.diag([4.0, -1.0])) == pytest.approx(-2.0)
    assert _scaled_det(np.zeros((2, 2))) == 0.0


def test_the_saddle_node_over_sixty_periods_passes_its_fold_only_by_multiple_shooting():
    # x' = lambda - x^2 over k = 60 unit periods: on the unstable branch x = -sqrt(lambda)
    # the 60-period multiplier is exp(120 sqrt(lambda)), 1e52 at lambda = 1
    kw = dict(settings=Settings(ds=0.05, ds_max=0.2, event_tol=1e-10), k=60)
    br = dyn.continuation(saddle_node_rhs, saddle_node_jac, [0.8], [1.0], 0, 1.0, -1.0,
                          1.0, 20, segments=60, **kw)
    assert br.status == "completed" and br.values[-1] == 1.0
    assert br.x[0, 0] == pytest.approx(1.0, abs=1e-9)
    assert br.x[-1, 0] == pytest.approx(-1.0, abs=1e-9)
    np.testing.assert_allclose(br.x[:, 0] ** 2, br.values, atol=1e-8)
    assert [e.kind for e in br.events] == ["fold"]
    assert br.events[0].value == pytest.approx(0.0, abs=1e-9)
    single = dyn.continuation(saddle_node_rhs, saddle_node_jac, [0.8], [1.0], 0, 1.0, -1.0,
                              1.0, 20, **kw)
    assert not (single.status == "completed" and single.x[-1, 0] < -0.9)


def test_multiple_shooting_finds_the_duffing_folds_of_single_shooting():
    zeta, beta, force = 0.02, 0.1, 0.05
    args = (duffing_rhs, duffing_jac, [0.0, 0.0], [zeta, beta, force, 0.9], 3, 0.9, 1.2,
            lambda w: 2 * math.pi / w, 200)
    kw = dict(settings=Settings(ds=0.02, ds_max=0.05), k=3)
    one = dyn.continuation(*args, **kw)
    three = dyn.continuation(*args, segments=3, **kw)
    assert one.status == three.status == "completed"
    assert [e.kind for e in three.events] == [e.kind for e in one.events] == ["fold"] * 2
    np.testing.assert_allclose([e.value for e in three.events],
                               [e.value for e in one.events], rtol=1e-8)
    for e in three.events:
        assert np.min(np.abs(e.multipliers - 1.0)) < 1e-5


def test_multiple_shooting_finds_the_mathieu_tongue_edges_of_the_two_period_map():
    # over two periods a multiplier -1 of the one-period map is a multiplier +1: the four
    # edges of the first two tongues are branch points of the 2-map at the published values
    q = 1.0
    br = dyn.continuation(mathieu_rhs, mathieu_jac, [0.0, 0.0], [0.0, q], 0, -0.3, 4.6,
                          math.pi, 400, k=2, segments=2,
                          settings=Settings(ds=0.05, ds_max=0.1))
    assert br.status == "completed"
    published = [scipy.special.mathieu_b(1, q), scipy.special.mathieu_a(1, q),
                 scipy.special.mathieu_b(2, q), scipy.special.mathieu_a(2, q)]
    assert [e.kind for e in br.events] == ["branch-point"] * 4
    np.testing.assert_allclose([e.value for e in br.events], published, rtol=0, atol=1e-6)


def test_multiple_shooting_locates_the_grazing_over_the_segments():
    zeta, w, c = 0.05, 1.4, 0.5
    switch = (np.array([[1.0, 0.0], [1.0, 0.0]]), np.array([c, -10.0]))
    br = dyn.continuation(forced_oscillator_rhs, forced_oscillator_jac, [0.0, 0.0],
                          [zeta, 0.1, w], 1, 0.1, 2.0, 2 * math.pi / w, 250, k=2,
                          segments=2, settings=Settings(ds=0.05, ds_max=0.2), switch=switch)
    assert br.status == "completed"
    assert [(e.kind, e.surface, e.extreme) for e in br.events] == [("grazing", 0, "max")]
    assert br.events[0].value == pytest.approx(c * abs(1.0 - w**2 + 2j * zeta * w),
                                               abs=1e-7)
    assert br.extremes.shape == (br.values.size, 2, 2)


def test_segments_must_divide_the_periods():
    with pytest.raises(ValueError, match="segments must divide k = 4"):
        dyn.continuation(saddle_node_rhs, saddle_node_jac, [0.8], [1.0], 0, 1.0, 0.5, 1.0,
                         20, k=4, segments=3)
