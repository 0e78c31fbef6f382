"""The stability study: the design's variants, the agreement table on synthetic verdicts,
the committed file against the current rules and code, chapter 7's sentence on the
judged quantities, the split step's diagram, and (slow) two variants recomputed bitwise."""

import dataclasses

import numpy as np
import pytest

from gearmodel.model.params import PAPER_X0
from gearmodel.paper import study
from gearmodel.paper.stability import compute, design, report, result
from gearmodel.paper.stability.design import DESIGN, Variant
from gearmodel.paper.claims.rules import N, R


def test_variant_refuses_bad_settings():
    for bad in (dict(grid=0), dict(step=-1), dict(transient=1.5), dict(scheme="euler"),
                dict(x0=(0.0,) * 9), dict(x0=(np.nan,) * 10), dict(grid=2, every=10)):
        with pytest.raises(ValueError):
            Variant("v", **bad)
    with pytest.raises(ValueError, match="name"):
        Variant("")


def test_variant_settings_refine_and_thin_the_book_grid():
    s = study.settings(False)
    g = Variant("g", grid=2).settings(s)
    assert g.n_omega == 2 * s.n_omega - 1
    assert (g.omegas[0], g.omegas[-1]) == (s.omegas[0], s.omegas[-1])
    np.testing.assert_allclose(g.omegas[::2], s.omegas, rtol=0, atol=1e-12)
    t = Variant("t", transient=2, points=2).settings(s)
    assert (t.n_transient, t.lyap_transient, t.n_points) == (
        2 * s.n_transient, 2 * s.lyap_transient, 2 * s.n_points)
    assert t.lyap_periods == s.lyap_periods and t.n_omega == s.n_omega
    th = Variant("th", every=10).settings(s)
    np.testing.assert_allclose(th.omegas, s.omegas[::10], rtol=0, atol=1e-12)
    assert Variant("b").is_book and not Variant("h", step=2).is_book


def test_design_holds_the_book_first_and_the_initial_states():
    names = [v.name for v in DESIGN]
    assert names[0] == "book" and DESIGN[0].is_book and len(set(names)) == len(names)
    for want in ("grid 2x", "transient 2x", "points 2x", "h/2", "split step", "rest"):
        assert want in names
    box = [v for v in DESIGN if v.name.startswith("box")]
    assert len(box) >= 8
    x = np.array([v.x0 for v in box])
    (lo0, hi0), (lo1, hi1) = design.BOX
    assert np.all((x[:, 8] >= lo0) & (x[:, 8] <= hi0) & (x[:, 9] >= lo1) & (x[:, 9] <= hi1))
    np.testing.assert_array_equal(np.delete(x, [8, 9], axis=1),
                                  np.tile(np.delete(PAPER_X0, [8, 9]), (len(box), 1)))
    np.testing.assert_array_equal(design.box_states(), design.box_states())
    assert not np.array_equal(design.box_states(seed=1), design.box_states())


def test_stabilities_count_agreement_flips_and_not_run():
    names = ["book"] + [f"v{i}" for i in range(10)] + ["control"]
    design_names = names[:-1]
    R, N = "reproduced", "not reproduced"
    verdicts = {
        "A": [R] * 11 + [N],                        # all agree; the control is not counted
        "B": [R] * 10 + [N, R],                     # 10 of 11: settled
        "C": [R] * 9 + [N, N, R],                   # 9 of 11: unsettled, two flips
        "D": [R] + [result.NOT_RUN] * 10 + [R],     # only the book ran: not settled
        "E": [N] * 6 + [result.NOT_RUN] * 5 + [N],  # 6 run, all agree
    }
    st = result.stabilities(verdicts, names, design_names)
    assert (st["A"].agree, st["A"].total, st["A"].settled, st["A"].flips) == (11, 11, True, ())
    assert (st["B"].agree, st["B"].settled, st["B"].flips) == (10, True, ("v9",))
    assert (st["C"].agree, st["C"].settled, st["C"].flips) == (9, False, ("v8", "v9"))
    assert (st["D"].total, st["D"].not_run, st["D"].settled) == (1, 10, False)
    assert (st["E"].agree, st["E"].total, st["E"].not_run, st["E"].settled) == (6, 6, 5, True)
    assert st["C"].text() == "9/11 settings, unsettled"
    assert st["E"].text() == "6/6 settings, settled (5 not run)"
    assert st["A"].verdicts["control"] == N
    with pytest.raises(ValueError, match="settled"):
        result.stabilities(verdicts, names, design_names, settled=0)


