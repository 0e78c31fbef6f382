"""Each check of test_book.py, run on a deliberately broken copy of the built site (copied
to tmp_path and served on its own port), must name the breakage, and only the breakage."""

import re

import pytest
import sitecheck
from test_book import (_ARTICLE_TEXT, KNOWN_HARMLESS, PAPER_FIGURES, REFERENCES, figures,
                       page_errors, read_pages, screenshot, visit_pages)

pytestmark = pytest.mark.browser


# ----------------------------------------------------------------------------- helpers

def edit(path, old, new, count=1, regex=False):
    """Replace `old` by `new` in a file; the pattern must occur (the mutation must bite)."""
    text = path.read_text()
    new_text, n = (re.subn(old, new, text, count=count) if regex
                   else (text.replace(old, new, count if count else -1), text.count(old)))
    assert n, f"mutation did not apply: {old!r} not in {path.name}"
    path.write_text(new_text)


def _glued(text, n):
    """The <figure id="fig-paper-n"> element of a page's HTML, or None."""
    m = re.search(rf'<figure [^>]*id="fig-paper-{n}".*?</figure>', text, re.S)
    return m and m.group(0)


def label_of(html_file, n):
    """How check_figures names the paper's figure n on a page: its glued figure's id,
    else the bold caption printed after its image."""
    return f"fig-paper-{n}" if _glued(html_file.read_text(), n) else f"Figure {n}."


def image_of(html_file, n):
    """src of the image of the paper's figure n: the <img> in <figure id="fig-paper-n">,
    else the <img> right before the caption <p><strong>Figure n.</strong>."""
    text = html_file.read_text()
    fig = _glued(text, n)
    m = (re.search(r'<img [^>]*src="([^"]+)"', fig) if fig else
         re.search(r'<img [^>]*src="([^"]+)"[^>]*/>\s*<p><strong>Figure ' + str(n) + r"\.",
                   text))
    assert m, f"no image of figure {n} in {html_file.name}"
    return m.group(1)


def only_about(problems, *needles):
    """All problems mention one of the needles (and there is at least one)."""
    return bool(problems) and all(any(n in p for n in needles) for p in problems)


# ----------------------------------------------------------------------------- images

def test_deleted_figure_image_is_detected(book_html, broken_site, open_page):
    src = image_of(book_html / "01_baseline.html", 8)
    label = label_of(book_html / "01_baseline.html", 8)
    base = broken_site(lambda d: (d / src).unlink())

    crawl = sitecheck.crawl(base)
    assert only_about(crawl.problems(), f"HTTP 404: {src}"), crawl.problems()

    visits = visit_pages(open_page, base, ["01_baseline.html", "02_temperature.html"])
    problems, _ = figures(visits, range(6, 21))
    assert problems == [f"01_baseline.html: '{label}': image {src} did not load"], problems

    errors = page_errors(visits)
    assert list(errors) == ["01_baseline.html"], errors
    assert only_about(errors["01_baseline.html"], "Failed to load resource"), errors


def test_deleted_stylesheet_is_detected(broken_site):
    base = broken_site(lambda d: (d / "_static" / "pygments.css").unlink())
    problems = sitecheck.crawl(base).problems()
    assert only_about(problems, "HTTP 404: _static/pygments.css (<link>"), problems


# ----------------------------------------------------------------------------- links

def test_dangling_link_and_fragment_are_detected(broken_site):
    def mutate(d):
        edit(d / "04_smoothed.html", "<main", '<a href="no-such-chapter.html">x</a>'
             '<a href="01_baseline.html#no-such-section">y</a><main')
    base = broken_site(mutate)
    c = sitecheck.crawl(base)
    assert c.broken() == ["HTTP 404: no-such-chapter.html (<a> 'no-such-chapter.html' "
                          "in 04_smoothed.html)"], c.broken()
    assert c.missing_fragments() == [
        "no id 'no-such-section' in 01_baseline.html "
        "(<a href='01_baseline.html#no-such-section'> in 04_smoothed.html)"]


def test_missing_toc_page_is_detected(broken_site, open_page, toc_pages):
    base = broken_site(lambda d: (d / "08_scorecard.html").unlink())
    errors = page_errors(visit_pages(open_page, base, ["08_scorecard.html", "intro.html"]))
    assert list(errors) == ["08_scorecard.html"], errors
    assert errors["08_scorecard.html"][0].startswith("HTTP 404: in _toc.yml but not in the "
                                                     "built HTML"), errors
    assert only_about(sitecheck.crawl(base).problems(), "HTTP 404: 08_scorecard.html")


