"""The PDF book as a printed replication (issue 32): measured on the page.

Runs against book/_build/latex/urr2rru.pdf (`make pdf`), skipped when it is missing unless
URR2RRU_REQUIRE_PDF=1. Every word's box comes from poppler's ``pdftotext -bbox`` (PDF
points, origin at the top left of the page), independent of the LaTeX route that made the
PDF; the text block is LaTeX's own, which the preamble (book/latex/urr2rru-book.sty) writes
to the log as ``urr2rru-layout: ...`` (TeX points, converted here). What is measured:

- no word outside the text block (left and right edges; the running heads and page
  numbers above and below it count as inside);
- no word under 6 pt (a word's box is its font's height at its size: about 1.17 x the size
  for DejaVu Serif, 1.0 x for DejaVu Math; 5.9 pt allowed for a 6-pt subscript; a table
  turned a quarter is measured across its lines);
- running heads and footers on one line each, and the page number apart from them
  (pdftotext joins glyphs closer than a space into one word: "20Chapter");
- no ``??``; no "continued from previous page" after a number that is not a table's; no
  Sphinx-style numbers ("Table 2.5", "Fig. 5.1"), no section numbered twice ("2.1 3.1 The
  loop equations");
- the dotted symbols θ̇ and β̇ as often as the HTML's prose has them;
- the HTML book's address (``urr2rru_book_url`` in book/_config.yml) on the title page and
  with every interactive figure, no bare "in the HTML book" line, no screen-only sentence;
- each erratum printed in full once, its test named with the repository's address and its
  source not printed.
"""

from __future__ import annotations

import html
import os
import re
import shutil
import subprocess
import unicodedata
from collections import Counter
from collections import defaultdict
from pathlib import Path

import pytest
import yaml

from urr2rru.errata import registry
from urr2rru.figures import numbering

ROOT = Path(__file__).resolve().parents[1]
PDF = ROOT / "book" / "_build" / "latex" / "urr2rru.pdf"
LOG = PDF.with_suffix(".log")
HTML = ROOT / "book" / "_build" / "html"
REQUIRED = os.environ.get("URR2RRU_REQUIRE_PDF") == "1"

if not PDF.is_file() and not REQUIRED:
    pytest.skip(f"no PDF ({PDF.relative_to(ROOT)}); run `make pdf`", allow_module_level=True)

PT = 72 / 72.27  # one TeX point in PDF points (big points)
SLACK = 1.0  # PDF points a glyph may overhang the block (italic corrections, rounding)
SMALLEST = 5.9  # PDF points: the lowest word box allowed (6-pt type; a 6-pt subscript's
# box is 5.98 pt in DejaVu Math, a text word's about 7 pt)
DOTTED = {"θ̇": "θ", "β̇": "β"}  # with U+0307 (combining dot above)
SCREEN_ONLY = ("Drag in the view", "scroll to zoom", "the call is this cell's source",
               "in a dropdown", "behind the toggles", "the download button",
               "coloured badge", "Interactive version: in the HTML book.")


def _tool(name):
    path = shutil.which(name)
    if path is None:
        (pytest.fail if REQUIRED else pytest.skip)(f"{name} (poppler-utils) is not installed")
    return path


def _config():
    """The book's addresses as the PDF's extension reads them: ``url`` and
    ``repository-code`` of CITATION.cff, the one place they are set."""
    meta = yaml.safe_load((ROOT / "CITATION.cff").read_text(encoding="utf-8"))
    return {"urr2rru_book_url": meta["url"], "urr2rru_repository_url": meta["repository-code"]}


@pytest.fixture(scope="module")
def layout():
    """The text block in PDF points, from the log: left edge on odd and even pages, width,
    top of the body, bottom of the body, baseline of the footer."""
    assert PDF.is_file(), f"{PDF.relative_to(ROOT)} missing; run `make pdf`"
    log = LOG.read_text(encoding="utf-8", errors="replace")
    m = re.search(r"urr2rru-layout:(.*?bodybottom=[-\d.]+pt)", log, re.DOTALL)
    assert m, "the preamble wrote no urr2rru-layout line to the log"
    values = dict(re.findall(r"(\w+)=([-\d.]+)pt", m[1].replace("\n", "")))
    return {k: float(v) * PT for k, v in values.items()}


