"""The README's Python code blocks run as written, in order, in one fresh interpreter: a new user's first
session. The working directory holds the files the README names (bunny.off, bunny_tet.mesh, texture.png, teapot,
01_01.bvh), as a user's would."""
from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import numpy as np

import openflipper as of

README = Path(__file__).resolve().parents[1] / "README.md"


def python_blocks() -> list[str]:
    return re.findall(r"^```python\n(.*?)^```", README.read_text(), flags=re.S | re.M)


def test_the_readme_has_the_blocks_this_test_runs():
    blocks = python_blocks()
    assert len(blocks) >= 4
    assert blocks[0].startswith("import openflipper as of")
    assert any("class Stats(of.Plugin)" in b and "scene.plugins.stats.vertex_count(mesh)" in b for b in blocks)


def test_readme_python_blocks_run_as_written(tmp_path, data_dir):
    (tmp_path / "bunny.off").symlink_to(data_dir / "meshes" / "bunny.off")
    (tmp_path / "bunny_tet.mesh").symlink_to(data_dir / "volume" / "bunny_tet.mesh")
    (tmp_path / "teapot").symlink_to(data_dir / "nurbs" / "teapot")
    (tmp_path / "01_01.bvh").symlink_to(data_dir / "animation" / "01_01.bvh")
    checker = (np.indices((64, 64)).sum(axis=0) // 8 % 2 * 255).astype(np.uint8)
    of.write_png(str(tmp_path / "texture.png"), np.dstack([checker] * 3 + [np.full_like(checker, 255)]))
    # What a user would look at after each block, checked at the end.
    checks = """
import json
assert "stats" in of.plugins and scene.plugins.stats.vertex_count(mesh) == mesh.n_vertices
print("README-CHECK", json.dumps({"vertices": mesh.n_vertices, "faces": mesh.n_faces,
                                  "saved": __import__("os").path.getsize("bunny.ply") > 0,
                                  "walk": of.Scene().load("walk.bvh").animations["take"].n_frames,
                                  "retargeted": "walk" in other_skel.animations and abs(skel.frame - 2748.01) < 0.01,
                                  "undo": scene.undo_count(mesh)}))
"""
    script = tmp_path / "readme_session.py"
    script.write_text("\n".join(python_blocks()) + checks)
    r = subprocess.run([sys.executable, str(script)], cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    line = next(x for x in r.stdout.splitlines() if x.startswith("README-CHECK"))
    assert '"saved": true' in line
    assert '"walk": 2752' in line and '"retargeted": true' in line
