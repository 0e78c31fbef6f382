"""Parameter sweeps of any numba right-hand side, parallel over parameter rows.

Each row ``j`` of ``P`` is one parameter vector (one value of the swept parameter) with
its own forcing period, step and schedule. Rows are independent, so the result of a row
does not depend on the other rows, on their order or on the number of threads.
"""

import numpy as np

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

    ``points`` has shape (n_rows, n_points, dim): row ``j`` holds the states at
    ``t0 + k * periods[j]`` for ``k = n_transient, ...`` (see
    :func:`gearmodel.dynamics.integrate.stroboscopic` for ``mode``); NaN after a divergence.
    ``status`` is a list of status strings, ``h`` the step used per row. Rows run in
    parallel (Python threads over GIL-free kernels); ``noises`` is ``None`` or one noise
    source per row.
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
                       bound=BOUND, noises=None, noise_offset=0):
    """Returns ``(lam, status)``: Benettin's maximal exponent for every parameter row.

    Row ``j`` uses step ``H[j]``, discards ``n_transient[j]`` steps, averages over the
    next ``n_steps[j]`` and renormalises every ``renorm[j]`` steps (integers or arrays).
    NaN where a row diverged. Rows run in parallel (Python threads over GIL-free kernels).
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
    acc = np.zeros((nv, 2))
    status = np.zeros(nv, dtype=np.int64)
    i_end = int(I_stop.max())
    t0 = v.finite_real("t0", t0)
    run = kernels(rhs).sweep_benettin
    if noises is None:
        strided(run, nv, X, Y, Pm, t0, Hm, 0, i_end, I_acc, I_stop, R, d0,
                np.zeros((nv, 0, 1)), noise_offset, bound, status, acc)
    else:
        chunk = _chunk(nv, noises[0].width)
        feed = _NoiseFeed(noises, nv, min(chunk, i_end))
        for a, b in segments(0, i_end, chunk):
            strided(run, nv, X, Y, Pm, t0, Hm, a, b, I_acc, I_stop, R, d0,
                    feed.block(a, b), noise_offset, bound, status, acc)
    with np.errstate(invalid="ignore", divide="ignore"):
        lam = np.where((status == 0) & (acc[:, 1] > 0), acc[:, 0] / acc[:, 1], np.nan)
    return lam, [STATUS_NAMES[int(s)] for s in status]
