"""Full-state LQR and LQI (integral action) with an optional Kalman-filter observer.

The design model is the airframe (``longitudinal`` or ``lateral`` plant) extended, in this
order, with first-order actuators ``δ̇ = (δ_cmd − δ)/τ`` (when ``actuator_tau`` is given; the
surface position is then a fed-back state) and one integrator per tracked output,
``ξ̇_y = y − y_cmd`` (LQI; Franklin, Powell & Emami-Naeini, *Feedback Control of Dynamic
Systems*, 7th ed., §7.10 "integral control"; Stevens, Lewis & Johnson, *Aircraft Control and
Simulation*, 3rd ed., §5.7).  The gain minimises J = ∫ (xᵀQx + uᵀRu) dt:

    K = R⁻¹ Bᵀ S,   AᵀS + SA − S B R⁻¹ Bᵀ S + Q = 0   (continuous ARE),   u = −K x.

Default weights follow Bryson's rule (Bryson & Ho, *Applied Optimal Control*, 1975, §5.4;
Franklin et al. eq. 7.205): Q = diag(1/x_max²), R = diag(1/u_max²).

Architecture (signals by name; the sign is written at the junction, never in a gain):

    y_cmd ─(−)(+)─ e_y ─ 1/s ─ xi_y ─┐
           y ─┘                      ├─ K ─ <u>_fb ─(−)─ <u>_cmd ─ actuator ─ <u> ─ airframe ─┬─ x
    x (or x̂ from the observer), <u> ─┘                                                        │
                                       ◀─────────────────────────────────────────────────────┘

Loop breaks at the actuator commands ``<u>_cmd`` (the plant input) and, with an observer, at
the measurements ``<y>_meas``.  With full-state feedback
and R diagonal, each loop broken there has the LQR guarantee — phase margin ≥ 60° and gain
margin from −6 dB to +∞, independently in every channel — from the return-difference
inequality |1 + L(jω)| ≥ 1 (Safonov & Athans, IEEE TAC 22(2), 1977; Anderson & Moore,
*Optimal Control: Linear Quadratic Methods*, 1990, §5.4).  The guarantee is for the model the
gain was designed on: an actuator left out of the design model, or an observer in the loop,
removes it (Doyle, "Guaranteed margins for LQG regulators", IEEE TAC 23(4), 1978: there are
none), so :func:`lqr_architecture` reports the margins it actually gets.  The observer here is
driven by the surface positions (measured, after the actuator), so a break at ``<u>_cmd``
leaves the estimation error unexcited and keeps the state-feedback margins there; the loss
shows at the measurement breaks ``<y>_meas``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import control as ct
import numpy as np
import scipy.linalg

import fcsdesign.blocks as blocks
from fcsdesign.architectures.base import Architecture, LoopBreak
from fcsdesign.errors import DesignError

#: Bryson's-rule default maxima (SI, rad): the largest acceptable excursion of each signal in
#: a small-perturbation manoeuvre of a transport; airframe states, surfaces and integrators.
DEFAULT_MAX: dict[str, float] = {
    "u": 5.0, "w": 5.0, "q": math.radians(5.0), "theta": math.radians(5.0), "h": 20.0,
    "v": 5.0, "beta": math.radians(3.0), "p": math.radians(10.0), "r": math.radians(5.0),
    "phi": math.radians(10.0), "psi": math.radians(5.0),
    "delta_e": math.radians(20.0), "delta_t": 0.5, "delta_a": math.radians(20.0),
    "delta_r": math.radians(25.0),
    "xi_theta": math.radians(2.0), "xi_phi": math.radians(5.0), "xi_u": 2.0,
}

_SHORT = {"delta_e": "de", "delta_t": "dt", "delta_a": "da", "delta_r": "dr"}


def bryson_weights(states: Sequence[str], inputs: Sequence[str],
                   x_max: Mapping[str, float] | None = None,
                   u_max: Mapping[str, float] | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Q = diag(1/x_max²), R = diag(1/u_max²) (Bryson's rule), defaults from DEFAULT_MAX.

    ``inputs`` are plant input names (``delta_e``); a maximum of 0 or inf removes the weight
    of a state (not allowed for an input: R must be positive definite).
    """
    mx = {**DEFAULT_MAX, **(x_max or {})}
    mu = {**DEFAULT_MAX, **(u_max or {})}
    q = []
    for s in states:
        if s not in mx:
            raise DesignError(f"Bryson weights: no maximum for state {s!r}; give x_max[{s!r}] "
                              f"(known: {sorted(mx)})")
        v = float(mx[s])
        if not (v >= 0.0):
            raise DesignError(f"Bryson weights: x_max[{s!r}] = {v!r}; expected >= 0")
        q.append(0.0 if v == 0.0 or math.isinf(v) else 1.0 / v**2)
    r = []
    for u in inputs:
        v = float(mu.get(u, math.nan))
        if not (v > 0.0 and math.isfinite(v)):
            raise DesignError(f"Bryson weights: u_max[{u!r}] = {v!r}; expected a finite "
                              "maximum > 0 (R must be positive definite)")
        r.append(1.0 / v**2)
    return np.diag(q), np.diag(r)


