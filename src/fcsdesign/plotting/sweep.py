"""Figures of a sweep (an :func:`fcsdesign.sweep.sweep` Dataset; computation in
:mod:`fcsdesign.sweep`, drawing here).

* :func:`plot_level_carpet` — the MIL-F-8785C Level at every condition over altitude x Mach
  (or dynamic pressure): worst over the samples (:func:`fcsdesign.sweep.level_map`);
* :func:`plot_margin_carpet` — a margin's worst value over the samples at every condition,
  against its requirement;
* :func:`plot_pole_cloud` — the closed-loop eigenvalues of every sample of one condition on
  the s-plane, over the MIL-F-8785C Level regions of the mode (Dutch roll, Table VI; short
  period, the damping of Table IV), drawn from the evaluator's own bounds as in
  :mod:`fcsdesign.plotting.hq`;
* :func:`plot_margin_histogram` — the distribution of one requirement row's value over the
  sweep, with its limit;
* :func:`sweep_figures` — the default set, with captions.
"""

from __future__ import annotations

import math

import numpy as np
import xarray as xr
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.ticker import MaxNLocator

from fcsdesign.plotting.hq import LEVEL_COLORS, LEVEL_EDGE, _legend_levels, _level_grid
from fcsdesign.plotting.style import COLORS, CRITICAL, new_figure
from fcsdesign.requirements.mil_f_8785c import (
    check_cap,
    check_short_period_damping,
    dutch_roll_bounds,
    normalize_category,
    normalize_class,
)
from fcsdesign.sweep.summary import level_map, rows_of

#: Marker colour of a point at Level 1, 2, 3, 4 (the HQ charts' edges; 4 = worse than 3).
POINT_COLORS = {1: LEVEL_EDGE[1], 2: LEVEL_EDGE[2], 3: LEVEL_EDGE[3], 4: "#7F0000"}
X_AXES = {"mach": "Mach number [-]", "dynamic_pressure": "dynamic pressure [Pa]",
          "speed_kt": "airspeed [kt]"}
#: Units of a requirement row's value, by requirement (a MIL-F-8785C row: its Level).
ROW_UNITS = {"gain margin": "dB", "phase margin": "deg", "delay margin": "s",
             "disk margin": "-", "steady-turn opposition": "-"}
#: Units of the per-loop margin fields (:data:`fcsdesign.sweep.tasks.MARGIN_FIELDS`).
MARGIN_UNITS = {"gm_db": "dB", "gm_low_db": "dB", "gm_min_db": "dB", "pm_deg": "deg",
                "pm_omega": "rad/s", "delay_margin": "s", "disk_alpha": "-",
                "disk_gm_db": "dB", "disk_pm_deg": "deg"}
MARGIN_NAMES = {"gm_db": "upward gain margin", "gm_low_db": "downward gain margin",
                "gm_min_db": "gain margin (smaller of up and down)", "pm_deg": "phase margin",
                "pm_omega": "phase crossover frequency", "delay_margin": "delay margin",
                "disk_alpha": "disk margin alpha", "disk_gm_db": "disk gain margin",
                "disk_pm_deg": "disk phase margin"}


def row_units(requirement: str) -> str:
    """The units of a requirement row's value (``"Level"`` for a MIL-F-8785C row)."""
    if requirement.startswith("MIL-F-8785C"):
        return "Level"
    return ROW_UNITS.get(requirement, "-")


def variable_label(variable: str) -> str:
    """An axis label with units for a sweep variable (``margins.<loop>.<field>`` or a
    row's ``<row>.value``)."""
    parts = variable.split(".")
    if parts[0] == "margins" and len(parts) == 3 and parts[2] in MARGIN_UNITS:
        return f"{MARGIN_NAMES[parts[2]]} at {parts[1]} [{MARGIN_UNITS[parts[2]]}]"
    if len(parts) == 2 and "@" in parts[0]:
        req, loop = parts[0].split("@", 1)
        req = req.replace("_", " ")
        return f"{req} at {loop} [{row_units(req)}]"
    return variable


def _mode_name(mode: str) -> str:
    return {"dutch_roll": "Dutch roll", "short_period": "short period"}.get(
        mode, mode.replace("_", " "))


def _flat(da: xr.DataArray) -> np.ndarray:
    return np.asarray(da.values, float).ravel()


