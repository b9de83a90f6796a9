"""``fcsdesign examples DIR``: copy the built-in aircraft files and design scripts into a folder
for editing (docs/cli.md). Nothing is overwritten without ``--force``; every file is written
atomically. Exit 0 copied, 2 an error (a file exists, the packaged examples are missing)."""

from __future__ import annotations

import argparse
from pathlib import Path

from fcsdesign.bundled import FOLDERS, example_files
from fcsdesign.errors import FcsError
from fcsdesign.files import atomic_write


def plan(dest: Path) -> list[tuple[Path, Path]]:
    """(source, target) of every file to copy: ``DIR/aircraft_data/*.yaml``,
    ``DIR/controllers/*.py`` with their ``*.gains.yaml``."""
    pairs = []
    for folder in FOLDERS:
        files = example_files(folder)
        if not files:
            raise FcsError(f"the built-in {folder}/ files are missing from this installation; "
                           "expected them in the clone or in the package (reinstall fcsdesign)")
        pairs += [(f, dest / folder / f.name) for f in files]
    return pairs


def run(args: argparse.Namespace) -> int:
    """``fcsdesign examples DIR [--force]``."""
    dest = Path(args.dir)
    if dest.exists() and not dest.is_dir():
        raise FcsError(f"{dest}: exists and is not a folder; expected a folder to copy into")
    pairs = plan(dest)
    existing = [t for _, t in pairs if t.exists()]
    if existing and not args.force:
        shown = ", ".join(str(t) for t in existing[:3]) + (" ..." if len(existing) > 3 else "")
        raise FcsError(f"{dest}: {len(existing)} of the files exist ({shown}); expected a folder "
                       "without them, or --force to overwrite them (nothing was copied)")
    for src, target in pairs:
        atomic_write(target, src.read_bytes())
    counts = {folder: sum(1 for _, t in pairs if t.parent.name == folder
                          and not t.name.endswith(".gains.yaml")) for folder in FOLDERS}
    print(f"copied {counts['aircraft_data']} aircraft files to {dest / 'aircraft_data'} and "
          f"{counts['controllers']} design scripts to {dest / 'controllers'}"
          + (f" ({len(existing)} overwritten)" if existing else ""))
    print(f"next: cd {dest} && fcsdesign report --all   (scripts use the built-in B-747; "
          "--aircraft aircraft_data/FILE.yaml picks an edited file)")
    return 0
