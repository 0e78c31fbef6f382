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
# (ch-smoothed)=
# # Smoothed Coulomb tooth friction (the paper's section 3.3, figures 31–39)
#
# {glue:md}`smoothed-opening:myst`
#
# Eq. (7): $f(t) = \frac{2S_{avg}}{\pi}\arctan(\kappa x(t)) + x(t)\,\frac{2S_{avg}\sigma}
# {\pi[1+\kappa^2x^2(t)]}$ with $x(t) = R_p\big((\alpha_C-\alpha_A) - \mathrm{mod}(\Omega_p t,
# \alpha_D-\alpha_A)\big)$. The paper gives $\kappa$ only as "between 20 and 100" and
# $\sigma$ as "the overlap ratio": the book's readings are $\kappa = 50$ (the parameter
# `kappa`), $\sigma = 1.6$ ({glue:md}`reading-closure:myst`). With $R_p = 0.06$ as
# printed and the book's $\kappa$, {glue:md}`smoothed-shape:myst`

# %% tags=["parameters", "hide-input"]
quick = False          # True: the book's reduced resolution, for a fast look
mu0 = 0.05             # friction coefficient (the book's reading of S_avg, model page)
kappa = 50.0           # steepness of the arctan law ("between 20 and 100")
t_pass = 0.0           # 0: synchronous with the mesh; > 0: base-pitch passage time
n_omega = None         # frequencies of the diagrams (None: 1051, or 106 with quick)
n_transient = None     # transient mesh periods (None: 2000, or 600 with quick)
n_points = None        # section points per frequency (None: 64, or 32 with quick)

# %% tags=["hide-input"]
import gearmodel as gm
from gearmodel.paper import captions, chapters, claims, figures, model_readings, study, summaries
from gearmodel.viz import glue, plotting
from gearmodel.viz import figures as draw

run = chapters.check("04_smoothed", globals())
plotting.use()
p = gm.GearParams.paper(friction="smoothed", mu0=mu0, kappa=kappa, t_pass=t_pass)
S = study.settings(quick, n_omega=n_omega, n_transient=n_transient, n_points=n_points)
ST = study.settings(quick, "tpass")
ref = study.omega_ref(quick)
model_readings.glue_refs(closure="friction_closure")

# %% [markdown]
# ## The paper's figure 31: the friction coefficient in time

# %% tags=["remove-output"]
glue.figure("fig-paper-31", draw.friction_figure(figures.kappa_curves(p, (kappa, 500.0, 5e4)),
                                                 ref, ncol=4)[0],
            captions.friction_law_caption(31, p, run.paper_note("mu0", "kappa", "t_pass"), ref))
glue.text("smoothed-shape", captions.friction_shape_text(captions.friction_shape(p, ref)))

# %% [markdown]
# ```{glue:figure} fig-paper-31
# :name: fig-paper-31
# :alt: The smoothed Coulomb friction coefficient over three mesh periods for three steepnesses
#
# {glue:md}`fig-paper-31-caption:myst`
# ```

# %% [markdown]
# ## The paper's figure 32: bifurcation diagram and exponent

# %% tags=["remove-output"]
d = study.diagram("smoothed", S, params=p, omega_ref=ref)
captions.glue_diagram("fig-paper-32", d, ref, "bifurcation diagram, smoothed Coulomb",
                       captions.diagram_caption(32, f"the smoothed Coulomb law (kappa = "
                                                 f"{kappa:g}){run.paper_note('mu0', 'kappa', 't_pass')}",
                                                 p, S))

# %% [markdown]
# ```{glue:figure} fig-paper-32
# :name: fig-paper-32
# :alt: Bifurcation diagram of x10 and maximal Lyapunov exponent with smoothed Coulomb friction
#
# {glue:md}`fig-paper-32-caption:myst`
# ```

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(summaries.band_text(d))
print(summaries.regimes_text(d, (110, 174, 192, 210, 230, 273)))

# %% [markdown]
# ## The paper's figures 33–38: phase trajectories and Poincaré maps

# %% tags=["remove-output"]
captions.glue_portraits(figures.portraits(33, p, ref, S.n_transient), "w = {w}, smoothed Coulomb",
                         "w = {w}, k_w = 0, smoothed Coulomb model (mu0 = {mu0:g}, kappa = "
                         "{kappa:g}{passage}{note}): {regime}.", mu0=mu0, kappa=kappa,
                         passage=figures.passage(t_pass, "", ", "),
                         note=run.paper_note("mu0", "kappa", "t_pass"))

