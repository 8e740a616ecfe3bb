"""Tables in the PDF book (LaTeX builder only; the HTML build is not touched).

1. HTML tables become real tables. A pandas DataFrame or Styler (any output that
   offers only HTML and plain text) reaches the LaTeX builder as ``text/html``,
   which LaTeX cannot use, and ``text/plain``, which myst-nb then picks: a
   fixed-width dump cut at the page edge, for a Styler only
   ``<pandas.io.formats.style.Styler at 0x...>``. Raw HTML tables in Markdown are
   dropped altogether. Each such ``<table>`` is parsed (``html.parser``) into a
   docutils table; its ``<caption>`` becomes a bold line above it (an HTML caption
   names the paper's table number itself, so Sphinx's "Table N.M" is not added).
   Cell text stays text, ``\\(...\\)`` becomes inline math, ``<code>``, ``<sup>``,
   ``<sub>``, ``<b>``, ``<i>`` are kept, hidden cells (``display:none``) and
   ``<style>``/``<script>`` left out, column and row spans kept.
2. Converted tables with long text, wide tables (7 columns or more) and long
   ones (more than 30 rows: Sphinx's longtable, one line per cell by default,
   run off the page) get a column spec from their content: ``r`` for numbers,
   ``l`` for short text, a ragged-right paragraph column (``\\X``) for long text
   sharing what is left of the line; the words of long headers over ``l``/``r``
   columns are stacked. A table with paragraph columns becomes a longtable (it
   breaks across pages); a wide table gets the class ``urr2rru-widetable``: a
   smaller font and, unless a longtable, scaled down to the line if still wider
   (book/latex/urr2rru-book.sty).

Loaded through ``sphinx: local_extensions`` in book/_config.yml.
"""

from __future__ import annotations

import re
from html.parser import HTMLParser

from docutils import nodes
from sphinx import addnodes
from sphinx.transforms.post_transforms import SphinxPostTransform

# Renderings that LaTeX picks before text/plain (myst-nb's priority for "latex"):
# where a bundle has one of them, its HTML is not needed.
LATEX_RENDERINGS = ("application/pdf", "image/png", "image/jpeg", "text/latex", "text/markdown")
WIDE_FROM = 7  # columns: smaller font, scaled to the line if needed
LONG_FROM = 31  # rows: Sphinx's longtable
SPLIT_FROM = 12  # columns: the table also comes halved, set where the whole would be too small
LINE = 76  # characters of table text in a line (DejaVu Serif, \small, A4, 1in margins)
LINE_WIDE = 88  # the same in \footnotesize (wide tables)
COLSEP = 2.5  # characters of space between columns
NATURAL = 1.2  # a one-line cell of n characters takes about NATURAL * n average characters
SHORT = 16  # text columns up to this many characters stay one line
NARROWEST = 10  # characters: the narrowest paragraph column
CAP = 80  # characters: longer cells do not claim a larger share of the line
HEAD_LINE = 12  # header lines (of natural-width columns) break at about this length
WORDS = re.compile(r"(?<=-)|\s+")  # line breaks: at spaces and after hyphens
INLINE_MATH = re.compile(r"\\\((.+?)\\\)", re.DOTALL)
NUMBER = re.compile(r"[-+−±<>≈~ ]*[\d.,]+(e[-+−]?\d+)?( ?[%°])?|—|–|nan|NaN|inf|True|False|")
KEEP = 30  # lines: a longtable up to this tall is kept on one page
TALL = 6  # lines: a table (of fewer than WIDE_FROM columns) whose rows are taller on average
# prints as a list of its rows
LONG_SPAN = 60  # characters: a column of cells spanning rows with longer texts leaves the table
SKIPPED = {"style", "script", "template"}
VOID = {"br", "hr", "img", "input", "meta", "link", "col", "wbr", "source"}
INLINE_TAGS = {"code": "code", "tt": "code", "kbd": "code", "samp": "code", "sup": "sup",
               "sub": "sub", "b": "strong", "strong": "strong", "i": "emphasis", "em": "emphasis"}


# --- 1. HTML -> docutils ------------------------------------------------------------

