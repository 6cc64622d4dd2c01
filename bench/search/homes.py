"""Generated homes for the object-search benchmark: rooms, walls, furniture, objects.

A home is built from a seed (``numpy.random.default_rng(seed)``) and written as a
homekb home file (YAML text, compiled by :mod:`homekb.kb.homefile` like any other),
so the benchmark searches exactly the representation users' maps have.

* **Rooms**: a kitchen, a living room, a bedroom and a bathroom, and with probability
  1/2 each a home office and a dining room (``extra_rooms`` adds more, for the
  100-landmark home), laid out in two rows of random widths and depths. Rooms that
  share a wall get a wall (boxes of class ``knowrob:Wall``, 0.1 m thick); a random
  spanning tree of them, plus each other shared wall with probability 0.3, gets a
  1.1 m doorway, so paths between rooms go through doorways.
* **Furniture**: which receptacles a room has is Housekeep's list for that room type
  (:mod:`housekeep`), limited to those the catalogue below can build; sizes are
  drawn from ranges typical of European furniture. A kitchen has a counter run
  (fridge, dishwasher, oven, sink and base units of drawer columns or door cupboards
  under a counter top, wall cupboards above, a microwave on the counter); drawer
  heights are a random partition of the unit's height (each >= 0.12 m), so interiors
  vary from cutlery drawers to pan drawers. Furniture stands along the walls, clear
  of doorways; tables stand free with 0.8 m around them.
* **Objects**: 14 everyday objects (the number of MISSION.md section 2's study), drawn
  from the Housekeep objects that ground in the ontology (:func:`housekeep.grounded_objects`),
  each sized as its class's typical size times U(0.85, 1.15) per axis. Two *worlds*
  say where they are put (``world=``): ``housekeep``, where Housekeep's annotators put
  them (a (room, receptacle) of this home drawn with probability proportional to
  ``n_correct``, then an instance of it); or ``prior``, drawn from homekb's own prior
  for the object over this home's landmarks (the issue's "objects placed by the
  priors": the best case for prior-driven search). Then, for a container, a compartment
  it fits into, upright if it can, else turned or lying.

The ``housekeep`` world never consults homekb's priors; no world consults a strategy.
Every object's placement is checked after loading: its landmark in the scene graph
must be the one intended (otherwise it is dropped and reported).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from itertools import permutations

import numpy as np
import yaml
from rdflib import URIRef
from shapely.geometry import Polygon, box
from shapely.ops import unary_union

from homekb.kb.fit import FILL_LIMIT, WALL_CLEARANCE, orientation_that_fits
from homekb.kb.homefile import compile_home
from homekb.kb.namespaces import local_name
from homekb.kb.scene_graph import scene_graph
from homekb.kb.store import KnowledgeBase

try:  # run as a script from bench/search or imported as a module
    from housekeep import grounded_objects, judgements, room_receptacles
except ImportError:  # pragma: no cover
    from .housekeep import grounded_objects, judgements, room_receptacles

ROOM_CLASSES = {"kitchen": "Kitchen", "living_room": "homekb:LivingRoom",
                "bedroom": "BedRoom", "bathroom": "BathRoom", "home_office": "OfficeRoom",
                "dining_room": "DiningRoom"}
ROOM_SIZES = {"kitchen": ((4.2, 5.6), (3.6, 4.6)), "living_room": ((4.6, 6.2), (3.8, 5.0)),
              "bedroom": ((3.8, 5.0), (3.5, 4.5)), "bathroom": ((2.8, 3.6), (2.8, 3.6)),
              "home_office": ((3.2, 4.2), (3.2, 4.2)), "dining_room": ((3.8, 5.0), (3.6, 4.6))}
BASE_ROOMS = ("kitchen", "living_room", "bedroom", "bathroom")
OPTIONAL_ROOMS = ("home_office", "dining_room")
N_OBJECTS = 14
DOOR_WIDTH = 1.1
WALL_THICKNESS = 0.1
WALL_HEIGHT = 2.5
FREE_CLEARANCE = 0.8
COUNTER_HEIGHT = 0.86
MODULE = 0.6
#: Kept free in front of every piece of furniture standing on the floor (a base place).
FRONT_ZONE = 0.95


@dataclass
class Landmark:
    """A generated piece of furniture, what Housekeep calls it, and its geometry."""

    name: str
    cls: str
    room: str
    room_type: str
    receptacle: str
    center: tuple[float, float, float]
    yaw: float                       # radians: local x axis (local -x is the front)
    size: tuple[float, float, float]
    closed: bool = False             # opens through a joint
    holds_inside: bool = False       # objects go inside (containers, shelves, sinks)
    surface: bool = False            # objects go on top
    levels: tuple[float, ...] = (0.02,)

    def local_to_world(self, local: np.ndarray) -> np.ndarray:
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        return np.asarray(self.center) + rot @ local

    def rotation(self) -> np.ndarray:
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


@dataclass
class Placed:
    """An object of the home: its Housekeep name, class, size and where it was put."""

    name: str
    housekeep: str
    cls: URIRef
    size: tuple[float, float, float]
    landmark: str
    pose: np.ndarray


@dataclass
class Home:
    """A generated home: its YAML text, landmarks, objects and what was dropped."""

    seed: int
    text: str
    landmarks: dict[str, Landmark]
    objects: list[Placed]
    rooms: dict[str, tuple[str, tuple[float, float, float, float]]]
    dropped: list[str] = field(default_factory=list)
    namespace: str = ""
    world: str = "housekeep"

    def iri(self, name: str) -> URIRef:
        return URIRef(self.namespace + name)

    def kb(self) -> KnowledgeBase:
        """A fresh KB with homekb's ontology and this home."""
        kb = KnowledgeBase()
        triples, report = compile_home(kb, self.text, f"<bench home {self.seed}>")
        with kb.transaction():
            kb.add_triples(triples)
        kb.warnings.extend(report.warnings)
        return kb