@pytest.fixture(scope="module")
def words():
    """Per page (1-based): (width, height, [(xmin, ymin, xmax, ymax, text)])."""
    out = subprocess.run([_tool("pdftotext"), "-bbox", "-enc", "UTF-8", str(PDF), "-"],
                         check=True, capture_output=True, text=True).stdout
    pages = []
    for page in re.finditer(r'<page width="([\d.]+)" height="([\d.]+)">(.*?)</page>', out,
                            re.DOTALL):
        boxes = [(float(a), float(b), float(c), float(d), html.unescape(t))
                 for a, b, c, d, t in re.findall(
                     r'<word xMin="([\d.]+)" yMin="([\d.]+)" xMax="([\d.]+)" '
                     r'yMax="([\d.]+)">(.*?)</word>', page[3])]
        pages.append((float(page[1]), float(page[2]), boxes))
    assert pages
    return pages


@pytest.fixture(scope="module")
def pages():
    out = subprocess.run([_tool("pdftotext"), "-enc", "UTF-8", str(PDF), "-"],
                         check=True, capture_output=True, text=True).stdout
    return out.split("\f")[:-1] if out.endswith("\f") else out.split("\f")


@pytest.fixture(scope="module")
def text(pages):
    return unicodedata.normalize("NFC", re.sub(r"-\n\s*", "-", "\n".join(pages)))


def _edges(layout, number):
    left = layout["oddleft"] if number % 2 else layout["evenleft"]
    return left, left + layout["textwidth"]


def _bands(layout, words):
    """Per page the words above the body (running head) and below it (footer)."""
    for number, (_, _, boxes) in enumerate(words, 1):
        head = [b for b in boxes if b[3] <= layout["bodytop"] - 2]
        foot = [b for b in boxes if b[1] >= layout["bodybottom"] + 2]
        yield number, head, foot


def test_no_word_outside_the_text_block(layout, words):
    out = []
    for number, (_, _, boxes) in enumerate(words, 1):
        left, right = _edges(layout, number)
        out += [f"p. {number}: {t!r} at {x0:.1f}–{x1:.1f} pt (block {left:.1f}–{right:.1f})"
                for x0, _, x1, _, t in boxes if x0 < left - SLACK or x1 > right + SLACK]
    assert not out, f"{len(out)} words outside the text block:\n" + "\n".join(out[:40])


def _size(x0, y0, x1, y1, t):
    """A word's height across its line: its box's height, or its width for a word turned a
    quarter (a table set sideways: a box much taller than wide for its letters)."""
    turned = len(t) >= 4 and (y1 - y0) > 1.5 * (x1 - x0)
    return (x1 - x0) if turned else (y1 - y0)


def _turned_page(boxes):
    """A page set sideways (a wide table turned a quarter): most of its longer words are
    turned. Its words' size across their line is their width, short ones included."""
    long = [b for b in boxes if len(b[4]) >= 4]
    turned = sum(_size(*b) != b[3] - b[1] for b in long)
    return turned > len(long) / 2


def test_no_word_under_6_points_high(layout, words):
    small = []
    for number, (_, _, boxes) in enumerate(words, 1):
        sideways = _turned_page(boxes)
        for b in boxes:
            in_body = layout["bodytop"] - 2 < b[3] and b[1] < layout["bodybottom"] + 2
            across = b[2] - b[0] if sideways and in_body else _size(*b)
            if across < SMALLEST and b[4].strip():
                small.append((number, b[4], across))
    pages = sorted({n for n, _, _ in small})
    assert not small, (f"{len(small)} words under {SMALLEST} pt on pages {pages}:\n"
                       + "\n".join(f"p. {n}: {t!r} {h:.2f} pt" for n, t, h in small[:40]))


def _lines(boxes):
    """Words grouped by baseline (their bottom edge, to 1.5 pt)."""
    lines = defaultdict(list)
    for b in boxes:
        key = next((k for k in lines if abs(k - b[3]) < 1.5), b[3])
        lines[key].append(b)
    return [sorted(v) for _, v in sorted(lines.items())]


