"""Batched margins against the scalar path (fcsdesign.analysis.margins.margins, the reference).

Tolerance 1e-6 relative on the worst gain margins (both ways), the phase margin, the delay
margin and the balanced disk alpha, infinities equal, the same stability verdict and the
same crossovers (issue 14); the disk alpha is also checked against a brute-force evaluation
of max |S - 1/2| around its frequency (the scalar search once missed peaks bracketed by a
duplicated grid point; margins._disk now searches a grid without repeats). Phase crossovers
where |L| < 1e-10 (GM above 200 dB) are round-off and not compared (the batched path does
not report them).

Plants: the B-747 cruise airframe (Heffley & Jewell, NASA CR-2144, via Etkin & Reid 1996
Tables 6.1/6.5) perturbed by the default uncertainty model; the designs of
controllers/yaw_damper.py (k_r = 1.055, tau_w = 3 s, actuator 0.1 s) and
controllers/pitch_attitude.py (k_p = -1.5, k_i = -0.225, k_q = -0.639, actuator 0.05 s).
"""

from __future__ import annotations

import math

import control as ct
import numpy as np
import pytest

from fcsdesign import lateral, longitudinal
from fcsdesign.aircraft.uncertainty import default_uncertainty
from fcsdesign.analysis.batch import CompiledDiagram, StackedSS, batch_margins, evaluate, stack
from fcsdesign.analysis.frequency import as_siso
from fcsdesign.analysis.frequency import evaluate as freq_eval
from fcsdesign.analysis.loops import break_loop
from fcsdesign.analysis.margins import margins
from fcsdesign.architectures.pitch_attitude import pitch_attitude
from fcsdesign.architectures.yaw_damper import yaw_damper
from fcsdesign.plant.perturbed import perturbed_plants

s = ct.tf("s")
REL = 1e-6
GM_ROUNDOFF_DB = 200.0


def yaw(p):
    return yaw_damper(p, 1.0550017192810397, 3.0, actuator_tau=0.1)


def pitch(p):
    return pitch_attitude(p, -1.5, -0.225, k_q=-0.6388274195740601, actuator_tau=0.05)


def _close(a: float, b: float) -> bool:
    if math.isinf(a) or math.isinf(b):
        return a == b
    return abs(a - b) <= REL * max(abs(b), 1e-9)


def _brute_alpha(L, w0: float) -> float:
    """1 / max |S - 1/2| by brute force on 2e5 points within +-10 % of ``w0``."""
    Ls = as_siso(L)
    w = np.linspace(0.9 * w0, 1.1 * w0, 200_001)
    v = freq_eval(Ls, 1j * w)
    return float(1.0 / np.max(np.abs(1.0 / (1.0 + v) - 0.5)))


def _pcs(m) -> list:
    return [p for p in m.phase_crossovers if p.gm_db <= GM_ROUNDOFF_DB]


def _assert_equal(b, i: int, m, L) -> None:
    """Point i of BatchMargins b equals the scalar LoopMargins m (see module docstring)."""
    assert b.reason[i] == ""
    assert b.verdict[i] == m.eigenvalue_verdict.verdict
    gm = m.gm_db if m.gm_db <= GM_ROUNDOFF_DB else math.inf
    for got, want, what in ((b.gm_db[i], gm, "gm_db"), (b.gm_low_db[i], m.gm_low_db, "gm_low"),
                            (b.pm_deg[i], m.pm_deg, "pm"),
                            (b.delay_margin[i], m.delay_margin, "delay")):
        assert _close(float(got), float(want)), (what, got, want)
    gcs = b.gain_crossovers(i)
    assert len(gcs) == len(m.gain_crossovers)
    for g1, g2 in zip(gcs, m.gain_crossovers, strict=True):
        assert _close(g1.omega, g2.omega) and _close(g1.pm_deg, g2.pm_deg)
    pcs = b.phase_crossovers(i)
    assert len(pcs) == len(_pcs(m))
    for p1, p2 in zip(pcs, _pcs(m), strict=True):
        assert _close(p1.omega, p2.omega) and _close(p1.gm_db, p2.gm_db)
    alpha = float(b.disk_alpha[i])
    assert _close(alpha, m.disk.alpha), (alpha, m.disk.alpha)
    if math.isfinite(alpha) and alpha > 0 and 0 < b.disk_omega[i] < math.inf:
        assert alpha == pytest.approx(_brute_alpha(L, float(b.disk_omega[i])), rel=1e-6)


