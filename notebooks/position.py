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
# # Position analysis (§3): inverse and forward kinematics, Tables 1–2, Fig. 5
#
# Section 3 of the paper sets up the loop equations of the four branches
# (eqs 9–19), prints a closed-form inverse kinematics (eq 20), reduces the
# forward problem to "a univariate equation of the eighth degree in γ"
# (eqs 21–26), and checks it on four input sets (Table 1) whose forward
# solutions it reports (Table 2, drawn in Fig. 5).
#
# This chapter derives the same relations from the geometry with sympy
# {cite:p}`meurer2017sympy`, solves
# the forward problem exactly (every real assembly mode, each certified by
# back-substitution), and compares every printed equation and table cell with
# the computation. Everything below is computed by the `urr2rru` package when
# this notebook runs; the only typed-in numbers are the paper's, in
# `urr2rru.paper`, and the parameters cell below (the design under study and its
# evidence poses: change them and rerun, README "Rerun a chapter").
#
# What the paper printed (eqs 20–28 as numbers, Tables 1 and 2, Fig. 5) is about the
# paper's design: those comparisons are always made **at the paper's design**,
# whatever the parameters hold. The derivations (§3.1, §3.2) and the last section
# (the design under study at its evidence poses) follow the parameters.
#
# ```{what-holds}
# At the paper's design: the loop equations 18, 21–23 and the printed
# a1…c4 except the sign of a4; Table 1 (each row is reproduced by exactly one
# pose). **What does not:** R2 (eq 12), a4 (eq 19), the root of θ23 in eq 20,
# eq 25, the claimed degree of the forward polynomial, eq 27, and every row of
# Table 2.
# ```

# %% tags=["parameters"]
# The design under study (default: the paper's, urr2rru.paper.mechanism.DIMENSIONS_PRINTED)
l = 400.0  # link length [mm]
e1 = 250.0  # platform half-diagonal [mm]
e2 = 400.0  # base half-diagonal [mm]
H = 50.0  # tool length [mm]
limit_deg = 50.0  # joint-angle limit θ_Timax [deg]
# Its evidence poses [(β [deg], γ [deg], z0 [mm]), ...]; None: the four poses that reproduce
# the paper's Table 1 at the paper's design
poses_deg = None
# The certified forward kinematics' examples (at the paper's design): a pose with four
# exact inputs (β [deg], γ [deg], z0 [mm]), and a set next to the forward-singular fold
# near β = 0 (β [rad], γ [deg], z0 [mm])
certify_pose_deg = (5.0, -10.0, 550.0)
fold_beta_rad = 1e-4
fold_gamma_deg = 10.0
fold_z0_mm = 643.0079125171119

# %% tags=["hide-input"]
import numpy as np
import pandas as pd
import sympy as sp
from IPython.display import Markdown
from IPython.display import display

from urr2rru import symbolic
from urr2rru.errata import render as errata_render
from urr2rru.figures import position as figures_position
from urr2rru.formatting import chapter_design
from urr2rru.formatting import design_banner
from urr2rru.geometry import PAPER_DESIGN
from urr2rru.geometry import paper_symbols
from urr2rru.geometry import tool_tip
from urr2rru.paper import position as paper_position
from urr2rru.position import examples
from urr2rru.position import forward_kinematics
from urr2rru.position import inverse_kinematics
from urr2rru.position import pair_resultant_polynomial
from urr2rru.symbolic import evaluate_printed
from urr2rru.tables import frame_table
from urr2rru.tables import math
from urr2rru.tables import number

symbolic.seed_sympy()  # this chapter calls sympy itself
design = chapter_design(l, e1, e2, H, limit_deg)
display(Markdown(design_banner(design)))

# %% [markdown]
# ## 3.1 The loop equations, derived
#
# Each branch is a planar chain of two links of length l. In its branch plane
# the chord from the base joint B_i to the platform joint A_i has a horizontal
# component (towards the centre) and a vertical one (downwards). Equating the
# platform point of eq 10 with the branch point of eq 17 and solving gives
# the right-hand sides of eq 19; the loop closure also forces the URR
# branches' planes to turn with the platform, θ11 = θ21 = −β. The derived
# expressions, and whether the printed ones are equal to them:

