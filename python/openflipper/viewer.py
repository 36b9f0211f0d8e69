"""Viewer: an interactive view of a scene, ``scene.show()`` / ``view.show()``.

    viewer = scene.show(640, 480)        # in Jupyter: an orbit/pan/zoom canvas with controls
    viewer.tool = "lasso"                # "navigate" (default), "pick" or "lasso"
    viewer.primitive = "face"            # what pick and lasso select (scene.selectors())
    viewer.last_pick                     # the PickResult of the last click (pick tool)
    viewer.frame()                       # (h, w, 4) uint8: what the canvas shows now

The frames are rendered on the kernel side by the view's own EGL renderer
and streamed to the notebook by jupyter_rfb (``openflipper.notebook_widget``,
imported on first display). Pointer and wheel input arrive as jupyter_rfb
events (``handle_event``: ``pointer_down`` / ``pointer_move`` /
``pointer_up``, ``wheel``, ``key_down``, ``resize``), the same dicts a test
can send. Navigation is the view's own (``View.send_input``: left drag
orbits, middle or shift+left drag pans, right drag or the wheel zooms, A
frames all); picking and lasso selection go through ``scene.select``, so
they are recorded like any selection. Any scene event (an edit, an
algorithm, an undo) marks the frame stale and asks the canvas to redraw.

Without a front end (plain Python, CI) the viewer is a picture: IPython
and nbconvert show its PNG (``_repr_png_``), ``save_png(path)`` writes it.
Importing this module loads neither GL, Qt nor Jupyter.
"""
from __future__ import annotations

import os
import sys
import weakref
from typing import Callable

import numpy as np

from . import _core
from .input import InputEvent, key_code
from .png import png_bytes

TOOLS = ("navigate", "pick", "lasso")
_BUTTONS = {1: "left", 2: "right", 3: "middle"}          # jupyter_rfb's button numbers
_MODIFIERS = {"Shift": "shift", "Control": "ctrl", "Alt": "alt", "Meta": "meta"}
_CLICK_SLOP_PX = 3.0                                      # a press and release this close are a click
_LASSO_RGBA = (255, 200, 0, 255)


