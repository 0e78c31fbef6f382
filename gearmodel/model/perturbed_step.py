"""The forcing evaluated per lane and the RK4 step over it: the arithmetic of the sweeps of
:mod:`gearmodel.model.perturbed_lanes`.

Every lane evaluates its forcing at its own stage times, as the direct path does:
``theta = (w + d_w) t + phi`` at ``t = i h``, ``i h + h / 2`` and ``i h + h`` (stages 2
and 3 share their time), with the sines and cosines of
:func:`gearmodel.dynamics.vmath.sincos` (straight-line arithmetic that LLVM vectorises
over the lanes; libm's one-value calls would keep the loops scalar and cost more than the
whole step). The damping, stiffness, load and frequency perturbations of each lane enter
its parameters once per step (:func:`_load`; zeros for an unperturbed model). Friction,
when on, is evaluated lane by lane with :func:`gearmodel.model.gear.friction_coefficient`.
"""

import numpy as np
from numba import njit

from . import layout as L
from ..dynamics import sincos
from .ensemble.lanes import L8, _dz, _lanes, _trial, _update
from .gear import friction_coefficient

# rows of the per-lane constant buffer A: frequency and step
A_W, A_H = range(2)
NA = 2
# rows of the per-step buffer Q: the perturbed damping ratios, load, eccentric and
# transmission-error amplitudes, frequency, phase offset and stiffness ratio of each lane
(Q_GPY, Q_GPX, Q_GGY, Q_GGX, Q_GH1, Q_GH2, Q_GH3, Q_DF, Q_A1S, Q_A1C, Q_A2R, Q_AER, Q_W,
 Q_PHI, Q_EPS) = range(15)
NQ = 15
# rows of one stage's forcing in F (three stage times per step: slots 0, 1, 2), with the
# lane's time and mesh phase (read by the friction)
F_ETA, F_MU, F_STH, F_S1, F_C1, F_S2, F_C2, F_T, F_TH = range(9)
NF = 9
# noise columns (Perturbation's order: SIGMA_FIELDS, then phi)
_D = L.NOISE0


@njit(cache=True, inline="always", error_model="numpy")
def _load(NZ, r, pk, A, Q):
    """Writes step r's perturbed per-lane parameters into Q from the noise rows NZ[:, r]:
    the sums and products of :func:`gearmodel.model.gear.gear_rhs`, in its order."""
    z1 = pk[L.Z1]
    z2 = pk[L.Z2]
    lit = pk[L.ECC_MODE] != 0.0
    for l in range(L8):
        w = A[A_W * L8 + l] + NZ[l, r, L.D_OMEGA - _D]
        w2 = w * w
        Q[Q_GPY * L8 + l] = pk[L.G_PY] + NZ[l, r, L.D_PY - _D]
        Q[Q_GPX * L8 + l] = pk[L.G_PX] + NZ[l, r, L.D_PX - _D]
        Q[Q_GGY * L8 + l] = pk[L.G_GY] + NZ[l, r, L.D_GY - _D]
        Q[Q_GGX * L8 + l] = pk[L.G_GX] + NZ[l, r, L.D_GX - _D]
        Q[Q_GH1 * L8 + l] = pk[L.G_H1] + NZ[l, r, L.D_CH1 - _D]
        Q[Q_GH2 * L8 + l] = pk[L.G_H2] + NZ[l, r, L.D_CH2 - _D]
        Q[Q_GH3 * L8 + l] = pk[L.G_H3] + NZ[l, r, L.D_CH3 - _D]
        Q[Q_DF * L8 + l] = NZ[l, r, L.D_F - _D]
        ecc_p = pk[L.RHO_P] * w2 / (z1 * z1)
        Q[Q_A1C * L8 + l] = ecc_p
        Q[Q_A1S * L8 + l] = pk[L.RHO_P] * w2 / z1 if lit else ecc_p
        Q[Q_A2R * L8 + l] = pk[L.RHO_G] * w2 / (z2 * z2)
        Q[Q_AER * L8 + l] = pk[L.E_V] * w2
        Q[Q_W * L8 + l] = w
        Q[Q_PHI * L8 + l] = NZ[l, r, L.PHI - _D]
        Q[Q_EPS * L8 + l] = pk[L.EPS] + NZ[l, r, L.D_EPS - _D]


