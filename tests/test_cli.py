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


@pytest.fixture
def here(tmp_path, monkeypatch, capsys):
    """Runs the command line in this process (``gearmodel.cli.main``, what the console
    script and ``python -m gearmodel`` call): for the bad-input paths, which end before
    any computation, without a new interpreter each. Returns (returncode, stdout,
    stderr) as ``subprocess.run`` would."""
    import signal
    from types import SimpleNamespace

    from gearmodel.cli import main
    monkeypatch.setenv("GEARMODEL_CACHE", str(tmp_path / "cache"))
    monkeypatch.chdir(tmp_path)
    handler = signal.getsignal(signal.SIGINT)

    def call(*args):
        capsys.readouterr()
        try:
            code = main(list(args))
        except SystemExit as exc:        # argparse: usage errors and --help
            code = exc.code
        finally:
            signal.signal(signal.SIGINT, handler)
        out = capsys.readouterr()
        return SimpleNamespace(returncode=code, stdout=out.out, stderr=out.err)
    return call


def test_the_in_process_runner_sees_what_a_subprocess_sees(tmp_path, here):
    args = ("bifurcation", "--n", "0", "-o", "x.npz")
    sub, inner = run(*args, tmp_path=tmp_path), here(*args)
    assert (sub.returncode, sub.stdout, sub.stderr) == (
        inner.returncode, inner.stdout, inner.stderr)
    assert inner.returncode == 2 and inner.stderr.count("\n") == 1


def test_bifurcation_writes_data_and_png(tmp_path):
    r = run("bifurcation", "--n", "3", "--n-transient", "20", "--n-points", "4",
            "--k_w", "0.1", "-o", "b.npz", tmp_path=tmp_path)
    assert r.returncode == 0, r.stderr
    with np.load(tmp_path / "b.npz") as z:
        assert z["points"].shape == (3, 4, 10)
        assert json.loads(str(z["meta"]))["params"]["k_w"] == 0.1
    assert (tmp_path / "b.png").stat().st_size > 1000


