"""Step-size convergence of the gear model and a cross-check against scipy's DOP853."""

import numpy as np
import pytest

import gearmodel as gm
from gearmodel.paper import verification as ver

P = gm.GearParams.paper()
W = 1.2          # a period-1 regime; on the orbit no dead-zone kink is crossed


def _on_orbit():
    return ver.orbit_point(P, W)


@pytest.mark.slow
def test_poincare_samples_converge_with_order_four():
    # the same check as chapter 7 (07_verification), which reports the orders
    errs, orders = ver.step_convergence(P, W, _on_orbit())
    assert np.all(np.abs(orders - 4) < 0.3), (errs, orders)


@pytest.mark.slow
def test_order_drops_when_kinks_are_crossed():
    # from the paper's initial state every coordinate starts inside its dead zone: the
    # kinks make the error no longer smooth in h; we only require first-order
    # convergence here (the measured orders are reported in the book)
    errs, _ = ver.step_convergence(P, W, gm.PAPER_X0, n_periods=10)
    assert errs[0] > errs[1] > errs[2]
    assert np.log2(errs[0] / errs[2]) / 2 > 1.0


@pytest.mark.slow
def test_agrees_with_scipy_dop853():
    # raises RuntimeError if DOP853 fails
    assert ver.dop853_difference(P, W, _on_orbit(), n_periods=20, h_max=0.0125) < 1e-7
