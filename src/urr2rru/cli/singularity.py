"""``urr2rru singularity``: the forward-singularity search of §5 over a box of poses."""

from __future__ import annotations

import numpy as np

from ..errors import InvalidPoseError
from ..paper.singularity import SINGULARITY_BOX_PRINTED
from ..singularity import search_box
from .arguments import add_design
from .arguments import add_json
from .arguments import add_max_poses
from .arguments import add_modes
from .arguments import angle_range
from .arguments import design_from
from .arguments import modes_from
from .arguments import number
from .arguments import positive

__all__ = ["register", "singularity"]


def register(subparsers):
    """Add ``singularity``."""
    p = subparsers.add_parser("singularity", help="search the box of §5 for forward singularities")
    box = SINGULARITY_BOX_PRINTED
    for name, key, unit in (("--beta", "beta_deg", "deg"), ("--gamma", "gamma_deg", "deg"),
                            ("--z0", "z0_mm", "mm")):
        p.add_argument(name, type=number, nargs=2, default=box[key], metavar=("LOW", "HIGH"),
                       help=f"{name[2:]} range [{unit}] (default: the paper's, "
                            f"{box[key][0]:g} {box[key][1]:g})")
    p.add_argument("--step-deg", type=number, default=1.0, help="angle step [deg]")
    p.add_argument("--step-mm", type=number, default=2.0, help="z0 step [mm]")
    add_max_poses(p)
    add_modes(p)
    add_json(p)
    add_design(p)
    p.set_defaults(handler=singularity)


def singularity(args):
    """``urr2rru singularity``: the forward-singularity search over a box (§5)."""
    modes = modes_from(args)
    positive(args, "step_deg", "step_mm")
    z_low, z_high = args.z0
    if not 0 < z_low <= z_high:
        raise InvalidPoseError(f"singularity: --z0 LOW HIGH needs 0 < LOW <= HIGH [mm], got "
                               f"{z_low:g} {z_high:g}")
    box = {"beta": angle_range(args, "beta"), "gamma": angle_range(args, "gamma"),
           "z0": (z_low, z_high)}
    step = (np.radians(args.step_deg), np.radians(args.step_deg), args.step_mm)
    result = search_box(design_from(args), box=box, step=step, modes=modes,
                        max_poses=args.max_poses)
    out = result.summary()
    out["notes"] = ("sigma_min of G diag(1,1,l)/l^2 (G_*) and of J diag(1,1,l) (J_*), "
                    "dimensionless; *_paper: the paper's inputs (absolute distal angles), "
                    "*_actuated: the relative middle-joint angles; unreachable poses excluded")
    if args.json:
        return out
    lines = [f"{out['grid']['poses']} poses, {100 * out['reachable_share']:.1f}% reachable"]
    for key, v in out["measures"].items():
        a = v["at"]
        if a is None:
            lines.append(f"  {key:11s} undefined: {v['reason']}")
            continue
        lines.append(f"  {key:11s} min sigma = {v['sigma_min']:.3e} at beta = "
                     f"{a['beta_deg']:.1f} deg, gamma = {a['gamma_deg']:.1f} deg, "
                     f"z0 = {a['z0_mm']:.1f} mm")
    return "\n".join(lines)