@njit(cache=True, inline="always", error_model="numpy")
def _forcing(F, fo, t0, frac, A, Q, pk, kwa, kwp):
    """Writes every lane's forcing at its time ``t0 h + frac h`` (``t0`` the step index)
    into F[fo:]: the mesh phase, the stiffness ratio (k_w as an amplitude ``kwa`` or a
    phase ``kwp``, the other 0), the transmission-error sine, the eccentric sines and
    cosines and, when friction is on, its coefficient. One vectorised loop (``sincos``),
    then the friction lane by lane from the stored time and phase (the direct path's
    :func:`gearmodel.model.gear.friction_coefficient`)."""
    eta_h = pk[L.ETA_H]
    z1 = pk[L.Z1]
    z2 = pk[L.Z2]
    nl = min(Q.shape[0] // NQ, L8)
    for l in range(nl):
        h = A[A_H * L8 + l]
        t = t0 * h
        if frac == 0.5:
            t = t + 0.5 * h
        elif frac == 1.0:
            t = t + h
        th = Q[Q_W * L8 + l] * t + Q[Q_PHI * L8 + l]
        sth, _ = sincos(th)
        _, ck = sincos(th + kwp)
        s1, c1 = sincos(th / z1)
        s2, c2 = sincos(th / z2)
        F[fo + F_T * L8 + l] = t
        F[fo + F_TH * L8 + l] = th
        F[fo + F_ETA * L8 + l] = eta_h * (1.0 - (Q[Q_EPS * L8 + l] + kwa) * ck)
        F[fo + F_STH * L8 + l] = sth
        F[fo + F_S1 * L8 + l] = s1
        F[fo + F_C1 * L8 + l] = c1
        F[fo + F_S2 * L8 + l] = s2
        F[fo + F_C2 * L8 + l] = c2
        F[fo + F_MU * L8 + l] = 0.0
    if pk[L.FRICTION] != 0.0:
        for l in range(L8):
            F[fo + F_MU * L8 + l] = friction_coefficient(F[fo + F_T * L8 + l],
                                                         F[fo + F_TH * L8 + l], pk)


@njit(cache=True, inline="always", error_model="numpy")
def _rhs(X, K, Q, F, fo, c):
    """Writes dX/dt of every lane into K with the lanes' parameters Q and forcing F[fo:]:
    the expressions and their order are those of :func:`gearmodel.model.gear.gear_rhs`
    (``c``: eta_py, eta_px, eta_gy, eta_gx, F_py, F_px, F_gy, F_gx, F0, the mesh sign)."""
    epy, epx, egy, egx = c[0], c[1], c[2], c[3]
    fpy, fpx, fgy, fgx, f0, sm = c[4], c[5], c[6], c[7], c[8], c[9]
    for l in range(_lanes(X)):
        x1 = X[l]
        x2 = X[L8 + l]
        x3 = X[2 * L8 + l]
        x4 = X[3 * L8 + l]
        x5 = X[4 * L8 + l]
        x6 = X[5 * L8 + l]
        x7 = X[6 * L8 + l]
        x8 = X[7 * L8 + l]
        x9 = X[8 * L8 + l]
        x10 = X[9 * L8 + l]
        g_h3 = Q[Q_GH3 * L8 + l]
        fh = F[fo + F_ETA * L8 + l] * _dz(x9)
        ff = F[fo + F_MU * L8 + l] * (fh + 2.0 * g_h3 * x10)
        d2 = (-2.0 * Q[Q_GPY * L8 + l] * x2 - epy * _dz(x1)
              - 2.0 * Q[Q_GH1 * L8 + l] * x10 + sm * fh - fpy
              - Q[Q_A1S * L8 + l] * F[fo + F_S1 * L8 + l])
        d4 = (-2.0 * Q[Q_GPX * L8 + l] * x4 - epx * _dz(x3) + ff - fpx
              - Q[Q_A1C * L8 + l] * F[fo + F_C1 * L8 + l])
        d6 = (-2.0 * Q[Q_GGY * L8 + l] * x6 - egy * _dz(x5)
              + 2.0 * Q[Q_GH2 * L8 + l] * x10 + fh + fgy
              + Q[Q_A2R * L8 + l] * F[fo + F_S2 * L8 + l])
        d8 = (-2.0 * Q[Q_GGX * L8 + l] * x8 - egx * _dz(x7) - ff + fgx
              + Q[Q_A2R * L8 + l] * F[fo + F_C2 * L8 + l])
        K[l] = x2
        K[L8 + l] = d2
        K[2 * L8 + l] = x4
        K[3 * L8 + l] = d4
        K[4 * L8 + l] = x6
        K[5 * L8 + l] = d6
        K[6 * L8 + l] = x8
        K[7 * L8 + l] = d8
        K[8 * L8 + l] = x10
        K[9 * L8 + l] = (d2 - d6 - 2.0 * g_h3 * x10 - fh + f0
                         + Q[Q_AER * L8 + l] * F[fo + F_STH * L8 + l]
                         + Q[Q_DF * L8 + l] + ff)


@njit(cache=True, inline="always", error_model="numpy")
def _step(X, A, Q, F, c, k1, k2, k3, k4, xt):
    """One RK4 step of every lane with the stage forcing of F's slots 0, 1 (stages 2 and
    3) and 2, as :func:`gearmodel.model.ensemble.step._step`."""
    _rhs(X, k1, Q, F, 0, c)
    _trial(xt, X, A, A_H, 0.5, k1)
    _rhs(xt, k2, Q, F, NF * L8, c)
    _trial(xt, X, A, A_H, 0.5, k2)
    _rhs(xt, k3, Q, F, NF * L8, c)
    _trial(xt, X, A, A_H, 1.0, k3)
    _rhs(xt, k4, Q, F, 2 * NF * L8, c)
    _update(X, A, A_H, k1, k2, k3, k4)


@njit(cache=True, inline="always", error_model="numpy")
def _stages(NZ, r, i, pk, kwa, kwp, A, Q, F):
    """Loads step i's perturbed parameters (noise row r) and the forcing of its three
    stage times into Q and F."""
    _load(NZ, r, pk, A, Q)
    _forcing(F, 0, i, 0.0, A, Q, pk, kwa, kwp)
    _forcing(F, NF * L8, i, 0.5, A, Q, pk, kwa, kwp)
    _forcing(F, 2 * NF * L8, i, 1.0, A, Q, pk, kwa, kwp)


def constants(p):
    """Returns the float64 vector of the unperturbed constants of :func:`_rhs`.

    Parameters
    ----------
    p : GearParams
        The model.

    Returns
    -------
    numpy.ndarray, shape (10,)
        eta_py, eta_px, eta_gy, eta_gx, F_py, F_px, F_gy, F_gx, F0 and the mesh sign.
    """
    pk = p.pack(1.0)
    return np.array([pk[L.E_PY], pk[L.E_PX], pk[L.E_GY], pk[L.E_GX], pk[L.F_PY],
                     pk[L.F_PX], pk[L.F_GY], pk[L.F_GX], pk[L.F_0],
                     -1.0 if pk[L.MESH_SIGN] == 0.0 else 1.0])


def _model(p):
    """Returns the packed parameters, the constants of :func:`_rhs` and k_w as an
    amplitude and as a phase (the other 0)."""
    pk = p.pack(1.0)
    kw_phase = pk[L.KW_MODE] != 0.0
    kwa = 0.0 if kw_phase else float(pk[L.K_W])
    kwp = float(pk[L.K_W]) if kw_phase else 0.0
    return pk, constants(p), kwa, kwp
