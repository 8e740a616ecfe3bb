"""Tables of the book as deterministic HTML: one small builder (:func:`html_table`), the
generic display of a frame (:func:`frame_table`: no index, integers as integers, no float
noise, "—" with a footnote where a value is missing) and the cells the paper's tables need
(math, erratum links, numbers with a typographic minus).

The HTML is plain (no random ids, no inline scripts): MathJax typesets the ``\\( \\)``
inside it in the HTML book, and ``book/_ext/latex_html_tables.py`` turns each ``<table>``
(its ``<caption>``, column and row spans, ``<br>``, ``<code>``, ``\\( \\)``) into a LaTeX
table for the PDF. The paper's Tables 1–3 themselves are built next to the analyses they
show (:func:`urr2rru.figures.position.table1`, :func:`~urr2rru.figures.position.table2`,
:func:`urr2rru.figures.transmission.table3`).
"""

from __future__ import annotations

import html
import math as _math
import numbers
import re

import numpy as np

__all__ = ["ERRATA_PAGE", "Cell", "HtmlTable", "Raw", "erratum_link", "frame_table",
           "html_table", "math", "number"]

ERRATA_PAGE = "../notebooks/errata.html"
"""The errata page of the built book, relative to a chapter's page (both in notebooks/)."""

_TAG = re.compile(r"<[^>]+>")

MISSING = "—"
"""What a cell without a value shows (always with a footnote saying why)."""


class Raw(str):
    """Cell content that is already HTML (not escaped); ``Raw + text`` stays Raw."""

    def __add__(self, other):
        return Raw(str.__add__(self, str(other)))


class Cell:
    """A table cell with spans: ``value`` (text, :class:`Raw` or a number), ``rowspan``,
    ``colspan``, ``header`` (a ``<th>``)."""

    def __init__(self, value, rowspan=1, colspan=1, header=False):
        self.value, self.rowspan, self.colspan, self.header = value, rowspan, colspan, header


class HtmlTable:
    """A table as HTML for the notebook (``_repr_html_``) and a plain-text rendering
    (its ``repr``): both deterministic."""

    def __init__(self, html_text, plain):
        self.html, self.plain = html_text, plain

    def _repr_html_(self):
        return self.html

    def __repr__(self):
        return self.plain


def math(tex):
    """Inline math for a cell: ``\\(tex\\)`` (MathJax in the HTML, math in the PDF)."""
    return Raw(r"\(" + tex + r"\)")


def erratum_link(erratum_id):
    """The id of an erratum as a link to its entry on the errata page."""
    from .errata import registry
    from .errata.render import anchor
    entry = next((e for e in registry() if e.id == erratum_id), None)
    if entry is None:
        raise KeyError(f"no erratum {erratum_id!r} in the registry")
    return Raw(f'<a href="{ERRATA_PAGE}#{anchor(entry)}"><code>{html.escape(entry.id)}</code></a>')


def number(value, digits=2, sign=False):
    """A number for a cell: integers as integers, floats with ``digits`` decimals, a
    typographic minus, no −0; ``sign`` puts + on positive values (differences); None or
    NaN is :data:`MISSING`."""
    if value is None:
        return MISSING
    if isinstance(value, (bool, np.bool_)):
        return "yes" if value else "no"
    if isinstance(value, numbers.Integral):
        text = f"{int(value):+d}" if sign else f"{int(value):d}"
    else:
        value = float(value)
        if _math.isnan(value):
            return MISSING
        text = f"{value:+.{digits}f}" if sign else f"{value:.{digits}f}"
        if float(text) == 0:
            text = text.lstrip("+-")
    return text.replace("-", "\u2212")


def _content(value):
    if isinstance(value, Raw):
        return str(value)
    if isinstance(value, (numbers.Number, np.number)) and not isinstance(value, str):
        return html.escape(number(value))
    return html.escape(str(value))


def _plain(value):
    text = str(value.value if isinstance(value, Cell) else value)
    if isinstance(value, Cell) and not isinstance(value.value, (Raw, str)):
        text = number(value.value)
    elif not isinstance(value, (Cell, str)):
        text = number(value)
    return " ".join(html.unescape(_TAG.sub(" ", text)).split())


_NUMERIC = re.compile(r"^[−+±<>≈ ]*[\d.,]+(e[−+]?\d+)?( ?[%°])?$|^—$")

CELL_STYLE = "padding: 0.2em 0.55em; vertical-align: top;"
"""Inline style of every cell (the HTML carries its own look: no stylesheet needed)."""


def _row(cells, header=False):
    out = []
    group = any(isinstance(c, Cell) and c.rowspan > 1 for c in cells)
    for c in cells:
        c = c if isinstance(c, Cell) else Cell(c, header=header)
        tag = "th" if c.header or header else "td"
        spans = (f' rowspan="{c.rowspan}"' if c.rowspan > 1 else "") + \
            (f' colspan="{c.colspan}"' if c.colspan > 1 else "")
        text = _content(c.value)
        align = "right" if _NUMERIC.match(_TAG.sub("", text).split("<br>")[0].strip()) \
            else ("center" if header and c.colspan > 1 else "left")
        style = f"{CELL_STYLE} text-align: {align};"
        if header:
            style += " border-bottom: 1px solid #888;"
        out.append(f'<{tag}{spans} style="{style}">{text}</{tag}>')
    top = ' style="border-top: 1px solid #bbb;"' if group else ""
    return f"<tr{top}>" + "".join(out) + "</tr>"


