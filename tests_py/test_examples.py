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
    # ... and renders the gallery (its pictures are checked in test_gallery.py), saying where.
    assert f"contact sheet: {tmp_path / 'gallery' / 'contact_sheet.png'}" in r.stdout
    assert len(list((tmp_path / "gallery").glob("*.png"))) == 10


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


def test_skeleton_animation_runs_and_replays(tmp_path):
    bvh = Path(__file__).resolve().parents[2] / "shared" / "data" / "animation" / "01_01.bvh"
    r = subprocess.run([sys.executable, str(EXAMPLES / "skeleton_animation.py"), str(bvh), str(tmp_path)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert "loaded 01_01.bvh: 31 joints, frames (2752, 96), 120 fps" in r.stdout
    assert "played 688 samples at 30 fps" in r.stdout
    assert "reads back bit for bit: True" in r.stdout
    assert "replayed scene matches: True" in r.stdout
    assert (tmp_path / "walk.bvh").stat().st_size > 0


def test_head_tracking_example_draws_a_frame_per_head_position(tmp_path):
    r = subprocess.run([sys.executable, str(EXAMPLES / "head_tracking.py"), str(tmp_path)], capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stderr
    lines = [line for line in r.stdout.splitlines() if line.startswith("frame ")]
    assert len(lines) == 5 and "wrote 5 frames" in r.stdout
    assert all("screen center on pixel (260.0, 160.0)" in line for line in lines)   # the screen plane stays put
    assert (tmp_path / "head_tracking.json").exists() and (tmp_path / "head.jsonl").exists()
    images = [(tmp_path / f"head_{i}.png").read_bytes() for i in range(5)]
    assert len(set(images)) >= 3                                                  # the view changed with the head
