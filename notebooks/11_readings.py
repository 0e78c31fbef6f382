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
# (ch-readings)=
# # Could another reading reproduce the paper?
#
# {glue:md}`readings-lead:myst`
#
# The {ref}`scorecard <ch-scorecard>` judges the paper's claims under *our* readings of an
# ambiguous paper: {glue:md}`readings-model-count:myst` readings on the
# {ref}`model page <tab-model-readings>`, a missing group of bearing parameters, an
# unstated transient, an unstated frequency axis. A reader's first question about every
# "not reproduced" is whether it is the paper's fault or ours. This chapter answers it for
# a whole space of readings at once: it searches the readings for those under which the
# claims hold, and gives every claim one of two settled verdicts, "holds under readings
# …" (naming the best) or "holds under none of the N readings searched", a negative
# result with its search space stated (the ReScience [¬Re] standard).
#
# **Method.** The readings are drawn with a scrambled Sobol sequence, the discrete
# readings as dimensions of the same sequence; each reading is judged by the scorecard's
# own judges on diagrams of {glue:md}`readings-n-omega:myst` frequencies with exponents,
# on the reading's own frequency axis. {glue:md}`readings-rules:myst` The search's result
# (the readings and their verdicts) is stored with the book, and this chapter recomputes
# the best readings as it is built; how the search was computed, with which version of
# the code and the rules, is told in {doc}`12_computing`.

# %% tags=["parameters", "hide-input"]
quick = False             # True: the threshold study on the book's reduced resolution
search_file = None        # the search result (None: the committed search.npz)

# %% tags=["hide-input"]
from IPython.display import Markdown

from gearmodel.paper import chapters, claims, model_readings, readings, study
from gearmodel.paper.claims import robustness
from gearmodel.viz import glue, plotting

run = chapters.check("11_readings", globals())
plotting.use()
res = readings.load(search_file or readings.COMMITTED)
glue.text("readings-lead", readings.prose.lead(res))
glue.text("readings-model-count", len(model_readings.READINGS))
glue.text("readings-n-omega", res.meta["grid"]["n_omega"])
glue.text("readings-axis", readings.axis_line(res))
glue.text("readings-rules", readings.rules_line(res))
print(readings.prose.search_line(res))
print(readings.prose.default_axis_line(res, study.omega_ref(quick)))

# %% [markdown]
# ## The search space
#
# Every unknown of the paper that the model page lists as a reading with consequences,
# with the range drawn and the reason for it ({numref}`tab-readings-space`). Three things
# are fixed, and why:
#
# * **the clearances**: the model is written in units of the backlash (every dead zone
#   has half-width 1, as the paper's eq. (2) uses one $b$ for the mesh and the bearings);
#   a clearance of its own per bearing is not in the paper's equations;
# * **the friction passage time**: the passage-time claims (C1, C4, S3) are judged at the
#   paper's own $t$ values, the others with friction synchronous with the mesh, as in
#   the scorecard;
# * **the noise**: the paper's section 3.4 claims (R1–R3, the effect of noise on a period-1 orbit)
#   are not searched; they hold under the default reading already (see the
#   {ref}`scorecard <ch-scorecard>`).
#
# The frequency axis is not a dimension: each reading gets its own $\omega_{ref}$.
# {glue:md}`readings-axis:myst`

# %% tags=["remove-output"]
glue.table("tab-readings-space", plotting.table(
    readings.space_rows(), ("unknown", "drawn", "default", "why this range")).data)

# %% [markdown]
# :::{table} The unknowns searched: the range drawn, the book's default and the reason
# :name: tab-readings-space
#
# ```{glue:md} tab-readings-space
# :format: myst
# ```
# :::
#
# ## How many claims hold under how many readings
#
# {numref}`fig-readings-histogram` counts the claims that hold under each reading.

# %% tags=["remove-output"]
fig = readings.figures.histogram(res)
glue.figure("fig-readings-histogram", fig, readings.figures.histogram_caption(res))

