"""The sweeps of the tabulated lanes: the block kernels (stroboscopic sections, Benettin's
maximal exponent, both from one fiducial trajectory), the lane buffers each thread
passes them, and the public functions that plan a sweep and run the kernels on Python
threads. The kernels and the functions that run them share one namespace, which
bench/variants.py copies to rebuild a kernel with other options behind the same
:func:`section`.
"""

import math

import numpy as np
from numba import njit

from ...dynamics import OK, prefer_wide_vectors, restrict_arrays, strided
from ...dynamics.blocks import ROWS, account, block_length, standard_error
from .forcing import _advance_phase, _schedule
from .lanes import DONE, L8, LANES, _check, _padded, _renormalise, _states
from .layout import (A1C, A1S, A2R, AER, HR, I_K, I_N, I_NEXT, I_OFF, I_Q, I_U1, I_U2, NF,
                     NI)
from .plan import Plan
from .step import _step


@njit(cache=True, inline="always", error_model="numpy")
def _block_setup(b, blocks, Ns, offs, W2s, Hs, c_p, X0, A, X, I, lit):
    for l in range(L8):
        j = blocks[b, l]
        w2 = W2s[j]
        A[HR * L8 + l] = Hs[j]
        a1c = c_p[0] * w2 / (c_p[2] * c_p[2])
        A[A1C * L8 + l] = a1c
        A[A1S * L8 + l] = c_p[0] * w2 / c_p[2] if lit else a1c
        A[A2R * L8 + l] = c_p[1] * w2 / (c_p[3] * c_p[3])
        A[AER * L8 + l] = c_p[4] * w2
        I[I_N * L8 + l] = Ns[j]
        I[I_OFF * L8 + l] = offs[j]
        I[I_Q * L8 + l] = 0
        I[I_U1 * L8 + l] = 0
        I[I_U2 * L8 + l] = 0
        I[I_K * L8 + l] = 0
        for k in range(10):
            X[k * L8 + l] = X0[j, k]


@njit(cache=True, inline="always", error_model="numpy")
def _distinct(I):
    """Returns 1 if every lane of the block has lane 0's steps per period (then they
    share their phase indices and forcing rows at every step), else LANES."""
    for l in range(1, L8):
        if I[I_N * L8 + l] != I[I_N * L8]:
            return L8
    return 1


@njit(cache=True, inline="always", error_model="numpy")
def _first(blocks, b, l):
    """True for the first lane of block ``b`` holding its frequency (a padded block
    repeats its last frequency: computed, written once)."""
    return l == 0 or blocks[b, l - 1] != blocks[b, l]


