"""Periodic orbits of the gear model (gearmodel/orbits/): Floquet against Benettin, the
shooting against the brute-force section, the transitions of the period-1 branch, the
rotation number on the torus, carried sweeps and basins in the hysteresis interval."""

import math

import numpy as np
import pytest

import gearmodel as gm
from gearmodel import dynamics as dyn
from gearmodel import orbits
from gearmodel.model.textbook import linear_rhs

P = gm.GearParams.paper()

#: the transitions of the period-1 branch on omega in [1.2, 2.4] (mesh-period map, 252
#: steps per mesh period at omega = 1.2, every dead-zone boundary split): found by the
#: engine's first gear run, before this module existed
KNOWN = [("grazing", 1.800008), ("fold", 1.805642), ("fold", 1.492743),
         ("neimark-sacker", 1.796644)]
#: stable period-1 orbits reached from the paper's initial state (no clearance opens at
#: 1.1, 1.3, 2.6, 2.9; the mesh one does at 1.6)
STABLE = (1.1, 1.3, 1.6, 2.6, 2.9)


def test_forcing_period_is_the_lcm_of_the_eccentric_tooth_numbers():
    assert orbits.forcing_periods(P) == 30
    assert orbits.forcing_periods(P.replace(z1=20.0, z2=30.0)) == 60
    assert orbits.forcing_periods(P.replace(z1=20.0, rho_g=0.0)) == 20
    assert orbits.forcing_periods(P.replace(rho_p=0.0, rho_g=0.0)) == 1
    with pytest.raises(ValueError, match="z1, z2 must be integers"):
        orbits.forcing_periods(P.replace(z1=30.5))


def test_floquet_exponent_equals_benettins_exponent_on_stable_orbits():
    lam = gm.lyapunov_curve(P, list(STABLE), n_transient=3000, n_periods=6000).lam
    for w, l in zip(STABLE, lam):
        o = gm.periodic_orbit(P, w)
        assert o.converged and o.stable and o.periods == 30, w
        assert o.exponent == pytest.approx(l, rel=0.05), w
        # the per-mesh-period multipliers are 30th roots of the 30-period ones
        np.testing.assert_allclose(o.multipliers_per_mesh_period ** 30, o.multipliers,
                                   rtol=1e-9, atol=1e-14)


@pytest.mark.parametrize("omega", [1.1, 1.6, 2.9])
def test_the_orbit_is_the_brute_force_section_after_a_long_transient(omega):
    # split=False shoots the very map gm.poincare iterates; split=True the same where no
    # clearance is crossed (1.1, 2.9); where the mesh opens (1.6) the unsplit RK4 map
    # (h = T/70) is off by 2.4e-4 (first order across the boundary), the split one not
    pts = gm.poincare(P, omega, 6000, 61)
    o = gm.periodic_orbit(P, omega, split=False)
    assert o.converged and o.stable
    for j in (0, 30, 60):          # t = 0 modulo the forcing period of 30 mesh periods
        np.testing.assert_allclose(pts[j], o.x, rtol=0, atol=1e-8)
    # and not at other mesh periods: the eccentric phase differs there
    assert np.max(np.abs(pts[15] - o.x)) > 1e-7
    split = gm.periodic_orbit(P, omega)
    crosses = np.any((split.extremes[:, 0] < 0) & (split.extremes[:, 1] > 0))
    assert crosses == (omega == 1.6)
    np.testing.assert_allclose(split.x, o.x, rtol=0, atol=1e-3 if crosses else 1e-12)
    if crosses:
        assert np.max(np.abs(split.x - o.x)) > 1e-5


def test_a_stable_exact_branch_is_the_brute_force_section():
    n = 126
    br = gm.continuation(P, 1.1, 1.4, forcing="exact", h_max=2 * math.pi / 1.1 / n)
    assert br.status == "completed" and br.periods == 30 and br.n_steps == n
    assert br.stable.all() and br.events == ()
    for i in np.linspace(0, br.values.size - 1, 4).astype(int):
        w = br.values[i]
        T = 2 * math.pi / w
        pts = gm.poincare(P, w, 6000, 1, h_max=T / (n - 0.5))     # the same n steps
        np.testing.assert_allclose(pts[0], br.x[i], rtol=0, atol=1e-8)


