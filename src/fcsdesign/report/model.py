"""The content model of a design report: sections of small data objects.

A :class:`Report` is an ordered tuple of :class:`Section` objects, each holding
:class:`Paragraph`, :class:`Table` and :class:`FigureBlock` items whose cells are already
formatted strings (:func:`fcsdesign.report.build.build_report` makes one from an evaluated
design). Both renderers (HTML and PDF) read the same model, so they show the same content;
nothing time-dependent (dates, host names, absolute paths) enters it, so the same inputs give
the same report.
"""

from __future__ import annotations

import base64
import hashlib
import math
import struct
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from fcsdesign.design.scripts import display_path  # noqa: F401  (re-exported)
from fcsdesign.plotting.style import drawn

# --------------------------------------------------------------------------- content blocks


@dataclass(frozen=True)
class Paragraph:
    """A paragraph of plain text (escaped by the renderer)."""

    text: str
    kind: str = "text"  # "text" | "note" | "pass" | "fail" | "code"


@dataclass(frozen=True)
class Table:
    """A table of formatted cells; ``status`` marks rows "pass"/"fail"/"" for colouring."""

    caption: str
    header: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]
    status: tuple[str, ...] = ()
    notes: tuple[str, ...] = ()
    id: str = ""
    wide: bool = False  # many columns: the PDF renderer uses a smaller font


#: The ``data:`` URI scheme of an embedded figure (:attr:`FigureBlock.src`).
PNG_URI = "data:image/png;base64,"


@dataclass(frozen=True)
class FigureBlock:
    """A figure: its caption, its deterministic PNG image
    (:func:`fcsdesign.report.raster.figure_png`) and the matplotlib Figure, or a callable that
    draws it anew (a chart whose PNG several reports share: :meth:`vector_figure`)."""

    name: str
    caption: str
    png: bytes
    figure: Any = field(default=None, compare=False, repr=False)

    def vector_figure(self) -> Any:
        """The matplotlib Figure (drawn anew where ``figure`` is a callable), or None."""
        return drawn(self.figure)

    @property
    def src(self) -> str:
        """The image as a ``data:`` URI for a self-contained HTML page."""
        return PNG_URI + base64.b64encode(self.png).decode("ascii")

    @property
    def size(self) -> tuple[int, int]:
        """(width, height) of the image in pixels, read from its PNG header."""
        return struct.unpack(">II", self.png[16:24])


Block = Paragraph | Table | FigureBlock


@dataclass(frozen=True)
class Section:
    """A titled section of the report."""

    id: str
    title: str
    blocks: tuple[Block, ...]


@dataclass(frozen=True)
class Report:
    """One design report: identity, verdict and sections (see module docstring)."""

    name: str
    title: str
    aircraft: str
    condition: str
    passed: bool
    n_checks: int
    n_failed: int
    sections: tuple[Section, ...]
    failures: tuple[str, ...] = ()
    counted: str = "requirements met"  # what n_checks counts (a sweep: "points pass")

    @property
    def verdict(self) -> str:
        """"PASS" or "FAIL"."""
        return "PASS" if self.passed else "FAIL"

    @property
    def summary(self) -> str:
        """One line: verdict and counts."""
        return (f"{self.verdict}: {self.n_checks - self.n_failed}/{self.n_checks} "
                f"{self.counted}")

    def section(self, id: str) -> Section:
        """The section with this id."""
        for s in self.sections:
            if s.id == id:
                return s
        raise KeyError(f"no report section {id!r}; sections are {[s.id for s in self.sections]}")


# --------------------------------------------------------------------------- formatting


def fmt(x: float | None, digits: int = 4, unit: str = "") -> str:
    """A number for a table cell: 4 significant digits, "inf", "-inf", or an em dash."""
    if x is None:
        return "—"
    x = float(x)
    if math.isnan(x):
        return "—"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    s = f"{x:.0f}" if 1e4 <= abs(x) < 1e6 else f"{x:.{digits}g}"
    return f"{s} {unit}".rstrip()


def fmt_fixed(x: float | None, decimals: int = 2) -> str:
    """A number with fixed decimals (margins: ``f"{gm:.2f}"``), "inf"/"-inf" or a dash."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "—"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return f"{float(x):.{decimals}f}"


def one_line_tf(text: str) -> str:
    """python-control's printed ``num / ---- / den`` as one line: ``(num) / (den)``."""
    lines = [x.strip() for x in (text or "").splitlines() if x.strip()]
    if not lines:
        return "—"
    if len(lines) == 3 and set(lines[1]) == {"-"}:
        num, den = lines[0], lines[2]
        if den == "1":
            return num
        num, den = (f"({t})" if " " in t else t for t in (num, den))
        return f"{num} / {den}"
    return " ".join(lines)


def sha256_file(path: str | Path) -> str:
    """Hex SHA-256 of a file's bytes."""
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 16), b""):
            h.update(chunk)
    return h.hexdigest()


def _note_blocks(notes: Sequence[str]) -> list[Block]:
    """Design notes as paragraphs; lines laid out with runs of spaces (a text table, as the
    lqr comparison) are kept together as one preformatted block."""
    out: list[Block] = []
    for note in notes:
        if "\n" in note.strip() or "  " in note.rstrip():
            if out and isinstance(out[-1], Paragraph) and out[-1].kind == "code":
                out[-1] = Paragraph(f"{out[-1].text}\n{note.rstrip()}", "code")
            else:
                out.append(Paragraph(note.rstrip(), "code"))
        else:
            out.append(Paragraph(note, "note"))
    return out
