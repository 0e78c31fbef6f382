"""The Neimark–Sacker criticality reading (gearmodel/paper/scenario/criticality.py) on
synthetic amplitudes and readings with known verdicts."""

import dataclasses
import importlib
from types import SimpleNamespace as NS

import numpy as np
import pytest

from gearmodel.paper import scenario

# the package binds criticality to the function: the module by its full name
K = importlib.import_module("gearmodel.paper.scenario.criticality")

SUPER = scenario.Criticality(2.42, -1, (0.004, 0.009), (4.5e-3, 6.8e-3), 0.49,
                             ((2.427, 4.5e-3, 6e-5, 9e-4),), 1, False, "supercritical")


def test_a_square_root_has_slope_one_half():
    d = np.array([1e-3, 2e-3, 4e-3, 8e-3])
    assert K.slope(d, 0.3 * np.sqrt(d)) == pytest.approx(0.5)
    assert np.isnan(K.slope([1e-3], [1.0]))


def test_verdicts():
    assert K.verdict(0.5, False, 1) == "supercritical"
    assert K.verdict(0.5, True, 1) == "subcritical"
    assert K.verdict(0.5, False, 0) == "undetermined"        # no conclusive probe
    assert K.verdict(2.0, False, 1) == "undetermined"        # not a square root


def test_settled_runs():
    assert K.settled(NS(radius=np.full(400, 0.01)))
    assert not K.settled(NS(radius=np.linspace(1e-3, 1e-2, 400)))
    assert K.amplitude(NS(radius=np.r_[np.zeros(2), np.ones(2)])) == 1.0


def test_the_sentence_follows_the_reading():
    text = scenario.criticality_text(SUPER, 100.0, "NS7")
    assert text.startswith("* **NS7 at $\\omega$ = 242.0.** The point is supercritical")
    assert "slope 0.49" in text and "no hysteresis" in text
    sub = scenario.criticality_text(dataclasses.replace(
        SUPER, persists=True, verdict="subcritical"), 100.0, "NS7")
    assert "is subcritical" in sub and "persists on the stable side (hysteresis)" in sub
    none = scenario.criticality_text(dataclasses.replace(
        SUPER, conclusive=0, verdict="undetermined"), 100.0, "NS4")
    assert "undetermined" in none and "no probe decays enough" in none
    empty = scenario.criticality_text(dataclasses.replace(SUPER, d=()), 100.0, "NS4")
    assert "No run of the scan winds" in empty
    assert scenario.criticality_markdown([], 1.0).startswith("No Neimark")


def test_settings_are_validated():
    with pytest.raises(ValueError, match="keep"):
        scenario.CriticalitySettings(keep=1.5)
    with pytest.raises(ValueError, match="n_fit"):
        scenario.CriticalitySettings(n_fit=1)
