"""Lyapunov-exponent kernels: Benettin's two-trajectory method and the QR method.

* Maximal exponent (Benettin et al. 1980, Meccanica 15:9-20): a fiducial trajectory ``x``
  and a companion ``y = x + d0 * v`` are advanced with the same RK4 steps and the same
  noise; every ``renorm`` steps the separation ``d = |y - x|`` is measured, ``log(d/d0)``
  accumulated and ``y`` pulled back to distance ``d0`` along ``y - x``. Needs no Jacobian,
  so it works for the non-smooth gear model (dead zones, sign-switching friction).
* Full spectrum (Benettin et al. 1980; Shimada & Nagashima 1979): the variational equations
  ``dQ/dt = J(t, x) Q`` are advanced with the state by the same RK4 scheme and ``Q`` is
  re-orthonormalised by modified Gram-Schmidt every ``renorm`` steps; the logs of the
  diagonal of R accumulate into the exponents.

Accumulators live in an ``acc`` array so every kernel is resumable segment by segment (the
callers feed noise in chunks drawn outside numba).
"""

import math

import numpy as np
from numba import njit

from ._rk4 import OK, _check, _load_noise, _rk4_step
from ._templates import template
from .blocks import account

# bound in each compiled copy (see _specialise.kernels)
rhs = jac = None

# components below this are flushed to zero at each renormalisation: tangent components
# that decay into subnormal numbers make the arithmetic many times slower
_FLUSH = 1e-200


