"""Check the built sdist and wheel (``python -m build -o DIST``) carry what an installation
without a clone needs: every ``aircraft_data/*.yaml`` and ``controllers/*.py`` of the
repository (the wheel under ``fcsdesign/examples/``), the requirement data, the report
templates and the license, with the SPDX license expression in the metadata.

    python .ci/check_dist.py DIST        # exit 0, or 1 naming what is missing
"""

from __future__ import annotations

import sys
import tarfile
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main(dist: Path) -> int:
    wheels, sdists = sorted(dist.glob("fcsdesign-*.whl")), sorted(dist.glob("fcsdesign-*.tar.gz"))
    if len(wheels) != 1 or len(sdists) != 1:
        print(f"{dist}: expected one wheel and one sdist, found {wheels + sdists}")
        return 1
    examples = [f"{d}/{p.name}" for d, pat in (("aircraft_data", "*.yaml"),
                                               ("controllers", "*.py"),
                                               ("controllers", "*.gains.yaml"))
                for p in sorted((ROOT / d).glob(pat))]
    data = ["requirements/data/mil_f_8785c.yaml", "report/templates/report.html.j2",
            "report/templates/index.html.j2", "report/templates/style.css"]
    with zipfile.ZipFile(wheels[0]) as z:
        wheel = set(z.namelist())
        meta = next(z.read(n).decode() for n in wheel if n.endswith(".dist-info/METADATA"))
    with tarfile.open(sdists[0]) as t:
        top = t.getnames()[0].split("/")[0]
        sdist = {n.split("/", 1)[1] for n in t.getnames() if "/" in n}
    missing = [f"wheel: fcsdesign/examples/{e}" for e in examples
               if f"fcsdesign/examples/{e}" not in wheel]
    missing += [f"wheel: fcsdesign/{d}" for d in data if f"fcsdesign/{d}" not in wheel]
    if not any(n.endswith(".dist-info/licenses/LICENSE") for n in wheel):
        missing.append("wheel: .dist-info/licenses/LICENSE")
    missing += [f"sdist {top}: {e}" for e in [*examples, "LICENSE", "setup.py", "MANIFEST.in",
                                              *(f"src/fcsdesign/{d}" for d in data)]
                if e not in sdist]
    if "License-Expression: MIT" not in meta:
        missing.append("wheel METADATA: License-Expression: MIT")
    if missing:
        print("missing from the distributions:\n  " + "\n  ".join(missing))
        return 1
    print(f"{wheels[0].name}: {len(examples)} example files, requirement data, templates, "
          f"LICENSE; {sdists[0].name}: the same sources; License-Expression: MIT")
    return 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1] if len(sys.argv) > 1 else "dist")))
