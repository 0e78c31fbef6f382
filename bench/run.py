#!/usr/bin/env python
"""Side-by-side benchmark of the gear model's RK4 kernel: numba vs C vs scipy, plus the
thread scaling of the parallel bifurcation sweep, and of the ensemble engine
(gearmodel.model.ensemble: lanes of omegas on tabulated forcing) against the direct sweep and C
SIMD references (bench/gear_ensemble.c). See bench/README.md.

    python bench/run.py                  # full run (~3-5 min), writes bench/RESULTS.md
    python bench/run.py --quick          # short run (< ~1 min), writes nothing
    python bench/run.py --only ensemble  # only the ensemble part (full: rewrites that
                                         # part of RESULTS.md); --only kernel: the rest

Exit status 1 if a correctness check fails (C/numba layout, right-hand side or final-state
disagreement, thread-count dependence of the sweeps, ensemble vs direct / C, block-fill
dependence of the ensemble); missed speed targets are reported, not fatal.
"""

import argparse
import datetime
import math
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import time
from collections import Counter
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
BUILD = HERE / "_build"
for _p in (str(ROOT), str(HERE)):
    if _p not in sys.path:
        sys.path.insert(0, _p)
# numba's on-disk cache for everything this process compiles (gearmodel's kernels and the
# bench variants) goes to bench/_build/numba_cache, so the benchmark writes nothing outside
# bench/; must be set before numba is imported
os.environ.setdefault("NUMBA_CACHE_DIR", str(BUILD / "numba_cache"))

import numba  # noqa: E402
import numpy as np  # noqa: E402
import scipy  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402

import gearmodel as gm  # noqa: E402
from gearmodel.model import ensemble  # noqa: E402
from gearmodel.model import layout as L  # noqa: E402
from gearmodel.dynamics import STATUS_NAMES, kernels  # noqa: E402

import gear_py  # noqa: E402
import variants as V  # noqa: E402

OMEGA = 1.5           # mesh frequency of the single-trajectory benchmark
H_MAX = 0.05
BOUND = 1e6
C_SRC = HERE / "gear_rk4.c"
TIMER = "time.process_time (CPU time of the process; C: CLOCK_PROCESS_CPUTIME_ID)"

FULL = dict(n_time=2_000_000, rounds=7, n_check=100_000, n_check_var=20_000,
            ivp_periods=100, ivp_repeats=3, sweep=(120, 40), sweep_rounds=6,
            variants=("base", "rhs_other", "global", "global_numpy_errors"),
            sweeps=("1", "2", "2s", "2p"),
            # ensemble part: (n_transient, n_points) of the throughput sweeps, rounds, C
            # scalar steps and scipy periods per round, thread-scaling sweeps and rounds,
            # the `_nrt=True` variant and the IR diagnostics (~30 s of compiling)
            ens_sizes=(15, 6), ens_rounds=7, ens_c_steps=500_000, ens_ivp_periods=30,
            ens_thr_bif=(40, 20), ens_thr_lyap=(10, 20), ens_thr_rounds=5,
            ens_variant=True)
# --quick skips the variants that are slow to compile (~10 s each for the IR-inlined loops)
# and the ensemble Lyapunov sweep (its parallel kernel takes ~20-30 s to compile)
QUICK = dict(n_time=200_000, rounds=3, n_check=100_000, n_check_var=20_000,
             ivp_periods=10, ivp_repeats=2, sweep=(15, 5), sweep_rounds=2,
             variants=("base", "rhs_other"), sweeps=("1", "2", "2s", "2p"),
             ens_sizes=(4, 3), ens_rounds=3, ens_c_steps=200_000, ens_ivp_periods=10,
             ens_thr_bif=(15, 10), ens_thr_lyap=None, ens_thr_rounds=2,
             ens_variant=False)
LANES = ensemble.LANES

#: tolerances of the correctness checks
TOL_RHS = 1e-12       # max |C - numba| / (1 + |numba|_inf) of one right-hand side
TOL_PY = 1e-10        # same for the Python RHS: no FMA, so theta = w t + phi (t up to 1e4)
#                       rounds differently from numba's fused multiply-add
TOL_STATE = 1e-9      # normwise relative state difference after n_check steps
TARGET_C = 1.2        # numba within 1.2x of C
TARGET_THREADS = 1.8  # speed-up on 2 threads


_T0 = time.perf_counter()


def log(msg="", stamp=True):
    if stamp and msg:
        msg = f"[{time.perf_counter() - _T0:5.1f} s] {msg}"
    print(msg, flush=True)


# ---------------------------------------------------------------------------------------
# environment
def sh(cmd):
    try:
        return subprocess.run(cmd, capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "n/a"


def environment():
    gcc = shutil.which("gcc")
    return dict(
        date=datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
        nproc=sh(["nproc"]),
        machine=sh(["uname", "-m"]),
        cpu=next((ln.split(":", 1)[1].strip() for ln in
                  open("/proc/cpuinfo").read().splitlines() if ln.startswith("model name")),
                 platform.processor() or "n/a") if os.path.exists("/proc/cpuinfo") else "n/a",
        gcc=sh([gcc, "--version"]).splitlines()[0] if gcc else "gcc not found",
        python=platform.python_version(), numpy=np.__version__, numba=numba.__version__,
        scipy=scipy.__version__, llvm_cpu=numba.core.config.CPU_NAME or "host",
    )


def loadavg():
    try:
        return "%.2f %.2f %.2f" % os.getloadavg()
    except OSError:
        return "n/a"


def machine_busy():
    """Returns the machine-wide busy CPU seconds so far (all processes, from /proc/stat),
    or NaN where /proc/stat is not available."""
    try:
        with open("/proc/stat") as f:
            v = [int(x) for x in f.readline().split()[1:]]
    except (OSError, ValueError):
        return float("nan")
    idle = v[3] + (v[4] if len(v) > 4 else 0)           # idle + iowait
    busy = sum(v[:8]) - idle                            # user..steal, guest is in user
    return busy / os.sysconf("SC_CLK_TCK")


# ---------------------------------------------------------------------------------------
# the C program
def build_c():
    """Returns ({"C": exe, "C_inline": exe}, build command) built into bench/_build/."""
    gcc = shutil.which("gcc")
    if gcc is None:
        sys.exit("gcc not found: the C reference needs gcc")
    BUILD.mkdir(exist_ok=True)
    exes = {}
    for key, extra in (("C", []), ("C_inline", ["-DGEAR_INLINE"])):
        exe = BUILD / ("gear_rk4" + ("_inline" if extra else ""))
        cmd = [gcc, "-O3", "-march=native", *extra, "-Wall", "-o", str(exe), str(C_SRC),
               "-lm"]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"C build failed:\n{' '.join(cmd)}\n{r.stderr}")
        exes[key] = exe
    return exes, "gcc -O3 -march=native [-DGEAR_INLINE] -o gear_rk4 gear_rk4.c -lm"


def numbers(values):
    return " ".join(repr(float(v)) for v in values)


def c_call(exe, mode, stdin=""):
    r = subprocess.run([str(exe), mode], input=stdin, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"gear_rk4 {mode} failed: {r.stderr}")
    return r.stdout.splitlines()


def c_layout(exe):
    """Returns a list of mismatches between the C layout and gearmodel.model.layout."""
    bad = []
    for ln in c_call(exe, "layout"):
        name, idx = ln.split()
        py = getattr(L, name, None)
        if py != int(idx):
            bad.append(f"{name}: C {idx}, gearmodel.model.layout {py}")
    return bad


def c_run(exe, p, x0, h, n_check, n_time, repeats, t0=0.0):
    """Returns dict(check=(status, x) or None, times=[(cpu, wall, status)], final=x)."""
    out = c_call(exe, "run", numbers([n_check, n_time, repeats, t0, h, BOUND, *p, *x0]))
    res = dict(check=None, times=[], final=None)
    for ln in out:
        f = ln.split()
        if f[0] == "check":
            res["check"] = (int(f[1]), np.array([float(v) for v in f[2:]]))
        elif f[0] == "time":
            res["times"].append((float(f[1]), float(f[2]), int(f[3])))
        elif f[0] == "final":
            res["final"] = np.array([float(v) for v in f[1:]])
    return res


# ---------------------------------------------------------------------------------------
# helpers
def step_of(omega):
    T = 2.0 * math.pi / omega
    n = math.ceil(T / H_MAX)
    return T, n, T / n


def normwise(a, b):
    """Returns (max |a - b|, max |a - b| / max |b|)."""
    d = float(np.max(np.abs(a - b)))
    return d, d / max(float(np.max(np.abs(b))), 1e-300)


NOISE = np.zeros((0, 1))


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


def llvm_functions(dispatcher):
    """Returns {demangled-prefix: body} of the optimised LLVM module of dispatcher's last
    compiled signature (prefix = the dotted path encoded after _ZN, e.g.
    'gearmodel.model.gear.gear_rhs')."""
    ll = dispatcher.inspect_llvm(dispatcher.signatures[-1])
    funcs = {}
    for chunk in ll.split("\ndefine ")[1:]:
        m = re.search(r"@(_ZN[0-9A-Za-z_]+)\(", chunk.split("\n", 1)[0])
        if not m:
            continue
        name, parts, s = m.group(1), [], m.group(1)[3:]
        while s and s[0].isdigit():
            k = re.match(r"\d+", s).group(0)
            parts.append(s[len(k):len(k) + int(k)])
            s = s[len(k) + int(k):]
        funcs[".".join(parts)] = (name, chunk[:chunk.find("\n}\n")])
    return funcs


