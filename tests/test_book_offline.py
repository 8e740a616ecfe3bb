"""The built book loads nothing from the network.

Runs against book/_build/html (built by `make book`) and is skipped when the
book has not been built. Every resource a page *loads* (scripts, stylesheets,
icons, preloads, images, frames, media, CSS imports and url()s) must be local;
plain <a href="https://..."> links are fine, they are not loads. MathJax must
be the vendored copy, present on disk and referenced by every page with math.
Only the standard library is used.
"""

from __future__ import annotations

import re
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import urlsplit

import pytest

ROOT = Path(__file__).resolve().parents[1]
HTML = ROOT / "book" / "_build" / "html"
MATHJAX = HTML / "_static" / "mathjax" / "tex-chtml.js"
MATHJAX_FONTS = HTML / "_static" / "mathjax" / "output" / "chtml" / "fonts" / "woff-v2"

pytestmark = pytest.mark.skipif(
    not (HTML / "index.html").is_file(),
    reason=f"book not built ({HTML.relative_to(ROOT)}/index.html missing); run `make book`",
)

# <link rel=...> values that make the browser fetch something.
LOADING_RELS = {
    "stylesheet",
    "preload",
    "modulepreload",
    "prefetch",
    "preconnect",
    "dns-prefetch",
    "prerender",
    "icon",
    "shortcut",
    "apple-touch-icon",
    "mask-icon",
    "manifest",
}
# tag -> attributes whose URL is loaded by the browser.
LOADING_ATTRS = {
    "script": ("src",),
    "img": ("src", "srcset"),
    "iframe": ("src",),
    "frame": ("src",),
    "embed": ("src",),
    "object": ("data",),
    "source": ("src", "srcset"),
    "video": ("src", "poster"),
    "audio": ("src",),
    "track": ("src",),
    "input": ("src",),
}
CSS_URL = re.compile(r"""url\(\s*(['"]?)([^'")]*)\1\s*\)""", re.IGNORECASE)
CSS_IMPORT = re.compile(r"""@import\s+(?:url\()?\s*['"]?([^'");\s]+)""", re.IGNORECASE)
# URLs in inline JavaScript, and the words that mark one as a CDN load.
JS_URL = re.compile(r"""(?:https?:)?//[\w-]+(?:\.[\w-]+)+[^\s"'`]*""", re.IGNORECASE)
CDN_WORDS = (
    "unpkg",
    "jsdelivr",
    "cdnjs",
    "require",
    "thebe",
    "googleapis",
    "gstatic",
    "mathjax",
    "widgets",
    "plotly",
    "bokeh",
)


def is_remote(url: str) -> bool:
    url = url.strip()
    if not url or url.lower().startswith("data:"):
        return False
    scheme = urlsplit(url).scheme.lower()
    return url.startswith("//") or scheme in {"http", "https", "ftp", "ws", "wss"}


def srcset_urls(value: str) -> list[str]:
    return [part.strip().split()[0] for part in value.split(",") if part.strip()]


class PageScan(HTMLParser):
    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.loads: list[tuple[str, str]] = []  # (what, url)
        self.inline_css: list[str] = []
        self.inline_js: list[str] = []
        self.script_srcs: list[str] = []
        self.has_math = False
        self._in: str | None = None

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        a = {k.lower(): (v or "") for k, v in attrs}
        if tag == "link":
            rels = set(a.get("rel", "").lower().split())
            if rels & LOADING_RELS and "href" in a:
                self.loads.append((f"<link rel={a['rel']}>", a["href"]))
        for attr in LOADING_ATTRS.get(tag, ()):
            if attr in a:
                urls = srcset_urls(a[attr]) if attr == "srcset" else [a[attr]]
                self.loads.extend((f"<{tag} {attr}>", u) for u in urls)
        if tag == "script" and "src" in a:
            self.script_srcs.append(a["src"])
        if "style" in a:
            self.inline_css.append(a["style"])
        classes = a.get("class", "").split()
        if "math" in classes or tag == "math":
            self.has_math = True
        if tag in ("style", "script"):
            self._in = tag

    def handle_endtag(self, tag: str) -> None:
        if tag == self._in:
            self._in = None

    def handle_data(self, data: str) -> None:
        if self._in == "style":
            self.inline_css.append(data)
        elif self._in == "script":
            self.inline_js.append(data)


