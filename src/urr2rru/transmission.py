"""Force/motion transmission (paper §7, eqs 38–44, Table 3): the local transmission
index (LTI) of the redundantly actuated 2URR-2RRU.

Screws follow :mod:`urr2rru.screws`: twists (ω; v), wrenches (f; m), fixed
frame O-XYZ, millimetres; the reciprocal product is ω·m + v·f.

The index is that of Wang, Wu & Liu (2010, Mech. Mach. Theory 45(10)):

- each branch's **transmission wrench** $T_i is the wrench reciprocal to its
  passive joints that is not a constraint: here the unit force along the chord
  B_iA_i (it meets both axes of the U joint and the R joint at the other end);
- the **input transmission index** λ_i = |$I_i ∘ $T_i| / |$I_i ∘ $T_i|max, with
  $I_i the unit twist of the actuated middle joint; the maximum over forces
  through A_i is the force times the largest moment arm, |ω × (A_i − E_i)| = l;
  so λ_i = sin δ_i, δ_i the angle between a link and the chord;
- with two branches locked (their actuators held), the platform keeps one
  freedom: the **output twist** $O is reciprocal to the two locked transmission
  wrenches and to the mechanism's constraint wrenches (a 5-system, Table 3);
- the **output transmission index** of a driving branch k is
  η_k = |$O ∘ $T_k| / |$O ∘ $T_k|max, the maximum over forces through A_k being
  |velocity of A_k under $O|: η_k = |cos| of the angle between the force and
  the velocity of the point it acts on;
- the overall index Γ is the minimum of all of them (the paper's reading).
"""

from __future__ import annotations

from functools import cache
from itertools import combinations

import numpy as np

from . import screws as sc
from .checks import check_choice
from .checks import check_count
from .checks import check_real
from .geometry import PAPER_DESIGN
from .geometry import Design
from .geometry import base_points
from .geometry import check_design
from .geometry import check_pose
from .geometry import platform_origin
from .geometry import rotation_matrix
from .grid import check_box
from .grid import check_grid_size
from .mobility import branch_joint_twists
from .position.inverse import inverse_kinematics
from .workspace.conditions import eq37_box

__all__ = ["ACTUATED_JOINT", "COMBINATIONS", "actuated_twists", "passive_twists",
           "transmission_wrenches", "mechanism_constraint_wrenches", "five_system",
           "output_twists", "input_transmission_index", "output_transmission_index",
           "local_transmission_index", "lti_atlas"]

ACTUATED_JOINT = (2, 2, 1, 1)
"""Index of the actuated middle joint in each branch's joint list of
:func:`urr2rru.mobility.branch_joint_twists` (branches 1, 2: x at B, y at B, x at E,
x at A; branches 3, 4: y at B, y at E, y at A, u at A)."""

COMBINATIONS = tuple(combinations((1, 2, 3, 4), 2))
"""The six pairs of locked branches, in the order of Table 3."""

READINGS = ("paper", "best-combination")
"""How the redundancy counts in Γ (see :func:`local_transmission_index`)."""


def _actuated_from(beta, elbows):
    """$I_i from the elbows: axis x_1 = (cos β, 0, −sin β) (branches 1, 2) or Y
    (branches 3, 4) through the elbow E_i, (..., 4, 6)."""
    beta = np.asarray(beta, float)
    zero = np.zeros_like(beta)
    x = np.stack([np.cos(beta), zero, -np.sin(beta)], -1)
    y = np.stack([zero, zero + 1.0, zero], -1)
    axes = np.stack([x, x, y, y], -2)
    return np.concatenate([axes, np.cross(elbows, axes)], -1)


def _chord_forces(design, platform):
    d = platform - base_points(design)
    f = d / np.linalg.norm(d, axis=-1, keepdims=True)
    return np.concatenate([f, np.cross(platform, f)], -1)


def actuated_twists(beta, gamma, z0, design: Design = PAPER_DESIGN, modes="out"):
    """$I_i: unit twists of the four actuated middle joints, fixed frame, (..., 4, 6)."""
    sol = inverse_kinematics(beta, gamma, z0, design, modes=modes)
    return _actuated_from(np.asarray(beta, float) + 0 * sol.theta[..., 0], sol.elbows)


