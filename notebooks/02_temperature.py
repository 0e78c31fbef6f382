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
import matplotlib.pyplot as plt
import numpy as np

import gearmodel as gm
from gearmodel.paper import analysis, chapters, claims, figures, study
from gearmodel.viz import plotting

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
plt.show()
plotting.caption("13", f"Bifurcation diagram of $x_{{10}}$ (a) and maximal exponent (b) with "
                 f"k_w = {k_w:g}{run.paper_note('k_w')}. Readings: " + study.readings(p, S))

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
for name, dd in (("k_w = 0", base), (f"k_w = {k_w:g}", d), (f"k_w = {k_w_large:g}", d_large)):
    lo, hi = analysis.chaotic_band(dd.paper_omega, dd.regimes)
    amp = np.nanmax(np.abs(dd.bif.points[:, :, 9]))
    frac = study.chaotic_fraction(dd)
    print(f"{name:10s} max|x10| = {amp:.3f}  chaos from w = {analysis.w_text(lo)} to "
          f"{analysis.w_text(hi)}  "
          f"lambda > threshold at {100 * frac:.0f}% of the grid; "
          f"diverged {int(dd.bif.diverged.sum())}")

# %% [markdown]
# ## Figures 14–19: phase trajectories and Poincaré maps

# %%
_, ws = figures.PORTRAITS[14]     # the paper's w of figures 14, 15, ...
for fig_no, wp in enumerate(ws, 14):
    tr, sec = gm.portrait(p, wp / ref, S.n_transient, 20, 100)
    plotting.phase_and_poincare(tr, sec, f"w = {wp}, k_w = {k_w:g}")
    plt.show()
    display(plotting.caption(fig_no, f"w = {wp} and k_w = {k_w:g}{run.paper_note('k_w')} "
                             f"without random perturbation: {gm.regime(sec)} ({tr.status})."))

# %% [markdown]
# ## Figure 20: a larger temperature term
#
# The paper's figure 20 uses $k_w = 0.32$; here the parameter `k_w_large` of this run.

# %%
plotting.diagram_figure(d_large, ref, f"bifurcation diagram, k_w = {k_w_large:g}",
                        study.CHAOS_THRESHOLD)
plt.show()
plotting.caption("20", f"As figure 13 with k_w = {k_w_large:g}"
                 f"{run.paper_note('k_w_large')}. Readings: "
                 + study.readings(p_large, S))

# %% [markdown]
# ## $k_w$ as a phase (the literal formula)
#
# With $k_w$ inside the cosine the diagram is that of $k_w = 0$ up to the transient: the
# excitation is the same function of time shifted by $k_w/\omega_h^*$, and only the fixed
# initial state sees the shift (coexisting attractors can then be picked differently).

# %%
phase = (("kw_0.248_phase", p.replace(kw_mode="phase"), k_w),
         ("kw_0.32_phase", p_large.replace(kw_mode="phase"), k_w_large))
diagrams = [study.diagram(case, SS, params=pp, omega_ref=ref) for case, pp, _ in phase]
plotting.small_multiples(diagrams, [f"k_w = {v:g} as a phase (literal formula)"
                                    for *_, v in phase], ref)
rows = study.summary(diagrams, ("first chaos", "last chaos", "chaotic fraction"),
                     names=[f"kw_{v:g}_phase" for *_, v in phase])
plt.show()
plotting.caption("13/20 (phase reading)", f"Figures 13(a) and 20(a) with k_w = {k_w:g} and "
                 f"{k_w_large:g} read as a phase{run.paper_note('k_w', 'k_w_large')}.")

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
for row in rows:
    print(*row)

# %% [markdown]
# ## The paper's claims for this section

# %%
claims.markdown(claims.evaluate(quick, sections=("3.2",), ran=run.values))
