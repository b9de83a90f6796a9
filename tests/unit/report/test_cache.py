"""The report cache (fcsdesign.report.cache): a cached figure or PDF is the bytes a fresh
drawing gives; anything that changes the drawing changes the key; a run after a run draws
nothing; the cache off, or broken, changes nothing but the time."""

from __future__ import annotations

import os
from functools import partial

import control as ct
import matplotlib
import pytest

from fcsdesign.analysis.frequency import bode
from fcsdesign.analysis.margins import margins
from fcsdesign.cli import main
from fcsdesign.plotting.bode import plot_bode
from fcsdesign.report import cache, content, raster
from tests.unit.report.report_helpers import write_fast_script

L = ct.tf([2.0, 1.0], [1.0, 1.4, 1.0, 0.0]) * ct.tf([1.0], [0.05, 1.0])


@pytest.fixture
def cached(tmp_path, monkeypatch):
    """The cache in a temporary folder; counts the figures really drawn."""
    monkeypatch.setenv(cache.ENV, str(tmp_path / "cache"))
    drawn = []
    original = raster.figure_png

    def counting(fig):
        drawn.append(fig)
        return original(fig)

    monkeypatch.setattr(cache, "figure_png", counting)
    return tmp_path / "cache", drawn


def _entries(root):
    return sorted(p for p in root.rglob("*") if p.is_file()) if root.exists() else []


def test_a_cached_figure_is_the_fresh_drawing(cached):
    root, drawn = cached
    call = partial(plot_bode, bode(L), margins(L, "L"), title="cache test")
    first = cache.png(call)
    assert len(drawn) == 1 and len(_entries(root)) == 1
    again = cache.png(partial(plot_bode, bode(L), margins(L, "L"), title="cache test"))
    assert again == first and len(drawn) == 1  # from the cache: nothing drawn
    fig = call()
    assert raster.figure_png(fig) == first  # the same bytes as drawing it now
    raster.close_figure(fig)


def test_whatever_changes_the_drawing_changes_the_key(cached, monkeypatch):
    call = partial(plot_bode, bode(L), margins(L, "L"), title="cache test")
    key = cache.figure_key(call)
    assert key == cache.figure_key(partial(plot_bode, bode(L), margins(L, "L"),
                                           title="cache test"))
    others = {
        "title": cache.figure_key(partial(plot_bode, bode(L), margins(L, "L"), title="other")),
        "data": cache.figure_key(partial(plot_bode, bode(1.1 * L), margins(L, "L"),
                                         title="cache test")),
    }
    with matplotlib.rc_context({"lines.linewidth": 3.0}):
        others["rc"] = cache.figure_key(call)
    monkeypatch.setattr(cache, "_package_digest", lambda: "edited code")
    others["code"] = cache.figure_key(call)
    assert key not in others.values() and len(set(others.values())) == len(others)


def test_a_design_scripts_own_plotting_function_is_keyed_by_its_file(tmp_path, cached):
    """Editing the script that defines a plotting function changes the key, in the same
    process too (the file is read again when its modification time or size changes)."""
    script = tmp_path / "my_plots.py"
    script.write_text("def draw(x):\n    return x\n")
    ns: dict = {"__name__": "my_plots"}
    exec(compile(script.read_text(), str(script), "exec"), ns)
    a = cache.figure_key(partial(ns["draw"], 1.0))
    assert a == cache.figure_key(partial(ns["draw"], 1.0))
    script.write_text("def draw(x):\n    return 2 * x\n")
    st = script.stat()
    os.utime(script, ns=(st.st_atime_ns, st.st_mtime_ns + 10**9))
    b = cache.figure_key(partial(ns["draw"], 1.0))
    assert a is not None and b is not None and a != b


def test_calls_without_a_key_and_ready_figures_are_drawn_every_time(cached):
    root, drawn = cached
    b, m = bode(L), margins(L, "L")
    unkeyed = lambda: plot_bode(b, m)  # noqa: E731 - a lambda has no fingerprint
    assert cache.figure_key(unkeyed) is None
    assert cache.png(unkeyed) == cache.png(unkeyed)
    fig = plot_bode(b, m)
    cache.png(fig)
    assert len(drawn) == 3 and _entries(root) == []
    assert fig.axes  # a ready figure stays open for its caller
    raster.close_figure(fig)


def test_the_cache_off_writes_nothing(cached, monkeypatch):
    root, drawn = cached
    call = partial(plot_bode, bode(L), margins(L, "L"))
    with cache.turned_off():
        assert cache.cache_dir() is None
        cache.png(call)
        cache.png(call)
    assert len(drawn) == 2 and _entries(root) == []
    assert os.environ[cache.ENV] == str(root)  # restored


