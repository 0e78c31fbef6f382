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
    """Raises TypeError unless ``f`` is a numba ``@njit`` function.

    Parameters
    ----------
    name : str
        The argument's name, quoted in the error message (e.g. ``"rhs"``, ``"jac"``).
    f : object
        The candidate right-hand side ``f(t, x, p, out)`` or Jacobian ``f(t, x, p, J)``.

    Raises
    ------
    TypeError
        If ``f`` is not a numba ``CPUDispatcher`` (a plain Python function, for instance):
        the kernels are compiled to call it, so it must be compiled itself.
    """
    if not isinstance(f, CPUDispatcher):
        raise TypeError(f"{name} must be a numba @njit function f(t, x, p, out), "
                        f"got {type(f).__name__}")


def check_params(p):
    """Returns a fresh float64 copy of the parameter vector ``p``.

    Parameters
    ----------
    p : array_like, shape (n_params,)
        The parameter vector read by the right-hand side.

    Returns
    -------
    numpy.ndarray, shape (n_params,), float64
        A new array: the kernels write noise rows into it, so the caller's ``p`` is never
        modified.

    Raises
    ------
    ValueError
        If ``p`` is not one-dimensional.
    """
    a = np.array(p, dtype=np.float64)
    if a.ndim != 1:
        raise ValueError(f"p must be a 1-D float64 parameter array, got shape {a.shape}")
    return a


