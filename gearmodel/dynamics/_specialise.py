"""Kernels compiled for one right-hand side, cached on disk when numba can cache them.

A kernel that receives its right-hand side as an argument cannot be cached by numba: the
function value is lowered as a pointer to a Python object ("dynamic globals"), so every
new process compiled every kernel again, in every notebook and worker. A
kernel that *calls a global* function is cached like any other. So the kernels of
``_rk4``, ``_lyapunov`` and ``_sweep`` are written as templates that call the global
names ``rhs`` and ``jac``, and :func:`kernels` compiles, for one ``(rhs, jac)`` pair, a
copy of every template whose globals bind those two names (one shared namespace, so the
copies call each other). Each copy gets its own qualified name, which is what numba keys
its on-disk index by, so the copies for different right-hand sides never share an entry.

A copy is cached only when its right-hand side lives in a source file (not a notebook
cell or an ``exec``): the name then carries a hash of exactly what the kernels depend on
(numba itself only checks the template's own file, not the functions it calls): the
engine's own sources (this package), the files of the right-hand side and the Jacobian,
and the files of the modules those two import from their own top-level package (which
they may read as globals, e.g. ``gearmodel.model.layout``'s indices). So an edit on that
path compiles afresh, and an edit elsewhere (a service, the book) does not.
"""

import ast
import hashlib
import os
import sys
import types
from functools import lru_cache
from pathlib import Path

from numba import njit

from . import _floquet, _lyapunov, _rk4, _sweep
from ._templates import TEMPLATES

#: the modules whose templates :func:`compile_kernels` compiles (their globals are shared)
TEMPLATE_MODULES = (_rk4, _lyapunov, _sweep, _floquet)



def copy_function(f, qualname, globals_):
    """Returns a new function with ``f``'s code and ``globals_``, named ``qualname``.

    ``qualname`` is the name numba keys its disk cache by, so copies with different names
    never share a cached kernel.

    Parameters
    ----------
    f : function
        A plain Python function (a template, or an ``@njit`` function's ``py_func``).
    qualname : str
        The copy's ``__qualname__``.
    globals_ : dict
        The globals the copy runs with (for the kernels, one namespace binding ``rhs``,
        ``jac`` and every template, so the copies call each other).

    Returns
    -------
    function
        A copy with ``f``'s code, name, defaults, closure, module and docstring.
    """
    g = types.FunctionType(f.__code__, globals_, f.__name__, f.__defaults__, f.__closure__)
    g.__qualname__ = qualname
    g.__module__ = f.__module__
    g.__doc__ = f.__doc__
    return g


def _source_file(f):
    path = getattr(f.py_func.__code__, "co_filename", "")
    return path if path.endswith(".py") and os.path.isfile(path) else None


def _engine_files():
    """Returns the engine's source files (this package), sorted."""
    return sorted(Path(__file__).resolve().parent.glob("*.py"))


def _imported_files(path, module):
    """Returns the source files of the modules that the file ``path`` (module ``module``)
    imports from its own top-level package, resolved through ``sys.modules`` (the
    right-hand side's module has been imported, so its imports have too)."""
    tree = ast.parse(Path(path).read_text())
    package = module if path.endswith("__init__.py") else module.rpartition(".")[0]
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                parts = package.split(".")
                base = parts[:len(parts) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module
            names.add(target)
            # "from . import layout" imports the module gearmodel.model.layout
            names.update(f"{target}.{a.name}" for a in node.names)
        elif isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
    top = module.split(".")[0]
    files = set()
    for name in names:
        f = getattr(sys.modules.get(name), "__file__", None)
        if name.split(".")[0] == top and f and f.endswith(".py"):
            files.add(os.path.realpath(f))
    return files


def _tag(rhs, jac):
    """Returns ``(name suffix, cacheable)`` for the pair."""
    funcs = [f for f in (rhs, jac) if f is not None]
    files = [_source_file(f) for f in funcs]
    label = "__".join("".join(c if c.isalnum() else "_" for c in f.py_func.__qualname__)
                      for f in funcs)
    if any(path is None for path in files):
        return f"{label}_{id(rhs):x}_{id(jac):x}", False
    h = hashlib.sha256()
    for path in _engine_files():
        h.update(path.name.encode())
        h.update(path.read_bytes())
    deps = set()
    for f, path in zip(funcs, files):
        h.update(f.py_func.__module__.encode())
        # one Python function compiled with other options (e.g. fastmath) is another
        # function: without its options in the name both would share one cached kernel
        h.update(repr(sorted(f.targetoptions.items())).encode())
        h.update(Path(path).read_bytes())
        deps |= _imported_files(path, f.py_func.__module__)
    for path in sorted(deps - {os.path.realpath(p) for p in files}):
        h.update(Path(path).read_bytes())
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
        copy_function(py, f"{py.__qualname__}__called__{suffix}", py.__globals__))


@lru_cache(maxsize=None)
def kernels(rhs, jac=None):
    """Returns a namespace of every kernel template compiled for ``rhs`` (and ``jac``).

    ``kernels(rhs).run(...)`` is ``_rk4._run`` calling ``rhs``. Compiled lazily (numba
    compiles each kernel at its first call), once per process and pair (memoised by
    ``functools.lru_cache``); cached on disk when ``rhs`` and ``jac`` live in source files.

    Parameters
    ----------
    rhs : numba ``@njit`` function
        Right-hand side ``rhs(t, x, p, out)``.
    jac : numba ``@njit`` function or None, optional
        Jacobian ``jac(t, x, p, J)``; None (default) for the kernels that need none.

    Returns
    -------
    types.SimpleNamespace
        One numba dispatcher per template, named without its leading underscore (``run``,
        ``advance``, ``benettin``, ``qr_spectrum``, ``sweep_run``, ``sweep_benettin``, ...).
    """
    return compile_kernels(rhs, jac)


def compile_kernels(rhs, jac=None, cache=None):
    """Returns a fresh namespace of the kernels for ``rhs`` and ``jac`` (see :func:`kernels`).

    :func:`kernels` memoises this; call it directly for a new, unshared set (the
    benchmark's variants).

    Parameters
    ----------
    rhs : numba ``@njit`` function
        Right-hand side ``rhs(t, x, p, out)``.
    jac : numba ``@njit`` function or None, optional
        Jacobian ``jac(t, x, p, J)`` (default None).
    cache : bool or None, optional
        None (default): cache on disk when the functions can be (both live in source
        files); False: never touch numba's disk cache; True: as None (it cannot make
        uncacheable functions cacheable).

    Returns
    -------
    types.SimpleNamespace
        One numba dispatcher per template, as for :func:`kernels`.
    """
    suffix, cacheable = _tag(rhs, jac)
    if cache is not None:
        cacheable = cacheable and bool(cache)
    ns = {}
    for module in TEMPLATE_MODULES:
        ns.update(vars(module))
    ns["rhs"] = _as_called(rhs, suffix, cacheable)
    ns["jac"] = None if jac is None else _as_called(jac, suffix, cacheable)
    out = {}
    for name, (f, options) in TEMPLATES.items():
        ns[name] = njit(cache=cacheable, nogil=True, error_model="numpy", **options)(
            copy_function(f, f"{f.__qualname__}__{suffix}", ns))
        out[name.lstrip("_")] = ns[name]
    return types.SimpleNamespace(**out)
