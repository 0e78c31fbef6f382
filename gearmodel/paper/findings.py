"""The book's findings on one page (the root page's summary): what the paper claims, which
claims hold and which do not, with what the model does instead, grouped by the paper's
sections, and the claims that no reading of the paper searched makes hold.

Everything is read from the scorecard's facts: the verdicts
(:func:`gearmodel.paper.claims.evaluate`), their explanations
(:func:`gearmodel.paper.claims.explain.explain`) and the search's settled verdicts
(:func:`gearmodel.paper.readings.settle`); no verdict and no count is typed, and a
sentence is written only when its fact holds.
"""

import re

from .claims.rules import N, Q, R, U

#: the paper's sections, in its order: (title, the chapters that judge its claims)
SECTIONS = {
    "3.1": ("the baseline system", ("01_baseline",)),
    "3.2": ("the thermal change of the backlash", ("02_temperature",)),
    "3.3": ("tooth friction, Coulomb and smoothed", ("03_coulomb", "04_smoothed")),
    "3.4": ("random perturbations", ("05_perturbation",)),
    "4": ("the conclusion's safe operating limit", ("01_baseline",)),
}
#: the scorecard's numbered table and picture (labels of chapter 08_scorecard)
TABLE, FIGURE = "tab-scorecard", "fig-scorecard"


def clause(text, stops=";"):
    """Returns the first clause of ``text``: up to the first of ``stops`` outside
    parentheses, without a final full stop.

    Parameters
    ----------
    text : str
    stops : str, optional
        The characters that end a clause (default ";").

    Returns
    -------
    str
        Stripped; the whole text when no stop lies outside parentheses.
    """
    depth = 0
    for i, ch in enumerate(text):
        depth += (ch == "(") - (ch == ")")
        if depth == 0 and ch in stops:
            return text[:i].strip()
    return text.strip().removesuffix(".")


def unbracketed(text):
    """Returns ``text`` without its parenthesised asides in words (and the space before
    each); a bracket of numbers and symbols only, as in "(1 - 0.26) f_m", stays.

    Parameters
    ----------
    text : str

    Returns
    -------
    str
    """
    out, start, depth = [], 0, 0
    for i, ch in enumerate(text):
        if ch == "(":
            if depth == 0:
                start = i
            depth += 1
        elif ch == ")" and depth:
            depth -= 1
            if depth == 0:
                aside = text[start:i + 1]
                out.append("" if re.search(r"[A-Za-z]{3}", aside) else aside)
        elif depth == 0:
            out.append(ch)
    if depth:                          # an unclosed bracket is kept as written
        out.append(text[start:])
    text = " ".join("".join(out).split())
    for mark in ",;:.":
        text = text.replace(" " + mark, mark)
    return text


def _lower(text):
    # a sentence's start inside another sentence; the names "Coulomb", "Neimark" stay
    return text if text.startswith(("Coulomb", "Neimark")) else text[:1].lower() + text[1:]


def ids_text(ids):
    """Returns "B1", "B1 and B3" or "B1, B3 and B5".

    Parameters
    ----------
    ids : sequence of str

    Returns
    -------
    str
    """
    ids = list(ids)
    return ids[0] if len(ids) == 1 else ", ".join(ids[:-1]) + " and " + ids[-1]


def count_text(n, one, many):
    """Returns "1 claim" / "3 claims" style counts.

    Parameters
    ----------
    n : int
    one, many : str
        The noun, singular and plural.

    Returns
    -------
    str
    """
    return f"{n} {one if n == 1 else many}"


def opening(verdicts):
    """Returns the summary's first paragraph: how many claims, how many of each verdict.

    Parameters
    ----------
    verdicts : sequence of Verdict

    Returns
    -------
    str
    """
    n = {v: sum(x.verdict == v for x in verdicts) for v in (R, Q, N, U)}
    parts = [f"{n[R]} reproduced", f"{n[Q]} reproduced qualitatively",
             f"{n[N]} not reproduced"] + ([f"{n[U]} not checkable"] if n[U] else [])
    return (f"The paper {{cite}}`zhang2021braiding` makes "
            f"{count_text(len(verdicts), 'claim', 'claims')} about its model's dynamics. "
            f"Each is judged by a fixed rule of its kind against what the model computes "
            f"({{doc}}`08_scorecard`, {{numref}}`{TABLE}`): "
            + ", ".join(parts[:-1]) + " and " + parts[-1] + ".")


