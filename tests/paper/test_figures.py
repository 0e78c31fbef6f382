"""figures.make: the paper's figures by number, in quick mode (results from the cache in
$GEARMODEL_CACHE where present), with the expected panels and data shapes; the portrait
series of the chapters; and the drawings of gearmodel.viz.figures on synthetic input."""

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

from gearmodel.paper import figures, study  # noqa: E402
from gearmodel.viz import figures as draw  # noqa: E402


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def test_numbers_are_the_paper_figures_4_to_48_except_the_tables():
    n = figures.numbers()
    assert n[0] == 4 and n[-1] == 48 and n == sorted(set(n))
    # every figure of a portrait series, e.g. 7-12 for the baseline
    assert all(k in n for k in range(7, 13))


@pytest.mark.parametrize("number", [0, 1, 3, 49, 100, "6"])
def test_unknown_figure_number_raises(number):
    with pytest.raises(ValueError, match="figure must be one of"):
        figures.make(number, quick=True)


@pytest.mark.parametrize("number", [4, 5])
def test_schematics_have_one_panel_and_no_arrays(number):
    fig, data = figures.make(number, quick=True)
    assert len(fig.axes) == 1
    assert data == dict(meta=dict(figure=number, kind="schematic"))


@pytest.mark.parametrize("number, law", [(21, "coulomb"), (31, "smoothed")])
def test_friction_figures_trace_three_mesh_periods_at_w_200(number, law):
    fig, data = figures.make(number, quick=True)
    assert len(fig.axes) == 1
    ax = fig.axes[0]
    assert ax.get_title() == f"Figure {number}: {law} friction coefficient at $\\omega$ = 200"
    assert len(ax.lines) == 1 and ax.get_legend() is None
    t, mu = data["t"], data["mu"]
    assert t.shape == mu.shape == (3001,)
    T = 2 * np.pi / (200 / study.omega_ref(True))
    assert t[0] == 0.0 and t[-1] == pytest.approx(3 * T, rel=1e-12)
    # the book's reading mu0 = 0.05: the coefficient stays within +-mu0 and reverses
    # at the pitch point (Coulomb: exactly +-mu0; the arctan law: a smooth reversal)
    assert np.max(np.abs(mu)) <= 0.05 + 1e-12
    assert mu.min() < 0.0 < mu.max()
    if law == "coulomb":
        assert set(np.unique(np.abs(mu[mu != 0]))) == {0.05}
    np.testing.assert_array_equal(ax.lines[0].get_ydata(), mu)
    assert data["meta"] == dict(figure=number, case=law, omega_ref=study.omega_ref(True))


def test_friction_figure_draws_one_labelled_line_per_curve():
    p = study.case_params("coulomb")
    fig, t, traces = draw.friction_figure(
        [(p, "a", {}), (p.replace(t_pass=0.054), "b", dict(lw=0.5))], 100.0, ncol=2)
    ax = fig.axes[0]
    assert [ln.get_label() for ln in ax.lines] == ["a", "b"]
    assert ax.get_legend() is not None and len(traces) == 2
    assert not np.array_equal(traces[0], traces[1])


def test_portrait_figure_has_trajectory_and_section_panels():
    fig, data = figures.make(7, quick=True)
    assert len(fig.axes) == 2
    assert fig.axes[1].get_title() == "(b) Poincaré map (100 points)"
    assert data["section"].shape == (100, 10)
    assert data["x"].shape == (data["t"].size, 10)
    meta = data["meta"]
    assert (meta["figure"], meta["case"], meta["w_paper"]) == (7, "baseline", 110)


@pytest.mark.slow
def test_diagram_figure_has_diagram_exponent_and_strip():
    S = study.settings(True)
    fig, data = figures.make(6, quick=True)
    assert len(fig.axes) == 3
    assert fig.axes[0].get_title().startswith("(a) Figure 6: ")
    n = S.n_omega
    assert data["omega"].shape == (n,) and data["lam"].shape == (n,)
    assert data["points"].shape == (n, S.n_points, 10)
    assert data["status"].shape == (n,)
    assert len(data["meta"]["regimes"]) == n


