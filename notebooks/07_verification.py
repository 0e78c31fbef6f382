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
# (ch-verification)=
# # Numerical verification
#
# {glue:md}`verification-opening:myst`
#
# Every number in this book comes from the same fixed-step RK4 scheme. Here it is checked:
# convergence in the step size, agreement with an adaptive high-order integrator, Lyapunov
# exponents of textbook systems against published values, an invariant of the gear
# model's spectrum, the two sweep engines against each other, and the exponent against
# the bifurcation diagram. The package's tests assert the same properties
# ({doc}`12_computing`).

# %% tags=["parameters", "hide-input"]
quick = False             # True: the book's reduced resolution, for a fast look
w_periodic = 1.2          # w_h*: a period-1 regime in which no dead-zone kink is crossed
w_chaotic = 2.3           # w_h*: a chaotic regime

# %% tags=["hide-input"]
from IPython.display import Markdown

import gearmodel as gm
from gearmodel.paper import chapters, study
from gearmodel.viz import glue, plotting
from gearmodel.paper import verification as ver
from gearmodel.paper import verification_text as vtext
from gearmodel.paper.stability import report as stability_report

run = chapters.check("07_verification", globals())
plotting.use()
p = gm.GearParams.paper()
ref = study.omega_ref(quick)

# %% [markdown]
# (sec-verification-convergence)=
# ## Convergence in the step size
#
# Poincaré samples over 20 periods from a point on the orbit (smooth: no kink crossed) and
# from the paper's initial state (every coordinate starts inside its dead zone, so kinks are
# crossed during the transient), against a reference with $h_{max} = 0.05/16$.

# %% tags=["remove-output"]
x_orbit = ver.orbit_point(p, w_periodic)
starts = (("on the orbit", x_orbit), ("from the paper's x0", gm.PAPER_X0))
rows = ver.convergence_rows(p, w_periodic, starts)
glue.figure("fig-verification-convergence", plotting.convergence_figure(ver.STEPS, rows),
            f"Step-size convergence of the Poincaré samples at w_h* = {w_periodic}.")

# %% [markdown]
# ```{glue:figure} fig-verification-convergence
# :name: fig-verification-convergence
# :alt: Error of the Poincaré samples against the step size, on a log-log scale
#
# {glue:md}`fig-verification-convergence-caption:myst`
# ```

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(vtext.convergence_text(rows))

# %% tags=["hide-input"]
split_rows = ver.convergence_rows(p, w_periodic, starts, split=True)
Markdown(vtext.split_text(rows, split_rows))

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(vtext.convergence_text(split_rows, "split steps, "))

# %% [markdown]
# (sec-verification-dop853)=
# ## Cross-check against scipy's DOP853
#
# DOP853 is the adaptive Dormand–Prince integrator of order 8 {cite}`hairer1993`.

# %%
dop853 = ver.dop853_difference(p, w_periodic, x_orbit)

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(f"max |RK4 (h <= 0.0125) - DOP853 (rtol 1e-10)| over 20 periods: "
      f"{dop853:.0e}")

# %% [markdown]
# (sec-verification-textbook)=
# ## Exponents of textbook systems
#
# Lorenz {cite}`lorenz1963` ($\sigma = 10$, $\rho = 28$, $\beta = 8/3$):
# $\lambda_1 \approx 0.9056$, the sum is exactly $-(\sigma + 1 + \beta) = -13.667$
# {cite}`sprott2003`. A linear system: the exponents are the real parts of the eigenvalues.
# Lorenz at $\rho = 20$ has stable fixed points.

# %%
lam_b, lam_err = ver.lorenz_max_lyapunov(with_error=True)
spec = ver.lorenz_spectrum()
lin = ver.linear_spectrum()
stable = ver.lorenz_max_lyapunov(ver.LORENZ_STABLE, 20000, 50000)

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(vtext.textbook_text(lam_b, spec, lin, stable, lam_err))

# %% [markdown]
# (sec-verification-spectrum)=
# ## The gear model's spectrum
#
# The gear model is piecewise linear, so the variational equations exist almost everywhere
# and the QR method {cite}`shimada1979` applies. The sum of the exponents equals the time
# average of the Jacobian's trace, $-2\sum\gamma$ = {glue:md}`verification-trace:myst`
# without friction.

