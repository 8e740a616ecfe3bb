"""Figures of §6 (workspace): the joint-angle constraint (Fig. 7), the search's flow chart
(Fig. 8), the tool-tip workspace (Fig. 9) and the comparison of the readings."""

from __future__ import annotations

import textwrap

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import FancyBboxPatch
from matplotlib.patches import Polygon
from matplotlib.patches import Wedge
from matplotlib.ticker import MaxNLocator

from .. import workspace as W
from ..formatting import signed
from ..geometry import PAPER_DESIGN
from ..geometry import Design
from ..geometry import rotation_matrix
from ..geometry import tool_tip
from .data import attach
from .data import note
from .data import note_grid
from .style import COLORS
from .style import MIN_FONT
from .style import WIDTH
from .style import use_style

__all__ = ["figure7", "figure8", "figure9", "figure_variants", "figure_y_extent"]


_VARIANT_COLORS = {"reach": "#9a9a9a", "base": "#1f5fa8", "platform": "#2a9d8f",
                   "ends": "#d1495b", "middle": "#6a4c93", "ujoint": "#e9a03b"}


def _arc(ax, center, a0, a1, radius, **kw):
    """Arc in the (X, Z) drawing plane between directions a0, a1 (angles from +X, rad)."""
    t = np.linspace(a0, a1, 40)
    ax.plot(center[0] + radius * np.cos(t), center[1] + radius * np.sin(t), **kw)
    note(ax, "arc of the angle θ_T [mm]", center[0] + radius * np.cos(t),
         center[1] + radius * np.sin(t))


FIGURE7_POSE = (float(np.radians(-5.0)), 660.0)
"""The pose branch 3 is drawn at in Fig. 7 (β [rad], z0 [mm]; γ = 0)."""


def figure7(beta=FIGURE7_POSE[0], z0=FIGURE7_POSE[1], design: Design = PAPER_DESIGN):
    """Fig. 7: the joint-angle constraint of eq 36, drawn from the model on branch 3.

    Branch 3 lies in the XZ plane; at gamma = 0 the platform normal w is in that plane
    too. At the base joint B3: q = B3 -> E3 (proximal link), n = +Z; at the platform
    joint A3: q = A3 -> E3 (distal link), n = -w. The shaded wedges are the cones
    theta_Ti <= theta_Timax; the arcs the angles theta_Ti at this pose.
    """
    use_style()
    pts = W.branch_points(beta, 0.0, z0, design)[2]           # (B, E, A) of branch 3
    ang = np.degrees(W.joint_angles(beta, 0.0, z0, design, "ends"))
    w = rotation_matrix(beta, 0.0)[:, 2]
    B, E, A = (p[[0, 2]] for p in pts)                       # (X, Z)
    tmax = np.degrees(design.joint_limit)
    fig, ax = plt.subplots(figsize=(WIDTH * 0.97, 6.4))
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
                rf"$\theta_T$ = {signed(theta, 1)}°", fontsize=MIN_FONT)
        ax.text(origin[0] + 0.08 * s, origin[1] - 0.08 * s, label, fontsize=MIN_FONT, ha="left")
    ax.plot(*np.stack([B, E, A]).T, "-o", color=COLORS["consistent"], lw=2.5, ms=5,
            label="branch 3 (links B3E3, E3A3)")
    note(ax, "branch 3: B3, E3, A3 [mm]", *np.stack([B, E, A]).T)
    # platform edge through A3 along u (in the XZ plane), base line through B3
    u = rotation_matrix(beta, 0.0)[:, 0][[0, 2]]
    ax.plot(*np.stack([A - 0.15 * design.e1 * u, A + 1.2 * design.e1 * u]).T,
            color=COLORS["platform"], lw=4, alpha=0.6, label="platform (along u)")
    note(ax, "platform edge through A3 along u [mm]",
         *np.stack([A - 0.15 * design.e1 * u, A + 1.2 * design.e1 * u]).T)
    ax.plot([B[0] - 60, B[0] + 2 * design.e2], [0, 0], color=COLORS["base"], lw=4, alpha=0.5,
            label="base")
    note(ax, "base line through B3 [mm]", [B[0] - 60, B[0] + 2 * design.e2], [0, 0])
    ax.plot([], [], color=COLORS["platform"], alpha=0.3, lw=8,
            label=rf"cone $\theta_{{Ti}} \leq \theta_{{Ti\max}}$ = {tmax:.0f}°")
    ax.set_aspect("equal")
    ax.invert_yaxis()
    ax.set_xlabel("X [mm]")
    ax.set_ylabel("Z [mm] (down)")
    ax.legend(loc="lower right")
    ax.set_title(f"Fig. 7 (from the model): joint-angle constraint, eq 36, branch 3 at "
                 f"β = {signed(np.degrees(beta))}°, γ = 0, $z_0$ = {z0:.0f} mm")
    fig.tight_layout()
    return fig


