"""The gear model's analyses: each a function of a :class:`GearParams` and the mesh
frequency ``omega`` (the dimensionless w_h*), built on the generic engine.

Counts of time are in mesh periods T = 2 pi / omega (``n_periods``, ``n_transient``); the
RK4 step is ``h = T / ceil(T / h_max)`` in the default "exact" sampling mode, or ``h_max``
itself in the paper-literal "nearest" mode (``GearParams.sampling``).
"""

import contextlib
import contextvars
import threading
from dataclasses import dataclass, field

import numpy as np

from .dynamics import checks as v
from . import dynamics as dyn
from .model import ensemble, perturbed_lanes
from .model import layout as L
from .dynamics import STATUS_NAMES
from .dynamics.classify import classify
from .dynamics.integrate import step_sizes
from .model.gear import friction_coefficient, gear_jac, gear_rhs, mesh_stiffness
from .model.params import PAPER_X0, GearParams
from .model.perturbation import Perturbation, root_sequence

#: the bifurcation diagrams plot x10 = delta' (note 21)
X10 = 9
#: periodicity is judged on (x9, x10) = (delta, delta'), in backlash units. The eccentric
#: forcing at w/z makes the exact period z*T; its imprint on x9, x10 at the section is
#: below 2e-5 backlash widths in the periodic regimes, so these tolerances see period-1.
CLASSIFY = dict(components=(8, 9), rtol=1e-3, atol=1e-4, max_period=32)


# --------------------------------------------------------------------------------------
# checks
def _params(p):
    if not isinstance(p, GearParams):
        raise TypeError(f"p must be a GearParams (e.g. GearParams.paper()), got "
                        f"{type(p).__name__}")
    return p


def _omega(omega, name="omega"):
    w = v.positive(name, omega)
    return w


def _x0(x0):
    return PAPER_X0.copy() if x0 is None else v.state("x0", x0, 10)


def _step(p, omega, h_max):
    """Returns (h, steps per period as a float) for one mesh frequency."""
    h, n = _steps(p, np.array([omega], dtype=np.float64), h_max)
    return float(h[0]), float(n[0])


def _steps(p, omegas, h_max):
    """Returns (h, steps per period) arrays for an array of mesh frequencies (ValueError
    when h_max exceeds the shortest mesh period)."""
    T = 2.0 * np.pi / omegas
    h_max = v.positive("h_max", h_max)
    if h_max > T.min():
        raise ValueError(f"h_max must be <= the mesh period 2*pi/omega = {T.min():.6g}, "
                         f"got {h_max!r}")
    return step_sizes(T, h_max, p.sampling)


# --------------------------------------------------------------------------------------
# single trajectories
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
    p = _params(p)
    omega = _omega(omega)
    n_periods = v.integer("n_periods", n_periods, 1)
    every = v.integer("every", every, 1)
    seed = v.seed("seed", seed)
    t0 = v.finite_real("t0", t0)
    x = _x0(x0)
    h, nper = _step(p, omega, h_max)
    n_steps = int(round(n_periods * nper))
    noise = None if not p.perturbed else Perturbation(p, h, root_sequence(seed), t0=t0)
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
    p = _params(p)
    omega = _omega(omega)
    seed = v.seed("seed", seed)
    kids = root_sequence(seed).spawn(2)
    section = poincare(p, omega, n_transient, n_points, h_max=h_max, seed=kids[0], x0=x0)
    h, nper = _step(p, omega, h_max)
    start = section[0] if np.all(np.isfinite(section[0])) else _x0(x0)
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
    p = _params(p)
    omega = _omega(omega)
    seed = v.seed("seed", seed)
    x = _x0(x0)
    T = 2.0 * np.pi / omega
    h, _ = _step(p, omega, h_max)
    noise = Perturbation(p, h, root_sequence(seed)) if p.perturbed else None
    tr = dyn.stroboscopic(gear_rhs, x, p.pack(omega), T, n_transient, n_points, h_max,
                          mode=p.sampling, bound=p.bound, noise=noise,
                          noise_offset=L.NOISE0)
    return tr.x


