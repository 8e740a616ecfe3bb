"""Benchmark of the design atlas (beyond the paper) against a plain scalar per-pose baseline.

``design_atlas_30x30`` times :func:`urr2rru.design.sweep.atlas` on the book's atlas
(:data:`urr2rru.design.sweep.BOOK_ATLAS`: 30 x 30 designs, the readings "ends" and
"ujoint"), in process (on the default worker threads, :func:`urr2rru.design.sweep.sweep`).
The baseline is what a plain per-pose loop would do for the same atlas: the workspace test
of every pose of every design's searched box (the scalar baseline of ``bench_workspace``:
points, dot products, the largest angle of every reading) and Γ under both readings at
every pose where the package evaluates it (a scalar version of the §7 index below: IK,
chord forces, constraint wrenches, six 5 x 6 null vectors by Gaussian elimination, math
module only). Both are timed per pose on the paper's design and
extrapolated with each design's own pose counts (``searched_poses``, ``evaluated_poses``);
the baseline does not compute the plates, the forward measures, the clearance or the
footprint, which the package does, so the ratio is conservative. The scalar Γ is checked
against the package before timing.
"""

from __future__ import annotations

import math
import time

import numpy as np

import timing as _timing  # benchmarks/timing.py (run.py puts benchmarks/ on sys.path)
from baseline import cross as _cross
from baseline import dot as _dot
from baseline import null_vector as _null_vector
from bench_workspace import baseline_pose
from urr2rru.design import evaluate
from urr2rru.design.sweep import BOOK_ATLAS
from urr2rru.design.sweep import atlas
from urr2rru.geometry import PAPER_DESIGN
from urr2rru.transmission import local_transmission_index

L, E1, E2 = PAPER_DESIGN.l, PAPER_DESIGN.e1, PAPER_DESIGN.e2
PAIRS = ((1, 2), (1, 3), (1, 4), (2, 3), (2, 4), (3, 4))
N_WORKSPACE, N_GAMMA = 4000, 300
REPEATS = 3
CHECK_TOL = 1e-9


def gamma_scalar(beta, gamma, z0):
    """(Γ paper's reading, Γ best combination) at one pose of the paper's design."""
    cb, sb, cg, sg = math.cos(beta), math.sin(beta), math.cos(gamma), math.sin(gamma)
    P = (z0 * sb / cb, 0.0, z0)
    u, v_ = (cb, 0.0, -sb), (sb * sg, cg, cb * sg)
    A = [tuple(P[k] + s * ax[k] * E1 for k in range(3))
         for s, ax in ((-1, v_), (1, v_), (-1, u), (1, u))]
    B = [(0.0, -E2, 0.0), (0.0, E2, 0.0), (-E2, 0.0, 0.0), (E2, 0.0, 0.0)]
    x1, y = (cb, 0.0, -sb), (0.0, 1.0, 0.0)
    axes = (x1, x1, y, y)
    T, lam = [], []
    for i in range(4):
        d = tuple(A[i][k] - B[i][k] for k in range(3))
        r = math.sqrt(_dot(d, d))
        f = tuple(c / r for c in d)
        T.append(f + _cross(A[i], f))
        n = _cross(axes[i], f)
        out = -1.0 if _dot(n, (B[i][0], B[i][1], 0.0)) < 0 else 1.0
        h = math.sqrt(max(L * L - r * r / 4, 0.0))
        E = tuple(B[i][k] + d[k] / 2 + out * h * n[k] for k in range(3))
        I = axes[i] + _cross(E, axes[i])
        vA = tuple(I[3 + k] + _cross(I[:3], A[i])[k] for k in range(3))
        lam.append(abs(_dot(I[:3], T[i][3:]) + _dot(I[3:], T[i][:3])) / math.sqrt(_dot(vA, vA)))
    couple = (0.0, 0.0, 0.0, sb, 0.0, cb)
    fx = (cb, 0.0, -sb, 0.0, 0.0, 0.0)
    fy = y + _cross(A[2], y)
    worst, best_combination = min(lam), -math.inf
    for i, j in PAIRS:
        rows = []
        for w in (T[i - 1], T[j - 1], couple, fx, fy):
            row = [w[3] / L, w[4] / L, w[5] / L, w[0], w[1], w[2]]
            norm = math.sqrt(sum(c * c for c in row))
            rows.append([c / norm for c in row])
        t = _null_vector(rows)
        O = t[:3] + [c * L for c in t[3:]]
        etas = []
        for k in (1, 2, 3, 4):
            if k in (i, j):
                continue
            Tk = T[k - 1]
            power = abs(_dot(O[:3], Tk[3:]) + _dot(O[3:], Tk[:3]))
            vA = tuple(O[3 + c] + _cross(O[:3], A[k - 1])[c] for c in range(3))
            etas.append(power / math.sqrt(_dot(vA, vA)))
        worst = min(worst, *etas)
        best_combination = max(best_combination, min(etas))
    return worst, min(min(lam), best_combination)


