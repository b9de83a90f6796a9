"""10 000 Monte Carlo points of controllers/yaw_damper.py on aircraft_data/b747_cruise.yaml
with the default uncertainty (issue 14 acceptance), in one run:

  (a) fcsdesign's batched sweep, end to end: ``fcsdesign.sweep.sweep`` -- the sampling, the
      stacked plants, closed-loop eigenvalues and named modes, the margins at both loop breaks
      (GM up and down, PM, delay margin, disk alpha), every requirement row with its Level and
      verdict, the xarray Dataset -- the work of ``fcsdesign sweep --monte-carlo 10000``
      (timed after a small warm-up sweep that loads the design script and the requirement
      tables, a once-per-process cost, which is printed too);
  (b) the python-control per-loop path at the same loop breaks (delta_r_cmd, r_meas): per
      point and loop ss -> feedback -> poles -> control.stability_margins, the loop given as a
      StateSpace; timed on a random subset (SUBSET points x 2 loops) and scaled to N (said so
      in the output);
  (c) the floor: numpy.linalg.eigvals of the N stacked closed-loop matrices alone.

It prints the times (process CPU time, the headline on this shared machine, and the wall
clock), both ratios with the targets (>= 50x faster than (b), within 10x of (c)) met or not,
the peak memory of the run (resource.getrusage: peak resident set) and the Dataset's bytes per
point, from which the 100 000-point peak is estimated (docs/sweep.md; target <= 1 GB). The
gains are the tuned k_r, tau_w of the yaw damper on the B-747 cruise (as in
tests/unit/sweep). Not a test.

    PYTHONPATH=src python benchmarks/bench_envelope.py [N]
"""

from __future__ import annotations

import resource
import sys
import time
import warnings
from pathlib import Path

import control as ct
import numpy as np

from fcsdesign import lateral
from fcsdesign.aircraft import load_aircraft
from fcsdesign.aircraft.uncertainty import default_uncertainty
from fcsdesign.analysis.batch import CompiledDiagram
from fcsdesign.architectures.yaw_damper import yaw_damper
from fcsdesign.plant.perturbed import perturbed_plants
from fcsdesign.sweep import DEFAULT_CHUNK, summarize, sweep

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "controllers" / "yaw_damper.py"
AIRCRAFT = ROOT / "aircraft_data" / "b747_cruise.yaml"
GAINS = {"k_r": 0.9219084297671045, "tau_w": 2.118427885676545}
ACTUATOR_TAU = 0.1  # controllers/yaw_damper.py ACTUATOR_TAU
SUBSET = 200
WARMUP = 200  # points of the warm-up sweep (loads the script and tables once)
SEED = 1


