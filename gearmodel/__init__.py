"""gearmodel: the 6-DOF braiding-machine gear model of Zhang et al. on a generic, verified
numba dynamics engine.

>>> import gearmodel as gm
>>> p = gm.GearParams.paper()                       # .replace(k_w=0.248, friction="coulomb")
>>> pts = gm.poincare(p, 1.5, 200, 50)              # (50, 10) stroboscopic samples

The package is layered; each folder imports only the ones below it (checked by
import-linter, ``pyproject.toml``)::

    cli/         the command line
    paper/       the paper's study: cases, claims and their rules, the search over its
                 readings, the chapters' runner
    viz/         every figure, in the one style of the book and the command line
    services/    the results store and cached analyses, regime maps, the dask runner
    orbits/      periodic orbits of the gear model: shooting, continuation, basins
    api/         the public analyses of the gear model (re-exported here)
    model/       the systems: the gear model (params, layout, gear, ...) and textbook ones
    dynamics/    the generic engine: any numba right-hand side
"""

from . import dynamics
from ._version import __version__
from .api import (X10, Bifurcation, LyapunovCurve, bifurcation,
                  bifurcation_and_lyapunov, contact_growth_rate,
                  friction_trace, lyapunov_curve, lyapunov_spectrum, max_lyapunov,
                  poincare, portrait, regime, simulate, stiffness_trace)
from .dynamics import ContinuationSettings, Regime, classify, power_spectrum
from .model.gear import dead_zone, gear_jac, gear_rhs
from .model import axis, layout
from .model.params import PAPER_X0, GearParams
from .orbits import (Basins, BranchEvent, Orbit, OrbitBranch, Rotation, basins, continuation,
                     forcing_periods, periodic_orbit, rotation_number, rotation_numbers,
                     sweep_carried)

__all__ = ["Basins", "Bifurcation", "BranchEvent", "ContinuationSettings", "GearParams",
           "LyapunovCurve",
           "Orbit", "OrbitBranch", "PAPER_X0", "Regime", "Rotation", "X10",
           "__version__", "axis", "basins", "bifurcation", "bifurcation_and_lyapunov",
           "classify", "contact_growth_rate", "continuation", "dead_zone", "dynamics",
           "forcing_periods", "friction_trace", "gear_jac", "gear_rhs", "layout",
           "lyapunov_curve", "lyapunov_spectrum", "max_lyapunov", "periodic_orbit",
           "poincare", "portrait", "power_spectrum", "regime", "rotation_number",
           "rotation_numbers", "simulate", "stiffness_trace", "sweep_carried"]
