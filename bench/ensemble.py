"""The ensemble part: sweep throughput of the ensemble engine (gearmodel.model.ensemble:
lanes of omegas on tabulated forcing) against the direct sweep, the C SIMD references of
``ensemble_c.py``, the scalar C loop and scipy; agreement and bitwise checks (block fill,
thread count); thread scaling of the ensemble sweeps.

``measure(cfg, exe)`` runs everything (the IR diagnostics are in ``llvm.py``) and returns
the results ``report.ensemble_part`` writes up; ``failures(res)`` lists the failed checks.
"""

import time

import numba
import numpy as np

from common import (BOUND, H_MAX, OMEGA, OtherLoad, c_layout, c_run, loadavg, log, maxdiff,
                    numbers, rotated, solve_rk45, step_of, timed_cpu, timed_wall)
from ensemble_c import ENS_BUILDS, build_ensemble_c, ens_c
import gearmodel as gm
from gearmodel.dynamics import STATUS_NAMES
from gearmodel.model.ensemble import sweeps as gm_ensemble

import gear_py
import llvm
import variants as V

LANES = gm_ensemble.LANES
#: (key, lo, hi, n): the grids of the throughput table
ENS_GRIDS = (("fine", 1.0, 3.1, 2048), ("coarse", 1.0, 3.1, 141))
ENS_CHECK = (20, 8, 64)       # n_transient, n_points, omegas in [1.0, 3.1] of the checks
ENS_LANES_CHECK = (1, 3, 8)   # gearmodel.model.ensemble.section(..., lanes=k)
TARGET_ENS = 8.0              # ensemble sweep per core >= 8x the scalar C loop
TARGET_VS_CSIMD = 1.25        # ensemble / C SIMD with the same tables <= 1.25
TOL_ENS_DIRECT = 1e-9         # max |ensemble - direct| (and libmvec C - direct) of a point
TOL_ENS_C = 1e-10             # max |C tabulated - numba ensemble| (rounding)
QUIET = 0.1                   # other processes' CPU use (cores) of a "quiet" round
#: the numba variants of the ensemble (full run): name -> label
VARIANTS = {"nonrt": "`_nrt=True`", "norestrict": "without the no-aliasing declaration",
            "nohint": "without the code-generation hints"}


def ens_plan(p, omegas, periods):
    """Block plan of gearmodel.model.ensemble: blocks, distinct N, lane fill, real steps and
    computed lane-steps of a sweep of `periods` mesh periods per frequency."""
    plan = gm_ensemble.Plan(p, omegas, H_MAX)
    T = 2.0 * np.pi / omegas
    ns = np.ceil(T / H_MAX - 1e-12).astype(np.int64)
    nb = plan.blocks.shape[0]
    return dict(blocks=nb, n_N=len(set(ns.tolist())), lane_fill=omegas.size / (LANES * nb),
                real=int(ns.sum()) * periods,
                computed=int(plan.block_n.sum()) * LANES * periods)


def grid(key):
    _, lo, hi, n = next(g for g in ENS_GRIDS if g[0] == key)
    return np.linspace(lo, hi, n)


# ---------------------------------------------------------------------------------------
# sweep throughput (1 thread)
def ens_rows(cfg):
    """Rows of the throughput table: (key, grid or None, label)."""
    rows = []
    for g, *_ in ENS_GRIDS:
        rows += [(f"direct_{g}", g, "numba: `gm.bifurcation(engine=\"direct\")` (scalar, "
                                   "per-step forcing), 1 thread"),
                 (f"ens_{g}", g, "numba: `gm.bifurcation(engine=\"ensemble\")` (8 lanes, "
                                 "tabulated forcing), 1 thread")]
        if g == "fine" and cfg["ens_variant"]:
            rows += [(f"ens_nonrt_{g}", g, "numba variant: ensemble block kernel with "
                                           "numba's reference counting (`_nrt=True`, "
                                           "`bench/variants.py`)"),
                     (f"ens_norestrict_{g}", g, "numba variant: ensemble without the "
                                                "no-aliasing declaration (run-time "
                                                "overlap checks; `bench/variants.py`)"),
                     (f"ens_nohint_{g}", g, "numba variant: ensemble without the package's "
                                            "code-generation hints (LLVM's 256-bit "
                                            "preference for this CPU, run-time overlap "
                                            "checks, numpy-aligned buffers; "
                                            "`bench/variants.py`)")]
        rows.append((f"ctab_{g}", g, "C SIMD: `gear_ensemble.c`, " + ENS_BUILDS["tab"][2]))
        if g == "fine":
            rows += [(f"ctab256_{g}", g, "C SIMD: " + ENS_BUILDS["tab256"][2]),
                     (f"ctab_numba_{g}", g, "C SIMD: " + ENS_BUILDS["tab_numba"][2])]
        rows += [(f"cmvec0_{g}", g, "C SIMD: " + ENS_BUILDS["mvec"][2] + ", blocks of "
                                    "equal N (the earlier numba plan)"),
                 (f"cmvec1_{g}", g, "C SIMD: " + ENS_BUILDS["mvec"][2] + ", blocks of 8 "
                                    "consecutive omegas (any N)")]
    rows += [("C", None, "C scalar: `gear_rk4.c` (per-step forcing, omega = 1.5; reference)"),
             ("ivp", None, "scipy solve_ivp RK45 (rtol 1e-6, atol 1e-9), plain-Python RHS, "
                           "omega = 1.5 (per step-span)")]
    return rows


