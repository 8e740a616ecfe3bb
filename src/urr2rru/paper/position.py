"""What the paper printed in §3 (position analysis, eqs 9–28, Tables 1–2), as printed.

Nothing here is a result of this package: the tables hold the numbers as printed,
the ``*_printed`` functions transcribe wrong printed formulas literally (their errors
included) so that each can be compared with the derivation, and printed formulas that
a derivation confirms are kept as text (``*_PRINTED`` strings in the paper's notation,
evaluated by :func:`urr2rru.symbolic.printed_expression`). Angles of the tables are in
degrees (as printed); the functions take radians and millimetres."""

from __future__ import annotations

import numpy as np

from .mechanism import DIMENSIONS_PRINTED

_D = DIMENSIONS_PRINTED  # the defaults of the functions below: the paper's dimensions

__all__ = ["CLAIMS_PRINTED", "FK_DEGREE_PRINTED", "FK_INPUT_COUNT_PRINTED", "QUOTES_PRINTED",
           "TABLE1_PRINTED", "R1_PRINTED", "R2_PRINTED",
           "TABLE2_PRINTED", "TOOL_TIP_EQ27_PRINTED", "TOOL_TIP_EQ28_PRINTED",
           "coefficients_printed", "inverse_kinematics_printed", "loop_equations_printed",
           "z0_sec_beta_printed"]

TABLE1_PRINTED = (
    # (theta13, theta23, theta32, theta42) [deg], Table 1 rows 1-4
    (20.0, 120.0, 40.0, 39.22),
    (40.0, 120.0, 50.0, 59.89),
    (50.0, 130.0, 50.0, 55.15),
    (65.0, 120.0, 60.0, 68.95),
)
"""Table 1, the four input sets [deg], as printed."""

TABLE2_PRINTED = (
    # (beta [deg], gamma [deg], z0 [mm]), Table 2 rows 1-4
    (12.40, 30.99, 603.02),
    (4.14, 13.41, 684.28),
    (10.28, 0.0, 880.74),
    (4.11, 2.15, 750.75),
)
"""Table 2, the forward solutions the paper reports for Table 1, as printed."""

FK_DEGREE_PRINTED = 8
"""§3.2: 'finally reduces to a univariate equation of the eighth degree in gamma'."""

FK_INPUT_COUNT_PRINTED = 3
"""§3.2: the forward problem is given '3 个输入运动参数' (3 input parameters), and lists
four: θ13, θ23, θ32, θ42."""

QUOTES_PRINTED = {
    # §3.2: "3 input parameters", four listed
    "fk-input-count": ("已知机构的 3 个输入运动参数 θ_{13} 、 θ_{23} 、 θ_{32} 、 θ_{42}",),
    # §3.3: the inputs said to be chosen arbitrarily
    "arbitrary-inputs": (
        "任意选取几组输入参数(θ_{13} 、 θ_{23} 、 θ_{32} 、 θ_{42})的数值,本文可以通过等式"
        "($21 \\sim 24$)求解",
        "本研究选取4组任意的输入参数"),
    # eq 26: f1, f2 never defined
    "eq26-undefined": (r"$f_1(\gamma) + f_2(\gamma) = 0$",),
    # §3.1: branch frames 1, 2 "turn about Y by theta11, theta21"
    "theta11-sense": ("2分别绕固定坐标系的Y轴转动 θ₁₁和 θ₂₁角度",),
    # §3.3: the forward solutions "from eqs 21-24"
    "fk-equations-used": (r"本文可以通过等式($21 \sim 24$)求解", "代入到等式(21~24)中"),
}
"""The phrases of §3 behind the text errata and ambiguity entries of
:mod:`urr2rru.errata.position`, as printed: erratum id -> exact substrings of the paper's
text (see :mod:`urr2rru.paper.mechanism`)."""

def coefficients_printed(beta, gamma, z0, e1=_D["e1"], e2=_D["e2"]):
    """a1, c1, ..., a4, c4 as printed under eq 19 (a4 uses x0 = z0 tan(beta))."""
    sb, cb, sg, cg = np.sin(beta), np.cos(beta), np.sin(gamma), np.cos(gamma)
    x0 = z0 * np.tan(beta)
    return {
        "a1": z0 / cb - e1 * sg, "c1": e2 - e1 * cg,
        "a2": z0 / cb + e1 * sg, "c2": -e2 + e1 * cg,
        "a3": e2 - e1 * cb + z0 * np.tan(beta), "c3": e1 * sb + z0,
        "a4": e1 * cb - e2 + x0, "c4": z0 - e1 * sb,
    }

def _eq20(l, num_lin, den_lin, a, c, sign=-1.0):
    """2 atan((2 l num -/+ sqrt((a^2+c^2)(4l^2-a^2-c^2))) / (a^2 + c^2 + 2 l den))."""
    r2 = a * a + c * c
    with np.errstate(invalid="ignore"):
        root = np.sqrt(r2 * (4 * l * l - r2))
    return 2 * np.arctan((2 * l * num_lin + sign * root) / (r2 + 2 * l * den_lin))


