"""The results cache: hits, invalidation, corruption and atomic writes."""

import inspect
import json
import os
import signal
import subprocess
import sys
import textwrap
import warnings

import numpy as np
import pytest

import gearmodel as gm
from gearmodel import api
from gearmodel.services import cache, store

P = gm.GearParams.paper()
OMS = np.array([1.0, 2.0])


@pytest.fixture(autouse=True)
def _tmp_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("GEARMODEL_CACHE", str(tmp_path))
    return tmp_path


def test_hit_equals_fresh_computation(_tmp_cache):
    a = cache.bifurcation(P, OMS, 20, 5)
    assert len(list(_tmp_cache.glob("*.npz"))) == 1
    b = cache.bifurcation(P, OMS, 20, 5)
    fresh = gm.bifurcation(P, OMS, 20, 5)
    assert np.array_equal(a.points, b.points) and np.array_equal(b.points, fresh.points)
    assert b.status == fresh.status
    c1 = cache.lyapunov_curve(P, OMS, 20, 20)
    c2 = cache.lyapunov_curve(P, OMS, 20, 20)
    assert np.array_equal(c1.lam, c2.lam)
    # the errors round-trip with the exponents (20 intervals: blocks of 2)
    assert np.array_equal(c1.err, c2.err, equal_nan=True) and np.isfinite(c2.err).any()


def test_a_changed_parameter_is_a_new_entry(_tmp_cache):
    cache.bifurcation(P, OMS, 20, 5)
    cache.bifurcation(P.replace(k_w=0.1), OMS, 20, 5)
    cache.bifurcation(P, OMS, 21, 5)
    assert len(list(_tmp_cache.glob("*.npz"))) == 3


def test_corrupted_entry_is_recomputed_with_a_warning(_tmp_cache):
    a = cache.bifurcation(P, OMS, 20, 5)
    npz = next(_tmp_cache.glob("*.npz"))
    npz.write_bytes(npz.read_bytes()[:100])          # truncated
    with pytest.warns(RuntimeWarning, match="checksum mismatch"):
        b = cache.bifurcation(P, OMS, 20, 5)
    assert np.array_equal(a.points, b.points)
    # and the entry was rewritten: the next call is served from it, silently, without
    # computing (a compute would raise here)
    def no_compute(*args, **kw):
        raise AssertionError("the rewritten entry was not served")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.MonkeyPatch.context() as mp:
            mp.setattr(api, "bifurcation", no_compute)
            c = cache.bifurcation(P, OMS, 20, 5)
    assert np.array_equal(a.points, c.points)


def test_entry_from_another_code_version_is_not_served(_tmp_cache):
    cache.bifurcation(P, OMS, 20, 5)
    js = next(_tmp_cache.glob("*.json"))
    d = json.loads(js.read_text())
    d["meta"]["code"] = "0000000000000000"
    js.write_text(json.dumps(d))
    with pytest.warns(RuntimeWarning, match="code version differ"):
        cache.bifurcation(P, OMS, 20, 5)


def test_clear(_tmp_cache):
    cache.bifurcation(P, OMS, 20, 5)
    assert cache.clear() == 2
    assert not list(_tmp_cache.iterdir())


def test_unwritable_folder_warns_and_still_returns(tmp_path, monkeypatch):
    blocker = tmp_path / "a-file"       # a folder below a file: not writable even by root
    blocker.write_text("x")
    monkeypatch.setenv("GEARMODEL_CACHE", str(blocker / "cache"))
    with pytest.warns(RuntimeWarning, match="could not write"):
        b = cache.bifurcation(P, OMS, 20, 5)
    assert b.points.shape == (2, 5, 10)


@pytest.mark.slow
def test_a_write_killed_midway_leaves_no_valid_entry(_tmp_cache):
    # a child process starts writing a large entry and is killed with SIGKILL while
    # the temporary file is being written; the next reader must not see an entry
    code = textwrap.dedent(f"""
        import os, sys, numpy as np
        sys.path.insert(0, {os.getcwd()!r})
        from gearmodel.services import store
        real = np.savez
        def slow(fh, **arrays):
            real(fh, **arrays)
            fh.flush()
            print("writing", flush=True)
            import time; time.sleep(60)
        store.np.savez = slow
        store._store("k" * 24, {{"x": 1}}, dict(a=np.zeros(1000)))
    """)
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE,
                            env=dict(os.environ, GEARMODEL_CACHE=str(_tmp_cache)))
    assert proc.stdout.readline().strip() == b"writing"
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert not list(_tmp_cache.glob("*.npz")) and not list(_tmp_cache.glob("*.json"))
    assert list(_tmp_cache.glob("*.tmp"))            # only the orphaned temporary
    assert store._load("k" * 24, {"x": 1}) is None


def test_concurrent_writers_of_one_entry_never_expose_a_bad_one(_tmp_cache):
    # two processes store the same entry over and over (as two workers computing the
    # same row would) while this process reads it: every read must be a miss or the
    # valid entry, never a truncated file (which _load would report with a warning)
    code = textwrap.dedent(f"""
        import sys, numpy as np
        sys.path.insert(0, {os.getcwd()!r})
        from gearmodel.services import store
        arrays = dict(a=np.arange(200000, dtype=np.float64))
        print("ready", flush=True)
        for _ in range(150):
            store._store("c" * 24, {{"x": 1}}, arrays)
    """)
    env = dict(os.environ, GEARMODEL_CACHE=str(_tmp_cache))
    procs = [subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, env=env)
             for _ in range(2)]
    for pr in procs:
        assert pr.stdout.readline().strip() == b"ready"
    reads = hits = 0
    with warnings.catch_warnings():
        warnings.simplefilter("error")               # an invalid entry fails the test
        while any(pr.poll() is None for pr in procs):
            z = store._load("c" * 24, {"x": 1})
            reads += 1
            if z is not None:
                hits += 1
                assert np.array_equal(z["a"], np.arange(200000, dtype=np.float64))
    assert all(pr.wait() == 0 for pr in procs)
    assert reads > 10 and hits > 0
    z = store._load("c" * 24, {"x": 1})
    assert z is not None and not list(_tmp_cache.glob("*.tmp"))


#: each cached function and the function it wraps (no cached function adds arguments)
WRAPPED = {"bifurcation": api.bifurcation, "lyapunov_curve": api.lyapunov_curve,
           "bifurcation_and_lyapunov": api.bifurcation_and_lyapunov,
           "periodic_orbit": gm.orbits.periodic_orbit,
           "continuation": gm.orbits.continuation,
           "rotation_number": gm.orbits.rotation_number,
           "rotation_numbers": gm.orbits.rotation_numbers, "basins": gm.orbits.basins,
           "sweep_carried": gm.orbits.sweep_carried}


@pytest.mark.parametrize("name", sorted(WRAPPED))
def test_a_cached_function_takes_the_arguments_of_the_function_it_wraps(name):
    # names, order, kinds and defaults: a drift in either fails here
    def shape(fn):
        return [(q.name, q.kind, q.default)
                for q in inspect.signature(fn).parameters.values()]
    assert shape(getattr(cache, name)) == shape(WRAPPED[name])


def test_every_cached_function_is_checked_against_its_api():
    cached = {n for n in cache.__all__ if n not in ("clear", "code_version", "directory",
                                                    "files_version", "lookup", "store")}
    assert cached == set(WRAPPED)
