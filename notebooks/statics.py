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
# # What the fourth actuator buys: statics, preload and force capability
#
# The paper's mechanism is *redundantly actuated*: four actuated middle joints drive three
# degrees of freedom. The paper analyses its kinematics and never says what the fourth
# actuator is for (what redundancy can buy in general: {cite:t}`gosselin2018redundancy`).
# This chapter computes it, in forces, for the paper's design: the
# torques that hold a load (no longer unique), the least peak torque the redundancy allows
# against the best three-actuator machine, the internal preload, the force the actuators
# can hold in every direction, and the poses where a three-actuator machine is singular
# but the four-actuator one is not.
#
# **The model** (`urr2rru.statics`). A = dφ/dx is the Jacobian of the four actuated
# middle-joint angles φ over the pose x = (β, γ, z0) (`actuated_joint_jacobian`, the
# velocity chapter). By virtual work the torques τ [N mm] hold the generalized force f
# when Aᵀτ = f, with f = J_Dᵀ F (+ the angular part of a moment), F [N] the force the
# platform exerts at the tool tip D on what it holds (holding a payload of mass m: F =
# (0, 0, −m g), Z points down). Everything follows from the four 3 × 3 minors d_m of A
# (the determinant of the three-actuator subset that leaves actuator m passive):
#
# - the null vector n of Aᵀ, along (d₂₃₄, −d₁₃₄, d₁₂₄, −d₁₂₃) (the sign rule: along these
#   signed minors, continuous over the poses); adding λn changes no force: the preload
#   (the internal preload of {cite:t}`muller2005preload`);
# - the least-norm torques τ₂ = A(AᵀA)⁻¹f; every solution is τ₂ + λn, each subset's at
#   the λ that zeroes its passive actuator;
# - the least-peak torques τ∞ minimise max|τ₂ + λn| over λ, exactly: the minimum of a
#   convex piecewise-linear function is at one of its twelve breakpoints;
# - with |τ_i| ≤ τ_max the generalized forces held form a zonotope with generators the
#   rows of A and facet normals a_i × a_j; the largest force held in every direction at
#   D (the *isotropic capability*) is its inradius in force space, and along the load
#   the largest multiple t with t·f held is τ_max / max|τ∞|.
#
# Each is tested against an independent computation (finite differences, least squares,
# `scipy.optimize.linprog`, the torque box's 16 vertices); `urr2rru statics β γ z0
# --json` prints all of it at one pose.

# %% tags=["parameters"]
# The design [mm, deg] and the chapter's load, limits and grids (papermill parameters).
l, e1, e2, H, limit_deg = 400.0, 250.0, 400.0, 50.0, 50.0
payload_kg = 10.0        # held at the tool tip against gravity
tau_max = 50e3           # torque limit of every actuator [N mm] (50 N m)
preload_min = 1e3        # least torque of a preloaded actuator [N mm] (1 N m)
step_deg, step_mm = 2.0, 8.0          # the maps' grid over eq 37's box
map_heights = (650.0, 700.0, 750.0)   # z0 of the maps [mm] (the workspace's heights)
wide_deg, wide_step_deg = 84.0, 2.0   # the subsets' map: |beta|, |gamma| <= wide_deg
subset_heights = (300.0, 450.0, 550.0)  # its z0 [mm] (within §5's box, 250-650 mm)
singular_below = 0.05    # a subset counts as nearly singular below this sigma_min

# %% tags=["hide-input"]
import numpy as np
import pandas as pd
from IPython.display import Markdown
from IPython.display import display

from urr2rru import statics as st
from urr2rru.figures import statics as figures_statics
from urr2rru.geometry import PAPER_DESIGN
from urr2rru.geometry import Design
from urr2rru.grid import pose_axes
from urr2rru.position.examples import table1_analysis
from urr2rru.tables import frame_table
from urr2rru.workspace import eq37_box

