"""Noise sources: how perturbations drawn in Python reach the kernels.

A noise source is any object with an integer attribute ``width`` and a method
``block(i_start, i_end)`` returning a C-contiguous float64 array of shape
``(i_end - i_start, width)``: row ``r`` is loaded into ``p[noise_offset:]`` before step
``i_start + r``. Blocks are requested in increasing, contiguous order, so a source backed by
a random generator produces the same stream whatever the block size. The kernels never draw
random numbers themselves.
"""

import numpy as np

#: an empty block: "no perturbation", seen by the kernels as a zero-row array
def empty_block(width=1):
    """Returns a (0, width) float64 array, the kernels' "no noise" marker.

    Parameters
    ----------
    width : int, optional
        Number of columns (default 1); values below 1 give 1.

    Returns
    -------
    numpy.ndarray, shape (0, max(width, 1)), float64
    """
    return np.zeros((0, max(int(width), 1)))


class ArrayNoise:
    """A noise source backed by a precomputed (n_steps, width) array.

    Steps past the end of the array see its last row (so a single row is a constant,
    per-run perturbation).

    Parameters
    ----------
    values : array_like, shape (n_steps, width)
        Row ``i`` is loaded into ``p[noise_offset:]`` before step ``i``; non-empty and
        finite (copied to a C-contiguous float64 array).

    Attributes
    ----------
    values : numpy.ndarray, shape (n_steps, width)
        The rows.
    width : int
        Number of noise slots per step.

    Raises
    ------
    ValueError
        If ``values`` is not a non-empty 2-D array or is not finite.
    """

    def __init__(self, values):
        a = np.ascontiguousarray(values, dtype=np.float64)
        if a.ndim != 2 or a.shape[0] == 0:
            raise ValueError(f"noise values must be a non-empty 2-D array, got shape {a.shape}")
        if not np.all(np.isfinite(a)):
            raise ValueError("noise values must be finite")
        self.values = a
        self.width = a.shape[1]

    def block(self, i_start, i_end):
        """Returns the rows of steps ``i_start .. i_end - 1`` (past the end: the last row).

        Parameters
        ----------
        i_start : int
            First step, >= 0.
        i_end : int
            One past the last step, >= ``i_start``.

        Returns
        -------
        numpy.ndarray, shape (i_end - i_start, width), float64
            A new C-contiguous array.
        """
        idx = np.minimum(np.arange(i_start, i_end), self.values.shape[0] - 1)
        return np.ascontiguousarray(self.values[idx])


def segments(i_start, i_end, chunk):
    """Yields ``(a, b)`` pairs covering ``[i_start, i_end)`` in pieces of at most ``chunk``.

    Parameters
    ----------
    i_start : int
        First step.
    i_end : int
        One past the last step; nothing is yielded when ``i_end <= i_start``.
    chunk : int
        Largest piece, >= 1 (not checked).

    Yields
    ------
    a, b : int
        ``i_start <= a < b <= i_end``, ``b - a <= chunk``, in increasing order.
    """
    a = i_start
    while a < i_end:
        b = min(a + chunk, i_end)
        yield a, b
        a = b
