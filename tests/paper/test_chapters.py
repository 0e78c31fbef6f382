"""Chapter reruns: names, strict parameter checks, notes where a value differs from the
paper's, the claims' "judged at" notes, resolution settings, "none in the range"."""

import math

import numpy as np
import pytest

from gearmodel.paper import analysis, chapters, claims, study

from gearmodel import cli
from gearmodel.dynamics.classify import Regime


@pytest.mark.parametrize("name", ["02", "2", "02_temperature", "temperature",
                                  "notebooks/02_temperature.py"])
def test_resolve_accepts_number_stem_and_word(name):
    assert chapters.resolve(name) == "02_temperature"


def test_resolve_unknown_names_the_chapters():
    with pytest.raises(ValueError, match="unknown chapter 'xx'; known: intro, 00_model, "):
        chapters.resolve("xx")


def test_parameters_are_read_from_the_parameters_cell():
    p = chapters.parameters("02")
    assert list(p)[:4] == ["quick", "k_w", "k_w_large", "kw_mode"]
    assert p["k_w"].default == 0.248 and p["kw_mode"].default == "amplitude"
    assert p["quick"].default is False
    assert "figures 13-19" in p["k_w"].comment


def test_every_chapter_has_quick_and_the_sweep_chapters_expose_resolution():
    for stem in chapters.names():
        assert "quick" in chapters.parameters(stem), stem
    for stem in ("01_baseline", "02_temperature", "03_coulomb", "04_smoothed",
                 "05_perturbation", "09_maps"):
        p = chapters.parameters(stem)
        assert {"n_omega", "n_transient", "n_points"} <= set(p), stem
        assert all(p[n].default is None for n in ("n_omega", "n_transient", "n_points"))


@pytest.mark.parametrize("pairs,message", [
    ([("kw", "0.3")], "unknown parameter 'kw' for chapter 02_temperature; its parameters "
                      "are: quick, k_w, k_w_large, kw_mode"),
    ([("quick", "yes")], "quick must be True or False, got 'yes'"),
    ([("quick", "no")], "quick must be True or False, got 'no'"),
    ([("quick", "1")], "quick must be True or False, got '1'"),
    ([("k_w", "abc")], "k_w must be a number, got 'abc'"),
    ([("n_omega", "2.5")], "n_omega must be an integer or None, got '2.5'"),
])
def test_parse_is_strict(pairs, message):
    with pytest.raises(chapters.ParameterError) as err:
        chapters.parse("02", pairs)
    assert str(err.value).startswith(message)


def test_parse_types_follow_the_defaults():
    v = chapters.parse("02", [("quick", "true"), ("k_w", "0.3"), ("kw_mode", "phase"),
                              ("n_omega", "41"), ("n_points", "None")])
    assert v == {"quick": True, "k_w": 0.3, "kw_mode": "phase", "n_omega": 41,
                 "n_points": None}
    assert chapters.parse("05", [("seed", "7")]) == {"seed": 7}
    assert chapters.parse("09", [("scheduler", "serial")]) == {"scheduler": "serial"}


@pytest.mark.parametrize("chapter,values,message", [
    ("02", {"kw": 0.3}, "unknown parameter 'kw'"),
    ("02", {"quick": "yes"}, "quick must be True or False, got 'yes'"),
    ("02", {"k_w": "abc"}, "k_w must be a number, got 'abc'"),
    ("02", {"k_w": -0.5}, "k_w must be >= 0"),
    ("02", {"k_w_large": float("nan")}, "k_w_large must be finite"),
    ("02", {"k_w_large": -1.0}, "k_w_large: k_w must be >= 0"),
    ("02", {"kw_mode": "both"}, "kw_mode must be one of"),
    ("01", {"bearing": -1.0}, "eta_px must be "),
    ("02", {"n_omega": 1}, "n_omega must be an integer >= 2"),
    ("05", {"seed": 1.5}, "seed must be an integer"),
    ("06", {"w_demo": 0.0}, "w_demo must be > 0"),
    ("07", {"w_chaotic": True}, "w_chaotic must be a number"),
    ("09", {"scheduler": "threads"}, "scheduler must be 'serial', 'local'"),
])
def test_check_rejects_names_types_and_ranges(chapter, values, message):
    with pytest.raises(chapters.ParameterError, match=message):
        chapters.check(chapter, values)


