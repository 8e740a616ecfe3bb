"""Benchmark of the workspace search (§6) against a plain per-pose scalar Python baseline.

``run(rng)`` returns a list of entries {"name", "seconds", "per_item_us",
"ratio_vs_baseline", "items", "baseline_per_item_us", "notes", ...}. The baseline
(math module only, one pose at a time, written from the geometry with points and
dot products, not from the package) runs on a subset of the grid and is
extrapolated per pose; before timing it is checked against the package on that
subset (same workspace membership for every variant, largest joint angles within
1e-6 rad). Also reported: the peak memory of the default grid (tracemalloc).
"""

from __future__ import annotations

import math
import tracemalloc

import numpy as np

import timing as _timing  # benchmarks/timing.py (run.py puts benchmarks/ on sys.path)
from urr2rru import workspace as W
from urr2rru.geometry import PAPER_DESIGN
from urr2rru.grid import pose_axes

L, E1, E2 = PAPER_DESIGN.l, PAPER_DESIGN.e1, PAPER_DESIGN.e2
LIMIT = PAPER_DESIGN.joint_limit
MARGIN = W.SINGULARITY_MARGIN
REPEATS = 3
N_BASELINE = 20000
CHECK_TOL = 1e-6  # rad (the package stores float32 angles)


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _angle(a, b):
    """Angle between two vectors [rad]."""
    c = _dot(a, b) / math.sqrt(_dot(a, a) * _dot(b, b))
    return math.acos(max(-1.0, min(1.0, c)))


def baseline_pose(beta, gamma, z0):
    """One pose: None if unreachable or near-singular, else the largest joint angle of each
    reading, from the points B, E, A and the platform normal (vectors, math module)."""
    cb, sb, cg, sg = math.cos(beta), math.sin(beta), math.cos(gamma), math.sin(gamma)
    tb = sb / cb
    P = (z0 * tb, 0.0, z0)
    u, v_, w = (cb, 0.0, -sb), (sb * sg, cg, cb * sg), (sb * cg, -sg, cb * cg)
    platform_local = ((0.0, -E1, 0.0), (0.0, E1, 0.0), (-E1, 0.0, 0.0), (E1, 0.0, 0.0))
    bases = ((0.0, -E2, 0.0), (0.0, E2, 0.0), (-E2, 0.0, 0.0), (E2, 0.0, 0.0))
    inwards = ((0.0, 1.0, 0.0), (0.0, -1.0, 0.0), (1.0, 0.0, 0.0), (-1.0, 0.0, 0.0))
    down12 = (sb, 0.0, cb)
    lo, hi = 2 * L * math.sin(MARGIN / 2), 2 * L * math.cos(MARGIN / 2)
    base, plat, middle, uj = [], [], [], [abs(beta), abs(gamma)]
    for i in range(4):
        a_loc = platform_local[i]
        A = tuple(P[k] + u[k] * a_loc[0] + v_[k] * a_loc[1] + w[k] * a_loc[2] for k in range(3))
        B, n_in = bases[i], inwards[i]
        n_down = down12 if i < 2 else (0.0, 0.0, 1.0)
        d = tuple(A[k] - B[k] for k in range(3))
        h, v = _dot(d, n_in), _dot(d, n_down)
        r = math.hypot(h, v)
        if not lo <= r <= hi:
            return None
        psi_p = math.atan2(v, h) + math.acos(r / (2 * L))
        E = tuple(B[k] + L * (math.cos(psi_p) * n_in[k] + math.sin(psi_p) * n_down[k])
                  for k in range(3))
        prox = tuple(E[k] - B[k] for k in range(3))
        dist_up = tuple(E[k] - A[k] for k in range(3))
        base.append(_angle(prox, (0.0, 0.0, 1.0)))
        plat.append(_angle(dist_up, (-w[0], -w[1], -w[2])))
        middle.append(_angle(prox, tuple(-x for x in dist_up)))
        if i < 2:   # U at B1, B2: the link's angle from the turned branch plane's down axis
            uj.append(_angle(prox, n_down))
        else:       # U at A3, A4: the link's angle about Y from the platform normal's XZ part
            m = (-w[0], 0.0, -w[2])
            uj.append(_angle((dist_up[0], 0.0, dist_up[2]), m))
    return {"base": max(base), "platform": max(plat), "ends": max(base + plat),
            "middle": max(middle), "ujoint": max(uj)}


