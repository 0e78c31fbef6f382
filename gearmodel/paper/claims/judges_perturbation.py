"""The claims of the paper's section 3.4, the perturbations (R1-R3): each judge
registered with its explanation (:mod:`gearmodel.paper.claims.registry`)."""

import numpy as np

from .. import perturbation as perturbation_study
from .. import scenario
from .explain import max_mu_at, ns_rows
from .findings import Finding
from .registry import claim
from .rules import FIRST_BAND_QUALITATIVE, FIRST_BAND_REPRODUCED, N, Q, R

#: the perturbations' seed (the book's)
SEED_AT = {"seed": 20240611}
#: with the two noise levels of R3 (the paper's)
NOISE_AT = {"seed": 20240611, "sigma_F_small": 0.01, "sigma_F_large": 0.12}


def _r1(f, v):
    parts = []
    for w in perturbation_study.SECTION_OMEGAS:
        mu, st = max_mu_at(f.sc.branch, w / f.ref)
        if st is None:
            continue
        parts.append(f"{w:g}: {'stable' if st else 'unstable'} period-1 orbit, "
                     f"|mu| = {mu:.3f}")
    return ("the small perturbations act near these orbits of the period-1 branch "
            "(largest multiplier per mesh period): " + "; ".join(parts)
            + "; a stable orbit damps them by |mu| per mesh period",
            "the attractors to change under perturbations of this size")


@claim("R1", "3.4", "small perturbations leave the dynamics qualitatively as in figs 7-12",
       judged_at=SEED_AT, explain=_r1, search=None)
def claim_r1(inputs, rules):
    """Returns the :class:`Finding` of claim R1: the largest spread of the perturbed
    section, relative to the attractor, below ``rules.spread_reproduced`` reproduced, below
    ``rules.spread_qualitative`` qualitatively.

    Parameters
    ----------
    inputs : Inputs
    rules : Rules

    Returns
    -------
    Finding
    """
    r1 = inputs.compare_sections()
    worst = max(r1, key=lambda x: x["shift"])
    v = R if worst["shift"] < rules.spread_reproduced else (
        Q if worst["shift"] < rules.spread_qualitative else N)
    return Finding(v, "; ".join(f"w = {x['w_paper']:.0f}: {x['regime']} -> spread "
                             f"{x['shift']:.3f} of the attractor size" for x in r1))


def _r2(f, v):
    w = perturbation_study.SPECTRUM_OMEGA
    ns = ns_rows(f.rows)
    fm = w / f.ref / (2 * np.pi)
    if not ns:
        return f"at {w:g} the mesh frequency is {fm:.3f} per unit time", ""
    turns = scenario.ns_turns(f.rows)
    return (f"at {w:g} the period-1 orbit is {abs(w - ns[0]['paper']):.1f} from its "
            f"Neimark–Sacker point ({ns[0]['paper']:.1f}, angle {turns:.4f} turns per mesh "
            f"period): beside the mesh frequency f_m = {fm:.3f} per unit time and its "
            f"harmonics, the torus adds (1 - {turns:.4f}) f_m = {(1 - turns) * fm:.3f} and "
            f"{turns:.4f} f_m = {turns * fm:.3f}",
            "the same spectral lines in both runs")


@claim("R2", "3.4", "spectra of x10 with and without perturbation have the same trend; "
       "more fluctuation with perturbation",
       judged_at=SEED_AT, explain=_r2, search=None)
def claim_r2(inputs, rules):
    """Returns the :class:`Finding` of claim R2, judged in its two halves, "same trend"
    (the top peaks agree) and "more fluctuation" (the perturbed log-PSD fluctuates more),
    each reproduced or not (the parts). Under ``rules.halves == "both halves"`` the claim
    is their conjunction: reproduced if both are, otherwise not reproduced; under "either
    half", reproduced if both, qualitatively if one.

    Parameters
    ----------
    inputs : Inputs
    rules : Rules

    Returns
    -------
    Finding
    """
    sp = inputs.spectra()
    same = bool(sp["same_peaks"])
    more = bool(sp["fluct_perturbed"] > sp["fluct_clean"])
    trend = f"top peaks {sp['peaks_clean']} vs {sp['peaks_perturbed']} (1/time)"
    fluct = f"fluctuation of log-PSD {sp['fluct_clean']:.2f} vs {sp['fluct_perturbed']:.2f}"
    if rules.halves == "both halves":
        v = R if same and more else N
    else:
        v = R if same and more else (Q if same or more else N)
    return Finding(v, f"{trend}; {fluct}", (),
                   [("same trend", R if same else N, trend + (" (the same)" if same else
                                                              " (different)")),
                    ("more fluctuation", R if more else N,
                     fluct + (" (more with perturbation)" if more else
                              " (not more with perturbation)"))])


def _r3(f, v):
    br = f.sc.branch
    near = np.abs(np.max(np.abs(br.multipliers_per_mesh_period), axis=1) - 1.0) < 0.01
    w = br.values * f.ref
    span = (f"between {w[near].min():.1f} and {w[near].max():.1f}" if near.any()
            else "nowhere")
    folds = scenario.of_kind(f.rows, "fold")
    return ("the structure that the noise hides is the period-1 branch with its folds ("
            + ", ".join(f"{r['paper']:.1f}" for r in folds) + ") and its torus; the "
            f"largest multiplier per mesh period is within 1% of the unit circle at "
            f"{100 * near.mean():.0f}% of the branch's points ({span})"
            + (", where a perturbation decays slowly and can cross to the coexisting orbit"
               if near.any() else ""),
            "a noise band as wide as the structure")


@claim("R3", "3.4", "delta_F* ~ N(0, 0.12^2): the bifurcation structure disappears",
       judged_at=NOISE_AT, explain=_r3, search=None)
def claim_r3(inputs, rules):
    """Returns the :class:`Finding` of claim R3 (the structure rule of
    :data:`gearmodel.paper.claims.RULES`).

    Parameters
    ----------
    inputs : Inputs
    rules : Rules

    Returns
    -------
    Finding
    """
    sd_lo, sd_hi = inputs.structure("sigmaF_0.01"), inputs.structure("sigmaF_0.12")
    lo, hi = 4 * sd_lo, 4 * sd_hi
    v = R if hi >= rules.band_reproduced else (Q if hi >= rules.band_qualitative else N)
    ev = (f"width of the 95% noise band (4 sd of x10 at the section, where "
          f"the clean diagram is period-1) / size of the clean diagram: {lo:.2f} "
          f"(sd 0.01), {hi:.2f} (sd 0.12)")
    # the rule as first stated, before figure 48 was seen: both verdicts are shown
    first = R if sd_hi >= FIRST_BAND_REPRODUCED else (
        Q if sd_hi >= FIRST_BAND_QUALITATIVE else N)
    ev_first = (f"noise sd / structure size {sd_hi:.2f} (sd 0.12): >= "
                f"{FIRST_BAND_REPRODUCED:g} reproduced, >= {FIRST_BAND_QUALITATIVE:g} "
                "qualitatively")
    return Finding(v, ev, (), [("as restated after figure 48 was seen (headline)", v, ev),
                               ("as first stated, before figure 48", first, ev_first)])
