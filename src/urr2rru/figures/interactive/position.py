"""Fig. 5 interactive: the mechanism at the forward-kinematics solution of each Table 1 row,
four rotatable 3-D views.

The drawings are the package's: the joints of :func:`urr2rru.position.inverse_kinematics`
at each row's consistent pose of :func:`urr2rru.position.examples.table2_analysis` (solid)
and, where it is reachable, at the pose printed in Table 2 (dashed), as the static
:func:`urr2rru.figures.position.figure5` draws them.
"""

from __future__ import annotations

import numpy as np

from ...formatting import signed
from ...geometry import BRANCHES
from ...geometry import PAPER_DESIGN
from ...geometry import Design
from ...geometry import base_points
from ...geometry import platform_origin
from ...geometry import tool_tip
from ...position import inverse_kinematics
from ..numbering import interactive_label
from ..style import COLORS
from .display import LINE
from .display import MODEBAR_BAND
from .display import NARROW_AXES
from .display import InteractiveFigure
from .display import rounded
from .display import title

__all__ = ["figure5", "mechanism_lines"]

_SQUARE = [0, 2, 1, 3, 0]  # B1, B3, B2, B4 (and A_i): the square's corners in order


def _polyline(*pieces):
    """Pieces of (k, 3) points joined into one line with None (a gap) between pieces."""
    out = {"x": [], "y": [], "z": []}
    for n, piece in enumerate(pieces):
        for c, column in zip("xyz", np.asarray(piece, dtype=float).T, strict=True):
            out[c] += ([None] if n else []) + rounded(column, 2)
    return out


def mechanism_lines(beta, gamma, z0, design: Design = PAPER_DESIGN, modes="out"):
    """The mechanism at one pose as polylines [mm]: ``base`` (the square B1B3B2B4),
    ``links`` (the platform square A1A3A2A4 and each branch B_i–elbow–A_i, gaps as None),
    ``tool`` (o to the tool tip D). Angles [rad]."""
    sol = inverse_kinematics(beta, gamma, z0, design, modes=modes)
    B, A = base_points(design), sol.platform
    branches = [np.stack([B[i], sol.elbows[i], A[i]]) for i in BRANCHES]
    tip = np.stack([platform_origin(beta, z0), tool_tip(design, beta, gamma, z0)])
    return {"base": _polyline(B[_SQUARE]), "links": _polyline(A[_SQUARE], *branches),
            "tool": _polyline(tip)}


def _axis(text):
    """A scene axis titled ``text``, its ticks and title as small as on a phone."""
    return {**NARROW_AXES["xaxis"], "title": {**NARROW_AXES["xaxis"]["title"], "text": text}}


def _traces(lines, scene, color, dash, name, legend):
    common = {"type": "scatter3d", "scene": scene, "legendgroup": name, "hoverinfo": "x+y+z"}
    return [{**common, **lines["links"], "mode": "lines+markers", "name": name,
             "showlegend": legend, "line": {"color": color, "width": 4, "dash": dash},
             "marker": {"size": 2.5, "color": color}},
            {**common, **lines["tool"], "mode": "lines", "name": f"tool ({name})",
             "showlegend": False, "line": {"color": COLORS["tool"], "width": 6, "dash": dash}}]


def figure5(rows, design: Design = PAPER_DESIGN):
    """Fig. 5, interactive: one 3-D view per Table 1 row (drag to turn, scroll to zoom), two
    by two (stacked on a phone); ``rows`` is
    :func:`urr2rru.position.examples.table2_analysis`'s output. Z down."""
    text = interactive_label("fig-position-figure5") + ": the four forward-kinematics solutions"
    count = len(rows)
    wide_h, wide_top = 900, MODEBAR_BAND + LINE + 40
    narrow_h, narrow_top = 430 * count + 120, MODEBAR_BAND + 2 * LINE + 64
    data = []
    layout = {"title": title(text), "margin": {"l": 0, "r": 0, "t": wide_top, "b": 0},
              "annotations": [],
              "legend": {"x": 0.01, "xanchor": "left", "y": 1 - (MODEBAR_BAND + LINE + 6) / wide_h,
                         "yref": "container", "yanchor": "top", "orientation": "h"}}
    narrow = {"title": title(text.replace(": ", ":<br>", 1)),
              "margin": {"l": 0, "r": 0, "t": narrow_top, "b": 0},
              "legend": {"orientation": "v",
                         "y": 1 - (MODEBAR_BAND + 2 * LINE + 6) / narrow_h}, "annotations": []}
    for k, row in enumerate(rows):
        scene = f"scene{k + 1 if k else ''}"
        x0, y0 = (k % 2) * 0.5, 0.5 if k < 2 else 0.0
        s = row.solutions[0]
        data += [{"type": "scatter3d", "scene": scene, "mode": "lines+markers", "name": "base",
                  **mechanism_lines(s.beta, s.gamma, s.z0, design)["base"],
                  "showlegend": k == 0, "legendgroup": "base",
                  "line": {"color": COLORS["base"], "width": 3},
                  "marker": {"size": 2.5, "color": COLORS["base"]}, "hoverinfo": "x+y+z"}]
        data += _traces(mechanism_lines(s.beta, s.gamma, s.z0, design), scene,
                        COLORS["consistent"], "solid", "consistent with Table 1", k == 0)
        b, g, z = row.printed_pose
        note = ""
        if max(row.printed_reach) <= 1:
            data += _traces(mechanism_lines(np.radians(b), np.radians(g), z, design), scene,
                            COLORS["printed"], "dash", "Table 2 as printed", k == 0)
        else:
            note = "<br>Table 2 pose unreachable: not drawn"
        # the camera far enough that the box, its tick labels and axis titles fit the scene
        # (WebGL text is clipped at the scene's edge), few and small ticks
        layout[scene] = {
            "domain": {"x": [x0 + 0.01, x0 + 0.49], "y": [y0, y0 + 0.42]},
            "xaxis": _axis("X [mm]"), "yaxis": _axis("Y [mm]"),
            "zaxis": {**_axis("Z [mm] (down)"), "autorange": "reversed"},
            "aspectmode": "data", "camera": {"eye": {"x": 1.75, "y": -2.35, "z": 0.8}}}
        label = (f"Table 1 row {row.row}: β = {signed(np.degrees(s.beta), 2)}°, "
                 f"γ = {signed(np.degrees(s.gamma), 2)}°,<br>z0 = {s.z0:.1f} mm{note}")
        layout["annotations"].append({
            "text": label, "x": x0 + 0.25, "y": y0 + 0.5, "xref": "paper", "yref": "paper",
            "xanchor": "center", "yanchor": "top", "showarrow": False, "font": {"size": 11}})
        # stacked: the row's label, then its view, one under the other
        top = 1 - k / count
        label_px = 3 * LINE + 8
        plot = narrow_h - narrow_top
        # on a phone the view is farther (the box and its tick labels and axis titles fit
        # inside the div: WebGL text is clipped at the scene's edge), with fewer, smaller ticks
        narrow[scene] = {"domain": {"x": [0.0, 1.0],
                                    "y": [top - 1 / count + 0.01, top - label_px / plot]},
                         "camera": {"eye": {"x": 1.9, "y": -2.55, "z": 0.9},
                                    "center": {"x": 0, "y": 0, "z": -0.12}},
                         **NARROW_AXES}
        narrow["annotations"].append({**layout["annotations"][-1], "x": 0.5, "y": top})
    return InteractiveFigure("fig5", data, layout, height=wide_h,
                             narrow={"height": narrow_h, "layout": narrow})
