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
# # The model as implemented
#
# The paper's dimensionless system (10)–(19) is the model. This page states it as the code
# computes it (`gearmodel/model/gear.py`), lists every parameter with its source, and gives
# every reading of the paper's gaps and typos with the paper's words beside it and the
# reason for the choice. Each reading is a field of `GearParams`, so every alternative can
# be run.

# %% tags=["parameters", "hide-input"]
quick = False   # (no heavy computation on this page)

# %% tags=["hide-input"]
from gearmodel.paper import chapters, summaries
from gearmodel.viz import plotting, schematics
from gearmodel.viz import figures as draw

run = chapters.check("00_model", globals())
plotting.use()

# %% [markdown]
# ## Figures 4 and 5, redrawn

# %%
schematics.figure4()
draw.show_with_caption("4", "Dynamic model of the gear pair (redrawn): two gears on bearings "
                       "with stiffness, damping and backlash in x and y, joined by the "
                       "time-varying mesh stiffness $k_h(t)$, the mesh damping $c_h$ and the "
                       "backlash $b$; excited by the transmission error $e(t)$, eccentric "
                       "forces, tooth friction and the torques.")

# %%
schematics.figure5()
draw.show_with_caption("5", "Spread angles of the driving gear (redrawn, values of section 2.3.1); "
                       "the friction coefficient changes sign at the pitch point C.")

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
# $s = (\alpha_C-\alpha_A) - \mathrm{mod}(\Omega_p t, \alpha_D-\alpha_A)$. A test checks the
# code against an independent transcription of these lines for every reading.

# %% [markdown]
# ## Parameters

# %%
plotting.table(summaries.parameter_rows(), ("field", "default", "range", "meaning", "source"))

