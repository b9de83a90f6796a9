"""Load design scripts by path and evaluate them, one failure never stopping the others.

A design script (``controllers/x.py``) exposes ``design(aircraft=None, condition=None, ...)``
returning a :class:`~fcsdesign.design.Design`. :func:`run_script` imports it by path
(``importlib.util.spec_from_file_location``, with its folder on ``sys.path`` so that it may
import its neighbours), builds the design and evaluates it once; errors become a message in
the :class:`ScriptOutcome`, never a traceback. Whatever a script prints goes to stderr, so that
stdout holds only the command's own output (``check --json``).
"""

from __future__ import annotations

import glob
import importlib.util
import inspect
import os
import sys
from collections.abc import Callable, Iterable, Iterator, Sequence
from contextlib import contextmanager, redirect_stdout
from dataclasses import dataclass, replace
from pathlib import Path
from types import ModuleType
from typing import Any

from fcsdesign.design.evaluate import evaluate as evaluate_design
from fcsdesign.design.model import Design
from fcsdesign.errors import FcsError, message


class ScriptError(FcsError):
    """A design script could not be loaded or did not give a Design."""


@dataclass(frozen=True)
class ScriptOutcome:
    """A design script run: the design and its evaluation, or the error message."""

    script: str  # as shown (relative to the working directory when inside it)
    name: str
    path: str = ""  # the path as given, for reading the file
    design: Any = None
    result: Any = None
    error: str | None = None

    @property
    def ok(self) -> bool:
        return self.error is None


def display_path(path: str | os.PathLike) -> str:
    """``path`` relative to the working directory when inside it (no host-specific prefix)."""
    p = Path(path)
    try:
        return p.resolve().relative_to(Path.cwd().resolve()).as_posix()
    except ValueError:
        return p.name if p.is_absolute() else p.as_posix()


def catalogue(folder: str | os.PathLike = "controllers") -> list[Path]:
    """Every ``*.py`` design script in ``folder`` (sorted; ``_private.py`` files skipped)."""
    paths = sorted(Path(p) for p in glob.glob(os.path.join(os.fspath(folder), "*.py")))
    return [p for p in paths if not p.name.startswith("_")]


@contextmanager
def _on_path(folder: Path) -> Iterator[None]:
    entry = str(folder)
    added = entry not in sys.path
    if added:
        sys.path.insert(0, entry)
    try:
        yield
    finally:
        if added and entry in sys.path:
            sys.path.remove(entry)


def load_script(path: str | os.PathLike) -> ModuleType:
    """Import a design script by path; it must define a callable ``design``."""
    p = Path(path)
    if not p.is_file():
        raise ScriptError(f"{p}: no such design script; expected a path like "
                          "controllers/pitch_attitude.py")
    if p.suffix != ".py":
        raise ScriptError(f"{p}: not a Python file; expected a design script (*.py)")
    modname = f"fcsdesign_script_{p.stem}"
    spec = importlib.util.spec_from_file_location(modname, p)
    if spec is None or spec.loader is None:
        raise ScriptError(f"{p}: cannot be imported")
    module = importlib.util.module_from_spec(spec)
    sys.modules[modname] = module  # dataclasses and pickling look the module up here
    with _on_path(p.resolve().parent):
        try:
            spec.loader.exec_module(module)
        except FcsError:
            raise
        except SyntaxError as exc:
            raise ScriptError(f"{p}: syntax error at line {exc.lineno}: {exc.msg}") from None
    fn = getattr(module, "design", None)
    if not callable(fn):
        raise ScriptError(f"{p}: defines no design() function; expected "
                          "`def design(aircraft=None, condition=None, gains=None) -> Design`")
    return module


