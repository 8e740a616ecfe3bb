# Jupyter Book 1 configuration. The book is built from the repository root
# (see `make book`), so every path here is relative to the root, not book/:
#
#   jupyter-book build . --config book/_config.yml --toc book/_toc.yml \
#       --path-output book -W -n --keep-going
#
# The built pages load nothing from the network: MathJax is served from
# book/_vendor/mathjax (fetched by `make assets`), and launch buttons, thebe,
# comments, analytics and the ipywidgets CDN scripts are off.
# Do not add a top-level `_static/` folder: JB1 would then inject every .js
# under each html_static_path entry (all of MathJax) as a <script> tag.

title: "urr2rru — a reproducible companion to the 2URR-2RRU kinematics paper"
author: "The urr2rru authors"
copyright: "2026"
logo: ""

# Only the files in the TOC are read; the rest of the tree is not even scanned.
only_build_toc_files: true
exclude_patterns:
  - .git
  - .venv
  - .ci
  - .pytest_cache
  - .hypothesis
  - "**/__pycache__"
  - "**.ipynb_checkpoints"
  - "**/node_modules"
  - book/_build
  - book/_vendor
  - benchmarks
  - src
  - tests
  - tools
  - "*.egg-info"
  - "src/*.egg-info"
  - notebooks/*.py

execute:
  execute_notebooks: force   # every notebook is executed at every build
  timeout: 300               # seconds per cell
  allow_errors: false        # a cell that raises ...
  raise_on_error: true       # ... fails the build
  show_tb: true              # print the failing cell's traceback in the log
  stderr_output: show
  run_in_temp: false         # cwd is the notebook's folder

parse:
  myst_enable_extensions:
    - amsmath
    - colon_fence
    - dollarmath
    - linkify
    - substitution

# The PDF book (`make pdf`): Jupyter Book 1's LaTeX route, xelatex (Unicode and
# Chinese text), one document from the same TOC: book/_build/latex/urr2rru.pdf.
latex:
  latex_engine: xelatex
  latex_documents:
    targetname: urr2rru.tex

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_multitoc_numbering: true
  home_page_in_navbar: true
  # The PDF of the whole book, which `make pdf` copies to the root of the HTML: every
  # page sits one level below the root (book/intro.html, notebooks/*.html). The link is
  # hidden until `make pdf` has put the PDF there (it then unhides it and hides the
  # line that says how to make one): a build without the PDF links to nothing missing.
  extra_footer: |
    <p class="urr-pdf-link" hidden><a href="../urr2rru.pdf" download>The whole book as one PDF</a></p>
    <p class="urr-pdf-missing">The whole book as one PDF: <code>make pdf</code> (not part of this build).</p>
  baseurl: ""
  favicon: ""
  comments:
    hypothesis: false
    utterances: false
  analytics:
    google_analytics_id: ""
    plausible_analytics_domain: ""

launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  jupyterhub_url: ""
  colab_url: ""
  deepnote_url: ""
  thebe: false

sphinx:
  # book/_ext/latex_html_tables.py: HTML tables of cell outputs (pandas frames,
  # Stylers) and raw HTML tables become real tables in the PDF (LaTeX builder only).
  local_extensions:
    latex_html_tables: _ext
    figure_numbers: _ext
    what_holds: _ext
    erratum_links: _ext
    figure_data: _ext
    print_book: _ext
    explorer_data: _ext
    search_text: _ext
    prose_notation: _ext
  config:
    # JB1's default extension list without sphinx_thebe, which puts the
    # unpkg.com URL of thebe in every page (loaded on a launch-button click).
    extensions:
      - sphinx_togglebutton
      - sphinx_copybutton
      - myst_nb
      - jupyter_book
      - sphinx_comments
      - sphinx_external_toc
      - sphinx.ext.intersphinx
      - sphinx_design
      - sphinx_book_theme
      - latex_html_tables   # book/_ext (local_extensions above puts it on sys.path)
      - figure_numbers      # book/_ext: the paper's figure numbers (urr2rru.figures.numbering)
      - what_holds          # book/_ext: the "What holds, in short" box of every chapter
      - erratum_links       # book/_ext: erratum ids in prose link to their entries
      - figure_data         # book/_ext: each figure's data as a download (figure-data/)
      - print_book          # book/_ext: the PDF's print forms of screen-only content
      - explorer_data       # book/_ext: the explorer's presets, computed by the package
      - search_text         # book/_ext: the search index without TeX or code source
      - prose_notation      # book/_ext: symbols with ASCII subscripts as math, names as code
      - sphinxcontrib.bibtex  # {cite} roles and the References page (book/references.md)
    # The one bibliography of the book and of the article (`make article` reads it too);
    # the path is relative to the build's source folder, the repository root.
    bibtex_bibfiles: [book/references.bib]
    bibtex_reference_style: author_year
    bibtex_default_style: plain
    # book/_vendor/mathjax is copied to _static/mathjax; a relative
    # mathjax_path is resolved against _static. MathJax finds its fonts and
    # extensions relative to the URL of this script.
    # book/explorer (the explorer page's modules and CSS) is copied to _static/ too,
    # and book/_vendor/plotly to _static/plotly (loaded by _static/plotly-loader.mjs).
    # book/theme/urr2rru.css (the book's own CSS: badges, tables and math that scroll
    # inside their box at any width, the claims table as cards at phone widths) too.
    html_static_path: [book/_vendor, book/explorer, book/theme]
    html_css_files: [urr2rru.css]
    # book/theme/urr2rru.js: numbers in table cells kept whole, captions of tables that
    # scroll shown above their box, a cue on a box that scrolls (see the file);
    # book/theme/errata-filter.js: the errata page's filter by severity and section;
    # book/theme/search-snippets.js: the search page's snippets without TeX or code source.
    html_js_files: [urr2rru.js, errata-filter.js, search-snippets.js]
    # The repository's README and CITATION.cff, linked from the landing page, copied to
    # the root of the HTML (the repository has no public address to link to).
    html_extra_path: [README.md, CITATION.cff]
    mathjax_path: mathjax/tex-chtml.js
    # Whatever kernel a notebook names, run it with `python3`, which is the
    # kernelspec `make .venv` installs into the venv (the venv's python).
    nb_kernel_rgx_aliases: {".*": python3}
    # Markdown that cells display (IPython.display.Markdown: the errata entries,
    # summaries) is parsed as MyST, with the extensions above: $math$ and tables.
    # (The default, commonmark, leaves $...$ as text.)
    nb_render_markdown_format: myst
    # No require.js / @jupyter-widgets/html-manager from a CDN.
    nb_ipywidgets_js: {}
    intersphinx_mapping: {}   # nothing fetched at build time
    suppress_warnings: [myst.domains]
    # PDF (LaTeX builder only). book/latex/ holds the preamble and a stand-in for
    # bbm.sty (see each file); DejaVu (fonts-dejavu-core/-extra) has every Greek
    # letter and operator the prose types as Unicode (FreeSerif, Sphinx's default
    # for xelatex, is not installed).
    latex_additional_files: [book/latex/urr2rru-book.sty, book/latex/bbm.sty]
    latex_use_xindy: false   # makeindex (texlive-binaries) instead of the xindy package
    # Merged header cells (pandas column groups) as LaTeX's own \multicolumn: Sphinx's
    # replacement sizes them as shares of the text width, too wide in a scaled table.
    latex_use_latex_multicolumn: true
    latex_elements:
      papersize: a4paper
      fontpkg: |
        \setmainfont{DejaVu Serif}
        \setsansfont{DejaVu Sans}
        \setmonofont{DejaVu Sans Mono}[Scale=0.9]
      preamble: \usepackage{urr2rru-book}
