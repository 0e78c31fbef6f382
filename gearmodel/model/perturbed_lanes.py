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
path does (:mod:`gearmodel.model.perturbed_step`). Sections are taken at the direct path's
sample steps (:func:`samples`); the exponents follow its Benettin schedule
(:func:`max_lyapunov`).

Noise. Frequency j draws from the same :class:`~gearmodel.model.perturbation.Perturbation`
(child j of the run's ``SeedSequence``) as on the direct path, in order, segment by
segment, outside the kernel (the thread body is Python; numpy's generators release the GIL
while they draw). The draws are therefore the same numbers whatever the block fill, the
segment length and the thread count, and a lane's results are bitwise independent of
them. A padded lane (a block holding fewer frequencies than
:data:`~gearmodel.model.ensemble.LANES`) copies the noise of the lane it repeats; the
fiducial and the companion of an exponent read the same rows.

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
from ..dynamics import OK, prefer_wide_vectors, restrict_arrays, step_sizes, strided
from ..dynamics.blocks import ROWS, account, block_length, standard_error
from ..dynamics.noise import segments
from .ensemble.lanes import DONE, LANES, _check, _padded, _renormalise, _states
from .perturbed_step import A_H, A_W, NA, NF, NQ, _model, _stages, _step

L8 = LANES
#: noise rows per segment and lane (2 048 steps: 180 kB per lane, drawn in one call)
SEGMENT = 2048
# rows of the integer buffer I. Sections: next sample step, samples taken. Exponents:
# the companion's first step, the lane's last step + 1, the renormalisation interval, the
# step after which the next renormalisation falls
I_NEXT, I_K = range(2)
I_ACC, I_STOP, I_R, I_REN = range(4)
NI = 4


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
def _benettin_segment(i_start, i_end, js, first, NZ, pk, c, kwa, kwp, bound, d0, B,
                      lam, err, status_out, X, Y, A, Q, F, I, st, scr, acc, k1, k2, k3, k4,
                      xt):
    """Benettin's maximal exponent on the block's lanes over steps ``i_start .. i_end - 1``,
    as :func:`gearmodel.dynamics._lyapunov._benettin` does it for one frequency: the
    companion ``Y = X + d0 / sqrt(10)`` placed before step ``I_ACC``, both advanced with
    the same noise and forcing, renormalised after every ``I_R`` of the companion's steps,
    the lane finished after step ``I_STOP - 1`` (``lam[js[l]]`` = sum of log(d / d0) over
    the time of the completed intervals; NaN after a divergence of the fiducial), and its
    standard error from blocks of ``B[js[l]]`` intervals
    (:mod:`gearmodel.dynamics.blocks`).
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
                account(acc, l, L8, (i + 1 - I[I_ACC * L8 + l]) // I[I_R * L8 + l],
                        B[js[l]], I[I_R * L8 + l] * A[A_H * L8 + l])
                I[I_REN * L8 + l] += I[I_R * L8 + l]
            if i + 1 == I[I_STOP * L8 + l]:
                if first[l]:
                    j = js[l]
                    status_out[j] = st[l]
                    ok = st[l] == OK and acc[L8 + l] > 0.0
                    lam[j] = acc[l] / acc[L8 + l] if ok else np.nan
                    err[j] = standard_error(acc, l, L8) if ok else np.nan
                st[l] = DONE


def _buffers():
    """Returns one thread's lane buffers: state, companion, per-lane constants, per-step
    parameters, the forcing of three stage times, integer lane data, statuses, check
    scratch, the Benettin sums, the four RK4 stages, the trial state and the noise rows of
    one segment."""
    f = _padded
    return (f(10 * L8), f(10 * L8), f(NA * L8), f(NQ * L8), f(3 * NF * L8),
            f(NI * L8, np.int64), f(L8, np.int64), f(2 * L8), f(ROWS * L8), f(10 * L8),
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
                  bound, d0, block, lam, err, status_out, X, Y, A, Q, F, I, st, scr, acc, k1,
                  k2, k3, k4, xt, NZ):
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
            _benettin_segment(a, e, js, firsts, NZ, pk, c, kwa, kwp, bound, d0, block,
                              lam, err, status_out, X, Y, A, Q, F, I, st, scr, acc, k1, k2,
                              k3, k4, xt)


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
    err : numpy.ndarray, shape (n,)
        Their standard errors by batch means (:mod:`gearmodel.dynamics.blocks`).
    """
    H, nper = step_sizes(2.0 * np.pi / omegas, h_max, p.sampling)
    acc0 = np.rint(n_transient * nper).astype(np.int64)
    stop = acc0 + np.maximum(1, np.rint(n_periods * nper)).astype(np.int64)
    ren = np.maximum(1, np.rint(renorm_periods * nper)).astype(np.int64)
    blk = blocks(stop, lanes)
    pk, c, kwa, kwp = _model(p)
    lam = np.full(omegas.size, np.nan)
    err = np.full(omegas.size, np.nan)
    status = np.zeros(omegas.size, dtype=np.int64)
    # each frequency's block length, from its own number of renormalisation intervals
    block = np.array([block_length(n) for n in (stop - acc0) // ren], dtype=np.int64)
    strided(_run_benettin, blk.shape[0], blk, np.ascontiguousarray(omegas, dtype=np.float64),
            H, acc0, stop, ren, _states(x0, omegas.size),
            None if noises is None else list(noises), pk, c, kwa, kwp, float(bound),
            float(d0), block, lam, err, status, buffers=_buffers)
    return lam, status, err
