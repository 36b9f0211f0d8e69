"""Scene-level selection: ``scene.select(obj, metaphor, primitive, ...)``.

The metaphor kernels run in C++ (openflipper._core); the result is applied
through the selection plug-in's registry functions (``select_vertices(obj,
indices)``, ``deselect_faces``, ``toggle_edges``...), so the recorded command
holds the explicit indices (an encoded array), never the lasso, and replays
exactly.

Window coordinates (polygons, points): (0, 0) is the top-left corner of the
view, y points down, pixel (i, j) has its center at (i + 0.5, j + 0.5).
Lasso polygons use the even-odd rule (self-intersecting outlines are fine:
a point is inside where a ray from it crosses the outline an odd number of
times). A primitive counts as inside by its representative point: a
vertex's position, an edge's (and its halfedges') midpoint, a face's
centroid; the surface lasso keeps only those visible from the view.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

from . import _core
from .picking import MatrixView, PickResult, view_args
from .plugin_manager import plugins as _plugin_manager

METAPHORS = ("toggle", "surface_lasso", "volume_lasso", "sphere", "flood_fill", "boundary", "component")
PRIMITIVES = ("vertex", "edge", "halfedge", "face")  # of the built-in types; other types name their own
MODES = ("select", "deselect", "toggle")
__all__ = ["METAPHORS", "MODES", "MatrixView", "PRIMITIVES", "PickResult", "SelectionMixin"]


class SelectionMixin:
    """Scene methods from the selection module (select, selectors)."""

    def select(self, obj: _core.DataObject, metaphor: str, primitive: str, *, view=None,
               polygon: Sequence[tuple[float, float]] | None = None, point: tuple[float, float] | None = None,
               radius: float | None = None, max_angle: float | None = None, mode: str = "select") -> np.ndarray:
        """Selects with a metaphor and returns the chosen indices.

        metaphor: toggle, surface_lasso, volume_lasso, sphere, flood_fill,
        boundary, component. primitive: vertex (every type; a point cloud's
        points), edge, halfedge, face (meshes), or one the object's type
        names; ``scene.selectors()`` lists what each type offers. mode:
        select, deselect or toggle. Lassos need
        ``polygon`` (>= 3 window points); the other metaphors ``point``
        (window point of the pick); sphere needs ``radius`` (object units),
        flood fill takes ``max_angle`` (degrees between neighbouring face
        normals, default 30). The change is recorded as the explicit
        ``scene.plugins.selection.<mode>_<primitives>(obj, indices)`` call (other types'
        primitives: ``<mode>_elements(obj, primitive, indices)``). Returns the
        indices (read-only int64). A value primitive (a B-spline's ``point`` and
        ``parameter``: points on the curve or surface kept as parameters) is
        applied and recorded through its type's own function
        (``bspline.select_parameters(obj, values, mode)``) and returns the values.
        Bad input raises ValueError / IndexError and leaves the selection unchanged.
        """
        _plugin_manager.ensure_loaded()
        self._check_mine(obj)
        if mode not in MODES:
            raise ValueError(f"mode must be one of {', '.join(MODES)}; got {mode!r}")
        if metaphor not in METAPHORS and not isinstance(metaphor, str):
            raise TypeError("metaphor must be a string")
        if not isinstance(primitive, str):
            raise TypeError(f"primitive must be a string, got {type(primitive).__name__}")
        vm, pm, w, h = view_args(view)
        if polygon is not None:
            polygon = np.asarray(polygon, dtype=np.float64)
            if polygon.ndim != 2 or polygon.shape[1] != 2:
                if polygon.size < 6:
                    raise ValueError(f"a lasso polygon needs at least 3 (x, y) points, got {polygon.reshape(-1).size // 2}")
                raise ValueError(f"polygon must have shape (n, 2), got {polygon.shape}")
        return _core._select(self, obj, metaphor, primitive, mode, vm, pm, w, h, polygon,
                             None if point is None else tuple(float(c) for c in point), radius, max_angle)

    @staticmethod
    def selectors() -> dict:
        """{type name: {primitive: [metaphors]}} of the registered type selectors."""
        _plugin_manager.ensure_loaded()
        return _core._selectors()
