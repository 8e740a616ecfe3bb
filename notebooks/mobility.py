# ---
# jupyter:
#   jupytext:
#     formats: ipynb,py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3 (ipykernel)
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Mobility by screw theory (§2): eqs 1–8, Fig. 3
#
# Section 2 of the paper writes the joint twists of branch 1 (eq 1), the
# constraint wrenches of the four branches (eqs 2, 3 and 5 — there is no
# eq 4), finds one common constraint (λ = 1) and two redundant ones (v = 2),
# evaluates the modified Grübler–Kutzbach formula (eqs 6–7, {cite:p}`huang2013mobility`) to M = 3 "in this
# configuration", names the three motions (rotations about B1B2 and oA3, a
# translation along Oo) and concludes the form R = R_Y(β)R_u(γ) of the
# platform's orientation (eq 8).
#
# This chapter builds every joint twist from the geometry at a pose, computes
# each branch's constraint wrenches as the reciprocal system of its twists
# (`urr2rru.screws`, numerically; twists and wrenches as in {cite:t}`lynch2017modern`), derives λ, v and the counts n, g, Σf from
# the mechanism, and checks each printed screw and claim — at the home pose
# and at general poses, instantaneously and for finite motion (loops closed by
# Newton's method from perturbed joints). Everything below is computed when the
# notebook runs; the only typed-in numbers are the paper's, in
# `urr2rru.paper`, and the parameters cell below (the design under study and its
# poses: change them and rerun, README "Rerun a chapter"). The printed screws of
# §2 are formulas in the pose and the joint angles: they are checked for the design under
# study.
#
# ```{what-holds}
# The three degrees of freedom (eq 7), the three motions §2 names and the form
# R = R_Y(β)R_u(γ) of eq 8, at general poses and for finite motion; the constraint
# screws of branches 1 and 2 (eqs 2–3). **What does not:** eq 5's constraint forces
# of branches 3 and 4 (through A3, A4, not B3, B4) and its couple (along Z only at
# β = 0), and a few slips of §1 in the description of the branches.
# ```
#
# **Conventions** (`urr2rru.screws`): twists (ω; v), v the velocity of the body
# point at the frame's origin; wrenches (f; m), m the moment about the origin;
# reciprocal product ω·m + v·f; millimetres. Ranks and null spaces use the
# dimensionless screws (ω; v/l), (f; m/l) with l the link length and a relative
# tolerance of `screws.DEFAULT_TOLERANCE`.

# %% tags=["parameters"]
# The design under study (default: the paper's, urr2rru.paper.mechanism.DIMENSIONS_PRINTED)
l = 400.0  # link length [mm]
e1 = 250.0  # platform half-diagonal [mm]
e2 = 400.0  # base half-diagonal [mm]
H = 50.0  # tool length [mm]
limit_deg = 50.0  # joint-angle limit θ_Timax [deg]
# Its poses (β [deg], γ [deg], z0 [mm]): home, tilted, and a third start of the
# finite-motion check
home_deg = (0.0, 0.0, 550.0)
tilted_deg = (20.0, 10.0, 500.0)
third_deg = (-15.0, 20.0, 600.0)
# The random poses: z0 between these multiples of l, |β|, |γ| ≤ this many degrees
sample_z0_over_l = (1.05, 1.625)
sample_angle_deg = 30.0

# %% tags=["hide-input"]
import numpy as np
import pandas as pd
from IPython.display import Markdown
from IPython.display import display

from urr2rru import mobility as mo
from urr2rru import screws as sc
from urr2rru.errata import render as errata_render
from urr2rru.figures import mobility as figures_mobility
from urr2rru.formatting import chapter_design
from urr2rru.formatting import design_banner
from urr2rru.formatting import format_small
from urr2rru.formatting import rounded
from urr2rru.formatting import signed
from urr2rru.geometry import PAPER_DESIGN
from urr2rru.paper import mobility as paper_mobility
from urr2rru.position import inverse_kinematics
from urr2rru.symbolic import evaluate_printed
from urr2rru.tables import frame_table
from urr2rru.tables import math

design = chapter_design(l, e1, e2, H, limit_deg)


def pose_rad(p):
    """(β, γ [deg], z0 [mm]) -> (β, γ [rad], z0 [mm])."""
    return (float(np.radians(p[0])), float(np.radians(p[1])), float(p[2]))


