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
# (ch-scenario)=
# # The bifurcation scenario
#
# {glue:md}`scenario-lead:myst`
#
# The paper, and the {ref}`baseline <ch-baseline>`, {ref}`temperature <ch-temperature>`,
# {ref}`Coulomb <ch-coulomb>` and {ref}`smoothed-friction <ch-smoothed>` chapters after it,
# read the dynamics off brute-force sweeps: every frequency started from one initial
# state, the section points counted. That says *how many* points a run ends on, not
# *which orbit* it is or *why* it changes. The field's standard (Kahraman & Singh 1990
# {cite}`kahraman1990`, Theodossiades & Natsiavas 2000 {cite}`theodossiades2000`, Mason &
# Piiroinen 2009 {cite}`mason2009` for gear pairs with backlash) is to follow the periodic
# orbits themselves and to name every transition by its Floquet multipliers
# {cite}`kuznetsov2004`: a **fold** (a multiplier +1: the branch turns, the state jumps,
# with hysteresis between two folds), a **period doubling** (−1), a **Neimark–Sacker**
# point (a complex pair leaves the unit circle: a torus is born) and a **grazing** (the
# orbit touches a clearance boundary: the mesh loses or regains contact)
# {cite}`dibernardo2008`.
#
# **Method.** The period-1 orbits are continued in $\omega_h^*$ by pseudo-arclength
# {cite}`keller1977` (`gm.continuation`, shooting over the mesh-period map with the RK4
# steps split at the ten dead-zone boundaries, so the multipliers keep fourth order); the
# basins of attraction at one frequency between the folds (`gm.basins`) find the
# attractors that coexist there, and every one of period $q > 1$ is continued as a
# period-$q$ branch; sweeps that carry the state from one frequency to the next
# (`gm.sweep_carried`) show the hysteresis; the rotation number (`gm.rotation_numbers`)
# measures how the points turn on the torus. The paper's axis is
# $\omega = \omega_{ref}\,\omega_h^*$ with the model's default $\omega_{ref}$
# (`GearParams.omega_ref`).

# %% tags=["parameters", "hide-input"]
quick = False             # True: the book's reduced resolution, for a fast look
w_basins = 1.7            # w_h* of the basin picture (between the folds)
n_grid = None             # basin grid per side (None: 80, or 24 with quick)

# %% tags=["hide-input"]
from IPython.display import Markdown

import gearmodel as gm
from gearmodel.paper import chapters, scenario, study
from gearmodel.viz import glue, plotting

run = chapters.check("10_scenario", globals())
plotting.use()
p, ref = gm.GearParams.paper(), gm.GearParams.paper().omega_ref
S = scenario.settings(quick, grid=n_grid)
sc = scenario.compute(p, S, omega_basins=w_basins)
rows = scenario.transitions(sc, ref)
d = study.diagram("baseline", study.settings(quick), lyapunov=False, params=p)
glue.text("scenario-lead", scenario.lead(scenario.chapter_facts(sc, rows, d.bif, ref)))

# %% [markdown]
# ## The paper's figure 6a with the branches
#
# In {numref}`fig-scenario-branch` the grey points are the brute-force diagram of the
# {ref}`baseline chapter <ch-baseline>` ({numref}`fig-paper-6`); over them the continued
# branches, solid where the orbit is stable and dashed where it is not, and every
# transition marked and labelled as in {numref}`tab-scenario-transitions`. Panel (b)
# shows the sweeps that carry the state: up (increasing frequency) and down.

# %% tags=["remove-output"]
fig = scenario.scenario_figure(sc, d.bif, ref)
glue.figure("fig-scenario-branch", fig, scenario.scenario_caption(sc, d.bif, S, w_basins))

# %% [markdown]
# ```{glue:figure} fig-scenario-branch
# :name: fig-scenario-branch
# :alt: Bifurcation diagram of x10 with the continued branches and their transitions; carried sweeps
#
# {glue:md}`fig-scenario-branch-caption:myst`
# ```
#
# ## Every transition on the range
#
# {numref}`tab-scenario-transitions` lists the transitions on the range, by frequency
# (the labels of {numref}`fig-scenario-branch`); {numref}`tab-scenario-meanings` says
# what each kind found means.

# %% tags=["remove-output"]
glue.table("tab-scenario-transitions", plotting.table(*scenario.transitions_table(rows)).data)
glue.table("tab-scenario-meanings", plotting.table(*scenario.meanings_table(rows)).data)

# %% [markdown]
# :::{table} The transitions on the range, by frequency
# :name: tab-scenario-transitions
#
# ```{glue:md} tab-scenario-transitions
# :format: myst
# ```
# :::
#
# :::{table} What each kind of transition found means
# :name: tab-scenario-meanings
#
# ```{glue:md} tab-scenario-meanings
# :format: myst
# ```
# :::

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(scenario.transitions_text(rows))