def section_text(section, verdicts, explanations):
    """Returns the findings on one section of the paper: its claims that hold, those that
    do not, each with what the model does there and what the claim would need.

    Parameters
    ----------
    section : str
        A key of :data:`SECTIONS`.
    verdicts : sequence of Verdict
        Those of the section (others are ignored).
    explanations : dict
        Claim id -> :class:`gearmodel.paper.claims.explain.Explanation`.

    Returns
    -------
    str
        "" when the section has no verdict.
    """
    vs = [v for v in verdicts if v.section == section]
    if not vs:
        return ""
    title, docs = SECTIONS.get(section, (f"section {section}", ()))
    where = " and ".join(f"{{doc}}`{d}`" for d in docs)
    head = f"**Section {section}, {title}**" + (f" ({where})" if where else "")
    held = [v for v in vs if v.verdict in (R, Q)]
    failed = [v for v in vs if v.verdict == N]
    unchecked = [v for v in vs if v.verdict == U]
    lines = [f"{head}: {count_text(len(vs), 'claim', 'claims')}."]
    if held:
        rep = [v.id for v in held if v.verdict == R]
        qual = [v.id for v in held if v.verdict == Q]
        kinds = ([f"{ids_text(rep)} (reproduced)"] if rep else []) + \
            ([f"{ids_text(qual)} (reproduced qualitatively)"] if qual else [])
        lines[0] += (f" Holding: {', '.join(kinds)}; the paper's words: "
                     + "; ".join(f"{v.id} “{v.claim}”" for v in held) + ".")
    if unchecked:
        lines[0] += f" Not checkable: {ids_text([v.id for v in unchecked])}."
    if failed:
        lines[0] += (f" Not holding: {ids_text([v.id for v in failed])}"
                     + (", every claim of the section" if len(failed) == len(vs) else "")
                     + ". Why:")
        for v in failed:
            e = explanations.get(v.id)
            line = f"- **{v.id}**, “{v.claim}”"
            if e is not None:
                line += f": in the model, {_lower(unbracketed(clause(e.does)))}"
                if e.needs:
                    line += (f"; the claim would need "
                             f"{_lower(unbracketed(clause(e.needs, ':;')))}")
            lines.append(line + ".")
    return "\n".join(lines)


def search_text(verdicts, settled):
    """Returns the paragraph on the search over the paper's readings: the claims that hold
    under none of the readings searched, and the claims not reproduced under the book's
    readings that some other reading makes hold.

    Parameters
    ----------
    verdicts : sequence of Verdict
    settled : sequence of gearmodel.paper.readings.Settled
        :func:`gearmodel.paper.readings.settle` of the search.

    Returns
    -------
    str
        "" for an empty search.
    """
    if not settled:
        return ""
    book = {v.id: v.verdict for v in verdicts}
    none = [s for s in settled if s.reproduced + s.qualitative == 0]
    rescued = [s for s in settled if s.reproduced + s.qualitative > 0 and book.get(s.id) == N]
    most = max(s.judged for s in settled)
    size = (f"{most}" if all(s.judged == most for s in settled) else f"up to {most}")
    out = [f"The paper leaves gaps and typos that the book reads one way "
           f"({{doc}}`00_model`); {{doc}}`11_readings` judges "
           f"{count_text(len(settled), 'claim', 'claims')} again under {size} "
           f"readings of them."]
    if none:
        out.append(f"No reading searched makes {ids_text([s.id for s in none])} hold: "
                   + ("this is" if len(none) == 1 else "these are")
                   + " what no reading of the paper reproduces.")
    else:
        out.append("Every claim searched holds under some reading.")
    if rescued:
        out.append(f"{ids_text([s.id for s in rescued])}, not reproduced under the "
                   f"book's readings, "
                   + ("holds" if len(rescued) == 1 else "hold")
                   + " under some of the others.")
    return " ".join(out)


def summary(verdicts, explanations, settled):
    """Returns the root page's findings, Markdown (MyST) for ``{glue:md}``.

    Parameters
    ----------
    verdicts : sequence of gearmodel.paper.claims.Verdict
        From :func:`gearmodel.paper.claims.evaluate`.
    explanations : sequence of gearmodel.paper.claims.explain.Explanation
        From :func:`gearmodel.paper.claims.explain.explain`, one per verdict.
    settled : sequence of gearmodel.paper.readings.Settled
        From :func:`gearmodel.paper.readings.settle` of the committed search.

    Returns
    -------
    str
        The opening paragraph, one paragraph per section of the paper (in
        :data:`SECTIONS` order, then any other section in the verdicts' order), the
        mechanism behind the claims that fail ({doc}`10_scenario`) and the search's
        paragraph.
    """
    ex = {e.id: e for e in explanations}
    order = list(SECTIONS) + [s for s in dict.fromkeys(v.section for v in verdicts)
                              if s not in SECTIONS]
    parts = [opening(verdicts)]
    parts += [t for t in (section_text(s, verdicts, ex) for s in order) if t]
    if any(v.verdict == N for v in verdicts):
        parts.append(f"What the model does instead, wherever a claim fails, is read from "
                     f"its bifurcation scenario ({{doc}}`10_scenario`): its branches of "
                     f"periodic orbits, their folds, period doublings and Neimark–Sacker "
                     f"points, and the locking of the torus; {{numref}}`{FIGURE}` shows "
                     f"every claim's interval against the model's regimes.")
    search = search_text(verdicts, settled)
    if search:
        parts.append(search)
    return "\n\n".join(parts) + "\n"
