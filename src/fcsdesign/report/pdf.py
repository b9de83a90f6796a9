"""PDF renderer: the report's HTML printed by WeasyPrint, or a matplotlib fallback.

``engine="auto"`` uses WeasyPrint (a dependency; it needs Pango) when it imports, which
prints the same HTML with the ``@media print`` rules of the stylesheet: A4 pages numbered in
the footer, table headers repeated on each page, the figures as the same PNG images as the HTML
(:mod:`fcsdesign.report.raster`), handed to WeasyPrint by reference rather than parsed out of
the HTML's data URIs (:func:`_figures_by_reference`), their compressed pixel data copied into
the PDF as they are (:func:`_png_stream`). Without WeasyPrint (or
with ``engine="matplotlib"``) the same content model is typeset with matplotlib's
``PdfPages``: text and tables as monospaced pages, then each figure as a vector page. Both
outputs carry no creation date, so the same inputs give the same bytes.
"""

from __future__ import annotations

import base64
import contextlib
import io
import logging
import re
import struct
import textwrap
from collections.abc import Iterator
from typing import Any

from fcsdesign.errors import FcsError
from fcsdesign.plotting.style import new_figure
from fcsdesign.report import cache
from fcsdesign.report.model import PNG_URI, FigureBlock, Paragraph, Report, Table
from fcsdesign.report.raster import close_figure

ENGINES = ("auto", "weasyprint", "matplotlib")


class ReportError(FcsError):
    """A report could not be rendered or written."""


def weasyprint_available() -> bool:
    """Whether WeasyPrint (and its pango libraries) import."""
    try:
        import weasyprint  # noqa: F401  optional at run time: it needs the Pango libraries
    except (ImportError, OSError):
        return False
    return True


def engine_used(engine: str = "auto") -> str:
    """The engine that prints a PDF asked of ``engine``: WeasyPrint where it loads (``auto``
    or ``weasyprint``), else the matplotlib fallback (``auto`` or ``matplotlib``)."""
    if engine not in ENGINES:
        raise ReportError(f"PDF engine {engine!r}; expected one of {ENGINES}")
    if engine in ("auto", "weasyprint") and weasyprint_available():
        return "weasyprint"
    if engine == "weasyprint":
        raise ReportError("PDF engine 'weasyprint' requested but WeasyPrint is not installed; "
                          "expected `pip install weasyprint` (or --pdf-engine matplotlib)")
    return "matplotlib"


def render_pdf(report: Report, html: str, engine: str = "auto") -> tuple[bytes, str]:
    """(PDF bytes, engine used) for ``report`` whose HTML rendering is ``html``; a WeasyPrint
    PDF the report cache holds is taken without loading WeasyPrint."""
    if engine in ("auto", "weasyprint") and (stored := cache.stored_pdf(html)) is not None:
        return stored, "weasyprint"
    used = engine_used(engine)
    return (weasyprint_pdf(html) if used == "weasyprint" else _matplotlib(report)), used


def weasyprint_pdf(html: str, copy_png: bool = True) -> bytes:
    """The PDF WeasyPrint prints from ``html``, or the same bytes from the report cache
    (:func:`fcsdesign.report.cache.pdf`); with ``copy_png`` the figures' PNG data are copied
    into it (:func:`_copied_png_data`) instead of being decoded and encoded again."""
    if not copy_png:
        return _weasyprint(html, False)
    return cache.pdf(html, _weasyprint)


def _weasyprint(html: str, copy_png: bool = True) -> bytes:
    import weasyprint  # optional at run time (Pango); checked by weasyprint_available()

    for name in ("weasyprint", "fontTools", "fontTools.subset"):
        logging.getLogger(name).setLevel(logging.ERROR)
    text, fetcher = _figures_by_reference(html)
    with _copied_png_data(copy_png):
        return weasyprint.HTML(string=text, **fetcher).write_pdf()


#: A figure embedded in the report's HTML (:attr:`fcsdesign.report.model.FigureBlock.src`).
_FIGURE_URI = re.compile('src="' + re.escape(PNG_URI) + r'([A-Za-z0-9+/=]+)"')
_FIGURE_REF = "fcsdesign-figure:"


