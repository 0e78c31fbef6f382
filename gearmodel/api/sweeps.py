"""How a sweep over mesh frequencies runs: its rows (frequencies) block after block, the
stop request (:data:`STOP`) and the progress bar (:func:`progress_bars`) that act between
blocks, and the noise source of each frequency.

Frequencies are independent (each row has its own state, step and noise child), so neither
the split into blocks nor the thread count changes a result.
"""

import contextlib
import contextvars
import os
import threading

import numpy as np

from ..model.perturbation import Perturbation, root_sequence

#: RK4 steps per thread in one block of a direct-path sweep (a fraction of a second of
#: work): the sweeps run their frequencies block after block, so Ctrl-C stops one within
#: about that time and a progress bar moves.
BLOCK_STEPS = 500_000

#: the ensemble engine advances a frequency-step several times faster than the direct
#: path, and each call builds a plan and tables and packs its own frequencies into lane
#: blocks: its blocks hold this many times more steps. Each call ends with part-filled
#: lane blocks and a tail on one thread, so smaller blocks waste CPU; at this factor the
#: waste is negligible.
ENSEMBLE_BLOCK_FACTOR = 32

_PROGRESS = contextvars.ContextVar("gearmodel_progress", default=False)

#: a stop request: set it (e.g. from a SIGINT handler, as the command line does) and a
#: running sweep raises KeyboardInterrupt at the end of its current block. A handler that
#: raises instead can land in a finalizer, where Python ignores the exception.
STOP = threading.Event()
_RUNNING = [0]


def sweeping():
    """Returns True while a sweep runs block by block on worker threads in this process
    (a SIGINT handler then sets :data:`STOP` rather than raising).

    Returns
    -------
    bool
    """
    return _RUNNING[0] > 0


@contextlib.contextmanager
def progress_bars(on=True):
    """Context manager: inside it, :func:`~gearmodel.api.bifurcation` and
    :func:`~gearmodel.api.lyapunov_curve` show a tqdm bar over frequencies (on a terminal
    only; ``TQDM_DISABLE=1`` turns it off).

    Parameters
    ----------
    on : bool
        Show the bars (default True).

    Yields
    ------
    None
    """
    token = _PROGRESS.set(bool(on))
    try:
        yield
    finally:
        _PROGRESS.reset(token)


def bar_disabled(on):
    """Returns tqdm's ``disable`` for a bar that is wanted when ``on``: True when not
    ``on`` or when ``$TQDM_DISABLE`` is set (an explicit ``disable`` overrides tqdm's own
    reading of it), else None (shown on a terminal only).

    Parameters
    ----------
    on : bool
        Whether the caller wants the bar.

    Returns
    -------
    bool or None
    """
    env = os.environ.get("TQDM_DISABLE", "").strip().lower()
    return True if not on or env not in ("", "0", "false", "no") else None


def row_blocks(steps, factor=1, first=1):
    """Returns slices of the rows of a sweep whose rows cost ``steps`` RK4 steps each: a
    first block of ``first`` rows (the cheaper end of the grid when ``first > 1``), then
    consecutive blocks of the others that close once they hold ``factor`` *
    :data:`BLOCK_STEPS` per thread and at least one row per thread.

    Parameters
    ----------
    steps : array_like of float, shape (n,)
        The RK4 steps of each row.
    factor : float, optional
        Multiplies the budget of a block (default 1; :data:`ENSEMBLE_BLOCK_FACTOR` for
        the lanes).
    first : int, optional
        Rows of the first block (default 1; one lane block, ``LANES`` rows, for the
        ensemble).

    Returns
    -------
    list of slice
        The blocks, each row in exactly one; the first block, then the others in order.
    """
    from numba import get_num_threads
    nt = max(1, get_num_threads())
    budget = BLOCK_STEPS * factor * nt
    steps = np.asarray(steps, dtype=np.float64)
    n = len(steps)
    # the first block runs on the calling thread (threads.strided with one item: one row,
    # or one lane block of the ensemble, which computes LANES rows for the price of one),
    # so numba loads or compiles the kernels there, where Ctrl-C can stop it; it runs
    # alone, so a lane block is taken where the steps are fewest (high frequencies)
    first = max(1, min(int(first), n))
    tail = first > 1 and steps[n - first:].sum() < steps[:first].sum()
    lo, hi = (0, n - first) if tail else (first, n)
    out, a, acc = [slice(n - first, n) if tail else slice(0, first)], lo, 0.0
    for j in range(lo, hi):
        acc += steps[j]
        if acc >= budget and j + 1 - a >= nt:
            out.append(slice(a, j + 1))
            a, acc = j + 1, 0.0
    if a < hi:
        out.append(slice(a, hi))
    return out


