"""The attractor census of chapter 10 (:func:`census`): at each frequency of a coarse
grid over the coexistence region, every attractor reached from a seeded set of initial
states in the basin box, with its basin share (:func:`census_rows`); periodic
attractors are named by period and position, aperiodic ones by the sign of their
largest Lyapunov exponent (:func:`exponents`). Every run is served from the results
cache (:func:`gearmodel.services.cache.basins`,
:func:`~gearmodel.services.cache.lyapunov_curve`)."""

from dataclasses import dataclass

import numpy as np
from scipy.stats import qmc

from ...services import cache
from .transitions import last_pass

#: the largest exponent read as zero (quasi-periodic) rather than chaotic
EXPONENT_TOL = 2e-3


@dataclass(frozen=True)
class CensusSettings:
    """The census: ``omegas`` (w_h*), a scrambled Halton set of ``n_side`` values per
    coordinate (seed ``seed``) over the box ``delta`` x ``velocity``, whose product gives
    n_side**2 initial states, ``n_transient`` mesh periods before the attractor is read,
    and ``lyap_periods`` mesh periods of the exponent of each aperiodic attractor."""
    omegas: tuple = tuple(np.round(np.linspace(1.50, 1.85, 15), 4))
    n_side: int = 10
    seed: int = 27
    n_transient: int = 2000
    lyap_periods: int = 2000
    delta: tuple = (0.5, 1.6)
    velocity: tuple = (-0.6, 0.6)

    def __post_init__(self):
        if not (isinstance(self.n_side, int) and self.n_side >= 10):
            raise ValueError(f"n_side must be an int >= 10 (>= 100 states), got "
                             f"{self.n_side!r}")
        if not self.omegas or min(self.omegas) <= 0:
            raise ValueError(f"omegas must be non-empty and > 0, got {self.omegas!r}")
        for name in ("delta", "velocity"):
            lo, hi = getattr(self, name)
            if not lo < hi:
                raise ValueError(f"{name} must be (lo, hi) with lo < hi, got {(lo, hi)!r}")


def states(s):
    """Returns ``(u, v)``: the sorted scrambled-Halton values of delta and delta' of the
    census (their product is the set of initial states).

    Parameters
    ----------
    s : CensusSettings

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
    """
    pts = qmc.Halton(d=2, scramble=True, seed=s.seed).random(s.n_side)
    box = qmc.scale(pts, [s.delta[0], s.velocity[0]], [s.delta[1], s.velocity[1]])
    return np.sort(box[:, 0]), np.sort(box[:, 1])


def census(p, branch, s=CensusSettings()):
    """Returns one :class:`gearmodel.orbits.Basins` per frequency of ``s.omegas``: the
    attractor reached from each census state (the components other than delta and
    delta' those of the period-1 orbit's last pass through the frequency).

    Parameters
    ----------
    p : GearParams
    branch : OrbitBranch
        The period-1 branch (:attr:`~.compute.Scenario.branch`).
    s : CensusSettings

    Returns
    -------
    tuple of Basins
    """
    grid = states(s)
    out = []
    for w in s.omegas:
        x0 = last_pass(branch, w)
        out.append(cache.basins(p, float(w), grid, x0=x0, n_transient=s.n_transient))
    return tuple(out)


def exponents(p, basins_list, s=CensusSettings()):
    """Returns, per basins of :func:`census`, a dict attractor label -> its largest
    Lyapunov exponent (aperiodic attractors only: period 0), started from the
    attractor's point.

    Parameters
    ----------
    p : GearParams
    basins_list : sequence of Basins
    s : CensusSettings

    Returns
    -------
    list of dict
    """
    out = []
    for b in basins_list:
        lam = {}
        for a in b.attractors:
            if a["period"] == 0:
                c = cache.lyapunov_curve(p, np.array([b.omega]), n_transient=0,
                                         n_periods=s.lyap_periods, x0=a["point"])
                lam[a["label"]] = float(np.asarray(c.lam)[0])
        out.append(lam)
    return out


def census_with_exponents(p, branch, s=CensusSettings()):
    """Returns ``(basins, exponents)``: :func:`census` and its :func:`exponents`.

    Parameters
    ----------
    p : GearParams
    branch : OrbitBranch
        The period-1 branch.
    s : CensusSettings

    Returns
    -------
    (tuple of Basins, list of dict)
    """
    b = census(p, branch, s)
    return b, exponents(p, b, s)


#: the caption of the census figure
CENSUS_CAPTION = ("The attractor census: at each frequency, the basin share of each "
                  "attractor type (the fraction of the seeded initial states that reach "
                  "it; periodic ones by period, aperiodic ones by the sign of their "
                  "largest Lyapunov exponent; black: diverged), labels as in "
                  "{numref}`tab-scenario-census`.")


