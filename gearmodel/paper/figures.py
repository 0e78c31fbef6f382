"""The catalogue of the paper's result figures by number (4-48), each recomputed with the
book's parameters and settings: ``make(n, quick)`` returns the matplotlib figure and its
data, and the chapters' portrait series are computed here (:func:`portraits`).

This is what ``gearmodel figure N`` writes; the book's chapters draw the same figures
(with their sensitivity variants and prose) from the same cases of
:mod:`gearmodel.paper.study`. The drawing itself is :mod:`gearmodel.viz`'s.
"""

from dataclasses import dataclass

import numpy as np

from .. import api
from ..viz import figures as viz_figures
from ..viz import plotting
from . import study
from . import perturbation as ps

#: bifurcation diagram + exponent figures: number -> study case
DIAGRAMS = {6: "baseline", 13: "kw_0.248", 20: "kw_0.32", 22: "coulomb",
            30: "coulomb_t0.0795", 32: "smoothed", 39: "smoothed_t0.0759"}
#: phase portrait + Poincare map figures: first number -> (case, paper w of each figure)
PORTRAITS = {7: ("baseline", (110, 170, 200, 232, 243, 265)),
             14: ("kw_0.248", (110, 170, 192, 214, 234, 240)),
             23: ("coulomb", (110, 174, 192, 206, 220, 237, 273)),
             33: ("smoothed", (110, 174, 192, 210, 230, 273)),
             40: ("perturbed", tuple(int(w) for w in ps.SECTION_OMEGAS))}
#: the friction-law figures: number -> case
FRICTION = {21: "coulomb", 31: "smoothed"}
#: bifurcation diagrams under a raised load perturbation
NOISY = {47: "sigmaF_0.01", 48: "sigmaF_0.12"}
SPECTRA = {45: "perturbed", 46: "clean"}
SCHEMATICS = (4, 5)


def _portraits():
    out = {}
    for first, (case, ws) in PORTRAITS.items():
        for k, w in enumerate(ws):
            out[first + k] = (case, w)
    return out


def numbers():
    """Returns the sorted figure numbers that :func:`make` reproduces.

    Returns
    -------
    list of int
    """
    return sorted(set(DIAGRAMS) | set(_portraits()) | set(FRICTION) | set(NOISY)
                  | set(SPECTRA) | set(SCHEMATICS))


@dataclass(frozen=True)
class Portrait:
    """One figure of a chapter's portrait series: its number, the paper's w and w_h*, the
    phase trajectory, its Poincare section and a section to draw over it (or None)."""
    number: int
    w: float
    w_h: float
    trajectory: object
    section: np.ndarray
    reference: np.ndarray = None


def portraits(first, params, omega_ref, n_transient, seed=None, omegas=None,
              reference=None):
    """Returns the :class:`Portrait` of each figure of the series that starts at figure
    ``first``: 20 mesh periods of trajectory and 100 section points after the transient.

    Parameters
    ----------
    first : int
        A key of :data:`PORTRAITS` (7, 14, 23, 33, 40): the first figure's number.
    params : GearParams
        The parameters run.
    omega_ref : float
        The paper's axis per unit w_h*; each figure is at w_h* = w / omega_ref.
    n_transient : int
        Mesh periods discarded first.
    seed : int, optional
        Seed of the random perturbations (perturbed ``params``).
    omegas : sequence of float, optional
        The paper's w of the figures (default those of :data:`PORTRAITS`).
    reference : GearParams, optional
        Parameters whose section (unseeded) each portrait carries as its ``reference``.

    Returns
    -------
    list of Portrait
        Numbered ``first``, ``first + 1``, ...
    """
    ws = PORTRAITS[first][1] if omegas is None else omegas
    out = []
    for number, wp in enumerate(ws, first):
        tr, sec = api.portrait(params, wp / omega_ref, n_transient, 20, 100, seed=seed)
        ref = None if reference is None else api.portrait(reference, wp / omega_ref,
                                                          n_transient, 20, 100)[1]
        out.append(Portrait(number, wp, wp / omega_ref, tr, sec, ref))
    return out


def passage(t_pass, synchronous="synchronous with the mesh", prefix=""):
    """Returns how a caption states the friction's timing: ``synchronous`` when the
    reversal follows the mesh (``t_pass`` 0), else ``prefix`` + "passage time t = ...".

    Parameters
    ----------
    t_pass : float
        The passage time of :class:`GearParams` (0: synchronous with the mesh).
    synchronous : str
        The text for ``t_pass`` 0.
    prefix : str
        Put before the passage time (e.g. ", ").

    Returns
    -------
    str
    """
    return synchronous if t_pass == 0 else f"{prefix}passage time t = {t_pass:g}"


