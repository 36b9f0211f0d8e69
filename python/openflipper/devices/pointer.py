"""Devices mapped to mouse and keys: synthetic input events in a view.

The events go through ``view.send_input``, so interceptors, navigation and
(in the app) the selection tools see them exactly as they see a mouse's;
their ``source`` is "device:<name>". Each viewport has one pointer, shared by
the bindings on it: a MouseMove moves it, a MouseButton clicks where it is.
"""
from __future__ import annotations

import weakref

from .. import _core
from ..input import key_code
from ._math import yaw_pitch_deg
from .action import Action, register_action
from .events import DeviceEvent

_pointers: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()


class Pointer:
    """The synthetic cursor of one viewport: its pixels (top-left origin), held buttons."""

    def __init__(self, width: float, height: float):
        self.x, self.y = width / 2.0, height / 2.0
        self.buttons: set[str] = set()


def view_pointer(view, viewport: int = 0) -> Pointer:
    """A viewport's synthetic pointer (created at its center)."""
    per_view = _pointers.setdefault(view, {})
    p = per_view.get(viewport)
    if p is None:
        vp = view.viewports[viewport]
        p = per_view[viewport] = Pointer(vp.width, vp.height)
    return p


def _send(view, e: DeviceEvent, type_: str, viewport: int, **kw) -> None:
    p = view_pointer(view, viewport)
    view.send_input(_core.InputEvent(type_, viewport, p.x, p.y, source=f"device:{e.device}", **kw))


@register_action
class MouseMove(Action):
    """Moves the pointer. Poses: where the sensor points, px_per_degree of yaw (left) and
    pitch (up) from the first pose, starting at `start` (default: the pointer's place).
    Axes: axis_x / axis_y in [-1, 1] span the viewport (absolute, like a touch pad)."""

    name = "mouse_move"
    kinds = ("pose", "axis")

    def __init__(self, px_per_degree: float = 20.0, start=None, axis_x: int = 0, axis_y: int = 1, viewport: int = 0):
        self.px_per_degree = float(px_per_degree)
        self.start = None if start is None else tuple(float(v) for v in start)
        self.axis_x, self.axis_y, self.viewport = int(axis_x), int(axis_y), int(viewport)
        self._origin = None

    def handle(self, e: DeviceEvent) -> None:
        p = view_pointer(self.view, self.viewport)
        vp = self.view.viewports[self.viewport]
        w, h = vp.width, vp.height
        if e.kind == "pose":
            yaw, pitch = yaw_pitch_deg(e.orientation)
            if self._origin is None:
                x0, y0 = self.start if self.start is not None else (p.x, p.y)
                self._origin = (yaw, pitch, x0, y0)
            yaw0, pitch0, x0, y0 = self._origin
            x, y = x0 - self.px_per_degree * (yaw - yaw0), y0 - self.px_per_degree * (pitch - pitch0)
        elif e.id == self.axis_x:
            x, y = (e.value + 1) * 0.5 * w, p.y
        elif e.id == self.axis_y:
            x, y = p.x, (e.value + 1) * 0.5 * h
        else:
            return
        x, y = min(max(x, 0.0), w - 1.0), min(max(y, 0.0), h - 1.0)
        if (x, y) != (p.x, p.y):
            p.x, p.y = x, y
            _send(self.view, e, "mouse_move", self.viewport)

    def detach(self) -> None:
        self._origin = None
        super().detach()


@register_action
class MouseButton(Action):
    """A device button presses and releases a mouse button where the pointer is."""

    name = "mouse_button"
    kinds = ("button",)

    def __init__(self, button: str = "left", modifiers: str = "", viewport: int = 0):
        if button not in ("left", "middle", "right"):
            raise ValueError(f"mouse_button: button must be left, middle or right, got {button!r}")
        self.button, self.modifiers, self.viewport = button, str(modifiers), int(viewport)

    def handle(self, e: DeviceEvent) -> None:
        p = view_pointer(self.view, self.viewport)
        if e.pressed and self.button not in p.buttons:
            p.buttons.add(self.button)
            _send(self.view, e, "mouse_press", self.viewport, button=self.button, modifiers=self.modifiers)
        elif not e.pressed and self.button in p.buttons:
            p.buttons.discard(self.button)
            _send(self.view, e, "mouse_release", self.viewport, button=self.button, modifiers=self.modifiers)


@register_action
class KeyAction(Action):
    """A device button presses and releases a key ('A', 'Left', '+', 'F5', ...)."""

    name = "key"
    kinds = ("button",)

    def __init__(self, key: str = "A", modifiers: str = "", viewport: int = 0):
        self._code = key_code(key)
        self.key, self.modifiers, self.viewport = str(key), str(modifiers), int(viewport)

    def handle(self, e: DeviceEvent) -> None:
        _send(self.view, e, "key_press" if e.pressed else "key_release", self.viewport, key=self._code,
              modifiers=self.modifiers)


@register_action
class WheelAction(Action):
    """A button press turns the wheel by `steps` (positive: away from the user, zoom in)."""

    name = "wheel"
    kinds = ("button",)

    def __init__(self, steps: float = 1.0, viewport: int = 0):
        self.steps, self.viewport = float(steps), int(viewport)

    def handle(self, e: DeviceEvent) -> None:
        if e.pressed:
            _send(self.view, e, "wheel", self.viewport, wheel_steps=self.steps)
