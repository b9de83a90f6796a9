"""The sections of a design report, built from one evaluated design (a pure view).

Every number shown comes from the :class:`~fcsdesign.design.DesignResult` — the requirement
rows, the margins at each loop break, the open- and closed-loop modes and flying-qualities
evaluations, the figures drawn from the broken loops — each computed once by the evaluation.
"""

from __future__ import annotations

import math
import platform
from collections.abc import Sequence
from importlib import metadata
from pathlib import Path
from typing import Any

from fcsdesign.aircraft.atmosphere import speed_of_sound
from fcsdesign.design.evaluate import DesignResult
from fcsdesign.report.content import design_figure_blocks, flying_qualities_section
from fcsdesign.report.model import (
    Block,
    FigureBlock,
    Paragraph,
    Report,
    Section,
    Table,
    _note_blocks,
    display_path,
    fmt,
    fmt_fixed,
    one_line_tf,
    sha256_file,
)
from fcsdesign.report.tuning import tuning_section
from fcsdesign.version import __version__

#: Distributions whose versions are recorded in the provenance section.
DEPENDENCIES = ("numpy", "scipy", "control", "slycot", "cvxpy", "osqp", "matplotlib",
                "pyyaml", "jinja2", "weasyprint")


def _complex(z: complex) -> str:
    if abs(z.imag) < 1e-12:
        return f"{z.real:.4g}"
    return f"{z.real:.4g} {'+' if z.imag >= 0 else '−'} {abs(z.imag):.4g}j"


def _mach(c: Any) -> str:
    """The file's Mach number, else V over the ISA speed of sound at the altitude."""
    if c.mach is not None:
        return fmt(c.mach)
    try:
        return f"{fmt(c.V / speed_of_sound(c.altitude))} (V / ISA speed of sound)"
    except ValueError:
        return "—"


def _deg(x: float | None) -> str:
    return "—" if x is None else f"{math.degrees(x):.4g}"


def _summary_section(result: DesignResult) -> Section:
    d = result.design
    blocks: list[Block] = []
    n = len(result.checks)
    if result.passed:
        blocks.append(Paragraph(f"PASS — all {n} requirements met.", "pass"))
    else:
        blocks.append(Paragraph(f"FAIL — {len(result.failures)} of {n} requirements failed.",
                                "fail"))
    rows, status = [], []
    for c in result.checks:
        rows.append((c.requirement, c.loop or "—", fmt(c.value), fmt(c.limit),
                     "PASS" if c.passed else "FAIL", c.message, c.source or "—"))
        status.append("pass" if c.passed else "fail")
    blocks.append(Table("Requirement checks", ("requirement", "loop", "value", "limit",
                                               "result", "check", "source"),
                        tuple(rows), tuple(status), id="checks", wide=True))
    blocks += _note_blocks(d.notes)
    return Section("summary", "Requirement summary", tuple(blocks))


def _aircraft_section(result: DesignResult) -> Section:
    d = result.design
    ac = d.aircraft
    c = ac.condition(d.condition)
    g = c.geometry if c.given("geometry") else None  # a published plant may give none
    i = c.inertia if c.given("inertia") else None
    rows = [
        ("aircraft", ac.name, ""),
        ("MIL-F-8785C class / category", f"{ac.mil_class} / {ac.category}", ""),
        ("data file", display_path(ac.path) if ac.path else "—", ""),
        ("data file SHA-256", ac.sha256 or "—", ""),
        ("source", ac.source or "—", ""),
        ("condition", c.name, ""),
        ("altitude h", fmt(c.altitude if c.given("altitude") else None), "m"),
        ("true airspeed V", fmt(c.V), "m/s"),
        ("Mach number", _mach(c), ""),
        ("air density ρ", fmt(c.rho), "kg/m³"),
        ("reference attitude θ0", _deg(c.theta0), "deg"),
        ("trim angle of attack α0", _deg(c.alpha0), "deg"),
        ("axes", c.axes, ""),
        ("mass m", fmt(c.mass if c.given("mass") else None), "kg"),
        ("S, b, c̄", f"{fmt(g.S)}, {fmt(g.b)}, {fmt(g.cbar)}" if g else "—", "m², m, m"),
        ("Ix, Iy, Iz, Ixz", f"{fmt(i.Ix)}, {fmt(i.Iy)}, {fmt(i.Iz)}, {fmt(i.Ixz)}" if i else "—",
         "kg m²"),
        ("CL", fmt(c.CL), ""),
    ]
    blocks: list[Block] = [Table("Aircraft and flight condition", ("quantity", "value", "unit"),
                                 tuple(rows), id="aircraft")]
    if c.sources:
        blocks.append(Table("Data provenance (per item of the data file)",
                            ("item", "source"), tuple((k, v) for k, v in c.sources.items()),
                            id="sources"))
    if c.derived:
        blocks.append(Paragraph("Values derived on load (not printed in the source): "
                                + ", ".join(c.derived) + ".", "note"))
    if c.provenance:
        blocks.append(Table("Further provenance", ("item", "value"),
                            tuple((k, str(v)) for k, v in c.provenance.items())))
    return Section("aircraft", "Aircraft and condition", tuple(blocks))


