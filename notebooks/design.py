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
# # The design space: atlases, Pareto fronts and where the paper's design stands
#
# The paper analyses one design and closes by saying that its mechanism "with designed
# link dimensions is of good
# force/motion transmissibility, which lays the foundation for the optimization" (English
# abstract; §8: "the region of superior transmission is large"). It never optimizes. This
# chapter does, on the package's corrected models: it normalizes the design space, computes
# for every design the workspace, the good-transmission workspace (GTW, Γ ≥ 0.7) and the
# global transmission index (GTI) over the whole workspace under both readings of Γ,
# checks the self-motions of the paper's input model, maps all of it over a grid of
# designs, and finds the Pareto fronts and the best designs under stated constraints.
#
# Everything is recomputed when the chapter runs (`urr2rru.design`); the numbers in the
# text are the computation's. {screen}`The code is behind the toggles.` The design under study (by
# default the paper's), the threshold of good transmission, the atlases' sizes and grids
# and the joint limits are the parameters cell's (change them and rerun, README "Rerun a
# chapter"); the paper's closing claims, at the end, are judged at the paper's design.
#
# ```{what-holds}
# That the corrected transmission index makes the design optimizable (the "foundation
# for the optimization"), once Table 3's systems are corrected. **What does not:** the
# paper's design has no good-transmission workspace under any reading of Γ, so neither
# the abstract's "good force/motion transmissibility" nor §8's "large region of
# superior transmission" holds; the designs that would make them true are below.
# ```

# %% tags=["parameters"]
# The design under study (default: the paper's, urr2rru.paper.mechanism.DIMENSIONS_PRINTED)
l = 400.0  # link length [mm]
e1 = 250.0  # platform half-diagonal [mm]
e2 = 400.0  # base half-diagonal [mm]
H = 50.0  # tool length [mm]
limit_deg = 50.0  # joint-angle limit θ_Timax [deg]
# Good transmission: Γ ≥ good (the paper's 0.7, §7.2)
good = 0.7
# The atlas at the design's joint limit: n × n designs, pose grid [deg, fraction of l]
atlas_n = 30
atlas_step_deg = 3.0
atlas_step_l = 0.03
# The atlas with the joint limit raised [deg]
raised_limit_deg = 70.0
raised_n = 30
raised_step_deg = 4.0
raised_step_l = 0.04
# One design's metrics: its pose grid, and the grid-convergence ladder [deg, fraction of l]
step_deg = 2.0
step_l = 0.02
convergence_grids = ((4.0, 0.04), (3.0, 0.03), (2.0, 0.02), (1.0, 0.01))
# The joint limits [deg] of the last table
limits_deg = (50.0, 60.0, 70.0, 80.0)
# The optimizer (NSGA-II): designs per generation, generations, the grid's side, the seed;
# and those of the four-variable run
opt_pop = 12
opt_gen = 10
opt_grid_n = 10
opt_seed = 0
opt4_pop = 16
opt4_gen = 8
opt4_grid_n = 3
# The four-variable run on what the redundancy buys (statics, accuracy, constraint chapters)
opt_redundancy_objectives = ("statics_isotropic_min:max", "accuracy_worst:min",
                             "oci_min.best-combination:max")

# %% tags=["hide-input"]
import dataclasses

import numpy as np
import pandas as pd
from IPython.display import HTML
from IPython.display import Markdown
from IPython.display import display

from urr2rru import design as design_package
from urr2rru import workspace as W
from urr2rru.design import front
from urr2rru.design import sweep
from urr2rru.errata import render as errata_render
from urr2rru.figures import design as figures_design
from urr2rru.formatting import chapter_design
from urr2rru.formatting import cjk_joined
from urr2rru.formatting import design_banner
from urr2rru.geometry import PAPER_DESIGN
from urr2rru.paper import design as paper_design
from urr2rru.tables import frame_table
from urr2rru.transmission import local_transmission_index

deg = np.degrees
design = chapter_design(l, e1, e2, H, limit_deg)
IS_PAPER = design == PAPER_DESIGN
NAME = "the paper's design" if IS_PAPER else "the design under study"
GAMMA_NAMES = {"paper": "paper's Γ", "best-combination": "best lock combination"}
grid = design_package.PoseGrid(float(np.radians(step_deg)), step_l)
spec50 = sweep.AtlasSpec(n=atlas_n, grid=design_package.PoseGrid(float(np.radians(atlas_step_deg)),
                                                                 atlas_step_l),
                     joint_limit=design.joint_limit, good=good)
spec70 = sweep.AtlasSpec(n=raised_n,
                         grid=design_package.PoseGrid(float(np.radians(raised_step_deg)),
                                                      raised_step_l),
                     readings=("ends",), joint_limit=float(np.radians(raised_limit_deg)), good=good)
LIM = f"{deg(spec50.joint_limit):.0f}°"    # the design's joint limit
RAISED = f"{deg(spec70.joint_limit):.0f}°"  # the raised one
display(Markdown(design_banner(design)))

# %% [markdown]
# ## The design space and its normalization
#
# Scaling every length of a design by k maps the mechanism onto a similar one: the pose
# (β, γ, z0) goes to (β, γ, k·z0) and every joint angle is unchanged, so the reach, the
# singularity margin, the joint-angle limit of §6 and the transmission index Γ of §7 (a
# ratio of powers) do not change; pose-space volumes scale by k and tool-tip volumes by
# k³ (tested). A design's *shape* is therefore set by ratios, and the link length l, the
# one length every branch shares, is the natural unit (the performance-atlas method of
# Liu and Wang uses such ratios): the design space is (e1/l, e2/l), with H/l and the
# joint limit held at the paper's unless varied explicitly. Designs are built at the
# paper's l so that volumes read in the paper's units.

