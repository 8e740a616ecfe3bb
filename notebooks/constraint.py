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
# # Constrainability under redundancy: κ, OCI, Θ and the good transmission-and-constraint workspace
#
# The paper rates how well the actuators drive the platform (λ, η, Γ, §7) but never asks how
# well the platform is held in the three directions it must not move. For lower-mobility
# parallel mechanisms the standard answer is the output constraint index of
# {cite:t}`liu2014constraint`. This chapter shows why that index is
# undefined for four actuators, defines a three-actuator version in the spirit of the
# paper's own lock combinations, computes it over Fig. 10's maps and the paper's workspace,
# and counts it in the design space. Everything is computed by `urr2rru.constraint` when the
# notebook runs; this is beyond the paper, so there is nothing printed to compare.
#
# The parameters cell below holds the design and the chapter's grids, sized for the book's
# build (a small atlas of 8 × 8 designs). The larger study, the design chapter's 30 × 30
# atlas at the raised joint limit with every index of the list, the constraint indices
# included (`oci_min`, `gtcw_share`), is one command:
# `urr2rru atlas --n 30 --limit-deg 70 --json`.

# %% tags=["parameters"]
l = 400.0                  # the design [mm]: link length (the paper's)
e1 = 250.0                 # platform half-diagonal [mm]
e2 = 400.0                 # base half-diagonal [mm]
H = 50.0                   # tool length [mm]
limit_deg = 50.0           # joint-angle limit θ_Timax [deg]
pose_deg = (10.0, -15.0, 560.0)   # β, γ [deg], z0 [mm]: the pose of the tables
heights = None             # z0 [mm] of the maps; None: the three below
above_box_mm = 36.0        # the middle height: this far above eq 37's lowest z0 [mm]
top_z0 = 650.0             # the top height [mm]
n_map = 201                # β–γ samples a side of the maps (Fig. 10's)
n_random = 168             # random poses of the four-locked rank check
seed = 24
workspace_step = (3.0, 0.03)      # the lattice of W: angle step [deg], z0 step [l]
atlas_n = 8                # designs a side of the small atlas
atlas_step = (4.0, 0.04)   # its pose lattice: angle step [deg], z0 step [l]
atlas_limit_deg = 70.0     # its joint-angle limit [deg] (the design chapter's raised one)

# %% tags=["hide-input"]
from dataclasses import replace

import numpy as np
import pandas as pd
from IPython.display import Markdown
from IPython.display import display

from urr2rru import constraint
from urr2rru import transmission as tr
from urr2rru.design import GOOD_TRANSMISSION
from urr2rru.design import PoseGrid
from urr2rru.design import evaluate
from urr2rru.design import ratios
from urr2rru.design import sweep
from urr2rru.figures import constraint as figures_constraint
from urr2rru.geometry import Design
from urr2rru.paper import transmission as paper_transmission
from urr2rru.screws import SCREW_DIMENSION
from urr2rru.tables import frame_table
from urr2rru.workspace import eq37_box

design = Design(l=l, e1=e1, e2=e2, H=H, joint_limit=float(np.radians(limit_deg)))
beta, gamma, z0 = np.radians(pose_deg[0]), np.radians(pose_deg[1]), pose_deg[2]
if heights is None:  # the paper's height of Fig. 10, one just inside eq 37's box, one high
    heights = [paper_transmission.LTI_Z0_PRINTED,
               round(eq37_box(design)["z0"][0] + above_box_mm), top_z0]
good = GOOD_TRANSMISSION
rng = np.random.default_rng(seed)

# %% [markdown]
# ## Why Liu et al.'s index is undefined here
#
# Their recipe: lock every actuator, release one constraint wrench C_j, and take the twist
# R_j reciprocal to all the other wrenches; κ_j compares the power of C_j on R_j with its
# largest possible value. The mechanism's constraint wrenches are three (§2:
# `mechanism_constraint_wrenches`): C1 the couple along (sin β, 0, cos β), C2 the force along
# x1 through O, C3 the force along Y through A3. With all four actuators held, the wrenches
# other than C_j are T1..T4 and two constraints: six wrenches. A twist reciprocal to six
# independent wrenches is zero, so R_j exists only where the six have rank 5. At random
# poses:

# %% tags=["hide-input"]
cand = (rng.uniform(-0.6, 0.6, 20 * n_random), rng.uniform(-0.6, 0.6, 20 * n_random),
        rng.uniform(0.9, 1.8, 20 * n_random) * design.l)
