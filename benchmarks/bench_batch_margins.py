"""10 000 Monte Carlo points of the yaw damper (B-747 cruise, default uncertainty): the
batched core against the python-control per-loop path and against the floor, in one run.
Prints the times and both ratios (issue 14: >= 50x faster than python-control, within 10x
of the floor). Not a test.

  (i)   fcsdesign's batched core: closed-loop eigenvalues and the margins at both loop
        breaks (delta_r_cmd, r_meas) -- GM both ways, PM, delay margin, disk alpha, every
        crossover -- for the N stacked plants (fcsdesign.analysis.batch.evaluate);
  (ii)  the python-control path, per point and loop: ss -> feedback -> poles ->
        control.stability_margins, with the loop given as a StateSpace (timed on a subset
        and scaled; building each loop with control.interconnect, as break_loop does, is
        timed too and only makes python-control slower);
  (iii) the floor: numpy.linalg.eigvals of the N stacked closed-loop matrices (and the
        closed-loop assembly from the plants, reported separately).

The machine is shared, so the measurements are interleaved (three rounds of batched, floor
and python-control) and each is the best of its rounds, on two clocks: the process CPU time
(little affected by other users' load; the headline) and the wall clock. The Monte Carlo
sampling and the stacked plant assembly (fcsdesign.plant.perturbed.perturbed_plants) are
reported apart. modes() per point (fcsdesign.analysis.batch.batch_modes) is timed on a
subset and scaled.

    PYTHONPATH=src python benchmarks/bench_batch_margins.py [N]
"""

from __future__ import annotations

import importlib.util
import sys
import time
import warnings
from pathlib import Path

import control as ct
import numpy as np

from fcsdesign import lateral
from fcsdesign.aircraft.uncertainty import default_uncertainty
from fcsdesign.analysis.batch import CompiledDiagram, batch_modes, evaluate
from fcsdesign.analysis.loops import break_loop
from fcsdesign.architectures.yaw_damper import yaw_damper
from fcsdesign.design.script import resolve_aircraft
from fcsdesign.plant.perturbed import perturbed_plants

ROOT = Path(__file__).resolve().parents[1]
SUBSET = 300  # points timed on the python-control path (x 2 loops), scaled to N
MODES_SUBSET = 300
ROUNDS = 3


