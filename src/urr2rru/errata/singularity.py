"""Errata and claims of §5 (singularity, eqs 31–34) and of the singularity claims of the
abstracts and §8. Evidence is computed here, from the package, when called."""

from __future__ import annotations

from functools import cache

import numpy as np

from ..formatting import format_small
from ..formatting import millimetres_list
from ..geometry import PAPER_DESIGN as D
from ..paper import singularity as ps
from ..position import inverse_kinematics
from ..singularity import forward_measures
from ..singularity import inverse_singularity_height
from ..singularity import paper_box_search
from ..singularity import parallelogram_height
from ..singularity import self_motion_surface
from ..singularity import singular_poses
from ..velocity import velocity_matrices
from .entry import Erratum
from .entry import claim_maker

__all__ = ["claims", "errata"]

_claim = claim_maker(ps.CLAIMS_PRINTED, "notebooks/singularity")


@cache
def _stretched_heights():
    """One stretched pose per branch (:func:`urr2rru.singularity.singular_poses`) and the
    z0 of eqs 31–34 at its inputs: as printed and derived, (4, 3), (4,), (4,)."""
    poses = singular_poses(D)
    theta = np.array([inverse_kinematics(*p, D).theta for p in poses])
    printed = np.array([ps.inverse_singularity_printed(theta[i], *poses[i, :2])[i]
                        for i in range(4)])
    derived = np.array([inverse_singularity_height(theta[i], *poses[i, :2], D)[i]
                        for i in range(4)])
    return poses, printed, derived


