"""The cached orbit results (gearmodel.services.cache.continuation, rotation_number,
basins, periodic_orbit, sweep_carried): a stored result equals a fresh one field for field,
and a changed parameter or setting is a new entry."""

import dataclasses
from pathlib import Path

import numpy as np
import pytest

import gearmodel as gm
from gearmodel.services import cache, store

P = gm.GearParams.paper()


@pytest.fixture(autouse=True)
def _tmp_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("GEARMODEL_CACHE", str(tmp_path))
    return tmp_path


def _same(a, b):
    """Asserts that two results are equal field for field (arrays bitwise, same types)."""
    assert type(a) is type(b)
    if dataclasses.is_dataclass(a):
        for f in dataclasses.fields(a):
            _same(getattr(a, f.name), getattr(b, f.name))
    elif isinstance(a, dict):
        assert a.keys() == b.keys()
        for k in a:
            _same(a[k], b[k])
    elif isinstance(a, (tuple, list)):
        assert len(a) == len(b)
        for u, v in zip(a, b):
            _same(u, v)
    elif isinstance(a, np.ndarray):
        assert a.dtype == b.dtype and a.shape == b.shape
        assert np.array_equal(a, b, equal_nan=True)
    elif isinstance(a, float) and np.isnan(a):
        assert np.isnan(b)
    else:
        assert a == b


def _no_compute(monkeypatch, name):
    def fail(*args, **kw):
        raise AssertionError(f"{name} was computed, not served from the cache")
    monkeypatch.setattr(gm.orbits, name, fail)


def test_cached_branch_equals_a_fresh_one(_tmp_cache, monkeypatch):
    fresh = gm.continuation(P, 1.78, 1.82)
    assert fresh.events                       # the Neimark-Sacker point, the grazing ...
    first = cache.continuation(P, 1.78, 1.82)
    _same(first, fresh)
    _no_compute(monkeypatch, "continuation")
    served = cache.continuation(P, 1.78, 1.82)
    _same(served, fresh)
    assert [e.kind for e in served.events] == [e.kind for e in fresh.events]
    assert served.stable.dtype == bool and served.multipliers.dtype == complex


def test_a_changed_parameter_or_setting_changes_the_key(_tmp_cache):
    cache.continuation(P, 1.78, 1.80)
    n = len(list(_tmp_cache.glob("*.npz")))
    cache.continuation(P.replace(k_w=0.01), 1.78, 1.80)
    finer = gm.orbits.BRANCH_SETTINGS.replace(ds=0.005)
    cache.continuation(P, 1.78, 1.80, settings=finer)
    cache.continuation(P, 1.78, 1.81)
    assert len(list(_tmp_cache.glob("*.npz"))) == n + 3
    meta = [store._meta("continuation", q, [1.78, 1.80], {}) for q in
            (P, P.replace(k_w=0.01))]
    assert store._key(meta[0]) != store._key(meta[1])


def test_the_key_holds_the_arguments_and_settings_fields_that_differ_from_the_defaults():
    # a default passed or left out is the same entry; the settings key as their fields
    base = dict(k=1, parameter="omega", omega=None, x_guess=None, h_max=0.05,
                forcing="mesh", n_transient=600, settings=gm.orbits.BRANCH_SETTINGS)
    assert cache._given(cache.continuation, base, always=("k",)) == {"k": 1}
    changed = dict(base, h_max=0.025, settings=gm.ContinuationSettings(ds=0.005))
    assert cache._given(cache.continuation, changed, always=("k",)) == {
        "k": 1, "h_max": 0.025, "ds": 0.005, "max_points": 1000}
    # a value of another type than the default's is keyed (a miss, never a wrong hit)
    assert cache._given(cache.continuation, dict(base, h_max=np.float64(0.05))) == {
        "h_max": 0.05}


def test_rotation_basins_orbit_and_sweep_round_trip(_tmp_cache, monkeypatch):
    grid = (np.linspace(0.5, 1.6, 4), np.linspace(-0.6, 0.6, 3))
    calls = [
        ("rotation_number", lambda: cache.rotation_number(P, 1.81, n_transient=60,
                                                          n_points=60)),
        ("basins", lambda: cache.basins(P, 1.7, grid, n_transient=60)),
        ("periodic_orbit", lambda: cache.periodic_orbit(P, 1.5)),
        ("sweep_carried", lambda: cache.sweep_carried(P, [1.7, 1.75], "down",
                                                      n_transient=30, n_points=4)),
    ]
    first = [f() for _, f in calls]
    for (name, f), a in zip(calls, first):
        _no_compute(monkeypatch, name)
        _same(f(), a)
    assert first[0].orbit.multipliers.dtype == complex
    assert isinstance(first[1].attractors, tuple) and first[1].components == (8, 9)


def test_rotation_numbers_share_the_entries_of_rotation_number(_tmp_cache, monkeypatch):
    kw = dict(n_transient=60, n_points=60)
    x0 = gm.PAPER_X0.copy()
    one = cache.rotation_number(P, 1.81, x0=x0, x_guess=None, **kw)
    n = len(list(_tmp_cache.glob("*.npz")))
    both = cache.rotation_numbers(P, [1.80, 1.81], x0=[None, x0], x_guess=[None, None],
                                  **kw)
    assert len(list(_tmp_cache.glob("*.npz"))) == n + 1       # 1.81 was a hit
    _same(both[1], one)
    _no_compute(monkeypatch, "rotation_number")
    _same(cache.rotation_number(P, 1.80, x0=None, x_guess=None, **kw), both[0])


def test_orbit_sources_cover_exactly_the_orbit_package():
    root = Path(gm.__file__).parent
    found = sorted(f.relative_to(root).as_posix() for f in (root / "orbits").rglob("*.py"))
    assert sorted(cache.ORBIT_SOURCES) == found
