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
# # Force/motion transmission (§7): screws, Table 3 and the LTI atlas (Fig. 10)
#
# Section 7 writes the branch screws in the fixed frame (eq 38), the constraint
# and transmission wrenches (eqs 39–42), lists six ways of locking two branches
# (Table 3), defines input and output transmission indices (eqs 43–44, after
# {cite:t}`wang2010transmission`) and concludes from an atlas at z0 = 300 mm (Fig. 10) that
# the region with index above 0.7 is large. This chapter builds every screw from
# the geometry with the screw core `urr2rru.screws`, checks each printed one,
# regenerates Table 3 with computed ranks, and recomputes the atlas — at the
# paper's height and inside the workspace of eq 37.
#
# **Conventions and readings.** Twists (ω; v), wrenches (f; m), fixed frame,
# reciprocal product ω·m + v·f. The transmission wrench of a branch is the unit
# force along its chord B_iA_i (reciprocal to its passive joints). λ_i compares
# the actuated joint's twist with it; the maximum is the force times the largest
# moment arm, the link length l. With two actuators held, the output twist is
# reciprocal to the two held transmission wrenches and the three independent
# constraint wrenches; η of a driving branch is |cos| of the angle between its
# force and the velocity of the platform point A_k. The paper's overall index is
# the minimum of everything; the alternative shown below takes the best lock
# combination instead.
#
# ```{what-holds}
# The branch, constraint and transmission screws of eqs 38–42 once C5's sign, T3's θ33
# and T4's undefined w, m are corrected; Table 3's six lock combinations once C3 is
# replaced (the printed 5-systems have rank 4). **What does not:** the conclusion of
# §7.2: the atlas is drawn at a height outside the workspace of §6, and there the
# region with Γ > 0.7 is not large; inside the workspace it is empty under the paper's
# reading of Γ.
# ```
#
# The design, the pose of §7.1–7.2, the threshold of good transmission and the atlases'
# size are the parameters cell's (change them and rerun, README "Rerun a chapter"); the
# paper's claim and the errata are about the paper's design, at its printed height and
# threshold, and are always computed there.

# %% tags=["parameters"]
# The design under study (default: the paper's, urr2rru.paper.mechanism.DIMENSIONS_PRINTED)
l = 400.0  # link length [mm]
e1 = 250.0  # platform half-diagonal [mm]
e2 = 400.0  # base half-diagonal [mm]
H = 50.0  # tool length [mm]
limit_deg = 50.0  # joint-angle limit θ_Timax [deg]
# The pose of §7.1–7.2: β [deg], γ [deg], z0 [mm]
pose_deg = (10.0, -15.0, 560.0)
# Good transmission: Γ ≥ good (the paper's 0.7, §7.2)
good = 0.7
# The atlases (Fig. 10): points per axis over ±50°; two heights inside eq 37's z0 range,
# as fractions of it (0 its lower bound, 1 its upper bound), beside the paper's 300 mm
atlas_n = 201
atlas_heights_in_eq37 = (0.15, 0.5)

# %% tags=["hide-input"]
import numpy as np
import pandas as pd
from IPython.display import Markdown
from IPython.display import display

from urr2rru import screws as sc
from urr2rru import transmission as tr
from urr2rru.errata import render as errata_render
from urr2rru.figures import transmission as figures_transmission
from urr2rru.formatting import chapter_design
from urr2rru.formatting import design_banner
from urr2rru.formatting import pose_text
from urr2rru.geometry import PAPER_DESIGN
from urr2rru.mobility import branch_joint_twists
from urr2rru.paper import transmission as paper_transmission
from urr2rru.position import inverse_kinematics
from urr2rru.tables import frame_table
from urr2rru.tables import math
from urr2rru.workspace import eq37_box

