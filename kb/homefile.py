"""homekb home files: a home described by hand in YAML, compiled to KnowRob map triples.

A home file compiles to exactly the triples a real KnowRob semantic map uses, so
everything downstream (Prolog, SPARQL, computables, planning, the simulator)
handles one representation:

* each room, piece of furniture, part and object is an individual with
  ``rdf:type`` its class (and ``owl:NamedIndividual``), ``rdfs:label`` when given,
  ``knowrob:mainColorOfObject`` ("r g b a") when a ``colour`` is given,
  ``knowrob:massOfObject`` (kg, ``xsd:double``) when an object's ``mass`` is given,
  ``knowrob:depthOfObject`` / ``widthOfObject`` / ``heightOfObject`` (x, y, z
  extents in metres, ``xsd:double``);
* rooms, furniture and loose objects are ``knowrob:describedInMap`` the home's
  ``knowrob:SemanticEnvironmentMap`` individual; parts are not (as in CCRL2), so
  the map's root objects are exactly the rooms, furniture and objects;
* furniture and objects are linked to their room by ``homekb:inRoom`` (given, or
  the room whose outline holds the object's x, y, or its support's room); a room
  with an outline carries it as a WKT string, ``homekb:floorPolygon``, and is also
  a box (its outline's bounding box, ``height`` high) with a pose, like the rest;
* a pose is a ``knowrob:SemanticMapPerception`` (``X_HomekbPerception``) with
  ``knowrob:objectActedOn`` X, ``knowrob:startTime`` a ``knowrob:TimePoint``
  (``timepoint_<seconds>``) and ``knowrob:eventOccursAt`` a
  ``knowrob:RotationMatrix3D`` (``X_HomekbPose``) with ``m00`` .. ``m33``
  (row-major) -- the same node names :meth:`KnowledgeBase.set_pose` writes, so a
  later move rewrites them;
* parts hang off their parent by ``knowrob:properPhysicalParts``. A moving front
  is linked the CCRL2 way: the parent (a Drawer individual is the fixed carcass)
  has the front (a Door) and the joint as parts, ``knowrob:prismaticallyConnectedTo``
  or ``knowrob:hingedTo`` the front; the joint (``knowrob:PrismaticJoint`` or
  ``knowrob:HingedJoint``) is ``knowrob:connectedTo-Rigidly`` both, has
  ``knowrob:minJointValue`` / ``maxJointValue``, ``knowrob:direction`` a
  ``knowrob:Vector`` (``vectorX/Y/Z``, map frame: the direction a prismatic front
  slides out, or the hinge axis, right-handed so that a positive angle swings the
  door open), ``homekb:jointValue`` (its current value) and a pose: a prismatic
  joint sits at the closed front's centre, a hinge on its hinge line;
* an opening trajectory is ``knowrob:openingTrajectory`` an ``knowrob:ArmTrajectory``
  with ``knowrob:pointOnTrajectory`` ``knowrob:Point3D`` points, told in order;
  each point is posed by a ``knowrob:TouchPerception`` one second after the one
  before it and carries ``homekb:pointIndex`` (0-based), so the order is
  recoverable by time, by index, and by insertion order (what KnowRob returns).

Frames and conventions (KnowRob's, see :mod:`homekb.kb.geometry`): map x, y on the
floor, z up, metres; an object's pose is its box centre; ``depth`` is along its
local x, ``width`` along y, ``height`` along z. **The front of a piece of
furniture is its local -x face**, as in the CCRL2 and IAI kitchen maps: a drawer
slides out along local -x. ``yaw`` (degrees) turns the local x axis about z;
``facing`` (degrees) is the compass heading of the front instead, so
``facing: -90`` (front towards map -y) is ``yaw: 90``. Left and right of a hinge
are as seen by a person facing the front.

The complete format, by example (every key is shown; comments say what is
optional and what the default is):

.. code-block:: yaml

    homekb: 1                    # format version (optional)
    namespace: http://knowrob.org/kb/knowrob.owl#   # individuals' namespace (default KnowRob's)
    map: SemanticEnvironmentMap_Flat   # the map individual (default SemanticEnvironmentMap0)
    label: a one-room flat       # optional, the map's rdfs:label
    time: 1700000000             # seconds; start time of every pose (default 1700000000)
    prefixes:                    # optional extra prefixes for class names
      ex: http://example.org/home#

    rooms:
      - name: Kitchen1
        class: Kitchen           # bare names are KnowRob's (knowrob:Kitchen); or homekb:LivingRoom
        label: kitchen
        floor: [[0, 0], [4, 0], [4, 3], [0, 3]]   # optional outline, x y in metres; or
        # box: {x: [0, 4], y: [0, 3]}
        height: 2.5              # default 2.5; with an outline, the room is also a box

    furniture:
      - name: Cupboard1
        class: Cupboard
        label: cupboard under the window
        room: Kitchen1           # optional: found from the room outlines otherwise
        pose: {x: 1.0, y: 2.7, facing: -90}   # z defaults to standing on the floor
        # pose: {x: 1.0, y: 2.7, z: 0.43, yaw: 90}
        # pose: {matrix: [[0, -1, 0, 1.0], [1, 0, 0, 2.7], [0, 0, 1, 0.43], [0, 0, 0, 1]]}
        size: {depth: 0.6, width: 0.8, height: 0.86}   # or [depth, width, height]
        parts:
          - name: Door2          # a moving front: a part with a joint
            class: Door          # default Door for a part with a joint
            # size: default a 0.02 m panel 4 mm smaller than the parent's front face
            # at: default flush on the parent's front face; else
            #     {x: .., y: .., z: .., yaw: ..} centre in the parent's frame
            joint:
              name: Hinge3       # default <front>_Joint
              type: hinged       # hinged or prismatic
              side: left         # hinged: left, right, bottom or top, seen from the front
              min: 0.0           # default 0
              max: 1.57          # radians (hinged) or metres (prismatic); required
              value: 0.0         # current value, default min; the front is posed there
              # axis: [0, 0, -1] # parent frame; default from side (hinged) or [-1, 0, 0]
            parts:
              - name: Handle4
                class: Handle
                size: [0.03, 0.02, 0.2]
                # at: default on the front's outer face, near the free edge of a hinged
                #     door, centred on a drawer front
        opening_trajectory:      # optional; on the entry that owns the front
          name: ArmTrajectory5
          frame: local           # local (this entry's frame, default) or map
          points: [[-0.40, -0.3, 0.0], [-0.55, -0.2, 0.0], [-0.65, 0.0, 0.0]]
          # instead of points: count: 8 -- the handle's path along the joint
          # front: Door2         # which front, when the entry has several
      - name: CounterTop6
        class: CounterTop
        pose: {x: 2.5, y: 2.7, z: 0.88, facing: -90}
        size: [0.6, 1.6, 0.04]

    preferences:                 # optional: a person's placements (as for homekb prefer)
      receptacles: [cupboard, counter top]
      examples: [[cup, cupboard], [cheese, counter top]]

    objects:
      - name: Cup7
        class: Cup
        colour: red              # optional: a colour word or [r, g, b] from 0 to 1
        mass: 0.25               # optional, kg ("the heaviest cup" compares them)
        on: CounterTop6          # stands on its top; at: offset in its frame (x, y, yaw)
        at: {x: 0.0, y: 0.3}
        size: {depth: 0.08, width: 0.08, height: 0.1}
      - name: Cup8
        class: Cup
        in: Cupboard1            # rests inside, on a floor panel (level: height of the
        at: {x: 0.05, y: 0.2, level: 0.02}   # object's bottom above the box bottom, 0.02)
        size: [0.08, 0.08, 0.1]
      - name: Cheese9
        class: Cheese
        pose: {x: 3.0, y: 1.0, z: 0.02}       # size from the class's typical size, if any

Rules the compiler checks, each an :class:`InputError` naming the file, line and
term (the KB is unchanged on any error): YAML syntax; unknown keys; a missing or
non-positive size with no typical size in the ontology (``homekb:typicalDepth``,
``typicalWidth``, ``typicalHeight`` on the class or a superclass); a class the
KB's ontology does not know (close matches offered; skipped when the KB has no
ontology); a bad number; a name used twice or already in the KB; a reference
(``room``, ``on``, ``in``, ``front``) to nothing; an object that does not fit
where it is put ``in``; a matrix that is not a rigid transform; a joint value
outside its limits. Boxes that interpenetrate (other than parts and contents)
are reported as warnings.

>>> from homekb.kb.store import KnowledgeBase
>>> kb = KnowledgeBase(ontology=False)
>>> report = load_home(kb, HOMES_DIR / "demo.yaml")
>>> from homekb.kb.namespaces import KNOWROB
>>> float(kb.value(KNOWROB.Drawer13, KNOWROB.widthOfObject))
0.289
"""