# %% tags=["hide-input"]
k = symbolic.chords_symbolic()
s = symbolic.symbols()
rng = np.random.default_rng(3)
b, g = rng.uniform(-0.4, 0.4, 50), rng.uniform(-0.4, 0.4, 50)
z = rng.uniform(1.0, 1.5, 50) * design.l
printed_k = paper_position.coefficients_printed(b, g, z, design.e1, design.e2)
args = [s["beta"], s["gamma"], s["z0"], s["e1"], s["e2"]]
rows = []
for name, expr in k.items():
    val = sp.lambdify(args, expr, "numpy")(b, g, z, design.e1, design.e2) * np.ones_like(b)
    rows.append({"symbol": math(sp.latex(sp.Symbol(name))),
                 "derived from the vector loop": math(sp.latex(expr)),
                 "printed = derived": bool(np.allclose(val, printed_k[name]))})
frame_table(pd.DataFrame(rows))

# %% [markdown]
# All eight agree, a4 included: the printed a4 = e1cβ − e2 + x0 is the X
# offset from B4 to A4, which is what eq 16's `l cθ41 − l cθ42` needs. But
# eliminating θ41 from that pair does **not** give the printed eq 24:

# %% tags=["hide-input"]
derived24 = symbolic.branch_loop_equations()[3]
a4, c4, sl, t42 = k["a4"], k["c4"], s["l"], s["theta42"]
printed24 = a4**2 + c4**2 - 2 * a4 * sl * sp.cos(t42) - 2 * c4 * sl * sp.sin(t42)
frame_table(pd.DataFrame({
    "eq 24 with": ["a4 as printed", "a4 → −a4"],
    "derived − printed (simplified)": [
        math(sp.latex(sp.factor(sp.simplify(sp.expand(derived24 - printed24))))),
        math(sp.latex(sp.simplify(sp.expand(
            derived24 - (a4**2 + c4**2 + 2 * a4 * sl * sp.cos(t42)
                         - 2 * c4 * sl * sp.sin(t42))))))],
}))

# %% [markdown]
# Eqs 20 and 24 were written for a4 of the opposite sign (the velocity chapter
# finds T44, G41, G43 of §4 consistent with the printed a4),
# a4 = e2 − e1cβ − z0tanβ, with θ42 measured from −X like θ32 from +X (branch 4
# as the mirror image of branch 3). That reading is the one that reproduces
# Table 1 (below); the package uses it. Erratum `a4-definition`.
#
# ### Inverse kinematics and assembly modes (eq 20)
#
# Each branch closes in two ways: the elbow (the actuated middle joint) lies on
# the outer side of the chord B_iA_i (`out`) or on the inner side (`in`). Eq 20
# prints the '−' root of the half-angle formula for all four inputs. At the
# four poses that reproduce Table 1 (found in §3.3 below), the printed formulas
# give (at the paper's design, the one of Table 1):

# %% tags=["hide-input"]
t1 = examples.table1_analysis(PAPER_DESIGN)
pose = np.array([(x[2][0].beta, x[2][0].gamma, x[2][0].z0) for x in t1])
bb, gg, zz = pose.T
eq20 = np.degrees(paper_position.inverse_kinematics_printed(bb, gg, zz))
eq20_a4 = np.degrees(paper_position.inverse_kinematics_printed(
    bb, gg, zz, a4=paper_symbols(PAPER_DESIGN, bb, gg, zz)["a4"]))
out_ = np.degrees(inverse_kinematics(bb, gg, zz, PAPER_DESIGN, modes="out").theta)
in_ = np.degrees(inverse_kinematics(bb, gg, zz, PAPER_DESIGN, modes="in").theta)
rows = [{"Table 1 row": k + 1, "input": math(rf"\theta_{{{name[1:]}}}"),
         "Table 1 [°]": paper_position.TABLE1_PRINTED[k][i], "eq 20 printed [°]": eq20[k, i],
         "eq 20, a4 corrected [°]": eq20_a4[k, 3] if i == 3 else None,
         "elbow out [°]": out_[k, i], "elbow in [°]": in_[k, i]}
        for k in range(4) for i, name in enumerate(figures_position.BRANCH_LABELS)]
frame_table(pd.DataFrame(rows), digits=2,
            missing_note="a4 enters eq 20 only through θ42: the other inputs do not change.")

