"""The scorecard's tables and printed lines: the tally of verdicts, the rules, the
Markdown table of verdicts (with the explanations and the search's settled verdicts)
and the verdicts as the chapters print them."""

from .rules import N, Q, R, RULES, U


def tally(verdicts):
    """Returns {verdict: count} over the four verdict kinds.

    Parameters
    ----------
    verdicts : sequence of Verdict

    Returns
    -------
    dict
        Keys R, Q, N, U in that order, zero counts included.
    """
    return {v: sum(x.verdict == v for x in verdicts) for v in (R, Q, N, U)}


def tally_table(verdicts):
    """Returns the Markdown table of :func:`tally` with a last row "all claims".

    Parameters
    ----------
    verdicts : sequence of Verdict

    Returns
    -------
    IPython.display.Markdown
        As :func:`gearmodel.viz.plotting.table`.
    """
    from ...viz.plotting import table
    return table([(v, n) for v, n in tally(verdicts).items()]
                 + [("**all claims**", len(verdicts))], ("verdict", "claims"))


def rules_table():
    """Returns the Markdown table of :data:`gearmodel.paper.claims.RULES`, by kind.

    Returns
    -------
    IPython.display.Markdown
        As :func:`gearmodel.viz.plotting.table`.
    """
    from ...viz.plotting import table
    return table(sorted(RULES.items()), ("kind of claim", "rule"))


def verdict_text(verdicts):
    """Returns one line "id: verdict" per verdict, then the :func:`tally`.

    Parameters
    ----------
    verdicts : sequence of Verdict

    Returns
    -------
    str
        Each line ending in a newline.
    """
    return "".join(f"{v.id}: {v.verdict}\n" for v in verdicts) + f"{tally(verdicts)}\n"


def markdown(verdicts, explanations=None, others=None):
    """Returns a Markdown table of verdicts (id, claim, verdict, evidence) and, with
    ``explanations``, the columns "what the model does there" and "what the claim would
    need" (:func:`gearmodel.paper.claims.explain.explain`); with ``others``, the column
    "under other readings" (:func:`gearmodel.paper.readings.scorecard_column`).

    Parameters
    ----------
    verdicts : sequence of Verdict
    explanations : None or sequence of gearmodel.paper.claims.explain.Explanation
        One per verdict, in their order (default None: no extra columns).
    others : None or dict
        Claim id -> the search's settled verdict (default None: no such column).

    Returns
    -------
    IPython.display.Markdown
        As :func:`gearmodel.viz.plotting.table`.
    """
    from ...viz.plotting import table
    head = ("id", "the paper's claim", "verdict", "what the model computes")
    rows = [[v.id, v.claim, f"**{v.verdict}**", v.evidence] for v in verdicts]
    if explanations is not None:
        ex = {e.id: e for e in explanations}
        head += ("what the model does there", "what the claim would need")
        for r, v in zip(rows, verdicts):
            r += [ex[v.id].does, ex[v.id].needs or "—"]
    if others is not None:
        head += ("under other readings ({ref}`the search <ch-readings>`)",)
        for r, v in zip(rows, verdicts):
            r.append(others.get(v.id, "—"))
    return table(rows, head)


def opening(verdicts):
    """Returns the sentences chapter 8 opens with: the tally of the verdicts and the ids
    of the claims not reproduced.

    Parameters
    ----------
    verdicts : sequence of Verdict
        At least one.

    Returns
    -------
    str
        Two sentences.
    """
    t = tally(verdicts)
    first = (f"Of the paper's {len(verdicts)} claims the model reproduces {t[R]}, "
             f"reproduces {t[Q]} qualitatively and does not reproduce {t[N]}; "
             f"{t[U]} cannot be checked.")
    missed = [v.id for v in verdicts if v.verdict == N]
    second = ("Every claim holds at least qualitatively." if not missed else
              "The claims not reproduced are " + _join(missed) + ".")
    return first + " " + second


def scorecard_caption(verdicts):
    """Returns the caption of the scorecard figure, computed from ``verdicts``: how many
    diagrams and intervals it shows, what the strips and boxes mean, and how many claims
    concern no interval.

    Parameters
    ----------
    verdicts : sequence of Verdict
        Each with its ``spans`` (each span with ``diagram.case``).

    Returns
    -------
    str
    """
    spans = [s for v in verdicts for s in v.spans]
    cases = {s.diagram.case for s in spans}
    off = [v.id for v in verdicts if not v.spans]
    text = (f"The paper's claims judged on {len(cases)} bifurcation "
            f"diagram{'s' if len(cases) != 1 else ''} of the model, one row each: the "
            "bottom strip is the regime the model finds at each grid "
            f"frequency, the {len(spans)} boxes above it the intervals the paper makes a "
            "claim about, coloured by the verdict on that part of the claim (✔ reproduced, "
            "≈ reproduced qualitatively, ✘ not reproduced).")
    if off:
        many = len(off) != 1
        text += (f" The {len(off)} claim{'s' if many else ''} about no interval of a diagram "
                 f"({_join(off)}) {'are' if many else 'is'} listed under the rows.")
    return text


def _join(ids):
    return ids[0] if len(ids) == 1 else ", ".join(ids[:-1]) + " and " + ids[-1]
