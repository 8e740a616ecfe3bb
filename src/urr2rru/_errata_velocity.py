"""Errata of §4–5 (eqs 29–35) and of the singularity claims (abstract, §5, §8).

To be merged into :mod:`urr2rru.errata`: ``entries()`` returns the list of
:class:`urr2rru.errata.Erratum`; every evidence text is computed here by calling
the package, never typed in.
"""

from __future__ import annotations

import numpy as np

from . import printed as pr_velocity
from .errata import Erratum

__all__ = ["entries"]


def _fmt(values, unit=" mm", digits=2):
    return ", ".join(f"{v:.{digits}f}{unit}" for v in np.atleast_1d(values))


def entries():
    """The errata of §4–5, in the order of the paper."""
    from .geometry import PAPER_DESIGN as D
    from .position import inverse_kinematics
    from .singularity import (forward_measures, inverse_singularity_height, paper_box_search,
                              parallelogram_height, self_motion_surface, singular_poses)
    from .velocity import velocity_matrices

    out = []
    # -- eq 29: the layout of G ------------------------------------------------------
    b, g, z = 0.15, -0.2, 480.0
    vm = velocity_matrices(b, g, z)
    Gp = pr_velocity.G_matrix_printed(vm.theta, b, g, z)
    out.append(Erratum(
        "eq29-G-layout", "eq. 29", "§4", "The matrix G lists G42 twice: entry (4,3) must be G43",
        r"G = \begin{bmatrix}G_{11}&G_{12}&G_{13}\\G_{21}&G_{22}&G_{23}\\G_{31}&G_{32}&G_{33}\\"
        r"G_{41}&G_{42}&G_{42}\end{bmatrix}",
        r"G = \begin{bmatrix}G_{11}&G_{12}&G_{13}\\G_{21}&G_{22}&G_{23}\\G_{31}&0&G_{33}\\"
        r"G_{41}&0&G_{43}\end{bmatrix}",
        "Every printed entry G11 … G43 equals ½∂F_i/∂x of the derived loop equations (eqs 21–24, "
        "with the printed a1 … c4 of eq 19 — a4 included) and every T_ii equals −½∂F_i/∂θ_i: a "
        "common factor −½ against the plain total differential, which cancels in J = T⁻¹G. But "
        "the matrix puts G42 (printed = 0) where G43 belongs, so ż0 would not move θ42. At β = "
        f"{np.degrees(b):.1f}°, γ = {np.degrees(g):.1f}°, z0 = {z:.0f} mm, G43 = "
        f"{vm.G[3, 2]:.2f} mm, the printed matrix has {Gp[3, 2]:.2f} there. (G32 = 0 and G42 = 0 "
        "are also printed run into the G31 and G41 lines.)",
        "tests/test_velocity.py::test_eq29_G_layout"))

    # -- eqs 31-34: inverse singularities --------------------------------------------
    poses = singular_poses(D)
    theta = np.array([inverse_kinematics(*p, D).theta for p in poses])
    printed = np.array([pr_velocity.inverse_singularity_printed(theta[i], *poses[i, :2])[i]
                        for i in range(4)])
    derived = np.array([inverse_singularity_height(theta[i], *poses[i, :2], D)[i]
                        for i in range(4)])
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
            f"tests/test_singularity.py::test_{id_.replace('-', '_')}"))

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
        "tests/test_singularity.py::test_G_determinant_undefined"))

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
        "rests on the false premise; on the self-motion surface inside the box the largest r_i/2l is "
        f"{np.nanmax(surface['reach']):.3f} < 1 and the largest σ_min(G_n) "
        f"{np.nanmax(surface['G_paper'][:, -1]):.1e}: rank 2 without an inverse singularity, so "
        "no combined singularity there.",
        "tests/test_singularity.py::test_no_forward_singularity_claim"))

    b2, g2, z2 = 0.15, -0.2, 480.0
    vm2 = velocity_matrices(b2, g2, z2)
    out.append(Erratum(
        "inputs-not-actuated-joints", "§4", "§4",
        "θ13, θ23, θ32, θ42 are absolute link angles, not the rotations of the actuated joints",
        r"T\dot\theta = G\dot x \text{ with } \theta = (\theta_{13}, \theta_{23}, \theta_{32}, "
        r"\theta_{42}) \text{ as the drive parameters}",
        r"\dot\varphi_i = -\frac{c_i\cdot \partial c_i/\partial x}{l^2\sin\varphi_i}\,\dot x,\ "
        r"\varphi_i = \theta_{\mathrm{distal}} - \theta_{\mathrm{proximal}}",
        "§1 says the actuated joints are the middle revolutes of the branches, which turn by the "
        "relative angle φ_i between the links; eq 16 makes θ13 … the absolute angles of the "
        "distal links (θ13, θ23 measured in the turning branch planes). Their Jacobians differ "
        f"by ∂ψ_proximal/∂x: at β = {np.degrees(b2):.1f}°, γ = {np.degrees(g2):.1f}°, z0 = "
        f"{z2:.0f} mm the largest entry of "
        f"|J − J_act| is {np.abs(vm2.J - vm2.J_actuated).max():.2e} (rad/rad or rad/mm) against "
        f"max |J| = {np.abs(vm2.J).max():.2e}. The forward singularity of entry "
        "no-forward-singularity-claim exists only for the absolute angles.",
        "tests/test_velocity.py::test_inputs_not_actuated_joints"))

    out.append(Erratum(
        "abstract-singularity-type", "abstract", "§5",
        "The English abstract names the wrong singularity type",
        pr_velocity.SINGULARITY_CLAIMS_PRINTED["abstract_en"],
        "inverse (boundary) singularities exist wherever a branch is fully stretched; forward "
        "singularities of the paper's inputs exist on the self-motion surface; none of the "
        "actuated joints in the box",
        "The body (§5), §8 and the Chinese abstract say only inverse singularities exist; the "
        "English abstract says there is no inverse singularity except the forward one. Computed: "
        "T_ii = 0 whenever |B_iA_i| = 2l, e.g. at the four poses of eqs 31–34 above (z0 = "
        f"{_fmt(poses[:, 2])}, every other branch reaching); the reach boundary cuts the box, "
        f"of which {100 * (1 - search.reachable_share):.1f}% is unreachable. Forward singularities: see "
        "no-forward-singularity-claim. Neither version is right.",
        "tests/test_singularity.py::test_abstract_singularity_type"))
    return out
