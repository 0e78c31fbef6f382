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
# (ch-numerics)=
# # Where the paper's numbers can come from
#
# {glue:md}`numerics-opening:myst`
#
# The paper integrates "with step size t = 0.05", says nothing of its transient or of how
# it samples the section, uses a friction "coefficient" of 0.991, and reports divergence.
# This chapter shows what each of these does to the diagrams, so that a reader can judge
# which of the paper's features are dynamics and which are numerics.

# %% tags=["parameters", "hide-input"]
quick = False             # True: the book's reduced resolution, for a fast look
short_transient = 50      # mesh periods: a plausible "short" transient
w_demo = 110.0            # paper axis value for the sampling demonstration

# %% tags=["hide-input"]
import gearmodel as gm
from gearmodel.paper import boundedness, chapters, model_readings, numerics, study, summaries
from gearmodel.viz import glue, plotting
from gearmodel.viz import figures as draw

run = chapters.check("06_numerics", globals())
plotting.use()
S = study.settings(quick)
SS = study.settings(quick, "sensitivity")
ref = study.omega_ref(quick)
p = gm.GearParams.paper()
glue.text("reading-mesh_sign", model_readings.ref("mesh_sign"))

# %% [markdown]
# (sec-numerics-sampling)=
# ## Fixed step 0.05 with nearest-step sampling
#
# The mesh period $T = 2\pi/\omega_h^*$ is not a multiple of 0.05. A code that steps with
# $h = 0.05$ and takes the state at the step nearest to each $kT$ samples a slightly
# different phase of the orbit every period: a period-1 orbit then shows as a cloud of
# "periodic points" whose number depends on $\omega$ through $T/h$.

# %% tags=["remove-output"]
w = w_demo / ref
exact = gm.poincare(p, w, S.n_transient, 100)
near = gm.poincare(p.replace(sampling="nearest"), w, S.n_transient, 100)
glue.figure("fig-numerics-sampling", draw.sampling_figure(exact, near),
            f"The same orbit ({gm.regime(exact)} with exact sampling) at w = "
            f"{w_demo:g}{run.paper_note('w_demo')}, sampled exactly at t = kT "
            "(left) and at the nearest step of a fixed h = 0.05 (right).")

# %% [markdown]
# ```{glue:figure} fig-numerics-sampling
# :name: fig-numerics-sampling
# :alt: Poincaré points of one orbit sampled exactly and at the nearest fixed step
#
# {glue:md}`fig-numerics-sampling-caption:myst`
# ```

# %% tags=["remove-output"]
dn = study.diagram("nearest", SS, omega_ref=ref)
de = study.diagram("baseline", SS, omega_ref=ref)
glue.figure("fig-numerics-nearest", draw.stacked_bifurcations(
    [de, dn], ["exact sampling", "fixed h = 0.05, nearest-step sampling"], ref),
    "The paper's figure 6(a) ({numref}`fig-paper-6`) computed with exact and with "
    "nearest-step sampling.")

# %% [markdown]
# ```{glue:figure} fig-numerics-nearest
# :name: fig-numerics-nearest
# :alt: Two bifurcation diagrams of x10, with exact and with nearest-step sampling
#
# {glue:md}`fig-numerics-nearest-caption:myst`
# ```

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(f"w = {w_demo:g}: exact {gm.regime(exact)}; nearest-step "
      f"{gm.api.distinct_points(near)} distinct points")
print(summaries.period1_text((("exact", de), ("nearest", dn))))

# %% [markdown]
# (sec-numerics-transient)=
# ## A short transient
#
# {glue:md}`numerics-decay:myst` A transient of a few tens of periods therefore leaves
# bands of points that look like "many periodic points" or a "limit cycle".

# %% tags=["remove-output"]
dt = study.diagram("baseline", SS, lyapunov=False, n_transient=short_transient, omega_ref=ref)
glue.figure("fig-numerics-transient", draw.stacked_bifurcations(
    [de, dt], [f"{SS.n_transient} transient periods", f"{short_transient} transient periods"],
    ref), "The paper's figure 6(a) ({numref}`fig-paper-6`) with a long and with a short "
    "transient.")

# %% [markdown]
# ```{glue:figure} fig-numerics-transient
# :name: fig-numerics-transient
# :alt: Two bifurcation diagrams of x10, after a long and after a short transient
#
# {glue:md}`fig-numerics-transient-caption:myst`
# ```

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(f"{short_transient} transient periods: period-1 at "
      f"{100 * summaries.period1_share(dt.bif.regimes()):.0f}% of the grid")

# %% [markdown]
# (sec-numerics-divergence)=
# ## The literal friction coefficient and divergence
#
# With $\mu_0 = 0.991$ (the roughness read as a coefficient) the friction force is of the
# order of the mesh force itself. Divergence — a state leaving $|x_i| \le 10^6$ or turning
# non-finite — is counted on every diagram of this book ({numref}`tab-numerics-divergence`):
#
# :::{table} Divergence on the diagrams of the book
# :name: tab-numerics-divergence
#
# ```{glue:md} tab-numerics-divergence
# :format: myst
# ```
# :::

# %% tags=["hide-input", "remove-output", "nbval-check-output"]
rows = summaries.divergence_rows(study.diagrams(
    ("baseline", "kw_0.248", "kw_0.32", "coulomb", "smoothed", "coulomb_mu0.991", "nearest",
     "literal_signs"), (S,) * 5 + (SS,) * 3, omega_ref=ref))
glue.table("tab-numerics-divergence", plotting.table(rows, numerics.DIVERGENCE_HEADER).data)
glue.text("numerics-opening", numerics.opening(
    gm.regime(exact), gm.api.distinct_points(near), numerics.period1_shares((de, dn, dt)),
    short_transient, rows))
glue.text("numerics-bounded", boundedness.bounded_text(boundedness.divergences(rows)))
glue.text("numerics-decay", numerics.decay_text(de))
glue.text("numerics-friction-share", numerics.friction_share_text(study.case_params(
    "coulomb_mu0.991")))

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(summaries.rows_text(rows))

# %% [markdown]
# {glue:md}`numerics-bounded:myst`
#
# **The signs as printed** (the "literal_signs" row, counted above). With the
# printed $+\eta_{11} f_h(x_9)$ in equation (11) ({glue:md}`reading-mesh_sign:myst`), the
# mesh force pushes the pinion the way that deepens the mesh deflection: a negative
# stiffness. The frozen-time linearisation with every clearance closed then has an
# eigenvalue with a positive real part (below, the largest over a mesh period, from the
# model's Jacobian), so the contact motion grows exponentially whatever the forcing does.
# This is why the book reads the sign by Newton's third law, and it is not the paper's
# divergence, which sets in only above a frequency.

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(summaries.growth_text(1.5))

# %% [markdown]
# The other exception is the literal $\mu_0 = 0.991$ (the table's "diverged" column): the
# friction force $\mu(t) W$, $W$ the normal mesh force, is then almost as large as $W$
# itself. It drives the bearing equations in $x$ with that force, and in the $x_{10}$
# equation, where the mesh force appears three times, it takes away
# {glue:md}`numerics-friction-share:myst` over the approach ($\mu = +\mu_0$, read off the
# model's Jacobian) and adds as much over the recess. At some frequencies the motion then
# grows past the bound.
