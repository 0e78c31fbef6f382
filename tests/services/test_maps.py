"""Regime maps: rows equal the 1-D analyses, the cache resumes, dask gives the same bits."""

import os
import socket
import threading
import time
import warnings

import numpy as np
import pytest

import gearmodel as gm
from gearmodel.services import cache, distributed, maps
from gearmodel.dynamics.classify import REGIMES

P = gm.GearParams.paper()
OMS = np.linspace(1.0, 3.1, 12)
S = maps.MapSettings(n_transient=200, n_points=16, lyap_transient=50, lyap_periods=100)
KW = [0.0, 0.16, 0.32]


@pytest.fixture(autouse=True)
def _tmp_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("GEARMODEL_CACHE", str(tmp_path))
    monkeypatch.delenv("GEARMODEL_SCHEDULER", raising=False)
    return tmp_path


def _same(a, b):
    """Bitwise equality of two maps' arrays (NaN included)."""
    return (np.array_equal(a.code, b.code) and np.array_equal(a.period, b.period)
            and np.array_equal(a.lam.view(np.int64), b.lam.view(np.int64))
            and np.array_equal(a.lam_err.view(np.int64), b.lam_err.view(np.int64)))


def test_a_row_is_the_one_dimensional_analysis():
    m = maps.regime_map(P, "k_w", KW, OMS, S, scheduler="serial")
    assert m.code.shape == (3, OMS.size) and m.lam.shape == (3, OMS.size)
    pk = P.replace(k_w=0.16)
    bif = gm.bifurcation(pk, OMS, S.n_transient, S.n_points, h_max=S.h_max)
    curve = gm.lyapunov_curve(pk, OMS, S.lyap_transient, S.lyap_periods, h_max=S.h_max)
    lam = curve.lam
    regs = bif.regimes(lam, chaos_threshold=S.chaos_threshold)
    assert [REGIMES[c] for c in m.code[1]] == [r.label for r in regs]
    assert list(m.period[1]) == [r.period for r in regs]
    assert np.array_equal(m.lam[1], lam)
    # the error travels with the exponent, NaN only where it diverged
    assert np.array_equal(m.lam_err[1], curve.err, equal_nan=True)
    assert np.all(np.isnan(m.lam_err) == np.isnan(m.lam))
    assert sum(m.counts().values()) == m.code.size
    assert np.allclose(sum(m.fraction(lab) for lab in REGIMES), 1.0)


def test_cache_resumes_and_recomputes_only_what_changed():
    part = maps.regime_map(P, "k_w", KW[:2], OMS, S, scheduler="serial")
    assert part.rows_cached == 0
    full = maps.regime_map(P, "k_w", KW, OMS, S, scheduler="serial")
    assert full.rows_cached == 2                 # an interrupted map resumes
    again = maps.regime_map(P, "k_w", KW, OMS, S, scheduler="serial")
    assert again.rows_cached == 3 and _same(full, again)
    fresh = maps.regime_map(P, "k_w", KW, OMS, S, scheduler="serial", use_cache=False)
    assert _same(full, fresh)
    other = maps.regime_map(P, "k_w", KW, OMS, maps.MapSettings(
        n_transient=201, n_points=16, lyap_transient=50, lyap_periods=100), "serial")
    assert other.rows_cached == 0                # settings are part of the key


def test_divergence_is_marked_and_counted():
    # mu0 = 0.991 (the literal S_avg) diverges at some frequencies (book, chapter 3)
    pc = P.replace(friction="coulomb")
    m = maps.regime_map(pc, "mu0", [0.05, 0.991], np.linspace(1.0, 3.1, 41), S,
                        scheduler="serial")
    assert m.counts()["diverged"] == m.diverged.sum()
    assert np.all(np.isnan(m.lam[m.diverged])) and np.all(np.isfinite(m.lam[~m.diverged]))


def test_perturbed_map_stores_its_root_seed():
    pp = gm.GearParams.paper_perturbed()
    m = maps.regime_map(pp, "k_w", [0.0, 0.1], OMS[:3], S, scheduler="serial")
    seed = m.settings["seed"]
    assert isinstance(seed, int)
    again = maps.regime_map(pp, "k_w", [0.0, 0.1], OMS[:3],
                            maps.MapSettings(**dict(S.__dict__, seed=seed)), "serial")
    assert again.rows_cached == 2 and _same(m, again)


