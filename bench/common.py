"""What every part of the benchmark shares: paths and numba's cache directory, constants of
the runs, logging, the machine's environment and load, timing helpers, and the scalar C
reference ``gear_rk4.c`` (build, layout check, runs).

Import this module before numba: it points ``NUMBA_CACHE_DIR`` at ``bench/_build/`` unless it
is already set, so the benchmark writes nothing outside ``bench/``.
"""

import datetime
import math
import os
import platform
import shutil
import statistics
import subprocess
import sys
import time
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
from gearmodel.model import layout as L  # noqa: E402

OMEGA = 1.5           # mesh frequency of the single-trajectory benchmark
H_MAX = 0.05
BOUND = 1e6
C_SRC = HERE / "gear_rk4.c"
TIMER = "time.process_time (CPU time of the process; C: CLOCK_PROCESS_CPUTIME_ID)"
TARGET_THREADS = 1.8  # speed-up on 2 threads
NOISE = np.zeros((0, 1))  # no noise samples


_T0 = time.perf_counter()


def log(msg="", stamp=True):
    if stamp and msg:
        msg = f"[{time.perf_counter() - _T0:5.1f} s] {msg}"
    print(msg, flush=True)


# ---------------------------------------------------------------------------------------
# environment and load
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


class OtherLoad:
    """CPU use of the other processes over a stretch of rounds: created at its start,
    ``cores()`` at its end returns their average use in cores (machine-wide busy time
    minus this process's and its children's, per wall second)."""

    def __init__(self):
        self.own0 = self._own()
        self.busy0 = machine_busy()
        self.wall0 = time.perf_counter()

    @staticmethod
    def _own():
        t = os.times()
        return t.user + t.system + t.children_user + t.children_system

    def cores(self):
        own = self._own() - self.own0
        return max(0.0, machine_busy() - self.busy0 - own) / (time.perf_counter() -
                                                              self.wall0)


def timed_wall(fn):
    """Returns (fn(), (wall s, own CPU use in cores, other processes' CPU use in cores))
    of one call."""
    b0, c0, w0 = machine_busy(), time.process_time(), time.perf_counter()
    res = fn()
    b1, c1, w1 = machine_busy(), time.process_time(), time.perf_counter()
    return res, (w1 - w0, (c1 - c0) / (w1 - w0), max(0.0, (b1 - b0) - (c1 - c0)) / (w1 - w0))


def timed_cpu(fn):
    """Returns (fn(), CPU s, wall s) of one call."""
    c0, w0 = time.process_time(), time.perf_counter()
    res = fn()
    c1, w1 = time.process_time(), time.perf_counter()
    return res, c1 - c0, w1 - w0


def rotated(keys, r):
    """The order of round r: keys rotated by r."""
    return keys[r % len(keys):] + keys[:r % len(keys)]


# ---------------------------------------------------------------------------------------
# numbers
def med(v):
    return statistics.median(v)


def step_of(omega):
    T = 2.0 * math.pi / omega
    n = math.ceil(T / H_MAX)
    return T, n, T / n


def normwise(a, b):
    """Returns (max |a - b|, max |a - b| / max |b|)."""
    d = float(np.max(np.abs(a - b)))
    return d, d / max(float(np.max(np.abs(b))), 1e-300)


def maxdiff(a, b):
    """Returns (max |a - b| over finite entries, NaN patterns equal)."""
    same_nan = bool(np.array_equal(np.isnan(a), np.isnan(b)))
    ok = ~(np.isnan(a) | np.isnan(b))
    return (float(np.max(np.abs(a[ok] - b[ok]))) if ok.any() else 0.0), same_nan


def solve_rk45(fun, span):
    """scipy's RK45 from PAPER_X0 over [0, span] at the benchmark's tolerances (rtol 1e-6,
    atol 1e-9)."""
    return solve_ivp(fun, (0.0, span), gm.PAPER_X0.copy(), method="RK45", rtol=1e-6,
                     atol=1e-9)


def fmt_x(v):
    return f"{v:.1f}" if v >= 1.0 else f"{v:.3f}"


# ---------------------------------------------------------------------------------------
# the C programs: build helpers, calls, and the scalar reference gear_rk4.c
def gcc_or_exit(what):
    gcc = shutil.which("gcc")
    if gcc is None:
        sys.exit(f"gcc not found: {what} needs gcc")
    BUILD.mkdir(exist_ok=True)
    return gcc


def build_c():
    """Returns ({"C": exe, "C_inline": exe}, build command) built into bench/_build/."""
    gcc = gcc_or_exit("the C reference")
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
