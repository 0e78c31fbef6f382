"""The claims of the paper's section 3.3, Coulomb and smoothed-Coulomb friction (C1-C4,
S1-S3): each judge registered with its explanation
(:mod:`gearmodel.paper.claims.registry`); the explanations of the two frictions are the
same functions of the case (:func:`_friction`)."""

import numpy as np

from .. import scenario
from . import sentences as S
from .explain import (case_does, exponent_story, intervals, intervals_text, ns_rows,
                      paper_range, stable_share)
from .kinds import (chaos_everywhere_claim, exponent_claim, interval_claim, is_label, is_period,
                    periodic, sequence_claim)
from .registry import claim

#: the friction's values: the book's mu0 and no passage time (mesh-synchronous switching)
COULOMB_AT = {"mu0": 0.05, "t_pass": 0.0}
#: the smoothed friction's, with the book's smoothing kappa
SMOOTHED_AT = {"mu0": 0.05, "kappa": 50.0, "t_pass": 0.0}


def _friction(case, label):
    def c1(f, v):            # C1: periodic below 210 (smoothed friction has no such claim)
        br, rows = f.cases[case]
        a, _ = paper_range(f, br)
        ns = ns_rows(rows)
        hi = 210.0
        does = f"{label} switching with the mesh: " + case_does(f, case, a, hi)
        needs = (f"a stable orbit on all of {a:.1f}–{hi:.0f}: the Neimark–Sacker point at "
                 f"{ns[0]['paper']:.1f} moved beyond {hi:.0f}, or locked windows covering "
                 f"the torus's interval" if ns and ns[0]["paper"] < hi
                 else f"a stable orbit up to {hi:.0f}")
        return does, needs

    def c2(f, v):
        br, rows = f.cases[case]
        a, b = paper_range(f, br)
        ns = ns_rows(rows)
        does = f"{label} switching with the mesh: " + case_does(f, case, a, b)
        does += ("; no period-4 branch is continued for this case (the basins are "
                 "computed for the baseline)")
        ang = [abs(np.angle(r["event"].multipliers_per_mesh_period[0])) / (2 * np.pi)
               for r in ns]
        need13 = (", ".join(f"{pp}/{q}" for q in (9, 13) for pp, _ in
                            scenario.rationals_between(min(ang), max(ang), q))
                  if ang else "")
        needs = ("a stable period-4 orbit over the paper's 4-point band, wide p/9 and p/13 "
                 "locking windows on a torus over the 9- and 13-point bands"
                 + (f" (between this branch's Neimark–Sacker angles: {need13})"
                    if need13 else "")
                 + ", and a divergence at 272, which (as for B7) needs a multiplier leaving "
                 "the unit circle: " + S.boundedness_text(S.span(br, f.ref, 272.0)))
        return does, needs

    def c3(f, v):
        br, rows = f.cases[case]
        boundary = 210.0 if case == "coulomb" else 201.0
        return exponent_story(f, br, rows, boundary, f"{label} switching with the mesh: ")

    def c4(f, v):
        br, rows = f.cases[case]
        a, b = paper_range(f, br)
        share = stable_share(f, br, a, b)
        return (f"the passage time in that range makes the friction aperiodic with the "
                f"mesh, so no branch is continued there; with {label} switching with the "
                f"mesh the period-1 branch is stable on {100 * share:.0f}% of "
                f"{a:.1f}–{b:.1f} ({intervals_text(intervals(f, br, a, b))})",
                "no stable orbit on the whole range: every orbit unstable, where the "
                f"mesh-synchronous case has a stable period-1 orbit on {100 * share:.0f}% "
                "of it")
    return c1, c2, c3, c4


_C = _friction("coulomb", "Coulomb friction")
_S = _friction("smoothed", "smoothed Coulomb friction")


@claim("C1", "3.3", "Coulomb friction periodic for 0.05 < t < 0.0581 and w < 210",
       judged_at=COULOMB_AT, explain=_C[0], search="3.3")
def claim_c1(inputs, rules):
    """Returns the :class:`Finding` of claim C1 (interval rule, periodic, t = 0.054).

    Parameters
    ----------
    inputs : Inputs
    rules : Rules

    Returns
    -------
    Finding
    """
    co = inputs.diagram("coulomb")
    return interval_claim(inputs.diagram("coulomb_t0.054", "tpass"), co.paper_omega[0], 210,
                          periodic, "periodic (t = 0.054)", rules=rules)


