"""The scene graph and the environment graph: networkx views of the KB, kept in step.

**Scene graph** (:class:`SceneGraph`, MISSION.md section 2): a ``networkx.DiGraph``
whose nodes are the map's rooms, landmarks (furniture, appliances, fixtures: root
individuals of ``homekb:Furnishing``), containers (landmarks or parts that open
through a joint), their parts (fronts, handles, joints) and everyday objects.
Node attributes: ``kind`` (``room``, ``landmark``, ``part``, ``object``), ``cls``
(the most specific asserted class), ``label``, ``centroid`` (x, y, z), ``mins`` /
``maxs`` (the axis-aligned box of the oriented box), ``size`` (depth, width,
height), ``container`` (opens through a joint) and ``room``. Edges point from the
child to its parent and carry a ``relation``: ``partOf`` (``properPhysicalParts``),
``in`` / ``on`` (the derived ``in-ContGeneric`` / ``on-Physical``) and ``inRoom``.

**Environment graph** (:class:`EnvironmentGraph`, section 3): a root, the rooms and
the landmarks, with ``contains`` (root to room), ``isIn`` (landmark to room) and
``isNear`` edges between landmarks whose footprint centres are at most
``NEAR_MAX`` metres apart (both directions, attribute ``distance``). Rooms are the
map's (``homekb:inRoom``, else the room whose box holds the landmark's centre);
a map without rooms gets them by k-means on the landmarks' x, y
(:func:`kmeans_rooms`), as Stretch-Compose does.

Both views are built from the KB on first use and rebuilt lazily after any change
to it (they listen to the KB's change record), so they never disagree with what
SPARQL and Prolog see. They are views: every update goes through the KB's write
API (:mod:`homekb.kb.observe`), never into the graphs.

>>> from homekb.kb.maps import open_kb
>>> from homekb.kb.namespaces import KNOWROB
>>> kb = open_kb(["demo"])
>>> sg = scene_graph(kb)
>>> sg.graph.edges[KNOWROB.Cup67, KNOWROB.Drawer13]["relation"]
'in'
>>> env = environment_graph(kb)
>>> env.room_of(KNOWROB.Sofa110) == KNOWROB.LivingRoom1
True
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import networkx as nx
import numpy as np
from rdflib import RDF, RDFS, URIRef

from homekb.kb.computables import IN, ON, relations_of, subclasses
from homekb.kb.namespaces import HOMEKB, KNOWROB, local_name
from homekb.kb.store import Change, KnowledgeBase

ROOM, LANDMARK, PART, OBJECT = "room", "landmark", "part", "object"

#: Landmarks farther apart than this (metres, footprint centres) are not near (the
#: spatial decay function of section 3 is zero beyond 3 m).
NEAR_MAX = 3.0

#: Classes that are never landmarks even when they stand in the map.
_NOT_LANDMARKS = (KNOWROB.WallOfAConstruction, KNOWROB.RoomInAConstruction,
                  KNOWROB["Joint-Physical"], HOMEKB.EverydayObject, KNOWROB.DoorwayCovering,
                  KNOWROB.Handle)


def most_specific(kb: KnowledgeBase, types: Iterable[URIRef]) -> URIRef | None:
    """Of an individual's asserted classes, one that no other of them is a superclass of.

    Ties are broken by IRI, so the answer is deterministic.
    """
    named = sorted({t for t in types if isinstance(t, URIRef)
                    and not str(t).startswith("http://www.w3.org/")}, key=str)
    if not named:
        return None
    best = [t for t in named
            if not any(o != t and t in _superclasses(kb, o) for o in named)]
    return (best or named)[0]


def _superclasses(kb: KnowledgeBase, cls: URIRef) -> set[URIRef]:
    cache = _cache(kb, "_superclass_cache")
    if cls in cache:
        return cache[cls]
    found: set[URIRef] = set()
    frontier = [cls]
    while frontier:
        current = frontier.pop()
        for parent in kb.dataset.objects(current, RDFS.subClassOf):
            if isinstance(parent, URIRef) and parent not in found:
                found.add(parent)
                frontier.append(parent)
    cache[cls] = found
    return found


def superclasses(kb: KnowledgeBase, cls: URIRef) -> set[URIRef]:
    """Every named superclass of ``cls`` (transitive ``rdfs:subClassOf``), cached per KB."""
    return set(_superclasses(kb, cls))


def _cache(kb: KnowledgeBase, name: str) -> dict:
    size = len(kb.ontology)
    cached = getattr(kb, name, None)
    if cached is None or cached[0] != size:
        cached = (size, {})
        setattr(kb, name, cached)
    return cached[1]


class SceneGraph:
    """The KB as a networkx scene graph, rebuilt lazily after changes (see module doc)."""

    def __init__(self, kb: KnowledgeBase) -> None:
        self.kb = kb
        self._graph: nx.DiGraph | None = None
        self.version = 0
        kb.subscribe(self._on_change)

    def _on_change(self, change: Change) -> None:
        if self._graph is not None:
            self._graph = None
            self.version += 1

    @property
    def graph(self) -> nx.DiGraph:
        """The current scene graph (rebuilt if the KB changed since it was last built)."""
        if self._graph is None:
            self._graph = self._build()
        return self._graph

    # ------------------------------------------------------------------ queries
    def nodes_of_kind(self, kind: str) -> list[URIRef]:
        """Nodes of one kind (``room``, ``landmark``, ``part``, ``object``), sorted by IRI."""
        g = self.graph
        return sorted((n for n, d in g.nodes(data=True) if d["kind"] == kind), key=str)

    def landmarks(self) -> list[URIRef]:
        """The landmarks: root furnishings with a box."""
        return self.nodes_of_kind(LANDMARK)

    def rooms(self) -> list[URIRef]:
        """The map's rooms."""
        return self.nodes_of_kind(ROOM)

    def objects(self) -> list[URIRef]:
        """The everyday objects (what is searched for)."""
        return self.nodes_of_kind(OBJECT)

    def room_at(self, xy: Sequence[float], rooms: Iterable[URIRef] | None = None
                ) -> URIRef | None:
        """The smallest room (of ``rooms``, default all) whose box holds the point."""
        candidates = self.rooms() if rooms is None else [r for r in rooms if r in self.graph]
        return _room_by_box(self.graph, candidates, xy)

    def has_furniture_in(self, area: URIRef) -> bool:
        """Whether a search could look anywhere in ``area``: a room with furniture in it,
        or a piece of furniture (or a part of one, a drawer)."""
        g = self.graph
        if area not in g:
            return False
        if g.nodes[area]["kind"] == ROOM:
            return any(d["kind"] in (LANDMARK, PART) and d.get("room") == area
                       for _, d in g.nodes(data=True))
        return g.nodes[area]["kind"] in (LANDMARK, PART)

    def instances_of(self, cls: URIRef) -> list[URIRef]:
        """Everyday objects that are individuals of ``cls`` or of a subclass of it."""
        wanted = subclasses(self.kb, [cls])
        g = self.graph
        return [n for n in self.objects() if g.nodes[n]["classes"] & wanted]

    def parent(self, node: URIRef, relations: Sequence[str] = ("in", "on")) -> URIRef | None:
        """The node's parent by the first of ``relations`` it has (innermost container
        first: of several containers, the smallest)."""
        g = self.graph
        if node not in g:
            return None
        for relation in relations:
            parents = [p for p in g.successors(node) if g.edges[node, p]["relation"] == relation]
            if parents:
                return min(parents, key=lambda p: (float(np.prod(g.nodes[p]["size"])), str(p)))
        return None

    def landmark_of(self, node: URIRef) -> URIRef | None:
        """The landmark that holds or supports ``node`` (following in, on and part-of
        upwards), or the landmark whose box is nearest when nothing holds it."""
        g = self.graph
        if node not in g:
            return None
        seen = {node}
        current = node
        while True:
            if g.nodes[current]["kind"] == LANDMARK:
                return current
            parent = self.parent(current, ("in", "on", "partOf"))
            if parent is None or parent in seen:
                break
            seen.add(parent)
            current = parent
        return self.nearest_landmark(g.nodes[node]["centroid"])

    def nearest_landmark(self, point: Sequence[float]) -> URIRef | None:
        """The landmark whose box is nearest to ``point`` (x, y, z)."""
        best, best_d = None, math.inf
        p = np.asarray(point, dtype=float)
        for lm in self.landmarks():
            d = _box_distance(p, self.graph.nodes[lm]["mins"], self.graph.nodes[lm]["maxs"])
            if d < best_d - 1e-12:
                best, best_d = lm, d
        return best

    def containers_of(self, landmark: URIRef) -> list[URIRef]:
        """The landmark itself if it opens through a joint, and its parts that do."""
        g = self.graph
        found = [landmark] if g.nodes[landmark]["container"] else []
        for part in nx.ancestors(g.subgraph([n for n in g if n == landmark or
                                             g.nodes[n]["kind"] == PART]), landmark):
            if g.nodes[part]["container"]:
                found.append(part)
        return sorted(set(found), key=str)

    # -------------------------------------------------------------------- build
    def _build(self) -> nx.DiGraph:
        kb = self.kb
        relations = relations_of(kb)
        relations.refresh()
        rooms = subclasses(kb, [KNOWROB.RoomInAConstruction])
        movable = subclasses(kb, [HOMEKB.EverydayObject])
        furnishing = subclasses(kb, [HOMEKB.Furnishing])
        excluded = subclasses(kb, list(_NOT_LANDMARKS))
        part_of: dict[URIRef, URIRef] = {}
        for whole, part in kb.dataset.subject_objects(KNOWROB.properPhysicalParts):
            if isinstance(whole, URIRef) and isinstance(part, URIRef) and whole != part:
                part_of.setdefault(part, whole)
        g = nx.DiGraph()
        ids = relations.objects()
        boxes = relations.boxes()
        for row, obj in enumerate(ids):
            types = {t for t in kb.dataset.objects(obj, RDF.type) if isinstance(t, URIRef)}
            if types & rooms:
                kind = ROOM
            elif types & movable:
                kind = OBJECT
            elif obj in part_of:
                kind = PART
            elif types & furnishing or (types and not types & excluded):
                kind = LANDMARK
            else:
                continue
            label = kb.value(obj, RDFS.label)
            center = boxes.centers[row]
            g.add_node(obj, kind=kind, cls=most_specific(kb, types), classes=types,
                       label=str(label) if label is not None else local_name(str(obj)),
                       centroid=tuple(float(v) for v in center),
                       mins=tuple(float(v) for v in boxes.mins[row]),
                       maxs=tuple(float(v) for v in boxes.maxs[row]),
                       size=tuple(float(2 * v) for v in boxes.halves[row]),
                       yaw=float(math.atan2(boxes.rotations[row][1, 0],
                                            boxes.rotations[row][0, 0])),
                       container=False, room=None)
        from homekb.kb.articulation import openings

        for node, data in g.nodes(data=True):
            if data["kind"] in (LANDMARK, PART) and relations.is_container(node):
                data["container"] = bool(openings(kb, node))
        for part, whole in part_of.items():
            if part in g and whole in g:
                g.add_edge(part, whole, relation="partOf")
        for relation, predicate in (("in", IN), ("on", ON)):
            for s, o in kb.derived.subject_objects(predicate):
                if s in g and o in g and not g.has_edge(s, o):
                    g.add_edge(s, o, relation=relation)
        room_nodes = [n for n, d in g.nodes(data=True) if d["kind"] == ROOM]
        for node, data in g.nodes(data=True):
            if data["kind"] == ROOM:
                continue
            room = kb.value(node, HOMEKB.inRoom)
            if room is None or room not in g:
                room = _room_by_box(g, room_nodes, data["centroid"])
            if room is not None:
                data["room"] = room
                if data["kind"] in (LANDMARK, OBJECT):
                    g.add_edge(node, room, relation="inRoom")
        for node, data in g.nodes(data=True):  # parts are in their whole's room
            if data["kind"] == PART and data["room"] is None:
                whole = part_of.get(node)
                while whole is not None and whole in g and g.nodes[whole]["kind"] == PART:
                    whole = part_of.get(whole)
                if whole is not None and whole in g:
                    data["room"] = g.nodes[whole]["room"]
        return g


