"""Design reports (issue 8 item 2): HTML and PDF with the same content, index, safe writes.

The reference values are the project's own computations (``DesignResult.margin_rows()`` and
``fcsdesign.requirements.evaluate_condition``) of the same design: the test checks that the
report prints them, formatted as documented in docs/reports.md (margins with 2 decimals,
other values with 4 significant digits).
"""

from __future__ import annotations

import dataclasses
import io
import json
import subprocess
from pathlib import Path

import pytest
from pypdf import PdfReader

from fcsdesign.cli import main
from fcsdesign.report import (
    build_report,
    render_html,
    render_pdf,
    run_script,
    weasyprint_available,
)
from fcsdesign.report.model import fmt, fmt_fixed
from tests.unit.report.report_helpers import write_fast_script

CHROMIUM = Path("/usr/bin/chromium")
needs_weasyprint = pytest.mark.skipif(
    not weasyprint_available(), reason="WeasyPrint does not load here (no Pango); "
    "the matplotlib fallback is tested in test_matplotlib_fallback_pdf_has_the_same_tables")


@pytest.fixture(scope="module")
def reported(tmp_path_factory):
    """One `fcsdesign report` run over a fast design script (shared by the tests)."""
    base = tmp_path_factory.mktemp("report")
    script = write_fast_script(base / "controllers")
    out = base / "reports"
    code = main(["report", str(script), "--out", str(out)])
    outcome = run_script(script)
    return code, out, outcome


def _pdf_text(path: Path) -> str:
    return "\n".join(page.extract_text() for page in PdfReader(path).pages)


def test_report_writes_html_pdf_and_index(reported):
    code, out, _ = reported
    assert code == 0
    assert (out / "pitch_fixed" / "pitch_fixed.html").is_file()
    assert (out / "pitch_fixed" / "pitch_fixed.pdf").read_bytes()[:5] == b"%PDF-"
    index = (out / "index.html").read_text()
    assert 'href="pitch_fixed/pitch_fixed.html"' in index and "PASS" in index
    manifest = json.loads((out / ".fcsdesign-manifest.json").read_text())
    assert set(manifest["files"]) == {"pitch_fixed/pitch_fixed.html",
                                      "pitch_fixed/pitch_fixed.pdf", "index.html"}


def _margin_lines(text: str) -> list[str]:
    return [" ".join(line.replace("|", " ").split()) for line in text.splitlines()]


@needs_weasyprint
def test_pdf_margins_table_has_the_computed_values(reported):
    _, out, outcome = reported
    rows = outcome.result.margin_rows()
    assert [r["loop"] for r in rows] == ["delta_e_cmd", "theta_meas", "q_fb"]
    lines = _margin_lines(_pdf_text(out / "pitch_fixed" / "pitch_fixed.pdf"))
    for r in rows:
        expected = (f"{r['loop']} {fmt_fixed(r['gm_db'])} {fmt_fixed(r['pm_deg'])} "
                    f"{fmt_fixed(r['disk_alpha'], 3)} stable")
        assert expected in lines, expected
    # the values themselves (controllers/pitch_attitude.py summary for these gains):
    theta = next(r for r in rows if r["loop"] == "theta_meas")
    assert theta["gm_db"] == pytest.approx(21.82, abs=0.01)
    assert theta["pm_deg"] == pytest.approx(57.00, abs=0.01)


@needs_weasyprint
def test_pdf_compliance_table_has_the_levels(reported):
    from fcsdesign.requirements import evaluate_condition

    _, out, outcome = reported
    d = outcome.design
    ol = evaluate_condition(d.aircraft, d.condition)
    text = " ".join(_pdf_text(out / "pitch_fixed" / "pitch_fixed.pdf").split())
    assert "MIL-F-8785C requirements: bare airframe" in text
    dr = ol.check("dutch_roll_damping")
    # B-747 cruise Dutch roll zeta 0.0349 (Etkin & Reid 1996 §6.5): Level 3 for Class III, Cat. B
    assert dr.value == pytest.approx(0.0349, abs=5e-4) and dr.level == 3
    assert f"dutch_roll_damping 3.3.1.1 dutch_roll {fmt(dr.value)} 3" in text
    sp = ol.check("short_period_damping")
    assert f"short_period_damping 3.2.2.1.2 short_period {fmt(sp.value)} {sp.level}" in text


