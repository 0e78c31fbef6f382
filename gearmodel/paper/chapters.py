"""Rerunning one chapter of the book with other parameters: the chapters' parameters
(read from their ``parameters`` cells), strict checks of the values a user passes, the
notes a chapter shows where a value differs from the one the paper's figure or claim
uses, and the convert (jupytext) -> execute (papermill) -> render (jupyter-book) steps,
shared with ``tools/build_book.py``.

    gearmodel chapter 02 -p k_w 0.3 --quick --html -o out/

A chapter calls :func:`check` in its first code cell; a wrong name or value then stops
the run there with one line naming the parameter (and the known ones), not a traceback.
"""

import ast
import math
import numbers
import os
import re
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass, field, fields
from pathlib import Path

import yaml

#: the environment variable that names the repository when it is not passed
ROOT_VARIABLE = "GEARMODEL_ROOT"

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

#: the chapters a build of the book (``tools/build_book.py``, and ``make nbval`` through
#: its ``--print-order``) starts first, the costliest from an empty results cache first,
#: so that two at a time finish together; the others follow in name order
BUILD_FIRST = ("05_perturbation", "09_maps", "11_readings", "10_scenario", "07_verification",
               "01_baseline", "04_smoothed")
#: chapter -> the chapters whose cached results it reads: a build runs it after those,
#: so that they do not compute the same results at the same time (chapter 8's columns
#: read chapter 10's branches and locking scan; the root page's findings read chapter 8's
#: verdicts and explanations and chapter 11's search)
BUILD_AFTER = {"08_scorecard": ("10_scenario",), "intro": ("08_scorecard", "11_readings")}
#: the chapters a build executes last, in this order (the root page reads the others)
BUILD_LAST = ("intro",)


def repository(root=None):
    """Returns the repository whose chapters are run: the folder of the chapters' sources
    (``notebooks/``), the executed book (``book/``), ``_toc.yml`` and ``_config.yml``. The
    package does not hold them, so an installed package runs the chapters of a clone.

    Parameters
    ----------
    root : path-like, optional
        The repository (default None: the folder named by ``$GEARMODEL_ROOT``, else the
        nearest ancestor of the working directory, itself included, that holds
        ``_toc.yml`` and ``notebooks/``).

    Returns
    -------
    pathlib.Path
        Absolute.

    Raises
    ------
    FileNotFoundError
        If ``root`` or ``$GEARMODEL_ROOT`` is not a folder, or neither is given and no
        ancestor of the working directory is a repository.
    """
    given = root if root is not None else os.environ.get(ROOT_VARIABLE)
    if given:
        path = Path(given).resolve()
        if not path.is_dir():
            where = "root" if root is not None else f"${ROOT_VARIABLE}"
            raise FileNotFoundError(f"{where} is not a folder: {given}")
        return path
    cwd = Path.cwd().resolve()
    for folder in (cwd, *cwd.parents):
        if (folder / "_toc.yml").is_file() and (folder / "notebooks").is_dir():
            return folder
    raise FileNotFoundError(f"no repository of the book at or above {cwd} (a folder "
                            f"holding _toc.yml and notebooks/): run from a clone of the "
                            f"repository or set {ROOT_VARIABLE} to one")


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


def toc_files(path):
    """Returns the ``file:`` entries of a Jupyter Book table of contents, in book order.

    Parameters
    ----------
    path : path-like
        A ``_toc.yml`` (format ``jb-book``: parts of chapters, each chapter possibly
        with sections); its ``root`` page is not an entry.

    Returns
    -------
    list of str
        The entries as written (file names without their suffix), depth first.
    """
    out = []

    def walk(node):
        if isinstance(node, dict):
            if "file" in node:
                out.append(str(node["file"]))
            for key in ("parts", "chapters", "sections"):
                walk(node.get(key, []))
        elif isinstance(node, list):
            for item in node:
                walk(item)

    walk(yaml.safe_load(Path(path).read_text()))
    return out


def toc_root(path):
    """Returns the ``root`` page of a Jupyter Book table of contents.

    Parameters
    ----------
    path : path-like
        A ``_toc.yml``.

    Returns
    -------
    str or None
        The entry as written (a file name without its suffix); None if there is none.
    """
    root = (yaml.safe_load(Path(path).read_text()) or {}).get("root")
    return None if root is None else str(root)


