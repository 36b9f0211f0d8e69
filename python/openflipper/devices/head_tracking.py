"""Head tracking and marker-attached objects: actions on tracked 6-DOF poses.

``HeadTracking`` turns a viewport's camera into an off-axis (generalized
perspective, Kooima 2008) projection through a physical screen: the tracker
reports the head pose in its frame (meters), the screen is given in the same
frame, and the image is the one that is correct for the tracked eye.
``eye`` picks the head's center or one eye (``ipd`` apart); with stereo
(``view.stereo``) each eye is rendered from its place on the tracked head:
ipd apart along the head's x axis (the camera's eye separation and tracked
eye axis), the positions :func:`eye_positions` gives.

``MarkerAttach`` makes an object follow a marker's pose.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._math import pose_matrix, quat_matrix
from .action import Action, register_action
from .camera_actions import log_final_transforms, unlogged
from .events import DeviceEvent


@dataclass(frozen=True)
class Screen:
    """A physical screen rectangle in the tracker's frame, by three corners seen from the front."""

    lower_left: tuple[float, float, float]
    lower_right: tuple[float, float, float]
    upper_left: tuple[float, float, float]

    @classmethod
    def from_size(cls, width: float, height: float, center=(0.0, 0.0, 0.0), right=(1.0, 0.0, 0.0),
                  up=(0.0, 1.0, 0.0)) -> "Screen":
        """A width x height screen (meters) centered at `center`, its edges along right and up."""
        c, r, u = (np.asarray(v, float) for v in (center, right, up))
        r, u = r / np.linalg.norm(r), u / np.linalg.norm(u)
        ll = c - 0.5 * width * r - 0.5 * height * u
        return cls(tuple(ll), tuple(ll + width * r), tuple(ll + height * u))

    @classmethod
    def coerce(cls, s) -> "Screen":
        if isinstance(s, Screen):
            return s
        if isinstance(s, dict):
            return cls(*(tuple(float(v) for v in s[k]) for k in ("lower_left", "lower_right", "upper_left")))
        raise TypeError(f"a screen is a Screen or a dict with lower_left, lower_right, upper_left; got {s!r}")

    @property
    def corners(self) -> tuple:
        return self.lower_left, self.lower_right, self.upper_left

    @property
    def frame(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(center, right, up, normal towards the viewer)."""
        ll, lr, ul = (np.asarray(v, float) for v in self.corners)
        r, u = (lr - ll) / np.linalg.norm(lr - ll), (ul - ll) / np.linalg.norm(ul - ll)
        return ll + 0.5 * (lr - ll) + 0.5 * (ul - ll), r, u, np.cross(r, u)

    def to_dict(self) -> dict:
        return {k: list(getattr(self, k)) for k in ("lower_left", "lower_right", "upper_left")}


def eye_positions(position, orientation, ipd: float = 0.064, offset=(0.0, 0.0, 0.0)) -> dict[str, np.ndarray]:
    """The center between the eyes (the head pose plus `offset` in the head's frame) and the
    left and right eyes, ipd apart along the head's x axis, in the tracker's frame."""
    rot = quat_matrix(orientation)
    center = np.asarray(position, float) + rot @ np.asarray(offset, float)
    half = 0.5 * float(ipd) * rot[:, 0]
    return {"center": center, "left": center - half, "right": center + half}


@register_action
class HeadTracking(Action):
    """A tracked head pose drives the viewport's off-axis projection through `screen`.
    nominal_eye (default 0.6 m in front of the screen's center) is where the camera's
    eye is when the action starts; poses with the eye behind the screen are skipped."""

    name = "head_tracking"
    kinds = ("pose",)

    def __init__(self, screen: Screen | dict | None = None, nominal_eye=None, eye: str = "center",
                 ipd: float = 0.064, offset=(0.0, 0.0, 0.0), viewport: int = 0):
        self.screen = Screen.coerce(screen) if screen is not None else Screen.from_size(0.52, 0.32)
        if eye not in ("center", "left", "right"):
            raise ValueError(f"head_tracking: eye must be center, left or right, got {eye!r}")
        center, _, _, normal = self.screen.frame
        self.nominal_eye = tuple(float(v) for v in (center + 0.6 * normal if nominal_eye is None else nominal_eye))
        self.eye, self.ipd, self.offset = eye, float(ipd), tuple(float(v) for v in offset)
        self.viewport = int(viewport)
        self.skipped = 0

    def params(self) -> dict:
        p = super().params()
        p["screen"] = self.screen.to_dict()
        return p

    def _camera(self):
        return self.view.viewports[self.viewport].camera

    def attach(self, view) -> None:
        super().attach(view)
        cam = self._camera()
        cam.off_axis(*self.screen.corners, self.nominal_eye)
        cam.eye_separation = self.ipd

    def handle(self, e: DeviceEvent) -> None:
        eye = eye_positions(e.position, e.orientation, self.ipd, self.offset)[self.eye]
        try:  # stereo: the eyes ipd apart along the head's x axis, as eye_positions places them
            self._camera().set_tracked_eye(eye, eye_axis=quat_matrix(e.orientation)[:, 0])
        except ValueError:  # behind the screen's plane: no image is right for it
            self.skipped += 1

    def detach(self) -> None:
        if self.view is not None:
            cam = self._camera()
            cam.perspective(cam.fovy_deg)
        super().detach()


@register_action
class MarkerAttach(Action):
    """The object named `object` follows a marker's pose. room_to_world (4x4) places the
    tracker's frame in the world; without it, a head-tracked view's room (so the object
    appears where the marker is) or the identity. relative: the object keeps its place at
    the first pose and then moves with the marker; otherwise its transform is the pose
    times `offset`. Logged once, on detach."""

    name = "attach_object"
    kinds = ("pose",)

    def __init__(self, object: str, relative: bool = True, offset=None, room_to_world=None, viewport: int = 0):  # noqa: A002
        self.object, self.relative, self.viewport = str(object), bool(relative), int(viewport)
        self.offset = None if offset is None else np.asarray(offset, float).reshape(4, 4)
        self.room_to_world = None if room_to_world is None else np.asarray(room_to_world, float).reshape(4, 4)
        self._offset = self.offset  # learned from the first pose when relative
        self._moved: set[int] = set()

    def _room_to_world(self) -> np.ndarray:
        if self.room_to_world is not None:
            return self.room_to_world
        cam = self.view.viewports[self.viewport].camera
        return np.asarray(cam.world_from_room) if cam.is_off_axis else np.eye(4)

    def handle(self, e: DeviceEvent) -> None:
        scene = self.view.scene
        obj = scene.find(self.object)
        marker = self._room_to_world() @ pose_matrix(e.position, e.orientation)
        if self._offset is None:
            self._offset = np.linalg.inv(marker) @ np.asarray(obj.transform) if self.relative else np.eye(4)
        with unlogged(scene):
            obj.transform = marker @ self._offset
        self._moved.add(obj.id)

    def detach(self) -> None:
        if self.view is not None:
            log_final_transforms(self.view.scene, self._moved)
            self._moved.clear()
        self._offset = self.offset
        super().detach()
