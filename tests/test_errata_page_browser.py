"""The errata page as a reader meets it, in headless Chromium at 1400 and 420 px (the
DevTools client and the server of tests/test_book_browser.py), and the static figures of
every page.

- The block of the entries that change a conclusion comes first, then a legend of the
  severities in their rank (typo < formula < result < conclusion, the ambiguities apart),
  each in a hue of its own that the entries' badges share, then the page's table of
  contents, and all of it before the index and the entries.
- A filter by severity and by section, that runs on the page served from 127.0.0.1 with
  nothing fetched from elsewhere, hides and shows the index's rows and the entries as the
  registry says they should, keeps its choice in the address, and is not printed.
- The evidence is in the book's notation: no symbol written with an ASCII subscript
  (``T_ii``, ``θ_Timax``) outside code, every formula typeset by MathJax without error.
- The errata index reads as cards on a phone, a table on a desktop; the page at 420 px is
  at most three times as tall as at 1400 px.
- Every static figure of the book opens its full-size image on a tap: its <img> inside a
  link to the PNG.

Skipped like tests/test_book_browser.py when the book is not built or Chromium is missing.
"""

from __future__ import annotations

import json
import re

import pytest

import test_book_browser as book  # skips this module too without a book or a browser
import test_book_reader_browser  # noqa: F401 (registers the ``subscripts`` probe)

server, devtools = book.server, book.devtools  # the fixtures: one server, one browser

PAGE = "notebooks/errata.html"
WIDTHS = (1400, 420)

SEVERITY_RANK = ["typo", "formula", "result", "conclusion"]
"""The severities from least to most grave, as urr2rru.errata.entry describes them (a slip
that changes no result; a wrong formula that the results survive; a wrong number, table or
figure; a wrong claim); "ambiguity" is a reading, apart from the rank."""


_open = book._open


def _on_the_errata_page(js):
    """A probe of test_book_browser's shared navigation that runs on the errata page alone."""
    return lambda devtools, page: devtools.js(js) if page == PAGE else None


def _state(devtools, server, width):
    return book.page_state(devtools, server, PAGE, width)


def _entries_by(key):
    from urr2rru import errata
    out = {}
    for e in errata.registry():
        out.setdefault(getattr(e, key), set()).add(e.id)
    return out


# ---------------------------------------------------------------- the page's opening
_OPENING_JS = r"""(() => {
  const top = el => el ? el.getBoundingClientRect().top + scrollY : null;
  const block = Array.from(document.querySelectorAll('article .admonition'))
    .find(a => /Changes a conclusion/.test(
      a.querySelector('.admonition-title')?.textContent || ''));
  const first = document.querySelector('article span[id^="erratum-"]');
  const legend = document.querySelector('article .urr-severity-legend');
  return {
    block: top(block), legend: top(legend),
    toc: top(document.querySelector('article nav.urr-errata-toc')),
    filter: top(document.querySelector('article .urr-errata-filter')),
    index: top(document.querySelector('article div.urr-errata-index table')),
    entry: top(first && first.closest('p')),
    figure: top(document.querySelector('article figure, article img')),
    blockLinks: block ? Array.from(block.querySelectorAll('a[href^="#erratum-"]'))
      .map(a => a.getAttribute('href').slice(9)) : [],
    earlier: block ? Array.from(document.querySelectorAll(
      'article .admonition, article table, article nav, article .urr-severity-legend'))
      .filter(e => e !== block && top(e) < top(block)).length : null,
    viewport: innerHeight,
  };
})()"""


book.register("errata_opening", _on_the_errata_page(_OPENING_JS))


@pytest.mark.parametrize("width", WIDTHS)
def test_conclusions_block_comes_first_then_legend_and_contents(server, devtools, width):
    r = _state(devtools, server, width)["errata_opening"]
    assert r["block"] is not None, "no 'Changes a conclusion' block"
    assert r["earlier"] == 0, "a table, box or list of the page comes before the block"
    assert r["block"] < r["viewport"], f"the block starts below the first screen: {r}"
    assert r["figure"] is None or r["block"] < r["figure"]
    assert set(r["blockLinks"]) == _entries_by("severity")["conclusion"], r["blockLinks"]
    order = [r[k] for k in ("block", "legend", "toc", "filter", "index", "entry")]
    assert None not in order, r
    assert order == sorted(order), r


