"""Strided work on Python threads, for numba kernels that release the GIL."""

from concurrent.futures import ThreadPoolExecutor

from numba import get_num_threads


def strided(kernel, n, *args, buffers=tuple):
    """Runs ``kernel(first, stride, *args, *buffers())`` on ``min(n,
    numba.get_num_threads())`` Python threads, thread ``c`` taking items ``c, c + stride,
    ...`` of ``n`` (sort costly items first). ``buffers`` makes each thread's private work
    arrays. The kernel must write only its own items' slots: the results then do not depend
    on the thread count. Python threads rather than a numba ``prange``, because numba
    cannot cache a ``prange`` kernel on disk ("dynamic globals")."""
    nc = max(1, min(n, get_num_threads()))
    if nc == 1:
        kernel(0, 1, *args, *buffers())
        return
    with ThreadPoolExecutor(nc) as ex:
        futures = [ex.submit(kernel, c, nc, *args, *buffers()) for c in range(nc)]
        for fut in futures:
            fut.result()
