"""Metrics of one design over its whole workspace (beyond the paper).

For a design and a reading of the joint-angle limit (:mod:`urr2rru.workspace`), on a
pose grid that scales with the design (:class:`PoseGrid`: fixed angle steps, z0 steps a
fixed fraction of l, a lattice anchored at beta = gamma = 0 and z0 = 0, so that a design
scaled by k is sampled at exactly the poses (beta, gamma, k z0)):

- the **workspace** W: the grid poses that meet reach, the singularity margin and the
  joint-angle limit (§6); its pose count, pose-space volume [rad² mm] and tool-tip volume
  [mm³] (:class:`urr2rru.workspace.WorkspaceResult`);
- the **good-transmission workspace** GTW_r = {pose in W : Γ_r >= 0.7} under each reading
  r of Γ (:func:`urr2rru.transmission.local_transmission_index`, "paper" and
  "best-combination"): its share of the pose-space volume of W and its tool-tip volume;
- the **global transmission index** GTI_r: the mean of Γ_r over the poses of W (a regular
  grid in pose space, and W never touches the searched box, so this is the pose-volume
  mean);
- **self-motion**: whether a self-motion surface of the paper's input model
  (:mod:`.self_motion`) passes through W, and whether its rank drop at beta = 0 does; the
  smallest sigma_min of the paper's normalised G over W (zero on either); the **worst
  forward conditioning of the
  actuated joints**, the smallest sigma_min of the normalised G of the actuated middle
  joints over W (:func:`urr2rru.singularity.forward_measures`);
- **interference**: a pose counts only if every elbow lies between the base plane and the
  platform plane (:func:`links_between_plates`: a link through a plate is interference
  with that plate; never binding under the cone readings, whose angles stay below 90°);
  and the smallest distance between links of different branches, over a sample of W, in
  units of l (:func:`urr2rru.workspace.branch_link_distance`);
- the **footprint**: the area of the smallest disk about the Z axis that holds the base
  joints, the elbows and the platform joints at every pose of W [mm²].

W is the workspace of the workspace chapter (:func:`urr2rru.workspace.search`) less the
poses where a link passes through a plate. Γ, the forward measures and the footprint are
evaluated at the poses of W only.
"""

from __future__ import annotations

from dataclasses import dataclass
from dataclasses import field

import numpy as np

from ..errors import InvalidOptionError
from ..geometry import Design
from ..geometry import base_points
from ..geometry import rotation_matrix
from ..grid import check_grid_size
from ..paper.transmission import LTI_GOOD_PRINTED
from ..position import inverse_kinematics
from ..position import joint_points
from ..singularity import forward_measures
from ..transmission import READINGS as GAMMA_READINGS
from ..transmission import local_transmission_index
from ..workspace import READINGS
from ..workspace import SINGULARITY_MARGIN
from ..workspace import VARIANTS
from ..workspace import link_distance_of_points
from ..workspace import tool_tip_jacobian_determinant
from ..workspace.search import _check_search_arguments
from ..workspace.search import _search
from .self_motion import rank_drop_in_workspace
from .self_motion import self_motion_families
from .self_motion import self_motion_in_workspace

__all__ = ["CLEARANCE_SAMPLE", "DEFAULT_GRID", "GAMMA_READINGS", "GOOD_TRANSMISSION",
           "LINK_DIAMETER", "WORKSPACE_READINGS", "DesignMetrics", "PoseGrid", "evaluate",
           "links_between_plates", "workspace_grid"]

GOOD_TRANSMISSION = LTI_GOOD_PRINTED
"""The threshold of good transmission, the paper's 0.7 (§7.2): GTW is where Γ >= 0.7."""

WORKSPACE_READINGS = ("ends", "ujoint")
"""The readings of the joint-angle limit the design chapter evaluates: cones at both ends
of every branch (the workspace chapter's main reading, Fig. 9) and the two angles of each
U joint (the reading under which eq 37's ±theta_Timax are joint limits). Under both,
|beta|, |gamma| <= theta_Timax (Hooke: each U-joint angle is at most the cone angle),
which bounds the searched box."""

