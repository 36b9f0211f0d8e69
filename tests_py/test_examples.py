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


def test_bspline_tour_runs(of_data_dir):
    r = run_example("bspline_tour.py", of_data_dir)
    assert "after insert_knot: 7 control points, same curve: True" in r.stdout
    assert "after elevate_degree: degree 4, same curve: True" in r.stdout
    assert "teapot: 32 patches, grid (5, 5, 3)" in r.stdout
    assert "replayed scene matches bit for bit: True" in r.stdout
