"""Figures of static stability and steady manoeuvres: trim curves, stick force, turn trim."""

from __future__ import annotations

import math

import numpy as np
from matplotlib.figure import Figure

from fcsdesign.plotting.style import COLORS, new_figure

_DEG = 180.0 / math.pi


def trim_curves_figure(table, title: str = "") -> Figure:
    """δe (and α) to trim against true airspeed, one line per CG position."""
    fig, (ax1, ax2) = new_figure(2, 1, figsize=(7.0, 6.0), sharex=True)
    inc = "" if table.absolute else "Δ"
    for i, h in enumerate(table.cgs):
        pts = table.at(h)
        V = [p.V for p in pts]
        lab = f"CG shift Δh = {h:+.3f} c̄" if table.h_is_shift else f"CG h = {h:.3f} c̄"
        col = COLORS[i % len(COLORS)]
        ax1.plot(V, [p.delta_e * _DEG for p in pts], color=col, label=lab)
        ax2.plot(V, [p.alpha * _DEG for p in pts], color=col, label=lab)
    ax1.set_ylabel(f"{inc}δe to trim [deg] (TE down +)")
    ax2.set_ylabel(f"{inc}α to trim [deg]")
    ax2.set_xlabel("true airspeed V [m/s]")
    ax1.axhline(0.0, color="#888888", linewidth=0.8)
    ax1.legend(loc="best")
    ax1.set_title(title or "Elevator angle to trim against speed and CG position")
    return fig


def stick_force_figure(speeds, forces: dict[str, np.ndarray], V_trim: float,
                       title: str = "") -> Figure:
    """Pull force against speed (tab trimmed to zero at V_trim), one line per CG."""
    fig, ax = new_figure()
    for i, (lab, F) in enumerate(forces.items()):
        ax.plot(speeds, F, color=COLORS[i % len(COLORS)], label=lab)
    ax.axvline(V_trim, color="#888888", linestyle="--", linewidth=0.8,
               label=f"trim speed {V_trim:.1f} m/s")
    ax.axhline(0.0, color="#888888", linewidth=0.8)
    ax.set_xlabel("true airspeed V [m/s]")
    ax.set_ylabel("stick force F [N] (pull +)")
    ax.set_title(title or "Stick force against speed (speed stability: dF/dV < 0)")
    ax.legend(loc="best")
    return fig


def turn_sweep_figure(sweep, title: str = "") -> Figure:
    """The five trim unknowns of a steady coordinated turn against bank angle."""
    fig, ax = new_figure()
    phi = [p.phi * _DEG for p in sweep.points]
    for i, (k, lab) in enumerate((("alpha", "Δα"), ("beta", "β"), ("delta_a", "δa"),
                                  ("delta_e", "Δδe"), ("delta_r", "δr"))):
        ax.plot(phi, [getattr(p, k) * _DEG for p in sweep.points], color=COLORS[i],
                marker="o", markersize=3, label=lab)
    ax.set_xlabel("bank angle φ [deg]")
    ax.set_ylabel("trim angle [deg]")
    ax.set_title(title or f"Steady coordinated turn trim at V = {sweep.V:.1f} m/s")
    ax.legend(loc="best")
    return fig