# %% [markdown]
# ## Readings of the paper's gaps and typos
#
# Numbers 1–24 are those of the model notes; 25–31 are choices this implementation had to
# make on top. "Switch" names the `GearParams` field (or function argument) that selects
# the alternative.
#
# | # | the paper's text | our reading (default) | switch | reason |
# |---|---|---|---|---|
# | 1 | "…" in (11), (15), (19) | line continuations; nothing is missing | — | substituting (1) into (10)–(19) leaves no term out |
# | 2 | (11): "$-2(\gamma_{h1}+\delta_{ch1})x_{10} - \dots + \eta_{11} f_h(x_9)$" | $-\eta f(x_9)$ in (11), $+$ in (15) | `mesh_sign="literal"` | Newton's law on (1): the mesh force acts on the two gears with opposite signs, and damping and stiffness of one force share a sign |
# | 3 | "$\eta_{11} = 1-(\varepsilon+\delta_\varepsilon)\cos[\dots]$" and "$\eta_{11} = 1.1$" | $\eta(t) = 1.1\,[1-\varepsilon\cos\theta]$ | `eta_h=1.0` | 1.1 read as the mean of the time-varying ratio |
# | 4 | $\eta_{px}, \eta_{py}, \eta_{gx}, \eta_{gy}$ never given | 1.1 (assumption) | `bearing=`, `eta_px=` … | the most consequential gap; the baseline chapter shows 0.8 and 1.5 |
# | 5 | "$\eta_{py} = k_{py}/m_p\omega_n$" | $k/(m\,\omega_n^2)$ | — | a stiffness ratio needs $\omega_n^2$ |
# | 6 | $\varepsilon$ (eq. 5e) has no value | $k_v/k_0 = 1.12\times10^7/2.23\times10^8 = 0.0502$ | `eps=` | from the listed stiffnesses |
# | 7 | $k_w$ "amplitude of the stiffness fluctuation", but inside the cosine | amplitude: $\varepsilon + k_w$ | `kw_mode="phase"` | as a phase it cannot change the regime; the k_w chapter shows both |
# | 8 | eccentric term divided by $z_1$ in (11), by $z^2$ in (13), (15), (17) | $\rho^*(\omega_h^*/z)^2$ everywhere, argument $\omega_h^* t/z$ | `eccentric="literal"` | an acceleration $\rho\,\Omega^2$ at the shaft speed $\Omega = \omega_h/z$ |
# | 9 | "$F^*_{gy} = 0.2$, $F^*_{gy} = -0.2$", $F^*_{gx}$ missing | $F^*_{gy} = 0.2$ with the sign of (15); $F^*_{gx} = 0.02$ | `F_gy=`, `F_gx=` | a typo; symmetric with $F^*_{px}$ |
# | 10 | $e_v^* = 0.05$ while $e_v/b_c = 0.034/0.068 = 0.5$ | 0.05 as listed | `e_v=0.5` | the listed value; 0.5 shown in the baseline chapter |
# | 11 | physical $m$, $J$, $R$, $k_0$ | dimensionless form only | — | $R^2/J$ and $m_e$ disagree, so $\omega_n$ is unreliable |
# | 12 | $\delta_F$ in both torque equations, kept in (19) | follow (19) | — | the dimensionless equation is the model |
# | 13 | "$S_{avg} = 0.991\ \mu m$" | $\mu_0 = 0.05$ | `mu0=0.991` | a roughness, not a coefficient; the literal value is shown in the Coulomb chapter |
# | 14 | $F_1^*, F_2^*, F_3^*$, $\Lambda_i$, $n$, $R_i(t)$, $\kappa$, $\sigma$ unspecified | one effective tooth pair, $F_1^*=F_2^*=F_3^*=\mu(t)W$; $\kappa = 50$, $\sigma = 1.6$ | `kappa=`, `sigma_c=` | the simplest closure consistent with (13), (17), (19) |
# | 15 | "$t = (\alpha_D-\alpha_A)/\Omega_p$" | reversal synchronous with the mesh, $\Omega_p = (\alpha_D-\alpha_A)\omega_h^*/2\pi$ | `t_pass=` | one base pitch per mesh period |
# | 16 | "$0.05 < t < 0.0581$" | a labelled passage-time sensitivity, step $\le t/10$ | `t_pass=` | the step size of the paper is 0.05 itself |
# | 17 | perturbation sigmas partly missing; per step or per run not said | drawn every RK4 step and held over it; sd 0.001 for the unlisted ones | `noise_mode="per_run"`, `sigma_*=` | stated; noise is then tied to the step size |
# | 18 | "step size $t = 0.05$" | $h = T/\lceil T/0.05\rceil$, samples exactly at $kT$ | `sampling="nearest"` | 0.05 does not divide $T$; see the numerics chapter |
# | 19 | transient length not stated | 2000 mesh periods | `n_transient=` | the slowest mode decays at $\approx 0.003$ per unit time |
# | 20 | Poincaré section | sampled at the mesh period $T$ | — | the eccentric period $zT$ leaves an imprint below $2\times10^{-5}$ |
# | 21 | "x10" on the diagrams | $x_{10}$ at the section | any state | as stated |
# | 22 | initial conditions $x_{odd} = 0$, $x_{even} = -0.1$ | the paper's, for every $\omega$ (no continuation) | `x0=` | coexisting attractors exist |
# | 23 | the $\omega$ axis (≈100–280) | $\omega = \omega_{ref}\,\omega_h^*$, $\omega_{ref}$ fitted to the first period-4 orbit | `omega_ref=` | the text's conversions disagree with each other |
# | 24 | "divergent and uncontrollable" | divergence = non-finite state or $|x_i| > 10^6$, its own regime | `bound=` | a damped system with bounded forcing does not diverge |
# | 25 | "$\gamma_{pg} = 0.01$", $\gamma_{h1-3}$ not listed | $\gamma_{h1}=\gamma_{h2}=\gamma_{h3}=0.01$ | `gamma_h1=` … | the only mesh damping listed; equal masses make the three equal |
# | 26 | — (numerical) | the Coulomb cycle restarts exactly on a stage time $t = kT$: the right limit is used there | — | rounding otherwise picks either side of the jump at random, and a period-1 orbit looks aperiodic (a test guards it) |
# | 27 | "$(\omega_h^*+\delta_{\omega_h^*})t$" | the frequency perturbation integrates into the phase | — | a per-step frequency jump multiplied by $t$ would be a phase jump growing with $t$ |
# | 28 | signs of $F_1^*$, $F_2^*$, $F_3^*$ | as printed: $+$ in (13), $-$ in (17), $+$ in (19); $W$ signed | — | as printed |
# | 29 | "maximum Lyapunov exponent" | Benettin's two trajectories, $d_0 = 10^{-8}$, renormalised every mesh period, 1000 periods after 1000 transient; chaos when $\lambda > 2\times 10^{-3}$ | `lyap_*` settings | works for the non-smooth model; the threshold is above the scatter of a zero exponent |
# | 30 | "periodic points" | period-$n$ when $(x_9, x_{10})$ at the section repeat after $n \le 32$ samples within $10^{-4} + 10^{-3}\times$size | `gearmodel.api.CLASSIFY` | in backlash units |
# | 31 | — | every regime boundary is read on the fitted axis; only $\omega_{ref}$ is fitted | — | one number fitted, the rest predicted |
# | 32 | — (the forcing period) | the model is periodic over $Z = 30$ mesh periods (the eccentric terms run at $\omega_h^*/z$, $z_1 = z_2 = 30$); an orbit "period-1" on the mesh-period section is strictly a fixed point of the 30-fold map: `gm.periodic_orbit` shoots that map (`forcing="exact"`) and reports `multipliers_per_mesh_period` (the 30th roots); `gm.continuation` follows the first mesh period's map (`forcing="mesh"`) | `forcing=` | single shooting over 30 periods fails past the fold at $\omega_h^* \approx 1.806$ (multipliers ~$10^3$); on the stable parts the two maps' events agree to $10^{-4}$ (`gearmodel/orbits.py`) |
#
# **The forcing period (reading 32).** The mesh terms repeat every mesh period $T$, but the
# eccentric terms run at $\omega_h^*/z_1$ and $\omega_h^*/z_2$ with $z_1 = z_2 = 30$, so the
# model is periodic only over $30\,T$. An orbit with one point on the mesh-period section
# (the book's "period-1") is strictly a fixed point of the 30-fold map, and a period-$k$
# one of the lcm$(k, 30)$-fold map; the eccentric imprint on $(\delta, \dot\delta)$ at the
# section is below $2\times10^{-5}$, which is why the sweeps see period-1 (some cells of
# the maps see "period-30"). gearmodel handles it explicitly: `gm.periodic_orbit` shoots
# the 30-period map (`forcing="exact"`) and reports both its multipliers and
# `multipliers_per_mesh_period` (their 30th roots, the numbers comparable with the mesh
# map's); `gm.continuation` follows the first mesh period's map by default
# (`forcing="mesh"`), because Newton's method over 30 periods converges only linearly on
# the strongly unstable orbits past the fold at $\omega_h^* \approx 1.806$ (multipliers of
# order $10^3$ over 30 periods), while on the stable parts the two maps' events agree to
# $10^{-4}$ in $\omega_h^*$; the carried sweeps and basins restart at multiples of $30\,T$,
# where every forcing term has phase 0.

# %% [markdown]
# ## Could another reading do better?
#
# Chapter 11 searches the readings above (and the unknowns the paper leaves open) for
# those under which the paper's claims hold; what it finds about the claims that most
# depend on a reading is stated here, from the committed search result.

# %% tags=["hide-input"]
from IPython.display import Markdown  # noqa: E402

from gearmodel.paper import readings  # noqa: E402

Markdown(readings.model_page_note(readings.load(readings.COMMITTED)))
