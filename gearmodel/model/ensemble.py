"""Ensemble sweeps of the gear model: lanes of mesh frequencies advanced in lock-step with
the forcing read from tables.

Method. With the step ``h_j = T_j / N_j`` of frequency ``w_j`` (``T_j = 2 pi / w_j``, the
same ``N_j = ceil(T_j / h_max)`` as the direct path), the RK4 stage times ``t = q h_j / 2``
put the mesh phase at ``theta = w_j t = pi q / N_j``: the stiffness ratio, the friction
coefficient (when synchronous with the mesh), the transmission-error sine and the
eccentric sines/cosines are functions of the integer q alone. They are tabulated once per
distinct N (2N rows; the eccentric angle ``theta / z = 2 pi u / z + pi q' / (N z)``, u the
number of whole mesh periods mod z, from a z-row coarse table and a 2N-row fine one by the
addition theorem) and only the factor ``w_j^2`` differs per lane. Frequencies sorted by N
fill blocks of :data:`LANES` lanes stored structure-of-arrays in flat buffers (component j
of lane l at j LANES + l); each lane keeps its own N, phase index and schedule, so a
block may mix frequencies of different N (a coarse grid has one N per frequency) and runs
until its slowest lane is done; the plan fills whole blocks with one N where it can.
The forcing of each half-step is gathered lane by lane once (a step's last stage is the
next step's first), a step ahead, into a ring of six half-step slots; a block whose lanes
share one N gathers it once for all of them. The right-hand side and the RK4 update run
over the lanes with no branches (dead zones are selects) and no calls, and LLVM
vectorises them, with 512-bit vectors on AVX-512 processors
(:func:`gearmodel.dynamics.prefer_wide_vectors`) over 64-byte aligned buffers that the
kernels declare free of aliasing (:func:`gearmodel.dynamics.restrict_arrays`), each lane
loop one vector iteration (a trip count bounded by :data:`LANES`, lanes outer and
components inner). Friction
with its own passage time is evaluated per lane from the lane's time, at every stage, as
the direct path does. Blocks, sorted by cost, run on Python threads over nogil
kernels. This is the CPU analogue of the ensemble kernels of GPU ODE solvers (Utkarsh et
al. 2024, DiffEqGPU).

Differences from the direct path (:func:`gearmodel.bifurcation`): the phase is exact
(``pi q / N``) instead of the rounded ``w * (i h)``, the eccentric terms come from the
addition theorem, and no FMA contraction is used (so a lane's arithmetic does not depend
on its position in a vectorised loop). Results are therefore equal to the direct path to
rounding (tests and bench/ measure it), and bitwise independent of the block fill and the
thread count. Requires an unperturbed model, integer tooth numbers and "exact" sampling;
:func:`supported` says why not otherwise, and the API runs every other model on
:mod:`gearmodel.model.perturbed_lanes` (the forcing evaluated per lane).
"""

import math

import numpy as np
from numba import njit

from . import layout as L
from ..dynamics import (NONFINITE, OK, OUT_OF_BOUND, aligned_zeros, prefer_wide_vectors,
                        restrict_arrays, step_sizes, strided)
from .gear import friction_coefficient, mesh_stiffness

#: frequencies per block (8 doubles = one AVX-512 register, two AVX2 registers)
LANES = 8

# constant-vector layout of the block kernels (C_...)
(C_GPY, C_GPX, C_GGY, C_GGX, C_GH1, C_GH2, C_GH3, C_EPY, C_EPX, C_EGY, C_EGX, C_FPY,
 C_FPX, C_FGY, C_FGX, C_F0, C_SM, C_DF) = range(18)
NC = 18


