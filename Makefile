# Build, test and book targets for urr2rru.
#
#   make .venv      venv from environment.lock (hash-checked) + editable package
#   make assets     MathJax 3 from the npm registry into book/_vendor/mathjax, plotly.js
#                   from the locked plotly package into book/_vendor/plotly
#   make book       execute the notebooks and build the HTML book (warnings fail)
#   make lint       ruff (the rules in pyproject.toml) over the whole repository
#   make pdf        the whole book as one PDF (xelatex), after `make book` without
#                   executing anything again; copied into the HTML (its footer link shown)
#   make book-pdf   check the PDF: every caption, heading and erratum id, no ?? refs
#   make article    the replication as a ReScience C-style article (xelatex), written from
#                   the registry by tools/article.py: build/article/article.pdf, checked
#   make test       system set-up (Chromium, TeX Live, poppler, CJK font: installed when
#                   missing, tools/setup_system.sh), lint, unit tests, nbval, book build
#                   (its execution compared with the stored notebooks), the offline,
#                   headless-Chromium and PDF checks; the chapters' reruns (`make reruns`)
#   make system     the system set-up of make test alone (tools/setup_system.sh)
#   make nbval      nbval on the stored notebooks (one more execution of every chapter)
#   make reruns     the chapters rerun by papermill with other parameters (issue 31)
#   make determinism  two clean book builds, outputs compared (numbers, figure pixels)
#   make notebooks  notebooks/NAME.py (jupytext percent) -> NAME.ipynb, executed in place
#   make bench      benchmarks/run.py
#   make lock       regenerate environment.lock from requirements.in
#   make lab        JupyterLab on notebooks/ (each .ipynb paired with its jupytext .py)
#   make clean      remove book/_build, book/_vendor and build/ (determinism copies)

SHELL := /bin/bash
.SHELLFLAGS := -euo pipefail -c
.DEFAULT_GOAL := test
MAKEFLAGS += --no-builtin-rules

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.stamp
KERNEL := $(VENV)/.kernel
VENDOR := book/_vendor
MATHJAX_STAMP := $(VENDOR)/mathjax/VERSION
PLOTLY_STAMP := $(VENDOR)/plotly/VERSION
HTML   := book/_build/html
PDF    := book/_build/latex/urr2rru.pdf
SETUP  := tools/setup_system.sh
# The opt-outs of the system set-up (tools/setup_system.sh prints what they skip).
SKIP_BROWSER := $(filter 1,$(URR2RRU_SKIP_BROWSER))
SKIP_PDF     := $(filter 1,$(URR2RRU_SKIP_PDF))

# Jupyter: use the venv's paths first (kernelspec installed into the venv),
# silence the platformdirs migration notice and debugpy's frozen-modules notice.
export JUPYTER_PREFER_ENV_PATH := 1
export JUPYTER_PLATFORM_DIRS := 1
export PYDEVD_DISABLE_FILE_VALIDATION := 1
# Same set/dict order of strings in every run, notebook kernels included.
export PYTHONHASHSEED := 0

# Run pytest, treating exit code 5 (no tests collected) as success.
define pytest_allow_empty
	rc=0; $(BIN)/pytest $(1) || rc=$$?; \
	if [ $$rc -eq 5 ]; then echo "pytest: no tests collected in: $(1)"; rc=0; fi; \
	exit $$rc
endef

.PHONY: .venv venv assets book pdf-stored test lint unit nbval reruns book-offline book-browser bench lock \
	clean notebooks determinism pdf book-pdf lab system test-book-checks test-pdf test-unit \
	test-nbval test-reruns article test-article book-stored \
	browser-system book-browser-1 book-browser-2

.venv venv: $(KERNEL)

# The project itself is installed separately: --require-hashes forbids
# unhashed requirements, and --no-build-isolation uses the locked setuptools
# already in the venv, so the editable install needs no network (--no-index).
# The `python3` kernelspec is written into the venv (absolute path to the
# venv's python); with JUPYTER_PREFER_ENV_PATH=1 it wins over any user-level
# python3 kernel, so myst-nb and nbconvert run the notebooks in this venv.
$(STAMP): environment.lock pyproject.toml
	rm -rf $(VENV)
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --require-hashes --no-deps -r environment.lock
	$(BIN)/python -m pip install --quiet --no-index --no-deps --no-build-isolation -e .
	$(BIN)/python -m pip check
	$(BIN)/python -m ipykernel install --sys-prefix --name python3 --display-name "Python 3 (ipykernel)"
	touch $@

