"""The text of bench/RESULTS.md: one function per section of each part (kernel, ensemble),
each returning its lines; ``kernel_part`` and ``ensemble_part`` join them, a blank line
between sections.
"""

import math
from collections import Counter

import numba
import numpy as np

from common import BOUND, H_MAX, OMEGA, TARGET_THREADS, TIMER, fmt_x, med, normwise
from ensemble import (ENS_CHECK, ENS_GRIDS, ENS_LANES_CHECK, LANES, QUIET, TARGET_ENS,
                      TARGET_VS_CSIMD,
                      c_build_of)
from ensemble_c import ENS_BUILDS, ENS_LOOPS
from kernel import TARGET_C, VARIANTS

import variants as V


def lines(*first):
    """Returns (a list of lines starting with `first`, its append)."""
    out = list(first)
    return out, out.append


def fmt_vec(counter):
    if not counter:
        return "**not vectorised**"
    return ", ".join(f"{n} x {b}-byte" for b, n in sorted(counter.items(), reverse=True))


# ---------------------------------------------------------------------------------------
# the kernel part
def kernel_header(env, quick, build_cmd, sweep, load0, load1):
    """Date, machine, compilers and load of the kernel part."""
    out, add = lines()
    add(f"Date: {env['date']}  ")
    add(f"Machine: nproc = {env['nproc']}, uname -m = {env['machine']}, CPU = {env['cpu']}, "
        f"numba target CPU = {env['llvm_cpu']}  ")
    add(f"Compiler: {env['gcc']}; `{build_cmd}`  ")
    add(f"Python {env['python']}, numpy {env['numpy']}, numba {env['numba']}, "
        f"scipy {env['scipy']}; numba threading layer: {sweep['layer']}  ")
    add(f"Run: {'--quick' if quick else 'full'}; load average before / after: {load0} / "
        f"{load1}. Shared machine: other processes may take CPU, so absolute numbers are "
        f"noisy; all rows of a table are measured in the same interleaved rounds.")
    return out


def rk4_table(env, cfg, kern, ivp):
    """The RK4 step table: C, numba as shipped and its variants, scipy."""
    cpu, wall, final, h, other = kern
    c_med = med(cpu["C"])
    out, add = lines(
        f"### RK4 step of the gear model (omega = {OMEGA}, h = T/ceil(T/{H_MAX}) = {h:.6g})", "")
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
    return out


def rk4_notes(cfg, kern, ivp):
    """The scipy row's accuracy, the skipped variants and the target numba <= TARGET_C x C."""
    out, add = lines()
    cpu, h = kern[0], kern[3]
    c_med = med(cpu["C"])
    ran = [k for k, _ in VARIANTS if k in cpu]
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
    return out


def kernel_agreement(cfg, layout_bad, rhs_rows, traj_rows, kern):
    """Layout, right-hand side and final-state agreement of C and numba."""
    final = kern[2]
    out, add = lines("### Agreement C vs numba", "")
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
    return out


def sweep_table(cfg, sweep):
    """Thread-scaling table of the direct sweep, shipped and variants."""
    out, add = lines(
        "### Thread scaling: `gm.bifurcation(GearParams.paper(), np.linspace(0.8, 3.0, 400), "
        f"{sweep['sizes'][0]}, {sweep['sizes'][1]})`", "")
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
    return out


def sweep_verdict(sweep):
    """The target >= TARGET_THREADS x on 2 threads, why the rows are strided, bitwise check."""
    out, add = lines()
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
    return out


def kernel_diagnostics(diag):
    """rhs call sites and NRT reference-count calls of the compiled loops."""
    out, add = lines("### Diagnostics of the compiled numba loop (optimised LLVM IR)", "")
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
    return out


