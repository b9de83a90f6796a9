"""The coupled 9-state plant [u v w p q r phi theta psi] and its modal analysis.

Acceptance (issue 16): for an airplane whose motions split (built from the longitudinal and
lateral data of a file), the coupled modes equal the longitudinal and lateral ones to 1e-9.
A published coupled matrix (``coupled:`` block) is reordered and converted to SI exactly.
"""

from __future__ import annotations

import numpy as np
import pytest
import yaml

import fcsdesign
from fcsdesign.analysis.coupled_modes import coupled_modes, matched_eigenvalue_error
from fcsdesign.conventions import COUPLED_STATES
from fcsdesign.errors import DataError, DesignError
from fcsdesign.plant.coupled import coupled
from fcsdesign.units import FT
from tests.conftest import DATA

FILES = ["navion.yaml", "b747_cruise.yaml", "b737_cruise_jsbsim.yaml"]


@pytest.mark.parametrize("name", FILES)
def test_decoupled_airplane_coupled_modes_equal_lon_lat(name):
    a = fcsdesign.load_aircraft(DATA / name)
    sys = coupled(a)
    assert tuple(sys.state_labels) == COUPLED_STATES
    assert sys.axis == "coupled" and sys.aircraft is a and sys.condition is a.condition()
    assert set(sys.input_labels) <= {"delta_e", "delta_t", "delta_a", "delta_r"}
    lon, lat = fcsdesign.longitudinal(a), fcsdesign.lateral(a)
    eig = np.linalg.eigvals(sys.A)
    split = np.concatenate([np.linalg.eigvals(lon.A), np.linalg.eigvals(lat.A), [0.0]])
    assert matched_eigenvalue_error(eig, split) < 1e-9
    assert matched_eigenvalue_error(split, eig) < 1e-9
    t = coupled_modes(sys)
    for table in (fcsdesign.modes(lon), fcsdesign.modes(lat)):
        for m in table.modes:
            cm = t.get(m.name)
            assert cm is not None, m.name
            assert max(abs(x - y) for x, y in zip(m.eigenvalues, cm.mode.eigenvalues,
                                                  strict=True)) < 1e-9
            assert cm.coupling < 1e-9
            assert cm.kind == ("longitudinal" if table is not None and m.name in
                               ("short_period", "phugoid") else "lateral")
    assert t.max_coupling < 1e-9
    heading = [m for m in t.modes if m.kind == "heading"]
    assert len(heading) == 1 and abs(heading[0].mode.eigenvalues[0]) < 1e-9


def _coupled_doc(a, order, cross=0.0):
    """A coupled: block (US units, printed in ``order``) from the Navion's split plant."""
    sys = coupled(a)
    A, B = np.asarray(sys.A).copy(), np.asarray(sys.B)
    if cross:
        i = COUPLED_STATES.index
        A[i("p"), i("w")] = cross  # roll from heave and pitch from sideslip: a two-way
        A[i("q"), i("v")] = cross  # coupling (one-way terms leave the modes split)
    idx = [COUPLED_STATES.index(s) for s in order]
    s = np.array([1 / FT if x in ("u", "v", "w") else 1.0 for x in order])  # SI -> ft
    Ap = s[:, None] * A[np.ix_(idx, idx)] / s[None, :]
    Bp = s[:, None] * B[idx]
    return A, B, {"form": "matrices", "axes": "stability", "states": list(order),
                  "inputs": list(sys.input_labels), "A": Ap.tolist(), "B": Bp.tolist(),
                  "source": "test: the Navion's split plant, printed in another order"}


def _write(tmp_path, block, aileron_sign="workbench"):
    raw = yaml.safe_load((DATA / "navion.yaml").read_text())
    raw["aileron_sign"] = aileron_sign
    c = raw["conditions"]["sea_level_cruise"]
    c.pop("longitudinal")
    c.pop("lateral")
    c["coupled"] = block
    p = tmp_path / "coupled.yaml"
    p.write_text(yaml.safe_dump(raw, sort_keys=False))
    return p


def test_published_coupled_block_roundtrip(tmp_path):
    a = fcsdesign.load_aircraft(DATA / "navion.yaml")
    order = ["theta", "phi", "p", "q", "r", "u", "v", "w", "psi"]
    A, B, block = _coupled_doc(a, order, cross=0.02)
    b = fcsdesign.load_aircraft(_write(tmp_path, block))
    cond = b.condition()
    assert cond.has("coupled") and not cond.has("longitudinal")
    sys = coupled(b)
    assert sys.origin == "matrices"
    assert np.allclose(sys.A, A, rtol=1e-12, atol=1e-12)
    assert np.allclose(sys.B, B, rtol=1e-12, atol=1e-12)
    assert cond.coupled_plant.printed_states == tuple(order)
    t = coupled_modes(sys)
    assert t.max_coupling > 1e-3  # the heave-to-roll term mixes the sets
    with pytest.raises(DesignError, match="no longitudinal data"):
        fcsdesign.longitudinal(b)
    # a file in Etkin's aileron convention has its delta_a column negated on load
    e = coupled(fcsdesign.load_aircraft(_write(tmp_path, block, aileron_sign="etkin")))
    ia = list(e.input_labels).index("delta_a")
    assert np.allclose(np.asarray(e.B)[:, ia], -B[:, ia], rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("edit,key,text", [
    (lambda blk: blk.update(states=blk["states"][:-1] + ["u"]), "coupled", "each of"),
    (lambda blk: blk.update(A=blk["A"][:-1]), "coupled", "A of shape 9x9"),
    (lambda blk: blk.update(inputs=["delta_x"] + blk["inputs"][1:]), "inputs.0", "one of"),
])
def test_bad_coupled_blocks(tmp_path, edit, key, text):
    a = fcsdesign.load_aircraft(DATA / "navion.yaml")
    _, _, block = _coupled_doc(a, list(COUPLED_STATES))
    edit(block)
    with pytest.raises(DataError) as e:
        fcsdesign.load_aircraft(_write(tmp_path, block))
    assert e.value.key.startswith("conditions.sea_level_cruise.coupled")
    assert e.value.key.endswith(key) and text in e.value.expected


def test_coupled_needs_data():
    a = fcsdesign.load_aircraft(DATA / "navion.yaml")
    from dataclasses import replace
    cond = replace(a.condition(), lateral_plant=None, derivatives={
        k: v for k, v in a.condition().derivatives.items() if k[0] not in "YLN"})
    with pytest.raises(DesignError, match="coupled plant needs"):
        coupled(cond)
