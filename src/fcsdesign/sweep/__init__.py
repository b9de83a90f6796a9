"""Envelope and robustness sweeps: a design evaluated at many flight conditions and uncertain
airframes at once (issue 14; docs/sweep.md).

:func:`sweep` runs a design (a script's ``TEMPLATE``, with its stored gains, a gains file or
schedule, or fixed gains) over every condition of one or more aircraft files or a JSBSim
altitude x speed grid, and over Monte Carlo samples or corners of an uncertainty model. The
points are evaluated by the batched design evaluation (:func:`fcsdesign.design.batch.
evaluate_batch`: the same requirement rows as the scalar path), in chunks that bound the
memory, here, in local processes or on a dask.distributed cluster
(:mod:`fcsdesign.sweep.run`). The result is an :class:`xarray.Dataset`
(:mod:`fcsdesign.sweep.dataset`), summarised by :func:`summarize` (pass fractions, worst
points, :func:`level_map`) and exported by :func:`write_netcdf` / :func:`write_csv`.

    >>> from fcsdesign.sweep import sweep, summarize                     # doctest: +SKIP
    >>> ds = sweep("controllers/yaw_damper.py", monte_carlo=1000, seed=1)  # doctest: +SKIP
    >>> print(summarize(ds))                                             # doctest: +SKIP
"""

from __future__ import annotations

import os
import time
from collections.abc import Mapping, Sequence
from typing import Any

import xarray as xr

from fcsdesign.aircraft.model import Aircraft
from fcsdesign.aircraft.uncertainty import UncertaintyModel
from fcsdesign.design.points import uncertainty_samples
from fcsdesign.processes import one_blas_thread
from fcsdesign.sweep.dataset import assemble, row_id
from fcsdesign.sweep.export import read_netcdf, table, write_csv, write_netcdf
from fcsdesign.sweep.plan import DEFAULT_CHUNK, GridSpec, Plan, plan
from fcsdesign.sweep.run import run
from fcsdesign.sweep.summary import (
    SweepSummary,
    level_map,
    pass_fraction,
    pass_map,
    summarize,
)


def sweep(design: Any, aircraft: Sequence[Aircraft | str | os.PathLike] | None = None,
          conditions: str | Sequence[str] | None = None, grid: GridSpec | str | None = None,
          monte_carlo: int | None = None,
          uncertainty: UncertaintyModel | str | os.PathLike | None = None,
          corners: Sequence[str] | bool | None = None, seed: int | None = None,
          gains: Mapping[str, float] | str | os.PathLike | None = None, workers: int = 1,
          scheduler: Any = None, chunk: int = DEFAULT_CHUNK, progress: bool = False
          ) -> xr.Dataset:
    """Evaluate ``design`` over conditions and uncertainty samples (see the module docstring).

    Parameters
    ----------
    design : str, os.PathLike or DesignTemplate
        The design script (its ``TEMPLATE``), or the template itself (then ``workers=1``).
    aircraft : sequence of paths or Aircraft, optional
        Aircraft files whose conditions are swept (default: the built-in B-747).
    conditions : str or sequence of str, optional
        ``"all"`` (default) or condition names.
    grid : GridSpec or str, optional
        A JSBSim grid (``"737:5000,20000,35000:250,350,400,450"``) instead of files.
    monte_carlo : int, optional
        Number of Monte Carlo samples at every condition.
    uncertainty : UncertaintyModel or path, optional
        The uncertainty model (default: the shipped default, docs/uncertainty.md).
    corners : sequence of str or bool, optional
        Corner parameters (True: the model's own list), 2^k corners at every condition.
    seed : int, optional
        Seed of the Monte Carlo draws (reproducible runs).
    gains : mapping or path, optional
        Fixed gains, or a gains file / schedule; default: the design's own at each condition.
    workers : int
        Local worker processes.
    scheduler : str or distributed.Client, optional
        A dask.distributed scheduler address (``local[:N]`` for a local cluster).
    chunk : int
        Points per task (bounds the memory of one task).
    progress : bool
        A progress bar on stderr.

    Returns
    -------
    xarray.Dataset
        One variable per requirement row and field, margins, modes and poles per point
        (:mod:`fcsdesign.sweep.dataset`).
    """
    t0 = time.perf_counter()
    with one_blas_thread():  # as each task (sweep.tasks)
        samples = uncertainty_samples(uncertainty, monte_carlo, seed, corners)
        if isinstance(grid, str):
            grid = GridSpec.parse(grid)
        p = plan(design, aircraft, conditions, grid, samples, gains, chunk,
                 quiet=not progress)
        chunks = run(p, workers=workers, scheduler=scheduler, progress=progress)
        return assemble(p, chunks, seconds=time.perf_counter() - t0)


__all__ = ["DEFAULT_CHUNK", "GridSpec", "Plan", "SweepSummary", "assemble", "level_map",
           "pass_fraction", "pass_map", "plan", "read_netcdf", "row_id", "run", "summarize",
           "sweep", "table", "write_csv", "write_netcdf"]
