"""Self-motions of the paper's input model for a general design (beyond §5).

With the paper's four inputs (absolute distal-link angles, eq 20) held, the platform can
still move on two families of surfaces z0 = w* cos(beta), each a parallelogram linkage:
e2 = l (rotation about Y through O, w* = sqrt(l^2 - e1^2); the paper's design) and e1 = l
(rotation about u through P, w* = sqrt(l^2 - e2^2)) (:func:`self_motion_families`). The
paper's G also drops rank for every design on the curve beta = 0, z0 = z*
(:func:`beta_zero_rank_drop_heights`, a cubic in z0^2), an instantaneous singularity of the
paper's inputs only. The derivations are in the book's design chapter
(``notebooks/design.py``) and the singularity chapter.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..geometry import Design
from ..grid import axis
from ..singularity import parallelogram_height
from ..workspace import SINGULARITY_MARGIN
from ..workspace import largest_joint_angle
from ..workspace import reach_and_regular

__all__ = ["SELF_MOTION_RTOL", "SURFACE_STEP", "SelfMotion", "beta_zero_rank_drop_heights",
           "rank_drop_in_workspace", "self_motion_families", "self_motion_in_workspace"]

SELF_MOTION_RTOL = 1e-9
"""Relative tolerance of the conditions e2 = l and e1 = l."""

SURFACE_STEP = float(np.radians(0.5))
"""Step of the (beta, gamma) sample of a self-motion surface [rad]."""


@dataclass(frozen=True)
class SelfMotion:
    """One self-motion surface z0 = height cos(beta) of the paper's inputs.

    ``family`` is "e2 = l" or "e1 = l"; ``moving`` the pose coordinate that changes along
    the motion ("beta" or "gamma"); ``height`` is w* [mm]."""

    family: str
    moving: str
    height: float

    def z0(self, beta):
        """z0 [mm] of the surface at beta [rad]."""
        return self.height * np.cos(beta)


def self_motion_families(design: Design, rtol=SELF_MOTION_RTOL):
    """The self-motion surfaces of the paper's input model for ``design`` (a list, empty
    for a design with e2 != l and e1 != l)."""
    out = []
    l = design.l
    if abs(design.e2 - l) <= rtol * l and design.e1 < l:
        out.append(SelfMotion("e2 = l", "beta", parallelogram_height(design)))
    if abs(design.e1 - l) <= rtol * l and design.e2 < l:
        out.append(SelfMotion("e1 = l", "gamma", float(np.sqrt(l * l - design.e2 ** 2))))
    return out


def self_motion_in_workspace(design: Design, variants, margin=SINGULARITY_MARGIN,
                             step=SURFACE_STEP):
    """Whether a self-motion surface of ``design`` passes through the workspace of each
    variant ("reach" or a joint-angle reading of :mod:`urr2rru.workspace`).

    The surfaces are sampled on a (beta, gamma) grid of ``step`` over |beta|, |gamma| <=
    theta_Timax (z0 from the surface), and each sample tested with the workspace
    conditions. Returns {variant: bool}.
    """
    found = {v: False for v in variants}
    limit = design.joint_limit
    for motion in self_motion_families(design):
        b_axis = axis(-limit, limit, step, "beta")
        B, G = np.meshgrid(b_axis, b_axis, indexing="ij")
        Z = motion.z0(B)
        ok = reach_and_regular(B, G, Z, design, margin)
        if not ok.any():
            continue
        b, g, z = B[ok], G[ok], Z[ok]
        for v in variants:
            if v == "reach":
                found[v] = True
            else:
                with np.errstate(invalid="ignore"):
                    inside = largest_joint_angle(b, g, z, design, v) <= limit
                found[v] = found[v] or bool(np.any(inside))
    return found


def beta_zero_rank_drop_heights(design: Design):
    """The heights z* [mm] where the paper's G (eq 29) has no beta entry in the rows of
    branches 3, 4 at beta = gamma = 0, i.e. rank G = 2 on the curve beta = 0, z0 = z*
    (any gamma; module doc), elbows out. A list, lowest first.

    Closed form. At beta = gamma = 0 branch 3's chord is (h, v) = (e2 - e1, z0) with
    d(h, v)/dbeta = (z0, e1), and its proximal link is p = ((h - k v), (v + k h)) / 2 with
    k = q / r, q = sqrt(4 l^2 - r^2), r^2 = h^2 + z0^2 (:func:`urr2rru.geometry.branch_links`),
    so that G[3, beta] = p . (z0, e1) = (z0 e2 + k (h e1 - z0^2)) / 2. It vanishes where
    k (z0^2 - c) = z0 e2 with c = h e1, which squared is a cubic in t = z0^2:

        t^3 - (A + 2c - e2^2) t^2 + (2 A c + c^2 + e2^2 h^2) t - A c^2 = 0,  A = 4 l^2 - h^2;

    its real roots with 0 < t <= A (reachable) and t > c (k > 0, the elbow-out sign) are
    the heights (polished by Newton steps on the cubic; branch 4 is the mirror image).
    Tested against a sampled sign-change search of G[3, beta] from
    :func:`urr2rru.velocity.velocity_matrices`.
    """
    x, y = design.e1 / design.l, design.e2 / design.l   # in units of l
    h = y - x
    A, c = 4.0 - h * h, h * x
    coefficients = np.array([1.0, -(A + 2 * c - y * y), 2 * A * c + c * c + y * y * h * h,
                             -A * c * c])
    roots = np.roots(coefficients)
    t = roots.real[np.abs(roots.imag) <= 1e-7]  # a double root may come out complex
    derivative = np.polyder(coefficients)
    for _ in range(3):  # Newton steps on the cubic (none where its slope vanishes)
        with np.errstate(divide="ignore", invalid="ignore"):
            step = np.polyval(coefficients, t) / np.polyval(derivative, t)
        t = t - np.where(np.isfinite(step), step, 0.0)
    t = np.sort(t[(t > 0) & (t <= A * (1 + 1e-12)) & (t > c)])
    t = t[np.diff(t, prepend=-1.0) > 1e-9]  # a double root once (t > 0)
    return [float(v) for v in np.sqrt(t) * design.l]


def rank_drop_in_workspace(design: Design, variants, margin=SINGULARITY_MARGIN,
                           step=SURFACE_STEP):
    """Whether the curve beta = 0, z0 = z* (:func:`beta_zero_rank_drop_heights`) passes
    through the workspace of each variant, sampled every ``step`` in gamma over
    |gamma| <= theta_Timax. Returns {variant: bool}."""
    found = {v: False for v in variants}
    g = axis(-design.joint_limit, design.joint_limit, step, "gamma")
    for z_star in beta_zero_rank_drop_heights(design):
        b, z = np.zeros_like(g), np.full_like(g, z_star)
        ok = reach_and_regular(b, g, z, design, margin)
        if not ok.any():
            continue
        for v in variants:
            if v == "reach":
                found[v] = True
            else:
                with np.errstate(invalid="ignore"):
                    largest = largest_joint_angle(b[ok], g[ok], z[ok], design, v)
                found[v] = found[v] or bool(np.any(largest <= design.joint_limit))
    return found
