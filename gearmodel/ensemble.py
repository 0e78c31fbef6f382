"""Ensemble sweeps of the gear model: lanes of mesh frequencies advanced in lock-step with
the mesh-synchronous forcing read from tables.

Method. With the step ``h_j = T_j / N`` of frequency ``w_j`` (``T_j = 2 pi / w_j``, the
same ``N = ceil(T_j / h_max)`` as the direct path), the RK4 stage times ``t = q h_j / 2``
put the mesh phase at ``theta = w_j t = pi q / N`` for *every* frequency with that ``N``.
So the stiffness ratio, the friction coefficient (friction synchronous with the mesh), the
transmission-error sine and the eccentric sines/cosines (periods ``z1 T``, ``z2 T``) are the
same numbers at the same stage for all of them: they are tabulated once per ``N`` (2N
half-step phases; 2N z entries for the eccentric terms) and only the factor ``w_j^2``
differs per lane. Frequencies with equal ``N`` are grouped into blocks of :data:`LANES`
lanes stored structure-of-arrays in flat buffers (component j of lane l at j LANES + l),
so the inner loops over lanes have no branches (dead zones are selects), no calls and no
run-time alias checks, and LLVM vectorises them (AVX2/AVX-512 here); blocks run in
parallel (``prange`` over strided blocks, sorted by cost). This is the CPU analogue of the
ensemble kernels of GPU ODE solvers (Utkarsh et al. 2024, DiffEqGPU).

Differences from the direct path (:func:`gearmodel.bifurcation`): the phase is exact
(``pi q / N``) instead of the rounded ``w * (i h)``, and no FMA contraction is used (so a
lane's arithmetic does not depend on its position in a vectorised loop). Results are
therefore equal to the direct path to rounding (tests and bench/ measure it), and bitwise
independent of the block size and the thread count. Requires an unperturbed model, integer
tooth numbers, friction synchronous with the mesh (``t_pass = 0``) and "exact" sampling;
:func:`supported` says why not otherwise, and the API falls back to the direct path.
"""

import math

import numpy as np
from numba import get_num_threads, njit, prange

from . import layout as L
from .dynamics._rk4 import NONFINITE, OK, OUT_OF_BOUND
from .dynamics.integrate import step_size
from .gear import friction_coefficient, mesh_stiffness

#: frequencies per block (8 doubles = one AVX-512 register, two AVX2 registers)
LANES = 8

# constant-vector layout of the block kernels (C_...)
(C_GPY, C_GPX, C_GGY, C_GGX, C_GH1, C_GH2, C_GH3, C_EPY, C_EPX, C_EGY, C_EGX, C_FPY,
 C_FPX, C_FGY, C_FGX, C_F0, C_SM, C_DF) = range(18)
NC = 18


def supported(p):
    """Returns None if the ensemble path can run ``p``, else the reason it cannot."""
    if p.perturbed:
        return "random perturbations break the periodicity of the forcing"
    if p.friction != "none" and p.t_pass > 0:
        return "friction with its own passage time t is not synchronous with the mesh"
    if p.sampling != "exact":
        return "nearest-step sampling has no integer number of steps per period"
    if p.z1 != round(p.z1) or p.z2 != round(p.z2) or p.z1 < 1 or p.z2 < 1:
        return "non-integer tooth numbers give no finite eccentric period"
    return None


def constants(p):
    """Returns the float64 constant vector of the block kernels for GearParams ``p``."""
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
def _tables(p, N, z1, z2, mesh, e1, e2):
    """Fills the forcing tables of ``N`` steps per mesh period: ``mesh[q]`` = (eta, mu,
    sin theta) at theta = pi q / N, q < 2N; ``e1[r]`` = (sin, cos)(theta / z1) for
    r < 2 N z1, ``e2`` likewise for z2."""
    for q in range(2 * N):
        th = math.pi * q / N
        mesh[q, 0] = mesh_stiffness(th, p)
        mesh[q, 1] = friction_coefficient(0.0, th, p)
        mesh[q, 2] = math.sin(th)
    for r in range(2 * N * z1):
        a = math.pi * r / (N * z1)
        e1[r, 0] = math.sin(a)
        e1[r, 1] = math.cos(a)
    for r in range(2 * N * z2):
        a = math.pi * r / (N * z2)
        e2[r, 0] = math.sin(a)
        e2[r, 1] = math.cos(a)