lam = tr.transmission_indices(*cand, design, readings=(), on_unreachable="nan")["lambda"]
ok = np.isfinite(lam).all(-1)
rb, rg, rz = (c[ok][:n_random] for c in cand)
ranks, _ = constraint.four_locked_ranks(rb, rg, rz, design)
on_plane = {"γ = 0": constraint.four_locked_ranks(rb, 0.0, rz, design)[0],
            "β = 0": constraint.four_locked_ranks(0.0, rg, rz, design)[0]}
frame_table(pd.DataFrame([
    {"poses": f"{rb.size} random", **{f"rank, C{j + 1} released": ", ".join(
        f"{r}: {int(np.sum(ranks[:, j] == r))}" for r in np.unique(ranks[:, j])) for j in range(3)}},
    *({"poses": f"the same with {name}", **{f"rank, C{j + 1} released": ", ".join(
        f"{r}: {int(np.sum(v[:, j] == r))}" for r in np.unique(v[:, j])) for j in range(3)}}
      for name, v in on_plane.items())]))

# %% tags=["remove-input"]
kap_g0 = constraint.four_locked_kappa(beta, 0.0, z0, design)
kap_b0 = constraint.four_locked_kappa(0.0, gamma, z0, design)
display(Markdown(
    f"Rank 6 wherever β ≠ 0 and γ ≠ 0 ({int(np.sum(ranks == SCREW_DIMENSION))} of {ranks.size} systems): "
    "the fourth actuator already locks the motion that releasing C_j would allow, so there "
    "is nothing to measure and the index is undefined. The rank drops to 5 only on the "
    "symmetry planes: on γ = 0 when C1 or C3 is released, on β = 0 when C2 is (the same "
    "random poses with γ or β set to 0, the second and third rows). There Liu et al.'s κ exists; "
    f"at β = {pose_deg[0]:g}°, γ = 0, z0 = {z0:g} mm it is κ1 = {kap_g0[0]:.4f}, "
    f"κ3 = {kap_g0[2]:.4f}, and at β = 0, γ = {pose_deg[1]:g}° it is κ2 = {kap_b0[1]:.4f}: "
    "values on a set of measure zero, which no workspace index can be built on."))

# %% [markdown]
# ## Three actuators at a time
#
# The paper's own Table 3 locks two branches and drives with the others; the constraint
# counterpart holds three. For each subset S ∈ {123, 124, 134, 234}, W_S = {T_i : i ∈ S} ∪
# {C1, C2, C3} is six wrenches of rank 6 at regular poses. Releasing one of them leaves a
# 5-system with a unique reciprocal twist:
#
# - releasing C_j gives the **restricted twist** R_{j,S}; releasing T_k gives the output
#   twist of Table 3 with S \ {k} locked, so η_{k,S} is the transmission chapter's η (held to
#   it to 1e-10 by the tests);
# - **κ_{j,S}**, in the pressure-angle form in which η is normalised: for the couple C1,
#   κ = |m·ω| / (|m| |ω|); for a force f, κ = |f·v_P| / (|f| |v_P|), v_P the velocity under
#   R_{j,S} of a point P on the force's line. The numerator is the same for every P of the
#   line (and for the line moved by a multiple of the couple C1, to which R_{j,S} is
#   reciprocal); the denominator is not, so κ is taken at the joint centres whose constraint
#   forces C_j stands for, **the minimum over them**: C2 is the resultant of the forces along
#   x1 of branches 1 and 2, which pass through their U-joint centres B1 and B2; C3 stands for
#   the forces along Y of branches 3 and 4, through A3 and A4;
# - **OCI_S** = min_j κ_{j,S}; **Θ_S** = $\min(\min_{i\in S}\lambda_i, \min_{k\in S}\eta_{k,S},
#   \mathrm{OCI}_S)$;
# - two readings, as for Γ: the paper's, Θ = min_S Θ_S and OCI = min_S OCI_S (all that can go
#   wrong), and the best combination, Θ = max_S Θ_S with OCI the OCI_S of that subset (ties
#   in Θ_S go to the larger OCI_S). Every (locked pair, driving branch) of Table 3 is one
#   (S, k), so the paper-reading Θ is min(Γ, OCI) and never above Γ. The best-combination Θ
#   can exceed the best-combination Γ: Γ still takes every λ, Θ_S only those of S.
#
# At the pose of the parameters cell:

