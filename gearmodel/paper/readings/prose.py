"""The book's words and tables on a search, every number read from a
:class:`gearmodel.paper.readings.result.SearchResult` through :mod:`.report`: the opening
sentences, tables and conclusions of chapter 11, the scorecard's column "under other
readings" (chapter 8) and the model page's paragraph (chapter 0)."""

import math

import numpy as np

from .. import claims, model_readings
from ..claims import robustness
from . import distinguish
from .axes import default_axis_line  # noqa: F401  (the chapter reads it here)
from .report import describe, rank, reproducing, settle
from .result import SEARCHED, SECTIONS, VERDICTS
from .space import SPACE, Range


def lead(res):
    """Returns chapter 11's opening sentences: how many claims the best reading and the
    default reading make hold, the best on section 3.1, and the claims that hold under
    no reading searched.

    Parameters
    ----------
    res : SearchResult

    Returns
    -------
    str
        Three sentences of Markdown.
    """
    full, n = res.held(), len(SEARCHED)
    best = int(rank(res)[0])
    ids31 = SECTIONS["3.1"]
    b31 = int(rank(res, ids31)[0])
    none = [s.id for s in settle(res) if s.reproduced + s.qualitative == 0]
    out = [f"Over the {len(res.readings)} readings of the paper searched, the best makes "
           f"{full[best]} of the {n} searched claims hold, against {full[0]} under the "
           f"book's default reading.",
           f"On section 3.1's {len(ids31)} claims the best reading makes "
           f"{res.held(ids31)[b31]} hold."]
    if none:
        out.append(f"{', '.join(none)} {'holds' if len(none) == 1 else 'hold'} under none "
                   f"of them: there the negative verdict is not an artefact of our readings.")
    else:
        out.append("Every searched claim holds under at least one reading.")
    return " ".join(out)


def search_line(res):
    """Returns the line on the search's size: the readings drawn and how many were judged
    on every searched claim.

    Parameters
    ----------
    res : SearchResult

    Returns
    -------
    str
    """
    return (f"{len(res.readings)} readings: the book's default and {res.meta['n']} drawn "
            f"(seed {res.meta['seed']}); {int((res.held() >= 0).sum())} of them judged on "
            f"all {len(SEARCHED)} searched claims, the others on section 3.1's "
            f"{len(SECTIONS['3.1'])}")


def thresholds_markdown(grid=None):
    """Returns the paragraph on the rules' own thresholds and the combinations they are
    moved over (:data:`gearmodel.paper.claims.robustness.GRID`).

    Parameters
    ----------
    grid : dict of str to tuple, optional
        The values of each threshold (default the robustness study's grid).

    Returns
    -------
    str
        MyST Markdown.
    """
    g = robustness.GRID if grid is None else grid
    sizes = sorted({len(v) for v in g.values()})
    over = (f"over {sizes[0]} values" if len(sizes) == 1 else "over its values")
    b = claims.BOOK
    return (f"The {{ref}}`scorecard's <ch-scorecard>` rules have three numbers of their "
            f"own: the share of an interval that makes a claim \"reproduced\" "
            f"({b.reproduced:g}), the share for \"qualitatively\" ({b.qualitative:g}, and "
            f"{b.qualitative_interval:g} for an interval), and the exponent above which a "
            f"non-periodic orbit is chaos ({b.chaos:g}). Every claim is judged again (on "
            f"the book's diagrams) with each moved {over}, "
            f"{math.prod(len(v) for v in g.values())} combinations in all; a verdict that "
            f"does not move is robust.")


def robust_columns(runs):
    """Returns the header of the robustness table
    (:func:`gearmodel.paper.claims.robustness.table`).

    Parameters
    ----------
    runs : list
        As :func:`gearmodel.paper.claims.robustness.verdicts` returns them.

    Returns
    -------
    tuple of str
    """
    return ("id", "at the book's thresholds", f"over the {len(runs)} combinations", "")


def space_rows():
    """Returns the search space as table rows: name, what is drawn, the book's default and
    why.

    Returns
    -------
    list of tuple of str
    """
    rows = []
    for d in SPACE:
        if isinstance(d, Range):
            drawn = (f"[{d.lo:g}, {d.hi:g}]" + (", log-uniform" if d.log else ", uniform")
                     + (", integer" if d.integer else ""))
            default = f"{d.default:g}"
        else:
            drawn = ", ".join(f"{lev} ({100 * s:g} %)" for lev, s in zip(d.levels, d.shares))
            default = d.default
        rows.append((f"`{d.name}`", drawn, default, model_readings.link_notes(d.why)))
    return rows


