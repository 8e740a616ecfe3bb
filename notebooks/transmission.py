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
# Wang, Wu & Liu 2010) and concludes from an atlas at z0 = 300 mm (Fig. 10) that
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

# %% tags=["hide-input"]
# ruff: noqa: E501 -- only the figure cells' header lines (caption and alt text) are long
import numpy as np
import pandas as pd
from IPython.display import Markdown
from IPython.display import display

from urr2rru import screws
from urr2rru import transmission
from urr2rru.errata import render as errata_render
from urr2rru.figures import transmission as figures_transmission
from urr2rru.geometry import PAPER_DESIGN as design
from urr2rru.mobility import branch_joint_twists
from urr2rru.paper import transmission as paper_transmission
from urr2rru.position import inverse_kinematics
from urr2rru.tables import frame_table
from urr2rru.tables import math
from urr2rru.workspace import eq37_box

beta, gamma, z0 = np.radians(10.0), np.radians(-15.0), 560.0
sol = inverse_kinematics(beta, gamma, z0, design)
th11, prox, th = sol.base_u[0], sol.proximal, sol.theta
J = branch_joint_twists(beta, gamma, z0, design)

# %% [markdown]
# ## 7.1 The screws, printed and computed
#
# At β = 10°, γ = −15°, z0 = 560 mm. Eq 38, branch 1's joint twists in the fixed
# frame, as printed (evaluated with the pose's joint angles) and from the joint
# geometry:

# %% tags=["hide-input"]
cols = ["ω1", "ω2", "ω3", "v1 [mm]", "v2 [mm]", "v3 [mm]"]
eq38 = paper_transmission.branch1_twists_eq38_printed(th11, prox[0], th[0])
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
                                                         prox[3], th[3])
owner = [1, 1, 2, 2, 3, 3, 4, 4]
frame_table(pd.DataFrame({
    "wrench": [math(rf"\$C_{{{k + 1}}}") for k in range(8)], "branch": owner,
    "largest |product| with its branch's joints": [
        float(np.max(np.abs(screws.reciprocal_product(J[b - 1], C[k]))))
        for k, b in enumerate(owner)],
}), digits=6)

# %% [markdown]
# All hold but $\$_{C5}$: branch 3's couple must be normal to Y and to u, i.e. along
# (sβ, 0, cβ) — the same couple as the other branches' (the common constraint
# of §2); the printed sign of its tβ is wrong. The transmission wrenches of
# eqs 40, 42 are the chord forces, once θ33 is read θ32 and the undefined w, m
# of $\$_{T4}$ are given their meaning:

# %% tags=["hide-input"]
w = design.l * (np.cos(prox[3]) - np.cos(th[3]))
m = design.l * (np.sin(prox[3]) + np.sin(th[3]))
T_pr = paper_transmission.transmission_wrenches_eq40_42_printed(th11, prox[0], th[0], th11,
                                                                prox[1], th[1],
                                                     prox[2], th[2], theta33=th[2], w=w, m=m)
T = transmission.transmission_wrenches(beta, gamma, z0, design)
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
figures_transmission.table3(beta, gamma, z0, design)

# %% [markdown]
# The output twist of each lock combination, reciprocal to the corrected 5-system
# (unit, in (ω; v/l)):

# %% tags=["hide-input"]
O, cond = transmission.output_twists(beta, gamma, z0, design)
scaled = O * np.r_[1, 1, 1, [1 / design.l] * 3]
unit_O = scaled / np.linalg.norm(scaled, axis=-1, keepdims=True) + 0.0
frame_table(pd.DataFrame(
    [{"locked branches": f"{i}, {j}", **dict(zip(["ω1", "ω2", "ω3", "v1/l", "v2/l", "v3/l"],
                                                  unit_O[c]))}
     for c, (i, j) in enumerate(transmission.COMBINATIONS)]), digits=3)

# %% [markdown]
# ## 7.2 The indices at a pose

# %% tags=["hide-input"]
readings = {r: transmission.local_transmission_index(beta, gamma, z0, design, reading=r)
            for r in ("paper", "best-combination")}
res = readings["paper"]
display(frame_table(pd.DataFrame({"branch": [1, 2, 3, 4], "λ (input index)": res["lambda"]}),
                    digits=4))