def care_gain(A: np.ndarray, B: np.ndarray, Q: np.ndarray, R: np.ndarray
              ) -> tuple[np.ndarray, np.ndarray]:
    """(K, S) of the continuous-time LQR: S from the ARE (scipy), K = R⁻¹BᵀS."""
    try:
        S = scipy.linalg.solve_continuous_are(A, B, Q, R)
    except (np.linalg.LinAlgError, ValueError) as exc:
        raise DesignError(f"LQR: the Riccati equation has no stabilising solution ({exc}); "
                          "check that (A, B) is stabilisable and (A, Q) has no unobservable "
                          "mode on the imaginary axis") from exc
    return np.linalg.solve(R, B.T @ S), S


@dataclass(frozen=True)
class LQRGain:
    """A state-feedback gain u = −K x on a named design model.

    ``states``: the fed-back signals (airframe states, surface positions, integrator states
    ``xi_<y>``); ``inputs``: the plant inputs (surfaces) K commands; ``tracked``: outputs with
    integral action. ``actuator_tau`` [s] per input when the actuator was in the model.
    """

    K: np.ndarray
    S: np.ndarray | None
    Q: np.ndarray | None
    R: np.ndarray | None
    A: np.ndarray
    B: np.ndarray
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    tracked: tuple[str, ...] = ()
    actuator_tau: Mapping[str, float] = field(default_factory=dict)
    method: str = ""

    @property
    def poles(self) -> np.ndarray:
        """Closed-loop eigenvalues of the design model, A − B K."""
        return np.linalg.eigvals(self.A - self.B @ self.K)

    @property
    def gains(self) -> dict[str, float]:
        """``{k_<input>_<state>: value}`` (input shortened: de, dt, da, dr)."""
        return {gain_name(u, s): float(self.K[i, j]) for i, u in enumerate(self.inputs)
                for j, s in enumerate(self.states)}

    def with_gains(self, overrides: Mapping[str, float]) -> LQRGain:
        """The same model with some entries of K replaced (no longer optimal: S = None)."""
        names = self.gains
        unknown = set(overrides) - set(names)
        if unknown:
            raise DesignError(f"gain override {sorted(unknown)}; expected one of {sorted(names)}")
        K = self.K.copy()
        for i, u in enumerate(self.inputs):
            for j, s in enumerate(self.states):
                K[i, j] = float(overrides.get(gain_name(u, s), K[i, j]))
        return LQRGain(K, None, self.Q, self.R, self.A, self.B, self.states, self.inputs,
                       self.tracked, self.actuator_tau,
                       self.method + f"; entries overridden: {dict(overrides)}")

    def to_dict(self) -> dict:
        p = self.poles
        return {"states": list(self.states), "inputs": list(self.inputs),
                "tracked": list(self.tracked), "K": self.K.tolist(),
                "poles": [[float(z.real), float(z.imag)] for z in p],
                "actuator_tau": {k: float(v) for k, v in self.actuator_tau.items()},
                "optimal": self.S is not None, "method": self.method}

    def __str__(self) -> str:
        rows = [f"LQR gain ({self.method})", "  K (u = -K x), columns " + ", ".join(self.states)]
        for i, u in enumerate(self.inputs):
            rows.append(f"  {u}: " + " ".join(f"{k:+.4g}" for k in self.K[i]))
        rows.append("  closed-loop poles: " + ", ".join(f"{z:.4g}" for z in
                                                        sorted(self.poles, key=abs)))
        return "\n".join(rows)


