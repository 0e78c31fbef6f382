"""Chapter 7's opening (gearmodel.paper.verification_text.opening), on synthetic inputs."""

import numpy as np

from gearmodel.paper import verification_text as vtext


def _rows(order):
    return [("on the orbit", np.array([1e-5, 6e-7]), np.array([order, order])),
            ("from the paper's x0", np.array([1e-3, 5e-4]), np.array([1.0, 1.0]))]


def test_opening_states_order_agreement_lorenz_and_signs():
    counts = dict(periodic=90, periodic_negative=90, aperiodic=10, aperiodic_chaotic=8)
    text = vtext.opening(_rows(4.0), 3e-9, 0.9061, counts, 0.002)
    assert text == (
        "Started on the orbit, the fixed-step RK4 scheme converges at an observed order 4.0 "
        "and agrees with an adaptive eighth-order integrator to 3e-09 over 20 mesh periods. "
        "It gives the Lorenz system a largest exponent of 0.9061, against the published "
        "0.9056. On the baseline diagram 90 of the 90 frequencies with a finite set of "
        "section points have a negative exponent, and 8 of the 10 with a cloud one above "
        "0.002.")


def test_opening_changes_with_the_facts():
    counts = dict(periodic=5, periodic_negative=4, aperiodic=3, aperiodic_chaotic=0)
    text = vtext.opening(_rows(3.5), 2e-7, 0.85, counts, 0.01)
    assert "observed order 3.5" in text and "to 2e-07 over" in text
    assert "exponent of 0.8500" in text
    assert "4 of the 5 frequencies" in text and "0 of the 3 with a cloud one above 0.01." in text


def test_the_lorenz_sentence_follows_its_error():
    counts = dict(periodic=5, periodic_negative=4, aperiodic=3, aperiodic_chaotic=0)
    near = vtext.opening(_rows(4.0), 3e-9, 0.9092, counts, 0.01, lam_err=0.0023)
    assert ("largest exponent of 0.9092 ± 0.0023 (standard error over 10 blocks), against "
            "the published 0.9056: within 2 standard errors.") in near
    far = vtext.opening(_rows(4.0), 3e-9, 0.95, counts, 0.01, lam_err=0.001)
    assert "0.9500 ± 0.0010" in far and "44.4 standard errors away." in far
