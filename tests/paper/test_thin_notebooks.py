"""The chapters stay thin (the house rule): at most 50 code lines each (non-blank,
non-comment lines of code cells) and no loop of logic in a cell; computations, captions
and tables live in gearmodel.paper and gearmodel.viz."""

import ast
from pathlib import Path

import jupytext
import pytest

ROOT = Path(__file__).resolve().parents[2]
SOURCES = sorted((ROOT / "notebooks").glob("*.py"))
MAX_CODE_LINES = 50


def code_lines(nb):
    """Returns the non-blank, non-comment lines of the code cells of ``nb``."""
    return [line for cell in nb.cells if cell.cell_type == "code"
            for line in cell.source.splitlines()
            if line.strip() and not line.strip().startswith("#")]


def loops(nb):
    """Returns the for/while statements of the code cells of ``nb`` (comprehensions,
    which build one value, are not loops of logic)."""
    found = []
    for cell in nb.cells:
        if cell.cell_type == "code":
            found += [n for n in ast.walk(ast.parse(cell.source))
                      if isinstance(n, (ast.For, ast.While, ast.AsyncFor))]
    return found


@pytest.mark.parametrize("src", SOURCES, ids=[p.stem for p in SOURCES])
def test_a_chapter_has_at_most_50_code_lines_and_no_loop(src):
    nb = jupytext.read(src)
    assert len(code_lines(nb)) <= MAX_CODE_LINES, f"{src.name}: {len(code_lines(nb))} lines"
    assert not loops(nb), f"{src.name}: a loop in a code cell"


def test_the_counts_follow_the_cells(tmp_path):
    path = tmp_path / "x.py"
    path.write_text("# %%\nimport math\n\n# a comment\nx = 1\n# %%\nfor i in range(2):\n"
                    "    x += i\n")
    nb = jupytext.read(path)
    assert len(code_lines(nb)) == 4 and len(loops(nb)) == 1
