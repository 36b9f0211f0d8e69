"""Rendering and snapshots: renderers, draw modes, post-processors, depth, split views, PNG files.

    python examples/render_snapshots.py OUTPUT_DIR
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

import openflipper as of


def main(out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    scene = of.Scene()
    scene.load(of.sample_path())
    print("renderers:", ", ".join(of._core.renderer_names()))
    print("post-processors:", ", ".join(of._core.post_processor_names()))

    # A headless view (EGL): camera, renderer, draw modes combined with '+'.
    view = scene.view(320, 240)
    view.camera.look_at((2.0, 0.9, -2.6), (0, 0.1, 0.15)).view_all()
    for renderer, mode in (("shaded", "smooth"), ("shaded", "flat+wireframe"), ("classic", "hidden_line"),
                           ("normals", "smooth")):
        view.renderer, view.draw_mode = renderer, mode
        img = view.snapshot()                                  # (240, 320, 4) uint8, row 0 at the top
        of.write_png(str(out / f"{renderer}_{mode.replace('+', '_')}.png"), img)
        print(f"{renderer:8s} {mode:15s} covers {np.mean(img[..., :3].min(axis=2) < 250):.0%} of the image")

    # Post-processors run on the image in order; depth comes with the same render.
    view.renderer, view.draw_mode, view.post_processors = "shaded", "smooth", ["sobel"]
    img, depth = view.snapshot(depth=True)
    of.write_png(str(out / "sobel.png"), img)
    print(f"depth: nearest {depth.min():.3f}, background {depth.max():.0f}")

    # A split view: one image, viewports with their own camera and renderer.
    split = scene.view(480, 180, layout="horizontal")
    left, right = split.viewports
    left.view_all()
    right.view_all().camera.orbit(180)                        # the back
    right.draw_mode = "wireframe"
    of.write_png(str(out / "split.png"), split.snapshot())
    print(f"split: {left.width}x{left.height} + {right.width}x{right.height}; right's part equals its snapshot: "
          f"{np.array_equal(split.snapshot()[:, 240:], right.snapshot())}")
    print(f"wrote {len(list(out.glob('*.png')))} PNG files to {out}")


if __name__ == "__main__":
    main(Path(sys.argv[1]))
