"""What the paper printed in §7 (force/motion transmission, eqs 38–44, Table 3), as
printed. Screws are (first triple; second triple) as printed: the paper writes twists
(ω; v) and wrenches (f; m), fixed frame. Nothing here is a result of the package."""

from __future__ import annotations

import numpy as np

from .mechanism import DIMENSIONS_PRINTED

_D = DIMENSIONS_PRINTED  # the defaults of the functions below: the paper's dimensions

__all__ = ["CLAIMS_PRINTED", "LTI_GOOD_PRINTED", "LTI_INDEX_RANGE_PRINTED", "LTI_Z0_PRINTED",
           "QUOTES_PRINTED", "TABLE3_PRINTED",
           "branch1_twists_eq38_printed", "constraint_wrenches_eq39_41_printed",
           "transmission_wrenches_eq40_42_printed"]

def branch1_twists_eq38_printed(theta11, theta12, theta13, l=_D["l"], e2=_D["e2"]):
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
                                        theta42, l=_D["l"], e2=_D["e2"]):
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
                                          l=_D["l"], e2=_D["e2"]):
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

LTI_INDEX_RANGE_PRINTED = 6
"""§7.2, under eq 44: 'i = 1 ~ 6' for λ_i ('the i-th branch') and for η_i."""

QUOTES_PRINTED = {
    # eq 39 ($C2) and eq 41 ($C4): a cotangent, undefined at theta11 = 0 (beta = 0)
    "eq39-C2-cot": (r"\$_{c2} = (ct\theta_{11},0,1;0,0,0)", r"\$_{C4} = (ct\theta_{21},0,1;0,0,0)"),
    # §7.2: lambda_i per branch, i = 1 ~ 6
    "lambda-index-range": ("λ_i —第*i*个分支关于**\\$**_n与**\\$**_n的功率系数,*i* = 1 ~ 6",),
    # eq 44 and its definition: eta_i pairs $O_i (combination i) with $T_i (branch i)
    "eq44-output-index": ("η_i —第*i*个分支关于**\\$**_{oi}与**\\$**_n的功率系数,*i* = 1 ~ 6",
                          r"\boldsymbol{\eta}_{i} = \frac{|\boldsymbol{s}_{0i} \circ "
                          r"\boldsymbol{s}_{Ti}|}"),
    # §7.2: the overall index named gamma, the pose angle's symbol
    "overall-index-symbol": (r"因此定义总体性能指标为 $\gamma = \min{\lambda_i, \eta_i}$",),
    # §7.2: min over which indices (four inputs, six lock combinations)?
    "lti-aggregation": (r"\gamma = \min{\lambda_i, \eta_i}",),
    # eq 43 (eq 44 alike): the maximum the power is divided by
    "lti-max-normalisation": (r"|\$_{li} \circ \$_{Ti}|_{\max}",),
}
"""The phrases of §7 behind its text errata and ambiguity entries, as printed: erratum id ->
exact substrings of the paper's text (see :mod:`urr2rru.paper.mechanism`)."""


CLAIMS_PRINTED = {
    "screws-7": ("eqs. 38–42", "branch, constraint and transmission screws"),
    "table3": ("Table 3", "six lock combinations, each with a 5-system of wrenches"),
    "lti-good": ("§7.2", "the region with Γ > 0.7 is large (Fig. 10)"),
}
"""The claims of transmission the book checks: id -> (where, what the paper claims, in a sentence
close to its words). The verdicts are computed in :mod:`urr2rru.errata.transmission`."""