# %%
gspec_p, gerr_p = gm.lyapunov_spectrum(p, w_periodic, 300, 600, with_error=True)
gspec_c, gerr_c = gm.lyapunov_spectrum(p, w_chaotic, 1000, 3000, with_error=True)
lam_c, lam_c_err = gm.max_lyapunov(p, w_chaotic, 1000, 3000, with_error=True)

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(f"w_h* = {w_periodic}: largest {gspec_p[0]:+.4f} ± {gerr_p[0]:.4f}, "
      f"sum {gspec_p.sum():.4f}")
print(f"w_h* = {w_chaotic}: largest {gspec_c[0]:+.4f} ± {gerr_c[0]:.4f} (QR) vs "
      f"{lam_c:+.4f} ± {lam_c_err:.4f} (Benettin), sum {gspec_c.sum():.4f}")
glue.text("verification-trace", f"{ver.damping_trace(p):.4f}")

# %% [markdown]
# (sec-verification-engines)=
# ## The two sweep engines
#
# Every diagram of the book is computed by an engine that integrates many frequencies
# side by side and reads the forcing of the unperturbed cases from a table of its phase; a
# direct engine integrates one frequency at a time and evaluates the forcing at every RK4
# stage (how the two are built and tested: {doc}`12_computing`).
# Both engines take the same steps and differ by rounding (the table's exact phase
# $\pi q/N$ against the rounded $\omega\, i h$). On an attracting periodic orbit that
# difference stays at rounding level. On a chaotic one it grows until the sampled points
# are different points of the same attractor, so there only the regime can be compared;
# and where an orbit is barely attracting, or two attractors coexist, the rounding
# difference can leave the two runs on different phases or orbits, as a different initial
# state would. Here the baseline diagram (the sensitivity grid) is computed on both.

# %%
cmp = study.engine_comparison("baseline", study.settings(quick, "sensitivity"))

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(vtext.engine_text(cmp, ref))

# %% [markdown]
# The perturbed diagrams ({doc}`05_perturbation`) are compared in the same way on the case
# of {numref}`fig-paper-48` (every perturbation of the paper's section 3.4, $\delta_F^*$
# with standard deviation 0.12), on every third frequency of the sensitivity grid. Both
# engines draw the same noise at each frequency but evaluate the forcing's sines and
# cosines by different routines, so the two runs differ by rounding from the first step.
# Where the noisy orbit is strongly attracting they stay together; elsewhere the noise and
# the dynamics amplify that rounding until the sampled points are different draws of the
# same noisy orbit, and what can be compared is the spread of the section, the quantity
# {ref}`the perturbation chapter <ch-perturbation>` reads.

# %%
cmp_p = study.perturbed_engine_comparison(
    "sigmaF_0.12", study.settings(quick, "sensitivity").coarser(3))

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(vtext.perturbed_engine_text(cmp_p))

# %% [markdown]
# (sec-verification-exponent)=
# ## The exponent against the bifurcation diagram
#
# Where the diagram shows a finite set of points, an attracting periodic orbit, its
# exponent should be negative (zero only at a bifurcation); where it shows a cloud,
# positive (chaos) or about zero (quasi-periodicity). The table counts the
# grid frequencies of {numref}`fig-paper-6` (the paper's figure 6) by regime and sign of the
# exponent.

# %%
d = study.diagram("baseline", study.settings(quick), omega_ref=ref)
counts = ver.exponent_against_diagram(d, study.CHAOS_THRESHOLD)

# %% tags=["nbval-check", "hide-input"]
# NBVAL_CHECK_OUTPUT
print(vtext.exponent_text(counts, study.CHAOS_THRESHOLD))

# %% [markdown]
# (sec-verification-judged)=
# ## The judged quantities under the numerical settings
#
# The checks above verify the scheme at single points; the scorecard judges regime
# boundaries and shares. {numref}`tab-verification-judged` gives them again under half
# the step, the split step of the section above and twice the transients, from the
# committed stability study (`make stability`), which judges every claim under each
# setting of its design (the scorecard shows each verdict's agreement).
# {glue:md}`tab-verification-judged-moves:myst`

# %% tags=["remove-output"]
stability_report.glue_quantities()

# %% [markdown]
# :::{table} The judged quantities of the baseline and each claim's share under the numerical settings
# :name: tab-verification-judged
#
# ```{glue:md} tab-verification-judged
# :format: myst
# ```
# :::
#
# {glue:md}`tab-verification-judged-caption:myst`

# %% tags=["remove-output"]
glue.text("verification-opening", vtext.opening(rows, dop853, lam_b, counts,
                                              study.CHAOS_THRESHOLD, lam_err))
