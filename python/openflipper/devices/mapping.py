"""Mapping: which device events drive which actions in a view, saved in a file.

    m = of.devices.Mapping()
    m.add_device("serial", "/dev/ttyUSB0", name="tracker", filters=[of.devices.Smooth(0.03)])
    m.bind(of.devices.HeadTracking(screen=of.devices.Screen.from_size(0.52, 0.32)), device="tracker", id=0)
    m.bind(of.devices.MouseButton("left"), device="pad", kind="button", id=304)
    m.save("devices.json")
    m = of.devices.Mapping.load("devices.json")
    m.open_devices(scene); m.attach(view)          # events now move the view
    ...; scene.process_events()                     # (the app's event loop does this by itself)

A binding matches a device by name (``*`` and ``?`` patterns), an event kind
(default: every kind its action takes) and an id (default: any). The file is
JSON: {"format": "openflipper-device-mapping", "version": 1, "devices": [...],
"bindings": [{"device", "kind", "id", "action", <the action's parameters>}]}.
"""
from __future__ import annotations

import fnmatch
import json
import os
import time
from dataclasses import dataclass, field
from pathlib import Path

from .._core import FileFormatError
from .action import Action, action_from_dict
from .device import InputDevice
from .events import EVENT_NAME, KINDS, DeviceEvent
from .registry import create

FORMAT = "openflipper-device-mapping"


@dataclass
class Binding:
    action: Action
    device: str = "*"
    kind: str | None = None
    id: int | None = None

    def __post_init__(self) -> None:
        if self.kind is not None and self.kind not in self.action.kinds:
            raise ValueError(f"action {self.action.name!r} takes {', '.join(self.action.kinds)} events, not {self.kind!r}")

    def matches(self, e: DeviceEvent) -> bool:
        return (e.kind == self.kind if self.kind is not None else e.kind in self.action.kinds) and \
            (self.id is None or e.id == self.id) and fnmatch.fnmatchcase(e.device, self.device)

    def to_dict(self) -> dict:
        return {"device": self.device, "kind": self.kind, "id": self.id, **self.action.to_dict()}

    @classmethod
    def from_dict(cls, d: dict) -> "Binding":
        d = dict(d)
        device, kind, ident = d.pop("device", "*"), d.pop("kind", None), d.pop("id", None)
        if kind is not None and kind not in KINDS:
            raise ValueError(f"binding kind {kind!r} is not one of {', '.join(KINDS)}")
        return cls(action_from_dict(d), str(device), kind, None if ident is None else int(ident))


@dataclass
class DeviceSpec:
    """A device the mapping opens: kind, address, name, filters and the kind's options."""

    kind: str
    address: str = ""
    name: str = ""
    filters: list = field(default_factory=list)
    options: dict = field(default_factory=dict)

    def create(self) -> InputDevice:
        return create(self.kind, self.address, name=self.name, filters=self.filters, **self.options)

    def to_dict(self) -> dict:
        return {"kind": self.kind, "address": self.address, "name": self.name,
                "filters": [f if isinstance(f, dict) else f.to_dict() for f in self.filters], "options": self.options}


