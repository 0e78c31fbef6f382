"""The axis fitted to a located fold (:mod:`gearmodel.paper.axis`), claim B1's account of
it, and the claims against the axis band (:mod:`gearmodel.paper.claims.axis_band`), on
synthetic branches and diagrams with known answers; one slow test ties
``GearParams().omega_ref`` to the located fold of the paper's model."""

import dataclasses
from types import SimpleNamespace

import numpy as np
import pytest

from gearmodel.dynamics import Regime
from gearmodel.model.params import GearParams
from gearmodel.paper import axis, claims, study
from gearmodel.paper.claims import axis_band

R, Q, N, U = claims.R, claims.Q, claims.N, claims.U
P1, P4, CH = Regime("period-1", 1, 1), Regime("period-n", 4, 4), Regime("chaotic", 0, 64)


def _event(kind, value, angle=0.25):
    mu = np.exp(2j * np.pi * angle) * np.ones(10)
    return SimpleNamespace(kind=kind, value=value, residual=1e-10, surface=-1,
                           multipliers=np.ones(10, complex), multipliers_per_mesh_period=mu,
                           clearance="", surface_name="", extreme="")


def _branch(k, *events):
    return SimpleNamespace(k=k, events=tuple(events))


def _diagram(segments, w=np.arange(1.0, 3.0, 0.004), ref=1.0):
    regs = [P1] * w.size
    for lo, hi, r in segments:
        for j in np.flatnonzero((w >= lo) & (w <= hi)):
            regs[j] = r
    lam = np.array([0.05 if r is CH else -0.01 for r in regs])
    points = np.zeros((w.size, 2, 10))
    bif = SimpleNamespace(omega=w, diverged=np.zeros(w.size, bool), points=points)
    return study.Diagram("synthetic", bif, SimpleNamespace(lam=lam), regs, ref)


class Fake:
    """Inputs with one baseline diagram on w_h* (its omega_ref set to ``ref``)."""

    def __init__(self, d, ref, fit=None):
        self._d, self.ref, self.quick = d, ref, True
        if fit is not None:
            self.axis_fit = fit

    def diagram(self, case, kind="main"):
        import dataclasses
        return dataclasses.replace(self._d, omega_ref=self.ref)

    def torus_check(self, case, kind="main"):
        """No frequency is labelled quasi-periodic here, so nothing is confirmed."""
        n = self._d.bif.omega.size
        return SimpleNamespace(confirmed=np.zeros(n, bool), unresolved=np.zeros(n, bool))


# the fit -----------------------------------------------------------------------------
def test_the_fit_maps_the_lowest_period_4_fold_onto_163_3_and_ignores_other_folds():
    brs = [_branch(1, _event("fold", 1.5)), _branch(4, _event("fold", 1.70)),
           _branch(4, _event("fold", 1.65), _event("period-doubling", 1.74))]
    fit = axis.from_branches(brs)
    assert fit.source == "located fold" and fit.found
    assert fit.w_event == 1.65 and fit.value == pytest.approx(163.3 / 1.65, rel=1e-15)
    assert "fold" in fit.text() and "1.6500000" in fit.text()


def test_without_a_period_4_fold_the_fit_is_none_and_nan_never_a_default():
    fit = axis.from_branches([_branch(1, _event("fold", 1.5)),
                              _branch(4, _event("period-doubling", 1.74))])
    assert fit.source == "none" and not fit.found
    assert np.isnan(fit.value) and np.isnan(fit.w_event)
    assert "no period-4 fold" in fit.text()
    d = _diagram([])                        # no period-4 cell either
    assert not axis.from_diagram(GearParams.paper(), d).found


def test_an_axis_fit_refuses_an_unknown_source():
    with pytest.raises(ValueError, match="source"):
        axis.AxisFit(1.0, "grid cell", 1.0, "", 0.0)


