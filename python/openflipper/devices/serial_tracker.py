"""Serial 6-DOF trackers (kind "serial"), through pyserial.

The line protocol: ASCII lines ending in LF (CR LF accepted), fields split by
spaces, each line closed by ``*`` and a two-digit hex checksum, the XOR of
every byte between the start of the line and the ``*`` (as in NMEA 0183)::

    P <t> <id> <x> <y> <z> <qw> <qx> <qy> <qz>*<cc>   pose of sensor id: meters, unit quaternion
    B <t> <id> <state>*<cc>                          button id: 1 pressed, 0 released
    A <t> <id> <value>*<cc>                          axis id, a value in [-1, 1]

``t`` is the tracker's clock in seconds. Example: ``B 12.5 0 1*7B``.

The address is anything ``serial.serial_for_url`` opens: ``/dev/ttyUSB0``,
``/dev/pts/3``, ``loop://`` (tests), ``socket://host:port``, ``rfc2217://...``.
Lines that cannot be used are counted and skipped (``counters``): "garbage"
(unknown record, wrong field count, numbers that are not numbers), "checksum"
(missing or wrong), "partial" (the first fragment after connecting, a line
longer than ``max_line``); a port that vanishes is reconnected.
"""
from __future__ import annotations

import math
import time

from .device import DeviceInfo, DeviceUnavailable, InputDevice
from .events import DeviceEvent, normalized_quaternion
from .registry import register_kind

try:
    import serial  # pyserial
    import serial.tools.list_ports
except ImportError:  # reported by SerialTracker.available()
    serial = None

_FIELDS = {"P": 10, "B": 4, "A": 4}


def checksum(body: str | bytes) -> int:
    """XOR of the bytes of a line's body (between the start and '*')."""
    data = body.encode("ascii") if isinstance(body, str) else body
    # The bytes as one integer, folded in halves: a few big-integer operations instead of one per byte.
    x, width = int.from_bytes(data, "little"), len(data)
    while width > 1:
        half = (width + 1) // 2
        x = (x & ((1 << (8 * half)) - 1)) ^ (x >> (8 * half))
        width = half
    return x


def _line(body: str) -> str:
    return f"{body}*{checksum(body):02X}\n"


def format_pose(t: float, sensor: int, position, quaternion) -> str:
    """One pose line (for simulators, tests, benchmarks)."""
    x, y, z = position
    qw, qx, qy, qz = quaternion
    return _line(f"P {t:.6f} {int(sensor)} {x:.6f} {y:.6f} {z:.6f} {qw:.6f} {qx:.6f} {qy:.6f} {qz:.6f}")


def format_button(t: float, button: int, pressed: bool) -> str:
    return _line(f"B {t:.6f} {int(button)} {1 if pressed else 0}")


def format_axis(t: float, axis: int, value: float) -> str:
    return _line(f"A {t:.6f} {int(axis)} {value:.6f}")


class LineError(ValueError):
    def __init__(self, counter: str, message: str):
        super().__init__(message)
        self.counter = counter


