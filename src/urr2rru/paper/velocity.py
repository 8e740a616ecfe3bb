"""What the paper printed in §4 (velocity, eqs 29–30), as printed.

The ``*_printed`` functions transcribe the printed formulas literally, errors
included, with the a_i, c_i printed under eq 19 (a4 = e1 cb - e2 + x0 as printed).
Angles in radians, lengths in millimetres. Nothing here is a result of the package."""

from __future__ import annotations

import numpy as np

from .mechanism import DIMENSIONS_PRINTED
from .position import coefficients_printed

_D = DIMENSIONS_PRINTED  # the defaults of the functions below: the paper's dimensions

__all__ = ["CLAIMS_PRINTED", "G_MATRIX_LAYOUT_PRINTED", "G_entries_printed", "G_matrix_printed",
           "T_entries_printed"]

G_MATRIX_LAYOUT_PRINTED = (("G11", "G12", "G13"), ("G21", "G22", "G23"), ("G31", "G32", "G33"),
                           ("G41", "G42", "G42"))
"""Eq 29: the entry names of G as printed in the matrix (G42 twice, no G43)."""

def _trig(theta):
    theta = np.asarray(theta, float)
    return (np.sin(theta[..., 0]), np.cos(theta[..., 0]), np.sin(theta[..., 1]),
            np.cos(theta[..., 1]), np.sin(theta[..., 2]), np.cos(theta[..., 2]),
            np.sin(theta[..., 3]), np.cos(theta[..., 3]))

def T_entries_printed(theta, beta, gamma, z0, l=_D["l"], e1=_D["e1"], e2=_D["e2"]):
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

def G_entries_printed(theta, beta, gamma, z0, l=_D["l"], e1=_D["e1"], e2=_D["e2"]):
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

def G_matrix_printed(theta, beta, gamma, z0, l=_D["l"], e1=_D["e1"], e2=_D["e2"],
                     layout=G_MATRIX_LAYOUT_PRINTED):
    """The 4x3 matrix G of eq 29 assembled with the printed layout (entry (4,3) is
    G42 = 0 as printed). Pass another ``layout`` to assemble it otherwise."""
    entries = G_entries_printed(theta, beta, gamma, z0, l, e1, e2)
    shape = np.broadcast_shapes(np.shape(entries["G11"]), np.shape(entries["G42"]))
    return np.stack([np.stack([np.broadcast_to(entries[n], shape) for n in row], -1)
                     for row in layout], -2)


CLAIMS_PRINTED = {
    "jacobian": ("eq. 29", "the velocity relation T θ̇ = G (β̇, γ̇, ż0)"),
}
"""The claims of velocity the book checks: id -> (where, what the paper claims, in a sentence
close to its words). The verdicts are computed in :mod:`urr2rru.errata.velocity`."""