from __future__ import annotations

import difflib
import math
import re
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from rdflib import OWL, RDF, RDFS, XSD, Literal, Namespace, URIRef
from rdflib.term import Node

from homekb.kb import geometry
from homekb.kb.colours import COLOURS, colour_literal
from homekb.kb.errors import InputError
from homekb.kb.inputfiles import read_text
from homekb.kb.knowrob_map import LoadReport
from homekb.kb.namespaces import (
    HOMEKB,
    KNOWROB,
    MAP_GRAPH,
    MATRIX_PROPERTIES,
    PREFIXES,
    local_name,
    short,
)
from homekb.kb.store import KnowledgeBase, Triple

HOMES_DIR = Path(__file__).resolve().parent / "homes"
DEFAULT_TIME = 1700000000
DEFAULT_MAP = "SemanticEnvironmentMap0"
#: Thickness of a front panel when the file gives none, metres.
FRONT_THICKNESS = 0.02
#: Gap left around a front so neighbouring fronts do not touch, metres.
FRONT_GAP = 0.004
#: Height of a container's inner floor above its box bottom (its bottom panel), metres.
FLOOR_PANEL = 0.02
#: Default room height, metres.
ROOM_HEIGHT = 2.5
_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_.\-]*$")
_HINGE_SIDES = ("left", "right", "bottom", "top")


# ------------------------------------------------------------------ YAML nodes
class _Y:
    """A YAML node with its line, and typed accessors that fail with file:line."""

    def __init__(self, node: yaml.Node, source: str) -> None:
        self.node = node
        self.source = source

    @property
    def line(self) -> int:
        return self.node.start_mark.line + 1

    def error(self, message: str) -> InputError:
        return InputError(message, source=self.source, line=self.line)

    def mapping(self, what: str, allowed: tuple[str, ...]) -> dict[str, _Y]:
        if not isinstance(self.node, yaml.MappingNode):
            raise self.error(f"{what} must be a mapping of keys to values")
        result: dict[str, _Y] = {}
        for key_node, value_node in self.node.value:
            key = _Y(key_node, self.source)
            if not isinstance(key_node, yaml.ScalarNode):
                raise key.error(f"{what}: a key must be a plain word")
            name = str(key_node.value)
            if name in result:
                raise key.error(f"{what}: key {name!r} given twice")
            if name not in allowed:
                close = difflib.get_close_matches(name, allowed, n=2, cutoff=0.6)
                hint = f" (did you mean: {', '.join(close)}?)" if close else ""
                raise key.error(f"{what}: unknown key {name!r}{hint}; "
                                f"known keys: {', '.join(allowed)}")
            result[name] = _Y(value_node, self.source)
        return result

    def sequence(self, what: str) -> list[_Y]:
        if isinstance(self.node, yaml.ScalarNode) and self.node.tag.endswith(":null"):
            return []
        if not isinstance(self.node, yaml.SequenceNode):
            raise self.error(f"{what} must be a list")
        return [_Y(child, self.source) for child in self.node.value]

    def text(self, what: str) -> str:
        if not isinstance(self.node, yaml.ScalarNode) or self.node.tag.endswith(":null"):
            raise self.error(f"{what} must be a single word or text")
        return str(self.node.value)

    def number(self, what: str) -> float:
        if not isinstance(self.node, yaml.ScalarNode) or self.node.tag.endswith(
                (":bool", ":null")):
            raise self.error(f"bad number for {what}: expected a number")
        raw = str(self.node.value)
        try:
            value = float(raw)
        except ValueError:
            raise self.error(f"bad number {raw!r} for {what}") from None
        if not math.isfinite(value):
            raise self.error(f"bad number {raw!r} for {what}: must be finite")
        return value

    def integer(self, what: str) -> int:
        value = self.number(what)
        if value != int(value):
            raise self.error(f"bad number {self.node.value!r} for {what}: must be whole")
        return int(value)

    def numbers(self, what: str, count: int) -> list[float]:
        items = self.sequence(what)
        if len(items) != count:
            raise self.error(f"{what} must have {count} numbers, not {len(items)}")
        return [item.number(f"{what}[{i}]") for i, item in enumerate(items)]


def _colour(node: _Y) -> tuple[float, float, float]:
    """A colour word of :data:`COLOURS` or ``[r, g, b]`` (each 0 to 1)."""
    if isinstance(node.node, yaml.ScalarNode):
        word = node.text("colour").strip().lower()
        if word not in COLOURS:
            close = difflib.get_close_matches(word, COLOURS, n=2, cutoff=0.6)
            hint = f" (did you mean: {', '.join(close)}?)" if close else ""
            raise node.error(f"unknown colour {word!r}{hint}; give one of "
                             f"{', '.join(COLOURS)} or [r, g, b] from 0 to 1")
        return COLOURS[word]
    rgb = node.numbers("colour", 3)
    if not all(0.0 <= v <= 1.0 for v in rgb):
        raise node.error(f"colour {rgb} must have red, green and blue from 0 to 1")
    return (rgb[0], rgb[1], rgb[2])


