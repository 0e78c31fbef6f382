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
# # Random perturbations (section 3.4, figures 40–48)
#
# The paper adds $\delta_{px}, \delta_{py}, \delta_{gx}, \delta_{gy}$ (bearing damping),
# $\delta_{ch1-3}$ (mesh damping), $\delta_\varepsilon$ (stiffness ratio),
# $\delta_F^* \sim N(0, 0.001^2)$ (load) and $\delta_{\omega h}^* \sim N(0, 0.00005^2)$
# (frequency), but gives the standard deviation of the first eight only implicitly: we use
# 0.001 for each (note 17). A fresh value is drawn for every RK4 step and held over it, from
# a seeded `numpy` generator, outside the numba kernels; the frequency perturbation
# integrates into the mesh phase. The noise is therefore tied to the step size: halving $h$
# doubles the number of independent draws per unit time.

# %% tags=["parameters", "hide-input"]
quick = False          # True: the book's reduced resolution, for a fast look
seed = 20240611        # seed of the random perturbations
sigma_F_small = 0.01   # figure 47
sigma_F_large = 0.12   # figure 48
n_omega = None         # frequencies of figures 47-48 (None: 1051, or 106 with quick)
n_transient = None     # transient mesh periods (None: 2000, or 600 with quick)
n_points = None        # section points per frequency (None: 64, or 32 with quick)

# %% tags=["hide-input"]
import gearmodel as gm
from gearmodel.paper import chapters, claims, figures, study
from gearmodel.viz import plotting
from gearmodel.viz import figures as draw
from gearmodel.paper import perturbation as ps

run = chapters.check("05_perturbation", globals())
plotting.use()
p = gm.GearParams.paper_perturbed()
clean = gm.GearParams.paper()
S = study.settings(quick, n_omega=n_omega, n_transient=n_transient, n_points=n_points,
                   seed=seed)
ref = study.omega_ref(quick)
sigmas = (sigma_F_small, sigma_F_large)

# %% [markdown]
# ## Figures 40–44: phase trajectories and Poincaré maps with perturbation

# %%
draw.show_portraits(figures.portraits(40, p, ref, S.n_transient, seed, ps.SECTION_OMEGAS, clean),
                    "w = {w} with random perturbation", "w = {w} with random perturbation (red, "
                    "seed {seed}{note}), the unperturbed section (black +). Readings: {readings}",
                    seed=seed, note=run.paper_note("seed"), readings=study.readings(p))

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(ps.sections_text(ps.compare_sections(quick, ref, seed)))

# %% [markdown]
# ## Figures 45 and 46: power spectra of $x_{10}$ at $\omega = 175$
#
# The paper's "sampling frequency 1000" has no unit we can map (its time scale
# $\omega_n$ is not recoverable, note 11); we sample every RK4 step, i.e. at $1/h$ per unit
# dimensionless time, and give frequencies in cycles per unit time.

# %%
sp = ps.spectra(quick, ref, seed)
plotting.spectrum_figure(sp, ("perturbed", "clean"), ("Figure 45: with perturbation",
                                                     "Figure 46: without perturbation"),
                         figsize=(7.5, 5.0))
draw.show_with_caption("45 (top) and Figure 46 (bottom)", "Power spectral density of $x_{10}$ "
                       "at w = 175 (Hann-windowed periodogram of 256 mesh periods after the "
                       "transient), with (top) and without (bottom) random perturbation.")

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(ps.spectra_text(sp))

# %% [markdown]
# ## Figures 47 and 48: load perturbation $\delta_F^*$

# %%
draw.stacked_bifurcations(ps.noisy_diagrams(S, ref, sigmas), ps.noisy_titles(sigmas), ref, 6.0)
draw.show_with_caption("47 (top) and Figure 48 (bottom)", "Bifurcation diagrams of $x_{10}$ "
                       "with all section-3.4 perturbations and the load perturbation raised "
                       f"(seed {seed}){run.paper_note('sigma_F_small', 'sigma_F_large')}. "
                       "Readings: " + study.readings(ps.noisy_params(sigmas)[1], S))

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(ps.structure_text(quick, sigmas, seed))

# %% [markdown]
# ## The paper's claims for this section

# %%
claims.markdown(claims.evaluate(quick, sections=("3.4",), ran=run.values))