_LEGEND_JS = r"""(() => {
  const legend = document.querySelector('article .urr-severity-legend');
  if (!legend) return null;
  const colour = b => getComputedStyle(b).backgroundColor;
  const badges = Array.from(legend.querySelectorAll('.sd-badge')).map(b => ({
    word: b.textContent.trim(), colour: colour(b), ranked: !!b.closest('ol')}));
  const entries = {};
  for (const span of document.querySelectorAll('article p > span[id^="erratum-"]')) {
    const b = span.parentElement.querySelector('.sd-badge');
    if (!b) continue;
    (entries[b.textContent.trim()] ||= new Set()).add(colour(b));
  }
  return {badges, entries: Object.fromEntries(Object.entries(entries)
    .map(([k, v]) => [k, Array.from(v)]))};
})()"""


def _rgb(css):
    return tuple(float(x) for x in re.findall(r"[\d.]+", css)[:3])


def _hue(rgb):
    import colorsys
    h, light, s = colorsys.rgb_to_hls(*(c / 255 for c in rgb))
    return h * 360, s, light


book.register("errata_legend", _on_the_errata_page(_LEGEND_JS), widths=WIDTHS[:1])


def test_severity_legend_in_rank_order_with_a_hue_each(server, devtools):
    from urr2rru.errata import entry
    assert list(entry.RANKED) == SEVERITY_RANK  # the package ranks them as described
    r = _state(devtools, server, WIDTHS[0])["errata_legend"]
    assert r is not None, "no severity legend on the errata page"
    words = [b["word"] for b in r["badges"]]
    assert words == [*SEVERITY_RANK, "ambiguity"], words
    assert [b["ranked"] for b in r["badges"]] == [True] * 4 + [False], r["badges"]
    colours = {b["word"]: _rgb(b["colour"]) for b in r["badges"]}
    # each severity its own colour: far apart in RGB, and the coloured ones in hue
    for i, a in enumerate(words):
        for b in words[i + 1:]:
            d = sum((x - y) ** 2 for x, y in zip(colours[a], colours[b])) ** 0.5
            assert d > 60, (a, b, colours[a], colours[b])
            (ha, sa, _), (hb, sb, _) = _hue(colours[a]), _hue(colours[b])
            if sa > 0.3 and sb > 0.3:
                gap = min(abs(ha - hb), 360 - abs(ha - hb))
                assert gap > 20, (a, b, ha, hb)
    # the entries' badges wear the legend's colours
    assert set(r["entries"]) == set(words)
    for word, seen in r["entries"].items():
        assert [_rgb(c) for c in seen] == [colours[word]], (word, seen)


_TOC_JS = r"""(() => {
  const nav = document.querySelector('article nav.urr-errata-toc');
  if (!nav) return null;
  const hrefs = Array.from(nav.querySelectorAll('a')).map(a => a.getAttribute('href'));
  return {hrefs, missing: hrefs.filter(h => !h.startsWith('#')
                                        || !document.getElementById(h.slice(1))),
          sections: Array.from(document.querySelectorAll('article span[id^="errata-section-"]'))
            .map(s => s.id)};
})()"""


book.register("errata_toc", _on_the_errata_page(_TOC_JS), widths=WIDTHS[:1])


def test_table_of_contents_links_every_section_and_block(server, devtools):
    from urr2rru.errata.render import section_anchor
    r = _state(devtools, server, WIDTHS[0])["errata_toc"]
    assert r is not None, "no table of contents on the errata page"
    assert not r["missing"], r["missing"]
    sections = {section_anchor(s) for s in _entries_by("section")}
    assert sections <= set(r["sections"])
    assert {f"#{s}" for s in sections} <= set(r["hrefs"]), r["hrefs"]
    for block in ("conclusions", "severities", "index", "filter"):
        assert any(block in h for h in r["hrefs"]), (block, r["hrefs"])


# ---------------------------------------------------------------- the filter
_SHOWN_JS = r"""(() => {
  const seen = el => el.getClientRects().length > 0;
  const entries = Array.from(document.querySelectorAll('article span[id^="erratum-"]'))
    .filter(s => s.parentElement.tagName === 'P' && s.parentElement.firstElementChild === s
                 && seen(s.parentElement))
    .map(s => s.id.slice(8));
  const rows = Array.from(document.querySelectorAll('div.urr-errata-index tbody tr'))
    .filter(seen).map(tr => tr.querySelector('a[href^="#erratum-"]').getAttribute('href')
    .slice(9));
  const status = document.querySelector('.urr-errata-filter-status');
  return {entries, rows, status: status ? status.textContent : null,
          search: location.search, wide: document.documentElement.scrollWidth > innerWidth,
          hosts: performance.getEntriesByType('resource').map(e => new URL(e.name).hostname)
            .concat([location.hostname])};
})()"""