#: row-key prefix of a C build -> (build key, grouping); longest prefixes first
C_ROW_BUILDS = (("ctab_numba_", ("tab_numba", 0)), ("ctab256_", ("tab256", 0)),
                ("ctab_", ("tab", 0)), ("cmvec0_", ("mvec", 0)), ("cmvec1_", ("mvec", 1)))


def c_build_of(key):
    """Returns (build key, grouping) of a C row of the throughput table, else None."""
    return next((b for prefix, b in C_ROW_BUILDS if key.startswith(prefix)), None)


class Throughput:
    """One timed run of a row of the throughput table: ``run(key, grid)`` returns (CPU ns,
    wall ns, real steps, computed lane-steps); the C builds' own block plans are collected
    in ``c_plans[(build key, grouping, grid)]``."""

    def __init__(self, cexe, ens_exe, variants, cfg):
        self.cexe, self.ens_exe, self.variants, self.cfg = cexe, ens_exe, variants, cfg
        self.params = gm.GearParams.paper()
        self.n_tr, self.n_pts = cfg["ens_sizes"]
        self.periods = self.n_tr + self.n_pts - 1
        self.grids = {g: grid(g) for g, *_ in ENS_GRIDS}
        self.plans = {g: ens_plan(self.params, om, self.periods)
                      for g, om in self.grids.items()}
        T15, _, self.h15 = step_of(OMEGA)
        self.p15 = self.params.pack(OMEGA)
        self.ivp_fun = gear_py.make_ivp_rhs(self.p15)
        self.span = cfg["ens_ivp_periods"] * T15
        self.c_plans = {}

    def variant_of(self, key):
        """Returns the numba variant a row key ``ens_<name>_<grid>`` times, else None."""
        name = next((n for n in VARIANTS if key.startswith(f"ens_{n}_")), None)
        return None if name is None else self.variants[name]

    def sweep(self, fn, g, scalar=False):
        _, cpu, wall = timed_cpu(fn)
        real = self.plans[g]["real"]
        return cpu * 1e9, wall * 1e9, real, real if scalar else self.plans[g]["computed"]

    def c_sweep(self, key, engine, grouping, g):
        res = ens_c(self.ens_exe[key]["exe"], engine, grouping, self.params, self.grids[g],
                    self.n_tr, self.n_pts)
        self.c_plans[(key, grouping, g)] = res["plan"]
        cpu, wall = res["times"][0]
        return cpu, wall, res["plan"][2], res["plan"][1]

    def bifurcation(self, g, engine):
        return lambda: gm.bifurcation(self.params, self.grids[g], self.n_tr, self.n_pts,
                                      h_max=H_MAX, engine=engine)

    def run(self, key, g):
        if key.startswith("direct_"):
            return self.sweep(self.bifurcation(g, "direct"), g, scalar=True)
        if key.startswith("plan_"):             # the ensemble's plan and forcing tables
            return self.sweep(lambda: gm_ensemble.Plan(self.params, self.grids[g], H_MAX), g)
        variant = self.variant_of(key)
        if variant is not None:
            return self.sweep(lambda: variant.section(
                self.params, self.grids[g], self.n_tr, self.n_pts, H_MAX, gm.PAPER_X0,
                BOUND), g)
        if key.startswith("ens_"):
            return self.sweep(self.bifurcation(g, "ensemble"), g)
        build = c_build_of(key)
        if build is not None:
            return self.c_sweep(build[0], int(build[0] == "mvec"), build[1], g)
        if key == "C":
            res = c_run(self.cexe["C"], self.p15, gm.PAPER_X0, self.h15, 0,
                        self.cfg["ens_c_steps"], 1)
            c, wl, st = res["times"][0]
            if st != 0:
                raise RuntimeError("C scalar run diverged")
            return c, wl, 1, 1
        if key == "ivp":
            sol, c, wl = timed_cpu(lambda: solve_rk45(self.ivp_fun, self.span))
            if sol.status != 0:
                raise RuntimeError(f"solve_ivp failed: {sol.message}")
            return c * 1e9 / self.span * self.h15, wl * 1e9 / self.span * self.h15, 1, 1
        raise ValueError(key)

    def warm_up(self, rows):
        """Compiles the numba rows (or loads their caches) on 8 omegas."""
        for key, g, _ in rows:
            if g is not None and not key.startswith("c"):
                small = self.grids[g][:8]
                if key.startswith("direct_"):
                    gm.bifurcation(self.params, small, 1, 1, h_max=H_MAX, engine="direct")
                elif self.variant_of(key) is not None:
                    self.variant_of(key).section(self.params, small, 1, 1, H_MAX,
                                                 gm.PAPER_X0, BOUND)
                else:
                    gm.bifurcation(self.params, small, 1, 1, h_max=H_MAX, engine="ensemble")


