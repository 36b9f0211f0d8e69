"""Every example in examples/ runs (the tour is the README's main job)."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def run_example(name: str, *args) -> subprocess.CompletedProcess:
    r = subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return r


def test_tour_runs_and_replays_exactly(tmp_path):
    r = run_example("tour.py", tmp_path)
    assert "loaded spot_triangulated.obj: 2930 vertices, 5856 faces" in r.stdout
    assert "replayed scene matches bit for bit: True" in r.stdout
    for ext in ("ply", "obj", "off", "stl", "om"):
        assert (tmp_path / f"spot.{ext}").stat().st_size > 0


def test_volume_example_runs(tmp_path):
    stdout = run_example("volume_mesh.py", tmp_path).stdout
    assert "loaded bunny_tet.mesh: a TetrahedralMesh of 34055 cells, 5433 vertices" in stdout
    assert "boundary: a TriangleMesh of 670 faces" in stdout
    for ext in ("msh", "vtk", "ovmb"):
        assert f"volume.{ext}: cells read back identical: True" in stdout
    assert "replayed: same cut plane: True, same colors: True" in stdout
    assert (tmp_path / "boundary.ply").stat().st_size > 0


def test_bspline_tour_runs(of_data_dir):
    r = run_example("bspline_tour.py", of_data_dir)
    assert "after insert_knot: 7 control points, same curve: True" in r.stdout
    assert "after elevate_degree: degree 4, same curve: True" in r.stdout
    assert "teapot: 32 patches, grid (5, 5, 3)" in r.stdout
    assert "replayed scene matches bit for bit: True" in r.stdout
