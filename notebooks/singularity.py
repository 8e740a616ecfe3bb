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
# # Singularity analysis (§5): inverse and forward singularities, Fig. 6
#
# Section 5 of the paper classifies singularities by the matrices of eq 29:
# inverse when |T| = 0 (four cases T_ii = 0, solved for z0 in eqs 31–34 and
# repeated as exclusions in eq 35 of §6), forward when "|G| = 0", combined when
# both. It reports a numerical search over −50° ≤ β, γ ≤ 50°,
# 250 ≤ z0 ≤ 650 mm that found |G| ≠ 0, and concludes (§5, §8, Chinese
# abstract) that only inverse singularities exist; the English abstract says
# the opposite.
#
# This chapter derives the inverse-singularity conditions, gives their
# geometric meaning, draws Fig. 6 from computed singular poses, and replaces
# |G| of a 4×3 matrix by its rank, measured by the smallest singular value, on
# the paper's box (by default at 1° × 1° × 2 mm) — for the paper's inputs (absolute
# distal-link angles) and for the physically actuated middle joints.
#
# ```{what-holds}
# At the paper's design: inverse singularities are exactly the four cases
# T_ii = 0; the actuated joints have no forward singularity in the box.
# **What does not:** eqs 31–34 (each one), eq 35, the criterion |G|, the claim
# that the paper's G is never singular in the box (it has rank 2 on a whole
# surface, a self-motion of the design e2 = l, and on a line β = 0,
# z0 = z* at every γ, which the grid misses), the claim that there is no
# combined singularity (that line ends on the reach boundary inside the box),
# and the English abstract.
# ```
#
# The design under study, the box and grid searched, the heights drawn and the sweeps are
# the parameters cell's (change them and rerun, README "Rerun a chapter"); by default the
# paper's design and §5's box. The verdicts on the paper's claims at the end are about the
# paper's design and are computed there.

# %% tags=["parameters"]
# The design under study (default: the paper's, urr2rru.paper.mechanism.DIMENSIONS_PRINTED)
l = 400.0  # link length [mm]
e1 = 250.0  # platform half-diagonal [mm]
e2 = 400.0  # base half-diagonal [mm]
H = 50.0  # tool length [mm]
limit_deg = 50.0  # joint-angle limit θ_Timax [deg]
# The box searched: None for §5's (SINGULARITY_BOX_PRINTED), else (|β|, |γ| ≤ [deg],
# z0 low [mm], z0 high [mm]); the grid steps [deg, mm]
box_deg_mm = None
step_deg = 1.0
step_mm = 2.0
# The heights of the σ_min maps [mm]
heights_mm = (260.0, 312.0, 450.0, 600.0)
# The sweep along the self-motion surface: β over ± this [deg] in 7 steps, at γ [deg]; the
# designs compared with it: e2 = l + these [mm]
sweep_beta_deg = 30.0
sweep_gamma_deg = 15.0
e2_offsets_mm = (-20.0, 0.0, 20.0)
# The γ [deg] at which the line β = 0, z0 = z* is shown
line_gammas_deg = (-30.0, -15.0, 0.0, 15.0, 30.0)

# %% tags=["hide-input"]
import dataclasses

import numpy as np
import pandas as pd
import sympy as sp
from IPython.display import HTML
from IPython.display import Markdown
from IPython.display import display

from urr2rru import singularity
from urr2rru import symbolic
from urr2rru.errata import render as errata_render
from urr2rru.figures import singularity as figures_singularity
from urr2rru.formatting import chapter_design
from urr2rru.formatting import design_banner
from urr2rru.formatting import format_small
from urr2rru.paper import singularity as paper_singularity
from urr2rru.position import inverse_kinematics
from urr2rru.tables import frame_table
from urr2rru.tables import math
from urr2rru.velocity import velocity_matrices
from urr2rru.workspace import eq37_box

symbolic.seed_sympy()  # this chapter calls sympy itself
design = chapter_design(l, e1, e2, H, limit_deg)
box = (dict(singularity.PAPER_BOX) if box_deg_mm is None else
       {"beta": tuple(np.radians([-box_deg_mm[0], box_deg_mm[0]])),
        "gamma": tuple(np.radians([-box_deg_mm[0], box_deg_mm[0]])),
        "z0": (float(box_deg_mm[1]), float(box_deg_mm[2]))})