def _room_by_box(g: nx.DiGraph, rooms: list[URIRef], point: Sequence[float]) -> URIRef | None:
    x, y = point[0], point[1]
    holding = [r for r in rooms if g.nodes[r]["mins"][0] - 1e-6 <= x <= g.nodes[r]["maxs"][0] + 1e-6
               and g.nodes[r]["mins"][1] - 1e-6 <= y <= g.nodes[r]["maxs"][1] + 1e-6]
    if holding:
        return min(holding, key=lambda r: (np.prod(g.nodes[r]["size"][:2]), str(r)))
    return None


def _box_distance(point: np.ndarray, mins: Sequence[float], maxs: Sequence[float]) -> float:
    low, high = np.asarray(mins), np.asarray(maxs)
    gap = np.maximum(np.maximum(low - point, point - high), 0.0)
    return float(np.linalg.norm(gap))


def scene_graph(kb: KnowledgeBase) -> SceneGraph:
    """The KB's scene graph, attached on first use."""
    existing = getattr(kb, "_scene_graph", None)
    if existing is None:
        existing = SceneGraph(kb)
        kb._scene_graph = existing  # type: ignore[attr-defined]
    return existing


# ---------------------------------------------------------------- k-means rooms
def kmeans(points: np.ndarray, k: int, seed: int = 0, iterations: int = 100
           ) -> tuple[np.ndarray, np.ndarray]:
    """Lloyd's k-means with k-means++ seeding: (labels, centres). Deterministic for a seed."""
    pts = np.asarray(points, dtype=float)
    n = len(pts)
    if k <= 0 or n == 0:
        raise ValueError("k-means needs k >= 1 and at least one point")
    k = min(k, n)
    rng = np.random.default_rng(seed)
    centres = [pts[rng.integers(n)]]
    for _ in range(1, k):
        d2 = np.min(((pts[:, None, :] - np.asarray(centres)[None]) ** 2).sum(-1), axis=1)
        total = d2.sum()
        index = int(rng.integers(n)) if total <= 0 else int(rng.choice(n, p=d2 / total))
        centres.append(pts[index])
    c = np.asarray(centres)
    labels = np.zeros(n, dtype=int)
    for _ in range(iterations):
        labels = np.argmin(((pts[:, None, :] - c[None]) ** 2).sum(-1), axis=1)
        new = np.array([pts[labels == j].mean(axis=0) if np.any(labels == j) else c[j]
                        for j in range(k)])
        if np.allclose(new, c):
            break
        c = new
    return labels, c


