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
# # Stiffness and accuracy (beyond the paper)
#
# A machine-tool or surgical designer asks of this mechanism: how stiff is it, and how
# accurate? The paper does not say. Redundancy changes both answers: four actuators over
# three degrees of freedom fight each other when the geometry is off, so the pose that
# results is an elastic compromise, not a rigid assembly. With rigid links and equal
# actuators the stiffness of the three motions is k_a AᵀA (A = dφ/dx of the actuated
# elbows, the σ_min maps of the singularity chapter show its conditioning); the other
# three directions, which the mechanism constrains, are held by the links' bending alone.
#
# **Model** (`urr2rru.stiffness`). The virtual-joint method for overconstrained parallel
# mechanisms {cite:p}`pashkevich2009stiffness`: per branch
# $K_0 = (J_\theta K_\theta^{-1} J_\theta^T)^{-1}$ and
# $K_i = K_0 - K_0 J_q (J_q^T K_0 J_q)^{-1} J_q^T K_0$, J_θ the twists of the
# virtual springs (the actuator's torsion spring, a 6-D spring at the end of each link),
# J_q those of the three passive joints, all at one platform point; K = Σ K_i. The joint
# axes are those of the mobility chapter. **Stated assumptions**: links are
# Euler–Bernoulli steel cylinders (E = 210 GPa, G = 81 GPa) of diameter 0.05 l, clamped at
# their proximal joint; the actuated elbows are torsion springs of 10⁷ N mm/rad at
# l = 400 mm (scaled as l³); joints are otherwise ideal, base and platform rigid. K maps
# the small displacement of the point (its translation, then the rotation vector, fixed
# frame) to the wrench that holds it (force, then moment about the point).

# %% tags=["parameters"]
l, e1, e2, H, limit_deg = 400.0, 250.0, 400.0, 50.0, 50.0   # the design [mm, deg]
pose_deg = (8.0, -6.0, 700.0)          # beta, gamma [deg], z0 [mm]: one pose of W
map_z0 = 700.0                         # height of the maps [mm]
map_step_deg, map_half_range_deg = 1.0, 30.0
joint_tol, actuator_tol = 0.01, 10.0   # [mm], [arcsec]
samples, seed = 4000, 20261224         # Monte Carlo
reading = "ends"                       # joint-angle limit reading of the workspace

# %% tags=["hide-input"]
import numpy as np
import pandas as pd
from IPython.display import Markdown

from urr2rru import stiffness
from urr2rru.design import evaluate
from urr2rru.design import scaled
from urr2rru.design.indices import index_by_name
from urr2rru.figures import stiffness as figures_stiffness
from urr2rru.geometry import Design
from urr2rru.position import inverse_kinematics
from urr2rru.tables import frame_table

design = Design(l=l, e1=e1, e2=e2, H=H, joint_limit=float(np.radians(limit_deg)))
beta, gamma, z0 = np.radians(pose_deg[0]), np.radians(pose_deg[1]), pose_deg[2]
params = stiffness.default_parameters(design)
K = stiffness.stiffness_matrix(beta, gamma, z0, design, params, at="tip")
parts = stiffness.decoupled(K)
subsets = stiffness.subset_stiffness(beta, gamma, z0, design, params, at="tip")

# %% [markdown]
# ## The stiffness at one pose
#
# At the pose of the parameters cell, K of the tool tip D (rows and columns x, y, z, rx,
# ry, rz; N/mm, N, N mm/rad):

# %% tags=["hide-input"]
order = list(stiffness.ORDER)
scale = np.sqrt(np.outer(np.diag(K), np.diag(K)))      # round-off below 1e-12 of it shown as 0
frame_table(pd.DataFrame(np.where(np.abs(K) < 1e-12 * scale, 0.0, K),
                         index=pd.Index(order, name=""), columns=order), index=True)

# %% [markdown]
# Its translational stiffness (the tip under a pure force, free to turn: (C_tt)⁻¹ with
# C = K⁻¹) and rotational stiffness (under a pure moment), eigenvalues and directions, and
# how much stiffer the redundant machine is than each three-actuator subset (the fourth
# actuator released), along the same directions:

