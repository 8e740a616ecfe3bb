"""The book off the screen's default path: printed, without its PDF, in dark mode, searched
(issue 21, item 6), in headless Chromium (the DevTools client and server of
tests/test_book_browser.py, and its one navigation per page for every module's probes).

- Print (CDP ``Emulation.setEmulatedMedia`` print): no "show code" bar or toggle button
  shows, table rows do not break across pages, every interactive figure is hidden and its
  static twin (the figure it is the variant of, on the same page) shows.
- The footer's PDF link: hidden, and the "make pdf" sentence shown, in a build without the
  PDF; shown, resolving to the PDF, and the sentence hidden after the ``pdf`` target's
  rewrite (the Makefile's own commands, run on a copy of the HTML with a dummy PDF).
- Dark mode: every caption (figures, tables, a table's caption over its box) and the text
  of every admonition meets WCAG AA, 4.5:1, measured on the rendered page: the computed
  colour against the background composited from the first opaque ancestor up.
- No code noise: every visible code cell is a chapter's ``parameters`` cell (the others
  are ``hide-input`` or ``remove-input``), no ``noqa`` anywhere in a page, no pandas
  0..N index column on the provenance page, one way of writing an undefined cell (no
  "÷0").
- Search: the index holds no LaTeX command or code identifier (book/_ext/search_text.py)
  and the search page's snippets show no raw TeX and no code source
  (book/theme/search-snippets.js).

Each check is shown to fail on a page without the fix by the ``*_would_fail`` tests (the
same probe run on a page with the rule disabled or a synthetic page).

Skipped like tests/test_book_browser.py when the book is not built or Chromium is missing.
"""

from __future__ import annotations

import contextlib
import http.server
import json
import re
import shutil
import subprocess
import threading
import time
from functools import partial

import pytest

import test_book_browser as book  # skips this module too without a book or a browser

server, devtools = book.server, book.devtools  # the fixtures: one server, one browser
HTML = book.HTML
ROOT = book.ROOT


_open = book._open  # (url, width, media, theme): the screen, print media, dark mode


@pytest.fixture(scope="module")
def pages():
    return book._content_pages()


@contextlib.contextmanager
def _serve(directory):
    """The URL of ``directory`` served on 127.0.0.1 while the block runs."""
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0),
                                            partial(book._Handler, directory=str(directory)))
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    try:
        yield f"http://127.0.0.1:{httpd.server_address[1]}"
    finally:
        httpd.shutdown()
        httpd.server_close()


# ---------------------------------------------------------------------------------- print

_PRINT_JS = r"""(() => {
  const shown = el => el.getClientRects().length > 0
    && getComputedStyle(el).visibility !== 'hidden';
  const text = el => (el.textContent || '').trim().replace(/\s+/g, ' ').slice(0, 60);
  const out = {toggles: [], rows: 0, split_rows: [], interactive: [], twins: {}};
  // a toggle of hidden code or text: myst-nb's <details class="hide"> bars, any other
  // <details>' summary (the errata page's test sources), sphinx-togglebutton's buttons,
  // sphinx-copybutton's buttons (nothing to copy on paper)
  const bars = 'details.hide, details.toggle-details, .toggle-details, button.toggle-button,'
    + ' summary, button.copybtn';
  for (const el of document.querySelectorAll(bars))
    if (el.closest('article') && shown(el)) out.toggles.push(el.tagName + ': ' + text(el));
  for (const tr of document.querySelectorAll('article tr')) {
    if (!shown(tr)) continue;
    out.rows += 1;
    const s = getComputedStyle(tr);
    if (s.breakInside !== 'avoid' && s.pageBreakInside !== 'avoid')
      out.split_rows.push(text(tr));
  }
  for (const el of document.querySelectorAll('article .urr-interactive'))
    if (shown(el)) out.interactive.push(el.id);
  return out;
})()"""

