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
from machine import cpu  # noqa: E402  (benchmarks/machine.py: the CPU, its vector units)
from urr2rru.compiled import kernel_backend as kernels_backend  # noqa: E402
from urr2rru.paper.position import TABLE1_PRINTED  # noqa: E402
from urr2rru.position import INPUT_TOLERANCE  # noqa: E402
from urr2rru.position import forward_kinematics  # noqa: E402
from urr2rru.position import forward_kinematics_batch  # noqa: E402
from urr2rru.position import input_angles  # noqa: E402
from urr2rru.position import inverse_kinematics  # noqa: E402
from urr2rru.position import kernel_backend  # noqa: E402

# modules in benchmarks/ with run(rng)
CHAPTER_BENCHMARKS = ("bench_velocity", "bench_workspace", "bench_transmission", "bench_statics",
                      "bench_constraint", "bench_stiffness", "bench_design", "bench_optimize",
                      "bench_certify")
SEED = 20180917
N_BATCH = 10**6
N_BASELINE_BATCH = 2 * 10**4
N_SCALAR = 1000
N_CHECK = 1000
N_FK_RANDOM = 50
N_FK_BATCH = 10**4
N_FK_BATCH_BASELINE = 100
N_FK_BATCH_CHECK_BASELINE = 300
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
    **{f"cpu_{k}": v for k, v in cpu().items()},  # model, avx2, avx512f: which clone runs
    "OPENBLAS_CORETYPE": os.environ.get("OPENBLAS_CORETYPE"),
    "ik_kernel": kernel_backend(),
    "kernels": kernels_backend(),
}


def best_time(fn, repeats=REPEATS):
    """Best wall time of `repeats` calls of fn() (benchmarks/timing.py)."""
    return _timing.best_time(fn, repeats)


def best_times(fns, repeats=REPEATS):
    """Best wall times of several functions called in turn (benchmarks/timing.py)."""
    return _timing.best_times(fns, repeats)


def peak_memory_mb(fn):
    """Peak traced memory of one call of fn() [MB] (benchmarks/timing.py)."""
    return _timing.peak_memory_mb(fn)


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

    cases = (
        ("ik_batch_1e6", lambda: input_angles(b, g, z),
         f"input_angles(beta, gamma, z0): the four input angles, as the baseline computes "
         f"(default kernel: {kernel_backend()})"),
        ("ik_batch_numpy_1e6", lambda: input_angles(b, g, z, backend="numpy"),
         "input_angles(beta, gamma, z0, backend='numpy'): the numpy kernel, the fallback "
         "when the compiled one is not built"),
        ("ik_full_batch_1e6", lambda: inverse_kinematics(b, g, z),
         "inverse_kinematics(beta, gamma, z0): the full record, also proximal and joint "
         "angles, elbow and platform points (more than the baseline computes; the compiled "
         "kernel _ikkernel.inverse_full writes it block by block into the record's arrays)"),
    )
    # every case in turn with the baseline (the loaded machine slows them alike)
    base, *times = best_times([loop] + [fn for _, fn, _ in cases])
    targets = {"ik_batch_1e6": 150, "ik_full_batch_1e6": 20}
    out = []
    for (name, fn, what), seconds in zip(cases, times, strict=True):
        ratio = base / len(sub) / (seconds / N_BATCH)
        peak = peak_memory_mb(fn)
        target = targets.get(name)
        out.append(entry(
            name, N_BATCH, seconds, len(sub), base,
            f"{what}, on {N_BATCH} random reachable poses as arrays (one call, best of "
            f"{REPEATS}). Baseline: scalar loop on the first {len(sub)} poses (best of "
            f"{REPEATS}, timed in turn with the package), extrapolated per item."
            + ("" if target is None else f" Target ratio >= {target}."),
            baseline_seconds_extrapolated=base / len(sub) * N_BATCH,
            **({} if target is None else {"target_ratio": target,
                                          "meets_target": bool(ratio >= target)}),
            baseline_check_max_abs_diff_rad=check_err, peak_memory_mb=peak))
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


def _compare(pkg_sols, base_sols):
    """(package solutions not found by the baseline, baseline solutions not in the package)."""
    missed = sum(1 for P, B in zip(pkg_sols, base_sols) for p in P
                 if not any(_matches(p, q) for q in B))
    extra = sum(1 for P, B in zip(pkg_sols, base_sols) for q in B
                if not any(_matches(p, q) for p in P))
    return missed, extra


def _same_solutions(a, b, tol=(1e-9, 1e-9, 1e-7)):
    """Two lists of ForwardSolution with the same poses (to tol) and modes, in order."""
    return len(a) == len(b) and all(
        abs(x.beta - y.beta) <= tol[0] and abs(x.gamma - y.gamma) <= tol[1]
        and abs(x.z0 - y.z0) <= tol[2] and x.modes == y.modes for x, y in zip(a, b))


