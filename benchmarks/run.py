"""Benchmarks of urr2rru against a plain scalar Python baseline (``make bench``).

Writes benchmarks/results.json (a list of entries) and prints a table. Every
ratio is measured in this run: ratio_vs_baseline = baseline time per item /
package time per item (> 1: the package is faster). Timings are informative
only; nothing here asserts on them.
"""

from __future__ import annotations

import importlib
import json
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import baseline  # noqa: E402  (benchmarks/baseline.py)
import timing as _timing  # noqa: E402  (benchmarks/timing.py)
import urr2rru  # noqa: E402
from urr2rru.position import forward_kinematics  # noqa: E402
from urr2rru.position import input_angles  # noqa: E402
from urr2rru.position import inverse_kinematics  # noqa: E402
from urr2rru.position import kernel_backend  # noqa: E402
from urr2rru.printed import TABLE1_PRINTED  # noqa: E402

# modules in benchmarks/ with run(rng)
CHAPTER_BENCHMARKS = ("bench_velocity", "bench_workspace", "bench_transmission", "bench_design")
SEED = 20180917
N_BATCH = 10**6
N_BASELINE_BATCH = 2 * 10**4
N_SCALAR = 1000
N_CHECK = 1000
N_FK_RANDOM = 50
REPEATS = 3
CHECK_TOL = 1e-9  # rad
MATCH_TOL = (1e-3, 1e-3, 0.1)  # same FK solution: beta, gamma [rad], z0 [mm]
L, E1, E2 = baseline.L, baseline.E1, baseline.E2

ENVIRONMENT = {
    "python": platform.python_version(),
    "numpy": np.__version__,
    "urr2rru": urr2rru.__version__,
    "cpu_count": os.cpu_count(),
    "machine": platform.machine(),
    "OPENBLAS_CORETYPE": os.environ.get("OPENBLAS_CORETYPE"),
    "ik_kernel": kernel_backend(),
}


def best_time(fn, repeats=REPEATS):
    """Best wall time of `repeats` calls of fn() (benchmarks/timing.py)."""
    return _timing.best_time(fn, repeats)


def sample_poses(rng, n):
    """n random reachable poses, beta, gamma in [-0.5, 0.5] rad, z0 in [450, 700] mm.

    Rejection sampling; reachability (every chord shorter than 2l) is computed
    here from the geometry, not by the package.
    """
    out, have = [], 0
    while have < n:
        m = int(1.5 * (n - have)) + 16
        b = rng.uniform(-0.5, 0.5, m)
        g = rng.uniform(-0.5, 0.5, m)
        z = rng.uniform(450.0, 700.0, m)
        cb, sb, cg, sg = np.cos(b), np.sin(b), np.cos(g), np.sin(g)
        w, x0 = z / cb, z * np.tan(b)
        h = np.stack([E2 - E1 * cg, E2 - E1 * cg, E2 - E1 * cb + x0, E2 - E1 * cb - x0])
        v = np.stack([w - E1 * sg, w + E1 * sg, z + E1 * sb, z - E1 * sb])
        ok = (np.hypot(h, v) < 2 * L * (1 - 1e-9)).all(0)
        out.append(np.stack([b[ok], g[ok], z[ok]], -1))
        have += int(ok.sum())
    poses = np.concatenate(out)[:n]
    return poses[:, 0].copy(), poses[:, 1].copy(), poses[:, 2].copy()


def wrapped_diff(a, b):
    d = np.asarray(a) - np.asarray(b)
    return np.abs(np.pi - np.mod(np.pi - d, 2 * np.pi))


def check_baseline(rng):
    """Abort unless baseline.ik_scalar agrees with the package's IK to CHECK_TOL."""
    b, g, z = sample_poses(rng, N_CHECK)
    pkg = inverse_kinematics(b, g, z).theta
    ref = np.array([baseline.ik_scalar(*p) for p in zip(b.tolist(), g.tolist(), z.tolist())])
    err = wrapped_diff(pkg, ref)
    worst = float(np.max(err))
    if not worst <= CHECK_TOL:
        i = np.unravel_index(int(np.argmax(err)), err.shape)
        sys.exit(f"benchmarks: baseline.ik_scalar disagrees with urr2rru inverse_kinematics "
                 f"by {worst:.3e} rad > {CHECK_TOL:g} (pose {i[0]}: beta={b[i[0]]!r}, "
                 f"gamma={g[i[0]]!r}, z0={z[i[0]]!r}, input {i[1] + 1}); not benchmarking "
                 "against a wrong baseline")
    return worst


