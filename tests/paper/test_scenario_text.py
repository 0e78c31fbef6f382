"""Chapter 10's sentences from facts (gearmodel/paper/scenario/text.py,
chapter_facts.py): every conclusion changes or vanishes when its fact is reversed."""

import dataclasses

import numpy as np
import pytest

from gearmodel.paper import scenario
from gearmodel.paper.scenario import ChapterFacts, Continued, Regain

BOOK = ChapterFacts(
    folds=(145.9, 176.5), graze=175.9, apart=31, between=31, ns=(175.6, 236.7),
    turns=0.2645, stable=((97.7, 176.5), (145.9, 175.6), (236.7, 303.0)),
    branch=Continued("completed", 97.7, 303.0),
    regain=Regain(236.7, 236.8, True, 239.4, False, True, 239.5, 0.9998),
    four_k=4, four_fold=163.3, four_pd=169.9, lock_read=True, quarter_windows=0,
    quarter_closest=4.5e-3, b4={"up": {"aperiodic": 23}}, div=0, n_runs=1473)


def _f(**kw):
    return dataclasses.replace(BOOK, **kw)


LOCKING = "So the period-4 band is not a 1:4 locking on a torus"


def test_the_locking_conclusion_needs_the_scan_read_and_no_quarter_window():
    assert LOCKING in scenario.b2_text(BOOK)
    # the scan not read: no conclusion, and it says so
    unread = scenario.b2_text(_f(lock_read=False))
    assert LOCKING not in unread and "locking scan was not run" in unread
    # a 1:4 window found: the opposite conclusion
    found = scenario.b2_text(_f(quarter_windows=2))
    assert LOCKING not in found and "can be a 1:4 locking" in found
    # the torus born below the band's start: no conclusion
    below = scenario.b2_text(_f(ns=(150.0, 236.7)))
    assert LOCKING not in below and "below 163.3" in below


def test_no_broken_sentence_when_a_part_is_empty():
    for f in (_f(ns=()), _f(four_pd=None), _f(ns=(), lock_read=False), _f(turns=None, ns=())):
        text = scenario.b2_text(f)
        assert ": the" not in text.split("**")[-1][:3]
        assert "and :" not in text and " : " not in text and ".." not in text
    assert "no torus to lock on" in scenario.b2_text(_f(ns=()))
    assert "basins find no attractor" in scenario.b2_text(_f(four_fold=None))


def test_where_the_papers_band_starts_follows_the_fold():
    assert "is that fold" in scenario.b2_text(BOOK)
    assert "lies outside that interval" in scenario.b2_text(_f(four_fold=165.0))
    assert "lies inside that interval" in scenario.b2_text(_f(four_fold=160.0))
    assert "past the period doubling" not in scenario.b2_text(_f(four_pd=190.0))


def test_the_resonance_distance_has_its_side():
    assert scenario.resonance_text(0.2645) == (
        "its angle, 0.2645 turns per mesh period, lies 0.0145 above the strong 1:4 "
        "resonance (1/4 turn)")
    assert "0.0100 below" in scenario.resonance_text(0.24)
    assert scenario.resonance_text(None) == ""


def test_the_regain_sentence_follows_the_stability_change():
    assert "regains it at a second one at 236.7" in scenario.lead(BOOK)
    assert "changes no stability" in scenario.lead(BOOK)
    # the grazing changes the stability (non-smooth): named, not "regains at the NS"
    jump = _f(regain=Regain(236.7, 239.5, False, 239.4, True, True, 239.5, 0.99))
    text = scenario.lead(jump)
    assert "regains it" not in text and "stable again only from 239.5" in text
    assert "grazing at 239.4" in text and "non-smooth" in text
    # not stable again at all
    assert "not stable again" in scenario.lead(_f(regain=None))
    # coarse only: the grazing in the step is mentioned, no claim about it
    coarse = scenario.lead(_f(regain=Regain(236.7, 239.5, True, 239.4, False, False,
                                            239.5, 0.99)))
    assert "also holds a grazing" in coarse and "changes no stability" not in coarse