def test_a_damaged_or_unwritable_cache_is_passed_over(cached, tmp_path, monkeypatch):
    root, drawn = cached
    call = partial(plot_bode, bode(L), margins(L, "L"))
    good = cache.png(call)
    (entry,) = _entries(root)
    entry.write_bytes(b"not a PNG")
    assert cache.png(call) == good and len(drawn) == 2  # drawn again, and stored again
    assert entry.read_bytes() == good
    entry.write_bytes(good[: len(good) // 2])  # cut short: the header alone is not enough
    assert cache.png(call) == good and len(drawn) == 3
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    monkeypatch.setenv(cache.ENV, str(blocker / "cache"))  # a folder that cannot be made
    assert cache.png(call) == good


def test_pdf_printed_once_per_html(cached):
    printed = []

    def make(html):
        printed.append(html)
        return b"%PDF-1.7 " + html.encode() + b"\n%%EOF\n"

    a = cache.pdf("<p>a</p>", make)
    assert cache.pdf("<p>a</p>", make) == a == b"%PDF-1.7 <p>a</p>\n%%EOF\n"
    assert cache.stored_pdf("<p>a</p>") == a and cache.stored_pdf("<p>b</p>") is None
    cache.pdf("<p>b</p>", make)
    assert printed == ["<p>a</p>", "<p>b</p>"]


def test_a_pdf_is_keyed_by_the_font_subsetter(cached, monkeypatch):
    """HarfBuzz and fontTools subset the fonts into different bytes: a PDF printed with one is
    not taken for the other's."""
    cache.pdf("<p>a</p>", lambda html: b"%PDF-1.7 printed\n%%EOF\n")
    assert cache.stored_pdf("<p>a</p>") is not None
    used = cache._font_subsetter()
    assert used == "fonttools" or used.startswith("harfbuzz ")  # with HarfBuzz's version
    other = "harfbuzz 9.0.0" if used == "fonttools" else "fonttools"
    monkeypatch.setattr(cache, "_font_subsetter", lambda: other)
    assert cache.stored_pdf("<p>a</p>") is None


def test_prune_removes_the_least_recently_used(cached):
    root, _ = cached
    folder = root / "v1" / "png" / "ab"
    folder.mkdir(parents=True)
    for i in range(10):  # 10 entries of 1000 bytes, entry 0 the oldest
        p = folder / f"ab{i:02d}.png"
        p.write_bytes(b"x" * 1000)
        os.utime(p, (1_000_000 + i, 1_000_000 + i))
    assert cache.prune(limit=20_000) == 0
    assert cache.prune(limit=8_000) == 4  # down to three quarters of the limit
    assert sorted(p.name for p in folder.iterdir()) == [f"ab{i:02d}.png" for i in range(4, 10)]


def test_reports_are_the_same_with_the_cache_cold_warm_and_off(tmp_path, cached):
    """`fcsdesign report`: a second run draws no figure and the files are byte-identical to a
    run with --no-cache (the manifest aside: it lists the same files)."""
    root, drawn = cached
    script = write_fast_script(tmp_path / "controllers", "pitch_cached")
    outs = [tmp_path / f"out{i}" for i in range(3)]

    def report(out, *flags):
        content.hq_png.cache_clear()  # as in a new process
        assert main(["report", str(script), "--out", str(out), "-q", *flags]) == 0

    report(outs[0], "--no-cache")
    assert _entries(root) == []
    n_off = len(drawn)
    report(outs[1])
    assert len(drawn) == 2 * n_off and len(_entries(root)) == n_off + 1  # and the PDF
    report(outs[2])
    assert len(drawn) == 2 * n_off  # the warm run drew nothing
    files = [sorted(p.relative_to(o) for p in o.rglob("*.*")) for o in outs]
    assert files[0] == files[1] == files[2] and files[0]
    for rel in files[0]:
        if rel.name != ".fcsdesign-manifest.json":
            assert (outs[1] / rel).read_bytes() == (outs[0] / rel).read_bytes() \
                == (outs[2] / rel).read_bytes(), rel


def test_parallel_reports_take_the_cache_too(tmp_path, cached):
    """`report -j 2`: the workers store and find the figures, the main process the PDFs; the
    files are those of one job without the cache."""
    root, _ = cached
    scripts = [str(write_fast_script(tmp_path / "controllers", n, f"Pitch hold {n}"))
               for n in ("p_one", "p_two")]
    outs = [tmp_path / f"out{i}" for i in range(3)]
    assert main(["report", *scripts, "--out", str(outs[0]), "--no-cache", "-j", "1", "-q"]) == 0
    assert main(["report", *scripts, "--out", str(outs[1]), "-j", "2", "-q"]) == 0
    stored = {p: p.stat().st_ino for p in _entries(root)}
    assert sum(p.suffix == ".pdf" for p in stored) == 2
    assert main(["report", *scripts, "--out", str(outs[2]), "-j", "2", "-q"]) == 0
    # nothing drawn or printed again: a stored entry would be a new file (os.replace)
    assert {p: p.stat().st_ino for p in _entries(root)} == stored
    for rel in (p.relative_to(outs[0]) for p in outs[0].rglob("*.*")):
        if rel.name != ".fcsdesign-manifest.json":
            assert (outs[1] / rel).read_bytes() == (outs[0] / rel).read_bytes() \
                == (outs[2] / rel).read_bytes(), rel
