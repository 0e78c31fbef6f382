"""Single trajectories of the gear model at one mesh frequency: :func:`simulate` (every
RK4 step), :func:`poincare` (the stroboscopic section at the mesh period) and
:func:`portrait` (both, for a phase portrait).
"""

import numpy as np

from .. import dynamics as dyn
from ..dynamics import checks as v
from ..model import layout as L
from ..model.gear import gear_rhs
from ..model.perturbation import Perturbation, root_sequence
from .arguments import gear_params, initial_state, mesh_frequency, step


def simulate(p, omega, n_periods, *, h_max=0.05, seed=None, x0=None, every=1, t0=0.0):
    """Returns a :class:`gearmodel.dynamics.Trajectory` (``.t``, ``.x`` (n, 10),
    ``.status``) over ``n_periods`` mesh periods from time ``t0``, sampled every
    ``every`` RK4 steps.

    Parameters
    ----------
    p : GearParams
        The model (e.g. ``GearParams.paper()``).
    omega : float
        Mesh frequency w_h* (dimensionless), finite and > 0; the mesh period is
        ``T = 2 pi / omega``.
    n_periods : int
        Mesh periods integrated, >= 1 (``round(n_periods * T / h)`` RK4 steps).
    h_max : float, optional
        Largest RK4 step in dimensionless time, ``0 < h_max <= 2 pi / omega`` (default
        0.05); the step used is ``T / ceil(T / h_max)`` ("exact" sampling) or ``h_max``
        ("nearest", :attr:`GearParams.sampling`).
    seed : None, int or numpy.random.SeedSequence, optional
        Root of the random perturbations (used only when ``p.perturbed``); None (the
        default) draws fresh entropy, an integer >= 0 or a SeedSequence reproduces a run.
    x0 : array_like, shape (10,), optional
        Initial state in backlash units, finite (default None: the paper's
        :data:`gearmodel.model.params.PAPER_X0`).
    every : int, optional
        Keep every ``every``-th RK4 step, >= 1 (default 1: every step).
    t0 : float, optional
        Initial time, finite (default 0.0); the forcing phase is ``omega * t``.

    Returns
    -------
    gearmodel.dynamics.Trajectory
        ``.t`` (n,), ``.x`` (n, 10) in backlash units (NaN rows after a divergence),
        ``.status`` ("ok" or why it diverged) and ``.h``, the step used.

    Raises
    ------
    TypeError
        If ``p`` is not a :class:`GearParams` or a number has the wrong type.
    ValueError
        If ``omega``, ``h_max`` or ``t0`` is out of range (``h_max`` above the mesh
        period), ``n_periods`` or ``every`` < 1, or ``x0`` is not 10 finite numbers.
    """
    p = gear_params(p)
    omega = mesh_frequency(omega)
    n_periods = v.integer("n_periods", n_periods, 1)
    every = v.integer("every", every, 1)
    seed = v.seed("seed", seed)
    t0 = v.finite_real("t0", t0)
    x = initial_state(x0)
    h, nper = step(p, omega, h_max)
    n_steps = int(round(n_periods * nper))
    noise = None if not p.perturbed else Perturbation(p, h, root_sequence(seed), t0=t0,
                                                      omega=omega)
    return dyn.integrate(gear_rhs, x, p.pack(omega), h, n_steps, t0=t0, every=every,
                         bound=p.bound, noise=noise, noise_offset=L.NOISE0)


