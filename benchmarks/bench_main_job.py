"""The main job's speed: ``fcsdesign report --all`` and ``check --all`` wall time, and where it
goes.

Run from the repository root: ``python benchmarks/bench_main_job.py [--controllers DIR] [--repeat N]
[--baseline DIR] [--no-split]``.

1. The two commands as a user runs them (fresh processes, wall clock), plus
   ``fcsdesign modes aircraft_data/b747_cruise.yaml``. ``report --all`` is timed three ways,
   in a copy of the design scripts with its own report cache (:mod:`fcsdesign.report.cache`):
   ``cold``, the cache empty (a first run: every figure drawn, every PDF printed); ``again``,
   the same run once more (a save that changed nothing); ``one gain``, after changing one
   stored gain of one design (``k_p`` of pitch_attitude by 2 %: the designer's edit loop,
   where only that design is drawn and printed anew).
2. The split (the cache off), measured in one process on the same scripts with the library calls the
   commands make: import, design (the script's ``design()``: plant, gains — stored or tuned —
   and architecture), evaluation (every requirement), figures (drawing), HTML, PDF.

Prints the times and the targets of the main-job speed issue (report --all < 30 s,
check --all < 5 s, modes < 1 s on a 2-core machine). Each command runs ``--repeat`` times
(default 3, each into a new output folder); the median is judged against its target and the
range printed beside it (this machine's speed drifts, the same code included: by 10-20 %
within an hour, and up to twice as slow in its slowest phases). With ``--baseline DIR``
(another checkout, e.g. ``git worktree add /tmp/before <rev>``) the commands are also timed
with that tree's package and design scripts, alternating with this tree's in each repeat, and
the ratios of the medians printed (the baseline's own tuning: a checkout before the gains
files tunes in every script). Not part of the test gate.
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TARGETS = {"report --all": 30.0, "  again": 30.0, "  one gain": 30.0, "check --all": 5.0,
           "modes": 1.0}


def wall(cmd: list[str], tree: Path = ROOT, cwd: Path | None = None,
         cache: Path | None = None) -> float:
    """Wall time of ``fcsdesign <cmd>`` in a fresh process (best of one: it writes files),
    with the package of ``tree`` (its ``src`` first on the path), in ``cwd`` (default
    ``tree``), with the report cache in ``cache`` (default: off)."""
    env = {**os.environ, "MPLBACKEND": "Agg", "PYTHONPATH": str(tree / "src"),
           "FCSDESIGN_CACHE_DIR": str(cache) if cache else "off"}
    t = time.perf_counter()
    r = subprocess.run([sys.executable, "-m", "fcsdesign.cli", *cmd], cwd=cwd or tree, env=env,
                       capture_output=True, text=True, check=False)
    if r.returncode not in (0, 1):  # 1: check found a failing design (still timed)
        raise SystemExit(f"fcsdesign {' '.join(cmd)} in {cwd or tree} failed (exit "
                         f"{r.returncode}): {r.stderr.strip()[-300:]}")
    return time.perf_counter() - t


def _change_one_gain(controllers: Path) -> None:
    """Multiply pitch_attitude's stored ``k_p`` by 1.02 (the first entry of its gains file)."""
    f = controllers / "pitch_attitude.gains.yaml"
    lines = f.read_text().splitlines(keepends=True)
    i = next(i for i, x in enumerate(lines) if x.strip().startswith("k_p:"))
    key, value = lines[i].split(":", 1)
    lines[i] = f"{key}: {1.02 * float(value)!r}\n"
    f.write_text("".join(lines))