def passive_twists(beta, gamma, z0, design: Design = PAPER_DESIGN, modes="out"):
    """Unit twists of the three passive joints of each branch, fixed frame, (..., 4, 3, 6)."""
    t = branch_joint_twists(beta, gamma, z0, design, modes)
    keep = [[j for j in range(4) if j != ACTUATED_JOINT[i]] for i in range(4)]
    return np.stack([t[..., i, keep[i], :] for i in range(4)], -3)


def transmission_wrenches(beta, gamma, z0, design: Design = PAPER_DESIGN, modes="out"):
    """$T_i (eqs 40, 42): unit forces along the chords B_i -> A_i through A_i, (..., 4, 6).

    Reciprocal to the branch's passive joints (tested), not to its actuated one.
    """
    return _chord_forces(design, inverse_kinematics(beta, gamma, z0, design, modes=modes).platform)


def mechanism_constraint_wrenches(beta, gamma, z0, design: Design = PAPER_DESIGN):
    """Three independent constraint wrenches of the whole mechanism, fixed frame, (..., 3, 6).

    The four branches' constraints (eqs 39, 41) span three dimensions: the common
    couple along (sin β, 0, cos β) (normal to Y and to u), the force along
    x_1 = (cos β, 0, −sin β) through O (branches 1 and 2 give the same line), and
    the force along Y through A3 (branch 4's force along Y through A4 differs from
    it by a couple along the common one). These are C1, C2 and C6 of eqs 39, 41.
    """
    beta, gamma, z0 = np.broadcast_arrays(*(np.asarray(a, float) for a in (beta, gamma, z0)))
    sb, cb = np.sin(beta), np.cos(beta)
    zero, one = np.zeros_like(sb), np.ones_like(sb)
    couple = np.stack([zero, zero, zero, sb, zero, cb], -1)
    force_x = np.stack([cb, zero, -sb, zero, zero, zero], -1)
    A3 = platform_origin(beta, z0) - design.e1 * rotation_matrix(beta, gamma)[..., :, 0]
    y = np.stack([zero, one, zero], -1)
    force_y = np.concatenate([y, np.cross(A3, y)], -1)
    return np.stack([couple, force_x, force_y], -2)


def five_system(locked, beta, gamma, z0, design: Design = PAPER_DESIGN, modes="out"):
    """The 5-system of Table 3 for a pair of locked branches (corrected): the two locked
    transmission wrenches and the three constraint wrenches, (..., 5, 6)."""
    T = transmission_wrenches(beta, gamma, z0, design, modes)
    C = mechanism_constraint_wrenches(beta, gamma, z0, design)
    i, j = locked
    return np.concatenate([T[..., [i - 1, j - 1], :], C], -2)


def _null_twist(wrenches, length_scale, conditioning=True):
    """Twist reciprocal to a 5-system (..., 5, 6), and sigma_5 / sigma_1.

    Rows (m/L; f), each scaled to unit norm so that a unit couple and a unit force
    weigh alike. The null vector is the generalized cross product of the five rows
    (its k-th entry is (−1)^k times the 5×5 minor without column k: batched
    determinants, no SVD), scaled back to mm and normalised with its largest entry
    positive. With ``conditioning`` the singular value ratio of the rows is returned
    too (0 where the 5-system is rank-deficient and the output twist not unique),
    else None.
    """
    s = np.asarray(wrenches, float)
    rows = np.concatenate([s[..., 3:] / length_scale, s[..., :3]], -1)
    rows = rows / np.linalg.norm(rows, axis=-1, keepdims=True)
    cols = [[c for c in range(6) if c != k] for k in range(6)]
    minors = np.stack([np.linalg.det(rows[..., :, cols[k]]) for k in range(6)], -1)
    t = minors * np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])
    t = t / np.linalg.norm(t, axis=-1, keepdims=True)
    big = np.take_along_axis(t, np.argmax(np.abs(t), -1)[..., None], -1)
    t = t * np.where(big < 0, -1.0, 1.0)
    twist = np.concatenate([t[..., :3], t[..., 3:] * length_scale], -1)
    cond = None
    if conditioning:
        sigma = np.linalg.svd(rows, compute_uv=False)
        cond = sigma[..., 4] / sigma[..., 0]
    return twist, cond


