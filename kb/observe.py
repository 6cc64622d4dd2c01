"""Scene-graph updates from observations: association, Kalman fusion, new and missing objects.

A :class:`Detection` is (class, position, size, time): what a detector reports. A
batch of detections (:func:`apply_detections`) updates the KB as MISSION.md
section 4 describes:

1. **association**: each detection is matched to at most one known everyday object
   of a compatible class (the same class, a subclass or a superclass) by the
   Hungarian algorithm (``scipy.optimize.linear_sum_assignment``) on Euclidean
   distance; a pair farther apart than the gate ``alpha`` (:data:`GATE`) is no
   match;
2. **fusion**: a matched object's position is fused with the detection by a Kalman
   filter with identity models: the state is the position, the motion model and
   the measurement model are the identity, the process noise is ``0.3 I`` per
   update step (:data:`PROCESS_NOISE`) and the measurement noise ``0.5 I``
   (:data:`MEASUREMENT_NOISE`). An object seen for the first time through the map
   starts with covariance ``0.5 I`` (its map position is as good as a measurement);
3. **new instances**: a detection matched to nothing becomes a new individual of its
   class (``<Class><n>`` in the map's namespace) with its size (or the class's
   typical size), ``describedInMap`` the map and ``homekb:inRoom`` its room;
4. **expected but not seen**: a known object whose landmark (or position) lies in a
   region the batch says was looked at (``observed``: landmarks or containers), and
   that no detection matched, is recorded as not seen there: an individual
   ``<obj>_HomekbNotSeen`` of ``homekb:NonDetection`` with ``homekb:notSeenObject``,
   ``homekb:notSeenIn`` (each place) and ``homekb:notSeenTime``. A later match
   forgets the record.

Every change goes through the KB's write API (``kb.tell``, ``kb.forget``,
``kb.set_pose``) inside one transaction, so Prolog, SPARQL, the computed relations
and the scene graph (:mod:`homekb.kb.scene_graph`) all see it, and a failure leaves
the KB unchanged. The filter's covariances live beside the KB (one
:class:`Tracker` per KB), not in the RDF.

Detections files (``homekb observe``) are JSON::

    {"time": 1700000100,
     "observed": ["CounterTop80", "KitchenTable100"],
     "detections": [{"class": "Cup", "position": [2.1, 3.6, 0.95],
                     "size": [0.08, 0.08, 0.1]}]}

``class`` may be a class name, ``prefix:Name`` or a noun phrase ("coffee mug").
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from rdflib import OWL, RDF, XSD, Literal, URIRef
from scipy.optimize import linear_sum_assignment

from homekb.kb.computables import subclasses
from homekb.kb.errors import InputError
from homekb.kb.fit import typical_size
from homekb.kb.inputfiles import read_text
from homekb.kb.namespaces import HOMEKB, KNOWROB, local_name
from homekb.kb.scene_graph import OBJECT, scene_graph, superclasses
from homekb.kb.store import KnowledgeBase

#: The association gate alpha (metres): farther detections match nothing.
GATE = 1.0
#: Process noise per update step (the Q of ``0.3 I``).
PROCESS_NOISE = 0.3
#: Measurement noise (the R of ``0.5 I``).
MEASUREMENT_NOISE = 0.5
#: Covariance of an object known only from the map (as good as one measurement).
INITIAL_COVARIANCE = MEASUREMENT_NOISE
#: Grow an observed landmark's box by this much when deciding what was in view.
VIEW_MARGIN = 0.05

NON_DETECTION = HOMEKB.NonDetection
NOT_SEEN_OBJECT = HOMEKB.notSeenObject
NOT_SEEN_IN = HOMEKB.notSeenIn
NOT_SEEN_TIME = HOMEKB.notSeenTime
_SIZES = (KNOWROB.depthOfObject, KNOWROB.widthOfObject, KNOWROB.heightOfObject)


@dataclass(frozen=True)
class Detection:
    """One detection: the object's class, its box centre (map frame), size and time."""

    cls: URIRef
    position: tuple[float, float, float]
    size: tuple[float, float, float] | None = None
    time: float | None = None

    def to_dict(self) -> dict:
        return {"class": str(self.cls), "position": list(self.position),
                "size": None if self.size is None else list(self.size), "time": self.time}