# %% tags=["hide-input"]
norm = design_package.normalization()
e1_axis, e2_axis = design_package.ratio_axes(spec50.n)
display(Markdown(
    f"{NAME.capitalize()} sits at e1/l = {design.e1 / design.l:.3f}, e2/l = "
    f"{design.e2 / design.l:.3f}, H/l = {design.H / design.l:.3f} (the atlases hold H/l at "
    f"the paper's {design_package.HELD['H_over_l']:.3f} and l at its {PAPER_DESIGN.l:g} mm). "
    "The atlas spans "
    f"e1/l and e2/l over "
    f"[{e1_axis[0]:.2f}, {e1_axis[-1]:.2f}] in {e1_axis.size} steps each, so that the lines "
    f"e1 = l and e2 = l are on the grid. Inside that box |e2 − e1| ≤ "
    f"{np.max(np.abs(e2_axis[None, :] - e1_axis[:, None])):.2f} l: every design can be "
    f"assembled (|e2 − e1| < 2l) and meets the bound |e2 − e1| ≤ 2l·sin θ_Timax = "
    f"{2 * np.sin(design.joint_limit):.2f} l under which a pose at β = γ = 0 can satisfy "
    "the joint-angle limit with cones at both ends (`urr2rru.workspace.lowest_z0_derived`)."))

# %% [markdown]
# ## The metrics of one design
#
# For a design and a reading of the joint-angle limit, on a pose grid that scales with the
# design (steps fixed in β and γ, steps in z0 a fixed fraction of l, on a lattice anchored
# at 0, so that a scaled design is sampled at exactly the scaled poses):
#
# - **workspace W**: the grid poses that meet the workspace chapter's conditions (reach,
#   the singularity margin, the joint-angle limit under the reading) and where no link
#   passes through the base or the platform (each elbow between the two plates; never
#   binding under the cone readings, whose angles stay below 90°). Its pose count,
#   pose-space volume and tool-tip volume (the workspace chapter's volume element). The
#   searched box (|β|, |γ| ≤ θ_Timax + one step, 0 < z0 ≤ 2l, found coarse to fine) never
#   touches the workspace (tested).
# - **GTW** under each reading of Γ (the paper's minimum over all indices, or the best
#   lock combination; `urr2rru.transmission`): the poses of W with Γ ≥ good (the parameters
#   cell; the paper's 0.7 by default), as a share of
#   W's pose-space volume and as a tool-tip volume.
# - **GTI**: the mean of Γ over W.
# - **self-motion**: whether a self-motion surface of the paper's input model (absolute
#   distal-link angles) passes through W; whether its rank drop at β = 0 (below) does; the
#   **worst forward conditioning of the actuated joints**, the smallest σ_min of the
#   normalised G of the actuated joints over W.
# - **interference**: the smallest distance between links of different branches over a
#   sample of W (links as cylinders of diameter 0.05 l interfere below it), and the
#   **footprint**: the area of the smallest disk about Z that holds the base joints, the
#   elbows and the platform joints over W.
#
# The readings of the joint-angle limit used are `ends` (cones at both ends of every
# branch, the workspace chapter's Fig. 9) and `ujoint` (the two angles of each U joint);
# under both |β|, |γ| ≤ θ_Timax. The design under study:

# %% tags=["hide-input"]
study = design_package.evaluate(design, grid, good=good)
display(Markdown(f"{NAME.capitalize()} on a {step_deg:g}°, {step_l:g} l grid, "
                 f"GTW where Γ ≥ {good:g}:"))
display(frame_table(figures_design.metrics_frame([(f"{NAME[4:]}, {r}", m)
                                                  for r, m in study.items()])
                    .rename_axis("design"), index=True))

# %% [markdown]
# ### Grid convergence
#
# The same design on the grids of the parameters cell (by default the atlases use the
# coarser two):

# %% tags=["hide-input"]
grids = [design_package.PoseGrid(float(np.radians(a)), s) for a, s in convergence_grids]
ladder = [(g, design_package.evaluate(design, g, good=good)) for g in grids]


def convergence(ladder):
    rows = []
    for g, by_reading in ladder:
        for r, m in by_reading.items():
            rows.append({"grid": f"{deg(g.angle_step):.0f}°, {g.length_step:g} l", "reading": r,
                         "poses": m.poses, "tool-tip workspace [dm³]": m.tool_tip_volume / 1e6,
                         "GTI (paper's Γ)": m.gti["paper"],
                         "GTI (best comb.)": m.gti["best-combination"],
                         "GTW share, best comb. [%]": 100 * m.gtw_share["best-combination"]})
    return pd.DataFrame(rows)


conv = convergence(ladder)
display(frame_table(conv, digits=4))
fine, mid = ladder[-1][1], ladder[-2][1]
atlas_grid = next((m for g, m in ladder if g == spec50.grid), None) or design_package.evaluate(
    design, spec50.grid, good=good)
def ratio(a, b):
    return f"{100 * (a / b - 1):+.1f} %" if a and b else "—"


def diff(a, b):
    return "—" if a is None or b is None else f"{a - b:+.4f}"


