"""The phase reading of k_w (chapter 2) and boundedness as an observation over the runs
(chapter 6): each sentence against a fact for which it holds and one for which it changes
(gearmodel.paper.phase_reading, gearmodel.paper.boundedness)."""

from types import SimpleNamespace

import numpy as np
import pytest

from gearmodel.paper import boundedness, phase_reading, summaries


def _diagram(labels, lam, kw_mode="phase", k_w=0.248, omega=None):
    omega = np.linspace(1.0, 3.0, len(labels)) if omega is None else omega
    return SimpleNamespace(bif=SimpleNamespace(omega=omega,
                                               params={"k_w": k_w, "kw_mode": kw_mode}),
                           regimes=[SimpleNamespace(label=x) for x in labels],
                           curve=SimpleNamespace(lam=np.asarray(lam, float)), omega_ref=100.0)


def test_the_phase_shift_is_k_w_radians_against_the_unshifted_excitation():
    base = _diagram(["period-1", "chaotic", "chaotic", "period-1"], [-1, 1, 1, -1], "amplitude", 0)
    f = phase_reading.phase_facts(_diagram(["period-1", "chaotic", "chaotic", "period-1"],
                                           [-1, 1, 1, -1]), base)
    assert np.isclose(f.turns, 0.248 / (2 * np.pi)) and (f.n, f.same) == (4, 4)
    text = phase_reading.phase_text([f])
    assert "0.248 rad (0.0395 of a mesh period)" in text
    assert "every one of the 4 grid frequencies" in text and "does not change" in text


def test_a_phase_read_diagram_with_other_regimes_says_they_change():
    base = _diagram(["period-1", "chaotic", "chaotic", "period-1"], [-1, 1, 1, -1], "amplitude", 0)
    f = phase_reading.phase_facts(_diagram(["period-1", "period-4", "chaotic", "chaotic"],
                                           [-1, -1, 1, 1]), base)
    text = phase_reading.phase_text([f])
    assert "at 2 of the 4 grid frequencies (50%) and another at 2" in text
    assert "does not change" not in text and "changes the regime" in text
    other_grid = phase_reading.phase_facts(
        _diagram(["period-1"] * 3, [-1] * 3), base)
    assert other_grid.n == 0 and "not compared" in phase_reading.phase_text([other_grid])
    assert phase_reading.phase_text([]) == ""


def test_phase_facts_rejects_an_amplitude_diagram():
    base = _diagram(["period-1"], [-1], "amplitude", 0)
    with pytest.raises(ValueError, match="kw_mode"):
        phase_reading.phase_facts(base, base)


def test_the_temperature_opening_adds_the_phase_sentences_with_settings(monkeypatch):
    base = _diagram(["period-1", "chaotic"], [-1, 1], "amplitude", 0)
    monkeypatch.setattr(phase_reading.study, "diagram", lambda case, s, omega_ref: base)
    ph = _diagram(["period-1", "period-1"], [-1, -1])
    named = [("k_w = 0.248", base)]
    without = summaries.temperature_opening("amplitude", named, [("k_w = 0.248", ph)])
    with_ = summaries.temperature_opening("amplitude", named, [("k_w = 0.248", ph)], "S")
    assert "rad" not in without and "at 1 of the 2 grid frequencies" in with_


def _rows(book_div=0, lit_div=351):
    return [("baseline", 1051, book_div, "1.91"), ("kw_0.248", 1051, 0, "3.00"),
            ("coulomb_mu0.991", 351, 5, "62.40"), ("literal_signs", 351, lit_div, "-")]


def test_boundedness_is_an_observation_with_its_count():
    text = boundedness.bounded_text(boundedness.divergences(_rows()))
    assert text.startswith("No theorem keeps this model bounded")
    assert "none of the 2102 runs of 2 diagrams (baseline, kw_0.248)" in text
    assert "is, at these frequencies, chaos" in text
    assert "356 diverge (coulomb_mu0.991: 5 of 351, literal_signs: 351 of 351)" in text


def test_a_diverging_book_run_withdraws_the_chaos_conclusion():
    text = boundedness.bounded_text(boundedness.divergences(_rows(book_div=3)))
    assert "3 of the 2102 runs of 2 diagrams diverge (baseline: 3 of 1051)" in text
    assert "chaos" not in text and "none of" not in text
    text = boundedness.bounded_text(boundedness.divergences(
        [("coulomb_mu0.991", 351, 0, "1"), ("literal_signs", 351, 0, "1")]))
    assert "diverge at none of their 702 runs" in text
