#!/usr/bin/env python
"""Side-by-side benchmark of the gear model's RK4 kernel: numba vs C vs scipy, plus the
thread scaling of the parallel bifurcation sweep, and of the ensemble engine
(gearmodel.model.ensemble: lanes of omegas on tabulated forcing) against the direct sweep and C
SIMD references (bench/gear_ensemble.c). See bench/README.md.

    python bench/run.py                  # full run (~3-5 min), writes bench/RESULTS.md
    python bench/run.py --quick          # short run (< ~1 min), writes nothing
    python bench/run.py --only ensemble  # only the ensemble part (full: rewrites that
                                         # part of RESULTS.md); --only kernel: the RK4
                                         # kernel; --only perturbed: perturbed sweeps

Exit status 1 if a correctness check fails (C/numba layout, right-hand side or final-state
disagreement, thread-count dependence of the sweeps, ensemble vs direct / C, block-fill
dependence of the ensemble); missed speed targets are reported, not fatal.

This file is the driver: the parts are measured by kernel.py and ensemble.py and written
up by report.py (common.py: what they share).
"""

import argparse
import re
import sys
import time

# common first: it sets sys.path and NUMBA_CACHE_DIR before numba is imported
from common import HERE, build_c, environment, log

import ensemble
import kernel
import perturbed
import report

FULL = dict(n_time=2_000_000, rounds=7, n_check=100_000, n_check_var=20_000,
            ivp_periods=100, ivp_repeats=3, sweep=(120, 40), sweep_rounds=6,
            variants=("base", "rhs_other", "global", "global_numpy_errors"),
            sweeps=("1", "2", "2s", "2p"),
            # ensemble part: (n_transient, n_points) of the throughput sweeps, rounds, C
            # scalar steps and scipy periods per round, thread-scaling sweeps and rounds,
            # the `_nrt=True` variant and the IR diagnostics (~30 s of compiling)
            ens_sizes=(15, 6), ens_rounds=7, ens_c_steps=500_000, ens_ivp_periods=30,
            ens_thr_bif=(40, 20), ens_thr_lyap=(10, 20), ens_thr_rounds=5,
            # steps of each scalar C run of the machine's own 2-process scaling
            ens_machine_steps=1_500_000,
            # a map row's diagram and exponents, two calls vs one run: MapSettings' sweep
            # lengths times this scale, rounds
            ens_pair_scale=0.1, ens_pair_rounds=5,
            ens_variant=True,
            # perturbed part: frequencies, n_transient, n_points, rounds
            pert=(160, 200, 16, 3))
# --quick skips the variants that are slow to compile (~10 s each for the IR-inlined loops)
# and the ensemble Lyapunov sweep (its parallel kernel takes ~20-30 s to compile)
QUICK = dict(n_time=200_000, rounds=3, n_check=100_000, n_check_var=20_000,
             ivp_periods=10, ivp_repeats=2, sweep=(15, 5), sweep_rounds=2,
             variants=("base", "rhs_other"), sweeps=("1", "2", "2s", "2p"),
             ens_sizes=(4, 3), ens_rounds=3, ens_c_steps=200_000, ens_ivp_periods=10,
             ens_thr_bif=(15, 10), ens_thr_lyap=None, ens_thr_rounds=2,
             ens_machine_steps=300_000,
             ens_pair_scale=0.02, ens_pair_rounds=2, ens_variant=False, pert=(24, 40, 8, 2))


def run_kernel_part(env, cfg, quick, exe, build_cmd):
    """The RK4 kernel tables and the direct sweep's thread scaling; returns (text,
    failures)."""
    t0 = time.perf_counter()
    res = kernel.measure(cfg, exe)
    text = report.kernel_part(env, cfg, quick, build_cmd, res, time.perf_counter() - t0)
    return text, kernel.failures(res)


def run_ensemble_part(env, cfg, quick, exe):
    """The ensemble tables; returns (text, failures)."""
    res = ensemble.measure(cfg, exe)
    return report.ensemble_part(env, cfg, quick, res), ensemble.failures(res)


def run_perturbed_part(env, cfg, quick):
    """The perturbed sweep's table; returns (text, failures)."""
    res = perturbed.measure(cfg)
    return report.perturbed_part(env, cfg, quick, res), perturbed.failures(res)


PART_MARK = "<!-- part: {} -->"
#: the parts, in the order of RESULTS.md
PARTS = ("kernel", "ensemble", "perturbed")


def write_results(parts):
    """Writes bench/RESULTS.md: every part between its markers; a part not run this time
    is kept from the existing file."""
    path = HERE / "RESULTS.md"
    old = path.read_text() if path.exists() else ""
    texts = {}
    for name in PARTS:
        if name in parts:
            texts[name] = parts[name]
            continue
        m = re.search(re.escape(PART_MARK.format(name)) + r"\n(.*?)\n" +
                      re.escape(PART_MARK.format("end")), old, re.S)
        if m:
            texts[name] = m.group(1)
    body = "\n\n".join(f"{PART_MARK.format(n)}\n{t}\n{PART_MARK.format('end')}"
                        for n, t in texts.items())
    path.write_text("# Benchmark results\n\nLast full run of `python bench/run.py` (see "
                    "README.md for what each row means; a part rerun alone with `--only` "
                    "replaces its own tables, each part states its date).\n\n" + body +
                    "\n")
    return path


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], allow_abbrev=False)
    ap.add_argument("--quick", action="store_true", help="short run (< ~1 min), no RESULTS.md")
    ap.add_argument("--no-write", action="store_true", help="do not write bench/RESULTS.md")
    ap.add_argument("--only", choices=PARTS,
                    help="run only one part: the RK4 kernel tables and the direct sweep's "
                         "thread scaling (kernel), the ensemble engine (ensemble), or "
                         "perturbed sweeps on the lanes against the direct path "
                         "(perturbed)")
    args = ap.parse_args(argv)
    cfg = dict(QUICK if args.quick else FULL, only=args.only)
    t_start = time.perf_counter()
    env = environment()
    log(f"gear RK4 benchmark ({'quick' if args.quick else 'full'}"
        f"{', only ' + args.only if args.only else ''}); {env['nproc']} CPUs, "
        f"{env['machine']}, {env['gcc']}")

    parts, failures = {}, []
    if args.only in (None, "kernel", "ensemble"):
        exe, build_cmd = build_c()
    if args.only in (None, "kernel"):
        parts["kernel"], f = run_kernel_part(env, cfg, args.quick, exe, build_cmd)
        failures += f
    if args.only in (None, "ensemble"):
        parts["ensemble"], f = run_ensemble_part(env, cfg, args.quick, exe)
        failures += f
    if args.only in (None, "perturbed"):
        parts["perturbed"], f = run_perturbed_part(env, cfg, args.quick)
        failures += f
    log("")
    log("\n\n".join(parts.values()), stamp=False)
    elapsed = time.perf_counter() - t_start
    log("")
    log(f"total benchmark time: {elapsed:.0f} s")
    if failures:
        log("CHECKS FAILED: " + "; ".join(failures))
    if not args.quick and not args.no_write:
        log(f"wrote {write_results(parts)}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
