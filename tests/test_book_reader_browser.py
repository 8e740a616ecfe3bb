"""The book as a reader meets it, in headless Chromium at a desktop and a phone width (the
DevTools client and the server of tests/test_book_browser.py).

- Numbers in table cells stay whole: no stylesheet lets a cell break anywhere, and no cell
  whose text is a number (sign, digits, decimal point, exponent, interval brackets) is
  laid out on more than one line, on any page, at 1400 and 420 px.
- A table wider than its box scrolls inside it with a visible cue, its caption outside
  the box that scrolls.
- The errata index reads as cards on a phone: the errata page at 420 px is at most three
  times as tall as at 1400 px.
- Figure numbers: the paper's for a recomputed figure, "S…" for the book's own, no number
  twice; the "Figures and tables" page links to every figure, and each caption links back.
- The verdict on the landing page's first screen, counted from the registry; every
  chapter opens with a "What holds, in short" box.
- The book's notation on every page: no symbol with an ASCII subscript (``C_j``, ``T_ii``)
  in the article's text outside code, math and figures (the errata page's rule), and
  MathJax typesets the page without an error.

Skipped like tests/test_book_browser.py when the book is not built or Chromium is missing.
"""

from __future__ import annotations

import re

import pytest

import test_book_browser as book  # skips this module too without a book or a browser

_content_pages = book._content_pages


server, devtools = book.server, book.devtools  # the fixtures: one server, one browser

WIDTHS = (1400, 420)

# A number as a reader sees one in a cell: an optional sign, digits with a decimal point,
# an exponent, a unit sign, or an interval or list of such in brackets. Written here
# independently of the book's own script (book/theme/urr2rru.js).
_CELLS_JS = r"""(() => {
  const num = String.raw`[+\-−±]?(\d[\d,]*(\.\d*)?|\.\d+)([eE][+\-−]?\d+)?\s?[%°]?`;
  const re = new RegExp(String.raw`^[\[(]?\s*${num}(\s*[,;–]\s*${num})*\s*[\])]?$`);
  const out = {cells: 0, broken: [], anywhere: []};
  for (const cell of document.querySelectorAll('article td, article th')) {
    const s = getComputedStyle(cell);
    if (s.overflowWrap === 'anywhere' || s.wordBreak === 'break-all')
      out.anywhere.push(cell.textContent.trim().slice(0, 40));
    const text = (cell.textContent || '').replace(/[\u00a0\u202f\u2009]/g, ' ').trim();
    if (!re.test(text) || cell.getClientRects().length === 0) continue;
    if (s.display === 'none' || s.visibility === 'hidden') continue;
    out.cells += 1;
    const range = document.createRange();
    range.selectNodeContents(cell);
    const tops = [];
    for (const r of range.getClientRects()) {
      if (r.width < 0.5 || r.height < 0.5) continue;
      if (!tops.some(t => Math.abs(t - r.top) < r.height / 2)) tops.push(r.top);
    }
    if (tops.length > 1) out.broken.push(text + ' (' + tops.length + ' lines)');
  }
  return out;
})()"""

_SCROLL_JS = r"""(() => {
  const scroller = el => {
    for (let p = el.parentElement; p && p !== document.body; p = p.parentElement)
      if (/(auto|scroll)/.test(getComputedStyle(p).overflowX)) return p;
    return null;
  };
  const out = {wide: 0, uncued: [], captions_inside: []};
  for (const table of document.querySelectorAll('article table')) {
    if (table.getClientRects().length === 0) continue;
    const box = scroller(table);
    if (!box) continue;
    if (box.scrollWidth > box.clientWidth + 1) {
      out.wide += 1;
      const cued = box.dataset.urrMore && getComputedStyle(box).maskImage !== 'none';
      if (!cued) out.uncued.push((table.textContent || '').trim().slice(0, 50));
    }
    const cap = table.querySelector(':scope > caption');
    if (cap && getComputedStyle(cap).display !== 'none')
      out.captions_inside.push(cap.textContent.trim().slice(0, 50));
  }
  return out;
})()"""


