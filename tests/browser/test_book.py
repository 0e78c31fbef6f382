"""The built book in a real browser (Debian's Chromium through Playwright), offline.

Each test's logic lives in sitecheck.py; test_mutations.py runs the same checks on broken
copies of the site to show that each of these tests can fail.
"""

import warnings
from pathlib import Path

import pytest
import sitecheck

pytestmark = pytest.mark.browser

# JavaScript errors / console errors that every page of the current book shows and that
# change nothing a reader sees. Each pattern is matched against
# "pageerror: <message> @ <script path>" or "console.error: <text> @ <source path>".
KNOWN_HARMLESS = {
    # Browser: Chromium asks for /favicon.ico by itself; the book declares no icon (an
    # icon it declared would be a <link href> and checked by the crawl test).
    r"^console\.error: Failed to load resource: .*404.* @ favicon\.ico$":
        "browser's own favicon probe; the book declares none",
}
# entries that need not show on every run (no stale-entry warning for them)
OCCASIONAL = {r"^console\.error: Failed to load resource: .*404.* @ favicon\.ico$"}

PAPER_FIGURES = range(6, 49)
REFERENCES = "references.html"
SCREENSHOTS = Path(__file__).resolve().parents[2] / "_build" / "screenshots"


def visit_pages(opener, base, pages):
    """{page: (visit, figure captions)}: each page opened once in a fresh offline context."""
    out = {}
    for name in pages:
        page, v = opener(base, name)
        out[name] = (v, sitecheck.figure_captions(page) if v.status == 200 else [])
        page.context.close()
    return out


def page_errors(visits, used=None):
    """{page: [problems]} for the pages with a bad status or unexplained JS errors."""
    problems = {}
    for name, (v, _) in visits.items():
        found = sitecheck.js_problems(v, KNOWN_HARMLESS, used)
        if v.status == 404:
            found.insert(0, "HTTP 404: in _toc.yml but not in the built HTML (rebuild: "
                            "`make browser` or tools/build_book.py --no-execute)")
        elif v.status != 200:
            found.insert(0, f"HTTP {v.status}")
        if found:
            problems[name] = found
    return problems


def figures(visits, required=PAPER_FIGURES):
    return sitecheck.check_figures({n: caps for n, (_, caps) in visits.items()}, required)


@pytest.fixture(scope="module")
def toc_visits(site, toc_pages, open_page_session):
    return visit_pages(open_page_session, site, toc_pages)


def test_toc_pages_load_without_js_errors(toc_pages, toc_visits):
    assert toc_pages and list(toc_visits) == toc_pages
    used = set()
    problems = page_errors(toc_visits, used)
    assert not problems, "pages with errors:\n" + "\n".join(
        f"  {p}: {e}" for p, es in problems.items() for e in es)
    stale = set(KNOWN_HARMLESS) - used - OCCASIONAL
    if stale:
        warnings.warn("KNOWN_HARMLESS entries that no page needed (delete them): "
                      + "; ".join(sorted(stale)))


def test_no_page_loads_sphinx_thebe(book_html):
    """_config.yml leaves sphinx_thebe out (an offline book has no kernel to launch):
    under Sphinx 7.4 its inline config script was in every <head> twice, the second copy
    raising "Identifier 'THEBE_JS_URL' has already been declared" on every page."""
    pages = sorted(book_html.glob("*.html"))
    assert pages
    bad = [p.name for p in pages if "THEBE_JS_URL" in p.read_text(encoding="utf-8")
           or "sphinx-thebe" in p.read_text(encoding="utf-8")]
    assert not bad, f"pages still loading sphinx-thebe: {bad}"


def test_paper_figures_6_to_48_are_present_and_visible(toc_visits):
    problems, found = figures(toc_visits)
    assert not problems, "\n".join(problems)
    print("\nfigure -> page, image")
    for n, hits in found.items():
        print(f"  {n:2d}: " + "; ".join(f"{p} {s.rsplit('/', 1)[-1][:12]}" for p, s, _ in hits))
    for nums, page, src in sitecheck.shared_images(found):
        print(f"  figures {nums} share {page} {src}")


def test_math_renders_offline_from_the_books_mathjax(site, open_page):
    page, v = open_page(site, "00_model.html")
    problems, info = sitecheck.check_math(page, v, site, min_containers=10)
    assert not problems, "\n".join(problems)
    print(f"\n00_model: {info['containers']} formulas, MathJax from {info['scripts'][0]}")


