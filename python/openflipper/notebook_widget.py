"""The notebook canvas of a Viewer: a jupyter_rfb remote frame buffer and its controls.

jupyter_rfb (the canvas of pygfx, fastplotlib and vispy in Jupyter) does what
a kernel-side renderer needs: it streams frames (JPEG while interacting, a
lossless PNG when input pauses), throttles them to what the browser
confirmed, and normalizes pointer, wheel, key and resize events into plain
dicts. Imported only when a viewer is displayed in a notebook.
"""
from __future__ import annotations

import ipywidgets
from jupyter_rfb import RemoteFrameBuffer

from . import _core

DRAW_MODES = ("smooth", "flat", "wireframe", "hidden_line", "points", "smooth+wireframe", "flat+wireframe",
              "smooth+selection", "smooth+vertex_colors", "flat+vertex_colors", "flat+face_colors")


class ViewerCanvas(RemoteFrameBuffer):
    """The canvas: frames from viewer.frame(), events to viewer.handle_event()."""

    def __init__(self, viewer):
        view = viewer.view
        super().__init__(css_width=f"{view.width}px", css_height=f"{view.height}px")
        self.viewer = viewer
        viewer.on_change(self.request_draw)

    def get_frame(self):
        return self.viewer.frame()[..., :3]

    def handle_event(self, event: dict) -> None:
        self.viewer.handle_event(event)


class ViewerWidget:
    """A viewer's canvas with a row of controls (tool, primitive, renderer, draw mode); ``box`` is what shows."""

    def __init__(self, viewer):
        self.viewer = viewer
        self.canvas = ViewerCanvas(viewer)
        view = viewer.view
        modes = DRAW_MODES if view.draw_mode in DRAW_MODES else (view.draw_mode, *DRAW_MODES)
        def dropdown(options, value, label: str, width: str) -> ipywidgets.Dropdown:
            return ipywidgets.Dropdown(options=options, value=value, description=label, style={"description_width": "initial"},
                                       layout=ipywidgets.Layout(width=width))

        self.tool = dropdown(viewer.TOOLS, viewer.tool, "tool", "150px")
        self.primitive = dropdown(_primitives(viewer), viewer.primitive, "select", "160px")
        self.renderer = dropdown(_core.renderer_names(), view.renderer, "renderer", "180px")
        self.draw_mode = dropdown(modes, view.draw_mode, "draw mode", "260px")
        self.tool.observe(lambda c: setattr(viewer, "tool", c["new"]), names="value")
        self.primitive.observe(lambda c: setattr(viewer, "primitive", c["new"]), names="value")
        self.renderer.observe(lambda c: self._set_view("renderer", c["new"]), names="value")
        self.draw_mode.observe(lambda c: self._set_view("draw_mode", c["new"]), names="value")
        controls = ipywidgets.HBox([self.tool, self.primitive, self.renderer, self.draw_mode])
        self.box = ipywidgets.VBox([controls, self.canvas])

    def _set_view(self, attr: str, value: str) -> None:
        setattr(self.viewer.view, attr, value)
        self.viewer.invalidate()

    def close(self) -> None:
        self.canvas.close()
        self.box.close()


def _primitives(viewer) -> list[str]:
    names = {p for prims in viewer.scene.selectors().values() for p in prims}
    names.add(viewer.primitive)
    return sorted(names)
