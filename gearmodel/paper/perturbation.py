"""Section 3.4 measurements: perturbed versus clean sections, spectra, and how much of
the bifurcation structure survives a load perturbation. The lines, captions and figures
chapter 5 prints of each are in :mod:`gearmodel.paper.perturbation_text`."""

from dataclasses import dataclass

import numpy as np

from .. import api
from ..dynamics import checks
from . import study
from ..dynamics.spectrum import peak_frequencies, power_spectrum

#: the paper's frequencies of figs 40-44 and 45/46
SECTION_OMEGAS = (110.0, 200.0, 232.0, 238.0, 285.0)
SPECTRUM_OMEGA = 175.0
#: the cases of figures 47 and 48: every section-3.4 perturbation, the load's raised
NOISY_CASES = ("sigmaF_0.01", "sigmaF_0.12")


@dataclass(frozen=True)
class Numerics:
    """The numerical settings of the section-3.4 runs, as changes of the book's: factors
    on the transient, on the section points and on the number of steps per mesh period
    (the step divided by ``step``), and the initial state (None: the paper's).

    The noise is the "held" process of :mod:`gearmodel.model.perturbation`, so a smaller
    step samples the same perturbation, not a stronger one.
    """
    transient: int = 1
    points: int = 1
    step: int = 1
    x0: tuple = None

    def __post_init__(self):
        for f in ("transient", "points", "step"):
            try:
                checks.integer(f, getattr(self, f), 1)
            except TypeError as exc:
                raise ValueError(str(exc)) from None
        if self.x0 is not None:
            x = np.asarray(self.x0, dtype=float)
            if x.shape != (10,) or not np.all(np.isfinite(x)):
                raise ValueError(f"x0 must be None or 10 finite numbers, got {self.x0!r}")
            object.__setattr__(self, "x0", tuple(float(v) for v in x))


#: the book's settings
BOOK = Numerics()


def _lengths(quick, nm=BOOK):
    """Returns (transient, section points, step bound) of the section-3.4 runs."""
    s = study.settings(quick)
    return (s.n_transient * nm.transient, min(s.n_points * 2, 128) * nm.points,
            s.h_max / nm.step)


def _x0(nm):
    return None if nm.x0 is None else np.array(nm.x0)


def _seed(quick, seed):
    return study.settings(quick).seed if seed is None else seed


def section_pair(w_paper, omega_ref, quick=False, seed=None, numerics=BOOK):
    """Returns (clean, perturbed): the two Poincare sections (n, 10) at the paper's
    ``w_paper`` (the perturbed one seeded with ``seed``, default the settings' seed).

    Parameters
    ----------
    w_paper : float
        Frequency on the paper's axis.
    omega_ref : float
        The paper's axis per unit w_h* (:func:`gearmodel.paper.study.omega_ref`).
    quick : bool
        The book's reduced resolution (transient and number of points).
    seed : int, optional
        Seed of the random perturbations (default: the settings' seed).
    numerics : Numerics, optional
        Changes of the book's transient, section points, step and initial state (default
        :data:`BOOK`).

    Returns
    -------
    clean, perturbed : ndarray (n, 10)
        The baseline and the section-3.4 perturbed case.
    """
    ntr, npts, h = _lengths(quick, numerics)
    w = w_paper / omega_ref
    x0 = _x0(numerics)
    clean = api.poincare(study.case_params("baseline"), w, ntr, npts, h_max=h, x0=x0)
    pert = api.poincare(study.case_params("perturbed"), w, ntr, npts, h_max=h, x0=x0,
                        seed=_seed(quick, seed))
    return clean, pert


