"""What the paper printed in §6 (workspace, eqs 35–37), as printed.

Nothing here is a result of the package. Angles of printed values are in degrees
(as printed); the functions take radians and millimetres."""

from __future__ import annotations

import numpy as np

from .mechanism import DIMENSIONS_PRINTED

_D = DIMENSIONS_PRINTED  # the defaults of the functions below: the paper's dimensions

__all__ = ["CLAIMS_PRINTED", "INTERFERENCE_CLAIM_PRINTED", "QUOTES_PRINTED",
           "Y_EXTENT_CLAIM_PRINTED",
           "joint_angle_printed", "pose_ranges_printed", "singularity_exclusion_printed"]

Y_EXTENT_CLAIM_PRINTED = "由工作空间图可看出:该机械手在 Y 轴上的空间大小有刀具长度决定。"
"""§6, after Fig. 9 (and the abstract): the Y extent of the workspace is set by the tool length."""

INTERFERENCE_CLAIM_PRINTED = ("因为该并联机构只有4个分支,并且各分支的驱动关节为转动副, "
                              "使得各分支之间不可能出现交叉情况,不存在干涉现象")
"""§6 (2): four branches with revolute actuated joints cannot cross: no interference."""

def singularity_exclusion_printed(theta, beta, gamma, z0, e1=_D["e1"], e2=_D["e2"]):
    """Eq 35 as printed: left minus right side of each '≠' line (branches 1–4) [mm].

    theta = (..., 4) [theta13, theta23, theta32, theta42] [rad]. Lines as printed (all
    four with z0 on the left; eq 34, which line 4 repeats, has x0 there):

    - z0 ≠ cb t13 (e2 - e1 cg)
    - z0 ≠ cb t23 (e1 cg - e2)
    - z0 ≠ (t32 (e2 - e1 cg) - e1 sb) / (1 - tb t32)
    - z0 ≠ (e1 sb + t42 (e2 - e1 cb)) / (1 - tb t42)

    The printed conditions hold (the pose is excluded as singular) where an entry is zero.
    """
    theta = np.asarray(theta, float)
    cb, sb, tb = np.cos(beta), np.sin(beta), np.tan(beta)
    cg = np.cos(gamma)
    t = np.tan(theta)
    z0 = np.asarray(z0, float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.stack([
            z0 - cb * t[..., 0] * (e2 - e1 * cg),
            z0 - cb * t[..., 1] * (e1 * cg - e2),
            z0 - (t[..., 2] * (e2 - e1 * cg) - e1 * sb) / (1 - tb * t[..., 2]),
            z0 - (e1 * sb + t[..., 3] * (e2 - e1 * cb)) / (1 - tb * t[..., 3]),
        ], -1)

def joint_angle_printed(q, n):
    """Eq 36 as printed: theta_Ti = acos(q_i . n_Ti / |q_i|) [rad] (n_Ti taken as given)."""
    q, n = np.asarray(q, float), np.asarray(n, float)
    return np.arccos(np.clip(np.einsum("...k,...k->...", q, n) / np.linalg.norm(q, axis=-1),
                             -1.0, 1.0))

def pose_ranges_printed(l=_D["l"], e1=_D["e1"], e2=_D["e2"], joint_limit_deg=_D["joint_limit_deg"]):
    """Eq 37 as printed: {"beta", "gamma": (-t, t) [rad], "z0": (2l cos t, sqrt(4l^2 -
    (e2 - e1)^2)) [mm]} with t = theta_Timax."""
    t = np.radians(joint_limit_deg)
    return {"beta": (-t, t), "gamma": (-t, t),
            "z0": (2 * l * np.cos(t), float(np.sqrt(4 * l * l - (e2 - e1) ** 2)))}


QUOTES_PRINTED = {
    # eq 35, fourth line: z0 on the left (eq 34 has x0)
    "eq35-singular-loci": (r"z_{0} \neq \frac{e_{1}s\beta + t\theta_{42}(e_{2} - e_{1}c\beta)}"
                           r"{(1 - t\beta t\theta_{42})}",),
    # eq 36 and the definition under it
    "eq36-joint-angle": (r"\theta_{Ti} = a\cos\frac{q_i n_{Ti}}{|q_i|} \le \theta_{Timax}",
                         "式中: θ_{T} + 转动副和万向铰的传动角度"),
    # §6: the workspace search "combined with eq (26)"
    "workspace-search-equation": ("本研究结合公式(26)利用 Matlab 数 值搜索求解出工作空间",),
}
"""The phrases of §6 behind its errata and ambiguity entries, as printed: erratum id ->
exact substrings of the paper's text (see :mod:`urr2rru.paper.mechanism`)."""


CLAIMS_PRINTED = {
    "y-extent": ("§6", "the workspace's extent along Y is set by the tool length"),
    "pose-ranges": ("eq. 37", "the pose ranges of the workspace"),
}
"""The claims of workspace the book checks: id -> (where, what the paper claims, in a sentence
close to its words). The verdicts are computed in :mod:`urr2rru.errata.workspace`."""
