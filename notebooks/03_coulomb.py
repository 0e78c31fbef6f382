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
# (ch-coulomb)=
# # Coulomb tooth friction (the paper's section 3.3, figures 21–30)
#
# {glue:md}`coulomb-opening:myst`
#
# Eq. (6): $f(t) = S_{avg}\,\mathrm{sign}\big((\alpha_C-\alpha_A) - \mathrm{mod}(\Omega_p t,
# \alpha_D-\alpha_A)\big)$, the friction coefficient reversing at the pitch point. The paper
# leaves $\Omega_p$ defined only through "the time $t$ when the meshing point passes through
# a base pitch", and quotes results "for $0.05 < t < 0.0581$". Our default makes the
# reversal synchronous with the mesh, one base pitch per mesh period
# ({glue:md}`reading-sync:myst`); the passage-time reading,
# $\Omega_p = (\alpha_D-\alpha_A)/t$, is a labelled sensitivity
# ({glue:md}`reading-interval:myst`), integrated with a step of $t/10$ so that the
# switching is resolved. $S_{avg} = 0.991$ "µm" is a roughness, not a coefficient: the
# book's reading is $\mu_0 = 0.05$ ({glue:md}`reading-mu:myst`, the parameter `mu0`); the
# literal value is shown below. One effective tooth pair carries the friction force
# $\mu(t) W$, $W$ the normal mesh force ({glue:md}`reading-closure:myst`).

# %% tags=["parameters", "hide-input"]
quick = False          # True: the book's reduced resolution, for a fast look
mu0 = 0.05             # friction coefficient (S_avg 0.991 read literally: see below)
t_pass = 0.0           # 0: synchronous with the mesh; > 0: base-pitch passage time
n_omega = None         # frequencies of the diagrams (None: 1051, or 106 with quick)
n_transient = None     # transient mesh periods (None: 2000, or 600 with quick)
n_points = None        # section points per frequency (None: 64, or 32 with quick)

# %% tags=["hide-input"]
import gearmodel as gm
from gearmodel.paper import captions, chapters, claims, figures, model_readings, study, summaries
from gearmodel.viz import glue, plotting
from gearmodel.viz import figures as draw

run = chapters.check("03_coulomb", globals())
plotting.use()
p = gm.GearParams.paper(friction="coulomb", mu0=mu0, t_pass=t_pass)
S = study.settings(quick, n_omega=n_omega, n_transient=n_transient, n_points=n_points)
SS = study.settings(quick, "sensitivity")
ST = study.settings(quick, "tpass")
ref = study.omega_ref(quick)
model_readings.glue_refs(sync="t_sync", interval="t_interval", mu="mu0", closure="friction_closure")

# %% [markdown]
# ## The paper's figure 21: the friction coefficient in time

# %% tags=["remove-output"]
glue.figure("fig-paper-21", draw.friction_figure(
    [(p, figures.passage(t_pass), {}), (p.replace(t_pass=0.054), "passage time t = 0.054",
                                        dict(lw=0.5, alpha=0.7))], ref)[0],
    captions.friction_law_caption(21, p, run.paper_note("mu0"), ref))

# %% [markdown]
# ```{glue:figure} fig-paper-21
# :name: fig-paper-21
# :alt: The Coulomb friction coefficient over three mesh periods
#
# {glue:md}`fig-paper-21-caption:myst`
# ```

# %% [markdown]
# ## The paper's figure 22: bifurcation diagram and exponent

# %% tags=["remove-output"]
d = study.diagram("coulomb", S, params=p, omega_ref=ref)
captions.glue_diagram("fig-paper-22", d, ref, "bifurcation diagram, Coulomb friction",
                       captions.diagram_caption(22, "Coulomb friction" + run.paper_note(
                           "mu0", "t_pass"), p, S))

# %% [markdown]
# ```{glue:figure} fig-paper-22
# :name: fig-paper-22
# :alt: Bifurcation diagram of x10 and maximal Lyapunov exponent with Coulomb friction
#
# {glue:md}`fig-paper-22-caption:myst`
# ```

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(summaries.band_text(d))
print(summaries.regimes_text(d, (110, 174, 192, 206, 220, 237, 273)))

# %% [markdown]
# ## The paper's figures 23–29: phase trajectories and Poincaré maps

# %% tags=["remove-output"]
captions.glue_portraits(figures.portraits(23, p, ref, S.n_transient),
                         "w = {w}, Coulomb friction", "w = {w}, k_w = 0, Coulomb model (mu0 = "
                         "{mu0:g}, {passage}{note}): {regime}.", mu0=mu0,
                         passage=figures.passage(t_pass), note=run.paper_note("mu0", "t_pass"))

