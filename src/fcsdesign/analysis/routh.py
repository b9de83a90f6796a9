"""Routh array and Routh's discriminant (Etkin & Reid 1996 §6.2).

For A λ⁴ + B λ³ + C λ² + D λ + E (A > 0) the motion is stable iff A, B, C, D, E > 0 and
R = D (B C − A D) − B² E > 0. The general array handles any degree; a zero first-column entry
is replaced by a small ε (the classical ε method) and flagged.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class RouthResult:
    """The Routh array, its first column, sign changes and the stability verdict.

    Parameters
    ----------
    coefficients : tuple of float
        The polynomial, highest power first (made positive-leading).
    rows : tuple of tuple of float
        The Routh array, row s^n first.
    sign_changes : int
        Sign changes in the first column: the number of right-half-plane roots.
    stable : bool
        True when every root has Re < 0.
    discriminant : float or None
        Routh's discriminant R = D (B C - A D) - B^2 E of a quartic (Etkin & Reid 1996 §6.2);
        None for other degrees.
    epsilon_used : bool
        True when a zero first-column entry was replaced by a small epsilon.
    """

    coefficients: tuple[float, ...]
    rows: tuple[tuple[float, ...], ...]
    sign_changes: int
    stable: bool
    discriminant: float | None  # Routh's R, quartics only
    epsilon_used: bool

    @property
    def first_column(self) -> tuple[float, ...]:
        """First element of every row."""
        return tuple(r[0] for r in self.rows)

    def to_dict(self) -> dict:
        """JSON-safe dict."""
        return {"coefficients": list(self.coefficients), "rows": [list(r) for r in self.rows],
                "sign_changes": self.sign_changes, "stable": self.stable,
                "discriminant": self.discriminant, "epsilon_used": self.epsilon_used}

    def __str__(self) -> str:
        n = len(self.rows) - 1
        lines = [f"s^{n - i}: " + "  ".join(f"{v:.5g}" for v in r) for i, r in
                 enumerate(self.rows)]
        verdict = "stable" if self.stable else f"unstable ({self.sign_changes} RHP roots)"
        if self.discriminant is not None:
            verdict += f"; Routh's discriminant R = {self.discriminant:.6g}"
        return "\n".join(lines + [verdict])


def routh(coefficients, eps: float = 1e-9) -> RouthResult:
    """Routh array of a polynomial given highest power first.

    For the quartic A s^4 + B s^3 + C s^2 + D s + E (A > 0) of the airplane's characteristic
    equation, stability holds iff all coefficients and Routh's discriminant
    R = D (B C - A D) - B^2 E are positive (Etkin & Reid 1996 §6.2).

    Parameters
    ----------
    coefficients : sequence of float
        Polynomial coefficients, highest power first (degree >= 1).
    eps : float
        Replacement of a zero first-column entry (the classical epsilon method; flagged).

    Returns
    -------
    RouthResult
        The array, sign changes, verdict and (quartics) Routh's discriminant.

    Examples
    --------
    >>> import fcsdesign
    >>> r = fcsdesign.routh([1.0, 2.0, 3.0, 4.0, 5.0])
    >>> r.stable, r.sign_changes
    (False, 2)
    """
    c = np.trim_zeros(np.asarray(coefficients, float), "f")
    if c.size < 2:
        raise ValueError(f"coefficients = {list(coefficients)}; expected a polynomial of degree "
                         ">= 1")
    if c[0] < 0:
        c = -c
    n = c.size - 1
    width = n // 2 + 1
    rows = [np.zeros(width), np.zeros(width)]
    rows[0][: len(c[0::2])] = c[0::2]
    rows[1][: len(c[1::2])] = c[1::2]
    used = False
    for _ in range(n - 1):
        a, b = rows[-2], rows[-1]
        if b[0] == 0.0:
            if np.all(b == 0.0):  # row of zeros: auxiliary polynomial derivative
                order = n - len(rows) + 2
                b = np.array([a[k] * (order - 2 * k) for k in range(width)])
                rows[-1] = b
            if b[0] == 0.0:
                b = b.copy()
                b[0] = eps
                rows[-1] = b
            used = True
        new = np.zeros(width)
        for k in range(width - 1):
            new[k] = (b[0] * a[k + 1] - a[0] * b[k + 1]) / b[0]
        rows.append(new)
    first = [r[0] for r in rows]
    changes = int(sum(1 for x, y in zip(first, first[1:], strict=False) if x * y < 0))
    disc = None
    if n == 4:
        A, B, C, D, E = c
        disc = float(D * (B * C - A * D) - B**2 * E)
    stable = changes == 0 and all(x > 0 for x in first) and not used
    trimmed = tuple(tuple(float(v) for v in r[: max(1, width - i // 2)]) for i, r in
                    enumerate(rows))
    return RouthResult(tuple(float(x) for x in c), trimmed, changes, stable, disc, used)
