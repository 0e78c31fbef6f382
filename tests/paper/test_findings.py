"""The root page's findings (gearmodel.paper.findings) on synthetic verdicts: every count
and every group follows the verdicts, and a sentence appears only when its fact holds."""

import dataclasses

from gearmodel.paper import findings
from gearmodel.paper.claims import Verdict
from gearmodel.paper.claims.explain import Explanation
from gearmodel.paper.readings import Settled

R, Q, N = "reproduced", "reproduced qualitatively", "not reproduced"


def _verdicts():
    return [Verdict("B1", "3.1", "period-1 below 163", R, "ev"),
            Verdict("B2", "3.1", "four points 163-186", N, "ev"),
            Verdict("B6", "3.1", "limit cycle 240-264", Q, "ev"),
            Verdict("C1", "3.3", "Coulomb periodic below 210", N, "ev")]


def _explanations():
    return [Explanation("B1", "A stable period-1 orbit (a fixed point); more.", ""),
            Explanation("B2", "A period-4 branch losing stability at 169.4; more.",
                        "The period-4 orbit stable over 163–186 (17 later): detail."),
            Explanation("B6", "The period-1 branch is stable.", ""),
            Explanation("C1", "Coulomb friction switching: stable on 97–175; more.",
                        "A stable orbit on all of 97–210: detail.")]


def _settled(b2=0):
    return [Settled("B1", 1025, 10, 5, 3, R, ""), Settled("B2", 1025, 0, b2, 7, N, ""),
            Settled("C1", 257, 0, 0, -1, N, "")]


def test_summary_groups_by_section_with_the_mechanism():
    md = findings.summary(_verdicts(), _explanations(), _settled())
    assert md.startswith("The paper {cite}`zhang2021braiding` makes 4 claims")
    assert "1 reproduced, 1 reproduced qualitatively and 2 not reproduced." in md
    assert ("**Section 3.1, the baseline system** ({doc}`01_baseline`): 3 claims. "
            "Holding: B1 (reproduced), B6 (reproduced qualitatively); the paper's words: "
            "B1 “period-1 below 163”; B6 “limit cycle 240-264”. Not holding: B2. Why:\n"
            "- **B2**, “four points 163-186”: in the model, a period-4 branch losing "
            "stability at 169.4; the claim would need the period-4 orbit stable over "
            "163–186.\n") in md
    assert ("Not holding: C1, every claim of the section. Why:\n- **C1**, “Coulomb "
            "periodic below 210”: in the model, Coulomb friction switching: stable on "
            "97–175; the claim would need a stable orbit on all of 97–210.") in md
    assert "Section 3.2" not in md                      # no verdict there
    assert "{numref}`tab-scorecard`" in md and "{numref}`fig-scorecard`" in md
    assert md.index("Section 3.1") < md.index("Section 3.3") < md.index("11_readings")


def test_a_flipped_claim_moves_group_and_the_counts_follow():
    vs = _verdicts()
    vs[1] = dataclasses.replace(vs[1], verdict=R)           # B2 now reproduced
    md = findings.summary(vs, _explanations(), _settled())
    assert "2 reproduced, 1 reproduced qualitatively and 1 not reproduced." in md
    assert "Holding: B1 and B2 (reproduced), B6 (reproduced qualitatively);" in md
    assert "- **B2**" not in md and "Not holding: B2" not in md
    everything = [dataclasses.replace(v, verdict=R) for v in vs]
    md = findings.summary(everything, _explanations(), _settled())
    assert "Not holding" not in md and "bifurcation scenario" not in md
    assert "4 reproduced, 0 reproduced qualitatively and 0 not reproduced." in md


def test_search_names_the_claims_no_reading_reproduces():
    text = findings.search_text(_verdicts(), _settled())
    assert text == ("The paper leaves gaps and typos that the book reads one way "
                    "({doc}`00_model`); {doc}`11_readings` judges 3 claims again under up "
                    "to 1025 readings of them. No reading searched makes B2 and C1 hold: "
                    "these are what no reading of the paper reproduces.")
    text = findings.search_text(_verdicts(), _settled(b2=4))
    assert "No reading searched makes C1 hold: this is" in text
    assert text.endswith("B2, not reproduced under the book's readings, holds under some "
                         "of the others.")
    assert findings.search_text(_verdicts(), []) == ""


def test_clause_and_unbracketed():
    assert findings.clause("a (b; c); d") == "a (b; c)"
    assert findings.clause("a: b; c", ":;") == "a"
    assert findings.clause("no stop.") == "no stop"
    assert findings.unbracketed("x (yes (z)) w, u (then).") == "x w, u."
    assert findings.unbracketed("adds (1 - 0.26) f_m (69%)") == "adds (1 - 0.26) f_m (69%)"
    assert findings.unbracketed("open (end") == "open (end"
    assert findings.ids_text(["B1"]) == "B1"
    assert findings.ids_text(["B1", "B2", "B3"]) == "B1, B2 and B3"
    assert findings.count_text(1, "claim", "claims") == "1 claim"


def test_a_section_without_failures_has_no_why_and_unchecked_claims_are_named():
    vs = [Verdict("R1", "3.4", "small noise", R, "ev"), Verdict("R2", "3.4", "spectra",
                                                                "not checkable", "ev")]
    text = findings.section_text("3.4", vs, {})
    assert text == ("**Section 3.4, random perturbations** ({doc}`05_perturbation`): "
                    "2 claims. Holding: R1 (reproduced); the paper's words: R1 “small "
                    "noise”. Not checkable: R2.")
    assert findings.section_text("3.1", vs, {}) == ""
    assert "0 reproduced qualitatively, 0 not reproduced and 1 not checkable." \
        in findings.opening(vs)


def _branch(top, status):
    """A stable fake period-1 branch over w_h* 1.0-``top`` (paper axis x100)."""
    import numpy as np
    from types import SimpleNamespace
    w = np.round(np.arange(1.0, top + 1e-9, 0.05), 4)
    m = np.zeros((w.size, 10), complex)
    m[:, 0] = 0.9
    return SimpleNamespace(values=w, multipliers_per_mesh_period=m, multipliers=m,
                           stable=np.ones(w.size, bool), status=status, events=(),
                           x=np.zeros((w.size, 10)))


def test_the_summary_quotes_on_all_of_only_from_a_complete_branch():
    from types import SimpleNamespace
    from gearmodel.paper.claims import explain
    locking = dict(windows=[], step=0.001, counts={4: [], 9: [], 13: []}, rho_lo=0.2,
                   rho_hi=0.3, ranges=[], angles=[], n=0)
    vs = [Verdict("B6", "3.1", "limit cycle 240-264", N, "ev")]

    def summary(br):
        f = explain.Facts(100.0, SimpleNamespace(branch=br, lock_scan=[]), [], locking, {})
        return findings.summary(vs, explain.explain(vs, f), [])
    assert "stable on all of 240.0–264.7" in summary(_branch(3.0, "completed"))
    cut = summary(_branch(2.5, "max points"))
    assert "on all of" not in cut and "stable on 240.0–250.0 of 240.0–264.7" in cut
