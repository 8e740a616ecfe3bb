"""The display object of an interactive figure, and the strict-JSON helpers of the specs.

An :class:`InteractiveFigure` holds a plotly spec (``data``, ``layout``, optional
``frames`` and ``config``) made only of dicts, lists, strings, bools, ints, floats and
None. Its ``_repr_mimebundle_`` gives

- ``text/html``: a ``<div>`` with a deterministic id (the figure's name), the spec in a
  ``<script type="application/json">`` and a ``<script type="module">`` that imports the
  book's ``../_static/interactive-figures.mjs`` (every chapter page sits in ``notebooks/``,
  one level below the root of the HTML; the module loads the book's plotly.js) and calls
  its ``drawFigure``, which draws the spec with ``Plotly.react`` and, on a screen narrower
  than :data:`NARROW_WIDTH`, with the spec's ``narrow`` layout (panels stacked);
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

LOADER = "../_static/interactive-figures.mjs"
"""The drawing module's URL relative to a chapter page (notebooks/NAME.html -> _static/);
book/theme/interactive-figures.mjs, which imports _static/plotly-loader.mjs."""

NARROW_WIDTH = 640
"""Under this width [CSS px] of its box a figure is drawn in its ``narrow`` layout."""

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
    ``urr-fig-<name>``; ``height`` is the drawing's height in CSS pixels. ``narrow``, if
    given, is the layout on a box narrower than :data:`NARROW_WIDTH`: ``{"height": px,
    "layout": {...}, "data": [{...} per trace]}``, merged into the layout and into each
    trace (objects key by key; lists and values replaced) by the book's drawing module.
    A frame's ``layout`` should only set annotation texts (plotly merges a frame's
    annotations into the layout's by index), so that both layouts keep their positions.
    """

    def __init__(self, name, data, layout, frames=None, config=None, height=560,
                 text=PLAIN_TEXT, narrow=None):
        if not _NAME.match(name):
            raise ValueError(f"name must match {_NAME.pattern}, got {name!r}")
        self.name = name
        self.height = int(height)
        self.spec = {"data": data, "layout": layout, "frames": frames or [],
                     "config": {"responsive": True, "displaylogo": False, **(config or {})},
                     "height": self.height}
        if narrow is not None:
            if len(narrow.get("data", [])) > len(data):
                raise ValueError("narrow['data'] has more entries than the figure has traces")
            self.spec["narrow"] = {"width": NARROW_WIDTH, **narrow}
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
        script = (f'import {{ drawFigure }} from "{LOADER}";\n'
                  f'drawFigure("{div}");')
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
    # no transition of the knob: it is at its step when the step's frame is drawn
    return {"active": 0, "x": 0.0, "len": 1.0, "y": -0.08, "yanchor": "top", "pad": {"t": 30},
            "transition": {"duration": 0},
            "currentvalue": {"prefix": prefix, "suffix": suffix, "font": {"size": 13}},
            "steps": [{"label": label, "method": "animate", "args": [[name], animation]}
                      for name, label in zip(names, labels, strict=True)]}


VIRIDIS = "Viridis"
"""The colour scale of every map (matplotlib's viridis, as the static figures)."""


MODEBAR_BAND = 36
"""Height [px] of the band at the top of a drawing that plotly's modebar may cover: every
figure's title starts below it."""

LINE = 17
"""Height [px] of a line of the figures' 12–13 px text."""

_NARROW_AXIS = {"nticks": 4, "tickfont": {"size": 10}, "title": {"font": {"size": 11}}}
NARROW_AXES = {"xaxis": _NARROW_AXIS, "yaxis": _NARROW_AXIS, "zaxis": _NARROW_AXIS}
"""The axes of a 3-D scene on a phone: at most 4 ticks, 10 px tick labels, 11 px titles
(with a camera farther away, they fit inside the scene, whose edge clips WebGL text)."""


def title(text, size=13):
    """A figure title under the modebar's band (left-aligned, ``<br>`` for more lines;
    plotly anchors a title of n lines (n − 1)/2 lines above its top: the pad makes up)."""
    lines = text.count("<br>") + 1
    return {"text": text, "font": {"size": size}, "x": 0.01, "xanchor": "left",
            "xref": "container", "y": 1.0, "yref": "container", "yanchor": "top",
            "pad": {"t": MODEBAR_BAND + round((lines - 1) * 0.5 * LINE)}}


def paper_y(px, height, margin_top, margin_bottom):
    """The paper coordinate (0 at the plot area's bottom, 1 at its top) of the point ``px``
    pixels below the top of a drawing ``height`` pixels tall with those margins."""
    return (height - margin_bottom - px) / (height - margin_top - margin_bottom)


def panel_title(text, x, y, **extra):
    """An annotation above a panel (its text centred at paper ``x``, bottom at ``y``)."""
    return {"text": text, "x": x, "y": y, "xref": "paper", "yref": "paper",
            "xanchor": "center", "yanchor": "bottom", "showarrow": False,
            "font": {"size": 12}, **extra}


def empty_note(x=0.5, y=0.5):
    """The annotation a frame shows when nothing on it can be drawn (hidden by default;
    a frame sets its ``text`` and ``visible``)."""
    return {"text": "", "visible": False, "x": x, "y": y, "xref": "paper", "yref": "paper",
            "xanchor": "center", "yanchor": "middle", "showarrow": False,
            "font": {"size": 13, "color": "#222222"}, "bgcolor": "rgba(255,255,255,0.9)",
            "bordercolor": "#555555", "borderwidth": 1, "borderpad": 6}