def kernel_part(env, cfg, quick, build_cmd, res, elapsed):
    """Returns the kernel part of RESULTS.md from kernel.measure()'s results."""
    sections = [
        kernel_header(env, quick, build_cmd, res["sweep"], res["load0"], res["load1"]),
        rk4_table(env, cfg, res["kern"], res["ivp"]),
        rk4_notes(cfg, res["kern"], res["ivp"]),
        kernel_agreement(cfg, res["layout_bad"], res["rhs_rows"], res["traj_rows"],
                         res["kern"]),
        sweep_table(cfg, res["sweep"]),
        sweep_verdict(res["sweep"]),
        kernel_diagnostics(res["diag"]),
    ]
    return ("## RK4 kernel and the direct sweep\n\n" +
            "\n\n".join("\n".join(s) for s in sections) +
            f"\n\nTime of this part: {elapsed:.0f} s.")


# ---------------------------------------------------------------------------------------
# the ensemble part
def plan_times(tp):
    """Returns {grid: ms} of building the plan and forcing tables alone."""
    return {g: med(tp["cpu"][f"plan_{g}"]) * tp["plans"][g]["real"] / 1e6
            for g, *_ in ENS_GRIDS}


def ensemble_header(env, cfg, quick, load0, load1):
    """Title, date, compiler and load of the ensemble part."""
    out, add = lines("## Ensemble engine (`gearmodel.model.ensemble`)", "")
    add(f"Date: {env['date']}; run: {'--quick' if quick else 'full'}"
        f"{' (--only ensemble)' if cfg.get('only') == 'ensemble' else ''}; load average "
        f"before / after: {load0} / {load1}; {env['gcc']}; numba {env['numba']} (target "
        f"CPU {env['llvm_cpu']}, threading layer {numba.threading_layer()}).")
    return out


def throughput_text(env, cfg, tp):
    """What the throughput table measures."""
    n_tr, n_pts = tp["sizes"]
    fine, coarse = tp["plans"]["fine"], tp["plans"]["coarse"]
    out, add = lines("### Sweep throughput: ns per RK4 step per omega value (1 thread)", "")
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
    return out


def throughput_table(tp):
    """The throughput table: ns per RK4 step per omega, fills, ratios vs C scalar."""
    out, add = lines()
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
    return out


def throughput_verdict(tp):
    """The plan's share of the sweep and the target ensemble >= TARGET_ENS x C scalar."""
    out, add = lines()
    c_med = med(tp["cpu"]["C"])
    coarse = tp["plans"]["coarse"]
    plan_ms = plan_times(tp)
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
    vs_c = {g: med(tp["cpu"][f"ens_{g}"]) / med(tp["cpu"][f"ctab_{g}"]) for g, *_ in ENS_GRIDS}
    spc = c_med / med(tp["cpu"]["ctab_fine"])
    spv = c_med / med(tp["cpu"]["cmvec1_fine"])
    met8 = all(v >= TARGET_ENS for v in sp.values())
    met_c = all(v <= TARGET_VS_CSIMD for v in vs_c.values())
    add(f"**Target: ensemble sweep per core >= {TARGET_ENS:g}x the scalar C loop with "
        f"per-step forcing, on both grids: {'MET' if met8 else 'MISSED'}** (fine grid "
        f"{sp['fine']:.1f}x, coarse grid {sp['coarse']:.1f}x, where the step fill is "
        f"{coarse['real'] / coarse['computed']:.2f}). For comparison, C SIMD with the same "
        f"tables: {spc:.1f}x; C SIMD with libmvec (consecutive blocks): {spv:.1f}x.")
    add("")
    add(f"**Target: numba ensemble / C SIMD tabulated (ns/step/omega) <= "
        f"{TARGET_VS_CSIMD:g} on both grids: {'MET' if met_c else 'MISSED'}** (fine grid "
        f"{vs_c['fine']:.2f}, coarse grid {vs_c['coarse']:.2f}, where the C build's "
        f"equal-N blocks are mostly padding)" + "".join(
            f"; the {what} variant: "
            f"{med(tp['cpu'][key]) / med(tp['cpu']['ctab_fine']):.2f} on the fine grid"
            for key, what in (("ens_nonrt_fine", "`_nrt=True`"),
                              ("ens_norestrict_fine", "no-restrict"),
                              ("ens_nohint_fine", "no-hints"))
            if key in tp["cpu"]) + ".")
    return out