def test_claim_b1_says_what_the_axis_is_fitted_to_and_is_not_checkable_without_it():
    ref = 163.3 / 1.65
    d = _diagram([(1.66, 1.68, P4)])
    found = axis.from_branches([_branch(4, _event("fold", 1.65))])
    v = claims.judge(claims.CLAIMS["B1"], Fake(d, ref, found))
    assert v.verdict == R
    assert "fitted to the located fold" in v.evidence and "by construction" in v.evidence
    w4 = d.bif.omega[np.flatnonzero([r is P4 for r in d.regimes])[0]] * ref
    assert f"first period-4 grid cell lies at w = {w4:.1f}" in v.evidence
    v = claims.judge(claims.CLAIMS["B1"], Fake(d, float("nan"), axis.NONE))
    assert v.verdict == U and "no period-4 fold" in v.evidence


def test_the_diagram_path_skips_a_cell_whose_orbit_is_period_1_and_folds_the_next(
        monkeypatch):
    # cells at w_h* 1.60 (a slowly spiralling period-1 focus) and 1.70 (period-4, born at
    # a fold at 1.66): the fit must come from the second
    d = _diagram([(1.599, 1.601, P4), (1.699, 1.701, P4)])
    calls = []

    def continuation(p, w0, w1, k, x_guess, h_max):
        calls.append(round(w0, 3))
        events = (_event("fold", 1.66),) if w0 > 1.65 else ()
        return SimpleNamespace(values=np.array([w0, w1]), x=np.zeros((2, 10)), k=k,
                               events=events)

    def periodic_orbit(p, w, k, x_guess, h_max, forcing):
        near = w < 1.65 and k == 1
        return SimpleNamespace(status="converged", x=x_guess + (1e-4 if near else 0.5))

    monkeypatch.setattr(axis.cache, "continuation", continuation)
    monkeypatch.setattr(axis.cache, "periodic_orbit", periodic_orbit)
    fit = axis.from_diagram(GearParams.paper(), d)
    assert calls == [1.6, 1.7]
    assert fit.w_event == 1.66 and fit.value == pytest.approx(163.3 / 1.66)
    assert fit.branch.startswith("period-4 grid cell at w_h* = 1.70")
    calls.clear()
    assert not axis.from_diagram(GearParams.paper(), d, max_cells=1).found
    with pytest.raises(ValueError, match="max_cells"):
        axis.from_diagram(GearParams.paper(), d, max_cells=0)


@pytest.mark.slow
def test_the_diagram_path_finds_the_scenarios_fold_on_the_baseline_diagram():
    p = study.case_params("baseline")
    fit = axis.from_diagram(p, study.diagram("baseline", study.settings(False)))
    # the first period-4 cells are a slowly spiralling period-1 orbit: skipped
    assert fit.found and abs(fit.w_event - axis.located(p).w_event) < 1e-3


@pytest.mark.slow
def test_the_default_omega_ref_is_the_located_fold_of_the_papers_model():
    fit = axis.located(GearParams.paper())
    assert fit.source == "located fold" and fit.residual < 1e-6
    assert abs(GearParams().omega_ref - fit.value) < 1e-4


# the band ----------------------------------------------------------------------------
def test_the_band_is_the_hull_of_the_scales_pairing_boundaries_with_events():
    brs = [_branch(1, _event("neimark-sacker", 1.80), _event("neimark-sacker", 2.40)),
           _branch(4, _event("fold", 1.67)), _branch(4, _event("period-doubling", 1.74))]
    b = axis_band.band(163.3 / 1.67, brs)
    want = [163.3 / 1.67, 186.5 / 1.74, 213.0 / 1.80, 240.0 / 2.40]
    assert b.scales == pytest.approx(want)
    assert (b.lo, b.hi) == pytest.approx((min(want), max(want)))
    g = axis_band.grid(b, 5)
    assert all(np.any(np.isclose(g, s)) for s in want) and np.all(np.diff(g) > 0)
    # one Neimark-Sacker point: the second one is not there, 240 stays unpaired
    b1 = axis_band.band(163.3 / 1.67, brs[1:] + [_branch(1, _event("neimark-sacker", 1.8))])
    assert len(b1.pairs) == 3 and 240.0 not in [p.paper for p, _, _ in b1.pairs]


