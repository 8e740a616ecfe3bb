"""Errata and claims of §7 (force/motion transmission, eqs 38–44, Table 3, Fig. 10).
Evidence is computed here, from the package, when called."""

from __future__ import annotations

from functools import cache

import numpy as np

from .. import screws as sc
from .. import transmission as tr
from ..formatting import pose_text
from ..geometry import PAPER_DESIGN as D
from ..mobility import branch_joint_twists
from ..paper import transmission as pr
from ..position import inverse_kinematics
from .entry import Erratum
from .entry import claim_maker

__all__ = ["claims", "errata"]

_claim = claim_maker(pr.CLAIMS_PRINTED, "notebooks/transmission")


EVIDENCE_POSE = (float(np.radians(10.0)), float(np.radians(-15.0)), 560.0)
"""The pose the §7 evidence is computed at (β, γ [rad], z0 [mm])."""


@cache
def _screws_at_evidence_pose():
    """At :data:`EVIDENCE_POSE`: the IK, the joint twists, the printed $C1…$C8 (eqs 39, 41)
    and the ranks of Table 3's 5-systems as printed and corrected."""
    beta, gamma, z0 = EVIDENCE_POSE
    sol = inverse_kinematics(beta, gamma, z0, D)
    th11, prox, th = sol.base_u[0], sol.proximal, sol.theta
    J = branch_joint_twists(beta, gamma, z0, D)
    C = pr.constraint_wrenches_eq39_41_printed(th11, th11, beta, prox[2], th[2], prox[3], th[3])
    T = tr.transmission_wrenches(beta, gamma, z0, D)
    named = {"C1": C[0], "C2": C[1], "C3": C[2], "T1": T[0], "T2": T[1], "T3": T[2], "T4": T[3]}
    ranks = sorted({int(sc.system_rank(np.stack([named[n] for n in names]), D.l))
                    for _, _, names in pr.TABLE3_PRINTED})
    fixed = sorted({int(sc.system_rank(tr.five_system(lk, beta, gamma, z0, D), D.l))
                    for lk in tr.COMBINATIONS})
    return sol, J, C, ranks, fixed


def errata():
    """The §7 errata, a list of :class:`~urr2rru.errata.entry.Erratum`."""
    beta = EVIDENCE_POSE[0]
    _, J, C, ranks, fixed = _screws_at_evidence_pose()
    c5 = float(np.max(np.abs(sc.reciprocal_product(J[2], C[4]))))
    c5_fixed = float(np.max(np.abs(sc.reciprocal_product(
        J[2], np.array([0, 0, 0, np.tan(beta), 0, 1.0])))))
    share300 = tr.good_transmission_share(pr.LTI_Z0_PRINTED, D, pr.LTI_GOOD_PRINTED)
    best_inside, _ = tr.largest_gamma_inside_eq37(D)
    pose = pose_text(*EVIDENCE_POSE)
    return [
        Erratum("eq41-C5-sign", "eq. 41", "§7.1", "The couple of branch 3 has the wrong sign",
           r"\$_{C5} = (0,0,0;\,-t\beta,0,1)",
           r"\$_{C5} = (0,0,0;\,t\beta,0,1) \;(= \$_{C1} = \$_{C3} = \$_{C7})",
           "Branch 3's couple must be normal to its joint axes Y and u = (cβ, 0, −sβ), so along "
           f"(sβ, 0, cβ). At {pose} the printed $C5 has a reciprocal product up to {c5:.3f} with "
           f"branch 3's joint twists; the corrected one {c5_fixed:.1e}. The four branches share "
           "this couple (the common constraint of §2).",
           "tests/test_transmission.py::test_eq41_C5_sign", severity="formula"),
        Erratum("eq42-theta33", "eq. 42", "§7.1", "v of $T3 uses a θ33 the mechanism does not have",
           r"v = l(s\theta_{31} + s\theta_{33})", r"v = l(s\theta_{31} + s\theta_{32})",
           "Branch 3 has the link angles θ31, θ32 only (eq 16); "
           "with θ32 the printed $T3 is the force along the chord B3A3, "
           "reciprocal to the branch's passive joints (test).",
           "tests/test_transmission.py::test_eq42_theta33_and_T4", severity="typo"),
        Erratum("eq42-T4-undefined", "eq. 42", "§7.1", "w and m of $T4 are never defined",
           r"\$_{T4} = (w,0,m;\,0,-e_2m,0)\text{ with } w, m \text{ undefined}",
           r"w = l(c\theta_{41} - c\theta_{42}),\; m = l(s\theta_{41} + s\theta_{42})",
           "The list under eq 42 defines a, b, f, g, ss, sss, z, v but not w, m. With w, m the "
           "chord components of branch 4 (eq 16 as printed), $T4 is the force along B4A4, "
           "reciprocal to the branch's passive joints (test).",
           test="tests/test_transmission.py::test_eq42_theta33_and_T4", severity="formula"),
        Erratum("table3-rank", "Table 3", "§7.1", "The printed 5-systems have rank 4",
           r"{}^kH = [\$_{Ti}, \$_{Tj}, \$_{C1}, \$_{C2}, \$_{C3}]",
           r"{}^kH = [\$_{Ti}, \$_{Tj}, \$_{C1}, \$_{C2}, \$_{C6}]",
           "$C3 (branch 2's couple, −tθ21 with θ21 = θ11) is $C1 again, so every printed 5-system "
           f"has rank {ranks} (at {pose}): its reciprocal output twist is not unique. The "
           "mechanism's constraints span three wrenches: the common couple, the force along x1 "
           "through O ($C2) and the force along Y through A3 ($C6); with them the rank is "
           f"{fixed}.",
           "tests/test_transmission.py::test_table3_rank", severity="formula"),
        Erratum("fig10-good-region", "§7.2", "§7.2",
           "The Γ > 0.7 region is not large, and empty in the workspace of eq 37",
           "the region with index above 0.7 is large (Fig. 10, z0 = 300 mm)",
           f"at z0 = 300 mm, {100 * share300:.1f} % of the β–γ atlas has Γ > 0.7; at heights "
           f"inside eq 37 the largest Γ is {best_inside:.2f}",
           "With the paper's reading (Γ = min of the four λ and of every η of the six lock "
           "combinations), computed on a 201 × 201 atlas over −50° ≤ β, γ ≤ 50° (inside eq 37: "
           "101 × 101 atlases at 12 heights spanning its z0 range). z0 = 300 mm "
           "itself lies below eq 37's lower bound 2l·cos 50°. The chapter shows the other "
           "reading (the best lock combination), under which the share is larger.",
           "tests/test_transmission.py::test_fig10_good_region", severity="conclusion"),
    ]