gti_gap = max(abs(atlas_grid[r].gti["paper"] - fine[r].gti["paper"]) for r in fine
              if atlas_grid[r].gti["paper"] is not None and fine[r].gti["paper"] is not None)
volume_gap = max(abs(atlas_grid[r].tool_tip_volume / fine[r].tool_tip_volume - 1) for r in fine
                 if fine[r].tool_tip_volume)
display(Markdown(
    f"From {deg(grids[-2].angle_step):.0f}°, {grids[-2].length_step:g} l to "
    f"{deg(grids[-1].angle_step):.0f}°, {grids[-1].length_step:g} l the tool-tip workspace "
    "changes by " + ", ".join(
        f"{ratio(fine[r].tool_tip_volume, mid[r].tool_tip_volume)} ({r})"
        for r in fine) + " and the GTI by " + ", ".join(
        f"{diff(fine[r].gti['paper'], mid[r].gti['paper'])} ({r})" for r in fine)
    + f"; the atlas grid ({deg(spec50.grid.angle_step):.0f}°, "
      f"{spec50.grid.length_step:g} l) gives the GTI to within {gti_gap:.3f} and the "
      f"workspace to within {100 * volume_gap:.0f} % of the finest grid: enough to rank "
      "designs; the designs singled out below are recomputed on the finer grids."))

# %% [markdown]
# ## The atlases at the design's joint limit
#
# The whole design space at the θ_Timax of the design under study (by default the
# paper's), both readings of the joint-angle limit; the sizes and grid are the parameters
# cell's (by default those of `urr2rru.design.sweep.BOOK_ATLAS`).

