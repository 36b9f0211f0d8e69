"""A gallery of what openflipper draws, on the bundled sample (Spot): one PNG
per picture and a contact sheet of all of them.

    python examples/gallery.py [OUTPUT_DIR]

The tour (the README's first command) calls ``render_gallery``; the test
suite compares each picture with its reference (tests_py/test_gallery.py).
Everything here is deterministic: the same build and GL driver give the same
pixels (the noise before smoothing comes from a seeded generator).
"""
from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import numpy as np

import openflipper as of

SIZE = (240, 180)                           # each picture, pixels (width, height)
EYE, CENTER = (2.0, 0.9, -2.6), (0.0, 0.1, 0.15)  # Spot (facing -z) seen from the front right, a little above
LASSO = [(70, 40), (170, 40), (185, 120), (60, 130)]   # window pixels, top-left origin


def _view(scene: of.Scene, draw_mode: str, renderer: str = "shaded", size=SIZE, layout: str = "single") -> of.View:
    view = scene.view(*size, layout=layout)
    view.renderer, view.draw_mode = renderer, draw_mode
    for vp in view.viewports:
        vp.camera.look_at(EYE, CENTER).view_all().zoom(1.35)   # view_all leaves room for any rotation
    return view


def _fresh_spot() -> tuple[of.Scene, of.TriangleMesh]:
    scene = of.Scene()
    return scene, scene.load(of.sample_path())


def pictures() -> dict[str, np.ndarray]:
    """Every picture of the gallery: {name: (h, w, 4) uint8}, in the order of the contact sheet."""
    out: dict[str, np.ndarray] = {}
    scene, mesh = _fresh_spot()
    out["shaded"] = _view(scene, "smooth").snapshot()
    out["wireframe"] = _view(scene, "wireframe").snapshot()

    # Mean curvature as vertex colors (blue < 0 < red), drawn flat.
    scene.plugins.curvature.colorize(mesh, kind="mean", limit=10.0)   # about the 90th percentile of |H|
    out["curvature_flat"] = _view(scene, "flat+vertex_colors").snapshot()
    scene.undo(mesh)

    # A lasso on the surface selects the faces it encloses that face the eye; the selection draws in red.
    view = _view(scene, "smooth+selection")
    scene.select(mesh, "surface_lasso", "face", view=view, polygon=LASSO)
    out["lasso_selection"] = view.snapshot()
    scene.plugins.selection.clear_selection(mesh)

    # Decimation: 5856 faces down to 600 (quadric error, the cheapest collapse first).
    out["decimate_before"] = _view(scene, "flat+wireframe").snapshot()
    scene.plugins.decimater.decimate(mesh, faces=600)
    out["decimate_after"] = _view(scene, "flat+wireframe").snapshot()
    scene.undo(mesh)

    # Smoothing: seeded noise along the normals, then 10 Laplacian steps.
    rng = np.random.default_rng(7)
    edge = np.linalg.norm(np.diff(mesh.points[mesh.faces[:, :2]], axis=1), axis=2).mean()
    mesh.points[:] += mesh.vertex_normals * rng.normal(0.0, 0.3 * edge, (mesh.n_vertices, 1))
    mesh.update(of.Update.GEOMETRY)
    out["smooth_before"] = _view(scene, "smooth").snapshot()
    scene.plugins.smoother.smooth(mesh, iterations=10)
    out["smooth_after"] = _view(scene, "smooth").snapshot()

    # One view split in four, each viewport with its own renderer (and one post-processor).
    scene, mesh = _fresh_spot()
    quad = _view(scene, "smooth", size=(2 * SIZE[0], 2 * SIZE[1]), layout="quad")
    shaded, classic, normals, depth = quad.viewports
    classic.renderer, classic.draw_mode = "classic", "flat+wireframe"
    normals.renderer = "normals"
    depth.renderer = "depth"
    shaded.post_processors = ["sobel"]
    out["quad_split"] = quad.snapshot()
    return out


def contact_sheet(images: dict[str, np.ndarray], columns: int = 4, gap: int = 4) -> np.ndarray:
    """The pictures on one sheet: those of SIZE in a grid of `columns`, in order, the larger ones at their size to its right."""
    w, h = SIZE
    small = [img for img in images.values() if img.shape[:2] == (h, w)]
    large = [img for img in images.values() if img.shape[:2] != (h, w)]
    rows = -(-len(small) // columns)
    grid_w = columns * (w + gap)
    sheet_h = max([rows * (h + gap)] + [img.shape[0] + gap for img in large]) + gap
    sheet_w = grid_w + sum(img.shape[1] + gap for img in large) + gap
    sheet = np.full((sheet_h, sheet_w, 4), 255, np.uint8)
    for i, img in enumerate(small):
        y, x = gap + (i // columns) * (h + gap), gap + (i % columns) * (w + gap)
        sheet[y:y + h, x:x + w] = img
    x = gap + grid_w
    for img in large:
        sheet[gap:gap + img.shape[0], x:x + img.shape[1]] = img
        x += img.shape[1] + gap
    return sheet


def render_gallery(out_dir: str | Path) -> dict[str, Path]:
    """Writes every picture and contact_sheet.png to out_dir; returns {name: path}."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    images = pictures()
    paths = {}
    for name, img in images.items():
        paths[name] = out_dir / f"{name}.png"
        of.write_png(str(paths[name]), img)
    paths["contact_sheet"] = out_dir / "contact_sheet.png"
    of.write_png(str(paths["contact_sheet"]), contact_sheet(images))
    return paths


if __name__ == "__main__":
    target = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(tempfile.mkdtemp(prefix="openflipper-gallery-"))
    written = render_gallery(target)
    print(f"gallery: {len(written) - 1} pictures and a contact sheet in {target}")
    print(f"contact sheet: {written['contact_sheet']}")
