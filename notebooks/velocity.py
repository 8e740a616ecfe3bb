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
# # Velocity analysis (§4): T, G and the Jacobian J = T⁻¹G (eqs 29–30)
#
# Section 4 of the paper differentiates the loop equations 21–24 and writes the
# result as T·θ̇ = G·[β̇ γ̇ ż0]ᵀ (eq 29), with T a 4×4 diagonal matrix and G a
# 4×3 matrix whose entries it prints, then J = T⁻¹G (eq 30).
#
# This chapter differentiates the derived loop equations with sympy, generates
# fast numeric functions from them, compares every printed entry (as printed,
# with its indices) with the derivation, and validates J against finite
# differences of the inverse kinematics. It then asks what the inputs are:
# θ13 … θ42 are absolute angles of the distal links, while the actuated middle
# revolutes turn by the *relative* angle between the two links of a branch.
#
# ```{what-holds}
# At the paper's design: every printed entry T11 … T44 and G11 … G43 (with
# the a_i, c_i printed under eq 19, a4 included), up to a common factor −½ that
# cancels in J. **What does not:** the layout of G (G42 printed where G43
# belongs), and the reading of θ13 … as the drive parameters: J is not the
# Jacobian of the actuated joints.
# ```
#
# The design under study, its random and evidence poses are the parameters cell's
# (change them and rerun, README "Rerun a chapter"); the printed entries are formulas in
# the pose, the joint angles and the dimensions, evaluated for the design under study.

# %% tags=["parameters"]
# The design under study (default: the paper's, urr2rru.paper.mechanism.DIMENSIONS_PRINTED)
l = 400.0  # link length [mm]
e1 = 250.0  # platform half-diagonal [mm]
e2 = 400.0  # base half-diagonal [mm]
H = 50.0  # tool length [mm]
limit_deg = 50.0  # joint-angle limit θ_Timax [deg]
# Random poses: z0 between these multiples of l, |β|, |γ| ≤ 0.5 rad, kept where every
# chord is below this share of its full stretch 2l
sample_z0_over_l = (1.0, 1.625)
reach_limit = 0.97
# The evidence pose of the table of J (β [deg], γ [deg], z0 [mm])
pose_deg = (8.0, -12.0, 480.0)
# The sweep of the figure: β over ± this [deg], at γ [deg] and z0 [mm]
sweep_beta_deg = 40.0
sweep_gamma_deg = 10.0
sweep_z0_mm = 400.0

# %% tags=["hide-input"]
import numpy as np
import pandas as pd
import sympy as sp
from IPython.display import Markdown
from IPython.display import display

from urr2rru.errata import render as errata_render
from urr2rru.figures import velocity as figures_velocity
from urr2rru.formatting import chapter_design
from urr2rru.formatting import design_banner
from urr2rru.formatting import format_small
from urr2rru.formatting import pose_text
from urr2rru.geometry import paper_symbols
from urr2rru.geometry import tool_tip
from urr2rru.paper import position as paper_position
from urr2rru.paper import velocity as paper_velocity
from urr2rru.position import inverse_kinematics
from urr2rru.symbolic import seed_sympy
from urr2rru.symbolic import velocity_matrices_lambdified
from urr2rru.symbolic import velocity_matrices_symbolic
from urr2rru.tables import frame_table
from urr2rru.tables import math
from urr2rru.velocity import tool_tip_jacobian
from urr2rru.velocity import velocity_matrices

seed_sympy()  # this chapter calls sympy itself
design = chapter_design(l, e1, e2, H, limit_deg)
display(Markdown(design_banner(design)))


def show_errata(ids):
    """This chapter's entries of the errata registry."""
    display(Markdown(errata_render.markdown(ids=ids)))


rng = np.random.default_rng(29)
beta = rng.uniform(-0.5, 0.5, 400)
gamma = rng.uniform(-0.5, 0.5, 400)
z0 = rng.uniform(*sample_z0_over_l, 400) * design.l
reachable = (velocity_matrices(beta, gamma, z0, design, on_unreachable="nan").reach.max(-1)
             < reach_limit)
beta, gamma, z0 = beta[reachable], gamma[reachable], z0[reachable]
display(Markdown(f"{beta.size} random reachable poses (seed 29) are used below."))

