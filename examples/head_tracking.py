"""Head tracking on the bundled sample (Spot), headless: a serial tracker
(here pyserial's loop:// port, fed with the tracker's line protocol) reports
a head moving in front of a 52 x 32 cm screen; the mapping's HeadTracking
action gives the view the off-axis projection for that eye, and each frame
is written as a PNG. The stream is recorded and replayed at its timing.

    python examples/head_tracking.py [OUTPUT_DIR]
"""
from __future__ import annotations

import math
import sys
import tempfile
import time
from pathlib import Path

import openflipper as of


def main(out_dir: Path) -> None:
    out_dir.mkdir(parents=True, exist_ok=True)
    scene = of.Scene()
    scene.load(of.sample_path())
    view = scene.view(520, 320)
    view.camera.look_at((0.0, 0.2, 2.5), (0, 0, 0))
    view.view_all()

    screen = of.devices.Screen.from_size(0.52, 0.32)          # meters, the tracker's frame: screen at the origin
    mapping = of.devices.Mapping()
    mapping.bind(of.devices.HeadTracking(screen=screen, eye="center"), device="tracker", id=0)
    mapping.attach(view)
    mapping.save(out_dir / "head_tracking.json")

    # A tracker on a serial port: here a loop-back port we write the tracker's lines into.
    tracker = of.devices.open("serial", "loop://", name="tracker", wait=5)
    tracker.attach(scene)
    recorder = tracker.record(out_dir / "head.jsonl")
    for i in range(5):
        x = 0.25 * math.sin(i / 4 * 2 * math.pi - math.pi / 2)  # left to right and back
        tracker.port.write(of.devices.format_pose(i * 0.25, 0, (x, 0.05, 0.6), (1, 0, 0, 0)).encode())
    while tracker.counters.get("events", 0) < 5:
        tracker.get(1)
    recorder.stop()
    tracker.close()

    # Replay the recording at its timing; draw a frame after each head position arrives.
    frame = 0
    with of.devices.ReplayDevice(str(out_dir / "head.jsonl")).attach(scene):
        deadline = time.monotonic() + 30
        while frame < 5 and time.monotonic() < deadline:
            if not scene.process_events():                  # delivers the device's events to the mapping
                time.sleep(0.005)
                continue
            of.write_png(str(out_dir / f"head_{frame}.png"), view.snapshot())
            room_origin = view.camera.world_from_room[:3, 3]  # the screen's center, in the world
            x, y, _ = view.camera.project(room_origin)
            eye = [round(v, 3) for v in view.camera.tracked_eye]
            print(f"frame {frame}: eye at {eye} m, screen center on pixel ({x:.1f}, {y:.1f})")
            frame += 1
    mapping.detach()
    print(f"wrote {frame} frames and the mapping to {out_dir}")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path(tempfile.mkdtemp()))