def build_design(module: ModuleType, path: str | os.PathLike, aircraft: Any = None,
                 condition: str | None = None) -> Any:
    """Call the script's ``design`` with the keywords it accepts; check it gives a Design."""
    fn: Callable = module.design
    kwargs: dict[str, Any] = {}
    try:
        params = inspect.signature(fn).parameters
    except (TypeError, ValueError):
        params = {}
    var_kw = any(p.kind is inspect.Parameter.VAR_KEYWORD for p in params.values())
    for key, value in (("aircraft", aircraft), ("condition", condition)):
        if key in params or var_kw:
            kwargs[key] = value
        elif value is not None:
            raise ScriptError(f"{path}: design() takes no {key!r} argument; expected "
                              f"design(aircraft=None, condition=None, ...)")
    with _on_path(Path(path).resolve().parent):
        d = fn(**kwargs)
    if not isinstance(d, Design):
        raise ScriptError(f"{path}: design() returned {type(d).__name__}; expected a "
                          "fcsdesign.design.Design")
    return d


def run_script(path: str | os.PathLike, aircraft: Any = None, condition: str | None = None,
               evaluate: bool = True) -> ScriptOutcome:
    """Load, build and (optionally) evaluate one design script; errors become a message."""
    shown = display_path(path)
    name = Path(path).stem
    design = None
    try:
        # a script's own prints go to stderr: stdout carries the command's output (--json)
        with redirect_stdout(sys.stderr):
            module = load_script(path)
            design = build_design(module, path, aircraft, condition)
            result = evaluate_design(design) if evaluate else None
    except KeyboardInterrupt:
        raise
    except BaseException as exc:  # noqa: BLE001 - reported per script, never a traceback
        if isinstance(exc, SystemExit):
            msg = f"design script called sys.exit({exc.code!r})"
        else:
            msg = message(exc)
        if not msg.startswith((f"{shown}:", f"{path}:")):
            msg = f"{shown}: {msg}"
        return ScriptOutcome(shown, design.name if design is not None else name, str(path),
                             design, None, msg)
    return ScriptOutcome(shown, design.name, str(path), design, result, None)


@dataclass(frozen=True)
class Verdict:
    """What ``check`` reads of an evaluated design, small enough to come back from a worker
    process: every requirement row (:class:`~fcsdesign.design.CheckResult`) and the
    ``check --json`` entry."""

    checks: tuple[Any, ...]  # CheckResult rows
    entry: dict[str, Any]

    @property
    def passed(self) -> bool:
        return all(c.passed for c in self.checks)

    @property
    def failures(self) -> tuple:
        return tuple(c for c in self.checks if not c.passed)

    def to_dict(self) -> dict:
        return self.entry


def verdict(o: ScriptOutcome) -> ScriptOutcome:
    """``o`` with its evaluation reduced to a :class:`Verdict` (and no design); an error in
    evaluating the requirements becomes the outcome's error message."""
    if not o.ok:
        return replace(o, design=None)
    try:
        v = Verdict(tuple(o.result.checks), o.result.to_dict())
    except KeyboardInterrupt:
        raise
    except Exception as exc:  # noqa: BLE001 - reported per script, never a traceback
        return replace(o, design=None, result=None, error=f"{o.script}: {message(exc)}")
    return replace(o, design=None, result=v)


def run_scripts(paths: Sequence[str | os.PathLike], aircraft: Any = None,
                condition: str | None = None, evaluate: bool = True,
                progress: Callable[[int, int, str], None] | None = None
                ) -> Iterable[ScriptOutcome]:
    """:func:`run_script` over ``paths`` in order, calling ``progress(i, n, script)`` first."""
    n = len(paths)
    for i, p in enumerate(paths, 1):
        if progress is not None:
            progress(i, n, Path(p).stem)
        yield run_script(p, aircraft, condition, evaluate)


def stderr_progress(verb: str, ellipsis: bool = True) -> Callable[[int, int, str], None]:
    """A progress callback printing ``[i/n] verb name ...`` on stderr."""
    tail = " ..." if ellipsis else ""

    def report(i: int, n: int, name: str) -> None:
        print(f"[{i}/{n}] {verb} {name}{tail}", file=sys.stderr, flush=True)

    return report
