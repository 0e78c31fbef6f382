"""Every public function and method of the package documents its arguments and its result
(numpydoc ``Parameters`` and ``Returns``/``Yields`` sections), and the sweeps' long tails
are keyword-only.

The check reads the sources with :mod:`ast` (nothing is imported), so it covers numba
kernels as well: a public function is a module-level ``def`` whose name does not start with
"_", a public method a ``def`` not starting with "_" in the body of a module-level class
whose name does not start with "_" (private helpers, nested functions and dunder methods
are left out). Its Parameters section must name every argument but ``self``/``cls``
(``*args``/``**kw`` included, with or without their stars), and a function with a
``return <value>`` or ``yield`` in its own body (not in a nested function), or a property,
must have a Returns or Yields section.
"""

import ast
import inspect
import re
from pathlib import Path

import pytest

import gearmodel

PACKAGE = Path(gearmodel.__file__).parent
MODULES = sorted(PACKAGE.rglob("*.py"))
# the body of a Parameters section: from its underline to the next "Header\n-----"
_PARAMETERS = re.compile(r"^\s*Parameters\s*\n\s*-{3,}\s*\n(.*?)(?=^\s*\w[\w ]*\n\s*-{3,}\s*$|\Z)",
                         re.S | re.M)
_RETURNS = re.compile(r"^\s*(Returns|Yields)\s*\n\s*-{3,}", re.M)
_PROPERTIES = ("property", "cached_property")


def _returns_value(fn):
    """Returns True if ``fn``'s own body (not a nested def, lambda or class) returns a
    value other than a literal None, or yields."""
    stack = list(fn.body)
    while stack:
        node = stack.pop()
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda, ast.ClassDef)):
            continue
        if isinstance(node, ast.Return) and node.value is not None and not (
                isinstance(node.value, ast.Constant) and node.value.value is None):
            return True
        if isinstance(node, (ast.Yield, ast.YieldFrom)):
            return True
        stack.extend(ast.iter_child_nodes(node))
    return False


def _is_property(fn):
    return any(isinstance(d, ast.Name) and d.id in _PROPERTIES or
               isinstance(d, ast.Attribute) and d.attr in _PROPERTIES
               for d in fn.decorator_list)


def _documented(section):
    """Returns the names a Parameters section lists: its least indented lines are the
    entries, ``name : type``, ``a, b : type`` (numpydoc's shared entry) or a bare
    ``*args``/``**kw``."""
    lines = [line for line in section.splitlines() if line.strip()]
    if not lines:
        return set()
    indent = min(len(line) - len(line.lstrip()) for line in lines)
    names = set()
    for line in lines:
        if len(line) - len(line.lstrip()) == indent:
            head = line.split(" :")[0] if " :" in line else line
            names.update(part.strip().lstrip("*") for part in head.split(","))
    return names


def problems(fn):
    """Returns what the docstring of the function node ``fn`` lacks (empty when nothing)."""
    doc = ast.get_docstring(fn) or ""
    a = fn.args
    names = [x.arg for x in a.posonlyargs + a.args + a.kwonlyargs]
    names += [x.arg for x in (a.vararg, a.kwarg) if x is not None]
    names = [x for x in names if x not in ("self", "cls")]
    out = []
    if not doc:
        out.append("no docstring")
    if names:
        m = _PARAMETERS.search(doc)
        if m is None:
            out.append("no Parameters section")
        else:
            documented = _documented(m.group(1))
            out += [f"parameter {x} missing" for x in names if x not in documented]
    if (_returns_value(fn) or _is_property(fn)) and not _RETURNS.search(doc):
        out.append("no Returns section")
    return out


def public_functions(tree):
    """Yields ``(qualified name, node)`` of the public functions and methods of a module's
    syntax tree."""
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            if not node.name.startswith("_"):
                yield node.name, node
        elif isinstance(node, ast.ClassDef) and not node.name.startswith("_"):
            for m in node.body:
                if isinstance(m, (ast.FunctionDef, ast.AsyncFunctionDef)) and \
                        not m.name.startswith("_"):
                    yield f"{node.name}.{m.name}", m


def module_problems(source):
    """Returns ``["line name: problem; ...", ...]`` for a module's source text."""
    return [f"{fn.lineno} {name}: " + "; ".join(probs)
            for name, fn in public_functions(ast.parse(source))
            for probs in [problems(fn)] if probs]


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(PACKAGE.parent)))
def test_public_functions_document_arguments_and_result(path):
    bad = module_problems(path.read_text())
    assert not bad, f"{path.relative_to(PACKAGE.parent)}:\n" + "\n".join(bad)


def test_the_check_sees_what_is_missing():
    # the checker itself: a test that passes on any source would guard nothing
    src = '''
def ok(a, *rest, b=1, **kw):
    """Returns a.

    Parameters
    ----------
    a : int
    *rest
    b : int
    **kw

    Returns
    -------
    int
    """
    def inner():
        return 2
    return a

def no_result(a):
    """Returns a.

    Parameters
    ----------
    a : int
    """
    return a

def missing_b(a, b, c, d):
    """Returns nothing.

    Parameters
    ----------
    a : int
        Not b, which is named in a description only.
    c, d : float

    Returns
    -------
    None
    """

def nested_return_only(a):
    """Makes a closure.

    Parameters
    ----------
    a : int
    """
    def inner():
        return a

def _private(a):
    return a

class Thing:
    @property
    def size(self):
        """The size."""
        return 1

    def method(self, x):
        """Does it."""

    def _helper(self, y):
        return y

class _Hidden:
    def open(self, z):
        return z
'''
    assert module_problems(src) == [
        "20 no_result: no Returns section",
        "29 missing_b: parameter b missing",
        "58 Thing.size: no Returns section",
        "62 Thing.method: no Parameters section"]


@pytest.mark.parametrize("name,positional", [
    ("simulate", 3), ("poincare", 4), ("portrait", 5), ("bifurcation", 4),
    ("max_lyapunov", 4), ("lyapunov_curve", 4), ("lyapunov_spectrum", 4)])
def test_sweep_tails_are_keyword_only(name, positional):
    # h_max, seed, x0, engine, ... by name only: a call such as
    # bifurcation(p, w, 100, 50, 0.01) reads as nothing and breaks when the tail changes
    from gearmodel.services import cache
    fns = [getattr(gearmodel, name)] + ([getattr(cache, name)] if hasattr(cache, name) else [])
    for fn in fns:
        kinds = [q.kind for q in inspect.signature(fn).parameters.values()]
        assert kinds[:positional] == [inspect.Parameter.POSITIONAL_OR_KEYWORD] * positional
        assert kinds[positional:] and set(kinds[positional:]) == {
            inspect.Parameter.KEYWORD_ONLY}, fn.__module__
