"""Lyapunov exponents and growth rates of the gear model: the maximal exponent at one
frequency (:func:`max_lyapunov`) or over a grid (:func:`lyapunov_curve`, a
:class:`LyapunovCurve`; with the diagram in one run, :func:`bifurcation_and_lyapunov`) by
Benettin's two-trajectory method, the spectrum by QR on the variational equations
(:func:`lyapunov_spectrum`), and the growth rate of the frozen-time linearisation in
contact (:func:`contact_growth_rate`).
"""

from dataclasses import dataclass, field

import numpy as np

from .. import dynamics as dyn
from ..dynamics import STATUS_NAMES
from ..dynamics import checks as v
from ..model import ensemble
from ..model import layout as L
from ..model.gear import gear_jac, gear_rhs
from .arguments import (frequency_grid, gear_params, initial_state, mesh_frequency, step,
                        steps, sweep_lanes)
from .diagrams import Bifurcation, bifurcation, bifurcation_settings
from .sweeps import ENSEMBLE_BLOCK_FACTOR, frequency_noises, run_blocks, seed_entropy


def _curve_settings(n_transient, n_periods, h_max, renorm_periods, root, engine):
    """Returns the ``settings`` of a :class:`LyapunovCurve` (as
    :func:`~gearmodel.api.diagrams.bifurcation_settings`)."""
    return dict(n_transient=n_transient, n_periods=n_periods, h_max=float(h_max),
                renorm_periods=renorm_periods, seed_entropy=seed_entropy(root), engine=engine)


def max_lyapunov(p, omega, n_transient=2000, n_periods=2000, *, h_max=0.05, seed=None,
                 x0=None, renorm_periods=1, d0=1e-8, with_error=False):
    """Returns the maximal Lyapunov exponent (per unit dimensionless time) at ``omega``.

    Benettin's two-trajectory method (no Jacobian, valid for the non-smooth model); the
    companion starts after ``n_transient`` periods, the average runs over ``n_periods``,
    renormalising every ``renorm_periods`` mesh periods. NaN if the trajectory diverges.
    It is :func:`lyapunov_curve` at the one frequency (direct engine).

    Parameters
    ----------
    p : GearParams
        The model (e.g. ``GearParams.paper()``).
    omega : float
        Mesh frequency w_h* (dimensionless), finite and > 0; the mesh period is
        ``T = 2 pi / omega``.
    n_transient : int, optional
        Mesh periods before the companion starts, >= 0 (default 2000).
    n_periods : int, optional
        Mesh periods averaged over, >= 1 (default 2000).
    h_max : float, optional
        Largest RK4 step in dimensionless time, ``0 < h_max <= 2 pi / omega`` (default
        0.05); the step used is ``T / ceil(T / h_max)`` ("exact" sampling) or ``h_max``
        ("nearest", :attr:`GearParams.sampling`).
    seed : None, int or numpy.random.SeedSequence, optional
        Root of the perturbations (used only when ``p.perturbed``; child 0 of
        ``SeedSequence(seed)`` drives both trajectories); None (the default) draws fresh
        entropy.
    x0 : array_like, shape (10,), optional
        Initial state in backlash units, finite (default None: the paper's
        :data:`gearmodel.model.params.PAPER_X0`).
    renorm_periods : int, optional
        Mesh periods between renormalisations of the separation, >= 1 (default 1).
    d0 : float, optional
        Initial (and renormalised) separation of the companion, in backlash units, > 0
        (default 1e-8).
    with_error : bool, optional
        Also return the exponent's standard error by batch means
        (:attr:`LyapunovCurve.err`; default False).

    Returns
    -------
    float
        The exponent, per unit dimensionless time; NaN if the trajectory diverges.
    float
        Only with ``with_error``: its standard error (NaN where diverged or with fewer
        renormalisation intervals than blocks).

    Raises
    ------
    TypeError
        If ``p`` is not a :class:`GearParams` or a number has the wrong type.
    ValueError
        As :func:`lyapunov_curve`.
    """
    # one frequency: the direct engine (its reference; the lanes would gain nothing)
    curve = lyapunov_curve(p, [omega], n_transient, n_periods, h_max=h_max, seed=seed,
                           x0=x0, renorm_periods=renorm_periods, d0=d0, engine="direct")
    if with_error:
        return float(curve.lam[0]), float(curve.err[0])
    return float(curve.lam[0])


