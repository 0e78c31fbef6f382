"""An independent plain-numpy transcription of eqs. (10)-(19), written from the paper and
the readings of the model notes (not from gearmodel/model/gear.py), for the RHS test."""

import math

import numpy as np


def f(u):
    if u > 1.0:
        return u - 1.0
    if u < -1.0:
        return u + 1.0
    return 0.0


def mu_of_t(t, w_eff_t, prm):
    law = prm["friction"]
    if law == "none":
        return 0.0
    aA, aC, aD = prm["alpha_A"], prm["alpha_C"], prm["alpha_D"]
    if prm["t_pass"] > 0:
        Om_t = (aD - aA) / prm["t_pass"] * t
    else:
        Om_t = (aD - aA) * w_eff_t / (2 * math.pi)
    s = (aC - aA) - math.fmod(Om_t, aD - aA) if Om_t >= 0 else (aC - aA) - (Om_t % (aD - aA))
    if law == "coulomb":
        return prm["mu0"] * float(np.sign(s))
    xs = prm["R_p"] * s
    k = prm["kappa"]
    return (2 * prm["mu0"] / math.pi) * math.atan(k * xs) + \
        xs * 2 * prm["mu0"] * prm["sigma_c"] / (math.pi * (1 + k * k * xs * xs))


def reference_rhs(t, x, omega, prm, d=None):
    """dx/dt; ``d`` is a dict of the perturbation values (d_px ... d_omega, phi)."""
    d = d or {}
    g = lambda k: d.get(k, 0.0)  # noqa: E731
    we = omega + g("d_omega")
    arg = we * t + g("phi")          # (w + d_w) t, plus the integrated phase offset
    eps = prm["eps"] + g("d_eps")
    if prm["kw_mode"] == "amplitude":
        eta = prm["eta_h"] * (1 - (eps + prm["k_w"]) * math.cos(arg))
    else:
        eta = prm["eta_h"] * (1 - eps * math.cos(arg + prm["k_w"]))
    z1, z2 = prm["z1"], prm["z2"]
    gh1 = prm["gamma_h1"] + g("d_ch1")
    gh2 = prm["gamma_h2"] + g("d_ch2")
    gh3 = prm["gamma_h3"] + g("d_ch3")
    mu = mu_of_t(t, arg, prm)
    W = eta * f(x[8]) + 2 * gh3 * x[9]
    F = mu * W                       # F1* = F2* = F3*
    mesh11 = -eta * f(x[8]) if prm["mesh_sign"] == "corrected" else +eta * f(x[8])
    ecc11 = prm["rho_p"] * we**2 / (z1**2 if prm["eccentric"] == "z2" else z1)
    dx = np.zeros(10)
    dx[0] = x[1]
    dx[1] = (-2 * (prm["gamma_py"] + g("d_py")) * x[1] - prm["eta_py"] * f(x[0])
             - 2 * gh1 * x[9] + mesh11 - prm["F_py"] - ecc11 * math.sin(arg / z1))
    dx[2] = x[3]
    dx[3] = (-2 * (prm["gamma_px"] + g("d_px")) * x[3] - prm["eta_px"] * f(x[2]) + F
             - prm["F_px"] - prm["rho_p"] * we**2 / z1**2 * math.cos(arg / z1))
    dx[4] = x[5]
    dx[5] = (-2 * (prm["gamma_gy"] + g("d_gy")) * x[5] - prm["eta_gy"] * f(x[4])
             + 2 * gh2 * x[9] + eta * f(x[8]) + prm["F_gy"]
             + prm["rho_g"] * we**2 / z2**2 * math.sin(arg / z2))
    dx[6] = x[7]
    dx[7] = (-2 * (prm["gamma_gx"] + g("d_gx")) * x[7] - prm["eta_gx"] * f(x[6]) - F
             + prm["F_gx"] + prm["rho_g"] * we**2 / z2**2 * math.cos(arg / z2))
    dx[8] = x[9]
    dx[9] = (dx[1] - dx[5] - 2 * gh3 * x[9] - eta * f(x[8]) + prm["F0"]
             + prm["e_v"] * we**2 * math.sin(arg) + g("d_F") + F)
    return dx