_SHOWN_JS = """(ids) => Object.fromEntries(ids.map(id => {
  const el = document.getElementById(id);
  return [id, el ? el.getClientRects().length > 0
                   && getComputedStyle(el).visibility !== 'hidden' : null];
}))"""


def _interactive_twins():
    """{page: [(static figure name, interactive id)]}, from the registry of the figures."""
    from urr2rru.figures import numbering
    out = {}
    for f in numbering.FIGURES:
        if f.interactive:
            out.setdefault(f"{f.page}.html", []).append((f.name, f.interactive))
    return out


def _shown_twins(devtools, page):
    ids = [i for pair in _interactive_twins().get(page, []) for i in pair]
    return devtools.js(f"({_SHOWN_JS})({json.dumps(ids)})")


def _probe(devtools, server, page):
    """What the probes of this module found on the page at 1400 px: on the screen, then in
    dark mode, then in print media, on the page loaded once for every browser module
    (test_book_browser.page_state). Registered below, once their scripts are defined."""
    return book.page_state(devtools, server, page, book.WIDTHS[0])


book.register("print", _PRINT_JS, widths=book.WIDTHS[:1], phase="print")
book.register("shown", _shown_twins, widths=book.WIDTHS[:1], phase="print")


def test_print_hides_toggles_keeps_rows_whole_and_prints_static_twins(server, devtools,
                                                                      pages):
    twins = _interactive_twins()
    assert len(twins) >= 4, twins  # Fig. 5, 9, 10 and the σ maps have interactive variants
    rows, problems = 0, {}
    for page in pages:
        r = _probe(devtools, server, page)["print"]
        rows += r["rows"]
        bad = {k: r[k][:4] for k in ("toggles", "split_rows", "interactive") if r[k]}
        pairs = twins.get(page, [])
        if pairs:
            shown = _probe(devtools, server, page)["shown"]
            for static, interactive in pairs:
                assert shown[interactive] is not None, f"{page}: no {interactive}"
                if not shown[static]:
                    bad.setdefault("static twin not printed", []).append(static)
                if shown[interactive]:
                    bad.setdefault("interactive printed", []).append(interactive)
        if bad:
            problems[page] = bad
    assert rows > 300, f"only {rows} table rows printed: the check would see nothing"
    assert not problems, f"in print: {problems}"


def test_every_interactive_figure_has_its_static_twin_on_its_page(pages):
    from urr2rru.figures import numbering
    html = {p: (HTML / p).read_text() for p in pages}
    interactive = {p: set(re.findall(r'class="urr-interactive" id="([^"]+)"', t))
                   for p, t in html.items()}
    registered = {(f"{f.page}.html", f.interactive) for f in numbering.FIGURES if f.interactive}
    drawn = {(p, i) for p, ids in interactive.items() for i in ids}
    assert drawn == registered, (drawn, registered)
    for f in numbering.FIGURES:
        if f.interactive:
            assert f'id="{f.name}"' in html[f"{f.page}.html"], f.name


def test_print_check_would_fail_without_the_print_rules(server, devtools):
    """The probe on the position page with the book's @media print block switched off."""
    _open(devtools, f"{server}/notebooks/position.html", media="print")
    devtools.js("""(() => { for (const sheet of document.styleSheets) {
        if (!(sheet.href || '').includes('/_static/urr2rru.css')) continue;
        for (let i = sheet.cssRules.length - 1; i >= 0; i--)
          if (sheet.cssRules[i].media && /print/.test(sheet.cssRules[i].media.mediaText))
            sheet.deleteRule(i);
      } return true; })()""")
    r = devtools.js(_PRINT_JS)
    assert r["toggles"], r
    assert r["interactive"] == ["urr-fig-fig5"], r
    assert r["split_rows"], "rows would avoid breaks without the rule: the check sees nothing"


# ------------------------------------------------------------------------------------ PDF