def parse_line(line: bytes, device: str = "", require_checksum: bool = True, received: float = 0.0) -> DeviceEvent:
    """One line (without its end) -> DeviceEvent (arrived at `received`, host monotonic seconds);
    LineError(counter, why) when it cannot be used."""
    try:
        text = line.decode("ascii")
    except UnicodeDecodeError:
        raise LineError("garbage", "not ASCII") from None
    body, star, given = text.rpartition("*")
    if not star:
        if require_checksum:
            raise LineError("checksum", "no checksum")
        body = text
    else:
        try:
            expected = int(given, 16)
        except ValueError:
            raise LineError("checksum", f"checksum {given!r} is not hex") from None
        if len(given) != 2 or checksum(body.encode("ascii")) != expected:
            raise LineError("checksum", f"checksum {given!r} does not match {checksum(body.encode('ascii')):02X}")
    fields = body.split()
    if not fields or fields[0] not in _FIELDS:
        raise LineError("garbage", f"unknown record {fields[0] if fields else ''!r} (P, B or A)")
    if len(fields) != _FIELDS[fields[0]]:
        raise LineError("garbage", f"{fields[0]} needs {_FIELDS[fields[0]]} fields, got {len(fields)}")
    try:
        t, ident = float(fields[1]), int(fields[2])
        values = [float(v) for v in fields[3:]]
    except ValueError as exc:
        raise LineError("garbage", str(exc)) from None
    if not all(math.isfinite(v) for v in (t, *values)):
        raise LineError("garbage", "a value is not finite")
    try:
        if fields[0] == "P":
            return DeviceEvent("pose", t, device, ident, position=tuple(values[:3]),
                               orientation=normalized_quaternion(values[3:]), received=received)
        if fields[0] == "B":
            return DeviceEvent("button", t, device, ident, value=1.0 if values[0] > 0.5 else 0.0, received=received)
        return DeviceEvent("axis", t, device, ident, value=values[0], received=received)
    except ValueError as exc:  # e.g. a zero quaternion
        raise LineError("garbage", str(exc)) from None


@register_kind
class SerialTracker(InputDevice):
    """A 6-DOF tracker on a serial port speaking the line protocol above."""

    kind = "serial"
    description = "6-DOF tracker on a serial port (line protocol P/B/A with checksums), through pyserial"

    def __init__(self, address: str = "", *, baudrate: int = 115200, require_checksum: bool = True,
                 max_line: int = 256, **kwargs):
        super().__init__(address, **kwargs)
        self.baudrate = int(baudrate)
        self.require_checksum = bool(require_checksum)
        self.max_line = int(max_line)
        self._port = None
        self._buffer = b""
        self._first = True
        self._discarding = False

    @classmethod
    def available(cls) -> tuple[bool, str]:
        return (serial is not None, "" if serial is not None else "pyserial is not installed (pip install pyserial)")

    @classmethod
    def discover(cls) -> list[DeviceInfo]:
        return [DeviceInfo(cls.kind, p.device, p.description or "", p.hwid or "") for p in serial.tools.list_ports.comports()]

    @property
    def port(self):
        """The open pyserial port (None while disconnected); tests write to loop:// through it."""
        return self._port

    def connect(self) -> None:
        try:
            self._port = serial.serial_for_url(self.address, baudrate=self.baudrate, timeout=0.1)
        except serial.SerialException as exc:
            raise DeviceUnavailable(f"{self.address}: {exc}") from None
        except ValueError as exc:  # a malformed URL or setting
            raise DeviceUnavailable(f"{self.address}: {exc}") from None
        self._buffer, self._first, self._discarding = b"", True, False

    def disconnect(self) -> None:
        port, self._port = self._port, None
        if port is not None:
            port.close()

    def read(self, timeout: float) -> list[DeviceEvent]:
        port = self._port
        port.timeout = timeout
        chunk = port.read(max(1, port.in_waiting))  # SerialException (an OSError) when the port vanished
        if not chunk:
            return []
        now = time.monotonic()  # the lines of one read arrived together
        self._buffer += chunk
        *lines, self._buffer = self._buffer.split(b"\n")
        if self._discarding and lines:
            lines, self._discarding = lines[1:], False  # the rest of an overlong line
        if len(self._buffer) > self.max_line and not self._discarding:
            self.count("partial")
            self._discarding = True
        if self._discarding:
            self._buffer = b""
        out = []
        for raw in lines:
            raw = raw.rstrip(b"\r")
            first, self._first = self._first, False
            if not raw.strip():
                continue
            if len(raw) > self.max_line:
                self.count("partial")
                continue
            try:
                out.append(parse_line(raw, self.name, self.require_checksum, now))
            except LineError as exc:
                # The first line after connecting may be the tail of one sent before.
                self.count("partial" if first else exc.counter)
        return out