# %% [markdown]
# ```{glue:figure} fig-paper-33
# :name: fig-paper-33
# :alt: Phase trajectory in the (x9, x10) plane and Poincaré map at w = 110 with smoothed Coulomb friction
#
# {glue:md}`fig-paper-33-caption:myst`
# ```
#
# ```{glue:figure} fig-paper-34
# :name: fig-paper-34
# :alt: Phase trajectory in the (x9, x10) plane and Poincaré map at w = 174 with smoothed Coulomb friction
#
# {glue:md}`fig-paper-34-caption:myst`
# ```
#
# ```{glue:figure} fig-paper-35
# :name: fig-paper-35
# :alt: Phase trajectory in the (x9, x10) plane and Poincaré map at w = 192 with smoothed Coulomb friction
#
# {glue:md}`fig-paper-35-caption:myst`
# ```
#
# ```{glue:figure} fig-paper-36
# :name: fig-paper-36
# :alt: Phase trajectory in the (x9, x10) plane and Poincaré map at w = 210 with smoothed Coulomb friction
#
# {glue:md}`fig-paper-36-caption:myst`
# ```
#
# ```{glue:figure} fig-paper-37
# :name: fig-paper-37
# :alt: Phase trajectory in the (x9, x10) plane and Poincaré map at w = 230 with smoothed Coulomb friction
#
# {glue:md}`fig-paper-37-caption:myst`
# ```
#
# ```{glue:figure} fig-paper-38
# :name: fig-paper-38
# :alt: Phase trajectory in the (x9, x10) plane and Poincaré map at w = 273 with smoothed Coulomb friction
#
# {glue:md}`fig-paper-38-caption:myst`
# ```

# %% [markdown]
# ## The paper's figure 39: passage time in $[0.0597, 0.0921]$
#
# This figure and the sensitivity panel below use the `mu0` and `kappa` of this run with
# the passage times of the paper's intervals.

# %% tags=["remove-output"]
p39 = p.replace(t_pass=0.0759)
d39 = study.diagram("smoothed_t0.0759", ST, params=p39, omega_ref=ref)
captions.glue_diagram("fig-paper-39", d39, ref, "bifurcation diagram, t = 0.0759",
                       captions.passage_caption(39, "Smoothed Coulomb friction", p39, ST,
                                                 "smoothed_t0.0759"), strip=False)

# %% [markdown]
# ```{glue:figure} fig-paper-39
# :name: fig-paper-39
# :alt: Bifurcation diagram of x10 and maximal Lyapunov exponent with a passage time t = 0.0759
#
# {glue:md}`fig-paper-39-caption:myst`
# ```

# %% [markdown]
# ## Sensitivity: passage time in $[0.05, 0.0597]$

# %% tags=["remove-output"]
d5 = study.diagram("smoothed_t0.0549", ST, params=p.replace(t_pass=0.0549), omega_ref=ref)
glue.figure("fig-smoothed-sensitivity", draw.stacked_bifurcations(
    [d5], study.descriptions(["smoothed_t0.0549"]), ref, 2.6, 0.3), "{numref}`fig-paper-32`(a) "
    f"with the passage-time reading t = 0.0549 (mu0 = {mu0:g}, kappa = {kappa:g}).")
glue.text("smoothed-opening", summaries.friction_opening(p, d, zip(
    ("passage time t = 0.0759", "passage time t = 0.0549"), (d39, d5))))

# %% [markdown]
# ```{glue:figure} fig-smoothed-sensitivity
# :name: fig-smoothed-sensitivity
# :alt: Bifurcation diagram of x10 with the passage-time reading t = 0.0549
#
# {glue:md}`fig-smoothed-sensitivity-caption:myst`
# ```

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(summaries.chaos_text((("t = 0.0549", d5), ("t = 0.0759", d39))))

# %% [markdown]
# ## The paper's claims (smoothed Coulomb)

# %% tags=["remove-output"]
glue.table("tab-smoothed-claims", claims.markdown(summaries.claims_of(
    claims.evaluate(quick, ("3.3",), run.values), "S")).data)

# %% [markdown]
# :::{table} The paper's claims on smoothed Coulomb friction (the paper's section 3.3) against the model
# :name: tab-smoothed-claims
#
# ```{glue:md} tab-smoothed-claims
# :format: myst
# ```
# :::
