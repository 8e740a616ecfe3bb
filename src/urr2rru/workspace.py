"""Workspace (paper §6, eqs 35–37): reach, interference, singularity, joint-angle limit.

The workspace is searched in pose space (beta, gamma, z0) on a grid, in the
assembly mode of Table 1 (every elbow ``"out"``), under four conditions:

1. **Reach** (§6 (1)): every chord B_iA_i is at most 2l long
   (:func:`urr2rru.geometry.branch_chords`).
2. **Interference** (§6 (2)): the paper argues there is none; here it is checked
   as the smallest distance between link segments of different branches
   (:func:`branch_link_distance`).
3. **Singularity** (§6 (3), eq 35). Differentiating a branch's loop equation
   F = h^2 + v^2 - 2l (h cos psi + v sin psi) = 0 (eqs 21–24) in its input psi
   gives T_ii ∝ dF/dpsi = 2l (h sin psi - v cos psi) = 2l r sin(psi - phi),
   with (h, v) = r (cos phi, sin phi) the chord. It vanishes exactly when the
   distal link is along the chord: then the proximal link, chord minus distal
   link, is along it too, so the branch is stretched (r = 2l) or folded
   (r = 0). With the elbow half-angle delta = acos(r / 2l), psi - phi = -delta
   and |T_ii| / l^2 = |sin 2 delta| = |sin(bend)|, where bend = psi_p - psi_d
   is the relative angle of the two links (:func:`inverse_singularity_measure`).
   A pose is kept when every bend lies in [margin, pi - margin]
   (``SINGULARITY_MARGIN``), i.e. 2l sin(margin/2) <= r <= 2l cos(margin/2).
4. **Joint-angle limit** (eq 36): theta_Ti = acos(q_i . n_Ti / |q_i|) <= theta_Timax.
   The paper does not define q_i and n_Ti. For the revolute joints n_Ti cannot
   be the joint axis (every link is perpendicular to its revolute axes, the
   angle is identically 90 deg). The readings implemented (``READINGS``):

   - ``"base"``: at the base joints B_i, q_i = the proximal link B_i -> E_i and
     n_Ti = +Z, the base normal (a cone of half-angle theta_Timax about Z);
   - ``"platform"``: at the platform joints A_i, q_i = the distal link A_i -> E_i
     and n_Ti = -w, the platform normal pointing to the base;
   - ``"ends"``: both (8 angles). At beta = gamma = 0 it bounds both links to
     theta_Timax from the vertical, the reading under which eq 37's lower bound
     z0 >= 2l cos(theta_Timax) is a necessary condition;
   - ``"middle"``: at the actuated middle joint, the angle between the two
     links' directions (0 when the branch is straight);
   - ``"ujoint"``: each of the two rotation angles of the four U joints
     (B1, B2 of the URR branches, A3, A4 of the RRU branches), measured from
     the configuration where the link is along the mount normal. At B1, B2
     they are theta11 = -beta and the proximal link's angle from the
     branch-plane downward axis; at A3, A4, gamma and the distal link's angle
     about Y relative to the platform. (Hooke: cos(cone angle) = product of the
     cosines of the two, which ties this reading to ``"base"``/``"platform"``.)

Angles in radians, lengths in millimetres, degrees only in :func:`summary`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .errors import InvalidDesignError, InvalidPoseError
from .geometry import PAPER_DESIGN, Design, base_points, branch_chords, check_pose, tool_tip
from .position import _branch_axes

__all__ = [
    "READINGS",
    "VARIANTS",
    "SINGULARITY_MARGIN",
    "READING_LABELS",
    "eq37_box",
    "lowest_z0_derived",
    "wide_box",
    "grid_axes",
    "branch_plane_angles",
    "inverse_singularity_measure",
    "singular_loci_residuals",
    "reach_and_regular",
    "joint_angles",
    "largest_joint_angle",
    "branch_points",
    "segment_distance",
    "branch_link_distance",
    "tool_tip_jacobian_determinant",
    "WorkspaceResult",
    "search",
]

READINGS = ("base", "platform", "ends", "middle", "ujoint")
VARIANTS = ("reach",) + READINGS
READING_LABELS = {
    "reach": "reach + singularity only",
    "base": "cone at base joints (link vs +Z)",
    "platform": "cone at platform joints (link vs -w)",
    "ends": "cones at base and platform joints",
    "middle": "angle between the links at the middle joint",
    "ujoint": "the two angles of each U joint",
}
SINGULARITY_MARGIN = float(np.radians(5.0))
"""Default exclusion margin of the inverse singularity: every branch's bend angle
(between its two links) must lie in [margin, pi - margin], i.e. |T_ii| / l^2 >=
sin(margin) = 0.087."""

def eq37_box(design: Design = PAPER_DESIGN):
    """The pose ranges of eq 37 for a design: dict of (low, high) [rad, rad, mm].

    -theta_Timax <= beta, gamma <= theta_Timax and
    2l cos(theta_Timax) <= z0 <= sqrt(4l^2 - (e2 - e1)^2).
    """
    t, l = design.joint_limit, design.l
    return {"beta": (-t, t), "gamma": (-t, t),
            "z0": (2 * l * np.cos(t), float(np.sqrt(4 * l * l - (design.e2 - design.e1) ** 2)))}


def wide_box(design: Design = PAPER_DESIGN, angle=np.radians(85.0)):
    """A box wider than eq 37, to show what eq 37 cuts off: |beta|, |gamma| <= angle,
    l/100 <= z0 <= 2l (the reach bound of every branch's vertical span)."""
    return {"beta": (-angle, angle), "gamma": (-angle, angle),
            "z0": (design.l / 100, 2 * design.l)}


def lowest_z0_derived(design: Design = PAPER_DESIGN):
    """The smallest z0 at beta = gamma = 0 with both links of a branch within theta_Timax
    of the vertical (readings "ends", "platform"; the reading behind eq 37's lower bound) [mm].

    At beta = gamma = 0 every branch spans h = e2 - e1 across and z0 down. With the link
    tilts a1, a2 from the vertical, h = l (sin a1 + sin a2) and z0 = l (cos a1 + cos a2);
    z0 is smallest when the chord is shortest, i.e. |a1 - a2| largest: one link at the
    limit t, the other at asin(h / l - sin t):
    z0_min = l cos t + l sqrt(1 - (h / l - sin t)^2), against the printed 2l cos t (which
    needs h = 0). Requires h <= 2 l sin t (else no pose at beta = gamma = 0 satisfies
    the limit: raises InvalidDesignError).
    """
    t, l, h = design.joint_limit, design.l, design.e2 - design.e1
    if abs(h) > 2 * l * np.sin(t):
        raise InvalidDesignError(
            f"design: |e2 - e1| = {abs(h):g} mm > 2l sin(theta_Timax) = {2 * l * np.sin(t):g} mm,"
            " no pose at beta = gamma = 0 keeps both links within the joint-angle limit")
    return float(l * np.cos(t) + l * np.sqrt(1 - (abs(h) / l - np.sin(t)) ** 2))


def grid_axes(box, step_angle, step_length):
    """Three 1-D grid axes covering a box {"beta", "gamma", "z0": (low, high)}, ends included.

    Steps in radians and millimetres; the number of points is the smallest that keeps the
    spacing at most the step. Raises InvalidPoseError for non-positive steps or empty ranges.
    """
    for name, step in (("step_angle", step_angle), ("step_length", step_length)):
        if not (np.isfinite(step) and step > 0):
            raise InvalidPoseError(f"grid: {name} must be a positive finite number, got {step}")
    axes = []
    for name, step in (("beta", step_angle), ("gamma", step_angle), ("z0", step_length)):
        low, high = (float(v) for v in box[name])
        if not (np.isfinite(low) and np.isfinite(high) and high >= low):
            raise InvalidPoseError(f"grid: {name} range must be finite with low <= high, "
                                   f"got ({low}, {high})")
        n = int(np.ceil((high - low) / step - 1e-9)) + 1
        axes.append(np.linspace(low, high, n))
    check_pose(axes[0][[0, -1]], axes[1][[0, -1]], axes[2][[0, -1]])
    return tuple(axes)


def branch_plane_angles(beta, gamma, z0, design: Design = PAPER_DESIGN):
    """Chord length and link angles of each branch in its plane, elbow-out mode (eq 19).

    Returns (r, psi_distal, psi_proximal), each (..., 4): r = |B_iA_i| [mm], the angles
    [rad] of the distal and proximal links from the inward horizontal towards +Z
    (psi_distal is the paper's input angle up to its per-branch convention, see
    :mod:`urr2rru.position`). NaN angles where r > 2l (unreachable).
    """
    chords = branch_chords(design, beta, gamma, z0)
    h, v = chords[..., 0], chords[..., 1]
    r = np.hypot(h, v)
    phi = np.arctan2(v, h)
    with np.errstate(invalid="ignore"):
        delta = np.arccos(np.where(r <= 2 * design.l, r / (2 * design.l), np.nan))
    return r, phi - delta, phi + delta


def inverse_singularity_measure(beta, gamma, z0, design: Design = PAPER_DESIGN):
    """|T_ii| / l^2 = |sin(psi_p - psi_d)| of each branch (eq 35, §5), shape (..., 4).

    Zero exactly at the inverse singularities (branch stretched, r = 2l, or folded,
    r = 0); 1 when the two links are perpendicular. NaN where unreachable.
    """
    _, psi_d, psi_p = branch_plane_angles(beta, gamma, z0, design)
    return np.abs(np.sin(psi_p - psi_d))


def singular_loci_residuals(theta, beta, gamma, z0, design: Design = PAPER_DESIGN):
    """Eq 35 derived: the four conditions T_ii = 0 solved for z0, as residuals [mm].

    ``theta`` = (..., 4) inputs [theta13, theta23, theta32, theta42] [rad] (paper's
    convention, a4 corrected: theta42 from -X). Returns z0 - z0_i^sing, where (from
    dF/dpsi = 0, i.e. tan psi_i = v_i / h_i):

    - z0 = cb (t13 (e2 - e1 cg) + e1 sg)
    - z0 = cb (t23 (e1 cg - e2) - e1 sg)
    - z0 = (t32 (e2 - e1 cb) - e1 sb) / (1 - tb t32)
    - z0 = (e1 sb + t42 (e2 - e1 cb)) / (1 + tb t42)

    Zero where the branch is singular at (beta, gamma, z0) with these inputs.
    """
    theta = np.asarray(theta, float)
    e1, e2 = design.e1, design.e2
    cb, sb, tb = np.cos(beta), np.sin(beta), np.tan(beta)
    cg, sg = np.cos(gamma), np.sin(gamma)
    t = np.tan(theta)
    with np.errstate(divide="ignore", invalid="ignore"):
        z = np.stack([
            cb * (t[..., 0] * (e2 - e1 * cg) + e1 * sg),
            cb * (t[..., 1] * (e1 * cg - e2) - e1 * sg),
            (t[..., 2] * (e2 - e1 * cb) - e1 * sb) / (1 - tb * t[..., 2]),
            (e1 * sb + t[..., 3] * (e2 - e1 * cb)) / (1 + tb * t[..., 3]),
        ], -1)
    return np.asarray(z0, float)[..., None] - z


def _check_margin(margin):
    if not (np.isfinite(margin) and 0 <= margin < np.pi / 2):
        raise InvalidDesignError(f"singularity margin must be in [0, pi/2) rad, got {margin}")


def reach_and_regular(beta, gamma, z0, design: Design = PAPER_DESIGN,
                      margin=SINGULARITY_MARGIN):
    """Conditions (1) and (3): every branch reaches and is away from its inverse singularity.

    True where 2l sin(margin/2) <= |B_iA_i| <= 2l cos(margin/2) for all four branches
    (bend angle in [margin, pi - margin]); with margin = 0: 0 < r <= 2l. Shape (...).
    """
    _check_margin(margin)
    r = np.hypot(*np.moveaxis(branch_chords(design, beta, gamma, z0), -1, 0))
    two_l = 2 * design.l
    if margin == 0:
        return np.all((r <= two_l) & (r > 0), -1)
    return np.all((r <= two_l * np.cos(margin / 2)) & (r >= two_l * np.sin(margin / 2)), -1)


def _joint_angles_from_plane(beta, gamma, psi_d, psi_p, reading):
    """Closed forms of the joint angles from the branch-plane angles (see module docstring)."""
    beta = np.asarray(beta, float)[..., None]
    gamma = np.asarray(gamma, float)[..., None]
    cb, cg = np.cos(beta), np.cos(gamma)
    half = np.pi / 2
    if reading == "base":  # q = E - B, n = +Z: Z component of the link direction
        c = np.sin(psi_p) * np.concatenate([cb, cb, np.ones_like(cb), np.ones_like(cb)], -1)
        return np.arccos(np.clip(c, -1.0, 1.0))
    if reading == "platform":  # q = E - A, n = -w: (cos psi_d inward + sin psi_d down) . w
        c = np.concatenate([np.sin(psi_d[..., :1] - gamma), np.sin(psi_d[..., 1:2] + gamma),
                            cg * np.sin(psi_d[..., 2:3] + beta),
                            cg * np.sin(psi_d[..., 3:4] - beta)], -1)
        return np.arccos(np.clip(c, -1.0, 1.0))
    if reading == "ends":
        return np.concatenate([_joint_angles_from_plane(beta[..., 0], gamma[..., 0], psi_d,
                                                        psi_p, "base"),
                               _joint_angles_from_plane(beta[..., 0], gamma[..., 0], psi_d,
                                                        psi_p, "platform")], -1)
    if reading == "middle":
        return np.abs(psi_p - psi_d)
    if reading == "ujoint":  # [B1: theta11, link; B2: theta11, link; A3: gamma, link; A4: ...]
        b, g = np.broadcast_arrays(np.abs(beta[..., 0]), np.abs(gamma[..., 0]), psi_p[..., 0])[:2]
        def angle(x):  # |x| wrapped to [0, pi]
            return np.arccos(np.clip(np.cos(x), -1.0, 1.0))
        return np.stack([b, angle(half - psi_p[..., 0]), b, angle(half - psi_p[..., 1]),
                         g, angle(beta[..., 0] + psi_d[..., 2] - half),
                         g, angle(beta[..., 0] - psi_d[..., 3] + half)], -1)
    raise ValueError(f"reading must be one of {READINGS}, got {reading!r}")


def joint_angles(beta, gamma, z0, design: Design = PAPER_DESIGN, reading="ends"):
    """The joint angles theta_Ti of eq 36 under one reading (see ``READINGS``) [rad].

    Shape (..., k): k = 4 (base, platform, middle; branches 1–4) or 8 (ends: base 1–4
    then platform 1–4; ujoint: two angles of U joints B1, B2, A3, A4). NaN where a
    branch cannot reach. Elbow-out mode.
    """
    if reading not in READINGS:
        raise ValueError(f"reading must be one of {READINGS}, got {reading!r}")
    beta, gamma, z0 = check_pose(beta, gamma, z0)
    _, psi_d, psi_p = branch_plane_angles(beta, gamma, z0, design)
    return _joint_angles_from_plane(beta, gamma, psi_d, psi_p, reading)


def largest_joint_angle(beta, gamma, z0, design: Design = PAPER_DESIGN, reading="ends"):
    """max_i theta_Ti (eq 36) under a reading [rad], shape (...); NaN where unreachable."""
    return np.max(joint_angles(beta, gamma, z0, design, reading), axis=-1)


# ---------------------------------------------------------------------------
# Interference: distances between the links of different branches
# ---------------------------------------------------------------------------



def branch_points(beta, gamma, z0, design: Design = PAPER_DESIGN):
    """Base joint B_i, elbow E_i and platform joint A_i of each branch, (..., 4, 3, 3) [mm].

    Axis -2 is (B, E, A). Elbow-out mode; NaN where unreachable.
    """
    beta, gamma, z0 = check_pose(beta, gamma, z0)
    chords = branch_chords(design, beta, gamma, z0)
    _, _, psi_p = branch_plane_angles(beta, gamma, z0, design)
    inward, down = _branch_axes(beta)
    B = np.broadcast_to(base_points(design), inward.shape)
    E = B + design.l * (np.cos(psi_p)[..., None] * inward + np.sin(psi_p)[..., None] * down)
    A = B + chords[..., 0, None] * inward + chords[..., 1, None] * down
    return np.stack([B, E, A], -2)


def segment_distance(p0, p1, q0, q1):
    """Smallest distance between segments [p0, p1] and [q0, q1], arrays (..., 3) -> (...).

    Closed form of the closest points (clamped parameters s, t in [0, 1]), after
    Ericson, Real-Time Collision Detection, §5.1.9; degenerate segments handled.
    """
    d1, d2, r = p1 - p0, q1 - q0, p0 - q0
    a = np.einsum("...k,...k->...", d1, d1)
    e = np.einsum("...k,...k->...", d2, d2)
    f = np.einsum("...k,...k->...", d2, r)
    c = np.einsum("...k,...k->...", d1, r)
    b = np.einsum("...k,...k->...", d1, d2)
    denom = a * e - b * b
    tiny = 1e-12 * np.maximum(a * e, 1e-300)
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.where(denom > tiny, np.clip((b * f - c * e) / denom, 0, 1), 0.0)
        s = np.where(a > 0, s, 0.0)
        t = np.where(e > 0, (b * s + f) / e, 0.0)
        s_lo = np.where(a > 0, np.clip(-c / a, 0, 1), 0.0)
        s_hi = np.where(a > 0, np.clip((b - c) / a, 0, 1), 0.0)
    s = np.where(t < 0, s_lo, np.where(t > 1, s_hi, s))
    t = np.clip(t, 0, 1)
    gap = p0 + s[..., None] * d1 - q0 - t[..., None] * d2
    return np.sqrt(np.einsum("...k,...k->...", gap, gap))


_PAIRS = [(i, j) for i in range(4) for j in range(i + 1, 4)]


def branch_link_distance(beta, gamma, z0, design: Design = PAPER_DESIGN):
    """Smallest distance between any link of one branch and any link of another [mm], (...).

    Links are the segments B_iE_i and E_iA_i (zero thickness). The platform
    joints of adjacent branches are sqrt(2) e1 apart, which bounds the result
    from above. NaN where a branch cannot reach.
    """
    pts = branch_points(beta, gamma, z0, design)
    out = None
    for i, j in _PAIRS:
        for li in range(2):
            for lj in range(2):
                d = segment_distance(pts[..., i, li, :], pts[..., i, li + 1, :],
                                     pts[..., j, lj, :], pts[..., j, lj + 1, :])
                out = d if out is None else np.fmin(out, d)
    return out


# ---------------------------------------------------------------------------
# Tool-tip volume element
# ---------------------------------------------------------------------------

def tool_tip_jacobian_determinant(beta, gamma, z0, design: Design = PAPER_DESIGN):
    """det d(D)/d(beta, gamma, z0) of the tool tip D of eq 28 [mm^2 / rad^2].

    With D = (H sb cg + z0 tb, -H sg, H cb cg + z0), expanding along the Y row
    (only dD_y/dgamma = -H cg is non-zero there):
    det = -H cg sec(beta) (H cg + z0 sec(beta)). Zero for H = 0: without a tool the
    reachable points P = (z0 tb, 0, z0) fill a plane region (y0 = 0), volume 0.
    """
    beta, gamma, z0 = check_pose(beta, gamma, z0)
    H = design.H
    sec = 1 / np.cos(beta)
    return -H * np.cos(gamma) * sec * (H * np.cos(gamma) + z0 * sec)


# ---------------------------------------------------------------------------
# The grid search (Fig. 8)
# ---------------------------------------------------------------------------

@dataclass
class WorkspaceResult:
    """The workspace on a grid of poses.

    Attributes
    ----------
    beta, gamma, z0 : 1-D grid axes [rad, rad, mm].
    regular : bool (nb, ng, nz): reachable and away from the inverse singularity.
    largest : dict reading -> float32 (nb, ng, nz), the largest joint angle under
        that reading [rad], NaN where not ``regular``.
    design, margin : what was searched.
    """

    beta: np.ndarray
    gamma: np.ndarray
    z0: np.ndarray
    regular: np.ndarray
    largest: dict
    design: Design = PAPER_DESIGN
    margin: float = SINGULARITY_MARGIN
    readings: tuple = field(default=READINGS)

    @property
    def cell(self):
        """Grid spacing (dbeta, dgamma, dz0) [rad, rad, mm] (0 on a one-point axis)."""
        return tuple(float(a[1] - a[0]) if a.size > 1 else 0.0
                     for a in (self.beta, self.gamma, self.z0))

    def _weights(self):
        """Trapezoid weights of the three axes (half a cell at each end of an axis)."""
        out = []
        for a in (self.beta, self.gamma, self.z0):
            w = np.gradient(a) if a.size > 1 else np.zeros(1)
            if a.size > 1:
                w[0], w[-1] = (a[1] - a[0]) / 2, (a[-1] - a[-2]) / 2
            out.append(w)
        return out

    def mask(self, variant="ends", limit=None):
        """Boolean (nb, ng, nz) of the poses in a variant's workspace.

        ``variant`` is "reach" or a reading; ``limit`` the joint-angle limit [rad]
        (default: the design's theta_Timax).
        """
        if variant == "reach":
            return self.regular
        if variant not in self.largest:
            raise ValueError(f"variant must be one of {('reach',) + tuple(self.largest)}, "
                             f"got {variant!r}")
        limit = self.design.joint_limit if limit is None else limit
        with np.errstate(invalid="ignore"):
            return self.largest[variant] <= np.float32(limit)

    def poses(self, variant="ends", limit=None):
        """The workspace poses as three 1-D arrays (beta, gamma, z0)."""
        ib, ig, iz = np.nonzero(self.mask(variant, limit))
        return self.beta[ib], self.gamma[ig], self.z0[iz]

    def pose_volume(self, variant="ends", limit=None):
        """Pose-space volume [rad^2 mm]: the poses counted with trapezoid cell weights."""
        wb, wg, wz = self._weights()
        m = self.mask(variant, limit)
        return float(np.einsum("ijk,i,j,k->", m.astype(float), wb, wg, wz))

    def tool_tip_volume(self, variant="ends", limit=None):
        """Volume of the tool-tip point set [mm^3]: sum of |det dD/dpose| x cell weight.

        Exact in the limit of a fine grid when the map pose -> tool tip is one to
        one on the workspace (its determinant never vanishes for H > 0, |gamma| < 90°).
        """
        wb, wg, wz = self._weights()
        ib, ig, iz = np.nonzero(self.mask(variant, limit))
        if ib.size == 0:
            return 0.0
        det = tool_tip_jacobian_determinant(self.beta[ib], self.gamma[ig], self.z0[iz],
                                            self.design)
        return float(np.sum(np.abs(det) * wb[ib] * wg[ig] * wz[iz]))

    def touches_box(self, variant="ends", limit=None):
        """Which faces of the searched box the workspace touches (cut off by the box)."""
        m = self.mask(variant, limit)
        faces = {}
        for k, name in enumerate(("beta", "gamma", "z0")):
            first = np.take(m, 0, axis=k)
            last = np.take(m, -1, axis=k)
            faces[f"{name}_low"] = bool(first.any())
            faces[f"{name}_high"] = bool(last.any())
        return faces

    def summary(self, variant="ends", limit=None):
        """JSON-ready summary: points, ranges (degrees, mm), tool-tip extents, volumes."""
        b, g, z = self.poses(variant, limit)
        out = {"points": int(b.size), "reading": READING_LABELS.get(variant, variant)}
        if b.size == 0:
            out.update(beta_deg=None, gamma_deg=None, z0_mm=None,
                       tool_tip_mm={"x": None, "y": None, "z": None},
                       pose_volume_deg2_mm=0.0, tool_tip_volume_mm3=0.0)
            return out
        tip = tool_tip(self.design, b, g, z)

        def rng(v):
            return [float(np.min(v)), float(np.max(v))]

        out.update(
            beta_deg=rng(np.degrees(b)), gamma_deg=rng(np.degrees(g)), z0_mm=rng(z),
            tool_tip_mm={"x": rng(tip[:, 0]), "y": rng(tip[:, 1]), "z": rng(tip[:, 2])},
            pose_volume_deg2_mm=self.pose_volume(variant, limit) * np.degrees(1.0) ** 2,
            tool_tip_volume_mm3=self.tool_tip_volume(variant, limit),
            touches_box=self.touches_box(variant, limit))
        return out


def _search_block(cb, sb, cg, sg, z, design, lo, hi, readings):
    """Kernel of :func:`search` on one slab: ok mask and, per reading, the smallest cosine.

    No trigonometric function per pose: with cos(delta) = r / 2l, sin(delta) =
    sqrt(1 - cos^2), (cos phi, sin phi) = (h, v) / r, the link angles' sines and
    cosines are sin psi_p = v/2l + h sin(delta)/r, sin psi_d = v/2l - h sin(delta)/r,
    cos psi_d = h/2l + v sin(delta)/r. Every joint angle of every reading is an
    arccos of such a product (see :func:`_joint_angles_from_plane`), so the largest is
    arccos of the smallest cosine (for "middle", 2 arccos of the smallest r / 2l).
    """
    l, e1, e2 = design.l, design.e1, design.e2
    inv = 1.0 / (2 * l)
    w = z / cb
    x0 = w * sb
    h12 = e2 - e1 * cg + 0 * w
    es = e1 * sg
    ecb, esb = e2 - e1 * cb, e1 * sb
    chords = ((h12, w - es), (h12, w + es), (ecb + x0, z + esb), (ecb - x0, z - esb))
    ok = None
    sp, sd, cd, cmax = [], [], [], None
    for h, v in chords:
        r = np.sqrt(h * h + v * v)
        good = (r <= hi) & (r >= lo) & (r > 0)
        ok = good if ok is None else ok & good
        c = r * inv
        cmin_branch = c
        with np.errstate(divide="ignore", invalid="ignore"):
            k = np.sqrt(np.maximum(1.0 - c * c, 0.0)) / r
        sp.append(v * inv + h * k)
        sd.append(v * inv - h * k)
        cd.append(h * inv + v * k)
        cmax = cmin_branch if cmax is None else np.minimum(cmax, cmin_branch)
    out = {}
    need = set(readings)
    base = plat = None
    if need & {"base", "ends"}:
        base = np.minimum(np.minimum(sp[0], sp[1]) * cb, np.minimum(sp[2], sp[3]))
    s3 = sd[2] * cb + cd[2] * sb  # sin(psi_d3 + beta)
    s4 = sd[3] * cb - cd[3] * sb  # sin(psi_d4 - beta)
    if need & {"platform", "ends"}:
        plat = np.minimum(np.minimum(sd[0] * cg - cd[0] * sg, sd[1] * cg + cd[1] * sg),
                          cg * np.minimum(s3, s4))
    for reading in readings:
        if reading == "base":
            out[reading] = base
        elif reading == "platform":
            out[reading] = plat
        elif reading == "ends":
            out[reading] = np.minimum(base, plat)
        elif reading == "middle":
            out[reading] = cmax
        elif reading == "ujoint":
            out[reading] = np.minimum(np.minimum(np.minimum(cb, cg), np.minimum(sp[0], sp[1])),
                                      np.minimum(s3, s4))
    return np.broadcast_to(ok, np.broadcast_shapes(ok.shape, cb.shape)), out


def search(beta_axis, gamma_axis, z0_axis, design: Design = PAPER_DESIGN,
           margin=SINGULARITY_MARGIN, readings=READINGS, chunk=1 << 16):
    """Search the grid beta_axis x gamma_axis x z0_axis (Fig. 8), vectorized.

    Evaluates the reach and singularity conditions and the largest joint angle of
    every reading on whole slabs of about ``chunk`` poses at a time (one numpy
    pass per slab, no loop per pose; peak memory grows with ``chunk``, not with the
    grid). Returns a :class:`WorkspaceResult`.
    """
    _check_margin(margin)
    for r in readings:
        if r not in READINGS:
            raise ValueError(f"reading must be one of {READINGS}, got {r!r}")
    axes = [np.asarray(a, float).ravel() for a in (beta_axis, gamma_axis, z0_axis)]
    if any(a.size == 0 for a in axes):
        raise InvalidPoseError("grid: every axis needs at least one value")
    b_ax, g_ax, z_ax = axes
    check_pose(b_ax, 0.0, 1.0)
    check_pose(0.0, g_ax, 1.0)
    check_pose(0.0, 0.0, z_ax)
    nb, ng, nz = b_ax.size, g_ax.size, z_ax.size
    regular = np.zeros((nb, ng, nz), bool)
    largest = {r: np.full((nb, ng, nz), np.nan, np.float32) for r in readings}
    per = max(1, int(chunk) // (ng * nz))
    two_l = 2 * design.l
    lo = 0.0 if margin == 0 else two_l * np.sin(margin / 2)
    hi = two_l if margin == 0 else two_l * np.cos(margin / 2)
    cg, sg = np.cos(g_ax)[:, None], np.sin(g_ax)[:, None]
    z = z_ax[None, :]
    for s in range(0, nb, per):
        b = b_ax[s:s + per, None, None]
        ok, mins = _search_block(np.cos(b), np.sin(b), cg, sg, z, design, lo, hi, readings)
        regular[s:s + per] = ok
        for reading, m in mins.items():
            ang = np.arccos(np.clip(m, -1.0, 1.0))
            if reading == "middle":
                ang *= 2
            largest[reading][s:s + per] = np.where(ok, ang, np.nan)
    return WorkspaceResult(b_ax, g_ax, z_ax, regular, largest, design, float(margin),
                           tuple(readings))
