"""Regular pose grids: the one rule every search builds its axes with, and the size limit.

An axis covers [low, high] with both ends included and the smallest number of points
that keeps the spacing at most the requested step (so a range that is a whole number
of steps gets exactly that step).

Every grid counts its poses before anything is allocated and refuses more than
``max_poses`` (default :data:`DEFAULT_MAX_POSES`) with :class:`GridTooLargeError`, which
names the estimate (poses and memory) and the limit. The searches then work block by
block, so that their memory is the result grids plus one block.
"""

from __future__ import annotations

import functools
import math
import numbers

import numpy as np

from .checks import check_count
from .checks import check_real
from .errors import GridTooLargeError
from .errors import InvalidOptionError
from .geometry import check_pose

__all__ = ["DEFAULT_MAX_POSES", "axis", "axis_size", "box_axes", "check_box", "check_grid_size",
           "check_max_poses", "format_count", "pose_axes", "refuse_out_of_memory"]

DEFAULT_MAX_POSES = 20_000_000
"""Largest grid a search builds unless told otherwise (``max_poses=``, ``--max-poses``):
2e7 poses. The book's finest grid, the workspace at 0.5 deg x 1 mm, has 1.1e7 (the
paper's singularity grid, 1 deg x 1 deg x 2 mm, 2 050 401); at the limit the singularity
search's result grids take 1.5 GB (73 bytes a pose) and about a minute on two cores."""


def check_max_poses(max_poses):
    """None (the default limit) or a pose count >= 1; returns the limit in force."""
    return DEFAULT_MAX_POSES if max_poses is None else check_count(max_poses, "max_poses")


def _size(nbytes):
    for unit, scale in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if nbytes >= scale:
            return f"{nbytes / scale:.3g} {unit}"
    return f"{nbytes:.0f} B"


def format_count(n):
    """A pose count as it reads best: every digit up to 1e15 (so that 20000001 does not
    read as the limit 2e+07), else 3 significant digits."""
    n = float(n)
    return f"{int(n):d}" if n < 1e15 and n == int(n) else f"{n:.3g}"


def check_grid_size(shape, what, bytes_per_pose, max_poses=None):
    """Refuse a grid of ``shape`` (counts, floats allowed for estimates beyond int) with
    more than ``max_poses`` poses; returns the number of poses (int).

    The message names ``what``, the shape, the poses and the memory of the result grids
    (``bytes_per_pose``), the limit and how to raise it."""
    limit = check_max_poses(max_poses)
    poses = math.prod(float(n) for n in shape)  # inf, not an overflow warning, if huge
    if not poses <= limit:
        dims = " x ".join(f"{float(n):.6g}" for n in shape)
        raise GridTooLargeError(
            f"{what}: the grid {dims} = {format_count(poses)} poses (about "
            f"{_size(poses * bytes_per_pose)} of results) exceeds the limit of "
            f"{format_count(limit)} poses; use a coarser step or a "
            "smaller range, or raise the limit (max_poses=, or --max-poses on the command "
            "line)", poses=poses, limit=limit)
    return int(poses)


def axis_size(low, high, step, name="axis"):
    """The number of points of :func:`axis` (a float: it may be too large for an int),
    after validating the range and the step."""
    step = check_real(step, f"grid: the step of {name}", 0.0, low_open=True)
    low = check_real(low, f"grid: the low end of the {name} range")
    high = check_real(high, f"grid: the high end of the {name} range")
    if high < low:
        raise InvalidOptionError(f"grid: {name} range must have low <= high, got "
                                 f"({low:g}, {high:g})")
    with np.errstate(over="ignore"):
        return float(np.ceil((high - low) / step - 1e-9)) + 1.0


def axis(low, high, step, name="axis", max_points=None):
    """Points of one grid axis: ``numpy.linspace(low, high, n)`` with n the smallest count
    whose spacing is at most ``step``. Raises InvalidOptionError for a non-positive or
    non-finite step, or a range that is not finite with low <= high, and
    GridTooLargeError for more than ``max_points`` points (default
    :data:`DEFAULT_MAX_POSES`)."""
    n = axis_size(low, high, step, name)
    check_grid_size((n,), f"grid axis {name}", 8, max_points)
    return np.linspace(float(low), float(high), int(n))


def check_box(box, keys=("beta", "gamma", "z0")):
    """A box {"beta", "gamma", "z0": (low, high)}: a mapping with a pair of numbers per
    key. Returns a dict of float pairs (the ranges themselves are checked by
    :func:`axis_size`)."""
    if not hasattr(box, "keys") or any(k not in box for k in keys):
        raise InvalidOptionError(f"box must map {', '.join(keys)} to (low, high), got "
                                 f"{box!r:.80}")
    out = {}
    for k in keys:
        pair = box[k]
        if (isinstance(pair, (str, bytes)) or not hasattr(pair, "__len__") or len(pair) != 2
                or not all(isinstance(v, numbers.Real) and not isinstance(v, bool)
                           for v in pair)):
            raise InvalidOptionError(f"box[{k!r}] must be a pair (low, high) of numbers, got "
                                     f"{pair!r:.80}")
        out[k] = (float(pair[0]), float(pair[1]))
    return out


def box_axes(box, steps, what="pose grid", bytes_per_pose=8, max_poses=None):
    """Three grid axes (beta, gamma, z0) covering a box {"beta", "gamma", "z0": (low, high)}
    with ``steps`` (beta [rad], gamma [rad], z0 [mm]) (the rule of :func:`axis`); the box's
    corners must be poses. The grid may hold at most ``max_poses`` poses
    (:func:`check_grid_size`, counted before any axis is built; ``what`` and
    ``bytes_per_pose`` describe the search that will fill it)."""
    box = check_box(box)
    if isinstance(steps, (str, bytes)) or not hasattr(steps, "__len__") or len(steps) != 3:
        raise InvalidOptionError(f"grid: steps must be (beta [rad], gamma [rad], z0 [mm]), got "
                                 f"{steps!r:.80}")
    keys = ("beta", "gamma", "z0")
    sizes = [axis_size(*box[k], step, k) for k, step in zip(keys, steps)]
    check_grid_size(sizes, what, bytes_per_pose, max_poses)
    axes = tuple(np.linspace(*box[k], int(n)) for k, n in zip(keys, sizes))
    check_pose(axes[0][[0, -1]], axes[1][[0, -1]], axes[2][[0, -1]])
    return axes


def pose_axes(box, step_angle, step_length, max_poses=None, what="pose grid",
              bytes_per_pose=8):
    """:func:`box_axes` with one step for beta and gamma [rad] and one for z0 [mm]."""
    return box_axes(box, (step_angle, step_angle, step_length), what, bytes_per_pose,
                    max_poses)


def refuse_out_of_memory(what):
    """Decorator of a batch entry point without a grid (a batch of poses the caller
    built): a :class:`MemoryError` inside becomes :class:`GridTooLargeError` naming
    ``what``, so that only the package's errors leave it."""
    def decorate(function):
        @functools.wraps(function)
        def guarded(*args, **kwargs):
            try:
                return function(*args, **kwargs)
            except MemoryError:
                raise GridTooLargeError(
                    f"{what}: the batch needs more memory than is available; split it into "
                    "smaller batches") from None
        return guarded
    return decorate
