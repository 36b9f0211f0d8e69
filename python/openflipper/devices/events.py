"""DeviceEvent: one timestamped sample of an input device.

Kinds:
    "button"  id = button number, value = 1 pressed / 0 released
    "axis"    id = axis number, value = the axis, normalized to [-1, 1] (evdev: its [min, max])
    "pose"    id = sensor / marker number, position (x, y, z) in meters and orientation as a
              unit quaternion (w, x, y, z): an absolute 6-DOF pose (trackers)
    "motion"  id = 0, position = translation (x, y, z) and orientation = rotation (rx, ry, rz),
              each in [-1, 1]: a 6-DOF speed (SpaceNavigator and other 3D mice)

``time`` is the device's clock in seconds (the host's monotonic clock where the
device has none), ``received`` the host's ``time.monotonic()`` when the event
arrived (latency). Events travel on a scene's event bus as "DeviceEvent".
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Sequence

KINDS = ("button", "axis", "pose", "motion")
EVENT_NAME = "DeviceEvent"  # the name on the scene's event bus


@dataclass(frozen=True)
class DeviceEvent:
    kind: str
    time: float
    device: str = ""
    id: int = 0
    value: float = 0.0
    position: tuple[float, float, float] | None = None
    orientation: tuple[float, ...] | None = None  # pose: (w, x, y, z); motion: (rx, ry, rz)
    received: float = field(default=0.0, compare=False)

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"device event kind {self.kind!r} is not one of {', '.join(KINDS)}")
        if self.kind in ("pose", "motion"):
            want = 4 if self.kind == "pose" else 3
            if self.position is None or len(self.position) != 3:
                raise ValueError(f"a {self.kind} event needs position (x, y, z), got {self.position!r}")
            if self.orientation is None or len(self.orientation) != want:
                raise ValueError(f"a {self.kind} event needs {want} orientation values, got {self.orientation!r}")
            if not all(math.isfinite(v) for v in (*self.position, *self.orientation)):
                raise ValueError(f"a {self.kind} event has a value that is not finite")
        elif not math.isfinite(self.value):
            raise ValueError(f"a {self.kind} event's value is not finite: {self.value!r}")

    @property
    def pressed(self) -> bool:
        return self.kind == "button" and self.value > 0.5

    def with_(self, **changes) -> "DeviceEvent":
        """A copy with some fields changed (filters use it)."""
        return replace(self, **changes)

    # -- serialization (recordings, network) ---------------------------------
    def to_dict(self) -> dict:
        d = {"kind": self.kind, "time": self.time, "device": self.device, "id": self.id}
        if self.kind in ("button", "axis"):
            d["value"] = self.value
        else:
            d["position"] = list(self.position)
            d["orientation"] = list(self.orientation)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> "DeviceEvent":
        try:
            return cls(kind=d["kind"], time=float(d["time"]), device=str(d.get("device", "")), id=int(d.get("id", 0)),
                       value=float(d.get("value", 0.0)),
                       position=None if d.get("position") is None else tuple(float(v) for v in d["position"]),
                       orientation=None if d.get("orientation") is None else tuple(float(v) for v in d["orientation"]))
        except KeyError as exc:
            raise ValueError(f"a device event needs {exc.args[0]!r}: {d!r}") from None
        except (TypeError, ValueError) as exc:
            raise ValueError(f"not a device event ({exc}): {d!r}") from None


def normalized_quaternion(q: Sequence[float]) -> tuple[float, float, float, float]:
    """(w, x, y, z) scaled to unit length; ValueError for a zero or non-finite quaternion."""
    w, x, y, z = (float(v) for v in q)
    n = math.sqrt(w * w + x * x + y * y + z * z)
    if not (n > 1e-12) or not math.isfinite(n):
        raise ValueError(f"quaternion {tuple(q)} has no direction")
    return (w / n, x / n, y / n, z / n)
