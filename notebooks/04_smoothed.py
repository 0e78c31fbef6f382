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
# # Smoothed Coulomb tooth friction (section 3.3, figures 31–39)
#
# Eq. (7): $f(t) = \frac{2S_{avg}}{\pi}\arctan(\kappa x(t)) + x(t)\,\frac{2S_{avg}\sigma}
# {\pi[1+\kappa^2x^2(t)]}$ with $x(t) = R_p\big((\alpha_C-\alpha_A) - \mathrm{mod}(\Omega_p t,
# \alpha_D-\alpha_A)\big)$. The paper gives $\kappa$ only as "between 20 and 100" and
# $\sigma$ as "the overlap ratio": the book's readings are $\kappa = 50$ (the parameter
# `kappa`), $\sigma = 1.6$ (note 14). With $R_p = 0.06$ as printed and the book's
# $\kappa$, $\kappa x$ stays below 1 in magnitude, so the law is far smoother than a square
# wave: the friction is a sawtooth-like wave of amplitude about $0.6\,\mu_0$.

# %% tags=["parameters", "hide-input"]
quick = False          # True: the book's reduced resolution, for a fast look
mu0 = 0.05             # friction coefficient (the book's reading of S_avg, model note 13)
kappa = 50.0           # steepness of the arctan law ("between 20 and 100")
t_pass = 0.0           # 0: synchronous with the mesh; > 0: base-pitch passage time
n_omega = None         # frequencies of the diagrams (None: 1051, or 106 with quick)
n_transient = None     # transient mesh periods (None: 2000, or 600 with quick)
n_points = None        # section points per frequency (None: 64, or 32 with quick)

# %% tags=["hide-input"]
import gearmodel as gm
from gearmodel.paper import chapters, claims, figures, study, summaries
from gearmodel.viz import plotting
from gearmodel.viz import figures as draw

run = chapters.check("04_smoothed", globals())
plotting.use()
p = gm.GearParams.paper(friction="smoothed", mu0=mu0, kappa=kappa, t_pass=t_pass)
S = study.settings(quick, n_omega=n_omega, n_transient=n_transient, n_points=n_points)
ST = study.settings(quick, "tpass")
ref = study.omega_ref(quick)

# %% [markdown]
# ## Figure 31: the friction coefficient in time

# %%
draw.friction_figure(figures.kappa_curves(p, (kappa, 500.0, 5e4)), ref, ncol=4)
draw.show_with_caption("31", f"Smoothed Coulomb friction coefficient (eq. 7), mu0 = {p.mu0:g}, "
                       "R_p = 0.06, sigma = 1.6, at w = 200"
                       f"{run.paper_note('mu0', 'kappa', 't_pass')}"
                       "; larger kappa tends to the Coulomb law.")

# %% [markdown]
# ## Figure 32: bifurcation diagram and exponent

# %%
d = study.diagram("smoothed", S, params=p, omega_ref=ref)
plotting.diagram_figure(d, ref, "bifurcation diagram, smoothed Coulomb", study.CHAOS_THRESHOLD)
draw.show_with_caption("32", "Bifurcation diagram of $x_{10}$ (a) and maximal exponent (b) "
                       f"with the smoothed Coulomb law (kappa = {kappa:g})"
                       f"{run.paper_note('mu0', 'kappa', 't_pass')}. Readings: "
                       + study.readings(p, S))

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(summaries.band_text(d))
print(summaries.regimes_text(d, (110, 174, 192, 210, 230, 273)))

# %% [markdown]
# ## Figures 33–38: phase trajectories and Poincaré maps

# %%
draw.show_portraits(figures.portraits(33, p, ref, S.n_transient), "w = {w}, smoothed Coulomb",
                    "w = {w}, k_w = 0, smoothed Coulomb model (mu0 = {mu0:g}, kappa = {kappa:g}"
                    "{passage}{note}): {regime} ({status}).", mu0=mu0, kappa=kappa,
                    passage=figures.passage(t_pass, "", ", "),
                    note=run.paper_note("mu0", "kappa", "t_pass"))

# %% [markdown]
# ## Figure 39: passage time in $[0.0597, 0.0921]$
#
# This figure and the sensitivity panel below use the `mu0` and `kappa` of this run with
# the passage times of the paper's intervals.

# %%
p39 = p.replace(t_pass=0.0759)
d39 = study.diagram("smoothed_t0.0759", ST, params=p39, omega_ref=ref)
plotting.diagram_figure(d39, ref, "bifurcation diagram, t = 0.0759", study.CHAOS_THRESHOLD,
                        strip=False)
draw.show_with_caption("39", "Smoothed Coulomb friction with passage time t = 0.0759. Readings: "
                       + study.readings(p39, ST, study.step("smoothed_t0.0759", ST, p39)))

# %% [markdown]
# ## Sensitivity: passage time in $[0.05, 0.0597]$

# %%
d5 = study.diagram("smoothed_t0.0549", ST, params=p.replace(t_pass=0.0549), omega_ref=ref)
draw.stacked_bifurcations([d5], study.descriptions(["smoothed_t0.0549"]), ref, 2.6, 0.3)
draw.show_with_caption("32 (sensitivity)", "Figure 32(a) with the passage-time reading t = 0.0549 "
                       f"(mu0 = {mu0:g}, kappa = {kappa:g}).")

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(summaries.chaos_text((("t = 0.0549", d5), ("t = 0.0759", d39))))

# %% [markdown]
# ## The paper's claims (smoothed Coulomb)

# %%
claims.markdown(summaries.claims_of(claims.evaluate(quick, ("3.3",), run.values), "S"))
