"""Actions that move things at a speed: the camera (orbit, pan, zoom, roll) and
the target objects, from 6-DOF motion (3D mice) or axes (joysticks).

Speed control: an event sets a velocity, held until the next event (or
``tick``), so the motion between two events is the earlier event's velocity
times the time between them (by the device's clock, at most ``max_dt``).
Motion events use the view's frame: x right, y up, z towards the viewer,
rotations right-handed about those axes; what moves follows the hand (push
the cap right and the scene moves right, twist it and the scene turns).
"""
from __future__ import annotations

import math

import numpy as np

from ._math import axis_angle_matrix
from .action import Action, register_action
from .events import DeviceEvent

CHANNELS = ("pan_x", "pan_y", "zoom", "pitch", "yaw", "roll")  # motion: position x y z, then rotation x y z


class _SpeedControl(Action):
    kinds = ("motion", "axis")

    def __init__(self, axes: dict | None, max_dt: float):
        self.axes = {int(k): str(v) for k, v in (axes or {}).items()}
        for ch in self.axes.values():
            if ch.lstrip("-") not in CHANNELS:
                raise ValueError(f"{self.name}: axis channel {ch!r} is not one of {', '.join(CHANNELS)} (a leading '-' inverts)")
        if not max_dt > 0:
            raise ValueError(f"{self.name}: max_dt must be > 0 seconds")
        self.max_dt = float(max_dt)
        self._velocity = dict.fromkeys(CHANNELS, 0.0)
        self._t: float | None = None

    def handle(self, e: DeviceEvent) -> None:
        self.tick(e.time)
        if e.kind == "motion":
            self._velocity = dict(zip(CHANNELS, (*e.position, *e.orientation)))
        elif e.kind == "axis" and e.id in self.axes:
            ch = self.axes[e.id]
            self._velocity[ch.lstrip("-")] = -e.value if ch.startswith("-") else e.value

    def tick(self, device_time: float) -> None:
        if self._t is not None and self.view is not None:
            dt = min(max(device_time - self._t, 0.0), self.max_dt)
            if dt > 0 and any(self._velocity.values()):
                self.apply(self._velocity, dt)
        self._t = device_time if self._t is None else max(self._t, device_time)

    def apply(self, v: dict, dt: float) -> None:
        raise NotImplementedError


@register_action
class CameraAction(_SpeedControl):
    """Camera speed control: full deflection orbits at rotate_speed degrees/s, pans at
    pan_speed pixels/s and zooms by a factor e^zoom_speed per second. ``axes`` maps axis
    ids to channels (pan_x, pan_y, zoom, pitch, yaw, roll) for joysticks."""

    name = "camera"

    def __init__(self, rotate_speed: float = 90.0, pan_speed: float = 400.0, zoom_speed: float = 1.0,
                 axes: dict | None = None, viewport: int = 0, max_dt: float = 0.1):
        super().__init__(axes, max_dt)
        self.rotate_speed, self.pan_speed, self.zoom_speed = float(rotate_speed), float(pan_speed), float(zoom_speed)
        self.viewport = int(viewport)

    def apply(self, v: dict, dt: float) -> None:
        cam = self.view.viewports[self.viewport].camera
        yaw, pitch, roll = (self.rotate_speed * v[c] * dt for c in ("yaw", "pitch", "roll"))
        if yaw or pitch:
            cam.orbit(yaw, pitch)
        if roll:
            eye, center, up = (np.array(x) for x in (cam.eye, cam.center, cam.up))
            up = axis_angle_matrix(center - eye, math.radians(roll)) @ up
            cam.look_at(eye, center, up)
        if v["pan_x"] or v["pan_y"]:
            cam.pan(self.pan_speed * v["pan_x"] * dt, -self.pan_speed * v["pan_y"] * dt)
        if v["zoom"]:
            cam.zoom(math.exp(self.zoom_speed * v["zoom"] * dt))


def unlogged(scene):
    """Device-driven changes are not recorded one by one (hundreds a second); the action records
    the result once, as one command, when it is detached."""
    return scene._unrecorded()


@register_action
class ObjectAction(_SpeedControl):
    """Moves the target objects (or the one named ``object``) in the camera's frame: full
    deflection translates by translate_speed scene radii per second and turns about the
    object's center at rotate_speed degrees/s. Logged once, on detach."""

    name = "move_object"

    def __init__(self, translate_speed: float = 0.5, rotate_speed: float = 90.0, object: str = "",  # noqa: A002
                 axes: dict | None = None, viewport: int = 0, max_dt: float = 0.1):
        super().__init__(axes, max_dt)
        self.translate_speed, self.rotate_speed = float(translate_speed), float(rotate_speed)
        self.object, self.viewport = str(object), int(viewport)
        self._moved: set[int] = set()

    def _objects(self):
        scene = self.view.scene
        if self.object:
            return [scene.find(self.object)]
        return [o for o in scene.objects if o.target and o.bounding_box() is not None]

    def apply(self, v: dict, dt: float) -> None:
        scene = self.view.scene
        cam = self.view.viewports[self.viewport].camera
        eye, center, up = (np.array(x) for x in (cam.eye, cam.center, cam.up))
        back = (eye - center) / np.linalg.norm(eye - center)
        right = np.cross(up, back)
        right /= np.linalg.norm(right)
        up = np.cross(back, right)
        bounds = scene.bounding_box()
        radius = 0.5 * np.linalg.norm(np.subtract(bounds[1], bounds[0])) if bounds else 1.0
        shift = (right * v["pan_x"] + up * v["pan_y"] + back * v["zoom"]) * self.translate_speed * radius * dt
        turn = np.eye(3)
        for axis, ch in ((right, "pitch"), (up, "yaw"), (back, "roll")):
            if v[ch]:
                turn = axis_angle_matrix(axis, math.radians(self.rotate_speed * v[ch] * dt)) @ turn
        with unlogged(scene):
            for obj in self._objects():
                old = np.asarray(obj.transform)
                lo, hi = obj.bounding_box()
                c = (old @ np.append(0.5 * (np.asarray(lo) + np.asarray(hi)), 1.0))[:3]
                step = np.eye(4)
                step[:3, :3] = turn
                step[:3, 3] = c - turn @ c + shift
                obj.transform = step @ old
                self._moved.add(obj.id)

    def detach(self) -> None:
        if self.view is not None:
            log_final_transforms(self.view.scene, self._moved)
            self._moved.clear()
        super().detach()


def log_final_transforms(scene, ids) -> None:
    """Logs each moved object's transform once (the setter logs itself)."""
    for oid in sorted(ids):
        if scene.contains(oid):
            obj = scene.object(oid)
            obj.transform = obj.transform
