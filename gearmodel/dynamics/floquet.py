"""Monodromy matrices and Floquet multipliers of any numba right-hand side with a Jacobian.

For a T-periodic system dx/dt = f(t, x) the monodromy matrix of a solution is the derivative
of the period map, M = d phi_T(x0) / d x0, i.e. the solution at t0 + T of the variational
equations dM/dt = J(t, x(t)) M, M(t0) = I. Its eigenvalues are the Floquet (characteristic)
multipliers (Guckenheimer & Holmes 1983, sect. 1.5; Seydel 2010, *Practical Bifurcation
and Stability Analysis*, ch. 7).
"""

import numpy as np

from . import checks as a
from . import _floquet  # noqa: F401  (registers the monodromy template)
from ._rk4 import OK
from ._specialise import kernels
from .integrate import BOUND, check_params, check_rhs
from .noise import empty_block


def multipliers(M):
    """Returns the Floquet multipliers, the eigenvalues of the monodromy ``M`` (Floquet
    theory), as a complex array sorted by modulus, largest first (ties: larger real part
    first, then larger imaginary part, so the order is reproducible).

    Parameters
    ----------
    M : (n, n) array_like, a monodromy matrix.

    Returns
    -------
    mu : (n,) complex128 array.
        All NaN if ``M`` has a non-finite entry.

    Raises
    ------
    ValueError
        If ``M`` is not a square 2-D matrix.
    """
    M = np.asarray(M, dtype=np.float64)
    if M.ndim != 2 or M.shape[0] != M.shape[1]:
        raise ValueError(f"M must be a square matrix, got shape {M.shape}")
    if not np.all(np.isfinite(M)):
        return np.full(M.shape[0], np.nan + 0j)
    mu = np.linalg.eigvals(M).astype(np.complex128)
    order = np.lexsort((-mu.imag, -mu.real, -np.abs(mu)))
    return mu[order]


#: crossing times of switching surfaces are located to this fraction of the step
SWITCH_TOL = 1e-10


