"""A second check of "quasi-periodic": is the aperiodic attractor of small exponent a
torus? :class:`TorusCheck`, :func:`winding` (the test on one sequence of section
points), :func:`check` (on a diagram) and :func:`relabel`.

The diagrams call a frequency "quasi-periodic" when its section points repeat after no
period <= 32 and the maximal exponent is at most the chaos threshold. That exponent alone
cannot tell a torus from a slowly converging periodic orbit or weak chaos: a second check
is made here on the section points themselves.

Method. The frequency is run again from the diagram's initial state with the diagram's
transient and step, for 2N section points (N = max(:data:`N_MIN`, the diagram's points);
the first N are the run of N points). The points are projected onto the plane of their
two principal axes (an invariant circle of the section, embedded in the 10-D state
space, is a closed curve there) and the angle of each point about the centroid is taken;
the rotation number is the mean angle increment per section, each increment in
(-1/2, 1/2] turn (:func:`gearmodel.orbits.rotation.rotation_of`, the book's rotation
numbers). The frequency is a confirmed torus when

- the points wind monotonically: every increment has the same sign, none below
  :data:`MIN_STEP` turns (an orbit on a circle star-shaped about its centroid does;
  a chaotic cloud or a fixed point does not), and
- the rotation number converges as the run doubles: |rho_2N - rho_N| < tol with
  tol = :data:`TOL_FACTOR` / N. For a circle homeomorphism of rotation number rho the
  sum of n increments lies within one turn of n rho, so |rho_N - rho| < 1/N and
  |rho_2N - rho| < 1/(2N): a torus always passes at 1.5/N; and
- the points stay on their curve: the mean distance from the centroid over the second
  N points is that over the first N within :data:`DRIFT_TOL` (relative). A stable
  focus whose multipliers turn by an angle per section also winds monotonically with a
  converged rotation number (the angle of the multipliers) while it spirals in: there
  the distance shrinks by |mu|^N (a quarter over 256 sections at |mu| = 0.995); on an
  invariant circle the two means differ by the ergodic average's error, O(1/N);
- the points are not locked: no period q <= :data:`Q_LOCK` returns every point within
  :data:`LOCK_TOL` of the orbit's size (max |x_(i+q) - x_i| over the two plane
  coordinates). Such a set is a periodic orbit on the torus (a locked one, period q
  above the classifier's 32 or blurred by the fixed step's error at the dead-zone
  crossings), not a quasi-periodic one. A torus of rotation number rho returns within
  about pi |q rho - p| of its size after q sections, so one this close to a rational of
  denominator <= 64 is not told from a locked orbit at this resolution: it stays
  unresolved, which is the cautious side.

Otherwise it is "aperiodic (unresolved)". The rotation numbers are reported in [0, 1/2]
(the orientation of the principal plane, hence the sign, is arbitrary).
"""

from dataclasses import dataclass, field

import numpy as np

from ..dynamics.classify import Regime
from ..orbits.rotation import rotation_of
from ..services import cache

#: the least number of section points N of the first run (the second has 2N)
N_MIN = 256
#: the tolerance on |rho_2N - rho_N| is TOL_FACTOR / N (see the module's method)
TOL_FACTOR = 1.5
#: the least |angle increment| (turns) of a winding point: below it the point does not move
MIN_STEP = 1e-6
#: the largest relative change of the mean distance from the centroid between the first
#: and the second N points of a torus
DRIFT_TOL = 2e-2
#: the longest period tested for locking, and the return distance (relative to the
#: orbit's size) under which the points are a locked periodic orbit
Q_LOCK = 64
LOCK_TOL = 5e-3
#: the label of a quasi-periodic frequency that the check does not confirm
UNRESOLVED = "aperiodic (unresolved)"


@dataclass(frozen=True)
class TorusCheck:
    """:func:`check`'s result, one entry per grid frequency of the diagram: ``confirmed``
    (labelled quasi-periodic and a torus by the second check), ``unresolved`` (labelled
    quasi-periodic, not confirmed), ``rho_n`` and ``rho_2n`` (the rotation numbers over N
    and 2N points, NaN where not labelled quasi-periodic), ``monotone`` (the points wind
    monotonically), ``n`` (N), ``tol`` and ``locked`` (the period q <= :data:`Q_LOCK`
    after which the points return within :data:`LOCK_TOL` of their size, 0 for none)."""
    confirmed: np.ndarray = field(repr=False)
    unresolved: np.ndarray = field(repr=False)
    rho_n: np.ndarray = field(repr=False)
    rho_2n: np.ndarray = field(repr=False)
    monotone: np.ndarray = field(repr=False)
    n: int
    tol: float
    locked: np.ndarray = field(default=None, repr=False)
    drift: np.ndarray = field(default=None, repr=False)

    @property
    def counts(self):
        """Returns (labelled quasi-periodic, confirmed) counts.

        Returns
        -------
        (int, int)
        """
        return int(self.confirmed.sum() + self.unresolved.sum()), int(self.confirmed.sum())


