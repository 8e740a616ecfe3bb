"""Fig. 9 interactive: the tool-tip workspace, rotatable in 3-D and in true aspect, coloured
by the joint-angle margin θ_Timax − max θ_Ti, with the reach-only set in grey.

The points are those of a :class:`urr2rru.workspace.WorkspaceResult` (``poses``, ``largest``:
what the static :func:`urr2rru.figures.workspace.figure9` draws), their tool tips
:func:`urr2rru.geometry.tool_tip`; at most ``max_points`` of each set (a random subset).
"""

from __future__ import annotations

import numpy as np

from ...geometry import tool_tip
from ...workspace import READING_LABELS
from ..numbering import interactive_label
from .display import LINE
from .display import MODEBAR_BAND
from .display import NARROW_AXES
from .display import VIRIDIS
from .display import InteractiveFigure
from .display import rounded
from .display import title

__all__ = ["figure9", "workspace_points"]

REACH_GREY = "#9aa3ad"


def workspace_points(result, variant="ends", rng=None, max_points=6000):
    """(tips (n, 3) [mm], margin (n,) [rad] or None for "reach") of at most ``max_points``
    poses of ``variant`` (a random subset, sorted, ``rng`` for reproducibility); the margin
    is θ_Timax − max θ_Ti of :attr:`WorkspaceResult.largest`."""
    rng = np.random.default_rng(0) if rng is None else rng
    b, g, z = result.poses(variant)
    if b.size > max_points:
        idx = np.sort(rng.choice(b.size, max_points, replace=False))
        b, g, z = b[idx], g[idx], z[idx]
    tips = tool_tip(result.design, b, g, z).reshape(-1, 3)
    if variant == "reach":
        return tips, None
    ib, ig, iz = (np.searchsorted(axis, v) for axis, v in
                  ((result.beta, b), (result.gamma, g), (result.z0, z)))
    largest = result.largest[variant][ib, ig, iz].astype(float)
    return tips, result.design.joint_limit - largest


def figure9(result, variant="ends", rng=None, max_points=6000):
    """Fig. 9, interactive: the tool tips of ``variant``'s workspace in 3-D (drag to turn,
    scroll to zoom), coloured by the joint-angle margin [°], the reach-only set (reach and
    singularity margin) in grey behind; Z down as in the paper. Hover gives the tip [mm]
    and the margin."""
    rng = np.random.default_rng(0) if rng is None else rng
    tips, margin = workspace_points(result, variant, rng, max_points)
    grey, _ = workspace_points(result, "reach", rng, max_points)
    tip_xyz = {c: rounded(tips[:, k], 1) for k, c in enumerate("xyz")}
    margin_title = "θ<sub>Timax</sub> − max<sub>i</sub> θ<sub>Ti</sub> [°]"
    data = [
        {"type": "scatter3d", "mode": "markers", "name": "reach + singularity only",
         **{c: rounded(grey[:, k], 1) for k, c in enumerate("xyz")},
         "marker": {"size": 1.5, "color": REACH_GREY, "opacity": 0.25},
         "hoverinfo": "skip"},
        {"type": "scatter3d", "mode": "markers", "name": READING_LABELS[variant], **tip_xyz,
         "marker": {"size": 2, "color": rounded(np.degrees(margin), 2), "colorscale": VIRIDIS,
                    "colorbar": {"title": {"text": margin_title, "side": "right"},
                                 "len": 0.8, "thickness": 14, "x": 1.0, "xanchor": "left"}},
         "hovertemplate": "X = %{x:.1f} mm<br>Y = %{y:.1f} mm<br>Z = %{z:.1f} mm<br>"
                          "margin to θ<sub>Timax</sub>: %{marker.color:.2f}°<extra></extra>"},
    ]
    text = (interactive_label("fig-workspace-figure9")
            + f": tool-tip workspace, H = {result.design.H:g} mm, {READING_LABELS[variant]}")
    scene = {"xaxis": {"title": {"text": "X [mm]"}},
             "yaxis": {"title": {"text": "Y [mm]"}, "nticks": 3},
             "zaxis": {"title": {"text": "Z [mm] (down)"}, "autorange": "reversed"},
             "aspectmode": "data",   # true aspect: the workspace is thin along Y
             "camera": {"eye": {"x": 1.9, "y": -1.9, "z": 1.1}}}
    height, top = 640, MODEBAR_BAND + LINE + 2 * LINE + 16
    layout = {
        "title": title(text), "margin": {"l": 0, "r": 90, "t": top, "b": 0},
        "legend": {"x": 0.01, "xanchor": "left", "y": 1 - (MODEBAR_BAND + LINE + 6) / height,
                   "yref": "container", "yanchor": "top", "itemsizing": "constant"},
        "scene": scene}
    n_height, n_top = 760, MODEBAR_BAND + 3 * LINE + 2 * LINE + 16
    narrow = {
        "title": title(text.replace(": ", ":<br>", 1).replace(" mm, ", " mm,<br>", 1)),
        "margin": {"l": 0, "r": 0, "t": n_top, "b": 70},
        "legend": {"y": 1 - (MODEBAR_BAND + 3 * LINE + 6) / n_height},
        # farther and a little to the side (the box with its tick labels and axis titles
        # fits the tall, narrow scene: WebGL text is clipped at the scene's edge)
        "scene": {"camera": {"eye": {"x": 3.9, "y": -4.1, "z": 2.1},
                             "center": {"x": 0.1, "y": 0.1, "z": -0.1}}, **NARROW_AXES}}
    narrow_data = [{}, {"marker": {"colorbar": {
        "orientation": "h", "x": 0.5, "xanchor": "center", "y": 0.0, "yanchor": "top",
        "len": 0.9, "thickness": 12, "title": {"side": "top"}}}}]
    return InteractiveFigure("fig9", data, layout, height=height,
                             narrow={"height": n_height, "layout": narrow, "data": narrow_data})