class _Cell:
    def __init__(self, header, colspan, rowspan):
        self.header, self.colspan, self.rowspan = header, colspan, rowspan
        self.parts = []  # (kind, text), kind: text or a value of INLINE_TAGS


class _Table:
    def __init__(self):
        self.caption = []
        self.head, self.body = [], []  # rows: lists of _Cell


class _TableParser(HTMLParser):
    """Every top-level <table> of an HTML fragment (a nested table is read as text)."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.tables = []
        self._table = self._row = self._cell = None
        self._in_head = self._in_caption = False
        self._skip = 0  # depth inside <style>/<script>/a hidden element
        self._inline = []  # open inline tags
        self._depth = 0  # <table> nesting

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        hidden = "display:none" in (attrs.get("style") or "").replace(" ", "")
        if self._skip or tag in SKIPPED or (hidden and tag not in VOID):
            if tag not in VOID:
                self._skip += 1
            return
        if tag == "table":
            self._depth += 1
            if self._depth == 1:
                self._table = _Table()
        elif self._table is None or self._depth > 1:
            if tag == "br":
                self._text(" ")
        elif tag == "thead":
            self._in_head = True
        elif tag in ("tbody", "tfoot"):
            self._in_head = False
        elif tag == "caption":
            self._in_caption = True
        elif tag == "tr":
            self._row = []
            (self._table.head if self._in_head else self._table.body).append(self._row)
        elif tag in ("td", "th") and self._row is not None:
            self._cell = _Cell(tag == "th", _span(attrs.get("colspan")),
                               _span(attrs.get("rowspan")))
            self._row.append(self._cell)
        elif tag == "br":
            self._text(" ")
        elif tag in INLINE_TAGS:
            self._inline.append(INLINE_TAGS[tag])

    def handle_endtag(self, tag):
        if self._skip:
            if tag not in VOID:
                self._skip -= 1
            return
        if tag == "table":
            if self._depth == 1 and self._table is not None:
                self.tables.append(self._table)
                self._table = self._row = self._cell = None
            self._depth = max(self._depth - 1, 0)
        elif self._table is None or self._depth > 1:
            return
        elif tag == "thead":
            self._in_head = False
        elif tag == "caption":
            self._in_caption = False
        elif tag == "tr":
            self._row = self._cell = None
        elif tag in ("td", "th"):
            self._cell = None
        elif tag in INLINE_TAGS and self._inline:
            self._inline.pop()

    def handle_data(self, data):
        if not self._skip:
            self._text(data)

    def _text(self, data):
        if self._table is None:
            return
        kind = self._inline[-1] if self._inline else "text"
        if self._in_caption:
            self._table.caption.append((kind, data))
        elif self._cell is not None:
            self._cell.parts.append((kind, data))


def _span(value):
    try:
        return max(int(value), 1)
    except (TypeError, ValueError):
        return 1


def _inline_nodes(parts):
    """docutils inline nodes of a cell's or a caption's parts, whitespace collapsed."""
    out = []
    for kind, text in parts:
        text = re.sub(r"\s+", " ", text)
        if kind == "code":
            out.append(nodes.literal(text, text))
            continue
        pieces, pos = [], 0
        for m in INLINE_MATH.finditer(text):  # MathJax's inline delimiters
            pieces += [nodes.Text(text[pos:m.start()]), nodes.math(m[1], m[1])]
            pos = m.end()
        pieces.append(nodes.Text(text[pos:]))
        pieces = [p for p in pieces if p.astext()]
        wrap = {"sup": nodes.superscript, "sub": nodes.subscript,
                "strong": nodes.strong, "emphasis": nodes.emphasis}.get(kind)
        out += [wrap("", "", *pieces)] if wrap and pieces else pieces
    while out and isinstance(out[0], nodes.Text) and not out[0].strip():
        out.pop(0)
    while out and isinstance(out[-1], nodes.Text) and not out[-1].strip():
        out.pop()
    if out and isinstance(out[0], nodes.Text):
        out[0] = nodes.Text(out[0].lstrip())
    if out and isinstance(out[-1], nodes.Text):
        out[-1] = nodes.Text(out[-1].rstrip())
    return out


def _occupied(rows):
    """Per row, the columns that its cells and the rowspans from above occupy."""
    carry, out = {}, []  # carry: column -> rows still covered from above
    for row in rows:
        nxt = {c: n - 1 for c, n in carry.items() if n > 1}
        col = 0
        for cell in row:
            while col in carry:
                col += 1
            if cell.rowspan > 1:
                for c in range(col, col + cell.colspan):
                    nxt[c] = cell.rowspan - 1
            col += cell.colspan
        out.append(sum(c.colspan for c in row) + len(carry))
        carry = nxt
    return out


def _positions(rows):
    """Per row, (column, cell) of its cells, the columns of rowspans from above skipped."""
    carry, out = {}, []
    for row in rows:
        nxt = {c: n - 1 for c, n in carry.items() if n > 1}
        col, placed = 0, []
        for cell in row:
            while col in carry:
                col += 1
            placed.append((col, cell))
            if cell.rowspan > 1:
                for c in range(col, col + cell.colspan):
                    nxt[c] = cell.rowspan - 1
            col += cell.colspan
        out.append(placed)
        carry = nxt
    return out


def _text_of(cell):
    return re.sub(r"\s+", " ", "".join(t for _, t in cell.parts)).strip()


def _long_spans_out(head, body):
    """A column whose every body cell spans rows and holds a long text (a verdict beside
    the printed, recomputed and difference rows of a value) leaves the table: each of its
    cells becomes a row across the table under the rows it spanned, headed by the column's
    name. (A cell spanning rows cannot grow them in LaTeX: its text ran over the rows
    below and off the page.)"""
    placed = _positions(body)
    columns = {c for row in placed for c, _ in row}
    for col in sorted(columns, reverse=True):
        cells = [cell for row in placed for c, cell in row if c == col]
        if not (cells and all(x.rowspan > 1 and x.colspan == 1 for x in cells)
                and sum(len(_text_of(x)) for x in cells) / len(cells) > LONG_SPAN):
            continue
        label, ncols = "", max(_occupied(head + body)) - 1
        for row in _positions(head):
            for c, cell in row:
                if c == col and cell.colspan == 1:
                    label = label or _text_of(cell)
                    row_cells = next(r for r in head if cell in r)
                    row_cells.remove(cell)
        rows, after = [], {}
        for i, row in enumerate(body):
            for c, cell in placed[i]:  # the columns before any cell was taken out
                if c == col:
                    row.remove(cell)
                    across = _Cell(False, ncols, 1)
                    across.parts = ([("strong", f"{label}: ")] if label else []) + cell.parts
                    after.setdefault(i + cell.rowspan - 1, []).append([across])
        for i, row in enumerate(body):
            rows.append(row)
            rows += after.get(i, [])
        body[:] = rows
        placed = _positions(body)


def _docutils_table(table):
    head = [r for r in table.head if r]
    body = [r for r in table.body if r]
    if not head and not body:
        return []
    if not head and all(c.header for c in body[0]):  # a first row of <th> is the header
        head, body = body[:1], body[1:]
    _long_spans_out(head, body)
    ncols = max(_occupied(head + body))

    def group(rows, node):
        for row, width in zip(rows, _occupied(rows), strict=True):
            row_node = nodes.row()
            for cell in row:
                entry = nodes.entry()
                if cell.colspan > 1:
                    entry["morecols"] = cell.colspan - 1
                if cell.rowspan > 1:
                    entry["morerows"] = min(cell.rowspan, len(rows)) - 1
                content = _inline_nodes(cell.parts)
                if cell.header and content and isinstance(node, nodes.tbody):
                    content = [nodes.strong("", "", *content)]  # a frame's index
                entry += nodes.paragraph("", "", *content)
                row_node += entry
            for _ in range(ncols - width):  # a short row: empty cells at the end
                row_node += nodes.entry("", nodes.paragraph())
            node += row_node
        return node

    tgroup = nodes.tgroup(cols=ncols)
    tgroup += [nodes.colspec(colwidth=1) for _ in range(ncols)]
    if head:
        tgroup += group(head, nodes.thead())
    tbody = group(body, nodes.tbody())
    if not body:  # docutils wants a body row
        tbody += nodes.row("", *[nodes.entry("", nodes.paragraph()) for _ in range(ncols)])
    tgroup += tbody
    out = []
    caption = _inline_nodes(table.caption)
    if caption:  # kept on the page of the table's first rows
        out.append(nodes.raw("", r"\needspace{8\baselineskip}", format="latex"))
        out.append(nodes.paragraph("", "", nodes.strong("", "", *caption),
                                   classes=["urr2rru-caption"]))
    out.append(nodes.table("", tgroup, classes=["urr2rru-htmltable"]))
    return out


def html_to_nodes(html):
    """The docutils nodes (caption lines and tables) of every table of ``html``."""
    parser = _TableParser()
    parser.feed(html)
    parser.close()
    return [n for table in parser.tables for n in _docutils_table(table)]


# --- 2. column specs of wide and long tables -----------------------------------------

def _text(node):
    """The text a cell shows in LaTeX (raw HTML, e.g. <a href> in Markdown, left out; a
    formula as about the characters it prints, not its TeX source: ``\\theta_{Ti\\max}``
    is five)."""
    shown = [_printed(t.astext()) if isinstance(t.parent, nodes.math) else t.astext()
             for t in node.findall(nodes.Text)
             if not any(isinstance(a, nodes.raw) for a in _ancestors(t, node))]
    return re.sub(r"\s+", " ", "".join(shown)).strip()


def _printed(tex):
    """About the characters a TeX formula prints: a command one, braces and scripts none."""
    return re.sub(r"[{}_^\s]", "", re.sub(r"\\(?:mathrm|operatorname|text)\{([^{}]*)\}", r"\1",
                                          re.sub(r"\\(?!mathrm|operatorname|text)[A-Za-z]+", "x",
                                                 tex)))


def _ancestors(node, stop):
    while node is not None and node is not stop:
        node = node.parent
        yield node


def _grid(table):
    """(header rows, body rows) as lists of (column, entry) of single-column entries."""
    tgroup = next(iter(table.findall(nodes.tgroup)))
    out = []
    for part in (nodes.thead, nodes.tbody):
        rows = []
        for section in tgroup.children:
            if isinstance(section, part):
                carry = {}  # column -> rows still covered by a cell spanning rows above
                for row in section.children:
                    nxt = {c: n - 1 for c, n in carry.items() if n > 1}
                    col, cells = 0, []
                    for entry in row.children:
                        while col in carry:
                            col += 1
                        span = entry.get("morecols", 0) + 1
                        if span == 1:
                            cells.append((col, entry))
                        for c in range(col, col + span):
                            if entry.get("morerows", 0):
                                nxt[c] = entry["morerows"]
                        col += span
                    rows.append(cells)
                    carry = nxt
        out.append(rows)
    return tgroup["cols"], out[0], out[1]


def column_spec(table, line):
    """Per column a LaTeX column type, from the lengths of the cells' text; the
    natural width (characters) of each column; whether they fit in ``line``."""
    ncols, head, body = _grid(table)
    body_len, body_word, numeric = [0] * ncols, [0] * ncols, [True] * ncols
    body_sum, body_n = [0] * ncols, [0] * ncols
    for cells in body:
        for col, entry in cells:
            text = _text(entry)
            body_len[col] = max(body_len[col], len(text))
            body_sum[col] += len(text)
            body_n[col] += 1
            body_word[col] = max([body_word[col], *map(len, WORDS.split(text))])
            numeric[col] &= bool(NUMBER.fullmatch(text))
    head_word, head_len = [0] * ncols, [0] * ncols  # headers are stacked (_stack_header)
    for cells in head:
        for col, entry in cells:
            text = _text(entry)
            head_len[col] = max(head_len[col], len(text))
            head_word[col] = max([head_word[col], *map(len, text.split())])
    natural = [max(body_len[c], min(head_len[c], max(HEAD_LINE, head_word[c], body_len[c])), 1)
               for c in range(ncols)]
    wrap = [not numeric[c] and body_len[c] > SHORT for c in range(ncols)]
    fixed = sum(NATURAL * natural[c] + COLSEP for c in range(ncols) if not wrap[c])
    wrapped = [c for c in range(ncols) if wrap[c]]
    # what is left of the line: to each paragraph column its longest word (at least
    # NARROWEST characters), the rest shared by the cells' mean length (capped at CAP:
    # a column of long texts in every row, an evidence column, gets more than one with a
    # single long cell). (The width of an \X column includes the space around it.)
    least = [max(NARROWEST, max(body_word[c], head_word[c]) + 2) for c in range(ncols)]
    left = line - fixed - sum(least[c] for c in wrapped)
    extra = [max(min(body_sum[c] / max(body_n[c], 1), CAP) - least[c], 0)
             for c in range(ncols)]
    total = sum(extra[c] for c in wrapped) or 1
    spec = []
    for c in range(ncols):
        if wrap[c]:
            width = least[c] + max(round(max(left, 0) * extra[c] / total), 0)
            spec.append(rf">{{\raggedright\arraybackslash}}\X{{{width}}}{{{line}}}")
        else:
            spec.append("r" if numeric[c] and c > 0 else "l")
    return spec, natural, left >= 0


def _least_widths(table):
    """Per column the width (characters, the space around it included) of its longest
    word: narrower, the word would be hyphenated ("recom-puted")."""
    ncols, head, body = _grid(table)
    longest = [1] * ncols
    for cells in head + body:
        for col, entry in cells:
            longest[col] = max([longest[col], *map(len, WORDS.split(_text(entry)))])
    return [NATURAL * n + COLSEP for n in longest]


def _fill_line(share, least, line):
    """Widths that fill ``line`` in proportion to ``share``, none under its ``least``: a
    column that its share would make narrower than its least gets its least, and the
    others share what is left (when the leasts alone exceed the line, the leasts)."""
    fixed = set()
    while True:
        left = line - sum(least[c] for c in fixed)
        rest = sum(share[c] for c in range(len(share)) if c not in fixed)
        widths = [least[c] if c in fixed else max(left, 0) * share[c] / (rest or 1)
                  for c in range(len(share))]
        under = {c for c in range(len(share)) if c not in fixed and widths[c] < least[c]}
        if not under:
            return widths
        fixed |= under


def _stack_header(entry, width):
    """Header text on lines of about ``width`` characters (a one-column tabular)."""
    para = entry.children[0] if entry.children else None
    if not isinstance(para, nodes.paragraph) or len(_text(entry)) <= width:
        return
    lines, line = [[]], 0
    for child in list(para.children):
        pieces = child.split(" ") if isinstance(child, nodes.Text) else [child]
        for piece in pieces:
            size = len(piece.astext()) if isinstance(piece, nodes.Node) else len(piece)
            if size == 0:
                continue
            if line and line + 1 + size > width:
                lines.append([])
                line = 0
            if line:
                lines[-1].append(nodes.Text(" "))
            lines[-1].append(nodes.Text(piece) if isinstance(piece, str) else piece)
            line += size + (1 if line else 0)
    stacked = [nodes.raw("", r"\begin{tabular}[b]{@{}l@{}}", format="latex")]
    for i, words in enumerate(lines):
        if i:
            stacked.append(nodes.raw("", r"\\", format="latex"))
        stacked += words
    stacked.append(nodes.raw("", r"\end{tabular}", format="latex"))
    para.children = []
    para += stacked


def _spanless(table):
    return not any(e.get("morecols") or e.get("morerows") for e in table.findall(nodes.entry))


def _columns(table, keep):
    """A copy of ``table`` with only the columns ``keep`` (a table without spans)."""
    part = table.deepcopy()
    tgroup = next(iter(part.findall(nodes.tgroup)))
    specs = [c for c in tgroup.children if isinstance(c, nodes.colspec)]
    for i, spec in enumerate(specs):
        if i not in keep:
            tgroup.remove(spec)
    for row in part.findall(nodes.row):
        for i, entry in enumerate(list(row.children)):
            if i not in keep:
                row.remove(entry)
    tgroup["cols"] = len(keep)
    return part


def _halves(table):
    """Two copies of a wide table, each with the first column (the rows' labels) and about
    half of the others' width, for print where the whole would be too small turned."""
    ncols, _, _ = _grid(table)
    _, natural, _ = column_spec(table, LINE_WIDE)
    widths = [NATURAL * n + COLSEP for n in natural[1:]]
    half, run, cut = sum(widths) / 2, 0.0, 1
    for i, w in enumerate(widths, 1):
        if run + w / 2 > half:
            break
        run, cut = run + w, i + 1
    cut = min(max(cut, 2), ncols - 1)
    return [_columns(table, {0, *range(1, cut)}), _columns(table, {0, *range(cut, ncols)})]


def lay_out(table):
    """Column spec, stacked headers and class of a wide, long or converted table; a table
    of SPLIT_FROM columns or more also comes halved, for TeX to set instead if the whole
    would be too small (book/latex/urr2rru-book.sty, urrsplitwhole/urrsplitparts)."""
    if "colwidths-given" in table["classes"] or not any(table.findall(nodes.tgroup)):
        return
    ncols, _, _ = _grid(table)
    halves = _halves(table) if ncols >= SPLIT_FROM and _spanless(table) else None
    _lay_out(table)
    if halves is None or "longtable" in table["classes"]:
        return
    whole = table.parent if "urr2rru-widetable" in table.parent["classes"] else table
    parent, at = whole.parent, whole.parent.index(whole)
    spec = parent[at - 1] if at and isinstance(parent[at - 1], addnodes.tabular_col_spec) \
        else None
    start = parent.index(spec) if spec is not None else at
    parent.insert(start, nodes.raw("", r"\begin{urrsplitwhole}", format="latex"))
    at = parent.index(whole)
    holder = nodes.container("")
    parent.insert(at + 1, [nodes.raw("", r"\end{urrsplitwhole}", format="latex"),
                           nodes.raw("", r"\begin{urrsplitparts}", format="latex"), holder,
                           nodes.raw("", r"\end{urrsplitparts}", format="latex")])
    for half in halves:
        holder += half
        _lay_out(half)


def _row_lines(table, spec):
    """Per body row, the lines of its tallest paragraph cell (1 without one)."""
    _, _, body = _grid(table)
    widths = {c: int(m[1]) for c, sp in enumerate(spec) if (m := re.search(r"\\X\{(\d+)\}", sp))}
    return [max([-(-len(_text(e)) // max(widths[c] - 2, 1)) for c, e in cells if c in widths]
                or [1]) for cells in body]


def _keep_together(table, spec):
    """A short longtable (up to KEEP lines) starts on a new page rather than break after a
    row or two: a \\needspace of its height before it (and before its caption line)."""
    lines = sum(_row_lines(table, spec)) + 3  # the header
    lines += sum(-(-len(_text(e)) // LINE) for e in table.findall(nodes.entry)
                 if e.get("morecols"))  # rows across the table (_long_spans_out)
    if lines > KEEP:
        return
    parent, at = table.parent, table.parent.index(table)
    while at and (isinstance(parent[at - 1], nodes.raw) or "urr2rru-caption" in
                  parent[at - 1].get("classes", [])):
        lines += 2 if isinstance(parent[at - 1], nodes.paragraph) else 0
        at -= 1
    parent.insert(at, nodes.raw("", rf"\needspace{{{lines}\baselineskip}}", format="latex"))


def _lines_per_row(table, spec):
    """The mean number of lines of a body row: its tallest paragraph cell's."""
    rows = _row_lines(table, spec)
    return sum(rows) / max(len(rows), 1)


def _as_list(table):
    """A table of long texts in narrow columns, for print: one paragraph per row, its first
    cell in bold, then each other cell after its column's name ("the paper claims: …;
    verdict: …"), in a bulleted list."""
    _, head, body = _grid(table)
    names = {c: _text(e) for c, e in head[0]}
    out = nodes.bullet_list(classes=["urr2rru-table-as-list"])
    for cells in body:
        para = nodes.paragraph()
        for i, (col, entry) in enumerate(cells):
            content = [n.deepcopy() for p in entry.children for n in p.children]
            if i == 0:
                para += nodes.strong("", "", *content)
                continue
            para += nodes.Text(" — " if i == 1 else "; ")
            if names.get(col):
                para += nodes.emphasis("", f"{names[col]}: ")
            para += content
        out += nodes.list_item("", para)
    return out


def _lay_out(table):
    ncols, head, _ = _grid(table)
    rows = sum(1 for _ in table.findall(nodes.row))
    converted = "urr2rru-htmltable" in table["classes"]
    if ncols < WIDE_FROM and rows < LONG_FROM and not converted:
        return  # a table written in Markdown: tabulary sizes it
    spec, natural, fits = column_spec(table, LINE_WIDE if ncols >= WIDE_FROM else LINE)
    wraps = any(s.startswith(">") for s in spec)
    across = any(e.get("morecols", 0) + 1 == ncols for e in table.findall(nodes.entry))
    if across and ncols < WIDE_FROM:
        # rows across the table (_long_spans_out): the columns fill the line, in shares of
        # their natural widths, so that a row across is as wide as the table (tabulary
        # would size the columns from the rows across too, and squeeze them); a longtable
        share = [NATURAL * n + COLSEP for n in natural]
        widths = [max(round(w), 1) for w in _fill_line(share, _least_widths(table), LINE)]
        align = ["raggedright" if spec[c] in ("l",) or spec[c].startswith(">") else "raggedleft"
                 for c in range(ncols)]
        spec = [rf">{{\{a}\arraybackslash}}\X{{{w}}}{{{sum(widths)}}}"
                for a, w in zip(align, widths, strict=True)]
        table["classes"].append("longtable")
        _keep_together(table, spec)
        table.parent.insert(table.parent.index(table),
                            addnodes.tabular_col_spec(spec="".join(spec)))
        return
    if converted and ncols < WIDE_FROM and rows < LONG_FROM and not wraps:
        return  # short cells only: tabulary sizes it
    if wraps and ncols < WIDE_FROM and len(head) == 1 and _spanless(table) \
            and _lines_per_row(table, spec) > TALL:
        table.replace_self(_as_list(table))
        return
    for cells in head:
        for col, entry in cells:
            if not spec[col].startswith(">"):  # a paragraph column wraps by itself
                _stack_header(entry, max(HEAD_LINE, natural[col]))
    if wraps and (fits or ncols < WIDE_FROM) and sum(_row_lines(table, spec)) + 3 > KEEP:
        # paragraphs make a table tall: a longtable, which breaks across pages
        # (tabulary and tabular run off the bottom of the page); one wider than
        # the line stays a tabular, scaled down to the line. A shorter one stays a
        # tabulary, a box kept on one page (a longtable inside a cell's output broke
        # after its header: a 4-row table split after its first row)
        table["classes"].append("longtable")
    if ncols >= WIDE_FROM:  # smaller font; a tabular is also scaled to the line
        holder = nodes.container("", classes=["urr2rru-widetable"])
        table.replace_self(holder)
        holder += table
    # Sphinx applies a tabular_col_spec to the table that follows it
    table.parent.insert(table.parent.index(table), addnodes.tabular_col_spec(spec="".join(spec)))


def _is_bundle(node):
    return isinstance(node, nodes.container) and node.get("nb_element") == "mime_bundle"


class TablesForLatex(SphinxPostTransform):
    """Runs before myst-nb selects a rendering per builder (SelectMimeType, priority 4)."""

    default_priority = 3
    formats = ("latex",)

    def run(self, **kwargs):
        # 1a. cell outputs with no LaTeX-usable rendering but an HTML table
        for bundle in list(self.document.findall(_is_bundle)):
            kinds = {child.get("mime_type"): child for child in bundle.children}
            if any(k in kinds for k in LATEX_RENDERINGS) or "text/html" not in kinds:
                continue
            html = kinds["text/html"].astext()
            converted = html_to_nodes(html) if "<table" in html else []
            if converted:
                bundle.replace_self(converted)
        # 1b. raw HTML tables anywhere else (Markdown cells and outputs)
        for raw in list(self.document.findall(nodes.raw)):
            if "html" in raw.get("format", "").split() and "<table" in raw.astext():
                if isinstance(raw.parent, nodes.container) and \
                        raw.parent.get("mime_type") == "text/html":
                    continue  # in a bundle that LaTeX renders otherwise
                converted = html_to_nodes(raw.astext())
                if converted:
                    raw.replace_self(converted)
        # 2. every wide or long table, converted or written in Markdown
        for table in list(self.document.findall(nodes.table)):
            lay_out(table)


def setup(app):
    app.add_post_transform(TablesForLatex)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
