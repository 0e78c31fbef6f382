"""The claims of the paper's section 3.1, the baseline (B1-B8): each judge registered
with its explanation (:mod:`gearmodel.paper.claims.registry`). The values they are judged
at, :data:`BASELINE_AT`, are also those of the conclusion's X1."""

import numpy as np

from .. import analysis, scenario
from . import sentences as S
from .explain import (coexist, count_text, exponent_story, intervals, ns_rows, on_text,
                      paper_range, widest)
from .findings import Finding
from .kinds import (count_claim, divergence_claim, exponent_claim, interval_claim, is_label,
                    is_period)
from .registry import claim
from .rules import U

#: the baseline's values: no temperature term, the book's bearing stiffness ratio, the
#: paper's e_v, exact sampling of the section
BASELINE_AT = {"k_w": 0.0, "bearing": 1.1, "e_v": 0.05, "sampling": "exact"}


def _b1(f, v):
    rows, br = f.rows, f.sc.branch
    lo = paper_range(f, br)[0]
    folds = scenario.of_kind(rows, "fold")
    p4 = [r for r in rows if r["k"] > 1 and r["kind"] == "fold"]
    does = (f"a stable period-1 orbit (a fixed point of the mesh-period map) "
            f"{on_text(f, br, lo, 163.3)}")
    if folds:
        hi = folds[1]["paper"] if len(folds) > 1 else folds[0]["paper"] + 1.0
        n = S.stable_passes(br, (folds[0]["paper"] + hi) / 2 / f.ref)
        does += "; " + S.fold_text(folds[0]["paper"], n)
    if p4:
        does += "; " + S.born_text(p4[0]["k"], p4[0]["paper"], 163.3)
    return does, "a unique period-1 attractor below 163.3: no fold below it"


@claim("B1", "3.1", "one periodic point (period-1) for w < 163.3",
       judged_at=BASELINE_AT, explain=_b1, search="3.1")
def claim_b1(inputs, rules):
    """Returns the :class:`Finding` of claim B1 (interval rule; the evidence says what the
    axis is fitted to, that 163.3 then agrees by construction, and where the first
    period-4 grid cell lies on that axis). Without a located period-4 fold the axis has
    no scale and the claim is not checkable.

    Parameters
    ----------
    inputs : Inputs
        Its ``axis_fit`` (:class:`gearmodel.paper.axis.AxisFit`) says what the axis is
        fitted to; inputs without one (the search's readings) fit it to the first
        period-4 grid cell.
    rules : Rules

    Returns
    -------
    Finding
    """
    base, ref = inputs.diagram("baseline"), inputs.ref
    fit = getattr(inputs, "axis_fit", None)
    if fit is not None and not fit.found:
        return Finding(U, f"{fit.text()}; the boundary 163.3 cannot be placed on the "
                          f"model's frequencies", ())
    w4 = analysis.first_period(base.paper_omega, base.regimes, 4)
    b1 = interval_claim(base, base.paper_omega[0], 163.3, is_label("period-1"), "period-1",
                        rules=rules)
    cell = (f"the first period-4 grid cell lies at w = {analysis.w_text(w4)} on that axis"
            if np.isfinite(w4) else
            f"no grid cell is period-4 ({analysis.NONE_FOUND})")
    if fit is not None:
        text = (f"; the axis is fitted to the located {fit.event} at w_h* = "
                f"{fit.w_event:.7f} (omega_ref = {ref:.4f}), so the agreement of 163.3 is by "
                f"construction; {cell}")
    elif np.isfinite(w4):
        text = (f"; the first period-4 orbit is at w = {analysis.w_text(w4)}, used to fit "
                f"omega_ref = {ref:.2f} (agreement of this boundary is by construction)")
    else:
        text = (f"; no period-4 orbit on this grid ({analysis.NONE_FOUND}): omega_ref keeps "
                f"its default {ref:.2f}")
    return Finding(b1[0], b1[1] + text, b1.spans)


