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
# # The temperature term $k_w$ (section 3.2, figures 13–20)
#
# The nomenclature calls $k_w$ "the amplitude of the time-varying stiffness fluctuation
# caused by temperature variation", but the formulas put it inside the cosine, as a phase:
# $\eta = 1 - (\varepsilon+\delta_\varepsilon)\cos[(\omega_h^*+\delta_\omega)t + k_w]$
# (model note 7). A phase shift of a periodic excitation cannot change the dynamics' regime
# (it only moves the time origin), so the claims of this section only make sense for the
# amplitude reading, $\eta = \eta_h[1 - (\varepsilon + k_w)\cos\omega_h^* t]$, which is our
# default. The phase reading is shown beside it.

# %% tags=["parameters", "hide-input"]
quick = False          # True: the book's reduced resolution, for a fast look
k_w = 0.248            # figures 13-19
k_w_large = 0.32       # figure 20
kw_mode = "amplitude"  # or "phase" (the literal formula)
n_omega = None         # frequencies of the diagrams (None: 1051, or 106 with quick)
n_transient = None     # transient mesh periods (None: 2000, or 600 with quick)
n_points = None        # section points per frequency (None: 64, or 32 with quick)

# %% tags=["hide-input"]
import gearmodel as gm
from gearmodel.paper import chapters, claims, figures, study, summaries
from gearmodel.viz import plotting
from gearmodel.viz import figures as draw

run = chapters.check("02_temperature", globals())
plotting.use()
p = gm.GearParams.paper(k_w=k_w, kw_mode=kw_mode)
p_large = gm.GearParams.paper(k_w=k_w_large, kw_mode=kw_mode)
S = study.settings(quick, n_omega=n_omega, n_transient=n_transient, n_points=n_points)
SS = study.settings(quick, "sensitivity")
ref = study.omega_ref(quick)

# %%
base = study.diagram("baseline", S, omega_ref=ref)
d = study.diagram("kw_0.248", S, params=p, omega_ref=ref)
d_large = study.diagram("kw_0.32", S, params=p_large, omega_ref=ref)

# %% [markdown]
# ## Figure 13: bifurcation diagram with the temperature term
#
# The paper's figure 13 uses $k_w = 0.248$; the diagram, its caption and the numbers below
# are computed with the parameter `k_w` of this run.

# %%
plotting.diagram_figure(d, ref, f"bifurcation diagram, k_w = {k_w:g}", study.CHAOS_THRESHOLD)
draw.show_with_caption("13", f"Bifurcation diagram of $x_{{10}}$ (a) and maximal exponent (b) with "
                       f"k_w = {k_w:g}{run.paper_note('k_w')}. Readings: " + study.readings(p, S))

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(summaries.amplitude_text((("k_w = 0", base), (f"k_w = {k_w:g}", d),
                                (f"k_w = {k_w_large:g}", d_large))))

# %% [markdown]
# ## Figures 14–19: phase trajectories and Poincaré maps

# %%
draw.show_portraits(figures.portraits(14, p, ref, S.n_transient), "w = {w}, k_w = {k_w:g}",
                    "w = {w} and k_w = {k_w:g}{note} without random perturbation: {regime} "
                    "({status}).", k_w=k_w, note=run.paper_note("k_w"))

# %% [markdown]
# ## Figure 20: a larger temperature term
#
# The paper's figure 20 uses $k_w = 0.32$; here the parameter `k_w_large` of this run.

# %%
plotting.diagram_figure(d_large, ref, f"bifurcation diagram, k_w = {k_w_large:g}",
                        study.CHAOS_THRESHOLD)
draw.show_with_caption("20", f"As figure 13 with k_w = {k_w_large:g}"
                       f"{run.paper_note('k_w_large')}. Readings: "
                       + study.readings(p_large, S))

# %% [markdown]
# ## $k_w$ as a phase (the literal formula)
#
# With $k_w$ inside the cosine the diagram is that of $k_w = 0$ up to the transient: the
# excitation is the same function of time shifted by $k_w/\omega_h^*$, and only the fixed
# initial state sees the shift (coexisting attractors can then be picked differently).

# %%
diagrams = study.diagrams(("kw_0.248_phase", "kw_0.32_phase"), SS, omega_ref=ref,
                          params=(p.replace(kw_mode="phase"), p_large.replace(kw_mode="phase")))
plotting.small_multiples(diagrams, (f"k_w = {k_w:g} as a phase (literal formula)",
                                    f"k_w = {k_w_large:g} as a phase (literal formula)"), ref)
rows = study.summary(diagrams, ("first chaos", "last chaos", "chaotic fraction"),
                     names=(f"kw_{k_w:g}_phase", f"kw_{k_w_large:g}_phase"))
draw.show_with_caption("13/20 (phase reading)", f"Figures 13(a) and 20(a) with k_w = {k_w:g} and "
                       f"{k_w_large:g} read as a phase{run.paper_note('k_w', 'k_w_large')}.")

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(summaries.rows_text(rows))

# %% [markdown]
# ## The paper's claims for this section

# %%
claims.markdown(claims.evaluate(quick, sections=("3.2",), ran=run.values))