def throughput_rounds(tp, rows, cfg):
    """Interleaved rounds of the rows and of the plans alone; returns (cpu, wall, lane)
    {key: [ns per real step, wall ns per real step, ns per computed lane-step]}, other
    processes' CPU use."""
    keys = [k for k, _, _ in rows] + [f"plan_{g}" for g, *_ in ENS_GRIDS]
    grid_of = {k: g for k, g, _ in rows}
    grid_of.update({f"plan_{g}": g for g, *_ in ENS_GRIDS})
    cpu = {k: [] for k in keys}
    wall = {k: [] for k in keys}
    lane = {k: [] for k in keys}
    load = OtherLoad()
    for r in range(cfg["ens_rounds"]):
        for k in rotated(keys, r):
            c, wl, real, computed = tp.run(k, grid_of[k])
            cpu[k].append(c / real)
            wall[k].append(wl / real)
            lane[k].append(c / computed)
        log(f"  round {r + 1}/{cfg['ens_rounds']}: " + ", ".join(
            f"{k} {cpu[k][-1]:.0f}" for k in keys) + " ns/step/omega")
    return cpu, wall, lane, load.cores()


def time_ensemble(cexe, ens_exe, variants, cfg):
    """Interleaved rounds of every row of ens_rows(cfg); returns dict(rows, cpu, wall,
    lane, plans, other, fill, c_plans)."""
    tp = Throughput(cexe, ens_exe, variants, cfg)
    rows = ens_rows(cfg)
    nthreads_max = numba.config.NUMBA_NUM_THREADS
    numba.set_num_threads(1)
    try:
        tp.warm_up(rows)
        cpu, wall, lane, other = throughput_rounds(tp, rows, cfg)
    finally:
        numba.set_num_threads(nthreads_max)
    return dict(rows=rows, cpu=cpu, wall=wall, lane=lane, plans=tp.plans, other=other,
                c_plans=tp.c_plans, sizes=(tp.n_tr, tp.n_pts), periods=tp.periods,
                ivp_span=tp.span, h15=tp.h15)


