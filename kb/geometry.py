"""Pose and box helpers shared by map import, the home-file compiler and their tests.

Conventions (KnowRob's, as in the CCRL2 and IAI kitchen maps):

* a pose is a 4x4 homogeneous matrix in the map frame, row-major when stored as
  ``m00 .. m33``; an object's pose is the pose of its box centre;
* an object's box has ``depth`` along its local x, ``width`` along local y and
  ``height`` along local z (metres);
* furniture has its front on its local **-x** face: a drawer slides out along
  local -x and a door swings out towards -x (measured on ccrl2_semantic_map.owl,
  where every Door front sits at -depth/2 of its carcass and the prismatic joint
  direction is the carcass's -x axis).

>>> import numpy as np
>>> pose = pose_from_xyz_yaw(1.0, 2.0, 0.5, 90.0)
>>> np.round(pose[:3, 3], 3).tolist()
[1.0, 2.0, 0.5]
>>> round(yaw_degrees(pose), 6)
90.0
>>> box_inside(pose_from_xyz_yaw(1, 2, 0.5), (0.1, 0.1, 0.1), pose, (1, 1, 1))
True
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

Size = tuple[float, float, float]

#: The local direction out of a piece of furniture's front face.
FRONT_NORMAL_LOCAL = np.array([-1.0, 0.0, 0.0])


def rotation_z(angle: float) -> np.ndarray:
    """A 3x3 rotation by ``angle`` radians about z."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rotation_about(axis: Sequence[float], angle: float) -> np.ndarray:
    """A 3x3 rotation by ``angle`` radians about the unit vector ``axis`` (Rodrigues)."""
    a = np.asarray(axis, dtype=float)
    norm = float(np.linalg.norm(a))
    if norm == 0.0:
        raise ValueError("rotation axis must not be the zero vector")
    x, y, z = a / norm
    k = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    return np.eye(3) + math.sin(angle) * k + (1.0 - math.cos(angle)) * (k @ k)


def pose_from_xyz_yaw(x: float, y: float, z: float, yaw_deg: float = 0.0) -> np.ndarray:
    """A 4x4 pose at (x, y, z) turned by ``yaw_deg`` degrees about z."""
    pose = np.eye(4)
    pose[:3, :3] = rotation_z(math.radians(yaw_deg))
    pose[:3, 3] = (x, y, z)
    return pose


def translation(offset: Sequence[float]) -> np.ndarray:
    """A 4x4 pure translation."""
    pose = np.eye(4)
    pose[:3, 3] = np.asarray(offset, dtype=float)
    return pose


def yaw_degrees(pose: np.ndarray) -> float:
    """The heading of the pose's local x axis in the map's x-y plane, degrees."""
    return math.degrees(math.atan2(pose[1, 0], pose[0, 0]))


def is_rigid(pose: np.ndarray, tolerance: float = 1e-4) -> bool:
    """Whether ``pose`` is a proper rigid transform (orthonormal, det +1, last row 0 0 0 1)."""
    if pose.shape != (4, 4) or not np.all(np.isfinite(pose)):
        return False
    rot = pose[:3, :3]
    return (np.allclose(rot @ rot.T, np.eye(3), atol=tolerance)
            and abs(float(np.linalg.det(rot)) - 1.0) < tolerance
            and np.allclose(pose[3], (0.0, 0.0, 0.0, 1.0), atol=tolerance))


def box_corners(pose: np.ndarray, size: Sequence[float]) -> np.ndarray:
    """The 8 corners (8x3, map frame) of a box of ``size`` (depth, width, height) at ``pose``."""
    half = np.asarray(size, dtype=float) / 2.0
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)],
                     dtype=float)
    local = signs * half
    return local @ pose[:3, :3].T + pose[:3, 3]


def box_inside(inner_pose: np.ndarray, inner_size: Sequence[float], outer_pose: np.ndarray,
               outer_size: Sequence[float], slack: float = 0.0) -> bool:
    """Whether every corner of the inner box lies in the outer box grown by ``slack``."""
    corners = box_corners(inner_pose, inner_size)
    local = (corners - outer_pose[:3, 3]) @ outer_pose[:3, :3]
    half = np.asarray(outer_size, dtype=float) / 2.0 + slack
    return bool(np.all(np.abs(local) <= half + 1e-9))


def boxes_overlap(pose_a: np.ndarray, size_a: Sequence[float], pose_b: np.ndarray,
                  size_b: Sequence[float], tolerance: float = 1e-6) -> bool:
    """Whether two oriented boxes interpenetrate by more than ``tolerance`` (separating axes).

    Boxes that only touch (a cup standing on a table) do not overlap.
    """
    half_a = np.asarray(size_a, dtype=float) / 2.0
    half_b = np.asarray(size_b, dtype=float) / 2.0
    axes_a = pose_a[:3, :3].T
    axes_b = pose_b[:3, :3].T
    delta = pose_b[:3, 3] - pose_a[:3, 3]
    candidates = list(axes_a) + list(axes_b)
    for u in axes_a:
        for v in axes_b:
            cross = np.cross(u, v)
            if np.linalg.norm(cross) > 1e-9:
                candidates.append(cross / np.linalg.norm(cross))
    for axis in candidates:
        radius_a = float(np.sum(half_a * np.abs(axes_a @ axis)))
        radius_b = float(np.sum(half_b * np.abs(axes_b @ axis)))
        if abs(float(delta @ axis)) >= radius_a + radius_b - tolerance:
            return False
    return True


def box_bottom(pose: np.ndarray, size: Sequence[float]) -> float:
    """The lowest z of the box."""
    return float(box_corners(pose, size)[:, 2].min())


def box_top(pose: np.ndarray, size: Sequence[float]) -> float:
    """The highest z of the box."""
    return float(box_corners(pose, size)[:, 2].max())


def front_normal(pose: np.ndarray) -> np.ndarray:
    """The map-frame outward normal of a piece of furniture's front face (its local -x)."""
    return pose[:3, :3] @ FRONT_NORMAL_LOCAL


def hinge_axis(free_edge_direction: Sequence[float],
               outward: Sequence[float] = FRONT_NORMAL_LOCAL) -> np.ndarray:
    """The rotation axis that swings a door's free edge outwards for a positive angle.

    ``free_edge_direction`` points from the hinge line to the door's free edge and
    ``outward`` is the direction the door opens towards (both in the same frame);
    the axis is their cross product, so that ``axis x edge = outward``.
    """
    axis = np.cross(np.asarray(free_edge_direction, dtype=float),
                    np.asarray(outward, dtype=float))
    return axis / np.linalg.norm(axis)
