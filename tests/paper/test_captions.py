"""The friction captions and the smoothed law's sentence (gearmodel.paper.captions): the
numbers are read from the law, and the sentence follows its fact."""

import pytest

from gearmodel.model.params import GearParams
from gearmodel.paper import captions

REF = 100.0


def test_the_coulomb_law_is_plus_minus_mu0_positive_over_the_approach():
    sh = captions.friction_shape(GearParams.paper(friction="coulomb"), REF)
    assert sh.lo == pytest.approx(-1.0) and sh.hi == pytest.approx(1.0)
    assert 0.0 < sh.share < 0.5                         # the approach is the shorter part
    text = captions.friction_law_caption(21, GearParams.paper(friction="coulomb"), "", REF)
    assert f"({100 * sh.share:.1f} % of the base pitch)" in text
    assert "% of the base pitch" not in captions.friction_law_caption(
        21, GearParams.paper(friction="coulomb"), "")


def test_the_smoothed_law_is_far_from_the_square_wave_only_when_its_extremes_say_so():
    soft = captions.friction_shape(GearParams.paper(friction="smoothed", kappa=50.0), REF)
    steep = captions.friction_shape(GearParams.paper(friction="smoothed", kappa=5e4), REF)
    assert max(abs(soft.lo), soft.hi) < max(abs(steep.lo), steep.hi)
    assert captions.friction_shape_text(captions.FrictionShape(0.2, -0.5, 0.2)).startswith(
        "the law is far smoother than a square wave")
    assert captions.friction_shape_text(captions.FrictionShape(0.2, -0.99, 0.98)).startswith(
        "the law is close to the Coulomb square wave")
    text = captions.friction_law_caption(31, GearParams.paper(friction="smoothed"), "", REF)
    assert f"between {soft.lo:.2f} mu0" in text or "kappa" in text


def test_friction_shape_rejects_no_friction_and_a_bad_axis():
    with pytest.raises(ValueError, match="mu0"):
        captions.friction_shape(GearParams.paper(friction="coulomb", mu0=0.0), REF)
    with pytest.raises(ValueError, match="omega_ref"):
        captions.friction_shape(GearParams.paper(friction="coulomb"), 0.0)