FIGURE8_STEPS = r"""
term: start: design l, e1, e2, H, $\theta_{Ti\,\max}$;
  reading of eq 36; margin m
box: pose grid over the box of eq 37 (or a wider box):
  β, γ ∈ [$-\theta_{Ti\,\max}$, $\theta_{Ti\,\max}$],
  $z_0$ ∈ [2l cos $\theta_{Ti\,\max}$, √(4l² − (e2 − e1)²)]
box: take the next slab of poses
  (whole arrays, no loop per pose)
box: chords $B_iA_i$ of the four branches (eqs 10, 17, 19)
decision: 2l sin(m/2) ≤ |$B_iA_i$| ≤ 2l cos(m/2), all i ?
  (reach §6 (1); away from $T_{ii}$ = 0, eq 35)
box: link angles $\psi_p$, $\psi_d$, elbows out (eq 20);
  $\theta_{Ti}$ = acos($q_i \cdot n_{Ti}/|q_i|$) (eq 36)
decision: max $\theta_{Ti}$ ≤ $\theta_{Ti\,\max}$ ?
box: keep the pose;
  tool tip D = P + R·(0, 0, H) (eq 28)
box: all slabs done? then: interference check
  (§6 (2)); ranges, tool-tip extents, volume
term: end: the workspace (Fig. 9)
"""
"""The boxes of the flow chart of Fig. 8, top to bottom: ``kind: text``, continuation lines
indented (kind: term, box or decision)."""

FIGURE8_LINE = 0.19
"""The height of a line of text in Fig. 8 [in] (9 pt type, with its leading)."""


def _flow_steps(text):
    """(text, kind) of each box of a flow chart written as in :data:`FIGURE8_STEPS`."""
    steps = []
    for line in text.strip("\n").splitlines():
        if line.startswith("  "):
            steps[-1][0] += "\n" + line.strip()
        else:
            kind, _, body = line.partition(": ")
            steps.append([body, kind])
    return [tuple(s) for s in steps]


