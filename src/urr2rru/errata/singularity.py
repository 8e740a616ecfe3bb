"""Errata and claims of §5 (singularity, eqs 31–34) and of the singularity claims of the
abstracts and §8. Evidence is computed here, from the package, when called."""

from __future__ import annotations

from functools import cache

import numpy as np

from ..formatting import format_small
from ..formatting import millimetres_list
from ..geometry import BRANCHES
from ..geometry import PAPER_DESIGN as PAPER
from ..paper import singularity as paper_singularity
from ..paper import workspace as paper_workspace
from ..position import inverse_kinematics
from ..singularity import PAPER_BOX
from ..singularity import forward_measures
from ..singularity import inverse_singularity_height
from ..singularity import paper_box_search
from ..singularity import parallelogram_height
from ..singularity import self_motion_surface
from ..singularity import singular_poses
from ..singularity import tilt_line_reach_limit
from ..singularity import tilt_stationary_heights
from ..velocity import velocity_matrices
from ..workspace import READINGS
from ..workspace import largest_joint_angle
from ..workspace import reach_and_regular
from .entry import Affect
from .entry import Erratum
from .entry import claim_maker

__all__ = ["claims", "errata", "tilt_line"]

_claim = claim_maker(paper_singularity.CLAIMS_PRINTED, "notebooks/singularity")


@cache
def _stretched_heights():
    """One stretched pose per branch (:func:`urr2rru.singularity.singular_poses`) and the
    z0 of eqs 31–34 at its inputs: as printed and derived, (4, 3), (4,), (4,)."""
    poses = singular_poses(PAPER)
    theta = np.array([inverse_kinematics(*p, PAPER).theta for p in poses])
    printed = np.array([paper_singularity.inverse_singularity_printed(theta[i], *poses[i, :2])[i]
                        for i in BRANCHES])
    derived = np.array([inverse_singularity_height(theta[i], *poses[i, :2], PAPER)[i]
                        for i in BRANCHES])
    return poses, printed, derived


