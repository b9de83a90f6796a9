"""Sphinx configuration of the fcsdesign documentation site.

Build: ``sphinx-build -W --keep-going -b html docs docs/_build/html`` (what ``.ci/run`` runs;
needs ``pip install -e ".[docs]"``). Why Sphinx + numpydoc rather than MkDocs + mkdocstrings:
the libraries fcsdesign stands on and its users already read (python-control, SciPy, NumPy)
document themselves with Sphinx and numpydoc, so the API reference reads the same way; numpydoc
parses the very sections the docstring test checks (tests/unit/test_docstrings.py), and
Sphinx's ``-W`` turns every broken reference or malformed docstring into a build error. MyST
keeps the existing markdown pages as they are; myst-nb executes the notebooks of examples/ and
the getting-started page at build time, so what the site shows is what the code printed today.

Generated at build time (never committed; see .gitignore): the gallery (docs/gallery/, one
page per controllers/*.py design script, by running it), the requirement catalogue and the
CLI reference (docs/_generated/), the notebooks' copies (docs/notebooks/) and the API stubs
(docs/api/generated/). ``docs/_ext/fcsdocs.py`` does the generating.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "_ext"))
os.environ.setdefault("MPLBACKEND", "Agg")

import fcsdesign  # noqa: E402

project = "fcsdesign"
author = "the fcsdesign contributors"
copyright = "2026, the fcsdesign contributors"  # noqa: A001 - Sphinx's name
release = version = fcsdesign.__version__

extensions = [
    "myst_nb",  # markdown pages (MyST) and executed notebooks
    "numpydoc",
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "fcsdocs",  # gallery, requirement catalogue, CLI reference, notebooks (docs/_ext)
]

source_suffix = {".rst": "restructuredtext", ".md": "myst-nb", ".ipynb": "myst-nb"}
exclude_patterns = ["_build", "_generated", "Thumbs.db", ".DS_Store", "**.ipynb_checkpoints"]
root_doc = "index"

# --- MyST
myst_enable_extensions = ["colon_fence", "deflist", "dollarmath"]
myst_heading_anchors = 3

# --- notebooks: executed on every build; a cell running over the timeout fails the build
nb_execution_mode = os.environ.get("FCSDOCS_NB_EXECUTION", "force")  # "off": quick drafts
nb_execution_timeout = int(os.environ.get("FCSDOCS_CELL_TIMEOUT", "60"))
nb_execution_raise_on_error = True
nb_execution_show_tb = True
nb_merge_streams = True

# --- API reference
autosummary_generate = True
autosummary_imported_members = True
autodoc_default_options = {"members": False}
autodoc_typehints = "none"  # numpydoc's Parameters carry the types, with units
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False

# --- HTML
html_theme = "furo"
html_title = f"fcsdesign {release}"
html_static_path = ["_static"]
templates_path = ["_templates"]
html_css_files = ["fcsdesign.css"]
html_show_sourcelink = False
html_theme_options = {"navigation_with_keys": True}

# the number of design scripts run at once for the gallery (2 cores here)
fcsdocs_gallery_jobs = int(os.environ.get("FCSDOCS_GALLERY_JOBS", "2"))
