"""What the chapters print, on known answers: synthetic diagrams and results (nothing here
integrates), each text written out in full."""

from types import SimpleNamespace

import numpy as np

from gearmodel.dynamics import Regime
from gearmodel.model.params import GearParams
from gearmodel.paper import captions, maps, study, summaries
from gearmodel.paper import perturbation as ps
from gearmodel.paper import perturbation_text as ptext
from gearmodel.paper import verification as ver
from gearmodel.paper import verification_text as vtext

P1, P4 = Regime("period-1", 1, 1), Regime("period-n", 4, 4)
CH, DV = Regime("chaotic", 0, 64), Regime("diverged", 0, 0)


def _diagram(regimes, lam, case="made-up", amplitude=0.5):
    """Six frequencies w_h* 1.0-1.5 on the paper's axis 100-150; x10 = +-amplitude at the
    section, NaN where the regime is diverged."""
    omega = np.linspace(1.0, 1.5, len(regimes))
    bad = np.array([r.label == "diverged" for r in regimes])
    points = np.zeros((len(regimes), 2, 10))
    points[:, 0, 9], points[:, 1, 9] = amplitude, -amplitude
    points[bad] = np.nan
    bif = SimpleNamespace(omega=omega, diverged=bad, points=points,
                          regimes=lambda: list(regimes))
    return study.Diagram(case, bif, SimpleNamespace(lam=np.asarray(lam, float)),
                         list(regimes), 100.0)


D = _diagram([P1, P1, CH, P4, CH, DV], [-0.01, -0.01, 0.05, -0.02, 0.03, np.nan])
QUIET = _diagram([P1] * 6, [-0.01] * 6, case="quiet", amplitude=2.0)


def test_parameter_rows_are_the_fields_with_their_names_as_code():
    rows = summaries.parameter_rows()
    assert len(rows) == len(GearParams.describe())
    r = next(row for row in rows if row[0] == "`k_w`")
    assert r[1] == 0.0 and len(r) == 5


def test_rows_text_writes_cells_as_print_does():
    assert summaries.rows_text([("a", 1, "x y"), ("b", 2.5, None)]) == "a 1 x y\nb 2.5 None"


def test_axis_text():
    assert summaries.axis_text(98.7654, 1.6543, 97.5) == (
        "omega_ref = 98.7654: the located fold where the period-4 orbit is born, "
        "w_h* = 1.653413, mapped onto the paper's 163.3\n"
        "first period-4 grid cell of this diagram at w_h* = 1.654 (paper axis 163.4)\n"
        "default GearParams.omega_ref = 97.5000")
    assert "w_h* = none in the range (paper axis none in the range)" in \
        summaries.axis_text(98.0, float("nan"), 97.5)


def test_segments_baseline_band_and_regimes():
    assert summaries.segment_rows(D) == [("100.0", "110.0", "period-1"),
                                         ("120.0", "120.0", "chaotic"),
                                         ("130.0", "130.0", "period-4"),
                                         ("140.0", "140.0", "chaotic"),
                                         ("150.0", "150.0", "diverged")]
    assert summaries.baseline_text(D) == (
        "first and last chaotic frequency: w = 120.0, 140.0\n"
        "onset of sustained chaos: w = none in the range\n"
        "diverged frequencies: 1 of 6")
    assert summaries.band_text(D) == "chaos from w = 120.0 to 140.0; diverged 1"
    assert summaries.band_text(QUIET) == \
        "chaos from w = none in the range to none in the range; diverged 0"
    assert summaries.regimes_text(D, (101, 139)) == (
        "w = 101: period-1        lambda = -0.0100\n"
        "w = 139: chaotic         lambda = +0.0300")


def test_amplitude_and_chaos_texts():
    assert summaries.amplitude_text([("k_w = 0", D), ("k_w = 0.3", QUIET)]) == (
        "k_w = 0    max|x10| = 0.500  chaos from w = 120.0 to 140.0  lambda > threshold "
        "at 40% of the grid; diverged 1\n"
        "k_w = 0.3  max|x10| = 2.000  chaos from w = none in the range to none in the "
        "range  lambda > threshold at 0% of the grid; diverged 0")
    assert summaries.chaos_text([("t = 0.05", D)]) == \
        "t = 0.05: chaos from w = 120.0 to 140.0, lambda > threshold at 40% of the grid"