def test_check_ignores_ipython_names_modules_and_private_names():
    import numpy
    ns = {"np": numpy, "_": 3, "_i1": "x", "k_w": 0.3, "quick": True, "chapters": chapters,
          "f": lambda: 0}
    run = chapters.check("02", ns)
    assert run.changed == {"k_w": 0.3}
    assert run.values["k_w_large"] == 0.32


def test_parameter_error_shows_as_one_line_in_ipython():
    err = chapters.ParameterError("k_w must be a number, got 'abc'")
    assert err._render_traceback_() == ["ParameterError: k_w must be a number, got 'abc'"]
    assert isinstance(err, ValueError)


def test_paper_note_only_where_a_value_differs():
    run = chapters.check("02", {"k_w": 0.3})
    assert run.paper_note("k_w") == " (the paper's figure: k_w = 0.248)"
    assert run.paper_note("k_w_large") == ""
    assert chapters.check("02", {}).paper_note("k_w", "k_w_large") == ""
    assert chapters.check("05", {"seed": 7}).paper_note("seed") == \
        " (the book's figure: seed = 20240611)"


def test_judged_at_matches_the_chapters_defaults():
    # a claim is judged at the value a chapter uses by default, so a default run has no
    # "judged at" note and a changed one always has
    defaults = {}
    for stem in chapters.names():
        for name, par in chapters.parameters(stem).items():
            defaults.setdefault(name, set()).add(par.default)
    owner = {"B": "01", "K": "02", "C": "03", "S": "04", "R": "05", "X": "01"}
    for cid, at in claims.JUDGED_AT.items():
        run = chapters.check(owner[cid[0]], {})
        for name, value in at.items():
            assert run.values[name] == value, (cid, name)
        assert claims.judged_note(cid, run.values) == "", cid


def test_judged_note_says_at_which_values_and_what_ran():
    ran = chapters.check("02", {"k_w": 0.3}).values
    assert claims.judged_note("K1", ran) == \
        "Judged at the paper's k_w = 0.248; you ran k_w = 0.3."
    assert claims.judged_note("K3", ran) == ""
    ran = chapters.check("03", {"mu0": 0.1, "n_omega": 41}).values
    assert claims.judged_note("C2", ran) == (
        "Judged at the book's mu0 = 0.05; you ran mu0 = 0.1; judged at the book's "
        "resolution; you ran n_omega = 41.")


def test_evaluate_prefixes_the_note(monkeypatch):
    fake = [claims.Verdict("K1", "3.2", "claim", claims.R, "evidence"),
            claims.Verdict("K3", "3.2", "claim", claims.R, "other")]
    monkeypatch.setattr(claims, "_evaluate", lambda quick, sections: fake)
    out = claims.evaluate(True, ("3.2",), ran={"k_w": 0.3, "k_w_large": 0.32})
    assert out[0].evidence == ("**Judged at the paper's k_w = 0.248; you ran k_w = 0.3.** "
                               "evidence")
    assert out[1].evidence == "other"
    assert claims.evaluate(True, ("3.2",)) == fake


def test_settings_take_the_resolution_parameters():
    s = study.settings(True, n_omega=41, n_transient=100, n_points=8)
    assert (s.n_omega, s.n_transient, s.n_points) == (41, 100, 8)
    assert s.lyap_periods == study.QUICK.lyap_periods
    assert study.settings(True) is study.QUICK
    assert study.settings(False, "sensitivity", seed=5).seed == 5
    with pytest.raises(ValueError, match="n_omega must be an integer >= 2"):
        study.settings(True, n_omega=1)
    with pytest.raises(ValueError, match="kind must be one of"):
        study.settings(True, "fine")


def test_nan_reads_none_in_the_range():
    assert analysis.w_text(float("nan")) == "none in the range"
    assert analysis.w_text(163.34) == "163.3"
    assert analysis.w_text(1.6764, ".3f") == "1.676"


class _Bif:
    def __init__(self, n):
        self.omega = np.linspace(1.0, 2.0, n)
        self.diverged = np.zeros(n, bool)


class _Diagram:
    def __init__(self, regimes):
        self.case, self.regimes, self.bif = "x", regimes, _Bif(len(regimes))
        self.paper_omega = self.bif.omega * 100


def test_summary_writes_none_in_the_range_not_nan():
    d = _Diagram([Regime("period-1", 1, 1)] * 5)
    row = study.summary([d], ("first period-4", "first chaos", "last chaos"))[0]
    assert row == ("x", "none in the range", "none in the range", "none in the range")
    assert "nan" not in " ".join(map(str, row))
    d2 = _Diagram([Regime("period-1", 1, 1), Regime("period-4", 4, 4)])
    assert study.summary([d2], ("first period-4",), names=["mine"])[0] == ("mine", "200.0")


