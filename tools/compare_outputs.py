"""Compares the outputs of two executed books, chapter by chapter: the text of every
output (streams, text/plain, text/markdown, text/html, errors) and the bytes of every PNG,
cell by cell in order. Exits 1 on a difference.

    python tools/compare_outputs.py OLD_DIR NEW_DIR      # e.g. a git worktree's book/

Used to check that a restructure leaves the book's results unchanged.
"""

import argparse
import base64
import hashlib
import json
import sys
from pathlib import Path


def outputs(path):
    """Returns the (kind, text) pairs of a notebook's outputs in order: stream chunks of
    one cell joined (the kernel may split a print into chunks), PNGs as SHA-256 digests."""
    nb = json.loads(Path(path).read_text())
    out = []
    for i, cell in enumerate(c for c in nb["cells"] if c["cell_type"] == "code"):
        streams = {}
        for o in cell.get("outputs", []):
            if o["output_type"] == "stream":
                streams[o["name"]] = streams.get(o["name"], "") + "".join(o["text"])
                continue
            if o["output_type"] == "error":
                out.append((i, "error", o["ename"] + ": " + o["evalue"]))
                continue
            for mime, data in sorted(o.get("data", {}).items()):
                if mime == "image/png":
                    digest = hashlib.sha256(base64.b64decode("".join(data))).hexdigest()[:16]
                    out.append((i, mime, digest))
                elif mime.startswith("text/"):
                    out.append((i, mime, "".join(data)))
        out.extend((i, "stream:" + k, v) for k, v in sorted(streams.items()))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, allow_abbrev=False,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("old", type=Path)
    ap.add_argument("new", type=Path)
    ap.add_argument("--text-only", action="store_true", help="ignore PNG bytes")
    args = ap.parse_args()
    bad = 0
    for old in sorted(args.old.glob("*.ipynb")):
        new = args.new / old.name
        if not new.exists():
            print(f"{old.name}: missing in {args.new}"); bad += 1
            continue
        a, b = outputs(old), outputs(new)
        if args.text_only:
            a = [x for x in a if x[1] != "image/png"]
            b = [x for x in b if x[1] != "image/png"]
        diffs = [(x, y) for x, y in zip(a, b) if x[1:] != y[1:]]
        if len(a) != len(b):
            print(f"{old.name}: {len(a)} outputs against {len(b)}")
        for x, y in diffs[:5]:
            print(f"{old.name} cell {x[0]} ({x[1]}):\n  old: {x[2][:300]!r}\n  new: {y[2][:300]!r}")
        n_png = sum(1 for x in a if x[1] == "image/png")
        print(f"{old.name}: {len(a)} outputs ({n_png} PNG), {len(diffs)} differ")
        bad += bool(diffs) or len(a) != len(b)
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