# %% [markdown]
# At the paper's design Table 1 is the mode with every elbow outwards. Eq 20 as printed gives it for
# θ13 and θ32, for θ42 only with the corrected a4, and for θ23 it gives the
# elbow-**in** mode: branch 2 is the mirror image of branch 1 across the XZ
# plane, so its outward root is the '+' root (erratum `eq20-theta23-root`).
# The package's `inverse_kinematics` takes the mode per branch (`modes=`) and
# defaults to all `out`; it works on whole arrays of poses and names the
# branch that cannot reach a pose (here Table 2 row 3 as printed, at the paper's design):

# %% tags=["hide-input"]
b2, g2, z2 = paper_position.TABLE2_PRINTED[2]
try:
    inverse_kinematics(np.radians(b2), np.radians(g2), z2, PAPER_DESIGN)
except ValueError as exc:
    print(type(exc).__name__, "-", exc)

# %% [markdown]
# ## 3.2 The forward problem and its degree
#
# With w = z0 secβ, every loop equation is a monic quadratic in w whose other
# coefficients are linear in the sine and cosine of **one** angle: γ for
# branches 1–2, β for branches 3–4. So eqs 21–22 alone fix (w, γ) and
# eq 23 (or 24) then gives β. Subtracting eq 22 from eq 21 makes the equation
# linear in w — the paper's eq 25 — but the derivation has no −4e1e2cγ term (the
# table: at Table 1's poses and the paper's design, with which eq 25 is printed):

# %% tags=["hide-input"]
N, D = symbolic.eq25_derived()
num25, den25 = sp.fraction(sp.cancel(N / D))
by = [s["e1"] * sp.sin(s["gamma"]), s["e1"] * sp.cos(s["gamma"]), s["e2"]]  # terms grouped by
num25 = sp.factor_terms(sp.collect(sp.expand(num25), by, func=sp.factor))
num25, den25 = (sp.latex(e, fold_func_brackets=True) for e in (num25, den25))
display(Markdown(f"derived eq 25:\n\n$$z_0\\sec\\beta = \\frac{{{num25}}}{{{den25}}}$$"))

# %% tags=["hide-input"]
sol_in = inverse_kinematics(bb, gg, zz, PAPER_DESIGN).theta
f25 = sp.lambdify([s["gamma"], s["theta13"], s["theta23"], s["e1"], s["e2"], s["l"]],
                           [N, D])
num, den = (np.asarray(v, float) for v in f25(gg, sol_in[:, 0], sol_in[:, 1], PAPER_DESIGN.e1,
                                              PAPER_DESIGN.e2, PAPER_DESIGN.l))
zero = np.abs(den) < 1e-9 * PAPER_DESIGN.l  # 0/0 at symmetric inputs (row 3)
with np.errstate(divide="ignore", invalid="ignore"):
    printed25 = paper_position.z0_sec_beta_printed(gg, sol_in[:, 0], sol_in[:, 1])
    derived25 = num / den
frame_table(pd.DataFrame({
    "Table 1 row": [1, 2, 3, 4],
    "z0 secβ, true [mm]": [number(v) for v in zz / np.cos(bb)],
    "eq 25 derived [mm]": [("undefined (0/0)" if zr else number(v))
                           for zr, v in zip(zero, derived25)],
    "eq 25 printed [mm]": [("infinite (x/0, x ≠ 0)" if zr else number(v))
                           for zr, v in zip(zero, printed25)],
}))

# %% [markdown]
# (Row 3 has θ23 = 180° − θ13 and γ = 0: numerator and denominator of the derived
# eq 25 both vanish, and the printed one divides −4e1e2 by zero, so eq 25 cannot be
# used there at all — the package does not go through eq 25; it takes the resultant
# of the two quadratics, which is exact for symmetric inputs too.)
#
# **The degree.** The resultant in w of eqs 21 and 22 is a trigonometric
# polynomial in γ, hence a polynomial in t = tan(γ/2); its degree is the
# number of (complex) solutions (w, γ) of the two branches. The paper's route —
# eq 25 substituted into eq 21, without using sin²γ + cos²γ = 1 — gives a
# polynomial with spurious factors 1 + t², which have no real root. Exactly,
# for the design under study and one input pair with rational sines:

# %% tags=["hide-input"]
R = sp.Rational
vals = {s["e1"]: sp.nsimplify(design.e1), s["e2"]: sp.nsimplify(design.e2),
        s["l"]: sp.nsimplify(design.l),
        sp.sin(s["theta13"]): R(3, 5), sp.cos(s["theta13"]): R(4, 5),
        sp.sin(s["theta23"]): R(12, 13), sp.cos(s["theta23"]): R(-5, 13)}
