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
