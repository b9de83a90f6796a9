"""The JSBSim commands (the optional ``jsbsim`` extra):
``fcsdesign jsbsim-linearize MODEL --altitude-ft H --speed-kt V [...] -o FILE`` and
``fcsdesign jsbsim-envelope MODEL [--altitudes-ft ...] [--speeds-kt ...] [--json]``.

Exit 0 on success, 2 on any error with a one-line message (no traceback).
"""

from __future__ import annotations

import argparse
import json
import shlex
import sys
from pathlib import Path

from fcsdesign.errors import FcsError, message
from fcsdesign.jsbsim.envelope import envelope
from fcsdesign.jsbsim.linearize import linearize
from fcsdesign.jsbsim.model import KNOWN_CLASSES, resolve_model
from fcsdesign.jsbsim.writer import write_aircraft_file
from fcsdesign.plotting.envelope import plot_envelope
from fcsdesign.plotting.style import save_figure


def build_parser(prog: str = "fcsdesign jsbsim-linearize") -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog=prog,
        description="Trim and linearize a JSBSim aircraft model and write it as an fcsdesign "
        "aircraft data file (form: matrices, SI, stability axes).",
    )
    p.add_argument("model", help="shipped JSBSim model name (737, c172p, ...) or path to "
                   "<name>/<name>.xml")
    p.add_argument("--altitude-ft", type=float, required=True, help="altitude above sea level, ft")
    p.add_argument("--speed-kt", type=float, required=True, help="airspeed, kt (TAS by default)")
    p.add_argument("--gamma-deg", type=float, default=0.0, help="flight-path angle, deg")
    p.add_argument("--calibrated", action="store_true", help="--speed-kt is calibrated (CAS)")
    p.add_argument("-o", "--output", required=True, help="aircraft data file to write (.yaml)")
    p.add_argument("--force", action="store_true", help="overwrite an existing output file")
    p.add_argument("--aircraft-dir", default=None,
                   help="folder holding <model>/<model>.xml (a user's aircraft folder)")
    p.add_argument("--mil-class", default=None, choices=["I", "II-L", "II-C", "III", "IV"],
                   help="MIL-F-8785C class (known for the shipped models)")
    p.add_argument("--category", default="B", choices=["A", "B", "C"],
                   help="default flight-phase category (B)")
    p.add_argument("--condition", default="cruise", help="condition name in the file (cruise)")
    p.add_argument("--name", default=None, help="aircraft name written in the file")
    p.add_argument("--sideslip", default="v", choices=["v", "beta"], help="lateral state (v)")
    p.add_argument("--altitude-state", action="store_true",
                   help="keep h as a fifth longitudinal state (density gradient)")
    p.add_argument("--keep-fcs-feedback", action="store_true",
                   help="keep the model's FCS feedback (e.g. the 737 yaw damper) in the plant")
    p.add_argument("--trim-method", default="auto", choices=["auto", "jsbsim", "least_squares"])
    return p


def jsbsim_linearize_main(argv: list[str]) -> int:
    """Run the command on ``argv`` (without the program/sub-command name); return exit code."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse already printed its one-line usage error
        return 0 if exc.code == 0 else 2
    try:
        model_key = resolve_model(args.model, args.aircraft_dir)[0]
        mil_class = args.mil_class or KNOWN_CLASSES.get(model_key)
        if mil_class is None:
            raise FcsError(
                f"--mil-class not given and model {args.model!r} has no default class; "
                "expected one of I, II-L, II-C, III, IV"
            )
        out = Path(args.output)
        if out.exists() and not args.force:
            raise FcsError(f"{out}: file exists; expected a new path (or --force)")
        lin = linearize(
            args.model,
            altitude_ft=args.altitude_ft,
            speed_kt=args.speed_kt,
            gamma_deg=args.gamma_deg,
            calibrated=args.calibrated,
            aircraft_dir=args.aircraft_dir,
            sideslip=args.sideslip,
            fcs_feedback="keep" if args.keep_fcs_feedback else "remove",
            altitude=args.altitude_state,
            trim_method=args.trim_method,
        )
        shown = ["fcsdesign", "jsbsim-linearize", *[a for a in argv if a != "--force"]]
        path = write_aircraft_file(
            lin, out, mil_class=mil_class, category=args.category, condition=args.condition,
            name=args.name, overwrite=args.force, command=shlex.join(shown),
        )
    except Exception as exc:  # noqa: BLE001 - JSBSim or I/O failures too: one line, no traceback
        print(f"fcsdesign jsbsim-linearize: error: {message(exc)}", file=sys.stderr)
        return 2
    print(f"wrote {path}: {lin.trim}")
    return 0


def build_envelope_parser(prog: str = "fcsdesign jsbsim-envelope") -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog=prog,
        description="Trim and linearize a JSBSim model over an altitude x speed grid and "
        "tabulate (or plot) its open-loop modes.",
    )
    p.add_argument("model", help="shipped JSBSim model name or path to <name>/<name>.xml")
    p.add_argument("--altitudes-ft", type=float, nargs="+", default=[5000.0, 20000.0, 35000.0])
    p.add_argument("--speeds-kt", type=float, nargs="+", default=[300.0, 350.0, 400.0, 450.0])
    p.add_argument("--calibrated", action="store_true", help="speeds are calibrated (CAS)")
    p.add_argument("--aircraft-dir", default=None, help="folder holding <model>/<model>.xml")
    p.add_argument("--keep-fcs-feedback", action="store_true")
    p.add_argument("--truncate-altitude", action="store_true",
                   help="4-state longitudinal modes (h dropped; default keeps h)")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    p.add_argument("--figure", default=None, help="write the figure (PNG and SVG) to this path")
    return p


def jsbsim_envelope_main(argv: list[str]) -> int:
    """``fcsdesign jsbsim-envelope MODEL [...]``: exit 0, or 2 with a one-line error."""
    parser = build_envelope_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:
        return 0 if exc.code == 0 else 2
    try:
        env = envelope(
            args.model, args.altitudes_ft, args.speeds_kt, calibrated=args.calibrated,
            aircraft_dir=args.aircraft_dir,
            fcs_feedback="keep" if args.keep_fcs_feedback else "remove",
            altitude=not args.truncate_altitude,
        )
        if args.figure:
            save_figure(plot_envelope(env), args.figure)
    except Exception as exc:  # noqa: BLE001 - JSBSim or I/O failures too: one line, no traceback
        print(f"fcsdesign jsbsim-envelope: error: {message(exc)}", file=sys.stderr)
        return 2
    print(json.dumps(env.to_dict(), indent=1, allow_nan=False) if args.json else str(env))
    return 0
