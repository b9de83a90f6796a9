"""``fcsdesign modes FILE [--condition] [--axis] [--coupled] [--json]``: the mode table of a
condition (``--coupled``: of its 9-state coupled plant, with the coupling of each mode)."""

from __future__ import annotations

import argparse
import json

from fcsdesign.aircraft import load_aircraft
from fcsdesign.analysis.modes import modes
from fcsdesign.errors import FcsError
from fcsdesign.plant import lateral_data, longitudinal_data

AXES = ("longitudinal", "lateral")


def run(args: argparse.Namespace) -> int:
    aircraft = load_aircraft(args.file)
    cond = aircraft.condition(args.condition)
    if getattr(args, "coupled", False):
        return _coupled(aircraft, cond, args.json)
    axes = AXES if args.axis == "both" else (args.axis,)
    build = {"longitudinal": longitudinal_data, "lateral": lateral_data}  # no StateSpace
    tables = {ax: modes(build[ax](aircraft, cond.name)) for ax in axes if cond.has(ax)}
    if not tables:
        raise FcsError(f"{args.file}: condition {cond.name!r} has no {args.axis} data")
    if args.json:
        out = {"aircraft": aircraft.name, "condition": cond.name,
               "axes": {ax: t.to_dict() for ax, t in tables.items()}}
        print(json.dumps(out, indent=2))
        return 0
    h = f"h = {cond.altitude:.0f} m" if cond.given("altitude") else "altitude not given"
    print(f"{aircraft.name} — condition {cond.name} ({h}, V = {cond.V:.2f} m/s, {cond.axes} "
          "axes)")
    for ax, table in tables.items():
        print(f"\n{ax} modes (SI, rad/s):")
        print(table)
    return 0


def _coupled(aircraft, cond, as_json: bool) -> int:
    # start-up time: the coupled plant is a python-control system; `modes` without
    # --coupled never imports python-control
    from fcsdesign.analysis.coupled_modes import coupled_modes
    from fcsdesign.plant.coupled import coupled

    table = coupled_modes(coupled(aircraft, cond.name))
    if as_json:
        print(json.dumps({"aircraft": aircraft.name, "condition": cond.name,
                          "coupled": table.to_dict()}, indent=2))
        return 0
    print(f"{aircraft.name} — condition {cond.name}: coupled modes, x = [u v w p q r phi "
          "theta psi] (SI, rad/s)")
    print(table)
    return 0
