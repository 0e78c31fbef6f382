"""Kernels compiled per right-hand side (dynamics._specialise): numba's disk cache reuses
the package's kernels in a new process, a right-hand side without a source file still
works (uncached), and two right-hand sides never share compiled code."""

import math
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from numba import njit, types

from gearmodel import dynamics as dyn
from gearmodel.dynamics._specialise import _tag, kernels
from gearmodel.model.gear import gear_jac, gear_rhs
from gearmodel.model.textbook import harmonic_rhs

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


@njit
def _decay(t, x, p, out):
    out[0] = -p[0] * x[0]


@njit(inline="always", fastmath={"contract"})
def _decay_inlined(t, x, p, out):
    out[0] = -p[0] * x[0]


# a damped, forced oscillator whose right-hand side is full of multiply-adds, so that
# fusing them (FMA, fastmath "contract") changes the last bits of the trajectory
def _forced(t, x, p, out):
    out[0] = x[1]
    out[1] = p[2] * math.cos(p[3] * t) - p[0] * x[0] - p[1] * x[1] * x[1] * x[1]


_forced_fma_inlined = njit(inline="always", fastmath={"contract"})(_forced)
_forced_fma = njit(fastmath={"contract"})(_forced)
_forced_plain = njit(_forced)


def test_each_right_hand_side_gets_its_own_kernels():
    a = dyn.integrate(harmonic_rhs, [1.0, 0.0], [1.0], 0.01, 100).x[-1]
    b = dyn.integrate(_decay, [1.0], [1.0], 0.01, 100).x[-1]
    assert kernels(harmonic_rhs) is kernels(harmonic_rhs)
    assert kernels(harmonic_rhs).run is not kernels(_decay).run
    assert a[0] == pytest.approx(np.cos(1.0), abs=1e-9)
    assert b[0] == pytest.approx(np.exp(-1.0), abs=1e-9)


def test_kernel_names_change_with_the_right_hand_side_and_the_jacobian():
    names = {_tag(gear_rhs, None)[0], _tag(gear_rhs, gear_jac)[0], _tag(harmonic_rhs, None)[0]}
    assert len(names) == 3
    assert _tag(gear_rhs, None)[1] and _tag(_decay, None)[1]   # both in source files


def test_a_right_hand_side_without_a_source_file_runs_uncached():
    ns = {"njit": njit}
    exec("@njit\ndef f(t, x, p, out):\n    out[0] = -p[0] * x[0]\n", ns)
    assert not _tag(ns["f"], None)[1]
    x = dyn.integrate(ns["f"], [1.0], [2.0], 0.001, 1000).x[-1, 0]
    assert x == pytest.approx(np.exp(-2.0), rel=1e-10)


def test_an_inlined_right_hand_side_keeps_its_own_floating_point_flags():
    # inline="always" functions would otherwise be IR-inlined and lowered with the
    # kernel's flags (no FMA): the trajectory must be bitwise that of the same function
    # compiled out of line with its own flags
    p = np.array([1.0, 0.3, 0.9, 1.3])
    run = lambda f: dyn.integrate(f, [1.0, 0.0], p, 0.01, 3000).x   # noqa: E731
    o1, o2, fused = np.zeros(2), np.zeros(2), 0
    for t, *x in np.random.default_rng(1).random((200, 3)):
        _forced_fma(t, np.array(x), p, o1)
        _forced_plain(t, np.array(x), p, o2)
        fused += not np.array_equal(o1, o2)
    x, y, z = run(_forced_fma_inlined), run(_forced_fma), run(_forced_plain)
    # one Python function under two sets of flags is two right-hand sides, two kernels
    # (their trajectories differ where the CPU fuses multiply-adds; without FMA the two
    # flag sets give the same numbers, and the inlined copy must still equal its own)
    assert fused == 0 or not np.array_equal(y, z)
    assert np.array_equal(x, y)
    assert kernels(_decay_inlined).run is not kernels(_decay).run


@pytest.mark.slow
def test_a_new_process_loads_the_gear_kernels_from_the_disk_cache(tmp_path):
    code = textwrap.dedent("""
        import numpy as np
        import gearmodel as gm
        from gearmodel.dynamics._specialise import kernels
        from gearmodel.model.gear import gear_rhs
        p = gm.GearParams.paper()
        gm.simulate(p, 1.5, 2)
        gm.bifurcation(p, np.array([1.0, 1.5]), 2, 2, engine="direct")
        gm.lyapunov_curve(p, np.array([1.0, 1.5]), 2, 2, engine="direct")
        k = kernels(gear_rhs)
        print(sum(sum(f.stats.cache_misses.values())
                  for f in (k.run, k.sweep_run, k.sweep_benettin)))
    """)
    env = dict(os.environ, PYTHONPATH=ROOT)
    runs = [subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                           env=env, cwd=tmp_path, timeout=600) for _ in range(2)]
    for r in runs:
        assert r.returncode == 0, r.stderr
    # the first process may compile (and store); the second must only load
    assert runs[1].stdout.split()[-1] == "0", runs[1].stdout


@njit(nogil=True)
def _sum_rows(first, stride, x, out):
    for i in range(first, x.shape[0], stride):
        out[i] = x[i].sum()


def _read_only_types(dispatcher):
    """The argument types of ``dispatcher``'s compiled signatures that are read-only
    arrays (numba types an array's writeability, so each one is a second compilation)."""
    return [t for sig in dispatcher.signatures for t in sig
            if isinstance(t, types.Array) and not t.mutable]


def test_threads_pass_a_read_only_array_as_a_writeable_copy():
    x = np.broadcast_to(np.arange(3.0), (4, 3))
    assert not x.flags.writeable
    out = np.zeros(4)
    dyn.strided(_sum_rows, 4, x, out)
    assert np.array_equal(out, np.full(4, 3.0))
    assert _read_only_types(_sum_rows) == []
