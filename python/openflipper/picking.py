"""Picking: what lies under a window point of a view, by a CPU ray cast.

A view here is anything with ``scene``, ``view_matrix`` and
``projection_matrix`` (4x4 numpy, OpenGL conventions), ``width`` and
``height``: a ``Viewport`` of a View, a single-viewport ``View``, or a
``MatrixView`` built from explicit matrices. Window coordinates: (0, 0) is
the top-left corner, y points down, pixel (i, j) has its center at
(i + 0.5, j + 0.5).
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from . import _core
from .plugin_manager import plugins as _plugin_manager


class PickResult(NamedTuple):
    """What lies under a window point: the object, the hit face, the nearest
    vertex and edge of that face (-1 where the type has none; point clouds
    give the point as ``vertex``), the world-space hit point and its
    barycentric coordinates in the hit triangle (polygons: the fan triangle)."""

    object: _core.DataObject
    face: int
    vertex: int
    edge: int
    point: tuple
    barycentric: tuple
    halfedge: int = -1
    t: float = 0.0


class MatrixView:
    """A view from explicit matrices: 4x4 view and projection matrices
    (numpy, OpenGL conventions) and a size in pixels. Scripts without the
    rendering module (and tests) pick and lasso through it."""

    def __init__(self, scene, view_matrix, projection_matrix, width: int, height: int):
        self.scene = scene
        self.view_matrix = np.asarray(view_matrix, dtype=np.float64)
        self.projection_matrix = np.asarray(projection_matrix, dtype=np.float64)
        self.width, self.height = int(width), int(height)

    def pick(self, x: float, y: float) -> PickResult | None:
        return pick(self, x, y)


def single_viewport(view):
    """The one camera a pick or selection goes through: a View's only
    viewport, or the view itself (a Viewport, a MatrixView)."""
    viewports = getattr(view, "viewports", None)
    if viewports is None:
        return view
    if len(viewports) != 1:
        raise ValueError(f"the view is split into {len(viewports)} viewports ({view.layout}): pass one of "
                         "view.viewports, or call view.pick / view.select with window coordinates of the whole view")
    return viewports[0]


def view_args(view) -> tuple:
    """(view matrix, projection matrix, width, height) of the camera behind view."""
    if view is None:
        raise ValueError("this selection needs view= (a View, one of its viewports or openflipper.selection.MatrixView)")
    view = single_viewport(view)
    for attr in ("view_matrix", "projection_matrix", "width", "height"):
        if not hasattr(view, attr):
            raise TypeError(f"view has no attribute '{attr}' (pass a View, a Viewport or openflipper.selection.MatrixView)")
    return (np.asarray(view.view_matrix, dtype=np.float64), np.asarray(view.projection_matrix, dtype=np.float64),
            int(view.width), int(view.height))


def pick(view, x: float, y: float) -> PickResult | None:
    """The object and primitive under window point (x, y) of view, or None (ray cast against a BVH per object)."""
    _plugin_manager.ensure_loaded()
    vm, pm, w, h = view_args(view)
    hit = _core._pick(view.scene, vm, pm, w, h, float(x), float(y))
    if hit is None:
        return None
    return PickResult(view.scene.object(hit["object"]), hit["face"], hit["vertex"], hit["edge"], hit["point"],
                      hit["barycentric"], hit["halfedge"], hit["t"])
