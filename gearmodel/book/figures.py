"""The paper's result figures by number (4-48), each recomputed with the book's
parameters and settings: ``make(n, quick)`` returns the matplotlib figure and its data.

This is what ``gearmodel figure N`` writes; the book's chapters draw the same figures
(with their sensitivity variants and prose) from the same cases of :mod:`gearmodel.book.study`.
"""

import numpy as np

from .. import api
from . import plotting, study
from . import perturbation_study as ps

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
    """Returns the sorted figure numbers that :func:`make` reproduces."""
    return sorted(set(DIAGRAMS) | set(_portraits()) | set(FRICTION) | set(NOISY)
                  | set(SPECTRA) | set(SCHEMATICS))


def make(number, quick=False):
    """Returns ``(figure, data)``: paper figure ``number`` recomputed at full (or
    ``quick``) resolution; ``data`` is a dict of arrays plus "meta" (JSON-able dict)."""
    import matplotlib.pyplot as plt
    if number not in numbers():
        raise ValueError(f"figure must be one of {numbers()[0]}-{numbers()[-1]} "
                         f"(1-3 are photographs), got {number!r}")
    plotting.use()
    if number in SCHEMATICS:
        from . import schematics
        fig = schematics.figure4() if number == 4 else schematics.figure5()
        return fig, dict(meta=dict(figure=number, kind="schematic"))
    S = study.settings(quick)
    ref = study.omega_ref(quick)
    if number in DIAGRAMS:
        case = DIAGRAMS[number]
        d = study.diagram(case, S, omega_ref=ref)
        fig = plotting.diagram_figure(d, ref, f"Figure {number}: {study.CASES[case][0]}",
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
                             title=f"Figure {number}: {study.CASES[case][0]}")
        return fig, dict(omega=d.bif.omega, points=d.bif.points,
                         status=np.array(d.bif.status),
                         meta=dict(figure=number, case=case, omega_ref=ref))
    if number in FRICTION:
        p = study.case_params(FRICTION[number])
        w = 200 / ref
        T = 2 * np.pi / w
        t = np.linspace(0, 3 * T, 3001)
        mu = api.friction_trace(p, w, t)
        fig, ax = plt.subplots(figsize=(7.5, 2.8))
        ax.plot(t / T, mu)
        ax.set_xlabel("time / mesh period")
        ax.set_ylabel(r"$\mu(t)$")
        ax.set_title(f"Figure {number}: {p.friction} friction coefficient at w = 200")
        return fig, dict(t=t, mu=mu, meta=dict(figure=number, case=FRICTION[number],
                                              omega_ref=ref))
    if number in SPECTRA:
        sp = ps.spectra(quick, ref)
        name = SPECTRA[number]
        fig, ax = plt.subplots(figsize=(7.5, 3.0))
        ax.semilogy(sp[f"f_{name}"], sp[f"psd_{name}"], lw=0.6)
        ax.set_xlim(0, 3)
        ax.set_xlabel("frequency (cycles per unit dimensionless time)")
        ax.set_ylabel("PSD of $x_{10}$")
        ax.set_title(f"Figure {number}: x10 at w = 175, "
                     f"{'with' if name == 'perturbed' else 'without'} perturbation")
        return fig, dict(f=sp[f"f_{name}"], psd=sp[f"psd_{name}"],
                         meta=dict(figure=number, peaks=sp[f"peaks_{name}"],
                                   omega_ref=ref))
    case, wp = _portraits()[number]
    p = study.case_params(case)
    tr, sec = api.portrait(p, wp / ref, S.n_transient, 20, 100,
                           seed=S.seed if p.perturbed else None)
    fig = plotting.phase_and_poincare(tr, sec, f"Figure {number}: w = {wp}, "
                                      f"{study.CASES[case][0]}")
    return fig, dict(t=tr.t, x=tr.x, section=sec,
                     meta=dict(figure=number, case=case, w_paper=wp, omega_ref=ref,
                               regime=str(api.regime(sec)), status=tr.status))


def scorecard(verdicts):
    """Returns the scorecard figure of ``verdicts`` (:func:`gearmodel.book.plotting.scorecard`)
    with each row titled by its paper figure and case.

    Parameters
    ----------
    verdicts : list of gearmodel.book.claims.Verdict
        From :func:`gearmodel.book.claims.evaluate`.

    Returns
    -------
    matplotlib.figure.Figure
    """
    plotting.use()
    number = {case: n for n, case in DIAGRAMS.items()}
    titles = {}
    for case, (text, _, _) in study.CASES.items():
        n = number.get(case)
        titles[case] = text if n is None else f"Figure {n}: " + text.replace(
            f" (fig. {n})", "").replace(f", fig. {n})", ")")
    return plotting.scorecard(verdicts, titles)
