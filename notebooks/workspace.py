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
# # Workspace (§6): reach, interference, singularity, joint-angle limit, Figs. 7–9
#
# Section 6 of the paper bounds the workspace by four conditions — the link
# length, interference between the branches, the inverse singularities
# (eq 35) and a joint-angle limit θ_Ti = acos(q_i·n_Ti/|q_i|) ≤ θ_Timax = 50°
# (eq 36) —, gives the pose ranges it searches (eq 37), draws the flow chart
# of a Matlab grid search (Fig. 8) and the tool-tip workspace (Fig. 9), and
# concludes that the workspace's extent along Y is set by the tool length.
#
# This chapter derives each condition from the geometry, searches eq 37's box
# and a wider one on whole grids at once, and compares every printed relation,
# range and claim with the computation. The paper never defines q_i and n_Ti
# (Fig. 7 is only described), so the chapter implements every plausible
# reading and shows how much each changes the workspace. All numbers are
# computed when the notebook runs (`urr2rru.workspace`); the only typed-in
# numbers are the paper's, in `urr2rru.paper`, and the parameters cell below (the
# design under study, the grid steps, the hand-built poses: change them and rerun,
# README "Rerun a chapter"). The assembly mode is the one of Table 1: every elbow out.
# Eq 37's formulas are evaluated for the design under study; the heights that §5 and §7
# print (last section) are about the paper's design and are checked there.
#
# ```{what-holds}
# §6's claim that the tool length sets the workspace's extent along Y (exactly, from
# eq 28). **What does not:** eq 35's singularity exclusions (they are not the loci
# T_ii = 0), and the pose ranges of eq 37: neither its z0 bounds nor its ±θ_Timax
# ranges are those of the searched workspace, under any reading of the joint-angle limit,
# which the paper leaves undefined (eq 36: every reading is computed below).
# ```

# %% tags=["parameters"]
# The design under study (default: the paper's, urr2rru.paper.mechanism.DIMENSIONS_PRINTED)
l = 400.0  # link length [mm]
e1 = 250.0  # platform half-diagonal [mm]
e2 = 400.0  # base half-diagonal [mm]
H = 50.0  # tool length [mm]
limit_deg = 50.0  # joint-angle limit θ_Timax [deg]
# Grid steps [deg, mm]: eq 37's box (Fig. 9, the tables) and the wider box
step_deg = 1.0
step_mm = 2.0
wide_step_deg = 2.0
wide_step_mm = 4.0
# Singularity margin m [deg]: every bend angle in [m, 180° − m]
margin_deg = 5.0
# (β, γ) [deg] of the hand-built poses with branch 1 stretched (eq 35's check)
stretched_deg = ((6.0, -15.0), (-4.0, -20.0), (2.0, -10.0))
# Fig. 7: branch 3 drawn at β [deg], z0 [mm] (γ = 0)
figure7_beta_deg = -5.0
figure7_z0_mm = 660.0
# Tool lengths H [mm] of the Y-extent check: start, stop, step
tool_lengths_mm = (0.0, 200.0, 25.0)
# The grids of the check of §5's and §7's heights (at the paper's design): the (β, γ) step
# at §7's height [deg]; the (β, γ) and z0 steps in §5's box [deg, mm]
check_step_deg = 1.0
box_step_deg = 2.0
box_step_mm = 5.0

# %% tags=["hide-input"]
import dataclasses

import numpy as np
import pandas as pd
from IPython.display import Markdown
from IPython.display import display

from urr2rru import workspace as W
from urr2rru.figures import workspace as figures_workspace
from urr2rru.formatting import chapter_design
from urr2rru.formatting import design_banner
from urr2rru.geometry import PAPER_DESIGN
from urr2rru.geometry import branch_chords
from urr2rru.grid import pose_axes
from urr2rru.paper import singularity as paper_singularity
from urr2rru.paper import transmission as paper_transmission
from urr2rru.paper import workspace as paper_workspace
from urr2rru.position import inverse_kinematics
from urr2rru.tables import frame_table

