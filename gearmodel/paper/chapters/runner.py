"""Running a chapter: convert (jupytext) -> execute (papermill) -> render (jupyter-book),
shared by ``gearmodel chapter`` and ``tools/build_book.py``, and the key that says whether
an executed chapter is up to date."""

import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import yaml

from .params import check, parse
from .toc import ROOT_VARIABLE, repository, resolve, source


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
