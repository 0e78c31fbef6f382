"""Periodic orbits by single shooting: a fixed point of the k-fold stroboscopic map.

A k-periodic orbit of a T-periodic system is a zero of G(x) = phi_{kT}(x) - x, phi the flow
from t0. Newton's method on G uses its exact derivative DG = M - I, M the monodromy over
k periods (advanced with the state, see :func:`gearmodel.dynamics.monodromy`); a
backtracking line search on |G| damps the steps far from the orbit (Deuflhard 2004,
*Newton Methods for Nonlinear Problems*, ch. 3; Seydel 2010, *Practical Bifurcation and
Stability Analysis*, ch. 7).
"""

from dataclasses import dataclass

import numpy as np

from . import checks as a
from ._rk4 import OK
from .floquet import flow, multipliers, switching_surfaces
from .integrate import BOUND, check_params, check_rhs

#: the line search halves the Newton step at most this many times
MAX_HALVINGS = 10


@dataclass(frozen=True)
class PeriodicOrbit:
    """A shooting result.

    ``status`` is "converged" (``residual <= tol * (1 + |x|_inf)``), "not converged"
    (``max_iter`` reached, or the line search or the linear solve failed) or "diverged"
    (the trajectory from an iterate left the bound or became non-finite). ``x`` is the
    last accepted iterate, the section point at ``t0`` (NaN if the first one diverged);
    ``multipliers`` the eigenvalues of the monodromy over ``k`` periods at ``x`` (complex,
    by modulus, largest first); ``residual`` = |phi(x) - x|_inf; ``iterations`` the Newton
    steps taken; ``k`` and ``period`` (one forcing period) as given.
    """
    status: str
    x: np.ndarray
    multipliers: np.ndarray
    residual: float
    iterations: int
    k: int
    period: float
    M: np.ndarray

    @property
    def converged(self):
        """Returns whether the Newton iteration met its tolerance.

        Returns
        -------
        bool
            True when ``status == "converged"``, i.e. ``residual <= tol * (1 + |x|_inf)``
            (False for "not converged" and "diverged").
        """
        return self.status == "converged"

    @property
    def stable(self):
        """Returns the linear stability of the orbit by Floquet theory: asymptotically
        stable when every multiplier lies strictly inside the unit circle.

        Returns
        -------
        bool
            True when ``|mu| < 1`` for every multiplier mu of the monodromy over ``k``
            periods (False if any lies on or outside the unit circle, or is NaN).
        """
        return bool(np.all(np.abs(self.multipliers) < 1.0))


def _residual(rhs, jac, x, p, t0, h, n, bound, switch):
    """Returns (G, M, finite) at ``x``: G = phi(x) - x, M the monodromy."""
    y, M, st = flow(rhs, jac, x, p, t0, h, n, bound, switch)
    return y - x, M, st == OK


def newton(rhs, jac, x, p, t0, h, n, bound, tol, max_iter, switch=None):
    """Returns ``(status, x, G, M, iterations)`` of Newton's method with a backtracking
    line search (Dennis & Schnabel 1983, *Numerical Methods for Unconstrained Optimization
    and Nonlinear Equations*, sect. 6.3) on G(x) = phi(x) - x, phi the RK4 flow over ``n``
    steps of ``h``.

    No argument checks: this is the inner call of :func:`shoot` and of the continuation,
    which validate them. Each step solves (M - I) dx = -G and is halved (at most
    ``MAX_HALVINGS`` times) until |G|_inf falls below ``(1 - lam / 4)`` times its value.

    Parameters
    ----------
    rhs, jac : numba ``@njit`` functions ``rhs(t, x, p, out)`` and ``jac(t, x, p, J)``,
        as accepted by :func:`gearmodel.dynamics.integrate.check_rhs`.
    x : (n,) float64 array, finite initial iterate (the section point at ``t0``); not
        modified.
    p : 1-D float64 parameter array, already validated.
    t0 : float, finite section time.
    h : float > 0, RK4 step size.
    n : int >= 1, RK4 steps of the map (k periods of ``n_steps`` steps each).
    bound : float > 0, divergence bound on |x_i|.
    tol : float > 0, convergence when |G|_inf <= tol * (1 + |x|_inf).
    max_iter : int >= 0, Newton steps allowed.
    switch : None or ``(C, d)``, contiguous float64 arrays of shapes (m, n) and (m,) as
        returned by :func:`gearmodel.dynamics.floquet.switching_surfaces`: the surfaces
        ``C[j] . x = d[j]`` at whose crossings the RK4 steps are split (default None).

    Returns
    -------
    status : str
        "converged", "not converged" (``max_iter`` reached, singular or non-finite linear
        solve, or the line search failed) or "diverged" (a trial trajectory left
        ``bound`` or became non-finite).
    x : (n,) float64 array
        The last accepted iterate (the input ``x`` if no step was accepted).
    G : (n,) float64 array
        phi(x) - x at that iterate.
    M : (n, n) float64 array
        The monodromy (derivative of the map) at that iterate.
    iterations : int
        Newton steps accepted, 0 <= iterations <= max_iter.
    """
    G, M, ok = _residual(rhs, jac, x, p, t0, h, n, bound, switch)
    if not ok:
        return "diverged", x, G, M, 0
    r = np.max(np.abs(G))
    it = 0
    eye = np.eye(x.size)
    while r > tol * (1.0 + np.max(np.abs(x))):
        if it >= max_iter:
            return "not converged", x, G, M, it
        try:
            dx = np.linalg.solve(M - eye, -G)
        except np.linalg.LinAlgError:
            return "not converged", x, G, M, it
        if not np.all(np.isfinite(dx)):
            return "not converged", x, G, M, it
        lam = 1.0
        for _ in range(MAX_HALVINGS + 1):
            xt = x + lam * dx
            Gt, Mt, ok = _residual(rhs, jac, xt, p, t0, h, n, bound, switch)
            rt = np.max(np.abs(Gt)) if ok else np.inf
            # accept a step that decreases |G| (a fraction of the predicted decrease)
            if rt <= (1.0 - 0.25 * lam) * r:
                break
            lam *= 0.5
        else:
            return ("diverged" if not ok else "not converged"), x, G, M, it
        x, G, M, r = xt, Gt, Mt, rt
        it += 1
    return "converged", x, G, M, it