design = Design(l=l, e1=e1, e2=e2, H=H, joint_limit=float(np.radians(limit_deg)))
force = st.payload_force(payload_kg)
options = {"design": design, "tau_max": tau_max}
display(Markdown(
    f"Design: l = {l:g}, e1 = {e1:g}, e2 = {e2:g}, H = {H:g} mm, θ_Timax = {limit_deg:g}°. "
    f"Load: a {payload_kg:g} kg payload held at the tool tip, F = (0, 0, {force[2]:.2f}) N. "
    f"Torque limit τ_max = {tau_max / 1e3:g} N m per actuator; preload: every actuator at "
    f"least {preload_min / 1e3:g} N m, all in one sense."))

# %% [markdown]
# ## At the paper's Table 1 poses
#
# The poses that reproduce Table 1's four printed input sets (the position chapter finds
# them at the paper's design; they stay the paper's poses if the design above is changed),
# holding the payload: the least-norm and least-peak torques of the four actuators beside
# the torques each three-actuator subset needs alone.

# %% tags=["hide-input"]
rows = table1_analysis(PAPER_DESIGN)
poses = np.array([[s.beta, s.gamma, s.z0] for _, _, sols in rows for s in sols[:1]])
names = [f"Table 1 row {k}" for k, _, sols in rows if sols]
display(frame_table(pd.DataFrame({
    "pose": names, "β [°]": np.degrees(poses[:, 0]), "γ [°]": np.degrees(poses[:, 1]),
    "z0 [mm]": poses[:, 2]}), digits=2))
figures_statics.pose_torque_table(poses, names, force, **options)

# %% tags=["hide-input"]
at_poses = st.statics(poses[:, 0], poses[:, 1], poses[:, 2], force, **options,
                      preload_min=preload_min, on_unreachable="nan")
figures_statics.pose_summary_table(poses, names, force, **options, preload_min=preload_min)

# %% tags=["hide-input"]
ratio = at_poses.peak_ratio
one_sign = np.abs(np.sign(at_poses.tau_min_norm).sum(-1)) == 4
display(Markdown(
    f"At these poses the redundant machine's peak torque is {ratio.min():.2f}–"
    f"{ratio.max():.2f} of the best three-actuator subset's: the fourth actuator takes "
    f"{100 * (1 - ratio.max()):.0f}–{100 * (1 - ratio.min()):.0f} % off the most loaded "
    "actuator. The least-norm torques are not the least-peak ones: an equal-stiffness "
    "position control realises τ₂, and its peak is "
    + ", ".join(f"{np.max(np.abs(a)) / np.max(np.abs(b)):.2f}" for a, b in
                zip(at_poses.tau_min_norm, at_poses.tau_min_max))
    + " times τ∞'s. "
    + (f"At {int(np.sum(one_sign))} of the {len(names)} poses the payload loads every "
       "actuator in the same sense (τ₂ of one sign); preload is feasible at "
       f"{int(np.sum(at_poses.preload_feasible))} of the {len(names)}.")))

# %% [markdown]
# ## Over the workspace
#
# The same payload at every pose of eq 37's box on a grid; the workspace W (every branch
# within reach, away from the stretched branch, every joint angle within θ_Timax, cones at
# both ends) is outlined on each map; grey poses cannot be assembled, and the dashed red
# line is where a branch is stretched (the inverse singularity of §5, eqs 31–34).

# %% tags=["hide-input"]
box = eq37_box(design)
maps = st.statics_maps(*pose_axes(box, np.radians(step_deg), step_mm), force, design=design,
                       tau_max=tau_max, preload_min=preload_min)