def _mode_rows(table) -> tuple[tuple[str, ...], ...]:
    rows = []
    for m in table.modes:
        ev = ", ".join(_complex(e) for e in m.eigenvalues[:2])
        if len(m.eigenvalues) == 2 and abs(m.eigenvalues[0].imag) > 1e-12:
            ev = _complex(m.eigenvalues[0]).replace("+", "±")
        rows.append((m.name, ev, fmt(m.omega_n), fmt(m.zeta), fmt(m.period), fmt(m.t_half),
                     fmt(m.t_double), fmt(m.time_constant), ", ".join(m.flags) or "—"))
    return tuple(rows)


_MODE_HEADER = ("mode", "eigenvalue(s) [1/s]", "ωn [rad/s]", "ζ", "period [s]", "t½ [s]",
                "t2 [s]", "τ [s]", "flags")


def _modes_section(result: DesignResult) -> Section:
    blocks: list[Block] = []
    try:
        blocks.append(Table("Open-loop modes of the plant", _MODE_HEADER,
                            _mode_rows(result.open_loop_modes), id="modes_open", wide=True))
    except Exception as exc:  # noqa: BLE001 - a report degrades, it does not crash
        blocks.append(Paragraph(f"Open-loop modes not identified: {exc}", "note"))
    blocks.append(Table("Closed-loop modes", _MODE_HEADER,
                        _mode_rows(result.closed_loop_modes), id="modes_closed", wide=True))
    return Section("modes", "Open-loop and closed-loop modes", tuple(blocks))


def _structure_section(result: DesignResult) -> Section:
    d = result.design
    arch = d.architecture
    blocks: list[Block] = []
    if arch.description:
        blocks.append(Paragraph(arch.description))
    blocks.append(Paragraph(f"Architecture {arch.name}: external inputs "
                            f"{', '.join(arch.inputs)}; outputs {', '.join(arch.outputs)}."))
    rows = tuple((r["block"], r["inputs"], r["outputs"], one_line_tf(r["transfer_function"]))
                 for r in arch.block_table())
    blocks.append(Table("Blocks and signals (signals connect by name)",
                        ("block", "inputs", "outputs", "transfer function"), rows,
                        id="blocks", wide=True))
    blocks.append(Table("Loop-break points", ("signal", "description"),
                        tuple((b.signal, b.description) for b in arch.loop_breaks),
                        id="loop_breaks"))
    if d.tuning is None:  # a tuned design's gains and method are in the tuning section
        blocks.append(Table("Gains", ("gain", "value"),
                            tuple((k, f"{v:.6g}") for k, v in d.gains.items()), id="gains"))
        blocks.append(Paragraph("Design method: " + d.method))
    else:
        blocks.append(Paragraph("Gains and design method: the tuning section (the table "
                                "\"Chosen gains\", with their units, and how they were "
                                "found)."))
    return Section("structure", "Controller structure, gains and design method", tuple(blocks))


def _margins_section(result: DesignResult) -> Section:
    blocks: list[Block] = []
    lset = result.margins
    if lset is None or not lset.loops:
        return Section("margins", "Stability margins at every loop break",
                       (Paragraph("The architecture declares no loop-break points.", "note"),))
    rows, status, details = [], [], []
    failed_loops = {c.loop for c in result.failures if c.loop}
    by_name = {r["loop"]: r for r in result.margin_rows()}
    for m in lset.loops:
        r = by_name[m.name]
        rows.append((m.name, fmt_fixed(r["gm_db"]), fmt_fixed(r["pm_deg"]),
                     fmt_fixed(r["disk_alpha"], 3), m.verdict))
        status.append("fail" if m.name in failed_loops else "pass")
        details.append((m.name, fmt_fixed(m.gm_db), fmt(m.gm_omega),
                        fmt_fixed(m.gm_low_db), fmt(m.gm_low_omega),
                        fmt_fixed(m.pm_deg), fmt(m.pm_omega), fmt(m.delay_margin),
                        f"±{fmt_fixed(m.disk.gm_db)}", f"±{fmt_fixed(m.disk.pm_deg)}",
                        str(m.open_loop_rhp_poles)))
    blocks.append(Table("Loop-at-a-time margins (GM: the worse of the increasing- and "
                        "decreasing-gain margins)",
                        ("loop", "GM [dB]", "PM [deg]", "disk α", "closed loop"),
                        tuple(rows), tuple(status), id="margins"))
    blocks.append(Table("Margin details (crossover frequencies in rad/s)",
                        ("loop", "GM up [dB]", "at ω", "GM down [dB]", "at ω", "PM [deg]",
                         "at ω", "delay margin [s]", "disk GM [dB]", "disk PM [deg]",
                         "open-loop RHP poles"), tuple(details), id="margin_details",
                        wide=True))
    if lset.multiloop is not None:
        ml = lset.multiloop
        blocks.append(Paragraph(
            f"Simultaneous (multiloop) disk margin at {', '.join(ml.signals)}: α = "
            f"{fmt_fixed(ml.alpha, 3)} at {fmt(ml.omega)} rad/s, i.e. GM ±{fmt_fixed(ml.gm_db)} "
            f"dB and PM ±{fmt_fixed(ml.pm_deg)} deg together ({ml.method})."))
    for m in lset.loops:
        for n in m.notes:
            blocks.append(Paragraph(f"loop {m.name}: {n}", "note"))
    blocks.append(Paragraph(
        "GM up 'inf' or GM down '-inf': no phase crossover on that side (the gain may grow, or "
        "fall to zero, without instability); PM 'inf': no gain crossover. The first table's "
        "PM is the size of the worst crossover's phase margin; the details give it signed "
        "(negative: a phase lead of that size destabilises the loop, as between the "
        "crossovers around a lightly damped mode). The delay margin is the smallest over all "
        "gain crossovers, which need not be the worst-PM one.", "note"))
    return Section("margins", "Stability margins at every loop break", tuple(blocks))


