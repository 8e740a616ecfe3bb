"""Velocity analysis (paper §4, eqs 29–30): T, G, the input Jacobian J = T⁻¹G.

The loop equation of branch i (eqs 21–24, derived in :mod:`urr2rru.symbolic`) is

    F_i = h_i^2 + v_i^2 - 2 l (h_i cos psi_i + v_i sin psi_i) = 0,

with (h_i, v_i) the chord B_i -> A_i in the branch plane
(:func:`urr2rru.geometry.branch_chords`) and psi_i the branch-plane angle of
the distal link (theta13 = psi_1, theta23 = pi - psi_2, theta32 = psi_3,
theta42 = psi_4, see :mod:`urr2rru.position`). Its total differential,
F_theta theta' + F_x x' = 0 with x = (beta, gamma, z0), is eq 29,

    T theta' = G x',   T = -1/2 dF/dtheta (diagonal),   G = 1/2 dF/dx,

in the sign and scale the paper prints (a common factor -1/2 relative to
T = dF/dtheta, G = -dF/dx; it cancels in J = T^-1 G, eq 30).

In vector form, with c_i = (h_i, v_i), p_i = E_i - B_i the proximal link
(elbow E_i) and dc_i/dx the 2x3 chord derivative:

    T_ii = sigma_i (c_i x p_i) = sigma_i s_i r_i q_i / 2,   G_i = p_i . dc_i/dx,

where r_i = |c_i|, q_i = sqrt(4 l^2 - r_i^2), s_i = +1 for the elbow-out mode
("out") and -1 for "in", and sigma_i = -1 for branch 2 (theta23 measured from
+Y), +1 otherwise. So T_ii = 0 exactly when the branch is stretched
(r_i = 2l) or folded onto its base joint (r_i = 0): eqs 31–34.

The paper's inputs are absolute angles of the distal links. The actuated
middle revolute turns by the relative angle phi_i = psi_d - psi_p
(``inverse_kinematics(...).joint``); since r_i^2 = 2 l^2 (1 + cos phi_i),

    dphi_i/dx = -(c_i . dc_i/dx) / (l^2 sin phi_i)      (actuated_joint_jacobian),

the chord c_i in place of the proximal link p_i: the two Jacobians differ
unless the proximal link is parallel to the chord, i.e. they differ at every
pose with a bent branch (dtheta_i - dphi_i = dpsi_p,i).

Units: J columns are rad/rad (beta, gamma) and rad/mm (z0); T in mm^2, G in
mm^2 per rad (beta, gamma) and mm (z0).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .errors import UnreachablePoseError
from .geometry import PAPER_DESIGN, Design, branch_chords, check_pose
from .position import DEFAULT_MODES, _check_modes, inverse_kinematics
from .symbolic import deterministic as _deterministic

__all__ = [
    "POSE_NAMES",
    "VelocityMatrices",
    "chord_derivatives",
    "velocity_matrices",
    "input_jacobian",
    "actuated_joint_jacobian",
    "tool_tip_jacobian",
    "scale_columns",
    "velocity_matrices_symbolic",
    "velocity_matrices_lambdified",
]

POSE_NAMES = ("beta", "gamma", "z0")
BRANCH_SIGN = np.array([1.0, -1.0, 1.0, 1.0])
"""sigma_i: d theta_i / d psi_i (theta23 = pi - psi_2)."""


@dataclass(frozen=True)
class VelocityMatrices:
    """T, G (eq 29) and the Jacobians at a batch of poses.

    Attributes
    ----------
    T : (..., 4) diagonal of T [mm^2], [T11, T22, T33, T44].
    G : (..., 4, 3) G [mm^2/rad, mm^2/rad, mm], columns beta, gamma, z0.
    J : (..., 4, 3) J = T^-1 G = d theta / d(beta, gamma, z0) (eq 30).
    G_actuated : (..., 4, 3) c_i . dc_i/dx, the G of the relative (actuated) joints.
    J_actuated : (..., 4, 3) d phi / d(beta, gamma, z0) of the actuated joints.
    theta : (..., 4) the inputs [theta13, theta23, theta32, theta42] [rad].
    joint : (..., 4) relative middle-joint angles phi_i [rad].
    reach : (..., 4) r_i / (2 l), 1 at the inverse singularity (stretched branch).
    """

    T: np.ndarray
    G: np.ndarray
    J: np.ndarray
    G_actuated: np.ndarray
    J_actuated: np.ndarray
    theta: np.ndarray
    joint: np.ndarray
    reach: np.ndarray


def chord_derivatives(beta, gamma, z0, design: Design = PAPER_DESIGN):
    """d(h_i, v_i)/d(beta, gamma, z0) of the four chords, shape (..., 4, 2, 3).

    Differentiated by hand from :func:`urr2rru.geometry.branch_chords` (eq 19 with
    the corrected a4: h = (c1, -c2, a3, a4), v = (a1, a2, c3, c4)); tested against
    finite differences.
    """
    beta, gamma, z0 = (np.asarray(v, float) for v in np.broadcast_arrays(beta, gamma, z0))
    return _chord_derivatives(beta, gamma, z0, design)


def _chord_derivatives(beta, gamma, z0, design):
    beta, gamma, z0 = np.broadcast_arrays(beta, gamma, z0)
    e1 = design.e1
    cb, sb, cg, sg = np.cos(beta), np.sin(beta), np.cos(gamma), np.sin(gamma)
    sec = 1.0 / cb
    dw_db = z0 * sb * sec * sec
    zero = np.zeros_like(cb)
    one = np.ones_like(cb)
    rows = [
        ((zero, e1 * sg, zero), (dw_db, -e1 * cg, sec)),
        ((zero, e1 * sg, zero), (dw_db, e1 * cg, sec)),
        ((e1 * sb + z0 * sec * sec, zero, sb * sec), (e1 * cb, zero, one)),
        ((e1 * sb - z0 * sec * sec, zero, -sb * sec), (-e1 * cb, zero, one)),
    ]
    return np.stack([np.stack([np.stack(c, -1) for c in r], -2) for r in rows], -3)


def _branch_terms(chords, design, signs):
    """Proximal link p, T diagonal, r, q from the chords (algebraic, no trig).

    p = (h - s v q / r, v + s h q / r) / 2 is the proximal link E - B: the chord
    direction turned by s*delta (cos delta = r / 2l, sin delta = q / 2l), times l.
    Returns p (..., 4, 2), T (..., 4), r, q (..., 4).
    """
    h, v = chords[..., 0], chords[..., 1]
    r = np.hypot(h, v)
    q = np.sqrt(np.maximum(4.0 * design.l ** 2 - r * r, 0.0))
    k = signs * q / r
    p = 0.5 * np.stack([h - k * v, v + k * h], -1)
    T = BRANCH_SIGN * signs * r * q / 2.0
    return p, T, r, q


def _wrap(angle):
    return np.pi - np.mod(np.pi - angle, 2 * np.pi)


def velocity_matrices(beta, gamma, z0, design: Design = PAPER_DESIGN, modes=DEFAULT_MODES,
                      on_unreachable="raise"):
    """T, G (eq 29), J = T^-1 G (eq 30) and the actuated-joint Jacobian, vectorized.

    Parameters
    ----------
    beta, gamma : array_like [rad]; z0 : array_like [mm] (broadcast together).
    design : Design
    modes : assembly modes, as in :func:`urr2rru.position.inverse_kinematics`.
    on_unreachable : {"raise", "nan"}
        Unreachable poses raise :class:`UnreachablePoseError` (default) or give NaN.

    Returns
    -------
    VelocityMatrices

    T and G follow the paper's sign and scale (T = -1/2 dF/dtheta, G = 1/2 dF/dx of
    eqs 21–24). J and J_actuated are infinite where T_ii = 0 (inverse singularity).
    """
    modes = _check_modes(modes)
    if on_unreachable not in ("raise", "nan"):
        raise ValueError("on_unreachable must be 'raise' or 'nan'")
    beta, gamma, z0 = check_pose(beta, gamma, z0)
    signs = np.array([1.0 if m == "out" else -1.0 for m in modes])
    chords = branch_chords(design, beta, gamma, z0)
    reach = np.hypot(chords[..., 0], chords[..., 1]) / (2 * design.l)
    bad = reach > 1 + 1e-12
    if bad.any():
        if on_unreachable == "raise":
            inverse_kinematics(beta, gamma, z0, design, modes=modes)  # names branch and pose
            raise UnreachablePoseError("a branch cannot reach a pose")  # pragma: no cover
        chords = np.where(bad[..., None], np.nan, chords)
    dc = _chord_derivatives(beta, gamma, z0, design)
    p, T, r, q = _branch_terms(chords, design, signs)
    G = np.einsum("...ik,...ikj->...ij", p, dc)
    G_act = np.einsum("...ik,...ikj->...ij", chords, dc)
    with np.errstate(divide="ignore", invalid="ignore"):
        J = G / T[..., None]
        J_act = 2.0 * signs[:, None] * G_act / (r * q)[..., None]
    h, v = chords[..., 0], chords[..., 1]
    psi_d = np.arctan2(v - p[..., 1], h - p[..., 0])
    psi_p = np.arctan2(p[..., 1], p[..., 0])
    theta = _wrap(np.where(BRANCH_SIGN < 0, np.pi - psi_d, psi_d))
    return VelocityMatrices(T=T, G=G, J=J, G_actuated=G_act, J_actuated=J_act, theta=theta,
                            joint=_wrap(psi_d - psi_p), reach=reach)


def input_jacobian(beta, gamma, z0, design: Design = PAPER_DESIGN, modes=DEFAULT_MODES):
    """J = T^-1 G = d[theta13, theta23, theta32, theta42]/d[beta, gamma, z0] (eq 30).

    Shape (..., 4, 3); columns rad/rad, rad/rad, rad/mm.
    """
    return velocity_matrices(beta, gamma, z0, design, modes).J


def actuated_joint_jacobian(beta, gamma, z0, design: Design = PAPER_DESIGN,
                            modes=DEFAULT_MODES):
    """d phi / d[beta, gamma, z0] of the actuated relative middle-joint angles.

    phi_i = ``inverse_kinematics(...).joint`` (distal minus proximal link angle);
    dphi_i/dx = -(c_i . dc_i/dx) / (l^2 sin phi_i). Shape (..., 4, 3).
    """
    return velocity_matrices(beta, gamma, z0, design, modes).J_actuated


def tool_tip_jacobian(beta, gamma, z0, design: Design = PAPER_DESIGN):
    """dD/d[beta, gamma, z0] of the tool tip D = P + R [0 0 H]^T (eqs 27–28).

    D = (H sb cg + z0 tb, -H sg, H cb cg + z0); shape (..., 3, 3), rows X, Y, Z,
    columns mm/rad, mm/rad, mm/mm.
    """
    beta, gamma, z0 = check_pose(beta, gamma, z0)
    H = design.H
    cb, sb, cg, sg = np.cos(beta), np.sin(beta), np.cos(gamma), np.sin(gamma)
    zero = np.zeros_like(cb)
    return np.stack([
        np.stack([H * cb * cg + z0 / cb ** 2, -H * sb * sg, sb / cb], -1),
        np.stack([zero, -H * cg, zero], -1),
        np.stack([-H * sb * cg, -H * cb * sg, np.ones_like(cb)], -1),
    ], -2)


def scale_columns(matrix, length):
    """Multiply the z0 column by a characteristic length [mm]: rad/mm -> rad per
    (z0 / length), making a J or a G/length^2 dimensionless. Shape kept."""
    out = np.array(matrix, float, copy=True)
    out[..., 2] *= length
    return out


# ---------------------------------------------------------------------------
# Symbolic derivation (sympy) and its numeric form
# ---------------------------------------------------------------------------

@lru_cache(maxsize=None)
@_deterministic
def velocity_matrices_symbolic():
    """T, G of eq 29 by differentiating the derived loop equations (sympy).

    Uses :func:`urr2rru.symbolic.branch_loop_equations` (branch 4 there is written
    with eq 16's a4 = e1 cb - e2 + z0 tb and the term (a4 + l c42)^2, which as a
    function of the pose and theta42 is the corrected reading of eq 24). Returns
    (T_diagonal: list of 4 exprs, G: 4x3 sympy Matrix) with T = -1/2 dF/dtheta and
    G = 1/2 dF/d(beta, gamma, z0) (the paper's scale).
    """
    import sympy as sp

    from . import symbolic
    s = symbolic.symbols()
    F = symbolic.branch_loop_equations()
    inputs = [s[n] for n in ("theta13", "theta23", "theta32", "theta42")]
    x = [s["beta"], s["gamma"], s["z0"]]
    T = [sp.simplify(-sp.diff(F[i], inputs[i]) / 2) for i in range(4)]
    G = sp.Matrix(4, 3, lambda i, j: sp.simplify(sp.diff(F[i], x[j]) / 2))
    return T, G


@lru_cache(maxsize=None)
def velocity_matrices_lambdified():
    """Numeric (numpy) functions of the symbolic T and G, cached.

    Returns f(beta, gamma, z0, theta (..., 4), design) -> (T (..., 4), G (..., 4, 3)).
    """
    import sympy as sp

    from . import symbolic
    s = symbolic.symbols()
    T, G = velocity_matrices_symbolic()
    args = [s[n] for n in ("beta", "gamma", "z0", "theta13", "theta23", "theta32", "theta42",
                           "l", "e1", "e2")]
    fT = sp.lambdify(args, T, "numpy")
    fG = sp.lambdify(args, [list(G.row(i)) for i in range(4)], "numpy")

    def evaluate(beta, gamma, z0, theta, design: Design = PAPER_DESIGN):
        beta, gamma, z0 = check_pose(beta, gamma, z0)
        theta = np.asarray(theta, float)
        a = (beta, gamma, z0, *(theta[..., i] for i in range(4)), design.l, design.e1,
             design.e2)
        shape = beta.shape
        Tv = np.stack([np.broadcast_to(np.asarray(t, float), shape) for t in fT(*a)], -1)
        Gv = np.stack([np.stack([np.broadcast_to(np.asarray(g, float), shape) for g in row], -1)
                       for row in fG(*a)], -2)
        return Tv, Gv

    return evaluate