@dataclass
class ObservationReport:
    """What one batch changed: matched (and fused), created and missing objects."""

    matched: list[dict] = field(default_factory=list)
    created: list[dict] = field(default_factory=list)
    missing: list[dict] = field(default_factory=list)
    step: int = 0

    def to_dict(self) -> dict:
        return {"step": self.step, "matched": self.matched, "created": self.created,
                "missing": self.missing}

    def text(self) -> str:
        """A readable summary, one line per change."""
        lines = []
        for m in self.matched:
            lines.append(f"matched {local_name(m['object'])} (detection {m['detection']}, "
                         f"{m['distance']:.2f} m): moved {m['moved']:.2f} m to "
                         f"({', '.join(f'{v:.2f}' for v in m['position'])}), "
                         f"variance {m['variance']:.3f}")
        for c in self.created:
            lines.append(f"new {local_name(c['object'])} ({local_name(c['class'])}) at "
                         f"({', '.join(f'{v:.2f}' for v in c['position'])})")
        for m in self.missing:
            places = ", ".join(local_name(p) for p in m["not_seen_in"])
            lines.append(f"not seen: {local_name(m['object'])} (expected in {places})")
        return "\n".join(lines) if lines else "no changes"


class Tracker:
    """Per-object position covariances of the Kalman filter, and the update step count."""

    def __init__(self) -> None:
        self.covariance: dict[URIRef, np.ndarray] = {}
        self.last_step: dict[URIRef, int] = {}
        self.step = 0

    def predict(self, obj: URIRef) -> np.ndarray:
        """The object's covariance now: its last one plus Q for every step since then."""
        p = self.covariance.get(obj, np.eye(3) * INITIAL_COVARIANCE)
        steps = max(1, self.step - self.last_step.get(obj, 0))  # the map is step 0
        return p + np.eye(3) * PROCESS_NOISE * steps

    def update(self, obj: URIRef, estimate: np.ndarray, measurement: np.ndarray
               ) -> tuple[np.ndarray, np.ndarray]:
        """Fuse one measurement: the new position and covariance (identity models)."""
        p = self.predict(obj)
        r = np.eye(3) * MEASUREMENT_NOISE
        gain = p @ np.linalg.inv(p + r)
        position = estimate + gain @ (measurement - estimate)
        covariance = (np.eye(3) - gain) @ p
        self.covariance[obj] = covariance
        self.last_step[obj] = self.step
        return position, covariance

    def start(self, obj: URIRef) -> None:
        """A new instance: its covariance is the measurement noise."""
        self.covariance[obj] = np.eye(3) * MEASUREMENT_NOISE
        self.last_step[obj] = self.step


def tracker_of(kb: KnowledgeBase) -> Tracker:
    """The KB's tracker, attached on first use."""
    existing = getattr(kb, "_observation_tracker", None)
    if existing is None:
        existing = Tracker()
        kb._observation_tracker = existing  # type: ignore[attr-defined]
    return existing


