"""Parallel sweep kernels: one independent trajectory per parameter row.

``prange`` runs over rows only; row ``j`` reads ``X[j]``, ``P[j]``, ``H[j]``, ``noise[j]``
and writes only its own slots, so results are bitwise identical for any thread count. The
work arrays are allocated once per row, outside the time-stepping loop.
"""

import numpy as np
from numba import njit, prange

from ._lyapunov import _benettin
from ._rk4 import OK, _run


@njit(cache=False, parallel=True, error_model="numpy")
def _sweep_run(rhs, X, P, t0, H, i_start, i_end, noise, noise_offset, bound, S, K,
               status, out):
    """Fills ``out[j]`` with the samples ``S[j]`` of row ``j``; updates ``X``, ``K``,
    ``status`` in place (resumable over segments)."""
    nv = X.shape[0]
    n = X.shape[1]
    for j in prange(nv):
        if status[j] != OK:
            continue
        w = np.empty((5, n))
        k, st = _run(rhs, X[j], P[j], t0, H[j], i_start, i_end, noise[j], noise_offset,
                     bound, S[j], K[j], out[j], w)
        K[j] = k
        status[j] = st


@njit(cache=False, parallel=True, error_model="numpy")
def _sweep_benettin(rhs, X, Y, P, t0, H, i_start, i_end, I_acc, I_stop, R, d0, noise,
                    noise_offset, bound, status, acc):
    """Advances row ``j``'s fiducial ``X[j]`` and companion ``Y[j]`` over a segment,
    accumulating Benettin sums into ``acc[j]``: transient until ``I_acc[j]``, stop at
    ``I_stop[j]``, renormalise every ``R[j]`` steps."""
    nv = X.shape[0]
    n = X.shape[1]
    for j in prange(nv):
        if status[j] != OK:
            continue
        w = np.empty((5, n))
        status[j] = _benettin(rhs, X[j], Y[j], P[j], t0, H[j], i_start, i_end, I_acc[j],
                              I_stop[j], R[j], d0, noise[j], noise_offset, bound, acc[j],
                              w)
