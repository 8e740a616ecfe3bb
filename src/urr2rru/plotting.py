"""Figures of the book, in one style (matplotlib).

Every function returns the matplotlib Figure it drew; captions name the
paper's figure number. Lengths in millimetres, angles in degrees on axes.
"""

from __future__ import annotations

import numpy as np

from .geometry import PAPER_DESIGN, Design, base_points, platform_origin, tool_tip
from .position import inverse_kinematics

__all__ = ["STYLE", "use_style", "draw_mechanism", "figure5"]

STYLE = {
    "figure.dpi": 110,
    "savefig.dpi": 110,
    "font.size": 9,
    "axes.titlesize": 10,
    "axes.labelsize": 9,
    "legend.fontsize": 8,
    "axes.grid": True,
    "grid.alpha": 0.3,
}
"""The rcParams every figure of the book uses."""

COLORS = {"consistent": "#1f5fa8", "printed": "#d1495b", "base": "#555555",
          "platform": "#2a9d8f", "tool": "#e9a03b"}


def use_style():
    """Apply the book's matplotlib style (rcParams) for the current session."""
    import matplotlib as mpl
    mpl.rcParams.update(STYLE)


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
        ax.scatter(B[:, 0], B[:, 1], B[:, 2], color=COLORS["base"], s=8)
    A = sol.platform
    sq = A[[0, 2, 1, 3, 0]]
    ax.plot(sq[:, 0], sq[:, 1], sq[:, 2], color=color, lw=1.6, ls=linestyle, alpha=alpha,
            label=label)
    for i in range(4):
        pts = np.stack([B[i], sol.elbows[i], A[i]])
        ax.plot(pts[:, 0], pts[:, 1], pts[:, 2], color=color, lw=1.0, ls=linestyle, alpha=alpha)
        ax.scatter(*sol.elbows[i], color=color, s=10, alpha=alpha)
    o = platform_origin(beta, z0)
    tip = tool_tip(design, beta, gamma, z0)
    ax.plot([o[0], tip[0]], [o[1], tip[1]], [o[2], tip[2]], color=COLORS["tool"], lw=2.0,
            ls=linestyle, alpha=alpha)
    return sol


def _setup_3d(ax, design):
    r = design.e2 + 0.6 * design.l
    ax.set_xlim(-r, r)
    ax.set_ylim(-r, r)
    ax.set_zlim(2 * design.l + design.H, 0)  # Z down
    ax.set_xlabel("X [mm]")
    ax.set_ylabel("Y [mm]")
    ax.set_zlabel("Z [mm] (down)")
    ax.view_init(elev=18, azim=-60)


def figure5(rows, design: Design = PAPER_DESIGN):
    """Fig. 5: the mechanism at the forward solution of each Table 1 row.

    ``rows`` is :func:`urr2rru.tables.table2_analysis`'s output. Each panel draws
    the consistent pose (solid) and, where it is reachable, the pose printed in
    Table 2 (dashed); an unreachable printed pose is stated in the panel.
    """
    import matplotlib.pyplot as plt
    use_style()
    fig = plt.figure(figsize=(10, 8.6))
    for k, r in enumerate(rows):
        ax = fig.add_subplot(2, 2, k + 1, projection="3d")
        s = r.solutions[0]
        draw_mechanism(ax, s.beta, s.gamma, s.z0, design, label="consistent with Table 1")
        b, g, z = r.printed_pose
        note = ""
        if max(r.printed_reach) <= 1:
            draw_mechanism(ax, np.radians(b), np.radians(g), z, design,
                           color=COLORS["printed"], linestyle="--", alpha=0.8,
                           label="Table 2 as printed", show_base=False)
        else:
            note = "\nTable 2 pose unreachable: not drawn"
        _setup_3d(ax, design)
        ax.set_title(f"Table 1 row {r.row}: β = {np.degrees(s.beta):.2f}°, "
                     f"γ = {np.degrees(s.gamma):.2f}°, z0 = {s.z0:.1f} mm{note}", fontsize=8.5)
        if k == 0:
            ax.legend(loc="upper left", bbox_to_anchor=(0.0, 1.02))
    fig.suptitle("Fig. 5 (recomputed): the four forward-kinematics solutions — "
                 "urr2rru.plotting.figure5", fontsize=10)
    fig.tight_layout()
    return fig


def _arrow3d(ax, origin, vector, color, label=None, lw=1.6):
    ax.quiver(*origin, *vector, color=color, lw=lw, arrow_length_ratio=0.15)
    if label:
        tip = np.asarray(origin) + 1.12 * np.asarray(vector)
        ax.text(*tip, label, color=color, fontsize=9, ha="center", va="center")


def figure_mechanism(beta=np.radians(10.0), gamma=np.radians(-15.0), z0=560.0,
                     design: Design = PAPER_DESIGN):
    """Figs. 1, 2 and 4 redrawn from the model: the mechanism at a pose, the fixed
    frame O-XYZ (Z down), the moving frame o-uvw, the joints B_i, A_i and the elbows,
    with each branch's input angle. Returns the Figure."""
    import matplotlib.pyplot as plt

    from .geometry import rotation_matrix
    use_style()
    fig = plt.figure(figsize=(8.5, 7.0))
    ax = fig.add_subplot(projection="3d")
    sol = draw_mechanism(ax, beta, gamma, z0, design, label="links (elbows: actuated joints)")
    B = base_points(design)
    for i in range(4):
        ax.text(*(B[i] * 1.12 + [0, 0, -25]), f"B{i + 1}", color=COLORS["base"], fontsize=9)
        ax.text(*(sol.platform[i] + [0, 0, 35]), f"A{i + 1}", color=COLORS["consistent"],
                fontsize=9)
        theta = np.degrees(sol.theta[i])
        name = ("θ13", "θ23", "θ32", "θ42")[i]
        ax.text(*(sol.elbows[i] + [0, 0, -30]), f"{name} = {theta:.1f}°", fontsize=7.5,
                color="#333333")
    a = 0.45 * design.e2
    for k, name in enumerate("XYZ"):
        _arrow3d(ax, (0, 0, 0), a * np.eye(3)[k], "#222222", name)
    R = rotation_matrix(beta, gamma)
    o = platform_origin(beta, z0)
    for k, name in enumerate("uvw"):
        _arrow3d(ax, o, 0.8 * design.e1 * R[:, k], COLORS["platform"], name)
    ax.text(0, 0, -40, "O", fontsize=9)
    ax.text(*(o + [0, 0, -40]), "o", fontsize=9, color=COLORS["platform"])
    _setup_3d(ax, design)
    ax.legend(loc="upper left")
    ax.set_title("Figs. 1, 2, 4 (redrawn from the model): 2URR-2RRU at β = "
                 f"{np.degrees(beta):.0f}°, γ = {np.degrees(gamma):.0f}°, z0 = {z0:.0f} mm — "
                 "urr2rru.plotting.figure_mechanism", fontsize=9)
    fig.tight_layout()
    return fig
