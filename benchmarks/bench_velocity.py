"""Benchmarks of §4–5: the forward-singularity search of the paper's box, and J per pose.

``run(rng)`` returns entries {"name", "seconds", "per_item_us", "ratio_vs_baseline",
"items", "baseline_per_item_us", "notes"}; ratio = baseline time per item / package
time per item, measured in the same run (> 1: the package is faster). The baseline
is a plain scalar implementation written here (math module only, one pose at a
time, from the geometry); before timing, it is checked against the package.
"""

from __future__ import annotations

import math

import numpy as np

import timing as _timing  # benchmarks/timing.py (run.py puts benchmarks/ on sys.path)
from urr2rru.geometry import PAPER_DESIGN
from urr2rru.singularity import search_box
from urr2rru.velocity import input_jacobian
from urr2rru.velocity import velocity_matrices

L, E1, E2 = PAPER_DESIGN.l, PAPER_DESIGN.e1, PAPER_DESIGN.e2
N_BASELINE = 20000
N_CHECK = 500
REPEATS = 5


def _sym3_min_eigenvalue(a00, a01, a02, a11, a12, a22):
    """Smallest eigenvalue of a symmetric 3x3 matrix (trigonometric cubic solution)."""
    q = (a00 + a11 + a22) / 3.0
    p1 = a01 * a01 + a02 * a02 + a12 * a12
    b00, b11, b22 = a00 - q, a11 - q, a22 - q
    p = math.sqrt((b00 * b00 + b11 * b11 + b22 * b22 + 2.0 * p1) / 6.0)
    if p == 0.0:
        return q
    det = (b00 * (b11 * b22 - a12 * a12) - a01 * (a01 * b22 - a12 * a02)
           + a02 * (a01 * a12 - b11 * a02)) / p ** 3
    r = max(-1.0, min(1.0, det / 2.0))
    return q + 2.0 * p * math.cos(math.acos(r) / 3.0 + 2.0 * math.pi / 3.0)


def sigma_min_scalar(beta, gamma, z0):
    """(sigma_min of the paper's G_n, sigma_min of the actuated G_n) at one pose, or None
    if a branch cannot reach. Elbows out; G_n = G diag(1, 1, l) / l^2."""
    cb, sb, cg, sg = math.cos(beta), math.sin(beta), math.cos(gamma), math.sin(gamma)
    w, tb, sec = z0 / cb, sb / cb, 1.0 / cb
    h12 = E2 - E1 * cg
    dwdb = z0 * sb * sec * sec
    branches = (
        (h12, w - E1 * sg, (0.0, E1 * sg, 0.0), (dwdb, -E1 * cg, sec)),
        (h12, w + E1 * sg, (0.0, E1 * sg, 0.0), (dwdb, E1 * cg, sec)),
        (E2 - E1 * cb + z0 * tb, z0 + E1 * sb, (E1 * sb + z0 * sec * sec, 0.0, tb),
         (E1 * cb, 0.0, 1.0)),
        (E2 - E1 * cb - z0 * tb, z0 - E1 * sb, (E1 * sb - z0 * sec * sec, 0.0, -tb),
         (-E1 * cb, 0.0, 1.0)),
    )
    rows_paper, rows_act = [], []
    for h, v, dh, dv in branches:
        r = math.hypot(h, v)
        if r > 2.0 * L:
            return None
        phi = math.atan2(v, h)
        delta = math.acos(r / (2.0 * L))
        ph, pv = L * math.cos(phi + delta), L * math.sin(phi + delta)  # proximal link, "out"
        rows_paper.append([ph * dh[k] + pv * dv[k] for k in range(3)])
        rows_act.append([h * dh[k] + v * dv[k] for k in range(3)])
    out = []
    for rows in (rows_paper, rows_act):
        m = [[row[0] / L ** 2, row[1] / L ** 2, row[2] / L] for row in rows]
        g = [[sum(m[k][i] * m[k][j] for k in range(4)) for j in range(3)] for i in range(3)]
        lam = _sym3_min_eigenvalue(g[0][0], g[0][1], g[0][2], g[1][1], g[1][2], g[2][2])
        out.append(math.sqrt(max(lam, 0.0)))
    return tuple(out)


def jacobian_scalar(beta, gamma, z0):
    """J = T^-1 G (eq 30) at one pose, elbows out, as a list of 4 rows."""
    cb, sb, cg, sg = math.cos(beta), math.sin(beta), math.cos(gamma), math.sin(gamma)
    w, tb, sec = z0 / cb, sb / cb, 1.0 / cb
    h12 = E2 - E1 * cg
    dwdb = z0 * sb * sec * sec
    branches = (
        (h12, w - E1 * sg, (0.0, E1 * sg, 0.0), (dwdb, -E1 * cg, sec), 1.0),
        (h12, w + E1 * sg, (0.0, E1 * sg, 0.0), (dwdb, E1 * cg, sec), -1.0),
        (E2 - E1 * cb + z0 * tb, z0 + E1 * sb, (E1 * sb + z0 * sec * sec, 0.0, tb),
         (E1 * cb, 0.0, 1.0), 1.0),
        (E2 - E1 * cb - z0 * tb, z0 - E1 * sb, (E1 * sb - z0 * sec * sec, 0.0, -tb),
         (-E1 * cb, 0.0, 1.0), 1.0),
    )
    J = []
    for h, v, dh, dv, sigma in branches:
        r = math.hypot(h, v)
        phi = math.atan2(v, h)
        delta = math.acos(r / (2.0 * L))
        psi_d, psi_p = phi - delta, phi + delta
        # F = h^2 + v^2 - 2 l (h cos psi + v sin psi); dpsi/dx = -F_x / F_psi
        f_psi = 2.0 * L * (h * math.sin(psi_d) - v * math.cos(psi_d))
        J.append([-sigma * 2.0 * L * (math.cos(psi_p) * dh[k] + math.sin(psi_p) * dv[k]) / f_psi
                  for k in range(3)])
    return J


