"""How many worker threads the batch kernels use (numpy releases the GIL in its loops)."""

import os
import sys


def default_threads():
    """2 worker threads (this project's machines have 2 cores), or 1 inside a Jupyter
    kernel: there, a worker thread that writes to stdout/stderr (a numpy warning, say)
    can corrupt the kernel's ZMQ sockets (seen as "Socket operation on non-socket" and a
    hung cell during the book build). URR2RRU_THREADS overrides both."""
    if "URR2RRU_THREADS" in os.environ:
        return max(1, int(os.environ["URR2RRU_THREADS"]))
    return 1 if "ipykernel" in sys.modules else min(2, os.cpu_count() or 1)