def associate(known: np.ndarray, detected: np.ndarray, allowed: np.ndarray | None = None,
              gate: float = GATE) -> list[tuple[int, int, float]]:
    """Hungarian association on Euclidean distance with a gate.

    ``known`` is (n, 3), ``detected`` (m, 3); ``allowed`` (m, n) marks which pairs may
    match (compatible classes). Returns (detection, known, distance) triples, each
    detection and each known position at most once, every distance at most ``gate``.

    >>> associate(np.array([[0, 0, 0], [2, 0, 0.]]), np.array([[2.1, 0, 0], [9, 9, 9.]]))
    [(0, 1, 0.1)]
    """
    known = np.asarray(known, dtype=float).reshape(-1, 3)
    detected = np.asarray(detected, dtype=float).reshape(-1, 3)
    if len(known) == 0 or len(detected) == 0:
        return []
    distance = np.linalg.norm(detected[:, None, :] - known[None, :, :], axis=-1)
    feasible = distance <= gate
    if allowed is not None:
        feasible &= allowed
    big = 1e6 * (1.0 + float(distance.max()))
    cost = np.where(feasible, distance, big)
    rows, cols = linear_sum_assignment(cost)
    return [(int(r), int(c), round(float(distance[r, c]), 12)) for r, c in zip(rows, cols,
                                                                           strict=True)
            if feasible[r, c]]


def compatible(kb: KnowledgeBase, detected: URIRef, classes: Iterable[URIRef]) -> bool:
    """Whether a detection of class ``detected`` may be an object with ``classes``:
    one of them is ``detected``, a subclass or a superclass of it."""
    wanted = subclasses(kb, [detected]) | superclasses(kb, detected)
    return any(c in wanted for c in classes)


def _map_namespace(kb: KnowledgeBase) -> str:
    from homekb.kb.maps import environment_maps

    maps = environment_maps(kb)
    if maps:
        text = str(maps[0])
        for sep in ("#", "/"):
            if sep in text:
                return text.rsplit(sep, 1)[0] + sep
    return str(KNOWROB)


def _new_name(kb: KnowledgeBase, cls: URIRef, namespace: str) -> URIRef:
    stem = local_name(str(cls)).replace("-", "")
    number = 1
    while True:
        iri = URIRef(f"{namespace}{stem}{number}")
        if (iri, None, None) not in kb.dataset and (None, None, iri) not in kb.dataset:
            return iri
        number += 1