def test_the_transitions_of_the_period1_branch_and_their_step_convergence():
    found = {}
    for n in (126, 252):
        br = gm.continuation(P, 1.2, 2.4, h_max=2 * math.pi / 1.2 / n)
        assert br.status == "completed" and br.n_steps == n
        assert [(e.kind) for e in br.events] == [k for k, _ in KNOWN]
        found[n] = np.array([e.value for e in br.events])
        np.testing.assert_allclose(found[n], [v for _, v in KNOWN], rtol=0, atol=1e-5)
        graze, fold1, fold2, ns = br.events
        assert (graze.surface_name, graze.clearance, graze.extreme) == ("delta = +1",
                                                                        "mesh", "min")
        assert abs(fold1.multipliers[0] - 1) < 1e-6 and abs(fold2.multipliers[0] - 1) < 1e-6
        np.testing.assert_allclose(np.abs(ns.multipliers_per_mesh_period[:2]), 1.0,
                                   atol=1e-8)
    # halving the step moves no event by more than 1e-6 (fourth order with splitting)
    np.testing.assert_allclose(found[126], found[252], rtol=0, atol=1e-6)


def test_continuation_in_a_parameter_other_than_omega():
    # k_w (amplitude reading) adds to the stiffness variation: at omega = 1.3 the orbit
    # stays stable and in contact; the branch is the shooting at the end value
    br = gm.continuation(P, 0.0, 0.2, parameter="k_w", omega=1.3)
    assert br.status == "completed" and br.values[-1] == pytest.approx(0.2)
    assert br.omega == 1.3 and br.stable.all()
    o = gm.periodic_orbit(P.replace(k_w=0.2), 1.3, forcing="mesh", x_guess=br.x[-1])
    np.testing.assert_allclose(br.x[-1], o.x, atol=1e-9)
    br = gm.continuation(P, 1.1, 1.0, parameter="bearing", omega=1.3)
    assert br.status == "completed" and br.values[-1] == pytest.approx(1.0)


@pytest.mark.parametrize("kwargs, message", [
    (dict(parameter="z1", omega=1.0), "parameter must be 'omega' or one of"),
    (dict(parameter="kw_mode", omega=1.0), "parameter must be 'omega' or one of"),
    (dict(parameter="k_w"), "omega must be given"),
    (dict(omega_end=1.0), "omega_end must differ"),
    (dict(forcing="both"), "forcing must be one of"),
    (dict(k=0), "k must be an integer >= 1"),
    (dict(parameter="mu0", omega=1.5, omega_start=-1.0), r"mu0 must be in \[0, 1\]"),
])
def test_continuation_rejects_bad_arguments(kwargs, message):
    args = dict(omega_start=1.0, omega_end=1.2)
    args.update(kwargs)
    with pytest.raises(ValueError, match=message):
        gm.continuation(P, **args)


def test_continuation_takes_its_settings_as_one_value():
    # the engine's defaults but for max_points, and nothing computed before the check
    assert gm.orbits.BRANCH_SETTINGS == gm.ContinuationSettings(max_points=2000)
    assert gm.dynamics.ContinuationSettings is gm.ContinuationSettings
    with pytest.raises(TypeError, match="settings must be a ContinuationSettings"):
        gm.continuation(P, 1.0, 1.2, settings=dict(ds=0.05))


def test_periodic_orbit_rejects_bad_arguments_and_reports_failure_as_a_status():
    with pytest.raises(ValueError, match="h_max must be <= the mesh period"):
        gm.periodic_orbit(P, 1.5, h_max=10.0)
    with pytest.raises(ValueError, match="unperturbed model"):
        gm.periodic_orbit(gm.GearParams.paper_perturbed(), 1.5)
    with pytest.raises(ValueError, match="omega must be > 0"):
        gm.periodic_orbit(P, -1.0)
    o = gm.periodic_orbit(P, 1.5, x_guess=np.full(10, 50.0), max_iter=1)
    assert o.status in ("not converged", "diverged")


def test_rotation_of_a_linear_rotation_is_its_angle():
    # dx/dt = A x, A = [[-0.01, -2], [2, -0.01]]: the time-1 map turns by 2 rad and
    # shrinks by exp(-0.01): 2 / (2 pi) turns per iterate
    A = np.array([-0.01, -2.0, 2.0, -0.01])
    tr = dyn.stroboscopic(linear_rhs, [1.0, 0.0], A, 1.0, 0, 200, 0.01)
    assert orbits.rotation_of(tr.x, np.zeros(2), (0, 1)) == pytest.approx(1 / math.pi,
                                                                           abs=1e-9)
    # the other way round, and a 1:4 locking exactly
    tr = dyn.stroboscopic(linear_rhs, [1.0, 0.0], [0.0, 2.0, -2.0, 0.0], 1.0, 0, 200, 0.01)
    assert orbits.rotation_of(tr.x, [0.0, 0.0], (0, 1)) == pytest.approx(-1 / math.pi,
                                                                         abs=1e-9)
    square = np.array([[1, 0], [0, 1], [-1, 0], [0, -1]] * 10, dtype=float)
    assert orbits.rotation_of(square, [0.0, 0.0], (0, 1)) == 0.25


