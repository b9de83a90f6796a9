"""fcsdesign.processes.map_apart: every task's outcome once, a worker's death costing only the
task that caused it (the report and check pools stand on it)."""

from __future__ import annotations

import os
import time
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path

from fcsdesign.processes import map_apart, worker_failed


def _task(marks: str, i: int, what: str) -> int:
    """Mark a run of task ``i`` in the folder ``marks``; then return ``i``, raise, or end the
    process (after task 0 has run, so that the pool has work in hand when it breaks)."""
    Path(marks, f"{i}.{time.monotonic_ns()}").touch()
    if what == "raise":
        raise KeyError(f"task {i}")
    if what == "die":
        while not any(p.name.startswith("0.") for p in Path(marks).iterdir()):
            time.sleep(0.01)
        time.sleep(0.2)
        os._exit(3)
    return i


def test_a_dying_worker_costs_only_its_own_task(tmp_path):
    kinds = ["ok", "die", "ok", "raise", "ok", "ok"]
    got = dict(map_apart(_task, [(str(tmp_path), i, k) for i, k in enumerate(kinds)], 2))
    assert sorted(got) == list(range(len(kinds)))  # every task once
    assert isinstance(got[1], BrokenProcessPool)  # the one that ended its process, run alone too
    assert isinstance(got[3], KeyError) and str(got[3]) == "'task 3'"  # raised: handed back
    assert [got[i] for i in (0, 2, 4, 5)] == [0, 2, 4, 5]
    runs = [p.name.split(".")[0] for p in tmp_path.iterdir()]
    assert runs.count("1") == 2  # in the pool, then alone in its own
    assert worker_failed("x.py", got[1]).startswith("x.py: worker failed: BrokenProcessPool: ")


def test_no_tasks_and_one_worker(tmp_path):
    assert list(map_apart(_task, [], 2)) == []
    assert sorted(map_apart(_task, [(str(tmp_path), i, "ok") for i in range(3)], 1)) == [
        (0, 0), (1, 1), (2, 2)]