def figure8():
    """Fig. 8: flow chart of the numerical workspace search (as implemented in search).

    Drawn in inches (the axes fill the figure, one data unit per inch), each box as tall as
    its lines of text, so that no box is clipped and no label overlaps a box."""
    use_style()
    steps = _flow_steps(FIGURE8_STEPS)
    half_h = [0.5 * FIGURE8_LINE * (text.count("\n") + 1) + (0.16 if kind == "decision"
                                                              else 0.1)
              for text, kind in steps]
    gap = 0.34
    height = sum(2 * h for h in half_h) + gap * (len(steps) - 1) + 0.85
    width = WIDTH * 0.97
    fig = plt.figure(figsize=(width, height))
    ax = fig.add_axes((0, 0, 1, 1))
    ax.set_xlim(0, width)
    ax.set_ylim(0, height)
    ax.axis("off")
    x, half_w, notch = 3.35, 2.65, 0.3
    ys, y = [], height - 0.6
    for h in half_h:
        ys.append(y - h)
        y -= 2 * h + gap
    for (text, kind), y, h in zip(steps, ys, half_h):
        if kind == "decision":  # a hexagon: the text needs the width of a box
            ax.add_patch(Polygon([[x - half_w, y], [x - half_w + notch, y + h],
                                  [x + half_w - notch, y + h], [x + half_w, y],
                                  [x + half_w - notch, y - h], [x - half_w + notch, y - h]],
                                 closed=True, fc="#fdf1dc", ec=COLORS["tool"], lw=1.2))
        else:
            style = "round,pad=0,rounding_size=0.15" if kind == "term" else "square,pad=0"
            ax.add_patch(FancyBboxPatch((x - half_w, y - h), 2 * half_w, 2 * h, boxstyle=style,
                                        fc="#e8f0fa" if kind == "box" else "#dff3ef",
                                        ec=COLORS["consistent"], lw=1.2))
        ax.text(x, y, text, ha="center", va="center", fontsize=MIN_FONT, linespacing=1.25)
    arrow = dict(arrowstyle="-|>", color="#333333", lw=1.2, mutation_scale=12,
                 shrinkA=0, shrinkB=0)
    for k in range(len(steps) - 1):
        ax.annotate("", (x, ys[k + 1] + half_h[k + 1]), (x, ys[k] - half_h[k]),
                    arrowprops=arrow)
        if steps[k][1] == "decision" or steps[k][0].startswith("all slabs"):
            ax.text(x + 0.08, ys[k] - half_h[k] - 0.5 * gap, "yes", fontsize=MIN_FONT,
                    va="center")
    decisions = [k for k, (_, kind) in enumerate(steps) if kind == "decision"]
    right = x + half_w + 0.45
    for k in decisions:  # "no": the pose is discarded
        ax.annotate("", (right, ys[k]), (x + half_w, ys[k]), arrowprops=arrow)
        ax.text(x + half_w + 0.05, ys[k] + 0.06, "no", fontsize=MIN_FONT, va="bottom")
    ax.plot([right, right], [ys[decisions[-1]], ys[decisions[0]]], color="#333333", lw=1.2)
    ax.text(right + 0.05, (ys[decisions[0]] + ys[decisions[-1]]) / 2, "discard\npose",
            ha="left", va="center", fontsize=MIN_FONT,
            bbox=dict(fc="#fbe3e6", ec=COLORS["printed"]))
    # loop back: from "all slabs done?" (no) to "take the next slab", on the left
    last = next(k for k, (text, _) in enumerate(steps) if text.startswith("all slabs"))
    slab = next(k for k, (text, _) in enumerate(steps) if text.startswith("take the next"))
    left = x - half_w - 0.3
    ax.plot([x - half_w, left, left], [ys[last], ys[last], ys[slab]], color="#333333", lw=1.2)
    ax.annotate("", (x - half_w, ys[slab]), (left, ys[slab]), arrowprops=arrow)
    ax.text(left - 0.08, (ys[last] + ys[slab]) / 2, "no: next slab", rotation=90,
            ha="right", va="center", fontsize=MIN_FONT)
    ax.text(width / 2, height - 0.02, "Fig. 8 (redrawn): flow chart of the workspace search",
            ha="center", va="top", fontsize=10)
    ax.set_title("Fig. 8 (redrawn): flow chart of the workspace search", visible=False)
    return attach(fig, {"steps": [{"kind": kind, "text": text} for text, kind in steps],
                        "flow": "each step to the next; 'no' at a decision discards the pose; "
                                "'no' at 'all slabs done?' returns to 'take the next slab'"})


