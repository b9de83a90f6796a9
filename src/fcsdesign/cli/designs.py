"""``fcsdesign report``, ``check`` and ``list``: the design scripts, as reports, as the CI gate
and as a catalogue (docs/cli.md). Exit 0 success, 1 a requirement failed, 2 an error."""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import sys
import xml.etree.ElementTree as ET
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from fcsdesign.aircraft import load_aircraft
from fcsdesign.bundled import examples_dir
from fcsdesign.cli.text import one_line
from fcsdesign.design.scripts import (
    ScriptOutcome,
    catalogue,
    display_path,
    run_script,
    stderr_progress,
    verdict,
)
from fcsdesign.errors import FcsError
from fcsdesign.files import atomic_write
from fcsdesign.processes import map_apart, worker_failed
from fcsdesign.tuning.stored import load_gains
from fcsdesign.tuning.template import TuningOptions, tuning_options

CONTROLLERS = "controllers"  #: the default ``--controllers`` folder


def controllers_folder(args: argparse.Namespace) -> str:
    """``--controllers DIR``; by default ``./controllers``, or the design scripts packaged with
    fcsdesign when there is no such folder (an installation without a clone)."""
    if args.controllers != CONTROLLERS or Path(CONTROLLERS).is_dir():
        return args.controllers
    packaged = examples_dir("controllers")
    if packaged is None:
        return args.controllers
    if not getattr(args, "quiet", False) and not getattr(args, "json", False):
        print(f"no {CONTROLLERS}/ folder here: using the design scripts packaged with fcsdesign "
              f"({packaged}; `fcsdesign examples DIR` copies them for editing)",
              file=sys.stderr)
    return str(packaged)


def _scripts(args: argparse.Namespace) -> list[str]:
    if getattr(args, "all", False):
        if args.scripts:
            raise FcsError("--all and script paths given; expected one or the other")
        found = [str(p) for p in catalogue(controllers_folder(args))]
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
    return load_aircraft(args.aircraft)


def progress(verb: str, n: int, quiet: bool) -> Callable[[int, int, str], None] | None:
    """A ``[i/n] verb name ...`` progress callback on stderr, or None (one script, ``-q``)."""
    return stderr_progress(verb) if n > 1 and not quiet else None


def default_jobs() -> int:
    """Worker processes for ``report`` and ``check`` by default: one per CPU this process may
    use, 1 to 4 (each design keeps one CPU busy: on 2 CPUs two workers finish ``report --all``
    in 0.54 of the time of one, benchmarks/bench_main_job.py)."""
    cpus = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    return max(1, min(4, cpus or 1))


def run_report(args: argparse.Namespace) -> int:
    """``fcsdesign report``."""
    scripts = _scripts(args)
    jobs = args.jobs if args.jobs is not None else default_jobs()
    if jobs < 1:
        raise FcsError(f"--jobs {jobs}; expected a positive number of worker processes")
    parallel = jobs > 1 and len(scripts) > 1
    shown = None
    if len(scripts) > 1 and not args.quiet:
        shown = stderr_progress("finished", False) if parallel else stderr_progress(
            "reporting")
    if parallel:
        print(f"reporting {len(scripts)} designs with {min(jobs, len(scripts))} worker "
              "processes ...", file=sys.stderr, flush=True)
    opts = TuningOptions(args.retune, load_gains(args.gains) if args.gains else None)
    # start-up time: the report (matplotlib, the PDF engine) is imported by `report` only;
    # `check` and `list` never load it
    from fcsdesign.report import cache, report_scripts

    with cache.turned_off() if args.no_cache else contextlib.nullcontext():
        done, index = report_scripts(scripts, args.out, _aircraft(args), args.condition,
                                     pdf=not args.no_pdf, engine=args.pdf_engine,
                                     progress=shown, jobs=jobs, tuning=opts)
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
    atomic_write(Path(path), ET.tostring(root, encoding="utf-8", xml_declaration=True) + b"\n")


def check_entry(o) -> dict:
    """The ``check --json`` entry of one script outcome (errors as a failure row)."""
    if not o.ok:
        return {"design": o.name, "passed": False,
                "failures": [{"requirement": "design script error", "loop": None,
                              "value": None, "limit": None, "message": o.error}],
                "margins": []}
    return o.result.to_dict()


def _check_one(path: str, aircraft: Any, condition: str | None, retune: bool,
               gains: Any) -> ScriptOutcome:
    """One design script checked (in a worker process or here): its :func:`verdict`."""
    with tuning_options(retune, gains):
        return verdict(run_script(path, aircraft, condition))


def check_scripts(scripts: Sequence[str], aircraft: Any, condition: str | None,
                  retune: bool = False, gains: Any = None, jobs: int = 1,
                  quiet: bool = False) -> list[ScriptOutcome]:
    """Every script checked, in script order; in ``jobs`` worker processes when there are
    several scripts (each returns its requirement rows only: the same verdicts as one job).
    Progress on stderr unless ``quiet``: ``[i/n] checking x ...`` before each script (one
    job), ``[i/n] finished x`` as each comes back (several)."""
    n = len(scripts)
    if jobs <= 1 or n <= 1:
        shown = progress("checking", n, quiet)
        out = []
        for i, s in enumerate(scripts, 1):
            if shown is not None:
                shown(i, n, Path(s).stem)
            out.append(_check_one(s, aircraft, condition, retune, gains))
        return out
    shown = None if quiet else stderr_progress("finished", False)
    results: dict[int, ScriptOutcome] = {}
    tasks = [(s, aircraft, condition, retune, gains) for s in scripts]
    for k, (i, got) in enumerate(map_apart(_check_one, tasks, jobs), 1):
        if isinstance(got, BaseException):  # its worker died, or the verdict did not come back
            shown_path = display_path(scripts[i])
            got = ScriptOutcome(shown_path, Path(scripts[i]).stem, scripts[i],
                                error=worker_failed(shown_path, got))
        results[i] = got
        if shown is not None:
            shown(k, n, Path(scripts[i]).stem)
    return [results[i] for i in range(n)]


def run_check(args: argparse.Namespace) -> int:
    """``fcsdesign check``."""
    scripts = _scripts(args)
    jobs = args.jobs if args.jobs is not None else default_jobs()
    if jobs < 1:
        raise FcsError(f"--jobs {jobs}; expected a positive number of worker processes")
    gains = load_gains(args.gains) if args.gains else None  # once, and its error once
    outcomes = check_scripts(scripts, _aircraft(args), args.condition, args.retune, gains,
                             jobs, args.quiet or args.json)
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


def run_list(args: argparse.Namespace) -> int:
    """``fcsdesign list``."""
    scripts = list(args.scripts) or [str(p) for p in catalogue(controllers_folder(args))]
    if not scripts:
        raise FcsError(f"{args.controllers}: no design scripts (*.py) found")
    shown = progress("loading", len(scripts), args.quiet or args.json)
    rows = []
    for i, s in enumerate(scripts, 1):
        if shown:
            shown(i, len(scripts), s)
        with tuning_options(args.retune, args.gains):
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