def css_loads(text: str) -> list[str]:
    urls = {m.group(2) for m in CSS_URL.finditer(text)}
    urls |= {m.group(1) for m in CSS_IMPORT.finditer(text)}
    return sorted(urls)


def cdn_urls_in_js(text: str) -> list[str]:
    urls = (m.group(0) for m in JS_URL.finditer(text))
    return [u for u in urls if any(w in u.lower() for w in CDN_WORDS)]


def html_pages() -> list[Path]:
    return sorted(HTML.rglob("*.html"))


def scan(path: Path) -> PageScan:
    parser = PageScan()
    parser.feed(path.read_text(encoding="utf-8", errors="replace"))
    parser.close()
    return parser


def test_pages_exist() -> None:
    assert html_pages(), "no HTML pages in the built book"


@pytest.mark.parametrize("page", html_pages(), ids=lambda p: str(p.relative_to(HTML)))
def test_page_loads_nothing_remote(page: Path) -> None:
    s = scan(page)
    bad = [f"{what} {url}" for what, url in s.loads if is_remote(url)]
    bad += [f"inline CSS {u}" for css in s.inline_css for u in css_loads(css) if is_remote(u)]
    bad += [f"inline script: {u}" for js in s.inline_js for u in cdn_urls_in_js(js)]
    assert not bad, f"{page.relative_to(HTML)} loads from the network:\n  " + "\n  ".join(bad)


def test_local_css_loads_nothing_remote() -> None:
    bad = []
    for css in sorted(HTML.rglob("*.css")):
        for url in css_loads(css.read_text(encoding="utf-8", errors="replace")):
            if is_remote(url):
                bad.append(f"{css.relative_to(HTML)}: {url}")
    assert not bad, "CSS loads from the network:\n  " + "\n  ".join(bad)


def test_no_require_js_or_thebe() -> None:
    bad = []
    for page in html_pages():
        for src in scan(page).script_srcs:
            name = urlsplit(src).path.rsplit("/", 1)[-1].lower()
            if name.startswith(("require", "thebe")) or "embed-amd" in name:
                bad.append(f"{page.relative_to(HTML)}: {src}")
    assert not bad, "pages load require.js / thebe / widget embedders:\n  " + "\n  ".join(bad)


def test_vendored_mathjax_present() -> None:
    assert MATHJAX.is_file(), f"{MATHJAX} missing (make assets)"
    fonts = list(MATHJAX_FONTS.glob("MathJax_Main-Regular.woff"))
    assert fonts, f"MathJax CHTML fonts missing in {MATHJAX_FONTS}"


def test_math_pages_use_local_mathjax() -> None:
    math_pages = 0
    for page in html_pages():
        s = scan(page)
        if not s.has_math:
            continue
        math_pages += 1
        local = [
            src
            for src in s.script_srcs
            if not is_remote(src)
            and (page.parent / urlsplit(src).path).resolve() == MATHJAX.resolve()
        ]
        assert local, f"{page.relative_to(HTML)} has math but does not load the vendored MathJax"
    assert math_pages, "no page with math found; the intro page should have some"


def test_errata_links_land_on_their_entries() -> None:
    """Each entry of the errata page links to #erratum-<id> in the chapter that shows
    it; the chapter's HTML must hold an element with that id (the anchor of the
    entry's display in the chapter), so the link lands on the entry, not the top."""
    from urr2rru.errata import registry
    from urr2rru.errata.render import anchor
    from urr2rru.errata.render import chapter_of
    page = (HTML / "notebooks" / "errata.html").read_text()
    links = set(re.findall(r'href="([a-z_]+\.html)#(erratum-[A-Za-z0-9-]+)"', page))
    expected = {(f"{chapter_of(e)[1]}.html", anchor(e)) for e in registry()}
    assert expected <= links, sorted(expected - links)[:5]
    for target, fragment in links:
        html = (HTML / "notebooks" / target).read_text()
        assert f'id="{fragment}"' in html, (target, fragment)
    # the index at the top of the page links to the entries on the page itself
    local = set(re.findall(r'href="#(erratum-[A-Za-z0-9-]+)"', page))
    assert {f for _, f in expected} == local
    assert all(f'id="{f}"' in page for f in local)
