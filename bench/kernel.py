"""The RK4 kernel part: one RK4 step of the gear model in C (``gear_rk4.c``), numba (as
shipped and the variants of ``variants.py``) and scipy's solve_ivp; the agreement of their
right-hand sides and trajectories; and the thread scaling of the direct bifurcation sweep.

``measure(cfg, exe)`` runs everything (the LLVM diagnostics are in ``llvm.py``) and returns
the results ``report.kernel_part`` writes up; ``failures(res)`` lists the failed checks.
"""

import numba
import numpy as np
from scipy.integrate import solve_ivp

from common import (BOUND, H_MAX, NOISE, OMEGA, OtherLoad, c_call, c_layout, c_run, loadavg,
                    log, normwise, numbers, rotated, solve_rk45, step_of, timed_cpu,
                    timed_wall)
import gearmodel as gm
from gearmodel.model import layout as L
from gearmodel.dynamics import STATUS_NAMES, kernels

import gear_py
import llvm
import variants as V

#: tolerances of the correctness checks
TOL_RHS = 1e-12       # max |C - numba| / (1 + |numba|_inf) of one right-hand side
TOL_PY = 1e-10        # same for the Python RHS: no FMA, so theta = w t + phi (t up to 1e4)
#                       rounds differently from numba's fused multiply-add
TOL_STATE = 1e-9      # normwise relative state difference after n_check steps
TARGET_C = 1.2        # numba within 1.2x of C

def numba_runner(kind, p, h):
    """Returns fn(x, n) -> status, advancing x in place by n steps with one variant."""
    w = np.empty((5, 10))
    if kind == "base":
        adv = kernels(gm.gear_rhs).advance
        return lambda x, n: adv(x, p, 0.0, h, 0, n, NOISE, L.NOISE0, BOUND, w)
    if kind == "rhs_other":
        return lambda x, n: V.advance_other(x, p, 0.0, h, 0, n, NOISE, L.NOISE0, BOUND, w)
    if kind == "global":
        adv = V.make_global_advance(gm.gear_rhs)
    elif kind == "global_numpy_errors":
        adv = V.make_global_advance(gm.gear_rhs, error_model="numpy")
    else:
        raise ValueError(kind)
    return lambda x, n: adv(x, p, 0.0, h, 0, n, NOISE, L.NOISE0, BOUND, w)


LOOP_ERROR_MODEL = V.error_model(V.shipped_uncached.advance)
VARIANTS = [
    ("base", f"numba: gearmodel `kernels(gear_rhs).advance` as shipped (gear_rhs "
             f"error_model='{V.SHIPPED_ERROR_MODEL}', called out of line)"),
    ("rhs_other", f"numba variant: gear_rhs with error_model='{V.OTHER_ERROR_MODEL}' "
                  f"(loop as shipped)"),
    ("global", f"numba variant: gear_rhs IR-inlined into the RK4 loop (its fastmath "
               f"flags lost; loop error_model='{LOOP_ERROR_MODEL}')"),
]
if LOOP_ERROR_MODEL != "numpy":
    VARIANTS.append(("global_numpy_errors",
                     "numba variant: global gear_rhs + error_model='numpy' loop"))


# ---------------------------------------------------------------------------------------
# checks
RHS_CASES = [
    ("paper (friction none, k_w amplitude)", {}),
    ("friction coulomb", dict(friction="coulomb")),
    ("friction smoothed", dict(friction="smoothed")),
    ("coulomb, t_pass = 2.1", dict(friction="coulomb", t_pass=2.1)),
    ("smoothed, t_pass = 3.7", dict(friction="smoothed", t_pass=3.7)),
    ("k_w = 0.32 amplitude", dict(k_w=0.32)),
    ("k_w = 0.248 phase", dict(k_w=0.248, kw_mode="phase")),
    ("literal sign + eccentric", dict(mesh_sign="literal", eccentric="literal")),
]


def check_rhs(exe, m=64, seed=1):
    """Returns rows (case, max C-vs-numba, max Python-vs-numba) over m random points with
    random noise slots."""
    rng = np.random.default_rng(seed)
    rows = []
    for name, changes in RHS_CASES:
        params = gm.GearParams.paper(**changes)
        pts = []
        for _ in range(m):
            p = params.pack(rng.uniform(0.8, 3.0))
            p[L.NOISE0:L.NOISE0 + 10] = rng.normal(0.0, 1e-3, 10)
            p[L.PHI] = rng.uniform(-1.0, 1.0)
            pts.append((p, rng.uniform(0.0, 1e4), rng.uniform(-3.0, 3.0, 10)))
        stdin = numbers([m]) + " " + " ".join(numbers([*p, t, *x]) for p, t, x in pts)
        c_out = [np.array([float(v) for v in ln.split()[1:]])
                 for ln in c_call(exe["C"], "rhs", stdin)]
        dc = dp = 0.0
        for (p, t, x), c in zip(pts, c_out):
            ref = np.empty(10)
            gm.gear_rhs(t, x, p, ref)
            py = np.array(gear_py.gear_rhs_list(t, x.tolist(), p.tolist()))
            scale = 1.0 + np.max(np.abs(ref))
            dc = max(dc, float(np.max(np.abs(c - ref))) / scale)
            dp = max(dp, float(np.max(np.abs(py - ref))) / scale)
        rows.append((name, dc, dp))
    return rows