def c_builds(ens_exe, layout_bad):
    """The C builds, what gcc vectorised and their sin/cos call sites."""
    out, add = lines("### C builds (`bench/gear_ensemble.c`) and what gcc vectorised", "")
    add(f"From gcc's `-fopt-info-vec-optimized` report (bench/_build/gear_ensemble_*.vec.txt): "
        f"the lane loops marked `/* VEC ... */` in the source, \"k x B-byte\" = k inlined "
        f"copies vectorised with B-byte vectors (64 = one zmm = {LANES} doubles). Math "
        f"calls: the sin/cos call sites in the executable (objdump -d). Parameter layout "
        f"of gear_ensemble.c vs gearmodel/model/layout.py: "
        f"{'identical' if not layout_bad else 'MISMATCH: ' + '; '.join(layout_bad)}.")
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
    return out


def ensemble_agreement(chk):
    """Agreement of the ensemble with the direct path and C; bitwise fill/thread checks."""
    out, add = lines("### Agreement", "")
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
    return out


def ensemble_threads_text(cfg, tp, thr):
    """What the thread-scaling table of the ensemble sweeps measures."""
    plan_ms = plan_times(tp)
    out, add = lines("### Thread scaling of the ensemble sweeps (fine grid)", "")
    add(f"One process, `numba.set_num_threads` 1 and 2 alternating in every round; "
        f"{cfg['ens_thr_rounds']} rounds; wall time. Speed-up = 1-thread / 2-thread "
        f"wall time, median of the per-round ratios; \"best\" = ratio of the minimum "
        f"times; \"quiet rounds\" = rounds in which other processes used < {QUIET} "
        f"cores during both runs. Each sweep includes its serial part: the plan and "
        f"forcing tables (~{plan_ms['fine']:.0f} ms, above). Load average before / after: "
        f"{thr['load'][0]} / "
        f"{thr['load'][1]}. **On a shared 2-core machine the 2-thread speed-up is only "
        f"meaningful in quiet rounds**: when another process takes a core, the two "
        f"threads do not have two cores.")
    return out


def ensemble_threads_table(cfg, thr):
    """Thread-scaling table of the ensemble sweeps and the target >= TARGET_THREADS x."""
    out, add = lines()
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
    add("")
    add(serial_fraction_text(thr))
    if cfg["ens_thr_lyap"] is None:
        add("")
        add("The Lyapunov sweep is skipped in --quick: its parallel kernel takes "
            "~20-30 s to compile.")
    return out


def ensemble_partition(part):
    """The table of what the API's split of a sweep into blocks costs (counted, not timed)."""
    out, add = lines("### What the split into blocks costs (counted, not timed)", "")
    add("The API runs a sweep's frequencies block after block (Ctrl-C, progress bars), "
        "and each call packs its own frequencies into lane blocks of one N where it can: a "
        "call ends with part-filled blocks, and its last blocks run on one thread. "
        "Lane-steps = every lane of every lane block of every call times its steps "
        "(1e6); wall on 2 ideal cores in the same unit (a call over one lane block runs "
        "alone, a longer one lasts as long as its busiest thread's strided share). "
        "Deterministic: `bench/ensemble.partition_work`.")
    add("")
    add("| sweep | split | lane-steps (1e6) | vs one call | wall on 2 ideal cores (1e6) "
        "| speed-up bound on 2 threads |")
    add("|---|---|---:|---:|---:|---:|")
    for label, rows in part:
        one = rows[-1][1]
        for split, work, wall in rows:
            add(f"| {label} | {split} | {work:.1f} | {work / one:.3f} | {wall:.1f} | "
                f"{work / wall:.2f} |")
    return out


