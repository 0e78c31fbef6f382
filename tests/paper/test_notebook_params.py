"""A chapter run with an invalid parameter fails in its first code cell, naming it; a
rerun with other parameters never states the default where a parameter was changed."""

from pathlib import Path

import pytest

jupytext = pytest.importorskip("jupytext")
papermill = pytest.importorskip("papermill")

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.slow
@pytest.mark.parametrize("chapter,params,message", [
    ("02_temperature", {"k_w": float("nan")}, "k_w must be finite"),
    ("03_coulomb", {"mu0": -1.0}, "mu0 must be "),
    ("01_baseline", {"sampling": "foo"}, "sampling must be one of"),
    ("09_maps", {"scheduler": "threads"}, "scheduler must be"),
    ("02_temperature", {"kw": 0.3}, "unknown parameter 'kw' for chapter 02_temperature; "
                                    "its parameters are: quick, k_w, k_w_large, kw_mode"),
    ("02_temperature", {"k_w": "abc"}, "k_w must be a number, got 'abc'"),
    ("06_numerics", {"w_demo": -1.0}, "w_demo must be > 0"),
    ("02_temperature", {"quick": "yes"}, "quick must be True or False, got 'yes'"),
])
def test_invalid_parameter_fails_early(tmp_path, chapter, params, message):
    nb = jupytext.read(ROOT / "notebooks" / f"{chapter}.py")
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    src = tmp_path / "in.ipynb"
    jupytext.write(nb, src)
    with pytest.raises(papermill.PapermillExecutionError) as err:
        papermill.execute_notebook(str(src), str(tmp_path / "out.ipynb"),
                                   parameters=dict({"quick": True}, **params),
                                   cwd=str(tmp_path),
                                   kernel_name="python3", progress_bar=False)
    assert message in str(err.value)
    out = papermill.iorw.load_notebook_node(str(tmp_path / "out.ipynb"))
    code = [c for c in out.cells if c.cell_type == "code"]
    failed = [i for i, c in enumerate(code)
              if any(o.get("output_type") == "error" for o in c.get("outputs", []))]
    # cells: parameters, injected parameters, then the first cell that builds GearParams
    assert failed == [2]
    # the message comes alone: one line, no traceback (chapters.ParameterError)
    err_out = [o for o in code[2].outputs if o.get("output_type") == "error"][0]
    assert err_out.ename == "ParameterError" and len(err_out.traceback) == 1


# --------------------------------------------------------------------------------------
# A rerun with other parameters never states the default of a changed parameter (unless
# it says that it is the paper's or the book's value).

#: chapter -> (parameters of the rerun, {parameter: regex of a statement of its default})
RERUNS = {
    "01_baseline": ({"k_w": 0.05}, {"k_w": r"k_w\s*=\s*0(?![.\d])"}),
    "02_temperature": ({"k_w": 0.3, "k_w_large": 0.35, "n_omega": 41},
                       {"k_w": r"k_w\s*=\s*0\.248|kw_0\.248",
                        "k_w_large": r"k_w\s*=\s*0\.32(?!\d)|kw_0\.32(?!\d)",
                        "n_omega": r"\b106 frequencies"}),
    "03_coulomb": ({"mu0": 0.06}, {"mu0": r"mu_?0\s*=\s*0\.05(?!\d)"}),
    "04_smoothed": ({"kappa": 60.0}, {"kappa": r"kappa\s*=\s*50(?![.\d])"}),
    "05_perturbation": ({"sigma_F_large": 0.1, "seed": 7},
                        {"sigma_F_large": r"sd 0\.12|0\.12\^2|sigmaF_0\.12|sigma_F\S* = 0\.12",
                         "seed": r"20240611"}),
    "06_numerics": ({"w_demo": 120.0, "short_transient": 40},
                    {"w_demo": r"w = 110\b", "short_transient": r"\b50 transient periods"}),
    "07_verification": ({"w_periodic": 1.1}, {"w_periodic": r"w_h\*\s*=\s*1\.2\b"}),
    "09_maps": ({"n_omega": 11, "scheduler": "serial"}, {"n_omega": r"\b36 frequencies"}),
    "10_scenario": ({"w_basins": 1.65, "n_grid": 12},
                    {"w_basins": r"omega_h\^\*\$ = 1\.7(?!\d)|axis 165\.6",
                     "n_grid": r"\b24 × 24"}),
    # a search of its own (made by the test: SMALL_SEARCH) instead of the committed one
    "11_readings": ({"search_file": "SMALL_SEARCH"},
                    {"search_file": r"\b1025 readings|\b1024 drawn|seed 20261216"}),
}
#: chapters whose only parameters change no number or sentence (the resolution switch,
#: where the maps are computed)
NOTHING_TO_STATE = {"00_model": {"quick"}, "08_scorecard": {"quick"}, "intro": {"quick"},
                    "12_computing": {"quick"}}
#: a match preceded by one of these (in the same sentence) refers to the stated value
ALLOWED = ("paper's", "book's")


