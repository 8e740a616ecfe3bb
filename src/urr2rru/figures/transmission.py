"""Figures of §7 (transmission): the LTI atlases (Fig. 10)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from .style import use_style

__all__ = ["figure10"]


def figure10(atlases, threshold=0.7):
    """Fig. 10: Γ atlases over β–γ, one panel per (z0, reading), contour at ``threshold``.

    ``atlases`` is a list of dicts with keys ``z0``, ``reading``, ``beta``, ``gamma``
    [rad] and ``Gamma`` (from :func:`urr2rru.transmission.lti_atlas`). Unreachable
    poses are left blank.
    """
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
                 "urr2rru.figures.transmission.figure10", fontsize=10)
    return fig
