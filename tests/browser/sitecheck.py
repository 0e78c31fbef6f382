"""Checks on the built HTML book, shared by the browser tests and their mutation tests.

Every check returns a list of problems (human-readable strings); an empty list means the
check passed. The tests assert the list is empty on the real book, and that it names the
breakage on a deliberately broken copy (test_mutations.py).
"""

import contextlib
import functools
import http.server
import re
import struct
import threading
import urllib.error
import urllib.request
from dataclasses import dataclass, field
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urljoin, urlsplit

import yaml

CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu",
                 "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--no-first-run"]


# --------------------------------------------------------------------------- the site

def toc_pages(toc_file):
    """The HTML pages of a jupyter-book 1 _toc.yml: root, then every file, in order."""
    toc = yaml.safe_load(Path(toc_file).read_text())
    names = [toc["root"]]

    def walk(entries):
        for e in entries or []:
            if "file" in e:
                names.append(e["file"])
            elif "glob" in e and not any(c in e["glob"] for c in "*?["):
                names.append(e["glob"])         # a glob naming one page (the references)
            for key in ("chapters", "sections"):
                walk(e.get(key))

    for part in toc.get("parts", []):
        walk(part.get("chapters"))
    walk(toc.get("chapters"))
    return [re.sub(r"\.(md|ipynb|py|rst)$", "", n) + ".html" for n in names]


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@contextlib.contextmanager
def serve(directory):
    """Serve `directory` on 127.0.0.1 on a free port; yields the base URL (ending in /)."""
    handler = functools.partial(_QuietHandler, directory=str(directory))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    server.daemon_threads = True
    thread = threading.Thread(target=server.serve_forever, kwargs={"poll_interval": 0.05},
                              daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_port}/"
    finally:
        server.shutdown()
        server.server_close()
        thread.join(5)


def http_get(url, method="GET", timeout=10):
    """(status, content type, body) of a plain HTTP request; body is b"" for HEAD."""
    req = urllib.request.Request(url, method=method)
    try:
        with urllib.request.urlopen(req, timeout=timeout) as r:
            return r.status, r.headers.get_content_type(), r.read()
    except urllib.error.HTTPError as e:
        return e.code, "", b""


# --------------------------------------------------------------------------- the crawl

# (tag, attribute) pairs that reference another resource
_REF_ATTRS = {("a", "href"), ("link", "href"), ("img", "src"), ("script", "src"),
              ("iframe", "src"), ("source", "src"), ("video", "src"), ("video", "poster"),
              ("audio", "src"), ("embed", "src"), ("object", "data"), ("form", "action")}