# %% [markdown]
# ## 4.1 T and G, derived
#
# With F_i the left-hand side of the derived loop equation of branch i
# (`symbolic.branch_loop_equations()`: branch 4 there is written with eq 16's
# a4 and the term (a4 + l cθ42)², which as a function of the pose is the
# corrected reading of eq 24), the total differential is
# ∂F_i/∂θ_i θ̇_i + ∂F_i/∂x ẋ = 0. The package defines T = −½∂F/∂θ and
# G = ½∂F/∂x, the scale of the printed entries (see below). Branch 1, derived:

# %% tags=["hide-input"]
T_sym, G_sym = velocity_matrices_symbolic()
display(Markdown("$T_{11} = " + sp.latex(sp.simplify(T_sym[0])) + "$"))
display(Markdown("$G_{1\\cdot} = " + sp.latex(G_sym.row(0).applyfunc(sp.factor)) + "$"))

# %% [markdown]
# The package evaluates T and G with hand-written vectorized formulas
# (`velocity.velocity_matrices`: T_ii = σ_i s_i r_i q_i/2, G_i = p_i·∂c_i/∂x,
# with r_i the chord length, q_i = √(4l² − r_i²), p_i the proximal link); the
# sympy expressions are lambdified once and agree with them:

# %% tags=["hide-input"]
m = velocity_matrices(beta, gamma, z0, design)
T_lam, G_lam = velocity_matrices_lambdified()(beta, gamma, z0, m.theta, design)
frame_table(pd.DataFrame({
    "quantity": ["T (4 entries)", "G (12 entries)"],
    "max |hand − sympy| / max |sympy|": [
        format_small(np.abs(m.T - T_lam).max() / np.abs(T_lam).max(), 1e-12),
        format_small(np.abs(m.G - G_lam).max() / np.abs(G_lam).max(), 1e-12)],
}))

# %% [markdown]
# ## 4.2 Every printed entry against the derivation
#
# The printed entries are transcribed in `urr2rru.paper` and evaluated with
# the a_i, c_i printed under eq 19. For each entry: the ratio printed/derived
# over the random poses (1 means equal), against the plain total differential
# (T = ∂F/∂θ, G = −∂F/∂x, the usual way of moving the terms to the two sides),
# and, for branch 4, evaluated with the opposite a4 (the reading of eqs 20, 24,
# erratum `a4-definition`):

# %% tags=["hide-input"]
dims = (design.l, design.e1, design.e2)
T_pr = paper_velocity.T_entries_printed(m.theta, beta, gamma, z0, *dims)
G_pr = paper_velocity.G_entries_printed(m.theta, beta, gamma, z0, *dims)
a4_corrected = paper_symbols(design, beta, gamma, z0)["a4"]
a4_printed = paper_position.coefficients_printed(beta, gamma, z0, design.e1, design.e2)["a4"]
T44_other = T_pr[:, 3] + (a4_corrected - a4_printed) * design.l * np.sin(m.theta[:, 3])


def ratio_range(printed, derived):
    """The range of printed/derived over the poses, to 9 digits ('1 (all)' when every
    ratio rounds to the same value)."""
    keep = np.abs(derived) > 1e-9 * np.abs(derived).max()
    if not keep.any():
        return "both 0" if np.abs(printed).max() == 0 else "derived 0, printed ≠ 0"
    r = np.round(printed[keep] / derived[keep], 9) + 0.0
    lo, hi = (f"{v:.9g}".replace("-", "−") for v in (r.min(), r.max()))
    return f"{lo} at every pose" if lo == hi else f"{lo} to {hi}"


rows = [{"entry": math(f"T_{{{i + 1}{i + 1}}}"),
         "printed / derived": ratio_range(T_pr[:, i], m.T[:, i]),
         "printed / (∂F/∂θ)": ratio_range(T_pr[:, i], -2 * m.T[:, i])} for i in range(4)]
rows += [{"entry": math(f"G_{{{i + 1}{j + 1}}}"),
          "printed / derived": ratio_range(G_pr[f"G{i + 1}{j + 1}"], m.G[:, i, j]),
          "printed / (∂F/∂θ)": ratio_range(G_pr[f"G{i + 1}{j + 1}"], -2 * m.G[:, i, j])}
         for i in range(4) for j in range(3)]
