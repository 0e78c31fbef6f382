"""Regime summaries and claim rules on synthetic diagrams with known answers."""

from types import SimpleNamespace

import numpy as np

from gearmodel.paper import analysis, claims
from gearmodel.dynamics import Regime

P1, P4, QP, CH = (Regime("period-1", 1, 1), Regime("period-n", 4, 4),
                  Regime("quasi-periodic", 0, 64), Regime("chaotic", 0, 64))


def _diagram(regs, w):
    bif = SimpleNamespace(diverged=np.zeros(len(regs), bool), omega=np.asarray(w))
    return SimpleNamespace(paper_omega=np.asarray(w), regimes=regs, bif=bif,
                           curve=SimpleNamespace(lam=np.array(
                               [0.05 if r.label == "chaotic" else -0.01 for r in regs])))


def test_segments_and_first():
    w = np.arange(10.0)
    regs = [P1] * 3 + [P4] * 2 + [CH] * 5
    assert analysis.segments(w, regs) == [(0.0, 2.0, "period-1"), (3.0, 4.0, "period-4"),
                                          (5.0, 9.0, "chaotic")]
    assert analysis.first_period(w, regs, 4) == 3.0
    assert np.isnan(analysis.first_period(w, regs, 9))
    assert analysis.chaotic_band(w, regs) == (5.0, 9.0)
    assert analysis.fraction(w, regs, 2, 5, lambda r: r.period == 4) == 0.5


def test_interval_rule():
    w = np.linspace(100, 300, 201)
    regs = [CH if 213 <= x <= 240 else P1 for x in w]
    d = _diagram(regs, w)
    assert claims.interval_claim(d, 213, 240, lambda r: r.label == "chaotic", "chaos")[0] \
        == claims.R
    # shifted by 20 units: half the interval
    regs = [CH if 230 <= x <= 257 else P1 for x in w]
    v, ev = claims.interval_claim(_diagram(regs, w), 213, 240,
                                  lambda r: r.label == "chaotic", "chaos")
    assert v == claims.Q and "chaos at 39%" in ev
    regs = [P1 for _ in w]
    assert claims.interval_claim(_diagram(regs, w), 213, 240,
                                 lambda r: r.label == "chaotic", "chaos")[0] == claims.N


def test_exponent_rule():
    w = np.linspace(100, 300, 201)
    regs = [CH if x > 213 else P1 for x in w]
    assert claims.exponent_claim(_diagram(regs, w), 213)[0] == claims.R
    regs = [P1 for _ in w]
    assert claims.exponent_claim(_diagram(regs, w), 213)[0] == claims.N


def test_chaos_onset_ignores_isolated_points():
    w = np.arange(40.0)
    regs = [QP] * 40
    regs[5] = CH
    for j in range(20, 40):
        regs[j] = CH if j % 3 else QP
    assert analysis.chaotic_band(w, regs)[0] == 5.0
    assert analysis.chaos_onset(w, regs) == 20.0
