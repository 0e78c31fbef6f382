"""The search over the paper's readings (chapter 11): which readings of an ambiguous paper,
if any, make its claims hold.

The space searched (:mod:`.space`)
    :class:`Range`, :class:`Choice`, :data:`SPACE`, :data:`NAMES`, :func:`defaults`,
    :func:`design` (a scrambled Sobol design), :func:`params` (a reading's GearParams).
One reading judged (:mod:`.reading`)
    :class:`ReadingInputs`, :class:`CachedReadingInputs`, :class:`Score`, :func:`score`,
    the sweeps :data:`GRID` and :data:`TPASS`, the rules :data:`RULES` a new search is
    judged under and their axis rule :data:`AXIS_RULE`; the grid-cell rule's fallback
    :data:`AXIS_FALLBACK` (V1 files).
The axis rules and sources (:mod:`.axes`)
    ``axes.RULE_OF`` (the axis rule of each rules version), ``axes.SOURCES``,
    ``axes.Profile``, ``axes.book_profile``, ``axes.profile`` (a reading's most
    favourable scale of the band), ``axes.profiled_fit``.
The whole design (:mod:`.runner`)
    :func:`run` (distributed, resumable), :func:`cached_score`, :func:`rules_version`,
    :func:`judged_as` and :func:`rescore` (a file's reading judged again under what the
    file records), :func:`warm`, :class:`SearchInterrupted`, :data:`SEED`.
A result and its file (:mod:`.result`)
    :class:`SearchResult`, :func:`load`, :data:`COMMITTED` (the committed search, package
    data), :data:`SECTIONS` and :data:`SEARCHED` (the claims searched), :data:`CODES`,
    :data:`VERDICTS`, :data:`NOT_JUDGED`.
What a result says (:mod:`.report`)
    :func:`rank`, :class:`Settled`, :func:`settle`, :func:`describe`, :func:`summary`,
    :func:`reproducing`, :func:`apart`.
The book's tables and prose (:mod:`.prose`)
    :func:`space_rows`, :func:`verdict_rows`, :func:`compare_rows`,
    :func:`compare_columns`, :func:`picked`, :func:`agreement`, :func:`robust_count`,
    :func:`conclusions`, :func:`scorecard_column`, :func:`model_page_note`,
    :func:`axis_line` (the readings of each axis source, counted),
    ``prose.default_axis_line`` (the default reading's axis and its source), :func:`rules_line`
    (the file's rules version against the scorecard's).
Whether an unknown sets readings apart (:mod:`.distinguish`)
    ``distinguish.tests`` (a seeded permutation test per unknown, Holm-corrected),
    ``distinguish.text``.
The best readings recomputed (:mod:`.best`)
    :func:`picks`, :class:`Recomputed`, :func:`recompute`.
The figures (:mod:`.figures`, drawn by :mod:`gearmodel.viz.readings`)
    ``figures.histogram``, ``figures.parameters``, ``figures.claim_shares``,
    ``figures.best_readings``.
"""

from . import axes, distinguish, figures
from .best import Recomputed, picks, recompute
from .prose import (agreement, axis_line, compare_columns, compare_rows, conclusions,
                    model_page_note, picked, robust_count, rules_line, scorecard_column,
                    space_rows, verdict_rows)
from .reading import (AXIS_FALLBACK, AXIS_RULE, GRID, RULES, TPASS, CachedReadingInputs,
                      ReadingInputs, Score, score)
from .report import Settled, apart, describe, rank, reproducing, settle, summary
from .result import (CODES, COMMITTED, NOT_JUDGED, SEARCHED, SECTIONS, VERDICTS,
                     SearchResult, load)
from .runner import (SEED, SearchInterrupted, cached_score, judged_as, rescore,
                     rules_version, run, warm)
from .space import NAMES, SPACE, Choice, Range, defaults, design, params

__all__ = [
    "Range", "Choice", "SPACE", "NAMES", "defaults", "design", "params",
    "ReadingInputs", "CachedReadingInputs", "Score", "score", "GRID", "TPASS", "RULES",
    "AXIS_RULE", "AXIS_FALLBACK",
    "axes", "run", "cached_score", "rules_version", "judged_as", "rescore", "warm",
    "SearchInterrupted", "SEED",
    "SearchResult", "load", "COMMITTED", "SECTIONS", "SEARCHED", "CODES", "VERDICTS",
    "NOT_JUDGED",
    "rank", "Settled", "settle", "describe", "summary", "reproducing", "apart",
    "space_rows", "verdict_rows", "compare_rows", "compare_columns", "picked", "agreement",
    "robust_count", "conclusions", "scorecard_column", "model_page_note", "axis_line",
    "rules_line", "distinguish",
    "picks", "Recomputed", "recompute", "figures",
]
