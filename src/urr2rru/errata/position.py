"""Errata and claims of §3 (position analysis, eqs 9–28, Tables 1–2). Evidence is computed
here, from the package, when called."""

from __future__ import annotations

import numpy as np

from ..formatting import degrees_list
from ..formatting import format_small
from ..geometry import PAPER_DESIGN as D
from ..geometry import paper_symbols
from ..geometry import tool_tip
from ..geometry import wrap_angle
from ..paper import position as pr
from ..position import inverse_kinematics
from ..position import pair_resultant_polynomial
from ..position.examples import TABLE1_TOLERANCE_DEG
from ..position.examples import table1_analysis
from ..position.examples import table2_analysis
from ..symbolic import evaluate_printed
from .entry import Erratum
from .entry import claim_maker

__all__ = ["claims", "errata", "sextic_degrees"]

_claim = claim_maker(pr.CLAIMS_PRINTED, "notebooks/position")


def sextic_degrees(n=20, seed=0):
    """Degrees of the pair resultant (eqs 21–22 in w) in t = tan(γ/2) for ``n`` random
    input pairs: the computation behind the 'degree 6, not 8' finding."""
    rng = np.random.default_rng(seed)
    degs = []
    for _ in range(n):
        th = rng.uniform(0.2, 2.9, size=2)
        c = pair_resultant_polynomial(th[0], np.pi - th[1], (0, 1))
        degs.append(int(np.max(np.nonzero(np.abs(c) > 1e-9 * np.abs(c).max())[0])))
    return sorted(set(degs))


def _cap(text):
    return text[:1].upper() + text[1:]


