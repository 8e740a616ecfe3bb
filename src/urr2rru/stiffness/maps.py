"""Stiffness and accuracy maps over β–γ at one height, inside the workspace (the chapter's
maps): one function, every quantity vectorized over the grid."""

from __future__ import annotations

import numpy as np

from ..geometry import DEFAULT_MODES
from ..geometry import PAPER_DESIGN
from ..geometry import Design
from ..transmission import mechanism_constraint_wrenches
from ..workspace import SINGULARITY_MARGIN
from ..workspace.conditions import largest_joint_angle
from ..workspace.conditions import reach_and_regular
from .accuracy import ARCSEC
from .accuracy import DEFAULT_ACTUATOR_TOL
from .accuracy import DEFAULT_JOINT_TOL
from .accuracy import linear_response
from .model import decoupled
from .model import default_parameters
from .model import reference_point
from .model import stiffness_matrix
from .model import subset_stiffness

__all__ = ["MAP_FIELDS", "constrained_stiffness", "stiffness_maps"]

MAP_FIELDS = {
    "k_min": ("smallest translational stiffness of the tool tip", "N/mm"),
    "k_constrained": ("stiffness against the constraint forces (links alone)", "N/mm"),
    "subset_ratio": ("smallest stiffness: redundant over the best three-actuator subset", "1"),
    "actuator_error": ("worst tool-tip error, actuator errors (16 vertices)", "µm"),
    "joint_error": ("worst tool-tip error, joint tolerances (bound)", "µm"),
    "internal_torque": ("worst internal actuator torque, both errors", "N mm"),
}
"""The maps of :func:`stiffness_maps`: (description, units) by key."""


def constrained_stiffness(K, beta, gamma, z0, design: Design, at="tip"):
    """Stiffness [N/mm] of the point against each of the two constraint forces of the
    mechanism (:func:`urr2rru.transmission.mechanism_constraint_wrenches`: along x1 through
    O, along Y through A3), 1 / (wᵀ C w) with C = K⁻¹ at the point and w the unit force
    with its moment about the point: forces no actuator resists, held by the links' bending
    alone. Shape (..., 2)."""
    W = mechanism_constraint_wrenches(beta, gamma, z0, design)[..., 1:, :]   # two forces
    c = reference_point(design, beta, gamma, z0, at)
    f, m = W[..., :3], W[..., 3:]
    w = np.concatenate([f, m - np.cross(c[..., None, :], f)], -1)            # moment about c
    C = decoupled(K)["compliance"]
    return 1.0 / np.einsum("...ki,...ij,...kj->...k", w, C, w)


def stiffness_maps(beta_axis, gamma_axis, z0, design: Design = PAPER_DESIGN, params=None,
                   joint_tol=DEFAULT_JOINT_TOL, actuator_tol=DEFAULT_ACTUATOR_TOL,
                   reading="ends", modes=DEFAULT_MODES):
    """The maps of :data:`MAP_FIELDS` over the grid beta_axis × gamma_axis [rad] at height
    z0 [mm], each (n_beta, n_gamma), NaN outside the workspace (reach, the singularity
    margin and the joint-angle limit under ``reading``, as :mod:`urr2rru.workspace`). The
    stiffness is that of the tool tip (defaults of :func:`.model.default_parameters`);
    errors as in :mod:`.accuracy` (joint_tol [mm], actuator_tol [arcsec]); the joint
    tolerances' error is the per-axis exact worst case combined (an upper bound); the
    internal torque is the exact worst |τ_i| over both boxes, largest over i.
    Returns a dict with the maps, ``inside`` (bool) and the axes."""
    params = params if params is not None else default_parameters(design)
    B, G = np.meshgrid(beta_axis, gamma_axis, indexing="ij")
    Z = np.full(B.shape, float(z0))
    inside = reach_and_regular(B, G, Z, design, SINGULARITY_MARGIN)
    with np.errstate(invalid="ignore"):
        inside &= largest_joint_angle(B, G, Z, design, reading) <= design.joint_limit
    b, g, z = B[inside], G[inside], Z[inside]
    out = {k: np.full(B.shape, np.nan) for k in MAP_FIELDS}
    if b.size:
        K = stiffness_matrix(b, g, z, design, params, modes, "tip")
        k_min = decoupled(K)["translational_values"][..., 0]
        subsets = subset_stiffness(b, g, z, design, params, modes, "tip")
        best = np.max(decoupled(subsets)["translational_values"][..., 0], -1)
        lin = linear_response(b, g, z, design, modes)
        Q = lin["tip_per_actuator"] * actuator_tol * ARCSEC
        signs = np.array(np.meshgrid(*[[-1.0, 1.0]] * 4, indexing="ij")).reshape(4, -1)
        act = np.max(np.linalg.norm(Q @ signs, axis=-2), -1)
        QP = lin["tip_per_actuator"][..., :, :, None] * lin["geometric"][..., None, :, :]
        joint = np.linalg.norm(np.abs(QP).sum(axis=(-2, -1)) * joint_tol, axis=-1)
        proj = lin["torque_projector"]
        PP = proj[..., :, :, None] * lin["geometric"][..., None, :, :]
        torque = params.k_actuator * (np.abs(proj).sum(-1) * actuator_tol * ARCSEC
                                      + np.abs(PP).sum(axis=(-2, -1)) * joint_tol)
        values = {"k_min": k_min,
                  "k_constrained": np.min(constrained_stiffness(K, b, g, z, design), -1),
                  "subset_ratio": k_min / best, "actuator_error": act * 1e3,
                  "joint_error": joint * 1e3, "internal_torque": np.max(torque, -1)}
        for k, v in values.items():
            out[k][inside] = v
    out.update(inside=inside, beta=np.asarray(beta_axis), gamma=np.asarray(gamma_axis),
               z0=float(z0))
    return out