def gain_name(u: str, s: str) -> str:
    """``k_<short input>_<state>``, e.g. ``k_de_theta``, ``k_de_xi_theta``."""
    return f"k_{_SHORT.get(u, u)}_{s}"


def design_model(plant: ct.StateSpace, inputs: Sequence[str], tracked: Sequence[str] = (),
                 actuator_tau: float | Mapping[str, float] | None = None
                 ) -> tuple[np.ndarray, np.ndarray, tuple[str, ...], dict[str, float]]:
    """(A, B, state names, actuator taus) of airframe + actuators + integrators ξ̇ = y − y_cmd.

    ``inputs`` are plant input names; B maps the commands ``<u>_cmd`` (or the surfaces when
    there is no actuator in the model). Tracked outputs must not feed through (D = 0).
    """
    in_labels, out_labels = list(plant.input_labels), list(plant.output_labels)
    for u in inputs:
        if u not in in_labels:
            raise DesignError(f"LQR: input {u!r} received; the plant's inputs are {in_labels}")
    if not inputs:
        raise DesignError("LQR: no inputs; expected at least one plant input, e.g. 'delta_e'")
    taus = _taus(actuator_tau, inputs)
    A0, B0 = np.asarray(plant.A, float), np.asarray(plant.B, float)
    Bu = B0[:, [in_labels.index(u) for u in inputs]]
    n, m = A0.shape[0], len(inputs)
    act = [u for u in inputs if u in taus]
    na, nt = len(act), len(tracked)
    A = np.zeros((n + na + nt, n + na + nt))
    B = np.zeros((n + na + nt, m))
    A[:n, :n] = A0
    for j, u in enumerate(inputs):
        if u in taus:
            k = n + act.index(u)
            A[:n, k] = Bu[:, j]
            A[k, k] = -1.0 / taus[u]
            B[k, j] = 1.0 / taus[u]
        else:
            B[:n, j] = Bu[:, j]
    C, D = np.asarray(plant.C, float), np.asarray(plant.D, float)
    for i, y in enumerate(tracked):
        if y not in out_labels:
            raise DesignError(f"LQI: tracked output {y!r} received; the plant's outputs are "
                              f"{out_labels}")
        row = out_labels.index(y)
        if np.any(D[row] != 0.0):
            raise DesignError(f"LQI: output {y!r} feeds through from the inputs (D != 0); "
                              "expected a state output (theta, phi, u, ...)")
        A[n + na + i, :n] = C[row]
    states = tuple(plant.state_labels) + tuple(act) + tuple(f"xi_{y}" for y in tracked)
    return A, B, states, taus


def _taus(actuator_tau, inputs) -> dict[str, float]:
    if actuator_tau is None:
        return {}
    raw = actuator_tau if isinstance(actuator_tau, Mapping) else {u: actuator_tau
                                                                    for u in inputs}
    out = {}
    for u, t in raw.items():
        if u not in inputs:
            raise DesignError(f"actuator_tau[{u!r}]; expected one of the inputs {list(inputs)}")
        if t is None:
            continue
        if not (float(t) > 0.0 and math.isfinite(float(t))):
            raise DesignError(f"actuator_tau[{u!r}] = {t!r}; expected a time constant > 0 s")
        out[u] = float(t)
    return out