def errata():
    """The §3 errata, a list of :class:`~urr2rru.errata.entry.Erratum`."""
    t1 = table1_analysis()
    poses = [(s[0].beta, s[0].gamma, s[0].z0) for _, _, s in t1]
    inputs = np.array([row for _, row, _ in t1])
    b, g, z = (np.array(v) for v in zip(*poses))
    eq20 = np.degrees(pr.inverse_kinematics_printed(b, g, z))
    a4_corr = paper_symbols(D, b, g, z)["a4"]
    eq20_a4 = np.degrees(pr.inverse_kinematics_printed(b, g, z, a4=a4_corr))
    ik = inverse_kinematics(b, g, z)
    out = []

    # eq 12: R2
    sol = inverse_kinematics(b[0], g[0], z[0])
    th21, th22 = sol.base_u[1], sol.proximal[1]
    loc = np.array([0.0, D.l * np.cos(th22) + D.l * np.cos(sol.theta[1]),
                    D.l * np.sin(th22) + D.l * np.sin(sol.theta[1])])
    p2 = np.array([0.0, D.e2, 0.0])
    err_p = np.linalg.norm(evaluate_printed(pr.R2_PRINTED, theta21=th21, theta22=th22) @ loc
                           + p2 - sol.platform[1])
    err_c = np.linalg.norm(evaluate_printed(pr.R2_PRINTED, theta21=th21, theta22=th21) @ loc
                           + p2 - sol.platform[1])
    out.append(Erratum(
        "R2-entries", "eq. 12", "§3.1", "Third row of R2 uses θ22 instead of θ21",
        r"R_2=\begin{bmatrix}c\theta_{21}&0&-s\theta_{21}\\0&1&0\\s\theta_{22}&0&c\theta_{22}"
        r"\end{bmatrix}",
        r"R_2=\begin{bmatrix}c\theta_{21}&0&-s\theta_{21}\\0&1&0\\s\theta_{21}&0&c\theta_{21}"
        r"\end{bmatrix}",
        f"R2 is a rotation about Y by −θ21, like R1 (eq 11); the printed matrix is not a rotation "
        f"(its columns are not orthonormal unless θ22 = θ21). At the Table 1 row 1 pose, eq 17 "
        f"with the printed R2 misses A2 by {err_p:.1f} mm; with the corrected R2 by "
        f"{format_small(err_c)} mm.",
        "tests/test_errata.py::test_R2_entries", severity="typo"))

    # eq 19: a4
    out.append(Erratum(
        "a4-definition", "eq. 19", "§3.1", "a4 has the wrong sign for eqs 20 and 24",
        r"a_4 = e_1 c\beta - e_2 + x_0",
        r"a_4 = e_2 - e_1 c\beta - z_0 t\beta \quad(\text{so } l c\theta_{42} - l c\theta_{41} = "
        r"a_4\text{, } \theta_{42}\text{ measured from } -X)",
        "The printed a4 is the X offset from B4 to A4, consistent with eq 16's "
        "l cθ41 − l cθ42, but eliminating θ41 from it gives a4² + c4² + 2 a4 l cθ42 − 2 c4 l sθ42 "
        "= 0, not eq 24; eqs 20 and 24 hold for a4 of the opposite sign. At the four "
        "poses that reproduce Table 1, eq 20 with the printed a4 gives θ42 = "
        f"{degrees_list(eq20[:, 3])} "
        f"against the printed {degrees_list(inputs[:, 3])}; with the corrected a4 it gives "
        f"{degrees_list(eq20_a4[:, 3])}.",
        "tests/test_errata.py::test_a4_definition", severity="formula"))

    # eq 20: theta23 root
    out.append(Erratum(
        "eq20-theta23-root", "eq. 20", "§3.1",
        "θ23 takes the other root: the printed sign gives branch 2's elbow-in mode",
        r"\theta_{23} = 2\,\mathrm{atan}\frac{2la_2 - \sqrt{(a_2^2+c_2^2)(4l^2-a_2^2-c_2^2)}}"
        r"{a_2^2+c_2^2+2lc_2}",
        r"\theta_{23} = 2\,\mathrm{atan}\frac{2la_2 + \sqrt{(a_2^2+c_2^2)(4l^2-a_2^2-c_2^2)}}"
        r"{a_2^2+c_2^2+2lc_2}",
        "Eq 20 takes the '−' root for all four branches, but Table 1 is the mode with every "
        "elbow outwards, which for branch 2 (mirror image of branch 1 across the XZ plane) is the "
        f"'+' root. At the poses that reproduce Table 1 the printed formula gives θ23 = "
        f"{degrees_list(eq20[:, 1])} against the printed {degrees_list(inputs[:, 1])}; the '+' "
        "root gives "
        f"{degrees_list(np.degrees(ik.theta[:, 1]))}.",
        "tests/test_errata.py::test_eq20_theta23_root", severity="formula"))

    # eq 25
    w_true = z / np.cos(b)
    with np.errstate(divide="ignore", invalid="ignore"):  # row 3: gamma = 0, f is 0/0
        f_pr = pr.z0_sec_beta_printed(g, np.radians(inputs[:, 0]), np.radians(inputs[:, 1]))
    out.append(Erratum(
        "eq25-extra-term", "eq. 25", "§3.2", "Spurious −4e1e2cγ in the numerator of f(γ)",
        r"f(\gamma) = \frac{u_4 + u_5 - 4e_1e_2c\gamma}{4e_1s\gamma + "
        r"2l(s\theta_{13}-s\theta_{23})}",
        r"f(\gamma) = \frac{u_4 + u_5}{4e_1s\gamma + 2l(s\theta_{13}-s\theta_{23})}",
        "Subtracting eq 22 from eq 21 cancels (e2 − e1cγ)² against (e1cγ − e2)², so no e1e2cγ "
        "term survives (symbolic derivation). At the poses that reproduce Table 1 rows 1, 2, 4, "
        f"z0 secβ = {', '.join(f'{v:.2f}' for v in w_true[[0, 1, 3]])} mm, the printed f(γ) gives "
        f"{', '.join(f'{v:.2f}' for v in f_pr[[0, 1, 3]])} mm (row 3 is symmetric, θ23 = 180° − "
        "θ13, "
        "and γ = 0: f is 0/0 there).",
        "tests/test_errata.py::test_eq25_extra_term", severity="formula"))

    out.append(Erratum(
        "eq25-source-equations", "§3.2", "§3.2", "f(γ) comes from eqs 21 and 22, not 21 and 23",
        r"\text{对式(21,23)平方差后化简得 (25)}",
        r"\text{eq 21} - \text{eq 22} \text{ gives (25)}",
        "Eq 25 contains θ13 and θ23 only, which appear in eqs 21 and 22; eq 23 (branch 3) "
        "involves β and θ32, and eq 21 − eq 23 solved for z0 secβ depends on both.",
        "tests/test_errata.py::test_eq25_source_equations", severity="typo"))

    # degree
    degs = sextic_degrees()
    out.append(Erratum(
        "fk-degree", "§3.2", "§3.2", "The forward polynomial is of degree 6, not 8",
        r"\text{一元八次方程 (a univariate equation of degree 8 in } \gamma)",
        r"\text{degree 6 in } t=\tan(\gamma/2) \text{ (a trigonometric polynomial of degree 3);"
        r" the paper's octic is } (1+t^2)\times\text{(sextic)}",
        "Each loop equation is a monic quadratic in w = z0 secβ with coefficients linear in "
        "(1, sγ, cγ); the resultant of eqs 21 and 22 in w is of degree 3 in (sγ, cγ), degree 6 in "
        f"t. Degrees found for 20 random input pairs: {degs}. Following the paper's "
        "route (eq 25 into eq 21) without using s² + c² = 1 gives degree 8, with the factor 1 + t² "
        "that has no real root (sympy, tests). With the third branch, the three-input problem "
        "has up to 12 solutions, not 8.",
        "tests/test_errata.py::test_fk_degree", severity="conclusion"))

    # Table 2 rows
    for r in table2_analysis():
        s = r.solutions[0]
        good = (np.degrees(s.beta), np.degrees(s.gamma), s.z0)
        out.append(Erratum(
            f"table2-row{r.row}", "Table 2", "§3.3",
            f"Table 2 row {r.row} is not the pose of Table 1 row {r.row}",
            f"β = {r.printed_pose[0]:.2f}°, γ = {r.printed_pose[1]:.2f}°, "
            f"z0 = {r.printed_pose[2]:.2f} mm",
            f"β = {good[0]:.2f}°, γ = {good[1]:.2f}°, z0 = {good[2]:.2f} mm",
            f"Table 1 row {r.row} ({degrees_list(r.inputs_deg)}) is reproduced within "
            f"{np.degrees(s.residual):.4f}° by one pose only. "
            "" + _cap(r.verdict.split(". Consistent")[0])
            + ".",
            f"tests/test_errata.py::test_table2_row[{r.row}]", severity="result"))

    # eq 27
    tip27 = evaluate_printed(pr.TOOL_TIP_EQ27_PRINTED, beta=b[0], gamma=g[0], z0=z[0], H=D.H)
    tip = tool_tip(D, b[0], g[0], z[0])
    out.append(Erratum(
        "eq27-third-row", "eq. 27", "§3.4", "Z of the tool tip uses sγ instead of cγ",
        r"D_z = Hc\beta s\gamma + z_0", r"D_z = Hc\beta c\gamma + z_0",
        f"R [0 0 H]ᵀ is H times the third column of R (eq 8), whose Z entry is cβcγ; eq 28 prints "
        f"it right. At the Table 1 row 1 pose eq 27 gives D_z = {tip27[2]:.2f} mm, P + R d gives "
        f"{tip[2]:.2f} mm.",
        "tests/test_errata.py::test_eq27_third_row", severity="typo"))
    return out