deg = np.degrees
design = chapter_design(l, e1, e2, H, limit_deg)
margin = float(np.radians(margin_deg))
display(Markdown(design_banner(design)))

# %% [markdown]
# ## 6 (3) Inverse singularities and eq 35
#
# Each branch closes its loop by h² + v² − 2l(h cos ψ + v sin ψ) = 0
# (eqs 21–24), with (h, v) the chord B_iA_i in the branch plane and ψ the
# distal link's angle. T_ii of §4 is, up to a factor, its derivative in ψ:
# dF/dψ = 2l(h sin ψ − v cos ψ) = 2l·r·sin(ψ − φ), with (h, v) = r(cos φ, sin φ).
# It vanishes exactly when the distal link lies along the chord; the proximal
# link, chord minus distal link, then lies along it too: the branch is
# **stretched** (r = 2l) or **folded** (r = 0). With the elbow half-angle
# δ = acos(r/2l), |T_ii|/l² = |sin 2δ| = |sin(bend)|, the sine of the angle
# between the two links. Checked against central differences of the loop
# equation at random poses:

# %% tags=["hide-input"]
rng = np.random.default_rng(6)
b, g = rng.uniform(-0.3, 0.3, 2000), rng.uniform(-0.3, 0.3, 2000)
z = rng.uniform(1.4, 1.9, 2000) * design.l
keep = W.reach_and_regular(b, g, z, design, margin=0.0)
b, g, z = b[keep], g[keep], z[keep]
ch = branch_chords(design, b, g, z)
h, v = ch[..., 0], ch[..., 1]
_, psi, _ = W.branch_plane_angles(b, g, z, design)


def F(p):
    return h * h + v * v - 2 * design.l * (h * np.cos(p) + v * np.sin(p))


dF = (F(psi + 1e-6) - F(psi - 1e-6)) / 2e-6
gap = np.abs(W.inverse_singularity_measure(b, g, z, design) - np.abs(dF) / (2 * design.l**2))
display(Markdown(f"Largest difference between |sin(bend)| and |dF/dψ|/2l² over {b.size} "
                 f"poses: {gap.max():.1e}."))

# %% [markdown]
# Eq 35 repeats eqs 31–34 as "z0 ≠ …" conditions. Solving dF/dψ = 0, i.e.
# tan ψ = v/h, for z0 gives different expressions (`W.singular_loci_residuals`).
# At poses built by hand where one branch is exactly stretched, the residual
# of each line — zero if the line describes the singularity:

# %% tags=["hide-input"]
b, g = np.radians(np.asarray(stretched_deg, float)).T  # branch 1 the longest
hh = design.e2 - design.e1 * np.cos(g)
z1 = np.cos(b) * (np.sqrt(4 * design.l**2 - hh**2) + design.e1 * np.sin(g)) * (1 - 1e-14)
reach1 = np.all(np.isfinite(inverse_kinematics(b, g, z1, design, on_unreachable="nan").theta), -1)
if not reach1.all():
    display(Markdown(f"Poses {', '.join(str(k + 1) for k in np.flatnonzero(~reach1))} of "
                     "`stretched_deg`: another branch cannot reach them; not computed."))
b, g, z1 = b[reach1], g[reach1], z1[reach1]
theta = inverse_kinematics(b, g, z1, design).theta  # all four branches reach
frame_table(pd.DataFrame({
    "β [°]": deg(b), "γ [°]": deg(g), "z0 [mm] (branch 1 stretched)": z1,
    "|B1A1| / 2l": np.hypot(*np.moveaxis(branch_chords(design, b, g, z1), -1, 0))[:, 0]
                   / (2 * design.l),
    "eq 35 line 1 printed, residual [mm]": paper_workspace.singularity_exclusion_printed(
        theta, b, g, z1, design.e1, design.e2)[:, 0],
    "derived, residual [mm]": W.singular_loci_residuals(theta, b, g, z1, design)[:, 0],
}), digits={"β [°]": 0, "γ [°]": 0, "z0 [mm] (branch 1 stretched)": 3, "|B1A1| / 2l": 6,
            "eq 35 line 1 printed, residual [mm]": 3, "derived, residual [mm]": 4})

