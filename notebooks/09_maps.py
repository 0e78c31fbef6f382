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
# (ch-maps)=
# # Beyond the paper: regime maps and the safe operating region
#
# {glue:md}`maps-lead:myst`
#
# The paper's conclusions (1)–(3) are design rules — keep $\omega < 213$, keep
# $k_w < 0.32$, mind the friction — but its evidence is one-dimensional cuts: a
# bifurcation diagram over $\omega$ at a few values of the other parameter. A designer of
# the braiding machine wants the region of the plane where the gear pair runs on a
# periodic orbit. This chapter computes it over the planes $\omega$ × $k_w$,
# $\omega$ × $\mu_0$ (Coulomb friction) and $\omega$ × the bearing stiffness ratio.
#
# **Method.** Every point is the paper's own analysis at that pair of parameters, from
# the paper's initial state (no continuation): the stroboscopic section after a
# transient, classified as period-$n$ / quasi-periodic / chaotic with the maximal
# Lyapunov exponent (Benettin {cite}`benettin1980`), or *diverged* when the state leaves
# $|x_i| \le 10^6$ (black on every map, and counted). The sweep lengths are shorter than
# those of the {ref}`baseline <ch-baseline>`, {ref}`temperature <ch-temperature>`,
# {ref}`Coulomb <ch-coulomb>` and {ref}`smoothed-friction <ch-smoothed>` chapters (stated
# under each figure), so a point near a boundary may be classified differently from the
# same point there. Every point is computed on its own, with the integration of those
# chapters' unperturbed diagrams, so a map is the same whether it is computed at once or
# in parts; how the maps are computed is told in {doc}`12_computing`.

# %% tags=["parameters", "hide-input"]
quick = False             # True: the book's reduced resolution, for a fast look
scheduler = None          # None: $GEARMODEL_SCHEDULER, else a LocalCluster
n_omega = None            # frequencies of every map row (None: 281, or 36 with quick)
n_transient = None        # transient mesh periods (None: 1000, or 300 with quick)
n_points = None           # section points per point (None: 48, or 24 with quick)

# %% tags=["hide-input"]
from IPython.display import Markdown

from gearmodel.paper import chapters, model_readings, study
from gearmodel.paper import maps as map_study
from gearmodel.viz import figures as draw
from gearmodel.viz import glue, plotting

run = chapters.check("09_maps", globals())
plotting.use()
resolution = dict(n_omega=n_omega, n_transient=n_transient, n_points=n_points)
omegas, MS, _ = study.map_settings(quick, **resolution)
maps = map_study.regime_maps(quick, scheduler, **resolution)
ref = study.omega_ref(quick)
onsets = map_study.onsets(maps, omegas, ref)
glue.text("maps-lead", map_study.lead(maps, onsets))
glue.text("reading-kw_phase", model_readings.ref("kw_phase"))
glue.text("reading-mu0", model_readings.ref("mu0"))
glue.text("reading-bearing", model_readings.ref("bearing"))

# %% [markdown]
# ## Temperature term $k_w$
#
# Conclusion (2) of the paper: "with $k_w \ge 0.32$ the system always exhibits chaos;
# $k_w$ must be kept below 0.32". {numref}`fig-maps-kw` shows the regime at every $k_w$
# from 0 to 0.4 ($k_w$ read as an amplitude of the mesh stiffness,
# {glue:md}`reading-kw_phase:myst` on the model page).

# %% tags=["remove-output"]
fig = draw.map_figure(maps["k_w"], study.MAPS["k_w"].label, ref, onsets["k_w"][0])
glue.figure("fig-maps-kw", fig, map_study.caption("k_w", omegas, MS))

# %% [markdown]
# ```{glue:figure} fig-maps-kw
# :name: fig-maps-kw
# :alt: Regime map and maximal exponent over the frequency and the temperature term k_w
#
# {glue:md}`fig-maps-kw-caption:myst`
# ```
#
# ## Mean friction coefficient $\mu_0$ (Coulomb law)
#
# Conclusion (3) is about the passage time $t$ of the friction law; the amplitude of the
# friction itself, $\mu_0$, is a reading of ours (0.05, {glue:md}`reading-mu0:myst`).
# {numref}`fig-maps-mu0` shows how much the diagrams depend on it, from no friction
# ($\mu_0 = 0$) to four times the default.

# %% tags=["remove-output"]
fig = draw.map_figure(maps["mu0"], study.MAPS["mu0"].label, ref, onsets["mu0"][0])
glue.figure("fig-maps-mu0", fig, map_study.caption("mu0", omegas, MS))

# %% [markdown]
# ```{glue:figure} fig-maps-mu0
# :name: fig-maps-mu0
# :alt: Regime map and maximal exponent over the frequency and the friction coefficient mu0
#
# {glue:md}`fig-maps-mu0-caption:myst`
# ```
#
# ## Bearing stiffness ratio
#
# The paper gives no bearing stiffness (we assume the ratio 1.1 of the mesh,
# {glue:md}`reading-bearing:myst`). {numref}`fig-maps-bearing` shows what that unlisted
# number decides.

# %% tags=["remove-output"]
fig = draw.map_figure(maps["bearing"], study.MAPS["bearing"].label, ref,
                      onsets["bearing"][0])
glue.figure("fig-maps-bearing", fig, map_study.caption("bearing", omegas, MS))

# %% [markdown]
# ```{glue:figure} fig-maps-bearing
# :name: fig-maps-bearing
# :alt: Regime map and maximal exponent over the frequency and the bearing stiffness ratio
#
# {glue:md}`fig-maps-bearing-caption:myst`
# ```
#
# ## The safe operating limit, row by row
#
# For each row of the maps, {numref}`tab-maps-onsets` gives the onset of sustained
# chaos ({glue:md}`maps-onset-rule:myst`, as for claim X1 in the
# {ref}`scorecard <ch-scorecard>`) and the first
# diverged frequency, on the paper's axis; the counts under it summarise the maps.

# %% tags=["remove-output", "nbval-check-output"]
glue.table("tab-maps-onsets", map_study.onsets_table(maps, onsets))
glue.text("maps-onset-rule", map_study.onset_rule_text())

# %% [markdown]
# ::::{dropdown} The onsets of every row of the maps
# :::{table} Onset of sustained chaos, first divergence and chaotic share of every map row
# :name: tab-maps-onsets
#
# ```{glue:md} tab-maps-onsets
# :format: myst
# ```
# :::
# ::::

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(map_study.summary_text(maps, onsets["k_w"][0]))

# %% tags=["hide-input"]
Markdown("""
## What the maps say about the paper's safe-speed claim
""" + map_study.findings_markdown(maps, onsets))