def run_blocks(steps, desc, run, factor=1, first=1):
    """Calls ``run(block)`` for the blocks of :func:`row_blocks` in order, with a tqdm bar
    over the rows when :func:`progress_bars` is on, and stops between blocks when
    :data:`STOP` is set.

    Parameters
    ----------
    steps : array_like of float, shape (n,)
        The RK4 steps of each row, as for :func:`row_blocks`.
    desc : str
        The bar's label.
    run : callable
        ``run(block)`` computes the rows of one slice.
    factor : float, optional
        As for :func:`row_blocks` (default 1).
    first : int, optional
        As for :func:`row_blocks` (default 1).

    Raises
    ------
    KeyboardInterrupt
        When :data:`STOP` is set, before the next block.
    """
    from tqdm import tqdm
    bar = tqdm(total=len(steps), desc=desc, unit="freq", disable=bar_disabled(_PROGRESS.get()))
    counted = False
    try:
        for k, blk in enumerate(row_blocks(steps, factor, first)):
            if STOP.is_set():
                raise KeyboardInterrupt
            if k == 1:
                # from the second block on the kernels run on worker threads: a SIGINT
                # handler should then only set STOP (the first block, on this thread,
                # loads the kernels, and a KeyboardInterrupt stops that at once)
                _RUNNING[0] += 1
                counted = True
            run(blk)
            bar.update(blk.stop - blk.start)
    finally:
        _RUNNING[0] -= counted
        bar.close()


def _seeds(seed, n):
    root = root_sequence(seed)
    return root, root.spawn(n)


def frequency_noises(p, seed, hs, omegas):
    """Returns the root of a sweep's seeds and, when ``p`` is perturbed, the noise source of
    each frequency: frequency j's Perturbation from child j of ``seed`` with its step
    ``hs[j]`` and its mesh frequency ``omegas[j]`` (every engine draws the same).

    Parameters
    ----------
    p : GearParams
        The model.
    seed : None, int or numpy.random.SeedSequence
        Root of the perturbations (checked by the caller).
    hs : numpy.ndarray, shape (n,)
        The RK4 step of each frequency.
    omegas : numpy.ndarray, shape (n,)
        The mesh frequencies (they fix the hold window of "held" noise).

    Returns
    -------
    root : numpy.random.SeedSequence
        ``SeedSequence(seed)``.
    noises : list of Perturbation, length n, or None
        None when ``p`` is unperturbed.
    """
    if not p.perturbed:
        # no children: spawning them is serial work, for nothing
        return root_sequence(seed), None
    root, kids = _seeds(seed, len(hs))
    return root, [Perturbation(p, h, s, omega=w) for h, s, w in zip(hs, kids, omegas)]


def seed_entropy(root):
    """Returns the seed entropy recorded in a sweep's settings.

    Parameters
    ----------
    root : numpy.random.SeedSequence or None
        The root of the noise drawn, None when no noise was drawn.

    Returns
    -------
    str or None
        ``str(root.entropy)``, or None without noise.
    """
    return None if root is None else str(root.entropy)
