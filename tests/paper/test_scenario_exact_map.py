"""The comparison of the exact map's events with the surrogate's
(gearmodel/paper/scenario/exact_map.py) on synthetic inputs."""

import importlib
from types import SimpleNamespace as NS

import numpy as np
import pytest

X = importlib.import_module("gearmodel.paper.scenario.exact_map")

FOUND = [dict(label="F1", kind="fold", k=1, mesh=1.4927, exact=1.4928, status="completed",
              n=5),
         dict(label="NS2", kind="neimark-sacker", k=1, mesh=1.7966, exact=1.7968,
              status="completed", n=5),
         dict(label="PD3", kind="period-doubling", k=4, mesh=1.7387, exact=np.nan,
              status="start not converged", n=0)]


def test_the_fold_window_starts_where_the_branch_exists():
    br = NS(values=np.array([1.4, 1.5, 1.6]))
    fold = NS(kind="fold", value=1.45)
    # the step's first point lies above the fold: the branch exists above it
    assert X._window(NS(values=np.array([1.6, 1.5])), fold, 0, 0.01) == (1.46, 1.44)
    assert X._window(br, NS(kind="grazing", value=1.45), 0, 0.01) == (1.44, 1.46)


def test_table_and_text():
    cells, header = X.exact_table(FOUND, 100.0)
    assert cells[0][4:6] == ("1.492800", "+0.010")
    assert cells[2][4:] == ("not found", "—", "start not converged")
    text = X.exact_text(FOUND, 100.0)
    assert text == ("The exact map locates 2 of the 3 events; the largest distance from "
                    "the surrogate's is 0.02 on the paper's axis (NS2); not located: PD3.")
    assert X.exact_text(FOUND[2:], 1.0).startswith("The exact map locates none")
    with pytest.raises(ValueError, match="half"):
        X.exact_events(None, [], [], half=0)
