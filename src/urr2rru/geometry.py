"""Frames, points and rotation of the 2URR-2RRU mechanism (paper §1, eqs 8–17).

Conventions (paper §1, Fig. 2): the fixed frame O-XYZ has its origin at the
midpoint of B1B2, X along OB4, Y along OB2 and Z pointing down; the moving
frame o-uvw has its origin at the midpoint of A1A2, u along oA4, v along oA2.
Inside the package angles are in radians and lengths in millimetres.

A pose is (beta, gamma, z0): the platform turns by beta about Y and then by
gamma about its own u axis, R = R_Y(beta) R_u(gamma) (eq 8), and its origin is
P = (z0 tan(beta), 0, z0) (the parasitic motion of §3.1).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .errors import InvalidDesignError, InvalidPoseError

__all__ = [
    "Design",
    "PAPER_DESIGN",
    "check_pose",
    "rotation_matrix",
    "platform_origin",
    "base_points",
    "platform_points_local",
    "platform_points",
    "tool_tip",
    "branch_chords",
]


@dataclass(frozen=True)
class Design:
    """Dimensions of a 2URR-2RRU mechanism (paper §3.1 and §6).

    Parameters
    ----------
    l : float
        Length of every link between two joints of a branch [mm] (paper: 400).
    e1 : float
        Half-diagonal of the platform square, oA_i [mm] (paper: 250).
    e2 : float
        Half-diagonal of the base square, OB_i [mm] (paper: 400).
    H : float
        Tool length, from o along w to the tool tip [mm] (paper: 50, §3.4).
    joint_limit : float
        Largest joint transmission angle theta_Timax [rad] (paper: 50 deg, §6).
    """

    l: float = 400.0
    e1: float = 250.0
    e2: float = 400.0
    H: float = 50.0
    joint_limit: float = field(default=float(np.radians(50.0)))

    def __post_init__(self):
        for name in ("l", "e1", "e2", "H", "joint_limit"):
            value = getattr(self, name)
            try:
                value = float(value)
            except (TypeError, ValueError):
                raise InvalidDesignError(f"design: {name} must be a number, got {value!r}") from None
            if not np.isfinite(value):
                raise InvalidDesignError(f"design: {name} must be finite, got {value}")
            object.__setattr__(self, name, value)
        for name in ("l", "e1", "e2"):
            if getattr(self, name) <= 0:
                raise InvalidDesignError(
                    f"design: {name} must be positive (millimetres), got {getattr(self, name)}"
                )
        if self.H < 0:
            raise InvalidDesignError(f"design: H must be >= 0 mm, got {self.H}")
        if not 0 < self.joint_limit <= np.pi / 2:
            raise InvalidDesignError(
                "design: joint_limit must be in (0, pi/2] radians, got "
                f"{self.joint_limit} (pass radians, e.g. numpy.radians(50))"
            )
        if abs(self.e2 - self.e1) >= 2 * self.l:
            raise InvalidDesignError(
                f"design: |e2 - e1| = {abs(self.e2 - self.e1):g} mm >= 2l = {2 * self.l:g} mm, "
                "so no branch can reach the platform at any pose"
            )


PAPER_DESIGN = Design()
"""The dimensions used in the paper: l = 400, e1 = 250, e2 = 400, H = 50 mm,
joint limit 50 deg."""


def check_pose(beta, gamma, z0):
    """Validate and broadcast a pose (beta, gamma, z0) [rad, rad, mm].

    Returns the three arrays broadcast to one shape. Raises
    :class:`InvalidPoseError` for non-finite values, z0 <= 0 (the platform
    must hang below the base, Z points down) or |beta|, |gamma| >= pi/2; the
    message hints at degrees passed as radians.
    """
    try:
        beta, gamma, z0 = np.broadcast_arrays(
            np.asarray(beta, dtype=float), np.asarray(gamma, dtype=float),
            np.asarray(z0, dtype=float))
    except ValueError as exc:
        raise InvalidPoseError(f"pose: beta, gamma and z0 do not broadcast: {exc}") from None
    for name, value in (("beta", beta), ("gamma", gamma), ("z0", z0)):
        bad = ~np.isfinite(value)
        if bad.any():
            raise InvalidPoseError(
                f"pose: {name} is not finite at {int(bad.sum())} of {value.size} poses "
                f"(first at index {_first(bad)})")
    for name, value in (("beta", beta), ("gamma", gamma)):
        bad = np.abs(value) >= np.pi / 2
        if bad.any():
            raise InvalidPoseError(
                f"pose: |{name}| must be < pi/2 rad (90 deg); got {value[bad].flat[0]:g} at "
                f"index {_first(bad)} (angles are in radians inside the package)")
    bad = z0 <= 0
    if bad.any():
        raise InvalidPoseError(
            f"pose: z0 must be > 0 mm (Z points down from the base); got {z0[bad].flat[0]:g} "
            f"at index {_first(bad)}")
    return beta, gamma, z0


def _first(mask):
    index = np.argwhere(mask)[0]
    return tuple(int(i) for i in index) if mask.ndim else ()


def rotation_matrix(beta, gamma):
    """R = R_Y(beta) R_u(gamma), the platform orientation (eq 8).

    Returns an array of shape (..., 3, 3); columns are the u, v, w axes in
    the fixed frame.
    """
    beta, gamma = np.broadcast_arrays(np.asarray(beta, float), np.asarray(gamma, float))
    cb, sb, cg, sg = np.cos(beta), np.sin(beta), np.cos(gamma), np.sin(gamma)
    zero = np.zeros_like(cb)
    return np.stack([
        np.stack([cb, sb * sg, sb * cg], -1),
        np.stack([zero, cg, -sg], -1),
        np.stack([-sb, cb * sg, cb * cg], -1),
    ], -2)


def platform_origin(beta, z0):
    """P = (z0 tan(beta), 0, z0), the origin o in the fixed frame (§3.1)."""
    beta, z0 = np.broadcast_arrays(np.asarray(beta, float), np.asarray(z0, float))
    return np.stack([z0 * np.tan(beta), np.zeros_like(z0), z0], -1)


def base_points(design: Design = PAPER_DESIGN):
    """B1..B4 in the fixed frame, shape (4, 3) (eq 15: the origins p_i)."""
    e2 = design.e2
    return np.array([[0.0, -e2, 0.0], [0.0, e2, 0.0], [-e2, 0.0, 0.0], [e2, 0.0, 0.0]])


def platform_points_local(design: Design = PAPER_DESIGN):
    """A1..A4 in the moving frame, shape (4, 3) (eq 9: b_i^A)."""
    e1 = design.e1
    return np.array([[0.0, -e1, 0.0], [0.0, e1, 0.0], [-e1, 0.0, 0.0], [e1, 0.0, 0.0]])


def platform_points(design: Design, beta, gamma, z0):
    """A1..A4 in the fixed frame, b_i = R b_i^A + P (eq 10), shape (..., 4, 3)."""
    R = rotation_matrix(beta, gamma)
    P = platform_origin(beta, z0)
    return np.einsum("...jk,ik->...ij", R, platform_points_local(design)) + P[..., None, :]


def tool_tip(design: Design, beta, gamma, z0):
    """Tool tip D = P + R [0, 0, H]^T in the fixed frame (eqs 27–28), shape (..., 3)."""
    R = rotation_matrix(beta, gamma)
    return platform_origin(beta, z0) + design.H * R[..., :, 2]


def branch_chords(design: Design, beta, gamma, z0):
    """Each branch's chord B_i -> A_i in its own branch plane, shape (..., 4, 2).

    Component 0 is horizontal, positive towards the mechanism's centre;
    component 1 is vertical, positive downwards (along Z). In the paper's
    symbols (eq 19, with a4 corrected, see the errata):

    - branch 1: (c1, a1) = (e2 - e1 cos(gamma), z0 sec(beta) - e1 sin(gamma))
    - branch 2: (-c2, a2) = (e2 - e1 cos(gamma), z0 sec(beta) + e1 sin(gamma))
    - branch 3: (a3, c3) = (e2 - e1 cos(beta) + x0, z0 + e1 sin(beta))
    - branch 4: (a4, c4) = (e2 - e1 cos(beta) - x0, z0 - e1 sin(beta))

    Branches 1, 2 lie in planes turned about Y by theta11 = theta21 = -beta
    (eq 11), which is why their vertical component is z0 sec(beta) - ...;
    branches 3, 4 lie in the XZ plane.
    """
    beta, gamma, z0 = np.broadcast_arrays(*(np.asarray(v, float) for v in (beta, gamma, z0)))
    e1, e2 = design.e1, design.e2
    cb, sb, cg, sg = np.cos(beta), np.sin(beta), np.cos(gamma), np.sin(gamma)
    w = z0 / cb
    x0 = z0 * np.tan(beta)
    h12 = e2 - e1 * cg
    h = np.stack([h12, h12, e2 - e1 * cb + x0, e2 - e1 * cb - x0], -1)
    v = np.stack([w - e1 * sg, w + e1 * sg, z0 + e1 * sb, z0 - e1 * sb], -1)
    return np.stack([h, v], -1)