def kind(period, exponent=None, tol=EXPONENT_TOL):
    """Returns the name of an attractor's type: "period-q", "quasi-periodic" (aperiodic,
    exponent within ``tol`` of 0), "chaotic" (exponent > ``tol``) or "aperiodic" (no
    exponent).

    Parameters
    ----------
    period : int
        0 when aperiodic.
    exponent : None or float
    tol : float >= 0

    Returns
    -------
    str
    """
    if period > 0:
        return f"period-{period}"
    if exponent is None or not np.isfinite(exponent):
        return "aperiodic"
    return "chaotic" if exponent > tol else "quasi-periodic"


def census_rows(basins_list, lams, omega_ref):
    """Returns one dict per attractor found at each frequency: ``omega`` (paper axis),
    ``kind``, ``delta`` (the centroid's delta), ``share`` (its fraction of the states),
    ``exponent`` (None when periodic) and ``n`` (the states); with a row of kind
    "diverged" where some states diverge.

    Parameters
    ----------
    basins_list : sequence of Basins
    lams : sequence of dict
        From :func:`exponents`.
    omega_ref : float

    Returns
    -------
    list of dict
    """
    rows = []
    for b, lam in zip(basins_list, lams):
        n = b.labels.size
        for a in sorted(b.attractors, key=lambda a: (a["period"], a["centroid"][8])):
            e = lam.get(a["label"])
            rows.append(dict(omega=b.omega * omega_ref, kind=kind(a["period"], e),
                             delta=float(a["centroid"][8]), share=a["count"] / n,
                             exponent=e, n=n))
        lost = int(np.sum(b.labels < 0))
        if lost:
            rows.append(dict(omega=b.omega * omega_ref, kind="diverged", delta=np.nan,
                             share=lost / n, exponent=None, n=n))
    return rows


def _order(k):
    """Sort key of an attractor type: periodic by period, the aperiodic ones, diverged."""
    if k.startswith("period-"):
        return (0, int(k.split("-")[1]), k)
    return (2, 0, k) if k == "diverged" else (1, 0, k)


def census_table(rows):
    """Returns the cells and header of the census table: per frequency and attractor,
    its type, position (delta), basin share and exponent.

    Parameters
    ----------
    rows : list of dict
        From :func:`census_rows`.

    Returns
    -------
    cells : list of tuple
    header : tuple of str
    """
    return ([(f"{r['omega']:.1f}", r["kind"],
              "—" if not np.isfinite(r["delta"]) else f"{r['delta']:.3f}",
              f"{100 * r['share']:.0f}%",
              "—" if r["exponent"] is None else f"{r['exponent']:.4f}") for r in rows],
            ("omega", "attractor", "delta (centroid)", "basin share", "largest exponent"))


def census_text(rows):
    """Returns the census's sentences: how many frequencies and states, every attractor
    type found (with the frequencies where it is found), and the most attractors that
    coexist at one frequency.

    Parameters
    ----------
    rows : list of dict
        From :func:`census_rows`.

    Returns
    -------
    str
    """
    if not rows:
        return "The census has no frequency."
    ws = sorted({r["omega"] for r in rows})
    per_w = {w: [r for r in rows if r["omega"] == w and r["kind"] != "diverged"] for w in ws}
    most = max(ws, key=lambda w: len(per_w[w]))
    kinds = {}
    for r in rows:
        kinds.setdefault(r["kind"], []).append(r["omega"])
    out = [f"At {len(ws)} frequencies from {ws[0]:.1f} to {ws[-1]:.1f}, {rows[0]['n']} "
           f"initial states each, the census finds {len(kinds)} attractor "
           f"type{'s' if len(kinds) != 1 else ''}: " + "; ".join(
               f"{k} (at " + ", ".join(f"{w:.1f}" for w in sorted(set(v))) + ")"
               for k, v in sorted(kinds.items(), key=lambda kv: _order(kv[0]))) + "."]
    out.append(f"The most attractors coexisting at one frequency: {len(per_w[most])}, at "
               f"{most:.1f} (" + ", ".join(f"{r['kind']} {100 * r['share']:.0f}%"
                                          for r in per_w[most]) + ").")
    return " ".join(out)


def census_shares(rows):
    """Returns ``(omegas, kinds, shares)`` for the census figure: the frequencies, the
    attractor types found (periodic by period, then the aperiodic ones, "diverged"
    last) and the share of each type at each frequency (summed over the attractors of
    that type).

    Parameters
    ----------
    rows : list of dict
        From :func:`census_rows`.

    Returns
    -------
    (list of float, list of str, numpy.ndarray)
    """
    ws = sorted({r["omega"] for r in rows})
    kinds = sorted({r["kind"] for r in rows}, key=_order)
    shares = np.zeros((len(kinds), len(ws)))
    for r in rows:
        shares[kinds.index(r["kind"]), ws.index(r["omega"])] += r["share"]
    return ws, kinds, shares