design = chapter_design(l, e1, e2, H, limit_deg)
display(Markdown(design_banner(design)))
beta, gamma, z0 = float(np.radians(pose_deg[0])), float(np.radians(pose_deg[1])), pose_deg[2]
POSE = pose_text(beta, gamma, z0, 1)
sol = inverse_kinematics(beta, gamma, z0, design)
th11, prox, th = sol.base_u[0], sol.proximal, sol.theta
J = branch_joint_twists(beta, gamma, z0, design)

# %% [markdown]
# ## 7.1 The screws, printed and computed
#
# At the pose of the parameters cell (below), for the design under study. Eq 38, branch
# 1's joint twists in the fixed frame, as printed (evaluated with the pose's joint angles)
# and from the joint geometry:

# %% tags=["remove-input"]
display(Markdown(f"The pose: {POSE}."))

# %% tags=["hide-input"]
cols = ["ω1", "ω2", "ω3", "v1 [mm]", "v2 [mm]", "v3 [mm]"]
eq38 = paper_transmission.branch1_twists_eq38_printed(th11, prox[0], th[0], design.l, design.e2)
twists = [math(rf"\$_{{1{k}}}") for k in range(1, 5)]
frame_table(pd.DataFrame(
    [{"twist": t, "form": form, **dict(zip(cols, (v + 0.0).round(3)))}
     for n, t in enumerate(twists) for form, v in (("eq 38 printed", eq38[n]),
                                                    ("computed", J[0][n]))]),
    digits={c: 3 for c in cols})

# %% [markdown]
# Eqs 39 and 41: each printed constraint wrench against the joint twists of its
# branch (largest |reciprocal product|; zero for a true constraint):

# %% tags=["hide-input"]
C = paper_transmission.constraint_wrenches_eq39_41_printed(th11, th11, beta, prox[2], th[2],
                                                         prox[3], th[3], design.l, design.e2)
owner = [1, 1, 2, 2, 3, 3, 4, 4]
products = [float(np.max(np.abs(sc.reciprocal_product(J[b - 1], C[k]))))
            for k, b in enumerate(owner)]
display(frame_table(pd.DataFrame({
    "wrench": [math(rf"\$C_{{{k + 1}}}") for k in range(8)], "branch": owner,
    "largest |product| with its branch's joints": products,
}), digits=6))
failing = [k + 1 for k, v in enumerate(products) if v > 1e-9]
display(Markdown("At this pose " + (
    "every printed constraint wrench holds." if not failing else
    "all hold but " + ", ".join(rf"$\$_{{C{k}}}$" for k in failing)
    + f" (largest product {max(products):.3g}).")))

# %% [markdown]
# The printed $\$_{C5}$ fails wherever β ≠ 0: branch 3's couple must be normal to Y and to u, i.e. along
# (sβ, 0, cβ) — the same couple as the other branches' (the common constraint
# of §2); the printed sign of its tβ is wrong. The transmission wrenches of
# eqs 40, 42 are the chord forces, once θ33 is read θ32 and the undefined w, m
# of $\$_{T4}$ are given their meaning:

# %% tags=["hide-input"]
w = design.l * (np.cos(prox[3]) - np.cos(th[3]))
m = design.l * (np.sin(prox[3]) + np.sin(th[3]))
T_pr = paper_transmission.transmission_wrenches_eq40_42_printed(th11, prox[0], th[0], th11,
                                                                prox[1], th[1],
                                                     prox[2], th[2], theta33=th[2], w=w, m=m,
                                                     l=design.l, e2=design.e2)
T = tr.transmission_wrenches(beta, gamma, z0, design)
unit = T_pr / np.linalg.norm(T_pr[:, :3], axis=1, keepdims=True)
frame_table(pd.DataFrame({
    "wrench": [math(rf"\$T_{{{i + 1}}}") for i in range(4)],
    "printed (normalised) = computed": [bool(np.allclose(unit[i], T[i], atol=1e-9))
                                        for i in range(4)]}))