@pytest.fixture(scope="module")
def pages():
    return _content_pages()


_CAPTIONS_JS = """Array.from(document.querySelectorAll('figure figcaption, div.figure p.caption'))
  .map(c => ({id: (c.closest('figure, div.figure') || {}).id || '',
              number: (c.querySelector('.caption-number') || {}).textContent || '',
              back: Array.from(c.querySelectorAll('a')).map(a => a.href)
                         .filter(h => h.includes('figures.html#list-'))}))"""

_HOLDS_JS = """(() => {
      const box = document.querySelector('.urr-what-holds');
      const code = document.querySelector('article div.cell, article figure');
      const h2 = document.querySelector('article h2');
      if (!box) return null;
      const y = e => e ? e.getBoundingClientRect().top : Infinity;
      return {box: y(box), code: y(code), h2: y(h2), title: box.querySelector('.admonition-title')
              .textContent, text: box.textContent};
    })()"""

book.register("cells", _CELLS_JS)
book.register("scroll", _SCROLL_JS)
book.register("height", "document.documentElement.scrollHeight")
book.register("captions", _CAPTIONS_JS, widths=WIDTHS[:1])
book.register("ids", "Array.from(document.querySelectorAll('[id]')).map(e => e.id)",
              widths=WIDTHS[:1])
book.register("links", "Array.from(document.querySelectorAll('article a')).map(a => a.href)",
              widths=WIDTHS[:1])
book.register("holds", _HOLDS_JS, widths=WIDTHS[:1])

# A letter, an underscore and a subscript, in the article's text outside code, MathJax's
# output and figures (tests/test_errata_page_browser.py's rule, here on every page, with any
# script's letters: JavaScript's \w is ASCII even under /u, and θ_Timax is Greek).
_SUBSCRIPTS_JS = r"""(() => {
  const skip = 'mjx-container, code, pre, script, style, details, .highlight, svg';
  const walker = document.createTreeWalker(document.querySelector('article'),
                                           NodeFilter.SHOW_TEXT);
  const found = [], hyphens = [];
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    if (n.parentElement.closest(skip)) continue;
    for (const m of n.textContent.matchAll(/\p{L}\p{M}?_[\p{L}\p{N}]+/gu)) found.push(m[0]);
    // a number written with a hyphen for its minus sign (the tables print U+2212)
    for (const m of n.textContent.matchAll(/(?<![\p{L}\p{N}.\-\u2212])-(?=\.?\d)/gu))
      hyphens.push(n.textContent.slice(Math.max(m.index - 12, 0), m.index + 8));
  }
  return {found, hyphens, math: document.querySelectorAll('article mjx-container').length,
          errors: Array.from(document.querySelectorAll('article mjx-merror'))
            .map(e => e.textContent).slice(0, 5)};
})()"""

_SYNTHETIC = "book/intro.html"
"""The page where the probe also reads a synthetic paragraph (the would-fail check)."""


def _subscripts(devtools, page):
    """The probe on the page as built, and on the landing page also with a paragraph "the
    wrench C_j at γ = -15°" appended to the article (removed after): the rules must find
    both."""
    out = devtools.js(_SUBSCRIPTS_JS)
    if page == _SYNTHETIC:
        devtools.js("(() => { const p = document.createElement('p'); p.id = 'urr-synthetic'; "
                    "p.textContent = 'the wrench C_j at γ = -15°'; "
                    "document.querySelector('article').append(p); return true; })()")
        synthetic = devtools.js(_SUBSCRIPTS_JS)
        out["synthetic"], out["synthetic_hyphens"] = synthetic["found"], synthetic["hyphens"]
        devtools.js("(() => { document.getElementById('urr-synthetic').remove(); "
                    "return true; })()")
    return out


book.register("subscripts", _subscripts, widths=WIDTHS[:1])


def _probe(devtools, server, page, width):
    """What the probes above found on the page (one navigation per page and width, shared
    with the other browser modules: test_book_browser.page_state)."""
    return book.page_state(devtools, server, page, width)


