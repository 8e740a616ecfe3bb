"""The built book in a real browser: headless Chromium, served from 127.0.0.1.

For every page of the book: it loads with no failed local request, every
image it references is fetched and decodes to a non-blank picture (the
figures and the mechanism diagrams are matplotlib PNGs; the book has no
mermaid or other script-drawn diagrams), the pages with figures show at least
as many as their chapter draws, its math is typeset by MathJax (the DOM after
the scripts ran holds <mjx-container> elements and no raw TeX delimiters), and
no request leaves the machine (Chromium's network log holds no URL outside
127.0.0.1). A screenshot of each page goes to book/_build/screenshots/.

Skipped when the book is not built or Chromium is missing, unless
URR2RRU_REQUIRE_BROWSER=1 (set by .ci/run), which turns a skip into a failure.
"""

from __future__ import annotations

import base64
import http.server
import json
import os
import re
import shutil
import subprocess
import tempfile
import threading
from functools import partial
from pathlib import Path
from urllib.parse import urlsplit

import pytest

ROOT = Path(__file__).resolve().parents[1]
HTML = ROOT / "book" / "_build" / "html"
SHOTS = ROOT / "book" / "_build" / "screenshots"
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
REQUIRE = os.environ.get("URR2RRU_REQUIRE_BROWSER") == "1"

if not (HTML / "index.html").is_file() or CHROMIUM is None:
    why = "book not built" if not (HTML / "index.html").is_file() else "chromium not installed"
    if REQUIRE:
        pytest.fail(f"browser test required but {why}", pytrace=False)
    pytest.skip(why, allow_module_level=True)

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run",
         "--disable-default-apps", "--disable-extensions", "--hide-scrollbars",
         "--disable-features=AutofillServerCommunication"]


class _Handler(http.server.SimpleHTTPRequestHandler):
    log = []

    def log_request(self, code="-", size="-"):
        _Handler.log.append((self.path.split("?")[0], int(code) if str(code).isdigit() else 0))

    def log_message(self, *args):
        pass


@pytest.fixture(scope="module")
def server():
    handler = partial(_Handler, directory=str(HTML))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}"
    httpd.shutdown()
    httpd.server_close()


def _pages():
    return sorted(p.relative_to(HTML).as_posix() for p in HTML.rglob("*.html")
                  if not p.relative_to(HTML).as_posix().startswith(("_", "genindex", "search")))


def _chromium(args, timeout=90):
    with tempfile.TemporaryDirectory() as profile:
        return subprocess.run([CHROMIUM, *FLAGS, f"--user-data-dir={profile}", *args],
                              capture_output=True, text=True, timeout=timeout)


def _page_requests(path):
    """URLs of the requests made on behalf of the page, from Chromium's net log.

    A request belongs to the page when its network isolation key (the top frame's
    site) or its initiator is the local server; Chromium's own background requests
    (updater, account checks: no key, or another site) are not the book's and are
    left out — they fail here anyway, the machine has no network.
    """
    log = json.loads(Path(path).read_text(errors="replace"))
    names = {v: k for k, v in log["constants"]["logEventTypes"].items()}
    urls = set()
    for event in log["events"]:
        params = event.get("params") or {}
        if names.get(event["type"]) != "URL_REQUEST_START_JOB" or "url" not in params:
            continue
        key = str(params.get("network_isolation_key", ""))
        initiator = str(params.get("initiator", ""))
        if "127.0.0.1" in key or "127.0.0.1" in initiator:
            urls.add(params["url"])
    return urls


def _assert_renders(path, what):
    """The image file the browser fetched decodes to a non-empty, non-blank picture."""
    if path.suffix.lower() == ".svg":
        import xml.etree.ElementTree as ET
        root = ET.parse(path).getroot()
        assert len(list(root.iter())) > 5, f"{what}: empty SVG"
        return
    import matplotlib.image as mpimg
    pixels = mpimg.imread(path)
    assert pixels.shape[0] > 50, f"{what}: {pixels.shape}"
    assert pixels.shape[1] > 50, f"{what}: {pixels.shape}"
    assert float(pixels[..., :3].std()) > 0.01, f"{what}: blank image"


FIGURE_PAGES = {"book/intro.html": 1, "notebooks/mobility.html": 1, "notebooks/position.html": 1,
                "notebooks/singularity.html": 3, "notebooks/velocity.html": 1,
                "notebooks/workspace.html": 5, "notebooks/transmission.html": 1,
                "notebooks/stiffness.html": 1}
