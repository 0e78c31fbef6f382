"""Compiles the package's numba kernels into numba's disk cache ($NUMBA_CACHE_DIR) before
the tests, in two processes at once.

    python tools/warm_kernels.py            two processes (one on a one-core machine)
    python tools/warm_kernels.py --jobs 1   one after the other

Why: on an empty cache the unit tests' two pytest-xdist workers each compiled every kernel
they met, the same kernels at the same time (measured 2026-12-21 on a fresh clone: the
unit tests took 6 min 17 s with an empty cache and 3 min 15 s with a warm one; compiling
every kernel once takes about 190 s in one process, half of it the two kernels of the
per-lane forcing). Compiled once here, split in two groups of about equal cost, the
workers load them from the disk cache. Nothing here is a test: each step runs a tiny
sweep only for its compilation, and the results are thrown away.
"""

import argparse
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from multiprocessing import get_context


def _per_lane_forcing():
    # the lanes with the forcing per lane (perturbed and nearest-step sweeps): the
    # section and the exponent kernels, about 90 s
    import numpy as np
    import gearmodel as gm
    gm.bifurcation_and_lyapunov(gm.GearParams.paper(sampling="nearest"),
                                np.array([1.5, 2.0]), 2, 2, 1, 2)


def _the_rest():
    # the tabulated lanes (section, exponent, both at once), the direct path's sweeps,
    # trajectories, periodic orbits and continuation, the QR spectrum: about 100 s
    import numpy as np
    import gearmodel as gm
    from gearmodel.services import maps
    p = gm.GearParams.paper()
    om = np.array([1.5, 2.0])
    maps.warm()                                     # direct sweeps and the pair kernel
    gm.bifurcation(p, om, 2, 2)
    gm.lyapunov_curve(p, om, 1, 2)
    gm.simulate(p, 1.5, n_periods=2)
    gm.periodic_orbit(p, 1.5, n_transient=2)
    gm.continuation(p, 1.5, 1.51)
    gm.lyapunov_spectrum(p, 1.5, 2, 2)


GROUPS = (_per_lane_forcing, _the_rest)


def _run(i):
    t = time.perf_counter()
    GROUPS[i]()
    return GROUPS[i].__name__.strip("_"), time.perf_counter() - t


def main(argv=None):
    """Compiles every group of :data:`GROUPS`, ``--jobs`` at a time; returns 0."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--jobs", type=int, default=min(2, os.cpu_count() or 1),
                    help="processes at once (default: 2, or 1 on a one-core machine)")
    args = ap.parse_args(argv)
    if args.jobs < 1:
        ap.error(f"--jobs must be >= 1, got {args.jobs}")
    t = time.perf_counter()
    # spawned processes: numba's threads are not inherited half-initialised by a fork
    with ProcessPoolExecutor(args.jobs, mp_context=get_context("spawn")) as pool:
        for name, sec in pool.map(_run, range(len(GROUPS))):
            print(f"  compiled: {name.replace('_', ' '):20s} {sec:5.0f} s")
    print(f"numba kernels in {os.environ.get('NUMBA_CACHE_DIR', 'numba default cache')}: "
          f"{time.perf_counter() - t:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