def _plane(points):
    # the two principal axes of the centred points: the plane a closed curve of the
    # section spans best, whatever the components it lives in
    x = points - points.mean(axis=0)
    _, _, vt = np.linalg.svd(x, full_matrices=False)
    return x @ vt[:2].T


def locked_period(points, q_max=Q_LOCK, rel_tol=LOCK_TOL):
    """Returns the least period q <= ``q_max`` after which every point returns within
    ``rel_tol`` of the points' size in their principal plane, or 0 for none.

    Parameters
    ----------
    points : (m, dim) array_like
        Consecutive section points, m > q_max, dim >= 2.
    q_max : int
        The longest period tested, >= 1.
    rel_tol : float
        The return distance relative to the largest extent of the points, > 0.

    Returns
    -------
    int
    """
    pts = np.asarray(points, dtype=np.float64)
    if isinstance(q_max, bool) or not isinstance(q_max, (int, np.integer)) or q_max < 1:
        raise ValueError(f"q_max must be an integer >= 1, got {q_max!r}")
    if pts.ndim != 2 or pts.shape[1] < 2 or pts.shape[0] <= q_max:
        raise ValueError(f"points must be an (m, dim) array with m > q_max = {q_max} and "
                         f"dim >= 2, got shape {pts.shape}")
    if not rel_tol > 0:
        raise ValueError(f"rel_tol must be > 0, got {rel_tol!r}")
    if not np.all(np.isfinite(pts)):
        return 0
    xy = _plane(pts)
    size = float(np.max(np.ptp(xy, axis=0)))
    if size == 0.0:
        return 1
    for q in range(1, q_max + 1):
        if np.max(np.abs(xy[q:] - xy[:-q])) <= rel_tol * size:
            return q
    return 0


def drift(points, n):
    """Returns the relative change of the mean distance of the points from their centroid
    (in their principal plane) from the first ``n`` points to the next ``n``.

    Parameters
    ----------
    points : (m, dim) array_like
        Consecutive section points, m >= 2 n, dim >= 2.
    n : int
        The first run's length, >= 2.

    Returns
    -------
    float
        ``mean r[n:2n] / mean r[:n] - 1``: about 0 on an invariant circle, negative on a
        spiral into a focus; NaN when a point is not finite or every r is 0.
    """
    pts = np.asarray(points, dtype=np.float64)
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 2:
        raise ValueError(f"n must be an integer >= 2, got {n!r}")
    if pts.ndim != 2 or pts.shape[1] < 2 or pts.shape[0] < 2 * n:
        raise ValueError(f"points must be an (m, dim) array with m >= 2 n = {2 * n} and "
                         f"dim >= 2, got shape {pts.shape}")
    pts = pts[:2 * n]
    if not np.all(np.isfinite(pts)):
        return float("nan")
    r = np.hypot(*_plane(pts).T)
    first = float(np.mean(r[:n]))
    return float(np.mean(r[n:]) / first - 1.0) if first > 0 else float("nan")


def winding(points, n, min_step=MIN_STEP):
    """Returns ``(rho_n, rho_2n, monotone)`` of a sequence of section points: the
    rotation numbers about the centroid over the first ``n`` and over all points, and
    whether the points wind monotonically (the module's method).

    Parameters
    ----------
    points : (m, dim) array_like
        Consecutive section points, m >= 2 n, dim >= 2.
    n : int
        The first run's length, >= 2.
    min_step : float
        The least |increment| (turns) of a winding point, >= 0.

    Returns
    -------
    (float, float, bool)
        NaN rotation numbers and False when a point is not finite.
    """
    pts = np.asarray(points, dtype=np.float64)
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 2:
        raise ValueError(f"n must be an integer >= 2, got {n!r}")
    if pts.ndim != 2 or pts.shape[1] < 2 or pts.shape[0] < 2 * n:
        raise ValueError(f"points must be an (m, dim) array with m >= 2 n = {2 * n} and "
                         f"dim >= 2, got shape {pts.shape}")
    if not min_step >= 0:
        raise ValueError(f"min_step must be >= 0, got {min_step!r}")
    pts = pts[:2 * n]
    if not np.all(np.isfinite(pts)):
        return float("nan"), float("nan"), False
    xy = _plane(pts)
    # the same centre for both runs: the rotation over N is then a prefix of that over 2N
    rho_n = rotation_of(xy[:n], np.zeros(2), (0, 1))
    rho_2n = rotation_of(xy, np.zeros(2), (0, 1))
    ang = np.arctan2(xy[:, 1], xy[:, 0])
    inc = np.diff(ang) / (2 * np.pi)
    inc = inc - np.ceil(inc - 0.5)
    monotone = bool(np.all(inc > min_step) or np.all(inc < -min_step))
    return abs(rho_n), abs(rho_2n), monotone


