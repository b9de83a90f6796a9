"""Local worker processes: how the report, check and sweep pools start them, their BLAS
threads, tasks run so that a worker's death costs only its own task (:func:`map_apart`), and
that task's error (:func:`worker_failed`).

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
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import Future, ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from multiprocessing.context import BaseContext
from typing import Any

from threadpoolctl import threadpool_limits

from fcsdesign.errors import message


def worker_context() -> BaseContext:
    """The multiprocessing context of the local worker pools (module docstring)."""
    return multiprocessing.get_context("fork" if sys.platform == "linux" else "spawn")


def one_blas_thread() -> threadpool_limits:
    """Limit this process to one BLAS thread: for its lifetime (as a pool initializer), or
    for the duration of a ``with`` block (the limiter restores the setting on exit)."""
    return threadpool_limits(limits=1, user_api="blas")


def worker_pool(workers: int) -> ProcessPoolExecutor:
    """A pool of ``workers`` local worker processes, started by :func:`worker_context`, each
    with :func:`one_blas_thread` (the report, check and sweep pools)."""
    return ProcessPoolExecutor(max_workers=workers, mp_context=worker_context(),
                               initializer=one_blas_thread)


def worker_failed(shown: str, exc: BaseException) -> str:
    """The error of a task whose worker process died (or whose result could not come back):
    ``shown`` is what the task was, e.g. a design script's displayed path."""
    return f"{shown}: worker failed: {message(exc)}"


def _outcome(future: Future) -> Any:
    """A finished task's result, or the ``Exception`` it raised (or that stopped it)."""
    try:
        return future.result()
    except Exception as exc:  # noqa: BLE001 - handed to the caller, as the outcome
        return exc


def map_apart(fn: Callable[..., Any], tasks: Sequence[tuple], workers: int
              ) -> Iterator[tuple[int, Any]]:
    """``(i, fn(*tasks[i]))`` for every task, as each finishes, in a pool of ``workers``
    (:func:`worker_pool`); where ``fn`` raised an ``Exception``, or its worker died, the
    exception in place of the result.

    When a worker dies the pool stops and fails every task it had not finished; those run
    again afterwards, one at a time, each alone in a new one-worker pool, so only a task that
    ends its own process (or whose result cannot come back) gets the error
    (``BrokenProcessPool``) and the others their results. The tasks queued and not started
    are cancelled when the caller stops early (an error, Ctrl-C, the generator closed)."""
    broken: list[int] = []
    pool = worker_pool(max(1, min(workers, len(tasks))))
    try:
        futures: dict[Future, int] = {}
        for i, t in enumerate(tasks):
            try:
                futures[pool.submit(fn, *t)] = i
            except BrokenProcessPool:  # a worker died while the tasks were handed out
                broken.extend(range(i, len(tasks)))
                break
        for fut in as_completed(futures):
            got = _outcome(fut)
            if isinstance(got, BrokenProcessPool):
                broken.append(futures[fut])
                continue
            yield futures[fut], got
    except BaseException:
        pool.shutdown(wait=True, cancel_futures=True)
        raise
    pool.shutdown(wait=True)
    for i in sorted(broken):
        with worker_pool(1) as alone:
            got = _outcome(alone.submit(fn, *tasks[i]))
        yield i, got
