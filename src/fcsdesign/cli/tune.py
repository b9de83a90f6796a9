"""``fcsdesign tune SCRIPT [--aircraft FILE]... [--conditions all|NAME,...]
[--jsbsim-grid MODEL:ALTS_FT:SPEEDS_KT] [--seed S]
[--schedule VARIABLE] [-o gains.yaml] [--force] [--json] [-q]``: tune a design script's free
gains (its ``TEMPLATE``) and write them to a gains file, by default the one beside the script
that ``check`` and ``report`` read.

Without ``--schedule`` one gain set is tuned jointly for every condition given; with it, each
condition is tuned alone and the gains are written as a schedule on the variable
(``dynamic_pressure``, ``mach``, ``altitude`` or ``V``). Exit 1, and nothing written, when the
tuner cannot bring every hard requirement into Level 1 (each shortfall printed as a
``FAILED:`` line).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from fcsdesign.aircraft import load_aircraft
from fcsdesign.design.script import DEFAULT_AIRCRAFT
from fcsdesign.design.scripts import load_script
from fcsdesign.errors import FcsError
from fcsdesign.jsonnum import json_number
from fcsdesign.tuning.stored import (
    GainEntry,
    GainsFile,
    Schedule,
    load_gains,
    save_gains,
    schedule_variable,
)
from fcsdesign.tuning.template import DesignTemplate


def template_of(path: str) -> DesignTemplate:
    """The ``TEMPLATE`` of a design script (a clear error when it has none)."""
    module = load_script(path)
    t = getattr(module, "TEMPLATE", None)
    if not isinstance(t, DesignTemplate):
        raise FcsError(f"{path}: defines no TEMPLATE (a fcsdesign.tuning.template."
                       "DesignTemplate); `fcsdesign tune` needs the script's free gains and "
                       "requirements")
    return t


def plants_of(template: DesignTemplate, files: list[str], conditions: str | None,
              grid: str | None = None) -> list:
    """The plants of every requested condition of every file, and of every trimmed point of
    a JSBSim grid (``MODEL:ALTS_FT:SPEEDS_KT``; a point that does not trim is named in a
    DesignError: a tuning must not silently leave a condition out)."""
    out = []
    if grid:
        from fcsdesign.sweep.plan import GridSpec

        ac, failures = GridSpec.parse(grid).trimmed()  # optional extra (jsbsim)
        if failures:
            raise FcsError(f"--jsbsim-grid {grid}: " + "; ".join(
                f"{f.name}: {f.reason}" for f in failures))
        out += [template.plant(ac, n) for n in ac.conditions]
        if not files:
            return out
    for f in files or [str(DEFAULT_AIRCRAFT)]:
        ac = load_aircraft(f)
        if conditions in (None, ""):
            names = [ac.condition().name]
        elif conditions == "all":
            names = list(ac.conditions)
        else:
            names = [c.strip() for c in conditions.split(",") if c.strip()]
        out += [template.plant(ac, n) for n in names]
    return out


def run(args: argparse.Namespace) -> int:
    t0 = time.monotonic()
    template = template_of(args.script)
    plants = plants_of(template, args.aircraft or [], args.conditions,
                       getattr(args, "jsbsim_grid", None))
    target = Path(args.output) if args.output else (
        Path(template.stored) if template.stored else Path(args.script).with_suffix(
            ".gains.yaml"))
    try:
        base = load_gains(target) if target.exists() else GainsFile(str(target),
                                                                    template.name)
    except FcsError:
        if not args.force:
            raise
        base = GainsFile(str(target), template.name)
    if base.design != template.name:
        raise FcsError(f"{target}: gains of design {base.design!r}; expected "
                       f"{template.name!r} (choose another -o)")
    report = []
    short: list[str] = []
    if args.schedule:
        by_ac: dict[str, list] = {}
        for p in plants:
            by_ac.setdefault(p.aircraft.name, []).append(p)
        for ac, ps in by_ac.items():
            pts = []
            for p in ps:
                _progress(args, f"tuning {template.name} at {ac}, {p.condition.name}")
                tuned = template.tune([p], seed=args.seed)
                short += _shortfall(tuned, f"{ac}, {p.condition.name}")
                pts.append((schedule_variable(p, args.schedule), p.condition.name, tuned))
                report.append(_row(p, tuned))
            pts.sort(key=lambda x: x[0])
            base = base.with_schedule(Schedule(ac, args.schedule, tuple(x[0] for x in pts),
                                               tuple(dict(x[2].gains) for x in pts),
                                               tuple(x[1] for x in pts)))
    else:
        _progress(args, f"tuning {template.name} over {len(plants)} condition(s)")
        tuned = template.tune(plants, seed=args.seed)
        short += _shortfall(tuned, ", ".join(f"{p.aircraft.name}, {p.condition.name}"
                                             for p in plants))
        by_ac = {}
        for p in plants:
            by_ac.setdefault(p.aircraft.name, []).append(p.condition.name)
            report.append(_row(p, tuned))
        for ac, conds in by_ac.items():
            base = base.with_entry(GainEntry(ac, tuple(conds), dict(tuned.gains),
                                             _record(tuned.record, conds)))
    if short:  # gains outside Level 1 are not stored: check would fail them anyway
        for line in short:
            print(line, file=sys.stderr)
        print(f"{target} not written: the tuner did not meet every hard requirement",
              file=sys.stderr)
        return 1
    path = save_gains(base, target, force=args.force)
    seconds = time.monotonic() - t0
    if args.json:
        print(json.dumps({"design": template.name, "gains_file": str(path),
                          "conditions": report, "seconds": json_number(seconds)},
                         indent=2, allow_nan=False))
    else:
        for r in report:
            print(f"{r['aircraft']}, {r['condition']}: " + ", ".join(
                f"{k} = {v:.5g}" for k, v in r["gains"].items()))
        print(f"wrote {path} ({seconds:.1f} s)")
    return 0


def _shortfall(tuned, where: str) -> list[str]:
    """``FAILED: ...`` lines for the hard requirements a tuning left outside Level 1."""
    rec = tuned.record or {}
    if rec.get("worst_margin", 0.0) >= 0.0:
        return []
    out = []
    for cond, margins in rec.get("margins", {}).items():
        bad = sorted((m, name) for name, m in margins.items() if m is not None and m < 0)
        out += [f"FAILED: tune: {where}: {cond}: {name}: normalised margin {m:+.3g} (< 0: "
                "outside Level 1)" for m, name in bad]
    return out or [f"FAILED: tune: {where}: worst normalised margin "
                   f"{rec['worst_margin']:+.3g}"]


def _record(record: dict, conditions: list[str]) -> dict:
    """The tuner's record for one aircraft's entry (its conditions' margins only)."""
    out = dict(record)
    out["margins"] = {c: m for c, m in record.get("margins", {}).items() if c in conditions}
    return out


def _row(plant, tuned) -> dict:
    return {"aircraft": plant.aircraft.name, "condition": plant.condition.name,
            "gains": {k: float(v) for k, v in tuned.gains.items()}, "method": tuned.method}


def _progress(args: argparse.Namespace, text: str) -> None:
    if not (args.quiet or args.json):
        print(f"{text} ...", file=sys.stderr, flush=True)
