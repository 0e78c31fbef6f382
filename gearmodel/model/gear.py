"""The gear model's right-hand side and Jacobian: eqs. (10)-(19) of the paper.

States (all scaled by the backlash b, so b* = 1):
x = (y_p, y_p', x_p, x_p', y_g, y_g', x_g, x_g', delta, delta'), t dimensionless time.

With theta = (w + d_w) t + phi the mesh phase (phi carries the integrated frequency
perturbation, see :mod:`gearmodel.model.perturbation`) and W2 = (w + d_w)^2:

* mesh stiffness ratio  eta(t) = eta_h [1 - (eps + d_eps + k_w) cos theta]   (k_w amplitude)
                     or eta(t) = eta_h [1 - (eps + d_eps) cos(theta + k_w)]  (k_w phase)
* dead zone             f(u) = u - clip(u, -1, 1)                            (eq. 2)
* normal mesh force     W = eta f(x9) + 2 (g_h3 + d_ch3) x10
* friction force        Ff = mu(t) W with mu(t) = 0 (none), mu0 sign(s) (Coulomb, eq. 6) or
                        the smoothed law of eq. (7), s = (a_C - a_A) - mod(Omega_p t, a_D - a_A)
* eccentric forcing     rho (W2 / z^2) sin|cos(theta / z)

  x2' = -2(g_py+d_py) x2 - eta_py f(x1) - 2(g_h1+d_ch1) x10 - eta f(x9) - F_py - rho_p W2/z1^2 sin(theta/z1)
  x4' = -2(g_px+d_px) x4 - eta_px f(x3) + Ff - F_px - rho_p W2/z1^2 cos(theta/z1)
  x6' = -2(g_gy+d_gy) x6 - eta_gy f(x5) + 2(g_h2+d_ch2) x10 + eta f(x9) + F_gy + rho_g W2/z2^2 sin(theta/z2)
  x8' = -2(g_gx+d_gx) x8 - eta_gx f(x7) - Ff + F_gx + rho_g W2/z2^2 cos(theta/z2)
  x10' = x2' - x6' - 2(g_h3+d_ch3) x10 - eta f(x9) + F0 + e_v W2 sin(theta) + d_F + Ff

and x1' = x2, x3' = x4, x5' = x6, x7' = x8, x9' = x10. The "literal" readings switch the
sign of eta f(x9) in x2' to + (as printed) and the eccentric factor of x2' to W2/z1.
"""

import math

from numba import njit

from . import layout as L

_TWO_PI = 2.0 * math.pi


@njit(cache=True, inline="always", error_model="numpy")
def dead_zone(u):
    """Returns f(u) of eq. (2) with half-width 1: u - 1 above 1, u + 1 below -1, else 0.

    Parameters
    ----------
    u : float
        A relative displacement, in backlash units.

    Returns
    -------
    float
    """
    return u - min(1.0, max(-1.0, u))


@njit(cache=True, inline="always", error_model="numpy")
def dead_zone_slope(u):
    """Returns f'(u): 1 outside the dead zone, 0 inside (the kinks at |u| = 1 count as 0).

    Parameters
    ----------
    u : float
        A relative displacement, in backlash units.

    Returns
    -------
    float
        1.0 or 0.0.
    """
    return 1.0 if abs(u) > 1.0 else 0.0


@njit(cache=True, inline="always", error_model="numpy")
def friction_coefficient(t, theta, p):
    """Returns mu(t): 0, the Coulomb law (eq. 6) or the smoothed Coulomb law (eq. 7).

    Parameters
    ----------
    t : float
        Dimensionless time (used when ``p[T_PASS] > 0``: Omega_p = span / t_pass).
    theta : float
        Mesh phase, rad (used otherwise: one base pitch per mesh period).
    p : numpy.ndarray, shape (NP,), float64
        The packed parameters (:mod:`gearmodel.model.layout`, :meth:`GearParams.pack`).
        The law is ``p[FRICTION]`` (0 none, 1 Coulomb, 2 smoothed).

    Returns
    -------
    float
    """
    law = p[L.FRICTION]
    if law == 0.0:
        return 0.0
    span = p[L.ALPHA_D] - p[L.ALPHA_A]
    if p[L.T_PASS] > 0.0:
        ang = span * t / p[L.T_PASS]           # Omega_p = span / t_pass
    else:
        ang = span * theta / _TWO_PI           # one base pitch per mesh period
    cyc = ang / span
    frac = cyc - math.floor(cyc)
    # the cycle starts exactly on RK4 stage times (t = kT): rounding of w*t would pick
    # either side of the jump at random from one period to the next, so phases within
    # 1e-9 of a cycle's end are snapped to the start (the right limit, every time)
    if frac > 1.0 - 1e-9:
        frac = 0.0
    s = (p[L.ALPHA_C] - p[L.ALPHA_A]) - frac * span
    mu0 = p[L.MU0]
    if law == 1.0:
        if s > 0.0:
            return mu0
        if s < 0.0:
            return -mu0
        return 0.0
    xs = p[L.R_P] * s
    kx = p[L.KAPPA] * xs
    return (2.0 * mu0 / math.pi) * (math.atan(kx)
                                    + xs * p[L.SIGMA_C] / (1.0 + kx * kx))


