"""What a judge returns and what the scorecard shows: a :class:`Finding` (verdict and
evidence) with the :class:`Span` s it judged, and the :class:`Verdict` on one claim."""

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Span:
    """One interval a claim is judged on: [lo, hi] on the paper's axis of ``diagram`` (a
    :class:`gearmodel.paper.study.Diagram`), what the paper claims there and the verdict of that
    part (a claim of several parts has one Span per part, each with its own verdict)."""
    diagram: object = field(repr=False, compare=False)
    lo: float
    hi: float
    claimed: str
    verdict: str


class Finding(tuple):
    """``(verdict, evidence)`` of a rule with the :class:`Span` s it judged as ``.spans``
    and the verdicts of its parts as ``.parts`` (tuple of (label, verdict, evidence): a
    claim judged in halves, under two readings, or under a rule as first stated), still a
    2-tuple, so ``verdict, evidence = finding`` unpacks."""

    def __new__(cls, verdict, evidence, spans=(), parts=()):
        self = super().__new__(cls, (verdict, evidence))
        self.spans = tuple(spans)
        self.parts = tuple((str(a), str(b), str(c)) for a, b, c in parts)
        return self


def finding(d, lo, hi, claimed, verdict, evidence):
    """Returns the :class:`Finding` of one interval [lo, hi] of diagram ``d``.

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
    lo, hi : float
        The interval, on the paper's axis.
    claimed : str
        What the paper claims there.
    verdict, evidence : str

    Returns
    -------
    Finding
        With one :class:`Span`.
    """
    return Finding(verdict, evidence, [Span(d, float(lo), float(hi), claimed, verdict)])


@dataclass(frozen=True)
class Verdict:
    """The verdict on one claim: its id, section and text, the verdict (one of R, Q, N,
    U) and the evidence the model computes."""
    id: str
    section: str
    claim: str
    verdict: str
    evidence: str
    #: the intervals judged (:class:`Span`), for the scorecard's picture
    spans: tuple = ()
    #: the verdicts of its parts, (label, verdict, evidence) each
    parts: tuple = ()