# %% tags=["hide-input"]
atlas50 = sweep.atlas(spec50)
display(Markdown(f"{spec50.n} × {spec50.n} designs on a "
                 f"{deg(spec50.grid.angle_step):.0f}°, {spec50.grid.length_step:g} l "
                 f"pose grid, θ_Timax = {LIM}, GTW where Γ ≥ {good:g} (the benchmark "
                 "`design_atlas_30x30` times the default atlas)."))

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The good-transmission share (left; the threshold in the panel's title) and the global transmission index (right) over the design space at the design's joint limit, cones at both ends of every branch; top row Γ as in the paper, bottom row the best lock combination. The dashed and dotted white lines are the two self-motion ridges of the paper's input model, the star is the design under study (by default the paper's), crosses mark designs that fail the feasibility test. Regenerate with `figure_atlas(…)` of `urr2rru.figures.design` (the call is this cell's source).", "name": "fig-design-atlas-ends"}, "image": {"alt": "Four heat maps over e1/l (horizontal) and e2/l (vertical). The GTW share is zero almost everywhere and small even along the diagonal e1 = e2; the GTI is highest along that diagonal and lower off it; the paper's design lies above the diagonal on the line e2 = l."}}
from urr2rru.figures import data as figure_data

fig = figures_design.figure_atlas(atlas50, "ends", design=design)
figure_data.save(fig, "fig-design-atlas-ends")

# %% tags=["hide-input"] mystnb={"figure": {"caption": "As the previous figure, with the U-joint reading of the joint-angle limit (the two angles of each U joint within the limit). Regenerate with `figure_atlas(…)` of `urr2rru.figures.design` (the call is this cell's source).", "name": "fig-design-atlas-ujoint"}, "image": {"alt": "Four heat maps over e1/l and e2/l for the U-joint reading: GTW shares are again near zero except at the smallest platforms and bases under the best lock combination, and the GTI is highest along the diagonal e1 = e2."}}
fig = figures_design.figure_atlas(atlas50, "ujoint", design=design)
figure_data.save(fig, "fig-design-atlas-ujoint")


# %% tags=["hide-input"]
def extremes(atlas, reading):
    recs = [m for m in atlas.records(reading) if front.feasible(m)]
    out = {}
    for r in design_package.GAMMA_READINGS:
        top_share = max(recs, key=lambda m: m.gtw_share[r])
        top_gti = max(recs, key=lambda m: m.gti[r])
        out[r] = (top_share, top_gti)
    return recs, out


def where(m):
    return f"e1/l = {m.design.e1 / m.design.l:.2f}, e2/l = {m.design.e2 / m.design.l:.2f}"


lines = []
for reading in design_package.WORKSPACE_READINGS:
    recs, ext = extremes(atlas50, reading)
    if not recs:
        lines.append(f"- `{reading}`: no feasible design in this atlas.")
        continue
    own = study[reading].gti["paper"]
    better = np.mean([m.gti["paper"] > own for m in recs]) if own is not None else np.nan
    lines.append(
        f"- `{reading}` ({len(recs)} feasible designs): the largest GTW share is "
        + "; ".join(f"{100 * ext[r][0].gtw_share[r]:.1f} % ({GAMMA_NAMES[r]}, at "
                    f"{where(ext[r][0])})" for r in design_package.GAMMA_READINGS)
        + f"; the largest GTI {ext['paper'][1].gti['paper']:.3f} (paper's Γ, at "
          f"{where(ext['paper'][1])}) against {NAME}'s "
          + ("—" if own is None else f"{own:.3f}") + f"; {100 * better:.0f} % of the feasible "
          f"designs have a higher GTI than {NAME}.")
display(Markdown("\n".join(lines)))

# %% [markdown]
# **Why there is almost no good transmission at the paper's joint limit** (the argument, for
# any design; the numbers below for the design under study). λ_i = sin δ_i,
# δ_i the angle
# between a link and the chord of branch i (§7); the two links make the angle 2δ_i. Under
# the cones at both ends the proximal link is within θ_Timax of +Z and the distal link
# within θ_Timax of the platform normal w, which is tilted by τ (cos τ = cos β cos γ)
# from Z: 2δ_i ≤ 2θ_Timax + τ, so λ_i ≤ sin(θ_Timax + τ/2). Γ ≥ 0.7 needs every δ_i ≥
# asin 0.7, i.e. all four branches bent close to the joint limit at once, a thin shell of
# the workspace, and the η of the locked combinations on top. The computation:

# %% tags=["hide-input"]
fine_ends = design_package.evaluate(design, grid, ("ends",), keep_poses=True, good=good)["ends"]
p = fine_ends.poses_data
if fine_ends.poses:
    lti = local_transmission_index(p["beta"], p["gamma"], p["z0"], design)
    lam_min = lti["lambda"].min(-1)
    tau = np.arccos(np.cos(p["beta"]) * np.cos(p["gamma"]))
    bound = np.sin(np.minimum(design.joint_limit + tau / 2, np.pi / 2))
    display(Markdown(
        f"Over the workspace of {NAME} (`ends`, {fine_ends.poses} poses) the smallest λ of a "
        f"pose is at most {lam_min.max():.3f}, below the bound sin(θ_Timax + τ/2) at every pose "
        f"(largest excess {np.max(lam_min - bound):+.2e}); Γ ≥ {good:g} needs λ ≥ {good:g}, "
        f"i.e. δ ≥ {deg(np.arcsin(good)):.1f}° in every branch, which "
        f"{100 * np.mean(lam_min >= good):.1f} % of the poses reach."))
else:
    display(Markdown(f"The workspace of {NAME} (`ends`) is empty on this grid."))

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The workspace (tool-tip volume over l³), the footprint (over l²), the worst forward conditioning of the actuated joints and whether the rank drop of the paper's G at β = 0 lies inside the workspace, at the design's joint limit with cones at both ends; the star is the design under study. Regenerate with `figure_workspace_atlas(…)` of `urr2rru.figures.design` (the call is this cell's source).", "name": "fig-design-workspace-ends"}, "image": {"alt": "Four maps over e1/l and e2/l: the workspace is largest for small and equal platform and base; the footprint grows with the base and the platform; the actuated joints' conditioning grows with both ratios; the paper's input model has its beta = 0 rank drop inside the workspace in the lower part of the map."}}
fig = figures_design.figure_workspace_atlas(atlas50, "ends", design=design)
figure_data.save(fig, "fig-design-workspace-ends")

# %% [markdown]
# ### The self-motions of the paper's input model
#
# The singularity chapter found that the paper's design, with its e2 = l, lets the
# platform turn about Y with the four printed inputs held, on the surface
# z0 = √(l² − e1²)·cos β. For a general design there are two such families
# (`urr2rru.design.self_motion`): e2 = l (e1 < l), that one, and e1 = l (e2 < l), a
# rotation about the platform's u axis on z0 = √(l² − e2²)·cos β, found here (tested: the
# four inputs do not change along it and G has rank 2). Besides these finite motions, the
# paper's G loses rank on the curve β = 0, z0 = z* for every design: there the rows of
# branches 1, 2 have no β entry and branch 3's proximal link is perpendicular to the
# velocity of A3 under β, so β is not sensed by the paper's four inputs to first order.

# %% tags=["hide-input"]
found = design_package.self_motion_in_workspace(design, W.VARIANTS)
families = design_package.self_motion_families(design)
on_ridge = [m for m in atlas50.records("ends") if design_package.self_motion_families(m.design)]
counts = {r: sum(m.self_motion for m in atlas50.records(r))
          for r in design_package.WORKSPACE_READINGS}
drops = {r: np.mean([m.rank_drop for m in atlas50.records(r) if m.poses]) for r in
         design_package.WORKSPACE_READINGS}
actuated = min(m.forward_sigma_min for r in design_package.WORKSPACE_READINGS
               for m in atlas50.records(r) if m.poses)
z_star = design_package.beta_zero_rank_drop_heights(design)
drop_in = [r for r in design_package.WORKSPACE_READINGS if study[r].rank_drop]
SURFACE = (
    f"- The self-motion surface of {NAME} lies in the workspace under the readings "
    f"{', '.join(f'`{v}`' for v in W.VARIANTS if found[v]) or 'none'} and outside it under "
    f"{', '.join(f'`{v}`' for v in W.VARIANTS if not found[v]) or 'none'}"
    + (": the cones at the platform joints keep the distal links of branches 3, 4 off the "
       "horizontal that the parallelogram needs.\n" if found["reach"] and not found["ends"]
       else ".\n")
    if families else f"- {NAME.capitalize()} has no self-motion family (e2 ≠ l and e1 ≠ l).\n")
display(Markdown(
    SURFACE
    + f"- Of the {len(on_ridge)} atlas designs on a ridge, "
    + ", ".join(f"{counts[r]} have a self-motion inside the `{r}` workspace" for r in counts)
    + ". Off the ridges there is none: any e2 ≠ l and e1 ≠ l designs the self-motion away.\n"
    "- The rank drop at β = 0 lies inside the workspace of "
    + ", ".join(f"{100 * drops[r]:.0f} % of the designs (`{r}`)" for r in drops)
    + f"; for {NAME} (z* = {', '.join(f'{z:.1f}' for z in z_star) or 'none'} mm) it lies "
      + (f"inside the workspace (`{'`, `'.join(drop_in)}`)" if drop_in else "outside it")
      + ": it belongs to the paper's choice of inputs, not to the dimensions. The actuated joints "
      f"keep full rank: their smallest sampled σ_min over the workspace of any design is "
      f"{actuated:.3f} (at the tiniest platforms and bases, which the feasibility floor below "
      "excludes)."))

# %% [markdown]
# ## The joint limit, varied explicitly
#
# At the paper's joint limit the dimensions cannot buy good transmission. The same atlas
# with a larger joint limit (cones at both ends; by default
# `urr2rru.design.sweep.BOOK_LIMIT_ATLAS`, a coarser pose grid since the workspaces are
# larger):

# %% tags=["hide-input"]
atlas70 = sweep.atlas(spec70)
display(Markdown(
    f"θ_Timax = {deg(spec70.joint_limit):.0f}°: {spec70.n} × {spec70.n} designs on a "
    f"{deg(spec70.grid.angle_step):.0f}°, {spec70.grid.length_step:g} l pose grid."))

# %% tags=["hide-input"] mystnb={"figure": {"caption": "GTW share and GTI over the design space with the joint limit raised (the parameters cell; by default `BOOK_LIMIT_ATLAS`), cones at both ends; rows as in the first atlas; the star is the design under study. Regenerate with `figure_atlas(…)` of `urr2rru.figures.design` (the call is this cell's source).", "name": "fig-design-atlas-70"}, "image": {"alt": "Four heat maps over e1/l and e2/l at the larger joint limit: a band of good-transmission share along the diagonal e1 = e2, wider for the best lock combination, and the GTI highest along the same diagonal; the paper's design lies off the band."}}
fig = figures_design.figure_atlas(atlas70, "ends", design=design)
figure_data.save(fig, "fig-design-atlas-70")

# %% [markdown]
# ## Optimization: fronts, best designs, and the paper's design against them
#
# The fronts: GTW share against the tool-tip workspace at the paper's link length (the
# atlases'); and
# GTW tool-tip volume against the footprint. When the size is free, scaling a design moves
# it along V ∝ F^(3/2) (volumes × k³, areas × k²), so a single shape, the one with the
# largest V_GTW / F^(3/2), is best at every footprint.

# %% tags=["hide-input"]
display(Markdown(
    f"A design counts (`urr2rru.design.front.feasible`) when its workspace holds at least "
    f"{front.MIN_POSES} grid poses, no two links come closer than "
    f"{design_package.LINK_DIAMETER:g} l, the "
    f"actuated joints' worst σ_min is at least {front.FORWARD_FLOOR:g} and the paper's inputs "
    "have no self-motion inside the workspace."))

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Pareto fronts at the design's joint limit, cones at both ends, Γ with the best lock combination (under the paper's Γ nearly every share is zero at the paper's limit): GTW share against the tool-tip workspace at fixed link length (left) and GTW tool-tip volume against the footprint (right), with the design under study (by default the paper's). Regenerate with `figure_fronts(…)` of `urr2rru.figures.design` (the call is this cell's source).", "name": "fig-design-fronts-50"}, "image": {"alt": "Two scatter plots of the feasible designs with their Pareto fronts; the GTW shares stay small and the paper's design lies at zero share and small workspace, far below the front."}}
fig = figures_design.figure_fronts(atlas50, "ends", "best-combination",
                                   marks=[(study["ends"], NAME[4:], "#f4d03f")])
figure_data.save(fig, "fig-design-fronts-50")

# %% tags=["hide-input"]
study50 = design_package.evaluate(design, spec50.grid, ("ends",), good=good)["ends"]
study70_design = dataclasses.replace(design, joint_limit=spec70.joint_limit)
study70 = design_package.evaluate(study70_design, spec70.grid, ("ends",), good=good)["ends"]
r50, r70 = atlas50.records("ends"), atlas70.records("ends")


def within(ref):
    return lambda m: m.footprint <= ref.footprint and m.tool_tip_volume >= ref.tool_tip_volume


OWN = "the paper's" if IS_PAPER else "the studied design's"
KEY = {"gti": f"{LIM}: max GTI (paper's Γ), footprint ≤ and workspace ≥ {OWN}",
       "gti-best": f"{LIM}: max GTI (best comb.), footprint ≤ and workspace ≥ {OWN}",
       "gtw": f"{RAISED}: max GTW tool-tip (paper's Γ), footprint ≤ {OWN}",
       "gtw-best": f"{RAISED}: max GTW tool-tip (best comb.), footprint ≤ {OWN}",
       "free": f"{RAISED}, size free: max GTW tool-tip / footprint^(3/2) (paper's Γ)"}
choices = {
    KEY["gti"]: front.best(r50, lambda m: m.gti["paper"], within(study50)),
    KEY["gti-best"]: front.best(r50, lambda m: m.gti["best-combination"], within(study50)),
    KEY["gtw"]: front.best(r70, lambda m: m.gtw_tool_tip_volume["paper"],
                       lambda m: m.footprint <= study70.footprint),
    KEY["gtw-best"]: front.best(r70, lambda m: m.gtw_tool_tip_volume["best-combination"],
                            lambda m: m.footprint <= study70.footprint),
    KEY["free"]: front.best(r70, lambda m: m.scale_free()["gtw_per_footprint"]["paper"]),
}
rows = [(f"{NAME[4:]}, {LIM}", study50)] + [(KEY[k], choices[KEY[k]]) for k in ("gti",
                                                                                "gti-best")]
rows += [(f"{NAME[4:]}, {RAISED}", study70)] + [(KEY[k], choices[KEY[k]])
                                                for k in ("gtw", "gtw-best", "free")]
none = [label for label, m in rows if m is None]
display(frame_table(figures_design.metrics_frame([(k, m) for k, m in rows if m is not None])
                    .rename_axis("design"), index=True))
if none:
    display(Markdown("No feasible design of the atlas meets: " + "; ".join(none) + "."))

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Pareto fronts with the joint limit raised (the parameters cell; by default `BOOK_LIMIT_ATLAS`), cones at both ends, Γ as in the paper, with the design under study (by default the paper's) at that limit and the best design at its footprint. Regenerate with `figure_fronts(…)` of `urr2rru.figures.design` (the call is this cell's source).", "name": "fig-design-fronts-70"}, "image": {"alt": "Two scatter plots with Pareto fronts at the larger joint limit: the front reaches sizeable GTW shares at small workspaces; the paper's design lies near zero share, and the best design at the paper's footprint lies on the front with many times the paper's GTW volume."}}
best70 = choices[KEY["gtw"]] or study70  # none fits: the design itself
fig = figures_design.figure_fronts(atlas70, "ends", "paper",
                                   marks=[(study70, NAME[4:], "#f4d03f"),
                                          (best70, f"best at {OWN} footprint", "#2a9d8f")])
figure_data.save(fig, "fig-design-fronts-70")

# %% [markdown]
# ### The recommended design
#
# At the design's own joint limit the recommendation is the design of the first atlas with
# the highest GTI
# (Γ as the paper defines it) among the feasible ones that fit in the footprint of the
# design under study and keep at least its workspace; recomputed on the finer grids with
# both readings:

# %% tags=["hide-input"]
recommended = (choices[KEY["gti"]] or study50).design  # none fits: the design itself
rec = design_package.evaluate(recommended, grid, keep_poses=True, good=good)
rec_fine = design_package.evaluate(recommended, grids[-1], good=good)
display(frame_table(figures_design.metrics_frame(
    [(f"{NAME[4:]}, {r}", m) for r, m in study.items()]
    + [(f"recommended, {r}", m) for r, m in rec.items()]
    + [(f"recommended, {r}, 1°/0.01 l", m) for r, m in rec_fine.items()]).rename_axis("design"),
    index=True))
e, r_ = rec["ends"], study["ends"]


def times(a, b, fmt=".1f", scale=1.0):
    return "—" if not a or not b else format(scale * a / b, fmt)


def num(v, fmt=".3f"):
    return "—" if v is None else format(v, fmt)


display(Markdown(
    f"The recommended design, e1/l = {recommended.e1 / recommended.l:.2f} and e2/l = "
    f"{recommended.e2 / recommended.l:.2f} (e1 = {recommended.e1:.0f}, e2 = {recommended.e2:.0f} "
    f"mm at l = {recommended.l:.0f} mm), has {times(e.tool_tip_volume, r_.tool_tip_volume)} "
    f"times the tool-tip workspace of {NAME} in {times(e.footprint, r_.footprint, '.0f', 100)} % "
    f"of its footprint, a GTI of {num(e.gti['paper'])} against {num(r_.gti['paper'])} (paper's "
    f"Γ) and {num(e.gti['best-combination'])} against {num(r_.gti['best-combination'])} (best "
    f"combination), {'a' if e.self_motion else 'no'} self-motion of the paper's inputs and a "
    f"worst actuated σ_min of {num(e.forward_sigma_min, '.2f')} against "
    f"{num(r_.forward_sigma_min, '.2f')}. Its GTW (Γ ≥ {good:g}) is "
    + ("—" if e.gtw_share['best-combination'] is None else
       f"{100 * e.gtw_share['best-combination']:.1f} %")
    + f" with the best combination at {LIM}; good transmission needs a larger joint range "
    "(below)."))

# %% tags=["hide-input"]
limits = np.radians(np.asarray(limits_deg, float))
sweep_rows = []
for name, d in ((NAME[4:], design), ("recommended", recommended)):
    for lim in limits:
        m = design_package.evaluate(dataclasses.replace(d, joint_limit=float(lim)), spec70.grid,
                       ("ends",), good=good)["ends"]
        sweep_rows.append({"design": name, "θ_Timax [°]": int(round(deg(lim))),
                           "tool-tip workspace [dm³]": m.tool_tip_volume / 1e6,
                           "GTW share, paper's Γ [%]": (None if m.gtw_share["paper"] is None
                                                        else 100 * m.gtw_share["paper"]),
                           "GTW share, best comb. [%]": (
                               None if m.gtw_share["best-combination"] is None
                               else 100 * m.gtw_share["best-combination"]),
                           "GTI (paper's Γ)": m.gti["paper"]})
limit_table = pd.DataFrame(sweep_rows)
display(frame_table(limit_table, digits=3, missing_note="empty workspace."))
best_v, paper_v = best70.gtw_tool_tip_volume["paper"], study70.gtw_tool_tip_volume["paper"]
left = (f"{100 * (1 - paper_v / best_v):.0f} %" if best_v > paper_v else
        "none (no feasible design in that footprint has more)" if paper_v > 0 else
        "none (no design has any)")
size_free = choices[KEY["free"]]
display(Markdown(
    f"At {RAISED} the best design at {OWN} footprint ({where(best70)}) has a GTW "
    f"tool-tip volume of {best70.gtw_tool_tip_volume['paper'] / 1e6:.4f} dm³ under the paper's "
    f"Γ ({best70.gtw_tool_tip_volume['best-combination'] / 1e6:.4f} dm³ with the best "
    f"combination), against {NAME}'s "
    f"{study70.gtw_tool_tip_volume['paper'] / 1e6:.4f} dm³ "
    f"({study70.gtw_tool_tip_volume['best-combination'] / 1e6:.4f}): the dimensions of {NAME} "
    f"leave {left} of the attainable good-transmission workspace (paper's Γ) on the "
    "table once the joints allow it. "
    + (f"The size-free optimum, {where(size_free)}, is the shape to scale to any footprint."
       if size_free is not None else "No feasible design has a good-transmission workspace.")))

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The design under study (left; by default the paper's) and the recommended design (right), drawn to the same scale at β = γ = 0 in the middle of each one's z0 range there, elbows out. Regenerate with `figure_mechanisms` of `urr2rru.figures.design`.", "name": "fig-design-mechanisms"}, "image": {"alt": "Two 3-D drawings of the mechanism side by side at the same scale: the recommended one has a base of nearly the platform's size, so its branches hang nearly vertically, while the paper's base is much wider than its platform."}}
def home_pose(design):
    data = design_package.evaluate(design, grid, ("ends",), keep_poses=True)["ends"].poses_data
    at = (np.abs(data["beta"]) < 1e-12) & (np.abs(data["gamma"]) < 1e-12)
    z = np.sort(data["z0"][at] if at.any() else data["z0"])
    return 0.0, 0.0, float(z[z.size // 2])


fig = figures_design.figure_mechanisms([design, recommended],
                                       [home_pose(design), home_pose(recommended)],
                                       [NAME[4:], "recommended"])
figure_data.save(fig, "fig-design-mechanisms")

# %% [markdown]
# ## Dimensional synthesis by a real optimizer
#
# A grid does not scale past two variables. `urr2rru optimize` runs NSGA-II (pymoo,
# {cite:p}`blank2020pymoo`) over the
# design's variables (e1/l, e2/l, H/l and the joint-angle limit, l the unit) on any indices of
# the list (`urr2rru indices`) as objectives, under the feasibility rule of the fronts above,
# and draws the front of a grid over the same variables beside it; both hypervolumes are taken
# in one normalised objective space. First on the atlas's two objectives over (e1/l, e2/l), at
# the atlas's pose grid:

# %% tags=["hide-input"]
from urr2rru.design import optimize

two = optimize.optimize(("e1", "e2"), optimize.DEFAULT_OBJECTIVES, pop=opt_pop, gen=opt_gen,
                        seed=opt_seed,
                 grid=spec50.grid, grid_n=opt_grid_n)
display(Markdown(
    f"NSGA-II ({opt_pop} designs a generation, {opt_gen} generations, seed {opt_seed}) made "
    f"{two.evaluations} evaluations and reached a hypervolume of {two.hypervolume:.3f}; the "
    f"{opt_grid_n} × {opt_grid_n} grid, {two.grid_evaluations} evaluations, "
    f"{two.grid_hypervolume:.3f}"
    + ("" if good == design_package.GOOD_TRANSMISSION else
       f" (the optimizer's GTW is Γ ≥ {design_package.GOOD_TRANSMISSION:g}, the paper's, "
       f"not {good:g})")
    + ". Its front:"))
display(frame_table(figures_design.metrics_frame(
    [(f"NSGA-II {k + 1}", m) for k, m in enumerate(two.front)]).rename_axis("design"),
    index=True))

# %% tags=["hide-input"] mystnb={"figure": {"caption": "NSGA-II against the grid on the atlas's two objectives (GTW share under the paper's Γ and the workspace's tool-tip volume, both maximized) over (e1/l, e2/l): the two fronts (left) and the hypervolume of NSGA-II's front after each generation against the evaluations, with the grid's (right). Regenerate with `figure_optimization` of `urr2rru.figures.design`.", "name": "fig-design-optimizer"}, "image": {"alt": "Left: two nearly coinciding fronts, a steep drop of tool-tip volume as the GTW share rises from 0 to under 2 per cent. Right: the hypervolume of the NSGA-II front rising with the evaluations towards the grid's level."}}
fig = figures_design.figure_optimization(two, scales=(100, 1e-6), labels=[
    "GTW share [%] (paper's Γ)", "tool-tip workspace [dm³]"])
figure_data.save(fig, "fig-design-optimizer")

# %% [markdown]
# Then over all four variables, the joint-angle limit and the tool length free too, on the
# global transmission index under the best lock combination against the footprint (an index
# to minimize): the optimizer never names an index by hand, so every index on the list is an
# objective at once.

# %% tags=["hide-input"]
four = optimize.optimize(tuple(optimize.VARIABLES), ("gti.best-combination:max", "footprint:min"),
                  pop=opt4_pop, gen=opt4_gen, seed=opt_seed, grid=spec50.grid,
                  grid_n=opt4_grid_n)
display(Markdown(
    f"{four.evaluations} evaluations, hypervolume {four.hypervolume:.3f}; the {opt4_grid_n}⁴ grid "
    f"({four.grid_evaluations} evaluations) {four.grid_hypervolume:.3f}. The front's "
    f"{len(four.front)} designs (joint limits "
    + ", ".join(f"{deg(m.design.joint_limit):.0f}°" for m in four.front) + "):"))
display(frame_table(figures_design.metrics_frame(
    [(f"NSGA-II {k + 1}", m) for k, m in enumerate(four.front)]).rename_axis("design"),
    index=True))

# %% [markdown]
# And on the indices of what the fourth actuator buys, from the chapters past the paper: the
# worst isotropic force capability per unit torque limit (statics), the worst tool-tip error
# from actuator errors (stiffness and accuracy) and the smallest output constraint index of
# the best three-actuator subset (constraint), three objectives at once, over the same four
# variables:

# %% tags=["hide-input"]
redundancy = optimize.optimize(tuple(optimize.VARIABLES), opt_redundancy_objectives,
                               pop=opt4_pop, gen=opt4_gen, seed=opt_seed, grid=spec50.grid,
                               grid_n=opt4_grid_n)
display(Markdown(
    f"{redundancy.evaluations} evaluations, hypervolume {redundancy.hypervolume:.3f}; the "
    f"{opt4_grid_n}⁴ grid ({redundancy.grid_evaluations} evaluations) "
    f"{redundancy.grid_hypervolume:.3f}. The front's {len(redundancy.front)} designs:"))
display(frame_table(figures_design.metrics_frame(
    [(f"NSGA-II {k + 1}", m) for k, m in enumerate(redundancy.front)],
    extra=[o.name for o in redundancy.objectives]).rename_axis("design"), index=True))

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The design under study (left; by default the paper's) beside the best front member of each four-variable run on its first objective: the largest GTI under the best lock combination (middle) and the largest worst-case isotropic force capability (right), drawn to the same scale at β = γ = 0 in the middle of each one's z0 range there, elbows out. Regenerate with `figure_mechanisms` of `urr2rru.figures.design`.", "name": "fig-design-optimized-mechanisms"}, "image": {"alt": "Three 3-D drawings of the mechanism side by side at the same scale: the paper's design and two designs found by NSGA-II, with other base and platform sizes and joint limits."}}
def best_on_first(result):
    """The front member best on the run's first objective (the front's objectives are
    stored as minimized), or None where the run found no feasible design."""
    if not result.front:
        return None
    return result.front[int(np.argmin(np.asarray(result.front_objectives)[:, 0]))].design


chosen = [(d, label) for d, label in ((best_on_first(four), "best GTI (best comb.)"),
                                      (best_on_first(redundancy), "best force capability"))
          if d is not None]
fig = figures_design.figure_mechanisms(
    [design] + [d for d, _ in chosen], [home_pose(d) for d in [design] + [d for d, _ in chosen]],
    [NAME[4:]] + [label for _, label in chosen],
    title="The design under study and the best of two NSGA-II runs, same scale")
figure_data.save(fig, "fig-design-optimized-mechanisms")

# %% [markdown]
# A larger study is one command, here on a Dask cluster (or `--workers N` for local
# processes); `--checkpoint` saves each generation, and a rerun with the same file resumes:
#
# ```bash
# urr2rru optimize --vary e1,e2,H,limit_deg --objectives gti.paper:max,tool_tip_volume:max \
#     --pop 48 --gen 60 --grid-n 6 --scheduler tcp://scheduler:8786 --checkpoint run.pkl --json
# ```
#
# The same seed gives the same front byte for byte on any executor (tested with processes and
# a Dask cluster), and every front member's objectives are what `urr2rru design` reports for
# it with the same pose-grid options (tested).

# %% [markdown]
# ## Running the sweep elsewhere
#
# Each design is independent. In process, `urr2rru.design.sweep.atlas(spec)` hands chunks of
# designs to worker threads (two on a 2-core machine, `threads=` to change it; one inside a
# Jupyter kernel, as in this book's build), each design's kernels in its worker's thread;
# the result does not depend on the thread count (tested). `atlas(spec, executor)` submits
# the chunks to any `concurrent.futures.Executor` instead and returns the results in the
# order of the designs (tested against the in-process run with a process pool and with Dask
# clusters). To run a larger design space on a Dask cluster:
#
# ```python
# from distributed import Client
# from urr2rru.design import PoseGrid
# from urr2rru.design.sweep import AtlasSpec, atlas
#
# client = Client("tcp://scheduler:8786")          # or Client(LocalCluster(...))
# spec = AtlasSpec(n=100, grid=PoseGrid(angle_step=0.0175, length_step=0.01))
# result = atlas(spec, client.get_executor(), chunk=8)
# ```
#
# The workers need the package installed; the results travel back as plain dataclasses.
# `urr2rru atlas --workers 2` does the same with local processes.

# %% [markdown]
# ## Errata and claims
#
# The paper's closing claims about its design and transmission, judged at the paper's
# design and the paper's threshold 0.7, whatever the parameters cell holds (registry:
# `urr2rru.errata.design`; test in `tests/test_design.py`):

# %% tags=["remove-input"]
display(Markdown(errata_render.markdown(ids=["design-no-good-transmission"])))

# %% tags=["hide-input"]
display(HTML(errata_render.claims_html(chapter="notebooks/design")))
quotes = paper_design.CLOSING_CLAIMS_PRINTED
display(Markdown("As printed: " + " · ".join(f"“{cjk_joined(v)}” ({k})"
                                            for k, v in quotes.items())))
