"""Sweeps on lanes of frequencies with the forcing evaluated per lane: the perturbed
models, nearest-step sampling, non-integer tooth numbers and exponents renormalised over
several periods, everything the tabulated lanes (:mod:`gearmodel.model.ensemble`) cannot
run.

The tabulated lanes read the forcing from tables over the mesh phase ``pi q / N``. Here
the phase is off that grid: the random perturbations of section 3.4
(:mod:`gearmodel.model.perturbation`) change ``w`` in every step and its integral ``phi``
shifts the phase; nearest-step sampling (``GearParams.sampling``) steps by ``h_max``, which
divides no period; with non-integer tooth numbers the eccentric angle ``theta / z`` has no
finite period. So every lane evaluates its forcing at its own stage times, as the direct
path does: ``theta = (w + d_w) t + phi`` at ``t = i h``, ``i h + h / 2`` and ``i h + h``
(stages 2 and 3 share their time), with the sines and cosines of
:func:`gearmodel.dynamics.vmath.sincos` (straight-line arithmetic that LLVM vectorises
over the lanes; libm's one-value calls would keep the loops scalar and cost more than the
whole step). The damping, stiffness, load and frequency perturbations of each lane enter
its parameters once per step (zeros for an unperturbed model). Friction, when on, is
evaluated lane by lane with :func:`gearmodel.model.gear.friction_coefficient`. Sections
are taken at the direct path's sample steps (:func:`samples`); the exponents follow its
Benettin schedule (:func:`max_lyapunov`).

Noise. Frequency j draws from the same :class:`~gearmodel.model.perturbation.Perturbation`
(child j of the run's ``SeedSequence``) as on the direct path, in order, segment by
segment, outside the kernel (the thread body is Python; numpy's generators release the GIL
while they draw). The draws are therefore the same numbers whatever the block fill, the
segment length and the thread count, and a lane's results are bitwise independent of
them. A padded lane (a block holding fewer frequencies than :data:`~ensemble.LANES`) copies
the noise of the lane it repeats; the fiducial and the companion of an exponent read the
same rows.

Differences from the direct path: ``sincos`` instead of libm (within 2 ulp), and no FMA
contraction (as on the tabulated lanes). Results agree with the direct path to rounding
over a few periods, and over hundreds on attracting orbits (tests/model); elsewhere the
trajectories, like any sensitive ones, separate, and chapter 7 of the book compares the
section spread chapter 5 reads. For perturbed models drawing the noise, not stepping, is
then most of the cost (bench/).
"""

import math

import numpy as np
from numba import njit

from . import layout as L
from ..dynamics import OK, prefer_wide_vectors, restrict_arrays, sincos, step_sizes, strided
from ..dynamics.noise import segments
from .ensemble import (DONE, LANES, _check, _dz, _lanes, _padded, _renormalise, _states,
                       _trial, _update)
from .gear import friction_coefficient

L8 = LANES
#: noise rows per segment and lane (2 048 steps: 180 kB per lane, drawn in one call)
SEGMENT = 2048

# rows of the per-lane constant buffer A: frequency and step
A_W, A_H = range(2)
NA = 2
# rows of the per-step buffer Q: the perturbed damping ratios, load, eccentric and
# transmission-error amplitudes, frequency, phase offset and stiffness ratio of each lane
(Q_GPY, Q_GPX, Q_GGY, Q_GGX, Q_GH1, Q_GH2, Q_GH3, Q_DF, Q_A1S, Q_A1C, Q_A2R, Q_AER, Q_W,
 Q_PHI, Q_EPS) = range(15)
NQ = 15
# rows of one stage's forcing in F (three stage times per step: slots 0, 1, 2), with the
# lane's time and mesh phase (read by the friction)
F_ETA, F_MU, F_STH, F_S1, F_C1, F_S2, F_C2, F_T, F_TH = range(9)
NF = 9
# rows of the integer buffer I. Sections: next sample step, samples taken. Exponents:
# the companion's first step, the lane's last step + 1, the renormalisation interval, the
# step after which the next renormalisation falls
I_NEXT, I_K = range(2)
I_ACC, I_STOP, I_R, I_REN = range(4)
NI = 4
# noise columns (Perturbation's order: SIGMA_FIELDS, then phi)
_D = L.NOISE0