def test_cli_chapter_errors_are_one_line_exit_2(capsys):
    for argv, message in ((["chapter", "02", "-p", "kw", "0.3"], "unknown parameter 'kw'"),
                          (["chapter", "02", "-p", "quick", "yes"], "quick must be True"),
                          (["chapter", "02", "-p", "k_w", "abc"], "k_w must be a number"),
                          (["chapter", "99"], "unknown chapter '99'")):
        assert cli.main(argv) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and err.startswith("gearmodel: error: ") \
            and message in err, err


def test_judged_note_number_formatting():
    assert math.isclose(claims.JUDGED_AT["K1"]["k_w"], 0.248)
    ran = chapters.check("05", {"seed": 7}).values
    assert claims.judged_note("R1", ran) == \
        "Judged at the book's seed = 20240611; you ran seed = 7."


def test_build_book_executes_through_the_shared_code(monkeypatch, tmp_path):
    import importlib.util
    spec = importlib.util.spec_from_file_location("build_book", chapters.repository() / "tools" /
                                                  "build_book.py")
    bb = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bb)
    calls = []
    monkeypatch.setattr(chapters, "execute", lambda *a, **k: calls.append((a, k)) or 1.5)
    assert bb.execute(chapters.source("02"), tmp_path, True) == 1.5
    (src, out), kw = calls[0]
    assert out == tmp_path / "02_temperature.ipynb" and kw["parameters"] == {"quick": True}


