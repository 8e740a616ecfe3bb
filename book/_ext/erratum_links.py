"""Erratum ids in the book's prose link to their entries.

A chapter names an erratum by its id in a code span ("erratum `a4-definition`"). Every
inline literal whose whole text is the id of an entry of the registry
(:func:`urr2rru.errata.registry`), and that is not already inside a link, becomes a link
to the entry on the errata page (``notebooks/errata.html#erratum-<id>``, the anchor of
:func:`urr2rru.errata.render.anchor`). So does an id written as plain text ("erratum
eq35-singular-loci", in the Markdown a cell displays), matched as a whole hyphenated word,
outside links, code, math and raw HTML; and "eq N" (or "eqs N–M") in another chapter
than the one that derives eq N links to that chapter
(:data:`urr2rru.paper.mechanism.EQUATION_SECTIONS_PRINTED`). HTML builder only; the PDF
keeps the text.

Loaded through ``sphinx: local_extensions`` in book/_config.yml.
"""

from __future__ import annotations

import re

from ancestry import ancestors
from docutils import nodes
from sphinx.transforms.post_transforms import SphinxPostTransform

from urr2rru import errata
from urr2rru.errata import render as errata_render
from urr2rru.paper.mechanism import EQUATION_SECTIONS_PRINTED

ERRATA_PAGE = "notebooks/errata"


class LinkErratumIds(SphinxPostTransform):
    default_priority = 900
    formats = ("html",)

    def run(self, **kwargs):
        anchors = {e.id: errata_render.anchor(e) for e in errata.registry()}
        docname = self.env.docname
        page = ("" if docname == ERRATA_PAGE
                else self.app.builder.get_relative_uri(docname, ERRATA_PAGE))
        for literal in list(self.document.findall(nodes.literal)):
            text = literal.astext().strip()
            if text not in anchors:
                continue
            if any(isinstance(p, nodes.reference) for p in ancestors(literal)):
                continue
            link = nodes.reference("", "", refuri=f"{page}#{anchors[text]}",
                                   classes=["urr-erratum-link"], internal=True)
            literal.replace_self(link)
            link += literal
        if not anchors:
            self.link_equations()
            return
        words = re.compile(r"(?<![\w#/-])(" + "|".join(
            re.escape(i) for i in sorted(anchors, key=len, reverse=True)) + r")(?![\w-])")
        for text in list(self.document.findall(nodes.Text)):
            if not words.search(text.astext()):
                continue
            if any(isinstance(p, _SKIP) for p in ancestors(text)):
                continue
            pieces, at, value = [], 0, text.astext()
            for m in words.finditer(value):
                pieces.append(nodes.Text(value[at:m.start()]))
                link = nodes.reference("", "", refuri=f"{page}#{anchors[m.group(1)]}",
                                       classes=["urr-erratum-link"], internal=True)
                link += nodes.Text(m.group(1))
                pieces.append(link)
                at = m.end()
            pieces.append(nodes.Text(value[at:]))
            text.parent.replace(text, [piece for piece in pieces if piece.astext()])
        self.link_equations()   # after the ids: "eq25-extra-term" is an id, not eq 25


_EQ = re.compile(r"\b(eqs?\.? )(\d{1,2})(?:\s?[–-]\s?\d{1,2})?\b(?![-\w])")


def _chapter(number):
    for first, last, chapter in EQUATION_SECTIONS_PRINTED:
        if first <= number <= last:
            return f"notebooks/{chapter}"
    return None


def _link_equations(transform):
    docname = transform.env.docname
    for text in list(transform.document.findall(nodes.Text)):
        value = text.astext()
        if "eq" not in value or not _EQ.search(value):
            continue
        if any(isinstance(p, _SKIP) for p in ancestors(text)):
            continue
        pieces, at = [], 0
        for m in _EQ.finditer(value):
            target = _chapter(int(m.group(2)))
            if target is None or target == docname:
                continue
            uri = transform.app.builder.get_relative_uri(docname, target)
            pieces.append(nodes.Text(value[at:m.start()]))
            link = nodes.reference("", "", refuri=uri, classes=["urr-equation-link"],
                                   internal=True)
            link += nodes.Text(m.group(0))
            pieces.append(link)
            at = m.end()
        if pieces:
            pieces.append(nodes.Text(value[at:]))
            text.parent.replace(text, [piece for piece in pieces if piece.astext()])


LinkErratumIds.link_equations = _link_equations


_SKIP = (nodes.reference, nodes.literal, nodes.literal_block, nodes.raw, nodes.math,
         nodes.math_block, nodes.title, nodes.FixedTextElement, nodes.target)
"""Where a plain-text id stays text: links, code, math, raw HTML, titles (headings)."""


def setup(app):
    app.add_post_transform(LinkErratumIds)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
