"""Parameter sweeps of any numba right-hand side, parallel over parameter rows.

Each row ``j`` of ``P`` is one parameter vector (one value of the swept parameter) with
its own forcing period, step and schedule. Rows are independent, so the result of a row
does not depend on the other rows, on their order or on the number of threads.
"""

import numpy as np

from . import blocks
from . import checks as v
from ._rk4 import STATUS_NAMES
from .integrate import BOUND, CHUNK, check_rhs, schedule
from ._specialise import kernels
from .noise import segments
from .threads import strided


def _rows(name, X0, P):
    X = np.array(X0, dtype=np.float64)
    Pm = np.array(P, dtype=np.float64)
    if Pm.ndim != 2 or Pm.shape[0] == 0:
        raise ValueError(f"P must be a non-empty 2-D array (one parameter row per value), "
                         f"got shape {Pm.shape}")
    if X.ndim == 1:
        X = np.repeat(X[None, :], Pm.shape[0], axis=0)
    if X.ndim != 2 or X.shape[0] != Pm.shape[0] or X.shape[1] == 0:
        raise ValueError(f"{name} must be one state or one state per row of P, "
                         f"got shape {X.shape} for {Pm.shape[0]} rows")
    if not np.all(np.isfinite(X)):
        raise ValueError(f"{name} must be finite")
    return np.ascontiguousarray(X), np.ascontiguousarray(Pm)


class _NoiseFeed:
    """Fills one (rows, steps, width) buffer with every row's noise block for a segment,
    the rows strided over Python threads (:func:`.threads.strided`; numpy's generators
    release the GIL while they draw, and drawing, not stepping, is the cost of a perturbed
    sweep). Each source is filled by one thread and in order, so the numbers do not depend
    on the thread count."""

    def __init__(self, noises, nv, rows):
        self.noises = noises
        self.buf = np.empty((nv, rows, noises[0].width))

    def _fill(self, first, stride, a, b):
        for j in range(first, len(self.noises), stride):
            src = self.noises[j]
            view = self.buf[j, :b - a]
            fill = getattr(src, "fill", None)
            if fill is None:
                view[:] = src.block(a, b)
            else:
                fill(a, b, view)

    def block(self, a, b):
        strided(self._fill, len(self.noises), a, b)
        return self.buf if b - a == self.buf.shape[1] else \
            np.ascontiguousarray(self.buf[:, :b - a])


def _check_noises(noises, nv):
    if noises is None:
        return None
    noises = list(noises)
    if len(noises) != nv:
        raise ValueError(f"noises must hold one noise source per row ({nv}), got {len(noises)}")
    return noises


