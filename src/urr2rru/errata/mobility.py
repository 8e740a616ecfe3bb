"""Errata and claims of §2 (mobility, eqs 1–8). Evidence is computed here, from the
package, when called."""

from __future__ import annotations

import numpy as np

from .. import mobility as mo
from .. import screws as sc
from ..formatting import format_small
from ..geometry import PAPER_DESIGN as D
from ..mobility import branch_joint_twists
from ..mobility import constraint_wrenches_closed_form
from ..mobility import reciprocity_residual
from ..mobility import to_branch_frames
from ..paper import mobility as pm
from .entry import Erratum
from .entry import claim_maker

__all__ = ["EVIDENCE_POSES", "claims", "errata"]

_claim = claim_maker(pm.CLAIMS_PRINTED, "notebooks/mobility")

EVIDENCE_POSES = ((0.0, 0.0, 550.0), (np.radians(20.0), np.radians(10.0), 500.0))
"""(beta [rad], gamma [rad], z0 [mm]): the home pose and one tilted pose used in the
evidence sentences."""


def _branch_twists(pose):
    return to_branch_frames(branch_joint_twists(*pose, D), pose[0], D)


def errata():
    """The §2 errata, a list of :class:`~urr2rru.errata.entry.Erratum`."""
    out = []
    home, tilt = EVIDENCE_POSES
    tb_home, tb_tilt = _branch_twists(home), _branch_twists(tilt)
    beta_t = np.degrees(tilt[0])
    pose_t = f"β = {beta_t:.0f}°, γ = {np.degrees(tilt[1]):.0f}°, z0 = {tilt[2]:.0f} mm"

    printed3 = np.array(pm.BRANCH3_CONSTRAINTS_PRINTED)
    printed4 = np.array(pm.BRANCH4_CONSTRAINTS_PRINTED)
    derived_home = constraint_wrenches_closed_form(*home, D)
    derived_tilt = constraint_wrenches_closed_form(*tilt, D)

    # eq 5: the force lines
    res_f = [float(reciprocity_residual(tb[i], pr[1:2]))
             for tb in (tb_home, tb_tilt) for i, pr in ((2, printed3), (3, printed4))]
    res_fc = [float(reciprocity_residual(tb[i], dw[i, 1:2]))
              for tb, dw in ((tb_home, derived_home), (tb_tilt, derived_tilt)) for i in (2, 3)]
    out.append(Erratum(
        "eq5-force-line", "eq. 5", "§2",
        "The constraint forces of branches 3, 4 pass through A3, A4, not through B3, B4",
        r"\$^r_{32} = \$^r_{42} = (0,1,0;0,0,0)",
        r"\$^r_{32} = (0,1,0;-c_3,0,a_3),\ \$^r_{42} = (0,1,0;-c_4,0,-a_4)"
        r"\ \text{(branch frames, origins } B_3, B_4\text{)}",
        "A force parallel to Y is reciprocal to the U axis u at A_i only if it meets that axis, "
        "so it must pass through A_i (as §2's own text says, 过A3、A4), not through the "
        "branch-frame origin B_i (nor through O). Largest |reciprocal product| of the printed "
        "force with the joint twists of branches 3, 4: "
        f"{res_f[0]:.1f} and {res_f[1]:.1f} mm at the home pose z0 = {home[2]:.0f} mm, "
        f"{res_f[2]:.1f} and {res_f[3]:.1f} mm at {pose_t}; with the corrected force "
        f"{format_small(max(res_fc))} mm.",
        "tests/test_mobility.py::test_eq5_force_line", severity="formula"))

    # eq 5: the couple
    res_c = [float(reciprocity_residual(tb_tilt[i], pr[0:1])) for i, pr in ((2, printed3),
                                                                           (3, printed4))]
    res_c_home = max(float(reciprocity_residual(tb_home[i], pr[0:1]))
                     for i, pr in ((2, printed3), (3, printed4)))
    c_tilt = derived_tilt[2, 0, 3:]
    angle = np.degrees(np.arccos(np.clip(c_tilt[2] / np.linalg.norm(c_tilt), -1, 1)))
    out.append(Erratum(
        "eq5-couple-tilt", "eq. 5", "§2",
        "The constraint couple of branches 3, 4 is along Z only at β = 0",
        r"\$^r_{31} = \$^r_{41} = (0,0,0;0,0,1)",
        r"\$^r_{31} = \$^r_{41} = (0,0,0;s\beta,0,c\beta)",
        "Branch frames 3, 4 keep the fixed axes (eqs 13–14), but the couple must be normal to "
        "both Y and the platform axis u = (cβ, 0, −sβ), so it is along Y × u ∝ (sβ, 0, cβ). "
        f"The printed couple is reciprocal to the joints at β = 0 (largest |product| "
        f"{format_small(res_c_home)}) but not at "
        f"{pose_t}: |reciprocal product| = {res_c[0]:.3f} with branch 3's U axis u "
        f"(sin β = {np.sin(tilt[0]):.3f}; a unit couple against a unit rotation, "
        f"dimensionless); the computed couple there is {angle:.1f}° from Z.",
        "tests/test_mobility.py::test_eq5_couple_tilt", severity="formula"))

    # couple 'perpendicular to the fixed platform'
    z_fixed = np.array([[0, 0, 0, *pm.CONSTRAINT_COUPLE_DIRECTION_PRINTED]], float)
    tw_tilt = branch_joint_twists(*tilt, D)
    res_z = [float(reciprocity_residual(tw_tilt[i], z_fixed)) for i in range(4)]
    out.append(Erratum(
        "couple-normal-to-base", "§2", "§2",
        "The constraint couples are normal to the base only at β = 0",
        r"\text{\$}^r_{11}\text{: 垂直于定平台的一个力偶; 两个力线矢 … 等效于 … 一个垂直于定平台"
        r"的力偶}",
        r"\text{the couples are along } z_1 = (s\beta, 0, c\beta)\text{ (fixed frame), normal to "
        r"the base only at } \beta = 0",
        "In the fixed frame branch 1's couple is along z1 = (−sθ11, 0, cθ11) = (sβ, 0, cβ), and "
        "so are the other three branches' couples and the couples equivalent to the two pairs of "
        "parallel forces (B1, B2 and A3, A4): these are the common constraint. A couple along Z "
        f"(normal to the base) at {pose_t} has |reciprocal product| with the joints of "
        "branches 1–4 of " + ", ".join(f"{r:.3f}" for r in res_z) + ": it is not a "
        "constraint of any branch. The counts λ = 1, v = 2 hold all the same (the chapter).",
        "tests/test_mobility.py::test_couple_normal_to_base", severity="formula"))

    nums = pm.SECTION2_EQUATION_NUMBERS_PRINTED
    missing = sorted(set(range(nums[0], nums[-1] + 1)) - set(nums))
    out.append(Erratum(
        "eq4-missing", "eq. 5", "§2", "There is no eq 4: eq 5 holds both branches 3 and 4",
        "equations (1), (2), (3), (5), (6), (7), (8)",
        "(4) for branch 3 and (5) for branch 4, or renumber",
        f"The printed numbers of §2 skip {missing}; eq 3 (branch 2) is followed by eq 5, which "
        "lists the constraint screws of both branches 3 and 4.",
        "tests/test_mobility.py::test_eq4_missing", severity="typo"))
    return out