def _toc():
    notebooks = repository() / "notebooks"
    if not notebooks.is_dir():
        raise ValueError(f"the chapters' sources are not at {notebooks}: chapters are "
                         "rerun from a clone of the repository (pip install -e .)")
    return notebooks.parent / "_toc.yml"


def root():
    """Returns the book's root page (the ``root`` of ``_toc.yml``, e.g. "intro"): a
    notebook executed like a chapter, since its findings are computed.

    Returns
    -------
    str or None
        None if the table of contents names no root.

    Raises
    ------
    ValueError
        If the notebooks folder is missing (an installed, not cloned, package).
    """
    return toc_root(_toc())


def names():
    """Returns the chapter names (notebook stems, e.g. "02_temperature"), in book order:
    the book's root page (:func:`root`), then the ``file:`` entries of the book's
    ``_toc.yml`` (:func:`toc_files`).

    Returns
    -------
    list of str

    Raises
    ------
    ValueError
        If the notebooks folder is missing (an installed, not cloned, package).
    """
    toc = _toc()
    first = toc_root(toc)
    files = toc_files(toc)
    return ([first] if first is not None and first not in files else []) + files


def build_order(stems):
    """Returns ``stems`` in the order a build of the book executes them.

    Parameters
    ----------
    stems : iterable of str
        Chapter names (notebook stems).

    Returns
    -------
    list of str
        Those of :data:`BUILD_FIRST` first, in its order, then the others sorted by name,
        then those of :data:`BUILD_LAST` in its order (a chapter of :data:`BUILD_AFTER`
        additionally waits for its chapters to finish when chapters run at once).
    """
    stems = list(stems)
    fixed = BUILD_FIRST + BUILD_LAST
    return ([s for s in BUILD_FIRST if s in stems]
            + sorted(s for s in stems if s not in fixed)
            + [s for s in BUILD_LAST if s in stems])


def resolve(name):
    """Returns the chapter name (notebook stem) of ``name``.

    Parameters
    ----------
    name : str
        "02", "2", "02_temperature" or "temperature"; the root page by its name ("intro").

    Returns
    -------
    str
        The stem of ``notebooks/<stem>.py``; ValueError naming the chapters otherwise.
    """
    known = names()
    text = str(name).strip().removesuffix(".py").removesuffix(".ipynb")
    text = Path(text).name
    for stem in known:
        num, _, word = stem.partition("_")
        if text == stem or (word and text == word) or \
                (text.isdigit() and num.isdigit() and int(text) == int(num)):
            return stem
    raise ValueError(f"unknown chapter {name!r}; known: {', '.join(known)} "
                     "(a number such as 02, or a name such as temperature)")


def source(chapter):
    """Returns the path of the chapter's percent-format source ``notebooks/<stem>.py``.

    Parameters
    ----------
    chapter : str
        A chapter name or number, as for :func:`resolve`.

    Returns
    -------
    pathlib.Path
    """
    return repository() / "notebooks" / f"{resolve(chapter)}.py"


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
            from ..services.distributed import resolve as resolve_scheduler
            try:
                resolve_scheduler(value)
            except (ValueError, TypeError) as exc:
                raise ParameterError(str(exc)) from None
        return
    from ..model.params import GearParams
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
        from .claims import PAPER_GIVEN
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


# --------------------------------------------------------------------------------------
# convert -> execute -> render (one definition, used by tools/build_book.py too)
def convert(src, dst):
    """Returns ``dst``, the .ipynb that jupytext makes of the percent-format ``src``,
    with the python3 kernelspec papermill needs.

    Parameters
    ----------
    src, dst : path-like
        The ``notebooks/<stem>.py`` source and the notebook to write.

    Returns
    -------
    pathlib.Path
    """
    import jupytext
    nb = jupytext.read(src)
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    nb.metadata.setdefault("language_info", {"name": "python"})
    jupytext.write(nb, dst)
    return Path(dst)


