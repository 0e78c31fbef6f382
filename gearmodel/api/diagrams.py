"""Bifurcation diagrams of the gear model: :func:`bifurcation` (stroboscopic samples over a
grid of mesh frequencies, a :class:`Bifurcation`) and :func:`regime` (what one frequency's
samples are: period-n, quasi-periodic, chaotic, diverged), judged by :data:`CLASSIFY`.
"""

from dataclasses import dataclass, field

import numpy as np

from .. import dynamics as dyn
from ..dynamics import STATUS_NAMES
from ..dynamics import checks as v
from ..dynamics.classify import classify
from ..model import ensemble
from ..model import layout as L
from ..model.gear import gear_rhs
from .arguments import frequency_grid, gear_params, initial_state, steps, sweep_lanes
from .sweeps import ENSEMBLE_BLOCK_FACTOR, frequency_noises, run_blocks, seed_entropy

#: the bifurcation diagrams plot x10 = delta' (note 21)
X10 = 9
#: periodicity is judged on (x9, x10) = (delta, delta'), in backlash units. The eccentric
#: forcing at w/z makes the exact period z*T; its imprint on x9, x10 at the section is
#: far below ``atol`` in the periodic regimes, so these tolerances see period-1.
CLASSIFY = dict(components=(8, 9), rtol=1e-3, atol=1e-4, max_period=32)
#: the gear model's chaos threshold on the maximal exponent (per unit dimensionless time):
#: above it an aperiodic attractor counts as chaos, below it as quasi-periodic. Finite-time
#: estimates of a zero exponent over a thousand mesh periods scatter by a few 1e-4, well
#: below it; the weakest chaos of the baseline lies above it.
CHAOS_THRESHOLD = 2e-3
#: section points closer than this (max-norm on (x9, x10), backlash units) are one point
#: when a cloud's points are counted: far below the classification's tolerance
#: (:data:`CLASSIFY`), which merges a cloud narrower than it into a few "points"
DISTINCT_TOL = 1e-9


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


def distinct_points(points, tol=DISTINCT_TOL):
    """Returns the number of distinct section points of ``points`` on (x9, x10), by the
    greedy max-norm clustering of :func:`gearmodel.dynamics.count_distinct`.

    Parameters
    ----------
    points : array_like, shape (n, 10)
        Section points (e.g. :func:`poincare`).
    tol : float, optional
        Points closer than this are one (default :data:`DISTINCT_TOL`), >= 0.

    Returns
    -------
    int
        Between 0 and n.
    """
    pts = np.asarray(points, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] != 10:
        raise ValueError(f"points must have shape (n, 10), got {pts.shape}")
    tol = v.finite_real("tol", tol)
    if tol < 0:
        raise ValueError(f"tol must be >= 0, got {tol!r}")
    return dyn.count_distinct(pts[:, list(CLASSIFY["components"])], tol)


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


def bifurcation_settings(n_transient, n_points, h_max, root, engine):
    """Returns the ``settings`` of a :class:`Bifurcation` (every engine, and the pair of
    :func:`~gearmodel.api.bifurcation_and_lyapunov`, records the same keys).

    Parameters
    ----------
    n_transient : int
        Mesh periods skipped before the first sample.
    n_points : int
        Samples per frequency.
    h_max : float
        Largest RK4 step.
    root : numpy.random.SeedSequence or None
        The root of the noise drawn (None without noise).
    engine : str
        The engine that ran ("direct", "ensemble" or "carried").

    Returns
    -------
    dict
        n_transient, n_points, h_max, seed_entropy and engine.
    """
    return dict(n_transient=int(n_transient), n_points=int(n_points), h_max=float(h_max),
                seed_entropy=seed_entropy(root), engine=engine)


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
    p = gear_params(p)
    omegas = frequency_grid(omegas)
    seed = v.seed("seed", seed)
    x = initial_state(x0)
    hs = steps(p, omegas, h_max)[0]
    lanes = sweep_lanes(p, engine)
    if lanes is not None:
        n_transient = v.integer("n_transient", n_transient, 0)
        n_points = v.integer("n_points", n_points, 1)
        pts = np.empty((omegas.size, n_points, x.size))
        codes, H = np.empty(omegas.size, np.int64), np.empty(omegas.size)
        # frequency j's noise from child j, as on the direct path (the same draws)
        root, noises = frequency_noises(p, seed, hs, omegas)

        def run_lanes(blk):
            # the lanes' results do not depend on which frequencies share a call (tested)
            pts[blk], codes[blk], H[blk] = lanes.section(
                p, omegas[blk], n_transient, n_points, h_max, x, p.bound,
                None if noises is None else noises[blk])

        run_blocks((n_transient + n_points) * steps(p, omegas, h_max)[1], "bifurcation",
                   run_lanes, ENSEMBLE_BLOCK_FACTOR, ensemble.LANES)
        drawn = None if noises is None else root
        return Bifurcation(omegas, pts, [STATUS_NAMES[int(c)] for c in codes], H,
                           p.to_dict(), bifurcation_settings(n_transient, n_points, h_max,
                                                             drawn, "ensemble"))
    periods = 2.0 * np.pi / omegas
    P = np.stack([p.pack(w) for w in omegas])
    root, noises = frequency_noises(p, seed, hs, omegas)
    n = omegas.size
    pts = np.empty((n, v.integer("n_points", n_points, 1), x.size))
    status, H = [None] * n, np.empty(n)

    def run(blk):
        pts[blk], status[blk], H[blk] = dyn.sweep_stroboscopic(
            gear_rhs, x, P[blk], periods[blk], n_transient, n_points, h_max,
            mode=p.sampling, bound=p.bound, noises=None if noises is None else noises[blk],
            noise_offset=L.NOISE0)

    nper = steps(p, omegas, h_max)[1]
    run_blocks((v.integer("n_transient", n_transient, 0) + n_points) * nper,
               "bifurcation", run)
    return Bifurcation(omegas, pts, status, H, p.to_dict(),
                       bifurcation_settings(n_transient, n_points, h_max, root, "direct"))