def bench_fk(rng):
    table = [np.radians(row) for row in TABLE1_PRINTED]
    b, g, z = sample_poses(rng, N_FK_RANDOM)
    theta = inverse_kinematics(b, g, z).theta
    rand = [theta[i].copy() for i in range(N_FK_RANDOM)]
    sets = table + rand
    sets_f = [tuple(float(t) for t in s) for s in sets]

    def run_pkg(group):  # at the baseline's precision: inputs reproduced within 0.01 deg
        return lambda: [forward_kinematics(s, tol=INPUT_TOLERANCE) for s in group]

    def run_base(group):
        return lambda: [baseline.fk_multistart(s) for s in group]

    seconds_table, seconds_rand, base_table, base_rand = best_times(
        [run_pkg(table), run_pkg(rand), run_base(sets_f[:len(table)]),
         run_base(sets_f[len(table):])])
    seconds, base_s = seconds_table + seconds_rand, base_table + base_rand

    # Solutions found (not timed): agreement with the multistart baseline, the compiled
    # kernel against the Python reference, and whether each random input set's generating
    # pose is among the solutions.
    new = [forward_kinematics(t, tol=INPUT_TOLERANCE) for t in sets]
    ref = [forward_kinematics(t, tol=INPUT_TOLERANCE, backend="numpy") for t in sets]
    pkg_sols = [[(s.beta, s.gamma, s.z0) for s in S] for S in new]
    base_sols = [baseline.fk_multistart(t) for t in sets_f]
    missed, extra = _compare(pkg_sols, base_sols)
    differ_ref = sum(1 for x, y in zip(new, ref) if not _same_solutions(x, y))
    gen = list(zip(b.tolist(), g.tolist(), z.tolist()))
    tight = (1e-6, 1e-6, 1e-4)

    def recovered(sols):
        return sum(1 for x, S in zip(gen, sols[len(table):])
                   if any(all(abs(u - w) <= t for u, w, t in zip(x, s, tight)) for s in S))

    n = len(sets)
    python_seconds = best_time(lambda: [forward_kinematics(s, tol=INPUT_TOLERANCE,
                                                           backend="numpy") for s in sets], 1)
    return entry(
        "fk_per_input_set", n, seconds, n, base_s,
        "urr2rru.position.forward_kinematics(theta, tol=0.01 deg) with all four inputs (every "
        f"assembly mode) on the 4 input sets of Table 1 and {len(rand)} sets from the "
        "package's IK of random reachable poses; seconds per input set, best of each group's "
        f"{REPEATS} runs, timed in turn with the baseline's. The baseline is a different "
        "algorithm: scalar multistart Newton "
        f"(3x3, loop equations of branches 1-3, {len(baseline.START_GRID)} fixed starting "
        "points, fourth input checked within 0.01 deg), a local search that can miss "
        "solutions (and, within the tolerance, report near-duplicates), so the ratio compares "
        "approaches, not a vectorization. Target ratio >= 5.",
        table1_per_set_us=seconds_table / len(table) * 1e6,
        random_per_set_us=seconds_rand / len(rand) * 1e6,
        baseline_table1_per_set_us=base_table / len(table) * 1e6,
        baseline_random_per_set_us=base_rand / len(rand) * 1e6,
        python_reference_per_set_us=python_seconds / n * 1e6,
        solutions_package=sum(len(s) for s in pkg_sols),
        solutions_baseline=sum(len(s) for s in base_sols),
        package_solutions_missed_by_baseline=missed,
        baseline_solutions_not_in_package=extra,
        sets_differing_from_python_reference=differ_ref,
        generating_pose_recovered_package=f"{recovered(pkg_sols)}/{len(rand)}",
        generating_pose_recovered_baseline=f"{recovered(base_sols)}/{len(rand)}",
        target_ratio=5, meets_target=bool(base_s / seconds >= 5),
        peak_memory_mb=peak_memory_mb(run_pkg(sets)))