# %% tags=["hide-input"]
rows = []
for k in range(3):
    u = parts["translational_directions"][:, k]
    row = {"translational eigenvalue [N/mm]": parts["translational_values"][k],
           "direction": "(" + ", ".join(f"{x:+.2f}" for x in u) + ")"}
    for i, Ks in enumerate(subsets):
        row[f"× vs without {i + 1}"] = (u @ parts["translational"] @ u
                                        / (u @ stiffness.decoupled(Ks)["translational"] @ u))
    rows.append(row)
ratio_cols = [c for c in rows[0] if c.startswith("×")]
frame_table(pd.DataFrame(rows), digits={"translational eigenvalue [N/mm]": 1,
                                        **dict.fromkeys(ratio_cols, 3)})

# %% tags=["remove-input"]
rot = parts["rotational_values"]
weakest = max(rows[0][c] for c in ratio_cols)   # the weakest translational direction
Markdown(f"Rotational stiffness: {rot[0]:.3g}, {rot[1]:.3g}, {rot[2]:.3g} N mm/rad. The worst "
         f"compliance of the tip is {1e3 / parts['translational_values'][0]:.1f} µm/N. Along "
         f"the weakest direction the fourth actuator adds at most {100 * (weakest - 1):.1f} %: "
         "the links' bending, in series with every actuator, sets that stiffness; the "
         "redundancy pays off along the stiffer directions.")

# %% [markdown]
# **Checks** (the tests hold these over random poses; here at the pose): K symmetric and
# positive definite; with links 10⁶ times stiffer, MᵀKM (M the displacements of the tip
# for unit pose rates) tends to k_a AᵀA with A by finite differences of the inverse
# kinematics; the rigid-link limit has rank 3, singular in the three constrained
# directions.

# %% tags=["hide-input"]
M = stiffness.pose_rate_displacements(beta, gamma, z0, design, "tip")
stiff = stiffness.stiffness_matrix(beta, gamma, z0, design, params.scaled(1e6), at="tip")
h = 1e-6
A = np.stack([(inverse_kinematics(*(x + h * e), design).joint
               - inverse_kinematics(*(x - h * e), design).joint) / (2 * h * s)
              for x in [np.array([beta, gamma, z0])]
              for e, s in zip(np.diag([1.0, 1.0, l]), (1.0, 1.0, l))], -1)
expected = params.k_actuator * A.T @ A
scale = np.array([1.0, 1.0, l])
unit = np.array([1 / l] * 3 + [1.0] * 3)
rigid = stiffness.stiffness_matrix(beta, gamma, z0, design, params, at="tip", rigid_links=True)
asymmetry = np.abs(K - K.T).max() / np.abs(K).max()
limit_error = (np.linalg.norm((M.T @ stiff @ M - expected) * scale[:, None] * scale)
               / np.linalg.norm(expected * scale[:, None] * scale))
unit_free_rigid = rigid / unit[:, None] / unit
frame_table(pd.DataFrame([
    {"check": "K symmetric: relative asymmetry below 1e-9", "holds": asymmetry < 1e-9},
    {"check": "K positive definite (smallest / largest unit-free eigenvalue > 0)",
     "holds": bool(np.linalg.eigvalsh(K / unit[:, None] / unit)[0] > 0)},
    {"check": "links 10⁶ stiffer: MᵀKM = k_a AᵀA within 1e-3 (relative)",
     "holds": limit_error < 1e-3},
    {"check": "rigid links: K of rank 3",
     "holds": int(np.linalg.matrix_rank(unit_free_rigid,
                                        tol=1e-9 * np.abs(unit_free_rigid).max())) == 3},
]))

# %% [markdown]
# ## Accuracy at the pose
#
# Joint positions (each base joint B_i, platform joint A_i and both link lengths) within
# ±`joint_tol` and actuator errors within ±`actuator_tol`, uniform. Rigid links and equal
# actuators: the pose minimises the actuators' elastic energy,
# $\delta x = -(A^T K_a A)^{-1} A^T K_a (\partial\varphi/\partial p\,\delta p - \delta\theta)$, and the
# four actuators carry an internal torque
# $K_a(A\,\delta x + \partial\varphi/\partial p\,\delta p - \delta\theta)$ that a three-actuator
# machine would not have. The worst tool-tip
# error over the box of actuator errors is at one of its 16 vertices
# {cite:p}`cardou2010accuracy`; the Monte Carlo runs the linear model and the
# nonlinear energy minimum with the exact chord geometry.