def apply_detections(kb: KnowledgeBase, detections: Sequence[Detection],
                     observed: Iterable[URIRef] = (), gate: float = GATE,
                     time: float | None = None) -> ObservationReport:
    """Apply one batch of detections to the KB (see the module docstring)."""
    for d in detections:
        if len(d.position) != 3 or not all(math.isfinite(v) for v in d.position):
            raise InputError(f"a detection of {local_name(str(d.cls))} needs a finite x, y, z")
        if d.size is not None and (len(d.size) != 3 or min(d.size) <= 0):
            raise InputError(f"a detection of {local_name(str(d.cls))} has a bad size {d.size}")
    tracker = tracker_of(kb)
    tracker.step += 1
    report = ObservationReport(step=tracker.step)
    sg = scene_graph(kb)
    g = sg.graph
    known = sg.objects()
    positions = np.array([g.nodes[o]["centroid"] for o in known]).reshape(-1, 3)
    detected = np.array([d.position for d in detections], dtype=float).reshape(-1, 3)
    allowed = np.array([[compatible(kb, d.cls, g.nodes[o]["classes"]) for o in known]
                        for d in detections], dtype=bool).reshape(len(detections), len(known))
    pairs = associate(positions, detected, allowed, gate)
    observed = [URIRef(str(o)) for o in observed]
    matched_objects = {known[j] for _, j, _ in pairs}
    expected: dict[URIRef, list[URIRef]] = {}
    for obj in known:
        if obj in matched_objects:
            continue
        places = _observed_places(sg, obj, observed)
        if places:
            expected[obj] = places
    stamp = float(time if time is not None else max(
        [d.time for d in detections if d.time is not None], default=kb._next_time()))
    namespace = _map_namespace(kb)
    from homekb.kb.maps import environment_maps

    maps = environment_maps(kb)
    rooms = [(room, g.nodes[room]["mins"], g.nodes[room]["maxs"]) for room in sg.rooms()]
    with kb.transaction():
        for i, j, distance in pairs:
            obj = known[j]
            before = positions[j]
            position, covariance = tracker.update(obj, before, detected[i])
            kb.set_pose(obj, position)
            _set_room(kb, obj, position, rooms)
            kb.forget(URIRef(f"{obj}_HomekbNotSeen"), None, None)
            report.matched.append({
                "detection": i, "object": str(obj), "distance": round(distance, 4),
                "moved": round(float(np.linalg.norm(position - before)), 4),
                "position": [round(float(v), 4) for v in position],
                "variance": round(float(covariance[0, 0]), 6)})
        matched_detections = {i for i, _, _ in pairs}
        for i, d in enumerate(detections):
            if i in matched_detections:
                continue
            obj = _new_name(kb, d.cls, namespace)
            size = d.size or typical_size(kb, d.cls)
            if size is None:
                raise InputError(f"the detection of {local_name(str(d.cls))} has no size and "
                                 f"its class no typical size")
            kb.tell(obj, RDF.type, d.cls)
            kb.tell(obj, RDF.type, OWL.NamedIndividual)
            for prop, value in zip(_SIZES, size, strict=True):
                kb.tell(obj, prop, Literal(float(value), datatype=XSD.double))
            if maps:
                kb.tell(obj, KNOWROB.describedInMap, maps[0])
            kb.set_pose(obj, np.asarray(d.position, dtype=float))
            _set_room(kb, obj, np.asarray(d.position), rooms)
            tracker.start(obj)
            report.created.append({"detection": i, "object": str(obj), "class": str(d.cls),
                                   "position": [round(float(v), 4) for v in d.position]})
        for obj, places in sorted(expected.items(), key=lambda kv: str(kv[0])):
            record = URIRef(f"{obj}_HomekbNotSeen")
            kb.forget(record, None, None)
            kb.tell(record, RDF.type, NON_DETECTION)
            kb.tell(record, NOT_SEEN_OBJECT, obj)
            for place in places:
                kb.tell(record, NOT_SEEN_IN, place)
            kb.tell(record, NOT_SEEN_TIME, Literal(stamp, datatype=XSD.double))
            report.missing.append({"object": str(obj), "not_seen_in": [str(p) for p in places],
                                   "time": stamp})
    return report


def _observed_places(sg, obj: URIRef, observed: list[URIRef]) -> list[URIRef]:
    """The observed places where ``obj`` was expected: its landmark or container, or a
    place whose box (grown by VIEW_MARGIN) holds its position."""
    if not observed:
        return []
    g = sg.graph
    found = []
    holders = set()
    current = obj
    for _ in range(8):
        parent = sg.parent(current, ("in", "on", "partOf"))
        if parent is None:
            break
        holders.add(parent)
        current = parent
    point = np.asarray(g.nodes[obj]["centroid"])
    for place in observed:
        if place in holders:
            found.append(place)
        elif place in g and g.nodes[place]["kind"] != OBJECT:
            low = np.asarray(g.nodes[place]["mins"]) - VIEW_MARGIN
            high = np.asarray(g.nodes[place]["maxs"]) + VIEW_MARGIN
            if np.all(point >= low) and np.all(point <= high):
                found.append(place)
    return found


def _set_room(kb: KnowledgeBase, obj: URIRef, position: np.ndarray,
              rooms: list[tuple[URIRef, Sequence[float], Sequence[float]]]) -> None:
    """Point ``homekb:inRoom`` at the smallest room box holding ``position``."""
    holding = [((high[0] - low[0]) * (high[1] - low[1]), str(room), room)
               for room, low, high in rooms
               if low[0] <= position[0] <= high[0] and low[1] <= position[1] <= high[1]]
    if not holding:
        return
    room = min(holding)[2]
    if kb.value(obj, HOMEKB.inRoom) != room:
        kb.forget(obj, HOMEKB.inRoom, None)
        kb.tell(obj, HOMEKB.inRoom, room)


