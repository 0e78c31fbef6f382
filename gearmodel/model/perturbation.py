"""Random perturbations of section 3.4, drawn in Python and streamed to the kernels.

Every perturbation is Gaussian with the standard deviation given in :class:`GearParams`
(``sigma_*``). In "held" mode (the default) the time axis is cut into windows of length
``tau = T / ceil(T / noise_hold)`` (T the mesh period), one value is drawn per window and
held over it, and every RK4 step reads the window its start lies in: a piecewise-constant
process with correlation time tau, whose statistics do not depend on the step (halving h
makes two steps read each draw). At ``h = tau`` (the book's step when ``h_max =
noise_hold``) it draws exactly the numbers of "per_step" mode, where a fresh value is drawn
for every RK4 step (a process tied to the step: halving h doubles the independent draws per
unit time). In "per_run" mode one value per trajectory is drawn and held for the whole run.

The frequency perturbation enters as a frequency, not as a jump of the phase: in step k the
mesh phase is ``w t + d_w[k] (t - t_k) + h * sum_{j<k} d_w[j]``. The kernels read it as
``(w + d_w) t + phi`` with ``phi[k] = h * sum_{j<k} d_w[j] - d_w[k] t_k`` computed here.

Random numbers come only from a ``numpy.random.Generator`` (PCG64) built from a
``SeedSequence``; blocks are drawn in order, so the stream (and every result) is the same
whatever the block size (a window's draw is kept across blocks), and sums run sequentially
for the same reason.
"""

import numpy as np
from numba import njit

from . import layout as L


def root_sequence(seed):
    """Returns a fresh SeedSequence for ``seed``.

    Parameters
    ----------
    seed : None, int or numpy.random.SeedSequence
        None: new OS entropy; an integer >= 0; or a SeedSequence, copied so that spawning
        does not mutate the caller's object (not checked here: see
        :func:`gearmodel.dynamics.checks.seed`).

    Returns
    -------
    numpy.random.SeedSequence
    """
    if isinstance(seed, np.random.SeedSequence):
        return np.random.SeedSequence(seed.entropy, spawn_key=seed.spawn_key,
                                      pool_size=seed.pool_size)
    return np.random.SeedSequence(seed)


class Perturbation:
    """Noise source (see :mod:`gearmodel.dynamics.noise`) of one gear trajectory.

    ``width`` is 11: the ten deltas in the order of :data:`gearmodel.model.layout.SIGMA_FIELDS`
    followed by the phase offset ``phi``. In "per_run" mode the ten deltas are drawn once,
    when the object is made, and ``phi`` is 0.

    Parameters
    ----------
    params : GearParams
        Gives the standard deviations ``sigma_*`` and ``noise_mode`` ("per_step" or
        "per_run").
    h : float
        The trajectory's RK4 step (dimensionless time), > 0: ``phi`` sums ``h * d_w``.
    seed_sequence : numpy.random.SeedSequence
        Seeds the trajectory's PCG64 generator (one child of the run's root sequence).
    t0 : float, optional
        Initial time of the trajectory (default 0.0).
    omega : float, optional
        The mesh frequency w_h*, > 0; required in "held" mode (it fixes the window
        ``tau = T / ceil(T / noise_hold)``, ``T = 2 pi / omega``).

    Attributes
    ----------
    width : int
        11 (:data:`gearmodel.model.layout.N_NOISE`).
    sigma : numpy.ndarray, shape (10,)
        The standard deviations, in the order of ``SIGMA_FIELDS``.
    active : numpy.ndarray of int
        Indices of the nonzero ``sigma`` (only these are drawn).
    per_run : bool
        True in "per_run" mode.
    tau : float or None
        The hold window in "held" mode (None otherwise: "per_step" holds over the step).

    Raises
    ------
    ValueError
        If ``h`` is not > 0, or ``omega`` is missing or not > 0 in "held" mode.
    """

    width = L.N_NOISE

    def __init__(self, params, h, seed_sequence, t0=0.0, omega=None):
        self.sigma = np.array([getattr(params, n) for n in L.SIGMA_FIELDS])
        self.active = np.flatnonzero(self.sigma > 0)
        self.h = float(h)
        if not self.h > 0:
            raise ValueError(f"h must be > 0, got {h!r}")
        self.t0 = float(t0)
        self.per_run = params.noise_mode == "per_run"
        self.tau = None
        if params.noise_mode == "held":
            if omega is None or not float(omega) > 0:
                raise ValueError(f"omega must be > 0 for noise_mode 'held' (it fixes the "
                                 f"hold window), got {omega!r}")
            self.tau = hold_window(params, omega)
        self._gen = np.random.Generator(np.random.PCG64(seed_sequence))
        self._next = 0
        self._phase = 0.0
        self._const = None
        # "held": the windows drawn so far (counted from the one t0 lies in) and the last
        self._k0 = 0 if self.tau is None else _window(self.t0, self.tau)
        self._drawn = 0
        self._last = None
        if self.per_run:
            d = np.zeros(L.N_NOISE)
            d[self.active] = self._gen.standard_normal(self.active.size) * \
                self.sigma[self.active]
            self._const = d

    def block(self, i_start, i_end):
        """Returns the rows of steps ``i_start .. i_end - 1`` as a new array (see :meth:`fill`).

        Parameters
        ----------
        i_start : int
            First step: the ``i_end`` of the previous request (0 at first).
        i_end : int
            One past the last step, >= ``i_start``.

        Returns
        -------
        numpy.ndarray, shape (i_end - i_start, 11), float64

        Raises
        ------
        RuntimeError
            If the blocks are not requested in order.
        """
        out = np.empty((i_end - i_start, L.N_NOISE))
        self.fill(i_start, i_end, out)
        return out

    def fill(self, i_start, i_end, out):
        """Writes the rows of steps ``i_start .. i_end - 1`` into ``out`` ((rows, 11)).

        The same numbers as :meth:`block` (sweeps fill one shared buffer in place).

        Parameters
        ----------
        i_start : int
            First step: the ``i_end`` of the previous request (0 at first), so the stream does
            not depend on the block size.
        i_end : int
            One past the last step, >= ``i_start``.
        out : numpy.ndarray, shape (i_end - i_start, 11), float64
            Receives the rows (may be a view).

        Raises
        ------
        RuntimeError
            If the blocks are not requested in order.
        """
        if i_start != self._next:
            raise RuntimeError(f"noise blocks must be requested in order: expected step "
                               f"{self._next}, got {i_start}")
        self._next = i_end
        rows = i_end - i_start
        if self.per_run:
            out[:] = self._const
            return
        if self.tau is None or rows == 0:
            z = self._gen.standard_normal((rows, self.active.size))
            idx = np.arange(rows)
        else:
            t = self.t0 + np.arange(i_start, i_end) * self.h
            k = _window(t, self.tau) - self._k0
            new = int(k[-1]) + 1 - self._drawn
            z = self._gen.standard_normal((new, self.active.size))
            if self._drawn > 0:
                # the window the previous block ended in may go on into this one
                z = np.concatenate([self._last[None], z])
                idx = k - (self._drawn - 1)
            else:
                idx = k
            self._drawn += new
            self._last = z[-1].copy()
        self._phase = _rows(z, idx, self.active, self.sigma, self.sigma[9] > 0, self.h,
                            self.t0, i_start, self._phase, out)