def test_period1_and_divergence():
    assert summaries.period1_share([P1, CH, P1, P4]) == 0.5
    assert summaries.period1_text([("exact", D), ("nearest", QUIET)]) == (
        "exact    period-1 at 33% of the grid\n"
        "nearest  period-1 at 100% of the grid")
    gone = _diagram([DV, DV], [np.nan, np.nan], case="gone")
    assert summaries.divergence_rows([D, QUIET, gone]) == [
        ("made-up", 6, 1, "0.50"), ("quiet", 6, 0, "2.00"), ("gone", 2, 2, "-")]


def test_growth_text_asks_the_baseline_with_each_sign(monkeypatch):
    seen = []
    monkeypatch.setattr(summaries.api, "contact_growth_rate",
                        lambda p, w: seen.append((p.mesh_sign, w)) or
                        (-0.0012 if p.mesh_sign == "corrected" else 0.25))
    assert summaries.growth_text(1.5) == (
        "mesh_sign = 'corrected': growth rate in contact -0.0012 per unit time\n"
        "mesh_sign = 'literal': growth rate in contact +0.2500 per unit time")
    assert seen == [("corrected", 1.5), ("literal", 1.5)]


def test_claims_of_one_law():
    vs = [SimpleNamespace(id=i) for i in ("C1", "S1", "C2", "S3")]
    assert [v.id for v in summaries.claims_of(vs, "S")] == ["S1", "S3"]


def test_diagrams_and_descriptions(monkeypatch):
    seen = []
    monkeypatch.setattr(study, "diagram", lambda c, s, omega_ref=None, params=None:
                        seen.append((c, s.n_omega, omega_ref, params)) or c)
    p = GearParams.paper()
    assert study.diagrams(["baseline", "nearest"], study.QUICK, omega_ref=90.0) == \
        ["baseline", "nearest"]
    study.diagrams(["baseline", "nearest"], (study.QUICK, study.SENS_QUICK), 90.0, (p, None))
    assert seen == [("baseline", 106, 90.0, None), ("nearest", 106, 90.0, None),
                    ("baseline", 106, 90.0, p), ("nearest", 71, 90.0, None)]
    assert study.descriptions(["bearing_0.8", "ev_0.5"]) == [
        "bearing stiffness ratio 0.8", "e_v* = 0.5 (= e_v / b_c)"]


# chapter 5 -------------------------------------------------------------------------------
def test_perturbation_texts():
    rows = [dict(w_paper=110.0, regime="period-1", shift=0.01234),
            dict(w_paper=285.0, regime="diverged", shift=np.inf)]
    assert ptext.sections_text(rows) == (
        "w = 110: period-1        perturbed points lie 0.012 of the orbit size from the "
        "clean section\n"
        "w = 285: diverged        perturbed points lie inf of the orbit size from the "
        "clean section")
    sp = dict(peaks_clean=[0.159, 0.318], peaks_perturbed=[0.159, 1.0], fluct_clean=0.123,
              fluct_perturbed=0.456)
    assert ptext.spectra_text(sp) == ("peaks without perturbation: [0.159, 0.318]\n"
                                   "peaks with perturbation:    [0.159, 1.0]\n"
                                   "fluctuation of log10 PSD: 0.12 without, 0.46 with "
                                   "perturbation")
    assert ptext.noisy_titles((0.02, 0.1)) == ["Figure 47: delta_F* ~ N(0, 0.02^2)",
                                            "Figure 48: delta_F* ~ N(0, 0.1^2)"]
    assert [p.sigma_F for p in ps.noisy_params((0.02, 0.1))] == [0.02, 0.1]


def test_noisy_diagrams_raise_the_load_perturbation(monkeypatch):
    seen = []
    monkeypatch.setattr(study, "diagram", lambda c, s, lyapunov, omega_ref, params:
                        seen.append((c, lyapunov, omega_ref, params.sigma_F)) or c)
    assert ps.noisy_diagrams(study.QUICK, 90.0, (0.02, 0.1)) == ["sigmaF_0.01", "sigmaF_0.12"]
    assert seen == [("sigmaF_0.01", False, 90.0, 0.02), ("sigmaF_0.12", False, 90.0, 0.1)]


def test_structure_text_names_each_case_by_its_sd(monkeypatch):
    seen = []
    monkeypatch.setattr(ps, "structure", lambda quick, case, p, seed:
                        seen.append((case, p.sigma_F, seed)) or 0.1234)
    assert ptext.structure_text(True, (0.02, 0.1), 7) == (
        "sigmaF_0.02: noise spread / structure size = 0.123\n"
        "sigmaF_0.1: noise spread / structure size = 0.123")
    assert seen == [("sigmaF_0.01", 0.02, 7), ("sigmaF_0.12", 0.1, 7)]


