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
# # Simulate it: the mechanism in MuJoCo
#
# The paper's analysis ends at the kinematics; a robotics user wants the machine in a
# simulator. `urr2rru export --mjcf` writes a [MuJoCo](https://mujoco.org)
# {cite:p}`todorov2012mujoco` model of any
# design, assembled at a pose, with the four loops closed and the package's angle
# conventions on its hinges: the XML is written with the standard library, and MuJoCo
# (`pip install 'urr2rru[sim]'`) is only needed to load it. This chapter loads the model,
# holds it to the package by MuJoCo's own kinematics (the closure rows, Newton steps on
# MuJoCo's residuals, the Jacobian from its constraint Jacobians), measures what MuJoCo's
# soft constraints leave of the pose under gravity, draws the model and states the
# conventions.
#
# **The model.** Four chains from the world (the base) and the platform a free body:
# branches 1, 2 are U-R-R (the U at B_i as two hinges, the base-fixed axis −Y and the
# cross axis u), branches 3, 4 R-R-U (the U at A_i: Y, then the platform's u), the reading
# of §1 of the mobility chapter. Each chain ends in a body welded to the platform (a `weld`
# with an explicit `relpose`: A_i in the platform frame), so each loop is closed by one
# weld. The four elbows are held by joint equalities (`elbow1_lock` …) or driven by
# position actuators (`elbow1_servo` …), switchable at run time. Frame O-XYZ with Z down,
# so gravity is +9.81 m/s² along Z; metres (the package's millimetres × 10⁻³); links are
# capsules of the clearance model's diameter (0.05 l), steel; contacts off.

# %% tags=["parameters"]
l, e1, e2, H, limit_deg = 400.0, 250.0, 400.0, 50.0, 50.0  # the design [mm, deg]
pose_deg = (10.0, -15.0, 560.0)  # the pose the model is assembled at: beta, gamma [deg], z0 [mm]
modes = ("out", "out", "out", "out")  # the assembly mode of each branch
offset_mm, offset_deg = 3.0, 3.0  # how far the Newton start is moved off the assembly
settle_s = 0.5  # simulated time under gravity [s] for the soft-constraint errors
seed = 30

# %% tags=["hide-input"]
import ctypes.util
import os

if ctypes.util.find_library("EGL"):  # MuJoCo's offscreen renderer, headless
    os.environ.setdefault("MUJOCO_GL", "egl")

import numpy as np
import pandas as pd
from IPython.display import Markdown
from IPython.display import display

from urr2rru import Design
from urr2rru import forward_kinematics
from urr2rru import inverse_kinematics
from urr2rru.export import mjcf
from urr2rru.export import simulation
from urr2rru.figures.export import figure_model
from urr2rru.formatting import format_small
from urr2rru.geometry import tool_tip
from urr2rru.tables import frame_table
from urr2rru.velocity import actuated_joint_jacobian
from urr2rru.velocity import scale_columns

design = Design(l=l, e1=e1, e2=e2, H=H, joint_limit=np.radians(limit_deg))
pose = (np.radians(pose_deg[0]), np.radians(pose_deg[1]), pose_deg[2])
xml = mjcf.mjcf_model(design, pose, modes)
model, data = simulation.load_model(xml)
mujoco = simulation.import_mujoco()
display(Markdown(
    f"`urr2rru export --mjcf --pose {pose_deg[0]:g} {pose_deg[1]:g} {pose_deg[2]:g} --modes "
    f"{','.join(modes)} --l {l:g} --e1 {e1:g} --e2 {e2:g} --H {H:g}` writes "
    f"{len(xml.splitlines())} lines of XML; MuJoCo {mujoco.__version__} loads it: "
    f"nq = {model.nq}, nv = {model.nv} (16 hinges and the free platform), {model.neq} "
    f"equality constraints, {model.nu} actuators."))

# %% [markdown]
# ## The loops closed, counted by MuJoCo
#
# At the keyframe `pose` (the assembled pose, also the model's reference configuration),
# MuJoCo's own residuals of the four welds and the rank of their rows in its constraint
# Jacobian (made dimensionless with l, so that rank is decided at round-off for any
# scale):

