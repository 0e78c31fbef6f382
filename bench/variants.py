"""Experimental numba variants of the gear RK4 loop, for the benchmark only.

Nothing here changes gearmodel: every variant is rebuilt at run time from the *current*
source of gearmodel (``py_func`` of its dispatchers), with only the compile options or the
call structure changed, so a variant always computes what gearmodel computes.

* ``rhs_other_errors``: ``gear_rhs`` compiled with the *other* error model than gearmodel
  uses (all its other options copied from ``gearmodel.model.gear.gear_rhs``). With numba's
  default ``error_model="python"`` each float division in ``gear_rhs`` gets a
  ZeroDivisionError branch; with those raise paths numba's reference-count pruning does
  not fire, and the compiled ``gear_rhs`` keeps an ``NRT_incref``/``NRT_decref`` pair
  (atomic operations) on each of its three array arguments: 24 atomics per RK4 step.
  ``error_model="numpy"`` removes them (gearmodel switched to it during this work).
* ``advance_other``: gearmodel's ``_advance`` compiled for ``rhs_other_errors``
  (``compile_kernels(..., cache=False)``: the benchmark never adds bench-made entries to
  gearmodel's disk cache). ``shipped_uncached``: the shipped kernels compiled afresh, so
  their LLVM can be inspected (code loaded from the disk cache carries none).
* ``make_global_advance(rhs)``: the same RK4 loop with ``rhs`` IR-inlined: the shipped
  kernels call ``rhs`` as a global too, but through a copy numba does not inline at the IR
  level, which keeps ``rhs``'s own floating-point flags (inlined IR is lowered with the
  caller's flags, here without FMA contraction, so the results differ in the last bits).
* ``sweep_run_strided`` / ``sweep_strided``: the bifurcation sweep as a numba ``prange``
  over strided slices of the rows (the shipped sweep runs the same strided slices on
  Python threads, which numba can cache on disk); ``sweep_run_strided_private`` also
  integrates a thread-private copy of each row's state (no false sharing between
  neighbouring rows), as the shipped kernel does.
* ``EnsembleVariant(**changes)``: ``gearmodel.model.ensemble`` with its block kernel compiled
  with changed options, e.g. ``_nrt=False`` (no reference counting: numba's refcount
  pruning leaves atomic NRT_incref/NRT_decref calls in the time loop of
  ``_block_section``, one pair per array argument of the IR-inlined ``_step``/``_check``).

The variants are compiled in every process (never cached), so importing this module never
writes into gearmodel/.
"""

import types

import numba
import numpy as np
from numba import njit
from numba.core import types as nb_types
from numba.extending import intrinsic

import gearmodel as gm
from gearmodel.model import layout as L
from gearmodel.dynamics import _rk4
from gearmodel.dynamics import compile_kernels, copy_function

OK = _rk4.OK


def _clone(f, name):
    """Returns a new function object with ``f``'s code and globals, named ``name``."""
    return copy_function(f, name, f.__globals__)


def _options(dispatcher, **changes):
    """Returns the target options of ``dispatcher`` with ``changes``, uncached."""
    opts = dict(dispatcher.targetoptions)
    opts.pop("nopython", None)            # implied by njit
    # numba does not reuse cached code of functions taking a first-class function (a new
    # dispatcher type in every process), so the variants are never cached: caching would
    # only pile up files
    opts["cache"] = False
    opts.update(changes)
    return opts


def error_model(dispatcher):
    """Returns the error model a dispatcher is compiled with ("python" is numba's default)."""
    return dispatcher.targetoptions.get("error_model", "python")


#: the error model of gearmodel's gear_rhs, and the other one
SHIPPED_ERROR_MODEL = error_model(gm.gear_rhs)
OTHER_ERROR_MODEL = "python" if SHIPPED_ERROR_MODEL == "numpy" else "numpy"

#: gear_rhs with the other error model (everything else as in gearmodel)
RHS_OTHER_NAME = f"gear_rhs_{OTHER_ERROR_MODEL}_errors"
rhs_other_errors = njit(**_options(gm.gear_rhs, error_model=OTHER_ERROR_MODEL))(
    _clone(gm.gear_rhs.py_func, RHS_OTHER_NAME))

#: gearmodel's _advance compiled for the variant right-hand side (never cached)
advance_other = compile_kernels(rhs_other_errors, cache=False).advance
#: the shipped kernels for gear_rhs, compiled afresh (never cached) for inspection
shipped_uncached = compile_kernels(gm.gear_rhs, cache=False)
#: the shipped per-row trajectory kernel, called by the prange sweep variants
_run_gear = compile_kernels(gm.gear_rhs, cache=False).run


