"""Loop-at-a-time and multiloop margins of a block diagram built from named signals.

An architecture is a list of python-control blocks (StateSpace, TransferFunction or linear
InputOutputSystem) whose named outputs feed the inputs of the same name, as in
``control.interconnect``.  Breaking the loop at a signal ``x`` (an actuator command such as
``delta_e_cmd`` or a sensor output such as ``theta``) renames the producer's output to
``x_ret`` and every consumer's input to ``x_inj``; all other loops stay closed.  The loop
transfer function is

    L = -T(x_inj -> x_ret),

so the closed loop is stable iff ``1 + L`` has no right-half-plane zeros (the ``u = -y``
convention of :func:`fcsdesign.analysis.margins.margins`).

The multiloop (MIMO) disk margin breaks several signals at once and bounds the balanced
disk margin with the structured singular value: ``alpha = 1 / max_w mu(S - T)/2`` where mu is
computed for one complex scalar per channel by SLICOT AB13MD (an upper bound, so ``alpha`` is
conservative; python-control ``disk_margins``; Seiler, Packard & Gahinet 2020, sec.
"Multiple-input multiple-output systems").  It guarantees stability for *simultaneous*
independent gain/phase variations in every broken channel.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from dataclasses import dataclass

import control as ct
import numpy as np

from fcsdesign.analysis.frequency import as_siso, frequency_grid
from fcsdesign.analysis.margins import AXIS_TOL, LoopMargins, disk_from_alpha, margins
from fcsdesign.errors import DesignError
from fcsdesign.jsonnum import json_number


def _names(sys: object, attr: str) -> list[str]:
    return list(getattr(sys, attr))


def _cut(blocks: Sequence[object], signals: Sequence[str]) -> list[object]:
    for b in blocks:
        if not isinstance(b, ct.InputOutputSystem):
            raise DesignError(f"break_loop: block {b!r} received; expected a python-control "
                              "system with named inputs and outputs")
    out = []
    produced = {s: 0 for s in signals}
    consumed = {s: 0 for s in signals}
    for b in blocks:
        ins, outs = _names(b, "input_labels"), _names(b, "output_labels")
        new_in = [f"{n}_inj" if n in produced else n for n in ins]
        new_out = [f"{n}_ret" if n in produced else n for n in outs]
        for n in ins:
            if n in consumed:
                consumed[n] += 1
        for n in outs:
            if n in produced:
                produced[n] += 1
        if new_in != ins or new_out != outs:
            b = b.copy(name=b.name, use_prefix_suffix=False)
            b.set_inputs(new_in)
            b.set_outputs(new_out)
        out.append(b)
    everything = sorted({n for b in blocks for n in _names(b, "output_labels")})
    for s in signals:
        if produced[s] != 1 or consumed[s] == 0:
            raise DesignError(
                f"break_loop: signal {s!r} is produced by {produced[s]} block(s) and consumed "
                f"by {consumed[s]}; expected one producer and at least one consumer "
                f"(block outputs: {everything})")
    return out


def _broken(blocks: Sequence[object], signals: Sequence[str], inplist: Sequence[str] = (),
            outlist: Sequence[str] = ()) -> ct.StateSpace:
    cut = _cut(blocks, signals)
    ins = [f"{s}_inj" for s in signals] + list(inplist)
    outs = [f"{s}_ret" for s in signals] + list(outlist)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            T = ct.interconnect(cut, inplist=ins, outlist=outs, check_unused=False)
        except (ValueError, TypeError) as exc:
            raise DesignError(f"break_loop at {list(signals)}: interconnect failed: {exc}") from exc
    if not isinstance(T, ct.StateSpace):
        raise DesignError(f"break_loop at {list(signals)}: the blocks are not all linear; "
                          "linearise them first")
    m = len(signals)
    B, D = np.array(T.B, float), np.array(T.D, float)
    B[:, :m] *= -1  # inject with a minus sign so that the x_inj -> x_ret block is L = -T
    D[:, :m] *= -1
    return ct.ss(T.A, B, T.C, D, inputs=ins, outputs=outs, states=T.state_labels,
                 name=f"L_{'_'.join(signals)}")


def break_loop(blocks: Sequence[object], signal: str, inplist: Sequence[str] | None = None,
               outlist: Sequence[str] | None = None) -> ct.StateSpace:
    """Loop transfer ``L`` at ``signal`` with every other loop closed (see module docstring).

    The signal is cut, a test input ``<signal>_inj`` is injected where it is used and the
    returning ``<signal>_ret`` is measured, so that the loop closes as ``u = -y`` and
    :func:`margins` applies directly (the -1 critical point, whatever the sign at the summing
    junction).

    Parameters
    ----------
    blocks : sequence of control.InputOutputSystem
        The architecture's named blocks (``Architecture.blocks``), as for
        ``control.interconnect``.
    signal : str
        The signal to break (``delta_e_cmd``, ``theta_meas`` ...).
    inplist, outlist : sequence of str, optional
        External inputs and outputs appended after ``<signal>_inj`` / ``<signal>_ret``; the
        ``<signal>_inj -> <signal>_ret`` entry is still ``L`` because ``<signal>_inj`` enters
        with a minus sign (the whole column is negated).

    Returns
    -------
    control.StateSpace
        ``L`` (SISO) or the system with the extra channels.
    """
    if not isinstance(signal, str):
        raise DesignError(f"break_loop: signal {signal!r}; expected one signal name (use "
                          "multiloop_disk_margin for several)")
    return _broken(blocks, [signal], inplist or (), outlist or ())


@dataclass(frozen=True)
class MultiloopDiskMargin:
    """Balanced disk margin for simultaneous variations in every broken channel."""

    signals: tuple[str, ...]
    alpha: float
    omega: float
    gm_db: float
    pm_deg: float
    closed_loop_stable: bool
    method: str

    def to_dict(self) -> dict:
        n = json_number
        return {"signals": list(self.signals), "alpha": n(self.alpha), "omega": n(self.omega),
                "gm_db": n(self.gm_db), "pm_deg": n(self.pm_deg),
                "closed_loop_stable": self.closed_loop_stable, "method": self.method}

    def __str__(self) -> str:
        return (f"Multiloop disk margin at {', '.join(self.signals)}: alpha {self.alpha:.4f} at "
                f"{self.omega:.4g} rad/s, simultaneous GM +-{self.gm_db:.2f} dB, "
                f"PM +-{self.pm_deg:.2f} deg ({self.method})")


@dataclass(frozen=True)
class LoopSet:
    """Loop-at-a-time margins, one :class:`LoopMargins` per broken signal (in order).

    ``loop_set["delta_e_cmd"]`` returns the margins of one loop.

    Parameters
    ----------
    loops : tuple of LoopMargins
        The margins of each loop broken in turn, all others closed.
    multiloop : MultiloopDiskMargin or None
        The balanced disk margin for simultaneous variations in every broken channel.
    """

    loops: tuple[LoopMargins, ...]
    multiloop: MultiloopDiskMargin | None

    def __getitem__(self, signal: str) -> LoopMargins:
        for m in self.loops:
            if m.name == signal:
                return m
        raise DesignError(f"loop {signal!r} received; expected one of "
                          f"{[m.name for m in self.loops]}")

    def to_dict(self) -> dict:
        return {"loops": [m.to_dict() for m in self.loops],
                "multiloop": None if self.multiloop is None else self.multiloop.to_dict()}

    def __str__(self) -> str:
        parts = [str(m) for m in self.loops]
        if self.multiloop is not None:
            parts.append(str(self.multiloop))
        return "\n".join(parts)


def multiloop_disk_margin(blocks: Sequence[object], signals: Sequence[str],
                          omega: np.ndarray | None = None) -> MultiloopDiskMargin:
    """Balanced MIMO disk margin at the simultaneous break of ``signals`` (mu upper bound).

    One complex scalar perturbation per channel, skew sigma = 0 (Seiler, Packard & Gahinet
    2020 §5), through python-control's ``disk_margins`` (SLICOT AB13MD).

    Parameters
    ----------
    blocks : sequence of control.InputOutputSystem
        The architecture's named blocks.
    signals : sequence of str
        The signals broken together (usually the actuator commands ``*_cmd``).
    omega : numpy.ndarray, optional
        Frequencies [rad/s] (default: the union of the loops' adaptive grids).

    Returns
    -------
    MultiloopDiskMargin
        alpha, its frequency [rad/s] and the simultaneous gain [+-dB] and phase [+-deg]
        variations it guarantees (alpha = 0 for an unstable closed loop).
    """
    signals = list(signals)
    L = _broken(blocks, signals)
    A, B, C, D = (np.array(x, float) for x in (L.A, L.B, L.C, L.D))
    m = len(signals)
    try:
        Acl = A - B @ np.linalg.solve(np.eye(m) + D, C)
    except np.linalg.LinAlgError as exc:
        raise DesignError(f"multiloop break at {signals}: I + L(inf) is singular") from exc
    lam = np.linalg.eigvals(Acl) if A.size else np.zeros(0)
    stable = bool(np.all(lam.real < -AXIS_TOL * np.maximum(1, np.abs(lam))))
    method = ("mu upper bound (SLICOT AB13MD via python-control disk_margins), one complex "
              "scalar per channel, balanced skew 0")
    if not stable:
        return MultiloopDiskMargin(tuple(signals), 0.0, 0.0, 0.0, 0.0,
                                   False, method + "; closed loop unstable: alpha = 0")
    if omega is None:
        grids = [frequency_grid(as_siso(L[i, i]), n=200) for i in range(m)]
        omega = np.unique(np.concatenate(grids + [np.abs(lam[np.abs(lam) > 0])]))
        if omega.size > 1500:
            omega = omega[np.linspace(0, omega.size - 1, 1500).astype(int)]
    omega = np.asarray(omega, float)
    dm = np.asarray(ct.disk_margins(L, omega, skew=0.0, returnall=True)[0], float)
    i = int(np.argmin(dm))
    lo, hi = omega[max(i - 1, 0)], omega[min(i + 1, omega.size - 1)]
    fine = np.linspace(lo, hi, 101)
    dmf = np.asarray(ct.disk_margins(L, fine, skew=0.0, returnall=True)[0], float)
    j = int(np.argmin(dmf))
    alpha, w = (dmf[j], fine[j]) if dmf[j] < dm[i] else (dm[i], omega[i])
    d = disk_from_alpha(float(alpha), 0.0, float(w))
    return MultiloopDiskMargin(tuple(signals), d.alpha, d.omega, d.gm_db, d.pm_deg, True,
                               method)


def loop_margins(blocks: Sequence[object], signals: Sequence[str],
                 multiloop: bool = True) -> LoopSet:
    """Margins of each loop broken in turn at ``signals`` (all others closed).

    Parameters
    ----------
    blocks : sequence of control.InputOutputSystem
        The architecture's named blocks.
    signals : sequence of str
        The loop-break signals (a single name is accepted).
    multiloop : bool
        With more than one signal, also compute :func:`multiloop_disk_margin`.

    Returns
    -------
    LoopSet
        One :class:`LoopMargins` per signal, and the multiloop disk margin or None.
    """
    if isinstance(signals, str):
        signals = [signals]
    loops = tuple(margins(break_loop(blocks, s), name=s) for s in signals)
    ml = multiloop_disk_margin(blocks, signals) if multiloop and len(signals) > 1 else None
    return LoopSet(loops, ml)
