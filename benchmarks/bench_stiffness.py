"""Benchmark of the 6×6 stiffness by virtual joints (:mod:`urr2rru.stiffness`) against a
plain scalar implementation.

The baseline computes K at the tool tip for one pose at a time with the math module and
lists only: the chords and elbows of the four branches, the joint axes, each link's
cantilever compliance shifted to the tip, the actuator's spring, a 6×6 inverse by
Gauss–Jordan elimination and the condensation of the three passive joints (a 3×3 solve).
It is checked against ``urr2rru.stiffness.stiffness_matrix`` before timing.
"""

from __future__ import annotations

import math

import numpy as np

import timing as _timing  # benchmarks/timing.py (run.py puts benchmarks/ on sys.path)
from urr2rru.geometry import PAPER_DESIGN
from urr2rru.stiffness import default_parameters
from urr2rru.stiffness import stiffness_matrix

N = 10 ** 4
N_BASELINE = 300
L, E1, E2, H = PAPER_DESIGN.l, PAPER_DESIGN.e1, PAPER_DESIGN.e2, PAPER_DESIGN.H
PARAMS = default_parameters(PAPER_DESIGN)


def _sub(a, b):
    return [x - y for x, y in zip(a, b)]


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(len(b))) for j in range(len(b[0]))]
            for i in range(len(a))]


def _transpose(a):
    return [list(r) for r in zip(*a)]


def _inverse(a):
    """Gauss–Jordan with partial pivoting."""
    n = len(a)
    m = [list(r) + [1.0 if i == j else 0.0 for j in range(n)] for i, r in enumerate(a)]
    for c in range(n):
        p = max(range(c, n), key=lambda i: abs(m[i][c]))
        m[c], m[p] = m[p], m[c]
        piv = m[c][c]
        m[c] = [x / piv for x in m[c]]
        for i in range(n):
            if i != c and m[i][c] != 0.0:
                f = m[i][c]
                m[i] = [x - f * y for x, y in zip(m[i], m[c])]
    return [r[n:] for r in m]


def _link(start, end, c):
    """Cantilever compliance at ``end`` shifted to the point c (6×6 lists)."""
    axis = _sub(end, start)
    length = math.sqrt(sum(x * x for x in axis))
    a = [x / length for x in axis]
    d, E, G = PARAMS.link_diameter, PARAMS.E, PARAMS.G
    area, inertia = math.pi * d * d / 4, math.pi * d ** 4 / 64
    ax, bend = length / (E * area), length ** 3 / (3 * E * inertia)
    tw, rot = length / (G * 2 * inertia), length / (E * inertia)
    cpl = length ** 2 / (2 * E * inertia)
    sk = [[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]]
    C = [[0.0] * 6 for _ in range(6)]
    for i in range(3):
        for j in range(3):
            aa = a[i] * a[j]
            eye = 1.0 if i == j else 0.0
            C[i][j] = ax * aa + bend * (eye - aa)
            C[3 + i][3 + j] = tw * aa + rot * (eye - aa)
            C[3 + i][j] = cpl * sk[i][j]
            C[i][3 + j] = cpl * sk[j][i]
    r = _sub(c, end)
    T = [[1.0 if i == j else 0.0 for j in range(6)] for i in range(6)]
    rs = [[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]]
    for i in range(3):
        for j in range(3):
            T[i][3 + j] = -rs[i][j]
    return _matmul(_matmul(T, C), _transpose(T))


def _column(axis, point, c):
    return _cross(axis, _sub(c, point)) + list(axis)


