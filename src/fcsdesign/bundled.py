"""Where the built-in examples live: the aircraft files and the design scripts.

In a clone of the repository they are its top-level ``aircraft_data/`` and ``controllers/``
folders (the user-facing layout, edited in place). An installed wheel carries copies of both
as package data under ``fcsdesign/examples/`` (copied there at build time by the ``build_py``
hook in ``setup.py``). The clone's folders win when both exist, so an editable install reads
the files being edited; the packaged copies serve an installation without a clone
(``pip install fcsdesign``), where ``fcsdesign examples DIR`` copies them out for editing.
"""

from __future__ import annotations

from pathlib import Path

#: The example folders and the files of each that are shipped (a design script's tuned gains
#: are kept beside it, ``<script>.gains.yaml``: :mod:`fcsdesign.tuning.stored`).
FOLDERS = {"aircraft_data": ("*.yaml",), "controllers": ("*.py", "*.gains.yaml")}
PACKAGE_DIR = Path(__file__).resolve().parent
PACKAGED = PACKAGE_DIR / "examples"


def clone_root() -> Path | None:
    """The repository root when fcsdesign is imported from a clone, else None.

    Returns
    -------
    pathlib.Path or None
        The folder holding ``pyproject.toml`` and ``src/fcsdesign`` (the src layout), or None
        for an installed wheel.
    """
    src = PACKAGE_DIR.parent
    if src.name == "src" and (src.parent / "pyproject.toml").is_file():
        return src.parent
    return None


def examples_dir(folder: str) -> Path | None:
    """The folder of built-in examples named ``folder``: the clone's, else the packaged one.

    Parameters
    ----------
    folder : {"aircraft_data", "controllers"}
        Which examples.

    Returns
    -------
    pathlib.Path or None
        The clone's ``<root>/<folder>`` when it exists, else ``fcsdesign/examples/<folder>`` of
        the installed package when it exists, else None.
    """
    if folder not in FOLDERS:
        raise ValueError(f"example folder {folder!r}; expected one of {sorted(FOLDERS)}")
    root = clone_root()
    for candidate in ((root / folder) if root is not None else None, PACKAGED / folder):
        if candidate is not None and candidate.is_dir():
            return candidate
    return None


def example_files(folder: str) -> list[Path]:
    """The shipped files of ``folder`` (``*.yaml`` aircraft files, ``*.py`` design scripts).

    Parameters
    ----------
    folder : {"aircraft_data", "controllers"}
        Which examples.

    Returns
    -------
    list of pathlib.Path
        Sorted by name; empty when neither the clone's nor the packaged folder exists.
    """
    d = examples_dir(folder)
    if d is None:
        return []
    return sorted({p for pattern in FOLDERS[folder] for p in d.glob(pattern)})


def aircraft_file(name: str = "b747_cruise.yaml") -> Path:
    """Path of a built-in aircraft data file, e.g. ``aircraft_file("navion.yaml")``.

    Parameters
    ----------
    name : str
        File name in ``aircraft_data/`` (default: the B-747 cruise file).

    Returns
    -------
    pathlib.Path
        The clone's file when it exists, else the packaged copy (the path is returned even when
        neither exists, so that :func:`fcsdesign.load_aircraft` names it in its error).
    """
    root = clone_root()
    if root is not None and (root / "aircraft_data" / name).is_file():
        return root / "aircraft_data" / name
    packaged = PACKAGED / "aircraft_data" / name
    if packaged.is_file() or root is None:
        return packaged
    return root / "aircraft_data" / name


def reports_dir() -> Path:
    """Default output folder of a design script run: the clone's ``reports/``, else
    ``./reports`` (an installed package never writes into its own folder).

    Returns
    -------
    pathlib.Path
        ``<root>/reports`` in a clone, else ``reports`` relative to the working directory.
    """
    root = clone_root()
    return root / "reports" if root is not None else Path("reports")