class Viewer:
    """An interactive view of a scene; ``scene.show()`` and ``view.show()`` make one.

    ``view`` is the View it draws (renderer, draw_mode, viewports, camera);
    ``tool`` says what a left drag does; ``selection_mode`` is "select",
    "deselect" or "toggle"; ``target`` limits picking and lasso to one object
    (None: every visible object whose type has ``primitive``).
    """

    TOOLS = TOOLS

    def __init__(self, view, *, tool: str = "navigate", primitive: str = "face"):
        self.view = view
        self.scene = view.scene
        self.tool = tool
        self.primitive = primitive
        self.selection_mode = "select"
        self.target: _core.DataObject | None = None
        self.last_pick = None
        self._pixel_ratio = 1.0
        self._press: tuple[float, float, str] | None = None   # where a button went down, and which
        self._lasso: list[tuple[float, float]] | None = None
        self._frame: np.ndarray | None = None
        self._listeners: list[Callable[[], None]] = []
        self._widget = None
        self._subscription = _subscribe_weakly(self.scene, self)
        self._finalizer = weakref.finalize(self, self.scene.unsubscribe, self._subscription)

    # -- state ----------------------------------------------------------------
    @property
    def tool(self) -> str:
        return self._tool

    @tool.setter
    def tool(self, name: str) -> None:
        if name not in TOOLS:
            raise ValueError(f"unknown tool {name!r}; one of {', '.join(TOOLS)}")
        self._tool = name

    def on_change(self, callback: Callable[[], None]) -> None:
        """Calls callback() whenever the frame went stale (the canvas's request_draw)."""
        self._listeners.append(callback)

    def invalidate(self) -> None:
        """Marks the frame stale and tells the listeners; scene events and input call it."""
        self._frame = None
        for callback in list(self._listeners):
            callback()

    @property
    def stale(self) -> bool:
        """True when the next frame() renders again."""
        return self._frame is None

    def close(self) -> None:
        """Stops following the scene's events (the canvas closes with it)."""
        if self._subscription is not None:
            self._finalizer()          # unsubscribes, once
            self._subscription = None
        if self._widget is not None:
            self._widget.close()
            self._widget = None

    # -- frames ---------------------------------------------------------------
    def frame(self) -> np.ndarray:
        """What the canvas shows: the view's snapshot (rendered again only when stale), and a lasso being drawn."""
        if self._frame is None:
            self._frame = self.view.snapshot()
        if not self._lasso:
            return self._frame
        return _draw_polyline(self._frame.copy(), self._lasso, _LASSO_RGBA)

    def snapshot(self) -> np.ndarray:
        """The view rendered now, (h, w, 4) uint8."""
        self._frame = None
        return self.frame()

    def save_png(self, path: str | os.PathLike) -> None:
        data = png_bytes(self.frame())
        tmp = f"{os.fspath(path)}.tmp{os.getpid()}"
        with open(tmp, "wb") as f:
            f.write(data)
        os.replace(tmp, path)

    # -- input (jupyter_rfb event dicts) ----------------------------------------
    def handle_event(self, event: dict) -> None:
        """Handles one jupyter_rfb event: pointer_down/move/up, double_click, wheel, key_down, resize."""
        kind = event.get("type") or event.get("event_type")
        if kind == "resize":
            self._resize(event)
            return
        r = self._pixel_ratio
        x, y = float(event.get("x", 0)) * r, float(event.get("y", 0)) * r
        modifiers = "+".join(_MODIFIERS[m] for m in event.get("modifiers", ()) if m in _MODIFIERS)
        button = _BUTTONS.get(int(event.get("button", 0)), "")
        if kind == "pointer_down":
            self._press = (x, y, button)
            if self.tool == "lasso" and button == "left":
                self._lasso = [(x, y)]
                self.invalidate_overlay()
                return
            if self.tool == "pick" and button == "left":
                return
            self._navigate("mouse_press", x, y, _panning(button, modifiers), modifiers)
        elif kind == "pointer_move":
            if self._lasso is not None:
                self._lasso.append((x, y))
                self.invalidate_overlay()
            elif self._press is not None and not (self.tool == "pick" and self._press[2] == "left"):
                self._navigate("mouse_move", x, y, _panning(self._press[2], modifiers), modifiers)
        elif kind == "pointer_up":
            press, self._press = self._press, None
            if self._lasso is not None:
                polygon, self._lasso = self._lasso + [(x, y)], None
                self._select_lasso(polygon)
            elif self.tool == "pick" and press is not None and press[2] == "left":
                if abs(x - press[0]) <= _CLICK_SLOP_PX and abs(y - press[1]) <= _CLICK_SLOP_PX:
                    self._pick(x, y)
            elif press is not None:
                self._navigate("mouse_release", x, y, _panning(press[2], modifiers), modifiers)
        elif kind == "wheel":
            steps = -float(event.get("dy", 0)) / 100.0          # browsers: 100 per notch, down is positive
            self._send(InputEvent("wheel", 0, x, y, wheel_steps=steps, source="mouse"), x, y)
        elif kind == "key_down":
            key = str(event.get("key", ""))
            try:
                code = key_code({"ArrowLeft": "left", "ArrowRight": "right", "ArrowUp": "up", "ArrowDown": "down"}.get(key, key))
            except ValueError:
                return
            self._send(InputEvent("key_press", 0, x, y, key=code, source="keyboard"), x, y)

    def invalidate_overlay(self) -> None:
        """The lasso outline changed: the rendered image stays, the canvas redraws."""
        for callback in list(self._listeners):
            callback()

    def _resize(self, event: dict) -> None:
        ratio = float(event.get("ratio", event.get("pixel_ratio", 1.0)) or 1.0)
        w, h = round(float(event["width"]) * ratio), round(float(event["height"]) * ratio)
        self._pixel_ratio = ratio
        if w > 0 and h > 0 and (w, h) != (self.view.width, self.view.height):
            self.view.resize(w, h)
            self.invalidate()

    def _navigate(self, kind: str, x: float, y: float, button: str, modifiers: str) -> None:
        self._send(InputEvent(kind, 0, x, y, button=button, modifiers=modifiers, source="mouse"), x, y)

    def _send(self, event: InputEvent, x: float, y: float) -> None:
        at = self.view.viewport_at(x, y)
        if at is None:
            return
        vp, event.x, event.y = at
        event.viewport = vp.index
        self.view.send_input(event)
        self.invalidate()   # the camera moved (cameras are views, not scene state: no event says so)

    def _candidates(self, metaphor: str) -> list[_core.DataObject]:
        objects = [self.target] if self.target is not None else [o for o in self.scene.objects if o.visible]
        offered = self.scene.selectors()
        return [o for o in objects if metaphor in offered.get(o.type_name, {}).get(self.primitive, ())]

    def _pick(self, x: float, y: float) -> None:
        self.last_pick = hit = self.view.pick(x, y)
        if hit is not None and hit.object in self._candidates("toggle"):
            self.view.select(hit.object, "toggle", self.primitive, point=(x, y), mode=self.selection_mode)
        self.invalidate()

    def _select_lasso(self, polygon: list[tuple[float, float]]) -> None:
        p = np.asarray(polygon)
        area = 0.5 * abs(np.dot(p[:, 0], np.roll(p[:, 1], -1)) - np.dot(p[:, 1], np.roll(p[:, 0], -1)))
        if area > 0:   # a click or a straight stroke encloses nothing: no selection, no command
            for obj in self._candidates("surface_lasso"):
                self.view.select(obj, "surface_lasso", self.primitive, polygon=polygon, mode=self.selection_mode)
        self.invalidate()

    # -- display ----------------------------------------------------------------
    @property
    def widget(self):
        """The notebook canvas and its controls (jupyter_rfb + ipywidgets), made on first use."""
        if self._widget is None:
            from .notebook_widget import ViewerWidget

            self._widget = ViewerWidget(self)
        return self._widget

    def _repr_png_(self) -> bytes:
        return png_bytes(self.frame())

    def _repr_mimebundle_(self, include=None, exclude=None):
        """In a Jupyter kernel: the interactive canvas, with the PNG for static renderings; elsewhere the PNG."""
        png = self._repr_png_()
        data = {"image/png": png, "text/plain": repr(self)}
        if _in_kernel():
            try:
                bundle = self.widget.box._repr_mimebundle_(include=include, exclude=exclude)
            except ImportError:     # jupyter_rfb not installed: the picture only
                return data
            widget_data = bundle[0] if isinstance(bundle, tuple) else bundle
            data.update(widget_data or {})
        return data

    def __repr__(self) -> str:
        return (f"<openflipper.Viewer {self.view.width}x{self.view.height} {self.view.layout} tool={self.tool!r} "
                f"primitive={self.primitive!r} renderer={self.view.renderer!r} draw_mode={self.view.draw_mode!r}>")