# --------------------------------------------------------------------------------------
# sweeps
@dataclass(frozen=True)
class Bifurcation:
    """Stroboscopic samples over a grid of mesh frequencies, as returned by
    :func:`bifurcation`.

    Attributes
    ----------
    omega : numpy.ndarray, shape (n,)
        The mesh frequencies w_h*.
    points : numpy.ndarray, shape (n, n_points, 10)
        The stroboscopic samples of each frequency (NaN from a divergence on).
    status : list of str, length n
        "ok", or why frequency j's trajectory diverged.
    h : numpy.ndarray, shape (n,)
        The RK4 step used at each frequency.
    params : dict
        The model's parameters (:meth:`GearParams.to_dict`).
    settings : dict
        n_transient, n_points, h_max, seed_entropy (None for an unperturbed model on
        the ensemble) and engine.
    """
    omega: np.ndarray
    points: np.ndarray
    status: list
    h: np.ndarray
    params: dict
    settings: dict = field(default_factory=dict)

    @property
    def diverged(self):
        """Boolean (n,) mask of the frequencies whose trajectory diverged.

        Returns
        -------
        numpy.ndarray, shape (n,), bool
            True where ``status`` is not "ok".
        """
        return np.array([s != "ok" for s in self.status])

    def regimes(self, lyapunov=None, **kw):
        """Returns a list of :class:`gearmodel.dynamics.Regime`, one per frequency.

        ``lyapunov`` (n,) separates chaos from quasi-periodicity. Keywords override
        :data:`CLASSIFY` (``components``: the states tested, default (x9, x10)).

        Parameters
        ----------
        lyapunov : array_like, shape (n,), optional
            Maximal Lyapunov exponent of each frequency (e.g. ``LyapunovCurve.lam``);
            None (the default) leaves chaos and quasi-periodicity unseparated.
        **kw
            Overrides of :data:`CLASSIFY` and options of
            :func:`gearmodel.dynamics.classify` (e.g. ``chaos_threshold``), as for
            :func:`regime`.

        Returns
        -------
        list of gearmodel.dynamics.Regime, length n
        """
        return [regime(self.points[j], self.status[j],
                       None if lyapunov is None else lyapunov[j], **kw)
                for j in range(self.omega.size)]


