"""Local worker processes: how the report and sweep pools start them, and their BLAS threads.

On Linux a worker is forked from the calling process, so it starts with the modules that
process has imported (numpy, python-control, matplotlib: some 2.7 s of start-up per worker
that a spawned process imports again, at the start of ``fcsdesign report --all``); elsewhere
it is spawned (macOS's system libraries are not fork-safe). Either way a worker computes the
same bytes: it reads its inputs from its task.

A worker runs with one BLAS thread (``threadpoolctl``): its arrays are small matrices, for
which BLAS threads only spin (some 13 % more CPU time, no less wall time,
benchmarks/bench_envelope.py), and the parallelism is the worker processes themselves.
"""

from __future__ import annotations

import multiprocessing
import sys
from multiprocessing.context import BaseContext

from threadpoolctl import threadpool_limits


def worker_context() -> BaseContext:
    """The multiprocessing context of the local worker pools (module docstring)."""
    return multiprocessing.get_context("fork" if sys.platform == "linux" else "spawn")


def one_blas_thread() -> threadpool_limits:
    """Limit this process to one BLAS thread: for its lifetime (as a pool initializer), or
    for the duration of a ``with`` block (the limiter restores the setting on exit)."""
    return threadpool_limits(limits=1, user_api="blas")
