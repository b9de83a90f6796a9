"""Write design reports: ``<out>/<design>/<design>.html`` and ``.pdf``, and ``<out>/index.html``.

One evaluation per design feeds the tables and the figures (the figures are drawn once from
the :class:`~fcsdesign.design.DesignResult`); the PDF is printed from the same HTML. With
``jobs > 1`` the designs are evaluated and drawn in worker processes (each design is
independent) and the calling process prints their WeasyPrint PDFs (:func:`_parallel`); every
file is still written by the calling process, in script order, so the output is the same as
with one job.
"""

from __future__ import annotations

import dataclasses
import os
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from importlib.util import find_spec
from pathlib import Path
from typing import Any

from fcsdesign.design.scripts import ScriptOutcome, display_path, run_script
from fcsdesign.errors import FcsError, message
from fcsdesign.processes import map_apart, worker_failed
from fcsdesign.report import cache
from fcsdesign.report.content import release_figures
from fcsdesign.report.html import IndexEntry, render_html, render_index
from fcsdesign.report.model import Report
from fcsdesign.report.pdf import ReportError, engine_used, render_pdf, weasyprint_pdf
from fcsdesign.report.sections import build_report
from fcsdesign.report.writer import OutputDir
from fcsdesign.tuning.template import TuningOptions, tuning_options

_SAFE_NAME = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.-]*")


@dataclass(frozen=True)
class ReportFiles:
    """What one design's report run produced."""

    name: str
    entry: IndexEntry
    html: Path | None
    pdf: Path | None
    pdf_engine: str | None
    report: Report | None = None
    error: str | None = None


@dataclass(frozen=True)
class Rendered:
    """One design rendered in memory: the HTML text, the PDF bytes and the index row."""

    name: str
    entry: IndexEntry
    html: str | None
    pdf: bytes | None
    pdf_engine: str | None
    error: str | None = None


def render_result(result: Any, script: str | os.PathLike | None = None, pdf: bool = True,
                  engine: str = "auto") -> tuple[Report, str, bytes | None, str | None]:
    """(report model, HTML, PDF bytes or None, PDF engine) of one evaluated design."""
    report = build_report(result, script)
    try:
        html = render_html(report)
        data, used = render_pdf(report, html, engine) if pdf else (None, None)
    finally:
        release_figures(report.sections)
    return report, html, data, used


def _entry(report: Report) -> IndexEntry:
    n = report.name
    return IndexEntry(n, report.title, report.aircraft, report.condition, report.verdict,
                      report.summary, f"{n}/{n}.html", None, report.failures)


def render_script(path: str, aircraft: Any = None, condition: str | None = None,
                  pdf: bool = True, engine: str = "auto",
                  tuning: TuningOptions | None = None) -> Rendered:
    """Run one design script and render its report; errors become ``Rendered.error``.
    ``tuning``: where templates take their gains (``--gains``, ``--retune``)."""
    t = tuning or TuningOptions()
    with tuning_options(t.retune, t.gains, t.seed):
        o = run_script(path, aircraft, condition)
    if not o.ok:
        return Rendered(o.name, _error_entry(o), None, None, None, o.error)
    try:
        report, html, data, used = render_result(o.result, o.path, pdf, engine)
    except KeyboardInterrupt:
        raise
    except Exception as exc:  # noqa: BLE001 - one report failing must not stop the others
        d = o.design
        msg = f"{o.script}: report: {message(exc)}"
        return Rendered(o.name, IndexEntry(o.name, d.title, d.aircraft.name, d.condition,
                                           "ERROR", msg, None, None), None, None, None, msg)
    return Rendered(report.name, _entry(report), html, data, used)


def _error_entry(o: ScriptOutcome) -> IndexEntry:
    title = getattr(o.design, "title", "") if o.design is not None else ""
    return IndexEntry(o.name, title, "", "", "ERROR", o.error or "error", None, None)


def _as_error(entry: IndexEntry, msg: str) -> IndexEntry:
    """The index row of a design whose report could not be written."""
    return dataclasses.replace(entry, verdict="ERROR", summary=msg, html=None, pdf=None,
                               failures=())


def _store(r: Rendered, out: OutputDir) -> ReportFiles:
    """Write one rendered report into ``out`` and record it for the index."""
    if r.error is not None:
        out.reports.pop(r.name, None)
        return ReportFiles(r.name, r.entry, None, None, None, None, r.error)
    if not _SAFE_NAME.fullmatch(r.name):
        msg = (f"design name {r.name!r} cannot name a report folder; expected letters, digits, "
               "'_', '-' or '.' (Design.name)")
        return ReportFiles(r.name, _as_error(r.entry, msg), None, None, None, None, msg)
    files: dict[str, bytes | str] = {f"{r.name}/{r.name}.html": r.html}
    if r.pdf is not None:
        files[f"{r.name}/{r.name}.pdf"] = r.pdf
    try:
        paths = out.write_all(files)  # all or none: the HTML and PDF never disagree
    except FcsError as exc:
        out.reports.pop(r.name, None)  # the index shows the error, not a stale verdict
        return ReportFiles(r.name, _as_error(r.entry, str(exc)), None, None, None, None,
                           str(exc))
    html_path, pdf_path = paths[0], (paths[1] if len(paths) > 1 else None)
    e = dataclasses.replace(r.entry, html=out.rel(html_path),
                            pdf=out.rel(pdf_path) if pdf_path else None)
    out.reports[r.name] = e.to_dict()
    return ReportFiles(r.name, e, html_path, pdf_path, r.pdf_engine)


