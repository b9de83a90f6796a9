"""The compiled block diagram against python-control's interconnect (the reference path).

Reference: ``Architecture.closed_loop`` (``control.interconnect``) and
:func:`fcsdesign.analysis.loops.break_loop`, on the shipped architectures around the B-747
cruise plants (Heffley & Jewell, NASA CR-2144, via Etkin & Reid 1996 Tables 6.1/6.5), nominal
and perturbed by the default uncertainty model. Tolerance: matrices to 1e-12 of their
scale (the same algebra in another order), eigenvalues and frequency responses to 1e-9
relative (the issue's criterion; normwise over the frequency grid, since a loop with a zero
at the origin is evaluated at 1e-3 rad/s where cancellation dominates either evaluation).
"""

from __future__ import annotations

import control as ct
import numpy as np
import pytest

from fcsdesign import lateral, longitudinal
from fcsdesign.aircraft.uncertainty import default_uncertainty
from fcsdesign.analysis.batch import CompiledDiagram, StackedSS, stack
from fcsdesign.analysis.loops import break_loop
from fcsdesign.architectures.pitch_attitude import pitch_attitude
from fcsdesign.architectures.roll_controller import roll_controller
from fcsdesign.architectures.yaw_damper import yaw_damper
from fcsdesign.errors import DesignError
from fcsdesign.plant.perturbed import perturbed_plants

W = np.logspace(-3, 2, 40)


def _architectures(b747):
    cond = b747.condition()
    lat, lon = lateral(b747), longitudinal(b747)
    psi = lateral(b747, sideslip="beta", heading=True)
    return [
        ("yaw_damper", lat, lambda p: yaw_damper(p, 1.055, 3.0, actuator_tau=0.1)),
        ("pitch_pid_damper", lon,
         lambda p: pitch_attitude(p, -1.5, -0.225, k_d=-0.3, k_q=-0.64, actuator_tau=0.05)),
        ("roll_all_loops", psi,
         lambda p: roll_controller(p, 2.0, 1.0, k_pr=0.5, k_i=0.1, k_psi=0.8, k_beta=0.3)),
    ], cond


def _perturbed(plant, cond, n=6, seed=11):
    return perturbed_plants(plant, cond, default_uncertainty().sample(n, seed=seed))


def _rel(a, b):
    return np.max(np.abs(a - b) / np.maximum(np.abs(b), 1e-300))


@pytest.mark.parametrize("which", [0, 1, 2])
def test_closed_loops_equal_interconnect(b747, which):
    """Every point's closed loop equals Architecture.closed_loop for that plant: the same
    matrices (states ordered and named as control.interconnect does), eigenvalues and
    frequency responses."""
    cases, cond = _architectures(b747)
    _, plant, make = cases[which]
    arch = make(plant)
    cd = CompiledDiagram.from_architecture(arch)
    plants = _perturbed(plant, cond)
    cl = cd.closed_loop(plants)
    assert cl.states == tuple(arch.closed_loop.state_labels)
    assert cl.inputs == arch.inputs and cl.outputs == arch.outputs
    for i in range(len(plants)):
        ref = make(plants.system(i)).closed_loop
        for X, Y in ((cl.A[i], ref.A), (cl.B[i], ref.B), (cl.C[i], ref.C), (cl.D[i], ref.D)):
            assert np.max(np.abs(X - Y)) <= 1e-12 * max(1.0, np.abs(Y).max())
        lam = np.sort_complex(np.linalg.eigvals(cl.A[i]))
        assert _rel(lam, np.sort_complex(ref.poles())) < 1e-9
        f1 = ct.frequency_response(cl.system(i), W).complex
        f2 = ct.frequency_response(ref, W).complex
        assert np.max(np.abs(f1 - f2)) <= 1e-9 * np.max(np.abs(f2))


