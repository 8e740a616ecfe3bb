"""Benchmark of the constraint maps (κ, OCI, Θ of the four three-actuator subsets over a
201 × 201 β–γ grid) against a plain scalar implementation.

The baseline computes, one pose at a time with the math module only, the platform joints,
the chord forces T_i, the three constraint wrenches C1..C3 and, for each subset S, the
twist released by each of its six wrenches as the null vector of the other five
(Gaussian elimination, the rows (m/l; f) scaled to unit norm), then κ at the joint centres
(B1, B2 for C2; A3, A4 for C3), η of the three driving branches, λ, OCI_S and Θ_S, and Θ
of both readings. It is checked against ``urr2rru.constraint`` before timing.
"""

from __future__ import annotations

import math

import numpy as np

import timing as _timing  # benchmarks/timing.py (run.py puts benchmarks/ on sys.path)
from baseline import cross as _cross
from baseline import dot as _dot
from baseline import null_vector as _null_vector
from urr2rru.constraint import constraint_map

L, E1, E2 = 400.0, 250.0, 400.0
SUBSETS = ((1, 2, 3), (1, 2, 4), (1, 3, 4), (2, 3, 4))


def _cos_at(f, twist, point):
    """|f·v_P| / (|f| |v_P|) under a twist (ω; v) (6-list)."""
    w, v = twist[:3], twist[3:]
    vp = [v[k] + _cross(w, point)[k] for k in range(3)]
    return min(abs(_dot(f, vp)) / (math.sqrt(_dot(f, f)) * math.sqrt(_dot(vp, vp))), 1.0)


def indices_scalar(beta, gamma, z0):
    """(κ [4][3], Θ_S [4], Θ paper, Θ best-combination) at one pose, plain Python; None if a
    branch cannot reach."""
    cb, sb, cg, sg = math.cos(beta), math.sin(beta), math.cos(gamma), math.sin(gamma)
    P = (z0 * sb / cb, 0.0, z0)
    u, v_ = (cb, 0.0, -sb), (sb * sg, cg, cb * sg)
    A = [tuple(P[k] + s * ax[k] * E1 for k in range(3))
         for s, ax in ((-1, v_), (1, v_), (-1, u), (1, u))]
    B = [(0.0, -E2, 0.0), (0.0, E2, 0.0), (-E2, 0.0, 0.0), (E2, 0.0, 0.0)]
    T, lam = [], []
    for i in range(4):
        d = tuple(A[i][k] - B[i][k] for k in range(3))
        r = math.sqrt(_dot(d, d))
        if r > 2 * L:
            return None
        f = tuple(c / r for c in d)
        T.append(f + _cross(A[i], f))
        lam.append(math.sqrt(max(1.0 - r * r / (4 * L * L), 0.0)))
    y = (0.0, 1.0, 0.0)
    C = [(0.0, 0.0, 0.0, sb, 0.0, cb), (cb, 0.0, -sb, 0.0, 0.0, 0.0), y + _cross(A[2], y)]
    kappa, theta = [], []
    for S in SUBSETS:
        W = [T[i - 1] for i in S] + C
        rows = []
        for w in W:
            row = [w[3] / L, w[4] / L, w[5] / L, w[0], w[1], w[2]]
            norm = math.sqrt(sum(c * c for c in row))
            rows.append([c / norm for c in row])
        released = []
        for k in range(6):
            t = _null_vector([rows[m] for m in range(6) if m != k])
            released.append(t[:3] + [c * L for c in t[3:]])
        R1, R2, R3 = released[3], released[4], released[5]
        m = C[0][3:]
        k1 = min(abs(_dot(m, R1[:3])) / math.sqrt(_dot(R1[:3], R1[:3])), 1.0)
        k2 = min(_cos_at(C[1][:3], R2, B[0]), _cos_at(C[1][:3], R2, B[1]))
        k3 = min(_cos_at(C[2][:3], R3, A[2]), _cos_at(C[2][:3], R3, A[3]))
        eta = [_cos_at(T[i - 1][:3], released[n], A[i - 1]) for n, i in enumerate(S)]
        kappa.append([k1, k2, k3])
        theta.append(min(min(lam[i - 1] for i in S), min(eta), k1, k2, k3))
    return kappa, theta, min(theta), max(theta)


def run(rng):
    n, z0 = 201, 300.0
    beta, gamma, M = constraint_map(z0, n=n)  # warm-up and reference
    idx = rng.integers(0, n, size=(200, 2))
    err = 0.0
    for i, j in idx:
        ref = indices_scalar(float(beta[i]), float(gamma[j]), z0)
        if ref is None:
            if np.isfinite(M["Theta"]["paper"][i, j]):
                raise SystemExit("bench_constraint: the baseline finds a pose out of reach")
            continue
        kappa, _, paper, best = ref
        err = max(err, float(np.max(np.abs(np.array(kappa) - M["kappa"][i, j]))),
                  abs(paper - M["Theta"]["paper"][i, j]),
                  abs(best - M["Theta"]["best-combination"][i, j]))
    if not err < 1e-9:
        raise SystemExit(f"bench_constraint: baseline disagrees with the package ({err:.2e})")
    sub = [(float(beta[i]), float(gamma[j])) for i, j in rng.integers(0, n, size=(100, 2))]
    best, base = _timing.best_times(
        [lambda: constraint_map(z0, n=n),
         lambda: [indices_scalar(b, g, z0) for b, g in sub]], 5)
    per_item, base_item = best / n**2, base / len(sub)
    return [{
        "name": "constraint_map_201x201", "seconds": best, "per_item_us": per_item * 1e6,
        "ratio_vs_baseline": base_item / per_item, "items": n * n,
        "baseline_per_item_us": base_item * 1e6, "baseline_items": len(sub),
        "baseline_check_max_abs_diff": err,
        "target_ratio": 200, "meets_target": bool(base_item / per_item >= 200),
        "peak_memory_mb": _timing.peak_memory_mb(lambda: constraint_map(z0, n=n)),
        "notes": "urr2rru.constraint.constraint_map at z0 = 300 mm over -50..50 deg: κ of C1..C3, "
                 "η, OCI_S, Θ_S of the four three-actuator subsets and OCI, Θ of both "
                 "readings (closed form in pose-rate coordinates, numpy, blocks of 8192 "
                 "poses; λ and the reach verdict from the transmission kernel); the baseline "
                 "is the same per pose in plain Python (screws, Gaussian elimination of the "
                 "24 released twists) on 100 random grid poses, extrapolated, checked on 200; "
                 "best of 5, package and baseline timed in turn.",
    }]


if __name__ == "__main__":
    import sys
    from pathlib import Path
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    for e in run(np.random.default_rng(0)):
        print(e)
