"""The attractor census of chapter 10 (gearmodel/paper/scenario/census.py): states,
types, shares and sentences on synthetic basins with known answers."""

import importlib
from types import SimpleNamespace as NS

import matplotlib
import numpy as np
import pytest

from gearmodel.paper import scenario

matplotlib.use("Agg")
# the package binds census to the function: the module by its full name
C = importlib.import_module("gearmodel.paper.scenario.census")


def _basins(omega, attractors, labels):
    atts = tuple(dict(label=i, period=q, centroid=np.r_[np.zeros(8), d, 0.0],
                      point=np.zeros(10), count=int(np.sum(np.asarray(labels) == i)))
                 for i, (q, d) in enumerate(attractors))
    return NS(omega=omega, attractors=atts, labels=np.asarray(labels).reshape(1, -1))


def test_the_states_fill_the_box_seeded():
    s = C.CensusSettings()
    u, v = C.states(s)
    assert u.size == v.size == 10 and u.size * v.size >= 100
    assert 0.5 <= u.min() and u.max() <= 1.6 and -0.6 <= v.min() and v.max() <= 0.6
    np.testing.assert_array_equal(C.states(s)[0], u)            # the seed reproduces it
    with pytest.raises(ValueError, match="n_side"):
        C.CensusSettings(n_side=5)
    with pytest.raises(ValueError, match="delta"):
        C.CensusSettings(delta=(1.0, 0.5))


def test_types_by_period_and_exponent_sign():
    assert C.kind(4) == "period-4"
    assert C.kind(0, 0.05) == "chaotic" and C.kind(0, 1e-4) == "quasi-periodic"
    assert C.kind(0, -1e-4) == "quasi-periodic" and C.kind(0) == "aperiodic"


def test_rows_shares_and_divergence():
    b1 = _basins(1.0, [(1, 1.0), (4, 0.8)], [0, 0, 0, 1])
    b2 = _basins(2.0, [(1, 1.0), (0, 0.9)], [0, 1, -1, -1])
    rows = C.census_rows([b1, b2], [{}, {1: 0.03}], 100.0)
    assert [(r["omega"], r["kind"], r["share"]) for r in rows] == [
        (100.0, "period-1", 0.75), (100.0, "period-4", 0.25),
        (200.0, "chaotic", 0.25), (200.0, "period-1", 0.25), (200.0, "diverged", 0.5)]
    ws, kinds, shares = C.census_shares(rows)
    assert kinds == ["period-1", "period-4", "chaotic", "diverged"]
    np.testing.assert_allclose(shares.sum(axis=0), [1.0, 1.0])
    text = C.census_text(rows)
    assert "finds 4 attractor types" in text and "period-4 (at 100.0)" in text
    assert "The most attractors coexisting at one frequency: 2" in text
    cells, header = C.census_table(rows)
    assert cells[-1] == ("200.0", "diverged", "—", "50%", "—")
    import matplotlib.pyplot as plt
    fig = scenario.census_figure(rows)
    assert fig.axes[0].get_legend_handles_labels()[1] == kinds
    plt.close(fig)


def test_one_type_is_singular():
    rows = C.census_rows([_basins(1.0, [(1, 1.0)], [0, 0])], [{}], 1.0)
    assert "finds 1 attractor type: period-1 (at 1.0)." in C.census_text(rows)
    assert C.census_text([]) == "The census has no frequency."
