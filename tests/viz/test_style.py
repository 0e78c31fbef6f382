"""The book's one figure style: no offset tick labels, a label on every axis that shows
ticks, fonts legible at the page's width, the omega_h* axis once per figure, legends
outside the data, notation in mathtext, colour scales fitted to the data."""

from types import SimpleNamespace

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

import gearmodel as gm  # noqa: E402
from gearmodel.dynamics import Regime  # noqa: E402
from gearmodel.services import maps  # noqa: E402
from gearmodel.viz import figures, plotting, readings, scenario, schematics, sweeps  # noqa: E402

import synthetic_inputs as syn  # noqa: E402

P = gm.GearParams.paper()


@pytest.fixture(autouse=True)
def style():
    with matplotlib.rc_context():
        plotting.use()
        yield
    plt.close("all")


def _rmap():
    code = np.array([[0, 3, 3], [0, 0, 5]], dtype=np.int8)
    return maps.RegimeMap("k_w", np.array([0.0, 0.2]), np.array([1.5, 1.6, 1.7]), code,
                          np.ones((2, 3), dtype=np.int16),
                          np.array([[-0.002, 0.03, 0.05], [-0.001, -0.003, np.nan]]),
                          np.zeros((2, 3)), P.to_dict(), {})


def _basins():
    pts = np.zeros((1, 10))
    att = [dict(label=0, period=1, count=6, points=pts + 0.1),
           dict(label=1, period=1, count=3, points=pts - 0.1)]
    b = SimpleNamespace(u=np.linspace(-0.5, -0.3, 3), v=np.linspace(0.2, 0.4, 3),
                        labels=np.array([[0, 0, 1], [0, 1, 1], [0, 0, -1]]), attractors=att)
    return SimpleNamespace(basins=b, omega_basins=1.7)


def _figures():
    d, sec = syn.diagram(), syn.section()
    tr = SimpleNamespace(x=sec, t=np.arange(100.0), status="ok")
    rows = syn.crowded_rows()
    rot = SimpleNamespace(omega=1.7, rho=0.26, points=sec,
                          orbit=SimpleNamespace(x=sec[0]))
    held = np.array([3, 2, 4, 3, -1])
    dim = SimpleNamespace(name="k_w", log=False, default=0.1)
    choice = SimpleNamespace(name="law", levels=("a", "b"))
    vals = {"k_w": np.linspace(0, 0.4, 5), "law": np.array(["a", "b", "a", "b", "a"])}
    br = syn.branch()
    br.events = [r["event"] for r in rows]
    yield "diagram_figure", plotting.diagram_figure(d, syn.REF, "t", 5e-3)
    yield "small_multiples", plotting.small_multiples([d, d, d], ["a", "b", "c"], syn.REF)
    yield "phase_and_poincare", plotting.phase_and_poincare(tr, sec, "t", reference=sec)
    yield "spectrum_figure", plotting.spectrum_figure(syn.spectra(), ("perturbed", "clean"),
                                                      ("a", "b"))
    yield "convergence_figure", plotting.convergence_figure(
        (0.1, 0.05), [("x10", np.array([1e-6, 6e-8]))])
    yield "friction_figure", figures.friction_figure([(P, "a", {}), (P, "b", {})], syn.REF)[0]
    yield "map_figure", figures.map_figure(_rmap(), "k_w", syn.REF, np.array([160.0, np.nan]))
    yield "stacked_bifurcations", figures.stacked_bifurcations([d, d], ["a", "b"], syn.REF)
    yield "sampling_figure", figures.sampling_figure(sec, sec + 1e-4 * np.arange(100)[:, None])
    yield "scenario_figure", scenario.scenario_figure(syn.scenario(), d.bif, rows, syn.REF)
    yield "cases_figure", scenario.cases_figure([("a", d.bif, syn.branch(), None)] * 2,
                                                [rows, rows], syn.REF)
    yield "branch_figure", scenario.branch_figure(br, SimpleNamespace(omega_ref=syn.REF), "t")
    yield "rotation_figure", scenario.rotation_figure([rot, rot], [True, False], syn.REF, 0.26)
    yield "basin_figure", scenario.basin_figure(_basins(), syn.REF)
    yield "sweeps.bifurcation_figure", sweeps.bifurcation_figure(d.bif, P, "t")
    yield "sweeps.lyapunov_figure", sweeps.lyapunov_figure(d.curve, P, "t", 5e-3)
    yield "sweeps.map_figure", sweeps.map_figure(_rmap(), P, "k_w", "t")
    yield "readings.histogram", readings.histogram([(held, 5, "a"), (held, 5, "b")])
    yield "readings.parameters", readings.parameters(held, 5, [dim, choice], vals.get)
    yield "readings.claim_shares", readings.claim_shares(
        [SimpleNamespace(id="A1", judged=4, reproduced=2, qualitative=1)])
    yield "readings.diagrams", readings.diagrams([("a", d.bif, d.curve, syn.REF)] * 2, 5e-3)
    yield "schematics.figure4", schematics.figure4()
    yield "schematics.figure5", schematics.figure5()


def _shows_ticks(axis):
    return any(t.get_visible() and t.get_text() for t in axis.get_ticklabels())


def _all_axes(fig):
    for ax in fig.axes:
        yield ax
        yield from ax.child_axes


