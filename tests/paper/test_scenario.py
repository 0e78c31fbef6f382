"""The scenario chapter's computations (gearmodel/paper/scenario.py): the table of
transitions, stable intervals, band regimes, winding, and the figures."""

from types import SimpleNamespace

import matplotlib
import numpy as np
import pytest

import gearmodel as gm
from gearmodel.paper import scenario

matplotlib.use("Agg")
P = gm.GearParams.paper()


@pytest.fixture(scope="module")
def branch():
    return gm.continuation(P, 1.45, 1.85)


def _scenario(branch, extra=()):
    return scenario.Scenario(branch, tuple(extra), None, None, None, 1.7, (), P)


def test_transitions_are_sorted_labelled_and_listed_once(branch):
    rows = scenario.transitions(_scenario(branch), P.omega_ref)
    assert [r["kind"] for r in rows] == ["fold", "neimark-sacker", "grazing", "fold"]
    np.testing.assert_allclose([r["omega"] for r in rows],
                               [1.492742, 1.796645, 1.800007, 1.805642], atol=1e-5)
    assert [r["label"] for r in rows] == ["F1", "NS2", "G3", "F4"]
    assert rows[0]["paper"] == pytest.approx(rows[0]["omega"] * P.omega_ref)
    assert "mesh clearance" in rows[2]["detail"]
    assert "turns per mesh period" in rows[1]["detail"]
    # the same branch given twice (as the extra branches continued both ways from one
    # point can be) lists each event once
    assert len(scenario.transitions(_scenario(branch, [branch]), P.omega_ref)) == 4


def test_stable_intervals_are_the_runs_of_stable_points():
    br = SimpleNamespace(values=np.array([1.0, 1.1, 1.2, 1.3, 1.25, 1.4, 1.5]),
                         stable=np.array([True, True, False, False, True, True, True]))
    assert scenario.stable_intervals(br) == [(1.0, 1.1), (1.25, 1.5)]
    assert scenario.stable_intervals(SimpleNamespace(values=np.ones(2),
                                                     stable=np.zeros(2, bool))) == []


def test_band_regimes_count_the_periods_in_a_band():
    pts = np.zeros((3, 8, 10))
    pts[1, ::2, 8:] = 1.0                     # period 2
    sw = gm.Bifurcation(np.array([1.0, 1.1, 2.0]), pts, ["ok"] * 3, np.full(3, 0.05),
                        P.to_dict(), {})
    assert scenario.band_regimes(sw, 1.0, 1.15, 1.0) == {"period-1": 1, "period-2": 1}
    assert scenario.band_regimes(sw, 5.0, 6.0, 1.0) == {}


def test_winding_needs_a_rotation_away_from_zero():
    ring = np.array([0.01, 0.02, 0.015])
    assert scenario.winds(SimpleNamespace(status="ok", rho=0.26, radius=ring))
    assert not scenario.winds(SimpleNamespace(status="ok", rho=2e-4, radius=ring))
    assert not scenario.winds(SimpleNamespace(status="stable orbit", rho=0.26, radius=ring))
    # points that pass close to the orbit are not on a circle around it
    assert not scenario.winds(SimpleNamespace(status="ok", rho=0.21,
                                              radius=np.array([3e-6, 5e-4])))


def test_the_branch_figure_marks_every_event(branch):
    import matplotlib.pyplot as plt
    fig = scenario.branch_figure(branch, P, "test")
    ax = fig.axes[0]
    assert len(ax.texts) == len(branch.events)
    labels = ax.get_legend_handles_labels()[1]
    assert {"fold", "neimark-sacker", "grazing"} <= set(labels)
    plt.close(fig)


def test_settings_quick_is_smaller():
    q, f = scenario.settings(True), scenario.settings(False)
    assert q.grid < f.grid and q.n_omega < f.n_omega


def test_last_pass_interpolates_the_last_crossing():
    br = SimpleNamespace(values=np.array([1.0, 2.0, 1.5, 3.0]),
                         x=np.arange(4.0)[:, None] * np.ones((4, 10)))
    np.testing.assert_allclose(scenario.last_pass(br, 1.75), np.full(10, 2 + 1 / 6))
    assert scenario.last_pass(br, 5.0) is None


def test_branch_rows_and_the_cases_figure(branch):
    import matplotlib.pyplot as plt
    rows = scenario.branch_rows(branch, P.omega_ref)
    assert [r["label"] for r in rows] == ["F1", "NS2", "G3", "F4"]
    bif = gm.Bifurcation(np.array([1.5, 1.6]), np.zeros((2, 3, 10)), ["ok"] * 2,
                         np.full(2, 0.05), P.to_dict(), {})
    fig = scenario.cases_figure([("a", bif, branch, P), ("b", bif, branch, P)], P.omega_ref)
    assert len(fig.axes) >= 2 and len(fig.axes[0].texts) == 4
    plt.close(fig)
