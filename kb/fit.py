"""Does an object fit into a container? (``fits(Obj, Container)``)

The container's interior is its box less ``WALL_CLEARANCE`` on each axis (walls,
and room for a gripper). The object fits when its box fits the interior standing
up, turned about the vertical axis by any multiple of 90 degrees, or, for classes
marked ``homekb:mayLieDown``, lying on a side; and when its volume is at most the
free volume: ``FILL_LIMIT`` of the interior less what is already inside (the
objects the computables find ``in-ContGeneric`` of it). The volume test is rough
on purpose: real packing is not solved here.

An object without a size of its own is measured by its class's typical size
(``homekb:typicalDepth``, ``typicalWidth``, ``typicalHeight``).
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import permutations

from rdflib import RDF, RDFS, URIRef

from homekb.kb.computables import IN, relations_of, subclasses
from homekb.kb.errors import InputError
from homekb.kb.namespaces import HOMEKB, KNOWROB, local_name
from homekb.kb.store import KnowledgeBase

WALL_CLEARANCE = 0.02
FILL_LIMIT = 0.7

Size = tuple[float, float, float]


@dataclass(frozen=True)
class Fit:
    """The answer of :func:`fits`: whether, how (orientation), and why not."""

    fits: bool
    orientation: str | None
    reason: str
    free_volume: float


def object_size(kb: KnowledgeBase, obj: URIRef) -> Size | None:
    """The object's (depth, width, height), from its own size or its class's typical size."""
    own = [kb.value(obj, p) for p in (KNOWROB.depthOfObject, KNOWROB.widthOfObject,
                                      KNOWROB.heightOfObject)]
    if all(v is not None for v in own):
        return tuple(float(v) for v in own)  # type: ignore[return-value, arg-type]
    for cls in [obj, *kb.dataset.objects(obj, RDF.type)]:
        size = typical_size(kb, cls)
        if size is not None:
            return size
    return None


def typical_size(kb: KnowledgeBase, cls: URIRef) -> Size | None:
    """A class's typical size, inherited from its nearest superclass that has one."""
    frontier, seen = [cls], {cls}
    while frontier:
        current = frontier.pop(0)
        values = [kb.value(current, p) for p in (HOMEKB.typicalDepth, HOMEKB.typicalWidth,
                                                 HOMEKB.typicalHeight)]
        if all(v is not None for v in values):
            return tuple(float(v) for v in values)  # type: ignore[return-value, arg-type]
        for parent in kb.dataset.objects(current, RDFS.subClassOf):
            if isinstance(parent, URIRef) and parent not in seen:
                seen.add(parent)
                frontier.append(parent)
    return None


def may_lie_down(kb: KnowledgeBase, obj: URIRef) -> bool:
    """Whether the object's classes allow storing it lying on a side."""
    lying = subclasses(kb, [c for c, _, v in kb.dataset.triples((None, HOMEKB.mayLieDown, None))
                            if str(v).lower() in ("true", "1")])
    return any(t in lying for t in [obj, *kb.dataset.objects(obj, RDF.type)])


def orientation_that_fits(size: Size, interior: Size, may_lie: bool) -> str | None:
    """How a box of ``size`` fits a box of ``interior``: upright, turned, lying, or None."""
    depth, width, height = size
    inner_d, inner_w, inner_h = interior
    if height <= inner_h:
        if depth <= inner_d and width <= inner_w:
            return "upright"
        if width <= inner_d and depth <= inner_w:
            return "upright, turned 90 degrees"
    if may_lie:
        for d, w, h in permutations(size):
            if h != height and d <= inner_d and w <= inner_w and h <= inner_h:
                return "lying down"
    return None


def fits(kb: KnowledgeBase, obj: URIRef, container: URIRef) -> Fit:
    """Whether ``obj`` fits into ``container`` now, taking what is inside into account."""
    size = object_size(kb, obj)
    if size is None:
        raise InputError(f"{local_name(str(obj))} has no size and its class no typical size")
    box = object_size(kb, container)
    if box is None or min(box) <= 0:
        raise InputError(f"container {local_name(str(container))} has no usable size")
    interior = tuple(max(0.0, v - WALL_CLEARANCE) for v in box)
    volume = size[0] * size[1] * size[2]
    relations_of(kb).refresh()
    used = 0.0
    for inner in kb.derived.subjects(IN, container):
        if inner == obj:
            continue
        inner_size = object_size(kb, inner)  # type: ignore[arg-type]
        if inner_size is not None:
            used += inner_size[0] * inner_size[1] * inner_size[2]
    free = FILL_LIMIT * interior[0] * interior[1] * interior[2] - used
    orientation = orientation_that_fits(size, interior, may_lie_down(kb, obj))  # type: ignore[arg-type]
    name, where = local_name(str(obj)), local_name(str(container))
    if orientation is None:
        dims = " x ".join(f"{v:.2f}" for v in size)
        inner = " x ".join(f"{v:.2f}" for v in interior)
        return Fit(False, None, f"{name} ({dims} m) does not fit {where}'s interior "
                                f"({inner} m) in any allowed orientation", free)
    if volume > free:
        return Fit(False, orientation, f"{where} has {max(free, 0.0) * 1000:.1f} l free, "
                                       f"{name} needs {volume * 1000:.1f} l", free)
    return Fit(True, orientation, f"{name} fits {where} {orientation}", free)
