"""The σ_min maps of §5, interactive: σ_min of G_n over β–γ with a z0 slider, the paper's
inputs and the actuated middle joints side by side.

The maps are slices of :func:`urr2rru.singularity.search_box`'s grids (``BoxSearch.sigma``,
what the static :func:`urr2rru.figures.singularity.sigma_slices` draws), every ``stride``-th
grid line in β and γ; the self-motion surface z0 = w*·cβ
(:func:`urr2rru.singularity.parallelogram_height`) is drawn dashed where it cuts the slice.
"""

from __future__ import annotations

import numpy as np

from ..numbering import interactive_label
from .display import VIRIDIS
from .display import InteractiveFigure
from .display import height_slider
from .display import rounded

__all__ = ["KEYS", "sigma_maps", "slice_indices"]

KEYS = ("G_paper", "G_actuated")
TITLES = {"G_paper": "σ<sub>min</sub> of G<sub>n</sub>, the paper's inputs",
          "G_actuated": "σ<sub>min</sub> of G<sub>n</sub>, the actuated middle joints"}


def slice_indices(search, count=13):
    """``count`` indices of the z0 axis of ``search``, evenly spread from its first to its
    last height (the slider's stops)."""
    return [int(k) for k in np.unique(np.round(np.linspace(0, search.z0.size - 1, count)))]


def _self_motion(search, k, w_star):
    """The lines β = ±arccos(z0/w*) across the γ range of the slice (empty above w*)."""
    g = [float(np.degrees(search.gamma[0])), float(np.degrees(search.gamma[-1]))]
    if w_star is None or search.z0[k] > w_star:
        return {"x": [], "y": []}
    b = round(float(np.degrees(np.arccos(search.z0[k] / w_star))), 3)
    return {"x": [*g, None, *g], "y": [b, b, None, -b, -b]}


def sigma_maps(search, self_motion_height=None, count=13, stride=2, keys=KEYS):
    """σ_min over (β, γ) of each of ``keys`` at ``count`` heights of ``search``'s grid
    (:func:`slice_indices`) with a slider; poses a branch cannot reach are blank (grey); one
    colour scale per key, shared by its heights (0 to the grid's largest σ_min, as the static
    maps); hover gives β, γ [°] and σ_min (4 significant decimals)."""
    indices = slice_indices(search, count)
    beta, gamma = search.beta[::stride], search.gamma[::stride]
    grids = {key: search.sigma[key][::stride, ::stride] for key in keys}
    frames = []
    for k in indices:
        data = [{"type": "heatmap", "z": rounded(grids[key][:, :, k], 4)} for key in keys]
        data.append({"type": "scatter", **_self_motion(search, k, self_motion_height)})
        frames.append({"name": f"z0={search.z0[k]:g}", "data": data,
                       "traces": list(range(len(keys) + 1))})
    x, y = rounded(np.degrees(gamma), 2), rounded(np.degrees(beta), 2)
    width = 1.0 / len(keys)
    dashed = "; dashed: z0 = w*·cβ" if self_motion_height is not None else ""
    data, layout = [], {
        "title": {"text": interactive_label("fig-singularity-sigma-paper",
                                            "fig-singularity-sigma-actuated")
                          + ": σ<sub>min</sub> maps of §5",
                  "font": {"size": 13}},
        "plot_bgcolor": "#dddddd", "margin": {"l": 60, "r": 20, "t": 100, "b": 40},
        "annotations": [], "showlegend": False,
        "sliders": [height_slider([f["name"] for f in frames],
                                  [f"{search.z0[k]:g}" for k in indices])]}
    for j, key in enumerate(keys):
        suffix = str(j + 1) if j else ""
        top = float(np.nanmax(search.sigma[key]))
        left, right = j * width + (0.08 if j else 0.0), (j + 1) * width - 0.12
        data.append({**frames[0]["data"][j], "x": x, "y": y, "xaxis": f"x{suffix}",
                     "yaxis": f"y{suffix}", "colorscale": VIRIDIS, "zmin": 0.0,
                     "zmax": round(top, 4), "name": TITLES[key],
                     "colorbar": {"x": right + 0.01, "len": 0.9, "thickness": 14,
                                  "title": {"text": "σ<sub>min</sub>", "side": "right"}},
                     "hovertemplate": "γ = %{x:.0f}°<br>β = %{y:.0f}°<br>σ<sub>min</sub> = %{z:.4f}"
                                      f"<extra>{key}</extra>"})
        layout[f"xaxis{suffix}"] = {"title": {"text": "γ [°]"}, "domain": [left, right],
                                    "constrain": "domain"}
        layout[f"yaxis{suffix}"] = {"title": {"text": "β [°]"}, "anchor": f"x{suffix}",
                                    "scaleanchor": f"x{suffix}"}
        layout["annotations"].append({
            "text": f"{TITLES[key]}<br>(grey: unreachable{dashed if j == 0 else ''})",
            "x": (left + right) / 2, "y": 1.0,
            "xref": "paper", "yref": "paper", "xanchor": "center", "yanchor": "bottom",
            "showarrow": False, "font": {"size": 12}})
    data.append({**frames[0]["data"][-1], "mode": "lines", "xaxis": "x", "yaxis": "y",
                 "name": "z0 = w*·cβ (self-motion)", "hoverinfo": "skip",
                 "line": {"color": "white", "dash": "dash", "width": 1.5}})
    return InteractiveFigure("sigma-maps", data, layout, frames, height=560)
