"""The claims' registry: a :class:`Claim` per claim of the paper, registered by the
:func:`claim` decorator on its judge with everything about it (section, text, the values
it is judged at, its explanation, the search's section), in :data:`CLAIMS`; judging one
claim or all of them under a :class:`Rules`; the note on a chapter run elsewhere."""

from dataclasses import dataclass, field

from .findings import Verdict
from .rules import BOOK, MENDS, V1


@dataclass(frozen=True)
class Claim:
    """One of the paper's claims: its id, section, text and the function that judges it
    (``judge(inputs, rules)`` returns a :class:`Finding`; ``inputs`` an :class:`Inputs`,
    ``rules`` a :class:`Rules`), the chapters' parameter values it is judged at, the
    function that explains it (``explain(facts, verdict)`` returns ``(does, needs)``,
    :mod:`gearmodel.paper.claims.explain`) and the section of the search over the
    paper's readings it is judged in (None: not searched)."""
    id: str
    section: str
    claim: str
    judge: object = field(repr=False)
    judged_at: dict = field(default_factory=dict, repr=False, compare=False)
    explain: object = field(default=None, repr=False, compare=False)
    search: object = None


#: claim id -> :class:`Claim`, in the paper's order (B1 ... X1), filled as the judges'
#: modules are imported (the package imports them in that order)
CLAIMS = {}

#: the parameters of a claim's ``judged_at`` whose value is the paper's (the others are
#: the book's readings of the paper's gaps)
PAPER_GIVEN = ("k_w", "k_w_large", "e_v", "sigma_F_small", "sigma_F_large")
#: resolution parameters of a chapter: a verdict is judged at the book's resolution
RESOLUTION = ("n_omega", "n_transient", "n_points")


def claim(cid, section, text, *, judged_at, explain, search):
    """Returns the decorator that registers its judge as claim ``cid``.

    Parameters
    ----------
    cid : str
        The claim's id (B1 ... X1).
    section : str
        The paper's section ("3.1" ... "4").
    text : str
        The claim in words.
    judged_at : dict
        The values of the chapters' parameters at which it is judged (the paper's value
        where the paper gives one, else the book's reading): a chapter run with another
        value gets a verdict that says so (:func:`judged_note`).
    explain : callable
        ``explain(facts, verdict) -> (does, needs)``: what the model does where the claim
        is made and what it would need for the claim to hold.
    search : str or None
        The section of the search over the readings it is judged in, None if not
        searched (:func:`search_sections`).

    Returns
    -------
    callable
        ``register(judge) -> judge``.
    """
    def register(judge):
        CLAIMS[cid] = Claim(cid, section, text, judge, dict(judged_at), explain, search)
        return judge
    return register


def search_sections():
    """Returns the claims searched, by section of the search, in the registry's order.

    Returns
    -------
    dict
        Section -> tuple of claim ids.
    """
    out = {}
    for c in CLAIMS.values():
        if c.search is not None:
            out.setdefault(c.search, []).append(c.id)
    return {s: tuple(ids) for s, ids in out.items()}


class ConfirmedTori:
    """The inputs of a rule with ``tori == "confirmed"``: ``inputs`` whose diagrams have
    every "quasi-periodic" regime not confirmed a torus relabelled "aperiodic
    (unresolved)" (:func:`gearmodel.paper.tori.relabel` of ``inputs.torus_check(case,
    kind)``); every other attribute is the wrapped inputs'.

    Parameters
    ----------
    inputs : Inputs
        Or any object with ``diagram(case, kind)`` and ``torus_check(case, kind)``.
    """

    def __init__(self, inputs):
        self.inputs = inputs
        self._diagrams = {}

    def __getattr__(self, name):
        return getattr(self.inputs, name)

    def diagram(self, case, kind="main"):
        """Returns the diagram of ``case`` with only confirmed tori quasi-periodic.

        Parameters
        ----------
        case : str
        kind : {"main", "tpass"}

        Returns
        -------
        gearmodel.paper.study.Diagram
        """
        key = (case, kind)
        if key not in self._diagrams:
            from .. import tori      # the second check of a torus (a layer above none)
            d = self.inputs.diagram(case, kind)
            self._diagrams[key] = tori.relabel(d, self.inputs.torus_check(case, kind))
        return self._diagrams[key]


def judged_on(inputs, rules):
    """Returns the inputs a claim is judged on under ``rules``: ``inputs`` itself, or
    :class:`ConfirmedTori` of it when ``rules.tori == "confirmed"`` (not wrapped twice).

    Parameters
    ----------
    inputs : Inputs
        Or any object with the same methods.
    rules : Rules

    Returns
    -------
    object
        With the methods of ``inputs``.
    """
    if rules.tori == "confirmed" and not isinstance(inputs, ConfirmedTori):
        return ConfirmedTori(inputs)
    return inputs


