"""Preprocessing of device events: dead zones, gains, smoothing.

A filter is a callable ``filter(event) -> DeviceEvent | None`` (None drops the
event); a device runs its filters in order on its own thread, before it
forwards an event. Each filter keeps its state per (kind, id), so one filter
serves all axes or markers of a device. Filters serialize to dicts for the
mapping file (``to_dict`` / ``filter_from_dict``).
"""
from __future__ import annotations

import math
from typing import Callable, Sequence

from ._named import build
from .events import DeviceEvent

Filter = Callable[[DeviceEvent], "DeviceEvent | None"]


def _dead(v: float, zone: float) -> float:
    # Rescaled so the output still reaches 1 at full deflection (no jump at the zone's edge).
    if abs(v) <= zone:
        return 0.0
    return math.copysign((abs(v) - zone) / (1.0 - zone), v)


class DeadZone:
    """Zeroes axis and motion values within ``zone`` of rest and rescales the rest to [-1, 1].

    Axis events inside the zone after one at rest are dropped (no stream of zeros)."""

    name = "dead_zone"

    def __init__(self, zone: float = 0.05):
        if not 0 <= zone < 1:
            raise ValueError(f"dead_zone: zone must lie in [0, 1), got {zone}")
        self.zone = float(zone)
        self._at_rest: dict[tuple[str, int], bool] = {}

    def __call__(self, e: DeviceEvent) -> DeviceEvent | None:
        if e.kind == "axis":
            v = _dead(e.value, self.zone)
            key = (e.kind, e.id)
            if v == 0.0 and self._at_rest.get(key, False):
                return None
            self._at_rest[key] = v == 0.0
            return e.with_(value=v)
        if e.kind == "motion":
            return e.with_(position=tuple(_dead(v, self.zone) for v in e.position),
                           orientation=tuple(_dead(v, self.zone) for v in e.orientation))
        return e

    def to_dict(self) -> dict:
        return {"filter": self.name, "zone": self.zone}


class Gain:
    """Multiplies axis / motion values (and pose positions) by a factor; negative inverts."""

    name = "gain"

    def __init__(self, factor: float = 1.0, axes: Sequence[int] | None = None):
        self.factor = float(factor)
        self.axes = None if axes is None else [int(a) for a in axes]

    def __call__(self, e: DeviceEvent) -> DeviceEvent:
        f = self.factor
        if e.kind == "axis" and (self.axes is None or e.id in self.axes):
            return e.with_(value=e.value * f)
        if e.kind == "motion":
            return e.with_(position=tuple(v * f for v in e.position), orientation=tuple(v * f for v in e.orientation))
        if e.kind == "pose":
            return e.with_(position=tuple(v * f for v in e.position))
        return e

    def to_dict(self) -> dict:
        return {"filter": self.name, "factor": self.factor, "axes": self.axes}


class Smooth:
    """Exponential smoothing with time constant ``tau`` seconds, by the events' own clock
    (so the result does not depend on the rate). Poses: positions averaged, orientations
    blended on the same hemisphere and renormalized."""

    name = "smooth"

    def __init__(self, tau: float = 0.05):
        if not tau >= 0:
            raise ValueError(f"smooth: tau must be >= 0 seconds, got {tau}")
        self.tau = float(tau)
        self._state: dict[tuple[str, int], tuple[float, tuple, tuple]] = {}

    def _alpha(self, dt: float) -> float:
        if self.tau == 0 or dt <= 0:
            return 1.0 if self.tau == 0 else 0.0
        return 1.0 - math.exp(-dt / self.tau)

    def __call__(self, e: DeviceEvent) -> DeviceEvent:
        if e.kind == "button":
            return e
        key = (e.kind, e.id)
        vec = (e.value,) if e.kind == "axis" else tuple(e.position)
        rot = () if e.kind == "axis" else tuple(e.orientation)
        prev = self._state.get(key)
        if prev is not None:
            a = self._alpha(e.time - prev[0])
            vec = tuple(p + a * (v - p) for p, v in zip(prev[1], vec))
            if e.kind == "pose":
                q = rot
                if sum(p * v for p, v in zip(prev[2], q)) < 0:
                    q = tuple(-v for v in q)  # the same rotation on the previous one's hemisphere
                q = tuple(p + a * (v - p) for p, v in zip(prev[2], q))
                n = math.sqrt(sum(v * v for v in q))
                rot = tuple(v / n for v in q)
            else:
                rot = tuple(p + a * (v - p) for p, v in zip(prev[2], rot))
        self._state[key] = (e.time, vec, rot)
        if e.kind == "axis":
            return e.with_(value=vec[0])
        return e.with_(position=vec, orientation=rot)

    def to_dict(self) -> dict:
        return {"filter": self.name, "tau": self.tau}


FILTERS: dict[str, type] = {cls.name: cls for cls in (DeadZone, Gain, Smooth)}


def filter_from_dict(d: dict) -> Filter:
    """A filter from its ``to_dict()`` form; ValueError names the valid filters."""
    return build(FILTERS, d, "filter", "filter")