exact, _ = symbolic.pair_resultant((0, 1), vals)
route = symbolic.paper_route_polynomial(vals)
frame_table(pd.DataFrame({
    "polynomial in t = tan(γ/2)": ["resultant of eqs 21, 22 in w", "paper's route (eqs 25→21)",
                                   "paper's route ÷ (1 + t²)"],
    "degree": [int(exact.degree()), int(route["raw"].degree()), int(route["reduced"].degree())],
    "same roots as the resultant": [None, "plus t = ±i",
                                    bool(sp.cancel(route["reduced"].as_expr()
                                                            / exact.as_expr()).is_number)],
}), missing_note="the resultant is the reference.")

# %% [markdown]
# and numerically, over random input pairs, the numeric polynomial the package
# solves, and the count of each degree found:

# %% tags=["hide-input"]
rng = np.random.default_rng(11)
degrees = []
for _ in range(200):
    th13, th23 = rng.uniform(0.1, 3.0, 2)
    c = pair_resultant_polynomial(th13, np.pi - th23, (0, 1), design)
    degrees.append(int(np.nonzero(np.abs(c) > 1e-9 * np.abs(c).max())[0].max()))
frame_table(pd.Series(degrees).value_counts().rename("random input pairs")
            .rename_axis("degree").reset_index())

# %% tags=["remove-input"]
deg = max(degrees)
display(Markdown(
    f"The true degree is **{deg}**, against the printed {paper_position.FK_DEGREE_PRINTED}. With "
    "the "
    f"third branch (two solutions for the remaining angle) the three-input forward problem has "
    f"up to {deg} × 2 = {2 * deg} complex solutions (erratum `fk-degree`)."))

# %% [markdown]
# `forward_kinematics` finds every real solution with z0 > 0 and |β|, |γ| < 90°,
# polishes it by Gauss–Newton and certifies it by back-substitution into the
# loop closure.
#
# ## 3.3 Table 1 and Table 2, recomputed (at the paper's design)
#
# Tables 1 and 2 are the paper's examples for its design, so they are recomputed at
# the paper's design whatever the parameters cell holds (the design under study
# meets them in the last section).
# The mechanism has three degrees of freedom and four inputs, so each row of
# Table 1 is over-determined: it is consistent only if a single pose
# reproduces all four inputs. Solving the redundant system, every row has
# exactly one such pose, with all elbows out:

# %% tags=["hide-input"]
frame_table(pd.DataFrame([{
    "row": k_, "β [°]": number(np.degrees(x[0].beta), 3),
    "γ [°]": number(np.degrees(x[0].gamma), 3), "z0 [mm]": number(x[0].z0, 3),
    "solutions": len(x), "modes": "/".join(x[0].modes),
    "largest input residual [°]": f"{np.degrees(x[0].residual):.4f}",
} for k_, _, x in t1]))

# %% [markdown]
# The residuals are below the 0.005° of the printed rounding of θ42, so
# **Table 1 holds**. Cell by cell, the inputs recomputed at those poses
# against the printed ones:

# %% tags=["hide-input"]
from urr2rru.figures import data as figure_data

figure_data.shown(figures_position.table1(PAPER_DESIGN), "table1")

# %% [markdown]
# **Table 2 does not.** Side by side with the consistent poses, with the reason
# of every disagreement:

# %% tags=["hide-input"]
figure_data.shown(figures_position.table2(PAPER_DESIGN), "table2")

# %% [markdown]
# Where rows 1 and 2 come from: dropping one input at a time, every real root
# of the three-input problems of each row (with the dropped input predicted in
# the `out` mode). The printed Table 2 rows 1 and 2 are the second root of the
# problem without θ42 — a solver that stops at a root of eqs 21–23 and never
# checks eq 24 (or checks it with the printed a4) finds them:

# %% tags=["hide-input"]
frame_table(figures_position.roots_frame(PAPER_DESIGN), digits={"β [°]": 2, "γ [°]": 2, "z0 [mm]": 2})

