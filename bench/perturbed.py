"""The lanes with the forcing per lane (gearmodel.model.perturbed_lanes) against the direct
path, side by side in one run: the perturbed sweep of chapter 5, with what the noise costs
alone, and the unperturbed nearest-step sweep (sections and exponents) of chapter 6; the
lanes' sincos against libm's sin and cos.

    measure(cfg)   -> dict of timings and checks
    failures(res)  -> the checks that failed (bitwise thread independence, one-period
                      agreement with the direct path)
"""

import math
import time

import numba
import numpy as np
from numba import njit

from common import OtherLoad, log, med, rotated

import gearmodel as gm
from gearmodel.dynamics import step_sizes
from gearmodel.dynamics.vmath import sincos
from gearmodel.model.perturbation import Perturbation

#: the book's chapter-5 case (figure 48): every section-3.4 perturbation, sd of delta_F* 0.12
PARAMS = gm.GearParams.paper_perturbed(sigma_F=0.12)
SEED = 20240611
#: the numerics chapter's nearest-step case: h = 0.05, the step nearest to each kT
NEAREST = gm.GearParams.paper(sampling="nearest")


@njit(cache=True, error_model="numpy")
def _lanes_sincos(x, s, c):
    for i in range(x.size):
        a, b = sincos(x[i])
        s[i] = a
        c[i] = b


@njit(cache=True, error_model="numpy")
def _libm_sincos(x, s, c):
    for i in range(x.size):
        s[i] = math.sin(x[i])
        c[i] = math.cos(x[i])


def _sweep(engine, om, ntr, npts):
    return gm.bifurcation(PARAMS, om, ntr, npts, seed=SEED, engine=engine)


def _nearest(engine, om, ntr, npts):
    """The nearest-step sweep: a diagram and an exponent curve (ntr + npts periods each)."""
    b = gm.bifurcation(NEAREST, om, ntr, npts, engine=engine)
    c = gm.lyapunov_curve(NEAREST, om, ntr, npts, engine=engine)
    return b.points, c.lam


def _noise_only(om, ntr, npts, seg=2048):
    """Draws every frequency's noise for the sweep, as the lanes do, and nothing else."""
    H, N = step_sizes(2.0 * np.pi / om, 0.05)
    kids = np.random.SeedSequence(SEED).spawn(om.size)
    buf = np.empty((seg, 11))
    for h, n, s, w in zip(H, N, kids, om):
        src = Perturbation(PARAMS, h, s, omega=w)
        need = int((ntr + npts - 1) * n)
        for a in range(0, need, seg):
            b = min(a + seg, need)
            src.fill(a, b, buf[:b - a])


def measure(cfg):
    """Returns the perturbed part's measurements under ``cfg["pert"]`` = (frequencies,
    n_transient, n_points, rounds)."""
    n_om, ntr, npts, rounds = cfg["pert"]
    om = np.linspace(1.0, 3.1, n_om)
    N = step_sizes(2.0 * np.pi / om, 0.05)[1]
    steps = float(np.sum((ntr + npts) * N))
    noise_steps = float(np.sum((ntr + npts - 1) * N))
    old = numba.get_num_threads()
    threads = sorted({1, min(2, old)})
    log(f"perturbed: warming both engines ({n_om} frequencies, {ntr} + {npts} periods)")
    for e in ("direct", "ensemble"):
        _sweep(e, om[:4], 2, 2)
        _nearest(e, om[:4], 2, 2)
    # the nearest-step sweep: steps of h = 0.05, the section's and the exponent's
    # (two trajectories after the transient)
    per = 2.0 * np.pi / om / 0.05
    near_steps = float(np.sum((ntr + npts) * per + (ntr + 2 * npts) * per))
    x = np.random.default_rng(0).uniform(-3e4, 3e4, 1_000_000)
    s, c = np.empty_like(x), np.empty_like(x)
    _lanes_sincos(x, s, c)
    _libm_sincos(x, s, c)
    keys = [(e, t) for t in threads for e in ("direct", "ensemble")] + [("noise", 1)]
    keys += [("nearest-" + e, 1) for e in ("direct", "ensemble")]
    times = {k: [] for k in keys}
    results = {}
    load = OtherLoad()
    try:
        for r in range(rounds):
            for key in rotated(keys, r):
                numba.set_num_threads(key[1])
                t0 = time.perf_counter()
                if key[0] == "noise":
                    _noise_only(om, ntr, npts)
                elif key[0].startswith("nearest-"):
                    results[key] = _nearest(key[0][8:], om, ntr, npts)
                else:
                    results[key] = _sweep(key[0], om, ntr, npts).points
                times[key].append(time.perf_counter() - t0)
    finally:
        numba.set_num_threads(old)
    other = load.cores()
    trig = {}
    for name, fn in (("sincos", _lanes_sincos), ("libm", _libm_sincos)):
        v = []
        for _ in range(5):
            t0 = time.perf_counter()
            fn(x, s, c)
            v.append(time.perf_counter() - t0)
        trig[name] = med(v) / x.size * 1e9
    one_d = gm.bifurcation(PARAMS, om, 0, 2, seed=SEED, engine="direct").points[:, 1]
    one_e = gm.bifurcation(PARAMS, om, 0, 2, seed=SEED, engine="ensemble").points[:, 1]
    lanes = [results[("ensemble", t)] for t in threads]
    per_step = {"noise": noise_steps, "nearest-direct": near_steps,
                "nearest-ensemble": near_steps}
    ns = {k: med(v) / per_step.get(k[0], steps) * 1e9 for k, v in times.items()}
    nd, ne = results[("nearest-direct", 1)], results[("nearest-ensemble", 1)]
    near_close = np.nanmax(np.abs(nd[0] - ne[0]), axis=(1, 2)) <= 1e-8
    d, e = results[("direct", 1)], results[("ensemble", 1)]
    close = np.nanmax(np.abs(d - e), axis=(1, 2)) <= 1e-8
    return dict(n_om=n_om, ntr=ntr, npts=npts, rounds=rounds, threads=threads, ns=ns,
                trig=trig, other=other,
                threads_bitwise=all(np.array_equal(a, lanes[0], equal_nan=True)
                                    for a in lanes),
                one_period=float(np.max(np.abs(one_d - one_e))),
                close=int(close.sum()), near_close=int(near_close.sum()),
                near_lam=float(np.nanmax(np.abs(nd[1] - ne[1]))),
                near_status=bool(np.array_equal(np.isnan(nd[1]), np.isnan(ne[1]))))


def failures(res):
    """Returns the failed checks of :func:`measure`'s result, as strings."""
    out = []
    if not res["threads_bitwise"]:
        out.append("perturbed lanes depend on the thread count")
    if not res["near_status"]:
        out.append("nearest-step exponents: the lanes diverge where the direct path does "
                   "not, or the reverse")
    if not res["one_period"] < 1e-13:
        out.append(f"perturbed lanes differ from the direct path by {res['one_period']:.1e} "
                   "after one mesh period")
    return out