@pytest.mark.slow
def test_cli_chapter_html_uses_the_books_theme_and_offline_mathjax(tmp_path):
    import subprocess
    import sys
    exe = chapters.repository() / ".venv" / "bin" / "gearmodel"
    cmd = [str(exe)] if exe.exists() else [sys.executable, "-m", "gearmodel"]
    res = subprocess.run(cmd + ["chapter", "model", "--quick", "--html", "-o", str(tmp_path)],
                         capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stderr
    assert (tmp_path / "00_model.ipynb").exists()
    page = tmp_path / "00_model_html" / "_build" / "html" / "00_model.html"
    html = page.read_text()
    assert "gearmodel: a reproduction of a braiding-machine gear model</title>" in html
    assert "My Jupyter Book" not in html
    assert 'src="_static/mathjax/tex-chtml.js' in html and "cdn.jsdelivr" not in html
    assert (page.parent / "_static" / "mathjax" / "tex-chtml.js").exists()


def test_build_key_follows_source_parameters_and_code(tmp_path, monkeypatch):
    import nbformat
    src = tmp_path / "99_x.py"
    src.write_text("# %%\nx = 1\n")
    k = chapters.build_key(src)
    assert k == chapters.build_key(src, {})
    assert k != chapters.build_key(src, {"quick": True})
    out = tmp_path / "99_x.ipynb"
    assert not chapters.up_to_date(src, out)                 # nothing executed yet
    nb = nbformat.v4.new_notebook()
    nb.metadata["gearmodel"] = {"build_key": k}
    nbformat.write(nb, out)
    assert chapters.up_to_date(src, out)
    assert not chapters.up_to_date(src, out, {"quick": True})
    src.write_text("# %%\nx = 2\n")                          # the source changed
    assert not chapters.up_to_date(src, out)
    # a change anywhere in the package changes the key (here: a stand-in package root)
    fake = tmp_path / "root"
    (fake / "gearmodel").mkdir(parents=True)
    (fake / "gearmodel" / "a.py").write_text("A = 1\n")
    (fake / "requirements.txt").write_text("numpy\n")
    monkeypatch.setenv(chapters.ROOT_VARIABLE, str(fake))
    k1 = chapters.build_key(src)
    (fake / "gearmodel" / "a.py").write_text("A = 2\n")
    k2 = chapters.build_key(src)
    assert k2 != k1
    data = fake / "gearmodel" / "paper" / "readings" / "data"     # the package's data
    data.mkdir(parents=True)
    (data / "search.npz").write_bytes(b"x")
    assert chapters.build_key(src) not in (k1, k2)


def test_repository_is_explicit_or_named_or_found_above_the_working_directory(
        tmp_path, monkeypatch):
    here = chapters.repository()
    assert (here / "_toc.yml").is_file() and (here / "notebooks").is_dir()
    assert chapters.repository(tmp_path) == tmp_path.resolve()
    monkeypatch.setenv(chapters.ROOT_VARIABLE, str(tmp_path))
    assert chapters.repository() == tmp_path.resolve()
    monkeypatch.delenv(chapters.ROOT_VARIABLE)
    monkeypatch.chdir(here / "notebooks")                   # found above the folder
    assert chapters.repository() == here
    monkeypatch.chdir(tmp_path)
    import sys
    monkeypatch.setattr(sys, "prefix", str(here / ".venv"))  # make venv's layout: found
    assert chapters.repository() == here
    monkeypatch.setattr(sys, "prefix", str(tmp_path / "venv"))
    with pytest.raises(FileNotFoundError, match="no repository of the book at or above"):
        chapters.repository()
    with pytest.raises(FileNotFoundError, match="root is not a folder"):
        chapters.repository(tmp_path / "missing")


def test_toc_files_reads_the_file_entries_in_book_order(tmp_path):
    toc = tmp_path / "_toc.yml"
    toc.write_text("format: jb-book\nroot: intro\nparts:\n"
                   "  - caption: A\n    chapters:\n      - file: 00_a\n      - file: 01_b\n"
                   "        sections:\n          - file: 01_b_more\n"
                   "  - caption: B\n    chapters:\n      - file: 02_c\n")
    assert chapters.toc_files(toc) == ["00_a", "01_b", "01_b_more", "02_c"]


def test_toc_root_reads_the_root_page(tmp_path):
    toc = tmp_path / "_toc.yml"
    toc.write_text("format: jb-book\nroot: intro\nchapters:\n  - file: 00_a\n")
    assert chapters.toc_root(toc) == "intro"
    toc.write_text("format: jb-book\nchapters:\n  - file: 00_a\n")
    assert chapters.toc_root(toc) is None


def test_every_notebook_is_a_chapter_of_the_toc_and_back():
    on_disk = sorted(p.stem for p in (chapters.repository() / "notebooks").glob("*.py"))
    assert sorted(chapters.names()) == on_disk
    assert len(set(chapters.names())) == len(chapters.names())
    # the root page is a notebook executed like the chapters, first in book order
    assert chapters.root() == "intro" == chapters.names()[0]


def test_the_root_page_resolves_and_checks_like_a_chapter():
    assert chapters.resolve("intro") == "intro"
    assert chapters.resolve("notebooks/intro.py") == "intro"
    assert list(chapters.parameters("intro")) == ["quick"]
    assert chapters.check("intro", {"quick": True}).values == {"quick": True}
    with pytest.raises(chapters.ParameterError, match="unknown parameter 'k_w'"):
        chapters.check("intro", {"k_w": 0.3})


def test_build_schedule_names_chapters_of_the_book():
    known = set(chapters.names())
    assert set(chapters.BUILD_FIRST) | set(chapters.BUILD_LAST) <= known
    after = {d for deps in chapters.BUILD_AFTER.values() for d in deps}
    assert set(chapters.BUILD_AFTER) | after <= known
    assert chapters.build_order(["08_scorecard", "00_model", "09_maps", "05_perturbation"]) \
        == ["05_perturbation", "09_maps", "00_model", "08_scorecard"]
    # the root page reads the scorecard's and the search's results: it comes last
    assert chapters.build_order(["intro", "11_readings", "08_scorecard", "00_model"]) \
        == ["11_readings", "00_model", "08_scorecard", "intro"]
    assert {"08_scorecard", "11_readings"} <= set(chapters.BUILD_AFTER["intro"])
    assert chapters.build_order(chapters.names())[-1] == chapters.root()


def test_a_page_built_alone_reads_the_bibliography_and_quiets_references_elsewhere(tmp_path):
    (tmp_path / "_config.yml").write_text(
        'bibtex_bibfiles: ["../references.bib"]\n'
        'sphinx:\n  config:\n    suppress_warnings: ["mystnb.unknown_mime_type"]\n')
    c = chapters.page_config(tmp_path)
    assert c["bibtex_bibfiles"] == [str(tmp_path / "references.bib")]
    warnings = c["sphinx"]["config"]["suppress_warnings"]
    assert warnings[0] == "mystnb.unknown_mime_type"
    assert set(chapters.PAGE_ALONE_WARNINGS) <= set(warnings)
    (tmp_path / "_config.yml").write_text("title: x\n")        # no bibliography, no sphinx
    assert chapters.page_config(tmp_path)["sphinx"]["config"]["suppress_warnings"] == \
        list(chapters.PAGE_ALONE_WARNINGS)
