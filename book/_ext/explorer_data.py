"""The explorer page's data (:func:`urr2rru.figures.explorer.page_data`), embedded in it.

book/explorer.md holds an empty ``<script type="application/json" id="urr-explorer-data">``
in its raw HTML; in the HTML build this extension fills it with the presets the package
computes (Table 1's poses, Table 2 as printed, §5's singular poses), so that no number of
them is typed in the page's JavaScript (book/explorer/explorer.mjs reads the element).
A build whose explorer page lacks the element is a warning (-W: a failure).

Loaded through ``sphinx: local_extensions`` in book/_config.yml.
"""

from __future__ import annotations

import json

from docutils import nodes
from sphinx.util import logging

from urr2rru.figures.explorer import page_data

logger = logging.getLogger(__name__)

DOCNAME = "book/explorer"
PLACEHOLDER = '<script type="application/json" id="urr-explorer-data"></script>'


def embed(app, doctree, docname):
    if app.builder.format != "html" or docname != DOCNAME:
        return
    text = json.dumps(page_data(), ensure_ascii=False, allow_nan=False).replace("</", "<\\/")
    filled = PLACEHOLDER.replace("></script>", f">{text}</script>")
    for node in doctree.findall(nodes.raw):
        if PLACEHOLDER in node.astext():
            node.replace_self(nodes.raw("", node.astext().replace(PLACEHOLDER, filled),
                                        format="html"))
            return
    logger.warning(f"{DOCNAME}: no {PLACEHOLDER} to hold the explorer's data",
                   location=docname)


def setup(app):
    app.connect("doctree-resolved", embed)
    return {"parallel_read_safe": True, "parallel_write_safe": True, "env_version": 1}
