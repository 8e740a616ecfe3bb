"""Figures of the book, in one style (matplotlib).

Every function returns the matplotlib Figure it drew; captions name the
paper's figure number. Lengths in millimetres, angles in degrees on axes.
"""

from __future__ import annotations

import numpy as np

from . import screws as sc
from . import workspace as W
from .geometry import (PAPER_DESIGN, Design, base_points, platform_origin, rotation_matrix,
                       tool_tip)
from .mobility import (branch_constraint_wrenches, branch_frames, branch_joint_twists,
                       to_branch_frames)
from .position import inverse_kinematics

__all__ = ["STYLE", "COLORS", "use_style", "draw_mechanism", "figure5", "figure_mechanism",
           "figure10"]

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


def _credited(title, name):
    """A title that names the function that drew the figure (once)."""
    credit = f"urr2rru.plotting.{name}"
    return title if credit in title else f"{title} — {credit}"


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


def figure10(atlases, threshold=0.7):
    """Fig. 10: Γ atlases over β–γ, one panel per (z0, reading), contour at ``threshold``.

    ``atlases`` is a list of dicts with keys ``z0``, ``reading``, ``beta``, ``gamma``
    [rad] and ``Gamma`` (from :func:`urr2rru.transmission.lti_atlas`). Unreachable
    poses are left blank.
    """
    import matplotlib.pyplot as plt
    use_style()
    n = len(atlases)
    cols = min(n, 3)
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.8 * rows), squeeze=False,
                             constrained_layout=True)
    levels = np.linspace(0, 1, 21)
    for ax, a in zip(axes.flat, atlases):
        B, G = np.degrees(a["beta"]), np.degrees(a["gamma"])
        cs = ax.contourf(B, G, a["Gamma"].T, levels=levels, cmap="viridis")
        if np.nanmax(a["Gamma"]) > threshold:
            ax.contour(B, G, a["Gamma"].T, levels=[threshold], colors="white", linewidths=1.5)
        ok = np.isfinite(a["Gamma"])
        share = np.mean(a["Gamma"][ok] > threshold) if ok.any() else 0.0
        ax.set_title(f"z0 = {a['z0']:.0f} mm, {a['reading']}: Γ > {threshold} on "
                     f"{100 * share:.1f} %", fontsize=8.5)
        ax.set_xlabel("β [°]")
        ax.set_ylabel("γ [°]")
        ax.set_aspect("equal")
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    fig.colorbar(cs, ax=axes, label="Γ (local transmission index)", shrink=0.8)
    fig.suptitle(f"Fig. 10 (recomputed): LTI atlases, white contour Γ = {threshold} — "
                 "urr2rru.plotting.figure10", fontsize=10)
    return fig


# --- mobility --------------------------------------------------------------

_TWIST_COLOR = COLORS["consistent"]
_WRENCH_COLOR = COLORS["printed"]


def _centre_on_axis(point, direction, anchor):
    return point + direction * np.dot(anchor - point, direction)


