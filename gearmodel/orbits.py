"""Periodic orbits of the gear model: shooting, continuation, rotation numbers, carried
sweeps and basins of attraction, on the engine's Floquet tools (:mod:`gearmodel.dynamics`).

The forcing period. The mesh terms (stiffness, transmission error, synchronous friction)
repeat every mesh period T = 2 pi / omega, but the eccentric terms run at omega / z1 and
omega / z2: with z1 = z2 = 30 the model is periodic only over Z = 30 mesh periods
(:func:`forcing_periods`: the least common multiple of the tooth numbers whose
eccentricity is non-zero; Z = 1 when rho_p = rho_g = 0). An orbit the book calls
"period-1" (one point on the mesh-period section) is strictly a fixed point of the
Z-fold map; a period-k one is a fixed point of the lcm(k, Z)-fold map. With
``forcing="exact"`` (the default of :func:`periodic_orbit`) that map is shot;
``forcing="mesh"`` shoots the first mesh period's map x -> phi_{0 -> T}(x) instead, as if
the eccentric phase restarted every period (an approximation: on the paper's parameters
it moves the fold at omega ~ 1.806 by 7e-5 and the grazing at 1.800 by 8e-5). Multipliers
are those of the map shot; ``multipliers_per_mesh_period`` are their lcm(k, Z)-th roots
(modulus |mu|^(1/m); the angle is the root nearest an eigenvalue of the first mesh
period's monodromy, which fixes the 2 pi / m ambiguity).

Clearances. The mesh (delta = x9) and the four bearings (x1, x3, x5, x7) have dead zones
of half-width 1 (every state is scaled by the backlash): ten switching surfaces
x_i = +-1 (:data:`SURFACES`), at whose crossings the RK4 steps are split, so the
monodromy keeps fourth order (:func:`gearmodel.dynamics.monodromy`).
"""

import math
from dataclasses import dataclass, field

import numpy as np

from . import api
from . import dynamics as dyn
from .dynamics import checks as v
from .model import ensemble
from .model import layout as L
from .model.gear import gear_jac, gear_rhs
from .model.params import PAPER_X0, GearParams

#: the ten switching surfaces C[j] . x = d[j] (rows of :func:`switching_surfaces`)
SURFACES = ("y_p = +1", "y_p = -1", "x_p = +1", "x_p = -1", "y_g = +1", "y_g = -1",
            "x_g = +1", "x_g = -1", "delta = +1", "delta = -1")
#: the clearance of each surface
CLEARANCES = ("bearing p, y", "bearing p, y", "bearing p, x", "bearing p, x",
              "bearing g, y", "bearing g, y", "bearing g, x", "bearing g, x", "mesh", "mesh")
#: how the forcing period is handled (module docstring)
FORCING = ("exact", "mesh")
#: parameters that may be continued besides "omega": real fields packed into p
#: (the tooth numbers and t_pass change the forcing period and are excluded)
CONTINUABLE = tuple(sorted(set(L.FIELD_INDEX) - {"z1", "z2", "t_pass"})) + ("bearing",)
_BEARING = ("eta_px", "eta_py", "eta_gx", "eta_gy")


def _params(p):
    if not isinstance(p, GearParams):
        raise TypeError(f"p must be a GearParams (e.g. GearParams.paper()), got "
                        f"{type(p).__name__}")
    return p


def _x0(x0):
    return PAPER_X0.copy() if x0 is None else v.state("x0", x0, 10)


def _engine(p, engine):
    """True when the ensemble lanes run (as :func:`gearmodel.bifurcation` decides)."""
    v.choice("engine", engine, api.ENGINES)
    why = ensemble.supported(p)
    if engine == "ensemble" and why is not None:
        raise ValueError(f"engine 'ensemble' cannot run this model: {why}; use "
                         f"engine='direct' or 'auto'")
    return engine != "direct" and why is None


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
    p = _params(p)
    z = [p.z1] if p.rho_p > 0 else []
    z += [p.z2] if p.rho_g > 0 else []
    if any(zi != round(zi) for zi in z):
        raise ValueError(f"z1, z2 must be integers for a periodic eccentric forcing, got "
                         f"{p.z1!r}, {p.z2!r}")
    return math.lcm(*(int(round(zi)) for zi in z)) if z else 1


