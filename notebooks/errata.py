# ---
# jupyter:
#   jupytext:
#     formats: ipynb,py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3 (ipykernel)
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Errata
#
# Every error of the paper that a computation of this companion shows, from the
# machine-readable registry `urr2rru.errata` (also `urr2rru errata --json`).
# Each entry gives where it is, what was printed, the correction, the evidence
# (computed when this page was built), its severity (`typo`,
# `formula`, `result`, `conclusion` or `ambiguity`), what it affects (the later equations,
# tables, figures and claims that use the wrong item, and whether they are wrong
# because of it), for an ambiguity its readings and the chapters implementing
# each, the test that fails on the printed version and passes on the corrected
# one, and a link to the place in its chapter that
# shows it. {screen}`A coloured badge shows the severity; the test's source is in a dropdown.`
# {screen}`The filter above the index shows the entries of the severities or the section chosen.`

# %% tags=["remove-input"]
import sys

from IPython.display import Markdown
from IPython.display import display

from urr2rru.errata import render as errata_render

sys.path.insert(0, "../tools")  # the book's own code (reads tests/)
from bookdata import erratum_test_source  # noqa: E402

display(Markdown(errata_render.conclusions_markdown()),
        Markdown(errata_render.severity_legend_markdown()),
        Markdown(errata_render.toc_html()))
display(Markdown(f'<span id="{errata_render.PAGE_ANCHORS["counts"]}"></span>\n\n'
                 "Entries by section and severity (a section links to its entries):"),
        Markdown(errata_render.severity_summary_markdown()))

# %% tags=["remove-input"]
# the filter (built by book/theme/errata-filter.js; screen only), then the index, as cards
# on a phone (book/theme/urr2rru.css: div.urr-errata-index)
display(Markdown(errata_render.filter_html()))
display(Markdown(f'<span id="{errata_render.PAGE_ANCHORS["index"]}"></span>\n\n'
                 '<div class="urr-errata-index">\n\n' + errata_render.index_markdown()
                 + '\n\n</div>'))

# %% tags=["remove-input"]
for section in errata_render.section_order():
    display(Markdown(errata_render.section_markdown(section, test_source=erratum_test_source)))