def _set_filter(b, severities=None, section=None):
    """Tick the given severities only (None: all) and choose a section (None: all), as a
    reader would (the inputs' change events)."""
    b.js("""((sev, sec) => {
      const f = document.querySelector('.urr-errata-filter form');
      for (const box of f.querySelectorAll('input[name=severity]')) {
        box.checked = sev === null || sev.includes(box.value);
        box.dispatchEvent(new Event('change', {bubbles: true}));
      }
      const select = f.querySelector('select[name=section]');
      select.value = sec || '';
      select.dispatchEvent(new Event('change', {bubbles: true}));
      return true;
    })(""" + json.dumps(severities) + ", " + json.dumps(section) + ")")


@pytest.mark.parametrize("width", WIDTHS)
def test_filter_by_severity_and_section_works_offline(server, devtools, width):
    from urr2rru.errata.render import section_anchor
    by_severity, by_section = _entries_by("severity"), _entries_by("section")
    every = set().union(*by_severity.values())
    _open(devtools, f"{server}/{PAGE}", width)
    assert devtools.js("!!document.querySelector('.urr-errata-filter form')"), "no filter"
    r = devtools.js(_SHOWN_JS)
    assert set(r["hosts"]) == {"127.0.0.1"}, set(r["hosts"])  # nothing from elsewhere
    assert set(r["entries"]) == every
    assert set(r["rows"]) == every
    # one severity, then two
    _set_filter(devtools, ["conclusion"])
    r = devtools.js(_SHOWN_JS)
    assert set(r["entries"]) == by_severity["conclusion"], r["entries"]
    assert set(r["rows"]) == by_severity["conclusion"]
    assert f"{len(by_severity['conclusion'])} of {len(every)}" in r["status"]
    assert not r["wide"], f"the filtered page is wider than the window at {width} px"
    _set_filter(devtools, ["typo", "ambiguity"])
    r = devtools.js(_SHOWN_JS)
    assert set(r["entries"]) == by_severity["typo"] | by_severity["ambiguity"]
    # a section, with every severity, then with one
    _set_filter(devtools, None, section_anchor("§5"))
    r = devtools.js(_SHOWN_JS)
    assert set(r["entries"]) == by_section["§5"], r["entries"]
    assert set(r["rows"]) == by_section["§5"]
    _set_filter(devtools, ["formula"], section_anchor("§5"))
    r = devtools.js(_SHOWN_JS)
    assert set(r["entries"]) == by_section["§5"] & by_severity["formula"]
    # the choice is in the address: the same view after a reload
    url = devtools.js("location.href")
    assert "severity=formula" in url, url
    assert "section=5" in url, url
    _open(devtools, url, width)
    r = devtools.js(_SHOWN_JS)
    assert set(r["entries"]) == by_section["§5"] & by_severity["formula"]
    # a link to a hidden entry shows everything again
    hidden = sorted(every - set(r["entries"]))[0]
    devtools.js(f"location.hash = 'erratum-{hidden}'")
    devtools.wait(f"document.getElementById('erratum-{hidden}').getClientRects().length > 0", 10)
    r = devtools.js(_SHOWN_JS)
    assert set(r["entries"]) == every
    # show all
    _set_filter(devtools, ["result"])
    devtools.js("document.querySelector('.urr-errata-filter button').click()")
    assert set(devtools.js(_SHOWN_JS)["entries"]) == every


_PRINTED_JS = """Object.fromEntries(['.urr-errata-filter', 'nav.urr-errata-toc',
  '.urr-severity-legend', 'div.urr-errata-index'].map(s =>
  [s, !!document.querySelector(s) && document.querySelector(s).getClientRects().length > 0]))"""
book.register("errata_printed", _on_the_errata_page(_PRINTED_JS), widths=WIDTHS[:1],
              phase="print")


def test_filter_and_contents_are_not_printed(server, devtools):
    shown = _state(devtools, server, WIDTHS[0])["errata_printed"]
    assert shown == {".urr-errata-filter": False, "nav.urr-errata-toc": False,
                     ".urr-severity-legend": True, "div.urr-errata-index": True}, shown


# ---------------------------------------------------------------- the notation
# The rule of every page (test_book_reader_browser's ``subscripts`` probe, on the shared
# navigation: any script's letters, so θ_Timax too), here with the errata page's own count
# of typeset formulas.


