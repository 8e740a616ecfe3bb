"""``urr2rru export --mjcf``: the design as a MuJoCo model (MJCF), assembled at a pose.

Degrees and millimetres on the command line; the model is in metres (see
:mod:`urr2rru.export.mjcf`). The XML goes to stdout, or to the file of ``-o``."""

from __future__ import annotations

import argparse
from types import SimpleNamespace

import numpy as np

from ..export.mjcf import ELBOW_MODES
from ..export.mjcf import LENGTH_SCALE
from ..export.mjcf import conventions_text
from ..export.mjcf import home_pose
from ..export.mjcf import mjcf_model
from ..export.mjcf import write_mjcf
from .arguments import UsageError
from .arguments import add_design
from .arguments import add_modes
from .arguments import design_from
from .arguments import modes_from
from .arguments import number
from .arguments import pose_radians

__all__ = ["export", "register"]

EPILOG = ("The model: four chains from the world, the platform a free body, each chain's end "
          "body welded to it\n(weld branch<i>_weld); elbows held by the joint equalities "
          "elbow<i>_lock (--elbows locked) or the\nposition actuators elbow<i>_servo "
          f"(--elbows servo); frame O-XYZ with Z down, gravity +Z; metres\n(= mm x "
          f"{LENGTH_SCALE:g}); the keyframe 'pose' is the assembled pose. Every hinge's "
          "qpos is the package's angle:\n\n" + conventions_text())


def register(subparsers):
    """Add ``export``."""
    p = subparsers.add_parser("export", help="the design as a MuJoCo model (--mjcf)",
                              epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--mjcf", action="store_true", help="write MJCF, MuJoCo's XML (the format)")
    p.add_argument("--pose", nargs=3, type=number, metavar=("BETA", "GAMMA", "Z0"),
                   help="the pose the model is assembled at [deg, deg, mm] (default: beta = "
                        "gamma = 0, z0 = min(1.375 l, 0.7 (4 l^2 - (e2 - e1)^2)^0.5), 550 mm "
                        "for the paper's design)")
    add_modes(p)
    p.add_argument("--elbows", choices=ELBOW_MODES, default="locked",
                   help="what holds the elbows when the model loads (default locked: the "
                        "joint equalities; servo: the position actuators; free: neither)")
    p.add_argument("-o", "--output", metavar="FILE", help="write the model here (default: stdout)")
    add_design(p)
    p.set_defaults(handler=export)


def export(args):
    """``urr2rru export``: the MJCF text, or one line saying where it was written."""
    if not args.mjcf:
        raise UsageError("urr2rru export: choose the format: --mjcf (MuJoCo)")
    design = design_from(args)
    modes = modes_from(args)
    if args.pose is None:
        pose = home_pose(design)
    else:
        pose = pose_radians(SimpleNamespace(beta=args.pose[0], gamma=args.pose[1],
                                            z0=args.pose[2]))
    if args.output is None:
        return mjcf_model(design, pose, modes, args.elbows).rstrip("\n")
    write_mjcf(args.output, design, pose, modes, args.elbows)
    return (f"wrote {args.output}: MuJoCo model (MJCF, metres) of l = {design.l:g}, e1 = "
            f"{design.e1:g}, e2 = {design.e2:g}, H = {design.H:g} mm at beta = "
            f"{np.degrees(float(pose[0])):g} deg, gamma = {np.degrees(float(pose[1])):g} deg, "
            f"z0 = {float(pose[2]):g} mm, "
            f"modes {','.join(modes)}, elbows {args.elbows}")
