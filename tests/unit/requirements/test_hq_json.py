"""The JSON form of an HQ evaluation follows docs/hq-json.md (issue 7, step 5)."""

import json
import math

import pytest

from fcsdesign.requirements import evaluate_condition

B747 = "aircraft_data/b747_cruise.yaml"
# issue 13 adds "phase" (str or None), "not_computed" (list of ids) and "headline" (str) to the
# documented top level; the six keys of issue 7 keep their types
TOP = {"aircraft": str, "condition": str, "class": str, "category": str, "level": int,
       "requirements": list, "phase": (str, type(None)), "not_computed": list, "headline": str}
REQUIRED = {"id": str, "clause": str, "units": str, "applies": bool, "bounds": dict, "note": str}
EXTRA = {"source": str, "margin": (float, type(None)), "on_boundary": bool, "confidence": str,
         "inputs": dict}


@pytest.fixture(scope="module", params=[{}, {"category": "A"}, {"category": "C", "mil_class": "IV",
                                                                "phase": "PA"}])
def doc(request):
    text = json.dumps(evaluate_condition(B747, **request.param).to_dict(), allow_nan=False)
    return json.loads(text)


def test_top_level_keys_exactly(doc):
    assert set(doc) == set(TOP)
    for k, t in TOP.items():
        assert isinstance(doc[k], t), k
    assert doc["level"] in (1, 2, 3, 4)


def test_requirement_entries(doc):
    ids = [r["id"] for r in doc["requirements"]]
    assert len(ids) == len(set(ids))
    for r in doc["requirements"]:
        assert set(r) == set(REQUIRED) | set(EXTRA) | {"mode", "value", "level"}
        for k, t in {**REQUIRED, **EXTRA}.items():
            assert isinstance(r[k], t), (r["id"], k)
        assert r["mode"] is None or isinstance(r["mode"], str)
        assert r["value"] is None or (isinstance(r["value"], float) and math.isfinite(r["value"]))
        assert r["level"] in (1, 2, 3, 4, None)
        if r["level"] is None:
            assert r["note"].startswith(("does not apply", "not computable")), r["id"]
            assert r["applies"] == r["note"].startswith("not computable")
        if not r["applies"]:
            assert r["level"] is None
        for key, b in r["bounds"].items():
            assert key in ("level_1", "level_2", "level_3")
            assert {"min", "max"} <= set(b)
            for edge in ("min", "max"):
                assert b[edge] is None or isinstance(b[edge], float) or b[edge] in ("inf", "-inf")


def test_level_is_worst_applicable(doc):
    levels = [r["level"] for r in doc["requirements"] if r["applies"] and r["level"] is not None]
    assert doc["level"] == max(levels)


def test_str_is_a_table():
    text = str(evaluate_condition(B747))
    head = text.splitlines()[1]
    for col in ("requirement", "clause", "value", "Level", "bound"):
        assert col in head
    assert "dutch_roll_damping" in text and "Level of the condition: 3" in text


def test_hq_report_for_the_cli():
    from fcsdesign.requirements import hq_report

    doc = json.loads(hq_report(B747, as_json=True))
    assert (doc["class"], doc["category"], doc["level"]) == ("III", "B", 3)  # from the file
    assert json.loads(hq_report(B747, category="A", as_json=True))["category"] == "A"
    assert hq_report(B747).startswith("MIL-F-8785C: Boeing 747")
