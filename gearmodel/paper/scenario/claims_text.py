"""Chapter 10's conclusions from its facts (:class:`~.chapter_facts.ChapterFacts`): the
opening sentences (:func:`lead`) and the section "What this means for the paper's
claims" (:func:`claims_text`), each sentence emitted only when its fact holds; the
captions, tables and summaries are in :mod:`.text`."""

import numpy as np

from .chapter_facts import B2_HI, B2_LO, B4_HI, B4_LO, B7_FROM, chapter_facts
from .text import FIG_BRANCH, SEC_LOCKING, _numref


def _regain_text(f):
    """The clause on the second Neimark–Sacker point: how the branch regains stability
    there (:class:`~.chapter_facts.Regain`), or that it does not."""
    g = f.regain
    if g is None:
        return (f"meets a second one at {f.ns[-1]:.1f}, but is not stable again on the "
                f"computed range")
    if g.smooth:
        out = f"regains it at a second one at {g.ns:.1f}"
        if g.grazing is not None and g.refined and not g.grazing_changes:
            out += (f" (the branch continued again there in small steps is stable from "
                    f"{g.at:.1f} on; the grazing at {g.grazing:.1f}, which the coarse "
                    f"step to its first stable point {g.coarse_at:.1f} also holds, changes "
                    f"no stability)")
        elif g.grazing is not None:
            out += (f" (the step to the branch's first stable point, {g.coarse_at:.1f}, "
                    f"also holds a grazing at {g.grazing:.1f})")
        return out
    out = f"meets a second one at {g.ns:.1f}, but is stable again only from {g.at:.1f}"
    if g.grazing is not None and g.grazing_changes:
        out += (f", at the grazing at {g.grazing:.1f}: a grazing makes the map "
                f"non-smooth, so a multiplier can jump inside the unit circle there "
                f"without a smooth bifurcation")
    return out


def truncated_text(c, what="The continuation of the period-1 branch"):
    """Returns the sentence saying a continuation stopped short
    (:class:`~.chapter_facts.Continued`), or "" when it reached its end.

    Parameters
    ----------
    c : Continued
    what : str
        The subject of the sentence.

    Returns
    -------
    str
    """
    if c.complete:
        return ""
    return (f"{what} stopped at $\\omega$ = {c.hi:.1f} (status “{c.status}”): the "
            f"branch, and every interval quoted from it, ends there.")


def lead(f):
    """Returns the chapter's opening sentences, from the chapter's facts: the folds and
    their hysteresis, the Neimark-Sacker points and the torus between them, the
    period-q attractor the basins find, and a truncated continuation.

    Parameters
    ----------
    f : ChapterFacts
        From :func:`~.chapter_facts.chapter_facts`.

    Returns
    -------
    str
        Two to four sentences of MyST Markdown, the frequencies on the paper's axis.
    """
    folds, ns = f.folds, f.ns
    if len(folds) >= 2:
        out = [f"The period-1 orbit folds at $\\omega$ = {folds[0]:.1f} and {folds[-1]:.1f}: "
               f"between the folds two period-1 orbits coexist, with hysteresis."]
    else:
        out = [f"The period-1 orbit has {len(folds) or 'no'} fold{'' if len(folds) == 1 else 's'} "
               f"on the range, so no two period-1 orbits coexist between folds."]
    if len(ns) >= 2:
        out.append(f"It loses its stability at a Neimark–Sacker point at $\\omega$ = "
                   f"{ns[0]:.1f}, where a torus is born, and {_regain_text(f)}.")
    elif ns:
        out.append(f"It loses its stability at a Neimark–Sacker point at $\\omega$ = "
                   f"{ns[0]:.1f}, where a torus is born.")
    else:
        out.append("It meets no Neimark–Sacker point: no torus is born on the range.")
    if f.four_fold is not None:
        out.append(f"The basins find an attractor of period {f.four_k} of its own, born "
                   f"at a fold at $\\omega$ = {f.four_fold:.1f}.")
    trunc = truncated_text(f.branch)
    return " ".join(out + ([trunc] if trunc else []))


def resonance_text(turns):
    """Returns the clause on the first Neimark–Sacker angle's distance from the strong
    1:4 resonance (angle 1/4), "" without an angle.

    Parameters
    ----------
    turns : None or float
        The angle in turns per mesh period.

    Returns
    -------
    str
    """
    if turns is None:
        return ""
    d = turns - 0.25
    side = "above" if d > 0 else "below" if d < 0 else "at"
    return (f"its angle, {turns:.4f} turns per mesh period, lies {abs(d):.4f} {side} the "
            f"strong 1:4 resonance (1/4 turn)")


