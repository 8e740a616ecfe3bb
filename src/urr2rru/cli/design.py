"""``urr2rru design`` and ``urr2rru atlas``: the design space (beyond the paper).

``design`` evaluates one design over its whole workspace (defaults: the paper's);
``atlas`` evaluates an n x n grid of designs (ratios e1/l, e2/l at the paper's l) and
their Pareto front. With ``--json`` both print the records of
:meth:`urr2rru.design.DesignMetrics.record` (strict JSON: a missing value is null and the
record's ``missing`` says why).
"""

from __future__ import annotations

from concurrent.futures import ProcessPoolExecutor

import numpy as np

from ..design import GAMMA_READINGS
from ..design import PoseGrid
from ..design import evaluate
from ..design import normalization
from ..design.front import feasible
from ..design.front import pareto_mask
from ..design.sweep import BOOK_ATLAS
from ..design.sweep import DEFAULT_MAX_ATLAS_POSES
from ..design.sweep import AtlasSpec
from ..design.sweep import atlas as compute_atlas
from ..design.sweep import check_atlas_work
from ..errors import InvalidDesignError
from ..errors import InvalidOptionError
from ..workspace import READINGS
from .arguments import add_design
from .arguments import add_json
from .arguments import add_max_poses
from .arguments import count
from .arguments import design_from
from .arguments import number
from .arguments import positive

__all__ = ["atlas", "design", "register"]

MAX_ATLAS_N = 100
"""Largest atlas the command computes: 100 x 100 designs (about an hour on two cores)."""

MAX_WORKERS = 64
"""Most worker processes the command starts."""

UNITS = {"pose_volume": "rad^2 mm", "tool_tip_volume_mm3": "mm^3", "footprint_mm2": "mm^2",
         "share": "fraction of the workspace's pose-space volume",
         "forward_sigma_min": "smallest singular value of G_actuated diag(1, 1, l) / l^2 over "
                              "the workspace (dimensionless)"}


def _grid_options(p, angle_deg, length):
    p.add_argument("--angle-step-deg", type=number, default=angle_deg,
                   help=f"pose-grid step of beta, gamma [deg] (default {angle_deg:g})")
    p.add_argument("--length-step", type=number, default=length,
                   help=f"pose-grid step of z0 as a fraction of l (default {length:g})")
    p.add_argument("--reading", choices=READINGS, default="ends",
                   help="reading of the joint-angle limit of eq 36 (default: ends, cones at "
                        "both ends of every branch)")
    add_max_poses(p)


def register(subparsers):
    """Add ``design`` and ``atlas``."""
    p = subparsers.add_parser(
        "design", help="metrics of one design over its workspace (beyond the paper)",
        description="Workspace, good-transmission workspace (Γ >= 0.7) and global "
                    "transmission index under both readings of Γ, self-motion of the paper's "
                    "inputs and forward conditioning of the actuated joints, for one design.")
    _grid_options(p, 2.0, 0.02)
    add_json(p)
    add_design(p, joint_limit=True)
    p.set_defaults(handler=design)
    a = subparsers.add_parser(
        "atlas", help="metrics of an n x n grid of designs and their Pareto front",
        description="Designs e1/l, e2/l over the design box at the paper's l, H/l and joint "
                    "limit; the front of GTW share against workspace tool-tip volume.")
    spec = BOOK_ATLAS
    a.add_argument("--n", type=int, default=spec.n, help=f"designs per axis (default {spec.n})")
    _grid_options(a, float(np.degrees(spec.grid.angle_step)), spec.grid.length_step)
    a.add_argument("--limit-deg", type=number, default=float(np.degrees(spec.joint_limit)),
                   help="joint-angle limit theta_Timax [deg] of every design (default 50)")
    a.add_argument("--front-reading", choices=GAMMA_READINGS, default=GAMMA_READINGS[0],
                   help="reading of Γ of the front's GTW share (default: the paper's)")
    a.add_argument("--workers", type=int, default=1,
                   help="processes (default 1: in this process, on its worker threads)")
    a.add_argument("--max-total-poses", type=count, default=None,
                   help=f"refuse an atlas of more work, designs x poses of each design's "
                        f"lattice (default {DEFAULT_MAX_ATLAS_POSES:.0e}; estimated before "
                        "anything runs)")
    add_json(a)
    a.set_defaults(handler=atlas)


