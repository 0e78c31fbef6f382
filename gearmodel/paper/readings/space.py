"""The readings' parameter space and its sampling: a *reading* is one value of every
unknown of :data:`SPACE`, a continuous :class:`Range` or a discrete :class:`Choice`.

The unknowns are the parameters the paper does not give (the bearing stiffness ratio,
damping), those it gives ambiguously (the mean mesh stiffness, e_v*, F_gx*, mu0), the
discrete readings of its equations (the sign in (11), the eccentric factor, how k_w
enters) and the numerics it may have used (nearest-step sampling with h = 0.05, the
transient length, the initial state). :func:`design` draws readings with a scrambled Sobol
sequence (:class:`scipy.stats.qmc.Sobol`, seeded from a ``numpy.random.SeedSequence``);
the discrete readings are dimensions of the same sequence, mapped to their levels, so
every level gets its share of every continuous range. :func:`params` turns a reading into
the model's parameters.
"""

import math
from dataclasses import dataclass

import numpy as np

from ...dynamics import checks
from ...model.params import GearParams


@dataclass(frozen=True)
class Range:
    """A continuous unknown: drawn in [lo, hi] (log-uniformly when ``log``), its book
    default and why the range."""
    name: str
    lo: float
    hi: float
    log: bool
    default: float
    why: str
    integer: bool = False

    def value(self, u):
        """Returns the value at the unit coordinate ``u``.

        Parameters
        ----------
        u : float or numpy.ndarray
            In [0, 1).

        Returns
        -------
        float or numpy.ndarray
            ``lo + u (hi - lo)``, or ``lo (hi/lo)^u`` when :attr:`log`; rounded to an
            integer when :attr:`integer`.
        """
        v = self.lo * (self.hi / self.lo) ** u if self.log else self.lo + u * (self.hi - self.lo)
        return np.round(v) if self.integer else v


@dataclass(frozen=True)
class Choice:
    """A discrete reading: its levels, the share of the design each gets, its default
    and why."""
    name: str
    levels: tuple
    shares: tuple
    default: str
    why: str

    def value(self, u):
        """Returns the index of the level at the unit coordinate ``u``.

        Parameters
        ----------
        u : float or numpy.ndarray
            In [0, 1).

        Returns
        -------
        int or numpy.ndarray
            The level whose share of [0, 1) holds ``u``.
        """
        edges = np.cumsum(self.shares)[:-1]
        return np.searchsorted(edges, u, side="right")


#: the unknowns searched, in the order of the design's columns
SPACE = (
    Range("bearing", 0.5, 2.0, True, 1.1,
          "the four bearing stiffness ratios (one value): never given (note 4); the range "
          "of the regime maps over the bearing stiffness, the mesh's 1.1 in its middle"),
    Range("gamma_bearing", 0.005, 0.05, True, 0.01,
          "the four bearing damping ratios: 0.01 listed; gear damping ratios of 0.005-0.05 "
          "are usual, and the listed values may be 2 gamma or gamma"),
    Range("gamma_mesh", 0.005, 0.05, True, 0.01,
          "the three mesh damping ratios: gamma_pg = 0.01 is the only one listed (note 25)"),
    Range("eta_h", 0.9, 1.3, False, 1.1,
          "the mean mesh stiffness ratio: 1.1 read as the mean, 1.0 the alternative (note 3)"),
    Range("e_v", 0.02, 0.5, True, 0.05,
          "the transmission error e_v*: 0.05 listed, e_v/b_c = 0.5 from the listed e_v and "
          "b_c (note 10)"),
    Range("F_gx", -0.2, 0.2, False, 0.02,
          "the missing load F_gx*: any sign, up to the largest listed load 0.2 (note 9)"),
    Range("mu0", 0.05, 0.991, True, 0.05,
          "the friction coefficient: 0.05 a lubricated value, 0.991 the literal S_avg "
          "(note 13); used by the friction claims only"),
    Range("n_transient", 50, 2000, True, 2000,
          "transient mesh periods before the section: not stated (note 19); 50 is what a "
          "quick computation might use, 2000 the book's", integer=True),
    Choice("mesh_sign", ("corrected", "literal"), (0.5, 0.5), "corrected",
           "the sign of the mesh force in (11), the one printed sign that breaks Newton's "
           "law (note 2); the other signs (F_1-3, 28) agree with it and are as printed"),
    Choice("eccentric", ("z2", "literal"), (0.5, 0.5), "z2",
           "the eccentric factor of (11): (w/z)^2 as in (13)-(17), or w^2/z1 as printed "
           "(note 8)"),
    Choice("kw_mode", ("amplitude", "phase"), (0.5, 0.5), "amplitude",
           "k_w as an amplitude of the stiffness fluctuation (the text) or inside the "
           "cosine (the formula, note 7); used by the k_w claims only"),
    Choice("x0", ("paper", "rest"), (0.5, 0.5), "paper",
           "the initial state: the paper's (x_odd = 0, x_even = -0.1) or rest at the "
           "centre of every clearance (note 22)"),
    Choice("sampling", ("exact", "nearest"), (0.9375, 0.0625), "exact",
           "the section: exactly at kT, or the nearest step of a fixed h = 0.05 (the "
           "paper's literal scheme, note 18); 1 reading in 16, a share set when it ran on "
           "the direct path, five times slower (it now runs on lanes too)"),
)