def figure9(result, variant="ends", rng=None, max_points=6000):
    """Fig. 9: the tool-tip workspace in 3-D and its XY, XZ, YZ projections.

    Points of ``variant`` coloured by the joint-angle margin theta_Timax - max theta_Ti
    [deg] (how far each pose is from the limit); the reach-only set (reach + singularity)
    in grey behind, to show what the joint-angle limit removes. At most ``max_points`` of
    each set are drawn (a random subset, ``rng`` for reproducibility).
    """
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
    fig = plt.figure(figsize=(WIDTH * 0.97, 6.6))
    grid = fig.add_gridspec(2, 3, left=0.1, right=0.86, bottom=0.14, top=0.9, wspace=0.5,
                            hspace=0.45, height_ratios=(1.25, 1))
    ax = fig.add_subplot(grid[0, :], projection="3d")
    sc = ax.scatter(tip[:, 0], tip[:, 1], tip[:, 2], c=margin, s=2, cmap="viridis",
                    rasterized=True)
    value_name = "joint-angle margin [deg]" if variant != "reach" else "z0 [mm]"
    note(ax, f"tool tip D of the workspace ({variant}) [mm]; value: {value_name}", *tip.T,
         value=margin)
    ax.set_xlabel("X [mm]")
    ax.set_ylabel("Y [mm]")
    ax.set_zlabel("Z [mm] (down)", labelpad=6)
    ax.invert_zaxis()
    ax.view_init(elev=22, azim=-55)
    # true aspect: the box's sides in the ratio of the data's ranges (Y is thin)
    ax.set_box_aspect(np.maximum(np.ptp(tip, axis=0), 1e-9 + 0.05 * np.ptp(tip, axis=0).max()),
                      zoom=1.25)
    for axis, ticks in ((ax.xaxis, 5), (ax.zaxis, 3)):
        axis.set_major_locator(MaxNLocator(ticks))
    ax.set_yticks([float(np.round(np.mean(tip[:, 1])))])  # one tick: the axis is short
    ax.set_title("3-D, true aspect", y=0.98)
    for k, (i, j, name) in enumerate(((0, 1, "XY"), (0, 2, "XZ"), (1, 2, "YZ"))):
        a = fig.add_subplot(grid[1, k])
        a.scatter(grey[:, i], grey[:, j], s=1, color=_VARIANT_COLORS["reach"], alpha=0.25,
                  rasterized=True, label="reach + singularity only")
        note(a, "tool tip D, reach + singularity only [mm]", grey[:, i], grey[:, j])
        a.scatter(tip[:, i], tip[:, j], s=1.5, c=margin, cmap="viridis", rasterized=True,
                  label=W.READING_LABELS[variant])
        note(a, f"tool tip D of the workspace ({variant}) [mm]; value: {value_name}",
             tip[:, i], tip[:, j], value=margin)
        a.set_xlabel("XYZ"[i] + " [mm]")
        a.set_ylabel("XYZ"[j] + " [mm]" + (" (down)" if j == 2 else ""))
        if j == 2:
            a.invert_yaxis()
        a.set_title(f"{name} projection")
        a.xaxis.set_major_locator(MaxNLocator(3))
        if k == 0:
            handles, labels = a.get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=2, markerscale=6, frameon=False)
    cb = fig.colorbar(sc, cax=fig.add_axes([0.89, 0.25, 0.02, 0.5]))
    cb.set_label(r"$\theta_{Ti\,\max} - \max\,\theta_{Ti}$ [°]" if variant != "reach"
                 else "$z_0$ [mm]")
    fig.suptitle(f"Fig. 9 (recomputed): tool-tip workspace, H = {design.H:g} mm")
    return fig


def figure_variants(result):
    """The (beta, gamma) footprint of every variant: the z0 span [mm] of the workspace at
    each (beta, gamma), one panel per variant (accompanies Fig. 9)."""
    use_style()
    fig, axes = plt.subplots(2, 3, figsize=(WIDTH * 0.97, 6.4), sharex=True, sharey=True,
                             layout="constrained")
    dz = result.cell[2]
    ext = np.degrees([result.gamma[0], result.gamma[-1], result.beta[0], result.beta[-1]])
    span_max = dz * result.z0.size
    for a, v in zip(axes.ravel(), W.VARIANTS):
        span = result.mask(v).sum(-1) * dz
        im = a.imshow(np.where(span > 0, span, np.nan), origin="lower", extent=ext,
                      aspect="auto", vmin=0, vmax=span_max, cmap="viridis")
        note_grid(a, f"z0 span of the workspace ({v}) [mm]", np.degrees(result.gamma),
                  np.degrees(result.beta), np.where(span > 0, span, np.nan))
        a.set_title(f"{v}:\n" + "\n".join(textwrap.wrap(W.READING_LABELS[v], 20)))
        a.set_xlabel("γ [°]")
        a.set_ylabel("β [°]")
    cb = fig.colorbar(im, ax=axes, shrink=0.8)
    cb.set_label("$z_0$ span of the workspace [mm]")
    fig.suptitle("Workspace footprint in (β, γ) per reading of eq 36")
    return fig


def figure_y_extent(H_values, y_extent, predicted):
    """Y extent of the tool-tip workspace against the tool length H (§6's claim)."""
    use_style()
    fig, ax = plt.subplots(figsize=(6.2, 3.8))
    ax.plot(H_values, predicted, "-", color=COLORS["consistent"],
            label=r"$H\,(\sin\gamma_{\max} - \sin\gamma_{\min})$, eq 28")
    note(ax, "predicted H (sin γmax − sin γmin), eq 28 [mm]", H_values, predicted)
    ax.plot(H_values, y_extent, "o", color=COLORS["printed"], ms=4,
            label="searched workspace (cones at both ends)")
    note(ax, "Y extent of the searched workspace [mm]", H_values, y_extent)
    ax.set_xlabel("tool length H [mm]")
    ax.set_ylabel("Y extent of the tool tip [mm]")
    ax.legend()
    ax.set_title("Y extent against tool length (§6, Fig. 9 claim)")
    fig.tight_layout()
    return fig