@pytest.mark.parametrize("which", [0, 1, 2])
def test_loops_equal_break_loop(b747, which):
    """Each loop break gives break_loop's L (L = -T(inj -> ret), other loops closed)."""
    cases, cond = _architectures(b747)
    _, plant, make = cases[which]
    cd = CompiledDiagram.from_architecture(make(plant))
    plants = _perturbed(plant, cond, n=3)
    for s in cd.breaks:
        L = cd.loop(s, plants)
        assert L.inputs == (f"{s}_inj",) and L.outputs == (f"{s}_ret",)
        for i in range(len(plants)):
            ref = break_loop(list(make(plants.system(i)).blocks), s)
            assert L.states == tuple(ref.state_labels)
            for X, Y in ((L.A[i], ref.A), (L.B[i], ref.B), (L.C[i], ref.C), (L.D[i], ref.D)):
                assert np.max(np.abs(X - Y)) <= 1e-12 * max(1.0, np.abs(Y).max())
            assert _rel(np.sort_complex(np.linalg.eigvals(L.A[i])),
                        np.sort_complex(ref.poles())) < 1e-9
            f1 = ct.frequency_response(L.system(i), W).complex.ravel()
            f2 = ct.frequency_response(ref, W).complex.ravel()
            assert np.max(np.abs(f1 - f2)) <= 1e-9 * np.max(np.abs(f2)), s


def test_loop_channels_are_the_sensitivity(b747):
    """closed_loops' d_s -> r_s channel H satisfies 1 + H = 1/(1 + L) = S at every
    frequency (the identity the batched margins are built on)."""
    plant = lateral(b747)
    arch = yaw_damper(plant, 1.055, 3.0, actuator_tau=0.1)
    cd = CompiledDiagram.from_architecture(arch)
    P = stack([plant])
    cl = cd.closed_loops(P)
    b, c, dh = cl.channel("r_meas")
    H = ct.ss(cl.A[0], b[0][:, None], c[0][None, :], dh[0])
    L = break_loop(list(arch.blocks), "r_meas")
    h = ct.frequency_response(H, W).complex.ravel()
    ell = ct.frequency_response(L, W).complex.ravel()
    assert _rel(1.0 + h, 1.0 / (1.0 + ell)) < 1e-9


def test_algebraic_loop_through_the_plant_feedthrough():
    """A plant with D != 0 fed back through static gains: y = C x + D u, v = K y, u = r + v
    gives u = (r + K C x)/(1 - K D) by hand (control.interconnect itself refuses algebraic
    loops); the broken loop equals break_loop."""
    A = np.array([[-1.0, 0.5], [0.0, -2.0]])
    B = np.array([[1.0], [1.0]])
    C = np.array([[1.0, 0.0], [0.3, 1.0]])
    D = np.array([[0.0], [0.4]])
    K = np.array([[-0.7, 0.5]])
    plant = ct.ss(A, B, C, D, inputs=["u"], outputs=["y", "a"], name="plant")
    k = ct.ss([], [], [], K, inputs=["y", "a"], outputs=["v"], name="K")
    add = ct.summing_junction(inputs=["r", "v"], output="u", name="sum")
    blocks = [plant, k, add]
    cd = CompiledDiagram(blocks, "plant", ["r"], ["y", "a", "u"], ["v"])
    cl = cd.closed_loop(stack([plant]))
    g = 1.0 / (1.0 - (K @ D)[0, 0])  # 1/(1 - K D) = 1/0.8
    Cu = g * K @ C
    np.testing.assert_allclose(cl.A[0], A + B @ Cu, atol=1e-14)
    np.testing.assert_allclose(cl.B[0], g * B, atol=1e-14)
    np.testing.assert_allclose(cl.C[0], np.vstack([C + D @ Cu, Cu]), atol=1e-14)
    np.testing.assert_allclose(cl.D[0], np.vstack([g * D, [[g]]]), atol=1e-14)
    ref_L = break_loop(blocks, "v")
    L = cd.loop("v", stack([plant]))
    np.testing.assert_allclose(ct.frequency_response(L.system(0), W).complex.ravel(),
                               ct.frequency_response(ref_L, W).complex.ravel(), rtol=1e-10)