def _over_machine(thr, k, machine):
    """Median over the rounds of sweep k's 2-thread speed-up / the machine's scaling."""
    one, two = thr["runs"][(k, 1)], thr["runs"][(k, max(thr["threads"]))]
    return med([(a[0] / b[0]) / x for a, b, x in zip(one, two, machine)])


def serial_fraction_text(thr):
    """The serial fraction of each sweep (Amdahl) and the speed-up of its threaded part."""
    parts = []
    for k, label in thr["kinds"]:
        one, two = thr["runs"][(k, 1)], thr["runs"][(k, max(thr["threads"]))]
        if len(one[0]) < 4 or max(thr["threads"]) == 1:
            continue
        f = med([(w - inside) / w for w, _, _, inside in one])
        par = med([a[3] / b[3] for a, b in zip(one, two) if b[3] > 0])
        bound = 1.0 / (f + (1.0 - f) / 2.0)
        parts.append(f"{k}: serial fraction {100 * f:.1f}% of the 1-thread time "
                     f"(Amdahl bound on 2 threads {bound:.2f}x), the threaded kernels "
                     f"alone {par:.2f}x")
    machine = thr.get("machine") or []
    if machine:
        m = [2 * a / b for a, b in machine]
        parts.append(f"the machine itself: two scalar C runs at once "
                     f"(`bench/gear_rk4.c`, independent processes) against one alone, in the "
                     f"same rounds, {med(m):.2f}x (rounds: "
                     f"{', '.join(f'{x:.2f}' for x in m)}), about the most a 2-thread sweep can "
                     f"show in those rounds; each sweep's speed-up over the machine's, "
                     f"round by round (median): " + ", ".join(
                         f"{k} {_over_machine(thr, k, m):.2f}" for k, _ in thr["kinds"]))
    return ("**Serial part** (wall time outside the threaded block kernels: validation, "
            "the plan and forcing tables, the API's first lane block, which runs on the "
            "calling thread so that Ctrl-C can stop a compilation, and the result "
            "objects; medians over the rounds): " + "; ".join(parts) + ". What the "
            "threaded part loses beyond that is the tail of each call (its last blocks "
            "on one thread) and the machine (two cores' clock against one's).")