def design_gains() -> dict[str, float]:
    """k_r and tau_w of controllers/yaw_damper.py (its root-locus selection)."""
    spec = importlib.util.spec_from_file_location("yaw_damper_script",
                                                  ROOT / "controllers" / "yaw_damper.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    gains = mod.design().architecture.gains
    return {"k_r": gains["k_r"], "tau_w": gains["tau_w"], "actuator_tau": mod.ACTUATOR_TAU}


def python_control_path(loops: list[ct.StateSpace]) -> None:
    for L in loops:
        T = ct.feedback(L, 1)
        T.poles()
        ct.stability_margins(L)


def main() -> None:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 10_000
    ac = resolve_aircraft(None)
    cond = ac.condition()
    plant = lateral(ac)
    g = design_gains()
    arch = yaw_damper(plant, g["k_r"], g["tau_w"], actuator_tau=g["actuator_tau"])
    cd = CompiledDiagram.from_architecture(arch)
    model = default_uncertainty()
    t0 = time.perf_counter()
    samples = model.sample(n, seed=1)
    plants = perturbed_plants(plant, cond, samples)
    t_build = time.perf_counter() - t0

    A_cl = cd.closed_loop(plants).A
    idx = np.random.default_rng(0).choice(n, size=min(SUBSET, n), replace=False)
    sub = plants.take(idx)
    loops = [cd.loop(s, sub).system(i) for i in range(len(sub)) for s in cd.breaks]
    scale = n / len(sub)
    jobs = {
        "batch": lambda: evaluate(cd, plants),                       # (i)
        "floor": lambda: np.linalg.eigvals(A_cl),                    # (iii)
        "assembly": lambda: cd.closed_loop(plants),
        "python-control": lambda: python_control_path(loops),        # (ii), subset
    }
    cpu = {k: np.inf for k in jobs}
    wall = {k: np.inf for k in jobs}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for _ in range(ROUNDS):
            for k, job in jobs.items():
                c0, w0 = time.process_time(), time.perf_counter()
                job()
                cpu[k] = min(cpu[k], time.process_time() - c0)
                wall[k] = min(wall[k], time.perf_counter() - w0)

        def with_interconnect():
            for i in range(len(sub)):
                blocks = list(yaw_damper(sub.system(i), g["k_r"], g["tau_w"],
                                         actuator_tau=g["actuator_tau"]).blocks)
                python_control_path([break_loop(blocks, s) for s in cd.breaks])

        c0 = time.process_time()
        with_interconnect()
        t_pc_ic = (time.process_time() - c0) * scale
    for d in (cpu, wall):
        d["python-control"] *= scale
    ev = evaluate(cd, plants)
    closed = cd.closed_loop(plants.take(idx[:MODES_SUBSET]))
    c0 = time.process_time()
    batch_modes(closed)
    t_modes = (time.process_time() - c0) * n / len(closed)
    t_batch, t_pc, t_floor, t_assembly = (cpu[k] for k in ("batch", "python-control", "floor",
                                                           "assembly"))
    per_loop_ms = 1e3 * t_pc / (2 * n)
    print(f"Yaw damper, B-747 cruise (k_r = {g['k_r']:.4g}, tau_w = {g['tau_w']:g} s, "
          f"actuator {g['actuator_tau']:g} s), {n} Monte Carlo points of the default "
          f"uncertainty ({len(model.keys)} parameters), {len(cd.states)}-state closed loop, "
          f"loop breaks {', '.join(cd.breaks)}. CPU time (wall clock):")
    print(f"  sampling + {n} stacked plants:                  {t_build:8.3f} s (wall)")
    print(f"  (i)   batched core, eigenvalues + margins at 2 breaks: {t_batch:8.3f} s "
          f"({wall['batch']:.3f} s)")
    print(f"  (ii)  python-control ss->feedback->poles->stability_margins: {t_pc:8.2f} s "
          f"({wall['python-control']:.2f} s); {per_loop_ms:.2f} ms per loop, {len(sub)} "
          f"points x 2 loops timed and scaled")
    print(f"        ... also building each loop with control.interconnect: {t_pc_ic:8.2f} s")
    print(f"  (iii) floor, numpy eigvals of the stacked closed loops: {t_floor:8.3f} s "
          f"({wall['floor']:.3f} s); closed-loop assembly {t_assembly:.3f} s "
          f"({wall['assembly']:.3f} s)")
    print(f"  ratio python-control / batched: {t_pc / t_batch:6.1f}x "
          f"(wall {wall['python-control'] / wall['batch']:.1f}x)   target >= 50x")
    print(f"  ratio batched / floor:          {t_batch / t_floor:6.1f}x "
          f"(wall {wall['batch'] / wall['floor']:.1f}x)   target <= 10x; with the assembly "
          f"in the floor {t_batch / (t_floor + t_assembly):.1f}x")
    print(f"  modes() per point (batch_modes): {t_modes:8.2f} s for {n} points "
          f"({1e3 * t_modes / n:.2f} ms per point; {len(closed)} timed, scaled)")
    for s in cd.breaks:
        m = ev[s]
        print(f"  {s:12s}: {int(m.stable.sum())}/{n} stable, worst GM {np.nanmin(m.gm_min_db):.2f}"
              f" dB, worst |PM| {np.nanmin(np.abs(m.pm_deg)):.2f} deg, worst disk alpha "
              f"{np.nanmin(m.disk_alpha):.3f}, {int((m.reason != '').sum())} not evaluated")


if __name__ == "__main__":
    main()
