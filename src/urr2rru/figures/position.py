"""Figures and tables of §3 (position): the forward solutions drawn (Fig. 5) and Tables 1–2
compared cell by cell."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from ..geometry import PAPER_DESIGN
from ..geometry import Design
from ..position import inverse_kinematics
from ..position.examples import TABLE1_TOLERANCE_DEG
from ..position.examples import table1_analysis
from ..position.examples import table2_analysis
from .mechanism import draw_mechanism
from .style import COLORS
from .style import setup_3d
from .style import use_style

__all__ = ["BRANCH_LABELS", "figure5", "roots_frame", "table1_frame", "table2_frame"]


def figure5(rows, design: Design = PAPER_DESIGN):
    """Fig. 5: the mechanism at the forward solution of each Table 1 row.

    ``rows`` is :func:`urr2rru.position.examples.table2_analysis`'s output. Each panel draws
    the consistent pose (solid) and, where it is reachable, the pose printed in
    Table 2 (dashed); an unreachable printed pose is stated in the panel.
    """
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
        setup_3d(ax, design)
        ax.set_title(f"Table 1 row {r.row}: β = {np.degrees(s.beta):.2f}°, "
                     f"γ = {np.degrees(s.gamma):.2f}°, z0 = {s.z0:.1f} mm{note}", fontsize=8.5)
        if k == 0:
            ax.legend(loc="upper left", bbox_to_anchor=(0.0, 1.02))
    fig.suptitle("Fig. 5 (recomputed): the four forward-kinematics solutions — "
                 "urr2rru.figures.position.figure5", fontsize=10)
    fig.tight_layout()
    return fig


_T1_NAMES = ("θ13 [°]", "θ23 [°]", "θ32 [°]", "θ42 [°]")


_T2_NAMES = ("β [°]", "γ [°]", "z0 [mm]")


BRANCH_LABELS = ("θ13", "θ23", "θ32", "θ42")


def table1_frame(design: Design = PAPER_DESIGN):
    """Table 1 cell by cell: printed input, the input recomputed at the pose that
    reproduces the row (its exact inverse kinematics), the difference and a verdict."""
    rows = []
    for k, inputs, sols in table1_analysis(design):
        s = sols[0]
        recomputed = np.degrees(inverse_kinematics(s.beta, s.gamma, s.z0, design).theta)
        for name, p, r in zip(_T1_NAMES, inputs, recomputed):
            d = r - p
            ok = abs(d) <= TABLE1_TOLERANCE_DEG
            rows.append({"row": k, "cell": name, "printed": f"{p:.2f}", "recomputed": f"{r:.4f}",
                         "Δ": f"{d:+.4f}", "agrees": "yes" if ok else "no",
                         "why": "within the 0.01° of the printed digits" if ok else
                         "outside the printed precision"})
    return pd.DataFrame(rows)


def table2_frame(design: Design = PAPER_DESIGN):
    """Table 2 cell by cell: printed value, the consistent value, agreement and why."""
    out = []
    for r in table2_analysis(design):
        s = r.solutions[0]
        good = (np.degrees(s.beta), np.degrees(s.gamma), s.z0)
        why_row = r.verdict.split(". Consistent")[0]
        for name, p, g in zip(_T2_NAMES, r.printed_pose, good):
            ok = abs(p - g) <= 0.005 + 1e-9
            if ok:
                why = "agrees to the printed digits"
            elif np.sign(p) == -np.sign(g) and abs(abs(p) - abs(g)) <= 0.005:
                why = "sign flipped"
            elif np.sign(p) == -np.sign(g) and abs(abs(p) - abs(g)) < 0.05:
                why = "sign flipped and last digit off"
            elif abs(round(p - g) % 100) == 0 and abs(p - g) > 50:
                why = "one digit wrong"
            else:
                why = "another root"
            out.append({"row": r.row, "cell": name, "printed": f"{p:.2f}",
                        "recomputed": f"{g:.2f}", "agrees": "yes" if ok else "no",
                        "why": why, "row explanation": why_row})
    return pd.DataFrame(out)


def roots_frame(design: Design = PAPER_DESIGN):
    """Every real root of the three-input problems of each Table 1 row (drop one input)."""
    out = []
    for r in table2_analysis(design):
        for drop, sols in r.three_input_roots.items():
            for s in sols:
                pred = s.predicted
                out.append({
                    "row": r.row, "dropped": BRANCH_LABELS[drop - 1],
                    "β [°]": round(float(np.degrees(s.beta)), 2),
                    "γ [°]": round(float(np.degrees(s.gamma)), 2),
                    "z0 [mm]": round(s.z0, 2),
                    "modes": "/".join(m or "–" for m in s.modes),
                    "predicted (out) [°]": "unreachable" if pred is None
                    else f"{np.degrees(pred['out']):.2f}",
                    "printed [°]": f"{r.inputs_deg[drop - 1]:.2f}",
                })
    return pd.DataFrame(out)