def entry(name, items, seconds, baseline_items, baseline_seconds, notes, **extra):
    per = seconds / items
    base_per = baseline_seconds / baseline_items
    e = {
        "name": name,
        "seconds": seconds,
        "per_item_us": per * 1e6,
        "ratio_vs_baseline": base_per / per,
        "items": items,
        "baseline_items": baseline_items,
        "baseline_seconds": baseline_seconds,
        "baseline_per_item_us": base_per * 1e6,
    }
    e.update(extra)
    e["repeats"] = REPEATS
    e["seed"] = SEED
    e["notes"] = notes
    e["environment"] = ENVIRONMENT
    return e


def bench_ik_batch(rng, check_err):
    """The batch IK (input angles only, what the baseline computes) and the full IK."""
    b, g, z = sample_poses(rng, N_BATCH)
    sub = list(zip(b[:N_BASELINE_BATCH].tolist(), g[:N_BASELINE_BATCH].tolist(),
                   z[:N_BASELINE_BATCH].tolist()))
    ik = baseline.ik_scalar

    def loop():
        for p in sub:
            ik(*p)

    base = best_time(loop)
    out = []
    for name, fn, what in (
        ("ik_batch_1e6", lambda: input_angles(b, g, z),
         f"input_angles(beta, gamma, z0): the four input angles, as the baseline computes "
         f"(default kernel: {kernel_backend()})"),
        ("ik_batch_numpy_1e6", lambda: input_angles(b, g, z, backend="numpy"),
         "input_angles(beta, gamma, z0, backend='numpy'): the numpy kernel, the fallback "
         "when the compiled one is not built"),
        ("ik_full_batch_1e6", lambda: inverse_kinematics(b, g, z),
         "inverse_kinematics(beta, gamma, z0): also proximal and joint angles, elbow and "
         "platform points (more than the baseline computes)"),
    ):
        seconds = best_time(fn)
        ratio = base / len(sub) / (seconds / N_BATCH)
        out.append(entry(
            name, N_BATCH, seconds, len(sub), base,
            f"{what}, on {N_BATCH} random reachable poses as arrays (one call, best of "
            f"{REPEATS}). Baseline: scalar loop on the first {len(sub)} poses (best of "
            f"{REPEATS}), extrapolated per item. Target ratio >= 50.",
            baseline_seconds_extrapolated=base / len(sub) * N_BATCH,
            **({"target_ratio": 50, "meets_target": bool(ratio >= 50)}
               if name == "ik_batch_1e6" else {}),
            baseline_check_max_abs_diff_rad=check_err))
    return out


def bench_ik_scalar(rng, check_err):
    b, g, z = sample_poses(rng, N_SCALAR)
    poses = list(zip(b.tolist(), g.tolist(), z.tolist()))
    ik = baseline.ik_scalar

    def pkg():
        for p in poses:
            inverse_kinematics(*p)

    def base():
        for p in poses:
            ik(*p)

    seconds = best_time(pkg)
    base_s = best_time(base)
    return entry(
        "ik_scalar_package", len(poses), seconds, len(poses), base_s,
        "urr2rru inverse_kinematics called once per pose (Python floats) in a loop: the "
        "per-call overhead of the vectorized API; ratio < 1 means slower than the plain "
        "scalar baseline.",
        baseline_check_max_abs_diff_rad=check_err)


def _matches(a, b):
    return all(abs(x - y) <= t for x, y, t in zip(a, b, MATCH_TOL))