# %% tags=["hide-input"]
res = constraint.constraint_indices(beta, gamma, z0, design)
gam = tr.transmission_indices(beta, gamma, z0, design)["Gamma"]
best_index = int(constraint.best_subset(res["theta_subset"], res["oci_subset"]))
frame_table(pd.DataFrame([
    {"subset S": name, "κ C1": res["kappa"][s, 0], "κ C2": res["kappa"][s, 1],
     "κ C3": res["kappa"][s, 2], "OCI_S": res["oci_subset"][s],
     "min λ (S)": res["lambda"][[i - 1 for i in constraint.SUBSETS[s]]].min(),
     "min η (S)": res["eta"][s].min(), "Θ_S": res["theta_subset"][s],
     "conditioning": res["conditioning"][s]}
    for s, name in enumerate(constraint.SUBSET_NAMES)]), digits=4)

# %% tags=["remove-input"]
display(Markdown(
    f"At β = {pose_deg[0]:g}°, γ = {pose_deg[1]:g}°, z0 = {z0:g} mm, paper's reading: OCI = **{res['OCI']['paper']:.4f}**, Θ = **{res['Theta']['paper']:.4f}** "
    f"(Γ = {gam['paper']:.4f}). Best combination: subset {constraint.SUBSET_NAMES[best_index]}, "
    f"OCI = **{res['OCI']['best-combination']:.4f}**, Θ = **{res['Theta']['best-combination']:.4f}** "
    f"(Γ = {gam['best-combination']:.4f}). κ of C2 is 1 in every subset that holds branches "
    "1 and 2 and κ of C3 in every subset that holds 3 and 4: those branches lie in planes "
    "normal to the released force, so the motion it frees moves their joint centres along "
    "it. The same numbers come from `urr2rru lti β γ z0 --json` (`subsets`, `oci`, `theta`)."))

# %% [markdown]
# ## Beside Fig. 10: OCI and Θ over β and γ
#
# Γ as in Fig. 10 (the transmission chapter's), the OCI and Θ of the paper's reading, and Θ
# of the best combination, at the same heights, on the same grid and the same colour
# scale:

# %% tags=["hide-input"]
panels = []
for z in heights:
    b_, g_, G = tr.lti_atlas(z, design, n=n_map)
    _, _, M = constraint.constraint_map(z, design, n=n_map)
    panels += [{"row": "Γ (paper), Fig. 10", "z0": z, "beta": b_, "gamma": g_, "values": G},
               {"row": "OCI = min κ (paper)", "z0": z, "beta": b_, "gamma": g_, "values": M["OCI"]["paper"]},
               {"row": "Θ (paper)", "z0": z, "beta": b_, "gamma": g_, "values": M["Theta"]["paper"]},
               {"row": "Θ (best comb.)", "z0": z, "beta": b_, "gamma": g_,
                "values": M["Theta"]["best-combination"]}]

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Fig. 10's Γ (top row, the paper's reading) beside the output constraint index and the total index Θ of the three-actuator subsets, over β and γ at the heights of the transmission chapter's Fig. 10 (columns), on Fig. 10's colour scale. Grey: poses a branch cannot reach; white: the contour 0.7. Regenerate with `figure_maps(panels)` of `urr2rru.figures.constraint`, the maps from `lti_atlas` and `constraint_map` (this chapter's cells).", "name": "fig-constraint-maps"}, "image": {"alt": "Twelve colour maps of an index over beta and gamma from -50 to 50 degrees, four rows (Gamma as in Fig. 10, OCI, Theta under the paper's reading, Theta under the best combination) and three columns (z0 = 300 mm and two greater heights). The OCI rows are bright almost everywhere; the Theta rows follow the Gamma row closely under the paper's reading and exceed it in places under the best combination."}}
from urr2rru.figures import data as figure_data

fig = figures_constraint.figure_maps(panels, good, "Fig. 10 beside OCI and Θ (three-actuator subsets)")
figure_data.save(fig, "fig-constraint-maps")

# %% tags=["hide-input"]
rows = []
for p in panels:
    v = p["values"][np.isfinite(p["values"])]
    rows.append({"z0 [mm]": p["z0"], "map": p["row"], "smallest": float(v.min()),
                 "largest": float(v.max()), f"share ≥ {good} (of reachable)": float(np.mean(v >= good))})
frame_table(pd.DataFrame(rows), digits=3)

# %% tags=["remove-input"]
low_oci = min((r for r in rows if r["map"] == "OCI = min κ (paper)"), key=lambda r: r["smallest"])
good_heights = [p["z0"] for p in panels[0::4] if np.nanmax(p["values"]) >= good]
same = [p["z0"] for p, q in zip(panels[0::4], panels[2::4]) if p["z0"] in good_heights
        and np.array_equal(np.isfinite(p["values"]), np.isfinite(q["values"]))
        and np.array_equal(p["values"][np.isfinite(p["values"])] >= good,
                           q["values"][np.isfinite(q["values"])] >= good)]
