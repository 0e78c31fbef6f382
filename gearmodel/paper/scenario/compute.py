"""The computation of chapter 10's bifurcation scenario: its resolution
(:class:`Settings`), its result (:class:`Scenario`) and :func:`compute`, and the
continued period-1 branches of the other chapters' cases (:func:`case_branches`).
Everything is computed with :mod:`gearmodel.orbits` and served from the results cache
(:mod:`gearmodel.services.cache`)."""

from dataclasses import dataclass

import numpy as np

from ...services import cache
from .. import study
from ..axis import basin_branches
from ..cases import SCENARIO_FULL as FULL  # noqa: F401  (re-exported)
from ..cases import SCENARIO_QUICK as QUICK  # noqa: F401
from ..cases import ScenarioSettings as Settings  # noqa: F401
from ..cases import scenario_settings as settings  # noqa: F401
from .locking import lock_scan_omegas
from .refine import refine_window, refined
from .rotations import rotation_scan
from .transitions import branch_rows




@dataclass(frozen=True)
class Scenario:
    """:func:`compute`'s result: the period-1 ``branch`` (an
    :class:`gearmodel.orbits.OrbitBranch`), the ``extra`` branches (tuple of
    OrbitBranch: each extra attractor of the basin picture continued down and up),
    the carried sweeps ``up`` and ``down`` (:class:`gearmodel.Bifurcation`), the
    ``basins`` (:class:`gearmodel.orbits.Basins`) at ``omega_basins``, the
    ``rotations`` (tuple of :class:`gearmodel.orbits.Rotation`) and the ``params``."""
    branch: object
    extra: tuple
    up: object
    down: object
    basins: object
    omega_basins: float
    rotations: tuple
    params: object
    lock_scan: tuple = ()
    regain: object = None


def compute(p, s, w_min=1.0, w_max=3.1, omega_basins=1.7):
    """Returns the :class:`Scenario` of the model ``p`` on [w_min, w_max].

    Method: the period-1 branch is continued from ``w_min`` to ``w_max``
    (:func:`gearmodel.continuation`, the mesh-period map); the basins at
    ``omega_basins`` (:func:`gearmodel.basins` on the (delta, delta') plane, the other
    components those of the period-1 orbit continued from ``w_min``); every attractor of
    period > 1 found there is continued with its period ``s.span`` down and up; the
    carried sweeps (:func:`gearmodel.sweep_carried`) run over ``s.n_omega`` frequencies
    from the paper's initial state; the rotation numbers
    (:func:`gearmodel.rotation_numbers`) at ``s.rotation_omegas``: the period-1 orbit
    is shot from the branch's last pass through each frequency (:func:`last_pass`) and
    the run starts :data:`OFFSET` off it in delta (on the torus born at the
    Neimark-Sacker point, not on whatever the paper's initial state reaches); the same
    at the frequencies of the locking scan (:func:`lock_scan_omegas`); the branch is
    continued again with small steps over its step that holds the last
    Neimark–Sacker point (:func:`~.refine.refined`). Every
    one of these is served from the results cache when stored
    (:mod:`gearmodel.services.cache`: keyed by the parameters, the settings and the
    code version), so a warm rebuild recomputes none of them.

    Parameters
    ----------
    p : GearParams
        The unperturbed model.
    s : Settings
        The resolution (:func:`settings`).
    w_min, w_max : float
        The frequency range (w_h*; default the book's 1.0 - 3.1).
    omega_basins : float
        The frequency of the basin picture (default 1.7, between the folds).

    Returns
    -------
    Scenario
    """
    branch = cache.continuation(p, w_min, w_max)
    b, extra = basin_branches(p, s, w_min, omega_basins, w_max)
    omegas = np.linspace(w_min, w_max, s.n_omega)
    up = cache.sweep_carried(p, omegas, "up", n_transient=s.n_transient,
                              n_points=s.n_points)
    down = cache.sweep_carried(p, omegas, "down", n_transient=s.n_transient,
                                n_points=s.n_points)
    rot = rotation_scan(p, branch, s.rotation_omegas, s)
    scan = rotation_scan(p, branch, lock_scan_omegas(branch, s), s)
    ns = [e.value for e in branch.events if e.kind == "neimark-sacker"]
    window = refine_window(branch, max(ns)) if ns else None
    fine = refined(p, branch, window[0], window[1] + 0.01) if window else None
    return Scenario(branch, tuple(extra), up, down, b, float(omega_basins), rot, p, scan,
                    fine)


def case_branches(cases, quick, omega_ref):
    """Returns ``(panels, rows)`` for the figure and table of the redrawn cases: for each
    ``(case, figure)`` of ``cases``, the brute-force diagram of the study case with its
    continued period-1 branch over w_h* 1.0-3.1 (:func:`gearmodel.orbits.continuation`), and the branch's
    transitions.

    Parameters
    ----------
    cases : sequence of (str, str)
        Study case names (:data:`gearmodel.paper.cases.CASES`) and the paper's figure each
        redraws.
    quick : bool
        The book's reduced resolution for the diagrams.
    omega_ref : float
        The paper's axis scale.

    Returns
    -------
    panels : list of (str, Bifurcation, OrbitBranch, GearParams)
        For :func:`cases_figure`.
    rows : dict
        Case name -> the branch's rows (:func:`branch_rows`).
    """
    panels, case_rows = [], {}
    for case, fig_no in cases:
        pc = study.case_params(case)
        brc = cache.continuation(pc, 1.0, 3.1)
        dc = study.diagram(case, study.settings(quick), lyapunov=False)
        panels.append((f"figure {fig_no}: {study.CASES[case].description}", dc.bif, brc, pc))
        case_rows[case] = branch_rows(brc, omega_ref)
    return panels, case_rows
