"""``fcsdesign modes FILE [--condition] [--axis] [--json]``: the mode table of a condition."""

from __future__ import annotations

import argparse
import json

from fcsdesign.aircraft import load_aircraft
from fcsdesign.analysis.modes import modes
from fcsdesign.errors import FcsError
from fcsdesign.plant import lateral, longitudinal

AXES = ("longitudinal", "lateral")


def run(args: argparse.Namespace) -> int:
    aircraft = load_aircraft(args.file)
    cond = aircraft.condition(args.condition)
    axes = AXES if args.axis == "both" else (args.axis,)
    build = {"longitudinal": longitudinal, "lateral": lateral}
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
