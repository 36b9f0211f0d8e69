"""Action: what a device event does in a view (the right-hand side of a binding).

An action accepts some event kinds, is attached to one view (a headless
``of.View`` or an app view), handles the events its binding lets through on
the thread that delivers the scene's events (``scene.process_events()``, the
app's event loop), and may advance on ``tick`` (speed control while a stick
is held). Its parameters are plain values, so a mapping file can hold it:
``to_dict()`` and ``action_from_dict``. A third party registers its own
with :func:`register_action`.
"""
from __future__ import annotations

import inspect
from typing import ClassVar

from ._named import build, register
from .events import DeviceEvent

ACTIONS: dict[str, type["Action"]] = {}


class Action:
    name: ClassVar[str] = ""
    kinds: ClassVar[tuple[str, ...]] = ()  # event kinds it handles

    view = None

    def attach(self, view) -> None:
        """Called once when the mapping is attached to a view."""
        self.view = view

    def detach(self) -> None:
        """Called when the mapping is detached (e.g. log final object transforms)."""
        self.view = None

    def handle(self, event: DeviceEvent) -> None:
        raise NotImplementedError

    def tick(self, device_time: float) -> None:
        """Advances time-based state to device_time (seconds on the devices' clock)."""

    def params(self) -> dict:
        """The constructor's parameters with their current values (for the mapping file)."""
        out = {}
        for p in list(inspect.signature(type(self).__init__).parameters)[1:]:
            v = getattr(self, p)
            out[p] = v.tolist() if hasattr(v, "tolist") else (list(v) if isinstance(v, tuple) else v)
        return out

    def to_dict(self) -> dict:
        return {"action": self.name, **self.params()}

    def __repr__(self) -> str:
        args = ", ".join(f"{k}={v!r}" for k, v in self.params().items())
        return f"{type(self).__name__}({args})"


def register_action(cls: type[Action]) -> type[Action]:
    """Registers an action class by its ``name`` (a class decorator)."""
    if not cls.name:
        raise TypeError(f"{cls.__name__} needs a `name`")
    return register(ACTIONS, cls.name, cls, "action")


def action_from_dict(d: dict) -> Action:
    """An action from its ``to_dict()`` form; ValueError names the valid actions or the bad parameter."""
    return build(ACTIONS, d, "action", "action")
