"""The notebooks of ``examples/`` are committed without outputs (issue 18 item 4): the docs
build executes them (myst-nb, a time limit per notebook, docs/_ext/fcsdocs.py), so a stored
output could only be stale. Strip with ``jupyter nbconvert --clear-output --inplace`` or
``nbstripout``."""

from __future__ import annotations

import json

import pytest

from tests.conftest import ROOT

NOTEBOOKS = sorted((ROOT / "examples").glob("*.ipynb"))


def test_the_four_notebooks_are_there():
    assert [p.stem[:2] for p in NOTEBOOKS] == ["01", "02", "03", "04"]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_notebook_has_no_outputs(path):
    nb = json.loads(path.read_text(encoding="utf-8"))
    assert nb["metadata"]["kernelspec"]["name"] == "python3"
    code = [c for c in nb["cells"] if c["cell_type"] == "code"]
    assert code, "no code cell"
    for i, c in enumerate(code):
        assert c.get("outputs") == [], f"{path.name}: code cell {i} has outputs"
        assert c.get("execution_count") is None, f"{path.name}: code cell {i} was executed"
