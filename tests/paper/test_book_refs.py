"""No chapter types a number that the book computes: its chapters, figures, tables,
sections and model notes are referred to by MyST roles (``{doc}``, ``{ref}``,
``{numref}``), so that the rendered number is the book's own (BOOK_CONVENTIONS.md,
"Labels"). The paper's own numbers stay typed where the paper's item is meant, and then
say so: "the paper's figure 6", "Fig. 6 of the paper". The paper's equations keep their
typed numbers ("eq. (11)", "(11)"): equations are not checked here.

The Markdown cells of every chapter source ``notebooks/*.py`` are read with jupytext;
text inside roles, inline code, maths and code fences is not prose and is skipped.
"""

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CHAPTERS = sorted((ROOT / "notebooks").glob("*.py"))

# an item number: "6", "09", "6a", "22(a)", "S3", "N1", "7.3", "3.1.2"
_NUM = r"[A-Z]?\d+(?:\.\d+)*[a-z]?(?:\([a-z]\))?(?![\w.]\d|-[A-Za-z])"
# a list or range of them: "09-11", "6–48", "2, 8 and 12", "13/20"
_SEP = r"(?:,\s*(?:and\s+|or\s+)?|and\s+|or\s+|to\s+|through\s+|&\s*|/|[-–—])"
_NUMS = _NUM + r"(?:\s*" + _SEP + r"\s*" + _NUM + r")*"
_KINDS = (r"(?:model\s+)?notes?", r"chapters?", r"chaps?\.", r"ch\.",
          r"figures?", r"figs?\.?", r"tables?", r"tabs?\.", r"(?:sub)?sections?",
          r"sects?\.", r"secs?\.")
#: a typed cross-reference to something the book numbers
TYPED_REF = re.compile(r"(?<![\w\-'’])(?:(?:" + "|".join(_KINDS) + r")\s+|§§?\s*)" + _NUMS,
                       re.IGNORECASE)
# said to be the paper's: "the paper's [own] figure 6", "the paper's claims of [its]
# section 3.1" before, "... of the paper" after
_PAPERS_BEFORE = re.compile(r"paper['’]s\s+(?:own\s+|original\s+|[a-z]+\s+(?:of|in|from)\s+"
                            r"(?:its\s+)?)?$", re.IGNORECASE)
_PAPERS_AFTER = re.compile(r"^\s+(?:of|in|from)\s+(?:the\s+(?:seed\s+|reproduced\s+)?paper\b"
                           r"|\{cite(?::\w+)?\}`)", re.IGNORECASE)
# what joins the items of one phrase ("the paper's section 3.3, figures 21–30")
_JOINT = re.compile(r"^\s*(?:,|;|,?\s*and|,?\s*or)?\s*$", re.IGNORECASE)

# not prose: code fences (a directive's fence, whose body is text, is kept, except maths
# and code), display and inline maths, any role `{name}`...``, inline code
_SKIPPED = [
    re.compile(r"^(`{3,}|~{3,})(?!\s*\{(?!math|code))[^\n]*\n.*?^\1\s*$", re.M | re.S),
    re.compile(r"^(`{3,}|~{3,})\s*\{(?:math|code|code-block|code-cell)\}[^\n]*\n.*?^\1\s*$",
               re.M | re.S),
    re.compile(r"\$\$.+?\$\$", re.S),
    re.compile(r"(?<![\\$])\$(?!\s)(?:\\.|[^$\\\n]|\n(?!\s*\n))+?(?<!\s)\$"),
    re.compile(r"\\\(.+?\\\)|\\\[.+?\\\]", re.S),
    re.compile(r"\{[\w:.\-]+\}(`+)[^`].*?\1", re.S),
    re.compile(r"(`+)[^`].*?\1", re.S),
]


def blank_out(text):
    """The text with its non-prose parts (roles, code, maths) replaced by spaces, line
    breaks kept: offsets and line numbers stay those of the text."""
    for pattern in _SKIPPED:
        text = pattern.sub(lambda m: re.sub(r"[^\n]", " ", m.group(0)), text)
    return text


def typed_refs(text):
    """[(offset, matched text)] of the typed cross-references of a Markdown text that
    do not say they are the paper's."""
    prose = blank_out(text)
    hits = [m for m in TYPED_REF.finditer(prose)]
    # consecutive items of one phrase share the paper's attribution
    groups, out = [], []
    for m in hits:
        if groups and _JOINT.match(text[groups[-1][-1].end():m.start()]):
            groups[-1].append(m)
        else:
            groups.append([m])
    for g in groups:
        papers = (_PAPERS_BEFORE.search(text[max(0, g[0].start() - 40):g[0].start()])
                  or _PAPERS_AFTER.match(text[g[-1].end():g[-1].end() + 60]))
        if not papers:
            out += [(m.start(), " ".join(m.group(0).split())) for m in g]
    return out


