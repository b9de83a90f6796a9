"""The report cache: drawn figures and printed PDFs kept between runs, by what they show.

A report figure's PNG is a function of the plotting call that makes it (a deferred call such
as ``functools.partial(plot_bode, data, margins, title=…)`` or an
:class:`~fcsdesign.plotting.hq.HQChart`'s ``figure`` method), of the code that draws it and of
matplotlib's settings; a WeasyPrint PDF is a function of the report's HTML. Each entry is
stored under the SHA-256 of all of it — :func:`fcsdesign.fingerprint.fingerprint` of the call
and its arguments; the contents of every file of the fcsdesign package (as imported) and of
each file outside it that defines a function or class of the call (a design script's own
plotting function; read again when the file changes); the versions of matplotlib, NumPy and
Pillow (for a PDF: WeasyPrint, pydyf, fontTools, tinycss2 and the font subsetter);
matplotlib's rc settings — so a run after changing one gain draws and prints only what the
change touches, and the bytes are those a fresh drawing gives (reports stay byte-identical).
A call with an argument that has no fingerprint, or a ready-made Figure, is drawn every
time. Not in the key: the system's fonts and Pango, which WeasyPrint uses (after a system
update, ``--no-cache`` or delete the folder), and modules that a script's plotting function
imports.

Where: ``$FCSDESIGN_CACHE_DIR``, else ``$XDG_CACHE_HOME/fcsdesign``, else
``~/.cache/fcsdesign``; ``FCSDESIGN_CACHE_DIR=off`` (or ``fcsdesign report --no-cache``)
turns the cache off. Entries are written atomically (two processes may store the same entry)
and read only when whole; :func:`prune` keeps the folder under :data:`LIMIT_BYTES`, least
recently used first. A cache that cannot be read or written is passed over: the report is
drawn as without it.
"""

from __future__ import annotations

import contextlib
import ctypes.util
import functools
import hashlib
import importlib.metadata
import os
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import matplotlib

from fcsdesign import files
from fcsdesign.errors import FcsError
from fcsdesign.fingerprint import Unfingerprintable, fingerprint
from fcsdesign.report.model import FigureBlock
from fcsdesign.report.raster import figure_png
from fcsdesign.version import __version__

#: Size above which :func:`prune` removes the least recently used entries [bytes].
LIMIT_BYTES = 512 * 2**20
#: The environment variable naming the cache folder (read by the worker processes too).
ENV = "FCSDESIGN_CACHE_DIR"
#: Values of :data:`ENV` that turn the cache off.
OFF = ("", "0", "off", "no", "false")
_PACKAGE = Path(__file__).resolve().parents[1]
_LAYOUT = "v1"


def cache_dir() -> Path | None:
    """The cache folder, or None when the cache is off (module docstring)."""
    env = os.environ.get(ENV)
    if env is not None:
        return None if env.strip().lower() in OFF else Path(env).expanduser()
    base = os.environ.get("XDG_CACHE_HOME")
    if not base:
        try:
            base = Path.home() / ".cache"
        except RuntimeError:  # no home folder: no cache
            return None
    return Path(base) / "fcsdesign"


@contextlib.contextmanager
def turned_off() -> Iterator[None]:
    """The cache off for the ``with`` block and the worker processes started in it."""
    old = os.environ.get(ENV)
    os.environ[ENV] = "off"
    try:
        yield
    finally:
        if old is None:
            os.environ.pop(ENV, None)
        else:
            os.environ[ENV] = old


def _digest_package() -> str:
    """SHA-256 of every file of the installed fcsdesign package (code, templates, styles)."""
    h = hashlib.sha256(__version__.encode())
    for p in sorted(_PACKAGE.rglob("*")):
        if p.is_file() and "__pycache__" not in p.parts:
            h.update(p.relative_to(_PACKAGE).as_posix().encode() + b"\0")
            h.update(hashlib.sha256(p.read_bytes()).digest())
    return h.hexdigest()


