"""Sine and cosine as straight-line IEEE arithmetic, for lane loops that LLVM vectorises.

numba compiles ``math.sin`` and ``math.cos`` to calls of the C library, one value at a
time: a lane loop that calls them stays scalar. numba's only vector versions come from
Intel's SVML, which numba then uses in every vectorised loop of the process, and whose last
bits depend on the library's build. :func:`sincos` is made of IEEE additions,
multiplications, ``floor`` and selects only, so LLVM vectorises a loop that calls it
(inlined), and it gives the same bits on every lane, vector width, thread and machine with
IEEE double precision.

Method: Cody and Waite's range reduction (Cody & Waite 1980, ch. 8; Muller, *Elementary
Functions*, 3rd ed. 2016, sect. 11.2) ``x = k pi/2 + r``, ``|r| <= pi/4``, with pi/2 split in
three parts of 33 significant bits, so that ``k * part`` is exact for ``|k| < 2^20``; then
the minimax polynomials of fdlibm's ``__kernel_sin`` and ``__kernel_cos`` (Sun
Microsystems 1993, the coefficients of FreeBSD's ``k_sin.c`` and ``k_cos.c``), and the
quadrant ``k mod 4`` chosen by selects. The tests measure it within 2 ulp of the C
library's values for ``|x| <= 1e5`` (:data:`MAX_ARG` is where the reduction stops being
exact).
"""

import math

import numpy as np

from numba import njit

#: largest |x| for which the three-part reduction is exact (|k| < 2^20)
MAX_ARG = (2.0 ** 20 - 1.0) * math.pi / 2.0

_TWO_OVER_PI = 6.36619772367581382433e-01
# pi/2 = P1 + P2 + P3 + ..., each with 33 significant bits (fdlibm's pio2_1, pio2_2,
# pio2_3): k * Pi is exact for |k| < 2^20, so only the subtractions round
_P1 = 1.57079632673412561417e+00
_P2 = 6.07710050630396597660e-11
_P3 = 2.02226624871116645580e-21
# sin r = r + r^3 (S1 + r^2 (S2 + ... )), |r| <= pi/4 (fdlibm __kernel_sin)
_S1 = -1.66666666666666324348e-01
_S2 = 8.33333333332248946124e-03
_S3 = -1.98412698298579493134e-04
_S4 = 2.75573137070700676789e-06
_S5 = -2.50507602534068634195e-08
_S6 = 1.58969099521155010221e-10
# cos r = 1 - r^2/2 + r^4 (C1 + r^2 (C2 + ...)), |r| <= pi/4 (fdlibm __kernel_cos)
_C1 = 4.16666666666666019037e-02
_C2 = -1.38888888888741095749e-03
_C3 = 2.48015872894767294178e-05
_C4 = -2.75573143513906633035e-07
_C5 = 2.08757232129817482790e-09
_C6 = -1.13596475577881948265e-11


@njit(cache=True, inline="always", error_model="numpy")
def sincos(x):
    """Returns ``(sin x, cos x)``, within 2 ulp of the C library's for ``|x| <= 1e5``.

    Branch-free (module docstring: Cody-Waite reduction and fdlibm's polynomials), so a
    lane loop calling it vectorises. Non-finite ``x`` gives NaN, as ``math.sin`` does; for
    ``|x| > MAX_ARG`` the reduction loses accuracy (no error is raised: callers keep their
    arguments in range).

    Parameters
    ----------
    x : float
        Angle, rad.

    Returns
    -------
    s, c : float
        The sine and the cosine of ``x``.
    """
    k = np.floor(x * _TWO_OVER_PI + 0.5)
    r = ((x - k * _P1) - k * _P2) - k * _P3
    z = r * r
    # sine polynomial (k_sin.c, with no tail term)
    w2 = z * z
    ps = _S2 + z * (_S3 + z * _S4) + z * w2 * (_S5 + z * _S6)
    s = r + (z * r) * (_S1 + z * ps)
    # cosine polynomial (k_cos.c: 1 - z/2 split as w + ((1 - w) - z/2) keeps the last bit)
    pc = z * (_C1 + z * (_C2 + z * _C3)) + w2 * w2 * (_C4 + z * (_C5 + z * _C6))
    hz = 0.5 * z
    w = 1.0 - hz
    c = w + (((1.0 - w) - hz) + z * pc)
    # quadrant k mod 4, in floating point (exact for integers) and chosen by selects
    m = k - 4.0 * np.floor(0.25 * k)
    odd = (m == 1.0) | (m == 3.0)
    sv = c if odd else s
    cv = s if odd else c
    sv = -sv if m >= 2.0 else sv
    cv = -cv if (m == 1.0) | (m == 2.0) else cv
    return sv, cv