# The block kernels. _nrt=False: the block loop allocates nothing (the buffers come from
# the caller), and without numba's reference counting the arrays passed to the inlined
# helpers cost no incref/decref calls per step (the results are bitwise the same; bench/
# measures the gain). nogil: Python threads run them in parallel
# (dynamics.threads.strided), which unlike a numba prange lets numba cache them on disk,
# so a new process does not recompile them.
@njit(cache=True, nogil=True, error_model="numpy", _nrt=False)
def _section_blocks(first, stride, blocks, Ns, offs, rows, g1, g2, W2s, Hs, c, c_p, lit, z1,
                    z2, tpass, pk, X0, n_transient, n_points, bound, out, status_out, X, A,
                    st, acc_s, k1, k2, k3, k4, xt, F, I, Y, acc):
    """Stroboscopic samples of the frequencies of blocks first, first + stride, ...:
    ``out[j, k]`` = state after (n_transient + k) N_j steps (``out`` is NaN-filled by the
    caller); ``status_out[j]``. ``blocks`` (nb, LANES) holds frequency indices (a padded
    block repeats its last index; only first occurrences are written). Lanes may have
    different N: each samples every N of its own steps and is done after
    (n_transient + n_points - 1) N of them; a block runs until its last lane is done."""
    prefer_wide_vectors()      # 512-bit lane loops (dynamics.simd)
    restrict_arrays()
    for b in range(first, blocks.shape[0], stride):
        _block_setup(b, blocks, Ns, offs, W2s, Hs, c_p, X0, A, X, I, lit)
        nu = _distinct(I)
        st[:] = OK
        total = 0
        for l in range(L8):
            N = I[I_N * L8 + l]
            total = max(total, (n_transient + n_points - 1) * N)
            I[I_NEXT * L8 + l] = n_transient * N
        for i in range(total + 1):
            # samples due after i steps, lane by lane
            for l in range(L8):
                if i != I[I_NEXT * L8 + l] or st[l] == DONE:
                    continue
                k = I[I_K * L8 + l]
                j = blocks[b, l]
                if _first(blocks, b, l) and st[l] == OK:
                    for q in range(10):
                        out[j, k, q] = X[q * L8 + l]
                I[I_K * L8 + l] = k + 1
                I[I_NEXT * L8 + l] += I[I_N * L8 + l]
                if k + 1 == n_points:
                    if _first(blocks, b, l):
                        status_out[j] = st[l]
                    st[l] = DONE
            if i == total:
                break
            f0, f1, f2 = _schedule(F, I, rows, g1, g2, z1, z2, tpass, pk, i, A, nu)
            _step(X, A, F, f0, f1, f2, c, k1, k2, k3, k4, xt)
            _advance_phase(I, z1, z2)
            _check(X, st, bound, acc_s)


@njit(cache=True, inline="always", error_model="numpy")
def _conclude(blocks, b, l, st, acc, lam, err, status_out):
    """Writes lane l's exponent and its standard error (NaN unless its fiducial stayed
    OK) and status, once per frequency."""
    if _first(blocks, b, l):
        j = blocks[b, l]
        status_out[j] = st[l]
        lam[j] = acc[l] / acc[L8 + l] if st[l] == OK else np.nan
        err[j] = standard_error(acc, l, L8) if st[l] == OK else np.nan


@njit(cache=True, inline="always", error_model="numpy")
def _finish(blocks, b, l, st, acc, lam, err, status_out):
    _conclude(blocks, b, l, st, acc, lam, err, status_out)
    st[l] = DONE


