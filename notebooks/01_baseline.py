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
# # Baseline: the system without perturbation (section 3.1, figures 6–12)
#
# The paper's first result: the bifurcation diagram of $x_{10}=\dot\delta$ against its
# frequency axis $\omega$ (figure 6a), the maximal Lyapunov exponent (6b), and phase
# trajectories with Poincaré maps at six frequencies (figures 7–12). Everything here is
# computed with the parameters of this run, by default the paper's values and the
# recommended readings of the model page (the captions say which were changed); the
# frequency axis is the paper's $\omega = \omega_{ref}\,\omega_h^*$ with $\omega_{ref}$
# fitted below.

# %% tags=["parameters", "hide-input"]
quick = False          # True: a coarse grid and short runs, for a fast look
k_w = 0.0              # temperature term of the mesh stiffness
bearing = 1.1          # bearing stiffness ratio (not given in the paper; model note 4)
e_v = 0.05             # transmission error amplitude e_v*
sampling = "exact"     # "exact" (h = T/ceil(T/0.05)) or "nearest" (fixed h, as printed)
n_omega = None         # frequencies of the diagrams (None: 1051, or 106 with quick)
n_transient = None     # transient mesh periods (None: 2000, or 600 with quick)
n_points = None        # section points per frequency (None: 64, or 32 with quick)

# %% tags=["hide-input"]
import gearmodel as gm
from gearmodel.paper import chapters, claims, figures, study, summaries
from gearmodel.viz import plotting
from gearmodel.viz import figures as draw

run = chapters.check("01_baseline", globals())
plotting.use()
p = gm.GearParams.paper(k_w=k_w, bearing=bearing, e_v=e_v, sampling=sampling)
S = study.settings(quick, n_omega=n_omega, n_transient=n_transient, n_points=n_points)
SS = study.settings(quick, "sensitivity")

# %% [markdown]
# ## The frequency axis
#
# The paper never says how its $\omega$ relates to the dimensionless mesh frequency
# $\omega_h^*$ of equations (10)–(19) (model note 23). We compute in $\omega_h^*$ and map
# the axis linearly: $\omega_{ref}$ is fitted so that the model's first period-4 orbit
# (the paper's "four periodic points", claim B2) falls on the paper's 163.3. One number is
# fitted; every other boundary is then a prediction.

# %%
ref = study.omega_ref(quick)
d = study.diagram("baseline", S, params=p, omega_ref=ref)
fit_here, w4 = study.fit_omega_ref(d)

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(summaries.axis_text(ref, w4, p.omega_ref))

# %% [markdown]
# ## Figure 6: bifurcation diagram and maximal Lyapunov exponent

# %%
plotting.diagram_figure(d, ref, "bifurcation diagram of $x_{10}$", study.CHAOS_THRESHOLD)
draw.show_with_caption("6", "(a) Stroboscopic samples of $x_{10}$ at $t = kT$ (mesh period "
                       "$T = 2\\pi/\\omega_h^*$), every frequency started from the paper's initial "
                       "state; (b) maximal Lyapunov exponent (Benettin); bottom: regime by "
                       f"frequency. No perturbation, k_w = {k_w:g}{run.paper_note('k_w')}. "
                       "Readings: " + study.readings(p, S))

# %% [markdown]
# The regimes the model finds, interval by interval on the paper's axis (the first 60 runs
# of equal labels along the grid):

# %%
plotting.table(summaries.segment_rows(d)[:60], ("from w", "to w", "regime"))

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(summaries.baseline_text(d))
print(summaries.regimes_text(d, (110, 170, 200, 232, 243, 265)))

# %% [markdown]
# ## Figures 7–12: phase trajectories and Poincaré maps
#
# Each figure shows (a) 20 mesh periods of the trajectory in the $(x_9, x_{10})$ plane after
# the transient and (b) 100 successive stroboscopic samples.

# %%
draw.show_portraits(figures.portraits(7, p, ref, S.n_transient), "w = {w} (w_h* = {w_h:.3f})",
                    "w = {w} without random perturbation: {regime} ({status}). Readings: "
                    "{readings}", readings=study.readings(p))

# %% [markdown]
# ## Sensitivity to the readings that matter most
#
# The bearing stiffness ratios are not given in the paper (note 4); the transmission error
# amplitude is listed as 0.05 but $e_v/b_c = 0.5$ (note 10); the mean mesh stiffness ratio
# may be 1.1 or 1.0 (note 3); the printed signs (note 2, 8). Each panel is the baseline
# diagram with one reading changed (a coarser grid). The panels are computed at the book's
# values, whatever the parameters of this run: each is labelled with what it changes.

# %%
cases = ["baseline", "bearing_0.8", "bearing_1.5", "ev_0.5", "mesh_mean_1.0",
         "literal_signs"]
diagrams = study.diagrams(cases, SS, omega_ref=ref)
plotting.small_multiples(diagrams, study.descriptions(cases), ref)
columns = ("first period-4", "first chaos", "last chaos", "diverged")
summary = study.summary(diagrams, columns)
draw.show_with_caption("6 (sensitivity)", "The diagram of figure 6(a) under other readings of "
                       "the paper's gaps, on the same fitted axis.")

# %% tags=["hide-input"]
plotting.table(summary, ("case",) + columns)

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(summaries.rows_text(summary))

# %% [markdown]
# The signs as printed (last panel) diverge at every frequency: the printed sign of the
# mesh force in equation (11) is a negative stiffness (chapter 6 shows the growth rate).

# %% [markdown]
# ## The paper's claims for this section

# %%
claims.markdown(claims.evaluate(quick, sections=("3.1",), ran=run.values))