def lqr_design(plant: ct.StateSpace, inputs: Sequence[str] = ("delta_e",),
               tracked: Sequence[str] = (), *, Q: np.ndarray | None = None,
               R: np.ndarray | None = None, x_max: Mapping[str, float] | None = None,
               u_max: Mapping[str, float] | None = None,
               actuator_tau: float | Mapping[str, float] | None = None) -> LQRGain:
    """LQR (``tracked`` empty) or LQI gain on the design model of :func:`design_model`.

    Give ``Q`` and ``R`` explicitly (in the order of the model states: airframe, actuators,
    integrators, and of ``inputs``), or Bryson maxima ``x_max``/``u_max`` overriding
    :data:`DEFAULT_MAX`.
    """
    A, B, states, taus = design_model(plant, inputs, tracked, actuator_tau)
    if (Q is None) != (R is None):
        raise DesignError("LQR: give both Q and R, or neither (Bryson's rule)")
    if Q is None:
        Q, R = bryson_weights(states, inputs, x_max, u_max)
        how = "Bryson's rule Q = diag(1/x_max^2), R = diag(1/u_max^2)"
    else:
        Q, R = np.atleast_2d(np.asarray(Q, float)), np.atleast_2d(np.asarray(R, float))
        how = "explicit Q, R"
        n, m = B.shape
        if Q.shape != (n, n) or R.shape != (m, m):
            raise DesignError(f"LQR: Q {Q.shape} and R {R.shape} received; expected ({n}, {n}) "
                              f"and ({m}, {m}) for states {list(states)} and inputs "
                              f"{list(inputs)}")
        if not np.allclose(Q, Q.T) or np.linalg.eigvalsh((Q + Q.T) / 2).min() < -1e-12:
            raise DesignError("LQR: Q must be symmetric positive semidefinite")
        if not np.allclose(R, R.T) or np.linalg.eigvalsh((R + R.T) / 2).min() <= 0.0:
            raise DesignError("LQR: R must be symmetric positive definite")
    K, S = care_gain(A, B, Q, R)
    kind = "LQI" if tracked else "LQR"
    return LQRGain(K, S, Q, R, A, B, states, tuple(inputs), tuple(tracked), taus,
                   f"{kind}, {how}, continuous ARE")


@dataclass(frozen=True)
class KalmanObserver:
    """Steady-state Kalman filter options (``control.lqe``) for unmeasured airframe states.

    ``measured``: plant outputs used; ``process_noise``: intensity per airframe state
    (default 1e-4 of each DEFAULT_MAX², i.e. 1 % of the excursion); ``sensor_noise``: std
    per measured output (default 1e-3 of DEFAULT_MAX).
    """

    measured: tuple[str, ...]
    process_noise: Mapping[str, float] = field(default_factory=dict)
    sensor_noise: Mapping[str, float] = field(default_factory=dict)


def kalman_gain(plant: ct.StateSpace, obs: KalmanObserver) -> np.ndarray:
    """Observer gain L of x̂̇ = A x̂ + B u + L (y − C x̂ − D u) from ``control.lqe``."""
    outs = list(plant.output_labels)
    for y in obs.measured:
        if y not in outs:
            raise DesignError(f"observer: measured output {y!r}; the plant's outputs are {outs}")
    rows = [outs.index(y) for y in obs.measured]
    A, C = np.asarray(plant.A, float), np.asarray(plant.C, float)[rows]
    qn = [obs.process_noise.get(s, (1e-2 * DEFAULT_MAX.get(s, 1.0)) ** 2)
          for s in plant.state_labels]
    rn = [obs.sensor_noise.get(y, 1e-3 * DEFAULT_MAX.get(y, 1.0)) ** 2 for y in obs.measured]
    if np.linalg.matrix_rank(ct.obsv(A, C)) < A.shape[0]:
        raise DesignError(f"observer: the airframe is not observable from {list(obs.measured)}")
    L, _, _ = ct.lqe(A, np.eye(A.shape[0]), C, np.diag(qn), np.diag(rn))
    return np.asarray(L, float)


def _observer_block(plant: ct.StateSpace, obs: KalmanObserver, inputs: Sequence[str]):
    L = kalman_gain(plant, obs)
    outs = list(plant.output_labels)
    rows = [outs.index(y) for y in obs.measured]
    A, B = np.asarray(plant.A, float), np.asarray(plant.B, float)
    C, D = np.asarray(plant.C, float)[rows], np.asarray(plant.D, float)[rows]
    cols = [list(plant.input_labels).index(u) for u in inputs]
    Bu, Du = B[:, cols], D[:, cols]
    Ao = A - L @ C
    Bo = np.hstack([Bu - L @ Du, L])
    n = A.shape[0]
    states = [f"{s}_est" for s in plant.state_labels]
    return ct.ss(Ao, Bo, np.eye(n), np.zeros((n, Bo.shape[1])), states=states,
                 inputs=list(inputs) + [f"{y}_meas" for y in obs.measured],
                 outputs=[f"{s}_hat" for s in plant.state_labels], name="kalman_filter")


