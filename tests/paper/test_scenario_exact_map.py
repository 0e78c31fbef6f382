"""The comparison of the exact map's events with the surrogate's
(gearmodel/paper/scenario/exact_map.py) on synthetic inputs."""

import importlib
from types import SimpleNamespace as NS

import numpy as np
import pytest

X = importlib.import_module("gearmodel.paper.scenario.exact_map")

FOUND = [dict(label="F1", kind="fold", k=1, mesh=1.4927, exact=1.4928, status="completed",
              n=5, folds=2, branch=0),
         dict(label="NS2", kind="neimark-sacker", k=1, mesh=1.7966, exact=1.7968,
              status="completed", n=5, folds=2, branch=0),
         dict(label="PD3", kind="period-doubling", k=4, mesh=1.7387, exact=np.nan,
              status="start not converged", n=0, folds=0, branch=1)]


def test_table_and_text():
    cells, header = X.exact_table(FOUND, 100.0)
    assert cells[0][4:6] == ("1.492800", "+0.010")
    assert cells[2][4:] == ("not found", "—", "start not converged (0 points)")
    assert header[-1] == "exact branch"
    text = X.exact_text(FOUND, 100.0)
    assert text == ("Continued over each branch by multiple shooting (one segment per mesh "
                    "period), the exact map passes 2 folds and locates 2 of the 3 events; "
                    "the largest distance from the surrogate's is 0.02 on the paper's axis "
                    "(NS2); stopped before the end of its interval: the branch of PD3 "
                    "(start not converged); not located: PD3.")


def test_the_text_follows_its_facts():
    one = [dict(FOUND[0], folds=1)]
    assert "passes 1 fold and locates 1 of the 1 events" in X.exact_text(one, 1.0)
    assert "stopped" not in X.exact_text(one, 1.0)
    none = [dict(FOUND[2], folds=0)]
    text = X.exact_text(none, 1.0)
    assert "passes no fold and locates none of the events" in text
    assert X.exact_text([], 1.0) == "No transition of the table to compare."


def test_an_event_off_every_branch_is_refused():
    e = NS(kind="fold", value=1.0)
    with pytest.raises(ValueError, match="lies on none of the branches"):
        X.exact_events(None, [dict(event=e, k=1, label="F1")], [])
    with pytest.raises(ValueError, match="at least one point"):
        X.exact_branch(None, NS(values=np.empty(0)))


def test_the_exact_interval_follows_the_first_step_past_the_extreme():
    down_and_back = NS(values=np.array([1.7, 1.65, 1.6, 1.62, 1.7]))
    assert X._interval(down_and_back) == (1.7, 1.6 - X.MARGIN)
    up = NS(values=np.array([1.0, 2.0, 3.1]))
    assert X._interval(up) == (1.0, 3.1 + X.MARGIN)
