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
