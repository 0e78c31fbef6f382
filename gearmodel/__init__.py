"""gearmodel: the 6-DOF braiding-machine gear model of Zhang et al. on a generic, verified
numba dynamics engine.

>>> import gearmodel as gm
>>> p = gm.GearParams.paper()                       # .replace(k_w=0.248, friction="coulomb")
>>> pts = gm.poincare(p, 1.5, 200, 50)              # (50, 10) stroboscopic samples
"""

from .model import axis, layout
from . import dynamics
from ._version import __version__
from .api import (X10, Bifurcation, LyapunovCurve, bifurcation, contact_growth_rate,
                  friction_trace, lyapunov_curve, lyapunov_spectrum, max_lyapunov,
                  poincare, portrait, regime, simulate, stiffness_trace)
from .dynamics import Regime, classify, power_spectrum
from .model.gear import dead_zone, gear_jac, gear_rhs
from .model.params import PAPER_X0, GearParams

__all__ = ["Bifurcation", "GearParams", "LyapunovCurve", "PAPER_X0", "Regime", "X10",
           "__version__", "axis", "bifurcation", "classify", "contact_growth_rate", "dead_zone",
           "dynamics",
           "friction_trace", "gear_jac", "gear_rhs", "layout", "lyapunov_curve",
           "lyapunov_spectrum", "max_lyapunov", "poincare", "portrait", "power_spectrum", "regime", "simulate",
           "stiffness_trace"]
