"""``urr2rru stiffness`` and ``urr2rru accuracy``: the 6×6 stiffness of the machine by
virtual joints and the tool tip's accuracy under joint tolerances and actuator errors
(beyond the paper, :mod:`urr2rru.stiffness`)."""

from __future__ import annotations

import argparse

import numpy as np

from ..stiffness import ARCSEC
from ..stiffness import DEFAULT_ACTUATOR_TOL
from ..stiffness import DEFAULT_JOINT_TOL
from ..stiffness import ORDER
from ..stiffness import PARAMETERS
from ..stiffness import POINTS
from ..stiffness import accuracy as accuracy_at
from ..stiffness import decoupled
from ..stiffness import default_parameters
from ..stiffness import pose_rate_displacements
from ..stiffness import stiffness_matrix
from ..stiffness import subset_stiffness
from ..velocity import POSE_NAMES
from .arguments import count
from .arguments import number
from .arguments import pose_command
from .arguments import pose_inputs

__all__ = ["accuracy", "register", "stiffness"]

UNITS = {"K": {"translation-force": "N/mm", "rotation-force and translation-moment": "N",
               "rotation-moment": "N mm/rad"},
         "E": "N/mm^2", "G": "N/mm^2", "link_diameter": "mm", "k_actuator": "N mm/rad"}

MODEL = [
    "virtual-joint method (Pashkevich, Chablat & Wenger 2009): per branch "
    "K0 = (J_theta K_theta^-1 J_theta^T)^-1, K_i = K0 - K0 J_q (J_q^T K0 J_q)^-1 J_q^T K0, "
    "K = sum of K_i, all twists at the chosen point",
    "links: Euler-Bernoulli cylinders (axial, two bendings, torsion) clamped at their "
    "proximal joint; actuated elbows: torsion springs k_actuator; other joints ideal; "
    "base and platform rigid",
    "displacement: translation of the point then rotation vector, fixed frame; K maps it "
    "to the holding wrench, force then moment about the point",
    "defaults: steel (E 210000, G 81000 N/mm^2), link diameter 0.05 l, k_actuator "
    "1e7 N mm/rad x (l / 400 mm)^3",
]


def register(subparsers):
    """Add ``stiffness`` and ``accuracy``."""
    p = pose_command(subparsers, "stiffness", "6x6 stiffness at a pose by virtual joints",
                     stiffness)
    p.add_argument("--at", choices=POINTS, default="o",
                   help="the point K is written at: o (mid A1A2, default) or tip (tool tip D)")
    _add_parameters(p)
    p.add_argument("--rigid-links", action="store_true",
                   help="the actuation-only limit (rigid links): K is then singular in the "
                        "three constrained directions")
    p = pose_command(subparsers, "accuracy", "tool-tip accuracy at a pose under joint "
                     "tolerances and actuator errors", accuracy)
    p.add_argument("--joint-tol", type=number, default=DEFAULT_JOINT_TOL,
                   help=f"joint-position tolerance [mm] (default {DEFAULT_JOINT_TOL})")
    p.add_argument("--actuator-tol", type=number, default=DEFAULT_ACTUATOR_TOL,
                   help=f"actuator error bound [arcsec] (default {DEFAULT_ACTUATOR_TOL:g})")
    p.add_argument("--samples", type=count, default=10000,
                   help="Monte Carlo samples (default 10000, at most 1e7)")
    p.add_argument("--seed", type=_seed, default=0, help="random seed (default 0)")
    p.add_argument("--k-actuator", type=number, default=None,
                   help="actuator stiffness [N mm/rad] (default 1e7 x (l / 400 mm)^3)")


def _seed(text):
    """A whole number >= 0 (argparse type)."""
    value = number(text)
    if value < 0 or value != int(value) or value >= 2 ** 63:
        raise argparse.ArgumentTypeError(f"not a whole number >= 0: {text!r}")
    return int(value)


def _add_parameters(p):
    g = p.add_argument_group("stiffness model (defaults: steel, d = 0.05 l)")
    g.add_argument("--E", type=number, default=None, help="Young's modulus [N/mm^2]")
    g.add_argument("--G", type=number, default=None, help="shear modulus [N/mm^2]")
    g.add_argument("--link-diameter", type=number, default=None, help="link diameter [mm]")
    g.add_argument("--k-actuator", type=number, default=None,
                   help="actuator stiffness [N mm/rad]")


def _eigen(values, directions, units):
    return {"values": [float(v) for v in values], "units": units,
            "directions": [[float(x) for x in directions[:, k]] for k in range(3)]}


def _ratios(K, Ksub, U):
    """u_kᵀ K u_k / u_kᵀ K_sub u_k along the columns u_k of U."""
    num = np.einsum("ik,ij,jk->k", U, K, U)
    den = np.einsum("ik,ij,jk->k", U, Ksub, U)
    return [float(n / d) if d > 0 and np.isfinite(n / d) else None for n, d in zip(num, den)]


