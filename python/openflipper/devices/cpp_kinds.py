"""Device kinds written in C++: a plug-in registers an ``of::InputDeviceKind``
(cpp/core/input_device.h) and each becomes an :class:`InputDevice` subclass
here, whose hooks call the C++ driver on the device thread. Filters,
reconnects, recording, the registry and the event bus are the same for C++
and Python kinds; only connect, read and disconnect differ."""
from __future__ import annotations

import inspect
from typing import ClassVar

from .. import _core
from .device import DeviceInfo, DeviceLost, DeviceUnavailable, InputDevice
from .events import DeviceEvent

_BASE_OPTIONS = frozenset(p for p in inspect.signature(InputDevice.__init__).parameters if p not in ("self", "address"))


class CppInputDevice(InputDevice):
    """Base of the classes made for C++ kinds. Keyword arguments that InputDevice does
    not take are the kind's own options (checked by the driver when it is created);
    what the driver reports about itself is ``properties`` (also as attributes)."""

    plugin: ClassVar[str] = ""

    def __init__(self, address: str = "", **options):
        base = {k: options.pop(k) for k in list(options) if k in _BASE_OPTIONS}
        super().__init__(address, **base)
        self._driver = _core.create_device_driver(self.kind, self.address, self.name, options)

    @classmethod
    def available(cls) -> tuple[bool, str]:
        reason = _core.device_kind_unavailable_reason(cls.kind)
        return (not reason, reason)

    @classmethod
    def discover(cls) -> list[DeviceInfo]:
        return [DeviceInfo(cls.kind, a, n, d) for a, n, d in _core.device_kind_discover(cls.kind)]

    @property
    def properties(self) -> dict:
        return self._driver.properties

    def __getattr__(self, name: str):
        if name.startswith("_"):
            raise AttributeError(name)
        props = self.__dict__.get("_driver")
        props = props.properties if props is not None else {}
        if name in props:
            return props[name]
        raise AttributeError(f"{type(self).__name__!r} has no attribute {name!r}")

    def connect(self) -> None:
        try:
            self._driver.connect()
        except _core.DeviceUnavailableError as exc:
            raise DeviceUnavailable(str(exc)) from None

    def read(self, timeout: float) -> list[DeviceEvent]:
        try:
            return self._driver.read(timeout)
        except _core.DeviceLostError as exc:
            raise DeviceLost(str(exc)) from None

    def disconnect(self) -> None:
        self._driver.disconnect()


def cpp_kind_classes() -> list[type[CppInputDevice]]:
    """A class for each kind the loaded C++ plug-ins registered."""
    return [type(_class_name(k["kind"]), (CppInputDevice,),
                 {"kind": k["kind"], "description": k["description"], "plugin": k["plugin"],
                  "__doc__": f"{k['description']} (C++ plug-in {k['plugin']})", "__module__": __name__})
            for k in _core.device_kinds()]


def _class_name(kind: str) -> str:
    return "".join(part.capitalize() for part in kind.replace("-", "_").split("_")) + "Device"