# --------------------------------------------------------------- compiled model
@dataclass
class _Entity:
    """One room, piece of furniture, part or object of the home file."""

    name: str
    kind: str  # room, furniture, part, object
    y: _Y
    keys: dict[str, _Y]
    iri: URIRef
    parent: _Entity | None = None
    cls: URIRef | None = None
    size: tuple[float, float, float] | None = None
    pose: np.ndarray | None = None
    closed_pose: np.ndarray | None = None
    room: URIRef | None = None
    children: list[_Entity] = field(default_factory=list)
    joint: dict[str, Any] | None = None
    polygon: list[tuple[float, float]] | None = None
    resolving: bool = False

    def root(self) -> _Entity:
        entity = self
        while entity.parent is not None:
            entity = entity.parent
        return entity

    def descendants(self) -> Iterator[_Entity]:
        for child in self.children:
            yield child
            yield from child.descendants()


ROOT_KEYS = ("homekb", "namespace", "map", "label", "time", "prefixes", "rooms", "furniture",
             "objects", "preferences")
ROOM_KEYS = ("name", "class", "label", "floor", "box", "height")
FURNITURE_KEYS = ("name", "class", "label", "colour", "room", "pose", "size", "parts",
                  "opening_trajectory")
PART_KEYS = ("name", "class", "label", "colour", "size", "at", "joint", "parts",
             "opening_trajectory")
OBJECT_KEYS = ("name", "class", "label", "colour", "mass", "room", "pose", "on", "in", "at",
               "size", "parts", "opening_trajectory")
POSE_KEYS = ("x", "y", "z", "yaw", "facing", "matrix")
AT_KEYS = ("x", "y", "z", "yaw", "level")
JOINT_KEYS = ("name", "type", "side", "min", "max", "value", "axis")
TRAJECTORY_KEYS = ("name", "frame", "points", "count", "front")


# ------------------------------------------------------------------ public API
def load_home(kb: KnowledgeBase, path: str | Path) -> LoadReport:
    """Compile a home file and add its triples to ``kb``'s map graph, all or nothing."""
    source = str(path)
    text = read_text(path, source)
    triples, report = compile_home(kb, text, source)
    with kb.transaction():
        report.added = kb.add_triples(triples, MAP_GRAPH)
    if report.preferences is not None:
        kb.preferences = report.preferences
    kb.sources.append(source)
    kb.warnings.extend(report.warnings)
    return report


def compile_home(kb: KnowledgeBase, text: str, source: str = "<home>"
                 ) -> tuple[list[Triple], LoadReport]:
    """Compile home-file text into map triples (in order) without changing ``kb``.

    ``kb`` is read for its ontology (classes, typical sizes) and for individuals
    that ``on:`` / ``in:`` may refer to.
    """
    try:
        document = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        problem = exc.problem or exc.context or "invalid YAML"
        raise InputError(f"YAML syntax error: {problem}", source=source,
                         line=None if mark is None else mark.line + 1,
                         column=None if mark is None else mark.column + 1) from exc
    except yaml.YAMLError as exc:
        raise InputError(f"YAML error: {exc}", source=source) from exc
    if document is None:
        raise InputError("empty home file", source=source)
    compiler = _Compiler(kb, _Y(document, source), source)
    return compiler.run(), compiler.report


