"""The scenario chapter's computations (gearmodel/paper/scenario/): the table of
transitions, stable intervals, band regimes, winding, the figures
(gearmodel/viz/scenario.py) and the chapter's captions and tables, against the strings
the executed book shows (book/10_scenario.ipynb)."""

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


def test_the_package_names_the_functions_not_their_modules():
    # compute.py and transitions.py share their names with the functions they define
    assert callable(scenario.compute) and callable(scenario.transitions)
    assert scenario.compute.__module__ == "gearmodel.paper.scenario.compute"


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


def test_rotation_figure_fills_the_winding_rotations():
    import matplotlib.pyplot as plt
    orbit = SimpleNamespace(x=np.zeros(10))
    rots = [SimpleNamespace(omega=w, rho=0.26, points=np.ones((5, 10)), orbit=orbit,
                            status=status, radius=np.array([0.01, 0.02]))
            for w, status in ((1.8, "ok"), (1.81, "diverged"))]
    fig = scenario.rotation_figure(SimpleNamespace(rotations=rots), 100.0, 0.26)
    assert fig.axes[0].get_legend_handles_labels()[1] == [
        "on a circle around the orbit", "not on a circle around it", "NS angle"]
    assert fig.axes[1].get_title() == "(b) section at $\\omega$ = 180.0"
    plt.close(fig)
    # the drawing takes the winding flags as given
    from gearmodel.viz import scenario as drawing
    fig = drawing.rotation_figure(rots, [True, True], 100.0)
    assert fig.axes[0].get_legend_handles_labels()[1] == ["on a circle around the orbit"]
    plt.close(fig)


# --------------------------------------------------------------------------------------
# the chapter's text: the captions and tables of book/10_scenario.ipynb, as executed

def test_figure_captions_read_as_the_book_prints_them():
    sc = SimpleNamespace(extra=(SimpleNamespace(k=4), SimpleNamespace(k=4)),
                         rotations=(None,) * 8)
    bif = SimpleNamespace(omega=np.zeros(1051))
    assert scenario.scenario_caption(sc, bif, scenario.FULL, 1.7) == (
        "(a) The brute-force diagram of $x_{10}$ (grey; 1051 frequencies, each from the "
        "paper's initial state) with the period-1 branch (black) and the period-4 branches "
        "(green; continued 0.15 in $\\omega_h^*$ either side of $\\omega_h^*$ = 1.7, where "
        "the basins find them); solid: stable, dashed: unstable; red markers: the "
        "transitions of {numref}`tab-scenario-transitions` (F fold, PD period doubling, NS "
        "Neimark–Sacker, G "
        "grazing). (b) Carried sweeps over 211 frequencies, 600 transient mesh periods and "
        "40 samples each, up (red) and down (blue).")
    none = scenario.scenario_caption(SimpleNamespace(extra=()), bif, scenario.FULL, 1.7)
    assert "the period-(none) branches" in none
    assert scenario.rotation_caption(sc, scenario.FULL) == (
        "(a) Rotation number per mesh period of the attractor reached from a state 0.001 "
        "off the unstable period-1 orbit in $\\delta$, around that orbit, at 8 frequencies "
        "past the Neimark–Sacker point (3000 transient mesh periods, 3000 points); open "
        "circles: the points do not lie on a circle around the orbit (scenario.winds). "
        "Dashed: the angle of the critical multiplier at the Neimark–Sacker point. (b) The "
        "section points at the first frequency in the $(\\delta, \\dot\\delta)$ plane, at "
        "every mesh period (the eccentric terms' phase differs from one to the next, so "
        "the circle is drawn once per phase: a band).")
    assert scenario.basin_caption(scenario.FULL, 1.7, P.omega_ref) == (
        f"Basins of attraction at $\\omega_h^*$ = 1.7 (paper axis {1.7 * P.omega_ref:.1f}): "
        "the attractor "
        "reached from each initial $(\\delta, \\dot\\delta)$ of a 80 × 80 grid, the other "
        "components those of the period-1 orbit continued from $\\omega_h^*$ = 1, after "
        "3000 mesh periods; stars: the attractors' section points; black: diverged.")
    assert scenario.CASES_CAPTION == (
        "The paper's figures 13a, 22a and 32a redrawn: the brute-force diagram (grey, each "
        "frequency from the paper's initial state) with the continued period-1 branch "
        "(solid: stable, dashed: unstable) and its transitions (labels as in "
        "{numref}`tab-scenario-cases`).")


def test_settings_take_the_chapter_grid():
    assert scenario.settings(True, grid=12).grid == 12
    assert scenario.settings(True, grid=12).n_omega == scenario.QUICK.n_omega
    assert scenario.settings(False, grid=None) is scenario.FULL


