"""Figures of §4 (velocity): the paper's inputs against the actuated joints."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from ..formatting import signed
from ..geometry import BRANCHES
from .data import note
from .style import WIDTH
from .style import credited
from .style import use_style

__all__ = ["jacobian_comparison"]


def jacobian_comparison(beta, J, J_actuated, gamma, z0, title=None):
    """d/dbeta of the paper's inputs and of the actuated joint angles along a beta sweep.

    ``beta`` (n,) [rad]; ``J``, ``J_actuated`` (n, 4, 3) at (beta, gamma, z0).
    """
    use_style()
    fig, ax = plt.subplots(figsize=(WIDTH * 0.95, 4.6), layout="constrained")
    names = [r"\theta_{13}", r"\theta_{23}", r"\theta_{32}", r"\theta_{42}"]
    colors = ["#1f5fa8", "#2a9d8f", "#e9a03b", "#d1495b"]
    for i in BRANCHES:
        ax.plot(np.degrees(beta), J[:, i, 0], color=colors[i],
                label=f"$\\partial {names[i]}/\\partial\\beta$ (paper)")
        note(ax, f"d{names[i][1:]}/dbeta (paper's input) [rad/rad]", np.degrees(beta), J[:, i, 0])
        ax.plot(np.degrees(beta), J_actuated[:, i, 0], color=colors[i], ls="--",
                label=f"$\\partial\\varphi_{i + 1}/\\partial\\beta$ (actuated joint)")
        note(ax, f"dphi_{i + 1}/dbeta (actuated joint) [rad/rad]", np.degrees(beta),
             J_actuated[:, i, 0])
    ax.set_xlabel("β [°]")
    ax.set_ylabel("column β of J [rad/rad]")
    fig.legend(loc="outside lower center", ncol=2, frameon=False)
    ax.set_title(credited(title or f"§4 paper's inputs vs actuated joints at "
                           f"γ = {signed(np.degrees(gamma))}°, $z_0$ = {z0:.0f} mm",
                          "velocity.jacobian_comparison").replace(" — ", "\n"))
    return fig