def _texts(nb):
    """Yields the text of every markdown cell and output, without the paper's claims (the
    "the paper's claim" column of a claims table quotes the paper)."""
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            yield cell.source
            continue
        for out in cell.get("outputs", []):
            if out.get("output_type") == "stream":
                yield out["text"]
            elif "data" in out:
                d = out["data"]
                # a glued value (a caption, a table, a chapter's opening) carries its
                # Markdown under papermill's record prefix (myst_nb.glue)
                glued = "application/papermill.record/text/markdown"
                text = d.get("text/markdown") or d.get(glued) or (
                    "" if "image/png" in d or any("image/png" in k for k in d)
                    else d.get("text/plain", ""))
                if "the paper's claim" in text:
                    text = "\n".join("|".join(c for i, c in enumerate(line.split("|"))
                                              if i != 2) for line in text.splitlines())
                yield text


def _misleading(texts, pattern):
    import re
    bad = []
    for text in texts:
        for m in re.finditer(pattern, text):
            before = re.split(r"[.;\n]\s", text[max(0, m.start() - 80):m.start()])[-1]
            line = text[:m.start()].rsplit("\n", 1)[-1]
            # a verdict that starts "Judged at the paper's ..." refers to those values
            if not any(a in before for a in ALLOWED) and "Judged at" not in line:
                bad.append(text[max(0, m.start() - 60):m.end() + 20])
    return bad


def _chapter_stems():
    return sorted(p.stem for p in (ROOT / "notebooks").glob("*.py"))


def papermill_parameters(src, tmp_path):
    """(names papermill infers from the parameters cell, its "Unable to parse" warnings)
    of a percent-format source, converted to a notebook with the python3 kernel."""
    import logging

    nb = jupytext.read(src)
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    path = tmp_path / f"{Path(src).stem}.ipynb"
    jupytext.write(nb, path)
    records = []
    handler = logging.Handler(logging.WARNING)
    handler.emit = records.append
    logger = logging.getLogger("papermill")
    logger.addHandler(handler)
    try:
        found = papermill.inspect_notebook(str(path))
    finally:
        logger.removeHandler(handler)
    return list(found), [r.getMessage() for r in records
                         if "Unable to parse" in r.getMessage()]


@pytest.mark.parametrize("chapter", _chapter_stems())
def test_papermill_parses_every_parameters_line(tmp_path, chapter):
    """papermill injects parameters by its own reading of the cell: a line it cannot
    parse (two "=" on it, e.g. one in a comment) is dropped from its inspection and
    from `papermill --help-notebook` (BOOK_CONVENTIONS.md, "Parameters cells")."""
    import re

    from gearmodel.paper import chapters
    src = ROOT / "notebooks" / f"{chapter}.py"
    names, warnings_ = papermill_parameters(src, tmp_path)
    assert not warnings_, f"{chapter}: papermill cannot parse: " + "; ".join(warnings_)
    # a page without a parameters cell (an appendix) has none
    tagged = re.search(r"""^# %%.*["']parameters["']""", src.read_text(), re.M)
    assert names == (list(chapters.parameters(chapter)) if tagged else [])


def test_papermill_parameters_finds_an_unparsable_line(tmp_path):
    src = tmp_path / "demo.py"
    src.write_text('# %% tags=["parameters"]\nquick = False  # True: fast\n'
                   'mu0 = 0.05  # (S_avg = 0.991 read literally)\nn = None\n\n# %%\nx = 1\n')
    names, warnings_ = papermill_parameters(src, tmp_path)
    assert names == ["quick", "n"]
    assert warnings_ == ["Unable to parse line 2 'mu0 = 0.05  # (S_avg = 0.991 read "
                         "literally)'."]
    src.write_text('# %% tags=["parameters"]\nquick = False  # True: fast\n'
                   'mu0 = 0.05  # S_avg 0.991 read literally\n')
    assert papermill_parameters(src, tmp_path) == (["quick", "mu0"], [])


def test_every_chapter_parameter_is_rerun_or_states_nothing():
    from gearmodel.paper import chapters
    for stem in chapters.names():
        names = set(chapters.parameters(stem))
        if stem in NOTHING_TO_STATE:
            assert names == NOTHING_TO_STATE[stem], stem
        else:
            assert stem in RERUNS, f"{stem} has parameters but no rerun test"


def test_misleading_finds_a_stated_default():
    assert _misleading(["## Figure 13: $k_w = 0.248$"], RERUNS["02_temperature"][1]["k_w"])
    assert not _misleading(["The paper's figure 13 uses $k_w = 0.248$; here 0.3"],
                           RERUNS["02_temperature"][1]["k_w"])


@pytest.mark.slow
@pytest.mark.parametrize("chapter", sorted(RERUNS))
def test_rerun_never_states_the_default_of_a_changed_parameter(tmp_path, chapter):
    from gearmodel.paper import chapters
    params, patterns = RERUNS[chapter]
    if params.get("search_file") == "SMALL_SEARCH":
        from gearmodel.paper import readings as search
        small = search.run(2, 1, seed=3, scheduler="serial", progress=False)
        params = dict(params, search_file=str(small.save(tmp_path / "small.npz")))
    out = tmp_path / f"{chapter}.ipynb"
    chapters.execute(chapters.source(chapter), out, dict(params, quick=True), cwd=tmp_path)
    texts = list(_texts(papermill.iorw.load_notebook_node(str(out))))
    for name, pattern in patterns.items():
        assert not _misleading(texts, pattern), (name, _misleading(texts, pattern))