# -------------------------------------------------------------------- compiler
class _Compiler:
    def __init__(self, kb: KnowledgeBase, root: _Y, source: str) -> None:
        self.kb = kb
        self.root = root
        self.source = source
        self.report = LoadReport(source=source, kind="home")
        self.entities: dict[str, _Entity] = {}
        self.order: list[_Entity] = []
        self.triples: list[Triple] = []
        self.prefixes: dict[str, str] = {k: str(v) for k, v in PREFIXES.items()}
        self.classes = {s for s in kb.ontology.subjects() if isinstance(s, URIRef)}
        self.reserved: set[URIRef] = set()

    # -- driver
    def run(self) -> list[Triple]:
        top = self.root.mapping("the home file", ROOT_KEYS)
        if "homekb" in top and top["homekb"].integer("homekb (format version)") != 1:
            raise top["homekb"].error("unsupported homekb format version (this is 1)")
        namespace = top["namespace"].text("namespace") if "namespace" in top else str(KNOWROB)
        if not re.match(r"^[a-z][a-z0-9+.-]*:", namespace) or namespace[-1] not in "#/":
            raise top["namespace"].error(f"namespace {namespace!r} must be an IRI ending "
                                         f"in # or /")
        self.ns = Namespace(namespace)
        if "prefixes" in top:
            for prefix, value in top["prefixes"].mapping("prefixes", _Anything()).items():
                self.prefixes[prefix] = value.text(f"prefix {prefix}")
        self.time = top["time"].integer("time") if "time" in top else DEFAULT_TIME
        if "preferences" in top:
            self.report.preferences = self.preferences(top["preferences"])
        map_name = top["map"].text("map") if "map" in top else DEFAULT_MAP
        self.map_iri = self.map_individual(map_name, top.get("map", self.root))
        self.timepoint = self.ns[f"timepoint_{self.time}"]

        rooms = [self.declare(item, "room", ROOM_KEYS, None)
                 for item in top["rooms"].sequence("rooms")] if "rooms" in top else []
        furniture = [self.declare(item, "furniture", FURNITURE_KEYS, None)
                     for item in top["furniture"].sequence("furniture")
                     ] if "furniture" in top else []
        objects = [self.declare(item, "object", OBJECT_KEYS, None)
                   for item in top["objects"].sequence("objects")] if "objects" in top else []
        for entity in self.order:
            entity.cls = self.resolve_class(entity)
        for room in rooms:
            self.place_room(room)
        for entity in self.order:
            if entity.kind != "room":
                self.resolve_size(entity)
        for entity in self.order:
            if entity.kind != "room":
                self.resolve_pose(entity)
        for entity in furniture + objects:
            entity.room = self.find_room(entity, rooms)

        self.emit_map(top)
        for entity in self.order:
            self.emit(entity)
        self.check_overlaps()
        self.report.maps = [self.map_iri]
        return self.triples

    # -- names
    def individual(self, name: str, where: _Y) -> URIRef:
        if not _NAME.match(name):
            raise where.error(f"name {name!r} must start with a letter or _ and hold only "
                              f"letters, digits, _ . -")
        iri = self.ns[name]
        if iri in self.reserved:
            raise where.error(f"name {name!r} is used twice in this home file")
        if (iri, None, None) in self.kb.map:
            raise where.error(f"{name} is already in the KB (from another map); "
                              f"names must be unique")
        self.reserved.add(iri)
        return iri

    def map_individual(self, name: str, where: _Y) -> URIRef:
        """The map individual; an existing map of the KB is extended, not redefined."""
        iri = URIRef(name) if name.startswith(("http://", "https://", "urn:")) else None
        if iri is None:
            if not _NAME.match(name):
                raise where.error(f"map name {name!r} must be a plain name or a full IRI")
            iri = self.ns[name]
        if (iri, RDF.type, KNOWROB.SemanticEnvironmentMap) in self.kb.dataset:
            return iri
        if iri.startswith(str(self.ns)):
            return self.individual(iri[len(str(self.ns)):], where)
        self.reserved.add(iri)
        return iri

    def declare(self, item: _Y, kind: str, allowed: tuple[str, ...],
                parent: _Entity | None) -> _Entity:
        what = {"room": "a room", "furniture": "a piece of furniture", "part": "a part",
                "object": "an object"}[kind]
        keys = item.mapping(what, allowed)
        if "name" not in keys:
            raise item.error(f"{what} needs a name")
        name = keys["name"].text("name")
        entity = _Entity(name, kind, item, keys, self.individual(name, keys["name"]),
                         parent=parent)
        self.entities[name] = entity
        self.order.append(entity)
        if kind == "object":
            given = [k for k in ("pose", "on", "in") if k in keys]
            if len(given) > 1:
                raise item.error(f"{name}: give one of pose, on, in (not {', '.join(given)})")
            if "at" in keys and not ({"on", "in"} & set(keys)):
                raise keys["at"].error(f"{name}: 'at' needs 'on' or 'in'")
        if "joint" in keys:
            entity.joint = self.read_joint(entity, keys["joint"])
        for child in keys["parts"].sequence(f"parts of {name}") if "parts" in keys else []:
            entity.children.append(self.declare(child, "part", PART_KEYS, entity))
        return entity

    def reference(self, value: _Y, what: str) -> _Entity | URIRef:
        name = value.text(what)
        if name in self.entities:
            return self.entities[name]
        iri = self.ns[name] if _NAME.match(name) else URIRef(name)
        if (iri, None, None) in self.kb.dataset:
            return iri
        known = list(self.entities) + [
            str(s)[len(str(self.ns)):] for s in set(self.kb.map.subjects(KNOWROB.depthOfObject))
            if str(s).startswith(str(self.ns))]
        close = difflib.get_close_matches(name, known, n=3, cutoff=0.6)
        hint = f" (did you mean: {', '.join(close)}?)" if close else ""
        raise value.error(f"{what}: no room, furniture, part or object named {name!r}{hint}")

    # -- classes and sizes
    def resolve_class(self, entity: _Entity) -> URIRef:
        keys = entity.keys
        if "class" not in keys:
            if entity.joint is not None:
                return self.checked_class(KNOWROB.Door, entity.y, entity.name)
            raise entity.y.error(f"{entity.name} needs a class")
        text = keys["class"].text(f"class of {entity.name}")
        if text.startswith(("http://", "https://", "urn:")):
            iri = URIRef(text)
        elif ":" in text:
            prefix, local = text.split(":", 1)
            if prefix not in self.prefixes:
                raise keys["class"].error(f"unknown prefix {prefix!r} in class {text!r} of "
                                          f"{entity.name}; known: {', '.join(self.prefixes)}")
            iri = URIRef(self.prefixes[prefix] + local)
        else:
            iri = KNOWROB[text]
        return self.checked_class(iri, keys["class"], entity.name)

    def checked_class(self, iri: URIRef, where: _Y, name: str) -> URIRef:
        if not self.classes or iri in self.classes:
            return iri
        candidates = {short(str(c)): c for c in self.classes
                      if (c, RDF.type, OWL.Class) in self.kb.ontology
                      or (c, RDFS.subClassOf, None) in self.kb.ontology}
        wanted = short(str(iri))
        close = difflib.get_close_matches(wanted, list(candidates), n=3, cutoff=0.6)
        if not close:
            by_local = {local_name(k): k for k in candidates}
            close = [by_local[m] for m in difflib.get_close_matches(
                local_name(str(iri)), list(by_local), n=3, cutoff=0.6)]
        hint = f" (did you mean: {', '.join(close)}?)" if close else ""
        raise where.error(f"unknown class {wanted!r} for {name}{hint}")

    def is_a(self, cls: URIRef | None, target: URIRef) -> bool:
        seen: set[Node] = set()
        stack: list[Node] = [cls] if cls is not None else []
        while stack:
            current = stack.pop()
            if current == target:
                return True
            if current in seen:
                continue
            seen.add(current)
            stack.extend(self.kb.ontology.objects(current, RDFS.subClassOf))
        return False

    def typical_size(self, cls: URIRef) -> tuple[float, float, float] | None:
        seen: set[Node] = set()
        queue: list[Node] = [cls]
        props = (HOMEKB.typicalDepth, HOMEKB.typicalWidth, HOMEKB.typicalHeight)
        while queue:
            current = queue.pop(0)
            if current in seen:
                continue
            seen.add(current)
            values = [self.kb.ontology.value(current, p) for p in props]
            if all(v is not None for v in values):
                try:
                    size = tuple(float(v) for v in values)  # type: ignore[arg-type]
                except (TypeError, ValueError):
                    size = ()
                if len(size) == 3 and all(s > 0 for s in size):
                    return size  # type: ignore[return-value]
            queue.extend(self.kb.ontology.objects(current, RDFS.subClassOf))
        return None

    def resolve_size(self, entity: _Entity) -> None:
        keys = entity.keys
        if "size" in keys:
            entity.size = self.read_size(keys["size"], entity.name)
            return
        if entity.joint is not None and entity.parent is not None:
            parent_size = entity.parent.size
            assert parent_size is not None
            entity.size = (FRONT_THICKNESS, max(parent_size[1] - FRONT_GAP, 0.01),
                           max(parent_size[2] - FRONT_GAP, 0.01))
            return
        assert entity.cls is not None
        typical = self.typical_size(entity.cls)
        if typical is None:
            raise entity.y.error(f"{entity.name} has no size, and its class "
                                 f"{short(str(entity.cls))} gives no typical size; add "
                                 f"size: {{depth: .., width: .., height: ..}}")
        entity.size = typical

    def read_size(self, value: _Y, name: str) -> tuple[float, float, float]:
        if isinstance(value.node, yaml.SequenceNode):
            numbers = value.numbers(f"size of {name}", 3)
        else:
            keys = value.mapping(f"size of {name}", ("depth", "width", "height"))
            missing = [k for k in ("depth", "width", "height") if k not in keys]
            if missing:
                raise value.error(f"size of {name} lacks {', '.join(missing)}")
            numbers = [keys[k].number(f"{k} of {name}") for k in ("depth", "width", "height")]
        for label, number in zip(("depth", "width", "height"), numbers, strict=True):
            if number <= 0:
                raise value.error(f"{label} of {name} must be positive, not {number:g}")
        return numbers[0], numbers[1], numbers[2]

    # -- rooms
    def place_room(self, room: _Entity) -> None:
        keys = room.keys
        if "floor" in keys and "box" in keys:
            raise keys["box"].error(f"room {room.name}: give floor or box, not both")
        if "floor" not in keys and "box" not in keys:
            if "height" in keys:
                raise keys["height"].error(f"room {room.name}: a height needs a floor or box")
            return  # a room without an outline: no pose, no size, no inference of inRoom
        if "floor" in keys:
            points = [tuple(p.numbers(f"floor point of {room.name}", 2))
                      for p in keys["floor"].sequence(f"floor of {room.name}")]
            if len(points) < 3:
                raise keys["floor"].error(f"floor of {room.name} needs at least 3 points")
        else:
            box = keys["box"].mapping(f"box of {room.name}", ("x", "y"))
            if set(box) != {"x", "y"}:
                raise keys["box"].error(f"box of {room.name} needs x: [min, max], y: [min, max]")
            (x0, x1), (y0, y1) = (box[k].numbers(f"box {k} of {room.name}", 2)
                                  for k in ("x", "y"))
            if x1 <= x0 or y1 <= y0:
                raise keys["box"].error(f"box of {room.name}: each max must exceed its min")
            points = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
        from shapely.geometry import Polygon

        polygon = Polygon(points)
        if not polygon.is_valid or polygon.area <= 0:
            raise keys.get("floor", room.y).error(
                f"floor of {room.name} is not a simple polygon (edges cross or no area)")
        room.polygon = [(float(x), float(y)) for x, y in points]
        height = keys["height"].number(f"height of {room.name}") if "height" in keys else (
            ROOM_HEIGHT)
        if height <= 0:
            raise keys["height"].error(f"height of {room.name} must be positive")
        x0, y0, x1, y1 = polygon.bounds
        room.size = (x1 - x0, y1 - y0, height)
        room.pose = geometry.pose_from_xyz_yaw((x0 + x1) / 2, (y0 + y1) / 2, height / 2)

    def find_room(self, entity: _Entity, rooms: list[_Entity]) -> URIRef | None:
        if "room" in entity.keys:
            target = self.reference(entity.keys["room"], f"room of {entity.name}")
            if isinstance(target, _Entity):
                if target.kind != "room":
                    raise entity.keys["room"].error(f"room of {entity.name}: {target.name} "
                                                    f"is not a room")
                return target.iri
            return target
        support = entity.keys.get("on") or entity.keys.get("in")
        if support is not None:
            target = self.reference(support, f"support of {entity.name}")
            if isinstance(target, _Entity):
                root = target.root()
                if root.kind != "room" and root is not entity:
                    return root.room if root.room is not None else self.find_room(root, rooms)
            else:
                found = self.kb.value(target, HOMEKB.inRoom)
                if isinstance(found, URIRef):
                    return found
        from shapely.geometry import Point, Polygon

        assert entity.pose is not None
        spot = Point(float(entity.pose[0, 3]), float(entity.pose[1, 3]))
        for room in rooms:
            if room.polygon and Polygon(room.polygon).covers(spot):
                return room.iri
        return None

    # -- joints
    def read_joint(self, entity: _Entity, value: _Y) -> dict[str, Any]:
        keys = value.mapping(f"joint of {entity.name}", JOINT_KEYS)
        if entity.parent is None:
            raise value.error(f"{entity.name}: only a part (a front) can have a joint")
        if "type" not in keys:
            raise value.error(f"joint of {entity.name} needs type: prismatic or hinged")
        kind = keys["type"].text("joint type")
        if kind not in ("prismatic", "hinged"):
            raise keys["type"].error(f"joint type {kind!r} of {entity.name} must be "
                                     f"prismatic or hinged")
        name = keys["name"].text("joint name") if "name" in keys else f"{entity.name}_Joint"
        joint: dict[str, Any] = {"name": name, "type": kind, "y": value,
                                 "iri": self.individual(name, keys.get("name", value))}
        if kind == "hinged":
            if "side" not in keys and "axis" not in keys:
                raise value.error(f"hinged joint of {entity.name} needs side: "
                                  f"{', '.join(_HINGE_SIDES)}")
            side = keys["side"].text("hinge side") if "side" in keys else None
            if side is not None and side not in _HINGE_SIDES:
                raise keys["side"].error(f"hinge side {side!r} of {entity.name} must be one of "
                                         f"{', '.join(_HINGE_SIDES)}")
            joint["side"] = side
        elif "side" in keys:
            raise keys["side"].error(f"a prismatic joint has no side ({entity.name})")
        if "max" not in keys:
            raise value.error(f"joint of {entity.name} needs max (its upper limit)")
        low = keys["min"].number(f"min of joint {name}") if "min" in keys else 0.0
        high = keys["max"].number(f"max of joint {name}")
        if high < low:
            raise keys["max"].error(f"joint {name}: max {high:g} is below min {low:g}")
        current = keys["value"].number(f"value of joint {name}") if "value" in keys else low
        if not low - 1e-9 <= current <= high + 1e-9:
            raise keys["value"].error(f"joint {name}: value {current:g} is outside "
                                      f"[{low:g}, {high:g}]")
        joint.update(min=low, max=high, value=current)
        if "axis" in keys:
            axis = np.array(keys["axis"].numbers(f"axis of joint {name}", 3))
            if np.linalg.norm(axis) < 1e-9:
                raise keys["axis"].error(f"axis of joint {name} must not be zero")
            joint["axis"] = axis / np.linalg.norm(axis)
        return joint

    def joint_axis_local(self, front: _Entity) -> np.ndarray:
        joint = front.joint
        assert joint is not None
        if "axis" in joint:
            return joint["axis"]
        if joint["type"] == "prismatic":
            return geometry.FRONT_NORMAL_LOCAL.copy()
        free_edge = {"left": (0, -1, 0), "right": (0, 1, 0), "bottom": (0, 0, 1),
                     "top": (0, 0, -1)}[joint["side"]]
        return geometry.hinge_axis(free_edge)

    def hinge_point_local(self, front: _Entity) -> np.ndarray:
        """The hinge line's point in the front's own frame (its back edge on the hinge side)."""
        assert front.joint is not None and front.size is not None
        depth, width, height = front.size
        side = front.joint.get("side")
        offset = {"left": (0, width / 2, 0), "right": (0, -width / 2, 0),
                  "bottom": (0, 0, -height / 2), "top": (0, 0, height / 2),
                  None: (0, 0, 0)}[side]
        return np.array([depth / 2, offset[1], offset[2]])

    # -- poses
    def resolve_pose(self, entity: _Entity) -> np.ndarray:
        if entity.pose is not None:
            return entity.pose
        if entity.resolving:
            raise entity.y.error(f"{entity.name} is placed on or in itself (a cycle)")
        entity.resolving = True
        keys = entity.keys
        assert entity.size is not None
        if entity.parent is not None:
            # a part follows its parent's current pose; a front is moved by its own joint
            entity.closed_pose = self.resolve_pose(entity.parent) @ self.part_offset(entity)
            entity.pose = entity.closed_pose
            if entity.joint is not None and entity.joint["value"] != 0.0:
                entity.pose = self.motion(entity) @ entity.closed_pose
        elif "pose" in keys:
            entity.pose = self.read_pose(keys["pose"], entity)
        elif "on" in keys or "in" in keys:
            entity.pose = self.supported_pose(entity)
        else:
            raise entity.y.error(f"{entity.name} needs a pose (or on: / in: for an object)")
        entity.resolving = False
        return entity.pose

    def motion(self, front: _Entity) -> np.ndarray:
        """The map-frame transform that takes a front from closed (0) to its joint value."""
        joint = front.joint
        assert joint is not None and front.parent is not None
        parent_pose = self.resolve_pose(front.parent)
        axis = parent_pose[:3, :3] @ self.joint_axis_local(front)
        if joint["type"] == "prismatic":
            return geometry.translation(axis * joint["value"])
        closed = self.closed_front_pose(front)
        point = closed[:3, :3] @ self.hinge_point_local(front) + closed[:3, 3]
        rotation = np.eye(4)
        rotation[:3, :3] = geometry.rotation_about(axis, joint["value"])
        return geometry.translation(point) @ rotation @ geometry.translation(-point)

    def closed_front_pose(self, front: _Entity) -> np.ndarray:
        assert front.parent is not None
        return self.resolve_pose(front.parent) @ self.part_offset(front)

    def part_offset(self, entity: _Entity) -> np.ndarray:
        parent = entity.parent
        assert parent is not None and parent.size is not None and entity.size is not None
        keys = entity.keys
        pd, pw, ph = parent.size
        d, w, h = entity.size
        if "at" in keys:
            at = keys["at"].mapping(f"at of {entity.name}", ("x", "y", "z", "yaw"))
            values = {k: at[k].number(f"{k} of {entity.name}") for k in at}
            if entity.joint is not None or self.is_a(entity.cls, KNOWROB.Handle):
                default_x = -(pd / 2 + d / 2)
            else:
                default_x = 0.0
            return geometry.pose_from_xyz_yaw(values.get("x", default_x), values.get("y", 0.0),
                                              values.get("z", 0.0), values.get("yaw", 0.0))
        if entity.joint is not None:
            return geometry.translation((-(pd / 2 + d / 2), 0.0, 0.0))
        if self.is_a(entity.cls, KNOWROB.Handle):
            y = z = 0.0
            side = parent.joint.get("side") if parent.joint else None
            if side in ("left", "right"):
                margin = w / 2 + 0.04
                y = -(pw / 2 - margin) if side == "left" else pw / 2 - margin
            elif side in ("bottom", "top"):
                margin = h / 2 + 0.04
                z = ph / 2 - margin if side == "bottom" else -(ph / 2 - margin)
            return geometry.translation((-(pd / 2 + d / 2), y, z))
        raise entity.y.error(f"part {entity.name} needs at: {{x, y, z}} (its centre in the "
                             f"frame of {parent.name})")

    def read_pose(self, value: _Y, entity: _Entity) -> np.ndarray:
        keys = value.mapping(f"pose of {entity.name}", POSE_KEYS)
        assert entity.size is not None
        if "matrix" in keys:
            if len(keys) > 1:
                raise value.error(f"pose of {entity.name}: give matrix alone")
            rows = keys["matrix"].sequence(f"matrix of {entity.name}")
            if len(rows) != 4:
                raise keys["matrix"].error(f"matrix of {entity.name} needs 4 rows")
            matrix = np.array([row.numbers(f"matrix row of {entity.name}", 4) for row in rows])
            if not geometry.is_rigid(matrix):
                raise keys["matrix"].error(f"matrix of {entity.name} is not a rigid transform "
                                           f"(rotation must be orthonormal, last row 0 0 0 1)")
            return matrix
        missing = [k for k in ("x", "y") if k not in keys]
        if missing:
            raise value.error(f"pose of {entity.name} lacks {', '.join(missing)}")
        if "yaw" in keys and "facing" in keys:
            raise value.error(f"pose of {entity.name}: give yaw or facing, not both")
        x = keys["x"].number(f"x of {entity.name}")
        y = keys["y"].number(f"y of {entity.name}")
        z = keys["z"].number(f"z of {entity.name}") if "z" in keys else entity.size[2] / 2
        if "facing" in keys:
            yaw = keys["facing"].number(f"facing of {entity.name}") + 180.0
        else:
            yaw = keys["yaw"].number(f"yaw of {entity.name}") if "yaw" in keys else 0.0
        return geometry.pose_from_xyz_yaw(x, y, z, _wrap(yaw))

    def supported_pose(self, entity: _Entity) -> np.ndarray:
        keys = entity.keys
        inside = "in" in keys
        where = keys["in"] if inside else keys["on"]
        relation = "in" if inside else "on"
        target = self.reference(where, f"{relation} of {entity.name}")
        if isinstance(target, _Entity):
            if target.kind == "room":
                raise where.error(f"{entity.name} cannot be {relation} a room; give a pose")
            support_pose = self.resolve_pose(target)
            support_size = target.size
            support_name = target.name
        else:
            support_pose = self.kb.pose(target)
            support_size = _kb_size(self.kb, target)
            support_name = local_name(str(target))
            if support_pose is None or support_size is None:
                raise where.error(f"{entity.name}: {support_name} has no pose and size in "
                                  f"the KB to put things {relation}")
        assert support_size is not None and entity.size is not None
        allowed = ("x", "y", "yaw", "level") if inside else ("x", "y", "yaw")
        at = keys["at"].mapping(f"at of {entity.name}", allowed) if "at" in keys else {}
        x = at["x"].number(f"x of {entity.name}") if "x" in at else 0.0
        y = at["y"].number(f"y of {entity.name}") if "y" in at else 0.0
        yaw = at["yaw"].number(f"yaw of {entity.name}") if "yaw" in at else 0.0
        height = entity.size[2]
        if inside:
            level = at["level"].number(f"level of {entity.name}") if "level" in at else (
                FLOOR_PANEL)
            z = -support_size[2] / 2 + level + height / 2
        else:
            z = support_size[2] / 2 + height / 2
        pose = support_pose @ geometry.pose_from_xyz_yaw(x, y, z, yaw)
        if inside and not geometry.box_inside(pose, entity.size, support_pose, support_size):
            raise where.error(f"{entity.name} does not fit in {support_name} there (its box "
                              f"must lie inside {support_name}'s box)")
        if not inside and (abs(x) > support_size[0] / 2 or abs(y) > support_size[1] / 2):
            raise where.error(f"{entity.name} would stand beside {support_name}, not on it "
                              f"(x, y must lie within its top)")
        return pose

    def preferences(self, node: _Y) -> Any:
        """The ``preferences`` section, learned against the ontology (it changes nothing
        of the KB; :func:`load_home` attaches it once the map is in)."""
        from homekb.kb.preferences import Preferences, ground_example, ground_receptacle

        keys = node.mapping("preferences", ("receptacles", "examples"))
        for key in ("receptacles", "examples"):
            if key not in keys:
                raise node.error(f"preferences need '{key}'")
        items = keys["receptacles"].sequence("preferences: receptacles")
        prefs = Preferences([item.text("a receptacle") for item in items], [])
        for item, receptacle in zip(items, prefs.receptacles, strict=True):
            try:
                prefs.receptacle_classes[receptacle] = ground_receptacle(self.kb, receptacle)
            except InputError as exc:
                raise item.error(f"preferences: {exc}") from None
        for number, item in enumerate(keys["examples"].sequence("preferences: examples"), 1):
            pair = item.sequence("an example")
            example = [p.text("an example's object or receptacle") for p in pair]
            try:
                prefs.examples.append(ground_example(self.kb, number, example,
                                                     prefs.receptacles))
            except InputError as exc:
                raise item.error(f"preferences: {exc}") from None
        if not prefs.receptacles or not prefs.examples:
            raise node.error("preferences need receptacles and [object, receptacle] examples")
        return prefs

    # -- emitting triples
    def add(self, s: Node, p: Node, o: Node) -> None:
        self.triples.append((s, p, o))

    def emit_map(self, top: dict[str, _Y]) -> None:
        self.add(self.map_iri, RDF.type, KNOWROB.SemanticEnvironmentMap)
        self.add(self.map_iri, RDF.type, OWL.NamedIndividual)
        if "label" in top:
            self.add(self.map_iri, RDFS.label, Literal(top["label"].text("label")))
        self.add(self.timepoint, RDF.type, KNOWROB.TimePoint)

    def emit_individual(self, entity: _Entity) -> None:
        assert entity.cls is not None
        self.add(entity.iri, RDF.type, entity.cls)
        self.add(entity.iri, RDF.type, OWL.NamedIndividual)
        if "label" in entity.keys:
            self.add(entity.iri, RDFS.label, Literal(entity.keys["label"].text("label")))
        if "colour" in entity.keys:
            self.add(entity.iri, KNOWROB.mainColorOfObject,
                     Literal(colour_literal(_colour(entity.keys["colour"]))))
        if "mass" in entity.keys:
            mass = entity.keys["mass"].number(f"mass of {entity.name}")
            if mass <= 0:
                raise entity.keys["mass"].error(f"mass of {entity.name} must be above 0 kg, "
                                                f"not {mass:g}")
            self.add(entity.iri, KNOWROB.massOfObject, _double(mass))
        if entity.size is not None:
            for prop, value in zip((KNOWROB.depthOfObject, KNOWROB.widthOfObject,
                                    KNOWROB.heightOfObject), entity.size, strict=True):
                self.add(entity.iri, prop, _double(value))

    def emit_pose(self, subject: URIRef, pose: np.ndarray, when: URIRef,
                  event_type: URIRef = KNOWROB.SemanticMapPerception) -> None:
        event = URIRef(f"{subject}_HomekbPerception")
        node = URIRef(f"{subject}_HomekbPose")
        self.add(event, RDF.type, event_type)
        self.add(event, KNOWROB.objectActedOn, subject)
        self.add(event, KNOWROB.startTime, when)
        self.add(event, KNOWROB.eventOccursAt, node)
        self.add(node, RDF.type, KNOWROB.RotationMatrix3D)
        for prop, value in zip(MATRIX_PROPERTIES, pose.ravel(), strict=True):
            self.add(node, prop, _double(_clean(value)))

    def emit(self, entity: _Entity) -> None:
        self.emit_individual(entity)
        if entity.parent is None:
            self.add(entity.iri, KNOWROB.describedInMap, self.map_iri)
        if entity.kind == "room":
            if entity.polygon is not None:
                ring = ", ".join(f"{x:g} {y:g}" for x, y in entity.polygon + entity.polygon[:1])
                self.add(entity.iri, HOMEKB.floorPolygon, Literal(f"POLYGON (({ring}))"))
        elif entity.room is not None:
            self.add(entity.iri, HOMEKB.inRoom, entity.room)
        if entity.pose is not None:
            self.emit_pose(entity.iri, entity.pose, self.timepoint)
        for child in entity.children:
            self.add(entity.iri, KNOWROB.properPhysicalParts, child.iri)
            if child.joint is not None:
                self.emit_joint(entity, child)
        if "opening_trajectory" in entity.keys:
            self.emit_trajectory(entity, entity.keys["opening_trajectory"])

    def emit_joint(self, parent: _Entity, front: _Entity) -> None:
        joint = front.joint
        assert joint is not None and parent.pose is not None
        iri: URIRef = joint["iri"]
        hinged = joint["type"] == "hinged"
        self.add(parent.iri, KNOWROB.properPhysicalParts, iri)
        self.add(parent.iri, KNOWROB.hingedTo if hinged else KNOWROB.prismaticallyConnectedTo,
                 front.iri)
        self.add(iri, RDF.type, KNOWROB.HingedJoint if hinged else KNOWROB.PrismaticJoint)
        self.add(iri, RDF.type, OWL.NamedIndividual)
        self.add(iri, KNOWROB["connectedTo-Rigidly"], parent.iri)
        self.add(iri, KNOWROB["connectedTo-Rigidly"], front.iri)
        self.add(iri, KNOWROB.minJointValue, _double(joint["min"]))
        self.add(iri, KNOWROB.maxJointValue, _double(joint["max"]))
        self.add(iri, HOMEKB.jointValue, _double(joint["value"]))
        axis = parent.pose[:3, :3] @ self.joint_axis_local(front)
        vector = URIRef(f"{iri}_Direction")
        self.add(iri, KNOWROB.direction, vector)
        self.add(vector, RDF.type, KNOWROB.Vector)
        for prop, value in zip((KNOWROB.vectorX, KNOWROB.vectorY, KNOWROB.vectorZ), axis,
                               strict=True):
            self.add(vector, prop, _double(_clean(value)))
        closed = self.closed_front_pose(front)
        if hinged:
            closed = closed @ geometry.translation(self.hinge_point_local(front))
        self.emit_pose(iri, closed, self.timepoint)

    def emit_trajectory(self, owner: _Entity, value: _Y) -> None:
        keys = value.mapping(f"opening_trajectory of {owner.name}", TRAJECTORY_KEYS)
        if "name" not in keys:
            raise value.error(f"opening_trajectory of {owner.name} needs a name")
        name = keys["name"].text("trajectory name")
        trajectory = self.individual(name, keys["name"])
        assert owner.pose is not None
        frame = keys["frame"].text("frame") if "frame" in keys else "local"
        if frame not in ("local", "map"):
            raise keys["frame"].error(f"frame of {name} must be local or map")
        if "points" in keys:
            if "count" in keys:
                raise keys["count"].error(f"{name}: give points or count, not both")
            rows = keys["points"].sequence(f"points of {name}")
            if len(rows) < 2:
                raise keys["points"].error(f"{name} needs at least 2 points")
            points = [np.array(row.numbers(f"point of {name}", 3)) for row in rows]
            if frame == "local":
                points = [owner.pose[:3, :3] @ p + owner.pose[:3, 3] for p in points]
        else:
            count = keys["count"].integer(f"count of {name}") if "count" in keys else 8
            if count < 2:
                raise keys.get("count", value).error(f"{name} needs a count of at least 2")
            points = self.generated_points(owner, keys, value, name, count)
        self.add(owner.iri, KNOWROB.openingTrajectory, trajectory)
        self.add(trajectory, RDF.type, KNOWROB.ArmTrajectory)
        self.add(trajectory, RDF.type, OWL.NamedIndividual)
        point_iris = []
        width = len(str(len(points)))  # Point01 .. Point12: name order is point order
        for index in range(len(points)):
            point = self.individual(f"{name}_Point{index + 1:0{width}d}", keys["name"])
            point_iris.append(point)
            self.add(trajectory, KNOWROB.pointOnTrajectory, point)
        for index, (point, position) in enumerate(zip(point_iris, points, strict=True)):
            self.add(point, RDF.type, KNOWROB.Point3D)
            self.add(point, RDF.type, OWL.NamedIndividual)
            self.add(point, HOMEKB.pointIndex, Literal(index, datatype=XSD.integer))
            when = self.ns[f"timepoint_{self.time + index + 1}"]
            self.add(when, RDF.type, KNOWROB.TimePoint)
            pose = owner.pose.copy()
            pose[:3, 3] = position
            self.emit_pose(point, pose, when, KNOWROB.TouchPerception)

    def generated_points(self, owner: _Entity, keys: dict[str, _Y], value: _Y, name: str,
                         count: int) -> list[np.ndarray]:
        fronts = [c for c in owner.children if c.joint is not None]
        if "front" in keys:
            chosen = self.reference(keys["front"], f"front of {name}")
            if not isinstance(chosen, _Entity) or chosen not in fronts:
                raise keys["front"].error(f"front of {name} must be a part of {owner.name} "
                                          f"with a joint")
            front = chosen
        elif len(fronts) == 1:
            front = fronts[0]
        else:
            raise value.error(f"{name}: {owner.name} has {len(fronts)} fronts with joints; "
                              f"give points, or front: to follow one")
        assert front.joint is not None and front.size is not None
        handles = [c for c in front.children if self.is_a(c.cls, KNOWROB.Handle)]
        closed = self.closed_front_pose(front)
        if handles:
            handle = handles[0]
            assert handle.size is not None
            start = self.part_offset(handle) @ geometry.translation((-handle.size[0] / 2, 0, 0))
        else:
            start = geometry.translation((-front.size[0] / 2, 0, 0))
        grip = (closed @ start)[:3, 3]
        joint = front.joint
        assert owner.pose is not None
        axis = owner.pose[:3, :3] @ self.joint_axis_local(front)
        values = np.linspace(joint["min"], joint["max"], count)
        if joint["type"] == "prismatic":
            return [grip + axis * v for v in values]
        point = closed[:3, :3] @ self.hinge_point_local(front) + closed[:3, 3]
        return [geometry.rotation_about(axis, v) @ (grip - point) + point for v in values]

    # -- plausibility
    def check_overlaps(self) -> None:
        boxes = [e for e in self.order if e.kind != "room" and e.pose is not None
                 and e.size is not None]
        extents = []
        for entity in boxes:
            corners = geometry.box_corners(entity.pose, entity.size)  # type: ignore[arg-type]
            extents.append((corners.min(axis=0), corners.max(axis=0)))
        for i, a in enumerate(boxes):
            for j in range(i + 1, len(boxes)):
                b = boxes[j]
                (alo, ahi), (blo, bhi) = extents[i], extents[j]
                if np.any(alo >= bhi - 1e-3) or np.any(blo >= ahi - 1e-3):
                    continue
                if a in b.descendants() or b in a.descendants() or a.root() is b.root():
                    continue
                if not geometry.boxes_overlap(a.pose, a.size, b.pose, b.size, 1e-3):
                    continue
                if geometry.box_inside(a.pose, a.size, b.pose, b.size, 1e-3) or \
                        geometry.box_inside(b.pose, b.size, a.pose, a.size, 1e-3):
                    continue
                self.report.warn(f"{a.name} and {b.name} interpenetrate", a.y.line)


class _Anything(tuple):
    """An ``allowed`` set that allows every key (for free-form mappings such as prefixes)."""

    def __contains__(self, item: object) -> bool:
        return True


def _wrap(degrees: float) -> float:
    return (degrees + 180.0) % 360.0 - 180.0


def _clean(value: float) -> float:
    """Round off floating-point dust (6.1e-17 -> 0.0) so matrices read cleanly."""
    rounded = round(float(value), 12)
    return 0.0 if rounded == 0 else rounded


def _double(value: float) -> Literal:
    return Literal(float(value), datatype=XSD.double)


def _kb_size(kb: KnowledgeBase, obj: URIRef) -> tuple[float, float, float] | None:
    values = [kb.value(obj, p) for p in (KNOWROB.depthOfObject, KNOWROB.widthOfObject,
                                         KNOWROB.heightOfObject)]
    try:
        size = tuple(float(v) for v in values)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        return None
    return size if all(s > 0 for s in size) else None  # type: ignore[return-value]


__all__ = ["HOMES_DIR", "FLOOR_PANEL", "FRONT_THICKNESS", "compile_home", "load_home"]
