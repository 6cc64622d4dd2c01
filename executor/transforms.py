"""Pose conversions between homekb's 4x4 matrices and pybullet's (position, quaternion).

homekb keeps poses as 4x4 homogeneous matrices in the map frame (see
:mod:`homekb.kb.geometry`); pybullet speaks positions and ``(x, y, z, w)``
quaternions. These helpers convert between the two and build the few frames the
executor needs (a gripper frame from an approach direction and a finger axis).

>>> import numpy as np
>>> pose = from_pos_quat((1.0, 2.0, 3.0), quat_from_matrix(np.eye(3)))
>>> np.allclose(pose, np.array([[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]))
True
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

Quat = tuple[float, float, float, float]
Vec3 = tuple[float, float, float]


def quat_from_matrix(rotation: np.ndarray) -> Quat:
    """The ``(x, y, z, w)`` quaternion of a 3x3 rotation matrix (Shepperd's method)."""
    m = np.asarray(rotation, dtype=float)[:3, :3]
    trace = m[0, 0] + m[1, 1] + m[2, 2]
    if trace > 0:
        s = math.sqrt(trace + 1.0) * 2
        w, x = 0.25 * s, (m[2, 1] - m[1, 2]) / s
        y, z = (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2]) * 2
        w, x = (m[2, 1] - m[1, 2]) / s, 0.25 * s
        y, z = (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s
    elif m[1, 1] > m[2, 2]:
        s = math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2]) * 2
        w, x = (m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s
        y, z = 0.25 * s, (m[1, 2] + m[2, 1]) / s
    else:
        s = math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1]) * 2
        w, x = (m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s
        y, z = (m[1, 2] + m[2, 1]) / s, 0.25 * s
    q = np.array([x, y, z, w])
    q /= np.linalg.norm(q)
    return (float(q[0]), float(q[1]), float(q[2]), float(q[3]))


def matrix_from_quat(quat: Sequence[float]) -> np.ndarray:
    """The 3x3 rotation matrix of an ``(x, y, z, w)`` quaternion."""
    x, y, z, w = (float(v) for v in quat)
    n = x * x + y * y + z * z + w * w
    if n == 0.0:
        return np.eye(3)
    s = 2.0 / n
    return np.array([
        [1 - s * (y * y + z * z), s * (x * y - z * w), s * (x * z + y * w)],
        [s * (x * y + z * w), 1 - s * (x * x + z * z), s * (y * z - x * w)],
        [s * (x * z - y * w), s * (y * z + x * w), 1 - s * (x * x + y * y)],
    ])


def to_pos_quat(pose: np.ndarray) -> tuple[Vec3, Quat]:
    """Split a 4x4 pose into a position and a quaternion."""
    p = pose[:3, 3]
    return (float(p[0]), float(p[1]), float(p[2])), quat_from_matrix(pose[:3, :3])


def from_pos_quat(position: Sequence[float], quat: Sequence[float]) -> np.ndarray:
    """A 4x4 pose from a position and a quaternion."""
    pose = np.eye(4)
    pose[:3, :3] = matrix_from_quat(quat)
    pose[:3, 3] = np.asarray(position, dtype=float)
    return pose


def planar_pose(x: float, y: float, yaw: float, z: float = 0.0) -> np.ndarray:
    """A 4x4 pose at ``(x, y, z)`` turned by ``yaw`` radians about z."""
    c, s = math.cos(yaw), math.sin(yaw)
    pose = np.eye(4)
    pose[:3, :3] = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    pose[:3, 3] = (x, y, z)
    return pose


def yaw_of(rotation: np.ndarray) -> float:
    """The heading (radians) of a rotation's local x axis in the x-y plane."""
    return math.atan2(float(rotation[1, 0]), float(rotation[0, 0]))


def gripper_rotation(approach: Sequence[float], finger_axis: Sequence[float]) -> np.ndarray:
    """A 3x3 gripper orientation: local z along ``approach``, local y along the finger axis.

    This is the Panda hand's convention (``panda_grasptarget``): z points out of
    the palm towards the object and the fingers close along y. ``finger_axis`` is
    made orthogonal to ``approach`` first.
    """
    z = np.asarray(approach, dtype=float)
    z = z / np.linalg.norm(z)
    y = np.asarray(finger_axis, dtype=float)
    y = y - (y @ z) * z
    if np.linalg.norm(y) < 1e-9:
        raise ValueError("the finger axis must not be parallel to the approach direction")
    y = y / np.linalg.norm(y)
    x = np.cross(y, z)
    return np.column_stack([x, y, z])


def wrap_angle(angle: float) -> float:
    """``angle`` wrapped into [-pi, pi)."""
    return (angle + math.pi) % (2 * math.pi) - math.pi
