"""Every example in examples/ runs (the tour is the README's main job)."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def test_tour_runs_and_replays_exactly(tmp_path):
    r = subprocess.run([sys.executable, str(EXAMPLES / "tour.py"), str(tmp_path)], capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stderr
    assert "loaded spot_triangulated.obj: 2930 vertices, 5856 faces" in r.stdout
    assert "replayed scene matches bit for bit: True" in r.stdout
    for ext in ("ply", "obj", "off", "stl", "om"):
        assert (tmp_path / f"spot.{ext}").stat().st_size > 0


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