def _b2(f, v):
    rows = f.rows
    p4f = [r for r in rows if r["k"] > 1 and r["kind"] == "fold"]
    p4d = [r for r in rows if r["k"] > 1 and r["kind"] == "period-doubling"]
    ns = ns_rows(rows)
    if not p4f:
        return ("no branch of period > 1 is born at a fold of the continuation",
                "a period-4 orbit")
    k = p4f[0]["k"]
    end = p4d[0]["paper"] if p4d else float("nan")
    does = (f"a stable period-{k} branch born at the fold at {p4f[0]['paper']:.1f}"
            + (f", losing stability by a period doubling at {end:.1f}" if p4d else "")
            + f"; it coexists with the stable period-1 orbits; "
            + S.birth_text(p4f[0]["paper"], ns[0]["paper"] if ns else None)
            + f"; on the locking scan {count_text(f, 4)}")
    move = (f"its period doubling moved from {end:.1f} to beyond 186.5 "
            f"({186.5 - end:.1f} later)" if p4d else "no loss of stability before 186.5")
    needs = (f"the period-{k} orbit stable over all of 163.3–186.5: {move}, or a 1:4 "
             f"locking window {186.5 - 163.3:.1f} wide on the torus "
             f"({S.q4_text(f.locking, f.ref)}; {widest(f)})")
    return does, needs


@claim("B2", "3.1", "four periodic points for 163.3 < w < 186.5",
       judged_at=BASELINE_AT, explain=_b2, search="3.1")
def claim_b2(inputs, rules):
    """Returns the :class:`Finding` of claim B2 (interval rule, period-4).

    Parameters
    ----------
    inputs : Inputs
    rules : Rules

    Returns
    -------
    Finding
    """
    return interval_claim(inputs.diagram("baseline"), 163.3, 186.5, is_period(4),
                          "period-4", rules=rules)


def _inside_torus(f, lo, hi, q=None):
    rows, br = f.rows, f.sc.branch
    does = (f"the period-1 branch is stable {on_text(f, br, lo, hi)}: it is unstable "
            + S.torus_text(ns_rows(rows)))
    if q is not None:
        does += f"; for {q} points: {count_text(f, q)}"
    return does


def _b3(f, v):
    return (_inside_torus(f, 186.5, 190.0) + "; "
            + S.rotation_text(f.locking["rho_lo"], f.locking["rho_hi"]),
            "a change of the attractor in 186.5–190")


@claim("B3", "3.1", "the number of periodic points changes for 186.5 < w < 190",
       judged_at=BASELINE_AT, explain=_b3, search="3.1")
def claim_b3(inputs, rules):
    """Returns the :class:`Finding` of claim B3 (the point-count rule on [186.5, 190],
    :func:`gearmodel.paper.claims.kinds.count_claim`).

    Parameters
    ----------
    inputs : Inputs
    rules : Rules

    Returns
    -------
    Finding
    """
    return count_claim(inputs.diagram("baseline"), 186.5, 190, rules=rules)


def _b4(f, v):
    cand = f.locking["counts"].get(9, [])
    where = ""
    if cand:
        c = cand[0]
        where = (f"; the model's {c['p']}/9 = {c['value']:.4f} "
                 + S.window_place_text([(w["lo"] * f.ref, w["hi"] * f.ref)
                                        for w in c["windows"]], 190.0, 213.0)
                 + f", and {widest(f)}")
    return (_inside_torus(f, 190.0, 213.0, 9),
            f"a p/9 locking window covering 190–213 ({213 - 190} wide) on a torus that "
            "survives there" + where)


@claim("B4", "3.1", "nine periodic points for 190 < w < 213",
       judged_at=BASELINE_AT, explain=_b4, search="3.1")
def claim_b4(inputs, rules):
    """Returns the :class:`Finding` of claim B4 (interval rule, period-9).

    Parameters
    ----------
    inputs : Inputs
    rules : Rules

    Returns
    -------
    Finding
    """
    return interval_claim(inputs.diagram("baseline"), 190, 213, is_period(9), "period-9",
                          rules=rules)


def _b5(f, v):
    return (_inside_torus(f, 213.0, 240.0) + f"; {widest(f)}; "
            + S.lock_text(S.lock(f.locking, f.sc.lock_scan, f.ref, 213.0, 240.0)),
            "no stable orbit over 213–240")


@claim("B5", "3.1", "chaos for 213 < w < 240",
       judged_at=BASELINE_AT, explain=_b5, search="3.1")
def claim_b5(inputs, rules):
    """Returns the :class:`Finding` of claim B5 (interval rule, chaos).

    Parameters
    ----------
    inputs : Inputs
    rules : Rules

    Returns
    -------
    Finding
    """
    return interval_claim(inputs.diagram("baseline"), 213, 240, is_label("chaotic"), "chaos",
                          rules=rules)