@template(_nrt=False)
def _benettin(x, y, p, t0, h, i_start, i_end, i_acc, i_stop, renorm, d0, noise,
              noise_offset, bound, acc, w, block):
    """Returns the status after advancing over the steps ``[i_start, min(i_end, i_stop))``.

    Steps before ``i_acc`` are transient: only ``x`` moves. At step ``i_acc`` the companion
    is placed at ``y = x + d0 / sqrt(n)`` (every component) and both move from then on.
    ``acc[0]`` accumulates sum(log(d/d0)), ``acc[1]`` the time covered by completed
    renormalisation intervals; the exponent is ``acc[0] / acc[1]``. Rows 2-5 of ``acc``
    (``blocks.ROWS``) hold the block sums of :func:`gearmodel.dynamics.blocks.account`,
    a block every ``block`` intervals (0: none).
    """
    n = x.shape[0]
    e = d0 / math.sqrt(n)
    for i in range(i_start, min(i_end, i_stop)):
        _load_noise(p, noise, i - i_start, noise_offset)
        t = t0 + i * h
        if i == i_acc:
            for j in range(n):
                y[j] = x[j] + e
        _rk4_step(t, h, x, p, w)
        st = _check(x, bound)
        if st != OK:
            return st
        if i < i_acc:
            continue
        _rk4_step(t, h, y, p, w)
        if (i + 1 - i_acc) % renorm == 0:
            d2 = 0.0
            for j in range(n):
                dj = y[j] - x[j]
                d2 += dj * dj
            d = math.sqrt(d2)
            if d > 0.0 and np.isfinite(d):
                acc[0] += math.log(d / d0)
                s = d0 / d
                for j in range(n):
                    dj = (y[j] - x[j]) * s
                    if abs(dj) < _FLUSH * d0:
                        dj = 0.0
                    y[j] = x[j] + dj
            else:
                # the companion merged with (d == 0) or ran away from the fiducial
                # trajectory: count the largest representable contraction (or nothing)
                # and restart it on the diagonal
                if d == 0.0:
                    acc[0] += math.log(1e-300)
                for j in range(n):
                    y[j] = x[j] + e
            acc[1] += renorm * h
            account(acc, 0, 1, (i + 1 - i_acc) // renorm, block, renorm * h)
    return OK


@template(inline="always", fastmath={"contract"})
def _jq(t, x, p, J, Q, out):
    # out = J(t, x) @ Q, written without temporaries
    jac(t, x, p, J)
    n = Q.shape[0]
    m = Q.shape[1]
    for a in range(n):
        for b in range(m):
            s = 0.0
            for c in range(n):
                s += J[a, c] * Q[c, b]
            out[a, b] = s


@template(fastmath={"contract"}, _nrt=False)
def _rk4_tangent_step(t, h, x, Q, p, w, W, J):
    """Advances the state ``x`` and the tangent matrix ``Q`` by one RK4 step in place.

    ``w`` is a (5, n) work array for the state, ``W`` a (5, n, m) one for the tangent
    matrix, ``J`` an (n, n) one for the Jacobian.
    """
    n = x.shape[0]
    m = Q.shape[1]
    xt = w[4]
    Qt = W[4]
    hh = 0.5 * h
    rhs(t, x, p, w[0])
    _jq(t, x, p, J, Q, W[0])
    for a in range(n):
        xt[a] = x[a] + hh * w[0, a]
        for b in range(m):
            Qt[a, b] = Q[a, b] + hh * W[0, a, b]
    rhs(t + hh, xt, p, w[1])
    _jq(t + hh, xt, p, J, Qt, W[1])
    for a in range(n):
        xt[a] = x[a] + hh * w[1, a]
        for b in range(m):
            Qt[a, b] = Q[a, b] + hh * W[1, a, b]
    rhs(t + hh, xt, p, w[2])
    _jq(t + hh, xt, p, J, Qt, W[2])
    for a in range(n):
        xt[a] = x[a] + h * w[2, a]
        for b in range(m):
            Qt[a, b] = Q[a, b] + h * W[2, a, b]
    rhs(t + h, xt, p, w[3])
    _jq(t + h, xt, p, J, Qt, W[3])
    h6 = h / 6.0
    for a in range(n):
        x[a] = x[a] + h6 * (w[0, a] + 2.0 * w[1, a] + 2.0 * w[2, a] + w[3, a])
        for b in range(m):
            Q[a, b] = Q[a, b] + h6 * (W[0, a, b] + 2.0 * W[1, a, b] + 2.0 * W[2, a, b]
                                      + W[3, a, b])


@njit(cache=True, error_model="numpy")
def _gram_schmidt(Q, acc):
    """Orthonormalises the columns of ``Q`` in place (modified Gram-Schmidt) and adds
    log of each column's norm (the diagonal of R) to ``acc``."""
    n = Q.shape[0]
    m = Q.shape[1]
    for b in range(m):
        for c in range(b):
            s = 0.0
            for a in range(n):
                s += Q[a, c] * Q[a, b]
            for a in range(n):
                Q[a, b] -= s * Q[a, c]
        s = 0.0
        for a in range(n):
            s += Q[a, b] * Q[a, b]
        r = math.sqrt(s)
        if r > 0.0:
            acc[b] += math.log(r)
            for a in range(n):
                q = Q[a, b] / r
                Q[a, b] = 0.0 if abs(q) < _FLUSH else q
        else:
            acc[b] += math.log(1e-300)
            for a in range(n):
                Q[a, b] = 1.0 if a == b else 0.0


@template(_nrt=False)
def _qr_spectrum(x, Q, p, t0, h, i_start, i_end, renorm, noise, noise_offset,
                 bound, acc, w, W, J, i_first, block):
    """Returns the status after a segment of the QR method.

    ``acc`` holds the rows of :mod:`gearmodel.dynamics.blocks` with one column per
    exponent (``m`` columns): ``acc[:m]`` accumulates the logs of R's diagonal, ``acc[m]``
    the time covered; every ``block`` re-orthonormalisations since step ``i_first`` close a
    block of each exponent (``block`` 0: none).
    """
    m = Q.shape[1]
    dt = renorm * h
    for i in range(i_start, i_end):
        _load_noise(p, noise, i - i_start, noise_offset)
        _rk4_tangent_step(t0 + i * h, h, x, Q, p, w, W, J)
        st = _check(x, bound)
        if st != OK:
            return st
        if (i + 1) % renorm == 0:
            _gram_schmidt(Q, acc)
            acc[m] += dt
            done = (i + 1) // renorm - i_first // renorm
            for b in range(m):
                account(acc, b, m, done, block, dt)
    return OK