NAMES = tuple(d.name for d in SPACE)


def defaults():
    """Returns the book's default reading as a dict over :data:`NAMES`.

    Returns
    -------
    dict
        Floats for the ranges, level names for the choices.
    """
    return {d.name: d.default for d in SPACE}


def design(n, seed):
    """Returns ``n`` readings drawn with a scrambled Sobol sequence, the book's default
    reading first.

    Parameters
    ----------
    n : int
        Readings drawn, >= 1 (a power of two keeps the Sobol design balanced; the default
        reading is added in front, so the design has ``n + 1`` rows).
    seed : int
        Root of the scrambling, >= 0 (``numpy.random.SeedSequence(seed)``).

    Returns
    -------
    list of dict
        Row 0 the defaults (:func:`defaults`), then the drawn readings; floats for the
        ranges, level names for the choices.

    Raises
    ------
    ValueError
        If ``n < 1`` or ``seed < 0``.
    """
    from scipy.stats import qmc
    n = checks.integer("n", n, 1)
    seed = checks.integer("seed", seed, 0)
    rng = np.random.default_rng(np.random.SeedSequence(seed))
    sob = qmc.Sobol(d=len(SPACE), scramble=True, seed=rng)
    m = int(math.ceil(math.log2(n)))
    u = sob.random_base2(m)[:n]
    rows = [defaults()]
    for row in u:
        r = {}
        for d, x in zip(SPACE, row):
            v = d.value(float(x))
            r[d.name] = d.levels[int(v)] if isinstance(d, Choice) else float(v)
        rows.append(r)
    return rows


def params(reading):
    """Returns the baseline GearParams of a reading.

    Parameters
    ----------
    reading : dict
        Values over :data:`NAMES` (as :func:`design` returns; missing names take their
        default).

    Returns
    -------
    GearParams
        The paper's values with the reading's unknowns (the numerics ``n_transient`` and
        ``x0`` are not parameters: :func:`score` applies them).

    Raises
    ------
    ValueError
        If a name is unknown or a value outside its range.
    """
    r = _complete(reading)
    g_b, g_m = r["gamma_bearing"], r["gamma_mesh"]
    return GearParams.paper(
        bearing=r["bearing"], gamma_px=g_b, gamma_py=g_b, gamma_gx=g_b, gamma_gy=g_b,
        gamma_h1=g_m, gamma_h2=g_m, gamma_h3=g_m, eta_h=r["eta_h"], e_v=r["e_v"],
        F_gx=r["F_gx"], mu0=r["mu0"], mesh_sign=r["mesh_sign"], eccentric=r["eccentric"],
        kw_mode=r["kw_mode"], sampling=r["sampling"])


def _complete(reading):
    unknown = set(reading) - set(NAMES)
    if unknown:
        raise ValueError(f"unknown reading names {sorted(unknown)}; known: {', '.join(NAMES)}")
    r = dict(defaults(), **reading)
    for d in SPACE:
        if isinstance(d, Choice) and r[d.name] not in d.levels:
            raise ValueError(f"{d.name} must be one of {', '.join(d.levels)}; got "
                             f"{r[d.name]!r}")
        if isinstance(d, Range):
            r[d.name] = float(r[d.name])
            if not d.lo <= r[d.name] <= d.hi and r[d.name] != d.default:
                raise ValueError(f"{d.name} must be in [{d.lo:g}, {d.hi:g}], got "
                                 f"{r[d.name]!r}")
    return r
