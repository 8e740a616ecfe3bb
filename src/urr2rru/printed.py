"""What the paper printed: its values and its formulas, kept exactly as printed.

Nothing here is a result of this package. The tables hold the numbers of
Wang & Zhang (2018) as printed; the ``*_printed`` functions transcribe printed
equations literally (including their errors) so that each can be compared with
the derivation. See :mod:`urr2rru.errata` for what disagrees and why.
Angles of the tables are in degrees (as printed); the functions take radians.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "PAPER_DIMENSIONS_PRINTED",
    "TABLE1_PRINTED",
    "TABLE2_PRINTED",
    "FK_DEGREE_PRINTED",
    "coefficients_printed",
    "inverse_kinematics_printed",
    "R1_printed",
    "R2_printed",
    "loop_equations_printed",
    "z0_sec_beta_printed",
    "tool_tip_eq27_printed",
    "tool_tip_eq28_printed",
]

PAPER_DIMENSIONS_PRINTED = {"l": 400.0, "e1": 250.0, "e2": 400.0, "H": 50.0,
                            "joint_limit_deg": 50.0}
"""§3.3 (under Table 1) and §6: link length, half-diagonals, tool length [mm]."""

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


def coefficients_printed(beta, gamma, z0, e1=250.0, e2=400.0):
    """a1, c1, ..., a4, c4 as printed under eq 19 (a4 uses x0 = z0 tan(beta))."""
    sb, cb, sg, cg = np.sin(beta), np.cos(beta), np.sin(gamma), np.cos(gamma)
    x0 = z0 * np.tan(beta)
    return {
        "a1": z0 / cb - e1 * sg, "c1": e2 - e1 * cg,
        "a2": z0 / cb + e1 * sg, "c2": -e2 + e1 * cg,
        "a3": e2 - e1 * cb + z0 * np.tan(beta), "c3": e1 * sb + z0,
        "a4": e1 * cb - e2 + x0, "c4": z0 - e1 * sb,
    }


def _eq20(l, num_lin, den_lin, a, c):
    """2 atan((2 l num - sqrt((a^2+c^2)(4l^2-a^2-c^2))) / (a^2 + c^2 + 2 l den))."""
    r2 = a * a + c * c
    with np.errstate(invalid="ignore"):
        root = np.sqrt(r2 * (4 * l * l - r2))
    return 2 * np.arctan((2 * l * num_lin - root) / (r2 + 2 * l * den_lin))


def inverse_kinematics_printed(beta, gamma, z0, l=400.0, e1=250.0, e2=400.0, a4=None):
    """Eq 20 as printed: theta13, theta23, theta32, theta42 [rad], all with the '-' root.

    ``a4`` overrides the printed a4 (to evaluate eq 20 with a corrected one).
    NaN where the printed square root is of a negative number.
    """
    k = coefficients_printed(beta, gamma, z0, e1, e2)
    a4v = k["a4"] if a4 is None else a4
    return np.stack([
        _eq20(l, k["a1"], k["c1"], k["a1"], k["c1"]),
        _eq20(l, k["a2"], k["c2"], k["a2"], k["c2"]),
        _eq20(l, k["c3"], k["a3"], k["a3"], k["c3"]),
        _eq20(l, k["c4"], a4v, a4v, k["c4"]),
    ], -1)


def R1_printed(theta11):
    """Eq 11 as printed."""
    c, s = np.cos(theta11), np.sin(theta11)
    return np.array([[c, 0, -s], [0, 1, 0], [s, 0, c]])


def R2_printed(theta21, theta22):
    """Eq 12 as printed: its third row uses theta22 where the first uses theta21."""
    return np.array([[np.cos(theta21), 0, -np.sin(theta21)], [0, 1, 0],
                     [np.sin(theta22), 0, np.cos(theta22)]])


def loop_equations_printed(theta, beta, gamma, z0, l=400.0, e1=250.0, e2=400.0):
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


def z0_sec_beta_printed(gamma, theta13, theta23, l=400.0, e1=250.0, e2=400.0):
    """Eq 25 as printed: f(gamma) = z0 sec(beta) = (u4 + u5 - 4 e1 e2 cos g) / (4 e1 sin g
    + 2 l (sin t13 - sin t23)), with u4 = 2 l e1 sin g (sin t13 + sin t23) and
    u5 = 2 l (cos t13 + cos t23)(e1 cos g - e2)."""
    sg, cg = np.sin(gamma), np.cos(gamma)
    u4 = 2 * l * e1 * sg * (np.sin(theta13) + np.sin(theta23))
    u5 = 2 * l * (np.cos(theta13) + np.cos(theta23)) * (e1 * cg - e2)
    return (u4 + u5 - 4 * e1 * e2 * cg) / (4 * e1 * sg + 2 * l * (np.sin(theta13)
                                                                   - np.sin(theta23)))


def tool_tip_eq27_printed(beta, gamma, z0, H=50.0):
    """Eq 27 as printed: D = (H sb cg + z0 tb, -H sg, H cb sg + z0)."""
    sb, cb, sg, cg = np.sin(beta), np.cos(beta), np.sin(gamma), np.cos(gamma)
    return np.stack([H * sb * cg + z0 * np.tan(beta), -H * sg + 0 * z0, H * cb * sg + z0], -1)


def tool_tip_eq28_printed(beta, gamma, z0, H=50.0):
    """Eq 28 as printed: (H sb cg + z0 tb, -H sg, H cb cg + z0)."""
    sb, cb, sg, cg = np.sin(beta), np.cos(beta), np.sin(gamma), np.cos(gamma)
    return np.stack([H * sb * cg + z0 * np.tan(beta), -H * sg + 0 * z0, H * cb * cg + z0], -1)


# ---------------------------------------------------------------------------
# §7 force/motion transmission (eqs 38–42, Table 3), as printed. Screws are
# (first triple; second triple) as printed: the paper writes twists (ω; v) and
# wrenches (f; m), fixed frame.
# ---------------------------------------------------------------------------

def branch1_twists_eq38_printed(theta11, theta12, theta13, l=400.0, e2=400.0):
    """Eq 38 as printed: $11..$14 of branch 1 in the fixed frame, shape (4, 6)."""
    c, s = np.cos(theta11), np.sin(theta11)
    c12, s12, c13, s13 = np.cos(theta12), np.sin(theta12), np.cos(theta13), np.sin(theta13)
    return np.array([
        [c, 0, s, -e2 * s, 0, e2 * c],
        [0, 1, 0, 0, 0, 0],
        [c, 0, s, s * (l * c12 - e2), l * s12, c * (e2 - l * c12)],
        [c, 0, s, s * (l * c12 + l * c13 - e2), l * (s12 + s13), -c * (l * c12 + l * c13 - e2)],
    ])


def constraint_wrenches_eq39_41_printed(theta11, theta21, beta, theta31, theta32, theta41,
                                        theta42, l=400.0, e2=400.0):
    """Eqs 39 and 41 as printed: $C1..$C8, shape (8, 6) (ct = cot, t = tan)."""
    t11, t21, tb = np.tan(theta11), np.tan(theta21), np.tan(beta)
    ss = t11 * (l * np.cos(theta31) + l * np.cos(theta32) - e2) - l * (np.sin(theta31)
                                                                       + np.sin(theta32))
    sss = t11 * (l * np.cos(theta41) - l * np.cos(theta42) + e2) - l * (np.sin(theta41)
                                                                        + np.sin(theta42))
    return np.array([
        [0, 0, 0, -t11, 0, 1],
        [1 / t11, 0, 1, 0, 0, 0],
        [0, 0, 0, -t21, 0, 1],
        [1 / t21, 0, 1, 0, 0, 0],
        [0, 0, 0, -tb, 0, 1],
        [0, 1, 0, ss, 0, 0],
        [0, 0, 0, -t21, 0, 1],
        [0, 1, 0, sss, 0, 0],
    ])


def transmission_wrenches_eq40_42_printed(theta11, theta12, theta13, theta21, theta22, theta23,
                                          theta31, theta32, theta33=None, w=None, m=None,
                                          l=400.0, e2=400.0):
    """Eqs 40 and 42 as printed: $T1..$T4, shape (4, 6).

    As printed, v = l(sθ31 + sθ33) uses a θ33 that the mechanism does not have, and
    w, m of $T4 are never defined: they must be passed (``theta33``, ``w``, ``m``);
    with ``theta33=None`` the call fails, as the printed formula cannot be evaluated.
    """
    if theta33 is None or w is None or m is None:
        raise ValueError("eq 42 as printed needs theta33 (v = l(sθ31 + sθ33)) and the "
                         "undefined w, m of $T4")
    a = l * (np.sin(theta12) + np.sin(theta13))
    b = l * (np.cos(theta12) + np.cos(theta13))
    f = l * (np.sin(theta22) + np.sin(theta23))
    g = l * (np.cos(theta22) + np.cos(theta23))
    z = l * (np.cos(theta31) + np.cos(theta32))
    v = l * (np.sin(theta31) + np.sin(theta33))
    c11, s11, c21, s21 = np.cos(theta11), np.sin(theta11), np.cos(theta21), np.sin(theta21)
    return np.array([
        [-a * s11, b, a * c11, -a * e2 * c11, 0, -a * e2 * s11],
        [-f * s21, g, f * c21, f * e2 * c21, 0, f * e2 * s21],
        [z, 0, v, 0, e2 * v, 0],
        [w, 0, m, 0, -e2 * m, 0],
    ])


TABLE3_PRINTED = (
    # (locked branches, driving branches, the 5-system as printed)
    ((1, 2), (3, 4), ("T1", "T2", "C1", "C2", "C3")),
    ((1, 3), (2, 4), ("T1", "T3", "C1", "C2", "C3")),
    ((1, 4), (2, 3), ("T1", "T4", "C1", "C2", "C3")),
    ((2, 3), (1, 4), ("T2", "T3", "C1", "C2", "C3")),
    ((2, 4), (1, 3), ("T2", "T4", "C1", "C2", "C3")),
    ((3, 4), (1, 2), ("T3", "T4", "C1", "C2", "C3")),
)
"""Table 3 as printed: locked branches, driving branches, the 5-system of wrenches."""

LTI_Z0_PRINTED = 300.0
"""§7.2: the height of the LTI atlas, z0 = 300 mm."""

LTI_GOOD_PRINTED = 0.7
"""§7.2: the region with index above 0.7 is said to be large (Fig. 10)."""


# ---------------------------------------------------------------------------
# What the paper printed in §2 (eqs 1–8), kept exactly as printed (to merge into
# :mod:`urr2rru.printed`).
#
# Screws are 6-tuples in the paper's order (direction; moment), the same order as
# :mod:`urr2rru.screws` (twists (ω; v), wrenches (f; m)). The paper does not say
# in which frame eqs 2–5 are written; eq 1 and §2's first sentence put branch
# 1's screws in the branch frame B1-x1y1z1 (Fig. 3). Nothing here is a result of
# this package.
# ---------------------------------------------------------------------------

SECTION2_EQUATION_NUMBERS_PRINTED = (1, 2, 3, 5, 6, 7, 8)
"""The equation numbers of §2 as printed: there is no eq 4 (eq 5 holds branches 3 and 4)."""


def branch1_twists_printed(a13, b13, a14, b14):
    """Eq 1 as printed: $11 = (1,0,0;0,0,0), $12 = (0,1,0;0,0,0), $13 = (1,0,0;0,a13,b13),
    $14 = (1,0,0;0,a14,b14). The symbols a13, b13, a14, b14 are not defined in the
    paper; pass values to evaluate it. Shape (4, 6)."""
    return np.array([[1, 0, 0, 0, 0, 0], [0, 1, 0, 0, 0, 0],
                     [1, 0, 0, 0, a13, b13], [1, 0, 0, 0, a14, b14]], dtype=float)


BRANCH1_CONSTRAINTS_PRINTED = ((0.0, 0.0, 0.0, 0.0, 0.0, 1.0), (1.0, 0.0, 0.0, 0.0, 0.0, 0.0))
"""Eq 2: $r11 = (0,0,0;0,0,1), 'a couple perpendicular to the fixed platform';
$r12 = (1,0,0;0,0,0), 'a force through the U-joint centre B1 parallel to one of
the revolute axes'."""