display(Markdown(
    "Γ reaches 0.7 at "
    + (", ".join(f"{z:g} mm" for z in good_heights) if good_heights else "none of these heights")
    + "; the OCI is at least 0.7 wherever it does at "
    + (", ".join(f"{z:g} mm" for z in same) if same else "none of them")
    + ", where the paper-reading region Θ ≥ 0.7 is Fig. 10's region Γ ≥ 0.7. The OCI is "
    f"lowest at z0 = {low_oci['z0 [mm]']:g} mm ({low_oci['smallest']:.4f}), where a three-actuator "
    "subset comes close to losing rank."))

# %% [markdown]
# ## The good transmission-and-constraint workspace of the design
#
# The design chapter's good-transmission workspace GTW is the part of the workspace W where
# Γ ≥ 0.7. Its constraint counterpart, the **GTCW**, is where Θ ≥ 0.7. Over the design's W
# (the design chapter's lattice, cones at both ends and the U-joint reading of the
# joint-angle limit), with the joint limit of the parameters cell and raised to the small
# atlas's:

# %% tags=["hide-input"]
grid = PoseGrid(angle_step=float(np.radians(workspace_step[0])), length_step=workspace_step[1])
limits = {f"{limit_deg:g}°": design,
          f"{atlas_limit_deg:g}°": replace(design, joint_limit=float(np.radians(atlas_limit_deg)))}
evaluated = {lim: evaluate(d, grid, keep_poses=True) for lim, d in limits.items()}
table = []
for lim, by_reading in evaluated.items():
    for reading, m in by_reading.items():
        ix = m.indices
        table.append({"joint limit": lim, "reading of the limit": reading, "poses of W": m.poses,
                      **{f"GTW share ({gr})": ix["gtw_share"][gr] for gr in tr.READINGS},
                      **{f"GTCW share ({gr})": ix["gtcw_share"][gr] for gr in tr.READINGS},
                      **{f"smallest OCI ({gr})": ix["oci_min"][gr] for gr in tr.READINGS}})
frame_table(pd.DataFrame(table), digits=3, missing_note="an empty workspace")

# %% tags=["hide-input"]
curves = []
data = evaluated[f"{atlas_limit_deg:g}°"]["ends"].poses_data
theta = constraint.constraint_indices(data["beta"], data["gamma"], data["z0"],
                                      limits[f"{atlas_limit_deg:g}°"])["Theta"]
for gr in tr.READINGS:
    curves += [{"label": f"Γ ({gr})", "values": data["Gamma"][gr], "weights": data["cell"]},
               {"label": f"Θ ({gr})", "values": theta[gr], "weights": data["cell"]}]

# %% tags=["hide-input"] mystnb={"figure": {"caption": "How much of the design's workspace (cones at both ends, joint limit raised to the small atlas's) has an index at or above each value: Γ and Θ under both readings, pose-volume weighted. Each curve's height at the dotted line 0.7 is the GTW or GTCW share. Regenerate with `figure_distribution(curves)` of `urr2rru.figures.constraint`.", "name": "fig-constraint-distribution"}, "image": {"alt": "Four decreasing step curves over index values from 0 to 1: Gamma and Theta under the paper's reading nearly coincide, Theta under the best combination lies to the right of Gamma under the best combination at high values; a dotted vertical line at 0.7."}}
fig = figures_constraint.figure_distribution(curves, good, "Γ and Θ over the design's workspace, joint limit raised")
figure_data.save(fig, "fig-constraint-distribution")

# %% tags=["remove-input"]
binding = [f"{t['joint limit']} ({t['reading of the limit']})" for t in table
           if t["GTCW share (paper)"] is not None
           and t["GTCW share (paper)"] < t["GTW share (paper)"]]
lifted = [f"{t['joint limit']} ({t['reading of the limit']})" for t in table
          if t["GTCW share (best-combination)"] is not None
          and t["GTCW share (best-combination)"] > t["GTW share (best-combination)"]]
worst_oci = min(t["smallest OCI (paper)"] for t in table if t["smallest OCI (paper)"] is not None)
display(Markdown(
    f"The smallest OCI over the workspaces above is {worst_oci:.3f}. Under the paper's reading "
    "Θ = min(Γ, OCI), so the GTCW lies inside the GTW; it is smaller where a pose of good "
    "transmission is poorly held: "
    + (", ".join(binding) if binding else "nowhere here, the constraint never binds") + ". "
    "Under the best combination the GTCW can be the larger, since holding the three "
    "best-placed actuators drops the worst λ: "
    + (", ".join(lifted) if lifted else "not here") + "."))