def check_trajectories(exe, n_check, n_var):
    """exe: dict of C executables. Returns rows (case, steps, C status, numba status, max
    abs diff, normwise rel)."""
    rows = []
    cases = [("paper, omega = 1.5", {}, n_check),
             ("friction coulomb", dict(friction="coulomb"), n_var),
             ("friction smoothed", dict(friction="smoothed"), n_var),
             ("k_w = 0.248 phase", dict(k_w=0.248, kw_mode="phase"), n_var)]
    _, _, h = step_of(OMEGA)
    for name, changes, n in cases:
        p = gm.GearParams.paper(**changes).pack(OMEGA)
        x = gm.PAPER_X0.copy()
        st = numba_runner("base", p.copy(), h)(x, n)
        for key in (["C", "C_inline"] if not changes else ["C"]):
            c = c_run(exe[key], p, gm.PAPER_X0, h, n, 0, 0)
            cst, cx = c["check"]
            d, rel = normwise(cx, x)
            label = name + (" (C built with -DGEAR_INLINE)" if key == "C_inline" else "")
            rows.append((label, n, cst, int(st), d, rel))
    return rows


# ---------------------------------------------------------------------------------------
# timings of one trajectory
def time_numba(fn, n):
    x = gm.PAPER_X0.copy()
    st, cpu, wall = timed_cpu(lambda: fn(x, n))
    return cpu * 1e9 / n, wall * 1e9 / n, int(st), x


def time_kernels(exe, cfg):
    _, _, h = step_of(OMEGA)
    p = gm.GearParams.paper().pack(OMEGA)
    runners = {k: numba_runner(k, p.copy(), h) for k, _ in VARIANTS if k in cfg["variants"]}
    for fn in runners.values():            # warm up: compile
        fn(gm.PAPER_X0.copy(), 10)
    keys = ["C", "C_inline"] + list(runners)
    cpu = {k: [] for k in keys}
    wall = {k: [] for k in keys}
    final = {}
    n = cfg["n_time"]
    load = OtherLoad()
    for r in range(cfg["rounds"]):
        for k in rotated(keys, r):
            if k in exe:
                res = c_run(exe[k], p, gm.PAPER_X0, h, 0, n, 1)
                c, wl, st = res["times"][0]
                x = res["final"]
            else:
                c, wl, st, x = time_numba(runners[k], n)
            if st != 0:
                raise RuntimeError(f"{k}: trajectory diverged (status {st})")
            cpu[k].append(c)
            wall[k].append(wl)
            final[k] = x
        log(f"  round {r + 1}/{cfg['rounds']}: " + ", ".join(
            f"{k} {cpu[k][-1]:.0f}" for k in keys) + " ns/step")
    return cpu, wall, final, h, load.cores()


def time_ivp(cfg):
    T, nper, h = step_of(OMEGA)
    p = gm.GearParams.paper().pack(OMEGA)
    fun = gear_py.make_ivp_rhs(p)
    span = cfg["ivp_periods"] * T
    cpu, wall = [], []
    sol = None
    for _ in range(cfg["ivp_repeats"]):
        sol, c, wl = timed_cpu(lambda: solve_rk45(fun, span))
        cpu.append(c * 1e9 / span * h)
        wall.append(wl * 1e9 / span * h)
    if sol.status != 0:
        raise RuntimeError(f"solve_ivp failed: {sol.message}")
    x = gm.PAPER_X0.copy()
    numba_runner("base", p.copy(), h)(x, cfg["ivp_periods"] * nper)
    ref = solve_ivp(fun, (0.0, span), gm.PAPER_X0.copy(), method="DOP853", rtol=1e-11,
                    atol=1e-13).y[:, -1]
    return dict(cpu=cpu, wall=wall, span=span, nfev=int(sol.nfev), nsteps=sol.t.size - 1,
                diff=normwise(sol.y[:, -1], x), err_ivp=normwise(sol.y[:, -1], ref),
                err_rk4=normwise(x, ref))


# ---------------------------------------------------------------------------------------
# thread scaling of the direct sweep
SWEEP_CONFIGS = [
    # key, threads, label, how
    ("1", 1, "gm.bifurcation as shipped, 1 thread", "shipped"),
    ("2", 2, "gm.bifurcation as shipped, 2 threads", "shipped"),
    ("2s", 2, "variant: prange over strided rows (`bench/variants.py`), 2 threads",
     "strided"),
    ("2p", 2, "variant: strided rows + thread-private state copy, 2 threads",
     "strided_private"),
]


def run_sweep(params, how, omegas, n_transient, n_points):
    """Returns (points, statuses) of one sweep, shipped or a variant of variants.py."""
    if how == "shipped":
        res = gm.bifurcation(params, omegas, n_transient, n_points)
        return res.points, tuple(res.status)
    pts, st = V.sweep_strided(params, omegas, n_transient, n_points,
                              private=how == "strided_private")
    return pts, tuple(STATUS_NAMES[int(v)] for v in st)


