"""Sweep kernels: one independent trajectory per parameter row.

A call integrates the strided slice of rows ``first, first + stride, ...``; the wrappers in
``sweep`` run one call per thread on Python threads (the kernels release the GIL), which,
unlike a numba ``prange``, numba can cache on disk. Striding, not a contiguous split: a
contiguous split would hand the first thread all the low-frequency rows, which need the
most steps per period, and cap the speed-up of two threads well below two (``bench/``
measures it). Each row is integrated in thread-private copies of its state and
parameters, copied back after the row, so no thread writes to a cache line holding
another thread's row while it steps (false sharing).

Row ``j`` reads ``X[j]``, ``P[j]``, ``H[j]``, ``noise[j]`` and writes only its own slots,
so results are bitwise identical for any thread count. The work arrays are allocated once
per call, outside the time-stepping loop.
"""

import numpy as np

from ._lyapunov import _benettin
from ._rk4 import OK, _run
from ._templates import template


@template()
def _sweep_run(first, stride, X, P, t0, H, i_start, i_end, noise, noise_offset, bound, S,
               K, status, out):
    """Fills ``out[j]`` with the samples ``S[j]`` of rows ``j = first, first + stride,
    ...``; updates ``X``, ``K``, ``status`` in place (resumable over segments)."""
    nv = X.shape[0]
    n = X.shape[1]
    m = P.shape[1]
    w = np.empty((5, n))
    x = np.empty(n)
    p = np.empty(m)
    for j in range(first, nv, stride):
        if status[j] != OK:
            continue
        x[:] = X[j]
        p[:] = P[j]
        k, st = _run(x, p, t0, H[j], i_start, i_end, noise[j], noise_offset, bound, S[j],
                     K[j], out[j], w)
        X[j] = x
        P[j] = p
        K[j] = k
        status[j] = st


@template()
def _sweep_benettin(first, stride, X, Y, P, t0, H, i_start, i_end, I_acc, I_stop, R, d0,
                    noise, noise_offset, bound, status, acc, B):
    """Advances the fiducial ``X[j]`` and companion ``Y[j]`` of rows ``j = first, first +
    stride, ...`` over a segment, accumulating Benettin sums into ``acc[j]``: transient
    until ``I_acc[j]``, stop at ``I_stop[j]``, renormalise every ``R[j]`` steps, a block
    every ``B[j]`` intervals."""
    nv = X.shape[0]
    n = X.shape[1]
    m = P.shape[1]
    w = np.empty((5, n))
    x = np.empty(n)
    y = np.empty(n)
    p = np.empty(m)
    a = np.empty(acc.shape[1])
    for j in range(first, nv, stride):
        if status[j] != OK:
            continue
        x[:] = X[j]
        y[:] = Y[j]
        p[:] = P[j]
        a[:] = acc[j]
        status[j] = _benettin(x, y, p, t0, H[j], i_start, i_end, I_acc[j], I_stop[j], R[j],
                              d0, noise[j], noise_offset, bound, a, w, B[j])
        X[j] = x
        Y[j] = y
        P[j] = p
        acc[j] = a