def silhouette(points: np.ndarray, labels: np.ndarray) -> float:
    """The mean silhouette coefficient of a clustering (0 when there is one cluster)."""
    pts = np.asarray(points, dtype=float)
    clusters = np.unique(labels)
    if len(clusters) < 2:
        return 0.0
    d = np.linalg.norm(pts[:, None] - pts[None], axis=-1)
    scores = []
    for i in range(len(pts)):
        same = labels == labels[i]
        if same.sum() <= 1:
            scores.append(0.0)
            continue
        a = d[i, same].sum() / (same.sum() - 1)
        b = min(d[i, labels == c].mean() for c in clusters if c != labels[i])
        scores.append((b - a) / max(a, b) if max(a, b) > 0 else 0.0)
    return float(np.mean(scores))


def kmeans_rooms(points: np.ndarray, k: int | None = None, seed: int = 0,
                 max_rooms: int = 8, min_silhouette: float = 0.5) -> np.ndarray:
    """Room labels for landmark positions (x, y) by k-means.

    With ``k`` given, that many rooms; otherwise the k in 2..``max_rooms`` with the best
    silhouette, or one room when no clustering reaches ``min_silhouette``.
    """
    pts = np.asarray(points, dtype=float)
    if k is not None:
        return kmeans(pts, k, seed)[0]
    best_labels, best_score = np.zeros(len(pts), dtype=int), min_silhouette
    for candidate in range(2, min(max_rooms, len(pts) - 1) + 1):
        labels, _ = kmeans(pts, candidate, seed)
        score = silhouette(pts, labels)
        if score > best_score + 1e-9:
            best_labels, best_score = labels, score
    return best_labels


