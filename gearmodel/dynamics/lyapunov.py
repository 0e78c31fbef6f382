"""Lyapunov exponents of any numba right-hand side (public wrappers of ``_lyapunov``)."""

import math

import numpy as np

from . import blocks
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
                 renorm_time=1.0, bound=BOUND, noise=None, noise_offset=0, with_error=False):
    """Returns the maximal Lyapunov exponent (per unit time) of ``rhs`` from ``x0``, or
    with ``with_error`` the pair (exponent, standard error by batch means,
    :mod:`gearmodel.dynamics.blocks`; Benettin's method only).

    Method: Benettin et al. (1980), two nearby trajectories advanced by the same RK4 steps
    and the same noise, the separation renormalised to ``d0`` every ``renorm_time``; the
    exponent is the mean logarithmic growth rate. With ``jac`` given, the QR method with one
    tangent vector is used instead (:func:`lyapunov_spectrum` with ``k=1``: the linearised
    flow, no finite-separation bias).

    Parameters
    ----------
    rhs : numba ``@njit`` function
        Right-hand side ``rhs(t, x, p, out)``.
    x0 : array_like, shape (dim,)
        Initial state, finite (copied).
    p : array_like, shape (n_params,)
        Float64 parameter vector (copied).
    h : float
        RK4 step, finite and > 0.
    n_transient : int
        Steps discarded first, >= 0; the companion starts after them.
    n_steps : int
        Steps averaged over, >= 1.
    jac : numba ``@njit`` function or None, optional
        Jacobian ``jac(t, x, p, J)`` writing d(dx/dt)/dx into the (dim, dim) ``J``; given, the
        QR method is used and ``d0`` is ignored. None (default): Benettin's method, which needs
        no Jacobian and so suits non-smooth systems.
    t0 : float, optional
        Initial time, finite (default 0.0).
    d0 : float, optional
        Initial separation of the companion, > 0 (default :data:`D0` = 1e-8); it starts at
        ``x + d0 / sqrt(dim)`` in every component.
    renorm_time : float, optional
        Time between renormalisations, > 0 (default 1.0), rounded to a whole number of
        steps (at least one).
    bound : float, optional
        Divergence bound on every ``|x_i|``, > 0 (default 1e8).
    noise : noise source or None, optional
        Optional perturbation seen by both trajectories (see :func:`integrate`).
    noise_offset : int, optional
        Index in ``p`` of the first noise slot (default 0).
    with_error : bool, optional
        Also return the standard error over
        :data:`gearmodel.dynamics.blocks.N_BLOCKS` blocks of whole renormalisation
        intervals (default False; Benettin's method, so ``jac`` must be None).

    Returns
    -------
    float or (float, float)
        The exponent, per unit time of ``rhs``; NaN if the trajectory diverges or no
        renormalisation interval completes within ``n_steps``. With ``with_error``, also
        its standard error (NaN with fewer intervals than blocks, or after a divergence).

    Raises
    ------
    TypeError
        If ``rhs`` (or ``jac``) is not a numba function or a scalar has the wrong type.
    ValueError
        If ``p`` or ``x0`` is invalid or a scalar is outside its range.
    """
    if jac is not None:
        if with_error:
            raise ValueError("with_error needs Benettin's method: jac must be None")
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
    acc = np.zeros(blocks.ROWS)
    w = np.empty((5, x.size))
    i_stop = n_transient + n_steps
    block = blocks.block_length(n_steps // renorm)
    benettin = kernels(rhs).benettin
    for a, b, blk in _segments(noise, 0, i_stop):
        st = benettin(x, y, p, t0, h, a, b, n_transient, i_stop, renorm, d0, blk,
                      noise_offset, bound, acc, w, block)
        if st != OK:
            return (math.nan, math.nan) if with_error else math.nan
    lam = acc[0] / acc[1] if acc[1] > 0 else math.nan
    return (lam, float(blocks.standard_error(acc, 0, 1))) if with_error else lam


def lyapunov_spectrum(rhs, jac, x0, p, h, n_transient, n_steps, t0=0.0, k=None,
                      renorm_time=1.0, bound=BOUND, noise=None, noise_offset=0,
                      with_error=False):
    """Returns the ``k`` largest Lyapunov exponents (all by default), in decreasing order.

    Method: QR / Gram-Schmidt re-orthonormalisation of the tangent vectors advanced with the
    variational equations dQ/dt = J(t, x) Q (Benettin et al. 1980; Shimada & Nagashima
    1979), by the same RK4 steps as the state.

    Parameters
    ----------
    rhs : numba ``@njit`` function
        Right-hand side ``rhs(t, x, p, out)``.
    jac : numba ``@njit`` function
        Jacobian ``jac(t, x, p, J)``, writing d(dx/dt)/dx into the (dim, dim) array ``J``.
    x0 : array_like, shape (dim,)
        Initial state, finite (copied).
    p : array_like, shape (n_params,)
        Float64 parameter vector (copied).
    h : float
        RK4 step, finite and > 0.
    n_transient : int
        Steps of the state alone before the tangent vectors start, >= 0.
    n_steps : int
        Steps averaged over, >= 1.
    t0 : float, optional
        Initial time, finite (default 0.0).
    k : int or None, optional
        Number of exponents, ``1 <= k <= dim``; None (default): all ``dim``.
    renorm_time : float, optional
        Time between re-orthonormalisations, > 0 (default 1.0), rounded to a whole number of
        steps (at least one).
    bound : float, optional
        Divergence bound on every ``|x_i|``, > 0 (default 1e8).
    noise : noise source or None, optional
        Optional perturbation (see :func:`integrate`).
    noise_offset : int, optional
        Index in ``p`` of the first noise slot (default 0).
    with_error : bool, optional
        Also return each exponent's standard error by batch means
        (:mod:`gearmodel.dynamics.blocks`; default False).

    Returns
    -------
    numpy.ndarray, shape (k,)
        The exponents per unit time, largest first; NaN everywhere if the trajectory diverges
        or no re-orthonormalisation interval completes.
    numpy.ndarray, shape (k,)
        Only with ``with_error``: the standard error of each exponent, in the same order;
        NaN where fewer than two blocks complete.

    Raises
    ------
    TypeError
        If ``rhs`` or ``jac`` is not a numba function or a scalar has the wrong type.
    ValueError
        If ``p`` or ``x0`` is invalid, ``k`` is not between 1 and ``dim`` or a scalar is
        outside its range.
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
    nan = (np.full(m, np.nan), np.full(m, np.nan)) if with_error else np.full(m, np.nan)
    if _transient(rhs, jac, x, p, t0, h, n_transient, noise, noise_offset, bound) != OK:
        return nan
    Q = np.eye(n)[:, :m].copy()
    acc = np.zeros(blocks.ROWS * m)
    w = np.empty((5, n))
    W = np.empty((5, n, m))
    J = np.empty((n, n))
    block = blocks.block_length(n_steps // renorm)
    qr_spectrum = kernels(rhs, jac).qr_spectrum
    for a, b, blk in _segments(noise, n_transient, n_transient + n_steps):
        st = qr_spectrum(x, Q, p, t0, h, a, b, renorm, blk, noise_offset, bound, acc, w,
                         W, J, n_transient, block)
        if st != OK:
            return nan
    if acc[m] <= 0:
        return nan
    order = np.argsort(acc[:m])[::-1]
    spec = acc[:m][order] / acc[m]
    if not with_error:
        return spec
    return spec, np.array([blocks.standard_error(acc, b, m) for b in order])
