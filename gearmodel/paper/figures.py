"""The paper's result figures by number (4-48), each recomputed with the book's
parameters and settings: ``make(n, quick)`` returns the matplotlib figure and its data.

This is what ``gearmodel figure N`` writes; the book's chapters draw the same figures
(with their sensitivity variants and prose) from the same cases of :mod:`gearmodel.paper.study`.
"""

import numpy as np

from .. import api
from . import analysis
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


def friction_figure(curves, omega_ref, title=None, ncol=1):
    """Returns ``(figure, t, traces)``: friction coefficients mu(t) over three mesh
    periods at the paper's w = 200 (figures 21 and 31), one line per curve.

    Parameters
    ----------
    curves : sequence of (GearParams, str or None, dict)
        Per line: the parameters (their friction law), the legend label (None: no
        label) and keyword arguments of ``Axes.plot`` (e.g. ``dict(lw=0.5)``).
    omega_ref : float
        The paper's axis per unit w_h* (:func:`gearmodel.paper.study.omega_ref`).
    title : str, optional
        Axes title.
    ncol : int
        Columns of the legend (drawn only if some curve has a label).

    Returns
    -------
    figure : matplotlib.figure.Figure
    t : ndarray (3001,)
        Dimensionless time, 0 to three mesh periods.
    traces : list of ndarray (3001,)
        mu(t) of each curve, in order.
    """
    import matplotlib.pyplot as plt
    w = 200 / omega_ref
    T = 2 * np.pi / w
    t = np.linspace(0, 3 * T, 3001)
    fig, ax = plt.subplots(figsize=(7.5, 2.8))
    traces = []
    for p, label, style in curves:
        mu = api.friction_trace(p, w, t)
        traces.append(mu)
        if label is None:
            ax.plot(t / T, mu, **style)
        else:
            ax.plot(t / T, mu, label=label, **style)
    ax.set_xlabel("time / mesh period")
    ax.set_ylabel(r"$\mu(t)$")
    if title:
        ax.set_title(title)
    if any(label is not None for _, label, _ in curves):
        ax.legend(loc="lower right", ncol=ncol)
    return fig, t, traces


def map_figure(rmap, label, omegas, omega_ref):
    """Returns ``(figure, chaos, divergence)``: (a) the regime map over the paper's axis and
    the map's parameter, (b) its maximal exponent, each row's onset of sustained chaos
    marked by a triangle (chapter 9).

    Parameters
    ----------
    rmap : gearmodel.services.maps.RegimeMap
        The map (rows: parameter values, columns: frequencies).
    label : str
        The name of the map's parameter (the y-axis label).
    omegas : ndarray (n,)
        The map's frequencies w_h* (columns).
    omega_ref : float
        The paper's axis per unit w_h*.

    Returns
    -------
    figure : matplotlib.figure.Figure
        Two axes (a), (b) and the colour bar of (b).
    chaos, divergence : ndarray (m,)
        Per row, the onset of sustained chaos and the first diverged frequency on the
        paper's axis (:func:`gearmodel.paper.analysis.map_onsets`; NaN where none).
    """
    import matplotlib.pyplot as plt
    chaos, div = analysis.map_onsets(omegas * omega_ref, rmap)
    fig, (a, b) = plt.subplots(2, 1, figsize=(7.5, 7.4), sharex=True)
    plotting.regime_map(a, rmap, omega_ref, label, title=f"(a) regime over w and {label}")
    a.plot(chaos, rmap.values, "w^", ms=4, mec="k", mew=0.5, label="onset of sustained chaos")
    mesh = plotting.exponent_map(b, rmap, omega_ref, label,
                                 title="(b) maximal Lyapunov exponent")
    fig.colorbar(mesh, ax=b, label=r"$\lambda_{max}$")
    b.plot(chaos, rmap.values, "k^", ms=4, mfc="none", mew=0.7)
    a.set_xlabel("")
    return fig, chaos, div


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
    import matplotlib.pyplot as plt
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
        fig, ax = plt.subplots(figsize=(7.5, 3.4))
        plotting.bifurcation(ax, d.bif, ref, size=0.2,
                             title=f"Figure {number}: {study.CASES[case].description}")
        return fig, dict(omega=d.bif.omega, points=d.bif.points,
                         status=np.array(d.bif.status),
                         meta=dict(figure=number, case=case, omega_ref=ref))
    if number in FRICTION:
        p = study.case_params(FRICTION[number])
        fig, t, (mu,) = friction_figure(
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
    """Returns the scorecard figure of ``verdicts`` (:func:`gearmodel.viz.plotting.scorecard`)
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
    return plotting.scorecard(verdicts, titles)
