"""``fcsdesign static FILE [--condition NAME] [--json] [--figures DIR]`` (see docs/cli.md).

The arguments are declared in :mod:`fcsdesign.cli` (the parser); this module runs the command.

Prints the neutral points, static and manoeuvre margins, the trim table over speed and CG, the
steady sideslip, the turn-trim sweep, a crosswind approach and, with a ``static:`` section,
the derivative estimates against the file. ``--figures DIR`` writes trim_curves.png,
stick_force.png (with elevator hinge data) and turn_trim.png.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from fcsdesign import statics
from fcsdesign.aircraft import load_aircraft
from fcsdesign.plotting.static import stick_force_figure, trim_curves_figure, turn_sweep_figure
from fcsdesign.plotting.style import save_figure
from fcsdesign.statics.longitudinal import stick_force_curve
from fcsdesign.units import KT

#: CG shifts (fractions of c̄) of the trim table when the file gives none.
CG_SHIFTS = (-0.05, 0.0, 0.05)
SPEED_FACTORS = (0.8, 0.9, 1.0, 1.1, 1.2, 1.4)
BANKS_DEG = (0, 15, 30, 45, 60)
CROSSWIND_KT = 15.0


def _cgs(aircraft, c) -> tuple[float, ...]:
    st = aircraft.static
    if st is None:
        return CG_SHIFTS
    return st.h_cg_range or tuple(st.h_cg + d for d in CG_SHIFTS)


def analyse(aircraft, condition: str | None = None) -> dict:
    """Every static result of one condition (result objects, by name)."""
    cond = aircraft.condition(condition)
    out: dict = {"aircraft": aircraft.name, "condition": cond.name}
    c = statics.coefficients(aircraft, cond.name)
    out["longitudinal"] = statics.longitudinal_statics(aircraft, cond.name)
    out["trim"] = statics.trim_table(c, cond, [f * cond.V for f in SPEED_FACTORS],
                                     _cgs(aircraft, c))
    if cond.has("lateral"):
        out["sideslip"] = statics.steady_sideslip(aircraft, cond.name)
        out["turn"] = statics.turn_sweep(aircraft, cond.name, phi_deg=BANKS_DEG)
        out["crosswind"] = statics.crosswind_landing(aircraft, cond.name,
                                                     crosswind=CROSSWIND_KT * KT)
    if aircraft.static is not None:
        out["estimates"] = statics.estimates(aircraft, cond.name)
    return out


def write_figures(aircraft, condition: str | None, results: dict, folder: str) -> list[Path]:
    """The static figures as PNG files in ``folder`` (paths returned)."""
    out = Path(folder)
    cond = aircraft.condition(condition)
    name = f"{aircraft.name}, {cond.name}"
    written = list(save_figure(trim_curves_figure(results["trim"], f"Elevator to trim — {name}"),
                               out / "trim_curves", formats=("png",)))
    st = aircraft.static
    if st is not None and st.elevator is not None:
        c = statics.coefficients(aircraft, cond.name)
        V = np.linspace(0.7, 1.5, 41) * cond.V
        forces = {f"CG h = {h:.3f} c̄": stick_force_curve(c.at(h), cond, aircraft, V)
                  for h in _cgs(aircraft, c)}
        written += save_figure(stick_force_figure(V, forces, cond.V, f"Stick force — {name}"),
                               out / "stick_force", formats=("png",))
    if "turn" in results:
        written += save_figure(turn_sweep_figure(results["turn"], f"Turn trim — {name}"),
                               out / "turn_trim", formats=("png",))
    return written


def run(args: argparse.Namespace) -> int:
    """Run ``fcsdesign static``."""
    aircraft = load_aircraft(args.file)
    results = analyse(aircraft, args.condition)
    figures = write_figures(aircraft, args.condition, results, args.figures) \
        if args.figures else []
    if args.json:
        doc = {k: (v.to_dict() if hasattr(v, "to_dict") else v) for k, v in results.items()}
        doc["figures"] = [str(p) for p in figures]
        print(json.dumps(doc, indent=2, allow_nan=False))
        return 0
    cond = aircraft.condition(args.condition)
    print(f"{aircraft.name} — condition {cond.name} (V = {cond.V:.2f} m/s, h = "
          f"{cond.altitude:.0f} m)\n")
    print("Longitudinal static stability\n" + str(results["longitudinal"]))
    print("\nTrim (level flight, 2x2 trim matrix)\n" + str(results["trim"]))
    for key, head in (("sideslip", "Steady sideslip"), ("turn", "Steady coordinated turns"),
                      ("crosswind", f"Crosswind approach ({CROSSWIND_KT:g} kt, wing low)"),
                      ("estimates", "Derivative estimates from geometry")):
        if key in results:
            print(f"\n{head}\n{results[key]}")
    for p in figures:
        print(f"figure: {p}")
    return 0
