"""Pareto fronts and constrained optima over the designs of an atlas (beyond the paper).

Objectives are maximized (pass the negative of one to minimize it). A design is
dominated when another is at least as good in every objective and better in one; the
front is the set of designs no other dominates.
"""

from __future__ import annotations

import numpy as np

from ..errors import InvalidOptionError
from .metrics import LINK_DIAMETER

__all__ = ["FORWARD_FLOOR", "MIN_POSES", "best", "feasible", "pareto_mask"]

MIN_POSES = 50
"""A design counts only if its workspace holds at least this many grid poses (a smaller
one is not resolved by the grid: its shares move by 2 % per pose)."""


def pareto_mask(objectives):
    """Boolean (n,): the rows of ``objectives`` (n, 2), both maximized, that no other row
    dominates. Rows with a NaN are never on the front. O(n log n): sort by the first
    objective (descending, ties by the second), keep a row when its second objective
    beats every row before it (or repeats the last row kept)."""
    f = np.asarray(objectives, float)
    if f.ndim != 2 or f.shape[1] != 2:
        raise InvalidOptionError(f"pareto_mask: objectives must be (n, 2), got {f.shape}")
    keep = np.zeros(f.shape[0], bool)
    valid = np.flatnonzero(np.all(np.isfinite(f), 1))
    order = valid[np.lexsort((-f[valid, 1], -f[valid, 0]))]
    best_second, last = -np.inf, None
    for k in order:
        if f[k, 1] > best_second or (last is not None and np.array_equal(f[k], f[last])):
            keep[k] = True
            best_second, last = max(best_second, f[k, 1]), k
    return keep


FORWARD_FLOOR = 0.2
"""The smallest acceptable worst forward conditioning of the actuated joints over the
workspace (sigma_min of G diag(1, 1, l) / l^2): below it the four actuated joints come
close to losing control of the platform somewhere in the workspace (designs with a tiny
platform and base, all links bunched around the axis)."""


def feasible(metrics, min_poses=MIN_POSES, clearance=LINK_DIAMETER, forward=FORWARD_FLOOR,
             self_motion=False):
    """Whether a DesignMetrics counts for the front and the optima: a resolved workspace
    (``min_poses``), no two links closer than ``clearance`` (in l), the actuated joints'
    worst forward conditioning at least ``forward`` and, unless ``self_motion`` is
    allowed, no self-motion of the paper's inputs in the workspace."""
    if metrics.poses < min_poses or metrics.link_clearance is None:
        return False
    if metrics.link_clearance < clearance or metrics.forward_sigma_min < forward:
        return False
    return self_motion or not metrics.self_motion


def best(records, score, constraint=None):
    """The record with the largest ``score(record)`` among the feasible ones that meet
    ``constraint(record)`` (both callables); None if there is none."""
    chosen, top = None, -np.inf
    for m in records:
        if not feasible(m) or (constraint is not None and not constraint(m)):
            continue
        s = score(m)
        if s is not None and np.isfinite(s) and s > top:
            chosen, top = m, s
    return chosen
