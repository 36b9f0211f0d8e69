"""Selection and picking methods of a View: ``hit = view.pick(x, y)``.

A view provides ``scene``, ``view_matrix`` and ``projection_matrix`` (4x4
numpy, OpenGL conventions), ``width`` and ``height``. Window coordinates:
(0, 0) top-left corner, y down, pixel (i, j) centered at (i + 0.5, j + 0.5).
"""
from __future__ import annotations

from . import _core
from .selection import PickResult, _view_args


def pick(view, x: float, y: float) -> PickResult | None:
    from .plugins import plugins as _plugin_manager

    _plugin_manager.ensure_loaded()
    vm, pm, w, h = _view_args(view)
    hit = _core._pick(view.scene, vm, pm, w, h, float(x), float(y))
    if hit is None:
        return None
    return PickResult(view.scene.object(hit["object"]), hit["face"], hit["vertex"], hit["edge"], hit["point"],
                      hit["barycentric"], hit["halfedge"], hit["t"], hit["elements"])


class ViewSelectionMixin:
    """Methods View gets from the selection module (pick, select)."""

    def pick(self, x: float, y: float) -> PickResult | None:
        """The object and primitive under window point (x, y), or None (CPU ray cast against a BVH per object)."""
        return pick(self, x, y)

    def pick_gpu(self, x: float, y: float) -> PickResult | None:
        """The same as pick(x, y), answered by GPU id buffers (object and primitive ids rendered as colors)."""
        from .gpu_pick import pick_gpu

        return pick_gpu(self, x, y)

    def select(self, obj, metaphor: str, primitive: str, **kwargs):
        """``scene.select(obj, metaphor, primitive, view=self, ...)``."""
        return self.scene.select(obj, metaphor, primitive, view=self, **kwargs)
