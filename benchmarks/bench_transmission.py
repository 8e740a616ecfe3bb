"""Benchmark of the LTI atlas (§7, Fig. 10) against a plain scalar implementation.

The baseline computes Γ (the paper's reading) for one pose at a time with the
math module only: IK of the four branches, the chord forces, the actuated
twists, the three constraint wrenches, and for each of the six lock
combinations the output twist as the null vector of a 5×6 system by Gaussian
elimination. It is checked against ``urr2rru.transmission`` before timing.
"""

from __future__ import annotations

import math

import numpy as np

import timing as _timing  # benchmarks/timing.py (run.py puts benchmarks/ on sys.path)
from baseline import cross as _cross
from baseline import dot as _dot
from baseline import null_vector as _null_vector
from urr2rru.transmission import lti_atlas
from urr2rru.transmission import screw_transmission_indices

L, E1, E2 = 400.0, 250.0, 400.0
PAIRS = ((1, 2), (1, 3), (1, 4), (2, 3), (2, 4), (3, 4))


def gamma_scalar(beta, gamma, z0):
    """Γ at one pose (paper's reading), plain Python; math.nan if unreachable."""
    cb, sb, cg, sg = math.cos(beta), math.sin(beta), math.cos(gamma), math.sin(gamma)
    P = (z0 * sb / cb, 0.0, z0)
    u, v_ = (cb, 0.0, -sb), (sb * sg, cg, cb * sg)
    A = [tuple(P[k] + s * ax[k] * E1 for k in range(3))
         for s, ax in ((-1, v_), (1, v_), (-1, u), (1, u))]
    B = [(0.0, -E2, 0.0), (0.0, E2, 0.0), (-E2, 0.0, 0.0), (E2, 0.0, 0.0)]
    x1, y = (cb, 0.0, -sb), (0.0, 1.0, 0.0)
    axes = (x1, x1, y, y)
    T, I, lam = [], [], []
    for i in range(4):
        d = tuple(A[i][k] - B[i][k] for k in range(3))
        r = math.sqrt(_dot(d, d))
        if r > 2 * L:
            return math.nan
        f = tuple(c / r for c in d)
        T.append(f + _cross(A[i], f))
        # elbow: the outward one, at distance l from B and A, in the branch plane
        n = _cross(axes[i], f)                 # in-plane normal of the chord
        out = -1.0 if _dot(n, (B[i][0], B[i][1], 0.0)) < 0 else 1.0
        h = math.sqrt(max(L * L - r * r / 4, 0.0))
        E = tuple(B[i][k] + d[k] / 2 + out * h * n[k] for k in range(3))
        I.append(axes[i] + _cross(E, axes[i]))
        vA = tuple(I[i][3 + k] + _cross(I[i][:3], A[i])[k] for k in range(3))
        lam.append(abs(_dot(I[i][:3], T[i][3:]) + _dot(I[i][3:], T[i][:3]))
                   / math.sqrt(_dot(vA, vA)))
    couple = (0.0, 0.0, 0.0, sb, 0.0, cb)
    fx = (cb, 0.0, -sb, 0.0, 0.0, 0.0)
    fy = y + _cross(A[2], y)
    worst = min(lam)
    for i, j in PAIRS:
        rows = []
        for w in (T[i - 1], T[j - 1], couple, fx, fy):
            row = [w[3] / L, w[4] / L, w[5] / L, w[0], w[1], w[2]]
            norm = math.sqrt(sum(c * c for c in row))
            rows.append([c / norm for c in row])
        t = _null_vector(rows)
        O = t[:3] + [c * L for c in t[3:]]
        for k in (1, 2, 3, 4):
            if k in (i, j):
                continue
            Tk = T[k - 1]
            power = abs(_dot(O[:3], Tk[3:]) + _dot(O[3:], Tk[:3]))
            vA = tuple(O[3 + c] + _cross(O[:3], A[k - 1])[c] for c in range(3))
            worst = min(worst, power / math.sqrt(_dot(vA, vA)))
    return worst


def run(rng):
    n = 201
    beta, gamma, G = lti_atlas(300.0, n=n)  # warm-up and reference
    idx = rng.integers(0, n, size=(200, 2))
    err = max(abs(gamma_scalar(beta[i], gamma[j], 300.0) - G[i, j]) for i, j in idx)
    if not err < 1e-9:
        raise SystemExit(f"bench_transmission: baseline disagrees with the package ({err:.2e})")
    # the screw computation (the reference of the closed form) on 4000 grid poses
    ij = rng.integers(0, n, size=(4000, 2))
    lam, eta, _ = screw_transmission_indices(beta[ij[:, 0]], gamma[ij[:, 1]], 300.0)
    G_screws = np.minimum(lam.min(-1), eta.min((-1, -2)))
    err_screws = float(np.nanmax(np.abs(G[ij[:, 0], ij[:, 1]] - G_screws)))
    sub = [(float(beta[i]), float(gamma[j])) for i, j in rng.integers(0, n, size=(400, 2))]
    best, best_best, base = _timing.best_times(
        [lambda: lti_atlas(300.0, n=n),
         lambda: lti_atlas(300.0, n=n, reading="best-combination"),
         lambda: [gamma_scalar(b, g, 300.0) for b, g in sub]], 5)
    per_item, base_item = best / n**2, base / len(sub)
    return [{
        "name": "lti_atlas_201x201", "seconds": best, "per_item_us": per_item * 1e6,
        "ratio_vs_baseline": base_item / per_item, "items": n * n,
        "baseline_per_item_us": base_item * 1e6, "baseline_items": len(sub),
        "baseline_check_max_abs_diff": err,
        "screw_computation_max_abs_diff": err_screws,
        "best_combination_seconds": best_best,
        "target_ratio": 200, "meets_target": bool(base_item / per_item >= 200),
        "peak_memory_mb": _timing.peak_memory_mb(lambda: lti_atlas(300.0, n=n)),
        "notes": "urr2rru.transmission.lti_atlas at z0 = 300 mm over -50..50 deg (closed "
                 "forms of λ, η, Γ per pose, compiled, blocks of 4096 poses; the "
                 "best-combination reading costs the same, best_combination_seconds); checked "
                 "against the screw computation (transmission.screw_transmission_indices on "
                 "4000 grid poses, screw_computation_max_abs_diff) and the baseline: the same "
                 "Γ per pose in "
                 "plain Python (screws, Gaussian elimination), on 400 random grid poses, "
                 "extrapolated; best of 5, package and baseline timed in turn.",
    }]


if __name__ == "__main__":
    for e in run(np.random.default_rng(0)):
        print(e)