@dataclass(frozen=True)
class LyapunovCurve:
    """Maximal Lyapunov exponents over a grid of mesh frequencies, as returned by
    :func:`lyapunov_curve`.

    Attributes
    ----------
    omega : numpy.ndarray, shape (n,)
        The mesh frequencies w_h*.
    lam : numpy.ndarray, shape (n,)
        Maximal exponents, per unit dimensionless time (NaN where diverged).
    status : list of str, length n
        "ok", or why frequency j's trajectory diverged.
    params : dict
        The model's parameters (:meth:`GearParams.to_dict`).
    settings : dict
        n_transient, n_periods, h_max, renorm_periods, seed_entropy (None on the
        ensemble) and engine.
    err : numpy.ndarray, shape (n,)
        The standard error of each exponent by batch means: the spread of the exponents of
        :data:`gearmodel.dynamics.blocks.N_BLOCKS` blocks of whole renormalisation
        intervals over the square root of their number (NaN where diverged or with fewer
        intervals than blocks; :mod:`gearmodel.dynamics.blocks`).
    """
    omega: np.ndarray
    lam: np.ndarray
    status: list
    params: dict
    settings: dict = field(default_factory=dict)
    err: np.ndarray = None


def lyapunov_curve(p, omegas, n_transient=2000, n_periods=2000, *, h_max=0.05, seed=None,
                   x0=None, renorm_periods=1, d0=1e-8, engine="auto"):
    """Returns a :class:`LyapunovCurve`: :func:`max_lyapunov` at every frequency of
    ``omegas``, parallel over frequencies. Child j of ``SeedSequence(seed)`` drives the
    perturbations of frequency j (both trajectories see the same noise). ``engine`` as
    for :func:`bifurcation`; the direct path runs in blocks as :func:`bifurcation` does.

    Parameters
    ----------
    p : GearParams
        The model (e.g. ``GearParams.paper()``).
    omegas : array_like, shape (n,)
        Mesh frequencies w_h* (dimensionless), strictly increasing and > 0.
    n_transient : int, optional
        Mesh periods before the companion starts, >= 0 (default 2000).
    n_periods : int, optional
        Mesh periods averaged over, >= 1 (default 2000).
    h_max : float, optional
        Largest RK4 step in dimensionless time, ``0 < h_max <= 2 pi / max(omegas)``
        (default 0.05); frequency j steps by ``T_j / ceil(T_j / h_max)`` ("exact"
        sampling) or ``h_max`` ("nearest", :attr:`GearParams.sampling`).
    seed : None, int or numpy.random.SeedSequence, optional
        Root of the perturbations (used only when ``p.perturbed``): child j of
        ``SeedSequence(seed)`` drives frequency j. None (the default) draws fresh
        entropy, stored in ``settings["seed_entropy"]``.
    x0 : array_like, shape (10,), optional
        Initial state of every frequency, in backlash units, finite (default None: the
        paper's :data:`gearmodel.model.params.PAPER_X0`).
    renorm_periods : int, optional
        Mesh periods between renormalisations of the separation, >= 1 (default 1).
    d0 : float, optional
        Initial (and renormalised) separation of the companion, in backlash units, > 0
        (default 1e-8).
    engine : {"direct", "ensemble", "auto"}, optional
        The sweep engine (:data:`ENGINES`; default "auto"), as for :func:`bifurcation`:
        "ensemble" and "auto" run every model on lanes (both trajectories of a lane see
        its frequency's noise), "direct" is the bitwise reference.

    Returns
    -------
    LyapunovCurve
        ``lam`` (n,) per unit dimensionless time (NaN where diverged), ``status`` and the
        settings.

    Raises
    ------
    TypeError
        If ``p`` is not a :class:`GearParams` or a number has the wrong type.
    ValueError
        If ``omegas`` is not a strictly increasing grid of positive numbers, ``h_max`` is
        not in ``(0, 2 pi / max(omegas)]``, ``n_transient < 0``, ``n_periods < 1``,
        ``renorm_periods < 1``, ``d0 <= 0``, ``x0`` is not 10 finite numbers or
        ``engine`` is not one of :data:`ENGINES`.
    KeyboardInterrupt
        When :data:`STOP` is set (or Ctrl-C), at the end of the current block.
    """
    p = gear_params(p)
    omegas = frequency_grid(omegas)
    n_transient = v.integer("n_transient", n_transient, 0)
    n_periods = v.integer("n_periods", n_periods, 1)
    renorm_periods = v.integer("renorm_periods", renorm_periods, 1)
    d0 = v.positive("d0", d0)
    seed = v.seed("seed", seed)
    x = initial_state(x0)
    H, nper = steps(p, omegas, h_max)
    lanes = sweep_lanes(p, engine, renorm_periods)
    if lanes is not None:
        lam, codes = np.empty(omegas.size), np.empty(omegas.size, np.int64)
        err = np.empty(omegas.size)
        root, noises = frequency_noises(p, seed, H, omegas)

        def run_lanes(blk):
            # the lanes' results do not depend on which frequencies share a call (tested)
            lam[blk], codes[blk], err[blk] = lanes.max_lyapunov(
                p, omegas[blk], n_transient, n_periods, h_max, x, d0, p.bound,
                None if noises is None else noises[blk], renorm_periods)

        run_blocks(2 * (n_transient + n_periods) * nper, "lyapunov", run_lanes,
                   ENSEMBLE_BLOCK_FACTOR, ensemble.LANES)
        drawn = None if noises is None else root
        return LyapunovCurve(omegas, lam, [STATUS_NAMES[int(c)] for c in codes],
                             p.to_dict(),
                             _curve_settings(n_transient, n_periods, h_max, renorm_periods,
                                             drawn, "ensemble"), err)
    I_acc = np.rint(n_transient * nper).astype(np.int64)
    NS = np.maximum(1, np.rint(n_periods * nper)).astype(np.int64)
    R = np.maximum(1, np.rint(renorm_periods * nper)).astype(np.int64)
    P = np.stack([p.pack(w) for w in omegas])
    root, noises = frequency_noises(p, seed, H, omegas)
    n = omegas.size
    lam, status, err = np.empty(n), [None] * n, np.empty(n)

    def run(blk):
        lam[blk], status[blk], err[blk] = dyn.sweep_max_lyapunov(
            gear_rhs, x, P[blk], H[blk], I_acc[blk], NS[blk], R[blk], d0=d0, bound=p.bound,
            noises=None if noises is None else noises[blk], noise_offset=L.NOISE0,
            with_error=True)

    # two trajectories per frequency
    run_blocks(2 * (I_acc + NS), "lyapunov", run)
    return LyapunovCurve(omegas, lam, status, p.to_dict(),
                         _curve_settings(n_transient, n_periods, h_max, renorm_periods, root,
                                         "direct"), err)


