"""Views, cameras and snapshots of a Scene (see rendering issue)."""
from __future__ import annotations


class RenderingMixin:
    """Scene methods from the rendering module (view, snapshot, _repr_png_)."""