# %% [markdown]
# ### Table 3, regenerated
#
# The printed 5-systems all use $\$_{C1}, \$_{C2}, \$_{C3}$, but $\$_{C3}$ (branch 2's couple) is
# $\$_{C1}$ again. Their ranks, and those of the corrected systems
# $[\$_{Ti}, \$_{Tj}, \$_{C1}, \$_{C2}, \$_{C6}]$ (the common couple, the force along x1 through O,
# the force along Y through A3):

# %% tags=["hide-input"]
from urr2rru.figures import data as figure_data

figure_data.shown(figures_transmission.table3(beta, gamma, z0, design), "table3")

# %% [markdown]
# The output twist of each lock combination, reciprocal to the corrected 5-system
# (unit, in (ω; v/l)):

# %% tags=["hide-input"]
O, cond = tr.output_twists(beta, gamma, z0, design)
scaled = O * np.r_[1, 1, 1, [1 / design.l] * 3]
unit_O = scaled / np.linalg.norm(scaled, axis=-1, keepdims=True) + 0.0
frame_table(pd.DataFrame(
    [{"locked branches": f"{i}, {j}", **dict(zip(["ω1", "ω2", "ω3", "v1/l", "v2/l", "v3/l"],
                                                  unit_O[c]))}
     for c, (i, j) in enumerate(tr.COMBINATIONS)]), digits=3)

# %% [markdown]
# ## 7.2 The indices at a pose

# %% tags=["remove-input"]
display(Markdown(f"At {POSE} (the parameters cell), for the design under study:"))

# %% tags=["hide-input"]
readings = {r: tr.local_transmission_index(beta, gamma, z0, design, reading=r)
            for r in ("paper", "best-combination")}
res = readings["paper"]
display(frame_table(pd.DataFrame({"branch": [1, 2, 3, 4], "λ (input index)": res["lambda"]}),
                    digits=4))
display(frame_table(pd.DataFrame({
    "locked branches": [f"{i}, {j}" for i, j in tr.COMBINATIONS],
    "η, first driving branch": res["eta"][:, 0], "η, second driving branch": res["eta"][:, 1]}),
    digits=4))
display(Markdown(" · ".join(f"Γ ({r}) = **{v['Gamma']:.4f}**" for r, v in readings.items())))

# %% [markdown]
# ## Fig. 10: the atlas
#
# Γ over −50° ≤ β, γ ≤ 50° (batched), at the paper's z0 = 300 mm and at heights inside
# the range that eq 37 gives for z0, under both readings, for the design under study:

# %% tags=["hide-input"]
z_low, z_high = eq37_box(design)["z0"]  # eq 37's range of z0
heights = [paper_transmission.LTI_Z0_PRINTED] + [float(round(z_low + f * (z_high - z_low)))
                                                 for f in atlas_heights_in_eq37]
atlases = []
for z in heights:
    for reading in ("paper", "best-combination"):
        b_, g_, G = tr.lti_atlas(z, design, n=atlas_n, reading=reading)
        atlases.append({"z0": z, "reading": reading, "beta": b_, "gamma": g_, "Gamma": G})