@njit(cache=True, error_model="numpy")
def _setup(js, Ws, Hs, X0, A, X, st):
    """Loads the block's lanes (frequency indices ``js``): frequency, step, the initial
    state; statuses OK."""
    for l in range(L8):
        j = js[l]
        A[A_W * L8 + l] = Ws[j]
        A[A_H * L8 + l] = Hs[j]
        st[l] = OK
        for k in range(10):
            X[k * L8 + l] = X0[j, k]


@njit(cache=True, inline="always", error_model="numpy")
def _load(NZ, r, pk, A, Q):
    """Writes step r's perturbed per-lane parameters into Q from the noise rows NZ[:, r]:
    the sums and products of :func:`gearmodel.model.gear.gear_rhs`, in its order."""
    z1 = pk[L.Z1]
    z2 = pk[L.Z2]
    lit = pk[L.ECC_MODE] != 0.0
    for l in range(L8):
        w = A[A_W * L8 + l] + NZ[l, r, L.D_OMEGA - _D]
        w2 = w * w
        Q[Q_GPY * L8 + l] = pk[L.G_PY] + NZ[l, r, L.D_PY - _D]
        Q[Q_GPX * L8 + l] = pk[L.G_PX] + NZ[l, r, L.D_PX - _D]
        Q[Q_GGY * L8 + l] = pk[L.G_GY] + NZ[l, r, L.D_GY - _D]
        Q[Q_GGX * L8 + l] = pk[L.G_GX] + NZ[l, r, L.D_GX - _D]
        Q[Q_GH1 * L8 + l] = pk[L.G_H1] + NZ[l, r, L.D_CH1 - _D]
        Q[Q_GH2 * L8 + l] = pk[L.G_H2] + NZ[l, r, L.D_CH2 - _D]
        Q[Q_GH3 * L8 + l] = pk[L.G_H3] + NZ[l, r, L.D_CH3 - _D]
        Q[Q_DF * L8 + l] = NZ[l, r, L.D_F - _D]
        ecc_p = pk[L.RHO_P] * w2 / (z1 * z1)
        Q[Q_A1C * L8 + l] = ecc_p
        Q[Q_A1S * L8 + l] = pk[L.RHO_P] * w2 / z1 if lit else ecc_p
        Q[Q_A2R * L8 + l] = pk[L.RHO_G] * w2 / (z2 * z2)
        Q[Q_AER * L8 + l] = pk[L.E_V] * w2
        Q[Q_W * L8 + l] = w
        Q[Q_PHI * L8 + l] = NZ[l, r, L.PHI - _D]
        Q[Q_EPS * L8 + l] = pk[L.EPS] + NZ[l, r, L.D_EPS - _D]


