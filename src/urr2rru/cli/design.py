"""``urr2rru design`` and ``urr2rru atlas``: the design space (beyond the paper).

``design`` evaluates one design over its whole workspace (defaults: the paper's) on every
index of the list (``indices`` prints it: :mod:`urr2rru.design.indices`);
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
from ..design.indices import INDICES
from ..design.indices import describe_indices
from ..design.sweep import BOOK_ATLAS
from ..design.sweep import AtlasSpec
from ..design.sweep import atlas as compute_atlas
from ..errors import InvalidDesignError
from ..errors import InvalidOptionError
from ..workspace import READINGS
from .arguments import add_design
from .arguments import add_json
from .arguments import add_max_poses
from .arguments import design_from
from .arguments import number
from .arguments import positive

__all__ = ["atlas", "design", "indices", "register"]

MAX_ATLAS_N = 100
"""Largest atlas the command computes: 100 x 100 designs (about an hour on two cores)."""

MAX_WORKERS = 64
"""Most worker processes the command starts."""

UNITS = {"pose_volume": "rad^2 mm", "tool_tip_volume_mm3": "mm^3", "footprint_mm2": "mm^2",
         "share": "fraction of the workspace's pose-space volume",
         "forward_sigma_min": "smallest singular value of G_actuated diag(1, 1, l) / l^2 over "
                              "the workspace (dimensionless)"}


def _units():
    """The units of the record's keys: those of the grouped keys, then every index's."""
    return {**UNITS, **{ix.name: ix.units for ix in INDICES}}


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
    add_json(a)
    a.set_defaults(handler=atlas)
    i = subparsers.add_parser(
        "indices", help="the indices of the design space (names, units, scaling, direction)",
        description="The list of the indices every design is evaluated on (the keys of "
                    "`design --json`, the atlas's records and the optimizer's objectives): "
                    "name, units, scaling under a change of length unit (value x k^p when "
                    "every length is x k), which direction is better, readings of Γ.")
    add_json(i)
    i.set_defaults(handler=indices)


def _grid(args):
    positive(args, "angle_step_deg", "length_step")
    return PoseGrid(float(np.radians(args.angle_step_deg)), float(args.length_step),
                    max_poses=args.max_poses)


def _limit(args):
    if not 0 < args.limit_deg <= 90:
        raise InvalidDesignError(f"--limit-deg must be in (0, 90], got {args.limit_deg:g}")
    return float(np.radians(args.limit_deg))


def design(args):
    """``urr2rru design``: the metrics of one design."""
    _limit(args)
    d = design_from(args)
    m = evaluate(d, _grid(args), (args.reading,))[args.reading]
    out = m.record()
    out["units"] = _units()
    if args.json:
        return out
    lines = [f"design l = {d.l:g}, e1 = {d.e1:g}, e2 = {d.e2:g}, H = {d.H:g} mm, limit "
             f"{out['design']['limit_deg']:g} deg; reading {args.reading}"]
    for ix in INDICES:
        value = out[ix.name]
        if ix.readings is None:
            shown = _value_text(value)
        else:
            shown = ", ".join(f"{r} {_value_text(value[r])}" for r in ix.readings)
        lines.append(f"{ix.name} [{ix.units}]: {shown}")
    lines.append(f"self-motion of the paper's inputs in the workspace: {out['self_motion']}")
    return "\n".join(lines)


def _value_text(value):
    return "—" if value is None else f"{value:.6g}"


def indices(args):
    """``urr2rru indices``: the list of the design space's indices."""
    listed = describe_indices()
    if args.json:
        return {"indices": listed}
    lines = [f"{'name':<24} {'units':<10} {'scaling':>7} {'better':>6}  readings / description"]
    for ix in listed:
        readings = "" if ix["readings"] is None else "[" + ", ".join(ix["readings"]) + "] "
        lines.append(f"{ix['name']:<24} {ix['units']:<10} {'k^' + format(ix['scaling'], 'g'):>7}"
                     f" {ix['direction']:>6}  {readings}{ix['description']}")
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
    if args.workers > 1:
        with ProcessPoolExecutor(args.workers) as pool:
            result = compute_atlas(spec, pool)
    else:
        result = compute_atlas(spec)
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
           "units": _units()}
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