@pytest.mark.slow
def test_spectrum_figure_is_one_log_panel():
    fig, data = figures.make(45, quick=True)
    assert len(fig.axes) == 1
    ax = fig.axes[0]
    assert ax.get_yscale() == "log" and ax.get_xlim() == (0.0, 3.0)
    assert data["f"].shape == data["psd"].shape and data["f"].ndim == 1
    assert np.all(data["psd"] >= 0)


def _map(values, omega, code, lam):
    from gearmodel.services.maps import RegimeMap
    code = np.asarray(code)
    return RegimeMap("k_w", np.asarray(values, float), np.asarray(omega, float), code,
                     np.zeros_like(code), np.asarray(lam, float), np.zeros(np.shape(lam)), {},
                     {})


def test_map_figure_marks_the_onset_of_sustained_chaos_of_each_row():
    from gearmodel.dynamics.classify import REGIMES
    ch, p1 = REGIMES.index("chaotic"), REGIMES.index("period-1")
    omega = np.linspace(1.0, 3.0, 21)
    # row 0: chaotic from column 10 on; row 1: never chaotic
    code = [[p1] * 10 + [ch] * 11, [p1] * 21]
    lam = np.where(np.array(code) == ch, 0.1, -0.1)
    from gearmodel.paper import maps
    m = _map([0.0, 0.4], omega, code, lam)
    chaos, div = maps.onsets({"k_w": m}, omega, 100.0)["k_w"]
    fig = draw.map_figure(m, "k_w", 100.0, chaos)
    a, b = fig.axes[:2]
    assert a.get_title() == "(a) regime over $\\omega$ and $k_w$"
    assert b.get_title() == "(b) maximal Lyapunov exponent"
    assert chaos[0] == pytest.approx(100.0 * omega[10]) and np.isnan(chaos[1])
    assert np.isnan(div).all()
    np.testing.assert_array_equal(a.lines[0].get_xdata(), chaos)


class _Diagram:
    """A stand-in for study.Diagram: period-1 below w = 200, chaotic above."""

    def __init__(self):
        from types import SimpleNamespace

        from gearmodel.dynamics import Regime
        self.paper_omega = np.linspace(100.0, 300.0, 21)
        self.regimes = [Regime("period-1", 1, 1) if w < 200 else Regime("chaotic", 0, 64)
                        for w in self.paper_omega]
        self.curve = SimpleNamespace(lam=np.where(self.paper_omega < 200, -0.01, 0.05))


def test_regimes_at_reads_the_nearest_grid_frequency():
    from gearmodel.paper import analysis
    d = _Diagram()
    got = analysis.regimes_at(d, (104, 196, 206))
    assert [(w, str(r), lam) for w, r, lam in got] == [
        (104, "period-1", -0.01), (196, "chaotic", 0.05), (206, "chaotic", 0.05)]
    assert analysis.regime_lines(d, (104,)) == [
        f"w = 104: {'period-1':15s} lambda = -0.0100"]
    d.curve.err = np.where(d.paper_omega < 200, 0.0004, np.nan)
    assert analysis.regime_lines(d, (104, 206)) == [
        f"w = 104: {'period-1':15s} lambda = -0.0100 ± 0.0004",
        f"w = 206: {'chaotic':15s} lambda = +0.0500 (no error: too few blocks)"]


# the portrait series and the drawings of given results ----------------------------------
def test_portraits_number_each_figure_and_carry_the_reference(monkeypatch):
    from types import SimpleNamespace
    seen = []

    def fake(p, w, ntr, nper, npts, seed=None):
        seen.append((p.friction, round(w, 12), ntr, nper, npts, seed))
        return SimpleNamespace(status="ok"), np.full((2, 10), w)

    monkeypatch.setattr(figures.api, "portrait", fake)
    clean, rough = study.case_params("baseline"), study.case_params("coulomb")
    got = figures.portraits(40, rough, 100.0, 30, seed=5, omegas=(110.0, 200.0),
                            reference=clean)
    assert [(pt.number, pt.w, pt.w_h) for pt in got] == [(40, 110.0, 1.1), (41, 200.0, 2.0)]
    assert got[1].reference[0, 0] == 2.0 and got[1].trajectory.status == "ok"
    assert seen == [("coulomb", 1.1, 30, 20, 100, 5), ("none", 1.1, 30, 20, 100, None),
                    ("coulomb", 2.0, 30, 20, 100, 5), ("none", 2.0, 30, 20, 100, None)]
    seen.clear()
    assert [pt.number for pt in figures.portraits(7, clean, 100.0, 30)] == list(range(7, 13))
    assert [s[1] for s in seen] == [1.1, 1.7, 2.0, 2.32, 2.43, 2.65]


