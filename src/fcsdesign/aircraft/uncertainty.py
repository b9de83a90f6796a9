"""Uncertainty in the aerodynamic and mass data: the model, its file format and the sampler.

An :class:`UncertaintyModel` gives each uncertain parameter a spread: ``relative`` (a
fraction of the nominal value, 0.1 = 10 %) or ``absolute`` (SI units for dimensional
derivatives, mass and inertias; per rad for nondimensional coefficients), distributed
``normal`` (the spread is one standard deviation, optionally truncated at ``truncate``
standard deviations) or ``uniform`` (the spread is the half-width). Parameters may be
correlated in groups: ``shared: true`` (one draw for the whole group) or a correlation
coefficient. Draws use a Gaussian copula: correlated standard normal deviates ``z``
(Cholesky factor of the group's correlation matrix), mapped to each parameter's marginal
(``u = Phi(z)``; uniform: ``2u - 1``; truncated normal: the quantile of ``u`` rescaled to the
truncation interval), so the coefficient is that of the underlying normal deviates.
A seed gives reproducible samples (``numpy.random.default_rng``). :meth:`UncertaintyModel.
corners` enumerates the ``2^k`` worst-case corners of k chosen parameters at plus/minus
``level`` spreads (a shared group moves as one).

How a sample perturbs a :class:`~fcsdesign.aircraft.model.Condition` (which stores
dimensional, unnormalised derivatives, Etkin & Reid 1996 §4.4):

* a dimensional key (``M_w``, ``N_r``, ``L_da`` …) changes that derivative;
* a nondimensional key (``Cm_alpha``, ``Cn_beta`` …) changes the dimensional derivative it
  maps to by Etkin & Reid (1996) Tables 4.4/4.5 (:mod:`fcsdesign.aircraft.derivatives`),
  ``D = a C + b`` with ``a`` the dynamic-pressure factor and ``b`` the weight terms of
  ``X_u``/``Z_u`` (0 otherwise): a relative spread scales ``C`` (``D' = b + (D - b)(1 + d)``),
  an absolute one adds ``a dC`` — exact, so the nondimensional values need not be kept;
* ``mass``, ``Ix``, ``Iy``, ``Iz``, ``Ixz`` change the mass properties; the aerodynamic
  derivatives (the trim weight terms of ``X_u`` and ``Z_u`` included) keep their nominal
  values — the mass uncertainty is inertial, at the same trim;
* for a ``form: matrices`` axis (a published plant, e.g. the JSBSim-derived files) the
  aerodynamic part of each printed entry is read as an equivalent dimensional derivative:
  ``A - A_kin`` (``A_kin`` the kinematic and gravity entries: U0, W0, g cos theta0,
  g sin theta0 and the theta/phi rows) times the mass for the force rows (u, w; v), times
  ``Iy`` for the q row, and ``[L; N] = [[Ix, -Ixz], [-Ixz, Iz]] [a_p; a_r]`` for the primed
  p and r rows (Etkin & Reid 1996 eq. 4.9,20); the entry of row q, column w is thus
  ``M_w/Iy`` and ``Cm_alpha`` perturbs it. Derivatives folded into the printed rows
  (``X_wdot``, ``Z_wdot``, ``M_wdot`` and their coefficients) cannot be separated and do not
  apply; a mass change rescales the aerodynamic part of the force rows (exact when
  ``Z_wdot = 0``), an inertia change re-primes the moment rows.

Keys for an axis the condition has no data for are ignored, so one file serves every
aircraft. File format: :func:`load_uncertainty` and ``docs/uncertainty.md``; the shipped
default is :func:`default_uncertainty`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from scipy.special import ndtr, ndtri

from fcsdesign.aircraft.derivatives import (
    DIM_KEYS,
    NONDIM_KEYS,
    lateral_from_nondim,
    longitudinal_from_nondim,
)
from fcsdesign.aircraft.model import Condition, Inertia
from fcsdesign.errors import DataError, DesignError
from fcsdesign.files import load_yaml

FORMAT = "fcsdesign-uncertainty/1"
MASS_KEYS = ("mass", "Ix", "Iy", "Iz", "Ixz")
_NONDIM = {k: axis for axis, keys in NONDIM_KEYS.items() for k in keys}
_DIM = {k: axis for axis, keys in DIM_KEYS.items() for k in keys}
KEYS = tuple(_NONDIM) + tuple(_DIM) + MASS_KEYS
_DISTRIBUTIONS = ("normal", "uniform")
_MAX_CORNERS = 16


# ------------------------------------------------------------------------------ model
@dataclass(frozen=True)
class Spread:
    """The spread of one parameter: ``value`` is a fraction (relative) or an amount in SI
    (absolute); one standard deviation (normal) or the half-width (uniform)."""

    key: str
    kind: str
    value: float
    distribution: str = "normal"
    truncate: float | None = None
    source: str = ""

    def to_dict(self) -> dict:
        return {"key": self.key, "kind": self.kind, "value": self.value,
                "distribution": self.distribution, "truncate": self.truncate,
                "source": self.source}


@dataclass(frozen=True)
class Group:
    """Correlated parameters: ``correlation`` 1 means one shared draw."""

    name: str
    keys: tuple[str, ...]
    correlation: float

    def to_dict(self) -> dict:
        return {"name": self.name, "parameters": list(self.keys),
                "correlation": self.correlation}


@dataclass(frozen=True)
class UncertaintyModel:
    """Spreads, correlated groups and default corner parameters (see module docstring)."""

    name: str
    spreads: tuple[Spread, ...]
    groups: tuple[Group, ...] = ()
    corner_keys: tuple[str, ...] = ()
    source: str = ""
    path: str = ""

    def __post_init__(self) -> None:
        where = self.path or self.name or "uncertainty model"
        seen: dict[str, str] = {}
        for s in self.spreads:
            if s.key not in KEYS:
                raise DataError(where, f"parameters.{s.key}", s.key,
                                "a derivative key (e.g. Cm_alpha, M_w), mass, Ix, Iy, Iz or Ixz")
            target = _NONDIM_TARGET.get(s.key, s.key)
            if target in seen:
                raise DataError(where, f"parameters.{s.key}", s.key,
                                f"one spread per derivative: {seen[target]} already perturbs "
                                f"{target}")
            seen[target] = s.key
        keys = [s.key for s in self.spreads]
        if len(set(keys)) != len(keys):
            raise DataError(where, "parameters", keys, "each parameter once")
        grouped: set[str] = set()
        for g in self.groups:
            for k in g.keys:
                if k not in keys:
                    raise DataError(where, f"groups.{g.name}.parameters", k,
                                    f"a parameter with a spread (one of {keys})")
                if k in grouped:
                    raise DataError(where, f"groups.{g.name}.parameters", k,
                                    "each parameter in at most one group")
                grouped.add(k)
        for k in self.corner_keys:
            if k not in keys:
                raise DataError(where, "corners", k, f"a parameter with a spread ({keys})")

    @property
    def keys(self) -> tuple[str, ...]:
        return tuple(s.key for s in self.spreads)

    def spread(self, key: str) -> Spread:
        for s in self.spreads:
            if s.key == key:
                return s
        raise DesignError(f"uncertainty model {self.name!r}: no parameter {key!r}; "
                          f"parameters are {list(self.keys)}")

    # -------------------------------------------------------------- sampling
    def sample(self, n: int, seed: int | None = None) -> Samples:
        """``n`` Monte Carlo samples (reproducible with ``seed``)."""
        if isinstance(n, bool) or not isinstance(n, int | np.integer) or n < 0:
            raise DesignError(f"sample count {n!r}; expected a non-negative integer")
        k = len(self.spreads)
        rng = np.random.default_rng(seed)
        z = rng.standard_normal((int(n), k))
        index = {key: i for i, key in enumerate(self.keys)}
        for g in self.groups:
            cols = [index[key] for key in g.keys]
            z[:, cols] = z[:, cols] @ _correlation_factor(g, self.path or self.name).T
        u = np.empty_like(z)
        for i, s in enumerate(self.spreads):
            u[:, i] = _marginal(z[:, i], s)
        return Samples(self, u, "monte_carlo", seed)

    def corners(self, keys: Sequence[str] | None = None, level: float = 1.0) -> Samples:
        """The ``2^k`` corners of ``keys`` (default: the model's ``corners``) at plus/minus
        ``level`` spreads, every other parameter nominal. The members of a shared group
        (correlation 1) move together."""
        keys = list(self.corner_keys if keys is None else keys)
        if not keys:
            raise DesignError(f"uncertainty model {self.name!r}: no corner parameters; give "
                              "keys or a 'corners' list in the file")
        if not math.isfinite(level) or level <= 0:
            raise DesignError(f"corner level {level!r}; expected a positive number of spreads")
        for key in keys:
            self.spread(key)
        variables: list[list[str]] = []
        for key in keys:
            g = next((g for g in self.groups if key in g.keys and g.correlation == 1.0), None)
            members = list(g.keys) if g is not None else [key]
            if not any(set(members) & set(v) for v in variables):
                variables.append(members)
        if len(variables) > _MAX_CORNERS:
            raise DesignError(f"{len(variables)} corner variables ({2 ** len(variables)} "
                              f"corners); expected at most {_MAX_CORNERS}")
        index = {key: i for i, key in enumerate(self.keys)}
        signs = np.array(np.meshgrid(*[[-1.0, 1.0]] * len(variables), indexing="ij"))
        signs = signs.reshape(len(variables), -1).T
        u = np.zeros((signs.shape[0], len(self.spreads)))
        for j, members in enumerate(variables):
            for key in members:
                u[:, index[key]] = level * signs[:, j]
        return Samples(self, u, "corners", None)

    def nominal(self) -> Samples:
        """One sample with every parameter at its nominal value."""
        return Samples(self, np.zeros((1, len(self.spreads))), "nominal", None)

    def to_dict(self) -> dict:
        return {"name": self.name, "source": self.source, "path": self.path,
                "parameters": [s.to_dict() for s in self.spreads],
                "groups": [g.to_dict() for g in self.groups],
                "corners": list(self.corner_keys)}

    def __str__(self) -> str:
        lines = [f"Uncertainty model {self.name!r}: {len(self.spreads)} parameters"]
        for s in self.spreads:
            amount = f"{100 * s.value:g} %" if s.kind == "relative" else f"{s.value:g} (SI)"
            trunc = f", truncated at {s.truncate:g} sigma" if s.truncate else ""
            lines.append(f"  {s.key:12s} {amount:>12s} {s.distribution}{trunc}")
        lines += [f"  group {g.name}: {', '.join(g.keys)} (correlation {g.correlation:g})"
                  for g in self.groups]
        return "\n".join(lines)


def _correlation_factor(g: Group, where: str) -> np.ndarray:
    m = len(g.keys)
    if g.correlation == 1.0:  # one shared draw: every member takes the first deviate
        F = np.zeros((m, m))
        F[:, 0] = 1.0
        return F
    R = np.full((m, m), g.correlation)
    np.fill_diagonal(R, 1.0)
    try:
        return np.linalg.cholesky(R)
    except np.linalg.LinAlgError:
        raise DataError(where, f"groups.{g.name}.correlation", g.correlation,
                        f"a coefficient in (-1/{m - 1}, 1] (a positive-definite correlation "
                        f"matrix for {m} parameters)") from None


def _marginal(z: np.ndarray, s: Spread) -> np.ndarray:
    """Standard normal deviates -> the parameter's standardised deviate (Gaussian copula)."""
    if s.distribution == "uniform":
        return 2.0 * ndtr(z) - 1.0
    if s.truncate:
        lo, hi = ndtr(-s.truncate), ndtr(s.truncate)
        return ndtri(lo + (hi - lo) * ndtr(z))
    return z


@dataclass(frozen=True, eq=False)
class Samples:
    """N draws of an :class:`UncertaintyModel`: ``u`` (N, k) standardised deviates (normal:
    in standard deviations; uniform: in half-widths, -1..1), one column per ``keys``."""

    model: UncertaintyModel
    u: np.ndarray
    kind: str = "monte_carlo"
    seed: int | None = None

    def __len__(self) -> int:
        return int(self.u.shape[0])

    @property
    def keys(self) -> tuple[str, ...]:
        return self.model.keys

    @property
    def deltas(self) -> np.ndarray:
        """(N, k): the relative change (fraction) or absolute change (SI) of each key."""
        return self.u * np.array([s.value for s in self.model.spreads])[None, :]

    def column(self, key: str) -> np.ndarray:
        return self.deltas[:, self.keys.index(key)]

    def take(self, index) -> Samples:
        idx = np.arange(len(self))[index]
        return Samples(self.model, self.u[np.atleast_1d(idx)], self.kind, self.seed)

    def to_dict(self) -> dict:
        return {"kind": self.kind, "seed": self.seed, "keys": list(self.keys),
                "deltas": self.deltas.tolist()}

    def __str__(self) -> str:
        return (f"{len(self)} {self.kind.replace('_', ' ')} samples of {self.model.name!r} "
                f"({len(self.keys)} parameters, seed {self.seed})")


# ------------------------------------------------------------------------------ file
def load_uncertainty(path: str | Path) -> UncertaintyModel:
    """Load an uncertainty file (YAML)::

        format: fcsdesign-uncertainty/1
        name: typical wind-tunnel accuracy
        source: "..."                    # citation of the numbers
        distribution: normal             # default for every parameter (normal | uniform)
        truncate: 3.0                    # default truncation of normal draws [sigma]
        parameters:
          Cm_alpha: {relative: 0.10}     # 10 % (1 sigma)
          Cn_dr: {relative: 0.15, distribution: uniform}
          M_de: {absolute: 2.0e6}        # N m/rad
          mass: {relative: 0.02}
        groups:
          - {name: rudder, parameters: [Cn_dr, CY_dr], shared: true}
          - {name: dihedral, parameters: [Cl_beta, Cl_p], correlation: 0.5}
        corners: [Cn_beta, Cn_r, Cn_dr]  # default corner parameters
    """
    path = Path(path)
    try:
        raw = load_yaml(path.read_text())
    except OSError as exc:
        raise DataError(path, "", None, f"a readable file ({exc.strerror})") from None
    except yaml.YAMLError as exc:
        raise DataError(path, "", "unparsable YAML", f"valid YAML ({exc})") from None
    return _model(raw, str(path))


def default_uncertainty() -> UncertaintyModel:
    """The shipped default: typical wind-tunnel and flight-test accuracies (see the file's
    comments for the sources and for which numbers are engineering judgement)."""
    ref = resources.files("fcsdesign") / "data" / "uncertainty_default.yaml"
    with resources.as_file(ref) as p:
        return load_uncertainty(p)


def _number(where: str, key: str, value: Any, positive: bool = True) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise DataError(where, key, value, "a number")
    v = float(value)
    if not math.isfinite(v) or (positive and v <= 0):
        raise DataError(where, key, value, "a positive finite number" if positive
                        else "a finite number")
    return v


def _model(raw: Any, where: str) -> UncertaintyModel:
    if not isinstance(raw, dict):
        raise DataError(where, "", raw, f"a YAML mapping with keys format ({FORMAT}), name, "
                        "parameters")
    allowed = {"format", "name", "source", "distribution", "truncate", "parameters", "groups",
               "corners"}
    for k in raw:
        if k not in allowed:
            raise DataError(where, str(k), k, f"one of {sorted(allowed)}")
    if raw.get("format") != FORMAT:
        raise DataError(where, "format", raw.get("format"), FORMAT)
    dist0 = raw.get("distribution", "normal")
    if dist0 not in _DISTRIBUTIONS:
        raise DataError(where, "distribution", dist0, f"one of {list(_DISTRIBUTIONS)}")
    trunc0 = raw.get("truncate")
    trunc0 = None if trunc0 is None else _number(where, "truncate", trunc0)
    params = raw.get("parameters")
    if not isinstance(params, dict) or not params:
        raise DataError(where, "parameters", params, "a mapping of parameter: {relative: x} "
                        "or {absolute: x}")
    spreads = []
    for key, spec in params.items():
        k = f"parameters.{key}"
        if not isinstance(spec, dict):
            raise DataError(where, k, spec, "{relative: fraction} or {absolute: amount}")
        extra = set(spec) - {"relative", "absolute", "distribution", "truncate", "source"}
        if extra:
            raise DataError(where, f"{k}.{sorted(extra)[0]}", sorted(extra)[0],
                            "relative, absolute, distribution, truncate or source")
        kinds = [x for x in ("relative", "absolute") if x in spec]
        if len(kinds) != 1:
            raise DataError(where, k, spec, "exactly one of relative or absolute")
        dist = spec.get("distribution", dist0)
        if dist not in _DISTRIBUTIONS:
            raise DataError(where, f"{k}.distribution", dist, f"one of {list(_DISTRIBUTIONS)}")
        trunc = spec.get("truncate", trunc0)
        trunc = None if trunc is None else _number(where, f"{k}.truncate", trunc)
        spreads.append(Spread(str(key), kinds[0], _number(where, f"{k}.{kinds[0]}",
                                                            spec[kinds[0]]),
                              dist, trunc if dist == "normal" else None,
                              str(spec.get("source", ""))))
    groups = []
    for i, g in enumerate(raw.get("groups") or []):
        k = f"groups[{i}]"
        if not isinstance(g, dict) or not isinstance(g.get("parameters"), list):
            raise DataError(where, k, g, "{name, parameters: [...], shared: true | "
                            "correlation: c}")
        extra = set(g) - {"name", "parameters", "shared", "correlation"}
        if extra:
            raise DataError(where, f"{k}.{sorted(extra)[0]}", sorted(extra)[0],
                            "name, parameters, shared or correlation")
        if ("shared" in g) == ("correlation" in g):
            raise DataError(where, k, g, "exactly one of shared: true or correlation: c")
        if "shared" in g:
            if g["shared"] is not True:
                raise DataError(where, f"{k}.shared", g["shared"], "true")
            rho = 1.0
        else:
            rho = _number(where, f"{k}.correlation", g["correlation"], positive=False)
            if not -1.0 < rho <= 1.0:
                raise DataError(where, f"{k}.correlation", rho, "a coefficient in (-1, 1]")
        if len(g["parameters"]) < 2:
            raise DataError(where, f"{k}.parameters", g["parameters"], "two or more parameters")
        groups.append(Group(str(g.get("name", f"group{i}")), tuple(map(str, g["parameters"])),
                            rho))
    corners = raw.get("corners") or []
    if not isinstance(corners, list):
        raise DataError(where, "corners", corners, "a list of parameter names")
    model = UncertaintyModel(str(raw.get("name", "")), tuple(spreads), tuple(groups),
                             tuple(map(str, corners)), str(raw.get("source", "")), where)
    for g in groups:
        _correlation_factor(g, where)
    return model


# ------------------------------------------------------------------------------ application
def _nondim_targets() -> dict[str, str]:
    """Nondimensional key -> the dimensional derivative it maps to (Tables 4.4/4.5)."""
    out = {}
    for key, axis in _NONDIM.items():
        if axis == "longitudinal":
            base = longitudinal_from_nondim({}, 1.0, 1.0, 1.0, 1.0, 1.0, 0.3)
            hit = longitudinal_from_nondim({key: 1.0}, 1.0, 1.0, 1.0, 1.0, 1.0, 0.3)
        else:
            base = lateral_from_nondim({}, 1.0, 1.0, 1.0, 1.0)
            hit = lateral_from_nondim({key: 1.0}, 1.0, 1.0, 1.0, 1.0)
        changed = [k for k in hit if hit[k] != base[k]]
        out[key] = changed[0]
    return out


_NONDIM_TARGET = _nondim_targets()


def nondim_map(cond: Condition, key: str) -> tuple[str, float, float]:
    """``(dimensional key, a, b)`` with ``D = a C + b`` for nondimensional ``key`` at
    ``cond`` (Etkin & Reid 1996, Tables 4.4 and 4.5; ``b`` only for X_u and Z_u)."""
    g = cond.geometry
    if _NONDIM[key] == "longitudinal":
        def f(c):
            return longitudinal_from_nondim(c, cond.rho, cond.V, g.S, g.cbar, cond.CW0,
                                            cond.theta0)
    else:
        def f(c):
            return lateral_from_nondim(c, cond.rho, cond.V, g.S, g.b)
    target = _NONDIM_TARGET[key]
    b = f({})[target]
    a = f({key: 1.0})[target] - b
    return target, a, (b if cond.axes == "stability" else 0.0)


@dataclass(frozen=True, eq=False)
class PerturbedData:
    """A condition's data under N samples (vectorised): unnormalised dimensional
    ``derivatives`` (N,) each, ``mass`` and ``inertia`` (N, 4: Ix, Iy, Iz, Ixz), the
    perturbed published plants ``published[axis] = (A (N, n, n), B (N, n, m))``, and
    ``reason[i]`` non-empty for a non-physical sample."""

    condition: Condition
    derivatives: Mapping[str, np.ndarray]
    mass: np.ndarray
    inertia: np.ndarray
    published: Mapping[str, tuple[np.ndarray, np.ndarray]]
    reason: tuple[str, ...]
    not_applied: tuple[str, ...] = field(default=())

    def __len__(self) -> int:
        return int(self.mass.size)


def _apply(nominal: float | np.ndarray, kind: str, delta: np.ndarray) -> np.ndarray:
    return nominal * (1.0 + delta) if kind == "relative" else nominal + delta


_ROW = {"X": "u", "Z": "w", "M": "q", "Y": "v", "L": "p", "N": "r"}
_COL = {"u": "u", "w": "w", "q": "q", "v": "v", "p": "p", "r": "r", "de": "delta_e",
        "dt": "delta_t", "da": "delta_a", "dr": "delta_r"}


def perturbed_data(cond: Condition, samples: Samples) -> PerturbedData:
    """The data of ``cond`` under every sample (see the module docstring for the mapping)."""
    N = len(samples)
    d = samples.deltas
    spreads = {s.key: (s, d[:, i]) for i, s in enumerate(samples.model.spreads)}
    I0 = cond.inertia
    mp = {"mass": cond.mass, "Ix": I0.Ix, "Iy": I0.Iy, "Iz": I0.Iz, "Ixz": I0.Ixz}
    for key in MASS_KEYS:
        if key in spreads:
            s, dk = spreads[key]
            mp[key] = _apply(mp[key], s.kind, dk)
        else:
            mp[key] = np.full(N, float(mp[key]))
    mass = mp["mass"]
    inertia = np.stack([mp["Ix"], mp["Iy"], mp["Iz"], mp["Ixz"]], axis=1)
    reason = [""] * N
    bad = ~((mass > 0) & (inertia[:, 0] > 0) & (inertia[:, 1] > 0) & (inertia[:, 2] > 0)
            & (inertia[:, 0] * inertia[:, 2] > inertia[:, 3] ** 2))
    for i in np.flatnonzero(bad):
        reason[i] = (f"uncertainty sample {i}: non-physical mass properties (m = {mass[i]:.6g}"
                     f" kg, Ix, Iy, Iz, Ixz = {', '.join(f'{x:.6g}' for x in inertia[i])} "
                     "kg m^2); expected m, Ix, Iy, Iz > 0 and Ix Iz > Ixz^2")
    # dimensional deltas per derivative: ("relative", d, b) or ("absolute", a * d)
    der_delta: dict[str, tuple[str, np.ndarray, float]] = {}
    for key, (s, dk) in spreads.items():
        if key in _DIM:
            der_delta[key] = (s.kind, dk, 0.0)
        elif key in _NONDIM:
            target, a, b = nondim_map(cond, key)
            if s.kind == "absolute":
                if cond.axes != "stability" and cond.has(_NONDIM[key]):
                    raise DesignError(f"condition {cond.name!r}: absolute spread of "
                                      f"nondimensional {key} on {cond.axes}-axis data; "
                                      f"expected stability axes (Etkin Table 4.4) or a "
                                      f"spread of the dimensional {target}")
                der_delta[target] = ("absolute", a * dk, 0.0)
            else:
                der_delta[target] = ("relative", dk, b)
    derivatives = {}
    for key, value in cond.derivatives.items():
        if key in der_delta:
            kind, dk, b = der_delta[key]
            derivatives[key] = (b + (value - b) * (1.0 + dk) if kind == "relative"
                                else value + dk)
        else:
            derivatives[key] = np.full(N, float(value))
    published = {}
    not_applied = []
    for axis in ("longitudinal", "lateral"):
        p = cond.longitudinal_plant if axis == "longitudinal" else cond.lateral_plant
        if p is None:
            continue
        A, B, skipped = _perturb_published(cond, axis, p, der_delta, mass, inertia)
        published[axis] = (A, B)
        not_applied += skipped
    return PerturbedData(cond, derivatives, mass, inertia, published, tuple(reason),
                         tuple(not_applied))


def _kinematic(cond: Condition, axis: str, states: tuple[str, ...]) -> np.ndarray:
    """The kinematic and gravity entries of a published A (Etkin & Reid 1996 eq. 4.9,18-19)."""
    n = len(states)
    K = np.zeros((n, n))
    ix = {s: i for i, s in enumerate(states)}
    U0, W0, g, th = cond.U0, cond.W0, cond.g, cond.theta0
    if axis == "longitudinal":
        K[ix["u"], ix["q"]], K[ix["u"], ix["theta"]] = -W0, -g * math.cos(th)
        K[ix["w"], ix["q"]], K[ix["w"], ix["theta"]] = U0, -g * math.sin(th)
    else:
        K[ix["v"], ix["p"]], K[ix["v"], ix["r"]] = W0, -U0
        K[ix["v"], ix["phi"]] = g * math.cos(th)
    return K


def _perturb_published(cond, axis, p, der_delta, mass, inertia):
    """Perturbed (A, B) of a published plant: equivalent derivatives of the aerodynamic
    part, perturbed, re-normalised with the sample's mass properties."""
    N = mass.size
    states, inputs = p.states, p.inputs
    ix = {s: i for i, s in enumerate(states)}
    K = _kinematic(cond, axis, states)
    I0 = cond.inertia
    mats = {"A": np.broadcast_to(p.A, (N,) + p.A.shape).copy(),
            "B": np.broadcast_to(p.B, (N,) + p.B.shape).copy()}
    longi = axis == "longitudinal"
    force = ["u", "w"] if longi else ["v"]
    cols = [s for s in (("u", "w", "q", "theta") if longi else ("v", "p", "r", "phi"))
            if s in ix]
    entries = [(c, "A", ix[c]) for c in cols] + [(u, "B", j) for j, u in enumerate(inputs)]

    def kin(row: str, which: str, j: int) -> float:
        return K[ix[row], j] if which == "A" else 0.0

    # equivalent unnormalised derivatives D[row][column] (N,), columns of A then of B
    D: dict[str, dict[str, np.ndarray]] = {r: {} for r in force + (["q"] if longi else
                                                                    ["p", "r"])}
    for c, which, j in entries:
        M = mats[which]
        for r in force:
            D[r][c] = (M[:, ix[r], j] - kin(r, which, j)) * cond.mass
        if longi:
            D["q"][c] = M[:, ix["q"], j] * I0.Iy
        else:  # [L; N] = E [a_p; a_r], E = [[Ix, -Ixz], [-Ixz, Iz]] (the file's inertias)
            ap, ar = M[:, ix["p"], j], M[:, ix["r"], j]
            D["p"][c] = I0.Ix * ap - I0.Ixz * ar
            D["r"][c] = -I0.Ixz * ap + I0.Iz * ar
    skipped = []
    for key, (kind, dk, b) in der_delta.items():
        if _DIM.get(key) != axis:
            continue
        row, col = _ROW[key[0]], _COL.get(key[2:])
        if col is None or col not in D[row]:
            skipped.append(f"{axis}: {key} (folded into the published rows)" if
                           key.endswith("dot") else f"{axis}: {key} (no {key[2:]} entry)")
            continue
        D[row][col] = (b + (D[row][col] - b) * (1.0 + dk) if kind == "relative"
                       else D[row][col] + dk)
    Ix, Iy, Iz, Ixz = (inertia[:, k] for k in range(4))
    det = Ix * Iz - Ixz ** 2
    for c, which, j in entries:
        M = mats[which]
        for r in force:
            M[:, ix[r], j] = kin(r, which, j) + D[r][c] / mass
        if longi:
            M[:, ix["q"], j] = D["q"][c] / Iy
        else:  # primed rows: [a_p; a_r] = E'^-1 [L; N]
            with np.errstate(divide="ignore", invalid="ignore"):
                M[:, ix["p"], j] = (Iz * D["p"][c] + Ixz * D["r"][c]) / det
                M[:, ix["r"], j] = (Ixz * D["p"][c] + Ix * D["r"][c]) / det
    return mats["A"], mats["B"], skipped


def perturb(cond: Condition, samples: Samples, i: int) -> Condition:
    """The condition under sample ``i``, as a new frozen :class:`Condition`.

    Raises :class:`~fcsdesign.errors.DesignError` for a non-physical sample (negative mass,
    an inertia tensor with Ix Iz <= Ixz^2).
    """
    data = perturbed_data(cond, samples.take(slice(i, i + 1)))
    if data.reason[0]:
        raise DesignError(data.reason[0].replace("sample 0", f"sample {i}"))
    der = {k: float(v[0]) for k, v in data.derivatives.items()}
    Ix, Iy, Iz, Ixz = (float(x) for x in data.inertia[0])
    changes: dict[str, Any] = dict(derivatives=der, mass_given=float(data.mass[0]),
                                   inertia_given=Inertia(Ix, Iy, Iz, Ixz))
    for axis, (A, B) in data.published.items():
        attr = f"{axis}_plant"
        changes[attr] = replace(getattr(cond, attr), A=A[0], B=B[0])
    return replace(cond, **changes)