# ---------------------------------------------------------- environment graph
ROOT = URIRef("urn:homekb:environment-root")


@dataclass
class EnvironmentGraph:
    """Rooms and landmarks with isIn and isNear edges (section 3); see the module doc."""

    graph: nx.DiGraph
    rooms: list[URIRef]
    landmarks: list[URIRef]
    inferred_rooms: bool

    def room_of(self, landmark: URIRef) -> URIRef | None:
        """The room the landmark is in."""
        for room in self.graph.successors(landmark):
            if self.graph.edges[landmark, room]["relation"] == "isIn":
                return room
        return None

    def landmarks_in(self, room: URIRef) -> list[URIRef]:
        """The landmarks of ``room``, sorted by IRI."""
        return sorted((lm for lm in self.graph.predecessors(room)
                       if self.graph.edges[lm, room]["relation"] == "isIn"), key=str)

    def near(self, landmark: URIRef) -> dict[URIRef, float]:
        """Landmarks near ``landmark`` (within ``NEAR_MAX``) with their distances."""
        return {o: d["distance"] for o, d in self.graph[landmark].items()
                if d["relation"] == "isNear"}

    def position(self, landmark: URIRef) -> tuple[float, float]:
        """The landmark's footprint centre (x, y)."""
        return self.graph.nodes[landmark]["xy"]