@njit(cache=True, inline="always", error_model="numpy")
def mesh_stiffness(theta, p):
    """Returns the time-varying mesh stiffness ratio eta(t) (eta_11 = eta_22 = eta_33).

    Parameters
    ----------
    theta : float
        Mesh phase, rad.
    p : numpy.ndarray, shape (NP,), float64
        The packed parameters (:mod:`gearmodel.model.layout`, :meth:`GearParams.pack`).
        ``p[KW_MODE]`` 0: k_w is an amplitude; 1: a phase (module docstring).

    Returns
    -------
    float
    """
    eps = p[L.EPS] + p[L.D_EPS]
    if p[L.KW_MODE] == 0.0:
        return p[L.ETA_H] * (1.0 - (eps + p[L.K_W]) * math.cos(theta))
    return p[L.ETA_H] * (1.0 - eps * math.cos(theta + p[L.K_W]))


@njit(cache=True, inline="always", error_model="numpy")
def mesh_phase(t, p):
    """Returns (theta, W2): the perturbed mesh phase and the squared perturbed frequency.

    Parameters
    ----------
    t : float
        Dimensionless time.
    p : numpy.ndarray, shape (NP,), float64
        The packed parameters (:mod:`gearmodel.model.layout`, :meth:`GearParams.pack`).

    Returns
    -------
    theta : float
        ``(w + d_w) t + phi``, rad.
    W2 : float
        ``(w + d_w)^2``.
    """
    w = p[L.OMEGA] + p[L.D_OMEGA]
    return w * t + p[L.PHI], w * w


@njit(cache=True, inline="always", fastmath={"contract"}, error_model="numpy")
def gear_rhs(t, x, p, out):
    """Writes dx/dt of the gear model (eqs. 10-19, readings from ``p``) into ``out``.

    Parameters
    ----------
    t : float
        Dimensionless time.
    x : numpy.ndarray, shape (10,), float64
        State in backlash units (:data:`gearmodel.model.layout.STATE_NAMES`).
    p : numpy.ndarray, shape (NP,), float64
        The packed parameters (:mod:`gearmodel.model.layout`, :meth:`GearParams.pack`).
        The noise slots are filled by the engine before each step.
    out : numpy.ndarray, shape (10,), float64
        Receives dx/dt.
    """
    theta, w2 = mesh_phase(t, p)
    eta = mesh_stiffness(theta, p)
    mu = friction_coefficient(t, theta, p)
    z1 = p[L.Z1]
    z2 = p[L.Z2]
    g_h3 = p[L.G_H3] + p[L.D_CH3]
    fh = eta * dead_zone(x[8])
    ff = mu * (fh + 2.0 * g_h3 * x[9])
    sm = -1.0 if p[L.MESH_SIGN] == 0.0 else 1.0
    ecc_p = p[L.RHO_P] * w2 / (z1 * z1)
    ecc_py = ecc_p if p[L.ECC_MODE] == 0.0 else p[L.RHO_P] * w2 / z1
    ecc_g = p[L.RHO_G] * w2 / (z2 * z2)
    a1 = theta / z1
    s1 = math.sin(a1)
    c1 = math.cos(a1)
    if z2 == z1:
        # equal tooth numbers (the paper's 30/30): the same angle, so the same numbers
        # without two more libm calls (a third of the step's transcendental work)
        s2 = s1
        c2 = c1
    else:
        a2 = theta / z2
        s2 = math.sin(a2)
        c2 = math.cos(a2)
    d2 = (-2.0 * (p[L.G_PY] + p[L.D_PY]) * x[1] - p[L.E_PY] * dead_zone(x[0])
          - 2.0 * (p[L.G_H1] + p[L.D_CH1]) * x[9] + sm * fh - p[L.F_PY]
          - ecc_py * s1)
    d4 = (-2.0 * (p[L.G_PX] + p[L.D_PX]) * x[3] - p[L.E_PX] * dead_zone(x[2]) + ff
          - p[L.F_PX] - ecc_p * c1)
    d6 = (-2.0 * (p[L.G_GY] + p[L.D_GY]) * x[5] - p[L.E_GY] * dead_zone(x[4])
          + 2.0 * (p[L.G_H2] + p[L.D_CH2]) * x[9] + fh + p[L.F_GY]
          + ecc_g * s2)
    d8 = (-2.0 * (p[L.G_GX] + p[L.D_GX]) * x[7] - p[L.E_GX] * dead_zone(x[6]) - ff
          + p[L.F_GX] + ecc_g * c2)
    d10 = (d2 - d6 - 2.0 * g_h3 * x[9] - fh + p[L.F_0] + p[L.E_V] * w2 * math.sin(theta)
           + p[L.D_F] + ff)
    out[0] = x[1]
    out[1] = d2
    out[2] = x[3]
    out[3] = d4
    out[4] = x[5]
    out[5] = d6
    out[6] = x[7]
    out[7] = d8
    out[8] = x[9]
    out[9] = d10