class Mapping:
    """Bindings of device events to actions, and the devices to open."""

    def __init__(self, bindings=(), devices=()):
        self.bindings: list[Binding] = list(bindings)
        self.devices: list[DeviceSpec] = list(devices)
        self.view = None
        self._subscription = None
        self._open: list[InputDevice] = []
        self._clock: tuple[float, float] | None = None  # (device time, host time) of the latest event

    # -- building -----------------------------------------------------------
    def bind(self, action: Action, device: str = "*", kind: str | None = None, id: int | None = None) -> Binding:  # noqa: A002
        b = Binding(action, device, kind, id)
        self.bindings.append(b)
        if self.view is not None:
            action.attach(self.view)
        return b

    def unbind(self, binding: Binding) -> None:
        self.bindings.remove(binding)
        if self.view is not None:
            binding.action.detach()

    def add_device(self, kind: str, address: str = "", name: str = "", filters=(), **options) -> DeviceSpec:
        spec = DeviceSpec(kind, address, name, list(filters), options)
        self.devices.append(spec)
        return spec

    # -- running ------------------------------------------------------------
    def attach(self, view) -> "Mapping":
        """Drives `view` from the DeviceEvents on its scene's event bus."""
        if self.view is not None:
            raise RuntimeError("this mapping is attached already; detach() it first (or copy it: Mapping.from_dict(m.to_dict()))")
        self.view = view
        for b in self.bindings:
            b.action.attach(view)
        self._subscription = view.scene.subscribe(EVENT_NAME, self._on_event)
        return self

    def detach(self) -> None:
        if self.view is None:
            return
        self.view.scene.unsubscribe(self._subscription)
        for b in self.bindings:
            b.action.detach()
        self.view, self._subscription, self._clock = None, None, None

    def _on_event(self, d: dict) -> None:
        e = d.get("payload")
        if isinstance(e, DeviceEvent):
            self.handle(e)

    def handle(self, e: DeviceEvent) -> int:
        """Runs the actions whose bindings match; returns how many ran."""
        self._clock = (e.time, e.received or time.monotonic())
        n = 0
        for b in self.bindings:
            if b.matches(e):
                b.action.handle(e)
                n += 1
        return n

    def tick(self, device_time: float | None = None) -> None:
        """Advances speed-controlled actions (a stick held still sends nothing): to device_time,
        or to now on the clock of the latest event."""
        if device_time is None:
            if self._clock is None:
                return
            device_time = self._clock[0] + time.monotonic() - self._clock[1]
        for b in self.bindings:
            b.action.tick(device_time)

    def open_devices(self, scene=None) -> list[InputDevice]:
        """Starts the listed devices, attached to scene (default: the attached view's)."""
        scene = scene if scene is not None else (self.view.scene if self.view is not None else None)
        for spec in self.devices:
            dev = spec.create()
            if scene is not None:
                dev.attach(scene)
            self._open.append(dev.open())
        return list(self._open)

    def close_devices(self) -> None:
        for dev in self._open:
            dev.close()
        self._open.clear()

    def __enter__(self) -> "Mapping":
        return self

    def __exit__(self, *exc) -> None:
        self.detach()
        self.close_devices()

    # -- the file -----------------------------------------------------------
    def to_dict(self) -> dict:
        return {"format": FORMAT, "version": 1, "devices": [s.to_dict() for s in self.devices],
                "bindings": [b.to_dict() for b in self.bindings]}

    @classmethod
    def from_dict(cls, d: dict, source: str = "mapping") -> "Mapping":
        if not isinstance(d, dict) or d.get("format") != FORMAT:
            raise FileFormatError(f"{source}: not a device mapping (needs \"format\": \"{FORMAT}\")")
        if d.get("version") != 1:
            raise FileFormatError(f"{source}: device mapping version {d.get('version')!r} is not supported (1 is)")
        devices, bindings = [], []
        for i, s in enumerate(d.get("devices", [])):
            try:
                devices.append(DeviceSpec(str(s["kind"]), str(s.get("address", "")), str(s.get("name", "")),
                                          list(s.get("filters", [])), dict(s.get("options", {}))))
            except (KeyError, TypeError, ValueError, AttributeError) as exc:
                raise FileFormatError(f"{source}: devices[{i}]: {exc}") from None
        for i, b in enumerate(d.get("bindings", [])):
            try:
                bindings.append(Binding.from_dict(b))
            except (KeyError, TypeError, ValueError, AttributeError) as exc:
                raise FileFormatError(f"{source}: bindings[{i}]: {exc}") from None
        return cls(bindings, devices)

    def save(self, path: str | os.PathLike) -> Path:
        """Writes the mapping as JSON (atomically: temporary file + rename)."""
        path = Path(path)
        part = path.with_name(path.name + ".part")
        part.write_text(json.dumps(self.to_dict(), indent=2) + "\n", encoding="utf-8")
        os.replace(part, path)
        return path

    @classmethod
    def load(cls, path: str | os.PathLike) -> "Mapping":
        path = os.fspath(path)
        try:
            with open(path, encoding="utf-8") as f:
                d = json.load(f)
        except (json.JSONDecodeError, UnicodeDecodeError) as exc:
            raise FileFormatError(f"{path}: not a device mapping (not JSON: {exc})") from None
        return cls.from_dict(d, path)

    def __repr__(self) -> str:
        return f"<Mapping {len(self.bindings)} bindings, {len(self.devices)} devices{' attached' if self.view else ''}>"
