"""Every example in examples/ runs (the tour is the README's main job)."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def run_example(name: str, out: Path) -> str:
    """Runs examples/<name> writing into out; its stdout (fails on a non-zero exit)."""
    r = subprocess.run([sys.executable, str(EXAMPLES / name), str(out)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_tour_runs_and_replays_exactly(tmp_path):
    stdout = run_example("tour.py", tmp_path)
    assert "loaded spot_triangulated.obj: 2930 vertices, 5856 faces" in stdout
    assert "replayed scene matches bit for bit: True" in stdout
    for ext in ("ply", "obj", "off", "stl", "om"):
        assert (tmp_path / f"spot.{ext}").stat().st_size > 0


def test_volume_example_runs(tmp_path):
    stdout = run_example("volume_mesh.py", tmp_path)
    assert "loaded bunny_tet.mesh: a TetrahedralMesh of 34055 cells, 5433 vertices" in stdout
    assert "boundary: a TriangleMesh of 670 faces" in stdout
    for ext in ("msh", "vtk", "ovmb"):
        assert f"volume.{ext}: cells read back identical: True" in stdout
    assert "replayed: same cut plane: True, same colors: True" in stdout
    assert (tmp_path / "boundary.ply").stat().st_size > 0