def _compare(make, plant, cond, n_samples: int, n_check: int, seed: int) -> None:
    samples = default_uncertainty().sample(n_samples, seed=seed)
    plants = perturbed_plants(plant, cond, samples)
    arch = make(plant)
    cd = CompiledDiagram.from_architecture(arch)
    ev = evaluate(cd, plants, chunk=97)  # several chunks
    rng = np.random.default_rng(seed)
    for i in rng.choice(n_samples, size=n_check, replace=False):
        blocks = list(make(plants.system(i)).blocks)
        for sig in cd.breaks:
            L = break_loop(blocks, sig)
            _assert_equal(ev[sig], i, margins(L), L)


def test_batched_equals_scalar_quick(b747):
    """8 random points of 400 perturbed B-747 airframes, both designs, every loop break."""
    cond = b747.condition()
    _compare(yaw, lateral(b747), cond, 400, 8, seed=14)
    _compare(pitch, longitudinal(b747), cond, 400, 8, seed=15)


@pytest.mark.slow
def test_batched_equals_scalar_200_points(b747):
    """The issue's acceptance test: a random 200-point subset of 2000 perturbed airframes
    (default uncertainty, seed 2024), yaw damper and pitch-attitude hold, every loop break."""
    cond = b747.condition()
    _compare(yaw, lateral(b747), cond, 2000, 200, seed=2024)
    _compare(pitch, longitudinal(b747), cond, 2000, 200, seed=2025)


# ------------------------------------------------------------------------------ edge cases
EDGE = {
    # no gain or phase crossover: GM, PM, delay margin infinite
    "no_crossover": 0.5 / (s + 1),
    # integrator in the loop: the contour starts at the origin indentation
    "integrator": 3 / (s * (s + 1) * (0.1 * s + 1)),
    # double integrator with lead: a decreasing-gain margin at low frequency
    "double_integrator": ct.tf([2, 1], [0.1, 1, 0, 0]),
    # unstable closed loop (Routh: K < 6 for stability at K = 10)
    "unstable": 10 / (s * (s + 1) * (s + 2)),
    # open-loop unstable, stabilised (P = 1)
    "rhp_pole": 2 / (s - 1),
    # a phase crossover at omega = 0 (L(0) = -0.5 real negative)
    "dc_phase_crossover": -0.5 / (s + 1),
    # a phase crossover at omega = infinity (L(inf) = D = -0.5)
    "hf_phase_crossover": (-0.5 * s + 1) / (s + 2),
    # conditionally stable (Franklin et al. 6.4): increasing and decreasing gain margins
    "conditionally_stable": 2 * (s + 1) ** 2 / s**3,
    # two lightly damped modes split by a zero pair: four gain crossovers
    "four_crossovers": 0.5 * (s**2 + 2 * 0.01 * 1.05 * s + 1.05**2) / (
        (s**2 + 2 * 0.01 * s + 1) * (s**2 + 2 * 0.01 * 1.1 * s + 1.21)),
    # a repeated pole (defective A): the direct-solve fallback; |L(j1)| = 1/2 at -180 deg
    "repeated_pole": 2 / (s + 1) ** 4,
    # a small right-half-plane pole beside the origin pole (test_margins_repeated_poles.py)
    "rhp_beside_origin": ct.tf([1, 1], [1.0, 0.39999, 3.999996, -4.0e-05, 0.0]),
}