def call_counts(body, names):
    pat = r"call [^@\n]*@(" + "|".join(re.escape(n) for n in names) + r")\("
    return Counter(re.findall(pat, body))


def diagnostics():
    """Inspects the compiled loops: is gear_rhs called out of line, and how many NRT
    reference-count calls sit in the rhs and in the loop."""
    rows = []
    # the kernels' names carry a suffix naming their right-hand side (_specialise)
    specs = [("base", V.shipped_uncached.advance, "gearmodel.dynamics._rk4._advance__",
              "gear_rhs"),
             ("rhs_other", V.advance_other, "gearmodel.dynamics._rk4._advance__",
              V.RHS_OTHER_NAME)]
    p = gm.GearParams.paper().pack(1.5)
    for kind, disp, loop_name, rhs_name in specs:
        disp(gm.PAPER_X0.copy(), p, 0.0, 0.01, 0, 1, NOISE, L.NOISE0, BOUND,
             np.empty((5, 10)))    # compile (these copies are never cached)
        funcs = llvm_functions(disp)
        loop = next((v for k, v in funcs.items() if k.startswith(loop_name)), None)
        rhs = next((v for k, v in funcs.items()
                    if k.rsplit(".", 1)[-1].startswith(rhs_name + "__")), None)
        if loop is None:
            rows.append((kind, "n/a", "n/a", "n/a"))
            continue
        names = ["NRT_incref", "NRT_decref"] + ([rhs[0]] if rhs else [])
        cl = call_counts(loop[1], names)
        cr = call_counts(rhs[1], ["NRT_incref", "NRT_decref"]) if rhs else Counter()
        rows.append((kind, cl.get(rhs[0], 0) if rhs else 0,
                     f"{cr['NRT_incref']}/{cr['NRT_decref']}",
                     f"{cl['NRT_incref']}/{cl['NRT_decref']}"))
    return rows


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
    """exe: dict of C executables."""
    """Returns rows (case, steps, C status, numba status, max abs diff, normwise rel)."""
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
# timings
def time_numba(fn, n):
    x = gm.PAPER_X0.copy()
    c0, w0 = time.process_time(), time.perf_counter()
    st = fn(x, n)
    c1, w1 = time.process_time(), time.perf_counter()
    return (c1 - c0) * 1e9 / n, (w1 - w0) * 1e9 / n, int(st), x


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
    t = os.times()
    b0, own0, w0 = machine_busy(), t.user + t.system + t.children_user + \
        t.children_system, time.perf_counter()
    for r in range(cfg["rounds"]):
        order = keys[r % len(keys):] + keys[:r % len(keys)]   # rotate the order
        for k in order:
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
    t = os.times()
    own = t.user + t.system + t.children_user + t.children_system - own0
    other = max(0.0, machine_busy() - b0 - own) / (time.perf_counter() - w0)
    return cpu, wall, final, h, other


def time_ivp(cfg):
    T, nper, h = step_of(OMEGA)
    p = gm.GearParams.paper().pack(OMEGA)
    fun = gear_py.make_ivp_rhs(p)
    span = cfg["ivp_periods"] * T
    cpu, wall = [], []
    sol = None
    for _ in range(cfg["ivp_repeats"]):
        c0, w0 = time.process_time(), time.perf_counter()
        sol = solve_ivp(fun, (0.0, span), gm.PAPER_X0.copy(), method="RK45", rtol=1e-6,
                        atol=1e-9)
        c1, w1 = time.process_time(), time.perf_counter()
        cpu.append((c1 - c0) * 1e9 / span * h)
        wall.append((w1 - w0) * 1e9 / span * h)
    if sol.status != 0:
        raise RuntimeError(f"solve_ivp failed: {sol.message}")
    x = gm.PAPER_X0.copy()
    numba_runner("base", p.copy(), h)(x, cfg["ivp_periods"] * nper)
    ref = solve_ivp(fun, (0.0, span), gm.PAPER_X0.copy(), method="DOP853", rtol=1e-11,
                    atol=1e-13).y[:, -1]
    return dict(cpu=cpu, wall=wall, span=span, nfev=int(sol.nfev), nsteps=sol.t.size - 1,
                diff=normwise(sol.y[:, -1], x), err_ivp=normwise(sol.y[:, -1], ref),
                err_rk4=normwise(x, ref))


SWEEP_CONFIGS = [
    # key, threads, label, how
    ("1", 1, "gm.bifurcation as shipped, 1 thread", "shipped"),
    ("2", 2, "gm.bifurcation as shipped, 2 threads", "shipped"),
    ("2s", 2, "variant: prange over strided rows (`bench/variants.py`), 2 threads",
     "strided"),
    ("2p", 2, "variant: strided rows + thread-private state copy, 2 threads",
     "strided_private"),
]


def time_sweep(cfg):
    params = gm.GearParams.paper()
    if params.perturbed:
        raise RuntimeError("the sweep benchmark expects the unperturbed paper parameters")
    omegas = np.linspace(0.8, 3.0, 400)
    n_tr, n_pts = cfg["sweep"]
    nthreads_max = numba.config.NUMBA_NUM_THREADS

    def run(how, a, b, c):
        if how == "shipped":
            res = gm.bifurcation(params, a, b, c)
            return res.points, tuple(res.status)
        pts, st = V.sweep_strided(params, a, b, c, private=how == "strided_private")
        return pts, tuple(STATUS_NAMES[int(v)] for v in st)

    configs = [c for c in SWEEP_CONFIGS if c[0] in cfg["sweeps"] and c[1] <= nthreads_max]
    numba.set_num_threads(min(2, nthreads_max))
    for how in dict.fromkeys(c[3] for c in configs):    # warm up: compile / load cache
        run(how, omegas[:8], 2, 2)
    runs = {k: [] for k, *_ in configs}
    ref = ref_status = None
    identical = statuses_identical = True
    for r in range(cfg["sweep_rounds"]):
        for key, nt, _, how in configs:
            numba.set_num_threads(nt)
            b0, c0, w0 = machine_busy(), time.process_time(), time.perf_counter()
            pts, status = run(how, omegas, n_tr, n_pts)
            b1, c1, w1 = machine_busy(), time.process_time(), time.perf_counter()
            # (wall s, own CPU use in cores, other processes' CPU use in cores)
            runs[key].append((w1 - w0, (c1 - c0) / (w1 - w0),
                              max(0.0, (b1 - b0) - (c1 - c0)) / (w1 - w0)))
            if ref is None:
                ref, ref_status = pts, status
            else:
                identical &= bool(np.array_equal(ref, pts, equal_nan=True))
                statuses_identical &= status == ref_status
        log(f"  round {r + 1}/{cfg['sweep_rounds']}: " + ", ".join(
            f"{k} {v[-1][0]:.2f} s" for k, v in runs.items() if v))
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
# the ensemble engine (gearmodel.model.ensemble): sweep throughput against the direct path and
# the C SIMD references (bench/gear_ensemble.c), agreement, thread scaling
ENS_SRC = HERE / "gear_ensemble.c"
#: (key, lo, hi, n): the grids of the throughput table
ENS_GRIDS = (("fine", 1.0, 3.1, 2048), ("coarse", 1.0, 3.1, 141))
ENS_CHECK = (20, 8, 64)       # n_transient, n_points, omegas in [1.0, 3.1] of the checks
ENS_LANES_CHECK = (1, 3, 8)   # gearmodel.model.ensemble.section(..., lanes=k)
TARGET_ENS = 5.0              # ensemble sweep per core >= 5x the scalar C loop
TOL_ENS_DIRECT = 1e-9         # max |ensemble - direct| (and libmvec C - direct) of a point
TOL_ENS_C = 1e-10             # max |C tabulated - numba ensemble| (rounding)
QUIET = 0.1                   # other processes' CPU use (cores) of a "quiet" round

#: C builds of gear_ensemble.c: key -> (extra gcc flags, libraries, label)
ENS_BUILDS = {
    "tab": (["-mprefer-vector-width=512", "-ffp-contract=off"], ["-lm"],
            "tabulated forcing, IEEE (no fast-math, -ffp-contract=off)"),
    "tab256": (["-mprefer-vector-width=256", "-ffp-contract=off"], ["-lm"],
               "tabulated forcing, 256-bit vectors"),
    "tab_numba": (["-mprefer-vector-width=256", "-ffp-contract=off", "-DGEAR_NUMBA_LIKE"],
                  ["-lm"], "tabulated forcing, built like numba's code: 256-bit vectors, "
                  "run-time lane count, no restrict"),
    "mvec": (["-mprefer-vector-width=512", "-fno-math-errno", "-fno-builtin-sin",
              "-fno-builtin-cos", "-DGEAR_MVEC"], ["-lmvec", "-lm"],
             "per-step forcing, glibc libmvec sin/cos"),
}
ENS_COMMON = ["-O3", "-march=native", "-fopenmp-simd"]
#: the lane loops marked /* VEC name */ in gear_ensemble.c that matter for each build
ENS_LOOPS = {"tab": ("rhs, tabulated forcing", "stage update", "final update",
                     "divergence screen"),
             "mvec": ("rhs, per-step forcing (sin/cos)", "stage update", "final update",
                      "divergence screen")}


