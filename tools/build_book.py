"""Builds the book: notebooks/*.py --jupytext--> .ipynb --papermill--> book/*.ipynb
--jupyter-book--> _build/html. The root page (notebooks/intro.py, the toc's root) is
executed too, last: its findings read the other chapters' cached results.

    python tools/build_book.py              execute every chapter at full resolution
    python tools/build_book.py --quick      reduced resolution, into _build/quick (book/ untouched)
    python tools/build_book.py --only 01_baseline   re-execute one chapter, then build
    python tools/build_book.py --no-execute build the HTML from the committed book/*.ipynb
    python tools/build_book.py --force      execute every chapter, even an up-to-date one
    python tools/build_book.py --jobs 1     one chapter at a time (default: two at once on
                                            a machine with two cores or more)

A chapter whose executed notebook carries the key of its source, its parameters, the
package's source, the committed data and the requirements (gearmodel.paper.chapters.build_key)
is up to date and is not executed again (as Jupyter Book's own execution cache does, but
keyed by the package code as well as the cells). Heavy results are cached
($GEARMODEL_CACHE), so an executed chapter only recomputes what changed.
"""

import argparse
import multiprocessing
import os
import shutil
import subprocess
import sys
import time
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from pathlib import Path


from gearmodel.paper import chapters

#: the repository this tool belongs to (named to the chapters' code by main())
ROOT = chapters.repository(Path(__file__).resolve().parent.parent)
#: the chapters executed so far in this run (for the message after a Ctrl-C)
DONE = []


def parameters(quick):
    """Returns the papermill parameters of a build: ``{"quick": True}`` or none."""
    return {"quick": True} if quick else {}


def execute(src, out_dir, quick):
    """Returns the seconds taken to convert and execute one chapter into ``out_dir``
    (the same steps as ``gearmodel chapter``: :func:`gearmodel.paper.chapters.execute`);
    whether it is up to date is decided before (:func:`main`)."""
    return chapters.execute(src, out_dir / (src.stem + ".ipynb"),
                            parameters=parameters(quick), cwd=out_dir)


def execute_all(srcs, out_dir, quick, jobs):
    """Executes ``srcs`` (chapters not up to date) ``jobs`` at a time, each in its own
    process (papermill runs its kernel from there), the costly ones first and each after
    the chapters whose results it reads (:func:`gearmodel.paper.chapters.build_order`,
    :data:`gearmodel.paper.chapters.BUILD_AFTER`); returns {stem: seconds}, printing each
    as it ends.

    Chapters share only the results cache, whose writes are atomic, so the order changes
    no output; it only decides how much of the two cores' time is spent waiting."""
    by_stem = {s.stem: s for s in srcs}
    todo = [by_stem[s] for s in chapters.build_order(by_stem)]
    timings, running = {}, {}
    ctx = multiprocessing.get_context("spawn")      # no numba threads inherited by a fork
    with ProcessPoolExecutor(max_workers=jobs, mp_context=ctx) as pool:
        while todo or running:
            for src in list(todo):
                if len(running) >= jobs:
                    break
                deps = chapters.BUILD_AFTER.get(src.stem, ())
                if any(d in by_stem and d not in timings for d in deps):
                    continue
                todo.remove(src)
                print(f"executing {src.name} ...", flush=True)
                fut = pool.submit(chapters.execute, src, out_dir / (src.stem + ".ipynb"),
                                  parameters(quick), out_dir)
                running[fut] = src.stem
            finished, _ = wait(running, return_when=FIRST_COMPLETED)
            for fut in finished:
                stem = running.pop(fut)
                timings[stem] = fut.result()    # a failed chapter stops the build here
                DONE.append(stem)
                print(f"  {stem}: {timings[stem]:.0f} s", flush=True)
    return timings