# as _section_blocks
@njit(cache=True, nogil=True, error_model="numpy", _nrt=False)
def _benettin_blocks(first, stride, blocks, Ns, offs, rows, g1, g2, W2s, Hs, c, c_p, lit,
                     z1, z2, tpass, pk, X0, n_transient, n_periods, d0, bound, block, lam,
                     err, status_out, X, A, st, acc_s, k1, k2, k3, k4, xt, F, I, Y, acc):
    """Benettin's maximal exponent of the frequencies of blocks first, first + stride, ...
    (as :func:`gearmodel.dynamics._lyapunov._benettin`: transient n_transient N steps,
    then fiducial and companion, renormalised every mesh period, over n_periods N steps).
    Lane l starts its companion after n_transient N_l steps and renormalises after every
    N_l further steps, n_periods times (I_K: 0 before the start, then 1 +
    renormalisations), a block of the error every ``block`` renormalisations
    (:mod:`gearmodel.dynamics.blocks`)."""
    prefer_wide_vectors()      # 512-bit lane loops (dynamics.simd)
    restrict_arrays()
    for b in range(first, blocks.shape[0], stride):
        _block_setup(b, blocks, Ns, offs, W2s, Hs, c_p, X0, A, X, I, lit)
        nu = _distinct(I)
        st[:] = OK
        acc[:] = 0.0
        e = d0 / math.sqrt(10.0)
        i_first = n_transient * I[I_N * L8]
        total = 0
        for l in range(L8):
            N = I[I_N * L8 + l]
            i_first = min(i_first, n_transient * N)
            total = max(total, n_transient * N + max(1, n_periods * N))
            I[I_NEXT * L8 + l] = n_transient * N
        for m in range(10 * L8):
            Y[m] = X[m] + e
        for i in range(total):
            for l in range(L8):
                if I[I_K * L8 + l] == 0 and i == I[I_NEXT * L8 + l]:
                    for q in range(10):
                        Y[q * L8 + l] = X[q * L8 + l] + e
                    I[I_NEXT * L8 + l] += I[I_N * L8 + l]
                    I[I_K * L8 + l] = 1
            f0, f1, f2 = _schedule(F, I, rows, g1, g2, z1, z2, tpass, pk, i, A, nu)
            # the fiducial, then (from i_first) the companion: the same step and forcing
            # (lanes not yet started carry X + e, reset when they start); one loop, so
            # that the step is inlined once
            for which in range(2 if i >= i_first else 1):
                Z = X if which == 0 else Y
                _step(Z, A, F, f0, f1, f2, c, k1, k2, k3, k4, xt)
                if which == 0:
                    _check(X, st, bound, acc_s)
            _advance_phase(I, z1, z2)
            for l in range(L8):
                if I[I_K * L8 + l] == 0 or i + 1 != I[I_NEXT * L8 + l] or st[l] == DONE:
                    continue
                _renormalise(X, Y, l, d0, e, acc)
                N = I[I_N * L8 + l]
                acc[L8 + l] += N * A[HR * L8 + l]
                account(acc, l, L8, I[I_K * L8 + l], block, N * A[HR * L8 + l])
                I[I_NEXT * L8 + l] += N
                I[I_K * L8 + l] += 1
                if I[I_K * L8 + l] > n_periods:
                    _finish(blocks, b, l, st, acc, lam, err, status_out)
        for l in range(L8):
            if st[l] != DONE:
                _finish(blocks, b, l, st, acc, lam, err, status_out)


