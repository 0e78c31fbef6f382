"""The captions of chapters 0-4's figures, computed from each run's parameters and
results, and the figures glued with them for the book's numbered figures."""

from dataclasses import dataclass

import numpy as np

from .. import api
from . import study


def paper_caption(number, text):
    """Returns the caption of the book's reproduction of the paper's figure ``number``:
    "The paper's figure N: text" (the book numbers its own figures).

    Parameters
    ----------
    number : int or str
        The paper's figure number.
    text : str
        The caption proper.

    Returns
    -------
    str
    """
    return f"The paper's figure {number}: {text}"


def regime_words(regime, status):
    """Returns how a caption states a run's regime: the regime, or "the run diverged"
    when the trajectory's status is not "ok".

    Parameters
    ----------
    regime : gearmodel.dynamics.Regime or str
    status : str
        The trajectory's status ("ok" or why it diverged).

    Returns
    -------
    str
    """
    return str(regime) if status == "ok" else "the run diverged"


def glue_portraits(portraits, title, caption, **fields):
    """Returns the labels "fig-paper-N" of a series of phase portraits after drawing each
    (:func:`gearmodel.viz.plotting.phase_and_poincare`) and gluing it with its caption
    (:func:`gearmodel.viz.glue.figure`, the caption :func:`paper_caption`).

    Parameters
    ----------
    portraits : iterable of gearmodel.paper.figures.Portrait
    title, caption : str
        Format strings of each figure's title and caption, filled with ``number``, ``w``,
        ``w_h``, ``regime`` (:func:`regime_words` of the section's regime) and ``fields``.
    **fields
        Further values the format strings name (e.g. ``k_w=0.248``).

    Returns
    -------
    list of str
    """
    from ..viz import glue, plotting
    names = []
    for pt in portraits:
        values = dict(fields, number=pt.number, w=pt.w, w_h=pt.w_h,
                      regime=regime_words(api.regime(pt.section), pt.trajectory.status))
        fig = plotting.phase_and_poincare(pt.trajectory, pt.section, title.format(**values),
                                          reference=pt.reference)
        names.append(f"fig-paper-{pt.number}")
        glue.figure(names[-1], fig, paper_caption(pt.number, caption.format(**values)))
    return names


def baseline_caption(k_w, note, p, s):
    """Returns the caption of the baseline chapter's reproduction of the paper's figure 6.

    Parameters
    ----------
    k_w : float
        The run's temperature term.
    note : str
        What the run changed from the paper's values (``Run.paper_note``, "" for none).
    p : GearParams
        The parameters run.
    s : gearmodel.paper.cases.Settings
        The sweep settings.

    Returns
    -------
    str
        :func:`paper_caption` of the panels' description and
        :func:`gearmodel.paper.study.readings`.
    """
    return paper_caption(6, "(a) Stroboscopic samples of $x_{10}$ at $t = kT$ (mesh period "
                         "$T = 2\\pi/\\omega_h^*$), every frequency started from the paper's "
                         "initial state; (b) maximal Lyapunov exponent (Benettin "
                         "{cite}`benettin1980`); bottom: regime by frequency. No "
                         f"perturbation, k_w = {k_w:g}{note}. Readings: "
                         + study.readings(p, s))


def diagram_caption(number, what, p, s, h_max=None):
    """Returns the caption of the book's reproduction of the paper's bifurcation figure
    ``number``: "Bifurcation diagram of x10 (a) and maximal exponent (b) with <what>",
    then the readings of the run.

    Parameters
    ----------
    number : int
        The paper's figure number.
    what : str
        What the diagram is computed with, e.g. "Coulomb friction".
    p : GearParams
        The parameters run.
    s : gearmodel.paper.cases.Settings
        The sweep settings.
    h_max : float, optional
        The step bound to state (as for :func:`gearmodel.paper.study.readings`).

    Returns
    -------
    str
    """
    return paper_caption(number, "Bifurcation diagram of $x_{10}$ (a) and maximal exponent "
                         f"(b) with {what}. Readings: " + study.readings(p, s, h_max))


def glue_diagram(name, d, omega_ref, title, caption, strip=True):
    """Returns None; draws a diagram's two-panel figure
    (:func:`gearmodel.viz.plotting.diagram_figure`, chaos above
    :data:`gearmodel.paper.study.CHAOS_THRESHOLD`) and glues it under ``name`` with
    ``caption`` (:func:`gearmodel.viz.glue.figure`).

    Parameters
    ----------
    name : str
        The figure's glue key and label, e.g. "fig-paper-22".
    d : gearmodel.paper.study.Diagram
    omega_ref : float
        The scale of the paper's axis.
    title : str
        The figure's title.
    caption : str
        Its caption (MyST Markdown).
    strip : bool
        Draw the regime strip.

    Returns
    -------
    None
    """
    from ..viz import glue, plotting
    glue.figure(name, plotting.diagram_figure(d, omega_ref, title, study.CHAOS_THRESHOLD,
                                              strip=strip), caption)