def verdict_rows(res, book=None):
    """Returns per searched claim: id, the paper's claim, the book's verdict, the default
    reading's verdict at the search's resolution, and the settled verdict.

    Parameters
    ----------
    res : SearchResult
    book : sequence of gearmodel.paper.claims.Verdict, optional
        The scorecard's verdicts (default None: that column says "-").

    Returns
    -------
    list of tuple of str
    """
    by_id = {v.id: v.verdict for v in (book or ())}
    return [(s.id, claims.CLAIMS[s.id].claim, by_id.get(s.id, "-"), s.default, s.text)
            for s in settle(res)]


def compare_rows(res, picks):
    """Returns per searched claim the verdict of each picked reading, for a side-by-side
    scorecard.

    Parameters
    ----------
    res : SearchResult
    picks : sequence of int
        Reading indices (0 = the default).

    Returns
    -------
    list of tuple of str
        ``(id, verdict of picks[0], verdict of picks[1], ...)``; "not judged" where a
        reading was judged on section 3.1 only.
    """
    out = []
    for cid in SEARCHED:
        col = res.column(cid)
        out.append((cid,) + tuple(VERDICTS.get(int(col[i]), "not judged") for i in picks))
    return out


def compare_columns(picks):
    """Returns the header of :func:`compare_rows`' table.

    Parameters
    ----------
    picks : sequence of int
        Reading indices (0 = the default).

    Returns
    -------
    list of str
        "id", then "default" or "reading i" per pick.
    """
    return ["id"] + [("default" if i == 0 else f"reading {i}") for i in picks]


def picked(res, picks):
    """Returns the picked readings, one line each: "reading i: " and what differs from
    the default (:func:`gearmodel.paper.readings.report.describe`).

    Parameters
    ----------
    res : SearchResult
    picks : sequence of int
        Reading indices (0 = the default).

    Returns
    -------
    str
    """
    return "\n".join(f"reading {i}: {describe(res.readings[i])}" for i in picks)


def agreement(res, recomputed):
    """Returns, per recomputed reading other than the default, whether its recomputed
    verdicts are those of the file, and how many claims hold.

    Parameters
    ----------
    res : SearchResult
    recomputed : sequence of gearmodel.paper.readings.best.Recomputed
        As :func:`gearmodel.paper.readings.best.recompute` returns them.

    Returns
    -------
    str
        One line per reading, each ending in a newline ("" when only the default was
        picked: print it with ``end=""``).
    """
    out = []
    for r in recomputed:
        if r.score is not None:
            same = bool((r.score.codes == res.codes[r.index]).all())
            out.append(f"reading {r.index}: recomputed verdicts "
                       f"{'identical to' if same else 'DIFFER from'} the file; "
                       f"{r.score.held} claims hold\n")
    return "".join(out)


def robust_count(robust_rows):
    """Returns how many verdicts do not depend on the rules' thresholds, in one line.

    Parameters
    ----------
    robust_rows : list
        :func:`gearmodel.paper.robustness.table` rows.

    Returns
    -------
    str
        "robust verdicts: n of m".
    """
    n = sum(r[3] == "robust" for r in robust_rows)
    return f"robust verdicts: {n} of {len(robust_rows)}"


def _divergence_note(res, div):
    """A sentence on the mesh sign of the diverging readings, when it sets them apart, and
    the count of them that keep B1's period-1 regime below 163.3."""
    lit = float(np.mean(res.values("mesh_sign")[div] == "literal"))
    n_b1 = len(reproducing(res, ("B7", "B1")))
    keep = (f" {n_b1} of the {len(div)} keep B1's period-1 regime below 163.3" +
            (", so none of them gives the paper's sequence ending in divergence, only the "
             "divergence." if n_b1 == 0 else "."))
    if lit < 0.9:
        return keep
    return (f" {100 * lit:.0f} % of them take the sign of (11) as printed: the mesh force "
            f"then acts on the pinion and the gear in the same direction, not as an "
            f"action-reaction pair, and such a coupling can feed energy into a damped "
            f"model with bounded forcing until it leaves any bound. The model page keeps "
            f"the corrected sign (Newton's law)." + keep)


def _apart(res, idx):
    """The words on the unknowns that set the readings ``idx`` apart, tested."""
    return distinguish.text(distinguish.tests(res, idx))


