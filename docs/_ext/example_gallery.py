"""Sphinx extension: the gallery page, rendered from examples/gallery.py when the docs are built."""
from __future__ import annotations

import importlib.util
from pathlib import Path

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"

CAPTIONS = {
    "shaded": "shaded, smooth", "wireframe": "wireframe", "curvature_flat": "mean curvature colors, flat",
    "lasso_selection": "a surface lasso selection", "decimate_before": "before decimation",
    "decimate_after": "after decimation to 600 faces", "smooth_before": "noisy", "smooth_after": "after 10 smoothing steps",
    "quad_split": "a quad view: shaded + sobel, classic, normals, depth",
}


def _write(app) -> None:
    spec = importlib.util.spec_from_file_location("gallery", EXAMPLES / "gallery.py")
    gallery = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(gallery)
    out = Path(app.srcdir) / "_generated"
    paths = gallery.render_gallery(out / "gallery")
    lines = ["Gallery", "=======", "",
             "Rendered headless by ``examples/gallery.py`` (the tour's last step) when these pages were built.", ""]
    for name, path in paths.items():
        if name == "contact_sheet":
            continue
        lines += [f".. figure:: gallery/{path.name}", "", f"   {CAPTIONS.get(name, name)}", ""]
    text = "\n".join(lines) + "\n"
    page = out / "gallery.rst"
    if not page.exists() or page.read_text() != text:
        page.write_text(text)


def setup(app):
    app.connect("builder-inited", _write)
    return {"parallel_read_safe": True, "version": "1"}
