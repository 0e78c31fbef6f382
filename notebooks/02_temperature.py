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
# (ch-temperature)=
# # The temperature term $k_w$ (the paper's section 3.2, figures 13–20)
#
# {glue:md}`temperature-opening:myst`
#
# The nomenclature calls $k_w$ "the amplitude of the time-varying stiffness fluctuation
# caused by temperature variation", but the formulas put it inside the cosine, as a phase:
# $\eta = 1 - (\varepsilon+\delta_\varepsilon)\cos[(\omega_h^*+\delta_\omega)t + k_w]$
# ({glue:md}`reading-kw:myst`). In the model only the stiffness's cosine would get the
# phase: the transmission error and the eccentric forcing keep theirs, so the phase reading
# moves the parametric excitation against the external one, which is not a shift of the
# time origin; the opening above states, from the two diagrams read as a phase, what that
# relative phase does to the regimes. The claims of this section are about a larger
# fluctuation amplitude, as the nomenclature says, so the book's default is the amplitude
# reading, $\eta = \eta_h[1 - (\varepsilon + k_w)\cos\omega_h^* t]$. The phase reading is
# shown beside it.

# %% tags=["parameters", "hide-input"]
quick = False          # True: the book's reduced resolution, for a fast look
k_w = 0.248            # the paper's figures 13-19
k_w_large = 0.32       # the paper's figure 20
kw_mode = "amplitude"  # or "phase" (the literal formula)
n_omega = None         # frequencies of the diagrams (None: 1051, or 106 with quick)
n_transient = None     # transient mesh periods (None: 2000, or 600 with quick)
n_points = None        # section points per frequency (None: 64, or 32 with quick)

# %% tags=["hide-input"]
import gearmodel as gm
from gearmodel.paper import captions, chapters, claims, figures, model_readings, study, summaries
from gearmodel.viz import glue, plotting

run = chapters.check("02_temperature", globals())
plotting.use()
p = gm.GearParams.paper(k_w=k_w, kw_mode=kw_mode)
p_large = gm.GearParams.paper(k_w=k_w_large, kw_mode=kw_mode)
S = study.settings(quick, n_omega=n_omega, n_transient=n_transient, n_points=n_points)
SS = study.settings(quick, "sensitivity")
ref = study.omega_ref(quick)
model_readings.glue_refs(kw="kw_phase")

# %%
base = study.diagram("baseline", S, omega_ref=ref)
d = study.diagram("kw_0.248", S, params=p, omega_ref=ref)
d_large = study.diagram("kw_0.32", S, params=p_large, omega_ref=ref)

# %% [markdown]
# ## The paper's figure 13: bifurcation diagram with the temperature term
#
# The paper's figure 13 uses $k_w = 0.248$; the diagram, its caption and the numbers below
# are computed with the parameter `k_w` of this run.

# %% tags=["remove-output"]
glue.figure("fig-paper-13", plotting.diagram_figure(
    d, ref, f"bifurcation diagram, k_w = {k_w:g}", study.CHAOS_THRESHOLD),
    captions.paper_caption(13, f"Bifurcation diagram of $x_{{10}}$ (a) and maximal exponent "
                            f"(b) with k_w = {k_w:g}{run.paper_note('k_w')}. Readings: "
                            + study.readings(p, S)))

# %% [markdown]
# ```{glue:figure} fig-paper-13
# :name: fig-paper-13
# :alt: Bifurcation diagram of x10 and maximal Lyapunov exponent with the temperature term
#
# {glue:md}`fig-paper-13-caption:myst`
# ```

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
named = (("k_w = 0", base), (f"k_w = {k_w:g}", d), (f"k_w = {k_w_large:g}", d_large))
print(summaries.amplitude_text(named))

# %% [markdown]
# ## The paper's figures 14–19: phase trajectories and Poincaré maps

# %% tags=["remove-output"]
captions.glue_portraits(figures.portraits(14, p, ref, S.n_transient), "w = {w}, k_w = {k_w:g}",
                         "w = {w} and k_w = {k_w:g}{note} without random perturbation: "
                         "{regime}.", k_w=k_w, note=run.paper_note("k_w"))