# %% [markdown]
# ```{glue:figure} fig-paper-23
# :name: fig-paper-23
# :alt: Phase trajectory in the (x9, x10) plane and Poincaré map at w = 110 with Coulomb friction
#
# {glue:md}`fig-paper-23-caption:myst`
# ```
#
# ```{glue:figure} fig-paper-24
# :name: fig-paper-24
# :alt: Phase trajectory in the (x9, x10) plane and Poincaré map at w = 174 with Coulomb friction
#
# {glue:md}`fig-paper-24-caption:myst`
# ```
#
# ```{glue:figure} fig-paper-25
# :name: fig-paper-25
# :alt: Phase trajectory in the (x9, x10) plane and Poincaré map at w = 192 with Coulomb friction
#
# {glue:md}`fig-paper-25-caption:myst`
# ```
#
# ```{glue:figure} fig-paper-26
# :name: fig-paper-26
# :alt: Phase trajectory in the (x9, x10) plane and Poincaré map at w = 206 with Coulomb friction
#
# {glue:md}`fig-paper-26-caption:myst`
# ```
#
# ```{glue:figure} fig-paper-27
# :name: fig-paper-27
# :alt: Phase trajectory in the (x9, x10) plane and Poincaré map at w = 220 with Coulomb friction
#
# {glue:md}`fig-paper-27-caption:myst`
# ```
#
# ```{glue:figure} fig-paper-28
# :name: fig-paper-28
# :alt: Phase trajectory in the (x9, x10) plane and Poincaré map at w = 237 with Coulomb friction
#
# {glue:md}`fig-paper-28-caption:myst`
# ```
#
# ```{glue:figure} fig-paper-29
# :name: fig-paper-29
# :alt: Phase trajectory in the (x9, x10) plane and Poincaré map at w = 273 with Coulomb friction
#
# {glue:md}`fig-paper-29-caption:myst`
# ```

# %% [markdown]
# ## The paper's figure 30: passage time in $[0.0581, 0.1009]$
#
# Read as a passage time, $t = 0.0795$ (the middle of the interval) makes the friction
# reverse about 40 times per mesh period at $\omega_h^* \approx 2$; the step is $t/10$.
# This figure and the sensitivity panels below use the friction coefficient `mu0` of this
# run (the literal case aside) with the passage times of the paper's intervals.

# %% tags=["remove-output"]
p30 = p.replace(t_pass=0.0795)
d30 = study.diagram("coulomb_t0.0795", ST, params=p30, omega_ref=ref)
captions.glue_diagram("fig-paper-30", d30, ref, "bifurcation diagram, t = 0.0795",
                       captions.passage_caption(30, "Coulomb friction", p30, ST,
                                                 "coulomb_t0.0795"), strip=False)

# %% [markdown]
# ```{glue:figure} fig-paper-30
# :name: fig-paper-30
# :alt: Bifurcation diagram of x10 and maximal Lyapunov exponent with a passage time t = 0.0795
#
# {glue:md}`fig-paper-30-caption:myst`
# ```

# %% [markdown]
# ## Sensitivity: the passage time in $[0.05, 0.0581]$ and the literal $S_{avg}$

# %% tags=["remove-output"]
sens = ("coulomb_t0.054", "coulomb_mu0.991")
diagrams = study.diagrams(sens, (ST, SS), ref, (p.replace(t_pass=0.054), p.replace(mu0=0.991)))
glue.figure("fig-coulomb-sensitivity", plotting.small_multiples(
    diagrams, study.descriptions(sens), ref), "{numref}`fig-paper-22`(a) with the passage-time "
    f"reading t = 0.054 (mu0 = {mu0:g}) and with mu0 = 0.991.")
columns = ("first chaos", "last chaos", "periodic fraction", "diverged")
rows = study.summary(diagrams, columns)
glue.text("coulomb-opening", summaries.friction_opening(p, d, zip(
    ("passage time t = 0.0795", "passage time t = 0.054", "mu0 = 0.991"), [d30] + diagrams)))

# %% [markdown]
# ```{glue:figure} fig-coulomb-sensitivity
# :name: fig-coulomb-sensitivity
# :alt: Two bifurcation diagrams of x10 under other readings of the Coulomb law
#
# {glue:md}`fig-coulomb-sensitivity-caption:myst`
# ```

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(", ".join(("case",) + columns))
print(summaries.rows_text(rows))

# %% [markdown]
# ## The paper's claims (Coulomb)

# %% tags=["remove-output"]
glue.table("tab-coulomb-claims", claims.markdown(summaries.claims_of(
    claims.evaluate(quick, ("3.3",), run.values), "C")).data)

# %% [markdown]
# :::{table} The paper's claims on Coulomb friction (the paper's section 3.3) against the model
# :name: tab-coulomb-claims
#
# ```{glue:md} tab-coulomb-claims
# :format: myst
# ```
# :::
