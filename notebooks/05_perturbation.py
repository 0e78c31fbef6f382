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
import matplotlib.pyplot as plt

import gearmodel as gm
from gearmodel.paper import chapters, claims, study
from gearmodel.viz import plotting
from gearmodel.paper import perturbation as ps

run = chapters.check("05_perturbation", globals())
plotting.use()
p = gm.GearParams.paper_perturbed()
clean = gm.GearParams.paper()
S = study.settings(quick, n_omega=n_omega, n_transient=n_transient, n_points=n_points,
                   seed=seed)
ref = study.omega_ref(quick)

# %% [markdown]
# ## Figures 40–44: phase trajectories and Poincaré maps with perturbation

# %%
for fig_no, wp in zip(range(40, 45), ps.SECTION_OMEGAS):
    tr, sec = gm.portrait(p, wp / ref, S.n_transient, 20, 100, seed=seed)
    _, sec0 = gm.portrait(clean, wp / ref, S.n_transient, 20, 100)
    plotting.phase_and_poincare(tr, sec, f"w = {wp} with random perturbation",
                                reference=sec0)
    plt.show()
    display(plotting.caption(fig_no, f"w = {wp} with random perturbation (red, seed "
                             f"{seed}{run.paper_note('seed')}), the unperturbed section "
                             "(black +). Readings: " + study.readings(p)))

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
for row in ps.compare_sections(quick, ref, seed):
    print(f"w = {row['w_paper']:.0f}: {row['regime']:15s} perturbed points lie "
          f"{row['shift']:.3f} of the orbit size from the clean section")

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
plt.show()
plotting.caption("45 (top) and Figure 46 (bottom)", "Power spectral density of $x_{10}$ at w = 175 (Hann-windowed "
                 "periodogram of 256 mesh periods after the transient), with (top) and "
                 "without (bottom) random perturbation.")

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print("peaks without perturbation:", sp["peaks_clean"])
print("peaks with perturbation:   ", sp["peaks_perturbed"])
print(f"fluctuation of log10 PSD: {sp['fluct_clean']:.2f} without, "
      f"{sp['fluct_perturbed']:.2f} with perturbation")

# %% [markdown]
# ## Figures 47 and 48: load perturbation $\delta_F^*$

# %%
fig, axes = plt.subplots(2, 1, figsize=(7.5, 6.0), sharex=True)
spread = {}
for ax, case, no in zip(axes, ("sigmaF_0.01", "sigmaF_0.12"), ("47", "48")):
    pc = study.case_params(case).replace(sigma_F=sigma_F_small if no == "47"
                                         else sigma_F_large)
    dd = study.diagram(case, S, lyapunov=False, omega_ref=ref, params=pc)
    plotting.bifurcation(ax, dd.bif, ref, size=0.2,
                         title=f"Figure {no}: delta_F* ~ N(0, {pc.sigma_F:g}^2)")
    ax.set_xlabel("")
axes[-1].set_xlabel(plotting.OMEGA_LABEL)
plt.show()
plotting.caption("47 (top) and Figure 48 (bottom)", "Bifurcation diagrams of $x_{10}$ with all section-3.4 "
                 f"perturbations and the load perturbation raised (seed {seed})"
                 f"{run.paper_note('sigma_F_small', 'sigma_F_large')}. Readings: "
                 + study.readings(study.case_params("sigmaF_0.12").replace(
                     sigma_F=sigma_F_large), S))

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
for case, sd in (("sigmaF_0.01", sigma_F_small), ("sigmaF_0.12", sigma_F_large)):
    pc = study.case_params(case).replace(sigma_F=sd)
    print(f"sigmaF_{sd:g}: noise spread / structure size = "
          f"{ps.structure(quick, case, pc, seed):.3f}")

# %% [markdown]
# ## The paper's claims for this section

# %%
claims.markdown(claims.evaluate(quick, sections=("3.4",), ran=run.values))