# The compiled kernels (optional, see setup.py: the batch IK, and the transmission,
# velocity, singularity and forward kinematics), rebuilt in place when their sources
# change; without a C compiler the package uses its numpy code.
$(KERNEL): $(STAMP) setup.py src/urr2rru/_ikkernel.c $(wildcard src/urr2rru/_kernels*.[ch]) \
		src/urr2rru/_statics_kernel.c
	$(BIN)/python setup.py --quiet build_ext --inplace
	$(BIN)/python -c "from urr2rru.position import kernel_backend as k; print('batch IK kernel:', k())"
	$(BIN)/python -c "from urr2rru.compiled import kernel_backend as k; print('other kernels:', k())"
	touch $@

assets: $(MATHJAX_STAMP) $(PLOTLY_STAMP)

$(MATHJAX_STAMP): tools/fetch_assets.sh
	tools/fetch_assets.sh $(VENDOR)/mathjax

# plotly.js for the explorer (and the interactive figures): the bundle inside the
# locked plotly Python package, sha256-checked; served as _static/plotly/.
$(PLOTLY_STAMP): tools/fetch_plotly.sh $(STAMP)
	tools/fetch_plotly.sh $(BIN)/python $(VENDOR)/plotly

# Built from the repository root (the TOC spans book/ and notebooks/);
# the output goes to book/_build/html. Always a full build: an incremental
# one would not re-emit the warnings of unchanged pages, and -W must see them.
book: $(KERNEL) $(MATHJAX_STAMP) $(PLOTLY_STAMP)
	rm -rf book/_build
	$(BIN)/jupyter-book build . --config book/_config.yml --toc book/_toc.yml \
		--path-output book -W -n --keep-going
	@echo "Book: $(abspath $(HTML)/index.html)"

# The book from the notebooks' stored outputs (no execution): a quick build to look at
# a page or run the browser checks while working on the theme or the extensions. Not a
# check of the chapters (`make book` executes them all, and `make test` runs that); the
# figures' data files are written by the execution, so their warnings do not fail it.
book-stored: $(KERNEL) $(MATHJAX_STAMP) $(PLOTLY_STAMP)
	rm -rf book/_build && mkdir -p book/_build
	sed -e 's/^  execute_notebooks: force.*/  execute_notebooks: "off"/' \
		-e 's/^\(    [a-z_]*: \)_ext$$/\1..\/_ext/' book/_config.yml > book/_build/_config.yml
	$(BIN)/jupyter-book build . --config book/_build/_config.yml --toc book/_toc.yml \
		--path-output book -n --keep-going
	@echo "Book (stored outputs): $(abspath $(HTML)/index.html)"

# The PDF from the same stored outputs, after `make book-stored` (`make pdf` uses
# book/_config.yml and would execute every chapter): only book/*.md, which store no
# outputs (the landing page's findings and claims), are executed. To look at pages
# while working on book/latex/ or book/_ext/; `make pdf` is the check.
pdf-stored: $(KERNEL)
	$(SETUP) pdf
	test -f book/_build/_config.yml || { echo "run make book-stored first"; exit 1; }
	sed -e 's/^  execute_notebooks: "off"/  execute_notebooks: force\n  exclude_patterns: ["notebooks\/*"]/' \
		book/_build/_config.yml > book/_build/_config_pdf.yml
	rm -f $(PDF)
	LATEXOPTS="-interaction=nonstopmode -halt-on-error" \
		$(BIN)/jupyter-book build . --config book/_build/_config_pdf.yml --toc book/_toc.yml \
		--path-output book --builder pdflatex -n --keep-going
	test -s $(PDF)
	@echo "PDF (stored outputs): $(abspath $(PDF))"

lint: $(STAMP)
	$(BIN)/ruff check .

