"""The tabulated forcing of the lanes: which models it can run (:func:`supported`), its
tables over the half-step mesh phases ``pi q / N`` (built once per distinct N) and the
gather of each lane's forcing from them, a step ahead, into a ring of half-step slots.
"""

import math

import numpy as np
from numba import njit

from ..gear import friction_coefficient, mesh_stiffness
from .lanes import L8
from .layout import (F_C1, F_C2, F_ETA, F_MU, F_S1, F_S2, F_STH, HR, I_N, I_OFF, I_Q, I_U1,
                     I_U2, NF, NI)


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
def _forcing(F, fo, I, dq, rows, g1, g2, z1, z2, tpass, pk, i, A, frac, nu):
    """Writes the forcing of every lane at the half-step phase 2 i + dq (0 <= dq <= 4)
    into F[fo:]: a gather from each lane's table rows, the eccentric angle by the addition
    theorem, and the passage-time friction (``tpass``) at the lane's own time
    ``i h + frac h``, the time the direct path gives
    :func:`gearmodel.model.gear.friction_coefficient`. With ``nu == 1`` (every lane has
    lane 0's N, see :func:`gearmodel.model.ensemble.sweeps._distinct`) lane 0's row is
    evaluated and copied to the others; otherwise ``nu == LANES``."""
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
    # the passage-time offsets written out: one ring expression for both cases is slower
    # on sweeps without passage time (LLVM lays out the step anew)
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
