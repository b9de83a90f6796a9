"""Rich display in Jupyter: the HTML tables behind the results' ``_repr_html_``.

Each result class has a one-line ``_repr_html_`` calling a function here; every table of the
package is built in this one module, from the results' public attributes (duck-typed: this
module sits at the bottom of the layers and imports none of the results it shows). Numbers are
shown with their units; a Level cell is coloured as in the design reports (the colours of
``fcsdesign/report/templates/style.css``: Level 1 the report's pass green, Levels 2 and 3 its
warning amber, worse than Level 3 its failure red). The style is inline, so a table looks the
same in Jupyter, VS Code and an HTML export, and the output is well-formed XHTML with every
text escaped. The plain-text ``__str__`` of each result stays the terminal's view.
"""

from __future__ import annotations

import html
import math
from collections.abc import Iterable, Sequence
from typing import Any

#: The report's colours (report/templates/style.css; tests/unit/test_display.py keeps them equal).
PASS = "#1a7f37"
FAIL = "#c0392b"
MUTED = "#555"
RULE = "#d0d7de"
HEAD_BG = "#f6f8fa"
WARN_BG = "#fff6dc"
FAIL_BG = "#fdecea"

_TABLE = "border-collapse:collapse;margin:4px 0 8px;font-size:12.5px"
_CELL = f"border:1px solid {RULE};padding:2px 6px;text-align:left;vertical-align:top"
_HEAD = f"{_CELL};background:{HEAD_BG}"
_STYLES = {"pass": f"color:{PASS};font-weight:bold", "warn": f"background:{WARN_BG}",
           "fail": f"background:{FAIL_BG};color:{FAIL};font-weight:bold", "": "",
           "muted": f"color:{MUTED}"}
DASH = "\u2014"


def esc(text: object) -> str:
    """``text`` escaped for HTML (``&``, ``<``, ``>``, quotes).

    Parameters
    ----------
    text : object
        Anything; converted with ``str``.

    Returns
    -------
    str
        The escaped text.
    """
    return html.escape(str(text), quote=True)


def num(x: float | None, fmt: str = ".4g", unit: str = "") -> str:
    """A number as a table shows it: ``fmt`` digits and the unit, ``∞``, or a dash for None.

    Parameters
    ----------
    x : float or None
        The value (None or NaN: undefined).
    fmt : str
        Format specification of a finite value.
    unit : str
        Appended after a space when given.

    Returns
    -------
    str
        The text (not escaped).
    """
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return DASH
    if isinstance(x, float) and math.isinf(x):
        return "\u221e" if x > 0 else "\u2212\u221e"
    text = f"{x:{fmt}}".replace("-", "\u2212")
    return f"{text} {unit}" if unit else text


def cplx(e: complex) -> str:
    """An eigenvalue ``a ± bi`` (4 significant digits; a real one as a real number).

    Parameters
    ----------
    e : complex
        The eigenvalue [1/s].

    Returns
    -------
    str
        The text (not escaped).
    """
    if abs(e.imag) < 1e-9 * max(1.0, abs(e)):
        return num(e.real)
    return f"{num(e.real)} {'+' if e.imag > 0 else chr(0x2212)} {abs(e.imag):.4g}i"


def level_style(level: int | None, applies: bool = True) -> str:
    """The report's style of a Level: ``pass`` (1), ``warn`` (2, 3), ``fail`` (4), or none.

    Parameters
    ----------
    level : int or None
        1, 2, 3, 4 (worse than Level 3) or None (not evaluated).
    applies : bool
        False when the requirement does not apply (no colour).

    Returns
    -------
    str
        A style key of :func:`table` cells.
    """
    if not applies or level is None:
        return ""
    return "pass" if level == 1 else ("warn" if level <= 3 else "fail")


def level_text(level: int | None, applies: bool = True) -> str:
    """``1``, ``2``, ``3``, ``>3``, ``n/a`` (does not apply) or a dash (not evaluated).

    Parameters
    ----------
    level : int or None
        The Level attained.
    applies : bool
        False when the requirement does not apply.

    Returns
    -------
    str
        The cell text.
    """
    if not applies:
        return "n/a"
    if level is None:
        return DASH
    return ">3" if level > 3 else str(level)


Cell = str | tuple[str, str]  # text, or (text, style key)


