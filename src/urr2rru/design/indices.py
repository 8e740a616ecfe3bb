"""The list of the indices computed over a design's workspace: one entry per index.

Every performance index of the design space is one :class:`Index` on :data:`INDICES`: its
name, units, how it scales when every length is multiplied by k, which direction is better,
its readings (of Γ) where it has them, a one-line description, and one pure function of a
:class:`WorkspaceSample`. :func:`urr2rru.design.evaluate`, the records of ``urr2rru design``
and ``urr2rru atlas``, :meth:`DesignMetrics.scale_free`, :meth:`Atlas.field`, the design
chapter's tables (:func:`urr2rru.figures.design.metrics_frame`) and ``urr2rru indices`` read
this list; none of them names an index by hand.

Adding an index: write ``def my_index(sample, reading=None) -> float | None`` (vectorized
over the sample's poses; bound its cost with :meth:`WorkspaceSample.strided`: the book's
atlases evaluate 2 x 900 designs) and append ``Index("my_index", ...)`` to :data:`INDICES`.
The scaling test (``tests/test_indices.py``) then checks its ``scaling`` on scaled designs.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from dataclasses import field

import numpy as np

from ..geometry import Design
from ..geometry import base_points
from ..paper.transmission import LTI_GOOD_PRINTED
from ..statics import worst_isotropic_capability
from ..statics import worst_peak_torque_ratio
from ..transmission import READINGS as GAMMA_READINGS
from ..workspace import link_distance_of_points

__all__ = ["CLEARANCE_SAMPLE", "CONSTRAINT_SAMPLE", "GOOD_TRANSMISSION", "INDICES",
           "STIFFNESS_SAMPLE", "Index", "WorkspaceSample", "describe_indices", "index_by_name"]

GOOD_TRANSMISSION = LTI_GOOD_PRINTED
"""The threshold of good transmission, the paper's 0.7 (§7.2): GTW is where Γ >= 0.7."""

CLEARANCE_SAMPLE = 100
"""At most this many workspace poses (evenly strided) are checked for interference."""

CONSTRAINT_SAMPLE = 256
"""At most this many workspace poses (evenly strided) carry the constraint indices (κ, OCI,
Θ of :mod:`urr2rru.constraint`; a call's cost is mostly fixed, a few ms a design). Exact for
a W (a GTW, for the paper-reading GTCW share) of at most this many poses, an evenly strided
sample beyond."""