def test_html_and_pdf_carry_the_same_tables(reported):
    _, out, outcome = reported
    html = (out / "pitch_fixed" / "pitch_fixed.html").read_text()
    for r in outcome.result.margin_rows():
        assert f"<td>{r['loop']}</td><td>{fmt_fixed(r['gm_db'])}</td>" in html
    for section in ("Requirement summary", "Aircraft and condition", "Controller structure",
                    "Stability margins at every loop break", "Root locus", "Time responses",
                    "MIL-F-8785C charts", "Provenance"):
        assert section in html
    # root locus, 3 x (Bode, Nyquist, Nichols), 2 steps, HQ
    assert html.count('<img class="figure" src="data:image/png;base64,') >= 12
    assert "<script" not in html
    assert "http" not in html  # self-contained: no external resources


def test_report_is_reproducible(reported, tmp_path):
    _, out, outcome = reported
    again = render_html(build_report(outcome.result, outcome.path))
    assert again == (out / "pitch_fixed" / "pitch_fixed.html").read_text()


def test_html_escapes_aircraft_name(reported):
    _, _, outcome = reported
    nasty = '<b>&"\''
    ac = dataclasses.replace(outcome.design.aircraft, name=nasty)
    result = dataclasses.replace(outcome.result,
                                 design=dataclasses.replace(outcome.design, aircraft=ac))
    html = render_html(build_report(result, figures=False))
    assert nasty not in html and "<b>" not in html
    assert "&lt;b&gt;&amp;&#34;&#39;" in html


def test_matplotlib_fallback_pdf_has_the_same_tables(reported, monkeypatch):
    import fcsdesign.report.pdf as pdfmod

    _, _, outcome = reported
    report = build_report(outcome.result, outcome.path)
    monkeypatch.setattr(pdfmod, "weasyprint_available", lambda: False)
    data, engine = render_pdf(report, render_html(report))  # auto: falls back
    assert engine == "matplotlib" and data[:5] == b"%PDF-"
    reader = PdfReader(io.BytesIO(data))
    text = "\n".join(p.extract_text() for p in reader.pages)
    lines = [" ".join(x.replace("|", " ").split()) for x in text.splitlines()]
    for r in outcome.result.margin_rows():
        assert any(x.startswith(f"{r['loop']} {fmt_fixed(r['gm_db'])} {fmt_fixed(r['pm_deg'])}")
                   for x in lines), r
    assert len(reader.pages) > 12  # text pages, then one page per figure
    text_only = [build_report(outcome.result, outcome.path, figures=False) for _ in range(2)]
    a, b = (render_pdf(r, "", "matplotlib")[0] for r in text_only)
    assert a == b  # deterministic (no dates; the figure pages are matplotlib's PDF backend)


def test_refuses_to_overwrite_foreign_files(tmp_path, capsys):
    script = write_fast_script(tmp_path / "c")
    out = tmp_path / "reports"
    out.mkdir()
    (out / "index.html").write_text("my own notes")
    assert main(["report", str(script), "--out", str(out), "--no-pdf"]) == 2
    err = capsys.readouterr().err
    assert "index.html: was not generated by fcsdesign; refusing to overwrite" in err
    assert (out / "index.html").read_text() == "my own notes"
    (out / "index.html").unlink()
    assert main(["report", str(script), "--out", str(out), "--no-pdf"]) == 0
    assert main(["report", str(script), "--out", str(out), "--no-pdf"]) == 0  # ours: replaced
    page = out / "pitch_fixed" / "pitch_fixed.html"
    page.write_text("edited by hand")
    assert main(["report", str(script), "--out", str(out), "--no-pdf"]) == 2
    assert "was changed since fcsdesign wrote it" in capsys.readouterr().err
    assert page.read_text() == "edited by hand"
    assert not list(out.rglob("*.tmp"))  # atomic writes leave no temporary files


def _console_messages(url: str) -> list[str]:
    proc = subprocess.run([str(CHROMIUM), "--headless", "--no-sandbox", "--disable-gpu",
                           "--enable-logging=stderr", "--v=0", "--dump-dom", url],
                          capture_output=True, text=True, timeout=120, check=False)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return [line for line in proc.stderr.splitlines() if ":CONSOLE" in line], proc.stdout