step = (float(np.radians(step_deg)), float(np.radians(step_deg)), float(step_mm))
display(Markdown(design_banner(design) + f" The box searched: |β|, |γ| ≤ "
                 f"{np.degrees(box['beta'][1]):g}°, {box['z0'][0]:g} ≤ z0 ≤ {box['z0'][1]:g} mm"
                 + (" (§5's)" if box_deg_mm is None else "")
                 + f", grid {step_deg:g}° × {step_deg:g}° × {step_mm:g} mm."))


def show_errata(ids):
    """This chapter's entries of the errata registry."""
    display(Markdown(errata_render.markdown(ids=ids)))


# %% [markdown]
# ## 5.1 Inverse singularities: a branch fully stretched
#
# In the notation of the velocity chapter, T_ii = σ_i s_i r_i q_i / 2 with
# r_i = |B_iA_i| the chord, q_i = √(4l² − r_i²), s_i = ±1 the elbow mode and
# σ_2 = −1 (θ23 is measured from +Y). So **T_ii = 0 exactly when branch i is
# fully stretched** (r_i = 2l: B_i, the elbow and A_i collinear, the distal
# link along the chord) — or folded with A_i on B_i (r_i = 0), which no pose
# of the paper's box comes near. These are the boundaries of each branch's
# reach: the paper's "boundary singularity". Check on random poses, and the
# smallest chord over the reachable box:

# %% tags=["hide-input"]
rng = np.random.default_rng(31)
b, g = rng.uniform(-0.6, 0.6, 500), rng.uniform(-0.6, 0.6, 500)
z = rng.uniform(*box["z0"], 500)
m = velocity_matrices(b, g, z, design, on_unreachable="nan")
r = 2 * design.l * m.reach
with np.errstate(invalid="ignore"):  # NaN where a branch cannot reach
    formula = np.array([1, -1, 1, 1]) * r * np.sqrt(4 * design.l ** 2 - r ** 2) / 2
ok = np.isfinite(m.T)
display(Markdown(
    f"max |T − σ r q/2| / max |T| = {np.abs(m.T - formula)[ok].max() / np.abs(m.T[ok]).max():.1e} "
    f"over {int(ok.all(-1).sum())} reachable random poses; the shortest chord in the box is "
    f"{2 * design.l * singularity.reach_ratio(0.0, 0.0, box['z0'][0], design).min():.1f} mm "
    "(r = 0 never occurs)."))

# %% [markdown]
# **Eqs 31–34.** Each T_ii is linear in z0; sympy solves T_ii = 0 for z0.
# Derived (with tθ = tan θ) and printed:

# %% tags=["hide-input"]
conditions = symbolic.inverse_singularity_conditions_symbolic()
printed_tex = [r"c\beta\, t\theta_{13}(e_2 - e_1c\gamma)",
               r"c\beta\, t\theta_{23}(e_1c\gamma - e_2)",
               r"\frac{t\theta_{32}(e_2 - e_1c\gamma) - e_1s\beta}{1 - t\beta t\theta_{32}}",
               r"x_0 = \frac{e_1s\beta + t\theta_{42}(e_2 - e_1c\beta)}{1 - t\beta t\theta_{42}}"]
lines = []
for i, (eq, expr, ptex) in enumerate(zip(range(31, 35), conditions, printed_tex)):
    lines.append(f"- eq {eq}, T{i + 1}{i + 1} = 0: derived $z_0 = {sp.latex(expr)}$; "
                 f"printed ${'' if i == 3 else 'z_0 = '}{ptex}$")
display(Markdown("\n".join(lines)))

# %% [markdown]
# Expanding the derived forms: eq 31 misses +e1sγ inside the bracket, eq 32
# misses −e1sγ, eq 33 has cγ where cβ belongs, and eq 34 gives z0 (not x0)
# with denominator 1 + tβtθ42. Numerically, at one computed singular pose per
# branch (the platform tilted towards branch i, z0 where branch i is stretched,
# `singularity.singular_poses`; every other branch still reaches), the
# conditions evaluated at the inputs of that pose:

# %% tags=["hide-input"]
poses = singularity.singular_poses(design)
theta = np.array([inverse_kinematics(*p, design).theta for p in poses])
derived = np.array([singularity.inverse_singularity_height(theta[i], *poses[i, :2], design)[i]
                    for i in range(4)])
printed = np.array([paper_singularity.inverse_singularity_printed(theta[i], *poses[i, :2],
                                                                  design.e1, design.e2)[i]
                    for i in range(4)])
