"""No text of the built book is lost to math: every inline formula of the HTML is a formula.

A screw's name such as ``$C5`` or ``$T4`` written in prose opens MyST's inline math
(dollarmath) and runs, as italics without spaces, to the next ``$``: the sentence in
between is lost. Sphinx writes every inline formula as ``\\(...\\)`` in a
``<span class="math">``; this test reads them from book/_build/html (after
``make book``) and fails when one holds plain words, i.e. a run of three or more Latin
letters outside a command (``\\beta``, ``\\operatorname``) and outside the groups that
hold text or names on purpose (``\\text{...}``, ``\\mathrm{...}``, ``\\operatorname{...}``,
environment names). It also fails on the visible artefacts of a lost space or a bad
format ("13and14", "0e+00 mm").

Skipped when the book is not built, unless URR2RRU_REQUIRE_BROWSER=1 (set by .ci/run).
"""

from __future__ import annotations

import html
import os
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
HTML = ROOT / "book" / "_build" / "html"

if not (HTML / "index.html").is_file():
    if os.environ.get("URR2RRU_REQUIRE_BROWSER") == "1":
        pytest.fail("book text test required but the book is not built", pytrace=False)
    pytest.skip("book not built", allow_module_level=True)

TEXT_GROUPS = ("text", "textrm", "textit", "textbf", "mathrm", "mathit", "mathbf", "mathsf",
               "mathtt", "operatorname", "mbox", "begin", "end", "label", "tag")
"""Commands whose braced argument is text or a name, not a product of symbols."""

_GROUP = re.compile(r"\\(?:" + "|".join(TEXT_GROUPS) + r")\*?\s*\{[^{}]*\}")
_COMMAND = re.compile(r"\\[A-Za-z]+")
_WORD = re.compile(r"[A-Za-z]{3,}")
_INLINE = re.compile(r'<span class="math notranslate nohighlight">\\\((.*?)\\\)</span>', re.S)


def plain_words(tex):
    """The runs of three or more Latin letters of a TeX formula outside commands and
    text-like groups (innermost groups first, so that nested braces are removed too)."""
    previous = None
    while previous != tex:
        previous, tex = tex, _GROUP.sub(" ", tex)
    return _WORD.findall(_COMMAND.sub(" ", tex))


def _pages():
    return sorted(p for p in HTML.rglob("*.html")
                  if not p.relative_to(HTML).as_posix().startswith(("_", "genindex", "search")))


def test_plain_words_detector():
    assert plain_words(r"\beta_{13} + \sin\gamma") == []
    assert plain_words(r"\$C_5 \cdot \$T_4") == []
    assert plain_words(r"x \text{ for every pose } y") == []
    assert plain_words(r"\operatorname{rank}[\$T_i, \$C_1]") == []
    assert plain_words(r"\begin{aligned} a &= b \\ c &= d \end{aligned}") == []
    assert plain_words(r"C5: branch 3's couple must be normal to Y") == ["branch", "couple",
                                                                           "must", "normal"]
    assert plain_words(r"13 and 14") == ["and"]


@pytest.mark.parametrize("page", [p.relative_to(HTML).as_posix() for p in _pages()])
def test_no_text_lost_to_inline_math(page):
    source = (HTML / page).read_text(encoding="utf-8")
    bad = [tex for tex in (html.unescape(m) for m in _INLINE.findall(source))
           if plain_words(tex)]
    assert not bad, f"{page}: {len(bad)} inline formulas hold words, e.g. {bad[:3]}"


ARTEFACTS = re.compile(r"\d(?:and|or)\d|\b0e\+00\b")
"""A lost space between numbers ("13and14"), a zero printed in e-notation."""


@pytest.mark.parametrize("page", [p.relative_to(HTML).as_posix() for p in _pages()])
def test_no_visible_artefacts(page):
    source = (HTML / page).read_text(encoding="utf-8")
    visible = re.sub(r"<[^>]+>", " ", re.sub(r"<(script|style|pre|code)[\s\S]*?</\1>", " ",
                                             source))
    visible = re.sub(r"\\\(.*?\\\)|\\\[.*?\\\]", " ", html.unescape(visible), flags=re.S)
    found = [visible[max(0, m.start() - 30):m.end() + 30]
             for m in ARTEFACTS.finditer(visible)]
    assert not found, f"{page}: {found[:3]}"