def _rows():
    return [dict(label="F1", kind="fold", branch="period-1", omega=1.4927421,
                 paper=145.43791, detail="mu = 1.000000"),
            dict(label="NS2", kind="neimark-sacker", branch="period-1", omega=1.7966449,
                 paper=175.04713, detail="angle 0.2645 turns per mesh period")]


def test_tables_read_as_the_book_prints_them():
    from gearmodel.viz import plotting
    assert plotting.table(*scenario.transitions_table(_rows())).data == (
        "|  | transition | branch | w_h* | paper axis | detail |\n"
        "|---|---|---|---|---|---|\n"
        "| F1 | fold | period-1 | 1.492742 | 145.44 | mu = 1.000000 |\n"
        "| NS2 | neimark-sacker | period-1 | 1.796645 | 175.05 | angle 0.2645 turns per "
        "mesh period |")
    # the meanings in the order of EVENT_MEANING, of the kinds found only
    assert plotting.table(*scenario.meanings_table(_rows()[::-1])).data == (
        "| transition | meaning |\n"
        "|---|---|\n"
        "| fold | fold (saddle-node): a multiplier +1; the branch turns, a jump with "
        "hysteresis |\n"
        "| neimark-sacker | Neimark-Sacker: a complex pair crosses \\|mu\\| = 1 (a torus) |")
    cases = (("a", "13a"), ("b", "22a"))
    rows = {"a": _rows()[:1], "b": _rows()}
    assert plotting.table(*scenario.cases_table(cases, rows)).data == (
        "| redrawn |  | transition | w_h* | paper axis | detail |\n"
        "|---|---|---|---|---|---|\n"
        "| the paper's figure 13a | F1 | fold | 1.492742 | 145.44 | mu = 1.000000 |\n"
        "| the paper's figure 22a | F1 | fold | 1.492742 | 145.44 | mu = 1.000000 |\n"
        "| the paper's figure 22a | NS2 | neimark-sacker | 1.796645 | 175.05 | angle 0.2645 "
        "turns per "
        "mesh period |")
    assert scenario.cases_text(cases, rows) == ("figure 13a: F1 145.4379\n"
                                                "figure 22a: F1 145.4379, NS2 175.0471")


def test_the_opening_sentences_follow_the_facts():
    F = scenario.ChapterFacts
    book = F(folds=(145.44, 175.92), ns=(175.05, 235.96), four_k=4, four_fold=162.79,
             regain=scenario.Regain(235.96, 236.0, True, None, False, True, 238.8, 0.99))
    assert scenario.lead(book) == (
        "The period-1 orbit folds at $\\omega$ = 145.4 and 175.9: between the folds two "
        "period-1 orbits coexist, with hysteresis. It loses its stability at a "
        "Neimark–Sacker point at $\\omega$ = 175.1, where a torus is born, and regains it "
        "at a second one at 236.0. The basins find an attractor of period 4 of its own, "
        "born at a fold at $\\omega$ = 162.8.")
    assert scenario.lead(F(folds=(150.0,), ns=(200.0,))) == (
        "The period-1 orbit has 1 fold on the range, so no two period-1 orbits coexist "
        "between folds. It loses its stability at a Neimark–Sacker point at $\\omega$ = "
        "200.0, where a torus is born.")
    assert scenario.lead(F()) == (
        "The period-1 orbit has no folds on the range, so no two period-1 orbits coexist "
        "between folds. It meets no Neimark–Sacker point: no torus is born on the range.")


def test_diverged_runs_count_both_kinds_of_divergence():
    from types import SimpleNamespace as NS

    from gearmodel.dynamics import STATUS_NAMES
    a = NS(status=("ok", STATUS_NAMES[1], "ok"))
    b = NS(status=tuple(STATUS_NAMES.values()))
    # the statuses the sweeps report are "diverged (non-finite)" and "diverged (bound)"
    assert sorted(s for s in STATUS_NAMES.values() if s != "ok") == \
        ["diverged (bound)", "diverged (non-finite)"]
    assert scenario.diverged_runs(a, b) == 3
    assert scenario.diverged_runs(NS(status=("ok", "ok"))) == 0


def test_the_multiplier_figure_marks_the_unit_circle_and_every_event(branch):
    import matplotlib.pyplot as plt
    sc = _scenario(branch)
    rows = scenario.transitions(sc, P.omega_ref)
    fig = scenario.multiplier_figure(sc, rows, P.omega_ref)
    (ax,) = fig.axes
    assert "|mu| = 1 (unit circle)" in ax.get_legend_handles_labels()[1]
    assert sorted(t.get_text() for t in ax.texts) == sorted(r["label"] for r in rows)
    # the Neimark-Sacker point's critical multiplier sits on the unit circle
    ns = [r for r in rows if r["kind"] == "neimark-sacker"]
    assert ns and abs(ns[0]["modulus"] - 1) < 1e-6
    assert "|mu| = 1.000000, angle" in ns[0]["detail"]
    plt.close(fig)