@pytest.mark.parametrize("call, exc, message", [
    (lambda: maps.regime_map(P, "k_ww", KW, OMS, S, "serial"), ValueError, "axis must be"),
    (lambda: maps.regime_map(P, "friction", KW, OMS, S, "serial"), ValueError,
     "axis must be"),
    (lambda: maps.regime_map(P, "mu0", KW, OMS, S, "serial"), ValueError,
     "needs a friction law"),
    (lambda: maps.regime_map(P, "k_w", [0.3, 0.1], OMS, S, "serial"), ValueError,
     "values must be strictly increasing"),
    (lambda: maps.regime_map(P, "k_w", [], OMS, S, "serial"), ValueError,
     "values must be a non-empty"),
    (lambda: maps.regime_map(P, "k_w", KW, [0.0, 1.0], S, "serial"), ValueError,
     "omegas must be > 0"),
    (lambda: maps.regime_map(P, "bearing", [-1.0, 1.0], OMS, S, "serial"), ValueError,
     "eta_px"),
    (lambda: maps.regime_map(P, "k_w", KW, OMS, dict(n_points=3), "serial"), TypeError,
     "settings must be a MapSettings"),
    (lambda: maps.regime_map(P, "k_w", KW, OMS, S, "threads"), ValueError,
     "scheduler must be"),
    (lambda: maps.regime_map(P, "k_w", KW, [1.0, 200.0], S, "serial"), ValueError,
     "settings.h_max must be <="),
    (lambda: maps.MapSettings(n_points=1), ValueError, "n_points must be an integer >= 2"),
    (lambda: maps.MapSettings(seed=1.5), TypeError, "seed must be None"),
])
def test_bad_inputs_raise_clear_errors(call, exc, message):
    with pytest.raises(exc, match=message):
        call()


def test_scheduler_resolution(monkeypatch):
    assert distributed.resolve(None) == "local"
    monkeypatch.setenv("GEARMODEL_SCHEDULER", "tcp://127.0.0.1:8786")
    assert distributed.resolve(None) == "tcp://127.0.0.1:8786"
    assert distributed.resolve("serial") == "serial"


@pytest.mark.slow
def test_local_cluster_equals_serial_bitwise_and_survives_a_worker_loss(_tmp_cache):
    from distributed import Client, LocalCluster
    values = [0.0, 0.08, 0.16, 0.24, 0.32, 0.4]
    ref = maps.regime_map(P, "k_w", values, OMS, S, scheduler="serial", use_cache=False)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None, env={"NUMBA_NUM_THREADS": "1"}) as lc, \
            Client(lc) as client:
        # a real cluster of processes, through the package's default path
        on_cluster = maps.regime_map(P, "k_w", values, OMS, S, scheduler=client,
                                     use_cache=False)
        assert _same(ref, on_cluster)

        # kill one worker process (SIGKILL) once the first row has been stored: the
        # scheduler reruns its task elsewhere and the map still equals the serial one
        pids = list(client.run(os.getpid).values())
        killed = []

        def killer():
            t_end = time.time() + 120
            while time.time() < t_end and not list(_tmp_cache.glob("*.json")):
                time.sleep(0.05)
            os.kill(pids[0], 9)
            killed.append(pids[0])

        th = threading.Thread(target=killer)
        th.start()
        survived = maps.regime_map(P, "k_w", values, OMS, S, scheduler=client)
        th.join()
        assert killed and _same(ref, survived)
        again = maps.regime_map(P, "k_w", values, OMS, S, scheduler=client)
        assert again.rows_cached == len(values) and _same(ref, again)


@pytest.mark.slow
def test_default_local_cluster_path(_tmp_cache):
    ref = maps.regime_map(P, "k_w", KW, OMS, S, scheduler="serial", use_cache=False)
    m = maps.regime_map(P, "k_w", KW, OMS, S, scheduler="local", n_workers=2)
    assert _same(ref, m)
    assert len(list(_tmp_cache.glob("*.npz"))) == len(KW)   # workers stored their rows
    assert cache.lookup("regime_row", P.replace(k_w=KW[0]), OMS, S.__dict__) is not None


def test_a_local_cluster_beside_another_one_prints_no_warning():
    # port 8787 taken (another cluster, or make book's other chapter): the scheduler's
    # HTTP server takes a free port instead of warning "Port 8787 is already in use"
    held = socket.socket()
    try:
        held.bind(("", 8787))
        held.listen()
    except OSError:
        pass                        # already taken by someone else: the case itself
    try:
        with warnings.catch_warnings(record=True) as seen:
            warnings.simplefilter("always")
            with distributed.client("local", n_workers=1) as c:
                assert c.submit(int, "7").result() == 7
        assert not [w for w in seen if "already in use" in str(w.message)]
    finally:
        held.close()