def claims():
    """The claims of §3 with computed verdicts, a list of :class:`~urr2rru.errata.entry.Claim`."""
    t1 = table1_analysis()
    poses = [(s[0].beta, s[0].gamma, s[0].z0) for _, _, s in t1]
    b, g, z = (np.array(v) for v in zip(*poses))
    inputs = np.radians([row for _, row, _ in t1])
    printed_ik = pr.inverse_kinematics_printed(b, g, z)
    fixed_ik = pr.inverse_kinematics_printed(b, g, z, a4=paper_symbols(D, b, g, z)["a4"],
                                             roots=(-1.0, 1.0, -1.0, -1.0))
    tol = np.radians(TABLE1_TOLERANCE_DEG)

    def err(theta):  # largest |eq 20 - Table 1| over the four rows [rad]
        d = np.abs(wrap_angle(theta - inputs))
        return float(d.max()) if np.all(np.isfinite(d)) else np.inf
    unique = all(len(s) == 1 for _, _, s in t1)
    worst = max(float(np.degrees(s[0].residual)) for _, _, s in t1)
    t2 = table2_analysis()
    bad_rows = [r.row for r in t2 if not r.verdict.startswith("agrees")]
    degrees = sextic_degrees()
    return [
        _claim("ik-closed-form", err(printed_ik) <= tol,
               "eq 20 reproduces the inverse "
               "kinematics once θ23 takes the '+' "
               "root and a4 its "
               "opposite sign (both checked at the Table 1 poses)",
               ("a4-definition", "eq20-theta23-root"),
               {"largest_error_printed_deg": float(np.degrees(err(printed_ik))),
                "largest_error_corrected_deg": float(np.degrees(err(fixed_ik)))}),
        _claim("fk-octic", degrees == [pr.FK_DEGREE_PRINTED],
               "the resultant of eqs 21–22 has degree "
               f"{max(degrees)} in tan(γ/2); the paper's "
               "route adds a factor 1 + t² with no real root",
               ("fk-degree",), {"degrees_in_t": degrees}),
        _claim("table1", unique and worst <= TABLE1_TOLERANCE_DEG,
               "each row is reproduced by "
               f"{'exactly one pose' if unique else 'several poses'}, "
               f"to {worst:.4f}° at worst",
               (), {"largest_residual_deg": worst, "one_pose_per_row": unique}),
        _claim("table2", not bad_rows,
               f"rows {', '.join(map(str, bad_rows))} disagree "
               "with the poses that reproduce "
               "Table 1 (other root, mirror image, unreachable)",
               tuple(f"table2-row{r}" for r in bad_rows), {"rows_that_disagree": bad_rows}),
    ]
