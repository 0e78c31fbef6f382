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
# (ch-model)=
# # The model as implemented
#
# {glue:md}`model-opening:myst`
#
# The paper's dimensionless system (10)–(19) {cite}`zhang2021braiding` is the model. This
# page states it as the code computes it (`gearmodel/model/gear.py`), lists every parameter
# with its source, and gives every reading of the paper's gaps and typos with the paper's
# words beside it and the reason for the choice. Each reading is a field of `GearParams`,
# so every alternative can be run.

# %% tags=["parameters", "hide-input"]
quick = False   # (no heavy computation on this page)

# %% tags=["hide-input"]
import numpy as np

import gearmodel as gm
from gearmodel.paper import captions, chapters, model_readings, numerics, summaries
from gearmodel.viz import glue, plotting, schematics

run = chapters.check("00_model", globals())
plotting.use()

# %% [markdown]
# ## The paper's figures 4 and 5, redrawn

# %% tags=["remove-output"]
glue.figure("fig-model-gear-pair", schematics.figure4(), captions.paper_caption(
    4, "Dynamic model of the gear pair (redrawn): two gears on bearings with stiffness, "
    "damping and backlash in x and y, joined by the time-varying mesh stiffness $k_h(t)$, "
    "the mesh damping $c_h$ and the backlash $b$; excited by the transmission error $e(t)$, "
    "eccentric forces, tooth friction and the torques."))
glue.figure("fig-model-spread-angles", schematics.figure5(), captions.paper_caption(
    5, "Spread angles of the driving gear (redrawn, values of section 2.3.1); the friction "
    "coefficient changes sign at the pitch point C."))

# %% [markdown]
# ```{glue:figure} fig-model-gear-pair
# :name: fig-model-gear-pair
# :alt: Schematic of the gear pair on its bearings, with the mesh spring, damper and backlash
#
# {glue:md}`fig-model-gear-pair-caption:myst`
# ```
#
# ```{glue:figure} fig-model-spread-angles
# :name: fig-model-spread-angles
# :alt: Spread angles of the driving gear along the line of action, with the pitch point C
#
# {glue:md}`fig-model-spread-angles-caption:myst`
# ```

# %% [markdown]
# ## Equations as computed
#
# States, all scaled by the backlash ($b^* = 1$): $x = (y_p, \dot y_p, x_p, \dot x_p, y_g,
# \dot y_g, x_g, \dot x_g, \delta, \dot\delta)$; $t$ is dimensionless time. With the mesh
# phase $\theta = (\omega_h^* + \delta_\omega)t + \varphi$ ($\varphi$ the integrated
# frequency perturbation) and $W_2 = (\omega_h^*+\delta_\omega)^2$:
#
# $$f(u) = u - \mathrm{clip}(u, -1, 1), \qquad
#   \eta(t) = \eta_h\,[1 - (\varepsilon + \delta_\varepsilon + k_w)\cos\theta],$$
#
# $$W = \eta f(x_9) + 2(\gamma_{h3}+\delta_{ch3})x_{10}, \qquad F_f = \mu(t)\,W,$$
#
# $$\begin{aligned}
# \dot x_2 &= -2(\gamma_{py}+\delta_{py})x_2 - \eta_{py} f(x_1) - 2(\gamma_{h1}+\delta_{ch1})x_{10}
#   - \eta f(x_9) - F^*_{py} - \rho_p^* \tfrac{W_2}{z_1^2}\sin\tfrac{\theta}{z_1},\\
# \dot x_4 &= -2(\gamma_{px}+\delta_{px})x_4 - \eta_{px} f(x_3) + F_f - F^*_{px}
#   - \rho_p^*\tfrac{W_2}{z_1^2}\cos\tfrac{\theta}{z_1},\\
# \dot x_6 &= -2(\gamma_{gy}+\delta_{gy})x_6 - \eta_{gy} f(x_5) + 2(\gamma_{h2}+\delta_{ch2})x_{10}
#   + \eta f(x_9) + F^*_{gy} + \rho_g^*\tfrac{W_2}{z_2^2}\sin\tfrac{\theta}{z_2},\\
# \dot x_8 &= -2(\gamma_{gx}+\delta_{gx})x_8 - \eta_{gx} f(x_7) - F_f + F^*_{gx}
#   + \rho_g^*\tfrac{W_2}{z_2^2}\cos\tfrac{\theta}{z_2},\\
# \dot x_{10} &= \dot x_2 - \dot x_6 - 2(\gamma_{h3}+\delta_{ch3})x_{10} - \eta f(x_9) + F_0^*
#   + e_v^* W_2 \sin\theta + \delta_F^* + F_f,
# \end{aligned}$$
#
# and $\dot x_{2k-1} = x_{2k}$. The friction coefficient $\mu(t)$ is 0, the Coulomb law
# $\mu_0\,\mathrm{sign}(s)$ or the smoothed law of eq. (7), with
# $s = (\alpha_C-\alpha_A) - \mathrm{mod}(\Omega_p t, \alpha_D-\alpha_A)$. The code is
# checked against an independent transcription of these lines under every reading
# ({doc}`12_computing`).