@njit(cache=True, inline="always", error_model="numpy")
def _forcing(F, fo, t0, frac, A, Q, pk, kwa, kwp):
    """Writes every lane's forcing at its time ``t0 h + frac h`` (``t0`` the step index)
    into F[fo:]: the mesh phase, the stiffness ratio (k_w as an amplitude ``kwa`` or a
    phase ``kwp``, the other 0), the transmission-error sine, the eccentric sines and
    cosines and, when friction is on, its coefficient. One vectorised loop (``sincos``),
    then the friction lane by lane from the stored time and phase (the direct path's
    :func:`gearmodel.model.gear.friction_coefficient`)."""
    eta_h = pk[L.ETA_H]
    z1 = pk[L.Z1]
    z2 = pk[L.Z2]
    nl = min(Q.shape[0] // NQ, L8)
    for l in range(nl):
        h = A[A_H * L8 + l]
        t = t0 * h
        if frac == 0.5:
            t = t + 0.5 * h
        elif frac == 1.0:
            t = t + h
        th = Q[Q_W * L8 + l] * t + Q[Q_PHI * L8 + l]
        sth, _ = sincos(th)
        _, ck = sincos(th + kwp)
        s1, c1 = sincos(th / z1)
        s2, c2 = sincos(th / z2)
        F[fo + F_T * L8 + l] = t
        F[fo + F_TH * L8 + l] = th
        F[fo + F_ETA * L8 + l] = eta_h * (1.0 - (Q[Q_EPS * L8 + l] + kwa) * ck)
        F[fo + F_STH * L8 + l] = sth
        F[fo + F_S1 * L8 + l] = s1
        F[fo + F_C1 * L8 + l] = c1
        F[fo + F_S2 * L8 + l] = s2
        F[fo + F_C2 * L8 + l] = c2
        F[fo + F_MU * L8 + l] = 0.0
    if pk[L.FRICTION] != 0.0:
        for l in range(L8):
            F[fo + F_MU * L8 + l] = friction_coefficient(F[fo + F_T * L8 + l],
                                                         F[fo + F_TH * L8 + l], pk)


@njit(cache=True, inline="always", error_model="numpy")
def _rhs(X, K, Q, F, fo, c):
    """Writes dX/dt of every lane into K with the lanes' parameters Q and forcing F[fo:]:
    the expressions and their order are those of :func:`gearmodel.model.gear.gear_rhs`
    (``c``: eta_py, eta_px, eta_gy, eta_gx, F_py, F_px, F_gy, F_gx, F0, the mesh sign)."""
    epy, epx, egy, egx = c[0], c[1], c[2], c[3]
    fpy, fpx, fgy, fgx, f0, sm = c[4], c[5], c[6], c[7], c[8], c[9]
    for l in range(_lanes(X)):
        x1 = X[l]
        x2 = X[L8 + l]
        x3 = X[2 * L8 + l]
        x4 = X[3 * L8 + l]
        x5 = X[4 * L8 + l]
        x6 = X[5 * L8 + l]
        x7 = X[6 * L8 + l]
        x8 = X[7 * L8 + l]
        x9 = X[8 * L8 + l]
        x10 = X[9 * L8 + l]
        g_h3 = Q[Q_GH3 * L8 + l]
        fh = F[fo + F_ETA * L8 + l] * _dz(x9)
        ff = F[fo + F_MU * L8 + l] * (fh + 2.0 * g_h3 * x10)
        d2 = (-2.0 * Q[Q_GPY * L8 + l] * x2 - epy * _dz(x1)
              - 2.0 * Q[Q_GH1 * L8 + l] * x10 + sm * fh - fpy
              - Q[Q_A1S * L8 + l] * F[fo + F_S1 * L8 + l])
        d4 = (-2.0 * Q[Q_GPX * L8 + l] * x4 - epx * _dz(x3) + ff - fpx
              - Q[Q_A1C * L8 + l] * F[fo + F_C1 * L8 + l])
        d6 = (-2.0 * Q[Q_GGY * L8 + l] * x6 - egy * _dz(x5)
              + 2.0 * Q[Q_GH2 * L8 + l] * x10 + fh + fgy
              + Q[Q_A2R * L8 + l] * F[fo + F_S2 * L8 + l])
        d8 = (-2.0 * Q[Q_GGX * L8 + l] * x8 - egx * _dz(x7) - ff + fgx
              + Q[Q_A2R * L8 + l] * F[fo + F_C2 * L8 + l])
        K[l] = x2
        K[L8 + l] = d2
        K[2 * L8 + l] = x4
        K[3 * L8 + l] = d4
        K[4 * L8 + l] = x6
        K[5 * L8 + l] = d6
        K[6 * L8 + l] = x8
        K[7 * L8 + l] = d8
        K[8 * L8 + l] = x10
        K[9 * L8 + l] = (d2 - d6 - 2.0 * g_h3 * x10 - fh + f0
                         + Q[Q_AER * L8 + l] * F[fo + F_STH * L8 + l]
                         + Q[Q_DF * L8 + l] + ff)


@njit(cache=True, inline="always", error_model="numpy")
def _step(X, A, Q, F, c, k1, k2, k3, k4, xt):
    """One RK4 step of every lane with the stage forcing of F's slots 0, 1 (stages 2 and
    3) and 2, as :func:`gearmodel.model.ensemble._step`."""
    _rhs(X, k1, Q, F, 0, c)
    _trial(xt, X, A, A_H, 0.5, k1)
    _rhs(xt, k2, Q, F, NF * L8, c)
    _trial(xt, X, A, A_H, 0.5, k2)
    _rhs(xt, k3, Q, F, NF * L8, c)
    _trial(xt, X, A, A_H, 1.0, k3)
    _rhs(xt, k4, Q, F, 2 * NF * L8, c)
    _update(X, A, A_H, k1, k2, k3, k4)


@njit(cache=True, inline="always", error_model="numpy")
def _stages(NZ, r, i, pk, kwa, kwp, A, Q, F):
    """Loads step i's perturbed parameters (noise row r) and the forcing of its three
    stage times into Q and F."""
    _load(NZ, r, pk, A, Q)
    _forcing(F, 0, i, 0.0, A, Q, pk, kwa, kwp)
    _forcing(F, NF * L8, i, 0.5, A, Q, pk, kwa, kwp)
    _forcing(F, 2 * NF * L8, i, 1.0, A, Q, pk, kwa, kwp)


@njit(cache=True, nogil=True, error_model="numpy", _nrt=False)
def _segment(i_start, i_end, total, js, first, S, NZ, pk, c, kwa, kwp, bound, out,
             status_out, X, A, Q, F, I, st, scr, k1, k2, k3, k4, xt):
    """Advances the block's lanes over steps ``i_start .. i_end - 1`` (noise row
    ``i - i_start`` of NZ before step i), taking lane l's sample k after ``S[js[l], k]``
    steps (written to ``out[js[l]]`` by the lane's first occurrence ``first[l]``); the
    lanes stop at step ``total``. Resumable: the state stays in the buffers between
    calls."""
    prefer_wide_vectors()      # 512-bit lane loops (dynamics.simd)
    restrict_arrays()
    n_points = out.shape[1]
    for i in range(i_start, i_end):
        for l in range(L8):
            if i != I[I_NEXT * L8 + l] or st[l] == DONE:
                continue
            k = I[I_K * L8 + l]
            j = js[l]
            if first[l] and st[l] == OK:
                for q in range(10):
                    out[j, k, q] = X[q * L8 + l]
            I[I_K * L8 + l] = k + 1
            if k + 1 == n_points:
                if first[l]:
                    status_out[j] = st[l]
                st[l] = DONE
            else:
                I[I_NEXT * L8 + l] = S[j, k + 1]
        if i == total:
            break
        _stages(NZ, i - i_start, i, pk, kwa, kwp, A, Q, F)
        _step(X, A, Q, F, c, k1, k2, k3, k4, xt)
        _check(X, st, bound, scr)


@njit(cache=True, nogil=True, error_model="numpy", _nrt=False)
def _benettin_segment(i_start, i_end, js, first, NZ, pk, c, kwa, kwp, bound, d0, lam,
                      status_out, X, Y, A, Q, F, I, st, scr, acc, k1, k2, k3, k4, xt):
    """Benettin's maximal exponent on the block's lanes over steps ``i_start .. i_end - 1``,
    as :func:`gearmodel.dynamics._lyapunov._benettin` does it for one frequency: the
    companion ``Y = X + d0 / sqrt(10)`` placed before step ``I_ACC``, both advanced with
    the same noise and forcing, renormalised after every ``I_R`` of the companion's steps,
    the lane finished after step ``I_STOP - 1`` (``lam[js[l]]`` = sum of log(d / d0) over
    the time of the completed intervals; NaN after a divergence of the fiducial).
    Resumable, as :func:`_segment`."""
    prefer_wide_vectors()      # 512-bit lane loops (dynamics.simd)
    restrict_arrays()
    e = d0 / math.sqrt(10.0)
    i_first = I[I_ACC * L8]
    for l in range(1, L8):
        i_first = min(i_first, I[I_ACC * L8 + l])
    for i in range(i_start, i_end):
        for l in range(L8):
            if i == I[I_ACC * L8 + l]:
                for q in range(10):
                    Y[q * L8 + l] = X[q * L8 + l] + e
        _stages(NZ, i - i_start, i, pk, kwa, kwp, A, Q, F)
        # the fiducial, then (once a lane's companion has started) the companion: the
        # same step and forcing; lanes not started carry a placeholder, reset at their
        # start. One loop, so that the step is inlined once
        for which in range(2 if i >= i_first else 1):
            Z = X if which == 0 else Y
            _step(Z, A, Q, F, c, k1, k2, k3, k4, xt)
            if which == 0:
                _check(X, st, bound, scr)
        for l in range(L8):
            if st[l] == DONE or i < I[I_ACC * L8 + l]:
                continue
            if i + 1 == I[I_REN * L8 + l]:
                _renormalise(X, Y, l, d0, e, acc)
                acc[L8 + l] += I[I_R * L8 + l] * A[A_H * L8 + l]
                I[I_REN * L8 + l] += I[I_R * L8 + l]
            if i + 1 == I[I_STOP * L8 + l]:
                if first[l]:
                    j = js[l]
                    status_out[j] = st[l]
                    ok = st[l] == OK and acc[L8 + l] > 0.0
                    lam[j] = acc[l] / acc[L8 + l] if ok else np.nan
                st[l] = DONE


def constants(p):
    """Returns the float64 vector of the unperturbed constants of :func:`_rhs`.

    Parameters
    ----------
    p : GearParams
        The model.

    Returns
    -------
    numpy.ndarray, shape (10,)
        eta_py, eta_px, eta_gy, eta_gx, F_py, F_px, F_gy, F_gx, F0 and the mesh sign.
    """
    pk = p.pack(1.0)
    return np.array([pk[L.E_PY], pk[L.E_PX], pk[L.E_GY], pk[L.E_GX], pk[L.F_PY],
                     pk[L.F_PX], pk[L.F_GY], pk[L.F_GX], pk[L.F_0],
                     -1.0 if pk[L.MESH_SIGN] == 0.0 else 1.0])


def _buffers():
    """Returns one thread's lane buffers: state, companion, per-lane constants, per-step
    parameters, the forcing of three stage times, integer lane data, statuses, check
    scratch, the Benettin sums, the four RK4 stages, the trial state and the noise rows of
    one segment."""
    f = _padded
    return (f(10 * L8), f(10 * L8), f(NA * L8), f(NQ * L8), f(3 * NF * L8),
            f(NI * L8, np.int64), f(L8, np.int64), f(2 * L8), f(2 * L8), f(10 * L8),
            f(10 * L8), f(10 * L8), f(10 * L8), f(10 * L8), np.zeros((L8, SEGMENT, L.N_NOISE)))


def blocks(N, lanes=LANES):
    """Returns the (n_blocks, LANES) frequency indices of the lane blocks: frequencies in
    decreasing cost (ties in grid order), ``lanes`` per block, a block not filled
    repeating its last index.

    Parameters
    ----------
    N : numpy.ndarray, shape (n,)
        The cost of each frequency (its steps).
    lanes : int, optional
        Frequencies per block, ``1 <= lanes <= LANES`` (default :data:`LANES`).

    Returns
    -------
    numpy.ndarray, shape (n_blocks, LANES), int64
    """
    order = np.lexsort((np.arange(N.size), -N))
    parts = [order[a:a + lanes] for a in range(0, order.size, lanes)]
    return np.array([np.concatenate([q, np.full(LANES - q.size, q[-1])]) for q in parts],
                    dtype=np.int64)


def _fill(a, e, need, js, firsts, noises, NZ):
    """Writes the noise rows of steps ``a .. e - 1`` of every lane into NZ: each
    frequency's source in order up to its ``need`` steps, zeros after (a lane done or
    without noise draws nothing), a padded lane's copied from the lane it repeats."""
    for l in range(L8):
        rows = NZ[l, :e - a]
        if not firsts[l]:
            rows[:] = NZ[l - 1, :e - a]
            continue
        upto = min(e, int(need[l])) if noises is not None else a
        if upto > a:
            noises[js[l]].fill(a, upto, rows[:upto - a])
        rows[max(0, upto - a):] = 0.0


def _firsts(js):
    return np.array([l == 0 or js[l - 1] != js[l] for l in range(L8)])


def _run_blocks(first, stride, blk, Ws, Hs, S, X0, noises, pk, c, kwa, kwp, bound, out,
                status_out, X, Y, A, Q, F, I, st, scr, acc, k1, k2, k3, k4, xt, NZ):
    """One thread's section blocks ``first, first + stride, ...`` of ``blk``: for each,
    the lanes are loaded, then advanced segment by segment, each segment's noise drawn
    first (:func:`_fill`)."""
    for b in range(first, blk.shape[0], stride):
        js = blk[b]
        firsts = _firsts(js)
        need = S[js, -1]
        total = int(need.max())
        _setup(js, Ws, Hs, X0, A, X, st)
        I[I_NEXT * L8:(I_NEXT + 1) * L8] = S[js, 0]
        I[I_K * L8:(I_K + 1) * L8] = 0
        for a, e in segments(0, total + 1, SEGMENT):
            _fill(a, min(e, total), need, js, firsts, noises, NZ)
            _segment(a, e, total, js, firsts, S, NZ, pk, c, kwa, kwp, bound, out,
                     status_out, X, A, Q, F, I, st, scr, k1, k2, k3, k4, xt)


def _run_benettin(first, stride, blk, Ws, Hs, acc0, stop, ren, X0, noises, pk, c, kwa, kwp,
                  bound, d0, lam, status_out, X, Y, A, Q, F, I, st, scr, acc, k1, k2, k3, k4,
                  xt, NZ):
    """One thread's exponent blocks ``first, first + stride, ...`` of ``blk``, as
    :func:`_run_blocks` (both trajectories read the same noise rows)."""
    for b in range(first, blk.shape[0], stride):
        js = blk[b]
        firsts = _firsts(js)
        need = stop[js]
        total = int(need.max())
        _setup(js, Ws, Hs, X0, A, X, st)
        Y[:] = X
        acc[:] = 0.0
        I[I_ACC * L8:(I_ACC + 1) * L8] = acc0[js]
        I[I_STOP * L8:(I_STOP + 1) * L8] = stop[js]
        I[I_R * L8:(I_R + 1) * L8] = ren[js]
        I[I_REN * L8:(I_REN + 1) * L8] = acc0[js] + ren[js]
        for a, e in segments(0, total, SEGMENT):
            _fill(a, e, need, js, firsts, noises, NZ)
            _benettin_segment(a, e, js, firsts, NZ, pk, c, kwa, kwp, bound, d0, lam,
                              status_out, X, Y, A, Q, F, I, st, scr, acc, k1, k2, k3, k4,
                              xt)


def _model(p):
    """Returns the packed parameters, the constants of :func:`_rhs` and k_w as an
    amplitude and as a phase (the other 0)."""
    pk = p.pack(1.0)
    kw_phase = pk[L.KW_MODE] != 0.0
    kwa = 0.0 if kw_phase else float(pk[L.K_W])
    kwp = float(pk[L.K_W]) if kw_phase else 0.0
    return pk, constants(p), kwa, kwp


def samples(p, omegas, n_transient, n_points, h_max):
    """Returns ``(h (n,), sample steps (n, n_points))`` of the stroboscopic schedule of
    every frequency, as the direct path takes them
    (:func:`gearmodel.dynamics.integrate.schedule`): ``(n_transient + k) N_j`` in "exact"
    sampling, the step nearest to ``(n_transient + k) T_j`` with ``h = h_max`` in
    "nearest" sampling.

    Parameters
    ----------
    p : GearParams
        The model (its ``sampling``).
    omegas : numpy.ndarray, shape (n,), float64
        Mesh frequencies w_h*, > 0.
    n_transient : int
        Mesh periods before the first sample, >= 0.
    n_points : int
        Samples per frequency, >= 1.
    h_max : float
        Largest RK4 step, ``0 < h_max <= 2 pi / max(omegas)``.

    Returns
    -------
    h : numpy.ndarray, shape (n,)
    steps : numpy.ndarray, shape (n, n_points), int64
    """
    H, nper = step_sizes(2.0 * np.pi / omegas, h_max, p.sampling)
    k = np.arange(n_transient, n_transient + n_points, dtype=np.int64)
    if p.sampling == "exact":
        return H, k[None, :] * nper.astype(np.int64)[:, None]
    return H, np.rint(k[None, :] * nper[:, None]).astype(np.int64)


def section(p, omegas, n_transient, n_points, h_max, x0, bound, noises=None, lanes=LANES):
    """Returns ``(points (n, n_points, 10), status codes (n,), h (n,))`` on the lanes with
    the forcing evaluated per lane.

    Fixed-step RK4 (Hairer, Nørsett & Wanner 1993, sect. II.1) with the forcing evaluated
    per lane and stage (module docstring), sampled as :func:`samples` says. The arguments
    are validated by the caller (:func:`gearmodel.bifurcation`).

    Parameters
    ----------
    p : GearParams
        Any model: perturbed or not, "exact" or "nearest" sampling, any tooth numbers.
    omegas : numpy.ndarray, shape (n,), float64
        Mesh frequencies w_h*, > 0.
    n_transient : int
        Mesh periods before the first sample, >= 0.
    n_points : int
        Samples per frequency, >= 1.
    h_max : float
        Largest RK4 step, ``0 < h_max <= 2 pi / max(omegas)``.
    x0 : array_like, shape (10,) or (n, 10)
        Initial state(s), in backlash units.
    bound : float
        Divergence bound on every ``|x_i|``, > 0.
    noises : sequence of Perturbation, length n, or None
        Frequency j's noise source, made with the step ``h[j]`` (as on the direct path);
        each is read in order from step 0 and left where the sweep stopped. None (the
        default) for an unperturbed model.
    lanes : int, optional
        Frequencies per block, ``<= LANES`` (default :data:`LANES`); results do not depend
        on it.

    Returns
    -------
    points : numpy.ndarray, shape (n, n_points, 10)
        The states after the sample steps of :func:`samples`; NaN after a divergence.
    status : numpy.ndarray, shape (n,), int64
        Status codes (keys of :data:`gearmodel.dynamics.STATUS_NAMES`).
    h : numpy.ndarray, shape (n,)
        The step of each frequency.
    """
    H, S = samples(p, omegas, int(n_transient), int(n_points), h_max)
    blk = blocks(S[:, -1], lanes)
    pk, c, kwa, kwp = _model(p)
    out = np.full((omegas.size, n_points, 10), np.nan)
    status = np.zeros(omegas.size, dtype=np.int64)
    strided(_run_blocks, blk.shape[0], blk, np.ascontiguousarray(omegas, dtype=np.float64),
            H, S, _states(x0, omegas.size), None if noises is None else list(noises), pk,
            c, kwa, kwp, float(bound), out, status, buffers=_buffers)
    return out, status, H


def max_lyapunov(p, omegas, n_transient, n_periods, h_max, x0, d0, bound, noises=None,
                 renorm_periods=1, lanes=LANES):
    """Returns ``(lam (n,), status codes (n,))`` on the lanes with the forcing evaluated
    per lane.

    Benettin et al. (1980), as the direct path runs it
    (:func:`gearmodel.dynamics.sweep_max_lyapunov`): the companion starts after
    ``rint(n_transient nper)`` steps, the average runs over ``rint(n_periods nper)``
    steps, renormalising every ``rint(renorm_periods nper)`` (``nper`` the steps per
    mesh period, whole in "exact" sampling). The arguments are validated by the caller
    (:func:`gearmodel.lyapunov_curve`).

    Parameters
    ----------
    p : GearParams
        Any model, as for :func:`section`.
    omegas : numpy.ndarray, shape (n,), float64
        Mesh frequencies w_h*, > 0.
    n_transient : int
        Mesh periods before the companion starts, >= 0.
    n_periods : int
        Mesh periods averaged over, >= 1.
    h_max : float
        Largest RK4 step, ``0 < h_max <= 2 pi / max(omegas)``.
    x0 : array_like, shape (10,) or (n, 10)
        Initial state(s), in backlash units.
    d0 : float
        Initial (and renormalised) separation of the companion, > 0.
    bound : float
        Divergence bound on every ``|x_i|`` of the fiducial trajectory, > 0.
    noises : sequence of Perturbation, length n, or None
        As for :func:`section` (both trajectories of frequency j read source j).
    renorm_periods : int, optional
        Mesh periods between renormalisations, >= 1 (default 1).
    lanes : int, optional
        Frequencies per block, ``<= LANES`` (default :data:`LANES`); results do not depend
        on it.

    Returns
    -------
    lam : numpy.ndarray, shape (n,)
        Maximal exponents per unit dimensionless time; NaN where diverged.
    status : numpy.ndarray, shape (n,), int64
        Status codes (keys of :data:`gearmodel.dynamics.STATUS_NAMES`).
    """
    H, nper = step_sizes(2.0 * np.pi / omegas, h_max, p.sampling)
    acc0 = np.rint(n_transient * nper).astype(np.int64)
    stop = acc0 + np.maximum(1, np.rint(n_periods * nper)).astype(np.int64)
    ren = np.maximum(1, np.rint(renorm_periods * nper)).astype(np.int64)
    blk = blocks(stop, lanes)
    pk, c, kwa, kwp = _model(p)
    lam = np.full(omegas.size, np.nan)
    status = np.zeros(omegas.size, dtype=np.int64)
    strided(_run_benettin, blk.shape[0], blk, np.ascontiguousarray(omegas, dtype=np.float64),
            H, acc0, stop, ren, _states(x0, omegas.size),
            None if noises is None else list(noises), pk, c, kwa, kwp, float(bound),
            float(d0), lam, status, buffers=_buffers)
    return lam, status