BRANCH2_CONSTRAINTS_PRINTED = ((0.0, 0.0, 0.0, 0.0, 0.0, 1.0), (1.0, 0.0, 0.0, 0.0, 0.0, 0.0))
"""Eq 3: 'branch 2's constraint screws are the same as branch 1's'."""

BRANCH3_CONSTRAINTS_PRINTED = ((0.0, 0.0, 0.0, 0.0, 0.0, 1.0), (0.0, 1.0, 0.0, 0.0, 0.0, 0.0))
"""Eq 5 (first two lines): $r31 = (0,0,0;0,0,1), $r32 = (0,1,0;0,0,0)."""

BRANCH4_CONSTRAINTS_PRINTED = ((0.0, 0.0, 0.0, 0.0, 0.0, 1.0), (0.0, 1.0, 0.0, 0.0, 0.0, 0.0))
"""Eq 5 (last two lines): $r41 = (0,0,0;0,0,1), $r42 = (0,1,0;0,0,0)."""

CONSTRAINT_COUPLE_DIRECTION_PRINTED = (0.0, 0.0, 1.0)
"""Text under eq 2 and the v = 2 argument: the couples are 'perpendicular to the fixed
platform' (垂直于定平台), i.e. along Z of the fixed frame."""

COMMON_CONSTRAINTS_PRINTED = 1
"""'the four constraint couples have the same direction, so there is one common
constraint, λ = 1'."""

