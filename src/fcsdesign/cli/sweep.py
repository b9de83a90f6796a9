"""``fcsdesign sweep SCRIPT [--aircraft FILE]... [--conditions all|NAME,...]
[--jsbsim-grid MODEL:ALTS:SPEEDS] [--monte-carlo N] [--uncertainty FILE] [--corners [P,...]]
[--seed S] [--gains FILE] [--workers N] [--scheduler ADDRESS] [--out DIR] [--json] [-q]``:
a design over flight conditions and uncertain airframes (:func:`fcsdesign.sweep.sweep`).

Exit 0 when every point passes every requirement, 1 when a point fails or could not be
evaluated (its reason is printed), 2 on an error. ``--json`` prints one object,
:meth:`fcsdesign.sweep.SweepSummary.to_dict` (numbers by :mod:`fcsdesign.jsonnum`); a progress
bar counts the points on stderr unless ``-q`` or ``--json``. ``--out DIR`` writes the Dataset
(``sweep.nc``), the table (``sweep.csv``), the figures (PNG) and ``sweep.html``
(:func:`fcsdesign.report.sweep.write_sweep_outputs`; never over a file fcsdesign did not
write).
"""

from __future__ import annotations

import argparse
import json
import sys
import time

from fcsdesign.errors import FcsError


def _corners(text: str | None) -> list[str] | bool | None:
    if text is None:
        return None
    if text == "model":
        return True
    names = [c.strip() for c in text.split(",") if c.strip()]
    if not names:
        raise FcsError(f"--corners {text!r}; expected parameter names (Cn_beta,Cl_p) or "
                       "nothing (the uncertainty model's corner list)")
    return names


def run(args: argparse.Namespace) -> int:
    from fcsdesign.sweep import summarize, sweep

    if args.monte_carlo is not None and args.monte_carlo < 1:
        raise FcsError(f"--monte-carlo {args.monte_carlo}; expected a positive number of "
                       "samples")
    if args.workers < 1:
        raise FcsError(f"--workers {args.workers}; expected 1 or more processes")
    if args.uncertainty and not (args.monte_carlo or args.corners):
        raise FcsError("--uncertainty FILE needs --monte-carlo N or --corners (which samples "
                       "of it to evaluate)")
    quiet = args.quiet or args.json
    t0 = time.perf_counter()
    ds = sweep(args.script, aircraft=args.aircraft or None, conditions=args.conditions,
               grid=args.jsbsim_grid, monte_carlo=args.monte_carlo,
               uncertainty=args.uncertainty, corners=_corners(args.corners), seed=args.seed,
               gains=args.gains, workers=args.workers, scheduler=args.scheduler,
               progress=not quiet)
    ds.attrs["seconds"] = time.perf_counter() - t0
    written = []
    if args.out:
        from fcsdesign.report.sweep import write_sweep_outputs

        written = write_sweep_outputs(ds, args.out)
    s = summarize(ds)
    if args.json:
        print(json.dumps(s.to_dict(), indent=2, allow_nan=False))
    else:
        print(s)
        if written:
            print(f"wrote {len(written)} files in {args.out} (sweep.nc, sweep.csv, "
                  "sweep.html, figures)", file=sys.stdout)
    return s.exit_code


__all__ = ["run"]
