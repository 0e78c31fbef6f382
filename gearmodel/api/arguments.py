"""The arguments every analysis of the gear model shares, checked in one place: the model,
the mesh frequency or grid of frequencies, the initial state, the RK4 step, and the
``engine`` keyword of the sweeps (:data:`ENGINES`, whose meaning is defined here).

Each check returns the value to use and raises a TypeError or ValueError that names the
argument; the orbit analyses (:mod:`gearmodel.orbits`) use the same checks.
"""

import math

import numpy as np

from ..dynamics import checks as v
from ..dynamics.integrate import step_sizes
from ..model import ensemble, perturbed_lanes
from ..model.params import PAPER_X0, GearParams

#: sweep engines: "auto" (the default of every sweep) and "ensemble" advance lanes of
#: frequencies together: unperturbed, mesh-synchronous models with exact sampling on
#: tabulated forcing (:mod:`gearmodel.model.ensemble`), every other model (perturbed,
#: nearest-step sampling, non-integer tooth numbers, exponents renormalised over several
#: periods) with the forcing evaluated per lane (:mod:`gearmodel.model.perturbed_lanes`);
#: both equal to the direct path to rounding and several times faster; "direct"
#: evaluates the forcing at every stage of one trajectory at a time (the bitwise
#: reference)
ENGINES = ("direct", "ensemble", "auto")


def gear_params(p):
    """Returns ``p``, or raises unless it is a :class:`GearParams`.

    Parameters
    ----------
    p : GearParams
        The model (e.g. ``GearParams.paper()``).

    Returns
    -------
    GearParams
        ``p`` itself.

    Raises
    ------
    TypeError
        If ``p`` is not a :class:`GearParams`.
    """
    if not isinstance(p, GearParams):
        raise TypeError(f"p must be a GearParams (e.g. GearParams.paper()), got "
                        f"{type(p).__name__}")
    return p


def mesh_frequency(omega, name="omega"):
    """Returns the mesh frequency ``omega`` as a float, or raises unless it is finite and
    > 0.

    Parameters
    ----------
    omega : numbers.Real
        Mesh frequency w_h* (dimensionless).
    name : str, optional
        The argument's name, quoted in the error message (default "omega").

    Returns
    -------
    float

    Raises
    ------
    TypeError
        If ``omega`` is not a real number.
    ValueError
        If ``omega`` is not finite or not > 0.
    """
    w = v.positive(name, omega)
    return w


def frequency_grid(omegas):
    """Returns ``omegas`` as a float64 array, or raises unless it is a strictly increasing
    grid of positive mesh frequencies.

    Parameters
    ----------
    omegas : array_like, shape (n,)
        Mesh frequencies w_h* (dimensionless).

    Returns
    -------
    numpy.ndarray, shape (n,), float64

    Raises
    ------
    TypeError
        If ``omegas`` is not an array of real numbers.
    ValueError
        If ``omegas`` is not a non-empty, finite, strictly increasing 1-D grid, or has an
        entry <= 0.
    """
    omegas = v.grid("omegas", omegas)
    if np.any(omegas <= 0):
        raise ValueError("omegas must be > 0")
    return omegas


def initial_state(x0):
    """Returns the initial state to integrate from: a copy of the paper's
    :data:`gearmodel.model.params.PAPER_X0` when ``x0`` is None, else ``x0`` checked.

    Parameters
    ----------
    x0 : None or array_like, shape (10,)
        Initial state in backlash units, finite.

    Returns
    -------
    numpy.ndarray, shape (10,), float64
        A new array (the caller may write to it).

    Raises
    ------
    TypeError
        If ``x0`` is not a sequence of real numbers.
    ValueError
        If ``x0`` is not 10 finite numbers.
    """
    return PAPER_X0.copy() if x0 is None else v.state("x0", x0, 10)


def step(p, omega, h_max):
    """Returns the RK4 step and the steps per mesh period at one mesh frequency, by the
    rule of ``p.sampling`` (as :func:`steps`).

    Parameters
    ----------
    p : GearParams
        The model; ``p.sampling`` picks "exact" or "nearest" steps.
    omega : float
        Mesh frequency w_h*, finite and > 0 (not checked here).
    h_max : float
        Largest RK4 step, ``0 < h_max <= 2 pi / omega``.

    Returns
    -------
    h : float
        The step.
    n : float
        Steps per mesh period (a whole number in "exact" sampling).

    Raises
    ------
    TypeError, ValueError
        As :func:`steps`.
    """
    h, n = steps(p, np.array([omega], dtype=np.float64), h_max)
    return float(h[0]), float(n[0])


