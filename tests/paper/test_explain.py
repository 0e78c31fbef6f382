"""The locking-window readers of gearmodel.paper.scenario and the claims' explanations of
gearmodel.paper.claims.explain (the text itself is checked under nbval in chapter 8)."""

from types import SimpleNamespace

import numpy as np

from gearmodel.paper import claims, scenario
from gearmodel.paper.claims import explain


def _rotation(omega, rho, q=None, n=400, periods=1, radius=0.1):
    """A fake Rotation: points on a circle turning by rho per iterate (exactly periodic
    with period q when rho = p/q)."""
    k = np.arange(n)
    pts = np.zeros((n, 10))
    pts[:, 8] = radius * np.cos(2 * np.pi * rho * k)
    pts[:, 9] = radius * np.sin(2 * np.pi * rho * k)
    return SimpleNamespace(omega=omega, rho=rho, status="ok", points=pts,
                           radius=np.full(n, radius),
                           orbit=SimpleNamespace(periods=periods))


def test_every_claim_has_an_explanation():
    assert list(claims.EXPLAIN) == list(claims.CLAIMS)
    assert all(callable(c.explain) for c in claims.CLAIMS.values())


def test_fact_lines_are_the_transitions_then_the_locked_windows():
    f = SimpleNamespace(ref=2.0, rows=[dict(label="F1", kind="fold", branch="period-1",
                                            paper=170.04)],
                        locking={"windows": [dict(p=2, q=9, lo=100.0, hi=100.5)]})
    assert explain.fact_lines(f) == ("F1    fold             period-1  paper 170.0\n"
                                     "locked 2/9: paper 200.0-201.0\n")
    assert explain.fact_lines(SimpleNamespace(ref=1.0, rows=[], locking={"windows": []})) == ""


def test_rationals_between():
    assert scenario.rationals_between(0.22, 0.2645, 4) == [(1, 4)]
    assert scenario.rationals_between(0.22, 0.2645, 9) == [(2, 9)]
    assert scenario.rationals_between(0.22, 0.2645, 13) == [(3, 13)]
    assert scenario.rationals_between(0.3, 0.32, 4) == []


def test_locked_windows_are_runs_of_one_rational():
    rots = [_rotation(1.0, 0.2637), _rotation(1.1, 0.25), _rotation(1.2, 0.25),
            _rotation(1.3, 0.253), _rotation(1.4, 2 / 9), _rotation(1.5, 0.26)]
    assert scenario.locked_ratio(rots[1]) == (1, 4)
    assert scenario.locked_ratio(rots[3]) is None          # drifts: not locked
    ws = scenario.locked_windows(rots)
    assert [(w["p"], w["q"], w["n"]) for w in ws] == [(1, 4, 2), (2, 9, 1)]
    assert np.isclose(ws[0]["width"], 0.1) and ws[1]["width"] == 0.0
    # the repetition is tested over lcm(q, Z) iterates: Z = 30 for the gear model
    assert scenario.repeat_gap(_rotation(1.0, 0.25, periods=30), 4) < 1e-12
