"""Small rotation helpers shared by the actions (numpy, float64)."""
from __future__ import annotations

import math

import numpy as np


def quat_matrix(q) -> np.ndarray:
    """3x3 rotation of a unit quaternion (w, x, y, z)."""
    w, x, y, z = (float(v) for v in q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def axis_angle_matrix(axis, angle_rad: float) -> np.ndarray:
    """3x3 rotation by angle about axis (right-handed, Rodrigues)."""
    a = np.asarray(axis, float)
    a = a / np.linalg.norm(a)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(angle_rad) * k + (1 - math.cos(angle_rad)) * (k @ k)


def pose_matrix(position, q) -> np.ndarray:
    """4x4 rigid transform of a pose."""
    m = np.eye(4)
    m[:3, :3] = quat_matrix(q)
    m[:3, 3] = position
    return m


def yaw_pitch_deg(q) -> tuple[float, float]:
    """Where a pose's forward axis (-z) points: yaw about +y (left positive) and pitch about +x
    (up positive), in degrees. Tracker convention: y up, -z forward."""
    f = quat_matrix(q) @ np.array([0.0, 0.0, -1.0])
    yaw = math.degrees(math.atan2(-f[0], -f[2]))
    pitch = math.degrees(math.atan2(f[1], math.hypot(f[0], f[2])))
    return yaw, pitch