# ----------------------------------------------------------------------------- JS errors

def test_injected_js_error_is_detected(broken_site, open_page):
    def mutate(d):
        edit(d / "03_coulomb.html", "<body", '<script>throw new Error("boom")</script><body')
        # the message of a known-harmless MathJax error, thrown from the page itself:
        # the allowlist is scoped to MathJax's own files, so this must be reported too
        edit(d / "04_smoothed.html", "<body",
             '<script>throw new Error("State CONTEXT_MENU already exists")</script><body')
    base = broken_site(mutate)
    pages = ["03_coulomb.html", "04_smoothed.html", "02_temperature.html"]
    errors = page_errors(visit_pages(open_page, base, pages))
    assert errors == {
        "03_coulomb.html": ["pageerror: boom @ 03_coulomb.html"],
        "04_smoothed.html": ["pageerror: State CONTEXT_MENU already exists @ 04_smoothed.html"],
    }, errors


def test_console_error_is_detected(broken_site, open_page):
    base = broken_site(lambda d: edit(d / "intro.html", "</body>",
                                      '<script>console.error("bad")</script></body>'))
    errors = page_errors(visit_pages(open_page, base, ["intro.html"]))
    assert errors == {"intro.html": ["console.error: bad @ intro.html"]}, errors


def test_known_harmless_patterns_are_narrow():
    """Every entry has a reason and matches only its own message from its own source."""
    assert all(isinstance(r, str) and r for r in KNOWN_HARMLESS.values())
    v = sitecheck.Visit("x", events=[
        "pageerror: Identifier 'THEBE_JS_URL' has already been declared @ ",
        "pageerror: Identifier 'x' has already been declared @ ",
        "pageerror: State CONTEXT_MENU already exists @ _static/mathjax/ui/menu.js",
        "console.error: Failed to load resource: the server responded with a status of "
        "404 (File not found) @ favicon.ico",
        "console.error: Failed to load resource: the server responded with a status of "
        "404 (File not found) @ _images/a.png",
        "console.error: Got invalid theme mode: . Resetting to auto. @ "
        "_static/scripts/pydata-sphinx-theme.js",
    ])
    # the duplicated sphinx-thebe script is no longer excused (the book does not load it)
    assert sitecheck.js_problems(v, KNOWN_HARMLESS) == [v.events[i]
                                                       for i in (0, 1, 2, 4, 5)]


# ----------------------------------------------------------------------------- figures

def test_removed_figure_17_caption_is_detected(book_html, broken_site, open_page):
    glued = label_of(book_html / "02_temperature.html", 17).startswith("fig-")
    pattern = (r'(?s)<figure [^>]*id="fig-paper-17".*?</figure>' if glued
               else r"<p><strong>Figure 17\.</strong>.*?</p>")
    base = broken_site(lambda d: edit(d / "02_temperature.html", pattern, "", regex=True))
    visits = visit_pages(open_page, base, ["01_baseline.html", "02_temperature.html"])
    problems, found = figures(visits, range(6, 21))
    assert problems == ["Figure 17: no caption naming it in the book"], problems
    assert 16 in found and 18 in found and 17 not in found


def test_caption_without_image_and_hidden_image_are_detected(book_html, broken_site,
                                                            open_page):
    html = book_html / "01_baseline.html"
    src8, src12 = image_of(html, 8), image_of(html, 12)
    label8, label12 = label_of(html, 8), label_of(html, 12)
    where = "in its <figure>" if label8.startswith("fig-") else "right before the caption"

    def mutate(d):
        edit(d / "01_baseline.html", rf'<img [^>]*src="{re.escape(src8)}"[^>]*/?>', "",
             regex=True)
        edit(d / "01_baseline.html", "</head>",
             f'<style>img[src="{src12}"] {{ visibility: hidden }}</style></head>')
    base = broken_site(mutate)
    problems, _ = figures(visit_pages(open_page, base, ["01_baseline.html"]), range(6, 13))
    assert len(problems) == 2, problems
    assert problems[0] == f"01_baseline.html: '{label8}': no <img> {where}"
    assert problems[1].startswith(f"01_baseline.html: '{label12}': image {src12} is not "
                                  "visible"), problems