def _model(p):
    """Returns ``p`` checked for a periodic, deterministic forcing."""
    p = _params(p)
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


def _n_steps(omega, h_max):
    """Steps per mesh period: ceil(T / h_max), the rule of :func:`gearmodel.poincare`."""
    T = 2.0 * math.pi / omega
    h_max = v.positive("h_max", h_max)
    if h_max > T:
        raise ValueError(f"h_max must be <= the mesh period 2*pi/omega = {T:.6g}, got "
                         f"{h_max!r}")
    return int(dyn.step_sizes(np.array([T]), h_max)[1][0])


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


# --------------------------------------------------------------------------------------
# one orbit
@dataclass(frozen=True)
class Orbit:
    """A periodic orbit of the gear model (:func:`periodic_orbit`).

    ``omega``; ``k`` the section period asked for (mesh periods); ``periods`` the mesh
    periods shot over (lcm(k, Z) with ``forcing="exact"``, else k); ``x`` (10,) the
    section point at t = 0; ``multipliers`` (10,) complex, of the map over ``periods``
    mesh periods, by modulus, largest first; ``multipliers_per_mesh_period`` their
    ``periods``-th roots; ``stable``; ``residual`` |phi(x) - x|_inf; ``status``
    ("converged", "not converged", "diverged"); ``iterations``; ``n_steps`` RK4 steps per
    mesh period; ``forcing``; ``extremes`` (10, 2): min and max of g_j = x_i -+ 1 along
    the orbit (surface j of :data:`SURFACES` is crossed iff min < 0 < max).
    """
    omega: float
    k: int
    periods: int
    x: np.ndarray
    multipliers: np.ndarray
    multipliers_per_mesh_period: np.ndarray
    stable: bool
    residual: float
    status: str
    iterations: int
    n_steps: int
    forcing: str
    extremes: np.ndarray = None
    params: dict = field(default_factory=dict)

    @property
    def converged(self):
        """Returns True when the shooting converged (``status == "converged"``).

        Returns
        -------
        bool
        """
        return self.status == "converged"

    @property
    def exponent(self):
        """Returns ln max|mu| / (periods T): the orbit's largest Floquet exponent per unit
        time (equal to its maximal Lyapunov exponent when it is stable).

        Returns
        -------
        float
        """
        return float(np.log(np.abs(self.multipliers[0]))
                     / (self.periods * 2.0 * np.pi / self.omega))


