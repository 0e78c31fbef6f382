"""The executed book must be the notebooks' sources, re-executed: a source edited without
re-executing (or an executed notebook edited by hand) fails here."""

from pathlib import Path

import nbformat
import pytest

jupytext = pytest.importorskip("jupytext")

ROOT = Path(__file__).resolve().parents[2]
SOURCES = sorted((ROOT / "notebooks").glob("*.py"))


def _cells(nb):
    return [(c.cell_type, c.source.strip()) for c in nb.cells
            if "injected-parameters" not in c.get("metadata", {}).get("tags", [])]


def test_every_source_has_an_executed_notebook_and_back():
    built = {p.stem for p in (ROOT / "book").glob("*.ipynb")}
    assert SOURCES, "no notebooks/*.py found"
    assert {p.stem for p in SOURCES} == built


@pytest.mark.parametrize("src", SOURCES, ids=[p.stem for p in SOURCES])
def test_executed_notebook_matches_its_source(src):
    executed = nbformat.read(ROOT / "book" / (src.stem + ".ipynb"), as_version=4)
    assert _cells(jupytext.read(src)) == _cells(executed), (
        f"book/{src.stem}.ipynb is out of date: run `make book` (or "
        f"`python tools/build_book.py --only {src.stem}`)")
    code = [c for c in executed.cells if c.cell_type == "code"]
    assert all(c.get("execution_count") for c in code), "book notebook not executed"
    errors = [o for c in code for o in c.get("outputs", []) if o.get("output_type") == "error"]
    assert not errors, f"book/{src.stem}.ipynb holds an error output"