def test_caption_parsing():
    p = sitecheck.parse_caption
    assert p("Figure 17.") == ({17}, False)
    assert p("Figure 45 (top) and Figure 46 (bottom).") == ({45, 46}, False)
    assert p("Figures 46 and 48.") == ({46, 48}, False)
    assert p("Figures 7–12: phase trajectories") == (set(range(7, 13)), False)
    assert p("Figure 6 (sensitivity).") == ({6}, True)
    assert p("Figure 13/20 (phase reading).") == ({13, 20}, True)
    assert p("Figure N1.") == (set(), False)
    assert p("Figure 13(a)") == ({13}, False)
    problems, _ = sitecheck.check_figures({}, PAPER_FIGURES)
    assert len(problems) == len(PAPER_FIGURES)


# ----------------------------------------------------------------------------- science book

def mutated(text, old, new, regex=True):
    """`text` with the first match of `old` replaced (the mutation must bite)."""
    out, n = re.subn(old, new, text, count=1, flags=re.S) if regex else \
        (text.replace(old, new, 1), text.count(old))
    assert n, f"mutation did not apply: {old!r}"
    return out


def test_figure_without_caption_and_without_alt_are_detected(book_html):
    name = "01_baseline.html"
    html = read_pages(book_html, [name])[name]
    assert not sitecheck.figure_problems(html, name)
    assert not sitecheck.alt_problems(html, name)
    src = re.search(r"<figure[^>]*>.*?<img [^>]*src=\"([^\"]+)\"", html, re.S).group(1)
    nocap = mutated(html, r"<figcaption>.*?</figcaption>", "")
    assert sitecheck.figure_problems(nocap, name) == [
        f"{name}: image {src}: its <figure> has no <figcaption>"]
    bare = mutated(html, r"<figure[^>]*>(.*?)<figcaption>.*?</figcaption>\s*</figure>",
                   r"<div>\1</div>")
    assert sitecheck.figure_problems(bare, name) == [
        f"{name}: image {src} is not in a <figure>"]
    noalt = mutated(html, rf'(<img [^>]*?)alt="[^"]*"([^>]*src="{re.escape(src)}")',
                    r'\1alt=""\2')
    assert sitecheck.alt_problems(noalt, name) == [f"{name}: image {src} has no alt text"]


def test_raw_markdown_table_is_detected(broken_site, open_page):
    raw = "<p>| w | regime |\n|---|---|\n| 1.2 | periodic |</p>"
    base = broken_site(lambda d: edit(d / "02_temperature.html", "</article>",
                                      raw + "</article>"))
    page, v = open_page(base, "02_temperature.html")
    assert v.status == 200
    assert sitecheck.raw_table_lines(page.evaluate(_ARTICLE_TEXT), "p") == [
        "p: raw Markdown table in the text: | w | regime | |---|---| | 1.2 | periodic |"]
    assert "p: Markdown table row in a paragraph: | w | regime |" in \
        sitecheck.raw_table_problems(page.content(), "p")


def test_figure_numbers_out_of_order_are_detected(book_html):
    name = "01_baseline.html"
    html = read_pages(book_html, [name])[name]
    nums = [n for k, n in sitecheck.caption_numbers(html) if k == "Fig."]
    assert len(nums) >= 2 and not sitecheck.numbering_problems(html, name)
    last = ".".join(map(str, nums[-1]))
    swapped = mutated(html, r'<span class="caption-number">Fig\. [\d.]+ </span>',
                      f'<span class="caption-number">Fig. {last} </span>')
    problems = sitecheck.numbering_problems(swapped, name)
    assert problems and only_about(problems, f"comes after Fig. {last}"), problems


def test_dangling_citation_and_missing_references_page_are_detected(book_html, toc_pages):
    pages = read_pages(book_html, sorted({p.name for p in book_html.glob("*.html")}))
    citing = [n for n, h in pages.items() if 'class="bibtex-citation"' in h]
    assert citing, "no page cites a work"
    name = citing[0]
    broken = dict(pages)
    broken[name] = mutated(pages[name], r'(class="bibtex-citation"[^>]*>.*?href="[^"#]*#)'
                           r'[^"]+"', r'\1no-such-entry"')
    problems = sitecheck.citation_problems(broken, REFERENCES)
    assert len(problems) == 1 and problems[0].startswith(f"{name}: citation ") \
        and "#no-such-entry, not to an entry of" in problems[0], problems
    del broken[REFERENCES]
    assert sitecheck.citation_problems(broken, REFERENCES) == [
        f"no references page {REFERENCES}"]


