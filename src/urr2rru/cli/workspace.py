"""``urr2rru workspace``: the workspace search of §6 on a grid.

Degrees and millimetres on the command line and in the output. With ``--json`` the
handler returns ``{"grid": {...}, "variants": {"reach": {...}, <reading>: {...}}}``;
``reach`` applies reach and the singularity exclusion only, every other variant adds
one reading of the joint-angle limit of eq 36 (see :mod:`urr2rru.workspace`).
"""

from __future__ import annotations

import time

import numpy as np

from .. import workspace as W
from ..errors import InvalidOptionError
from ..errors import InvalidPoseError
from ..grid import pose_axes
from .arguments import add_design
from .arguments import add_json
from .arguments import add_max_poses
from .arguments import design_from
from .arguments import jsonable
from .arguments import number
from .arguments import positive

__all__ = ["register", "workspace"]


def register(subparsers):
    """Add ``workspace``."""
    p = subparsers.add_parser(
        "workspace", help="workspace search on a pose grid (§6, eqs 35–37)",
        description="Search the pose box of eq 37 (or a wider one) on a grid and report the "
                    "reachable ranges, tool-tip extents and volumes of every variant.")
    p.add_argument("--step-deg", type=number, default=1.0, help="grid step of beta, gamma "
                   "[deg] (default 1)")
    p.add_argument("--step-mm", type=number, default=2.0, help="grid step of z0 [mm] "
                   "(default 2)")
    p.add_argument("--box", choices=("eq37", "wide"), default="eq37",
                   help="eq37: the printed pose ranges; wide: |beta|, |gamma| <= 85 deg, "
                        "l/100 <= z0 <= 2l")
    p.add_argument("--z0-min", type=number, help="override the box's lowest z0 [mm]")
    p.add_argument("--z0-max", type=number, help="override the box's highest z0 [mm]")
    p.add_argument("--margin-deg", type=number, default=None,
                   help="singularity exclusion: every branch's bend angle in "
                        "[margin, 180 - margin] [deg] (default 5)")
    add_max_poses(p)
    add_json(p)
    add_design(p, joint_limit=True)
    p.set_defaults(handler=workspace)


def workspace(args):
    """``urr2rru workspace``: run the search and summarise every variant."""
    design = design_from(args)
    positive(args, "step_deg", "step_mm")
    if args.margin_deg is not None and not 0 <= args.margin_deg < 90:
        raise InvalidOptionError(f"workspace: --margin-deg must be in [0, 90) deg, got "
                                 f"{args.margin_deg:g}")
    margin = W.SINGULARITY_MARGIN if args.margin_deg is None else np.radians(args.margin_deg)
    box = dict(W.eq37_box(design) if args.box == "eq37" else W.wide_box(design))
    z_lo, z_hi = box["z0"]
    if args.z0_min is not None:
        z_lo = args.z0_min
    if args.z0_max is not None:
        z_hi = args.z0_max
    if not z_lo > 0:
        raise InvalidPoseError(f"workspace: z0 must be > 0 mm, got lowest z0 = {z_lo:g}")
    if not z_hi >= z_lo:
        raise InvalidOptionError(f"workspace: the z0 range is empty: lowest {z_lo:g} mm > "
                                 f"highest {z_hi:g} mm")
    box["z0"] = (z_lo, z_hi)
    axes = pose_axes(box, np.radians(args.step_deg), args.step_mm, args.max_poses,
                     "workspace search", 1 + 4 * len(W.READINGS))
    t0 = time.perf_counter()
    res = W.search(*axes, design, margin=margin, max_poses=args.max_poses)
    seconds = time.perf_counter() - t0
    grid = {
        "box": args.box,
        "beta_deg": [float(np.degrees(axes[0][0])), float(np.degrees(axes[0][-1]))],
        "gamma_deg": [float(np.degrees(axes[1][0])), float(np.degrees(axes[1][-1]))],
        "z0_mm": [float(axes[2][0]), float(axes[2][-1])],
        "step_deg": args.step_deg, "step_mm": args.step_mm,
        "shape": [int(a.size) for a in axes],
        "points": int(np.prod([a.size for a in axes])),
        "joint_limit_deg": args.limit_deg,
        "singularity_margin_deg": float(np.degrees(margin)),
        "design_mm": {"l": design.l, "e1": design.e1, "e2": design.e2, "H": design.H},
        "H_mm": args.H, "assembly_mode": "out", "search_seconds": seconds,
    }
    variants = {v: jsonable(res.summary(v)) for v in W.VARIANTS}
    out = {"grid": grid, "variants": variants}
    if args.json:
        return out
    lines = [f"grid {'x'.join(map(str, grid['shape']))} = {grid['points']} poses "
             f"({args.box} box), searched in {seconds:.2f} s"]
    for v, s in variants.items():
        if not s["points"]:
            lines.append(f"  {v:9s} empty")
            continue
        t = s["tool_tip_mm"]
        lines.append(
            f"  {v:9s} {s['points']:8d} poses  beta {_r(s['beta_deg'])} deg  gamma "
            f"{_r(s['gamma_deg'])} deg  z0 {_r(s['z0_mm'])} mm  tip x {_r(t['x'])} y "
            f"{_r(t['y'])} z {_r(t['z'])} mm  V_tip {s['tool_tip_volume_mm3'] / 1e6:.3f} dm^3")
    return "\n".join(lines)


def _r(pair):
    return f"[{pair[0]:.1f}, {pair[1]:.1f}]"