def bifurcation_and_lyapunov(p, omegas, n_transient, n_points, lyap_transient=2000,
                             lyap_periods=2000, *, h_max=0.05, seed=None, x0=None,
                             renorm_periods=1, d0=1e-8, engine="auto"):
    """Returns ``(Bifurcation, LyapunovCurve)``: :func:`bifurcation` and
    :func:`lyapunov_curve` of the same frequencies, each equal to its own call.

    Both start from ``x0`` with the same steps (and the same noise), so the exponent's
    fiducial trajectory is the diagram's. On the tabulated lanes (an unperturbed model,
    ``engine`` "auto" or "ensemble", ``renorm_periods`` 1) one run of the lanes gives
    both (:func:`gearmodel.model.ensemble.diagram`: bitwise the two calls' results, in
    ``max(n_transient + n_points, lyap_transient + lyap_periods) + lyap_periods`` mesh
    periods per frequency instead of ``n_transient + n_points + lyap_transient +
    2 lyap_periods``); any other sweep makes the two calls.

    Parameters
    ----------
    p : GearParams
        The model (e.g. ``GearParams.paper()``).
    omegas : array_like, shape (n,)
        Mesh frequencies w_h* (dimensionless), strictly increasing and > 0.
    n_transient : int
        Mesh periods skipped before the first sample, >= 0.
    n_points : int
        Samples per frequency, >= 1.
    lyap_transient : int, optional
        Mesh periods before the exponent's companion starts, >= 0 (default 2000).
    lyap_periods : int, optional
        Mesh periods the exponent averages over, >= 1 (default 2000).
    h_max : float, optional
        Largest RK4 step, as for :func:`bifurcation` (default 0.05).
    seed : None, int or numpy.random.SeedSequence, optional
        Root of the perturbations, as for :func:`bifurcation` (both sweeps use it).
    x0 : array_like, shape (10,), optional
        Initial state of every frequency (default None: the paper's
        :data:`gearmodel.model.params.PAPER_X0`).
    renorm_periods : int, optional
        Mesh periods between the exponent's renormalisations, >= 1 (default 1).
    d0 : float, optional
        Initial separation of the companion, > 0 (default 1e-8).
    engine : {"direct", "ensemble", "auto"}, optional
        The sweep engine (:data:`ENGINES`; default "auto"), as for :func:`bifurcation`.

    Returns
    -------
    Bifurcation
        As :func:`bifurcation` returns it.
    LyapunovCurve
        As :func:`lyapunov_curve` returns it.

    Raises
    ------
    TypeError, ValueError
        As :func:`bifurcation` and :func:`lyapunov_curve`.
    KeyboardInterrupt
        When :data:`STOP` is set (or Ctrl-C), at the end of the current block.
    """
    p = gear_params(p)
    renorm_periods = v.integer("renorm_periods", renorm_periods, 1)
    if p.perturbed or sweep_lanes(p, engine, renorm_periods) is not ensemble:
        # the fiducial would be shared too, but only the tabulated lanes run both at once
        return (bifurcation(p, omegas, n_transient, n_points, h_max=h_max, seed=seed, x0=x0,
                            engine=engine),
                lyapunov_curve(p, omegas, lyap_transient, lyap_periods, h_max=h_max,
                               seed=seed, x0=x0, renorm_periods=renorm_periods, d0=d0,
                               engine=engine))
    omegas = frequency_grid(omegas)
    n_transient = v.integer("n_transient", n_transient, 0)
    n_points = v.integer("n_points", n_points, 1)
    lyap_transient = v.integer("lyap_transient", lyap_transient, 0)
    lyap_periods = v.integer("lyap_periods", lyap_periods, 1)
    d0 = v.positive("d0", d0)
    v.seed("seed", seed)
    x = initial_state(x0)
    nper = steps(p, omegas, h_max)[1]
    n = omegas.size
    pts = np.empty((n, n_points, x.size))
    codes, H = np.empty(n, np.int64), np.empty(n)
    lam, lam_codes, err = np.empty(n), np.empty(n, np.int64), np.empty(n)

    def run_lanes(blk):
        # the lanes' results do not depend on which frequencies share a call (tested)
        pts[blk], codes[blk], H[blk], lam[blk], lam_codes[blk], err[blk] = ensemble.diagram(
            p, omegas[blk], n_transient, n_points, lyap_transient, lyap_periods, h_max, x,
            d0, p.bound)

    periods = max(n_transient + n_points, lyap_transient + lyap_periods) + lyap_periods
    run_blocks(periods * nper, "diagram", run_lanes, ENSEMBLE_BLOCK_FACTOR,
               ensemble.LANES)
    bif = Bifurcation(omegas, pts, [STATUS_NAMES[int(c)] for c in codes], H, p.to_dict(),
                      bifurcation_settings(n_transient, n_points, h_max, None, "ensemble"))
    curve = LyapunovCurve(omegas, lam, [STATUS_NAMES[int(c)] for c in lam_codes],
                          p.to_dict(), _curve_settings(lyap_transient, lyap_periods, h_max,
                                                       1, None, "ensemble"), err)
    return bif, curve


