"""Chapter 7's table of the judged quantities under the numerical settings, from the
committed stability study: the first and last chaotic frequency and the end of the
period-1 range of the baseline (on the paper's axis), and each claim's share (the first
fraction its evidence states: the one its rule judges), under the book's settings, h/2,
the split step and 2x transient; and the sentence saying which quantities move by more
than one grid step.
"""

import numpy as np

from . import result

#: the settings of the table, each with the one it is compared against
COMPARED = (("h/2", "book"), ("split step", "book"), ("transient 2x", "book"))
#: the columns of the table, in order
COLUMNS = ("book", "h/2", "split step", "transient 2x")


def _fmt(x, share=False):
    if not np.isfinite(x):
        return "–"
    return f"{x:.2f}" if share else f"{x:.1f}"


def grid_step(study, name):
    """Returns one grid step of variant ``name`` on the paper's axis.

    Parameters
    ----------
    study : gearmodel.paper.stability.result.Study
    name : str
        A variant of the study.

    Returns
    -------
    float
        The book's step in w_h* times the variant's thinning over its refinement, times
        its omega_ref.
    """
    v = study.meta["variants"][study.row(name)]
    return study.meta["grid_step"] * v["every"] / v["grid"] * float(
        study.omega_ref[study.row(name)])


def moves(study, compared=COMPARED):
    """Returns the quantities that move by more than one grid step: a list of
    ``(setting, quantity, value, reference value)``, one per quantity of each setting of
    ``compared`` that differs from its reference by more than the coarser grid's step (a
    quantity found under one and not the other counts as moved).

    Parameters
    ----------
    study : gearmodel.paper.stability.result.Study
    compared : sequence of (str, str)
        (setting, reference) pairs of variants of the study.

    Returns
    -------
    list of tuple
    """
    out = []
    for name, ref in compared:
        tol = max(grid_step(study, name), grid_step(study, ref))
        for q, a, b in zip(study.meta["quantities"], study.quantities[study.row(name)],
                           study.quantities[study.row(ref)]):
            if np.isfinite(a) != np.isfinite(b) or (np.isfinite(a) and abs(a - b) > tol):
                out.append((name, q, float(a), float(b)))
    return out


def moves_text(moved, compared=COMPARED):
    """Returns the sentence on the judged quantities: which move by more than one grid
    step under which setting, or that none does.

    Parameters
    ----------
    moved : list of tuple
        As returned by :func:`moves`.
    compared : sequence of (str, str)
        The (setting, reference) pairs it was computed over.

    Returns
    -------
    str
    """
    names = ", ".join(n for n, _ in compared)
    if not moved:
        return (f"Under {names} none of the judged frequencies moves by more than one grid "
                f"step from its reference.")
    parts = [f"the {q} under {n} ({_fmt(a)} against {_fmt(b)})" for n, q, a, b in moved]
    still = [n for n, _ in compared if n not in {m[0] for m in moved}]
    tail = (f"; under {', '.join(still)} none does" if still else "")
    return ("More than one grid step moves " + "; ".join(parts) + tail + ".")


def table_markdown(study, columns=COLUMNS):
    """Returns the Markdown table of the judged quantities and the claims' shares, one
    column per setting of ``columns``, each claim's row ending with its verdict under the
    book's settings and those settings that give another.

    Parameters
    ----------
    study : gearmodel.paper.stability.result.Study
    columns : sequence of str
        Variants of the study.

    Returns
    -------
    str
    """
    rows = [study.row(c) for c in columns]
    head = "| quantity | " + " | ".join(columns) + " | verdict flipped by |"
    lines = [head, "|" + "---|" * (len(columns) + 2)]
    for k, q in enumerate(study.meta["quantities"]):
        lines.append(f"| {q} (w) | " + " | ".join(_fmt(study.quantities[r, k]) for r in rows)
                     + " | |")
    book = study.row("book")
    for j, cid in enumerate(study.claims):
        flips = [c for c, r in zip(columns, rows)
                 if study.verdicts[r, j] not in (study.verdicts[book, j], result.NOT_RUN)]
        lines.append(f"| {cid} share | " + " | ".join(
            "not run" if study.verdicts[r, j] == result.NOT_RUN else
            _fmt(study.shares[r, j], share=True) for r in rows)
            + f" | {', '.join(flips) or '–'} |")
    return "\n".join(lines)