# %% [markdown]
# ## The exact map against the one-mesh-period surrogate
#
# The branches are continued on the map over the first mesh period; the eccentric terms
# make the forcing repeat only after 30 mesh periods. Every branch that holds a
# transition of the table is continued again over its whole interval on the exact map
# (over lcm(k, 30) mesh periods), by multiple shooting with one segment per mesh period:
# the corrector solves for the states at the start of every mesh period at once, so that
# its matrix holds one period's derivative per block instead of their product, which past
# the folds is too large for single shooting. Each transition is set against the exact
# branch's nearest one of the same kind ({numref}`tab-scenario-exact`).

# %% tags=["remove-output"]
exact = scenario.exact_events(p, rows, (sc.branch,) + sc.extra)
glue.table("tab-scenario-exact", plotting.table(*scenario.exact_table(exact, ref)).data)

# %% [markdown]
# :::{table} The transitions on the exact map and on the surrogate
# :name: tab-scenario-exact
#
# ```{glue:md} tab-scenario-exact
# :format: myst
# ```
# :::

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(scenario.exact_text(exact, ref))

# %% [markdown]
# ## The multipliers along the branches
#
# A branch is stable where every Floquet multiplier lies inside the unit circle.
# {numref}`fig-scenario-multipliers` draws the largest modulus $|\mu|$ along the period-1
# and the period-4 branches (of each branch's own map: over four mesh periods for the
# period-4 branch) with the unit circle $|\mu| = 1$, and marks every transition of
# {numref}`tab-scenario-transitions` at its critical multiplier.

# %% tags=["remove-output"]
fig = scenario.multiplier_figure(sc, rows, ref)
glue.figure("fig-scenario-multipliers", fig, scenario.MULTIPLIERS_CAPTION)

# %% [markdown]
# ```{glue:figure} fig-scenario-multipliers
# :name: fig-scenario-multipliers
# :alt: Largest Floquet multiplier modulus along the period-1 and period-4 branches against frequency
#
# {glue:md}`fig-scenario-multipliers-caption:myst`
# ```

# %% [markdown]
# ## The torus past the Neimark–Sacker point

# %% tags=["remove-output"]
fig = scenario.rotation_figure(sc, ref, scenario.ns_turns(rows))
glue.figure("fig-scenario-rotation", fig, scenario.rotation_caption(sc, S))

# %% [markdown]
# ```{glue:figure} fig-scenario-rotation
# :name: fig-scenario-rotation
# :alt: Rotation numbers past the Neimark-Sacker point and the section points of the torus
#
# {glue:md}`fig-scenario-rotation-caption:myst`
# ```

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(scenario.rotations_text(sc, ref))

# %% [markdown]
# ## Super- or subcritical: the Neimark–Sacker points
#
# At a supercritical Neimark–Sacker point the torus is born with zero amplitude that
# grows like $\sqrt{|\omega - \omega_{NS}|}$ on the unstable side, and no torus exists on
# the stable side; at a subcritical one an unstable torus collides with the orbit, the
# attractor jumps to something of finite size and a torus can persist on the stable
# side (hysteresis). Below, for each point: the slope of the amplitude (the mean
# distance of the settled runs' section points from the orbit) against the distance
# from the point, and runs started on the torus nearest the point, moved to the stable
# side.

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
Markdown(scenario.criticality_markdown(scenario.ns_criticality(sc, rows), ref))

# %% [markdown]
# (sec-scenario-locking)=
# ## Locked windows on the torus
#
# On an invariant circle the rotation number is constant at a rational p/q over an
# interval of frequencies where the circle carries a stable period-q orbit (a locked
# window, an Arnold tongue crossed {cite}`kuznetsov2004`); a "4-point" or "9-point" band
# could come from a 1:4 or 2:9 window. The scan below looks for them on the torus side of
# both Neimark–Sacker points.

# %% tags=["remove-output"]
scan, bands = scenario.locking_markdown(sc, rows, ref)
glue.text("scenario-locking-scan", scan)
glue.table("tab-scenario-windows", plotting.table(*scenario.windows_table(sc, ref)).data)
glue.text("scenario-locking-bands", bands)

# %% [markdown]
# ```{glue:md} scenario-locking-scan
# :format: myst
# ```
#
# :::{table} The locked windows of the scan
# :name: tab-scenario-windows
#
# ```{glue:md} tab-scenario-windows
# :format: myst
# ```
# :::
#
# ```{glue:md} scenario-locking-bands
# :format: myst
# ```

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(scenario.windows_text(sc, ref))

