"""Articulated containers: which front opens a container, and moving it.

A container (a Drawer carcass, a Dishwasher, a Refrigerator ...) opens through a
joint (``PrismaticJoint`` or ``HingedJoint``) that is ``connectedTo-Rigidly`` both
the container and its moving front (a ``Door`` part), as in KnowRob's maps. The
front's handle is a ``Handle`` among its parts (or the container's). The joint's
``direction`` vector gives the axis (for a drawer: where it slides); without one,
a drawer slides out of the container's front face, its local -x.

:func:`set_joint` changes a joint's value and moves what moves with it: for a
drawer, the carcass box (the volume that holds things), its front with its handle,
and everything in it, so that ``in-ContGeneric`` follows the drawer; for a hinged
door, the door and its handle turn about the joint's axis when the joint has a
pose, and nothing inside moves.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from rdflib import RDF, URIRef

from homekb.kb.computables import IN, relations_of, subclasses
from homekb.kb.errors import InputError
from homekb.kb.namespaces import KNOWROB, local_name
from homekb.kb.store import KnowledgeBase

#: A container counts as open when its joint is past this share of its range.
OPEN_FRACTION = 0.5

PRISMATIC = "prismatic"
HINGED = "hinged"


@dataclass
class Opening:
    """How a container opens: its joint, moving front, handle and recorded trajectory."""

    container: URIRef
    joint: URIRef
    kind: str
    front: URIRef | None
    handle: URIRef | None
    limits: tuple[float, float]
    direction: np.ndarray | None
    trajectory: URIRef | None = None
    trajectory_points: list[tuple[URIRef, tuple[float, float, float]]] = field(
        default_factory=list)

    def to_dict(self) -> dict:
        return {
            "container": str(self.container), "joint": str(self.joint), "kind": self.kind,
            "front": None if self.front is None else str(self.front),
            "handle": None if self.handle is None else str(self.handle),
            "limits": list(self.limits),
            "direction": None if self.direction is None else self.direction.tolist(),
            "trajectory": None if self.trajectory is None else str(self.trajectory),
            "trajectory_points": [{"point": str(p), "position": list(xyz)}
                                  for p, xyz in self.trajectory_points],
        }


def _is_a(kb: KnowledgeBase, node: URIRef, cls: URIRef) -> bool:
    return any(t in subclasses(kb, [cls]) for t in kb.dataset.objects(node, RDF.type))


def parts(kb: KnowledgeBase, obj: URIRef) -> list[URIRef]:
    """All parts of ``obj`` (transitive ``properPhysicalParts``), nearest first."""
    found: list[URIRef] = []
    frontier = [obj]
    while frontier:
        current = frontier.pop(0)
        for part in kb.dataset.objects(current, KNOWROB.properPhysicalParts):
            if isinstance(part, URIRef) and part not in found and part != obj:
                found.append(part)
                frontier.append(part)
    return found


def trajectory_points(kb: KnowledgeBase, trajectory: URIRef
                      ) -> list[tuple[URIRef, tuple[float, float, float]]]:
    """The points of an ``ArmTrajectory`` in order, each with its position.

    Points are ordered by the time of the perception that posed them, then by the
    number in their name (KnowRob's recorded points carry both in order).
    """
    entries = []
    for point in kb.dataset.objects(trajectory, KNOWROB.pointOnTrajectory):
        if not isinstance(point, URIRef):
            continue
        pose = kb.pose(point)
        position = (float("nan"),) * 3 if pose is None else tuple(float(v) for v in pose[:3, 3])
        stamps = [kb._event_time(e) for e in kb.dataset.subjects(KNOWROB.objectActedOn, point)]
        entries.append(((max(stamps, default=float("-inf")), _natural_key(str(point))),
                        point, position))
    entries.sort(key=lambda entry: entry[0])
    return [(point, position) for _, point, position in entries]  # type: ignore[misc]


def _natural_key(name: str) -> tuple:
    digits = "".join(ch if ch.isdigit() else " " for ch in local_name(name)).split()
    return (local_name(name).rstrip("0123456789"), int(digits[-1]) if digits else -1, name)


def _vector(kb: KnowledgeBase, node: URIRef) -> np.ndarray | None:
    values = [kb.value(node, p) for p in (KNOWROB.vectorX, KNOWROB.vectorY, KNOWROB.vectorZ)]
    if any(v is None for v in values):
        return None
    vector = np.array([float(v) for v in values])  # type: ignore[arg-type]
    norm = np.linalg.norm(vector)
    return vector / norm if norm > 0 else None


def openings(kb: KnowledgeBase, container: URIRef) -> list[Opening]:
    """The ways ``container`` opens (usually one), found through its joints.

    Cached until the KB changes: grounding "the open drawer" asks it of every drawer
    (4 ms each on the demo home). Each call gets its own list.
    """
    known = kb.derived_cache("openings")
    if container not in known:
        known[container] = _find_openings(kb, container)
    return list(known[container])


def _find_openings(kb: KnowledgeBase, container: URIRef) -> list[Opening]:
    prismatic, hinged = KNOWROB.PrismaticJoint, KNOWROB.HingedJoint
    candidates = {container, *parts(kb, container)}
    joints = []
    for joint in set(kb.dataset.subjects(KNOWROB["connectedTo-Rigidly"], container)) | {
            p for p in parts(kb, container) if _is_a(kb, p, KNOWROB["Joint-Physical"])
            or _is_a(kb, p, prismatic) or _is_a(kb, p, hinged)}:
        if isinstance(joint, URIRef) and (_is_a(kb, joint, prismatic) or _is_a(kb, joint, hinged)):
            joints.append(joint)
    result = []
    trajectory = kb.value(container, KNOWROB.openingTrajectory)
    for joint in sorted(set(joints), key=str):
        kind = PRISMATIC if _is_a(kb, joint, prismatic) else HINGED
        linked = [o for o in kb.dataset.objects(joint, KNOWROB["connectedTo-Rigidly"])
                  if o != container and isinstance(o, URIRef)]
        front = next((o for o in linked if o in candidates), linked[0] if linked else None)
        handle = None
        for holder in ([front] if front is not None else []) + [container]:
            handle = next((p for p in parts(kb, holder) if _is_a(kb, p, KNOWROB.Handle)), None)
            if handle is not None:
                break
        low, high = kb.joint_limits(joint)
        direction_node = kb.value(joint, KNOWROB.direction)
        direction = None if direction_node is None else _vector(kb, direction_node)  # type: ignore[arg-type]
        points = [] if trajectory is None else trajectory_points(kb, trajectory)  # type: ignore[arg-type]
        result.append(Opening(container, joint, kind, front, handle,
                              (0.0 if low is None else low, 0.0 if high is None else high),
                              direction, trajectory, points))  # type: ignore[arg-type]
    return result


def current_value(kb: KnowledgeBase, joint: URIRef) -> float:
    """The joint's value; a joint never moved sits at its lower limit (closed)."""
    value = kb.joint_value(joint)
    if value is not None:
        return value
    low, _ = kb.joint_limits(joint)
    return 0.0 if low is None else low


def is_open(kb: KnowledgeBase, opening: Opening) -> bool:
    """Whether the container is open: its joint past ``OPEN_FRACTION`` of its range."""
    low, high = opening.limits
    if high <= low:
        return False
    return current_value(kb, opening.joint) >= low + OPEN_FRACTION * (high - low)


def container_is_open(kb: KnowledgeBase, container: URIRef) -> bool:
    """A container with no joint is always open (a shelf, a bin); else any opening open."""
    found = openings(kb, container)
    return not found or any(is_open(kb, o) for o in found)


def _shift(kb: KnowledgeBase, obj: URIRef, transform: np.ndarray) -> None:
    pose = kb.pose(obj)
    if pose is not None:
        kb.set_pose(obj, transform @ pose)


def set_joint(kb: KnowledgeBase, joint: URIRef, value: float) -> list[URIRef]:
    """Set a joint's value and move everything that moves with it; return what moved."""
    container = next((c for c in kb.dataset.objects(joint, KNOWROB["connectedTo-Rigidly"])
                      if any(o.joint == joint for o in openings(kb, c))), None)  # type: ignore[arg-type]
    if container is None:
        raise InputError(f"{local_name(str(joint))} is not a joint of any container")
    opening = next(o for o in openings(kb, container) if o.joint == joint)  # type: ignore[arg-type]
    old = current_value(kb, joint)
    relations = relations_of(kb)
    relations.refresh()
    moved: list[URIRef] = []
    with kb.transaction():
        kb.set_joint_value(joint, value)
        delta = value - old
        transform = np.eye(4)
        if opening.kind == PRISMATIC:
            direction = opening.direction
            if direction is None:
                pose = kb.pose(container)  # type: ignore[arg-type]
                direction = (np.array([-1.0, 0.0, 0.0]) if pose is None
                             else pose[:3, :3] @ np.array([-1.0, 0.0, 0.0]))
            transform[:3, 3] = delta * direction
            carried = {container, *kb.derived.subjects(IN, container)}
        else:
            joint_pose = kb.pose(joint)
            if joint_pose is None:
                return moved
            axis = opening.direction if opening.direction is not None else np.array([0, 0, 1.0])
            from homekb.kb.geometry import rotation_about

            turn = np.eye(4)
            turn[:3, :3] = rotation_about(axis, delta)
            pivot = joint_pose[:3, 3]
            to_pivot, back = np.eye(4), np.eye(4)
            to_pivot[:3, 3], back[:3, 3] = -pivot, pivot
            transform = back @ turn @ to_pivot
            carried = set()
        if opening.front is not None:
            carried |= {opening.front, *parts(kb, opening.front)}
        for obj in sorted(carried, key=str):
            if obj == joint:
                continue
            _shift(kb, obj, transform)  # type: ignore[arg-type]
            moved.append(obj)  # type: ignore[arg-type]
    return moved
