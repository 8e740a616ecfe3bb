"""The timing and memory helpers of the benchmarks."""

import gc
import math
import time
import tracemalloc


def best_time(fn, repeats=3):
    """Best wall time of `repeats` calls of fn() (garbage collector off while timing)."""
    best = math.inf
    for _ in range(repeats):
        gc.collect()
        gc.disable()
        try:
            t0 = time.perf_counter()
            fn()
            best = min(best, time.perf_counter() - t0)
        finally:
            gc.enable()
    return best


def best_times(fns, repeats=3):
    """Best wall time of each of several functions, called in turn `repeats` times
    (fns[0], fns[1], ..., fns[0], ...): on a shared machine whose load drifts, a
    package timing and its baseline then see the same conditions, which a ratio needs."""
    best = [math.inf] * len(fns)
    for _ in range(repeats):
        for k, fn in enumerate(fns):
            best[k] = min(best[k], best_time(fn, 1))
    return best


def peak_memory_mb(fn):
    """Peak of the memory traced by tracemalloc during one call of fn() [MB], above what
    was allocated before the call: Python objects and numpy arrays (numpy reports its
    buffers to tracemalloc), the result included. Not timed (tracing slows Python code)."""
    gc.collect()
    tracemalloc.start()
    try:
        base, _ = tracemalloc.get_traced_memory()
        tracemalloc.reset_peak()
        result = fn()
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    del result
    return (peak - base) / 1e6