def b2_text(f):
    """Returns the B2 bullet of :func:`claims_markdown` from the facts: the period-4
    orbit's birth and doubling, where the paper's band starts, whether a torus exists
    there, and only once the locking scan is read, whether the band can be a 1:4
    locking on the torus.

    Parameters
    ----------
    f : ChapterFacts

    Returns
    -------
    str
    """
    head = f"* **B2 (“four periodic points” for {B2_LO} < $\\omega$ < {B2_HI}).** "
    if f.four_fold is None:
        return head + ("The basins find no attractor of period > 1, so no period-q branch "
                       "is continued here.")
    hi = f.four_pd if f.four_pd is not None else np.inf
    out = [f"The model's period-{f.four_k} orbit is an attractor of its own: it is born at "
           f"a fold at $\\omega$ = {f.four_fold:.1f}"
           + (f" and loses its stability by a period doubling at $\\omega$ = {f.four_pd:.1f}"
              if f.four_pd is not None else "") + "."]
    # the axis may be fitted to this fold: equal to the printed digit is "at" the fold
    where = ("is that fold (to the printed digit)" if abs(f.four_fold - B2_LO) < 0.05 else
             "lies " + ("inside" if f.four_fold <= B2_LO <= hi else "outside") +
             " that interval")
    out.append(f"The paper's {B2_LO} {where}"
               + (f", and the band runs on to {B2_HI}, {B2_HI - f.four_pd:.1f} past the "
                  f"period doubling" if f.four_pd is not None and f.four_pd < B2_HI else "")
               + ".")
    if f.ns:
        out.append(f"The torus is born at the Neimark–Sacker point at {f.ns[0]:.1f}"
                   + (f", above {B2_LO}: the two period-1 orbits the period-{f.four_k} "
                      f"orbit coexists with there are still stable" if f.torus_after_b2 else
                      f", below {B2_LO}") + "; " + resonance_text(f.turns) + ".")
    else:
        out.append("No Neimark–Sacker point: there is no torus to lock on.")
    if not f.ns:
        pass
    elif not f.lock_read:
        out.append("The locking scan was not run, so whether the torus locks at 1:4 is "
                   "not settled.")
    elif f.quarter_windows is None:
        out.append("No 1/4 lies between the Neimark–Sacker angles, so the torus cannot "
                   f"lock at 1:4 (section “{{ref}}`{SEC_LOCKING}`”).")
    elif f.quarter_windows:
        out.append(f"The locking scan finds 1/4 locked at {f.quarter_windows} window(s) on "
                   f"the torus (section “{{ref}}`{SEC_LOCKING}`”): part of a 4-point band "
                   f"past {f.ns[0]:.1f} can be a 1:4 locking.")
    else:
        out.append(f"The locking scan on the torus finds no 1:4 window (closest "
                   f"|rho - 1/4| = {f.quarter_closest:.1e}; section "
                   f"“{{ref}}`{SEC_LOCKING}`”).")
    if f.ns and f.torus_after_b2 and f.lock_read and not f.quarter_windows:
        out.append(f"So the period-4 band is not a 1:4 locking on a torus: it is the "
                   f"period-{f.four_k} orbit.")
    return head + " ".join(out)


def claims_text(f, omega_basins):
    """Returns the Markdown section "What this means for the paper's claims" from the
    chapter's facts: hysteresis, the torus, and claims B2, B4 and B7, each sentence only
    when its fact holds.

    Parameters
    ----------
    f : ChapterFacts
        From :func:`~.chapter_facts.chapter_facts`.
    omega_basins : float
        The w_h* of the basin picture.

    Returns
    -------
    str
    """
    last = f.stable[-1] if f.stable else (np.nan, np.nan)
    trunc = truncated_text(f.branch)
    lines = []
    if len(f.folds) >= 2:
        lines.append(
            f"* **Hysteresis.** The period-1 branch folds at $\\omega$ = {f.folds[0]:.1f} "
            f"and {f.folds[-1]:.1f}: between them a full-contact orbit and an orbit "
            f"that loses mesh contact coexist"
            + (f" (the full-contact orbit grazes the mesh clearance at {f.graze:.1f})"
               if f.graze is not None else "")
            + f"; the up and down sweeps of panel (b) of {_numref(FIG_BRANCH)} end more "
            f"than 0.01 apart in $x_{{10}}$ at {f.apart} of their {f.between} frequencies "
            f"there.")
    if f.ns:
        lines.append(
            f"* **Torus.** The contact-loss orbit loses stability at a Neimark–Sacker point "
            f"at $\\omega$ = {f.ns[0]:.1f} (angle {f.turns:.4f} turns per mesh period)"
            + (f" and {_regain_text(f)}" if len(f.ns) >= 2 else "")
            + f"; the last interval on which the branch is stable is "
            f"{last[0]:.1f}–{last[1]:.1f}." + (f" {trunc}" if trunc else ""))
    lines.append(b2_text(f))
    lines.append(
        f"* **B4 (“nine periodic points” for {B4_LO:g} < $\\omega$ < {B4_HI:g}).** In that "
        "band the regimes read from the section points are: " + "; ".join(
            f"{name} " + (", ".join(f"{k} {v}" for k, v in sorted(c.items())) or "no frequency")
            for name, c in f.b4.items())
        + (f". No stable period-1 orbit exists between the Neimark–Sacker points "
           f"({f.ns[0]:.1f}–{f.ns[-1]:.1f}), which contain the band."
           if f.b4_inside_torus else "."))
    lines.append(
        f"* **B7 (divergence for $\\omega$ > {B7_FROM}).** The period-1 branch is stable "
        f"from {last[0]:.1f} to {last[1]:.1f}, and {f.div} of the {f.n_runs} runs of "
        f"{_numref(FIG_BRANCH)} diverge"
        + (": the model has a stable, bounded orbit where the paper reports divergence."
           if f.b7_stable else ".")
        + (f" {trunc}" if trunc and abs(last[1] - f.branch.hi) < 1e-9 else ""))
    return "## What this means for the paper's claims\n\n" + "\n".join(lines)


def claims_markdown(sc, rows, bif, omega_ref, omega_basins):
    """Returns :func:`claims_text` of the scenario's facts
    (:func:`~.chapter_facts.chapter_facts`).

    Parameters
    ----------
    sc : Scenario
        From :func:`compute`.
    rows : list of dict
        Its transitions (:func:`transitions`).
    bif : gearmodel.api.Bifurcation
        The brute-force diagram of the same model (the paper's figure 6a).
    omega_ref : float
        The paper's axis scale, w = omega_ref * w_h*.
    omega_basins : float
        The w_h* of the basin picture.

    Returns
    -------
    str
    """
    return claims_text(chapter_facts(sc, rows, bif, omega_ref), omega_basins)
