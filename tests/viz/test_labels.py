"""The scenario figures' event labels do not overlap, however crowded the events."""

import itertools

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

from gearmodel.viz import plotting, scenario  # noqa: E402

import synthetic_inputs as syn  # noqa: E402


def _no_overlap(boxes):
    for a, b in itertools.combinations(boxes, 2):
        assert not a.overlaps(b), (a, b)


@pytest.fixture(autouse=True)
def style():
    with matplotlib.rc_context():
        plotting.use()
        yield
    plt.close("all")


def test_six_events_within_one_percent_of_the_axis_get_separate_labels():
    rows = syn.crowded_rows()
    fig = scenario.cases_figure([("a", syn.bif(), syn.branch(), None)] * 2, [rows, rows],
                                syn.REF)
    boxes = scenario.label_boxes(fig)
    assert len(boxes) == 12
    _no_overlap(boxes)


def test_the_scenario_figure_labels_both_panels_apart():
    rows = syn.crowded_rows() + syn.crowded_rows(centre=1.5, n=4)
    for r, i in zip(rows, range(1, len(rows) + 1)):
        r["label"] = r["label"].rstrip("0123456789") + str(i)
    fig = scenario.scenario_figure(syn.scenario(), syn.bif(), rows, syn.REF)
    boxes = scenario.label_boxes(fig)
    assert len(boxes) == 2 * len(rows)
    _no_overlap(boxes)


def test_labels_stay_above_the_data_and_inside_the_axes():
    fig, ax = plt.subplots(figsize=(7.5, 3.0))
    ax.plot([0.0, 1.0], [0.0, 1.0])
    texts = scenario.label_events(ax, [0.5] * 40, [0.5] * 40, [f"NS{i}" for i in range(40)])
    assert len(texts) == 40 and ax.get_ylim()[1] > 1.0      # room made above the data
    boxes = scenario.label_boxes(fig)
    _no_overlap(boxes)
    frame = ax.get_window_extent()
    assert all(frame.x0 - 1 <= b.x0 and b.x1 <= frame.x1 + 1 for b in boxes)


def test_spread_lays_crowded_labels_side_by_side_centred_on_their_events():
    c = scenario._spread([0.5, 0.5, 0.5], [0.1, 0.1, 0.1], 0.0, 1.0)
    np.testing.assert_allclose(c, [0.4, 0.5, 0.6])
    c = scenario._spread([0.0, 0.9], [0.2, 0.2], 0.0, 1.0)     # pushed inside the ends
    np.testing.assert_allclose(c, [0.1, 0.9])
