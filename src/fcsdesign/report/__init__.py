"""Design reports: a content model (:mod:`.model`) and two renderers (HTML, PDF).

``fcsdesign report`` writes ``reports/<design>/<design>.html`` and ``.pdf`` for each design
script and ``reports/index.html``; see ``docs/reports.md``.
"""

from fcsdesign.design.scripts import (
    ScriptError,
    ScriptOutcome,
    catalogue,
    load_script,
    run_script,
    run_scripts,
)
from fcsdesign.report.build import ReportFiles, report_scripts, write_index, write_report
from fcsdesign.report.html import IndexEntry, render_html, render_index
from fcsdesign.report.model import Report, Section
from fcsdesign.report.pdf import ReportError, render_pdf, weasyprint_available
from fcsdesign.report.sections import build_report
from fcsdesign.report.writer import OutputConflict, OutputDir

__all__ = [
    "IndexEntry",
    "OutputConflict",
    "OutputDir",
    "Report",
    "ReportError",
    "ReportFiles",
    "ScriptError",
    "ScriptOutcome",
    "Section",
    "build_report",
    "catalogue",
    "load_script",
    "render_html",
    "render_index",
    "render_pdf",
    "report_scripts",
    "run_script",
    "run_scripts",
    "weasyprint_available",
    "write_index",
    "write_report",
]