def _figure_section(sid: str, title: str, figs: Sequence[FigureBlock], empty: str) -> Section:
    blocks: tuple[Block, ...] = tuple(figs) or (Paragraph(empty, "note"),)
    return Section(sid, title, blocks)


def _provenance_section(result: DesignResult, script: str | None,
                        script_sha: str | None) -> Section:
    rows = [("fcsdesign", __version__), ("python", platform.python_version())]
    for dist in DEPENDENCIES:
        try:
            rows.append((dist, metadata.version(dist)))
        except metadata.PackageNotFoundError:
            rows.append((dist, "not installed"))
    files = []
    if script:
        files.append(("design script", script, script_sha or "—"))
    ac = result.design.aircraft
    files.append(("aircraft data", display_path(ac.path) if ac.path else "—", ac.sha256 or "—"))
    return Section("provenance", "Provenance", (
        Table("Software versions", ("package", "version"), tuple(rows), id="versions"),
        Table("Input files", ("role", "path", "SHA-256"), tuple(files), id="inputs"),
        Paragraph("The report body holds no date or host name: the same inputs and versions "
                  "give the same report.", "note"),
    ))


# --------------------------------------------------------------------------- build


def build_report(result: DesignResult, script: str | Path | None = None,
                 figures: bool = True, sweep: Any = None) -> Report:
    """The report of one evaluated design (``script``: the path of its design script);
    with ``sweep`` (an :func:`fcsdesign.sweep.sweep` Dataset of the design) it also shows
    the envelope and robustness sweep (:func:`fcsdesign.report.sweep.sweep_section`).

    The script is shown relative to the working directory (its file name when outside it),
    so the report does not depend on where the repository was cloned.
    """
    d = result.design
    script_txt = display_path(script) if script else None
    script_sha = sha256_file(script) if script else None
    figs = design_figure_blocks(result) if figures else {}
    fq_section, fq_figs = flying_qualities_section(result, figures=figures)
    sections = (
        _summary_section(result),
        _aircraft_section(result),
        _modes_section(result),
        fq_section,
        _structure_section(result),
        tuning_section(result, figures=figures),
        _margins_section(result),
        _figure_section("root_locus", "Root locus", figs.get("root_locus", ()),
                        "The design names no root-locus loop."),
        _figure_section("frequency", "Frequency responses at each loop break: Bode, Nyquist, "
                        "Nichols", figs.get("frequency", ()), "No loop-break points."),
        _figure_section("time", "Time responses", figs.get("time", ()),
                        "The design has no demonstration manoeuvres."),
        _figure_section("hq_charts", "MIL-F-8785C charts", fq_figs,
                        "No flying-qualities chart for this design."),
        *(() if sweep is None else (_sweep_section(sweep, figures),)),
        _provenance_section(result, script_txt, script_sha),
    )
    failures = tuple(f"{d.name}: {c.loop + ': ' if c.loop else ''}{c.requirement}: {c.message}"
                     for c in result.failures)
    return Report(d.name, d.title, d.aircraft.name, d.condition, result.passed,
                  len(result.checks), len(result.failures), sections, failures)


def _sweep_section(sweep: Any, figures: bool) -> Section:
    """The sweep section (imported here: xarray is loaded only for a report with a sweep)."""
    from fcsdesign.report.sweep import sweep_section

    return sweep_section(sweep, figures=figures)
