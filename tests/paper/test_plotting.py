"""The scorecard picture and the Poincare panel on synthetic inputs with known answers."""

from types import SimpleNamespace

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

import matplotlib.colors as mcolors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

from gearmodel.paper import claims  # noqa: E402
from gearmodel.viz import plotting, scorecard  # noqa: E402
from gearmodel.dynamics import Regime  # noqa: E402

P1, CH = Regime("period-1", 1, 1), Regime("chaotic", 0, 64)


def _diagram(case, n=41):
    w = np.linspace(1.0, 3.0, n)
    regs = [P1 if x < 2.0 else CH for x in w]
    return SimpleNamespace(case=case, paper_omega=100.0 * w, regimes=regs)


def _verdicts():
    a, b = _diagram("a"), _diagram("b")
    sp = lambda d, lo, hi, v: claims.Span(d, lo, hi, "period-1", v)  # noqa: E731
    return [
        claims.Verdict("B1", "3.1", "x", claims.R, "e", (sp(a, 100, 200, claims.R),)),
        claims.Verdict("A2", "3.1", "x", claims.N, "e",
                       (sp(a, 200, 250, claims.N), sp(a, 150, 300, claims.N))),
        claims.Verdict("C1", "3.3", "x", claims.Q, "e", (sp(b, 120, 180, claims.Q),)),
        claims.Verdict("R1", "3.4", "x", claims.U, "e"),          # on no diagram
    ]


def test_scorecard_draws_one_row_per_diagram_and_one_box_per_interval():
    verdicts = _verdicts()
    fig = scorecard.scorecard(verdicts, {"a": "Figure 6: a"})
    try:
        assert len(fig.axes) == 2                                  # diagrams a, b
        row_a, row_b = fig.axes
        assert row_a.get_title(loc="left") == "Figure 6: a"
        assert row_b.get_title(loc="left") == "b"
        want = {row_a: [claims.R, claims.N, claims.N], row_b: [claims.Q]}
        for ax, verdict_of_box in want.items():
            assert len(ax.patches) == len(verdict_of_box)
            for patch, v in zip(ax.patches, verdict_of_box):
                assert mcolors.same_color(patch.get_facecolor(),
                                          scorecard.VERDICT_COLORS[v])
        # the boxes sit on the paper's intervals
        assert [(p.get_x(), p.get_x() + p.get_width()) for p in row_a.patches] == \
            [(100, 200), (200, 250), (150, 300)]
        # A2's second span overlaps A1 and A2's first: it gets a lane of its own
        assert row_a.patches[2].get_y() > row_a.patches[0].get_y() == \
            row_a.patches[1].get_y()
        # the model's strip: one bar collection per regime label on the row
        assert len(row_a.collections) == 2
        texts = " ".join(t.get_text() for leg in fig.legends for t in leg.get_texts())
        assert "reproduced (1)" in texts and "not reproduced (1)" in texts
        title = " ".join(leg.get_title().get_text() for leg in fig.legends)
        assert "R1" in title                                       # listed, not drawn
    finally:
        plt.close(fig)


def test_scorecard_rejects_verdicts_without_intervals():
    with pytest.raises(ValueError, match="verdicts"):
        scorecard.scorecard([claims.Verdict("R1", "3.4", "x", claims.U, "e")])


def test_interval_rule_reports_its_span_with_its_verdict():
    d = _diagram("a", 201)
    res = claims.interval_claim(d, 100, 190, lambda r: r.label == "period-1", "period-1")
    verdict, _ = res
    assert verdict == claims.R
    assert res.spans == (claims.Span(d, 100.0, 190.0, "period-1", claims.R),)
    assert res.spans[0].diagram is d


def _ring(n=100, lag=30, radius=1e-6, centre=(1.164, 0.004)):
    k = np.arange(n)
    s = np.zeros((n, 10))
    s[:, 8] = centre[0] + radius * np.cos(2 * np.pi * k / lag)
    s[:, 9] = centre[1] + radius * np.sin(2 * np.pi * k / lag)
    return s


def _orbit(centre=(1.164, 0.004), size=0.01):
    t = np.linspace(0, 2 * np.pi, 400)
    x = np.zeros((t.size, 10))
    x[:, 8] = centre[0] + size * np.cos(t)
    x[:, 9] = centre[1] + size * np.sin(t)
    return SimpleNamespace(x=x)