def shoot(rhs, jac, x_guess, p, period, n_steps, k=1, t0=0.0, tol=1e-10, max_iter=30,
          bound=BOUND, switch=None):
    """Returns a :class:`PeriodicOrbit`: the section point at ``t0`` of a ``k``-periodic
    orbit found by Newton's method with backtracking line search (Dennis & Schnabel 1983)
    from ``x_guess``, with its Floquet multipliers.

    Method: Newton's method on G(x) = phi(x) - x, phi the RK4 flow over ``k`` periods
    (``k * n_steps`` steps of ``h = period / n_steps``), with the exact derivative of the
    discrete map, M - I; each step is halved (at most 10 times) until |G|_inf decreases by
    at least a quarter of the halving factor (Armijo-type backtracking). Not converging is
    a status, not an exception.

    Parameters
    ----------
    rhs, jac : numba ``@njit`` functions ``rhs(t, x, p, out)`` and ``jac(t, x, p, J)``.
    x_guess : (n,) array_like, finite initial guess of the section point.
    p : 1-D float64 parameter array.
    period : float > 0, the forcing period T.
    n_steps : int >= 1, RK4 steps per period.
    k : int >= 1, periods per orbit (default 1).
    t0 : float, section time (default 0.0).
    tol : float > 0, convergence when |G|_inf <= tol * (1 + |x|_inf) (default 1e-10).
    max_iter : int >= 0, Newton steps allowed (default 30).
    bound : float > 0, divergence bound on |x_i| (default 1e8).
    switch : None or ``(C, d)``, switching surfaces ``C[j] . x = d[j]`` at whose crossings
        the RK4 steps are split (see :func:`gearmodel.dynamics.monodromy`; default None).

    Returns
    -------
    PeriodicOrbit
        ``status``, ``x``, ``multipliers``, ``residual``, ``iterations``, ``k``, ``period``,
        ``M`` (the monodromy over k periods at ``x``), and ``stable``.

    Raises
    ------
    TypeError
        If ``rhs`` or ``jac`` is not a numba function, an argument has the wrong type, or
        ``switch`` is not None or a pair of real arrays.
    ValueError
        If ``x_guess`` is empty or not finite, ``p`` is invalid, ``period``, ``tol`` or
        ``bound`` is not > 0, ``n_steps`` or ``k`` is < 1, ``max_iter`` < 0, ``t0`` is not
        finite, or ``switch`` has the wrong shapes or non-finite values.
    """
    check_rhs("rhs", rhs)
    check_rhs("jac", jac)
    p = check_params(p)
    x = a.vector("x_guess", x_guess)
    period = a.positive("period", period)
    n_steps = a.integer("n_steps", n_steps, 1)
    k = a.integer("k", k, 1)
    t0 = a.finite_real("t0", t0)
    tol = a.positive("tol", tol)
    max_iter = a.integer("max_iter", max_iter, 0)
    bound = a.positive("bound", bound)
    switch = switching_surfaces(switch, x.size)
    status, x, G, M, it = newton(rhs, jac, x, p, t0, period / n_steps, k * n_steps, bound,
                                 tol, max_iter, switch)
    if status == "diverged" and it == 0:
        nan = np.full(x.size, np.nan)
        return PeriodicOrbit(status, nan, nan + 0j, np.nan, 0, k, period,
                             np.full((x.size, x.size), np.nan))
    return PeriodicOrbit(status, x, multipliers(M), float(np.max(np.abs(G))), it, k, period,
                         M)