def virtual_plant(plant: ct.StateSpace, allocation: np.ndarray, virtual: Sequence[str],
                  surfaces: Sequence[str]) -> ct.StateSpace:
    """The plant seen by a controller commanding virtual controls through a static
    allocation δ = M v (the unconstrained weighted pseudo-inverse): B_v = B_δ M, D_v = D_δ M."""
    M = np.atleast_2d(np.asarray(allocation, float))
    ins = list(plant.input_labels)
    for s in surfaces:
        if s not in ins:
            raise DesignError(f"allocation: surface {s!r}; the plant's inputs are {ins}")
    if M.shape != (len(surfaces), len(virtual)):
        raise DesignError(f"allocation matrix {M.shape}; expected ({len(surfaces)}, "
                          f"{len(virtual)}) for surfaces {list(surfaces)}, virtual "
                          f"{list(virtual)}")
    cols = [ins.index(s) for s in surfaces]
    B = np.asarray(plant.B, float)[:, cols] @ M
    D = np.asarray(plant.D, float)[:, cols] @ M
    return ct.ss(plant.A, B, plant.C, D, states=list(plant.state_labels),
                 inputs=list(virtual), outputs=list(plant.output_labels),
                 name=f"{plant.name}_virtual")


def lqr_architecture(plant: ct.StateSpace, gain: LQRGain, *,
                     actuator_tau: float | Mapping[str, float] | None = None,
                     observer: KalmanObserver | None = None,
                     outputs: Sequence[str] | None = None,
                     allocation: tuple[np.ndarray, Sequence[str]] | None = None
                     ) -> Architecture:
    """The closed loop of ``gain`` around ``plant``, loop breaks at every ``<u>_cmd``.

    ``actuator_tau`` None uses the actuators of the design model (``gain.actuator_tau``);
    give it to put actuators in the loop that the gain was not designed with. External
    inputs: ``<y>_cmd`` for each tracked output (none for a regulator: then a disturbance
    input ``<u>_dist`` at the first actuator command is exposed instead).

    ``allocation = (M, surfaces)``: the gain commands virtual controls ``gain.inputs`` (e.g.
    roll and yaw acceleration, designed on :func:`virtual_plant`), a static block
    ``<surface>_cmd = M <virtual>_cmd`` (the allocator in its linear range) drives the
    surfaces of ``plant``; loop breaks at the virtual commands (where the LQR guarantee
    holds) and at every surface command.
    """
    if allocation is not None:
        return _allocated(plant, gain, allocation, outputs)
    inputs = gain.inputs
    taus = dict(gain.actuator_tau) if actuator_tau is None else _taus(actuator_tau, inputs)
    if set(gain.actuator_tau) - set(taus):
        raise DesignError(f"LQR architecture: the gain feeds back the actuator states "
                          f"{sorted(gain.actuator_tau)}; the loop must have those actuators")
    n_air = len(plant.state_labels)
    air_states = gain.states[:n_air]
    if tuple(plant.state_labels) != air_states:
        raise DesignError(f"LQR architecture: gain designed on states {list(air_states)}, the "
                          f"plant has {list(plant.state_labels)}")
    parts: list = [plant]
    for u in inputs:
        parts.append(blocks.actuator_first_order(taus[u], inputs=f"{u}_cmd", outputs=u,
                                                 name=f"{u}_actuator") if u in taus else
                     blocks.gain(1.0, inputs=f"{u}_cmd", outputs=u, name=f"{u}_actuator"))
    for y in gain.tracked:
        parts.append(ct.summing_junction(inputs=[y, f"-{y}_cmd"], output=f"e_{y}",
                                         name=f"{y}_error"))
        parts.append(ct.ss([[0.0]], [[1.0]], [[1.0]], [[0.0]], inputs=[f"e_{y}"],
                           outputs=[f"xi_{y}"], states=[f"xi_{y}"], name=f"{y}_integrator"))
    fb = list(gain.states)
    if observer is not None:
        parts.append(_observer_block(plant, observer, inputs))
        for y in observer.measured:
            parts.append(blocks.gain(1.0, inputs=y, outputs=f"{y}_meas", name=f"{y}_sensor"))
        fb = [f"{s}_hat" for s in air_states] + fb[n_air:]
    parts.append(ct.ss([], [], [], gain.K, inputs=fb, outputs=[f"{u}_fb" for u in inputs],
                       name="lqr_gain"))
    ext: list[str] = [f"{y}_cmd" for y in gain.tracked]
    for i, u in enumerate(inputs):
        sj = [f"-{u}_fb"] + ([f"{u}_dist"] if not gain.tracked and i == 0 else [])
        parts.append(ct.summing_junction(inputs=sj, output=f"{u}_cmd", name=f"{u}_sign"))
    if not gain.tracked:
        ext = [f"{inputs[0]}_dist"]
    breaks = tuple(LoopBreak(f"{u}_cmd", f"{u} actuator command (plant input)") for u in inputs)
    if observer is not None:  # where an observer loses the LQR margins (Doyle 1978)
        breaks += tuple(LoopBreak(f"{y}_meas", f"{y} measurement into the Kalman filter")
                        for y in observer.measured)
    if outputs is None:
        pout = list(plant.output_labels)
        outputs = ([o for o in pout if o not in ("w", "v")] + list(inputs) +
                   [f"{u}_cmd" for u in inputs])
    kind = "LQI" if gain.tracked else "LQR"
    desc = (f"{kind} state feedback u = -K x on {', '.join(gain.states)}"
            + (f", states estimated by a Kalman filter from {', '.join(observer.measured)}"
               if observer is not None else ""))
    return Architecture(name=kind.lower(), blocks=tuple(parts), inputs=tuple(ext),
                        outputs=tuple(outputs), loop_breaks=breaks, gains=gain.gains,
                        description=desc)



