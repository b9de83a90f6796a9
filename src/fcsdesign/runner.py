"""The runner behind every ``controllers/*.py`` design script.

``python controllers/x.py [AIRCRAFT_FILE] [--condition NAME] [--out DIR] [--gain K=V ...]
[--no-figures] [--svg]`` builds the design, evaluates it, writes its figures (PNG; with
``--svg`` also SVG) under ``reports/<design>/``, prints a summary and exits 0 when every
requirement holds, 1 when one fails (naming it) and 2 on an error. The ``--gain`` overrides
reach the design's tuning call (:func:`fcsdesign.tuning.apply_overrides`), the one place that
checks and applies them.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

from fcsdesign.design.evaluate import evaluate
from fcsdesign.design.script import DEFAULT_REPORTS
from fcsdesign.errors import FcsError
from fcsdesign.tuning.template import tuning_options


def _gain(text: str) -> tuple[str, float]:
    name, sep, value = text.partition("=")
    try:
        if not sep:
            raise ValueError
        return name.strip(), float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--gain {text!r}; expected NAME=NUMBER") from None


def run(design_fn: Callable, argv: Sequence[str] | None = None, doc: str | None = None) -> int:
    """Run a design script: build, evaluate, write figures, print a summary, exit status."""
    os.environ.setdefault("MPLBACKEND", "Agg")
    p = argparse.ArgumentParser(description=(doc or "").strip().splitlines()[0] if doc else None)
    p.add_argument("aircraft", nargs="?", help="aircraft data file (default: B-747 cruise)")
    p.add_argument("--condition", help="condition name (default: the first in the file)")
    p.add_argument("--out", default=str(DEFAULT_REPORTS), help="output folder")
    p.add_argument("--gain", action="append", type=_gain, default=[],
                   help="override a gain, e.g. --gain k_theta=-1.2 (repeatable)")
    p.add_argument("--gains", metavar="FILE", help="take the gains from this gains file")
    p.add_argument("--retune", action="store_true",
                   help="tune again instead of using the stored gains")
    p.add_argument("--no-figures", action="store_true", help="skip the figures")
    p.add_argument("--svg", action="store_true", help="also write each figure as SVG (vector)")
    p.add_argument("--nonlinear", action="store_true",
                   help="also fly the demonstrations in JSBSim (aircraft files written by "
                        "`fcsdesign jsbsim-linearize`; needs the [jsbsim] extra)")
    args = p.parse_args(argv)
    try:
        with tuning_options(args.retune, args.gains):
            design = design_fn(aircraft=args.aircraft, condition=args.condition,
                               gains=dict(args.gain) or None)
        result = evaluate(design)
        if not args.no_figures:
            out = Path(args.out) / design.name
            # start-up time: a script imported by `fcsdesign check` draws nothing
            from fcsdesign.plotting.design import write_design_figures

            paths = write_design_figures(result, out, ("png", "svg") if args.svg else ("png",))
            print(f"figures: {len([x for x in paths if x.suffix == '.png'])} written to {out}")
        print(result.summary())
        if args.nonlinear:
            _nonlinear(design, None if args.no_figures else Path(args.out) / design.name)
    except FcsError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if not result.passed:
        for c in result.failures:
            print(f"FAILED: {design.name}: {c.message}", file=sys.stderr)
        return 1
    return 0


def _nonlinear(design, out: Path | None) -> None:
    """``--nonlinear``: the JSBSim comparison table, and its figure under ``out``."""
    # optional extra: the nonlinear validation flies JSBSim
    from fcsdesign.plotting.nonlinear import plot_nonlinear_comparison
    from fcsdesign.plotting.style import save_figure
    from fcsdesign.validation import nonlinear_validation

    comparison = nonlinear_validation(design)  # DesignError unless provenance.jsbsim_model
    print(comparison)
    if out is not None:
        paths = save_figure(plot_nonlinear_comparison(comparison), out / "nonlinear_validation")
        print(f"nonlinear validation figure: {paths[0]}")
