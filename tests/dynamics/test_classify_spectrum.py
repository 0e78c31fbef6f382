"""Regime classification and power spectra on sequences with known answers."""

import numpy as np
import pytest

from gearmodel import dynamics as dyn


def test_period_n_sequences():
    base = np.array([0.3, -0.1, 0.7])
    seq = np.tile(base, 20)
    r = dyn.classify(seq)
    assert (r.label, r.period, r.n_distinct) == ("period-n", 3, 3)
    assert dyn.classify(np.full(30, 0.25)).label == "period-1"
    # a period-2 orbit with round-off sized jitter is still period-2
    jitter = np.random.default_rng(0).normal(0, 1e-12, 40)
    assert dyn.classify(np.tile([1.0, 2.0], 20) + jitter).period == 2


def test_aperiodic_quasi_periodic_and_chaotic():
    n = np.arange(200)
    qp = np.cos(2 * np.pi * n * (np.sqrt(5) - 1) / 2)       # an irrational rotation
    assert dyn.classify(qp).label == "aperiodic"
    assert dyn.classify(qp, lyapunov=0.0).label == "quasi-periodic"
    assert dyn.classify(qp, lyapunov=0.05).label == "chaotic"
    assert dyn.classify(qp).n_distinct > 190     # a 1-D projection of a circle


def test_diverged():
    seq = np.ones(10)
    seq[5:] = np.nan
    assert dyn.classify(seq).label == "diverged"
    assert dyn.classify(np.ones(10), status="diverged (bound)").label == "diverged"


def test_count_distinct():
    assert dyn.count_distinct([0.0, 1e-9, 1.0, 1.0 + 1e-9, 2.0], tol=1e-6) == 3


def test_power_spectrum_peak_at_the_signal_frequency():
    fs = 1000.0
    t = np.arange(20000) / fs
    x = 0.3 * np.sin(2 * np.pi * 37.0 * t) + 0.1 * np.sin(2 * np.pi * 120.0 * t)
    f, psd = dyn.power_spectrum(x, fs)
    peaks = dyn.peak_frequencies(f, psd, 2)
    np.testing.assert_allclose(sorted(peaks), [37.0, 120.0], atol=fs / t.size)
    # Parseval: the integral of the density is the variance
    assert np.trapezoid(psd, f) == pytest.approx(np.var(x), rel=0.02)


def test_power_spectrum_rejects_bad_signals():
    with pytest.raises(ValueError, match="finite"):
        dyn.power_spectrum([1.0, np.nan, 2.0, 3.0, 4.0], 10.0)
    with pytest.raises(ValueError, match="fs must be > 0"):
        dyn.power_spectrum(np.ones(10), 0.0)
