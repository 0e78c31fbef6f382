"""The criticality of each Neimark–Sacker point, determined numerically
(:func:`criticality`): a supercritical point gives a torus whose amplitude grows like
sqrt(|omega - omega_NS|) on the torus side and no torus on the stable side; a
subcritical one a torus of finite amplitude that persists past the point on the stable
side (hysteresis). The amplitudes are read from the locking scan's runs (each started
off the unstable orbit, :func:`~.rotations.rotation_scan`); the stable side is probed by
runs started on the torus found nearest the point (cached,
:func:`gearmodel.services.cache.rotation_number`)."""

from dataclasses import dataclass

import numpy as np

from ...services import cache
from .rotations import winds
from .transitions import last_pass

#: the slopes of log(amplitude) against log|omega - omega_NS| read as a square root
SQRT_SLOPES = (0.3, 0.75)


@dataclass(frozen=True)
class CriticalitySettings:
    """The reading: the amplitude fit over the ``n_fit`` settled winding runs nearest the
    point within ``d_max`` (w_h*; settled: the mean distance from the orbit changes by
    less than ``settle`` between the last two quarters of the run); the stable side
    probed at the distances ``probe`` (w_h*) with ``transient`` and ``points`` mesh
    periods, a probe conclusive when the orbit's linear decay over the run,
    max|mu|^(transient + points / 2) per mesh period, is below ``decay``; a torus
    persists when a conclusive probe's amplitude stays above ``keep`` times the
    starting run's."""
    n_fit: int = 6
    d_max: float = 0.03
    probe: tuple = (0.005, 0.01, 0.02)
    transient: int = 3000
    points: int = 3000
    keep: float = 0.5
    settle: float = 0.05
    decay: float = 0.05

    def __post_init__(self):
        if not (isinstance(self.n_fit, int) and self.n_fit >= 2):
            raise ValueError(f"n_fit must be an int >= 2, got {self.n_fit!r}")
        if not self.d_max > 0 or not self.probe or min(self.probe) <= 0:
            raise ValueError("d_max and every probe distance must be > 0, got "
                             f"{self.d_max!r}, {self.probe!r}")
        if not 0 < self.keep < 1:
            raise ValueError(f"keep must lie in (0, 1), got {self.keep!r}")


@dataclass(frozen=True)
class Criticality:
    """One Neimark–Sacker point's reading: ``omega_ns`` (w_h*), ``side`` (+1: the torus
    above the point, -1 below), the fit's distances ``d`` and ``amplitude`` (mean
    distance of the section points from the orbit over the run's second half), its
    ``slope`` (NaN with fewer than two points), the probes ``probes`` ((omega, start
    amplitude, end amplitude, linear decay over the run) on the stable side),
    ``conclusive`` (how many probes decay enough to tell), ``persists`` (a conclusive
    probe's torus did not decay) and ``verdict`` ("supercritical", "subcritical" or
    "undetermined")."""
    omega_ns: float
    side: int
    d: tuple
    amplitude: tuple
    slope: float
    probes: tuple
    conclusive: int
    persists: bool
    verdict: str


