"""Generic dynamics engine: fixed-step RK4, stroboscopic sampling, Lyapunov exponents,
periodicity classification, spectra and parallel sweeps for any numba right-hand side
``rhs(t, x, p, out)`` (and optional Jacobian ``jac(t, x, p, J)``)."""

from .classify import REGIMES, Regime, classify, count_distinct
from .integrate import BOUND, Trajectory, integrate, schedule, stroboscopic
from .lyapunov import lyapunov_spectrum, max_lyapunov
from .noise import ArrayNoise
from .spectrum import peak_frequencies, power_spectrum
from .sweep import sweep_max_lyapunov, sweep_stroboscopic

__all__ = ["ArrayNoise", "BOUND", "REGIMES", "Regime", "Trajectory", "classify",
           "count_distinct", "integrate", "lyapunov_spectrum", "max_lyapunov",
           "peak_frequencies", "power_spectrum", "schedule", "stroboscopic",
           "sweep_max_lyapunov", "sweep_stroboscopic"]