def bench_fk_batch(rng):
    """The batched FK on N_FK_BATCH input sets (random reachable poses, random modes)."""
    b, g, z = sample_poses(rng, N_FK_BATCH)
    modes = rng.integers(0, 2, size=(N_FK_BATCH, 4))
    theta = np.empty((N_FK_BATCH, 4))
    for code in np.unique(modes, axis=0):  # IK per mode combination
        rows = np.all(modes == code, -1)
        m = tuple("in" if c else "out" for c in code)
        theta[rows] = inverse_kinematics(b[rows], g[rows], z[rows], modes=m).theta
    batch = forward_kinematics_batch(theta, tol=INPUT_TOLERANCE)
    sols = batch.all_solutions()
    # the single-set FK on every set, the multistart baseline on a subset
    single = [forward_kinematics(t, tol=INPUT_TOLERANCE) for t in theta]
    differ_single = sum(1 for x, y in zip(sols, single) if not _same_solutions(x, y))
    sub = rng.choice(N_FK_BATCH, N_FK_BATCH_CHECK_BASELINE, replace=False)
    sub_f = [tuple(float(t) for t in theta[i]) for i in sub]
    base_sols = [baseline.fk_multistart(t) for t in sub_f]
    pkg_sub = [[(s.beta, s.gamma, s.z0) for s in sols[i]] for i in sub]
    missed, extra = _compare(pkg_sub, base_sols)
    timed = sub_f[:N_FK_BATCH_BASELINE]
    seconds, base = best_times([lambda: forward_kinematics_batch(theta, tol=INPUT_TOLERANCE),
                                lambda: [baseline.fk_multistart(t) for t in timed]])
    tight = (1e-6, 1e-6, 1e-4)
    recovered = sum(1 for x, S in zip(zip(b, g, z), sols)
                    if any(all(abs(u - w) <= t for u, w, t in
                               zip(x, (s.beta, s.gamma, s.z0), tight)) for s in S))
    ratio = base / len(timed) / (seconds / N_FK_BATCH)
    return entry(
        "fk_batch_per_input_set", N_FK_BATCH, seconds, len(timed), base,
        f"urr2rru.position.forward_kinematics_batch(theta (N, 4), tol=0.01 deg) on {N_FK_BATCH} "
        "input "
        "sets from the IK of random reachable poses in random assembly modes (one call, best "
        f"of {REPEATS}); seconds per input set. Baseline: multistart Newton on "
        f"{len(timed)} of the sets (best of {REPEATS}), per set. Checked (not timed): the "
        "batch equals the single-set forward_kinematics on every set, and agrees with the "
        f"multistart baseline on {len(sub_f)} sets (the baseline keeps only solutions that "
        "branches 1-3 reach by Newton from its 27 starts). Target ratio >= 100.",
        sets_differing_from_single_set=differ_single,
        solutions_package=int(sum(len(s) for s in sols)),
        checked_sets_baseline=len(sub_f),
        package_solutions_missed_by_baseline=missed,
        baseline_solutions_not_in_package=extra,
        generating_pose_recovered_package=f"{recovered}/{N_FK_BATCH}",
        target_ratio=100, meets_target=bool(ratio >= 100),
        peak_memory_mb=peak_memory_mb(lambda: forward_kinematics_batch(theta,
                                                                       tol=INPUT_TOLERANCE)))


def main():
    t_start = time.perf_counter()
    rng = np.random.default_rng(SEED)
    check_err = check_baseline(rng)
    print(f"baseline check: max |theta_baseline - theta_package| = {check_err:.2e} rad "
          f"on {N_CHECK} poses (tolerance {CHECK_TOL:g})")
    sections = {}

    def section(name, fn):
        t0 = time.perf_counter()
        out = fn()
        sections[name] = time.perf_counter() - t0
        return out if isinstance(out, list) else [out]

    results = [*section("ik_batch", lambda: bench_ik_batch(rng, check_err)),
               *section("ik_scalar", lambda: bench_ik_scalar(rng, check_err)),
               *section("fk", lambda: bench_fk(rng)),
               *section("fk_batch", lambda: bench_fk_batch(rng))]
    for name in CHAPTER_BENCHMARKS:  # each chapter's benchmarks: bench_<topic>.run(rng)
        module = importlib.import_module(name)
        results += section(name, lambda m=module: m.run(np.random.default_rng(SEED)))
    out = HERE / "results.json"
    out.write_text(json.dumps(results, indent=2) + "\n")

    print(f"\n{'name':<32} {'items':>8} {'seconds':>9} {'per item us':>12} "
          f"{'baseline us':>12} {'ratio':>8} {'target':>7} {'peak MB':>8}")
    for r in results:
        target = r.get("target_ratio")
        print(f"{r['name']:<32} {r['items']:>8} {r['seconds']:>9.4f} {r['per_item_us']:>12.3f} "
              f"{r['baseline_per_item_us']:>12.3f} {r['ratio_vs_baseline']:>8.2f} "
              f"{'' if target is None else target:>7} "
              f"{r.get('peak_memory_mb', float('nan')):>8.1f}")
    fk = next(r for r in results if r["name"] == "fk_per_input_set")
    print(f"\nfk solutions: package {fk['solutions_package']}, baseline "
          f"{fk['solutions_baseline']} (missed {fk['package_solutions_missed_by_baseline']}, "
          f"extra {fk['baseline_solutions_not_in_package']}); generating pose recovered: "
          f"package {fk['generating_pose_recovered_package']}, baseline "
          f"{fk['generating_pose_recovered_baseline']}; sets where the compiled kernel differs "
          f"from the Python reference: {fk['sets_differing_from_python_reference']}")
    fb = next(r for r in results if r["name"] == "fk_batch_per_input_set")
    print(f"fk batch: {fb['items']} sets, {fb['solutions_package']} solutions, sets differing "
          f"from the single-set FK: {fb['sets_differing_from_single_set']}; against the "
          f"baseline on {fb['checked_sets_baseline']} sets: missed "
          f"{fb['package_solutions_missed_by_baseline']}, extra "
          f"{fb['baseline_solutions_not_in_package']}; generating pose recovered "
          f"{fb['generating_pose_recovered_package']}")
    env = ", ".join(f"{k}={v}" for k, v in ENVIRONMENT.items())
    print(f"environment: {env}")
    print("seconds per section (timing, checks, peak memory): "
          + ", ".join(f"{k} {v:.1f}" for k, v in sections.items()))
    print(f"wrote {out.relative_to(HERE.parent)} in {time.perf_counter() - t_start:.1f} s")


if __name__ == "__main__":
    main()
