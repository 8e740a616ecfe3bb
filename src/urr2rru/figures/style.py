"""The one style of every figure of the book (matplotlib): rcParams, colours, the 3-D
frame of the mechanism drawings and the credit line that names the function that drew
a figure."""

from __future__ import annotations

import matplotlib as mpl
import numpy as np

__all__ = ["COLORS", "DPI", "MIN_FONT", "STYLE", "WIDTH", "arrow3d", "credited", "setup_3d",
           "use_style"]


DPI = 200
"""Resolution of every figure of the book [dots per inch]: sharp on high-density screens."""

WIDTH = 7.2
"""The widest figure [in]: the book's text column shows it scaled to about 750 px, so that
text of :data:`MIN_FONT` pt shows at least 80 % of the 16 px body text
(``MIN_FONT / 72 × 750 / WIDTH`` ≥ 12.8 px; ``tests/test_figure_fonts.py``)."""

MIN_FONT = 9.0
"""The smallest text in a figure [pt] (tick labels, legends, annotations)."""

STYLE = {
    "figure.dpi": DPI,
    "savefig.dpi": DPI,
    "font.size": 9.5,
    "axes.titlesize": 10,
    "axes.labelsize": 9.5,
    "xtick.labelsize": MIN_FONT,
    "ytick.labelsize": MIN_FONT,
    "legend.fontsize": MIN_FONT,
    "figure.titlesize": 10,
    "axes.grid": True,
    "grid.alpha": 0.3,
}
"""The rcParams every figure of the book uses."""


COLORS = {"consistent": "#1f5fa8", "printed": "#d1495b", "base": "#555555",
          "platform": "#2a9d8f", "tool": "#e9a03b"}


def use_style():
    """Apply the book's matplotlib style (rcParams) for the current session."""
    mpl.rcParams.update(STYLE)


def credited(title, name):
    """The title of a figure drawn by ``name`` (relative to :mod:`urr2rru.figures`, e.g.
    "position.figure5") without any module path: the caption of the figure in the book
    names the function that regenerates it, the title is for the reader (a credit
    " — urr2rru.figures.<name>" that a caller passed is taken out)."""
    return title.replace(f" — urr2rru.figures.{name}", "").replace(
        f"\nurr2rru.figures.{name}", "")


def setup_3d(ax, design):
    """Limits, labels and view of a 3-D drawing of the mechanism (Z down)."""
    r = design.e2 + 0.6 * design.l
    ax.set_xlim(-r, r)
    ax.set_ylim(-r, r)
    ax.set_zlim(2 * design.l + design.H, 0)  # Z down
    ax.set_xlabel("X [mm]")
    ax.set_ylabel("Y [mm]")
    ax.set_zlabel("Z [mm] (down)")
    ax.view_init(elev=18, azim=-60)


def arrow3d(ax, origin, vector, color, label=None, lw=1.6):
    """An arrow from ``origin`` along ``vector`` on a 3-D axis, labelled at its tip."""
    ax.quiver(*origin, *vector, color=color, lw=lw, arrow_length_ratio=0.15)
    if label:
        tip = np.asarray(origin) + 1.12 * np.asarray(vector)
        ax.text(*tip, label, color=color, fontsize=MIN_FONT, ha="center", va="center")


def finish_3d_grid(fig, title):
    """The shared legend (of the first panel), the title and the spacing of a 2 x 2 grid
    of 3-D panels (Figs. 5 and 6)."""
    handles, labels = fig.axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=2, frameon=False)
    fig.suptitle(title)
    fig.subplots_adjust(left=0.0, right=0.93, bottom=0.08, top=0.86, wspace=0.15, hspace=0.3)
    return fig