# %% tags=["hide-input"]
acc = stiffness.accuracy(beta, gamma, z0, design, joint_tol, actuator_tol, samples, seed)
mc, geo = acc["monte_carlo"], acc["geometric"]
frame_table(pd.DataFrame([
    {"errors": f"actuators ±{actuator_tol:g}″: 16-vertex worst case", "max [µm]":
     1e3 * acc["vertex_bound_mm"], "p95 [µm]": np.nan, "mean [µm]": np.nan,
     "internal torque p95 [N mm]": np.nan},
    {"errors": f"actuators: Monte Carlo ({samples})", "max [µm]": 1e3 * mc["max_mm"],
     "p95 [µm]": 1e3 * mc["p95_mm"], "mean [µm]": 1e3 * mc["mean_mm"],
     "internal torque p95 [N mm]": mc["internal_torque_Nmm"]["p95"]},
    {"errors": f"and joints ±{joint_tol:g} mm: linear", "max [µm]": 1e3 * geo["linear"]["max_mm"],
     "p95 [µm]": 1e3 * geo["linear"]["p95_mm"], "mean [µm]": 1e3 * geo["linear"]["mean_mm"],
     "internal torque p95 [N mm]": geo["linear_internal_torque_Nmm"]["p95"]},
    {"errors": "and joints: nonlinear", "max [µm]": 1e3 * geo["nonlinear"]["max_mm"],
     "p95 [µm]": 1e3 * geo["nonlinear"]["p95_mm"], "mean [µm]": 1e3 * geo["nonlinear"]["mean_mm"],
     "internal torque p95 [N mm]": geo["nonlinear_internal_torque_Nmm"]["p95"]},
]), digits={"max [µm]": 2, "p95 [µm]": 2, "mean [µm]": 2, "internal torque p95 [N mm]": 0},
    missing_note="the worst case is one number, not a sample")

# %% tags=["remove-input"]
sub = np.array(acc["subset_vertex_bound_mm"])
four = acc["vertex_bound_mm"]
better = [str(i + 1) for i in range(4) if sub[i] > four]
worse = [str(i + 1) for i in range(4) if sub[i] <= four]
difference = geo["p95_relative_difference"]
shown = "less than 0.1" if difference < 1e-3 else f"{100 * difference:.1f}"
Markdown(f"Linear and nonlinear p95 differ by {shown} %: "
         "at these tolerances the first-order model is exact for practical purposes. The "
         "three-actuator subsets' worst cases from actuator errors are "
         + ", ".join(f"{1e3 * v:.1f}" for v in sub)
         + f" µm (without actuator 1 … 4) against {1e3 * four:.1f} µm for all four"
         + (f": better than the subsets without actuator {', '.join(better)}" if better else "")
         + (f", not better than those without {', '.join(worse)}" if worse else "")
         + ". The least-squares compromise of four actuators does not bound the worst case by "
         "the best three. The internal torque is a rigid-link figure: with the default links, "
         "whose bending compliance is in series with every actuator, much of the mismatch goes "
         "into the links.")