# chapter 7 -------------------------------------------------------------------------------
def test_verification_texts():
    rows = [("on the orbit", np.array([1.2e-5, 8e-7]), np.array([3.9])),
            ("from the paper's x0", np.array([1e-3, 2.5e-4]), np.array([2.0]))]
    assert vtext.convergence_text(rows, "split steps, ") == (
        "split steps, on the orbit           errors 1.2e-05 8.0e-07  orders 3.9\n"
        "split steps, from the paper's x0    errors 1.0e-03 2.5e-04  orders 2.0")
    assert vtext.textbook_text(0.9051, np.array([0.906, 0.0001, -14.57]),
                             np.array([-0.5, -1.0, -2.0]), -0.0012) == (
        "Lorenz, Benettin: lambda_1 = 0.905 (published 0.906)\n"
        "Lorenz, QR: 0.906 0.000 -14.57, sum -13.664 (exact -13.667)\n"
        "linear system: -0.500 -1.000 -2.000 (exact -0.500 -1.000 -2.000)\n"
        "Lorenz rho = 20: lambda_max = -0.001 (<= 0)")
    assert vtext.textbook_text(0.9051, np.array([0.906, 0.0001, -14.57]),
                             np.array([-0.5, -1.0, -2.0]), -0.0012, 0.0021).startswith(
        "Lorenz, Benettin: lambda_1 = 0.905 ± 0.002 (published 0.906)\n")
    cmp = dict(n=351, status_equal=True, labels_differ=2, periodic=200, same=198,
               max_point_diff=1e-12, max_lam_diff=3e-9, others=[(1.5, 4, 1e-6, -0.01, -0.012)])
    assert vtext.engine_text(cmp, 100.0) == (
        "351 frequencies, statuses equal: True; regime labels that differ: 2\n"
        "periodic (direct path): 200; section points equal within 1e-8 (relative) at 198, "
        "largest difference there 1e-12, largest exponent difference 3e-09\n"
        "  w = 150.0: period-4, points differ by 1.0e-06; lambda -0.0100 (direct) vs "
        "-0.0120 (ensemble)")
    assert vtext.perturbed_engine_text(dict(n=117, status_equal=False, same=30,
                                          spread=(0.01234, 0.01299))) == (
        "117 frequencies, statuses equal: False; section points equal within 1e-8 "
        "(relative) at 30\n"
        "median spread of x10 at the section: 0.0123 (direct) vs 0.0130 (ensemble)")
    assert vtext.exponent_text(dict(periodic=7, periodic_negative=6, aperiodic=3,
                                  aperiodic_chaotic=2), 2e-3) == (
        "periodic frequencies: 7, of which lambda < 0: 6\n"
        "aperiodic frequencies: 3, of which lambda > 0.002: 2")


def test_convergence_rows_run_each_start(monkeypatch):
    monkeypatch.setattr(ver, "step_convergence", lambda p, w, x0: ("e", x0))
    monkeypatch.setattr(ver, "split_step_convergence", lambda p, w, x0: ("s", x0))
    starts = (("a", 1), ("b", 2))
    assert ver.convergence_rows(None, 1.2, starts) == [("a", "e", 1), ("b", "e", 2)]
    assert ver.convergence_rows(None, 1.2, starts, split=True) == [("a", "s", 1),
                                                                   ("b", "s", 2)]


# chapter 9 -------------------------------------------------------------------------------
def test_regime_maps_computes_every_map_at_one_resolution(monkeypatch):
    seen = []
    monkeypatch.setattr(study, "regime_map", lambda name, quick, scheduler, **res:
                        seen.append((name, quick, scheduler, res)) or name.upper())
    assert maps.regime_maps(True, "serial", n_omega=11) == {"k_w": "K_W", "mu0": "MU0",
                                                           "bearing": "BEARING"}
    res = dict(n_omega=11, n_transient=None, n_points=None)
    assert seen == [(n, True, "serial", res) for n in ("k_w", "mu0", "bearing")]


