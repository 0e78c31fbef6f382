"""Chapter 6's texts (gearmodel.paper.numerics), on small synthetic inputs."""

from types import SimpleNamespace

import pytest

from gearmodel.paper import numerics


def _diagram(labels):
    return SimpleNamespace(regimes=[SimpleNamespace(label=x) for x in labels])


def test_opening_says_what_sampling_and_transient_do():
    rows = [("baseline", 100, 0, "1.00"), ("literal_signs", 20, 20, "-")]
    text = numerics.opening("period-1", 37, (0.5, 0.1, 0.3), 50, rows)
    assert text == (
        "Sampling at the nearest step of a fixed $h = 0.05$ turns one period-1 orbit into "
        "37 distinct section points, and the baseline diagram's period-1 share from 50% of "
        "the grid into 10%. A transient of 50 mesh periods leaves period-1 at 30% of the "
        "grid. Of the 2 diagrams only literal_signs diverges at 20 of its 20 frequencies.")


def test_opening_changes_with_the_facts():
    rows = [("baseline", 100, 0, "1.00"), ("coulomb", 100, 0, "2.00")]
    text = numerics.opening("period-2", 12, (0.25, 0.25, 0.125), 40, rows)
    assert "turns one period-2 orbit into 12 distinct" in text
    assert "from 25% of the grid into 25%" in text
    assert "A transient of 40 mesh periods leaves period-1 at 12% of the grid" in text
    assert text.endswith("None of the 2 diagrams diverges at any frequency.")


def test_period1_shares():
    shares = numerics.period1_shares([_diagram(["period-1", "chaos"]),
                                      _diagram(["period-1"] * 3 + ["period-2"])])
    assert shares == [0.5, 0.75]


def test_divergence_header_escapes_the_pipes():
    assert numerics.DIVERGENCE_HEADER[-1] == "largest \\|x_i\\| at the section"


def test_friction_share_is_mu0_over_the_three_mesh_terms():
    import gearmodel as gm
    # in the x10 equation the mesh force enters three times (x2' - x6' and its own term),
    # the friction force mu W once: the share is mu0 / 3, for stiffness and damping alike
    for mu0 in (0.05, 0.991):
        p = gm.GearParams.paper().replace(friction="coulomb", mu0=mu0)
        stiffness, damping = numerics.friction_share(p)
        assert abs(stiffness - mu0 / 3) < 1e-12 and abs(damping - mu0 / 3) < 1e-12


def test_friction_share_needs_a_friction_law():
    import gearmodel as gm
    import pytest
    with pytest.raises(ValueError, match="p.friction"):
        numerics.friction_share(gm.GearParams.paper())


def test_friction_share_text_follows_the_numbers():
    import gearmodel as gm
    p = gm.GearParams.paper().replace(friction="coulomb")
    assert numerics.friction_share_text(p.replace(mu0=0.6)) == (
        "20% of the mesh stiffness and 20% of the mesh damping")
    assert numerics.friction_share_text(p.replace(mu0=0.0)).startswith("nothing")


def _decaying(lams, labels):
    return SimpleNamespace(case="baseline", curve=SimpleNamespace(lam=lams),
                           regimes=[SimpleNamespace(label=x) for x in labels])


def test_decay_text_reads_the_period1_exponents():
    import math
    d = _decaying([-0.002, -0.004, 0.05, -0.003], ["period-1", "period-1", "chaotic",
                                                  "period-1"])
    assert numerics.slowest_decay(d) == (0.003, 0.002, 0.004, 3)
    text = numerics.decay_text(d)
    assert "decays at 0.0030 per unit time" in text
    assert "over the 3 period-1 frequencies of the baseline diagram" in text
    assert f"in about {1 / (0.003 * 2 * math.pi):.0f} mesh periods" in text
    assert "in about 16 mesh periods" in numerics.decay_text(
        _decaying([-0.01], ["period-1"]))
    assert "no period-1 frequency" in numerics.decay_text(_decaying([0.05], ["chaotic"]))


def test_imprint_text_below_and_above_the_tolerance():
    below = numerics.imprint_text([1.0, 1.5], [1e-7, 2e-6], 1e-4, 100.0)
    assert "at most 2.0e-06" in below and "so the sweeps see such orbits as period-1" in below
    assert "at the 2 frequencies checked" in below and "(w = 100 to 150)" in below
    above = numerics.imprint_text([1.0, 1.5], [1e-7, 2e-3], 1e-4, 100.0)
    assert "up to 2.0e-03" in above and "above the classifier's absolute tolerance" in above
    assert "at 1 of them" in above and "period-1" not in above.split("tolerance")[-1]
    assert "not measured" in numerics.imprint_text([], [], 1e-4, 100.0)
    assert "left out" not in below
    some = numerics.imprint_text([1.0, 1.5], [1e-7, 2e-6], 1e-4, 100.0, looked=15)
    assert "(w = 100 to 150; 13 of the 15 looked at are left out, as not period-1" in some
    assert "none of the 15 frequencies" in numerics.imprint_text([], [], 1e-4, 100.0,
                                                                 looked=15)
    with pytest.raises(ValueError, match="looked"):
        numerics.imprint_text([1.0, 1.5], [1e-7, 2e-6], 1e-4, 100.0, looked=1)


def test_eccentric_imprint_vanishes_without_eccentricity():
    import numpy as np

    import gearmodel as gm
    p = gm.GearParams.paper()
    w, imp = numerics.eccentric_imprint(p, [1.2], 2000)
    assert w.tolist() == [1.2] and 0 < imp[0] < 1e-4
    w0, imp0 = numerics.eccentric_imprint(p.replace(rho_p=0.0, rho_g=0.0), [1.2], 2000)
    assert np.all(imp0 <= 1e-9)
