"""``urr2rru ik`` and ``urr2rru fk``: the position analysis of §3 on the command line.

Degrees and millimetres on the command line and in the output."""

from __future__ import annotations

import argparse
import math

import numpy as np

from ..errors import InvalidOptionError
from ..errors import InvalidPoseError
from ..errors import NoSolutionError
from ..export.mjcf import conventions_text
from ..geometry import BRANCH_INPUT_NAMES
from ..geometry import branch_chords
from ..geometry import tool_tip
from ..position import forward_kinematics
from ..position import inverse_kinematics
from ..singularity import stretched_height
from .arguments import Failed
from .arguments import UsageError
from .arguments import add_design
from .arguments import add_json
from .arguments import design_from
from .arguments import input_angle
from .arguments import number
from .arguments import pose_command
from .arguments import pose_header
from .arguments import pose_inputs

__all__ = ["fk", "ik", "register"]


def register(subparsers):
    """Add ``ik`` and ``fk``."""
    p = pose_command(subparsers, "ik", "inverse kinematics of a pose (§3.1)", ik)
    p.epilog, p.formatter_class = conventions_text(), argparse.RawDescriptionHelpFormatter
    p = subparsers.add_parser("fk", help="forward kinematics: every assembly mode for the inputs",
                              epilog=conventions_text(),
                              formatter_class=argparse.RawDescriptionHelpFormatter)
    for name in BRANCH_INPUT_NAMES:
        p.add_argument(name, type=input_angle,
                       help=f"{name} [deg] ('-' for the input that --drop ignores)")
    p.add_argument("--drop", type=int, choices=(1, 2, 3, 4),
                   help="ignore this branch's input and predict it")
    p.add_argument("--tol", type=number, default=0.01,
                   help="precision of the four inputs [deg], in (0, 1] (default 0.01, "
                        "Table 1's rounding); three inputs (--drop) are solved exactly")
    p.add_argument("--certify", action="store_true",
                   help="prove the count by ball arithmetic (python-flint): a box around "
                        "each pose holding exactly one solution, or the reason it cannot")
    add_json(p)
    add_design(p)
    p.set_defaults(handler=fk)


def reach_numbers(design, b, g, z0):
    """The explorer's reach columns at a pose: 2l - |B_iA_i| [mm] (how much each chord may
    still grow) and the descent Δz0 [mm] left before each branch is fully stretched at the
    same beta, gamma (:func:`urr2rru.singularity.stretched_height` - z0; null with a reason
    where the branch never stretches at this tilt)."""
    chords = branch_chords(design, b, g, z0)
    margin = 2 * design.l - np.hypot(chords[:, 0], chords[:, 1])
    stretch = [float(stretched_height(b, g, k, design)) - z0 for k in (1, 2, 3, 4)]
    out = {"reach_margin_mm": [float(v) for v in margin],
           "stretch_distance_mm": [v if math.isfinite(v) else None for v in stretch]}
    missing = [k for k, v in zip((1, 2, 3, 4), stretch) if not math.isfinite(v)]
    if missing:
        out["stretch_distance_mm_reason"] = (
            f"branch{'es' if len(missing) > 1 else ''} {', '.join(map(str, missing))}: no "
            "height z0 > 0 stretches the branch at this beta, gamma")
    return out


def ik(args):
    """``urr2rru ik``: the inverse kinematics of a pose (eqs 19–20)."""
    b, g, z0, design, modes = pose_inputs(args)
    sol = inverse_kinematics(b, g, z0, design, modes=modes)
    out = {
        **pose_header(args, modes, sol.theta),
        "proximal_deg": [float(v) for v in np.degrees(sol.proximal)],
        "proximal_names": ["theta12", "theta22", "theta31", "theta41"],
        "joint_deg": [float(v) for v in np.degrees(sol.joint)],
        "elbows_mm": sol.elbows.tolist(),
        "platform_points_mm": sol.platform.tolist(),
        "tool_tip_mm": tool_tip(design, b, g, args.z0).tolist(),
        **reach_numbers(design, b, g, z0),
        "design": {"l": design.l, "e1": design.e1, "e2": design.e2, "H": design.H},
    }
    if args.json:
        return out
    lines = [f"pose: beta = {args.beta:g} deg, gamma = {args.gamma:g} deg, z0 = {args.z0:g} mm"
             f"  (modes {','.join(modes)})"]
    for name, v in zip(out["theta_names"], out["theta_deg"]):
        lines.append(f"  {name} = {v:10.4f} deg")
    lines.append("  tool tip = (" + ", ".join(f"{v:.3f}" for v in out["tool_tip_mm"]) + ") mm")
    lines.append("  2l - r = (" + ", ".join(f"{v:.3f}" for v in out["reach_margin_mm"]) + ") mm")
    lines.append("  descent to stretch = (" + ", ".join(
        "none" if v is None else f"{v:.3f}" for v in out["stretch_distance_mm"]) + ") mm")
    return "\n".join(lines)