def _figures_by_reference(html: str) -> tuple[str, dict[str, Any]]:
    """(HTML, ``url_fetcher`` argument) for WeasyPrint: each figure's data URI replaced by a short
    ``fcsdesign-figure:N`` reference that the fetcher answers with the same PNG bytes, so
    the HTML parser does not read the images character by character (a tenth of each PDF's
    time). Where WeasyPrint has no ``URLFetcher`` class (before version 66) the HTML is
    printed as it is, with WeasyPrint's default fetcher."""
    try:
        from weasyprint.urls import URLFetcher, URLFetcherResponse
    except ImportError:
        return html, {}
    figures: list[str] = []

    def reference(m: re.Match) -> str:
        figures.append(m.group(1))
        return f'src="{_FIGURE_REF}{len(figures) - 1}"'

    text = _FIGURE_URI.sub(reference, html)

    class _Fetcher(URLFetcher):
        def fetch(self, url: str, headers: Any = None) -> Any:
            if url.startswith(_FIGURE_REF):
                png = base64.b64decode(figures[int(url[len(_FIGURE_REF):])])
                return URLFetcherResponse(url, png, {"Content-Type": "image/png"})
            return super().fetch(url, headers)

    return text, {"url_fetcher": _Fetcher()}


@contextlib.contextmanager
def _copied_png_data(enabled: bool = True) -> Iterator[None]:
    """While printing, WeasyPrint's PNG encoder (``RasterImage._get_png_data``, which decodes
    each image and encodes the same pixels again with zlib's default settings, as Pillow
    does) takes the figure's own pixel data when :func:`_png_stream` can read it, and is
    restored afterwards. Without that method (another WeasyPrint) nothing changes. The PDF
    bytes are the same either way (the figures are encoded with the same settings;
    tests/unit/report/test_report_outputs.py checks it)."""
    from weasyprint.images import RasterImage

    encode = RasterImage.__dict__.get("_get_png_data")
    if not enabled or not isinstance(encode, staticmethod):
        yield
        return
    original = encode.__func__

    def png_data(image: Any) -> bytes:
        return _png_stream(image) or original(image)

    RasterImage._get_png_data = staticmethod(png_data)
    try:
        yield
    finally:
        RasterImage._get_png_data = encode


def _png_stream(image: Any) -> bytes | None:
    """The IDAT data of an 8-bit RGB non-interlaced PNG opened by Pillow, else None.

    That data is already the PDF image stream WeasyPrint writes (FlateDecode, PNG predictors,
    3 colours, 8 bits): WeasyPrint would decode the figure and encode the same pixels again
    with the same zlib settings (a third of the PDF's time; the PDF bytes are the same).
    """
    fp = getattr(image, "fp", None)
    data = fp.getvalue() if isinstance(fp, io.BytesIO) else b""
    # signature, IHDR length and type, then width, height, bit depth 8, colour type 2 (RGB),
    # compression 0, filter 0, interlace 0
    if data[12:16] != b"IHDR" or data[24:29] != bytes((8, 2, 0, 0, 0)):
        return None
    chunks, i = [], 8
    while i + 8 <= len(data):
        (n,) = struct.unpack("!I", data[i:i + 4])
        if data[i + 4:i + 8] == b"IDAT":
            chunks.append(data[i + 8:i + 8 + n])
        i += 12 + n
    return b"".join(chunks) or None


# --------------------------------------------------------------------------- fallback

_PAGE = (8.27, 11.69)  # A4 portrait, inches
_LINE_PT = 9.6
_FONT_PT = 7.2
_WIDTH = 118  # monospaced characters per line at _FONT_PT on A4 with 15 mm margins


