"""Frequency sweeps that carry the state from one frequency to the next
(:func:`sweep_carried`): the hysteresis of a slow sweep up or down."""

import math

import numpy as np

from .. import api
from ..dynamics import checks as v
from .forcing import _model, forcing_periods

#: the orders a carried sweep visits the frequencies in
DIRECTIONS = ("up", "down")


def sweep_carried(p, omegas, direction="up", n_transient=300, n_points=60, h_max=0.05,
                  x0=None):
    """Returns a :class:`gearmodel.Bifurcation`: the stroboscopic samples at every
    frequency of ``omegas``, visited in increasing (``"up"``) or decreasing (``"down"``)
    order, each run starting from the state the previous one ended in (the hysteresis
    of a slow frequency sweep), unlike :func:`gearmodel.bifurcation` which restarts
    every frequency from ``x0``.

    The carried state is a sample at t = 0 modulo the forcing period (Z mesh periods,
    :func:`gearmodel.orbits.forcing_periods`), where every forcing term has phase 0, so
    restarting the clock at the next frequency keeps the phases continuous. Sequential
    over the frequencies (each needs the previous one's end).

    Parameters
    ----------
    p : GearParams
        The unperturbed model.
    omegas : (n,) array_like, strictly increasing, > 0
    direction : {"up", "down"} (default "up")
    n_transient : int >= 0, mesh periods per frequency before the samples (default 300,
        rounded up to a multiple of Z)
    n_points : int >= 1, samples per frequency (default 60)
    h_max : float > 0 (default 0.05)
    x0 : None or (10,) array_like, the state at the first frequency visited (default the
        paper's)

    Returns
    -------
    Bifurcation
        ``omega`` increasing as given, ``points`` (n, n_points, 10), ``settings`` with
        ``direction`` and ``engine`` = "carried".
    """
    p = _model(p)
    omegas = api.frequency_grid(omegas)
    v.choice("direction", direction, DIRECTIONS)
    Z = forcing_periods(p)
    n_tr = -(-v.integer("n_transient", n_transient, 0) // Z) * Z
    n_points = v.integer("n_points", n_points, 1)
    x = api.initial_state(x0)
    order = range(omegas.size) if direction == "up" else range(omegas.size - 1, -1, -1)
    pts = np.full((omegas.size, n_points, 10), np.nan)
    status = ["ok"] * omegas.size
    H = np.empty(omegas.size)
    carry = ((n_points - 1) // Z) * Z
    for j in order:
        H[j] = 2.0 * math.pi / omegas[j] / api.mesh_steps(omegas[j], h_max)
        pts[j] = api.poincare(p, omegas[j], n_tr, n_points, h_max=h_max, x0=x)
        if not np.all(np.isfinite(pts[j])):
            status[j] = "diverged"
            x = api.initial_state(x0)
            continue
        x = pts[j, carry]
    settings = dict(n_transient=n_tr, n_points=n_points, h_max=float(h_max),
                    seed_entropy=None, engine="carried", direction=direction)
    return api.Bifurcation(omegas, pts, status, H, p.to_dict(), settings)