@pytest.mark.parametrize("width", WIDTHS)
def test_numbers_in_table_cells_stay_on_one_line(server, devtools, pages, width):
    broken, anywhere, cells = {}, {}, 0
    for page in pages:
        r = _probe(devtools, server, page, width)["cells"]
        cells += r["cells"]
        if r["broken"]:
            broken[page] = r["broken"][:5]
        if r["anywhere"]:
            anywhere[page] = r["anywhere"][:3]
    assert cells > 200, f"only {cells} numeric cells found: the check would see nothing"
    assert not anywhere, f"cells that may break anywhere at {width} px: {anywhere}"
    assert not broken, f"numbers broken across lines at {width} px: {broken}"


@pytest.mark.parametrize("width", WIDTHS)
def test_wide_tables_scroll_with_a_cue_and_their_caption_outside(server, devtools, pages,
                                                                width):
    uncued, inside, wide = {}, {}, 0
    for page in pages:
        r = _probe(devtools, server, page, width)["scroll"]
        wide += r["wide"]
        if r["uncued"]:
            uncued[page] = r["uncued"][:3]
        if r["captions_inside"]:
            inside[page] = r["captions_inside"][:3]
    assert not uncued, f"tables that scroll without a cue at {width} px: {uncued}"
    assert not inside, f"captions inside a scrolling box at {width} px: {inside}"
    if width == 420:
        assert wide, "no table scrolls at 420 px: the cue was not exercised"


def test_errata_page_at_a_phone_is_at_most_three_times_as_tall(server, devtools, capsys):
    heights = {w: _probe(devtools, server, "notebooks/errata.html", w)["height"]
               for w in WIDTHS}
    with capsys.disabled():
        print(f"\nerrata page height: {heights[1400]} px at 1400, {heights[420]} px at 420")
    assert heights[420] <= 3 * heights[1400], heights


def test_figure_numbers_are_the_papers_and_unique(server, devtools, pages):
    from urr2rru.figures import numbering
    seen = {}
    for page in pages:
        for c in _probe(devtools, server, page, WIDTHS[0])["captions"]:
            number = c["number"].strip()
            assert number, f"{page}: figure {c['id']} has no number"
            assert number not in seen, f"{number} on {page} and {seen[number]}"
            seen[number] = page
            assert c["back"], f"{page}: {number} does not link to the figures page"
    # the numbers are the registry's: the paper's for what the book recomputes
    assert "Fig. 5 (recomputed)" in seen, sorted(seen)
    assert "Fig. 10 (recomputed)" in seen, sorted(seen)
    assert "Fig. S1" in seen
    assert {numbering.label(f.name) for f in numbering.FIGURES} == set(seen)
    assert seen["Figs. 1, 2, 4 (redrawn from the model)"] == "book/intro.html"


def test_figures_page_links_to_every_figure(server, devtools):
    from urr2rru.figures import numbering
    links = _probe(devtools, server, "book/figures.html", WIDTHS[0])["links"]
    for f in numbering.FIGURES:
        assert any(u.endswith(f"{f.page}.html#{f.name}") for u in links), f.name
        ids = _probe(devtools, server, f"{f.page}.html", WIDTHS[0])["ids"]
        assert f.name in ids, f.name
        if f.interactive:
            assert f.interactive in ids, f.interactive


_VERDICT_JS = r"""(() => {
  const strip = document.querySelector('.urr-verdict');
  const fig = document.querySelector('article figure, article img');
  const h1 = document.querySelector('article h1');
  if (!strip) return null;
  const r = strip.getBoundingClientRect();
  return {top: r.top + scrollY, bottom: r.bottom + scrollY, text: strip.textContent,
          figure: fig ? fig.getBoundingClientRect().top + scrollY : null,
          title: h1.getBoundingClientRect().bottom + scrollY,
          links: Array.from(strip.querySelectorAll('a')).map(a => a.getAttribute('href'))};
})()"""


