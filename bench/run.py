#!/usr/bin/env python
"""Side-by-side benchmark of the gear model's RK4 kernel: numba vs C vs scipy, plus the
thread scaling of the parallel bifurcation sweep. See bench/README.md.

    python bench/run.py            # full run (~1.5-3 min), writes bench/RESULTS.md
    python bench/run.py --quick    # short run (< ~40 s), writes nothing

Exit status 1 if a correctness check fails (C/numba layout, right-hand side or final-state
disagreement, thread-count dependence of the sweep); missed speed targets are reported,
not fatal.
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
from gearmodel import layout as L  # noqa: E402
from gearmodel.dynamics import _rk4  # noqa: E402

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
            sweeps=("1", "2", "2s", "2p"))
# --quick skips the variants that are slow to compile (~10 s each for the IR-inlined loops)
QUICK = dict(n_time=200_000, rounds=3, n_check=100_000, n_check_var=20_000,
             ivp_periods=10, ivp_repeats=2, sweep=(15, 5), sweep_rounds=2,
             variants=("base", "rhs_other"), sweeps=("1", "2", "2s", "2p"))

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
    """Returns a list of mismatches between the C layout and gearmodel.layout."""
    bad = []
    for ln in c_call(exe, "layout"):
        name, idx = ln.split()
        py = getattr(L, name, None)
        if py != int(idx):
            bad.append(f"{name}: C {idx}, gearmodel.layout {py}")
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
        return lambda x, n: _rk4._advance(gm.gear_rhs, x, p, 0.0, h, 0, n, NOISE, L.NOISE0,
                                          BOUND, w)
    if kind == "rhs_other":
        return lambda x, n: V.advance_copy(V.rhs_other_errors, x, p, 0.0, h, 0, n, NOISE,
                                           L.NOISE0, BOUND, w)
    if kind == "global":
        adv = V.make_global_advance(gm.gear_rhs)
    elif kind == "global_numpy_errors":
        adv = V.make_global_advance(gm.gear_rhs, error_model="numpy")
    else:
        raise ValueError(kind)
    return lambda x, n: adv(x, p, 0.0, h, 0, n, NOISE, L.NOISE0, BOUND, w)


LOOP_ERROR_MODEL = V.error_model(_rk4._advance)
VARIANTS = [
    ("base", f"numba: gearmodel `_advance(gear_rhs, ...)` as shipped (gear_rhs "
             f"error_model='{V.SHIPPED_ERROR_MODEL}')"),
    ("rhs_other", f"numba variant: gear_rhs with error_model='{V.OTHER_ERROR_MODEL}' "
                  f"(first-class, loop as shipped)"),
    ("global", f"numba variant: RK4 loop calls gear_rhs as a global (IR-inlined; loop "
               f"error_model='{LOOP_ERROR_MODEL}')"),
]
if LOOP_ERROR_MODEL != "numpy":
    VARIANTS.append(("global_numpy_errors",
                     "numba variant: global gear_rhs + error_model='numpy' loop"))


def llvm_functions(dispatcher):
    """Returns {demangled-prefix: body} of the optimised LLVM module of dispatcher's last
    compiled signature (prefix = the dotted path encoded after _ZN, e.g.
    'gearmodel.gear.gear_rhs')."""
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
    specs = [("base", _rk4._advance, "gearmodel.dynamics._rk4._advance", "gear_rhs"),
             ("rhs_other", V.advance_copy, "gearmodel.dynamics._rk4.advance_copy",
              V.RHS_OTHER_NAME)]
    for kind, disp, loop_name, rhs_name in specs:
        funcs = llvm_functions(disp)
        loop = funcs.get(loop_name)
        rhs = next((v for k, v in funcs.items() if k.endswith("." + rhs_name)), None)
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
        return pts, tuple(_rk4.STATUS_NAMES[int(v)] for v in st)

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
    add(f"Parameter layout of the C program vs gearmodel/layout.py: "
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
        f"integrates thread-private copies (gearmodel/dynamics/_sweep.py). Striding alone "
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
    add("The rhs is a first-class argument, so numba's `inline='always'` does not apply: "
        "every stage is an out-of-line call (the loop is unrolled/duplicated by LLVM, hence "
        "more call sites than the 4 stages). With the default error_model='python' the rhs "
        "keeps an incref/decref pair per array argument (3 + 3 atomic operations per call, "
        "24 per step); error_model='numpy' removes them.")
    return "\n".join(out)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="short run (< ~40 s), no RESULTS.md")
    ap.add_argument("--no-write", action="store_true", help="do not write bench/RESULTS.md")
    args = ap.parse_args(argv)
    cfg = QUICK if args.quick else FULL
    t_start = time.perf_counter()
    load0 = loadavg()
    env = environment()
    log(f"gear RK4 benchmark ({'quick' if args.quick else 'full'}); {env['nproc']} CPUs, "
        f"{env['machine']}, {env['gcc']}")

    exe, build_cmd = build_c()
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

    text = report(env, cfg, args.quick, build_cmd, layout_bad, rhs_rows, traj_rows, kern,
                  ivp, sweep, diag, load0, load1)
    log("")
    log(text, stamp=False)
    elapsed = time.perf_counter() - t_start
    log("")
    log(f"total benchmark time: {elapsed:.0f} s")

    failures = []
    if layout_bad:
        failures.append("C layout differs from gearmodel.layout")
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
    if failures:
        log("CHECKS FAILED: " + "; ".join(failures))

    if not args.quick and not args.no_write:
        header = ("# Benchmark results\n\nLast full run of `python bench/run.py` "
                  "(see README.md for what each row means).\n\n")
        (HERE / "RESULTS.md").write_text(header + text + "\n\nTotal benchmark time: "
                                         f"{elapsed:.0f} s.\n")
        log(f"wrote {HERE / 'RESULTS.md'}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