def test_rotation_number_on_the_torus_is_the_neimark_sacker_angle():
    # just past the Neimark-Sacker point 1.7966 the invariant circle turns by the angle
    # of the critical multiplier per mesh period (0.2645 turns, KNOWN's event)
    br = gm.continuation(P, 1.75, 1.85)
    ns = [e for e in br.events if e.kind == "neimark-sacker"][0]
    angle = abs(np.angle(ns.multipliers_per_mesh_period[0])) / (2 * math.pi)
    r = gm.rotation_number(P, 1.80, n_points=2000)
    assert r.status == "ok" and not r.orbit.stable
    assert r.radius.min() > 1e-3                     # a circle around the orbit
    assert abs(r.rho) == pytest.approx(angle, abs=2e-3)


def test_carried_sweeps_show_the_hysteresis_between_the_folds():
    # up: the lower (full-contact) orbit up to the fold at 1.8056; down: the upper one
    # (contact loss) down to the fold at 1.4927
    w = np.array([1.45, 1.55, 1.65, 1.75])
    up = gm.sweep_carried(P, w, "up", x0=gm.periodic_orbit(P, 1.1).x)
    down = gm.sweep_carried(P, w, "down", x0=gm.periodic_orbit(P, 1.78).x)
    assert up.settings["direction"] == "up" and down.settings["direction"] == "down"
    mid = slice(1, 4)            # inside the hysteresis interval (1.4927, 1.7966)
    gap = np.abs(up.points[mid, -1, 8] - down.points[mid, -1, 8])
    assert np.all(gap > 1e-2)
    # below the lower fold both sweeps end on the same orbit
    assert abs(up.points[0, -1, 8] - down.points[0, -1, 8]) < 1e-3


@pytest.mark.slow
def test_basins_find_the_coexisting_attractors_between_the_folds():
    # at omega = 1.7, inside (1.4927, 1.7966), the lower (full contact) and the upper
    # (mesh opening) period-1 orbits are both stable, and a stable period-4 orbit
    # coexists with them (60 mesh periods, shot below)
    lower = gm.periodic_orbit(P, 1.7, x_guess=gm.periodic_orbit(P, 1.1).x)
    upper = gm.periodic_orbit(P, 1.7)
    assert lower.stable and upper.stable
    assert np.max(np.abs(lower.x - upper.x)) > 1e-2
    b = gm.basins(P, 1.7, (np.linspace(0.5, 1.6, 6), np.linspace(-0.6, 0.6, 6)),
                  x0=lower.x, n_transient=3000)
    assert b.labels.shape == (6, 6) and np.all(b.labels >= 0)
    one = [a for a in b.attractors if a["period"] == 1]
    assert sorted(a["point"][8] for a in one) == pytest.approx(
        sorted([lower.x[8], upper.x[8]]), abs=1e-3)
    assert sorted(a["period"] for a in b.attractors) == [1, 1, 4]
    four = [a for a in b.attractors if a["period"] == 4][0]
    o4 = gm.periodic_orbit(P, 1.7, k=4, x_guess=four["point"])
    assert o4.converged and o4.stable and o4.periods == 60
    # the ensemble lanes and the direct rows give the same labels
    direct = gm.basins(P, 1.7, (b.u, b.v), x0=lower.x, n_transient=3000, engine="direct")
    np.testing.assert_array_equal(direct.labels, b.labels)


def test_rotation_numbers_in_a_batch_equal_each_alone_and_the_direct_path_closely():
    # the brute-force runs share the lanes; a frequency's result does not depend on the
    # batch (bitwise), and on the quasi-periodic circle the lanes agree with the direct
    # path (rounding differences do not grow there)
    w = [1.803, 1.80, 1.805]
    guess = [gm.periodic_orbit(P, x).x for x in w]
    kw = dict(n_transient=1000, n_points=400)
    batch = gm.rotation_numbers(P, w, x_guess=guess, **kw)
    alone = gm.rotation_number(P, w[1], x_guess=guess[1], **kw)
    assert alone.status == "ok"
    assert np.array_equal(batch[1].points, alone.points) and batch[1].rho == alone.rho
    direct = gm.rotation_number(P, w[1], x_guess=guess[1], engine="direct", **kw)
    assert np.max(np.abs(direct.points - alone.points)) < 1e-8
    assert direct.rho == pytest.approx(alone.rho, abs=1e-9)
    assert [r.omega for r in batch] == w
    with pytest.raises(ValueError, match="x_guess"):
        gm.rotation_numbers(P, w, x_guess=[None], **kw)
    with pytest.raises(ValueError, match="omega"):
        gm.rotation_number(P, -1.0)