def portrait(p, omega, n_transient, n_periods=20, n_points=100, *, h_max=0.05, seed=None,
             x0=None):
    """Returns ``(trajectory, section)`` for a phase portrait and Poincare map: the
    section is :func:`poincare` (``n_points`` samples after ``n_transient`` periods), the
    trajectory the ``n_periods`` periods that follow its first point (a perturbed one is
    driven by child 1 of ``SeedSequence(seed)``, the section by child 0).

    Parameters
    ----------
    p : GearParams
        The model (e.g. ``GearParams.paper()``).
    omega : float
        Mesh frequency w_h* (dimensionless), finite and > 0; the mesh period is
        ``T = 2 pi / omega``.
    n_transient : int
        Mesh periods before the first section point, >= 0.
    n_periods : int, optional
        Mesh periods of the trajectory, >= 1 (default 20).
    n_points : int, optional
        Section points, >= 1 (default 100).
    h_max : float, optional
        Largest RK4 step in dimensionless time, ``0 < h_max <= 2 pi / omega`` (default
        0.05); the step used is ``T / ceil(T / h_max)`` ("exact" sampling) or ``h_max``
        ("nearest", :attr:`GearParams.sampling`).
    seed : None, int or numpy.random.SeedSequence, optional
        Root of the random perturbations (used only when ``p.perturbed``); None (the
        default) draws fresh entropy, an integer >= 0 or a SeedSequence reproduces a run.
    x0 : array_like, shape (10,), optional
        Initial state in backlash units, finite (default None: the paper's
        :data:`gearmodel.model.params.PAPER_X0`).

    Returns
    -------
    trajectory : gearmodel.dynamics.Trajectory
        Every RK4 step of the ``n_periods`` periods from the first section point (from
        ``x0`` at time 0 when that point is NaN, i.e. the section diverged).
    section : numpy.ndarray, shape (n_points, 10)
        :func:`poincare`'s samples (NaN from a divergence on).

    Raises
    ------
    TypeError
        If ``p`` is not a :class:`GearParams` or a number has the wrong type.
    ValueError
        As :func:`poincare` and :func:`simulate`.
    """
    p = gear_params(p)
    omega = mesh_frequency(omega)
    seed = v.seed("seed", seed)
    kids = root_sequence(seed).spawn(2)
    section = poincare(p, omega, n_transient, n_points, h_max=h_max, seed=kids[0], x0=x0)
    h, nper = step(p, omega, h_max)
    start = section[0] if np.all(np.isfinite(section[0])) else initial_state(x0)
    t0 = n_transient * int(round(nper)) * h if p.sampling == "exact" else \
        round(n_transient * nper) * h
    tr = simulate(p, omega, n_periods, h_max=h_max, seed=kids[1], x0=start, t0=t0)
    return tr, section


def poincare(p, omega, n_transient, n_points, *, h_max=0.05, seed=None, x0=None):
    """Returns the (n_points, 10) stroboscopic samples at t = k T, k = n_transient, ...
    (NaN from a divergence on; check ``np.isnan``). ``p.sampling`` picks exact or
    nearest-step sampling.

    Parameters
    ----------
    p : GearParams
        The model (e.g. ``GearParams.paper()``).
    omega : float
        Mesh frequency w_h* (dimensionless), finite and > 0; the mesh period is
        ``T = 2 pi / omega``.
    n_transient : int
        Mesh periods skipped before the first sample, >= 0.
    n_points : int
        Number of samples, >= 1.
    h_max : float, optional
        Largest RK4 step in dimensionless time, ``0 < h_max <= 2 pi / omega`` (default
        0.05); the step used is ``T / ceil(T / h_max)`` ("exact" sampling) or ``h_max``
        ("nearest", :attr:`GearParams.sampling`).
    seed : None, int or numpy.random.SeedSequence, optional
        Root of the random perturbations (used only when ``p.perturbed``); None (the
        default) draws fresh entropy, an integer >= 0 or a SeedSequence reproduces a run.
    x0 : array_like, shape (10,), optional
        Initial state in backlash units, finite (default None: the paper's
        :data:`gearmodel.model.params.PAPER_X0`).

    Returns
    -------
    numpy.ndarray, shape (n_points, 10), float64
        The states at ``t = k T``, ``k = n_transient, ..., n_transient + n_points - 1``
        (at the nearest step in "nearest" sampling), in backlash units; NaN rows from a
        divergence on.

    Raises
    ------
    TypeError
        If ``p`` is not a :class:`GearParams` or a number has the wrong type.
    ValueError
        If ``omega`` or ``h_max`` is out of range (``h_max`` above the mesh period),
        ``n_transient < 0``, ``n_points < 1`` or ``x0`` is not 10 finite numbers.
    """
    p = gear_params(p)
    omega = mesh_frequency(omega)
    seed = v.seed("seed", seed)
    x = initial_state(x0)
    T = 2.0 * np.pi / omega
    h, _ = step(p, omega, h_max)
    noise = Perturbation(p, h, root_sequence(seed), omega=omega) if p.perturbed else None
    tr = dyn.stroboscopic(gear_rhs, x, p.pack(omega), T, n_transient, n_points, h_max,
                          mode=p.sampling, bound=p.bound, noise=noise,
                          noise_offset=L.NOISE0)
    return tr.x