"""Pages that draw figures and how many at least (each drawn by urr2rru.figures)."""


@pytest.mark.parametrize("page", _pages())
def test_page_in_browser(server, page, tmp_path):
    url = f"{server}/{page}"
    _Handler.log.clear()
    netlog = tmp_path / "net.json"
    dom = _chromium(["--virtual-time-budget=15000", f"--log-net-log={netlog}",
                     "--dump-dom", url])
    assert dom.returncode == 0, dom.stderr[-2000:]
    html = dom.stdout
    # every request stayed on this machine
    requests = _page_requests(netlog)
    assert any(page in u for u in requests), "the net log did not record the page"
    outside = {u for u in requests
               if urlsplit(u).hostname not in (None, "127.0.0.1", "localhost")
               and not u.startswith(("data:", "blob:", "chrome:", "about:"))}
    assert not outside, f"{page} requested outside URLs: {sorted(outside)[:5]}"
    # no failed local request (the browser's own /favicon.ico aside)
    failed = [(p, c) for p, c in _Handler.log if c >= 400 and p != "/favicon.ico"]
    assert not failed, f"{page}: failed requests {failed}"
    # every image of the page was fetched
    fetched = {p for p, c in _Handler.log if c == 200}
    base = "/" + page.rsplit("/", 1)[0] + "/" if "/" in page else "/"
    for src in re.findall(r'<img[^>]+src="([^"]+)"', html):
        if src.startswith("data:"):
            continue
        target = os.path.normpath(base + src.split("?")[0]).replace("\\", "/")
        assert target in fetched, f"{page}: image {src} was not loaded"
        _assert_renders(HTML / target.lstrip("/"), f"{page}: image {src}")
    images = [src for src in re.findall(r'<img[^>]+src="([^"]+)"', html)
              if not src.startswith("data:")]
    assert len(images) >= FIGURE_PAGES.get(page, 0), f"{page}: {len(images)} figures"
    # math typeset: MathJax containers present, no raw display delimiters left
    source = (HTML / page).read_text()
    if "math notranslate" in source:
        assert "<mjx-container" in html, f"{page}: math not typeset"
        assert "\\[" not in re.sub(r"<(script|pre|code)[\s\S]*?</\1>", "", html), page
    # no TeX left as text: "$\\…", "$^", "$_" or "${" outside code means math that the
    # Markdown of a cell's output did not hand to MathJax
    visible = re.sub(r"<[^>]+>", " ",
                     re.sub(r"<(script|pre|code|style)[\s\S]*?</\1>", "", html))
    raw = re.findall(r".{0,30}\$[\\^_{].{0,30}", visible)
    assert not raw, f"{page}: untypeset TeX {raw[:3]}"
    # (the screenshot of each page is taken by the layout test below, at 1400 px)


def test_pages_found():
    pages = _pages()
    assert "book/intro.html" in pages
    assert "notebooks/position.html" in pages
    json.dumps(pages)


# ---------------------------------------------------------------------------
# Layout at a desktop and a phone width, and no text lost to math, on the rendered DOM
# (Chromium driven through the DevTools protocol, as in test_explorer_browser.py)
# ---------------------------------------------------------------------------

WIDTHS = (1400, 420)
"""Viewport widths (CSS px) of a desktop window and a phone."""

_OVERFLOW_JS = """(() => {
  const W = document.documentElement.clientWidth;
  // an element may reach past the window only inside a box that scrolls or clips it
  // (a table wrapper or a display formula with overflow-x set by the book's CSS), or in
  // fixed-position chrome (the theme's off-canvas sidebars at a phone width)
  const contained = el => {
    for (let p = el; p && p !== document.body; p = p.parentElement) {
      const s = getComputedStyle(p);
      if (s.position === 'fixed') return true;
      if (p !== el && /(auto|scroll|hidden|clip)/.test(s.overflowX)) return true;
    }
    return false;
  };
  const bad = [];
  for (const el of document.body.querySelectorAll('*')) {
    const r = el.getBoundingClientRect();
    if (r.width === 0 || r.height === 0 || r.right <= W + 1) continue;
    if (getComputedStyle(el).visibility === 'hidden' || contained(el)) continue;
    bad.push(el.tagName.toLowerCase() + (el.id ? '#' + el.id : '') +
             (el.className && el.className.baseVal === undefined ? '.' +
              String(el.className).trim().split(/\\s+/).join('.') : '') +
             ' right=' + Math.round(r.right) + ' ' + (el.textContent || '').trim().slice(0, 60));
  }
  return {width: W, scrollWidth: document.documentElement.scrollWidth, bad: bad.slice(0, 8)};
})()"""