def ensemble_why_slower(tp, diag):
    """NRT call sites of the block kernel's time loop and what they cost."""
    out, add = lines("### Where the numba ensemble stands against the C SIMD build", "")
    add("| kernel | NRT_incref / NRT_decref call sites in the time loop | NRT_incref "
        "calls in the loop header (run every step) | basic blocks in the loop |")
    add("|---|---:|---:|---:|")
    for label, r in diag:
        add(f"| {label} | {r[0]} / {r[1]} | {r[2]} | {r[3]} |" if r else
            f"| {label} | n/a | n/a | n/a |")
    add("")
    ratio_v = (med(tp["cpu"]["ens_nonrt_fine"]) / med(tp["cpu"]["ens_fine"])
               if "ens_nonrt_fine" in tp["cpu"] else float("nan"))
    nohint = (med(tp["cpu"]["ens_nohint_fine"]) / med(tp["cpu"]["ens_fine"])
              if "ens_nohint_fine" in tp["cpu"] else float("nan"))
    norestrict = (med(tp["cpu"]["ens_norestrict_fine"]) / med(tp["cpu"]["ens_fine"])
                  if "ens_norestrict_fine" in tp["cpu"] else float("nan"))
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
        f"faster here. The rest is code generation, which the package steers itself "
        f"(`gearmodel.dynamics.simd`) and checks in the optimised IR "
        f"(tests/dynamics/test_simd.py): "
        f"(1) the block kernels carry the function attribute "
        f"`\"prefer-vector-width\"=\"512\"` (what `-mprefer-vector-width=512` sets in "
        f"C; LLVM's tuning for this CPU prefers 256-bit vectors), over lane buffers that "
        f"start on 64-byte boundaries; (2) `restrict_arrays` gives the data pointers of "
        f"the kernels' array arguments LLVM's `noalias` (C's `restrict`), so the lane "
        f"loops carry no run-time overlap checks: without it (the no-restrict variant) "
        f"the ensemble is {norestrict:.2f}x slower; without both (the no-hints variant) "
        f"{nohint:.2f}x, all bitwise identical. The lane loops themselves are written "
        f"for the vectoriser: their trip count is a run-time value bounded by 8 "
        f"(`min(n, LANES)`: a literal 8 is unrolled into scalar code, an unbounded one "
        f"is vectorised for 32 lanes and falls back to a 4-wide remainder), lanes are "
        f"the outer loop and the ten components the inner one in the RK4 stage updates "
        f"and the divergence screen (one 512-bit iteration does all ten, the running "
        f"maxima stay in registers), and the forcing slot is a view, so its indices are "
        f"provably non-negative and need no wrap-around select (the copy of a uniform "
        f"block's forcing to its lanes is then seven broadcast stores). "
        f"The forcing is gathered once per half-step a step ahead (a ring of six "
        f"slots), and once per block when its lanes share N; in blocks of mixed N it is "
        f"gathered lane by lane, scalar, which is most of the coarse grid's extra cost "
        f"per lane-step. For scale, the C build with numba's old handicaps (256-bit "
        f"vectors, run-time lane count, no restrict: \"built like numba's code\") is "
        f"{med(tp['cpu']['ctab_numba_fine']) / med(tp['cpu']['ctab_fine']):.2f}x slower "
        f"than the reference C build (256-bit alone: "
        f"{med(tp['cpu']['ctab256_fine']) / med(tp['cpu']['ctab_fine']):.2f}x).")
    return out


def ensemble_pair(pair):
    """Returns the lines on a diagram and its exponent curve from one run of the lanes."""
    ntr, npt, lt, lp = pair["sizes"]
    two, one = np.median(pair["two"]), np.median(pair["one"])
    return [
        "### A diagram and its exponents from one run",
        "",
        f"A map row's sweeps on the fine grid ({pair['n']} frequencies, 1 thread, CPU time, "
        f"median of {len(pair['two'])} alternating rounds): `gm.bifurcation(..., {ntr}, "
        f"{npt})` then `gm.lyapunov_curve(..., {lt}, {lp})` take {two:.2f} s; "
        f"`gm.bifurcation_and_lyapunov(..., {ntr}, {npt}, {lt}, {lp})`, whose exponent "
        f"reuses the diagram's trajectory as its fiducial, {one:.2f} s "
        f"(**{two / one:.2f}x**; {ntr + npt + lt + 2 * lp} against "
        f"{max(ntr + npt, lt + lp) + lp} trajectory-periods per frequency, "
        f"{(ntr + npt + lt + 2 * lp) / (max(ntr + npt, lt + lp) + lp):.2f}x). "
        f"Results bitwise those of the two calls: **{pair['identical']}**."]


def ensemble_part(env, cfg, quick, res):
    """Returns the ensemble part of RESULTS.md from ensemble.measure()'s results."""
    tp = res["tp"]
    sections = [
        ensemble_header(env, cfg, quick, res["load0"], res["load1"]),
        throughput_text(env, cfg, tp),
        throughput_table(tp),
        throughput_verdict(tp),
        c_builds(res["ens_exe"], res["layout_bad"]),
        ensemble_agreement(res["chk"]),
    ]
    if res["thr"] is not None:
        sections.append(ensemble_threads_text(cfg, tp, res["thr"]))
        sections.append(ensemble_threads_table(cfg, res["thr"]))
    sections.append(ensemble_pair(res["pair"]))
    sections.append(ensemble_partition(res["part"]))
    if res["diag"]:
        sections.append(ensemble_why_slower(tp, res["diag"]))
    sections.append([f"Time of the ensemble part: {res['elapsed']:.0f} s."])
    return "\n\n".join("\n".join(s) for s in sections)