def _allocated(plant, gain: LQRGain, allocation, outputs) -> Architecture:
    M, surfaces = np.atleast_2d(np.asarray(allocation[0], float)), tuple(allocation[1])
    if gain.actuator_tau:
        raise DesignError("allocated LQR: actuators on virtual controls are not supported; "
                          "design on the virtual plant without actuator_tau")
    vplant = virtual_plant(plant, M, gain.inputs, surfaces)
    n_air = len(plant.state_labels)
    if tuple(vplant.state_labels) != gain.states[:n_air]:
        raise DesignError(f"allocated LQR: gain designed on {list(gain.states)}, plant states "
                          f"{list(plant.state_labels)}")
    parts: list = [plant]
    for y in gain.tracked:
        parts.append(ct.summing_junction(inputs=[y, f"-{y}_cmd"], output=f"e_{y}",
                                         name=f"{y}_error"))
        parts.append(ct.ss([[0.0]], [[1.0]], [[1.0]], [[0.0]], inputs=[f"e_{y}"],
                           outputs=[f"xi_{y}"], states=[f"xi_{y}"], name=f"{y}_integrator"))
    parts.append(ct.ss([], [], [], gain.K, inputs=list(gain.states),
                       outputs=[f"{v}_fb" for v in gain.inputs], name="lqr_gain"))
    for i, v in enumerate(gain.inputs):
        sj = [f"-{v}_fb"] + ([f"{v}_dist"] if not gain.tracked and i == 0 else [])
        parts.append(ct.summing_junction(inputs=sj, output=f"{v}_cmd", name=f"{v}_sign"))
    parts.append(ct.ss([], [], [], M, inputs=[f"{v}_cmd" for v in gain.inputs],
                       outputs=[f"{s}_cmd" for s in surfaces], name="allocation"))
    for s in surfaces:
        parts.append(blocks.gain(1.0, inputs=f"{s}_cmd", outputs=s, name=f"{s}_actuator"))
    breaks = tuple(LoopBreak(f"{v}_cmd", f"{v} virtual-control command") for v in gain.inputs)
    breaks += tuple(LoopBreak(f"{s}_cmd", f"{s} surface command (after allocation)")
                    for s in surfaces)
    ext = [f"{y}_cmd" for y in gain.tracked] or [f"{gain.inputs[0]}_dist"]
    if outputs is None:
        outputs = [o for o in plant.output_labels if o != "v"] + list(surfaces)
    return Architecture(name="lqr_allocated", blocks=tuple(parts), inputs=tuple(ext),
                        outputs=tuple(outputs), loop_breaks=breaks, gains=gain.gains,
                        description=(f"LQR on virtual controls {', '.join(gain.inputs)}, "
                                     f"allocated to {', '.join(surfaces)} by a static "
                                     "weighted pseudo-inverse"))
