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
from .model import ensemble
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
def simulate(p, omega, n_periods, h_max=0.05, seed=None, x0=None, every=1, t0=0.0):
    """Returns a :class:`gearmodel.dynamics.Trajectory` (``.t``, ``.x`` (n, 10),
    ``.status``) over ``n_periods`` mesh periods from time ``t0``, sampled every
    ``every`` RK4 steps.

    ``seed`` (None, int or SeedSequence) seeds the random perturbations, if any.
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


def portrait(p, omega, n_transient, n_periods=20, n_points=100, h_max=0.05, seed=None,
             x0=None):
    """Returns ``(trajectory, section)`` for a phase portrait and Poincare map: the
    section is :func:`poincare` (``n_points`` samples after ``n_transient`` periods), the
    trajectory the ``n_periods`` periods that follow its first point (a perturbed one is
    driven by child 1 of ``SeedSequence(seed)``, the section by child 0)."""
    p = _params(p)
    omega = _omega(omega)
    seed = v.seed("seed", seed)
    kids = root_sequence(seed).spawn(2)
    section = poincare(p, omega, n_transient, n_points, h_max, kids[0], x0)
    h, nper = _step(p, omega, h_max)
    start = section[0] if np.all(np.isfinite(section[0])) else _x0(x0)
    t0 = n_transient * int(round(nper)) * h if p.sampling == "exact" else \
        round(n_transient * nper) * h
    tr = simulate(p, omega, n_periods, h_max, kids[1], start, t0=t0)
    return tr, section


def poincare(p, omega, n_transient, n_points, h_max=0.05, seed=None, x0=None):
    """Returns the (n_points, 10) stroboscopic samples at t = k T, k = n_transient, ...
    (NaN from a divergence on; check ``np.isnan``). ``p.sampling`` picks exact or
    nearest-step sampling."""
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
    """Stroboscopic samples over a grid of mesh frequencies.

    omega (n,), points (n, n_points, 10), status (list of n strings), h (n,) step used,
    params (dict), settings (dict: n_transient, n_points, h_max, seed entropy).
    """
    omega: np.ndarray
    points: np.ndarray
    status: list
    h: np.ndarray
    params: dict
    settings: dict = field(default_factory=dict)

    @property
    def diverged(self):
        """Boolean (n,) mask of the frequencies whose trajectory diverged."""
        return np.array([s != "ok" for s in self.status])

    def regimes(self, lyapunov=None, **kw):
        """Returns a list of :class:`gearmodel.dynamics.Regime`, one per frequency.

        ``lyapunov`` (n,) separates chaos from quasi-periodicity. Keywords override
        :data:`CLASSIFY` (``components``: the states tested, default (x9, x10)).
        """
        return [regime(self.points[j], self.status[j],
                       None if lyapunov is None else lyapunov[j], **kw)
                for j in range(self.omega.size)]


def regime(points, status="ok", lyapunov=None, **kw):
    """Returns the :class:`gearmodel.dynamics.Regime` of one gear Poincare sequence
    (n_points, 10), judged on the states and tolerances of :data:`CLASSIFY`."""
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


#: sweep engines: "direct" evaluates the forcing at every stage (any model; the book's
#: default), "ensemble" advances lanes of frequencies on tabulated forcing
#: (:mod:`gearmodel.model.ensemble`; unperturbed, mesh-synchronous models), "auto" takes the
#: ensemble when the model allows it and the direct path otherwise
ENGINES = ("direct", "ensemble", "auto")


def _engine(p, engine):
    """Returns True when the sweep should run on the ensemble engine."""
    v.choice("engine", engine, ENGINES)
    why = ensemble.supported(p)
    if engine == "ensemble" and why is not None:
        raise ValueError(f"engine 'ensemble' cannot run this model: {why}; use "
                         f"engine='direct' or 'auto'")
    return engine != "direct" and why is None


def engine_used(p, engine, renorm_periods=1):
    """Returns the engine ("direct" or "ensemble") a sweep of ``p`` with ``engine`` runs
    on (ValueError as the sweeps raise it); the cache keys results by it, so "auto" and
    the engine it picks share entries."""
    p = _params(p)
    return "ensemble" if _engine(p, engine) and renorm_periods == 1 else "direct"


def _seeds(seed, n):
    root = root_sequence(seed)
    return root, root.spawn(n)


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


def _blocks(steps):
    """Returns consecutive slices of the rows of a sweep whose rows cost ``steps`` RK4
    steps each: first one row alone, then blocks that close once they hold
    :data:`BLOCK_STEPS` per thread and at least one row per thread."""
    from numba import get_num_threads
    nt = max(1, get_num_threads())
    budget = BLOCK_STEPS * nt
    # the lone first row runs on the calling thread (threads.strided with one item), so
    # numba loads or compiles the kernels there, where Ctrl-C can stop it
    out, a, acc = [slice(0, 1)], 1, 0.0
    for j, c in enumerate(np.asarray(steps, dtype=np.float64)[1:], start=1):
        acc += c
        if acc >= budget and j + 1 - a >= nt:
            out.append(slice(a, j + 1))
            a, acc = j + 1, 0.0
    if a < len(steps):
        out.append(slice(a, len(steps)))
    return out


def _by_blocks(steps, desc, run):
    """Calls ``run(block)`` for the blocks of :func:`_blocks` in order, with a tqdm bar over
    the rows when :func:`progress_bars` is on."""
    from tqdm import tqdm
    bar = tqdm(total=len(steps), desc=desc, unit="freq", disable=bar_disabled(_PROGRESS.get()))
    counted = False
    try:
        for k, blk in enumerate(_blocks(steps)):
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


def bifurcation(p, omegas, n_transient, n_points, h_max=0.05, seed=None, x0=None,
                engine="direct"):
    """Returns a :class:`Bifurcation`: for every mesh frequency in ``omegas`` (increasing),
    the stroboscopic samples k = n_transient, ..., n_transient + n_points - 1, from the same
    initial state ``x0`` (the paper's by default; no continuation, note 22).

    Parallel over frequencies (Python threads over GIL-free numba kernels); bitwise
    independent of the thread count. The direct path runs the frequencies in blocks of
    about :data:`BLOCK_STEPS` steps per thread (Ctrl-C or :data:`STOP` ends it after the
    current block; a tqdm bar inside :func:`progress_bars`), with the same bits.
    Perturbed runs draw frequency j's noise from child j of ``SeedSequence(seed)``.
    ``engine`` (:data:`ENGINES`): "ensemble"/"auto" run unperturbed models on tabulated
    forcing, several times faster and equal to "direct" to rounding.
    """
    p = _params(p)
    omegas = v.grid("omegas", omegas)
    if np.any(omegas <= 0):
        raise ValueError("omegas must be > 0")
    seed = v.seed("seed", seed)
    x = _x0(x0)
    hs = _steps(p, omegas, h_max)[0]
    if _engine(p, engine):
        n_transient = v.integer("n_transient", n_transient, 0)
        n_points = v.integer("n_points", n_points, 1)
        pts, codes, H = ensemble.section(p, omegas, n_transient, n_points, h_max, x,
                                         p.bound)
        settings = dict(n_transient=n_transient, n_points=n_points, h_max=float(h_max),
                        seed_entropy=None, engine="ensemble")
        return Bifurcation(omegas, pts, [STATUS_NAMES[int(c)] for c in codes], H,
                           p.to_dict(), settings)
    periods = 2.0 * np.pi / omegas
    P = np.stack([p.pack(w) for w in omegas])
    root, kids = _seeds(seed, omegas.size)
    noises = [Perturbation(p, h, s) for h, s in zip(hs, kids)] if p.perturbed else None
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
    settings = dict(n_transient=int(n_transient), n_points=int(n_points),
                    h_max=float(h_max), seed_entropy=str(root.entropy), engine="direct")
    return Bifurcation(omegas, pts, status, H, p.to_dict(), settings)


def max_lyapunov(p, omega, n_transient=2000, n_periods=2000, h_max=0.05, seed=None,
                 x0=None, renorm_periods=1, d0=1e-8):
    """Returns the maximal Lyapunov exponent (per unit dimensionless time) at ``omega``.

    Benettin's two-trajectory method (no Jacobian, valid for the non-smooth model); the
    companion starts after ``n_transient`` periods, the average runs over ``n_periods``,
    renormalising every ``renorm_periods`` mesh periods. NaN if the trajectory diverges.
    """
    curve = lyapunov_curve(p, [omega], n_transient, n_periods, h_max, seed, x0,
                           renorm_periods, d0)
    return float(curve.lam[0])


@dataclass(frozen=True)
class LyapunovCurve:
    """omega (n,), lam (n,) maximal exponents (NaN where diverged), status, settings."""
    omega: np.ndarray
    lam: np.ndarray
    status: list
    params: dict
    settings: dict = field(default_factory=dict)


def lyapunov_curve(p, omegas, n_transient=2000, n_periods=2000, h_max=0.05, seed=None,
                   x0=None, renorm_periods=1, d0=1e-8, engine="direct"):
    """Returns a :class:`LyapunovCurve`: :func:`max_lyapunov` at every frequency of
    ``omegas``, parallel over frequencies. Child j of ``SeedSequence(seed)`` drives the
    perturbations of frequency j (both trajectories see the same noise). ``engine`` as
    for :func:`bifurcation` (the ensemble renormalises every mesh period); the direct path
    runs in blocks as :func:`bifurcation` does."""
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
    if engine == "ensemble" and renorm_periods != 1:
        raise ValueError("engine 'ensemble' renormalises every mesh period: "
                         "renorm_periods must be 1")
    if _engine(p, engine) and renorm_periods == 1:
        lam, codes = ensemble.max_lyapunov(p, omegas, n_transient, n_periods, h_max, x, d0,
                                           p.bound)
        settings = dict(n_transient=n_transient, n_periods=n_periods, h_max=float(h_max),
                        renorm_periods=1, seed_entropy=None, engine="ensemble")
        return LyapunovCurve(omegas, lam, [STATUS_NAMES[int(c)] for c in codes],
                             p.to_dict(), settings)
    I_acc = np.rint(n_transient * nper).astype(np.int64)
    NS = np.maximum(1, np.rint(n_periods * nper)).astype(np.int64)
    R = np.maximum(1, np.rint(renorm_periods * nper)).astype(np.int64)
    P = np.stack([p.pack(w) for w in omegas])
    root, kids = _seeds(seed, omegas.size)
    noises = [Perturbation(p, h, s) for h, s in zip(H, kids)] if p.perturbed else None
    n = omegas.size
    lam, status = np.empty(n), [None] * n

    def run(blk):
        lam[blk], status[blk] = dyn.sweep_max_lyapunov(
            gear_rhs, x, P[blk], H[blk], I_acc[blk], NS[blk], R[blk], d0=d0, bound=p.bound,
            noises=None if noises is None else noises[blk], noise_offset=L.NOISE0)

    # two trajectories per frequency
    _by_blocks(2 * (I_acc + NS), "lyapunov", run)
    settings = dict(n_transient=n_transient, n_periods=n_periods, h_max=float(h_max),
                    renorm_periods=renorm_periods, seed_entropy=str(root.entropy),
                    engine="direct")
    return LyapunovCurve(omegas, lam, status, p.to_dict(), settings)


def lyapunov_spectrum(p, omega, n_transient=2000, n_periods=2000, h_max=0.05, x0=None,
                      renorm_periods=1):
    """Returns the ten Lyapunov exponents at ``omega`` (QR method on the variational
    equations with :func:`gearmodel.model.gear.gear_jac`; unperturbed model only). Their sum
    equals the time average of the Jacobian's trace."""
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
    exponentially whatever the forcing does."""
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
    31), for the unperturbed mesh phase omega * t."""
    p = _params(p)
    omega = _omega(omega)
    t = np.asarray(t, dtype=np.float64)
    pk = p.pack(omega)
    return np.array([friction_coefficient(ti, omega * ti, pk) for ti in t.ravel()]
                    ).reshape(t.shape)


def stiffness_trace(p, omega, t):
    """Returns the mesh stiffness ratio eta(t) at times ``t`` (unperturbed phase)."""
    p = _params(p)
    omega = _omega(omega)
    pk = p.pack(omega)
    t = np.asarray(t, dtype=np.float64)
    return np.array([mesh_stiffness(omega * ti, pk) for ti in t.ravel()]).reshape(t.shape)
