"""The one timing helper of the benchmarks."""

import gc
import math
import time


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