def errata():
    """The §5 errata, a list of :class:`~urr2rru.errata.entry.Erratum`."""
    out = []
    # -- eqs 31-34: inverse singularities --------------------------------------------
    poses, printed, derived = _stretched_heights()
    x0 = poses[3, 2] * np.tan(poses[3, 0])
    where = "Tilting the platform towards branch i, it is stretched (T_ii = 0) at z0 = "
    spec = [
        ("eq31-missing-term", "eq. 31", "T11 = 0 solved for z0 drops the term e1 sγ",
         r"z_0 = c\beta\, t\theta_{13}(e_2 - e_1c\gamma)",
         r"z_0 = c\beta\,[t\theta_{13}(e_2 - e_1c\gamma) + e_1s\gamma]"),
        ("eq32-missing-term", "eq. 32", "T22 = 0 solved for z0 drops the term −e1 sγ",
         r"z_0 = c\beta\, t\theta_{23}(e_1c\gamma - e_2)",
         r"z_0 = c\beta\,[t\theta_{23}(e_1c\gamma - e_2) - e_1s\gamma]"),
        ("eq33-cos-gamma", "eq. 33", "T33 = 0 solved for z0 has cγ where cβ belongs",
         r"z_0 = \frac{t\theta_{32}(e_2 - e_1c\gamma) - e_1s\beta}{1 - t\beta t\theta_{32}}",
         r"z_0 = \frac{t\theta_{32}(e_2 - e_1c\beta) - e_1s\beta}{1 - t\beta t\theta_{32}}"),
        ("eq34-x0-and-sign", "eq. 34",
         "T44 = 0 gives z0, not x0, and the denominator is 1 + tβ tθ42",
         r"x_0 = \frac{e_1s\beta + t\theta_{42}(e_2 - e_1c\beta)}{1 - t\beta t\theta_{42}}",
         r"z_0 = \frac{e_1s\beta + t\theta_{42}(e_2 - e_1c\beta)}{1 + t\beta t\theta_{42}}"),
    ]
    for i, (id_, where_, title, p, c) in enumerate(spec):
        extra = f" (x0 = {x0:.2f} mm there)" if i == 3 else ""
        out.append(Erratum(
            id_, where_, "§5", title, p, c,
            f"T_ii = −½∂F_i/∂θ_i (eq 29) is linear in z0; sympy solves T_ii = 0 for z0. {where}"
            f"{poses[i, 2]:.2f} mm (branch {i + 1}, β = {np.degrees(poses[i, 0]):.1f}°, γ = "
            f"{np.degrees(poses[i, 1]):.1f}°); the corrected formula at the inputs of that "
            f"pose gives {derived[i]:.2f} mm, the printed one {printed[i]:.2f} mm{extra}.",
            f"tests/test_singularity.py::test_{id_.replace('-', '_')}", severity="formula"))

    # eq 35 (§6) repeats eqs 31-34: registered by the workspace chapter as eq35-singular-loci

    # -- §5: forward singularities -----------------------------------------------------
    search = paper_box_search()
    s_paper, at_paper = search.minimum("G_paper")
    s_act, at_act = search.minimum("G_actuated")
    w = parallelogram_height(D)
    surface = forward_measures(*self_motion_surface(D), D)
    out.append(Erratum(
        "G-determinant-undefined", "§5", "§5", "|G| of the 4×3 matrix G is not defined",
        r"|G| = 0 \text{ (forward singularity)},\ |G| \neq 0",
        r"\operatorname{rank} G < 3 \iff \sigma_{\min}(G) = 0 \iff \sqrt{\det(G^TG)} = 0 "
        r"\text{ (all four } 3\times3 \text{ minors vanish)}",
        "G is 4×3 (four inputs, three degrees of freedom): it has no determinant. The platform "
        "moves with the inputs locked exactly when G x' = 0 has a solution x' ≠ 0, i.e. rank "
        "G < 3; the product of the singular values is √det(GᵀG), the root of the sum of the "
        "squared 3×3 minors (Cauchy–Binet, tested).",
        "tests/test_singularity.py::test_G_determinant_undefined", severity="formula"))

    out.append(Erratum(
        "no-forward-singularity-claim", "§5", "§5",
        "The paper's G is rank-deficient inside the searched box (and the §8 conclusion with it)",
        r"-50^\circ \le \beta, \gamma \le 50^\circ,\ 250 \le z_0 \le 650\text{ mm: }|G| \neq 0"
        r"\text{, no forward and no combined singularity}",
        r"\operatorname{rank} G = 2 \text{ on } z_0 = \sqrt{l^2 - e_1^2}\,c\beta \text{ for every }"
        r" \gamma\text{ (e}_2 = l\text{); none for the actuated middle joints}",
        f"On the 1°×1°×2 mm grid ({search.size} poses, {100 * search.reachable_share:.1f}% "
        f"reachable) the smallest σ_min of G diag(1,1,l)/l² is {s_paper:.1e} at β = "
        f"{np.degrees(at_paper[0]):.0f}°, z0 = {at_paper[2]:.0f} mm. Exactly: with e2 = l the "
        f"platform turns about the Y axis through O with all four printed inputs fixed along "
        f"z0 = {w:.2f} mm · cβ (O-B3-E3-A3, O-B4-E4-A4 are rhombi of side l, θ32 = θ42 = 0): a "
        "self-motion, rank G = 2. It lies within the box for |β| ≤ "
        f"{np.degrees(np.arccos(search.z0[0] / w)):.1f}°. For the physically actuated relative "
        f"middle-joint angles the smallest σ_min is {s_act:.3f} (at β = "
        f"{np.degrees(at_act[0]):.0f}°, γ = {np.degrees(at_act[1]):.0f}°, z0 = "
        f"{at_act[2]:.0f} mm): no forward singularity there. The combined-singularity claim "
        "rests on the false premise; on the self-motion surface inside the box the largest r_i/2l "
        "is "
        f"{np.nanmax(surface['reach']):.3f} < 1 and the largest σ_min(G_n) "
        f"{np.nanmax(surface['G_paper'][:, -1]):.1e}: rank 2 without an inverse singularity, so "
        "no combined singularity there.",
        "tests/test_singularity.py::test_no_forward_singularity_claim", severity="conclusion"))

    out.append(Erratum(
        "abstract-singularity-type", "abstract", "§5",
        "The English abstract names the wrong singularity type",
        ps.SINGULARITY_CLAIMS_PRINTED["abstract_en"],
        "inverse (boundary) singularities exist wherever a branch is fully stretched; forward "
        "singularities of the paper's inputs exist on the self-motion surface; none of the "
        "actuated joints in the box",
        "The body (§5), §8 and the Chinese abstract say only inverse singularities exist; the "
        "English abstract says there is no inverse singularity except the forward one. Computed: "
        "T_ii = 0 whenever |B_iA_i| = 2l, e.g. at the four poses of eqs 31–34 above (z0 = "
        f"{millimetres_list(poses[:, 2])}, every other branch reaching); the reach boundary cuts "
        "the box, "
        f"of which {100 * (1 - search.reachable_share):.1f}% is unreachable. Forward "
        "singularities: see "
        "no-forward-singularity-claim. Neither version is right.",
        "tests/test_singularity.py::test_abstract_singularity_type", severity="conclusion"))
    return out


