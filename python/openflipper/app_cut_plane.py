"""A volume mesh's cut plane as an interactive handle in the desktop app.

    handle = of.app_cut_plane.CutPlaneHandle(vm, axis="x", position=0.5)   # or Tools > Cut plane
    handle.dragging = True     # a left drag in a viewport moves the plane along its axis
    handle.position = 0.3      # or set it: a fraction of vm's bounding box along the axis
    handle.remove()

The plane is shown as a ring (the view's 3D pointer, openflipper.View.set_pointer)
at its center, normal to the axis, while the handle is alive. A drag moves the
ring with the mouse (the motion along the axis's on-screen direction) and
applies the cut when the button is let go: one recorded, undoable
``scene.plugins.volume.cut(vm, plane=...)`` per change, never one per mouse
move. Cells on the side the normal points to are removed (``flip`` turns the
normal around). ``open_panel()`` (Tools > Cut plane of a volume mesh, from the
``cut_plane_tool`` plug-in in plugins_py/) adds the same controls as a toolbox
tab; its position slider moves in 20 steps, each a recorded cut. The ring is
the view's one 3D pointer: View > 3D pointer follows the mouse takes it over.
"""
from __future__ import annotations

import numpy as np

from . import app as _app
from . import ui
from .input import intercept

AXES = ("x", "y", "z")
RING_RGBA = (0.1, 0.6, 1.0, 1.0)


class CutPlaneHandle:
    """The cut plane of one volume mesh of the running app, moved by drags or set from code."""

    def __init__(self, obj, axis: str = "x", position: float = 0.5, flip: bool = False):
        if not hasattr(obj, "cut_plane"):
            raise TypeError(f"a cut plane needs a volume mesh, got a {getattr(obj, 'type_name', type(obj).__name__)}")
        self.obj = obj
        self._axis, self._flip = self._check_axis(axis), bool(flip)
        self._position = self._check_position(position)
        self._interceptor = None
        self._drag = None  # (viewport, start x, start y, start position) while the left button is down
        self.apply()

    # -- the plane -------------------------------------------------------------
    @staticmethod
    def _check_axis(axis: str) -> str:
        if axis not in AXES:
            raise ValueError(f"axis must be one of {', '.join(AXES)}, got {axis!r}")
        return axis

    @staticmethod
    def _check_position(position: float) -> float:
        p = float(position)
        if not 0.0 <= p <= 1.0:
            raise ValueError(f"position is a fraction of the bounding box along the axis, in 0..1; got {position!r}")
        return p

    def _box(self):
        lo, hi = (np.asarray(c, dtype=float) for c in self.obj.bounding_box())
        return lo, hi

    def plane(self) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """(point, normal) of the plane, world coordinates."""
        lo, hi = self._box()
        k = AXES.index(self._axis)
        point = 0.5 * (lo + hi)
        point[k] = lo[k] + self._position * (hi[k] - lo[k])
        normal = np.zeros(3)
        normal[k] = -1.0 if self._flip else 1.0
        return tuple(point.tolist()), tuple(normal.tolist())

    def apply(self) -> None:
        """Cuts the mesh at the plane (recorded, undoable) and shows the ring there."""
        _app.scene.plugins.volume.cut(self.obj, plane=self.plane())
        self._show()

    def _show(self) -> None:
        lo, hi = self._box()
        point, normal = self.plane()
        _app.view._v.set_pointer(point, normal, 0.5 * float(np.linalg.norm(hi - lo)), list(RING_RGBA))

    axis = property(lambda self: self._axis, doc="'x', 'y' or 'z': the plane's normal axis.")
    position = property(lambda self: self._position, doc="Where the plane sits: a fraction of the bounding box along the axis.")
    flip = property(lambda self: self._flip, doc="True: the cut removes the cells on the axis's negative side.")

    @axis.setter
    def axis(self, value: str) -> None:
        self._axis = self._check_axis(value)
        self.apply()

    @position.setter
    def position(self, value: float) -> None:
        self._position = self._check_position(value)
        self.apply()

    @flip.setter
    def flip(self, value: bool) -> None:
        self._flip = bool(value)
        self.apply()

    # -- the handle in the viewports --------------------------------------------
    @property
    def dragging(self) -> bool:
        """True while left drags in the viewports move the plane (instead of navigating or selecting)."""
        return self._interceptor is not None

    @dragging.setter
    def dragging(self, on: bool) -> None:
        if on and self._interceptor is None:
            self._interceptor = intercept(self._on_input, priority=100)
        elif not on and self._interceptor is not None:
            self._interceptor.remove()
            self._interceptor, self._drag = None, None

    def _pixels_per_unit(self, viewport: int) -> np.ndarray:
        """The on-screen motion (pixels) of the plane's point when position grows by 1 (the whole box)."""
        lo, hi = self._box()
        k = AXES.index(self._axis)
        point, _ = self.plane()
        moved = np.array(point)
        moved[k] += hi[k] - lo[k]
        cam = _app.view.viewports[viewport].camera
        a, b = (np.array(cam.project(tuple(p))[:2]) for p in (point, moved))
        return b - a

    def _on_input(self, e) -> bool:
        if self._drag is None:
            if e.type == "mouse_press" and e.button == "left":
                self._drag = (e.viewport, e.x, e.y, self._position, self._pixels_per_unit(e.viewport))
                return True
            return False
        viewport, x0, y0, p0, per_unit = self._drag
        if e.type == "mouse_move":
            self._position = self._follow(e, x0, y0, p0, per_unit)
            self._show()  # the ring follows at once; the cells when the button is let go
            return True
        if e.type == "mouse_release":
            self._position = self._follow(e, x0, y0, p0, per_unit)
            self._drag = None
            self.apply()
            return True
        return False

    @staticmethod
    def _follow(e, x0, y0, p0, per_unit) -> float:
        length2 = float(per_unit @ per_unit)
        if length2 < 1e-12:  # the axis points at the eye: no on-screen direction to follow
            return p0
        step = float(np.array([e.x - x0, e.y - y0]) @ per_unit) / length2
        return min(1.0, max(0.0, p0 + step))

    def remove(self) -> None:
        """Ends the handle: no more drags, no ring; the cut stays (scene.plugins.volume.cut(vm, plane=None) removes it)."""
        self.dragging = False
        _app.view._v.clear_pointer()


