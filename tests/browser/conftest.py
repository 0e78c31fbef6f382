"""Fixtures of the browser tests: the built book served on 127.0.0.1, Debian's Chromium
driven by Playwright's sync API (no browser download), offline pages, broken copies.

    make browser                               build the HTML, then run these tests
    .venv/bin/python -m pytest -q tests/browser  run them on the existing _build/html

GEARMODEL_BOOK_HTML=<dir> tests another built book (e.g. _build/quick/_build/html).
"""

import os
import shutil
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
import sitecheck  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
BOOK_HTML = Path(os.environ.get("GEARMODEL_BOOK_HTML", ROOT / "_build" / "html"))
TOC = ROOT / "_toc.yml"
SCREENSHOTS = ROOT / "_build" / "screenshots"
TIMEOUT_MS = 20_000            # any single wait; generous, finite


@pytest.fixture(scope="session")
def book_html():
    if not (BOOK_HTML / "index.html").is_file():
        pytest.fail(f"the built book is missing ({BOOK_HTML}/index.html): build it with "
                    "`make browser` or `.venv/bin/python tools/build_book.py --no-execute`",
                    pytrace=False)
    return BOOK_HTML


@pytest.fixture(scope="session")
def site(book_html):
    """Base URL (ending in /) of the built book, served on a free port."""
    with sitecheck.serve(book_html) as base:
        yield base


@pytest.fixture(scope="session")
def toc_pages():
    return sitecheck.toc_pages(TOC)


@pytest.fixture(scope="session")
def browser():
    exe = shutil.which("chromium")
    if exe is None:
        pytest.fail("Chromium not found: `apt-get install -y chromium` (make browser "
                    "installs it)", pytrace=False)
    from playwright.sync_api import sync_playwright
    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=exe, args=sitecheck.CHROMIUM_ARGS,
                               timeout=60_000)
        yield b
        b.close()


class Opener:
    """opener(base, name) -> (page, visit): a fresh offline context (fresh storage, no
    request leaves 127.0.0.1), the page loaded, its errors and MathJax state recorded."""

    def __init__(self, browser):
        self.browser, self.contexts = browser, []

    def blank(self, base, blocked=None):
        """A new page, not yet navigated, in a fresh offline context."""
        ctx = self.browser.new_context(viewport={"width": 1280, "height": 900})
        ctx.set_default_timeout(TIMEOUT_MS)
        ctx.set_default_navigation_timeout(TIMEOUT_MS)
        self.contexts.append(ctx)
        sitecheck.offline(ctx, base, blocked if blocked is not None else [])
        return ctx.new_page()

    def __call__(self, base, name, **kw):
        blocked = []
        page = self.blank(base, blocked)
        return page, sitecheck.visit(page, base + name, base, blocked, **kw)

    def close(self):
        for ctx in self.contexts:
            ctx.close()
        self.contexts = []


@pytest.fixture
def open_page(browser):
    opener = Opener(browser)
    yield opener
    opener.close()


@pytest.fixture(scope="session")
def open_page_session(browser):
    opener = Opener(browser)
    yield opener
    opener.close()


@pytest.fixture
def broken_site(book_html, tmp_path):
    """broken_site(mutate) -> base URL of a served copy of the book after mutate(dir)."""
    stack = []

    def _make(mutate):
        d = tmp_path / f"site{len(stack)}"
        shutil.copytree(book_html, d)
        mutate(d)
        cm = sitecheck.serve(d)
        stack.append(cm)
        return cm.__enter__()

    yield _make
    for cm in reversed(stack):
        cm.__exit__(None, None, None)