def html_table(header, rows, caption=None, footnotes=(), css_class="urr2rru-table"):
    """A table as :class:`HtmlTable`.

    ``header``: one list of column headers, or a list of such lists (several header rows,
    with :class:`Cell` spans); ``rows``: lists of cells (text, :class:`Raw`, numbers or
    :class:`Cell`); ``caption``: the ``<caption>`` (text or :class:`Raw`), e.g. "Table 1.
    …"; ``footnotes``: lines below the table (text or :class:`Raw`), e.g. what "—" means.
    The table scrolls sideways inside its own box where the column is narrower than it.
    """
    headers = header if header and isinstance(header[0], (list, tuple)) else [header]
    parts = [f'<div class="{css_class}-scroll" style="overflow-x: auto; max-width: 100%;">',
             f'<table class="{css_class} mathjax_process" '
             'style="border-collapse: collapse; margin: 0.5em 0 1em 0;">']
    if caption is not None:
        parts.append(f'<caption style="caption-side: top; text-align: left; padding: 0.3em 0;">'
                     f"{_content(caption)}</caption>")
    parts.append("<thead>" + "".join(_row(h, header=True) for h in headers) + "</thead>")
    parts.append("<tbody>" + "".join(_row(r) for r in rows) + "</tbody>")
    parts.append("</table>")
    for note in footnotes:
        parts.append(f'<p class="{css_class}-note"><small>{_content(note)}</small></p>')
    parts.append("</div>")
    plain = ([_plain(caption)] if caption is not None else [])
    plain += [" | ".join(_plain(c) for c in h) for h in headers]
    plain += [" | ".join(_plain(c) for c in r) for r in rows]
    plain += [_plain(n) for n in footnotes]
    return HtmlTable("\n".join(parts), "\n".join(plain))


def _formatter(digits):
    def fmt(v):
        if isinstance(v, str):
            return v
        if isinstance(v, (bool, np.bool_)):
            return "yes" if v else "no"
        if isinstance(v, (numbers.Integral, np.integer)):
            return number(int(v))
        if isinstance(v, (numbers.Real, np.floating)):
            v = float(v)
            if _math.isnan(v):
                return None
            if v == int(v) and abs(v) < 1e15 and digits is None:
                return number(int(v))
            if digits is None:  # 4 significant digits, no exponent for ordinary sizes
                if v != 0 and (abs(v) < 1e-3 or abs(v) >= 1e6):
                    return f"{v:.2e}".replace("-", "\u2212")
                return number(v, max(0, 3 - int(np.floor(np.log10(abs(v)))) if v else 0))
            return number(v, digits)
        return v
    return fmt


def frame_table(frame, caption=None, digits=None, missing_note=None, footnotes=(),
                index=False, labels=None):
    """A pandas DataFrame as an :class:`HtmlTable`: no index (unless ``index``, then its
    values form the first column), column groups (a MultiIndex) as spanning headers,
    integers (and integral floats) as integers, other floats with ``digits`` decimals (a
    dict per column, or one number; default 4 significant digits), booleans as yes/no,
    :class:`Raw` kept as HTML; ``labels`` maps a column to the header shown (e.g. math).
    Missing values (None, NaN) show "—", explained by ``missing_note`` (a footnote;
    required when a value is missing)."""
    if index:
        names = [n if n is not None else "" for n in frame.index.names]
        frame = frame.rename_axis(names).reset_index()
    columns = list(frame.columns)
    per_column = digits if isinstance(digits, dict) else {}
    rows, missing = [], False
    for values in frame.itertuples(index=False, name=None):
        row = []
        for col, v in zip(columns, values):
            d = per_column.get(col, None if isinstance(digits, dict) else digits)
            shown = _formatter(d)(v)
            if shown is None:
                missing = True
                shown = MISSING
            row.append(shown)
        rows.append(row)
    if missing and missing_note is None:
        raise ValueError("a value is missing: say why with missing_note")
    if any(isinstance(c, tuple) for c in columns):
        top, bottom = [], []
        for c in columns:
            c = c if isinstance(c, tuple) else (c, "")
            if top and top[-1].value == c[0] and c[0] != "":
                top[-1].colspan += 1
            else:
                top.append(Cell(c[0], header=True))
            bottom.append(c[1])
        header = [top, bottom]
    else:
        header = [(labels or {}).get(c, str(c)) for c in columns]
    notes = list(footnotes) + ([f"{MISSING}: {missing_note}"] if missing else [])
    return html_table(header, rows, caption=caption, footnotes=notes)