def environment_graph(kb: KnowledgeBase, rooms_k: int | None = None, seed: int = 0,
                      near_max: float = NEAR_MAX) -> EnvironmentGraph:
    """The environment graph of the KB's current state (see the module docstring).

    ``rooms_k`` forces k-means with that many rooms even when the map has rooms.
    """
    sg = scene_graph(kb)
    g = sg.graph
    landmarks = sg.landmarks()
    env = nx.DiGraph()
    env.add_node(ROOT, kind="root")
    map_rooms = sg.rooms()
    inferred = rooms_k is not None or not map_rooms or all(
        g.nodes[lm]["room"] is None for lm in landmarks)
    room_of: dict[URIRef, URIRef] = {}
    if inferred and landmarks:
        xy = np.array([g.nodes[lm]["centroid"][:2] for lm in landmarks])
        labels = kmeans_rooms(xy, rooms_k, seed)
        names = [URIRef(f"urn:homekb:room-cluster-{j}") for j in range(int(labels.max()) + 1)]
        room_list = sorted(set(names[j] for j in labels), key=str)
        for lm, j in zip(landmarks, labels, strict=True):
            room_of[lm] = names[int(j)]
        for room in room_list:
            members = [lm for lm in landmarks if room_of[lm] == room]
            centre = np.mean([g.nodes[m]["centroid"][:2] for m in members], axis=0)
            env.add_node(room, kind=ROOM, cls=None, label=local_name(str(room)),
                         xy=(float(centre[0]), float(centre[1])))
    else:
        room_list = list(map_rooms)
        for room in room_list:
            data = g.nodes[room]
            env.add_node(room, kind=ROOM, cls=data["cls"], label=data["label"],
                         xy=(data["centroid"][0], data["centroid"][1]))
        for lm in landmarks:
            room = g.nodes[lm]["room"]
            if room is None:  # outside every room: the room with the nearest centre
                room = min(room_list, key=lambda r: (
                    math.dist(g.nodes[r]["centroid"][:2], g.nodes[lm]["centroid"][:2]), str(r)))
            room_of[lm] = room
    for room in room_list:
        env.add_edge(ROOT, room, relation="contains")
    for lm in landmarks:
        data = g.nodes[lm]
        env.add_node(lm, kind=LANDMARK, cls=data["cls"], label=data["label"],
                     xy=(data["centroid"][0], data["centroid"][1]))
        env.add_edge(lm, room_of[lm], relation="isIn")
    if landmarks:
        xy = np.array([env.nodes[lm]["xy"] for lm in landmarks])
        d = np.linalg.norm(xy[:, None] - xy[None], axis=-1)
        first, second = np.nonzero((d <= near_max + 1e-9) & ~np.eye(len(landmarks), dtype=bool))
        for i, j in zip(first, second, strict=True):
            env.add_edge(landmarks[i], landmarks[j], relation="isNear", distance=float(d[i, j]))
    return EnvironmentGraph(env, sorted(room_list, key=str), landmarks, inferred)


__all__ = ["EnvironmentGraph", "LANDMARK", "NEAR_MAX", "OBJECT", "PART", "ROOM", "SceneGraph",
           "environment_graph", "kmeans", "kmeans_rooms", "most_specific", "scene_graph",
           "silhouette", "superclasses"]