# Chromium, TeX Live, poppler and the CJK font (see tools/setup_system.sh): installed when
# missing and the machine can (apt, root or sudo); else one line saying what to install,
# and a failure, unless URR2RRU_SKIP_BROWSER=1 / URR2RRU_SKIP_PDF=1 skips their checks.
system:
	$(SETUP)

# The whole book as one PDF: Jupyter Book 1's LaTeX route (xelatex; book/_config.yml
# `latex:` and `sphinx.config.latex_*`, book/latex/, book/_ext/). It shares the Sphinx
# environment (book/_build/.doctrees) of `make book`: after it, nothing is read or
# executed again and the PDF shows the very outputs of the HTML build; alone, it
# executes the notebooks once. TeX stops at the first error instead of prompting.
# The PDF is then copied to the root of the HTML, whose footer links it.
pdf: $(KERNEL)
	$(SETUP) pdf
ifeq ($(SKIP_PDF),)
	rm -f $(PDF)
	LATEXOPTS="-interaction=nonstopmode -halt-on-error" \
		$(BIN)/jupyter-book build . --config book/_config.yml --toc book/_toc.yml \
		--path-output book --builder pdflatex -W -n --keep-going
	test -s $(PDF)
	if [ -d $(HTML) ]; then cp $(PDF) $(HTML)/urr2rru.pdf; \
		find $(HTML) -name '*.html' -exec sed -i \
			-e 's|<p class="urr-pdf-link" hidden>|<p class="urr-pdf-link">|' \
			-e 's|<p class="urr-pdf-missing">|<p class="urr-pdf-missing" hidden>|' {} +; fi
	@echo "PDF: $(abspath $(PDF))"
endif

# After `make pdf` (and `make book`): pdftotext finds every caption, heading and
# erratum id; no undefined reference, lost glyph or TeX error. Required (a missing PDF
# fails) unless URR2RRU_SKIP_PDF=1, which skips it saying so.
book-pdf: $(KERNEL)
	$(SETUP) pdf
ifeq ($(SKIP_PDF),)
	URR2RRU_REQUIRE_PDF=1 $(BIN)/pytest tests/test_book_pdf.py tests/test_book_pdf_print.py
endif

# The article (issue 29): tools/article.py writes build/article/article.tex from the
# registry, the figures' functions, book/references.bib and CITATION.cff, and runs xelatex;
# tests/test_article_pdf.py reads the PDF back with pdftotext (every claim id with its
# verdict, every erratum id, the counts, no ??). Skipped with the book's PDF
# (URR2RRU_SKIP_PDF=1); about 15 s on an idle machine.
article: $(KERNEL)
	$(SETUP) pdf
ifeq ($(SKIP_PDF),)
	$(BIN)/python tools/article.py
	URR2RRU_REQUIRE_PDF=1 $(BIN)/pytest -p no:cacheprovider tests/test_article_pdf.py
endif

unit: $(KERNEL)
	$(call pytest_allow_empty,tests --ignore=tests/test_book_offline.py \
		--ignore=tests/test_book_browser.py --ignore=tests/test_book_determinism.py \
		--ignore=tests/test_explorer_browser.py --ignore=tests/test_book_pdf.py \
		--ignore=tests/test_article_pdf.py \
		--ignore=tests/test_book_pdf_print.py \
		--ignore=tests/test_figures_browser.py --ignore=tests/test_book_text.py \
		--ignore=tests/test_book_reader_browser.py --ignore=tests/test_figures_layout_browser.py \
		--ignore=tests/test_book_erratum_links.py --ignore=tests/test_errata_page_browser.py \
		--ignore=tests/test_book_screen_browser.py \
		--ignore-glob='tests/test_rerun*.py')

