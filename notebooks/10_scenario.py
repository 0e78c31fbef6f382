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
# # The bifurcation scenario
#
# The paper, and chapters 1–4 after it, read the dynamics off brute-force sweeps: every
# frequency started from one initial state, the section points counted. That says *how
# many* points a run ends on, not *which orbit* it is or *why* it changes. The field's
# standard (Kahraman & Singh 1990, Theodossiades & Natsiavas 2000, Mason & Piiroinen 2009
# for gear pairs with backlash) is to follow the periodic orbits themselves and to name
# every transition by its Floquet multipliers: a **fold** (a multiplier +1: the branch
# turns, the state jumps, with hysteresis between two folds), a **period doubling**
# (−1), a **Neimark–Sacker** point (a complex pair leaves the unit circle: a torus is
# born) and a **grazing** (the orbit touches a clearance boundary: the mesh loses or
# regains contact).
#
# **Method.** The period-1 orbits are continued in $\omega_h^*$ by pseudo-arclength
# (`gm.continuation`, shooting over the mesh-period map with the RK4 steps split at the
# ten dead-zone boundaries, so the multipliers keep fourth order); the basins of
# attraction at one frequency between the folds (`gm.basins`) find the attractors that
# coexist there, and every one of period $q > 1$ is continued as a period-$q$ branch;
# sweeps that carry the state from one frequency to the next (`gm.sweep_carried`) show
# the hysteresis; the rotation number (`gm.rotation_number`) measures how the points
# turn on the torus. The paper's axis is $\omega = \omega_{ref}\,\omega_h^*$ with the
# model's default $\omega_{ref}$ (`GearParams.omega_ref`).

# %% tags=["parameters", "hide-input"]
quick = False             # True: the book's reduced resolution, for a fast look
w_basins = 1.7            # w_h* of the basin picture (between the folds)
n_grid = None             # basin grid per side (None: 80, or 24 with quick)

# %% tags=["hide-input"]
import dataclasses

import matplotlib.pyplot as plt
import numpy as np
from IPython.display import Markdown

import gearmodel as gm
from gearmodel.book import chapters, plotting, scenario, study

run = chapters.check("10_scenario", globals())
plotting.use()
p = gm.GearParams.paper()
ref = p.omega_ref
S = scenario.settings(quick)
if n_grid is not None:
    S = dataclasses.replace(S, grid=n_grid)
sc = scenario.compute(p, S, omega_basins=w_basins)
rows = scenario.transitions(sc, ref)
d = study.diagram("baseline", study.settings(quick), lyapunov=False, params=p)


def first(kind, k=1):
    """The transitions of one kind on the period-k branches, by frequency."""
    return [r for r in rows if r["kind"] == kind and r["k"] == k]


folds1 = first("fold")
ns1 = first("neimark-sacker")
graze1 = first("grazing")
extra_k = sorted({br.k for br in sc.extra})

# %% [markdown]
# ## Figure 6a with the branches
#
# The grey points are the brute-force diagram of chapter 1 (figure 6a); over them the
# continued branches, solid where the orbit is stable and dashed where it is not, and
# every transition marked and labelled as in the table below. Panel (b) shows the
# sweeps that carry the state: up (increasing frequency) and down.

# %%
fig = scenario.scenario_figure(sc, d.bif, ref)
plt.show()
plotting.caption("S1", f"(a) The brute-force diagram of $x_{{10}}$ (grey; "
                 f"{d.bif.omega.size} frequencies, each from the paper's initial state) "
                 f"with the period-1 branch (black) and the period-"
                 f"{', '.join(map(str, extra_k)) or '(none)'} branches "
                 f"(green; continued {S.span:g} in $\\omega_h^*$ either side of "
                 f"$\\omega_h^*$ = {w_basins:g}, where the basins find them); solid: "
                 f"stable, dashed: unstable; red markers: the transitions of table S1 "
                 f"(F fold, PD period doubling, NS Neimark–Sacker, G grazing). "
                 f"(b) Carried sweeps over {S.n_omega} frequencies, {S.n_transient} "
                 f"transient mesh periods and {S.n_points} samples each, up (red) and "
                 f"down (blue).")

# %% [markdown]
# ## Every transition on the range

# %% tags=["hide-input"]
plotting.table([(r["label"], r["kind"], r["branch"], f"{r['omega']:.6f}",
                 f"{r['paper']:.2f}", r["detail"]) for r in rows],
               ("", "transition", "branch", "w_h*", "paper axis", "detail"))

# %% [markdown]
# **Table S1.** The transitions on the range, by frequency (the labels of figure S1); the
# kinds found, and what each means:

