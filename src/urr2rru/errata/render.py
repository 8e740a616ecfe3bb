"""How the registry reads in the book: anchors, the chapter of each entry, Markdown with
math for the errata page and the chapters."""

from __future__ import annotations

import re

import pandas as pd

from . import claims
from . import registry
from . import verdicts

__all__ = ["CHAPTERS", "anchor", "chapter_of", "claims_frame", "index_markdown", "markdown",
           "section_order"]


CHAPTERS = {"front matter": ("Provenance and citation", "provenance"),
            "§1": ("Mobility", "mobility"), "§2": ("Mobility", "mobility"),
            "§3": ("Position analysis", "position"),
            "§4": ("Velocity", "velocity"), "§5": ("Singularity", "singularity"),
            "§6": ("Workspace", "workspace"), "§7": ("Transmission", "transmission"),
            "§8": ("Design space", "design"), "abstract": ("Singularity", "singularity")}
"""The chapter of the book that shows the entries of each section (§1, the description of
the mechanism, with §2's; the front matter's citation with the book's own)."""


def chapter_of(entry):
    """(title, notebook name) of the chapter where an entry arises."""
    for prefix, chapter in CHAPTERS.items():
        if entry.section.startswith(prefix):
            return chapter
    return ("Errata", "errata")


def anchor(entry):
    """HTML id of an entry where a page shows it (``#erratum-<id>``)."""
    return f"erratum-{entry.id}"


def markdown(sections=None, ids=None, links=False, test_source=None):
    """The entries (optionally only those whose ``section`` starts with one of
    ``sections``, or with the given ``ids``) as a Markdown block with math (MyST:
    with ``links``, each entry also holds its test's source in a dropdown).

    Each entry starts with an HTML anchor (:func:`anchor`), so that a page showing
    it can be linked to the entry itself; with ``links``, each entry links to the
    place in the chapter of the built book that shows it (the chapter's own
    display of the entry, next to the computation). Anchors and links are raw
    HTML, not MyST targets and references: an entry may be shown on several
    pages, and a MyST label must be unique in the book. ``test_source`` maps an entry to
    the source of its test (the book reads it from the repository's ``tests/``; the
    package never reads repository files) or None."""
    lines = []
    for e in registry():
        if sections and not any(e.section.startswith(s) for s in sections):
            continue
        if ids and e.id not in ids:
            continue
        lines += [f'<span id="{anchor(e)}"></span>**`{e.id}`** ({e.where}) — {_text(e.title)}',
                  "", *_field("printed", e.printed), *_field("corrected", e.corrected),
                  f"- evidence: {_text(e.evidence)}", f"- severity: {e.severity}",
                  *_readings(e), *_affects(e), f"- test: `{e.test}`"]
        if links:  # the built book's pages sit side by side in notebooks/
            title, name = chapter_of(e)
            lines.append(f'- shown in: <a href="{name}.html#{anchor(e)}">{title}</a>')
            source = None if test_source is None else test_source(e)
            if source is not None:
                test_name = e.test.split("::")[1]
                lines += ["", f":::{{dropdown}} source of {test_name}", "```python", source,
                          "```", ":::"]
        lines.append("")
    return "\n".join(lines)


def _affects(entry):
    """Markdown list lines of an entry's affects: item, wrong or not, why."""
    if not entry.affects:
        return ["- affects: no later equation, table, figure or claim uses it"]
    return ["- affects:"] + [f"  - {a.item} ({'wrong' if a.wrong else 'not wrong'}): "
                             f"{_text(a.how)}" for a in entry.affects]


def _readings(entry):
    """Markdown list lines of an ambiguity's readings and the chapters implementing each."""
    if not entry.readings:
        return []
    out = ["- readings:"]
    for r in entry.readings:
        where = ", ".join(r.chapters) if r.chapters else "no chapter"
        out.append(f"  - {r.label} {_text(r.statement)} (implemented in: {where})")
    return out


def section_order(entries=None):
    """The sections of the entries, in the paper's order (the front matter, §1 … §7, then
    any other)."""
    entries = registry() if entries is None else entries

    def key(section):
        if section == "front matter":
            return (0, 0, 0)
        m = re.match(r"§(\d+)(?:\.(\d+))?", section)
        return (1, int(m[1]), int(m[2] or 0)) if m else (2, 0, 0)
    return sorted({e.section for e in entries}, key=lambda s: (key(s), s))


def index_markdown():
    """A Markdown table of every entry (id linked to its anchor on the same page,
    where, section, full title), in the order of :func:`section_order`. The links
    are raw HTML, like those of :func:`markdown`."""
    entries = registry()
    rank = {s: i for i, s in enumerate(section_order(entries))}
    lines = ["| | erratum | where | section | what |", "|---|---|---|---|---|"]
    for n, e in enumerate(sorted(entries, key=lambda e: rank[e.section]), 1):
        title = _text(e.title).replace("|", "\\|")
        lines.append(f'| {n} | <a href="#{anchor(e)}"><code>{e.id}</code></a> | {e.where} '
                     f'| {e.section} | {title} |')
    return "\n".join(lines)


DISPLAY_MATH_FROM = 60
"""Formulas longer than this (characters of TeX), matrices and fractions are set
as display math on their own line (it scrolls instead of running past the column)."""


def _is_math(text):
    return "\\" in text or "_" in text or "^" in text


def _field(label, text):
    """Markdown list item of a printed or corrected form: inline or display math, or text."""
    if not _is_math(text):
        return [f"- {label}: {_text(text)}"]
    if len(text) <= DISPLAY_MATH_FROM and "bmatrix" not in text and "\\frac" not in text:
        return [f"- {label}: ${text}$"]
    return [f"- {label}:", "", "  $$", f"  {text}", "  $$", ""]


def _text(text):
    """Plain text for Markdown: a screw's '$' must not open math (escaped outside code
    spans; inside `...` it is literal already)."""
    parts = text.split("`")
    return "`".join(p if k % 2 else p.replace("$", r"\$") for k, p in enumerate(parts))


def claims_frame(chapter=None):
    """The claims (those of one ``chapter``, e.g. "notebooks/singularity", or all) as a
    pandas DataFrame for display: where, the claim, the computed verdict, the evidence
    sentence and the errata it rests on."""
    judged = verdicts()
    return pd.DataFrame([{"where": c.where, "the paper claims": c.statement,
                          "verdict": judged[c.id], "evidence": c.summary,
                          "errata": ", ".join(c.errata)} for c in claims()
                         if chapter is None or c.chapter == chapter])
