"""Sphinx extension of the fcsdesign docs: what is generated at build time.

* the gallery (``docs/gallery/``): one page per design script of ``controllers/``, made by
  running the script (:func:`fcsdesign.design.scripts.run_script`) and drawing its key figures
  (:func:`fcsdesign.plotting.design.design_figures` plus the MIL-F-8785C chart of the report);
* the requirement catalogue (``docs/_generated/requirements-catalogue.md``), read from the
  requirement data file ``src/fcsdesign/requirements/data/mil_f_8785c.yaml`` (the one the
  evaluator reads), never copied by hand;
* the command-line reference (``docs/_generated/cli-help.md``), the ``--help`` of every
  command from the parser itself;
* copies of the notebooks of ``examples/`` (``docs/notebooks/``), executed by myst-nb.

Nothing generated is committed (.gitignore). The notebooks' run times are printed at the end
of the build; a cell over ``nb_execution_timeout`` (60 s, conf.py) or a notebook over
``FCSDOCS_NOTEBOOK_LIMIT`` seconds (default 90: the notebooks take 10-30 s on an idle 2-core
machine, the margin absorbs a loaded one) fails it.
"""

from __future__ import annotations

import argparse
import io
import os
import shutil
import time
from concurrent.futures import ProcessPoolExecutor
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path
from typing import Any

from sphinx.application import Sphinx
from sphinx.errors import ExtensionError
from sphinx.util import logging

LOG = logging.getLogger(__name__)
DOCS = Path(__file__).resolve().parents[1]
ROOT = DOCS.parent
GENERATED = DOCS / "_generated"
GALLERY = DOCS / "gallery"
NOTEBOOKS = DOCS / "notebooks"


# --------------------------------------------------------------------------- helpers


def _write(path: Path, text: str) -> None:
    """Write ``text`` only when it changed (keeps Sphinx's incremental rebuilds quiet)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    if not path.exists() or path.read_text(encoding="utf-8") != text:
        path.write_text(text, encoding="utf-8")


def _cell(text: object) -> str:
    """A markdown table cell: one line, pipes escaped."""
    return " ".join(str(text).split()).replace("|", "\\|")


def _table(header: list[str], rows: list[list[object]]) -> str:
    out = ["| " + " | ".join(_cell(h) for h in header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(_cell(c) for c in r) + " |" for r in rows]
    return "\n".join(out) + "\n"


def _num(x: Any, fmt: str = ".4g") -> str:
    if x is None:
        return "—"
    if isinstance(x, float) and x in (float("inf"), float("-inf")):
        return "∞" if x > 0 else "−∞"
    return f"{x:{fmt}}" if isinstance(x, (int, float)) else str(x)


# --------------------------------------------------------------------------- catalogue

_META = {"clause", "source", "confidence", "note", "units", "evaluated"}
_LEVELS = ("level_1", "level_2", "level_3")


def _bound(v: Any, units: str) -> str:
    """One Level's bound as text: ``>= 0.35``, ``<= 1.3 s``, ``> 12 (strict)`` ..."""
    u = f" {units}" if units else ""
    if v is None:
        return "no bound"
    if not isinstance(v, dict):
        return f"{_num(v)}{u}"
    strict = bool(v.get("strict"))
    parts = []
    for k, x in v.items():
        if k in ("strict", "confidence"):
            continue
        if x is None:
            parts.append(f"{k}: none" if k not in ("min", "max") else "no bound")
        elif k == "min":
            parts.append(f"{'>' if strict else '≥'} {_num(x)}{u}")
        elif k == "max":
            parts.append(f"{'<' if strict else '≤'} {_num(x)}{u}")
        elif k.endswith("_min_s"):
            parts.append(f"{k[:-6]} ≥ {_num(x)} s")
        elif k.endswith("_min"):
            parts.append(f"{k[:-4]} ≥ {_num(x)}")
        elif k.endswith("_max"):
            parts.append(f"{k.replace('_max', '')} ≤ {_num(x)}")
        else:
            parts.append(f"{k} = {_num(x)}")
    if v.get("confidence"):
        parts.append(f"({v['confidence']})")
    return ", ".join(parts) or "no bound"


