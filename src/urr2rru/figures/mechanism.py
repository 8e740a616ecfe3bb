"""Figures of §1: the mechanism drawn from the model (Figs. 1, 2 and 4)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from ..formatting import signed
from ..geometry import BRANCHES
from ..geometry import PAPER_DESIGN
from ..geometry import Design
from ..geometry import base_points
from ..geometry import platform_origin
from ..geometry import rotation_matrix
from ..geometry import tool_tip
from ..position import inverse_kinematics
from .data import note
from .style import COLORS
from .style import MIN_FONT
from .style import WIDTH
from .style import arrow3d
from .style import setup_3d
from .style import use_style

__all__ = ["draw_mechanism", "figure_mechanism"]


def draw_mechanism(ax, beta, gamma, z0, design: Design = PAPER_DESIGN, modes="out",
                   color=None, linestyle="-", label=None, alpha=1.0, show_base=True):
    """Draw the mechanism at one pose on a 3-D axis (base, platform, branches, tool).

    Z points down in the paper's frame; the axis is inverted so the picture
    shows the platform hanging below the base. Returns the InverseSolution.
    """
    sol = inverse_kinematics(beta, gamma, z0, design, modes=modes)
    color = color or COLORS["consistent"]
    B = base_points(design)
    if show_base:
        sq = B[[0, 2, 1, 3, 0]]
        ax.plot(sq[:, 0], sq[:, 1], sq[:, 2], color=COLORS["base"], lw=1.2)
        note(ax, "base B1 B3 B2 B4 [mm]", *sq.T)
        ax.scatter(B[:, 0], B[:, 1], B[:, 2], color=COLORS["base"], s=8)
        note(ax, "base joints B1..B4 [mm]", *B.T)
    A = sol.platform
    sq = A[[0, 2, 1, 3, 0]]
    ax.plot(sq[:, 0], sq[:, 1], sq[:, 2], color=color, lw=1.6, ls=linestyle, alpha=alpha,
            label=label)
    what = f" ({label})" if label else ""
    note(ax, f"platform A1 A3 A2 A4{what} [mm]", *sq.T)
    for i in BRANCHES:
        pts = np.stack([B[i], sol.elbows[i], A[i]])
        ax.plot(pts[:, 0], pts[:, 1], pts[:, 2], color=color, lw=1.0, ls=linestyle, alpha=alpha)
        note(ax, f"branch {i + 1}: B{i + 1}, elbow, A{i + 1}{what} [mm]", *pts.T)
        ax.scatter(*sol.elbows[i], color=color, s=10, alpha=alpha)
        note(ax, f"elbow {i + 1}{what} [mm]", *sol.elbows[i])
    o = platform_origin(beta, z0)
    tip = tool_tip(design, beta, gamma, z0)
    ax.plot([o[0], tip[0]], [o[1], tip[1]], [o[2], tip[2]], color=COLORS["tool"], lw=2.0,
            ls=linestyle, alpha=alpha)
    note(ax, f"tool o to D{what} [mm]", [o[0], tip[0]], [o[1], tip[1]], [o[2], tip[2]])
    return sol


EXAMPLE_POSE = (float(np.radians(10.0)), float(np.radians(-15.0)), 560.0)
"""The pose the mechanism is drawn at on the landing page (β, γ [rad], z0 [mm])."""


def figure_mechanism(beta=EXAMPLE_POSE[0], gamma=EXAMPLE_POSE[1], z0=EXAMPLE_POSE[2],
                     design: Design = PAPER_DESIGN):
    """Figs. 1, 2 and 4 redrawn from the model: the mechanism at a pose, the fixed
    frame O-XYZ (Z down), the moving frame o-uvw, the joints B_i, A_i and the elbows,
    with each branch's input angle. Returns the Figure."""
    use_style()
    fig = plt.figure(figsize=(WIDTH, 6.6))
    ax = fig.add_subplot(projection="3d")
    sol = draw_mechanism(ax, beta, gamma, z0, design, label="links (elbows: actuated joints)")
    B = base_points(design)
    for i in BRANCHES:
        ax.text(*(B[i] * 1.12 + [0, 0, -25]), f"B{i + 1}", color=COLORS["base"], fontsize=MIN_FONT)
        ax.text(*(sol.platform[i] + [0, 0, 35]), f"A{i + 1}", color=COLORS["consistent"],
                fontsize=MIN_FONT)
        theta = np.degrees(sol.theta[i])
        name = ("13", "23", "32", "42")[i]
        ax.text(*(sol.elbows[i] + [0, 0, -30]), rf"$\theta_{{{name}}}$ = {signed(theta, 1)}°",
                fontsize=MIN_FONT,
                color="#333333")
    a = 0.45 * design.e2
    for k, name in enumerate("XYZ"):
        arrow3d(ax, (0, 0, 0), a * np.eye(3)[k], "#222222", name)
    R = rotation_matrix(beta, gamma)
    o = platform_origin(beta, z0)
    for k, name in enumerate("uvw"):
        arrow3d(ax, o, 0.8 * design.e1 * R[:, k], COLORS["platform"], name)
    ax.text(0, 0, -40, "O", fontsize=MIN_FONT)
    ax.text(*(o + [0, 0, -40]), "o", fontsize=MIN_FONT, color=COLORS["platform"])
    setup_3d(ax, design)
    ax.legend(loc="upper left")
    ax.set_title("Figs. 1, 2, 4 (redrawn from the model): 2URR-2RRU at β = "
                 f"{signed(np.degrees(beta))}°, γ = {signed(np.degrees(gamma))}°, "
                 f"$z_0$ = {z0:.0f} mm",
                 fontsize=10)
    fig.tight_layout()
    return fig
