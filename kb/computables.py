"""Topological relations kept in the derived graph, updated incrementally.

:class:`SpatialRelations` watches the KB's change record. A change to an object's
pose, size or type marks that object dirty; before the next query
(:meth:`KnowledgeBase.refresh`) only the relations of dirty objects are
recomputed, against the objects whose bounds come near them. The relations
(``in-ContGeneric``, ``on-Physical``, ``inCenterOf``) are written to the derived
graph through the KB's write API, so SPARQL and the Prolog mirror see them like
asserted triples. A whole-map computation finds candidate pairs with shapely's
STRtree over the objects' footprints, so it costs O(n log n) plus the pairs found.

Objects without a pose or with a missing or zero size take no part, with one
warning each in ``kb.warnings`` (KnowRob's maps have doors of depth 0).
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np
import shapely
from rdflib import RDF, RDFS, URIRef
from rdflib.term import Node

from homekb.kb import spatial
from homekb.kb.namespaces import DERIVED_GRAPH, KNOWROB, MATRIX_PROPERTIES, ONTOLOGY_GRAPH
from homekb.kb.store import Change, KnowledgeBase, time_of

IN = KNOWROB["in-ContGeneric"]
ON = KNOWROB["on-Physical"]
CENTER = KNOWROB["inCenterOf"]
TOPOLOGICAL = (IN, ON, CENTER)
DIMENSIONS = (KNOWROB.depthOfObject, KNOWROB.widthOfObject, KNOWROB.heightOfObject)

#: Classes whose individuals can contain things (with their subclasses).
CONTAINER_CLASSES = (KNOWROB.Container, KNOWROB.ContainerArtifact, KNOWROB["Box-Container"],
                     KNOWROB.StorageConstruct)

# How far apart two boxes' bounds may be and still stand in a topological relation.
_MARGIN = max(spatial.CONTAINMENT_SLACK, spatial.ON_TOLERANCE) + 1e-6

#: Supports whose tops differ by less than this count as equally high (metres).
SUPPORT_TIE = 0.01

_POSE_PREDICATES = {KNOWROB.objectActedOn, KNOWROB.eventOccursAt, KNOWROB.startTime}


def subclasses(kb: KnowledgeBase, roots: Iterable[Node]) -> set[Node]:
    """The classes ``roots`` and all their subclasses (transitive ``rdfs:subClassOf``)."""
    found = set(roots)
    frontier = list(found)
    while frontier:
        current = frontier.pop()
        for sub in kb.dataset.subjects(RDFS.subClassOf, current):
            if sub not in found:
                found.add(sub)
                frontier.append(sub)
    return found


class SpatialRelations:
    """Maintains the topological relations of a KB in its derived graph."""

    def __init__(self, kb: KnowledgeBase) -> None:
        self.kb = kb
        self._dirty: set[Node] = set()
        self._full = True
        self._ids: list[URIRef] = []
        self._row: dict[URIRef, int] = {}
        self._boxes: spatial.Boxes = spatial.Boxes(np.zeros((0, 3)), np.zeros((0, 3, 3)),
                                                   np.zeros((0, 3)))
        self._container = np.zeros(0, dtype=bool)
        self._warned: set[URIRef] = set()
        self._container_classes: set[Node] | None = None
        self._parts_cache = {}
        self._joint_classes: set[Node] | None = None
        kb.subscribe(self._on_change)
        kb.add_refresher(self.refresh)

    # ---------------------------------------------------------- change tracking
    def _on_change(self, change: Change) -> None:
        if change.graph == DERIVED_GRAPH:
            return
        predicate = change.predicate
        if change.graph == ONTOLOGY_GRAPH:
            if predicate in (RDFS.subClassOf, RDF.type):
                self._container_classes = None
                self._full = True
            return
        if predicate in MATRIX_PROPERTIES:
            for event in self.kb.dataset.subjects(KNOWROB.eventOccursAt, change.subject):
                self._dirty.update(self.kb.dataset.objects(event, KNOWROB.objectActedOn))
        elif predicate == KNOWROB.objectActedOn:
            self._dirty.add(change.object)
        elif predicate in _POSE_PREDICATES:
            self._dirty.update(self.kb.dataset.objects(change.subject, KNOWROB.objectActedOn))
        elif predicate in DIMENSIONS or predicate == RDF.type:
            self._dirty.add(change.subject)

    # ------------------------------------------------------------------ refresh
    def refresh(self) -> None:
        """Bring the derived topological relations up to date."""
        self._parts_cache: dict[Node, set[Node]] = {}
        if self._full or len(self._dirty) > max(64, len(self._ids) // 4):
            self.recompute_all()
        elif self._dirty:
            dirty = [d for d in self._dirty if isinstance(d, URIRef)]
            self._dirty.clear()
            self._update(dirty)

    def recompute_all(self) -> None:
        """Compute every topological relation from scratch (the first time, or after a reset)."""
        self._full = False
        self._dirty.clear()
        self._container_classes = None
        objects, boxes = self._read_all_boxes()
        self._ids = objects
        self._row = {obj: k for k, obj in enumerate(objects)}
        self._boxes = boxes
        self._container = self._containers(objects)
        first, second = self._candidate_pairs_all()
        wanted = self._relations(first, second)
        existing = {t for p in TOPOLOGICAL for t in self.kb.derived.triples((None, p, None))}
        self._apply(existing - wanted, wanted - existing)

    def _update(self, dirty: list[URIRef]) -> None:
        for obj in dirty:
            self._set_box(obj, self._read_box(obj))
        rows = np.array([self._row[o] for o in dirty if o in self._row], dtype=int)
        wanted: set[tuple[Node, Node, Node]] = set()
        touched = set(dirty)
        if len(rows):
            # Neighbours too: whether a neighbour rests *directly* on something
            # depends on all of its supports, one of which may be a dirty object.
            first, second = self._candidate_pairs(rows)
            related = [self._row[o] for o in self._related(dirty) if o in self._row]
            rows = np.unique(np.concatenate([rows, second, np.array(related, dtype=int)]))
            touched.update(self._ids[r] for r in rows)
            first, second = self._candidate_pairs(rows)
            wanted = self._relations(first, second, on_subjects=rows)
        # Only objects in `touched` had all their supports among the pairs, so only
        # their on-Physical triples are replaced; in and in-centre go both ways.
        existing = set()
        for obj in touched:
            for predicate in TOPOLOGICAL:
                existing.update(self.kb.derived.triples((obj, predicate, None)))
                if predicate != ON:
                    existing.update(self.kb.derived.triples((None, predicate, obj)))
        self._apply(existing - wanted, wanted - existing)

    def _related(self, objects: list[URIRef]) -> set[Node]:
        """Objects that stand in a derived relation with any of ``objects`` now."""
        found: set[Node] = set()
        for obj in objects:
            for predicate in TOPOLOGICAL:
                found.update(self.kb.derived.objects(obj, predicate))
                found.update(self.kb.derived.subjects(predicate, obj))
        return found

    def _apply(self, removed: set, added: set) -> None:
        for s, p, o in removed:
            self.kb.forget(s, p, o, graph=DERIVED_GRAPH)
        for s, p, o in sorted(added):
            self.kb.tell(s, p, o, graph=DERIVED_GRAPH)

    # ------------------------------------------------------------ candidate pairs
    def _candidate_pairs_all(self) -> tuple[np.ndarray, np.ndarray]:
        boxes = self._boxes
        if len(boxes) < 2:
            return np.zeros(0, dtype=int), np.zeros(0, dtype=int)
        rectangles = shapely.box(boxes.mins[:, 0] - _MARGIN, boxes.mins[:, 1] - _MARGIN,
                                 boxes.maxs[:, 0] + _MARGIN, boxes.maxs[:, 1] + _MARGIN)
        tree = shapely.STRtree(rectangles)
        first, second = tree.query(rectangles, predicate="intersects")
        keep = first != second
        first, second = first[keep], second[keep]
        vertical = ((boxes.mins[first, 2] <= boxes.maxs[second, 2] + _MARGIN)
                    & (boxes.mins[second, 2] <= boxes.maxs[first, 2] + _MARGIN))
        return first[vertical], second[vertical]

    def _candidate_pairs(self, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Ordered pairs (both directions) between ``rows`` and boxes whose bounds meet theirs."""
        boxes = self._boxes
        overlap = np.all((boxes.mins[None, :, :] <= boxes.maxs[rows][:, None, :] + _MARGIN)
                         & (boxes.mins[rows][:, None, :] <= boxes.maxs[None, :, :] + _MARGIN),
                         axis=2)
        overlap[np.arange(len(rows)), rows] = False
        which, other = np.nonzero(overlap)
        mine = rows[which]
        return np.concatenate([mine, other]), np.concatenate([other, mine])

    def _relations(self, first: np.ndarray, second: np.ndarray,
                   on_subjects: np.ndarray | None = None) -> set[tuple[Node, Node, Node]]:
        """The relations first[k] REL second[k] that hold, as triples.

        With ``on_subjects``, on-Physical is only reported for those upper objects
        (the ones whose every candidate support is among the pairs).
        """
        if len(first) == 0:
            return set()
        boxes, ids = self._boxes, self._ids
        found: set[tuple[Node, Node, Node]] = set()
        containers = self._container[second]
        inside = np.zeros(len(first), dtype=bool)
        inside[containers] = spatial.inside_pairs(boxes, first[containers], second[containers])
        centered = spatial.in_center_pairs(boxes, first, second) & inside
        on = spatial.on_pairs(boxes, first, second)
        if on_subjects is not None:
            on &= np.isin(first, on_subjects)
        on &= _directly_on(boxes, first, second, on)
        for mask, predicate in ((inside, IN), (centered, CENTER), (on, ON)):
            for a, b in zip(first[mask], second[mask], strict=True):
                if predicate is ON or ids[a] not in self._parts_of(ids[b]):
                    found.add((ids[a], predicate, ids[b]))
        return found

    def _parts_of(self, whole: URIRef) -> set[Node]:
        """The transitive parts of ``whole``: its own front and handle are not 'in' it."""
        cached = self._parts_cache.get(whole)
        if cached is not None:
            return cached
        found: set[Node] = set()
        frontier: list[Node] = [whole]
        while frontier:
            for part in self.kb.dataset.objects(frontier.pop(), KNOWROB.properPhysicalParts):
                if part not in found:
                    found.add(part)
                    frontier.append(part)
        self._parts_cache[whole] = found
        return found

    # ----------------------------------------------------------------- geometry
    def _containers(self, objects: list[URIRef]) -> np.ndarray:
        if self._container_classes is None:
            self._container_classes = subclasses(self.kb, CONTAINER_CLASSES)
        classes = self._container_classes
        return np.array([any(t in classes for t in self.kb.dataset.objects(o, RDF.type))
                         for o in objects], dtype=bool)

    def _warn(self, obj: URIRef, reason: str) -> None:
        if self._joint_classes is None:
            self._joint_classes = subclasses(self.kb, [KNOWROB["Joint-Physical"]])
        if any(t in self._joint_classes for t in self.kb.dataset.objects(obj, RDF.type)):
            return  # joints have no extent in KnowRob's maps; nothing to warn about
        if obj not in self._warned:
            self._warned.add(obj)
            self.kb.warnings.append(f"{obj}: {reason}; left out of spatial relations")

    def _dimensions(self, obj: URIRef) -> tuple[float, float, float] | None:
        values = []
        for prop in DIMENSIONS:
            literal = self.kb.value(obj, prop)
            try:
                values.append(float(literal))  # type: ignore[arg-type]
            except (TypeError, ValueError):
                return None
        return values[0], values[1], values[2]

    def _read_box(self, obj: URIRef) -> spatial.Box | None:
        size = self._dimensions(obj)
        if size is None:
            return None
        if min(size) <= 0:
            self._warn(obj, "has a zero size")
            return None
        pose = self.kb.pose(obj)
        if pose is None:
            return None
        return spatial.Box.from_pose(pose, *size)

    def _read_all_boxes(self) -> tuple[list[URIRef], spatial.Boxes]:
        """Every object with a size and a pose, read column by column in a few passes.

        Follows :meth:`KnowledgeBase.pose`: the latest perception by start time,
        ties broken by event and matrix IRI, matrices with a missing entry skipped.
        Poses and sizes are map facts, so only the map graph is read (rdflib's
        union view over all graphs is several times slower).
        """
        dataset = self.kb.map

        def column(predicate: Node) -> dict[Node, list[Node]]:
            values: dict[Node, list[Node]] = {}
            for subject, _, value in dataset.triples((None, predicate, None)):
                values.setdefault(subject, []).append(value)
            return values

        def numbers(predicate: Node) -> dict[Node, float]:
            values: dict[Node, float] = {}
            for subject, _, value in dataset.triples((None, predicate, None)):
                try:
                    values.setdefault(subject, float(value))  # type: ignore[arg-type]
                except (TypeError, ValueError):
                    continue
            return values

        entries = [numbers(p) for p in MATRIX_PROPERTIES]
        starts = column(KNOWROB.startTime)
        occurs = column(KNOWROB.eventOccursAt)
        latest: dict[Node, tuple[tuple[float, str, str], Node]] = {}
        for event, objects in column(KNOWROB.objectActedOn).items():
            when = max((time_of(p) for p in starts.get(event, ())), default=float("-inf"))
            for matrix in occurs.get(event, ()):
                if not all(matrix in entry for entry in entries):
                    continue
                key = (when, str(event), str(matrix))
                for obj in objects:
                    if obj not in latest or key > latest[obj][0]:
                        latest[obj] = (key, matrix)
        sizes = [numbers(p) for p in DIMENSIONS]
        objects: list[URIRef] = []
        matrices, halves = [], []
        for obj in sorted(latest, key=str):
            if not isinstance(obj, URIRef) or not all(obj in size for size in sizes):
                continue
            size = [size[obj] for size in sizes]
            if min(size) <= 0:
                self._warn(obj, "has a zero size")
                continue
            node = latest[obj][1]
            objects.append(obj)
            matrices.append([entry[node] for entry in entries])
            halves.append(size)
        if not objects:
            return [], spatial.Boxes(np.zeros((0, 3)), np.zeros((0, 3, 3)), np.zeros((0, 3)))
        poses = np.array(matrices, dtype=float).reshape(-1, 4, 4)
        u, _, vt = np.linalg.svd(poses[:, :3, :3])  # nearest rotations, as Box.from_pose
        flip = np.linalg.det(u @ vt) < 0
        u[flip, :, -1] *= -1
        return objects, spatial.Boxes(poses[:, :3, 3], u @ vt, np.array(halves) / 2.0)

    def _set_box(self, obj: URIRef, box: spatial.Box | None) -> None:
        """Insert, replace or remove one object's row in the box arrays."""
        row = self._row.get(obj)
        if box is None:
            if row is None:
                return
            last = len(self._ids) - 1
            keep = np.ones(len(self._ids), dtype=bool)
            keep[row] = False
            moved = self._ids[last]
            self._ids[row] = moved
            self._row[moved] = row
            self._ids.pop()
            del self._row[obj]
            order = np.arange(len(keep))
            order[row] = last
            order = order[:last]
            b = self._boxes
            self._boxes = spatial.Boxes(b.centers[order], b.rotations[order], b.halves[order])
            self._container = self._container[order]
            return
        single = spatial.Boxes.of([box])
        container = self._containers([obj])
        b = self._boxes
        if row is None:
            self._row[obj] = len(self._ids)
            self._ids.append(obj)
            self._boxes = spatial.Boxes(np.concatenate([b.centers, single.centers]),
                                        np.concatenate([b.rotations, single.rotations]),
                                        np.concatenate([b.halves, single.halves]))
            self._container = np.concatenate([self._container, container])
        else:
            for name in ("centers", "rotations", "halves", "corners", "bottoms", "tops",
                         "mins", "maxs", "upright"):
                getattr(b, name)[row] = getattr(single, name)[0]
            self._container[row] = container[0]

    # ------------------------------------------------------------------ lookups
    def box(self, obj: URIRef) -> spatial.Box | None:
        """The object's current box (after a refresh), or None if it takes no part."""
        self.refresh()
        row = self._row.get(obj)
        if row is None:
            return None
        b = self._boxes
        return spatial.Box(b.centers[row].copy(), b.rotations[row].copy(), b.halves[row].copy())

    def boxes(self) -> spatial.Boxes:
        """The current boxes of :meth:`objects`, in the same order (read-only)."""
        self.refresh()
        return self._boxes

    def is_container(self, obj: URIRef) -> bool:
        """Whether ``obj`` is an individual of a container class."""
        return bool(self._containers([obj])[0])

    def objects(self) -> list[URIRef]:
        """The objects that take part in spatial relations."""
        self.refresh()
        return list(self._ids)


def _directly_on(boxes: spatial.Boxes, upper: np.ndarray, lower: np.ndarray,
                 on: np.ndarray) -> np.ndarray:
    """Keep, for each upper object, only its highest supports (within ``SUPPORT_TIE``).

    A cup on a 2 cm counter top also touches, within the contact tolerance, the
    cupboard under the counter; it rests on the counter top only.
    """
    keep = on.copy()
    highest: dict[int, float] = {}
    for a, b in zip(upper[on], lower[on], strict=True):
        highest[a] = max(highest.get(a, -np.inf), boxes.tops[b])
    for k in np.flatnonzero(on):
        keep[k] = boxes.tops[lower[k]] >= highest[upper[k]] - SUPPORT_TIE
    return keep


def relations_of(kb: KnowledgeBase) -> SpatialRelations:
    """The KB's spatial relation maintainer, attached on first use."""
    existing = getattr(kb, "_spatial_relations", None)
    if existing is None:
        existing = SpatialRelations(kb)
        kb._spatial_relations = existing  # type: ignore[attr-defined]
    return existing