_MATH_JS = """(async () => {
  if (!window.MathJax || !MathJax.startup) return [];
  await MathJax.startup.promise;
  return Array.from(MathJax.startup.document.math).filter(m => !m.display).map(m => m.math);
})()"""


@pytest.fixture(scope="module")
def devtools():
    from test_explorer_browser import DevTools  # the DevTools client (websocket-client)
    b = DevTools()
    for domain in ("Runtime", "Page"):
        b.page(f"{domain}.enable")
    yield b
    b.close()


def _open(b, url, width):
    b.page("Emulation.setDeviceMetricsOverride", width=width, height=900, deviceScaleFactor=1,
           mobile=width < 600)
    b.page("Page.navigate", url=url)
    b.wait(f"location.href === {json.dumps(url)} && document.readyState === 'complete'", 60)
    b.js("(async () => { if (window.MathJax && MathJax.startup) "
         "await MathJax.startup.promise; return true; })()")


def _content_pages():
    """The pages with content: every page but the root's redirect (index.html, a
    meta refresh to book/intro.html, which the browser leaves at once)."""
    return [p for p in _pages() if 'http-equiv="Refresh"' not in (HTML / p).read_text()[:500]]


_RENDERED = {}
"""(page, width) -> what the DOM showed there: one navigation serves both tests below."""


def _rendered(devtools, server, page, width):
    if (page, width) not in _RENDERED:
        _open(devtools, f"{server}/{page}", width)
        _RENDERED[page, width] = {"overflow": devtools.js(_OVERFLOW_JS),
                                  "maths": devtools.js(_MATH_JS)}
        if width == WIDTHS[0]:   # the top of the page, for a reader of the CI's artefacts
            SHOTS.mkdir(parents=True, exist_ok=True)
            shot = SHOTS / (page.replace("/", "_").removesuffix(".html") + ".png")
            # a 2000 px tall window scrolled to the top (capturing beyond a 900 px viewport
            # re-lays the page out mid-capture: shifted, tables left blank)
            devtools.page("Emulation.setDeviceMetricsOverride", width=width, height=2000,
                          deviceScaleFactor=1, mobile=False)
            devtools.js("new Promise(r => { window.scrollTo(0, 0); "
                        "requestAnimationFrame(() => requestAnimationFrame(() => r(true))); })")
            data = devtools.page("Page.captureScreenshot", format="png")["data"]
            shot.write_bytes(base64.b64decode(data))
            assert shot.stat().st_size > 10_000, f"{page}: blank screenshot"
    return _RENDERED[page, width]


def test_the_redirect_is_the_only_page_left_out():
    assert set(_pages()) - set(_content_pages()) == {"index.html"}


@pytest.mark.parametrize("width", WIDTHS)
@pytest.mark.parametrize("page", _content_pages())
def test_page_layout_has_no_horizontal_overflow(server, devtools, page, width):
    """The page body is no wider than the window, and nothing reaches past its right edge
    outside a box meant to scroll it."""
    r = _rendered(devtools, server, page, width)["overflow"]
    assert r["scrollWidth"] <= r["width"], f"{page} at {width} px: {r}"
    assert not r["bad"], f"{page} at {width} px: past the right edge: {r['bad']}"


@pytest.mark.parametrize("page", _content_pages())
def test_rendered_inline_math_holds_no_words(server, devtools, page):
    """Every formula MathJax typeset inline on the page is a formula: no run of three or
    more letters outside commands and text groups (tests/test_book_text.py's rule, here
    on what the browser typeset, Markdown of cell outputs included)."""
    from test_book_text import plain_words
    maths = _rendered(devtools, server, page, WIDTHS[0])["maths"]
    if '<span class="math notranslate' in (HTML / page).read_text():
        assert maths, f"{page}: MathJax typeset no inline math"
    bad = [tex for tex in maths if plain_words(tex)]
    assert not bad, f"{page}: inline math with words: {bad[:3]}"