def test_a_claim_is_judged_at_each_scale_of_the_band_on_the_same_diagram():
    # chaos over w_h* 2.13-2.45: B5 (chaos on 213-240) holds at scale 100; at 140 the
    # chaos lies at w > 298, far from the claimed interval
    d = _diagram([(2.13, 2.45, CH)])
    b = axis_band.Band((), 100.0, 140.0, 100.0)
    av = axis_band.verdicts(Fake(d, 100.0), b=b, n=5, ids=["B5"])["B5"]
    assert av.scales == pytest.approx((100, 110, 120, 130, 140))
    assert av.fitted == R and av.row[-1] == N
    assert av.best == R and av.best_at == 100.0 and not av.never and av.n_axes == 5
    assert av.holds == (True, True, False)
    # no chaos anywhere: not reproduced under every axis of the band
    av = axis_band.verdicts(Fake(_diagram([]), 100.0), b=b, n=5, ids=["B5"])["B5"]
    assert av.never and av.best == N and axis_band.never({"B5": av}) == ["B5"]


def test_r1_and_r2_are_judged_at_the_pair_scales_only():
    b = axis_band.Band((), 100.0, 120.0, 100.0)
    fake = Fake(_diagram([]), 100.0)
    fake.compare_sections = lambda: [dict(w_paper=110, regime="period-1", shift=0.01)]
    av = axis_band.verdicts(fake, b=b, n=5, ids=["R1"])["R1"]
    assert av.n_axes == 1 and av.row[0] and not any(av.row[1:])


def _av(row, fitted):
    return axis_band.AxisVerdict(fitted, R, 1.0, all(v == N for v in row), len(row),
                                 tuple(range(len(row))), tuple(row))


def test_the_summary_names_the_claims_not_reproduced_under_any_axis_only_when_so():
    b = axis_band.Band((), 90.0, 110.0, 100.0)
    av = {"B1": _av([R, R], R), "B5": _av([N, R], N), "B7": _av([N, N], N)}
    text = axis_band.summary(av, b)
    assert "Not reproduced under any axis in the band: B7." in text
    assert not text.startswith("The axis scale")
    fit = axis.from_branches([_branch(4, _event("fold", 1.65))])
    fitted = axis_band.summary(av, dataclasses.replace(b, fit=fit))
    assert fitted.startswith("The axis scale omega_ref = 98.9697 maps the fold")
    assert "at every scale: B1" in text and "only at another scale of the band: B5" in text
    av["B7"] = _av([N, Q], N)               # the opposite fact: B7 holds somewhere
    text = axis_band.summary(av, b)
    assert "Not reproduced under any axis" not in text
    assert "Every claim holds, or is not checkable, at some scale of the band." in text


def test_the_model_pages_reading_of_the_band_names_every_pairing_and_unpaired_boundary():
    from gearmodel.paper import model_readings as mr
    text = next(r for r in mr.READINGS if r.key == "axis_band").ours
    assert all(f"{p.paper:g}" in text for p in axis_band.PAIRS)
    assert all(f"{w:g}" in text for w in axis_band.UNPAIRED)


def test_the_band_figure_refuses_rows_that_do_not_fit_and_unknown_verdicts():
    from gearmodel.viz import axis_band as draw
    fig = draw.axis_band(["B1", "R1"], [1.0, 2.0], [[R, N], [Q, ""]], 1.0, [(2.0, "x")])
    assert len(fig.axes[0].patches) == 4
    with pytest.raises(ValueError, match="rows"):
        draw.axis_band(["B1"], [1.0, 2.0], [[R]], 1.0, [])
    with pytest.raises(ValueError, match="unknown verdicts"):
        draw.axis_band(["B1"], [1.0, 2.0], [[R, "maybe"]], 1.0, [])
    with pytest.raises(ValueError, match="scales"):
        draw.axis_band(["B1"], [2.0, 1.0], [[R, N]], 1.0, [])
