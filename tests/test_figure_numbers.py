"""The book's figure numbers (urr2rru.figures.numbering): every figure of the chapters has
one, no number names two figures, a recomputed figure keeps the paper's number, and the
"Figures and tables" page lists every one, linked to it."""

from __future__ import annotations

import json
import re
from pathlib import Path

from urr2rru.figures import numbering

ROOT = Path(__file__).resolve().parents[1]


def _figure_names_in_the_book():
    """The names of the numbered figures, read from the chapters' cell metadata and the
    landing page: an independent list of what the book draws."""
    names = set()
    for nb in (ROOT / "notebooks").glob("*.ipynb"):
        for cell in json.loads(nb.read_text())["cells"]:
            figure = cell.get("metadata", {}).get("mystnb", {}).get("figure", {})
            if "name" in figure:
                names.add(figure["name"])
    for md in (ROOT / "book").glob("*.md"):
        names |= set(re.findall(r"^\s*name:\s*(fig-[a-z0-9-]+)\s*$", md.read_text(), re.M))
    return names


def test_every_figure_of_the_book_has_a_number_and_no_number_is_used_twice():
    listed = [f.name for f in numbering.FIGURES]
    assert len(listed) == len(set(listed))
    assert _figure_names_in_the_book() == set(listed)
    labels = [numbering.label(n) for n in listed]
    shorts = [re.sub(r"^Figs?\. ", "", lab).split(" (")[0] for lab in labels]
    assert len(shorts) == len(set(shorts)), labels


def test_recomputed_figures_keep_the_paper_number_and_the_others_are_a_series():
    assert numbering.label("fig-position-figure5") == "Fig. 5 (recomputed)"
    assert numbering.label("fig-transmission-figure10") == "Fig. 10 (recomputed)"
    assert numbering.label("fig-intro-mechanism").startswith("Figs. 1, 2, 4 ")
    own = [numbering.number(f.name) for f in numbering.FIGURES if f.paper is None]
    assert own == [f"S{k}" for k in range(1, len(own) + 1)]
    assert numbering.interactive_label("fig-transmission-figure10") == "Fig. 10, interactive"
    # the paper's figures, each once (Figs. 1, 2, 4 in one drawing)
    papers = [n for f in numbering.FIGURES if f.paper for n in f.paper.split(", ")]
    assert sorted(papers, key=int) == [str(k) for k in range(1, 11)]


def test_index_page_links_every_figure_and_is_linked_back():
    text = numbering.index_markdown()
    for f in numbering.FIGURES:
        assert f'href="../{f.page}.html#{f.name}"' in text
        assert f'id="list-{f.name}"' in text
    for t in numbering.TABLES:
        assert f"Table {t.paper}" in text
