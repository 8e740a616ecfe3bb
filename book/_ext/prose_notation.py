"""The chapters' symbols in the book's notation: no ASCII subscript in any page's prose.

The chapters' Markdown, the Markdown their cells display and the package's HTML tables
write symbols as plain text with ASCII subscripts ("release one constraint wrench C_j, and
take the twist R_j", ``θ_Timax``, ``J_qᵀ``). On ``doctree-read`` every Text node of the page
is cut by :func:`urr2rru.notation.pieces` (the errata page's notation, one home): a symbol
becomes inline math (``nodes.math``: MathJax in the HTML, ``$…$`` in the PDF), a name of
code (``design_atlas``, ``URR2RRU_SLOW``, the chapter's papermill parameters ``a_deg``)
an inline literal. Left alone: code and its output (literal, literal_block, a code cell's
source), math, titles (the headings, the sidebar and the contents keep their text),
comments, references' targets.

Raw HTML (the package's tables, ``format: html``): the text between tags, outside
``<code>``, ``<pre>``, ``<script>``, ``<style>``, ``<svg>`` and outside TeX already there,
gets the same pieces as ``<span class="math …">\\(…\\)</span>`` (Sphinx's inline math,
which MathJax typesets in any output) and ``<code>…</code>``; the PDF's converter of HTML
tables (latex_html_tables.py) reads both.

Loaded through ``sphinx: local_extensions`` in book/_config.yml.
"""

from __future__ import annotations

import ast
import html
import re

from ancestry import ancestors
from docutils import nodes

from urr2rru.notation import pieces

SKIP = (nodes.literal, nodes.literal_block, nodes.math, nodes.math_block, nodes.raw,
        nodes.title, nodes.comment, nodes.FixedTextElement, nodes.target,
        nodes.substitution_definition, nodes.system_message)
"""Where a Text node stays as it is."""


def _skipped(node):
    for p in ancestors(node):
        if isinstance(p, SKIP):
            return True
        if isinstance(p, nodes.container) and "cell_input" in p.get("classes", []):
            return True
    return False


def parameter_names(doctree):
    """The names a page's papermill ``parameters`` cell assigns (``a_deg``, ``t_tol``):
    code, wherever the prose names them."""
    names = set()
    for cell in doctree.findall(nodes.container):
        if "tag_parameters" not in cell.get("classes", []):
            continue
        for block in cell.findall(nodes.literal_block):
            try:
                tree = ast.parse(block.astext())
            except SyntaxError:
                continue
            for node in ast.walk(tree):
                if isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store):
                    names.add(node.id)
    return {n for n in names if "_" in n.strip("_")}


MINUS = re.compile(r"(?:(?<![\w.\-\u2212])|(?<=\de))-(?=\.?\d)")
"""A hyphen used as a minus sign: before a number (``γ = -15°``, ``[-29, 29]``, ``-.5``) or
in its exponent (``1.8e-01``), not inside a word, a date or a range (``2018-01``)."""


def minus(text):
    """The text with every hyphen-minus of a number as the minus sign U+2212, as the
    package's tables print it (:func:`urr2rru.tables.number`)."""
    return MINUS.sub("\u2212", text)


def _nodes(value, names):
    out = []
    for kind, run in pieces(value, names):
        if kind == "math":
            out.append(nodes.math(run, run))
        elif kind == "code":
            out.append(nodes.literal(run, run))
        else:
            out.append(nodes.Text(minus(run)))
    return out


def typeset_text(doctree, names=()):
    """Replace, in every Text node outside :data:`SKIP`, the symbols with ASCII subscripts
    by ``nodes.math``, the names of code by ``nodes.literal`` and a number's hyphen by the
    minus sign (:func:`minus`); return how many nodes of math or code were made."""
    made = 0
    for text in list(doctree.findall(nodes.Text)):
        value = text.astext()
        if "_" not in value and not MINUS.search(value) or _skipped(text):
            continue
        new = _nodes(value, names)
        if len(new) == 1 and isinstance(new[0], nodes.Text) and new[0].astext() == value:
            continue
        text.parent.replace(text, new)
        made += sum(not isinstance(n, nodes.Text) for n in new)
    return made


MATH_CLASS = "math notranslate nohighlight"
"""The class of Sphinx's inline math, which MathJax processes (``processHtmlClass``) also
inside the outputs myst-nb marks ``mathjax_ignore``."""
_TAG = re.compile(r"(<!--.*?-->|<[^>]*>)", re.S)
_TEX = re.compile(r"(\\\(.*?\\\)|\\\[.*?\\\]|\$\$.*?\$\$|(?<![\\$\w])\$(?!\s)[^$\n]+?\$)", re.S)
_VERBATIM = {"code", "pre", "script", "style", "svg", "math", "textarea", "kbd", "samp", "tt"}


def typeset_html(source, names=()):
    """Raw HTML with the symbols of the text between its tags as ``\\(…\\)``, the names of
    code as ``<code>…</code>`` and a number's hyphen as the minus sign (outside
    :data:`_VERBATIM` elements and TeX)."""
    out, inside = [], []
    for part in _TAG.split(source):
        if _TAG.fullmatch(part):
            m = re.match(r"<(/?)([A-Za-z][\w-]*)", part)
            if m and m.group(2).lower() in _VERBATIM and not part.endswith("/>"):
                if m.group(1):
                    if inside:
                        inside.pop()
                else:
                    inside.append(m.group(2).lower())
            out.append(part)
            continue
        if inside or "_" not in part and not MINUS.search(part):
            out.append(part)
            continue
        for k, run in enumerate(_TEX.split(part)):
            if k % 2:
                out.append(run)
                continue
            if "_" not in run:
                out.append(minus(run))
                continue
            for kind, piece in pieces(html.unescape(run), names):
                if kind == "math":   # Sphinx's own inline math: MathJax typesets it
                    out.append(f'<span class="{MATH_CLASS}">\\('      # in any output
                               f'{html.escape(piece, quote=False)}\\)</span>')
                elif kind == "code":
                    out.append(f"<code>{html.escape(piece, quote=False)}</code>")
                else:
                    out.append(minus(html.escape(piece, quote=False)))
    return "".join(out)


def typeset_raw(doctree, names=()):
    """:func:`typeset_html` on every raw HTML node; return how many changed."""
    changed = 0
    for raw in list(doctree.findall(nodes.raw)):
        if "html" not in raw.get("format", "").split() or \
                "_" not in raw.astext() and not MINUS.search(raw.astext()):
            continue
        source = raw.astext()
        new = typeset_html(source, names)
        if new != source:
            raw.children = []
            raw += nodes.Text(new)
            changed += 1
    return changed


def _on_doctree_read(app, doctree):
    names = parameter_names(doctree)
    made = typeset_text(doctree, names)
    typeset_raw(doctree, names)
    if made:  # the page now has math: MathJax must be loaded on it (Sphinx counted before)
        app.env.get_domain("math").data["has_equations"][app.env.docname] = True


def setup(app):
    app.connect("doctree-read", _on_doctree_read)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
