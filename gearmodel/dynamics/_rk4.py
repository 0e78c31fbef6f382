"""Fixed-step classical Runge-Kutta (RK4) kernels for any numba right-hand side.

Every kernel here is private, writes into arrays it is given and allocates nothing in its
inner loop. A right-hand side is any ``@njit`` function ``rhs(t, x, p, out)`` that writes
dx/dt into ``out``. The kernels that step it are templates calling the global name
``rhs``: :func:`gearmodel.dynamics._specialise.kernels` compiles one copy per right-hand
side (``kernels(rhs).run``), which numba can cache on disk (a kernel taking the function
as an argument it cannot).

Time is always computed as ``t0 + i * h`` (never accumulated), so a sample taken after
``N`` steps of ``h = T / N`` falls on ``t0 + T`` to rounding error, however long the run.

Every kernel uses numba's ``error_model="numpy"`` (no Python division-by-zero checks in
the hot loop, which cost a quarter of the step time; the results are bitwise the same).
The stepping kernels are compiled without numba's reference counting (``_nrt=False``):
they allocate nothing, and the views ``w[0]`` ... ``w[4]`` of the work array otherwise
cost atomic incref/decref calls in every step (bench/RESULTS.md; bitwise the same).

Random perturbations are never drawn here: a caller passes a ``noise`` block with one row
per step of the segment; before step ``i`` the row is copied into ``p[noise_offset:]``, so
the right-hand side sees it as ordinary parameters, held over the whole step.
"""

import numpy as np
from numba import njit

from ._templates import template

# bound to a right-hand side in each compiled copy (see _specialise.kernels)
rhs = None

# status codes shared by every kernel and wrapper
OK = 0
NONFINITE = 1   # the state became NaN or inf
OUT_OF_BOUND = 2  # some |x_i| exceeded the divergence bound

STATUS_NAMES = {OK: "ok", NONFINITE: "diverged (non-finite)", OUT_OF_BOUND: "diverged (bound)"}


@template(inline="always", fastmath={"contract"})
def _rk4_step(t, h, x, p, w):
    """Advances ``x`` in place by one RK4 step of size ``h`` from time ``t``.

    ``w`` is a (5, n) work array: rows 0-3 hold the stages, row 4 the trial state.
    """
    n = x.shape[0]
    k1 = w[0]
    k2 = w[1]
    k3 = w[2]
    k4 = w[3]
    xt = w[4]
    rhs(t, x, p, k1)
    hh = 0.5 * h
    for j in range(n):
        xt[j] = x[j] + hh * k1[j]
    rhs(t + hh, xt, p, k2)
    for j in range(n):
        xt[j] = x[j] + hh * k2[j]
    rhs(t + hh, xt, p, k3)
    for j in range(n):
        xt[j] = x[j] + h * k3[j]
    rhs(t + h, xt, p, k4)
    h6 = h / 6.0
    for j in range(n):
        x[j] = x[j] + h6 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])


@njit(cache=True, inline="always", error_model="numpy")
def _check(x, bound):
    """Returns the status of a state: OK, NONFINITE or OUT_OF_BOUND."""
    for j in range(x.shape[0]):
        v = x[j]
        if not np.isfinite(v):
            return NONFINITE
        if abs(v) > bound:
            return OUT_OF_BOUND
    return OK


@njit(cache=True, inline="always", error_model="numpy")
def _load_noise(p, noise, row, noise_offset):
    # a zero-row noise block means "no perturbation": p is left as it is
    if noise.shape[0] > 0:
        for j in range(noise.shape[1]):
            p[noise_offset + j] = noise[row, j]


@template(_nrt=False)
def _run(x, p, t0, h, i_start, i_end, noise, noise_offset, bound, samples, k, out, w):
    """Returns ``(k, status)`` after advancing ``x`` from step ``i_start`` to ``i_end``.

    The state after step index ``s`` (i.e. at time ``t0 + s*h``) is written to ``out[k]``
    whenever ``s == samples[k]``; ``samples`` is increasing. Row ``i - i_start`` of ``noise``
    is loaded into ``p`` before step ``i``. On divergence the remaining rows of ``out`` are
    filled with NaN, ``x`` is left as the last finite state and the status says why.
    The call is resumable: feed the returned ``k`` and the same ``x`` to the next segment.
    """
    ns = samples.shape[0]
    n = x.shape[0]
    while k < ns and samples[k] == i_start:
        for j in range(n):
            out[k, j] = x[j]
        k += 1
    for i in range(i_start, i_end):
        if k >= ns:
            break
        _load_noise(p, noise, i - i_start, noise_offset)
        _rk4_step(t0 + i * h, h, x, p, w)
        st = _check(x, bound)
        if st != OK:
            for kk in range(k, ns):
                for j in range(n):
                    out[kk, j] = np.nan
            return ns, st
        while k < ns and samples[k] == i + 1:
            for j in range(n):
                out[k, j] = x[j]
            k += 1
    return k, OK


@template(_nrt=False)
def _advance(x, p, t0, h, i_start, i_end, noise, noise_offset, bound, w):
    """Returns the status after advancing ``x`` in place from step ``i_start`` to ``i_end``."""
    for i in range(i_start, i_end):
        _load_noise(p, noise, i - i_start, noise_offset)
        _rk4_step(t0 + i * h, h, x, p, w)
        st = _check(x, bound)
        if st != OK:
            return st
    return OK
