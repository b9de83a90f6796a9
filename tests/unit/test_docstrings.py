"""Every public name of ``fcsdesign.__all__`` has a numpydoc docstring with Parameters (every
argument of its signature documented, nothing extra) and, for a function, Returns (issue 18
item 2). The same check as python-control's ``control/tests/docstrings_test.py``, on
:mod:`numpydoc.docscrape`; the docs build renders these sections into the API reference."""

from __future__ import annotations

import inspect
from pathlib import Path

import pytest
from numpydoc import docscrape

import fcsdesign


def _public():
    for name in fcsdesign.__all__:
        obj = getattr(fcsdesign, name)
        if inspect.ismodule(obj):
            for sub in getattr(obj, "__all__", ()):
                yield f"{name}.{sub}", getattr(obj, sub)
        elif callable(obj):
            yield name, obj


PUBLIC = dict(_public())


def _documented(section) -> set[str]:
    names: set[str] = set()
    for p in section:
        for n in p.name.split(","):
            names.add(n.strip().lstrip("*"))
    return names


def _arguments(obj) -> set[str]:
    fn = obj.__init__ if inspect.isclass(obj) else obj
    try:
        sig = inspect.signature(fn)
    except (TypeError, ValueError):
        return set()
    return {p.name for p in sig.parameters.values()
            if p.name not in ("self", "cls") and not p.name.startswith("_")}  # private fields


def test_the_public_api_is_covered():
    assert len(PUBLIC) >= 45
    assert {"modes", "ModeTable", "margins", "blocks.washout", "load_aircraft"} <= set(PUBLIC)


@pytest.mark.parametrize("name", sorted(PUBLIC))
def test_numpydoc_parameters_and_returns(name):
    obj = PUBLIC[name]
    assert inspect.getdoc(obj), f"{name}: no docstring"
    doc = (docscrape.ClassDoc(obj, config={"show_class_members": False})
           if inspect.isclass(obj) else docscrape.FunctionDoc(obj))
    assert doc["Summary"], f"{name}: no one-line summary"
    args = _arguments(obj)
    if inspect.isclass(obj) and issubclass(obj, Exception) and not args - {"args", "kwargs"}:
        args = set()  # a plain exception: its message
    documented = _documented(doc["Parameters"])
    if args:
        assert doc["Parameters"], f"{name}: no Parameters section"
        missing = args - documented - {"args", "kwargs"} | (args & {"args", "kwargs"}) - documented
        assert not missing, f"{name}: parameters not documented: {sorted(missing)}"
        extra = documented - args
        assert not extra, f"{name}: documented but not in the signature: {sorted(extra)}"
    if not inspect.isclass(obj):
        assert doc["Returns"] or doc["Yields"], f"{name}: no Returns section"


def test_the_api_reference_lists_every_public_name():
    """docs/api.md has an autosummary entry (a page) for every name checked above."""
    text = (Path(__file__).resolve().parents[2] / "docs" / "api.md").read_text()
    entries = {line.strip() for line in text.splitlines() if line.startswith("   ")}
    missing = sorted(set(PUBLIC) - entries)
    assert not missing, f"docs/api.md lacks {missing}"
