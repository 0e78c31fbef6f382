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
# (ch-baseline)=
# # Baseline: the system without perturbation (the paper's section 3.1, figures 6–12)
#
# {glue:md}`baseline-opening:myst`
#
# The paper's first result {cite}`zhang2021braiding`: the bifurcation diagram of
# $x_{10}=\dot\delta$ against its frequency axis $\omega$ (the paper's figure 6a), the
# maximal Lyapunov exponent (6b), and phase trajectories with Poincaré maps at six
# frequencies (the paper's figures 7–12). Everything here is computed with the parameters
# of this run, by default the paper's values and the recommended readings of the model
# page (the captions say which were changed); the frequency axis is the paper's
# $\omega = \omega_{ref}\,\omega_h^*$ with $\omega_{ref}$ fitted below.

# %% tags=["parameters", "hide-input"]
quick = False          # True: a coarse grid and short runs, for a fast look
k_w = 0.0              # temperature term of the mesh stiffness
bearing = 1.1          # bearing stiffness ratio (not given in the paper; model page)
e_v = 0.05             # transmission error amplitude e_v*
sampling = "exact"     # "exact" (step T/ceil(T/0.05)) or "nearest" (fixed h, as printed)
n_omega = None         # frequencies of the diagrams (None: 1051, or 106 with quick)
n_transient = None     # transient mesh periods (None: 2000, or 600 with quick)
n_points = None        # section points per frequency (None: 64, or 32 with quick)

# %% tags=["hide-input"]
import gearmodel as gm
from gearmodel.paper import captions, chapters, claims, figures, model_readings, study, summaries
from gearmodel.viz import glue, plotting

run = chapters.check("01_baseline", globals())
plotting.use()
p = gm.GearParams.paper(k_w=k_w, bearing=bearing, e_v=e_v, sampling=sampling)
S = study.settings(quick, n_omega=n_omega, n_transient=n_transient, n_points=n_points)
SS = study.settings(quick, "sensitivity")
model_readings.glue_refs(axis="omega_axis", bearing="bearing", ev="e_v", eta="eta_h",
                         signs=("mesh_sign", "eccentric"))

# %% [markdown]
# ## The frequency axis
#
# The paper never says how its $\omega$ relates to the dimensionless mesh frequency
# $\omega_h^*$ of equations (10)–(19) ({glue:md}`reading-axis:myst`). We compute in
# $\omega_h^*$ and map the axis linearly: $\omega_{ref}$ maps the fold where the model's
# period-4 orbit is born (the paper's "four periodic points", claim B2), located by
# continuation in {ref}`the scenario chapter <ch-scenario>`, onto the paper's 163.3. A grid
# cell would place that birth only to the grid's spacing and to the basin the sweep lands
# in. One number is fitted; every other boundary is then a prediction, and
# {ref}`the scorecard <sec-scorecard-axis>` judges every claim across a band of scales.

# %%
ref = study.omega_ref(quick)
d = study.diagram("baseline", S, params=p, omega_ref=ref)
_, w4, _ = study.grid_cell_omega_ref(d)

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(summaries.axis_text(ref, w4, p.omega_ref))

# %% [markdown]
# ## The paper's figure 6: bifurcation diagram and maximal Lyapunov exponent

# %% tags=["remove-output"]
glue.figure("fig-paper-6", plotting.diagram_figure(d, ref, "bifurcation diagram of $x_{10}$",
                                                   study.CHAOS_THRESHOLD),
            captions.baseline_caption(k_w, run.paper_note("k_w"), p, S))
glue.table("tab-baseline-regimes", plotting.table(summaries.segment_rows(d)[:60],
                                                  ("from w", "to w", "regime")).data)
glue.text("baseline-segments", summaries.segments_summary(d, 60))

# %% [markdown]
# ```{glue:figure} fig-paper-6
# :name: fig-paper-6
# :alt: Bifurcation diagram of x10, maximal Lyapunov exponent and regimes against the frequency
#
# {glue:md}`fig-paper-6-caption:myst`
# ```
#
# The regimes the model finds, interval by interval on the paper's axis (runs of equal
# labels along the grid, {numref}`tab-baseline-regimes`).
# {glue:md}`baseline-segments:myst`
#
# ::::{dropdown} The regime intervals, in grid order
# :::{table} Regime intervals of the baseline diagram on the paper's axis
# :name: tab-baseline-regimes
#
# ```{glue:md} tab-baseline-regimes
# :format: myst
# ```
# :::
# ::::

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(summaries.baseline_text(d))
print(summaries.regimes_text(d, (110, 170, 200, 232, 243, 265)))

