"""A plain-Python (math module, no numba) transcription of ``gearmodel.model.gear.gear_rhs``.

Used by ``bench/run.py`` as the right-hand side of ``scipy.integrate.solve_ivp``: calling
``gear_rhs.py_func`` from Python would go through numba dispatchers for its helpers
(``dead_zone``, ``mesh_stiffness``, ...) and measure dispatch overhead instead of Python.
``p`` is the packed parameter vector as a Python list (``GearParams.pack(omega).tolist()``);
the benchmark checks this function against the numba kernel before timing it.
"""

import math

from gearmodel.model import layout as L

_TWO_PI = 2.0 * math.pi


def _dz(u):
    # f(u) = u - clip(u, -1, 1), numba's min/max order (max(a, v) = v if v > a else a)
    m = u if u > -1.0 else -1.0
    m = m if m < 1.0 else 1.0
    return u - m


def _mu(t, theta, p):
    law = p[L.FRICTION]
    if law == 0.0:
        return 0.0
    span = p[L.ALPHA_D] - p[L.ALPHA_A]
    if p[L.T_PASS] > 0.0:
        ang = span * t / p[L.T_PASS]
    else:
        ang = span * theta / _TWO_PI
    cyc = ang / span
    frac = cyc - math.floor(cyc)
    if frac > 1.0 - 1e-9:          # as gearmodel: snap a cycle's end to its start
        frac = 0.0
    s = (p[L.ALPHA_C] - p[L.ALPHA_A]) - frac * span
    mu0 = p[L.MU0]
    if law == 1.0:
        return mu0 if s > 0.0 else (-mu0 if s < 0.0 else 0.0)
    xs = p[L.R_P] * s
    kx = p[L.KAPPA] * xs
    return (2.0 * mu0 / math.pi) * (math.atan(kx) + xs * p[L.SIGMA_C] / (1.0 + kx * kx))


def gear_rhs_list(t, x, p):
    """Returns dx/dt as a list of 10 floats; ``x`` and ``p`` are sequences of floats."""
    x0, x1, x2, x3, x4, x5, x6, x7, x8, x9 = x
    w = p[L.OMEGA] + p[L.D_OMEGA]
    theta = w * t + p[L.PHI]
    w2 = w * w
    eps = p[L.EPS] + p[L.D_EPS]
    if p[L.KW_MODE] == 0.0:
        eta = p[L.ETA_H] * (1.0 - (eps + p[L.K_W]) * math.cos(theta))
    else:
        eta = p[L.ETA_H] * (1.0 - eps * math.cos(theta + p[L.K_W]))
    mu = _mu(t, theta, p)
    z1 = p[L.Z1]
    z2 = p[L.Z2]
    g_h3 = p[L.G_H3] + p[L.D_CH3]
    fh = eta * _dz(x8)
    ff = mu * (fh + 2.0 * g_h3 * x9)
    sm = -1.0 if p[L.MESH_SIGN] == 0.0 else 1.0
    ecc_p = p[L.RHO_P] * w2 / (z1 * z1)
    ecc_py = ecc_p if p[L.ECC_MODE] == 0.0 else p[L.RHO_P] * w2 / z1
    ecc_g = p[L.RHO_G] * w2 / (z2 * z2)
    a1 = theta / z1
    a2 = theta / z2
    d2 = (-2.0 * (p[L.G_PY] + p[L.D_PY]) * x1 - p[L.E_PY] * _dz(x0)
          - 2.0 * (p[L.G_H1] + p[L.D_CH1]) * x9 + sm * fh - p[L.F_PY]
          - ecc_py * math.sin(a1))
    d4 = (-2.0 * (p[L.G_PX] + p[L.D_PX]) * x3 - p[L.E_PX] * _dz(x2) + ff
          - p[L.F_PX] - ecc_p * math.cos(a1))
    d6 = (-2.0 * (p[L.G_GY] + p[L.D_GY]) * x5 - p[L.E_GY] * _dz(x4)
          + 2.0 * (p[L.G_H2] + p[L.D_CH2]) * x9 + fh + p[L.F_GY]
          + ecc_g * math.sin(a2))
    d8 = (-2.0 * (p[L.G_GX] + p[L.D_GX]) * x7 - p[L.E_GX] * _dz(x6) - ff
          + p[L.F_GX] + ecc_g * math.cos(a2))
    d10 = (d2 - d6 - 2.0 * g_h3 * x9 - fh + p[L.F_0] + p[L.E_V] * w2 * math.sin(theta)
           + p[L.D_F] + ff)
    return [x1, d2, x3, d4, x5, d6, x7, d8, x9, d10]


def make_ivp_rhs(p):
    """Returns ``fun(t, y)`` for ``solve_ivp`` with the packed parameters ``p`` frozen."""
    pl = [float(v) for v in p]

    def fun(t, y):
        return gear_rhs_list(t, y.tolist(), pl)

    return fun