def _walk(path: list[str], node: Any, units: str, level_rows: list, tables: list,
          other: list) -> None:
    if isinstance(node, dict) and any(k in node for k in _LEVELS):
        extra = [f"{k} {_num(v)}" for k, v in node.items() if k not in _LEVELS
                 and not isinstance(v, (dict, list)) and not (not path and k in _META)]
        label = " / ".join(path) or "all"
        if extra:
            label += " (" + ", ".join(extra) + ")"
        level_rows.append([label] + [_bound(node.get(k), units) for k in _LEVELS])
        return
    if isinstance(node, dict):
        for k, v in node.items():
            if not path and k in _META:
                continue
            if isinstance(v, (dict, list)):
                _walk(path + [str(k)], v, units, level_rows, tables, other)
            elif v is None:
                level_rows.append([" / ".join(path + [str(k)]), "does not apply", "", ""])
            else:
                other.append((" / ".join(path + [str(k)]), v))
        return
    if isinstance(node, list) and node and all(isinstance(r, dict) for r in node):
        cols: list[str] = []
        for r in node:
            cols += [c for c in r if c not in cols]
        rows = [[", ".join(map(str, r[c])) if isinstance(r.get(c), list) else _num(r.get(c))
                 for c in cols] for r in node]
        tables.append((" / ".join(path), cols, rows))
        return
    other.append((" / ".join(path), ", ".join(map(str, node)) if isinstance(node, list)
                  else node))


def catalogue_markdown() -> str:
    """The requirement catalogue (markdown) from the package's MIL-F-8785C data file."""
    from fcsdesign.requirements.mil_f_8785c import load_data

    data = load_data()
    meta = data["meta"]
    lines = [
        f"Generated from `src/fcsdesign/requirements/data/mil_f_8785c.yaml` ({meta['spec']}, "
        f"{meta['date']}), the file the evaluator reads. Classes: "
        f"{', '.join(meta['classes'])}; categories: {', '.join(meta['categories'])}.\n",
        _table(["category", "flight phases (§1.4)"],
               [[c, ", ".join(p)] for c, p in meta["phases"].items()]),
    ]
    for key, req in data["requirements"].items():
        title = key.replace("_", " ").capitalize()
        lines.append(f"\n## {title} (§{req.get('clause', '?')})\n")
        evaluated = "no (kept as data)" if req.get("evaluated") is False else "yes"
        facts = [["clause", req.get("clause", "—")], ["source", req.get("source", "—")],
                 ["confidence", req.get("confidence", "—")], ["evaluated", evaluated],
                 ["data key", f"`{key}`"]]
        if req.get("units"):
            facts.append(["units", req["units"]])
        lines.append(_table(["", ""], facts))
        if req.get("note"):
            lines.append(f"\n*Note:* {req['note']}\n")
        level_rows: list = []
        tables: list = []
        other: list = []
        _walk([], req, req.get("units", ""), level_rows, tables, other)
        if level_rows:
            lines.append("\n" + _table(["case", "Level 1", "Level 2", "Level 3"], level_rows))
        for label, cols, rows in tables:
            lines.append(f"\n{label.replace('_', ' ').capitalize()}:\n\n" + _table(cols, rows))
        if other:
            lines.append("\nOther data:\n")
            lines += [f"- `{k}`: {_cell(v)}" for k, v in other]
            lines.append("")
    return "\n".join(lines) + "\n"


# --------------------------------------------------------------------------- CLI reference


def cli_markdown() -> str:
    """``fcsdesign <command> --help`` of every command, from the parser."""
    os.environ["COLUMNS"] = "96"
    from fcsdesign.cli import _parser

    parser = _parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    out = ["```text\n" + parser.format_help().rstrip() + "\n```\n"]
    for name, p in sub.choices.items():
        if name.startswith("jsbsim-"):
            text = (f"usage: fcsdesign {name} ... (the jsbsim extra; "
                    f"`fcsdesign {name} --help` prints its options)")
        else:
            text = p.format_help().rstrip()
        out.append(f"## `fcsdesign {name}`\n\n```text\n{text}\n```\n")
    return "\n".join(out)


# --------------------------------------------------------------------------- gallery

_KEY = ("root_locus", "bode", "step")


