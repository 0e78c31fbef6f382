"""The claims of the paper's section 3.2, the temperature term k_w (K1-K3): each judge
registered with its explanation (:mod:`gearmodel.paper.claims.registry`)."""

import numpy as np

from ...api import X10
from .. import analysis
from . import sentences as S
from .explain import (NAMES, case_does, first_instability, intervals, max_mu_at, ns_rows,
                      paper_range)

#: the frequencies around K2's divergence at 240 whose runs are counted
K2_AROUND = (235.0, 245.0)
from .findings import Finding
from .kinds import chaos_everywhere_claim, divergence_claim, interval_claim, is_label
from .registry import claim
from .rules import N, Q, R, U

#: k_w = 0.248 read as an amplitude (the paper's value)
KW_AT = {"k_w": 0.248, "kw_mode": "amplitude"}
#: the large k_w of K3 (the paper's)
KW_LARGE_AT = {"k_w_large": 0.32, "kw_mode": "amplitude"}


def _k1(f, v):
    br, rows = f.cases["kw_0.248"]
    first = first_instability(rows)
    does = "with k_w = 0.248: " + case_does(f, "kw_0.248", *paper_range(f, br))
    if first is not None:
        does += (f"; the orbit first loses stability at a "
                 f"{NAMES[first['kind']]} at {first['paper']:.1f}")
        if "kw_0.248" in f.runs:
            w, _, labels = f.runs["kw_0.248"]
            chaos = [x for x, lab in zip(w, labels) if lab == "chaotic"]
            does += "; " + S.follows_text(first["paper"], min(chaos) if chaos else None,
                                          intervals(f, br, *paper_range(f, br)))
    return does, f"the first loss of stability near 200 instead of " + \
        (f"{first['paper']:.1f}" if first is not None else "none")


@claim("K1", "3.2", "k_w = 0.248: larger x10 amplitude than k_w = 0; chaos from w ~ 200",
       judged_at=KW_AT, explain=_k1, search="3.2")
def claim_k1(inputs, rules):
    """Returns the :class:`Finding` of claim K1: reproduced if the x10 amplitude grows and
    sustained chaos starts earlier, within ``rules.onset_within`` of w = 200;
    qualitatively if both hold
    elsewhere; otherwise not.

    Parameters
    ----------
    inputs : Inputs
    rules : Rules

    Returns
    -------
    Finding
    """
    base, kw = inputs.diagram("baseline"), inputs.diagram("kw_0.248")
    a0 = np.nanmax(np.abs(base.bif.points[:, :, X10]))
    a1 = np.nanmax(np.abs(kw.bif.points[:, :, X10]))
    c0 = analysis.chaos_onset(base.paper_omega, base.regimes)
    c1 = analysis.chaos_onset(kw.paper_omega, kw.regimes)
    ok = int(a1 > a0) + int(c1 < c0)
    v = R if ok == 2 and abs(c1 - 200) < rules.onset_within else (Q if ok == 2 else N)
    return Finding(v, f"max |x10| {a1:.2f} vs {a0:.2f} (k_w = 0); onset of sustained chaos "
                      f"at w = {analysis.w_text(c1)} vs {analysis.w_text(c0)} (k_w = 0); "
                      "paper: ~200 vs 213")


def _k2(f, v):
    br, rows = f.cases["kw_0.248"]
    a, b = paper_range(f, br)
    ns = ns_rows(rows)
    does = "with k_w = 0.248: " + case_does(f, "kw_0.248", 200.0, 240.0)
    mu, _ = max_mu_at(br, 240.0 / f.ref)
    around = (f"; {S.runs_text(S.runs(*f.runs['kw_0.248'][:2], *K2_AROUND))}"
              if "kw_0.248" in f.runs else "")
    return does, ("a torus stable over 215–240 (a supercritical Neimark–Sacker point near "
                  "215 and no breakdown below 240"
                  + (f"; the model's Neimark–Sacker points are at "
                     + ", ".join(f"{r['paper']:.1f}" for r in ns) if ns else "")
                  + f") and, at 240, a divergence, which as for B7 needs a multiplier "
                  f"leaving the unit circle with no bounded attractor to take over "
                  f"(largest multiplier per mesh period on the branch at 240: {mu:.4f}"
                  f"{around})")


@claim("K2", "3.2", "k_w = 0.248: chaos 200-215, limit cycle 215-240, divergence at 240",
       judged_at=KW_AT, explain=_k2, search="3.2")
def claim_k2(inputs, rules):
    """Returns the :class:`Finding` of claim K2: the worst verdict of its three parts
    (interval rule on chaos and quasi-periodicity, divergence rule at 240).

    Parameters
    ----------
    inputs : Inputs
    rules : Rules

    Returns
    -------
    Finding
    """
    kw = inputs.diagram("kw_0.248")
    r1 = interval_claim(kw, 200, 215, is_label("chaotic"), "chaos", rules=rules)
    r2 = interval_claim(kw, 215, 240, is_label("quasi-periodic"), "quasi-periodic", rules=rules)
    r3 = divergence_claim(kw, 239, 241, rules=rules)
    worst = max((r1[0], r2[0], r3[0]), key=[R, Q, N, U].index)
    return Finding(worst, f"{r1[1]}; {r2[1]}; {r3[1]}", r1.spans + r2.spans + r3.spans)


def _k3(f, v):
    br, _ = f.cases["kw_0.32"]
    return ("with k_w = 0.32: " + case_does(f, "kw_0.32", *paper_range(f, br)),
            "no stable orbit anywhere on the range")


@claim("K3", "3.2", "k_w >= 0.32: chaotic (max LE > 0) everywhere",
       judged_at=KW_LARGE_AT, explain=_k3, search="3.2")
def claim_k3(inputs, rules):
    """Returns the :class:`Finding` of claim K3 (chaos-everywhere rule, k_w = 0.32).

    Parameters
    ----------
    inputs : Inputs
    rules : Rules

    Returns
    -------
    Finding
    """
    return chaos_everywhere_claim(inputs.diagram("kw_0.32"), "k_w = 0.32 as an amplitude",
                                  rules=rules)
