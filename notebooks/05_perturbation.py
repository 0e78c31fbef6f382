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
# (ch-perturbation)=
# # Random perturbations (the paper's section 3.4, figures 40–48)
#
# {glue:md}`perturbation-opening:myst`
#
# The paper adds $\delta_{px}, \delta_{py}, \delta_{gx}, \delta_{gy}$ (bearing damping),
# $\delta_{ch1-3}$ (mesh damping), $\delta_\varepsilon$ (stiffness ratio),
# $\delta_F^* \sim N(0, 0.001^2)$ (load) and $\delta_{\omega h}^* \sim N(0, 0.00005^2)$
# (frequency), but gives the standard deviation of the first eight only implicitly: we use
# 0.001 for each ({glue:md}`reading-noise:myst`). The time axis is cut into windows of
# length $\tau = T/\lceil T/0.05 \rceil$, the book's step; one value is drawn per window,
# from a fixed seed, and held over it, and every RK4 step reads the window its start lies
# in (how the draws are made: {doc}`12_computing`). The frequency perturbation integrates
# into the mesh phase. The noise is thus a process with correlation time $\tau$ that does
# not depend on the step: halving $h$ makes two steps read each draw, and at the book's
# step it is a fresh draw per step, as the paper's "per step" suggests. The scorecard's
# stability column judges R1–R3 again under $h/2$, a doubled transient, doubled section
# points and other initial states ({numref}`tab-stability-r` below).

# %% tags=["parameters", "hide-input"]
quick = False          # True: the book's reduced resolution, for a fast look
seed = 20240611        # seed of the random perturbations
sigma_F_small = 0.01   # the paper's figure 47
sigma_F_large = 0.12   # the paper's figure 48
n_omega = None         # frequencies of figures 47-48 (None: 1051, or 106 with quick)
n_transient = None     # transient mesh periods (None: 2000, or 600 with quick)
n_points = None        # section points per frequency (None: 64, or 32 with quick)

# %% tags=["hide-input"]
import gearmodel as gm
from gearmodel.paper import chapters, claims, figures, model_readings, study
from gearmodel.paper.stability import report as stability_report
from gearmodel.viz import glue, plotting
from gearmodel.paper import perturbation as ps
from gearmodel.paper import perturbation_text as ptext

run = chapters.check("05_perturbation", globals())
plotting.use()
p = gm.GearParams.paper_perturbed()
clean = gm.GearParams.paper()
S = study.settings(quick, n_omega=n_omega, n_transient=n_transient, n_points=n_points,
                   seed=seed)
ref = study.omega_ref(quick)
sigmas = (sigma_F_small, sigma_F_large)
glue.text("reading-noise", model_readings.ref("noise"))
glue.text("reading-dimensionless", model_readings.ref("dimensionless"))

# %% [markdown]
# (sec-perturbation-sections)=
# ## The paper's figures 40–44: phase trajectories and Poincaré maps with perturbation

# %% tags=["remove-output"]
ptext.glue_portraits(figures.portraits(40, p, ref, S.n_transient, seed, ps.SECTION_OMEGAS,
                                       clean),
                     "Phase trajectory (a) and Poincaré map (b) at w = {w} with random "
                     "perturbation (red, seed {seed}{note}) and the unperturbed section "
                     "(black +). Readings: {readings}", seed=seed,
                     note=run.paper_note("seed"), readings=study.readings(p))

# %% [markdown]
# ```{glue:figure} fig-paper-40
# :name: fig-paper-40
# :alt: Phase trajectory and Poincaré map of x9 and x10 at w = 110 with random perturbation
#
# {glue:md}`fig-paper-40-caption:myst`
# ```

# %% [markdown]
# ```{glue:figure} fig-paper-41
# :name: fig-paper-41
# :alt: Phase trajectory and Poincaré map of x9 and x10 at w = 200 with random perturbation
#
# {glue:md}`fig-paper-41-caption:myst`
# ```

# %% [markdown]
# ```{glue:figure} fig-paper-42
# :name: fig-paper-42
# :alt: Phase trajectory and Poincaré map of x9 and x10 at w = 232 with random perturbation
#
# {glue:md}`fig-paper-42-caption:myst`
# ```

