"""Report content drawn by other layers: the design figures and the flying qualities.

The figures are the :class:`~fcsdesign.plotting.design.DesignFigure` objects of
:func:`fcsdesign.plotting.design.design_figures`, grouped and captioned by their metadata and
rasterised once to PNG, or taken from the report cache (:mod:`fcsdesign.report.cache`). The
flying-qualities section shows the open- and closed-loop MIL-F-8785C evaluations the design's
evaluation holds
(:attr:`~fcsdesign.design.DesignResult.open_loop_flying_qualities`,
:attr:`~fcsdesign.design.DesignResult.flying_qualities`), with the charts of
:mod:`fcsdesign.plotting.hq`; when either cannot be evaluated, the section says why instead of
failing the report.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any

from fcsdesign.conventions import airframe_axis
from fcsdesign.design.evaluate import DesignResult
from fcsdesign.plotting import hq
from fcsdesign.plotting.design import design_figures
from fcsdesign.report import cache
from fcsdesign.report.model import Block, FigureBlock, Paragraph, Section, Table, fmt
from fcsdesign.report.raster import close_figure


def design_figure_blocks(result: DesignResult) -> dict[str, tuple[FigureBlock, ...]]:
    """The design's figures grouped by report section (``root_locus``, ``frequency``,
    ``time``)."""
    groups: dict[str, list[FigureBlock]] = {"root_locus": [], "frequency": [], "time": []}
    for f in design_figures(result):
        block = cache.figure_block(f.name, f.caption, f.figure)
        groups.setdefault(f.section, []).append(block)
    return {k: tuple(v) for k, v in groups.items()}


# --------------------------------------------------------------------------- flying qualities


def _level(c: Any) -> str:
    if c is None:
        return "—"
    if not c.applies:
        return "n/a"
    if c.level is None:
        return "—"
    return ">3" if c.level > 3 else str(c.level)


def _bound(c: Any) -> str:
    text = c.bound_text(1) if c.applies else ""
    return text if text and text != "-" else "—"


def _value(c: Any) -> str:
    if c is None or c.value is None:
        return "—"
    return fmt(c.value, unit=c.units)


def evaluate_flying_qualities(result: DesignResult) -> tuple[Any, Any, list[str]]:
    """(open-loop, closed-loop HQEvaluation or None, notes): what the evaluation holds, with a
    note for what could not be evaluated."""
    try:
        open_loop = result.open_loop_flying_qualities
    except Exception as exc:  # noqa: BLE001 - a report degrades with a note, it does not crash
        return None, None, [f"open-loop flying qualities not evaluated: {exc}"]
    notes: list[str] = []
    closed = None
    if airframe_axis(result.design.plant) is None:
        notes.append("closed loop not judged: the plant's states are not airframe states")
    else:
        try:
            closed = result.flying_qualities
        except Exception as exc:  # noqa: BLE001 - a report degrades with a note
            notes.append(f"closed-loop flying qualities not evaluated: {exc}")
    return open_loop, closed, notes


def flying_qualities_section(result: DesignResult,
                             figures: bool = True) -> tuple[Section, tuple[FigureBlock, ...]]:
    """The MIL-F-8785C compliance section and its charts."""
    d = result.design
    title = (f"Flying qualities: MIL-F-8785C compliance (Class {d.aircraft.mil_class}, "
             f"Category {d.aircraft.category})")
    ol, cl, notes = evaluate_flying_qualities(result)
    if ol is None:
        return Section("flying_qualities", title,
                       tuple(Paragraph(n, "note") for n in notes)), ()
    cl_by_id = {c.id: c for c in cl.checks} if cl is not None else {}
    rows, status = [], []
    for c in ol.checks:
        k = cl_by_id.get(c.id)
        judged = k if k is not None else c
        rows.append((c.id, c.clause, c.mode or "—", _value(c), _level(c), _value(k), _level(k),
                     _bound(judged), judged.note or "—"))
        lv = judged.level if judged.applies else None
        status.append("" if lv is None else ("pass" if lv == 1 else "warn"))
    lv_text = {None: "—", 4: "worse than 3"}
    blocks: list[Block] = [
        Paragraph(f"Level of the condition: open loop {lv_text.get(ol.level, ol.level)}"
                  + (f", closed loop {lv_text.get(cl.level, cl.level)}" if cl is not None
                     else "") + " (worst over the applicable requirements; Level 1 is "
                  "satisfactory)."),
        Table("MIL-F-8785C requirements: bare airframe (open loop) and augmented airplane "
              "(closed loop)", ("requirement", "clause", "mode", "open-loop value", "Level",
                                "closed-loop value", "Level", "Level-1 bound", "note"),
              tuple(rows), tuple(status), id="compliance", wide=True),
    ]
    blocks += [Paragraph(n, "note") for n in (*notes, *ol.notes)]
    blocks += _equivalent_blocks(result)
    if cl is not None:
        blocks += [Paragraph(f"closed loop: {n}", "note") for n in cl.notes if n not in ol.notes]
    charts = _hq_charts(result, ol, cl, blocks) if figures else ()
    return Section("flying_qualities", title, tuple(blocks)), charts


def _equivalent_blocks(result: DesignResult) -> list[Block]:
    """The equivalent systems matched to the pilot input (§3.1.12), with their warnings."""
    d = result.design
    try:
        fits = result.closed_loop.equivalent_systems
    except Exception as exc:  # noqa: BLE001 - a report degrades with a note
        return [Paragraph(f"equivalent system on {d.pilot_input} not matched: {exc}", "note")]
    out: list[Block] = []
    for fit, warnings in fits:
        out.append(Paragraph(f"equivalent system (§3.1.12) on the pilot input "
                             f"{d.pilot_input}: {fit}", "note"))
        out += [Paragraph(f"equivalent system: {w}", "note") for w in warnings]
    return out


def _hq_charts(result: DesignResult, ol: Any, cl: Any, blocks: list[Block]
               ) -> tuple[FigureBlock, ...]:
    pts = [p for p in (ol, cl) if p is not None]
    axis = airframe_axis(result.design.plant)
    makers = [("hq_short_period", "Short-period frequency against n/α with the Level regions "
               "(§3.2.2.1.1); hollow: open loop, filled: closed loop", hq.short_period_chart)]
    lateral = [("hq_dutch_roll", "Dutch-roll damping against frequency with the Table VI "
                "boundaries (§3.3.1.1)", hq.dutch_roll_chart),
               ("hq_roll_spiral", "Roll-mode time constant (Table VII) and spiral (Table VIII) "
                "against their limits", hq.roll_spiral_chart)]
    makers = lateral + makers if axis == "lateral" else makers + lateral
    out = []
    for name, caption, chart_of in makers:
        try:
            chart = chart_of(pts)
            png = hq_png(chart)
        except Exception as exc:  # noqa: BLE001 - one chart failing must not sink the report
            blocks.append(Paragraph(f"chart {name} not drawn: {exc}", "note"))
            continue
        out.append(FigureBlock(name, caption, png, chart.figure))
    return tuple(out)


@lru_cache(maxsize=32)
def hq_png(chart: hq.HQChart) -> bytes:
    """The PNG of a flying-qualities chart, looked up once per process for equal charts: the
    bare airframe's charts recur in every report of an airplane's condition (the short
    period in each lateral design's, the lateral charts in each longitudinal design's)."""
    return cache.png(chart.figure)


def release_figures(sections: tuple[Section, ...]) -> None:
    """Free the matplotlib figures held by a report's figure blocks."""
    for s in sections:
        for b in s.blocks:
            if isinstance(b, FigureBlock) and b.figure is not None and not callable(b.figure):
                close_figure(b.figure)
