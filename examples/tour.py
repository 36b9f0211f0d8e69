"""A tour of openflipper on the bundled sample (Spot): load, inspect, edit,
save, run a script, replay the script log, then render a gallery of
pictures (examples/gallery.py) into OUTPUT_DIR/gallery.

    python examples/tour.py [OUTPUT_DIR]
"""
from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import numpy as np

import openflipper as of
from gallery import render_gallery  # examples/gallery.py, beside this file


def main(out_dir: Path) -> None:
    out_dir.mkdir(parents=True, exist_ok=True)
    scene = of.Scene()

    # Load and inspect.
    mesh = scene.load(of.sample_path())
    info = mesh.info()
    print(f"loaded {mesh.name}: {info['vertices']} vertices, {info['faces']} faces, "
          f"genus {info['genus']}, area {info['area']:.4f}, volume {info['volume']:.4f}")

    # Edit through the numpy view (no copy), then announce the change.
    points = mesh.points
    print(f"points view shares the mesh's memory: {np.shares_memory(points, mesh.points)}")
    points *= 2.0
    mesh.update(of.Update.GEOMETRY)
    print(f"scaled by 2: volume now {mesh.info()['volume']:.4f} (8x)")

    # Save in several formats and read one back.
    for ext in ("ply", "obj", "off", "stl", "om"):
        target = out_dir / f"spot.{ext}"
        try:
            scene.save(mesh, target)
        except ValueError as exc:  # a format whose plug-in is not installed
            print(f"skipped .{ext}: {exc}")
            continue
        print(f"saved {target.name} ({target.stat().st_size} bytes)")
    again = of.Scene().load(out_dir / "spot.ply")
    print(f"re-read spot.ply: {again.n_vertices} vertices, max |diff| "
          f"{np.abs(again.points - mesh.points).max():.3g}")

    # Run a script against the same scene, as batch mode does.
    script = out_dir / "count.py"
    script.write_text("print('script sees', len(scene.objects), 'object(s):', [o.name for o in scene.objects])\n")
    scene.run_script(script)

    # Every change above is in the script log; replaying it rebuilds the scene.
    log = scene.script_log()
    print(f"script log: {len(log)} lines")
    replayed = of.Scene()
    replayed.replay(log)
    same = np.array_equal(replayed.object(mesh.id).points, mesh.points)
    print(f"replayed scene matches bit for bit: {same}")

    print("plug-ins:", ", ".join(of.plugins.names()))

    # Pictures: shaded, wireframe, curvature colors, a lasso selection, decimation and smoothing
    # before and after, a quad split view with four renderers, and a contact sheet of them all.
    written = render_gallery(out_dir / "gallery")
    print(f"gallery: {len(written) - 1} pictures in {out_dir / 'gallery'}")
    print(f"contact sheet: {written['contact_sheet']}")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path(tempfile.mkdtemp(prefix="openflipper-tour-")))