def not_seen(kb: KnowledgeBase, obj: URIRef) -> list[URIRef]:
    """The places where ``obj`` was last expected and not seen (empty when none)."""
    record = URIRef(f"{obj}_HomekbNotSeen")
    return sorted((p for p in kb.dataset.objects(record, NOT_SEEN_IN)
                   if isinstance(p, URIRef)), key=str)


def resolve_class(kb: KnowledgeBase, text: str) -> URIRef:
    """The everyday-object class ``text`` names: a class IRI, ``prefix:Local``, a class's
    local name (``Cup``, ``RemoteControl``) or a noun phrase, grounded by
    :func:`homekb.kb.grounding.ground_or_fail` (an unknown one raises its one-line error)."""
    from homekb.kb.grounding import ground_or_fail
    from homekb.kb.namespaces import PREFIXES

    word = text.strip()
    candidates: list[URIRef] = []
    if word.startswith(("http://", "https://", "urn:")):
        candidates.append(URIRef(word))
    elif ":" in word and word.split(":", 1)[0] in PREFIXES:
        prefix, local = word.split(":", 1)
        candidates.append(PREFIXES[prefix][local])
    elif word and " " not in word:
        candidates += [KNOWROB[word], HOMEKB[word]]
    movable = subclasses(kb, [HOMEKB.EverydayObject])
    for cls in candidates:
        if cls in movable:
            return cls
    return ground_or_fail(kb, word, [HOMEKB.EverydayObject], kind="object class")[0].cls


def read_detections(kb: KnowledgeBase, path: str | Path
                    ) -> tuple[list[Detection], list[URIRef], float | None]:
    """Read a detections file (JSON, see the module docstring): (detections, observed
    places, time). Classes are resolved by name or grounded as noun phrases; places by
    :func:`homekb.kb.names.resolve`."""
    from homekb.kb.names import resolve

    source = str(path)
    try:
        data = json.loads(read_text(path, source))
    except json.JSONDecodeError as exc:
        raise InputError(f"not JSON: {exc.msg}", source=source, line=exc.lineno,
                         column=exc.colno) from exc
    if isinstance(data, list):
        data = {"detections": data}
    if not isinstance(data, dict) or not isinstance(data.get("detections", []), list):
        raise InputError("expected an object with a 'detections' list", source=source)
    unknown = set(data) - {"time", "observed", "detections"}
    if unknown:
        raise InputError(f"unknown keys {sorted(unknown)}; expected time, observed, "
                         f"detections", source=source)
    when = data.get("time")
    if when is not None and not isinstance(when, int | float):
        raise InputError("'time' must be a number of seconds", source=source)
    detections = []
    for number, entry in enumerate(data.get("detections", [])):
        where = f"detection {number}"
        if not isinstance(entry, dict) or "class" not in entry or "position" not in entry:
            raise InputError(f"{where} needs 'class' and 'position'", source=source)
        extra = set(entry) - {"class", "position", "size", "time"}
        if extra:
            raise InputError(f"{where} has unknown keys {sorted(extra)}", source=source)
        cls = resolve_class(kb, str(entry["class"]))
        try:
            position = tuple(float(v) for v in entry["position"])
            size = None if entry.get("size") is None else tuple(float(v) for v in entry["size"])
        except (TypeError, ValueError) as exc:
            raise InputError(f"{where}: position and size must be lists of numbers",
                             source=source) from exc
        if len(position) != 3 or (size is not None and len(size) != 3):
            raise InputError(f"{where}: position and size need three numbers", source=source)
        t = entry.get("time", when)
        detections.append(Detection(cls, position, size, None if t is None else float(t)))
    observed = [resolve(kb, str(name), kind="place") for name in data.get("observed", [])]
    return detections, observed, None if when is None else float(when)


__all__ = ["Detection", "GATE", "MEASUREMENT_NOISE", "ObservationReport", "PROCESS_NOISE",
           "Tracker", "apply_detections", "associate", "compatible", "not_seen",
           "read_detections", "resolve_class", "tracker_of"]