def draw_branch1_screws(ax, beta, gamma, z0, design: Design = PAPER_DESIGN, frame="branch",
                        half_length=None):
    """Draw branch 1 (B1, elbow E1, A1), the axes of its joint twists $11…$14 and its
    constraint wrenches (force lines solid with an arrow, couples as double arrows at B1)
    on a 3-D axis, in the branch frame B1-x1y1z1 (``frame='branch'``) or the fixed frame.
    Returns the constraint wrenches drawn (2, 6) in that frame."""
    if frame not in ("branch", "fixed"):
        raise ValueError("frame must be 'branch' or 'fixed'")
    T = branch_joint_twists(beta, gamma, z0, design)
    W = branch_constraint_wrenches(T, design)
    sol = inverse_kinematics(beta, gamma, z0, design)
    R, p = branch_frames(beta, design)
    B1 = np.array([0.0, -design.e2, 0.0])
    pts = np.stack([B1, sol.elbows[0], sol.platform[0]])
    # canonical constraint basis in the branch frame (force through B1, couple)
    canonical = sc.reduced_row_echelon(to_branch_frames(W, beta, design)[0], design.l)
    canonical = canonical[np.argsort(sc.screw_axis(canonical)[3], kind="stable")]  # couple first
    if frame == "branch":
        T = to_branch_frames(T, beta, design)
        pts = (pts - p[0]) @ R[0]  # fixed -> branch 1 coordinates
    else:
        canonical = sc.transform_wrench(R[0], p[0], canonical)
    half = half_length or 0.45 * design.l
    ax.plot(*pts.T, color=COLORS["base"], lw=2.5, marker="o", ms=4, label="branch 1 links")
    anchors = [pts[0], pts[0], pts[1], pts[2]]
    for k in range(4):
        d, q, _, _ = sc.screw_axis(T[0, k])
        c = _centre_on_axis(q, d, anchors[k])
        seg = np.stack([c - half * d, c + half * d])
        ax.plot(*seg.T, color=_TWIST_COLOR, lw=1.2, ls="--",
                label=r"joint twist axes \$$_{11}$…\$$_{14}$" if k == 0 else None)
        ax.text(*(c + 1.05 * half * d), rf"\$$_{{1{k + 1}}}$", color=_TWIST_COLOR, fontsize=8)
    for k, w in enumerate(canonical):
        d, q, _, is_line = sc.screw_axis(w)
        label = rf"\$$^r_{{1{k + 1}}}$"
        if is_line:
            c = _centre_on_axis(q, d, pts[0])
            seg = np.stack([c - 1.3 * half * d, c + 1.3 * half * d])
            ax.plot(*seg.T, color=_WRENCH_COLOR, lw=2.0, label="constraint force " + label)
            ax.quiver(*c, *(0.8 * half * d), color=_WRENCH_COLOR, lw=2.0, arrow_length_ratio=0.25)
            ax.text(*(c - 1.4 * half * d), label, color=_WRENCH_COLOR, fontsize=8)
        else:
            for scale in (0.75, 0.95):
                ax.quiver(*pts[0], *(scale * half * d), color=_WRENCH_COLOR, lw=1.6,
                          arrow_length_ratio=0.2, linestyle=":")
            ax.plot([], [], color=_WRENCH_COLOR, ls=":", label="constraint couple " + label
                    + " (double arrow)")
            ax.text(*(pts[0] + 1.05 * half * d), label, color=_WRENCH_COLOR, fontsize=8)
    return canonical