# %% tags=["hide-input"]
J, _, _ = simulation.dimensionless_rows(model, data)
J_locked, _, _ = simulation.dimensionless_rows(model, data, mjcf.WELDS + mjcf.ELBOW_LOCKS)


def rank(matrix):
    sv = np.linalg.svd(matrix, compute_uv=False)
    return int(np.sum(sv > 1e-9 * sv[0]))


sol = inverse_kinematics(*pose, design, modes)
tip = simulation.site_mm(model, data, "tool_tip")
frame_table(pd.DataFrame([
    {"quantity": "largest weld residual at the keyframe (m, quaternion)",
     "value": format_small(simulation.closure_residual(model, data), 1e-12)},
    {"quantity": "closure rows (4 welds × 6), their rank, nv − rank",
     "value": f"{J.shape[0]}, {rank(J)}, {model.nv - rank(J)}"},
    {"quantity": "with the 4 elbow locks: rows, rank, nv − rank",
     "value": f"{J_locked.shape[0]}, {rank(J_locked)}, {model.nv - rank(J_locked)}"},
    {"quantity": "tool-tip site − ik's tool tip D (mm)",
     "value": format_small(np.abs(tip - tool_tip(design, *pose)).max(), 1e-12)},
]))

# %% [markdown]
# Three degrees of freedom (β, γ, z0) with the elbows free, none with them locked: the
# four locks add four rows but raise the rank by three, the redundant actuation as one
# dependent row.
#
# ## Lock the elbows at ik's angles and recover the pose
#
# The elbows are locked at the angles `ik` returns for the pose (`joint_deg`, in the
# model's hinge convention below), every joint and the platform moved a few millimetres
# and degrees off, and the model closed again by Gauss–Newton steps on MuJoCo's residuals
# (`efc_pos`, `efc_J`, integrated with `mj_integratePos`). The pose it ends at, against
# the forward kinematics of ik's inputs:

# %% tags=["hide-input"]
simulation.lock_elbows(model, data, sol.joint)
simulation.perturb(model, data, np.random.default_rng(seed), mm=offset_mm, deg=offset_deg)
start = simulation.platform_pose(model, data)[:3]
start_residual = simulation.closure_residual(model, data)
residual, iterations = simulation.newton_assemble(model, data)
recovered = simulation.platform_pose(model, data)[:3]
fk = forward_kinematics(sol.theta, design)
best = min(fk, key=lambda s: abs(s.beta - recovered[0]) + abs(s.gamma - recovered[1])
           + abs(s.z0 - recovered[2]) / design.l)
J_mujoco = scale_columns(simulation.actuated_joint_jacobian_mujoco(model, data), design.l)
J_package = scale_columns(actuated_joint_jacobian(*pose, design, modes), design.l)
frame_table(pd.DataFrame([
    {"": "start", "β (deg)": np.degrees(start[0]), "γ (deg)": np.degrees(start[1]),
     "z0 (mm)": start[2], "largest residual": format_small(start_residual)},
    {"": f"after {iterations} Newton steps", "β (deg)": np.degrees(recovered[0]),
     "γ (deg)": np.degrees(recovered[1]), "z0 (mm)": recovered[2],
     "largest residual": format_small(residual, 1e-15)},
    {"": "fk of ik's inputs", "β (deg)": np.degrees(best.beta),
     "γ (deg)": np.degrees(best.gamma), "z0 (mm)": best.z0, "largest residual": None},
]), digits=6, missing_note="fk's residual is in its inputs, not MuJoCo's units.")

# %% tags=["hide-input"]
display(Markdown(
    f"The recovered pose differs from fk's by {format_small(abs(recovered[0] - best.beta), 1e-12)} "
    f"rad in β, {format_small(abs(recovered[1] - best.gamma), 1e-12)} rad in γ and "
    f"{format_small(abs(recovered[2] - best.z0), 1e-9)} mm in z0. The actuated-joint "
    "Jacobian dφ/d(β, γ, z0) read from MuJoCo's weld Jacobian (its null space: the "
    "mechanism's velocities) differs from the package's `actuated_joint_jacobian` by "
    f"{format_small(np.abs(J_mujoco - J_package).max(), 1e-12)} (dimensionless, z0 in units "
    "of l). `tests/test_export_mjcf.py` holds all of this at random poses of all 16 modes "
    "and four designs."))