def make_global_advance(rhs, **changes):
    """Returns ``adv(x, p, t0, h, i_start, i_end, noise, noise_offset, bound, w)``: the loop
    of ``_advance`` / ``_rk4_step`` with ``rhs`` called as a global (closure constant).

    An IR-inlined ``rhs`` is compiled with the *loop's* options, not its own, so
    ``changes`` (e.g. ``error_model="numpy"``) are applied to the loop and the step.
    """
    check = _rk4._check
    load_noise = _rk4._load_noise
    step_opts = _options(shipped_uncached.rk4_step, **changes)
    adv_opts = _options(shipped_uncached.advance, **changes)

    @njit(**step_opts)
    def step(t, h, x, p, w):
        n = x.shape[0]
        k1 = w[0]
        k2 = w[1]
        k3 = w[2]
        k4 = w[3]
        xt = w[4]
        rhs(t, x, p, k1)
        hh = 0.5 * h
        for j in range(n):
            xt[j] = x[j] + hh * k1[j]
        rhs(t + hh, xt, p, k2)
        for j in range(n):
            xt[j] = x[j] + hh * k2[j]
        rhs(t + hh, xt, p, k3)
        for j in range(n):
            xt[j] = x[j] + h * k3[j]
        rhs(t + h, xt, p, k4)
        h6 = h / 6.0
        for j in range(n):
            x[j] = x[j] + h6 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])

    @njit(**adv_opts)
    def advance_global(x, p, t0, h, i_start, i_end, noise, noise_offset, bound, w):
        for i in range(i_start, i_end):
            load_noise(p, noise, i - i_start, noise_offset)
            step(t0 + i * h, h, x, p, w)
            st = check(x, bound)
            if st != OK:
                return st
        return OK

    return advance_global


def _sweep_run_strided(X, P, t0, H, i_start, i_end, noise, noise_offset, bound, S, K,
                       status, out):
    """The bifurcation sweep as a numba ``prange`` over ``nc = number of threads`` strided
    slices (rows c, c + nc, ...), so the static split hands every thread the same mix of
    cheap and costly rows (the split the shipped Python threads use). Each row still reads
    and writes only its own slots: results are bitwise the same.
    Neighbouring rows now run at the same time on different threads, and the state X[j]
    (80 bytes) is updated in place every step: rows j and j + 1 share a cache line."""
    nv = X.shape[0]
    n = X.shape[1]
    nc = min(nv, numba.get_num_threads())
    for c in numba.prange(nc):
        w = np.empty((5, n))
        for j in range(c, nv, nc):
            if status[j] != OK:
                continue
            k, st = _run_gear(X[j], P[j], t0, H[j], i_start, i_end, noise[j],
                              noise_offset, bound, S[j], K[j], out[j], w)
            K[j] = k
            status[j] = st


def _sweep_run_strided_private(X, P, t0, H, i_start, i_end, noise, noise_offset, bound,
                               S, K, status, out):
    """:func:`_sweep_run_strided`, but each thread integrates a private copy of the state
    (copied in before and out after the row), so the per-step writes never touch a cache
    line shared with another thread's row (no false sharing). Bitwise the same results."""
    nv = X.shape[0]
    n = X.shape[1]
    nc = min(nv, numba.get_num_threads())
    for c in numba.prange(nc):
        w = np.empty((5, n))
        x = np.empty(n)
        for j in range(c, nv, nc):
            if status[j] != OK:
                continue
            for a in range(n):
                x[a] = X[j, a]
            k, st = _run_gear(x, P[j], t0, H[j], i_start, i_end, noise[j],
                              noise_offset, bound, S[j], K[j], out[j], w)
            for a in range(n):
                X[j, a] = x[a]
            K[j] = k
            status[j] = st


sweep_run_strided = njit(**_options(shipped_uncached.sweep_run, parallel=True))(
    _clone(_sweep_run_strided, "sweep_run_strided"))
sweep_run_strided_private = njit(**_options(shipped_uncached.sweep_run, parallel=True))(
    _clone(_sweep_run_strided_private, "sweep_run_strided_private"))


