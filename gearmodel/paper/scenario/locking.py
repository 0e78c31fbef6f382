"""Locked windows on the torus: where the scan of rotation numbers past each
Neimark–Sacker point runs (:func:`lock_scan_omegas`), whether an attractor is locked at
a rational p/q (:func:`locked_ratio`, :func:`repeat_gap`), the runs of locked
frequencies (:func:`locked_windows`) and the numbers the chapter reports about them
(:func:`locking_facts`)."""

import math
from fractions import Fraction

import numpy as np

from .rotations import winds
from .transitions import of_kind


#: the repetition tolerance of :func:`locked_ratio`, relative to the circle's size: a
#: p/q-locked attractor still settling after the run passes; a quasi-periodic circle
#: whose rotation number drifts measurably from p/q does not
LOCK_TOL = 0.05


def lock_scan_omegas(branch, s):
    """Returns the frequencies of the locking scan: from the first Neimark–Sacker point of
    the period-1 ``branch`` ``s.lock_span`` up, and from its last one ``s.lock_span`` down
    (the sides on which the branch is unstable and a torus can exist), every
    ``s.lock_step`` in w_h*.

    Parameters
    ----------
    branch : OrbitBranch
        The period-1 branch continued in omega.
    s : Settings

    Returns
    -------
    numpy.ndarray
        Increasing, rounded to 1e-6 (so that cache keys are stable).
    """
    ns = sorted(e.value for e in branch.events if e.kind == "neimark-sacker")
    if not ns:
        return np.array([])
    n = int(round(s.lock_span / s.lock_step))
    parts = [ns[0] + s.lock_step * np.arange(1, n + 1)]
    if len(ns) > 1:
        parts.append(ns[-1] - s.lock_step * np.arange(n, 0, -1))
    return np.unique(np.round(np.concatenate(parts), 6))


def locked_ratio(rotation, max_q=30, rel_tol=LOCK_TOL):
    """Returns ``(p, q)`` when the attractor of a :class:`gearmodel.orbits.Rotation` is
    locked at the rational rotation number p/q (q <= ``max_q``), else None.

    Method: a p/q-locked circle carries a period-q orbit of the mesh-period section,
    i.e. (with the eccentric forcing) a fixed point of the L = lcm(q, Z)-fold map, Z =
    the forcing period of the orbit. The candidate p/q is the rational with q <= max_q
    nearest |rho|; the attractor is locked when it winds (:func:`winds`) and its section
    points, over the second half of the run, repeat after L mesh periods to
    ``rel_tol`` times their largest distance from the orbit. This does not depend on the
    precision of rho (about 1 / n_points on a quasi-periodic circle).

    Parameters
    ----------
    rotation : gearmodel.orbits.Rotation
    max_q : int
        The largest denominator tried (default 30).
    rel_tol : float
        The repetition tolerance relative to the circle's size (default
        :data:`LOCK_TOL`).

    Returns
    -------
    None or (int, int)
    """
    if not winds(rotation):
        return None
    fr = Fraction(abs(rotation.rho)).limit_denominator(max_q)
    pp, q = fr.numerator, fr.denominator
    if pp == 0:
        return None
    return (pp, q) if repeat_gap(rotation, q) <= rel_tol else None


