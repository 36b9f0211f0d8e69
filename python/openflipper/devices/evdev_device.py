"""Joysticks, gamepads and the Wiimote (kind "evdev"), through python-evdev.

The address is an event device (``/dev/input/event5``, ``/dev/input/by-id/...``),
``name:<device name>`` (found again after it is unplugged and plugged back,
whatever event number it gets) or ``evemu:<file>``, a recording made by
``evemu-record`` that is played back through the same conversion at its
original timing. Keys and buttons become "button" events (id: the key code,
e.g. 304 = BTN_SOUTH; autorepeats are skipped), absolute axes "axis" events
(id: the axis code, e.g. 0 = ABS_X), mapped from the axis's [min, max] to
[-1, 1], with the device's own flat zone around the center set to 0.

The Wiimote (kernel driver hid-wiimote) shows up as several event devices:
"Nintendo Wii Remote" (buttons), "Nintendo Wii Remote Accelerometer"
(ABS_RX/RY/RZ tilt), "Nintendo Wii Remote IR" (the IR camera's points as
ABS_HAT0X..HAT3Y); open each one you need by name.
"""
from __future__ import annotations

import os
import re
import select
import time
from dataclasses import dataclass

from .._core import FileFormatError
from .device import DeviceInfo, DeviceLost, DeviceUnavailable, InputDevice
from .events import DeviceEvent
from .registry import register_kind

try:
    import evdev
except ImportError:
    evdev = None

EV_SYN, EV_KEY, EV_ABS = 0x00, 0x01, 0x03


@dataclass(frozen=True)
class AxisRange:
    min: int
    max: int
    flat: int = 0

    def normalize(self, value: int) -> float:
        if self.max <= self.min:
            return 0.0
        center = 0.5 * (self.min + self.max)
        if abs(value - center) <= self.flat:
            return 0.0
        return max(-1.0, min(1.0, 2.0 * (value - self.min) / (self.max - self.min) - 1.0))


def convert(ev_type: int, code: int, value: int, t: float, axes: dict[int, AxisRange], device: str) -> DeviceEvent | None:
    """One kernel input event -> DeviceEvent (None for what has no meaning here: SYN, autorepeat, ...)."""
    if ev_type == EV_KEY and value in (0, 1):
        return DeviceEvent("button", t, device, code, value=float(value))
    if ev_type == EV_ABS:
        rng = axes.get(code)
        return DeviceEvent("axis", t, device, code, value=rng.normalize(value) if rng else float(value))
    return None


_EVEMU_A = re.compile(r"^A:\s+([0-9a-fA-F]+)\s+(-?\d+)\s+(-?\d+)\s+(-?\d+)\s+(-?\d+)(?:\s+(-?\d+))?")
_EVEMU_E = re.compile(r"^E:\s+(\d+)\.(\d+)\s+([0-9a-fA-F]+)\s+([0-9a-fA-F]+)\s+(-?\d+)")


def read_evemu(path: str) -> tuple[str, dict[int, AxisRange], list[tuple[float, int, int, int]]]:
    """An evemu-record file: (device name, axis ranges, [(time, type, code, value)]).
    Lines that are neither skipped nor understood are counted in the error; FileFormatError
    when the file has no device name or no event."""
    name, axes, events = "", {}, []
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            for line in f:
                if line.startswith("N:"):
                    name = line[2:].strip()
                elif line.startswith("A:"):
                    m = _EVEMU_A.match(line)
                    if m:
                        axes[int(m.group(1), 16)] = AxisRange(int(m.group(2)), int(m.group(3)), int(m.group(5)))
                elif line.startswith("E:"):
                    m = _EVEMU_E.match(line)
                    if m:
                        sec, usec = int(m.group(1)), int(m.group(2).ljust(6, "0")[:6])
                        events.append((sec + usec * 1e-6, int(m.group(3), 16), int(m.group(4), 16), int(m.group(5))))
    except OSError as exc:
        raise DeviceUnavailable(f"{path}: {exc}") from None
    if not name or not events:
        raise FileFormatError(f"{path}: not an evemu recording (needs an 'N:' device name and 'E:' event lines)")
    return name, axes, events


