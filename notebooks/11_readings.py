# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Could another reading reproduce the paper?
#
# The scorecard (chapter 8) judges the paper's claims under *our* readings of an ambiguous
# paper: 31 readings on the model page, a missing group of bearing parameters, an unstated
# transient, an unstated frequency axis. A reader's first question about every
# "not reproduced" is whether it is the paper's fault or ours. This chapter answers it for
# a whole space of readings at once: it searches the readings for those under which the
# claims hold, and gives every claim one of two settled verdicts, "holds under readings
# …" (naming the best) or "holds under none of the N readings searched", a negative
# result with its search space stated (the ReScience [¬Re] standard).
#
# **Method.** `gearmodel search` (`gearmodel.paper.readings`) draws the readings with a
# scrambled Sobol sequence (`scipy.stats.qmc`, seeded), the discrete readings as
# dimensions of the same sequence; each reading is judged by the scorecard's own judges
# (`gearmodel.paper.claims`, the same functions, not a copy) on 300-frequency diagrams
# with exponents, on the reading's own frequency axis (its first period-4 orbit fitted
# onto 163.3, the scorecard's rule). The search ran on the ensemble engine through the
# dask path; its result is committed as package data
# (`gearmodel/paper/readings/data/search.npz`, readings and verdicts only, with its seed
# and code version), `make search` recomputes it, and this chapter recomputes the best
# readings as it is built.

# %% tags=["parameters", "hide-input"]
quick = False             # True: the threshold study on the book's reduced resolution
search_file = None        # the search result (None: the committed search.npz)

# %% tags=["hide-input"]
import matplotlib.pyplot as plt

from gearmodel.paper import chapters, claims, readings, study
from gearmodel.paper.claims import robustness
from gearmodel.viz import plotting

run = chapters.check("11_readings", globals())
plotting.use()
res = readings.load(search_file or readings.COMMITTED)
m = res.meta
n_read = len(res.readings)
n_full = int((res.held() >= 0).sum())
print(f"{n_read} readings: the book's default and {m['n']} drawn (seed {m['seed']}); "
      f"{n_full} of them judged on all {len(readings.SEARCHED)} searched claims, the others "
      f"on section 3.1's {len(readings.SECTIONS['3.1'])}; code {m['code']}, rules {m['rules']}; "
      f"the run that wrote the file took {m['seconds'] / 60:.0f} min on 2 cores: "
      f"{m['readings_computed']} readings computed, {m['readings_cached']} read from the "
      f"cache of an earlier run (bench/README.md gives the throughput)")
print(f"the default reading's fitted omega_ref at the search's 300 frequencies: "
      f"{res.omega_ref[0]:.2f}; at the book's {study.settings(quick).n_omega}: "
      f"{study.omega_ref(quick):.2f} (the first period-4 orbit the grid meets)")

# %% [markdown]
# ## The search space
#
# Every unknown of the paper that the model page lists as a reading with consequences,
# with the range drawn and the reason for it. Three things are fixed, and why:
#
# * **the clearances**: the model is written in units of the backlash (every dead zone
#   has half-width 1, as eq. (2) uses one $b$ for the mesh and the bearings); a
#   clearance of its own per bearing is not in the paper's equations;
# * **the friction passage time**: the passage-time claims (C1, C4, S3) are judged at the
#   paper's own $t$ values, the others with friction synchronous with the mesh, as in
#   the scorecard;
# * **the noise**: section 3.4's claims (R1–R3, the effect of noise on a period-1 orbit)
#   are not searched; they hold under the default reading already (chapter 8).
#
# The frequency axis is not a dimension: each reading gets its own $\omega_{ref}$ by the
# scorecard's rule, so each is judged on its best axis.

# %% tags=["hide-input"]
plotting.table(readings.space_rows(), ("unknown", "drawn", "default", "why this range"))

# %% [markdown]
# ## How many claims hold under how many readings
#
# Left: section 3.1's nine claims (B1–B8, X1), judged on every reading. Right: all 19
# searched claims, on the readings judged on every section. The red line is the book's
# default reading at the search's resolution.

# %%
fig = readings.figures.histogram(res)
plt.show()

# %% [markdown]
# ## Which unknowns matter
#
# The number of section 3.1's claims that hold, against each unknown (a scatter for a
# range, with the book's default as a red line; the mean and spread per level for a
# choice). An unknown that matters shows a trend or a gap between levels.

# %%
fig = readings.figures.parameters(res)
plt.show()

# %% [markdown]
# ## Every claim, settled
#
# The share of the readings under which each claim holds, then the settled verdict of
# each: the scorecard's verdict (at the book's full resolution), the default reading's at
# the search's resolution (300 frequencies, shorter exponent runs, so a verdict near its
# threshold can differ), and what the whole search says.

# %%
fig = readings.figures.claim_shares(res)
plt.show()

# %% tags=["hide-input"]
book = claims.evaluate(quick)
plotting.table(readings.verdict_rows(res, book),
               ("id", "the paper's claim", "scorecard", "default reading (search)",
                "over the readings searched"))

# %% [markdown]
# ## The best readings, recomputed
#
# The best reading over every searched claim, and the best on section 3.1 (the
# bifurcation sequence of figure 6), recomputed now from their values in the file. Their
# figure 6 is drawn next to the default's, and their verdicts side by side. (Their sweeps
# are computed once per code version and then read from the results cache.)

# %%
picks = readings.picks(res)
recomputed = readings.recompute(res, picks)
print(readings.picked(res, picks))

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(readings.agreement(res, recomputed), end="")

# %%
fig = readings.figures.best_readings(recomputed)
plt.show()

# %% tags=["hide-input"]
plotting.table(readings.compare_rows(res, picks), readings.compare_columns(picks))

# %% [markdown]
# ## How the verdicts depend on the rules' own thresholds
#
# The scorecard's rules have three numbers of their own: the share of an interval that
# makes a claim "reproduced" (0.7), the share for "qualitatively" (0.4, and 0.25 for an
# interval), and the exponent above which a non-periodic orbit is chaos (2e-3). Every
# claim is judged again (on the book's diagrams) with each moved over three values, 27
# combinations in all; a verdict that does not move is robust.

# %% tags=["hide-input"]
runs = robustness.verdicts(quick=quick)
rob = robustness.table(runs)
plotting.table(rob, ("id", "at the book's thresholds", "over the 27 combinations", ""))

# %% [markdown]
# ## What the search says

# %% tags=["hide-input"]
from IPython.display import Markdown  # noqa: E402

Markdown(readings.conclusions(res, rob))

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(readings.summary(res))
print(readings.robust_count(rob))