def _systems(T, C):
    return np.stack([np.concatenate([T[..., [i - 1, j - 1], :], C], -2)
                     for i, j in COMBINATIONS], -3)


def output_twists(beta, gamma, z0, design: Design = PAPER_DESIGN, modes="out"):
    """$O for each of the six lock combinations (Table 3), (..., 6, 6), and the
    conditioning sigma_5/sigma_1 of each 5-system, (..., 6)."""
    T = transmission_wrenches(beta, gamma, z0, design, modes)
    C = mechanism_constraint_wrenches(beta, gamma, z0, design)
    return _null_twist(_systems(T, C), design.l)


def _point_velocity(twist, point):
    """Velocity v + ω × p of the body point at ``point`` under ``twist`` (..., 6)."""
    return twist[..., 3:] + np.cross(twist[..., :3], point)


def _indices(beta, gamma, z0, design, modes, conditioning=True):
    """λ (..., 4), η (..., 6, 2) and the 5-systems' conditioning (..., 6), from one IK."""
    sol = inverse_kinematics(beta, gamma, z0, design, modes=modes)
    beta = np.asarray(beta, float) + 0 * sol.theta[..., 0]
    A = sol.platform
    I = _actuated_from(beta, sol.elbows)
    T = _chord_forces(design, A)
    C = mechanism_constraint_wrenches(beta, gamma, z0, design)
    lam = np.abs(sc.reciprocal_product(I, T)) / np.linalg.norm(_point_velocity(I, A), axis=-1)
    O, cond = _null_twist(_systems(T, C), design.l, conditioning)
    eta = []
    for c, (i, j) in enumerate(COMBINATIONS):
        drive = [k - 1 for k in (1, 2, 3, 4) if k not in (i, j)]
        Oc = O[..., c, None, :]
        power = np.abs(sc.reciprocal_product(Oc, T[..., drive, :]))
        best = np.linalg.norm(_point_velocity(Oc, A[..., drive, :]), axis=-1)
        eta.append(power / best)
    return lam, np.stack(eta, -2), cond


def input_transmission_index(beta, gamma, z0, design: Design = PAPER_DESIGN, modes="out"):
    """λ_i (eq 43) of the four branches, (..., 4)."""
    return _indices(beta, gamma, z0, design, modes)[0]


def output_transmission_index(beta, gamma, z0, design: Design = PAPER_DESIGN, modes="out"):
    """η (eq 44) for each lock combination and each of its two driving branches,
    (..., 6, 2), driving branches in increasing order; and the 5-systems'
    conditioning (..., 6)."""
    _, eta, cond = _indices(beta, gamma, z0, design, modes)
    return eta, cond


def local_transmission_index(beta, gamma, z0, design: Design = PAPER_DESIGN, modes="out",
                             reading="paper", conditioning=True):
    """Γ and its parts at poses.

    ``reading`` says how the redundancy counts:

    - ``"paper"``: Γ = min(λ_1..λ_4, η over all six combinations and both driving
      branches) — "γ = min{λ_i, η_i}" over every index computed (§7.2);
    - ``"best-combination"``: Γ = min(min λ, max over combinations of the smaller η
      of its two driving branches) — the redundancy used at its best.

    Returns a dict with ``lambda`` (..., 4), ``eta`` (..., 6, 2), ``conditioning``
    (..., 6; None without ``conditioning``) and ``Gamma`` (...). Where the 5-system of a
    lock combination is rank-deficient (conditioning 0 up to round-off, below 1e-12: the
    platform in the base plane, say), its output twist is not unique and its two η may be
    NaN, as is then Γ of the "paper" reading (the "best-combination" reading takes the
    defined combinations). η is NaN (0/0) too where the output twist leaves the driving
    branch's platform joint at rest.
    """
    _check_index_arguments(design, reading)
    with np.errstate(divide="ignore", invalid="ignore"):  # rank-deficient 5-systems: NaN
        lam, eta, cond = _indices(beta, gamma, z0, design, modes, conditioning)
        if reading == "paper":
            gamma_index = np.minimum(lam.min(-1), eta.min((-1, -2)))
        else:
            gamma_index = np.minimum(lam.min(-1), np.fmax.reduce(eta.min(-1), axis=-1))
    return {"lambda": lam, "eta": eta, "conditioning": cond, "Gamma": gamma_index}