ORDER_PRINTED = 5
"""'the order of the mechanism is 6 - λ = 5'."""

REDUNDANT_CONSTRAINTS_PRINTED = 2
"""'the two forces through A3, A4 and through B1, B2 are parallel ... so there are two
parallel redundant constraints, v = 2'."""

GK_COUNTS_PRINTED = {"d": 5, "n": 10, "g": 12, "sum_f": 16, "v": 2}
"""Eq 7: M = 5 × (10 - 12 - 1) + 4 × 4 + 2 (Σ f_i printed as 4 × 4)."""

MOBILITY_PRINTED = 3
"""Eq 7's result, 'in this configuration' (在该位型下)."""

MOTIONS_PRINTED = ("rotation about B1B2", "rotation about oA3", "translation along Oo")
"""Under eq 7: 'one rotation axis is B1B2, one rotation axis is oA3, the translation is
along Oo'."""


def grubler_kutzbach_printed(d, n, g, sum_f, v):
    """Eq 6 as printed: M = d (n - g - 1) + Σ f_i + v."""
    return d * (n - g - 1) + sum_f + v


def rotation_matrix_printed(beta, gamma):
    """Eq 8 as printed: R = R_Y(beta) R_u(gamma) =
    [[cβ, sβsγ, sβcγ], [0, cγ, -sγ], [-sβ, cβsγ, cβcγ]], shape (..., 3, 3)."""
    b, g = np.broadcast_arrays(np.asarray(beta, float), np.asarray(gamma, float))
    cb, sb, cg, sg = np.cos(b), np.sin(b), np.cos(g), np.sin(g)
    return np.stack([np.stack([cb, sb * sg, sb * cg], -1),
                     np.stack([0 * cb, cg, -sg], -1),
                     np.stack([-sb, cb * sg, cb * cg], -1)], -2)