display(frame_table(pd.DataFrame({
    "locked branches": [f"{i}, {j}" for i, j in transmission.COMBINATIONS],
    "η, first driving branch": res["eta"][:, 0], "η, second driving branch": res["eta"][:, 1]}),
    digits=4))
display(Markdown(" · ".join(f"Γ ({r}) = **{v['Gamma']:.4f}**" for r, v in readings.items())))

# %% [markdown]
# ## Fig. 10: the atlas
#
# Γ over −50° ≤ β, γ ≤ 50° (201 × 201, batched), at the paper's z0 = 300 mm
# and at heights inside the range that eq 37 gives for z0, under both readings:

# %% tags=["hide-input"]
z_low = eq37_box(design)["z0"][0]  # eq 37's lower bound of z0
heights = [paper_transmission.LTI_Z0_PRINTED, round(z_low + 36), 650.0]
atlases = []
for z in heights:
    for reading in ("paper", "best-combination"):
        b_, g_, G = transmission.lti_atlas(z, design, reading=reading)
        atlases.append({"z0": z, "reading": reading, "beta": b_, "gamma": g_, "Gamma": G})

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Extended to two more heights: the local transmission index Γ over β and γ, one row per reading of Γ (the paper's minimum of all indices; the best lock combination), one column per height: the paper's z0 = 300 mm, which lies below the workspace of §6, and two heights inside eq 37's z0 range. Grey: poses that a branch cannot reach; white: the contour Γ = 0.7. Corrects Fig. 10's claim of a large good-transmission region. Regenerate with `figure10(atlases)` of `urr2rru.figures.transmission`, the atlases from `lti_atlas(z0, reading=...)` of `urr2rru.transmission`.", "name": "fig-transmission-figure10"}, "image": {"alt": "Six colour maps of the transmission index over beta and gamma from -50 to 50 degrees, in two rows (paper's reading, best lock combination) and three columns (z0 = 300 mm and two greater heights). At 300 mm the maps fill the square and show a region above 0.7 in the middle, larger for the best combination; at the greater heights the reachable region shrinks to a grey-bordered patch where the index stays low under the paper's reading."}}
fig = figures_transmission.figure10(atlases)

# %% [markdown]
# Both readings at 13 heights from the paper's 300 mm to eq 37's upper bound of z0 (the
# slider), with Γ on hover:

# %% tags=["remove-input"]
from urr2rru.figures import interactive

interactive.transmission.figure10(design)

# %% tags=["hide-input"]
frame_table(pd.DataFrame([{
    "z0 [mm]": a["z0"], "reading": a["reading"],
    "reachable share": float(np.isfinite(a["Gamma"]).mean()),
    "share Γ > 0.7 (of reachable)": float(np.mean(
        a["Gamma"][np.isfinite(a["Gamma"])] > paper_transmission.LTI_GOOD_PRINTED)),
    "largest Γ": float(np.nanmax(a["Gamma"])),
} for a in atlases]), digits={"reachable share": 3, "share Γ > 0.7 (of reachable)": 3,
                              "largest Γ": 3})

# %% tags=["remove-input"]
z_printed, good = paper_transmission.LTI_Z0_PRINTED, paper_transmission.LTI_GOOD_PRINTED
share = {r: transmission.good_transmission_share(z_printed, design, good, reading=r)
         for r in transmission.READINGS}
best_inside = {r: transmission.largest_gamma_inside_eq37(design, reading=r)[0]
               for r in transmission.READINGS}
display(Markdown(
    f"**The claim.** At the paper's z0 = {z_printed:.0f} mm and with its own "
    f"definition of Γ, the region with Γ > {good} covers {100 * share['paper']:.1f} % of the "
    f"atlas ({100 * share['best-combination']:.1f} % if the redundancy is used at its best). "
    f"Inside eq 37 (atlases at 12 heights spanning its z0 range), the largest Γ is "
    f"{best_inside['paper']:.3f} (paper's reading) and {best_inside['best-combination']:.3f} "
    f"(best combination): the region with Γ > {good} is "
    f"{'empty' if best_inside['paper'] <= good else 'not empty'} under the paper's reading."))

# %% [markdown]
# ## Errata of §7

# %% tags=["remove-input"]
display(Markdown(errata_render.markdown(sections=["§7"])))