def compare_sections(quick, omega_ref, seed=None, numerics=BOOK):
    """Returns one dict per paper frequency of figs 40-44: the clean regime and the
    median distance of perturbed section points (x9, x10) from the clean section,
    relative to the size of the clean orbit in the (x9, x10) plane (perturbations seeded
    with ``seed``, default the settings' seed).

    Parameters
    ----------
    quick : bool
        The book's reduced resolution.
    omega_ref : float
        The paper's axis per unit w_h*.
    seed : int, optional
        Seed of the random perturbations.
    numerics : Numerics, optional
        As for :func:`section_pair`.

    Returns
    -------
    list of dict
        Per frequency of :data:`SECTION_OMEGAS`: ``w_paper``, ``regime`` (str; "diverged"
        if either section diverged) and ``shift`` (float; inf if diverged).
    """
    out = []
    for wp in SECTION_OMEGAS:
        clean, pert = section_pair(wp, omega_ref, quick, seed, numerics)
        w = wp / omega_ref
        tr = api.simulate(study.case_params("baseline"), w, 5,
                          h_max=_lengths(quick, numerics)[2],
                          x0=clean[-1] if np.isfinite(clean[-1]).all() else None)
        c, p = clean[:, 8:10], pert[:, 8:10]
        size = float(np.max(np.ptp(tr.x[:, 8:10], axis=0)))
        if not (np.isfinite(c).all() and np.isfinite(p).all()):
            out.append(dict(w_paper=wp, regime="diverged", shift=np.inf))
            continue
        dist = np.min(np.linalg.norm(p[:, None, :] - c[None, :, :], axis=2), axis=1)
        out.append(dict(w_paper=wp, regime=str(api.regime(clean)),
                        shift=float(np.median(dist) / size)))
    return out


def x10_signal(case, w_paper, omega_ref, quick=False, n_periods=256, seed=None,
               numerics=BOOK):
    """Returns (x10 samples after the transient, at every ``numerics.step``-th RK4 step,
    and their sampling rate): the sample times are the book step's whatever the step.

    Parameters
    ----------
    case : str
        A case of :data:`gearmodel.paper.study.CASES`.
    w_paper : float
        Frequency on the paper's axis.
    omega_ref : float
        The paper's axis per unit w_h*.
    quick : bool
        The book's reduced resolution (the transient).
    n_periods : int
        Mesh periods recorded after the transient.
    seed : int, optional
        Seed of the random perturbations (default: the settings' seed).
    numerics : Numerics, optional
        As for :func:`section_pair`.

    Returns
    -------
    x10 : ndarray (m,)
        m = round(n_periods * T / h) / ``numerics.step`` samples.
    fs : float
        Sampling rate, samples per unit dimensionless time.
    """
    ntr, _, h = _lengths(quick, numerics)
    p = study.case_params(case)
    w = w_paper / omega_ref
    tr = api.simulate(p, w, ntr + n_periods, h_max=h, x0=_x0(numerics),
                      seed=_seed(quick, seed))
    nrec = int(round(n_periods * (2 * np.pi / w) / tr.h))
    return tr.x[-nrec:, 9][::numerics.step], 1.0 / (tr.h * numerics.step)


def spectra(quick, omega_ref, seed=None, numerics=BOOK):
    """Returns the power spectra of x10 at the paper's w = 175, clean and perturbed, and
    their comparison: top-3 peak frequencies and the fluctuation (standard deviation of the
    bin-to-bin change of log10 PSD) of each.

    Parameters
    ----------
    quick : bool
        The book's reduced resolution.
    omega_ref : float
        The paper's axis per unit w_h*.
    seed : int, optional
        Seed of the random perturbations (default: the settings' seed).
    numerics : Numerics, optional
        As for :func:`section_pair` (the signal keeps the book step's sample times).

    Returns
    -------
    dict
        For name in ("clean", "perturbed"): ``f_<name>``, ``psd_<name>`` (ndarrays),
        ``peaks_<name>`` (list of 3 floats, sorted), ``fluct_<name>`` (float); and
        ``same_peaks`` (bool: the peaks agree within 1.5 frequency bins).
    """
    res = {}
    for name, case in (("clean", "baseline"), ("perturbed", "perturbed")):
        x, fs = x10_signal(case, SPECTRUM_OMEGA, omega_ref, quick, seed=seed,
                           numerics=numerics)
        f, psd = power_spectrum(x, fs)
        keep = psd > 0
        res[f"f_{name}"], res[f"psd_{name}"] = f, psd
        res[f"peaks_{name}"] = [round(float(v), 3) for v in
                                sorted(peak_frequencies(f, psd, 3))]
        res[f"fluct_{name}"] = float(np.std(np.diff(np.log10(psd[keep][1:]))))
    df = res["f_clean"][1] - res["f_clean"][0]
    res["same_peaks"] = bool(np.allclose(res["peaks_clean"], res["peaks_perturbed"],
                                         atol=1.5 * df))
    return res