# ---------------------------------------------------------------------------------------
# agreement and bitwise checks
def agreement_rows(ens_exe, variants, params, om, ens, direct):
    """Returns [(label, max abs diff, bitwise, statuses equal, tol)]: numba ensemble vs
    direct, each C build vs numba, the numba variants vs the shipped ensemble."""
    n_tr, n_pts, _ = ENS_CHECK
    codes = {v: k for k, v in STATUS_NAMES.items()}
    st_ens = np.array([codes[s] for s in ens.status])
    st_dir = np.array([codes[s] for s in direct.status])
    rows = []

    def row(label, a, b, sa, sb, tol):
        d, same_nan = maxdiff(a, b)
        rows.append((label, d, bool(np.array_equal(a, b, equal_nan=True)),
                     bool(np.array_equal(sa, sb)) and same_nan, tol))

    row("numba ensemble vs numba direct", ens.points, direct.points, st_ens, st_dir,
        TOL_ENS_DIRECT)
    for key in ("tab", "tab256", "tab_numba"):
        c = ens_c(ens_exe[key]["exe"], 0, 0, params, om, n_tr, n_pts, 0, points=True)
        row(f"C SIMD {ENS_BUILDS[key][2]} vs numba ensemble", c["points"], ens.points,
            c["status"], st_ens, TOL_ENS_C)
    for grouping, what in ((0, "blocks of equal N"), (1, "consecutive blocks")):
        c = ens_c(ens_exe["mvec"]["exe"], 1, grouping, params, om, n_tr, n_pts, 0,
                  points=True)
        row(f"C SIMD libmvec, per-step forcing ({what}) vs numba direct", c["points"],
            direct.points, c["status"], st_dir, TOL_ENS_DIRECT)
    for name, v in variants.items():
        pts, st, _ = v.section(params, om, n_tr, n_pts, H_MAX, gm.PAPER_X0, BOUND)
        row(f"numba variant {VARIANTS[name]} vs numba ensemble (shipped)", pts, ens.points,
            st, st_ens, 0.0)
    return rows


def same_result(a, b):
    """(values, statuses) a and b bitwise equal (NaN equal to NaN)."""
    return bool(np.array_equal(a[0], b[0], equal_nan=True)) and \
        bool(np.array_equal(a[1], b[1]))


def fill_and_threads(params, om, lyap):
    """`ensemble.section(..., lanes=k)` (and `max_lyapunov`, if lyap) for k in
    ENS_LANES_CHECK on 1 and 2 threads; returns (all bitwise equal, runs, reference
    points, reference exponents); leaves the last thread count set."""
    n_tr, n_pts, _ = ENS_CHECK
    ref = ref_l = None
    ok = True
    runs = 0
    for nt in sorted({1, min(2, numba.config.NUMBA_NUM_THREADS)}):
        numba.set_num_threads(nt)
        for k in ENS_LANES_CHECK:
            pts, st, _ = gm_ensemble.section(params, om, n_tr, n_pts, H_MAX, gm.PAPER_X0,
                                             BOUND, lanes=k)
            runs += 1
            if ref is None:
                ref = (pts, st)
            else:
                ok &= same_result((pts, st), ref)
            if lyap:
                res = gm_ensemble.max_lyapunov(params, om, n_tr, n_pts, H_MAX, gm.PAPER_X0,
                                               1e-8, BOUND, lanes=k)
                if ref_l is None:
                    ref_l = res
                else:
                    ok &= same_result(res, ref_l)
    return ok, runs, ref[0], None if ref_l is None else ref_l[0]


def check_ensemble(ens_exe, variants, cfg):
    """Agreement runs (ENS_CHECK) and the bitwise checks over lanes and threads; returns
    dict(rows=[(label, max abs diff, bitwise, statuses equal, tol)], lanes=..., lyap=...)."""
    params = gm.GearParams.paper()
    n_tr, n_pts, n = ENS_CHECK
    om = np.linspace(1.0, 3.1, n)
    nthreads_max = numba.config.NUMBA_NUM_THREADS
    numba.set_num_threads(min(2, nthreads_max))
    ens = gm.bifurcation(params, om, n_tr, n_pts, h_max=H_MAX, engine="ensemble")
    direct = gm.bifurcation(params, om, n_tr, n_pts, h_max=H_MAX, engine="direct")
    rows = agreement_rows(ens_exe, variants, params, om, ens, direct)
    # bitwise independence of the block fill and of the thread count
    lyap = cfg["ens_thr_lyap"] is not None
    lanes_ok, runs, ref, ref_l = fill_and_threads(params, om, lyap)
    lanes_ok &= bool(np.array_equal(ref, ens.points, equal_nan=True))
    lyap_row = None
    if lyap:
        dl = gm.lyapunov_curve(params, om, n_tr, n_pts, h_max=H_MAX, engine="direct").lam
        el = gm.lyapunov_curve(params, om, n_tr, n_pts, h_max=H_MAX, engine="ensemble").lam
        lanes_ok &= bool(np.array_equal(el, ref_l, equal_nan=True))
        lyap_row = (maxdiff(el, dl)[0], float(np.nanmax(np.abs(dl))))
    numba.set_num_threads(nthreads_max)
    return dict(rows=rows, lanes_ok=lanes_ok, lanes_runs=runs, lyap=lyap_row,
                nan=int(np.isnan(ens.points).any(axis=(1, 2)).sum()))