def test_a_truncated_continuation_says_so():
    assert "stopped" not in scenario.lead(BOOK)
    for status in ("max points", "step too small"):
        cut = _f(branch=Continued(status, 97.7, 250.0), stable=((236.7, 250.0),))
        assert f"stopped at $\\omega$ = 250.0 (status “{status}”)" in scenario.lead(cut)
        claims = scenario.claims_text(cut, 1.7)
        assert claims.count("stopped at") == 2      # the torus and the B7 bullets


def test_b7_and_b4_conclusions_follow_their_facts():
    assert "stable, bounded orbit where the paper reports divergence" in \
        scenario.claims_text(BOOK, 1.7)
    off = scenario.claims_text(_f(stable=((236.7, 260.0),)), 1.7)
    assert "where the paper reports divergence" not in off
    assert "which contain the band" in scenario.claims_text(BOOK, 1.7)
    assert "which contain the band" not in scenario.claims_text(_f(ns=(195.0, 236.7)), 1.7)


def test_hysteresis_needs_two_folds_and_the_grazing_is_optional():
    assert "**Hysteresis.**" in scenario.claims_text(BOOK, 1.7)
    assert "**Hysteresis.**" not in scenario.claims_text(_f(folds=(145.9,)), 1.7)
    assert "grazes" not in scenario.claims_text(_f(graze=None), 1.7)
    assert "so no two period-1 orbits coexist" in scenario.lead(_f(folds=()))
    assert "with hysteresis" not in scenario.lead(_f(folds=()))


def test_facts_properties():
    assert BOOK.torus_after_b2 and BOOK.b4_inside_torus and BOOK.b7_stable
    assert not _f(ns=()).torus_after_b2
    assert not _f(stable=()).b7_stable
    assert Continued("completed", 0, 1).complete and not Continued("max points", 0, 1).complete
    assert np.isnan(ChapterFacts().quarter_closest)


def _rotation(points, radius, periods=2):
    from types import SimpleNamespace as NS
    orbit = NS(periods=periods, multipliers_per_mesh_period=np.array([1.001, 0.5]))
    return NS(rho=0.2501, omega=1.8, points=points, radius=np.asarray(radius), orbit=orbit)


def test_a_rotation_near_a_quarter_is_a_locking_only_when_its_points_repeat():
    n = 400
    # period 4 in delta: repeats after lcm(4, 2) = 4 mesh periods
    pts = np.zeros((n, 10))
    pts[:, 8] = np.cos(np.pi / 2 * np.arange(n)) * 0.01
    locked = scenario.near_quarter_text(_rotation(pts, [0.01, 0.01]), [0.25])
    assert "is a 1:4 locking" in locked and "is not" not in locked
    assert "reaches 1.0e-02, above the offset" in locked
    # a slow drift: the points do not repeat
    pts[:, 9] = np.linspace(0, 0.01, n)
    drift = scenario.near_quarter_text(_rotation(pts, [5e-4, 8e-4]), [0.2499, 0.2502])
    assert "is not a 1:4 locking" in drift and "not a settled circle" in drift
    assert drift.endswith("reads 0.2499, 0.2502.")


@pytest.mark.slow
def test_the_branch_regains_stability_at_the_second_ns_point_not_the_grazing():
    import gearmodel as gm
    from gearmodel.paper import study
    p = gm.GearParams.paper()
    sc = scenario.compute(p, scenario.FULL)          # from the results cache when warm
    rows = scenario.transitions(sc, p.omega_ref)
    d = study.diagram("baseline", study.settings(False), lyapunov=False, params=p)
    f = scenario.chapter_facts(sc, rows, d.bif, p.omega_ref)
    g = f.regain
    # the refined branch changes stability once, in the step of the Neimark-Sacker point;
    # the grazing just above it (in the coarse branch's same step) changes none
    assert g.refined and g.smooth and not g.grazing_changes
    assert g.ns < g.at < g.grazing < g.coarse_at
    assert g.at - g.ns < 0.2                          # the refined step, on the paper's axis
    # the stable intervals start and end at located events
    assert f.stable[-1][0] == pytest.approx(f.ns[-1])