def kappa_curves(params, kappas):
    """Returns the curves of figure 31 for :func:`gearmodel.viz.figures.friction_figure`:
    the smoothed law of ``params`` at each steepness, then the Coulomb law it tends to
    (black, dotted).

    Parameters
    ----------
    params : GearParams
        With the smoothed friction law.
    kappas : sequence of float
        The steepnesses kappa, each a line labelled "kappa = ...".

    Returns
    -------
    list of (GearParams, str, dict)
    """
    return [(params.replace(kappa=k), f"kappa = {k:g}", {}) for k in kappas] + [
        (params.replace(friction="coulomb"), "Coulomb", dict(color="k", ls=":", lw=0.7))]


def make(number, quick=False):
    """Returns ``(figure, data)``: paper figure ``number`` recomputed at full (or
    ``quick``) resolution.

    Parameters
    ----------
    number : int
        One of :func:`numbers` (4-48; 1-3 are photographs).
    quick : bool
        The book's reduced resolution (:func:`gearmodel.paper.study.settings`).

    Returns
    -------
    figure : matplotlib.figure.Figure
    data : dict
        The plotted arrays (by kind: ``omega``, ``points``, ``lam``, ``status`` of a
        diagram; ``t``, ``mu`` of a friction law; ``f``, ``psd`` of a spectrum; ``t``,
        ``x``, ``section`` of a portrait) plus "meta", a JSON-able dict.

    Raises
    ------
    ValueError
        If ``number`` is not one of :func:`numbers`.
    """
    if number not in numbers():
        raise ValueError(f"figure must be one of {numbers()[0]}-{numbers()[-1]} "
                         f"(1-3 are photographs), got {number!r}")
    plotting.use()
    if number in SCHEMATICS:
        from ..viz import schematics
        fig = schematics.figure4() if number == 4 else schematics.figure5()
        return fig, dict(meta=dict(figure=number, kind="schematic"))
    S = study.settings(quick)
    ref = study.omega_ref(quick)
    if number in DIAGRAMS:
        case = DIAGRAMS[number]
        d = study.diagram(case, S, omega_ref=ref)
        fig = plotting.diagram_figure(d, ref, f"Figure {number}: {study.CASES[case].description}",
                                      study.CHAOS_THRESHOLD)
        return fig, dict(omega=d.bif.omega, points=d.bif.points, lam=d.curve.lam,
                         status=np.array(d.bif.status),
                         meta=dict(figure=number, case=case, omega_ref=ref,
                                   regimes=[str(r) for r in d.regimes]))
    if number in NOISY:
        case = NOISY[number]
        d = study.diagram(case, S, lyapunov=False, omega_ref=ref)
        fig = viz_figures.stacked_bifurcations(
            [d], [f"Figure {number}: {study.CASES[case].description}"], ref, height=3.4)
        return fig, dict(omega=d.bif.omega, points=d.bif.points,
                         status=np.array(d.bif.status),
                         meta=dict(figure=number, case=case, omega_ref=ref))
    if number in FRICTION:
        p = study.case_params(FRICTION[number])
        fig, t, (mu,) = viz_figures.friction_figure(
            [(p, None, {})], ref,
            title=f"Figure {number}: {p.friction} friction coefficient at w = 200")
        return fig, dict(t=t, mu=mu, meta=dict(figure=number, case=FRICTION[number],
                                              omega_ref=ref))
    if number in SPECTRA:
        sp = ps.spectra(quick, ref)
        name = SPECTRA[number]
        fig = plotting.spectrum_figure(
            sp, [name], [f"Figure {number}: x10 at w = 175, "
                         f"{'with' if name == 'perturbed' else 'without'} perturbation"])
        return fig, dict(f=sp[f"f_{name}"], psd=sp[f"psd_{name}"],
                         meta=dict(figure=number, peaks=sp[f"peaks_{name}"],
                                   omega_ref=ref))
    case, wp = _portraits()[number]
    p = study.case_params(case)
    tr, sec = api.portrait(p, wp / ref, S.n_transient, 20, 100,
                           seed=S.seed if p.perturbed else None)
    fig = plotting.phase_and_poincare(tr, sec, f"Figure {number}: w = {wp}, "
                                      f"{study.CASES[case].description}")
    return fig, dict(t=tr.t, x=tr.x, section=sec,
                     meta=dict(figure=number, case=case, w_paper=wp, omega_ref=ref,
                               regime=str(api.regime(sec)), status=tr.status))


def scorecard(verdicts):
    """Returns the scorecard figure of ``verdicts`` (:func:`gearmodel.viz.scorecard.scorecard`)
    with each row titled by its paper figure and case.

    Parameters
    ----------
    verdicts : list of gearmodel.paper.claims.Verdict
        From :func:`gearmodel.paper.claims.evaluate`.

    Returns
    -------
    matplotlib.figure.Figure
    """
    plotting.use()
    number = {case: n for n, case in DIAGRAMS.items()}
    titles = {}
    for case, text in ((c, v.description) for c, v in study.CASES.items()):
        n = number.get(case)
        titles[case] = text if n is None else f"Figure {n}: " + text.replace(
            f" (fig. {n})", "").replace(f", fig. {n})", ")")
    from ..viz import scorecard as drawing
    return drawing.scorecard(verdicts, titles)
