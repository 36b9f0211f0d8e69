"""Scalar fields shown with a colormap: ``mesh.show_scalars(values, cmap="viridis")``
(every object has the method, bound in C++ to :func:`show_scalars`, which says
which types have colors).

One value per vertex (or per face of a mesh) is mapped through a colormap of
the ``cmap`` package (matplotlib's, colorcet's, cmocean's ... by name) to the
object's vertex (face) colors, recorded like any ``set_array``, and the
scene is shown in the matching draw mode: in Jupyter an interactive viewer,
elsewhere its PNG (``openflipper.viewer``). NaN values get the colormap's
"bad" color (gray unless it names one).
"""
from __future__ import annotations

import numpy as np

from . import _core

_COLOR_ARRAYS = {  # type -> {number of values: (array, draw mode)}
    "TriangleMesh": {"vertices": ("vertex_colors", "smooth+vertex_colors"), "faces": ("face_colors", "flat+face_colors")},
    "PolyMesh": {"vertices": ("vertex_colors", "smooth+vertex_colors"), "faces": ("face_colors", "flat+face_colors")},
    "PointCloud": {"vertices": ("colors", "points+vertex_colors")},
}


def scalar_colors(values, cmap: str = "viridis", vmin: float | None = None, vmax: float | None = None) -> np.ndarray:
    """values (n,) -> (n, 4) float32 RGBA through the colormap, clamped to [vmin, vmax] (default: the finite range)."""
    from cmap import Colormap

    v = np.asarray(values, dtype=np.float64)
    if v.ndim != 1:
        raise ValueError(f"scalar values must be one per element, shape (n,); got {v.shape}")
    finite = v[np.isfinite(v)]
    lo = float(vmin) if vmin is not None else (float(finite.min()) if finite.size else 0.0)
    hi = float(vmax) if vmax is not None else (float(finite.max()) if finite.size else 1.0)
    if not hi >= lo:
        raise ValueError(f"vmax ({hi}) must not be below vmin ({lo})")
    t = np.clip((v - lo) / (hi - lo), 0.0, 1.0) if hi > lo else np.full_like(v, 0.5)
    colormap = Colormap(cmap)   # ValueError naming an unknown colormap
    rgba = np.asarray(colormap(np.nan_to_num(t, nan=0.0)), dtype=np.float32).reshape(len(v), 4)
    bad = colormap.bad_color
    rgba[~np.isfinite(v)] = bad.rgba if bad is not None else (0.5, 0.5, 0.5, 1.0)
    return rgba


def show_scalars(obj: _core.DataObject, values, cmap: str = "viridis", *, vmin: float | None = None,
                 vmax: float | None = None, width: int = 640, height: int = 480):
    """Colors obj by values (one per vertex, or per face of a mesh) through cmap and shows its scene.

    Returns the scene's Viewer (interactive in Jupyter, a PNG elsewhere) in the draw mode that
    shows those colors. The colors are set with ``obj.set_array`` (recorded, undoable with
    ``scene.undo(obj)`` after ``scene.backup``)."""
    from .scene import scene_of

    kinds = _COLOR_ARRAYS.get(obj.type_name)
    if kinds is None:
        raise TypeError(f"show_scalars: a {obj.type_name} has no per-vertex or per-face colors "
                        f"(types with them: {', '.join(_COLOR_ARRAYS)})")
    n = len(np.asarray(values).reshape(-1)) if np.ndim(values) == 1 else -1
    counts = {"vertices": obj.n_vertices, "faces": getattr(obj, "n_faces", -1)}
    kind = next((k for k in kinds if counts[k] == n), None)
    if kind is None:
        wanted = " or ".join(f"{counts[k]} ({k})" for k in kinds)
        raise ValueError(f"show_scalars on {obj.name!r}: need {wanted} values, shape (n,); got shape {np.shape(values)}")
    array, draw_mode = kinds[kind]
    obj.set_array(array, scalar_colors(values, cmap, vmin, vmax))
    return scene_of(obj).show(width, height, draw_mode=draw_mode)