def test_running_heads_and_footers_are_one_line_apart_from_the_page_number(layout, words):
    bad = []
    for number, head, foot in _bands(layout, words):
        for where, band in (("head", head), ("footer", foot)):
            lines = _lines(band)
            if len(lines) > 1:
                bad.append(f"p. {number}: {where} on {len(lines)} lines: "
                           + " / ".join(" ".join(w[4] for w in line) for line in lines))
            for line in lines:
                for w in (line[0], line[-1]):  # the page number sits at an end of the line
                    if re.fullmatch(r"\d+[A-Z][a-z].*|.*[a-z]\d+", w[4]):
                        bad.append(f"p. {number}: page number touches the {where}: {w[4]!r}")
                for a, b in zip(line, line[1:]):
                    if b[0] - a[2] < 2 and (a[4].isdigit() or b[4].isdigit()):
                        bad.append(f"p. {number}: page number {b[0] - a[2]:.1f} pt from "
                                   f"{a[4]!r}/{b[4]!r} in the {where}")
    assert not bad, f"{len(bad)} problems:\n" + "\n".join(bad[:40])


def _contents_start(pages):
    found = [i for i, p in enumerate(pages[:12]) if re.search(r"^\s*contents\s*$", p, re.M | re.I)]
    assert found, "no Contents page in the first 12 pages"
    return found[0]


def test_contents_entries_keep_apart_from_their_page_numbers(pages):
    """The contents pages: no entry run into its page number ("Figs. 7–951",
    "10Provenance")."""
    first = _contents_start(pages)
    toc = "\n".join(pages[first:first + 4])
    bad = re.findall(r"^\s*\d+[A-Z][a-z].*$", toc, re.M)
    assert not bad, f"contents lines run into their numbers: {bad}"


def test_the_contents_list_every_chapter(pages):
    toc_yml = yaml.safe_load((ROOT / "book" / "_toc.yml").read_text(encoding="utf-8"))
    first = _contents_start(pages)
    toc = re.sub(r"\s+", " ", " ".join(pages[first:first + 4]))
    missing = []
    for entry in [{"file": toc_yml["root"]}, *toc_yml["chapters"]]:
        markdown = entry["file"].startswith("book/")
        path = ROOT / (entry["file"] + (".md" if markdown else ".py"))  # jupytext: "# # "
        heading = re.compile(r"^# (\S.*)$" if markdown else r"^# # (\S.*)$")
        title = next(m[1].strip() for line in path.read_text(encoding="utf-8").splitlines()
                     if (m := heading.match(line)))
        if re.sub(r"\s+", " ", title)[:30] not in toc:
            missing.append(title)
    assert not missing, f"chapters not in the contents: {missing}"


def test_no_undefined_reference(pages):
    bad = [n for n, page in enumerate(pages, 1) if "??" in page]
    assert not bad, f"'??' on PDF pages {bad}"


def test_no_phantom_table_or_figure_number(text):
    """The book's numbers are the paper's (Table 1, Fig. 5) or its own S-series
    (urr2rru.figures.numbering); Sphinx's chapter.number ones ("Table 2.5", "Fig. 5.1")
    are phantoms, and a continued table names no number it does not have."""
    phantoms = re.findall(r"(?:Table|Fig\.)\s*\d+\.\d+", text)
    assert not phantoms, f"Sphinx-style numbers: {sorted(set(phantoms))}"
    allowed = {f"Table {t.paper}" for t in numbering.TABLES}
    bad = []
    for m in re.finditer(r"^(.*?)[ \t]*[–-]?[ \t]*continued from previous page", text, re.M):
        prefix = m[1].strip(" –-(")
        if prefix and prefix not in allowed:
            bad.append(m[0].strip())
    assert not bad, f"continuation headers with a phantom number: {sorted(set(bad))}"


