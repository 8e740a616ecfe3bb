"""Fig. 9 interactive: the tool-tip workspace, rotatable in 3-D, coloured by the joint-angle
margin θ_Timax − max θ_Ti, with the reach-only set in grey.

The points are those of a :class:`urr2rru.workspace.WorkspaceResult` (``poses``, ``largest``:
what the static :func:`urr2rru.figures.workspace.figure9` draws), their tool tips
:func:`urr2rru.geometry.tool_tip`; at most ``max_points`` of each set (a random subset).
"""

from __future__ import annotations

import numpy as np

from ...geometry import tool_tip
from ...workspace import READING_LABELS
from ..numbering import interactive_label
from .display import VIRIDIS
from .display import InteractiveFigure
from .display import rounded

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
    data = [
        {"type": "scatter3d", "mode": "markers", "name": "reach + singularity only",
         **{c: rounded(grey[:, k], 1) for k, c in enumerate("xyz")},
         "marker": {"size": 1.5, "color": REACH_GREY, "opacity": 0.25},
         "hoverinfo": "skip"},
        {"type": "scatter3d", "mode": "markers", "name": READING_LABELS[variant], **tip_xyz,
         "marker": {"size": 2, "color": rounded(np.degrees(margin), 2), "colorscale": VIRIDIS,
                    "colorbar": {"title": {"text": "θ_Timax − max θ_Ti [°]", "side": "right"},
                                 "len": 0.7, "thickness": 14}},
         "hovertemplate": "X = %{x:.1f} mm<br>Y = %{y:.1f} mm<br>Z = %{z:.1f} mm<br>"
                          "margin = %{marker.color:.2f}°<extra></extra>"},
    ]
    layout = {
        "title": {"text": interactive_label("fig-workspace-figure9")
                          + f": tool-tip workspace, H = {result.design.H:g} mm, "
                          f"{READING_LABELS[variant]}",
                  "font": {"size": 13}},
        "margin": {"l": 0, "r": 0, "t": 60, "b": 0},
        "legend": {"x": 0.0, "y": 0.98, "itemsizing": "constant"},
        "scene": {"xaxis": {"title": {"text": "X [mm]"}},
                  "yaxis": {"title": {"text": "Y [mm]"}},
                  "zaxis": {"title": {"text": "Z [mm] (down)"}, "autorange": "reversed"},
                  "aspectmode": "cube",
                  "camera": {"eye": {"x": 1.4, "y": -1.6, "z": 1.0}}},
    }
    return InteractiveFigure("fig9", data, layout, height=640)
