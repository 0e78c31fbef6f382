"""The lines, sentences, captions and glued figures chapter 5 (05_perturbation) gives of
the section-3.4 measurements of :mod:`gearmodel.paper.perturbation`, each a function of
the numbers it is given. The functions and data named without a module are those of
:mod:`gearmodel.paper.perturbation`."""

import numpy as np

from .. import api
from .perturbation import SPECTRUM_OMEGA, noisy_params, structures


def sections_text(rows):
    """Returns the lines chapter 5 prints of :func:`compare_sections`: per frequency, the
    clean regime and how far the perturbed section points lie from the clean section.

    Parameters
    ----------
    rows : sequence of dict
        As returned by :func:`compare_sections`.

    Returns
    -------
    str
        Newline-separated lines "w = 110: period-1        perturbed points lie 0.012 of
        the orbit size from the clean section".
    """
    return "\n".join(f"w = {row['w_paper']:.0f}: {row['regime']:15s} perturbed points lie "
                     f"{row['shift']:.3f} of the orbit size from the clean section"
                     for row in rows)


def spectra_text(sp):
    """Returns the lines chapter 5 prints of :func:`spectra`: the peaks without and with
    perturbation and the fluctuation of each spectrum.

    Parameters
    ----------
    sp : dict
        As returned by :func:`spectra`.

    Returns
    -------
    str
        Three lines.
    """
    return (f"peaks without perturbation: {sp['peaks_clean']}\n"
            f"peaks with perturbation:    {sp['peaks_perturbed']}\n"
            f"fluctuation of log10 PSD: {sp['fluct_clean']:.2f} without, "
            f"{sp['fluct_perturbed']:.2f} with perturbation")


def noisy_titles(sigmas):
    """Returns the panel titles of figures 47 and 48.

    Parameters
    ----------
    sigmas : sequence of float
        As for :func:`noisy_params`.

    Returns
    -------
    list of str
        "Figure 47: delta_F* ~ N(0, 0.01^2)" and the like.
    """
    return [f"Figure {no}: delta_F* ~ N(0, {pc.sigma_F:g}^2)"
            for no, pc in zip((47, 48), noisy_params(sigmas))]


def structure_text(quick, sigmas, seed=None, ratios=None):
    """Returns the lines chapter 5 prints of :func:`structure`: per case of figures 47
    and 48, the noise spread over the structure size.

    Parameters
    ----------
    quick : bool
        The book's reduced resolution.
    sigmas : sequence of float
        As for :func:`noisy_params`.
    seed : int, optional
        Seed of the random perturbations.
    ratios : sequence of float, optional
        :func:`structures` already computed (default: computed here).

    Returns
    -------
    str
        Newline-separated lines "sigmaF_0.01: noise spread / structure size = 0.123".
    """
    if ratios is None:
        ratios = structures(quick, sigmas, seed)
    return "\n".join(f"sigmaF_{sd:g}: noise spread / structure size = {r:.3f}"
                     for sd, r in zip(sigmas, ratios))


def glue_portraits(portraits, caption, **fields):
    """Returns None; draws each portrait of the paper's figures 40-44 (phase trajectory
    and Poincare map, the clean section drawn over the perturbed one) and glues it as
    "fig-paper-N" with its caption (:mod:`gearmodel.viz.glue`).

    Parameters
    ----------
    portraits : iterable of gearmodel.paper.figures.Portrait
        ``number``, ``w``, ``w_h``, ``trajectory``, ``section`` and ``reference``.
    caption : str
        Format string of each caption, filled with ``number``, ``w``, ``w_h``, ``regime``
        (of the section, in words) and ``fields``.
    **fields
        Further values ``caption`` names.

    Returns
    -------
    None
    """
    from ..viz import glue, plotting
    for pt in portraits:
        values = dict(fields, number=pt.number, w=pt.w, w_h=pt.w_h,
                      regime=api.regime(pt.section))
        fig = plotting.phase_and_poincare(pt.trajectory, pt.section,
                                          f"w = {pt.w} with random perturbation",
                                          reference=pt.reference)
        glue.figure(f"fig-paper-{pt.number}", fig, caption.format(**values))