def _table_lines(t: Table) -> list[tuple[str, str]]:
    ncol = len(t.header)
    natural = [max([len(t.header[j])] + [len(r[j]) for r in t.rows]) for j in range(ncol)]
    budget = _WIDTH - 3 * (ncol - 1)
    widths = list(natural)
    while sum(widths) > budget:  # shrink the widest column until the table fits
        k = max(range(ncol), key=lambda j: widths[j])
        widths[k] -= 1
        if widths[k] < 6:
            break
    out = [(t.caption, "bold")]

    def row_lines(cells) -> list[str]:
        wrapped = [textwrap.wrap(c, w, break_long_words=True) or [""] for c, w in
                   zip(cells, widths, strict=True)]
        n = max(len(x) for x in wrapped)
        return [" | ".join((x[i] if i < len(x) else "").ljust(w) for x, w in
                           zip(wrapped, widths, strict=True)) for i in range(n)]

    out += [(s, "bold") for s in row_lines(t.header)]
    out.append(("-+-".join("-" * w for w in widths), "plain"))
    for i, r in enumerate(t.rows):
        style = "fail" if t.status and i < len(t.status) and t.status[i] == "fail" else "plain"
        out += [(s, style) for s in row_lines(r)]
    out += [(n, "note") for n in t.notes]
    out.append(("", "plain"))
    return out


def _matplotlib(report: Report) -> bytes:
    from matplotlib.backends.backend_pdf import PdfPages  # the fallback engine only

    lines: list[tuple[str, str]] = [(report.title, "title"),
                                    (f"{report.aircraft} — condition {report.condition} — "
                                     f"design {report.name}", "plain"),
                                    (report.summary, "fail" if not report.passed else "bold"),
                                    ("", "plain")]
    figures: list[FigureBlock] = []
    number = 0
    for si, s in enumerate(report.sections, 1):
        lines += [(f"{si}. {s.title}", "heading")]
        for b in s.blocks:
            if isinstance(b, Table):
                lines += _table_lines(b)
            elif isinstance(b, Paragraph) and b.kind == "code":
                lines += [(x[:_WIDTH], "plain") for x in b.text.splitlines()] + [("", "plain")]
            elif isinstance(b, Paragraph):
                style = {"fail": "fail", "pass": "bold", "note": "note"}.get(b.kind, "plain")
                lines += [(x, style) for x in textwrap.wrap(b.text, _WIDTH)] + [("", "plain")]
            elif isinstance(b, FigureBlock):
                number += 1
                figures.append(b)
                lines += [(x, "note") for x in textwrap.wrap(
                    f"Figure {number}: {b.caption} (figure pages at the end)", _WIDTH)]
        lines.append(("", "plain"))
    usable = (_PAGE[1] - 1.3) * 72 / _LINE_PT  # lines per page (a heading counts 1.6)
    pages: list[list[tuple[str, str]]] = [[]]
    used = 0.0
    for line in lines:
        h = 1.6 if line[1] in ("title", "heading") else 1.0
        if used + h > usable or (line[1] == "heading" and used + 4 > usable):
            pages.append([])
            used = 0.0
        if not pages[-1] and not line[0]:
            continue  # no blank line at the top of a page
        pages[-1].append(line)
        used += h
    buf = io.BytesIO()
    meta = {"Title": report.title, "Creator": "fcsdesign", "Producer": "fcsdesign (matplotlib)",
            "CreationDate": None, "ModDate": None}
    colors = {"fail": "#c0392b", "note": "#555555"}
    with PdfPages(buf, metadata=meta) as pdf:
        for k, page in enumerate(pages, 1):
            fig, ax = new_figure(figsize=_PAGE)
            ax.set_axis_off()
            fig.set_layout_engine("none")
            y = _PAGE[1] - 0.6
            for text, style in page:
                size = {"title": 13, "heading": 10}.get(style, _FONT_PT)
                fig.text(0.6 / _PAGE[0], y / _PAGE[1], text, family="DejaVu Sans Mono"
                         if style not in ("title", "heading") else "DejaVu Sans", fontsize=size,
                         weight="bold" if style in ("title", "heading", "bold") else "normal",
                         color=colors.get(style, "#000000"), va="top")
                y -= _LINE_PT / 72 * (1.6 if style in ("title", "heading") else 1.0)
            fig.text(0.5, 0.3 / _PAGE[1], f"{report.title} — page {k}", ha="center",
                     fontsize=7, color="#555555")
            pdf.savefig(fig)
        for b in figures:
            fig = b.vector_figure()
            if fig is not None:
                pdf.savefig(fig)
                if fig is not b.figure:  # drawn anew for this page: released here
                    close_figure(fig)
    return buf.getvalue()