class _Builder:
    def __init__(self, seed: int, extra_rooms: tuple[str, ...] = ()) -> None:
        self.seed = seed
        self.rng = np.random.default_rng(seed)
        self.furniture: list[dict] = []
        self.landmarks: dict[str, Landmark] = {}
        self.counter = 0
        self.rooms: dict[str, tuple[str, tuple[float, float, float, float]]] = {}
        self.doors: dict[str, list[Polygon]] = {}
        self.occupied: dict[str, list[Polygon]] = {}
        self.fronts: dict[str, list[Polygon]] = {}
        self.sides: dict[str, list[tuple[str, float, float]]] = {}
        types = list(BASE_ROOMS) + [r for r in OPTIONAL_ROOMS if self.rng.random() < 0.5]
        types += list(extra_rooms)
        self.rng.shuffle(types)
        self.types = types

    def name(self, stem: str) -> str:
        self.counter += 1
        return f"{stem}{self.counter}"

    def uniform(self, low: float, high: float) -> float:
        return float(self.rng.uniform(low, high))

    # --------------------------------------------------------------- layout
    def layout(self) -> None:
        n = len(self.types)
        first = (n + 1) // 2
        rows = [self.types[:first], self.types[first:]]
        y = 0.0
        rects: dict[str, tuple[float, float, float, float]] = {}
        counts: dict[str, int] = {}
        for row in rows:
            depth = max(self.uniform(*ROOM_SIZES[t][1]) for t in row) if row else 0
            x = 0.0
            for t in row:
                counts[t] = counts.get(t, 0) + 1
                name = f"{''.join(w.capitalize() for w in t.split('_'))}{counts[t]}"
                width = self.uniform(*ROOM_SIZES[t][0])
                rects[name] = (round(x, 2), round(y, 2), round(x + width, 2), round(y + depth, 2))
                self.rooms[name] = (t, rects[name])
                x += width
            y += depth
        # shared walls
        names = list(rects)
        shared = []
        for i, a in enumerate(names):
            for b in names[i + 1:]:
                seg = _shared(rects[a], rects[b])
                if seg is not None:
                    shared.append((a, b, seg))
        # doors: a random spanning tree, plus extra doors
        order = list(range(len(shared)))
        self.rng.shuffle(order)
        parent = {r: r for r in names}

        def find(r: str) -> str:
            while parent[r] != r:
                parent[r] = parent[parent[r]]
                r = parent[r]
            return r

        with_door = set()
        for k in order:
            a, b, seg = shared[k]
            if _length(seg) < DOOR_WIDTH + 0.8:
                continue
            if find(a) != find(b):
                parent[find(a)] = find(b)
                with_door.add(k)
        for k in order:
            if k not in with_door and _length(seg := shared[k][2]) >= DOOR_WIDTH + 0.8 \
                    and self.rng.random() < 0.3:
                with_door.add(k)
        for room in names:
            self.doors[room] = []
            self.occupied[room] = []
            self.fronts[room] = []
        for k, (a, b, seg) in enumerate(shared):
            (x0, y0), (x1, y1) = seg
            horizontal = abs(y0 - y1) < 1e-9
            length = _length(seg)
            pieces = [(0.0, length)]
            if k in with_door:
                start = self.uniform(0.4, length - DOOR_WIDTH - 0.4)
                pieces = [(0.0, start), (start + DOOR_WIDTH, length)]
                if horizontal:
                    gap = box(x0 + start, y0 - 1.2, x0 + start + DOOR_WIDTH, y0 + 1.2)
                else:
                    gap = box(x0 - 1.2, y0 + start, x0 + 1.2, y0 + start + DOOR_WIDTH)
                self.doors[a].append(gap)
                self.doors[b].append(gap)
            for lo, hi in pieces:
                if hi - lo < 0.05:
                    continue
                if horizontal:
                    cx, cy, size = x0 + (lo + hi) / 2, y0, [hi - lo, WALL_THICKNESS, WALL_HEIGHT]
                else:
                    cx, cy, size = x0, y0 + (lo + hi) / 2, [WALL_THICKNESS, hi - lo, WALL_HEIGHT]
                self.furniture.append({"name": self.name("Wall"), "class": "Wall",
                                       "pose": {"x": round(cx, 3), "y": round(cy, 3),
                                                "z": WALL_HEIGHT / 2},
                                       "size": [round(v, 3) for v in size]})
                wall = box(cx - size[0] / 2, cy - size[1] / 2, cx + size[0] / 2,
                           cy + size[1] / 2)
                self.occupied[a].append(wall)
                self.occupied[b].append(wall)

    # ------------------------------------------------------------ placement
    def _wall_frame(self, room: str, side: str) -> tuple[np.ndarray, np.ndarray, float, float]:
        """(origin of the side, direction along it, inward normal ... as arrays), length."""
        x0, y0, x1, y1 = self.rooms[room][1]
        inset = WALL_THICKNESS / 2
        if side == "S":
            return np.array([x0, y0 + inset]), np.array([1.0, 0.0]), x1 - x0, 90.0
        if side == "N":
            return np.array([x0, y1 - inset]), np.array([1.0, 0.0]), x1 - x0, -90.0
        if side == "W":
            return np.array([x0 + inset, y0]), np.array([0.0, 1.0]), y1 - y0, 0.0
        return np.array([x1 - inset, y0]), np.array([0.0, 1.0]), y1 - y0, 180.0

    def _free(self, room: str, shape: Polygon, clearance: float = 0.02,
              floor: bool = True, front: Polygon | None = None,
              ignore_fronts: bool = False) -> bool:
        """Whether ``shape`` stands inside the room, clear of doorways, of other furniture
        and of the zones kept free in front of furniture (``front``: this item's own)."""
        x0, y0, x1, y1 = self.rooms[room][1]
        inner = box(x0 + WALL_THICKNESS / 2 - 1e-6, y0 + WALL_THICKNESS / 2 - 1e-6,
                    x1 - WALL_THICKNESS / 2 + 1e-6, y1 - WALL_THICKNESS / 2 + 1e-6)
        if not inner.contains(shape):
            return False
        grown = shape.buffer(clearance, join_style=2)
        if any(grown.intersects(d) for d in self.doors[room]):
            return False
        if floor and any(grown.intersects(o) for o in self.occupied[room]
                         if o.area > 0):
            return False
        if floor and not ignore_fronts and any(shape.intersects(f) for f in self.fronts[room]):
            return False
        if front is not None and any(front.intersects(o) for o in self.occupied[room]
                                     if o.area > 0):
            return False
        return True

    def wall_slot(self, room: str, width: float, depth: float, tries: int = 40,
                  sides: str = "NSWE") -> tuple[np.ndarray, float] | None:
        """A free spot (centre x, y and facing) against a wall for a width x depth item."""
        options = list(sides)
        for _ in range(tries):
            side = options[int(self.rng.integers(len(options)))]
            origin, along, length, facing = self._wall_frame(room, side)
            if length < width + 0.1:
                continue
            t = self.uniform(width / 2 + 0.05, length - width / 2 - 0.05)
            normal = np.array([math.cos(math.radians(facing)), math.sin(math.radians(facing))])
            centre = origin + along * t + normal * (depth / 2 + 0.005)
            shape = _rect(centre, along, normal, width, depth)
            zone = _rect(centre + normal * (depth / 2 + FRONT_ZONE / 2), along, normal,
                         width, FRONT_ZONE)
            if self._free(room, shape, front=zone):
                return centre, facing
        return None

    def add(self, room: str, cls: str, receptacle: str, centre: np.ndarray, facing: float,
            size: tuple[float, float, float], z: float | None = None, *,
            joint: dict | None = None, inside: bool = False, surface: bool = False,
            levels: tuple[float, ...] = (0.02,), floor: bool = True, stem: str | None = None
            ) -> Landmark:
        name = self.name(stem or local_name(cls.split(":")[-1]).split("-")[0])
        d, w, h = size
        zc = h / 2 if z is None else z
        entry = {"name": name, "class": cls, "room": room,
                 "pose": {"x": round(float(centre[0]), 3), "y": round(float(centre[1]), 3),
                          "z": round(zc, 3), "facing": round(facing, 3)},
                 "size": {"depth": round(d, 3), "width": round(w, 3), "height": round(h, 3)}}
        if joint is not None:
            entry["parts"] = [{"name": f"{name}Front", "joint": dict(joint)}]
        self.furniture.append(entry)
        yaw = math.radians(facing + 180.0)
        lm = Landmark(name, cls, room, self.rooms[room][0], receptacle,
                      (float(centre[0]), float(centre[1]), zc), yaw, (d, w, h),
                      closed=joint is not None, holds_inside=inside or joint is not None,
                      surface=surface, levels=levels)
        self.landmarks[name] = lm
        if floor:
            normal = np.array([math.cos(math.radians(facing)), math.sin(math.radians(facing))])
            along = np.array([-normal[1], normal[0]])
            self.occupied[room].append(_rect(np.asarray(centre[:2]), along, normal, w, d))
            ahead = np.asarray(centre[:2]) + normal * (d / 2 + FRONT_ZONE / 2)
            self.fronts[room].append(_rect(ahead, along, normal, w, FRONT_ZONE))
        return lm

    def hinged(self, side: str | None = None) -> dict:
        return {"type": "hinged", "side": side or ("left" if self.rng.random() < 0.5 else "right"),
                "max": 1.57}

    def drawer_heights(self, total: float, count: int) -> list[float]:
        for _ in range(200):
            cuts = sorted(self.rng.uniform(0, total, count - 1))
            heights = np.diff([0.0, *cuts, total])
            if np.all(heights >= 0.12):
                return [float(h) for h in heights]
        return [total / count] * count

    def drawer_column(self, room: str, receptacle: str, centre: np.ndarray, facing: float,
                      width: float, depth: float, total: float, count: int) -> None:
        z = 0.0
        for k, h in enumerate(self.drawer_heights(total, count)):
            self.add(room, "Drawer", receptacle, centre, facing, (depth, width, h - 0.005),
                     z + h / 2, joint={"type": "prismatic", "max": round(0.8 * depth, 3)},
                     floor=(k == 0))
            z += h

    # ---------------------------------------------------------------- rooms
    def furnish(self) -> None:
        for room, (rtype, _) in sorted(self.rooms.items()):
            present = room_receptacles().get(rtype, frozenset())
            getattr(self, f"_{rtype}")(room, present)

    def _counter_run(self, room: str, present: frozenset, modules: list[str],
                     fridge: bool, wall_cupboards: int, microwave: bool) -> None:
        length = MODULE * len(modules) + (0.65 if fridge else 0.0)
        slot = None
        while modules and slot is None:
            length = MODULE * len(modules) + (0.65 if fridge else 0.0)
            slot = self.wall_slot(room, length, 0.62)
            if slot is None:
                modules = modules[:-1]
        if slot is None:
            return
        centre, facing = slot
        normal = np.array([math.cos(math.radians(facing)), math.sin(math.radians(facing))])
        along = np.array([-normal[1], normal[0]])
        start = centre - along * length / 2
        offset = 0.0
        if fridge:
            c = start + along * 0.325 + normal * (0.65 / 2 - 0.31)
            self.add(room, "Refrigerator", "fridge", c, facing, (0.65, 0.6, 1.8),
                     joint=self.hinged(), inside=True, levels=(0.02, 0.45, 0.9, 1.3))
            offset = 0.65
        run_start = offset
        for kind in modules:
            c = start + along * (offset + MODULE / 2) + normal * 0.0
            if kind == "drawers":
                self.drawer_column(room, "bottom_cabinet", c, facing, MODULE - 0.004, 0.6,
                                   COUNTER_HEIGHT, int(self.rng.integers(2, 5)))
            elif kind == "cupboard":
                self.add(room, "Cupboard", "bottom_cabinet", c, facing,
                         (0.6, MODULE - 0.004, COUNTER_HEIGHT - 0.005), joint=self.hinged(),
                         levels=(0.02, 0.42))
            elif kind == "dishwasher":
                self.add(room, "Dishwasher", "dishwasher", c, facing,
                         (0.6, MODULE - 0.004, COUNTER_HEIGHT - 0.005),
                         joint=self.hinged("bottom"), levels=(0.1, 0.45))
            elif kind == "oven":
                self.add(room, "Oven", "oven", c, facing, (0.6, MODULE - 0.004,
                                                           COUNTER_HEIGHT - 0.005),
                         joint=self.hinged("bottom"), levels=(0.15,))
            elif kind == "sink":
                self.add(room, "Sink", "sink", c, facing, (0.6, MODULE - 0.004,
                                                           COUNTER_HEIGHT - 0.005),
                         inside=True, levels=(0.6,))
            offset += MODULE
        span = offset - run_start
        if span > 0:
            c = start + along * (run_start + span / 2) + normal * 0.01
            top = self.add(room, "CounterTop", "counter", c, facing, (0.62, span, 0.04),
                           COUNTER_HEIGHT + 0.02, surface=True, floor=False)
            if microwave and "microwave" in present and span >= 1.2:
                t = self.uniform(0.3, span - 0.3)
                mc = start + along * (run_start + t) + normal * 0.05
                self.add(room, "MicrowaveOven", "microwave", mc, facing, (0.4, 0.5, 0.3),
                         COUNTER_HEIGHT + 0.04 + 0.15, joint=self.hinged("left"), floor=False)
            for _ in range(wall_cupboards):
                if span < MODULE:
                    break
                k = int(self.rng.integers(0, int(span / MODULE)))
                wc = start + along * (run_start + k * MODULE + MODULE / 2) - normal * 0.13
                if any(lm.cls == "Cupboard" and lm.center[2] > 1.0 and
                       math.dist(lm.center[:2], wc) < 0.3 for lm in self.landmarks.values()):
                    continue
                self.add(room, "Cupboard", "top_cabinet", wc, facing, (0.35, MODULE - 0.004, 0.7),
                         1.75, joint=self.hinged(), floor=False, levels=(0.02, 0.36))
            del top

    def _table(self, room: str, cls: str, receptacle: str, size: tuple[float, float, float],
               chairs: int) -> None:
        x0, y0, x1, y1 = self.rooms[room][1]
        d, w, h = size
        for _ in range(60):
            span = max(d, w) / 2 + 1.0
            cx = self.uniform(x0 + span, x1 - span) if x1 - x0 > 2 * span else (x0 + x1) / 2
            cy = self.uniform(y0 + span, y1 - span) if y1 - y0 > 2 * span else (y0 + y1) / 2
            facing = float(self.rng.choice([0.0, 90.0, 180.0, -90.0]))
            normal = np.array([math.cos(math.radians(facing)), math.sin(math.radians(facing))])
            along = np.array([-normal[1], normal[0]])
            shape = _rect(np.array([cx, cy]), along, normal, w, d)
            if self._free(room, shape, FREE_CLEARANCE):
                self.add(room, cls, receptacle, np.array([cx, cy]), facing, size, surface=True)
                for k in range(chairs):
                    sign = 1 if k % 2 == 0 else -1
                    cc = np.array([cx, cy]) + along * sign * (w / 2 + 0.3)
                    seat = _rect(cc, along, normal, 0.45, 0.45)
                    if self._free(room, seat, 0.05):
                        self.add(room, "Chair-PieceOfFurniture", "chair", cc, facing + 90 * sign,
                                 (0.45, 0.45, 0.45), surface=True)
                return

    def _against_wall(self, room: str, cls: str, receptacle: str,
                      size: tuple[float, float, float], **kwargs) -> Landmark | None:
        slot = self.wall_slot(room, size[1], size[0])
        if slot is None:
            return None
        centre, facing = slot
        return self.add(room, cls, receptacle, centre, facing, size, **kwargs)

    def _shelf(self, room: str) -> None:
        h = self.uniform(1.4, 1.9)
        self._against_wall(room, "homekb:Shelf", "shelf", (0.35, self.uniform(0.7, 1.1), h),
                           inside=True, levels=tuple(0.02 + k * 0.4 for k in range(int(h / 0.4))))

    def _chest(self, room: str, receptacle: str = "chest") -> None:
        width, depth = self.uniform(0.7, 1.0), 0.5
        slot = self.wall_slot(room, width, depth)
        if slot is not None:
            self.drawer_column(room, receptacle, slot[0], slot[1], width, depth,
                               self.uniform(0.75, 1.0), int(self.rng.integers(3, 5)))

    def _cabinet(self, room: str, cls: str = "Cabinet-PieceOfFurniture",
                 receptacle: str = "bottom_cabinet") -> None:
        self._against_wall(room, cls, receptacle,
                           (0.45, self.uniform(0.6, 0.9), self.uniform(0.7, 0.9)),
                           joint=self.hinged(), levels=(0.02, 0.4))

    def _kitchen(self, room: str, present: frozenset) -> None:
        count = int(self.rng.integers(3, 6))
        modules = ["dishwasher"] if "dishwasher" in present else []
        modules += ["oven"] if "oven" in present else []
        modules += ["sink"] if "sink" in present else []
        modules += ["drawers" if self.rng.random() < 0.5 else "cupboard" for _ in range(count)]
        self.rng.shuffle(modules)
        self._counter_run(room, present, modules, "fridge" in present,
                          int(self.rng.integers(1, 4)) if "top_cabinet" in present else 0, True)
        if "table" in present:
            self._table(room, "KitchenTable", "table", (0.8, self.uniform(1.0, 1.4), 0.75), 2)
        if "shelf" in present and self.rng.random() < 0.5:
            self._shelf(room)

    def _living_room(self, room: str, present: frozenset) -> None:
        sofa = self._against_wall(room, "Sofa-PieceOfFurniture", "sofa",
                                  (0.9, self.uniform(1.8, 2.3), 0.45), surface=True)
        if sofa is not None and "coffee_table" in present:
            front = np.array([math.cos(sofa.yaw + math.pi), math.sin(sofa.yaw + math.pi)])
            centre = np.array(sofa.center[:2]) + front * (0.45 + 0.45 + 0.3)
            along = np.array([-front[1], front[0]])
            shape = _rect(centre, along, front, 1.1, 0.6)
            if self._free(room, shape, 0.3, ignore_fronts=True):
                self.add(room, "CoffeeTable-PieceOfFurniture", "coffee_table", centre,
                         math.degrees(sofa.yaw + math.pi), (0.6, 1.1, 0.45), surface=True)
        if "sofa_chair" in present:
            self._against_wall(room, "homekb:Armchair", "sofa_chair", (0.8, 0.8, 0.45),
                               surface=True)
        if "shelf" in present:
            self._shelf(room)
        if "bottom_cabinet" in present:
            self._cabinet(room)
        if "console_table" in present:
            self._against_wall(room, "homekb:Table", "console_table",
                               (0.4, self.uniform(1.0, 1.3), 0.8), surface=True)
        if "chest" in present and self.rng.random() < 0.5:
            self._chest(room)

    def _bedroom(self, room: str, present: frozenset) -> None:
        self._against_wall(room, "Bed-PieceOfFurniture", "bed",
                           (2.05, self.uniform(1.4, 1.7), 0.5), surface=True)
        if "chest" in present:
            self._chest(room)
        if "bottom_cabinet" in present:
            self._cabinet(room)
        if "shelf" in present:
            self._shelf(room)
        if "table" in present:
            self._against_wall(room, "homekb:Table", "table", (0.6, self.uniform(1.0, 1.2), 0.75),
                               surface=True)
        if "chair" in present and self.rng.random() < 0.5:
            self._against_wall(room, "Chair-PieceOfFurniture", "chair", (0.45, 0.45, 0.45),
                               surface=True)

    def _bathroom(self, room: str, present: frozenset) -> None:
        modules = ["sink"] + ["drawers" if self.rng.random() < 0.5 else "cupboard"
                              for _ in range(int(self.rng.integers(1, 3)))]
        self._counter_run(room, present, modules, False, 0, False)
        if "top_cabinet" in present:
            sink = next((lm for lm in self.landmarks.values()
                         if lm.room == room and lm.cls == "Sink"), None)
            if sink is not None:
                back = np.array([math.cos(sink.yaw), math.sin(sink.yaw)])
                c = np.array(sink.center[:2]) + back * (0.3 - 0.09)
                self.add(room, "homekb:BathroomCabinet", "top_cabinet", c,
                         math.degrees(sink.yaw + math.pi), (0.16, 0.6, 0.6), 1.6,
                         joint=self.hinged(), floor=False, levels=(0.02, 0.3))
        if "toilet" in present:
            self._against_wall(room, "homekb:Toilet", "toilet", (0.65, 0.4, 0.45), surface=True)
        if "bathtub" in present:
            self._against_wall(room, "Bathtub", "bathtub", (0.75, 1.7, 0.55), inside=True,
                               levels=(0.05,))
        if "shelf" in present and self.rng.random() < 0.5:
            self._shelf(room)

    def _home_office(self, room: str, present: frozenset) -> None:
        desk = self._against_wall(room, "Desk-PieceOfFurniture", "table",
                                  (0.7, self.uniform(1.2, 1.6), 0.75), surface=True)
        if "shelf" in present:
            self._shelf(room)
        if "bottom_cabinet" in present:
            if self.rng.random() < 0.5:
                self._chest(room, "bottom_cabinet")
            else:
                self._cabinet(room)
        if "office_chair" in present and desk is not None:
            self._against_wall(room, "Chair-PieceOfFurniture", "office_chair",
                               (0.5, 0.5, 0.45), surface=True)
        if "top_cabinet" in present:
            slot = self.wall_slot(room, 0.8, 0.35)
            if slot is not None:
                self.add(room, "Cabinet-PieceOfFurniture", "top_cabinet", slot[0], slot[1],
                         (0.35, 0.8, 0.6), 1.7, joint=self.hinged(), floor=False,
                         levels=(0.02, 0.3))

    def _dining_room(self, room: str, present: frozenset) -> None:
        self._table(room, "DiningRoomTable", "table", (0.9, self.uniform(1.4, 1.8), 0.75), 2)
        if "bottom_cabinet" in present:
            self._cabinet(room)
        if "console_table" in present:
            self._against_wall(room, "homekb:Table", "console_table",
                               (0.4, self.uniform(1.0, 1.3), 0.8), surface=True)

    # -------------------------------------------------------------- objects
    def objects(self, kb: KnowledgeBase, count: int,
                weigh: Callable[[str, URIRef], list[tuple[Landmark, float]]]) -> list[Placed]:
        """Up to ``count`` objects, each put on or in a landmark drawn by ``weigh``."""
        from homekb.kb.fit import may_lie_down, typical_size

        pool = grounded_objects(kb)
        names = sorted(pool)
        chosen = [names[i] for i in self.rng.permutation(len(names))]
        placed: list[Placed] = []
        used: dict[str, list[tuple[float, Polygon]]] = {}
        for hk in chosen:
            if len(placed) >= count:
                break
            cls = pool[hk]
            typical = typical_size(kb, cls)
            size = tuple(round(v * self.uniform(0.85, 1.15), 3) for v in typical)
            lying = may_lie_down(kb, cls)
            options = [(lm, w) for lm, w in weigh(hk, cls) if w > 0]
            if not options:
                continue
            for _ in range(12):
                weights = np.array([w for _, w in options], dtype=float)
                lm = options[int(self.rng.choice(len(options), p=weights / weights.sum()))][0]
                pose = self.pose_in(lm, size, lying, used)
                if pose is not None:
                    name = f"{local_name(str(cls)).split('-')[0]}{self.counter + 1}"
                    self.counter += 1
                    placed.append(Placed(name, hk, cls, size, lm.name, pose))
                    break
        return placed

    def options(self, hk: str, visible: bool | None = None, exclude: str | None = None,
                misplaced: bool = False) -> list[tuple[Landmark, float]]:
        """The home's landmarks for the object, weighted by Housekeep's judgements."""
        table = {(j.room, j.receptacle): j.correct + (j.misplaced if misplaced else 0)
                 for j in judgements()[hk]}
        found = []
        for lm in self.landmarks.values():
            if lm.name == exclude:
                continue
            if visible is True and lm.closed:
                continue
            if visible is False and not lm.closed:
                continue
            w = table.get((lm.room_type, lm.receptacle), 0)
            if w > 0 and (lm.surface or lm.holds_inside):
                found.append((lm, float(w)))
        return found

    def pose_in(self, lm: Landmark, size: tuple[float, float, float], may_lie: bool,
                used: dict[str, list[tuple[float, Polygon]]]) -> np.ndarray | None:
        """A pose for an object of ``size`` on or in ``lm`` that overlaps nothing there."""
        d, w, h = lm.size
        if lm.holds_inside:
            interior = (d - WALL_CLEARANCE, w - WALL_CLEARANCE, h - WALL_CLEARANCE)
            fill = sum(o[0] for o in used.get(lm.name, []))
            if size[0] * size[1] * size[2] > FILL_LIMIT * np.prod(interior) - fill:
                return None
            how = orientation_that_fits(size, interior, may_lie)
            if how is None:
                return None
        for _ in range(30):
            if lm.holds_inside:
                ext, rot = self._orient(size, interior, may_lie)
                if ext is None:
                    return None
                levels = [lv for lv in lm.levels if lv + ext[2] <= h - 0.01]
                if not levels:
                    return None
                level = levels[int(self.rng.integers(len(levels)))]
                lz = -h / 2 + level + ext[2] / 2
                hx, hy = d / 2 - ext[0] / 2 - 0.02, w / 2 - ext[1] / 2 - 0.02
            else:
                turn = self.rng.random() < 0.5
                ext = (size[1], size[0], size[2]) if turn else size
                rot = _rot_z(math.pi / 2) if turn else np.eye(3)
                lz = h / 2 + ext[2] / 2
                hx, hy = d / 2 - ext[0] / 2 - 0.03, w / 2 - ext[1] / 2 - 0.03
            if hx < 0 or hy < 0:
                return None
            lx, ly = self.uniform(-hx, hx), self.uniform(-hy, hy)
            # keep off the centre line, so no rule takes a container to be on its contents
            if lm.holds_inside and abs(ly) < 0.02:
                continue
            foot = box(lx - ext[0] / 2, ly - ext[1] / 2, lx + ext[0] / 2, ly + ext[1] / 2)
            key = f"{lm.name}@{round(lz, 2)}"
            if any(foot.intersects(p) for _, p in used.get(key, [])):
                continue
            if not lm.holds_inside and self._under_something(lm, lx, ly, ext):
                continue
            used.setdefault(key, []).append((0.0, foot))
            used.setdefault(lm.name, []).append((float(np.prod(size)), foot))
            pose = np.eye(4)
            pose[:3, :3] = lm.rotation() @ rot
            pose[:3, 3] = lm.local_to_world(np.array([lx, ly, lz]))
            return pose
        return None

    def _under_something(self, lm: Landmark, lx: float, ly: float,
                         ext: tuple[float, float, float]) -> bool:
        """Whether a spot on ``lm``'s top is covered by furniture standing on it."""
        point = lm.local_to_world(np.array([lx, ly, lm.size[2] / 2]))
        for other in self.landmarks.values():
            if other is lm or abs(other.center[2] - other.size[2] / 2 - point[2]) > 0.2:
                continue
            local = other.rotation().T @ (point - np.asarray(other.center))
            if (abs(local[0]) <= other.size[0] / 2 + ext[0] and
                    abs(local[1]) <= other.size[1] / 2 + ext[1]):
                return True
        return False

    def _orient(self, size: tuple[float, float, float], interior: tuple[float, float, float],
                may_lie: bool) -> tuple[tuple[float, float, float] | None, np.ndarray]:
        """Extents along the container's axes and the rotation that gives them."""
        d, w, h = size
        inner_d, inner_w, inner_h = interior
        if h <= inner_h and d <= inner_d and w <= inner_w:
            return (d, w, h), np.eye(3)
        if h <= inner_h and w <= inner_d and d <= inner_w:
            return (w, d, h), _rot_z(math.pi / 2)
        if may_lie:
            for perm in permutations(range(3)):
                ext = tuple(size[i] for i in perm)
                if perm[2] != 2 and ext[0] <= inner_d and ext[1] <= inner_w and ext[2] <= inner_h:
                    return ext, _permutation(perm)
        return None, np.eye(3)


