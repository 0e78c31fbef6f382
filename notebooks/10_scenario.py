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
# # The bifurcation scenario
#
# The paper, and chapters 1–4 after it, read the dynamics off brute-force sweeps: every
# frequency started from one initial state, the section points counted. That says *how
# many* points a run ends on, not *which orbit* it is or *why* it changes. The field's
# standard (Kahraman & Singh 1990, Theodossiades & Natsiavas 2000, Mason & Piiroinen 2009
# for gear pairs with backlash) is to follow the periodic orbits themselves and to name
# every transition by its Floquet multipliers: a **fold** (a multiplier +1: the branch
# turns, the state jumps, with hysteresis between two folds), a **period doubling**
# (−1), a **Neimark–Sacker** point (a complex pair leaves the unit circle: a torus is
# born) and a **grazing** (the orbit touches a clearance boundary: the mesh loses or
# regains contact).
#
# **Method.** The period-1 orbits are continued in $\omega_h^*$ by pseudo-arclength
# (`gm.continuation`, shooting over the mesh-period map with the RK4 steps split at the
# ten dead-zone boundaries, so the multipliers keep fourth order); the basins of
# attraction at one frequency between the folds (`gm.basins`) find the attractors that
# coexist there, and every one of period $q > 1$ is continued as a period-$q$ branch;
# sweeps that carry the state from one frequency to the next (`gm.sweep_carried`) show
# the hysteresis; the rotation number (`gm.rotation_numbers`: the runs of all the
# frequencies together on the ensemble lanes) measures how the points turn on the torus. The paper's axis is $\omega = \omega_{ref}\,\omega_h^*$ with the
# model's default $\omega_{ref}$ (`GearParams.omega_ref`).

# %% tags=["parameters", "hide-input"]
quick = False             # True: the book's reduced resolution, for a fast look
w_basins = 1.7            # w_h* of the basin picture (between the folds)
n_grid = None             # basin grid per side (None: 80, or 24 with quick)

# %% tags=["hide-input"]
import matplotlib.pyplot as plt
from IPython.display import Markdown

import gearmodel as gm
from gearmodel.paper import chapters, scenario, study
from gearmodel.viz import plotting

run = chapters.check("10_scenario", globals())
plotting.use()
p = gm.GearParams.paper()
ref = p.omega_ref
S = scenario.settings(quick, grid=n_grid)
sc = scenario.compute(p, S, omega_basins=w_basins)
rows = scenario.transitions(sc, ref)
d = study.diagram("baseline", study.settings(quick), lyapunov=False, params=p)

# %% [markdown]
# ## Figure 6a with the branches
#
# The grey points are the brute-force diagram of chapter 1 (figure 6a); over them the
# continued branches, solid where the orbit is stable and dashed where it is not, and
# every transition marked and labelled as in the table below. Panel (b) shows the
# sweeps that carry the state: up (increasing frequency) and down.

# %%
fig = scenario.scenario_figure(sc, d.bif, ref)
plt.show()
plotting.caption("S1", scenario.scenario_caption(sc, d.bif, S, w_basins))

# %% [markdown]
# ## Every transition on the range

# %% tags=["hide-input"]
plotting.table(*scenario.transitions_table(rows))

# %% [markdown]
# **Table S1.** The transitions on the range, by frequency (the labels of figure S1); the
# kinds found, and what each means:

# %% tags=["hide-input"]
plotting.table(*scenario.meanings_table(rows))

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(scenario.transitions_text(rows))

# %% [markdown]
# ## The torus past the Neimark–Sacker point

# %%
fig = scenario.rotation_figure(sc, ref, scenario.ns_turns(rows))
plt.show()
plotting.caption("S2", scenario.rotation_caption(sc, S))

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(scenario.rotations_text(sc, ref))

# %% [markdown]
# ## Locked windows on the torus
#
# On an invariant circle the rotation number is constant at a rational p/q over an
# interval of frequencies where the circle carries a stable period-q orbit (a locked
# window, an Arnold tongue crossed); a "4-point" or "9-point" band could come from a 1:4
# or 2:9 window. The scan below looks for them on the torus side of both
# Neimark–Sacker points.

# %% tags=["hide-input"]
Markdown(scenario.locking_markdown(sc, rows, ref))

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(scenario.windows_text(sc, ref))

# %% [markdown]
# ## Coexisting attractors between the folds

# %%
fig = scenario.basin_figure(sc, ref)
plt.show()
plotting.caption("S3", scenario.basin_caption(S, w_basins, ref))

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(scenario.attractors_text(sc))

# %% tags=["hide-input"]
Markdown(scenario.claims_markdown(sc, rows, d.bif, ref, w_basins))

# %% [markdown]
# ## Figures 13a, 22a and 32a with their branches
#
# The same continuation on the cases of chapters 2–4: the temperature term
# $k_w = 0.248$ (figure 13a), Coulomb friction (22a) and smoothed Coulomb friction (32a),
# friction switching with the mesh (passage time 0, as the claims are judged; the
# continuation needs a forcing periodic with the mesh).

# %%
CASES = (("kw_0.248", "13a"), ("coulomb", "22a"), ("smoothed", "32a"))
panels, case_rows = scenario.case_branches(CASES, quick, ref)
fig = scenario.cases_figure(panels, ref)
plt.show()
plotting.caption("S4", scenario.CASES_CAPTION)

# %% tags=["hide-input"]
plotting.table(*scenario.cases_table(CASES, case_rows))

# %% [markdown]
# **Table S2.** The transitions of the period-1 branches of figure S4.

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(scenario.cases_text(CASES, case_rows))
