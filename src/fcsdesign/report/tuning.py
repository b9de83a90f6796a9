"""The tuning section of a design report: how the gains were found, the HQ window at every
condition the gains were tuned for, the tuning history and, for a schedule, the gains
against the scheduling variable (figures from :mod:`fcsdesign.plotting.tuning`).

The current condition's window is drawn from the requirement rows just evaluated; the other
conditions of a joint tuning from the margins the tuner recorded in the gains file
(:meth:`fcsdesign.tuning.tuner.TuneResult.record`), labelled "at tuning".
"""

from __future__ import annotations

from functools import partial
from typing import Any

from fcsdesign.design.evaluate import DesignResult
from fcsdesign.plotting.tuning import plot_hq_window, plot_schedule, plot_tuning_history
from fcsdesign.report import cache
from fcsdesign.report.model import Block, Paragraph, Section, Table, fmt
from fcsdesign.tuning.stored import schedule_variable
from fcsdesign.tuning.tuner import row_label

#: Units of the scheduling variables (:data:`fcsdesign.tuning.stored.VARIABLES`).
VARIABLE_UNITS = {"dynamic_pressure": "Pa", "mach": "-", "altitude": "m", "V": "m/s"}


def _level(row: Any) -> int | None:
    if row.requirement.startswith("MIL-F-8785C") and row.value is not None:
        return int(row.value)
    return None


def window_rows(result: DesignResult) -> list[tuple[str, float | None, bool, int | None]]:
    """The HQ-window rows of the evaluated design: (label, normalised margin, passed, Level)."""
    return [(row_label(c), c.margin, c.passed, _level(c)) for c in result.checks]


def tuning_section(result: DesignResult, figures: bool = True) -> Section:
    """The "Tuning" section (see the module docstring)."""
    d = result.design
    t = d.tuning
    blocks: list[Block] = []
    if t is None:
        return Section("tuning", "Tuning", (Paragraph(
            "The design gives its gains directly; it was not tuned.", "note"),))
    blocks.append(Paragraph("How the gains were found: " + t.method))
    units = getattr(t, "units", {}) or {}
    blocks.append(Table("Chosen gains", ("gain", "value", "unit"),
                        tuple((k, f"{v:.6g}", units.get(k, "—")) for k, v in d.gains.items()),
                        id="tuned_gains"))
    record = dict(getattr(t, "record", {}) or {})
    if record.get("worst_margin") is not None:
        blocks.append(Paragraph(
            f"Tuner record: {record.get('evaluations', '—')} evaluations (seed "
            f"{record.get('seed', '—')}), worst normalised margin at the chosen gains "
            f"{fmt(record['worst_margin'])} (0 is the Level 1 / requirement boundary)."))
    if not figures:
        return Section("tuning", "Tuning", tuple(blocks))
    windows = {f"{d.condition} (evaluated)": window_rows(result)}
    for cond, margins in (record.get("margins") or {}).items():
        if cond == d.condition:
            continue
        windows[f"{cond} (at tuning)"] = [(k, m, m is not None and m >= 0.0, None)
                                          for k, m in margins.items()]
    fig = partial(plot_hq_window, windows, title=f"{d.title}: HQ window — every "
                                                 "requirement's normalised margin")
    blocks.append(cache.figure_block(
        "hq_window", "HQ window (CONDUIT, Tischler et al. 2017 §6.3): each hard requirement as "
        "a bar of its normalised margin, 0 on the Level 1 (or pass) boundary and positive "
        "inside, at every condition the gains were tuned for; flying-qualities rows coloured "
        "by the Level they attain", fig))
    hist = record.get("history") or {}
    if hist.get("worst"):
        fig = partial(plot_tuning_history, hist["worst"], hist.get("objective") or [],
                      title=f"{d.title}: tuning history")
        blocks.append(cache.figure_block(
            "tuning_history", "Tuning history: the worst normalised margin of every "
            "evaluation (phase 1 drives it above 0) and the soft objective of the feasible "
            "ones (phase 2 lowers it)", fig))
    s = getattr(t, "schedule", None)
    if s is not None:
        fig = partial(plot_schedule, s.variable, VARIABLE_UNITS.get(s.variable, ""), s.at,
                      s.gains, units, current=schedule_variable(d.plant, s.variable),
                      title=f"{d.title}: gain schedule on {s.variable}")
        blocks.append(cache.figure_block(
            "gain_schedule", f"The gains against {s.variable}: the tuned points and the "
            "linear interpolation between them (held at the end values outside)",
            fig))
    return Section("tuning", "Tuning", tuple(blocks))


__all__ = ["tuning_section", "window_rows"]
