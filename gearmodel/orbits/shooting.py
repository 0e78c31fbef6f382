"""One periodic orbit of the gear model: :class:`Orbit` and :func:`periodic_orbit`, shot
by damped Newton on the RK4 map (:func:`gearmodel.dynamics.shoot`)."""

import math
from dataclasses import dataclass, field

import numpy as np

from .. import api
from .. import dynamics as dyn
from ..dynamics import checks as v
from ..model.gear import gear_jac, gear_rhs
from ..model.params import PAPER_X0
from .forcing import _model, _periods, per_mesh_period, switching_surfaces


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
    the orbit (surface j of :data:`gearmodel.orbits.SURFACES` is crossed iff
    min < 0 < max); ``guess`` where Newton started: "given" (``x_guess``), "transient"
    (the section point after the transient) or "paper's state" (the transient diverged,
    so Newton started from the paper's initial state instead: said, not silent).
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
    guess: str = "given"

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
    lcm(k, Z) mesh periods (``forcing="exact"``; Z =
    :func:`gearmodel.orbits.forcing_periods`, 30 on the paper's parameters) or over k
    mesh periods (``"mesh"``; :mod:`gearmodel.orbits.forcing`), with the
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
    n = api.mesh_steps(omega, h_max)
    n_transient = v.integer("n_transient", n_transient, 0)
    T = 2.0 * math.pi / omega
    if x_guess is None:
        n_tr = -(-n_transient // m) * m
        x = api.poincare(p, omega, n_tr, 1, h_max=h_max)[0]
        guess = "transient"
        if not np.all(np.isfinite(x)):
            x, guess = PAPER_X0.copy(), "paper's state"
    else:
        x, guess = v.state("x_guess", x_guess, 10), "given"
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
                 int(o.iterations), n, forcing, ext, p.to_dict(), guess)