# %% [markdown]
# ## MuJoCo's soft constraints: the settings and their error
#
# MuJoCo's constraints are soft: under a load a weld gives, by about (1 − d)·τ² times
# the accelerations it resists (d the impedance of `solimp`, τ the time constant of
# `solref`). With the elbows locked, the model starts at rest at the assembled pose and
# gravity acts for the time of the parameters cell; the pose it settles at, against the
# assembled pose, for MuJoCo's defaults, for a hand-tuned set, and for what the export
# writes (`urr2rru.export.mjcf.SOLVER`):

# %% tags=["hide-input"]
SETTINGS = {
    "MuJoCo's default solref, solimp, 2 ms step, no damping": dict(timestep=2e-3, solref=(0.02, 1.0), solimp=(0.9, 0.95, 0.001), damping=0.0),
    "hand-tuned (solref 2 ms, d 0.99/0.999)": dict(timestep=2e-4, solref=(0.002, 1.0), solimp=(0.99, 0.999, 0.001), damping=0.5),
    "the export's settings": dict(timestep=mjcf.SOLVER["timestep"], solref=mjcf.SOLVER["solref"],
                                  solimp=mjcf.SOLVER["solimp"][:3], damping=mjcf.SOLVER["damping"]),
}


def settled(settings, elbows="locked"):
    """The pose error and the largest speed after settle_s of gravity."""
    m, d = simulation.load_model(mjcf.mjcf_model(design, pose, modes, elbows=elbows))
    m.opt.timestep = settings["timestep"]
    m.eq_solref[:] = settings["solref"]
    m.eq_solimp[:, :3] = settings["solimp"]
    m.dof_damping[6:] = mjcf.scaled_damping(settings["damping"], design)
    simulation.settle(m, d, settle_s)
    b, g, z, _ = simulation.platform_pose(m, d)
    return {"Δβ (deg)": np.degrees(b - pose[0]), "Δγ (deg)": np.degrees(g - pose[1]),
            "Δz0 (mm)": z - pose[2],
            "Δ tool tip (mm)": np.linalg.norm(simulation.site_mm(m, d, "tool_tip")
                                              - tool_tip(design, *pose)),
            "largest speed (rad/s, m/s)": np.abs(d.qvel).max()}


rows = [{"settings": name, **settled(s)} for name, s in SETTINGS.items()]
rows.append({"settings": "the export's, elbows on the servos (kp "
             f"{mjcf.scaled_servo_kp(mjcf.SOLVER['servo_kp'], design):.3g} N m/rad)",
             **settled(SETTINGS["the export's settings"], elbows="servo")})
soft = pd.DataFrame(rows)
frame_table(soft.assign(**{k: [f"{v:.2g}".replace("-", "−") for v in soft[k]]
                           for k in soft.columns[1:]}))

# %% tags=["hide-input"]
export_row = soft.iloc[2]
display(Markdown(
    f"With the export's settings the platform settles {abs(export_row['Δβ (deg)']):.1e}° "
    f"from the assembled β and {abs(export_row['Δz0 (mm)']):.1e} mm from its z0 "
    f"(the stated bound, `SOFT_ERROR`: {mjcf.SOFT_ERROR['deg']:g}° and "
    f"{mjcf.SOFT_ERROR['mm']:g} mm, "
    "held by a test at the paper's design); MuJoCo's defaults leave "
    f"{abs(soft.iloc[0]['Δβ (deg)']):.2g}° and {abs(soft.iloc[0]['Δz0 (mm)']):.2g} mm"
    + (f", and the model is still moving after {settle_s:g} s. "
       if soft.iloc[0]["largest speed (rad/s, m/s)"] > 1e-3 else ". ") +
    "The servos add their own compliance (the gravity moment over kp). For the exact "
    "pose, use Newton steps on the residuals as above, not the dynamics."))

