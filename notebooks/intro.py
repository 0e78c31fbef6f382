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
# # gearmodel
#
# A computational reproduction of *Investigation of Nonlinear Characteristics of a Gear
# Transmission System in a Braiding Machine with Multiple Excitation Factors*
# {cite}`zhang2021braiding`: its six-degree-of-freedom gear model, every result figure
# (6–48) recomputed, and every claim confronted with what the model computes.

# %% tags=["parameters", "hide-input"]
quick = False             # True: the book's reduced resolution

# %% tags=["hide-input"]
from gearmodel.paper import chapters, claims, findings, readings
from gearmodel.paper.claims import explain
from gearmodel.viz import glue

run = chapters.check("intro", globals())

# %% tags=["remove-cell"]
verdicts = claims.evaluate(quick)
reasons = explain.explain(verdicts, explain.facts(quick, claims.Inputs(quick).ref))
settled = readings.settle(readings.load(readings.COMMITTED))
glue.text("findings", findings.summary(verdicts, reasons, settled))

# %% [markdown]
# ## What the book finds
#
# ```{glue:md} findings
# :format: myst
# ```
#
# ## How to read it
#
# - **The model** states the equations as implemented and every reading of the paper's
#   gaps and typos, with the paper's words beside it and the reason.
# - **Results** follows the paper's section 3, figure by figure, each chapter ending with
#   the verdicts on its claims.
# - **Confronting the paper** explains where the paper's numbers can come from (step
#   size, sampling, transients, the friction coefficient, divergence), verifies the
#   numerics, and gives the scorecard of every claim.
# - **Beyond the paper** goes where the paper does not: regime maps over two parameters
#   and the safe operating region ({doc}`09_maps`), the bifurcation scenario behind the
#   diagrams, which names every transition by its orbits ({doc}`10_scenario`), and the
#   search over the paper's readings for any under which its claims hold
#   ({doc}`11_readings`).
#
# ## The scorecard at a glance
#
# ```{figure} scorecard.png
# :name: fig-intro-scorecard
# :alt: The paper's claimed intervals against the model's regimes, one row per diagram, coloured by verdict
# :width: 100%
#
# The scorecard at a glance, one row per diagram of the paper. The bottom strip of each
# row is the regime the model finds at each grid frequency; the boxes above it are the
# intervals the paper makes claims about, on the same axis, coloured by the verdict on
# each: ✔ reproduced, ≈ reproduced qualitatively, ✘ not reproduced.
# ```
#
# The picture is drawn by the {doc}`08_scorecard` chapter when the book is executed; that
# chapter gives the rules and the evidence for every claim.
#
# ## Rerunning a chapter
#
# Every chapter, this page included, is a notebook with a `parameters` cell: rerun it
# with other values with `gearmodel chapter` or `papermill` (see the repository's
# README). All frequencies are given on the paper's axis
# $\omega = \omega_{ref}\,\omega_h^*$ with the dimensionless mesh frequency $\omega_h^*$
# shown above every diagram; $\omega_{ref}$ is fitted once, in the baseline chapter.