def judge(claim, inputs, rules=BOOK):
    """Returns the :class:`Verdict` of one claim.

    Parameters
    ----------
    claim : Claim
        An entry of :data:`CLAIMS`.
    inputs : Inputs
        Or any object with the same methods (``diagram``, ``ref``, ...; and
        ``torus_check`` under rules with ``tori == "confirmed"``).
    rules : Rules, optional
        The thresholds and rule choices (default the book's).

    Returns
    -------
    Verdict
    """
    res = claim.judge(judged_on(inputs, rules), rules)
    return Verdict(claim.id, claim.section, claim.claim, res[0], res[1],
                   getattr(res, "spans", ()), getattr(res, "parts", ()))


def judge_all(inputs, rules=BOOK, ids=None):
    """Returns the :class:`Verdict` of every claim (or of ``ids``) on ``inputs``.

    The inputs' regimes are labelled at their own chaos threshold; for verdicts at
    another, relabel them (:func:`gearmodel.paper.claims.robustness.at`).

    Parameters
    ----------
    inputs : Inputs
        Or any object with the same methods.
    rules : Rules, optional
        The thresholds (default the book's).
    ids : collection of str, optional
        The claims judged (default all 22).

    Returns
    -------
    list of Verdict
        In the order of :data:`CLAIMS`.
    """
    inputs = judged_on(inputs, rules)        # one wrapper: each diagram relabelled once
    return [judge(c, inputs, rules) for c in CLAIMS.values() if ids is None or c.id in ids]


def before(inputs, after=None, old=V1, ids=None):
    """Returns, for every claim whose verdict under ``old`` differs from its verdict in
    ``after``, the old verdict and the reason: the mends (rule choices of ``old`` changed
    to the new rules') each of which alone moves the old verdict, measured by judging
    again under ``old`` with that one choice changed.

    Parameters
    ----------
    inputs : Inputs
        Or any object with the same methods.
    after : sequence of Verdict, optional
        The verdicts under the book's rules (default None: judged here under
        :data:`BOOK`).
    old : Rules, optional
        The rules before (default :data:`V1`).
    ids : collection of str, optional
        The claims (default those of ``after``, or all 22).

    Returns
    -------
    dict
        Claim id -> (old verdict, reason) for the claims that changed only.
    """
    new = BOOK
    after = judge_all(inputs, new, ids) if after is None else after
    ids = [v.id for v in after] if ids is None else ids
    now = {v.id: v.verdict for v in after if v.id in ids}
    then = {v.id: v.verdict for v in judge_all(inputs, old, list(now))}
    out = {}
    for cid, v_old in then.items():
        if v_old == now[cid]:
            continue
        moved = [m for m in old.mends(new) if judge(CLAIMS[cid], inputs, old.replace(
            **{m: getattr(new, m)})).verdict != v_old]
        out[cid] = (v_old, "; ".join(MENDS[m] for m in moved) if moved else
                    "the mends together (no one of them alone moves it)")
    return out


def _fmt(v):
    return f"{v:g}" if isinstance(v, float) else repr(v) if isinstance(v, str) else str(v)


def judged_note(cid, ran):
    """Returns "" if claim ``cid`` is judged at the values of ``ran``, else the sentence
    saying at which values it is judged and what was run.

    Parameters
    ----------
    cid : str
        A claim id (B1 ... X1).
    ran : dict or None
        A chapter's parameter values, ``{name: value}`` (e.g. ``Run.values`` of
        :func:`gearmodel.paper.chapters.check`); names the claim does not depend on are ignored.

    Returns
    -------
    str
        E.g. "Judged at the paper's k_w = 0.248; you ran k_w = 0.3."
    """
    if not ran:
        return ""
    at = CLAIMS[cid].judged_at if cid in CLAIMS else {}
    diff = [n for n in at if n in ran and ran[n] != at[n]]
    res = [n for n in RESOLUTION if ran.get(n) is not None]
    parts = []
    if diff:
        whose = lambda n: "the paper's" if n in PAPER_GIVEN else "the book's"  # noqa: E731
        parts.append("judged at " + ", ".join(f"{whose(n)} {n} = {_fmt(at[n])}"
                                              for n in diff)
                     + "; you ran " + ", ".join(f"{n} = {_fmt(ran[n])}" for n in diff))
    if res:
        parts.append("judged at the book's resolution; you ran "
                     + ", ".join(f"{n} = {ran[n]}" for n in res))
    if not parts:
        return ""
    text = "; ".join(parts)
    return text[0].upper() + text[1:] + "."
