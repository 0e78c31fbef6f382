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

# %% tags=["parameters"]
quick = False
k_w = 0.248            # figures 13-19
k_w_large = 0.32       # figure 20
kw_mode = "amplitude"  # or "phase" (the literal formula)

# %%
import matplotlib.pyplot as plt
import numpy as np

import gearmodel as gm
from gearmodel import analysis, claims, figures, plotting, study

plotting.use()
p = gm.GearParams.paper(k_w=k_w, kw_mode=kw_mode)
p_large = gm.GearParams.paper(k_w=k_w_large, kw_mode=kw_mode)
S = study.settings(quick)
SS = study.settings(quick, "sensitivity")
ref = study.omega_ref(quick)

# %%
base = study.diagram("baseline", S, omega_ref=ref)
d = study.diagram("kw_0.248", S, params=p, omega_ref=ref)
d_large = study.diagram("kw_0.32", S, params=p_large, omega_ref=ref)

# %% [markdown]
# ## Figure 13: $k_w = 0.248$

# %%
plotting.diagram_figure(d, ref, f"bifurcation diagram, k_w = {k_w:g}", study.CHAOS_THRESHOLD)
plt.show()
plotting.caption("13", f"Bifurcation diagram of $x_{{10}}$ (a) and maximal exponent (b) with "
                 f"k_w = {k_w:g}. Readings: " + study.readings(p, S))

# %% tags=["nbval-check"]
# NBVAL_CHECK_OUTPUT
for name, dd in (("k_w = 0", base), (f"k_w = {k_w:g}", d), (f"k_w = {k_w_large:g}", d_large)):
    lo, hi = analysis.chaotic_band(dd.paper_omega, dd.regimes)
    amp = np.nanmax(np.abs(dd.bif.points[:, :, 9]))
    frac = np.mean(dd.curve.lam[np.isfinite(dd.curve.lam)] > study.CHAOS_THRESHOLD)
    print(f"{name:10s} max|x10| = {amp:.3f}  chaos from w = {lo:.1f} to {hi:.1f}  "
          f"lambda > threshold at {100 * frac:.0f}% of the grid; "
          f"diverged {int(dd.bif.diverged.sum())}")

# %% [markdown]
# ## Figures 14–19: phase trajectories and Poincaré maps, $k_w = 0.248$

# %%
_, ws = figures.PORTRAITS[14]     # the paper's w of figures 14, 15, ...
for fig_no, wp in enumerate(ws, 14):
    tr, sec = gm.portrait(p, wp / ref, S.n_transient, 20, 100)
    plotting.phase_and_poincare(tr, sec, f"w = {wp}, k_w = {k_w:g}")
    plt.show()
    display(plotting.caption(fig_no, f"w = {wp} and k_w = {k_w:g} without random "
                             f"perturbation: {gm.regime(sec)} ({tr.status})."))

# %% [markdown]
# ## Figure 20: $k_w = 0.32$

# %%
plotting.diagram_figure(d_large, ref, f"bifurcation diagram, k_w = {k_w_large:g}",
                        study.CHAOS_THRESHOLD)
plt.show()
plotting.caption("20", f"As figure 13 with k_w = {k_w_large:g}. Readings: "
                 + study.readings(p_large, S))

# %% [markdown]
# ## $k_w$ as a phase (the literal formula)
#
# With $k_w$ inside the cosine the diagram is that of $k_w = 0$ up to the transient: the
# excitation is the same function of time shifted by $k_w/\omega_h^*$, and only the fixed
# initial state sees the shift (coexisting attractors can then be picked differently).

# %%
phase_cases = ("kw_0.248_phase", "kw_0.32_phase")
diagrams = [study.diagram(case, SS, omega_ref=ref) for case in phase_cases]
plotting.small_multiples(diagrams, [study.CASES[c][0] for c in phase_cases], ref)
rows = study.summary(diagrams, ("first chaos", "last chaos", "chaotic fraction"))
plt.show()
plotting.caption("13/20 (phase reading)", "Figures 13(a) and 20(a) with k_w read as a phase.")

# %% tags=["nbval-check"]
# NBVAL_CHECK_OUTPUT
for row in rows:
    print(*row)

# %% [markdown]
# ## The paper's claims for this section

# %%
claims.markdown(claims.evaluate(quick, sections=("3.2",)))
