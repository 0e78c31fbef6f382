"""Chapter 6's texts: the sentences it opens with, computed from its diagrams, the header of
its divergence table, and three quantities the model page and chapter 6 quote, each
computed from the model with the sentence that states it: the decay rate of the slowest
mode, the share of the mesh terms that a friction coefficient takes away, and the
eccentric forcing's imprint at the mesh-period section."""

import numpy as np

#: the columns of the divergence table ("|" escaped: the cells are those of a pipe table)
DIVERGENCE_HEADER = ("case", "frequencies", "diverged", "largest \\|x_i\\| at the section")


def opening(exact_regime, n_near, shares, short_transient, rows):
    """Returns the sentences chapter 6 opens with: what nearest-step sampling and a short
    transient do to the baseline diagram, and which diagrams diverge.

    Parameters
    ----------
    exact_regime : object
        The regime of the demonstration orbit sampled exactly (written with ``str``).
    n_near : int
        Its number of distinct section points under nearest-step sampling.
    shares : sequence of float
        The period-1 share of the baseline diagram with exact sampling, with nearest-step
        sampling and with the short transient, each in [0, 1].
    short_transient : int
        The short transient, in mesh periods.
    rows : sequence of (str, int, int, str)
        The divergence table (case, frequencies, diverged, largest state).

    Returns
    -------
    str
        Three sentences.
    """
    exact, near, short = (100 * s for s in shares)
    diverged = [f"{case} diverges at {n} of its {total} frequencies"
                for case, total, n, _ in rows if n]
    third = (f"None of the {len(rows)} diagrams diverges at any frequency." if not diverged
             else f"Of the {len(rows)} diagrams only " + "; ".join(diverged) + ".")
    return (f"Sampling at the nearest step of a fixed $h = 0.05$ turns one {exact_regime} "
            f"orbit into {n_near} distinct section points, and the baseline diagram's "
            f"period-1 share from {exact:.0f}% of the grid into {near:.0f}%. "
            f"A transient of {short_transient} mesh periods leaves period-1 at {short:.0f}% "
            f"of the grid. " + third)


def period1_shares(diagrams):
    """Returns the share of each diagram's grid on a period-1 orbit.

    Parameters
    ----------
    diagrams : sequence of gearmodel.paper.study.Diagram
        Each with ``regimes`` (labelled regimes, at least one).

    Returns
    -------
    list of float
        In [0, 1], in the order of ``diagrams``.
    """
    return [sum(r.label == "period-1" for r in d.regimes) / len(d.regimes) for d in diagrams]


def slowest_decay(d):
    """Returns (rate, lo, hi, n): the median, the smallest and the largest decay rate of
    the slowest mode, minus the maximal exponent, over the n period-1 frequencies of a
    diagram (NaN and 0 without any).

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
        With ``curve`` (the maximal exponents) and ``regimes`` on the same grid.

    Returns
    -------
    (float, float, float, int)
    """
    lam = np.array([x for x, r in zip(d.curve.lam, d.regimes) if r.label == "period-1"])
    lam = lam[np.isfinite(lam)]
    if lam.size == 0:
        return float("nan"), float("nan"), float("nan"), 0
    rate = -lam
    return float(np.median(rate)), float(rate.min()), float(rate.max()), int(lam.size)


def decay_text(d, omega=1.0):
    """Returns chapter 6's sentence on how slowly a transient decays
    (:func:`slowest_decay`).

    Parameters
    ----------
    d : gearmodel.paper.study.Diagram
        As for :func:`slowest_decay`; its ``case`` names it in the sentence.
    omega : float
        The frequency w_h* at which the decay is given in mesh periods (default 1).

    Returns
    -------
    str
    """
    rate, lo, hi, n = slowest_decay(d)
    if n == 0:
        return "The diagram has no period-1 frequency to measure the decay of a transient on."
    periods = 1.0 / (rate * 2.0 * np.pi / omega) if rate > 0 else float("inf")
    return (f"The slowest mode of the model decays at {rate:.4f} per unit time (the median, "
            f"over the {n} period-1 frequencies of the {d.case} diagram, of minus the "
            f"maximal exponent; from {lo:.4f} to {hi:.4f}), i.e. by a factor $e$ in about "
            f"{periods:.0f} mesh periods at $\\omega_h^* = {omega:g}$.")


def friction_share(p):
    """Returns (stiffness, damping): the fractions of the mesh stiffness and of the mesh
    damping in the x10 equation that the friction force takes away over the approach
    (mu = +mu0), read off the model's Jacobian (:func:`gearmodel.model.gear.gear_jac`) as
    ``1 - J[9, b] / J0[9, b]``, b = 8 (stiffness) and 9 (damping), J0 without friction.

    Parameters
    ----------
    p : GearParams
        With a friction law (``friction`` "coulomb" or "smoothed") and its ``mu0``; the
        Jacobian is taken at t = 0, the start of the approach, in contact (x9 = 2), at
        w_h* = 1 (the shares do not depend on the frequency).

    Returns
    -------
    (float, float)
        Negative values would mean that friction adds to the mesh term.
    """
    from ..model.gear import gear_jac
    if p.friction == "none":
        raise ValueError("p.friction must be 'coulomb' or 'smoothed', got 'none'")
    x = np.zeros(10)
    x[8] = 2.0
    J, J0 = np.empty((10, 10)), np.empty((10, 10))
    gear_jac(0.0, x, p.pack(1.0), J)
    gear_jac(0.0, x, p.replace(friction="none").pack(1.0), J0)
    return 1.0 - J[9, 8] / J0[9, 8], 1.0 - J[9, 9] / J0[9, 9]