@njit(cache=True, inline="always", error_model="numpy")
def _dz(u):
    """The dead zone of :func:`gearmodel.gear.dead_zone` as two selects (numba's min/max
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


@njit(cache=True, inline="always", error_model="numpy")
def _rhs(X, K, A, qm, r1, r2, mesh, e1, e2, c):
    """Writes dX/dt of every lane into K at the half-step phase indices ``qm`` (mesh
    table), ``r1``, ``r2`` (eccentric tables): the expressions and their order are those
    of :func:`gearmodel.gear.gear_rhs`."""
    eta = mesh[qm, 0]
    mu = mesh[qm, 1]
    sth = mesh[qm, 2]
    s1 = e1[r1, 0]
    c1 = e1[r1, 1]
    s2 = e2[r2, 0]
    c2 = e2[r2, 1]
    # constants into locals, read once outside the lane loop
    g_h3 = c[C_GH3]
    sm = c[C_SM]
    gpy, gpx, ggy, ggx = c[C_GPY], c[C_GPX], c[C_GGY], c[C_GGX]
    gh1, gh2 = c[C_GH1], c[C_GH2]
    epy, epx, egy, egx = c[C_EPY], c[C_EPX], c[C_EGY], c[C_EGX]
    fpy, fpx, fgy, fgx, f0, df = c[C_FPY], c[C_FPX], c[C_FGY], c[C_FGX], c[C_F0], c[C_DF]
    nl = X.shape[0] // 10      # a run-time trip count: a literal 8 is unrolled, not vectorised
    for l in range(nl):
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
        fh = eta * _dz(x9)
        ff = mu * (fh + 2.0 * g_h3 * x10)
        d2 = (-2.0 * gpy * x2 - epy * _dz(x1) - 2.0 * gh1 * x10 + sm * fh - fpy
              - A[A1S * L8 + l] * s1)
        d4 = -2.0 * gpx * x4 - epx * _dz(x3) + ff - fpx - A[A1C * L8 + l] * c1
        d6 = (-2.0 * ggy * x6 - egy * _dz(x5) + 2.0 * gh2 * x10 + fh + fgy
              + A[A2R * L8 + l] * s2)
        d8 = -2.0 * ggx * x8 - egx * _dz(x7) - ff + fgx + A[A2R * L8 + l] * c2
        K[l] = x2
        K[L8 + l] = d2
        K[2 * L8 + l] = x4
        K[3 * L8 + l] = d4
        K[4 * L8 + l] = x6
        K[5 * L8 + l] = d6
        K[6 * L8 + l] = x8
        K[7 * L8 + l] = d8
        K[8 * L8 + l] = x10
        K[9 * L8 + l] = (d2 - d6 - 2.0 * g_h3 * x10 - fh + f0 + A[AER * L8 + l] * sth + df
                         + ff)


@njit(cache=True, inline="always", error_model="numpy")
def _wrap(q, n):
    return q - n if q >= n else q


@njit(cache=True, inline="always", error_model="numpy")
def _step(X, i, A, N, z1, z2, mesh, e1, e2, c, k1, k2, k3, k4, xt):
    """One RK4 step of every lane from step index ``i`` (stage phases 2i, 2i+1, 2i+2)."""
    n = X.shape[0]
    nl = n // 10
    # table indices of the three stage phases (one integer division each per step)
    q0 = (2 * i) % (2 * N)
    r0 = (2 * i) % (2 * N * z1)
    s0 = (2 * i) % (2 * N * z2)
    qa, ra, sa = _wrap(q0 + 1, 2 * N), _wrap(r0 + 1, 2 * N * z1), _wrap(s0 + 1, 2 * N * z2)
    qb, rb, sb = _wrap(q0 + 2, 2 * N), _wrap(r0 + 2, 2 * N * z1), _wrap(s0 + 2, 2 * N * z2)
    _rhs(X, k1, A, q0, r0, s0, mesh, e1, e2, c)
    for j in range(10):
        for l in range(nl):
            xt[j * L8 + l] = X[j * L8 + l] + (0.5 * A[HR * L8 + l]) * k1[j * L8 + l]
    _rhs(xt, k2, A, qa, ra, sa, mesh, e1, e2, c)
    for j in range(10):
        for l in range(nl):
            xt[j * L8 + l] = X[j * L8 + l] + (0.5 * A[HR * L8 + l]) * k2[j * L8 + l]
    _rhs(xt, k3, A, qa, ra, sa, mesh, e1, e2, c)
    for j in range(10):
        for l in range(nl):
            xt[j * L8 + l] = X[j * L8 + l] + A[HR * L8 + l] * k3[j * L8 + l]
    _rhs(xt, k4, A, qb, rb, sb, mesh, e1, e2, c)
    for j in range(10):
        for l in range(nl):
            m = j * L8 + l
            h = A[HR * L8 + l]
            X[m] = X[m] + (h / 6.0) * (k1[m] + 2.0 * k2[m] + 2.0 * k3[m] + k4[m])


@njit(cache=True, inline="always", error_model="numpy")
def _check(X, status, bound, scr):
    """Sets the status of lanes that left |x| <= bound or turned non-finite (the codes of
    :func:`gearmodel.dynamics._rk4._check`, first offending component first). ``scr``
    (2 LANES) is scratch for the vectorised screen."""
    nl = X.shape[0] // 10
    # screen, vectorised over lanes: the largest |x| and sum(0 * x), NaN on inf/NaN
    for l in range(nl):
        scr[l] = 0.0
        scr[L8 + l] = 0.0
    for j in range(10):
        for l in range(nl):
            a = abs(X[j * L8 + l])
            scr[l] = a if a > scr[l] else scr[l]
            scr[L8 + l] += 0.0 * X[j * L8 + l]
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


@njit(cache=True, inline="always", error_model="numpy")
def _block_setup(b, blocks, W2s, Hs, c_p, X0, A, X, lit):
    for l in range(L8):
        j = blocks[b, l]
        w2 = W2s[j]
        A[HR * L8 + l] = Hs[j]
        a1c = c_p[0] * w2 / (c_p[2] * c_p[2])
        A[A1C * L8 + l] = a1c
        A[A1S * L8 + l] = c_p[0] * w2 / c_p[2] if lit else a1c
        A[A2R * L8 + l] = c_p[1] * w2 / (c_p[3] * c_p[3])
        A[AER * L8 + l] = c_p[4] * w2
        for k in range(10):
            X[k * L8 + l] = X0[k]


@njit(cache=True, inline="always", error_model="numpy")
def _store(X, blocks, b, out, k, st):
    for l in range(L8):
        j = blocks[b, l]
        if l > 0 and blocks[b, l - 1] == j:
            continue
        for q in range(10):
            out[j, k, q] = X[q * L8 + l] if st[l] == OK else np.nan


@njit(cache=True, inline="always", error_model="numpy")
def _write_status(blocks, b, st, status_out):
    for l in range(L8):
        j = blocks[b, l]
        if l == 0 or blocks[b, l - 1] != j:
            status_out[j] = st[l]


@njit(cache=True, error_model="numpy")
def _buffers():
    """Returns one thread's lane buffers: state, per-lane constants, statuses, check
    scratch, the four RK4 stages and the trial state (allocated once per thread)."""
    return (np.empty(10 * L8), np.empty(5 * L8), np.empty(L8, dtype=np.int64),
            np.empty(2 * L8), np.empty(10 * L8), np.empty(10 * L8), np.empty(10 * L8),
            np.empty(10 * L8), np.empty(10 * L8))


# _nrt=False: the block loop allocates nothing, and without numba's reference counting
# the arrays passed to the inlined step helpers cost no incref/decref calls per step
# (44% of the time in perf; bench/RESULTS.md: 1.57x, bitwise identical)
@njit(cache=True, error_model="numpy", _nrt=False)
def _block_section(b, blocks, N, mesh, e1, e2, W2s, Hs, c, c_p, lit, z1, z2, X0,
                   n_transient, n_points, bound, out, status_out, X, A, st, k1, k2, k3, k4,
                   xt, acc_s):
    """Integrates block ``b`` and writes its samples and statuses (see _sweep_section)."""
    _block_setup(b, blocks, W2s, Hs, c_p, X0, A, X, lit)
    st[:] = OK
    total = (n_transient + n_points - 1) * N
    k = 0
    if n_transient == 0:
        _store(X, blocks, b, out, 0, st)
        k = 1
    for i in range(total):
        _step(X, i, A, N, z1, z2, mesh, e1, e2, c, k1, k2, k3, k4, xt)
        _check(X, st, bound, acc_s)
        if (i + 1) % N == 0 and (i + 1) // N >= n_transient:
            _store(X, blocks, b, out, k, st)
            k += 1
    _write_status(blocks, b, st, status_out)


@njit(cache=False, parallel=True, error_model="numpy")
def _sweep_section(blocks, block_n, tab_index, mesh_t, e1_t, e2_t, W2s, Hs, c, c_p, lit,
                   z1, z2, X0, n_transient, n_points, bound, out, status_out):
    """Stroboscopic samples of every frequency: ``out[j, k]`` = state after
    (n_transient + k) N steps; ``status_out[j]``. ``blocks`` (nb, LANES) holds frequency
    indices (a padded block repeats its last index; only first occurrences are written).
    Thread ``th`` takes blocks th, th + nc, ... (blocks are sorted by cost)."""
    nb = blocks.shape[0]
    nc = min(nb, get_num_threads())
    for th in prange(nc):
        X, A, st, acc_s, k1, k2, k3, k4, xt = _buffers()
        for b in range(th, nb, nc):
            ti = tab_index[b]
            _block_section(b, blocks, block_n[b], mesh_t[ti], e1_t[ti], e2_t[ti], W2s, Hs,
                           c, c_p, lit, z1, z2, X0, n_transient, n_points, bound, out,
                           status_out, X, A, st, k1, k2, k3, k4, xt, acc_s)


_FLUSH = 1e-200


# _nrt=False: the block loop allocates nothing, and without numba's reference counting
# the arrays passed to the inlined step helpers cost no incref/decref calls per step
# (44% of the time in perf; bench/RESULTS.md: 1.57x, bitwise identical)
@njit(cache=True, error_model="numpy", _nrt=False)
def _block_benettin(b, blocks, N, mesh, e1, e2, W2s, Hs, c, c_p, lit, z1, z2, X0,
                    n_transient, n_periods, d0, bound, lam, status_out, X, Y, A, st, acc,
                    k1, k2, k3, k4, xt, acc_s):
    """Benettin's exponent of the lanes of block ``b`` (see _sweep_benettin)."""
    _block_setup(b, blocks, W2s, Hs, c_p, X0, A, X, lit)
    st[:] = OK
    acc[:] = 0.0
    i_acc = n_transient * N
    i_stop = i_acc + max(1, n_periods * N)
    e = d0 / math.sqrt(10.0)
    for i in range(i_stop):
        if i == i_acc:
            for m in range(10 * L8):
                Y[m] = X[m] + e
        _step(X, i, A, N, z1, z2, mesh, e1, e2, c, k1, k2, k3, k4, xt)
        _check(X, st, bound, acc_s)
        if i < i_acc:
            continue
        _step(Y, i, A, N, z1, z2, mesh, e1, e2, c, k1, k2, k3, k4, xt)
        if (i + 1 - i_acc) % N == 0:
            for l in range(L8):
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
                    # merged with or ran away from the fiducial: as the direct kernel
                    if d == 0.0:
                        acc[l] += math.log(1e-300)
                    for q in range(10):
                        Y[q * L8 + l] = X[q * L8 + l] + e
                acc[L8 + l] += N * A[HR * L8 + l]
    for l in range(L8):
        j = blocks[b, l]
        if l == 0 or blocks[b, l - 1] != j:
            status_out[j] = st[l]
            lam[j] = acc[l] / acc[L8 + l] if st[l] == OK else np.nan