def _stack_loops(loops) -> StackedSS:
    n = max(as_siso(L).n for L in loops)
    rows = []
    for L in loops:  # pad with decoupled, unobservable fast states to a common size
        Ls = as_siso(L)
        A = np.diag(np.full(n, -1e3))
        A[:Ls.n, :Ls.n] = Ls.A
        B = np.zeros((n, 1))
        B[:Ls.n] = Ls.B
        C = np.zeros((1, n))
        C[:, :Ls.n] = Ls.C
        rows.append((A, B, C, np.array([[Ls.D]])))
    return StackedSS(*(np.stack([r[k] for r in rows]) for k in range(4)),
                     tuple(f"x{k}" for k in range(n)), ("u",), ("y",), name="L")


def test_edge_cases_equal_scalar():
    """Every edge case in one stack equals the scalar path point by point."""
    names = list(EDGE)
    b = batch_margins(_stack_loops([EDGE[k] for k in names]))
    for i, k in enumerate(names):
        m = margins(EDGE[k])
        try:
            _assert_equal(b, i, m, EDGE[k])
        except AssertionError as exc:
            raise AssertionError(f"{k}: {exc}") from None


def test_edge_case_values():
    """Hand-derived values: no crossover -> inf; L(0) = -0.5 -> +6.02 dB at omega = 0;
    L(inf) = -0.5 -> +6.02 dB at infinity; the unstable loop is flagged with alpha = 0."""
    names = list(EDGE)
    b = batch_margins(_stack_loops([EDGE[k] for k in names]))
    i = names.index("no_crossover")
    assert b.gm_db[i] == math.inf and b.pm_deg[i] == math.inf and b.delay_margin[i] == math.inf
    assert b.verdict[i] == "stable"
    i = names.index("dc_phase_crossover")
    (pc,) = b.phase_crossovers(i)
    assert pc.omega == 0.0 and pc.gm_db == pytest.approx(20 * math.log10(2), rel=1e-12)
    i = names.index("hf_phase_crossover")
    assert b.phase_crossovers(i)[-1].omega == math.inf
    assert b.phase_crossovers(i)[-1].gm_db == pytest.approx(20 * math.log10(2), rel=1e-12)
    i = names.index("unstable")
    assert b.verdict[i] == "unstable" and b.disk_alpha[i] == 0.0 and not b.stable[i]


def test_marginal_closed_loop():
    """L = 1/s^2: 1 + L = (s^2 + 1)/s^2, closed-loop poles at +-j: verdict marginal, disk
    alpha 0, numbers finite or infinite, never NaN. (The scalar path raises here: its
    Nyquist contour passes through -1 and the winding is NaN.)"""
    b = batch_margins(_stack_loops([1 / s**2]))
    assert b.verdict[0] == "marginal" and b.disk_alpha[0] == 0.0 and b.reason[0] == ""
    for f in ("gm_db", "gm_low_db", "pm_deg", "delay_margin"):
        assert not np.isnan(getattr(b, f)[0])


def test_unevaluable_points_get_a_reason():
    """An ill-posed loop (1 + L(inf) = 0) and a NaN loop get reasons and NaN numbers; the
    others are unaffected (never a silent NaN)."""
    good = _stack_loops([EDGE["integrator"]])
    A, B, C, D = (np.repeat(X, 3, axis=0) for X in (good.A, good.B, good.C, good.D))
    D[1] = -1.0
    A[2, 0, 0] = np.nan
    b = batch_margins(StackedSS(A, B, C, D, good.states, ("u",), ("y",)))
    assert b.reason[0] == "" and np.isfinite(b.pm_deg[0])
    assert "ill-posed" in b.reason[1] and "non-finite" in b.reason[2]
    for i in (1, 2):
        assert np.isnan(b.gm_db[i]) and np.isnan(b.disk_alpha[i])
        assert b.verdict[i] == "undefined"
        assert b.point(i)["reason"]


def test_chunking_does_not_change_results(b747):
    """The same points evaluated in chunks of 5 and of 2048 give identical arrays."""
    plant = lateral(b747)
    plants = perturbed_plants(plant, b747.condition(), default_uncertainty().sample(23, seed=1))
    cd = CompiledDiagram.from_architecture(yaw(plant))
    e1, e2 = evaluate(cd, plants, chunk=5), evaluate(cd, plants, chunk=2048)
    np.testing.assert_array_equal(e1.poles, e2.poles)
    for sig in cd.breaks:
        for f in ("gm_db", "gm_low_db", "pm_deg", "delay_margin", "disk_alpha", "gc_omega",
                  "gc_point", "pc_omega", "pc_point"):
            np.testing.assert_array_equal(getattr(e1[sig], f), getattr(e2[sig], f))