# as _section_blocks
@njit(cache=True, nogil=True, error_model="numpy", _nrt=False)
def _diagram_blocks(first, stride, blocks, Ns, offs, rows, g1, g2, W2s, Hs, c, c_p, lit,
                    z1, z2, tpass, pk, X0, n_transient, n_points, e_transient, n_periods,
                    d0, bound, block, out, status_s, lam, err, status_e, X, A, st, acc_s, k1,
                    k2, k3, k4, xt, F, I, Y, acc, J):
    """The samples of :func:`_section_blocks` and the exponents of
    :func:`_benettin_blocks` from one fiducial trajectory per lane: the two kernels step
    the fiducial alike (same step, forcing and divergence screen from the same state), so
    each result is bitwise theirs. The section's schedule is kept in J (next sample step,
    samples taken, done), the exponent's in I (I_NEXT, I_K) as there; ``st`` holds only
    the fiducial's divergence status (each part reads it when it ends, as its own kernel
    does); the companion is stepped only while an exponent is running."""
    prefer_wide_vectors()      # 512-bit lane loops (dynamics.simd)
    restrict_arrays()
    for b in range(first, blocks.shape[0], stride):
        _block_setup(b, blocks, Ns, offs, W2s, Hs, c_p, X0, A, X, I, lit)
        nu = _distinct(I)
        st[:] = OK
        acc[:] = 0.0
        e = d0 / math.sqrt(10.0)
        i_first = e_transient * I[I_N * L8]
        s_total = 0
        e_total = 0
        for l in range(L8):
            N = I[I_N * L8 + l]
            i_first = min(i_first, e_transient * N)
            s_total = max(s_total, (n_transient + n_points - 1) * N)
            e_total = max(e_total, e_transient * N + max(1, n_periods * N))
            I[I_NEXT * L8 + l] = e_transient * N
            J[l] = n_transient * N
            J[L8 + l] = 0
            J[2 * L8 + l] = 0
            J[3 * L8 + l] = 0
        total = max(s_total, e_total)
        for m in range(10 * L8):
            Y[m] = X[m] + e
        for i in range(total + 1):
            for l in range(L8):
                # the section's samples due after i steps (_section_blocks)
                if J[2 * L8 + l] == 0 and i == J[l]:
                    k = J[L8 + l]
                    j = blocks[b, l]
                    if _first(blocks, b, l) and st[l] == OK:
                        for q in range(10):
                            out[j, k, q] = X[q * L8 + l]
                    J[L8 + l] = k + 1
                    J[l] += I[I_N * L8 + l]
                    if k + 1 == n_points:
                        if _first(blocks, b, l):
                            status_s[j] = st[l]
                        J[2 * L8 + l] = 1
                # the companion's start (_benettin_blocks)
                if I[I_K * L8 + l] == 0 and i == I[I_NEXT * L8 + l]:
                    for q in range(10):
                        Y[q * L8 + l] = X[q * L8 + l] + e
                    I[I_NEXT * L8 + l] += I[I_N * L8 + l]
                    I[I_K * L8 + l] = 1
            if i == total:
                break
            f0, f1, f2 = _schedule(F, I, rows, g1, g2, z1, z2, tpass, pk, i, A, nu)
            for which in range(2 if i_first <= i < e_total else 1):
                Z = X if which == 0 else Y
                _step(Z, A, F, f0, f1, f2, c, k1, k2, k3, k4, xt)
                if which == 0:
                    _check(X, st, bound, acc_s)
            _advance_phase(I, z1, z2)
            if i >= e_total:
                continue
            for l in range(L8):
                if (I[I_K * L8 + l] == 0 or i + 1 != I[I_NEXT * L8 + l]
                        or J[3 * L8 + l] != 0):
                    continue
                _renormalise(X, Y, l, d0, e, acc)
                N = I[I_N * L8 + l]
                acc[L8 + l] += N * A[HR * L8 + l]
                account(acc, l, L8, I[I_K * L8 + l], block, N * A[HR * L8 + l])
                I[I_NEXT * L8 + l] += N
                I[I_K * L8 + l] += 1
                if I[I_K * L8 + l] > n_periods:
                    _conclude(blocks, b, l, st, acc, lam, err, status_e)
                    J[3 * L8 + l] = 1
        for l in range(L8):
            if J[3 * L8 + l] == 0:
                _conclude(blocks, b, l, st, acc, lam, err, status_e)


def _buffers():
    """Returns one thread's lane buffers: state, per-lane constants, statuses, check
    scratch, the four RK4 stages, the trial state, the forcing ring (six half-steps), the
    integer lane data, the companion state and the Benettin sums."""
    f = _padded
    return (f(10 * L8), f(5 * L8), f(L8, np.int64), f(2 * L8), f(10 * L8), f(10 * L8),
            f(10 * L8), f(10 * L8), f(10 * L8), f(6 * NF * L8), f(NI * L8, np.int64),
            f(10 * L8), f(ROWS * L8))


def _diagram_buffers():
    """Returns :func:`_buffers` and the section schedule of :func:`_diagram_blocks` (next
    sample step, samples taken, section done, exponent done: 4 LANES integers)."""
    return _buffers() + (_padded(4 * L8, np.int64),)


def _unperturbed(noises):
    if noises is not None:
        raise ValueError("noises must be None: the tabulated lanes run unperturbed models "
                         "(gearmodel.model.perturbed_lanes runs the others)")


