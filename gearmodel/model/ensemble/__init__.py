"""Ensemble sweeps of the gear model: lanes of mesh frequencies advanced in lock-step with
the forcing read from tables.

Method. With the step ``h_j = T_j / N_j`` of frequency ``w_j`` (``T_j = 2 pi / w_j``, the
same ``N_j = ceil(T_j / h_max)`` as the direct path), the RK4 stage times ``t = q h_j / 2``
put the mesh phase at ``theta = w_j t = pi q / N_j``: the stiffness ratio, the friction
coefficient (when synchronous with the mesh), the transmission-error sine and the
eccentric sines/cosines are functions of the integer q alone. They are tabulated once per
distinct N (2N rows; the eccentric angle ``theta / z = 2 pi u / z + pi q' / (N z)``, u the
number of whole mesh periods mod z, from a z-row coarse table and a 2N-row fine one by the
addition theorem) and only the factor ``w_j^2`` differs per lane. Frequencies sorted by N
fill blocks of :data:`LANES` lanes stored structure-of-arrays in flat buffers (component j
of lane l at j LANES + l); each lane keeps its own N, phase index and schedule, so a
block may mix frequencies of different N (a coarse grid has one N per frequency) and runs
until its slowest lane is done; the plan fills whole blocks with one N where it can.
The forcing of each half-step is gathered lane by lane once (a step's last stage is the
next step's first), a step ahead, into a ring of six half-step slots; a block whose lanes
share one N gathers it once for all of them. The right-hand side and the RK4 update run
over the lanes with no branches (dead zones are selects) and no calls, and LLVM
vectorises them, with 512-bit vectors on AVX-512 processors
(:func:`gearmodel.dynamics.prefer_wide_vectors`) over 64-byte aligned buffers that the
kernels declare free of aliasing (:func:`gearmodel.dynamics.restrict_arrays`), each lane
loop one vector iteration (a trip count bounded by :data:`LANES`, lanes outer and
components inner). Friction
with its own passage time is evaluated per lane from the lane's time, at every stage, as
the direct path does. Blocks, sorted by cost, run on Python threads over nogil
kernels. This is the CPU analogue of the ensemble kernels of GPU ODE solvers (Utkarsh et
al. 2024, DiffEqGPU).

Differences from the direct path (:func:`gearmodel.bifurcation`): the phase is exact
(``pi q / N``) instead of the rounded ``w * (i h)``, the eccentric terms come from the
addition theorem, and no FMA contraction is used (so a lane's arithmetic does not depend
on its position in a vectorised loop). Results are therefore equal to the direct path to
rounding (tests and bench/ measure it), and bitwise independent of the block fill and the
thread count. Requires an unperturbed model, integer tooth numbers and "exact" sampling;
:func:`supported` says why not otherwise, and the API runs every other model on
:mod:`gearmodel.model.perturbed_lanes` (the forcing evaluated per lane).

Modules, from the bottom up: :mod:`~gearmodel.model.ensemble.lanes` (the number of lanes,
the flat buffers and the arithmetic both lane engines share),
:mod:`~gearmodel.model.ensemble.layout` (the rows of the tabulated lanes' buffers),
:mod:`~gearmodel.model.ensemble.forcing` (which models the tables run, the tables, the
gather of the forcing into its ring), :mod:`~gearmodel.model.ensemble.step` (the
constant vector and the RK4 step over the lanes), :mod:`~gearmodel.model.ensemble.plan`
(the frequency grid partitioned into blocks) and :mod:`~gearmodel.model.ensemble.sweeps`
(the block kernels and :func:`section`, :func:`max_lyapunov`, :func:`diagram`).
"""

from .forcing import supported
from .lanes import LANES
from .plan import Plan
from .step import constants
from .sweeps import diagram, max_lyapunov, section

__all__ = ["LANES", "Plan", "constants", "diagram", "max_lyapunov", "section", "supported"]
