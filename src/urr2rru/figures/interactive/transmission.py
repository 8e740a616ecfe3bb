"""Fig. 10 interactive: the Γ atlas over β–γ with a z0 slider, both readings of Γ.

The maps are :func:`urr2rru.transmission.lti_atlas` (the function the static
:func:`urr2rru.figures.transmission.figure10` draws), one per height and reading; the
reader slides z0 and reads Γ at any (β, γ) by hovering.
"""

from __future__ import annotations

import numpy as np

from ...geometry import PAPER_DESIGN
from ...geometry import Design
from ...paper import transmission as paper_transmission
from ...transmission import READINGS
from ...transmission import good_transmission_share
from ...transmission import lti_atlas
from ...workspace import eq37_box
from ..numbering import interactive_label
from .display import VIRIDIS
from .display import InteractiveFigure
from .display import height_slider
from .display import rounded

__all__ = ["atlas_heights", "figure10"]

READING_TITLES = {"paper": "the paper's Γ (the minimum of every index)",
                  "best-combination": "Γ of the best lock combination"}
"""Each panel's title (two lines with its share: a panel is under half the figure wide)."""


def atlas_heights(design: Design = PAPER_DESIGN, count=13):
    """``count`` heights [mm] from the paper's z0 = 300 mm (§7.2) to eq 37's upper bound of
    z0, rounded to the mm: the slider's stops."""
    top = eq37_box(design)["z0"][1]
    return [float(z) for z in np.round(np.linspace(paper_transmission.LTI_Z0_PRINTED, top,
                                                   count))]


def _titles(z0, design, threshold):
    """Each panel's title with its share of Γ > threshold, from
    :func:`urr2rru.transmission.good_transmission_share` (the book's one home of that number:
    the 201 × 201 atlas, whatever the resolution drawn)."""
    return [{"text": f"{READING_TITLES[r]}<br>Γ > {threshold} on "
                     f"{100 * good_transmission_share(z0, design, threshold, reading=r):.1f} %",
             "x": 0.225 + 0.55 * k, "y": 1.0, "xref": "paper", "yref": "paper",
             "xanchor": "center", "yanchor": "bottom", "showarrow": False, "font": {"size": 12}}
            for k, r in enumerate(READINGS)]


def figure10(design: Design = PAPER_DESIGN, heights=None, n=51,
             threshold=paper_transmission.LTI_GOOD_PRINTED):
    """Fig. 10, interactive: Γ over −50° ≤ β, γ ≤ 50° (an n × n atlas) under both readings,
    side by side, at each of ``heights`` [mm] (default :func:`atlas_heights`) by a slider;
    unreachable poses blank; hover gives β, γ [°] and Γ (3 decimals). Each panel's title gives
    the share of Γ > ``threshold`` on the book's 201 × 201 atlas at that height."""
    heights = atlas_heights(design) if heights is None else [float(z) for z in heights]
    frames, first = [], None
    for z in heights:
        atlases, axes = {}, None
        for r in READINGS:
            beta, gamma, G = lti_atlas(z, design, n=n, reading=r)
            atlases[r], axes = G, (beta, gamma)
        data = [{"type": "heatmap", "z": rounded(G.T, 3)} for G in atlases.values()]
        name = f"z0={z:g}"
        frames.append({"name": name, "data": data, "traces": [0, 1],
                       "layout": {"annotations": _titles(z, design, threshold)}})
        if first is None:
            first = (axes, data, _titles(z, design, threshold))
    (beta, gamma), data0, titles0 = first
    x, y = rounded(np.degrees(beta), 2), rounded(np.degrees(gamma), 2)
    data = []
    for k, trace in enumerate(data0):
        data.append({**trace, "x": x, "y": y, "xaxis": f"x{k + 1 if k else ''}",
                     "yaxis": f"y{k + 1 if k else ''}", "colorscale": VIRIDIS, "zmin": 0.0,
                     "zmax": 1.0, "showscale": k == 1, "name": READING_TITLES[READINGS[k]],
                     "colorbar": {"title": {"text": "Γ", "side": "right"}, "len": 0.9},
                     "hovertemplate": "β = %{x:.1f}°<br>γ = %{y:.1f}°<br>Γ = %{z:.3f}"
                                      "<extra>" + READINGS[k] + "</extra>"})
    axis = {"title": {"text": "β [°]"}, "constrain": "domain"}
    layout = {
        "title": {"text": interactive_label("fig-transmission-figure10")
                          + ": LTI atlases Γ(β, γ)",
                  "font": {"size": 13}},
        "xaxis": {**axis, "domain": [0.0, 0.45]},
        "xaxis2": {**axis, "domain": [0.55, 1.0]},
        "yaxis": {"title": {"text": "γ [°]"}, "scaleanchor": "x"},
        "yaxis2": {"title": {"text": "γ [°]"}, "scaleanchor": "x2", "anchor": "x2"},
        "annotations": titles0, "margin": {"l": 60, "r": 20, "t": 100, "b": 40},
        "plot_bgcolor": "#dddddd",
        "sliders": [height_slider([f["name"] for f in frames], [f"{z:g}" for z in heights])],
    }
    return InteractiveFigure("fig10", data, layout, frames, height=600)