def fk(args):
    """``urr2rru fk``: every assembly mode that reproduces the inputs (§3.2)."""
    design = design_from(args)
    theta_deg = [getattr(args, name) for name in BRANCH_INPUT_NAMES]
    missing = [i + 1 for i, v in enumerate(theta_deg) if math.isnan(v)]
    if missing and (args.drop is None or missing != [args.drop]):
        raise UsageError("urr2rru fk: an input given as '-' must be the one named by --drop")
    for name, v in zip(BRANCH_INPUT_NAMES, theta_deg):
        if not math.isnan(v) and not abs(v) <= 360:
            raise InvalidPoseError(f"fk: {name} = {v:g} deg is outside [-360, 360] deg")
    if not 0 < args.tol <= 1:
        raise InvalidOptionError(f"fk: --tol must be in (0, 1] deg, got {args.tol:g}")
    if args.certify:
        return _certified(args, theta_deg, design)
    sols = forward_kinematics(np.radians(theta_deg), design, drop=args.drop,
                              tol=np.radians(args.tol))
    out = {
        "inputs_deg": [None if math.isnan(v) else v for v in theta_deg],
        "drop": args.drop,
        "tol_deg": args.tol,
        "solutions": [{
            "beta_deg": float(np.degrees(s.beta)),
            "gamma_deg": float(np.degrees(s.gamma)),
            "z0_mm": s.z0,
            "residual_deg": float(np.degrees(s.residual)),
            "closure_mm": s.closure_mm,
            "modes": list(s.modes),
            "predicted_deg": None if s.predicted is None
            else {m: float(np.degrees(v)) for m, v in s.predicted.items()},
            **({"predicted_deg_reason": f"branch {args.drop} cannot reach this pose in some "
                                    "assembly mode, its input has no value"}
               if args.drop and s.predicted is None else {}),
            "conditioning": s.conditioning,
        } for s in sols],
    }
    if not sols:  # with --json the empty list is printed too, before the error line
        return Failed(out if args.json else None, NoSolutionError(
            "no pose reproduces these inputs" + ("" if args.drop else f" within {args.tol:g} deg")))
    if args.json:
        return out
    lines = [f"{len(sols)} solution(s):"]
    for s in out["solutions"]:
        pred = ""
        if s["predicted_deg"] is not None:
            pred = "  predicted theta: " + ", ".join(
                f"{m} {v:.4f}" for m, v in s["predicted_deg"].items())
        lines.append(f"  beta = {s['beta_deg']:9.4f} deg  gamma = {s['gamma_deg']:9.4f} deg  "
                     f"z0 = {s['z0_mm']:9.3f} mm  residual = {s['residual_deg']:.2e} deg  "
                     f"conditioning = {s['conditioning']:.3g}  "
                     f"modes {','.join(m or '-' for m in s['modes'])}{pred}")
    return "\n".join(lines)


def _certified(args, theta_deg, design):
    """``urr2rru fk --certify``: the proven count and boxes (:mod:`urr2rru.position.certify`)."""
    from ..position.certify import certify_forward_kinematics

    c = certify_forward_kinematics(np.radians(theta_deg), design, drop=args.drop,
                                   tol=np.radians(args.tol))
    out = {
        "inputs_deg": [None if math.isnan(v) else v for v in theta_deg],
        "drop": args.drop,
        "tol_deg": args.tol,
        "certified": c.certified,
        "certified_count": c.certified_count,
        # not certified: the count is null, with why; certified: no reason at all (a null
        # would need a reason of its own, strict JSON's rule)
        **({} if c.certified else {"certified_count_reason": c.reason, "reason": c.reason}),
        "solutions": [{"beta_deg": float(np.degrees(s.beta)),
                       "gamma_deg": float(np.degrees(s.gamma)), "z0_mm": s.z0,
                       "box": s.box, "route": list(s.route), "modes": list(s.modes)}
                      for s in c.solutions],
    }
    if c.certified and not c.solutions:
        return Failed(out if args.json else None, NoSolutionError(
            "no pose reproduces these inputs (certified)"
            + ("" if args.drop else f" within {args.tol:g} deg")))
    if args.json:
        return out
    if not c.certified:
        return f"not certified: {c.reason}"
    lines = [f"{c.certified_count} solution(s), certified (each box holds exactly one):"]
    for s in out["solutions"]:
        b = s["box"]
        modes = ",".join(m or "-" for m in s["modes"])
        lines.append("  " + "  ".join(f"{k} in [{lo:.9f}, {hi:.9f}]"
                                      for k, (lo, hi) in b.items()) + f"  modes {modes}")
    return "\n".join(lines)