@pytest.mark.skipif(not CHROMIUM.exists(), reason="needs Debian chromium (/usr/bin/chromium): "
                    "apt-get install -y chromium")
def test_chromium_renders_without_console_errors(reported, tmp_path):
    _, out, _ = reported
    bad = tmp_path / "bad.html"
    bad.write_text("<!DOCTYPE html><html><body><script>console.error('x')</script></body></html>")
    assert _console_messages(bad.as_uri())[0], "the console detector must see console.error"
    for page in (out / "pitch_fixed" / "pitch_fixed.html", out / "index.html"):
        messages, dom = _console_messages(page.as_uri())
        assert messages == [], messages
        assert "</html>" in dom


def test_png_figures_are_deterministic_and_carry_no_date():
    from fcsdesign.plotting import new_figure
    from fcsdesign.report.model import FigureBlock
    from fcsdesign.report.raster import DPI, figure_png

    fig, ax = new_figure(figsize=(5.0, 2.5))
    ax.plot([0, 1], [0, 1], label="x")
    png = figure_png(fig)
    assert png.startswith(b"\x89PNG\r\n\x1a\n") and figure_png(fig) == png
    assert b"tIME" not in png and b"Creation" not in png  # no date chunk or key
    block = FigureBlock("f", "caption", png)
    assert block.size == (5 * DPI, int(2.5 * DPI))  # read from the IHDR chunk
    assert block.src.startswith("data:image/png;base64,iVBORw0KGgo")


def test_catalogue_is_sorted_and_skips_private_files(tmp_path):
    """--all picks every controllers/*.py in sorted order, not _private.py."""
    ctl = tmp_path / "controllers"
    write_fast_script(ctl, "b_second", "Second")
    write_fast_script(ctl, "a_first", "First")
    (ctl / "_helper.py").write_text("x = 1\n")
    from fcsdesign.report import catalogue

    assert [p.name for p in catalogue(ctl)] == ["a_first.py", "b_second.py"]


def test_mach_number_from_isa_when_the_file_gives_true_airspeed(reported):
    """B-747 cruise file gives V = 235.9 m/s at 12 192 m: ISA a = 295.07 m/s (T = 216.65 K),
    so M = 0.7995 (Heffley & Jewell's M 0.8 condition; ISA 1976, 4 significant digits)."""
    _, _, outcome = reported
    table = build_report(outcome.result, figures=False).section("aircraft").blocks[0]
    row = next(r for r in table.rows if r[0] == "Mach number")
    assert row[1] == "0.7995 (V / ISA speed of sound)"


def test_refused_pdf_leaves_the_html_alone_and_the_index_says_error(tmp_path, capsys):
    """Both files of a report are checked before either is written: when the PDF was edited
    by hand the HTML keeps its old content too, and the index row becomes ERROR instead of
    the old verdict."""
    script = write_fast_script(tmp_path / "c")
    out = tmp_path / "reports"
    assert main(["report", str(script), "--out", str(out), "--pdf-engine", "matplotlib"]) == 0
    html = out / "pitch_fixed" / "pitch_fixed.html"
    pdf = out / "pitch_fixed" / "pitch_fixed.pdf"
    html.write_text(html.read_text().replace("PASS", "OLD-VERDICT", 1))  # ours, re-marked
    old_html = html.read_bytes()
    pdf.write_bytes(pdf.read_bytes() + b"% edited by hand\n")
    capsys.readouterr()
    assert main(["report", str(script), "--out", str(out), "--pdf-engine", "matplotlib"]) == 2
    assert "pitch_fixed.pdf: was changed since fcsdesign wrote it" in capsys.readouterr().err
    assert html.read_bytes() == old_html
    index = (out / "index.html").read_text()
    assert "ERROR" in index and 'href="pitch_fixed/pitch_fixed.html"' not in index


def test_unwritable_outputs_are_clear_errors(tmp_path, capsys):
    """A file where the output folder should be, or a folder as the JUnit path: exit 2 with
    the path named, never an internal error; check prints its results before the JUnit
    failure."""
    script = write_fast_script(tmp_path / "c")
    blocker = tmp_path / "afile"
    blocker.write_text("x")
    assert main(["report", str(script), "--out", str(blocker / "sub"), "--no-pdf"]) == 2
    err = capsys.readouterr().err
    assert "cannot be written" in err and "internal error" not in err
    assert main(["check", str(script), "--junit", str(tmp_path)]) == 2
    cap = capsys.readouterr()
    assert "PASS pitch_fixed" in cap.out
    assert f"{tmp_path}: " in cap.err and "internal error" not in cap.err