def test_no_section_numbered_twice(pages):
    double = re.compile(r"^[ \t]*\d+(?:\.\d+)+[ \t]+\(?\d+(?:\.\d+)*\)?[ \t]+(?:\(\d+\)[ \t]+)?"
                        r"[A-Z][a-z]+", re.M)
    bad = [(n, m[0].strip()) for n, p in enumerate(pages, 1) for m in double.finditer(p)]
    assert not bad, f"headings with two numbers: {bad[:20]}"


def _html_prose_counts():
    counts = Counter()
    for page in [*HTML.glob("book/*.html"), *HTML.glob("notebooks/*.html")]:
        body = page.read_text(encoding="utf-8")
        body = re.sub(r"<(script|style)\b.*?</\1>", " ", body, flags=re.DOTALL)
        body = re.sub(r'<span class="math.*?</span>', " ", body, flags=re.DOTALL)
        prose = unicodedata.normalize("NFC", html.unescape(re.sub(r"<[^>]+>", " ", body)))
        for symbol in DOTTED:
            counts[symbol] += prose.count(symbol)
    return counts


def test_derivative_dots_are_kept(text):
    """θ̇ and β̇ (a letter and U+0307) as often as the HTML's prose has them (the HTML's
    math is not counted, the PDF's is: at least as many)."""
    if not HTML.is_dir():
        (pytest.fail if REQUIRED else pytest.skip)("HTML book not built; run `make book`")
    html_counts = _html_prose_counts()
    assert all(html_counts[s] for s in DOTTED), html_counts
    flat = text.replace("\n", "")
    # pdftotext puts a math accent after the letter or up to three marks later (after a
    # comma, a subscript, the next letter: "𝛽,̇", "𝜃_i̇", "𝛽Ẏ")
    letters = {"θ̇": "θ𝜃", "β̇": "β𝛽"}
    pdf_counts = {s: len(re.findall(rf"[{letters[s]}]\S{{0,3}}?\u0307", flat)) for s in DOTTED}
    short = {s: (pdf_counts[s], html_counts[s]) for s in DOTTED if pdf_counts[s] < html_counts[s]}
    assert not short, f"(PDF, HTML) counts of dotted symbols: {short}"


@pytest.fixture(scope="module")
def body_text(layout, words):
    """The words of the text block only (no running heads, footers, page numbers), in
    pdftotext's order, one string without spaces: text broken over a page runs on."""
    return "".join(t for _, _, boxes in words for _, y0, _, y1, t in boxes
                   if y1 > layout["bodytop"] - 2 and y0 < layout["bodybottom"] + 2)


def test_the_html_book_address_is_on_the_title_page_and_with_the_interactive_figures(
        pages, body_text):
    url = _config()["urr2rru_book_url"].rstrip("/")
    assert url.startswith("https://")
    flat = unicodedata.normalize("NFC", body_text)
    assert url in re.sub(r"\s+", "", pages[0]), f"{url} not on the title page"
    for f in numbering.FIGURES:
        if f.interactive:
            label = numbering.interactive_label(f.name, *f.interactive_with)
            where = f"{url}/{f.page}.html#{f.interactive}"
            assert re.sub(r"\s+", "", label) in flat, f"{label} not in the PDF"
            assert where in flat, f"{where} not in the PDF"


def test_no_screen_only_sentence_is_printed(text):
    flat = re.sub(r"\s+", " ", text)
    found = [s for s in SCREEN_ONLY if s.lower() in flat.lower()]
    assert not found, f"screen-only sentences in the PDF: {found}"


def test_every_erratum_is_printed_in_full_once_and_its_test_named_not_shown(text):
    """An entry in full has its "printed:"/"corrected:" fields under its id; each id heads
    one full entry; the errata chapter's test sources (``def test_``) are not printed; the
    tests are named with the repository's address."""
    flat = re.sub(r"\s+", " ", text)
    head = re.compile(r"([A-Za-z0-9]+(?:-[A-Za-z0-9]+)+) \[?"
                      r"(?:typo|formula|result|conclusion|ambiguity)\]? \([^)]*\) —")
    heads = list(head.finditer(flat))
    full = Counter(m[1] for m, after in zip(heads, [*heads[1:], None], strict=True)
                   if "evidence:" in flat[m.end():after.start() if after else None])
    ids = [e.id for e in registry()]
    bad = {i: full[i] for i in ids if full[i] != 1}
    assert not bad, f"errata printed in full other than once: {bad}"
    assert "def test_" not in text, "a test's source is printed"
    repo = _config()["urr2rru_repository_url"].rstrip("/")
    nospace = re.sub(r"\s+", "", text)
    unnamed = [e.id for e in registry() if e.test.split("::")[0] not in nospace]
    assert not unnamed, f"errata whose test file is not named: {unnamed}"
    assert repo in nospace, f"the repository's address {repo} is not in the PDF"


