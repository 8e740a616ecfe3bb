"""Subcommands ``urr2rru jacobian`` and ``urr2rru singularity`` (§4–5).

To be wired into :mod:`urr2rru.cli`: ``register(subparsers, parser_class)`` adds
both subparsers with ``set_defaults(handler=...)``; the main CLI calls
``args.handler(args)`` and prints the returned dict as JSON or the string.
Degrees and millimetres on the command line; J columns are beta [rad],
gamma [rad], z0 [mm].
"""

from __future__ import annotations


import numpy as np

from .errors import Urr2rruError

from .cli import _add_design as _design_args
from .cli import _design, _modes, _number

__all__ = ["register", "jacobian_handler", "singularity_handler"]


def register(subparsers, parser_class=None):
    """Add ``jacobian`` and ``singularity`` to an argparse subparsers object.

    ``parser_class`` is accepted for the main CLI's interface; the subparsers
    object already creates its parsers with the class it was given.
    """
    jac = subparsers.add_parser("jacobian", help="T, G and J = T^-1 G of a pose (eqs 29-30)")
    jac.add_argument("beta", type=_number, help="rotation about Y [deg]")
    jac.add_argument("gamma", type=_number, help="rotation about u [deg]")
    jac.add_argument("z0", type=_number, help="platform height below the base [mm]")
    jac.add_argument("--modes", default="out,out,out,out",
                     help="assembly mode of each branch (default out,out,out,out)")
    jac.add_argument("--json", action="store_true", help="print JSON")
    _design_args(jac)
    jac.set_defaults(handler=jacobian_handler)

    sing = subparsers.add_parser("singularity",
                                 help="search the box of §5 for forward singularities")
    sing.add_argument("--beta", type=_number, nargs=2, default=(-50.0, 50.0),
                      metavar=("LOW", "HIGH"), help="beta range [deg] (default -50 50)")
    sing.add_argument("--gamma", type=_number, nargs=2, default=(-50.0, 50.0),
                      metavar=("LOW", "HIGH"), help="gamma range [deg] (default -50 50)")
    sing.add_argument("--z0", type=_number, nargs=2, default=(250.0, 650.0),
                      metavar=("LOW", "HIGH"), help="z0 range [mm] (default 250 650)")
    sing.add_argument("--step-deg", type=_number, default=1.0, help="angle step [deg]")
    sing.add_argument("--step-mm", type=_number, default=2.0, help="z0 step [mm]")
    sing.add_argument("--modes", default="out,out,out,out",
                      help="assembly mode of each branch (default out,out,out,out)")
    sing.add_argument("--json", action="store_true", help="print JSON")
    _design_args(sing)
    sing.set_defaults(handler=singularity_handler)
    return jac, sing


def _rows(a):
    return [[float(v) for v in row] for row in np.asarray(a)]


def jacobian_handler(args):
    """T, G, J, the actuated-joint Jacobian and the tool-tip Jacobian of one pose."""
    from .velocity import tool_tip_jacobian, velocity_matrices
    modes = _modes(args.modes, "jacobian")
    design = _design(args)
    b, g = np.radians(args.beta), np.radians(args.gamma)
    m = velocity_matrices(b, g, args.z0, design, modes=modes)
    out = {
        "pose": {"beta_deg": args.beta, "gamma_deg": args.gamma, "z0_mm": args.z0},
        "modes": list(modes),
        "theta_deg": [float(v) for v in np.degrees(m.theta)],
        "theta_names": ["theta13", "theta23", "theta32", "theta42"],
        "joint_deg": [float(v) for v in np.degrees(m.joint)],
        "T": [float(v) for v in m.T],
        "G": _rows(m.G),
        "J": _rows(m.J),
        "J_actuated": _rows(m.J_actuated),
        "tool_tip_jacobian": _rows(tool_tip_jacobian(b, g, args.z0, design)),
        "reach": [float(v) for v in m.reach],
        "units": {"T": "mm^2 (T11, T22, T33, T44)", "G": "mm^2/rad, mm^2/rad, mm",
                  "J": "columns beta [rad/rad], gamma [rad/rad], z0 [rad/mm]",
                  "J_actuated": "d(relative middle-joint angle)/d(beta, gamma, z0), same units",
                  "tool_tip_jacobian": "rows X, Y, Z; columns mm/rad, mm/rad, mm/mm",
                  "reach": "|B_iA_i| / 2l (1 = inverse singular)"},
        "convention": "T theta' = G x' (eq 29) with T = -1/2 dF/dtheta, G = 1/2 dF/dx of eqs "
                      "21-24; theta are absolute distal-link angles, joint the actuated angles",
    }
    if args.json:
        return out
    lines = [f"pose: beta = {args.beta:g} deg, gamma = {args.gamma:g} deg, z0 = {args.z0:g} mm"]
    for name, t, row in zip(out["theta_names"], out["T"], out["J"]):
        lines.append(f"  {name}: T = {t:12.2f} mm^2   J = [" + ", ".join(
            f"{v:10.5f}" for v in row) + "]")
    return "\n".join(lines)


def singularity_handler(args):
    """Summary of the forward-singularity search over a box (the paper's by default)."""
    from .singularity import search_box
    modes = _modes(args.modes, "singularity")
    if args.step_deg <= 0 or args.step_mm <= 0:
        raise Urr2rruError("urr2rru singularity: steps must be positive")
    box = {"beta": tuple(np.radians(args.beta)), "gamma": tuple(np.radians(args.gamma)),
           "z0": tuple(args.z0)}
    step = (np.radians(args.step_deg), np.radians(args.step_deg), args.step_mm)
    result = search_box(_design(args), box=box, step=step, modes=modes)
    out = result.summary()
    out["notes"] = ("sigma_min of G diag(1,1,l)/l^2 (G_*) and of J diag(1,1,l) (J_*), "
                    "dimensionless; *_paper: the paper's inputs (absolute distal angles), "
                    "*_actuated: the relative middle-joint angles; unreachable poses excluded")
    if args.json:
        return out
    lines = [f"{out['grid']['poses']} poses, {100 * out['reachable_share']:.1f}% reachable"]
    for key, v in out["measures"].items():
        a = v["at"]
        lines.append(f"  {key:11s} min sigma = {v['sigma_min']:.3e} at beta = "
                     f"{a['beta_deg']:.1f} deg, gamma = {a['gamma_deg']:.1f} deg, "
                     f"z0 = {a['z0_mm']:.1f} mm")
    return "\n".join(lines)