def friction_share_text(p):
    """Returns chapter 6's clause on what the friction takes from the mesh terms
    (:func:`friction_share`).

    Parameters
    ----------
    p : GearParams
        As for :func:`friction_share`.

    Returns
    -------
    str
    """
    stiffness, damping = friction_share(p)
    if stiffness <= 0 and damping <= 0:
        return "nothing of the mesh stiffness or of the mesh damping"
    return f"{stiffness:.0%} of the mesh stiffness and {damping:.0%} of the mesh damping"


def eccentric_imprint(p, omegas, n_transient, n_points=60, quiet=1e-9):
    """Returns (omegas, imprint): at every frequency where the model without its eccentric
    terms (``rho_p = rho_g = 0``, so that the forcing repeats every mesh period) settles on
    a period-1 orbit of the mesh-period map, the imprint of the eccentric terms on
    (x9, x10) at the section: the larger peak-to-peak spread of the two over ``n_points``
    section samples of the full model.

    Parameters
    ----------
    p : GearParams
        The model (its eccentricities are those of the imprint).
    omegas : array_like of float
        Frequencies w_h* looked at, each > 0.
    n_transient : int
        Mesh periods skipped before the samples, >= 0.
    n_points : int
        Section samples, >= 30 (the eccentric period is 30 mesh periods).
    quiet : float
        The spread below which the model without eccentric terms counts as period-1.

    Returns
    -------
    omegas : numpy.ndarray
        The frequencies where the model without the eccentric terms is period-1.
    imprint : numpy.ndarray
        The full model's spread at each of them (NaN where it diverges).
    """
    from ..api import poincare
    if n_points < 30:
        raise ValueError(f"n_points must be >= 30 (one eccentric period), got {n_points}")
    p0 = p.replace(rho_p=0.0, rho_g=0.0)
    kept, imprint = [], []
    for w in np.asarray(omegas, dtype=float):
        bare = poincare(p0, w, n_transient, n_points)[:, 8:10]
        if not np.ptp(bare, axis=0).max() <= quiet:
            continue
        full = poincare(p, w, n_transient, n_points)[:, 8:10]
        kept.append(w)
        imprint.append(np.ptp(full, axis=0).max())
    return np.array(kept), np.array(imprint)


def imprint_text(omegas, imprint, atol, omega_ref, looked=None):
    """Returns the model page's clause on the eccentric imprint at the section: its
    largest value over the frequencies checked, set against the classifier's absolute
    tolerance (below it, the sweeps see such an orbit as period-1), and how many of the
    frequencies looked at it leaves out (those where the model without the eccentric
    terms is not period-1).

    Parameters
    ----------
    omegas, imprint : array_like
        From :func:`eccentric_imprint`.
    atol : float
        The classifier's absolute tolerance (``gearmodel.api.CLASSIFY["atol"]``).
    omega_ref : float
        The book's axis scale (the frequencies are quoted on the paper's axis).
    looked : int, optional
        How many frequencies :func:`eccentric_imprint` was given (default: those
        checked, so that none is said to be left out).

    Returns
    -------
    str
    """
    omegas, imprint = np.asarray(omegas), np.asarray(imprint)
    looked = omegas.size if looked is None else int(looked)
    if looked < omegas.size:
        raise ValueError(f"looked must be >= the {omegas.size} frequencies checked, "
                         f"got {looked}")
    if omegas.size == 0:
        return (f"none of the {looked} frequencies looked at has a period-1 orbit without "
                "the eccentric terms, so their imprint at the section is not measured")
    left = looked - omegas.size
    span = (f"at the {omegas.size} frequencies checked where the model without them is "
            f"period-1 (w = {omegas.min() * omega_ref:.0f} to {omegas.max() * omega_ref:.0f}"
            + (f"; {left} of the {looked} looked at are left out, as not period-1 without "
               "them" if left else "") + ")")
    worst = np.nanmax(imprint) if np.isfinite(imprint).any() else float("nan")
    if worst <= atol:
        return (f"the eccentric period $zT$ leaves an imprint of at most {worst:.1e} on "
                f"$(x_9, x_{{10}})$ at the section {span}, below the classifier's absolute "
                f"tolerance {atol:g}, so the sweeps see such orbits as period-1")
    over = int(np.sum(imprint > atol))
    return (f"the eccentric period $zT$ leaves an imprint of up to {worst:.1e} on "
            f"$(x_9, x_{{10}})$ at the section {span}, above the classifier's absolute "
            f"tolerance {atol:g} at {over} of them, where the sweeps see more than one point")
