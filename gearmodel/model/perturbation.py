"""Random perturbations of section 3.4, drawn in Python and streamed to the kernels.

Every perturbation is Gaussian with the standard deviation given in :class:`GearParams`
(``sigma_*``). In "per_step" mode a fresh value is drawn for every RK4 step and held over
the step (the noise is therefore tied to the step size: halving h doubles the number of
independent draws per unit time); in "per_run" mode one value per trajectory is drawn and
held for the whole run.

The frequency perturbation enters as a frequency, not as a jump of the phase: in step k the
mesh phase is ``w t + d_w[k] (t - t_k) + h * sum_{j<k} d_w[j]``. The kernels read it as
``(w + d_w) t + phi`` with ``phi[k] = h * sum_{j<k} d_w[j] - d_w[k] t_k`` computed here.

Random numbers come only from a ``numpy.random.Generator`` (PCG64) built from a
``SeedSequence``; blocks are drawn in order, so the stream (and every result) is the same
whatever the block size, and sums run sequentially for the same reason.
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
    """

    width = L.N_NOISE

    def __init__(self, params, h, seed_sequence, t0=0.0):
        self.sigma = np.array([getattr(params, n) for n in L.SIGMA_FIELDS])
        self.active = np.flatnonzero(self.sigma > 0)
        self.h = float(h)
        self.t0 = float(t0)
        self.per_run = params.noise_mode == "per_run"
        self._gen = np.random.Generator(np.random.PCG64(seed_sequence))
        self._next = 0
        self._phase = 0.0
        self._const = None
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
        z = self._gen.standard_normal((rows, self.active.size))
        self._phase = _rows(z, self.active, self.sigma, self.sigma[9] > 0, self.h,
                            self.t0, i_start, self._phase, out)


@njit(cache=True, nogil=True)
def _rows(z, active, sigma, frequency, h, t0, i_start, phase, out):
    """Writes the noise rows of steps ``i_start ..`` into ``out`` (rows, 11) and returns
    the phase sum after them: column ``active[c]`` is ``z[:, c] * sigma[active[c]]``,
    the other deltas 0; column 10 is ``phi[k] = h * sum_{j<k} d_w[j] - d_w[k] t_k`` (0
    without a frequency perturbation), summed in order from ``phase``. The arithmetic of
    the numpy expressions it replaces, operation for operation, without their temporaries
    (a broadcast into strided columns and the phase's cumulative sum)."""
    n = active.size
    if n == 10:
        # every delta active (the common case): the draws land in their columns
        for r in range(out.shape[0]):
            for c in range(10):
                out[r, c] = z[r, c] * sigma[c]
            out[r, 10] = 0.0
    else:
        for r in range(out.shape[0]):
            for c in range(11):
                out[r, c] = 0.0
            for c in range(n):
                out[r, active[c]] = z[r, c] * sigma[active[c]]
    if frequency:
        for r in range(out.shape[0]):
            dw = out[r, 9]
            out[r, 10] = phase - dw * (t0 + float(i_start + r) * h)
            phase = phase + h * dw
    return phase