@njit(cache=True, inline="always", error_model="numpy")
def gear_jac(t, x, p, J):
    """Writes the Jacobian d(dx/dt)/dx of :func:`gear_rhs` into the 10x10 array ``J``.

    The model is piecewise linear in x: the Jacobian exists everywhere except on the
    dead-zone kinks |u| = 1 (a set crossed in isolated instants), where the inner slope 0
    is used. The trace is -2 (sum of the damping ratios) + 2 mu(t) g_h3, so the exponents
    sum to its time average (a test checks it).

    Parameters
    ----------
    t : float
        Dimensionless time.
    x : numpy.ndarray, shape (10,), float64
        State in backlash units.
    p : numpy.ndarray, shape (NP,), float64
        The packed parameters (:mod:`gearmodel.model.layout`, :meth:`GearParams.pack`).
    J : numpy.ndarray, shape (10, 10), float64
        Receives the Jacobian (every entry is written).
    """
    theta, _ = mesh_phase(t, p)
    eta = mesh_stiffness(theta, p)
    mu = friction_coefficient(t, theta, p)
    for a in range(10):
        for b in range(10):
            J[a, b] = 0.0
    g_h3 = p[L.G_H3] + p[L.D_CH3]
    k9 = eta * dead_zone_slope(x[8])
    sm = -1.0 if p[L.MESH_SIGN] == 0.0 else 1.0
    J[0, 1] = 1.0
    J[2, 3] = 1.0
    J[4, 5] = 1.0
    J[6, 7] = 1.0
    J[8, 9] = 1.0
    J[1, 0] = -p[L.E_PY] * dead_zone_slope(x[0])
    J[1, 1] = -2.0 * (p[L.G_PY] + p[L.D_PY])
    J[1, 8] = sm * k9
    J[1, 9] = -2.0 * (p[L.G_H1] + p[L.D_CH1])
    J[3, 2] = -p[L.E_PX] * dead_zone_slope(x[2])
    J[3, 3] = -2.0 * (p[L.G_PX] + p[L.D_PX])
    J[3, 8] = mu * k9
    J[3, 9] = mu * 2.0 * g_h3
    J[5, 4] = -p[L.E_GY] * dead_zone_slope(x[4])
    J[5, 5] = -2.0 * (p[L.G_GY] + p[L.D_GY])
    J[5, 8] = k9
    J[5, 9] = 2.0 * (p[L.G_H2] + p[L.D_CH2])
    J[7, 6] = -p[L.E_GX] * dead_zone_slope(x[6])
    J[7, 7] = -2.0 * (p[L.G_GX] + p[L.D_GX])
    J[7, 8] = -mu * k9
    J[7, 9] = -mu * 2.0 * g_h3
    for b in range(10):
        J[9, b] = J[1, b] - J[5, b]
    J[9, 8] += -k9 + mu * k9
    J[9, 9] += -2.0 * g_h3 + mu * 2.0 * g_h3
