"""Recording and replaying a device's stream.

A recording is JSON Lines: a header, then one event per line with ``at``,
its arrival in seconds after the recording started::

    {"format": "openflipper-device-recording", "version": 1, "device": "tracker", "kind": "serial"}
    {"at": 0.0, "kind": "pose", "time": 12.5, "device": "tracker", "id": 0, "position": [...], "orientation": [...]}

``ReplayDevice`` (kind "replay") plays one back at its original timing
(``speed`` scales it; 0 plays as fast as it can), as a device like any
other, so mappings and actions run on recorded streams exactly as live.
"""
from __future__ import annotations

import json
import logging
import os
import threading
import time
from pathlib import Path

from .._core import FileFormatError
from .device import DeviceUnavailable, InputDevice
from .events import DeviceEvent
from .registry import register_kind
from .stream_recorder import FORMAT, Recorder

_log = logging.getLogger("openflipper.devices")


def record(device: InputDevice, path: str | os.PathLike) -> Recorder:
    """Starts recording a device's (filtered) events to path."""
    return Recorder(device, path)


def write_recording(path: str | os.PathLike, events: list[tuple[float, DeviceEvent]], device: str = "", kind: str = "") -> Path:
    """Writes (at, event) pairs as a recording (atomically)."""
    path = Path(path)
    part = path.with_name(path.name + ".part")
    with open(part, "w", encoding="utf-8") as f:
        f.write(json.dumps({"format": FORMAT, "version": 1, "device": device, "kind": kind}) + "\n")
        for at, e in events:
            f.write(json.dumps({"at": float(at), **e.to_dict()}) + "\n")
    os.replace(part, path)
    return path


def read_recording(path: str | os.PathLike) -> tuple[dict, list[tuple[float, DeviceEvent]]]:
    """(header, [(at, event), ...]). A line that is not an event is skipped with a
    warning naming it; a file that is no recording raises FileFormatError."""
    path = os.fspath(path)
    try:
        with open(path, encoding="utf-8") as f:
            lines = f.read().splitlines()
    except UnicodeDecodeError as exc:
        raise FileFormatError(f"{path}: not a device recording (not UTF-8 text: {exc})") from None
    try:
        header = json.loads(lines[0]) if lines else None
    except json.JSONDecodeError:
        header = None
    if not isinstance(header, dict) or header.get("format") != FORMAT:
        raise FileFormatError(f"{path}: not a device recording (line 1 must be a header with format {FORMAT!r})")
    if header.get("version") != 1:
        raise FileFormatError(f"{path}: device recording version {header.get('version')!r} is not supported (1 is)")
    events, last, skipped = [], 0.0, 0
    for number, line in enumerate(lines[1:], 2):
        if not line.strip():
            continue
        try:
            d = json.loads(line)
            at = float(d.pop("at"))
            if not at >= last:
                raise ValueError(f"'at' goes back in time ({at} after {last})")
            events.append((at, DeviceEvent.from_dict(d)))
            last = at
        except (json.JSONDecodeError, KeyError, TypeError, ValueError, AttributeError) as exc:
            skipped += 1
            if skipped <= 5:
                _log.warning("%s:%d: skipped (%s)", path, number, exc)
    if skipped > 5:
        _log.warning("%s: %d lines skipped in all", path, skipped)
    return header, events


@register_kind
class ReplayDevice(InputDevice):
    """Plays a recording back at its original timing (address: the file)."""

    kind = "replay"
    description = "a recorded stream played back at its original timing (address: the recording)"

    def __init__(self, address: str = "", *, speed: float = 1.0, loop: bool = False, **kwargs):
        if not speed >= 0:
            raise ValueError(f"replay speed must be >= 0 (0: as fast as possible), got {speed}")
        header, self._events = read_recording(address)
        kwargs.setdefault("name", header.get("device") or Path(address).stem)
        kwargs.setdefault("reconnect", False)
        super().__init__(address, **kwargs)
        self.header, self.speed, self.loop = header, float(speed), bool(loop)
        self.finished = threading.Event()
        self._next = 0
        self._t0 = 0.0

    def connect(self) -> None:
        if not self._events and not Path(self.address).exists():
            raise DeviceUnavailable(f"{self.address}: no such recording")
        self._next = 0
        self._t0 = time.monotonic()
        self.finished.clear()

    def read(self, timeout: float) -> list[DeviceEvent]:
        if self._next >= len(self._events):
            if self.loop and self._events:
                self._next, self._t0 = 0, time.monotonic()
            else:
                self.finished.set()
                self._stop.wait(timeout)
                return []
        now = time.monotonic()
        due = self._t0 + (self._events[self._next][0] / self.speed if self.speed else 0.0)
        if due > now:
            self._stop.wait(min(timeout, due - now))
            now = time.monotonic()
        out = []
        while self._next < len(self._events):
            at, e = self._events[self._next]
            if self.speed and self._t0 + at / self.speed > now:
                break
            out.append(e.with_(received=time.monotonic()))
            if self._next == 0 and self.speed:  # later events keep their gaps to the first as it was played, late or not
                self._t0 = out[-1].received - at / self.speed
            self._next += 1
            if not self.speed and len(out) >= 256:  # as fast as possible, yet in bounded batches
                break
        return out

    def wait_finished(self, timeout: float) -> bool:
        """Waits until the whole recording was played; False on timeout."""
        return self.finished.wait(timeout)
