"""A diagram with exponents under the split step of chapter 7: every RK4 step split at
the times where the mesh or a bearing enters or leaves its dead zone (the integrator of
:func:`gearmodel.dynamics.monodromy` with the switching surfaces of
:func:`gearmodel.orbits.switching_surfaces`, as
:func:`gearmodel.paper.verification.split_step_convergence` uses it).

The state is advanced one mesh period at a time with its monodromy; the maximal exponent
is that of the tangent map (the product of the periods' monodromies applied to a unit
vector, renormalised each period) over the exponent's periods of the same trajectory,
where the sweeps use Benettin's companion: on the split integration the monodromy is the
exact derivative of the map, so the two estimate the same exponent. The variational
equations make a period several times dearer than the sweeps' lanes, so the diagram is
computed in blocks of :data:`BLOCK` frequencies (:func:`block`), which the study spreads
over its workers, each cached as it finishes.
"""

import numpy as np

import hashlib
import inspect

from ...api import Bifurcation, LyapunovCurve
from ...model.params import PAPER_X0
from ...services import store

#: frequencies per cached block
BLOCK = 8


def split_point(p, omega, s, h, x0=None):
    """Returns ``(points, lam, status)`` of one frequency under the split step.

    Parameters
    ----------
    p : GearParams
        An unperturbed model.
    omega : float
        Dimensionless mesh frequency w_h*, > 0.
    s : gearmodel.paper.cases.Settings
        The transients, section points and exponent periods.
    h : float
        Largest step, > 0 (ceil(T / h) steps per mesh period, as the sweeps take).
    x0 : sequence of 10 floats, optional
        Initial state (default the paper's).

    Returns
    -------
    points : numpy.ndarray, shape (s.n_points, 10)
        The states after ``s.n_transient + k`` mesh periods (NaN if diverged).
    lam : float
        Maximal exponent per unit dimensionless time (NaN if diverged).
    status : str
        "ok", or "diverged".
    """
    from ... import orbits
    from ...dynamics.floquet import flow, switching_surfaces
    from ...model.gear import gear_jac, gear_rhs
    if p.perturbed:
        raise ValueError("p must be unperturbed for the split step")
    if not omega > 0 or not h > 0:
        raise ValueError(f"omega and h must be > 0, got {omega!r}, {h!r}")
    T = 2.0 * np.pi / omega
    n = int(np.ceil(T / h))
    pk = p.pack(omega)
    sw = switching_surfaces(orbits.switching_surfaces(), 10)
    x = np.array(PAPER_X0 if x0 is None else x0, dtype=np.float64)
    v = np.full(10, 1.0 / np.sqrt(10.0))
    lo, hi = s.lyap_transient, s.lyap_transient + s.lyap_periods
    total = max(s.n_transient + s.n_points, hi)
    pts = np.full((s.n_points, 10), np.nan)
    growth = 0.0
    for j in range(total):
        x, M, st = flow(gear_rhs, gear_jac, x, pk, j * T, T / n, n, p.bound, sw)
        if st != 0 or not np.all(np.isfinite(x)):
            return np.full((s.n_points, 10), np.nan), float("nan"), "diverged"
        k = j + 1 - s.n_transient
        if 0 <= k < s.n_points:
            pts[k] = x
        if lo <= j < hi:
            v = M @ v
            nv = float(np.linalg.norm(v))
            growth += np.log(nv)
            v /= nv
    return pts, growth / (s.lyap_periods * T), "ok"


#: the hash of :func:`split_point`'s source, in the key of a cached block (this module is
#: not one of the store's computational files)
_SOURCE = hashlib.sha256(inspect.getsource(split_point).encode()).hexdigest()[:16]


def _key(s, h, x0):
    return dict(n_transient=s.n_transient, n_points=s.n_points,
                lyap_transient=s.lyap_transient, lyap_periods=s.lyap_periods, h_max=float(h),
                x0=None if x0 is None else [float(a) for a in x0], scheme="split",
                source=_SOURCE)


def stored(p, omegas, s, h, x0=None):
    """Returns whether the block :func:`block` of these arguments is in the cache.

    Parameters
    ----------
    p, omegas, s, h, x0
        As for :func:`block`.

    Returns
    -------
    bool
    """
    return store.lookup("stability_split", p, omegas, _key(s, h, x0)) is not None


def block(p, omegas, s, h, x0=None):
    """Returns ``(points, lam, status)`` of :func:`split_point` at every frequency of
    ``omegas``, from the cache when stored (else computed and stored).

    Parameters
    ----------
    p : GearParams
        An unperturbed model.
    omegas : array_like
        Frequencies w_h*, > 0.
    s : gearmodel.paper.cases.Settings
        The transients, section points and exponent periods.
    h : float
        Largest step, > 0.
    x0 : sequence of 10 floats, optional
        Initial state (default the paper's).

    Returns
    -------
    points : numpy.ndarray, shape (n, s.n_points, 10)
    lam : numpy.ndarray, shape (n,)
    status : list of str
    """
    key = _key(s, h, x0)
    hit = store.lookup("stability_split", p, omegas, key)
    if hit is not None:
        return hit["points"], hit["lam"], [str(a) for a in hit["status"]]
    res = [split_point(p, float(w), s, h, x0) for w in omegas]
    pts = np.array([r[0] for r in res])
    lam = np.array([r[1] for r in res])
    status = [r[2] for r in res]
    store.store("stability_split", p, omegas, key,
                dict(points=pts, lam=lam, status=np.array(status)))
    return pts, lam, status


def split_diagram(p, s, h, x0=None):
    """Returns ``(Bifurcation, LyapunovCurve)`` of ``p`` on the grid of ``s`` under the
    split step (each block of :data:`BLOCK` frequencies cached).

    Parameters
    ----------
    p : GearParams
        An unperturbed model.
    s : gearmodel.paper.cases.Settings
        Grid, transients, section points and exponent periods.
    h : float
        Largest step, > 0.
    x0 : sequence of 10 floats, optional
        Initial state (default the paper's).

    Returns
    -------
    gearmodel.api.Bifurcation
    gearmodel.api.LyapunovCurve
    """
    om = s.omegas
    parts = [block(p, om[i:i + BLOCK], s, h, x0) for i in range(0, om.size, BLOCK)]
    pts = np.concatenate([a[0] for a in parts])
    lam = np.concatenate([a[1] for a in parts])
    status = [st for a in parts for st in a[2]]
    hs = np.array([2 * np.pi / w / np.ceil(2 * np.pi / w / h) for w in om])
    sets = dict(n_transient=s.n_transient, n_points=s.n_points, h_max=float(h),
                seed_entropy=None, engine="split")
    bif = Bifurcation(om, pts, status, hs, p.to_dict(), sets)
    curve = LyapunovCurve(om, lam, list(status), p.to_dict(),
                          dict(n_transient=s.lyap_transient, n_periods=s.lyap_periods,
                               h_max=float(h), renorm_periods=1, seed_entropy=None,
                               engine="split"))
    return bif, curve