# %% [markdown]
# The printed lines drop the e1·sγ term of a1, a2 (lines 1–2), use cγ for cβ
# (line 3), and put x0 for z0 with the wrong sign in the denominator (line 4,
# with a4 corrected; erratum `eq35-singular-loci`). In terms of the geometry
# the exclusion is simply 0 < |B_iA_i| < 2l. As "≠" conditions they remove a
# set of measure zero and no grid pose; the search keeps a margin instead: every
# bend angle in [m, 180° − m], i.e. |T_ii|/l² ≥ sin m:

# %% tags=["remove-input"]
m = margin
display(Markdown(
    f"Margin m = {deg(m):.0f}°: 2l·sin(m/2) = {2 * design.l * np.sin(m / 2):.1f} mm ≤ |B_iA_i| ≤ "
    f"2l·cos(m/2) = {2 * design.l * np.cos(m / 2):.2f} mm, |T_ii|/l² ≥ {np.sin(m):.3f}."))

# %% [markdown]
# ## 6 (4) The joint-angle limit, eq 36: which link, from which normal
#
# Every link is perpendicular to its revolute axes, so n_Ti cannot be a
# revolute joint's axis — that angle is 90° at every pose:

# %% tags=["hide-input"]
b, g = rng.uniform(-0.2, 0.2, 800), rng.uniform(-0.2, 0.2, 800)
z = rng.uniform(1.625, 1.875, 800) * design.l
keep = W.reach_and_regular(b, g, z, design, margin)
b, g, z = b[keep], g[keep], z[keep]
pts = W.branch_points(b, g, z, design)
angle_to_axis = deg(paper_workspace.joint_angle_printed(pts[:, 2, 1] - pts[:, 2, 0],
                                                np.array([0.0, 1.0, 0.0])))
display(Markdown(f"Angle between branch 3's proximal link and its base R axis (Y) over {b.size} "
                 f"reachable poses: {angle_to_axis.min():.6f}° to {angle_to_axis.max():.6f}°."))