def vec_markers():
    """Returns {line number: loop name} of the /* VEC name */ markers of gear_ensemble.c."""
    marks = {}
    for i, ln in enumerate(ENS_SRC.read_text().splitlines(), 1):
        m = re.search(r"/\* VEC (.+?) \*/", ln)
        if m and "for (" in ln:
            marks[i] = m.group(1)
    return marks


def vec_report(path, marks):
    """Returns {loop name: Counter(vector bytes)} from gcc's -fopt-info-vec-optimized
    report (gcc names a loop by the line of its first body statement, the line after the
    marker; every inlined copy is reported)."""
    got = {name: Counter() for name in marks.values()}
    for ln in path.read_text().splitlines() if path.exists() else []:
        m = re.match(r".*gear_ensemble\.c:(\d+):\d+: optimized: loop vectorized using "
                     r"(\d+) byte vectors", ln)
        if not m:
            continue
        line = int(m.group(1))
        for d in (0, 1, 2):
            if line - d in marks:
                got[marks[line - d]][int(m.group(2))] += 1
                break
    return got


def math_calls(exe):
    """Returns Counter of the sin/cos functions called in exe (objdump -d), or None."""
    objdump = shutil.which("objdump")
    if objdump is None:
        return None
    r = subprocess.run([objdump, "-d", str(exe)], capture_output=True, text=True)
    if r.returncode != 0:
        return None
    return Counter(re.findall(r"call\s+[0-9a-f]+ <((?:_ZGV\w+_)?(?:sin|cos|sincos))"
                              r"(?:@plt)?>", r.stdout))


def build_ensemble_c():
    """Builds the gear_ensemble.c variants into bench/_build/; returns {key: dict(exe,
    cmd, vec, calls)}."""
    gcc = shutil.which("gcc")
    if gcc is None:
        sys.exit("gcc not found: the C references need gcc")
    BUILD.mkdir(exist_ok=True)
    marks = vec_markers()
    out, procs = {}, {}
    for key, (flags, libs, _) in ENS_BUILDS.items():     # the builds run concurrently
        exe = BUILD / f"gear_ensemble_{key}"
        rep = BUILD / f"gear_ensemble_{key}.vec.txt"
        rep.unlink(missing_ok=True)                      # gcc appends to the report
        cmd = [gcc, *ENS_COMMON, *flags, "-Wall", f"-fopt-info-vec-optimized={rep}", "-o",
               str(exe), str(ENS_SRC), *libs]
        procs[key] = (cmd, exe, rep, subprocess.Popen(cmd, stdout=subprocess.PIPE,
                                                      stderr=subprocess.PIPE, text=True))
    for key, (cmd, exe, rep, proc) in procs.items():
        _, err = proc.communicate()
        if proc.returncode != 0:
            sys.exit(f"C build failed:\n{' '.join(cmd)}\n{err}")
        flags, libs, _ = ENS_BUILDS[key]
        shown = ["gcc", *ENS_COMMON, *flags, "-o", exe.name, ENS_SRC.name, *libs]
        out[key] = dict(exe=exe, cmd=" ".join(shown), vec=vec_report(rep, marks),
                        calls=math_calls(exe))
    return out


def ens_c(exe, engine, grouping, p, omegas, n_transient, n_points, repeats=1,
          points=False):
    """Runs `gear_ensemble section`; returns dict(plan=(blocks, computed lane-steps, real
    steps), times=[(cpu ns, wall ns)], points, status)."""
    nums = [engine, grouping, omegas.size, *omegas, n_transient, n_points, H_MAX, BOUND,
            repeats, int(points), *p.pack(1.0), *gm.PAPER_X0]
    res = dict(plan=None, times=[], points=None, status=None)
    if points:
        res["points"] = np.full((omegas.size, n_points, 10), np.nan)
        res["status"] = np.zeros(omegas.size, dtype=np.int64)
    for ln in c_call(exe, "section", numbers(nums)):
        f = ln.split()
        if f[0] == "plan":
            res["plan"] = tuple(int(v) for v in f[1:])
        elif f[0] == "time":
            res["times"].append((float(f[1]), float(f[2])))
        elif f[0] == "pt":
            res["points"][int(f[1]), int(f[2])] = [float(v) for v in f[3:]]
        elif f[0] == "status":
            res["status"][int(f[1])] = int(f[2])
    return res


def ens_plan(p, omegas, periods):
    """Block plan of gearmodel.model.ensemble: blocks, distinct N, lane fill, real steps and
    computed lane-steps of a sweep of `periods` mesh periods per frequency."""
    plan = ensemble.Plan(p, omegas, H_MAX)
    T = 2.0 * np.pi / omegas
    ns = np.ceil(T / H_MAX - 1e-12).astype(np.int64)
    nb = plan.blocks.shape[0]
    return dict(blocks=nb, n_N=len(set(ns.tolist())), lane_fill=omegas.size / (LANES * nb),
                real=int(ns.sum()) * periods,
                computed=int(plan.block_n.sum()) * LANES * periods)


def grid(key):
    _, lo, hi, n = next(g for g in ENS_GRIDS if g[0] == key)
    return np.linspace(lo, hi, n)


def ens_rows(cfg):
    """Rows of the throughput table: (key, grid or None, label)."""
    rows = []
    for g, *_ in ENS_GRIDS:
        rows += [(f"direct_{g}", g, "numba: `gm.bifurcation(engine=\"direct\")` (scalar, "
                                   "per-step forcing), 1 thread"),
                 (f"ens_{g}", g, "numba: `gm.bifurcation(engine=\"ensemble\")` (8 lanes, "
                                 "tabulated forcing), 1 thread")]
        if g == "fine" and cfg["ens_variant"]:
            rows.append((f"ens_nonrt_{g}", g, "numba variant: ensemble block kernel with "
                                              "numba's reference counting (`_nrt=True`, "
                                              "`bench/variants.py`)"))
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


def time_ensemble(cexe, ens_exe, variant, cfg):
    """Interleaved rounds of every row of ens_rows(cfg); returns dict(rows, cpu, wall,
    lane, plans, other, fill, c_plans)."""
    params = gm.GearParams.paper()
    n_tr, n_pts = cfg["ens_sizes"]
    periods = n_tr + n_pts - 1
    grids = {g: grid(g) for g, *_ in ENS_GRIDS}
    plans = {g: ens_plan(params, om, periods) for g, om in grids.items()}
    T15, nper15, h15 = step_of(OMEGA)
    p15 = params.pack(OMEGA)
    ivp_fun = gear_py.make_ivp_rhs(p15)
    span = cfg["ens_ivp_periods"] * T15
    c_plans = {}

    def sweep(fn, g, scalar=False):
        c0, w0 = time.process_time(), time.perf_counter()
        fn()
        c1, w1 = time.process_time(), time.perf_counter()
        real = plans[g]["real"]
        return (c1 - c0) * 1e9, (w1 - w0) * 1e9, real, real if scalar else \
            plans[g]["computed"]

    def c_sweep(key, engine, grouping, g):
        res = ens_c(ens_exe[key]["exe"], engine, grouping, params, grids[g], n_tr, n_pts)
        c_plans[(key, grouping, g)] = res["plan"]
        cpu, wall = res["times"][0]
        return cpu, wall, res["plan"][2], res["plan"][1]

    def run(key, g):
        if key.startswith("direct_"):
            return sweep(lambda: gm.bifurcation(params, grids[g], n_tr, n_pts, H_MAX,
                                                engine="direct"), g, scalar=True)
        if key.startswith("plan_"):             # the ensemble's plan and forcing tables
            return sweep(lambda: ensemble.Plan(params, grids[g], H_MAX), g)
        if key.startswith("ens_nonrt_"):
            return sweep(lambda: variant.section(params, grids[g], n_tr, n_pts, H_MAX,
                                                 gm.PAPER_X0, BOUND), g)
        if key.startswith("ens_"):
            return sweep(lambda: gm.bifurcation(params, grids[g], n_tr, n_pts, H_MAX,
                                                engine="ensemble"), g)
        if key.startswith("ctab_numba_"):
            return c_sweep("tab_numba", 0, 0, g)
        if key.startswith("ctab256_"):
            return c_sweep("tab256", 0, 0, g)
        if key.startswith("ctab_"):
            return c_sweep("tab", 0, 0, g)
        if key.startswith("cmvec"):
            return c_sweep("mvec", 1, int(key[5]), g)
        if key == "C":
            res = c_run(cexe["C"], p15, gm.PAPER_X0, h15, 0, cfg["ens_c_steps"], 1)
            c, wl, st = res["times"][0]
            if st != 0:
                raise RuntimeError("C scalar run diverged")
            return c, wl, 1, 1
        if key == "ivp":
            c0, w0 = time.process_time(), time.perf_counter()
            sol = solve_ivp(ivp_fun, (0.0, span), gm.PAPER_X0.copy(), method="RK45",
                            rtol=1e-6, atol=1e-9)
            c1, w1 = time.process_time(), time.perf_counter()
            if sol.status != 0:
                raise RuntimeError(f"solve_ivp failed: {sol.message}")
            return (c1 - c0) * 1e9 / span * h15, (w1 - w0) * 1e9 / span * h15, 1, 1
        raise ValueError(key)

    rows = ens_rows(cfg)
    nthreads_max = numba.config.NUMBA_NUM_THREADS
    numba.set_num_threads(1)
    try:
        for key, g, _ in rows:                     # warm up: compile, load caches
            if g is not None and not key.startswith("c"):
                small = grids[g][:8]
                if key.startswith("direct_"):
                    gm.bifurcation(params, small, 1, 1, H_MAX, engine="direct")
                elif key.startswith("ens_nonrt_"):
                    variant.section(params, small, 1, 1, H_MAX, gm.PAPER_X0, BOUND)
                else:
                    gm.bifurcation(params, small, 1, 1, H_MAX, engine="ensemble")
        keys = [k for k, _, _ in rows] + [f"plan_{g}" for g, *_ in ENS_GRIDS]
        grid_of = {k: g for k, g, _ in rows}
        grid_of.update({f"plan_{g}": g for g, *_ in ENS_GRIDS})
        cpu = {k: [] for k in keys}
        wall = {k: [] for k in keys}
        lane = {k: [] for k in keys}
        t = os.times()
        b0, own0, w0 = machine_busy(), t.user + t.system + t.children_user + \
            t.children_system, time.perf_counter()
        for r in range(cfg["ens_rounds"]):
            order = keys[r % len(keys):] + keys[:r % len(keys)]
            for k in order:
                c, wl, real, computed = run(k, grid_of[k])
                cpu[k].append(c / real)
                wall[k].append(wl / real)
                lane[k].append(c / computed)
            log(f"  round {r + 1}/{cfg['ens_rounds']}: " + ", ".join(
                f"{k} {cpu[k][-1]:.0f}" for k in keys) + " ns/step/omega")
        t = os.times()
        own = t.user + t.system + t.children_user + t.children_system - own0
        other = max(0.0, machine_busy() - b0 - own) / (time.perf_counter() - w0)
    finally:
        numba.set_num_threads(nthreads_max)
    return dict(rows=rows, cpu=cpu, wall=wall, lane=lane, plans=plans, other=other,
                c_plans=c_plans, sizes=(n_tr, n_pts), periods=periods,
                ivp_span=span, h15=h15)