_PACKAGE_DIGEST = _digest_package()  # as imported: the code this process runs


def _package_digest() -> str:
    return _PACKAGE_DIGEST


@functools.lru_cache(maxsize=256)
def _file_digest(path: str, mtime_ns: int, size: int) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _sources_digest(sources: set[str]) -> str:
    """The digests of the source files outside the package that define the functions and
    classes of a call (a design script's plotting function, its data classes), each read
    again when the file changed (its modification time or size)."""
    out = []
    for f in sorted(sources):
        src = Path(f).resolve()
        if _PACKAGE in src.parents:
            continue  # in the package digest
        try:
            st = src.stat()
            out.append(f"{src}:{_file_digest(str(src), st.st_mtime_ns, st.st_size)}")
        except OSError:
            raise Unfingerprintable(f"source {f} unreadable") from None
    return "\n".join(out)


@functools.lru_cache(maxsize=4)
def _versions(*dists: str) -> str:
    out = []
    for d in dists:
        try:
            out.append(f"{d}={importlib.metadata.version(d)}")
        except importlib.metadata.PackageNotFoundError:
            out.append(f"{d}=none")
    return ";".join(out)


#: rc settings that do not change a saved figure (the GUI, the interactive keys).
_NOT_DRAWN = ("backend", "interactive", "toolbar", "keymap.", "webagg.", "tk.", "macosx.",
              "savefig.directory", "figure.raise_window")


def _rc_digest() -> str:
    items = sorted((k, repr(v)) for k, v in matplotlib.rcParams.items()
                   if not k.startswith(_NOT_DRAWN))
    return hashlib.sha256(repr(items).encode()).hexdigest()


def _path(kind: str, key: str) -> Path | None:
    root = cache_dir()
    return None if root is None else root / _LAYOUT / kind / key[:2] / f"{key}.{kind}"


def _load(path: Path | None, magic: bytes, end: bytes) -> bytes | None:
    """The entry at ``path`` when it is whole (begins with ``magic``, ends with ``end``)."""
    if path is None:
        return None
    try:
        data = path.read_bytes()
    except OSError:
        return None
    if not (data.startswith(magic) and data.rstrip().endswith(end)):
        return None
    with contextlib.suppress(OSError):  # a read-only cache is still read
        os.utime(path)  # recently used: kept by prune()
    return data


def _store(path: Path | None, data: bytes) -> None:
    if path is not None:
        try:
            files.atomic_write(path, data)
        except FcsError:
            pass  # a read-only or full cache: the report goes on without it


_PNG = (b"\x89PNG\r\n\x1a\n", b"IEND\xaeB`\x82")
_PDF = (b"%PDF", b"%%EOF")


def figure_key(call: Callable[[], Any]) -> str | None:
    """The cache key of the figure ``call()`` draws, or None when it has none."""
    sources: set[str] = set()
    try:
        return fingerprint(("png", fingerprint(call, sources), _sources_digest(sources),
                            _package_digest(), _versions("matplotlib", "numpy", "pillow"),
                            _rc_digest()))
    except Exception:  # noqa: BLE001 - Unfingerprintable, or an argument that fails to read
        return None


def png(figure: Any) -> bytes:
    """The report PNG (:func:`fcsdesign.report.raster.figure_png`) of ``figure``: a matplotlib
    Figure (drawn now, left open for its caller), or a call that draws one, whose PNG comes
    from the cache when it holds it. A figure drawn here is dropped, not cleared: no one else
    holds it, and clearing builds every axes anew first (a tenth of a report's figure time)."""
    if not callable(figure):
        return figure_png(figure)
    key = figure_key(figure)
    path = None if key is None else _path("png", key)
    data = _load(path, *_PNG)
    if data is None:
        data = figure_png(figure())
        _store(path, data)
    return data