# %% [markdown]
# n_Ti must be the normal of the joint's mount, the usual meaning of such a
# cone limit, and q_i the link leaving the joint. The readings implemented
# (`W.READINGS`):
#
# | variant | joints | q_i | n_Ti |
# |---|---|---|---|
# | `base` | base joints B1–B4 | proximal link B_i → E_i | +Z (base normal) |
# | `platform` | platform joints A1–A4 | distal link A_i → E_i | −w (platform normal) |
# | `ends` | both | both | both |
# | `middle` | actuated middle joints | distal link | proximal link direction (0 = straight) |
# | `ujoint` | the two angles of each U joint (B1, B2, A3, A4) | link | axis-by-axis |
#
# At β = γ = 0 `ends` keeps both links of every branch within θ_Timax of the
# vertical — the reading under which eq 37's lower bound 2l·cos θ_Timax makes
# sense (below). The U joints' two angles multiply to the cone angle
# (cos θ = cos a·cos b, tested), and at B1, B2 one of them is θ11 = −β, at A3,
# A4 one is γ: the reading under which eq 37's ±θ_Timax for β and γ are
# joint limits. Fig. 7 draws the two cone readings on branch 3, from the model (the
# design under study, at the pose of the parameters cell, in the figure's title):

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The joint-angle constraint of eq 36 on branch 3 (the design under study, at the pose in the title, γ = 0), under the cone reading (q the link leaving the joint, n the mount's normal: +Z at the base joint B3, −w at the platform joint A3); shaded: the cones θ_T ≤ θ_Timax (value in the legend). The paper's Fig. 7 is only described; this is one reading of it. Regenerate with `figure7()` of `urr2rru.figures.workspace`.", "name": "fig-workspace-figure7"}, "image": {"alt": "A drawing in the XZ plane of branch 3: the base line at the top, the two links down to the platform edge, shaded cones of 50 degrees half-angle about the base normal at B3 and about the platform normal at A3, with arrows for n and q and arcs marking the joint angles."}}
from urr2rru.figures import data as figure_data

fig = figures_workspace.figure7(float(np.radians(figure7_beta_deg)), figure7_z0_mm, design)
figure_data.save(fig, "fig-workspace-figure7")

# %% [markdown]
# ## Eq 37: the box searched
#
# As printed, and from the geometry. The upper bound √(4l² − (e2 − e1)²) is the
# true supremum of z0: branches 1, 2 span at least e2 − e1 across and z0 down,
# for any β, γ; it is attained only at β = γ = 0 with all four branches
# stretched — a singular pose. The lower bound 2l·cos θ_Timax would be the height
# of a branch with both links tilted by θ_Timax and no horizontal span; at
# β = γ = 0 the chord spans e2 − e1 across, and the lowest z0 with both links
# within θ_Timax of the vertical is l·cos θ_Timax + l·√(1 − ((e2 − e1)/l − sin θ_Timax)²)
# (one link at the limit; `W.lowest_z0_derived`, tested against brute force).
# Eq 37's printed formulas are evaluated for the design under study:

# %% tags=["hide-input"]
box = W.eq37_box(design)
pb = paper_workspace.pose_ranges_printed(design.l, design.e1, design.e2, limit_deg)
frame_table(pd.DataFrame({
    "bound": ["β", "γ", "z0 low", "z0 high"],
    "eq 37 printed": [f"±{deg(pb['beta'][1]):.0f}°", f"±{deg(pb['gamma'][1]):.0f}°",
                      f"{pb['z0'][0]:.1f} mm", f"{pb['z0'][1]:.1f} mm"],
    "from the geometry": ["search range", "search range",
                          f"{W.lowest_z0_derived(design):.1f} mm (both links within "
                          f"{deg(design.joint_limit):.0f}° of vertical, β = γ = 0)",
                          f"{np.sqrt(4 * design.l**2 - (design.e2 - design.e1)**2):.1f} mm "
                          "(reach, β = γ = 0, singular)"],
}))

# %% [markdown]
# ## The search (Fig. 8)
#
# The flow chart of the search as implemented (`W.search`): the whole grid is
# evaluated slab by slab as arrays; there is no loop per pose.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The flow chart of the workspace search as the package implements it (`urr2rru.workspace.search`): whole slabs of the pose grid at once, reach and the singularity margin, then the joint-angle limit of eq 36, the tool tip of eq 28. Replaces the paper's per-pose Matlab loop, which it says is \"combined with eq (26)\". Regenerate with `figure8()` of `urr2rru.figures.workspace`.", "name": "fig-workspace-figure8"}, "image": {"alt": "A flow chart from start to end: a pose grid, the next slab of poses, the chords, a decision on the reach with a no branch to discard pose, the link and joint angles, a decision on the joint-angle limit with a no branch to discard pose, keeping the pose and its tool tip, and a loop back to the next slab until all slabs are done."}}
fig = figures_workspace.figure8()
figure_data.save(fig, "fig-workspace-figure8")

# %% [markdown]
# Eq 37's box and a wider box (|β|, |γ| ≤ 85°, l/100 ≤ z0 ≤ 2l, on a coarser grid) to
# show what eq 37 cuts off; the grid steps are the parameters cell's (below). One row per
# variant: `reach` applies reach and the singularity margin only; every other
# variant adds one reading of eq 36.

# %% tags=["hide-input"]
res = W.search(*pose_axes(box, np.radians(step_deg), step_mm), design, margin)
wide = W.search(*pose_axes(W.wide_box(design), np.radians(wide_step_deg), wide_step_mm), design,
                margin)
GRID = f"{step_deg:g}°, {step_mm:g} mm"


BOUND_NAMES = {"beta_low": "β low", "beta_high": "β high", "gamma_low": "γ low",
               "gamma_high": "γ high", "z0_low": "z0 low", "z0_high": "z0 high"}


def fmt(r, f=".1f"):
    """An interval (low, high) as "[low, high]" with a true minus sign; None stays None."""
    return None if r is None else f"[{r[0]:{f}}, {r[1]:{f}}]".replace("-", "−")


def table(result):
    rows = {}
    for v in W.VARIANTS:
        s = result.summary(v)
        t = s["tool_tip_mm"]
        cut = [k for k, hit in s.get("touches_box", {}).items() if hit]
        rows[v] = {"poses": s["points"], "β [°]": fmt(s["beta_deg"], ".0f"),
                   "γ [°]": fmt(s["gamma_deg"], ".0f"), "z0 [mm]": fmt(s["z0_mm"]),
                   "tip X [mm]": fmt(t["x"]), "tip Y [mm]": fmt(t["y"]),
                   "tip Z [mm]": fmt(t["z"]),
                   "tip volume [dm³]": s["tool_tip_volume_mm3"] / 1e6,
                   "cut by the box at": ", ".join(BOUND_NAMES.get(c, c) for c in cut)
                   or "nowhere"}
    frame = pd.DataFrame(rows).T.rename_axis("variant")
    frame["poses"] = frame["poses"].astype(int)
    return frame_table(frame, index=True, digits={"tip volume [dm³]": 4},
                       missing_note="the variant's workspace is empty on this grid.")


display(Markdown(f"{res.regular.size} + {wide.regular.size} poses searched (timings: "
                 "`benchmarks/bench_workspace.py`). **Eq 37's box** at " + GRID + ":"))
table(res)

# %% tags=["hide-input"]
display(Markdown(f"**The wider box** at {wide_step_deg:g}°, {wide_step_mm:g} mm:"))
table(wide)

# %% tags=["remove-input"]
s_reach, s_ends, s_base = (res.summary(v) for v in ("reach", "ends", "base"))
w_reach = wide.summary("reach")
display(Markdown(
    f"In eq 37's box, reach alone gives β within ±{s_reach['beta_deg'][1]:.0f}°, not "
    f"±{deg(pb['beta'][1]):.0f}°; "
    f"γ is cut by the box at ±{s_reach['gamma_deg'][1]:.0f}° and z0 at its lower bound "
    f"{s_reach['z0_mm'][0]:.1f} mm. In the wide box reach alone reaches z0 = "
    f"{w_reach['z0_mm'][0]:.0f} mm (the lowest searched) and |β| = {w_reach['beta_deg'][1]:.0f}°: "
    f"eq 37 cuts these off. With the cones at both ends the workspace lies well inside "
    f"eq 37's box: β ∈ ±{s_ends['beta_deg'][1]:.0f}°, γ ∈ ±{s_ends['gamma_deg'][1]:.0f}°, "
    f"z0 ∈ [{s_ends['z0_mm'][0]:.1f}, {s_ends['z0_mm'][1]:.1f}] mm — its lowest z0 is "
    + (f"the derived {W.lowest_z0_derived(design):.1f} mm (to the grid step)"
       if abs(s_ends['z0_mm'][0] - W.lowest_z0_derived(design)) <= step_mm else
       f"{s_ends['z0_mm'][0] - W.lowest_z0_derived(design):.1f} mm above the derived "
       f"{W.lowest_z0_derived(design):.1f} mm of β = γ = 0")
    + ", not eq 37's "
    f"{pb['z0'][0]:.1f} mm (errata `eq37-z0-lower-bound`, `eq37-angle-ranges`). The upper "
    f"end {s_ends['z0_mm'][1]:.1f} mm is "
    + ("the singularity margin below" if s_ends['z0_mm'][1] > s_reach['z0_mm'][1] - 2 * step_mm
       else "below") + f" eq 37's {pb['z0'][1]:.1f} mm."))
same = np.array_equal(res.mask("ends"), res.mask("platform"))
BINDING = {True: "the platform cone is always the binding one — whenever the base cone is "
                 "violated, so is the platform cone",
           False: "both cones bind somewhere"}
display(Markdown(
    f"The `ends` and `platform` workspaces are {'identical' if same else 'different'} on this "
    f"grid: {BINDING[same]}. "
    f"`ujoint` has the same β and z0 ranges as `ends` but lets γ reach "
    f"±{res.summary('ujoint')['gamma_deg'][1]:.0f}°, since it limits γ and the link angle "
    f"about Y separately instead of their combination."))

# %% [markdown]
# ### Grid convergence
#
# The grid steps doubled, as given and halved (reach and `ends`; pose-space volume with trapezoid
# weights, tool-tip volume as the sum of |det ∂D/∂(β, γ, z0)| over the cells,
# det = −H cγ secβ (H cγ + z0 secβ)):

# %% tags=["hide-input"]
rows = []
for a_deg, a_mm in ((2 * step_deg, 2 * step_mm), (step_deg, step_mm),
                   (step_deg / 2, step_mm / 2)):
    r = W.search(*pose_axes(box, np.radians(a_deg), a_mm), design, margin, readings=("ends",))
    for v in ("reach", "ends"):
        rows.append({"step": f"{a_deg}°, {a_mm} mm", "variant": v,
                     "poses": int(r.mask(v).sum()),
                     "pose volume [deg²·mm]": r.pose_volume(v) * deg(1.0) ** 2,
                     "tool-tip volume [mm³]": r.tool_tip_volume(v)})
conv = pd.DataFrame(rows)
conv["change vs previous step "
     "[%]"] = conv.groupby("variant")["tool-tip volume [mm³]"].pct_change() * 100
del r
last = conv[conv["step"] == conv["step"].iloc[-1]].set_index("variant")
display(frame_table(conv, digits={"pose volume [deg²·mm]": 0, "tool-tip volume [mm³]": 0,
                                  "change vs previous step [%]": 2},
                    missing_note="the coarsest grid has no previous step."))
display(Markdown(
    f"From {GRID} to {step_deg / 2:g}°, {step_mm / 2:g} mm the tool-tip volume changes by "
    + ", ".join(f"{last.loc[v, 'change vs previous step [%]']:.2f} % ({v})" for v in last.index)
    + f": the grid of {GRID} gives the volumes to better than "
    f"{np.ceil(last['change vs previous step [%]'].abs().max() * 2) / 2:.1f} %; the changes "
    "are not monotone because the error comes from the staircase of boundary cells."))

# %% [markdown]
# ### Interference, §6 (2)
#
# The paper argues that four branches with revolute actuated joints cannot
# cross. Checked as the smallest distance between the link segments of
# different branches (segments of zero thickness; the platform joints of
# adjacent branches are √2·e1 apart, an upper bound):

# %% tags=["hide-input"]
coarse = W.search(*pose_axes(box, np.radians(2 * step_deg), 2 * step_mm), design, margin)
rows = {}
for name, result, v in (("eq 37 box, reach", coarse, "reach"), ("eq 37 box, ends", coarse, "ends"),
                        ("wide box, reach", wide, "reach")):
    bb, gg, zz = result.poses(v)
    d = W.branch_link_distance(bb, gg, zz, design)
    k = int(np.nanargmin(d))
    rows[name] = {"poses": bb.size, "smallest link distance [mm]": d[k],
                  "at β [°]": deg(bb[k]), "γ [°]": deg(gg[k]), "z0 [mm]": zz[k]}
display(frame_table(pd.DataFrame(rows).T.rename_axis("search"), index=True,
                    digits={"smallest link distance [mm]": 1, "at β [°]": 0, "γ [°]": 0,
                            "z0 [mm]": 0}))
near = {k: v["smallest link distance [mm]"] for k, v in rows.items()}
inside = min(near["eq 37 box, reach"], near["eq 37 box, ends"])
display(Markdown(f"√2·e1 = {np.sqrt(2) * design.e1:.1f} mm. Within eq 37's box the links "
                 f"of different branches stay at least {inside:.1f} mm apart"
                 + (", so the conclusion holds there" if inside > 0 else
                    ": they touch, and the conclusion fails there")
                 + f"; in the wide box they come within {near['wide box, reach']:.1f} mm at "
                 "extreme poses."))

# %% [markdown]
# ## Fig. 9: the tool-tip workspace
#
# The reading `ends` (cones at both ends of every branch), coloured by the
# joint-angle margin θ_Timax − max θ_Ti; in grey the reach-only set (reach and
# singularity margin), both from eq 37's box on the grid of the parameters cell:

# %% tags=["remove-input"]
display(Markdown(f"Fig. 9's grid: {GRID} (`step_deg`, `step_mm`)."))

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The tool-tip workspace with cones at both ends of every branch (eq 37's box on the grid of the parameters cell, stated above the figure), coloured by the margin to the joint-angle limit, in 3-D at true aspect (the box's sides in the ratio of the data's ranges: the workspace is thin along Y) and in three projections, over the reach-only set in grey. Corrects Fig. 9's ranges. Regenerate with `figure9(result, 'ends')` of `urr2rru.figures.workspace`, result from `urr2rru.workspace.search`.", "name": "fig-workspace-figure9"}, "image": {"alt": "A 3-D scatter of tool-tip points forming a thin curved slab, much wider in X than in Y, and its XY, XZ and YZ projections; coloured points from yellow at the centre to dark at the border lie inside a larger grey cloud of the reach-only workspace."}}
fig = figures_workspace.figure9(res, "ends", rng=np.random.default_rng(9), max_points=3000)
figure_data.save(fig, "fig-workspace-figure9")

# %% [markdown]
# {screen}`The same workspace in 3-D, to turn (drag) and zoom (scroll), with the margin on hover:`

# %% tags=["remove-input"]
from urr2rru.figures import interactive

figure_data.with_download(interactive.workspace.figure9(res, "ends", rng=np.random.default_rng(9), max_points=6000))

# %% [markdown]
# How much each reading of eq 36 changes the workspace: the z0 span at each
# (β, γ), one panel per variant:

# %% tags=["hide-input"] mystnb={"figure": {"caption": "How each reading of eq 36 shapes the workspace: the z0 span of the workspace at each (β, γ), one panel per reading, on one colour scale. Not a figure of the paper, which does not define q_i and n_Ti. Regenerate with `figure_variants(result)` of `urr2rru.figures.workspace`.", "name": "fig-workspace-variants"}, "image": {"alt": "Six colour maps over gamma and beta, one per reading: reach only covers the most, the base cone a little less, the platform and both-ends cones a much smaller central patch, the middle-joint reading and the U-joint reading patches of their own shapes."}}
fig = figures_workspace.figure_variants(res)
figure_data.save(fig, "fig-workspace-variants")

# %% [markdown]
# ### "The Y extent is set by the tool length"
#
# With y0 = 0 (§3.1), eq 28 gives D_y = −H sin γ: the Y extent of the tool tip
# is H·(sin γ_max − sin γ_min), and the pose workspace does not depend on H.
# Searched for several tool lengths:

# %% tags=["hide-input"]
h0, h1, dh = tool_lengths_mm
H_values = np.arange(h0, h1 + dh / 2, dh)
axes_coarse = pose_axes(box, np.radians(step_deg), 2 * step_mm)
y_extent, predicted = [], []
for tool in H_values:
    s = W.search(*axes_coarse, dataclasses.replace(design, H=float(tool)), margin,
                 readings=("ends",)).summary("ends")
    y_extent.append(s["tool_tip_mm"]["y"][1] - s["tool_tip_mm"]["y"][0])
    predicted.append(tool * (np.sin(np.radians(s["gamma_deg"][1]))
                          - np.sin(np.radians(s["gamma_deg"][0]))))

# %% tags=["hide-input"] mystnb={"figure": {"caption": "§6's claim that the tool length sets the workspace's extent along Y, checked: the Y extent of the searched tool-tip workspace (cones at both ends) against the tool length H, with the prediction H (sin γ_max − sin γ_min) of eq 28. Regenerate with `figure_y_extent(…)` of `urr2rru.figures.workspace` (the call is this cell's source).", "name": "fig-workspace-y-extent"}, "image": {"alt": "Line plot of the Y extent in millimetres against the tool length: the searched points lie on the straight predicted line through the origin."}}
fig = figures_workspace.figure_y_extent(H_values, y_extent, predicted)
figure_data.save(fig, "fig-workspace-y-extent")

# %% tags=["remove-input"]
display(Markdown(
    f"Largest difference between the searched Y extent and H·(sin γ_max − sin γ_min): "
    f"{np.max(np.abs(np.array(y_extent) - predicted)):.1e} mm; at H = {H_values[0]:g} mm the "
    f"extent is {y_extent[0]:.1f} mm. The claim holds, trivially: the platform origin never leaves the "
    "XZ plane, so only the tool's tilt by γ moves the tip along Y, and without a tool the "
    "tool-tip set is a planar region of volume zero (det ∂D/∂pose = 0 at H = 0)."))

# %% [markdown]
# ## The z0 values of §5 and §7 against §6 (at the paper's design)
#
# §7 draws its LTI atlas (Fig. 10) at z0 = 300 mm, "β, γ as in the workspace";
# §5 searches |G| ≠ 0 over −50° ≤ β, γ ≤ 50°, 250 ≤ z0 ≤ 650 mm. These heights are
# printed for the paper's design, so they are checked at the paper's design, whatever the
# parameters cell holds:

# %% tags=["hide-input"]
pp = paper_workspace.pose_ranges_printed()            # eq 37 at the paper's design
sb = paper_singularity.SINGULARITY_BOX_PRINTED
(b_lo, b_hi), (g_lo, g_hi) = sb["beta_deg"], sb["gamma_deg"]
b_axis = np.arange(b_lo, b_hi + check_step_deg / 2, check_step_deg)
g_axis = np.arange(g_lo, g_hi + check_step_deg / 2, check_step_deg)
bb, gg = np.meshgrid(np.radians(b_axis), np.radians(g_axis))
ok300 = W.reach_and_regular(bb, gg, paper_transmission.LTI_Z0_PRINTED, PAPER_DESIGN)
z300 = paper_transmission.LTI_Z0_PRINTED
worst = np.where(ok300, W.largest_joint_angle(bb, gg, z300, PAPER_DESIGN, "ends"),
                 np.nan)
b_axis = np.arange(b_lo, b_hi + box_step_deg / 2, box_step_deg)
g_axis = np.arange(g_lo, g_hi + box_step_deg / 2, box_step_deg)
z_axis = np.arange(sb["z0_mm"][0], sb["z0_mm"][1] + box_step_mm / 2, box_step_mm)
B5, G5, Z5 = np.meshgrid(np.radians(b_axis), np.radians(g_axis), z_axis, indexing="ij")
reach5 = W.reach_and_regular(B5, G5, Z5, PAPER_DESIGN, margin=0.0)
display(Markdown(
    f"- z0 = {paper_transmission.LTI_Z0_PRINTED:.0f} mm is below eq 37's lower bound "
    f"{pp['z0'][0]:.1f} mm. "
    f"The mechanism can be assembled at {int(ok300.sum())} of {ok300.size} (β, γ) of a {check_step_deg:g}° grid "
    f"there, but the smallest largest joint angle (cones at both ends) is "
    f"{deg(np.nanmin(worst)):.1f}°: no pose at that height is in the joint-limited workspace "
    f"(erratum `lti-z0-outside-workspace`).\n"
    f"- §5's box: {100 * (1 - reach5.mean()):.0f} % of its poses ({box_step_deg:g}°, {box_step_mm:g} mm grid) cannot be "
    f"assembled at all, and {100 * (Z5 < pp['z0'][0]).mean():.0f} % lie below eq 37's "
    "z0 range (erratum `singularity-search-box`)."))

# %% [markdown]
# ## Errata of §6
#
# From the errata registry (`urr2rru.errata`), about the paper's design, each entry backed by a test that
# fails on the printed version, in `tests/test_workspace.py` (this chapter also
# checks the z0 values that §5 and §7 use against eq 37) and, for the two
# ambiguities of §6 (eq 36's joint angle, the search "combined with eq (26)"),
# in `tests/test_errata_text.py`:

# %% tags=["remove-input"]
from urr2rru.errata import render as errata_render

display(Markdown(errata_render.markdown(ids=["eq35-singular-loci", "eq36-joint-angle",
                                      "eq37-z0-lower-bound", "eq37-angle-ranges",
                                      "workspace-search-equation", "lti-z0-outside-workspace",
                                      "singularity-search-box"])))
