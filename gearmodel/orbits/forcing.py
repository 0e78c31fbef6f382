"""The gear model as a periodic system: its forcing period, its switching surfaces, and
the checks every orbit tool of :mod:`gearmodel.orbits` shares.

The forcing period. The mesh terms (stiffness, transmission error, synchronous friction)
repeat every mesh period T = 2 pi / omega, but the eccentric terms run at omega / z1 and
omega / z2: with z1 = z2 = 30 the model is periodic only over Z = 30 mesh periods
(:func:`forcing_periods`: the least common multiple of the tooth numbers whose
eccentricity is non-zero; Z = 1 when rho_p = rho_g = 0). An orbit the book calls
"period-1" (one point on the mesh-period section) is strictly a fixed point of the
Z-fold map; a period-k one is a fixed point of the lcm(k, Z)-fold map. With
``forcing="exact"`` (the default of :func:`gearmodel.orbits.periodic_orbit`) that map is
shot; ``forcing="mesh"`` shoots the first mesh period's map x -> phi_{0 -> T}(x) instead,
as if the eccentric phase restarted every period (an approximation: on the paper's
parameters it moves the fold and the grazing near omega = 1.8 by less than 1e-4).
Multipliers are those of the map shot; ``multipliers_per_mesh_period`` are their
lcm(k, Z)-th roots (:func:`per_mesh_period`: modulus |mu|^(1/m); the angle is the root
nearest an eigenvalue of the first mesh period's monodromy, which fixes the 2 pi / m
ambiguity).

Clearances. The mesh (delta = x9) and the four bearings (x1, x3, x5, x7) have dead zones
of half-width 1 (every state is scaled by the backlash): ten switching surfaces
x_i = +-1 (:data:`SURFACES`), at whose crossings the RK4 steps are split, so the
monodromy keeps fourth order (:func:`gearmodel.dynamics.monodromy`).
"""

import math

import numpy as np

from .. import api
from ..dynamics import checks as v

#: the ten switching surfaces C[j] . x = d[j] (rows of :func:`switching_surfaces`)
SURFACES = ("y_p = +1", "y_p = -1", "x_p = +1", "x_p = -1", "y_g = +1", "y_g = -1",
            "x_g = +1", "x_g = -1", "delta = +1", "delta = -1")
#: the clearance of each surface
CLEARANCES = ("bearing p, y", "bearing p, y", "bearing p, x", "bearing p, x",
              "bearing g, y", "bearing g, y", "bearing g, x", "bearing g, x", "mesh", "mesh")
#: how the forcing period is handled (the module docstring)
FORCING = ("exact", "mesh")








def switching_surfaces():
    """Returns ``(C, d)``: the dead-zone boundaries x_i = +-1 of the four bearings and the
    mesh as surfaces C[j] . x = d[j], in the order of :data:`SURFACES`.

    Returns
    -------
    C : numpy.ndarray, shape (10, 10)
    d : numpy.ndarray, shape (10,)
    """
    C = np.zeros((10, 10))
    d = np.zeros(10)
    for j, i in enumerate((0, 2, 4, 6, 8)):
        C[2 * j, i] = C[2 * j + 1, i] = 1.0
        d[2 * j], d[2 * j + 1] = 1.0, -1.0
    return C, d


def forcing_periods(p):
    """Returns Z, the forcing period in mesh periods: the least common multiple of the
    tooth numbers whose eccentricity is non-zero (1 without eccentric terms).

    Parameters
    ----------
    p : GearParams

    Returns
    -------
    int
    """
    p = api.gear_params(p)
    z = [p.z1] if p.rho_p > 0 else []
    z += [p.z2] if p.rho_g > 0 else []
    if any(zi != round(zi) for zi in z):
        raise ValueError(f"z1, z2 must be integers for a periodic eccentric forcing, got "
                         f"{p.z1!r}, {p.z2!r}")
    return math.lcm(*(int(round(zi)) for zi in z)) if z else 1


def _model(p):
    """Returns ``p`` checked for a periodic, deterministic forcing."""
    p = api.gear_params(p)
    if p.perturbed:
        raise ValueError("periodic orbits need the unperturbed model: set every sigma_* to 0")
    if p.friction != "none" and p.t_pass > 0:
        raise ValueError("t_pass must be 0 (friction synchronous with the mesh) for a "
                         f"periodic forcing, got {p.t_pass!r}")
    return p


def _periods(p, k, forcing):
    """Returns (k, m): the orbit's section period and the mesh periods shot over."""
    k = v.integer("k", k, 1)
    v.choice("forcing", forcing, FORCING)
    return k, (math.lcm(k, forcing_periods(p)) if forcing == "exact" else k)




def per_mesh_period(mu, m, M1=None):
    """Returns the m-th roots of the multipliers ``mu`` of an m-mesh-period map: modulus
    |mu|^(1/m), the angle of the root nearest an eigenvalue of ``M1`` (the first mesh
    period's monodromy; principal root without it).

    Parameters
    ----------
    mu : (n,) complex array_like
    m : int >= 1
    M1 : None or (n, n) array_like

    Returns
    -------
    (n,) complex128 array
    """
    mu = np.asarray(mu, dtype=np.complex128)
    m = v.integer("m", m, 1)
    r = np.abs(mu) ** (1.0 / m)
    a = np.angle(mu) / m
    if M1 is None or m == 1 or not np.all(np.isfinite(M1)):
        return r * np.exp(1j * a)
    nu = np.linalg.eigvals(np.asarray(M1, dtype=np.float64))
    cand = a[:, None] + 2.0 * np.pi * np.arange(m)[None, :] / m          # (n, m)
    roots = r[:, None] * np.exp(1j * cand)
    dist = np.min(np.abs(roots[:, :, None] - nu[None, None, :]), axis=2)
    return roots[np.arange(mu.size), np.argmin(dist, axis=1)]
