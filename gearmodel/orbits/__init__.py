"""Periodic orbits of the gear model, on the engine's Floquet tools
(:mod:`gearmodel.dynamics`), by topic:

- the periodic system (:mod:`.forcing`): :func:`forcing_periods`, :func:`switching_surfaces`
  and :data:`SURFACES`, :func:`per_mesh_period`;
- one orbit (:mod:`.shooting`): :class:`Orbit`, :func:`periodic_orbit`;
- branches (:mod:`.branches`): :class:`OrbitBranch`, :class:`BranchEvent`,
  :func:`continuation` and its default settings :data:`BRANCH_SETTINGS`;
- rotation numbers (:mod:`.rotation`): :class:`Rotation`, :func:`rotation_of`,
  :func:`rotation_number`, :func:`rotation_numbers`;
- carried sweeps (:mod:`.carried`): :func:`sweep_carried`;
- basins of attraction (:mod:`.basins`): :class:`Basins`, :func:`basins`.
"""

from .basins import Basins, basins
from .branches import BRANCH_SETTINGS, CONTINUABLE, BranchEvent, OrbitBranch, continuation
from .carried import DIRECTIONS, sweep_carried
from .forcing import (CLEARANCES, FORCING, SURFACES, forcing_periods, per_mesh_period,
                      switching_surfaces)
from .rotation import Rotation, rotation_number, rotation_numbers, rotation_of
from .shooting import Orbit, periodic_orbit

__all__ = ["BRANCH_SETTINGS", "Basins", "BranchEvent", "CLEARANCES", "CONTINUABLE",
           "DIRECTIONS", "FORCING", "Orbit", "OrbitBranch", "Rotation", "SURFACES", "basins",
           "continuation", "forcing_periods", "per_mesh_period", "periodic_orbit",
           "rotation_number", "rotation_numbers", "rotation_of", "sweep_carried",
           "switching_surfaces"]
