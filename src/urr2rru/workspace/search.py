"""The workspace search of paper §6 (Fig. 8) on a grid of poses, and its result.

Every condition is that of :mod:`.conditions`, evaluated on whole slabs of the grid in
one pass (no loop per pose).
"""

from __future__ import annotations

from dataclasses import dataclass
from dataclasses import field

import numpy as np

from .. import compiled
from ..checks import check_choice
from ..checks import check_count
from ..checks import check_threads
from ..errors import InvalidOptionError
from ..geometry import PAPER_DESIGN
from ..geometry import Design
from ..geometry import branch_links
from ..geometry import check_design
from ..geometry import check_pose
from ..geometry import chord_components
from ..geometry import tool_tip
from ..geometry import within_reach
from ..grid import check_grid_size
from ..parallel import fan_out
from .conditions import READING_LABELS
from .conditions import READINGS
from .conditions import SINGULARITY_MARGIN
from .conditions import check_margin
from .conditions import tool_tip_jacobian_determinant

__all__ = ["WorkspaceResult", "search", "search_lattice"]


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
    _regular_poses: tuple = field(default=None, init=False, repr=False, compare=False)

    def _on_regular(self):
        """(ib, ig, iz, tip (n, 3), |det| x cell weight (n,)) of the regular poses, C order,
        computed once: every variant is a subset of them (a grid of 1e7 poses would
        otherwise recompute the tool tips for each of the six variants)."""
        if self._regular_poses is None:
            ib, ig, iz = np.nonzero(self.regular)
            b, g, z = self.beta[ib], self.gamma[ig], self.z0[iz]
            wb, wg, wz = self.cell_weights()
            det = (tool_tip_jacobian_determinant(b, g, z, self.design) if ib.size
                   else np.zeros(0))
            self._regular_poses = (ib, ig, iz, tool_tip(self.design, b, g, z),
                                   np.abs(det) * wb[ib] * wg[ig] * wz[iz])
        return self._regular_poses

    def _selected(self, variant, limit):
        """Which of the regular poses (:meth:`_on_regular`) a variant keeps, (n,) bool."""
        ib, ig, iz = self._on_regular()[:3]
        return self.mask(variant, limit)[ib, ig, iz]

    @property
    def cell(self):
        """Grid spacing (dbeta, dgamma, dz0) [rad, rad, mm] (0 on a one-point axis)."""
        return tuple(float(a[1] - a[0]) if a.size > 1 else 0.0
                     for a in (self.beta, self.gamma, self.z0))

    def cell_weights(self):
        """Trapezoid weights of the three axes (half a cell at each end of an axis): three
        1-D arrays [rad, rad, mm]; the pose-space weight of pose (i, j, k) is their product."""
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
            raise InvalidOptionError(f"variant must be one of {('reach',) + tuple(self.largest)}, "
                             f"got {variant!r}")
        limit = self.design.joint_limit if limit is None else limit
        with np.errstate(invalid="ignore"):
            return self.largest[variant] <= np.float32(limit)

    def poses(self, variant="ends", limit=None):
        """The workspace poses as three 1-D arrays (beta, gamma, z0)."""
        ib, ig, iz = (i[self._selected(variant, limit)] for i in self._on_regular()[:3])
        return self.beta[ib], self.gamma[ig], self.z0[iz]

    def pose_volume(self, variant="ends", limit=None):
        """Pose-space volume [rad^2 mm]: the poses counted with trapezoid cell weights."""
        wb, wg, wz = self.cell_weights()
        m = self.mask(variant, limit)
        return float(np.einsum("ijk,i,j,k->", m.astype(float), wb, wg, wz))

    def tool_tip_volume(self, variant="ends", limit=None):
        """Volume of the tool-tip point set [mm^3]: sum of |det dD/dpose| x cell weight.

        Exact in the limit of a fine grid when the map pose -> tool tip is one to
        one on the workspace (its determinant never vanishes for H > 0, |gamma| < 90°).
        """
        volume = self._on_regular()[4][self._selected(variant, limit)]
        return float(np.sum(volume)) if volume.size else 0.0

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
        """JSON-ready summary: points, ranges (degrees, mm), tool-tip extents, volumes; for
        an empty variant the ranges are None and ``reason`` says why."""
        b, g, z = self.poses(variant, limit)
        tip = self._on_regular()[3][self._selected(variant, limit)]
        out = {"points": int(b.size), "reading": READING_LABELS.get(variant, variant)}
        if b.size == 0:
            why = "empty: no grid pose satisfies the conditions of this variant"
            out.update(beta_deg=None, gamma_deg=None, z0_mm=None,
                       tool_tip_mm={"x": None, "y": None, "z": None, "reason": why},
                       pose_volume_deg2_mm=0.0, tool_tip_volume_mm3=0.0, reason=why)
            return out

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

    No trigonometric function per pose: the link angles' sines and cosines are the
    links of :func:`urr2rru.geometry.branch_links` over l (sin psi_p = p_v / l,
    sin psi_d = d_v / l, cos psi_d = d_h / l). Every joint angle of every reading is an
    arccos of such a product (see :func:`_joint_angles_from_plane`), so the largest is
    arccos of the smallest cosine (for "middle", 2 arccos of the smallest r / 2l).
    """
    inv_l = 1.0 / design.l
    ok = None
    sp, sd, cd, cmax = [], [], [], None
    for h, v in chord_components(design, cb, sb, cg, sg, z):
        r = np.sqrt(h * h + v * v)
        good = within_reach(design, h, v) if hi is None else (r <= hi) & (r >= lo) & (r > 0)
        ok = good if ok is None else ok & good
        p_h, p_v, d_h, d_v = branch_links(design, h, v, 1.0)  # elbow out
        sp.append(p_v * inv_l)       # sin psi_p
        sd.append(d_v * inv_l)       # sin psi_d
        cd.append(d_h * inv_l)       # cos psi_d
        c = r * (0.5 * inv_l)        # r / 2l = cos(bend / 2)
        cmax = c if cmax is None else np.minimum(cmax, c)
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


def _check_search_arguments(axes, design, margin, readings, chunk, max_poses):
    """Entry checks of :func:`search`: the axes as 1-D float arrays of poses, the readings
    as a tuple, the margin, the chunk; refuses a grid of more than ``max_poses`` poses
    before its result arrays are allocated."""
    margin = check_margin(margin)
    check_design(design)
    chunk = check_count(chunk, "chunk")
    if isinstance(readings, str) or not isinstance(readings, (tuple, list)):
        raise InvalidOptionError(f"readings must be a tuple of {READINGS}, got {readings!r:.80}")
    for r in readings:
        check_choice(r, "reading", READINGS)
    out = []
    for name, a in zip(("beta", "gamma", "z0"), axes):
        try:
            a = np.asarray(a, float).ravel()
        except (TypeError, ValueError):
            raise InvalidOptionError(f"grid: the {name} axis must be numbers, got "
                                     f"{a!r:.80}") from None
        if a.size == 0:
            raise InvalidOptionError("grid: every axis needs at least one value")
        out.append(a)
    b_ax, g_ax, z_ax = out
    check_pose(b_ax, 0.0, 1.0)
    check_pose(0.0, g_ax, 1.0)
    check_pose(0.0, 0.0, z_ax)
    check_grid_size((b_ax.size, g_ax.size, z_ax.size), "workspace search",
                    1 + 4 * len(readings), max_poses)
    return out, tuple(readings), margin, chunk


def search(beta_axis, gamma_axis, z0_axis, design: Design = PAPER_DESIGN,
           margin=SINGULARITY_MARGIN, readings=READINGS, chunk=1 << 16, max_poses=None,
           backend="auto", threads=None):
    """Search the grid beta_axis x gamma_axis x z0_axis (Fig. 8), vectorized.

    Evaluates the reach and singularity conditions and the largest joint angle of
    every reading on whole slabs of about ``chunk`` poses at a time (one numpy
    pass per slab, no loop per pose; peak memory grows with ``chunk``, not with the
    grid). The grid may hold at most ``max_poses`` poses (default
    :data:`urr2rru.grid.DEFAULT_MAX_POSES`; :class:`GridTooLargeError` beyond, before
    anything is allocated). ``backend``: "auto" (the compiled kernel
    ``urr2rru._kernels.workspace_grid`` if it was built: :func:`_search_block` fused per
    pose, held to it by a parity test), "compiled" or "numpy" (:mod:`urr2rru.compiled`);
    the compiled slabs are handed out to ``threads`` threads (default
    :func:`urr2rru.parallel.default_threads`; a grid of fewer than 2^18 poses or of one
    slab runs in the calling thread).

    Parameters
    ----------
    beta_axis, gamma_axis : array_like
        1-D grid axes [rad]; z0_axis : array_like, 1-D [mm].
    design : Design
    margin : float
        Singularity margin [rad] (§6: the bend of every branch kept away from 0 and 180°).
    readings : tuple of str
        Readings of the joint-angle limit to evaluate (:data:`READINGS`).
    chunk, max_poses, backend, threads
        Slab size, grid-size limit, kernel choice and threads (above).

    Returns
    -------
    WorkspaceResult
        The grid, the mask of regular poses and, per reading, the largest joint angle;
        its methods give each variant's poses, volumes and summary.

    Examples
    --------
    The paper's design on a coarse grid over eq 37's box (5°, 20 mm): the poses of the
    workspace with cones at both ends of every branch, and its tool-tip volume [dm³]:

    >>> import numpy as np
    >>> from urr2rru import workspace
    >>> from urr2rru.grid import pose_axes
    >>> axes = pose_axes(workspace.eq37_box(), np.radians(5.0), 20.0)
    >>> result = search(*axes)
    >>> result.summary("ends")["points"], round(result.tool_tip_volume("ends") / 1e6, 3)
    (48, 0.271)
    """
    compiled.kernels(backend)  # checks the backend's name (and that it was built)
    threads = check_threads(threads)
    axes, readings, margin, chunk = _check_search_arguments(
        (beta_axis, gamma_axis, z0_axis), design, margin, readings, chunk, max_poses)
    return _search(*axes, design, margin, readings, chunk, backend, threads)


_THREADED_POSES = 1 << 18
"""Grids of fewer poses run the compiled search in the calling thread unless ``threads`` is
given (measured on the design atlas: 5-8 % faster on the shared 2-core machine)."""


def _search(b_ax, g_ax, z_ax, design, margin, readings, chunk=1 << 16, backend="auto",
            threads=None):
    """Trusted core of :func:`search` (arguments as :func:`_check_search_arguments` returns
    them: 1-D float axes of valid poses, a tuple of readings, a checked margin)."""
    kernel = compiled.kernels(backend)
    nb, ng, nz = b_ax.size, g_ax.size, z_ax.size
    per = max(1, int(chunk) // (ng * nz))
    two_l = 2 * design.l
    lo = 0.0 if margin == 0 else two_l * np.sin(margin / 2)
    hi = None if margin == 0 else two_l * np.cos(margin / 2)  # None: within_reach
    if kernel is not None:
        regular = np.empty((nb, ng, nz), bool)
        largest = {r: np.empty((nb, ng, nz), np.float32) for r in readings}
        outs = [largest.get(r) for r in READINGS]  # the kernel's order; None: not computed
        trig = (np.cos(b_ax), np.sin(b_ax), np.cos(g_ax), np.sin(g_ax))
        z_c = np.ascontiguousarray(z_ax, float)
        args = (float(design.l), float(design.e1), float(design.e2), float(lo),
                0.0 if hi is None else float(hi), hi is None)

        def work(rows):
            for r0 in rows:
                kernel.workspace_grid(*trig, z_c, regular.view(np.uint8), *outs, r0,
                                      min(r0 + per, nb), *args)

        if threads is None and nb * ng * nz < _THREADED_POSES:
            threads = 1  # a design's lattice (~1e4 poses): threads cost more than they gain
        fan_out(work, range(0, nb, per), threads, dynamic=True)  # the kernel releases the GIL
        return WorkspaceResult(b_ax, g_ax, z_ax, regular, largest, design, float(margin),
                               tuple(readings))
    regular = np.zeros((nb, ng, nz), bool)
    largest = {r: np.full((nb, ng, nz), np.nan, np.float32) for r in readings}
    cg, sg = np.cos(g_ax)[:, None], np.sin(g_ax)[:, None]
    z = z_ax[None, :]
    for s in range(0, nb, per):
        b = b_ax[s:s + per, None, None]
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # unreachable: masked
            ok, mins = _search_block(np.cos(b), np.sin(b), cg, sg, z, design, lo, hi,
                                     readings)
        regular[s:s + per] = ok
        for reading, m in mins.items():
            ang = np.arccos(np.clip(m, -1.0, 1.0))
            if reading == "middle":
                ang *= 2
            largest[reading][s:s + per] = np.where(ok, ang, np.nan)
    return WorkspaceResult(b_ax, g_ax, z_ax, regular, largest, design, float(margin),
                           tuple(readings))


def _lattice_axes(steps, ranges, stride=1):
    """Grid axes of index ranges [(lo, hi)] * 3 on a lattice of ``steps``: every
    ``stride``-th lattice node (plus both ends)."""
    out = []
    for step, (lo, hi) in zip(steps, ranges):
        k = np.arange(lo, hi + 1)
        if stride > 1:
            k = np.unique(np.concatenate([k[(k % stride) == 0], [lo, hi]]))
        out.append(k * step)
    return out


def search_lattice(design: Design, steps, outer, coarse=3, readings=READINGS,
                   margin=SINGULARITY_MARGIN, max_poses=None):
    """The workspace search on a lattice, over a box grown to hold every reading's workspace.

    The lattice has nodes ``k * steps[n]`` on axis n (beta, gamma [rad], z0 [mm]) for integer
    k in the index ranges ``outer`` ((lo, hi) per axis, both included). A first search on every
    ``coarse``-th node of ``outer`` finds the workspace roughly; the full lattice is then
    searched on its bounding box, one coarse step wider on every side, widened again wherever
    the workspace touches an inner face, until it touches none (or only the faces of
    ``outer``). ``max_poses`` bounds ``outer``'s pose count (:class:`GridTooLargeError`).

    Returns the :class:`WorkspaceResult` of the final box.
    """
    c = check_count(coarse, "coarse")
    outer = [(int(lo), int(hi)) for lo, hi in outer]
    check_grid_size([hi - lo + 1 for lo, hi in outer], "design grid", 8 * (1 + len(readings)),
                    max_poses)
    coarse_axes = _lattice_axes(steps, outer, c)
    # validated once here (the lattice's axes are valid poses); the searches trust them
    _, readings, margin, _ = _check_search_arguments(coarse_axes, design, margin, readings, 1,
                                                     max_poses)
    rough = _search(*coarse_axes, design, margin, readings)
    union = np.zeros(rough.regular.shape, bool)
    for r in readings:
        union |= rough.mask(r)
    ranges = list(outer)
    if union.any():
        idx = np.nonzero(union)
        ranges = []
        for n, (lo, hi) in enumerate(outer):
            k = np.rint(coarse_axes[n] / steps[n]).astype(int)
            ranges.append((max(lo, int(k[idx[n].min()]) - c), min(hi, int(k[idx[n].max()]) + c)))
    for _ in range(64):  # widen wherever the workspace touches an inner face
        result = _search(*_lattice_axes(steps, ranges), design, margin, readings)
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
