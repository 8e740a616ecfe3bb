"""How the registry reads in the book: anchors, the chapter of each entry, Markdown with
math for the errata page and the chapters."""

from __future__ import annotations

import html
import re

import pandas as pd

from ..notation import IDENTIFIER as _IDENTIFIER
from ..notation import notation
from . import claims
from . import counts
from . import registry
from . import verdicts
from .entry import RANKED
from .entry import SEVERITIES
from .entry import SEVERITY_MEANINGS

__all__ = ["CHAPTERS", "HEADLINE_CLAIMS", "SEVERITY_COLOURS", "VERDICT_COLOURS", "anchor",
           "badge_html", "badge_markdown", "chapter_of", "chapter_of_claim", "claims_frame",
           "claims_html",
           "findings_markdown", "index_markdown", "markdown", "section_anchor",
           "section_markdown", "section_order", "severity_summary_markdown",
           "conclusion_claims", "conclusions_markdown", "filter_html", "severity_legend_markdown",
           "toc_html", "verdict_strip_html"]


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
        lines += [f'<span id="{anchor(e)}"></span>**`{e.id}`** {badge_markdown(e.severity)} '
                  f'({e.where}) — {_text(e.title)}',
                  "", *_field("printed", e.printed), *_field("corrected", e.corrected),
                  f"- evidence: {_text(e.evidence)}",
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
    lines = ["| | erratum | severity | where | section | what |", "|---|---|---|---|---|---|"]
    for n, e in enumerate(sorted(entries, key=lambda e: rank[e.section]), 1):
        title = _text(e.title).replace("|", "\\|")
        lines.append(f'| {n} | <a href="#{anchor(e)}"><code>{e.id}</code></a> '
                     f'| {badge_markdown(e.severity)} | {e.where} '
                     f'| <a href="#{section_anchor(e.section)}">{e.section}</a> | {title} |')
    return "\n".join(lines)


DISPLAY_MATH_FROM = 60
"""Formulas longer than this (characters of TeX), matrices and fractions are set
as display math on their own line (it scrolls instead of running past the column); a
long one is broken at its top-level separators (``,\\;``, ``,\\ ``, ``\\quad``) into the
lines of an ``aligned`` environment, aligned at each line's first relation."""

_SEPARATOR = re.compile(r"[,;]\\[;,: ]\s*|\\q?quad\s*")
_RELATION = re.compile(r"\\ne\b|\\neq\b|\\le\b|\\ge\b|\\iff\b|=|<|>")
_TEXT_GROUP = re.compile(r"\\text\s*\{")


def _is_math(text):
    return "\\" in text or "_" in text or "^" in text


def _top_level(text):
    """Depth of braces before each character of a TeX string (0 = top level)."""
    depth, out = 0, []
    for ch in text:
        if ch == "}":
            depth -= 1
        out.append(depth)
        if ch == "{":
            depth += 1
    return out


def _split_top(text):
    """The pieces of a formula between its top-level separators (see
    :data:`DISPLAY_MATH_FROM`), each with the punctuation of the separator after it
    ("," ";" or ""), stripped."""
    depth, pieces, last = _top_level(text), [], 0
    for m in _SEPARATOR.finditer(text):
        if depth[m.start()] == 0:
            pieces.append((text[last:m.start()].strip(), m.group(0)[0].strip(",;\\") or
                           m.group(0)[0] if m.group(0)[0] in ",;" else ""))
            last = m.end()
    pieces.append((text[last:].strip(), ""))
    return [(p, sep) for p, sep in pieces if p]


def _text_groups(text):
    """Split a formula into ('math', tex) and ('text', words) runs at its top-level
    ``\\text{...}`` groups (the words unescaped: ``\\$`` is a dollar sign)."""
    depth, runs, last, k = _top_level(text), [], 0, 0
    while (m := _TEXT_GROUP.search(text, k)) is not None:
        if depth[m.start()] != 0:
            k = m.end()
            continue
        close, level = m.end(), 1
        while level:
            level += {"{": 1, "}": -1}.get(text[close], 0)
            close += 1
        runs += [("math", text[last:m.start()]), ("text", text[m.end():close - 1])]
        last = k = close
    runs.append(("math", text[last:]))
    words = {r"\$": "$", r"\%": "%", r"\&": "&", r"\_": "_", r"\{": "{", r"\}": "}"}
    out = []
    for kind, run in runs:
        if kind == "text":
            for a, b in words.items():
                run = run.replace(a, b)
        if run.strip() or kind == "text":
            out.append((kind, run))
    return out


_SPACING = r"(?:\\[ ;,:]|\\q?quad|\s)"
_LEADING = re.compile(rf"^(?:{_SPACING}|[,;:)])+")
_TRAILING = re.compile(rf"(?:{_SPACING}|[,;:(])+$")
PROSE_DISPLAY_FROM = 80
"""Math runs of a formula with words longer than this (characters of TeX) are set as
display math between its sentences."""


def _peel(run):
    """(before, core, after) of a math run between two text runs: the spacing and the
    punctuation at its ends (TeX spacing as a space, an opening parenthesis that the next
    text closes, a closing one that the previous text opened) moved out of the math."""
    lead = _LEADING.match(run)
    before = lead.group(0) if lead else ""
    core = run[len(before):]
    trail = _TRAILING.search(core)
    after = trail.group(0) if trail else ""
    core = core[:len(core) - len(after)]
    if core.startswith("(") and core.count("(") > core.count(")"):
        before, core = before + " (", core[1:]
    if core.endswith(")") and core.count(")") > core.count("("):
        core, after = core[:-1], ")" + after

    def words(t):
        t = re.sub(_SPACING, " ", t)
        return re.sub(r" *([,;:)]) *", r"\1 ", re.sub(r"\( +", "(", t))
    return words(before), core.strip(), words(after)


def _prose(text):
    """A formula with words as Markdown prose: its ``\\text{}`` runs as text, which wraps,
    the math between them as inline math (:func:`_peel`), a long one
    (:data:`PROSE_DISPLAY_FROM`) as display math between the sentences."""
    out = ""
    for kind, run in _text_groups(text):
        if kind == "text":
            out += _text(run)
            continue
        before, core, after = _peel(run)
        if not core:
            out += before + after
        elif len(core) > PROSE_DISPLAY_FROM:
            pieces = _split_top(core) if len(core) > SPLIT_FROM else []
            body = _aligned(pieces) if len(pieces) > 1 else [core]
            out = (out + before).rstrip() + "\n\n" + "\n".join(["$$", *body, "$$"]) + "\n\n"
            out += after.lstrip()
        else:
            out += f"{before}${core}${after}"
    out = re.sub(r"(?<=\S) {2,}", " ", out)
    out = re.sub(r"\( +", "(", out)
    return "\n".join(line.strip() for line in out.strip().splitlines())


def _aligned(pieces):
    """Display lines of an ``aligned`` environment from (piece, punctuation) pairs, each
    line aligned at its first top-level relation and ended by its punctuation."""
    lines = []
    for n, (piece, sep) in enumerate(pieces):
        depth = _top_level(piece)
        m = next((m for m in _RELATION.finditer(piece) if depth[m.start()] == 0), None)
        line = piece[:m.start()] + "&" + piece[m.start():] if m else "&" + piece
        lines.append(line + (sep + r"\\" if n < len(pieces) - 1 else ""))
    return [r"\begin{aligned}", *lines, r"\end{aligned}"]


SPLIT_FROM = 90
"""Formulas longer than this (characters of TeX) are broken at their top-level separators."""


def _is_prose(text):
    """Plain text that happens to hold an underscore (``B_i``): words and no TeX command."""
    return "\\" not in text and len(re.findall(r"[A-Za-z]{3,}", text)) >= 3


def _field(label, text):
    """Markdown list item of a printed or corrected form: text, inline math, display math
    (a long formula broken over the lines of an ``aligned`` environment), or for a formula
    with words prose with inline math, so that it wraps."""
    if not _is_math(text) or _is_prose(text):
        return [f"- {label}: {_text(text)}"]
    if _TEXT_GROUP.search(text):
        lines = _prose(text).splitlines()
        if len(lines) == 1:
            return [f"- {label}: {lines[0]}"]
        return [f"- {label}:", "", *[f"  {line}" if line else "" for line in lines], ""]
    if len(text) <= DISPLAY_MATH_FROM and "bmatrix" not in text and "\\frac" not in text:
        return [f"- {label}: ${text}$"]
    pieces = _split_top(text) if len(text) > SPLIT_FROM else []
    body = _aligned(pieces) if len(pieces) > 1 else [text]
    return [f"- {label}:", "", "  $$", *[f"  {line}" for line in body], "  $$", ""]


def _text(text):
    """Plain text for Markdown: a screw's '$' must not open math (escaped outside code
    spans; inside `...` it is literal already); the symbols written with an ASCII
    subscript (``T_ii``, ``θ_Timax``) as inline math in the book's notation
    (:func:`notation`)."""
    parts = text.split("`")
    parts = [p if k % 2 else _IDENTIFIER.sub(r"`\g<0>`", p) for k, p in enumerate(parts)]
    parts = "`".join(parts).split("`")
    return "`".join(p if k % 2 else notation(p) for k, p in enumerate(parts))


def claims_frame(chapter=None):
    """The claims (those of one ``chapter``, e.g. "notebooks/singularity", or all) as a
    pandas DataFrame for display: where, the claim, the computed verdict, the evidence
    sentence and the errata it rests on."""
    judged = verdicts()
    return pd.DataFrame([{"where": c.where, "the paper claims": c.statement,
                          "verdict": judged[c.id], "evidence": c.summary,
                          "errata": ", ".join(c.errata)} for c in claims()
                         if chapter is None or c.chapter == chapter])


SEVERITY_COLOURS = {"typo": "secondary", "formula": "info", "result": "warning",
                    "conclusion": "danger", "ambiguity": "primary"}
"""The sphinx-design colour of each severity's badge (from least to most grave, and the
ambiguities apart)."""

VERDICT_COLOURS = {"holds": "success", "holds with corrections": "warning", "wrong": "danger"}
"""The sphinx-design colour of each verdict's badge."""


def _colour(word):
    return SEVERITY_COLOURS.get(word) or VERDICT_COLOURS[word]


def badge_markdown(word):
    """A severity or verdict as a coloured badge in MyST (sphinx-design's ``bdg-*`` role:
    a coloured label in HTML, the word in the PDF)."""
    return f"{{bdg-{_colour(word)}}}`{word}`"


def badge_html(word):
    """A severity or verdict as a coloured badge in raw HTML (sphinx-design's classes)."""
    c = _colour(word)
    return f'<span class="sd-badge sd-bg-{c} sd-bg-text-{c}">{html.escape(word)}</span>'


def section_anchor(section):
    """HTML id of a section's heading on the errata page (``errata-section-3-2``)."""
    return "errata-section-" + (re.sub(r"[^0-9a-z]+", "-", section.lower()).strip("-")
                                or "other")


def section_markdown(section, test_source=None):
    """A section of the errata page: its heading (with an HTML anchor,
    :func:`section_anchor`) and its entries with links (:func:`markdown`)."""
    return (f'<span id="{section_anchor(section)}"></span>\n\n## {section}\n\n'
            + markdown(sections=[section], links=True, test_source=test_source))


def _section_entries(section, entries):
    """The entries shown under a section heading: those whose section is ``section`` (as
    :func:`markdown` with ``sections=[section]`` selects them: by prefix)."""
    return [e for e in entries if e.section.startswith(section)]


def severity_summary_markdown():
    """A Markdown table: for each section heading of the errata page (linked), the
    number of its entries of each severity, and the totals."""
    entries = registry()
    head = "| section | " + " | ".join(badge_markdown(s) for s in SEVERITIES) + " | all |"
    lines = [head, "|---|" + "---:|" * (len(SEVERITIES) + 1)]
    shown = set()
    for section in section_order(entries):
        mine = [e for e in _section_entries(section, entries) if e.id not in shown]
        shown |= {e.id for e in mine}
        counts = [sum(e.severity == s for e in mine) for s in SEVERITIES]
        lines.append(f'| <a href="#{section_anchor(section)}">{section}</a> | '
                     + " | ".join(str(c) if c else "—" for c in counts) + f" | {len(mine)} |")
    totals = [sum(e.severity == s for e in entries) for s in SEVERITIES]
    lines.append("| **all** | " + " | ".join(f"**{c}**" for c in totals)
                 + f" | **{len(entries)}** |")
    return "\n".join(lines)


def _erratum_links(ids, errata_page):
    """The ids as links to their entries (:func:`anchor`) on ``errata_page``."""
    by_id = {e.id: e for e in registry()}
    return ", ".join(f'<a href="{errata_page}#{anchor(by_id[i])}"><code>{html.escape(i)}'
                     f'</code></a>' for i in ids)


def claims_html(chapter=None, errata_page="../notebooks/errata.html"):
    """The claims (those of one ``chapter``, or all) as an HTML table: where, the claim,
    the verdict as a coloured badge (:func:`badge_html`), the computed evidence and the
    errata it rests on, each linked to its entry on ``errata_page`` (a URL relative to the
    page that shows the table). No index column; the same HTML at every build. Each cell
    carries its column's name (``data-label``) for the narrow layout of the book's CSS."""
    judged = verdicts()
    cols = ("where", "the paper claims", "verdict", "evidence", "errata")
    rows = []
    for c in claims():
        if chapter is not None and c.chapter != chapter:
            continue
        cells = (html.escape(c.where), html.escape(c.statement), badge_html(judged[c.id]),
                 html.escape(c.summary), _erratum_links(c.errata, errata_page) or "—")
        rows.append("<tr>" + "".join(f'<td data-label="{k}">{v}</td>'
                                     for k, v in zip(cols, cells)) + "</tr>")
    head = "<tr>" + "".join(f"<th>{k}</th>" for k in cols) + "</tr>"
    return ('<div class="urr-scroll"><table class="urr-claims">'
            f"<thead>{head}</thead><tbody>{''.join(rows)}</tbody></table></div>")


HEADLINE_CLAIMS = ("table2", "fk-octic", "fk-arbitrary-inputs", "no-forward-singularity",
                   "lti-good", "design-good-transmission")
"""The claims whose verdict changes what a reader believes of the paper (its results and
conclusions, not its slips), for the landing page. Only the choice is typed here; what
is said of each is the registry's, computed when it is built."""


def findings_markdown(errata_page="../notebooks/errata.html", chapter_base="../"):
    """The headline findings (:data:`HEADLINE_CLAIMS`) as a MyST admonition: for each,
    where, what the paper claims, the computed verdict as a badge and its evidence, with
    links to the chapter that computes it (``chapter_base`` + the claim's chapter) and to
    its errata on ``errata_page``. Claims that hold are left out (none of these does
    today; the list says what is found, not what was expected)."""
    judged = verdicts()
    by_id = {c.id: c for c in claims()}
    items = []
    for i in HEADLINE_CLAIMS:
        c = by_id[i]
        if judged[i] == "holds":
            continue
        items.append(f"- **{c.where}** — the paper: *{_text(c.statement)}*. "
                     f"{badge_markdown(judged[i])} {_text(c.summary)}. "
                     f"Evidence: [{chapter_of_claim(c)}]({chapter_base}{c.chapter}.ipynb); "
                     f"errata {_erratum_links(c.errata, errata_page)}.")
    wrong = sum(v == "wrong" for v in judged.values())
    return "\n".join([":::{admonition} What the recomputation changes", ":class: important", "",
                      f"{wrong} of the paper's {len(judged)} claims are wrong; these are the "
                      "ones that change what the paper says:", "", *items, ":::"])


def chapter_of_claim(claim):
    """The title of the chapter that computes a claim (from :data:`CHAPTERS`)."""
    name = claim.chapter.rsplit("/", 1)[-1]
    return next((t for t, n in CHAPTERS.values() if n == name), name)


def conclusion_claims():
    """The headline claims (:data:`HEADLINE_CLAIMS`, in that order) that the computation
    finds wrong because of an erratum of severity ``conclusion``: the findings that change
    the paper's conclusions, not only its numbers. Computed from the registry."""
    judged = verdicts()
    severity = {e.id: e.severity for e in registry()}
    by_id = {c.id: c for c in claims()}
    return [by_id[i] for i in HEADLINE_CLAIMS if judged[i] == "wrong"
            and any(severity[e] == "conclusion" for e in by_id[i].errata)]


def verdict_strip_html(errata_page="../notebooks/errata.html", chapter_base="../"):
    """The landing page's verdict, for the first screen: the claims checked and how many
    hold, hold with corrections or are wrong; the errata by severity (each count links to
    the errata page); the findings that change the paper's conclusions
    (:func:`conclusion_claims`), each linked to the chapter that computes it and to its
    errata. Every number is counted from the registry when the page is built
    (:func:`urr2rru.errata.counts`, which the article states too). Raw HTML
    (sphinx-design's badge classes): a ``<div class="urr-verdict">``."""
    judged = verdicts()
    n = counts()
    verdict_counts = ", ".join(f"{n['verdicts'][w]} {badge_html(w)}" for w in VERDICT_COLOURS)
    severity_counts = ", ".join(f"{c} {badge_html(s)}" for s, c in n["severities"].items() if c)
    findings = conclusion_claims()
    items = "".join(
        f'<li><a href="{chapter_base}{c.chapter}.html"><b>{html.escape(c.where)}</b></a> '
        f"— the paper: <i>{html.escape(c.statement)}</i> {badge_html(judged[c.id])} "
        f"{html.escape(c.summary)}. "
        f'<span class="urr-verdict-errata">Errata: {_erratum_links(c.errata, errata_page)}'
        "</span></li>" for c in findings)
    return ('<div class="urr-verdict" role="note" aria-label="The verdict">'
            f'<p class="urr-verdict-totals"><b>{n["claims"]} claims of the paper checked:'
            f"</b> {verdict_counts}.<br><b>{n['errata']} errata</b> "
            f'(<a href="{errata_page}">all, with evidence and tests</a>): {severity_counts}.'
            f'</p><p class="urr-verdict-head"><b>{len(findings)} findings change the paper\'s '
            f"conclusions:</b></p><ol>{items}</ol></div>")


def conclusions_markdown():
    """The errata page's first block: every entry of severity ``conclusion`` (the ones that
    change what the paper concludes), linked to its entry below, with its title and where
    it is; and the claims they make wrong. A MyST admonition."""
    entries = [e for e in registry() if e.severity == "conclusion"]
    judged = verdicts()
    lines = [f'<span id="{PAGE_ANCHORS["conclusions"]}"></span>', "",
             ":::{admonition} Changes a conclusion of the paper", ":class: danger", "",
             f"{len(entries)} of the {len(registry())} entries change what the paper "
             "concludes; each is given in full below.", ""]
    for e in entries:
        wrong = [c.id for c in claims() if e.id in c.errata and judged[c.id] == "wrong"]
        lines.append(f'- <a href="#{anchor(e)}"><code>{e.id}</code></a> ({e.where}) — '
                     f"{_text(e.title)}"
                     + (f" (claims wrong: {', '.join(wrong)})" if wrong else ""))
    return "\n".join([*lines, ":::"])


PAGE_ANCHORS = {"conclusions": "errata-conclusions", "severities": "errata-severities",
                "counts": "errata-counts", "index": "errata-index", "filter": "errata-filter"}
"""HTML ids of the errata page's blocks before its entries (the page's table of contents,
:func:`toc_html`, links to them)."""


def severity_legend_markdown():
    """The errata page's legend: each severity's badge and what it means, the ranked ones
    from least to most grave (:data:`urr2rru.errata.entry.RANKED`), the ambiguities apart.
    The badges are those of the entries (:func:`badge_markdown`; the book's CSS gives each
    severity its own hue)."""
    ranked = [f"{badge_markdown(s)} {SEVERITY_MEANINGS[s]}" for s in RANKED]
    apart = [s for s in SEVERITIES if s not in RANKED]
    lines = [f'<span id="{PAGE_ANCHORS["severities"]}"></span>', "",
             '<div class="urr-severity-legend">', "",
             "**Severities**, from least to most grave:", "",
             *[f"{n}. {item}" for n, item in enumerate(ranked, 1)], ""]
    lines += [f"Apart from that ranking: {badge_markdown(s)} {SEVERITY_MEANINGS[s]}."
              for s in apart]
    return "\n".join([*lines, "", "</div>"])


def toc_html():
    """The errata page's table of contents: its blocks (:data:`PAGE_ANCHORS`) and each
    section heading of the entries with its number of entries (raw HTML: a ``<nav>``, for
    the screen; the PDF has its own table of contents)."""
    entries, shown = registry(), set()
    sections = []
    for section in section_order(entries):
        mine = [e for e in _section_entries(section, entries) if e.id not in shown]
        shown |= {e.id for e in mine}
        sections.append(f'<a href="#{section_anchor(section)}">{html.escape(section)}</a>'
                        f' <span class="urr-errata-toc-count">({len(mine)})</span>')
    blocks = (("conclusions", "Changes a conclusion"), ("severities", "Severities"),
              ("counts", "Entries by section and severity"), ("filter", "Filter"),
              ("index", "Index of the entries"))
    head = "".join(f'<li><a href="#{PAGE_ANCHORS[k]}">{t}</a></li>' for k, t in blocks)
    return ('<nav class="urr-errata-toc" aria-label="On this page"><p><b>On this page</b></p>'
            f'<ul>{head}<li>The entries, by section: {" · ".join(sections)}</li></ul></nav>')


def filter_html():
    """Where the errata page's filter goes (raw HTML, for the screen only): the book's
    script book/theme/errata-filter.js builds the controls in it (a checkbox per severity,
    a choice of section) from the page itself; without the script nothing shows, and the
    PDF (which drops raw HTML) prints nothing of it."""
    return (f'<div id="{PAGE_ANCHORS["filter"]}" class="urr-errata-filter urr-screen-only" '
            'data-severities="' + " ".join(SEVERITIES) + '"></div>')