LINK_DIAMETER = 0.05
"""Links modelled as cylinders of diameter 0.05 l (20 mm at the paper's l = 400 mm): two
links interfere when their axes come closer than that."""

CLEARANCE_SAMPLE = 100
"""At most this many workspace poses (evenly strided) are checked for interference."""


@dataclass(frozen=True)
class PoseGrid:
    """The pose grid of a design: steps ``angle_step`` [rad] in beta and gamma and
    ``length_step`` * l in z0, on a lattice anchored at 0 (nodes k * step).

    The searched box is found coarse to fine: a first search on every ``coarse``-th node
    of the whole box |beta|, |gamma| <= theta_Timax + one step, 0 < z0 <= 2l (z0 <= 2l
    holds at every pose: z0 is the mean of the vertical spans of branches 3 and 4), then
    the full lattice on the bounding box of what it found, one coarse step wider on
    every side, widened again wherever the workspace touches a face.
    """

    angle_step: float = float(np.radians(2.0))
    length_step: float = 0.02
    coarse: int = 3
    max_poses: int | None = None

    def __post_init__(self):
        if not (np.isfinite(self.angle_step) and 0 < self.angle_step <= np.radians(10.0)):
            raise InvalidOptionError(f"design grid: angle step must be in (0, 10 deg], got "
                                     f"{np.degrees(self.angle_step):g} deg")
        if not (np.isfinite(self.length_step) and 0 < self.length_step <= 0.2):
            raise InvalidOptionError(f"design grid: z0 step must be in (0, 0.2] l, got "
                                     f"{self.length_step:g} l")
        if int(self.coarse) != self.coarse or self.coarse < 1:
            raise InvalidOptionError(f"design grid: coarse must be a positive integer, got "
                                     f"{self.coarse!r}")

    def describe(self):
        """JSON-ready: the steps in degrees and in l."""
        return {"angle_step_deg": float(np.degrees(self.angle_step)),
                "z0_step_over_l": float(self.length_step), "coarse": int(self.coarse)}


DEFAULT_GRID = PoseGrid()
"""2° in beta and gamma, 0.02 l in z0 (8 mm at l = 400 mm)."""


def _lattice_limits(design, grid):
    """Outer index ranges of the lattice: angles -K..K, z0 1..Kz."""
    K = int(np.ceil(design.joint_limit / grid.angle_step - 1e-9)) + 1
    K = min(K, int(np.floor(np.radians(89.0) / grid.angle_step)))
    Kz = int(np.floor(2.0 / grid.length_step + 1e-9)) + 1
    return (-K, K), (-K, K), (1, Kz)


def _axes(design, grid, ranges, stride=1):
    """Grid axes of index ranges [(lo, hi)] * 3: every ``stride``-th lattice node (plus
    both ends)."""
    out = []
    for n, (lo, hi) in enumerate(ranges):
        k = np.arange(lo, hi + 1)
        if stride > 1:
            k = np.unique(np.concatenate([k[(k % stride) == 0], [lo, hi]]))
        step = grid.angle_step if n < 2 else grid.length_step * design.l
        out.append(k * step)
    return out


