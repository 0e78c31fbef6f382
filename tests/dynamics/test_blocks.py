"""The exponents' standard errors by batch means (dynamics/blocks.py): zero where every
block has the same exponent, consistent with a published exponent, and the same from
every engine."""

import numpy as np
import pytest

import gearmodel as gm
from gearmodel import dynamics as dyn
from gearmodel.dynamics import blocks
from gearmodel.model.textbook import linear_rhs, lorenz_rhs


def test_block_length_and_the_error_of_given_block_exponents():
    assert blocks.block_length(2000) == 200 and blocks.block_length(19) == 1
    assert blocks.block_length(9) == 0
    with pytest.raises(ValueError, match="n_blocks"):
        blocks.block_length(100, 1)
    acc = np.zeros(blocks.ROWS)
    rates = [0.1, 0.3, 0.2, 0.4]
    for k, r in enumerate(rates, start=1):     # one interval of unit time per block
        acc[0] += r
        blocks.account(acc, 0, 1, k, 1, 1.0)
    assert acc[5] == 4.0
    assert blocks.standard_error(acc, 0, 1) == pytest.approx(
        np.std(rates, ddof=1) / 2.0, rel=1e-12)
    one = np.zeros(blocks.ROWS)
    one[5] = 1.0
    assert np.isnan(blocks.standard_error(one, 0, 1))


def test_a_linear_contraction_has_the_same_exponent_in_every_block():
    lam, err = dyn.max_lyapunov(linear_rhs, [1.0], [-0.5], 0.01, 0, 10000, with_error=True)
    assert lam == pytest.approx(-0.5, abs=1e-8) and err == pytest.approx(0.0, abs=1e-10)


def test_the_lorenz_exponent_lies_within_three_errors_of_the_published_value():
    # lambda_1 = 0.9056 (Sprott 2003, Chaos and Time-Series Analysis, table A.1)
    lam, err = dyn.max_lyapunov(lorenz_rhs, [1.0, 1.0, 1.0], [10.0, 28.0, 8.0 / 3.0], 0.01,
                                2000, 200000, with_error=True)
    assert 0 < err < 0.01
    assert abs(lam - 0.9056) < 3 * err + 1e-3
    l2, _, e2 = dyn.sweep_max_lyapunov(lorenz_rhs, [1.0, 1.0, 1.0],
                                       np.array([[10.0, 28.0, 8.0 / 3.0]]), 0.01, 2000,
                                       200000, 100, with_error=True)
    assert l2[0] == lam and e2[0] == err
    with pytest.raises(ValueError, match="jac must be None"):
        dyn.max_lyapunov(lorenz_rhs, [1.0, 1.0, 1.0], [10.0, 28.0, 8.0 / 3.0], 0.01, 0, 100,
                         jac=lorenz_rhs, with_error=True)


@pytest.mark.parametrize("p", [gm.GearParams.paper(), gm.GearParams.paper_perturbed()],
                         ids=["tables", "perturbed"])
def test_every_engine_gives_the_same_errors(p):
    om = np.linspace(1.5, 2.5, 5)
    a = gm.lyapunov_curve(p, om, 20, 40, seed=3, engine="direct")
    b = gm.lyapunov_curve(p, om, 20, 40, seed=3, engine="ensemble")
    assert np.all(np.isfinite(a.err)) and np.all(a.err >= 0)
    assert np.max(np.abs(a.err - b.err)) < 1e-6
    bif, curve = gm.bifurcation_and_lyapunov(p, om, 20, 4, 20, 40, seed=3)
    assert np.max(np.abs(curve.err - b.err)) < 1e-6
    one = gm.max_lyapunov(p, om[0], 20, 40, seed=3, with_error=True)
    assert one == (a.lam[0], a.err[0]) and gm.max_lyapunov(p, om[0], 20, 40, seed=3) == one[0]


def test_the_qr_spectrum_errors_are_zero_for_constant_rates_and_follow_the_order():
    from gearmodel.model.textbook import linear_jac
    A = np.diag([-2.0, -0.5, -1.0])      # unsorted: the errors must follow the sort
    spec, err = dyn.lyapunov_spectrum(linear_rhs, linear_jac, [1.0, 1.0, 1.0], A.ravel(),
                                      0.01, 0, 20000, with_error=True)
    np.testing.assert_allclose(spec, [-0.5, -1.0, -2.0], atol=1e-8)
    # the variance of equal block rates is rounding (1e-16), its square root 1e-8
    assert err.shape == (3,) and np.all(np.abs(err) < 1e-7)
    assert np.array_equal(spec, dyn.lyapunov_spectrum(linear_rhs, linear_jac,
                                                      [1.0, 1.0, 1.0], A.ravel(), 0.01, 0,
                                                      20000))


def test_the_lorenz_qr_spectrum_lies_within_three_errors_of_the_published_values():
    # 0.9056, 0, -14.5723 (Sprott 2003, table A.1)
    from gearmodel.model.textbook import lorenz_jac
    spec, err = dyn.lyapunov_spectrum(lorenz_rhs, lorenz_jac, [1.0, 1.0, 1.0],
                                      [10.0, 28.0, 8.0 / 3.0], 0.01, 2000, 100000,
                                      with_error=True)
    assert np.all((err > 0) & (err < 0.05))
    published = np.array([0.9056, 0.0, -14.5723])
    assert np.all(np.abs(spec - published) < 3 * err + 2e-3)
    # too short a run for two blocks: no error, not a made-up one
    _, short = dyn.lyapunov_spectrum(lorenz_rhs, lorenz_jac, [1.0, 1.0, 1.0],
                                     [10.0, 28.0, 8.0 / 3.0], 0.01, 0, 500, with_error=True)
    assert np.all(np.isnan(short))