def maxdiff(a, b):
    """Returns (max |a - b| over finite entries, NaN patterns equal)."""
    same_nan = bool(np.array_equal(np.isnan(a), np.isnan(b)))
    ok = ~(np.isnan(a) | np.isnan(b))
    return (float(np.max(np.abs(a[ok] - b[ok]))) if ok.any() else 0.0), same_nan


def check_ensemble(ens_exe, variant, cfg):
    """Agreement runs (ENS_CHECK) and the bitwise checks over lanes and threads; returns
    dict(rows=[(label, max abs diff, bitwise, statuses equal, tol)], lanes=..., lyap=...)."""
    params = gm.GearParams.paper()
    n_tr, n_pts, n = ENS_CHECK
    om = np.linspace(1.0, 3.1, n)
    nthreads_max = numba.config.NUMBA_NUM_THREADS
    numba.set_num_threads(min(2, nthreads_max))
    ens = gm.bifurcation(params, om, n_tr, n_pts, H_MAX, engine="ensemble")
    direct = gm.bifurcation(params, om, n_tr, n_pts, H_MAX, engine="direct")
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
    if variant is not None:
        pts, st, _ = variant.section(params, om, n_tr, n_pts, H_MAX, gm.PAPER_X0, BOUND)
        row("numba variant `_nrt=True` vs numba ensemble (shipped)", pts, ens.points, st,
            st_ens, 0.0)
    # bitwise independence of the block fill and of the thread count
    ref = ref_st = None
    lanes_ok = True
    lyap = cfg["ens_thr_lyap"] is not None
    ref_l = ref_lst = None
    runs = 0
    for nt in sorted({1, min(2, nthreads_max)}):
        numba.set_num_threads(nt)
        for k in ENS_LANES_CHECK:
            pts, st, _ = ensemble.section(params, om, n_tr, n_pts, H_MAX, gm.PAPER_X0,
                                          BOUND, lanes=k)
            runs += 1
            if ref is None:
                ref, ref_st = pts, st
            else:
                lanes_ok &= bool(np.array_equal(pts, ref, equal_nan=True)) and \
                    bool(np.array_equal(st, ref_st))
            if lyap:
                lam, lst = ensemble.max_lyapunov(params, om, n_tr, n_pts, H_MAX,
                                                 gm.PAPER_X0, 1e-8, BOUND, lanes=k)
                if ref_l is None:
                    ref_l, ref_lst = lam, lst
                else:
                    lanes_ok &= bool(np.array_equal(lam, ref_l, equal_nan=True)) and \
                        bool(np.array_equal(lst, ref_lst))
    lanes_ok &= bool(np.array_equal(ref, ens.points, equal_nan=True))
    lyap_row = None
    if lyap:
        dl = gm.lyapunov_curve(params, om, n_tr, n_pts, H_MAX, engine="direct").lam
        el = gm.lyapunov_curve(params, om, n_tr, n_pts, H_MAX, engine="ensemble").lam
        lanes_ok &= bool(np.array_equal(el, ref_l, equal_nan=True))
        lyap_row = (maxdiff(el, dl)[0], float(np.nanmax(np.abs(dl))))
    numba.set_num_threads(nthreads_max)
    return dict(rows=rows, lanes_ok=lanes_ok, lanes_runs=runs, lyap=lyap_row,
                nan=int(np.isnan(ens.points).any(axis=(1, 2)).sum()))


def time_ens_threads(cfg):
    """1 vs 2 threads of the ensemble sweeps on the fine grid (wall time); returns dict."""
    params = gm.GearParams.paper()
    om = grid("fine")
    nthreads_max = numba.config.NUMBA_NUM_THREADS
    kinds = [("bif", f"`gm.bifurcation(..., {cfg['ens_thr_bif'][0]}, "
                     f"{cfg['ens_thr_bif'][1]}, engine=\"ensemble\")`",
              lambda: gm.bifurcation(params, om, *cfg["ens_thr_bif"], H_MAX,
                                     engine="ensemble"))]
    if cfg["ens_thr_lyap"] is not None:
        kinds.append(("lyap", f"`gm.lyapunov_curve(..., {cfg['ens_thr_lyap'][0]}, "
                              f"{cfg['ens_thr_lyap'][1]}, engine=\"ensemble\")`",
                      lambda: gm.lyapunov_curve(params, om, *cfg["ens_thr_lyap"], H_MAX,
                                                engine="ensemble")))
    threads = sorted({1, min(2, nthreads_max)})
    runs = {(k, nt): [] for k, _, _ in kinds for nt in threads}
    ref = {}
    identical = True
    for k, _, fn in kinds:                    # warm up (compile) on a small grid
        numba.set_num_threads(threads[-1])
        if k == "bif":
            gm.bifurcation(params, om[:8], 1, 1, H_MAX, engine="ensemble")
        else:
            gm.lyapunov_curve(params, om[:8], 1, 1, H_MAX, engine="ensemble")
    load0 = loadavg()
    for r in range(cfg["ens_thr_rounds"]):
        for k, _, fn in kinds:
            for nt in threads:
                numba.set_num_threads(nt)
                b0, c0, w0 = machine_busy(), time.process_time(), time.perf_counter()
                res = fn()
                b1, c1, w1 = machine_busy(), time.process_time(), time.perf_counter()
                runs[(k, nt)].append((w1 - w0, (c1 - c0) / (w1 - w0),
                                      max(0.0, (b1 - b0) - (c1 - c0)) / (w1 - w0)))
                val = (res.points if k == "bif" else res.lam, tuple(res.status))
                if k not in ref:
                    ref[k] = val
                else:
                    identical &= bool(np.array_equal(val[0], ref[k][0], equal_nan=True)) \
                        and val[1] == ref[k][1]
        log(f"  round {r + 1}/{cfg['ens_thr_rounds']}: " + ", ".join(
            f"{k}/{nt} {v[-1][0]:.2f} s" for (k, nt), v in runs.items()))
    numba.set_num_threads(nthreads_max)
    return dict(kinds=[(k, label) for k, label, _ in kinds], runs=runs, threads=threads,
                identical=identical, load=(load0, loadavg()))


