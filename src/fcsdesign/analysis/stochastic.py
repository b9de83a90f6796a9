"""Stochastic analysis of continuous LTI systems driven by white noise (any shaping filter).

Convention (the one of :mod:`fcsdesign.analysis.turbulence`): the inputs are continuous white
noise of intensity W, E[n(t) n(t + tau)^T] = W delta(tau) (two-sided PSD W), and spectra are
**one-sided**, sigma^2 = integral_0^inf Phi(omega) d omega:

* :func:`lyapunov_rms` — the exact stationary covariance A X + X A^T + B W B^T = 0 and the
  output RMS sqrt(diag(C X C^T)); an output with white-noise feed-through (D W D^T > 0) has
  no finite variance;
* :func:`simulate_white_noise` — exact zero-order-hold simulation, samples of variance W/dt
  held over each step;
* :func:`output_spectrum` and :func:`welch_spectrum` — Phi_y(omega) = (1/pi) diag(G W G^H)
  and Welch's per-Hz density P(f) as P/(2 pi).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import control
import numpy as np
import scipy.linalg
import scipy.signal

from fcsdesign.analysis.time import zoh
from fcsdesign.errors import DesignError, non_negative, positive
from fcsdesign.jsonnum import json_number

__all__ = [
    "NoiseSimulation",
    "RmsResult",
    "Spectrum",
    "lyapunov_rms",
    "output_spectrum",
    "simulate_white_noise",
    "welch_spectrum",
]


# ---------------------------------------------------------------------------- Lyapunov RMS
def _as_ss(sys) -> control.StateSpace:
    if isinstance(sys, control.TransferFunction):
        sys = control.ss(sys)
    if not isinstance(sys, control.StateSpace):
        raise DesignError(
            f"sys = {type(sys).__name__}; expected a python-control StateSpace (or "
            "TransferFunction) driven by white noise"
        )
    if sys.isdtime(strict=True):
        raise DesignError(f"sys has dt = {sys.dt!r}; expected a continuous-time system (dt = 0)")
    return sys


def _intensity(noise_intensity, m: int) -> np.ndarray:
    W = np.asarray(noise_intensity, dtype=float)
    if W.ndim == 0:
        W = float(W) * np.eye(m)
    elif W.ndim == 1:
        if W.shape != (m,):
            raise DesignError(
                f"noise_intensity has {W.shape[0]} entries; expected {m} (one per input)"
            )
        W = np.diag(W)
    if W.shape != (m, m) or not np.all(np.isfinite(W)):
        raise DesignError(
            f"noise_intensity shape {W.shape}; expected a scalar, {m} values or an {m}x{m} matrix"
        )
    if not np.allclose(W, W.T, rtol=1e-12, atol=0.0):
        raise DesignError("noise_intensity matrix is not symmetric; expected W = W^T >= 0")
    if np.min(np.linalg.eigvalsh(W)) < -1e-12 * max(1.0, float(np.max(np.abs(W)))):
        raise DesignError("noise_intensity matrix has a negative eigenvalue; expected W >= 0")
    return W


@dataclass(frozen=True)
class RmsResult:
    """Steady-state output RMS of a linear system driven by white noise (Lyapunov).

    ``rms[i]`` is None where it does not exist: ``status[i]`` is ``"unstable"`` (the system
    has a pole with Re >= 0) or ``"infinite"`` (white noise reaches the output through D).
    Units are those of each output (SI).
    """

    outputs: tuple[str, ...]
    rms: tuple[float | None, ...]
    status: tuple[str, ...]
    stable: bool
    covariance: tuple[tuple[float | None, ...], ...]
    noise_inputs: tuple[str, ...]
    noise_intensity: tuple[tuple[float, ...], ...]
    max_real_pole: float
    convention: str = ("E[n(t) n(t+tau)^T] = W delta(tau) (two-sided PSD W); "
                       "sigma_y^2 = diag(C X C^T), A X + X A^T + B W B^T = 0")

    def rms_of(self, output: str) -> float | None:
        if output not in self.outputs:
            raise DesignError(f"output = {output!r}; expected one of {list(self.outputs)}")
        return self.rms[self.outputs.index(output)]

    def __getitem__(self, output: str) -> float | None:
        return self.rms_of(output)

    def to_dict(self) -> dict:
        return {
            "outputs": list(self.outputs),
            "rms": {o: json_number(r) for o, r in zip(self.outputs, self.rms, strict=True)},
            "status": dict(zip(self.outputs, self.status, strict=True)),
            "stable": self.stable,
            "covariance": [[json_number(v) for v in row] for row in self.covariance],
            "noise_inputs": list(self.noise_inputs),
            "noise_intensity": [list(row) for row in self.noise_intensity],
            "max_real_pole": json_number(self.max_real_pole),
            "convention": self.convention,
        }

    def __str__(self) -> str:
        lines = ["Steady-state RMS (Lyapunov)" + ("" if self.stable else ": UNSTABLE, no RMS")]
        for o, r, s in zip(self.outputs, self.rms, self.status, strict=True):
            lines.append(f"  {o:<14} {r:.6g}" if r is not None else f"  {o:<14} {s}")
        return "\n".join(lines)


def lyapunov_rms(sys, noise_intensity=1.0) -> RmsResult:
    """Exact steady-state output RMS of ``sys`` driven by white noise of intensity W.

    Solves A X + X A^T + B W B^T = 0 (``scipy.linalg.solve_continuous_lyapunov``); output
    covariance C X C^T (Kwakernaak & Sivan, *Linear Optimal Control Systems*, 1972, §1.11.2;
    Stevens & Lewis, *Aircraft Control and Simulation*, 2nd ed., §6.7). W: a scalar (same
    intensity on every input), one value per input, or the full matrix. With the Dryden
    filters of this module, W = 1.
    """
    sys = _as_ss(sys)
    A, B, C, D = (np.asarray(x, dtype=float) for x in (sys.A, sys.B, sys.C, sys.D))
    W = _intensity(noise_intensity, sys.ninputs)
    outputs = tuple(sys.output_labels)
    eig = np.linalg.eigvals(A) if A.size else np.array([])
    max_re = float(np.max(eig.real)) if eig.size else -math.inf
    stable = max_re < 0.0
    feed = np.diag(D @ W @ D.T) > 0.0
    if not stable:
        none_row = tuple(None for _ in outputs)
        return RmsResult(
            outputs=outputs, rms=none_row, status=tuple("unstable" for _ in outputs),
            stable=False, covariance=tuple(none_row for _ in outputs),
            noise_inputs=tuple(sys.input_labels), noise_intensity=tuple(map(tuple, W)),
            max_real_pole=max_re,
        )
    if A.size:
        X = scipy.linalg.solve_continuous_lyapunov(A, -(B @ W @ B.T))
        X = 0.5 * (X + X.T)
        Y = C @ X @ C.T
    else:
        Y = np.zeros((len(outputs), len(outputs)))
    rms: list[float | None] = []
    status: list[str] = []
    for i in range(len(outputs)):
        if feed[i]:
            rms.append(None)
            status.append("infinite")
        else:
            rms.append(math.sqrt(max(float(Y[i, i]), 0.0)))
            status.append("finite")
    cov = tuple(
        tuple(None if (feed[i] or feed[j]) else float(Y[i, j]) for j in range(len(outputs)))
        for i in range(len(outputs))
    )
    return RmsResult(
        outputs=outputs, rms=tuple(rms), status=tuple(status), stable=True, covariance=cov,
        noise_inputs=tuple(sys.input_labels), noise_intensity=tuple(map(tuple, W)),
        max_real_pole=max_re,
    )


# ---------------------------------------------------------------------------- simulation
@dataclass(frozen=True, eq=False)
class NoiseSimulation:
    """A simulated random time history (after the discarded transient).

    ``y`` has one row per output (SI); ``rms`` is the sample RMS about zero. The noise was
    w_k ~ N(0, W/dt), held constant over each step (zero-order hold), seeded with ``seed``.
    """

    t: np.ndarray
    y: np.ndarray
    outputs: tuple[str, ...]
    rms: tuple[float, ...]
    dt: float
    duration: float
    discarded: float
    seed: int
    noise_variance: tuple[tuple[float, ...], ...]

    def rms_of(self, output: str) -> float:
        if output not in self.outputs:
            raise DesignError(f"output = {output!r}; expected one of {list(self.outputs)}")
        return self.rms[self.outputs.index(output)]

    def signal(self, output: str) -> np.ndarray:
        self.rms_of(output)
        return self.y[self.outputs.index(output)]

    def to_dict(self) -> dict:
        return {
            "outputs": list(self.outputs),
            "rms": dict(zip(self.outputs, self.rms, strict=True)),
            "dt": self.dt, "duration": self.duration, "discarded": self.discarded,
            "samples": int(self.t.size), "seed": self.seed,
            "noise_variance": [list(r) for r in self.noise_variance],
            "noise": "w_k ~ N(0, W/dt), zero-order hold",
        }

    def __str__(self) -> str:
        lines = [f"Simulated white-noise response: {self.t.size} samples, dt = {self.dt:g} s, "
                 f"seed {self.seed}"]
        lines += [f"  {o:<14} rms {r:.6g}" for o, r in zip(self.outputs, self.rms, strict=True)]
        return "\n".join(lines)


def _run_discrete(Ad, Bd, C, D, w, chunk: int = 1 << 17) -> np.ndarray:
    """y_k = C x_k + D w_k, x_{k+1} = Ad x_k + Bd w_k, x_0 = 0; by complex Schur + lfilter."""
    n = Ad.shape[0]
    N = w.shape[1]
    if n == 0:
        return D @ w
    y = np.empty((C.shape[0], N))
    T, Q = scipy.linalg.schur(Ad.astype(complex), output="complex")
    G = Q.conj().T @ Bd
    CQ = C @ Q
    z_start = np.zeros(n, dtype=complex)
    for s0 in range(0, N, chunk):
        wc = w[:, s0:s0 + chunk]
        L = wc.shape[1]
        g = G @ wc
        z = np.empty((n, L), dtype=complex)
        for i in range(n - 1, -1, -1):
            drive = g[i] + (T[i, i + 1:] @ z[i + 1:] if i < n - 1 else 0.0)
            lam = T[i, i]
            nxt, _ = scipy.signal.lfilter([1.0], [1.0, -lam], drive, zi=[lam * z_start[i]])
            z[i, 0] = z_start[i]
            z[i, 1:] = nxt[:-1]
            z_start[i] = nxt[-1]
        y[:, s0:s0 + L] = (CQ @ z).real + D @ wc
    return y


def simulate_white_noise(
    sys,
    duration: float,
    dt: float,
    noise_intensity=1.0,
    *,
    seed: int = 0,
    discard: float | None = None,
) -> NoiseSimulation:
    """Long random time history of ``sys`` driven by sampled white noise (a cross-check).

    The continuous intensity W becomes discrete samples w_k ~ N(0, W/dt), held over each
    step; the system is discretised exactly for that hold. The sampled output variance tends
    to the Lyapunov value as dt -> 0 (bias of order dt times the fastest pole excited).
    ``discard`` [s] of initial transient from x_0 = 0 is dropped (default 10 times the
    slowest time constant, at most half the run). Deterministic for a given ``seed``.
    """
    sys = _as_ss(sys)
    duration = positive(duration, "duration", "simulated time, s")
    dt = positive(dt, "dt", "time step, s")
    W = _intensity(noise_intensity, sys.ninputs)
    A, B, C, D = (np.asarray(x, dtype=float) for x in (sys.A, sys.B, sys.C, sys.D))
    eig = np.linalg.eigvals(A) if A.size else np.array([-1.0])
    if np.max(eig.real) >= 0.0:
        raise DesignError(
            f"sys has a pole with Re = {np.max(eig.real):.4g} >= 0; expected a stable system "
            "(a stationary random response does not exist)"
        )
    if discard is None:
        discard = min(10.0 / float(np.min(-eig.real)), 0.5 * duration)
    discard = non_negative(discard, "discard", "initial transient to drop, s")
    n_keep = int(round(duration / dt))
    n_drop = int(round(discard / dt))
    if n_keep < 2:
        raise DesignError(f"duration/dt = {duration / dt:g}; expected at least 2 samples")
    rng = np.random.default_rng(seed)
    Wd = W / dt
    lam, U = np.linalg.eigh(Wd)  # Wd = U diag(lam) U^T; works for singular W >= 0 too
    w = (U * np.sqrt(np.clip(lam, 0.0, None))) @ rng.standard_normal((sys.ninputs,
                                                                       n_drop + n_keep))
    if A.size:
        Ad, Bd = zoh(A, B, dt)
    else:
        Ad, Bd = np.zeros((0, 0)), np.zeros((0, sys.ninputs))
    y = _run_discrete(Ad, Bd, C, D, w)[:, n_drop:]
    t = (n_drop + np.arange(n_keep)) * dt
    rms = tuple(float(np.sqrt(np.mean(row**2))) for row in y)
    return NoiseSimulation(
        t=t, y=y, outputs=tuple(sys.output_labels), rms=rms, dt=dt, duration=n_keep * dt,
        discarded=n_drop * dt, seed=int(seed), noise_variance=tuple(map(tuple, Wd)),
    )


# ---------------------------------------------------------------------------- spectra of outputs
@dataclass(frozen=True, eq=False)
class Spectrum:
    """One-sided output spectra Phi_y(omega) [unit^2/(rad/s)], sigma^2 = int_0^inf Phi d omega.

    ``phi`` has one row per output; ``method`` is ``"analytic"`` or ``"welch"``.
    """

    omega: np.ndarray
    outputs: tuple[str, ...]
    phi: np.ndarray
    method: str
    convention: str = "one-sided, omega in rad/s, sigma^2 = integral_0^inf Phi(omega) d omega"

    def of(self, output: str) -> np.ndarray:
        if output not in self.outputs:
            raise DesignError(f"output = {output!r}; expected one of {list(self.outputs)}")
        return self.phi[self.outputs.index(output)]

    def to_dict(self) -> dict:
        return {
            "omega": [float(x) for x in self.omega],
            "phi": {o: [json_number(v) for v in self.phi[i]] for i, o in enumerate(self.outputs)},
            "method": self.method, "convention": self.convention,
        }

    def __str__(self) -> str:
        return (f"{self.method} spectrum of {', '.join(self.outputs)}: {self.omega.size} "
                f"frequencies {self.omega[0]:.3g} to {self.omega[-1]:.3g} rad/s")


def output_spectrum(sys, omega, noise_intensity=1.0) -> Spectrum:
    """Analytic one-sided output spectra Phi_y = (1/pi) diag(G(j omega) W G(j omega)^H)."""
    sys = _as_ss(sys)
    W = _intensity(noise_intensity, sys.ninputs)
    omega = np.asarray(omega, dtype=float).reshape(-1)
    if omega.size == 0 or np.any(omega < 0.0) or not np.all(np.isfinite(omega)):
        raise DesignError("omega must be a non-empty array of finite frequencies >= 0 rad/s")
    resp = sys.frequency_response(omega)
    G = np.asarray(resp.complex).reshape(sys.noutputs, sys.ninputs, omega.size)
    phi = np.einsum("ijk,jl,ilk->ik", G, W, G.conj()).real / math.pi
    return Spectrum(omega=omega, outputs=tuple(sys.output_labels), phi=phi, method="analytic")


def welch_spectrum(sim: NoiseSimulation, *, nperseg: int | None = None) -> Spectrum:
    """Welch estimate (``scipy.signal.welch``, Hann window) of a simulation's output spectra.

    Welch's one-sided density per Hz, P(f), is converted to the module's convention,
    Phi(omega) = P(f)/(2 pi) at omega = 2 pi f, so int Phi d omega = int P df = sigma^2.
    """
    if not isinstance(sim, NoiseSimulation):
        raise DesignError(f"sim = {type(sim).__name__}; expected a NoiseSimulation")
    if nperseg is None:
        nperseg = min(sim.t.size, 4096)
    f, P = scipy.signal.welch(sim.y, fs=1.0 / sim.dt, nperseg=int(nperseg), axis=-1,
                              detrend=False)
    phi = np.atleast_2d(P) / (2.0 * math.pi)
    return Spectrum(omega=2.0 * math.pi * f, outputs=sim.outputs, phi=phi, method="welch")
