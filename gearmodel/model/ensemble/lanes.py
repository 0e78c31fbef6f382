"""The lanes both lane engines share: their number, the flat layout of their buffers and
the arithmetic that does not depend on how the forcing is obtained.

Both the tabulated lanes (:mod:`gearmodel.model.ensemble`) and the lanes with the forcing
evaluated per lane (:mod:`gearmodel.model.perturbed_lanes`) store ``LANES`` frequencies
structure-of-arrays in 64-byte aligned flat buffers (:func:`_padded`) and inline the
kernels here into their own: the dead zone, the RK4 trial state and update, the
divergence screen and Benettin's renormalisation.
"""

import math

import numpy as np
from numba import njit

from ...dynamics import NONFINITE, OK, OUT_OF_BOUND, aligned_zeros

#: frequencies per block (8 doubles = one AVX-512 register, two AVX2 registers)
LANES = 8

# Lane buffers are flat: component j of lane l is at [j * LANES + l]. With the literal
# stride LLVM sees every row of one buffer as one access group and vectorises the lane
# loops; with 2-D arrays (run-time row stride) it needs a run-time alias check per pair of
# rows, gives up past its threshold and the loops stay scalar (checked in the assembly).
L8 = LANES
#: status of a lane whose frequency has finished (its result is written; no more checks)
DONE = -1


def _padded(n, dtype=np.float64):
    # 64-byte aligned (a 512-bit load that crosses a cache line costs two), 512 bytes of
    # padding at each end: no cache line shared with another thread's buffers (the
    # stage and forcing buffers are written every step)
    return aligned_zeros(n, dtype, align=64, pad=512)


def _states(x0, n):
    """Returns the (n, 10) initial states of the lanes: ``x0`` (10,) repeated, or (n, 10)."""
    x = np.asarray(x0, dtype=np.float64)
    if x.ndim == 1:
        x = np.broadcast_to(x, (n, x.size))
    if x.shape != (n, 10):
        raise ValueError(f"x0 must have shape (10,) or ({n}, 10), got {x.shape}")
    return np.ascontiguousarray(x)


@njit(cache=True, inline="always", error_model="numpy")
def _dz(u):
    """The dead zone of :func:`gearmodel.model.gear.dead_zone` as two selects (numba's min/max
    carry NaN branches that keep the lane loops from vectorising)."""
    c = u if u < 1.0 else 1.0
    c = c if c > -1.0 else -1.0
    return u - c


@njit(cache=True, inline="always", error_model="numpy")
def _lanes(X):
    """Returns the number of lanes of the structure-of-arrays state X (10 rows)."""
    # a run-time trip count bounded by LANES: a literal 8 would be unrolled into scalar
    # code; the bound lets LLVM vectorise each lane loop as one 512-bit iteration
    return min(X.shape[0] // 10, L8)


@njit(cache=True, inline="always", error_model="numpy")
def _trial(xt, X, A, hrow, a, k):
    """Writes the RK4 trial state ``xt = X + (a h) k`` of every lane (h in row ``hrow`` of
    A). Lanes outer, components inner: one vector iteration over the lanes does all ten
    components (an inner lane loop per component was vectorised at half width)."""
    for l in range(_lanes(X)):
        ah = a * A[hrow * L8 + l]
        for j in range(10):
            xt[j * L8 + l] = X[j * L8 + l] + ah * k[j * L8 + l]


@njit(cache=True, inline="always", error_model="numpy")
def _update(X, A, hrow, k1, k2, k3, k4):
    """Applies the RK4 update ``X += (h / 6) (k1 + 2 k2 + 2 k3 + k4)`` to every lane."""
    for l in range(_lanes(X)):
        h6 = A[hrow * L8 + l] / 6.0
        for j in range(10):
            m = j * L8 + l
            X[m] = X[m] + h6 * (k1[m] + 2.0 * k2[m] + 2.0 * k3[m] + k4[m])


@njit(cache=True, inline="always", error_model="numpy")
def _check(X, status, bound, scr):
    """Sets the status of lanes that left |x| <= bound or turned non-finite (the codes of
    :func:`gearmodel.dynamics._rk4._check`, first offending component first). ``scr``
    (2 LANES) is scratch for the vectorised screen."""
    nl = _lanes(X)
    # the screen, vectorised over the lanes (kept in registers across the components):
    # the largest |x| and sum(0 * x), NaN on inf/NaN
    for l in range(nl):
        big = 0.0
        nan = 0.0
        for j in range(10):
            a = abs(X[j * L8 + l])
            big = a if a > big else big
            nan += 0.0 * X[j * L8 + l]
        scr[l] = big
        scr[L8 + l] = nan
    for l in range(nl):
        if (scr[L8 + l] == 0.0 and scr[l] <= bound) or status[l] != OK:
            continue
        for j in range(10):
            v = X[j * L8 + l]
            if not np.isfinite(v):
                status[l] = NONFINITE
                break
            if abs(v) > bound:
                status[l] = OUT_OF_BOUND
                break


#: separations below this (times d0) are flushed to 0 at a renormalisation: subnormal
#: components slow the arithmetic (the direct kernel's rule)
_FLUSH = 1e-200


@njit(cache=True, inline="always", error_model="numpy")
def _renormalise(X, Y, l, d0, e, acc):
    """Benettin's renormalisation of lane l: its companion Y is moved back to the distance
    d0 from X along Y - X and ``acc[l]`` gains log(d / d0), as
    :func:`gearmodel.dynamics._lyapunov._benettin` does it; a companion merged with
    (d = 0: the largest representable contraction counted) or run away from the fiducial
    restarts on the diagonal, X + e."""
    d2 = 0.0
    for q in range(10):
        dq = Y[q * L8 + l] - X[q * L8 + l]
        d2 += dq * dq
    d = math.sqrt(d2)
    if d > 0.0 and np.isfinite(d):
        acc[l] += math.log(d / d0)
        s = d0 / d
        for q in range(10):
            dq = (Y[q * L8 + l] - X[q * L8 + l]) * s
            if abs(dq) < _FLUSH * d0:
                dq = 0.0
            Y[q * L8 + l] = X[q * L8 + l] + dq
    else:
        if d == 0.0:
            acc[l] += math.log(1e-300)
        for q in range(10):
            Y[q * L8 + l] = X[q * L8 + l] + e