def _b6(f, v):
    br, rows = f.sc.branch, f.rows
    ns = ns_rows(rows)
    ivs = intervals(f, br, 240.0, 264.7)
    does = (f"the period-1 branch is stable {on_text(f, br, 240.0, 264.7)}: "
            + S.stable_text(ivs, 240.0, 264.7)
            + (", a limit cycle of the flow (one point on the section), not a closed curve "
               "on the section" if ivs else ""))
    near = coexist(f, 240.0, 264.7) if ivs else ""
    does += f"; {near}" if near else ""
    if ns:
        after = [a for a, _ in intervals(f, br, *paper_range(f, br)) if a >= ns[-1]["paper"]]
        does += "; " + S.end_text(ns[-1], after[0] if after else float("nan"))
    return does, (f"the torus (an invariant circle of the section) to persist to 264.7: "
                  f"the last Neimark–Sacker point at 264.7 or beyond instead of "
                  f"{ns[-1]['paper']:.1f}" if ns else "a Neimark–Sacker point")


@claim("B6", "3.1", "limit cycle (quasi-periodic) for 240 < w < 264.7",
       judged_at=BASELINE_AT, explain=_b6, search="3.1")
def claim_b6(inputs, rules):
    """Returns the :class:`Finding` of claim B6 (interval rule). Under
    ``rules.limit_cycle == "both readings"`` the paper's "limit cycle (quasi-periodic)" is
    judged both ways, (i) a period-1 orbit (a limit cycle of the flow) and (ii) a torus
    (quasi-periodic), each a part; the headline is reading (ii), the paper's own gloss.
    Under "torus" only reading (ii).

    Parameters
    ----------
    inputs : Inputs
    rules : Rules

    Returns
    -------
    Finding
    """
    base = inputs.diagram("baseline")
    torus = interval_claim(base, 240, 264.7, is_label("quasi-periodic"), "quasi-periodic",
                           rules=rules)
    if rules.limit_cycle == "torus":
        return torus
    cycle = interval_claim(base, 240, 264.7, is_label("period-1"), "period-1", rules=rules)
    return Finding(torus[0], f"reading (ii), a torus (the paper's gloss, the headline): "
                             f"{torus[1]}; reading (i), a period-1 orbit: {cycle[1]} "
                             f"({cycle[0]})", torus.spans,
                   [("(ii) torus, quasi-periodic (headline)", torus[0], torus[1]),
                    ("(i) period-1 orbit, a limit cycle of the flow", cycle[0], cycle[1])])


def _b7(f, v):
    br = f.sc.branch
    sp = S.span(br, f.ref, 264.7)
    runs = S.runs_text(S.runs(*f.runs["baseline"][:2], 264.7)) if "baseline" in f.runs \
        else ""
    near = coexist(f, 264.7, sp.hi)
    return (f"the period-1 branch is stable {on_text(f, br, 264.7, sp.hi)}"
            + (f"; {near}" if near else "") + (f"; {runs}" if runs else ""),
            "an unbounded solution: in this damped model, with bounded forcing and "
            "restoring forces that grow with the deformation outside the clearances, "
            "that needs a multiplier leaving the unit circle with no bounded attractor to "
            "take over (a parametric instability of the full-contact system); "
            + S.boundedness_text(sp))


@claim("B7", "3.1", "divergence for w > 264.7",
       judged_at=BASELINE_AT, explain=_b7, search="3.1")
def claim_b7(inputs, rules):
    """Returns the :class:`Finding` of claim B7 (divergence rule above 264.7).

    Parameters
    ----------
    inputs : Inputs
    rules : Rules

    Returns
    -------
    Finding
    """
    return divergence_claim(inputs.diagram("baseline"), 264.7, rules=rules)


def _b8(f, v):
    return exponent_story(f, f.sc.branch, f.rows, 213.0)


@claim("B8", "3.1", "max LE <= ~0 for w < 213, > 0 above",
       judged_at=BASELINE_AT, explain=_b8, search="3.1")
def claim_b8(inputs, rules):
    """Returns the :class:`Finding` of claim B8 (exponent rule, boundary 213).

    Parameters
    ----------
    inputs : Inputs
    rules : Rules

    Returns
    -------
    Finding
    """
    return exponent_claim(inputs.diagram("baseline"), 213, rules=rules)