def _panning(button: str, modifiers: str) -> str:
    return "middle" if button == "left" and "shift" in modifiers else button


def _in_kernel() -> bool:
    shell = sys.modules.get("IPython")
    ip = getattr(shell, "get_ipython", lambda: None)() if shell is not None else None
    return ip is not None and getattr(ip, "kernel", None) is not None


def _subscribe_weakly(scene, viewer: Viewer) -> int:
    """Subscribes to every scene event without keeping the viewer alive (the scene outlives a notebook cell)."""
    ref = weakref.ref(viewer)

    def on_event(_event) -> None:
        v = ref()
        if v is not None:
            v.invalidate()

    return scene.subscribe("*", on_event)


def _draw_polyline(img: np.ndarray, points: list[tuple[float, float]], rgba) -> np.ndarray:
    """Draws the open polyline through points (window pixels) onto img, two pixels wide."""
    h, w = img.shape[:2]
    p = np.asarray(points, dtype=np.float64)
    if len(p) == 1:
        p = np.vstack([p, p])
    for a, b in zip(p[:-1], p[1:]):
        n = int(max(abs(b - a).max(), 1)) * 2 + 1
        t = np.linspace(0.0, 1.0, n)[:, None]
        q = a + (b - a) * t
        for dx, dy in ((0, 0), (1, 0), (0, 1), (1, 1)):
            xs, ys = (q[:, 0] - 0.5 + dx).astype(int), (q[:, 1] - 0.5 + dy).astype(int)
            inside = (xs >= 0) & (xs < w) & (ys >= 0) & (ys < h)
            img[ys[inside], xs[inside]] = rgba
    return img