def table(caption: str, header: Sequence[str], rows: Iterable[Sequence[Cell]],
          notes: Iterable[str] = ()) -> str:
    """An HTML table in the report's style.

    Parameters
    ----------
    caption : str
        Shown above the table (bold).
    header : sequence of str
        Column titles, units in brackets (``"ω_n [rad/s]"``).
    rows : iterable of sequences of cells
        Each cell is its text, or ``(text, style)`` with a style of :func:`level_style`
        (``"pass"``, ``"warn"``, ``"fail"``) or ``"muted"``.
    notes : iterable of str
        Lines printed under the table in the muted colour.

    Returns
    -------
    str
        ``<div>`` with the table and notes: well-formed XHTML, every text escaped.
    """
    out = [f'<div class="fcsdesign"><table style="{_TABLE}">',
           f'<caption style="text-align:left;font-weight:bold;padding:2px 0">{esc(caption)}'
           "</caption><thead><tr>"]
    out += [f'<th style="{_HEAD}">{esc(h)}</th>' for h in header]
    out.append("</tr></thead><tbody>")
    for row in rows:
        out.append("<tr>")
        for cell in row:
            text, style = cell if isinstance(cell, tuple) else (cell, "")
            extra = _STYLES.get(style, "")
            out.append(f'<td style="{_CELL}{";" + extra if extra else ""}">{esc(text)}</td>')
        out.append("</tr>")
    out.append("</tbody></table>")
    out += [f'<p style="color:{MUTED};font-size:11.5px;margin:2px 0">{esc(n)}</p>'
            for n in notes]
    out.append("</div>")
    return "".join(out)


# --------------------------------------------------------------------------- result tables


def mode_table_html(t: Any) -> str:
    """A :class:`~fcsdesign.ModeTable` as a table: one row per mode, units in the header.

    Parameters
    ----------
    t : ModeTable
        The modes (``t.modes``: name, eigenvalues, omega_n, zeta, period, t_half, t_double,
        n_half, time_constant, flags).

    Returns
    -------
    str
        The HTML; a mode with an eigenvalue in the right half plane has its row in the
        failure colour.
    """
    rows = []
    for m in t.modes:
        unstable = any(e.real > 0 for e in m.eigenvalues)
        eig = m.eigenvalues
        if len(eig) == 2 and abs(eig[0].imag) > 1e-9:
            ev = cplx(eig[0]).replace(" + ", " \u00b1 ").replace(" \u2212 ", " \u00b1 ")
        else:
            ev = ", ".join(cplx(e) for e in eig)
        cells = [m.name.replace("_", " "), ev, num(m.omega_n), num(m.zeta), num(m.period),
                 num(m.t_half), num(m.t_double), num(m.n_half), num(m.time_constant),
                 ", ".join(m.flags)]
        rows.append([(c, "fail") for c in cells] if unstable else cells)
    verdict = "stable" if t.stable else "unstable"
    return table(f"Modes ({len(t.eigenvalues)} eigenvalues, {verdict}; states "
                 f"{', '.join(t.states)})",
                 ("mode", "eigenvalue(s) [1/s]", "\u03c9_n [rad/s]", "\u03b6 [-]", "T [s]",
                  "t_half [s]", "t_double [s]", "N_half [cycles]", "\u03c4 [s]", "flags"), rows)


def loop_margins_html(m: Any) -> str:
    """A :class:`~fcsdesign.LoopMargins` as a table: verdicts, worst margins, every crossover.

    Parameters
    ----------
    m : LoopMargins
        The margins of one loop.

    Returns
    -------
    str
        The HTML; the closed-loop verdict is coloured (stable: pass, otherwise failure).
    """
    ok = "pass" if m.stable and m.agree else "fail"
    rows: list[list[Cell]] = [
        ["closed loop", (m.verdict, ok), f"eigenvalues: {m.eigenvalue_verdict.detail}; "
                                         f"Nyquist: {m.nyquist_verdict.detail}"],
        ["gain margin, increasing gain", num(m.gm_db, ".2f", "dB"),
         "" if m.gm_omega is None else f"at {num(m.gm_omega)} rad/s"],
        ["gain margin, decreasing gain", num(m.gm_low_db, ".2f", "dB"),
         "" if m.gm_low_omega is None else f"at {num(m.gm_low_omega)} rad/s"],
        ["phase margin", num(m.pm_deg, ".2f", "deg"),
         "" if m.pm_omega is None else f"at {num(m.pm_omega)} rad/s"],
        ["delay margin", num(m.delay_margin, ".4g", "s"), ""],
        ["disk margin (balanced)", num(m.disk.alpha, ".4f"),
         f"GM \u00b1{num(abs(m.disk.gm_db), '.2f', 'dB')}, PM "
         f"\u00b1{num(m.disk.pm_deg, '.2f', 'deg')}"],
    ]
    rows += [["gain crossover", num(g.pm_deg, ".2f", "deg"),
              f"at {num(g.omega)} rad/s; delay margin {num(g.delay_margin, '.4g', 's')}"]
             for g in m.gain_crossovers]
    rows += [["phase crossover", num(p.gm_db, ".2f", "dB"),
              f"at {num(p.omega)} rad/s ({p.kind} gain)"] for p in m.phase_crossovers]
    name = f" at {m.name}" if m.name else ""
    return table(f"Loop margins{name} (loop broken, u = \u2212y)", ("quantity", "value",
                                                                     "where / detail"),
                 rows, m.notes)


