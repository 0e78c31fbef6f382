"""Lyapunov exponents of any numba right-hand side (public wrappers of ``_lyapunov``)."""

import math

import numpy as np

from . import checks as v
from ._rk4 import OK
from ._specialise import kernels
from .integrate import BOUND, CHUNK, check_params, check_rhs
from .noise import empty_block, segments

#: default initial separation of Benettin's companion trajectory
D0 = 1e-8


def _renorm_steps(h, renorm_time):
    return max(1, int(round(v.positive("renorm_time", renorm_time) / h)))


def _segments(noise, i0, i1):
    """Yields (a, b, block) for the steps [i0, i1), one block if there is no noise."""
    if noise is None:
        if i1 > i0:
            yield i0, i1, empty_block()
        return
    for a, b in segments(i0, i1, CHUNK):
        yield a, b, noise.block(a, b)


def _transient(rhs, jac, x, p, t0, h, n_transient, noise, noise_offset, bound):
    advance = kernels(rhs, jac).advance
    w = np.empty((5, x.shape[0]))
    for a, b, blk in _segments(noise, 0, n_transient):
        st = advance(x, p, t0, h, a, b, blk, noise_offset, bound, w)
        if st != OK:
            return st
    return OK


def max_lyapunov(rhs, x0, p, h, n_transient, n_steps, jac=None, t0=0.0, d0=D0,
                 renorm_time=1.0, bound=BOUND, noise=None, noise_offset=0):
    """Returns the maximal Lyapunov exponent (per unit time) of ``rhs`` from ``x0``.

    Method: Benettin et al. (1980), two nearby trajectories advanced by the same RK4 steps,
    separation renormalised to ``d0`` every ``renorm_time``; the exponent is the mean
    logarithmic growth rate. With ``jac`` given, the QR method with one tangent vector is
    used instead (the linearised flow, no finite-separation bias). NaN if the trajectory
    diverges.

    Parameters
    ----------
    rhs, jac : numba functions ``rhs(t, x, p, out)``, ``jac(t, x, p, J)``
    x0 : initial state; p : float64 parameters; h : RK4 step
    n_transient : steps discarded first; n_steps : steps averaged over
    t0 : initial time (0.0); d0 : initial separation (1e-8); renorm_time : 1.0
    bound : divergence bound (1e8); noise, noise_offset : optional noise source
    """
    if jac is not None:
        return float(lyapunov_spectrum(rhs, jac, x0, p, h, n_transient, n_steps, t0=t0,
                                       k=1, renorm_time=renorm_time, bound=bound,
                                       noise=noise, noise_offset=noise_offset)[0])
    check_rhs("rhs", rhs)
    p = check_params(p)
    x = v.vector("x0", x0)
    h = v.positive("h", h)
    n_transient = v.integer("n_transient", n_transient, 0)
    n_steps = v.integer("n_steps", n_steps, 1)
    t0 = v.finite_real("t0", t0)
    d0 = v.positive("d0", d0)
    bound = v.positive("bound", bound)
    renorm = _renorm_steps(h, renorm_time)
    y = np.empty_like(x)
    acc = np.zeros(2)
    w = np.empty((5, x.size))
    i_stop = n_transient + n_steps
    benettin = kernels(rhs).benettin
    for a, b, blk in _segments(noise, 0, i_stop):
        st = benettin(x, y, p, t0, h, a, b, n_transient, i_stop, renorm, d0, blk,
                      noise_offset, bound, acc, w)
        if st != OK:
            return math.nan
    return acc[0] / acc[1] if acc[1] > 0 else math.nan


def lyapunov_spectrum(rhs, jac, x0, p, h, n_transient, n_steps, t0=0.0, k=None,
                      renorm_time=1.0, bound=BOUND, noise=None, noise_offset=0):
    """Returns the ``k`` largest Lyapunov exponents (all by default), in decreasing order.

    Method: QR / Gram-Schmidt re-orthonormalisation of the tangent vectors advanced with the
    variational equations dQ/dt = J(t, x) Q (Benettin et al. 1980; Shimada & Nagashima
    1979), by the same RK4 steps as the state. NaN everywhere if the trajectory diverges.
    """
    check_rhs("rhs", rhs)
    check_rhs("jac", jac)
    p = check_params(p)
    x = v.vector("x0", x0)
    n = x.size
    h = v.positive("h", h)
    n_transient = v.integer("n_transient", n_transient, 0)
    n_steps = v.integer("n_steps", n_steps, 1)
    t0 = v.finite_real("t0", t0)
    bound = v.positive("bound", bound)
    m = n if k is None else v.integer("k", k, 1)
    if m > n:
        raise ValueError(f"k must be between 1 and the state dimension {n}, got {k!r}")
    renorm = _renorm_steps(h, renorm_time)
    if _transient(rhs, jac, x, p, t0, h, n_transient, noise, noise_offset, bound) != OK:
        return np.full(m, np.nan)
    Q = np.eye(n)[:, :m].copy()
    acc = np.zeros(m + 1)
    w = np.empty((5, n))
    W = np.empty((5, n, m))
    J = np.empty((n, n))
    qr_spectrum = kernels(rhs, jac).qr_spectrum
    for a, b, blk in _segments(noise, n_transient, n_transient + n_steps):
        st = qr_spectrum(x, Q, p, t0, h, a, b, renorm, blk, noise_offset, bound, acc, w,
                         W, J)
        if st != OK:
            return np.full(m, np.nan)
    if acc[m] <= 0:
        return np.full(m, np.nan)
    return np.sort(acc[:m] / acc[m])[::-1]