def sweep_rounds(params, omegas, configs, cfg):
    """Interleaved rounds of the sweep configurations; returns (runs {key: [(wall s, own
    cores, other cores)]}, reference points, results identical, statuses identical)."""
    n_tr, n_pts = cfg["sweep"]
    runs = {k: [] for k, *_ in configs}
    ref = ref_status = None
    identical = statuses_identical = True
    for r in range(cfg["sweep_rounds"]):
        for key, nt, _, how in configs:
            numba.set_num_threads(nt)
            (pts, status), use = timed_wall(lambda: run_sweep(params, how, omegas, n_tr,
                                                              n_pts))
            runs[key].append(use)
            if ref is None:
                ref, ref_status = pts, status
            else:
                identical &= bool(np.array_equal(ref, pts, equal_nan=True))
                statuses_identical &= status == ref_status
        log(f"  round {r + 1}/{cfg['sweep_rounds']}: " + ", ".join(
            f"{k} {v[-1][0]:.2f} s" for k, v in runs.items() if v))
    return runs, ref, identical, statuses_identical


def time_sweep(cfg):
    params = gm.GearParams.paper()
    if params.perturbed:
        raise RuntimeError("the sweep benchmark expects the unperturbed paper parameters")
    omegas = np.linspace(0.8, 3.0, 400)
    n_tr, n_pts = cfg["sweep"]
    nthreads_max = numba.config.NUMBA_NUM_THREADS
    configs = [c for c in SWEEP_CONFIGS if c[0] in cfg["sweeps"] and c[1] <= nthreads_max]
    numba.set_num_threads(min(2, nthreads_max))
    for how in dict.fromkeys(c[3] for c in configs):    # warm up: compile / load cache
        run_sweep(params, how, omegas[:8], 2, 2)
    runs, ref, identical, statuses_identical = sweep_rounds(params, omegas, configs, cfg)
    numba.set_num_threads(nthreads_max)
    # ideal 2-thread speed-up of prange's static contiguous split (row cost ~ steps/period)
    n = np.ceil(2.0 * np.pi / omegas / H_MAX - 1e-12)
    half = omegas.size // 2
    bound = n.sum() / max(n[:half].sum(), n[half:].sum())

    def ratios(num, den):
        if num not in runs or den not in runs:
            return None
        return [a[0] / b[0] for a, b in zip(runs[num], runs[den])]

    def best_ratio(num, den):
        if num not in runs or den not in runs:
            return None
        return min(a[0] for a in runs[num]) / min(b[0] for b in runs[den])

    return dict(runs=runs, identical=identical, statuses_identical=statuses_identical,
                static_bound=float(bound), sizes=(n_tr, n_pts),
                n_nan=int(np.isnan(ref).any(axis=(1, 2)).sum()),
                layer=numba.threading_layer(), nthreads_max=nthreads_max,
                steps=int(n.sum() * (n_tr + n_pts)),
                scaling={k: (ratios("1", k) if k != "1" else None) for k in runs},
                best={k: (best_ratio("1", k) if k != "1" else None) for k in runs},
                configs=configs)


# ---------------------------------------------------------------------------------------
# the part
def measure(cfg, exe):
    """Runs the kernel part; returns dict(layout_bad, rhs_rows, traj_rows, kern, ivp,
    sweep, diag, load0, load1)."""
    load0 = loadavg()
    layout_bad = c_layout(exe["C"])
    log("checks: right-hand side and final states, C vs numba ...")
    rhs_rows = check_rhs(exe)
    traj_rows = check_trajectories(exe, cfg["n_check"], cfg["n_check_var"])
    log("timing the RK4 kernels ...")
    kern = time_kernels(exe, cfg)
    diag = llvm.kernel_diagnostics()
    log("timing scipy solve_ivp ...")
    ivp = time_ivp(cfg)
    log("timing the parallel sweep (1 vs 2 threads) ...")
    sweep = time_sweep(cfg)
    return dict(layout_bad=layout_bad, rhs_rows=rhs_rows, traj_rows=traj_rows, kern=kern,
                ivp=ivp, sweep=sweep, diag=diag, load0=load0, load1=loadavg())


def failures(res):
    """Returns the failed checks of measure()'s results."""
    out = []
    if res["layout_bad"]:
        out.append("C layout differs from gearmodel.model.layout")
    if max(dc for _, dc, _ in res["rhs_rows"]) > TOL_RHS:
        out.append(f"C right-hand side differs from numba by more than {TOL_RHS}")
    if max(dp for _, _, dp in res["rhs_rows"]) > TOL_PY:
        out.append(f"Python right-hand side differs from numba by more than {TOL_PY}")
    for name, n, cst, nst, d, rel in res["traj_rows"]:
        if cst != 0 or nst != 0 or rel > TOL_STATE:
            out.append(f"C vs numba final state ({name}) after {n} steps: rel diff "
                       f"{rel:.2e} > {TOL_STATE}")
    if not res["sweep"]["identical"] or not res["sweep"]["statuses_identical"]:
        out.append("sweep results depend on the thread count")
    return out
