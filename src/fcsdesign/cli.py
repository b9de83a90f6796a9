"""The ``fcsdesign`` command line: ``modes``, ``hq``, ``report``, ``check``, ``list`` …

Exit status: 0 success, 1 a requirement failed, 2 an error (bad file, bad arguments). Errors
are one readable line on stderr; no traceback reaches the user. See ``docs/cli.md``.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Callable, Sequence

from fcsdesign.errors import FcsError
from fcsdesign.version import __version__

AXES = ("longitudinal", "lateral")
CLASSES = ("I", "II-L", "II-C", "III", "IV")
CATEGORIES = ("A", "B", "C")
#: sub-command -> entry point in fcsdesign.jsbsim.cli
JSBSIM_COMMANDS = {"jsbsim-linearize": "jsbsim_linearize_main",
                   "jsbsim-envelope": "jsbsim_envelope_main"}


def _modes(args: argparse.Namespace) -> int:
    from fcsdesign import lateral, load_aircraft, longitudinal, modes

    aircraft = load_aircraft(args.file)
    cond = aircraft.condition(args.condition)
    if getattr(args, "coupled", False):
        return _coupled_modes(aircraft, cond, args.json)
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
    print(f"{aircraft.name} — condition {cond.name} (h = {cond.altitude:.0f} m, "
          f"V = {cond.V:.2f} m/s, {cond.axes} axes)")
    for ax, table in tables.items():
        print(f"\n{ax} modes (SI, rad/s):")
        print(table)
    return 0


def _coupled_modes(aircraft, cond, as_json: bool) -> int:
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


# --------------------------------------------------------------------------- hq


def _hq(args: argparse.Namespace) -> int:
    try:
        from fcsdesign.requirements import evaluate_condition
    except ImportError as exc:
        raise FcsError(f"the flying-qualities engine is not available ({exc})") from None
    ev = evaluate_condition(args.file, args.condition, mil_class=args.mil_class,
                            category=args.category)
    if args.json:
        print(json.dumps(ev.to_dict(), indent=2, allow_nan=False))
    else:
        print(ev)
    return 0


# --------------------------------------------------------------------------- design scripts


def _scripts(args: argparse.Namespace) -> list[str]:
    from fcsdesign.design.scripts import catalogue

    if getattr(args, "all", False):
        if args.scripts:
            raise FcsError("--all and script paths given; expected one or the other")
        found = [str(p) for p in catalogue(args.controllers)]
        if not found:
            raise FcsError(f"{args.controllers}: no design scripts (*.py); expected the "
                           "controllers/ folder of the repository (--controllers DIR)")
        return found
    if not args.scripts:
        raise FcsError("no design script given; expected SCRIPT... (e.g. "
                       "controllers/pitch_attitude.py) or --all")
    return list(args.scripts)


def _aircraft(args: argparse.Namespace):
    if not getattr(args, "aircraft", None):
        return None
    from fcsdesign import load_aircraft

    return load_aircraft(args.aircraft)


def _progress(verb: str, n: int, quiet: bool) -> Callable[[int, int, str], None] | None:
    from fcsdesign.design.scripts import stderr_progress

    return stderr_progress(verb) if n > 1 and not quiet else None


def default_jobs() -> int:
    """Worker processes for ``report`` by default: half the CPUs, 1 to 4 (a 2-CPU CI box
    runs one design at a time; the figures already keep a CPU busy)."""
    return max(1, min(4, (os.cpu_count() or 1) // 2))


def _report(args: argparse.Namespace) -> int:
    from fcsdesign.report import report_scripts
    from fcsdesign.design.scripts import stderr_progress

    scripts = _scripts(args)
    jobs = args.jobs if args.jobs is not None else default_jobs()
    if jobs < 1:
        raise FcsError(f"--jobs {jobs}; expected a positive number of worker processes")
    parallel = jobs > 1 and len(scripts) > 1
    progress = None
    if len(scripts) > 1 and not args.quiet:
        progress = stderr_progress("finished", False) if parallel else stderr_progress(
            "reporting")
    if parallel:
        print(f"reporting {len(scripts)} designs with {min(jobs, len(scripts))} worker "
              "processes ...", file=sys.stderr, flush=True)
    done, index = report_scripts(scripts, args.out, _aircraft(args), args.condition,
                                 pdf=not args.no_pdf, engine=args.pdf_engine,
                                 progress=progress, jobs=jobs)
    errors = 0
    for r in done:
        if r.error:
            errors += 1
            print(f"ERROR: {one_line(r.error)}", file=sys.stderr)
            continue
        files = ", ".join(str(p) for p in (r.html, r.pdf) if p is not None)
        engine = f" (PDF by {r.pdf_engine})" if r.pdf_engine == "matplotlib" else ""
        print(f"{r.entry.verdict} {r.name}: {r.entry.summary.split(': ', 1)[-1]} -> "
              f"{files}{engine}")
    print(f"index: {index}")
    if errors:
        return 2
    return 0


def _junit(outcomes, path: str) -> None:
    import xml.etree.ElementTree as ET

    from fcsdesign.report.writer import atomic_write

    suite = ET.Element("testsuite", name="fcsdesign check")
    n = fails = errs = 0
    for o in outcomes:
        if not o.ok:
            n += 1
            errs += 1
            case = ET.SubElement(suite, "testcase", classname=o.name, name="design script")
            ET.SubElement(case, "error", message=o.error).text = o.error
            continue
        for c in o.result.checks:
            n += 1
            where = f"{c.loop}: " if c.loop else ""
            case = ET.SubElement(suite, "testcase", classname=o.name,
                                 name=f"{where}{c.requirement}")
            if not c.passed:
                fails += 1
                ET.SubElement(case, "failure", message=c.message,
                              type=c.requirement).text = f"{o.name}: {c.message}"
            else:
                ET.SubElement(case, "system-out").text = c.message
    suite.set("tests", str(n))
    suite.set("failures", str(fails))
    suite.set("errors", str(errs))
    root = ET.Element("testsuites", name="fcsdesign", tests=str(n), failures=str(fails),
                      errors=str(errs))
    root.append(suite)
    ET.indent(root)
    from pathlib import Path

    atomic_write(Path(path), ET.tostring(root, encoding="utf-8", xml_declaration=True) + b"\n")


def check_entry(o) -> dict:
    """The ``check --json`` entry of one script outcome (errors as a failure row)."""
    if not o.ok:
        return {"design": o.name, "passed": False,
                "failures": [{"requirement": "design script error", "loop": None,
                              "value": None, "limit": None, "message": o.error}],
                "margins": []}
    return o.result.to_dict()


def _check(args: argparse.Namespace) -> int:
    from fcsdesign.design.scripts import run_scripts

    scripts = _scripts(args)
    progress = _progress("checking", len(scripts), args.quiet or args.json)
    outcomes = list(run_scripts(scripts, _aircraft(args), args.condition, progress=progress))
    errors = [o for o in outcomes if not o.ok]
    failed = [o for o in outcomes if o.ok and not o.result.passed]
    if args.json:
        doc = {"passed": not errors and not failed, "designs": [check_entry(o) for o in outcomes]}
        print(json.dumps(doc, indent=2, allow_nan=False))
    else:
        for o in outcomes:
            if o.ok:
                r = o.result
                n = len(r.checks)
                print(f"{'PASS' if r.passed else 'FAIL'} {o.name}: "
                      f"{n - len(r.failures)}/{n} requirements met ({o.script})")
    for o in failed:
        for c in o.result.failures:
            loop = c.loop if c.loop else "-"
            print(f"FAILED: {o.name}: loop {loop}: {c.requirement}: {one_line(c.message)}",
                  file=sys.stderr)
    for o in errors:
        print(f"ERROR: {one_line(o.error)}", file=sys.stderr)
    if args.junit:  # after the results are printed: a bad path cannot hide them
        _junit(outcomes, args.junit)
    if errors:
        return 2
    return 1 if failed else 0


def _list(args: argparse.Namespace) -> int:
    from fcsdesign.design.scripts import catalogue, run_script

    scripts = list(args.scripts) or [str(p) for p in catalogue(args.controllers)]
    if not scripts:
        raise FcsError(f"{args.controllers}: no design scripts (*.py) found")
    progress = _progress("loading", len(scripts), args.quiet or args.json)
    rows = []
    for i, s in enumerate(scripts, 1):
        if progress:
            progress(i, len(scripts), s)
        o = run_script(s, _aircraft(args), args.condition, evaluate=False)
        if o.ok:
            d = o.design
            a = d.architecture
            rows.append({"script": o.script, "design": d.name, "title": d.title,
                         "architecture": a.name, "description": a.description,
                         "loop_breaks": [b.signal for b in a.loop_breaks],
                         "gains": {k: float(v) for k, v in d.gains.items()}, "error": None})
        else:
            rows.append({"script": o.script, "design": o.name, "title": "", "architecture": "",
                         "description": "", "loop_breaks": [], "gains": {}, "error": o.error})
    if args.json:
        print(json.dumps(rows, indent=2, allow_nan=False))
    else:
        for r in rows:
            if r["error"]:
                print(f"{r['script']}\n    ERROR: {r['error']}")
                continue
            print(f"{r['script']}  [{r['design']}]  {r['title']}\n    architecture "
                  f"{r['architecture']}: {r['description'] or '-'}\n    loop breaks: "
                  f"{', '.join(r['loop_breaks']) or '-'}")
    return 2 if any(r["error"] for r in rows) else 0


# --------------------------------------------------------------------------- jsbsim


def _jsbsim_cli():
    """The JSBSim command module (imported lazily: jsbsim is an optional extra)."""
    try:
        import jsbsim  # noqa: F401
    except ImportError:
        raise FcsError("JSBSim is not installed; expected `pip install -e \".[jsbsim]\"` "
                       "(the jsbsim extra)") from None
    from fcsdesign.jsbsim import cli as jcli

    return jcli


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
                   help="folder of design scripts for --all (default: controllers)")
    p.add_argument("--aircraft", metavar="FILE",
                   help="aircraft data file (default: each script's own, the B-747 cruise)")
    p.add_argument("--condition", help="condition name (default: the first in the file)")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress lines on stderr")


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
    m.set_defaults(func=_modes)

    h = sub.add_parser("hq", help="MIL-F-8785C flying qualities of an aircraft condition")
    h.add_argument("file", help="aircraft data file (YAML)")
    h.add_argument("--condition", help="condition name (default: the first in the file)")
    h.add_argument("--class", dest="mil_class", choices=CLASSES,
                   help="airplane class (default: from the file)")
    h.add_argument("--category", choices=CATEGORIES,
                   help="flight-phase category (default: from the file)")
    h.add_argument("--json", action="store_true", help="print one JSON object "
                   "(docs/hq-json.md)")
    h.set_defaults(func=_hq)

    r = sub.add_parser("report", help="HTML and PDF design reports (reports/<design>/)")
    _add_script_args(r)
    r.add_argument("--out", default="reports", metavar="DIR", help="output folder "
                   "(default: reports)")
    r.add_argument("--no-pdf", action="store_true", help="HTML only")
    r.add_argument("--pdf-engine", choices=("auto", "weasyprint", "matplotlib"),
                   default="auto", help="PDF renderer (auto: WeasyPrint when installed, else "
                   "the matplotlib fallback)")
    r.add_argument("-j", "--jobs", type=int, default=None, metavar="N",
                   help="designs evaluated in parallel worker processes (default: half the "
                   "CPUs, 1 to 4; the output is the same)")
    r.set_defaults(func=_report)

    c = sub.add_parser("check", help="check design scripts against their requirements "
                                     "(exit 1 on a failure)")
    _add_script_args(c)
    c.add_argument("--junit", metavar="FILE", help="also write a JUnit XML file")
    c.add_argument("--json", action="store_true", help="print one JSON object "
                   "(docs/cli.md)")
    c.set_defaults(func=_check)

    lst = sub.add_parser("list", help="the catalogue of design scripts")
    _add_script_args(lst, all_flag=False)
    lst.add_argument("--json", action="store_true", help="print a JSON array")
    lst.set_defaults(func=_list)

    for name, fn in JSBSIM_COMMANDS.items():
        j = sub.add_parser(name, add_help=False, help=f"JSBSim: {name.split('-')[1]} "
                           "(needs the jsbsim extra; see --help)")
        j.add_argument("rest", nargs=argparse.REMAINDER)
        j.set_defaults(func=_jsbsim(fn))
    for name, adder in _EXTRA_COMMANDS:
        adder(sub)
        del name
    return p


#: Sub-commands registered by other modules: (name, function adding a subparser).
_EXTRA_COMMANDS: list[tuple[str, Callable[[argparse._SubParsersAction], None]]] = [
    ("static", lambda sub: __import__("fcsdesign.cli_static", fromlist=["_"]).add_parser(sub))]


def one_line(message: str) -> str:
    """A message on one line (a YAML parser's or a script's multi-line text joined)."""
    return " ".join(part.strip() for part in message.splitlines() if part.strip())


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


if __name__ == "__main__":
    sys.exit(main())