def test_map_settings_text_and_onsets():
    omegas, s, _ = study.map_settings(True)
    assert maps.settings_text(omegas, s) == (
        "36 frequencies w_h* = 1–3.1; 300 transient periods, 24 section points; exponent "
        "over 200 periods after 100; chaos when lambda > 0.002")
    from gearmodel.dynamics.classify import REGIMES
    from gearmodel.services.maps import RegimeMap
    ch, p1 = REGIMES.index("chaotic"), REGIMES.index("period-1")
    code = np.array([[p1] * 10 + [ch] * 11, [p1] * 21])
    m = RegimeMap("k_w", np.array([0.0, 0.4]), np.linspace(1.0, 3.0, 21), code,
                  np.zeros_like(code), np.zeros(code.shape), np.zeros(code.shape), {}, {})
    chaos, div = maps.onsets({"k_w": m}, np.linspace(1.0, 3.0, 21), 100.0)["k_w"]
    assert chaos[0] == 200.0 and np.isnan(chaos[1]) and np.isnan(div).all()


# --------------------------------------------------------------------------------------
# Captions and the sentences that open chapters 0-4: each fact's sentence changes with it

GONE = _diagram([DV] * 6, [np.nan] * 6, case="gone")
SETTINGS = SimpleNamespace(h_max=0.05, n_transient=10, n_points=4, n_omega=6)


def test_model_opening_counts_parameters_and_readings():
    from gearmodel.paper import model_readings as mr
    assert summaries.model_opening([1, 2, 3], mr.READINGS[:2]) == (
        "The model has 3 parameters ({numref}`tab-model-parameters`). The paper's gaps and "
        "typos are read in 2 readings of the model notes, and this implementation makes 0 "
        "choices on top ({numref}`tab-model-readings`); 1 of these 2 have a switch that "
        "runs the alternative.")
    n = len(mr.READINGS)
    switch = sum(r.switch != "—" for r in mr.READINGS)
    assert summaries.model_opening(list(range(50))) == (
        "The model has 50 parameters ({numref}`tab-model-parameters`). The paper's gaps and "
        f"typos are read in 24 readings of the model notes, and this implementation makes "
        f"{n - 24} choices on top ({{numref}}`tab-model-readings`); {switch} of these {n} "
        "have a switch that runs the alternative.")


def test_baseline_opening_follows_axis_chaos_and_divergence():
    assert summaries.baseline_opening(D, 98.0, 1.2, [("x", D), ("signs as printed", GONE)]) == (
        "On the paper's axis w = 98.00 w_h* the first period-4 orbit of this run is at "
        "w = 117.6. Without perturbation the model is chaotic between w = 120.0 and 140.0, "
        "without sustained chaos, and diverges at 1 of 6 frequencies. Of the readings "
        "changed one at a time, signs as printed diverges at every frequency.")
    assert summaries.baseline_opening(QUIET, 97.0, np.nan, [("x", D)]) == (
        "On the paper's axis w = 97.00 w_h* this run has no period-4 orbit on the grid. "
        "Without perturbation the model finds no chaos on the grid and diverges at 0 of 6 "
        "frequencies. No reading changed one at a time diverges at every frequency.")


def test_temperature_opening_follows_the_chaotic_fractions():
    assert summaries.temperature_opening("amplitude", [("k_w = 0", D), ("k_w = 0.3", QUIET)],
                                         [("k_w = 0.3", D)]) == (
        "With $k_w$ read as an amplitude, the maximal exponent is above the chaos threshold "
        "over 40% of the grid at k_w = 0 and 0% of the grid at k_w = 0.3. Read as a phase "
        "(the literal formula), k_w = 0.3 gives 40%.")
    assert summaries.temperature_opening("phase", [("k_w = 0", QUIET)],
                                         [("k_w = 0.3", QUIET), ("k_w = 0.4", D)]) == (
        "With $k_w$ read as a phase, the maximal exponent is above the chaos threshold over "
        "0% of the grid at k_w = 0. Read as a phase (the literal formula), k_w = 0.3 gives "
        "0% and k_w = 0.4 gives 40%.")


def test_friction_opening_follows_law_band_and_readings():
    coulomb = GearParams.paper(friction="coulomb")
    smoothed = GearParams.paper(friction="smoothed", kappa=60.0, t_pass=0.06)
    assert summaries.friction_opening(coulomb, D, [("t = 0.054", QUIET)]) == (
        "With Coulomb friction (mu0 = 0.05, synchronous with the mesh) the model is chaotic "
        "between w = 120.0 and 140.0 (the exponent above the chaos threshold over 40% of "
        "the grid) and diverges at 1 of 6 frequencies. Under other readings that share is "
        "0% with t = 0.054.")
    assert summaries.friction_opening(smoothed, QUIET, iter([("t = 0.054", D),
                                                             ("mu0 = 0.991", QUIET)])) == (
        "With smoothed Coulomb friction (mu0 = 0.05, kappa = 60, passage time t = 0.06) the "
        "model finds no chaos on the grid (the exponent above the chaos threshold over 0% "
        "of the grid) and diverges at 0 of 6 frequencies. Under other readings that share "
        "is 40% with t = 0.054 and 0% with mu0 = 0.991.")