def steps(p, omegas, h_max):
    """Returns the RK4 step and the steps per mesh period at each mesh frequency of a
    grid: ``h = T / ceil(T / h_max)`` in "exact" sampling, ``h_max`` in "nearest"
    (:func:`gearmodel.dynamics.integrate.step_sizes`, ``p.sampling``).

    Parameters
    ----------
    p : GearParams
        The model; ``p.sampling`` picks "exact" or "nearest" steps.
    omegas : numpy.ndarray, shape (n,)
        Mesh frequencies w_h*, finite and > 0 (not checked here).
    h_max : float
        Largest RK4 step, ``0 < h_max <= 2 pi / max(omegas)``.

    Returns
    -------
    h : numpy.ndarray, shape (n,)
        The step of each frequency.
    n : numpy.ndarray, shape (n,)
        Steps per mesh period of each frequency.

    Raises
    ------
    TypeError
        If ``h_max`` is not a real number.
    ValueError
        If ``h_max`` is not finite and > 0, or exceeds the shortest mesh period.
    """
    T = 2.0 * np.pi / omegas
    h_max = v.positive("h_max", h_max)
    if h_max > T.min():
        raise ValueError(f"h_max must be <= the mesh period 2*pi/omega = {T.min():.6g}, "
                         f"got {h_max!r}")
    return step_sizes(T, h_max, p.sampling)


def mesh_steps(omega, h_max):
    """Returns the RK4 steps per mesh period at ``omega`` in "exact" sampling,
    ``ceil(T / h_max)`` (the rule of :func:`steps`, whatever the model's sampling), as the
    periodic-orbit analyses shoot.

    Parameters
    ----------
    omega : float
        Mesh frequency w_h*, finite and > 0 (not checked here).
    h_max : float
        Largest RK4 step, ``0 < h_max <= 2 pi / omega``.

    Returns
    -------
    int

    Raises
    ------
    TypeError
        If ``h_max`` is not a real number.
    ValueError
        If ``h_max`` is not finite and > 0, or exceeds the mesh period.
    """
    T = 2.0 * math.pi / omega
    h_max = v.positive("h_max", h_max)
    if h_max > T:
        raise ValueError(f"h_max must be <= the mesh period 2*pi/omega = {T:.6g}, got "
                         f"{h_max!r}")
    return int(step_sizes(np.array([T]), h_max)[1][0])


def sweep_engine(engine):
    """Returns ``engine``, or raises unless it is one of :data:`ENGINES`.

    Parameters
    ----------
    engine : {"direct", "ensemble", "auto"}
        The sweep engine.

    Returns
    -------
    str
        ``engine`` itself.

    Raises
    ------
    ValueError
        If ``engine`` is not one of :data:`ENGINES`.
    """
    return v.choice("engine", engine, ENGINES)


def sweep_lanes(p, engine, renorm_periods=1):
    """Returns the lanes module a sweep of ``p`` with ``engine`` runs on, or None for the
    direct path.

    Parameters
    ----------
    p : GearParams
        The model.
    engine : {"direct", "ensemble", "auto"}
        The sweep engine (:data:`ENGINES`).
    renorm_periods : int, optional
        The exponent sweep's renormalisation interval in mesh periods (default 1): the
        tabulated lanes renormalise every period only.

    Returns
    -------
    module or None
        :mod:`gearmodel.model.ensemble` (tabulated forcing),
        :mod:`gearmodel.model.perturbed_lanes` (forcing per lane) or None ("direct").

    Raises
    ------
    ValueError
        If ``engine`` is not one of :data:`ENGINES`.
    """
    sweep_engine(engine)
    if engine == "direct":
        return None
    if ensemble.supported(p) is None and renorm_periods == 1:
        return ensemble
    return perturbed_lanes


def engine_used(p, engine, renorm_periods=1):
    """Returns the engine ("direct" or "ensemble") a sweep of ``p`` with ``engine`` runs
    on; the cache keys results by it, so "auto" and "ensemble" share entries.

    Parameters
    ----------
    p : GearParams
        The model (e.g. ``GearParams.paper()``).
    engine : {"direct", "ensemble", "auto"}, optional
        The sweep engine (:data:`ENGINES`): "ensemble" and "auto" (the same) run every
        model on lanes, "direct" one trajectory at a time.
    renorm_periods : int, optional
        The exponent sweep's renormalisation interval in mesh periods (default 1); it
        chooses the kind of lanes (tabulated forcing renormalises every period), not the
        engine.

    Returns
    -------
    str
        "direct" or "ensemble".

    Raises
    ------
    TypeError
        If ``p`` is not a :class:`GearParams`.
    ValueError
        If ``engine`` is not one of :data:`ENGINES`.
    """
    p = gear_params(p)
    return "direct" if sweep_lanes(p, engine, renorm_periods) is None else "ensemble"


def uses_tabulated_lanes(p, engine):
    """Returns True when an analysis that has only the tabulated lanes
    (:mod:`gearmodel.model.ensemble`, e.g. the carried sweeps and basins of
    :mod:`gearmodel.orbits`) runs ``p`` on them with ``engine``: "auto" runs them when the
    model allows, "ensemble" insists, "direct" never.

    Parameters
    ----------
    p : GearParams
        The model.
    engine : {"direct", "ensemble", "auto"}
        The engine (:data:`ENGINES`).

    Returns
    -------
    bool

    Raises
    ------
    ValueError
        If ``engine`` is not one of :data:`ENGINES`, or is "ensemble" for a model the
        tabulated lanes cannot run.
    """
    sweep_engine(engine)
    why = ensemble.supported(p)
    if engine == "ensemble" and why is not None:
        raise ValueError(f"engine 'ensemble' cannot run this model: {why}; use "
                         f"engine='direct' or 'auto'")
    return engine != "direct" and why is None
