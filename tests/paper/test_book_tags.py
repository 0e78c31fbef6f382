"""What the HTML book shows of each chapter: parameter, import and nbval-check cells
carry Jupyter Book's "hide-input" tag (their code behind a toggle, their output shown),
papermill's injected cell is tagged too, and the book loads no thebe (offline)."""

import re
from pathlib import Path

import nbformat
import pytest
import yaml

jupytext = pytest.importorskip("jupytext")

from gearmodel.paper import chapters  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
SOURCES = sorted((ROOT / "notebooks").glob("*.py"))


def _code_cells(src):
    return [c for c in jupytext.read(src).cells if c.cell_type == "code"]


@pytest.mark.parametrize("src", SOURCES, ids=[p.stem for p in SOURCES])
def test_plumbing_cells_hide_their_input(src):
    cells = _code_cells(src)
    for c in cells:
        tags = c.metadata.get("tags", [])
        first = next((ln for ln in c.source.splitlines()
                      if ln.strip() and not ln.startswith("#")), "")
        plumbing = ("parameters" in tags or first.startswith(("import ", "from "))
                    or "NBVAL_CHECK_OUTPUT" in c.source)
        if plumbing:
            assert "hide-input" in tags or "remove-input" in tags, (
                f"{src.name}: cell {c.source[:60]!r} shows its code in the book")
    # the calls a reader learns from stay visible: most code cells are untagged (the root
    # page, the findings, shows none: its reader learns the calls in the chapters)
    if src.stem == chapters.root():
        return
    shown = [c for c in cells if not {"hide-input", "remove-input", "remove-cell"}
             & set(c.metadata.get("tags", []))]
    assert shown, f"{src.name}: every code cell is hidden"


def test_injected_parameters_cell_is_hidden(tmp_path):
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell("quick = False", metadata={"tags": ["parameters"]}),
                nbformat.v4.new_code_cell("# Parameters\nquick = True\n",
                                          metadata={"tags": ["injected-parameters"]}),
                nbformat.v4.new_code_cell("print(1)")]
    path = tmp_path / "x.ipynb"
    nbformat.write(nb, str(path))
    assert chapters.hide_injected_parameters(path) == 1
    tags = [c.metadata.get("tags", []) for c in nbformat.read(str(path), as_version=4).cells]
    assert tags == [["parameters"], ["injected-parameters", "hide-input"], []]
    assert chapters.hide_injected_parameters(path) == 0             # idempotent


def test_config_leaves_thebe_out_and_wraps_long_lines():
    cfg = yaml.safe_load((ROOT / "_config.yml").read_text())["sphinx"]["config"]
    assert "sphinx_thebe" not in cfg["extensions"]
    assert {"myst_nb", "sphinx_book_theme", "jupyter_book"} <= set(cfg["extensions"])
    css = (ROOT / "book" / "_assets" / cfg["html_css_files"][0]).read_text()
    assert re.search(r"white-space:\s*pre-wrap", css)


def test_intro_shows_the_picture_the_scorecard_chapter_writes():
    intro = (ROOT / "notebooks" / "intro.py").read_text()
    name = re.search(r"```\{(?:image|figure)\} (\S+)", intro).group(1)
    assert f'savefig("{name}")' in (ROOT / "notebooks" / "08_scorecard.py").read_text()
    # committed with the executed book, so that a build without execution finds it
    assert (ROOT / "book" / name).is_file()


def test_intro_glues_and_shows_its_findings():
    cells = jupytext.read(ROOT / "notebooks" / "intro.py").cells
    code = "\n".join(c.source for c in cells if c.cell_type == "code")
    text = "\n".join(c.source for c in cells if c.cell_type == "markdown")
    assert 'glue.text("findings", findings.summary(' in code
    assert "```{glue:md} findings\n:format: myst\n```" in text
    assert "{doc}`09_maps`" in text and "{doc}`11_readings`" in text


#: the cells whose output is the book's result in words or tables: nbval runs --nbval-lax,
#: so each must carry NBVAL_CHECK_OUTPUT (a comment or the nbval-check-output tag)
CHECKED = (("00_model", 'glue.text("model-imprint"'),
           ("02_temperature", 'glue.text("temperature-opening"'),
           ("06_numerics", 'glue.text("numerics-bounded"'),
           ("06_numerics", 'glue.text("numerics-friction-share"'),
           ("08_scorecard", 'glue.table("tab-scorecard"'),
           ("09_maps", 'glue.text("maps-onset-rule"'),
           ("10_scenario", "scenario.claims_text("),
           ("10_scenario", "scenario.cascade_text("),
           ("10_scenario", "scenario.criticality_markdown("),
           ("10_scenario", "scenario.census_text("),
           ("11_readings", "readings.conclusions("))


def _output_checked(cell):
    return ("NBVAL_CHECK_OUTPUT" in cell.source
            or "nbval-check-output" in cell.metadata.get("tags", []))


@pytest.mark.parametrize("chapter, needle", CHECKED, ids=[f"{c}:{n[:24]}" for c, n in CHECKED])
def test_result_cells_are_checked_by_nbval(chapter, needle):
    cells = [c for c in _code_cells(Path("notebooks") / f"{chapter}.py") if needle in c.source]
    assert len(cells) == 1, f"{chapter}: {len(cells)} cells contain {needle!r}"
    assert _output_checked(cells[0]), f"{chapter}: the cell of {needle!r} is not checked"


def test_the_check_is_seen_in_either_form():
    class Cell:
        def __init__(self, source, tags):
            self.source, self.metadata = source, {"tags": tags}
    assert _output_checked(Cell("# NBVAL_CHECK_OUTPUT\nprint(1)", []))
    assert _output_checked(Cell("print(1)", ["nbval-check-output"]))
    assert not _output_checked(Cell("print(1)", ["nbval-check", "hide-input"]))