def test_passage_and_kappa_curves():
    assert figures.passage(0.0) == "synchronous with the mesh"
    assert figures.passage(0.054) == "passage time t = 0.054"
    assert figures.passage(0.0, "", ", ") == ""
    assert figures.passage(0.0759, "", ", ") == ", passage time t = 0.0759"
    p = study.case_params("smoothed")
    curves = figures.kappa_curves(p, (50.0, 5e4))
    assert [(c[0].kappa, c[0].friction, c[1]) for c in curves] == [
        (50.0, "smoothed", "kappa = 50"), (5e4, "smoothed", "kappa = 50000"),
        (50.0, "coulomb", "Coulomb")]
    assert curves[-1][2] == dict(color="k", ls=":", lw=0.7)


def test_show_portraits_fills_title_and_caption(monkeypatch):
    from types import SimpleNamespace

    from gearmodel.dynamics import Regime
    shown, titles = [], []
    monkeypatch.setattr(draw.plt, "show", lambda: shown.append("figure"))
    monkeypatch.setattr("IPython.display.display", lambda x: shown.append(x.data))
    monkeypatch.setattr(draw.plotting, "phase_and_poincare",
                        lambda tr, sec, title, reference=None: titles.append(title))
    monkeypatch.setattr(draw.api, "regime", lambda sec: Regime("period-1", 1, 1))
    pt = figures.Portrait(7, 110, 1.1, SimpleNamespace(status="ok"), np.zeros((2, 10)))
    draw.show_portraits([pt], "w = {w} (w_h* = {w_h:.3f})",
                        "w = {w}, k_w = {k_w:g}: {regime} ({status}).", k_w=0.25)
    assert titles == ["w = 110 (w_h* = 1.100)"]
    assert shown == ["figure", "**Figure 7.** w = 110, k_w = 0.25: period-1 (ok)."]


def test_show_with_caption_shows_first(monkeypatch):
    shown = []
    monkeypatch.setattr(draw.plt, "show", lambda: shown.append("figure"))
    cap = draw.show_with_caption("N1", "text")
    assert shown == ["figure"] and cap.data == "**Figure N1.** text"


def test_stacked_bifurcations_label_only_the_last_axis():
    from types import SimpleNamespace
    bif = SimpleNamespace(omega=np.linspace(1.0, 2.0, 5), points=np.zeros((5, 3, 10)),
                          diverged=np.zeros(5, bool))
    d = SimpleNamespace(bif=bif)
    fig = draw.stacked_bifurcations([d, d], ["a", "b"], 100.0, height=6.0)
    a, b = [ax for ax in fig.axes if ax.get_title()]
    assert (a.get_title(), b.get_title()) == ("a", "b")
    assert a.get_xlabel() == "" and b.get_xlabel().startswith("paper axis")
    assert tuple(fig.get_size_inches()) == (7.5, 6.0)
    (one,) = [ax for ax in draw.stacked_bifurcations([d], ["c"], 100.0).axes
              if ax.get_title()]
    assert one.get_xlabel().startswith("paper axis")


def test_sampling_figure_titles_say_the_regime_and_the_points():
    exact = np.tile(np.arange(10.0), (20, 1))
    near = exact + np.arange(20.0)[:, None] * 0.1
    a, b = draw.sampling_figure(exact, near).axes[:2]
    assert a.get_title() == "exact sampling: period-1"
    assert b.get_title() == "nearest step of $h$ = 0.05: 20 distinct points"


def test_convergence_figure_takes_rows_with_their_orders():
    from gearmodel.viz import plotting
    hs = (0.05, 0.025)
    fig = plotting.convergence_figure(hs, [("a", np.array([1e-4, 1e-5]), np.array([3.3]))])
    assert [ln.get_label() for ln in fig.axes[0].lines] == ["a", "slope 4"]
