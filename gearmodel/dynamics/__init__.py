"""Generic dynamics engine: fixed-step RK4, stroboscopic sampling, Lyapunov exponents,
periodicity classification, spectra, parallel sweeps, monodromy matrices, shooting and
pseudo-arclength continuation of periodic orbits, for any numba right-hand side
``rhs(t, x, p, out)`` (and optional Jacobian ``jac(t, x, p, J)``)."""

from ._rk4 import NONFINITE, OK, OUT_OF_BOUND, STATUS_NAMES
from ._specialise import compile_kernels, copy_function, kernels
from ._templates import template
from .classify import REGIMES, Regime, classify, count_distinct
from .continuation import EVENT_KINDS, Branch, Event, continuation, period_doubled_branch
from .continuation_settings import ContinuationSettings
from .floquet import monodromy, multipliers
from .grazing import surface_extremes
from .integrate import (BOUND, Trajectory, integrate, schedule, step_size, step_sizes,
                        stroboscopic)
from .lyapunov import lyapunov_spectrum, max_lyapunov
from .noise import ArrayNoise
from .shooting import PeriodicOrbit, shoot
from .simd import aligned_zeros, prefer_wide_vectors, restrict_arrays
from .spectrum import peak_frequencies, power_spectrum
from .sweep import sweep_max_lyapunov, sweep_stroboscopic
from .threads import strided
from .vmath import sincos

__all__ = ["ArrayNoise", "BOUND", "Branch", "ContinuationSettings", "EVENT_KINDS", "Event",
           "NONFINITE", "OK",
           "OUT_OF_BOUND", "PeriodicOrbit", "REGIMES", "Regime", "STATUS_NAMES",
           "Trajectory", "aligned_zeros", "classify", "compile_kernels", "continuation",
           "copy_function", "count_distinct", "integrate", "kernels", "lyapunov_spectrum",
           "max_lyapunov", "monodromy", "multipliers", "peak_frequencies",
           "period_doubled_branch", "power_spectrum", "prefer_wide_vectors", "restrict_arrays", "schedule",
           "shoot", "sincos", "step_size", "step_sizes", "strided", "stroboscopic",
           "surface_extremes", "sweep_max_lyapunov", "sweep_stroboscopic", "template"]