frame_table(pd.DataFrame({
    "singular pose": [f"branch {i}" for i in range(1, 5)],
    "β [°]": np.degrees(poses[:, 0]), "γ [°]": np.degrees(poses[:, 1]),
    "z0 [mm]": poses[:, 2],
    "|B_iA_i| / 2l": [singularity.reach_ratio(*p, design)[i] for i, p in enumerate(poses)],
    "T_ii / l²": [format_small(velocity_matrices(*p, design).T[i] / design.l ** 2)
                  for i, p in enumerate(poses)],
    "derived condition [mm]": derived, "printed eqs 31–34 (= eq 35) [mm]": printed,
}), digits={"β [°]": 2, "γ [°]": 2, "z0 [mm]": 3, "|B_iA_i| / 2l": 6,
            "derived condition [mm]": 3, "printed eqs 31–34 (= eq 35) [mm]": 3},
    labels={"z0 [mm]": math("z_0") + " [mm]", "|B_iA_i| / 2l": math("|B_iA_i|/2l"),
            "T_ii / l²": math("T_{ii}/l^2")})

# %% [markdown]
# The derived conditions return the singular z0; none of the printed ones does,
# and eq 35 of §6, which repeats them as exclusions, therefore excludes none
# of the singular poses (erratum `eq35-singular-loci`, in the workspace
# chapter). The simple form of the exclusion is that no branch be fully
# stretched, |B_iA_i| ≠ 2l.
#
# ## Fig. 6
#
# Each branch drawn at its computed singular pose (the stretched branch thick
# and red; its elbow is the midpoint of B_iA_i):

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Each branch at a computed inverse singularity (T_ii = 0), the stretched branch drawn thick and red, its elbow on the segment from B_i to A_i. Corrects Fig. 6's loci, which come from eqs 31–34 (none of which returns a singular pose). Regenerate with `figure6(…)` of `urr2rru.figures.singularity` (the call is this cell's source).", "name": "fig-singularity-figure6"}, "image": {"alt": "Four 3-D drawings of the mechanism, each at a pose where one branch is fully stretched; that branch is a thick red straight line from the base to the platform."}}
from urr2rru.figures import data as figure_data

fig = figures_singularity.figure6(poses, design)
figure_data.save(fig, "fig-singularity-figure6")

# %% [markdown]
# ## 5.2 Forward singularities: the rank of G, not |G|
#
# G is 4×3 (four inputs, three degrees of freedom), so |G| does not exist. The
# platform can move with all four inputs locked exactly when G ẋ = 0 has a
# solution ẋ ≠ 0, i.e. rank G < 3; the product of the singular values is
# √det(GᵀG), the root of the sum of the squared 3×3 minors (Cauchy–Binet;
# tested), which is what "|G|" can sensibly mean. Units differ between columns
# (β, γ in rad, z0 in mm): the measure is σ_min of the dimensionless
# G_n = G·diag(1, 1, l)/l² and of J_n = J·diag(1, 1, l) (z0 measured in units
# of the link length l). Two input sets:
#
# - `*_paper`: the paper's inputs θ13, θ23, θ32, θ42 (absolute distal-link angles, G of eq 29);
# - `*_actuated`: the relative middle-joint angles φ_i that the actuators turn.
#
# The search covers the box on the grid of the parameters cell (by default §5's box at
# 1° × 1° × 2 mm; vectorized, the 3×3 eigenproblem of GᵀG in closed form); poses that some
# branch cannot reach are excluded:

# %% tags=["hide-input"]
search = singularity.search_box(design, box, step)  # about a second (benchmarks/bench_velocity.py)
summary = search.summary()
display(Markdown(
    f"{summary['grid']['poses']} grid poses ({' × '.join(map(str, summary['grid']['shape']))}), "
    f"searched; **{100 * search.reachable_share:.1f}%** of the box is reachable "
    f"by all four branches (elbows out), the rest lies beyond some branch's reach."))
frame_table(pd.DataFrame([{
    "measure": key.replace("_", ", "), "smallest σ_min": v["sigma_min"],
    "at β [°]": v["at"]["beta_deg"], "γ [°]": v["at"]["gamma_deg"], "z0 [mm]": v["at"]["z0_mm"],
    "median condition number": v["condition_median"],
    "largest condition number": v["condition_max"]} for key, v in summary["measures"].items()]),
    labels={"smallest σ_min": "smallest " + math(r"\sigma_{\min}")},
    digits={"smallest σ_min": 4, "at β [°]": 1, "γ [°]": 1, "z0 [mm]": 0,
            "median condition number": 1, "largest condition number": 1})