def write_report(result: Any, out: OutputDir, script: str | os.PathLike | None = None,
                 pdf: bool = True, engine: str = "auto") -> ReportFiles:
    """Render and write one evaluated design's HTML (and PDF) report into ``out``."""
    report, html, data, used = render_result(result, script, pdf, engine)
    files = _store(Rendered(report.name, _entry(report), html, data, used), out)
    if files.error:
        raise FcsError(files.error)
    return ReportFiles(files.name, files.entry, files.html, files.pdf, used, report)


def write_index(out: OutputDir, extra: Sequence[IndexEntry] = ()) -> Path:
    """Regenerate ``index.html`` from every report recorded in ``out`` (plus ``extra``)."""
    entries = {n: IndexEntry.from_dict(d) for n, d in out.reports.items()
               if d.get("html") and (out.root / d["html"]).exists()}
    for e in extra:
        entries.setdefault(e.name, e)
    return out.write("index.html", render_index(list(entries.values())))


def report_scripts(scripts: Sequence[str | os.PathLike], out_dir: str | os.PathLike,
                   aircraft: Any = None, condition: str | None = None, pdf: bool = True,
                   engine: str = "auto",
                   progress: Callable[[int, int, str], None] | None = None,
                   jobs: int = 1, tuning: TuningOptions | None = None
                   ) -> tuple[list[ReportFiles], Path]:
    """Report every script (an erroring script is recorded, the others go on).

    ``progress(i, n, name)`` is called as each design starts (one job) or finishes (several).
    """
    out = OutputDir(out_dir)
    paths = [str(p) for p in scripts]
    n = len(paths)
    done: list[ReportFiles] = []
    try:
        if jobs > 1 and n > 1:
            rendered = _parallel(paths, aircraft, condition, pdf, engine, progress, jobs,
                                 tuning)
            done = [_store(r, out) for r in rendered]
        else:
            for i, p in enumerate(paths, 1):
                if progress is not None:
                    progress(i, n, Path(p).stem)
                done.append(_store(render_script(p, aircraft, condition, pdf, engine, tuning),
                                   out))
        index = write_index(out, [f.entry for f in done if f.error])
    finally:
        out.save()
    cache.prune()
    return done, index


def _parallel(paths: list[str], aircraft: Any, condition: str | None, pdf: bool, engine: str,
              progress: Callable[[int, int, str], None] | None, jobs: int,
              tuning: TuningOptions | None) -> list[Rendered]:
    """Every design in a pool of ``jobs`` workers (:func:`fcsdesign.processes.map_apart`: a
    design whose worker dies gets that error, the others their reports). A WeasyPrint PDF is
    printed here, from its design's HTML as it comes back, while the workers draw the next
    designs: WeasyPrint is loaded (on the first PDF the report cache does not hold) and set up
    once, not in every worker (some 2.5 s of CPU per process). Where it does not load, the
    designs go back to the workers, once all have come back, for the matplotlib PDF
    (``engine="auto"``), or get the error (``engine="weasyprint"``)."""
    results: dict[int, Rendered] = {}
    n = len(paths)
    here = pdf and engine in ("auto", "weasyprint") and find_spec("weasyprint") is not None
    loaded: list[tuple[str | None, str | None]] = []
    finished = 0

    def weasyprint() -> tuple[str | None, str | None]:
        """(engine used, refusal), WeasyPrint loaded on the first PDF to print."""
        if not loaded:
            try:
                loaded.append((engine_used(engine), None))
            except ReportError as exc:
                loaded.append((None, str(exc)))
        return loaded[0]

    def render(indices: list[int], pdf_here: bool) -> list[int]:
        """Render the designs ``indices`` (their PDF printed here when ``pdf_here``) into
        ``results``; the ones whose PDF a worker must print after all."""
        nonlocal finished
        tasks = [(paths[i], aircraft, condition, pdf and not pdf_here, engine, tuning)
                 for i in indices]
        again = []
        for j, got in map_apart(render_script, tasks, jobs):
            i = indices[j]
            stem, shown = Path(paths[i]).stem, display_path(paths[i])
            if isinstance(got, BaseException):  # its worker died, or its result did not come
                msg = worker_failed(shown, got)  # back: the design's error
                got = Rendered(stem, IndexEntry(stem, "", "", "", "ERROR", msg, None, None),
                               None, None, None, msg)
            elif pdf_here and got.error is None:
                if (stored := cache.stored_pdf(got.html)) is not None:
                    got = _with_pdf(got, (stored, "weasyprint", None), shown)
                else:
                    used, refused = weasyprint()
                    if used == "matplotlib":
                        again.append(i)  # no WeasyPrint after all: a worker's fallback PDF
                        continue
                    got = _with_pdf(got, html_pdf(got.html) if refused is None else (
                        None, None, refused), shown)
            results[i] = got
            finished += 1
            if progress is not None:
                progress(finished, n, stem)
        return again

    if again := render(list(range(n)), here):
        render(again, False)
    return [results[i] for i in range(n)]


def html_pdf(html: str) -> tuple[bytes | None, str | None, str | None]:
    """(PDF bytes, engine, error) printed by WeasyPrint from a report's HTML."""
    try:
        return weasyprint_pdf(html), "weasyprint", None
    except KeyboardInterrupt:
        raise
    except Exception as exc:  # noqa: BLE001 - one PDF failing must not stop the others
        return None, None, message(exc)


def _with_pdf(r: Rendered, printed: tuple[bytes | None, str | None, str | None],
              shown: str) -> Rendered:
    data, used, error = printed
    if error is None:
        return dataclasses.replace(r, pdf=data, pdf_engine=used)
    msg = f"{shown}: report: {error}"
    return dataclasses.replace(r, entry=_as_error(r.entry, msg), html=None, error=msg)
