"""A chapter's parameters: read from its ``parameters`` cell, the values a user passes
parsed and checked strictly (:func:`check`, called in every chapter's first code cell),
and the notes a chapter shows where a value differs from the one the paper's figure or
claim uses (:class:`Run`)."""

import ast
import math
import numbers
import re
from dataclasses import dataclass, field, fields
from pathlib import Path

from .toc import resolve, source


#: the checks of the chapter parameters that are not GearParams fields, by parameter name
#: (not by chapter: a name means the same in every chapter): the GearParams field whose
#: range applies, or (kind, minimum) for lengths and frequencies. A parameter named after
#: a GearParams field (``k_w``, ``mu0``, ``bearing``) is checked by GearParams and needs no
#: entry; a new parameter of any other name needs one here, else only its type is checked.
_RANGES = {
    "k_w_large": "k_w", "sigma_F_small": "sigma_F", "sigma_F_large": "sigma_F",
    "n_omega": ("int", 2), "n_transient": ("int", 1), "n_points": ("int", 2),
    "short_transient": ("int", 1), "seed": ("int", 0),
    "w_demo": ("positive", 0), "w_periodic": ("positive", 0), "w_chaotic": ("positive", 0),
    "w_basins": ("positive", 0), "n_grid": ("int", 2),
    "scheduler": ("scheduler", None), "search_file": ("file", None),
}


#: parameters whose default is None but whose values are integers
_INT_OR_NONE = ("n_omega", "n_transient", "n_points", "n_grid")


class ParameterError(ValueError):
    """A chapter parameter with an unknown name or an invalid value. Shown by IPython
    (and so in an executed notebook) as its one-line message, without a traceback."""

    def _render_traceback_(self):
        return [f"ParameterError: {self}"]


@dataclass(frozen=True)
class Parameter:
    """One entry of a chapter's parameters cell: name, default and its comment."""
    name: str
    default: object
    comment: str = ""


def _parameters_cell(text):
    # the cell header may carry other tags too (e.g. "remove-input"): match "parameters"
    lines = text.splitlines()
    for i, line in enumerate(lines):
        if line.startswith("# %%") and re.search(r"""["']parameters["']""", line):
            body = []
            for nxt in lines[i + 1:]:
                if nxt.startswith("# %%"):
                    break
                body.append(nxt)
            return body
    raise ValueError("no cell tagged 'parameters'")


def parameters(chapter):
    """Returns the chapter's parameters, in the order of its parameters cell.

    Parameters
    ----------
    chapter : str
        A chapter name as accepted by :func:`resolve`.

    Returns
    -------
    dict
        ``{name: Parameter}``; the defaults are the literals of the cell.
    """
    body = _parameters_cell(source(chapter).read_text())
    out = {}
    for node in ast.parse("\n".join(body)).body:
        if isinstance(node, ast.Assign) and len(node.targets) == 1 \
                and isinstance(node.targets[0], ast.Name):
            line = body[node.lineno - 1]
            comment = line.split("#", 1)[1].strip() if "#" in line else ""
            name = node.targets[0].id
            out[name] = Parameter(name, ast.literal_eval(node.value), comment)
    return out


def parse(chapter, text_values):
    """Returns typed values of command-line text, parsed by the type of each default.

    Parameters
    ----------
    chapter : str
        A chapter name as accepted by :func:`resolve`.
    text_values : iterable of (str, str)
        ``(name, text)`` pairs as given to ``-p NAME VALUE``.

    Returns
    -------
    dict
        ``{name: value}``. Booleans are exactly True/true/False/false; numbers must
        parse; None-default parameters take "None" or their kind. ParameterError (a
        ValueError) names the parameter and what it takes.
    """
    known = parameters(chapter)
    out = {}
    for name, text in text_values:
        if name not in known:
            raise ParameterError(_unknown_message(chapter, [name], known))
        default = known[name].default
        try:
            out[name] = _parse_one(name, text, default)
        except ValueError:
            raise ParameterError(f"{name} must be {_kind(name, default)}, got {text!r}") \
                from None
    return out


def _parse_one(name, text, default):
    if isinstance(default, bool):
        table = {"True": True, "true": True, "False": False, "false": False}
        if text not in table:
            raise ValueError(text)
        return table[text]
    if isinstance(default, int) or (default is None and name in _INT_OR_NONE):
        if default is None and text == "None":
            return None
        return int(text)
    if isinstance(default, float):
        return float(text)
    if default is None:
        return None if text == "None" else text
    return text


def _kind(name, default):
    if isinstance(default, bool):
        return "True or False"
    if isinstance(default, int):
        return "an integer"
    if isinstance(default, float):
        return "a number"
    if default is None and name in _INT_OR_NONE:
        return "an integer or None"
    if default is None:
        return "a string or None"
    return "a string"


def _unknown_message(chapter, unknown, known):
    s = "s" if len(unknown) > 1 else ""
    return (f"unknown parameter{s} {', '.join(map(repr, unknown))} for chapter "
            f"{resolve(chapter)}; its parameters are: {', '.join(known)}")