__all__ += ['SECTION2_EQUATION_NUMBERS_PRINTED', 'branch1_twists_printed', 'BRANCH1_CONSTRAINTS_PRINTED', 'BRANCH2_CONSTRAINTS_PRINTED', 'BRANCH3_CONSTRAINTS_PRINTED', 'BRANCH4_CONSTRAINTS_PRINTED', 'CONSTRAINT_COUPLE_DIRECTION_PRINTED', 'COMMON_CONSTRAINTS_PRINTED', 'ORDER_PRINTED', 'REDUNDANT_CONSTRAINTS_PRINTED', 'GK_COUNTS_PRINTED', 'grubler_kutzbach_printed', 'MOBILITY_PRINTED', 'MOTIONS_PRINTED', 'rotation_matrix_printed']


# ---------------------------------------------------------------------------
# What the paper printed in §6 (and the §5/§7 pose values §6 is compared with), as printed.
#
# To be merged into :mod:`urr2rru.printed`. Nothing here is a result of the package.
# Angles of the printed values are in degrees (as printed); the functions take radians.
# ---------------------------------------------------------------------------

JOINT_LIMIT_DEG_PRINTED = 50.0
"""§6, under eq 36: theta_Timax = 50 deg."""

TOOL_LENGTH_PRINTED = 50.0
"""§6, above eq 37: H = 50 mm."""