# %% [markdown]
# ## The design space when constraint is counted
#
# A small atlas over (e1/l, e2/l), the design chapter's box and H/l, with the joint limit
# raised as in the design chapter's second atlas (at the paper's limit its GTW is empty
# almost everywhere). The index list carries the smallest OCI over W (`oci_min`) and the
# GTCW share (`gtcw_share`) of each design, so the atlas, `urr2rru design` and the
# optimizer see them:

# %% tags=["hide-input"]
spec = replace(sweep.BOOK_LIMIT_ATLAS, n=atlas_n,
               grid=PoseGrid(angle_step=float(np.radians(atlas_step[0])), length_step=atlas_step[1]),
               joint_limit=float(np.radians(atlas_limit_deg)))
small = sweep.atlas(spec)

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The share of the workspace with good transmission (left, Γ ≥ 0.7) and with good transmission and constraint (right, Θ ≥ 0.7) over a small atlas of designs, cones at both ends, joint limit raised; top row the paper's reading, bottom row the best combination. Circle: the best GTW share, diamond: the best GTCW share, star: the paper's design. Regenerate with `figure_atlas_shift(atlas, \"ends\")` of `urr2rru.figures.constraint`.", "name": "fig-constraint-atlas"}, "image": {"alt": "Four heat maps over e1/l and e2/l. Under the paper's reading the GTW and GTCW shares look alike, with the same best design; under the best combination the GTCW share is larger along the diagonal and its best design moves."}}
fig = figures_constraint.figure_atlas_shift(small, "ends", paper=ratios(design))
figure_data.save(fig, "fig-constraint-atlas")

# %% tags=["hide-input"]
best_rows = []
for gr in tr.READINGS:
    fields = {"gtw_share": small.field("gtw_share", "ends", gr),
              "gtcw_share": small.field("gtcw_share", "ends", gr),
              "oci_min": small.field("oci_min", "ends", gr)}
    for by in ("gtw_share", "gtcw_share"):
        i, j = np.unravel_index(np.nanargmax(fields[by]), fields[by].shape)
        best_rows.append({"reading": gr, "best by": by.replace("_share", "").upper(),
                          "e1/l": small.e1_over_l[i], "e2/l": small.e2_over_l[j],
                          "GTW share": fields["gtw_share"][i, j],
                          "GTCW share": fields["gtcw_share"][i, j],
                          "smallest OCI": fields["oci_min"][i, j]})
oci_all = small.field("oci_min", "ends", "paper")
frame_table(pd.DataFrame(best_rows), digits=3)

# %% tags=["remove-input"]
READING_NAMES = {"paper": "paper's", "best-combination": "best-combination"}
lost = {gr: (small.field("gtw_share", "ends", gr) > 0) & (small.field("gtcw_share", "ends", gr) == 0)
        for gr in tr.READINGS}
gained = {gr: (small.field("gtw_share", "ends", gr) == 0) & (small.field("gtcw_share", "ends", gr) > 0)
          for gr in tr.READINGS}
moved = {gr: (best_rows[2 * n]["e1/l"], best_rows[2 * n]["e2/l"]) !=
         (best_rows[2 * n + 1]["e1/l"], best_rows[2 * n + 1]["e2/l"])
         for n, gr in enumerate(tr.READINGS)}
display(Markdown(
    f"Over the {atlas_n} × {atlas_n} atlas the smallest OCI of a design over its workspace "
    f"ranges from {np.nanmin(oci_all):.3f} to {np.nanmax(oci_all):.3f} (paper's reading). "
    + "".join(
        f"Under the {READING_NAMES[gr]} reading {int(np.sum(lost[gr]))} of the {lost[gr].size} designs have "
        f"good transmission somewhere (GTW > 0) and no pose of good transmission and "
        f"constraint, and {int(np.sum(gained[gr]))} the reverse. " for gr in tr.READINGS)
    + "(A subset's Θ_S needs its three drive-one-hold-two transmissions, its three λ and its "
    "OCI all good, where Γ's best combination needs every λ and the best pair's "
    "transmissions.) "
    + "Under the paper's reading the best design by share "
    f"{'moves' if moved['paper'] else 'does not move'} when constraint is counted; under the "
    f"best combination it {'moves' if moved['best-combination'] else 'does not move'}. "
    "The atlas at the book's size with these indices: "
    "`urr2rru atlas --n 30 --limit-deg 70 --json`."))