def claims():
    """The claims of §5 (and of the abstracts and §8 on singularities) with computed verdicts,
    a list of :class:`~urr2rru.errata.entry.Claim`."""
    poses, printed, derived = _stretched_heights()
    miss_printed = float(np.nanmax(np.abs(printed - poses[:, 2])))
    miss_derived = float(np.max(np.abs(derived - poses[:, 2])))
    # T_ii at the stretched poses (branch i) and at the home pose, relative to l^2
    T_stretched = max(abs(float(velocity_matrices(*p, D).T[i])) for i, p in enumerate(poses))
    T_home = float(np.abs(velocity_matrices(0.0, 0.0, 550.0, D).T).min())
    condition = T_stretched <= 1e-6 * D.l ** 2 < T_home
    # the paper's G on its own self-motion surface, inside the box of §5 (2)
    b, g = np.radians(10.0), np.radians(15.0)
    G = velocity_matrices(b, g, parallelogram_height(D) * np.cos(b), D).G
    sigma = np.linalg.svd(G @ np.diag([1.0, 1.0, D.l]), compute_uv=False)
    ratio = float(sigma[-1] / sigma[0])
    square = G.shape[-2] == G.shape[-1]
    search = paper_box_search()
    actuated, _ = search.minimum("G_actuated")
    surface = forward_measures(*self_motion_surface(D), D)
    surface_reach = float(np.nanmax(surface["reach"]))
    forward_exists = ratio < 1e-9
    inverse_exists = condition and len(poses) > 0
    return [
        _claim("inverse-singularity-condition", condition,
               "T_ii = σ s r q/2: zero exactly where "
               "branch i is fully stretched (|T_ii|/l² at "
               f"the four stretched poses ≤ {T_stretched / D.l ** 2:.0e}, at the home pose "
               f"≥ {T_home / D.l ** 2:.2f})",
               (), {"largest_T_at_stretched_poses_mm2": T_stretched,
               "smallest_T_at_home_mm2": T_home}),
        _claim("inverse-singularity", miss_printed <= 1e-6,
               "each printed condition differs from "
               "T_ii = 0 (a branch fully "
               "stretched); the "
               f"corrected ones hold (largest miss at the four stretched poses: printed "
               f"{miss_printed:.1f} mm, corrected {format_small(miss_derived, 1e-6)} mm)",
               ("eq31-missing-term", "eq32-missing-term", "eq33-cos-gamma",
                      "eq34-x0-and-sign"), {"largest_miss_printed_mm": miss_printed,
                "largest_miss_corrected_mm": miss_derived}),
        _claim("forward-singularity-criterion", square,
               f"G is {G.shape[-2]}×{G.shape[-1]}: it has no "
               "determinant; rank G < 3 "
               "(σ_min = 0) is the criterion",
               ("G-determinant-undefined",), {"G_shape": list(G.shape)}),
        _claim("no-forward-singularity", not forward_exists,
               f"at z0 = √(l² − e1²)·cos β inside the box the paper's G has σ_min/σ_max = "
               f"{format_small(ratio)}: a self-motion about Y (the actuated middle joints: "
               f"σ_min ≥ {actuated:.3f} on the reachable grid)",
               ("no-forward-singularity-claim",), {"sigma_ratio_on_self_motion_surface": ratio,
               "sigma_min_actuated": actuated}),
        _claim("no-combined-singularity", surface_reach < 1.0,
               "on the self-motion surface inside "
               "the box no branch is stretched "
               "(largest "
               f"|B_iA_i|/2l = {surface_reach:.3f}): no pose with T_ii = 0 and rank G < 3",
               (), {"largest_reach_on_self_motion_surface": surface_reach}),
        _claim("only-inverse-singularity", not forward_exists,
               "forward singularities of the paper's inputs exist on the self-motion "
               "surface",
               ("no-forward-singularity-claim",), {"forward_singularity_found": forward_exists}),
        _claim("abstract-singularity", not inverse_exists and forward_exists,
               "inverse singularities exist at the "
               f"{len(poses)} stretched poses of eqs 31–34 "
               "(every other branch reaching); the English abstract and the body disagree, "
               "and "
               "neither matches the computation",
               ("abstract-singularity-type",), {"inverse_singular_poses_found": len(poses)}),
    ]