LINK_LENGTH_WORKSPACE_PRINTED = 400.0
"""§6 (1): link length l = 400 mm."""

WORKSPACE_DIMENSIONS_PRINTED = {"e1": 250.0, "e2": 400.0, "H": 50.0}
"""§6, above eq 37: e1 = 250 mm, e2 = 400 mm, H = 50 mm [mm]."""


SINGULARITY_SEARCH_BOX_PRINTED = {"beta_deg": (-50.0, 50.0), "gamma_deg": (-50.0, 50.0),
                                  "z0_mm": (250.0, 650.0)}
"""§5 (2): the box searched for |G| = 0: -50 <= beta, gamma <= 50 deg, 250 <= z0 <= 650 mm."""

Y_EXTENT_CLAIM_PRINTED = "由工作空间图可看出:该机械手在 Y 轴上的空间大小有刀具长度决定。"
"""§6, after Fig. 9 (and the abstract): the Y extent of the workspace is set by the tool length."""

INTERFERENCE_CLAIM_PRINTED = ("因为该并联机构只有4个分支,并且各分支的驱动关节为转动副, "
                              "使得各分支之间不可能出现交叉情况,不存在干涉现象")
"""§6 (2): four branches with revolute actuated joints cannot cross: no interference."""


def singularity_exclusion_printed(theta, beta, gamma, z0, x0=None, e1=250.0, e2=400.0):
    """Eq 35 as printed: left minus right side of each '≠' line (branches 1–4) [mm].

    theta = (..., 4) [theta13, theta23, theta32, theta42] [rad]. Lines as printed:

    - z0 ≠ cb t13 (e2 - e1 cg)
    - z0 ≠ cb t23 (e1 cg - e2)
    - z0 ≠ (t32 (e2 - e1 cg) - e1 sb) / (1 - tb t32)
    - x0 ≠ (e1 sb + t42 (e2 - e1 cb)) / (1 - tb t42)   (the fourth line has x0 on the left)

    ``x0`` defaults to z0 tan(beta) (§3.1). The printed conditions hold (the pose is
    excluded as singular) where an entry is zero.
    """
    theta = np.asarray(theta, float)
    cb, sb, tb = np.cos(beta), np.sin(beta), np.tan(beta)
    cg = np.cos(gamma)
    t = np.tan(theta)
    z0 = np.asarray(z0, float)
    x0 = z0 * tb if x0 is None else np.asarray(x0, float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.stack([
            z0 - cb * t[..., 0] * (e2 - e1 * cg),
            z0 - cb * t[..., 1] * (e1 * cg - e2),
            z0 - (t[..., 2] * (e2 - e1 * cg) - e1 * sb) / (1 - tb * t[..., 2]),
            x0 - (e1 * sb + t[..., 3] * (e2 - e1 * cb)) / (1 - tb * t[..., 3]),
        ], -1)


def joint_angle_printed(q, n):
    """Eq 36 as printed: theta_Ti = acos(q_i . n_Ti / |q_i|) [rad] (n_Ti taken as given)."""
    q, n = np.asarray(q, float), np.asarray(n, float)
    return np.arccos(np.clip(np.einsum("...k,...k->...", q, n) / np.linalg.norm(q, axis=-1),
                             -1.0, 1.0))


def pose_ranges_printed(l=400.0, e1=250.0, e2=400.0, joint_limit_deg=50.0):
    """Eq 37 as printed: {"beta", "gamma": (-t, t) [rad], "z0": (2l cos t, sqrt(4l^2 -
    (e2 - e1)^2)) [mm]} with t = theta_Timax."""
    t = np.radians(joint_limit_deg)
    return {"beta": (-t, t), "gamma": (-t, t),
            "z0": (2 * l * np.cos(t), float(np.sqrt(4 * l * l - (e2 - e1) ** 2)))}

__all__ += ['JOINT_LIMIT_DEG_PRINTED', 'TOOL_LENGTH_PRINTED', 'LINK_LENGTH_WORKSPACE_PRINTED', 'WORKSPACE_DIMENSIONS_PRINTED', 'SINGULARITY_SEARCH_BOX_PRINTED', 'Y_EXTENT_CLAIM_PRINTED', 'INTERFERENCE_CLAIM_PRINTED', 'singularity_exclusion_printed', 'joint_angle_printed', 'pose_ranges_printed']


# ---------------------------------------------------------------------------
# What the paper printed in §4–5 (eqs 29–35) and its claims, exactly as printed.
#
# To be merged into :mod:`urr2rru.printed`. Nothing here is a result of this
# package: the ``*_printed`` functions transcribe the printed formulas literally,
# errors included, with the a_i, c_i printed under eq 19 (a4 = e1 cb - e2 + x0 as
# printed). Angles in radians, lengths in millimetres.
# ---------------------------------------------------------------------------

SINGULARITY_BOX_PRINTED = {"beta_deg": (-50.0, 50.0), "gamma_deg": (-50.0, 50.0),
                           "z0_mm": (250.0, 650.0)}
"""§5 (2): the range searched numerically for |G| = 0, as printed."""

SINGULARITY_CLAIMS_PRINTED = {
    "body": "只存在反解奇异 (only inverse singularities exist; no forward, no combined)",
    "forward_in_box": "G 矩阵的行列式是不为零的,即不存在正解奇异 (|G| != 0 in the box: no "
                      "forward singularity)",
    "combined": "|G| = 0 不成立,所以机构不存在混合奇异 (no combined singularity)",
    "abstract_en": "the PM has no inverse kinematic singularity and combined singularity except "
                   "the forward kinematic singularity",
    "abstract_zh": "该机构只存在反解奇异",
    "conclusion": "该机构只存在反解奇异,不存在正解奇异以及混合奇异",
}
"""The singularity claims of §5, §8 and the two abstracts, quoted."""

G_MATRIX_LAYOUT_PRINTED = (("G11", "G12", "G13"), ("G21", "G22", "G23"), ("G31", "G32", "G33"),
                           ("G41", "G42", "G42"))
"""Eq 29: the entry names of G as printed in the matrix (G42 twice, no G43)."""


def _trig(theta):
    theta = np.asarray(theta, float)
    return (np.sin(theta[..., 0]), np.cos(theta[..., 0]), np.sin(theta[..., 1]),
            np.cos(theta[..., 1]), np.sin(theta[..., 2]), np.cos(theta[..., 2]),
            np.sin(theta[..., 3]), np.cos(theta[..., 3]))


def T_entries_printed(theta, beta, gamma, z0, l=400.0, e1=250.0, e2=400.0):
    """T11, T22, T33, T44 as printed under eq 29, stacked (..., 4) [mm^2].

    T11 = a1 l c13 - c1 l s13, T22 = a2 l c23 - c2 l s23,
    T33 = c3 l c32 - a3 l s32, T44 = a4 l s42 + c4 l c42.
    """
    k = coefficients_printed(beta, gamma, z0, e1, e2)
    s13, c13, s23, c23, s32, c32, s42, c42 = _trig(theta)
    return np.stack([
        k["a1"] * l * c13 - k["c1"] * l * s13,
        k["a2"] * l * c23 - k["c2"] * l * s23,
        k["c3"] * l * c32 - k["a3"] * l * s32,
        k["a4"] * l * s42 + k["c4"] * l * c42,
    ], -1)


def G_entries_printed(theta, beta, gamma, z0, l=400.0, e1=250.0, e2=400.0):
    """Every G_ij printed under eq 29, as a dict of arrays (G32 = G42 = 0 as printed).

    G11 = z0 secb tb (a1 - l s13); G12 = e1 sg (c1 - l c13) - e1 cg (a1 - l s13);
    G13 = secb (a1 - l s13); G21 = z0 secb tb (a2 - l s23);
    G22 = e1 cg (a2 - l s23) - e1 sg (c2 - l c23); G23 = secb (a2 - l s23);
    G31 = (e1 sb + z0 secb^2)(a3 - l c32) + e1 cb (c3 - l s32); G32 = 0;
    G33 = tb (a3 - l c32) + (c3 - l s32);
    G41 = (z0 secb^2 - e1 sb)(a4 + l c42) - e1 cb (c4 - l s42); G42 = 0;
    G43 = tb (a4 + l c42) + (c4 - l s42).
    """
    k = coefficients_printed(beta, gamma, z0, e1, e2)
    a1, c1, a2, c2, a3, c3, a4, c4 = (k[n] for n in ("a1", "c1", "a2", "c2", "a3", "c3", "a4",
                                                      "c4"))
    s13, c13, s23, c23, s32, c32, s42, c42 = _trig(theta)
    sb, cb, sg, cg = np.sin(beta), np.cos(beta), np.sin(gamma), np.cos(gamma)
    sec, tb = 1.0 / cb, np.tan(beta)
    zero = np.zeros_like(a1 + s13)
    return {
        "G11": z0 * sec * tb * (a1 - l * s13),
        "G12": e1 * sg * (c1 - l * c13) - e1 * cg * (a1 - l * s13),
        "G13": sec * (a1 - l * s13),
        "G21": z0 * sec * tb * (a2 - l * s23),
        "G22": e1 * cg * (a2 - l * s23) - e1 * sg * (c2 - l * c23),
        "G23": sec * (a2 - l * s23),
        "G31": (e1 * sb + z0 * sec ** 2) * (a3 - l * c32) + e1 * cb * (c3 - l * s32),
        "G32": zero,
        "G33": tb * (a3 - l * c32) + (c3 - l * s32),
        "G41": (z0 * sec ** 2 - e1 * sb) * (a4 + l * c42) - e1 * cb * (c4 - l * s42),
        "G42": zero,
        "G43": tb * (a4 + l * c42) + (c4 - l * s42),
    }


def G_matrix_printed(theta, beta, gamma, z0, l=400.0, e1=250.0, e2=400.0,
                     layout=G_MATRIX_LAYOUT_PRINTED):
    """The 4x3 matrix G of eq 29 assembled with the printed layout (entry (4,3) is
    G42 = 0 as printed). Pass another ``layout`` to assemble it otherwise."""
    entries = G_entries_printed(theta, beta, gamma, z0, l, e1, e2)
    shape = np.broadcast_shapes(np.shape(entries["G11"]), np.shape(entries["G42"]))
    return np.stack([np.stack([np.broadcast_to(entries[n], shape) for n in row], -1)
                     for row in layout], -2)


def inverse_singularity_printed(theta, beta, gamma, e1=250.0, e2=400.0):
    """Right-hand sides of eqs 31–34 as printed, stacked (..., 4).

    eq 31: z0 = cb t13 (e2 - e1 cg)           (T11 = 0)
    eq 32: z0 = cb t23 (e1 cg - e2)           (T22 = 0)
    eq 33: z0 = (t32 (e2 - e1 cg) - e1 sb) / (1 - tb t32)   (T33 = 0)
    eq 34: x0 = (e1 sb + t42 (e2 - e1 cb)) / (1 - tb t42)   (T44 = 0; x0, not z0)
    """
    theta = np.asarray(theta, float)
    t13, t23, t32, t42 = (np.tan(theta[..., i]) for i in range(4))
    sb, cb, cg = np.sin(beta), np.cos(beta), np.cos(gamma)
    tb = np.tan(beta)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.stack([
            cb * t13 * (e2 - e1 * cg),
            cb * t23 * (e1 * cg - e2),
            (t32 * (e2 - e1 * cg) - e1 * sb) / (1 - tb * t32),
            (e1 * sb + t42 * (e2 - e1 * cb)) / (1 - tb * t42),
        ], -1)


def inverse_singularity_eq35_printed(theta, beta, gamma, e1=250.0, e2=400.0):
    """Eq 35 (§6) as printed: z0 must differ from these four values, (..., 4).

    The same right-hand sides as eqs 31–34, the fourth now read as a value of z0.
    """
    return inverse_singularity_printed(theta, beta, gamma, e1, e2)

__all__ += ['SINGULARITY_BOX_PRINTED', 'SINGULARITY_CLAIMS_PRINTED', 'G_MATRIX_LAYOUT_PRINTED', 'T_entries_printed', 'G_entries_printed', 'G_matrix_printed', 'inverse_singularity_printed', 'inverse_singularity_eq35_printed']