def sweep_strided(p, omegas, n_transient, n_points, h_max=0.05, private=False):
    """Returns ``(points, status)`` as ``gm.bifurcation(p, omegas, n_transient, n_points)``
    (unperturbed ``p`` only) but computed by :data:`sweep_run_strided` (or
    :data:`sweep_run_strided_private` if ``private``)."""
    if p.perturbed:
        raise ValueError("sweep_strided is for the unperturbed model")
    omegas = np.asarray(omegas, dtype=np.float64)
    nv = omegas.size
    sched = [gm.dynamics.schedule(T, h_max, n_transient, n_points, p.sampling)
             for T in 2.0 * np.pi / omegas]
    H = np.array([s[0] for s in sched])
    S = np.ascontiguousarray(np.stack([s[1] for s in sched]))
    X = np.ascontiguousarray(np.repeat(gm.PAPER_X0[None, :], nv, axis=0))
    P = np.ascontiguousarray(np.stack([p.pack(w) for w in omegas]))
    out = np.empty((nv, S.shape[1], X.shape[1]))
    K = np.zeros(nv, dtype=np.int64)
    status = np.zeros(nv, dtype=np.int64)
    kernel = sweep_run_strided_private if private else sweep_run_strided
    kernel(X, P, 0.0, H, 0, int(S.max()), np.zeros((nv, 0, 1)), L.NOISE0,
           p.bound, S, K, status, out)
    return out, status


# ---------------------------------------------------------------------------------------
# ensemble engine (gearmodel.model.ensemble)
@intrinsic
def _no_hint(typingctx):
    """gearmodel.dynamics.prefer_wide_vectors (or restrict_arrays) without its attribute."""
    def codegen(context, builder, signature, args):
        return context.get_dummy_value()
    return nb_types.none(), codegen


def _numpy_padded(n, dtype=np.float64):
    """The ensemble's lane buffers as they were: numpy's alignment, 512 bytes of padding."""
    return np.zeros(n + 128, dtype=dtype)[64:64 + n]


class EnsembleVariant:
    """``gearmodel.model.ensemble`` with its block kernel ``_section_blocks`` rebuilt from
    gearmodel's current source with ``changes`` applied to its options (uncached; the
    IR-inlined helpers are gearmodel's own, compiled with the block kernel's options, so
    only the changes differ). ``section(...)`` has the signature of
    ``gearmodel.model.ensemble.section`` and runs on the same Python threads.

    ``hints=False`` rebuilds it without the package's code-generation hints: the calls of
    ``gearmodel.dynamics.prefer_wide_vectors`` and ``restrict_arrays`` compile to nothing
    (LLVM keeps its own vector width for the CPU, 256 bits on many AVX-512 processors,
    and checks at run time that the lane buffers do not overlap) and the lane buffers
    have numpy's alignment instead of 64 bytes. ``restrict=False`` drops only the
    no-aliasing declaration (``restrict_arrays``).

    ``_nrt=True`` (numba's reference counting, which the shipped kernel turns off with the
    private option ``_nrt=False``) is what the benchmark measures: the block kernel
    allocates nothing, and with reference counting numba's refcount pruning leaves an
    NRT_incref/NRT_decref pair per array argument of the IR-inlined ``_step`` and
    ``_check`` in the time loop (atomic operations, every RK4 step of every block).
    """

    def __init__(self, hints=True, restrict=True, **changes):
        from gearmodel.model.ensemble import sweeps as E
        g = dict(E.__dict__)
        if not (hints and restrict):
            g["restrict_arrays"] = _no_hint
        if not hints:
            # LLVM's own vector width for this CPU and numpy's alignment, as before the
            # package set them (gearmodel.dynamics.simd)
            g["prefer_wide_vectors"] = _no_hint
            g["_padded"] = _numpy_padded
            g["_buffers"] = types.FunctionType(E._buffers.__code__, g, "_buffers")
        self.block = njit(**_options(E._section_blocks, **changes))(
            types.FunctionType(E._section_blocks.py_func.__code__, g, "_section_blocks"))
        g["_section_blocks"] = self.block
        self.section = types.FunctionType(E.section.__code__, g, "section",
                                          E.section.__defaults__)

    def block_llvm(self, p):
        """Returns the optimised LLVM IR of the block kernel, compiling it (on a tiny
        problem) if the sweep has not been run yet."""
        from gearmodel.model.ensemble import sweeps as E
        if not self.block.signatures:
            plan = E.Plan(p, np.linspace(1.0, 1.2, 4), 0.05)
            nl = E.LANES
            out = np.full((4, 1, 10), np.nan)
            x0 = np.tile(gm.PAPER_X0, (4, 1))        # one initial state per frequency
            self.block(0, 1, *plan.args(), x0, 1, 1, p.bound, out,
                       np.zeros(4, dtype=np.int64), *E._buffers())
        return self.block.inspect_llvm(self.block.signatures[-1])
