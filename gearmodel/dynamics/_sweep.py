"""Parallel sweep kernels: one independent trajectory per parameter row.

``prange`` runs over ``nc`` = (number of threads) strided slices of the rows: thread c
takes rows c, c + nc, c + 2 nc, ... . A contiguous split would hand the first thread all
the low-frequency rows, which need the most steps per period (158 at w = 0.8 against 42 at
3.0): 65 % of the work, capping two threads at 1.53x. Each row is integrated in
thread-private copies of its state and parameters, copied back after the row, so no thread
writes to a cache line holding another thread's row while it steps (bench/: 1.56x -> 1.84x).

Row ``j`` reads ``X[j]``, ``P[j]``, ``H[j]``, ``noise[j]`` and writes only its own slots,
so results are bitwise identical for any thread count. The work arrays are allocated once
per thread, outside the time-stepping loop.
"""

import numpy as np
from numba import get_num_threads, njit, prange

from ._lyapunov import _benettin
from ._rk4 import OK, _run


@njit(cache=False, parallel=True, error_model="numpy")
def _sweep_run(rhs, X, P, t0, H, i_start, i_end, noise, noise_offset, bound, S, K,
               status, out):
    """Fills ``out[j]`` with the samples ``S[j]`` of row ``j``; updates ``X``, ``K``,
    ``status`` in place (resumable over segments)."""
    nv = X.shape[0]
    n = X.shape[1]
    m = P.shape[1]
    nc = min(nv, get_num_threads())
    for c in prange(nc):
        w = np.empty((5, n))
        x = np.empty(n)
        p = np.empty(m)
        for j in range(c, nv, nc):
            if status[j] != OK:
                continue
            x[:] = X[j]
            p[:] = P[j]
            k, st = _run(rhs, x, p, t0, H[j], i_start, i_end, noise[j], noise_offset,
                         bound, S[j], K[j], out[j], w)
            X[j] = x
            P[j] = p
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
    m = P.shape[1]
    nc = min(nv, get_num_threads())
    for c in prange(nc):
        w = np.empty((5, n))
        x = np.empty(n)
        y = np.empty(n)
        p = np.empty(m)
        a = np.empty(2)
        for j in range(c, nv, nc):
            if status[j] != OK:
                continue
            x[:] = X[j]
            y[:] = Y[j]
            p[:] = P[j]
            a[:] = acc[j]
            status[j] = _benettin(rhs, x, y, p, t0, H[j], i_start, i_end, I_acc[j],
                                  I_stop[j], R[j], d0, noise[j], noise_offset, bound, a, w)
            X[j] = x
            Y[j] = y
            P[j] = p
            acc[j] = a