_FOOTER_JS = r"""(async () => {
  const shown = el => !!el && el.getClientRects().length > 0
    && getComputedStyle(el).visibility !== 'hidden';
  const link = document.querySelector('p.urr-pdf-link');
  const missing = document.querySelector('p.urr-pdf-missing');
  const a = link && link.querySelector('a');
  let status = null, magic = null;
  if (a) {
    try {
      const r = await fetch(a.href, {headers: {'X-Urr-Probe': '1'}});
      status = r.status;
      magic = new TextDecoder().decode((await r.arrayBuffer()).slice(0, 5));
    } catch (e) { status = String(e); }
  }
  return {link: shown(link), missing: shown(missing),
          missing_text: missing ? missing.textContent : null,
          href: a ? a.href : null, status, magic};
})()"""


def _pdf_rewrite():
    """The shell commands of the Makefile's ``pdf`` target that copy the PDF into the HTML
    and rewrite its footer (the ``if [ -d $(HTML) ]; then ... fi`` recipe line)."""
    text = (ROOT / "Makefile").read_text()
    target = text[text.index("\npdf:"):]
    target = target[:target.index("\nendif")]
    m = re.search(r"\tif \[ -d \$\(HTML\) \]; then(.*?)fi\n", target, re.S)
    assert m, "the pdf target no longer copies the PDF into the HTML"
    return m.group(0).replace("\\\n", " ").strip()


_UNDO_PDF_REWRITE = (('<p class="urr-pdf-link">', '<p class="urr-pdf-link" hidden>'),
                     ('<p class="urr-pdf-missing" hidden>', '<p class="urr-pdf-missing">'))
"""The footer as `make book` writes it, from a build that `make pdf` has rewritten."""


def _copy_html(copy):
    """A copy of the built HTML without the PDF (nor the temporary files of a `sed -i` of
    `make pdf` running beside it)."""
    shutil.copytree(HTML, copy, ignore=shutil.ignore_patterns("urr2rru.pdf", "sed??????"))
    return copy


def _html_without_the_pdf(tmp_path):
    """The built HTML as `make book` leaves it, before `make pdf`: a copy without the PDF,
    its footer rewrite undone where `make pdf` has made it. Always a copy: `make test` runs
    these checks while `make pdf` may be rewriting the footers of the HTML itself."""
    copy = _copy_html(tmp_path / "html-without-pdf")
    for page in copy.rglob("*.html"):
        text = page.read_text()
        for done, undone in _UNDO_PDF_REWRITE:
            text = text.replace(done, undone)
        page.write_text(text)
    return copy


FOOTER_PAGES = ("book/intro.html", "notebooks/position.html", "notebooks/errata.html")
"""The pages whose footer is opened in the browser (the landing page, a chapter, the
errata); the footer is one template, and the markup of every page is checked as text."""


def _footer_markup(html, pages):
    """Per page: is the footer's PDF link marked hidden, and the make-pdf sentence?"""
    out = {}
    for page in pages:
        text = (html / page).read_text()
        out[page] = ('<p class="urr-pdf-link" hidden>' in text,
                     '<p class="urr-pdf-missing" hidden>' in text)
    return out


def _footers(devtools, html):
    """(page, what the footer shows) for FOOTER_PAGES of ``html`` served on 127.0.0.1."""
    with _serve(html) as url:
        out = []
        for page in FOOTER_PAGES:
            _open(devtools, f"{url}/{page}")
            r = devtools.js(_FOOTER_JS)
            r["href_is_the_servers"] = r["href"] == f"{url}/urr2rru.pdf"
            out.append((page, r))
        return out


def test_pdf_link_hidden_without_the_pdf(devtools, pages, tmp_path):
    html = _html_without_the_pdf(tmp_path)
    markup = _footer_markup(html, pages)
    assert all(m == (True, False) for m in markup.values()), markup
    for page, r in _footers(devtools, html):
        assert not r["link"], f"{page}: the PDF link shows in a build without the PDF"
        assert r["missing"], (page, r)
        assert "make pdf" in r["missing_text"], (page, r)
        assert r["status"] == 404, (page, r)  # it would be a dead link


