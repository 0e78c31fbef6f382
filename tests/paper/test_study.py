"""The study layer: the case catalogue, the sweep settings, the step rule, the summary
columns and the chaotic fraction, the readings, the fitted axis, on known answers
(synthetic diagrams: nothing here integrates)."""

import dataclasses
from types import SimpleNamespace

import numpy as np
import pytest

from gearmodel.paper import analysis, cases, study
from gearmodel.dynamics import Regime
from gearmodel.model.params import GearParams

P1, P4, P9 = Regime("period-1", 1, 1), Regime("period-n", 4, 4), Regime("period-n", 9, 9)
QP, CH, DV = (Regime("quasi-periodic", 0, 64), Regime("chaotic", 0, 64),
              Regime("diverged", 0, 0))


def _diagram(regimes, omega, lam, omega_ref=100.0, case="synthetic"):
    """A study.Diagram on the grid ``omega`` (w_h*) with the given regimes and exponents;
    a diverged regime marks its frequency diverged."""
    omega = np.asarray(omega, float)
    bif = SimpleNamespace(omega=omega, diverged=np.array([r.label == "diverged"
                                                          for r in regimes]))
    return study.Diagram(case, bif, SimpleNamespace(lam=np.asarray(lam, float)),
                         list(regimes), omega_ref)


# the catalogue ---------------------------------------------------------------------------
def test_cases_are_named_records():
    c = study.CASES["coulomb_t0.054"]
    assert isinstance(c, cases.Case)
    assert c.description == "Coulomb, passage time t = 0.054 (middle of [0.05, 0.0581])"
    assert c.params == GearParams.paper().replace(friction="coulomb", t_pass=0.054)
    assert c.h_max == 0.0054
    base = study.CASES["baseline"]
    assert base.params == GearParams.paper() and base.h_max is None
    assert study.CASES["sigmaF_0.12"].params.sigma_F == 0.12
    assert study.CASES["sigmaF_0.12"].params.perturbed
    with pytest.raises(dataclasses.FrozenInstanceError):
        base.h_max = 0.01


def test_study_reexports_the_catalogue():
    assert study.CASES is cases.CASES and study.MAPS is cases.MAPS
    assert study.settings is cases.settings and study.QUICK is cases.QUICK
    assert study.Settings is cases.Settings and study.Case is cases.Case
    assert study.CHAOS_THRESHOLD == 2e-3


def test_unknown_case_is_a_value_error_naming_the_known_ones():
    for call in (lambda: study.case_params("nope"), lambda: study.step("nope", study.FULL),
                 lambda: study.diagram("nope", study.QUICK), lambda: cases.lookup("nope")):
        with pytest.raises(ValueError, match="unknown case 'nope'; known: baseline, "):
            call()
    assert study.case_params("kw_0.32").k_w == 0.32


def test_settings_kinds_and_overrides():
    assert study.settings() is study.FULL and study.settings(True) is study.QUICK
    assert study.settings(False, "sensitivity") is study.SENS_FULL
    assert study.settings(True, "tpass") is study.TPASS_QUICK
    s = study.settings(True, n_omega=11, n_transient=5, n_points=3, seed=7)
    assert (s.n_omega, s.n_transient, s.n_points, s.seed) == (11, 5, 3, 7)
    assert s.lyap_periods == study.QUICK.lyap_periods and s.h_max == study.QUICK.h_max
    assert s.omegas.size == 11 and s.omegas[0] == 1.0 and s.omegas[-1] == 3.1
    assert study.FULL.coarser(3).n_omega == 351
    with pytest.raises(ValueError, match="kind must be one of main, sensitivity, tpass"):
        study.settings(kind="fine")
    with pytest.raises(ValueError, match="n_omega"):
        study.settings(n_omega=1)
    with pytest.raises(ValueError, match="seed"):
        study.settings(seed=-1)


def test_step_rules():
    full = study.FULL
    # the settings' bound when the case has none
    assert study.step("baseline", full) == 0.05
    assert study.step("baseline", dataclasses.replace(full, h_max=0.01)) == 0.01
    # the case's own bound takes precedence over the settings'
    assert study.step("coulomb_t0.054", full) == 0.0054
    assert study.step("coulomb_t0.054", dataclasses.replace(full, h_max=0.001)) == 0.0054
    # never more than a tenth of the passage time of the parameters run
    p = GearParams.paper().replace(friction="coulomb", t_pass=0.02)
    assert study.step("coulomb", full, p) == pytest.approx(0.002)
    assert study.step("coulomb_t0.0795", full, p) == pytest.approx(0.002)
    # t_pass = 0 (friction synchronous with the mesh): no bound from it
    assert study.step("coulomb", full) == 0.05


