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
# # Coulomb tooth friction (section 3.3, figures 21–30)
#
# Eq. (6): $f(t) = S_{avg}\,\mathrm{sign}\big((\alpha_C-\alpha_A) - \mathrm{mod}(\Omega_p t,
# \alpha_D-\alpha_A)\big)$, the friction coefficient reversing at the pitch point. The paper
# leaves $\Omega_p$ defined only through "the time $t$ when the meshing point passes through
# a base pitch", and quotes results "for $0.05 < t < 0.0581$". Our default makes the
# reversal synchronous with the mesh, one base pitch per mesh period (note 15); the
# passage-time reading, $\Omega_p = (\alpha_D-\alpha_A)/t$, is a labelled sensitivity
# (note 16), integrated with a step of $t/10$ so that the switching is resolved.
# $S_{avg} = 0.991$ "µm" is a roughness, not a coefficient: the book's reading is
# $\mu_0 = 0.05$ (note 13, the parameter `mu0`); the literal value is shown below. One effective tooth pair carries the friction
# force $\mu(t) W$, $W$ the normal mesh force (note 14).

# %% tags=["parameters", "hide-input"]
quick = False          # True: the book's reduced resolution, for a fast look
mu0 = 0.05             # friction coefficient (S_avg = 0.991 read literally: see below)
t_pass = 0.0           # 0: synchronous with the mesh; > 0: base-pitch passage time
n_omega = None         # frequencies of the diagrams (None: 1051, or 106 with quick)
n_transient = None     # transient mesh periods (None: 2000, or 600 with quick)
n_points = None        # section points per frequency (None: 64, or 32 with quick)

# %% tags=["hide-input"]
import gearmodel as gm
from gearmodel.paper import chapters, claims, figures, study, summaries
from gearmodel.viz import plotting
from gearmodel.viz import figures as draw

run = chapters.check("03_coulomb", globals())
plotting.use()
p = gm.GearParams.paper(friction="coulomb", mu0=mu0, t_pass=t_pass)
S = study.settings(quick, n_omega=n_omega, n_transient=n_transient, n_points=n_points)
SS = study.settings(quick, "sensitivity")
ST = study.settings(quick, "tpass")
ref = study.omega_ref(quick)

# %% [markdown]
# ## Figure 21: the friction coefficient in time

# %%
draw.friction_figure([(p, figures.passage(t_pass), {}), (p.replace(t_pass=0.054),
                      "passage time t = 0.054", dict(lw=0.5, alpha=0.7))], ref)
draw.show_with_caption("21", f"Coulomb friction coefficient (eq. 6), mu0 = {p.mu0:g}"
                       f"{run.paper_note('mu0')}, at w = 200: positive over the approach (22.6 % "
                       "of the base pitch), negative after the pitch point.")

# %% [markdown]
# ## Figure 22: bifurcation diagram and exponent

# %%
d = study.diagram("coulomb", S, params=p, omega_ref=ref)
plotting.diagram_figure(d, ref, "bifurcation diagram, Coulomb friction", study.CHAOS_THRESHOLD)
draw.show_with_caption("22", "Bifurcation diagram of $x_{10}$ (a) and maximal exponent (b) with "
                       f"Coulomb friction{run.paper_note('mu0', 't_pass')}. Readings: "
                       + study.readings(p, S))

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(summaries.band_text(d))
print(summaries.regimes_text(d, (110, 174, 192, 206, 220, 237, 273)))

# %% [markdown]
# ## Figures 23–29: phase trajectories and Poincaré maps

# %%
draw.show_portraits(figures.portraits(23, p, ref, S.n_transient), "w = {w}, Coulomb friction",
                    "w = {w}, k_w = 0, Coulomb model (mu0 = {mu0:g}, {passage}{note}): "
                    "{regime} ({status}).", mu0=mu0, passage=figures.passage(t_pass),
                    note=run.paper_note("mu0", "t_pass"))

# %% [markdown]
# ## Figure 30: passage time in $[0.0581, 0.1009]$
#
# Read as a passage time, $t = 0.0795$ (the middle of the interval) makes the friction
# reverse about 40 times per mesh period at $\omega_h^* \approx 2$; the step is $t/10$.
# This figure and the sensitivity panels below use the friction coefficient `mu0` of this
# run (the literal case aside) with the passage times of the paper's intervals.

# %%
p30 = p.replace(t_pass=0.0795)
d30 = study.diagram("coulomb_t0.0795", ST, params=p30, omega_ref=ref)
plotting.diagram_figure(d30, ref, "bifurcation diagram, t = 0.0795", study.CHAOS_THRESHOLD,
                        strip=False)
draw.show_with_caption("30", "Coulomb friction with passage time t = 0.0795. Readings: "
                       + study.readings(p30, ST, study.step("coulomb_t0.0795", ST, p30)))

# %% [markdown]
# ## Sensitivity: the passage time in $[0.05, 0.0581]$ and the literal $S_{avg}$

# %%
sens = ("coulomb_t0.054", "coulomb_mu0.991")
diagrams = study.diagrams(sens, (ST, SS), ref, (p.replace(t_pass=0.054), p.replace(mu0=0.991)))
plotting.small_multiples(diagrams, study.descriptions(sens), ref)
columns = ("first chaos", "last chaos", "periodic fraction", "diverged")
rows = study.summary(diagrams, columns)
draw.show_with_caption("22 (sensitivity)", "Figure 22(a) with the passage-time reading t = 0.054 "
                       f"(mu0 = {mu0:g}) and with mu0 = 0.991.")

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(", ".join(("case",) + columns))
print(summaries.rows_text(rows))

# %% [markdown]
# ## The paper's claims (Coulomb)

# %%
claims.markdown(summaries.claims_of(claims.evaluate(quick, ("3.3",), run.values), "C"))