def figure_block(name: str, caption: str, figure: Any) -> FigureBlock:
    """A report figure block of ``figure`` (a Figure, or the call that draws it), its PNG
    from :func:`png`."""
    return FigureBlock(name, caption, png(figure), figure)


#: The names WeasyPrint loads HarfBuzz and its subset library by (weasyprint/text/ffi.py).
_HARFBUZZ = ("libharfbuzz-0", "harfbuzz", "harfbuzz-0.0", "libharfbuzz.so.0",
             "libharfbuzz.0.dylib", "libharfbuzz-0.dll")
_HARFBUZZ_SUBSET = ("libharfbuzz-subset-0", "harfbuzz-subset", "harfbuzz-subset-0.0",
                    "libharfbuzz-subset.so.0", "libharfbuzz-subset.0.dylib",
                    "libharfbuzz-subset-0.dll")


def _library(names: tuple[str, ...]) -> ctypes.CDLL | None:
    """The first of ``names`` that loads as such, else as ``ctypes.util.find_library`` finds
    it (the two ways cffi's ``dlopen`` tries a name), or None."""
    for find in (lambda name: name, ctypes.util.find_library):
        for name in names:
            if found := find(name):
                try:
                    return ctypes.CDLL(found)
                except OSError:
                    pass
    return None


@functools.lru_cache(maxsize=1)
def _font_subsetter() -> str:
    """Which library WeasyPrint subsets the fonts with, by its own rule (weasyprint/pdf/
    fonts.py): HarfBuzz (with its version) where its subset library loads and HarfBuzz is
    4.1.0 or newer, else fontTools. The two give different PDF bytes of the same pages."""
    hb = _library(_HARFBUZZ)
    if hb is None or _library(_HARFBUZZ_SUBSET) is None:
        return "fonttools"
    hb.hb_version_string.restype = ctypes.c_char_p
    if not hb.hb_version_atleast(4, 1, 0):
        return "fonttools"
    return f"harfbuzz {hb.hb_version_string().decode()}"


@functools.lru_cache(maxsize=2)  # a report's HTML is looked up, then stored on a miss
def _html_digest(html: str) -> str:
    return fingerprint(html)


def _pdf_path(html: str) -> Path | None:
    key = fingerprint(("pdf", _html_digest(html), _package_digest(), _font_subsetter(),
                       _versions("weasyprint", "pydyf", "fonttools", "tinycss2")))
    return _path("pdf", key)


def stored_pdf(html: str) -> bytes | None:
    """The WeasyPrint PDF of ``html`` if the cache holds it (WeasyPrint is not loaded)."""
    return _load(_pdf_path(html), *_PDF)


def pdf(html: str, make: Callable[[str], bytes]) -> bytes:
    """The PDF ``make(html)`` prints (WeasyPrint), from the cache when it holds it."""
    path = _pdf_path(html)
    data = _load(path, *_PDF)
    if data is None:
        data = make(html)
        _store(path, data)
    return data


def prune(limit: int = LIMIT_BYTES) -> int:
    """Remove the least recently used entries when the cache exceeds ``limit`` bytes, down to
    three quarters of it; the number removed (0 where the folder cannot be read)."""
    root = cache_dir()
    entries = []
    try:
        if root is None or not (root / _LAYOUT).is_dir():
            return 0
        for p in (root / _LAYOUT).rglob("*.*"):
            with contextlib.suppress(OSError):
                st = p.stat()
                entries.append((st.st_mtime, st.st_size, p))
    except OSError:
        return 0
    total = sum(e[1] for e in entries)
    if total <= limit:
        return 0
    removed = 0
    for _, size, p in sorted(entries, key=lambda e: e[0]):
        if total <= limit * 3 // 4:
            break
        try:
            p.unlink()
        except OSError:
            continue
        total -= size
        removed += 1
    return removed


__all__ = ["ENV", "LIMIT_BYTES", "cache_dir", "figure_block", "figure_key", "pdf", "png", "prune",
           "stored_pdf", "turned_off"]
