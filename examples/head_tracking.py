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

    screen = of.devices.Screen.from_size(0.52, 0.32)          # meters, the tracker's frame: screen at the origin
    mapping = of.devices.Mapping()
    mapping.bind(of.devices.HeadTracking(screen=screen, eye="center"), device="tracker", id=0)
    mapping.attach(view)
    view.view_all()                                            # framed for the screen's field of view
    mapping.save(out_dir / "head_tracking.json")

    # A tracker on a serial port: here a loop-back port we write the tracker's lines into,
    # a head moving from left to right, recorded with its timing.
    tracker = of.devices.open("serial", "loop://", name="tracker", wait=5)
    recorder = tracker.record(out_dir / "head.jsonl")
    for i in range(5):
        tracker.port.write(of.devices.format_pose(i * 0.2, 0, (-0.25 + 0.125 * i, 0.05, 0.6), (1, 0, 0, 0)).encode())
        time.sleep(0.2)
    while tracker.counters.get("events", 0) < 5:
        tracker.get(1)
    recorder.stop()
    tracker.close()

    # Replay the recording at its timing through the scene's event bus; after the mapping
    # has moved the eye, draw the frame.
    frames = []

    def draw(event):
        of.write_png(str(out_dir / f"head_{len(frames)}.png"), view.snapshot())
        x, y, _ = view.camera.project(view.camera.world_from_room[:3, 3])   # the screen's center, in the world
        eye = [round(v, 3) for v in view.camera.tracked_eye]
        print(f"frame {len(frames)}: eye at {eye} m, screen center on pixel ({x:.1f}, {y:.1f})")
        frames.append(eye)

    of.devices.subscribe(scene, draw)
    with of.devices.ReplayDevice(str(out_dir / "head.jsonl")).attach(scene) as replay:
        while not replay.wait_finished(0.01):
            scene.process_events()                           # delivers the events: mapping, then draw
    scene.process_events()
    frame = len(frames)
    mapping.detach()
    print(f"wrote {frame} frames and the mapping to {out_dir}")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path(tempfile.mkdtemp()))