@pytest.mark.parametrize("command", ["bifurcation", "lyapunov"])
def test_one_frequency_writes_its_png_without_a_warning(tmp_path, command):
    # --n 1 runs w_min alone: the plot keeps matplotlib's limits (equal ones warned)
    r = run(command, "--n", "1", "--n-transient", "5", "-o", "one.npz", tmp_path=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "Warning" not in r.stderr, r.stderr
    with np.load(tmp_path / "one.npz") as z:
        assert z["omega"].tolist() == [1.0]
    assert (tmp_path / "one.png").stat().st_size > 1000


@pytest.mark.parametrize("args,message", [
    (("bifurcation", "--k_w", "nan", "-o", "x.npz"), "k_w must be finite"),
    (("bifurcation", "--friction", "foo", "-o", "x.npz"), "invalid choice"),
    (("bifurcation", "--n", "0", "-o", "x.npz"), "--n must be >= 1"),
    (("bifurcation", "--w-min", "2", "--w-max", "1", "-o", "x.npz"), "--w-min < --w-max"),
    (("bifurcation", "-o", "nowhere/x.npz"), "does not exist"),
    (("lyapunov", "--h-max", "0", "--n", "2", "-o", "x.npz"), "h_max must be > 0"),
    (("lyapunov", "--gamma_px", "-1", "-o", "x.npz"), "gamma_px must be >= 0"),
])
def test_bad_input_exits_2_with_one_line(here, args, message):
    r = here(*args)
    assert r.returncode == 2
    assert "Traceback" not in r.stderr
    assert message in r.stderr.strip().splitlines()[-1]   # one readable line, last


def test_help_lists_every_parameter_with_hyphens_and_its_range(here):
    r = here("bifurcation", "--help")
    from gearmodel import GearParams
    for row in GearParams.describe():
        assert "--" + row.name.replace("_", "-") in r.stdout
    assert "[0, 1)" in " ".join(r.stdout.split())          # eps's range


def test_top_level_help_gives_each_command_its_purpose_and_an_example(here):
    r = here("--help")
    assert r.returncode == 0
    for command in ("bifurcation", "lyapunov", "map", "continue", "figure", "chapter",
                    "cache"):
        assert f"gearmodel {command} " in r.stdout, command
    assert ". .venv/bin/activate" in r.stdout


@pytest.mark.parametrize("args,message", [
    (("bifurcation", "--kw", "0.3", "-o", "x.npz"), "did you mean --k-w?"),
    (("lyapunov", "--mu", "0.1", "-o", "x.npz"), "did you mean --mu0?"),   # not mu0
    (("bifurcation", "--n-tran", "3", "-o", "x.npz"), "did you mean --n-transient?"),
    (("bifurcation", "--sigma_f", "0.1", "-o", "x.npz"), "did you mean --sigma-F?"),
    (("mapp", "--n", "2"), "did you mean map?"),
    # a typo is named before the missing -o that argparse checks first
    (("bifurcation", "--w_mn", "5"), "unrecognized argument --w_mn (did you mean --w-min?)"),
    (("lyapunov", "--n-tran=3"), "unrecognized argument --n-tran (did you mean --n-transient?)"),
    (("bifurcation", "--k-w", "0.2"), "required: -o/--output"),
    (("--n", "3", "bifurcation"), "give the command first"),
    (("bifurcation", "--friction", "colomb", "-o", "x.npz"), "did you mean coulomb?"),
    (("bifurcation", "--eps", "abc", "-o", "x.npz"), "invalid float value: 'abc'"),
    (("bifurcation", "--eps", "2", "-o", "x.npz"), "eps must be in [0, 1)"),
    (("bifurcation", "--k_w", "-0.5", "-o", "x.npz"), "k_w must be >= 0"),
    (("bifurcation", "--k-w", "-0.5", "-o", "x.npz"), "k_w must be >= 0"),
    (("bifurcation", "--n", "2000000000", "-o", "x.npz"), "GB available"),
    (("map", "--axis", "k_w", "--values", "0,1", "--n", "2000000000", "-o", "x.npz"),
     "GB available"),
    (("bifurcation", "-o", "x.txt"), "--output must end in .npz or .csv"),
])
def test_a_user_mistake_is_one_line_with_a_hint_and_status_2(here, args, message):
    r = here(*args)
    assert r.returncode == 2, r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr                        # no usage block, no traceback
    assert message in lines[0]
    if "did you mean" in message or "invalid" in message:
        assert "--help'" in lines[0]


def test_both_spellings_set_the_parameter_and_options_are_never_abbreviated():
    from gearmodel import cli
    ap = cli.build_parser()
    for spelling in ("--k-w", "--k_w"):
        assert ap.parse_args(["bifurcation", spelling, "0.3", "-o", "x.npz"]).k_w == 0.3
    a = ap.parse_args(["map", "--axis", "k_w", "--values", "0,1", "--n_transient", "5",
                       "--sigma-F", "0.01", "--w_min", "1.5", "-o", "x.npz"])
    assert (a.n_transient, a.sigma_F, a.w_min) == (5, 0.01, 1.5)
    with pytest.raises(SystemExit):
        ap.parse_args(["lyapunov", "--mu", "0.1", "-o", "x.npz"])


def test_the_title_says_what_differs_from_the_paper():
    from gearmodel import GearParams
    from gearmodel.cli import outputs
    assert outputs.changes(GearParams.paper()) == "the paper's values"
    assert outputs.changes(GearParams.paper(k_w=0.3, friction="coulomb")) == \
        "k_w = 0.3 (paper: 0), friction = coulomb (paper: none)"


def test_the_cli_threshold_is_the_books_one_definition():
    from gearmodel import api
    from gearmodel.cli import parser
    from gearmodel.paper import study
    from gearmodel.paper.claims import BOOK
    from gearmodel.services import maps
    # one definition (api.CHAOS_THRESHOLD); the others are the same object, not a copy
    assert maps.MapSettings.chaos_threshold is api.CHAOS_THRESHOLD
    assert study.CHAOS_THRESHOLD is api.CHAOS_THRESHOLD
    assert BOOK.chaos == api.CHAOS_THRESHOLD
    ap = parser.build_parser()
    assert ap.parse_args(["lyapunov", "-o", "x.npz"]).chaos_threshold == api.CHAOS_THRESHOLD


def test_the_pngs_carry_the_threshold_line_and_both_maps():
    import matplotlib
    matplotlib.use("Agg")
    from gearmodel import GearParams, api
    from gearmodel.cli import outputs
    from gearmodel.services import maps
    from gearmodel.viz import sweeps
    p = GearParams.paper(k_w=0.248)
    c = api.LyapunovCurve(np.array([1.0, 2.0]), np.array([0.01, -0.01]), ["ok", "ok"],
                          p.to_dict())
    fig = sweeps.lyapunov_figure(c, p, outputs.changes(p), 2e-3)
    ax = fig.axes[0]
    assert "k_w = 0.248 (paper: 0)" in ax.get_title()
    assert any(np.allclose(line.get_ydata(), 2e-3) for line in ax.get_lines())
    m = maps.RegimeMap("k_w", np.array([0.0, 0.1]), np.array([1.0, 2.0]),
                       np.zeros((2, 2), dtype=np.int8), np.ones((2, 2), dtype=np.int16),
                       np.array([[0.1, -0.1], [np.nan, 0.0]]), np.zeros((2, 2)), p.to_dict(),
                       {})
    fig = sweeps.map_figure(m, p, "k_w", "t")
    titles = [a.get_title() for a in fig.axes]
    assert titles[0].startswith("(a) regime") and titles[1].startswith("(b) maximal")
    assert len(fig.axes) == 3 and fig.axes[2].get_ylabel() == r"$\lambda_{max}$"  # colour bar


def test_csv_export_has_the_documented_columns(tmp_path):
    r = run("bifurcation", "--n", "3", "--n-transient", "20", "--n-points", "4", "-o",
            "b.csv", tmp_path=tmp_path)
    assert r.returncode == 0, r.stderr
    import csv
    rows = list(csv.reader(open(tmp_path / "b.csv")))
    assert rows[0] == ["omega_h", "w_paper", "period_k"] + [f"x{i}" for i in range(1, 11)] \
        + ["status"]
    assert len(rows) == 1 + 3 * 4 and rows[1][2] == "20" and rows[1][-1] == "ok"
    assert json.loads((tmp_path / "b.json").read_text())["params"]["k_w"] == 0.0
    assert (tmp_path / "b.png").stat().st_size > 1000
    r = run("lyapunov", "--n", "2", "--n-transient", "5", "--n-periods", "5", "-o", "l.csv",
            tmp_path=tmp_path)
    rows = list(csv.reader(open(tmp_path / "l.csv")))
    assert rows[0] == ["omega_h", "w_paper", "lambda_max", "lambda_err", "status"]
    assert len(rows) == 3
    from gearmodel import GearParams, lyapunov_curve
    ref = lyapunov_curve(GearParams.paper(), np.linspace(1.0, 3.1, 2), 5, 5)
    assert [float(x[2]) for x in rows[1:]] == ref.lam.tolist()   # every digit kept
    # 5 periods are fewer intervals than two blocks need: no error, said as NaN
    assert [x[3] for x in rows[1:]] == ["nan", "nan"]


def _cpu_seconds(pid):
    with open(f"/proc/{pid}/stat") as fh:
        f = fh.read().rsplit(")", 1)[1].split()
    return (int(f[11]) + int(f[12])) / os.sysconf("SC_CLK_TCK")


def _start(args, tmp_path, cache):
    env = dict(os.environ, GEARMODEL_CACHE=str(cache), PYTHONPATH=ROOT)
    return subprocess.Popen([sys.executable, "-m", "gearmodel", *args], cwd=tmp_path,
                            env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)


def _interrupt(proc, ready):
    """Sends SIGINT once ``ready()`` and returns (seconds to exit, stdout, stderr)."""
    import signal
    import time
    t_end = time.time() + 120
    while not ready() and proc.poll() is None and time.time() < t_end:
        time.sleep(0.1)
    assert proc.poll() is None, "finished before it could be interrupted"
    proc.send_signal(signal.SIGINT)
    t0 = time.time()
    out, err = proc.communicate(timeout=60)
    return time.time() - t0, out, err


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_ctrl_c_stops_a_sweep_at_once_with_one_line_and_status_130(tmp_path):
    proc = _start(["bifurcation", "--n", "3000", "--no-cache", "-o", "int.npz"], tmp_path,
                  tmp_path / "cache")
    # interrupt once it has spent 3 CPU-seconds: past the imports, well inside the sweep
    dt, out, err = _interrupt(proc, lambda: _cpu_seconds(proc.pid) > 3.0)
    assert proc.returncode == 130
    assert err.strip().splitlines() == ["gearmodel: interrupted; nothing written"]
    assert dt < 2.5           # a block or two, on a machine shared with others
    assert not (tmp_path / "int.npz").exists()


@pytest.mark.slow
@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_ctrl_c_keeps_the_finished_map_rows_and_a_rerun_says_so(tmp_path):
    cache = tmp_path / "cache"
    args = ["map", "--axis", "k-w", "--values", "0:0.3:6", "--n", "30", "--n-transient",
            "300", "--n-points", "16", "--lyap-transient", "200", "--lyap-periods", "300",
            "--scheduler", "serial", "-o", "m.npz"]
    proc = _start(args, tmp_path, cache)
    dt, out, err = _interrupt(proc, lambda: len(list(cache.glob("*.json"))) >= 1)
    assert proc.returncode == 130 and dt < 2.5
    line, = err.strip().splitlines()
    done = int(line.split("; ")[1].split()[0])
    assert 1 <= done < 6 and "of 6 map rows finished and are in the cache" in line
    again = run(*args, tmp_path=tmp_path)
    assert again.returncode == 0, again.stderr
    # the rows that finished were stored (one more if Ctrl-C came between its store and
    # its count)
    first = again.stdout.splitlines()[0]
    assert first.endswith(" of 6 rows came from the cache"), again.stdout
    assert int(first.split()[0]) in (done, done + 1)


@pytest.mark.slow
def test_the_console_script_runs_a_map_on_a_fresh_numba_cache(tmp_path):
    # the default local cluster spawns workers that re-import the console script (and so
    # numba) before dask applies their environment: a NUMBA_NUM_THREADS there made the
    # first compilation fail with "Cannot set NUMBA_NUM_THREADS to a different value"
    script = os.path.join(os.path.dirname(sys.executable), "gearmodel")
    env = dict(os.environ, GEARMODEL_CACHE=str(tmp_path / "cache"),
               NUMBA_CACHE_DIR=str(tmp_path / "numba"), TQDM_DISABLE="1")
    env.pop("NUMBA_NUM_THREADS", None)
    r = subprocess.run([script, "map", "--axis", "k_w", "--values", "0,0.1", "--n", "9",
                        "--engine", "direct", "--workers", "2", "-o", "t.npz"],
                       capture_output=True, text=True, env=env, cwd=tmp_path, timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    assert "Traceback" not in r.stderr
    with np.load(tmp_path / "t.npz") as z:
        assert z["code"].shape == (2, 9)


def test_map_writes_data_and_png_and_matches_the_api(tmp_path):
    r = run("map", "--axis", "k_w", "--values", "0:0.3:2", "--n", "3", "--n-transient",
            "20", "--n-points", "8", "--lyap-transient", "10", "--lyap-periods", "20",
            "--scheduler", "serial", "-o", "m.npz", tmp_path=tmp_path)
    assert r.returncode == 0, r.stderr
    from gearmodel import GearParams
    from gearmodel.services import maps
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
def test_map_bad_input_exits_2_with_one_line(here, args, message):
    r = here(*args)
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
    from gearmodel.paper import figures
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


def test_continue_writes_the_branch_its_events_and_a_png(tmp_path):
    r = run("continue", "--from", "1.45", "--to", "1.85", "-o", "br.npz", tmp_path=tmp_path)
    assert r.returncode == 0, r.stderr
    with np.load(tmp_path / "br.npz") as z:
        n = z["values"].size
        assert z["x"].shape == (n, 10) and z["multipliers"].shape == (n, 10)
        assert z["stable"].dtype == bool and z["stable"].shape == (n,)
        kinds = list(z["event_kind"])
        assert z["event_x"].shape == (len(kinds), 10)
        meta = json.loads(str(z["meta"]))
    # the two folds of the hysteresis and the torus (tests/test_orbits.py's KNOWN)
    assert kinds.count("fold") == 2 and "neimark-sacker" in kinds
    assert meta["status"] == "completed" and meta["settings"]["start"] == 1.45
    assert [e["kind"] for e in meta["events"]] == kinds
    folds = sorted(e["omega_h"] for e in meta["events"] if e["kind"] == "fold")
    np.testing.assert_allclose(folds, [1.492742, 1.805642], atol=1e-5)
    assert meta["params"]["k_w"] == 0.0
    assert (tmp_path / "br.png").stat().st_size > 1000
    assert "fold at w_h* = 1.805642" in r.stdout


@pytest.mark.parametrize("args,message", [
    (("continue", "--from", "1.2", "--to", "1.2", "-o", "x.npz"), "--to > 0 and different"),
    (("continue", "--k", "0", "-o", "x.npz"), "--k must be >= 1"),
    (("continue", "--sigma-F", "0.1", "-o", "x.npz"), "unperturbed model"),
    (("continue", "-o", "x.csv"), "--output must end in .npz"),
    (("continue", "--forcing", "both", "-o", "x.npz"), "invalid choice"),
])
def test_continue_bad_input_exits_2_with_one_line(here, args, message):
    r = here(*args)
    assert r.returncode == 2
    assert "Traceback" not in r.stderr
    assert message in r.stderr.strip().splitlines()[-1]


@pytest.mark.slow
def test_search_writes_scores_and_a_png_and_resumes_from_the_cache(tmp_path):
    args = ("search", "--n", "2", "--n-full", "0", "--seed", "5", "--scheduler", "serial",
            "-o", "s.npz")
    r = run(*args, tmp_path=tmp_path)
    assert r.returncode == 0, r.stderr
    from gearmodel.paper import claims, readings as search
    res = search.load(tmp_path / "s.npz")
    assert len(res.readings) == 3 and res.readings[0] == search.defaults()
    assert res.readings[1:] == search.design(2, 5)[1:]
    assert res.meta["seed"] == 5 and res.meta["claims"] == list(claims.CLAIMS)
    # the default reading is judged on every searched claim, the drawn ones on 3.1's
    assert list(res.held() >= 0) == [True, False, False]
    assert (res.column("B1") >= 0).all() and (res.column("R1") == -1).all()
    assert (tmp_path / "s.png").stat().st_size > 1000
    assert "hold under no reading" in r.stdout
    again = run(*args, tmp_path=tmp_path)
    assert "(3 from the cache)" in again.stdout
    assert np.array_equal(search.load(tmp_path / "s.npz").codes, res.codes)


@pytest.mark.parametrize("args,message", [
    (("search", "--n", "0", "-o", "x.npz"), "--n must be >= 1"),
    (("search", "--n", "4", "--n-full", "8", "-o", "x.npz"), "--n-full must be <= --n = 4"),
    (("search", "--seed", "-1", "-o", "x.npz"), "--seed must be >= 0"),
    (("search", "-o", "x.csv"), "--output must end in .npz"),
    (("search", "--scheduler", "mars", "-o", "x.npz"), "scheduler must be"),
])
def test_search_bad_input_exits_2_with_one_line(here, args, message):
    r = here(*args)
    assert r.returncode == 2
    assert "Traceback" not in r.stderr
    assert message in r.stderr.strip().splitlines()[-1]
