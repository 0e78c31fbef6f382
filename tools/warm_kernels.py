"""Compiles the package's numba kernels into numba's disk cache ($NUMBA_CACHE_DIR) before
the tests, in two processes at once.

    python tools/warm_kernels.py            two processes (one on a one-core machine)
    python tools/warm_kernels.py --jobs 1   one after the other

Why: on an empty cache the unit tests' two pytest-xdist workers each compiled every kernel
they met, the same kernels at the same time, and compilation is most of the tests' time
on a fresh clone (half of it the two kernels of the per-lane forcing). Compiled once
here, split in two groups of about equal cost, the workers load them from the disk
cache. Nothing here is a test: each step runs a tiny sweep only for its compilation, and
the results are thrown away.
"""

import argparse
import os
import sys
import time
from multiprocessing import get_context


def _per_lane_forcing():
    # the lanes with the forcing per lane (perturbed and nearest-step sweeps): the
    # section and the exponent kernels, and the noise rows of the perturbed models
    import numpy as np
    import gearmodel as gm
    gm.bifurcation_and_lyapunov(gm.GearParams.paper(sampling="nearest"),
                                np.array([1.5, 2.0]), 2, 2, 1, 2)
    gm.bifurcation(gm.GearParams.paper_perturbed(), np.array([1.5, 2.0]), 2, 2, seed=1)


def _the_rest():
    # the tabulated lanes (section, exponent, both at once), the direct path's sweeps,
    # trajectories, periodic orbits and continuation, the QR spectrum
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
    name = GROUPS[i].__name__.strip("_").replace("_", " ")
    print(f"  compiled: {name:20s} {time.perf_counter() - t:5.0f} s", flush=True)


def main(argv=None):
    """Compiles every group of :data:`GROUPS`, ``--jobs`` processes at once; returns 0, or
    130 after Ctrl-C (the processes are stopped at once: a compilation in LLVM does not
    see the interrupt)."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0], allow_abbrev=False)
    ap.add_argument("--jobs", type=int, default=min(2, os.cpu_count() or 1),
                    help="processes at once (default: 2, or 1 on a one-core machine)")
    args = ap.parse_args(argv)
    if args.jobs < 1:
        ap.error(f"--jobs must be >= 1, got {args.jobs}")
    t = time.perf_counter()
    # a process stopped by Ctrl-C leaves its semaphores to multiprocessing's resource
    # tracker, which warns about them at exit: not news after an interrupt
    os.environ.setdefault("PYTHONWARNINGS", "ignore:resource_tracker:UserWarning")
    # spawned processes: numba's threads are not inherited half-initialised by a fork
    ctx = get_context("spawn")
    todo, running = list(range(len(GROUPS))), []
    try:
        while todo or running:
            while todo and len(running) < args.jobs:
                proc = ctx.Process(target=_run, args=(todo.pop(0),))
                proc.start()
                running.append(proc)
            running[0].join()
            done = [p for p in running if not p.is_alive()]
            for p in done:
                if p.exitcode != 0:
                    raise SystemExit(f"warm_kernels: a compilation failed (exit code "
                                     f"{p.exitcode})")
            running = [p for p in running if p.is_alive()]
    except KeyboardInterrupt:
        for p in running:
            p.terminate()
        for p in running:
            p.join()
        print("warm_kernels: interrupted; the kernels compiled so far are cached",
              file=sys.stderr)
        return 130
    print(f"numba kernels in {os.environ.get('NUMBA_CACHE_DIR', 'numba default cache')}: "
          f"{time.perf_counter() - t:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