def schedule(period, h_max, n_transient, n_points, mode="exact"):
    """Returns ``(h, sample_steps)`` for stroboscopic sampling at multiples of ``period``.

    ``sample_steps[k]`` is the step index of the state at (or, in "nearest" mode, nearest
    to) time ``(n_transient + k) * period``.

    Parameters
    ----------
    period : float
        Forcing period ``T``, in the time unit of the right-hand side; finite and > 0.
    h_max : float
        Largest allowed step, ``0 < h_max <= period``.
    n_transient : int
        Periods skipped before the first sample, >= 0.
    n_points : int
        Number of samples, >= 1.
    mode : {"exact", "nearest"}, optional
        "exact" (default): ``h = period / ceil(period / h_max)``, every sample exactly on a
        multiple of the period; "nearest": ``h = h_max`` and the step nearest to each
        multiple (see the module docstring).

    Returns
    -------
    h : float
        The step size.
    sample_steps : numpy.ndarray, shape (n_points,), int64
        Increasing step indices of the samples, counted from the initial time.

    Raises
    ------
    TypeError
        If a number has the wrong type (see :mod:`gearmodel.dynamics.checks`).
    ValueError
        If ``period`` or ``h_max`` is not finite and > 0, ``h_max > period``,
        ``n_transient < 0``, ``n_points < 1`` or ``mode`` is neither schedule.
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
    """Returns ``(h, steps per period)`` arrays for an array of periods.

    ``h = period / ceil(period / h_max)`` and an integer count in "exact" mode, ``h = h_max``
    and ``period / h_max`` in "nearest" mode (the rule of every sweep and trajectory). A
    ratio ``period / h_max`` within 1e-12 above a whole number counts as that number, so a
    period that is a multiple of ``h_max`` up to rounding gets no extra step. The arguments
    are assumed valid (see :func:`schedule`): nothing is checked here.

    Parameters
    ----------
    periods : array_like of float, any shape
        Forcing periods, each finite and >= ``h_max``.
    h_max : float
        Largest allowed step, > 0.
    mode : {"exact", "nearest"}, optional
        The schedule (default "exact"); any other value is treated as "nearest".

    Returns
    -------
    h : numpy.ndarray, float64, shape of ``periods``
        The step of each period.
    n : numpy.ndarray, float64, shape of ``periods``
        Steps per period: a whole number (stored as a float) in "exact" mode,
        ``period / h_max`` in "nearest" mode.
    """
    T = np.asarray(periods, dtype=np.float64)
    if mode == "exact":
        n = np.ceil(T / h_max - 1e-12)
        return T / n, n
    return np.full(T.shape, float(h_max)), T / h_max


def step_size(period, h_max, mode="exact"):
    """Returns ``(h, steps per period)`` of one period, as floats (see :func:`step_sizes`).

    Parameters
    ----------
    period : float
        Forcing period, >= ``h_max`` (not checked).
    h_max : float
        Largest allowed step, > 0 (not checked).
    mode : {"exact", "nearest"}, optional
        The schedule (default "exact").

    Returns
    -------
    h : float
        The step.
    n : float
        Steps per period (a whole number in "exact" mode).
    """
    h, n = step_sizes(np.array([period], dtype=np.float64), h_max, mode)
    return float(h[0]), float(n[0])


@dataclass(frozen=True)
class Trajectory:
    """A sampled trajectory, as returned by :func:`integrate` and :func:`stroboscopic`.

    Rows after a divergence are NaN.

    Attributes
    ----------
    t : numpy.ndarray, shape (n,)
        Sample times.
    x : numpy.ndarray, shape (n, dim)
        States at the times ``t``.
    status : str
        "ok", or why the trajectory diverged (a value of :data:`STATUS_NAMES`).
    h : float
        The RK4 step used.
    """
    t: np.ndarray
    x: np.ndarray
    status: str
    h: float

    @property
    def diverged(self):
        """Returns True when the trajectory diverged (``status != "ok"``).

        Returns
        -------
        bool
        """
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

    Method: the classical fourth-order Runge-Kutta scheme with a fixed step (Hairer, Nørsett
    & Wanner 1993, *Solving Ordinary Differential Equations I*, sect. II.1). Time is
    ``t0 + i * h``, never accumulated.

    Parameters
    ----------
    rhs : numba ``@njit`` function
        Right-hand side ``rhs(t, x, p, out)``, writing dx/dt into ``out``.
    x0 : array_like, shape (dim,)
        Initial state, finite, ``dim >= 1`` (copied).
    p : array_like, shape (n_params,)
        Float64 parameter vector passed to ``rhs`` (copied; noise rows are written into the
        copy).
    h : float
        RK4 step, finite and > 0, in the time unit of ``rhs``.
    n_steps : int
        Number of steps, >= 1.
    t0 : float, optional
        Initial time, finite (default 0.0).
    every : int, optional
        Sampling stride in steps, >= 1 (default 1): samples at steps 0, ``every``,
        ``2 * every``, ... up to ``n_steps``.
    bound : float, optional
        Divergence bound on every ``|x_i|``, > 0 (default :data:`BOUND` = 1e8).
    noise : noise source or None, optional
        An object with ``width`` and ``block(i_start, i_end)`` (see
        :mod:`gearmodel.dynamics.noise`); its row for step ``i`` is loaded into
        ``p[noise_offset:]`` before the step. None (default): no perturbation.
    noise_offset : int, optional
        Index in ``p`` of the first noise slot (default 0); ``p`` must have at least
        ``noise_offset + noise.width`` entries.

    Returns
    -------
    Trajectory
        ``t`` (n,) with ``n = n_steps // every + 1``, ``x`` (n, dim), ``status`` and ``h``;
        rows after a divergence are NaN.

    Raises
    ------
    TypeError
        If ``rhs`` is not a numba function or a scalar argument has the wrong type.
    ValueError
        If ``p`` is not 1-D, ``x0`` is not a finite non-empty 1-D array, or a scalar is
        outside its range.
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
    """Returns a :class:`Trajectory` of the stroboscopic map, the states at ``t0 + k * period``.

    ``k = n_transient, ..., n_transient + n_points - 1``: the Poincaré section of a
    periodically forced system (Guckenheimer & Holmes 1983, sect. 1.5), integrated by
    fixed-step RK4 (Hairer, Nørsett & Wanner 1993, sect. II.1).

    Parameters
    ----------
    rhs : numba ``@njit`` function
        Right-hand side ``rhs(t, x, p, out)``, writing dx/dt into ``out``.
    x0 : array_like, shape (dim,)
        Initial state at ``t0``, finite, ``dim >= 1`` (copied).
    p : array_like, shape (n_params,)
        Float64 parameter vector passed to ``rhs`` (copied).
    period : float
        Forcing period, finite and > 0, in the time unit of ``rhs``.
    n_transient : int
        Periods integrated before the first sample, >= 0.
    n_points : int
        Number of samples, >= 1.
    h_max : float
        Largest allowed step, ``0 < h_max <= period``.
    mode : {"exact", "nearest"}, optional
        "exact" (default; step ``period / ceil(period / h_max)``) or "nearest" (fixed step
        ``h_max``, nearest step to each multiple of the period); see :func:`schedule`.
    t0 : float, optional
        Initial time, finite (default 0.0).
    bound : float, optional
        Divergence bound on every ``|x_i|``, > 0 (default :data:`BOUND` = 1e8).
    noise : noise source or None, optional
        Optional perturbation, as for :func:`integrate` (default None).
    noise_offset : int, optional
        Index in ``p`` of the first noise slot (default 0).

    Returns
    -------
    Trajectory
        ``t`` (n_points,) the sample times ``t0 + sample_steps * h`` (in "nearest" mode the
        times of the nearest steps), ``x`` (n_points, dim), ``status`` and ``h``; rows after a
        divergence are NaN.

    Raises
    ------
    TypeError
        If ``rhs`` is not a numba function or a scalar argument has the wrong type.
    ValueError
        If ``p`` or ``x0`` is invalid or a scalar is outside its range (see
        :func:`schedule`).
    """
    check_rhs("rhs", rhs)
    p = check_params(p)
    x = v.vector("x0", x0)
    t0 = v.finite_real("t0", t0)
    bound = v.positive("bound", bound)
    h, samples = schedule(period, h_max, n_transient, n_points, mode)
    out, st = _drive(rhs, x, p, t0, h, samples, noise, noise_offset, bound)
    return Trajectory(t0 + samples * h, out, STATUS_NAMES[st], h)