@cache
def tilt_line():
    """The line β = 0, z0 = z* of :func:`urr2rru.singularity.tilt_stationary_heights` inside
    the box of §5 (the root that is not the self-motion height): a dict with ``z0`` [mm],
    ``gamma_end`` [rad] (where it meets the reach boundary,
    :func:`urr2rru.singularity.tilt_line_reach_limit`), σ3/σ1 of G_n of the paper's inputs
    and σ_min of the actuated joints' G_n at γ = −30°, 0°, 30°, at the end (a branch
    stretched) the largest r_i/2l, the smallest |T_ii|/l² and σ3/σ1, the largest joint
    angle [deg] of each reading of eq 36 at γ = 0 and whether the pose is regular, and the
    smallest σ_min of the grid search at the grid nodes next to the line."""
    lo, hi = PAPER_BOX["z0"]
    w = parallelogram_height(PAPER)
    z = [h for h in tilt_stationary_heights(PAPER) if lo <= h <= hi and not np.isclose(h, w)][0]
    gammas = np.radians([-30.0, 0.0, 30.0])
    m = forward_measures(0.0, gammas, z, PAPER)
    scale = np.array([1.0, 1.0, PAPER.l])
    on = np.linalg.svd(velocity_matrices(0.0, gammas, z, PAPER).G * scale, compute_uv=False)
    end = float(tilt_line_reach_limit(z, PAPER))
    vm = velocity_matrices(0.0, end, z, PAPER, on_unreachable="nan")  # branch 2 stretched
    sig = np.linalg.svd(vm.G * scale, compute_uv=False)
    search = paper_box_search()
    ib = int(np.argmin(np.abs(search.beta)))
    iz = np.argsort(np.abs(search.z0 - z))[:2]
    grid = float(np.nanmin(search.sigma["G_paper"][ib][:, iz]))
    return {"z0": float(z), "gamma_end": end,
            "ratio": (on[:, -1] / on[:, 0]).tolist(),
            "actuated": m["G_actuated"][:, -1].tolist(),
            "end_T": float(np.abs(vm.T).min() / PAPER.l ** 2),
            "end_reach": float(np.max(vm.reach)),
            "end_ratio": float(sig[-1] / sig[0]),
            "joint_angles_deg": {r: float(np.degrees(largest_joint_angle(0.0, 0.0, z, PAPER, r)))
                                 for r in READINGS},
            "regular": bool(reach_and_regular(0.0, 0.0, z, PAPER)),
            "grid_sigma": grid}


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
    eq35 = np.array([paper_workspace.singularity_exclusion_printed(
        inverse_kinematics(*poses[i], PAPER).theta, *poses[i])[i] for i in BRANCHES])
    for i, (id_, where_, title, p, c) in enumerate(spec):
        extra = f" (x0 = {x0:.2f} mm there)" if i == 3 else ""
        line4 = (" with z0 on the left (as derived) but the same '1 −'" if i == 3 else "")
        affects = (
            Affect("eq. 35", True, f"line {i + 1} of eq 35 repeats it{line4}: at the "
                                   f"stretched pose of branch {i + 1} it is off by "
                                   f"{abs(eq35[i]):.2f} mm (erratum eq35-singular-loci)."),
            Affect("Fig. 6", False, "Fig. 6 shows each branch stretched (T_ii = 0), the "
                                    "geometric condition, which holds; the chapter draws it "
                                    "from the computed poses."),
            Affect("inverse-singularity-condition", False, "T_ii = 0 ⇔ branch i stretched "
                                                           "holds (the derived condition)."),
            Affect("inverse-singularity", False, "the condition holds once the formula is "
                                                 "corrected."))
        out.append(Erratum(
            id=id_, where=where_, section="§5", title=title, printed=p, corrected=c,
            evidence=f"T_ii = −½∂F_i/∂θ_i (eq 29) is linear in z0; sympy solves T_ii = 0 for z0. "
                     f"{where}{poses[i, 2]:.2f} mm (branch {i + 1}, β = "
                     f"{np.degrees(poses[i, 0]):.1f}°, γ = {np.degrees(poses[i, 1]):.1f}°); the "
                     f"corrected formula at the inputs of that pose gives {derived[i]:.2f} mm, "
                     f"the printed one {printed[i]:.2f} mm{extra}.",
            test=f"tests/test_singularity.py::test_{id_.replace('-', '_')}", severity="formula",
            affects=affects))

    # eq 35 (§6) repeats eqs 31-34: registered by the workspace chapter as eq35-singular-loci

    # -- §5: forward singularities -----------------------------------------------------
    search = paper_box_search()
    s_paper, at_paper = search.minimum("G_paper")
    s_act, at_act = search.minimum("G_actuated")
    w = parallelogram_height(PAPER)
    surface = forward_measures(*self_motion_surface(PAPER), PAPER)
    out.append(Erratum(
        id="G-determinant-undefined", where="§5", section="§5",
        title="|G| of the 4×3 matrix G is not defined",
        printed=r"|G| = 0 \text{ (forward singularity)},\ |G| \neq 0",
        corrected=r"\operatorname{rank} G < 3 \iff \sigma_{\min}(G) = 0 \iff \sqrt{\det(G^TG)} = 0 "
                  r"\text{ (all four } 3\times3 \text{ minors vanish)}",
        evidence="G is 4×3 (four inputs, three degrees of freedom): it has no determinant. The "
                 "platform moves with the inputs locked exactly when G x' = 0 has a solution x' ≠ "
                 "0, i.e. rank G < 3; the product of the singular values is √det(GᵀG), the root of "
                 "the sum of the squared 3×3 minors (Cauchy–Binet, tested).",
        test="tests/test_singularity.py::test_G_determinant_undefined", severity="formula",
        affects=(Affect("§5", False, "§5 (2)–(3) rest on |G|; read as rank G < 3 (the "
                                     "chapter's σ_min) the search is meaningful."),
                 Affect("forward-singularity-criterion", False, "the criterion holds as "
                                                                "rank G < 3."))))

    line = tilt_line()
    ratios = ", ".join(format_small(v) for v in line["ratio"])
    act = ", ".join(f"{v:.2f}" for v in line["actuated"])
    g_end = np.degrees(line["gamma_end"])
    out.append(Erratum(
        id="no-forward-singularity-claim", where="§5", section="§5",
        title="The paper's G is rank-deficient inside the searched box (on a surface and on a "
              "line), and the §8 conclusion with it",
        printed=r"-50^\circ \le \beta, \gamma \le 50^\circ,\ 250 \le z_0 \le 650\text{ mm: }|G| "
                r"\neq 0\text{, no forward and no combined singularity}",
        corrected=r"\operatorname{rank} G = 2 \text{ on } z_0 = \sqrt{l^2 - e_1^2}\,c\beta \text{ "
                  r"for every } \gamma\text{ (}e_2 = l\text{) and on the line } \beta = 0,\ z_0 = "
        + f"{line['z0']:.3f}" + r"\text{ mm for every reachable } \gamma\text{; combined at "
        r"its ends } \gamma = \pm" + f"{g_end:.2f}" + r"^\circ\text{; none for the actuated "
        r"middle joints}",
        evidence=f"On the 1°×1°×2 mm grid ({search.size} poses, "
                 f"{100 * search.reachable_share:.1f}% reachable) the smallest σ_min of G "
                 f"diag(1,1,l)/l² is {s_paper:.1e} at β = {np.degrees(at_paper[0]):.0f}°, z0 = "
                 f"{at_paper[2]:.0f} mm. Exactly: with e2 = l the platform turns about the Y axis "
                 f"through O with all four printed inputs fixed along z0 = {w:.2f} mm · cβ "
                 f"(O-B3-E3-A3, O-B4-E4-A4 are rhombi of side l, θ32 = θ42 = 0): a " "self-motion, "
                 "rank G = 2. It lies within the box for |β| ≤ "
                 f"{np.degrees(np.arccos(search.z0[0] / w)):.1f}°. A second locus, which the grid "
                 f"misses (a line between its planes; σ_min {line['grid_sigma']:.3f} at the "
                 f"nearest nodes): at β = 0 the first column of G is (0, 0, G31, G41), and G31 = "
                 f"−G41 = 0 where " "the proximal link B3E3 is parallel to OA3 "
                 "(singularity.tilt_stationary_heights, a " f"cubic in z0²), i.e. at z0 = "
                 f"{line['z0']:.3f} mm for every γ: σ3/σ1 of G_n is {ratios} at γ = −30°, 0°, "
                 f"30°. It lies inside eq 37's z0 range and inside the " "workspace of §6 "
                 "(at β = γ = 0 "
                 + ("every branch reaches and is clear of its inverse singularity"
                    if line["regular"] else
                    "a branch does not reach or is at its inverse singularity")
                 + "; largest joint angle at γ = 0: "
        + ", ".join(f"{r} {v:.1f}°" for r, v in line["joint_angles_deg"].items())
        + f"). It meets the reach boundary at γ = ±{g_end:.2f}° (branch 2, 1 stretched: "
        f"r/2l = {line['end_reach']:.9f}, |T_ii|/l² {format_small(line['end_T'])}, σ3/σ1 "
        f"{format_small(line['end_ratio'])}): a combined "
        "singularity inside the box. For the physically actuated relative middle-joint "
        f"angles the smallest σ_min is {s_act:.3f} (at β = {np.degrees(at_act[0]):.0f}°, γ = "
        f"{np.degrees(at_act[1]):.0f}°, z0 = {at_act[2]:.0f} mm; on the line {act}): no "
        "forward singularity there. On the self-motion surface inside the box the largest "
        f"r_i/2l is {np.nanmax(surface['reach']):.3f} < 1 and the largest σ_min(G_n) "
        f"{np.nanmax(surface['G_paper'][:, -1]):.1e}: rank 2 without an inverse singularity.",
        test="tests/test_singularity.py::test_no_forward_singularity_claim", severity="conclusion",
        affects=(
            Affect("no-forward-singularity", True, "rank G = 2 on the self-motion surface and on "
                                                   f"the line β = 0, z0 = {line['z0']:.3f} mm."),
            Affect("no-combined-singularity", True, f"the line meets the reach boundary at γ = "
                                                    f"±{g_end:.2f}° inside the box: T_ii = 0 "
                                                    "and rank G = 2 there."),
            Affect("only-inverse-singularity", True, "forward (and combined) singularities of "
                                                     "the paper's inputs exist in the box."),
            Affect("abstract", True, "the Chinese abstract's 只存在反解奇异 (only inverse "
                                     "singularities) is the same claim."),
            Affect("Fig. 9", False, "§6 (3) excludes inverse singularities only (考虑到该机构只有"
                                    "反解奇异); the workspace contains the line (largest joint "
                                    f"angle {line['joint_angles_deg']['ends']:.1f}° under "
                                    "`ends`), but a line has no volume and the grid meets it "
                                    "only by chance: Fig. 9's shape is unchanged.")),
        ))

    out.append(Erratum(
        id="abstract-singularity-type", where="abstract", section="§5",
        title="The English abstract names the wrong singularity type",
        printed=paper_singularity.SINGULARITY_CLAIMS_PRINTED["abstract_en"],
        corrected="inverse (boundary) singularities exist wherever a branch is fully stretched; "
                  "forward singularities of the paper's inputs exist on the self-motion surface "
                  "and on the line "
        "β = 0, z0 = " + f"{line['z0']:.1f}" + " mm, combined ones at the ends of that line; "
        "none of the actuated joints in the box",
        evidence="The body (§5), §8 and the Chinese abstract say only inverse singularities exist; "
                 "the English abstract says there is no inverse singularity except the forward "
                 "one. Computed: T_ii = 0 whenever |B_iA_i| = 2l, e.g. at the four poses of eqs "
                 "31–34 above (z0 = " f"{millimetres_list(poses[:, 2])}, every other branch "
                 f"reaching); the reach boundary cuts " "the box, "
                 f"of which {100 * (1 - search.reachable_share):.1f}% is unreachable. Forward "
                 "singularities: see no-forward-singularity-claim. Neither version is right.",
        test="tests/test_singularity.py::test_abstract_singularity_type", severity="conclusion",
        affects=(Affect("abstract-singularity", True, "inverse singularities exist (every "
                                                      "stretched branch), and forward ones of "
                                                      "the paper's inputs too."),)))
    return out


