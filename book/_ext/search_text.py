"""The search index without raw LaTeX or code source (issue 21, item 6).

Sphinx 7.4 indexes every word of a page's doctree: the TeX source of its formulas
(``frac``, ``mathrm``, ``theta``) and the source of every code cell, hidden or not
(``np``, ``lambdify``, ``noqa``), so a search for such a word finds pages by their code.
This extension gives the index a copy of each page's doctree without

- math (``nodes.math``, ``nodes.math_block``: inline and display formulas, also those of
  the Markdown a cell displays), nor the TeX in raw HTML outputs (``\\(…\\)``, ``\\[…\\]``,
  ``$…$``: the package's tables write math that MathJax typesets in the page);
- the code cells' source (myst-nb's ``container.cell_input``) and any other block of
  Python source (the errata page's test sources); a cell's outputs, shell commands and
  the code spans of the prose (``inverse_kinematics``) stay searchable.

The page itself (the HTML) is built from the unchanged doctree. Sphinx has no hook for the
text it indexes (the ``no-search`` class arrives only in Sphinx 8.2), so the builder's
``index_page`` is wrapped on the builder instance. The snippets under each search result
are not the index's: Sphinx's search page fetches the result's HTML page and cuts 240
characters of its text; ``book/theme/search-snippets.js`` cleans that text in the browser.
"""

from __future__ import annotations

import re

from docutils import nodes

_TEX = re.compile(r"\\\((.*?)\\\)|\\\[(.*?)\\\]|\$\$(.*?)\$\$|(?<![\\$\w])\$(?!\s)([^$\n]+?)\$",
                  re.S)


def strip_tex(text):
    """``text`` without its TeX formulas (``\\(…\\)``, ``\\[…\\]``, ``$$…$$``, ``$…$``)."""
    return _TEX.sub(" ", text)


_PYTHON = {"python", "python3", "ipython", "ipython3", "py"}
"""The languages of code source: a cell's input, or a test's source that a page shows (the
errata page's "source of test_…" blocks); a cell's printed output is not highlighted as
Python, and a shell command (``console``, ``bash``) stays searchable."""


def _unsearchable(node):
    return (isinstance(node, (nodes.math, nodes.math_block))
            or (isinstance(node, nodes.container) and "cell_input" in node.get("classes", []))
            or (isinstance(node, nodes.literal_block) and node.get("language") in _PYTHON))


def searchable(doctree):
    """A copy of ``doctree`` with what the index should not hold taken out."""
    copy = doctree.deepcopy()
    for node in list(copy.findall(_unsearchable)):
        node.parent.remove(node)
    for node in list(copy.findall(nodes.raw)):
        if "html" in node.get("format", "").split():
            text = strip_tex(node.astext())
            node.parent.replace(node, nodes.raw(text, text, format=node["format"]))
    return copy


def _wrap_index_page(app):
    builder = app.builder
    index_page = getattr(builder, "index_page", None)
    if index_page is None or getattr(index_page, "_urr2rru_search_text", False):
        return

    def wrapped(pagename, doctree, title):
        return index_page(pagename, searchable(doctree), title)

    wrapped._urr2rru_search_text = True
    builder.index_page = wrapped


def setup(app):
    app.connect("builder-inited", _wrap_index_page)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