def test_closed_loop_poles_and_json(b747):
    """The evaluation's poles are the closed-loop eigenvalues; to_dict is JSON-safe."""
    import json

    plant = lateral(b747)
    cd = CompiledDiagram.from_architecture(yaw(plant))
    ev = evaluate(cd, stack([plant]))
    ref = np.sort_complex(yaw(plant).closed_loop.poles())
    np.testing.assert_allclose(np.sort_complex(ev.poles[0]), ref, rtol=1e-9)
    assert ev.verdict[0] == "stable"
    json.dumps(ev.to_dict(), allow_nan=False)
    assert "delta_r_cmd" in str(ev)


# ------------------------------------------------------------------------------ twin loops
_PER_POINT = ("gm_db", "gm_omega", "gm_low_db", "pm_deg", "pm_omega", "delay_margin",
              "disk_alpha", "disk_omega")


def _assert_same_margins(a, b, rtol: float) -> None:
    """Equal to ``rtol``; the disk peak's frequency to 1e-6 (a flat maximum: its Newton
    search stops at a 1e-9 relative step, roots.disk_peak)."""
    for f in _PER_POINT + ("gc_omega", "gc_pm_deg", "pc_omega", "pc_gm_db"):
        tol = max(rtol, 1e-6) if f == "disk_omega" else rtol
        np.testing.assert_allclose(getattr(a, f), getattr(b, f), rtol=tol, atol=0, err_msg=f)
    for f in ("gc_point", "pc_point", "verdict", "reason"):
        np.testing.assert_array_equal(getattr(a, f), getattr(b, f), err_msg=f)


def test_one_loop_broken_twice_is_computed_once(b747):
    """The yaw damper's loop at the actuator command and at the yaw-rate sensor (KG = GK):
    one computation, equal to the loop broken at the sensor on its own to round-off."""
    plant = lateral(b747)
    plants = perturbed_plants(plant, b747.condition(), default_uncertainty().sample(40, seed=3))
    cd = CompiledDiagram.from_architecture(yaw(plant))
    ev = evaluate(cd, plants)
    a, b = ev["delta_r_cmd"], ev["r_meas"]
    assert b.name == "r_meas"
    for f in _PER_POINT:
        np.testing.assert_array_equal(getattr(a, f), getattr(b, f))
    _assert_same_margins(b, batch_margins(cd.loop("r_meas", plants)), rtol=1e-9)


def test_twin_loops_are_decided_per_point(b747):
    """Where the second loop differs (every third point), its margins are its own, as
    computed alone; elsewhere they are the first loop's, equal to its own to round-off."""
    from fcsdesign.analysis.batch.margins import loops_margins, twins
    from fcsdesign.analysis.batch.modal import Channel, modal_form

    plant = lateral(b747)
    plants = perturbed_plants(plant, b747.condition(), default_uncertainty().sample(30, seed=4))
    cl = CompiledDiagram.from_architecture(yaw(plant)).closed_loops(plants)
    mf = modal_form(cl.A)
    b, c, dh = cl.channel("r_meas")
    b2 = b.copy()
    b2[::3] *= 1.5
    chs = [Channel.of(mf, b, c, dh), Channel.of(mf, b2, c, dh)]
    D = -dh / (1.0 + dh)
    reason = np.full(30, "", dtype=object)
    twin, same = twins(chs, [D, D], reason == "")
    assert twin == [0, 0]
    np.testing.assert_array_equal(same[1], np.arange(30) % 3 != 0)
    got = loops_margins(chs, [D, D], reason, ["a", "b"])[1]
    alone = loops_margins(chs[1:], [D], reason, ["b"])[0]
    _assert_same_margins(got, alone, rtol=1e-9)
    for f in _PER_POINT:
        np.testing.assert_array_equal(getattr(got, f)[::3], getattr(alone, f)[::3])
