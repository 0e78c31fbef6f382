"""gearmodel/paper/scenario/crossings.py on synthetic branches with known stability changes."""

from types import SimpleNamespace as NS

import numpy as np
import pytest

from gearmodel.paper.scenario import crossings as C


def _branch(values, mods, events=(), angle=0.0):
    values = np.asarray(values, float)
    mu = np.zeros((values.size, 10), complex)
    mu[:, 0] = np.asarray(mods) * np.exp(1j * angle)
    x = np.zeros((values.size, 10))
    x[:, 0] = values
    return NS(values=values, multipliers=mu, stable=np.abs(mu).max(axis=1) < 1, x=x,
              events=tuple(events))


def _event(kind, value, mu=(1.0,)):
    m = np.zeros(10, complex)
    m[:len(mu)] = mu
    x = np.zeros(10)
    x[0] = value
    return NS(kind=kind, value=value, x=x, multipliers=m, multipliers_per_mesh_period=m)


def test_a_smooth_loss_and_a_jump_at_a_grazing():
    ns = _event("neimark-sacker", 1.5, (np.exp(0.5j), np.exp(-0.5j)))
    gz = _event("grazing", 3.5, (0.9,))
    br = _branch([1, 2, 3, 4, 5], [0.9, 1.1, 1.2, 0.95, 0.9], (ns, gz), angle=0.5)
    a, b = C.stability_changes(br)
    assert (a.gained, a.smooth, a.event is ns, a.grazing) == (False, True, True, None)
    assert (b.gained, b.smooth, b.event, b.grazing is gz) == (True, False, None, True)
    assert a.kind_before == "complex pair" and (a.lo, a.hi) == (1.0, 2.0)
    # the stable intervals end at the located events
    assert C.located_intervals(br) == [(1.0, 1.5), (3.5, 5.0)]
    np.testing.assert_allclose(C.largest_modulus(br), [0.9, 1.1, 1.2, 0.95, 0.9])


def test_an_event_at_a_turning_point_is_placed_in_its_step():
    # a fold: the parameter turns back, the event's value lies beyond both step ends
    br = _branch([1.0, 1.9, 1.8, 1.0], [0.5, 0.9, 1.5, 1.5])
    br.x[:, 1] = [0.0, 1.0, 2.0, 3.0]
    fold = _event("fold", 1.95)
    fold.x[1] = 1.5
    br.events = (fold,)
    assert C.event_steps(br) == [1]
    (c,) = C.stability_changes(br)
    assert c.event is fold and C.located_intervals(br) == [(1.0, 1.95)]


def test_critical_multipliers_by_kind():
    pd = _event("period-doubling", 1.0, (0.3, -1.0 + 1e-9))
    mu, _, mod, _ = C.critical_multiplier(pd)
    assert mu.real == pytest.approx(-1.0) and mod == pytest.approx(1.0)
    ns = _event("neimark-sacker", 1.0, (0.5, np.exp(-2j), np.exp(2j)))
    mu, _, mod, turns = C.critical_multiplier(ns)
    assert mu.imag > 0 and turns == pytest.approx(2 / (2 * np.pi))
    assert C.multiplier_kind(-2.0) == "real -" and C.multiplier_kind(1j) == "complex pair"
    with pytest.raises(ValueError, match="tol"):
        C.multiplier_kind(1.0, tol=-1)


def test_no_change_no_interval():
    br = _branch([1, 2, 3], [1.2, 1.3, 1.1])
    assert C.stability_changes(br) == () and C.located_intervals(br) == []