def test_the_verdict_is_on_the_first_screen_and_counted(server, devtools):
    from urr2rru import errata
    judged = errata.verdicts()
    severity = {e.id: e.severity for e in errata.registry()}
    book._open(devtools, f"{server}/book/intro.html", 1400)
    devtools.page("Emulation.setDeviceMetricsOverride", width=1400, height=1000,
                  deviceScaleFactor=1, mobile=False)
    r = devtools.js(_VERDICT_JS)
    assert r is not None, "no verdict strip on the landing page"
    assert r["top"] >= r["title"] - 1, r
    assert r["top"] < 1000, r
    assert r["figure"] is None or r["top"] < r["figure"], r
    text = " ".join(r["text"].split())
    # the counts, from the registry (independently of the page's own code)
    assert f"{len(judged)} claims" in text
    for v in ("holds", "holds with corrections", "wrong"):
        assert f"{sum(x == v for x in judged.values())} {v}" in text, (v, text)
    assert f"{len(severity)} errata" in text
    # the findings that change a conclusion: wrong claims resting on a 'conclusion' erratum
    changed = [c for c in errata.claims() if judged[c.id] == "wrong"
               and any(severity[i] == "conclusion" for i in c.errata)]
    assert changed
    shown = [c for c in changed if c.statement in text]
    assert len(shown) >= 3, [c.id for c in changed]
    for c in shown:
        assert any(u.endswith(f"{c.chapter}.html") for u in r["links"]), c.id
    assert any("errata.html#erratum-" in u for u in r["links"])


CHAPTERS = ("mobility", "position", "velocity", "singularity", "workspace", "transmission",
            "design")


@pytest.mark.parametrize("chapter", CHAPTERS)
def test_every_chapter_opens_with_what_holds(server, devtools, chapter):
    r = _probe(devtools, server, f"notebooks/{chapter}.html", WIDTHS[0])["holds"]
    assert r is not None, f"{chapter}: no 'What holds, in short' box"
    assert r["title"].strip() == "What holds, in short"
    assert r["box"] < r["h2"], f"{chapter}: the box is not in the chapter's opening"
    assert re.search(r"\d+ claims? of the paper checked here", r["text"]), r["text"]


def test_every_page_in_the_books_notation(server, devtools, pages, capsys):
    """No ASCII subscript in any page's article text; MathJax typeset without errors."""
    found, errors, counts = {}, {}, {}
    for page in pages:
        r = _probe(devtools, server, page, WIDTHS[0])["subscripts"]
        counts[page] = len(r["found"])
        if r["found"]:
            found[page] = sorted(set(r["found"]))[:10]
        if r["errors"]:
            errors[page] = r["errors"]
    with capsys.disabled():
        print("\nASCII subscripts per page: " + ", ".join(
            f"{p.rsplit('/', 1)[-1].removesuffix('.html')} {n}" for p, n in counts.items()))
    assert not errors, f"MathJax errors: {errors}"
    assert not found, f"ASCII subscripts in the prose: {found}"


def test_the_notation_probe_finds_a_synthetic_subscript(server, devtools):
    """The rule above can fail: a paragraph "the wrench C_j" put into a built page is found."""
    r = _probe(devtools, server, _SYNTHETIC, WIDTHS[0])["subscripts"]
    assert "C_j" in r["synthetic"], r
    assert any("γ = -15°" in h for h in r["synthetic_hyphens"]), r


def test_every_number_in_the_prose_has_the_minus_sign(server, devtools, pages):
    """No number in any page's article text (prose, the Markdown and HTML tables the cells
    show) written with a hyphen for its minus sign: U+2212, as the package's tables print
    it (book/_ext/prose_notation.py; the pose "γ = -15°" and Fig. 7's "β [-29, 29]" did)."""
    found = {}
    for page in pages:
        r = _probe(devtools, server, page, WIDTHS[0])["subscripts"]
        if r["hyphens"]:
            found[page] = r["hyphens"][:5]
    assert not found, f"hyphens for minus signs: {found}"
