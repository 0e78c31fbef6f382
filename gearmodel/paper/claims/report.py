"""The scorecard's tables and printed lines: the tally of verdicts, the rules, the
Markdown table of verdicts (with the explanations and the search's settled verdicts)
and the verdicts as the chapters print them."""

from .rules import BOOK, MENDS, N, Q, R, RULES, U, V1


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


def rules_table(rules=None):
    """Returns the Markdown table of ``rules.describe()``, by kind, under its version.

    Parameters
    ----------
    rules : Rules, optional
        Default the book's (:data:`gearmodel.paper.claims.RULES`).

    Returns
    -------
    IPython.display.Markdown
        As :func:`gearmodel.viz.plotting.table`.
    """
    from ...viz.plotting import table
    words = RULES if rules is None else rules.describe()
    version = (BOOK if rules is None else rules).version
    return table(sorted(words.items()), ("kind of claim", f"rule ({version})"))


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


def _parts(v):
    return "; ".join(f"{label}: {verdict}" for label, verdict, _ in v.parts) or "—"


def _stability(s, verdict):
    # the study is of the book's run: a rerun (another resolution or parameter) whose
    # verdict differs from the study's is told so, not given the study's share as its own
    if s.book != verdict:
        return f"of the book's verdict {s.book}, not this run's: {s.text()}"
    return s.text()


def _band(a):
    if a.never:
        return f"not reproduced under any of the {a.n_axes} axes of the band"
    return (f"{a.fitted} at the fitted axis; at best {a.best} (omega_ref = "
            f"{a.best_at:.2f}), over {a.n_axes} axes")


def markdown(verdicts, explanations=None, others=None, *, before=None, stability=None,
             axis=None, rules=BOOK):
    """Returns a Markdown table of verdicts (id, claim, verdict under ``rules``, its parts,
    evidence) and, with ``before``, the column of the verdict under the rules before
    (:data:`V1`) where it differs, with the reason; with ``explanations``, the columns
    "what the model does there" and "what the claim would need"
    (:func:`gearmodel.paper.claims.explain.explain`); with ``others``, the column "under
    other readings" (:func:`gearmodel.paper.readings.scorecard_column`); with
    ``stability``, the columns "stability" and "flips it"; with ``axis``, the column
    "axis band".

    Parameters
    ----------
    verdicts : sequence of Verdict
    explanations : None or sequence of gearmodel.paper.claims.explain.Explanation
        One per verdict, in their order (default None: no extra columns).
    others : None or dict
        Claim id -> the search's settled verdict (default None: no such column).
    before : None or dict
        Claim id -> (verdict, reason) under the rules before, for the claims whose verdict
        changed (:func:`gearmodel.paper.claims.registry.before`; default None: no column).
    stability : None or dict
        Claim id -> an object with ``agree``, ``total`` (int), ``flips`` (tuple of
        setting names) and ``settled`` (bool), optionally ``not_run`` (int, said in the
        cell) and ``book`` (the study's verdict: a verdict that differs from it, e.g. at
        another resolution, is said to be outside the study) (default None: no columns).
    axis : None or dict
        Claim id -> an object with ``fitted``, ``best`` (verdicts), ``best_at`` (float),
        ``never`` (bool) and ``n_axes`` (int) (default None: no column).
    rules : Rules, optional
        The rules the verdicts are under: their version heads the verdict column
        (default :data:`BOOK`).

    Returns
    -------
    IPython.display.Markdown
        As :func:`gearmodel.viz.plotting.table`; a claim missing from a dict gets "—".
    """
    from ...viz.plotting import table
    head = ("id", "the paper's claim", f"verdict (rules {rules.version})", "its parts",
            "what the model computes")
    rows = [[v.id, v.claim, f"**{v.verdict}**", _parts(v), v.evidence] for v in verdicts]
    if before is not None:
        head += ("before (rules V1) and why it changed",)
        for r, v in zip(rows, verdicts):
            r.append(f"{before[v.id][0]}: {before[v.id][1]}" if v.id in before else "—")
    if stability is not None:
        head += ("stability", "flips it")
        for r, v in zip(rows, verdicts):
            s = stability.get(v.id)
            r += ([_stability(s, v.verdict), ", ".join(s.flips) or "—"] if s is not None
                  else ["—", "—"])
    if axis is not None:
        head += ("axis band",)
        for r, v in zip(rows, verdicts):
            r.append(_band(axis[v.id]) if v.id in axis else "—")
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


def version_text(rules=BOOK, old=V1, before=None):
    """Returns the sentences naming the rules' version, the mends since ``old`` and how
    many verdicts they change.

    Parameters
    ----------
    rules, old : Rules, optional
        The rules of the verdicts and the rules before (default :data:`BOOK`,
        :data:`V1`).
    before : None or dict
        As :func:`markdown`'s (default None: the count of changed verdicts is left out).

    Returns
    -------
    str
    """
    mends = rules.mends(old) if old is not None else ()
    text = f"The verdicts are judged under rules {rules.version}."
    if mends:
        text += (f" Against rules {old.version} they mend: "
                 + "; ".join(MENDS[m] for m in mends) + ".")
    if before is not None:
        n = len(before)
        text += (" No verdict changes with them." if not n else
                 f" {n} verdict{'s' if n != 1 else ''} change{'' if n != 1 else 's'} "
                 f"({_join(sorted(before))}): the table shows the one before and why.")
    return text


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
