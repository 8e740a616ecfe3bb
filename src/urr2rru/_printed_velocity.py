"""What the paper printed in §4–5 (eqs 29–35) and its claims, exactly as printed.

To be merged into :mod:`urr2rru.printed`. Nothing here is a result of this
package: the ``*_printed`` functions transcribe the printed formulas literally,
errors included, with the a_i, c_i printed under eq 19 (a4 = e1 cb - e2 + x0 as
printed). Angles in radians, lengths in millimetres.
"""

from __future__ import annotations

import numpy as np

from .printed import coefficients_printed

__all__ = [
    "SINGULARITY_BOX_PRINTED",
    "SINGULARITY_CLAIMS_PRINTED",
    "G_MATRIX_LAYOUT_PRINTED",
    "T_entries_printed",
    "G_entries_printed",
    "G_matrix_printed",
    "inverse_singularity_printed",
    "inverse_singularity_eq35_printed",
]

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