#: the types of values papermill injects (JSON-like): other globals (modules, functions
#: the first cell imported before calling check()) are not parameters
_PARAM_TYPES = (bool, numbers.Number, str, type(None), list, dict, tuple)


def _user_names(namespace):
    # names a user or papermill defined: not IPython's own (In, Out, get_ipython, exit,
    # ...), not private, of a type papermill can inject
    hidden = set()
    try:
        from IPython import get_ipython
        ip = get_ipython()
        if ip is not None and namespace is ip.user_ns:
            hidden = set(ip.user_ns_hidden)
    except ImportError:
        pass
    return [k for k, v in namespace.items()
            if not k.startswith("_") and k not in hidden
            and isinstance(v, _PARAM_TYPES)]


def _check_value(name, value, default):
    if isinstance(default, bool):
        if not isinstance(value, bool):
            raise ParameterError(f"{name} must be True or False, got {value!r}")
        return
    if isinstance(default, numbers.Real) or (default is None and name in _INT_OR_NONE):
        if default is None and value is None:
            return
        want_int = isinstance(default, int) or default is None
        ok = isinstance(value, numbers.Integral if want_int else numbers.Real) \
            and not isinstance(value, bool)
        if not ok:
            raise ParameterError(f"{name} must be {_kind(name, default)}, got {value!r}")
        if not math.isfinite(float(value)):
            raise ParameterError(f"{name} must be finite, got {value!r}")
    elif isinstance(default, str) and not isinstance(value, str):
        raise ParameterError(f"{name} must be a string, got {value!r}")
    rule = _RANGES.get(name, name)
    if isinstance(rule, tuple):
        kind, minimum = rule
        if kind == "int" and value is not None and value < minimum:
            raise ParameterError(f"{name} must be an integer >= {minimum}, got {value!r}")
        if kind == "positive" and not value > 0:
            raise ParameterError(f"{name} must be > 0, got {value!r}")
        if kind == "file" and value is not None and not Path(value).is_file():
            raise ParameterError(f"{name} must be an existing file, got {value!r}")
        if kind == "scheduler" and value is not None:
            from ...services.distributed import resolve as resolve_scheduler
            try:
                resolve_scheduler(value)
            except (ValueError, TypeError) as exc:
                raise ParameterError(str(exc)) from None
        return
    from ...model.params import GearParams
    if rule in {f.name for f in fields(GearParams)} or rule == "bearing":
        try:
            GearParams.paper(**{rule: value})
        except (ValueError, TypeError) as exc:
            where = "" if rule == name else f"{name}: "
            raise ParameterError(f"{where}{exc}") from None


@dataclass(frozen=True)
class Run:
    """A chapter's parameters as run: the values, the defaults, and which differ."""
    chapter: str
    values: dict
    defaults: dict = field(repr=False)

    @property
    def changed(self):
        """Returns ``{name: value}`` of the parameters that differ from the default
        (``quick`` excluded: it changes the resolution, not the model).

        Returns
        -------
        dict
        """
        return {k: v for k, v in self.values.items()
                if k != "quick" and v != self.defaults[k]}

    def paper_note(self, *names):
        """Returns "" when the ``names`` have their defaults (the paper's / the book's
        values), else e.g. " (the paper's figure: k_w = 0.248)" to append to a caption
        ("the book's figure" for a value the paper does not give, such as a seed).

        Parameters
        ----------
        *names : str
            Parameter names of the chapter.

        Returns
        -------
        str
        """
        from ..claims import PAPER_GIVEN
        diff = [n for n in names if n in self.changed]
        if not diff:
            return ""
        whose = "paper's" if all(n in PAPER_GIVEN for n in diff) else "book's"
        return f" (the {whose} figure: " + ", ".join(
            f"{n} = {_show(self.defaults[n])}" for n in diff) + ")"


def _show(v):
    return f"{v:g}" if isinstance(v, float) else str(v)


def check(chapter, namespace):
    """Returns the :class:`Run` of a chapter's parameters after checking them.

    Parameters
    ----------
    chapter : str
        A chapter name as accepted by :func:`resolve`.
    namespace : dict
        ``globals()`` of the chapter's first code cell (IPython's own names, private
        names and modules are ignored), or a ``{name: value}`` dict.

    Returns
    -------
    Run
        The values of the chapter's parameters. Raises :class:`ParameterError` (one line,
        no traceback in a notebook) for a name the parameters cell does not define (a
        typo such as ``kw`` for ``k_w``), a value of the wrong type (``quick = "yes"``,
        ``k_w = "abc"``) or out of its range (as for :class:`GearParams`).
    """
    stem = resolve(chapter)
    known = parameters(stem)
    given = _user_names(namespace)
    unknown = [k for k in given if k not in known]
    if unknown:
        raise ParameterError(_unknown_message(stem, unknown, known))
    values = {}
    for name, par in known.items():
        value = namespace.get(name, par.default)
        _check_value(name, value, par.default)
        values[name] = value
    return Run(stem, values, {n: p.default for n, p in known.items()})