# %% [markdown]
# ## Maps over the workspace
#
# Over β and γ at the height of the parameters cell, inside the paper's workspace (reach,
# the singularity margin and the joint-angle limit, cones at both ends). The constrained-
# direction stiffness is that against the two constraint forces of the mechanism (along
# x1 through O, along Y through A3), which no actuator resists; the redundant-over-subset
# ratio compares the smallest translational stiffness with that of the best three-actuator
# subset; the joint-tolerance error is the exact worst case of each tip coordinate
# combined (an upper bound); the internal torque is the exact worst case over both boxes.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Stiffness and accuracy of the tool tip over β and γ inside the workspace at one height: the smallest translational stiffness, the stiffness against the constraint forces (links alone), the redundant machine's smallest stiffness over the best three-actuator subset's, the worst tip error from actuator errors (16 vertices) and from joint tolerances (bound), and the worst internal torque. Not a figure of the paper. Regenerate with `figure_maps(stiffness_maps(…))` of `urr2rru.figures.stiffness` (the call is this cell's source).", "name": "fig-stiffness-maps"}, "image": {"alt": "Six colour maps over beta and gamma of the small workspace patch at one height: the stiffnesses vary by a few per cent, highest at beta = 0; the redundant machine is about one per cent stiffer than its best subset; the tip errors from actuator errors are tens of micrometres and those from joint tolerances about a hundred; the internal torque is a few newton metres, smallest at the centre."}}
from urr2rru.figures import data as figure_data

axis = np.radians(np.arange(-map_half_range_deg, map_half_range_deg + map_step_deg / 2, map_step_deg))
maps = stiffness.stiffness_maps(axis, axis, map_z0, design, params, joint_tol, actuator_tol,
                                reading)
fig = figures_stiffness.figure_maps(maps)
figure_data.save(fig, "fig-stiffness-maps")

# %% tags=["remove-input"]
inside = maps["inside"]
Markdown(f"{int(inside.sum())} poses of the map lie in the workspace. Over them the smallest "
         f"translational stiffness ranges over {np.nanmin(maps['k_min']):.1f}–"
         f"{np.nanmax(maps['k_min']):.1f} N/mm, the worst tip error from actuator errors "
         f"over {np.nanmin(maps['actuator_error']):.1f}–{np.nanmax(maps['actuator_error']):.1f}"
         f" µm and from joint tolerances up to {np.nanmax(maps['joint_error']):.0f} µm; the "
         f"internal torque reaches {np.nanmax(maps['internal_torque']) / 1e3:.2f} N m.")

# %% [markdown]
# ## The scaling law
#
# Multiply every length and the link diameter by k, keep the material, and make the
# actuators k³ times stiffer (a geometrically similar drive): the translational stiffness
# grows as k, the rotational as k³, the coupling terms as k²; tool-tip errors from angular
# errors grow as k, from joint tolerances held in millimetres they stay. The defaults follow
# the law by themselves (d = 0.05 l, k_a ∝ l³). At the pose, for k = 2:

# %% tags=["hide-input"]
k = 2.0
d2 = stiffness.decoupled(stiffness.stiffness_matrix(beta, gamma, k * z0, scaled(design, k),
                                                    at="tip"))
frame_table(pd.DataFrame({
    "stiffness": ["translational (smallest)", "rotational (smallest)"],
    "design": [parts["translational_values"][0], parts["rotational_values"][0]],
    "every length × 2": [d2["translational_values"][0], d2["rotational_values"][0]],
    "ratio": [d2["translational_values"][0] / parts["translational_values"][0],
              d2["rotational_values"][0] / parts["rotational_values"][0]]}),
    digits={"ratio": 6})

# %% [markdown]
# ## On the index list
#
# Two indices on the design layer's index list (`urr2rru.design.INDICES`), so that
# `urr2rru design`, `urr2rru atlas` and the optimizer see them: the worst translational
# stiffness of the tool tip over W and the worst tool-tip error from actuator errors over W,
# each over an evenly strided sample of W's poses. For this design:

# %% tags=["hide-input"]
metrics = evaluate(design)
frame_table(pd.DataFrame([
    {"index": name, "units": index_by_name(name).units,
     "reading": r, "value": metrics[r].indices[name]}
    for name in ("stiffness_min", "accuracy_worst") for r in metrics]))

# %% [markdown]
# **A larger study.** The chapter's Monte Carlo is sized to run in seconds; the command
# line runs any size with a progress bar, e.g. a million samples at the pose:
# `urr2rru accuracy 8 -6 700 --samples 1000000 --json`. The test of linear against
# nonlinear p95 at 10⁴ samples: `URR2RRU_ACCURACY_SAMPLES=10000 .venv/bin/pytest
# tests/test_stiffness.py -k monte_carlo`.