def _permutation(perm: tuple[int, int, int]) -> np.ndarray:
    """A rotation whose row i picks the object's axis perm[i] (extent along container axis i)."""
    m = np.zeros((3, 3))
    for i, j in enumerate(perm):
        m[i, j] = 1.0
    if np.linalg.det(m) < 0:
        m[0] *= -1.0
    return m


def _rot_z(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _rect(centre: np.ndarray, along: np.ndarray, normal: np.ndarray, width: float,
          depth: float) -> Polygon:
    c = np.asarray(centre[:2], dtype=float)
    a, n = np.asarray(along) * width / 2, np.asarray(normal) * depth / 2
    return Polygon([tuple(c - a - n), tuple(c + a - n), tuple(c + a + n), tuple(c - a + n)])


def _shared(a: tuple[float, float, float, float], b: tuple[float, float, float, float]
            ) -> tuple[tuple[float, float], tuple[float, float]] | None:
    ax0, ay0, ax1, ay1 = a
    bx0, by0, bx1, by1 = b
    for x in (ax0, ax1):
        if abs(x - bx0) < 1e-6 or abs(x - bx1) < 1e-6:
            lo, hi = max(ay0, by0), min(ay1, by1)
            if hi - lo > 1e-6:
                return (x, lo), (x, hi)
    for y in (ay0, ay1):
        if abs(y - by0) < 1e-6 or abs(y - by1) < 1e-6:
            lo, hi = max(ax0, bx0), min(ax1, bx1)
            if hi - lo > 1e-6:
                return (lo, y), (hi, y)
    return None


def _length(seg: tuple[tuple[float, float], tuple[float, float]]) -> float:
    return math.dist(seg[0], seg[1])


HOUSEKEEP, PRIOR = "housekeep", "prior"


def _document(builder: _Builder, namespace: str, seed: int, objects: list[Placed]) -> str:
    document = {
        "homekb": 1, "namespace": namespace, "map": f"BenchHome{seed}",
        "label": f"object-search benchmark home {seed}", "time": 1700000000,
        # room boxes overlap by 1 cm, so that rounding never leaves a gap between rooms
        "rooms": [{"name": name, "class": ROOM_CLASSES[rtype],
                   "box": {"x": [rect[0] - 0.005, rect[2] + 0.005],
                           "y": [rect[1] - 0.005, rect[3] + 0.005]}}
                  for name, (rtype, rect) in sorted(builder.rooms.items())],
        "furniture": builder.furniture,
        "objects": [{"name": o.name, "class": _class_name(o.cls),
                     "pose": {"matrix": [[round(float(v), 5) for v in row] for row in o.pose]},
                     "size": list(o.size)} for o in objects],
    }
    return yaml.safe_dump(document, sort_keys=False, width=100)


def generate(seed: int, n_objects: int = N_OBJECTS, extra_rooms: tuple[str, ...] = (),
             world: str = HOUSEKEEP, kb: KnowledgeBase | None = None) -> Home:
    """Generate home ``seed`` (see the module docstring).

    ``world`` says where objects are put: ``housekeep`` (where Housekeep's annotators put
    them, ``n_correct``) or ``prior`` (drawn from homekb's own prior for the object
    over this home's landmarks, :class:`homekb.planning.priors.PriorModel`: the issue's
    "objects placed by the priors", the best case for prior-driven search).
    """
    builder = _Builder(seed, extra_rooms)
    builder.layout()
    builder.furnish()
    ontology_kb = kb or KnowledgeBase()
    namespace = f"http://homekb.org/bench/home{seed}#"
    if world == HOUSEKEEP:
        def weigh(hk: str, cls: URIRef) -> list[tuple[Landmark, float]]:
            return builder.options(hk)
    elif world == PRIOR:
        from homekb.planning.priors import PriorModel

        bare = Home(seed, _document(builder, namespace, seed, []), builder.landmarks, [],
                    dict(builder.rooms), [], namespace)
        model = PriorModel(bare.kb())

        def weigh(hk: str, cls: URIRef) -> list[tuple[Landmark, float]]:
            prior = model.prior(cls).as_dict()
            return [(lm, prior.get(bare.iri(lm.name), 0.0)) for lm in builder.landmarks.values()
                    if lm.surface or lm.holds_inside]
    else:
        raise ValueError(f"unknown world {world!r}: {HOUSEKEEP} or {PRIOR}")
    objects = builder.objects(ontology_kb, n_objects, weigh)
    text = _document(builder, namespace, seed, objects)
    return Home(seed, text, builder.landmarks, objects, dict(builder.rooms), [], namespace,
                world)


def validate(home: Home, kb: KnowledgeBase) -> list[Placed]:
    """The objects whose landmark in the scene graph is the intended one; the others are
    recorded in ``home.dropped``."""
    sg = scene_graph(kb)
    good = []
    for obj in home.objects:
        found = sg.landmark_of(home.iri(obj.name))
        if found == home.iri(obj.landmark):
            good.append(obj)
        else:
            home.dropped.append(f"{obj.name} meant for {obj.landmark}, the scene graph has "
                                f"{local_name(str(found)) if found else 'nothing'}")
    return good


def _class_name(cls: URIRef) -> str:
    text = str(cls)
    if text.startswith("http://knowrob.org/kb/knowrob.owl#"):
        return text.split("#", 1)[1]
    if text.startswith("http://homekb.org/ontology#"):
        return "homekb:" + text.split("#", 1)[1]
    return text


def outline(home: Home) -> Polygon:
    """The union of the home's room boxes."""
    return unary_union([box(r[0], r[1], r[2], r[3]) for _, r in home.rooms.values()])


__all__ = ["HOUSEKEEP", "Home", "Landmark", "N_OBJECTS", "PRIOR", "Placed", "generate",
           "outline", "validate"]
