"""The ``fcsdesign`` command line: ``modes``, ``static``, ``hq``, ``report``, ``check``, ``tune``,
``sweep``, ``list`` …

Exit status: 0 success, 1 a requirement failed, 2 an error (bad file, bad arguments). Errors
are one readable line on stderr; no traceback reaches the user. See ``docs/cli.md``.

The parser (every command's arguments) is here; each command runs in its own module
(``fcsdesign.cli.modes``, ``.static``, ``.hq``, ``.designs``, ``.jsbsim``), imported only when that
command runs, so that ``fcsdesign --help`` and the light commands start fast.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Callable, Sequence

from fcsdesign.cli.text import one_line
from fcsdesign.errors import FcsError
from fcsdesign.version import __version__

AXES = ("longitudinal", "lateral")
CLASSES = ("I", "II-L", "II-C", "III", "IV")
CATEGORIES = ("A", "B", "C")
#: MIL-F-8785C §1.4 flight phases: Category A, B, C.
PHASES = ("CO", "GA", "WD", "AR", "RC", "RR", "TF", "AS", "FF", "CL", "CR", "LO", "RT", "D",
          "ED", "DE", "AD", "TO", "CT", "PA", "WO", "L")
#: sub-command -> entry point in fcsdesign.cli.jsbsim (which has its own parser)
JSBSIM_COMMANDS = {"jsbsim-linearize": "jsbsim_linearize_main",
                   "jsbsim-envelope": "jsbsim_envelope_main"}

__all__ = ["main", "one_line"]


def _command(module: str, function: str) -> Callable[[argparse.Namespace], int]:
    """The runner of a command: ``fcsdesign.cli.<module>.<function>(args)``."""
    def run(args: argparse.Namespace) -> int:
        # start-up time: a command imports its dependencies (python-control, matplotlib,
        # WeasyPrint ...) only when it runs
        mod = importlib.import_module(f"fcsdesign.cli.{module}")
        return int(getattr(mod, function)(args))

    return run


def _jsbsim_cli():
    """The JSBSim command module (jsbsim is an optional extra: checked before it is used)."""
    try:
        import jsbsim  # noqa: F401  optional extra: only to say clearly that it is missing
    except ImportError:
        raise FcsError("JSBSim is not installed; expected `pip install -e \".[jsbsim]\"` "
                       "(the jsbsim extra)") from None
    return importlib.import_module("fcsdesign.cli.jsbsim")  # optional extra: jsbsim


def _jsbsim(main_name: str) -> Callable[[argparse.Namespace], int]:
    def run(args: argparse.Namespace) -> int:
        return int(getattr(_jsbsim_cli(), main_name)(list(args.rest)))

    return run


# --------------------------------------------------------------------------- parser


def _add_script_args(p: argparse.ArgumentParser, all_flag: bool = True) -> None:
    p.add_argument("scripts", nargs="*", metavar="SCRIPT", help="design script(s), e.g. "
                   "controllers/yaw_damper.py")
    if all_flag:
        p.add_argument("--all", action="store_true",
                       help="every design script in the controllers folder (sorted)")
    p.add_argument("--controllers", default="controllers", metavar="DIR",
                   help="folder of design scripts for --all (default: controllers; without "
                   "that folder, the design scripts packaged with fcsdesign)")
    p.add_argument("--aircraft", metavar="FILE",
                   help="aircraft data file (default: each script's own, the B-747 cruise)")
    p.add_argument("--condition", help="condition name (default: the first in the file)")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress lines on stderr")
    p.add_argument("--gains", metavar="FILE",
                   help="take the gains from this gains file (written by `fcsdesign tune`)")
    p.add_argument("--retune", action="store_true",
                   help="tune again instead of using the gains stored beside each script")


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="fcsdesign",
                                description=__doc__.splitlines()[0].replace("``", ""))
    p.add_argument("--version", action="version", version=f"fcsdesign {__version__}")
    sub = p.add_subparsers(dest="command", required=True)
    m = sub.add_parser("modes", help="mode table of an aircraft condition")
    m.add_argument("file", help="aircraft data file (YAML)")
    m.add_argument("--condition", help="condition name (default: the first in the file)")
    m.add_argument("--axis", choices=(*AXES, "both"), default="both")
    m.add_argument("--json", action="store_true", help="print one JSON object")
    m.add_argument("--coupled", action="store_true", help="modes of the coupled 9-state "
                   "plant (longitudinal/lateral participation and coupling)")
    m.set_defaults(func=_command("modes", "run"))

    s = sub.add_parser("static", help="static stability, trim and steady manoeuvres of a "
                                      "condition")
    s.add_argument("file", help="aircraft data file (YAML)")
    s.add_argument("--condition", help="condition name (default: the first in the file)")
    s.add_argument("--json", action="store_true", help="print one JSON object")
    s.add_argument("--figures", metavar="DIR", help="write trim-curve, stick-force and "
                   "turn-trim figures (PNG) into DIR")
    s.set_defaults(func=_command("static", "run"))

    h = sub.add_parser("hq", help="MIL-F-8785C flying qualities of an aircraft condition")
    h.add_argument("file", help="aircraft data file (YAML)")
    h.add_argument("--condition", help="condition name (default: the first in the file)")
    h.add_argument("--class", dest="mil_class", choices=CLASSES,
                   help="airplane class (default: from the file)")
    h.add_argument("--category", choices=CATEGORIES,
                   help="flight-phase category (default: the phase's, else from the file)")
    h.add_argument("--phase", choices=PHASES, metavar="PHASE",
                   help="MIL-F-8785C flight phase (%(choices)s; default: the condition's "
                   "flight_phase); sets the category and the phase-dependent rows")
    h.add_argument("--json", action="store_true", help="print one JSON object "
                   "(docs/hq-json.md)")
    h.set_defaults(func=_command("hq", "run"))

    r = sub.add_parser("report", help="HTML and PDF design reports (reports/<design>/)")
    _add_script_args(r)
    r.add_argument("--out", default="reports", metavar="DIR", help="output folder "
                   "(default: reports)")
    r.add_argument("--no-pdf", action="store_true", help="HTML only")
    r.add_argument("--pdf-engine", choices=("auto", "weasyprint", "matplotlib"),
                   default="auto", help="PDF renderer (auto: WeasyPrint when installed, else "
                   "the matplotlib fallback)")
    r.add_argument("-j", "--jobs", type=int, default=None, metavar="N",
                   help="designs evaluated in parallel worker processes (default: one per "
                   "CPU, 1 to 4; the output is the same)")
    r.add_argument("--no-cache", action="store_true", help="draw every figure and print "
                   "every PDF anew, without the report cache (default: figures and PDFs "
                   "kept in $FCSDESIGN_CACHE_DIR or ~/.cache/fcsdesign between runs; the "
                   "output is the same)")
    r.set_defaults(func=_command("designs", "run_report"))

    c = sub.add_parser("check", help="check design scripts against their requirements "
                                     "(exit 1 on a failure)")
    _add_script_args(c)
    c.add_argument("--junit", metavar="FILE", help="also write a JUnit XML file")
    c.add_argument("-j", "--jobs", type=int, default=None, metavar="N",
                   help="designs checked in parallel worker processes (default: one per CPU, "
                   "1 to 4; the verdicts are the same)")
    c.add_argument("--json", action="store_true", help="print one JSON object "
                   "(docs/cli.md)")
    c.set_defaults(func=_command("designs", "run_check"))

    t = sub.add_parser("tune", help="tune a design script's free gains and store them "
                                    "(its gains file)")
    t.add_argument("script", metavar="SCRIPT", help="design script with a TEMPLATE")
    t.add_argument("--aircraft", metavar="FILE", action="append",
                   help="aircraft data file (repeatable; default: the built-in B-747)")
    t.add_argument("--conditions", metavar="all|NAME,...",
                   help="conditions of each file (default: the first; 'all': every one)")
    t.add_argument("--jsbsim-grid", metavar="MODEL:ALTS_FT:SPEEDS_KT[:cas]",
                   help="also tune at every point of a JSBSim trim-and-linearize grid, e.g. "
                        "737:5000,35000:350,450 (needs the jsbsim extra)")
    t.add_argument("--seed", type=int, default=0, help="tuner seed (default 0)")
    t.add_argument("--schedule", choices=("dynamic_pressure", "mach", "altitude", "V"),
                   help="tune each condition alone and store a gain schedule on this variable")
    t.add_argument("-o", "--output", metavar="FILE",
                   help="gains file to write (default: the one beside the script)")
    t.add_argument("--force", action="store_true", help="overwrite a file that is not a "
                   "gains file")
    t.add_argument("--json", action="store_true", help="print one JSON object")
    t.add_argument("-q", "--quiet", action="store_true", help="no progress lines on stderr")
    t.set_defaults(func=_command("tune", "run"))

    w = sub.add_parser("sweep", help="a design over flight conditions and uncertain "
                                     "airframes (exit 1 when a point fails)")
    w.add_argument("script", metavar="SCRIPT", help="design script with a TEMPLATE")
    w.add_argument("--aircraft", metavar="FILE", action="append",
                   help="aircraft data file (repeatable; default: the built-in B-747)")
    w.add_argument("--conditions", metavar="all|NAME,...", default="all",
                   help="conditions of each file (default: all)")
    w.add_argument("--jsbsim-grid", metavar="MODEL:ALTS:SPEEDS",
                   help="a JSBSim trim-and-linearize grid instead of files, e.g. "
                   "737:5000,20000,35000:250,350,400,450 (ft, kt TAS; needs the jsbsim extra)")
    w.add_argument("--monte-carlo", type=int, metavar="N",
                   help="Monte Carlo samples of the uncertainty model at every condition")
    w.add_argument("--uncertainty", metavar="FILE",
                   help="uncertainty model (default: the shipped one, docs/uncertainty.md)")
    w.add_argument("--corners", nargs="?", const="model", metavar="P,...",
                   help="also the 2^k corners of these parameters (alone: the model's list)")
    w.add_argument("--seed", type=int, default=None, help="seed of the Monte Carlo draws")
    w.add_argument("--gains", metavar="FILE",
                   help="gains file or schedule (default: the design's own at each condition)")
    w.add_argument("--workers", type=int, default=1, metavar="N",
                   help="local worker processes (default 1; the results are the same)")
    w.add_argument("--scheduler", metavar="ADDRESS",
                   help="run on a dask.distributed scheduler (tcp://HOST:PORT, or local[:N]); "
                   "needs the dask extra")
    w.add_argument("--out", metavar="DIR", help="write sweep.nc, sweep.csv, the PNG figures "
                   "and sweep.html into this folder")
    w.add_argument("--json", action="store_true", help="print one JSON object")
    w.add_argument("-q", "--quiet", action="store_true", help="no progress bar on stderr")
    w.set_defaults(func=_command("sweep", "run"))

    lst = sub.add_parser("list", help="the catalogue of design scripts")
    _add_script_args(lst, all_flag=False)
    lst.add_argument("--json", action="store_true", help="print a JSON array")
    lst.set_defaults(func=_command("designs", "run_list"))

    e = sub.add_parser("examples", help="copy the built-in aircraft files and design scripts "
                                        "into a folder for editing")
    e.add_argument("dir", metavar="DIR", help="destination folder (created; gets "
                   "aircraft_data/ and controllers/)")
    e.add_argument("--force", action="store_true", help="overwrite files that exist")
    e.set_defaults(func=_command("examples", "run"))

    for name, fn in JSBSIM_COMMANDS.items():
        j = sub.add_parser(name, add_help=False, help=f"JSBSim: {name.split('-')[1]} "
                           "(needs the jsbsim extra; see --help)")
        j.add_argument("rest", nargs=argparse.REMAINDER)
        j.set_defaults(func=_jsbsim(fn))
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``fcsdesign`` console script."""
    parser = _parser()
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0] in JSBSIM_COMMANDS:
        # hand everything after the sub-command to the JSBSim parser (its own --help too)
        args = argparse.Namespace(command=argv[0], rest=argv[1:],
                                  func=_jsbsim(JSBSIM_COMMANDS[argv[0]]))
    else:
        args = parser.parse_args(argv)
    try:
        return int(args.func(args))
    except FcsError as exc:
        print(f"fcsdesign {args.command}: error: {one_line(str(exc))}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    except Exception as exc:  # noqa: BLE001 - no traceback reaches a CLI user
        print(f"fcsdesign {args.command}: internal error: {type(exc).__name__}: {exc} "
              "(please report this with the command you ran)", file=sys.stderr)
        return 2
