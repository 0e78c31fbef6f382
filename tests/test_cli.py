"""The command line: outputs, and bad input as exit status 2 with one line."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(*args, tmp_path):
    env = dict(os.environ, GEARMODEL_CACHE=str(tmp_path / "cache"), PYTHONPATH=ROOT,
               DASK_DISTRIBUTED__COMM__TIMEOUTS__CONNECT="2s")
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


def test_map_writes_data_and_png_and_matches_the_api(tmp_path):
    r = run("map", "--axis", "k_w", "--values", "0:0.3:2", "--n", "3", "--n-transient",
            "20", "--n-points", "8", "--lyap-transient", "10", "--lyap-periods", "20",
            "--scheduler", "serial", "-o", "m.npz", tmp_path=tmp_path)
    assert r.returncode == 0, r.stderr
    from gearmodel import GearParams, maps
    ref = maps.regime_map(GearParams.paper(), "k_w", [0.0, 0.3], np.linspace(1.0, 3.1, 3),
                          maps.MapSettings(20, 8, 10, 20), scheduler="serial",
                          use_cache=False)
    with np.load(tmp_path / "m.npz") as z:
        assert np.array_equal(z["code"], ref.code)
        assert np.array_equal(z["lam"], ref.lam, equal_nan=True)
        meta = json.loads(str(z["meta"]))
        assert meta["axis"] == "k_w" and meta["settings"]["n_points"] == 8
    assert (tmp_path / "m.png").stat().st_size > 1000


@pytest.mark.parametrize("args,message", [
    (("map", "--axis", "k_ww", "--values", "0:1:3", "-o", "x.npz"), "axis must be"),
    (("map", "--axis", "k_w", "--values", "0:1", "-o", "x.npz"), "--values must be"),
    (("map", "--axis", "k_w", "--values", "0.3,0.1", "-o", "x.npz"), "strictly increasing"),
    (("map", "--axis", "mu0", "--values", "0:1:3", "-o", "x.npz"), "needs a friction law"),
    (("map", "--axis", "k_w", "--values", "0:1:3", "--scheduler", "threads", "-o", "x.npz"),
     "scheduler must be"),
    (("map", "--axis", "k_w", "--values", "0:1:3", "--scheduler", "tcp://127.0.0.1:9",
      "--n", "2", "-o", "x.npz"), "gearmodel: error"),
])
def test_map_bad_input_exits_2_with_one_line(tmp_path, args, message):
    r = run(*args, tmp_path=tmp_path)
    assert r.returncode == 2, r.stderr
    assert "Traceback" not in r.stderr
    assert message in r.stderr.strip().splitlines()[-1]


def test_an_unwritable_output_path_exits_2(tmp_path):
    # /proc refuses new files even to root (a chmod'ed folder would not stop root)
    r = run("bifurcation", "--n", "2", "--n-transient", "5", "--n-points", "2", "-o",
            "/proc/gearmodel-test.npz", tmp_path=tmp_path)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert r.stderr.strip().splitlines()[-1].startswith("gearmodel: error:")


def test_every_result_figure_has_a_recipe():
    from gearmodel import figures
    assert figures.numbers() == [4, 5] + list(range(6, 49))


def test_figure_by_number_writes_data_and_png(tmp_path):
    r = run("figure", "21", "--quick", "-o", "f21.npz", tmp_path=tmp_path)
    assert r.returncode == 0, r.stderr
    with np.load(tmp_path / "f21.npz") as z:
        assert set(np.unique(np.round(z["mu"], 12))) <= {-0.05, 0.0, 0.05}  # Coulomb law
        assert json.loads(str(z["meta"]))["figure"] == 21
    assert (tmp_path / "f21.png").stat().st_size > 1000
    bad = run("figure", "3", "-o", "f3.npz", tmp_path=tmp_path)
    assert bad.returncode == 2 and "1-3 are photographs" in bad.stderr.splitlines()[-1]