def colour_holder(axis="coloraxis"):
    """A trace that draws nothing but keeps the colour bar of ``axis`` when every map of a
    frame is empty (plotly drops the colour bar of a colour axis whose traces are all
    null)."""
    return {"type": "scatter", "mode": "markers", "x": [None, None], "y": [None, None],
            "marker": {"color": [0.0, 1.0], "coloraxis": axis, "size": 1},
            "hoverinfo": "skip", "showlegend": False, "name": "colour scale"}


def contour_lines(x, y, z, level):
    """The polylines of ``z`` (indexed [iy, ix], NaN where undefined) at ``level`` over the
    grid ``x`` (nx,), ``y`` (ny,), as ``{"x": [...], "y": [...]}`` with None between lines
    (contourpy, matplotlib's contour engine)."""
    import contourpy
    z = np.ma.masked_invalid(np.asarray(z, dtype=float))
    out = {"x": [], "y": []}
    if z.count() == 0:
        return out
    for line in contourpy.contour_generator(np.asarray(x, float), np.asarray(y, float),
                                            z).lines(level):
        if out["x"]:
            out["x"].append(None)
            out["y"].append(None)
        out["x"] += rounded(line[:, 0], 2)
        out["y"] += rounded(line[:, 1], 2)
    return out


PAIRED = {"wide": {"height": 550, "top": 120, "bottom": 130, "left": 60, "right": 90},
          "narrow": {"height": 1140, "top": 180, "bottom": 200, "left": 50, "right": 14}}
"""Height and margins [px] of the two layouts of a pair of maps with a slider: the title,
a key and the panels' titles above the plot area, the slider below; wide: the panels side
by side, the colour bar at the right; narrow: stacked, the colour bar across the bottom."""


def paired_maps_layouts(text, titles, key, axis_titles, ranges, colour_title, colour_range,
                        slider, note):
    """The wide and the narrow layout (each with its ``height``) of two maps (traces on
    axes x, y and x2, y2) sharing one colour axis, in true aspect, with fixed axis ranges
    (``ranges``: (x, y) limits), whatever a slider step draws.

    Annotations: the panels' ``titles`` (anchored to each plot's own box), the ``key`` (a
    pair: one line above them; at most three lines, ``<br>`` between, on a phone), then
    ``note`` (:func:`empty_note`'s, as the first frame sets it): a frame's layout sets
    ``[{text}, {text}, {}, {text, visible}]``."""
    out = []
    for kind in ("wide", "narrow"):
        box = PAIRED[kind]
        h, t, b = box["height"], box["top"], box["bottom"]
        wide = kind == "wide"
        half = (70 + 2 * LINE) / (h - t - b) / 2
        domains = ([((0.0, 0.44), (0.0, 1.0)), ((0.56, 1.0), (0.0, 1.0))] if wide else
                   [((0.0, 1.0), (0.5 + half, 1.0)), ((0.0, 1.0), (0.0, 0.5 - half))])
        colourbar = ({"title": {"text": colour_title, "side": "right"}, "len": 0.8,
                      "thickness": 14, "x": 1.03, "xpad": 0, "y": 0.5} if wide else
                     {"title": {"text": colour_title, "side": "top"}, "orientation": "h",
                      "thickness": 12, "len": 1.0, "x": 0.5, "y": paper_y(h - b + 62, h, t, b),
                      "yanchor": "top"})
        layout = {
            "height": h, "title": title(text if wide else text.replace(": ", ":<br>", 1)),
            "margin": {"l": box["left"], "r": box["right"], "t": t, "b": b},
            "plot_bgcolor": "#dddddd", "showlegend": False,
            "annotations": [],
            "coloraxis": {"colorscale": VIRIDIS, "cmin": colour_range[0],
                          "cmax": colour_range[1], "colorbar": colourbar},
            "sliders": [{**slider, "y": paper_y(h - b + (50 if wide else 118), h, t, b),
                         **({} if wide else {"font": {"size": 10}})}]}
        for k, ((x0, x1), (y0, y1)) in enumerate(domains):
            s = str(k + 1) if k else ""
            axis = {"constrain": "domain", "autorange": False, "zeroline": False}
            layout[f"xaxis{s}"] = {**axis, "title": {"text": axis_titles[0]},
                                   "range": list(ranges[0]), "domain": [x0, x1],
                                   "anchor": f"y{s}"}
            layout[f"yaxis{s}"] = {**axis, "title": {"text": axis_titles[1]},
                                   "range": list(ranges[1]), "domain": [y0, y1],
                                   "anchor": f"x{s}", "scaleanchor": f"x{s}",
                                   "constraintoward": "bottom"}
            layout["annotations"].append(panel_title(titles[k], 0.5, 1.0, xref=f"x{s} domain",
                                                     yref=f"y{s} domain"))
        layout["annotations"].append(panel_title(
            key[0] if wide else key[1], 0.0,
            paper_y(MODEBAR_BAND + (1 if wide else 2) * LINE + 10, h, t, b),
            xanchor="left", yanchor="top", align="left"))
        # the note over both panels side by side; over the upper one when stacked (the
        # middle of the paper is then the gap that holds the lower one's title)
        layout["annotations"].append({**empty_note(), **note,
                                      **({} if wide else {"xref": "x domain",
                                                          "yref": "y domain"})})
        out.append(layout)
    return out