def stiffness(args):
    """``urr2rru stiffness``: K at a pose, its eigen-stiffnesses, the worst compliance and
    the comparison with the three-actuator subsets."""
    b, g, z0, design, modes = pose_inputs(args)
    params = default_parameters(design, E=args.E, G=args.G, link_diameter=args.link_diameter,
                                k_actuator=args.k_actuator)
    K = stiffness_matrix(b, g, z0, design, params, modes, args.at, args.rigid_links)
    subsets = subset_stiffness(b, g, z0, design, params, modes, args.at, args.rigid_links)
    M = pose_rate_displacements(b, g, z0, design, args.at)
    motion = M.T @ K @ M
    out = {"pose": {"beta_deg": args.beta, "gamma_deg": args.gamma, "z0_mm": args.z0},
           "modes": list(modes), "at": args.at, "rigid_links": args.rigid_links,
           "order": list(ORDER), "K": K.tolist()}
    scale = np.array([1.0, 1.0, design.l])   # z0 in units of l: the pose rates unit-free
    mu, mv = np.linalg.eigh(motion * scale[:, None] * scale)
    out["motion_space"] = {
        "order": list(POSE_NAMES), "matrix": motion.tolist(),
        "units": {"beta,gamma": "N mm/rad^2", "beta,gamma-z0": "N/rad", "z0": "N/mm"},
        "note": "M^T K M: the stiffness of the pose coordinates; with rigid links k_a A^T A"}
    if args.rigid_links:
        out["eigen"] = None
        out["eigen_reason"] = ("rigid links: K (actuation only) has rank 3, singular in the "
                               "three constrained directions, which rigid links hold with "
                               "infinite stiffness; see motion_space")
        out["worst_direction_compliance"] = None
        out["worst_direction_compliance_reason"] = out["eigen_reason"]
        names = [f"subset without actuator {k}" for k in (1, 2, 3, 4)]
        Ms = [M.T @ Ks @ M for Ks in subsets]
        out["subsets"] = [{"released": k, "motion_space_ratio": _ratios(
            motion * scale[:, None] * scale, Ms_k * scale[:, None] * scale, mv),
            "name": name} for k, Ms_k, name in zip((1, 2, 3, 4), Ms, names)]
        for sub in out["subsets"]:
            if None in sub["motion_space_ratio"]:
                sub["motion_space_ratio_reason"] = ("the subset holds no stiffness along a "
                                                    "direction at this pose (0 or undefined)")
        out["subsets_note"] = ("ratio of the redundant machine's stiffness to the subset's "
                               "along the redundant machine's eigen-directions of the pose "
                               "coordinates (z0 in units of l)")
    elif decoupled(K)["singular"]:
        out["eigen"] = None
        out["eigen_reason"] = ("K is singular at this pose (the links and actuators leave a "
                               "direction unheld): the compliance does not exist")
        out["worst_direction_compliance"] = None
        out["worst_direction_compliance_reason"] = out["eigen_reason"]
        out["subsets"] = None
        out["subsets_reason"] = out["eigen_reason"]
    else:
        d = decoupled(K)
        out["eigen"] = {
            "translational": _eigen(d["translational_values"], d["translational_directions"],
                                    "N/mm"),
            "rotational": _eigen(d["rotational_values"], d["rotational_directions"],
                                 "N mm/rad"),
            "note": "translational: (C_tt)^-1, the point under a pure force (free to turn); "
                    "rotational: (C_rr)^-1, under a pure moment; C = K^-1"}
        out["worst_direction_compliance"] = {
            "translational": {"value": float(1 / d["translational_values"][0]),
                              "units": "mm/N",
                              "direction": d["translational_directions"][:, 0].tolist()},
            "rotational": {"value": float(1 / d["rotational_values"][0]),
                           "units": "rad/(N mm)",
                           "direction": d["rotational_directions"][:, 0].tolist()}}
        out["subsets"] = []
        for k, Ks in zip((1, 2, 3, 4), subsets):
            ds = decoupled(Ks)
            if ds["singular"]:
                out["subsets"].append({"released": k, "translational_values": None,
                                       "reason": "K of the subset is singular at this pose"})
                continue
            out["subsets"].append({
                "released": k,
                "translational_values": ds["translational_values"].tolist(),
                "translational_ratio": _ratios(d["translational"], ds["translational"],
                                               d["translational_directions"]),
                "rotational_ratio": _ratios(d["rotational"], ds["rotational"],
                                            d["rotational_directions"])})
        out["subsets_note"] = ("actuator k released (a passive joint); ratio: the redundant "
                               "machine's stiffness over the subset's along the redundant "
                               "machine's eigen-directions")
    out["assumptions"] = {"E": params.E, "G": params.G, "link_diameter": params.link_diameter,
                          "k_actuator": params.k_actuator, "model": MODEL}
    out["units"] = UNITS
    if args.json:
        return out
    return _stiffness_text(out)


