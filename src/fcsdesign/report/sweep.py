"""The sweep section of a design report, and a sweep's standalone page and output folder.

:func:`sweep_section` turns a sweep Dataset (:func:`fcsdesign.sweep.sweep`) into a report
section: the counts, the summary table (every requirement row's pass fraction and its worst
point with the condition and the sampled parameters there), the points that could not be
evaluated with their reason, the Level map over the envelope as a table, and the figures of
:func:`fcsdesign.plotting.sweep.sweep_figures` (Level and margin carpets, pole cloud, margin
histograms). :func:`sweep_report` wraps it in a :class:`~fcsdesign.report.model.Report` for
the standalone HTML page; :func:`write_sweep_outputs` writes the Dataset (netCDF), the table
(CSV), the PNG figures and the page into an output folder (:class:`~fcsdesign.report.writer.
OutputDir`: atomic writes, never over a file fcsdesign did not write).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from fcsdesign.plotting.sweep import sweep_figures
from fcsdesign.report.html import render_html
from fcsdesign.report.model import Block, FigureBlock, Paragraph, Report, Section, Table, fmt
from fcsdesign.report.raster import close_figure, figure_png
from fcsdesign.report.writer import OutputDir
from fcsdesign.sweep.export import table
from fcsdesign.sweep.summary import SweepSummary, level_map, summarize

#: The files of a sweep output folder (``fcsdesign sweep --out DIR``).
NETCDF, CSV, HTML = "sweep.nc", "sweep.csv", "sweep.html"


def _point_text(point: dict[str, Any]) -> str:
    """The condition and, for a sample, its index and sampled parameters."""
    parts = [f"{point.get('aircraft', '')} {point.get('condition', '')}".strip()]
    if "sample" in point:
        parts.append(f"sample {point['sample']}")
        deltas = [(k[len("delta_"):], v) for k, v in point.items() if k.startswith("delta_")]
        parts += [f"Δ{k} = {fmt(v, 3)}" for k, v in deltas]
    return ", ".join(p for p in parts if p)


def summary_rows(summary: SweepSummary) -> tuple[tuple[str, ...], ...]:
    """The summary table: requirement, loop, points, pass fraction, worst value, its limit,
    the worst point."""
    rows = []
    for r in summary.rows:
        w = r.worst
        rows.append((r.requirement, r.loop or "—", str(r.present),
                     "—" if math.isnan(r.pass_fraction) else f"{100 * r.pass_fraction:.1f} %",
                     fmt(None if w is None else w.value), fmt(None if w is None else w.limit),
                     "—" if w is None else _point_text(w.point)))
    return tuple(rows)


def level_rows(ds: xr.Dataset) -> tuple[tuple[str, ...], tuple[tuple[str, ...], ...]]:
    """The Level map as a table: (header, rows); one row per altitude of a grid, one per
    condition otherwise ("—" where the condition has no Level: not evaluated)."""
    lm = level_map(ds)

    def cell(v: float) -> str:
        return "—" if not np.isfinite(v) else str(int(v))

    if "altitude_ft" in lm.dims:
        header = ("altitude [ft]", *(f"{s:g} kt" for s in ds["speed_kt"].values))
        rows = tuple((f"{a:g}", *(cell(v) for v in lm.sel(altitude_ft=a).values))
                     for a in ds["altitude_ft"].values)
        return header, rows
    header = ("aircraft", "condition", "altitude [ft]", "Mach [-]", "Level")
    rows = tuple((str(ds["aircraft"].values[k]), str(ds["condition"].values[k]),
                  fmt(float(ds["altitude_ft"].values[k])), fmt(float(ds["mach"].values[k])),
                  cell(float(lm.values[k]))) for k in range(lm.sizes["point"]))
    return header, rows


def sweep_section(ds: xr.Dataset, figures: bool = True, png: dict[str, bytes] | None = None
                  ) -> Section:
    """The "Envelope and robustness sweep" section of ``ds`` (see the module docstring).
    ``png``, when given, receives every figure as PNG bytes by name."""
    s = summarize(ds)
    blocks: list[Block] = []
    unc = ds.attrs.get("uncertainty")
    what = (f"{ds.attrs.get('conditions', '')} condition(s)"
            + (f" x {ds.sizes['sample']} {ds.attrs.get('samples_kind', 'sample')} samples of "
               f"the uncertainty model {unc!r} (seed {ds.attrs.get('seed')})"
               if "sample" in ds.dims else ""))
    blocks.append(Paragraph(
        f"{s.points} points ({what}): {s.passed} pass every requirement, {s.failed} fail, "
        f"{s.errors} could not be evaluated, {s.unstable} have an unstable closed loop.",
        "pass" if s.exit_code == 0 else "fail"))
    if ds.attrs.get("uncertainty_source"):
        blocks.append(Paragraph(f"Uncertainty source: {ds.attrs['uncertainty_source']}", "note"))
    blocks.append(Table(
        "Every requirement over the sweep: the fraction of the points that pass it, and its "
        "worst point (smallest normalised margin) with its parameters",
        ("requirement", "loop", "points", "pass", "worst value", "limit", "worst point"),
        summary_rows(s),
        tuple("pass" if r.present and r.passed == r.present else "fail" for r in s.rows),
        id="sweep_summary", wide=True))
    if s.reasons:
        blocks.append(Table(
            "Points that could not be evaluated, with the reason (kept, never dropped)",
            ("reason", "points", "first such point"),
            tuple((r, str(n), _point_text(p)) for r, n, p in s.reasons),
            tuple("fail" for _ in s.reasons), id="sweep_reasons"))
    header, rows = level_rows(ds)
    kind = level_map(ds).attrs.get("kind")
    blocks.append(Table(
        "Level map over the envelope: the worst MIL-F-8785C Level over the samples"
        + ("" if kind == "design" else " (bare airframe: the design has no flying-qualities "
           "rows)"), header, rows, id="sweep_levels"))
    if figures:
        for name, fig, caption in sweep_figures(ds):
            image = figure_png(fig)  # one drawing for the page and the standalone PNG file
            if png is not None:
                png[name] = image
            blocks.append(FigureBlock(f"sweep_{name}", caption, image, fig))
            close_figure(fig)
    return Section("sweep", "Envelope and robustness sweep", tuple(blocks))


def sweep_report(ds: xr.Dataset, figures: bool = True, png: dict[str, bytes] | None = None
                 ) -> Report:
    """A standalone report of a sweep (one section), for :func:`render_html`."""
    s = summarize(ds)
    section = sweep_section(ds, figures, png)
    cond = ds["condition"].values.ravel()
    where = str(cond[0]) if cond.size == 1 else f"{cond.size} conditions"
    ac = sorted({str(a) for a in ds["aircraft"].values.ravel() if str(a)})
    failures = tuple(f"{r.requirement}{' at ' + r.loop if r.loop else ''}: "
                     f"{r.present - r.passed} of {r.present} points fail"
                     for r in s.rows if r.passed < r.present)
    return Report(s.design, f"{ds.attrs.get('title') or s.design}: sweep", ", ".join(ac),
                  where, s.exit_code == 0, s.points, s.points - s.passed, (section,),
                  failures, counted="points pass every requirement")


def write_sweep_outputs(ds: xr.Dataset, out: str | Path, figures: bool = True) -> list[Path]:
    """Write ``sweep.nc``, ``sweep.csv``, the PNG figures and ``sweep.html`` into ``out``;
    refuse (before writing any) when one of them exists and fcsdesign did not write it."""
    d = OutputDir(out)
    png: dict[str, bytes] = {}
    page = render_html(sweep_report(ds, figures, png))
    files: dict[str, bytes | str] = {NETCDF: bytes(ds.to_netcdf(path=None, engine="scipy")),
                                     CSV: table(ds).to_csv(), HTML: page}
    files.update({f"{name.replace('@', '_at_')}.png": data for name, data in png.items()})
    written = d.write_all(files)
    d.save()
    return written


__all__ = ["CSV", "HTML", "NETCDF", "level_rows", "summary_rows", "sweep_report",
           "sweep_section", "write_sweep_outputs"]