def test_segments_summary():
    assert summaries.segments_summary(D, 3) == (
        "The 6 frequencies of the grid form 5 intervals of equal regime (the first 3 "
        "listed); over the grid: period-1 33%, chaotic 33%, period-4 17%, diverged 17% "
        "(of 6).")
    assert summaries.segments_summary(QUIET, 60) == (
        "The 6 frequencies of the grid form 1 interval of equal regime (all listed); over "
        "the grid: period-1 100% (of 6).")


def test_captions():
    coulomb = GearParams.paper(friction="coulomb")
    assert captions.paper_caption(6, "text") == "The paper's figure 6: text"
    assert captions.regime_words(P4, "ok") == "period-4"
    assert captions.regime_words(DV, "diverged (bound)") == "the run diverged"
    assert captions.friction_law_caption(21, coulomb, "") == (
        "The paper's figure 21: Coulomb friction coefficient (eq. 6), mu0 = 0.05, at w = "
        "200: positive over the approach, negative after the pitch point.")
    # the approach is (alpha_C - alpha_A) / (alpha_D - alpha_A) of the base pitch
    share = (coulomb.alpha_C - coulomb.alpha_A) / (coulomb.alpha_D - coulomb.alpha_A)
    assert f"({100 * share:.1f} % of the base pitch)" in captions.friction_law_caption(
        21, coulomb, "", 97.4)
    assert captions.friction_law_caption(
        31, GearParams.paper(friction="smoothed"), " (the paper's figure: kappa = 50)") == (
        "The paper's figure 31: Smoothed Coulomb friction coefficient (eq. 7), mu0 = 0.05, "
        "R_p = 0.06, sigma = 1.6, at w = 200 (the paper's figure: kappa = 50); larger kappa "
        "tends to the Coulomb law.")
    readings = study.readings(coulomb, SETTINGS)
    assert captions.diagram_caption(22, "Coulomb friction", coulomb, SETTINGS) == (
        "The paper's figure 22: Bifurcation diagram of $x_{10}$ (a) and maximal exponent (b) "
        "with Coulomb friction. Readings: " + readings)
    assert readings.endswith("h <= 0.05, 10 transient periods, 4 points, 6 frequencies")
    assert captions.baseline_caption(0.0, "", GearParams.paper(), SETTINGS).startswith(
        "The paper's figure 6: (a) Stroboscopic samples of $x_{10}$ at $t = kT$")


def test_parameter_sources_refer_to_readings():
    rows = {r[0]: r for r in summaries.parameter_rows()}
    assert rows["`gamma_h2`"][4] == ("sect. 3: gamma_pg = 0.01 ({ref}`reading 25 "
                                    "<tab-model-readings>`)")


def test_glue_portraits_glues_each_with_its_caption(monkeypatch):
    from gearmodel.viz import glue, plotting
    glued = {}
    monkeypatch.setattr(glue, "_glue", lambda name, value: glued.setdefault(name, value))
    monkeypatch.setattr(plotting, "phase_and_poincare",
                        lambda traj, sec, title, reference=None: __import__(
                            "matplotlib.pyplot").pyplot.figure())
    pts = [SimpleNamespace(number=7, w=110, w_h=1.1, section=np.zeros((4, 10)),
                           trajectory=SimpleNamespace(status="ok"), reference=None),
           SimpleNamespace(number=8, w=170, w_h=1.7, section=np.full((4, 10), np.nan),
                           trajectory=SimpleNamespace(status="diverged (bound)"),
                           reference=None)]
    assert captions.glue_portraits(pts, "w = {w}", "w = {w}, k = {k}: {regime}.", k=2) == [
        "fig-paper-7", "fig-paper-8"]
    assert glued["fig-paper-7-caption"].data == "The paper's figure 7: w = 110, k = 2: period-1."
    assert glued["fig-paper-8-caption"].data == \
        "The paper's figure 8: w = 170, k = 2: the run diverged."
