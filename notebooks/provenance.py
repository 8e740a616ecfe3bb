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
# # Provenance and citation
#
# What this build of the book was made from. The commit and the execution time
# change from build to build (and are the only outputs the notebook tests mask);
# the locked versions come from `environment.lock`, which `make book` installs
# with `pip install --require-hashes`.

# %% tags=["hide-input"]
import sys

import pandas as pd

from urr2rru.tables import frame_table

sys.path.insert(0, "../tools")  # the book's own code (reads the repository)
from bookdata import provenance

info = provenance()
print(f"urr2rru {info['urr2rru']}")
print(f"commit: {info['git_commit']}{' (uncommitted changes)' if info['git_dirty'] else ''}")
print(f"executed: {info['executed_utc']}")
print(f"python {info['python']}")
print(f"batch IK kernel: {info['batch_ik_kernel']}")

# %% tags=["hide-input"]
frame_table(pd.DataFrame(sorted(info["locked"].items()),
                         columns=["package", "locked version"]))

# %% [markdown]
# ## Citation
#
# The paper: WANG Zhong-lin, ZHANG Ning-bin. *Kinematics and performance analysis
# of redundantly-actuated parallel mechanism 2URR-2RRU*. Journal of Mechanical &
# Electrical Engineering (机电工程), 2018, 35(1): 1–9.
# DOI [10.3969/j.issn.1001-4551.2018.01.001](https://doi.org/10.3969/j.issn.1001-4551.2018.01.001)
# (its own "cite as" line says 2017: the erratum below).
#
# This companion: see `CITATION.cff` at the root of the repository. Its results rest on
# numpy {cite:p}`harris2020numpy`, scipy {cite:p}`virtanen2020scipy`, sympy
# {cite:p}`meurer2017sympy` and matplotlib {cite:p}`hunter2007matplotlib`; the book is
# built with Jupyter Book {cite:p}`jupyterbook`. Every source the chapters cite is on the
# [References](../book/references.md) page.

# %% tags=["hide-input"]
from IPython.display import Markdown

from urr2rru.errata import render as errata_render

Markdown(errata_render.markdown(sections=["front matter"]))