def test_the_style_turns_offsets_off_and_keeps_fonts_legible():
    assert matplotlib.rcParams["axes.formatter.useoffset"] is False
    assert plotting.STYLE["figure.figsize"][0] == 7.5
    for key in ("font.size", "axes.labelsize", "axes.titlesize", "legend.fontsize",
                "xtick.labelsize", "ytick.labelsize"):
        assert plotting.STYLE[key] >= 9


def test_every_drawing_has_no_offset_text_and_labels_every_axis_with_ticks():
    names = []
    for name, fig in _figures():
        names.append(name)
        fig.canvas.draw()
        for ax in _all_axes(fig):
            if not ax.axison:
                continue
            for axis, label in ((ax.xaxis, ax.get_xlabel()), (ax.yaxis, ax.get_ylabel())):
                assert axis.get_offset_text().get_text() == "", (name, axis)
                if _shows_ticks(axis):
                    assert label.strip(), (name, ax.get_title())
        for t in fig.findobj(matplotlib.text.Text):
            if t.get_text() and t.get_visible():
                assert t.get_fontsize() >= 9, (name, t.get_text(), t.get_fontsize())
        plt.close(fig)
    assert len(names) == 23


def test_the_top_frequency_axis_is_drawn_once_per_figure():
    d = syn.diagram()
    for fig in (plotting.small_multiples([d, d, d], ["a", "b", "c"], syn.REF),
                plotting.diagram_figure(d, syn.REF, "t"),
                figures.stacked_bifurcations([d, d], ["a", "b"], syn.REF),
                figures.map_figure(_rmap(), "k_w", syn.REF, np.array([160.0, np.nan])),
                scenario.cases_figure([("a", d.bif, syn.branch(), None)] * 3, [[]] * 3,
                                      syn.REF)):
        assert sum(len(ax.child_axes) for ax in fig.axes) == 1
        assert fig.axes[0].child_axes


def test_spectra_share_their_y_range_and_carry_units():
    fig = plotting.spectrum_figure(syn.spectra(), ("perturbed", "clean"), ("a", "b"))
    top, bottom = fig.axes
    assert top.get_ylim() == bottom.get_ylim()
    assert "(" in top.get_ylabel() and "(" in bottom.get_xlabel()


def test_legends_lie_outside_the_data():
    p = P
    fig = figures.friction_figure([(p, "a", {}), (p.replace(t_pass=0.054), "b", {})],
                                  syn.REF, ncol=2)[0]
    fig.canvas.draw()
    (ax,) = fig.axes
    frame = ax.get_window_extent()
    box = ax.get_legend().get_window_extent()
    assert box.y1 <= frame.y0 or box.x0 >= frame.x1


def test_tex_writes_the_notation_in_mathtext():
    assert plotting.tex("perturbations with delta_F* ~ N(0, 0.01^2) (fig. 47)") == (
        r"perturbations with $\delta_F^* \sim N(0, 0.01^2)$ (fig. 47)")
    assert plotting.tex("Coulomb friction, mu0 = 0.05, k_w = 0.248, kappa = 50") == (
        r"Coulomb friction, $\mu_0$ = 0.05, $k_w$ = 0.248, $\kappa$ = 50")
    assert plotting.tex("e_v* = 0.5 (= e_v / b_c), x10 at w = 175") == (
        r"$e_v^*$ = 0.5 (= $e_v$ / $b_c$), $x_{10}$ at $\omega$ = 175")
    assert plotting.tex("bifurcation diagram of $x_{10}$, k_w") == (
        r"bifurcation diagram of $x_{10}$, $k_w$")


def test_the_exponent_scale_is_fitted_to_the_data():
    n = plotting.exponent_norm([-0.002, 0.05, np.nan])
    assert (n.vmin, n.vcenter, n.vmax) == (-0.002, 0.0, 0.05)
    n = plotting.exponent_norm([0.01, 0.05])
    assert (n.vmin, n.vmax) == pytest.approx((-0.005, 0.05))


def test_the_basin_figure_names_its_orbits_apart_and_shows_the_paper_start():
    fig = scenario.basin_figure(_basins(), syn.REF)
    (ax,) = fig.axes
    labels = ax.get_legend_handles_labels()[1]
    assert labels == ["period-1, orbit A ($x_{10}$ = 0.1) (67%)",
                      "period-1, orbit B ($x_{10}$ = -0.1) (33%)", "paper's initial state"]
    x0, y0 = gm.model.params.PAPER_X0[8:10]
    (lo, hi), (blo, bhi) = ax.get_xlim(), ax.get_ylim()
    assert lo < x0 < hi and blo < y0 < bhi


def test_spectra_compared_across_figures_share_one_range():
    from gearmodel.viz import plotting
    f = np.linspace(0, 4, 9)
    sp = {"f_a": f, "psd_a": np.array([0, 1e-3, 1e-2, 1, 10, 1, 1e-2, 1e-3, 1e6]),
          "f_b": f, "psd_b": np.array([1e-9, 1e-6, 1, 1, 1, 1, 1, 1, 1])}
    lo, hi = plotting.common_psd_range(sp, ("a", "b"))
    assert (lo, hi) == (1e-9 / 2, 10 * 2)            # zero and f > 3 left out
    figs = [plotting.spectrum_figure(sp, (n,), (n,), ylim=(lo, hi)) for n in ("a", "b")]
    assert figs[0].axes[0].get_ylim() == figs[1].axes[0].get_ylim() == (lo, hi)
