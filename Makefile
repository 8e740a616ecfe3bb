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
#   make test       lint, unit tests, book build (its execution compared with the stored
#                   notebooks), offline check, headless-Chromium test, PDF (if xelatex)
#   make nbval      nbval on the stored notebooks (one more execution of every chapter)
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

.PHONY: .venv venv assets book test lint unit nbval book-offline book-browser bench lock clean \
	notebooks determinism pdf book-pdf lab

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
$(KERNEL): $(STAMP) setup.py src/urr2rru/_ikkernel.c src/urr2rru/_kernels.c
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

lint: $(STAMP)
	$(BIN)/ruff check .

# The whole book as one PDF: Jupyter Book 1's LaTeX route (xelatex; book/_config.yml
# `latex:` and `sphinx.config.latex_*`, book/latex/, book/_ext/). It shares the Sphinx
# environment (book/_build/.doctrees) of `make book`: after it, nothing is read or
# executed again and the PDF shows the very outputs of the HTML build; alone, it
# executes the notebooks once. TeX stops at the first error instead of prompting.
# The PDF is then copied to the root of the HTML, whose footer links it.
pdf: $(KERNEL)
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

# After `make pdf` (and `make book`): pdftotext finds every caption, heading and
# erratum id; no undefined reference, lost glyph or TeX error (skipped without the
# PDF unless URR2RRU_REQUIRE_PDF=1).
book-pdf: $(KERNEL)
	$(BIN)/pytest tests/test_book_pdf.py

unit: $(KERNEL)
	$(call pytest_allow_empty,tests --ignore=tests/test_book_offline.py \
		--ignore=tests/test_book_browser.py --ignore=tests/test_book_determinism.py \
		--ignore=tests/test_explorer_browser.py --ignore=tests/test_book_pdf.py \
		--ignore=tests/test_figures_browser.py --ignore=tests/test_book_text.py \
		--ignore=tests/test_book_reader_browser.py)

# nbval compares fresh outputs with those stored in the .ipynb files (images
# are not compared; object addresses such as matplotlib's reprs are masked).
nbval: $(KERNEL)
	shopt -s nullglob; nbs=(notebooks/*.ipynb); \
	if [ $${#nbs[@]} -eq 0 ]; then echo "nbval: no notebooks"; exit 0; fi; \
	$(BIN)/pytest --nbval --nbval-current-env --nbval-sanitize-with tools/nbval_sanitize.cfg \
		-p no:cacheprovider "$${nbs[@]}"

# After `make book`: the HTML loads nothing from outside, the book's fresh execution of
# the chapters equals the stored notebooks (text and pixels), and no text is lost to
# math (no inline formula holds words: a stray `$` in prose).
book-offline: $(KERNEL)
	$(BIN)/pytest tests/test_book_offline.py tests/test_book_determinism.py \
		tests/test_book_text.py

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

# The built book in headless Chromium served on 127.0.0.1 (skipped without
# chromium unless URR2RRU_REQUIRE_BROWSER=1); screenshots in book/_build/screenshots.
book-browser: $(KERNEL)
	$(BIN)/pytest tests/test_book_browser.py tests/test_explorer_browser.py tests/test_figures_browser.py \
		tests/test_book_reader_browser.py

# The PDF is built when xelatex is there (or required: URR2RRU_REQUIRE_PDF=1).
# nbval is not part of it: book-offline's determinism test compares the book build's
# execution of every chapter with the stored notebooks (text and figure pixels), what
# nbval would check with one more execution of the whole book.
test: $(KERNEL)
	$(MAKE) lint
	$(MAKE) unit
	$(MAKE) book
	if command -v xelatex >/dev/null 2>&1 || [ "$${URR2RRU_REQUIRE_PDF:-0}" = 1 ]; then \
		$(MAKE) pdf; else echo "make test: no xelatex, no PDF"; fi
	$(MAKE) book-offline
	$(MAKE) book-browser
	$(MAKE) book-pdf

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