def section(p, omegas, n_transient, n_points, h_max, x0, bound, noises=None, lanes=LANES):
    """Returns ``(points (n, n_points, 10), status codes (n,), h (n,))`` of the ensemble path.

    Fixed-step RK4 (Hairer, Nørsett & Wanner 1993, sect. II.1) on tabulated forcing, lanes
    of frequencies in lock-step (the docstring of :mod:`gearmodel.model.ensemble`). The
    arguments are validated by the caller (:func:`gearmodel.bifurcation`).

    Parameters
    ----------
    p : GearParams
        The model, one :func:`~gearmodel.model.ensemble.supported` accepts.
    omegas : numpy.ndarray, shape (n,), float64
        Mesh frequencies w_h*, > 0.
    n_transient : int
        Mesh periods before the first sample, >= 0.
    n_points : int
        Samples per frequency, >= 1.
    h_max : float
        Largest RK4 step, ``0 < h_max <= 2 pi / max(omegas)``.
    x0 : array_like, shape (10,) or (n, 10)
        Initial state, in backlash units: one for every frequency, or one per frequency
        (a frequency may be repeated: many initial states at one omega, as for basins).
    bound : float
        Divergence bound on every ``|x_i|``, > 0.
    noises : None
        Accepted for the signature of :func:`gearmodel.model.perturbed_lanes.section`
        (the tables run unperturbed models only): must be None.
    lanes : int, optional
        ``lanes <= LANES`` fills blocks only that far (to check that results do not depend
        on the block fill); default :data:`LANES`.

    Returns
    -------
    points : numpy.ndarray, shape (n, n_points, 10)
        The states after ``(n_transient + k) N_j`` steps; NaN after a divergence.
    status : numpy.ndarray, shape (n,), int64
        Status codes (keys of :data:`gearmodel.dynamics.STATUS_NAMES`).
    h : numpy.ndarray, shape (n,)
        The step of each frequency.
    """
    _unperturbed(noises)
    plan = Plan(p, omegas, h_max, lanes)
    out = np.full((omegas.size, n_points, 10), np.nan)
    status = np.zeros(omegas.size, dtype=np.int64)
    strided(_section_blocks, plan.blocks.shape[0], *plan.args(), _states(x0, omegas.size),
            n_transient, n_points, bound, out, status, buffers=_buffers)
    return out, status, plan.H


def max_lyapunov(p, omegas, n_transient, n_periods, h_max, x0, d0, bound, noises=None,
                 renorm_periods=1, lanes=LANES):
    """Returns ``(lam (n,), status codes (n,))`` of the ensemble path.

    Benettin et al. (1980), renormalising every mesh period, on the lanes of
    :func:`section`. The arguments are validated by the caller
    (:func:`gearmodel.lyapunov_curve`).

    Parameters
    ----------
    p : GearParams
        The model, one :func:`~gearmodel.model.ensemble.supported` accepts.
    omegas : numpy.ndarray, shape (n,), float64
        Mesh frequencies w_h*, > 0.
    n_transient : int
        Mesh periods before the companion starts, >= 0.
    n_periods : int
        Mesh periods averaged over (one renormalisation each), >= 1.
    h_max : float
        Largest RK4 step, ``0 < h_max <= 2 pi / max(omegas)``.
    x0 : array_like, shape (10,) or (n, 10)
        Initial state(s), in backlash units, as for :func:`section`.
    d0 : float
        Initial separation of the companion, > 0.
    bound : float
        Divergence bound on every ``|x_i|``, > 0.
    noises : None
        Must be None, as for :func:`section`.
    renorm_periods : int, optional
        Mesh periods between renormalisations: must be 1 (the signature of
        :func:`gearmodel.model.perturbed_lanes.max_lyapunov`, which runs the others).
    lanes : int, optional
        Frequencies per block, ``<= LANES`` (default :data:`LANES`), as for :func:`section`.

    Returns
    -------
    lam : numpy.ndarray, shape (n,)
        Maximal exponents per unit dimensionless time; NaN where diverged.
    status : numpy.ndarray, shape (n,), int64
        Status codes (keys of :data:`gearmodel.dynamics.STATUS_NAMES`).
    err : numpy.ndarray, shape (n,)
        Their standard errors by batch means (:mod:`gearmodel.dynamics.blocks`).
    """
    _unperturbed(noises)
    if renorm_periods != 1:
        raise ValueError(f"renorm_periods must be 1 on the tabulated lanes, got "
                         f"{renorm_periods}")
    plan = Plan(p, omegas, h_max, lanes)
    lam = np.full(omegas.size, np.nan)
    err = np.full(omegas.size, np.nan)
    status = np.zeros(omegas.size, dtype=np.int64)
    strided(_benettin_blocks, plan.blocks.shape[0], *plan.args(), _states(x0, omegas.size),
            n_transient, n_periods, d0, bound, block_length(n_periods), lam, err, status,
            buffers=_buffers)
    return lam, status, err


