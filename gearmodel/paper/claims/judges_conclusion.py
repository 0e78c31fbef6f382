"""The claim of the paper's conclusion, section 4 (X1, the safe operating limit),
registered with its explanation (:mod:`gearmodel.paper.claims.registry`); judged on the
baseline, so searched with section 3.1."""

import numpy as np

from .. import analysis, scenario
from .explain import ns_rows
from .findings import Finding
from .judges_baseline import BASELINE_AT
from .registry import claim
from .rules import N, Q, R


def _x1(f, v):
    folds = scenario.of_kind(f.rows, "fold")
    ns = ns_rows(f.rows)
    does = "in bifurcation terms the safe limits are "
    parts = []
    if folds:
        parts.append(f"a unique stable period-1 orbit below the first fold at "
                     f"{folds[0]['paper']:.1f}")
    if ns:
        parts.append(f"a stable period-1 orbit (with hysteresis) up to the first "
                     f"Neimark–Sacker point at {ns[0]['paper']:.1f}")
    does += "; ".join(parts) or "none found"
    if len(ns) >= 2:
        inside = ns[0]["paper"] <= 213.0 <= ns[-1]["paper"]
        does += (f"; the paper's 213 lies {'in' if inside else 'outside'} the torus and "
                 f"chaos interval {ns[0]['paper']:.1f}–{ns[-1]['paper']:.1f}")
    return does, "a first loss of stability at 213"


@claim("X1", "4", "safe operating limit w < 213 (the text's unit conversions disagree)",
       judged_at=BASELINE_AT, explain=_x1, search="3.1")
def claim_x1(inputs, rules):
    """Returns the :class:`Finding` of claim X1: the onset of sustained chaos within 5% of
    w = 213 reproduced (``rules.limit_reproduced``), within 15% qualitatively
    (``rules.limit_qualitative``), otherwise not.

    Parameters
    ----------
    inputs : Inputs
    rules : Rules

    Returns
    -------
    Finding
    """
    base = inputs.diagram("baseline")
    c0p = analysis.chaos_onset(base.paper_omega, base.regimes)
    rel = abs(c0p - 213) / 213
    v = R if rel < rules.limit_reproduced else (Q if rel < rules.limit_qualitative else N)
    first = analysis.chaotic_band(base.paper_omega, base.regimes)[0]
    return Finding(v, f"onset of sustained chaos at w = {analysis.w_text(c0p)} ("
                   + (f"{100 * rel:.0f}% from 213" if np.isfinite(rel) else
                      "no onset to compare")
                   + f"; first chaotic point {analysis.w_text(first)}); the conversions "
                   "25561.25 r/s, 302.5 r/s, 1.815e3 r/min are not checkable")
