"""``urr2rru lti``: the transmission analysis of §7 on the command line."""

from __future__ import annotations

import numpy as np

from ..transmission import COMBINATIONS
from ..transmission import READINGS
from ..transmission import local_transmission_index
from .arguments import design_from
from .arguments import pose_command

__all__ = ["lti", "register"]


def register(subparsers):
    """Add ``lti``."""
    p = pose_command(subparsers, "lti", "local transmission index at a pose (§7)", lti,
                     modes=False)
    p.add_argument("--reading", choices=READINGS, default=READINGS[0],
                   help="how the redundancy counts in Γ (default: the paper's minimum)")


def lti(args):
    """``urr2rru lti``: the local transmission index at a pose (§7)."""
    design = design_from(args)
    r = local_transmission_index(np.radians(args.beta), np.radians(args.gamma), args.z0, design,
                                 reading=args.reading)
    eta = {}
    for c, (i, j) in enumerate(COMBINATIONS):
        drive = [k for k in (1, 2, 3, 4) if k not in (i, j)]
        eta[f"locked {i},{j}"] = {f"branch {k}": float(r["eta"][c, n])
                                  for n, k in enumerate(drive)}
    out = {
        "pose": {"beta_deg": args.beta, "gamma_deg": args.gamma, "z0_mm": args.z0},
        "lambda": [float(v) for v in r["lambda"]],
        "eta": eta,
        "Gamma": float(r["Gamma"]),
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
    if args.json:
        return out
    lines = ["lambda = " + ", ".join(f"{v:.4f}" for v in out["lambda"])]
    for name, vals in eta.items():
        lines.append(f"  {name}: " + ", ".join(f"eta({k}) = {v:.4f}" for k, v in vals.items()))
    lines.append(f"Gamma ({args.reading}) = {out['Gamma']:.4f}")
    return "\n".join(lines)