def main():
    ap = argparse.ArgumentParser(description=__doc__, allow_abbrev=False,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="reduced resolution")
    ap.add_argument("--no-execute", action="store_true", help="do not run the notebooks")
    ap.add_argument("--only", action="append", default=[], help="chapter(s) to execute")
    ap.add_argument("--force", action="store_true",
                    help="execute every chapter, even one that is up to date")
    ap.add_argument("--jobs", type=int, default=min(2, os.cpu_count() or 1),
                    help="chapters executed at once (default: 2, or 1 on one core)")
    ap.add_argument("--print-order", action="store_true",
                    help="print book/*.ipynb of every page, the root page included, in "
                         "execution order (for make nbval) and exit")
    args = ap.parse_args()
    if args.print_order:
        # every page the build executes, the root page included, whether or not its
        # executed notebook is there yet (nbval then says which one is missing)
        os.environ[chapters.ROOT_VARIABLE] = str(ROOT)
        print(" ".join(f"book/{s}.ipynb" for s in chapters.build_order(chapters.names())))
        return
    if args.jobs < 1:
        ap.error(f"--jobs must be >= 1, got {args.jobs}")
    # the chapters' code, here, in the worker processes and in the kernels, finds the
    # chapters of this repository whatever the working directory
    os.environ[chapters.ROOT_VARIABLE] = str(ROOT)
    os.environ.setdefault("GEARMODEL_CACHE", str(ROOT / ".cache" / "gearmodel"))
    os.environ.setdefault("TQDM_DISABLE", "1")
    src_dir = ROOT / "book"
    out = ROOT
    if args.quick:
        src_dir = ROOT / "_build" / "quick-src"
        if src_dir.exists():
            shutil.rmtree(src_dir)
        shutil.copytree(ROOT / "book", src_dir)
        # _config.yml names the bibliography relative to the folder built ("../")
        shutil.copy(ROOT / "references.bib", src_dir.parent / "references.bib")
        out = ROOT / "_build" / "quick"
    timings = {}
    t0 = time.time()
    if not args.no_execute:
        params = parameters(args.quick)
        stale = []
        for src in map(chapters.source, chapters.names()):
            if args.only and src.stem not in {chapters.resolve(n) for n in args.only}:
                continue
            out_nb = src_dir / (src.stem + ".ipynb")
            if args.force or args.only or not chapters.up_to_date(src, out_nb, params):
                stale.append(src)
            else:
                timings[src.stem] = None
                print(f"{src.name}: up to date (same source, code and data): not executed",
                      flush=True)
        if args.jobs == 1:
            # the build's order: the root page last, after the chapters it reads
            by_stem = {s.stem: s for s in stale}
            for src in (by_stem[s] for s in chapters.build_order(by_stem)):
                print(f"executing {src.name} ...", flush=True)
                timings[src.stem] = execute(src, src_dir, args.quick)
                DONE.append(src.stem)
                print(f"  {timings[src.stem]:.0f} s", flush=True)
        elif stale:
            timings.update(execute_all(stale, src_dir, args.quick, args.jobs))
    executed = time.time() - t0
    cmd = [chapters.jupyter_book(), "build", str(src_dir),
           "--config", str(ROOT / "_config.yml"), "--toc", str(ROOT / "_toc.yml"),
           "--path-output", str(out), "-W", "-n", "--keep-going"]
    t = time.time()
    subprocess.run(cmd, check=True)
    for name in sorted(timings):
        sec = timings[name]
        print(f"{name:28s} " + ("up to date" if sec is None else f"{sec:7.0f} s"))
    if not args.no_execute:
        print(f"{'chapters, wall time':28s} {executed:7.0f} s ({args.jobs} at a time)")
    print(f"{'jupyter-book build':28s} {time.time() - t:7.0f} s")
    print(f"HTML: {out / '_build' / 'html' / 'index.html'}")


if __name__ == "__main__":
    try:
        main()
    except KeyboardInterrupt:
        # the chapter processes and their kernels got the same Ctrl-C; an interrupted
        # chapter's notebook carries no build key, so the next make book executes it
        print(f"\ninterrupted: {len(DONE)} chapter(s) executed in this run"
              + (f" ({', '.join(DONE)})" if DONE else "") + "; make book executes the "
              "others again", file=sys.stderr)
        sys.exit(130)