def _chunk(nv, width):
    # one noise buffer of at most ~200 MB whatever the number of rows; long segments
    # (2000+ steps for a 1000-frequency sweep) keep the per-call cost of drawing small
    return int(max(256, min(CHUNK, 25e6 // max(1, nv * width))))


def sweep_stroboscopic(rhs, X0, P, periods, n_transient, n_points, h_max, mode="exact",
                       t0=0.0, bound=BOUND, noises=None, noise_offset=0):
    """Returns ``(points, status, h)``: stroboscopic samples of every parameter row.

    Row ``j`` is the stroboscopic map of :func:`gearmodel.dynamics.integrate.stroboscopic`
    (fixed-step RK4) with parameters ``P[j]`` and period ``periods[j]``. Rows run in parallel
    (Python threads over GIL-free kernels, :func:`gearmodel.dynamics.threads.strided`); a
    row's result does not depend on the other rows or on the thread count.

    Parameters
    ----------
    rhs : numba ``@njit`` function
        Right-hand side ``rhs(t, x, p, out)``.
    X0 : array_like, shape (dim,) or (n_rows, dim)
        One initial state for every row, or one per row; finite (copied).
    P : array_like, shape (n_rows, n_params)
        One parameter vector per row, ``n_rows >= 1`` (copied).
    periods : array_like, shape (n_rows,)
        Forcing period of each row, > 0 and >= ``h_max``.
    n_transient : int
        Periods integrated before the first sample, >= 0 (every row).
    n_points : int
        Samples per row, >= 1.
    h_max : float
        Largest allowed step, ``0 < h_max <= min(periods)``.
    mode : {"exact", "nearest"}, optional
        The schedule of :func:`gearmodel.dynamics.integrate.schedule` (default "exact").
    t0 : float, optional
        Initial time, finite (default 0.0).
    bound : float, optional
        Divergence bound on every ``|x_i|``, > 0 (default 1e8).
    noises : sequence of noise sources or None, optional
        None (default) or one source per row, all of one ``width``; a source with a
        ``fill(i_start, i_end, out)`` method fills the shared buffer in place, others give
        ``block(i_start, i_end)``.
    noise_offset : int, optional
        Index in each row of ``P`` of the first noise slot (default 0).

    Returns
    -------
    points : numpy.ndarray, shape (n_rows, n_points, dim)
        Row ``j`` holds the states at ``t0 + k * periods[j]`` for ``k = n_transient, ...``;
        NaN after a divergence.
    status : list of str, length n_rows
        "ok" or why the row diverged.
    h : numpy.ndarray, shape (n_rows,)
        The step used per row.

    Raises
    ------
    TypeError
        If ``rhs`` is not a numba function or a scalar has the wrong type.
    ValueError
        If ``P`` is not a non-empty 2-D array, ``X0`` does not match it or is not finite,
        ``periods`` has not one value per row, ``noises`` has not one source per row, or a
        scalar is outside its range.
    """
    check_rhs("rhs", rhs)
    X, Pm = _rows("X0", X0, P)
    nv, n = X.shape
    per = np.asarray(periods, dtype=np.float64)
    if per.shape != (nv,):
        raise ValueError(f"periods must have one value per row ({nv}), got shape {per.shape}")
    sched = [schedule(T, h_max, n_transient, n_points, mode) for T in per]
    H = np.array([s[0] for s in sched])
    S = np.ascontiguousarray(np.stack([s[1] for s in sched]))
    t0 = v.finite_real("t0", t0)
    bound = v.positive("bound", bound)
    noises = _check_noises(noises, nv)
    out = np.empty((nv, S.shape[1], n))
    K = np.zeros(nv, dtype=np.int64)
    status = np.zeros(nv, dtype=np.int64)
    i_end = int(S.max())
    run = kernels(rhs).sweep_run
    if noises is None:
        strided(run, nv, X, Pm, t0, H, 0, i_end, np.zeros((nv, 0, 1)), noise_offset,
                bound, S, K, status, out)
    else:
        chunk = _chunk(nv, noises[0].width)
        feed = _NoiseFeed(noises, nv, min(chunk, max(i_end, 1)))
        for a, b in segments(0, max(i_end, 1), chunk):
            strided(run, nv, X, Pm, t0, H, a, b, feed.block(a, b), noise_offset, bound, S,
                    K, status, out)
    return out, [STATUS_NAMES[int(s)] for s in status], H


def sweep_max_lyapunov(rhs, X0, P, H, n_transient, n_steps, renorm, t0=0.0, d0=1e-8,
                       bound=BOUND, noises=None, noise_offset=0, with_error=False):
    """Returns ``(lam, status)``, or ``(lam, status, err)`` with ``with_error``:
    Benettin's maximal exponent for every parameter row, and its standard error by batch
    means (:mod:`gearmodel.dynamics.blocks`).

    Method: Benettin et al. (1980), as :func:`gearmodel.dynamics.lyapunov.max_lyapunov`
    without a Jacobian, with RK4 steps. Rows run in parallel (Python threads over GIL-free
    kernels); a row's result does not depend on the other rows or on the thread count.

    Parameters
    ----------
    rhs : numba ``@njit`` function
        Right-hand side ``rhs(t, x, p, out)``.
    X0 : array_like, shape (dim,) or (n_rows, dim)
        One initial state for every row, or one per row; finite (copied).
    P : array_like, shape (n_rows, n_params)
        One parameter vector per row, ``n_rows >= 1`` (copied).
    H : float or array_like, shape (n_rows,)
        RK4 step of each row (broadcast), finite and > 0.
    n_transient : int or array_like of int, shape (n_rows,)
        Steps discarded before the companion starts, >= 0.
    n_steps : int or array_like of int, shape (n_rows,)
        Steps averaged over, >= 1.
    renorm : int or array_like of int, shape (n_rows,)
        Steps between renormalisations, >= 1.
    t0 : float, optional
        Initial time, finite (default 0.0).
    d0 : float, optional
        Initial separation of the companion, > 0 (default 1e-8; not checked).
    bound : float, optional
        Divergence bound on every ``|x_i|``, > 0 (default 1e8; not checked).
    noises : sequence of noise sources or None, optional
        None (default) or one source per row, all of one ``width``; both trajectories of a
        row see the same noise.
    noise_offset : int, optional
        Index in each row of ``P`` of the first noise slot (default 0).
    with_error : bool, optional
        Also return the standard errors (default False).

    Returns
    -------
    lam : numpy.ndarray, shape (n_rows,)
        Exponents per unit time; NaN where a row diverged or completed no renormalisation
        interval.
    status : list of str, length n_rows
        "ok" or why the row diverged.
    err : numpy.ndarray, shape (n_rows,)
        With ``with_error``: the standard error of each exponent over
        :data:`gearmodel.dynamics.blocks.N_BLOCKS` blocks of whole renormalisation
        intervals (NaN where a row diverged or has fewer intervals than blocks).

    Raises
    ------
    TypeError
        If ``rhs`` is not a numba function or ``t0`` is not a real number.
    ValueError
        If ``P`` or ``X0`` is invalid, ``H`` is not finite and > 0, ``n_transient < 0``,
        ``n_steps < 1`` or ``renorm < 1`` for some row, or ``noises`` has not one source per
        row.
    """
    check_rhs("rhs", rhs)
    X, Pm = _rows("X0", X0, P)
    nv, n = X.shape
    Hm = np.broadcast_to(np.asarray(H, dtype=np.float64), (nv,)).copy()
    if not np.all(np.isfinite(Hm)) or np.any(Hm <= 0):
        raise ValueError("H must be finite and > 0 for every row")
    I_acc = np.broadcast_to(np.asarray(n_transient, dtype=np.int64), (nv,)).copy()
    NS = np.broadcast_to(np.asarray(n_steps, dtype=np.int64), (nv,)).copy()
    R = np.broadcast_to(np.asarray(renorm, dtype=np.int64), (nv,)).copy()
    if np.any(I_acc < 0) or np.any(NS < 1) or np.any(R < 1):
        raise ValueError("n_transient must be >= 0, n_steps and renorm >= 1 for every row")
    I_stop = I_acc + NS
    noises = _check_noises(noises, nv)
    Y = np.empty_like(X)
    acc = np.zeros((nv, blocks.ROWS))
    B = np.array([blocks.block_length(ns // r) for ns, r in zip(NS, R)], dtype=np.int64)
    status = np.zeros(nv, dtype=np.int64)
    i_end = int(I_stop.max())
    t0 = v.finite_real("t0", t0)
    run = kernels(rhs).sweep_benettin
    if noises is None:
        strided(run, nv, X, Y, Pm, t0, Hm, 0, i_end, I_acc, I_stop, R, d0,
                np.zeros((nv, 0, 1)), noise_offset, bound, status, acc, B)
    else:
        chunk = _chunk(nv, noises[0].width)
        feed = _NoiseFeed(noises, nv, min(chunk, i_end))
        for a, b in segments(0, i_end, chunk):
            strided(run, nv, X, Y, Pm, t0, Hm, a, b, I_acc, I_stop, R, d0,
                    feed.block(a, b), noise_offset, bound, status, acc, B)
    ok = status == 0
    with np.errstate(invalid="ignore", divide="ignore"):
        lam = np.where(ok & (acc[:, 1] > 0), acc[:, 0] / acc[:, 1], np.nan)
    names = [STATUS_NAMES[int(s)] for s in status]
    if not with_error:
        return lam, names
    err = np.array([blocks.standard_error(a, 0, 1) if good else np.nan
                    for a, good in zip(acc, ok)])
    return lam, names, err