def hold_window(params, omega):
    """Returns the hold window of "held" noise at mesh frequency ``omega``: ``T /
    ceil(T / params.noise_hold)`` with ``T = 2 pi / omega`` (a whole number of windows per
    mesh period, each at most ``noise_hold`` long).

    Parameters
    ----------
    params : GearParams
        Gives ``noise_hold``.
    omega : float
        Mesh frequency w_h*, > 0.

    Returns
    -------
    float
    """
    T = 2.0 * np.pi / float(omega)
    return T / np.ceil(T / params.noise_hold)


def _window(t, tau):
    """Returns the index of the window of length ``tau`` that time ``t`` lies in,
    ``floor(t / tau)``, with a relative tolerance of 1e-12 so that a step that starts on a
    window's edge (t = k tau up to rounding) reads window k, not k - 1."""
    q = np.asarray(t, dtype=np.float64) / tau
    return np.floor(q + 1e-12 * (1.0 + np.abs(q))).astype(np.int64)


@njit(cache=True, nogil=True)
def _rows(z, idx, active, sigma, frequency, h, t0, i_start, phase, out):
    """Writes the noise rows of steps ``i_start ..`` into ``out`` (rows, 11) and returns
    the phase sum after them: row r reads the draws ``z[idx[r]]`` (its window's), and
    column ``active[c]`` is ``z[idx[r], c] * sigma[active[c]]``,
    the other deltas 0; column 10 is ``phi[k] = h * sum_{j<k} d_w[j] - d_w[k] t_k`` (0
    without a frequency perturbation), summed in order from ``phase``. The arithmetic of
    the numpy expressions it replaces, operation for operation, without their temporaries
    (a broadcast into strided columns and the phase's cumulative sum)."""
    n = active.size
    if n == 10:
        # every delta active (the common case): the draws land in their columns
        for r in range(out.shape[0]):
            k = idx[r]
            for c in range(10):
                out[r, c] = z[k, c] * sigma[c]
            out[r, 10] = 0.0
    else:
        for r in range(out.shape[0]):
            for c in range(11):
                out[r, c] = 0.0
            k = idx[r]
            for c in range(n):
                out[r, active[c]] = z[k, c] * sigma[active[c]]
    if frequency:
        for r in range(out.shape[0]):
            dw = out[r, 9]
            out[r, 10] = phase - dw * (t0 + float(i_start + r) * h)
            phase = phase + h * dw
    return phase
