"""gearmodel: the 6-DOF braiding-machine gear model of Zhang et al. on a generic, verified
numba dynamics engine.

>>> import gearmodel as gm
>>> p = gm.GearParams.paper()                       # .replace(k_w=0.248, friction="coulomb")
>>> pts = gm.poincare(p, 1.5, 200, 50)              # (50, 10) stroboscopic samples

The package is layered; each folder imports only the ones below it (checked by
import-linter, ``pyproject.toml``)::

    cli.py       the command line
    book/        the book's support: study, claims, figures, plotting, chapter reruns
    services/    the results store and cached analyses, regime maps, the dask runner
    orbits.py    periodic orbits of the gear model: shooting, continuation, basins
    api.py       the public analyses of the gear model (re-exported here)
    model/       the systems: the gear model (params, layout, gear, ...) and textbook ones
    dynamics/    the generic engine: any numba right-hand side

The modules of the flat layout before this one stay importable by their old names
(``from gearmodel import study``, ``gm.maps``) through :func:`__getattr__`.
"""

import importlib

from . import dynamics
from ._version import __version__
from .api import (X10, Bifurcation, LyapunovCurve, bifurcation,
                  bifurcation_and_lyapunov, contact_growth_rate,
                  friction_trace, lyapunov_curve, lyapunov_spectrum, max_lyapunov,
                  poincare, portrait, regime, simulate, stiffness_trace)
from .dynamics import Regime, classify, power_spectrum
from .model.gear import dead_zone, gear_jac, gear_rhs
from .model import axis, layout
from .model.params import PAPER_X0, GearParams
from .orbits import (Basins, BranchEvent, Orbit, OrbitBranch, Rotation, basins, continuation,
                     forcing_periods, periodic_orbit, rotation_number, rotation_numbers,
                     sweep_carried)

#: module names of the flat layout -> their module now (imported on first use)
_MOVED = {"_validate": "dynamics.checks", "params": "model.params", "layout": "model.layout",
          "gear": "model.gear", "perturbation": "model.perturbation", "axis": "model.axis",
          "ensemble": "model.ensemble", "textbook": "model.textbook",
          "cache": "services.cache", "maps": "services.maps",
          "distributed": "services.distributed", "study": "book.study",
          "claims": "book.claims", "figures": "book.figures", "plotting": "book.plotting",
          "schematics": "book.schematics", "analysis": "book.analysis",
          "perturbation_study": "book.perturbation_study", "chapters": "book.chapters"}


def __getattr__(name):
    """Returns the module ``name`` of the former flat layout (PEP 562), so that
    ``from gearmodel import maps`` and ``gm.textbook`` keep working."""
    if name in _MOVED:
        return importlib.import_module(f"{__name__}.{_MOVED[name]}")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__all__ = ["Basins", "Bifurcation", "BranchEvent", "GearParams", "LyapunovCurve",
           "Orbit", "OrbitBranch", "PAPER_X0", "Regime", "Rotation", "X10",
           "__version__", "axis", "basins", "bifurcation", "bifurcation_and_lyapunov",
           "classify", "contact_growth_rate", "continuation", "dead_zone", "dynamics",
           "forcing_periods", "friction_trace", "gear_jac", "gear_rhs", "layout",
           "lyapunov_curve", "lyapunov_spectrum", "max_lyapunov", "periodic_orbit",
           "poincare", "portrait", "power_spectrum", "regime", "rotation_number",
           "rotation_numbers", "simulate", "stiffness_trace", "sweep_carried"]
