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

# %%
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
from urr2rru.workspace import eq37_box

pd.set_option("display.width", 160)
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

# %%
cols = ["ω1", "ω2", "ω3", "v1 [mm]", "v2 [mm]", "v3 [mm]"]
eq38 = paper_transmission.branch1_twists_eq38_printed(th11, prox[0], th[0])
pd.concat({"eq 38 printed": pd.DataFrame(eq38, columns=cols, index=["$11", "$12", "$13", "$14"]),
           "computed": pd.DataFrame(J[0], columns=cols, index=["$11", "$12", "$13", "$14"])},
          axis=1).round(3)

# %% [markdown]
# Eqs 39 and 41: each printed constraint wrench against the joint twists of its
# branch (largest |reciprocal product|; zero for a true constraint):

# %%
C = paper_transmission.constraint_wrenches_eq39_41_printed(th11, th11, beta, prox[2], th[2],
                                                         prox[3], th[3])
owner = [1, 1, 2, 2, 3, 3, 4, 4]
pd.DataFrame({
    "wrench": [f"$C{k + 1}" for k in range(8)], "branch": owner,
    "largest |product| with its branch's joints": [
        float(np.max(np.abs(screws.reciprocal_product(J[b - 1], C[k]))))
        for k, b in enumerate(owner)],
}).round(6)

# %% [markdown]
# All hold but $\$_{C5}$: branch 3's couple must be normal to Y and to u, i.e. along
# (sβ, 0, cβ) — the same couple as the other branches' (the common constraint
# of §2); the printed sign of its tβ is wrong. The transmission wrenches of
# eqs 40, 42 are the chord forces, once θ33 is read θ32 and the undefined w, m
# of $\$_{T4}$ are given their meaning:

# %%
w = design.l * (np.cos(prox[3]) - np.cos(th[3]))
m = design.l * (np.sin(prox[3]) + np.sin(th[3]))
T_pr = paper_transmission.transmission_wrenches_eq40_42_printed(th11, prox[0], th[0], th11,
                                                                prox[1], th[1],
                                                     prox[2], th[2], theta33=th[2], w=w, m=m)
T = transmission.transmission_wrenches(beta, gamma, z0, design)
unit = T_pr / np.linalg.norm(T_pr[:, :3], axis=1, keepdims=True)
pd.DataFrame({"printed (normalised) = computed": [bool(np.allclose(unit[i], T[i], atol=1e-9))
                                                 for i in range(4)]},
             index=["$T1", "$T2", "$T3", "$T4"])

# %% [markdown]
# ### Table 3, regenerated
#
# The printed 5-systems all use $\$_{C1}, \$_{C2}, \$_{C3}$, but $\$_{C3}$ (branch 2's couple) is
# $\$_{C1}$ again. Their ranks, and those of the corrected systems
# $[\$_{Ti}, \$_{Tj}, \$_{C1}, \$_{C2}, \$_{C6}]$ (the common couple, the force along x1 through O,
# the force along Y through A3):

# %%
named = {"C1": C[0], "C2": C[1], "C3": C[2], "T1": T[0], "T2": T[1], "T3": T[2], "T4": T[3]}
O, cond = transmission.output_twists(beta, gamma, z0, design)
rows = []
for c, (locked, driving, names) in enumerate(paper_transmission.TABLE3_PRINTED):
    rows.append({
        "locked": locked, "driving": driving, "printed 5-system": ", ".join(names),
        "printed rank": int(screws.system_rank(np.stack([named[n] for n in names]), design.l)),
        "corrected rank": int(screws.system_rank(
            transmission.five_system(locked, beta, gamma, z0, design), design.l)),
        "σ5/σ1": round(float(cond[c]), 3),
        "output twist $O (ω; v/l), unit": (np.round(
            (O[c] * np.r_[1, 1, 1, [1 / design.l] * 3]) /
            np.linalg.norm(O[c] * np.r_[1, 1, 1, [1 / design.l] * 3]), 3) + 0.0).tolist(),
    })
pd.DataFrame(rows)

# %% [markdown]
# ## 7.2 The indices at a pose

# %%
readings = {r: transmission.local_transmission_index(beta, gamma, z0, design, reading=r)
            for r in ("paper", "best-combination")}
res = readings["paper"]
eta = pd.DataFrame(res["eta"].round(4), columns=["first driving", "second driving"],
                   index=[f"locked {i},{j}" for i, j in transmission.COMBINATIONS])
display(pd.DataFrame({"λ": res["lambda"].round(4)}, index=[f"branch {k}" for k in range(1, 5)]))
display(eta)
display(Markdown(" · ".join(f"Γ ({r}) = **{v['Gamma']:.4f}**" for r, v in readings.items())))

# %% [markdown]
# ## Fig. 10: the atlas
#
# Γ over −50° ≤ β, γ ≤ 50° (201 × 201, batched), at the paper's z0 = 300 mm
# and at heights inside the range that eq 37 gives for z0, under both readings:

# %%
z_low = eq37_box(design)["z0"][0]  # eq 37's lower bound of z0
heights = [paper_transmission.LTI_Z0_PRINTED, round(z_low + 36), 650.0]
atlases = []
for z in heights:
    for reading in ("paper", "best-combination"):
        b_, g_, G = transmission.lti_atlas(z, design, reading=reading)
        atlases.append({"z0": z, "reading": reading, "beta": b_, "gamma": g_, "Gamma": G})
fig = figures_transmission.figure10(atlases)

# %% [markdown]
# Both readings at 13 heights from the paper's 300 mm to eq 37's upper bound of z0 (the
# slider), with Γ on hover:

# %% tags=["remove-input"]
from urr2rru.figures import interactive

interactive.transmission.figure10(design)

# %%
pd.DataFrame([{
    "z0 [mm]": a["z0"], "reading": a["reading"],
    "reachable share": round(float(np.isfinite(a["Gamma"]).mean()), 3),
    "share Γ > 0.7 (of reachable)": round(float(np.mean(
        a["Gamma"][np.isfinite(a["Gamma"])] > paper_transmission.LTI_GOOD_PRINTED)), 3),
    "largest Γ": round(float(np.nanmax(a["Gamma"])), 3),
} for a in atlases])

# %%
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

# %%
display(Markdown(errata_render.markdown(sections=["§7"])))
