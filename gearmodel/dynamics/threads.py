"""Strided work on Python threads, for numba kernels that release the GIL."""

from concurrent.futures import ThreadPoolExecutor

import numpy as np
from numba import get_num_threads


def strided(kernel, n, *args, buffers=tuple):
    """Runs ``kernel(first, stride, *args, *buffers())`` on threads strided over ``n`` items.

    ``min(n, numba.get_num_threads())`` Python threads (at least one); thread ``c`` takes
    items ``c, c + stride, ...`` of ``n`` (sort costly items first). The kernel must write
    only its own items' slots: the results then do not depend on the thread count. Python
    threads rather than a numba ``prange``, because numba cannot cache a ``prange`` kernel on
    disk ("dynamic globals").

    Parameters
    ----------
    kernel : callable
        ``kernel(first, stride, *args, *buffers)``, typically a numba ``nogil=True`` kernel
        (a kernel that holds the GIL runs the threads one after another).
    n : int
        Number of items; with ``n <= 1`` the kernel runs once, on the calling thread.
    *args
        Passed to every call, shared by the threads; a read-only array (a broadcast view,
        a memory map) is passed as a writeable copy.
    buffers : callable, optional
        Called once per thread, returns a tuple of that thread's private work arrays,
        appended to the arguments (default ``tuple``: none).

    Raises
    ------
    Exception
        Whatever a call of ``kernel`` raises, re-raised in the calling thread.
    """
    # numba types an array's writeability: a read-only argument would compile (and cache)
    # a second copy of the kernel
    args = tuple(np.array(a) if isinstance(a, np.ndarray) and not a.flags.writeable else a
                 for a in args)
    nc = max(1, min(n, get_num_threads()))
    if nc == 1:
        kernel(0, 1, *args, *buffers())
        return
    with ThreadPoolExecutor(nc) as ex:
        futures = [ex.submit(kernel, c, nc, *args, *buffers()) for c in range(nc)]
        for fut in futures:
            fut.result()