def rss_mb() -> float:
    """Peak resident set of this process so far [MB] (Linux reports kB)."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def python_control_path(loops: list[ct.StateSpace]) -> None:
    for L in loops:
        T = ct.feedback(L, 1)
        T.poles()
        ct.stability_margins(L)


def timed(job) -> tuple[float, float, object]:
    c0, w0 = time.process_time(), time.perf_counter()
    out = job()
    return time.process_time() - c0, time.perf_counter() - w0, out


def main() -> None:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 10_000
    rss0 = rss_mb()
    warnings.simplefilter("ignore")
    # (a) the sweep, end to end, after a warm-up call (the design script and the data tables
    # are loaded once per process, as in each worker of ``fcsdesign sweep``): timed cold too
    cpu_cold, wall_cold, _ = timed(lambda: sweep(str(SCRIPT), aircraft=[AIRCRAFT],
                                                 monte_carlo=WARMUP, seed=SEED + 1,
                                                 gains=GAINS))
    cpu_a, wall_a, ds = timed(lambda: sweep(str(SCRIPT), aircraft=[AIRCRAFT],
                                            monte_carlo=n, seed=SEED, gains=GAINS))
    rss_a = rss_mb()
    s = summarize(ds)
    # the same closed loops for (b) and (c)
    ac = load_aircraft(AIRCRAFT)
    cond = ac.condition()
    plant = lateral(ac, cond.name)
    cd = CompiledDiagram.from_architecture(yaw_damper(plant, GAINS["k_r"], GAINS["tau_w"],
                                                      actuator_tau=ACTUATOR_TAU))
    plants = perturbed_plants(plant, cond, default_uncertainty().sample(n, seed=SEED))
    A_cl = cd.closed_loop(plants).A
    # (c) the floor
    cpu_c, wall_c = np.inf, np.inf
    for _ in range(3):
        c, w, _ = timed(lambda: np.linalg.eigvals(A_cl))
        cpu_c, wall_c = min(cpu_c, c), min(wall_c, w)
    # (b) python-control, on a subset, scaled
    idx = np.random.default_rng(0).choice(n, size=min(SUBSET, n), replace=False)
    sub = plants.take(idx)
    loops = [cd.loop(b, sub).system(i) for i in range(len(sub)) for b in cd.breaks]
    cpu_b, wall_b, _ = timed(lambda: python_control_path(loops))
    scale = n / len(sub)
    cpu_b, wall_b = cpu_b * scale, wall_b * scale
    rss_end = rss_mb()

    r_pc, r_floor = cpu_b / cpu_a, cpu_a / cpu_c
    per_point = ds.nbytes / n
    est_100k = rss_a + (100_000 - n) * per_point * 2 / 2**20  # Dataset + one summary copy
    print(f"Yaw damper (k_r = {GAINS['k_r']:.4g}, tau_w = {GAINS['tau_w']:.4g} s), B-747 "
          f"cruise, {n} Monte Carlo points of the default uncertainty (seed {SEED}), "
          f"{len(cd.states)}-state closed loop, loop breaks {', '.join(cd.breaks)}, chunks of "
          f"{DEFAULT_CHUNK}. CPU time (wall clock):")
    print(f"  (a) batched sweep, end to end (fcsdesign.sweep.sweep): {cpu_a:8.2f} s "
          f"({wall_a:.2f} s); {1e3 * cpu_a / n:.3f} ms per point; measured after a "
          f"{WARMUP}-point warm-up call that loaded the design script and data tables "
          f"({cpu_cold:.2f} s)")
    print(f"  (b) python-control ss->feedback->poles->stability_margins, 2 loops/point: "
          f"{cpu_b:8.2f} s ({wall_b:.2f} s); timed on {len(sub)} points x 2 loops and scaled "
          f"x{scale:g}; {1e3 * cpu_b / (2 * n):.2f} ms per loop")
    print(f"  (c) floor, numpy eigvals of the {n} stacked closed loops: {cpu_c:8.3f} s "
          f"({wall_c:.3f} s)")
    print(f"  (b)/(a) = {r_pc:7.1f}x (wall {wall_b / wall_a:.1f}x)   target >= 50x: "
          f"{'met' if r_pc >= 50 else 'NOT met'}")
    print(f"  (a)/(c) = {r_floor:7.1f}x (wall {wall_a / wall_c:.1f}x)   target <= 10x: "
          f"{'met' if r_floor <= 10 else 'NOT met'}")
    print(f"  peak memory (resident set): {rss0:.0f} MB at start, {rss_a:.0f} MB after the "
          f"sweep, {rss_end:.0f} MB at the end; Dataset {ds.nbytes / 2**20:.1f} MB "
          f"({per_point:.0f} bytes per point)")
    print(f"  100 000 points, estimated peak: {est_100k:.0f} MB (this run's peak plus the "
          f"Dataset and one copy for the summary per extra point; tasks of {DEFAULT_CHUNK} "
          f"points bound the working memory)   target <= 1024 MB: "
          f"{'met' if est_100k <= 1024 else 'NOT met'}")
    print(f"  sweep: {s.passed}/{s.points} points pass every requirement, {s.failed} fail, "
          f"{s.errors} not evaluated")


if __name__ == "__main__":
    main()