def _check_index_arguments(design, reading):
    """Entry checks of :func:`local_transmission_index` (the pose and modes are checked by
    the inverse kinematics it starts with)."""
    check_design(design)
    check_choice(reading, "reading", READINGS)


ATLAS_RANGE = (float(np.radians(-50.0)), float(np.radians(50.0)))
"""β and γ range of the atlas of Fig. 10 [rad] ("as in the workspace", §7.2: ±50°)."""


def lti_atlas(z0, design: Design = PAPER_DESIGN, beta_range=ATLAS_RANGE, gamma_range=ATLAS_RANGE,
              n=201, reading="paper", max_poses=None):
    """Γ over a β–γ grid at a height z0 (Fig. 10), batched block by block of rows.

    Poses that a branch cannot reach are NaN. The n × n grid may hold at most
    ``max_poses`` poses (:func:`urr2rru.grid.check_grid_size`). Returns (beta [rad] (n,),
    gamma [rad] (n,), Gamma (n, n) indexed [i_beta, i_gamma]).
    """
    n = check_count(n, "n")
    _check_index_arguments(design, reading)
    ranges = check_box({"beta": beta_range, "gamma": gamma_range}, keys=("beta", "gamma"))
    z0 = check_real(z0, "z0")
    check_grid_size((n, n), "lti_atlas", 8, max_poses)
    beta = np.linspace(*ranges["beta"], n)
    gamma = np.linspace(*ranges["gamma"], n)
    check_pose(beta[[0, -1]], gamma[[0, -1]], z0)
    out = np.full((n, n), np.nan)
    rows = max(1, ATLAS_BLOCK // n)
    for s in range(0, n, rows):
        B, G = np.meshgrid(beta[s:s + rows], gamma, indexing="ij")
        Z = np.full_like(B, z0)
        sol = inverse_kinematics(B, G, Z, design, on_unreachable="nan")
        ok = np.all(np.isfinite(sol.theta), -1)
        if ok.any():
            block = out[s:s + rows]
            block[ok] = local_transmission_index(B[ok], G[ok], Z[ok], design, reading=reading,
                                                 conditioning=False)["Gamma"]
    return beta, gamma, out


ATLAS_BLOCK = 4096
"""Poses per block of :func:`lti_atlas` (the screw computation holds a few kB a pose)."""


@cache
def _atlas(z0, design, n, reading):
    beta, gamma, G = lti_atlas(z0, design, n=n, reading=reading)
    for a in (beta, gamma, G):
        a.flags.writeable = False
    return beta, gamma, G


def good_transmission_share(z0, design: Design = PAPER_DESIGN, threshold=0.7, n=201,
                            reading="paper"):
    """Share of the reachable poses of the β–γ atlas at height z0 (:func:`lti_atlas`, n × n
    over ±50°) with Γ > ``threshold`` (the paper's 0.7, §7.2). Cached per arguments."""
    G = _atlas(float(z0), design, int(n), reading)[2]
    reachable = G[np.isfinite(G)]
    return float(np.mean(reachable > threshold)) if reachable.size else 0.0


def largest_gamma_inside_eq37(design: Design = PAPER_DESIGN, reading="paper", n=101, count=12):
    """The largest Γ over atlases (n × n over ±50°) at ``count`` heights evenly spaced over
    eq 37's z0 range (:func:`urr2rru.workspace.eq37_box`), and the height where it occurs.

    The one computation behind "the largest Γ inside eq 37" wherever the book states it.
    Returns (Gamma, z0 [mm]); (nan, nan) if no pose of these atlases is reachable.
    """
    low, high = eq37_box(design)["z0"]
    best, where = -np.inf, np.nan
    for z in np.linspace(low, high, count):
        G = _atlas(float(z), design, int(n), reading)[2]
        if np.isfinite(G).any() and np.nanmax(G) > best:
            best, where = float(np.nanmax(G)), float(z)
    return (best, where) if np.isfinite(best) else (np.nan, np.nan)
