"""Trajectories and stroboscopic (Poincaré) sampling of any numba right-hand side.

The stroboscopic map samples the flow once per forcing period ``T``: the Poincaré section
of a periodically forced system (Guckenheimer & Holmes 1983, sect. 1.5). Two schedules:

* ``mode="exact"`` (default): the step is ``h = T / ceil(T / h_max)``, so every sample
  falls exactly on a multiple of ``T`` and one sample step equals integrating one period;
* ``mode="nearest"``: a fixed step ``h = h_max`` and the sample taken at the step nearest
  to each multiple of ``T``, as a fixed-step code that ignores the period would do. The
  samples then drift through the orbit and a period-1 orbit shows several "points".
"""

from dataclasses import dataclass

import numpy as np
from numba.core.registry import CPUDispatcher

from . import checks as v
from ._rk4 import STATUS_NAMES
from ._specialise import kernels
from .noise import empty_block, segments

#: default divergence bound on |x_i|
BOUND = 1e8
#: steps per noise block requested from a noise source
CHUNK = 8192


def check_rhs(name, f):
    """Raises TypeError unless ``f`` is a numba ``@njit`` function."""
    if not isinstance(f, CPUDispatcher):
        raise TypeError(f"{name} must be a numba @njit function f(t, x, p, out), "
                        f"got {type(f).__name__}")


def check_params(p):
    """Returns a fresh float64 copy of the parameter vector ``p``."""
    a = np.array(p, dtype=np.float64)
    if a.ndim != 1:
        raise ValueError(f"p must be a 1-D float64 parameter array, got shape {a.shape}")
    return a


def schedule(period, h_max, n_transient, n_points, mode="exact"):
    """Returns ``(h, sample_steps)`` for stroboscopic sampling at multiples of ``period``.

    ``sample_steps[k]`` is the step index of the state at (or, in "nearest" mode, nearest
    to) time ``(n_transient + k) * period``.
    """
    period = v.positive("period", period)
    h_max = v.positive("h_max", h_max)
    if h_max > period:
        raise ValueError(f"h_max must be <= the forcing period {period:.6g}, got {h_max!r}")
    n_transient = v.integer("n_transient", n_transient, 0)
    n_points = v.integer("n_points", n_points, 1)
    v.choice("mode", mode, ("exact", "nearest"))
    k = np.arange(n_transient, n_transient + n_points, dtype=np.int64)
    h, per_period = step_size(period, h_max, mode)
    if mode == "exact":
        return h, k * int(per_period)
    return h, np.rint(k * per_period).astype(np.int64)


def step_sizes(periods, h_max, mode="exact"):
    """Returns ``(h, steps per period)`` arrays for an array of periods:
    ``h = period / ceil(period / h_max)`` and an integer count in "exact" mode, ``h = h_max``
    and ``period / h_max`` in "nearest" mode (the rule of every sweep and trajectory).
    The arguments are assumed valid (see :func:`schedule`)."""
    T = np.asarray(periods, dtype=np.float64)
    if mode == "exact":
        n = np.ceil(T / h_max - 1e-12)
        return T / n, n
    return np.full(T.shape, float(h_max)), T / h_max


def step_size(period, h_max, mode="exact"):
    """Returns ``(h, steps per period)`` of one period (see :func:`step_sizes`)."""
    h, n = step_sizes(np.array([period], dtype=np.float64), h_max, mode)
    return float(h[0]), float(n[0])


@dataclass(frozen=True)
class Trajectory:
    """A sampled trajectory: times ``t`` (n,), states ``x`` (n, dim), a ``status`` string
    ("ok" or why it diverged) and the step ``h`` used. Rows after a divergence are NaN."""
    t: np.ndarray
    x: np.ndarray
    status: str
    h: float

    @property
    def diverged(self):
        return self.status != "ok"


def _drive(rhs, x, p, t0, h, samples, noise, noise_offset, bound):
    """Runs ``_run`` over the sample schedule, feeding noise blocks; returns (out, status)."""
    _run = kernels(rhs).run
    out = np.empty((samples.shape[0], x.shape[0]))
    w = np.empty((5, x.shape[0]))
    i_end = int(samples[-1])
    if noise is None:
        _, st = _run(x, p, t0, h, 0, i_end, empty_block(), 0, bound, samples, 0, out, w)
        return out, st
    k = 0
    st = 0
    for a, b in segments(0, max(i_end, 1), CHUNK):
        blk = noise.block(a, b)
        k, st = _run(x, p, t0, h, a, b, blk, noise_offset, bound, samples, k, out, w)
        if st != 0 or k >= samples.shape[0]:
            break
    return out, st


def integrate(rhs, x0, p, h, n_steps, t0=0.0, every=1, bound=BOUND, noise=None,
              noise_offset=0):
    """Returns a :class:`Trajectory` of ``rhs`` by fixed-step RK4, sampled every ``every`` steps.

    Parameters
    ----------
    rhs : numba function ``rhs(t, x, p, out)``
    x0 : initial state; p : float64 parameter array; h : step; n_steps : number of steps
    t0 : initial time (default 0.0); every : sampling stride in steps (default 1)
    bound : divergence bound on |x_i| (default 1e8)
    noise, noise_offset : an optional noise source (see :mod:`gearmodel.dynamics.noise`)
    """
    check_rhs("rhs", rhs)
    p = check_params(p)
    x = v.vector("x0", x0)
    h = v.positive("h", h)
    n_steps = v.integer("n_steps", n_steps, 1)
    every = v.integer("every", every, 1)
    t0 = v.finite_real("t0", t0)
    bound = v.positive("bound", bound)
    samples = np.arange(0, n_steps + 1, every, dtype=np.int64)
    out, st = _drive(rhs, x, p, t0, h, samples, noise, noise_offset, bound)
    return Trajectory(t0 + samples * h, out, STATUS_NAMES[st], h)


def stroboscopic(rhs, x0, p, period, n_transient, n_points, h_max, mode="exact", t0=0.0,
                 bound=BOUND, noise=None, noise_offset=0):
    """Returns a :class:`Trajectory` of the states at ``t0 + k*period``,
    ``k = n_transient, ..., n_transient + n_points - 1`` (the stroboscopic map).

    ``mode`` is "exact" (default; step ``period / ceil(period / h_max)``) or "nearest"
    (fixed step ``h_max``, nearest step to each multiple of the period).
    """
    check_rhs("rhs", rhs)
    p = check_params(p)
    x = v.vector("x0", x0)
    t0 = v.finite_real("t0", t0)
    bound = v.positive("bound", bound)
    h, samples = schedule(period, h_max, n_transient, n_points, mode)
    out, st = _drive(rhs, x, p, t0, h, samples, noise, noise_offset, bound)
    return Trajectory(t0 + samples * h, out, STATUS_NAMES[st], h)