# ---------------------------------------------------------------------------------------
# the perturbed part
def perturbed_part(env, cfg, quick, res):
    """Returns the perturbed part of RESULTS.md from perturbed.measure()'s results."""
    ns, t = res["ns"], res["threads"]
    out, add = lines("## Lanes with the forcing per lane (`gearmodel.model.perturbed_lanes`)",
                     "")
    add(f"Date: {env['date']}; run: {'--quick' if quick else 'full'}. The chapter-5 case "
        f"(figure 48: every section-3.4 perturbation, sd of delta_F* 0.12, noise drawn "
        f"every step), {res['n_om']} frequencies in [1.0, 3.1], {res['ntr']} transient "
        f"periods and {res['npts']} section points, `gm.bifurcation(..., engine=...)`; "
        f"wall time per RK4 step and frequency, median of {res['rounds']} interleaved "
        f"rounds (order rotated each round). Other processes used {res['other']:.2f} "
        f"cores on average.")
    add("")
    add("| threads | direct path (ns/step) | lanes (ns/step) | lanes vs direct |")
    add("|---:|---:|---:|---:|")
    for k in t:
        d, e = ns[("direct", k)], ns[("ensemble", k)]
        add(f"| {k} | {d:.0f} | {e:.0f} | {d / e:.2f}x |")
    noise = ns[("noise", 1)]
    add("")
    add(f"Drawing the noise alone (the same `Perturbation` sources, 2 048 steps per "
        f"call, one thread): **{noise:.0f} ns per step**, {noise / ns[('ensemble', 1)]:.0%} "
        f"of the lanes' one-thread time and {noise / ns[('direct', 1)]:.0%} of the direct "
        f"path's: ten Gaussian draws per step (numpy's ziggurat on PCG64, the seeded "
        f"stream the results depend on), which no engine can skip. The lanes' stepping "
        f"costs the rest, {ns[('ensemble', 1)] - noise:.0f} ns per step, against "
        f"{ns[('direct', 1)] - noise:.0f} ns on the direct path.")
    add("")
    nd, ne = ns[("nearest-direct", 1)], ns[("nearest-ensemble", 1)]
    add(f"The nearest-step sweep of chapter 6 (`GearParams.paper(sampling=\"nearest\")`: "
        f"unperturbed, h = 0.05 and the step nearest to each kT, which the tables cannot "
        f"run) on the same frequencies, a diagram and an exponent curve of "
        f"{res['ntr']} + {res['npts']} periods each, one thread: **{nd:.0f} ns per step "
        f"on the direct path, {ne:.0f} on the lanes ({nd / ne:.1f}x)**. After the sweep "
        f"{res['near_close']} of {res['n_om']} diagrams' points agree within 1e-8; the "
        f"exponents differ by at most {res['near_lam']:.1e}; divergence flags equal: "
        f"{res['near_status']}.")
    add("")
    add(f"The lanes' sine and cosine (`gearmodel.dynamics.vmath.sincos`, vectorised): "
        f"{res['trig']['sincos']:.1f} ns per (sin, cos) pair in a loop over 10^6 "
        f"arguments in [-3e4, 3e4], against {res['trig']['libm']:.1f} ns for libm's "
        f"`math.sin` and `math.cos` ({res['trig']['libm'] / res['trig']['sincos']:.0f}x).")
    add("")
    add(f"Checks: the lanes' results bitwise the same on {' and '.join(map(str, t))} "
        f"thread(s): **{res['threads_bitwise']}**; after one mesh period they differ from "
        f"the direct path by {res['one_period']:.1e} (check: < 1e-13); after the whole "
        f"sweep {res['close']} of {res['n_om']} frequencies are within 1e-8 of the direct "
        f"path (the others are sensitive orbits, where the rounding differences grow).")
    return "\n".join(out)
