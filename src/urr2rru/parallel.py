"""The thread fan-out of the batch kernels (numpy and the compiled kernels release the GIL).

One home for how many worker threads run and how a batch is split among them.
"""

from __future__ import annotations

import os
import sys
import threading
from concurrent.futures import ThreadPoolExecutor
from contextlib import contextmanager

from .checks import check_count
from .checks import environment_threads

__all__ = ["default_threads", "environment_threads", "fan_out", "serial"]

_LOCAL = threading.local()


def default_threads():
    """2 worker threads (this project's machines have 2 cores), or 1 inside a Jupyter
    kernel: there, a worker thread that writes to stdout/stderr (a numpy warning, say)
    can corrupt the kernel's ZMQ sockets (seen as "Socket operation on non-socket" and a
    hung cell during the book build). URR2RRU_THREADS overrides both, and within
    :func:`serial` it is 1."""
    if getattr(_LOCAL, "serial", False):
        return 1
    threads = environment_threads()
    if threads is not None:
        return threads
    return 1 if "ipykernel" in sys.modules else min(2, os.cpu_count() or 1)


def fan_out(work, items, threads=None, dynamic=False):
    """Run ``work(part)`` on ``threads`` threads and return the list of the results.

    By default the items are split into ``threads`` round-robin parts, one result per
    part (a single part when one thread suffices). With ``dynamic`` each item is a part
    of its own, handed out to the threads one at a time (one result per item): a thread
    that the shared machine delays then takes fewer items instead of holding the call
    back. ``threads`` defaults to :func:`default_threads`; with one thread, or fewer than
    two items, ``work`` runs in the calling thread.
    """
    items = list(items)
    threads = default_threads() if threads is None else check_count(threads, "threads")
    if threads <= 1 or len(items) < 2:
        return [work([item]) for item in items] if dynamic else [work(items)]
    threads = min(threads, len(items))
    with ThreadPoolExecutor(threads) as pool:
        if dynamic:
            return list(pool.map(lambda item: work([item]), items))
        return list(pool.map(work, [items[i::threads] for i in range(threads)]))


@contextmanager
def serial():
    """Within this block :func:`default_threads` is 1 in the calling thread: the worker
    threads of a fan-out over whole tasks (the designs of a sweep) already fill the cores,
    and the kernels each task calls then run in its thread instead of starting their own."""
    before = getattr(_LOCAL, "serial", False)
    _LOCAL.serial = True
    try:
        yield
    finally:
        _LOCAL.serial = before
