"""The PDF book holds the same book as the HTML.

Runs against book/_build/latex/urr2rru.pdf (built by `make pdf`) and, for what the
reader should find in it, the HTML of `make book`; skipped when the PDF is missing
unless URR2RRU_REQUIRE_PDF=1 (then it fails). The PDF's text comes from poppler's
`pdftotext` (its images from `pdfimages -list`), independent of the LaTeX route
that made it. Compared as letters and digits only (a-z, 0-9, lowercase), so that
line breaks, hyphenation and the fonts' forms of letters (math italic) do not
matter.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import unicodedata
from html.parser import HTMLParser
from pathlib import Path

import pytest

from urr2rru.errata import registry

ROOT = Path(__file__).resolve().parents[1]
PDF = ROOT / "book" / "_build" / "latex" / "urr2rru.pdf"
LOG = PDF.with_suffix(".log")
HTML = ROOT / "book" / "_build" / "html"
PAGES = sorted([*HTML.glob("book/*.html"), *HTML.glob("notebooks/*.html")])
REQUIRED = os.environ.get("URR2RRU_REQUIRE_PDF") == "1"

if not PDF.is_file() and not REQUIRED:
    pytest.skip(f"no PDF ({PDF.relative_to(ROOT)}); run `make pdf`", allow_module_level=True)

LABEL = re.compile(r"\b(?:Table|Tables|Fig\.|Figs\.)\s*\d+(?:\s*[,–-]\s*\d+)*")
HEADINGS = {"h1", "h2", "h3", "h4"}
CAPTIONS = {"figcaption", "caption"}
# Numbers the HTML adds and the PDF numbers its own way, and the "¶" links.
DROPPED_CLASSES = {"section-number", "caption-number", "headerlink"}
MATH = "\x00"  # where a formula was: text is compared up to it


def normal(text):
    """Letters and digits only, lowercase (NFKC: math italic 𝛽 -> β, dropped)."""
    return re.sub(r"[^a-z0-9]", "", unicodedata.normalize("NFKC", text).lower())


def _tool(name):
    path = shutil.which(name)
    if path is None:
        (pytest.fail if REQUIRED else pytest.skip)(f"{name} (poppler-utils) is not installed")
    return path


@pytest.fixture(scope="module")
def pdf():
    assert PDF.is_file(), f"{PDF.relative_to(ROOT)} missing; run `make pdf`"
    assert PDF.stat().st_mtime >= LOG.stat().st_mtime - 1, "the PDF is older than its log"
    return PDF


@pytest.fixture(scope="module")
def pages(pdf):
    """The text of every page of the PDF (pdftotext; pages end with a form feed)."""
    out = subprocess.run([_tool("pdftotext"), "-enc", "UTF-8", str(pdf), "-"],
                         check=True, capture_output=True, text=True).stdout
    return out.split("\f")[:-1] if out.endswith("\f") else out.split("\f")


@pytest.fixture(scope="module")
def text(pages):
    """The PDF's text as one string, words broken at a hyphen and a line end joined."""
    return re.sub(r"-\n\s*", "-", "\n".join(pages))


@pytest.fixture(scope="module")
def normal_text(text):
    return normal(text)