# %% [markdown]
# (sec-scenario-cascade)=
# ## The period-doubling cascade
#
# At a period doubling a multiplier passes through −1 and a branch of twice the period
# is born; switching onto it along the eigenvector of that multiplier
# {cite}`kuznetsov2004` and continuing it finds its own doubling, and so on. For a smooth
# map the ratios of successive intervals between doublings tend to Feigenbaum's
# constant 4.669. {numref}`tab-scenario-cascade` lists each branch, where it is born and
# doubles and where it is stable, against the windows of the same period in the
# {ref}`baseline chapter's <ch-baseline>` table.

# %% tags=["remove-output"]
cascade = scenario.cascade_facts(scenario.scenario_cascade(sc), d, ref)
glue.table("tab-scenario-cascade", plotting.table(*scenario.cascade_table(cascade)).data)

# %% [markdown]
# :::{table} The period-doubling cascade: each branch's birth, doubling and stable intervals
# :name: tab-scenario-cascade
#
# ```{glue:md} tab-scenario-cascade
# :format: myst
# ```
# :::

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
Markdown(scenario.cascade_text(cascade))

# %% [markdown]
# ## Coexisting attractors between the folds

# %% tags=["remove-output"]
fig = scenario.basin_figure(sc, ref)
glue.figure("fig-scenario-basins", fig, scenario.basin_caption(S, w_basins, ref))

# %% [markdown]
# ```{glue:figure} fig-scenario-basins
# :name: fig-scenario-basins
# :alt: Basins of attraction of the coexisting attractors over the initial delta and its velocity
#
# {glue:md}`fig-scenario-basins-caption:myst`
# ```

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(scenario.attractors_text(sc))

# %% [markdown]
# (sec-scenario-census)=
# ## The attractor census
#
# One basin picture shows the attractors at one frequency. The census repeats it at
# every frequency of a coarse grid over the coexistence region (from below the first
# fold to the torus side of the Neimark–Sacker point): the initial states are a seeded
# scrambled Halton set of $\delta$ and $\dot\delta$ values in the basin box
# ($\delta \in [0.5, 1.6]$, $\dot\delta \in [-0.6, 0.6]$; the other components those
# of the period-1 orbit), every attractor reached is named by its period and position,
# an aperiodic one by the sign of its largest Lyapunov exponent, and its basin share is
# the fraction of the states that reach it ({numref}`tab-scenario-census`,
# {numref}`fig-scenario-census`).

# %% tags=["remove-output"]
census = scenario.census_rows(*scenario.census_with_exponents(p, sc.branch), ref)
glue.table("tab-scenario-census", plotting.table(*scenario.census_table(census)).data)
glue.figure("fig-scenario-census", scenario.census_figure(census), scenario.CENSUS_CAPTION)

# %% [markdown]
# :::{table} The attractor census: every attractor at each frequency, with its basin share
# :name: tab-scenario-census
#
# ```{glue:md} tab-scenario-census
# :format: myst
# ```
# :::
#
# ```{glue:figure} fig-scenario-census
# :name: fig-scenario-census
# :alt: Basin shares of the attractor types at each census frequency
#
# {glue:md}`fig-scenario-census-caption:myst`
# ```

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
Markdown(scenario.census_text(census))

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
Markdown(scenario.claims_text(scenario.chapter_facts(sc, rows, d.bif, ref), w_basins))

# %% [markdown]
# ## The paper's figures 13a, 22a and 32a with their branches
#
# The same continuation on the cases of the {ref}`temperature <ch-temperature>`,
# {ref}`Coulomb <ch-coulomb>` and {ref}`smoothed-friction <ch-smoothed>` chapters: the
# temperature term $k_w = 0.248$ (the paper's figure 13a, {numref}`fig-paper-13`),
# Coulomb friction (22a, {numref}`fig-paper-22`) and smoothed Coulomb friction (32a,
# {numref}`fig-paper-32`), friction switching with the mesh (passage time 0, as the
# claims are judged; the continuation needs a forcing periodic with the mesh).
# {numref}`fig-scenario-cases` redraws them with their branches and
# {numref}`tab-scenario-cases` lists the transitions of the period-1 branches.

# %% tags=["remove-output"]
CASES = (("kw_0.248", "13a"), ("coulomb", "22a"), ("smoothed", "32a"))
panels, case_rows = scenario.case_branches(CASES, quick, ref)
glue.figure("fig-scenario-cases", scenario.cases_figure(panels, ref), scenario.CASES_CAPTION)
glue.table("tab-scenario-cases", plotting.table(*scenario.cases_table(CASES, case_rows)).data)

# %% [markdown]
# ```{glue:figure} fig-scenario-cases
# :name: fig-scenario-cases
# :alt: The paper's figures 13a, 22a and 32a redrawn with their continued period-1 branches
#
# {glue:md}`fig-scenario-cases-caption:myst`
# ```
#
# :::{table} The transitions of the period-1 branches of the redrawn figures
# :name: tab-scenario-cases
#
# ```{glue:md} tab-scenario-cases
# :format: myst
# ```
# :::

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(scenario.cases_text(CASES, case_rows))