def test_recurrence_finds_the_ring_period():
    assert plotting.recurrence(_ring(lag=30)) == 30
    rng = np.random.default_rng(1)
    assert plotting.recurrence(rng.normal(size=(100, 10))) is None


def test_period_1_ring_reads_as_a_point_and_says_what_it_is():
    fig = plotting.phase_and_poincare(_orbit(), _ring(), "w = 110")
    try:
        b = fig.axes[1]
        span = 2 * 0.01                                          # the trajectory's range
        for lim in (b.get_xlim(), b.get_ylim()):
            assert lim[1] - lim[0] == pytest.approx(plotting.MIN_SECTION_SPAN * span,
                                                    rel=1e-3)
        note = " ".join(t.get_text() for t in b.texts)
        assert "2.0e-06" in note and "every 30 mesh periods" in note
        assert "not a torus" in note
        assert not b.xaxis.get_major_formatter().get_useOffset()
    finally:
        plt.close(fig)


def test_wide_section_keeps_its_own_scale_and_no_note():
    t = np.linspace(0, 2 * np.pi, 100, endpoint=False)
    s = np.zeros((100, 10))
    s[:, 8], s[:, 9] = 1.164 + 0.008 * np.cos(t), 0.004 + 0.008 * np.sin(t)
    fig = plotting.phase_and_poincare(_orbit(), s, "torus")
    try:
        b = fig.axes[1]
        assert b.get_xlim()[1] - b.get_xlim()[0] < 0.02            # autoscaled to 0.016
        assert not b.texts
    finally:
        plt.close(fig)


def test_a_judged_at_note_keeps_the_spans(monkeypatch):
    fake = _verdicts()[:1]
    monkeypatch.setattr(claims, "_evaluate", lambda quick, sections: fake)
    out = claims.evaluate(True, ("3.1",), ran={"k_w": 0.3})       # B-claims: k_w = 0
    assert out[0].evidence != fake[0].evidence
    assert out[0].spans == fake[0].spans


def test_spectrum_figure_stacks_one_log_panel_per_spectrum():
    f = np.linspace(0.0, 5.0, 51)
    sp = {"f_a": f, "psd_a": 1.0 + f, "f_b": f, "psd_b": 2.0 + f}
    fig = plotting.spectrum_figure(sp, ("a", "b"), ("top", "bottom"), figsize=(7.5, 5.0))
    try:
        top, bottom = fig.axes
        assert [top.get_title(), bottom.get_title()] == ["top", "bottom"]
        assert top.get_yscale() == bottom.get_yscale() == "log"
        assert top.get_xlim() == (0.0, 3.0)
        np.testing.assert_array_equal(bottom.lines[0].get_ydata(), 2.0 + f)
        assert bottom.get_xlabel() == plotting.FREQUENCY_LABEL and top.get_xlabel() == ""
    finally:
        plt.close(fig)


def test_convergence_figure_draws_each_curve_and_a_slope_four_guide():
    hs = (0.4, 0.2, 0.1)
    errs = np.array([1.6e-2, 1e-3, 6.25e-5])
    fig = plotting.convergence_figure(hs, [("a", errs), ("b", 2 * errs)])
    try:
        ax, = fig.axes
        assert [ln.get_label() for ln in ax.lines] == ["a", "b", "slope 4"]
        # the guide passes through the first curve's first error with slope 4
        np.testing.assert_allclose(ax.lines[2].get_ydata(),
                                   errs[0] * (np.array(hs) / 0.4) ** 4)
        assert ax.get_xscale() == ax.get_yscale() == "log"
    finally:
        plt.close(fig)


def test_reference_section_is_drawn_over_panel_b_as_crosses():
    ref = _ring(lag=30) + 0.001
    fig = plotting.phase_and_poincare(_orbit(), _ring(), "w = 110", reference=ref)
    try:
        b = fig.axes[1]
        assert len(b.lines) == 2
        cross = b.lines[1]
        assert cross.get_marker() == "+" and cross.get_label() == "without perturbation"
        np.testing.assert_array_equal(cross.get_xdata(), ref[:, 8])
        assert b.get_legend() is not None
    finally:
        plt.close(fig)
    fig = plotting.phase_and_poincare(_orbit(), _ring(), "w = 110")
    try:
        assert len(fig.axes[1].lines) == 1 and fig.axes[1].get_legend() is None
    finally:
        plt.close(fig)