HOME, TILTED, THIRD = pose_rad(home_deg), pose_rad(tilted_deg), pose_rad(third_deg)
COLS = ["ω1 | f1", "ω2 | f2", "ω3 | f3", "v1 | m1", "v2 | m2", "v3 | m3"]


def screw_name(name):
    """'$11' -> the screw symbol as math ($ with subscript 11; 'r11': reciprocal)."""
    if name.startswith("$r"):
        return math(rf"\$^r_{{{name[2:]}}}")
    return math(rf"\${{}}_{{{name[1:]}}}") if name.startswith("$") else name


def screw_frame(screws, names, **extra):
    """Screws as a table: one row each, (ω | f; v | m) in columns, 3 decimals."""
    frame = pd.DataFrame(rounded(screws), columns=COLS)
    frame.insert(0, "screw", [screw_name(n) for n in names])
    for key, values in extra.items():
        frame[key] = list(values)
    return frame_table(frame, digits={c: 3 for c in COLS})


display(Markdown(design_banner(design)))

# %% [markdown]
# ## The branches, read from §1
#
# §1 is not consistent about the joint order: it says branches 1, 2 connect
# base and platform "through two R and one U in order" yet calls them URR, and
# that branches 3, 4 connect them "through a U and two R in order" yet calls
# them RRU; it also calls B3, B4 the revolute centres "connected to the moving
# platform". The reading implemented (`urr2rru.mobility`) is the one that the
# names, the point definitions of B1, B2 (U centres on the base) and A3, A4 (U
# centres on the platform), eq 16 and the rotation of branch frames 1, 2 about
# Y (eq 11) all support:
#
# - **branches 1, 2 (U-R-R):** the U at B_i turns about B1B2 (Y, the base-fixed
#   axis y_i) and about x_i, normal to the branch plane; the actuated R at the
#   elbow and the R at A_i are parallel to x_i. The loop closure forces
#   θ11 = θ21 = −β, which makes x_i the platform's u axis.
# - **branches 3, 4 (R-R-U):** the R at B_i, the actuated R at the elbow and
#   the U's first axis at A_i are parallel to Y; the U's second axis is the
#   platform's u axis (along oA3) through A_i.
#
# Branch 1's joint twists in its frame B1-x1y1z1 (origin B1, axes the columns
# of R1, eq 11), against eq 1 with its undefined moment symbols replaced by
# what they must be, a13 = l sθ12, b13 = −l cθ12, a14 = l(sθ12 + sθ13),
# b14 = −l(cθ12 + cθ13) (the elbow and A1 of eq 16):

# %% tags=["hide-input"]
def eq1_table(pose):
    tb = mo.to_branch_frames(mo.branch_joint_twists(*pose, design), pose[0], design)[0]
    sol = inverse_kinematics(*pose, design)
    t12, t13, l = sol.proximal[0], sol.theta[0], design.l
    printed = paper_mobility.branch1_twists_printed(l * np.sin(t12), -l * np.cos(t12),
                                        l * (np.sin(t12) + np.sin(t13)),
                                        -l * (np.cos(t12) + np.cos(t13)))
    return screw_frame(tb, ["$11", "$12", "$13", "$14"],
                       **{"= eq 1": np.all(np.abs(tb - printed) < 1e-9, axis=1)})


display(Markdown(f"At the home pose (β = {np.degrees(HOME[0]):.0f}°, γ = {np.degrees(HOME[1]):.0f}°, "
                 f"z0 = {HOME[2]:.0f} mm):"), eq1_table(HOME))
display(Markdown(f"At a tilted pose (β = {np.degrees(TILTED[0]):.0f}°, "
                 f"γ = {np.degrees(TILTED[1]):.0f}°, z0 = {TILTED[2]:.0f} mm):"),
        eq1_table(TILTED))

# %% [markdown]
# Eq 1 holds at every pose, $\$_{12} = (0,1,0;0,0,0)$ included: in the branch frame
# the base-fixed U axis y1 passes through the origin B1. In the fixed frame the
# twists are those of the lines through the joint points (eq 38 of §7 prints
# branch 1's); all sixteen at the tilted pose:

# %% tags=["hide-input"]
T_tilt = mo.branch_joint_twists(*TILTED, design)
screw_frame(T_tilt.reshape(16, 6), [f"${i}{k}" for i in range(1, 5) for k in range(1, 5)])

