"""The built book in a real browser: headless Chromium, served from 127.0.0.1.

For every page of the book: it loads with no failed local request, every
image it references is fetched and decodes to a non-blank picture (the
figures and the mechanism diagrams are matplotlib PNGs; the book has no
mermaid or other script-drawn diagrams), the pages with figures show at least
as many as their chapter draws, its math is typeset by MathJax (the DOM after
the scripts ran holds <mjx-container> elements and no raw TeX delimiters), and
no request leaves the machine (the DevTools protocol's record of the page's requests, or
for the root's redirect Chromium's network log, holds no URL outside 127.0.0.1). A
screenshot of each page goes to book/_build/screenshots/.

Every content page is loaded once per width (1400 and 420 px) for the checks of every
browser module run in the same pytest process: each module registers its probes
(``register``) and reads what they found (``page_state``); what must be measured on a
page changed by the test itself (a rule switched off, a synthetic table) loads its own.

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
    """(path, status) of every request served, but those a probe of the tests made itself
    (sent with the header ``X-Urr-Probe``: a HEAD of a figure, the footer's PDF link)."""

    def log_request(self, code="-", size="-"):
        if self.headers.get("X-Urr-Probe"):
            return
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


def _check_requests(page, requested, served):
    """Every request of the page stayed on this machine and none failed (the browser's own
    /favicon.ico aside)."""
    assert any(page in u for u in requested), f"{page}: the page's own request not recorded"
    outside = {u for u in requested
               if urlsplit(u).hostname not in (None, "127.0.0.1", "localhost")
               and not u.startswith(("data:", "blob:", "chrome:", "about:"))}
    assert not outside, f"{page} requested outside URLs: {sorted(outside)[:5]}"
    failed = [(p, c) for p, c in served if c >= 400 and p != "/favicon.ico"]
    assert not failed, f"{page}: failed requests {failed}"


def _check_images(page, images, loaded):
    """Every image of the page was loaded (``loaded``: the sources the browser loaded and
    decoded) and its file decodes to a non-blank picture; at least as many as the chapter
    draws."""
    base = "/" + page.rsplit("/", 1)[0] + "/" if "/" in page else "/"
    images = [src for src in images if not src.startswith("data:")]
    for src in images:
        target = os.path.normpath(base + src.split("?")[0]).replace("\\", "/")
        assert src in loaded, f"{page}: image {src} was not loaded"
        _assert_renders(HTML / target.lstrip("/"), f"{page}: image {src}")
    assert len(images) >= FIGURE_PAGES.get(page, 0), f"{page}: {len(images)} figures"


def _check_typeset(page, typeset, visible):
    """Math typeset: MathJax containers present, no raw display delimiters left; no TeX
    left as text ("$\\…", "$^", "$_" or "${" outside code: math that the Markdown of a
    cell's output did not hand to MathJax)."""
    if "math notranslate" in (HTML / page).read_text():
        assert typeset, f"{page}: math not typeset"
        assert "\\[" not in visible, page
    raw = re.findall(r".{0,30}\$[\\^_{].{0,30}", visible)
    assert not raw, f"{page}: untypeset TeX {raw[:3]}"


@pytest.mark.parametrize("page", _pages())
def test_page_in_browser(server, devtools, page, tmp_path):
    if page in _content_pages():  # from the one navigation every module's probes share
        state = page_state(devtools, server, page, WIDTHS[0])
        requested, served = state["requested"], state["served"]
        images, typeset, visible = state["images"], state["typeset"], state["visible"]
        loaded = state["loaded"]
    else:
        # the root's redirect, which the browser leaves at once: a Chromium of its own,
        # with the network log of the whole browser and 15 s of virtual time
        _Handler.log.clear()
        netlog = tmp_path / "net.json"
        dom = _chromium(["--virtual-time-budget=15000", f"--log-net-log={netlog}",
                         "--dump-dom", f"{server}/{page}"])
        assert dom.returncode == 0, dom.stderr[-2000:]
        requested, served = _page_requests(netlog), list(_Handler.log)
        images = re.findall(r'<img[^>]+src="([^"]+)"', dom.stdout)
        base = "/" + page.rsplit("/", 1)[0] + "/" if "/" in page else "/"
        fetched = {p for p, c in served if c == 200}
        loaded = [s for s in images
                  if os.path.normpath(base + s.split("?")[0]).replace("\\", "/") in fetched]
        typeset = "<mjx-container" in dom.stdout
        visible = re.sub(r"<[^>]+>", " ",
                         re.sub(r"<(script|pre|code|style)[\s\S]*?</\1>", "", dom.stdout))
    _check_requests(page, requested, served)
    _check_images(page, images, loaded)
    _check_typeset(page, typeset, visible)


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


def _open(b, url, width=WIDTHS[0], height=900, media="", theme=None, timeout=180):
    """Navigate to ``url`` at ``width`` px (a phone's emulation under 600), in ``media``
    (CDP Emulation.setEmulatedMedia: "" the screen, "print") and ``theme`` ("dark": the
    theme's data attributes set after the load); return once the page has loaded, MathJax
    has typeset it and two frames have been laid out."""
    b.page("Emulation.setEmulatedMedia", media=media)
    b.page("Emulation.setDeviceMetricsOverride", width=width, height=height,
           deviceScaleFactor=1, mobile=width < 600)
    b.page("Page.navigate", url=url)
    b.wait(f"location.href === {json.dumps(url)} && document.readyState === 'complete'",
           timeout)
    b.js("(async () => { if (window.MathJax && MathJax.startup) "
         "await MathJax.startup.promise; return true; })()")
    if theme:
        b.js(f"(() => {{ document.documentElement.dataset.theme = '{theme}'; "
             f"document.documentElement.dataset.mode = '{theme}'; return true; }})()")
    b.js("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(() => r(true))))")


def _content_pages():
    """The pages with content: every page but the root's redirect (index.html, a
    meta refresh to book/intro.html, which the browser leaves at once)."""
    return [p for p in _pages() if 'http-equiv="Refresh"' not in (HTML / p).read_text()[:500]]


# ---------------------------------------------------------------------------
# One navigation per page and width serves the probes of every module
# ---------------------------------------------------------------------------

PHASES = ("screen", "shot", "dark", "print")
"""The states of one loaded page the probes run in, in this order: the screen as loaded;
(1400 px only) the top of the page screenshotted; dark mode (the theme's data
attributes); print media (CDP Emulation.setEmulatedMedia)."""

PROBES = {}
"""name -> (probe, widths, phase): what each module asks of every content page, run on
the page loaded once per width. A probe is a JS expression (its JSON-able value is kept)
or a function ``(devtools, page) -> value``. The modules register theirs when imported,
and pytest imports every module it collects before the first test runs."""


def register(name, probe, widths=WIDTHS, phase="screen"):
    assert phase in PHASES, phase
    assert name not in PROBES or PROBES[name][0] == probe, f"two probes named {name}"
    PROBES[name] = (probe, tuple(widths), phase)


_STATE = {}
"""(page, width) -> {probe name: value}, and what the page requested and was served."""

_WAIT_RENDERED = ("Array.from(document.querySelectorAll('.urr-interactive'))"
                  ".every(e => e.dataset.rendered)")

_VISIBLE_TEXT_JS = r"""(() => {
  // the page's text outside script, style, pre and code (and MathJax's own output)
  const skip = 'script, style, pre, code, mjx-container';
  const walk = document.createTreeWalker(document.documentElement, NodeFilter.SHOW_TEXT);
  const out = [];
  for (let n = walk.nextNode(); n; n = walk.nextNode())
    if (!n.parentElement.closest(skip)) out.push(n.textContent);
  return out.join(' ');
})()"""


def page_state(devtools, server, page, width):
    """What every registered probe found on ``page`` at ``width``, from one navigation.

    At the first width it also keeps what the page asked for: the URLs of its requests
    (CDP Network.requestWillBeSent on its target, from the navigation until every
    interactive figure has drawn), what the server answered them, its images' sources,
    whether MathJax typeset anything, and its visible text."""
    key = (page, width)
    if key in _STATE:
        return _STATE[key]
    devtools.page("Network.enable")
    _Handler.log.clear()
    first = len(devtools.events)
    _open(devtools, f"{server}/{page}", width)
    state = {}
    if width == WIDTHS[0]:
        devtools.wait(_WAIT_RENDERED, 300)
        state["requested"] = [e["params"]["request"]["url"] for e in devtools.events[first:]
                              if e.get("method") == "Network.requestWillBeSent"]
        state["served"] = list(_Handler.log)
        state["images"] = devtools.js("Array.from(document.images).map(i => "
                                      "i.getAttribute('src')).filter(Boolean)")
        # loaded and decoded, from the server or the browser's cache (an image shown on
        # two pages is fetched once)
        state["loaded"] = devtools.js("Array.from(document.images).filter(i => i.complete "
                                      "&& i.naturalWidth > 0).map(i => i.getAttribute('src'))")
        state["typeset"] = devtools.js("document.querySelector('mjx-container') !== null")
        state["visible"] = devtools.js(_VISIBLE_TEXT_JS)
    del devtools.events[first:]  # the events of this page are read; keep the list short
    for phase in PHASES:
        todo = {n: p for n, (p, widths, ph) in PROBES.items() if ph == phase and width in widths}
        if phase == "shot" and width == WIDTHS[0]:
            _screenshot(devtools, page, width)
        if not todo:
            continue
        if phase == "dark":
            devtools.js("(() => { document.documentElement.dataset.theme = 'dark'; "
                        "document.documentElement.dataset.mode = 'dark'; return true; })()")
        if phase == "print":
            devtools.page("Emulation.setEmulatedMedia", media="print")
        for name, probe in todo.items():
            state[name] = probe(devtools, page) if callable(probe) else devtools.js(probe)
    devtools.page("Emulation.setEmulatedMedia", media="")
    _STATE[key] = state
    return state


def _screenshot(devtools, page, width):
    """The top of the page, for a reader of the CI's artefacts: a 2000 px tall window
    scrolled to the top (capturing beyond a 900 px viewport re-lays the page out
    mid-capture: shifted, tables left blank); the 900 px window restored after."""
    SHOTS.mkdir(parents=True, exist_ok=True)
    shot = SHOTS / (page.replace("/", "_").removesuffix(".html") + ".png")
    devtools.page("Emulation.setDeviceMetricsOverride", width=width, height=2000,
                  deviceScaleFactor=1, mobile=False)
    devtools.js("new Promise(r => { window.scrollTo(0, 0); "
                "requestAnimationFrame(() => requestAnimationFrame(() => r(true))); })")
    data = devtools.page("Page.captureScreenshot", format="png")["data"]
    shot.write_bytes(base64.b64decode(data))
    assert shot.stat().st_size > 10_000, f"{page}: blank screenshot"
    devtools.page("Emulation.setDeviceMetricsOverride", width=width, height=900,
                  deviceScaleFactor=1, mobile=width < 600)
    devtools.js("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(() => "
                "r(true))))")


register("overflow", _OVERFLOW_JS)
register("maths", _MATH_JS, widths=WIDTHS[:1])


def test_the_redirect_is_the_only_page_left_out():
    assert set(_pages()) - set(_content_pages()) == {"index.html"}


@pytest.mark.parametrize("width", WIDTHS)
@pytest.mark.parametrize("page", _content_pages())
def test_page_layout_has_no_horizontal_overflow(server, devtools, page, width):
    """The page body is no wider than the window, and nothing reaches past its right edge
    outside a box meant to scroll it."""
    r = page_state(devtools, server, page, width)["overflow"]
    assert r["scrollWidth"] <= r["width"], f"{page} at {width} px: {r}"
    assert not r["bad"], f"{page} at {width} px: past the right edge: {r['bad']}"


@pytest.mark.parametrize("page", _content_pages())
def test_rendered_inline_math_holds_no_words(server, devtools, page):
    """Every formula MathJax typeset inline on the page is a formula: no run of three or
    more letters outside commands and text groups (tests/test_book_text.py's rule, here
    on what the browser typeset, Markdown of cell outputs included)."""
    from test_book_text import plain_words
    maths = page_state(devtools, server, page, WIDTHS[0])["maths"]
    if '<span class="math notranslate' in (HTML / page).read_text():
        assert maths, f"{page}: MathJax typeset no inline math"
    bad = [tex for tex in maths if plain_words(tex)]
    assert not bad, f"{page}: inline math with words: {bad[:3]}"