def periodic_orbit(p, omega, k=1, x_guess=None, h_max=0.05, forcing="exact",
                   n_transient=600, tol=1e-10, max_iter=30, split=True):
    """Returns an :class:`Orbit`: the k-periodic orbit (k points on the mesh-period
    section) of the gear model at ``omega``, its section point and Floquet multipliers.

    Method: damped Newton on x -> phi(x) - x, phi the RK4 map over ``periods`` =
    lcm(k, Z) mesh periods (``forcing="exact"``; Z = :func:`forcing_periods`, 30 on the
    paper's parameters) or over k mesh periods (``"mesh"``; module docstring), with the
    monodromy advanced with the state and the steps split at the ten dead-zone
    boundaries (:func:`gearmodel.dynamics.shoot`). Not converging is a status.

    Parameters
    ----------
    p : GearParams
        The unperturbed model (t_pass = 0 if there is friction).
    omega : float > 0
        Mesh frequency w_h*.
    k : int >= 1
        Section period in mesh periods (default 1). With Z = 30, k = 1, 2, 3, 5 ... all
        shoot the same 30-period map: ``x_guess`` decides which orbit is found.
    x_guess : None or (10,) array_like
        Initial guess; default the brute-force section point after ``n_transient`` mesh
        periods from the paper's initial state (:func:`gearmodel.poincare`).
    h_max : float > 0
        Largest RK4 step (default 0.05): ceil(T / h_max) steps per mesh period, as
        :func:`gearmodel.poincare` takes them.
    forcing : {"exact", "mesh"}
        The map shot (default "exact").
    n_transient : int >= 0
        Mesh periods before the default guess (rounded up to a multiple of ``periods``
        so that the guess lies at t = 0 of the forcing; default 600).
    tol : float > 0
        Newton tolerance |G|_inf <= tol (1 + |x|_inf) (default 1e-10).
    max_iter : int >= 0
        Newton steps (default 30).
    split : bool
        Split the steps at the dead-zone boundaries (default True). False shoots the
        brute-force RK4 map itself (the map :func:`gearmodel.poincare` iterates).

    Returns
    -------
    Orbit
    """
    p = _model(p)
    omega = v.positive("omega", omega)
    k, m = _periods(p, k, forcing)
    n = _n_steps(omega, h_max)
    n_transient = v.integer("n_transient", n_transient, 0)
    T = 2.0 * math.pi / omega
    if x_guess is None:
        n_tr = -(-n_transient // m) * m
        x = api.poincare(p, omega, n_tr, 1, h_max=h_max)[0]
        if not np.all(np.isfinite(x)):
            x = PAPER_X0.copy()
    else:
        x = v.state("x_guess", x_guess, 10)
    pk = p.pack(omega)
    switch = switching_surfaces() if split else None
    o = dyn.shoot(gear_rhs, gear_jac, x, pk, T, n, k=m, tol=tol, max_iter=max_iter,
                  bound=p.bound, switch=switch)
    mu = o.multipliers
    ext = None
    M1 = None
    if np.all(np.isfinite(o.x)):
        _, M1 = dyn.monodromy(gear_rhs, gear_jac, o.x, pk, 0.0, T, n, bound=p.bound,
                              switch=switch)
        lo, hi = dyn.surface_extremes(gear_rhs, o.x, pk, 0.0, m * T, m * n,
                                      switching_surfaces(), bound=p.bound)
        ext = np.column_stack([lo, hi])
    return Orbit(omega, k, m, o.x, mu, per_mesh_period(mu, m, M1),
                 bool(np.all(np.abs(mu) < 1.0)), float(o.residual), o.status,
                 int(o.iterations), n, forcing, ext, p.to_dict())


# --------------------------------------------------------------------------------------
# branches
@dataclass(frozen=True)
class BranchEvent:
    """A transition on an :class:`OrbitBranch`: ``kind`` (fold, branch-point,
    period-doubling, neimark-sacker, grazing), the parameter ``value``, the section
    point ``x``, the ``multipliers`` (of the map over ``periods`` mesh periods) and
    ``multipliers_per_mesh_period``, ``residual`` (distance of the critical multiplier
    or extreme from its critical value), and for a grazing the ``surface`` index into
    :data:`SURFACES`, its name ``surface_name``, the ``clearance`` and ``extreme``
    ("min" or "max": which extreme of x_i -+ 1 along the orbit passes 0)."""
    kind: str
    value: float
    x: np.ndarray
    multipliers: np.ndarray
    multipliers_per_mesh_period: np.ndarray
    residual: float
    surface: int = -1
    surface_name: str = ""
    clearance: str = ""
    extreme: str = ""


@dataclass(frozen=True)
class OrbitBranch:
    """A continued branch of periodic orbits (:func:`continuation`).

    ``parameter`` its name; ``values`` (n,); ``x`` (n, 10); ``multipliers`` (n, 10) of the
    map over ``periods`` mesh periods; ``multipliers_per_mesh_period`` (n, 10) their
    principal ``periods``-th roots;
    ``stable`` (n,); ``events`` tuple of :class:`BranchEvent`; ``extremes`` (n, 10, 2)
    min and max of each x_i -+ 1 along each orbit; ``status`` why it stopped (as
    :class:`gearmodel.dynamics.Branch`); ``omega`` (the fixed frequency, or NaN when
    omega is continued); ``k``, ``periods``, ``n_steps``, ``forcing``, ``params``.
    """
    parameter: str
    values: np.ndarray = field(repr=False)
    x: np.ndarray = field(repr=False)
    multipliers: np.ndarray = field(repr=False)
    multipliers_per_mesh_period: np.ndarray = field(repr=False)
    stable: np.ndarray = field(repr=False)
    events: tuple
    extremes: np.ndarray = field(repr=False)
    status: str
    omega: float
    k: int
    periods: int
    n_steps: int
    forcing: str
    params: dict = field(default_factory=dict)


def _parameter(parameter):
    """Returns the indices into ``p.pack`` of a continued parameter name."""
    if parameter == "omega":
        return [L.OMEGA]
    if parameter not in CONTINUABLE:
        raise ValueError(f"parameter must be 'omega' or one of {', '.join(CONTINUABLE)}; "
                         f"got {parameter!r}")
    names = _BEARING if parameter == "bearing" else (parameter,)
    return [L.FIELD_INDEX[nm] for nm in names]


def continuation(p, omega_start, omega_end=None, k=1, parameter="omega", omega=None,
                 x_guess=None, h_max=0.05, forcing="mesh", n_transient=600, ds=0.01,
                 ds_min=1e-6, ds_max=0.1, max_points=2000, tol=1e-10, max_iter=8,
                 event_tol=1e-8, jump_tol=1e-3):
    """Returns an :class:`OrbitBranch`: the k-periodic orbits of the gear model continued
    in ``parameter`` from ``omega_start`` to ``omega_end`` (for a parameter other than
    omega these are its start and end values, at the fixed frequency ``omega``), with
    their multipliers, stability and transitions.

    Method: pseudo-arclength continuation of the fixed points of the RK4 map
    (:func:`gearmodel.dynamics.continuation`), the steps split at the ten dead-zone
    boundaries, with fold, period-doubling, Neimark-Sacker and grazing events located by
    test functions. A parameter other than omega is continued as u = lam / |end - start|
    so that ``ds`` is a fraction of the interval. The number of steps per mesh period is
    fixed along the branch: ceil(T / h_max) at the lowest frequency.

    ``forcing`` defaults to "mesh" here (the first mesh period's map): single shooting
    over the exact 30-period map works on stable and mildly unstable orbits but not on
    the strongly unstable ones past the fold at omega ~ 1.806 (|mu| ~ 1e3 over 30
    periods: the corrector converges linearly and the step falls to ``ds_min``); on the
    stable parts the exact map's events lie within 1e-4 of the mesh map's
    (module docstring). Use "exact" on intervals without such orbits.

    Parameters
    ----------
    p : GearParams
        The unperturbed model; its fields are the values not continued.
    omega_start, omega_end : float
        The interval of the continued parameter (start != end; ``omega_end`` is required).
    k : int >= 1
        Section period in mesh periods (default 1).
    parameter : str
        "omega" (default), a real GearParams field packed into the kernels' vector
        (:data:`CONTINUABLE`, e.g. "k_w", "mu0", "e_v") or "bearing" (the four bearing
        stiffness ratios together).
    omega : None or float > 0
        The fixed mesh frequency when ``parameter`` is not "omega" (required then).
    x_guess : None or (10,) array_like
        Guess of the first section point; default the brute-force section point after
        ``n_transient`` periods (:func:`gearmodel.poincare`).
    h_max : float > 0
        Largest RK4 step at the lowest frequency (default 0.05).
    forcing : {"mesh", "exact"}
        The map continued (default "mesh", see above).
    n_transient : int >= 0
        Mesh periods before the default guess (default 600).
    ds, ds_min, ds_max, max_points, tol, max_iter, event_tol, jump_tol
        Step control and tolerances of :func:`gearmodel.dynamics.continuation`
        (defaults 0.01, 1e-6, 0.1, 2000, 1e-10, 8, 1e-8, 1e-3).

    Returns
    -------
    OrbitBranch
    """
    p = _model(p)
    if omega_end is None:
        raise ValueError("omega_end must be given (the end of the interval)")
    start = v.finite_real("omega_start", omega_start)
    end = v.finite_real("omega_end", omega_end)
    if start == end:
        raise ValueError(f"omega_end must differ from omega_start, got {start!r}")
    idx = _parameter(parameter)
    k, m = _periods(p, k, forcing)
    if parameter == "omega":
        if min(start, end) <= 0:
            raise ValueError(f"omega_start and omega_end must be > 0, got {start!r}, "
                             f"{end!r}")
        w_lo = min(start, end)
        n = _n_steps(w_lo, h_max)
        w0 = start
        base = p
        scale = 1.0
    else:
        if omega is None:
            raise ValueError(f"omega must be given to continue {parameter!r}")
        w0 = v.positive("omega", omega)
        n = _n_steps(w0, h_max)
        names = _BEARING if parameter == "bearing" else (parameter,)
        # both ends must be valid values of the field (GearParams validates them)
        for val in (start, end):
            try:
                p.replace(**{nm: val for nm in names})
            except ValueError as exc:
                raise ValueError(f"omega_start/omega_end: {exc}") from None
        base = p.replace(**{nm: start for nm in names})
        scale = abs(end - start)
    pk = base.pack(w0)
    if x_guess is None:
        n_tr = -(-v.integer("n_transient", n_transient, 0) // m) * m
        x = api.poincare(base, w0, n_tr, 1, h_max=h_max)[0]
        if not np.all(np.isfinite(x)):
            x = PAPER_X0.copy()
    else:
        x = v.state("x_guess", x_guess, 10)

    def p_of(u):
        q = pk.copy()
        for i in idx:
            q[i] = u * scale
        return q

    if parameter == "omega":
        def period(u):
            # an iterate of the corrector may stray to omega <= 0: keep the period finite
            return 2.0 * math.pi / max(abs(u), 1e-3 * w_lo)
    else:
        period = 2.0 * math.pi / w0
    C, d = switching_surfaces()
    br = dyn.continuation(gear_rhs, gear_jac, x, pk, p_of, start / scale, end / scale,
                          period, n, k=m, ds=ds, ds_min=ds_min, ds_max=ds_max,
                          max_points=max_points, tol=tol, max_iter=max_iter,
                          event_tol=event_tol, jump_tol=jump_tol, bound=p.bound,
                          switch=(C, d))
    values = br.values * scale
    per = np.array([per_mesh_period(mu, m) for mu in br.multipliers]) if values.size \
        else np.empty((0, 10), complex)
    events = tuple(BranchEvent(e.kind, float(e.value * scale), e.x, e.multipliers,
                               per_mesh_period(e.multipliers, m), float(e.residual),
                               e.surface, SURFACES[e.surface] if e.surface >= 0 else "",
                               CLEARANCES[e.surface] if e.surface >= 0 else "", e.extreme)
                   for e in br.events)
    ext = br.extremes if br.extremes is not None else np.empty((0, 10, 2))
    return OrbitBranch(parameter, values, br.x, br.multipliers, per, br.stable, events,
                       ext, br.status, np.nan if parameter == "omega" else w0, k, m, n,
                       forcing, p.to_dict())


# --------------------------------------------------------------------------------------
# rotation numbers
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
    plane is :func:`rotation_of`. Just past the Neimark-Sacker point at omega = 1.7966
    (paper parameters) it equals the angle of the critical multiplier per mesh period,
    0.2645 turns (tests/test_orbits.py). It is :func:`rotation_numbers` at one frequency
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
    _n_steps(float(om.max()), h_max)
    lanes = _engine(p, engine)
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


# --------------------------------------------------------------------------------------
# sweeps that carry the state, and basins
DIRECTIONS = ("up", "down")


def sweep_carried(p, omegas, direction="up", n_transient=300, n_points=60, h_max=0.05,
                  x0=None):
    """Returns a :class:`gearmodel.Bifurcation`: the stroboscopic samples at every
    frequency of ``omegas``, visited in increasing (``"up"``) or decreasing (``"down"``)
    order, each run starting from the state the previous one ended in (the hysteresis
    of a slow frequency sweep), unlike :func:`gearmodel.bifurcation` which restarts
    every frequency from ``x0``.

    The carried state is a sample at t = 0 modulo the forcing period (Z mesh periods,
    :func:`forcing_periods`), where every forcing term has phase 0, so restarting the
    clock at the next frequency keeps the phases continuous. Sequential over the
    frequencies (each needs the previous one's end).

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
    omegas = v.grid("omegas", omegas)
    if np.any(omegas <= 0):
        raise ValueError("omegas must be > 0")
    v.choice("direction", direction, DIRECTIONS)
    Z = forcing_periods(p)
    n_tr = -(-v.integer("n_transient", n_transient, 0) // Z) * Z
    n_points = v.integer("n_points", n_points, 1)
    x = _x0(x0)
    order = range(omegas.size) if direction == "up" else range(omegas.size - 1, -1, -1)
    pts = np.full((omegas.size, n_points, 10), np.nan)
    status = ["ok"] * omegas.size
    H = np.empty(omegas.size)
    carry = ((n_points - 1) // Z) * Z
    for j in order:
        H[j] = 2.0 * math.pi / omegas[j] / _n_steps(omegas[j], h_max)
        pts[j] = api.poincare(p, omegas[j], n_tr, n_points, h_max=h_max, x0=x)
        if not np.all(np.isfinite(pts[j])):
            status[j] = "diverged"
            x = _x0(x0)
            continue
        x = pts[j, carry]
    settings = dict(n_transient=n_tr, n_points=n_points, h_max=float(h_max),
                    seed_entropy=None, engine="carried", direction=direction)
    return api.Bifurcation(omegas, pts, status, H, p.to_dict(), settings)


@dataclass(frozen=True)
class Basins:
    """:func:`basins`' result: ``labels`` (n_v, n_u) int, the attractor reached from the
    initial state with x[components[0]] = u[c], x[components[1]] = v[r] (-1: diverged);
    ``attractors`` a tuple of dicts (label, period, point (10,) the last sample of its
    most settled member, centroid (10,), count, points (period, 10)); ``period`` (n_v, n_u) the section period of each end state (0: not
    periodic up to ``max_period``); ``omega``, ``u``, ``v``, ``components``,
    ``settings``."""
    omega: float
    u: np.ndarray = field(repr=False)
    v: np.ndarray = field(repr=False)
    components: tuple
    labels: np.ndarray = field(repr=False)
    period: np.ndarray = field(repr=False)
    attractors: tuple
    settings: dict = field(default_factory=dict)


def basins(p, omega, grid, components=(8, 9), x0=None, n_transient=600, n_points=None,
           h_max=0.05, tol=1e-2, period_tol=1e-3, max_period=32, engine="auto"):
    """Returns :class:`Basins`: the attractor reached from every initial state of a 2-D
    grid of two state components at ``omega``, the others fixed.

    Method: every grid state is integrated ``n_transient`` mesh periods (rounded up to a
    multiple of the forcing period Z) and ``n_points`` more are sampled, in parallel
    over the states: on the ensemble lanes (:mod:`gearmodel.model.ensemble`; every lane
    at the same omega, so all share one forcing table), or one row per state of
    :func:`gearmodel.dynamics.sweep_stroboscopic` (``engine``). Each end sequence gets
    its section period (the least q <= ``max_period`` with |x_{i+q} - x_i| <=
    ``period_tol`` on (delta, delta') over the samples; 0 if none). Sequences are
    labelled by their centroid in (delta, delta'), which settles long before the points
    do when the transient spirals in slowly (per-mesh-period multipliers of 0.99 near
    the Neimark-Sacker point): the most settled sequence left founds an attractor, and
    every sequence whose centroid lies within ``tol`` (max norm) of its centroid joins
    it; an attractor's period is the most frequent non-zero period of its members (0:
    none periodic within ``period_tol``: a torus, chaos, or a transient not yet settled;
    lengthen ``n_transient`` to tell them apart).

    Parameters
    ----------
    p : GearParams
        The unperturbed model.
    omega : float > 0
    grid : pair (u, v) of 1-D array_likes, the values of components[0] and
        components[1] (finite)
    components : pair of distinct ints in [0, 10) (default (8, 9): delta, delta')
    x0 : None or (10,) array_like, the other components (default the paper's state)
    n_transient : int >= 0 (default 600)
    n_points : None or int >= 1, samples per state (default 2 Z, at least 2 max_period)
    h_max : float > 0 (default 0.05)
    tol : float > 0, the clustering distance of centroids (default 1e-2)
    period_tol : float > 0, the period test's tolerance (default 1e-3)
    max_period : int >= 1 (default 32)
    engine : {"auto", "ensemble", "direct"}
        As for :func:`gearmodel.bifurcation` (default "auto": the ensemble lanes when the
        model allows them).

    Returns
    -------
    Basins
    """
    p = _model(p)
    omega = v.positive("omega", omega)
    try:
        gu, gv = grid
    except (TypeError, ValueError):
        raise ValueError("grid must be a pair (u, v) of 1-D arrays") from None
    gu = np.asarray(gu, dtype=np.float64).ravel()
    gv = np.asarray(gv, dtype=np.float64).ravel()
    if gu.size == 0 or gv.size == 0 or not (np.all(np.isfinite(gu))
                                            and np.all(np.isfinite(gv))):
        raise ValueError("grid must hold two non-empty, finite 1-D arrays")
    ci, cj = components
    if not (0 <= ci < 10 and 0 <= cj < 10 and ci != cj):
        raise ValueError(f"components must be two distinct indices in [0, 10), got "
                         f"{components!r}")
    tol = v.positive("tol", tol)
    period_tol = v.positive("period_tol", period_tol)
    max_period = v.integer("max_period", max_period, 1)
    Z = forcing_periods(p)
    n_tr = -(-v.integer("n_transient", n_transient, 0) // Z) * Z
    n_points = max(2 * Z, 2 * max_period) if n_points is None else \
        v.integer("n_points", n_points, 1)
    base = _x0(x0)
    X = np.tile(base, (gv.size * gu.size, 1))
    U, V = np.meshgrid(gu, gv)
    X[:, ci] = U.ravel()
    X[:, cj] = V.ravel()
    T = 2.0 * math.pi / omega
    _n_steps(omega, h_max)
    if _engine(p, engine):
        pts, codes, _ = ensemble.section(p, np.full(X.shape[0], omega), n_tr, n_points,
                                         h_max, X, p.bound)
        status = [dyn.STATUS_NAMES[int(c)] for c in codes]
    else:
        P = np.tile(p.pack(omega), (X.shape[0], 1))
        pts, status, _ = dyn.sweep_stroboscopic(gear_rhs, X, P, np.full(X.shape[0], T),
                                                n_tr, n_points, h_max, bound=p.bound)
    labels, period, attractors = _label(pts, status, tol, period_tol, max_period)
    settings = dict(n_transient=n_tr, n_points=n_points, h_max=float(h_max), tol=tol,
                    period_tol=period_tol, max_period=max_period, x0=base,
                    engine=engine)
    return Basins(omega, gu, gv, (ci, cj), labels.reshape(gv.size, gu.size),
                  period.reshape(gv.size, gu.size), tuple(attractors), settings)


def _label(pts, status, tol, period_tol, max_period):
    """Returns (labels, periods, attractors) of the sample sequences ``pts`` (n, m, 10)."""
    n, m, _ = pts.shape
    q = pts[:, :, 8:10]
    period = np.zeros(n, dtype=np.int64)
    for per in range(min(max_period, m - 1), 0, -1):
        ok = np.all(np.abs(q[:, per:] - q[:, :-per]) <= period_tol, axis=(1, 2))
        period[ok] = per
    labels = np.full(n, -1, dtype=np.int64)
    alive = np.array([s == "ok" for s in status]) & np.all(np.isfinite(q), axis=(1, 2))
    cen = np.where(alive[:, None], q.mean(axis=1) if m else 0.0, np.nan)      # (n, 2)
    spread = np.max(np.abs(q - cen[:, None, :]), axis=(1, 2))
    attractors = []
    todo = np.nonzero(alive)[0]
    while todo.size:
        # the most settled sequence left founds an attractor; every sequence whose
        # centroid lies within tol of its centroid joins it
        j = todo[np.argmin(spread[todo])]
        d = np.max(np.abs(cen[todo] - cen[j]), axis=1)
        mine = todo[d <= tol]
        lab = len(attractors)
        labels[mine] = lab
        pers = period[mine][period[mine] > 0]
        per = int(np.bincount(pers).argmax()) if pers.size else 0
        attractors.append(dict(label=lab, period=per, point=pts[j, -1].copy(),
                               centroid=pts[j].mean(axis=0), count=int(mine.size),
                               points=pts[j, -max(per, 1):].copy()))
        todo = np.setdiff1d(todo, mine, assume_unique=True)
    return labels, period, attractors