def repeat_gap(rotation, q):
    """Returns how far the section points of a :class:`gearmodel.orbits.Rotation` are
    from repeating after L = lcm(q, Z) mesh periods (Z the orbit's forcing period): the
    largest change over L periods in (delta, delta') over the second half of the run,
    relative to the largest distance from the orbit (0 on a p/q-locked circle; NaN when
    the run is too short or not finite).

    Parameters
    ----------
    rotation : gearmodel.orbits.Rotation
    q : int >= 1

    Returns
    -------
    float
    """
    Z = rotation.orbit.periods
    L = q * Z // math.gcd(q, Z)
    pts = rotation.points[:, 8:10]
    half = pts[pts.shape[0] // 2:]
    big = np.max(rotation.radius) if np.size(rotation.radius) else np.nan
    if half.shape[0] <= L or not np.all(np.isfinite(half)) or not big > 0:
        return float("nan")
    return float(np.max(np.abs(half[L:] - half[:-L])) / big)


def locked_windows(rotations, max_q=30, rel_tol=LOCK_TOL):
    """Returns the locked windows of a scan of rotation numbers: maximal runs of
    consecutive scan frequencies whose attractors are locked at the same p/q
    (:func:`locked_ratio`), as dicts with ``p``, ``q``, ``lo``, ``hi`` (w_h* of the
    first and last locked frequency), ``width`` (hi - lo: 0 for a window seen at one
    frequency, i.e. narrower than the scan step) and ``n`` (frequencies).

    Parameters
    ----------
    rotations : sequence of gearmodel.orbits.Rotation
        In increasing frequency (:func:`rotation_scan`).
    max_q, rel_tol
        As :func:`locked_ratio`.

    Returns
    -------
    list of dict
    """
    out = []
    cur = None
    for r in rotations:
        lock = locked_ratio(r, max_q, rel_tol)
        if lock is not None and cur is not None and (cur["p"], cur["q"]) == lock:
            cur["hi"], cur["n"] = float(r.omega), cur["n"] + 1
        else:
            if cur is not None:
                out.append(cur)
            cur = None if lock is None else dict(p=lock[0], q=lock[1], lo=float(r.omega),
                                                 hi=float(r.omega), n=1)
    if cur is not None:
        out.append(cur)
    for c in out:
        c["width"] = c["hi"] - c["lo"]
    return out


#: the point counts of the paper's bands (B2, B4, C2, S1): 4, 9 and 13
PAPER_COUNTS = (4, 9, 13)


def rationals_between(lo, hi, q):
    """Returns the fractions p/q (as (p, q), in lowest terms with denominator q) in
    [lo, hi].

    Parameters
    ----------
    lo, hi : float
    q : int >= 1

    Returns
    -------
    list of (int, int)
    """
    return [(pp, q) for pp in range(1, q) if math.gcd(pp, q) == 1 and lo <= pp / q <= hi]


def locking_facts(sc, rows, max_q=30):
    """Returns the numbers of the locking section of chapter 10 (and the scorecard):
    ``windows`` (:func:`locked_windows` of the scan), ``step`` (the scan step, w_h*),
    ``ranges`` (the scanned w_h* intervals), ``rho_lo``/``rho_hi`` (the range of |rho|
    of the winding scan points), ``angles`` (the critical angles of the Neimark–Sacker
    points, turns per mesh period), and ``counts``: for each q of
    :data:`PAPER_COUNTS` the fractions p/q between the two extreme angles, with the
    windows found at them and the scan's closest |rho - p/q|.

    Parameters
    ----------
    sc : Scenario
    rows : list of dict
        From :func:`transitions`.
    max_q : int
        The largest denominator (default 30).

    Returns
    -------
    dict
    """
    scan = [r for r in sc.lock_scan]
    windows = locked_windows(scan, max_q)
    wind = [r for r in scan if winds(r)]
    rho = np.array([abs(r.rho) for r in wind])
    angles = [abs(np.angle(r["event"].multipliers_per_mesh_period[0])) / (2 * np.pi)
              for r in of_kind(rows, "neimark-sacker")]
    w = np.array([r.omega for r in scan])
    gaps = np.nonzero(np.diff(w) > 1.5 * np.min(np.diff(w)))[0] if w.size > 1 else []
    cuts = np.split(w, np.asarray(gaps) + 1) if w.size else []
    ranges = [(float(c[0]), float(c[-1])) for c in cuts if c.size]
    step = float(np.min(np.diff(w))) if w.size > 1 else float("nan")
    counts = {}
    lo, hi = (min(angles), max(angles)) if angles else (np.nan, np.nan)
    for q in PAPER_COUNTS:
        fr = rationals_between(lo, hi, q)
        counts[q] = [dict(p=pp, q=qq, value=pp / qq,
                          windows=[x for x in windows if (x["p"], x["q"]) == (pp, qq)],
                          closest=float(np.min(np.abs(rho - pp / qq))) if rho.size
                          else float("nan"))
                     for pp, qq in fr]
    return dict(windows=windows, step=step, ranges=ranges,
                rho_lo=float(rho.min()) if rho.size else float("nan"),
                rho_hi=float(rho.max()) if rho.size else float("nan"),
                angles=angles, counts=counts, n=len(scan))