# %% [markdown]
# ```{glue:figure} fig-paper-43
# :name: fig-paper-43
# :alt: Phase trajectory and Poincaré map of x9 and x10 at w = 238 with random perturbation
#
# {glue:md}`fig-paper-43-caption:myst`
# ```

# %% [markdown]
# ```{glue:figure} fig-paper-44
# :name: fig-paper-44
# :alt: Phase trajectory and Poincaré map of x9 and x10 at w = 285 with random perturbation
#
# {glue:md}`fig-paper-44-caption:myst`
# ```

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
sections = ps.compare_sections(quick, ref, seed)
print(ptext.sections_text(sections))

# %% [markdown]
# (sec-perturbation-spectra)=
# ## The paper's figures 45 and 46: power spectra of $x_{10}$ at $\omega = 175$
#
# The paper's "sampling frequency 1000" has no unit we can map (its time scale
# $\omega_n$ is not recoverable, {glue:md}`reading-dimensionless:myst`); we sample every RK4
# step, i.e. at $1/h$ per unit dimensionless time, and give frequencies in cycles per unit
# time.

# %% tags=["remove-output"]
sp = ps.spectra(quick, ref, seed)
ptext.glue_spectra(sp)

# %% [markdown]
# ```{glue:figure} fig-paper-45
# :name: fig-paper-45
# :alt: Power spectral density of x10 at w = 175 with random perturbation
#
# {glue:md}`fig-paper-45-caption:myst`
# ```
#
# ```{glue:figure} fig-paper-46
# :name: fig-paper-46
# :alt: Power spectral density of x10 at w = 175 without perturbation
#
# {glue:md}`fig-paper-46-caption:myst`
# ```

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(ptext.spectra_text(sp))

# %% [markdown]
# (sec-perturbation-load)=
# ## The paper's figures 47 and 48: load perturbation $\delta_F^*$

# %% tags=["remove-output"]
ptext.glue_noisy(ps.noisy_diagrams(S, ref, sigmas), sigmas, ref,
                 f" Seed {seed}{run.paper_note('sigma_F_small', 'sigma_F_large')}. "
                 "Readings: " + study.readings(ps.noisy_params(sigmas)[1], S))

# %% [markdown]
# ```{glue:figure} fig-paper-47
# :name: fig-paper-47
# :alt: Bifurcation diagram of x10 against the frequency with a small load perturbation
#
# {glue:md}`fig-paper-47-caption:myst`
# ```
#
# ```{glue:figure} fig-paper-48
# :name: fig-paper-48
# :alt: Bifurcation diagram of x10 against the frequency with a large load perturbation
#
# {glue:md}`fig-paper-48-caption:myst`
# ```

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
ratios = ps.structures(quick, sigmas, seed)
print(ptext.structure_text(quick, sigmas, seed, ratios))

# %% tags=["remove-output"]
glue.text("perturbation-opening", ptext.opening(sections, sp, sigmas, ratios))

# %% [markdown]
# (sec-perturbation-claims)=
# ## The paper's claims for this section
#
# :::{table} The paper's claims of its section 3.4 against the model
# :name: tab-perturbation-claims
#
# ```{glue:md} tab-perturbation-claims
# :format: myst
# ```
# :::

# %% tags=["remove-output"]
glue.table("tab-perturbation-claims",
           claims.markdown(claims.evaluate(quick, sections=("3.4",), ran=run.values)).data)

# %% [markdown]
# (sec-perturbation-stability)=
# ## The verdicts under the numerical settings
#
# The committed stability study (`make stability`, at the book's full resolution and
# seed, whatever the parameters of this run) judges R1–R3 again under each setting of
# its design ({numref}`tab-stability-r`): the perturbed sections and spectra at their
# fixed frequencies under half the step, twice the transient, twice the section points
# and other initial states, and the noisy diagrams of the paper's figures 47 and 48
# under the first three (from other initial states they are not run, for their cost;
# the grid and the split step do not apply to them).
# {glue:md}`tab-stability-r-text:myst`
#
# :::{table} The verdicts of R1–R3 under each setting of the stability study ("not run": the setting does not apply to the claim's measurement, or is left out for its cost)
# :name: tab-stability-r
#
# ```{glue:md} tab-stability-r
# :format: myst
# ```
# :::

# %% tags=["remove-output"]
stability_report.glue_claims(("R1", "R2", "R3"), "tab-stability-r")