# %% [markdown]
# (The condition numbers of J also grow towards the reach boundary, where
# T_ii → 0 and J itself blows up — the inverse singularity; on the grid they stay
# finite because no grid pose lies exactly on it. σ_min of G measures the
# forward singularity.) For the actuated joints σ_min stays well
# away from zero over the whole reachable box. For the paper's inputs it nearly
# vanishes on the grid. Maps
# over β–γ at a few heights (grey: unreachable; dashed: the surface explained
# in the next section):

# %% tags=["hide-input"]
heights = list(heights_mm)
# the self-motion surface z0 = w*·cβ of §5.2 exists for e2 = l (and e1 < l); for another
# design w* = √(l² − e1²) is where it would be, and no surface is drawn
SELF_MOTION = bool(np.isclose(design.e2, design.l, rtol=1e-12) and design.e1 < design.l)
w_star = (singularity.parallelogram_height(design) if SELF_MOTION
          else float(np.sqrt(max(design.l ** 2 - design.e1 ** 2, 0.0))))
drawn = w_star if SELF_MOTION else None
vmax = max(float(np.nanmax(search.sigma[k])) for k in ("G_paper", "G_actuated"))  # one scale

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The forward-singularity measure of the paper's inputs: σ_min of the normalised G over β and γ at the heights of the parameters cell (in the panel titles; by default four heights of the paper's box), on the colour scale of the next figure; grey: poses a branch cannot reach; dashed: the self-motion surface z0 = w*·cos β (drawn when the design has it, e2 = l). Not a figure of the paper: it replaces §5's |G| ≠ 0 search, whose claim it refutes. Regenerate with `sigma_slices(…)` of `urr2rru.figures.singularity` (the call is this cell's source).", "name": "fig-singularity-sigma-paper"}, "image": {"alt": "Four colour maps on a two by two grid over gamma (horizontal) and beta (vertical), with one colour bar: at the two lower heights a dark band of near-zero values runs across all gamma at the dashed lines; grey borders where a branch cannot reach grow with the height."}}
fig = figures_singularity.sigma_slices(search, "G_paper", heights, vmax=vmax,
                                       self_motion_height=drawn)
