"""What the paper printed in §5 (singularity, eqs 31–34) and its singularity claims
(§5, §8 and the two abstracts), as printed. Nothing here is a result of the package."""

from __future__ import annotations

import numpy as np

from .mechanism import DIMENSIONS_PRINTED

_D = DIMENSIONS_PRINTED  # the defaults of the functions below: the paper's dimensions

__all__ = ["CLAIMS_PRINTED", "QUOTES_PRINTED",
           "SINGULARITY_BOX_PRINTED", "SINGULARITY_CLAIMS_PRINTED",
           "inverse_singularity_printed"]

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

def inverse_singularity_printed(theta, beta, gamma, e1=_D["e1"], e2=_D["e2"]):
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


QUOTES_PRINTED = {
    # eq 34: x0 on the left (the only one of eqs 31-35 with x0)
    "eq34-x0-and-sign": (r"x_0 = \frac{e_1 s \beta + t \theta_{42} (e_2 - e_1 c \beta)}"
                         r"{(1 - t \beta t \theta_{42})}",),
}
"""Phrases of §5 as printed: erratum id -> exact substrings of the paper's text (see
:mod:`urr2rru.paper.mechanism`)."""


CLAIMS_PRINTED = {
    "inverse-singularity-condition": ("§5",
                                      "the mechanism is inverse-singular exactly "
                                                              "when some T_ii = "
                                                              "0"),
    "inverse-singularity": ("eqs. 31–34", "the four inverse-singularity conditions"),
    "forward-singularity-criterion": ("§5", "|G| = 0 decides the forward singularity"),
    "no-forward-singularity": ("§5",
                               "no forward singularity in −50° ≤ β, γ ≤ 50°, "
                                                       "250 ≤ z0 ≤ 650 mm"),
    "no-combined-singularity": ("§5", "no combined singularity (|T| = 0 and rank G < 3)"),
    "only-inverse-singularity": ("§8",
                                 "only inverse singularities exist (§5, §8, the "
                                                         "Chinese abstract)"),
    "abstract-singularity": ("abstract",
                             "no inverse singularity, only the forward one "
                                                     "(the English abstract)"),
}
"""The claims of singularity the book checks: id -> (where, what the paper claims, in a sentence
close to its words). The verdicts are computed in :mod:`urr2rru.errata.singularity`."""
