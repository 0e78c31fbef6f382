"""The command line: outputs, and bad input as exit status 2 with one line."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(*args, tmp_path):
    env = dict(os.environ, GEARMODEL_CACHE=str(tmp_path / "cache"), PYTHONPATH=ROOT)
    return subprocess.run([sys.executable, "-m", "gearmodel", *args], capture_output=True,
                          text=True, env=env, cwd=tmp_path)


def test_bifurcation_writes_data_and_png(tmp_path):
    r = run("bifurcation", "--n", "3", "--n-transient", "20", "--n-points", "4",
            "--k_w", "0.1", "-o", "b.npz", tmp_path=tmp_path)
    assert r.returncode == 0, r.stderr
    with np.load(tmp_path / "b.npz") as z:
        assert z["points"].shape == (3, 4, 10)
        assert json.loads(str(z["meta"]))["params"]["k_w"] == 0.1
    assert (tmp_path / "b.png").stat().st_size > 1000


@pytest.mark.parametrize("args,message", [
    (("bifurcation", "--k_w", "nan", "-o", "x.npz"), "k_w must be finite"),
    (("bifurcation", "--friction", "foo", "-o", "x.npz"), "invalid choice"),
    (("bifurcation", "--n", "0", "-o", "x.npz"), "--n must be >= 1"),
    (("bifurcation", "--w-min", "2", "--w-max", "1", "-o", "x.npz"), "--w-min < --w-max"),
    (("bifurcation", "-o", "nowhere/x.npz"), "does not exist"),
    (("lyapunov", "--h-max", "0", "--n", "2", "-o", "x.npz"), "h_max must be > 0"),
    (("lyapunov", "--gamma_px", "-1", "-o", "x.npz"), "gamma_px must be >= 0"),
])
def test_bad_input_exits_2_with_one_line(tmp_path, args, message):
    r = run(*args, tmp_path=tmp_path)
    assert r.returncode == 2
    assert "Traceback" not in r.stderr
    assert message in r.stderr.strip().splitlines()[-1]   # one readable line, last


def test_help_lists_every_parameter(tmp_path):
    r = run("bifurcation", "--help", tmp_path=tmp_path)
    from gearmodel import GearParams
    for name, *_ in GearParams.describe():
        assert f"--{name}" in r.stdout
