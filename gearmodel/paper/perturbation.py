"""Section 3.4 measurements: perturbed versus clean sections, spectra, and how much of
the bifurcation structure survives a load perturbation."""

import numpy as np

from .. import api
from . import study
from ..dynamics.spectrum import peak_frequencies, power_spectrum

#: the paper's frequencies of figs 40-44 and 45/46
SECTION_OMEGAS = (110.0, 200.0, 232.0, 238.0, 285.0)
SPECTRUM_OMEGA = 175.0


def _lengths(quick):
    s = study.settings(quick)
    return s.n_transient, min(s.n_points * 2, 128)


def _seed(quick, seed):
    return study.settings(quick).seed if seed is None else seed


def section_pair(w_paper, omega_ref, quick=False, seed=None):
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

    Returns
    -------
    clean, perturbed : ndarray (n, 10)
        The baseline and the section-3.4 perturbed case.
    """
    ntr, npts = _lengths(quick)
    w = w_paper / omega_ref
    clean = api.poincare(study.case_params("baseline"), w, ntr, npts)
    pert = api.poincare(study.case_params("perturbed"), w, ntr, npts,
                        seed=_seed(quick, seed))
    return clean, pert


def compare_sections(quick, omega_ref, seed=None):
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

    Returns
    -------
    list of dict
        Per frequency of :data:`SECTION_OMEGAS`: ``w_paper``, ``regime`` (str; "diverged"
        if either section diverged) and ``shift`` (float; inf if diverged).
    """
    out = []
    for wp in SECTION_OMEGAS:
        clean, pert = section_pair(wp, omega_ref, quick, seed)
        w = wp / omega_ref
        tr = api.simulate(study.case_params("baseline"), w, 5,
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


def x10_signal(case, w_paper, omega_ref, quick=False, n_periods=256, seed=None):
    """Returns (x10 samples at every RK4 step after the transient, sampling rate 1/h).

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

    Returns
    -------
    x10 : ndarray (m,)
        m = round(n_periods * T / h) samples.
    fs : float
        Sampling rate, samples per unit dimensionless time.
    """
    ntr, _ = _lengths(quick)
    p = study.case_params(case)
    w = w_paper / omega_ref
    tr = api.simulate(p, w, ntr + n_periods, seed=_seed(quick, seed))
    nrec = int(round(n_periods * (2 * np.pi / w) / tr.h))
    return tr.x[-nrec:, 9], 1.0 / tr.h


def spectra(quick, omega_ref, seed=None):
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

    Returns
    -------
    dict
        For name in ("clean", "perturbed"): ``f_<name>``, ``psd_<name>`` (ndarrays),
        ``peaks_<name>`` (list of 3 floats, sorted), ``fluct_<name>`` (float); and
        ``same_peaks`` (bool: the peaks agree within 1.5 frequency bins).
    """
    res = {}
    for name, case in (("clean", "baseline"), ("perturbed", "perturbed")):
        x, fs = x10_signal(case, SPECTRUM_OMEGA, omega_ref, quick, seed=seed)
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


def structure(quick, case, params=None, seed=None):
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

    Returns
    -------
    float
    """
    S = study.settings(quick)
    clean = study.diagram("baseline", S)
    noisy = study.diagram(case, study.settings(quick, seed=seed), lyapunov=False,
                          params=params)
    y = clean.bif.points[:, :, 9]
    size = float(np.nanpercentile(y, 95) - np.nanpercentile(y, 5))
    p1 = np.array([r.label == "period-1" for r in clean.regimes])
    sd = np.nanstd(noisy.bif.points[p1, :, 9], axis=1)
    return float(np.nanmedian(sd) / size)
