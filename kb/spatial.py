"""Qualitative spatial relations computed from oriented boxes (numpy + shapely).

An object is an oriented box: a centre, a rotation and half extents along its own
x (depth), y (width) and z (height). The rules follow KnowRob's computables, with
orientation handled exactly where KnowRob used axis-aligned boxes:

====================  ===================================================================
relation A rel B      rule
====================  ===================================================================
in-ContGeneric        every corner of A lies inside B's box grown by ``CONTAINMENT_SLACK``
                      (5 cm) on each side, measured in B's own frame, and A's centre
                      lies inside B itself (homekb's addition: a fork lying in a drawer
                      is not also in the drawer below it); B is a container and A is
                      not one of B's own parts
inCenterOf            A is in-ContGeneric B and A's centre is within
                      ``CENTER_TOLERANCE`` (20 cm) of B's centre along each of B's axes
                      (KnowRob compares centres only, so a cupboard would be "in the
                      centre of" a cup standing at its middle)
on-Physical           A's centre lies over B's oriented footprint, A's lowest point is
                      above B's centre and within ``ON_TOLERANCE`` (5 cm) of B's highest
                      point (the contact test is homekb's; KnowRob only asks that A's
                      centre be higher), and of several such B only the highest count
                      (ties within 1 cm)
aboveOf / belowOf     A's centre lies over B's footprint and is higher than B's centre
inFrontOf-Generally   A's centre is further along the viewpoint's x axis than B's
behind-Generally      the converse of inFrontOf-Generally
toTheLeftOf           the centres are within ``SIDE_TOLERANCE`` (30 cm) along the
                      viewpoint's x and z axes and A's is further along its y axis;
                      toTheRightOf is the converse, toTheSideOf either
near                  the boxes come within ``NEAR_DISTANCE`` (0.5 m) of each other
====================  ===================================================================

Directional relations are taken in a viewpoint frame: the map frame by default, or
any 4x4 pose of an observer, whose x axis points from the scene towards the
observer (KnowRob's convention: "in front of" means larger x).

The rules are written once, vectorised over arrays of pairs (:class:`Boxes`), and
used both for single pairs and for whole maps.

>>> cupboard = Box.from_pose(translation(1, 1, 0.5), 1, 1, 1)
>>> cup = Box.from_pose(translation(1, 1, 0.5), 0.1, 0.1, 0.1)
>>> inside(cup, cupboard), on_top(cup, cupboard), in_center(cup, cupboard)
(True, False, True)
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
import shapely
from shapely.geometry import Polygon

CONTAINMENT_SLACK = 0.05
CENTER_TOLERANCE = 0.20
ON_TOLERANCE = 0.05
SIDE_TOLERANCE = 0.30
NEAR_DISTANCE = 0.50
_EPS = 1e-9

_CORNER_SIGNS = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)],
                         dtype=float)


def translation(x: float, y: float, z: float) -> np.ndarray:
    """A 4x4 pose that only translates."""
    pose = np.eye(4)
    pose[:3, 3] = (x, y, z)
    return pose


def rotation_z(angle: float) -> np.ndarray:
    """A 4x4 pose that rotates by ``angle`` radians about the z axis."""
    pose = np.eye(4)
    c, s = np.cos(angle), np.sin(angle)
    pose[:2, :2] = [[c, -s], [s, c]]
    return pose


def orthonormal(matrix: np.ndarray) -> np.ndarray:
    """The rotation nearest to ``matrix`` (real maps round their entries)."""
    u, _, vt = np.linalg.svd(np.asarray(matrix, dtype=float))
    rotation = u @ vt
    if np.linalg.det(rotation) < 0:
        u[:, -1] *= -1
        rotation = u @ vt
    return rotation


@dataclass(frozen=True, eq=False)
class Box:
    """An oriented box: ``center`` (3,), ``rotation`` (3, 3), ``half`` extents (3,)."""

    center: np.ndarray
    rotation: np.ndarray
    half: np.ndarray

    @classmethod
    def from_pose(cls, pose: np.ndarray, depth: float, width: float, height: float) -> Box:
        """A box of the given size (x, y, z extents, metres) at a 4x4 pose."""
        pose = np.asarray(pose, dtype=float)
        return cls(pose[:3, 3].copy(), orthonormal(pose[:3, :3]),
                   np.array([depth, width, height], dtype=float) / 2.0)

    @cached_property
    def corners(self) -> np.ndarray:
        """The eight corners in the map frame, shape (8, 3)."""
        return self.center + (_CORNER_SIGNS * self.half) @ self.rotation.T

    @cached_property
    def footprint(self) -> Polygon:
        """The box's shadow on the floor: the convex hull of its corners' x, y."""
        return shapely.convex_hull(shapely.multipoints(self.corners[:, :2]))

    @property
    def bottom(self) -> float:
        return float(self.corners[:, 2].min())

    @property
    def top(self) -> float:
        return float(self.corners[:, 2].max())

    def contains_points(self, points: np.ndarray, slack: float = 0.0) -> np.ndarray:
        """Which points (n, 3) lie inside the box grown by ``slack`` on every side."""
        local = (np.atleast_2d(points) - self.center) @ self.rotation
        return np.all(np.abs(local) <= self.half + slack + _EPS, axis=1)

    def transformed(self, pose: np.ndarray) -> Box:
        """This box moved by a rigid 4x4 transform."""
        pose = np.asarray(pose, dtype=float)
        return Box(pose[:3, :3] @ self.center + pose[:3, 3], pose[:3, :3] @ self.rotation,
                   self.half)


class Boxes:
    """Many boxes as arrays (structure of arrays), for vectorised rule tests."""

    def __init__(self, centers: np.ndarray, rotations: np.ndarray, halves: np.ndarray) -> None:
        self.centers = np.asarray(centers, dtype=float).reshape(-1, 3)
        self.rotations = np.asarray(rotations, dtype=float).reshape(-1, 3, 3)
        self.halves = np.asarray(halves, dtype=float).reshape(-1, 3)
        self.corners = self.centers[:, None, :] + np.einsum(
            "kc,nrc->nkr", _CORNER_SIGNS, self.rotations * self.halves[:, None, :])
        self.bottoms = self.corners[:, :, 2].min(axis=1)
        self.tops = self.corners[:, :, 2].max(axis=1)
        self.mins = self.corners.min(axis=1)
        self.maxs = self.corners.max(axis=1)
        # Boxes whose z axis is vertical have rectangular footprints tested exactly in
        # their own frame; tilted ones fall back to the convex hull of their corners.
        self.upright = np.abs(self.rotations[:, 2, 2]) > 1 - 1e-9

    @classmethod
    def of(cls, boxes: list[Box]) -> Boxes:
        return cls(np.array([b.center for b in boxes]), np.array([b.rotation for b in boxes]),
                   np.array([b.half for b in boxes]))

    def __len__(self) -> int:
        return len(self.centers)

    def local(self, points: np.ndarray, frames: np.ndarray) -> np.ndarray:
        """Points (m, ..., 3) in the frames of boxes ``frames`` (m,)."""
        offset = points - self.centers[frames].reshape(len(frames), *([1] * (points.ndim - 2)), 3)
        return np.einsum("m...c,mcr->m...r", offset, self.rotations[frames])


def inside_pairs(boxes: Boxes, inner: np.ndarray, outer: np.ndarray,
                 slack: float = CONTAINMENT_SLACK) -> np.ndarray:
    """in-ContGeneric for pairs (inner[k], outer[k]): all corners inside, with slack."""
    local = boxes.local(boxes.corners[inner], outer)
    limit = boxes.halves[outer][:, None, :] + slack + _EPS
    corners_in = np.all(np.abs(local) <= limit, axis=(1, 2))
    centre = np.abs(boxes.local(boxes.centers[inner], outer))
    return corners_in & np.all(centre <= boxes.halves[outer] + _EPS, axis=1)


def in_center_pairs(boxes: Boxes, inner: np.ndarray, outer: np.ndarray,
                    tolerance: float = CENTER_TOLERANCE) -> np.ndarray:
    """inCenterOf for pairs: centre inside ``outer`` and within ``tolerance`` per axis."""
    local = np.abs(boxes.local(boxes.centers[inner], outer))
    return (np.all(local <= tolerance + _EPS, axis=1)
            & np.all(local <= boxes.halves[outer] + _EPS, axis=1))


def _over_footprint(boxes: Boxes, points: np.ndarray, lower: np.ndarray) -> np.ndarray:
    """Whether points (m, 3) lie over the floor shadow of boxes ``lower`` (m,)."""
    flat = points.copy()
    flat[:, 2] = boxes.centers[lower, 2]
    local = np.abs(boxes.local(flat, lower))
    result = np.all(local[:, :2] <= boxes.halves[lower][:, :2] + _EPS, axis=1)
    for k in np.flatnonzero(~boxes.upright[lower]):
        hull = shapely.convex_hull(shapely.multipoints(boxes.corners[lower[k], :, :2]))
        result[k] = shapely.intersects_xy(hull, float(points[k, 0]), float(points[k, 1]))
    return result


def on_pairs(boxes: Boxes, upper: np.ndarray, lower: np.ndarray,
             tolerance: float = ON_TOLERANCE) -> np.ndarray:
    """on-Physical for pairs (upper[k] on lower[k])."""
    result = (boxes.bottoms[upper] >= boxes.centers[lower, 2]) & (
        np.abs(boxes.bottoms[upper] - boxes.tops[lower]) <= tolerance + _EPS)
    candidates = np.flatnonzero(result)
    if len(candidates):
        result[candidates] = _over_footprint(boxes, boxes.centers[upper[candidates]],
                                             lower[candidates])
    return result


def above_pairs(boxes: Boxes, upper: np.ndarray, lower: np.ndarray) -> np.ndarray:
    """aboveOf for pairs: centre over the footprint and higher than the centre."""
    result = boxes.centers[upper, 2] > boxes.centers[lower, 2]
    candidates = np.flatnonzero(result)
    if len(candidates):
        result[candidates] = _over_footprint(boxes, boxes.centers[upper[candidates]],
                                             lower[candidates])
    return result


def in_front_pairs(boxes: Boxes, front: np.ndarray, back: np.ndarray) -> np.ndarray:
    """inFrontOf-Generally for pairs, in the frame the boxes are given in."""
    return boxes.centers[front, 0] > boxes.centers[back, 0]


def left_pairs(boxes: Boxes, left: np.ndarray, right: np.ndarray,
               tolerance: float = SIDE_TOLERANCE) -> np.ndarray:
    """toTheLeftOf for pairs, in the frame the boxes are given in."""
    delta = boxes.centers[left] - boxes.centers[right]
    return ((np.abs(delta[:, 0]) <= tolerance + _EPS) & (np.abs(delta[:, 2]) <= tolerance + _EPS)
            & (delta[:, 1] > 0))


def in_view(boxes: Boxes, viewpoint: np.ndarray | None) -> Boxes:
    """The boxes expressed in a viewpoint's frame (unchanged for the map frame)."""
    if viewpoint is None:
        return boxes
    inverse = np.linalg.inv(np.asarray(viewpoint, dtype=float))
    rotation, shift = inverse[:3, :3], inverse[:3, 3]
    return Boxes(boxes.centers @ rotation.T + shift,
                 np.einsum("rc,ncd->nrd", rotation, boxes.rotations), boxes.halves)


