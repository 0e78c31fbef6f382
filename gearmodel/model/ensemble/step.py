"""The RK4 step of the tabulated lanes: the model's constant vector (:func:`constants`,
the ``C_*`` indices) and the right-hand side over the lanes with the forcing of a ring
slot, branch-free so that LLVM vectorises it.
"""

import numpy as np
from numba import njit

from .. import layout as L
from .lanes import L8, _dz, _lanes, _trial, _update
from .layout import A1C, A1S, A2R, AER, F_C1, F_C2, F_ETA, F_MU, F_S1, F_S2, F_STH, HR

# constant-vector layout of the block kernels (C_...)
(C_GPY, C_GPX, C_GGY, C_GGX, C_GH1, C_GH2, C_GH3, C_EPY, C_EPX, C_EGY, C_EGX, C_FPY,
 C_FPX, C_FGY, C_FGX, C_F0, C_SM, C_DF) = range(18)
NC = 18


def constants(p):
    """Returns the float64 constant vector of the block kernels for GearParams ``p``.

    Parameters
    ----------
    p : GearParams
        The model (read through ``p.pack(1.0)``: no constant depends on the frequency).

    Returns
    -------
    numpy.ndarray, shape (NC,), float64
        Damping ratios, stiffness ratios, static forces, the mesh sign and ``d_F``, at the
        ``C_*`` indices of this module.
    """
    pk = p.pack(1.0)
    c = np.zeros(NC)
    c[C_GPY], c[C_GPX] = pk[L.G_PY] + pk[L.D_PY], pk[L.G_PX] + pk[L.D_PX]
    c[C_GGY], c[C_GGX] = pk[L.G_GY] + pk[L.D_GY], pk[L.G_GX] + pk[L.D_GX]
    c[C_GH1], c[C_GH2] = pk[L.G_H1] + pk[L.D_CH1], pk[L.G_H2] + pk[L.D_CH2]
    c[C_GH3] = pk[L.G_H3] + pk[L.D_CH3]
    c[C_EPY], c[C_EPX], c[C_EGY], c[C_EGX] = (pk[L.E_PY], pk[L.E_PX], pk[L.E_GY],
                                              pk[L.E_GX])
    c[C_FPY], c[C_FPX], c[C_FGY], c[C_FGX], c[C_F0] = (pk[L.F_PY], pk[L.F_PX], pk[L.F_GY],
                                                       pk[L.F_GX], pk[L.F_0])
    c[C_SM] = -1.0 if pk[L.MESH_SIGN] == 0.0 else 1.0
    c[C_DF] = pk[L.D_F]
    return c


@njit(cache=True, inline="always", error_model="numpy")
def _rhs(X, K, A, F, fo, c):
    """Writes dX/dt of every lane into K with the lanes' forcing F[fo:]: the expressions
    and their order are those of :func:`gearmodel.model.gear.gear_rhs`."""
    # constants into locals, read once outside the lane loop
    g_h3 = c[C_GH3]
    sm = c[C_SM]
    gpy, gpx, ggy, ggx = c[C_GPY], c[C_GPX], c[C_GGY], c[C_GGX]
    gh1, gh2 = c[C_GH1], c[C_GH2]
    epy, epx, egy, egx = c[C_EPY], c[C_EPX], c[C_EGY], c[C_EGX]
    fpy, fpx, fgy, fgx, f0, df = c[C_FPY], c[C_FPX], c[C_FGY], c[C_FGX], c[C_F0], c[C_DF]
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
        fh = F[fo + F_ETA * L8 + l] * _dz(x9)
        ff = F[fo + F_MU * L8 + l] * (fh + 2.0 * g_h3 * x10)
        d2 = (-2.0 * gpy * x2 - epy * _dz(x1) - 2.0 * gh1 * x10 + sm * fh - fpy
              - A[A1S * L8 + l] * F[fo + F_S1 * L8 + l])
        d4 = (-2.0 * gpx * x4 - epx * _dz(x3) + ff - fpx
              - A[A1C * L8 + l] * F[fo + F_C1 * L8 + l])
        d6 = (-2.0 * ggy * x6 - egy * _dz(x5) + 2.0 * gh2 * x10 + fh + fgy
              + A[A2R * L8 + l] * F[fo + F_S2 * L8 + l])
        d8 = (-2.0 * ggx * x8 - egx * _dz(x7) - ff + fgx
              + A[A2R * L8 + l] * F[fo + F_C2 * L8 + l])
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
                         + A[AER * L8 + l] * F[fo + F_STH * L8 + l] + df + ff)


@njit(cache=True, inline="always", error_model="numpy")
def _step(X, A, F, f0, f1, f2, c, k1, k2, k3, k4, xt):
    """One RK4 step of every lane with the stage forcing of F[f0:], F[f1:] (stages 2 and
    3) and F[f2:]."""
    _rhs(X, k1, A, F, f0, c)
    _trial(xt, X, A, HR, 0.5, k1)
    _rhs(xt, k2, A, F, f1, c)
    _trial(xt, X, A, HR, 0.5, k2)
    _rhs(xt, k3, A, F, f1, c)
    _trial(xt, X, A, HR, 1.0, k3)
    _rhs(xt, k4, A, F, f2, c)
    _update(X, A, HR, k1, k2, k3, k4)
