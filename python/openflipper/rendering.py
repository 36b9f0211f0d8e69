"""Views, cameras and snapshots of a Scene (see rendering issue)."""
from __future__ import annotations

from typing import TYPE_CHECKING, Any, Sequence

if TYPE_CHECKING:
    import numpy as np

    from .view import View
    from .viewer import Viewer


class RenderingMixin:
    """Scene methods from the rendering module (view, snapshot, _repr_png_)."""

    def view(self, width: int = 800, height: int = 600, *, layout: str = "single", samples: int = 0) -> "View":
        """A headless view with its own camera(s), framing the scene. See openflipper.view.View."""
        from .view import View

        return View(self, width, height, layout=layout, samples=samples)

    def snapshot(self, width: int = 800, height: int = 600, *, renderer: str = "shaded", draw_mode: str = "smooth",
                 post_processors: Sequence[str] = (), samples: int = 0, depth: bool = False,
                 background: Sequence[float] | None = None) -> Any:
        """Renders through a temporary view (view_all); (H, W, 4) uint8, plus (H, W) float32 depth if depth=True."""
        v = self.view(width, height, samples=samples)
        v.renderer = renderer
        v.draw_mode = draw_mode
        if post_processors:
            v.post_processors = list(post_processors)
        if background is not None:
            v.background = background
        v.view_all()
        return v.snapshot(depth=depth)

    def show(self, width: int = 640, height: int = 480, *, layout: str = "single", renderer: str = "shaded",
             draw_mode: str = "smooth", tool: str = "navigate", primitive: str = "face") -> "Viewer":
        """An interactive Viewer of this scene, framing it: in Jupyter an orbit/pan/zoom canvas with picking and
        lasso (through scene.select), redrawn when the scene changes; elsewhere its PNG. See openflipper.viewer."""
        view = self.view(width, height, layout=layout)
        view.renderer, view.draw_mode = renderer, draw_mode
        view.view_all()
        return view.show(tool=tool, primitive=primitive)

    def _repr_png_(self) -> bytes:
        from .view import _png_bytes

        return _png_bytes(self.snapshot(640, 480))