def regime(points, status="ok", lyapunov=None, **kw):
    """Returns the :class:`gearmodel.dynamics.Regime` of one gear Poincare sequence
    (n_points, 10), judged on the states and tolerances of :data:`CLASSIFY`.

    Parameters
    ----------
    points : array_like, shape (n_points, 10)
        Stroboscopic samples of one frequency (a row of ``Bifurcation.points``),
        n_points >= 1.
    status : str, optional
        The trajectory's status (default "ok"); any other value classifies as diverged.
    lyapunov : float, optional
        The maximal Lyapunov exponent, which separates chaos from quasi-periodicity
        (default None: not separated).
    **kw
        Overrides of :data:`CLASSIFY` (``components``: the state indices tested,
        ``rtol``, ``atol``, ``max_period``) and further options of
        :func:`gearmodel.dynamics.classify` (e.g. ``chaos_threshold``).

    Returns
    -------
    gearmodel.dynamics.Regime

    Raises
    ------
    TypeError
        If ``points`` is not an array of real numbers.
    ValueError
        If ``points`` does not have shape (n_points, 10) with n_points >= 1, or as
        :func:`gearmodel.dynamics.classify`.
    """
    opts = dict(CLASSIFY)
    opts.update(kw)
    comps = list(opts.pop("components"))
    try:
        pts = np.asarray(points, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise TypeError("points must be an (n_points, 10) array of real numbers") from exc
    if pts.ndim != 2 or pts.shape[1] != 10 or pts.shape[0] == 0:
        raise ValueError(f"points must have shape (n_points, 10), one gear state per "
                         f"Poincare sample; got shape {pts.shape}")
    return classify(pts[:, comps], status, lyapunov, **opts)


#: sweep engines: "auto" (the default of every sweep) and "ensemble" advance lanes of
#: frequencies together: unperturbed, mesh-synchronous models with exact sampling on
#: tabulated forcing (:mod:`gearmodel.model.ensemble`), every other model (perturbed,
#: nearest-step sampling, non-integer tooth numbers, exponents renormalised over several
#: periods) with the forcing evaluated per lane (:mod:`gearmodel.model.perturbed_lanes`);
#: both equal to the direct path to rounding and several times faster; "direct"
#: evaluates the forcing at every stage of one trajectory at a time (the bitwise
#: reference)
ENGINES = ("direct", "ensemble", "auto")


def _lanes(p, engine, renorm_periods=1):
    """Returns the lanes module a sweep runs on (:mod:`~gearmodel.model.ensemble` or
    :mod:`~gearmodel.model.perturbed_lanes`), or None for the direct path."""
    v.choice("engine", engine, ENGINES)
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
    p = _params(p)
    return "direct" if _lanes(p, engine, renorm_periods) is None else "ensemble"


def _seeds(seed, n):
    root = root_sequence(seed)
    return root, root.spawn(n)


def _noises(p, seed, hs):
    """Returns (root SeedSequence, noise sources or None): frequency j's Perturbation from
    child j of ``seed`` with its step ``hs[j]``, when ``p`` is perturbed (both engines)."""
    if not p.perturbed:
        # no children: spawning them costs 12 us each, serial work (15 % of a short
        # 2048-frequency sweep on one thread, bench/RESULTS.md), for nothing
        return root_sequence(seed), None
    root, kids = _seeds(seed, len(hs))
    return root, [Perturbation(p, h, s) for h, s in zip(hs, kids)]


#: RK4 steps per thread in one block of a direct-path sweep (about 0.1 s of work on a quiet
#: core, 0.5 s on a loaded one): the sweeps run their frequencies block after block, so
#: Ctrl-C stops one within about that time and a progress bar moves. Frequencies are
#: independent (each row has its own state, step and noise child), so the split never
#: changes a result.
BLOCK_STEPS = 500_000

_PROGRESS = contextvars.ContextVar("gearmodel_progress", default=False)

#: a stop request: set it (e.g. from a SIGINT handler, as the command line does) and a
#: running sweep raises KeyboardInterrupt at the end of its current block. A handler that
#: raises instead can land in a finalizer, where Python ignores the exception.
STOP = threading.Event()
_RUNNING = [0]


def sweeping():
    """Returns True while a sweep runs block by block on worker threads in this process
    (a SIGINT handler then sets :data:`STOP` rather than raising).

    Returns
    -------
    bool
    """
    return _RUNNING[0] > 0


@contextlib.contextmanager
def progress_bars(on=True):
    """Context manager: inside it, :func:`bifurcation` and :func:`lyapunov_curve` show a
    tqdm bar over frequencies (on a terminal only; ``TQDM_DISABLE=1`` turns it off).

    Parameters
    ----------
    on : bool
        Show the bars (default True).

    Yields
    ------
    None
    """
    token = _PROGRESS.set(bool(on))
    try:
        yield
    finally:
        _PROGRESS.reset(token)


def bar_disabled(on):
    """Returns tqdm's ``disable`` for a bar that is wanted when ``on``: True when not
    ``on`` or when ``$TQDM_DISABLE`` is set (an explicit ``disable`` overrides tqdm's own
    reading of it), else None (shown on a terminal only).

    Parameters
    ----------
    on : bool
        Whether the caller wants the bar.

    Returns
    -------
    bool or None
    """
    import os
    env = os.environ.get("TQDM_DISABLE", "").strip().lower()
    return True if not on or env not in ("", "0", "false", "no") else None


#: the ensemble engine advances a frequency-step several times faster than the direct
#: path, and each call builds a plan and tables and packs its own frequencies into lane
#: blocks: its blocks hold this many times more steps (about one second of work on two
#: quiet cores). Each call ends with part-filled lane blocks and a tail on one thread, so
#: smaller blocks cost CPU: at a factor of 8 a 281-frequency diagram over 2200 mesh
#: periods computed 12 % more lane-steps than in one call, at 32 0.4 % more.
ENSEMBLE_BLOCK_FACTOR = 32


def _blocks(steps, factor=1, first=1):
    """Returns slices of the rows of a sweep whose rows cost ``steps`` RK4 steps each: a
    first block of ``first`` rows (the cheaper end of the grid when ``first > 1``), then
    consecutive blocks of the others that close once they hold ``factor`` *
    :data:`BLOCK_STEPS` per thread and at least one row per thread."""
    from numba import get_num_threads
    nt = max(1, get_num_threads())
    budget = BLOCK_STEPS * factor * nt
    steps = np.asarray(steps, dtype=np.float64)
    n = len(steps)
    # the first block runs on the calling thread (threads.strided with one item: one row,
    # or one lane block of the ensemble, which computes LANES rows for the price of one),
    # so numba loads or compiles the kernels there, where Ctrl-C can stop it; it runs
    # alone, so a lane block is taken where the steps are fewest (high frequencies)
    first = max(1, min(int(first), n))
    tail = first > 1 and steps[n - first:].sum() < steps[:first].sum()
    lo, hi = (0, n - first) if tail else (first, n)
    out, a, acc = [slice(n - first, n) if tail else slice(0, first)], lo, 0.0
    for j in range(lo, hi):
        acc += steps[j]
        if acc >= budget and j + 1 - a >= nt:
            out.append(slice(a, j + 1))
            a, acc = j + 1, 0.0
    if a < hi:
        out.append(slice(a, hi))
    return out


def _by_blocks(steps, desc, run, factor=1, first=1):
    """Calls ``run(block)`` for the blocks of :func:`_blocks` (``factor``, ``first`` as
    there) in order, with a tqdm bar over the rows when :func:`progress_bars` is on."""
    from tqdm import tqdm
    bar = tqdm(total=len(steps), desc=desc, unit="freq", disable=bar_disabled(_PROGRESS.get()))
    counted = False
    try:
        for k, blk in enumerate(_blocks(steps, factor, first)):
            if STOP.is_set():
                raise KeyboardInterrupt
            if k == 1:
                # from the second block on the kernels run on worker threads: a SIGINT
                # handler should then only set STOP (the first block, on this thread,
                # loads the kernels, and a KeyboardInterrupt stops that at once)
                _RUNNING[0] += 1
                counted = True
            run(blk)
            bar.update(blk.stop - blk.start)
    finally:
        _RUNNING[0] -= counted
        bar.close()


def _entropy(root):
    """Returns the seed entropy recorded in a sweep's settings: None without noise."""
    return None if root is None else str(root.entropy)


def _bif_settings(n_transient, n_points, h_max, root, engine):
    """Returns the ``settings`` of a :class:`Bifurcation` (every engine, and the pair of
    :func:`bifurcation_and_lyapunov`, records the same keys)."""
    return dict(n_transient=int(n_transient), n_points=int(n_points), h_max=float(h_max),
                seed_entropy=_entropy(root), engine=engine)


def _curve_settings(n_transient, n_periods, h_max, renorm_periods, root, engine):
    """Returns the ``settings`` of a :class:`LyapunovCurve` (as :func:`_bif_settings`)."""
    return dict(n_transient=n_transient, n_periods=n_periods, h_max=float(h_max),
                renorm_periods=renorm_periods, seed_entropy=_entropy(root), engine=engine)


def bifurcation(p, omegas, n_transient, n_points, *, h_max=0.05, seed=None, x0=None,
                engine="auto"):
    """Returns a :class:`Bifurcation`: for every mesh frequency in ``omegas`` (increasing),
    the stroboscopic samples k = n_transient, ..., n_transient + n_points - 1, from the same
    initial state ``x0`` (the paper's by default; no continuation, note 22).

    Parallel over frequencies (Python threads over GIL-free numba kernels); bitwise
    independent of the thread count. The direct path runs the frequencies in blocks of
    about :data:`BLOCK_STEPS` steps per thread (Ctrl-C or :data:`STOP` ends it after the
    current block; a tqdm bar inside :func:`progress_bars`), with the same bits.
    Perturbed runs draw frequency j's noise from child j of ``SeedSequence(seed)``.
    ``engine`` (:data:`ENGINES`): "ensemble"/"auto" run lanes of frequencies: unperturbed,
    mesh-synchronous models with exact sampling on tabulated forcing
    (:mod:`gearmodel.model.ensemble`), every other model with the forcing evaluated per
    lane and the same noise (:mod:`gearmodel.model.perturbed_lanes`); both several times
    faster and equal to "direct" to rounding.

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
    engine : {"direct", "ensemble", "auto"}, optional
        The sweep engine (:data:`ENGINES`; default "auto"): "ensemble" and "auto" (the
        same) run every model on lanes, several times faster than "direct" and equal to
        it to rounding; "direct" is the bitwise reference.

    Returns
    -------
    Bifurcation
        ``points`` (n, n_points, 10), ``status``, ``h`` per frequency and the settings.

    Raises
    ------
    TypeError
        If ``p`` is not a :class:`GearParams` or a number has the wrong type.
    ValueError
        If ``omegas`` is not a strictly increasing grid of positive numbers, ``h_max`` is
        not in ``(0, 2 pi / max(omegas)]``, ``n_transient < 0``, ``n_points < 1``, ``x0``
        is not 10 finite numbers or ``engine`` is not one of :data:`ENGINES`.
    KeyboardInterrupt
        When :data:`STOP` is set (or Ctrl-C), at the end of the current block.
    """
    p = _params(p)
    omegas = v.grid("omegas", omegas)
    if np.any(omegas <= 0):
        raise ValueError("omegas must be > 0")
    seed = v.seed("seed", seed)
    x = _x0(x0)
    hs = _steps(p, omegas, h_max)[0]
    lanes = _lanes(p, engine)
    if lanes is not None:
        n_transient = v.integer("n_transient", n_transient, 0)
        n_points = v.integer("n_points", n_points, 1)
        pts = np.empty((omegas.size, n_points, x.size))
        codes, H = np.empty(omegas.size, np.int64), np.empty(omegas.size)
        # frequency j's noise from child j, as on the direct path (the same draws)
        root, noises = _noises(p, seed, hs)

        def run_lanes(blk):
            # the lanes' results do not depend on which frequencies share a call (tested)
            pts[blk], codes[blk], H[blk] = lanes.section(
                p, omegas[blk], n_transient, n_points, h_max, x, p.bound,
                None if noises is None else noises[blk])

        _by_blocks((n_transient + n_points) * _steps(p, omegas, h_max)[1], "bifurcation",
                   run_lanes, ENSEMBLE_BLOCK_FACTOR, ensemble.LANES)
        drawn = None if noises is None else root
        return Bifurcation(omegas, pts, [STATUS_NAMES[int(c)] for c in codes], H,
                           p.to_dict(),
                           _bif_settings(n_transient, n_points, h_max, drawn, "ensemble"))
    periods = 2.0 * np.pi / omegas
    P = np.stack([p.pack(w) for w in omegas])
    root, noises = _noises(p, seed, hs)
    n = omegas.size
    pts = np.empty((n, v.integer("n_points", n_points, 1), x.size))
    status, H = [None] * n, np.empty(n)

    def run(blk):
        pts[blk], status[blk], H[blk] = dyn.sweep_stroboscopic(
            gear_rhs, x, P[blk], periods[blk], n_transient, n_points, h_max,
            mode=p.sampling, bound=p.bound, noises=None if noises is None else noises[blk],
            noise_offset=L.NOISE0)

    nper = _steps(p, omegas, h_max)[1]
    _by_blocks((v.integer("n_transient", n_transient, 0) + n_points) * nper,
               "bifurcation", run)
    return Bifurcation(omegas, pts, status, H, p.to_dict(),
                       _bif_settings(n_transient, n_points, h_max, root, "direct"))


def max_lyapunov(p, omega, n_transient=2000, n_periods=2000, *, h_max=0.05, seed=None,
                 x0=None, renorm_periods=1, d0=1e-8):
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

    Returns
    -------
    float
        The exponent, per unit dimensionless time; NaN if the trajectory diverges.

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
    """
    omega: np.ndarray
    lam: np.ndarray
    status: list
    params: dict
    settings: dict = field(default_factory=dict)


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
    p = _params(p)
    omegas = v.grid("omegas", omegas)
    if np.any(omegas <= 0):
        raise ValueError("omegas must be > 0")
    n_transient = v.integer("n_transient", n_transient, 0)
    n_periods = v.integer("n_periods", n_periods, 1)
    renorm_periods = v.integer("renorm_periods", renorm_periods, 1)
    d0 = v.positive("d0", d0)
    seed = v.seed("seed", seed)
    x = _x0(x0)
    H, nper = _steps(p, omegas, h_max)
    lanes = _lanes(p, engine, renorm_periods)
    if lanes is not None:
        lam, codes = np.empty(omegas.size), np.empty(omegas.size, np.int64)
        root, noises = _noises(p, seed, H)

        def run_lanes(blk):
            # the lanes' results do not depend on which frequencies share a call (tested)
            lam[blk], codes[blk] = lanes.max_lyapunov(
                p, omegas[blk], n_transient, n_periods, h_max, x, d0, p.bound,
                None if noises is None else noises[blk], renorm_periods)

        _by_blocks(2 * (n_transient + n_periods) * nper, "lyapunov", run_lanes,
                   ENSEMBLE_BLOCK_FACTOR, ensemble.LANES)
        drawn = None if noises is None else root
        return LyapunovCurve(omegas, lam, [STATUS_NAMES[int(c)] for c in codes],
                             p.to_dict(),
                             _curve_settings(n_transient, n_periods, h_max, renorm_periods,
                                             drawn, "ensemble"))
    I_acc = np.rint(n_transient * nper).astype(np.int64)
    NS = np.maximum(1, np.rint(n_periods * nper)).astype(np.int64)
    R = np.maximum(1, np.rint(renorm_periods * nper)).astype(np.int64)
    P = np.stack([p.pack(w) for w in omegas])
    root, noises = _noises(p, seed, H)
    n = omegas.size
    lam, status = np.empty(n), [None] * n

    def run(blk):
        lam[blk], status[blk] = dyn.sweep_max_lyapunov(
            gear_rhs, x, P[blk], H[blk], I_acc[blk], NS[blk], R[blk], d0=d0, bound=p.bound,
            noises=None if noises is None else noises[blk], noise_offset=L.NOISE0)

    # two trajectories per frequency
    _by_blocks(2 * (I_acc + NS), "lyapunov", run)
    return LyapunovCurve(omegas, lam, status, p.to_dict(),
                         _curve_settings(n_transient, n_periods, h_max, renorm_periods, root,
                                         "direct"))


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
    p = _params(p)
    renorm_periods = v.integer("renorm_periods", renorm_periods, 1)
    if p.perturbed or _lanes(p, engine, renorm_periods) is not ensemble:
        # the fiducial would be shared too, but only the tabulated lanes run both at once
        return (bifurcation(p, omegas, n_transient, n_points, h_max=h_max, seed=seed, x0=x0,
                            engine=engine),
                lyapunov_curve(p, omegas, lyap_transient, lyap_periods, h_max=h_max,
                               seed=seed, x0=x0, renorm_periods=renorm_periods, d0=d0,
                               engine=engine))
    omegas = v.grid("omegas", omegas)
    if np.any(omegas <= 0):
        raise ValueError("omegas must be > 0")
    n_transient = v.integer("n_transient", n_transient, 0)
    n_points = v.integer("n_points", n_points, 1)
    lyap_transient = v.integer("lyap_transient", lyap_transient, 0)
    lyap_periods = v.integer("lyap_periods", lyap_periods, 1)
    d0 = v.positive("d0", d0)
    v.seed("seed", seed)
    x = _x0(x0)
    nper = _steps(p, omegas, h_max)[1]
    n = omegas.size
    pts = np.empty((n, n_points, x.size))
    codes, H = np.empty(n, np.int64), np.empty(n)
    lam, lam_codes = np.empty(n), np.empty(n, np.int64)

    def run_lanes(blk):
        # the lanes' results do not depend on which frequencies share a call (tested)
        pts[blk], codes[blk], H[blk], lam[blk], lam_codes[blk] = ensemble.diagram(
            p, omegas[blk], n_transient, n_points, lyap_transient, lyap_periods, h_max, x,
            d0, p.bound)

    periods = max(n_transient + n_points, lyap_transient + lyap_periods) + lyap_periods
    _by_blocks(periods * nper, "diagram", run_lanes, ENSEMBLE_BLOCK_FACTOR,
               ensemble.LANES)
    bif = Bifurcation(omegas, pts, [STATUS_NAMES[int(c)] for c in codes], H, p.to_dict(),
                      _bif_settings(n_transient, n_points, h_max, None, "ensemble"))
    curve = LyapunovCurve(omegas, lam, [STATUS_NAMES[int(c)] for c in lam_codes],
                          p.to_dict(), _curve_settings(lyap_transient, lyap_periods, h_max,
                                                       1, None, "ensemble"))
    return bif, curve


def lyapunov_spectrum(p, omega, n_transient=2000, n_periods=2000, *, h_max=0.05, x0=None,
                      renorm_periods=1):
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

    Returns
    -------
    numpy.ndarray, shape (10,)
        The exponents, per unit dimensionless time, largest first; NaN everywhere if
        the trajectory diverges (:func:`gearmodel.dynamics.lyapunov_spectrum`).

    Raises
    ------
    TypeError
        If ``p`` is not a :class:`GearParams` or a number has the wrong type.
    ValueError
        If ``p`` is perturbed, ``omega`` or ``h_max`` is out of range, ``n_transient < 0``,
        ``n_periods < 1`` or ``x0`` is not 10 finite numbers.
    """
    p = _params(p)
    if p.perturbed:
        raise ValueError("lyapunov_spectrum is for the unperturbed model: set every sigma_* "
                         "to 0")
    omega = _omega(omega)
    n_transient = v.integer("n_transient", n_transient, 0)
    n_periods = v.integer("n_periods", n_periods, 1)
    x = _x0(x0)
    h, nper = _step(p, omega, h_max)
    return dyn.lyapunov_spectrum(gear_rhs, gear_jac, x, p.pack(omega), h,
                                 int(round(n_transient * nper)),
                                 int(round(n_periods * nper)),
                                 renorm_time=renorm_periods * 2 * np.pi / omega,
                                 bound=p.bound)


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
    p = _params(p)
    omega = _omega(omega)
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


# --------------------------------------------------------------------------------------
# forcing laws, for plots (figs 21 and 31)
def friction_trace(p, omega, t):
    """Returns mu(t), the friction coefficient of ``p.friction`` at times ``t`` (figs 21,
    31), for the unperturbed mesh phase omega * t.

    Parameters
    ----------
    p : GearParams
        The model (e.g. ``GearParams.paper()``).
    omega : float
        Mesh frequency w_h* (dimensionless), finite and > 0; the mesh period is
        ``T = 2 pi / omega``.
    t : array_like of float, any shape
        Times, in dimensionless time.

    Returns
    -------
    numpy.ndarray, float64, shape of ``t``
        The friction coefficient at each time (0 for ``p.friction == "none"``).

    Raises
    ------
    TypeError
        If ``p`` is not a :class:`GearParams` or a number has the wrong type.
    ValueError
        If ``omega`` is not finite and > 0.
    """
    p = _params(p)
    omega = _omega(omega)
    t = np.asarray(t, dtype=np.float64)
    pk = p.pack(omega)
    return np.array([friction_coefficient(ti, omega * ti, pk) for ti in t.ravel()]
                    ).reshape(t.shape)


def stiffness_trace(p, omega, t):
    """Returns the mesh stiffness ratio eta(t) at times ``t`` (unperturbed phase).

    Parameters
    ----------
    p : GearParams
        The model (e.g. ``GearParams.paper()``).
    omega : float
        Mesh frequency w_h* (dimensionless), finite and > 0; the mesh period is
        ``T = 2 pi / omega``.
    t : array_like of float, any shape
        Times, in dimensionless time; the mesh phase is ``omega * t``.

    Returns
    -------
    numpy.ndarray, float64, shape of ``t``
        The mesh stiffness ratio at each time.

    Raises
    ------
    TypeError
        If ``p`` is not a :class:`GearParams` or a number has the wrong type.
    ValueError
        If ``omega`` is not finite and > 0.
    """
    p = _params(p)
    omega = _omega(omega)
    pk = p.pack(omega)
    t = np.asarray(t, dtype=np.float64)
    return np.array([mesh_stiffness(omega * ti, pk) for ti in t.ravel()]).reshape(t.shape)