def stiffness_scalar(beta, gamma, z0):
    """K at the tool tip at one pose (elbows out), plain Python, as a 6×6 list."""
    cb, sb, cg, sg = math.cos(beta), math.sin(beta), math.cos(gamma), math.sin(gamma)
    P = [z0 * sb / cb, 0.0, z0]
    u, v, w = [cb, 0.0, -sb], [sb * sg, cg, cb * sg], [sb * cg, -sg, cb * cg]
    tip = [P[k] + H * w[k] for k in range(3)]
    A = [[P[k] + s * ax[k] * E1 for k in range(3)] for s, ax in ((-1, v), (1, v), (-1, u),
                                                                 (1, u))]
    B = [[0.0, -E2, 0.0], [0.0, E2, 0.0], [-E2, 0.0, 0.0], [E2, 0.0, 0.0]]
    x, y = u, [0.0, 1.0, 0.0]
    inward = [[0.0, 1.0, 0.0], [0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]]
    down = [[sb, 0.0, cb], [sb, 0.0, cb], [0.0, 0.0, 1.0], [0.0, 0.0, 1.0]]
    K = [[0.0] * 6 for _ in range(6)]
    for i in range(4):
        d = _sub(A[i], B[i])
        h = sum(d[k] * inward[i][k] for k in range(3))
        vv = sum(d[k] * down[i][k] for k in range(3))
        k = math.sqrt(max(4 * L * L / (h * h + vv * vv) - 1, 0.0))
        ph, pv = (h - k * vv) / 2, (vv + k * h) / 2
        Ei = [B[i][m] + ph * inward[i][m] + pv * down[i][m] for m in range(3)]
        C = [[p + q for p, q in zip(r1, r2)]
             for r1, r2 in zip(_link(B[i], Ei, tip), _link(Ei, A[i], tip))]
        ja = _column(x if i < 2 else y, Ei, tip)
        C = [[C[r][s] + ja[r] * ja[s] / PARAMS.k_actuator for s in range(6)] for r in range(6)]
        passive = ([(x, B[i]), (y, B[i]), (x, A[i])] if i < 2 else
                   [(y, B[i]), (y, A[i]), (x, A[i])])
        Jq = _transpose([_column(ax, pt, tip) for ax, pt in passive])
        K0 = _inverse(C)
        KJ = _matmul(K0, Jq)
        S = _matmul(_transpose(Jq), KJ)
        corr = _matmul(_matmul(KJ, _inverse(S)), _transpose(KJ))
        for r in range(6):
            for s in range(6):
                K[r][s] += K0[r][s] - corr[r][s]
    return K


def _poses(rng, n):
    return (rng.uniform(-0.3, 0.3, n), rng.uniform(-0.3, 0.3, n), rng.uniform(500.0, 600.0, n))


def run(rng):
    b, g, z = _poses(rng, N)
    K = stiffness_matrix(b, g, z, PAPER_DESIGN, PARAMS, at="tip")   # warm-up and reference
    sub = list(zip(b[:N_BASELINE].tolist(), g[:N_BASELINE].tolist(), z[:N_BASELINE].tolist()))
    ref = np.array([stiffness_scalar(*p) for p in sub[:50]])
    err = float(np.max(np.abs(ref - K[:50]) / np.abs(K[:50]).max(axis=(-2, -1), keepdims=True)))
    if not err < 1e-8:
        raise SystemExit(f"bench_stiffness: baseline disagrees with the package ({err:.2e})")
    best, base = _timing.best_times(
        [lambda: stiffness_matrix(b, g, z, PAPER_DESIGN, PARAMS, at="tip"),
         lambda: [stiffness_scalar(*p) for p in sub]], 3)
    per_item, base_item = best / N, base / len(sub)
    ratio = base_item / per_item
    return [{
        "name": "stiffness_batch_1e4", "seconds": best, "per_item_us": per_item * 1e6,
        "ratio_vs_baseline": ratio, "items": N, "baseline_per_item_us": base_item * 1e6,
        "baseline_items": len(sub), "baseline_check_max_rel_diff": err,
        "target_ratio": 50, "meets_target": bool(ratio >= 50),
        "peak_memory_mb": _timing.peak_memory_mb(
            lambda: stiffness_matrix(b, g, z, PAPER_DESIGN, PARAMS, at="tip")),
        "notes": "urr2rru.stiffness.stiffness_matrix at the tool tip for 10^4 random poses "
                 "(numpy: batched 6x6 compliances, inverses and condensations); the baseline "
                 "computes the same K per pose in plain Python (Gauss-Jordan inverses) on "
                 "300 of them, extrapolated; checked on 50 (baseline_check_max_rel_diff); "
                 "best of 3, package and baseline timed in turn.",
    }]


if __name__ == "__main__":
    for e in run(np.random.default_rng(0)):
        print(e)