def build_key(src, parameters=None):
    """Returns the key of an executed chapter: a SHA-256 (16 hex digits) of everything its
    outputs depend on, the chapter's source, its parameters, every source file of the
    package, its data (the committed search) and the pinned requirements.

    Parameters
    ----------
    src : path-like
        ``notebooks/<stem>.py``.
    parameters : dict, optional
        The papermill parameters it is run with.

    Returns
    -------
    str
        Stored in the executed notebook's metadata (``gearmodel.build_key``) by
        :func:`execute`; :func:`up_to_date` compares it.
    """
    import hashlib
    h = hashlib.sha256(Path(src).read_bytes())
    h.update(repr(sorted((parameters or {}).items())).encode())
    root = repository()
    package = root / "gearmodel"
    files = sorted(package.rglob("*.py")) + sorted(package.rglob("data/*")) \
        + [root / "requirements.txt"]
    for f in files:
        if f.is_file():
            h.update(f.relative_to(root).as_posix().encode())
            h.update(f.read_bytes())
    return h.hexdigest()[:16]


def up_to_date(src, out, parameters=None):
    """Returns True when ``out`` was executed from ``src`` with ``parameters`` by this very
    code and data (its stored :func:`build_key` matches), so executing again would give the
    same notebook.

    Parameters
    ----------
    src : path-like
        ``notebooks/<stem>.py``.
    out : path-like
        The executed notebook.
    parameters : dict, optional
        The papermill parameters.

    Returns
    -------
    bool
    """
    import nbformat
    out = Path(out)
    if not out.is_file():
        return False
    try:
        nb = nbformat.read(out, as_version=4)
    except Exception:            # an unreadable notebook is simply not up to date
        return False
    return nb.metadata.get("gearmodel", {}).get("build_key") == build_key(src, parameters)


def execute(src, out, parameters=None, cwd=None):
    """Returns the seconds it took to convert ``src`` and execute it with papermill.

    Parameters
    ----------
    src : path-like
        ``notebooks/<stem>.py``.
    out : path-like
        The executed notebook to write (its folder must exist).
    parameters : dict, optional
        Papermill parameters, e.g. ``{"quick": True, "k_w": 0.3}``.
    cwd : path-like, optional
        The kernel's working directory (default: the folder of ``out``).

    Returns
    -------
    float
        Wall time; ``papermill.PapermillExecutionError`` if a cell fails.
    """
    import papermill
    # the kernel runs in ``cwd``, maybe outside the repository: name it for the chapter
    os.environ.setdefault(ROOT_VARIABLE, str(repository()))
    out = Path(out)
    tmp = out.with_name(Path(src).stem + ".src.ipynb")
    convert(src, tmp)
    t = time.time()
    try:
        # the kernel's own log is not the chapter's output: a warning about unencrypted
        # local TCP at every start, and "KeyboardInterrupt caught in kernel" when the
        # client's shutdown interrupts it after the last cell (an ERROR record, more
        # often with two chapters at once). A failing cell or a dead kernel still raises
        # in papermill, whatever the kernel logs
        papermill.execute_notebook(str(tmp), str(out), parameters=parameters or {},
                                   cwd=str(cwd or out.parent), kernel_name="python3",
                                   progress_bar=False, request_save_on_cell_execute=False,
                                   extra_arguments=["--IPKernelApp.log_level=CRITICAL"])
    finally:
        tmp.unlink(missing_ok=True)
    hide_injected_parameters(out)
    import nbformat
    nb = nbformat.read(out, as_version=4)
    nb.metadata["gearmodel"] = {"build_key": build_key(src, parameters)}
    nbformat.write(nb, out)
    return time.time() - t


def hide_injected_parameters(path):
    """Returns the number of papermill "injected-parameters" cells of the notebook at
    ``path`` that it tagged "hide-input" (papermill gives that cell its own tag only, so
    the book would show it: Jupyter Book then shows its values behind a toggle).

    Parameters
    ----------
    path : path-like
        An executed notebook (rewritten in place if a cell was tagged).

    Returns
    -------
    int
    """
    import nbformat
    nb = nbformat.read(str(path), as_version=4)
    n = 0
    for cell in nb.cells:
        tags = cell.get("metadata", {}).get("tags", [])
        if "injected-parameters" in tags and "hide-input" not in tags:
            tags.append("hide-input")
            n += 1
    if n:
        nbformat.write(nb, str(path))
    return n