# %% [markdown]
# ## The paper's figures 7–12: phase trajectories and Poincaré maps
#
# Each figure shows (a) 20 mesh periods of the trajectory in the $(x_9, x_{10})$ plane after
# the transient and (b) 100 successive stroboscopic samples.

# %% tags=["remove-output"]
captions.glue_portraits(figures.portraits(7, p, ref, S.n_transient),
                         "w = {w} (w_h* = {w_h:.3f})", "w = {w} without random perturbation: "
                         "{regime}. Readings: {readings}", readings=study.readings(p))

# %% [markdown]
# ```{glue:figure} fig-paper-7
# :name: fig-paper-7
# :alt: Phase trajectory in the (x9, x10) plane and Poincaré map at w = 110
#
# {glue:md}`fig-paper-7-caption:myst`
# ```
#
# ```{glue:figure} fig-paper-8
# :name: fig-paper-8
# :alt: Phase trajectory in the (x9, x10) plane and Poincaré map at w = 170
#
# {glue:md}`fig-paper-8-caption:myst`
# ```
#
# ```{glue:figure} fig-paper-9
# :name: fig-paper-9
# :alt: Phase trajectory in the (x9, x10) plane and Poincaré map at w = 200
#
# {glue:md}`fig-paper-9-caption:myst`
# ```
#
# ```{glue:figure} fig-paper-10
# :name: fig-paper-10
# :alt: Phase trajectory in the (x9, x10) plane and Poincaré map at w = 232
#
# {glue:md}`fig-paper-10-caption:myst`
# ```
#
# ```{glue:figure} fig-paper-11
# :name: fig-paper-11
# :alt: Phase trajectory in the (x9, x10) plane and Poincaré map at w = 243
#
# {glue:md}`fig-paper-11-caption:myst`
# ```
#
# ```{glue:figure} fig-paper-12
# :name: fig-paper-12
# :alt: Phase trajectory in the (x9, x10) plane and Poincaré map at w = 265
#
# {glue:md}`fig-paper-12-caption:myst`
# ```

# %% [markdown]
# ## Sensitivity to the readings that matter most
#
# The bearing stiffness ratios are not given in the paper ({glue:md}`reading-bearing:myst`);
# the transmission error amplitude is listed as 0.05 but $e_v/b_c = 0.5$
# ({glue:md}`reading-ev:myst`); the mean mesh stiffness ratio may be 1.1 or 1.0
# ({glue:md}`reading-eta:myst`); the printed signs ({glue:md}`reading-signs:myst`). Each
# panel is the baseline diagram with one reading changed (a coarser grid). The panels are
# computed at the book's values, whatever the parameters of this run: each is labelled
# with what it changes.

# %% tags=["remove-output"]
cases = ["baseline", "bearing_0.8", "bearing_1.5", "ev_0.5", "mesh_mean_1.0",
         "literal_signs"]
diagrams = study.diagrams(cases, SS, omega_ref=ref)
glue.figure("fig-baseline-sensitivity", plotting.small_multiples(
    diagrams, study.descriptions(cases), ref), "The diagram of {numref}`fig-paper-6`(a) under "
    "other readings of the paper's gaps, on the same fitted axis.")
columns = ("first period-4", "first chaos", "last chaos", "diverged")
summary = study.summary(diagrams, columns)
glue.table("tab-baseline-sensitivity", plotting.table(summary, ("case",) + columns).data)
glue.text("baseline-opening", summaries.baseline_opening(
    d, ref, w4, list(zip(study.descriptions(cases), diagrams))))

# %% [markdown]
# ```{glue:figure} fig-baseline-sensitivity
# :name: fig-baseline-sensitivity
# :alt: Six bifurcation diagrams of x10, one per reading of the paper's gaps
#
# {glue:md}`fig-baseline-sensitivity-caption:myst`
# ```
#
# :::{table} The baseline diagram under other readings of the paper's gaps
# :name: tab-baseline-sensitivity
#
# ```{glue:md} tab-baseline-sensitivity
# :format: myst
# ```
# :::

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(summaries.rows_text(summary))

# %% [markdown]
# The signs as printed (last panel) diverge at every frequency: the printed sign of the
# mesh force in equation (11) is a negative stiffness ({ref}`the numerics chapter
# <ch-numerics>` shows the growth rate).

# %% [markdown]
# ## The paper's claims for this section

# %% tags=["remove-output"]
glue.table("tab-baseline-claims", claims.markdown(claims.evaluate(
    quick, sections=("3.1",), ran=run.values)).data)

# %% [markdown]
# :::{table} The paper's claims of section 3.1 against the model
# :name: tab-baseline-claims
#
# ```{glue:md} tab-baseline-claims
# :format: myst
# ```
# :::