# %% [markdown]
# Row 3 as printed lies beyond the reach of every branch; with one digit of z0
# and the sign of β changed it is the consistent pose (its verdict above). Row 4 as
# printed is the mirror image (−β, −γ) of the consistent pose, which swaps the
# roles of branches 1↔2 and 3↔4.
#
# ## Fig. 5
#
# At the paper's design, the mechanism at each row's consistent pose (solid) and, where it can be
# assembled at all, at the pose printed in Table 2 (dashed): the dashed
# mechanisms are real configurations, but not those of the Table 1 inputs.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The mechanism at the one pose that reproduces each row of Table 1 (solid) and, where it can be assembled, at the pose Table 2 prints for that row (dashed); the printed pose of row 3 cannot be assembled. Corrects Fig. 5, which draws the printed Table 2 poses. Regenerate with `figure5(…)` of `urr2rru.figures.position` (the call is this cell's source).", "name": "fig-position-figure5"}, "image": {"alt": "Four 3-D drawings of the mechanism, one per Table 1 row: the consistent pose in solid blue and, in rows 1, 2 and 4, the printed Table 2 pose in dashed red, visibly different; row 3 shows only the consistent pose."}}
fig = figures_position.figure5(examples.table2_analysis(PAPER_DESIGN), PAPER_DESIGN)
figure_data.save(fig, "fig-position-figure5")

# %% [markdown]
# {screen}`The same four solutions in 3-D, to turn (drag) and zoom (scroll):`

# %% tags=["remove-input"]
from urr2rru.figures import interactive

figure_data.with_download(interactive.position.figure5(examples.table2_analysis(PAPER_DESIGN)))

# %% [markdown]
# ## The design under study at its evidence poses
#
# The poses of the parameters cell (by default the four that reproduce Table 1 at the
# paper's design): the inverse kinematics of the design under study in both modes, and
# its forward kinematics from those inputs — every real assembly mode, and whether the
# pose is among them. A pose that a branch cannot reach has no row values; the chapter
# goes on with the others.

# %% tags=["hide-input"]
evidence = (pose if poses_deg is None else
            np.column_stack([np.radians(np.asarray(poses_deg, float)[:, :2]),
                             np.asarray(poses_deg, float)[:, 2]]))
eb, eg, ez = evidence.T
ik_out = inverse_kinematics(eb, eg, ez, design, modes="out", on_unreachable="nan").theta
ik_in = inverse_kinematics(eb, eg, ez, design, modes="in", on_unreachable="nan").theta
reachable = np.all(np.isfinite(ik_out), axis=1)
fk_rows = []
for k in range(evidence.shape[0]):
    row = {"pose": k + 1, "β [°]": np.degrees(eb[k]), "γ [°]": np.degrees(eg[k]),
           "z0 [mm]": ez[k]}
    row.update({f"{n} out [°]": np.degrees(ik_out[k, i]) if reachable[k] else None
                for i, n in enumerate(figures_position.BRANCH_LABELS)})
    if reachable[k]:
        sols = forward_kinematics(ik_out[k], design)
        back = min(max(abs(s.beta - eb[k]), abs(s.gamma - eg[k]), abs(s.z0 - ez[k]) / design.l)
                   for s in sols) if sols else np.inf
        row.update({"forward solutions": len(sols), "the pose among them": bool(back < 1e-6)})
    else:
        row.update({"forward solutions": None, "the pose among them": None})
    fk_rows.append(row)
frame_table(pd.DataFrame(fk_rows), digits=2,
            missing_note="the design under study cannot reach this pose: a branch is too short.")

# %% tags=["remove-input"]
unreachable = [k + 1 for k in np.flatnonzero(~reachable)]
display(Markdown(
    f"{int(reachable.sum())} of {reachable.size} evidence poses are reachable by the design "
    "under study" + (f"; pose{'s' if len(unreachable) > 1 else ''} "
                     f"{', '.join(map(str, unreachable))} cannot be computed (a branch cannot "
                     f"reach {'them' if len(unreachable) > 1 else 'it'})." if unreachable else ".")
    + f" In the `in` mode {int(np.all(np.isfinite(ik_in), axis=1).sum())} are reachable."))

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The design under study (the parameters cell) at its evidence poses, elbows out; a pose that a branch cannot reach is named in its panel instead of drawn. At the paper's design and the default poses these are the consistent poses of Fig. 5. Regenerate with `figure_poses(…)` of `urr2rru.figures.position` (the call is this cell's source).", "name": "fig-position-evidence"}, "image": {"alt": "Up to four 3-D drawings of the mechanism, one per evidence pose, in solid blue."}}
fig = figures_position.figure_poses(evidence[:4], design)
figure_data.save(fig, "fig-position-evidence")

