"""Load a JSBSim aircraft model (a shipped one or a user's folder) and start its engines.

JSBSim is an optional dependency (``pip install fcsdesign[jsbsim]``); it is imported lazily
so the rest of the workbench never needs it.
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any

from fcsdesign.jsbsim.errors import JSBSimModelError, JSBSimUnavailableError

#: Default MIL-F-8785C class of the shipped models this package has been checked with.
KNOWN_CLASSES: dict[str, str] = {
    "737": "III",
    "787-8": "III",
    "A320": "III",
    "B747": "III",
    "MD11": "III",
    "global5000": "III",
    "c172p": "I",
    "c172r": "I",
    "c172x": "I",
    "c182": "I",
    "c310": "I",
    "pa28": "I",
    "J3Cub": "I",
    "f16": "IV",
    "f15": "IV",
    "f22": "IV",
    "T38": "IV",
}


def import_jsbsim() -> Any:
    """Import and return the ``jsbsim`` module, or raise a clear error when it is missing."""
    try:
        import jsbsim  # optional extra: the jsbsim package
    except ImportError as exc:  # pragma: no cover - exercised only without the extra
        raise JSBSimUnavailableError(
            "the JSBSim plant source needs the optional 'jsbsim' package; "
            "install it with: pip install 'fcsdesign[jsbsim]'"
        ) from exc
    return jsbsim


def jsbsim_version() -> str:
    """Version string of the installed ``jsbsim`` package."""
    return str(import_jsbsim().__version__)


def resolve_model(
    model: str, aircraft_dir: str | os.PathLike[str] | None = None
) -> tuple[str, Path, Path]:
    """Return (model name, JSBSim root dir, aircraft dir) for a model name or a folder/file."""
    jsbsim = import_jsbsim()
    default_root = Path(jsbsim.get_default_root_dir())
    candidate = Path(model)
    if aircraft_dir is None and (candidate.suffix == ".xml" or candidate.is_dir()):
        # a user's model given as .../<name>/<name>.xml or .../<name>/
        xml = candidate if candidate.suffix == ".xml" else candidate / f"{candidate.name}.xml"
        if not xml.is_file():
            raise JSBSimModelError(
                f"JSBSim model {model!r}: no file {xml}; expected <folder>/<name>/<name>.xml"
            )
        return xml.stem, default_root, xml.parent.parent
    if aircraft_dir is not None:
        adir = Path(aircraft_dir)
        if not (adir / model / f"{model}.xml").is_file():
            raise JSBSimModelError(
                f"JSBSim model {model!r}: no file {adir / model / (model + '.xml')}; "
                "expected an aircraft folder holding <model>/<model>.xml"
            )
        return model, default_root, adir
    adir = default_root / "aircraft"
    if not (adir / model / f"{model}.xml").is_file():
        shipped = sorted(p.name for p in adir.iterdir() if (p / f"{p.name}.xml").is_file())
        raise JSBSimModelError(
            f"JSBSim model {model!r} is not shipped with jsbsim {jsbsim.__version__}; "
            f"expected one of {', '.join(shipped)} or a path to <name>/<name>.xml"
        )
    return model, default_root, adir


def load_fdm(model: str, aircraft_dir: str | os.PathLike[str] | None = None) -> Any:
    """A fresh ``jsbsim.FGFDMExec`` with ``model`` loaded (console output silenced).

    ``model`` is a shipped model name (``"737"``, ``"c172p"``), or a path to a user's
    ``<name>/<name>.xml``; ``aircraft_dir`` is a folder holding ``<model>/<model>.xml``.
    Engines and systems are taken from the user's folder when it has ``engine/`` or
    ``systems/`` beside the aircraft folder, else from the jsbsim package.
    """
    jsbsim = import_jsbsim()
    name, root, adir = resolve_model(model, aircraft_dir)
    jsbsim.FGJSBBase().debug_lvl = 0  # no banner / console chatter
    fdm = jsbsim.FGFDMExec(str(root))
    fdm.set_debug_level(0)
    engine = adir.parent / "engine" if (adir.parent / "engine").is_dir() else root / "engine"
    systems = adir.parent / "systems" if (adir.parent / "systems").is_dir() else root / "systems"
    try:
        ok = fdm.load_model_with_paths(name, str(adir), str(engine), str(systems), True)
    except Exception as exc:  # JSBSim raises BaseError/RuntimeError subclasses
        raise JSBSimModelError(f"JSBSim model {model!r} failed to load: {exc}") from exc
    if not ok:
        raise JSBSimModelError(f"JSBSim model {model!r} failed to load from {adir}")
    fdm.disable_input()  # some models (737) declare socket inputs; never read them here
    fdm.disable_output()
    return fdm


def engine_count(fdm: Any) -> int:
    """Number of engines of the loaded model."""
    return int(fdm.get_propulsion().get_num_engines())


def _is_piston(fdm: Any, i: int) -> bool:
    return bool(fdm.get_property_manager().hasNode(f"propulsion/engine[{i}]/power-hp"))


#: Mixture settings tried, richest first, when a piston engine will not run at full rich
#: (the JSBSim piston model stops when the fuel-air ratio is far too rich, e.g. the c172p's
#: IO-320 at 10 000 ft with mixture 1): best-power leaning over this grid.
LEAN_STEPS = (1.0, 0.9, 0.8, 0.7, 0.6, 0.5)


def has_piston(fdm: Any) -> bool:
    """True when any engine of the loaded model is a piston engine (has a mixture)."""
    return any(_is_piston(fdm, i) for i in range(engine_count(fdm)))


def start_engines(fdm: Any, steps: int = 60, lean: bool = False) -> float:
    """Start every engine; return the mixture used for piston engines (1 for turbines).

    Piston engines need magnetos both, starter on, ``propulsion/set-running`` -1 (JSBSim
    ``FGPropulsion::InitRunning``), mixture 1 (written after set-running, which resets it)
    and ``steps`` steps.  When a piston engine does not
    keep running or gives no power at mixture 1 (too rich at altitude), the mixture is leaned
    over :data:`LEAN_STEPS` and the setting of the highest power kept (best-power mixture);
    ``lean=True`` always leans to best power.
    """
    n = engine_count(fdm)
    pistons = [i for i in range(n) if _is_piston(fdm, i)]

    def run_with(mixture: float) -> float:
        fdm["propulsion/magneto_cmd"] = 3
        fdm["propulsion/starter_cmd"] = 1
        fdm["propulsion/set-running"] = -1
        # after set-running: FGPiston::InitRunning resets the mixture command to 1
        for i in range(n):
            fdm[f"fcs/mixture-cmd-norm[{i}]"] = mixture
        for _ in range(steps):
            fdm.run()
        if not pistons:
            return 0.0
        running = all(float(fdm[f"propulsion/engine[{i}]/set-running"]) > 0 for i in pistons)
        power = min(float(fdm[f"propulsion/engine[{i}]/power-hp"]) for i in pistons)
        return power if running else -math.inf

    best_mix, best_power = 1.0, run_with(1.0)
    if pistons and (lean or not best_power > 0.0):
        for mix in LEAN_STEPS[1:]:
            power = run_with(mix)
            if power > best_power:
                best_mix, best_power = mix, power
        run_with(best_mix)
    return best_mix
