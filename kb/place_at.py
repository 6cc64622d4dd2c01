"""Tasks from a pointed placement (``homekb place-at``), MISSION.md section 1.

A person "drags" an object to a release point. homekb describes the target
qualitatively (the innermost container whose box holds the point: "in Drawer13";
else the highest surface under the point: "on CounterTop205"), checks it against
the storage knowledge (a warning when it is not a storage place for the object),
checks that the object fits, and derives the steps the request implies: a target
inside a closed container is opened first (naming the front to pull, its handle,
and the recorded opening trajectory or the joint limits), then the object is
placed, then the container is closed again. The result is a structured task
(:meth:`PlacementTask.to_dict`) that the planner takes as a goal.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from rdflib import URIRef

from homekb.kb.articulation import container_is_open, openings
from homekb.kb.computables import relations_of
from homekb.kb.errors import InputError
from homekb.kb.fit import fits
from homekb.kb.namespaces import local_name
from homekb.kb.spatial import Box
from homekb.kb.storage import storage_classes_for, storage_reasons
from homekb.kb.store import KnowledgeBase

#: How far outside all furniture a release point may be and still be in the map.
MAP_MARGIN = 0.5
#: How far above a surface a release point may be for the object to land on it.
DROP_HEIGHT = 1.0


@dataclass
class PlacementTask:
    """The interpretation of a release point and the steps it implies."""

    object: URIRef
    point: tuple[float, float, float]
    relation: str | None = None
    target: URIRef | None = None
    storage_ok: bool | None = None
    storage_reasons: list[str] = field(default_factory=list)
    fits: bool | None = None
    fit_reason: str = ""
    warnings: list[str] = field(default_factory=list)
    steps: list[dict] = field(default_factory=list)

    @property
    def description(self) -> str:
        if self.target is None:
            return "on the floor"
        return f"{self.relation} {local_name(str(self.target))}"

    def to_dict(self) -> dict:
        return {
            "object": str(self.object), "point": list(self.point),
            "description": self.description, "relation": self.relation,
            "target": None if self.target is None else str(self.target),
            "storage_ok": self.storage_ok, "storage_reasons": self.storage_reasons,
            "fits": self.fits, "fit_reason": self.fit_reason,
            "warnings": self.warnings, "steps": self.steps,
        }


def _locate(kb: KnowledgeBase, point: np.ndarray, exclude: URIRef
            ) -> tuple[str | None, URIRef | None]:
    relations = relations_of(kb)
    holders, surfaces = [], []
    for obj in relations.objects():
        if obj == exclude:
            continue
        box = relations.box(obj)
        if box is None:
            continue
        if relations.is_container(obj) and box.contains_points(point[None, :])[0]:
            holders.append((float(np.prod(box.half)), obj))
        elif (box.top <= point[2] + 1e-6 and point[2] - box.top <= DROP_HEIGHT
              and _over(box, point)):
            surfaces.append((box.top, obj))
    if holders:
        return "in", min(holders, key=lambda h: (h[0], str(h[1])))[1]
    if surfaces:
        return "on", max(surfaces, key=lambda s: (s[0], str(s[1])))[1]
    return None, None


def _over(box: Box, point: np.ndarray) -> bool:
    flat = np.array([point[0], point[1], box.center[2]])
    return bool(box.contains_points(flat[None, :])[0])


def _inside_map(kb: KnowledgeBase, point: np.ndarray) -> bool:
    relations = relations_of(kb)
    boxes = [relations.box(o) for o in relations.objects()]
    corners = np.concatenate([b.corners for b in boxes if b is not None]) if boxes else None
    if corners is None:
        return False
    low, high = corners.min(axis=0) - MAP_MARGIN, corners.max(axis=0) + MAP_MARGIN
    low[2] = min(low[2], 0.0)
    return bool(np.all(point >= low) and np.all(point <= high))


def place_at(kb: KnowledgeBase, obj: URIRef, point: tuple[float, float, float]) -> PlacementTask:
    """Interpret releasing ``obj`` at ``point`` (map frame, metres) and derive the task."""
    position = np.asarray(point, dtype=float)
    if position.shape != (3,) or not np.all(np.isfinite(position)):
        raise InputError("a release point needs three finite numbers X Y Z")
    if not _inside_map(kb, position):
        raise InputError(f"release point ({', '.join(f'{v:g}' for v in point)}) is outside "
                         f"the map (more than {MAP_MARGIN} m away from all furniture)")
    task = PlacementTask(obj, tuple(float(v) for v in position))  # type: ignore[arg-type]
    task.relation, task.target = _locate(kb, position, obj)
    name = local_name(str(obj))
    if task.target is None:
        task.warnings.append(f"{name} would be released onto the floor")
        return task
    target_name = local_name(str(task.target))
    reasons = storage_reasons(kb, task.target, obj)
    task.storage_reasons = [str(r) for r in reasons]
    task.storage_ok = bool(reasons)
    if not reasons:
        kinds = sorted({local_name(str(c)) for c, _ in storage_classes_for(kb, obj)})
        belongs = f"; it belongs in a {' or '.join(kinds)}" if kinds else ""
        task.warnings.append(f"{target_name} is not a storage place for {name}{belongs}: "
                             "did you mean another place?")
    if task.relation == "in":
        answer = fits(kb, obj, task.target)
        task.fits, task.fit_reason = answer.fits, answer.reason
        if not answer.fits:
            task.warnings.append(answer.reason)
        closed = [o for o in openings(kb, task.target)
                  if not container_is_open(kb, task.target)]
        for opening in closed[:1]:
            step = {"action": "open", **opening.to_dict()}
            task.steps.append(step)
        task.steps.append({"action": "place-in", "object": str(obj),
                           "container": str(task.target)})
        for opening in closed[:1]:
            task.steps.append({"action": "close", "container": str(task.target),
                               "joint": str(opening.joint),
                               "front": None if opening.front is None else str(opening.front)})
    else:
        task.steps.append({"action": "place-on", "object": str(obj),
                           "surface": str(task.target)})
    return task