def axis_line(res):
    """Returns the sentences on the search's axis rule, with the number of readings of
    each axis source read from the file: under the grid-cell rule those fitted and those
    on its fallback; under the located-fold rule those with a located fold and those
    profiled (judged at their most favourable scale of the band).

    Parameters
    ----------
    res : SearchResult

    Returns
    -------
    str
    """
    from . import axes
    n = len(res.readings)
    counts = dict(res.sources())
    rule = res.meta.get("axis_rule", axes.GRID_CELL)
    fitted, other = axes.SOURCES.get(rule, (rule, ""))
    k_fit, k_other = counts.pop(fitted, 0), counts.pop(other, 0)
    text = (f"Each reading's axis is fitted by the {rule} rule "
            f"({axes.WORDS.get(rule, 'as its file records')}): {k_fit} of the {n} readings "
            f"are judged on such an axis")
    if rule == axes.GRID_CELL:
        fb = res.meta.get("axis_fallback")
        if k_other:
            text += (f", {k_other} have no period-4 grid point and are judged on the "
                     f"fallback omega_ref = {fb:g}, not an axis of their own, so their "
                     f"verdicts on boundaries of the paper's axis rest on it.")
        else:
            text += ", none on a fallback."
    else:
        sc = res.meta.get("axis_scales") or [float("nan")]
        if k_other:
            text += (f", {k_other} have no located period-4 fold and are profiled: judged "
                     f"at their most favourable of the {len(sc)} scales of the band "
                     f"{min(sc):.2f}–{max(sc):.2f} (the most claims reproduced, then "
                     f"qualitatively), which can only favour them; none on a default "
                     f"axis.")
        else:
            text += ", none profiled, none on a default axis."
    if counts:
        text += " Other sources: " + ", ".join(f"{a or 'unrecorded'} {b}"
                                               for a, b in counts.items()) + "."
    return text


def rules_line(res, book=None):
    """Returns the sentences naming the rules the search's file was judged under and, when
    they are not the scorecard's, saying so.

    Parameters
    ----------
    res : SearchResult
    book : Rules, optional
        The scorecard's rules (default :data:`gearmodel.paper.claims.BOOK`).

    Returns
    -------
    str
    """
    book = claims.BOOK if book is None else book
    v = res.rules_version or "unrecorded"
    text = f"The search's file was judged under rules {v}."
    if v != book.version:
        text += (f" The scorecard judges under rules {book.version}, so a verdict here can "
                 f"differ from the scorecard's by the rules as well as by the reading")
        old = claims.V1 if v == claims.V1.version else None
        text += (": " + "; ".join(claims.MENDS[m] for m in old.mends(book)) + "."
                 if old is not None and old.mends(book) else ".")
    return text


def conclusions(res, robust_rows=None):
    """Returns the chapter's conclusions in Markdown, every number from ``res``: the claims
    that hold under no reading, those that hold only away from the default reading (with
    the best reading), the periodic-point bands and the divergence, and (given
    ``robust_rows``) which verdicts depend on the rules' thresholds.

    Parameters
    ----------
    res : SearchResult
    robust_rows : list, optional
        :func:`gearmodel.paper.claims.robustness.table` rows.

    Returns
    -------
    str
    """
    st = {s.id: s for s in settle(res)}
    none = [s for s in st.values() if s.reproduced + s.qualitative == 0]
    gained = [s for s in st.values() if s.reproduced + s.qualitative > 0 and
              s.default not in (claims.R, claims.Q)]
    out = [f"**Searched:** {len(res.readings)} readings (the default and {res.meta['n']} "
           f"drawn); section 3.1's claims judged on all of them, sections 3.2-3.3 on "
           f"{int((res.held() >= 0).sum())}."]
    if none:
        out.append("**Hold under none of the readings searched:** " + "; ".join(
            f"{s.id} ({claims.CLAIMS[s.id].claim}; {s.judged} readings)" for s in none)
            + ". For these the negative verdict is not an artefact of our readings: no "
              "reading in the stated space reproduces them.")
    if gained:
        out.append("**Hold under some reading but not the default reading** (at the "
                   "search's resolution): " + "; ".join(
            f"{s.id} under {s.reproduced + s.qualitative} of {s.judged} (best: reading "
            f"{s.best}, {describe(res.readings[s.best])})" for s in gained) + ".")
    bands = reproducing(res, ("B2", "B4"))
    if bands:
        out.append(f"**The periodic-point bands** (B2's four points and B4's nine points "
                   f"together) hold under {len(bands)} readings; the best is reading "
                   f"{bands[0]} ({describe(res.readings[bands[0]])}); "
                   f"{_apart(res, bands)}.")
    else:
        n4, n9 = len(reproducing(res, ("B2",))), len(reproducing(res, ("B4",)))
        out.append(f"**The periodic-point bands:** no reading gives both B2's four points "
                   f"and B4's nine points (B2 alone holds under {n4} readings, B4 alone "
                   f"under {n9}).")
    b31 = int(rank(res, SECTIONS["3.1"])[0])
    fails = [c for c in SECTIONS["3.1"] if res.column(c)[b31] not in (1, 2)]
    out.append(f"**The whole of section 3.1:** the best reading on its nine claims "
               f"(reading {b31}) has {res.held(SECTIONS['3.1'])[b31]} of them hold"
               + (f"; {', '.join(fails)} do not." if fails else ": all of them."))
    div = reproducing(res, ("B7",))
    if div:
        with_b1, with_b5 = reproducing(res, ("B7", "B1")), reproducing(res, ("B7", "B5"))
        out.append(f"**Divergence** (B7, w > 264.7) holds under {len(div)} readings "
                   f"({len(with_b1)} of which also keep B1's period-1 below 163.3 and "
                   f"{len(with_b5)} B5's chaos in 213-240), "
                   f"{_apart(res, div)}; the best is "
                   f"reading {div[0]} ({describe(res.readings[div[0]])})."
                   + _divergence_note(res, div))
    else:
        out.append("**Divergence** (B7) holds under no reading searched.")
    if robust_rows:
        dep = [r[0] for r in robust_rows if r[3] != "robust"]
        combos = math.prod(len(v) for v in robustness.GRID.values())
        out.append(f"**Thresholds:** {len(robust_rows) - len(dep)} of {len(robust_rows)} "
                   f"scorecard verdicts are the same at all {combos} combinations of the "
                   f"rules' thresholds" + (f"; {', '.join(dep)} depend on them." if dep else "."))
    return "\n\n".join(out)