def claims():
    """The claims of §5 (and of the abstracts and §8 on singularities) with computed verdicts,
    a list of :class:`~urr2rru.errata.entry.Claim`."""
    poses, printed, derived = _stretched_heights()
    miss_printed = float(np.nanmax(np.abs(printed - poses[:, 2])))
    miss_derived = float(np.max(np.abs(derived - poses[:, 2])))
    # T_ii at the stretched poses (branch i) and at the home pose, relative to l^2
    T_stretched = max(abs(float(velocity_matrices(*p, PAPER).T[i])) for i, p in enumerate(poses))
    T_home = float(np.abs(velocity_matrices(0.0, 0.0, 550.0, PAPER).T).min())
    condition = T_stretched <= 1e-6 * PAPER.l ** 2 < T_home
    # the paper's G on its own self-motion surface, inside the box of §5 (2)
    b, g = np.radians(10.0), np.radians(15.0)
    G = velocity_matrices(b, g, parallelogram_height(PAPER) * np.cos(b), PAPER).G
    sigma = np.linalg.svd(G @ np.diag([1.0, 1.0, PAPER.l]), compute_uv=False)
    ratio = float(sigma[-1] / sigma[0])
    square = G.shape[-2] == G.shape[-1]
    search = paper_box_search()
    actuated, _ = search.minimum("G_actuated")
    surface = forward_measures(*self_motion_surface(PAPER), PAPER)
    surface_reach = float(np.nanmax(surface["reach"]))
    line = tilt_line()
    forward_exists = ratio < 1e-9 or max(line["ratio"]) < 1e-6
    combined = surface_reach >= 1.0 or (line["end_T"] < 1e-9 and line["end_ratio"] < 1e-9)
    inverse_exists = condition and len(poses) > 0
    return [
        _claim("inverse-singularity-condition", condition,
               "T_ii = σ s r q/2: zero exactly where "
               "branch i is fully stretched (|T_ii|/l² at "
               f"the four stretched poses {format_small(T_stretched / PAPER.l ** 2)}, at the home "
               "pose "
               f"≥ {T_home / PAPER.l ** 2:.2f})",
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
               f"at z0 = √(l² − e1²)·cos β inside the box the paper's G has σ_min/σ_max "
               f"{format_small(ratio)}: a self-motion about Y; on the line β = 0, z0 = "
               f"{line['z0']:.3f} mm it is {format_small(max(line['ratio']))} (the actuated "
               "middle "
               f"joints: σ_min ≥ {actuated:.3f} on the reachable grid)",
               ("no-forward-singularity-claim",), {"sigma_ratio_on_self_motion_surface": ratio,
               "sigma_ratio_on_tilt_line": max(line["ratio"]), "tilt_line_z0_mm": line["z0"],
               "sigma_min_actuated": actuated}),
        _claim("no-combined-singularity", not combined,
               f"where the line β = 0, z0 = {line['z0']:.3f} mm (rank G = 2) meets the reach "
               f"boundary, γ = ±{np.degrees(line['gamma_end']):.2f}°, a branch is stretched: "
               f"|T_ii|/l² {format_small(line['end_T'])}, σ3/σ1 of G "
               f"{format_small(line['end_ratio'])} (on the "
               f"self-motion surface no branch is stretched: largest |B_iA_i|/2l = "
               f"{surface_reach:.3f})",
               ("no-forward-singularity-claim",),
               {"largest_reach_on_self_motion_surface": surface_reach,
                "tilt_line_end_gamma_deg": float(np.degrees(line["gamma_end"])),
                "smallest_T_at_line_end": line["end_T"],
                "sigma_ratio_at_line_end": line["end_ratio"]}),
        _claim("only-inverse-singularity", not forward_exists,
               "forward singularities of the paper's inputs exist on the self-motion "
               "surface and on the line β = 0, z0 = " + f"{line['z0']:.3f} mm; combined ones at "
               "the line's ends",
               ("no-forward-singularity-claim",), {"forward_singularity_found": forward_exists}),
        _claim("abstract-singularity", not inverse_exists and forward_exists,
               "inverse singularities exist at the "
               f"{len(poses)} stretched poses of eqs 31–34 "
               "(every other branch reaching); the English abstract and the body disagree, "
               "and "
               "neither matches the computation",
               ("abstract-singularity-type",), {"inverse_singular_poses_found": len(poses)}),
    ]