def supported(p):
    """Returns None if the tabulated lanes can run ``p``, else the reason they cannot.

    Every other model runs on :mod:`gearmodel.model.perturbed_lanes`, which evaluates the
    forcing per lane and needs no tables (:func:`gearmodel.api.bifurcation` chooses).

    Parameters
    ----------
    p : GearParams
        The model.

    Returns
    -------
    str or None
        Why not (perturbed model, "nearest" sampling, non-integer tooth numbers), or None.
    """
    if p.sampling != "exact":
        return "nearest-step sampling has no integer number of steps per period"
    if p.perturbed:
        return "random perturbations move the mesh phase off the tables' grid"
    if p.z1 != round(p.z1) or p.z2 != round(p.z2) or p.z1 < 1 or p.z2 < 1:
        return "non-integer tooth numbers give no finite eccentric period"
    return None


def constants(p):
    """Returns the float64 constant vector of the block kernels for GearParams ``p``.

    Parameters
    ----------
    p : GearParams
        The model (read through ``p.pack(1.0)``: no constant depends on the frequency).

    Returns
    -------
    numpy.ndarray, shape (NC,), float64
        Damping ratios, stiffness ratios, static forces, the mesh sign and ``d_F``, at the
        ``C_*`` indices of this module.
    """
    pk = p.pack(1.0)
    c = np.zeros(NC)
    c[C_GPY], c[C_GPX] = pk[L.G_PY] + pk[L.D_PY], pk[L.G_PX] + pk[L.D_PX]
    c[C_GGY], c[C_GGX] = pk[L.G_GY] + pk[L.D_GY], pk[L.G_GX] + pk[L.D_GX]
    c[C_GH1], c[C_GH2] = pk[L.G_H1] + pk[L.D_CH1], pk[L.G_H2] + pk[L.D_CH2]
    c[C_GH3] = pk[L.G_H3] + pk[L.D_CH3]
    c[C_EPY], c[C_EPX], c[C_EGY], c[C_EGX] = (pk[L.E_PY], pk[L.E_PX], pk[L.E_GY],
                                              pk[L.E_GX])
    c[C_FPY], c[C_FPX], c[C_FGY], c[C_FGX], c[C_F0] = (pk[L.F_PY], pk[L.F_PX], pk[L.F_GY],
                                                       pk[L.F_GX], pk[L.F_0])
    c[C_SM] = -1.0 if pk[L.MESH_SIGN] == 0.0 else 1.0
    c[C_DF] = pk[L.D_F]
    return c


@njit(cache=True, error_model="numpy")
def _tables(p, N, z1, z2, rows):
    """Fills the 2N forcing rows of ``N`` steps per mesh period at the half-step phases
    theta = pi q / N, q < 2N: (eta, mu, sin theta, sin, cos of pi q / (N z1), sin, cos of
    pi q / (N z2)). The eccentric angle theta / z of the step after m whole mesh periods
    is 2 pi u / z + pi q / (N z) with u = m mod z, so the coarse table of :func:`_coarse`
    and these fine angles give it by the addition theorem (2N + z rows, not 2N z)."""
    for q in range(2 * N):
        th = math.pi * q / N
        rows[q, 0] = mesh_stiffness(th, p)
        rows[q, 1] = friction_coefficient(0.0, th, p)
        rows[q, 2] = math.sin(th)
        a1 = math.pi * q / (N * z1)
        a2 = math.pi * q / (N * z2)
        rows[q, 3] = math.sin(a1)
        rows[q, 4] = math.cos(a1)
        rows[q, 5] = math.sin(a2)
        rows[q, 6] = math.cos(a2)


def _coarse(z):
    """Returns the (z, 2) table of (sin, cos)(2 pi u / z), u < z."""
    a = 2.0 * np.pi * np.arange(z) / z
    return np.ascontiguousarray(np.stack([np.sin(a), np.cos(a)], axis=1))


@njit(cache=True, inline="always", error_model="numpy")
def _dz(u):
    """The dead zone of :func:`gearmodel.model.gear.dead_zone` as two selects (numba's min/max
    carry NaN branches that keep the lane loops from vectorising)."""
    c = u if u < 1.0 else 1.0
    c = c if c > -1.0 else -1.0
    return u - c


