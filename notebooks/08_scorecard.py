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
# (ch-scorecard)=
# # Scorecard: every claim of the paper against the model
#
# {glue:md}`scorecard-opening:myst`
#
# One row per claim of the paper (B1 … X1). The verdicts are computed, not typed: each row
# runs (or reads from the cache) the sweeps of its chapter and applies the rule of its kind.
# Intervals are on the paper's axis $\omega = \omega_{ref}\,\omega_h^*$ with $\omega_{ref}$
# fitted to claim B1/B2's boundary only: the located fold where the period-4 orbit is
# born. Each row also says how stable its verdict is over a design of numerical settings
# (the stability study, `make stability`: grid, transient, section points, step, split
# step, initial states) and across a band of axis scales ({ref}`sec-scorecard-axis`); a
# verdict is "settled" where at least 90% of the settings that ran agree.

# %% tags=["parameters", "hide-input"]
quick = False

# %% tags=["hide-input"]
from gearmodel.paper import chapters, claims, figures, readings, stability
from gearmodel.paper.claims import axis_band, explain, report
from gearmodel.viz import glue

run = chapters.check("08_scorecard", globals())

# %% tags=["remove-output"]
inputs = claims.Inputs(quick)
verdicts = claims.evaluate(quick, inputs=inputs)
changed = claims.before(inputs, verdicts)          # the verdicts under V1 that differ
glue.text("scorecard-opening", report.opening(verdicts))
glue.text("scorecard-version", report.version_text(claims.BOOK, claims.V1, changed))

# %% [markdown]
# (sec-scorecard-glance)=
# ## At a glance
#
# One row per diagram the claims are judged on. In each row the bottom strip is the regime
# the model finds at each grid frequency; above it, on the same axis, each box is an
# interval the paper makes a claim about (its id, e.g. B2, and what the paper claims
# there), coloured by the verdict on that part of the claim: ✔ reproduced,
# ≈ reproduced qualitatively, ✘ not reproduced. Claims about no interval of a diagram
# (amplitudes, spectra, noise) are listed under the rows; every claim is in the table
# below ({numref}`tab-scorecard`). The book's first page shows the same picture.

# %% tags=["remove-output"]
fig = figures.scorecard(verdicts)
fig.savefig("scorecard.png")        # also on the book's first page
glue.figure("fig-scorecard", fig, report.scorecard_caption(verdicts))
glue.table("tab-scorecard-tally", claims.tally_table(verdicts).data)

# %% [markdown]
# ```{glue:figure} fig-scorecard
# :name: fig-scorecard
# :alt: Rows of regime strips against the frequency, with the paper's claimed intervals as boxes coloured by verdict
#
# {glue:md}`fig-scorecard-caption:myst`
# ```
#
# :::{table} The verdicts on the paper's claims, counted
# :name: tab-scorecard-tally
#
# ```{glue:md} tab-scorecard-tally
# :format: myst
# ```
# :::

# %% [markdown]
# (sec-scorecard-axis)=
# ## The verdicts against the axis
#
# The paper never says how its $\omega$ relates to the model's $\omega_h^*$, so the scale
# $\omega_{ref}$ of the axis is itself uncertain. It is fitted to one located event, the
# fold where the model's period-4 orbit is born, mapped onto the paper's 163.3; other
# pairings of the paper's named boundaries with located events of the same nature give
# other scales. {numref}`fig-scorecard-axis` judges every claim again at every scale of
# that band (the diagrams are in $\omega_h^*$: only their paper axis moves).
# {glue:md}`scorecard-axis-text:myst`

# %% tags=["remove-output"]
axis_verdicts, band = axis_band.evaluate(quick, inputs=inputs)
glue.figure("fig-scorecard-axis", axis_band.figure(axis_verdicts, band),
            axis_band.caption(axis_verdicts, band))
glue.text("scorecard-axis-text", axis_band.summary(axis_verdicts, band))

# %% [markdown]
# ```{glue:figure} fig-scorecard-axis
# :name: fig-scorecard-axis
# :alt: One row per claim, the axis scale omega_ref along x, each cell coloured by the claim's verdict at that scale
#
# {glue:md}`fig-scorecard-axis-caption:myst`
# ```

# %% [markdown]
# (sec-scorecard-rules)=
# ## The rules
#
# The rules were written before the full-resolution results, with one exception, said
# here: the "structure" rule of R3 was first the noise standard deviation over the
# structure size (>= 0.2 for "qualitatively"); after looking at {numref}`fig-paper-48` we
# restated it as the width of the 95% noise band (4 sd), which measures what the eye sees.
# R3's row in {numref}`tab-scorecard` gives its verdict under both forms. The rules are
# versioned: {glue:md}`scorecard-version:myst` The rules by kind of claim are in
# {numref}`tab-scorecard-rules`.

# %% tags=["hide-input", "remove-output"]
glue.table("tab-scorecard-rules", claims.rules_table().data)

# %% [markdown]
# :::{table} The rule of each kind of claim
# :name: tab-scorecard-rules
#
# ```{glue:md} tab-scorecard-rules
# :format: myst
# ```
# :::

# %% [markdown]
# (sec-scorecard-claims)=
# ## The claims
#
# The fifth and sixth columns of {numref}`tab-scorecard` read each claim against the
# bifurcation scenario of {ref}`the scenario chapter <ch-scenario>`: what the model does
# where the claim is made — which branch of periodic orbits is stable there, which fold,
# period doubling, Neimark–Sacker point or grazing bounds it, whether a torus locks — and,
# for each claim not reproduced, what the model would need for it to hold. Every number is
# computed (the branches, rotation numbers and locked windows come from the results cache).
# The last column is the settled verdict of {ref}`the readings chapter <ch-readings>`'s
# search over the paper's readings: whether any reading in the searched space makes the
# claim hold. The verdicts are counted in {numref}`tab-scorecard-tally`.
#
# ::::{dropdown} The table of the claims, one row per claim
# :::{table} Every claim of the paper: its verdict, what the model computes and does there, what the claim would need, and the verdict under other readings
# :name: tab-scorecard
#
# ```{glue:md} tab-scorecard
# :format: myst
# ```
# :::
# ::::

# %% tags=["nbval-check", "hide-input", "remove-output"]
# NBVAL_CHECK_OUTPUT
facts = explain.facts(quick, inputs.ref)
others = readings.scorecard_column(readings.load(readings.COMMITTED))
glue.table("tab-scorecard", claims.markdown(
    verdicts, explain.explain(verdicts, facts), others, before=changed,
    stability=stability.table(), axis=axis_verdicts).data)

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(claims.verdict_text(verdicts), end="")

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(explain.fact_lines(facts), end="")
