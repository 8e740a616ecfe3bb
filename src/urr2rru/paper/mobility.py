"""What the paper printed in §2 (mobility, eqs 1–8), as printed.

Screws are 6-tuples in the paper's order (direction; moment), the same order as
:mod:`urr2rru.screws` (twists (ω; v), wrenches (f; m)). The paper does not say in
which frame eqs 2–5 are written; eq 1 and §2's first sentence put branch 1's screws
in the branch frame B1-x1y1z1 (Fig. 3). Printed formulas that a derivation confirms
are kept as text in the paper's notation (:func:`urr2rru.symbolic.printed_expression`).
Nothing here is a result of this package."""

from __future__ import annotations

import numpy as np

__all__ = ["CLAIMS_PRINTED", "QUOTES_PRINTED",
           "BRANCH1_CONSTRAINTS_PRINTED", "BRANCH2_CONSTRAINTS_PRINTED",
           "BRANCH3_CONSTRAINTS_PRINTED", "BRANCH4_CONSTRAINTS_PRINTED",
           "COMMON_CONSTRAINTS_PRINTED", "CONSTRAINT_COUPLE_DIRECTION_PRINTED",
           "GK_COUNTS_PRINTED", "GK_FORMULA_PRINTED", "MOBILITY_PRINTED", "MOTIONS_PRINTED",
           "ORDER_PRINTED", "REDUNDANT_CONSTRAINTS_PRINTED", "ROTATION_MATRIX_PRINTED",
           "SECTION2_EQUATION_NUMBERS_PRINTED", "branch1_twists_printed"]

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

GK_FORMULA_PRINTED = "d*(n - g - 1) + sum_f + v"
"""Eq 6 as printed: M = d(n − g − 1) + Σ f_i + v (Σ f_i written ``sum_f``)."""

ROTATION_MATRIX_PRINTED = (("c(beta)", "s(beta)*s(gamma)", "s(beta)*c(gamma)"),
                           ("0", "c(gamma)", "-s(gamma)"),
                           ("-s(beta)", "c(beta)*s(gamma)", "c(beta)*c(gamma)"))
"""Eq 8 as printed: R = R_Y(β) R_u(γ), entries in the paper's notation (c = cos, s = sin)."""


CLAIMS_PRINTED = {
    "dof": ("eq. 7", "three degrees of freedom, two rotations and one translation"),
    "motions": ("§2", "the rotations about B1B2 and oA3 and the translation along Oo"),
    "constraints-2": ("eqs. 2–5", "the constraint screws of the four branches"),
}
"""The claims of mobility the book checks: id -> (where, what the paper claims, in a sentence
close to its words). The verdicts are computed in :mod:`urr2rru.errata.mobility`."""


QUOTES_PRINTED = {
    # eq 1 lists x1 first; §3.1: x1 is along "one of" the U's axes
    "u-joint-base-axis": (r"\$_{11} = (1,0,0;0,0,0) \\ \$_{12} = (0,1,0;0,0,0)",
                          "x_1, x_2 轴线方向与万向铰中的一个转动副轴 线重合"),
    # under eq 7: "3 dof in this configuration"
    "dof-in-this-configuration": ("即:2URR-2RRU并联机构在该位型下具有3个自 由度",),
}
"""The phrases behind the ambiguity entries of §2, as printed: erratum id -> exact
substrings of the paper's text (see :mod:`urr2rru.paper.mechanism`)."""