# summary and the chaotic fraction ---------------------------------------------------------
def test_chaotic_fraction_leaves_diverged_frequencies_out():
    regs = [P1, CH, CH, QP, DV, DV]
    d = _diagram(regs, np.arange(6.0), [-0.01, 0.05, 0.003, 0.001, np.nan, np.nan])
    # 2 of the 4 finite exponents above 2e-3 (not 2 of 6)
    assert study.chaotic_fraction(d) == 0.5
    assert np.isnan(study.chaotic_fraction(_diagram([DV, DV], [1.0, 2.0], [np.nan] * 2)))
    # exactly at the threshold is not chaos
    assert study.chaotic_fraction(_diagram([QP], [1.0], [study.CHAOS_THRESHOLD])) == 0.0
    # at another threshold (the claims' rules may move it)
    assert study.chaotic_fraction(_diagram([QP], [1.0], [study.CHAOS_THRESHOLD]), 1e-3) == 1.0


def test_summary_columns_on_a_synthetic_diagram():
    w = np.arange(1.0, 2.0, 0.1)          # paper's axis: 100, 110, ..., 190
    regs = [P1, P1, P4, P4, P9, CH, P1, CH, DV, DV]
    lam = [-0.01, -0.01, -0.01, -0.01, -0.01, 0.05, 0.0, 0.04, np.nan, np.nan]
    d = _diagram(regs, w, lam, omega_ref=100.0, case="made-up")
    (row,) = study.summary([d], list(study.SUMMARY_COLUMNS))
    assert row == ("made-up", "120.0", "150.0", "170.0", "0.25", "0.60", 2)
    assert list(study.SUMMARY_COLUMNS) == ["first period-4", "first chaos", "last chaos",
                                           "chaotic fraction", "periodic fraction",
                                           "diverged"]
    # no period-4 orbit, no chaos: the "none" text of the analysis
    quiet = _diagram([P1, P1], [1.0, 2.0], [-0.01, -0.01])
    assert study.summary([quiet], ["first period-4", "first chaos"], names=["q"]) == [
        ("q", analysis.NONE_FOUND, analysis.NONE_FOUND)]
    with pytest.raises(ValueError, match=r"unknown summary column\(s\) \['nope'\]"):
        study.summary([d], ["nope"])
    with pytest.raises(ValueError, match="names must have one entry per diagram"):
        study.summary([d], ["diverged"], names=["a", "b"])


# readings ------------------------------------------------------------------------------
def test_readings_state_every_consequential_reading():
    p = GearParams.paper().replace(k_w=0.3, kw_mode="phase", eta_px=0.7, eta_py=0.8,
                                   eta_gx=0.9, eta_gy=1.2, e_v=0.5, eta_h=1.0,
                                   friction="coulomb", mu0=0.07, t_pass=0.06,
                                   mesh_sign="literal", eccentric="literal",
                                   sampling="nearest")
    text = study.readings(p, study.QUICK, h_max=0.006)
    for bit in ("k_w = 0.3 (phase)", "bearing ratios 0.7/0.8/0.9/1.2", "e_v* = 0.5",
                "mean mesh stiffness 1", "friction coulomb (mu0 = 0.07, t = 0.06)",
                "signs literal, eccentric literal", "nearest sampling",
                "h <= 0.006, 600 transient periods, 32 points, 106 frequencies"):
        assert bit in text, bit
    assert "perturbed" not in text
    base = study.readings(GearParams.paper())
    assert "friction none;" in base and "transient" not in base
    sync = study.readings(GearParams.paper().replace(friction="smoothed"), study.FULL)
    assert "friction smoothed (mu0 = 0.05, synchronous with the mesh)" in sync
    assert "h <= 0.05, 2000 transient periods, 64 points, 1051 frequencies" in sync
    pert = study.readings(study.case_params("sigmaF_0.12"))
    assert "perturbed (held over windows <= 0.05; sd of delta_F* 0.12)" in pert


# the fitted axis -------------------------------------------------------------------------
def test_the_grid_cell_rule_maps_the_first_period_4_cell_and_names_its_fallback():
    w = np.linspace(1.0, 3.0, 21)
    regs = [P1] * 9 + [P4] * 3 + [CH] * 9        # the period-4 window opens at w_h* = 1.9
    ref, w4, source = study.grid_cell_omega_ref(_diagram(regs, w, np.zeros(21)))
    assert w4 == pytest.approx(1.9) and source == study.GRID_CELL
    assert ref * w4 == pytest.approx(163.3)
    # no period-4 cell on the grid: the fallback, and the source says so
    ref, w4, source = study.grid_cell_omega_ref(_diagram([P1] * 21, w, np.zeros(21)), 97.43)
    assert ref == 97.43 and np.isnan(w4) and source == study.FALLBACK


def test_diagram_paper_axis():
    d = _diagram([P1, P1], [1.0, 2.0], [0.0, 0.0], omega_ref=81.65)
    np.testing.assert_array_equal(d.paper_omega, [81.65, 163.3])


# maps ------------------------------------------------------------------------------------
def test_map_settings_and_unknown_map():
    omegas, s, every = study.map_settings(True)
    assert omegas.size == 36 and every == 4 and s.n_transient == 300
    omegas, s, every = study.map_settings(False, n_omega=5, n_points=3)
    assert omegas.size == 5 and every == 1 and s.n_points == 3
    assert set(study.MAPS) == {"k_w", "mu0", "bearing"}
    assert study.MAPS["mu0"].params.friction == "coulomb"
    with pytest.raises(ValueError, match="unknown map 'nope'"):
        study.regime_map("nope")