def workspace_grid(design: Design, grid: PoseGrid = DEFAULT_GRID, readings=WORKSPACE_READINGS,
                   margin=SINGULARITY_MARGIN):
    """The workspace search of ``design`` on its lattice (:class:`PoseGrid`), over a box that
    holds every reading's workspace without touching it (except on the faces of the whole
    box). Returns the :class:`urr2rru.workspace.WorkspaceResult`."""
    outer = _lattice_limits(design, grid)
    check_grid_size([hi - lo + 1 for lo, hi in outer], "design grid", 8 * (1 + len(readings)),
                    grid.max_poses)
    c = int(grid.coarse)
    # validated once here (the lattice's axes are valid poses); the searches trust them
    _, readings, margin, _ = _check_search_arguments(_axes(design, grid, outer, c), design,
                                                     margin, readings, 1, None)
    coarse = _search(*_axes(design, grid, outer, c), design, margin, readings)
    union = np.zeros(coarse.regular.shape, bool)
    for r in readings:
        union |= coarse.mask(r)
    ranges = list(outer)
    if union.any():
        idx = np.nonzero(union)
        axes = _axes(design, grid, outer, c)
        ranges = []
        for n, (lo, hi) in enumerate(outer):
            step = grid.angle_step if n < 2 else grid.length_step * design.l
            k = np.rint(axes[n] / step).astype(int)
            ranges.append((max(lo, int(k[idx[n].min()]) - c), min(hi, int(k[idx[n].max()]) + c)))
    for _ in range(64):  # widen wherever the workspace touches an inner face
        result = _search(*_axes(design, grid, ranges), design, margin, readings)
        touched = {}
        for r in readings:
            for face, hit in result.touches_box(r).items():
                touched[face] = touched.get(face, False) or hit
        grown = False
        for n, name in enumerate(("beta", "gamma", "z0")):
            lo, hi = ranges[n]
            if touched[f"{name}_low"] and lo > outer[n][0]:
                lo, grown = max(outer[n][0], lo - c), True
            if touched[f"{name}_high"] and hi < outer[n][1]:
                hi, grown = min(outer[n][1], hi + c), True
            ranges[n] = (lo, hi)
        if not grown:
            return result
    return result


def links_between_plates(beta, gamma, z0, design: Design, solution=None):
    """True where every elbow E_i lies below the base plane (E_z > 0, Z down) and on the
    base's side of the platform plane ((E_i - A_i) . w < 0), i.e. no link passes through
    the base or the platform (elbow-out mode). ``solution``: the
    :func:`urr2rru.position.inverse_kinematics` of these poses, if already computed.
    Shape (...)."""
    sol = inverse_kinematics(beta, gamma, z0, design) if solution is None else solution
    return _between_plates(beta, gamma, sol.elbows, sol.platform)


def _between_plates(beta, gamma, elbows, platform):
    """Trusted core of :func:`links_between_plates`, from the elbows and platform joints
    (..., 4, 3) of the poses."""
    w = rotation_matrix(beta, gamma)[..., :, 2]
    below_base = elbows[..., 2] > 0
    base_side = np.einsum("...ik,...k->...i", elbows - platform, w) < 0
    return np.all(below_base & base_side, -1)


@dataclass(frozen=True)
class DesignMetrics:
    """The metrics of one design under one reading of the joint-angle limit (module doc).

    Volumes in the design's units: ``pose_volume`` [rad² mm], ``tool_tip_volume``,
    ``gtw_tool_tip_volume`` [mm³], ``footprint`` [mm²]; ``gtw_share``, ``gti``,
    ``gtw_tool_tip_volume`` are dicts over the readings of Γ. A metric that has no value
    (an empty workspace) is None and ``missing`` says why. ``searched_poses`` counts the
    poses of the final searched box, ``evaluated_poses`` those where Γ, the forward measures
    and the footprint were evaluated (W under any reading). ``poses_data`` holds the
    workspace poses and their Γ when :func:`evaluate` was asked to keep them.
    """

    design: Design
    reading: str
    grid: PoseGrid
    poses: int
    pose_volume: float
    tool_tip_volume: float
    gtw_share: dict
    gtw_tool_tip_volume: dict
    gti: dict
    self_motion: bool
    self_motion_family: str | None
    self_motion_readings: tuple
    rank_drop: bool
    forward_sigma_min: float | None
    paper_inputs_sigma_min: float | None
    link_clearance: float | None
    footprint: float | None
    plate_poses_removed: int
    searched_poses: int
    evaluated_poses: int
    touches_box: bool
    missing: dict = field(default_factory=dict)
    poses_data: dict | None = field(default=None, compare=False, repr=False)

    @property
    def interferes(self):
        """True if two links come closer than :data:`LINK_DIAMETER` (None: no workspace)."""
        return None if self.link_clearance is None else self.link_clearance < LINK_DIAMETER

    def scale_free(self):
        """The dimensionless metrics: volumes over l (pose), l³ (tool tip), footprint over
        l², and the size-free GTW index V_GTW / footprint^(3/2) per reading of Γ."""
        l = self.design.l
        out = {"pose_volume": self.pose_volume / l, "tool_tip_volume": self.tool_tip_volume / l**3,
               "footprint": None if self.footprint is None else self.footprint / l**2,
               "gtw_tool_tip_volume": {r: v / l**3 for r, v in self.gtw_tool_tip_volume.items()}}
        out["gtw_per_footprint"] = {
            r: (None if self.footprint is None else v / self.footprint ** 1.5)
            for r, v in self.gtw_tool_tip_volume.items()}
        return out

    def record(self):
        """The JSON record of the ``design`` command (numbers as Python floats; None where a
        value is missing, with the reason in ``missing`` and beside it, ``<key>_reason``)."""
        d = self.design
        return _with_reasons({
            "design": {"l": d.l, "e1": d.e1, "e2": d.e2, "H": d.H,
                       "limit_deg": float(np.degrees(d.joint_limit))},
            "workspace": {"poses": int(self.poses), "pose_volume": float(self.pose_volume),
                          "tool_tip_volume_mm3": float(self.tool_tip_volume)},
            "gtw": {r: {"share": _num(self.gtw_share[r]),
                        "tool_tip_volume_mm3": float(self.gtw_tool_tip_volume[r])}
                    for r in GAMMA_READINGS},
            "gti": {r: _num(self.gti[r]) for r in GAMMA_READINGS},
            "self_motion": bool(self.self_motion),
            "forward_sigma_min": _num(self.forward_sigma_min),
            "reading": self.reading,
            "self_motion_family": self.self_motion_family,
            "self_motion_readings": list(self.self_motion_readings),
            "paper_inputs_rank_drop": bool(self.rank_drop),
            "paper_inputs_sigma_min": _num(self.paper_inputs_sigma_min),
            "link_clearance_over_l": _num(self.link_clearance),
            "footprint_mm2": _num(self.footprint),
            "grid": self.grid.describe(),
            "missing": dict(self.missing),
        }, {**self.missing,
            "self_motion_family": "no self-motion of the paper's inputs in this workspace"})


