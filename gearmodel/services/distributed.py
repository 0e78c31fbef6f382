"""Running independent tasks (rows of a regime map) in this process or on a
dask.distributed cluster, with the same results either way.

``scheduler`` is "serial" (this process; numba threads parallelise inside a task),
"local" (a :class:`distributed.LocalCluster` of worker processes on 127.0.0.1, one per
core, each task single-threaded), the address of a running scheduler
(``tcp://host:8786``), or a :class:`distributed.Client`. ``None`` takes
``$GEARMODEL_SCHEDULER`` and otherwise "local".

Numba is warmed on every worker before the tasks start (the kernels load from numba's
disk cache when a worker shares the client's file system, and are compiled once when it
does not). A worker that dies has its task rerun elsewhere by the scheduler; the
caller stores every finished task as it arrives, so even a lost client resumes from the
cache.
"""

import contextlib
import functools
import os

from ..dynamics import checks as v


def resolve(scheduler):
    """Returns the scheduler to use: "serial", "local", an address string or a Client.

    Parameters
    ----------
    scheduler : None, str or distributed.Client
        "serial", "local", a scheduler address containing "://" (e.g.
        ``"tcp://127.0.0.1:8786"``) or a Client; None takes ``$GEARMODEL_SCHEDULER``,
        and "local" when that is unset or empty.

    Returns
    -------
    str or distributed.Client
        ``scheduler`` itself, once checked.

    Raises
    ------
    ValueError
        If a string is none of the above.
    TypeError
        If ``scheduler`` is neither a string nor a Client.
    """
    if scheduler is None:
        scheduler = os.environ.get("GEARMODEL_SCHEDULER") or "local"
    if isinstance(scheduler, str):
        if scheduler in ("serial", "local") or "://" in scheduler:
            return scheduler
        raise ValueError(f"scheduler must be 'serial', 'local', a scheduler address such as "
                         f"'tcp://127.0.0.1:8786' or a distributed.Client; got {scheduler!r}")
    from distributed import Client
    if isinstance(scheduler, Client):
        return scheduler
    raise TypeError(f"scheduler must be a string or a distributed.Client, got "
                    f"{type(scheduler).__name__}")


@contextlib.contextmanager
def client(scheduler, n_workers=None):
    """Yields a connected :class:`distributed.Client` for a non-serial ``scheduler``
    (creating, and afterwards closing, a LocalCluster for "local").

    Parameters
    ----------
    scheduler : str or distributed.Client
        "local", a scheduler address, or a Client (yielded as it is, not closed); as
        returned by :func:`resolve`, not "serial".
    n_workers : int, optional
        Single-threaded worker processes of a "local" cluster, >= 1 (default None: one
        per core); ignored otherwise.

    Yields
    ------
    distributed.Client

    Raises
    ------
    ValueError
        If ``n_workers < 1``.
    """
    from distributed import Client, LocalCluster
    if isinstance(scheduler, Client):
        yield scheduler
        return
    if scheduler == "local":
        n = v.integer("n_workers", n_workers, 1) if n_workers is not None else \
            max(1, os.cpu_count() or 1)
        # one single-threaded worker process per core: numba's own threads would
        # oversubscribe the cores; results do not depend on the thread count. The thread
        # count is set by each task (_one_thread), not by NUMBA_NUM_THREADS in ``env``:
        # dask applies ``env`` inside the spawned worker only after multiprocessing has
        # re-imported the parent's main module, and when that is the ``gearmodel`` console
        # script it imports numba first, with the parent's thread count; numba's next
        # config reload (the first compilation) then raises "Cannot set NUMBA_NUM_THREADS
        # to a different value once the threads have been launched".
        with _restored_log_levels(), \
                LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                             host="127.0.0.1", dashboard_address=None,
                             # the scheduler's HTTP server, dashboard or not, on a free
                             # port: its default 8787, taken by another cluster (two
                             # chapters of make book at once), printed a UserWarning
                             scheduler_kwargs={"dashboard_address": ":0"},
                             env={"OMP_NUM_THREADS": "1"}) as lc, \
                Client(lc) as c:
            try:
                yield c
            except BaseException:
                _quiet()        # Ctrl-C or an error: no shutdown chatter after its message
                raise
            _quiet()            # done: the cluster's close is not news (levels restored)
        return
    import dask
    # dask's own connect timeout (30 s unless configured, e.g. by
    # DASK_DISTRIBUTED__COMM__TIMEOUTS__CONNECT=5s)
    with Client(scheduler, timeout=dask.config.get("distributed.comm.timeouts.connect")) as c:
        yield c