def claims():
    """The claims of §2 with computed verdicts, a list of :class:`~urr2rru.errata.entry.Claim`."""
    rng = np.random.default_rng(2)
    b, g = rng.uniform(-0.4, 0.4, 20), rng.uniform(-0.4, 0.4, 20)
    z = rng.uniform(450.0, 600.0, 20)
    twists = branch_joint_twists(b, g, z, D)
    counts = mo.mobility_counts(twists, D)
    dof = sorted({int(v) for v in np.atleast_1d(counts.dof)})
    allowed = mo.platform_twist_system(mo.branch_constraint_wrenches(twists, D), D)
    claimed = mo.claimed_platform_twists(b, g, z, D)
    inside = all(bool(np.all(sc.span_contains(allowed, claimed[..., k, :], D.l)))
                 for k in range(3))
    # eqs 2–5 as printed against the joints, and the derived (corrected) constraints
    tb = to_branch_frames(twists, b, D)
    printed = [np.array(w) for w in (pm.BRANCH1_CONSTRAINTS_PRINTED,
                                     pm.BRANCH2_CONSTRAINTS_PRINTED,
                                     pm.BRANCH3_CONSTRAINTS_PRINTED,
                                     pm.BRANCH4_CONSTRAINTS_PRINTED)]
    res_printed = [float(np.max(reciprocity_residual(tb[..., i, :, :], printed[i])))
                   for i in range(4)]
    derived = constraint_wrenches_closed_form(b, g, z, D)
    res_derived = max(float(np.max(reciprocity_residual(tb[..., i, :, :], derived[..., i, :, :])))
                      for i in range(4))
    tol = 1e-9 * D.l
    return [
        _claim("dof", dof == [3],
               "instantaneous dof from the screw ranks at 20 "
               f"random poses: {dof}",
               (), {"dof_at_random_poses": dof}),
        _claim("motions", inside,
               "each of the three lies in the platform's allowed "
               "twist space at 20 random poses"
               if inside else "one of the three is not allowed",
               (), {"allowed_at_random_poses": inside}),
        _claim("constraints-2", max(res_printed) <= tol,
               "eqs 2–3 hold; eq 5's force lines "
               "and couple do not"
               if max(res_printed[:2]) <= tol < min(res_printed[2:]) else
               "largest reciprocal products of the printed constraints with their branch's "
               "joints: " + ", ".join(f"{r:.3g}" for r in res_printed),
               ("eq5-force-line", "eq5-couple-tilt"), {"largest_product_printed_mm": res_printed,
                "largest_product_corrected_mm": res_derived}),
    ]