def claims():
    """The claims of §7 with computed verdicts, a list of :class:`~urr2rru.errata.entry.Claim`."""
    beta = EVIDENCE_POSE[0]
    sol, J, C, ranks, fixed = _screws_at_evidence_pose()
    owner = (0, 0, 1, 1, 2, 2, 3, 3)

    def products(wrenches):  # largest |reciprocal product| with the owner's joints [mm]
        return [float(np.max(np.abs(sc.reciprocal_product(J[b], wrenches[k]))))
                for k, b in enumerate(owner)]
    as_printed = products(C)
    C_fixed = C.copy()
    C_fixed[4] = (0.0, 0.0, 0.0, np.tan(beta), 0.0, 1.0)  # erratum eq41-C5-sign
    prox, th = sol.proximal, sol.theta
    w, m = D.l * (np.cos(prox[3]) - np.cos(th[3])), D.l * (np.sin(prox[3]) + np.sin(th[3]))
    T_fixed = pr.transmission_wrenches_eq40_42_printed(  # errata eq42-theta33, eq42-T4-undefined
        sol.base_u[0], prox[0], th[0], sol.base_u[1], prox[1], th[1], prox[2], th[2],
        theta33=th[2], w=w, m=m)
    T_fixed = T_fixed / np.linalg.norm(T_fixed[:, :3], axis=-1, keepdims=True)
    passive = [max(float(np.max(np.abs(sc.reciprocal_product(
        J[i, [j for j in range(4) if j != tr.ACTUATED_JOINT[i]]], T_fixed[i]))))
        for i in range(4))]
    corrected = products(C_fixed) + passive
    share = tr.good_transmission_share(pr.LTI_Z0_PRINTED, D, pr.LTI_GOOD_PRINTED)
    best_inside, _ = tr.largest_gamma_inside_eq37(D)
    tol = 1e-9 * D.l
    large = share >= 0.5 and best_inside > pr.LTI_GOOD_PRINTED
    return [
        _claim("screws-7", max(as_printed) <= tol,
               "every printed screw is "
               "reciprocal where it must be "
               "except C5 (sign); T3 needs "
               "θ32 for θ33 and T4 its undefined w, m",
               ("eq41-C5-sign", "eq42-theta33", "eq42-T4-undefined"),
               {"largest_product_per_constraint_printed_mm": as_printed,
                "largest_product_corrected_mm": max(corrected)}),
        _claim("table3", ranks == [5],
               f"the printed 5-systems have rank {ranks} "
               "(C3 = C1); with C6 for C3 every one has "
               f"rank {fixed}",
               ("table3-rank",), {"ranks_printed": ranks, "ranks_corrected": fixed}),
        _claim("lti-good", large,
               f"{100 * share:.1f} % of the atlas at z0 = "
               f"{pr.LTI_Z0_PRINTED:.0f} mm; largest Γ "
               f"{best_inside:.2f} at heights inside eq 37",
               ("fig10-good-region",), {"share_above_threshold_at_printed_z0": share,
                "largest_gamma_inside_eq37": best_inside}),
    ]
