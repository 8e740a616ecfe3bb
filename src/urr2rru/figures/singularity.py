"""Figures of §5 (singularity): each branch at its inverse singularity (Fig. 6) and the
maps of the forward-singularity measure."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from ..geometry import PAPER_DESIGN
from ..geometry import Design
from ..geometry import base_points
from ..position import inverse_kinematics
from ..singularity import reach_ratio
from .mechanism import draw_mechanism
from .style import COLORS
from .style import credited
from .style import use_style

__all__ = ["figure6", "sigma_slices"]


def figure6(poses, design: Design = PAPER_DESIGN):
    """Fig. 6: each branch at a computed inverse singularity (T_ii = 0, branch stretched).

    ``poses`` is (4, 3) (beta, gamma, z0), row i the pose where branch i + 1 is
    fully stretched (:func:`urr2rru.singularity.singular_poses`). The stretched
    branch is drawn thick, in red.
    """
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
                 "urr2rru.figures.singularity.figure6", fontsize=10)
    fig.tight_layout()
    return fig


def sigma_slices(search, key, z_values, vmax=None, title=None, self_motion_height=None):
    """Maps of sigma_min over (beta, gamma) at a few z0 from a BoxSearch.

    ``key`` is one of 'G_paper', 'G_actuated', 'J_paper', 'J_actuated'; poses that a
    branch cannot reach are blank (grey). The colour scale is shared. With
    ``self_motion_height`` w* [mm] the lines beta = +-arccos(z0/w*) of the surface
    z0 = w* cos(beta) are drawn dashed.
    """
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
    fig.suptitle(credited(title or f"§5 forward-singularity measure σ_min({key})",
                          "singularity.sigma_slices"), fontsize=10)
    return fig