def jupyter_book():
    """Returns the path of the ``jupyter-book`` executable of this environment.

    Returns
    -------
    str
        Next to the running Python, else on PATH, else the (missing) path next to Python.
    """
    exe = Path(sys.executable).parent / "jupyter-book"
    return str(exe) if exe.exists() else (shutil.which("jupyter-book") or str(exe))


#: warnings of a page built alone: its references to the book's other pages (chapters,
#: figures, tables, the bibliography) have nothing to resolve to, and render as text
PAGE_ALONE_WARNINGS = ("ref.ref", "ref.doc", "ref.numref", "ref.eq", "ref.any", "bibtex")


def page_config(root):
    """Returns the book's configuration (``_config.yml``) for one page built on its own:
    the bibliography read from the repository, the warnings of references to the other
    pages (:data:`PAGE_ALONE_WARNINGS`) suppressed.

    Parameters
    ----------
    root : pathlib.Path
        The repository (:func:`repository`).

    Returns
    -------
    dict
    """
    config = yaml.safe_load((root / "_config.yml").read_text())
    if "bibtex_bibfiles" in config:
        config["bibtex_bibfiles"] = [str(root / Path(f).name) for f in config["bibtex_bibfiles"]]
    sphinx = config.setdefault("sphinx", {}).setdefault("config", {})
    sphinx["suppress_warnings"] = list(sphinx.get("suppress_warnings", [])) + [
        w for w in PAGE_ALONE_WARNINGS if w not in sphinx.get("suppress_warnings", [])]
    return config


def render_html(notebook, out_dir):
    """Returns the path of the HTML page of one executed chapter, built by jupyter-book
    with the book's ``_config.yml`` (its theme, its title, the bundled offline MathJax
    of ``book/_assets``).

    Parameters
    ----------
    notebook : path-like
        An executed chapter notebook.
    out_dir : path-like
        Where to build: ``out_dir/_build/html/<stem>.html``.

    Returns
    -------
    pathlib.Path
    """
    notebook, out_dir = Path(notebook), Path(out_dir).resolve()
    src = out_dir / "_src"
    if src.exists():
        shutil.rmtree(src)
    src.mkdir(parents=True)
    shutil.copy(notebook, src / notebook.name)
    root = repository()
    shutil.copytree(root / "book" / "_assets", src / "_assets")
    toc = src / "_toc.yml"
    toc.write_text(f"format: jb-book\nroot: {notebook.stem}\n")
    config = src / "_config.yml"
    config.write_text(yaml.safe_dump(page_config(root), sort_keys=False))
    cmd = [jupyter_book(), "build", str(src), "--config", str(config),
           "--toc", str(toc), "--path-output", str(out_dir), "-W", "-n", "--keep-going"]
    res = subprocess.run(cmd, capture_output=True, text=True)
    if res.returncode != 0:
        tail = (res.stdout + res.stderr).strip().splitlines()[-5:]
        raise RuntimeError("jupyter-book build failed: " + " | ".join(tail))
    return out_dir / "_build" / "html" / f"{notebook.stem}.html"


def run(chapter, text_values=(), quick=False, html=False, out_dir="."):
    """Returns (executed notebook, HTML page or None) of one chapter rerun.

    Parameters
    ----------
    chapter : str
        A chapter name as accepted by :func:`resolve`.
    text_values : iterable of (str, str)
        ``-p NAME VALUE`` pairs, parsed by :func:`parse` and checked by :func:`check`
        before any kernel starts.
    quick : bool
        The book's reduced resolution (the same as ``-p quick True``).
    html : bool
        Also render the page (:func:`render_html`).
    out_dir : path-like
        Folder of the outputs (created).

    Returns
    -------
    (pathlib.Path, pathlib.Path or None)
    """
    stem = resolve(chapter)
    values = parse(stem, text_values)
    if quick:
        values["quick"] = True
    check(stem, values)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    os.environ.setdefault("TQDM_DISABLE", "1")
    nb = out / f"{stem}.ipynb"
    execute(source(stem), nb, values, cwd=out)
    page = render_html(nb, out / f"{stem}_html") if html else None
    return nb, page


def failure(exc):
    """Returns the one-line description of a failed cell of a
    ``papermill.PapermillExecutionError``: "ename: evalue".

    Parameters
    ----------
    exc : papermill.PapermillExecutionError

    Returns
    -------
    str
    """
    return f"{exc.ename}: {exc.evalue}".strip()
