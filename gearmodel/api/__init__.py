"""The gear model's analyses: each a function of a :class:`GearParams` and the mesh
frequency ``omega`` (the dimensionless w_h*), built on the generic engine.

Counts of time are in mesh periods T = 2 pi / omega (``n_periods``, ``n_transient``); the
RK4 step is ``h = T / ceil(T / h_max)`` in the default "exact" sampling mode, or ``h_max``
itself in the paper-literal "nearest" mode (``GearParams.sampling``).

By topic (each name is importable from here):

- arguments (:mod:`.arguments`): the checks every analysis shares, and the ``engine`` of
  the sweeps: :data:`ENGINES`, :func:`engine_used`, :func:`sweep_lanes`,
  :func:`gear_params`, :func:`mesh_frequency`, :func:`frequency_grid`,
  :func:`initial_state`, :func:`step`, :func:`steps`, :func:`mesh_steps`,
  :func:`sweep_engine`, :func:`uses_tabulated_lanes`;
- one trajectory (:mod:`.trajectories`): :func:`simulate`, :func:`poincare`,
  :func:`portrait`;
- bifurcation diagrams (:mod:`.diagrams`): :func:`bifurcation`, :class:`Bifurcation`,
  :func:`regime`, :data:`CLASSIFY`, :data:`X10`;
- Lyapunov exponents (:mod:`.lyapunov`): :func:`max_lyapunov`, :func:`lyapunov_curve`,
  :class:`LyapunovCurve`, :func:`bifurcation_and_lyapunov`, :func:`lyapunov_spectrum`,
  :func:`contact_growth_rate`;
- running a sweep (:mod:`.sweeps`): :data:`STOP`, :func:`sweeping`, :func:`row_blocks`,
  :func:`progress_bars`, :func:`bar_disabled`, :data:`BLOCK_STEPS`,
  :data:`ENSEMBLE_BLOCK_FACTOR`;
- forcing laws for plots (:mod:`.traces`): :func:`friction_trace`,
  :func:`stiffness_trace`.
"""

from .arguments import (ENGINES, engine_used, frequency_grid, gear_params, initial_state,
                        mesh_frequency, mesh_steps, step, steps, sweep_engine, sweep_lanes,
                        uses_tabulated_lanes)
from .diagrams import (CHAOS_THRESHOLD, CLASSIFY, DISTINCT_TOL, X10, Bifurcation, bifurcation,
                       distinct_points, regime)
from .lyapunov import (LyapunovCurve, bifurcation_and_lyapunov, contact_growth_rate,
                       lyapunov_curve, lyapunov_spectrum, max_lyapunov)
from .sweeps import (BLOCK_STEPS, ENSEMBLE_BLOCK_FACTOR, STOP, bar_disabled, progress_bars,
                     row_blocks, sweeping)
from .traces import friction_trace, stiffness_trace
from .trajectories import poincare, portrait, simulate

# the names the helpers had before the package split, still used by the services, the
# tests and the benchmarks. BLOCK_STEPS above is a copy for reading: the blocks read
# gearmodel.api.sweeps.BLOCK_STEPS, so set (or monkeypatch) it there.
_params = gear_params
_steps = steps
_lanes = sweep_lanes
_blocks = row_blocks

__all__ = ["BLOCK_STEPS", "Bifurcation", "CHAOS_THRESHOLD", "CLASSIFY", "DISTINCT_TOL", "ENGINES", "ENSEMBLE_BLOCK_FACTOR",
           "LyapunovCurve", "STOP", "X10", "bar_disabled", "bifurcation",
           "bifurcation_and_lyapunov", "contact_growth_rate", "distinct_points", "engine_used", "frequency_grid",
           "friction_trace", "gear_params", "initial_state", "lyapunov_curve", "lyapunov_spectrum",
           "max_lyapunov", "mesh_frequency", "mesh_steps", "poincare", "portrait", "progress_bars",
           "regime", "row_blocks", "simulate", "step", "steps", "stiffness_trace", "sweep_engine",
           "sweep_lanes", "sweeping", "uses_tabulated_lanes"]