def test_share_reads_the_first_percentage():
    assert compute.share("period-4 at 86% of w in [163.3, 186.5]; model: 14% chaotic") == 0.86
    assert np.isnan(compute.share("no fraction here"))


def _study(quantities, meta=None):
    names = ("book", "h/2", "split step", "transient 2x", "grid 2x")
    v = dict(grid=1, every=1)
    m = dict(rules="r", code="c", quantities=list(compute.QUANTITIES), grid_step=0.002,
             design=list(names), variants=[v, v, v, v, dict(v, grid=2)])
    m.update(meta or {})
    return result.Study(names, ("B1",), np.array([["reproduced"]] * 5), np.full((5, 1), 0.5),
                        np.array(quantities, dtype=float), np.full(5, 100.0), m)


def test_moves_name_the_quantities_beyond_one_grid_step():
    # one grid step is 0.2 on the paper's axis (0.1 on the grid 2x)
    q = [[180.0, 290.0, 150.0]] * 5
    same = _study(q)
    assert report.moves(same) == []
    assert "none of the judged frequencies moves" in report.moves_text(report.moves(same))
    moved = _study([q[0], [180.5, 290.0, 150.0], [180.0, 290.15, 150.0],
                    [180.0, 290.0, np.nan], [180.0, 290.15, 150.0]])
    m = report.moves(moved)
    assert ("h/2", "first chaos", 180.5, 180.0) in m
    assert not [x for x in m if x[0] == "split step"]      # 0.15 < one grid step
    assert ("transient 2x", "end of period-1") == m[-1][:2]
    assert report.moves(moved, (("grid 2x", "book"),)) == []   # the coarser grid's step
    text = report.moves_text(m)
    assert "first chaos under h/2" in text and "under split step none does" in text
    assert "B1 share" in report.table_markdown(moved)


def test_the_claims_table_and_sentence_follow_the_verdicts():
    names = ("book", "h/2", "split step", "transient 2x", "grid 2x")
    v = np.array([[R, R], [R, N], [result.NOT_RUN, result.NOT_RUN], [R, R],
                  [result.NOT_RUN, R]], dtype=object)
    s = result.Study(names, ("R1", "R3"), v, np.full((5, 2), 0.5), np.zeros((5, 3)),
                     np.full(5, 100.0), dict(design=list(names)))
    table = report.claims_markdown(s, ("R1", "R3"))
    assert table.splitlines()[0] == "| setting | R1 | R3 |"
    assert f"| h/2 | {R} | {N} |" in table and "| split step | not run | not run |" in table
    st = result.stabilities({c: v[:, j] for j, c in enumerate(s.claims)}, names, names)
    text = report.claims_text(st, ("R1", "R3"))
    assert "R1 3/3 settings, settled (2 not run)" in text
    assert f"R3's verdict ({R}) changes under h/2." in text
    same = result.stabilities({"R1": v[:, 0]}, names, names)
    assert report.claims_text(same, ("R1",)).endswith("no setting changes any of their "
                                                     "verdicts.")


def test_check_current_refuses_a_stale_file():
    from gearmodel.services import store
    now = dict(rules=compute.rules_version(), code=store.code_version())
    assert result.check_current(_study([[1.0] * 3] * 5, now)) is None
    for k in now:
        with pytest.raises(ValueError, match=k):
            result.check_current(_study([[1.0] * 3] * 5, dict(now, **{k: "old"})))


def test_committed_file_is_current_and_covers_every_claim():
    from gearmodel.paper import claims
    s = result.load()
    result.check_current(s)         # fails when the rules or the code changed since
    assert set(s.claims) == set(claims.CLAIMS)
    assert list(s.names[:len(DESIGN)]) == [v.name for v in DESIGN]
    t = result.table()
    book = s.row("book")
    for j, cid in enumerate(s.claims):
        assert t[cid].book == s.verdicts[book, j]
        assert t[cid].agree + len(t[cid].flips) == t[cid].total


