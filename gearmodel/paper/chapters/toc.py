"""The book's chapters: the repository that holds them, the chapter list read from
``_toc.yml`` (the root page first), the order a build executes them in, and a chapter's
name resolved to its source."""

import os
import sys
from pathlib import Path

import yaml


#: the environment variable that names the repository when it is not passed
ROOT_VARIABLE = "GEARMODEL_ROOT"


#: the chapters a build of the book (``tools/build_book.py``, and ``make nbval`` through
#: its ``--print-order``) starts first, the costliest from an empty results cache first,
#: so that two at a time finish together; the others follow in name order
BUILD_FIRST = ("05_perturbation", "09_maps", "10_scenario", "11_readings", "07_verification",
               "01_baseline", "04_smoothed")


#: chapter -> the chapters whose cached results it reads: a build runs it after those,
#: so that they do not compute the same results at the same time (chapter 8's columns
#: read chapter 10's branches and locking scan; chapter 11's scorecard and threshold study
#: read chapter 5's perturbed diagrams; the root page's findings read chapter 8's
#: verdicts and explanations and chapter 11's search)
BUILD_AFTER = {"08_scorecard": ("10_scenario",), "11_readings": ("05_perturbation",),
               "intro": ("08_scorecard", "11_readings")}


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
        ``_toc.yml`` and ``notebooks/``, else the folder holding the running Python's
        environment, as ``make venv`` lays out ``.venv`` inside the clone).

    Returns
    -------
    pathlib.Path
        Absolute.

    Raises
    ------
    FileNotFoundError
        If ``root`` or ``$GEARMODEL_ROOT`` is not a folder, or neither is given and
        neither an ancestor of the working directory nor the environment's folder is a
        repository.
    """
    given = root if root is not None else os.environ.get(ROOT_VARIABLE)
    if given:
        path = Path(given).resolve()
        if not path.is_dir():
            where = "root" if root is not None else f"${ROOT_VARIABLE}"
            raise FileNotFoundError(f"{where} is not a folder: {given}")
        return path
    cwd = Path.cwd().resolve()
    for folder in (cwd, *cwd.parents, Path(sys.prefix).resolve().parent):
        if (folder / "_toc.yml").is_file() and (folder / "notebooks").is_dir():
            return folder
    raise FileNotFoundError(f"no repository of the book at or above {cwd} (a folder "
                            f"holding _toc.yml and notebooks/): run from a clone of the "
                            f"repository or set {ROOT_VARIABLE} to one")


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
