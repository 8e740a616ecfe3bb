"""The thread fan-out of the batch kernels (numpy and the compiled kernels release the GIL).

One home for how many worker threads run and how a batch is split among them.
"""

from __future__ import annotations

import os
import sys
from concurrent.futures import ThreadPoolExecutor

__all__ = ["default_threads", "fan_out"]


def default_threads():
    """2 worker threads (this project's machines have 2 cores), or 1 inside a Jupyter
    kernel: there, a worker thread that writes to stdout/stderr (a numpy warning, say)
    can corrupt the kernel's ZMQ sockets (seen as "Socket operation on non-socket" and a
    hung cell during the book build). URR2RRU_THREADS overrides both."""
    if "URR2RRU_THREADS" in os.environ:
        return max(1, int(os.environ["URR2RRU_THREADS"]))
    return 1 if "ipykernel" in sys.modules else min(2, os.cpu_count() or 1)


def fan_out(work, items, threads=None):
    """Run ``work(part)`` on ``threads`` round-robin parts of ``items`` and return the
    list of the results (one per part; a single part when one thread suffices).

    ``threads`` defaults to :func:`default_threads`; with one thread, or fewer than two
    items, ``work`` runs in the calling thread.
    """
    items = list(items)
    threads = default_threads() if threads is None else int(threads)
    if threads <= 1 or len(items) < 2:
        return [work(items)]
    threads = min(threads, len(items))
    with ThreadPoolExecutor(threads) as pool:
        return list(pool.map(work, [items[i::threads] for i in range(threads)]))