def lyapunov_spectrum(p, omega, n_transient=2000, n_periods=2000, *, h_max=0.05, x0=None,
                      renorm_periods=1, with_error=False):
    """Returns the ten Lyapunov exponents at ``omega`` (QR method on the variational
    equations with :func:`gearmodel.model.gear.gear_jac`; unperturbed model only). Their sum
    equals the time average of the Jacobian's trace.

    Parameters
    ----------
    p : GearParams
        The model (e.g. ``GearParams.paper()``). Unperturbed: every ``sigma_*`` is 0.
    omega : float
        Mesh frequency w_h* (dimensionless), finite and > 0; the mesh period is
        ``T = 2 pi / omega``.
    n_transient : int, optional
        Mesh periods before the tangent vectors start, >= 0 (default 2000).
    n_periods : int, optional
        Mesh periods averaged over, >= 1 (default 2000).
    h_max : float, optional
        Largest RK4 step in dimensionless time, ``0 < h_max <= 2 pi / omega`` (default
        0.05); the step used is ``T / ceil(T / h_max)`` ("exact" sampling) or ``h_max``
        ("nearest", :attr:`GearParams.sampling`).
    x0 : array_like, shape (10,), optional
        Initial state in backlash units, finite (default None: the paper's
        :data:`gearmodel.model.params.PAPER_X0`).
    renorm_periods : float, optional
        Mesh periods between QR re-orthonormalisations, > 0 (default 1), rounded to a
        whole number of RK4 steps (at least one).
    with_error : bool, optional
        Also return each exponent's standard error by batch means over 10 blocks of the
        averaging run (:mod:`gearmodel.dynamics.blocks`; default False).

    Returns
    -------
    numpy.ndarray, shape (10,)
        The exponents, per unit dimensionless time, largest first; NaN everywhere if
        the trajectory diverges (:func:`gearmodel.dynamics.lyapunov_spectrum`).
    numpy.ndarray, shape (10,)
        Only with ``with_error``: their standard errors, in the same order.

    Raises
    ------
    TypeError
        If ``p`` is not a :class:`GearParams` or a number has the wrong type.
    ValueError
        If ``p`` is perturbed, ``omega`` or ``h_max`` is out of range, ``n_transient < 0``,
        ``n_periods < 1`` or ``x0`` is not 10 finite numbers.
    """
    p = gear_params(p)
    if p.perturbed:
        raise ValueError("lyapunov_spectrum is for the unperturbed model: set every sigma_* "
                         "to 0")
    omega = mesh_frequency(omega)
    n_transient = v.integer("n_transient", n_transient, 0)
    n_periods = v.integer("n_periods", n_periods, 1)
    x = initial_state(x0)
    h, nper = step(p, omega, h_max)
    return dyn.lyapunov_spectrum(gear_rhs, gear_jac, x, p.pack(omega), h,
                                 int(round(n_transient * nper)),
                                 int(round(n_periods * nper)),
                                 renorm_time=renorm_periods * 2 * np.pi / omega,
                                 bound=p.bound, with_error=bool(with_error))