@pytest.mark.parametrize("v", [Variant("grid 2x", grid=2), Variant("split", scheme="split"),
                               Variant("thin", every=2)], ids=lambda v: v.name)
def test_inputs_refuse_the_section_34_measurements_off_their_frequencies(v):
    from gearmodel.paper.claims import Inputs
    inp = Inputs(True, variant=v)
    for call in (inp.compare_sections, inp.spectra, lambda: inp.structure("sigmaF_0.12")):
        with pytest.raises(design.NotRun):
            call()
    assert Inputs(True, variant=Variant("book")).variant is None


def test_inputs_run_the_section_34_measurements_under_the_numerical_variants():
    from gearmodel.paper import perturbation as ps
    from gearmodel.paper.claims import Inputs
    inp = Inputs(True, variant=Variant("h/2", step=2))
    assert inp._numerics("x") == ps.Numerics(step=2)
    inp = Inputs(True, variant=Variant("t", transient=2, points=2))
    assert inp._numerics("x") == ps.Numerics(transient=2, points=2)
    rest = Inputs(True, variant=Variant("rest", x0=(0.0,) * 10))
    assert rest._numerics("x") == ps.Numerics(x0=(0.0,) * 10)
    with pytest.raises(design.NotRun, match="paper's state only"):
        rest.structure("sigmaF_0.12")
    assert Inputs(True)._numerics("x") is ps.BOOK


def test_split_step_exponent_and_section_on_a_period_1_orbit():
    # at w_h* = 1.2 the orbit is period-1 and crosses no kink: the split step's tangent
    # exponent is Benettin's, and its section agrees with a fine unsplit step
    from gearmodel import api
    from gearmodel.paper.stability import split
    p = study.case_params("baseline")
    s = dataclasses.replace(study.settings(True), n_transient=200, n_points=4,
                            lyap_transient=100, lyap_periods=200)
    pts, lam, status = split.split_point(p, 1.2, s, 0.05)
    assert status == "ok" and pts.shape == (4, 10)
    fine = api.poincare(p, 1.2, 200, 4, h_max=0.05 / 8)
    assert np.max(np.abs(pts - fine)) < 1e-6
    curve = api.lyapunov_curve(p, np.array([1.2]), 100, 200)
    assert lam < 0 and abs(lam - curve.lam[0]) < 0.1 * abs(curve.lam[0])
    with pytest.raises(ValueError):
        split.split_point(p, -1.0, s, 0.05)


@pytest.mark.slow
def test_two_variants_recomputed_bitwise(tmp_path, monkeypatch):
    # on an empty results cache: every diagram of the two variants is computed again
    s = result.load()
    monkeypatch.setenv("GEARMODEL_CACHE", str(tmp_path))
    for name in ("rest", "box 3"):
        out = compute.judge_variant(design.variant(name))
        i = s.row(name)
        np.testing.assert_array_equal(out["verdicts"], s.verdicts[i])
        np.testing.assert_array_equal(out["shares"], s.shares[i])
        np.testing.assert_array_equal(out["quantities"], s.quantities[i])
        assert float(out["omega_ref"]) == s.omega_ref[i]


@pytest.mark.slow
@pytest.mark.parametrize("args,message", [
    (("stability", "-o", "x.txt"), "--output must end in .npz"),
    (("stability", "--workers", "0", "-o", "x.npz"), "--workers must be >= 1"),
])
def test_cli_bad_input_exits_2_with_one_line(tmp_path, args, message):
    import os
    import subprocess
    import sys
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    env = dict(os.environ, GEARMODEL_CACHE=str(tmp_path / "cache"), PYTHONPATH=root)
    r = subprocess.run([sys.executable, "-m", "gearmodel", *args], capture_output=True,
                       text=True, env=env, cwd=tmp_path)
    assert r.returncode == 2 and message in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
    h = subprocess.run([sys.executable, "-m", "gearmodel", "--help"], capture_output=True,
                       text=True, env=env, cwd=tmp_path)
    assert "gearmodel stability " in h.stdout
