"""Monodromy kernels: the state and the variational equations over whole periods.

The variational equations ``dM/dt = J(t, x) M``, ``M(t0) = I`` are advanced with the state
by the RK4 stages of ``_lyapunov._rk4_tangent_step`` (the step the QR Lyapunov spectrum
uses), so ``M`` is the exact derivative of the *discrete* RK4 map when ``jac`` is the exact
Jacobian of ``rhs`` on a smooth field. ``_monodromy_split`` does the same on a field that
is smooth only between switching surfaces ``C x = d`` (dead-zone boundaries): it splits
each step at the crossings, so that no RK4 stage mixes two pieces. The kernels are
templates calling the global ``rhs``/``jac`` (compiled per right-hand side by
``_specialise.kernels``); they allocate nothing and are resumable segment by segment.
"""

from ._lyapunov import _rk4_tangent_step
from ._rk4 import OK, _check, _rk4_step
from ._templates import template

# bound in each compiled copy (see _specialise.kernels)
rhs = jac = None


@template(_nrt=False)
def _monodromy(x, M, p, t0, h, i_start, i_end, bound, w, W, J):
    """Returns the status after advancing ``x`` and ``M`` in place over the steps
    ``[i_start, i_end)`` of size ``h`` from ``t0`` (step ``i`` starts at ``t0 + i*h``).

    ``M`` is (n, n) and is multiplied on the left by the step's derivative (start it at
    the identity for a monodromy matrix); ``w`` (5, n), ``W`` (5, n, n) and ``J`` (n, n)
    are work arrays. On divergence ``x`` is the first non-finite or out-of-bound state.
    """
    for i in range(i_start, i_end):
        _rk4_tangent_step(t0 + i * h, h, x, M, p, w, W, J)
        st = _check(x, bound)
        if st != OK:
            return st
    return OK


@template(inline="always")
def _surface(C, d, j, x):
    # g_j(x) = C[j] . x - d[j]: the signed distance-like value of switching surface j
    s = -d[j]
    for a in range(x.shape[0]):
        s += C[j, a] * x[a]
    return s


@template(inline="always", fastmath={"contract"})
def _jq_sided(t, x, p, C, d, side, xc, J, Q, out):
    """Writes J(t, x) @ Q into ``out``, J evaluated on the side ``side[j]`` (+1 or -1) of
    every surface j: a stage state across a surface (RK4's predicted stages can be, by
    O(h^2), next to a crossing) is moved onto the sub-step's side first."""
    n = x.shape[0]
    for a in range(n):
        xc[a] = x[a]
    for j in range(C.shape[0]):
        g = _surface(C, d, j, xc)
        if g * side[j] < 0.0:
            c2 = 0.0
            for a in range(n):
                c2 += C[j, a] * C[j, a]
            # onto the surface, then a relative 1e-12 of the way further to the side
            shift = (g - side[j] * 1e-12 * (1.0 + abs(d[j]))) / c2
            for a in range(n):
                xc[a] -= shift * C[j, a]
    jac(t, xc, p, J)
    m = Q.shape[1]
    for a in range(n):
        for b in range(m):
            acc = 0.0
            for c in range(n):
                acc += J[a, c] * Q[c, b]
            out[a, b] = acc


@template(fastmath={"contract"}, _nrt=False)
def _rk4_tangent_step_sided(t, h, x, Q, p, C, d, side, xc, w, W, J):
    """:func:`_lyapunov._rk4_tangent_step` with the Jacobian taken on fixed sides of the
    switching surfaces (see :func:`_jq_sided`); the state update is the same."""
    n = x.shape[0]
    m = Q.shape[1]
    xt = w[4]
    Qt = W[4]
    hh = 0.5 * h
    rhs(t, x, p, w[0])
    _jq_sided(t, x, p, C, d, side, xc, J, Q, W[0])
    for a in range(n):
        xt[a] = x[a] + hh * w[0, a]
        for b in range(m):
            Qt[a, b] = Q[a, b] + hh * W[0, a, b]
    rhs(t + hh, xt, p, w[1])
    _jq_sided(t + hh, xt, p, C, d, side, xc, J, Qt, W[1])
    for a in range(n):
        xt[a] = x[a] + hh * w[1, a]
        for b in range(m):
            Qt[a, b] = Q[a, b] + hh * W[1, a, b]
    rhs(t + hh, xt, p, w[2])
    _jq_sided(t + hh, xt, p, C, d, side, xc, J, Qt, W[2])
    for a in range(n):
        xt[a] = x[a] + h * w[2, a]
        for b in range(m):
            Qt[a, b] = Q[a, b] + h * W[2, a, b]
    rhs(t + h, xt, p, w[3])
    _jq_sided(t + h, xt, p, C, d, side, xc, J, Qt, W[3])
    h6 = h / 6.0
    for a in range(n):
        x[a] = x[a] + h6 * (w[0, a] + 2.0 * w[1, a] + 2.0 * w[2, a] + w[3, a])
        for b in range(m):
            Q[a, b] = Q[a, b] + h6 * (W[0, a, b] + 2.0 * W[1, a, b] + 2.0 * W[2, a, b]
                                      + W[3, a, b])