class _Collector(HTMLParser):
    """Text of the headings and captions of a page of the HTML book, and its images
    (Sphinx's _images); formulas (MathJax source) become MATH."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.found = []  # (kind, text)
        self.images = set()
        self._open = []  # (tag, buffer or None) for every open element
        self._drop = 0  # depth of dropped elements (section numbers, math, ...)

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        classes = set((attrs.get("class") or "").split())
        if tag == "img" and "/_images/" in "/" + (attrs.get("src") or ""):
            self.images.add(Path(attrs["src"]).name)
        if tag in ("br", "img", "meta", "link", "input", "hr"):
            return
        drop = bool(classes & DROPPED_CLASSES) or "math" in classes
        if drop and "math" in classes:
            self._emit(MATH)
        self._open.append((tag, [] if tag in HEADINGS | CAPTIONS else None, drop))
        self._drop += drop

    def handle_endtag(self, tag):
        while self._open:
            open_tag, buffer, drop = self._open.pop()
            self._drop -= drop
            if buffer is not None:
                kind = "caption" if open_tag in CAPTIONS else "heading"
                self.found.append((kind, re.sub(r"\s+", " ", "".join(buffer)).strip()))
            if open_tag == tag:
                break

    def handle_data(self, data):
        if not self._drop:
            self._emit(data)

    def _emit(self, data):
        for _, buffer, _ in self._open:
            if buffer is not None:
                buffer.append(data)


@pytest.fixture(scope="module")
def html_book():
    if not PAGES:
        if REQUIRED:
            pytest.fail(f"no HTML pages in {HTML.relative_to(ROOT)}; run `make book`")
        pytest.skip("HTML book not built; run `make book`")
    found, images = [], set()
    for page in PAGES:
        collector = _Collector()
        collector.feed(page.read_text(encoding="utf-8"))
        found += [(page.relative_to(HTML).as_posix(), kind, t) for kind, t in collector.found]
        images |= collector.images
    return found, images


def test_every_heading_and_caption_of_the_html_is_in_the_pdf(html_book, normal_text):
    """Chapters and sections, and every figure and table caption, in the PDF's text
    (up to its first formula), so that no chapter, section or caption is lost."""
    found, _ = html_book
    missing = []
    for page, kind, full in found:
        words = normal(full.split(MATH)[0])[:80]
        if words and words not in normal_text:
            missing.append(f"{page}: {kind} {full.replace(MATH, '[math]')!r}")
    assert not missing, "not in the PDF:\n" + "\n".join(missing)


def test_every_table_and_figure_label_of_the_html_is_in_the_pdf(html_book, text):
    """Each "Table N" / "Fig. N" that a caption or heading of the HTML names."""
    found, _ = html_book
    labels = {m[0] for _, _, t in found for m in LABEL.finditer(t.replace(MATH, " "))}
    assert labels, "the HTML names no Table/Fig. in any caption or heading"
    flat = re.sub(r"\s+", " ", text).lower()  # chapter titles are set in capitals
    missing = sorted(label for label in labels
                     if re.sub(r"\s+", " ", label).lower() not in flat)
    assert not missing, f"labels not in the PDF: {missing}"


def test_every_erratum_id_is_in_the_pdf(text):
    flat = re.sub(r"\s+", "", text)
    ids = [e.id for e in registry()]
    assert ids
    missing = [i for i in ids if i not in flat]
    assert not missing, f"errata not in the PDF: {missing}"


def test_the_pdf_has_every_image_of_the_html(html_book, pdf):
    """As many images as the HTML book shows (pdfimages lists each embedded image;
    soft masks are listed apart and not counted)."""
    _, images = html_book
    listing = subprocess.run([_tool("pdfimages"), "-list", str(pdf)], check=True,
                             capture_output=True, text=True).stdout.splitlines()[2:]
    in_pdf = [row for row in listing if row.split()[2] == "image"]
    assert len(in_pdf) >= len(images), f"{len(in_pdf)} images in the PDF, {len(images)} in the HTML"


def test_no_page_has_an_undefined_reference(pages):
    bad = [n for n, page in enumerate(pages, 1) if "??" in page]
    assert not bad, f"'??' (an undefined reference) on PDF pages {bad}"


def test_no_output_is_shown_as_its_repr(text):
    """An output with no LaTeX rendering (an HTML-only object) would show as
    ``<... object at 0x...>`` (book/_ext/latex_html_tables.py turns HTML tables
    into tables)."""
    reprs = re.findall(r"<[\w.]+(?: object)? at 0x[0-9a-f]+>", text)
    assert not reprs, f"outputs shown as their repr: {reprs[:5]}"


def test_the_latex_log_is_clean(pdf):
    """No TeX error, undefined reference or citation, and no character without a
    glyph (the preamble makes that an error: \\tracinglostchars=3)."""
    log = LOG.read_text(encoding="utf-8", errors="replace")
    undefined = re.compile(r"(Reference|Citation) `[^']*' on page \d+ undefined"
                           r"|There were undefined references")
    problems = [line for line in log.splitlines()
                if line.startswith(("! ", "Missing character")) or undefined.search(line)]
    assert not problems, "\n".join(problems[:20])


def test_the_html_links_the_pdf(html_book):
    """Every page of the HTML links the PDF, and the link resolves to the PDF."""
    unlinked = []
    for page in PAGES:
        hrefs = re.findall(r'href="([^"]*urr2rru\.pdf)"', page.read_text(encoding="utf-8"))
        if not hrefs or not all((page.parent / h).resolve().is_file() for h in hrefs):
            unlinked.append(page.relative_to(HTML).as_posix())
    assert not unlinked, f"pages without a working link to the PDF: {unlinked}"