# ---------------------------------------------------------------------------------------
# thread scaling
def thread_sweeps(cfg, params, om):
    """Returns [(key, label, fn)] of the sweeps whose thread scaling is measured."""
    kinds = [("bif", f"`gm.bifurcation(..., {cfg['ens_thr_bif'][0]}, "
                     f"{cfg['ens_thr_bif'][1]}, engine=\"ensemble\")`",
              lambda: gm.bifurcation(params, om, *cfg["ens_thr_bif"], h_max=H_MAX,
                                     engine="ensemble"))]
    if cfg["ens_thr_lyap"] is not None:
        kinds.append(("lyap", f"`gm.lyapunov_curve(..., {cfg['ens_thr_lyap'][0]}, "
                              f"{cfg['ens_thr_lyap'][1]}, engine=\"ensemble\")`",
                      lambda: gm.lyapunov_curve(params, om, *cfg["ens_thr_lyap"], h_max=H_MAX,
                                                engine="ensemble")))
    return kinds


class KernelClock:
    """Wall time spent inside the threaded block kernels of the lanes while active: wraps
    ``strided`` in gearmodel.model.ensemble.sweeps (``with KernelClock() as k: ...``, then
    ``k.threaded``). A call over one block runs on the calling thread: it is serial work
    and not counted. The rest of a sweep's wall time (validation, the plan and forcing
    tables, the lone first row of the API's first block, result objects) is its serial
    part."""

    def __init__(self):
        self.threaded = 0.0

    def __enter__(self):
        self._orig = gm_ensemble.strided

        def timed(kernel, n, *args, **kw):
            t0 = time.perf_counter()
            try:
                return self._orig(kernel, n, *args, **kw)
            finally:
                if n > 1:
                    self.threaded += time.perf_counter() - t0

        gm_ensemble.strided = timed
        return self

    def __exit__(self, *exc):
        gm_ensemble.strided = self._orig


def machine_pair(exe, steps):
    """Returns (wall s of one scalar C run alone, wall s of two at once): the machine's
    own scaling to two cores for two independent processes (no shared data, no threads),
    2 alone / two, the reference for a 2-thread speed-up measured in the same round."""
    import subprocess
    _, _, h = step_of(OMEGA)
    inp = numbers([0, steps, 1, 0.0, h, BOUND, *gm.GearParams.paper().pack(OMEGA),
                   *gm.PAPER_X0])

    def start():
        pr = subprocess.Popen([str(exe), "run"], stdin=subprocess.PIPE,
                              stdout=subprocess.DEVNULL, text=True)
        pr.stdin.write(inp)
        pr.stdin.close()
        return pr

    t0 = time.perf_counter()
    start().wait()
    alone = time.perf_counter() - t0
    t0 = time.perf_counter()
    for pr in [start(), start()]:
        pr.wait()
    return alone, time.perf_counter() - t0


