"""``urr2rru lti``: the transmission analysis of §7 on the command line."""

from __future__ import annotations

import numpy as np

from ..transmission import COMBINATIONS
from ..transmission import PARALLEL
from ..transmission import READINGS
from ..transmission import local_transmission_index
from .arguments import design_from
from .arguments import pose_command
from .arguments import pose_radians

__all__ = ["lti", "register"]


def register(subparsers):
    """Add ``lti``."""
    p = pose_command(subparsers, "lti", "local transmission index at a pose (§7)", lti,
                     modes=False)
    p.add_argument("--reading", choices=READINGS, default=READINGS[0],
                   help="how the redundancy counts in Γ (default: the paper's minimum)")


def _eta_entry(eta, cond, c, drive, locked):
    """One lock combination of the JSON: η of its two driving branches, the lock's
    conditioning (the sine between the locked branches' normals), and null with a reason
    where the output twist is not unique."""
    entry = {f"branch {k}": float(eta[c, n]) for n, k in enumerate(drive)}
    entry["conditioning"] = float(cond[c])
    if not np.isfinite(cond[c]):
        entry["conditioning"] = None
        entry["conditioning_reason"] = (f"locks {locked[0]},{locked[1]}: the locked branches' "
                                        "normals are not defined at this pose (underflow)")
    if not np.all(np.isfinite(eta[c])):
        for k in drive:
            entry[f"branch {k}"] = None
        entry["reason"] = (
            f"locks {locked[0]},{locked[1]}: the 5-system (Table 3) has rank < 5 "
            f"(conditioning {cond[c]:.1e}), the output twist is not unique"
            if cond[c] <= PARALLEL else
            f"locks {locked[0]},{locked[1]}: the output twist leaves the platform joint of a "
            "driving branch at rest, its eta is 0/0")
    return entry


def lti(args):
    """``urr2rru lti``: the local transmission index at a pose (§7)."""
    b, g, z0 = pose_radians(args)
    design = design_from(args)
    r = local_transmission_index(b, g, z0, design, reading=args.reading)
    eta = {}
    for c, (i, j) in enumerate(COMBINATIONS):
        drive = [k for k in (1, 2, 3, 4) if k not in (i, j)]
        eta[f"locked {i},{j}"] = _eta_entry(r["eta"], r["conditioning"], c, drive, (i, j))
    undefined = [name for name, e in eta.items() if "reason" in e]
    gamma = float(r["Gamma"])
    out = {
        "pose": {"beta_deg": args.beta, "gamma_deg": args.gamma, "z0_mm": args.z0},
        "lambda": [float(v) for v in r["lambda"]],
        "eta": eta,
        "Gamma": gamma if np.isfinite(gamma) else None,
        "reading": args.reading,
        "assumptions": [
            "transmission wrench of branch i: unit force along the chord B_iA_i (reciprocal "
            "to its passive joints)",
            "lambda_i = |$I_i o $T_i| / max, max over forces through A_i = l (the link length)",
            "two branches locked (actuators held): output twist reciprocal to their "
            "transmission wrenches and to the three independent constraint wrenches",
            "eta = |$O o $T_k| / |velocity of A_k under $O| for each driving branch k",
            "Gamma = min of all lambda and eta (paper) or min(min lambda, max over lock "
            "combinations of the smaller eta) (best-combination)",
        ],
    }
    if out["Gamma"] is None:
        out["Gamma_reason"] = (f"eta undefined for {', '.join(undefined)} (5-system of rank "
                               f"< 5): Gamma under the {args.reading} reading does not exist")
    if args.json:
        return out
    lines = ["lambda = " + ", ".join(f"{v:.4f}" for v in out["lambda"])]
    for name, vals in eta.items():
        if "reason" in vals:
            lines.append(f"  {name}: eta undefined ({vals['reason']})")
            continue
        lines.append(f"  {name}: " + ", ".join(f"eta({k}) = {v:.4f}" for k, v in vals.items()
                                               if k.startswith("branch")))
    shown = "undefined" if out["Gamma"] is None else f"{out['Gamma']:.4f}"
    lines.append(f"Gamma ({args.reading}) = {shown}")
    return "\n".join(lines)