def _pair(a: Box, b: Box, viewpoint: np.ndarray | None = None) -> Boxes:
    return in_view(Boxes.of([a, b]), viewpoint)


_A, _B = np.array([0]), np.array([1])


def inside(inner: Box, outer: Box, slack: float = CONTAINMENT_SLACK) -> bool:
    """in-ContGeneric: every corner of ``inner`` is inside ``outer`` grown by ``slack``."""
    return bool(inside_pairs(_pair(inner, outer), _A, _B, slack)[0])


def in_center(inner: Box, outer: Box, tolerance: float = CENTER_TOLERANCE) -> bool:
    """inCenterOf: ``inner`` is inside ``outer``, its centre near ``outer``'s on every axis."""
    boxes = _pair(inner, outer)
    return bool(inside_pairs(boxes, _A, _B)[0] and in_center_pairs(boxes, _A, _B, tolerance)[0])


def on_top(upper: Box, lower: Box, tolerance: float = ON_TOLERANCE) -> bool:
    """on-Physical: ``upper`` rests on ``lower``."""
    return bool(on_pairs(_pair(upper, lower), _A, _B, tolerance)[0])


def above(upper: Box, lower: Box, viewpoint: np.ndarray | None = None) -> bool:
    """aboveOf: ``upper``'s centre is over ``lower``'s footprint and higher than its centre."""
    return bool(above_pairs(_pair(upper, lower, viewpoint), _A, _B)[0])


def in_front(front: Box, back: Box, viewpoint: np.ndarray | None = None) -> bool:
    """inFrontOf-Generally: ``front``'s centre is nearer the viewer (larger view x)."""
    return bool(in_front_pairs(_pair(front, back, viewpoint), _A, _B)[0])


def left_of(left: Box, right: Box, viewpoint: np.ndarray | None = None,
            tolerance: float = SIDE_TOLERANCE) -> bool:
    """toTheLeftOf: level with each other, and ``left`` further along the view's y axis."""
    return bool(left_pairs(_pair(left, right, viewpoint), _A, _B, tolerance)[0])


def distance(a: Box, b: Box) -> float:
    """The distance between the boxes' closest points (0 when they touch or overlap).

    Exact for boxes rotated about z: the footprints' distance combined with the
    vertical gap.
    """
    horizontal = float(shapely.distance(a.footprint, b.footprint))
    vertical = max(0.0, a.bottom - b.top, b.bottom - a.top)
    return float(np.hypot(horizontal, vertical))


def near(a: Box, b: Box, threshold: float = NEAR_DISTANCE) -> bool:
    """near: the boxes come within ``threshold`` of each other."""
    return distance(a, b) <= threshold + _EPS
