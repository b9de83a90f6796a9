"""Time to tune each shipped design, and the share spent evaluating candidates.

Run from the repository root: ``python benchmarks/bench_tune.py [--aircraft FILE]
[--designs pitch_attitude,yaw_damper,...] [--seed S]``.

For every design script, in one process: the tuner (``TEMPLATE.tune``, the same call as
``fcsdesign tune``) at the aircraft's first condition, timed; the time inside the
evaluations (every candidate's requirements at every condition:
:func:`fcsdesign.tuning.tuner.evaluate_points`, the batched candidates, and
:func:`~fcsdesign.tuning.tuner.evaluate_point`, the scalar verification of the result)
measured by wrapping them; and, as the baseline of the same run, the scalar path's cost of one
evaluation at the tuned gains times the number of evaluations. It prints per design: seconds,
evaluations (gain sets), ms per evaluation, the share of the tuning spent in evaluation (the
rest is the classical first guess and the optimiser), the baseline, its ratio to the
evaluation time, and the worst normalised margin reached.
"""

from __future__ import annotations

import argparse
import runpy
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--aircraft", default=str(ROOT / "aircraft_data" / "b747_cruise.yaml"))
    ap.add_argument("--designs", default="")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)

    from fcsdesign.aircraft import load_aircraft
    from fcsdesign.tuning import tuner

    scripts = sorted((ROOT / "controllers").glob("*.py"))
    if args.designs:
        wanted = set(args.designs.split(","))
        scripts = [s for s in scripts if s.stem in wanted]
    ac = load_aircraft(args.aircraft)
    spent = {"t": 0.0, "n": 0}
    original, batched = tuner.evaluate_point, tuner.evaluate_points

    def timed(fn, count):
        def wrapper(problem, gains):
            t = time.perf_counter()
            try:
                return fn(problem, gains)
            finally:
                spent["t"] += time.perf_counter() - t
                spent["n"] += count(gains)
        return wrapper

    tuner.evaluate_point = timed(original, lambda g: 1)
    tuner.evaluate_points = timed(batched, len)
    print(f"tuning at {ac.name}, condition {ac.condition().name} (seed {args.seed})")
    print(f"{'design':18s}{'tune [s]':>10s}{'evals':>7s}{'ms/eval':>9s}{'in eval':>9s}"
          f"{'1 eval x n [s]':>16s}{'ratio':>7s}{'worst margin':>14s}")
    total = 0.0
    for s in scripts:
        t = runpy.run_path(str(s)).get("TEMPLATE")
        if t is None:
            continue
        plant = t.plant(ac, None)
        spent.update(t=0.0, n=0)
        t0 = time.perf_counter()
        tuning = t.tune([plant], seed=args.seed)
        dt = time.perf_counter() - t0
        n, te = spent["n"], spent["t"]
        t1 = time.perf_counter()
        original(t.problem([plant]), tuning.gains)  # the baseline: one evaluation
        one = time.perf_counter() - t1
        total += dt
        print(f"{s.stem:18s}{dt:10.1f}{n:7d}{1000 * te / max(n, 1):9.1f}{te / dt:9.0%}"
              f"{one * n:16.1f}{one * n / te:6.1f}x"
              f"{tuning.record.get('worst_margin', float('nan')):14.3f}")
    print(f"{'all':18s}{total:10.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
