"""Rotation numbers of the gear model's attractors around their period-1 orbit:
:func:`rotation_of` (the mean angle per iterate), :func:`rotation_number` and
:func:`rotation_numbers` (brute-force section points turning around a shot orbit)."""

from dataclasses import dataclass, field

import numpy as np

from .. import api
from ..dynamics import checks as v
from ..model import ensemble
from ..model.params import PAPER_X0
from .forcing import _model, forcing_periods
from .shooting import Orbit, periodic_orbit


def rotation_of(points, center, components=(8, 9)):
    """Returns the mean angle advanced per iterate, in turns, of the section points
    ``points`` around ``center`` in the plane of two state components.

    Method: the angle of points[i] - center[i] (center may be one point or one per
    iterate) in the (components[0], components[1]) plane; the increments between
    consecutive iterates are taken in (-1/2, 1/2] turn and averaged. On an invariant
    circle around a fixed point this is its rotation number (signed: positive
    counter-clockwise in that plane); a p/q-locked circle gives p/q exactly.

    Parameters
    ----------
    points : (n, dim) array_like, n >= 2
    center : (dim,) or (n, dim) array_like
    components : pair of ints (default (8, 9): delta, delta')

    Returns
    -------
    float
        In (-1/2, 1/2]; NaN if a point is not finite.
    """
    pts = np.asarray(points, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[0] < 2:
        raise ValueError(f"points must be an (n, dim) array with n >= 2, got shape "
                         f"{pts.shape}")
    c = np.broadcast_to(np.asarray(center, dtype=np.float64), pts.shape)
    i, j = components
    if not (0 <= i < pts.shape[1] and 0 <= j < pts.shape[1] and i != j):
        raise ValueError(f"components must be two distinct indices < {pts.shape[1]}, got "
                         f"{components!r}")
    r = pts - c
    if not np.all(np.isfinite(r[:, [i, j]])):
        return float("nan")
    ang = np.arctan2(r[:, j], r[:, i])
    inc = np.diff(ang) / (2.0 * np.pi)
    inc = inc - np.ceil(inc - 0.5)          # into (-1/2, 1/2]
    return float(np.mean(inc))


@dataclass(frozen=True)
class Rotation:
    """:func:`rotation_number`'s result: ``rho`` turns per mesh period, the ``orbit``
    around which it is measured, the section ``points`` (n, 10) at mesh periods, the
    ``radius`` (n,) distances from the orbit in the plane and ``status`` ("ok": an
    unstable orbit, the points turn around it; "stable orbit": the points spiral into
    it, ``rho`` is then the rotation of that transient; "no orbit": the shooting did
    not converge; "diverged")."""
    omega: float
    rho: float
    orbit: Orbit
    points: np.ndarray = field(repr=False)
    radius: np.ndarray = field(repr=False)
    status: str


def rotation_number(p, omega, n_transient=3000, n_points=3000, h_max=0.05,
                    components=(8, 9), x0=None, x_guess=None, forcing="exact",
                    engine="auto"):
    """Returns a :class:`Rotation`: the rotation number per mesh period of the attractor
    reached from ``x0`` around the period-1 orbit at ``omega`` (on an invariant circle
    born at a Neimark-Sacker point, the fixed point inside it is unstable).

    Method: the brute-force section points x_i (after a transient rounded up to a
    multiple of the forcing period; on the ensemble lanes or the direct path,
    ``engine``) are computed first; the period-1 orbit is shot (:func:`periodic_orbit`,
    ``forcing``) from their centroid (or ``x_guess``), and its section points x*_j at the
    mesh periods j = 0 .. periods - 1 are integrated; the x_i turn around
    x*_(i mod periods); the mean angle increment per mesh period in the ``components``
    plane is :func:`rotation_of`. Just past a Neimark-Sacker point it equals the angle
    of the critical multiplier per mesh period (tests/test_orbits.py checks it on the
    paper's parameters). It is :func:`rotation_numbers` at one frequency
    (bitwise the same result as within any batch).

    Parameters
    ----------
    p : GearParams
    omega : float > 0
    n_transient : int >= 0 (default 3000)
    n_points : int >= 2 (default 3000)
    h_max : float > 0 (default 0.05)
    components : pair of ints (default (8, 9))
    x0 : None or (10,) array_like, initial state of the brute-force run (default the
        paper's).
    x_guess : None or (10,) array_like, guess of the orbit (default the centroid of the
        section points).
    forcing : {"exact", "mesh"} (default "exact")
    engine : {"auto", "ensemble", "direct"} (default "auto"), the brute-force run's
        engine, as for :func:`gearmodel.bifurcation` ("auto": the tabulated lanes when
        they run the model, else the direct path; "ensemble" refuses a model they
        cannot run).

    Returns
    -------
    Rotation
    """
    omega = v.positive("omega", omega)
    return rotation_numbers(p, [omega], n_transient, n_points, h_max, components,
                            None if x0 is None else [x0], [x_guess], forcing, engine)[0]


def rotation_numbers(p, omegas, n_transient=3000, n_points=3000, h_max=0.05,
                     components=(8, 9), x0=None, x_guess=None, forcing="exact",
                     engine="auto"):
    """Returns a list of :class:`Rotation`, :func:`rotation_number` at each frequency of
    ``omegas``, the brute-force runs of all of them advanced together on the ensemble
    lanes (:func:`gearmodel.model.ensemble.section`, one initial state per lane; a
    frequency's result does not depend on the others, bitwise) or one after another on
    the direct path (``engine``). On the lanes the runs agree with the direct path to
    rounding, which a chaotic run amplifies: its rotation number is then that of another
    equally valid trajectory. The orbit shooting and its section points are per
    frequency, as in :func:`rotation_number`.

    Parameters
    ----------
    p : GearParams
        The unperturbed model.
    omegas : (n,) array_like
        Mesh frequencies w_h*, finite and > 0 (any order, repeats allowed).
    n_transient : int >= 0 (default 3000)
        Mesh periods before the points, rounded up to a multiple of the forcing period.
    n_points : int >= 2 (default 3000)
        Section points per frequency.
    h_max : float > 0 (default 0.05)
        Largest RK4 step, at most the shortest mesh period.
    components : pair of ints (default (8, 9))
        The plane the angle is measured in.
    x0 : None, (10,) or (n, 10) array_like
        Initial state(s) of the brute-force runs (default the paper's for all).
    x_guess : None or sequence of n (None or (10,) array_like)
        Guess of each frequency's orbit (default: the centroid of its section points).
    forcing : {"exact", "mesh"} (default "exact")
        The orbit's period (:func:`periodic_orbit`).
    engine : {"auto", "ensemble", "direct"} (default "auto")
        The brute-force runs' engine, as for :func:`rotation_number`.

    Returns
    -------
    list of Rotation
        One per frequency, in the order of ``omegas``.

    Raises
    ------
    ValueError
        If an argument is out of its range (naming it), ``x0`` or ``x_guess`` has the
        wrong length, or ``engine`` is "ensemble" for a model the lanes cannot run.
    """
    p = _model(p)
    om = np.atleast_1d(np.asarray(omegas, dtype=np.float64))
    if om.ndim != 1 or om.size == 0 or not np.all(np.isfinite(om)) or np.any(om <= 0):
        raise ValueError(f"omegas must be a non-empty 1-D array of finite numbers > 0, "
                         f"got {omegas!r}")
    n_points = v.integer("n_points", n_points, 2)
    n_transient = v.integer("n_transient", n_transient, 0)
    api.mesh_steps(float(om.max()), h_max)
    lanes = api.uses_tabulated_lanes(p, engine)
    n = om.size
    if x0 is None:
        X0 = np.tile(PAPER_X0, (n, 1))
    else:
        X0 = np.asarray(x0, dtype=np.float64)
        X0 = np.tile(X0, (n, 1)) if X0.ndim == 1 else X0
        if X0.shape != (n, 10):
            raise ValueError(f"x0 must have shape (10,) or ({n}, 10), got {X0.shape}")
        X0 = np.stack([v.state("x0", x, 10) for x in X0])
    guesses = [None] * n if x_guess is None else list(x_guess)
    if len(guesses) != n:
        raise ValueError(f"x_guess must hold {n} guesses (one per frequency), got "
                         f"{len(guesses)}")
    Z = forcing_periods(p) if forcing == "exact" else 1
    n_tr = -(-n_transient // Z) * Z
    if lanes:
        pts, _, _ = ensemble.section(p, om, n_tr, n_points, h_max, X0, p.bound)
    else:
        pts = np.stack([api.poincare(p, w, n_tr, n_points, h_max=h_max, x0=x)
                        for w, x in zip(om, X0)])
    return [_rotation(p, float(w), pts[j], guesses[j], n_points, Z, h_max, components,
                      forcing) for j, w in enumerate(om)]


def _rotation(p, omega, pts, x_guess, n_points, Z, h_max, components, forcing):
    """The :class:`Rotation` at ``omega`` from its brute-force section points ``pts``."""
    if x_guess is None and np.all(np.isfinite(pts)):
        # the centroid of an invariant circle lies near the fixed point inside it
        x_guess = pts[:(n_points // Z) * Z or n_points].mean(axis=0)
    orbit = periodic_orbit(p, omega, 1, x_guess, h_max, forcing)
    m = orbit.periods
    nan = np.full(n_points, np.nan)
    if not np.all(np.isfinite(pts)):
        return Rotation(omega, float("nan"), orbit, pts, nan, "diverged")
    if not orbit.converged:
        return Rotation(omega, float("nan"), orbit, pts, nan, "no orbit")
    star = api.poincare(p, omega, 0, m, h_max=h_max, x0=orbit.x)
    centers = star[np.arange(n_points) % m]
    i, j = components
    rad = np.hypot(pts[:, i] - centers[:, i], pts[:, j] - centers[:, j])
    rho = rotation_of(pts, centers, components)
    return Rotation(omega, rho, orbit, pts, rad, "stable orbit" if orbit.stable else "ok")