def switching_surfaces(switch, n):
    """Returns the validated switching surfaces ``(C, d)`` as contiguous float64 arrays of
    shapes (m, n) and (m,) from ``switch`` = ``(C, d)`` (the surfaces ``C[j] . x = d[j]``),
    or None for None.

    Parameters
    ----------
    switch : None or a pair ``(C, d)`` of real array_likes
        ``C`` of shape (m, n), m >= 0 surfaces, one row of coefficients per surface (e.g.
        rows of the identity for dead-zone boundaries x_i = +-b), and ``d`` of shape (m,),
        their offsets; all finite.
    n : int >= 1
        The state dimension, which ``C``'s second axis must match.

    Returns
    -------
    (C, d) : tuple of float64 arrays, shapes (m, n) and (m,), or None
        Contiguous copies (or the same arrays when already contiguous float64), ready for
        the split-step kernel; None when ``switch`` is None.

    Raises
    ------
    TypeError
        If ``switch`` is neither None nor a pair of arrays convertible to float64.
    ValueError
        If ``C`` is not of shape (m, n) with ``d`` of shape (m,), or holds non-finite
        values.
    """
    if switch is None:
        return None
    try:
        C, d = switch
        C = np.ascontiguousarray(C, dtype=np.float64)
        d = np.ascontiguousarray(d, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise TypeError("switch must be None or a pair (C, d) of real arrays") from exc
    if C.ndim != 2 or C.shape[1] != n or d.shape != (C.shape[0],):
        raise ValueError(f"switch must be (C, d) with C of shape (m, {n}) and d of shape "
                         f"(m,), got {C.shape} and {d.shape}")
    if not (np.all(np.isfinite(C)) and np.all(np.isfinite(d))):
        raise ValueError("switch must hold finite values")
    return C, d


def flow(rhs, jac, x, p, t0, h, n_steps, bound, switch=None):
    """Returns ``(x_end, M, status)``: the state and the monodromy (derivative of the map,
    Floquet theory) after ``n_steps`` RK4 steps of size ``h`` from ``(t0, x)``, the
    variational equations advanced with the state, split at the crossings of the surfaces
    ``switch = (C, d)`` if given.

    No argument checks: this is the inner call of :func:`monodromy`, of shooting and of
    continuation, which validate them (see :func:`monodromy` for the method and its order).

    Parameters
    ----------
    rhs, jac : numba ``@njit`` functions ``rhs(t, x, p, out)`` and ``jac(t, x, p, J)``.
    x : (n,) float64 array, finite initial state at ``t0`` (copied, not modified).
    p : 1-D float64 parameter array, already validated.
    t0 : float, finite initial time.
    h : float > 0, RK4 step size.
    n_steps : int >= 1, RK4 steps.
    bound : float > 0, divergence bound on |x_i|.
    switch : None or ``(C, d)``, contiguous float64 arrays of shapes (m, n) and (m,) as
        returned by :func:`switching_surfaces`; the steps are split at each crossing,
        located to ``SWITCH_TOL * h`` in time (default None: no splitting).

    Returns
    -------
    x_end : (n,) float64 array
        The state after ``n_steps`` steps (not meaningful unless ``status`` is 0).
    M : (n, n) float64 array
        d x_end / d x, the monodromy of the discrete map over the ``n_steps`` steps.
    status : int
        The kernel's code: 0 (``_rk4.OK``) when the trajectory stayed finite and within
        ``bound``, else nonzero.
    """
    n = x.shape[0]
    x = np.array(x, dtype=np.float64)
    M = np.eye(n)
    ker = kernels(rhs, jac)
    w, W, J = np.empty((5, n)), np.empty((5, n, n)), np.empty((n, n))
    if switch is None:
        st = ker.monodromy(x, M, p, t0, h, 0, n_steps, bound, w, W, J)
    else:
        C, d = switch
        st = ker.monodromy_split(x, M, p, t0, h, 0, n_steps, bound, C, d, SWITCH_TOL, w, W,
                                 J, np.empty(n), np.empty((n, n)), np.empty(n),
                                 np.empty(C.shape[0]))
    return x, M, st


def state_flow(rhs, jac, x, p, t0, h, n_steps, bound, switch=None):
    """Returns ``(x_end, status)``: the state of :func:`flow` without the variational
    equations (the same steps, split at the same crossings), for maps whose derivative is
    not needed (the continuation's differences in the parameter).

    No argument checks (an inner call, as :func:`flow`).

    Parameters
    ----------
    rhs, jac : numba ``@njit`` functions ``rhs(t, x, p, out)`` and ``jac(t, x, p, J)``
        (``jac`` selects the compiled set of kernels; it is not called).
    x : (n,) float64 array, finite initial state at ``t0`` (copied, not modified).
    p : 1-D float64 parameter array, already validated.
    t0 : float, finite initial time.
    h : float > 0, RK4 step size.
    n_steps : int >= 1, RK4 steps.
    bound : float > 0, divergence bound on |x_i|.
    switch : None or ``(C, d)``, as for :func:`flow` (default None: no splitting).

    Returns
    -------
    x_end : (n,) float64 array
        The state after ``n_steps`` steps (not meaningful unless ``status`` is 0).
    status : int
        The kernel's code: 0 (``_rk4.OK``) when the trajectory stayed finite and within
        ``bound``, else nonzero.
    """
    n = x.shape[0]
    x = np.array(x, dtype=np.float64)
    ker = kernels(rhs, jac)
    w = np.empty((5, n))
    if switch is None:
        st = ker.advance(x, p, t0, h, 0, n_steps, empty_block(), 0, bound, w)
    else:
        C, d = switch
        st = ker.advance_split(x, p, t0, h, 0, n_steps, bound, C, d, SWITCH_TOL, w,
                               np.empty(n), np.empty(n))
    return x, st


def monodromy(rhs, jac, x0, p, t0, period, n_steps, bound=BOUND, switch=None):
    """Returns ``(x_end, M)``: the state at ``t0 + period`` from ``x0`` at ``t0`` and the
    monodromy matrix ``M = d x_end / d x0`` (n x n) of Floquet theory, whose eigenvalues
    (:func:`multipliers`) are the Floquet multipliers.

    Method: the variational equations dM/dt = J(t, x) M, M(t0) = I are advanced together
    with the state by the same classical RK4 stages (the step of the QR Lyapunov
    spectrum), ``n_steps`` steps of ``h = period / n_steps``, time ``t0 + i*h``. On a smooth
    field M is then the exact derivative of the RK4 map and converges to the exact
    monodromy with order 4 in h.

    Non-differentiable fields (the dead zones of a backlash or bearing clearance, where
    the field is continuous but only piecewise smooth): ``jac`` is evaluated at each RK4
    stage point, so it is the Jacobian of the piece on whose side that point lies. The flow
    of a continuous field is still C^1 (the saltation matrix is the identity), but a step
    whose stages straddle a switching surface integrates a Jacobian that jumps inside the
    step with the RK4 weights, which do not know where the jump is: that step's error is
    O(h) in M (O(h^2) in the state, whose derivative only has a kink) instead of O(h^5).
    With a bounded number of crossings per period the global order of M and of the
    multipliers drops from 4 to about 1 (the state's to about 2) unless the steps are
    split at the switching times, which ``switch`` does.

    Measured on ``textbook.dead_zone_rhs`` (z = 0.05, b = 0.5, F = 0.3, W = 0.8, an orbit
    crossing both boundaries twice a period): without ``switch`` the multipliers' error
    falls from 3.9e-2 at h = T/64 to 8.5e-4 at T/2048, erratically (the crossings move
    within the steps), about first order; with ``switch`` (the surfaces x = +-b) it is
    9.1e-6 at T/64 and 2.2e-9 at T/512: order 4, as on a smooth field
    (tests/test_floquet.py). A graze (a dip across a surface within one step) is resolved
    by neither: at W = 1.2 the orbit enters contact by 5e-8 for 1e-3 time units, which
    moves a multiplier by 1e-2. Near grazing, check the multipliers by halving the step.

    Parameters
    ----------
    rhs, jac : numba ``@njit`` functions ``rhs(t, x, p, out)`` and ``jac(t, x, p, J)``.
    x0 : (n,) array_like, finite initial state at ``t0``.
    p : 1-D float64 parameter array.
    t0 : float, initial time (finite).
    period : float > 0, the integration time (a forcing period, or k of them).
    n_steps : int >= 1, RK4 steps over ``period``.
    bound : float > 0, divergence bound on |x_i| (default 1e8).
    switch : None or a pair ``(C, d)``, arrays of shapes (m, n) and (m,): the switching
        surfaces ``C[j] . x = d[j]`` (e.g. the dead-zone boundaries x_i = +-b: rows of
        the identity). Each RK4 step whose ends lie on two sides of a surface is split at
        the crossing, located by the Illinois method to ``SWITCH_TOL * h`` in time, so
        every sub-step's stages lie on one side and the order is 4 again (up to that
        tolerance). A surface crossed twice inside one step (a graze) is not seen.

    Returns
    -------
    x_end : (n,) float64 array, NaN if the trajectory diverged.
    M : (n, n) float64 array, NaN if the trajectory diverged.

    Raises
    ------
    TypeError
        If ``rhs`` or ``jac`` is not a numba function, an argument has the wrong type, or
        ``switch`` is not None or a pair of real arrays.
    ValueError
        If ``x0`` is empty or not finite, ``p`` is not 1-D, ``t0`` is not finite,
        ``period`` or ``bound`` is not > 0, ``n_steps`` < 1, or ``switch`` has the wrong
        shapes or non-finite values.
    """
    check_rhs("rhs", rhs)
    check_rhs("jac", jac)
    p = check_params(p)
    x = a.vector("x0", x0)
    t0 = a.finite_real("t0", t0)
    period = a.positive("period", period)
    n_steps = a.integer("n_steps", n_steps, 1)
    bound = a.positive("bound", bound)
    switch = switching_surfaces(switch, x.size)
    x, M, st = flow(rhs, jac, x, p, t0, period / n_steps, n_steps, bound, switch)
    if st != OK:
        x[:] = np.nan
        M[:] = np.nan
    return x, M
