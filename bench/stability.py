"""Wall time of the stability study (gearmodel.paper.stability) from an empty results
cache: every variant of the design and the split step's control judged on all claims, on
a LocalCluster of single-threaded workers, then the same run again on the warm cache (what
a rerun under other rules costs). Not a timed test.

    python bench/stability.py              # the whole design (the split step dominates)
    python bench/stability.py --no-split   # without the split step and its control

It also prints the committed study's own time (its package data,
gearmodel/paper/stability/data/stability.npz, records it).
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
    ap.add_argument("--no-split", action="store_true",
                    help="leave out the split step and its control")
    ap.add_argument("--workers", type=int, default=None, help="local workers (one per core)")
    args = ap.parse_args(argv)
    os.environ["GEARMODEL_CACHE"] = tempfile.mkdtemp(prefix="gm-bench-stability-")
    from gearmodel.paper import stability
    from gearmodel.paper.stability import compute, design
    print(f"cores: {os.cpu_count()}, load average: {os.getloadavg()[0]:.2f}")
    variants = design.DESIGN + (design.CONTROL,)
    if args.no_split:
        variants = tuple(v for v in variants if v.every == 1)
    for label in ("empty cache", "warm cache"):
        t = time.perf_counter()
        compute.run(variants, n_workers=args.workers)
        print(f"{label}: {len(variants)} settings in {(time.perf_counter() - t) / 60:.1f} min")
    if stability.COMMITTED.is_file():
        m = stability.load().meta
        print(f"committed study: {len(m['variants'])} settings, {m['computed']} computed, "
              f"in {m['seconds'] / 60:.1f} min")


if __name__ == "__main__":
    main()