def _grid(args):
    positive(args, "angle_step_deg", "length_step")
    return PoseGrid(float(np.radians(args.angle_step_deg)), float(args.length_step),
                    max_poses=args.max_poses)


def _limit(args):
    if not (0 < args.limit_deg < 90 and np.radians(args.limit_deg) > 0):
        raise InvalidDesignError(f"{args.command}: --limit-deg must be in (0, 90) deg (and "
                                 f"not below 1e-300 deg), got {args.limit_deg:g}")
    return float(np.radians(args.limit_deg))


def design(args):
    """``urr2rru design``: the metrics of one design."""
    _limit(args)
    d = design_from(args)
    m = evaluate(d, _grid(args), (args.reading,))[args.reading]
    out = m.record()
    out["units"] = UNITS
    if args.json:
        return out
    w = out["workspace"]
    lines = [f"design l = {d.l:g}, e1 = {d.e1:g}, e2 = {d.e2:g}, H = {d.H:g} mm, limit "
             f"{out['design']['limit_deg']:g} deg; reading {args.reading}",
             f"workspace: {w['poses']} poses, tool-tip volume {w['tool_tip_volume_mm3']:.4g} mm^3"]
    for r in GAMMA_READINGS:
        g = out["gtw"][r]
        share = "—" if g["share"] is None else f"{100 * g['share']:.2f} %"
        gti = "—" if out["gti"][r] is None else f"{out['gti'][r]:.3f}"
        lines.append(f"{r}: GTW share {share}, GTW tool-tip volume "
                     f"{g['tool_tip_volume_mm3']:.4g} mm^3, GTI {gti}")
    lines.append(f"self-motion of the paper's inputs in the workspace: {out['self_motion']}")
    if out["forward_sigma_min"] is not None:
        lines.append(f"worst forward conditioning (actuated joints): "
                     f"{out['forward_sigma_min']:.4f}")
    return "\n".join(lines)


def atlas(args):
    """``urr2rru atlas``: an n x n atlas of designs and its Pareto front."""
    if not 1 <= args.n <= MAX_ATLAS_N:
        raise InvalidOptionError(f"atlas: --n must be in [1, {MAX_ATLAS_N}] designs per axis, "
                                 f"got {args.n}")
    if not 1 <= args.workers <= MAX_WORKERS:
        raise InvalidOptionError(f"atlas: --workers must be in [1, {MAX_WORKERS}], got "
                                 f"{args.workers}")
    spec = AtlasSpec(n=args.n, grid=_grid(args), readings=(args.reading,),
                     joint_limit=_limit(args))
    check_atlas_work(spec, args.max_total_poses)  # before any process starts
    # a progress bar on stderr when it is a terminal (progress=None), silent otherwise
    if args.workers > 1:
        with ProcessPoolExecutor(args.workers) as pool:
            result = compute_atlas(spec, pool, max_total_poses=args.max_total_poses,
                                   progress=None)
    else:
        result = compute_atlas(spec, max_total_poses=args.max_total_poses, progress=None)
    records = result.records(args.reading)
    gr = args.front_reading
    objectives = np.array([[np.nan, np.nan] if not feasible(m) else
                           [m.gtw_share[gr], m.tool_tip_volume] for m in records])
    on_front = pareto_mask(objectives)
    out = {"normalization": normalization(spec.box), "atlas": spec.describe(),
           "designs": [m.record() for m in records],
           "front": [m.record() for m, keep in zip(records, on_front) if keep],
           "front_objectives": {"maximize": [f"gtw.{gr}.share", "workspace.tool_tip_volume_mm3"],
                                "feasible": "at least 50 workspace poses, links at least "
                                            "0.05 l apart, no self-motion of the paper's "
                                            "inputs in the workspace"},
           "units": UNITS}
    if args.json:
        return out
    lines = [f"{len(records)} designs ({args.n} x {args.n}), reading {args.reading}; "
             f"front ({gr} GTW share vs workspace tool-tip volume): {len(out['front'])} designs"]
    for r in out["front"]:
        d = r["design"]
        share = r["gtw"][gr]["share"]
        lines.append(f"  e1/l = {d['e1'] / d['l']:.3f}, e2/l = {d['e2'] / d['l']:.3f}: GTW share "
                     f"{100 * share:.2f} %, tool-tip volume "
                     f"{r['workspace']['tool_tip_volume_mm3']:.4g} mm^3")
    return "\n".join(lines)