def is_torus(rho_n, rho_2n, monotone, n, locked=0, drift=0.0):
    """Returns whether one frequency is a confirmed torus: it winds monotonically,
    |rho_2n - rho_n| < :data:`TOL_FACTOR` / n, it is not locked and its distance from
    the centroid does not drift (|drift| <= :data:`DRIFT_TOL`).

    Parameters
    ----------
    rho_n, rho_2n : float
    monotone : bool
    n : int
    locked : int
        :func:`locked_period` of its points (0: not locked).
    drift : float
        :func:`drift` of its points.

    Returns
    -------
    bool
    """
    return bool(monotone and not locked and np.isfinite(rho_n) and np.isfinite(rho_2n)
                and abs(rho_2n - rho_n) < TOL_FACTOR / n and abs(drift) <= DRIFT_TOL)


def _quasi(d):
    return np.array([r.label == "quasi-periodic" for r in d.regimes], dtype=bool)


def check(d, params, s, h_max, x0=None, seed=None):
    """Returns the :class:`TorusCheck` of diagram ``d``: the second check at each of its
    frequencies labelled "quasi-periodic" (the module's method; the runs are cached).

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
    params : GearParams
        The diagram's model.
    s : gearmodel.paper.cases.Settings
        The diagram's sweep settings (its transient and number of points).
    h_max : float
        The diagram's step bound.
    x0 : None or (10,) array_like
        The diagram's initial state (default the paper's).
    seed : None or int
        The diagram's noise seed (a perturbed model is rerun on its whole grid, since
        the noise of frequency j is child j of the seed).

    Returns
    -------
    TorusCheck
    """
    q = _quasi(d)
    nw = q.size
    n = max(N_MIN, int(s.n_points))
    rho_n, rho_2n = np.full(nw, np.nan), np.full(nw, np.nan)
    mono = np.zeros(nw, dtype=bool)
    lock = np.zeros(nw, dtype=int)
    dr = np.full(nw, np.nan)
    idx = np.flatnonzero(q)
    if idx.size:
        omegas = np.asarray(d.bif.omega, dtype=np.float64)
        run = idx if not params.perturbed else np.arange(nw)
        bif = cache.bifurcation(params, omegas[run], s.n_transient, 2 * n, h_max=h_max,
                                seed=seed, x0=x0)
        pos = {int(j): i for i, j in enumerate(run)}
        for j in idx:
            pts = bif.points[pos[int(j)]]
            rho_n[j], rho_2n[j], mono[j] = winding(pts, n)
            lock[j] = locked_period(pts)
            dr[j] = drift(pts, n)
    conf = np.array([q[j] and is_torus(rho_n[j], rho_2n[j], mono[j], n, lock[j], dr[j])
                     for j in range(nw)], dtype=bool)
    return TorusCheck(conf, q & ~conf, rho_n, rho_2n, mono, n, TOL_FACTOR / n, lock, dr)


def relabel(d, tc):
    """Returns diagram ``d`` with its unconfirmed "quasi-periodic" frequencies relabelled
    ``Regime("aperiodic (unresolved)", 0, n_distinct)``.

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
    tc : TorusCheck
        Of ``d`` (one entry per frequency; ValueError otherwise).

    Returns
    -------
    gearmodel.paper.study.Diagram
    """
    import dataclasses
    if tc.unresolved.size != len(d.regimes):
        raise ValueError(f"tc must have one entry per frequency of d ({len(d.regimes)}), "
                         f"got {tc.unresolved.size}")
    regs = [Regime(UNRESOLVED, 0, r.n_distinct) if u else r
            for r, u in zip(d.regimes, tc.unresolved)]
    return dataclasses.replace(d, regimes=regs)