summary = st.workspace_summary(maps, singular_below)
display(frame_table(pd.DataFrame([
    ("poses of W on the grid", summary["poses"]),
    ("peak torque ratio, worst over W", summary["peak_ratio_worst"]),
    ("peak torque ratio, median over W", summary["peak_ratio_median"]),
    ("peak torque ratio, best over W", summary["peak_ratio_best"]),
    ("isotropic capability, worst over W [N]", summary["isotropic_worst_N"]),
    ("isotropic capability of the best subset, worst over W [N]",
     summary["isotropic_best_subset_worst_N"]),
    ("isotropic capability gain (four / best three), median over W",
     summary["isotropic_gain_median"]),
    ("share of W where preload is feasible", summary["preload_feasible_share"]),
    (f"share of W with a subset σ_min < {singular_below:g} (A's not)",
     summary["subset_near_singular_share"]),
    ("σ_min of A diag(1, 1, l), worst over W", summary["sigma_full_worst"]),
], columns=["over the workspace", "value"]).assign(value=lambda f: [
    f"{v:.0f}" if k == 0 else f"{v:.3f}" for k, v in enumerate(f["value"])])))

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The least peak torque of the four actuators over that of the best three-actuator subset, for the payload at the tool tip, over β and γ at three heights (1 is no saving; 0.5 halves the peak). The black outline is the workspace W, grey poses cannot be assembled, the dashed red line is a stretched branch (§5's inverse singularity). Not a figure of the paper. Regenerate with `statics_map(maps, 'peak_ratio', …)` of `urr2rru.figures.statics`.", "name": "fig-statics-peak-ratio"}, "image": {"alt": "Three colour maps over gamma (horizontal) and beta (vertical): the ratio is 0.5 at the centre, beta = gamma = 0, and rises towards 1 in bands at larger |beta| and in the corners; the workspace outline is a small region around the centre at each height, and the grey unreachable border closes in with the height."}}
from urr2rru.figures import data as figure_data

fig = figures_statics.statics_map(maps, "peak_ratio", map_heights,
                                  title="Peak torque: four actuators / the best three")
figure_data.save(fig, "fig-statics-peak-ratio")

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The isotropic force capability at the tool tip: the largest force the four actuators hold in every direction with |τ_i| ≤ τ_max, over β and γ at three heights; outlines and loci as in the previous figure. Not a figure of the paper. Regenerate with `statics_map(maps, 'isotropic', …)` of `urr2rru.figures.statics`.", "name": "fig-statics-isotropic"}, "image": {"alt": "Three colour maps over gamma and beta at the same heights: the capability is lowest along beta = 0 and grows with |beta| and with the height."}}
fig = figures_statics.statics_map(maps, "isotropic", map_heights,
                                  title="Isotropic force capability at the tool tip")
figure_data.save(fig, "fig-statics-isotropic")

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Where a preload is feasible: some internal force λn loads every actuator at least 1 N m (by default) in one sense with the payload held and |τ_i| ≤ τ_max. Not a figure of the paper. Regenerate with `statics_map(maps, 'preload', …)` of `urr2rru.figures.statics`.", "name": "fig-statics-preload"}, "image": {"alt": "Three two-colour maps over gamma and beta marking the poses where the preload is feasible and where it is not."}}
fig = figures_statics.statics_map(maps, "preload", map_heights,
                                  title="Preload feasible (every actuator loaded one way)")
figure_data.save(fig, "fig-statics-preload")

# %% [markdown]
# ## The singularities one actuator more removes
#
# Inside W no three-actuator subset comes near a singularity; they lie beyond it, where
# the platform tilts far. On a wider grid of tilts (|β|, |γ| up to the value in the
# parameters cell) at heights of §5's search box, the loci where each subset's minor
# vanishes (n_m = 0: the three remaining actuators cannot hold a general load) are drawn
# over the four-actuator σ_min, which stays away from zero there.

# %% tags=["hide-input"]
wide = np.radians(np.arange(-wide_deg, wide_deg + wide_step_deg / 2, wide_step_deg))
wide_maps = st.statics_maps(wide, wide, np.asarray(subset_heights), force, design=design,
                            tau_max=tau_max, preload_min=preload_min)

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The singularities the fourth actuator removes: σ_min of the four-actuator A diag(1, 1, l) in colour over β and γ at three heights of §5's box, and in four colours the loci where a three-actuator subset is singular (its minor is zero, n_m = 0). On those lines a three-actuator machine loses control of the platform; the redundant one does not. Dotted white: the paper's forward-singular surface z0 = w*·cos β (§5, its inputs' self-motion), where it crosses the height. Not a figure of the paper. Regenerate with `statics_map(maps, 'subsets', …)` of `urr2rru.figures.statics`.", "name": "fig-statics-subsets"}, "image": {"alt": "Three colour maps over gamma and beta of the four-actuator sigma_min, away from zero wherever the mechanism can be assembled, crossed by coloured lines where a three-actuator subset is singular, at large tilts towards the borders of the reachable region."}}
fig = figures_statics.statics_map(wide_maps, "subsets", subset_heights,
                                  title="Singular three-actuator subsets over A's σ_min")
figure_data.save(fig, "fig-statics-subsets")

# %% tags=["hide-input"]
s = wide_maps.result
reach_ok = np.isfinite(s.sigma_full)
sub_min = np.nanmin(np.where(reach_ok[..., None], s.sigma_subsets, np.nan), axis=(0, 1, 2))
near = (np.min(s.sigma_subsets, -1) < singular_below) & (s.sigma_full >= singular_below)
box_s = maps.result
inside = maps.workspace
display(Markdown(
    f"On this grid the four-actuator σ_min never falls below {np.nanmin(s.sigma_full):.2f}, "
    "while the subsets' smallest values are "
    + ", ".join(f"{k}: {v:.3f}" for k, v in zip(st.SUBSETS, sub_min))
    + f"; {100 * near.sum() / max(reach_ok.sum(), 1):.1f} % of its reachable poses have a "
    f"subset below {singular_below:g} and A above it. Inside W the smallest subset σ_min is "
    + (f"{np.nanmin(box_s.sigma_subsets[inside]):.2f}" if inside.any() else "— (W is empty)")
    + ": the paper's workspace keeps away from the subsets' singularities."))

# %% [markdown]
# ## Reading it

# %% tags=["hide-input"]
finite = np.isfinite(box_s.n).all(-1)
patterns, counts = np.unique(np.sign(box_s.n[finite]), axis=0, return_counts=True)
shown = "; ".join(f"({', '.join('+' if v > 0 else '−' if v < 0 else '0' for v in p)}) at "
                  f"{100 * c / finite.sum():.0f} %" for p, c in zip(patterns, counts))
mixed = bool(patterns.shape[0]) and bool((np.abs(patterns.sum(-1)) < 4).all())
z_centre = float(np.mean(box["z0"]))
centre = st.statics(0.0, 0.0, z_centre, force, **options)
idle = [int(np.sum(np.abs(t) < 1e-9 * np.max(np.abs(t)))) - 1 for t in centre.tau_subsets]
display(Markdown(
    "- **Preload needs the load's help.** The signs of the null vector n over the reachable "
    f"poses of eq 37's box: {shown}. "
    + ("With mixed signs no internal force alone loads all four actuators one way: a "
       "preload in Müller's sense exists only where the load itself biases the torques, "
       if mixed else
       "Where n has one sign an internal force alone preloads every actuator; ")
    + f"and with the payload it exists on {100 * summary['preload_feasible_share']:.0f} % "
    "of W.\n"
    f"- **At the centre.** At β = γ = 0 (z0 = {z_centre:.0f} mm) the peak-torque ratio is "
    f"{float(centre.peak_ratio):.3f}; τ∞ is "
    + ", ".join(f"{t / 1e3:.2f}" for t in centre.tau_min_max)
    + " N m, and the subsets " + ", ".join(st.SUBSETS) + " leave, besides their passive "
    "actuator, " + ", ".join(str(k) for k in idle) + " more actuators idle.\n"
    "- **The larger study** reruns this chapter on a finer grid with papermill: "
    "`papermill notebooks/statics.ipynb /tmp/statics.ipynb -p step_deg 1 -p step_mm 2`."))