def _gallery_one(script: str, out_dir: str) -> dict:
    """Run one design script and draw its key figures (in a worker process)."""
    os.environ.setdefault("MPLBACKEND", "Agg")
    from fcsdesign.conventions import airframe_axis
    from fcsdesign.design.scripts import run_script
    from fcsdesign.plotting.design import design_figures
    from fcsdesign.plotting.hq import plot_dutch_roll, plot_short_period
    from fcsdesign.plotting.style import save_figure
    from fcsdesign.report.content import evaluate_flying_qualities

    t0 = time.perf_counter()
    path = Path(script)
    text = path.read_text(encoding="utf-8")
    doc = text.split('"""')[1].strip() if text.lstrip().startswith('"""') else ""
    info: dict[str, Any] = {"stem": path.stem, "script": f"controllers/{path.name}", "doc": doc,
                            "figures": [], "notes": []}
    with redirect_stdout(io.StringIO()), redirect_stderr(io.StringIO()):
        o = run_script(path)
    if not o.ok:
        info["error"] = o.error
        return info
    r, d = o.result, o.design
    out = Path(out_dir)
    chosen = {}
    for f in design_figures(r):
        if f.kind in _KEY and f.kind not in chosen:
            chosen[f.kind] = f
    for kind in _KEY:
        if kind in chosen:
            f = chosen[kind]
            save_figure(f.draw(), out / f.name, ("png",), dpi=90)
            info["figures"].append((f"{f.name}.png", f.caption))
    ol, cl, notes = evaluate_flying_qualities(r)
    info["notes"] += notes
    if ol is not None:
        lateral = airframe_axis(d.plant) == "lateral"
        fn = plot_dutch_roll if lateral else plot_short_period
        try:
            fig = fn([p for p in (ol, cl) if p is not None])
            save_figure(fig, out / "hq_chart", ("png",), dpi=90)
            what = ("Dutch-roll damping against frequency with the Table VI boundaries "
                    "(§3.3.1.1)" if lateral else "Short-period frequency against n/α with the "
                    "Level regions (§3.2.2.1.1)")
            info["figures"].append(("hq_chart.png", f"{what}; hollow: open loop, filled: "
                                                    "closed loop"))
        except Exception as exc:  # noqa: BLE001 - a chart that cannot be drawn is a note
            info["notes"].append(f"MIL-F-8785C chart not drawn: {exc}")
        info["levels"] = (ol.level, cl.level if cl is not None else None)
    info.update(
        title=d.title, aircraft=d.aircraft.name, condition=d.condition, method=d.method,
        passed=r.passed, n=len(r.checks), failed=len(r.failures),
        gains=[(k, float(v)) for k, v in d.gains.items()],
        margins=r.margin_rows(),
        checks=[(c.requirement, c.loop, c.value, c.limit, c.passed, c.message, c.source)
                for c in r.checks],
        design_notes=list(d.notes), seconds=time.perf_counter() - t0)
    return info


def _gallery_page(info: dict) -> str:
    stem = info["stem"]
    lines = [f"# {info.get('title', stem)}\n",
             f"Design script `{info['script']}` (run when these docs were built).\n"]
    if info.get("error"):
        return "\n".join(lines + [f"**The script failed:** `{_cell(info['error'])}`\n"])
    verdict = ("all requirements met" if info["passed"] else
               f"{info['failed']} of {info['n']} requirements failed")
    lv = {None: "—", 4: "worse than 3"}
    levels = info.get("levels")
    lines += [
        f"**Result: {'PASS' if info['passed'] else 'FAIL'}**, {verdict} "
        f"({info['n'] - info['failed']}/{info['n']}) on the {info['aircraft']}, condition "
        f"`{info['condition']}`."
        + (f" MIL-F-8785C Level of the condition: open loop {lv.get(levels[0], levels[0])}, "
           f"closed loop {lv.get(levels[1], levels[1])}." if levels else "") + "\n",
        "## What it designs, and its requirements\n",
        "From the script's docstring:\n",
        "```text\n" + info["doc"] + "\n```\n",
        f"Method: {info['method']}\n",
        "## Gains\n",
        _table(["gain", "value"], [[k, _num(v)] for k, v in info["gains"]]),
    ]
    if info["margins"]:
        lines += ["## Margins at each loop break\n",
                  _table(["loop", "GM both ways [dB]", "|PM| [deg]", "disk margin α"],
                         [[m["loop"], _num(m["gm_db"], ".2f"), _num(m["pm_deg"], ".2f"),
                           _num(m["disk_alpha"], ".3f")] for m in info["margins"]])]
    lines += ["## Requirements checked\n",
              _table(["requirement", "loop", "value", "limit", "result", "message"],
                     [[c[0], c[1] or "—", _num(c[2]), _num(c[3]),
                       "PASS" if c[4] else "**FAIL**", c[5]] for c in info["checks"]])]
    if info["figures"]:
        lines.append("## Key figures\n")
        for file, caption in info["figures"]:
            lines.append(f"```{{figure}} {stem}/{file}\n:alt: {_cell(caption)}\n:width: 100%\n\n"
                         f"{_cell(caption)}\n```\n")
    notes = info["design_notes"] + info["notes"]
    if notes:
        lines += ["## Notes\n"] + [f"- {_cell(n)}" for n in notes] + [""]
    lines += ["## The script\n",
              f"```{{literalinclude}} ../../controllers/{stem}.py\n:language: python\n```\n"]
    return "\n".join(lines)


