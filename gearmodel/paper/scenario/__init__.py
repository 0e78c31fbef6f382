"""The bifurcation scenario of chapter 10 (notebooks/10_scenario.py): the continued
period-1 branch over the book's frequency range, the period-k branches of the extra
attractors a basin picture finds, carried up/down sweeps (hysteresis), rotation numbers
on the torus past the Neimark-Sacker point, the table of every transition, and their
figures. Everything is computed with :mod:`gearmodel.orbits` (via ``gearmodel``).

By topic:

- the computation (:mod:`.compute`): :class:`Settings`, :data:`FULL`, :data:`QUICK`,
  :func:`settings`, :class:`Scenario`, :func:`compute`, :func:`case_branches`;
- the transitions (:mod:`.transitions`): :func:`transitions`, :func:`transition_rows`,
  :func:`branch_rows`, :func:`of_kind`, :func:`ns_turns`, :func:`stable_intervals`,
  :func:`last_pass`, :func:`band_regimes`;
- the rotation numbers (:mod:`.rotations`): :data:`OFFSET`, :func:`rotation_scan`,
  :func:`winds`;
- the locking analysis (:mod:`.locking`): :data:`LOCK_TOL`, :func:`lock_scan_omegas`,
  :func:`locked_ratio`, :func:`repeat_gap`, :func:`locked_windows`,
  :data:`PAPER_COUNTS`, :func:`rationals_between`, :func:`locking_facts`;
- the figures (:mod:`.figures`, drawn by :mod:`gearmodel.viz.scenario`):
  :func:`scenario_figure`, :func:`rotation_figure`, :func:`basin_figure`,
  :func:`branch_figure`, :func:`cases_figure`, :data:`EVENT_STYLE`;
- where a branch changes stability and by which multiplier (:mod:`.crossings`), the
  branch switching at a period doubling (:mod:`.switching`);
- the criticality of the Neimark–Sacker points (:mod:`.criticality`):
  :func:`ns_criticality`, :func:`criticality_markdown`;
- the exact map's events against the surrogate's (:mod:`.exact_map`):
  :func:`exact_events`, :func:`exact_table`;
- the attractor census (:mod:`.census`): :func:`census`, :func:`census_rows`,
  :func:`census_text`;
- the period-doubling cascade (:mod:`.cascade`, its prose :mod:`.cascade_text`):
  :func:`cascade`, :func:`scenario_cascade`, :func:`ratios`, :func:`cascade_text`;
- the facts its sentences are drawn from (:mod:`.chapter_facts`): :class:`ChapterFacts`,
  :func:`chapter_facts`; the branch refined past its last Neimark–Sacker point
  (:mod:`.refine`);
- the chapter's prose (:mod:`.text`): its opening sentences (:func:`lead`), captions,
  table cells, printed summaries and the Markdown sections (:func:`claims_markdown`,
  :func:`locking_markdown` around :func:`windows_table`).
"""

# compute and transitions name a module and the function it holds: the from-imports
# below bind the functions, so scenario.compute(...) and scenario.transitions(...) work
from ...viz.scenario import EVENT_STYLE, basin_figure, branch_figure
from .cascade import (FEIGENBAUM, Cascade, CascadeSettings, cascade, ratios,
                      scenario_cascade, windows)
from .cascade_text import CascadeFacts, cascade_facts, cascade_table, cascade_text
from .census import (CENSUS_CAPTION, CensusSettings, census, census_rows, census_shares,
                     census_table, census_text, census_with_exponents, exponents)
from .chapter_facts import (B2_HI, B2_LO, B4_HI, B4_LO, B7_FROM, ChapterFacts, Continued,
                            Regain, chapter_facts, diverged_runs, regain)
from .claims_text import (b2_text, claims_markdown, claims_text, lead, resonance_text,
                          truncated_text)
from .compute import FULL, QUICK, Scenario, Settings, case_branches, compute, settings
from .criticality import (Criticality, CriticalitySettings, criticality,
                          criticality_markdown, criticality_text, ns_criticality)
from .crossings import (StabilityChange, critical_multiplier, event_steps,
                        largest_modulus, located_intervals, stability_changes)
from .exact_map import exact_events, exact_table, exact_text
from .figures import (cases_figure, census_figure, multiplier_figure, rotation_figure,
                      scenario_figure)
from .locking import (LOCK_TOL, PAPER_COUNTS, lock_scan_omegas, locked_ratio,
                      locked_windows, locking_facts, rationals_between, repeat_gap)
from .refine import REFINE_DS, refine_window, refined
from .rotations import OFFSET, rotation_scan, winds
from .text import (CASES_CAPTION, EVENT_MEANING, MULTIPLIERS_CAPTION, attractors_text,
                   basin_caption, cases_table, cases_text, locking_markdown, meanings_table,
                   near_quarter_text, rotation_caption, rotations_text, scenario_caption,
                   transitions_table, transitions_text, windows_table, windows_text)
from .transitions import (band_regimes, branch_rows, last_pass, ns_turns, of_kind,
                          stable_intervals, transition_rows, transitions)

__all__ = [
    "StabilityChange", "critical_multiplier", "event_steps", "largest_modulus",
    "located_intervals", "stability_changes",
    "exact_events", "exact_table", "exact_text",
    "Criticality", "CriticalitySettings", "criticality", "criticality_markdown",
    "criticality_text", "ns_criticality",
    "CENSUS_CAPTION", "CensusSettings", "census", "census_with_exponents", "census_rows",
    "census_shares", "census_table", "census_text", "exponents", "census_figure",
    "FEIGENBAUM", "Cascade", "CascadeSettings", "cascade", "ratios", "scenario_cascade",
    "windows", "CascadeFacts", "cascade_facts", "cascade_table", "cascade_text",
    "B4_HI", "B4_LO", "B7_FROM", "ChapterFacts", "Continued", "Regain", "chapter_facts",
    "diverged_runs", "regain", "REFINE_DS", "refine_window", "refined",
    "MULTIPLIERS_CAPTION", "b2_text", "claims_text", "near_quarter_text", "resonance_text",
    "truncated_text",
    "EVENT_STYLE", "basin_figure", "branch_figure",
    "FULL", "QUICK", "Scenario", "Settings", "case_branches", "compute", "settings",
    "cases_figure", "multiplier_figure", "rotation_figure", "scenario_figure",
    "LOCK_TOL", "PAPER_COUNTS", "lock_scan_omegas", "locked_ratio", "locked_windows",
    "locking_facts", "rationals_between", "repeat_gap",
    "OFFSET", "rotation_scan", "winds",
    "B2_HI", "B2_LO", "CASES_CAPTION", "EVENT_MEANING", "attractors_text", "basin_caption",
    "cases_table", "cases_text", "claims_markdown", "lead", "locking_markdown",
    "meanings_table", "rotation_caption", "rotations_text", "scenario_caption",
    "transitions_table", "transitions_text", "windows_table", "windows_text",
    "band_regimes", "branch_rows", "last_pass", "ns_turns", "of_kind", "stable_intervals",
    "transition_rows", "transitions",
]
