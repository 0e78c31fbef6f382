"""Builds the book: notebooks/*.py --jupytext--> .ipynb --papermill--> book/*.ipynb
--jupyter-book--> _build/html.

    python tools/build_book.py              execute every chapter at full resolution
    python tools/build_book.py --quick      reduced resolution, into _build/quick (book/ untouched)
    python tools/build_book.py --only 01_baseline   re-execute one chapter, then build
    python tools/build_book.py --no-execute build the HTML from the committed book/*.ipynb
    python tools/build_book.py --force      execute every chapter, even an up-to-date one

A chapter whose executed notebook carries the key of its source, its parameters, the
package's source, the committed data and the requirements (gearmodel.book.chapters.build_key)
is up to date and is not executed again (as Jupyter Book's own execution cache does, but
keyed by the package code as well as the cells). Heavy results are cached
($GEARMODEL_CACHE), so an executed chapter only recomputes what changed.
"""

import argparse
import os
import shutil
import subprocess
import time
from pathlib import Path

from gearmodel.book import chapters

ROOT = Path(__file__).resolve().parent.parent


def execute(src, out_dir, quick, force=False):
    """Returns the seconds taken to convert and execute one chapter into ``out_dir``
    (the same steps as ``gearmodel chapter``: :func:`gearmodel.book.chapters.execute`),
    or None when its executed notebook is up to date and ``force`` is False."""
    out = out_dir / (src.stem + ".ipynb")
    params = {"quick": True} if quick else {}
    if not force and chapters.up_to_date(src, out, params):
        return None
    return chapters.execute(src, out, parameters=params, cwd=out_dir)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="reduced resolution")
    ap.add_argument("--no-execute", action="store_true", help="do not run the notebooks")
    ap.add_argument("--only", action="append", default=[], help="chapter(s) to execute")
    ap.add_argument("--force", action="store_true",
                    help="execute every chapter, even one that is up to date")
    args = ap.parse_args()
    os.environ.setdefault("GEARMODEL_CACHE", str(ROOT / ".cache" / "gearmodel"))
    os.environ.setdefault("TQDM_DISABLE", "1")
    src_dir = ROOT / "book"
    out = ROOT
    if args.quick:
        src_dir = ROOT / "_build" / "quick-src"
        if src_dir.exists():
            shutil.rmtree(src_dir)
        shutil.copytree(ROOT / "book", src_dir)
        out = ROOT / "_build" / "quick"
    timings = {}
    if not args.no_execute:
        for src in sorted((ROOT / "notebooks").glob("*.py")):
            if args.only and src.stem not in {chapters.resolve(n) for n in args.only}:
                continue
            print(f"executing {src.name} ...", flush=True)
            timings[src.stem] = execute(src, src_dir, args.quick,
                                        force=args.force or bool(args.only))
            print("  up to date (same source, code and data): not executed"
                  if timings[src.stem] is None else f"  {timings[src.stem]:.0f} s", flush=True)
    cmd = [chapters.jupyter_book(), "build", str(src_dir),
           "--config", str(ROOT / "_config.yml"), "--toc", str(ROOT / "_toc.yml"),
           "--path-output", str(out), "-W", "-n", "--keep-going"]
    t = time.time()
    subprocess.run(cmd, check=True)
    for name, sec in timings.items():
        print(f"{name:28s} " + ("up to date" if sec is None else f"{sec:7.0f} s"))
    print(f"{'jupyter-book build':28s} {time.time() - t:7.0f} s")
    print(f"HTML: {out / '_build' / 'html' / 'index.html'}")


if __name__ == "__main__":
    main()