def contact_growth_rate(p, omega, n_phases=16):
    """Returns the largest real part of the eigenvalues of the Jacobian
    (:func:`gearmodel.model.gear.gear_jac`) with every clearance closed (all five gaps at 1.5
    half-widths, so every dead zone is in contact), the maximum over ``n_phases`` phases of
    one mesh period at ``omega``: the growth rate of the frozen-time linearisation in
    contact (Lyapunov's indirect method). Positive means the contact motion grows
    exponentially whatever the forcing does.

    Parameters
    ----------
    p : GearParams
        The model (e.g. ``GearParams.paper()``).
    omega : float
        Mesh frequency w_h* (dimensionless), finite and > 0; the mesh period is
        ``T = 2 pi / omega``.
    n_phases : int, optional
        Equally spaced phases of one mesh period at which the Jacobian is frozen, >= 1
        (default 16).

    Returns
    -------
    float
        The largest real part, per unit dimensionless time.

    Raises
    ------
    TypeError
        If ``p`` is not a :class:`GearParams` or a number has the wrong type.
    ValueError
        If ``omega`` is not finite and > 0 or ``n_phases < 1``.
    """
    p = gear_params(p)
    omega = mesh_frequency(omega)
    n_phases = v.integer("n_phases", n_phases, 1)
    pk = p.pack(omega)
    x = np.zeros(10)
    x[[0, 2, 4, 6, 8]] = 1.5
    J = np.zeros((10, 10))
    rates = []
    for t in np.arange(n_phases) * (2 * np.pi / omega / n_phases):
        gear_jac(t, x, pk, J)
        rates.append(np.linalg.eigvals(J).real.max())
    return float(max(rates))
