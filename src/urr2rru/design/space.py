"""The design space of the 2URR-2RRU (beyond the paper): its normalization and its bounds.

A design is (l, e1, e2, H, theta_Timax) (:class:`urr2rru.geometry.Design`). Scaling every
length by k maps the mechanism onto a similar one: the pose (beta, gamma, z0) goes to
(beta, gamma, k z0), every angle of every joint is unchanged, so the reach, the
singularity margin, the joint-angle readings of §6 and the transmission index Γ of §7
(a ratio of powers) are unchanged, pose-space volumes scale by k and tool-tip volumes by
k³. The shape of a design is therefore fixed by the dimensionless ratios

    e1 / l,   e2 / l,   H / l,   theta_Timax,

and the link length l is the unit, as in the performance-atlas method (Liu & Wang):
the link is the one length every branch shares, so that ratios to it read directly as
"platform and base size in link lengths". The atlas varies e1/l and e2/l and holds
H/l and theta_Timax at the paper's (50/400 and 50°). Designs are built at the paper's
l = 400 mm, so that absolute volumes are those of a mechanism of the paper's size;
any other size follows by the k³ rule (tested).

Bounds. At beta = gamma = 0 every branch spans |e2 - e1| horizontally, so the mechanism
can be assembled only if |e2 - e1| < 2l (:class:`~urr2rru.geometry.Design` refuses the
others), and with cones at both ends no pose at beta = gamma = 0 satisfies the
joint-angle limit unless |e2 - e1| <= 2l sin(theta_Timax)
(:func:`urr2rru.workspace.lowest_z0_derived`). The atlas box :data:`DESIGN_BOX` lies
inside both.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..errors import InvalidDesignError
from ..errors import InvalidOptionError
from ..geometry import PAPER_DESIGN
from ..geometry import Design

__all__ = ["DESIGN_BOX", "HELD", "PAPER_RATIOS", "assemblable", "design_from_ratios",
           "normalization", "ratio_axes", "ratios", "scaled"]

PAPER_RATIOS = (PAPER_DESIGN.e1 / PAPER_DESIGN.l, PAPER_DESIGN.e2 / PAPER_DESIGN.l)
"""(e1/l, e2/l) of the paper's design."""

HELD = {"H_over_l": PAPER_DESIGN.H / PAPER_DESIGN.l, "joint_limit": PAPER_DESIGN.joint_limit}
"""What the atlas holds at the paper's values: the tool length H/l and theta_Timax [rad]."""

DESIGN_BOX = {"e1_over_l": (0.05, 1.5), "e2_over_l": (0.05, 1.5)}
"""The ratios the atlas spans (both ends included). |e2 - e1| <= 1.45 l inside it: every
design is assemblable and meets the joint-limit bound 2 sin 50° = 1.53 at beta = gamma = 0."""


def design_from_ratios(e1_over_l, e2_over_l, l=PAPER_DESIGN.l, H_over_l=HELD["H_over_l"],
                       joint_limit=HELD["joint_limit"]):
    """The Design of ratios e1/l, e2/l at link length ``l`` [mm] (default the paper's),
    with H = H_over_l * l and the joint limit [rad] held at the paper's unless given."""
    return Design(l=float(l), e1=float(e1_over_l) * l, e2=float(e2_over_l) * l,
                  H=float(H_over_l) * l, joint_limit=float(joint_limit))


def ratios(design: Design):
    """(e1/l, e2/l) of a design."""
    return design.e1 / design.l, design.e2 / design.l


def scaled(design: Design, k):
    """The design with every length (l, e1, e2, H) multiplied by ``k`` > 0 (a similar
    mechanism: same joint angles at the pose (beta, gamma, k z0))."""
    k = float(k)
    if not (np.isfinite(k) and k > 0):
        raise InvalidDesignError(f"design: a scale factor must be positive, got {k}")
    return replace(design, l=design.l * k, e1=design.e1 * k, e2=design.e2 * k,
                   H=design.H * k)


def assemblable(e1_over_l, e2_over_l):
    """True where a branch can reach at all: |e2 - e1| < 2l (arrays broadcast)."""
    return np.abs(np.asarray(e2_over_l, float) - np.asarray(e1_over_l, float)) < 2.0


def ratio_axes(n, box=None):
    """The two ratio axes of an n x n atlas over ``box`` (default :data:`DESIGN_BOX`),
    ``numpy.linspace`` with both ends: (e1/l values, e2/l values)."""
    n = int(n)
    if n < 1:
        raise InvalidOptionError(f"atlas: n must be at least 1, got {n}")
    box = DESIGN_BOX if box is None else box
    axes = []
    for key in ("e1_over_l", "e2_over_l"):
        low, high = (float(v) for v in box[key])
        if not (0 < low <= high):
            raise InvalidOptionError(f"atlas: {key} range must satisfy 0 < low <= high, "
                                     f"got ({low}, {high})")
        axes.append(np.linspace(low, high, n) if n > 1 else np.array([(low + high) / 2]))
    return axes[0], axes[1]


def normalization(box=None):
    """The normalization as a JSON-ready dict (what the atlas command prints)."""
    box = DESIGN_BOX if box is None else box
    return {"unit": "l (the link length; designs built at the paper's l = "
                    f"{PAPER_DESIGN.l:g} mm)",
            "coordinates": ["e1/l", "e2/l"],
            "box": {k: list(v) for k, v in box.items()},
            "held": {"H/l": HELD["H_over_l"],
                     "joint_limit_deg": float(np.degrees(HELD["joint_limit"]))},
            "paper": {"e1/l": PAPER_RATIOS[0], "e2/l": PAPER_RATIOS[1]},
            "why": "a uniform scaling of every length leaves every joint angle, the "
                   "workspace conditions and Γ unchanged (poses (β, γ, k z0)); only the "
                   "ratios to the link length l fix a design's shape; volumes scale by k "
                   "(pose space) and k³ (tool tip)",
            "bounds": "|e2 - e1| < 2l (assembly) and |e2 - e1| <= 2l sin(θ_Timax) "
                      "(joint-angle limit at β = γ = 0) hold over the whole box"}