def _find_by_name(name: str) -> str | None:
    for path in evdev.list_devices():
        try:
            d = evdev.InputDevice(path)
        except OSError:
            continue
        try:
            if d.name == name:
                return path
        finally:
            d.close()
    return None


@register_kind
class EvdevDevice(InputDevice):
    """A Linux event device: joystick, gamepad, Wiimote (hid-wiimote) ... (or an evemu recording)."""

    kind = "evdev"
    description = "joysticks, gamepads, the Wiimote (hid-wiimote) through python-evdev; evemu recordings"

    def __init__(self, address: str = "", **kwargs):
        super().__init__(address, **kwargs)
        self._dev = None
        self.axes: dict[int, AxisRange] = {}
        self.device_name = ""
        self._replay: list[tuple[float, int, int, int]] | None = None
        self._next, self._t0 = 0, 0.0
        self.finished = False

    @classmethod
    def available(cls) -> tuple[bool, str]:
        return (evdev is not None, "" if evdev is not None else "python-evdev is not installed (pip install evdev)")

    @classmethod
    def discover(cls) -> list[DeviceInfo]:
        out = []
        for path in evdev.list_devices():
            try:
                d = evdev.InputDevice(path)
            except OSError:
                continue
            caps = d.capabilities()
            if EV_ABS in caps or EV_KEY in caps:
                out.append(DeviceInfo(cls.kind, f"name:{d.name}", d.name, path))
            d.close()
        return out

    def connect(self) -> None:
        self.finished = False
        if self.address.startswith("evemu:"):
            self.device_name, self.axes, self._replay = read_evemu(self.address[len("evemu:"):])
            self._next, self._t0 = 0, time.monotonic()
            return
        path = self.address
        if path.startswith("name:"):
            path = _find_by_name(path[len("name:"):])
            if path is None:
                raise DeviceUnavailable(f"{self.name}: no input device named {self.address[5:]!r}")
        try:
            self._dev = evdev.InputDevice(path)
        except OSError as exc:
            raise DeviceUnavailable(f"{self.name}: {exc}") from None
        self.device_name = self._dev.name
        self.axes = {code: AxisRange(info.min, info.max, info.flat)
                     for code, info in self._dev.capabilities(absinfo=True).get(EV_ABS, [])}

    def disconnect(self) -> None:
        dev, self._dev = self._dev, None
        if dev is not None:
            try:
                dev.close()
            except OSError:
                pass

    def read(self, timeout: float) -> list[DeviceEvent]:
        if self._replay is not None:
            return self._read_replay(timeout)
        ready, _, _ = select.select([self._dev.fd], [], [], timeout)
        if not ready:
            return []
        try:
            raw = list(self._dev.read())
        except BlockingIOError:
            return []
        except OSError as exc:  # ENODEV: unplugged
            raise DeviceLost(f"{self.name}: {os.strerror(exc.errno) if exc.errno else exc}") from None
        return self._convert((ev.timestamp(), ev.type, ev.code, ev.value) for ev in raw)

    def _convert(self, raw) -> list[DeviceEvent]:
        out = []
        for t, ev_type, code, value in raw:
            e = convert(ev_type, code, value, t, self.axes, self.name)
            if e is not None:
                out.append(e)
            elif ev_type not in (EV_SYN, EV_KEY):  # key autorepeats are expected, the rest is counted
                self.count("other")
        return out

    def _read_replay(self, timeout: float) -> list[DeviceEvent]:
        rec = self._replay
        if self._next >= len(rec):
            self.finished = True
            self._stop.wait(timeout)
            return []
        start = rec[0][0]
        due = self._t0 + rec[self._next][0] - start
        now = time.monotonic()
        if due > now:
            self._stop.wait(min(timeout, due - now))
            now = time.monotonic()
        batch = []
        while self._next < len(rec) and self._t0 + rec[self._next][0] - start <= now:
            batch.append(rec[self._next])
            self._next += 1
        return self._convert(batch)