def _conditions(ds: xr.Dataset, x: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(x, altitude_ft, condition name) of every condition, flat."""
    if x not in ds.coords:
        raise ValueError(f"sweep carpet: x = {x!r}; expected one of {sorted(X_AXES)}")
    xs = ds[x].broadcast_like(ds["airframe_level"])
    alt = ds["altitude_ft"].broadcast_like(ds["airframe_level"])
    names = ds["condition"].broadcast_like(ds["airframe_level"])
    return _flat(xs), _flat(alt), np.asarray(names.values).ravel()


def _carpet_axes(ax, ds: xr.Dataset, xv, alt, x: str) -> None:
    """Lines of constant altitude through the conditions (a carpet), axis labels."""
    if "altitude_ft" in ds.dims:  # a grid: lines of constant altitude and of constant speed
        spd = _flat(ds["speed_kt"].broadcast_like(ds["airframe_level"]))
        for h in np.unique(alt[np.isfinite(alt)]):
            k = (alt == h) & np.isfinite(xv)
            o = np.argsort(xv[k])
            ax.plot(xv[k][o], alt[k][o], "-", color="#888888", lw=1.0, zorder=1)
        for v in np.unique(spd[np.isfinite(spd)]):
            k = (spd == v) & np.isfinite(xv)
            o = np.argsort(alt[k])
            ax.plot(xv[k][o], alt[k][o], "--", color="#888888", lw=0.8, zorder=1)
            if k.any():
                ax.annotate(f"{v:g} kt", (xv[k][o][0], alt[k][o][0]), xytext=(0, -17),
                            textcoords="offset points", ha="center", fontsize=7,
                            color="#555555")
    ax.margins(x=0.06, y=0.14)
    ax.set_xlabel(X_AXES.get(x, x))
    ax.set_ylabel("altitude [ft]")


def plot_level_carpet(ds: xr.Dataset, x: str = "mach", title: str | None = None) -> Figure:
    """The Level map over altitude x ``x`` (``mach`` or ``dynamic_pressure``): one marker per
    condition coloured by the worst Level over its samples, a cross where it was not
    evaluated (the reason is in the Dataset)."""
    lm = level_map(ds)
    lv = _flat(lm)
    xv, alt, names = _conditions(ds, x)
    ok = np.asarray(ds["evaluated"].any("sample") if "sample" in ds["evaluated"].dims
                    else ds["evaluated"]).ravel()
    fig, ax = new_figure(1, 1, figsize=(8.2, 4.8))
    _carpet_axes(ax, ds, xv, alt, x)
    for level in (1, 2, 3, 4):
        k = ok & (lv == level)
        ax.scatter(xv[k], alt[k], s=140, c=POINT_COLORS[level], edgecolors="k",
                   linewidths=0.6, zorder=3)
        for xi, ai in zip(xv[k], alt[k], strict=True):
            ax.annotate(str(level), (xi, ai), ha="center", va="center", fontsize=7,
                        color="white", zorder=4)
    bad = ~ok | ~np.isfinite(lv)
    if bad.any():
        ax.scatter(xv[bad & np.isfinite(xv)], alt[bad & np.isfinite(xv)], marker="x", s=60,
                   c="#555555", zorder=3)
    kind = lm.attrs.get("kind", "design")
    what = ("worst Level of the design's MIL-F-8785C rows over the samples" if kind == "design"
            else "bare-airframe Level (the design has no flying-qualities rows)")
    ax.set_title(title or f"{ds.attrs.get('title', ds.attrs.get('design', ''))}: Level map\n"
                 f"({what})")
    handles = [Line2D([], [], marker="o", ls="none", mfc=POINT_COLORS[lv_], mec="k", ms=9,
                      label=f"Level {lv_}" if lv_ < 4 else "worse than Level 3")
               for lv_ in (1, 2, 3, 4)]
    if bad.any():
        handles.append(Line2D([], [], marker="x", ls="none", color="#555555",
                              label="not evaluated (see reason)"))
    ax.legend(handles=handles, fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0),
              framealpha=0.9)
    return fig


def plot_margin_carpet(ds: xr.Dataset, variable: str, limit: float | None = None,
                       x: str = "mach", title: str | None = None, larger_is_better: bool = True
                       ) -> Figure:
    """The worst value of ``variable`` (e.g. ``margins.delta_e_cmd.gm_min_db`` or a row's
    ``.value``) over the samples at every condition, over altitude x ``x``; conditions below
    ``limit`` in red."""
    v = ds[variable]
    if "sample" in v.dims:
        v = v.min("sample", skipna=True) if larger_is_better else v.max("sample", skipna=True)
    vals = _flat(v)
    xv, alt, _ = _conditions(ds, x)
    fig, ax = new_figure(1, 1, figsize=(7.0, 4.8))
    _carpet_axes(ax, ds, xv, alt, x)
    fin = np.isfinite(vals) & np.isfinite(xv)
    if fin.any():
        sc = ax.scatter(xv[fin], alt[fin], c=vals[fin], s=150, cmap="viridis",
                        edgecolors="k", linewidths=0.6, zorder=3)
        fig.colorbar(sc, ax=ax, label=variable_label(variable))
    other = ~np.isfinite(vals) & np.isfinite(xv)
    if other.any():  # infinite (no crossing) or not evaluated: open markers, labelled
        ax.scatter(xv[other], alt[other], s=150, facecolors="white", edgecolors="k",
                   linewidths=0.6, zorder=3)
        ax.legend(handles=[Line2D([], [], marker="o", ls="none", mfc="white", mec="k", ms=9,
                                  label="inf: no crossing; —: not evaluated")],
                  fontsize=7, loc="lower right", framealpha=0.9)
    for xi, ai, val in zip(xv, alt, vals, strict=True):
        if not np.isfinite(xi):
            continue
        txt = "inf" if np.isinf(val) else ("—" if np.isnan(val) else f"{val:.3g}")
        bad = limit is not None and np.isfinite(val) and (
            val < limit if larger_is_better else val > limit)
        ax.annotate(txt, (xi, ai), xytext=(0, 11), textcoords="offset points", ha="center",
                    fontsize=7, color=CRITICAL if bad else "#222222",
                    fontweight="bold" if bad else "normal")
    lim = "" if limit is None else f", required {'≥' if larger_is_better else '≤'} {limit:g}"
    ax.set_title(title or f"{ds.attrs.get('title', ds.attrs.get('design', ''))}: worst over "
                 f"the samples\n{variable_label(variable)}{lim}\n(red: below the limit)"
                 if limit is not None else f"{ds.attrs.get('title', '')}: worst over the "
                 f"samples\n{variable_label(variable)}")
    return fig


def _mode_regions(ax, mode: str, mil_class: str, category: str, xlim, ylim,
                  phi_beta: float | None = None, n_alpha: float | None = None) -> bool:
    """The Level regions of ``mode`` on the s-plane (upper half): each point s = -zeta w_n +
    j w_n sqrt(1 - zeta^2) judged as the evaluator judges (zeta, w_n). False when the mode
    has no s-plane chart here."""
    cls, cat = normalize_class(mil_class), normalize_category(category)
    re = np.linspace(xlim[0], min(xlim[1], -1e-6), 260)
    im = np.linspace(max(ylim[0], 1e-6), ylim[1], 220)
    R, I = np.meshgrid(re, im)
    W = np.hypot(R, I)
    Z = -R / W
    L = np.full(W.shape, 4.0)
    if mode == "dutch_roll":  # the damping bound depends on w_n: on a w_n grid, interpolated
        wgrid = np.linspace(max(W.min(), 1e-3), W.max(), 200)
        zreq = {lv: np.empty(wgrid.size) for lv in (1, 2, 3)}
        wmin = {}
        for k, w in enumerate(wgrid):
            damp, freq = dutch_roll_bounds(float(w), phi_beta, cat, cls)
            for lv in (1, 2, 3):
                zreq[lv][k] = damp[lv].lo
                wmin[lv] = freq[lv].lo or 0.0
        for lv in (3, 2, 1):
            ok = (Z >= np.interp(W, wgrid, zreq[lv]) - 1e-9) & (W >= wmin[lv])
            L[ok] = lv
    elif mode == "short_period":
        damp = check_short_period_damping(0.5, cat).bounds
        L = _level_grid(Z, damp)
        if n_alpha:
            L = np.maximum(L, _level_grid(W ** 2 / n_alpha, check_cap(1.0, 1.0, cat).bounds))
    else:
        return False
    ax.contourf(R, I, L, levels=[0.5, 1.5, 2.5, 3.5, 4.5],
                colors=[LEVEL_COLORS[k] for k in (1, 2, 3, 4)], antialiased=False, zorder=0)
    ax.contour(R, I, L, levels=[1.5, 2.5, 3.5], colors=[LEVEL_EDGE[1], LEVEL_EDGE[2],
                                                         LEVEL_EDGE[3]], linewidths=1.0,
               zorder=1)
    return True


def plot_pole_cloud(ds: xr.Dataset, point: int | dict | None = None, mode: str | None = None,
                    mil_class: str | None = None, category: str | None = None,
                    title: str | None = None) -> Figure:
    """The closed-loop eigenvalues of every sample at one condition (``point``: its index
    along ``point``, or ``{"altitude_ft": i, "speed_kt": j}``; default the first) on the
    s-plane, zoomed on ``mode`` (default: the Dutch roll if found, else the short period) over
    its MIL-F-8785C Level regions; the mode's roots coloured by the Level they attain."""
    sel = _point_selection(ds, point)
    sub = ds.isel(sel)
    if mode is None:
        mode = next((m for m in ("dutch_roll", "short_period")
                     if f"modes.{m}.found" in sub and bool(sub[f"modes.{m}.found"].any())),
                    "dutch_roll")
    pr, pi = _flat(sub["pole_real"]), _flat(sub["pole_imag"])
    fin = np.isfinite(pr) & np.isfinite(pi)
    er = _flat(sub[f"modes.{mode}.eigenvalue_real"]) if f"modes.{mode}.found" in sub else \
        np.zeros(0)
    ei = _flat(sub[f"modes.{mode}.eigenvalue_imag"]) if er.size else np.zeros(0)
    fig, ax = new_figure(1, 1, figsize=(7.0, 5.2))
    focus = np.isfinite(er) & np.isfinite(ei)
    if focus.any():
        cx, cy = er[focus], np.abs(ei[focus])
        span = max(np.ptp(cx), np.ptp(cy), 0.3 * max(np.abs(cx).max(), cy.max()), 1e-3)
        xlim = (min(cx.min() - 1.5 * span, -0.05 * span), max(cx.max() + 0.8 * span,
                                                              0.2 * span))
        ylim = (-0.1 * cy.max(), cy.max() + 1.2 * span)
    else:
        xlim = (pr[fin].min() * 1.1 if fin.any() else -1.0, 0.5)
        ylim = (-1.0, max(1.0, np.abs(pi[fin]).max() * 1.1 if fin.any() else 1.0))
    cls = mil_class or str(ds.attrs.get("mil_class") or "III")
    cat = category or str(ds.attrs.get("category") or "B")
    drawn = _mode_regions(ax, mode, cls, cat, xlim, ylim)
    ax.scatter(pr[fin], pi[fin], s=3, c="#444444", alpha=0.35, lw=0, zorder=2,
               label=f"closed-loop poles ({int(fin.sum())})")
    prefix = f"MIL-F-8785C_{mode}_damping"
    lvl = _flat(sub[f"{prefix}.level"]) if f"{prefix}.level" in sub else np.full(er.size, np.nan)
    for level in (1, 2, 3, 4):
        k = focus & (lvl == level)
        if k.any():
            ax.scatter(er[k], np.abs(ei[k]), s=9, c=POINT_COLORS[level], lw=0, zorder=3,
                       label=f"{_mode_name(mode)}, Level {level}")
    k = focus & ~np.isin(lvl, (1, 2, 3, 4))
    if k.any():
        ax.scatter(er[k], np.abs(ei[k]), s=9, c=COLORS[0], lw=0, zorder=3,
                   label=_mode_name(mode))
    ax.axvline(0.0, color="#444444", lw=0.7)
    ax.axhline(0.0, color="#444444", lw=0.7)
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_xlabel("Re s [1/s]")
    ax.set_ylabel("Im s [rad/s]")
    where = str(sub["condition"].values)
    ax.set_title(title or f"{ds.attrs.get('title', '')}: pole cloud at {where}, "
                 f"{_flat(sub['pole_real']).size // max(1, sub.sizes.get('pole', 1))} "
                 f"samples\n(MIL-F-8785C {_mode_name(mode)} regions, Class {cls}, "
                 f"Category {cat})" if drawn else f"{ds.attrs.get('title', '')}: pole "
                 f"cloud at {where}")
    if drawn:
        _legend_levels(ax, list(ax.get_legend_handles_labels()[0]), loc="upper left")
    else:
        ax.legend(fontsize=7)
    return fig


def _point_selection(ds: xr.Dataset, point: int | dict | None) -> dict:
    if isinstance(point, dict):
        return point
    if "point" in ds.dims:
        return {"point": int(point or 0)}
    ok = np.asarray(ds["evaluated"].any("sample") if "sample" in ds.dims
                    else ds["evaluated"])
    if point is None and ok.any():
        i, j = np.unravel_index(int(np.argmax(ok)), ok.shape)
        return {"altitude_ft": int(i), "speed_kt": int(j)}
    return {"altitude_ft": int(point or 0), "speed_kt": 0}


def plot_margin_histogram(ds: xr.Dataset, row: str, bins: int = 40,
                          title: str | None = None) -> Figure:
    """The distribution of requirement row ``row``'s value (``gain_margin@delta_r_cmd`` ...)
    over every point and sample, with the limit line and the fraction that fails."""
    v = _flat(ds[f"{row}.value"])
    pres = np.asarray(ds[f"{row}.present"].values).ravel()
    lim = _flat(ds[f"{row}.limit"])
    v = v[pres & np.isfinite(v)]
    fig, ax = new_figure(1, 1, figsize=(7.0, 4.2))
    if v.size:
        ax.hist(v, bins=bins, color=COLORS[0], alpha=0.8, edgecolor="white")
    else:
        ax.text(0.5, 0.5, "no finite value to draw\n(infinite: the loop never crosses over, "
                "or not evaluated)", transform=ax.transAxes, ha="center", va="center",
                fontsize=9, color="#555555")
    limit = float(np.nanmedian(lim[pres])) if np.isfinite(lim[pres]).any() else None
    passed = np.asarray(ds[f"{row}.passed"].values).ravel()[pres]
    n_inf = int(np.isinf(_flat(ds[f"{row}.value"])[pres]).sum())
    fail = 1.0 - float(passed.mean()) if passed.size else math.nan
    attrs = ds[f"{row}.value"].attrs
    req = attrs.get("requirement", row)
    what = req + (f" at {attrs['loop']}" if attrs.get("loop") else "")
    unit = row_units(req)
    if limit is not None:
        ax.axvline(limit, color=CRITICAL, lw=1.6, label=f"required {limit:g} {unit}")
    ax.set_xlabel(f"{what} [{unit}]")
    ax.set_ylabel("points [count]")
    ax.yaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_title(title or f"{ds.attrs.get('title', '')}: {what}\nover {passed.size} points "
                 f"({100 * fail:.1f} % fail" + (f", {n_inf} infinite, not drawn" if n_inf
                                                 else "") + ")")
    if limit is not None:
        ax.legend(fontsize=7)
    return fig


def sweep_figures(ds: xr.Dataset, x: str = "mach") -> list[tuple[str, Figure, str]]:
    """The default figures of a sweep: ``(name, figure, caption)``."""
    out: list[tuple[str, Figure, str]] = []
    n_cond = int(ds["airframe_level"].size)
    loops = sorted({v.split(".")[1] for v in ds.data_vars if v.startswith("margins.")})
    if n_cond > 1:
        out.append(("level_carpet", plot_level_carpet(ds, x), "MIL-F-8785C Level at every "
                    "condition (worst over the samples), over altitude and Mach number"))
        for loop in loops:
            for m, lim, what in (("gm_min_db", _limit(ds, "gain_margin", loop), "gain margin "
                                  "(both ways) [dB]"),
                                 ("pm_deg", _limit(ds, "phase_margin", loop), "phase margin")):
                var = f"margins.{loop}.{m}"
                fig = plot_margin_carpet(ds, var, lim, x)
                out.append((f"margin_carpet_{loop}_{m}", fig, f"Worst {what} at loop break "
                            f"{loop} over the samples, at every condition"))
    if "sample" in ds.dims:
        out.append(("pole_cloud", plot_pole_cloud(ds), "Closed-loop eigenvalues of every "
                    "sample at the first condition, over the MIL-F-8785C Level regions"))
    for prefix, req, loop in rows_of(ds):
        if req in ("gain margin", "phase margin") and f"{prefix}.value" in ds:
            out.append((f"histogram_{prefix}", plot_margin_histogram(ds, prefix),
                        f"Distribution of the {req} at {loop} over the sweep, with the "
                        "required value"))
    return out


def _limit(ds: xr.Dataset, req: str, loop: str) -> float | None:
    name = f"{req.replace(' ', '_')}@{loop}.limit"
    if name not in ds:
        return None
    v = _flat(ds[name])
    v = v[np.isfinite(v)]
    return float(v[0]) if v.size else None


__all__ = ["plot_level_carpet", "plot_margin_carpet", "plot_margin_histogram",
           "plot_pole_cloud", "sweep_figures"]

