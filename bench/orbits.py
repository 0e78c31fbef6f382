"""Speed of the periodic-orbit tools of the gear model (gearmodel/orbits/), side by side
with the brute-force paths they replace or use; prints the measured times and ratios
(targets: the period-1 branch over omega 1.0-3.1 in <= 30 s on 2 cores, a
200 x 200 basin picture in <= 60 s). Not a timed test: the machine is shared.

    python bench/orbits.py            # everything (~2 min)
    python bench/orbits.py --quick    # a 50 x 50 basin picture instead of 200 x 200

Each timing is the best of ``--repeat`` runs (default 1) after one warm-up call that
compiles (or loads from numba's cache) every kernel involved.
"""

import argparse
import math
import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

import gearmodel as gm  # noqa: E402


def best(f, repeat):
    times = []
    out = None
    for _ in range(repeat):
        t = time.perf_counter()
        out = f()
        times.append(time.perf_counter() - t)
    return min(times), out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0], allow_abbrev=False)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--repeat", type=int, default=1)
    args = ap.parse_args(argv)
    p = gm.GearParams.paper()
    print(f"cores: {os.cpu_count()}, load average: {os.getloadavg()[0]:.2f}")

    # warm-up: compile / load every kernel
    gm.continuation(p, 1.5, 1.52)
    gm.continuation(p, 1.5, 1.52, forcing="exact")
    gm.basins(p, 1.7, (np.linspace(0.5, 1.5, 4), np.linspace(-0.5, 0.5, 2)), n_transient=30)
    gm.bifurcation(p, np.linspace(1.0, 3.1, 8), 10, 2, engine="ensemble")

    rows = []
    t, br = best(lambda: gm.continuation(p, 1.0, 3.1), args.repeat)
    rows.append(("period-1 branch, omega 1.0-3.1 (mesh map, 126 steps/T, split)", t, 30.0))
    print(f"branch: {br.status}, {br.values.size} points, events:")
    for e in br.events:
        extra = f" ({e.surface_name}, {e.extreme})" if e.kind == "grazing" else ""
        print(f"  {e.kind:15s} omega = {e.value:.6f}{extra}  |mu|/T = "
              f"{np.abs(e.multipliers_per_mesh_period[:2]).round(6)}")
    t2, br2 = best(lambda: gm.continuation(p, 1.0, 1.8, forcing="exact"), args.repeat)
    rows.append(("stable part 1.0-1.8 on the exact 30-period map", t2, None))
    print(f"exact 1.0-1.8: {br2.status}, {br2.values.size} points, "
          f"events {[(e.kind, round(e.value, 6)) for e in br2.events]}")
    # the brute-force alternative: a 211-frequency sweep from one initial state
    omegas = np.linspace(1.0, 3.1, 211)
    t3, _ = best(lambda: gm.bifurcation(p, omegas, 600, 60, engine="ensemble"), args.repeat)
    rows.append(("brute force, 211 frequencies x 660 periods (ensemble)", t3, None))

    n = 50 if args.quick else 200
    grid = (np.linspace(0.0, 2.0, n), np.linspace(-1.0, 1.0, n))
    t4, b = best(lambda: gm.basins(p, 1.7, grid, n_transient=240, n_points=60), args.repeat)
    rows.append((f"basins {n} x {n} at omega 1.7, 300 periods (ensemble lanes)", t4,
                 60.0 * (n * n) / 40000))
    print(f"basins: {len(b.attractors)} attractors, periods "
          f"{[a['period'] for a in b.attractors]}, counts "
          f"{[a['count'] for a in b.attractors]}, centroids (delta) "
          f"{[round(a['centroid'][8], 4) for a in b.attractors]}")
    np.savez(ROOT / "bench" / "_build" / "basins.npz", u=b.u, v=b.v, labels=b.labels)
    m = 20
    t5, _ = best(lambda: gm.basins(p, 1.7, (grid[0][:m], grid[1][:m]), n_transient=240,
                                   n_points=60, engine="direct"), args.repeat)
    rows.append((f"basins {m} x {m}, direct rows (scaled to {n} x {n})",
                 t5 * (n * n) / (m * m), None))

    print()
    print(f"{'what':66s} {'time (s)':>9s} {'target':>8s}")
    for what, dt, target in rows:
        tgt = "" if target is None else f"{target:.0f}"
        flag = "" if target is None or dt <= target else "  MISSED"
        print(f"{what:66s} {dt:9.2f} {tgt:>8s}{flag}")
    print(f"ratio basins direct / ensemble: {rows[4][1] / rows[3][1]:.1f}")
    print(f"ratio brute-force sweep / branch: {t3 / t:.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