# %% [markdown]
# ```{glue:figure} fig-readings-histogram
# :name: fig-readings-histogram
# :alt: Histograms of the number of claims that hold per reading
#
# {glue:md}`fig-readings-histogram-caption:myst`
# ```
#
# ## Which unknowns matter
#
# {numref}`fig-readings-parameters` plots the number of the paper's section 3.1 claims that hold
# against each unknown. An unknown that matters shows a trend or a gap between levels.

# %% tags=["remove-output"]
fig = readings.figures.parameters(res)
glue.figure("fig-readings-parameters", fig, readings.figures.parameters_caption(res))

# %% [markdown]
# ```{glue:figure} fig-readings-parameters
# :name: fig-readings-parameters
# :alt: The number of section 3.1's claims that hold against each unknown searched
#
# {glue:md}`fig-readings-parameters-caption:myst`
# ```
#
# ## Every claim, settled
#
# {numref}`fig-readings-shares` shows the share of the readings under which each claim
# holds; {numref}`tab-readings-verdicts` gives the settled verdict of each: the
# scorecard's verdict (at the book's full resolution), the default reading's at the
# search's resolution ({glue:md}`readings-n-omega:myst` frequencies, shorter exponent
# runs, so a verdict near its threshold can differ), and what the whole search says.

# %% tags=["remove-output"]
fig = readings.figures.claim_shares(res)
glue.figure("fig-readings-shares", fig, readings.figures.claim_shares_caption(res))
glue.table("tab-readings-verdicts", plotting.table(
    readings.verdict_rows(res, claims.evaluate(quick)),
    ("id", "the paper's claim", "scorecard", "default reading (search)",
     "over the readings searched")).data)

# %% [markdown]
# ```{glue:figure} fig-readings-shares
# :name: fig-readings-shares
# :alt: Bars of the share of the readings under which each searched claim holds
#
# {glue:md}`fig-readings-shares-caption:myst`
# ```
#
# :::{table} The settled verdict of every searched claim
# :name: tab-readings-verdicts
#
# ```{glue:md} tab-readings-verdicts
# :format: myst
# ```
# :::
#
# ## The best readings, recomputed
#
# The best reading over every searched claim, and the best on the paper's section 3.1 (the
# bifurcation sequence of the paper's figure 6), recomputed now from their values in the
# file. Their version of the paper's figure 6 is drawn next to the default's
# ({numref}`fig-readings-best`), and their verdicts side by side
# ({numref}`tab-readings-compare`).

# %%
picks = readings.picks(res)
recomputed = readings.recompute(res, picks)
print(readings.picked(res, picks))

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(readings.agreement(res, recomputed), end="")

# %% tags=["remove-output"]
fig = readings.figures.best_readings(recomputed)
glue.figure("fig-readings-best", fig, readings.figures.best_readings_caption(recomputed))
glue.table("tab-readings-compare", plotting.table(
    readings.compare_rows(res, picks), readings.compare_columns(picks)).data)

# %% [markdown]
# ```{glue:figure} fig-readings-best
# :name: fig-readings-best
# :alt: Bifurcation diagrams and maximal exponents of the default and the best readings
#
# {glue:md}`fig-readings-best-caption:myst`
# ```
#
# :::{table} The verdicts of the default and the best readings, side by side
# :name: tab-readings-compare
#
# ```{glue:md} tab-readings-compare
# :format: myst
# ```
# :::
#
# ## How the verdicts depend on the rules' own thresholds

# %% tags=["remove-output"]
runs = robustness.verdicts(quick=quick)
rob = robustness.table(runs)
glue.text("readings-thresholds", readings.prose.thresholds_markdown())
glue.table("tab-readings-robust", plotting.table(rob, readings.prose.robust_columns(runs)).data)

# %% [markdown]
# {glue:md}`readings-thresholds:myst` {numref}`tab-readings-robust` gives each verdict
# over the combinations.
#
# ::::{dropdown} Every scorecard verdict over the combinations of the thresholds
# :::{table} The scorecard's verdicts over the combinations of the rules' thresholds
# :name: tab-readings-robust
#
# ```{glue:md} tab-readings-robust
# :format: myst
# ```
# :::
# ::::
#
# ## What the search says

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
Markdown(readings.conclusions(res, rob))

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(readings.summary(res))
print(readings.robust_count(rob))