def commands(tree: Path, controllers: Path) -> dict[str, float]:
    """The timed commands with ``tree``'s package and a copy of ``controllers`` (each report
    into a new temporary folder)."""
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        shutil.copytree(controllers, work / "controllers",
                        ignore=shutil.ignore_patterns("__pycache__"))
        report = ["report", "--all", "--controllers", "controllers", "-q", "--out"]
        out = {k: wall(report + [str(work / f"out{i}")], tree, work, work / "cache")
               for i, k in enumerate(("report --all", "  again"))}
        _change_one_gain(work / "controllers")
        out["  one gain"] = wall(report + [str(work / "out2")], tree, work, work / "cache")
        out["check --all"] = wall(["check", "--all", "--controllers", str(controllers), "-q"],
                                  tree)
        out["modes"] = wall(["modes", str(tree / "aircraft_data" / "b747_cruise.yaml")], tree)
        return out


def split(controllers: str) -> dict[str, float]:
    """Seconds per stage over every script of ``controllers`` (one process, one job)."""
    t = {"import": 0.0, "design": 0.0, "evaluation": 0.0, "figures": 0.0, "HTML": 0.0,
         "PDF": 0.0}
    t0 = time.perf_counter()
    from fcsdesign.design.evaluate import evaluate
    from fcsdesign.design.scripts import build_design, catalogue, load_script
    from fcsdesign.report.content import release_figures
    from fcsdesign.report.html import render_html
    from fcsdesign.report.pdf import render_pdf
    from fcsdesign.report.sections import build_report

    t["import"] = time.perf_counter() - t0
    for path in catalogue(controllers):
        a = time.perf_counter()
        d = build_design(load_script(path), path)
        b = time.perf_counter()
        r = evaluate(d)
        _ = (r.margins, r.demonstrations, r.open_loop_flying_qualities,
             r.flying_qualities if d.kind != "autopilot" else None)  # no HQ of an autopilot
        c = time.perf_counter()
        report = build_report(r, path)
        e = time.perf_counter()
        html = render_html(report)
        f = time.perf_counter()
        render_pdf(report, html)
        g = time.perf_counter()
        release_figures(report.sections)
        t["design"] += b - a
        t["evaluation"] += c - b
        t["figures"] += e - c
        t["HTML"] += f - e
        t["PDF"] += g - f
    return t


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--controllers", default=str(ROOT / "controllers"))
    p.add_argument("--baseline", metavar="DIR", help="another checkout to time in the same run")
    p.add_argument("--repeat", type=int, default=3, help="runs of each command (median)")
    p.add_argument("--no-split", action="store_true", help="skip the in-process split")
    args = p.parse_args()
    os.environ.setdefault("MPLBACKEND", "Agg")
    os.environ["FCSDESIGN_CACHE_DIR"] = "off"  # the split draws and prints everything
    runs: list[dict[str, float]] = []
    base_runs: list[dict[str, float]] = []
    for _ in range(max(1, args.repeat)):
        if args.baseline:
            b = Path(args.baseline).resolve()
            base_runs.append(commands(b, b / "controllers"))
        runs.append(commands(ROOT, Path(args.controllers)))
    head = (f"{'command':<16}{'median [s]':>11}{'range [s]':>15}{'target [s]':>12}"
            f"{'/target':>9}")
    print(f"{len(runs)} run(s) of each command\n" + head
          + (f"{'baseline [s]':>14}{'speed-up':>10}" if base_runs else ""))
    for k in TARGETS:
        v = statistics.median(r[k] for r in runs)
        lo, hi = min(r[k] for r in runs), max(r[k] for r in runs)
        line = (f"{k:<16}{v:>11.2f}{f'{lo:.2f}-{hi:.2f}':>15}{TARGETS[k]:>12.1f}"
                f"{v / TARGETS[k]:>9.2f}")
        if base_runs:
            bv = statistics.median(r[k] for r in base_runs)
            line += f"{bv:>14.2f}{bv / v:>9.2f}x"
        print(line + ("  met" if v <= TARGETS[k] else "  not met"))
    if args.no_split:
        return 0
    parts = split(args.controllers)
    total = sum(parts.values())
    print(f"\nsplit (one process, one job, {total:.1f} s):")
    for k, v in parts.items():
        print(f"  {k:<12}{v:>8.2f} s  {100 * v / total:5.1f} %")
    return 0


if __name__ == "__main__":
    sys.exit(main())
