"""Chapter 6's texts (gearmodel.paper.numerics), on small synthetic inputs."""

from types import SimpleNamespace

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