@njit(cache=False, parallel=True, error_model="numpy")
def _sweep_benettin(blocks, block_n, tab_index, mesh_t, e1_t, e2_t, W2s, Hs, c, c_p, lit,
                    z1, z2, X0, n_transient, n_periods, d0, bound, lam, status_out):
    """Benettin's maximal exponent of every frequency (as
    :func:`gearmodel.dynamics._lyapunov._benettin`: transient n_transient N steps, then
    fiducial and companion, renormalised every mesh period, over n_periods N steps)."""
    nb = blocks.shape[0]
    nc = min(nb, get_num_threads())
    for th in prange(nc):
        X, A, st, acc_s, k1, k2, k3, k4, xt = _buffers()
        Y = np.empty(10 * L8)
        acc = np.empty(2 * L8)
        for b in range(th, nb, nc):
            ti = tab_index[b]
            _block_benettin(b, blocks, block_n[b], mesh_t[ti], e1_t[ti], e2_t[ti], W2s, Hs,
                            c, c_p, lit, z1, z2, X0, n_transient, n_periods, d0, bound,
                            lam, status_out, X, Y, A, st, acc, k1, k2, k3, k4, xt, acc_s)


class _Plan:
    """Frequencies grouped into blocks of equal N, with the forcing tables per N."""

    def __init__(self, p, omegas, h_max, lanes=LANES):
        T = 2.0 * np.pi / omegas
        # the direct path's step rule, so both engines take the same steps
        steps = [step_size(t, h_max) for t in T]
        Ns = np.array([int(n) for _, n in steps], dtype=np.int64)
        self.H = np.array([h for h, _ in steps])
        self.W2 = omegas * omegas
        blocks, block_n = [], []
        for N in sorted(set(Ns.tolist()), reverse=True):    # costly blocks first
            idx = np.flatnonzero(Ns == N)
            for a in range(0, idx.size, lanes):
                part = idx[a:a + lanes]
                # a block not filled repeats its last frequency (computed, not written)
                blocks.append(np.concatenate([part, np.full(LANES - part.size, part[-1])]))
                block_n.append(N)
        self.blocks = np.array(blocks, dtype=np.int64)
        self.block_n = np.array(block_n, dtype=np.int64)
        uniq = sorted(set(block_n), reverse=True)
        self.tab_index = np.array([uniq.index(N) for N in block_n], dtype=np.int64)
        z1, z2 = int(round(p.z1)), int(round(p.z2))
        nmax = max(uniq)
        self.mesh = np.zeros((len(uniq), 2 * nmax, 3))
        self.e1 = np.zeros((len(uniq), 2 * nmax * z1, 2))
        self.e2 = np.zeros((len(uniq), 2 * nmax * z2, 2))
        pk = p.pack(1.0)
        for ti, N in enumerate(uniq):
            _tables(pk, N, z1, z2, self.mesh[ti], self.e1[ti], self.e2[ti])
        self.z1, self.z2 = z1, z2
        self.c = constants(p)
        self.c_p = np.array([p.rho_p, p.rho_g, p.z1, p.z2, p.e_v])
        self.literal = p.eccentric == "literal"


