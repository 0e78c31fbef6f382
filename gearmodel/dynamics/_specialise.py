"""Kernels compiled for one right-hand side, cached on disk when numba can cache them.

A kernel that receives its right-hand side as an argument cannot be cached by numba: the
function value is lowered as a pointer to a Python object ("dynamic globals"), so every
new process compiled every kernel again (5-10 s each, in every notebook and worker). A
kernel that *calls a global* function is cached like any other. So the kernels of
``_rk4``, ``_lyapunov`` and ``_sweep`` are written as templates that call the global
names ``rhs`` and ``jac``, and :func:`kernels` compiles, for one ``(rhs, jac)`` pair, a
copy of every template whose globals bind those two names (one shared namespace, so the
copies call each other). Each copy gets its own qualified name, which is what numba keys
its on-disk index by, so the copies for different right-hand sides never share an entry.

A copy is cached only when its right-hand side lives in a source file (not a notebook
cell or an ``exec``): the name then carries a hash of that file, of the Jacobian's file and
of the package's computational code (numba itself only checks the template's own file, not
the functions it calls), so an edit anywhere on the path compiles afresh.
"""

import hashlib
import os
import types
from functools import lru_cache

from numba import njit

_TEMPLATES = {}


def template(**options):
    """Registers a kernel template (a plain Python function calling ``rhs``/``jac``) with
    its numba options; the function itself is returned unchanged and is never compiled."""
    def register(f):
        if f.__name__ in _TEMPLATES:
            raise RuntimeError(f"two kernel templates are named {f.__name__}")
        _TEMPLATES[f.__name__] = (f, options)
        return f
    return register


def _copy(f, qualname, globals_):
    """Returns a new function with ``f``'s code and ``globals_``, named ``qualname`` (the
    name numba keys its disk cache by)."""
    g = types.FunctionType(f.__code__, globals_, f.__name__, f.__defaults__, f.__closure__)
    g.__qualname__ = qualname
    g.__module__ = f.__module__
    g.__doc__ = f.__doc__
    return g


def _source_file(f):
    path = getattr(f.py_func.__code__, "co_filename", "")
    return path if path.endswith(".py") and os.path.isfile(path) else None


def _tag(rhs, jac):
    """Returns ``(name suffix, cacheable)`` for the pair."""
    funcs = [f for f in (rhs, jac) if f is not None]
    files = [_source_file(f) for f in funcs]
    label = "__".join("".join(c if c.isalnum() else "_" for c in f.py_func.__qualname__)
                      for f in funcs)
    if any(path is None for path in files):
        return f"{label}_{id(rhs):x}_{id(jac):x}", False
    from ..services.cache import code_version  # the package's computational sources
    h = hashlib.sha256(code_version().encode())
    for f, path in zip(funcs, files):
        h.update(f.py_func.__module__.encode())
        with open(path, "rb") as fh:
            h.update(fh.read())
    return f"{label}_{h.hexdigest()[:12]}", True


def _as_called(f, suffix, cacheable):
    """Returns ``f``, or a copy of it numba does not inline at the IR level if ``f`` is
    declared ``inline="always"``: inlined IR is lowered with the caller's floating-point
    flags, so ``f``'s own (``fastmath={"contract"}`` for ``gear_rhs``) would be lost and
    the results would change in the last bits. The copy is compiled as ``f`` declares
    and called as a function, as when it was passed as an argument."""
    options = dict(f.targetoptions)
    if options.get("inline", "never") == "never":
        return f
    options["inline"] = "never"
    options.pop("nopython", None)
    py = f.py_func
    return njit(cache=cacheable, **options)(
        _copy(py, f"{py.__qualname__}__called__{suffix}", py.__globals__))


@lru_cache(maxsize=None)
def kernels(rhs, jac=None):
    """Returns a namespace of every kernel template compiled for ``rhs`` (and ``jac``):
    ``kernels(rhs).run(...)`` is ``_rk4._run`` calling ``rhs``. Compiled lazily, once
    per process and pair; cached on disk when ``rhs`` and ``jac`` live in source files."""
    return compile_kernels(rhs, jac)


def compile_kernels(rhs, jac=None, cache=None):
    """Returns a fresh namespace of the kernels for ``rhs`` and ``jac`` (see
    :func:`kernels`, which memoises this); ``cache=False`` never touches numba's disk
    cache (the benchmark's variants), ``None`` caches when the functions can be."""
    from . import _lyapunov, _rk4, _sweep  # noqa: F401  (they register the templates)
    suffix, cacheable = _tag(rhs, jac)
    if cache is not None:
        cacheable = cacheable and bool(cache)
    ns = {}
    for module in (_rk4, _lyapunov, _sweep):
        ns.update(vars(module))
    ns["rhs"] = _as_called(rhs, suffix, cacheable)
    ns["jac"] = None if jac is None else _as_called(jac, suffix, cacheable)
    out = {}
    for name, (f, options) in _TEMPLATES.items():
        ns[name] = njit(cache=cacheable, nogil=True, error_model="numpy", **options)(
            _copy(f, f"{f.__qualname__}__{suffix}", ns))
        out[name.lstrip("_")] = ns[name]
    return types.SimpleNamespace(**out)