@dataclass(frozen=True)
class WorkspaceSample:
    """The poses of a design's workspace W under one reading of the joint-angle limit, and
    what every index needs of them, computed once per design (:func:`urr2rru.design.evaluate`).

    Attributes
    ----------
    design : the design; grid : its :class:`~urr2rru.design.PoseGrid`; reading : the reading
        of the joint-angle limit ("ends", "ujoint", ...).
    beta, gamma, z0 : (N,) the poses of W [rad, rad, mm], in the C order of the grid.
    cell : (N,) pose-space volume weight of each pose [rad² mm] (trapezoid rule).
    tip : (N,) tool-tip volume weight of each pose [mm³] (|det dD/dpose| x cell).
    elbows, platform : (N, 4, 3) the elbows E_i and platform joints A_i [mm], elbow out.
    gamma_index : {reading of Γ: (N,) Γ} (:func:`urr2rru.transmission.local_transmission_index`).
    sigma_actuated, sigma_paper : (N,) smallest singular value of the normalised G of the
        actuated joints and of the paper's inputs (:func:`urr2rru.singularity.forward_measures`).
    good : the threshold of good transmission: the GTW is where Γ >= good (the paper's 0.7).
    """

    design: Design
    grid: object
    reading: str
    beta: np.ndarray
    gamma: np.ndarray
    z0: np.ndarray
    cell: np.ndarray
    tip: np.ndarray
    elbows: np.ndarray
    platform: np.ndarray
    gamma_index: dict
    sigma_actuated: np.ndarray
    sigma_paper: np.ndarray
    good: float = GOOD_TRANSMISSION
    _memo: dict = field(default_factory=dict, compare=False, repr=False)

    def memo(self, key, compute):
        """``compute()`` once per sample and ``key``: what several indices share (e.g. the
        statics or the constraint indices at a strided subset of W) is computed once."""
        if key not in self._memo:
            self._memo[key] = compute()
        return self._memo[key]

    @property
    def size(self):
        """N, the number of poses of W."""
        return int(self.beta.size)

    def strided(self, max_poses):
        """Indices of at most ``max_poses`` poses of W, evenly strided (all if fewer)."""
        return np.arange(0, self.size, max(1, -(-self.size // int(max_poses))))


@dataclass(frozen=True)
class Index:
    """One index of the design space (module doc).

    ``compute(sample, reading)`` returns a float (or None where it has no value) for a
    non-empty sample; ``reading`` is one of ``readings`` (None for an index without readings).
    On an empty workspace the index is ``empty`` (None: no value, with the reason).
    ``scaling`` p: the value is multiplied by k**p when every length of the design (and z0)
    is multiplied by k. ``direction``: "max" or "min", which is better. ``label``,
    ``factor`` and ``fmt``: how the design chapter's tables show it (value x factor, format
    ``fmt``; no column if ``label`` is None).
    """

    name: str
    units: str
    scaling: float
    direction: str
    description: str
    compute: Callable
    readings: tuple | None = None
    empty: float | None = None
    label: str | None = None
    factor: float = 1.0
    fmt: str = ".3f"

    def value(self, sample):
        """The index on ``sample``: a float or None, or {reading: ...} if it has readings."""
        if self.readings is None:
            return self._one(sample, None)
        return {r: self._one(sample, r) for r in self.readings}

    def _one(self, sample, reading):
        if sample.size == 0:
            return self.empty
        value = self.compute(sample, reading)
        if isinstance(value, (int, np.integer)) and not isinstance(value, bool):
            return int(value)
        if value is None or not np.isfinite(value):
            return None
        return float(value)

    def describe(self):
        """JSON-ready: every field but the function and the table layout (``readings`` an
        empty list for an index without readings)."""
        return {"name": self.name, "units": self.units, "scaling": self.scaling,
                "direction": self.direction, "description": self.description,
                "readings": list(self.readings or ())}


def poses(sample, reading=None):
    """The number of grid poses in W (the lattice scales with l: scale-free)."""
    return sample.size


def pose_volume(sample, reading=None):
    """Pose-space volume of W [rad² mm]."""
    return np.sum(sample.cell)


def tool_tip_volume(sample, reading=None):
    """Volume of the tool tip's point set over W [mm³]."""
    return np.sum(sample.tip)


def _good(sample, reading):
    return sample.gamma_index[reading] >= sample.good


def gtw_share(sample, reading):
    """Share of W's pose-space volume where Γ (``reading``) >= ``sample.good`` (the GTW;
    the paper's 0.7 by default)."""
    return np.sum(sample.cell[_good(sample, reading)]) / np.sum(sample.cell)


def gtw_tool_tip_volume(sample, reading):
    """Tool-tip volume of the GTW [mm³]."""
    return np.sum(sample.tip[_good(sample, reading)])


def gti(sample, reading):
    """Global transmission index: the mean of Γ over the poses of W (a regular grid)."""
    return np.mean(sample.gamma_index[reading])


def forward_sigma_min(sample, reading=None):
    """Worst forward conditioning of the actuated joints over W."""
    return np.nanmin(sample.sigma_actuated)


def paper_inputs_sigma_min(sample, reading=None):
    """Worst forward conditioning of the paper's inputs over W."""
    return np.nanmin(sample.sigma_paper)


def link_clearance(sample, reading=None):
    """Smallest distance between links of different branches over a strided sample of W,
    over l (:func:`urr2rru.workspace.branch_link_distance`)."""
    idx = sample.strided(CLEARANCE_SAMPLE)
    elbows = sample.elbows[idx]
    joints = np.stack([np.broadcast_to(base_points(sample.design), elbows.shape), elbows,
                       sample.platform[idx]], -2)
    return np.nanmin(link_distance_of_points(joints)) / sample.design.l


def footprint(sample, reading=None):
    """Area of the smallest disk about Z holding the base joints, the elbows and the platform
    joints at every pose of W [mm²]."""
    pts = np.concatenate([sample.elbows, sample.platform], -2)
    radius = float(np.max(np.hypot(pts[..., 0], pts[..., 1])))
    return np.pi * max(sample.design.e2, radius) ** 2


def gtw_per_footprint(sample, reading):
    """Size-free GTW index: the GTW's tool-tip volume over footprint^(3/2)."""
    return gtw_tool_tip_volume(sample, reading) / footprint(sample) ** 1.5


def _constraint(sample):
    """(indices of the strided poses, :func:`urr2rru.constraint.constraint_indices` there),
    computed once per sample (:meth:`WorkspaceSample.memo`)."""
    from ..constraint import constraint_indices

    def compute():
        idx = sample.strided(CONSTRAINT_SAMPLE)
        return idx, constraint_indices(sample.beta[idx], sample.gamma[idx], sample.z0[idx],
                                       sample.design, on_unreachable="nan")
    return sample.memo("constraint", compute)


def oci_min(sample, reading):
    """The smallest output constraint index OCI (``reading``: min over the three-actuator
    subsets, or that of the best subset) over a strided sample of W."""
    _, res = _constraint(sample)
    return np.nanmin(res["OCI"][reading]) if np.isfinite(res["OCI"][reading]).any() else None


def gtcw_share(sample, reading):
    """Share of W's pose-space volume where Θ (``reading``) >= ``sample.good`` (0.7): the good
    transmission-and-constraint workspace (GTCW). Under the paper's reading Θ = min(Γ, OCI),
    so only the GTW's poses can count and only they are evaluated (at most
    :data:`CONSTRAINT_SAMPLE` of them, evenly strided: the GTCW share never exceeds the
    GTW's); under the best combination, the strided sample of W of :func:`oci_min`."""
    from ..constraint import constraint_indices

    total = np.sum(sample.cell)
    if reading != "paper":
        idx, res = _constraint(sample)
        good = res["Theta"][reading] >= sample.good
        return np.sum(sample.cell[idx][good]) / np.sum(sample.cell[idx])
    gtw = np.flatnonzero(_good(sample, "paper"))
    if gtw.size == 0:
        return 0.0
    pick = gtw[::max(1, -(-gtw.size // CONSTRAINT_SAMPLE))]
    theta = constraint_indices(sample.beta[pick], sample.gamma[pick], sample.z0[pick],
                               sample.design, readings=("paper",),
                               on_unreachable="nan")["Theta"]["paper"]
    held = np.sum(sample.cell[pick][theta >= sample.good]) / np.sum(sample.cell[pick])
    return held * np.sum(sample.cell[gtw]) / total


STIFFNESS_SAMPLE = 16
"""At most this many workspace poses (evenly strided) enter the stiffness and accuracy
indices (:mod:`urr2rru.stiffness`: a few ms a design)."""


def stiffness_min(sample, reading=None):
    """The worst translational stiffness of the tool tip over a strided sample of W [N/mm]:
    the smallest eigenvalue of (C_tt)⁻¹, C = K⁻¹ at D, under the stiffness model's stated
    defaults (steel, link diameter 0.05 l, k_actuator 10⁷ N mm/rad x (l / 400 mm)³)."""
    from ..stiffness import stiffness_matrix
    from ..stiffness import worst_translational_stiffness
    idx = sample.strided(STIFFNESS_SAMPLE)
    K = stiffness_matrix(sample.beta[idx], sample.gamma[idx], sample.z0[idx], sample.design,
                         at="tip")
    k = worst_translational_stiffness(K)
    return np.nanmin(k) if np.isfinite(k).any() else None


def accuracy_worst(sample, reading=None):
    """The worst tool-tip error from actuator errors over a strided sample of W [mm]: the
    largest exact 16-vertex bound for errors within ±10 arcsec
    (:func:`urr2rru.stiffness.vertex_bound`; forward-singular poses left out)."""
    from ..stiffness import DEFAULT_ACTUATOR_TOL
    from ..stiffness import vertex_bound
    idx = sample.strided(STIFFNESS_SAMPLE)
    bound, _ = vertex_bound(sample.beta[idx], sample.gamma[idx], sample.z0[idx], sample.design,
                            DEFAULT_ACTUATOR_TOL)
    return np.nanmax(bound) if np.isfinite(bound).any() else None


INDICES = [
    Index("poses", "1", 0, "max", "grid poses in the workspace W", poses, empty=0,
          label="poses", fmt=".0f"),
    Index("pose_volume", "rad^2 mm", 1, "max", "pose-space volume of W", pose_volume,
          empty=0.0),
    Index("tool_tip_volume", "mm^3", 3, "max", "volume of the tool tip's point set over W",
          tool_tip_volume, empty=0.0, label="tool-tip workspace [dm³]", factor=1e-6),
    Index("gtw_share", "1", 0, "max",
          "share of W's pose-space volume where Γ >= 0.7 (good-transmission workspace)",
          gtw_share, readings=GAMMA_READINGS, label="GTW share [%]", factor=100.0,
          fmt=".1f"),
    Index("gtw_tool_tip_volume", "mm^3", 3, "max",
          "tool-tip volume of the good-transmission workspace", gtw_tool_tip_volume,
          readings=GAMMA_READINGS, empty=0.0, label="GTW tool-tip [dm³]", factor=1e-6,
          fmt=".4f"),
    Index("gti", "1", 0, "max", "global transmission index: the mean of Γ over W", gti,
          readings=GAMMA_READINGS, label="GTI"),
    Index("gtw_per_footprint", "1", 0, "max",
          "size-free GTW index: GTW tool-tip volume over footprint^(3/2)", gtw_per_footprint,
          readings=GAMMA_READINGS),
    Index("forward_sigma_min", "1", 0, "max",
          "worst forward conditioning of the actuated joints over W (smallest sigma_min of "
          "G_actuated diag(1, 1, l) / l^2)", forward_sigma_min,
          label="worst σ_min (actuated)"),
    Index("paper_inputs_sigma_min", "1", 0, "max",
          "worst forward conditioning of the paper's inputs over W (zero on a self-motion)",
          paper_inputs_sigma_min),
    Index("link_clearance", "1", 0, "max",
          "smallest distance between links of different branches over W, over l",
          link_clearance),
    Index("footprint", "mm^2", 2, "min",
          "area of the smallest disk about Z holding every joint over W", footprint,
          label="footprint [m²]", factor=1e-6),
    Index("statics_isotropic_min", "1/mm", -1, "max",
          "worst isotropic force capability at the tool tip over W per unit torque limit "
          "(N per N mm; urr2rru.statics, a strided sample of W)", worst_isotropic_capability),
    Index("statics_peak_ratio_max", "1", 0, "min",
          "worst peak torque of the four actuators over the best three's, a payload at the "
          "tool tip, over W (urr2rru.statics, a strided sample of W)", worst_peak_torque_ratio),
    Index("oci_min", "1", 0, "max",
          "smallest output constraint index over W (κ per three-actuator subset; min over "
          "the subsets, or the best subset's)", oci_min, readings=GAMMA_READINGS),
    Index("gtcw_share", "1", 0, "max",
          "share of W's pose-space volume where Θ = min(λ, η, OCI) of the subsets >= 0.7 "
          "(good transmission-and-constraint workspace)", gtcw_share,
          readings=GAMMA_READINGS),
    Index("stiffness_min", "N/mm", 1, "max",
          "worst translational stiffness of the tool tip over W (virtual joints; steel, "
          "d = 0.05 l, k_actuator ∝ l³)", stiffness_min, label="worst stiffness [N/mm]",
          fmt=".1f"),
    Index("accuracy_worst", "mm", 1, "min",
          "worst tool-tip error over W from actuator errors within ±10 arcsec (16 vertices)",
          accuracy_worst, label="worst error [µm]", factor=1e3, fmt=".1f"),
]
"""The indices of the design space, in the order of the records and tables."""


def index_by_name(name):
    """The :class:`Index` of :data:`INDICES` called ``name``, or None if none is."""
    return next((ix for ix in INDICES if ix.name == name), None)


def describe_indices():
    """JSON-ready list of every index (every field but the function)."""
    return [ix.describe() for ix in INDICES]