# Lane buffers are flat: component j of lane l is at [j * LANES + l]. With the literal
# stride LLVM sees every row of one buffer as one access group and vectorises the lane
# loops; with 2-D arrays (run-time row stride) it needs a run-time alias check per pair of
# rows, gives up past its threshold and the loops stay scalar (checked in the assembly).
L8 = LANES
# rows of the per-lane constant buffer A
A1S, A1C, A2R, AER, HR = range(5)
# rows of the per-lane forcing buffer F (one stage's forcing of every lane)
F_ETA, F_MU, F_STH, F_S1, F_C1, F_S2, F_C2 = range(7)
NF = 7
# rows of the per-lane integer buffer I: steps per period, first table row, the even
# half-step phase index q = 2 i mod 2N, whole periods mod z1 and mod z2, next event step,
# samples taken
I_N, I_OFF, I_Q, I_U1, I_U2, I_NEXT, I_K = range(7)
NI = 7
#: status of a lane whose frequency has finished (its result is written; no more checks)
DONE = -1


@njit(cache=True, inline="always", error_model="numpy")
def _forcing(F, fo, I, dq, rows, g1, g2, z1, z2, tpass, pk, i, A, frac, nu):
    """Writes the forcing of every lane at the half-step phase 2 i + dq (0 <= dq <= 4)
    into F[fo:]: a gather from each lane's table rows, the eccentric angle by the addition
    theorem, and the passage-time friction (``tpass``) at the lane's own time
    ``i h + frac h``, the time the direct path gives
    :func:`gearmodel.model.gear.friction_coefficient`. With ``nu == 1`` (every lane has
    lane 0's N, see :func:`_distinct`) lane 0's row is evaluated and copied to the others;
    otherwise ``nu == LANES``."""
    # a view of the slot and unsigned table indices: indices that LLVM can prove
    # non-negative need no wrap-around select, so the stores below may be vectors
    G = F[fo:fo + NF * L8]
    for l in range(nu):
        n2 = 2 * I[I_N * L8 + l]
        q = I[I_Q * L8 + l] + dq
        u1 = I[I_U1 * L8 + l]
        u2 = I[I_U2 * L8 + l]
        while q >= n2:
            q -= n2
            u1 = u1 + 1 if u1 + 1 < z1 else 0
            u2 = u2 + 1 if u2 + 1 < z2 else 0
        r = np.uint64(I[I_OFF * L8 + l] + q)
        v1, v2 = np.uint64(u1), np.uint64(u2)
        G[F_ETA * L8 + l] = rows[r, 0]
        G[F_MU * L8 + l] = rows[r, 1]
        G[F_STH * L8 + l] = rows[r, 2]
        su, cu, sv, cv = g1[v1, 0], g1[v1, 1], rows[r, 3], rows[r, 4]
        G[F_S1 * L8 + l] = su * cv + cu * sv
        G[F_C1 * L8 + l] = cu * cv - su * sv
        su, cu, sv, cv = g2[v2, 0], g2[v2, 1], rows[r, 5], rows[r, 6]
        G[F_S2 * L8 + l] = su * cv + cu * sv
        G[F_C2 * L8 + l] = cu * cv - su * sv
    if nu == 1:
        # every lane has lane 0's N, hence its phase indices: the same forcing, stored
        # as broadcasts (lane 0's values read first, so that the stores may be vectors)
        eta, mu, sth = G[F_ETA * L8], G[F_MU * L8], G[F_STH * L8]
        s1, c1, s2, c2 = G[F_S1 * L8], G[F_C1 * L8], G[F_S2 * L8], G[F_C2 * L8]
        for l in range(min(I.shape[0] // NI, L8)):
            G[F_ETA * L8 + l] = eta
            G[F_MU * L8 + l] = mu
            G[F_STH * L8 + l] = sth
            G[F_S1 * L8 + l] = s1
            G[F_C1 * L8 + l] = c1
            G[F_S2 * L8 + l] = s2
            G[F_C2 * L8 + l] = c2
    if tpass:
        for l in range(L8):
            h = A[HR * L8 + l]
            t = 0.0 + i * h
            if frac == 0.5:
                t = t + 0.5 * h
            elif frac == 1.0:
                t = t + h
            G[F_MU * L8 + l] = friction_coefficient(t, 0.0, pk)


@njit(cache=True, inline="always", error_model="numpy")
def _schedule(F, I, rows, g1, g2, z1, z2, tpass, pk, i, A, nu):
    """Returns the offsets in F of the forcing of step ``i``'s stages at half-steps
    2i, 2i + 1 and 2i + 2, after writing what is missing. With passage-time friction the
    three are evaluated now, into slots 0, 1, 2 (the friction needs the lane's own stage
    time, i h + dq h / 2). Otherwise F is a ring of six half-step slots (slot k mod 6):
    step i finds 2i .. 2i + 2 written and writes 2i + 3 and 2i + 4 for step i + 1, so
    each half-step is evaluated once (the last stage's phase is the next step's first)
    and a step's gather is done a step ahead. The same numbers either way: the table rows
    of half-step k depend on k only. One loop over the half-steps, so that the gather is
    inlined once (each inlined copy costs seconds of compilation)."""
    k = 2 * i
    first = 0 if tpass or i == 0 else 3
    last = 3 if tpass else 5
    for dq in range(first, last):
        slot = dq if tpass else (k + dq) % 6
        _forcing(F, slot * NF * L8, I, dq, rows, g1, g2, z1, z2, tpass, pk, i, A, 0.5 * dq,
                 nu)
    # the passage-time offsets written out: one ring expression for both cases was
    # measured 20 % slower on sweeps without passage time (LLVM lays out the step anew)
    if tpass:
        return 0, NF * L8, 2 * NF * L8
    return (k % 6) * NF * L8, ((k + 1) % 6) * NF * L8, ((k + 2) % 6) * NF * L8


@njit(cache=True, inline="always", error_model="numpy")
def _advance_phase(I, z1, z2):
    """Moves every lane's phase indices on by one step (two half-steps)."""
    for l in range(L8):
        q = I[I_Q * L8 + l] + 2
        if q >= 2 * I[I_N * L8 + l]:
            q = 0
            u1 = I[I_U1 * L8 + l] + 1
            u2 = I[I_U2 * L8 + l] + 1
            I[I_U1 * L8 + l] = u1 if u1 < z1 else 0
            I[I_U2 * L8 + l] = u2 if u2 < z2 else 0
        I[I_Q * L8 + l] = q


@njit(cache=True, inline="always", error_model="numpy")
def _lanes(X):
    """Returns the number of lanes of the structure-of-arrays state X (10 rows)."""
    # a run-time trip count bounded by LANES: a literal 8 would be unrolled into scalar
    # code; the bound lets LLVM vectorise each lane loop as one 512-bit iteration
    return min(X.shape[0] // 10, L8)


@njit(cache=True, inline="always", error_model="numpy")
def _rhs(X, K, A, F, fo, c):
    """Writes dX/dt of every lane into K with the lanes' forcing F[fo:]: the expressions
    and their order are those of :func:`gearmodel.model.gear.gear_rhs`."""
    # constants into locals, read once outside the lane loop
    g_h3 = c[C_GH3]
    sm = c[C_SM]
    gpy, gpx, ggy, ggx = c[C_GPY], c[C_GPX], c[C_GGY], c[C_GGX]
    gh1, gh2 = c[C_GH1], c[C_GH2]
    epy, epx, egy, egx = c[C_EPY], c[C_EPX], c[C_EGY], c[C_EGX]
    fpy, fpx, fgy, fgx, f0, df = c[C_FPY], c[C_FPX], c[C_FGY], c[C_FGX], c[C_F0], c[C_DF]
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
        fh = F[fo + F_ETA * L8 + l] * _dz(x9)
        ff = F[fo + F_MU * L8 + l] * (fh + 2.0 * g_h3 * x10)
        d2 = (-2.0 * gpy * x2 - epy * _dz(x1) - 2.0 * gh1 * x10 + sm * fh - fpy
              - A[A1S * L8 + l] * F[fo + F_S1 * L8 + l])
        d4 = (-2.0 * gpx * x4 - epx * _dz(x3) + ff - fpx
              - A[A1C * L8 + l] * F[fo + F_C1 * L8 + l])
        d6 = (-2.0 * ggy * x6 - egy * _dz(x5) + 2.0 * gh2 * x10 + fh + fgy
              + A[A2R * L8 + l] * F[fo + F_S2 * L8 + l])
        d8 = (-2.0 * ggx * x8 - egx * _dz(x7) - ff + fgx
              + A[A2R * L8 + l] * F[fo + F_C2 * L8 + l])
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
                         + A[AER * L8 + l] * F[fo + F_STH * L8 + l] + df + ff)


@njit(cache=True, inline="always", error_model="numpy")
def _trial(xt, X, A, hrow, a, k):
    """Writes the RK4 trial state ``xt = X + (a h) k`` of every lane (h in row ``hrow`` of
    A). Lanes outer, components inner: one vector iteration over the lanes does all ten
    components (an inner lane loop per component was vectorised at half width)."""
    for l in range(_lanes(X)):
        ah = a * A[hrow * L8 + l]
        for j in range(10):
            xt[j * L8 + l] = X[j * L8 + l] + ah * k[j * L8 + l]


@njit(cache=True, inline="always", error_model="numpy")
def _update(X, A, hrow, k1, k2, k3, k4):
    """Applies the RK4 update ``X += (h / 6) (k1 + 2 k2 + 2 k3 + k4)`` to every lane."""
    for l in range(_lanes(X)):
        h6 = A[hrow * L8 + l] / 6.0
        for j in range(10):
            m = j * L8 + l
            X[m] = X[m] + h6 * (k1[m] + 2.0 * k2[m] + 2.0 * k3[m] + k4[m])


@njit(cache=True, inline="always", error_model="numpy")
def _step(X, A, F, f0, f1, f2, c, k1, k2, k3, k4, xt):
    """One RK4 step of every lane with the stage forcing of F[f0:], F[f1:] (stages 2 and
    3) and F[f2:]."""
    _rhs(X, k1, A, F, f0, c)
    _trial(xt, X, A, HR, 0.5, k1)
    _rhs(xt, k2, A, F, f1, c)
    _trial(xt, X, A, HR, 0.5, k2)
    _rhs(xt, k3, A, F, f1, c)
    _trial(xt, X, A, HR, 1.0, k3)
    _rhs(xt, k4, A, F, f2, c)
    _update(X, A, HR, k1, k2, k3, k4)


@njit(cache=True, inline="always", error_model="numpy")
def _check(X, status, bound, scr):
    """Sets the status of lanes that left |x| <= bound or turned non-finite (the codes of
    :func:`gearmodel.dynamics._rk4._check`, first offending component first). ``scr``
    (2 LANES) is scratch for the vectorised screen."""
    nl = _lanes(X)
    # the screen, vectorised over the lanes (kept in registers across the components):
    # the largest |x| and sum(0 * x), NaN on inf/NaN
    for l in range(nl):
        big = 0.0
        nan = 0.0
        for j in range(10):
            a = abs(X[j * L8 + l])
            big = a if a > big else big
            nan += 0.0 * X[j * L8 + l]
        scr[l] = big
        scr[L8 + l] = nan
    for l in range(nl):
        if (scr[L8 + l] == 0.0 and scr[l] <= bound) or status[l] != OK:
            continue
        for j in range(10):
            v = X[j * L8 + l]
            if not np.isfinite(v):
                status[l] = NONFINITE
                break
            if abs(v) > bound:
                status[l] = OUT_OF_BOUND
                break


#: separations below this (times d0) are flushed to 0 at a renormalisation: subnormal
#: components slow the arithmetic several times (the direct kernel's rule)
_FLUSH = 1e-200


@njit(cache=True, inline="always", error_model="numpy")
def _renormalise(X, Y, l, d0, e, acc):
    """Benettin's renormalisation of lane l: its companion Y is moved back to the distance
    d0 from X along Y - X and ``acc[l]`` gains log(d / d0), as
    :func:`gearmodel.dynamics._lyapunov._benettin` does it; a companion merged with
    (d = 0: the largest representable contraction counted) or run away from the fiducial
    restarts on the diagonal, X + e."""
    d2 = 0.0
    for q in range(10):
        dq = Y[q * L8 + l] - X[q * L8 + l]
        d2 += dq * dq
    d = math.sqrt(d2)
    if d > 0.0 and np.isfinite(d):
        acc[l] += math.log(d / d0)
        s = d0 / d
        for q in range(10):
            dq = (Y[q * L8 + l] - X[q * L8 + l]) * s
            if abs(dq) < _FLUSH * d0:
                dq = 0.0
            Y[q * L8 + l] = X[q * L8 + l] + dq
    else:
        if d == 0.0:
            acc[l] += math.log(1e-300)
        for q in range(10):
            Y[q * L8 + l] = X[q * L8 + l] + e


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
# helpers cost no incref/decref calls per step (44% of the time in perf;
# bench/RESULTS.md: 1.57x, bitwise identical). nogil: Python threads run them in parallel
# (dynamics.threads.strided), which unlike a numba prange lets numba cache them on disk,
# so a new process does not recompile them (about 25 s per process otherwise).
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


# The thread bodies. _nrt=False: the block loop allocates nothing (the buffers come from
# the caller), and without numba's reference counting the arrays passed to the inlined
# helpers cost no incref/decref calls per step (44% of the time in perf;
# bench/RESULTS.md: 1.57x, bitwise identical). nogil: Python threads run them in parallel
# (see dynamics.threads.strided), which unlike numba's prange lets numba cache them on
# disk, so a new process does not recompile them (25 s per process otherwise).
@njit(cache=True, inline="always", error_model="numpy")
def _conclude(blocks, b, l, st, acc, lam, status_out):
    """Writes lane l's exponent (NaN unless its fiducial stayed OK) and status, once per
    frequency."""
    if _first(blocks, b, l):
        j = blocks[b, l]
        status_out[j] = st[l]
        lam[j] = acc[l] / acc[L8 + l] if st[l] == OK else np.nan


@njit(cache=True, inline="always", error_model="numpy")
def _finish(blocks, b, l, st, acc, lam, status_out):
    _conclude(blocks, b, l, st, acc, lam, status_out)
    st[l] = DONE


# as _section_blocks
@njit(cache=True, nogil=True, error_model="numpy", _nrt=False)
def _benettin_blocks(first, stride, blocks, Ns, offs, rows, g1, g2, W2s, Hs, c, c_p, lit,
                     z1, z2, tpass, pk, X0, n_transient, n_periods, d0, bound, lam,
                     status_out, X, A, st, acc_s, k1, k2, k3, k4, xt, F, I, Y, acc):
    """Benettin's maximal exponent of the frequencies of blocks first, first + stride, ...
    (as :func:`gearmodel.dynamics._lyapunov._benettin`: transient n_transient N steps,
    then fiducial and companion, renormalised every mesh period, over n_periods N steps).
    Lane l starts its companion after n_transient N_l steps and renormalises after every
    N_l further steps, n_periods times (I_K: 0 before the start, then 1 +
    renormalisations)."""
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
                I[I_NEXT * L8 + l] += N
                I[I_K * L8 + l] += 1
                if I[I_K * L8 + l] > n_periods:
                    _finish(blocks, b, l, st, acc, lam, status_out)
        for l in range(L8):
            if st[l] != DONE:
                _finish(blocks, b, l, st, acc, lam, status_out)


# as _section_blocks
@njit(cache=True, nogil=True, error_model="numpy", _nrt=False)
def _diagram_blocks(first, stride, blocks, Ns, offs, rows, g1, g2, W2s, Hs, c, c_p, lit,
                    z1, z2, tpass, pk, X0, n_transient, n_points, e_transient, n_periods,
                    d0, bound, out, status_s, lam, status_e, X, A, st, acc_s, k1, k2, k3,
                    k4, xt, F, I, Y, acc, J):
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
                I[I_NEXT * L8 + l] += N
                I[I_K * L8 + l] += 1
                if I[I_K * L8 + l] > n_periods:
                    _conclude(blocks, b, l, st, acc, lam, status_e)
                    J[3 * L8 + l] = 1
        for l in range(L8):
            if J[3 * L8 + l] == 0:
                _conclude(blocks, b, l, st, acc, lam, status_e)


# as _section_blocks
def _padded(n, dtype=np.float64):
    # 64-byte aligned (a 512-bit load that crosses a cache line costs two), 512 bytes of
    # padding at each end: no cache line shared with another thread's buffers (the
    # stage and forcing buffers are written every step)
    return aligned_zeros(n, dtype, align=64, pad=512)


def _buffers():
    """Returns one thread's lane buffers: state, per-lane constants, statuses, check
    scratch, the four RK4 stages, the trial state, the forcing ring (six half-steps), the
    integer lane data, the companion state and the Benettin sums."""
    f = _padded
    return (f(10 * L8), f(5 * L8), f(L8, np.int64), f(2 * L8), f(10 * L8), f(10 * L8),
            f(10 * L8), f(10 * L8), f(10 * L8), f(6 * NF * L8), f(NI * L8, np.int64),
            f(10 * L8), f(2 * L8))


def _diagram_buffers():
    """Returns :func:`_buffers` and the section schedule of :func:`_diagram_blocks` (next
    sample step, samples taken, section done, exponent done: 4 LANES integers)."""
    return _buffers() + (_padded(4 * L8, np.int64),)


class Plan:
    """Frequencies in blocks of LANES, sorted by their number of steps per period N.

    So a block's lanes need about the same number of steps; with one forcing table per
    distinct N, all in one array (``rows``; frequency j starts at row ``offs[j]``).

    Parameters
    ----------
    p : GearParams
        The model, one :func:`supported` accepts.
    omegas : numpy.ndarray, shape (n,), float64
        Mesh frequencies w_h*, > 0.
    h_max : float
        Largest RK4 step, ``0 < h_max <= 2 pi / max(omegas)``; the step rule of
        :func:`gearmodel.dynamics.step_sizes`, so both engines take the same steps.
    lanes : int, optional
        Frequencies per block, ``1 <= lanes <= LANES`` (default :data:`LANES`); fewer
        leave blocks padded (results do not depend on it).

    Attributes
    ----------
    H : numpy.ndarray, shape (n,)
        RK4 step of each frequency.
    N : numpy.ndarray, shape (n,), int64
        Steps per mesh period.
    blocks : numpy.ndarray, shape (n_blocks, LANES), int64
        Frequency indices, costly blocks first (a padded block repeats its last index).
    rows : numpy.ndarray, shape (sum of 2 N over distinct N, 7)
        The forcing tables.
    """

    def __init__(self, p, omegas, h_max, lanes=LANES):
        T = 2.0 * np.pi / omegas
        # the direct path's step rule, so both engines take the same steps
        self.H, n = step_sizes(T, h_max)
        self.N = n.astype(np.int64)
        self.W2 = omegas * omegas
        # costly frequencies first (threads take strided blocks), ties in grid order
        order = np.lexsort((np.arange(omegas.size), -self.N))
        # the full blocks of each N first, then the rest of every N: a block of one N
        # evaluates its forcing once for all its lanes (_distinct)
        uniform, rest = [], []
        for n in np.unique(self.N)[::-1]:
            group = order[self.N[order] == n]
            cut = group.size - group.size % lanes
            uniform += [group[a:a + lanes] for a in range(0, cut, lanes)]
            rest.append(group[cut:])
        rest = np.concatenate(rest)
        parts = uniform + [rest[a:a + lanes] for a in range(0, rest.size, lanes)]
        # a block not filled repeats its last frequency (computed, not written)
        blocks = np.array([np.concatenate([q, np.full(LANES - q.size, q[-1])])
                           for q in parts], dtype=np.int64)
        cost = self.N[blocks].max(axis=1)
        keep = np.argsort(-cost, kind="stable")     # costly blocks first
        self.blocks = blocks[keep]
        self.block_n = cost[keep]
        uniq = sorted(set(self.N.tolist()))
        start = np.cumsum([0] + [2 * n for n in uniq])
        where = dict(zip(uniq, start[:-1]))
        self.offs = np.array([where[n] for n in self.N.tolist()], dtype=np.int64)
        self.rows = np.empty((int(start[-1]), 7))
        pk = p.pack(1.0)
        z1, z2 = int(round(p.z1)), int(round(p.z2))
        for n in uniq:
            _tables(pk, n, z1, z2, self.rows[where[n]:where[n] + 2 * n])
        self.g1, self.g2 = _coarse(z1), _coarse(z2)
        self.z1, self.z2 = z1, z2
        self.pk = pk
        self.tpass = bool(p.friction != "none" and p.t_pass > 0)
        self.c = constants(p)
        self.c_p = np.array([p.rho_p, p.rho_g, p.z1, p.z2, p.e_v])
        self.literal = p.eccentric == "literal"

    def args(self):
        """Returns the plan's arguments of the block kernels, in their order.

        Returns
        -------
        tuple
            ``(blocks, N, offs, rows, g1, g2, W2, H, c, c_p, literal, z1, z2, tpass, pk)``.
        """
        return (self.blocks, self.N, self.offs, self.rows, self.g1, self.g2, self.W2,
                self.H, self.c, self.c_p, self.literal, self.z1, self.z2, self.tpass,
                self.pk)


def _states(x0, n):
    """Returns the (n, 10) initial states of the lanes: ``x0`` (10,) repeated, or (n, 10)."""
    x = np.asarray(x0, dtype=np.float64)
    if x.ndim == 1:
        x = np.broadcast_to(x, (n, x.size))
    if x.shape != (n, 10):
        raise ValueError(f"x0 must have shape (10,) or ({n}, 10), got {x.shape}")
    return np.ascontiguousarray(x)


def _unperturbed(noises):
    if noises is not None:
        raise ValueError("noises must be None: the tabulated lanes run unperturbed models "
                         "(gearmodel.model.perturbed_lanes runs the others)")


def section(p, omegas, n_transient, n_points, h_max, x0, bound, noises=None, lanes=LANES):
    """Returns ``(points (n, n_points, 10), status codes (n,), h (n,))`` of the ensemble path.

    Fixed-step RK4 (Hairer, Nørsett & Wanner 1993, sect. II.1) on tabulated forcing, lanes
    of frequencies in lock-step (the module docstring). The arguments are validated by the
    caller (:func:`gearmodel.bifurcation`).

    Parameters
    ----------
    p : GearParams
        The model, one :func:`supported` accepts.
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
        The model, one :func:`supported` accepts.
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
    """
    _unperturbed(noises)
    if renorm_periods != 1:
        raise ValueError(f"renorm_periods must be 1 on the tabulated lanes, got "
                         f"{renorm_periods}")
    plan = Plan(p, omegas, h_max, lanes)
    lam = np.full(omegas.size, np.nan)
    status = np.zeros(omegas.size, dtype=np.int64)
    strided(_benettin_blocks, plan.blocks.shape[0], *plan.args(), _states(x0, omegas.size),
            n_transient, n_periods, d0, bound, lam, status, buffers=_buffers)
    return lam, status


def diagram(p, omegas, n_transient, n_points, lyap_transient, lyap_periods, h_max, x0, d0,
            bound, lanes=LANES):
    """Returns ``(points, status, h, lam, lam_status)``: :func:`section` and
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
        The model, one :func:`supported` accepts.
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
    """
    plan = Plan(p, omegas, h_max, lanes)
    out = np.full((omegas.size, n_points, 10), np.nan)
    status = np.zeros(omegas.size, dtype=np.int64)
    lam = np.full(omegas.size, np.nan)
    lam_status = np.zeros(omegas.size, dtype=np.int64)
    strided(_diagram_blocks, plan.blocks.shape[0], *plan.args(), _states(x0, omegas.size),
            n_transient, n_points, lyap_transient, lyap_periods, d0, bound, out, status,
            lam, lam_status, buffers=_diagram_buffers)
    return out, status, plan.H, lam, lam_status