def step_metrics_html(s: Any) -> str:
    """A :class:`~fcsdesign.StepMetrics` as a table of metric, value and unit.

    Parameters
    ----------
    s : StepMetrics
        The metrics of one step response.

    Returns
    -------
    str
        The HTML; the status is coloured (settled: pass, unstable: failure, otherwise
        warning).
    """
    style = {"settled": "pass", "unstable": "fail"}.get(s.status, "warn")
    rows: list[list[Cell]] = [
        ["status", (s.status, style), ""],
        ["steady state y_ss", num(s.steady_state), "output unit"],
        ["rise time (10-90 %)", num(s.rise_time), "s"],
        [f"settling time ({100 * s.band:g} % band)", num(s.settling_time), "s"],
        ["overshoot", num(s.overshoot_pct, ".2f"), "% of |y_ss|"],
        ["undershoot", num(s.undershoot_pct, ".2f"), "% of |y_ss|"],
        ["peak", num(s.peak), "output unit"],
        ["peak time", num(s.peak_time), "s"],
        ["final value (end of window)", num(s.y_end), "output unit"],
        ["window", num(s.t_end), "s"],
    ]
    if s.growth_rate is not None:
        rows.append(["growth rate", num(s.growth_rate), "1/s"])
    return table("Step-response metrics", ("metric", "value", "unit"), rows, s.notes)


def hq_evaluation_html(ev: Any) -> str:
    """A :class:`~fcsdesign.HQEvaluation` as the reports' compliance table, Levels coloured.

    Parameters
    ----------
    ev : HQEvaluation
        The MIL-F-8785C evaluation of one condition.

    Returns
    -------
    str
        The HTML: one row per requirement (id, clause, mode, value with unit, Level,
        Level-1 bound, note).
    """
    rows = []
    for c in ev.checks:
        value = DASH if c.value is None else num(c.value, ".4g", c.units)
        bound = c.bound_text(1) if c.applies else DASH
        rows.append([c.id, c.clause, c.mode or DASH, value,
                     (level_text(c.level, c.applies), level_style(c.level, c.applies)),
                     bound if bound != "-" else DASH, c.note or ""])
    loop = "closed" if ev.closed_loop else "open"
    overall = level_text(ev.level)
    phase = f", phase {ev.phase}" if ev.phase else ""
    return table(f"MIL-F-8785C: {ev.aircraft}, {ev.condition} ({loop} loop), Class "
                 f"{ev.mil_class}, Category {ev.category}{phase}: Level {overall} "
                 "(worst applicable)",
                 ("requirement", "clause", "mode", "value", "Level", "Level-1 bound", "note"),
                 rows, ev.notes)


def design_result_html(r: Any) -> str:
    """A :class:`~fcsdesign.design.DesignResult`: verdict, gains, margins and every check.

    Parameters
    ----------
    r : DesignResult
        An evaluated design.

    Returns
    -------
    str
        The HTML of three tables (gains, margins at every loop break, requirement checks,
        each PASS/FAIL coloured as in the reports).
    """
    d = r.design
    verdict = ("PASS: all requirements met" if r.passed else
               f"FAIL: {len(r.failures)} requirement(s) failed")
    head = (f'<p style="margin:4px 0"><b>{esc(d.title)}</b> '
            f"{esc(DASH)} {esc(d.aircraft.name)}, condition {esc(d.condition)} "
            f'<span style="color:#fff;background:{PASS if r.passed else FAIL};'
            f'padding:1px 6px;border-radius:3px;font-weight:bold">{esc(verdict)}</span></p>'
            f'<p style="color:{MUTED};margin:2px 0">method: {esc(d.method)}</p>')
    gains = table("Gains", ("gain", "value"), [[k, num(v)] for k, v in d.gains.items()])
    margins = table("Margins at each loop break (GM both ways, |PM|)",
                    ("loop", "GM [dB]", "|PM| [deg]", "disk margin \u03b1"),
                    [[m["loop"], num(m["gm_db"], ".2f"), num(m["pm_deg"], ".2f"),
                      num(m["disk_alpha"], ".3f")] for m in r.margin_rows()])
    checks = table("Requirements", ("requirement", "loop", "value", "limit", "result",
                                    "message"),
                   [[c.requirement, c.loop or DASH, num(c.value), num(c.limit),
                     ("PASS", "pass") if c.passed else ("FAIL", "fail"), c.message]
                    for c in r.checks], d.notes)
    return f'<div class="fcsdesign">{head}{gains}{margins}{checks}</div>'
