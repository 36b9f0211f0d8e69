"""Input events for views and the interceptor chain.

Mouse, wheel and key input reaches a view from a person (the app's
viewports), a script (``view.send_input``) or a device mapped to mouse and
keys (``of.devices.MouseButton`` ...). Before the view handles it
(navigation, the app's selection tools), every interceptor sees it, highest
priority first, and may consume it by returning True::

    @of.input.intercept(priority=10)
    def clicks(event):                     # an of.input.InputEvent
        if event.type == "mouse_press" and event.button == "right":
            print("right click at", event.x, event.y, "from", event.source)
            return True                    # the view never sees it
        return False

    clicks.remove()

Interceptors are process-wide (a plug-in registers once and sees every
view's input, headless and in the app) and run on the thread that delivers
the input.
"""
from __future__ import annotations

from typing import Callable

from ._core import InputEvent, add_input_interceptor, input_interceptor_count, offer_input, remove_input_interceptor

__all__ = ["InputEvent", "Interceptor", "intercept", "key_code", "offer_input", "input_interceptor_count"]

_NAMED_KEYS = {"left": 0x01000012, "up": 0x01000013, "right": 0x01000014, "down": 0x01000015, "escape": 0x01000000,
               "tab": 0x01000001, "backspace": 0x01000003, "return": 0x01000004, "enter": 0x01000005,
               "delete": 0x01000007, "home": 0x01000010, "end": 0x01000011, "pageup": 0x01000016,
               "pagedown": 0x01000017, "space": 0x20, "+": 0x2B, "-": 0x2D, "=": 0x3D}


def key_code(name: str) -> int:
    """A key's code (Qt::Key values): 'A', '7', 'Left', 'Space', '+', 'F5' ..."""
    n = str(name)
    if len(n) == 1 and (n.isalnum() or n in "+-="):
        return ord(n.upper())
    low = n.lower()
    if low in _NAMED_KEYS:
        return _NAMED_KEYS[low]
    if low.startswith("f") and low[1:].isdigit() and 1 <= int(low[1:]) <= 35:
        return 0x01000030 + int(low[1:]) - 1
    raise ValueError(f"unknown key {name!r}: a letter, a digit, F1..F35 or one of {', '.join(sorted(_NAMED_KEYS))}")


class Interceptor:
    """A registered interceptor; ``remove()`` unregisters it. Calling it calls the function."""

    def __init__(self, fn: Callable[[InputEvent], bool], priority: int = 0):
        self.fn, self.priority = fn, priority
        self._id = add_input_interceptor(lambda e: bool(fn(e)), priority)

    def __call__(self, event: InputEvent) -> bool:
        return bool(self.fn(event))

    def remove(self) -> None:
        if self._id:
            remove_input_interceptor(self._id)
            self._id = 0

    def __enter__(self) -> "Interceptor":
        return self

    def __exit__(self, *exc) -> None:
        self.remove()


def intercept(fn: Callable[[InputEvent], bool] | None = None, *, priority: int = 0):
    """Registers fn(event) -> True to consume; usable as a decorator (with or without priority)."""
    if fn is None:
        return lambda f: Interceptor(f, priority)
    return Interceptor(fn, priority)