def markdown_cells(path):
    """[(first line in the file, cell source)] of the Markdown cells of a percent-format
    source; the line of a cell's first source line is found by its text."""
    import jupytext
    nb = jupytext.read(path)
    lines = Path(path).read_text(encoding="utf-8").splitlines()
    out, pos = [], 0
    for cell in nb.cells:
        if cell.cell_type != "markdown":
            continue
        while pos < len(lines) and not re.match(r"#\s*%%.*\[(markdown|md)\]", lines[pos]):
            pos += 1
        start = pos + 2
        pos += 1
        out.append((start, cell.source))
    return out


def offenders(path):
    """["notebook: line: text"] for every typed cross-reference of a chapter source."""
    name = Path(path).name
    found = []
    for start, source in markdown_cells(path):
        for offset, ref in typed_refs(source):
            found.append(f"{name}: {start + source.count(chr(10), 0, offset)}: {ref}")
    return found


@pytest.mark.parametrize("chapter", CHAPTERS, ids=[p.stem for p in CHAPTERS])
def test_no_typed_reference_to_a_book_number(chapter):
    bad = offenders(chapter)
    assert not bad, ("typed references to the book's numbers (use {doc}, {ref} or "
                     "{numref}; say \"the paper's figure N\" for the paper's):\n"
                     + "\n".join(bad))


def test_there_are_chapters():
    assert len(CHAPTERS) >= 12


# ------------------------------------------------------------------- the matcher itself

TYPED = ["chapter 6", "Chapter 11", "chapters 09-11", "figure 6a", "Figure 21", "fig. 7",
         "table S3", "Table 2", "section 7.3", "§7.3", "note 12", "model note 4",
         "notes 2, 8", "Figures 7–12", "Fig 9", "figs. 13 and 20", "sections 3.1-3.3",
         "§ 3", "Figure N1", "Figure 22(a)", "tables 1 and 2", "in chapter 01."]
PAPERS = ["the paper's figure 6", "the paper's Fig. 6", "Fig. 6 of the paper",
          "figures 6–48 of the paper", "the paper's section 3.1", "eq. (11)",
          "equation (11)", "eqs. (10)-(19)", "(11)", "the paper’s figures 7–12",
          "the paper's section 3.3, figures 21–30", "section 3.3 and figure 21 of the paper",
          "figure 6 of {cite}`zhang2021braiding`", "the paper's own table 2",
          "The paper's claims of section 3.1", "the paper's claims of its section 3.4"]
NOT_PROSE = ["{numref}`Figure %s <fig-paper-6>`", "{ref}`chapter 6 <ch-maps>`",
             "{doc}`01_baseline`", "{eq}`eq-motion`", "`figure 6`", "$\\text{fig. } 6$",
             "$$\nsection 7.3\n$$", "```\nchapter 6\n```", "(fig-paper-6)=",
             "the figure 6-fold", "a section points per frequency", "{numref}`tab-maps-s3`"]


@pytest.mark.parametrize("text", TYPED)
def test_matcher_finds_typed_references(text):
    assert [ref for _, ref in typed_refs(text)] == [text.removeprefix("in ").rstrip(".")]


@pytest.mark.parametrize("text", PAPERS + NOT_PROSE)
def test_matcher_allows_the_papers_numbers_and_roles(text):
    assert typed_refs(text) == []


def test_matcher_in_a_sentence():
    text = ("As {numref}`fig-paper-6` shows (the paper's figure 6), chapter 6 and "
            "Fig. 7 disagree with\nnote 12; see `table 2` and eq. (11).")
    assert [r for _, r in typed_refs(text)] == ["chapter 6", "Fig. 7", "note 12"]
    # a directive's body is a caption (prose); a code fence is not
    fence = ("```{glue:figure} fig-x\n:name: fig-x\n\nAs in chapter 3.\n```\n"
             "```python\nfig. 4\n```")
    assert [r for _, r in typed_refs(fence)] == ["chapter 3"]
    # an attribution covers the items it joins, not a later sentence
    assert [r for _, r in typed_refs("The paper's figure 6. Figure 7 is ours.")] == \
        ["Figure 7"]
    assert [r for _, r in typed_refs("(section 3.1, the paper's figures 6–12)")] == \
        ["section 3.1"]
    assert [r for _, r in typed_refs("our claims of its section 3.4")] == ["section 3.4"]


def test_offenders_name_notebook_and_line(tmp_path):
    src = tmp_path / "05_demo.py"
    src.write_text("# %% [markdown]\n# # Title\n#\n# As in chapter 3 and\n"
                   "# the paper's figure 6.\n\n# %%\nx = 1  # figure 9: code, not prose\n\n"
                   "# %% [markdown]\n# See {numref}`fig-demo` and Figure\n# 12.\n")
    assert offenders(src) == ["05_demo.py: 4: chapter 3", "05_demo.py: 11: Figure 12"]
    src.write_text("# %% [markdown]\n# As {ref}`the maps chapter <ch-maps>` and the "
                   "paper's figure 6.\n")
    assert offenders(src) == []