def time_ens_threads(cfg, exe=None):
    """1 vs 2 threads of the ensemble sweeps on the fine grid (wall time), and with the
    scalar C program ``exe`` the machine's own 2-process scaling in the same rounds
    (:func:`machine_pair`); returns dict."""
    params = gm.GearParams.paper()
    om = grid("fine")
    nthreads_max = numba.config.NUMBA_NUM_THREADS
    kinds = thread_sweeps(cfg, params, om)
    threads = sorted({1, min(2, nthreads_max)})
    runs = {(k, nt): [] for k, _, _ in kinds for nt in threads}
    ref = {}
    identical = True
    for k, _, fn in kinds:                    # warm up (compile) on a small grid
        numba.set_num_threads(threads[-1])
        if k == "bif":
            gm.bifurcation(params, om[:8], 1, 1, h_max=H_MAX, engine="ensemble")
        else:
            gm.lyapunov_curve(params, om[:8], 1, 1, h_max=H_MAX, engine="ensemble")
    load0 = loadavg()
    machine = []
    for r in range(cfg["ens_thr_rounds"]):
        for k, _, fn in kinds:
            for nt in threads:
                numba.set_num_threads(nt)
                with KernelClock() as clock:
                    res, use = timed_wall(fn)
                # (wall, own CPU, others' CPU, wall inside the threaded kernels)
                runs[(k, nt)].append(use + (clock.threaded,))
                val = (res.points if k == "bif" else res.lam, tuple(res.status))
                if k not in ref:
                    ref[k] = val
                else:
                    identical &= bool(np.array_equal(val[0], ref[k][0], equal_nan=True)) \
                        and val[1] == ref[k][1]
        if exe is not None and max(threads) > 1:
            machine.append(machine_pair(exe, cfg["ens_machine_steps"]))
        log(f"  round {r + 1}/{cfg['ens_thr_rounds']}: " + ", ".join(
            f"{k}/{nt} {v[-1][0]:.2f} s" for (k, nt), v in runs.items())
            + (f", machine {2 * machine[-1][0] / machine[-1][1]:.2f}x" if machine else ""))
    numba.set_num_threads(nthreads_max)
    return dict(kinds=[(k, label) for k, label, _ in kinds], runs=runs, threads=threads,
                identical=identical, load=(load0, loadavg()), machine=machine)


def time_pair(cfg):
    """A chapter-9 map row's diagram and exponent curve (the fine grid's frequencies,
    MapSettings' sweep lengths scaled by ``cfg["ens_pair_scale"]``) as two calls
    (:func:`gearmodel.bifurcation`, :func:`gearmodel.lyapunov_curve`) and as one run of the
    lanes (:func:`gearmodel.bifurcation_and_lyapunov`), alternating, 1 thread (CPU time);
    returns dict(sizes, two, one, identical)."""
    from gearmodel.services.maps import MapSettings
    params = gm.GearParams.paper()
    om = grid("fine")
    s, k = MapSettings(), cfg["ens_pair_scale"]
    sizes = (max(1, int(s.n_transient * k)), s.n_points, max(1, int(s.lyap_transient * k)),
             max(1, int(s.lyap_periods * k)))
    numba.set_num_threads(1)
    try:
        # compile (or load) all three kernels before timing
        gm.bifurcation_and_lyapunov(params, om[:8], 1, 1, 1, 1, h_max=H_MAX)
        gm.bifurcation(params, om[:8], 1, 1, h_max=H_MAX)
        gm.lyapunov_curve(params, om[:8], 1, 1, h_max=H_MAX)
        two, one, identical = [], [], True
        for _ in range(cfg["ens_pair_rounds"]):
            (b, c), t2, _ = timed_cpu(lambda: (
                gm.bifurcation(params, om, sizes[0], sizes[1], h_max=H_MAX),
                gm.lyapunov_curve(params, om, sizes[2], sizes[3], h_max=H_MAX)))
            (b1, c1), t1, _ = timed_cpu(lambda: gm.bifurcation_and_lyapunov(
                params, om, *sizes, h_max=H_MAX))
            two.append(t2)
            one.append(t1)
            identical &= bool(np.array_equal(b.points, b1.points, equal_nan=True)
                              and np.array_equal(c.lam, c1.lam, equal_nan=True)
                              and b.status == b1.status and c.status == c1.status)
            log(f"  pair: two calls {t2:.2f} s, one run {t1:.2f} s")
    finally:
        numba.set_num_threads(numba.config.NUMBA_NUM_THREADS)
    return dict(sizes=sizes, n=om.size, two=two, one=one, identical=identical)


# ---------------------------------------------------------------------------------------
#: (label, frequencies in [1.0, 3.1], mesh periods per frequency) of the partition table
PARTITION_CASES = (("a map row of the book (diagram and exponent, 1048 + 48, 50 + 1100)",
                    281, 2250),
                   ("the fine grid, 2048 frequencies, 1048 + 48 periods", 2048, 1096))