def figure3(pose_home=(0.0, 0.0, 550.0), pose_tilted=(np.radians(20.0), np.radians(10.0), 500.0),
            design: Design = PAPER_DESIGN):
    """Fig. 3 recomputed: (a) branch 1's twists and constraint screws in B1-x1y1z1 at
    ``pose_home``; (b) the same in the fixed frame at ``pose_tilted`` (β, γ in rad,
    z0 in mm), where the couple leans by β from Z."""
    import matplotlib.pyplot as plt
    use_style()
    fig = plt.figure(figsize=(11, 5.6))
    for k, (pose, frame, names) in enumerate(((pose_home, "branch", ("x1", "y1", "z1")),
                                               (pose_tilted, "fixed", ("X", "Y", "Z")))):
        ax = fig.add_subplot(1, 2, k + 1, projection="3d")
        draw_branch1_screws(ax, *pose, design, frame=frame)
        ax.set_xlabel(f"{names[0]} [mm]")
        ax.set_ylabel(f"{names[1]} [mm]")
        ax.set_zlabel(f"{names[2]} [mm] (down)")
        ax.set_aspect("equal")
        ax.invert_zaxis()
        ax.view_init(elev=20, azim=-50)
        where = "branch frame B1-x1y1z1" if frame == "branch" else "fixed frame O-XYZ"
        ax.set_title(f"({'ab'[k]}) {where}: β = {np.degrees(pose[0]):.0f}°, "
                     f"γ = {np.degrees(pose[1]):.0f}°, z0 = {pose[2]:.0f} mm", fontsize=9)
        if k == 0:
            ax.legend(loc="upper left", bbox_to_anchor=(-0.05, 1.0), fontsize=7)
    fig.suptitle("Fig. 3 (recomputed): branch 1 twists and constraint screws — "
                 "urr2rru.plotting.figure3", fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    return fig

__all__ += ['figure3', 'draw_branch1_screws']


# --- workspace -------------------------------------------------------------

_VARIANT_COLORS = {"reach": "#9a9a9a", "base": "#1f5fa8", "platform": "#2a9d8f",
                   "ends": "#d1495b", "middle": "#6a4c93", "ujoint": "#e9a03b"}


def _arc(ax, center, a0, a1, radius, **kw):
    """Arc in the (X, Z) drawing plane between directions a0, a1 (angles from +X, rad)."""
    t = np.linspace(a0, a1, 40)
    ax.plot(center[0] + radius * np.cos(t), center[1] + radius * np.sin(t), **kw)


def figure7(beta=np.radians(-5.0), z0=660.0, design: Design = PAPER_DESIGN):
    """Fig. 7: the joint-angle constraint of eq 36, drawn from the model on branch 3.

    Branch 3 lies in the XZ plane; at gamma = 0 the platform normal w is in that plane
    too. At the base joint B3: q = B3 -> E3 (proximal link), n = +Z; at the platform
    joint A3: q = A3 -> E3 (distal link), n = -w. The shaded wedges are the cones
    theta_Ti <= theta_Timax; the arcs the angles theta_Ti at this pose.
    """
    import matplotlib.pyplot as plt
    from matplotlib.patches import Wedge
    use_style()
    pts = W.branch_points(beta, 0.0, z0, design)[2]           # (B, E, A) of branch 3
    ang = np.degrees(W.joint_angles(beta, 0.0, z0, design, "ends"))
    w = rotation_matrix(beta, 0.0)[:, 2]
    B, E, A = (p[[0, 2]] for p in pts)                       # (X, Z)
    tmax = np.degrees(design.joint_limit)
    fig, ax = plt.subplots(figsize=(7.2, 6.4))
    s = 0.45 * design.l
    for origin, n, q, label, theta in (
            (B, np.array([0.0, 1.0]), E - B, "base joint B3 (R)", ang[2]),
            (A, -w[[0, 2]], E - A, "platform joint A3 (U)", ang[6])):
        n_ang = np.degrees(np.arctan2(n[1], n[0]))
        ax.add_patch(Wedge(origin, s, n_ang - tmax, n_ang + tmax, color=COLORS["platform"],
                           alpha=0.15, lw=0))
        ax.annotate("", origin + s * n, origin, arrowprops=dict(arrowstyle="-|>",
                    color=COLORS["base"], lw=1.5))
        ax.text(*(origin + 1.05 * s * n), r"$n_{T}$", color=COLORS["base"], ha="center")
        qn = q / np.linalg.norm(q)
        ax.annotate("", origin + 0.8 * s * qn, origin, arrowprops=dict(arrowstyle="-|>",
                    color=COLORS["printed"], lw=1.5))
        ax.text(*(origin + 0.85 * s * qn + np.array([12, 0])), r"$q_i$",
                color=COLORS["printed"])
        q_ang = np.degrees(np.arctan2(qn[1], qn[0]))
        _arc(ax, origin, np.radians(min(n_ang, q_ang)), np.radians(max(n_ang, q_ang)),
             0.3 * s, color="k", lw=1)
        mid = np.radians((n_ang + q_ang) / 2)
        ax.text(origin[0] + 0.36 * s * np.cos(mid), origin[1] + 0.36 * s * np.sin(mid),
                rf"$\theta_T$ = {theta:.1f}°", fontsize=8)
        ax.text(origin[0] + 0.08 * s, origin[1] - 0.08 * s, label, fontsize=8, ha="left")
    ax.plot(*np.stack([B, E, A]).T, "-o", color=COLORS["consistent"], lw=2.5, ms=5,
            label="branch 3 (links B3E3, E3A3)")
    # platform edge through A3 along u (in the XZ plane), base line through B3
    u = rotation_matrix(beta, 0.0)[:, 0][[0, 2]]
    ax.plot(*np.stack([A - 0.15 * design.e1 * u, A + 1.2 * design.e1 * u]).T,
            color=COLORS["platform"], lw=4, alpha=0.6, label="platform (along u)")
    ax.plot([B[0] - 60, B[0] + 2 * design.e2], [0, 0], color=COLORS["base"], lw=4, alpha=0.5,
            label="base")
    ax.plot([], [], color=COLORS["platform"], alpha=0.3, lw=8,
            label=rf"cone $\theta_{{Ti}} \leq \theta_{{Ti\max}}$ = {tmax:.0f}°")
    ax.set_aspect("equal")
    ax.invert_yaxis()
    ax.set_xlabel("X [mm]")
    ax.set_ylabel("Z [mm] (down)")
    ax.legend(loc="lower right")
    ax.set_title(f"Fig. 7 (from the model): joint-angle constraint, eq 36, branch 3 at "
                 f"β = {np.degrees(beta):.0f}°, γ = 0, z0 = {z0:.0f} mm\n"
                 "urr2rru.plotting.figure7", fontsize=9)
    fig.tight_layout()
    return fig


def figure8():
    """Fig. 8: flow chart of the numerical workspace search (as implemented in search)."""
    import matplotlib.pyplot as plt
    from matplotlib.patches import FancyBboxPatch, Polygon
    use_style()
    fig, ax = plt.subplots(figsize=(7.8, 10.0))
    ax.set_xlim(-0.4, 10.2)
    ax.set_ylim(-0.2, 15.4)
    ax.axis("off")
    x = 4.6
    steps = [  # (y, text, kind)
        (14.6, "start: design l, e1, e2, H, θ_Timax; reading of eq 36; margin m", "term"),
        (13.0, "pose grid over the box of eq 37 (or a wider box):\n"
               "β, γ ∈ [−θ_Timax, θ_Timax], z0 ∈ [2l cos θ_Timax, √(4l² − (e2 − e1)²)]", "box"),
        (11.4, "take the next slab of poses (whole arrays, no loop per pose)", "box"),
        (9.8, "chords B_iA_i of the four branches (eqs 10, 17, 19)", "box"),
        (8.1, "2l sin(m/2) ≤ |B_iA_i| ≤ 2l cos(m/2), all i ?\n"
              "(reach §6 (1); away from T_ii = 0, eq 35)", "decision"),
        (6.3, "link angles ψ_p, ψ_d, elbows out (eq 20);\n"
              "joint angles θ_Ti = acos(q_i·n_Ti/|q_i|) (eq 36)", "box"),
        (4.6, "max θ_Ti ≤ θ_Timax ?", "decision"),
        (3.0, "keep the pose; tool tip D = P + R·(0, 0, H) (eq 28)", "box"),
        (1.5, "all slabs done?  then: interference check (link distances,\n"
              "§6 (2)); ranges, tool-tip extents, volume", "box"),
        (0.2, "end: the workspace (Fig. 9)", "term"),
    ]
    half_w, half_h, dia_w, dia_h = 3.7, 0.42, 3.5, 0.72
    for y, text, kind in steps:
        if kind == "decision":
            ax.add_patch(Polygon([[x - dia_w, y], [x, y + dia_h], [x + dia_w, y],
                                  [x, y - dia_h]], closed=True, fc="#fdf1dc",
                                 ec=COLORS["tool"], lw=1.2))
        else:
            style = "round,pad=0.12,rounding_size=0.35" if kind == "term" else "square,pad=0.12"
            ax.add_patch(FancyBboxPatch((x - half_w, y - half_h), 2 * half_w, 2 * half_h,
                                        boxstyle=style,
                                        fc="#e8f0fa" if kind == "box" else "#dff3ef",
                                        ec=COLORS["consistent"], lw=1.2))
        ax.text(x, y, text, ha="center", va="center", fontsize=8)
    arrow = dict(arrowstyle="-|>", color="#333333", lw=1.2, mutation_scale=12)
    ext = {y: (dia_h if k == "decision" else half_h + 0.12) for y, _, k in steps}
    ys = [st[0] for st in steps]
    for y0, y1 in zip(ys[:-1], ys[1:]):
        ax.annotate("", (x, y1 + ext[y1]), (x, y0 - ext[y0]), arrowprops=arrow)
    for y in (8.1, 4.6):
        ax.text(x + 0.12, y - dia_h - 0.3, "yes", fontsize=8)
        ax.annotate("", (8.9, y), (x + dia_w, y), arrowprops=arrow)
        ax.text(x + dia_w + 0.25, y + 0.12, "no", fontsize=8)
    ax.plot([9.3, 9.3], [4.6, 8.1], color="#333333", lw=1.2)
    ax.text(9.3, 6.35, "discard\npose", ha="center", va="center", fontsize=8,
            bbox=dict(fc="#fbe3e6", ec=COLORS["printed"]))
    # loop back: from "all slabs done?" (no) to "take the next slab", on the left
    left = x - half_w - 0.12
    ax.plot([left, 0.1, 0.1], [1.5, 1.5, 11.4], color="#333333", lw=1.2)
    ax.annotate("", (left, 11.4), (0.1, 11.4), arrowprops=arrow)
    ax.text(0.2, 1.75, "no: next slab", fontsize=8)
    ax.text(x + 0.12, 1.5 - half_h - 0.45, "yes", fontsize=8)
    ax.set_title("Fig. 8 (redrawn): flow chart of the workspace search — "
                 "urr2rru.plotting.figure8", fontsize=9)
    fig.tight_layout()
    return fig


def figure9(result, variant="ends", rng=None, max_points=6000):
    """Fig. 9: the tool-tip workspace in 3-D and its XY, XZ, YZ projections.

    Points of ``variant`` coloured by the joint-angle margin theta_Timax - max theta_Ti
    [deg] (how far each pose is from the limit); the reach-only set (reach + singularity)
    in grey behind, to show what the joint-angle limit removes. At most ``max_points`` of
    each set are drawn (a random subset, ``rng`` for reproducibility).
    """
    import matplotlib.pyplot as plt
    use_style()
    rng = np.random.default_rng(0) if rng is None else rng
    design = result.design

    def points(v):
        b, g, z = result.poses(v)
        idx = np.arange(b.size)
        if b.size > max_points:
            idx = np.sort(rng.choice(b.size, max_points, replace=False))
        return b[idx], g[idx], z[idx]

    b, g, z = points(variant)
    tip = tool_tip(design, b, g, z)
    ib = np.searchsorted(result.beta, b)
    ig = np.searchsorted(result.gamma, g)
    iz = np.searchsorted(result.z0, z)
    margin = np.degrees(design.joint_limit - result.largest[variant][ib, ig, iz]) \
        if variant != "reach" else z
    rb, rg, rz = points("reach")
    grey = tool_tip(design, rb, rg, rz)
    fig = plt.figure(figsize=(11.0, 8.8))
    fig.subplots_adjust(left=0.07, right=0.86, bottom=0.07, top=0.9, wspace=0.32, hspace=0.3)
    ax = fig.add_subplot(2, 2, 1, projection="3d")
    sc = ax.scatter(tip[:, 0], tip[:, 1], tip[:, 2], c=margin, s=2, cmap="viridis",
                    rasterized=True)
    ax.set_xlabel("X [mm]")
    ax.set_ylabel("Y [mm]")
    ax.set_zlabel("Z [mm] (down)", labelpad=6)
    ax.invert_zaxis()
    ax.view_init(elev=22, azim=-55)
    ax.set_title(f"3-D, {W.READING_LABELS[variant]}", fontsize=8.5)
    for k, (i, j, name) in enumerate(((0, 1, "XY"), (0, 2, "XZ"), (1, 2, "YZ"))):
        a = fig.add_subplot(2, 2, k + 2)
        a.scatter(grey[:, i], grey[:, j], s=1, color=_VARIANT_COLORS["reach"], alpha=0.25,
                  rasterized=True, label="reach + singularity only")
        a.scatter(tip[:, i], tip[:, j], s=1.5, c=margin, cmap="viridis", rasterized=True,
                  label=W.READING_LABELS[variant])
        a.set_xlabel("XYZ"[i] + " [mm]")
        a.set_ylabel("XYZ"[j] + " [mm]" + (" (down)" if j == 2 else ""))
        if j == 2:
            a.invert_yaxis()
        a.set_title(f"{name} projection", fontsize=8.5)
        if k == 0:
            a.legend(loc="upper right", markerscale=6)
    cb = fig.colorbar(sc, cax=fig.add_axes([0.89, 0.25, 0.015, 0.5]))
    cb.set_label("θ_Timax − max θ_Ti [°]" if variant != "reach" else "z0 [mm]")
    fig.suptitle(f"Fig. 9 (recomputed): tool-tip workspace, H = {design.H:g} mm — "
                 "urr2rru.plotting.figure9", fontsize=10)
    return fig


def figure_variants(result):
    """The (beta, gamma) footprint of every variant: the z0 span [mm] of the workspace at
    each (beta, gamma), one panel per variant (accompanies Fig. 9)."""
    import matplotlib.pyplot as plt
    use_style()
    fig, axes = plt.subplots(2, 3, figsize=(10.5, 7.0), sharex=True, sharey=True)
    fig.subplots_adjust(hspace=0.35, right=0.8)
    dz = result.cell[2]
    ext = np.degrees([result.gamma[0], result.gamma[-1], result.beta[0], result.beta[-1]])
    span_max = dz * result.z0.size
    for a, v in zip(axes.ravel(), W.VARIANTS):
        span = result.mask(v).sum(-1) * dz
        im = a.imshow(np.where(span > 0, span, np.nan), origin="lower", extent=ext,
                      aspect="auto", vmin=0, vmax=span_max, cmap="viridis")
        a.set_title(f"{v}:\n{W.READING_LABELS[v]}", fontsize=8)
        a.set_xlabel("γ [°]")
        a.set_ylabel("β [°]")
    cb = fig.colorbar(im, cax=fig.add_axes([0.83, 0.2, 0.015, 0.6]))
    cb.set_label("z0 span of the workspace [mm]")
    fig.suptitle("Workspace footprint in (β, γ) per reading of eq 36 — "
                 "urr2rru.plotting.figure_variants", fontsize=10)
    return fig


def figure_y_extent(H_values, y_extent, predicted):
    """Y extent of the tool-tip workspace against the tool length H (§6's claim)."""
    import matplotlib.pyplot as plt
    use_style()
    fig, ax = plt.subplots(figsize=(6.2, 3.8))
    ax.plot(H_values, predicted, "-", color=COLORS["consistent"],
            label="H (sin γ_max − sin γ_min), eq 28")
    ax.plot(H_values, y_extent, "o", color=COLORS["printed"], ms=4,
            label="searched workspace (cones at both ends)")
    ax.set_xlabel("tool length H [mm]")
    ax.set_ylabel("Y extent of the tool tip [mm]")
    ax.legend()
    ax.set_title("Y extent against tool length (§6, Fig. 9 claim) — "
                 "urr2rru.plotting.figure_y_extent", fontsize=9)
    fig.tight_layout()
    return fig

__all__ += ['figure7', 'figure8', 'figure9', 'figure_variants', 'figure_y_extent']


# --- velocity --------------------------------------------------------------

def figure6(poses, design: Design = PAPER_DESIGN):
    """Fig. 6: each branch at a computed inverse singularity (T_ii = 0, branch stretched).

    ``poses`` is (4, 3) (beta, gamma, z0), row i the pose where branch i + 1 is
    fully stretched (:func:`urr2rru.singularity.singular_poses`). The stretched
    branch is drawn thick, in red.
    """
    import matplotlib.pyplot as plt

    from .position import inverse_kinematics
    from .singularity import reach_ratio
    use_style()
    fig = plt.figure(figsize=(10, 8.6))
    B = base_points(design)
    r = design.e2 + 0.6 * design.l
    for i, (b, g, z) in enumerate(poses):
        ax = fig.add_subplot(2, 2, i + 1, projection="3d")
        draw_mechanism(ax, b, g, z, design, label="mechanism")
        sol = inverse_kinematics(b, g, z, design)
        pts = np.stack([B[i], sol.elbows[i], sol.platform[i]])
        ax.plot(pts[:, 0], pts[:, 1], pts[:, 2], color=COLORS["printed"], lw=3.0,
                label=f"branch {i + 1}: B{i + 1}–elbow–A{i + 1} collinear")
        ax.set_xlim(-r, r)
        ax.set_ylim(-r, r)
        ax.set_zlim(2 * design.l + design.H, 0)
        ax.set_xlabel("X [mm]")
        ax.set_ylabel("Y [mm]")
        ax.set_zlabel("Z [mm] (down)")
        ax.view_init(elev=12, azim=-60 if i < 2 else -10)
        rr = float(reach_ratio(b, g, z, design)[i])
        ax.set_title(f"T{i + 1}{i + 1} = 0: β = {np.degrees(b):.1f}°, γ = {np.degrees(g):.1f}°, "
                     f"z0 = {z:.1f} mm\n|B{i + 1}A{i + 1}|/2l = {rr:.6f}", fontsize=8.5)
        ax.legend(loc="upper left", fontsize=7)
    fig.suptitle("Fig. 6 (recomputed): each branch at an inverse singularity — "
                 "urr2rru.plotting.figure6", fontsize=10)
    fig.tight_layout()
    return fig


def sigma_slices(search, key, z_values, vmax=None, title=None, self_motion_height=None):
    """Maps of sigma_min over (beta, gamma) at a few z0 from a BoxSearch.

    ``key`` is one of 'G_paper', 'G_actuated', 'J_paper', 'J_actuated'; poses that a
    branch cannot reach are blank (grey). The colour scale is shared. With
    ``self_motion_height`` w* [mm] the lines beta = +-arccos(z0/w*) of the surface
    z0 = w* cos(beta) are drawn dashed.
    """
    import matplotlib.pyplot as plt
    use_style()
    z_values = list(z_values)
    fig, axes = plt.subplots(1, len(z_values), figsize=(3.3 * len(z_values) + 0.8, 3.4),
                             squeeze=False, constrained_layout=True)
    grid = search.sigma[key]
    vmax = float(np.nanmax(grid)) if vmax is None else vmax
    extent = [np.degrees(search.gamma[0]), np.degrees(search.gamma[-1]),
              np.degrees(search.beta[0]), np.degrees(search.beta[-1])]
    cmap = plt.get_cmap("viridis").with_extremes(bad="#dddddd")
    image = None
    for ax, z in zip(axes[0], z_values):
        k = int(np.argmin(np.abs(search.z0 - z)))
        image = ax.imshow(grid[:, :, k], origin="lower", extent=extent, aspect="auto",
                          cmap=cmap, vmin=0.0, vmax=vmax)
        if self_motion_height is not None and search.z0[k] <= self_motion_height:
            bs = np.degrees(np.arccos(search.z0[k] / self_motion_height))
            for sign in (1, -1):
                ax.axhline(sign * bs, color="white", ls="--", lw=1.0,
                           label="z0 = w*·cβ (self-motion)" if sign > 0 else None)
            ax.legend(loc="lower right", fontsize=7)
        ax.set_title(f"z0 = {search.z0[k]:.0f} mm (grey: unreachable)", fontsize=8.5)
        ax.set_xlabel("γ [°]")
        ax.set_ylabel("β [°]")
        ax.grid(False)
    fig.colorbar(image, ax=axes[0].tolist(), label=f"σ_min ({key}), dimensionless")
    fig.suptitle(_credited(title or f"§5 forward-singularity measure σ_min({key})",
                           "sigma_slices"), fontsize=10)
    return fig


def jacobian_comparison(beta, J, J_actuated, gamma, z0, title=None):
    """d/dbeta of the paper's inputs and of the actuated joint angles along a beta sweep.

    ``beta`` (n,) [rad]; ``J``, ``J_actuated`` (n, 4, 3) at (beta, gamma, z0).
    """
    import matplotlib.pyplot as plt
    use_style()
    fig, ax = plt.subplots(figsize=(7, 3.6), constrained_layout=True)
    names = ["θ13", "θ23", "θ32", "θ42"]
    colors = ["#1f5fa8", "#2a9d8f", "#e9a03b", "#d1495b"]
    for i in range(4):
        ax.plot(np.degrees(beta), J[:, i, 0], color=colors[i], label=f"∂{names[i]}/∂β (paper)")
        ax.plot(np.degrees(beta), J_actuated[:, i, 0], color=colors[i], ls="--",
                label=f"∂φ{i + 1}/∂β (actuated joint)")
    ax.set_xlabel("β [°]")
    ax.set_ylabel("column β of J [rad/rad]")
    ax.legend(ncol=2, fontsize=7)
    ax.set_title(_credited(title or f"§4 paper's inputs vs actuated joints at "
                           f"γ = {np.degrees(gamma):.0f}°, z0 = {z0:.0f} mm",
                           "jacobian_comparison"), fontsize=9)
    return fig

__all__ += ['figure6', 'sigma_slices', 'jacobian_comparison']
