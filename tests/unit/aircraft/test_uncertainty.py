"""The uncertainty model: file format, sampler statistics, corners, and how a sample perturbs
a condition (derivative and matrices forms), with the stacked fast path equal to building
each perturbed plant (fcsdesign.longitudinal / lateral, the reference).

Mappings checked by hand: a nondimensional coefficient changes its dimensional derivative
by Etkin & Reid (1996) Tables 4.4/4.5 (M_w = 1/2 rho u0 S cbar Cm_alpha; Z_u = -rho u0 S
C_W0 cos(theta0) + 1/2 rho u0 S CZ_u); a published entry of row q is M/Iy.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from fcsdesign import lateral, load_aircraft, longitudinal
from fcsdesign.aircraft.derivatives import longitudinal_from_nondim
from fcsdesign.aircraft.uncertainty import (
    Group,
    Spread,
    UncertaintyModel,
    default_uncertainty,
    load_uncertainty,
    perturb,
    perturbed_data,
)
from fcsdesign.errors import DataError, DesignError
from fcsdesign.plant.perturbed import perturbed_plants
from tests.conftest import DATA

C172 = DATA / "c172p_cruise_jsbsim.yaml"
B737 = DATA / "b737_cruise_jsbsim.yaml"


def _one(key: str, kind: str = "relative", value: float = 0.1, **kw) -> UncertaintyModel:
    return UncertaintyModel("one", (Spread(key, kind, value, **kw),))


def _corner_plus(model: UncertaintyModel):
    """The sample with every corner parameter at +1 spread."""
    c = model.corners(list(model.keys))
    return c.take(np.flatnonzero((c.u > 0).all(axis=1)))


# ------------------------------------------------------------------------------ the file
def test_default_file_loads_with_its_sources():
    m = default_uncertainty()
    assert m.source and "Ferreres" in m.source and "Kirschbaum" in m.source
    assert m.spread("Cm_alpha").value == 0.10 and m.spread("Cm_alpha").distribution == "uniform"
    assert m.spread("Cm_q").value == 0.20  # rate derivatives: judgement, twice the source
    assert set(m.corner_keys) == {"Cn_beta", "Cn_r", "Cn_dr", "Cm_alpha", "Cm_q", "Cm_de"}
    assert len(m.corners()) == 64
    assert "Cm_alpha" in str(m) and m.to_dict()["parameters"]


@pytest.mark.parametrize("text, key", [
    ("format: fcsdesign-uncertainty/1\nparameters: {Cm_alfa: {relative: 0.1}}\n",
     "parameters.Cm_alfa"),
    ("format: fcsdesign-uncertainty/1\nparameters: {Cm_alpha: {relative: -0.1}}\n",
     "parameters.Cm_alpha.relative"),
    ("format: fcsdesign-uncertainty/1\nparameters: {Cm_alpha: {relative: 0.1, "
     "absolute: 1.0}}\n", "parameters.Cm_alpha"),
    ("format: fcsdesign-uncertainty/1\nparameters: {Cm_alpha: {relative: 0.1}, "
     "M_w: {relative: 0.1}}\n", "parameters.M_w"),
    ("format: fcsdesign-uncertainty/1\nparameters: {Cm_alpha: {relative: 0.1}, "
     "Cm_q: {relative: 0.1}, Cn_r: {relative: 0.1}}\n"
     "groups: [{name: g, parameters: [Cm_alpha, Cm_q, Cn_r], correlation: -0.9}]\n",
     "groups.g.correlation"),
    ("format: fcsdesign-uncertainty/1\nparameters: {Cm_alpha: {relative: 0.1}}\n"
     "groups: [{name: g, parameters: [Cm_alpha, Cm_q], shared: true}]\n",
     "groups.g.parameters"),
    ("format: fcsdesign-uncertainty/1\nparameters: {Cm_alpha: {relative: 0.1, "
     "distribution: gaussian}}\n", "parameters.Cm_alpha.distribution"),
    ("format: fcsdesign-uncertainty/2\nparameters: {Cm_alpha: {relative: 0.1}}\n", "format"),
])
def test_bad_files_raise_data_errors_naming_the_key(tmp_path, text, key):
    p = tmp_path / "u.yaml"
    p.write_text(text)
    with pytest.raises(DataError) as err:
        load_uncertainty(p)
    assert err.value.key == key and str(p) in str(err.value)


# ------------------------------------------------------------------------------ sampling
def test_samples_are_reproducible_with_a_seed():
    m = default_uncertainty()
    a, b, c = m.sample(50, seed=7), m.sample(50, seed=7), m.sample(50, seed=8)
    np.testing.assert_array_equal(a.u, b.u)
    assert not np.array_equal(a.u, c.u)
    assert a.u.shape == (50, len(m.keys)) and len(a) == 50


def test_marginals_and_truncation():
    """Uniform deviates lie in [-1, 1] with variance 1/3; normal ones have unit variance and
    a truncated normal never exceeds its bound. 20 000 draws: the standard errors of the
    means and variances are below 0.01, the tolerances are 4 of them."""
    m = UncertaintyModel("m", (Spread("Cm_alpha", "relative", 0.1, "uniform"),
                               Spread("Cn_beta", "relative", 0.1, "normal"),
                               Spread("Cl_p", "relative", 0.1, "normal", truncate=1.5)))
    u = m.sample(20_000, seed=3).u
    assert np.abs(u[:, 0]).max() <= 1.0
    assert u[:, 0].var() == pytest.approx(1 / 3, abs=0.01)
    assert u[:, 1].mean() == pytest.approx(0.0, abs=0.03)
    assert u[:, 1].var() == pytest.approx(1.0, abs=0.04)
    assert np.abs(u[:, 2]).max() <= 1.5 + 1e-12
    # variance of a normal truncated at +-c: 1 - 2 c phi(c) / (2 Phi(c) - 1)
    c = 1.5
    phi = math.exp(-c * c / 2) / math.sqrt(2 * math.pi)
    var = 1 - 2 * c * phi / math.erf(c / math.sqrt(2))
    assert u[:, 2].var() == pytest.approx(var, abs=0.02)


def test_correlated_and_shared_groups():
    m = UncertaintyModel("m", (Spread("Cn_beta", "relative", 0.1),
                               Spread("Cn_r", "relative", 0.2),
                               Spread("Cn_dr", "relative", 0.1, "uniform"),
                               Spread("CY_dr", "relative", 0.1, "uniform")),
                         groups=(Group("dir", ("Cn_beta", "Cn_r"), 0.6),
                                 Group("rudder", ("Cn_dr", "CY_dr"), 1.0)))
    smp = m.sample(20_000, seed=5)
    u = smp.u
    assert np.corrcoef(u[:, 0], u[:, 1])[0, 1] == pytest.approx(0.6, abs=0.03)
    np.testing.assert_array_equal(u[:, 2], u[:, 3])  # one shared draw
    np.testing.assert_allclose(smp.deltas[:, 1], 0.2 * u[:, 1])


def test_corners_enumerate_every_sign_combination():
    m = UncertaintyModel("m", (Spread("Cn_beta", "relative", 0.1),
                               Spread("Cn_r", "relative", 0.2),
                               Spread("Cn_dr", "relative", 0.1),
                               Spread("CY_dr", "relative", 0.1)),
                         groups=(Group("rudder", ("Cn_dr", "CY_dr"), 1.0),))
    c = m.corners(["Cn_beta", "Cn_r", "Cn_dr"], level=2.0)
    assert len(c) == 8 and c.kind == "corners"
    assert len({tuple(row) for row in c.u}) == 8
    assert set(np.unique(c.u[:, :3])) == {-2.0, 2.0}
    np.testing.assert_array_equal(c.u[:, 2], c.u[:, 3])  # the shared group moves as one
    with pytest.raises(DesignError, match="no parameter 'Cm_q'"):
        m.corners(["Cm_q"])


# ------------------------------------------------------------------------------ application
def test_nondimensional_spreads_map_through_etkin_table_4_4(b747):
    """+10 % on Cm_alpha gives exactly +10 % on M_w; +10 % on CZ_u gives the Table 4.4 Z_u of
    CZ_u * 1.1 (its weight term -rho u0 S C_W0 cos(theta0) unchanged); +0.05 absolute on
    Cn_beta adds 1/2 rho u0 S b * 0.05 to N_v."""
    cond = b747.condition()
    d0 = cond.derivatives
    c1 = perturb(cond, _corner_plus(_one("Cm_alpha")), 0)
    assert c1.derivatives["M_w"] == pytest.approx(1.1 * d0["M_w"], rel=1e-14)
    assert c1.derivatives["Z_w"] == d0["Z_w"]
    c2 = perturb(cond, _corner_plus(_one("CZ_u")), 0)
    g = cond.geometry
    want = longitudinal_from_nondim({"CZ_u": -0.1060 * 1.1}, cond.rho, cond.V, g.S, g.cbar,
                                    cond.CW0, cond.theta0)["Z_u"]
    assert c2.derivatives["Z_u"] == pytest.approx(want, rel=1e-12)
    c3 = perturb(cond, _corner_plus(_one("Cn_beta", "absolute", 0.05)), 0)
    assert c3.derivatives["N_v"] - d0["N_v"] == pytest.approx(
        0.5 * cond.rho * cond.V * g.S * g.b * 0.05, rel=1e-12)


def test_mass_and_inertia_spreads(b747):
    cond = b747.condition()
    m = UncertaintyModel("m", (Spread("mass", "relative", 0.03), Spread("Ixz", "absolute", 1e5),
                               Spread("Iz", "relative", 0.1)))
    c = perturb(cond, _corner_plus(m), 0)
    assert c.mass == pytest.approx(1.03 * cond.mass, rel=1e-14)
    assert c.inertia.Ixz == pytest.approx(cond.inertia.Ixz + 1e5, rel=1e-14)
    assert c.inertia.Iz == pytest.approx(1.1 * cond.inertia.Iz, rel=1e-14)
    assert c.derivatives == cond.derivatives  # inertial only: the same aerodynamics


def test_published_matrices_entries():
    """c172p (form: matrices): +10 % Cm_alpha scales the entry of row q, column w (M_w/Iy)
    by exactly 1.1 and nothing else; +10 % Iy divides the q row by 1.1; +10 % mass rescales
    the aerodynamic part of the u and w rows and keeps the kinematic entries (U0, g)."""
    cond = load_aircraft(C172).condition()
    p = cond.longitudinal_plant
    ix = {s: i for i, s in enumerate(p.states)}
    A1 = perturb(cond, _corner_plus(_one("Cm_alpha")), 0).longitudinal_plant.A
    expect = p.A.copy()
    expect[ix["q"], ix["w"]] *= 1.1
    np.testing.assert_allclose(A1, expect, rtol=1e-13, atol=1e-15)
    A2 = perturb(cond, _corner_plus(_one("Iy")), 0).longitudinal_plant.A
    np.testing.assert_allclose(A2[ix["q"], :4], p.A[ix["q"], :4] / 1.1, rtol=1e-13, atol=1e-15)
    A3 = perturb(cond, _corner_plus(_one("mass")), 0).longitudinal_plant.A
    U0, g = cond.U0, cond.g
    assert A3[ix["w"], ix["q"]] - U0 == pytest.approx((p.A[ix["w"], ix["q"]] - U0) / 1.1,
                                                      rel=1e-9, abs=1e-12)
    assert A3[ix["u"], ix["theta"]] == pytest.approx(p.A[ix["u"], ix["theta"]], rel=1e-12)
    assert A3[ix["u"], ix["theta"]] == pytest.approx(-g * math.cos(cond.theta0), rel=1e-3)
    assert A3[ix["u"], ix["u"]] == pytest.approx(p.A[ix["u"], ix["u"]] / 1.1, rel=1e-12)


def test_published_lateral_moment_rows_are_reprimed():
    """b737 lateral (matrices): +10 % on L_v (the unprimed derivative) changes the primed p
    and r rows by E^-1 [0.1 L_v; 0] with E = [[Ix, -Ixz], [-Ixz, Iz]]."""
    cond = load_aircraft(B737).condition()
    p = cond.lateral_plant
    ix = {s: i for i, s in enumerate(p.states)}
    I = cond.inertia
    E = np.array([[I.Ix, -I.Ixz], [-I.Ixz, I.Iz]])
    LN = E @ p.A[[ix["p"], ix["r"]], ix["v"]]
    A = perturb(cond, _corner_plus(_one("L_v")), 0).lateral_plant.A
    want = np.linalg.solve(E, LN + np.array([0.1 * LN[0], 0.0]))
    np.testing.assert_allclose(A[[ix["p"], ix["r"]], ix["v"]], want, rtol=1e-12)


def test_zero_perturbation_round_trips_published_plants():
    cond = load_aircraft(B737).condition()
    d = perturbed_data(cond, default_uncertainty().nominal())
    for axis, (A, B) in d.published.items():
        p = cond.longitudinal_plant if axis == "longitudinal" else cond.lateral_plant
        np.testing.assert_allclose(A[0], p.A, rtol=1e-13, atol=1e-13)
        np.testing.assert_allclose(B[0], p.B, rtol=1e-13, atol=1e-13)
    # Cm_alphadot and CZ_alphadot map to M_wdot, Z_wdot: folded into the published rows
    assert {"longitudinal: M_wdot (folded into the published rows)",
            "longitudinal: Z_wdot (folded into the published rows)"} <= set(d.not_applied)


def test_non_physical_sample_gets_a_reason(b747):
    cond = b747.condition()
    m = _one("Ixz", "absolute", 1e9)  # |Ixz| > sqrt(Ix Iz): not an inertia tensor
    plants = perturbed_plants(lateral(b747), cond, _corner_plus(m))
    assert "non-physical" in plants.reason[0] and np.isnan(plants.A[0]).all()
    with pytest.raises(DesignError, match="uncertainty sample 0: non-physical"):
        perturb(cond, _corner_plus(m), 0)


# ------------------------------------------------------------------------------ fast path
@pytest.mark.parametrize("path", ["b747_cruise", "navion", "b737_cruise_jsbsim",
                                  "c172p_cruise_jsbsim"])
def test_stacked_plants_equal_the_builders(path):
    """The fast path equals longitudinal()/lateral() of perturb(condition, samples, i), every
    option that changes the states (sideslip 'beta', heading, altitude), to 1e-12."""
    ac = load_aircraft(DATA / f"{path}.yaml")
    cond = ac.condition()
    samples = default_uncertainty().sample(12, seed=4)
    for build, kw in ((lateral, {}), (lateral, {"sideslip": "beta", "heading": True}),
                      (longitudinal, {}), (longitudinal, {"altitude": True})):
        axis = "lateral" if build is lateral else "longitudinal"
        if not cond.has(axis):
            continue
        st = perturbed_plants(build(cond, **kw), cond, samples)
        assert np.std(st.A[:, :4, :4], axis=0).max() > 0  # the samples do change the plant
        for i in range(len(samples)):
            ref = build(perturb(cond, samples, i), **kw)
            assert st.outputs == tuple(ref.output_labels)
            for X, Y in ((st.A[i], ref.A), (st.B[i], ref.B), (st.C[i], ref.C),
                         (st.D[i], ref.D)):
                assert np.max(np.abs(X - Y)) <= 1e-12 * max(1.0, np.abs(Y).max())


def test_fast_path_refuses_gusts_and_foreign_plants(b747):
    cond = b747.condition()
    samples = default_uncertainty().sample(2, seed=1)
    with pytest.raises(DesignError, match="gust inputs"):
        perturbed_plants(lateral(b747, gusts=True), cond, samples)
    other = replace(cond, mass_given=2 * cond.mass)
    with pytest.raises(DesignError, match="does not match condition"):
        perturbed_plants(lateral(b747), other, samples)
