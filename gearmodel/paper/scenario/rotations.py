"""The rotation numbers on the torus born at a Neimark–Sacker point: runs started
:data:`OFFSET` off the unstable period-1 orbit (:func:`rotation_scan`) and whether
their section points wind around it (:func:`winds`)."""

import numpy as np

from ...services import cache
from .transitions import last_pass


#: the offset in delta from the unstable period-1 orbit of the rotation-number runs
OFFSET = 1e-3


def _rotations(p, branch, omegas, s):
    """The rotation numbers at ``omegas``, each from a state OFFSET off the period-1
    orbit shot from the branch's last pass (the brute-force runs together on lanes)."""
    x0s, guesses = [], []
    for w in omegas:
        o = cache.periodic_orbit(p, w, x_guess=last_pass(branch, w))
        x0 = None
        if o.converged:
            x0 = o.x.copy()
            x0[8] += OFFSET
        x0s.append(x0)
        guesses.append(o.x if o.converged else None)
    return cache.rotation_numbers(p, omegas, x0=x0s, x_guess=guesses,
                                  n_transient=s.rotation_transient,
                                  n_points=s.rotation_points)


def rotation_scan(p, branch, omegas, s):
    """Returns the :class:`gearmodel.orbits.Rotation` at each of ``omegas``, each run
    started :data:`OFFSET` off the period-1 orbit shot from the branch's last pass
    (as the rotation numbers of :func:`compute`; cached), the brute-force runs of all
    of them together on the ensemble lanes (:func:`gearmodel.rotation_numbers`).

    Parameters
    ----------
    p : GearParams
    branch : OrbitBranch
        The period-1 branch (its last pass through each frequency is the guess).
    omegas : sequence of float
    s : Settings
        ``rotation_transient`` and ``rotation_points`` are used.

    Returns
    -------
    tuple of Rotation
    """
    return tuple(_rotations(p, branch, [float(w) for w in omegas], s))


def winds(rotation, min_turns=1e-2, min_ratio=0.02):
    """Returns True when the section points of a :class:`gearmodel.orbits.Rotation`
    lie on a circle around its unstable period-1 orbit: status "ok", |rho| >
    ``min_turns`` (a rotation number near 0: the attractor reached does not encircle
    the orbit) and the smallest distance from the orbit at least ``min_ratio`` times
    the largest (points that pass close to the orbit are still leaving it, or lie on
    something other than a circle around it).

    Parameters
    ----------
    rotation : gearmodel.orbits.Rotation
    min_turns : float
        The least |rho| that counts as winding (default 0.01 turn per mesh period).
    min_ratio : float
        The least min/max ratio of the distances from the orbit (default 0.02).

    Returns
    -------
    bool
    """
    r = np.asarray(rotation.radius, dtype=float)
    if rotation.status != "ok" or not abs(rotation.rho) > min_turns or r.size == 0 \
            or not np.all(np.isfinite(r)):
        return False
    return bool(r.min() >= min_ratio * r.max())