# %% [markdown]
# ### Tool tip (§3.4)
#
# The tool tip is D = P + R·[0 0 H]ᵀ. Eq 28 prints it right; eq 27 prints
# cβsγ for cβcγ in its Z component (both formulas evaluated with the design under
# study's H, at its reachable evidence poses):

# %% tags=["hide-input"]
rb, rg, rz = eb[reachable], eg[reachable], ez[reachable]
frame_table(pd.DataFrame({
    "pose": np.flatnonzero(reachable) + 1,
    "tool tip Z, P + R d (package) [mm]": tool_tip(design, rb, rg, rz)[:, 2],
    "eq 27 printed [mm]": evaluate_printed(paper_position.TOOL_TIP_EQ27_PRINTED, beta=rb,
                                           gamma=rg, z0=rz, H=design.H)[..., 2],
    "eq 28 printed [mm]": evaluate_printed(paper_position.TOOL_TIP_EQ28_PRINTED, beta=rb,
                                           gamma=rg, z0=rz, H=design.H)[..., 2],
}), digits=3)

# %% [markdown]
# ## Errata of §3
#
# From the errata registry (`urr2rru.errata`), about the paper's design, each entry
# backed by a test that fails on the printed version:

# %% tags=["remove-input"]
display(Markdown(errata_render.markdown(sections=["§3"])))

# %% [markdown]
# ## Certified forward kinematics (beyond the paper)
#
# The counts above come from floating point: roots of the sextics found
# numerically, then polished and checked. Near a double root (a forward
# singularity) such a count can be wrong, and a reader has to take it on
# trust. `certify_forward_kinematics` (`urr2rru.position.certify`, with
# python-flint's ball arithmetic, {cite:p}`pythonflint,flint`) turns it into a proof: the sextics'
# coefficients are computed in balls that contain the exact values; FLINT
# isolates their six complex roots in disjoint boxes, one root each (a box
# meeting the real axis whose mirror image meets no other box holds a real
# root); each real root is followed in balls to w and the third branch's angle,
# the loop equations must contain 0 and the domain (w > 0, |β|, |γ| < 90°) must
# be decided; and a Krawczyk test on the three loop equations proves that a
# small box around each pose (half-width `BOX_RADIUS` rad in β and γ,
# `BOX_RADIUS`·l in z0) holds exactly one solution. With four inputs each route's three-input solutions are certified
# and the remaining input is proven reproduced within the tolerance over its
# enclosure (or proven not), then merged as the floating-point solver merges.
# Where anything cannot be decided — a near-double root, a root on the domain's
# edge — the answer is "not certified", with the reason, never a guessed count.
# A stability pass redoes the count over input balls of `STABILITY_RADIUS` rad
# (twice the solver's precision of exact inputs): where inputs that close have
# another count, or move a solution by more than the solver's merging reach, the
# set is not certified either — next to a fold the exact roots of the floats and
# the poses the solver accepts differ, and neither count is the inputs'.
# `urr2rru fk θ13 θ23 θ32 θ42 --certify --json` prints the same.
#
# Table 1's input sets (the paper's design), all four inputs within their printed
# rounding (`examples.TABLE1_TOLERANCE_DEG`) and each input dropped in turn,
# certified against the floating-point solver:

# %% tags=["hide-input"]
from urr2rru.position import EXACT_PRECISION
from urr2rru.position.certify import BOX_RADIUS
from urr2rru.position.certify import STABILITY_RADIUS
from urr2rru.position.certify import certify_forward_kinematics

tol_table1 = np.radians(examples.TABLE1_TOLERANCE_DEG)
certified_rows = []
for k_, row_ in enumerate(paper_position.TABLE1_PRINTED, start=1):
    for drop_ in (None, 1, 2, 3, 4):
        th_ = np.radians(row_)
        if drop_ is not None:
            th_[drop_ - 1] = np.nan
        c_ = certify_forward_kinematics(th_, PAPER_DESIGN, drop=drop_, tol=tol_table1)
        certified_rows.append({
            "row": k_, "inputs": "all four" if drop_ is None else f"without {drop_}",
            "certified": c_.certified, "proven count": c_.certified_count,
            "floating-point count": len(forward_kinematics(th_, PAPER_DESIGN, drop=drop_,
                                                           tol=tol_table1)),
            "real roots of the sextics": ", ".join(f"{p}: {n}"
                                                   for p, n in c_.real_roots.items())})