def glue_spectra(sp):
    """Returns None; glues the spectra of the paper's figures 45 (with perturbation) and
    46 (without) as "fig-paper-45" and "fig-paper-46", each with its caption.

    Parameters
    ----------
    sp : dict
        As returned by :func:`spectra`.

    Returns
    -------
    None
    """
    from ..viz import glue, plotting
    # one PSD range for both: the paper compares the two spectra's fluctuation
    ylim = plotting.common_psd_range(sp, ("perturbed", "clean"))
    for no, name, words in ((45, "perturbed", "with"), (46, "clean", "without")):
        fig = plotting.spectrum_figure(sp, (name,), (f"{words} perturbation",), ylim=ylim)
        glue.figure(f"fig-paper-{no}", fig, spectrum_caption(words))


def spectrum_caption(words):
    """Returns the caption of the spectrum of the paper's figure 45 or 46.

    Parameters
    ----------
    words : str
        "with" or "without" (random perturbation).

    Returns
    -------
    str
    """
    return (f"Power spectral density of $x_{{10}}$ at $\\omega = {SPECTRUM_OMEGA:g}$ "
            "(Hann-windowed periodogram of 256 mesh periods after the transient), "
            f"{words} random perturbation.")


def glue_noisy(diagrams, sigmas, omega_ref, tail):
    """Returns None; glues the bifurcation diagrams of the paper's figures 47 and 48 as
    "fig-paper-47" and "fig-paper-48", each with its caption.

    Parameters
    ----------
    diagrams : sequence of gearmodel.paper.study.Diagram
        As returned by :func:`noisy_diagrams`.
    sigmas : sequence of float
        As for :func:`noisy_params`.
    omega_ref : float
        The paper's axis per unit w_h*.
    tail : str
        Appended to each caption (seed and readings).

    Returns
    -------
    None
    """
    from ..viz import figures as draw, glue
    for no, d, title, sd in zip((47, 48), diagrams, noisy_titles(sigmas), sigmas):
        fig = draw.stacked_bifurcations([d], [title.split(": ", 1)[1]], omega_ref, 3.2)
        glue.figure(f"fig-paper-{no}", fig, noisy_caption(sd) + tail)


def noisy_caption(sigma):
    """Returns the head of the caption of the paper's figure 47 or 48.

    Parameters
    ----------
    sigma : float
        The standard deviation of the load perturbation.

    Returns
    -------
    str
    """
    return ("Bifurcation diagram of $x_{10}$ with all the perturbations of the paper's "
            f"section 3.4 and the load perturbation raised to "
            f"$\\delta_F^* \\sim N(0, {sigma:g}^2)$.")


def opening(sections, sp, sigmas, ratios):
    """Returns the sentences chapter 5 opens with: how far the perturbed sections lie
    from the clean ones, whether the spectrum keeps its peaks, and how much of the
    diagram's structure the raised load perturbation blurs.

    Parameters
    ----------
    sections : sequence of dict
        As returned by :func:`compare_sections`.
    sp : dict
        As returned by :func:`spectra` (``same_peaks``, ``fluct_clean``,
        ``fluct_perturbed``).
    sigmas : sequence of float
        The two standard deviations of the load perturbation.
    ratios : sequence of float
        :func:`structures` of the two cases.

    Returns
    -------
    str
        Three sentences.
    """
    shifts = [r["shift"] for r in sections if np.isfinite(r["shift"])]
    lost = [f"{r['w_paper']:.0f}" for r in sections if not np.isfinite(r["shift"])]
    first = (f"With the paper's random perturbations the Poincaré points stay within "
             f"{min(shifts):.3f}–{max(shifts):.3f} of the orbit size of the unperturbed "
             f"section at {len(shifts)} of the paper's {len(sections)} frequencies"
             if shifts else "With the paper's random perturbations no section stays finite")
    first += f" (the run diverged at ω = {', '.join(lost)})." if lost else "."
    keeps = "keeps its three peaks" if sp["same_peaks"] else "moves its peaks"
    raises = "raises" if sp["fluct_perturbed"] >= sp["fluct_clean"] else "lowers"
    second = (f"The spectrum of $x_{{10}}$ at ω = {SPECTRUM_OMEGA:g} {keeps}; the noise "
              f"{raises} the bin-to-bin fluctuation of its logarithm from "
              f"{sp['fluct_clean']:.2f} to {sp['fluct_perturbed']:.2f}.")
    third = (f"A load perturbation of standard deviation {sigmas[0]:g} spreads the section "
             f"by {ratios[0]:.2f} of the diagram's structure, one of {sigmas[1]:g} by "
             f"{ratios[1]:.2f}.")
    return " ".join((first, second, third))
