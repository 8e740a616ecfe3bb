"""Regular pose grids: the one rule every search builds its axes with.

An axis covers [low, high] with both ends included and the smallest number of points
that keeps the spacing at most the requested step (so a range that is a whole number
of steps gets exactly that step).
"""

from __future__ import annotations

import numpy as np

from .errors import InvalidOptionError
from .geometry import check_pose

__all__ = ["axis", "pose_axes"]


def axis(low, high, step, name="axis"):
    """Points of one grid axis: ``numpy.linspace(low, high, n)`` with n the smallest count
    whose spacing is at most ``step``. Raises InvalidPoseError for a non-positive or
    non-finite step, or a range that is not finite with low <= high."""
    if not (np.isfinite(step) and step > 0):
        raise InvalidOptionError(f"grid: the step of {name} must be a positive finite number, "
                               f"got {step}")
    low, high = float(low), float(high)
    if not (np.isfinite(low) and np.isfinite(high) and high >= low):
        raise InvalidOptionError(f"grid: {name} range must be finite with low <= high, "
                               f"got ({low}, {high})")
    n = int(np.ceil((high - low) / step - 1e-9)) + 1
    return np.linspace(low, high, n)


def pose_axes(box, step_angle, step_length):
    """Three grid axes (beta, gamma, z0) covering a box {"beta", "gamma", "z0": (low, high)},
    steps in radians and millimetres (:func:`axis`); the box's corners must be poses."""
    axes = (axis(*box["beta"], step_angle, "beta"), axis(*box["gamma"], step_angle, "gamma"),
            axis(*box["z0"], step_length, "z0"))
    check_pose(axes[0][[0, -1]], axes[1][[0, -1]], axes[2][[0, -1]])
    return axes
