"""How far an orbit stays from switching surfaces: the measure of grazing.

For switching surfaces g_j(x) = C[j] . x - d[j] (the boundaries of a dead zone), the
extremes of g_j along one period tell on which sides the orbit goes: it crosses surface j
when its minimum is below 0 and its maximum above; a grazing bifurcation is where, along a
branch, an extreme passes through 0, i.e. the orbit starts or stops touching the surface
(contact loss or closing; di Bernardo et al. 2008, *Piecewise-smooth Dynamical Systems*,
ch. 4).
"""

import math

import numpy as np

from . import checks as a
from .floquet import switching_surfaces
from .integrate import BOUND, check_params, check_rhs, integrate


def _stationary(a, b, c):
    """Returns the real zeros of a s^2 + b s + c (a tuple, none for complex ones), by the
    cancellation-free form of the quadratic formula (Press et al., *Numerical Recipes*,
    sect. 5.6): q = -(b + sign(b) sqrt(b^2 - 4 a c)) / 2, s = q / a and c / q. Closed
    form, not numpy.roots, whose 2 x 2 eigenvalue problem per interval was most of a
    grazing scan's time."""
    if a == 0.0:
        return (-c / b,) if b != 0.0 else ()
    disc = b * b - 4.0 * a * c
    if disc < 0.0:
        return ()
    q = -0.5 * (b + math.copysign(math.sqrt(disc), b))
    if q == 0.0:                # b = 0 and c = 0: a double zero at s = 0
        return (0.0,)
    return (q / a, c / q)


def _hermite_extreme(g0, g1, d0, d1, h, maximum):
    """Returns the extreme of the cubic Hermite interpolant of (g, dg/dt) on [0, h]
    inside the interval (or None), the maximum if ``maximum``."""
    # g(s) = g0 + d0 s + c2 s^2 + c3 s^3 on s in [0, h]
    c2 = (3.0 * (g1 - g0) / h - 2.0 * d0 - d1) / h
    c3 = (d0 + d1 - 2.0 * (g1 - g0) / h) / (h * h)
    best = None
    for s in _stationary(3.0 * c3, 2.0 * c2, d0):
        if not 0.0 < s < h:
            continue
        v = g0 + s * (d0 + s * (c2 + s * c3))
        if best is None or (v > best if maximum else v < best):
            best = v
    return best


def surface_extremes(rhs, x0, p, t0, period, n_steps, switch, bound=BOUND):
    """Returns ``(lo, hi)``: the minimum and maximum of g_j(x(t)) = C[j] . x - d[j] over
    one period from ``x0`` at ``t0``, for every surface j of ``switch = (C, d)``.

    Method: the trajectory is integrated by RK4 (``n_steps`` steps of ``period / n_steps``,
    never split); between two step ends where dg_j/dt = C[j] . f changes sign, the
    extreme of the cubic Hermite interpolant of (g_j, dg_j/dt) is taken, so the extremes
    are accurate to O(h^4) on a smooth stretch (crossings of other surfaces cost the
    states some order, see :func:`gearmodel.dynamics.monodromy`). The orbit crosses surface j iff
    ``lo[j] < 0 < hi[j]``; along a branch, a zero of ``lo[j]`` or ``hi[j]`` is a grazing.

    Parameters
    ----------
    rhs : numba ``@njit`` function ``rhs(t, x, p, out)``.
    x0 : (n,) array_like, finite state at ``t0`` (a section point of the orbit).
    p : 1-D float64 parameter array.
    t0 : float, initial time.
    period : float > 0, the time covered (k forcing periods for a k-periodic orbit).
    n_steps : int >= 2, RK4 steps over ``period``.
    switch : ``(C, d)``, arrays of shapes (m, n) and (m,).
    bound : float > 0, divergence bound on |x_i| (default 1e8).

    Returns
    -------
    lo, hi : (m,) float64 arrays (NaN if the trajectory diverged).

    Raises
    ------
    TypeError
        If ``rhs`` is not a numba function, an argument has the wrong type, or ``switch``
        is not a pair of real arrays.
    ValueError
        If ``switch`` is None, has the wrong shapes or non-finite values, ``x0`` is empty
        or not finite, ``p`` is not 1-D, ``t0`` is not finite, ``period`` is not > 0 or
        ``n_steps`` < 2.
    """
    check_rhs("rhs", rhs)
    p = check_params(p)
    x = a.vector("x0", x0)
    t0 = a.finite_real("t0", t0)
    period = a.positive("period", period)
    n_steps = a.integer("n_steps", n_steps, 2)
    if switch is None:
        raise ValueError("switch must be a pair (C, d) of surfaces, got None")
    C, d = switching_surfaces(switch, x.size)
    return extremes(rhs, x, p, t0, period / n_steps, n_steps, C, d, bound)


def extremes(rhs, x, p, t0, h, n_steps, C, d, bound):
    """Returns ``(lo, hi)``: the minimum and maximum of each g_j(x(t)) = C[j] . x - d[j]
    along ``n_steps`` RK4 steps of ``h`` from ``x`` at ``t0``, refined between step ends by
    the extreme of the cubic Hermite interpolant (the grazing test functions of di
    Bernardo et al. 2008, see :func:`surface_extremes`).

    No argument checks: this is the inner call of :func:`surface_extremes` and of the
    continuation's grazing test, which validate them. ``bound`` is always applied (no
    default here).

    Parameters
    ----------
    rhs : numba ``@njit`` function ``rhs(t, x, p, out)``.
    x : (n,) float64 array, finite state at ``t0`` (a section point of the orbit).
    p : 1-D float64 parameter array, already validated.
    t0 : float, finite initial time.
    h : float > 0, RK4 step size (never split at the surfaces).
    n_steps : int >= 2, RK4 steps (k periods for a k-periodic orbit).
    C : (m, n) float64 array, one row of surface coefficients per surface.
    d : (m,) float64 array, the surfaces' offsets (``C, d`` as returned by
        :func:`gearmodel.dynamics.floquet.switching_surfaces`).
    bound : float > 0, divergence bound on |x_i|.

    Returns
    -------
    lo, hi : (m,) float64 arrays
        The minimum and maximum of g_j along the trajectory (NaN if it diverged); the
        orbit crosses surface j iff ``lo[j] < 0 < hi[j]``.
    """
    tr = integrate(rhs, x, p, h, n_steps, t0=t0, bound=bound)
    if tr.diverged:
        return np.full(d.size, np.nan), np.full(d.size, np.nan)
    f = np.empty_like(tr.x)
    for i in range(tr.x.shape[0]):
        rhs(tr.t[i], tr.x[i], p, f[i])
    g = tr.x @ C.T - d            # (steps + 1, m)
    dg = f @ C.T
    lo = g.min(axis=0)
    hi = g.max(axis=0)
    for j in range(d.size):
        for i in np.nonzero(np.sign(dg[:-1, j]) != np.sign(dg[1:, j]))[0]:
            maximum = dg[i, j] > 0.0
            v = _hermite_extreme(g[i, j], g[i + 1, j], dg[i, j], dg[i + 1, j], h, maximum)
            if v is not None:
                hi[j] = max(hi[j], v) if maximum else hi[j]
                lo[j] = lo[j] if maximum else min(lo[j], v)
    return lo, hi