def scorecard_column(res):
    """Returns the scorecard's column "under other readings": per claim id, the settled
    verdict of the search in a few words.

    Parameters
    ----------
    res : SearchResult

    Returns
    -------
    dict
        Claim id -> text, e.g. "none of 1025 readings", "312 of 1025 (best: reading 17)";
        section 3.4's claims, not searched, say so.
    """
    out = {}
    for s in settle(res):
        n = s.reproduced + s.qualitative
        out[s.id] = (f"holds under none of {s.judged} readings" if n == 0 else
                     f"holds under {n} of {s.judged} readings ({s.reproduced} reproduced; "
                     f"best: reading {s.best})")
    for cid in claims.CLAIMS:
        out.setdefault(cid, "not searched (no reading of the search is about noise)")
    return out


def model_page_note(res):
    """Returns the model page's paragraph on the search: whether any reading reproduces the
    paper's periodic-point bands (B2's 4 and B4's 9 points) or its divergence (B7), under
    which readings, and why the defaults stay.

    Parameters
    ----------
    res : SearchResult

    Returns
    -------
    str
        Markdown, every number from ``res``.
    """
    n = len(res.readings)
    b2, b4 = reproducing(res, ("B2",)), reproducing(res, ("B4",))
    both = reproducing(res, ("B2", "B4"))
    div = reproducing(res, ("B7",))
    parts = [f"**What the search over readings found** ({{ref}}`the search chapter "
             f"<ch-readings>`, {n} readings)."]
    if both:
        n_r = int(np.sum((res.column("B2")[both] == 2) & (res.column("B4")[both] == 2)))
        parts.append(f"The paper's four and nine periodic points (B2 and B4) hold together "
                     f"under {len(both)} readings ({n_r} reproduced, the others "
                     f"qualitatively), the best {describe(res.readings[both[0]])}; "
                     f"{len(reproducing(res, ('B2', 'B4', 'B7')))} of them also diverge "
                     f"above 264.7.")
    else:
        parts.append(f"No reading reproduces the paper's four and nine periodic points "
                     f"together: the four-point band (B2) holds under {len(b2)} readings, "
                     f"the nine-point band (B4) under {len(b4)}.")
    if div:
        lit = float(np.mean(res.values("mesh_sign")[div] == "literal"))
        parts.append(f"The divergence above w = 264.7 (B7) holds under {len(div)} readings; "
                     f"{100 * lit:.0f} % of them take the sign of (11) as printed, and "
                     f"{len(reproducing(res, ('B7', 'B1')))} of them keep the period-1 "
                     f"orbit below 163.3 (B1).")
    else:
        parts.append("No reading reproduces the divergence above w = 264.7 (B7).")
    parts.append("The defaults stay as they are: a reading is changed here only when it is "
                 "the better reading of the paper's text, not the better fit. The printed "
                 f"sign of (11) breaks Newton's third law for the mesh force "
                 f"({model_readings.ref('mesh_sign')}), and "
                 "the other unknowns have no text that picks a value in their ranges.")
    return " ".join(parts)
