"""The HTML checks of the science book (tests/browser/sitecheck.py) on small pages, so
that each can be seen to pass and to fail without a built book or a browser. The pages
copy the markup Jupyter Book 1 writes (a numbered {figure}/{glue:figure}, a {table},
a sphinxcontrib-bibtex citation and bibliography)."""

import sys
from pathlib import Path

import pytest

pytest.importorskip("bs4")
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "browser"))
import sitecheck  # noqa: E402


def page(body, head=""):
    return (f"<html><head>{head}</head><body><nav><img class='logo__image' alt='logo' "
            f"src='_static/logo.png'/></nav><article class='bd-article'><section>{body}"
            "</section></article></body></html>")


def figure(num, caption="The bifurcation diagram", alt="Bifurcation diagram",
           src="_images/a.png", glued=True):
    img = f'<img alt="{alt}" src="{src}" />'
    if glued:   # {glue:figure}: the image sits in the cell output inside the figure
        img = f'<div class="cell_output docutils container">{img}</div>'
    cap = (f'<figcaption>\n<p><span class="caption-number">Fig. {num} </span>'
           f'<span class="caption-text">{caption}</span><a class="headerlink" '
           f'href="#fig-x" title="Link to this image">#</a></p>\n</figcaption>')
    return f'<figure class="align-default" id="fig-{num}">{img}{cap}</figure>'


def table(num, caption="Regime intervals"):
    return (f'<div class="pst-scrollable-table-container"><table class="table" id="tab-{num}">'
            f'<caption><span class="caption-number">Table {num} </span><span class='
            f'"caption-text">{caption}</span><a class="headerlink" href="#tab">#</a>'
            '</caption><thead><tr><th class="head"><p>a</p></th></tr></thead><tbody><tr>'
            '<td><p>1</p></td></tr></tbody></table></div>')


# ------------------------------------------------------------------ (a) figures, (b) alt

def test_captioned_figures_pass():
    html = page(figure("1.1") + figure("1.2", glued=False)
                + '<img alt="" src="_static/mathjax/x.svg"/>')
    assert sitecheck.figure_problems(html, "p.html") == []


def test_image_outside_a_figure_or_without_caption_fails():
    bare = page('<div class="cell_output"><img alt="a" src="_images/bare.png"/></div>')
    assert sitecheck.figure_problems(bare, "p.html") == [
        "p.html: image _images/bare.png is not in a <figure>"]
    nocap = page('<figure><img alt="a" src="_images/n.png"/></figure>')
    assert sitecheck.figure_problems(nocap, "p.html") == [
        "p.html: image _images/n.png: its <figure> has no <figcaption>"]
    empty = page(figure("2", caption=" "))
    assert sitecheck.figure_problems(empty, "p.html") == [
        "p.html: image _images/a.png: its <figcaption> has no text"]
    # the number and the permalink alone are no caption
    assert "has no text" in sitecheck.figure_problems(page(
        '<figure><img alt="a" src="x.png"/><figcaption><p><span class="caption-number">'
        'Fig. 3 </span><a class="headerlink" href="#f">#</a></p></figcaption></figure>'))[0]


def test_alt_text():
    assert sitecheck.alt_problems(page(figure("1")), "p.html") == []
    assert sitecheck.alt_problems(page(figure("1", alt="")), "p.html") == [
        "p.html: image _images/a.png has no alt text"]
    assert sitecheck.alt_problems(page('<img src="_images/b.png"/>'), "p.html") == [
        "p.html: image _images/b.png has no alt text"]
    # Sphinx's default alt of a figure without :alt: is its file
    assert sitecheck.alt_problems(page(figure("1", alt="_images/a.png")), "p.html") == [
        "p.html: image _images/a.png: its alt text is its file name (_images/a.png)"]


# ------------------------------------------------------------------ (c) raw tables

def test_rendered_table_passes():
    html = page(table("1") + "<p>A sentence with a | in it | and more.</p>"
                '<div class="cell_input"><pre>print("|---|---|")</pre></div>')
    assert sitecheck.raw_table_problems(html, "p.html") == []
    assert sitecheck.raw_table_lines("a | b\n|x| y", "p.html") == []
    # an absolute value alone on a line is maths, not a table row
    maths = page('<p>with\n<span class="math notranslate">\\(|x|\\)</span>\n</p>'
                 "<p>typeset\n<mjx-container><math><mo>|</mo><mi>x</mi><mo>|</mo></math>"
                 "</mjx-container></p>")
    assert sitecheck.raw_table_problems(maths, "p.html") == []


def test_raw_markdown_table_fails():
    html = page("<p>| w | regime |\n|---|---|\n| 1.2 | periodic |</p>")
    problems = sitecheck.raw_table_problems(html, "p.html")
    assert problems[0] == "p.html: raw Markdown table in the text: |---|---|"
    assert "p.html: Markdown table row in a paragraph: | w | regime |" in problems
    # a table printed as text by a code cell is caught by its rule line
    out = page('<div class="cell_output"><pre>| a | b |\n| --- | --- |\n| 1 | 2 |</pre></div>')
    assert sitecheck.raw_table_problems(out, "p.html") == [
        "p.html: raw Markdown table in the text: | --- | --- |"]
    assert sitecheck.raw_table_lines("x\n  |:---|---:|\n", "p.html") == [
        "p.html: raw Markdown table in the text: |:---|---:|"]
    # one row alone in a paragraph
    assert sitecheck.raw_table_problems(page("<p>| 1 | 2 |</p>"), "p.html") == [
        "p.html: Markdown table row in a paragraph: | 1 | 2 |"]