# %% [markdown]
# ## The model, drawn

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The exported MuJoCo model at the pose of the parameters cell, after the Newton steps above (elbows locked at ik's angles): capsule links, the base square (grey), the platform (blue), the elbows (red spheres) and the tool tip (yellow site). Drawn by MuJoCo's offscreen renderer where the machine has an OpenGL context (EGL), else by the package from MuJoCo's platform pose and sites. Not a figure of the paper. Regenerate with `figure_model(…)` of `urr2rru.figures.export` (the call is this cell's source).", "name": "fig-simulate-model"}, "image": {"alt": "The mechanism seen from above and to the side with the platform hanging below the square base: four two-link branches of grey capsules with red joint spheres connect the base corners to the blue platform square."}}
from urr2rru.figures import data as figure_data

fig, drawn_by = figure_model(model, data, design, modes)
figure_data.save(fig, "fig-simulate-model")

# %% tags=["hide-input"]
display(Markdown("Drawn by " + ("MuJoCo's offscreen renderer (EGL)." if drawn_by == "mujoco"
                                else "the package (no OpenGL context for MuJoCo here).")))

# %% [markdown]
# ## The conventions: what each angle is measured about
#
# Every hinge of the model has its `ref` at its angle at the assembled pose and its axis
# along the axis that angle is measured about, so its `qpos` is the package's angle in
# radians at every configuration. An angle t about the axis a from the zero direction z
# points along cos t·z + sin t·(a × z): a link angle grows as the link turns down (+Z).
# u = (cos β, 0, −sin β) is the platform's u axis and the normal of the planes of
# branches 1, 2; v its v axis; a site pair X→Y is the direction from site X to site Y.
# `ik --help` and `fk --help` print the same table (the first three rows of each branch);
# `tests/test_export_mjcf.py` measures every row on the model moved by MuJoCo and
# compares it with ik's value and the hinge.

# %% tags=["hide-input"]
frame_table(pd.DataFrame(mjcf.conventions_table()))

# %% tags=["hide-input"]
q = simulation.hinge_qpos(model, data)
check = max(abs(float(np.angle(np.exp(1j * (q[c.hinge] - {"theta": sol.theta, "proximal": sol.proximal, "joint": sol.joint, "base_u": sol.base_u}[c.output][c.branch - 1])))))
            for c in mjcf.CONVENTIONS if c.hinge and c.output)
display(Markdown(
    f"At this pose the elbow angles `joint_deg` read {', '.join(f'{v:.1f}°' for v in np.degrees(sol.joint))}"
    f" (modes {','.join(modes)}); the hinges of the recovered model equal ik's proximal, joint and base "
    f"angles to {format_small(check, 1e-12)} rad."))

# %% [markdown]
# ## Use it
#
# ```bash
# urr2rru export --mjcf --pose 10 -15 560 -o mechanism.xml     # stdout without -o
# urr2rru export --mjcf --elbows servo --e1 200 -o servo.xml   # the servos hold the elbows
# python -m mujoco.viewer --mjcf=mechanism.xml                 # where there is a display
# ```
#
# ```python
# import mujoco
# m = mujoco.MjModel.from_xml_path("mechanism.xml"); d = mujoco.MjData(m)
# mujoco.mj_resetDataKeyframe(m, d, 0)                 # the assembled pose
# k = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_EQUALITY, "elbow1_lock")
# d.eq_active[k] = 0                                    # release elbow 1's lock
# m.opt.disableactuator = 0                             # enable the servos (group 1)
# d.ctrl[:] = target_phi                                # elbow angles [rad], ik's joint_deg
# ```
#
# The helpers of this chapter are in `urr2rru.export.simulation` (Newton steps on MuJoCo's
# residuals, the platform's pose, the Jacobian from the constraint rows); the larger
# study is `pytest tests/test_export_mjcf.py` (all 16 modes, four designs, the corners of
# the design domain).