def loop_refops(ll, prefix):
    """Returns (NRT_incref, NRT_decref call sites, blocks) in the largest cycle (the time
    loop) of the function of LLVM module text `ll` whose name starts with `prefix`."""
    for chunk in ll.split("\ndefine ")[1:]:
        m = re.search(r"@\"?([^\"(]+)\"?\(", chunk.split("\n", 1)[0])
        if not m or not m.group(1).startswith(prefix):
            continue
        body = chunk[:chunk.find("\n}\n")]
        blocks, cur = {"entry": []}, "entry"
        for ln in body.splitlines()[1:]:
            lab = re.match(r'^"?([\w.\-]+)"?:', ln)
            if lab:
                cur = lab.group(1)
                blocks[cur] = []
            else:
                blocks[cur].append(ln)
        succ = {b: [x.strip('"') for ln in lines
                    if re.match(r"\s*(br|switch|indirectbr|invoke)\b", ln)
                    for x in re.findall(r'label %("?[\w.\-]+"?)', ln)]
                for b, lines in blocks.items()}
        # Tarjan's strongly connected components, iterative
        index, low, on, stack, sccs, counter = {}, {}, set(), [], [], [0]
        for root in blocks:
            if root in index:
                continue
            work = [(root, 0)]
            while work:
                v, i = work.pop()
                if i == 0:
                    index[v] = low[v] = counter[0]
                    counter[0] += 1
                    stack.append(v)
                    on.add(v)
                nxt = succ.get(v, [])
                if i < len(nxt):
                    work.append((v, i + 1))
                    w = nxt[i]
                    if w not in index:
                        work.append((w, 0))
                    elif w in on:
                        low[v] = min(low[v], index[w])
                    continue
                if low[v] == index[v]:
                    comp = []
                    while True:
                        w = stack.pop()
                        on.discard(w)
                        comp.append(w)
                        if w == v:
                            break
                    sccs.append(comp)
                if work:
                    u = work[-1][0]
                    low[u] = min(low[u], low[v])
        big = max(sccs, key=len)
        inside = set(big)
        text = "\n".join(ln for b in big for ln in blocks[b])
        c = Counter(re.findall(r"call [^@\n]*@(NRT_incref|NRT_decref)\(", text))
        # the loop header: the block of the cycle entered from outside it (runs every step)
        heads = [b for b in big if any(b in succ[a] for a in blocks if a not in inside)]
        head = Counter(re.findall(r"call [^@\n]*@(NRT_incref)\(",
                                  "\n".join(ln for b in heads for ln in blocks[b])))
        return c["NRT_incref"], c["NRT_decref"], head["NRT_incref"], len(big)
    return None


def ens_diagnostics(variant):
    """Refcount calls in the time loop of the block kernel: a copy with gearmodel's
    options (the shipped code is cached, numba does not show its IR) and the variant."""
    params = gm.GearParams.paper()
    copy = V.EnsembleVariant()
    rows = []
    for label, v in (("numba ensemble `_section_blocks` (copy with gearmodel's options, "
                       "`_nrt=False`)", copy), ("numba variant `_nrt=True`", variant)):
        rows.append((label, loop_refops(v.block_llvm(params),
                                          "_ZN9gearmodel8ensemble15_section_blocks")))
    return rows


def fmt_x(v):
    return f"{v:.1f}" if v >= 1.0 else f"{v:.3f}"


def fmt_vec(counter):
    if not counter:
        return "**not vectorised**"
    return ", ".join(f"{n} x {b}-byte" for b, n in sorted(counter.items(), reverse=True))