rows.append({"entry": math("T_{44}") + " with the opposite a4",
             "printed / derived": ratio_range(T44_other, m.T[:, 3]), "printed / (∂F/∂θ)": None})
frame_table(pd.DataFrame(rows).rename(
    columns={"printed / derived": "printed / derived (to 9 digits)",
             "printed / (∂F/∂θ)": "printed / (∂F/∂θ resp. −∂F/∂x)"}),
    missing_note="not compared: the plain differential does not depend on the reading of a4.")

# %% [markdown]
# All twelve G entries and all four T entries are right, with a common factor
# −½ against the plain total differential; it cancels in J = T⁻¹G, so it is
# not an error of J. Branch 4's entries hold with the a4 printed under eq 19
# (they differentiate eq 16 correctly), not with the opposite a4 that eqs 20
# and 24 need: the paper mixes the two readings of a4 between §3 and §4.
#
# **The layout of G.** The matrix of eq 29 is printed with the entry names
# below — G42 twice and no G43 — and G32 = 0, G42 = 0 are printed run into the
# G31 and G41 lines. Assembled as printed, J = T⁻¹G loses ∂θ42/∂z0:

# %% tags=["hide-input"]
display(frame_table(pd.DataFrame(
    [[f"row {k + 1}"] + [math(f"{e[0]}_{{{e[1:]}}}") for e in row]
     for k, row in enumerate(paper_velocity.G_MATRIX_LAYOUT_PRINTED)],
    columns=["G as printed", "β", "γ", "z0"])))
J_printed = paper_velocity.G_matrix_printed(m.theta, beta, gamma, z0, *dims) / T_pr[..., None]
layout = list(paper_velocity.G_MATRIX_LAYOUT_PRINTED)
layout[3] = ("G41", "G42", "G43")
J_fixed = (paper_velocity.G_matrix_printed(m.theta, beta, gamma, z0, *dims, layout=layout)
           / T_pr[..., None])

# %% [markdown]
# ## 4.3 J against finite differences of the inverse kinematics
#
# Central differences of `inverse_kinematics(...).theta` (step 1e-6 rad, 1e-4 mm),
# in both assembly modes, and of the two printed assemblies of J:

# %% tags=["hide-input"]
steps = np.array([1e-6, 1e-6, 1e-4])


def finite_difference(f):
    cols = []
    for j in range(3):
        d = steps * (np.arange(3) == j)
        diff = f(beta + d[0], gamma + d[1], z0 + d[2]) - f(beta - d[0], gamma - d[1], z0 - d[2])
        cols.append(np.pi - np.mod(np.pi - diff, 2 * np.pi) if diff.shape[-1] == 4 else diff)
    return np.stack(cols, -1) / (2 * steps)


rows = []
for modes in ("out", "in"):
    fd = finite_difference(lambda *x, m=modes: inverse_kinematics(*x, design, modes=m).theta)
    J = velocity_matrices(beta, gamma, z0, design, modes).J
    rows.append({"J": f"package, all '{modes}'", "max |J − FD|": np.abs(J - fd).max(),
                 "max |FD|": np.abs(fd).max()})
fd_out = finite_difference(lambda *x: inverse_kinematics(*x, design).theta)
rows.append({"J": "printed entries, printed layout",
             "max |J − FD|": np.abs(J_printed - fd_out).max(),
             "max |FD|": np.abs(fd_out).max()})
rows.append({"J": "printed entries, G43 at (4,3)", "max |J − FD|": np.abs(J_fixed - fd_out).max(),
             "max |FD|": np.abs(fd_out).max()})
display(frame_table(pd.DataFrame(rows)))
err = np.abs(J_printed - fd_out)
display(Markdown(
    f"The printed layout's error sits entirely in entry (4, 3): largest elsewhere "
    f"{np.delete(err.reshape(len(err), -1), 11, axis=1).max():.1e}; there the printed J has 0 "
    f"where ∂θ42/∂z0 ranges over {fd_out[:, 3, 2].min():.5f} … "
    f"{fd_out[:, 3, 2].max():.5f} rad/mm."))

# %% [markdown]
# The tool tip D = P + R[0 0 H]ᵀ (eq 28) moves with ∂D/∂(β, γ, z0)
# (`velocity.tool_tip_jacobian`), checked the same way:

# %% tags=["hide-input"]
fd_tip = finite_difference(lambda *x: tool_tip(design, *x))
tip_error = np.abs(tool_tip_jacobian(beta, gamma, z0, design) - fd_tip).max()
display(Markdown(f"max |∂D/∂x − FD| = {tip_error:.1e} "
                 f"(mm/rad, mm/mm), max |∂D/∂x| = {np.abs(fd_tip).max():.1f}."))

# %% [markdown]
# ## 4.4 What the inputs are: absolute link angles, not joint rotations
#
# The paper's actuators are the middle revolutes of the four branches (§1).
# Such a joint turns by the relative angle φ_i between its two links
# (`inverse_kinematics(...).joint`), but eq 16 makes θ13, θ23, θ32, θ42 the
# absolute angles of the distal links (θ13, θ23 measured in branch planes that
# turn with the platform). Since the chord length r_i = 2l|cos(φ_i/2)| fixes φ_i,
#
# $$\dot\varphi_i = -\frac{c_i\cdot\partial c_i/\partial x}{l^2 \sin\varphi_i}\,\dot x,$$
#
# the chord c_i in place of the proximal link p_i of G. The difference is the
# rate of the proximal link, $\sigma_i\dot\theta_i - \dot\varphi_i = \dot\psi_{\mathrm{proximal},i}$
# (tested). At one pose:

# %% tags=["hide-input"]
pose = (float(np.radians(pose_deg[0])), float(np.radians(pose_deg[1])), float(pose_deg[2]))
one = velocity_matrices(*pose, design)
fd_joint = finite_difference(lambda *x: inverse_kinematics(*x, design).joint)
display(Markdown(
    f"Over the random poses, the actuated-joint Jacobian matches finite differences of "
    f"`joint` to {np.abs(m.J_actuated - fd_joint).max():.1e}, and differs from J by up to "
    f"{np.abs(m.J - m.J_actuated).max():.2f} (rad/rad or rad/mm)."))
branches = ["1 (θ13 / φ1)", "2 (θ23 / φ2)", "3 (θ32 / φ3)", "4 (θ42 / φ4)"]
columns = ["β", "γ", "z0 [1/mm]"]
display(Markdown(f"At {pose_text(*pose)}:"))
frame_table(pd.DataFrame(
    {("", "branch"): branches,
     **{("J (paper's inputs)", c): one.J[:, k] for k, c in enumerate(columns)},
     **{("J actuated", c): one.J_actuated[:, k] for k, c in enumerate(columns)}}), digits=5)

# %% [markdown]
# Along a sweep of β the β columns of the two Jacobians, side by side: they
# agree nowhere in general. The difference matters for §5: the forward
# singularity found there is one of the absolute angles only.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The β column of the Jacobian along a sweep of β at the γ and z0 of the parameters cell (in the title): the rates of the paper's inputs θ13 … θ42 (solid) against those of the actuated middle joints φ1 … φ4 (dashed). Not a figure of the paper: it shows that J of eq 30 is not the Jacobian of the actuated joints. Regenerate with `jacobian_comparison(…)` of `urr2rru.figures.velocity` (J from `velocity_matrices` of `urr2rru.velocity`) (the call is this cell's source).", "name": "fig-velocity-jacobian"}, "image": {"alt": "Line plot over beta of eight curves in four colours, one solid and one dashed per branch; the solid and dashed curve of a branch differ almost everywhere."}}
from urr2rru.figures import data as figure_data

sweep = np.radians(np.linspace(-sweep_beta_deg, sweep_beta_deg, 81))
g_sweep = float(np.radians(sweep_gamma_deg))
mm = velocity_matrices(sweep, g_sweep, sweep_z0_mm, design, on_unreachable="nan")
fig = figures_velocity.jacobian_comparison(sweep, mm.J, mm.J_actuated, g_sweep, sweep_z0_mm)
figure_data.save(fig, "fig-velocity-jacobian")

# %% [markdown]
# ## Command line
#
# `urr2rru jacobian BETA GAMMA Z0 --json` (degrees, mm) prints θ, T, G, J (columns
# β [rad], γ [rad], z0 [mm]), the actuated-joint Jacobian and ∂D/∂x.
#
# ## Errata of §4

# %% tags=["remove-input"]
show_errata(["eq29-G-layout", "inputs-not-actuated-joints"])
