"""A chapter run with an invalid parameter fails in its first code cell, naming it."""

from pathlib import Path

import pytest

jupytext = pytest.importorskip("jupytext")
papermill = pytest.importorskip("papermill")

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.slow
@pytest.mark.parametrize("chapter,params,message", [
    ("02_temperature", {"k_w": float("nan")}, "k_w must be finite"),
    ("03_coulomb", {"mu0": -1.0}, "mu0 must be >= 0"),
    ("01_baseline", {"sampling": "foo"}, "sampling must be one of"),
    ("09_maps", {"scheduler": "threads"}, "scheduler must be"),
])
def test_invalid_parameter_fails_early(tmp_path, chapter, params, message):
    nb = jupytext.read(ROOT / "notebooks" / f"{chapter}.py")
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    src = tmp_path / "in.ipynb"
    jupytext.write(nb, src)
    with pytest.raises(papermill.PapermillExecutionError) as err:
        papermill.execute_notebook(str(src), str(tmp_path / "out.ipynb"),
                                   parameters=dict(params, quick=True), cwd=str(tmp_path),
                                   kernel_name="python3", progress_bar=False)
    assert message in str(err.value)
    out = papermill.iorw.load_notebook_node(str(tmp_path / "out.ipynb"))
    code = [c for c in out.cells if c.cell_type == "code"]
    failed = [i for i, c in enumerate(code)
              if any(o.get("output_type") == "error" for o in c.get("outputs", []))]
    # cells: parameters, injected parameters, then the first cell that builds GearParams
    assert failed == [2]
