"""The registry of device kinds and of the devices open in this process.

Kinds register with :func:`register_kind` (the built-in Python ones: serial,
evdev, replay, virtual); third parties do the same from a plug-in's
``init()`` or through the entry-point group ``openflipper.devices`` (a
class deriving from InputDevice). C++ plug-ins register theirs through
``PluginContext::add_input_device`` (the built-in one: spacenav); they are
listed here once plug-ins load (cpp_kinds.py). ``openflipper devices`` and the app's
Devices panel show :func:`listing`.
"""
from __future__ import annotations

import dataclasses
import importlib.metadata
import logging
import threading

from ._named import register
from .device import DeviceError, DeviceInfo, InputDevice, started_devices

_log = logging.getLogger("openflipper.devices")
_kinds: dict[str, type[InputDevice]] = {}
_lock = threading.Lock()
_entry_points_loaded = False


def register_kind(cls: type[InputDevice]) -> type[InputDevice]:
    """Registers a device kind (usable as a class decorator); a kind name is unique."""
    if not (isinstance(cls, type) and issubclass(cls, InputDevice)) or not cls.kind:
        raise TypeError(f"register_kind needs an InputDevice subclass with a `kind` name, got {cls!r}")
    with _lock:
        return register(_kinds, cls.kind, cls, "device kind")


def unregister_kind(kind: str) -> None:
    with _lock:
        _kinds.pop(kind, None)


def _load_entry_points() -> None:
    """Kinds from outside this package, once: C++ plug-ins' and the entry points'."""
    global _entry_points_loaded
    if _entry_points_loaded:
        return
    _entry_points_loaded = True
    from ..plugin_manager import plugins
    from .cpp_kinds import cpp_kind_classes

    plugins.ensure_loaded()
    for cls in cpp_kind_classes():
        try:
            register_kind(cls)
        except Exception as exc:  # a name a Python kind has: the first one stays
            _log.error("device kind %s of C++ plug-in %s not loaded: %s", cls.kind, cls.plugin, exc)
    try:
        eps = importlib.metadata.entry_points(group="openflipper.devices")
    except Exception as exc:
        _log.error("cannot read the openflipper.devices entry points: %s", exc)
        return
    for ep in eps:
        try:
            register_kind(ep.load())
        except Exception as exc:  # one broken distribution must not hide the others
            _log.error("device kind %s (%s) not loaded: %s", ep.name, ep.value, exc)


def kind(name: str) -> type[InputDevice]:
    if name not in _kinds:  # the built-in Python kinds need no plug-ins loaded
        _load_entry_points()
    try:
        return _kinds[name]
    except KeyError:
        raise DeviceError(f"no device kind {name!r} (known: {', '.join(sorted(_kinds))})") from None


def kinds() -> list[dict]:
    """Every registered kind: kind, description, available, reason."""
    _load_entry_points()
    out = []
    for name, cls in sorted(_kinds.items()):
        try:
            ok, reason = cls.available()
        except Exception as exc:
            ok, reason = False, f"{type(exc).__name__}: {exc}"
        out.append({"kind": name, "description": cls.description, "available": ok, "reason": reason})
    return out


def discover() -> list[DeviceInfo]:
    """The devices every available kind finds on this machine."""
    found: list[DeviceInfo] = []
    for k in kinds():
        if not k["available"]:
            continue
        try:
            found.extend(_kinds[k["kind"]].discover())
        except Exception as exc:
            _log.warning("discovering %s devices failed: %s", k["kind"], exc)
    return found


def create(kind_name: str, address: str = "", **options) -> InputDevice:
    """A device of a kind, not started yet (``open`` starts it)."""
    return kind(kind_name)(address, **options)


def open(kind_name: str, address: str = "", *, wait: float | None = None, **options) -> InputDevice:  # noqa: A001
    """Creates a device of a kind and starts its thread (see InputDevice.open)."""
    return create(kind_name, address, **options).open(wait=wait)


def open_devices() -> list[InputDevice]:
    """Devices started in this process and not closed, by name."""
    return sorted((d for d in started_devices() if d.state != "closed"), key=lambda d: d.name)


def close_all() -> None:
    for d in open_devices():
        d.close()


def listing() -> dict:
    """What ``openflipper devices`` prints: kinds, discovered devices, open devices."""
    return {"kinds": kinds(), "discovered": [dataclasses.asdict(d) for d in discover()],
            "open": [d.info() for d in open_devices()]}