def test_no_python_value_in_prose(text):
    """Computed flags are said in words, not as Python's repr ("(regular: True; …)")."""
    flat = re.sub(r"\s+", " ", text)
    found = re.findall(r".{0,30}\b[a-z_]+: (?:True|False|None)[;,)].{0,10}", flat)
    assert not found, f"Python values in the text: {found}"


CJK = "\u3000-\u303f\u4e00-\u9fff\uff00-\uffef"


def test_no_space_inside_chinese_words(pages):
    """The paper's Chinese quoted without the spaces its line breaks left ("通 过对"): no
    space between two Chinese characters on a line (a line break is not a space)."""
    found = [(n, m[0]) for n, page in enumerate(pages, 1)
             for m in re.finditer(rf".{{0,6}}[{CJK}][ \t]+[{CJK}].{{0,6}}", page)]
    assert not found, f"spaces inside Chinese words: {found}"


def test_the_landing_findings_title_stands_apart(text):
    """The landing page's admonition: its title on a line of its own, not run into its
    first sentence ("What the recomputation changes 11 of the paper's 24 claims …")."""
    m = re.search(r"What the recomputation changes([^\n]*)\n", text)
    assert m, "the landing page's findings are not in the PDF"
    assert not m[1].strip(), f"the title runs on: {m[0]!r}"


def test_the_claims_print_as_a_list_of_paragraphs(text):
    """The claims tables (five columns, three of long text) print as one paragraph per
    claim, each field after its name, not as five narrow columns (the evidence at about
    15 characters a line, the landing page's table five pages long)."""
    from urr2rru.errata import claims
    flat = re.sub(r"\s+", " ", text)
    fields = [len(re.findall(rf"[—;] {name}: ", flat))
              for name in ("the paper claims", "verdict", "evidence", "errata")]
    assert min(fields) >= len(claims()), (fields, len(claims()))


def _hyphenated(boxes, labels):
    """The ``labels`` printed broken with a hyphen: a word ending in "-" and, right under it
    in the same column, the rest of a label ("recom-" over "puted")."""
    out = []
    for x0, y0, _, _, t in boxes:
        if len(t) < 3 or not t.endswith("-"):
            continue
        for a0, b0, _, _, u in boxes:
            if abs(a0 - x0) < 3 and 0 < b0 - y0 < 20 and t[:-1] + u in labels:
                out.append(t + u)
    return out


def test_the_tables_row_labels_are_not_hyphenated(words):
    """Tables 1 and 2 label their rows "printed", "recomputed" and "Δ": the column is kept
    as wide as its longest word, so none is broken with a hyphen ("recom-puted" in Table 2,
    whose rows across the table once squeezed the column)."""
    labels = {"printed", "recomputed"}
    broken = [(number, w) for number, (_, _, boxes) in enumerate(words, 1)
              for w in _hyphenated(boxes, labels)]
    assert not broken, broken
    whole = sum(t == "recomputed" for _, _, boxes in words for *_, t in boxes)
    assert whole >= 8, whole  # Tables 1 and 2, four rows each: the check sees them


def test_the_hyphenation_check_sees_a_broken_label():
    boxes = [(100.0, 200.0, 130.0, 208.0, "recom-"), (100.5, 210.0, 125.0, 218.0, "puted"),
             (300.0, 210.0, 330.0, 218.0, "re-"), (300.0, 220.0, 330.0, 228.0, "sults")]
    assert _hyphenated(boxes, {"printed", "recomputed"}) == ["recom-puted"]