# %% [markdown]
# ## Parameters

# %% tags=["remove-output"]
rows = summaries.parameter_rows()
glue.table("tab-model-parameters", plotting.table(rows, ("field", "default", "range",
                                                          "meaning", "source")).data)
glue.text("model-opening", summaries.model_opening(rows))

# %% [markdown]
# :::{table} The parameters of the model, their defaults, ranges and sources
# :name: tab-model-parameters
#
# ```{glue:md} tab-model-parameters
# :format: myst
# ```
# :::

# %% [markdown]
# ## Readings of the paper's gaps and typos
#
# {glue:md}`readings-numbering:myst` "Switch" names the `GearParams` field (or function
# argument) that selects the alternative.
#
# :::{table} Readings of the paper's gaps and typos
# :name: tab-model-readings
#
# ```{glue:md} tab-model-readings
# :format: myst
# ```
# :::
#
# **The forcing period ({glue:md}`reading-forcing:myst`).** The mesh terms repeat every
# mesh period $T$, but the eccentric terms run at $\omega_h^*/z_1$ and $\omega_h^*/z_2$
# with $z_1 = z_2 = 30$, so the model is periodic only over $30\,T$. An orbit with one
# point on the mesh-period section (the book's "period-1") is strictly a fixed point of
# the 30-fold map, and a period-$k$ one of the lcm$(k, 30)$-fold map. Measured here:
# {glue:md}`model-imprint:myst`. gearmodel handles it
# explicitly: `gm.periodic_orbit` shoots the 30-period map (`forcing="exact"`) and reports
# both its multipliers and `multipliers_per_mesh_period` (their 30th roots, the numbers
# comparable with the mesh map's); `gm.continuation` follows the first mesh period's map
# by default (`forcing="mesh"`), because single shooting over 30 periods converges only
# linearly on the strongly unstable orbits past the branch's folds (over 30 periods their
# multipliers are those per mesh period to the 30th power, {doc}`10_scenario` gives them
# along the branch). With `forcing="exact", segments=30` it follows the exact map by
# multiple shooting, one segment per mesh period, past the folds;
# {numref}`tab-scenario-exact` sets the events of the two maps side by side. The carried sweeps and basins restart at multiples of $30\,T$, where every
# forcing term has phase 0.

# %% tags=["remove-output", "nbval-check-output"]
glue.table("tab-model-readings", model_readings.table())
glue.text("readings-numbering", model_readings.numbering_text())
glue.text("reading-forcing", model_readings.ref("forcing_period"))
p = gm.GearParams.paper()
looked = np.linspace(1.0, 3.1, 15)
imprint = numerics.eccentric_imprint(p, looked, 2000)
glue.text("model-imprint", numerics.imprint_text(*imprint, gm.api.CLASSIFY["atol"],
                                                 p.omega_ref, looked=looked.size))

# %% [markdown]
# ## Could another reading do better?
#
# {ref}`The readings chapter <ch-readings>` searches the readings above (and the unknowns
# the paper leaves open) for those under which the paper's claims hold; what it finds about
# the claims that most depend on a reading is stated here, from the committed search
# result.

# %% tags=["hide-input"]
from IPython.display import Markdown  # noqa: E402

from gearmodel.paper import readings  # noqa: E402

Markdown(readings.model_page_note(readings.load(readings.COMMITTED)))