def test_pdf_link_shown_and_resolving_after_make_pdf(devtools, pages, tmp_path):
    copy = _html_without_the_pdf(tmp_path)
    pdf = tmp_path / "urr2rru.pdf"
    pdf.write_bytes(b"%PDF-1.4\n% a stand-in for the book's PDF\n%%EOF\n")
    script = _pdf_rewrite().replace("$(HTML)", str(copy)).replace("$(PDF)", str(pdf))
    done = subprocess.run(["sh", "-c", script], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert (copy / "urr2rru.pdf").read_bytes() == pdf.read_bytes()
    markup = _footer_markup(copy, pages)
    assert all(m == (False, True) for m in markup.values()), markup
    for page, r in _footers(devtools, copy):
        assert r["link"], (page, r)
        assert not r["missing"], (page, r)
        assert r["href_is_the_servers"], (page, r)
        assert r["status"] == 200, (page, r)
        assert r["magic"] == "%PDF-", (page, r)


# ------------------------------------------------------------------------------ dark mode

_CONTRAST_JS = r"""(() => {
  const parse = c => {
    const m = c.match(/rgba?\(([^)]+)\)/);
    if (!m) return null;
    const v = m[1].split(/[ ,\/]+/).filter(Boolean).map(Number);
    return [v[0], v[1], v[2], v.length > 3 ? v[3] : 1];
  };
  const over = (top, bottom) => {  // top composited over an opaque bottom
    const a = top[3];
    return [0, 1, 2].map(i => top[i] * a + bottom[i] * (1 - a)).concat([1]);
  };
  const background = el => {
    const layers = [];
    for (let e = el; e; e = e.parentElement) {
      const c = parse(getComputedStyle(e).backgroundColor);
      if (c && c[3] > 0) { layers.push(c); if (c[3] >= 1) break; }
    }
    let bg = [255, 255, 255, 1];  // the canvas, if no ancestor paints one
    if (layers.length && layers[layers.length - 1][3] >= 1) bg = layers.pop();
    for (const c of layers.reverse()) bg = over(c, bg);
    return bg;
  };
  const lum = c => {
    const f = v => { v /= 255; return v <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4; };
    return 0.2126 * f(c[0]) + 0.7152 * f(c[1]) + 0.0722 * f(c[2]);
  };
  const ratio = (a, b) => { const [x, y] = [lum(a), lum(b)].sort((p, q) => q - p);
                            return (x + 0.05) / (y + 0.05); };
  const ROOTS = 'article figcaption, article p.caption, article table > caption, '
    + 'article .urr-table-caption, article .urr-scroll-cue, article .admonition, '
    + 'article div.caption';
  const out = {checked: 0, low: [], lowest: null};
  const seen = new Set();
  for (const root of document.querySelectorAll(ROOTS)) {
    for (const el of [root, ...root.querySelectorAll('*')]) {
      if (seen.has(el) || el.closest('mjx-assistive-mml, script, style, summary')) continue;
      seen.add(el);
      const own = Array.from(el.childNodes).some(n => n.nodeType === 3 && n.textContent.trim());
      if (!own || el.getClientRects().length === 0) continue;
      const s = getComputedStyle(el);
      if (s.visibility === 'hidden') continue;
      const bg = background(el);
      const fg = over(parse(s.color), bg);
      const r = ratio(fg, bg);
      out.checked += 1;
      const item = {ratio: Math.round(r * 100) / 100, tag: el.tagName.toLowerCase(),
                    cls: String(el.className).slice(0, 40), color: s.color,
                    background: 'rgb(' + bg.slice(0, 3).map(Math.round).join(', ') + ')',
                    text: el.textContent.trim().replace(/\s+/g, ' ').slice(0, 50)};
      if (!out.lowest || r < out.lowest.ratio) out.lowest = item;
      if (r < 4.5) out.low.push(item);
    }
  }
  return out;
})()"""


book.register("contrast", _CONTRAST_JS, widths=book.WIDTHS[:1], phase="dark")


def test_dark_mode_captions_and_admonitions_meet_wcag_aa(server, devtools, pages, capsys):
    checked, low, lowest = 0, {}, None
    for page in pages:
        r = _probe(devtools, server, page)["contrast"]
        checked += r["checked"]
        if r["low"]:
            low[page] = r["low"][:4]
        if r["lowest"] and (lowest is None or r["lowest"]["ratio"] < lowest[1]["ratio"]):
            lowest = (page, r["lowest"])
    with capsys.disabled():
        print(f"\ndark mode: {checked} caption/admonition texts, lowest contrast "
              f"{lowest[1]['ratio']}:1 ({lowest[0]}: {lowest[1]['text']!r})")
    assert checked > 200, f"only {checked} texts measured: the check would see nothing"
    assert not low, f"below 4.5:1 in dark mode: {low}"


def test_contrast_check_would_fail_on_a_low_contrast_caption(server, devtools):
    """The probe on a page whose figure captions are set to the theme's muted grey on a
    surface box (what the theme gave captions before the book's dark-mode rule)."""
    _open(devtools, f"{server}/notebooks/position.html", theme="dark")
    devtools.js("""(() => { const s = document.createElement('style');
      s.textContent = 'html[data-theme="dark"] article figcaption, html[data-theme="dark"] '
        + 'article figcaption * { color: #7d8590 !important; background: #2b3036 !important }';
      document.head.appendChild(s); return true; })()""")
    r = devtools.js(_CONTRAST_JS)
    assert any(i["tag"] in ("figcaption", "p", "span") and i["ratio"] < 4.5 for i in r["low"]), r


# ---------------------------------------------------------------------- code noise, "÷0"

_CELLS_JS = r"""(() => Array.from(document.querySelectorAll('article div.cell')).filter(c => {
    const input = c.querySelector(':scope > div.cell_input');
    return input && input.getClientRects().length > 0 && !input.closest('details:not([open])')
      && getComputedStyle(input).visibility !== 'hidden';
  }).map(c => ({cls: c.className, source: c.querySelector('pre').textContent.slice(0, 80)})))()"""


book.register("code_cells", _CELLS_JS, widths=book.WIDTHS[:1])


def test_every_visible_code_cell_is_a_parameters_cell(server, devtools, pages):
    """The chapters' rule: the ``parameters`` cell (the design and the chapter's knobs) is
    the one code cell shown; every other is ``hide-input`` (behind its toggle) or
    ``remove-input``. The landing page's worked example of the API (tagged
    ``worked-example``) is the one other cell a reader is meant to read."""
    visible, parameters = {}, 0
    for page in pages:
        for c in _probe(devtools, server, page)["code_cells"]:
            tags = c["cls"].split()
            if "tag_parameters" in tags:
                parameters += 1
            elif "tag_worked-example" in tags:  # the landing page's example of the API
                continue
            else:
                visible.setdefault(page, []).append(c["source"])
    assert parameters >= 10, parameters
    assert not visible, f"code cells shown without a toggle: {visible}"


def _page_texts(pages):
    return {p: (HTML / p).read_text() for p in pages}


def test_visible_cell_check_would_fail_on_an_untagged_cell(server, devtools):
    """The probe on the provenance page with its cells' toggles taken away (what an
    untagged cell renders as: its source shown)."""
    _open(devtools, f"{server}/notebooks/provenance.html")
    devtools.js("""(() => { for (const d of document.querySelectorAll('div.cell details.hide')) {
        const input = d.querySelector('div.cell_input');
        d.replaceWith(input); } return true; })()""")
    shown = [c for c in devtools.js(_CELLS_JS) if "tag_parameters" not in c["cls"]]
    assert shown, "an untagged cell would not be seen"


def _assert_clean(texts):
    """No ``noqa`` comment and no undefined cell written "÷0" in any of ``texts``."""
    for page, text in texts.items():
        assert "noqa" not in text, f"{page}: a `# noqa` comment in the page"
        assert "÷0" not in text, f"{page}: an undefined cell as ÷0"
        assert "÷ 0" not in text, f"{page}: an undefined cell as ÷ 0"


def test_no_noqa_and_no_divided_by_zero_sign_in_any_page(pages):
    _assert_clean({p: (HTML / p).read_text() for p in pages})
    position = (HTML / "notebooks/position.html").read_text()
    assert "undefined (0/0)" in position
    assert "infinite (x/0, x ≠ 0)" in position


@pytest.mark.parametrize("noise", ["<td>÷0</td>", "<pre>import y  # noqa: E402</pre>"])
def test_noise_check_would_fail_on_a_page_with_noise(noise):
    with pytest.raises(AssertionError):
        _assert_clean({"synthetic.html": f"<p>text</p>{noise}"})


_INDEX_COLUMN_JS = r"""(() => Array.from(document.querySelectorAll('article table')).map(t => {
  const first = Array.from(t.querySelectorAll('tbody tr')).map(r => r.cells[0]
    ? r.cells[0].textContent.trim() : '');
  return {rows: first.length, counting: first.length > 2
          && first.every((v, i) => v === String(i))};
}))()"""


def test_provenance_has_no_pandas_index_column(server, devtools):
    _open(devtools, f"{server}/notebooks/provenance.html")
    tables = devtools.js(_INDEX_COLUMN_JS)
    assert any(t["rows"] > 5 for t in tables), tables  # the locked versions are a table
    assert not any(t["counting"] for t in tables), tables


def test_index_column_check_would_fail_on_a_pandas_frame(server, devtools):
    import pandas as pd
    html = pd.DataFrame({"package": list("abcdef"), "v": list("123456")}).to_html()
    _open(devtools, f"{server}/notebooks/provenance.html")
    devtools.js(f"(() => {{ document.querySelector('article').insertAdjacentHTML('beforeend',"
                f" {json.dumps(html)}); return true; }})()")
    assert any(t["counting"] for t in devtools.js(_INDEX_COLUMN_JS))


# ------------------------------------------------------------------------- search

def _search_index():
    text = (HTML / "searchindex.js").read_text()
    return json.loads(text[text.index("(") + 1:text.rindex(")")])


# words only TeX or code source put in the index (stemmed as Sphinx stores them): TeX
# commands, and identifiers found only in code (cells, the errata page's test sources);
# each was in the index before book/_ext/search_text.py ("np" and "lambdifi" are not
# here: the prose says `np.radians` and "lambdified")
_TEX_WORDS = ("frac", "mathrm", "cdot", "sqrt", "operatornam")
_CODE_WORDS = ("noqa", "linspac", "errstat", "isclos", "allclos", "nsimplifi")


def test_search_index_holds_no_tex_and_no_code_source():
    terms = _search_index()["terms"]
    assert len(terms) > 1000, len(terms)
    found = [w for w in _TEX_WORDS + _CODE_WORDS if w in terms]
    assert not found, f"in the search index: {found}"
    # the prose is still searchable, code spans of the prose included
    for word in ("jacobian", "erratum", "workspac", "singular", "inverse_kinemat"):
        assert word in terms, word


def test_search_text_strips_math_code_cells_and_tex_in_raw_html():
    """book/_ext/search_text.py on a small doctree (what would fail without it: every
    word below is indexed from the unchanged doctree)."""
    import sys

    from docutils import nodes
    from docutils.utils import new_document
    from sphinx.search import WordCollector
    from sphinx.search.en import SearchEnglish
    sys.path.insert(0, str(ROOT / "book" / "_ext"))
    import search_text

    doc = new_document("test")
    para = nodes.paragraph("", "", nodes.Text("the Jacobian "),
                           nodes.math("\\frac{a}{b}", "\\frac{a}{b}"))
    cell_input = nodes.container(classes=["cell_input"])
    cell_input += nodes.literal_block("import numpy as np", "import numpy as np")
    cell_output = nodes.container(classes=["cell_output"])
    cell_output += nodes.literal_block("printed result", "printed result")
    raw = nodes.raw("", "<td>\\(\\mathrm{rank}\\) holds</td>", format="html")
    doc += [para, nodes.math_block("\\sqrt{x}", "\\sqrt{x}"), cell_input, cell_output, raw]

    def words(tree):
        collector = WordCollector(tree, SearchEnglish({}))
        tree.walk(collector)
        return set(collector.found_words)

    before, after = words(doc), words(search_text.searchable(doc))
    assert {"frac", "sqrt", "numpy", "mathrm"} <= before  # what Sphinx alone indexes
    assert not {"frac", "sqrt", "numpy", "np", "mathrm", "import"} & after, after
    assert {"Jacobian", "printed", "result", "holds"} <= after, after
    assert "numpy" in doc.astext()  # the page's own doctree is not changed


def _search(devtools, server, query, blocked=()):
    devtools.page("Network.enable")
    devtools.page("Network.setBlockedURLs", urls=list(blocked))
    try:
        _open(devtools, f"{server}/search.html?q={query}")
        # Sphinx appends one result every 5 ms and fetches its snippet afterwards: read the
        # snippets in the same evaluation that sees the search finished and every one there
        # (a read after a separate wait once met a result added in between, with no snippet).
        end = time.monotonic() + 120
        while time.monotonic() < end:
            snippets = devtools.js(
                "(() => { const s = document.querySelector('#search-results .search-summary');"
                " const items = Array.from(document.querySelectorAll('#search-results li'));"
                " if (!s || !s.textContent.startsWith('Search finished') || !items.length"
                " || !items.every(li => li.querySelector('p.context'))) return null;"
                " return items.map(li => li.querySelector('p.context').textContent); })()")
            if snippets is not None:
                return snippets
            time.sleep(0.05)
        raise AssertionError(f"the search for {query!r} did not finish with every snippet")
    finally:
        devtools.page("Network.setBlockedURLs", urls=[])


_RAW = re.compile(r"\\[(\[)\]]|\\[A-Za-z]+|[_^]\{|\$[^$\s]|\bimport\b|\bnp\.|Show code cell")
_QUERIES = ("jacobian", "singular", "workspace", "erratum")


def _raw_snippets(snippets):
    return [s[:160] for s in snippets if _RAW.search(s)]


@pytest.mark.parametrize("query", _QUERIES)
def test_search_snippets_show_no_tex_and_no_code(server, devtools, query):
    snippets = _search(devtools, server, query)
    assert snippets, query
    assert not _raw_snippets(snippets), _raw_snippets(snippets)[:4]
    assert any(query in s.lower() for s in snippets), snippets[:3]


def test_search_snippet_check_would_fail_without_the_script(server, devtools):
    """The same queries with book/theme/search-snippets.js blocked: Sphinx's own snippets
    show TeX and code source."""
    raw = [s for q in _QUERIES for s in
           _raw_snippets(_search(devtools, server, q, blocked=["*search-snippets.js*"]))]
    assert raw, "Sphinx's own snippets look clean: the check sees nothing"


def test_tex_to_text(server, devtools):
    _open(devtools, f"{server}/search.html")
    cases = {r"\theta_{13}": "θ13", r"z_0\sec\beta": "z0 sec β",
             r"\mathrm{rank}\,G = 4": "rank G = 4", r"\frac{1}{2}": "1/2"}
    for tex, text in cases.items():
        assert devtools.js(f"urr2rruTexToText({json.dumps(tex)})") == text, tex