_RECORD_KEYS = {"share": "gtw_share", "paper": "gti", "best-combination": "gti",
                "forward_sigma_min": "forward_sigma_min",
                "paper_inputs_sigma_min": "paper_inputs_sigma_min",
                "link_clearance_over_l": "link_clearance", "footprint_mm2": "footprint"}


def _with_reasons(record, missing):
    """``record`` with a ``<key>_reason`` beside every None, from ``missing`` (keyed by the
    metric's name, see :data:`_RECORD_KEYS`): strict JSON keeps the reason with the null."""
    def walk(node):
        if isinstance(node, dict):
            for key, value in list(node.items()):
                if value is None:
                    node[f"{key}_reason"] = missing.get(_RECORD_KEYS.get(key, key),
                                                        missing.get(key, "not computed"))
                else:
                    walk(value)
        return node
    return walk(record)


def _num(value):
    return None if value is None or not np.isfinite(value) else float(value)


def evaluate(design: Design, grid: PoseGrid = DEFAULT_GRID, readings=WORKSPACE_READINGS,
             margin=SINGULARITY_MARGIN, keep_poses=False, good=GOOD_TRANSMISSION):
    """The metrics of ``design`` under each reading of the joint-angle limit in ``readings``
    (module doc), one search and one evaluation of Γ shared by all readings.

    Returns {reading: :class:`DesignMetrics`}. With ``keep_poses`` each record holds its
    workspace poses and their Γ in ``poses_data`` (beta, gamma [rad], z0 [mm], Gamma).
    ``good``: the threshold of good transmission, GTW = {Γ >= good} (default the paper's 0.7).
    """
    for r in readings:
        if r not in READINGS:
            raise InvalidOptionError(f"reading must be one of {READINGS}, got {r!r}")
    ws = workspace_grid(design, grid, readings, margin)
    masks = {r: ws.mask(r) for r in readings}
    union = np.zeros(ws.regular.shape, bool)
    for r in readings:
        union |= masks[r]
    ib, ig, iz = np.nonzero(union)             # C order, as every WorkspaceResult method
    b, g, z = ws.beta[ib], ws.gamma[ig], ws.z0[iz]
    gamma_index, sigma_act, sigma_paper = {}, None, None
    if b.size:
        elbows, platform = joint_points(b, g, z, design)    # those of inverse_kinematics
        plates = _between_plates(b, g, elbows, platform)
        b, g, z = b[plates], g[plates], z[plates]
        ib, ig, iz = ib[plates], ig[plates], iz[plates]   # the poses of W under some reading
        elbows, platform = elbows[plates], platform[plates]
        pts = np.concatenate([elbows, platform], -2)
        radius = np.max(np.hypot(pts[..., 0], pts[..., 1]), -1)
        # the cell weights of WorkspaceResult.pose_volume and .tool_tip_volume, per pose
        wb, wg, wz = ws._weights()
        cell = wb[ib] * wg[ig] * wz[iz]
        tip = (np.abs(tool_tip_jacobian_determinant(b, g, z, design)) * wb[ib] * wg[ig]
               * wz[iz])
    if b.size:
        for gr in GAMMA_READINGS:
            gamma_index[gr] = local_transmission_index(b, g, z, design, "out", gr,
                                                       conditioning=False)["Gamma"]
        fm = forward_measures(b, g, z, design)
        sigma_act, sigma_paper = fm["G_actuated"][:, -1], fm["G_paper"][:, -1]
    inside = self_motion_in_workspace(design, VARIANTS, margin)
    drops = rank_drop_in_workspace(design, readings, margin)
    families = [m.family for m in self_motion_families(design)]
    touches = any(any(ws.touches_box(r).values()) for r in readings)
    out = {}
    for r in readings:
        sel = masks[r][ib, ig, iz]             # this reading's poses among those of W
        n = int(sel.sum())
        volume = float(np.sum(cell[sel])) if n else 0.0
        share, gtw_volume, gti, missing = {}, {}, {}, {}
        for gr in GAMMA_READINGS:
            in_gtw = sel & (gamma_index[gr] >= good) if n else None
            share[gr] = float(np.sum(cell[in_gtw])) / volume if n else None
            gtw_volume[gr] = float(np.sum(tip[in_gtw])) if n else 0.0
            gti[gr] = float(np.mean(gamma_index[gr][sel])) if n else None
        if n:
            idx = np.flatnonzero(sel)
            sample = idx[::max(1, -(-idx.size // CLEARANCE_SAMPLE))]
            joints = np.stack([np.broadcast_to(base_points(design), elbows[sample].shape),
                               elbows[sample], platform[sample]], -2)
            clearance = float(np.nanmin(link_distance_of_points(joints))) / design.l
            footprint = float(np.pi * max(design.e2, float(radius[sel].max())) ** 2)
            fwd, paper_fwd = float(np.nanmin(sigma_act[sel])), float(np.nanmin(sigma_paper[sel]))
        else:
            clearance = footprint = fwd = paper_fwd = None
            for key in ("gtw_share", "gti", "forward_sigma_min", "paper_inputs_sigma_min",
                        "link_clearance", "footprint"):
                missing[key] = "empty workspace: no pose of the grid meets the conditions"
        data = None
        if keep_poses:
            data = {"beta": b[sel], "gamma": g[sel], "z0": z[sel],
                    "Gamma": {gr: (gamma_index[gr][sel] if n else np.empty(0))
                              for gr in GAMMA_READINGS}}
        out[r] = DesignMetrics(
            design=design, reading=r, grid=grid, poses=n, pose_volume=volume,
            tool_tip_volume=float(np.sum(tip[sel])) if n else 0.0, gtw_share=share,
            gtw_tool_tip_volume=gtw_volume, gti=gti, self_motion=bool(inside[r]),
            self_motion_family=", ".join(families) if inside[r] else None,
            self_motion_readings=tuple(v for v in VARIANTS if inside[v]),
            rank_drop=bool(drops[r]),
            forward_sigma_min=fwd, paper_inputs_sigma_min=paper_fwd, link_clearance=clearance,
            footprint=footprint, plate_poses_removed=int(masks[r].sum()) - n,
            searched_poses=int(ws.regular.size), evaluated_poses=int(b.size),
            touches_box=touches, missing=missing, poses_data=data)
    return out