def caption(study):
    """Returns the table's caption.

    Parameters
    ----------
    study : gearmodel.paper.stability.result.Study

    Returns
    -------
    str
    """
    return ("The judged quantities of the baseline diagram on the paper's axis and each "
            "claim's share (the fraction its rule judges, as its evidence states it) under "
            "the book's settings, half the step, the split step (every step split at the "
            "dead-zone crossings; run on the baseline alone, so the claims on other cases "
            "are not run under it) and twice the transients; the last column names the "
            "settings under which the claim's verdict differs from the book's. "
            f"Rules {study.meta['rules']}.")


def glue_quantities(path=None, name="tab-verification-judged"):
    """Returns the sentence of :func:`moves_text`; glues the table
    (:func:`table_markdown`) under ``name``, its caption under ``name + "-caption"`` and
    the sentence under ``name + "-moves"``, from the committed study (or ``path``).

    Parameters
    ----------
    path : str or pathlib.Path, optional
        A study file (default the committed one).
    name : str
        The table's glue key and label.

    Returns
    -------
    str
    """
    from ...viz import glue
    s = result.load(path)
    result.check_current(s)
    text = moves_text(moves(s))
    glue.table(name, table_markdown(s))
    glue.text(name + "-caption", caption(s))
    glue.text(name + "-moves", text)
    return text


def claims_markdown(study, ids):
    """Returns the Markdown table of the verdicts of the claims ``ids`` under every
    variant of the study's design, one row per variant ("not run" where the variant does
    not apply to the claim's measurement).

    Parameters
    ----------
    study : gearmodel.paper.stability.result.Study
    ids : sequence of str
        Claim ids of the study.

    Returns
    -------
    str
    """
    cols = [study.claims.index(c) for c in ids]
    lines = ["| setting | " + " | ".join(ids) + " |", "|" + "---|" * (len(ids) + 1)]
    for name in study.meta["design"]:
        r = study.row(name)
        lines.append(f"| {name} | " + " | ".join(str(study.verdicts[r, j]) for j in cols)
                     + " |")
    return "\n".join(lines)


def claims_text(stab, ids):
    """Returns the sentence on the claims ``ids`` over the design: each claim's
    agreement (:meth:`gearmodel.paper.stability.result.ClaimStability.text`), then, per
    claim whose verdict some setting changes, the settings that change it, or that none
    does.

    Parameters
    ----------
    stab : dict
        Claim id -> ClaimStability (:func:`gearmodel.paper.stability.result.table`).
    ids : sequence of str
        The claims told.

    Returns
    -------
    str
    """
    parts = "; ".join(f"{c} {stab[c].text()}" for c in ids)
    flipped = [c for c in ids if stab[c].flips]
    if not flipped:
        return (f"Over the settings run, {parts}: no setting changes any of their "
                "verdicts.")
    return (f"Over the settings run, {parts}. " + " ".join(
        f"{c}'s verdict ({stab[c].book}) changes under {', '.join(stab[c].flips)}."
        for c in flipped))


def glue_claims(ids, name, path=None):
    """Returns the sentence of :func:`claims_text`; glues the table
    (:func:`claims_markdown`) under ``name`` and the sentence under ``name + "-text"``,
    from the committed study (or ``path``).

    Parameters
    ----------
    ids : sequence of str
        Claim ids of the study.
    name : str
        The table's glue key and label.
    path : str or pathlib.Path, optional
        A study file (default the committed one).

    Returns
    -------
    str
    """
    from ...viz import glue
    s = result.load(path)
    result.check_current(s)
    stab = result.study_stabilities(s, ids)
    text = claims_text(stab, ids)
    glue.table(name, claims_markdown(s, ids))
    glue.text(name + "-text", text)
    return text
