"""The cascade section of chapter 10 (gearmodel/paper/scenario/cascade.py,
cascade_text.py): ratios, windows and sentences from facts with known answers."""

import dataclasses

import numpy as np
import pytest

from gearmodel.paper import scenario
from gearmodel.paper.scenario import CascadeFacts

TWO = CascadeFacts(periods=(4, 8, 16), doublings=((4, 169.93), (8, 174.45)),
                   stable=(((163.3, 169.93),), ((169.93, 174.45),), ((175.1, 179.1),)),
                   brute=((), ((171.2, 171.4),), ((182.2, 182.8),)), ratios=(),
                   stop="no period doubling on the period-16 branch")


def test_ratios_of_successive_intervals():
    # a geometric cascade with ratio 4: intervals 1, 1/4, 1/16
    w = [(4, 0.0), (8, 1.0), (16, 1.25), (32, 1.3125)]
    assert scenario.ratios(w) == pytest.approx([4.0, 4.0])
    assert scenario.ratios(w[:2]) == [] and scenario.ratios(w[:3]) == [4.0]


def test_windows_are_the_runs_of_a_period():
    from gearmodel.dynamics import Regime
    regimes = [Regime(lab, q, q) for lab, q in
               (("period-1", 1), ("period-n", 8), ("period-n", 8), ("chaotic", 0),
                ("period-n", 8))]
    assert scenario.windows(np.arange(5.0), regimes, 8) == [(1.0, 2.0), (4.0, 4.0)]
    assert scenario.windows(np.arange(5.0), regimes, 16) == []


def test_no_ratio_without_three_doublings_and_one_with_three():
    text = scenario.cascade_text(TWO)
    assert "no ratio of successive intervals" in text and "cannot be compared" in text
    assert "period 8 → 16 at $\\omega$ = 174.45" in text
    three = dataclasses.replace(TWO, doublings=TWO.doublings + ((16, 175.5),),
                                ratios=(4.3,))
    text3 = scenario.cascade_text(three)
    assert "cannot be compared" not in text3 and "is 4.30, against Feigenbaum's 4.669" in text3
    assert "3 doublings give 1 ratio)" in text3


def test_the_brute_force_windows_overlap_or_not():
    text = scenario.cascade_text(TWO)
    assert "period-8 at 171.2–171.4, overlapping it." in text
    assert "period-16 at 182.2–182.8, apart from it." in text
    none = scenario.cascade_text(dataclasses.replace(TWO, doublings=(), periods=(4,)))
    assert none.startswith("The period-4 branch has no period doubling")


def test_the_cascade_table():
    cells, header = scenario.cascade_table(TWO)
    assert header[1] == "born at (PD)"
    assert cells[0][:3] == ("period-4", "—", "169.93")
    assert cells[2][1:3] == ("174.45", "—")


def test_cascade_settings_are_validated():
    with pytest.raises(ValueError, match="ds"):
        scenario.CascadeSettings(ds=0)
    with pytest.raises(ValueError, match="generations"):
        scenario.CascadeSettings(generations=0)


@pytest.mark.slow
def test_the_cascade_switches_at_each_doubling():
    import gearmodel as gm
    p = gm.GearParams.paper()
    sc = scenario.compute(p, scenario.FULL)          # from the results cache when warm
    c = scenario.scenario_cascade(sc)
    (k0, w0), (k1, w1) = c.doublings[:2]
    assert (k0, k1) == (4, 8) and w0 < w1
    # each doubled branch starts at its doubling, with a multiplier near +1 of the
    # doubled map there (the -1 of the old map squared) and period 2k
    for old, new, (_, w) in zip(c.branches, c.branches[1:], c.doublings):
        assert new.k == 2 * old.k and abs(new.values[0] - w) < 1e-3
        assert np.min(np.abs(new.multipliers[0] - 1.0)) < 0.15


def test_without_a_doubling_branch_the_facts_say_there_is_no_cascade():
    # the scenario of another model (a rerun with other parameters) can have no extra
    # branch with a period doubling: scenario_cascade gives None
    import importlib
    ct = importlib.import_module("gearmodel.paper.scenario.cascade_text")
    f = scenario.cascade_facts(None, None, 97.7)
    assert f.periods == () and f.stop == ct.NO_START
    assert scenario.cascade_text(f) == f"No cascade: {ct.NO_START}."
    assert scenario.cascade_table(f)[0] == []
