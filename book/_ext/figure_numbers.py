"""The book's figure numbers: the paper's for the figures it recomputes, "S1", "S2", … for
the book's own (:mod:`urr2rru.figures.numbering`, the one place they are set).

Sphinx numbers the figures of a book 1, 2, 3, … in the order of the table of contents,
which clashes with the paper's numbers the captions cite. After Sphinx has assigned its
numbers (``env-get-updated``), every numbered figure gets :func:`numbering.label` of its
name instead, so its caption reads "Fig. 5 (recomputed)" or "Fig. S1" (and so does a
``{numref}`` to it). A numbered figure whose name is not in ``numbering.FIGURES`` is a
warning (the build runs with -W: it fails). In the HTML, each caption ends in a link to its
row of the "Figures and tables" page (``book/figures``), which links back.

Loaded through ``sphinx: local_extensions`` in book/_config.yml.
"""

from __future__ import annotations

from docutils import nodes
from sphinx.util import logging

from urr2rru.figures import numbering

logger = logging.getLogger(__name__)

INDEX_PAGE = "book/figures"
"""The page that lists every figure and table (``numbering.index_markdown``)."""


def renumber(app, env):
    for docname, kinds in env.toc_fignumbers.items():
        figures = kinds.get("figure", {})
        for name in list(figures):
            try:
                figures[name] = (numbering.label(name),)
            except KeyError:
                logger.warning(f"figure {name!r} of {docname} has no number in "
                               "urr2rru.figures.numbering.FIGURES", location=docname)
    return []


def link_back(app, doctree, docname):
    if app.builder.format != "html" or docname == INDEX_PAGE:
        return
    for figure in doctree.findall(nodes.figure):
        caption = next(iter(figure.findall(nodes.caption)), None)
        ids = [i for i in figure["ids"] if i.startswith("fig-")]
        if caption is None or not ids:
            continue
        uri = app.builder.get_relative_uri(docname, INDEX_PAGE) + f"#list-{ids[0]}"
        caption += nodes.Text(" ")
        caption += nodes.reference("", "(all figures)", refuri=uri,
                                   classes=["urr-figure-list-link"])


def plain_format(app, config):
    """The label carries its own "Fig." or "Figs." (the landing figure is three of the
    paper's): Sphinx's format adds nothing."""
    config.numfig_format = {**(config.numfig_format or {}), "figure": "%s"}


def setup(app):
    app.connect("config-inited", plain_format, priority=900)
    app.connect("env-get-updated", renumber, priority=900)
    app.connect("doctree-resolved", link_back)
    return {"parallel_read_safe": True, "parallel_write_safe": True, "env_version": 1}