def report_ensemble(env, cfg, quick, ens_exe, thr_c_layout, tp, chk, thr, diag, load0,
                    load1, elapsed):
    out = []
    add = out.append
    params = gm.GearParams.paper()
    n_tr, n_pts = tp["sizes"]
    fine, coarse = tp["plans"]["fine"], tp["plans"]["coarse"]
    add("## Ensemble engine (`gearmodel.model.ensemble`)")
    add("")
    add(f"Date: {env['date']}; run: {'--quick' if quick else 'full'}"
        f"{' (--only ensemble)' if cfg.get('only') == 'ensemble' else ''}; load average "
        f"before / after: {load0} / {load1}; {env['gcc']}; numba {env['numba']} (target "
        f"CPU {env['llvm_cpu']}, threading layer {numba.threading_layer()}).")
    add("")
    add(f"### Sweep throughput: ns per RK4 step per omega value (1 thread)")
    add("")
    add(f"`GearParams.paper()`, x0 = `PAPER_X0`, bound {BOUND:g}, h_max = {H_MAX}, "
        f"n_transient = {n_tr}, n_points = {n_pts}: every omega runs "
        f"{tp['periods']} mesh periods of N = ceil(T/h_max) RK4 steps. Grids: **fine** = "
        f"{ENS_GRIDS[0][3]} omegas in [{ENS_GRIDS[0][1]}, {ENS_GRIDS[0][2]}] "
        f"({fine['n_N']} distinct N, {fine['blocks']} blocks of {LANES}); **coarse** = "
        f"{ENS_GRIDS[1][3]} omegas in [{ENS_GRIDS[1][1]}, {ENS_GRIDS[1][2]}] "
        f"({coarse['n_N']} distinct N, {coarse['blocks']} blocks). CPU time "
        f"(time.process_time; C: CLOCK_PROCESS_CPUTIME_ID inside the program, so process "
        f"start and input parsing are excluded), numba.set_num_threads(1); median of "
        f"{cfg['ens_rounds']} rounds, every row once per round, order rotated; "
        f"other processes used {tp['other']:.2f} cores on average during the rounds (of "
        f"{env['nproc']}). **ns/step/omega** = CPU time / sum over omegas of their RK4 "
        f"steps (the real work). **Lane fill** = omegas / computed lanes "
        f"({LANES} x blocks; a block not filled repeats its last omega), **step fill** = "
        f"real steps / computed lane-steps (each block weighted by its N); **ns/lane-step** "
        f"= CPU time / computed lane-steps, the cost of the arithmetic whatever the fill. "
        f"The ensemble rows include building the forcing tables (once per N). The C scalar "
        f"and scipy rows run one trajectory at omega = 1.5 (C: {cfg['ens_c_steps']:,} "
        f"steps; scipy: {cfg['ens_ivp_periods']} periods, CPU time per unit time x h, the "
        f"cost of covering one RK4 step's span). Ratio = ns/step/omega / that of the C "
        f"scalar row; speed-up = its inverse.")
    add("")
    add("| implementation | grid | lane fill | step fill | ns/step/omega | wall | "
        "ns/lane-step | min-max | ratio vs C scalar | speed-up vs C scalar |")
    add("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    c_med = med(tp["cpu"]["C"])
    for key, g, label in tp["rows"]:
        m = med(tp["cpu"][key])
        lane_m = med(tp["lane"][key])
        if g is None:
            lf = sf = "-"
            lane_s = "-"
        elif key.startswith("direct_"):
            lf = sf = "1"
            lane_s = f"{lane_m:.0f}"
        else:
            c_key = c_build_of(key)
            if c_key is not None:
                # a C build: its own block plan (equal N or consecutive omegas)
                pl = tp["c_plans"][(c_key[0], c_key[1], g)]
                lf_v = ENS_GRIDS[[x[0] for x in ENS_GRIDS].index(g)][3] / (LANES * pl[0])
                sf_v = pl[2] / pl[1]
            else:
                lf_v = tp["plans"][g]["lane_fill"]
                sf_v = tp["plans"][g]["real"] / tp["plans"][g]["computed"]
            lf, sf = f"{lf_v:.3f}", f"{sf_v:.3f}"
            lane_s = f"{lane_m:.1f}"
        add(f"| {label} | {g or '-'} | {lf} | {sf} | {m:.1f} | {med(tp['wall'][key]):.1f} "
            f"| {lane_s} | {min(tp['cpu'][key]):.0f}-{max(tp['cpu'][key]):.0f} | "
            f"{m / c_med:.3f} | {fmt_x(c_med / m)} |")
    add("")
    plan_ms = {g: med(tp["cpu"][f"plan_{g}"]) * tp["plans"][g]["real"] / 1e6
               for g, *_ in ENS_GRIDS}
    share = {g: med(tp["cpu"][f"plan_{g}"]) / med(tp["cpu"][f"ens_{g}"])
             for g, *_ in ENS_GRIDS}
    add(f"Of the ensemble rows, building the plan and the forcing tables "
        f"(`gearmodel.model.ensemble.Plan`, timed alone in the same rounds) takes "
        f"{plan_ms['fine']:.0f} ms on the fine grid ({share['fine']:.0%} of the sweep) and "
        f"{plan_ms['coarse']:.0f} ms on the coarse grid ({share['coarse']:.0%}): one "
        f"table of 2 N rows (7 numbers, 5 sin/cos) per distinct N, the eccentric angle "
        f"theta / z from a z-row coarse table by the addition theorem.")
    add("")
    sp = {g: c_med / med(tp["cpu"][f"ens_{g}"]) for g, *_ in ENS_GRIDS}
    spc = c_med / med(tp["cpu"]["ctab_fine"])
    spv = c_med / med(tp["cpu"]["cmvec1_fine"])
    add(f"**Target: ensemble sweep per core >= {TARGET_ENS:g}x the scalar C loop with "
        f"per-step forcing: {'MET' if sp['fine'] >= TARGET_ENS else 'MISSED'}** on the fine "
        f"grid ({sp['fine']:.1f}x; coarse grid {sp['coarse']:.1f}x, where the step fill is "
        f"{coarse['real'] / coarse['computed']:.2f}). For comparison, C SIMD with the same "
        f"tables: {spc:.1f}x; C SIMD with libmvec (consecutive blocks): {spv:.1f}x. "
        f"numba ensemble / C SIMD tabulated = "
        f"{med(tp['cpu']['ens_fine']) / med(tp['cpu']['ctab_fine']):.2f} (fine grid, "
        f"ns/step/omega)" + (
            f"; the `_nrt=True` variant: "
            f"{med(tp['cpu']['ens_nonrt_fine']) / med(tp['cpu']['ctab_fine']):.2f}"
            if "ens_nonrt_fine" in tp["cpu"] else "") + ".")
    add("")
    add("### C builds (`bench/gear_ensemble.c`) and what gcc vectorised")
    add("")
    add(f"From gcc's `-fopt-info-vec-optimized` report (bench/_build/gear_ensemble_*.vec.txt): "
        f"the lane loops marked `/* VEC ... */` in the source, \"k x B-byte\" = k inlined "
        f"copies vectorised with B-byte vectors (64 = one zmm = {LANES} doubles). Math "
        f"calls: the sin/cos call sites in the executable (objdump -d). Parameter layout "
        f"of gear_ensemble.c vs gearmodel/model/layout.py: "
        f"{'identical' if not thr_c_layout else 'MISMATCH: ' + '; '.join(thr_c_layout)}.")
    add("")
    add("| build | command | rhs lane loop | stage updates | final update | divergence "
        "screen | sin/cos call sites |")
    add("|---|---|---|---|---|---|---|")
    for key, b in ens_exe.items():
        loops = ENS_LOOPS["mvec" if key == "mvec" else "tab"]
        calls = b["calls"]
        cs = ("n/a (no objdump)" if calls is None else
              ", ".join(f"{n} x `{s}`" for s, n in sorted(calls.items())) or "none")
        add(f"| {ENS_BUILDS[key][2]} | `{b['cmd']}` | " +
            " | ".join(fmt_vec(b["vec"][name]) for name in loops) + f" | {cs} |")
    add("")
    mv = ens_exe["mvec"]["calls"] or Counter()
    libmvec_ok = mv.get("_ZGVeN8v_sin", 0) > 0 and mv.get("_ZGVeN8v_cos", 0) > 0 and \
        not any(mv.get(s, 0) for s in ("sin", "cos", "sincos"))
    verdict = ("8-lane AVX-512 libmvec calls only (_ZGVeN8v_sin/_ZGVeN8v_cos), no scalar "
               "sin/cos" if libmvec_ok else "**libmvec NOT used as intended** (see the call "
               "sites)")
    add(f"libmvec build: {verdict}; gcc evaluates the forcing at the 3 distinct stage "
        f"times of a step (stages 2 and 3 share t + h/2): 3 x (3 sin + 3 cos) vector calls "
        f"per step. The tabulated builds call scalar libm only in the table builder (and "
        f"in the per-step path, unused by them). Without -fno-builtin-sin/-cos gcc fuses "
        f"sin(a), cos(a) "
        f"into sincos, which has no vector variant, and the lane loop stays scalar (also "
        f"with -ffast-math).")
    add("")
    add("### Agreement")
    add("")
    add(f"{ENS_CHECK[2]} omegas in [1.0, 3.1], n_transient = {ENS_CHECK[0]}, n_points = "
        f"{ENS_CHECK[1]}: max |a - b| over the section points (all 10 components), NaN "
        f"pattern and status codes compared too.")
    add("")
    add("| comparison | max abs diff | bitwise identical | statuses equal | tolerance |")
    add("|---|---:|---|---|---:|")
    for label, d, bw, st, tol in chk["rows"]:
        add(f"| {label} | {d:.2e} | {bw} | {st} | {tol:g} |")
    add("")
    add(f"The ensemble differs from the direct path only by the exactly computed phase "
        f"(pi q / N instead of the rounded w (i h)), the eccentric sin/cos by the addition "
        f"theorem, and by not contracting a*b + c into FMAs; the C tabulated builds "
        f"(`gear_ensemble.c`) keep the earlier equal-N kernel with 2 N z eccentric tables, "
        f"so they agree with the numba ensemble to rounding, not bitwise; libmvec's sin/cos "
        f"are not correctly rounded (<= 4 ulp). "
        f"{chk['nan']} of {ENS_CHECK[2]} omegas diverged.")
    if chk["lyap"] is not None:
        add(f"Maximal Lyapunov exponent (n_transient {ENS_CHECK[0]}, n_periods "
            f"{ENS_CHECK[1]}), `lyapunov_curve` ensemble vs direct: max |d lambda| = "
            f"{chk['lyap'][0]:.1e} (max |lambda| {chk['lyap'][1]:.2f}; information only: a "
            f"short Benettin average amplifies rounding differences).")
    add("")
    add(f"Bitwise independence of block fill and thread count: "
        f"`gearmodel.model.ensemble.section(..., lanes=k)` for k in {ENS_LANES_CHECK}"
        f"{' and `max_lyapunov(..., lanes=k)`' if chk['lyap'] is not None else ''}, on 1 "
        f"and 2 threads ({chk['lanes_runs']} runs), all equal to `gm.bifurcation(engine="
        f"\"ensemble\")`: **{chk['lanes_ok']}**.")
    add("")
    if thr is not None:
        add("### Thread scaling of the ensemble sweeps (fine grid)")
        add("")
        add(f"One process, `numba.set_num_threads` 1 and 2 alternating in every round; "
            f"{cfg['ens_thr_rounds']} rounds; wall time. Speed-up = 1-thread / 2-thread "
            f"wall time, median of the per-round ratios; \"best\" = ratio of the minimum "
            f"times; \"quiet rounds\" = rounds in which other processes used < {QUIET} "
            f"cores during both runs. Each sweep includes its serial part: the plan and "
            f"forcing tables (~{plan_ms['fine']:.0f} ms, above). Load average before / after: {thr['load'][0]} / "
            f"{thr['load'][1]}. **On a shared 2-core machine the 2-thread speed-up is only "
            f"meaningful in quiet rounds**: when another process takes a core, the two "
            f"threads do not have two cores.")
        add("")
        add("| sweep | threads | wall s (median) | speed-up | speed-up, best times | "
            "speed-up, quiet rounds | own CPU use | other processes' CPU use |")
        add("|---|---:|---:|---:|---:|---:|---:|---:|")
        verdicts = []
        for k, label in thr["kinds"]:
            one = thr["runs"][(k, 1)]
            for nt in thr["threads"]:
                v = thr["runs"][(k, nt)]
                if nt == 1:
                    sp_s = best_s = quiet_s = "1.00"
                else:
                    ratios = [a[0] / b[0] for a, b in zip(one, v)]
                    quiet = [a[0] / b[0] for a, b in zip(one, v)
                             if a[2] < QUIET and b[2] < QUIET]
                    sp_m = med(ratios)
                    sp_s = f"{sp_m:.2f}"
                    best_s = f"{min(a[0] for a in one) / min(b[0] for b in v):.2f}"
                    quiet_s = (f"{med(quiet):.2f} ({len(quiet)} of {len(ratios)})"
                               if quiet else f"- (0 of {len(ratios)})")
                    q = med(quiet) if quiet else sp_m
                    verdicts.append(
                        f"{k} {'MET' if q >= TARGET_THREADS else 'MISSED'} ({q:.2f}x"
                        f"{', quiet rounds' if quiet else ', no quiet round: all rounds'}"
                        f"; rounds: {', '.join(f'{x:.2f}' for x in ratios)})")
                add(f"| {label} | {nt} | {med([x[0] for x in v]):.2f} | {sp_s} | {best_s} "
                    f"| {quiet_s} | {med([x[1] for x in v]):.2f} | "
                    f"{med([x[2] for x in v]):.2f} |")
        add("")
        add(f"**Target >= {TARGET_THREADS}x on 2 threads**: " + "; ".join(verdicts) + ". "
            f"Results bitwise identical across thread counts and rounds: "
            f"**{thr['identical']}**.")
        if cfg["ens_thr_lyap"] is None:
            add("")
            add("The Lyapunov sweep is skipped in --quick: its parallel kernel takes "
                "~20-30 s to compile.")
        add("")
    if diag:
        add("### Why the numba ensemble is slower than the C SIMD build")
        add("")
        add("| kernel | NRT_incref / NRT_decref call sites in the time loop | NRT_incref "
            "calls in the loop header (run every step) | basic blocks in the loop |")
        add("|---|---:|---:|---:|")
        for label, r in diag:
            add(f"| {label} | {r[0]} / {r[1]} | {r[2]} | {r[3]} |" if r else
                f"| {label} | n/a | n/a | n/a |")
        add("")
        ratio_v = (med(tp["cpu"]["ens_nonrt_fine"]) / med(tp["cpu"]["ens_fine"])
                   if "ens_nonrt_fine" in tp["cpu"] else float("nan"))
        add(f"`_step` and `_check` are inlined at numba-IR level (`inline=\"always\"`) and "
            f"take the lane buffers as arrays; numba increfs every array argument of an "
            f"inlined call and decrefs it at the end of its life, and its refcount-pruning "
            f"pass does not remove these pairs here (the inlined step spans hundreds of "
            f"basic blocks and loops). "
            f"So every RK4 step of every block runs an atomic increment for each array "
            f"argument of `_step` (the loop header's increfs) and of `_check`, and as many "
            f"atomic decrements (NRT_incref/NRT_decref are calls to lock-prefixed "
            f"read-modify-writes, which also serialise the pipeline). The shipped block "
            f"kernel is compiled without reference counting (`_nrt=False`; it allocates "
            f"nothing): bitwise identical to the `_nrt=True` variant and {ratio_v:.2f}x "
            f"faster here. The rest of the gap is code generation: "
            f"the lane count `nl = X.shape[0] // 10` is a run-time value and the buffers may "
            f"alias, so every lane loop gets run-time checks and a scalar remainder, and "
            f"LLVM's tuning for this CPU prefers 256-bit vectors; the C build with the same "
            f"handicaps (\"built like numba's code\") is "
            f"{med(tp['cpu']['ctab_numba_fine']) / med(tp['cpu']['ctab_fine']):.2f}x slower "
            f"than the reference C build (256-bit alone: "
            f"{med(tp['cpu']['ctab256_fine']) / med(tp['cpu']['ctab_fine']):.2f}x).")
        add("")
    add(f"Time of the ensemble part: {elapsed:.0f} s.")
    return "\n".join(out)


# ---------------------------------------------------------------------------------------
# report
def med(v):
    return statistics.median(v)


def report(env, cfg, quick, build_cmd, layout_bad, rhs_rows, traj_rows, kern, ivp, sweep,
           diag, load0, load1):
    cpu, wall, final, h, other = kern
    c_med = med(cpu["C"])
    out = []
    add = out.append
    add(f"Date: {env['date']}  ")
    add(f"Machine: nproc = {env['nproc']}, uname -m = {env['machine']}, CPU = {env['cpu']}, "
        f"numba target CPU = {env['llvm_cpu']}  ")
    add(f"Compiler: {env['gcc']}; `{build_cmd}`  ")
    add(f"Python {env['python']}, numpy {env['numpy']}, numba {env['numba']}, "
        f"scipy {env['scipy']}; numba threading layer: {sweep['layer']}  ")
    add(f"Run: {'--quick' if quick else 'full'}; load average before / after: {load0} / "
        f"{load1}. Shared machine: other processes may take CPU, so absolute numbers are "
        f"noisy; all rows of a table are measured in the same interleaved rounds.")
    add("")
    add(f"### RK4 step of the gear model (omega = {OMEGA}, h = T/ceil(T/{H_MAX}) = {h:.6g})")
    add("")
    add(f"Timer: {TIMER}. Median of {cfg['rounds']} rounds of {cfg['n_time']:,} steps "
        f"(order rotated each round); wall-clock median and CPU min-max shown too. "
        f"Ratio = ns/step / ns/step of the C row (the reference). Other processes used "
        f"{other:.2f} cores on average during these rounds (of {env['nproc']}).")
    add("")
    add("| implementation | ns/step | ratio vs C | wall ns/step | min-max ns/step | "
        "final state vs shipped numba |")
    add("|---|---:|---:|---:|---:|---|")
    rows = [("C: `bench/gear_rk4.c`, gcc -O3 -march=native (reference)", "C"),
            ("C, same file with -DGEAR_INLINE (gear_rhs forced inline)", "C_inline")]
    ran = [k for k, _ in VARIANTS if k in cpu]
    rows += [(dict(VARIANTS)[k], k) for k in ran]
    for label, k in rows:
        m = med(cpu[k])
        d = float(np.max(np.abs(final[k] - final["base"])))
        same = "bitwise identical" if d == 0.0 else f"max diff {d:.1e}"
        add(f"| {label} | {m:.0f} | {m / c_med:.2f} | {med(wall[k]):.0f} | "
            f"{min(cpu[k]):.0f}-{max(cpu[k]):.0f} | {same} |")
    im = med(ivp["cpu"])
    add(f"| scipy solve_ivp RK45 (rtol 1e-6, atol 1e-9), plain-Python RHS (`gear_py.py`) | "
        f"{im:.0f} | {im / c_med:.0f} | {med(ivp['wall']):.0f} | "
        f"{min(ivp['cpu']):.0f}-{max(ivp['cpu']):.0f} | see below |")
    add("")
    add(f"scipy row: CPU time per unit of dimensionless time x h, i.e. the cost of covering "
        f"the span of one RK4 step of size h; median of {cfg['ivp_repeats']} solves from "
        f"PAPER_X0 over t in [0, {ivp['span']:.4g}] ({cfg['ivp_periods']} periods: "
        f"{ivp['nsteps']} accepted steps, {ivp['nfev']} RHS calls). At the end of the span, "
        f"against a DOP853 reference (rtol 1e-11): RK45 is off by {ivp['err_ivp'][0]:.1e}, "
        f"the RK4 of h = {h:.4g} by {ivp['err_rk4'][0]:.1e} (max abs).")
    add("")
    skipped = [k for k, _ in VARIANTS if k not in cpu]
    if skipped:
        add(f"Skipped in --quick (slow to compile): {', '.join(skipped)}.")
        add("")
    base = med(cpu["base"]) / c_med
    best_k = min(ran, key=lambda k: med(cpu[k]))
    add(f"**Target numba <= {TARGET_C}x C: {'MET' if base <= TARGET_C else 'MISSED'}** "
        f"as shipped ({base:.2f}x). Variants: " + ", ".join(
            f"{k} {med(cpu[k]) / c_med:.2f}x" for k in ran if k != "base") +
        f"; C with gear_rhs inlined: {med(cpu['C_inline']) / c_med:.2f}x "
        f"(best numba variant vs inlined C: "
        f"{med(cpu[best_k]) / med(cpu['C_inline']):.2f}x).")
    add("")
    add("### Agreement C vs numba")
    add("")
    add(f"Parameter layout of the C program vs gearmodel/model/layout.py: "
        f"{'identical' if not layout_bad else 'MISMATCH: ' + '; '.join(layout_bad)}.")
    add("")
    add("Right-hand side at 64 random (t in [0, 1e4], x in [-3, 3]^10, omega, noise slots) "
        "per case, max of |a - numba| / (1 + |numba|_inf):")
    add("")
    add("| case | C vs numba | Python (scipy RHS) vs numba |")
    add("|---|---:|---:|")
    for name, dc, dp in rhs_rows:
        add(f"| {name} | {dc:.1e} | {dp:.1e} |")
    add("")
    add("Final state after n RK4 steps from PAPER_X0 (same h, t = t0 + i*h, omega = "
        f"{OMEGA}):")
    add("")
    add("| case | steps | status C / numba | max abs diff | normwise rel diff |")
    add("|---|---:|---|---:|---:|")
    for name, n, cst, nst, d, rel in traj_rows:
        add(f"| {name} | {n:,} | {cst} / {nst} | {d:.2e} | {rel:.2e} |")
    dt = [normwise(final[k], final["C"]) for k in final if k != "C"]
    add(f"| timed runs: every other row vs C | {cfg['n_time']:,} | 0 / 0 | "
        f"{max(d for d, _ in dt):.2e} | {max(r for _, r in dt):.2e} |")
    add("")
    add("### Thread scaling: `gm.bifurcation(GearParams.paper(), np.linspace(0.8, 3.0, 400), "
        f"{sweep['sizes'][0]}, {sweep['sizes'][1]})`")
    add("")
    add(f"One process; every round runs the rows below in order, switching with "
        f"`numba.set_num_threads` ({', '.join(str(c[1]) for c in sweep['configs'])}); "
        f"{cfg['sweep_rounds']} rounds; wall time "
        f"(time.perf_counter); {sweep['steps']:,} RK4 steps per sweep. Speed-up = 1-thread "
        f"time / time, median of the per-round ratios; \"best\" is the ratio of the minimum "
        f"times, which interference can only lengthen (on 1 thread the strided kernel runs "
        f"the rows in the shipped order). CPU use is in cores (CPU s / wall s): our process, "
        f"and every other process on the machine (from /proc/stat) during the same run.")
    add("")
    add("| configuration | wall s (median) | speed-up vs 1 thread | speed-up, best times | "
        "own CPU use | other processes' CPU use |")
    add("|---|---:|---:|---:|---:|---:|")
    for key, _, label, _ in sweep["configs"]:
        w = med([r[0] for r in sweep["runs"][key]])
        u = med([r[1] for r in sweep["runs"][key]])
        o = med([r[2] for r in sweep["runs"][key]])
        sc = sweep["scaling"][key]
        sp_med = f"{med(sc):.2f}" if sc else "1.00"
        sp_best = f"{sweep['best'][key]:.2f}" if sc else "1.00"
        add(f"| {label} | {w:.2f} | {sp_med} | {sp_best} | {u:.2f} | {o:.2f} |")
    add("")
    sp = med(sweep["scaling"]["2"])
    variants = "; ".join(
        f"{k} {med(sweep['scaling'][k]):.2f}x (rounds: "
        f"{', '.join(f'{r:.2f}' for r in sweep['scaling'][k])})"
        for k in sweep["runs"] if k not in ("1", "2"))
    add(f"**Target >= {TARGET_THREADS}x on 2 threads: "
        f"{'MET' if sp >= TARGET_THREADS else 'MISSED'}** as shipped ({sp:.2f}x; rounds: "
        f"{', '.join(f'{r:.2f}' for r in sweep['scaling']['2'])}); variants: {variants}. "
        f"A plain prange over the rows would split them into one contiguous block per "
        f"thread, and a row costs ceil(T/h_max) steps per period: "
        f"{math.ceil(2 * math.pi / 0.8 / H_MAX)} at omega = 0.8 but "
        f"{math.ceil(2 * math.pi / 3.0 / H_MAX)} at omega = 3.0, so the first thread gets "
        f"{1 / sweep['static_bound']:.0%} of the work and the split caps the 2-thread "
        f"speed-up at about {sweep['static_bound']:.2f}x (step-count estimate) even on idle "
        f"cores; gearmodel's sweep kernel therefore strides the rows over the threads and "
        f"integrates thread-private copies (gearmodel/dynamics/_sweep.py), one call per "
        f"Python thread over the GIL-free kernel (unlike a prange, numba caches it on "
        f"disk). Striding alone "
        f"balances the work but makes neighbouring rows run at the same time on different "
        f"threads: their states X[j], X[j + 1] (80 bytes each, updated in place every step) "
        f"share a cache line, and that false sharing eats the gain (2s, CPU use ~2 but "
        f"little faster); integrating a thread-private copy of the state (2p) removes it. "
        f"When other processes use "
        f"CPU during a 2-thread run, the two threads did not have two cores to themselves and "
        f"the ratio understates the scaling.")
    add("")
    add(f"Results bitwise identical across all rows and rounds (1 and 2 threads, shipped and "
        f"variants; np.array_equal with equal_nan=True): **{sweep['identical']}**; statuses "
        f"identical: {sweep['statuses_identical']}; {sweep['n_nan']} of 400 rows diverged.")
    add("")
    add("### Diagnostics of the compiled numba loop (optimised LLVM IR)")
    add("")
    add("| loop | call sites of the rhs in the loop | NRT incref/decref calls in the rhs "
        "| NRT incref/decref call sites in the loop |")
    add("|---|---:|---:|---:|")
    for kind, ncall, rhs_nrt, loop_nrt in diag:
        add(f"| {dict(VARIANTS)[kind]} | {ncall} | {rhs_nrt} | {loop_nrt} |")
    add("")
    add("The shipped kernels call the rhs as a global through a copy that numba does not "
        "inline at the IR level (gearmodel/dynamics/_specialise.py: inlined IR would be "
        "lowered with the loop's floating-point flags, dropping gear_rhs's FMA contraction): "
        "every stage is an out-of-line call (the loop is unrolled/duplicated by LLVM, hence "
        "more call sites than the 4 stages).")
    # what the error model does to reference counting, read from the table's own counts
    other = next((r for r in diag if r[0] == "rhs_other"), None)
    if other is not None and other[2] not in ("0/0", "n/a"):
        add(f"With error_model='{V.OTHER_ERROR_MODEL}' the rhs keeps incref/decref calls "
            f"({other[2]} per call, on its array arguments); error_model="
            f"'{V.SHIPPED_ERROR_MODEL}' removes them.")
    elif other is not None:
        add("The loop is compiled without reference counting (`_nrt=False`), and the rhs "
            "it calls then has no incref/decref calls either, whatever its error model: "
            "the count the error model used to change (3 + 3 per call with 'python') is "
            "zero in both rows, which is why the two time alike.")
    return "\n".join(out)


def run_kernel_part(env, cfg, quick, exe, build_cmd):
    """The RK4 kernel tables and the direct sweep's thread scaling; returns (text,
    failures)."""
    t0 = time.perf_counter()
    load0 = loadavg()
    layout_bad = c_layout(exe["C"])
    log("checks: right-hand side and final states, C vs numba ...")
    rhs_rows = check_rhs(exe)
    traj_rows = check_trajectories(exe, cfg["n_check"], cfg["n_check_var"])
    log("timing the RK4 kernels ...")
    kern = time_kernels(exe, cfg)
    diag = diagnostics()
    log("timing scipy solve_ivp ...")
    ivp = time_ivp(cfg)
    log("timing the parallel sweep (1 vs 2 threads) ...")
    sweep = time_sweep(cfg)
    load1 = loadavg()
    text = ("## RK4 kernel and the direct sweep\n\n" +
            report(env, cfg, quick, build_cmd, layout_bad, rhs_rows, traj_rows, kern, ivp,
                   sweep, diag, load0, load1) +
            f"\n\nTime of this part: {time.perf_counter() - t0:.0f} s.")
    failures = []
    if layout_bad:
        failures.append("C layout differs from gearmodel.model.layout")
    if max(dc for _, dc, _ in rhs_rows) > TOL_RHS:
        failures.append(f"C right-hand side differs from numba by more than {TOL_RHS}")
    if max(dp for _, _, dp in rhs_rows) > TOL_PY:
        failures.append(f"Python right-hand side differs from numba by more than {TOL_PY}")
    for name, n, cst, nst, d, rel in traj_rows:
        if cst != 0 or nst != 0 or rel > TOL_STATE:
            failures.append(f"C vs numba final state ({name}) after {n} steps: rel diff "
                            f"{rel:.2e} > {TOL_STATE}")
    if not sweep["identical"] or not sweep["statuses_identical"]:
        failures.append("sweep results depend on the thread count")
    return text, failures


def run_ensemble_part(env, cfg, quick, exe):
    """The ensemble tables; returns (text, failures)."""
    t0 = time.perf_counter()
    load0 = loadavg()
    log("ensemble: building bench/gear_ensemble.c ...")
    ens_exe = build_ensemble_c()
    layout_bad = c_layout(ens_exe["tab"]["exe"])
    variant = V.EnsembleVariant(_nrt=True) if cfg["ens_variant"] else None
    log("ensemble: agreement and bitwise checks ...")
    chk = check_ensemble(ens_exe, variant, cfg)
    log("ensemble: timing the sweeps (1 thread, interleaved rounds) ...")
    tp = time_ensemble(exe, ens_exe, variant, cfg)
    log("ensemble: thread scaling (1 vs 2 threads) ...")
    thr = time_ens_threads(cfg)
    diag = None
    if cfg["ens_variant"]:
        log("ensemble: IR diagnostics of the block kernel ...")
        diag = ens_diagnostics(variant)
    load1 = loadavg()
    text = report_ensemble(env, cfg, quick, ens_exe, layout_bad, tp, chk, thr, diag, load0,
                           load1, time.perf_counter() - t0)
    failures = []
    if layout_bad:
        failures.append("gear_ensemble.c layout differs from gearmodel.model.layout")
    for label, d, bw, st, tol in chk["rows"]:
        if not st or (d > tol if tol > 0 else not bw):
            failures.append(f"{label}: max diff {d:.2e} (tolerance {tol:g}), statuses "
                            f"equal {st}")
    if not chk["lanes_ok"]:
        failures.append("ensemble results depend on the block fill (lanes) or threads")
    if not thr["identical"]:
        failures.append("ensemble sweep results depend on the thread count")
    for g, *_ in ENS_GRIDS:
        pl = tp["plans"][g]
        # the C equal-N grouping packs blocks differently from the numba plan (blocks of
        # mixed N); both must take the same real steps
        for (key, grouping, gg), cp in tp["c_plans"].items():
            if gg == g and cp[2] != pl["real"]:
                failures.append(f"C block plan ({key}, {g} grid) takes other steps than "
                                f"gearmodel.model.ensemble.Plan: {cp[2]} vs {pl['real']}")
    return text, failures


PART_MARK = "<!-- part: {} -->"


def write_results(parts):
    """Writes bench/RESULTS.md: every part between its markers; a part not run this time
    is kept from the existing file."""
    path = HERE / "RESULTS.md"
    old = path.read_text() if path.exists() else ""
    texts = {}
    for name in ("kernel", "ensemble"):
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
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="short run (< ~1 min), no RESULTS.md")
    ap.add_argument("--no-write", action="store_true", help="do not write bench/RESULTS.md")
    ap.add_argument("--only", choices=("kernel", "ensemble"),
                    help="run only one part: the RK4 kernel tables and the direct sweep's "
                         "thread scaling (kernel), or the ensemble engine (ensemble)")
    args = ap.parse_args(argv)
    cfg = dict(QUICK if args.quick else FULL, only=args.only)
    t_start = time.perf_counter()
    env = environment()
    log(f"gear RK4 benchmark ({'quick' if args.quick else 'full'}"
        f"{', only ' + args.only if args.only else ''}); {env['nproc']} CPUs, "
        f"{env['machine']}, {env['gcc']}")

    exe, build_cmd = build_c()
    parts, failures = {}, []
    if args.only != "ensemble":
        parts["kernel"], f = run_kernel_part(env, cfg, args.quick, exe, build_cmd)
        failures += f
    if args.only != "kernel":
        parts["ensemble"], f = run_ensemble_part(env, cfg, args.quick, exe)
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