def run(rng):
    """Time the book's atlas in process and the scalar baseline per pose."""
    paper = evaluate(PAPER_DESIGN, BOOK_ATLAS.grid, BOOK_ATLAS.readings, keep_poses=True)
    data = paper["ujoint"].poses_data
    pick = rng.choice(data["beta"].size, size=min(N_GAMMA, data["beta"].size), replace=False)
    poses = [(float(data["beta"][k]), float(data["gamma"][k]), float(data["z0"][k]))
             for k in pick]
    ref = {r: local_transmission_index(data["beta"][pick], data["gamma"][pick],
                                       data["z0"][pick], PAPER_DESIGN, reading=r)["Gamma"]
           for r in ("paper", "best-combination")}
    got = np.array([gamma_scalar(*p) for p in poses])
    err = float(max(np.max(np.abs(got[:, 0] - ref["paper"])),
                    np.max(np.abs(got[:, 1] - ref["best-combination"]))))
    if not err < CHECK_TOL:
        raise SystemExit(f"bench_design: scalar Γ disagrees with the package ({err:.2e})")
    box = [(float(b), float(g), float(z)) for b, g, z in zip(
        rng.uniform(-0.9, 0.9, N_WORKSPACE), rng.uniform(-0.9, 0.9, N_WORKSPACE),
        rng.uniform(0.05, 2.0, N_WORKSPACE) * L)]
    t_ws = _timing.best_time(lambda: [baseline_pose(*p) for p in box], REPEATS) / len(box)
    t_gamma = _timing.best_time(lambda: [gamma_scalar(*p) for p in poses], REPEATS) / len(poses)

    start = time.perf_counter()
    result = atlas(BOOK_ATLAS)
    seconds = time.perf_counter() - start
    records = result.records(BOOK_ATLAS.readings[0])
    searched = sum(m.searched_poses for m in records)
    evaluated = sum(m.evaluated_poses for m in records)
    baseline = searched * t_ws + evaluated * t_gamma
    n = len(records)
    return [{
        "name": "design_atlas_30x30", "seconds": seconds, "items": n,
        "per_item_us": seconds / n * 1e6, "ratio_vs_baseline": baseline / seconds,
        "baseline_items": n, "baseline_seconds_extrapolated": baseline,
        "baseline_per_item_us": baseline / n * 1e6,
        "searched_poses": searched, "gamma_poses": evaluated,
        "baseline_workspace_per_pose_us": t_ws * 1e6,
        "baseline_gamma_both_readings_per_pose_us": t_gamma * 1e6,
        "baseline_check_max_abs_diff": err, "target_ratio": 100,
        "meets_target": bool(baseline / seconds >= 100), "repeats": 1,
        "notes": ("urr2rru.design.sweep.atlas(BOOK_ATLAS): 30 x 30 designs, 3 deg x 0.03 l "
                  "pose grids, readings ends and ujoint, in process on the default worker "
                  "threads (2 here), one run. Items are designs. Baseline: scalar workspace "
                  "test per searched pose "
                  f"({len(box)} random poses) and scalar Γ, both readings, per evaluated pose "
                  f"({len(poses)} workspace poses of the paper's design, checked against the "
                  "package), best of 3 each, extrapolated with every design's pose counts; it "
                  "leaves out the plates, forward measures, clearance and footprint."),
    }]


if __name__ == "__main__":  # pragma: no cover
    import json
    print(json.dumps(run(np.random.default_rng(20180917)), indent=2))