def diagram(p, omegas, n_transient, n_points, lyap_transient, lyap_periods, h_max, x0, d0,
            bound, lanes=LANES):
    """Returns ``(points, status, h, lam, lam_status, lam_err)``: :func:`section` and
    :func:`max_lyapunov` (renormalising every mesh period) from one run of the lanes.

    The exponent's fiducial trajectory is the section's (the same initial state, steps and
    forcing), so one fiducial serves both and each result is bitwise what its own
    function returns (tested); only the companion is extra. A bifurcation diagram with
    its exponent curve then costs ``max(n_transient + n_points, lyap_transient +
    lyap_periods) + lyap_periods`` mesh periods per frequency instead of their sum plus
    ``lyap_transient + 2 lyap_periods``. The arguments are validated by the caller
    (:func:`gearmodel.bifurcation_and_lyapunov`).

    Parameters
    ----------
    p : GearParams
        The model, one :func:`~gearmodel.model.ensemble.supported` accepts.
    omegas : numpy.ndarray, shape (n,), float64
        Mesh frequencies w_h*, > 0.
    n_transient : int
        Mesh periods before the first sample, >= 0.
    n_points : int
        Samples per frequency, >= 1.
    lyap_transient : int
        Mesh periods before the companion starts, >= 0.
    lyap_periods : int
        Mesh periods averaged over (one renormalisation each), >= 1.
    h_max : float
        Largest RK4 step, ``0 < h_max <= 2 pi / max(omegas)``.
    x0 : array_like, shape (10,) or (n, 10)
        Initial state(s), in backlash units, as for :func:`section`.
    d0 : float
        Initial separation of the companion, > 0.
    bound : float
        Divergence bound on every ``|x_i|``, > 0.
    lanes : int, optional
        Frequencies per block, ``<= LANES`` (default :data:`LANES`), as for :func:`section`.

    Returns
    -------
    points : numpy.ndarray, shape (n, n_points, 10)
        As :func:`section`.
    status : numpy.ndarray, shape (n,), int64
        The section's status codes, as :func:`section`.
    h : numpy.ndarray, shape (n,)
        The step of each frequency.
    lam : numpy.ndarray, shape (n,)
        As :func:`max_lyapunov`.
    lam_status : numpy.ndarray, shape (n,), int64
        The exponents' status codes, as :func:`max_lyapunov` (the fiducial may diverge
        after the samples and before the exponent's end, or the other way round).
    lam_err : numpy.ndarray, shape (n,)
        The exponents' standard errors, as :func:`max_lyapunov`.
    """
    plan = Plan(p, omegas, h_max, lanes)
    out = np.full((omegas.size, n_points, 10), np.nan)
    status = np.zeros(omegas.size, dtype=np.int64)
    lam = np.full(omegas.size, np.nan)
    err = np.full(omegas.size, np.nan)
    lam_status = np.zeros(omegas.size, dtype=np.int64)
    strided(_diagram_blocks, plan.blocks.shape[0], *plan.args(), _states(x0, omegas.size),
            n_transient, n_points, lyap_transient, lyap_periods, d0, bound,
            block_length(lyap_periods), out, status, lam, err, lam_status,
            buffers=_diagram_buffers)
    return out, status, plan.H, lam, lam_status, err
