"""Picking and selection through a view: ``viewport.pick(x, y)``, ``view.select(...)``.

A Viewport picks and selects in its own window coordinates ((0, 0) its
top-left corner, y down, pixel centers at +0.5). A View does so in the
coordinates of its whole image and hands the call to the viewport under the
point (a lasso: under its first point), in that viewport's coordinates.
"""
from __future__ import annotations

from . import _core
from .picking import PickResult, pick


class ViewportSelectionMixin:
    """Methods a Viewport gets from the selection module (pick, pick_gpu, select)."""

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


class ViewSelectionMixin:
    """Methods a View gets from the selection module: the same as its viewports', in whole-image coordinates."""

    def viewport_at(self, x: float, y: float):
        """(viewport, x, y in its coordinates) under window point (x, y) of the whole image, or None.
        Raises ValueError for a point that is not finite or lies beyond any window."""
        _core._check_window_point(float(x), float(y))
        for vp in self.viewports:
            rx, ry, rw, rh = vp.rect
            if rx <= x < rx + rw and ry <= y < ry + rh:
                return vp, x - rx, y - ry
        return None

    def pick(self, x: float, y: float) -> PickResult | None:
        """What lies under (x, y) of the whole image, picked in the viewport there; None off every viewport."""
        at = self.viewport_at(x, y)
        return None if at is None else at[0].pick(at[1], at[2])

    def pick_gpu(self, x: float, y: float) -> PickResult | None:
        """The same as pick(x, y), answered by GPU id buffers."""
        at = self.viewport_at(x, y)
        return None if at is None else at[0].pick_gpu(at[1], at[2])

    def select(self, obj, metaphor: str, primitive: str, *, polygon=None, point=None, **kwargs):
        """``scene.select`` in the viewport under ``point`` (or the lasso's first point), coordinates of the whole image."""
        anchor = point if point is not None else (polygon[0] if polygon is not None and len(polygon) else None)
        if anchor is None:
            raise ValueError("view.select needs polygon= (a lasso) or point=")
        at = self.viewport_at(float(anchor[0]), float(anchor[1]))
        if at is None:
            raise ValueError(f"window point {tuple(anchor)} lies in no viewport of {self!r}")
        vp = at[0]
        rx, ry = vp.rect[:2]
        if polygon is not None:
            polygon = [(float(px) - rx, float(py) - ry) for px, py in polygon]
        if point is not None:
            point = (float(point[0]) - rx, float(point[1]) - ry)
        return vp.select(obj, metaphor, primitive, polygon=polygon, point=point, **kwargs)
