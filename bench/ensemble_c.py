"""The C SIMD references of the ensemble part: ``gear_ensemble.c`` built four ways
(``ENS_BUILDS``), what gcc vectorised (its ``-fopt-info-vec-optimized`` report on the lane
loops marked ``/* VEC name */``), the sin/cos call sites of each executable (objdump), and
``ens_c``, which runs a sweep of the program's ``section`` mode.
"""

import re
import shutil
import subprocess
import sys
from collections import Counter

import numpy as np

from common import BOUND, BUILD, H_MAX, HERE, c_call, gcc_or_exit, numbers
import gearmodel as gm

ENS_SRC = HERE / "gear_ensemble.c"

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
    gcc = gcc_or_exit("the C references")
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