def run(tasks, fn, scheduler, on_result, warm=None, n_workers=None):
    """Runs ``fn(*args)`` for every ``(index, args)`` of ``tasks`` and calls
    ``on_result(index, result)`` as each finishes (in completion order for a cluster).

    ``warm()`` is run once on every worker first (numba compilation).

    Parameters
    ----------
    tasks : iterable of (int, tuple)
        ``(index, args)`` pairs; ``index`` is handed back to ``on_result``.
    fn : callable
        The task, ``fn(*args)``; picklable for a cluster.
    scheduler : None, str or distributed.Client
        Where to run, as for :func:`resolve`: "serial" runs the tasks in order in this
        process, "local" one single-numba-thread task per worker of a LocalCluster.
    on_result : callable
        ``on_result(index, result)``, called in this process as each task finishes.
    warm : callable, optional
        Run once on every worker before the tasks (default None: nothing); not run for
        "serial".
    n_workers : int, optional
        Workers of a "local" cluster, >= 1 (default None: one per core).

    Raises
    ------
    ValueError, TypeError
        As :func:`resolve`.
    KeyboardInterrupt
        On Ctrl-C, after cancelling the tasks and asking every worker to stop.
    """
    scheduler = resolve(scheduler)
    tasks = list(tasks)
    if not tasks:
        return
    if scheduler == "serial":
        for i, args in tasks:
            on_result(i, fn(*args))
        return
    from distributed import as_completed
    if scheduler == "local":
        # one numba thread per task on the cluster we start (one worker per core)
        fn = functools.partial(_one_thread, fn)
        warm = None if warm is None else functools.partial(_one_thread, warm)
    with client(scheduler, n_workers) as c:
        if scheduler == "local":
            c.run(_worker_sigint)
        if warm is not None:
            c.run(warm)
        futures = {c.submit(fn, *args, pure=False): i for i, args in tasks}
        try:
            for fut in as_completed(futures):
                on_result(futures[fut], fut.result())
        except KeyboardInterrupt:
            _stop(c, futures)
            raise
        if scheduler == "local":
            # our own workers, done: their heartbeats can race the scheduler's close and
            # log a traceback after a run that succeeded
            c.run(_quiet)


def _one_thread(fn, *args):
    """Returns ``fn(*args)`` run with one numba thread in the calling thread (numba's
    thread count is per thread, so every task sets its own)."""
    import numba
    numba.set_num_threads(1)
    try:
        return fn(*args)
    except KeyboardInterrupt:
        # a stop request (_stop): an ordinary error for the worker, which stays healthy
        raise RuntimeError("stopped on request") from None


def _worker_sigint():
    """Makes a SIGINT (Ctrl-C reaches every process of the terminal's group) ask this
    worker's running sweep to stop at the end of its block, instead of killing the
    worker's event loop (the nanny would then wait 4 s before killing the process)."""
    import signal
    try:
        signal.signal(signal.SIGINT, lambda signum, frame: _request_stop())
    except ValueError:          # not the process's main thread: leave it as it is
        pass


@contextlib.contextmanager
def _restored_log_levels():
    """Restores dask's and tornado's log levels on exit (:func:`_quiet` lowers them while
    a cluster of ours closes; the caller's own logging is left as it was)."""
    import logging
    names = ("distributed", "tornado")
    old = {n: logging.getLogger(n).level for n in names}
    try:
        yield
    finally:
        for n, level in old.items():
            logging.getLogger(n).setLevel(level)


def _quiet():
    import logging
    for name in ("distributed", "tornado"):
        logging.getLogger(name).setLevel(logging.CRITICAL)


def _request_stop():
    from .. import api
    api.STOP.set()
    _quiet()                    # the cancelled tasks' warnings


def _stop(c, futures):
    """After Ctrl-C: cancels the tasks and asks every worker's running sweep to stop at
    the end of its block (``api.STOP``), so the cluster closes at once instead of waiting
    for rows in flight; the cluster's shutdown noise is silenced (one line is printed by
    the caller)."""
    _quiet()
    try:
        c.cancel(list(futures))
        c.run(_request_stop)
    except Exception:           # a worker already gone: nothing left to stop there
        pass
