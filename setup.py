"""setuptools hook: ship the top-level ``aircraft_data/*.yaml`` and ``controllers/*.py`` (with
their tuned gains, ``*.gains.yaml``) in the wheel, as package data under
``fcsdesign/examples/`` (read by :mod:`fcsdesign.bundled`).

The folders stay at the top of the repository (the user-facing layout); every other setting
is in ``pyproject.toml``. The sdist carries them too (``MANIFEST.in``), so a wheel built from
the sdist has them. An editable install copies nothing: it reads the clone's folders.
"""

from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = Path(__file__).resolve().parent
EXAMPLES = {"aircraft_data": ("*.yaml",), "controllers": ("*.py", "*.gains.yaml")}


class BuildPyWithExamples(build_py):
    """``build_py``, then the example folders copied into ``<build_lib>/fcsdesign/examples``."""

    def run(self):
        super().run()
        if getattr(self, "editable_mode", False):
            return
        for folder, patterns in EXAMPLES.items():
            files = sorted({f for p in patterns for f in (HERE / folder).glob(p)})
            if not files:
                raise SystemExit(f"setup.py: {HERE / folder}/{patterns} matched no file; "
                                 "expected the repository's example folder")
            target = Path(self.build_lib) / "fcsdesign" / "examples" / folder
            self.mkpath(str(target))
            for f in files:
                self.copy_file(str(f), str(target / f.name))


setup(cmdclass={"build_py": BuildPyWithExamples})