def noisy_params(sigmas):
    """Returns the parameters of figures 47 and 48: each case of :data:`NOISY_CASES` with
    the standard deviation of its load perturbation replaced.

    Parameters
    ----------
    sigmas : sequence of float
        The standard deviations of delta_F*, one per case.

    Returns
    -------
    list of GearParams
    """
    return [study.case_params(c).replace(sigma_F=sd) for c, sd in zip(NOISY_CASES, sigmas)]


def noisy_diagrams(s, omega_ref, sigmas):
    """Returns the bifurcation diagrams of figures 47 and 48 (no exponent; cached).

    Parameters
    ----------
    s : Settings
        Frequency grid, sweep lengths and seed.
    omega_ref : float
        The paper's axis per unit w_h*.
    sigmas : sequence of float
        As for :func:`noisy_params`.

    Returns
    -------
    list of gearmodel.paper.study.Diagram
        One per case of :data:`NOISY_CASES`.
    """
    return [study.diagram(c, s, lyapunov=False, omega_ref=omega_ref, params=pc)
            for c, pc in zip(NOISY_CASES, noisy_params(sigmas))]


def structure(quick, case, params=None, seed=None, diagrams=None):
    """Returns the noise spread over the structure size: the median, over the frequencies
    where the clean diagram is period-1, of the standard deviation of x10 at the section
    under ``case`` (or its ``params``, perturbations seeded with ``seed``; defaults: the
    case's and the settings'), divided by the 5-95 % range of the clean diagram's x10
    values.

    Parameters
    ----------
    quick : bool
        The book's reduced resolution.
    case : str
        A perturbed case of :data:`gearmodel.paper.study.CASES` (e.g. "sigmaF_0.12").
    params : GearParams, optional
        Parameters replacing the case's.
    seed : int, optional
        Seed of the random perturbations.
    diagrams : (Diagram, Diagram), optional
        The clean and the noisy diagram, computed under other settings (the stability
        study's); default the book's, computed here.

    Returns
    -------
    float
    """
    if diagrams is not None:
        clean, noisy = diagrams
    else:
        clean = study.diagram("baseline", study.settings(quick))
        noisy = study.diagram(case, study.settings(quick, seed=seed), lyapunov=False,
                              params=params)
    y = clean.bif.points[:, :, 9]
    size = float(np.nanpercentile(y, 95) - np.nanpercentile(y, 5))
    p1 = np.array([r.label == "period-1" for r in clean.regimes])
    sd = np.nanstd(noisy.bif.points[p1, :, 9], axis=1)
    return float(np.nanmedian(sd) / size)


def structures(quick, sigmas, seed=None):
    """Returns :func:`structure` for each case of the paper's figures 47 and 48.

    Parameters
    ----------
    quick : bool
        The book's reduced resolution.
    sigmas : sequence of float
        As for :func:`noisy_params`.
    seed : int, optional
        Seed of the random perturbations.

    Returns
    -------
    list of float
        The noise spread over the structure size, one per case of :data:`NOISY_CASES`.
    """
    return [structure(quick, case, pc, seed)
            for case, pc in zip(NOISY_CASES, noisy_params(sigmas))]
