"""Throughput of the search over the paper's readings (gearmodel.paper.readings):
readings per minute, section 3.1 only and on every searched section, serially (numba's
threads) and on a LocalCluster of single-threaded workers, measured side by side in one run
on a fresh results cache. Not a timed test.

    python bench/search.py            # 16 readings on 3.1, 2 on every section
    python bench/search.py --n 32     # more readings, steadier numbers

It also prints the committed search's own throughput (its package data,
gearmodel/paper/readings/data/search.npz, records its time).
"""

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0], allow_abbrev=False)
    ap.add_argument("--n", type=int, default=16, help="readings judged on section 3.1")
    ap.add_argument("--n-full", type=int, default=2,
                    help="readings judged on every searched section")
    args = ap.parse_args(argv)
    os.environ["GEARMODEL_CACHE"] = tempfile.mkdtemp(prefix="gm-bench-search-")
    from gearmodel.paper import readings
    print(f"cores: {os.cpu_count()}, load average: {os.getloadavg()[0]:.2f}")
    readings.warm()
    rows = readings.design(args.n + args.n_full, 99)[1:]
    # the two kinds of readings, serially (numba threads inside each sweep)
    t = time.perf_counter()
    for r in rows[:args.n_full]:
        readings.score(r)
    full = (time.perf_counter() - t) / args.n_full
    t = time.perf_counter()
    for r in rows[args.n_full:]:
        readings.score(r, ("3.1",))
    s31 = (time.perf_counter() - t) / args.n
    print(f"serial, {os.cpu_count()} numba threads: {60 / s31:.1f} readings/min on 3.1, "
          f"{60 / full:.1f} on every section")
    # the search's own driver: a LocalCluster, one single-threaded worker per core
    t = time.perf_counter()
    res = readings.run(args.n, 0, seed=98, progress=False)
    dt = time.perf_counter() - t
    print(f"LocalCluster, {os.cpu_count()} workers: {len(res.readings)} readings (1 on every "
          f"section) in {dt:.1f} s = {60 * len(res.readings) / dt:.1f} readings/min "
          f"(cluster start and warm-up included)")
    if readings.COMMITTED.exists():
        c = readings.load(readings.COMMITTED)
        m = c.meta
        n_full = int((c.held() >= 0).sum())
        if m["readings_computed"]:
            print(f"committed search: {len(c.readings)} readings ({n_full} on every section) "
                  f"in {m['seconds'] / 60:.1f} min = "
                  f"{60 * len(c.readings) / m['seconds']:.1f} readings/min")


if __name__ == "__main__":
    main()