# %% tags=["hide-input"]
plotting.table([(k, scenario.EVENT_MEANING[k]) for k in scenario.EVENT_MEANING
                if any(r["kind"] == k for r in rows)], ("transition", "meaning"))

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
for r in rows:
    print(f"{r['label']:5s} {r['kind']:16s} {r['branch']:9s} w_h* = {r['omega']:.4f}"
          f"  paper {r['paper']:.4f}")

# %% [markdown]
# ## The torus past the Neimark–Sacker point

# %%
ns_turns = (abs(np.angle(ns1[0]["event"].multipliers_per_mesh_period[0])) / (2 * np.pi)
            if ns1 else None)
fig = scenario.rotation_figure(sc, ref, ns_turns)
plt.show()
plotting.caption("S2", f"(a) Rotation number per mesh period of the attractor reached "
                 f"from a state {scenario.OFFSET:g} off the unstable period-1 orbit in "
                 f"$\\delta$, around that orbit, "
                 f"at {len(sc.rotations)} frequencies past the Neimark–Sacker point "
                 f"({S.rotation_transient} transient mesh periods, "
                 f"{S.rotation_points} points); open circles: the points do not lie on a "
                 f"circle around the orbit (scenario.winds). Dashed: the angle of the "
                 f"critical multiplier "
                 f"at the Neimark–Sacker point. (b) The section points at the first "
                 f"frequency in the $(\\delta, \\dot\\delta)$ plane, at every mesh period "
                 f"(the eccentric terms' phase differs from one to the next, so the "
                 f"circle is drawn once per phase: a band).")

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
for r in sc.rotations:
    print(f"w_h* = {r.omega:.4f} (paper {r.omega * ref:.2f}): rho = {abs(r.rho):.4f}, "
          f"radius {np.nanmin(r.radius):.1e}-{np.nanmax(r.radius):.1e}, "
          + ("on a circle around the orbit" if scenario.winds(r) else
             f"not on a circle around the orbit (status: {r.status})"))

# %% [markdown]
# ## Coexisting attractors between the folds

# %%
fig = scenario.basin_figure(sc, ref)
plt.show()
plotting.caption("S3", f"Basins of attraction at $\\omega_h^*$ = {w_basins:g} "
                 f"(paper axis {w_basins * ref:.1f}): the attractor reached from each "
                 f"initial $(\\delta, \\dot\\delta)$ of a {S.grid} × {S.grid} grid, the "
                 f"other components those of the period-1 orbit continued from "
                 f"$\\omega_h^*$ = 1, after {S.basin_transient} mesh periods; stars: "
                 f"the attractors' section points; black: diverged.")

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
for a in sorted(sc.basins.attractors, key=lambda a: (a["period"], a["point"][8])):
    print(f"period-{a['period']} attractor, delta = {a['centroid'][8]:.3f}")

# %% tags=["hide-input"]
B2_LO, B2_HI = 163.3, 186.5
four = [r for r in rows if r["k"] > 1]
four_fold = [r for r in four if r["kind"] == "fold"]
four_pd = [r for r in four if r["kind"] == "period-doubling"]
stable1 = scenario.stable_intervals(sc.branch)
winding = [r for r in sc.rotations if scenario.winds(r)]
near_quarter = min((abs(abs(r.rho) - 0.25) for r in winding), default=float("nan"))
b4 = {name: scenario.band_regimes(sw, 190.0, 213.0, ref)
      for name, sw in (("brute force", d.bif), ("up", sc.up), ("down", sc.down))}
div = sum(s == "diverged" for sw in (d.bif, sc.up, sc.down) for s in sw.status)
last = stable1[-1] if stable1 else (float("nan"), float("nan"))
if len(folds1) >= 2:
    between = (sc.up.omega > folds1[0]["omega"]) & (sc.up.omega < folds1[-1]["omega"])
    apart = np.abs(sc.up.points[:, -1, 9] - sc.down.points[:, -1, 9]) > 1e-2


def w(x):
    """A frequency on the paper's axis, one decimal."""
    return f"{x * ref:.1f}"


lines = []
if len(folds1) >= 2:
    lines.append(
        f"* **Hysteresis.** The period-1 branch folds at $\\omega$ = {w(folds1[0]['omega'])} "
        f"and {w(folds1[-1]['omega'])}: between them a full-contact orbit and an orbit "
        f"that loses mesh contact coexist (the full-contact orbit grazes the mesh "
        f"clearance at {w(graze1[0]['omega']) if graze1 else '—'}); the up and down "
        f"sweeps of figure S1b end more than 0.01 apart in $x_{{10}}$ at "
        f"{np.sum(apart & between)} of their {np.sum(between)} frequencies there.")
if ns1:
    lines.append(
        f"* **Torus.** The contact-loss orbit loses stability at a Neimark–Sacker point "
        f"at $\\omega$ = {w(ns1[0]['omega'])} (angle {ns_turns:.4f} turns per mesh "
        f"period) and regains it at a second one at "
        f"{w(ns1[-1]['omega'])}; the last interval on which the computed branch is "
        f"stable is {w(last[0])}–{w(last[1])}.")