display(Markdown(f"{atlas_n} × {atlas_n} poses per atlas, at z0 = "
                 + ", ".join(f"{z:.0f}" for z in heights) + f" mm; contour Γ = {good:g}."))

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Extended to two more heights: the local transmission index Γ over β and γ, one row per reading of Γ (the paper's minimum of all indices; the best lock combination), one column per height: the paper's z0 = 300 mm (below the workspace of §6 at the paper's design) and two heights inside eq 37's z0 range (the parameters cell). Grey: poses that a branch cannot reach; white: the contour Γ = good (the parameters cell, the paper's 0.7 by default). Corrects Fig. 10's claim of a large good-transmission region. Regenerate with `figure10(atlases)` of `urr2rru.figures.transmission`, the atlases from `lti_atlas(z0, reading=...)` of `urr2rru.transmission`.", "name": "fig-transmission-figure10"}, "image": {"alt": "Six colour maps of the transmission index over beta and gamma from -50 to 50 degrees, in two rows (paper's reading, best lock combination) and three columns (z0 = 300 mm and two greater heights). At 300 mm the maps fill the square and show a region above 0.7 in the middle, larger for the best combination; at the greater heights the reachable region shrinks to a grey-bordered patch where the index stays low under the paper's reading."}}
fig = figures_transmission.figure10(atlases, threshold=good)
figure_data.save(fig, "fig-transmission-figure10")

# %% [markdown]
# {screen}`Both readings at 13 heights from the paper's 300 mm to eq 37's upper bound of z0
# (the slider), with Γ on hover:`

# %% tags=["remove-input"]
from urr2rru.figures import interactive

figure_data.with_download(interactive.transmission.figure10(design, threshold=good))

# %% tags=["hide-input"]
SHARE = f"share Γ > {good:g} (of reachable)"
frame_table(pd.DataFrame([{
    "z0 [mm]": a["z0"], "reading": a["reading"],
    "reachable share": float(np.isfinite(a["Gamma"]).mean()),
    SHARE: (float(np.mean(a["Gamma"][np.isfinite(a["Gamma"])] > good))
            if np.isfinite(a["Gamma"]).any() else None),
    "largest Γ": float(np.nanmax(a["Gamma"])) if np.isfinite(a["Gamma"]).any() else None,
} for a in atlases]), digits={"reachable share": 3, SHARE: 3, "largest Γ": 3},
    missing_note="no pose of this atlas is reachable.")

# %% tags=["remove-input"]
z_printed, good_printed = paper_transmission.LTI_Z0_PRINTED, paper_transmission.LTI_GOOD_PRINTED
share = {r: tr.good_transmission_share(z_printed, PAPER_DESIGN, good_printed, reading=r)
         for r in tr.READINGS}
best_inside = {r: tr.largest_gamma_inside_eq37(PAPER_DESIGN, reading=r)[0]
               for r in tr.READINGS}
display(Markdown(
    f"**The claim** (the paper's, about its design: computed at the paper's design and its "
    f"threshold {good_printed:g}, whatever the parameters cell holds). At the paper's z0 = "
    f"{z_printed:.0f} mm and with its own "
    f"definition of Γ, the region with Γ > {good_printed} covers {100 * share['paper']:.1f} % of the "
    f"atlas ({100 * share['best-combination']:.1f} % if the redundancy is used at its best). "
    f"Inside eq 37 (atlases at 12 heights spanning its z0 range), the largest Γ is "
    f"{best_inside['paper']:.3f} (paper's reading) and {best_inside['best-combination']:.3f} "
    f"(best combination): the region with Γ > {good_printed} is "
    f"{'empty' if best_inside['paper'] <= good_printed else 'not empty'} under the paper's reading."))
if design != PAPER_DESIGN or good != good_printed:
    own = {r: tr.good_transmission_share(z_printed, design, good, atlas_n, reading=r)
           for r in tr.READINGS}
    own_inside = {r: tr.largest_gamma_inside_eq37(design, reading=r)[0]
                  for r in tr.READINGS}
    display(Markdown(
        f"**The design under study** (Γ > {good:g}): at z0 = {z_printed:.0f} mm the region "
        f"covers {100 * own['paper']:.1f} % of the {atlas_n} × {atlas_n} atlas "
        f"({100 * own['best-combination']:.1f} % with the best combination); inside its eq 37 "
        f"the largest Γ is {own_inside['paper']:.3f} (paper's Γ) and "
        f"{own_inside['best-combination']:.3f} (best combination)."))

# %% [markdown]
# ## Errata of §7
#
# About the paper's design, at the poses and heights of their evidence (whatever the
# parameters cell holds):

# %% tags=["remove-input"]
display(Markdown(errata_render.markdown(sections=["§7"])))