def test_evidence_in_the_books_notation(server, devtools):
    r = _state(devtools, server, WIDTHS[0])["subscripts"]
    assert not r["found"], f"{len(r['found'])} ASCII subscripts: {r['found'][:12]}"
    assert not r["errors"], f"MathJax errors: {r['errors']}"
    assert r["math"] > 200, r["math"]


# ---------------------------------------------------------------- the index on a phone
_INDEX_JS = r"""(() => {
  const table = document.querySelector('div.urr-errata-index table');
  const rows = Array.from(table.querySelectorAll('tbody tr'));
  const box = document.querySelector('article').getBoundingClientRect().width;
  const narrow = Array.from(table.querySelectorAll('tbody td'))
    .filter(td => td.getClientRects().length && getComputedStyle(td).display === 'table-cell'
                  && td.getBoundingClientRect().width < 40 && td.textContent.trim().length > 3)
    .length;
  return {display: rows.map(r => getComputedStyle(r).display),
          widths: rows.map(r => r.getBoundingClientRect().width / box),
          head: getComputedStyle(table.querySelector('thead')).display, narrow,
          height: document.documentElement.scrollHeight};
})()"""


book.register("errata_index", _on_the_errata_page(_INDEX_JS))


def test_errata_index_is_cards_on_a_phone_and_the_page_stays_short(server, devtools, capsys):
    got = {}
    for width in WIDTHS:
        got[width] = _state(devtools, server, width)["errata_index"]
    wide, phone = got[1400], got[420]
    with capsys.disabled():
        print(f"\nerrata page height: {wide['height']} px at 1400, {phone['height']} px at 420")
    assert set(wide["display"]) == {"table-row"}, set(wide["display"])
    assert set(phone["display"]) == {"block"}, set(phone["display"])
    assert phone["head"] == "none"
    assert min(phone["widths"]) > 0.9, min(phone["widths"])  # a card spans the column
    assert phone["narrow"] == 0
    assert phone["height"] <= 3 * wide["height"], (phone["height"], wide["height"])


# ---------------------------------------------------------------- static figures
_FIGURES_JS = r"""(async () => {
  const out = {figures: 0, unlinked: [], wrong: []};
  for (const img of document.querySelectorAll('article img')) {
    if (img.closest('.urr-interactive, .plotly, mjx-container')) continue;
    const src = img.currentSrc || img.src;
    if (!/\.png(\?|$)/i.test(src) || img.getClientRects().length === 0) continue;
    out.figures += 1;
    const a = img.closest('a');
    if (!a) { out.unlinked.push(src.split('/').pop()); continue; }
    if (a.href !== src) { out.wrong.push([src.split('/').pop(), a.href]); continue; }
    const reply = await fetch(a.href, {method: 'HEAD', headers: {'X-Urr-Probe': '1'}});
    if (!reply.ok || !/image\/png/.test(reply.headers.get('content-type') || ''))
      out.wrong.push([src.split('/').pop(), reply.status]);
  }
  return out;
})()"""


book.register("figures", _FIGURES_JS, widths=WIDTHS[1:])


def test_every_static_figure_opens_full_size_on_a_tap(server, devtools):
    figures, unlinked, wrong = 0, {}, {}
    for page in book._content_pages():
        r = book.page_state(devtools, server, page, WIDTHS[1])["figures"]
        figures += r["figures"]
        if r["unlinked"]:
            unlinked[page] = r["unlinked"][:4]
        if r["wrong"]:
            wrong[page] = r["wrong"][:4]
    assert figures >= sum(book.FIGURE_PAGES.values()), figures
    assert not unlinked, f"figures that do not open full size: {unlinked}"
    assert not wrong, f"figures linked to something else than their PNG: {wrong}"
    # a tap on a figure opens its PNG
    page = "notebooks/workspace.html"
    _open(devtools, f"{server}/{page}", WIDTHS[1])
    src = devtools.js("""(() => { const img = Array.from(document.querySelectorAll(
        'article figure img, article div.cell_output img')).find(i => /\\.png/.test(i.src));
        img.scrollIntoView({block: 'center'}); return img.src; })()""")
    box = devtools.js("""(() => { const r = Array.from(document.querySelectorAll(
        'article figure img, article div.cell_output img')).find(i => /\\.png/.test(i.src))
        .getBoundingClientRect(); return [r.left + r.width / 2, r.top + r.height / 2]; })()""")
    for kind in ("mousePressed", "mouseReleased"):
        devtools.page("Input.dispatchMouseEvent", type=kind, x=box[0], y=box[1],
                      button="left", clickCount=1)
    devtools.wait(f"location.href === {json.dumps(src)}", 30)