def test_text_table_notes_stay_one_preformatted_block():
    """Design notes laid out with runs of spaces (controllers/lqr.py's LQI-vs-classical table)
    become one "code" paragraph, rendered with white-space: pre; plain notes stay notes."""
    from fcsdesign.report.model import Paragraph, _note_blocks

    blocks = _note_blocks(["plain note", "comparison:", "  metric    LQI  classical",
                           "  overshoot 1.24      5.96", "after"])
    assert blocks == [Paragraph("plain note", "note"), Paragraph("comparison:", "note"),
                      Paragraph("  metric    LQI  classical\n  overshoot 1.24      5.96",
                                "code"), Paragraph("after", "note")]


def test_every_report_figure_lies_inside_its_canvas(reported):
    """The fixed layouts (plotting.style.Margins) leave room for every drawn text: the tight
    bounding box of each figure of the report (titles, tick and axis labels, legends) lies
    inside the figure, as drawn at the report's resolution."""
    from fcsdesign.report.content import release_figures
    from fcsdesign.report.model import FigureBlock

    report = build_report(reported[2].result)
    try:
        figures = [b for s in report.sections for b in s.blocks
                   if isinstance(b, FigureBlock) and b.figure is not None]
        names = {b.name for b in figures}
        assert {"bode_theta_meas", "demo_theta_step_theta", "hq_short_period",
                "hq_roll_spiral"} <= names
        for b in figures:
            fig = b.vector_figure()
            box = fig.get_tightbbox(fig.canvas.get_renderer())
            w, h = fig.get_size_inches()
            assert (box.x0 >= -0.01 and box.y0 >= -0.01 and box.x1 <= w + 0.01
                    and box.y1 <= h + 0.01), (b.name, box.extents, (w, h))
    finally:
        release_figures(report.sections)


@needs_weasyprint
def test_copied_png_data_give_the_same_pdf_pixels(reported):
    """The figures' pixel data copied into the PDF (report.pdf._copied_png_data) give the
    PDF images that WeasyPrint's own decode-and-encode gives, pixel for pixel (the bytes differ
    by the zlib level only), and the encoder is restored afterwards."""
    from weasyprint.images import RasterImage

    from fcsdesign.report.content import release_figures
    from fcsdesign.report.pdf import weasyprint_pdf

    encoder = RasterImage.__dict__["_get_png_data"]
    report = build_report(reported[2].result)
    release_figures(report.sections)
    html = render_html(report)
    copied = weasyprint_pdf(html)
    assert RasterImage.__dict__["_get_png_data"] is encoder

    def pixels(pdf: bytes) -> list[bytes]:
        return [im.image.tobytes() for page in PdfReader(io.BytesIO(pdf)).pages
                for im in page.images]

    a, b = pixels(copied), pixels(weasyprint_pdf(html, copy_png=False))
    assert len(a) >= 10 and a == b


@needs_weasyprint
def test_figures_by_reference_print_the_same_pdf(reported):
    """The PDF printed with the figures fetched by reference (report.pdf._figures_by_reference)
    has the text and the images, pixel for pixel, of WeasyPrint's print of the HTML with its
    data URIs; the HTML handed to WeasyPrint carries no image data."""
    import weasyprint

    from fcsdesign.report.content import release_figures
    from fcsdesign.report.pdf import _figures_by_reference, weasyprint_pdf

    report = build_report(reported[2].result)
    release_figures(report.sections)
    html = render_html(report)
    text, fetcher = _figures_by_reference(html)
    if not fetcher:
        pytest.skip("this WeasyPrint has no URLFetcher class: the data URIs are printed")
    assert "base64" not in text and len(text) < len(html) / 10
    ours = PdfReader(io.BytesIO(weasyprint_pdf(html, copy_png=False)))
    plain = PdfReader(io.BytesIO(weasyprint.HTML(string=html).write_pdf()))
    assert len(ours.pages) == len(plain.pages) > 3
    for a, b in zip(ours.pages, plain.pages, strict=True):
        assert a.extract_text() == b.extract_text()
        assert [im.image.tobytes() for im in a.images] == [im.image.tobytes()
                                                            for im in b.images]
