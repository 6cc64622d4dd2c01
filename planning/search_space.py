"""The space an object search moves in: places to look, how to reach them, what it costs.

**Places.** Every landmark of the home (:mod:`homekb.kb.scene_graph`) is one search
place: a landmark that opens through a joint and is closed (a drawer, a cupboard, the
fridge) is *opened* (``open``: open it, look in, close it); any other (a table, a
shelf, an open drawer) is *inspected* (``inspect``: look at its surface and open
volume). Landmarks that share a base place (the drawers of one chest) form one
*unit*, the "piece of furniture" of MISSION.md section 2.

**Getting there.** Opening needs the base at the landmark's base place
``t_b = x + delta n`` (:func:`homekb.planning.navigation.build_basemap`, reused as
it is). Inspecting needs either the same base place or, with *observable regions*
(section 4), any point of the rectangle around the landmark from which it is seen:
its footprint grown by :data:`VIEW_RANGE`, in its own room; the robot drives to the
region's closest reachable point.

**Distances** are shortest collision-free path lengths on a navigation grid built
from navigation.py's free-space model (the rooms' floor less every box standing on
the floor, both grown by the robot's radius; walls are boxes, so paths go through
doorways): cells of :data:`RESOLUTION` metres, 16-connected (the 8 neighbours and the
8 knight moves, each only across free cells; its paths are at most ~3% longer than
true shortest paths). ``scipy.sparse.csgraph.dijkstra`` from every place's approach
cells (all cells of a region at once) gives a distance field per place, so the
distance from any point to any place is one array lookup. navigation.py's visibility
graph gives exact distances between fixed base places, but a search needs distances
from wherever the robot stopped to a whole region, which a field answers directly.

**Cost model** (:class:`CostModel`): time = path length / ``speed`` + ``inspect`` per
inspection + ``open`` per container opened (open, look, close).

>>> from homekb.kb.maps import open_kb
>>> from homekb.kb.namespaces import KNOWROB
>>> space = SearchSpace(open_kb(["demo"]))
>>> space.place_of(KNOWROB.Drawer13).action, space.place_of(KNOWROB.Sofa110).action
('open', 'inspect')
>>> d = space.distances_to((5.0, 2.0), "base")[space.index[KNOWROB.Sofa110]]
>>> bool(2.0 < d < 3.0)
True
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import networkx as nx
import numpy as np
import shapely
from rdflib import URIRef
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import connected_components, dijkstra
from scipy.spatial import cKDTree
from shapely.geometry import Point, Polygon, box
from shapely.ops import unary_union

from homekb.kb.articulation import container_is_open
from homekb.kb.scene_graph import environment_graph, scene_graph
from homekb.kb.store import KnowledgeBase
from homekb.planning.navigation import (
    ROBOT_RADIUS,
    build_basemap,
    default_start,
    floor_obstacles,
    room_floor,
)

INSPECT, OPEN = "inspect", "open"
BASE, REGION = "base", "region"

#: Grid cell size (metres).
RESOLUTION = 0.1
#: An observable region is the landmark's footprint grown by this much (metres).
VIEW_RANGE = 1.0
#: Margin around the furniture when a map has no rooms (metres).
NO_ROOM_MARGIN = 2.0
#: Gaps between room boxes narrower than twice this are closed (rounding in maps).
ROOM_GAP = 0.01

_MOVES = [(1, 0), (0, 1), (1, 1), (1, -1), (2, 1), (1, 2), (2, -1), (1, -2)]


@dataclass(frozen=True)
class CostModel:
    """Seconds per metre driven, per inspection and per container opened and closed."""

    speed: float = 0.4
    inspect: float = 5.0
    open: float = 20.0

    def action(self, action: str) -> float:
        """The time of one action at a place (without driving there)."""
        return self.open if action == OPEN else self.inspect

    def travel(self, metres: float) -> float:
        """The time to drive ``metres``."""
        return metres / self.speed

    def to_dict(self) -> dict:
        return {"speed_m_per_s": self.speed, "inspect_s": self.inspect,
                "open_and_close_s": self.open}


@dataclass
class SearchPlace:
    """One place to look: a landmark, what to do there, and where to stand."""

    index: int
    landmark: URIRef
    action: str
    room: URIRef | None
    unit: URIRef
    base: tuple[float, float]
    region: Polygon
    interior: tuple[float, float, float] | None
    height: float
    reachable: bool = True

    def to_dict(self) -> dict:
        return {"place": str(self.landmark), "action": self.action,
                "room": None if self.room is None else str(self.room),
                "unit": str(self.unit), "base": [round(v, 3) for v in self.base],
                "reachable": self.reachable}


class NavGrid:
    """The free floor as a grid graph with shortest-path distance fields (module doc)."""

    def __init__(self, free: object, resolution: float = RESOLUTION) -> None:
        self.resolution = resolution
        minx, miny, maxx, maxy = free.bounds  # type: ignore[attr-defined]
        self.origin = (minx, miny)
        nx_cells = max(1, int(math.ceil((maxx - minx) / resolution)))
        ny_cells = max(1, int(math.ceil((maxy - miny) / resolution)))
        self.shape = (nx_cells, ny_cells)
        xs = minx + (np.arange(nx_cells) + 0.5) * resolution
        ys = miny + (np.arange(ny_cells) + 0.5) * resolution
        gx, gy = np.meshgrid(xs, ys, indexing="ij")
        shapely.prepare(free)
        mask = shapely.contains_xy(free, gx, gy)
        self.free = mask
        ids = -np.ones(self.shape, dtype=np.int64)
        ids[mask] = np.arange(int(mask.sum()))
        self.ids = ids
        self.xy = np.stack([gx[mask], gy[mask]], axis=1)
        self.n = len(self.xy)
        rows, cols, weights = [], [], []
        for dx, dy in _MOVES:
            length = math.hypot(dx, dy) * resolution
            a = ids[max(0, -dx):nx_cells - max(0, dx), max(0, -dy):ny_cells - max(0, dy)]
            b = ids[max(0, dx):nx_cells + min(0, dx) or None,
                    max(0, dy):ny_cells + min(0, dy) or None]
            ok = (a >= 0) & (b >= 0)
            sx, sy = int(np.sign(dx)), int(np.sign(dy))
            if abs(dx) == 2:  # a knight move crosses two cells; both must be free
                crossed = [(sx, 0), (sx, sy)]
            elif abs(dy) == 2:
                crossed = [(0, sy), (sx, sy)]
            elif dx and dy:  # a diagonal move cuts no corner
                crossed = [(dx, 0), (0, dy)]
            else:
                crossed = []
            for cx, cy in crossed:
                ok &= self._shifted(ids, dx, dy, cx, cy) >= 0
            rows.append(a[ok])
            cols.append(b[ok])
            weights.append(np.full(int(ok.sum()), length))
        r = np.concatenate(rows) if rows else np.zeros(0, dtype=np.int64)
        c = np.concatenate(cols) if cols else np.zeros(0, dtype=np.int64)
        w = np.concatenate(weights) if weights else np.zeros(0)
        graph = csr_matrix((np.concatenate([w, w]), (np.concatenate([r, c]),
                                                     np.concatenate([c, r]))),
                           shape=(self.n, self.n))
        self.graph = graph
        self.tree = cKDTree(self.xy) if self.n else None
        self._from_cell: dict[int, np.ndarray] = {}

    def _shifted(self, ids: np.ndarray, dx: int, dy: int, cx: int, cy: int) -> np.ndarray:
        """ids of the cell at offset (cx, cy) from each move's start cell, aligned with the
        start slice of move (dx, dy); -1 outside."""
        nx_cells, ny_cells = self.shape
        x0, x1 = max(0, -dx), nx_cells - max(0, dx)
        y0, y1 = max(0, -dy), ny_cells - max(0, dy)
        padded = np.full((nx_cells + 4, ny_cells + 4), -1, dtype=np.int64)
        padded[2:-2, 2:-2] = ids
        return padded[x0 + 2 + cx:x1 + 2 + cx, y0 + 2 + cy:y1 + 2 + cy]

    def cell(self, xy: Sequence[float]) -> int:
        """The free cell nearest to the point (x, y)."""
        if self.tree is None:
            raise ValueError("the navigation grid has no free cell")
        return int(self.tree.query([float(xy[0]), float(xy[1])])[1])

    def cells_in(self, polygon: object) -> np.ndarray:
        """The free cells whose centres lie in ``polygon``."""
        if self.n == 0:
            return np.zeros(0, dtype=np.int64)
        inside = shapely.contains_xy(polygon, self.xy[:, 0], self.xy[:, 1])
        return np.flatnonzero(inside)

    def field(self, sources: Sequence[int]) -> tuple[np.ndarray, np.ndarray]:
        """Path length from the nearest of ``sources`` to every cell, and which source."""
        sources = np.asarray(sorted(set(int(s) for s in sources)), dtype=np.int64)
        dist, _, nearest = dijkstra(self.graph, directed=False, indices=sources,
                                    return_predecessors=True, min_only=True)
        return dist, nearest

    def from_cell(self, cell: int) -> np.ndarray:
        """Path lengths from one cell to every cell (cached)."""
        if cell not in self._from_cell:
            self._from_cell[cell] = dijkstra(self.graph, directed=False, indices=cell)
        return self._from_cell[cell]

    def distance(self, a: Sequence[float], b: Sequence[float]) -> float:
        """Shortest path length between two points (via their nearest free cells)."""
        ca, cb = self.cell(a), self.cell(b)
        if ca == cb:
            return 0.0
        return float(self.from_cell(ca)[cb])


def free_floor(kb: KnowledgeBase) -> object:
    """Where the robot's centre may be: the rooms' floor (or the furniture's surroundings)
    less the floor-standing boxes, both grown by the robot's radius."""
    obstacles = floor_obstacles(kb)
    grown = unary_union([shape.buffer(ROBOT_RADIUS, join_style=2) for _, shape in obstacles]
                        ) if obstacles else Polygon()
    floor = room_floor(kb)
    if floor is None or floor.is_empty:
        shapes = [shape for _, shape in obstacles]
        if not shapes:
            return box(-1.0, -1.0, 1.0, 1.0)
        floor = box(*unary_union(shapes).buffer(NO_ROOM_MARGIN).bounds)
    else:  # rooms that touch only up to rounding (4.51 vs 4.5099999) are one floor
        floor = floor.buffer(ROOM_GAP, join_style=2).buffer(-ROOM_GAP, join_style=2)
    return floor.buffer(-ROBOT_RADIUS, join_style=2).difference(grown)


@dataclass
class SearchSpace:
    """The places of a home, their approach fields, units, rooms and the cost model.

    Built once per home (distance fields are the costly part: one Dijkstra per place
    and approach); a search query then needs only array lookups.
    """

    kb: KnowledgeBase
    cost: CostModel = field(default_factory=CostModel)
    resolution: float = RESOLUTION
    view_range: float = VIEW_RANGE

    def __post_init__(self) -> None:
        kb = self.kb
        sg = scene_graph(kb)
        g = sg.graph
        self.env = environment_graph(kb)
        landmarks = list(self.env.landmarks)
        self.grid = NavGrid(free_floor(kb), self.resolution)
        basemap = build_basemap(kb, landmarks)
        self.basemap = basemap
        self.places: list[SearchPlace] = []
        self.index: dict[URIRef, int] = {}
        rooms = sg.rooms()
        for i, lm in enumerate(landmarks):
            data = g.nodes[lm]
            closed = data["container"] and not container_is_open(kb, lm)
            action = OPEN if closed else INSPECT
            footprint = _footprint(data)
            region = footprint.buffer(self.view_range, join_style=2)
            room = self.env.room_of(lm)
            if room is not None and room in g and room in rooms:
                room_box = box(g.nodes[room]["mins"][0], g.nodes[room]["mins"][1],
                               g.nodes[room]["maxs"][0], g.nodes[room]["maxs"][1])
                clipped = region.intersection(room_box)
                if not clipped.is_empty:
                    region = clipped
            base_iri = basemap.base_of.get(lm)
            if base_iri is not None:
                bp = basemap.places[base_iri]
                base_xy = (bp.x, bp.y)
                unit = base_iri
            else:  # no free base place in front: the free point of its region nearest to it
                base_xy = self._fallback_base(region, data["centroid"][:2])
                unit = lm
            interior = tuple(data["size"]) if data["container"] else None
            self.places.append(SearchPlace(i, lm, action, room, unit,
                                           (float(base_xy[0]), float(base_xy[1])), region,
                                           interior, float(data["maxs"][2])))
            self.index[lm] = i
        labels = connected_components(self.grid.graph, directed=False)[1]
        main = np.bincount(labels).argmax() if self.grid.n else 0
        self.component = labels
        self.main_component = int(main)
        for place in self.places:
            place.reachable = bool(labels[self.grid.cell(place.base)] == main)
        self.units: dict[URIRef, list[int]] = {}
        for place in self.places:
            self.units.setdefault(place.unit, []).append(place.index)
        self._fields: dict[str, tuple[np.ndarray, np.ndarray]] = {}
        self._cells: dict[tuple[float, float], int] = {}
        self._room_graph: nx.Graph | None = None
        self._room_steps: dict | None = None

    def _fallback_base(self, region: Polygon, centre: Sequence[float]) -> tuple[float, float]:
        cells = self.grid.cells_in(region)
        if len(cells):
            d = np.linalg.norm(self.grid.xy[cells] - np.asarray(centre[:2]), axis=1)
            x, y = self.grid.xy[cells[int(np.argmin(d))]]
        else:
            x, y = self.grid.xy[self.grid.cell(centre)]
        return (float(x), float(y))

    # ---------------------------------------------------------------- lookups
    def place_of(self, landmark: URIRef) -> SearchPlace:
        """The search place of a landmark."""
        return self.places[self.index[landmark]]

    def __len__(self) -> int:
        return len(self.places)

    def approach_cells(self, place: SearchPlace, mode: str) -> list[int]:
        """The cells the robot may stop at to act at ``place``: the base place's cell,
        or (``region`` mode, inspections only) the free cells of the observable region."""
        if mode == REGION and place.action == INSPECT:
            cells = self.grid.cells_in(place.region)
            if len(cells):
                return [int(c) for c in cells]
        return [self.grid.cell(place.base)]

    def _mode_fields(self, mode: str) -> tuple[np.ndarray, np.ndarray]:
        """(cells, places) path lengths and the approach cell reached, per mode; stored
        cell-major so that one position's distances to every place are one row."""
        if mode not in self._fields:
            dist = np.zeros((self.grid.n, len(self.places)))
            nearest = np.zeros((self.grid.n, len(self.places)), dtype=np.int64)
            for place in self.places:
                d, s = self.grid.field(self.approach_cells(place, mode))
                dist[:, place.index] = d
                nearest[:, place.index] = s
            self._fields[mode] = (dist, nearest)
        return self._fields[mode]

    def cell_of(self, xy: Sequence[float]) -> int:
        """The grid cell of a point (cached)."""
        key = (round(float(xy[0]), 6), round(float(xy[1]), 6))
        cell = self._cells.get(key)
        if cell is None:
            cell = self._cells[key] = self.grid.cell(xy)
        return cell

    def distances_to(self, xy: Sequence[float], mode: str = BASE) -> np.ndarray:
        """Path length from ``xy`` to every place (read-only row)."""
        return self._mode_fields(mode)[0][self.cell_of(xy)]

    def arrival(self, xy: Sequence[float], place: int, mode: str = BASE
                ) -> tuple[float, tuple[float, float] | None]:
        """Path length from ``xy`` to one place and the point reached (None: unreachable)."""
        dist, nearest = self._mode_fields(mode)
        cell = self.cell_of(xy)
        target = int(nearest[cell, place])
        if target < 0 or not np.isfinite(dist[cell, place]):
            return math.inf, None
        return float(dist[cell, place]), (float(self.grid.xy[target][0]),
                                          float(self.grid.xy[target][1]))

    def prepare(self, *modes: str) -> None:
        """Compute the distance fields of the given approach modes now."""
        for mode in modes or (BASE,):
            self._mode_fields(mode)

    def distances_from(self, xy: Sequence[float], mode: str = BASE
                       ) -> tuple[np.ndarray, np.ndarray]:
        """Path length from ``xy`` to every place and the point (x, y) reached there."""
        dist, nearest = self._mode_fields(mode)
        cell = self.cell_of(xy)
        arrive = nearest[cell]
        points = np.where(arrive[:, None] >= 0, self.grid.xy[np.maximum(arrive, 0)],
                          np.nan)
        return dist[cell], points

    def distance(self, a: Sequence[float], b: Sequence[float]) -> float:
        """Shortest path length between two points."""
        return self.grid.distance(a, b)

    def start(self) -> tuple[float, float]:
        """The default start: the free point nearest the middle of the rooms."""
        x, y = default_start(self.kb)
        return (float(x), float(y))

    # ------------------------------------------------------------------ rooms
    def room_at(self, xy: Sequence[float]) -> URIRef | None:
        """The room whose box holds ``xy`` (the smallest such), else the nearest place's."""
        room = scene_graph(self.kb).room_at(xy, self.env.rooms)
        if room is not None:
            return room
        if not self.places:
            return None
        nearest = min(self.places, key=lambda p: math.dist(p.base, xy))
        return nearest.room

    def room_graph(self) -> nx.Graph:
        """Rooms joined where the free floor passes from one to the other (a doorway)."""
        if self._room_graph is None:
            graph = nx.Graph()
            graph.add_nodes_from(self.env.rooms)
            labels = [self.room_at(p) for p in self.grid.xy]
            coo = self.grid.graph.tocoo()
            seen = set()
            for a, b in zip(coo.row, coo.col, strict=True):
                ra, rb = labels[a], labels[b]
                if ra is not None and rb is not None and ra != rb and (ra, rb) not in seen:
                    seen.add((ra, rb))
                    graph.add_edge(ra, rb)
            self._room_graph = graph
        return self._room_graph

    def room_steps(self, a: URIRef | None, b: URIRef | None) -> int:
        """Room transitions between two rooms (delta of section 4); 0 for the same room."""
        if a is None or b is None or a == b:
            return 0
        if self._room_steps is None:
            self._room_steps = dict(nx.all_pairs_shortest_path_length(self.room_graph()))
        return int(self._room_steps.get(a, {}).get(b, len(self.env.rooms)))


def _footprint(data: dict) -> Polygon:
    """A landmark's footprint as a rectangle turned by its yaw."""
    cx, cy = data["centroid"][0], data["centroid"][1]
    depth, width = data["size"][0] / 2, data["size"][1] / 2
    c, s = math.cos(data["yaw"]), math.sin(data["yaw"])
    corners = [(cx + c * dx - s * dy, cy + s * dx + c * dy)
               for dx, dy in ((-depth, -width), (depth, -width), (depth, width),
                              (-depth, width))]
    shape = Polygon(corners)
    return shape if shape.is_valid and shape.area > 0 else Point(cx, cy).buffer(0.05)


__all__ = ["BASE", "CostModel", "INSPECT", "NavGrid", "OPEN", "REGION", "RESOLUTION",
           "SearchPlace", "SearchSpace", "VIEW_RANGE", "free_floor"]
