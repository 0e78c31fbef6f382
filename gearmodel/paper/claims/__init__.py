"""The paper's 22 claims (B1 ... X1) and the computed verdict on each.

Verdicts: "reproduced", "reproduced qualitatively", "not reproduced", "not checkable".
The rules are the same for every claim of a kind, with the thresholds of one
:class:`Rules` value (the book's: :data:`BOOK`; in words: :data:`RULES`); the evidence
string says what the model computes. Intervals are on the paper's axis
w = omega_ref * w_h*, with omega_ref fitted to claim B1/B2's first transition (so B1's
boundary agrees by construction, which the evidence says).

The modules, by topic:

- :mod:`.rules`: :class:`Rules`, the versions :data:`V1` (the committed search's) and
  :data:`V2` (mended, the book's :data:`BOOK`), :data:`RULES`, :data:`MENDS`, the
  verdicts R, Q, N, U;
- :mod:`.findings`: :class:`Finding`, :class:`Span`, :class:`Verdict`;
- :mod:`.kinds`: the rule of each kind of claim (:func:`interval_claim`,
  :func:`exponent_claim`, :func:`divergence_claim`, :func:`chaos_everywhere_claim`,
  :func:`sequence_claim`, :func:`count_claim`);
- :mod:`.registry`: :class:`Claim`, :data:`CLAIMS`, :func:`judge`, :func:`judge_all`,
  :func:`before` (the verdicts under V1 that changed, and why), :class:`ConfirmedTori`,
  :func:`judged_note`;
- :mod:`.inputs`: :class:`Inputs`, the study's cached sweeps on the fitted axis;
- :mod:`.judges_baseline` (3.1), :mod:`.judges_temperature` (3.2),
  :mod:`.judges_friction` (3.3), :mod:`.judges_perturbation` (3.4),
  :mod:`.judges_conclusion` (4): each claim's judge, registered with its section, text,
  judged-at values, explanation and search section (:func:`registry.claim`);
- :mod:`.explain`: what the model does where each claim is made (:func:`explain.explain`,
  :func:`explain.facts`);
- :mod:`.robustness`: the verdicts under other thresholds (:func:`robustness.verdicts`,
  :func:`robustness.table`);
- :mod:`.report`: :func:`tally`, :func:`markdown` and the scorecard's other tables.

:func:`evaluate` judges the book's claims under the book's rules; the judges' modules are
imported here in the paper's order, which is the order of :data:`CLAIMS`.
"""

import dataclasses

from .rules import BOOK, CHOICES, MENDS, N, Q, R, RULES, U, V1, V2, VERSIONS, Rules, rules_of
from .findings import Finding, Span, Verdict
from .kinds import (_nearby_band, chaos_everywhere_claim, count_changes, count_claim,
                    divergence_claim, exponent_claim, interval_claim, sequence_claim)
from .registry import (CLAIMS, PAPER_GIVEN, RESOLUTION, Claim, ConfirmedTori, before, judge,
                       judge_all, judged_note, judged_on, search_sections)
from .inputs import Inputs
from . import (judges_baseline, judges_temperature, judges_friction,  # noqa: F401
               judges_perturbation, judges_conclusion)
from . import explain, robustness  # noqa: F401
from .explain import CASE_OF, Explanation, Facts, facts  # noqa: F401
from .report import markdown, rules_table, tally, tally_table, verdict_text, version_text

#: claim id -> the values of the chapters' parameters it is judged at (the paper's value
#: where the paper gives one, else the book's reading; :func:`judged_note`)
JUDGED_AT = {cid: c.judged_at for cid, c in CLAIMS.items()}
#: claim id -> its explanation, ``explain(facts, verdict) -> (does, needs)``
EXPLAIN = {cid: c.explain for cid, c in CLAIMS.items()}
#: the claims searched over the paper's readings, by section of the search
SEARCH_SECTIONS = search_sections()

#: the book's shares, as :data:`BOOK` has them (for the modules that print or hash them)
REPRODUCED, QUALITATIVE, QUALITATIVE_INTERVAL = (BOOK.reproduced, BOOK.qualitative,
                                                 BOOK.qualitative_interval)
#: the old private name of :func:`count_changes` (gearmodel.paper.readings hashes it)
_count_changes = count_changes


def evaluate(quick=False, sections=None, ran=None, inputs=None):
    """Returns the list of :class:`Verdict` of the paper's ``sections`` under the book's
    rules, computing or loading every sweep.

    Parameters
    ----------
    quick : bool
        The book's reduced resolution.
    sections : sequence of str, optional
        "3.1", "3.2", "3.3", "3.4", "4"; all 22 claims by default.
    ran : dict, optional
        The parameter values a chapter was run with. Claims are judged at the values of
        :data:`JUDGED_AT`; where ``ran`` differs, the evidence of the verdict starts with
        :func:`judged_note` ("Judged at the paper's k_w = 0.248; you ran k_w = 0.3.").
    inputs : Inputs, optional
        What the claims are judged on (default ``Inputs(quick)``; a chapter passes its own
        to judge them again under other rules, :func:`before`).

    Returns
    -------
    list of Verdict
        In the order of :data:`CLAIMS`.
    """
    out = []
    # two arguments when no inputs are given: a test may replace _evaluate by a fake of them
    for v in (_evaluate(quick, sections) if inputs is None else
              _evaluate(quick, sections, inputs)):
        note = judged_note(v.id, ran)
        out.append(dataclasses.replace(v, evidence=f"**{note}** {v.evidence}") if note else v)
    return out


def _evaluate(quick, sections, inputs=None):
    # the verdicts without the notes on what was run; defined here, with Inputs looked up
    # here, so that a test replacing claims._evaluate or claims.Inputs reaches evaluate
    ids = [c.id for c in CLAIMS.values() if sections is None or c.section in sections]
    return judge_all(Inputs(quick) if inputs is None else inputs, BOOK, ids)