# %% [markdown]
# ## Constraint wrenches (eqs 2–5)
#
# Each branch's constraint wrenches are the reciprocal system of its four
# joint twists, computed by SVD. To compare them with the printed ones, each
# system is shown in its branch frame in reduced row echelon form (a canonical
# basis: two systems span the same wrenches exactly when these forms agree),
# and each printed wrench is tested directly: it is a constraint of a branch
# exactly when its reciprocal product with all four joint twists is zero.

# %% tags=["hide-input"]
PRINTED = [paper_mobility.BRANCH1_CONSTRAINTS_PRINTED, paper_mobility.BRANCH2_CONSTRAINTS_PRINTED,
           paper_mobility.BRANCH3_CONSTRAINTS_PRINTED, paper_mobility.BRANCH4_CONSTRAINTS_PRINTED]
EQ = ["2", "2", "3", "3", "5", "5", "5", "5"]
NAMES = [f"$r{i}{k}" for i in range(1, 5) for k in range(1, 3)]
branch_twists = {pose: mo.to_branch_frames(mo.branch_joint_twists(*pose, design), pose[0], design)
                 for pose in (HOME, TILTED)}
rows = []
for n, (_name, eq) in enumerate(zip(NAMES, EQ)):
    w = np.array(PRINTED[n // 2][n % 2])
    row = {"wrench": screw_name(_name), "eq": eq,
           "printed (branch frame)": "(" + ", ".join(map(str, w.astype(int).tolist())) + ")"}
    for label, pose in (("home", HOME), ("tilted", TILTED)):
        r = mo.reciprocity_residual(branch_twists[pose][n // 2], w[None])
        row[f"max |∘ joint twists| at {label}"] = format_small(r)
    rows.append(row)
display(Markdown("Each printed wrench against its branch's joint twists (the product is in "
                 "mm for a force, dimensionless for a couple):"),
        frame_table(pd.DataFrame(rows)))

# %% tags=["hide-input"]
Wb_tilt = mo.to_branch_frames(mo.branch_constraint_wrenches(mo.branch_joint_twists(*TILTED, design),
                                                            design), TILTED[0], design)
canon = np.concatenate([sc.normalize(sc.reduced_row_echelon(Wb_tilt[i], design.l))
                        for i in range(4)])
display(Markdown("The computed systems at the tilted pose, in the branch frames (canonical "
                 "basis, each screw scaled to a unit direction):"),
        screw_frame(canon, [f"branch {i} #{k}" for i in range(1, 5) for k in (1, 2)]))

# %% [markdown]
# The canonical basis of branches 3, 4 mixes the two constraints: its force
# row is the line parallel to Y through the point where the u axis through A_i
# meets the plane z = 0 of the branch frame — equivalent to the force through
# A_i plus a multiple of the couple, since any Y-parallel line that meets that
# axis is in the system.

# %% [markdown]
# What the computation shows:
#
# - **Eqs 2 and 3 hold** in the branch frames at every pose: a couple along
#   z_i and a force along x_i through B_i. The force is parallel to x_i — the
#   U's moving axis, parallel to the two R axes — not to y_i (the other "one of
#   the revolute axes" of the text): a force along y1 through B1 has a non-zero
#   product with $\$_{13}$ and $\$_{14}$ (tests).
# - **Eq 5 fails.** The force of branches 3, 4 must meet the U axis u at A_i,
#   so it passes through A_i — as the text below eq 5 says (过A3、A4) — not
#   through the branch-frame origin B_i; at the home pose its products with the
#   joint twists are of the size of z0, at every pose. The couple is along
#   (sβ, 0, cβ) in branch frames 3, 4 (which keep the fixed axes), along Z only
#   at β = 0.
#
# The derived closed forms (`mobility.constraint_wrenches_closed_form`) span the
# same systems as the SVD at random poses (tests). With the chords (a_i, c_i)
# of eq 19:

# %% tags=["hide-input"]
rng = np.random.default_rng(2018)
a = float(np.radians(sample_angle_deg))
b, g = rng.uniform(-a, a, 300), rng.uniform(-a, a, 300)
z = rng.uniform(*sample_z0_over_l, 300) * design.l
reach = np.isfinite(inverse_kinematics(b, g, z, design, on_unreachable="nan").theta).all(-1)
b, g, z = b[reach][:200], g[reach][:200], z[reach][:200]  # poses every branch reaches
T = mo.branch_joint_twists(b, g, z, design)
W = mo.branch_constraint_wrenches(T, design)
Tb, C = mo.to_branch_frames(T, b, design), mo.constraint_wrenches_closed_form(b, g, z, design)
same = sc.system_rank(np.concatenate([mo.to_branch_frames(W, b), C], -2), design.l) == 2
display(Markdown(
    f"Over {b.size} random poses (seed 2018, |β|, |γ| ≤ {sample_angle_deg:.1f}°, z0 in "
    f"[{z.min():.0f}, {z.max():.0f}] mm): closed form = SVD span at "
    f"{int(same.all(axis=-1).sum())} poses; largest |closed form ∘ joint twists|: "
    f"{format_small(mo.reciprocity_residual(Tb, C).max())} mm; smallest "
    f"|printed eq 5 force ∘ joint twists of branch 3|: "
    f"{mo.reciprocity_residual(Tb[:, 2], np.array(PRINTED[2])[1:]).min():.1f} mm."))

# %% [markdown]
# ## Common and redundant constraints, the order and eq 7
#
# The paper's argument: the four couples have one direction, so λ = 1 and the
# order is d = 6 − λ = 5; the two pairs of parallel forces (through B1, B2 and
# through A3, A4) are each equivalent to one force and one couple "perpendicular
# to the base", hence v = 2. Computed from ranks (`mobility.mobility_counts`):
# λ = dim ∩W_i = 6 − rank ∪T_i, the union's rank, v = Σ(rank W_i − λ) −
# (rank ∪W − λ), and the instantaneous mobility 6 − rank ∪W; n, g and f_i from
# the name 2URR-2RRU (`mobility.mechanism_counts`):

# %% tags=["hide-input"]
counts = mo.mobility_counts(T, design)
mech = mo.mechanism_counts()
p = paper_mobility.GK_COUNTS_PRINTED


def span(a):
    a = np.unique(a)
    return str(a[0]) if a.size == 1 else f"{a.min()} to {a.max()}"


frame_table(pd.DataFrame({
    "count": ["λ common constraints", "d = 6 − λ", "v redundant", "n links (with base)",
              "g joints", "Σ f_i (U = 2)", "M of eq 6", "6 − rank ∪W (instantaneous)"],
    "printed": [paper_mobility.COMMON_CONSTRAINTS_PRINTED, p["d"], p["v"], p["n"], p["g"],
                p["sum_f"],
                paper_mobility.MOBILITY_PRINTED, paper_mobility.MOBILITY_PRINTED],
    f"computed, {b.size} random poses": [span(counts.common), span(counts.order),
                                         span(counts.redundant), mech["n"], mech["g"],
                                         mech["sum_f"], span(counts.gk), span(counts.dof)],
}))

# %% [markdown]
# Every count of eq 7 is right and none depends on "this configuration": they
# hold at every random pose. The common constraint is the couple along
# z1 = (sβ, 0, cβ) — the same for all four branches at every pose, as the paper
# says — but that couple, and the couple equivalent to each pair of parallel
# forces, is normal to the base only at β = 0 (erratum `couple-normal-to-base`).
# Eq 3's "branch 2's constraints are the same as branch 1's" is true even in
# the fixed frame, as spans: the force through B2 is the force through B1 plus
# that couple. The same holds for branches 3 and 4, which is why the eight
# wrenches have rank 3 only. The redundant count with the common constraint
# kept, d = 6, is 5; it reappears below as the five dependent rows of the loop
# equations.

# %% tags=["remove-input"]
W_tilt = mo.branch_constraint_wrenches(T_tilt, design)
common = sc.normalize(sc.span_intersection([W_tilt[i] for i in range(4)], design.l))[0]
common = common * np.sign(common[5])
bt = TILTED[0]
off = np.degrees(np.arccos(min(1.0, common[3:] @ [np.sin(bt), 0, np.cos(bt)])))
display(Markdown(
    f"At the tilted pose (β = {np.degrees(bt):.0f}°) the common constraint, in the fixed "
    f"frame, is (f; m) = {tuple(rounded(common, 3).tolist())}: a couple "
    f"{np.degrees(np.arccos(common[5])):.1f}° from Z and "
    f"{format_small(off, 1e-3)}° from (sβ, 0, cβ)."))

# %% [markdown]
# ## The platform's motion
#
# The platform twists allowed by all four branches are the reciprocal of the
# union of the constraint wrenches. The paper's three motions are built from the
# points alone (`mobility.claimed_platform_twists`: the line B1B2, the line
# oA3, the direction Oo) and tested one by one at the random poses:

# %% tags=["hide-input"]
P = mo.platform_twist_system(W, design)
claimed = mo.claimed_platform_twists(b, g, z, design)
rates = mo.pose_rate_twists(b, g, z)
W8 = W.reshape(-1, 8, 6)
rows = {name: {"allowed at (of poses)": int(sc.span_contains(P, claimed[:, k], design.l).sum()),
               "max |∘ constraints| [mm]": format_small(
                   mo.reciprocity_residual(claimed[:, k:k + 1], W8).max())}
        for k, name in enumerate(paper_mobility.MOTIONS_PRINTED)}
together = sc.system_rank(np.concatenate([P, claimed], -2), design.l) == 3
rows["the three together span it"] = {
    "allowed at (of poses)": int((together & (sc.system_rank(claimed, design.l) == 3)).sum()),
    "max |∘ constraints| [mm]": "—"}
rows["d/dt (β, γ, z0) with eq 8 and P = (z0 tanβ, 0, z0)"] = {
    "allowed at (of poses)": int((sc.system_rank(np.concatenate([P, rates], -2), design.l)
                                  == 3).sum()),
    "max |∘ constraints| [mm]": format_small(mo.reciprocity_residual(rates, W8).max())}
display(Markdown(f"{b.size} random poses:"),
        frame_table(pd.DataFrame(rows).T.rename_axis("motion"), index=True))

# %% [markdown]
# All three claims hold at general poses, not only at the home pose: the
# rotation axis is still the line B1B2, the second still the line oA3, and the
# translation is still along Oo, because x0 = z0 tanβ makes Oo parallel to
# x1 × Y ∝ (sβ, 0, cβ), the only translation both kinds of constraint force
# allow. The twists of the paper's parameterisation (β, γ, z0) span the same
# space. A basis at the tilted pose, in the fixed frame (reduced row echelon
# form; the same is printed by the command below):

# %% tags=["remove-input"]
display(Markdown(f"`urr2rru mobility {tilted_deg[0]:g} {tilted_deg[1]:g} {tilted_deg[2]:g}"
                 + ("" if design == PAPER_DESIGN else
                    f" --l {l:g} --e1 {e1:g} --e2 {e2:g} --H {H:g}") + "`"))

# %% tags=["hide-input"]
screw_frame(sc.normalize(sc.reduced_row_echelon(mo.platform_twist_system(W_tilt, design),
                                                design.l)),
            ["basis 1", "basis 2", "basis 3"])

# %% [markdown]
# ## Eq 8 against the constraint
#
# The angular velocities allowed are the ω parts of these twists: a plane,
# normal to Y × u, spanned by Y and u. R = R_Y(β)R_u(γ) has ω = β̇Y + γ̇u,
# in that plane at every (β, γ); the other order R_u(γ)R_Y(β) does not. Eq 8's
# printed matrix is that product:

# %% tags=["hide-input"]
Rp = evaluate_printed(paper_mobility.ROTATION_MATRIX_PRINTED, beta=b, gamma=g)
Ry = mo.rotation_matrix(b, 0 * b) @ mo.rotation_matrix(0 * b, g)  # elementary rotations
normal = np.cross([0.0, 1.0, 0.0], Rp[..., :, 0])
allowed_off = np.abs(np.einsum("kij,kj->ki", P[..., :3], normal)).max()
display(Markdown(
    f"Largest |eq 8 − R_Y(β)R_X(γ)|: {format_small(np.abs(Rp - Ry).max())}. Largest "
    f"|allowed ω · (Y × u)|: {format_small(allowed_off)}; rank of the allowed ω: "
    f"{span(np.linalg.matrix_rank(P[..., :3]))}. Off-plane part of ω for unit β̇, γ̇: "
    f"{format_small(np.abs(mo.angular_velocity_off_plane(b, g, 'Yu')).max())} with "
    f"R_Y(β)R_u(γ), up to {np.abs(mo.angular_velocity_off_plane(b, g, 'uY')).max():.2f} "
    f"with R_u(γ)R_Y(β), over the {b.size} random poses."))

# %% [markdown]
# ## Finite motion: y0 = 0 and x0 = z0 tanβ
#
# The instantaneous analysis says nothing about finite motion by itself. Here
# the sixteen joint angles of a closed configuration are perturbed at random
# (σ = 0.08 rad each), which opens the loops, and projected back onto the
# loop closure by Gauss–Newton on all four branches' loop equations (each
# branch's platform pose by products of exponentials of its joint twists,
# 18 equations; `mobility.close_loops`). The closed configurations reached, at
# three starting poses:

# %% tags=["hide-input"]
rows = []
for pose in (HOME, TILTED, THIRD):
    f = mo.finite_motion_check(*pose, design)
    db, dz = np.degrees(f["beta_change"]), f["z0_change"]
    start = f"({np.degrees(pose[0]):.1f}°, {np.degrees(pose[1]):.1f}°, {pose[2]:.0f} mm)"
    rows.append({"start (β, γ, z0)": start,
                 "max loop residual": format_small(f["residual"], 1e-12),
                 "Δβ range [°]": f"{signed(db[0], 1)} to {signed(db[1], 1)}",
                 "Δz0 range [mm]": f"{signed(dz[0], 1)} to {signed(dz[1], 1)}",
                 "max |y0| [mm]": format_small(f["y0"]),
                 "max |x0 − z0 tanβ| [mm]": format_small(f["x0_minus_z0_tan_beta"]),
                 "max |u·Y|": format_small(f["uY"], 1e-12),
                 "rank ∂(loops)/∂q": int(f["jacobian_rank"])})
frame_table(pd.DataFrame(rows))

# %% [markdown]
# Every closed configuration satisfies the parasitic relations y0 = 0 and
# x0 = z0 tanβ and has u ⟂ Y, i.e. R = R_Y(β)R_u(γ) (eq 8), to round-off, after
# finite changes of β and z0. The reason is geometric: A1, A2 lie in the planes
# through B1, B2 normal to x1 = u, one plane through O, so o·u = 0, which is
# x0 = z0 tanβ; A3, A4 lie in the XZ plane, so y0 = 0. The loop Jacobian
# (18 × 16) has rank 13: 16 − 13 = 3 freedoms and 18 − 13 = 5 dependent loop
# equations, the G-K count with d = 6: 6(10 − 12 − 1) + 16 + 5 = 3.
#
# ## Fig. 3, recomputed
#
# Branch 1's joint-twist axes and its two constraint screws, drawn from the
# computed screws: (a) in B1-x1y1z1 at the home pose, where the couple is along
# z1 and the force along x1 through B1, as in eq 2; (b) in the fixed frame at
# the tilted pose, where the couple leans from Z by β.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Branch 1's joint-twist axes (dashed) and its two constraint screws (red) drawn from the computed screws, (a) in the branch frame B1-x1y1z1 at the home pose, where the couple is along z1 and the force along x1 through B1 as in eq 2, and (b) in the fixed frame at a tilted pose, where the couple leans from Z by β. Reproduces Fig. 3 and extends it to a general pose. Regenerate with `figure3()` of `urr2rru.figures.mobility`.", "name": "fig-mobility-figure3"}, "image": {"alt": "Two 3-D drawings of branch 1 with its three links, the dashed axes of its four joint twists and, in red, a constraint force line through B1 and a constraint couple drawn as a double arrow; on the right the couple is tilted away from the vertical."}}
from urr2rru.figures import data as figure_data

fig = figures_mobility.figure3(HOME, TILTED, design)
figure_data.save(fig, "fig-mobility-figure3")

# %% [markdown]
# ## Errata of §1 and §2
#
# From the errata registry (`urr2rru.errata`). In §1, the description of the
# mechanism read at the start of this chapter: the joint order of the
# branches, the base joints B3, B4 and the vertex order of the two squares
# (each entry's test quotes the paper's text and checks the model's fact):

# %% tags=["remove-input"]
display(Markdown(errata_render.markdown(sections=["§1"])))

# %% [markdown]
# In §2: no error in eqs 1–3, 6–8 and the counts — the computation agrees with
# them — but two entries state how eq 1 (which axis of the U joints is
# base-fixed) and eq 7 ("in this configuration") must be read:

# %% tags=["remove-input"]
display(Markdown(errata_render.markdown(sections=["§2"])))