def amplitude(rotation):
    """Returns the mean distance from the orbit of a run's section points over its
    second half (NaN when empty or not finite).

    Parameters
    ----------
    rotation : gearmodel.orbits.Rotation

    Returns
    -------
    float
    """
    r = np.asarray(rotation.radius, float)
    h = r[r.size // 2:]
    return float(h.mean()) if h.size and np.all(np.isfinite(h)) else float("nan")


def settled(rotation, tol=0.05):
    """Returns True when a run's mean distance from the orbit changes by less than
    ``tol`` (relative) between the last two quarters of its points.

    Parameters
    ----------
    rotation : gearmodel.orbits.Rotation
    tol : float > 0

    Returns
    -------
    bool
    """
    r = np.asarray(rotation.radius, float)
    n = r.size // 4
    if n == 0 or not np.all(np.isfinite(r)):
        return False
    a, b = r[-2 * n:-n].mean(), r[-n:].mean()
    return bool(b > 0 and abs(b - a) < tol * b)


def slope(d, a):
    """Returns the least-squares slope of log(a) against log(d) (NaN with fewer than two
    positive pairs).

    Parameters
    ----------
    d, a : array_like
        Distances from the point and amplitudes.

    Returns
    -------
    float
    """
    d, a = np.asarray(d, float), np.asarray(a, float)
    ok = (d > 0) & (a > 0) & np.isfinite(d) & np.isfinite(a)
    if ok.sum() < 2:
        return float("nan")
    return float(np.polyfit(np.log(d[ok]), np.log(a[ok]), 1)[0])


def verdict(s, persists, conclusive, slopes=SQRT_SLOPES):
    """Returns "subcritical" when a torus persists on the stable side, "supercritical"
    when a conclusive probe shows none does and the amplitude grows like a square root
    (slope within ``slopes``), else "undetermined".

    Parameters
    ----------
    s : float
        The slope of :func:`slope`.
    persists : bool
    conclusive : int
        How many probes of the stable side were conclusive.
    slopes : (float, float)

    Returns
    -------
    str
    """
    if persists:
        return "subcritical"
    if conclusive and np.isfinite(s) and slopes[0] <= s <= slopes[1]:
        return "supercritical"
    return "undetermined"


def criticality(p, branch, scan, omega_ns, s=CriticalitySettings()):
    """Returns the :class:`Criticality` of the Neimark–Sacker point at ``omega_ns``.

    Parameters
    ----------
    p : GearParams
    branch : OrbitBranch
        The period-1 branch.
    scan : sequence of gearmodel.orbits.Rotation
        The locking scan (:attr:`~.compute.Scenario.lock_scan`): runs on the torus side.
    omega_ns : float
        The point (w_h*).
    s : CriticalitySettings

    Returns
    -------
    Criticality
    """
    near = sorted((r for r in scan if abs(r.omega - omega_ns) <= s.d_max and winds(r)
                   and settled(r, s.settle)),
                  key=lambda r: abs(r.omega - omega_ns))[:s.n_fit]
    if not near:
        return Criticality(float(omega_ns), 0, (), (), float("nan"), (), 0, False,
                           "undetermined")
    side = 1 if np.mean([r.omega - omega_ns for r in near]) > 0 else -1
    d = tuple(abs(r.omega - omega_ns) for r in near)
    amp = tuple(amplitude(r) for r in near)
    start = near[0]
    probes = []
    for dp in s.probe:
        w = float(omega_ns - side * dp)
        r = cache.rotation_number(p, w, n_transient=s.transient, n_points=s.points,
                                  x0=np.asarray(start.points[-1], float),
                                  x_guess=last_pass(branch, w))
        mu = float(np.max(np.abs(r.orbit.multipliers_per_mesh_period)))
        probes.append((w, amp[0], amplitude(r), mu ** (s.transient + s.points / 2)))
    good = [x for x in probes if x[3] < s.decay]
    persists = any(np.isfinite(e) and e > s.keep * a for _, a, e, _ in good)
    k = slope(d, amp)
    return Criticality(float(omega_ns), side, d, amp, k, tuple(probes), len(good),
                       bool(persists), verdict(k, persists, len(good)))


def criticality_text(c, omega_ref, label=""):
    """Returns the sentence on one point's criticality, from its reading.

    Parameters
    ----------
    c : Criticality
    omega_ref : float
    label : str
        The point's label in the table of transitions (e.g. "NS4").

    Returns
    -------
    str
    """
    name = f"{label} at $\\omega$ = {c.omega_ns * omega_ref:.1f}".strip()
    if not c.d:
        return f"* **{name}.** No run of the scan winds around the orbit near it: its " \
               f"criticality is undetermined."
    side = "above" if c.side > 0 else "below"
    other = "below" if c.side > 0 else "above"
    fit = (f"the torus amplitude {side} it grows with slope {c.slope:.2f} in "
           f"log-log against $|\\omega - \\omega_{{NS}}|$ over {len(c.d)} runs "
           f"({min(c.d) * omega_ref:.2f}–{max(c.d) * omega_ref:.2f} from it; 0.5 is the "
           f"square root of a supercritical point)")
    probe = "; ".join(f"{e:.1e} at {w * omega_ref:.2f} (linear decay {g:.0e})"
                      for w, _, e, g in c.probes)
    start = c.amplitude[0]
    if not c.conclusive:
        tail = "no probe decays enough to tell whether it persists there"
    elif c.persists:
        tail = "it persists on the stable side (hysteresis)"
    else:
        tail = "it does not persist on the stable side (no hysteresis)"
    hyst = (f"runs started on the torus nearest the point, amplitude {start:.1e}, end "
            f"{other} it at amplitude {probe}: {tail}")
    end = {"supercritical": "supercritical", "subcritical": "subcritical",
           "undetermined": "of undetermined criticality"}[c.verdict]
    return f"* **{name}.** The point is {end}: {fit}; {hyst}."


def ns_criticality(sc, rows, s=CriticalitySettings()):
    """Returns ``[(label, Criticality), ...]``: the reading of every Neimark–Sacker
    point of the period-1 branch, with its label in the table of transitions.

    Parameters
    ----------
    sc : Scenario
        Its ``params``, ``branch`` and ``lock_scan``.
    rows : list of dict
        From :func:`~.transitions.transitions`.
    s : CriticalitySettings

    Returns
    -------
    list of (str, Criticality)
    """
    return [(r["label"], criticality(sc.params, sc.branch, sc.lock_scan, r["omega"], s))
            for r in rows if r["kind"] == "neimark-sacker" and r["k"] == 1]


def criticality_markdown(readings, omega_ref):
    """Returns the Markdown bullets of :func:`criticality_text`, one per point.

    Parameters
    ----------
    readings : list of (str, Criticality)
        From :func:`ns_criticality`.
    omega_ref : float

    Returns
    -------
    str
    """
    if not readings:
        return "No Neimark–Sacker point on the period-1 branch."
    return "\n".join(criticality_text(c, omega_ref, lab) for lab, c in readings)
