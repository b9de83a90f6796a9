"""Running a plan's tasks: in this process, in local worker processes, or on dask.

* ``workers=1`` (default): the tasks one after the other, here;
* ``workers=N``: N local processes (:class:`concurrent.futures.ProcessPoolExecutor`); each
  loads the design script once (the plan must come from a script path);
* ``scheduler=ADDRESS``: the same tasks on a dask.distributed cluster (the optional extra
  ``fcsdesign[dask]``; ``ADDRESS`` is a scheduler address such as ``tcp://host:8786``, or
  ``local`` / ``local:N`` for a LocalCluster of N worker processes started here, or a
  ``distributed.Client``). The workers need fcsdesign and read the design script by its
  path (a shared file system on a real cluster).

The tasks are the same in every mode, and a point's evaluation does not depend on the chunk
it is in, so the results are identical. A progress bar (tqdm) counts points on stderr unless
``progress`` is False.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from concurrent.futures import as_completed
from typing import Any

from fcsdesign.errors import DesignError, FcsError
from fcsdesign.processes import worker_pool
from fcsdesign.sweep.plan import Plan
from fcsdesign.sweep.tasks import ChunkResult, Task, run_task


def _bar(total: int, enabled: bool, desc: str) -> Any:
    from tqdm import tqdm

    return tqdm(total=total, disable=not enabled, file=sys.stderr, unit="pt", desc=desc,
                smoothing=0.1, dynamic_ncols=True, leave=False)


def _local(tasks: list[Task], tick: Callable[[ChunkResult], None]) -> list[ChunkResult]:
    out = []
    for t in tasks:
        r = run_task(t)
        tick(r)
        out.append(r)
    return out


def _processes(tasks: list[Task], workers: int, tick: Callable[[ChunkResult], None]
               ) -> list[ChunkResult]:
    out = []
    with worker_pool(workers) as pool:
        futures = [pool.submit(run_task, t) for t in tasks]
        for f in as_completed(futures):
            r = f.result()
            tick(r)
            out.append(r)
    return out


def dask_client(scheduler: Any) -> tuple[Any, Callable[[], None]]:
    """A ``distributed.Client`` for ``scheduler`` (see the module docstring) and the function
    that closes what was opened here."""
    try:
        import distributed  # optional extra: fcsdesign[dask]
    except ImportError:
        raise FcsError("--scheduler needs dask.distributed, which is not installed; expected "
                       "`pip install 'fcsdesign[dask]'`") from None
    if isinstance(scheduler, distributed.Client):
        return scheduler, lambda: None
    text = str(scheduler)
    if text == "local" or text.startswith("local:"):
        n = int(text.split(":")[1]) if ":" in text else 2
        cluster = distributed.LocalCluster(n_workers=n, threads_per_worker=1,
                                           processes=True, dashboard_address=None)
        client = distributed.Client(cluster)

        def close() -> None:
            client.close()
            cluster.close()

        return client, close
    try:
        client = distributed.Client(text, timeout="20s")
    except (OSError, TimeoutError, ValueError) as exc:
        raise FcsError(f"--scheduler {text!r}: cannot connect to the dask scheduler ({exc})"
                       ) from None
    return client, client.close


def _dask(tasks: list[Task], scheduler: Any, tick: Callable[[ChunkResult], None]
          ) -> list[ChunkResult]:
    import distributed  # optional extra (checked by dask_client)

    client, close = dask_client(scheduler)
    try:
        futures = client.map(run_task, tasks, pure=False)
        out = []
        for f in distributed.as_completed(futures):
            r = f.result()
            tick(r)
            out.append(r)
        return out
    finally:
        close()


def run(plan: Plan, workers: int = 1, scheduler: Any = None, progress: bool = False
        ) -> list[ChunkResult]:
    """Every task of ``plan`` (see the module docstring), in task order."""
    if workers < 1:
        raise DesignError(f"--workers {workers!r}; expected a positive number of processes")
    portable = scheduler is not None or workers > 1
    tasks = plan.tasks(portable=portable)
    bar = _bar(sum(t.size for t in tasks), progress, plan.design)

    def tick(r: ChunkResult) -> None:
        bar.update(r.size)

    try:
        if scheduler is not None:
            chunks = _dask(tasks, scheduler, tick)
        elif workers > 1 and len(tasks) > 1:
            chunks = _processes(tasks, workers, tick)
        else:
            chunks = _local(tasks, tick)
    finally:
        bar.close()
    order = {(t.point, t.start): k for k, t in enumerate(tasks)}
    return sorted(chunks, key=lambda c: order[(c.point, c.start)])


__all__ = ["dask_client", "run"]