figure_data.save(fig, "fig-singularity-sigma-paper")

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The same measure for the actuated middle joints, on the same colour scale: σ_min stays well away from zero wherever the mechanism can be assembled. Regenerate with `sigma_slices(…)` of `urr2rru.figures.singularity` (the call is this cell's source).", "name": "fig-singularity-sigma-actuated"}, "image": {"alt": "Four colour maps on a two by two grid over gamma and beta at the same heights and colour scale as the previous figure, without any dark band: the values stay well above zero and grow with the height, with grey unreachable borders."}}
fig = figures_singularity.sigma_slices(search, "G_actuated", heights, vmax=vmax)
figure_data.save(fig, "fig-singularity-sigma-actuated")

# %% [markdown]
# {screen}`Both maps at 13 heights spanning the box (the slider), with σ_min on hover:`

# %% tags=["remove-input"]
from urr2rru.figures import interactive

figure_data.with_download(interactive.singularity.sigma_maps(search, self_motion_height=drawn))

# %% [markdown]
# ### The paper's G is singular on a whole surface: a self-motion
#
# The grid's near-zeros of the paper's G lie on one curve of (β, z0) for every γ
# (a second, thinner locus follows below). For the paper's design it is
# exact: with e2 = l (400 = 400 mm in the paper), at w = z0 secβ = √(l² − e1²)
# the joints A3, A4 are at distance l from O, the distal links of branches 3, 4
# are horizontal, and O-B3-E3-A3 and O-B4-E4-A4 are rhombi of side l. Turning
# the platform about the Y axis through O then only translates those distal
# links and leaves the chords of branches 1, 2 unchanged in their turning
# planes: **all four of the paper's inputs stay constant while β changes** —
# a finite self-motion, not only an infinitesimal one. The actuated joints of
# branches 3 and 4 turn along it, so the real machine does not move. Along the surface
# z0 = w*·cβ of the design under study:

# %% tags=["hide-input"]
sweep = np.radians(np.linspace(-sweep_beta_deg, sweep_beta_deg, 7))
g_sweep = float(np.radians(sweep_gamma_deg))
sol = inverse_kinematics(sweep, g_sweep, w_star * np.cos(sweep), design, on_unreachable="nan")
sv = np.linalg.svd(velocity_matrices(sweep, g_sweep, w_star * np.cos(sweep), design,
                                     on_unreachable="nan").G, compute_uv=False)
frame = pd.DataFrame(np.degrees(sol.theta), columns=["θ13 [°]", "θ23 [°]", "θ32 [°]", "θ42 [°]"])
frame.insert(0, "β [°]", np.degrees(sweep))
frame.insert(1, "z0 [mm]", w_star * np.cos(sweep))
frame["φ3 [°] (actuated)"] = np.degrees(sol.joint[:, 2])
frame["φ4 [°] (actuated)"] = np.degrees(sol.joint[:, 3])
frame["σ3/σ1 of G"] = [format_small(v) for v in sv[:, 2] / sv[:, 0]]
display(frame_table(frame, digits={"β [°]": 0, "z0 [mm]": 3, "θ13 [°]": 6, "θ23 [°]": 6,
                                   "θ32 [°]": 6, "θ42 [°]": 6, "φ3 [°] (actuated)": 3,
                                   "φ4 [°] (actuated)": 3}))
lim = np.degrees(np.arccos(min(1.0, search.z0[0] / w_star))) if w_star > 0 else np.nan
spread = np.nanmax(np.degrees(sol.theta), 0) - np.nanmin(np.degrees(sol.theta), 0)
display(Markdown(
    f"At γ = {sweep_gamma_deg:g}° the four inputs change by at most "
    f"{format_small(np.nanmax(spread))}° "
    f"along the sweep (e2 − l = {design.e2 - design.l:g} mm): "
    + ("a self-motion." if np.nanmax(spread) < 1e-6 else "no self-motion for this design.")
    + f" w* = √(l² − e1²) = {w_star:.2f} mm; the surface z0 = w*·cβ lies inside the box for "
    f"|β| ≤ {lim:.1f}° (every γ)."))

# %% [markdown]
# It is a property of the design: with e2 ≠ l the rhombi do not close, and the
# same surface is regular (the design under study with e2 varied about l):

# %% tags=["hide-input"]
rows = []
for offset in e2_offsets_mm:
    other = dataclasses.replace(design, e2=design.l + offset)
    G = velocity_matrices(sweep, g_sweep, w_star * np.cos(sweep), other, on_unreachable="nan").G
    s_ = np.linalg.svd(G, compute_uv=False) if np.isfinite(G).all() else np.full((1, 3), np.nan)
    rows.append({"e2 [mm]": other.e2, "largest σ3/σ1 of G on z0 = w*·cβ":
                 format_small((s_[:, 2] / s_[:, 0]).max()) if np.isfinite(s_).all()
                 else "unreachable"})
frame_table(pd.DataFrame(rows))

# %% [markdown]
# ### A second locus: the line β = 0, z0 = z*
#
# G has a second, thinner locus of rank 2. At β = 0 the first column
# of G (the β column) is (0, 0, G31, G41): branches 1, 2 see β only through
# w = z0 secβ, whose derivative vanishes there. G31 = p3 · ∂c3/∂β with
# ∂c3/∂β = (z0, e1) in branch 3's plane, so G31 = 0 exactly when the proximal
# link B3E3 is parallel to OA3 — a rotation of the platform about Y through O
# moves A3 normal to OA3, a rotation of the proximal link moves E3 normal to
# B3E3, and if the two are parallel the distal link only translates: θ32 does
# not change. Branch 4 mirrors branch 3 (G41 = −G31), and none of this depends
# on γ. The closure |c3 − p3| = l with p3 along OA3 is a cubic in z0²
# (`singularity.tilt_stationary_heights`); one root is the self-motion height
# w* (its rhombi have B3E3 ∥ OA3), the other an isolated line of rank 2 at every
# reachable γ. It is a line (codimension 2), so a grid meets it only by chance:

# %% tags=["hide-input"]
z_line = [h for h in singularity.tilt_stationary_heights(design) if not np.isclose(h, w_star)][0]
g_end = float(singularity.tilt_line_reach_limit(z_line, design))
gammas = np.radians(np.asarray(line_gammas_deg, float))
G_line = velocity_matrices(0.0, gammas, z_line, design, on_unreachable="nan").G * np.array([1.0, 1.0, design.l])
s_line = np.linalg.svd(G_line, compute_uv=False)
m_line = singularity.forward_measures(0.0, gammas, z_line, design)
display(frame_table(pd.DataFrame({
    "γ [°]": np.degrees(gammas), "σ3/σ1 of G (paper's inputs)":
    [format_small(v) for v in s_line[:, 2] / s_line[:, 0]],
    "σ_min of G_n (actuated joints)": m_line["G_actuated"][:, -1],
    "largest |B_iA_i|/2l": m_line["reach"]}), digits={"γ [°]": 0, "σ_min of G_n (actuated joints)": 3,
                                                     "largest |B_iA_i|/2l": 3},
    labels={"σ_min of G_n (actuated joints)": math(r"\sigma_{\min}") + " of " + math("G_n")
            + " (actuated joints)", "largest |B_iA_i|/2l": "largest " + math("|B_iA_i|/2l")}))
iz = np.argsort(np.abs(search.z0 - z_line))[:2]
ib = int(np.argmin(np.abs(search.beta)))
z37 = eq37_box(design)["z0"]


def inside(z, lo_hi):
    return "inside" if lo_hi[0] <= z <= lo_hi[1] else "outside"


display(Markdown(
    f"z* = {z_line:.3f} mm, {inside(z_line, box['z0'])} the box and "
    f"{inside(z_line, z37)} eq 37's z0 range; the grid's nodes "
    f"next to the line (z0 = {search.z0[iz[0]]:.0f}, {search.z0[iz[1]]:.0f} mm) have σ_min "
    f"of G_n ≥ {np.nanmin(search.sigma['G_paper'][ib][:, iz]):.4f}. At the paper's design the "
    "line lies inside the workspace of §6 (the erratum no-forward-singularity-claim below "
    "gives its joint angles); the actuated joints do not lose rank on it (the table). "
    + (f"It ends where branch 2 (γ > 0) or 1 (γ < 0) is fully stretched, at "
       f"γ = ±{np.degrees(g_end):.2f}°." if np.isfinite(g_end) else
       "It never meets the reach boundary of branches 1, 2.")))

# %% [markdown]
# ### Combined singularities
#
# On the self-motion surface inside the box no branch is stretched, so the
# paper's G loses rank there without an inverse singularity; and the actuated
# joints never lose rank. The line β = 0, z0 = z* is different: where it meets
# the reach boundary a branch is stretched (T_ii = 0) while rank G = 2 — a
# combined singularity of the paper's inputs inside the box, against the
# paper's conclusion (which rested on the premise |G| ≠ 0):

# %% tags=["remove-input"]
if SELF_MOTION:
    surface = singularity.forward_measures(*singularity.self_motion_surface(design, box), design)
    ON_SURFACE = (f"On {surface['reach'].size} grid poses of the surface inside the box the "
                  f"largest |B_iA_i|/2l is {np.nanmax(surface['reach']):.3f}. ")
else:
    ON_SURFACE = "The design under study has no self-motion surface (e2 ≠ l). "
if np.isfinite(g_end):
    end = velocity_matrices(0.0, g_end, z_line, design, on_unreachable="nan")
    s_end = np.linalg.svd(end.G * np.array([1.0, 1.0, design.l]), compute_uv=False)
    AT_END = (f"At the end of the line "
              f"(β = 0, γ = {np.degrees(g_end):.2f}°, z0 = {z_line:.3f} mm): largest "
              f"|B_iA_i|/2l = {end.reach.max():.9f}, smallest |T_ii|/l² "
              f"{format_small(np.abs(end.T).min() / design.l**2)}, σ3/σ1 of G "
              f"{format_small(s_end[2] / s_end[0])}.")
else:
    AT_END = "The line β = 0, z0 = z* does not end on the reach boundary: no combined singularity on it."
display(Markdown(ON_SURFACE + AT_END))

# %% [markdown]
# ## The claims of the paper, checked (at the paper's design)

# %% tags=["hide-input"]
# (each verdict computed: urr2rru.errata.singularity, also `urr2rru claims --json`)
display(HTML(errata_render.claims_html(chapter="notebooks/singularity")))

# %% [markdown]
# ## Command line
#
# `urr2rru singularity --json` prints the summary of the search above (box, grid,
# reachable share, the smallest σ_min of each measure and where).
#
# ## Errata of §5
#
# About the paper's design, whatever the parameters cell holds:

# %% tags=["remove-input"]
show_errata(["eq31-missing-term", "eq32-missing-term", "eq33-cos-gamma", "eq34-x0-and-sign",
             "G-determinant-undefined", "no-forward-singularity-claim",
             "abstract-singularity-type", "singularity-search-box"])