class _RefParser(HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.refs = []          # (tag, value)
        self.ids = set()

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if a.get("id"):
            self.ids.add(a["id"])
        if tag == "a" and a.get("name"):
            self.ids.add(a["name"])
        for t, attr in _REF_ATTRS:
            if tag == t and a.get(attr):
                self.refs.append((tag, a[attr].strip()))
        if tag == "img" and a.get("srcset"):
            for part in a["srcset"].split(","):
                if part.strip():
                    self.refs.append(("img", part.split()[0]))
        if tag == "meta" and (a.get("http-equiv") or "").lower() == "refresh":
            m = re.search(r"url\s*=\s*['\"]?([^'\"]+)", a.get("content") or "", re.I)
            if m:
                self.refs.append(("meta", m.group(1).strip()))

    handle_startendtag = handle_starttag


@dataclass
class Crawl:
    base: str
    status: dict = field(default_factory=dict)     # url (no query/fragment) -> HTTP status
    pages: dict = field(default_factory=dict)      # page url -> set of element ids
    referrers: dict = field(default_factory=dict)  # url -> [(page, tag, raw reference)]
    fragments: list = field(default_factory=list)  # (page, target page url, fragment, raw)
    external: set = field(default_factory=set)

    def rel(self, url):
        return url[len(self.base):] if url.startswith(self.base) else url

    def broken(self):
        """Every same-origin reference that did not answer 200."""
        out = []
        for url, st in sorted(self.status.items()):
            if st != 200:
                for page, tag, raw in self.referrers.get(url, []):
                    out.append(f"HTTP {st}: {self.rel(url)} (<{tag}> '{raw}' in "
                               f"{self.rel(page)})")
        return out

    def missing_fragments(self):
        """Internal links whose #fragment names no element id in the target page."""
        out = []
        for page, target, frag, raw in self.fragments:
            ids = self.pages.get(target)
            if ids is not None and frag not in ids:
                out.append(f"no id '{frag}' in {self.rel(target)} (<a href='{raw}'> in "
                           f"{self.rel(page)})")
        return sorted(set(out))

    def problems(self):
        return self.broken() + self.missing_fragments()


def crawl(base, start="index.html", fetch=http_get):
    """Crawl the site from `start`: every same-origin page reachable by href (or meta
    refresh) is fetched and parsed; every other same-origin reference (img, script,
    stylesheet, download ...) is requested once. Query and fragment are stripped."""
    c = Crawl(base)
    origin = urlsplit(base)
    queue = [urljoin(base, start)]
    c.referrers[queue[0]] = [("(start)", "start", start)]
    while queue:
        url = queue.pop(0)
        if url in c.status:
            continue
        st, ctype, body = fetch(url)
        c.status[url] = st
        if st != 200 or ctype != "text/html":
            continue
        parser = _RefParser()
        parser.feed(body.decode("utf-8", "replace"))
        c.pages[url] = parser.ids
        for tag, raw in parser.refs:
            if raw.startswith(("mailto:", "javascript:", "data:", "tel:")):
                continue
            target = urlsplit(urljoin(url, raw))
            if target.scheme not in ("http", "https") or target.netloc != origin.netloc:
                c.external.add(target.geturl())
                continue
            clean = target._replace(query="", fragment="").geturl()
            c.referrers.setdefault(clean, []).append((url, tag, raw))
            if tag == "a" and target.fragment:
                c.fragments.append((url, clean, unquote(target.fragment), raw))
            if clean in c.status:
                continue
            if tag in ("a", "meta", "form", "iframe") or clean.endswith((".html", "/")):
                queue.append(clean)          # a page: fetch and parse
            else:
                st, _, _ = fetch(clean, method="HEAD")
                c.status[clean] = st
    return c


# --------------------------------------------------------------------------- browser pages

def _where(url, base):
    """A source location as a path relative to the site (no origin, query or line)."""
    if not url:
        return ""
    url = re.sub(r"(:\d+)+$", "", url.split("?")[0])
    return url[len(base):] if url.startswith(base) else url


@dataclass
class Visit:
    url: str
    status: int = None
    events: list = field(default_factory=list)   # "pageerror: msg @ where" / "console.error: ..."
    blocked: list = field(default_factory=list)  # non-local requests that were aborted
    mathjax: str = ""                            # 'ok', 'absent', 'timeout' or 'error: ...'


def offline(context, base, blocked):
    """Abort every request of `context` whose host is not 127.0.0.1 (recorded in `blocked`)."""
    def route(r):
        if urlsplit(r.request.url).hostname == "127.0.0.1":
            r.continue_()
        else:
            blocked.append(r.request.url)
            r.abort()
    context.route("**/*", route)


_WAIT_MATHJAX = """async (ms) => {
  const mj = window.MathJax;
  if (!mj || !mj.startup || !mj.startup.promise) return 'absent';
  const timeout = new Promise(r => setTimeout(() => r('timeout'), ms));
  return Promise.race([mj.startup.promise.then(() => 'ok', e => 'error: ' + e), timeout]);
}"""


def visit(page, url, base, blocked=None, math_timeout_ms=20000):
    """Open `url`; record the HTTP status, JS errors, console errors and MathJax state.
    Waits for the load event (all scripts and images done) and MathJax's first typeset."""
    v = Visit(url, blocked=blocked if blocked is not None else [])

    def on_error(e):
        m = re.search(r"https?://[^\s)]+", e.stack or "")
        v.events.append(f"pageerror: {e.message} @ {_where(m.group(0) if m else '', base)}")

    def on_console(msg):
        if msg.type == "error":
            v.events.append(f"console.error: {msg.text} @ "
                            f"{_where((msg.location or {}).get('url', ''), base)}")

    page.on("pageerror", on_error)
    page.on("console", on_console)
    resp = page.goto(url, wait_until="load")
    v.status = resp.status if resp else None
    v.mathjax = page.evaluate(_WAIT_MATHJAX, math_timeout_ms)
    return v


def js_problems(visit_, known_harmless, used=None):
    """Errors of a visit that no {regex: reason} entry of `known_harmless` explains."""
    out = []
    for ev in visit_.events:
        hits = [p for p in known_harmless if re.search(p, ev)]
        if hits:
            if used is not None:
                used.update(hits)
        else:
            out.append(ev)
    out += [f"request to a non-local host (blocked): {u}" for u in visit_.blocked]
    return out


# --------------------------------------------------------------------------- figures

_FIGURES_JS = """() => {
  const info = img => {
    if (!img) return null;
    const r = img.getBoundingClientRect();
    return {src: img.getAttribute('src'), complete: img.complete,
            natural_width: img.naturalWidth, natural_height: img.naturalHeight,
            width: r.width, height: r.height,
            visible: img.checkVisibility({checkOpacity: true, checkVisibilityCSS: true})};
  };
  // a numbered figure of the paper: {glue:figure} with :name: fig-paper-N
  const glued = Array.from(document.querySelectorAll('figure[id^="fig-paper-"]')).map(f => {
    const m = f.id.match(/^fig-paper-(\\d+)$/);
    return {caption: f.id, glued: true, paper: m ? parseInt(m[1], 10) : null,
            img: info(f.querySelector('img'))};
  });
  // a caption printed after its image: <img> then <p><strong>Figure N.</strong> ...
  const printed = Array.from(document.querySelectorAll('p > strong:first-child'))
    .filter(s => /^Figures?\\s/.test(s.textContent.trim()) && !s.closest('figcaption')
                 && s.parentElement.textContent.trimStart().startsWith(s.textContent.trim()))
    .map(s => {
      const prev = s.parentElement.previousElementSibling;
      return {caption: s.textContent.trim(), glued: false,
              img: info(prev && prev.tagName === 'IMG' ? prev : null)};
    });
  return glued.concat(printed);
}"""

PAPER_CAPTION = re.compile(r"^Figures?\s+\d")
# parenthesised words that only say which part of a shared image a figure is
POSITIONS = {"top", "bottom", "left", "right", "upper", "lower", "middle",
             "a", "b", "c", "d", "e", "f"}


def figure_captions(page):
    """The book's figures of the paper on the open page: each ``<figure id="fig-paper-N">``
    (a {glue:figure}; its caption is its id) and its image; and each <p> that starts
    with a bold "Figure ..." with the <img> right before it (a caption printed after its
    figure in the same cell output)."""
    return page.evaluate(_FIGURES_JS)


def parse_caption(text):
    """(paper figure numbers, is_variant) of a caption's bold text.
    'Figure 17.' -> ({17}, False); 'Figure 45 (top) and Figure 46 (bottom).' ->
    ({45, 46}, False); 'Figure 6 (sensitivity).' -> ({6}, True);
    'Figures 7–12' -> ({7..12}, False); 'Figure N1.' -> (set(), False)."""
    t = text.strip().rstrip(".:").strip()
    if not PAPER_CAPTION.match(t):
        return set(), False
    quals = [q.strip().lower() for q in re.findall(r"\(([^)]*)\)", t)]
    core = re.sub(r"\([^)]*\)", " ", t)
    nums = set()
    for a, b in re.findall(r"(?<!\w)(\d+)(?:\s*[–—-]\s*(\d+))?(?!\w)", core):
        nums.update(range(int(a), int(b or a) + 1))
    return nums, any(q not in POSITIONS for q in quals)


def check_figures(captions_by_page, required):
    """Problems, and {N: [(page, img src, caption)]} for the paper's figures `required`.
    Every caption's image must exist, be loaded and be visible; every N in `required`
    must have a (non-variant) caption naming it, or a figure labelled fig-paper-N."""
    problems, found = [], {}
    for page, caps in captions_by_page.items():
        for c in caps:
            if c.get("glued"):      # fig-paper-N names the paper's figure N
                nums, variant = ({c["paper"]}, False) if c.get("paper") else (set(), True)
            else:
                nums, variant = parse_caption(c["caption"])
            img = c["img"]
            label = f"{page}: '{c['caption']}'"
            if img is None:
                problems.append(f"{label}: no <img> " + ("in its <figure>" if c.get("glued")
                                                         else "right before the caption"))
            elif not (img["complete"] and img["natural_width"] > 0):
                problems.append(f"{label}: image {img['src']} did not load")
            elif not (img["width"] > 0 and img["height"] > 0 and img["visible"]):
                problems.append(f"{label}: image {img['src']} is not visible "
                                f"({img['width']:.0f}x{img['height']:.0f})")
            if not variant:
                for n in nums:
                    found.setdefault(n, []).append((page, img and img["src"], c["caption"]))
    for n in required:
        if n not in found:
            problems.append(f"Figure {n}: no caption naming it in the book")
    return problems, {n: found[n] for n in sorted(found) if n in required}


def shared_images(found):
    """Groups of figure numbers that share one image: [(numbers, page, src)]."""
    by_src = {}
    for n, hits in found.items():
        for page, src, _ in hits:
            if src:
                by_src.setdefault((page, src), set()).add(n)
    return [(sorted(ns), p, s) for (p, s), ns in by_src.items() if len(ns) > 1]


# --------------------------------------------------------------------------- math

_MATH_JS = """() => ({
  containers: document.querySelectorAll('mjx-container').length,
  merrors: document.querySelectorAll('mjx-merror').length,
  unrendered: Array.from(document.querySelectorAll('span.math, div.math'))
                .filter(e => !e.querySelector('mjx-container')).length,
  scripts: Array.from(document.scripts).map(s => s.src).filter(s => /mathjax/i.test(s)),
})"""


def check_math(page, visit_, base, min_containers=10):
    """Problems with the math of an open (offline) page: MathJax must come from the book
    (_static/mathjax/), have started, rendered > min_containers formulas, every Sphinx
    math node, and produced no error nodes."""
    info = page.evaluate(_MATH_JS)
    problems = []
    if not info["scripts"]:
        problems.append("no MathJax <script> on the page")
    foreign = [s for s in info["scripts"] if not s.startswith(base + "_static/mathjax/")]
    if foreign:
        problems.append(f"MathJax script not served by the book: {foreign[0]}"
                        + (f" (and {len(foreign) - 1} more)" if len(foreign) > 1 else ""))
    blocked = [u for u in visit_.blocked if "mathjax" in u.lower()]
    if blocked:
        problems.append(f"MathJax requested from the network (blocked): {blocked[0]}"
                        + (f" (and {len(blocked) - 1} more)" if len(blocked) > 1 else ""))
    if visit_.mathjax != "ok":
        problems.append(f"MathJax did not finish typesetting: {visit_.mathjax}")
    if info["containers"] <= min_containers:
        problems.append(f"only {info['containers']} rendered formulas (mjx-container), "
                        f"expected more than {min_containers}")
    if info["unrendered"]:
        problems.append(f"{info['unrendered']} math nodes left unrendered")
    if info["merrors"]:
        problems.append(f"{info['merrors']} MathJax error nodes (mjx-merror)")
    return problems, info


# --------------------------------------------------------------------------- search

_SEARCH_DONE = """() => {
  const s = document.querySelector('#search-results p.search-summary');
  return !!s && s.textContent.trim().length > 0;
}"""


def search(page, base, term, timeout_ms=15000):
    """Run the book's Sphinx search for `term`: (problems, [absolute result hrefs])."""
    page.goto(f"{base}search.html?q={term}", wait_until="load")
    try:
        page.wait_for_function(_SEARCH_DONE, timeout=timeout_ms)
    except Exception as e:     # playwright TimeoutError
        return [f"search for '{term}' did not finish within {timeout_ms / 1000:.0f} s "
                f"({type(e).__name__})"], []
    links = page.eval_on_selector_all("#search-results ul.search li a",
                                      "as => as.map(a => a.href)")
    if not links:
        summary = page.text_content("#search-results p.search-summary").strip()
        return [f"search for '{term}' found nothing: {summary}"], []
    return [], links


def check_search_links(links, base, fetch=http_get):
    """Every result must be a page of the book that answers 200."""
    problems = []
    for href in links:
        clean = urlsplit(href)._replace(query="", fragment="").geturl()
        if not clean.startswith(base):
            problems.append(f"search result outside the book: {href}")
            continue
        st, ctype, _ = fetch(clean)
        if st != 200 or ctype != "text/html":
            problems.append(f"search result {href}: HTTP {st} {ctype}")
    return problems


# --------------------------------------------------------------------------- screenshot

def png_size(path):
    """(width, height) from a PNG's IHDR, or None if the file is not a PNG."""
    data = Path(path).read_bytes()[:24]
    if len(data) < 24 or data[:8] != b"\x89PNG\r\n\x1a\n" or data[12:16] != b"IHDR":
        return None
    return struct.unpack(">II", data[16:24])


def check_png(path, min_bytes, min_width, min_height, max_side=100_000):
    path = Path(path)
    if not path.is_file():
        return [f"{path} was not written"]
    problems = []
    size = path.stat().st_size
    if size < min_bytes:
        problems.append(f"{path}: {size} bytes, expected at least {min_bytes}")
    dims = png_size(path)
    if dims is None:
        return problems + [f"{path}: not a PNG"]
    w, h = dims
    if not (min_width <= w <= max_side and min_height <= h <= max_side):
        problems.append(f"{path}: {w}x{h} px, expected at least {min_width}x{min_height}")
    return problems


# --------------------------------------------------------------------------- science book
# Checks on a page's HTML string (BeautifulSoup, installed with jupyter-book), so that they
# run without a browser on small pages too (tests/paper/test_sitecheck.py).

#: images that need no numbered figure: the theme's logo and MathJax's own assets
ALLOWED_IMAGES = (re.compile(r"(^|/)_static/mathjax/|mathjax", re.I),)
_ALLOWED_IMAGE_CLASSES = ("logo", "logo__image")


def _soup(html):
    from bs4 import BeautifulSoup
    return BeautifulSoup(html, "html.parser")


def _article(soup):
    """The page's article (the chapter's body), or the whole page if it has none."""
    return soup.find("article") or soup


def _text(el):
    return " ".join(el.get_text(" ").split())


def _allowed_image(img, allowed=ALLOWED_IMAGES):
    classes = img.get("class") or []
    src = img.get("src") or ""
    return (any(c in _ALLOWED_IMAGE_CLASSES for c in classes)
            or any(p.search(src) for p in allowed))


def _caption_text(figcaption):
    """A figure caption's words without its number and its "#" permalink."""
    body = figcaption.find(class_="caption-text")
    if body is None:
        body = _soup(str(figcaption))
        for el in body.find_all(class_=("caption-number", "headerlink")):
            el.decompose()
    return _text(body)


def figure_problems(html, page="", allowed=ALLOWED_IMAGES):
    """Every <img> of the page's article sits in a <figure> whose own <figcaption> has
    words (an image the book shows is a numbered, captioned figure).

    Parameters
    ----------
    html : str
        A page of the built book.
    page : str
        Its name, for the messages.
    allowed : sequence of re.Pattern
        src patterns of images that need no figure (besides the logo).

    Returns
    -------
    list of str
        One message per offending image (empty if none).
    """
    out = []
    for img in _article(_soup(html)).find_all("img"):
        if _allowed_image(img, allowed):
            continue
        src = img.get("src") or "(no src)"
        fig = img.find_parent("figure")
        cap = fig.find("figcaption", recursive=False) if fig is not None else None
        if fig is None:
            out.append(f"{page}: image {src} is not in a <figure>")
        elif cap is None:
            out.append(f"{page}: image {src}: its <figure> has no <figcaption>")
        elif not _caption_text(cap):
            out.append(f"{page}: image {src}: its <figcaption> has no text")
    return out


_IMAGE_FILE = r"\S*\.(png|jpe?g|svg|gif|webp)"


def alt_problems(html, page=""):
    """Every <img> of the page has an alt text; in the article it is a description, not
    the image's file (what Sphinx writes when a figure has no :alt:).

    Parameters
    ----------
    html : str
        A page of the built book.
    page : str
        Its name, for the messages.

    Returns
    -------
    list of str
        One message per offending image.
    """
    soup = _soup(html)
    article = _article(soup)
    out = []
    for img in soup.find_all("img"):
        src = img.get("src") or "(no src)"
        alt = (img.get("alt") or "").strip()
        if not alt:
            out.append(f"{page}: image {src} has no alt text")
        elif article is not soup and img in article.find_all("img") and (
                alt == src.strip() or re.fullmatch(_IMAGE_FILE, alt, re.I)):
            out.append(f"{page}: image {src}: its alt text is its file name ({alt})")
    return out


_TABLE_RULE = re.compile(r"^\s*\|.*(\|\s*:?-{3,}|\|\s*---\s*\|)")
_TABLE_ROW = re.compile(r"^\s*\|.*\|\s*$", re.M)


def raw_table_lines(text, page=""):
    """Lines of a page's rendered text (its innerText) that are a Markdown table's rule:
    a line that starts with "|" and holds "|---" or "| --- |".

    Parameters
    ----------
    text : str
        The text (e.g. ``article.innerText`` in the browser).
    page : str
        Its name, for the messages.

    Returns
    -------
    list of str
    """
    return [f"{page}: raw Markdown table in the text: {line.strip()[:80]}"
            for line in text.splitlines() if _TABLE_RULE.match(line)]


def raw_table_problems(html, page=""):
    """Markdown table syntax left unrendered on a page: a table rule in the article's
    text (input cells and maths left out), or a text line "| ... |" inside a <p>.

    Parameters
    ----------
    html : str
        A page of the built book.
    page : str
        Its name, for the messages.

    Returns
    -------
    list of str
    """
    article = _article(_soup(html))
    # code inputs and maths ("|x|", MathJax's assistive MathML) are not prose
    for el in (article.find_all(["script", "style", "mjx-container", "math"])
               + article.find_all(class_=("cell_input", "math"))):
        el.decompose()
    for br in article.find_all("br"):
        br.replace_with("\n")
    out = raw_table_lines(article.get_text(), page)
    for p in article.find_all("p"):
        for line in _TABLE_ROW.findall(p.get_text()):
            msg = f"{page}: Markdown table row in a paragraph: {line.strip()[:80]}"
            if msg not in out:
                out.append(msg)
    return out


def caption_numbers(html):
    """[(kind, number)] of the numbered figures ("Fig.") and tables ("Table") of a page,
    in reading order: ("Fig.", (1, 2)) for "Fig. 1.2".

    Parameters
    ----------
    html : str
        A page of the built book.

    Returns
    -------
    list of (str, tuple of int)
    """
    out = []
    for span in _article(_soup(html)).find_all("span", class_="caption-number"):
        m = re.match(r"\s*(.*?)\s*(\d+(?:\.\d+)*)\.?\s*$", span.get_text())
        if m and span.find_parent(["figcaption", "caption"]) is not None:
            table = span.find_parent("caption") is not None
            kind = "Table" if table else m.group(1) or "Fig."
            out.append((kind, tuple(int(x) for x in m.group(2).split("."))))
    return out


def numbering_problems(html, page=""):
    """Figure numbers, and table numbers, increase in reading order on the page.

    Parameters
    ----------
    html : str
        A page of the built book.
    page : str
        Its name, for the messages.

    Returns
    -------
    list of str
    """
    last, out = {}, []
    for kind, num in caption_numbers(html):
        show = ".".join(map(str, num))
        if kind in last and num <= last[kind]:
            out.append(f"{page}: {kind} {show} comes after {kind} "
                       f"{'.'.join(map(str, last[kind]))}")
        last[kind] = num
    return out


def citation_problems(pages, references="references.html"):
    """The references page exists and lists works; every citation rendered on a page
    (``span.bibtex-citation``) links to an entry of it, and every other link into it
    names an element of it.

    Parameters
    ----------
    pages : dict
        ``{page name: html}`` of the book's pages (names relative to the site root).
    references : str
        The name of the references page.

    Returns
    -------
    list of str
    """
    from posixpath import dirname, join, normpath
    if references not in pages:
        return [f"no references page {references}"]
    ref_soup = _soup(pages[references])
    entries = {el["id"] for el in ref_soup.find_all(class_="citation", id=True)}
    ids = {el["id"] for el in ref_soup.find_all(id=True)}
    out = [] if entries else [f"{references}: no bibliography entries"]
    for name, html in pages.items():
        soup = _article(_soup(html))
        for a in soup.find_all("a", href=True):
            target, _, frag = a["href"].partition("#")
            path = normpath(join(dirname(name), target)) if target else name
            in_cite = a.find_parent("span", class_="bibtex-citation") is not None
            if in_cite and (path != references or frag not in entries):
                out.append(f"{name}: citation {_text(a)} links to {a['href']}, not to an "
                           f"entry of {references}")
            elif path == references and frag and frag not in ids:
                out.append(f"{name}: link {a['href']} names nothing in {references}")
        for cite in soup.find_all("span", class_="bibtex-citation"):
            if not cite.find("a", href=True):
                out.append(f"{name}: unresolved citation {_text(cite) or '(empty)'}")
        for el in soup.find_all(["p", "li", "td", "figcaption"]):
            if el.find(["code", "pre"]) is None and re.search(r"\{cite(:\w+)?\}`",
                                                               el.get_text()):
                out.append(f"{name}: a {{cite}} role left as text: {_text(el)[:80]}")
    return out