# ------------------------------------------------------------------ (d) numbering

def test_increasing_numbers_pass():
    html = page(figure("2.1") + table("2.1") + figure("2.2") + figure("2.10") + table("2.2"))
    assert sitecheck.caption_numbers(html) == [
        ("Fig.", (2, 1)), ("Table", (2, 1)), ("Fig.", (2, 2)), ("Fig.", (2, 10)),
        ("Table", (2, 2))]
    assert sitecheck.numbering_problems(html, "p.html") == []


def test_decreasing_or_repeated_numbers_fail():
    html = page(figure("7") + figure("6") + table("2") + table("2"))
    assert sitecheck.numbering_problems(html, "p.html") == [
        "p.html: Fig. 6 comes after Fig. 7", "p.html: Table 2 comes after Table 2"]
    # a numref to a figure ("Fig. 9" in the text) is no caption
    assert sitecheck.caption_numbers(page(
        '<p><a href="#f"><span class="std std-numref">Fig. 9</span></a></p>' + figure("1"))) \
        == [("Fig.", (1,))]


# ------------------------------------------------------------------ (e) citations

REFERENCES = page(
    '<div class="docutils container" id="id1"><div role="list" class="citation-list">'
    '<div class="citation" id="id2" role="doc-biblioentry"><span class="label">KS90</span>'
    '<p>Kahraman and Singh. Non-linear dynamics of a spur gear pair.</p></div>'
    '<div class="citation" id="id3" role="doc-biblioentry"><span class="label">Pre07</span>'
    '<p>Press. Numerical Recipes.</p></div></div></div>')


def cite(href="references.html#id2", text="Kahraman and Singh, 1990"):
    return (f'<span class="bibtex-citation" id="id1">[<a class="reference internal" '
            f'href="{href}" title="x">{text}</a>]</span>')


def test_resolved_citations_pass():
    pages = {"references.html": REFERENCES,
             "01_baseline.html": page(f"<p>As {cite()} and {cite('references.html#id3')}; "
                                      '<a class="reference internal" href="references.html'
                                      '#id1">the list</a>.</p>')}
    assert sitecheck.citation_problems(pages) == []


def test_missing_references_page_fails():
    assert sitecheck.citation_problems({"a.html": page(f"<p>{cite()}</p>")}) == [
        "no references page references.html"]
    assert sitecheck.citation_problems({"references.html": page("<p>none</p>")}) == [
        "references.html: no bibliography entries"]


def test_unresolved_citations_fail():
    pages = {"references.html": REFERENCES,
             # an unknown key: sphinxcontrib-bibtex writes empty brackets
             "a.html": page('<p>Missing <span class="bibtex-citation" id="id1">[]</span>'
                            '.</p>'),
             "b.html": page(f"<p>{cite('references.html#id9')}</p>"),
             "c.html": page(f"<p>{cite('other.html#id2')}</p>"),
             # the role was not rendered at all (the extension missing)
             "d.html": page("<p>As {cite}`kahraman1990` shows.</p>"
                            "<pre><code>{cite}`in code is fine`</code></pre>")}
    assert sitecheck.citation_problems(pages) == [
        "a.html: unresolved citation []",
        "b.html: citation Kahraman and Singh, 1990 links to references.html#id9, not to an "
        "entry of references.html",
        "c.html: citation Kahraman and Singh, 1990 links to other.html#id2, not to an entry "
        "of references.html",
        "d.html: a {cite} role left as text: As {cite}`kahraman1990` shows."]


# ------------------------------------------------------------------ the paper's figures

def _img(src="_images/a.png", **kw):
    return dict(dict(src=src, complete=True, natural_width=40, natural_height=30,
                     width=400, height=300, visible=True), **kw)


def test_check_figures_reads_glued_paper_figures_by_label():
    caps = {"01_baseline.html": [
        {"caption": "fig-paper-6", "glued": True, "paper": 6, "img": _img()},
        {"caption": "fig-paper-7", "glued": True, "paper": 7, "img": None},
        {"caption": "fig-paper-6-sensitivity", "glued": True, "paper": None,
         "img": _img("_images/s.png", natural_width=0)},
        {"caption": "Figure 8.", "glued": False, "img": _img("_images/c.png", visible=False)}]}
    problems, found = sitecheck.check_figures(caps, [6, 7, 8, 9])
    assert problems == [
        "01_baseline.html: 'fig-paper-7': no <img> in its <figure>",
        "01_baseline.html: 'fig-paper-6-sensitivity': image _images/s.png did not load",
        "01_baseline.html: 'Figure 8.': image _images/c.png is not visible (400x300)",
        "Figure 9: no caption naming it in the book"]
    # a variant (fig-paper-6-sensitivity) is not the paper's figure 6
    assert found[6] == [("01_baseline.html", "_images/a.png", "fig-paper-6")]
