"""Power spectrum of a uniformly sampled signal."""

import numpy as np

from . import checks as v


def _scipy_signal():
    # imported on first use: scipy.signal is slow to import, and most users (and
    # chapters) of gearmodel never compute a spectrum
    from scipy import signal
    return signal


def power_spectrum(x, fs, window="hann", detrend="constant"):
    """Returns ``(f, psd)``: the one-sided power spectral density of ``x`` sampled at ``fs``.

    Method: the modified periodogram (a Hann window by default, mean removed), via
    :func:`scipy.signal.periodogram` with ``scaling="density"``.

    Parameters
    ----------
    x : array_like, shape (n,)
        Uniformly sampled signal, finite, ``n >= 4``.
    fs : float
        Sampling frequency (samples per unit of the sampling clock), finite and > 0.
    window : str, tuple or array_like, optional
        Any window :func:`scipy.signal.get_window` accepts (default "hann").
    detrend : str or False, optional
        "constant" (default: the mean is removed), "linear", or False (none).

    Returns
    -------
    f : numpy.ndarray, shape (n // 2 + 1,)
        Frequencies, in cycles per unit of the sampling clock.
    psd : numpy.ndarray, shape (n // 2 + 1,)
        Power spectral density (power per unit frequency).

    Raises
    ------
    ValueError
        If ``x`` is not 1-D, has fewer than 4 samples or is not finite (a diverged
        trajectory has no spectrum), or ``fs`` is not finite and > 0.
    """
    a = np.asarray(x, dtype=np.float64)
    if a.ndim != 1 or a.size < 4:
        raise ValueError(f"x must be a 1-D signal of at least 4 samples, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError("x must be finite (a diverged trajectory has no spectrum)")
    fs = v.positive("fs", fs)
    return _scipy_signal().periodogram(a, fs=fs, window=window, detrend=detrend,
                                       scaling="density")


def peak_frequencies(f, psd, n=3):
    """Returns the ``n`` frequencies of the largest local maxima of ``psd``, by power.

    Local maxima are those of :func:`scipy.signal.find_peaks` (the end points never count).

    Parameters
    ----------
    f : array_like, shape (m,)
        Frequencies of the spectrum, e.g. from :func:`power_spectrum`.
    psd : array_like, shape (m,)
        Power at each frequency.
    n : int, optional
        Number of peaks wanted, >= 0 (default 3).

    Returns
    -------
    numpy.ndarray, shape (min(n, number of peaks),)
        Peak frequencies, the most powerful first.
    """
    idx, _ = _scipy_signal().find_peaks(np.asarray(psd))
    order = idx[np.argsort(np.asarray(psd)[idx])[::-1]]
    return np.asarray(f)[order[:n]]