def passage_caption(number, law, p, s, case):
    """Returns the caption of the paper's figure ``number`` of a friction law with a
    passage time: "<law> with passage time t = ...", then the readings of the run with the
    case's step bound (:func:`gearmodel.paper.study.step`).

    Parameters
    ----------
    number : int
        The paper's figure number.
    law : str
        E.g. "Coulomb friction".
    p : GearParams
        The parameters run (their ``t_pass``).
    s : gearmodel.paper.cases.Settings
    case : str
        The study case, for its step bound.

    Returns
    -------
    str
    """
    return paper_caption(number, f"{law} with passage time t = {p.t_pass:g}. Readings: "
                         + study.readings(p, s, study.step(case, s, p)))


#: the paper's frequency of figures 21 and 31
FRICTION_W = 200.0


@dataclass(frozen=True)
class FrictionShape:
    """The friction coefficient over one mesh period at the paper's w = 200: ``share``
    of the period with mu > 0, ``lo`` and ``hi`` its extremes in units of mu0."""
    share: float
    lo: float
    hi: float


def friction_shape(p, omega_ref, n=50000):
    """Returns the :class:`FrictionShape` of the friction law of ``p``.

    Parameters
    ----------
    p : GearParams
        With friction "coulomb" or "smoothed" and ``mu0 > 0``.
    omega_ref : float
        The paper's axis per unit w_h* (> 0).
    n : int
        Samples over the mesh period.

    Returns
    -------
    FrictionShape
    """
    if not p.mu0 > 0:
        raise ValueError(f"p.mu0 must be > 0; got {p.mu0}")
    if not omega_ref > 0:
        raise ValueError(f"omega_ref must be > 0; got {omega_ref}")
    w = FRICTION_W / omega_ref
    mu = api.friction_trace(p, w, np.linspace(0.0, 2 * np.pi / w, n, endpoint=False))
    return FrictionShape(float(np.mean(mu > 0)), float(mu.min() / p.mu0),
                         float(mu.max() / p.mu0))


def friction_law_caption(number, p, note, omega_ref=None):
    """Returns the caption of the paper's figure of the friction coefficient in time
    (figure 21, Coulomb, or 31, smoothed) for the law of ``p``.

    Parameters
    ----------
    number : int
        The paper's figure number.
    p : GearParams
        The parameters run (``friction`` "coulomb" or "smoothed", ``mu0``).
    note : str
        What the run changed from the paper's values (``Run.paper_note``, "" for none).
    omega_ref : None or float
        The paper's axis: with it the caption gives the law's share of the base pitch with
        mu > 0 and its extremes (:func:`friction_shape`).

    Returns
    -------
    str
    """
    sh = friction_shape(p, omega_ref) if omega_ref is not None else None
    if p.friction == "coulomb":
        text = (f"Coulomb friction coefficient (eq. 6), mu0 = {p.mu0:g}{note}, at "
                f"w = {FRICTION_W:g}: positive over the approach"
                + (f" ({100 * sh.share:.1f} % of the base pitch)" if sh else "")
                + ", negative after the pitch point.")
    else:
        text = (f"Smoothed Coulomb friction coefficient (eq. 7), mu0 = {p.mu0:g}, "
                f"R_p = {p.R_p:g}, sigma = {p.sigma_c:g}, at w = {FRICTION_W:g}{note}"
                + (f", between {sh.lo:.2f} mu0 and {sh.hi:.2f} mu0" if sh else "")
                + "; larger kappa tends to the Coulomb law.")
    return paper_caption(number, text)


def friction_shape_text(sh, square=0.9):
    """Returns the sentence on how far the smoothed law is from the Coulomb square wave.

    Parameters
    ----------
    sh : FrictionShape
    square : float
        The least max |mu| / mu0 that reads as close to the square wave.

    Returns
    -------
    str
    """
    far = max(abs(sh.lo), abs(sh.hi)) < square
    return (("the law is far smoother than a square wave: " if far else
             "the law is close to the Coulomb square wave: ")
            + f"over a base pitch the friction runs between {sh.lo:.2f} $\\mu_0$ and "
            f"{sh.hi:.2f} $\\mu_0$ (the Coulomb law: $\\pm\\mu_0$), positive over "
            f"{100 * sh.share:.1f}% of it.")