@claim("C2", "3.3", "Coulomb: period-1 < 163.3; 4 points 163.3-186.5; 9 points 190-203; "
       "finite 203-210; limit cycle 210-230; 13 points 230-272; divergence >= 272",
       judged_at=COULOMB_AT, explain=_C[1], search="3.3")
def claim_c2(inputs, rules):
    """Returns the :class:`Finding` of claim C2 (sequence rule).

    Parameters
    ----------
    inputs : Inputs
    rules : Rules

    Returns
    -------
    Finding
    """
    co = inputs.diagram("coulomb")
    return sequence_claim(co, [(co.paper_omega[0], 163.3, is_label("period-1"), "period-1"),
                               (163.3, 186.5, is_period(4), "period-4"),
                               (190, 203, is_period(9), "period-9"),
                               (210, 230, is_label("quasi-periodic"), "quasi-periodic"),
                               (230, 272, is_period(13), "period-13")], 272, rules=rules)


@claim("C3", "3.3", "Coulomb: max LE <= ~0 for w < 210, > 0 above",
       judged_at=COULOMB_AT, explain=_C[2], search="3.3")
def claim_c3(inputs, rules):
    """Returns the :class:`Finding` of claim C3 (exponent rule, boundary 210).

    Parameters
    ----------
    inputs : Inputs
    rules : Rules

    Returns
    -------
    Finding
    """
    return exponent_claim(inputs.diagram("coulomb"), 210, rules=rules)


@claim("C4", "3.3", "Coulomb, t in [0.0581, 0.1009]: max LE > 0 (chaos)",
       judged_at=COULOMB_AT, explain=_C[3], search="3.3")
def claim_c4(inputs, rules):
    """Returns the :class:`Finding` of claim C4 (chaos-everywhere rule, t = 0.0795).

    Parameters
    ----------
    inputs : Inputs
    rules : Rules

    Returns
    -------
    Finding
    """
    return chaos_everywhere_claim(inputs.diagram("coulomb_t0.0795", "tpass"), "t = 0.0795",
                                  rules=rules)


@claim("S1", "3.3", "smoothed Coulomb: period-1 < 163.3; 4 points 163.3-182; 9 points "
       "190-201; limit cycle 201-229; 13 points 229-272; divergence > 272",
       judged_at=SMOOTHED_AT, explain=_S[1], search="3.3")
def claim_s1(inputs, rules):
    """Returns the :class:`Finding` of claim S1 (sequence rule).

    Parameters
    ----------
    inputs : Inputs
    rules : Rules

    Returns
    -------
    Finding
    """
    sm = inputs.diagram("smoothed")
    return sequence_claim(sm, [(sm.paper_omega[0], 163.3, is_label("period-1"), "period-1"),
                               (163.3, 182, is_period(4), "period-4"),
                               (190, 201, is_period(9), "period-9"),
                               (201, 229, is_label("quasi-periodic"), "quasi-periodic"),
                               (229, 272, is_period(13), "period-13")], 272, rules=rules)


@claim("S2", "3.3", "smoothed Coulomb: max LE <= ~0 for w < 201, > 0 above",
       judged_at=SMOOTHED_AT, explain=_S[2], search="3.3")
def claim_s2(inputs, rules):
    """Returns the :class:`Finding` of claim S2 (exponent rule, boundary 201).

    Parameters
    ----------
    inputs : Inputs
    rules : Rules

    Returns
    -------
    Finding
    """
    return exponent_claim(inputs.diagram("smoothed"), 201, rules=rules)


@claim("S3", "3.3", "smoothed Coulomb, t in [0.0597, 0.0921]: max LE > 0 (chaos)",
       judged_at=SMOOTHED_AT, explain=_S[3], search="3.3")
def claim_s3(inputs, rules):
    """Returns the :class:`Finding` of claim S3 (chaos-everywhere rule, t = 0.0759).

    Parameters
    ----------
    inputs : Inputs
    rules : Rules

    Returns
    -------
    Finding
    """
    return chaos_everywhere_claim(inputs.diagram("smoothed_t0.0759", "tpass"), "t = 0.0759",
                                  rules=rules)