def run(rng):
    """Time the box search and the batch Jacobian against the scalar baseline."""
    # the full grid of the paper's box: check the baseline on grid poses first
    res = search_box()
    nb, ng, nz = res.reachable.shape
    idx = rng.integers(0, [nb, ng, nz], size=(N_BASELINE, 3))
    poses = [(float(res.beta[i]), float(res.gamma[j]), float(res.z0[k])) for i, j, k in idx]
    for (i, j, k), pose in zip(idx[:N_CHECK], poses[:N_CHECK]):
        s = sigma_min_scalar(*pose)
        if s is None:
            assert not res.reachable[i, j, k], "baseline and package disagree on reach"
            continue
        for value, key in zip(s, ("G_paper", "G_actuated")):
            ref = res.sigma[key][i, j, k]
            if not abs(value - ref) <= 1e-7 * max(1.0, abs(ref)):
                raise AssertionError(f"baseline {key} {value} != package {ref} at {pose}")
    t_pkg, t_base = _timing.best_times([search_box,
                                        lambda: [sigma_min_scalar(*p) for p in poses]], REPEATS)
    per_pkg = t_pkg / res.size * 1e6
    per_base = t_base / len(poses) * 1e6
    out = [{
        "name": "singularity_box_search_1deg_2mm",
        "seconds": t_pkg, "per_item_us": per_pkg, "ratio_vs_baseline": per_base / per_pkg,
        "items": int(res.size), "baseline_per_item_us": per_base,
        "target_ratio": 100, "meets_target": bool(per_base / per_pkg >= 100),
        "peak_memory_mb": _timing.peak_memory_mb(search_box),
        "result_mb": (9 * 8 + 1) * res.size / 1e6,
        "notes": (f"urr2rru.singularity.search_box: paper's box -50..50 deg x -50..50 deg "
                  f"x 250..650 mm, 1 deg x 1 deg x 2 mm grid; sigma_min and sigma_max of the "
                  f"paper's and the actuated G and J (8 float64 grids, reach, reachable: the "
                  f"result, result_mb); baseline (sigma_min of the two G only) on "
                  f"{len(poses)} random grid poses, extrapolated per item; best of {REPEATS}, "
                  "package and baseline timed in turn"),
    }]
    # J = T^-1 G on 10^5 random poses
    n = 100000
    b = rng.uniform(-0.5, 0.5, n)
    g = rng.uniform(-0.5, 0.5, n)
    z = rng.uniform(450.0, 600.0, n)
    ok = velocity_matrices(b, g, z, on_unreachable="nan").reach.max(-1) < 1
    b, g, z = b[ok], g[ok], z[ok]
    J = input_jacobian(b, g, z)
    for k in range(N_CHECK):
        ref = jacobian_scalar(b[k], g[k], z[k])
        if not np.allclose(ref, J[k], rtol=1e-9, atol=1e-12):
            raise AssertionError(f"baseline J != package J at pose {k}")
    m = min(N_BASELINE, b.size)
    t_pkg, t_full, t_base = _timing.best_times(
        [lambda: input_jacobian(b, g, z), lambda: velocity_matrices(b, g, z),
         lambda: [jacobian_scalar(b[k], g[k], z[k]) for k in range(m)]], REPEATS)
    per_base = t_base / m * 1e6
    for name, t, call, floats, target, what in (
            ("jacobian_batch_1e5", t_pkg, lambda: input_jacobian(b, g, z), 12, 100,
             "urr2rru.velocity.input_jacobian (J = T^-1 G of eq 30, as the baseline: 12 "
             "float64 per pose, result_mb)"),
            ("velocity_matrices_batch_1e5", t_full, lambda: velocity_matrices(b, g, z), 64,
             None, "urr2rru.velocity.velocity_matrices (T, G, J, G_actuated, J_actuated, "
             "theta, joint, reach: 64 float64 per pose, result_mb; more than the baseline "
             "computes, no target)")):
        per_pkg = t / b.size * 1e6
        out.append({
            "name": name, "seconds": t, "per_item_us": per_pkg,
            "ratio_vs_baseline": per_base / per_pkg, "items": int(b.size),
            "baseline_per_item_us": per_base, "target_ratio": target,
            "meets_target": None if target is None else bool(per_base / per_pkg >= target),
            "peak_memory_mb": _timing.peak_memory_mb(call),
            "result_mb": floats * 8 * b.size / 1e6,
            "notes": f"{what} on {b.size} random reachable poses; baseline J only on {m} "
                     f"poses; best of {REPEATS}, the package calls and the baseline timed "
                     "in turn",
        })
    return out


if __name__ == "__main__":  # pragma: no cover
    import json
    print(json.dumps(run(np.random.default_rng(20180917)), indent=2))