_panel = None


def open_panel(obj=None):
    """Tools > Cut plane: a toolbox tab with the handle of obj (default: the first target volume mesh)."""
    global _panel
    scene = _app.scene
    if obj is None:
        obj = next((o for o in scene.objects if hasattr(o, "cut_plane") and o.target), None) or \
            next((o for o in scene.objects if hasattr(o, "cut_plane")), None)
    if obj is None:
        raise ValueError("no volume mesh in the scene to cut")
    if _panel is not None:
        _panel[0].remove()
        _panel[1].remove()
    handle = CutPlaneHandle(obj)
    form = [ui.Label(f"cut plane of {obj.name}", name="info"),
            ui.Choice("axis", list(AXES), on_change=lambda v: setattr(handle, "axis", v)),
            # 20 steps: a drag of the slider records at most 20 cuts (a viewport drag records one)
            ui.Slider("position", 0.0, 1.0, value=handle.position, steps=20, on_change=lambda v: setattr(handle, "position", v)),
            ui.Checkbox("flip", on_change=lambda v: setattr(handle, "flip", v)),
            ui.Checkbox("drag in the viewports", on_change=lambda v: setattr(handle, "dragging", v)),
            ui.Button("Remove cut", on_click=lambda: (handle.remove(), scene.plugins.volume.cut(obj, plane=None)))]
    panel = _app.window.add_toolbox("Cut plane", form)
    _panel = (handle, panel)
    return handle, panel
