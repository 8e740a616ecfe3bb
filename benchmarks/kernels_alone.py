"""CPU time of each compiled kernel on one thread (the profiles of benchmarks/README.md).

    python benchmarks/kernels_alone.py

Runs every batch entry of ``make bench`` with one worker thread (URR2RRU_THREADS=1, set
before the package is imported) and prints the best of 5 of the calling thread's CPU time
(``time.thread_time``) per item: what a kernel costs on one core with its outputs in warm
memory (the previous call's freed buffers are reused), without the second core or the
page faults of fresh memory. Together with ``machine.py`` (what one core does per
element) this gives the ratios to the limits quoted in the README. Not part of ``make
bench``; about 30 s.
"""

from __future__ import annotations

import math
import os
import time

os.environ["URR2RRU_THREADS"] = "1"

import numpy as np  # noqa: E402

from run import sample_poses  # noqa: E402  (benchmarks/run.py: make bench's poses)
from urr2rru import workspace as W  # noqa: E402
from urr2rru.design import evaluate  # noqa: E402
from urr2rru.design.sweep import BOOK_ATLAS  # noqa: E402
from urr2rru.geometry import PAPER_DESIGN  # noqa: E402
from urr2rru.grid import pose_axes  # noqa: E402
from urr2rru.position import input_angles  # noqa: E402
from urr2rru.singularity import search_box  # noqa: E402
from urr2rru.transmission import lti_atlas  # noqa: E402
from urr2rru.velocity import input_jacobian  # noqa: E402
from urr2rru.velocity import velocity_matrices  # noqa: E402


def cpu_time(fn, repeats=5):
    """Best CPU time of the calling thread over ``repeats`` calls [s]."""
    best = math.inf
    for _ in range(repeats):
        t0 = time.thread_time()
        fn()
        best = min(best, time.thread_time() - t0)
    return best


def reachable_poses(rng, n):
    """Random reachable poses of the paper's design, as bench_velocity draws them."""
    b, g = rng.uniform(-0.5, 0.5, n), rng.uniform(-0.5, 0.5, n)
    z = rng.uniform(450.0, 600.0, n)
    ok = velocity_matrices(b, g, z, on_unreachable="nan").reach.max(-1) < 1
    return b[ok], g[ok], z[ok]


def main():
    rng = np.random.default_rng(20180917)
    b, g, z = reachable_poses(rng, 100000)
    bi, gi, zi = sample_poses(rng, 10**6)
    axes = pose_axes(W.eq37_box(PAPER_DESIGN), math.radians(1.0), 2.0)
    box = search_box()
    entries = [
        ("ik_batch_1e6", lambda: input_angles(bi, gi, zi), bi.size),
        ("jacobian_batch_1e5", lambda: input_jacobian(b, g, z), b.size),
        ("velocity_matrices_batch_1e5", lambda: velocity_matrices(b, g, z), b.size),
        ("lti_atlas_201x201", lambda: lti_atlas(300.0), 201 * 201),
        ("singularity_box_search_1deg_2mm", search_box, box.size),
        ("workspace_search_default_grid", lambda: W.search(*axes),
         int(np.prod([a.size for a in axes]))),
        ("design_evaluate_paper_book_grid",
         lambda: evaluate(PAPER_DESIGN, BOOK_ATLAS.grid, BOOK_ATLAS.readings), 1),
    ]
    print(f"{'entry':<34} {'items':>9} {'CPU per item, one thread':>26}")
    for name, fn, items in entries:
        fn()  # warm: the buffers of the next calls are then reused
        per = cpu_time(fn) / items
        text = f"{per * 1e9:.1f} ns" if per < 1e-4 else f"{per * 1e3:.2f} ms"
        print(f"{name:<34} {items:>9} {text:>26}")


if __name__ == "__main__":
    main()