certified_frame = pd.DataFrame(certified_rows)
frame_table(certified_frame)

# %% tags=["remove-input"]
agree_ = int((certified_frame["proven count"] == certified_frame["floating-point count"]).sum())
display(Markdown(
    f"{int(certified_frame['certified'].sum())} of {len(certified_frame)} input sets are "
    f"certified; in {agree_} the proven count is the floating-point solver's. Each row's four "
    "inputs have exactly the one consistent pose of §3.3, proven. The boxes below have "
    f"half-width {BOX_RADIUS:g} rad in β and γ ({BOX_RADIUS:g} l in z0); the stability "
    f"pass's input balls, {STABILITY_RADIUS:g} rad."))

# %% [markdown]
# At the paper's design, the boxes of Table 1 row 1 without θ42 (the two assembly modes, the second
# the region of the pose Table 2 prints for row 1), of the companion's own
# example pose of `forward_kinematics`'s docstring with its four exact inputs,
# and of a set next to the forward-singular fold near β = 0 (without θ13), where
# the floating-point solver's count and the proof can differ:

# %% tags=["hide-input"]
pose_ = (np.radians(certify_pose_deg[0]), np.radians(certify_pose_deg[1]), certify_pose_deg[2])
fold_pose_ = (fold_beta_rad, np.radians(fold_gamma_deg), fold_z0_mm)
fold_ = inverse_kinematics(*fold_pose_, PAPER_DESIGN).theta
fold_[0] = np.nan


def pose_label_(b_, g_, z_):
    return f"({np.degrees(b_):.4g}°, {np.degrees(g_):.4g}°, {z_:.10g} mm)"


examples_ = [("Table 1 row 1 without θ42",
              np.radians([*paper_position.TABLE1_PRINTED[0][:3], np.nan]), 4),
             (f"{pose_label_(*pose_)}, four inputs",
              inverse_kinematics(*pose_, PAPER_DESIGN).theta, None),
             (f"next to the fold {pose_label_(*fold_pose_)}, without θ13", fold_, 1)]
box_rows, counts_ = [], {}
for name_, th_, drop_ in examples_:
    c_ = certify_forward_kinematics(th_, PAPER_DESIGN, drop=drop_)
    n_float = len(forward_kinematics(th_, PAPER_DESIGN, drop=drop_))
    counts_[name_] = (c_.certified_count, n_float, c_.reason)
    if not c_.certified:
        box_rows.append({"input set": name_, "proven count": "not certified",
                         "floating-point count": n_float})
    for s_ in c_.solutions:
        box_rows.append({
            "input set": name_, "proven count": c_.certified_count,
            "floating-point count": n_float,
            **{f"{key} box": f"[{lo:.9f}, {hi:.9f}]" for key, (lo, hi) in s_.box.items()},
            "modes": "/".join(m or "–" for m in s_.modes)})
frame_table(pd.DataFrame(box_rows),
            missing_note="not certified: no box is proven (the reason is below)")

# %% tags=["remove-input"]
proven_, floating_, reason_ = counts_[examples_[-1][0]]
display(Markdown(
    f"Next to the fold the floating-point solver returns {floating_} pose(s); "
    + (f"the proof says not certified: {reason_}. There the floats have exact roots "
       "that the proof of the floats alone counts, but the solver also accepts poses "
       f"that reproduce the inputs within its {EXACT_PRECISION:g} rad precision without "
       "being exact roots (one solution counted twice, poses far apart that the inputs "
       "cannot tell apart): the inputs do not fix the count."
       if proven_ is None else f"the proof {proven_}.")
    + " Where the proof cannot decide, it says \"not certified\" and why."))

# %% [markdown]
# **What certification proves, and what it does not.** It proves the number of
# solutions, and a box holding exactly one each, of the loop equations for the
# *exact floating-point inputs and design* it is given — each float is a
# rational number. An input printed to two decimals of a degree is itself an
# interval, far wider than these boxes: the proof is about the float you pass (here
# `np.radians` of the printed value), not about every input the rounding allows;
# near a singularity the count can change inside that interval. With four
# inputs the proven poses are exact solutions of three of them that reproduce
# the fourth within the tolerance, merged by the solver's rule. It proves
# nothing about the model itself (the loop equations are the model) nor about
# the mechanism's joint limits.