# %% [markdown]
# ```{glue:figure} fig-paper-14
# :name: fig-paper-14
# :alt: Phase trajectory in the (x9, x10) plane and Poincaré map at w = 110 with the temperature term
#
# {glue:md}`fig-paper-14-caption:myst`
# ```
#
# ```{glue:figure} fig-paper-15
# :name: fig-paper-15
# :alt: Phase trajectory in the (x9, x10) plane and Poincaré map at w = 170 with the temperature term
#
# {glue:md}`fig-paper-15-caption:myst`
# ```
#
# ```{glue:figure} fig-paper-16
# :name: fig-paper-16
# :alt: Phase trajectory in the (x9, x10) plane and Poincaré map at w = 192 with the temperature term
#
# {glue:md}`fig-paper-16-caption:myst`
# ```
#
# ```{glue:figure} fig-paper-17
# :name: fig-paper-17
# :alt: Phase trajectory in the (x9, x10) plane and Poincaré map at w = 214 with the temperature term
#
# {glue:md}`fig-paper-17-caption:myst`
# ```
#
# ```{glue:figure} fig-paper-18
# :name: fig-paper-18
# :alt: Phase trajectory in the (x9, x10) plane and Poincaré map at w = 234 with the temperature term
#
# {glue:md}`fig-paper-18-caption:myst`
# ```
#
# ```{glue:figure} fig-paper-19
# :name: fig-paper-19
# :alt: Phase trajectory in the (x9, x10) plane and Poincaré map at w = 240 with the temperature term
#
# {glue:md}`fig-paper-19-caption:myst`
# ```

# %% [markdown]
# ## The paper's figure 20: a larger temperature term
#
# The paper's figure 20 uses $k_w = 0.32$; here the parameter `k_w_large` of this run.

# %% tags=["remove-output"]
glue.figure("fig-paper-20", plotting.diagram_figure(
    d_large, ref, f"bifurcation diagram, k_w = {k_w_large:g}", study.CHAOS_THRESHOLD),
    captions.paper_caption(20, f"As {{numref}}`fig-paper-13` with k_w = {k_w_large:g}"
                            f"{run.paper_note('k_w_large')}. Readings: "
                            + study.readings(p_large, S)))

# %% [markdown]
# ```{glue:figure} fig-paper-20
# :name: fig-paper-20
# :alt: Bifurcation diagram of x10 and maximal Lyapunov exponent with a larger temperature term
#
# {glue:md}`fig-paper-20-caption:myst`
# ```

# %% [markdown]
# ## $k_w$ as a phase (the literal formula)
#
# With $k_w$ inside the cosine only the stiffness's phase moves; the transmission error and
# the eccentric forcing keep theirs. The two diagrams below are compared with the
# baseline's on the same grid in the chapter's opening (the share of frequencies with the
# baseline's regime, the chaotic fractions).

# %% tags=["remove-output", "nbval-check-output"]
diagrams = study.diagrams(("kw_0.248_phase", "kw_0.32_phase"), SS, omega_ref=ref,
                          params=(p.replace(kw_mode="phase"), p_large.replace(kw_mode="phase")))
titles = (f"k_w = {k_w:g} as a phase (literal formula)",
          f"k_w = {k_w_large:g} as a phase (literal formula)")
glue.figure("fig-temperature-phase", plotting.small_multiples(diagrams, titles, ref),
            f"{{numref}}`fig-paper-13`(a) and {{numref}}`fig-paper-20`(a) with k_w = {k_w:g} "
            f"and {k_w_large:g} read as a phase{run.paper_note('k_w', 'k_w_large')}.")
rows = study.summary(diagrams, ("first chaos", "last chaos", "chaotic fraction"),
                     names=(f"kw_{k_w:g}_phase", f"kw_{k_w_large:g}_phase"))
glue.text("temperature-opening", summaries.temperature_opening(
    kw_mode, named, zip((f"k_w = {k_w:g}", f"k_w = {k_w_large:g}"), diagrams), SS))

# %% [markdown]
# ```{glue:figure} fig-temperature-phase
# :name: fig-temperature-phase
# :alt: Two bifurcation diagrams of x10 with the temperature term read as a phase
#
# {glue:md}`fig-temperature-phase-caption:myst`
# ```

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(summaries.rows_text(rows))

# %% [markdown]
# ## The paper's claims for this section

# %% tags=["remove-output"]
glue.table("tab-temperature-claims", claims.markdown(claims.evaluate(
    quick, sections=("3.2",), ran=run.values)).data)

# %% [markdown]
# :::{table} The paper's claims of section 3.2 against the model
# :name: tab-temperature-claims
#
# ```{glue:md} tab-temperature-claims
# :format: myst
# ```
# :::
