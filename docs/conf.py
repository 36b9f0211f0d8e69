"""Sphinx configuration of openflipper's documentation (built by tests_py/test_docs.py with -W).

    sphinx-build -W -b html docs docs/_build/html     # with openflipper importable (PYTHONPATH=build-dev/pydev)
"""
from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent / "_ext"))

project = "openflipper"
author = "openflipper contributors"
extensions = ["sphinx.ext.autodoc", "sphinx.ext.napoleon", "sphinx.ext.viewcode", "plugin_reference", "example_gallery"]
autodoc_default_options = {"members": True, "undoc-members": False, "show-inheritance": True}
autodoc_typehints = "signature"
autodoc_member_order = "bysource"
default_role = "code"            # `x` in docstrings (and the registry's docs) reads as code
exclude_patterns = ["_build", "_generated/*.txt"]
html_theme = "alabaster"
html_static_path: list[str] = []
nitpicky = False
suppress_warnings = ["autodoc.import_object"]   # none expected; a failed import still fails the build below