@template(inline="always")
def _first_crossing(tc, hr, h, x, x1, p, C, d, tol, w, xs):
    """Returns ``(tau, hit)``: the length of the sub-step from ``(tc, x)`` to just past
    the first crossing of any switching surface inside the trial step of length ``hr``
    that ended at ``x1`` (g_j changes sign between its ends), located by the Illinois
    method on RK4 sub-steps from the step's start to ``tol * h``; ``(hr, False)`` when no
    surface is crossed. ``w`` (5, n) and ``xs`` (n,) are work arrays."""
    n = x.shape[0]
    tau = hr
    hit = False
    for j in range(C.shape[0]):
        g0 = _surface(C, d, j, x)
        g1 = _surface(C, d, j, x1)
        if not g0 * g1 < 0.0:
            continue
        # Illinois on the sub-step length s in (lo, hi), g(lo) = g0, g(hi) = g1
        lo = 0.0
        flo = g0
        hi = hr
        fhi = g1
        for _it in range(100):
            if hi - lo <= tol * h:
                break
            s = hi - fhi * (hi - lo) / (fhi - flo)
            if not (lo < s < hi):
                s = 0.5 * (lo + hi)
            for a in range(n):
                xs[a] = x[a]
            _rk4_step(tc, s, xs, p, w)
            f = _surface(C, d, j, xs)
            if f * g0 > 0.0:
                lo = s
                flo = f
                fhi *= 0.5
            else:
                hi = s
                fhi = f
                flo *= 0.5
        if hi < tau:
            tau = hi
            hit = True
    return tau, hit


@template(_nrt=False)
def _monodromy_split(x, M, p, t0, h, i_start, i_end, bound, C, d, tol, w, W, J, x1, M1,
                     xs, side):
    """Returns the status after advancing ``x`` and ``M`` like :func:`_monodromy`, but
    splitting each RK4 step at the first crossing of any switching surface
    ``C[j] . x = d[j]`` inside it (at most 16 crossings per step).

    A crossing is seen when g_j changes sign between a trial step's ends; its time is
    located by the Illinois method on sub-steps of RK4 from the step's start (the field
    is smooth up to the crossing), to ``tol * h``, and the split is placed just past it
    (the bracket end on the far side), so every stage of every sub-step lies on one side
    of the surface, up to that tolerance, and the Jacobian of every stage is taken on
    the sub-step's side of every surface (:func:`_jq_sided`). ``x1``, ``xs`` (n,),
    ``M1`` (n, n) and ``side`` (m,) are work arrays.
    """
    n = x.shape[0]
    m = C.shape[0]
    for i in range(i_start, i_end):
        tc = t0 + i * h
        t_end = t0 + (i + 1) * h
        for _split in range(17):
            hr = t_end - tc
            if hr <= 0.0:
                break
            # the sub-step's side of each surface: that of its start (a split leaves the
            # state just past the surface crossed); a state-only trial decides on 0
            on_surface = False
            for j in range(m):
                g = _surface(C, d, j, x)
                side[j] = 1.0 if g >= 0.0 else -1.0
                if g == 0.0:
                    on_surface = True
            if on_surface:
                for a in range(n):
                    x1[a] = x[a]
                _rk4_step(tc, hr, x1, p, w)
                for j in range(m):
                    if _surface(C, d, j, x) == 0.0:
                        side[j] = 1.0 if _surface(C, d, j, x1) >= 0.0 else -1.0
            for a in range(n):
                x1[a] = x[a]
                for b in range(n):
                    M1[a, b] = M[a, b]
            _rk4_tangent_step_sided(tc, hr, x1, M1, p, C, d, side, xs, w, W, J)
            tau = hr
            hit = False
            if _split < 16:
                tau, hit = _first_crossing(tc, hr, h, x, x1, p, C, d, tol, w, xs)
            if not hit:
                for a in range(n):
                    x[a] = x1[a]
                    for b in range(n):
                        M[a, b] = M1[a, b]
                break
            _rk4_tangent_step_sided(tc, tau, x, M, p, C, d, side, xs, w, W, J)
            tc = tc + tau
        st = _check(x, bound)
        if st != OK:
            return st
    return OK


@template(_nrt=False)
def _advance_split(x, p, t0, h, i_start, i_end, bound, C, d, tol, w, x1, xs):
    """Returns the status after advancing ``x`` alone over the steps ``[i_start, i_end)``,
    each split at the crossings of the switching surfaces exactly as
    :func:`_monodromy_split` splits it (the same trial, location and sub-steps, without
    the variational equations): the map whose parameter derivative the continuation
    takes by differences. ``x1`` and ``xs`` (n,) are work arrays."""
    n = x.shape[0]
    for i in range(i_start, i_end):
        tc = t0 + i * h
        t_end = t0 + (i + 1) * h
        for _split in range(17):
            hr = t_end - tc
            if hr <= 0.0:
                break
            for a in range(n):
                x1[a] = x[a]
            _rk4_step(tc, hr, x1, p, w)
            tau = hr
            hit = False
            if _split < 16:
                tau, hit = _first_crossing(tc, hr, h, x, x1, p, C, d, tol, w, xs)
            if not hit:
                for a in range(n):
                    x[a] = x1[a]
                break
            _rk4_step(tc, tau, x, p, w)
            tc = tc + tau
        st = _check(x, bound)
        if st != OK:
            return st
    return OK
