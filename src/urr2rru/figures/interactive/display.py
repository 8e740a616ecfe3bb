"""The display object of an interactive figure, and the strict-JSON helpers of the specs.

An :class:`InteractiveFigure` holds a plotly spec (``data``, ``layout``, optional
``frames`` and ``config``) made only of dicts, lists, strings, bools, ints, floats and
None. Its ``_repr_mimebundle_`` gives

- ``text/html``: a ``<div>`` with a deterministic id (the figure's name), the spec in a
  ``<script type="application/json">`` and a ``<script type="module">`` that imports the
  book's ``../_static/plotly-loader.mjs`` (every chapter page sits in ``notebooks/``, one
  level below the root of the HTML) and calls ``Plotly.newPlot``;
- ``text/plain``: one line, what the PDF (whose LaTeX route does not take HTML) and a
  console show.

Nothing in the output depends on the run (no random id, no time): the book's execution
is compared with the stored notebooks.
"""

from __future__ import annotations

import html
import json
import math
import re

import numpy as np

__all__ = ["InteractiveFigure", "check_strict_json", "rounded"]

LOADER = "../_static/plotly-loader.mjs"
"""The loader's URL relative to a chapter page (notebooks/NAME.html -> _static/)."""

PLAIN_TEXT = "Interactive version: in the HTML book."
NO_SCRIPT = ("The interactive version of this figure needs JavaScript; the static figure above "
             "shows the same data.")

_NAME = re.compile(r"^[a-z][a-z0-9-]*$")


def rounded(values, digits):
    """A float array as nested lists rounded to ``digits`` decimals, NaN and ±inf as None
    (strict JSON has no NaN). Integers-valued results stay floats of the rounded value."""
    a = np.asarray(values, dtype=float)
    r = np.round(a, digits)
    out = np.where(np.isfinite(a), r, np.nan).tolist()

    def clean(v):
        if isinstance(v, list):
            return [clean(x) for x in v]
        return None if math.isnan(v) else (0.0 if v == 0 else v)  # no -0.0
    return clean(out)


def check_strict_json(spec):
    """``json.dumps(spec, allow_nan=False)``: raises ValueError on NaN or inf, TypeError on a
    value JSON does not know (a numpy scalar or array)."""
    return json.dumps(spec, allow_nan=False, ensure_ascii=False, separators=(",", ":"))


class InteractiveFigure:
    """A plotly spec that renders itself in the HTML book (see the module docstring).

    ``name`` (lower-case letters, digits, hyphens) makes the element ids
    ``urr-fig-<name>``; ``height`` is the drawing's height in CSS pixels.
    """

    def __init__(self, name, data, layout, frames=None, config=None, height=560,
                 text=PLAIN_TEXT):
        if not _NAME.match(name):
            raise ValueError(f"name must match {_NAME.pattern}, got {name!r}")
        self.name = name
        self.spec = {"data": data, "layout": layout, "frames": frames or [],
                     "config": {"responsive": True, "displaylogo": False, **(config or {})}}
        self.height = int(height)
        self.text = text
        check_strict_json(self.spec)

    @property
    def element_id(self):
        return f"urr-fig-{self.name}"

    def to_json(self):
        """The spec as strict, compact JSON, safe inside a <script> element ('<' escaped)."""
        return check_strict_json(self.spec).replace("<", "\\u003c")

    def to_html(self):
        div = self.element_id
        script = (
            f'import {{ loadPlotly }} from "{LOADER}";\n'
            f'const el = document.getElementById("{div}");\n'
            f'const spec = JSON.parse(document.getElementById("{div}-spec").textContent);\n'
            "loadPlotly().then((Plotly) => Plotly.newPlot(el, spec)).then(() => {\n"
            '  el.dataset.rendered = "true";\n'
            "}).catch((err) => {\n"
            '  el.dataset.rendered = "error";\n'
            '  el.textContent = "The interactive figure could not be drawn: " + err.message;\n'
            "  console.error(err);\n"
            "});")
        return (f'<div class="urr-interactive" id="{div}" data-rendered="false" '
                f'style="width:100%;height:{self.height}px"></div>\n'
                f'<script type="application/json" id="{div}-spec">{self.to_json()}</script>\n'
                f'<script type="module">\n{script}\n</script>\n'
                f'<noscript><p>{html.escape(NO_SCRIPT)}</p></noscript>')

    def _repr_mimebundle_(self, include=None, exclude=None):
        return {"text/html": self.to_html(), "text/plain": self.text}

    def __repr__(self):
        return f"InteractiveFigure({self.name!r}: {len(self.spec['data'])} traces, " \
               f"{len(self.spec['frames'])} frames)"


def height_slider(names, labels, prefix="z0 = ", suffix=" mm"):
    """A plotly slider whose steps animate to the frames ``names`` (one per height),
    labelled ``labels``; no transition (heatmaps are redrawn)."""
    animation = {"mode": "immediate", "frame": {"duration": 0, "redraw": True},
                 "transition": {"duration": 0}}
    return {"active": 0, "x": 0.0, "len": 1.0, "y": -0.08, "yanchor": "top", "pad": {"t": 30},
            "currentvalue": {"prefix": prefix, "suffix": suffix, "font": {"size": 13}},
            "steps": [{"label": label, "method": "animate", "args": [[name], animation]}
                      for name, label in zip(names, labels, strict=True)]}


VIRIDIS = "Viridis"
"""The colour scale of every map (matplotlib's viridis, as the static figures)."""
