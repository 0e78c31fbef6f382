"""Step-size convergence of the gear model and a cross-check against scipy's DOP853."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import gearmodel as gm
from gearmodel.model.gear import gear_rhs

P = gm.GearParams.paper()
W = 1.2          # a period-1 regime; on the orbit no dead-zone kink is crossed


def _on_orbit():
    return gm.poincare(P, W, 1500, 1)[0]


def _strobe(h_max, x0, n=20):
    return gm.poincare(P, W, 0, n + 1, h_max=h_max, x0=x0)


@pytest.mark.slow
def test_poincare_samples_converge_with_order_four():
    x0 = _on_orbit()
    ref = _strobe(0.003125, x0)
    errs = [np.max(np.abs(_strobe(h, x0) - ref)) for h in (0.05, 0.025, 0.0125)]
    orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(np.abs(orders - 4) < 0.3), (errs, orders)


@pytest.mark.slow
def test_order_drops_when_kinks_are_crossed():
    # from the paper's initial state every coordinate starts inside its dead zone: the
    # kinks make the error no longer smooth in h; we only require first-order
    # convergence here (the measured orders are reported in the book)
    x0 = gm.PAPER_X0
    ref = _strobe(0.003125, x0, 10)
    errs = [np.max(np.abs(_strobe(h, x0, 10) - ref)) for h in (0.05, 0.025, 0.0125)]
    assert errs[0] > errs[1] > errs[2]
    assert np.log2(errs[0] / errs[2]) / 2 > 1.0


@pytest.mark.slow
def test_agrees_with_scipy_dop853():
    x0 = _on_orbit()
    T = 2 * np.pi / W
    n = 20
    ours = _strobe(0.0125, x0, n)
    pk = P.pack(W)

    def f(t, x):
        out = np.empty(10)
        gear_rhs.py_func(t, x, pk, out)
        return out

    sol = solve_ivp(f, (0.0, n * T), x0, method="DOP853", rtol=1e-10, atol=1e-12,
                    max_step=0.05, t_eval=np.arange(n + 1) * T)
    assert sol.success
    assert np.max(np.abs(sol.y.T - ours)) < 1e-7
