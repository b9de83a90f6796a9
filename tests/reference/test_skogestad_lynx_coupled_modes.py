"""Coupled modal analysis of a published rotorcraft model: the Westland Lynx near hover.

Source: the linearised Lynx model of Skogestad & Postlethwaite, *Multivariable Feedback
Control: Analysis and Design*, 2nd ed. (Wiley, 2005), ch. 13 (case study: helicopter control), as
distributed with the book's MATLAB files and in the GNU Octave control package
(``WestlandLynx.m``, L. Reichlin 2010). States θ, φ, p, q, r (body rates, rad, rad/s),
u, v, w (ft/s); ψ is added from the model's printed output row ψ̇ = −0.05348 q + r.
Inputs (not used here): main-rotor collective, longitudinal and lateral cyclic, tail-rotor
collective. No readable published eigenvalue list of this model was found, so the
eigenvalues are checked against the printed matrix itself, not against a published table.

What is checked: the coupled analysis finds every eigenvalue of the printed matrix, and the
coupling measure separates the hover's mixed pitch-roll oscillations (κ near 1) from the
roll and yaw subsidences confined to the lateral states (κ near 0), as a hovering helicopter
with its rotor's cross-coupling should show (Padfield, *Helicopter Flight Dynamics*, 2nd ed.
2007, ch. 4: hover modes are not separable into longitudinal and lateral sets).
"""

from __future__ import annotations

import control as ct
import numpy as np

from fcsdesign.analysis.coupled_modes import coupled_modes, matched_eigenvalue_error

# columns θ, φ, p, q | r, u, v, w (Skogestad & Postlethwaite 2005 model file, blocks a01 | a02;
# "Model of the Westland Lynx Helicopter about hover", WestlandLynx.m)
A8 = np.array([
    [0, 0, 0, 0.99857378005981, 0.05338427424431, 0, 0, 0],
    [0, 0, 1.0, -0.00318221934140, 0.05952465534210, 0, 0, 0],
    [0, 0, -11.57049560546880, -2.54463768005371, -0.06360262632370, 0.10678052902222,
     -0.09491866827011, 0.00710757449269],
    [0, 0, 0.43935656547546, -1.99818229675293, 0, 0.01665188372135, 0.01846204698086,
     -0.00118747074157],
    [0, 0, -2.04089546203613, -0.45899915695190, -0.73502779006958, 0.01925575733185,
     -0.00459562242031, 0.00212036073208],
    [-32.10360717773440, 0, -0.50335502624512, 2.29785919189453, 0, -0.02121581137180,
     -0.02116791903973, 0.01581159234047],
    [0.10216116905212, 32.05783081054690, -2.34721755981445, -0.50361156463623,
     0.83494758605957, 0.02122657001019, -0.03787973523140, 0.00035400385968],
    [-1.91097259521484, 1.71382904052734, -0.00400543212891, -0.05741119384766, 0,
     0.01398963481188, -0.00090675335377, -0.29051351547241],
])
NAMES = ["theta", "phi", "p", "q", "r", "u", "v", "w", "psi"]


def _lynx():
    A = np.zeros((9, 9))
    A[:8, :8] = A8
    A[8, 3], A[8, 4] = -0.05348, 1.0  # printed output row: heading rate
    return ct.ss(A, np.zeros((9, 1)), np.eye(9), np.zeros((9, 1)), states=NAMES)


def test_lynx_coupled_modes():
    t = coupled_modes(_lynx())
    eig = np.concatenate([np.linalg.eigvals(A8), [0.0]])
    assert matched_eigenvalue_error(t.eigenvalues, eig) < 1e-12
    assert matched_eigenvalue_error(eig, t.eigenvalues) < 1e-12
    oscillatory = [m for m in t.modes if len(m.mode.eigenvalues) == 2
                   and abs(m.mode.eigenvalues[0].imag) > 1e-6]
    assert len(oscillatory) == 2
    assert all(m.coupling > 0.5 and m.kind == "coupled" for m in oscillatory)
    assert any(not m.mode.stable for m in oscillatory)  # the unstable hover oscillation
    fastest = min((m for m in t.modes if len(m.mode.eigenvalues) == 1),
                  key=lambda m: m.mode.eigenvalues[0].real)
    assert fastest.kind == "lateral" and fastest.coupling < 0.1  # roll subsidence
    assert t.max_coupling > 0.8
    assert sum(m.kind == "heading" for m in t.modes) == 1