# ----------------------------------------------------------------------------- math

def test_mathjax_from_a_cdn_is_detected(broken_site, open_page):
    cdn = "https://cdn.jsdelivr.net/npm/mathjax@3/es5/"
    base = broken_site(lambda d: edit(d / "00_model.html", "_static/mathjax/", cdn, count=0))
    page, v = open_page(base, "00_model.html")
    problems, info = sitecheck.check_math(page, v, base)
    assert info["containers"] == 0
    for expected in ("MathJax script not served by the book: " + cdn,
                     "MathJax requested from the network (blocked): " + cdn,
                     "MathJax did not finish typesetting: absent",
                     "only 0 rendered formulas",
                     "math nodes left unrendered"):
        assert any(expected in p for p in problems), (expected, problems)


def test_mathjax_path_alone_from_a_cdn_is_detected(broken_site, open_page):
    """Only the mathjax_path <script> changed (the book loads MathJax once, from
    _assets via html_static_path): the path is caught and offline nothing typesets."""
    cdn = "https://cdn.jsdelivr.net/npm/mathjax@3/es5/tex-chtml.js"
    base = broken_site(lambda d: edit(d / "00_model.html",
                                      'defer="defer" src="_static/mathjax/tex-chtml.js',
                                      f'defer="defer" src="{cdn}'))
    page, v = open_page(base, "00_model.html")
    problems, info = sitecheck.check_math(page, v, base)
    assert any("MathJax script not served by the book: " + cdn in p for p in problems)
    assert info["containers"] == 0, problems


def test_missing_local_mathjax_is_detected(broken_site, open_page):
    base = broken_site(lambda d: (d / "_static" / "mathjax" / "tex-chtml.js").unlink())
    page, v = open_page(base, "00_model.html")
    problems, _ = sitecheck.check_math(page, v, base)
    assert "MathJax did not finish typesetting: absent" in problems, problems
    assert any("HTTP 404: _static/mathjax/tex-chtml.js" in p
               for p in sitecheck.crawl(base).problems())


# ----------------------------------------------------------------------------- search

def test_search_without_the_term_is_detected(broken_site, open_page):
    base = broken_site(lambda d: edit(d / "searchindex.js", r"(?i)lyapunov", "qqqqq",
                                      count=0, regex=True))
    page = open_page.blank(base)
    problems, links = sitecheck.search(page, base, "Lyapunov")
    assert links == [] and len(problems) == 1, problems
    assert problems[0].startswith("search for 'Lyapunov' found nothing")


def test_search_without_index_and_with_a_dead_result_are_detected(broken_site, open_page):
    base = broken_site(lambda d: (d / "searchindex.js").unlink())
    page = open_page.blank(base)
    problems, _ = sitecheck.search(page, base, "Lyapunov", timeout_ms=3000)
    assert len(problems) == 1 and "did not finish within 3 s" in problems[0], problems

    base = broken_site(lambda d: (d / "06_numerics.html").unlink())
    page = open_page.blank(base)
    problems, links = sitecheck.search(page, base, "Lyapunov")
    assert not problems and any("06_numerics.html" in link for link in links)
    problems = sitecheck.check_search_links(links, base)
    assert only_about(problems, "06_numerics.html"), problems


# ----------------------------------------------------------------------------- screenshot

def test_blank_chapter_screenshot_is_detected(broken_site, open_page, tmp_path):
    base = broken_site(lambda d: (d / "01_baseline.html").write_text(
        "<!DOCTYPE html><html><body><p>nothing here</p></body></html>"))
    path = tmp_path / "shot" / "01_baseline.png"
    w, h = screenshot(open_page, base, path)
    problems = sitecheck.check_png(path, min_bytes=50_000, min_width=1280, min_height=3000)
    assert len(problems) == 2, problems
    assert "bytes, expected at least 50000" in problems[0]
    assert problems[1].endswith(f"{w}x{h} px, expected at least 1280x3000")

    (tmp_path / "not.png").write_bytes(b"GIF89a" + bytes(100_000))
    assert sitecheck.check_png(tmp_path / "not.png", 50_000, 1280, 3000)[-1].endswith(
        "not a PNG")
    assert sitecheck.check_png(tmp_path / "absent.png", 50_000, 1280, 3000) == [
        f"{tmp_path / 'absent.png'} was not written"]
