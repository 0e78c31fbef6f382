"""Power spectrum of a uniformly sampled signal."""

import numpy as np

from . import checks as v


def _scipy_signal():
    # imported on first use: scipy.signal takes ~2 s to import, and most users (and
    # chapters) of gearmodel never compute a spectrum
    from scipy import signal
    return signal


def power_spectrum(x, fs, window="hann", detrend="constant"):
    """Returns ``(f, psd)``: the one-sided power spectral density of ``x`` sampled at ``fs``.

    Method: the modified periodogram (a Hann window by default, mean removed), via
    :func:`scipy.signal.periodogram`; ``f`` is in cycles per unit of the sampling clock.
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
    """Returns the ``n`` frequencies of the largest local maxima of ``psd``, by power."""
    idx, _ = _scipy_signal().find_peaks(np.asarray(psd))
    order = idx[np.argsort(np.asarray(psd)[idx])[::-1]]
    return np.asarray(f)[order[:n]]