# nbval and the determinism test (in book-offline) both compare a fresh execution of
# every chapter with the stored notebooks/*.ipynb, after the substitutions of
# tools/nbval_sanitize.cfg (object addresses, the provenance page's commit and time).
# - nbval (pytest --nbval) executes the chapters once more, in its own kernel, and
#   compares every cell's text outputs as a pytest item of its own: the community's
#   tool, independent of our comparison code; it does NOT compare images (PNGs are
#   skipped), so a figure that changes passes it.
# - tests/test_book_determinism.py executes nothing: it reads the book build's own
#   execution (book/_build/jupyter_execute) and compares its text and every figure
#   PIXEL by pixel (tools/compare_outputs.py), and that the book ran every chapter; it
#   needs `make book` first and rests on our comparison code alone.
# Both run in `make test`: the determinism check costs no execution, nbval one (136 s
# idle), which `make test` runs beside the book build, on the second core.
nbval: $(KERNEL)
	shopt -s nullglob; nbs=(notebooks/*.ipynb); \
	if [ $${#nbs[@]} -eq 0 ]; then echo "nbval: no notebooks"; exit 0; fi; \
	$(BIN)/pytest --nbval --nbval-current-env --nbval-sanitize-with tools/nbval_sanitize.cfg \
		-p no:cacheprovider "$${nbs[@]}"

# After `make book`: the HTML loads nothing from outside, the book's fresh execution of
# the chapters equals the stored notebooks (text and pixels), and no text is lost to
# math (no inline formula holds words: a stray `$` in prose).
book-offline: $(KERNEL)
	@[ -f $(HTML)/index.html ] || { echo "book-offline: no $(HTML): run make book first" >&2; exit 1; }
	$(BIN)/pytest tests/test_book_offline.py tests/test_book_determinism.py \
		tests/test_book_text.py tests/test_book_erratum_links.py \
		"tests/test_figure_data.py::test_built_book_links_every_download_and_every_link_resolves"

# Two clean builds of the book, compared output by output (numbers and figure
# pixels; tools/nbval_sanitize.cfg lists what may differ). Not part of `make test`
# (test_book_determinism compares the book build with the stored notebooks).
determinism: $(KERNEL) $(MATHJAX_STAMP) $(PLOTLY_STAMP)
	rm -rf build/determinism && mkdir -p build/determinism
	$(MAKE) book
	cp -r book/_build/jupyter_execute build/determinism/first
	$(MAKE) book
	$(BIN)/python tools/compare_outputs.py build/determinism/first/notebooks \
		book/_build/jupyter_execute/notebooks
	$(BIN)/python tools/compare_outputs.py build/determinism/first/book \
		book/_build/jupyter_execute/book

# The chapters rerun by papermill with other parameters than the stored ones (another
# design, grid or threshold), their headline values held to the package's: the place of
# issue 31's tests/test_rerun*.py (kept out of `make unit`), run by `make test`.
reruns: $(KERNEL)
	shopt -s nullglob; tests=(tests/test_rerun*.py); \
	if [ $${#tests[@]} -eq 0 ]; then echo "reruns: no tests/test_rerun*.py yet"; exit 0; fi; \
	$(BIN)/pytest -p no:cacheprovider "$${tests[@]}"

# After `make book`: the built book in headless Chromium served on 127.0.0.1; screenshots
# in book/_build/screenshots. Required (a missing browser or book fails, never pytest's
# "all skipped") unless URR2RRU_SKIP_BROWSER=1, which skips it saying so. Two halves of
# about the same length (each its own server and browser), which `make -j2` (as in
# `make test`, once a core is free) runs side by side: the first loads every page once
# per width for the probes of all its modules (test_book_browser.page_state), the second
# drives the explorer and the interactive figures.
BROWSER_TESTS_1 = tests/test_book_browser.py tests/test_book_reader_browser.py \
	tests/test_book_screen_browser.py tests/test_errata_page_browser.py
BROWSER_TESTS_2 = tests/test_explorer_browser.py tests/test_figures_browser.py \
	tests/test_figures_layout_browser.py
book-browser: book-browser-1 book-browser-2
browser-system:
	$(SETUP) browser
book-browser-1 book-browser-2: book-browser-%: $(KERNEL) browser-system
ifeq ($(SKIP_BROWSER),)
	URR2RRU_REQUIRE_BROWSER=1 $(BIN)/pytest -p no:cacheprovider $(BROWSER_TESTS_$*)
endif

# The set-up first (a missing tool stops the run before anything is built), the venv,
# lint, then four chains, TEST_JOBS at a time (2, or 1 on a one-core machine), each
# step's output printed when it ends:
#   book, book-offline, then pdf + book-pdf | book-browser-1 | book-browser-2
#                                                     (the longest: started first)
#   unit  |  nbval  |  reruns  |  article
# nbval and the book build execute the chapters side by side, one on each core (see
# nbval above for what it and the determinism test check). TEST_JOBS=1: one at a time.
# The browser and PDF checks are required; URR2RRU_SKIP_BROWSER=1 / URR2RRU_SKIP_PDF=1
# skip them, and the last line says so.
TEST_JOBS ?= $(shell [ "$$(nproc 2>/dev/null || echo 1)" -ge 2 ] && echo 2 || echo 1)
test:
	$(SETUP) browser pdf
	$(MAKE) venv
	$(MAKE) lint
	@echo "make test: book, pdf and the book checks | unit | nbval | reruns | article," \
		"$(TEST_JOBS) at a time;" \
		"each step's output when it ends"
	$(MAKE) --no-print-directory -j$(TEST_JOBS) --output-sync=target \
		test-book-checks test-unit test-nbval test-reruns test-article
	@echo "make test: passed$(TEST_SKIPPED)"

TEST_SKIPPED = $(if $(SKIP_BROWSER), -- SKIPPED on purpose: the headless-Chromium checks \
	(URR2RRU_SKIP_BROWSER=1))$(if $(SKIP_PDF), -- SKIPPED on purpose: the PDF book and the article with their checks \
	(URR2RRU_SKIP_PDF=1))

# The steps of `make test` (each a make of its own, so that -j runs them side by side).
# The book, the offline checks, then the PDF (and its checks) and the two halves of the
# browser checks side by side, as job slots free up. One recipe, so that the chain keeps
# its job slot from the book on (as a prerequisite of its own, the book handed its slot
# to nbval, the reruns and the article first: the chain waited three minutes). The
# browser checks read the HTML that `make pdf` rewrites (its footer's PDF link): the
# footer's own tests work on copies.
test-book-checks:
	$(MAKE) book
	$(MAKE) book-offline
	$(MAKE) --no-print-directory test-pdf book-browser-1 book-browser-2
test-pdf:
	$(MAKE) pdf
	$(MAKE) book-pdf
test-unit:
	$(MAKE) unit
test-nbval:
	$(MAKE) nbval
test-reruns:
	$(MAKE) reruns
test-article:
	$(MAKE) article

bench: $(KERNEL)
	$(BIN)/python benchmarks/run.py

# Chapters are authored as jupytext percent scripts notebooks/NAME.py; this
# regenerates NAME.ipynb from each and executes it in place, so the stored
# outputs (which nbval checks) are fresh. Notebooks without a .py are
# re-executed as they are.
notebooks: $(KERNEL)
	shopt -s nullglob; \
	for py in notebooks/*.py; do \
		$(BIN)/jupytext --to ipynb --update --set-kernel python3 "$$py"; \
	done; \
	for nb in notebooks/*.ipynb; do \
		$(BIN)/jupyter nbconvert --to notebook --execute --inplace \
			--ExecutePreprocessor.kernel_name=python3 --ExecutePreprocessor.timeout=300 "$$nb"; \
	done

# Uses the venv's uv when there is one, else the system's (installed if missing).
lock: requirements.in
	if [ -x $(BIN)/uv ]; then uv=$(BIN)/uv; \
	elif command -v uv >/dev/null 2>&1; then uv=uv; \
	else $(PYTHON) -m pip install uv && uv="$(PYTHON) -m uv"; fi; \
	$$uv pip compile --generate-hashes --python-version 3.11 requirements.in -o environment.lock

# JupyterLab on the chapters, in the venv's kernel. Jupytext's contents manager (in the
# lock, enabled in the venv) pairs notebooks/NAME.ipynb with NAME.py
# (notebooks/jupytext.toml): an edit saved in either is written to both. LAB_ARGS adds
# options, e.g. `make lab LAB_ARGS=--no-browser`; as root (a container), --allow-root.
LAB_DIR ?= notebooks
LAB_ARGS ?=
lab: $(KERNEL)
	$(BIN)/jupyter lab --ServerApp.root_dir=$(LAB_DIR) $$([ "$$(id -u)" = 0 ] && echo --allow-root) \
		$(LAB_ARGS)

clean:
	rm -rf book/_build $(VENDOR) build