def partition_work(threads=2):
    """Counts, without timing, what the API's split of a sweep into blocks costs: for each
    case of PARTITION_CASES and each split (the earlier one: factor 8 and a lone first
    row; the shipped one; one call), the lane-steps computed (every lane of every lane
    block of every call, in units of 1e6) and the wall time on ``threads`` ideal cores
    in the same units (a call over one lane block runs alone; a call over more is as
    long as its busiest thread's strided share). Returns [(label, [(split, lane-steps,
    wall)])]."""
    from gearmodel import api
    p = gm.GearParams.paper()
    saved = numba.get_num_threads()
    numba.set_num_threads(threads)
    try:
        out = []
        for label, n, periods in PARTITION_CASES:
            om = np.linspace(1.0, 3.1, n)
            steps = periods * api._steps(p, om, H_MAX)[1]
            rows = []
            for split, blocks in (
                    ("factor 8, one row first (before)", api._blocks(steps, 8, 1)),
                    (f"factor {api.ENSEMBLE_BLOCK_FACTOR}, one lane block of the cheap end first (shipped)",
                     api._blocks(steps, api.ENSEMBLE_BLOCK_FACTOR, LANES)),
                    ("one call", [slice(0, n)])):
                work = wall = 0.0
                for b in blocks:
                    cost = gm_ensemble.Plan(p, om[b], H_MAX).block_n * float(periods)
                    work += cost.sum()
                    wall += cost.sum() if cost.size == 1 else max(
                        cost[c::threads].sum() for c in range(threads))
                rows.append((split, LANES * work / 1e6, LANES * wall / 1e6))
            out.append((label, rows))
        return out
    finally:
        numba.set_num_threads(saved)


# the part
def measure(cfg, exe):
    """Runs the ensemble part; returns dict(ens_exe, layout_bad, tp, chk, thr, pair, diag,
    load0, load1, elapsed)."""
    t0 = time.perf_counter()
    load0 = loadavg()
    log("ensemble: building bench/gear_ensemble.c ...")
    ens_exe = build_ensemble_c()
    layout_bad = c_layout(ens_exe["tab"]["exe"])
    variants = (dict(nonrt=V.EnsembleVariant(_nrt=True),
                     norestrict=V.EnsembleVariant(restrict=False),
                     nohint=V.EnsembleVariant(hints=False))
                if cfg["ens_variant"] else {})
    log("ensemble: agreement and bitwise checks ...")
    chk = check_ensemble(ens_exe, variants, cfg)
    log("ensemble: timing the sweeps (1 thread, interleaved rounds) ...")
    tp = time_ensemble(exe, ens_exe, variants, cfg)
    log("ensemble: thread scaling (1 vs 2 threads) ...")
    thr = time_ens_threads(cfg, exe["C"])
    log("ensemble: a diagram and its exponents, two calls vs one run ...")
    pair = time_pair(cfg)
    part = partition_work()
    diag = None
    if cfg["ens_variant"]:
        log("ensemble: IR diagnostics of the block kernel ...")
        diag = llvm.ensemble_diagnostics(variants["nonrt"])
    return dict(ens_exe=ens_exe, layout_bad=layout_bad, tp=tp, chk=chk, thr=thr, pair=pair,
                part=part, diag=diag, load0=load0, load1=loadavg(), elapsed=time.perf_counter() - t0)


def failures(res):
    """Returns the failed checks of measure()'s results."""
    out = []
    if res["layout_bad"]:
        out.append("gear_ensemble.c layout differs from gearmodel.model.layout")
    for label, d, bw, st, tol in res["chk"]["rows"]:
        if not st or (d > tol if tol > 0 else not bw):
            out.append(f"{label}: max diff {d:.2e} (tolerance {tol:g}), statuses "
                       f"equal {st}")
    if not res["chk"]["lanes_ok"]:
        out.append("ensemble results depend on the block fill (lanes) or threads")
    if not res["thr"]["identical"]:
        out.append("ensemble sweep results depend on the thread count")
    if not res["pair"]["identical"]:
        out.append("gm.bifurcation_and_lyapunov differs from the two calls")
    for g, *_ in ENS_GRIDS:
        pl = res["tp"]["plans"][g]
        # the C equal-N grouping packs blocks differently from the numba plan (blocks of
        # mixed N); both must take the same real steps
        for (key, grouping, gg), cp in res["tp"]["c_plans"].items():
            if gg == g and cp[2] != pl["real"]:
                out.append(f"C block plan ({key}, {g} grid) takes other steps than "
                           f"gearmodel.model.ensemble.Plan: {cp[2]} vs {pl['real']}")
    return out
