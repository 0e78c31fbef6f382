"""The error of a Lyapunov exponent by batch means: the averaging interval is cut into
blocks of whole renormalisation intervals, the exponent is measured on each block, and
its standard error is the spread of the block means over the square root of their number
(Flyvbjerg & Petersen 1989, J. Chem. Phys. 91:461; the usual estimator for a time
average of correlated samples once the blocks are longer than the correlation time).

The kernels keep their sums in rows of an accumulator array with one column per lane
(``L`` columns; 1 for a single trajectory): row 0 the sum of log(d / d0), row 1 the time
of the completed intervals (the exponent is row 0 / row 1), then the rows of
:func:`account` (``ROWS`` in all). :func:`account` is called after every
renormalisation, :func:`standard_error` gives the error at the end.
"""

import math

import numpy as np
from numba import njit

#: the number of blocks the averaging interval is cut into
N_BLOCKS = 10
#: the accumulator rows: log sum, time, log sum at the block's start, sum of the block
#: exponents, sum of their squares, blocks completed
ROWS = 6


def block_length(n_intervals, n_blocks=N_BLOCKS):
    """Returns the renormalisation intervals per block: ``n_intervals // n_blocks``, or 0
    (no error) when there are fewer intervals than two blocks need.

    Parameters
    ----------
    n_intervals : int
        Renormalisation intervals of the averaging run, >= 0.
    n_blocks : int, optional
        Blocks wanted, >= 2 (default :data:`N_BLOCKS`).

    Returns
    -------
    int
    """
    if n_blocks < 2:
        raise ValueError(f"n_blocks must be >= 2, got {n_blocks!r}")
    k = int(n_intervals) // n_blocks
    return k if k >= 1 else 0


@njit(cache=True, inline="always", error_model="numpy")
def account(acc, l, L, done, K, dt):
    """Returns None; after the ``done``-th renormalisation of a lane closes a block when
    ``done`` is a multiple of ``K`` (> 0): its exponent (the log sum since the block began
    over ``K dt``) is added to rows 3 and 4 and row 5 counts it.

    Parameters
    ----------
    acc : numpy.ndarray, shape (ROWS * L,)
        The accumulator rows (module docstring), one column per lane.
    l : int
        The lane.
    L : int
        The lanes (the row stride).
    done : int
        Renormalisations of the lane so far, this one included.
    K : int
        Intervals per block (0: no blocks).
    dt : float
        The time of one renormalisation interval.

    Returns
    -------
    None
    """
    if K > 0 and done % K == 0:
        rate = (acc[l] - acc[2 * L + l]) / (K * dt)
        acc[2 * L + l] = acc[l]
        acc[3 * L + l] += rate
        acc[4 * L + l] += rate * rate
        acc[5 * L + l] += 1.0


@njit(cache=True, inline="always", error_model="numpy")
def standard_error(acc, l, L):
    """Returns the standard error of a lane's exponent from its block sums: the sample
    standard deviation of the block exponents over sqrt(blocks); NaN with fewer than two
    blocks.

    Parameters
    ----------
    acc : numpy.ndarray, shape (ROWS * L,)
        The accumulator rows, as for :func:`account`.
    l : int
        The lane.
    L : int
        The lanes (the row stride).

    Returns
    -------
    float
    """
    n = acc[5 * L + l]
    if n < 2.0:
        return np.nan
    mean = acc[3 * L + l] / n
    var = (acc[4 * L + l] - n * mean * mean) / (n - 1.0)
    return math.sqrt(max(var, 0.0) / n)
