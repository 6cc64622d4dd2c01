"""Base places in front of furniture and collision-free base paths between them.

The robot works at a piece of furniture from a **base place** in front of it, as
MISSION.md section 2 puts it: ``t_b = x + delta * n``, with ``x`` the centre of
the front face (a box's local -x face, :func:`homekb.kb.geometry.front_normal`),
``n`` its outward normal on the floor and ``delta`` the robot's collision radius
plus a margin; the base faces the furniture (heading ``-n``). A base place that
collides with other furniture is pushed further out along ``n``; one that stays
blocked, or that no path reaches, is *unreachable* (the planner's diagnosis names
it). Base places closer than ``MERGE_DISTANCE`` (the drawers of one chest) are one.

Paths: the free floor is the rooms' outlines (when the map has rooms) less every
box standing on the floor (bottom lower than ``FLOOR_CLEARANCE``), both grown by
the robot's radius; the shortest path between two points runs through a
visibility graph over the corners of that free space (networkx, shapely), so
distances are shortest collision-free path lengths, not straight lines.

>>> from homekb.kb.maps import open_kb
>>> from homekb.kb.namespaces import KNOWROB
>>> kb = open_kb(["demo"])
>>> base = build_basemap(kb, [KNOWROB.Dishwasher30, KNOWROB.Drawer13])
>>> round(base.distance(base.base_of[KNOWROB.Dishwasher30], base.base_of[KNOWROB.Drawer13]), 2)
0.51
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

import networkx as nx
import numpy as np
import shapely
from rdflib import RDF, URIRef
from shapely.geometry import LineString, Point, Polygon, box
from shapely.ops import unary_union

from homekb.kb.computables import relations_of, subclasses
from homekb.kb.namespaces import HOMEKB, KNOWROB, local_name
from homekb.kb.store import KnowledgeBase

#: The robot base's collision radius (metres), about a PR2's or a Stretch's.
ROBOT_RADIUS = 0.35
#: Extra clearance between the base and the furniture it works at.
MARGIN = 0.15
#: ``delta`` of ``t_b = x + delta * n``.
DELTA = ROBOT_RADIUS + MARGIN
#: Boxes whose bottom is lower than this (metres) stand in the base's way.
FLOOR_CLEARANCE = 0.30
#: Base places closer than this are one place.
MERGE_DISTANCE = 0.10
#: How far a blocked base place is pushed out along the front normal, and in what steps.
PUSH_LIMIT, PUSH_STEP = 1.0, 0.05
#: Visibility-graph corners sit this much outside the grown obstacles.
_CORNER_OFFSET = 0.02
#: Collision tests use a radius this much smaller, so that a base exactly
#: ``ROBOT_RADIUS`` from a wall counts as touching, not colliding.
_TOLERANCE = 0.01


@dataclass
class BasePlace:
    """Where the base stands to work at some furniture: position, heading (radians,
    towards the furniture) and the furniture it serves."""

    iri: URIRef
    x: float
    y: float
    yaw: float
    serves: list[URIRef] = field(default_factory=list)

    @property
    def name(self) -> str:
        return local_name(str(self.iri))

    def to_dict(self) -> dict:
        return {"iri": str(self.iri), "x": round(self.x, 4), "y": round(self.y, 4),
                "yaw": round(self.yaw, 4), "serves": [str(s) for s in self.serves]}


@dataclass
class BaseMap:
    """Base places, the free floor, and shortest-path distances between the places.

    ``base_of`` maps each furnishing with a usable base place to it; ``unplaced`` holds
    the others with the reason; ``distances`` holds the path length of every ordered
    pair of connected base places (a missing pair has no path).
    """

    places: dict[URIRef, BasePlace]
    base_of: dict[URIRef, URIRef]
    unplaced: dict[URIRef, str]
    blocked: object  # shapely geometry: where the base's centre may not be
    graph: nx.Graph
    distances: dict[tuple[URIRef, URIRef], float]
    start: URIRef | None = None

    def distance(self, a: URIRef, b: URIRef) -> float | None:
        """Shortest collision-free path length from base place ``a`` to ``b`` (None: none)."""
        if a == b:
            return 0.0
        return self.distances.get((a, b))

    def path(self, a: URIRef, b: URIRef) -> list[tuple[float, float]]:
        """The waypoints (x, y) of the shortest path from ``a`` to ``b``; [] when none."""
        try:
            nodes = nx.shortest_path(self.graph, a, b, weight="weight")
        except (nx.NetworkXNoPath, nx.NodeNotFound):
            return []
        return [self.graph.nodes[n]["xy"] for n in nodes]

    def unreachable(self) -> list[URIRef]:
        """Base places that no path connects to the start place."""
        if self.start is None:
            return []
        return sorted((p for p in self.places if p != self.start
                       and (self.start, p) not in self.distances), key=str)


def base_place_iri(furnishing: URIRef) -> URIRef:
    """The IRI of the base place in front of ``furnishing``."""
    return HOMEKB[f"BasePlace-{local_name(str(furnishing))}"]


START_IRI = HOMEKB["RobotStart"]


def _footprint(b) -> Polygon:
    return b.footprint if hasattr(b, "footprint") else Polygon(b.corners[:4, :2])


def floor_obstacles(kb: KnowledgeBase, exclude: Iterable[URIRef] = ()
                    ) -> list[tuple[URIRef, Polygon]]:
    """Footprints of the boxes that stand on the floor (furniture, not rooms, not the
    movable objects, not parts, which lie within their furniture's box)."""
    relations = relations_of(kb)
    rooms = subclasses(kb, [KNOWROB.RoomInAConstruction])
    movable = subclasses(kb, [HOMEKB.EverydayObject])
    parts = set(kb.dataset.objects(None, KNOWROB.properPhysicalParts))
    skip = set(exclude)
    found = []
    for obj in relations.objects():
        if obj in skip or obj in parts:
            continue
        types = set(kb.dataset.objects(obj, RDF.type))
        if types & rooms or types & movable:
            continue
        b = relations.box(obj)
        if b is None or b.bottom >= FLOOR_CLEARANCE:
            continue
        found.append((obj, _footprint(b)))
    return found


def room_floor(kb: KnowledgeBase) -> Polygon | None:
    """The union of the rooms' footprints, or None when the map has no rooms with a box."""
    relations = relations_of(kb)
    rooms = subclasses(kb, [KNOWROB.RoomInAConstruction])
    shapes = []
    for obj in relations.objects():
        if set(kb.dataset.objects(obj, RDF.type)) & rooms:
            b = relations.box(obj)
            if b is not None:
                shapes.append(_footprint(b))
    return unary_union(shapes) if shapes else None


def _horizontal(vector: np.ndarray) -> np.ndarray | None:
    flat = np.asarray(vector, dtype=float)[:2]
    norm = float(np.linalg.norm(flat))
    return flat / norm if norm >= 0.5 * float(np.linalg.norm(vector)) and norm > 1e-9 else None


def front_direction(kb: KnowledgeBase, obj: URIRef) -> np.ndarray | None:
    """The outward normal of ``obj``'s front on the floor (unit x, y): for a drawer, the
    direction it slides out; else its box's local -x; for a box whose local -x is not
    horizontal (a map glitch: CCRL2's Drawer25 is turned onto its side), the direction
    its drawer slides out, or towards its moving front."""
    from homekb.kb.articulation import PRISMATIC, openings

    b = relations_of(kb).box(obj)
    if b is None:
        return None
    rigid = KNOWROB["connectedTo-Rigidly"]
    for opening in openings(kb, obj):
        # a drawer slides out of its front, whatever its box says (room.owl's kitchen
        # island drawers are boxes facing -x that slide out towards +x)
        if opening.kind == PRISMATIC and opening.direction is not None and \
                (opening.joint, rigid, obj) in kb.dataset:
            normal = _horizontal(opening.direction)
            if normal is not None:
                return normal
    normal = _horizontal(b.rotation @ np.array([-1.0, 0.0, 0.0]))
    if normal is not None:
        return normal
    for opening in openings(kb, obj):
        if opening.kind == PRISMATIC and opening.direction is not None:
            normal = _horizontal(opening.direction)
            if normal is not None:
                return normal
        front = relations_of(kb).box(opening.front) if opening.front is not None else None
        if front is not None:
            normal = _horizontal(front.center - b.center)
            if normal is not None:
                return normal
    return None


def _slid_out(kb: KnowledgeBase, obj: URIRef) -> np.ndarray:
    """How far a drawer's box has slid out with its joint (zero for other furniture)."""
    from homekb.kb.articulation import PRISMATIC, current_value, openings

    rigid = KNOWROB["connectedTo-Rigidly"]
    for opening in openings(kb, obj):
        if opening.kind != PRISMATIC or (opening.joint, rigid, obj) not in kb.dataset:
            continue  # not a drawer's own joint (a kitchen island's drawers)
        travel = current_value(kb, opening.joint) - opening.limits[0]
        if abs(travel) < 1e-9:
            continue
        direction = opening.direction
        if direction is None:
            b = relations_of(kb).box(obj)
            if b is None:
                continue
            direction = b.rotation @ np.array([-1.0, 0.0, 0.0])
        return travel * np.asarray(direction, dtype=float)
    return np.zeros(3)


def _front(kb: KnowledgeBase, obj: URIRef) -> tuple[np.ndarray, np.ndarray] | None:
    """(front face centre on the floor, outward normal on the floor) of ``obj``'s box,
    closed: an open drawer's box is where the joint slid it, its base place where the
    closed front is (the robot stands there to pull it, and to push it back)."""
    b = relations_of(kb).box(obj)
    normal = front_direction(kb, obj)
    if b is None or normal is None:
        return None
    centre = b.center - _slid_out(kb, obj)
    extent = max(float(np.dot((corner - b.center)[:2], normal)) for corner in b.corners)
    return centre[:2] + normal * extent, normal


def build_basemap(kb: KnowledgeBase, furnishings: Sequence[URIRef],
                  start: tuple[float, float] | None = None) -> BaseMap:
    """Base places for ``furnishings``, the free floor and the distances between places.

    ``start``, the robot's position (x, y), becomes the place :data:`START_IRI` (or
    the base place it stands on); without it there is no start place. Doors that
    stand open are no obstacles: a dishwasher's door let down covers the floor in front
    of it, where the robot stands to close it (the executor finds its stance beside).
    """
    obstacles = floor_obstacles(kb, exclude=_open_doors(kb, furnishings))
    radius = ROBOT_RADIUS - _TOLERANCE
    grown = unary_union([shape.buffer(radius, join_style=2) for _, shape in obstacles]
                        ) if obstacles else Polygon()
    floor = room_floor(kb)
    if floor is not None and not floor.is_empty:
        inner = floor.buffer(-radius, join_style=2)
        frame = box(*floor.buffer(5.0).bounds)
        blocked = unary_union([grown, frame.difference(inner)])
    else:
        inner = None
        blocked = grown
    shapely.prepare(blocked)

    places: dict[URIRef, BasePlace] = {}
    base_of: dict[URIRef, URIRef] = {}
    unplaced: dict[URIRef, str] = {}
    for obj in furnishings:
        front = _front(kb, obj)
        if front is None:
            unplaced[obj] = f"{local_name(str(obj))} has no front face to stand at"
            continue
        centre, normal = front
        spot = None
        push = 0.0
        while push <= PUSH_LIMIT + 1e-9:
            candidate = centre + normal * (DELTA + push)
            if not blocked.intersects(Point(candidate)):
                spot = candidate
                break
            push += PUSH_STEP
        if spot is None:
            candidate = centre + normal * DELTA
            culprits = [local_name(str(o)) for o, shape in obstacles
                        if o != obj and shape.buffer(ROBOT_RADIUS).contains(Point(candidate))]
            why = (f"blocked by {', '.join(sorted(culprits))}" if culprits
                   else "outside the rooms' free floor")
            unplaced[obj] = (f"no free base place in front of {local_name(str(obj))} "
                             f"(within {DELTA + PUSH_LIMIT:.2f} m of its front: {why})")
            continue
        yaw = math.atan2(-normal[1], -normal[0])
        near = next((p for p in places.values()
                     if math.hypot(p.x - spot[0], p.y - spot[1]) < MERGE_DISTANCE
                     and abs(_angle(p.yaw - yaw)) < 0.2), None)
        if near is None:
            near = BasePlace(base_place_iri(obj), float(spot[0]), float(spot[1]), yaw)
            places[near.iri] = near
        near.serves.append(obj)
        base_of[obj] = near.iri

    start_iri = None
    if start is not None:
        sx, sy = float(start[0]), float(start[1])
        near = next((p for p in places.values()
                     if math.hypot(p.x - sx, p.y - sy) < MERGE_DISTANCE), None)
        if near is not None:
            start_iri = near.iri
        else:
            start_iri = START_IRI
            places[START_IRI] = BasePlace(START_IRI, sx, sy, 0.0)

    graph, distances = _visibility(places, grown, inner, blocked)
    return BaseMap(places, base_of, unplaced, blocked, graph, distances, start_iri)


def _open_doors(kb: KnowledgeBase, furnishings: Sequence[URIRef]) -> list[URIRef]:
    """The moving fronts of hinged containers that are not closed, with their parts."""
    from homekb.kb.articulation import HINGED, current_value, openings, parts

    found: list[URIRef] = []
    for obj in furnishings:
        for opening in openings(kb, obj):
            if opening.kind != HINGED or opening.front is None:
                continue
            if current_value(kb, opening.joint) > opening.limits[0] + 1e-3:
                found += [opening.front, *parts(kb, opening.front)]
    return found


def default_start(kb: KnowledgeBase) -> tuple[float, float]:
    """Where the robot stands when nothing says: the free point nearest the middle of the
    rooms (or of the furniture when the map has no rooms)."""
    floor = room_floor(kb)
    if floor is not None and not floor.is_empty:
        middle = floor.centroid
    else:
        shapes = [shape for _, shape in floor_obstacles(kb)]
        middle = unary_union(shapes).centroid if shapes else Point(0.0, 0.0)
    obstacles = floor_obstacles(kb)
    grown = unary_union([s.buffer(ROBOT_RADIUS + _CORNER_OFFSET, join_style=2)
                         for _, s in obstacles]) if obstacles else Polygon()
    if floor is not None and not floor.is_empty:
        free = floor.buffer(-(ROBOT_RADIUS + _CORNER_OFFSET), join_style=2).difference(grown)
    else:
        free = box(*Point(middle).buffer(20).bounds).difference(grown)
    if free.is_empty:
        return (float(middle.x), float(middle.y))
    if free.contains(middle):
        return (float(middle.x), float(middle.y))
    nearest = shapely.ops.nearest_points(free, middle)[0]
    # step a little into the free space, off its boundary
    inside = free.buffer(-0.01)
    if not inside.is_empty:
        nearest = shapely.ops.nearest_points(inside, middle)[0]
    return (float(nearest.x), float(nearest.y))


def _angle(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def _corners(geometry: object) -> list[tuple[float, float]]:
    out: list[tuple[float, float]] = []
    if geometry is None or getattr(geometry, "is_empty", True):
        return out
    geoms = getattr(geometry, "geoms", [geometry])
    for g in geoms:
        if isinstance(g, Polygon):
            for ring in [g.exterior, *g.interiors]:
                out.extend((float(x), float(y)) for x, y in list(ring.coords)[:-1])
    return out


def _visibility(places: dict[URIRef, BasePlace], grown: object, inner: object | None,
                blocked: object) -> tuple[nx.Graph, dict[tuple[URIRef, URIRef], float]]:
    """The visibility graph over base places and free-space corners, and all shortest
    distances between base places."""
    offset = _CORNER_OFFSET + _TOLERANCE
    corners = _corners(grown.buffer(offset, join_style=2))  # type: ignore[attr-defined]
    if inner is not None:
        corners += _corners(inner.buffer(-offset, join_style=2))  # type: ignore[attr-defined]
    corner_points = [c for c in corners if not blocked.intersects(Point(c))]
    nodes: list[object] = list(places)
    xy: list[tuple[float, float]] = [(p.x, p.y) for p in places.values()]
    nodes += [("corner", i) for i in range(len(corner_points))]
    xy += corner_points
    graph = nx.Graph()
    for node, point in zip(nodes, xy, strict=True):
        graph.add_node(node, xy=point)
    n = len(nodes)
    if n >= 2:
        first, second = np.triu_indices(n, k=1)
        coords = np.asarray(xy)
        segments = np.stack([coords[first], coords[second]], axis=1)
        lines = shapely.linestrings(segments)
        hit = shapely.intersects(lines, blocked)
        lengths = np.linalg.norm(coords[first] - coords[second], axis=1)
        for a, b, h, length in zip(first, second, hit, lengths, strict=True):
            if not h:
                graph.add_edge(nodes[a], nodes[b], weight=float(length))
    distances: dict[tuple[URIRef, URIRef], float] = {}
    place_set = set(places)
    for source in places:
        lengths_from = nx.single_source_dijkstra_path_length(graph, source, weight="weight")
        for target, length in lengths_from.items():
            if target in place_set and target != source:
                distances[(source, target)] = float(length)
    return graph, distances


def straight_line_clear(basemap: BaseMap, a: tuple[float, float], b: tuple[float, float]
                        ) -> bool:
    """Whether the base can drive straight from ``a`` to ``b``."""
    return not basemap.blocked.intersects(LineString([a, b]))  # type: ignore[attr-defined]
