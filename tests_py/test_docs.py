"""The documentation site builds with warnings as errors, and its plug-in reference covers the registry."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import openflipper as of
from openflipper import _core

DOCS = Path(__file__).resolve().parents[1] / "docs"


def test_docs_build_without_warnings_and_cover_every_registered_function(tmp_path):
    out = tmp_path / "html"
    r = subprocess.run([sys.executable, "-m", "sphinx", "-W", "--keep-going", "-b", "html", "-q", "-d", str(tmp_path / "doctrees"),
                        str(DOCS), str(out)], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-5000:]
    plugins = (out / "_generated" / "plugins.html").read_text()
    of.plugins.ensure_loaded()
    functions = _core.functions()
    assert len(functions) > 50
    missing = [f"{f['plugin']}.{f['name']}" for f in functions if f"scene.plugins.{f['plugin']}.{f['name']}" not in plugins]
    assert not missing
    assert "polyline" in plugins and "decimater" in plugins          # a Python plug-in's functions and a C++ one's
    api = (out / "api.html").read_text()
    for anchor in ("openflipper.Scene.show", "openflipper.view.Camera.orbit", "openflipper.viewer.Viewer",
                   "openflipper.scalars.show_scalars", "openflipper.testing.assert_image_matches"):
        assert f'id="{anchor}"' in api, anchor
    gallery = (out / "_generated" / "gallery.html").read_text()
    assert gallery.count("<img") == 9 and len(list((out / "_images").glob("*.png"))) >= 9
