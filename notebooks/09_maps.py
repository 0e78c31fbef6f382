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
# # Beyond the paper: regime maps and the safe operating region
#
# The paper's conclusions (1)–(3) are design rules — keep $\omega < 213$, keep
# $k_w < 0.32$, mind the friction — but its evidence is one-dimensional cuts: a
# bifurcation diagram over $\omega$ at a few values of the other parameter. A designer of
# the braiding machine wants the region of the plane where the gear pair runs on a
# periodic orbit. This chapter computes it over three planes: $\omega$ × $k_w$,
# $\omega$ × $\mu_0$ (Coulomb friction) and $\omega$ × the bearing stiffness ratio.
#
# **Method.** Every point is the paper's own analysis at that pair of parameters, from
# the paper's initial state (no continuation): the stroboscopic section after a
# transient, classified as period-$n$ / quasi-periodic / chaotic with the maximal
# Lyapunov exponent (Benettin), or *diverged* when the state leaves $|x_i| \le 10^6$
# (black on every map, and counted). The sweep lengths are shorter than the 1-D chapters'
# (stated under each figure), so a point near a boundary may be classified differently
# from the same point in chapters 1–4. One row of a map is one task for
# `dask.distributed` (a `LocalCluster` of worker processes on this machine by default;
# set `GEARMODEL_SCHEDULER=tcp://host:8786` or the `scheduler` parameter to use a
# cluster) and one cache entry, so an interrupted map resumes where it stopped and the
# result is bitwise the same as a computation in one process (the test suite checks
# both). The maps run on the ensemble engine (`engine="auto"`, `gearmodel.model.ensemble`), as
# the unperturbed diagrams of chapters 1–4 do: lanes of frequencies advanced together on
# tabulated forcing, equal to the direct evaluation to rounding (tests/test_ensemble.py,
# chapter 7) and several times faster (bench/RESULTS.md). The same maps come from the command line:
# `python -m gearmodel map --axis k_w --values 0:0.4:21 --engine auto -o kw.npz`.

# %% tags=["parameters", "hide-input"]
quick = False             # True: the book's reduced resolution, for a fast look
scheduler = None          # None: $GEARMODEL_SCHEDULER, else a LocalCluster
n_omega = None            # frequencies of every map row (None: 281, or 36 with quick)
n_transient = None        # transient mesh periods (None: 1000, or 300 with quick)
n_points = None           # section points per point (None: 48, or 24 with quick)

# %% tags=["hide-input"]
from IPython.display import Markdown

from gearmodel.paper import chapters, study
from gearmodel.viz import plotting
from gearmodel.viz import figures as draw
from gearmodel.paper import maps as map_study

run = chapters.check("09_maps", globals())
plotting.use()
resolution = dict(n_omega=n_omega, n_transient=n_transient, n_points=n_points)
omegas, MS, _ = study.map_settings(quick, **resolution)
maps = map_study.regime_maps(quick, scheduler, **resolution)
ref = study.omega_ref(quick)
onsets = map_study.onsets(maps, omegas, ref)
settings_text = map_study.settings_text(omegas, MS)

# %% [markdown]
# ## Temperature term $k_w$
#
# Conclusion (2) of the paper: "with $k_w \ge 0.32$ the system always exhibits chaos;
# $k_w$ must be kept below 0.32". The map shows the regime at every $k_w$ from 0 to 0.4
# ($k_w$ read as an amplitude of the mesh stiffness, note 12 on the model page).

# %%
draw.map_figure(maps["k_w"], study.MAPS["k_w"].label, ref, onsets["k_w"][0])
draw.show_with_caption("M1", f"Regime (a) and maximal exponent (b) over the paper's axis and "
                       f"k_w; white triangles: the onset of sustained chaos of each row. "
                       f"{settings_text}. Black: diverged.")

# %% [markdown]
# ## Mean friction coefficient $\mu_0$ (Coulomb law)
#
# Conclusion (3) is about the passage time $t$ of the friction law; the amplitude of the
# friction itself, $\mu_0$, is a reading of ours (0.05, note 16). The map shows how much
# the diagrams depend on it, from no friction ($\mu_0 = 0$) to four times the default.

# %%
draw.map_figure(maps["mu0"], study.MAPS["mu0"].label, ref, onsets["mu0"][0])
draw.show_with_caption("M2", f"Regime (a) and maximal exponent (b) over the paper's axis and the "
                       f"Coulomb mean friction coefficient mu0 (friction switching with the "
                       f"mesh). {settings_text}.")

# %% [markdown]
# ## Bearing stiffness ratio
#
# The paper gives no bearing stiffness (we assume the ratio 1.1 of the mesh, note 4).
# This map shows what that unlisted number decides.

# %%
draw.map_figure(maps["bearing"], study.MAPS["bearing"].label, ref, onsets["bearing"][0])
draw.show_with_caption("M3", f"Regime (a) and maximal exponent (b) over the paper's axis and the "
                       f"bearing stiffness ratio (all four bearings). {settings_text}.")

# %% [markdown]
# ## The safe operating limit, row by row
#
# For each row: the onset of sustained chaos (the first chaotic frequency from which at
# least half of the next ten are chaotic, as for claim X1 in the scorecard) and the first
# diverged frequency, on the paper's axis.

# %% tags=["hide-input"]
plotting.table(map_study.table_rows(maps, onsets),
               ("map", "value", "onset of sustained chaos (w)", "first divergence (w)",
                "chaotic share of the row"))

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(map_study.summary_text(maps, onsets["k_w"][0]))

# %% tags=["hide-input"]
Markdown("""
## What the maps say about the paper's safe-speed claim
""" + map_study.findings_markdown(maps, onsets))