def build_gallery(app: Sphinx) -> None:
    """Run every design script and write ``docs/gallery/`` (index and one page each)."""
    from fcsdesign.design.scripts import catalogue

    scripts = [str(p) for p in catalogue(ROOT / "controllers")]
    if not scripts:
        raise ExtensionError(f"{ROOT / 'controllers'}: no design scripts for the gallery")
    GALLERY.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    jobs = max(1, int(app.config.fcsdocs_gallery_jobs))
    with ProcessPoolExecutor(max_workers=jobs) as pool:
        futures = [pool.submit(_gallery_one, s, str(GALLERY / Path(s).stem)) for s in scripts]
        infos = [f.result() for f in futures]
    failed = [i["stem"] for i in infos if i.get("error")]
    for info in infos:
        _write(GALLERY / f"{info['stem']}.md", _gallery_page(info))
    index = ["# Gallery of designs\n",
             "One page per design script in `controllers/`, generated by running the script "
             "when these docs were built: what it designs, its requirements and how they came "
             "out, and the key figures (root locus, Bode, step response, MIL-F-8785C chart). "
             "The full report of a design (`fcsdesign report controllers/x.py`) has every "
             "figure; see [the reports](../reports.md).\n",
             "```{toctree}\n:maxdepth: 1\n:hidden:\n\n"
             + "\n".join(i["stem"] for i in infos) + "\n```\n"]
    for i in infos:
        title = i.get("title", i["stem"])
        status = "ERROR" if i.get("error") else ("PASS" if i["passed"] else "FAIL")
        index.append(f"## [{title}]({i['stem']}.md)\n")
        index.append(f"`{i['script']}`: **{status}**"
                     + (f", {i['n'] - i['failed']}/{i['n']} requirements met" if "n" in i
                        else "") + "\n")
        if i["figures"]:
            index.append(f"```{{image}} {i['stem']}/{i['figures'][0][0]}\n:width: 60%\n"
                         f":alt: {_cell(i['figures'][0][1])}\n:target: {i['stem']}.html\n```\n")
    _write(GALLERY / "index.md", "\n".join(index))
    LOG.info(f"fcsdocs: gallery of {len(infos)} designs in {time.perf_counter() - t0:.1f} s "
             f"({jobs} worker processes)")
    if failed:
        raise ExtensionError(f"gallery: design scripts failed: {failed}")


# --------------------------------------------------------------------------- wiring


def generate(app: Sphinx) -> None:
    """``builder-inited``: write every generated source before Sphinx reads the sources."""
    _write(GENERATED / "requirements-catalogue.md", catalogue_markdown())
    _write(GENERATED / "cli-help.md", cli_markdown())
    NOTEBOOKS.mkdir(parents=True, exist_ok=True)
    for nb in sorted((ROOT / "examples").glob("*.ipynb")):
        target = NOTEBOOKS / nb.name
        if not target.exists() or target.read_bytes() != nb.read_bytes():
            shutil.copyfile(nb, target)
    if os.environ.get("FCSDOCS_SKIP_GALLERY") and (GALLERY / "index.md").exists():
        LOG.info("fcsdocs: FCSDOCS_SKIP_GALLERY set: the existing gallery is kept")
        return
    build_gallery(app)


def report_notebooks(app: Sphinx, exc: Exception | None) -> None:
    """``build-finished``: print each notebook's run time; fail one over the limit."""
    if exc is not None:
        return
    limit = float(os.environ.get("FCSDOCS_NOTEBOOK_LIMIT", "90"))
    from myst_nb.sphinx_ import NbMetadataCollector

    slow = []
    for docname in sorted(app.env.found_docs):
        data = NbMetadataCollector.get_exec_data(app.env, docname)
        if not data or data.get("runtime") is None:
            continue
        runtime = float(data["runtime"] or 0.0)
        LOG.info(f"fcsdocs: executed {docname} in {runtime:.1f} s")
        if runtime > limit:
            slow.append(f"{docname} ({runtime:.1f} s)")
    if slow:
        raise ExtensionError(f"notebooks over the {limit:g} s limit: {', '.join(slow)}")


def setup(app: Sphinx) -> dict:
    app.add_config_value("fcsdocs_gallery_jobs", 2, "env")
    app.connect("builder-inited", generate)
    app.connect("build-finished", report_notebooks)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