def section(p, omegas, n_transient, n_points, h_max, x0, bound, lanes=LANES):
    """Returns ``(points (n, n_points, 10), status codes (n,), h (n,))`` of the ensemble
    path (arguments validated by the caller). ``lanes`` <= LANES fills blocks only that
    far (to check that results do not depend on the block fill)."""
    plan = _Plan(p, omegas, h_max, lanes)
    out = np.full((omegas.size, n_points, 10), np.nan)
    status = np.zeros(omegas.size, dtype=np.int64)
    _sweep_section(plan.blocks, plan.block_n, plan.tab_index, plan.mesh, plan.e1, plan.e2,
                   plan.W2, plan.H, plan.c, plan.c_p, plan.literal, plan.z1, plan.z2,
                   np.ascontiguousarray(x0, dtype=np.float64), n_transient, n_points,
                   bound, out, status)
    return out, status, plan.H


def max_lyapunov(p, omegas, n_transient, n_periods, h_max, x0, d0, bound, lanes=LANES):
    """Returns ``(lam (n,), status codes (n,))`` of the ensemble path (Benettin,
    renormalising every mesh period; arguments validated by the caller)."""
    plan = _Plan(p, omegas, h_max, lanes)
    lam = np.full(omegas.size, np.nan)
    status = np.zeros(omegas.size, dtype=np.int64)
    _sweep_benettin(plan.blocks, plan.block_n, plan.tab_index, plan.mesh, plan.e1, plan.e2,
                    plan.W2, plan.H, plan.c, plan.c_p, plan.literal, plan.z1, plan.z2,
                    np.ascontiguousarray(x0, dtype=np.float64), n_transient, n_periods, d0,
                    bound, lam, status)
    return lam, status
