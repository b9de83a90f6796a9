"""Transfer functions from any named input to any named output, polynomial and factored.

G(s) = C (sI − A)⁻¹ B + D = N(s)/f(s) (UC3M notes, 'Transfer Function'); the denominator is the
characteristic polynomial f(s) = det(sI − A), made monic.
"""

from __future__ import annotations

from dataclasses import dataclass

import control as ct
import numpy as np

from fcsdesign.errors import DesignError


@dataclass(frozen=True)
class TransferFunction:
    """N(s)/f(s) of one input–output pair, with zeros, poles and static gain.

    Parameters
    ----------
    input : str
        Input name (``delta_e`` ...).
    output : str
        Output name (``theta`` ...).
    num : tuple of float
        Numerator coefficients N(s), highest power first (SI: output unit per input unit).
    den : tuple of float
        Denominator f(s) = det(sI - A), monic, highest power first.
    """

    input: str
    output: str
    num: tuple[float, ...]
    den: tuple[float, ...]

    @property
    def zeros(self) -> np.ndarray:
        """Roots of the numerator."""
        return np.roots(self.num) if len(self.num) > 1 else np.array([])

    @property
    def poles(self) -> np.ndarray:
        """Roots of the denominator."""
        return np.roots(self.den)

    @property
    def dc_gain(self) -> float | None:
        """G(0), or None when s = 0 is a pole (free integrator)."""
        return None if abs(self.den[-1]) < 1e-300 else self.num[-1] / self.den[-1]

    def to_control(self) -> ct.TransferFunction:
        """As a python-control TransferFunction (named input and output)."""
        return ct.tf(list(self.num), list(self.den), inputs=[self.input], outputs=[self.output])

    def factored(self) -> str:
        """K (s − z1)(s − z2)… / ((s − p1)…), pairs written as (s² + 2ζωs + ω²)."""
        k = self.num[0] if self.num else 0.0
        return f"{k:.6g} " + _factors(self.zeros) + " / " + _factors(self.poles)

    def to_dict(self) -> dict:
        """JSON-safe dict."""
        return {"input": self.input, "output": self.output, "num": list(self.num),
                "den": list(self.den), "dc_gain": self.dc_gain}

    def __str__(self) -> str:
        return (f"{self.output}/{self.input} = ({_poly(self.num)}) / ({_poly(self.den)})")


def _poly(c) -> str:
    n = len(c) - 1
    terms = []
    for i, a in enumerate(c):
        p = n - i
        var = "" if p == 0 else ("s" if p == 1 else f"s^{p}")
        terms.append(f"{a:+.6g} {var}".strip())
    return " ".join(terms).lstrip("+")


def _factors(roots) -> str:
    roots = sorted(roots, key=lambda z: (abs(z), z.imag))
    out, skip = [], set()
    for i, z in enumerate(roots):
        if i in skip:
            continue
        if abs(z.imag) > 1e-9:
            j = next(k for k in range(i + 1, len(roots)) if k not in skip and
                     abs(roots[k] - np.conj(z)) < 1e-6 * max(1, abs(z)))
            skip.add(j)
            out.append(f"(s^2 {-2 * z.real:+.6g} s {abs(z) ** 2:+.6g})")
        elif abs(z) < 1e-12:
            out.append("s")
        else:
            out.append(f"(s {-z.real:+.6g})")
    return "".join(out) or "1"


def transfer_function(sys: ct.StateSpace, input: str, output: str) -> TransferFunction:
    """The transfer function ``output/input`` of a named state-space system.

    G(s) = C (sI - A)^-1 B + D = N(s)/f(s) with f(s) = det(sI - A) (UC3M Advanced Flight
    Mechanics notes, 'Transfer Function'; Etkin & Reid 1996 §7.1). The numerator comes from
    det(sI - A + b c) = f(s) (1 + c (sI - A)^-1 b), so no polynomial division is needed.

    Parameters
    ----------
    sys : control.StateSpace
        A named system (a plant or closed loop).
    input : str
        Input name.
    output : str
        Output name.

    Returns
    -------
    TransferFunction
        Numerator and monic denominator in SI units (rad for angles), with ``zeros``, ``poles``,
        ``dc_gain``, ``factored()`` and ``to_control()``.

    Examples
    --------
    >>> import fcsdesign
    >>> from fcsdesign.bundled import aircraft_file
    >>> lon = fcsdesign.longitudinal(fcsdesign.load_aircraft(aircraft_file()))
    >>> g = fcsdesign.transfer_function(lon, "delta_e", "theta")
    >>> g.dc_gain < 0  # elevator trailing edge down positive: nose down
    True
    """
    if input not in sys.input_labels:
        raise DesignError(f"input {input!r} not in {list(sys.input_labels)}")
    if output not in sys.output_labels:
        raise DesignError(f"output {output!r} not in {list(sys.output_labels)}")
    i, o = sys.input_labels.index(input), sys.output_labels.index(output)
    A, B, C, D = (np.asarray(M, float) for M in (sys.A, sys.B, sys.C, sys.D))
    den = np.poly(A) if A.size else np.array([1.0])
    # SISO: det(sI − A + b c) = det(sI − A)(1 + c (sI − A)⁻¹ b), so N = poly(A − b c) − f + d f
    b, c, d = B[:, i:i + 1], C[o:o + 1, :], D[o, i]
    num = np.poly(A - b @ c) - den + d * den if A.size else np.array([d])
    scale = max(1.0, float(np.abs(num).max()))
    num = np.trim_zeros(np.where(np.abs(num) < 1e-13 * scale, 0.0, num), "f")
    if num.size == 0:
        num = np.array([0.0])
    return TransferFunction(input, output, tuple(float(x) for x in num),
                            tuple(float(x) for x in den))