if four_fold:
    pd_text = (f" and loses its stability by a period doubling at $\\omega$ = "
               f"{w(four_pd[0]['omega'])}" if four_pd else "")
    inside = four_fold[0]["paper"] <= B2_LO <= (four_pd[0]["paper"] if four_pd else np.inf)
    torus_text = (f"the two period-1 orbits it coexists with are still stable there (the torus "
                  f"appears only at {w(ns1[0]['omega'])})" if ns1 and
                  ns1[0]["paper"] > B2_LO else "")
    lines.append(
        f"* **B2 (“four periodic points” for {B2_LO} < $\\omega$ < {B2_HI}).** The "
        f"model's period-4 orbit is an attractor of its own: it is born at a fold at "
        f"$\\omega$ = {four_fold[0]['paper']:.1f}{pd_text}. The paper's "
        f"{B2_LO} lies {'inside' if inside else 'outside'} that interval, and "
        f"{torus_text}: the period-4 band is not a 1:4 locking on a torus"
        + (f"; and the paper's band runs on to {B2_HI}, "
           f"{B2_HI - four_pd[0]['paper']:.1f} past the period doubling"
           if four_pd and four_pd[0]["paper"] < B2_HI else "")
        + ". On the torus "
        f"past the Neimark–Sacker point, the rotation numbers computed come within "
        f"{near_quarter:.4f} turn of 1/4"
        + (", none locked at it." if near_quarter > 1e-3 else "."))
else:
    lines.append(f"* **B2.** The basins at $\\omega_h^*$ = {w_basins:g} find no attractor "
                 f"of period > 1, so no period-q branch is continued here.")
lines.append(
    "* **B4 (“nine periodic points” for 190 < $\\omega$ < 213).** In that band the regimes "
    "read from the section points are: " + "; ".join(
        f"{name} " + (", ".join(f"{k} {v}" for k, v in sorted(c.items())) or "no frequency")
        for name, c in b4.items())
    + (f". No stable period-1 orbit exists between the Neimark–Sacker points "
       f"({w(ns1[0]['omega'])}–{w(ns1[-1]['omega'])}), which contain the band."
       if len(ns1) >= 2 and ns1[0]["paper"] < 190.0 and ns1[-1]["paper"] > 213.0 else "."))
lines.append(
    f"* **B7 (divergence for $\\omega$ > 264.7).** The period-1 branch is stable from "
    f"{w(last[0])} to {w(last[1])}, and {div} of the "
    f"{d.bif.omega.size + 2 * sc.up.omega.size} runs of figure S1 diverge"
    + (": the model has a stable, bounded orbit where the paper reports divergence."
       if last[0] * ref < 264.7 < last[1] * ref else "."))
Markdown("## What this means for the paper's claims\n\n" + "\n".join(lines))

# %% [markdown]
# ## Figures 13a, 22a and 32a with their branches
#
# The same continuation on the cases of chapters 2–4: the temperature term
# $k_w = 0.248$ (figure 13a), Coulomb friction (22a) and smoothed Coulomb friction (32a),
# friction switching with the mesh (passage time 0, as the claims are judged; the
# continuation needs a forcing periodic with the mesh).

# %%
CASES = (("kw_0.248", "13a"), ("coulomb", "22a"), ("smoothed", "32a"))
panels, case_rows = [], {}
for case, fig_no in CASES:
    pc = study.case_params(case)
    brc = gm.continuation(pc, 1.0, 3.1)
    dc = study.diagram(case, study.settings(quick), lyapunov=False)
    panels.append((f"figure {fig_no}: {study.CASES[case].description}", dc.bif, brc, pc))
    case_rows[case] = scenario.branch_rows(brc, ref)
fig = scenario.cases_figure(panels, ref)
plt.show()
plotting.caption("S4", "Figures 13a, 22a and 32a redrawn: the brute-force diagram (grey, "
                 "each frequency from the paper's initial state) with the continued "
                 "period-1 branch (solid: stable, dashed: unstable) and its transitions "
                 "(labels as in table S2).")

# %% tags=["hide-input"]
plotting.table([(f"figure {fig_no}", r["label"], r["kind"], f"{r['omega']:.6f}",
                 f"{r['paper']:.2f}", r["detail"])
                for case, fig_no in CASES for r in case_rows[case]],
               ("", "", "transition", "w_h*", "paper axis", "detail"))

# %% [markdown]
# **Table S2.** The transitions of the period-1 branches of figure S4.

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
for case, fig_no in CASES:
    print(f"figure {fig_no}: " + ", ".join(f"{r['label']} {r['paper']:.4f}"
                                         for r in case_rows[case]))