def _stiffness_text(out):
    lines = [f"K at {out['at']} [{', '.join(out['order'])}] (N/mm, N, N mm/rad):"]
    lines += ["  " + " ".join(f"{v:11.4g}" for v in row) for row in out["K"]]
    if out["eigen"] is None:
        lines.append(out["eigen_reason"])
        for s in out["subsets"] or ():
            lines.append(f"without actuator {s['released']}: stiffer by "
                         + ", ".join("-" if r is None else f"{r:.3g}"
                                     for r in s["motion_space_ratio"]))
        return "\n".join(lines)
    e = out["eigen"]
    lines.append("translational stiffness [N/mm]: "
                 + ", ".join(f"{v:.4g}" for v in e["translational"]["values"]))
    lines.append("rotational stiffness [N mm/rad]: "
                 + ", ".join(f"{v:.4g}" for v in e["rotational"]["values"]))
    w = out["worst_direction_compliance"]["translational"]
    lines.append(f"worst compliance {w['value']:.4g} mm/N along "
                 + "(" + ", ".join(f"{x:.3f}" for x in w["direction"]) + ")")
    for s in out["subsets"]:
        if s["translational_values"] is None:
            lines.append(f"without actuator {s['released']}: {s['reason']}")
            continue
        lines.append(f"without actuator {s['released']}: redundant stiffer by "
                     + ", ".join(f"{r:.3g}" for r in s["translational_ratio"])
                     + " (translational eigen-directions)")
    return "\n".join(lines)


def accuracy(args):
    """``urr2rru accuracy``: the vertex bound, a Monte Carlo of actuator errors and one with
    the geometric errors too (linear and nonlinear), with the internal torque."""
    b, g, z0, design, modes = pose_inputs(args)
    r = accuracy_at(b, g, z0, design, args.joint_tol, args.actuator_tol, args.samples,
                    args.seed, modes, args.k_actuator, progress=True)
    r.pop("actuator_samples_mm")
    out = {"pose": {"beta_deg": args.beta, "gamma_deg": args.gamma, "z0_mm": args.z0},
           "modes": list(modes),
           "vertex_bound_mm": r["vertex_bound_mm"],
           "worst_vertex_arcsec": [v * args.actuator_tol for v in r["worst_vertex"]],
           "subset_vertex_bound_mm": {f"without {k}": v for k, v in
                                      zip((1, 2, 3, 4), r["subset_vertex_bound_mm"])},
           "monte_carlo": r["monte_carlo"], "geometric": r["geometric"],
           "assumptions": {
               "k_actuator": r["k_actuator_Nmm_per_rad"], "joint_tol_mm": args.joint_tol,
               "actuator_tol_arcsec": args.actuator_tol,
               "geometric_parameters": list(PARAMETERS),
               "model": ["rigid links, equal torsion-spring actuators; the pose minimises "
                         "the elastic energy of the four actuators",
                         "dx = -(A^T K_a A)^-1 A^T K_a (dphi/dp dp - dtheta); internal torque "
                         "K_a (A dx + dphi/dp dp - dtheta), its largest |component|",
                         "errors uniform in the boxes; vertex_bound_mm: the exact worst case "
                         "of actuator errors (first order, 16 vertices)",
                         "geometric errors move the actuated angles through the chord "
                         "lengths |B_iA_i| and the link lengths"]},
           "units": {"lengths": "mm", "torques": "N mm", "actuator errors": "arcsec",
                     "arcsec": float(ARCSEC)}}
    if args.json:
        return out
    mc, geo = out["monte_carlo"], out["geometric"]
    lines = [f"worst tool-tip error from actuator errors (16 vertices): "
             f"{out['vertex_bound_mm'] * 1000:.3f} um",
             f"Monte Carlo ({mc['samples']} samples): max {mc['max_mm'] * 1000:.3f}, p95 "
             f"{mc['p95_mm'] * 1000:.3f}, mean {mc['mean_mm'] * 1000:.3f} um; internal torque "
             f"p95 {mc['internal_torque_Nmm']['p95']:.4g} N mm",
             f"with joint tolerances {args.joint_tol:g} mm: linear p95 "
             f"{geo['linear']['p95_mm'] * 1000:.3f} um, " + (
                 f"nonlinear p95 {geo['nonlinear']['p95_mm'] * 1000:.3f} um; internal torque "
                 f"p95 {geo['nonlinear_internal_torque_Nmm']['p95']:.4g} N mm"
                 if geo["nonlinear"] is not None else
                 f"nonlinear: {geo['nonlinear_reason']}"),
             "three-actuator subsets (vertex bound): " + ", ".join(
                 f"{k} {v * 1000:.3f} um" for k, v in out["subset_vertex_bound_mm"].items())]
    return "\n".join(lines)