def baseline_search(poses):
    return [baseline_pose(*p) for p in poses]


def _best(fn, repeats=REPEATS):
    """Best wall time of `repeats` calls of fn() (benchmarks/timing.py)."""
    return _timing.best_time(fn, repeats)


def _check(res, idx, base):
    worst = 0.0
    for (ib, ig, iz), ref in zip(idx, base):
        ok = bool(res.regular[ib, ig, iz])
        if ok != (ref is not None):
            raise SystemExit(f"bench_workspace: baseline and package disagree on reach at "
                             f"index {(ib, ig, iz)}")
        if ref is None:
            continue
        for reading, value in ref.items():
            worst = max(worst, abs(float(res.largest[reading][ib, ig, iz]) - value))
    if not worst <= CHECK_TOL:
        raise SystemExit(f"bench_workspace: baseline disagrees with the package by {worst:.2e} "
                         f"rad > {CHECK_TOL:g}; not benchmarking against a wrong baseline")
    return worst


def run(rng):
    """Time the default grid (eq 37's box, 1 deg, 2 mm) and the baseline on a random subset."""
    axes = pose_axes(W.eq37_box(PAPER_DESIGN), math.radians(1.0), 2.0)
    shape = tuple(a.size for a in axes)
    n = int(np.prod(shape))
    res = W.search(*axes)
    flat = rng.choice(n, size=min(N_BASELINE, n), replace=False)
    idx = list(zip(*np.unravel_index(flat, shape)))
    poses = [(float(axes[0][i]), float(axes[1][j]), float(axes[2][k])) for i, j, k in idx]
    worst = _check(res, idx, baseline_search(poses))

    seconds, base_s = _timing.best_times([lambda: W.search(*axes),
                                          lambda: baseline_search(poses)], REPEATS)
    tracemalloc.start()
    W.search(*axes)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    per, base_per = seconds / n, base_s / len(poses)
    reach_fraction = float(res.regular.mean())
    return [{
        "name": "workspace_search_default_grid",
        "seconds": seconds,
        "per_item_us": per * 1e6,
        "ratio_vs_baseline": base_per / per,
        "items": n,
        "baseline_items": len(poses),
        "baseline_seconds": base_s,
        "baseline_per_item_us": base_per * 1e6,
        "baseline_seconds_extrapolated": base_per * n,
        "baseline_check_max_abs_diff_rad": worst,
        "peak_memory_mb": peak / 1e6,
        "grid_shape": list(shape),
        "reachable_fraction": reach_fraction,
        "target_ratio": 150,
        "meets_target": bool(base_per / per >= 150),
        "repeats": REPEATS,
        "notes": ("urr2rru.workspace.search on eq 37's box at 1 deg, 2 mm (reach, singularity "
                  "margin 5 deg, largest joint angle of the 5 readings), one call, best of "
                  f"{REPEATS}. Baseline: scalar per-pose loop (math module, points and dot "
                  f"products) on {len(poses)} random grid poses, best of {REPEATS} (timed in "
                  "turn with the package), "
                  "extrapolated per pose; checked against the package first. Peak memory: "
                  "tracemalloc during one search of the default grid (includes the result "
                  "arrays: one bool and five float32 per pose)."),
    }]


if __name__ == "__main__":  # pragma: no cover
    import json
    print(json.dumps(run(np.random.default_rng(20180917)), indent=2))