def test_internal_links_and_assets_resolve(site, toc_pages):
    c = sitecheck.crawl(site)
    unreached = [p for p in toc_pages if site + p not in c.pages]
    problems = c.problems() + [f"{p}: in _toc.yml, not reachable from index.html"
                               for p in unreached]
    assert not problems, "\n".join(problems)
    print(f"\ncrawled {len(c.pages)} pages, {len(c.status)} URLs, "
          f"{len(c.fragments)} internal #fragment links, {len(c.external)} external URLs "
          "(not fetched)")


def test_search_finds_lyapunov(site, open_page):
    page = open_page.blank(site)
    problems, links = sitecheck.search(page, site, "Lyapunov")
    assert not problems, "\n".join(problems)
    problems = sitecheck.check_search_links(links, site)
    assert not problems, "\n".join(problems)
    print(f"\n'Lyapunov': {len(links)} results: " + ", ".join(
        link[len(site):] for link in links))


def screenshot(open_page, base, path):
    page, v = open_page(base, "01_baseline.html")
    assert v.status == 200
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.exists():
        path.unlink()
    page.screenshot(path=str(path), full_page=True)
    return sitecheck.png_size(path)


def test_baseline_chapter_screenshot(site, open_page):
    path = SCREENSHOTS / "01_baseline.png"
    screenshot(open_page, site, path)
    problems = sitecheck.check_png(path, min_bytes=50_000, min_width=1280, min_height=3000)
    assert not problems, "\n".join(problems)
    print(f"\n{path}: {sitecheck.png_size(path)} px, {path.stat().st_size} bytes")


# --------------------------------------------------------------------------- a science book
# The HTML checks (sitecheck.figure_problems ...) are unit-tested without a browser in
# tests/paper/test_sitecheck.py; here they run on every page of the built book.

def read_pages(book_html, names):
    """{page: html} of the pages that exist (a missing page is the load test's failure)."""
    return {n: (book_html / n).read_text(encoding="utf-8") for n in names
            if (book_html / n).is_file()}


def html_problems(pages, check):
    return [p for name, html in pages.items() for p in check(html, name)]


_ARTICLE_TEXT = "() => (document.querySelector('article') || document.body).innerText"


def test_every_image_is_a_numbered_captioned_figure(book_html, toc_pages):
    problems = html_problems(read_pages(book_html, toc_pages), sitecheck.figure_problems)
    assert not problems, "images without a captioned <figure>:\n" + "\n".join(problems)


def test_every_image_has_alt_text(book_html, toc_pages):
    problems = html_problems(read_pages(book_html, toc_pages), sitecheck.alt_problems)
    assert not problems, "\n".join(problems)


def test_no_raw_markdown_table_in_the_rendered_text(toc_pages, site, open_page_session):
    problems = []
    for name in toc_pages:
        page, v = open_page_session(site, name)
        if v.status == 200:
            problems += sitecheck.raw_table_lines(page.evaluate(_ARTICLE_TEXT), name)
            problems += [p for p in sitecheck.raw_table_problems(page.content(), name)
                         if p not in problems]
        page.context.close()
    assert not problems, "\n".join(problems)


def test_figure_and_table_numbers_increase_on_each_page(book_html, toc_pages):
    pages = read_pages(book_html, toc_pages)
    problems = html_problems(pages, sitecheck.numbering_problems)
    assert not problems, "\n".join(problems)
    counts = {n: len(sitecheck.caption_numbers(h)) for n, h in pages.items()}
    assert sum(counts.values()) > 0, "no numbered figure or table in the book"
    print("\nnumbered figures and tables per page: " + ", ".join(
        f"{n} {c}" for n, c in counts.items() if c))


def test_references_page_and_every_citation_resolve(book_html, toc_pages):
    assert REFERENCES in toc_pages, f"{REFERENCES} is not in _toc.yml"
    names = sorted(set(toc_pages) | {p.name for p in book_html.glob("*.html")})
    pages = read_pages(book_html, names)
    problems = sitecheck.citation_problems(pages, REFERENCES)
    assert not problems, "\n".join(problems)
    cited = sum(h.count('class="bibtex-citation"') for h in pages.values())
    assert cited, "no page cites a work ({cite} renders span.bibtex-citation)"
    print(f"\n{cited} citations resolve to {REFERENCES}")
