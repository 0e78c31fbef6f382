"""The README's list of verdicts is the committed book's (chapter 8's printed verdicts)."""

import json
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ORDER = ("reproduced", "reproduced qualitatively", "not reproduced", "not checkable")


def book_verdicts(path=ROOT / "book" / "08_scorecard.ipynb"):
    """Returns claim id -> verdict, from the output of the cell that prints them."""
    nb = json.loads(path.read_text())
    for cell in nb["cells"]:
        if cell["cell_type"] == "code" and "claims.verdict_text(" in "".join(cell["source"]):
            text = "".join("".join(o.get("text", "")) for o in cell["outputs"])
            return dict(re.findall(r"^([A-Z]\d): (.+)$", text, flags=re.M))
    raise AssertionError("chapter 8 prints no verdicts")


def verdict_list(verdicts):
    """Returns the README's form of a verdict table."""
    groups = {}
    for cid, v in verdicts.items():
        groups.setdefault(v, []).append(cid)
    unknown = set(groups) - set(ORDER)
    assert not unknown, f"verdicts the README does not know: {unknown}"
    return "; ".join(f"{v}: {', '.join(groups[v])}" for v in ORDER if v in groups)


def readme_list(text):
    m = re.search(r"<!-- verdicts -->(.*?)<!-- /verdicts -->", text, flags=re.S)
    assert m, "the README has no <!-- verdicts --> list"
    return " ".join(m.group(1).split())


def test_the_readme_lists_the_books_verdicts():
    expected = verdict_list(book_verdicts())
    assert readme_list((ROOT / "README.md").read_text()) == expected, (
        f"update the README's list of verdicts to: {expected}")


def test_the_list_changes_with_the_verdicts():
    a = verdict_list({"B1": "reproduced", "B2": "not reproduced"})
    b = verdict_list({"B1": "not reproduced", "B2": "not reproduced"})
    assert a == "reproduced: B1; not reproduced: B2" and b == "not reproduced: B1, B2"