def test_ill_posed_and_non_finite_points_get_a_reason(b747):
    """A NaN plant and a plant whose feedthrough makes the algebraic loop singular are
    reported with a reason and NaN rows; the other points are unaffected."""
    plant = ct.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]], inputs=["u"], outputs=["y"],
                  name="plant")
    k = ct.ss([], [], [], [[-1.0]], inputs=["y"], outputs=["u"], name="K")
    cd = CompiledDiagram([plant, k], "plant", [], ["y"], [])
    D = np.array([[[0.0]], [[-1.0]], [[0.5]]])  # y = ... + D u, u = -y: 1 + D = 0 at i = 1
    A = np.array([[[-1.0]], [[-1.0]], [[np.nan]]])
    P = StackedSS(A, np.ones((3, 1, 1)), np.ones((3, 1, 1)), D, ("x",), ("u",), ("y",))
    cl = cd.closed_loop(P)
    assert cl.reason[0] == "" and np.isfinite(cl.A[0]).all()
    assert "ill-posed" in cl.reason[1] and np.isnan(cl.A[1]).all()
    assert "non-finite" in cl.reason[2] and np.isnan(cl.A[2]).all()
    assert cl.A[0, 0, 0] == pytest.approx(-2.0)  # x' = -x + u, u = -x


def test_errors_name_what_was_expected(b747):
    plant = lateral(b747)
    arch = yaw_damper(plant, 1.055, 3.0)
    with pytest.raises(DesignError, match="no plant block"):
        CompiledDiagram(list(arch.blocks), "airframe", arch.inputs, arch.outputs)
    with pytest.raises(DesignError, match="loop break 'phi_meas'"):
        CompiledDiagram(list(arch.blocks), "lateral", arch.inputs, arch.outputs, ["phi_meas"])
    with pytest.raises(DesignError, match="external output 'theta'"):
        CompiledDiagram(list(arch.blocks), "lateral", arch.inputs, ["theta"])
    cd = CompiledDiagram.from_architecture(arch)
    with pytest.raises(DesignError, match="expected 4 states, inputs"):
        cd.closed_loop(stack([longitudinal(b747)]))
    with pytest.raises(DesignError, match="loop break 'q_fb'"):
        cd.loop("q_fb", stack([plant]))


def test_stacked_controllers_equal_each_diagram(b747):
    """Per-point controllers (a tuner's candidates): point i of the stacked diagram, closed
    with controller i, equals diagram i's own closed loop (matrices to 1e-12 of their scale),
    and so do its evaluated margins; chunking does not change them."""
    from fcsdesign.analysis.batch import evaluate

    lat = lateral(b747)
    gains = [(1.055, 3.0), (0.5, 1.0), (2.5, 6.0)]
    cds = [CompiledDiagram.from_architecture(yaw_damper(lat, k, tw, actuator_tau=0.1))
           for k, tw in gains]
    sd = CompiledDiagram.stacked(cds)
    assert sd.per_point == 3
    P = stack([lat] * 3)
    cl = sd.closed_loops(P)
    for i, cd in enumerate(cds):
        one = cd.closed_loops(P.take([i]))
        for X, Y in ((cl.A, one.A), (cl.B, one.B), (cl.C, one.C), (cl.D, one.D)):
            assert np.max(np.abs(X[i] - Y[0])) <= 1e-12 * max(1.0, np.abs(Y).max())
    ev, ev1 = evaluate(sd, P), evaluate(sd, P, chunk=2)
    for i, cd in enumerate(cds):
        ref = evaluate(cd, P.take([i]))
        for s in cd.breaks:
            for f in ("gm_db", "pm_deg", "disk_alpha"):
                for got in (ev, ev1):
                    a, b = getattr(got[s], f)[i], getattr(ref[s], f)[0]
                    assert a == pytest.approx(b, rel=1e-12), (i, s, f)
    with pytest.raises(DesignError, match="2 plants for 3 stacked controllers"):
        sd.closed_loops(P.take([0, 1]))
    lon = longitudinal(b747)
    other = CompiledDiagram.from_architecture(
        pitch_attitude(lon, -1.5, -0.225, k_d=-0.3, k_q=-0.64, actuator_tau=0.05))
    with pytest.raises(DesignError, match="differ in structure"):
        CompiledDiagram.stacked([cds[0], other])