def bench_fk(rng):
    table = [np.radians(row) for row in TABLE1_PRINTED]
    b, g, z = sample_poses(rng, N_FK_RANDOM)
    theta = inverse_kinematics(b, g, z).theta
    rand = [theta[i].copy() for i in range(N_FK_RANDOM)]
    sets = table + rand
    sets_f = [tuple(float(t) for t in s) for s in sets]

    def run_pkg(group):
        return lambda: [forward_kinematics(s) for s in group]

    def run_base(group):
        return lambda: [baseline.fk_multistart(s) for s in group]

    seconds_table = best_time(run_pkg(table))
    seconds_rand = best_time(run_pkg(rand))
    base_table = best_time(run_base(sets_f[:len(table)]))
    base_rand = best_time(run_base(sets_f[len(table):]))
    seconds, base_s = seconds_table + seconds_rand, base_table + base_rand

    # Solutions found (not timed): agreement of the two approaches, and whether
    # each random input set's generating pose is among the solutions.
    pkg_sols = [[(s.beta, s.gamma, s.z0) for s in forward_kinematics(t)] for t in sets]
    base_sols = [baseline.fk_multistart(t) for t in sets_f]
    n_pkg = sum(len(s) for s in pkg_sols)
    n_base = sum(len(s) for s in base_sols)
    missed = sum(1 for P, B in zip(pkg_sols, base_sols) for p in P
                 if not any(_matches(p, q) for q in B))
    extra = sum(1 for P, B in zip(pkg_sols, base_sols) for q in B
                if not any(_matches(p, q) for p in P))
    gen = list(zip(b.tolist(), g.tolist(), z.tolist()))
    tight = (1e-6, 1e-6, 1e-4)

    def recovered(sols):
        return sum(1 for x, S in zip(gen, sols[len(table):])
                   if any(all(abs(u - w) <= t for u, w, t in zip(x, s, tight)) for s in S))

    n = len(sets)
    return entry(
        "fk_per_input_set", n, seconds, n, base_s,
        "forward_kinematics(theta) with all four inputs (every assembly mode) on the 4 input "
        f"sets of Table 1 and {len(rand)} sets from the package's IK of random reachable poses; "
        "seconds per input set, best of each group's "
        f"{REPEATS} runs. The baseline is a different algorithm: scalar multistart Newton "
        f"(3x3, loop equations of branches 1-3, {len(baseline.START_GRID)} fixed starting "
        "points, fourth input checked within 0.01 deg), a local search that can miss "
        "solutions (and, within the tolerance, report near-duplicates), so the ratio compares "
        "approaches, not a vectorization.",
        table1_per_set_us=seconds_table / len(table) * 1e6,
        random_per_set_us=seconds_rand / len(rand) * 1e6,
        baseline_table1_per_set_us=base_table / len(table) * 1e6,
        baseline_random_per_set_us=base_rand / len(rand) * 1e6,
        solutions_package=n_pkg, solutions_baseline=n_base,
        package_solutions_missed_by_baseline=missed,
        baseline_solutions_not_in_package=extra,
        generating_pose_recovered_package=f"{recovered(pkg_sols)}/{len(rand)}",
        generating_pose_recovered_baseline=f"{recovered(base_sols)}/{len(rand)}")


def main():
    t_start = time.perf_counter()
    rng = np.random.default_rng(SEED)
    check_err = check_baseline(rng)
    print(f"baseline check: max |theta_baseline - theta_package| = {check_err:.2e} rad "
          f"on {N_CHECK} poses (tolerance {CHECK_TOL:g})")
    results = [*bench_ik_batch(rng, check_err), bench_ik_scalar(rng, check_err), bench_fk(rng)]
    for name in CHAPTER_BENCHMARKS:  # each chapter's benchmarks: bench_<topic>.run(rng)
        module = importlib.import_module(name)
        results += module.run(np.random.default_rng(SEED))
    out = HERE / "results.json"
    out.write_text(json.dumps(results, indent=2) + "\n")

    print(f"\n{'name':<20} {'items':>8} {'seconds':>9} {'per item us':>12} "
          f"{'baseline us':>12} {'ratio':>8}")
    for r in results:
        print(f"{r['name']:<20} {r['items']:>8} {r['seconds']:>9.4f} {r['per_item_us']:>12.3f} "
              f"{r['baseline_per_item_us']:>12.3f} {r['ratio_vs_baseline']:>8.2f}")
    fk = next(r for r in results if r["name"] == "fk_per_input_set")
    print(f"\nfk solutions: package {fk['solutions_package']}, baseline "
          f"{fk['solutions_baseline']} (missed {fk['package_solutions_missed_by_baseline']}, "
          f"extra {fk['baseline_solutions_not_in_package']}); generating pose recovered: "
          f"package {fk['generating_pose_recovered_package']}, baseline "
          f"{fk['generating_pose_recovered_baseline']}")
    env = ", ".join(f"{k}={v}" for k, v in ENVIRONMENT.items())
    print(f"environment: {env}")
    print(f"wrote {out.relative_to(HERE.parent)} in {time.perf_counter() - t_start:.1f} s")


if __name__ == "__main__":
    main()