def inverse_kinematics_printed(beta, gamma, z0, l=_D["l"], e1=_D["e1"], e2=_D["e2"], a4=None,
                               roots=(-1.0, -1.0, -1.0, -1.0)):
    """Eq 20 as printed: theta13, theta23, theta32, theta42 [rad], all with the '-' root.

    ``a4`` overrides the printed a4 and ``roots`` the sign before each square root
    (to evaluate eq 20 with the corrections of the errata). NaN where the printed
    square root is of a negative number.
    """
    k = coefficients_printed(beta, gamma, z0, e1, e2)
    a4v = k["a4"] if a4 is None else a4
    return np.stack([
        _eq20(l, k["a1"], k["c1"], k["a1"], k["c1"], roots[0]),
        _eq20(l, k["a2"], k["c2"], k["a2"], k["c2"], roots[1]),
        _eq20(l, k["c3"], k["a3"], k["a3"], k["c3"], roots[2]),
        _eq20(l, k["c4"], a4v, a4v, k["c4"], roots[3]),
    ], -1)

def loop_equations_printed(theta, beta, gamma, z0, l=_D["l"], e1=_D["e1"], e2=_D["e2"]):
    """Left-hand sides of eqs 21–24 as printed, with the printed a_i, c_i [mm^2]."""
    k = coefficients_printed(beta, gamma, z0, e1, e2)
    t13, t23, t32, t42 = (np.asarray(theta)[..., i] for i in range(4))
    a1, c1, a2, c2, a3, c3, a4, c4 = (k[n] for n in ("a1", "c1", "a2", "c2", "a3", "c3", "a4",
                                                      "c4"))
    return np.stack([
        a1**2 + c1**2 - 2 * a1 * l * np.sin(t13) - 2 * c1 * l * np.cos(t13),
        a2**2 + c2**2 - 2 * a2 * l * np.sin(t23) - 2 * c2 * l * np.cos(t23),
        a3**2 + c3**2 - 2 * a3 * l * np.cos(t32) - 2 * c3 * l * np.sin(t32),
        a4**2 + c4**2 - 2 * a4 * l * np.cos(t42) - 2 * c4 * l * np.sin(t42),
    ], -1)

def z0_sec_beta_printed(gamma, theta13, theta23, l=_D["l"], e1=_D["e1"], e2=_D["e2"]):
    """Eq 25 as printed: f(gamma) = z0 sec(beta) = (u4 + u5 - 4 e1 e2 cos g) / (4 e1 sin g
    + 2 l (sin t13 - sin t23)), with u4 = 2 l e1 sin g (sin t13 + sin t23) and
    u5 = 2 l (cos t13 + cos t23)(e1 cos g - e2)."""
    sg, cg = np.sin(gamma), np.cos(gamma)
    u4 = 2 * l * e1 * sg * (np.sin(theta13) + np.sin(theta23))
    u5 = 2 * l * (np.cos(theta13) + np.cos(theta23)) * (e1 * cg - e2)
    return (u4 + u5 - 4 * e1 * e2 * cg) / (4 * e1 * sg + 2 * l * (np.sin(theta13)
                                                                   - np.sin(theta23)))


R1_PRINTED = (("c(theta11)", "0", "-s(theta11)"), ("0", "1", "0"),
              ("s(theta11)", "0", "c(theta11)"))
"""Eq 11 as printed: the rotation of branch frame 1 to the fixed frame."""

R2_PRINTED = (("c(theta21)", "0", "-s(theta21)"), ("0", "1", "0"),
              ("s(theta22)", "0", "c(theta22)"))
"""Eq 12 as printed: its third row uses θ22 where the first uses θ21."""

TOOL_TIP_EQ27_PRINTED = ("H*s(beta)*c(gamma) + z0*t(beta)", "-H*s(gamma)",
                         "H*c(beta)*s(gamma) + z0")
"""Eq 27 as printed: D = P + R d, with Hcβsγ + z0 in its third row."""

TOOL_TIP_EQ28_PRINTED = ("H*s(beta)*c(gamma) + z0*t(beta)", "-H*s(gamma)",
                         "H*c(beta)*c(gamma) + z0")
"""Eq 28 as printed: the tool tip's coordinates H_x, H_y, H_z."""


CLAIMS_PRINTED = {
    "ik-closed-form": ("eq. 20", "the inverse kinematics in closed form (eq 20)"),
    "fk-octic": ("§3.2",
                 "the forward kinematics reduces to an equation of degree "
                                         f"{FK_DEGREE_PRINTED} in γ"),
    "table1": ("Table 1", "four sets of input angles of the mechanism"),
    "table2": ("Table 2", "the forward solutions of the four input sets"),
    "fk-arbitrary-inputs": ("§3.3",
                            "for arbitrarily chosen values of the four inputs θ13, θ23, θ32, "
                            "θ42, eqs 21–24 give the platform's pose"),
}
"""The claims of position the book checks: id -> (where, what the paper claims, in a sentence
close to its words). The verdicts are computed in :mod:`urr2rru.errata.position`."""
