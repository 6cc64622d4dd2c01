"""The knowledge base: one rdflib dataset with named graphs and one write API.

Everything homekb knows lives in a single :class:`rdflib.Dataset` with three named
graphs: the ontology (TBox), the asserted map, and derived facts (computed
relations). Every write goes through :meth:`KnowledgeBase.tell`,
:meth:`KnowledgeBase.forget` and the helpers built on them, which append to a
change record. Mirrors (the Prolog store) and incremental computations read that
record from their own cursor, so no consumer ever re-reads the whole dataset
unless the record says it was reset.

Example:

>>> from rdflib import Literal
>>> from homekb.kb.namespaces import KNOWROB
>>> kb = KnowledgeBase(ontology=False)
>>> kb.tell(KNOWROB.Cup1, KNOWROB.heightOfObject, Literal(0.1))
True
>>> len(kb.changes)
1
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from rdflib import RDF, XSD, Dataset, Graph, Literal, URIRef
from rdflib.term import Node

from homekb.kb.errors import InputError
from homekb.kb.export import atomic_write, exact_serialize
from homekb.kb.namespaces import (
    DERIVED_GRAPH,
    HOMEKB,
    KNOWROB,
    MAP_GRAPH,
    MATRIX_PROPERTIES,
    ONTOLOGY_GRAPH,
    PREFERENCES_GRAPH,
    PREFIXES,
    local_name,
)

Triple = tuple[Node, Node, Node]


@dataclass(frozen=True, slots=True)
class Change:
    """One triple added (``added=True``) to or removed from a named graph."""

    added: bool
    subject: Node
    predicate: Node
    object: Node
    graph: URIRef


class ChangeLog:
    """An append-only record of changes, read by consumers from their own cursor.

    ``generation`` grows when the dataset is replaced wholesale (a saved KB is
    loaded); a consumer that sees a new generation must resynchronise fully.
    """

    def __init__(self) -> None:
        self._entries: list[Change] = []
        self.generation = 0

    def __len__(self) -> int:
        return len(self._entries)

    def append(self, change: Change) -> None:
        self._entries.append(change)

    def since(self, cursor: int) -> list[Change]:
        """The changes recorded after position ``cursor``."""
        return self._entries[cursor:]

    def reset(self) -> None:
        self._entries.clear()
        self.generation += 1


Listener = Callable[[Change], None]


class KnowledgeBase:
    """The one store of truth: ontology, map and derived facts in named graphs.

    Parameters
    ----------
    ontology:
        Load homekb's ontology into the ontology graph (the default).
    knowrob_owl:
        A KnowRob OWL file to use for KnowRob's own vocabulary instead of
        homekb's definitions of it; homekb's additions are still loaded.
    """

    def __init__(self, ontology: bool = True, knowrob_owl: str | Path | None = None,
                 computables: bool = True) -> None:
        self.dataset = Dataset(default_union=True)
        for prefix, namespace in PREFIXES.items():
            self.dataset.bind(prefix, namespace)
        self.ontology: Graph = self.dataset.graph(ONTOLOGY_GRAPH)
        self.map: Graph = self.dataset.graph(MAP_GRAPH)
        self.derived: Graph = self.dataset.graph(DERIVED_GRAPH)
        self.changes = ChangeLog()
        self._listeners: list[Listener] = []
        self._refreshers: list[Callable[[], None]] = []
        self._clock = 0.0
        self._derived_caches: tuple[tuple[int, int, int], dict[str, dict]] = (
            (-1, -1, -1), {})
        self._latest_time: float | None = None  # the latest startTime, kept as told
        self.sources: list[str] = []
        self.warnings: list[str] = []
        #: A person's placement preferences (:mod:`homekb.kb.preferences`), from a
        #: preferences file or the home file; they override the storage axioms.
        self.preferences: Any = None
        self.computables = computables
        if computables:
            from homekb.kb.computables import relations_of

            relations_of(self)  # computed spatial relations, kept in the derived graph
        if ontology:
            from homekb.ontology import load_ontology

            with self.transaction():
                self.add_triples(load_ontology(knowrob_owl=knowrob_owl), ONTOLOGY_GRAPH)

    # ------------------------------------------------------------------ graphs
    def graph(self, name: URIRef) -> Graph:
        """The named graph ``name`` (one of the ``*_GRAPH`` IRIs)."""
        return {ONTOLOGY_GRAPH: self.ontology, MAP_GRAPH: self.map,
                DERIVED_GRAPH: self.derived}[name]

    def __len__(self) -> int:
        return sum(len(g) for g in (self.ontology, self.map, self.derived))

    def triples(self, pattern: tuple[Node | None, Node | None, Node | None],
                graph: URIRef | None = None) -> Iterator[Triple]:
        """Triples matching ``pattern`` in one named graph, or in all of them."""
        source = self.dataset if graph is None else self.graph(graph)
        yield from source.triples(pattern)

    def value(self, subject: Node, predicate: Node, graph: URIRef | None = None) -> Node | None:
        """One object of ``subject predicate ?`` (any graph by default), or None."""
        for _, _, obj in self.triples((subject, predicate, None), graph):
            return obj
        return None

    def stamp(self) -> tuple[int, int, int]:
        """A value that changes whenever the KB is written through :meth:`tell`,
        :meth:`forget` and what uses them (a transaction undone too), or the map graph
        grows or shrinks: for caches of what is derived from it (the change record's
        generation and length, and the map's size). Other direct writes to the graphs go
        unseen."""
        return (self.changes.generation, len(self.changes), len(self.map))

    def derived_cache(self, name: str) -> dict:
        """A dict named ``name`` for values derived from the KB (poses, openings, ...),
        emptied whenever :meth:`stamp` changes."""
        stamp = self.stamp()
        if self._derived_caches[0] != stamp:
            self._derived_caches = (stamp, {})
        return self._derived_caches[1].setdefault(name, {})

    # --------------------------------------------------------------- write API
    def subscribe(self, listener: Listener) -> None:
        """Call ``listener`` with every change from now on, as it happens."""
        self._listeners.append(listener)

    def add_refresher(self, refresher: Callable[[], None]) -> None:
        """Run ``refresher`` whenever :meth:`refresh` is called (before every query).

        Lazy derived data (the computed spatial relations) registers here, so that
        it is brought up to date once per query rather than once per write.
        """
        self._refreshers.append(refresher)

    def refresh(self) -> None:
        """Bring every lazily derived fact up to date with the asserted ones."""
        for refresher in self._refreshers:
            refresher()

    def _record(self, change: Change) -> None:
        if change.added and change.predicate == KNOWROB.startTime and (
                self._latest_time is not None):
            self._latest_time = max(self._latest_time, time_of(change.object))
        self.changes.append(change)
        for listener in self._listeners:
            listener(change)

    def tell(self, subject: Node, predicate: Node, obj: Node,
             graph: URIRef = MAP_GRAPH) -> bool:
        """Assert one triple; return whether it was new."""
        target = self.graph(graph)
        if (subject, predicate, obj) in target:
            return False
        target.add((subject, predicate, obj))
        self._record(Change(True, subject, predicate, obj, graph))
        return True

    def add_triples(self, triples: Iterable[Triple], graph: URIRef = MAP_GRAPH) -> int:
        """Assert many triples; return how many were new."""
        return sum(self.tell(s, p, o, graph) for s, p, o in triples)

    def forget(self, subject: Node | None, predicate: Node | None = None,
               obj: Node | None = None, graph: URIRef = MAP_GRAPH) -> int:
        """Retract every triple of ``graph`` matching the pattern; return how many."""
        target = self.graph(graph)
        matched = list(target.triples((subject, predicate, obj)))
        for s, p, o in matched:
            target.remove((s, p, o))
            self._record(Change(False, s, p, o, graph))
        return len(matched)

    @contextmanager
    def transaction(self) -> Iterator[KnowledgeBase]:
        """All-or-nothing writes: if the block raises, every change in it is undone.

        Undoing appends the inverse changes to the record, so consumers that
        already read part of the block end up consistent too.
        """
        start = len(self.changes)
        generation = self.changes.generation
        try:
            yield self
        except BaseException:
            if self.changes.generation == generation:
                for change in reversed(self.changes.since(start)):
                    target = self.graph(change.graph)
                    triple = (change.subject, change.predicate, change.object)
                    if change.added:
                        target.remove(triple)
                    else:
                        target.add(triple)
                    self._record(Change(not change.added, *triple, change.graph))
            raise

    # ------------------------------------------------------------------- poses
    def pose(self, obj: URIRef) -> np.ndarray | None:
        """The object's current 4x4 pose in the map frame, or None if it has none.

        A pose comes from the latest perception event (``objectActedOn`` the
        object, ``eventOccursAt`` a matrix with entries m00..m33, row-major),
        ordered by its ``startTime`` time point, as in KnowRob. Ties are broken by
        the event's and then the matrix's IRI, so the answer is deterministic; a
        matrix with a missing or non-numeric entry is skipped (real maps have them).
        Read once until the KB changes (a pose is 16 lookups); each call gets its own copy.
        """
        known = self.derived_cache("poses")
        if obj not in known:
            known[obj] = self._latest_pose(obj)
        found = known[obj]
        return None if found is None else found.copy()

    def _latest_pose(self, obj: URIRef) -> np.ndarray | None:
        best: tuple[float, str, str] | None = None
        best_values: np.ndarray | None = None
        for event in set(self.dataset.subjects(KNOWROB.objectActedOn, obj)):
            when = self._event_time(event)
            for matrix in set(self.dataset.objects(event, KNOWROB.eventOccursAt)):
                key = (when, str(event), str(matrix))
                if best is not None and key <= best:
                    continue
                try:
                    values = self.matrix(matrix)
                except InputError:
                    continue
                best, best_values = key, values
        return best_values

    def matrix(self, node: Node) -> np.ndarray:
        """Read a RotationMatrix3D individual into a 4x4 numpy array."""
        values = []
        for prop in MATRIX_PROPERTIES:
            literal = self.value(node, prop)
            try:
                values.append(float(literal))  # type: ignore[arg-type]
            except (TypeError, ValueError) as exc:
                raise InputError(f"matrix {local_name(str(node))} has no number for "
                                 f"{local_name(str(prop))}") from exc
        return np.array(values, dtype=float).reshape(4, 4)

    def _event_time(self, event: Node) -> float:
        """The event's start time; the latest when a glitch gives it several."""
        return max((time_of(p) for p in self.dataset.objects(event, KNOWROB.startTime)),
                   default=float("-inf"))

    def set_pose(self, obj: URIRef, pose: np.ndarray) -> None:
        """Give ``obj`` a new current pose (a 4x4 matrix or an (x, y, z) position).

        homekb writes its own perception event for the object, later than every
        other, and rewrites it on each further call, so the map keeps its
        recorded history without growing with every move.
        """
        matrix = np.asarray(pose, dtype=float)
        if matrix.shape == (3,):
            full = self.pose(obj)
            full = np.eye(4) if full is None else full.copy()
            full[:3, 3] = matrix
            matrix = full
        if matrix.shape != (4, 4) or not np.all(np.isfinite(matrix)):
            raise InputError(f"a pose for {local_name(str(obj))} must be a finite 4x4 matrix "
                             f"or an x, y, z position")
        event = URIRef(f"{obj}_HomekbPerception")
        node = URIRef(f"{obj}_HomekbPose")
        stamp = self._next_time()
        point = HOMEKB[f"timepoint_{int(stamp)}"]
        with self.transaction():
            old_points = list(self.map.objects(event, KNOWROB.startTime))
            self.forget(event, KNOWROB.startTime, None)
            for old in old_points:  # homekb's own time points go when nothing uses them
                if str(old).startswith(str(HOMEKB)) and (None, None, old) not in self.map:
                    self.forget(old, None, None)
            self.tell(event, RDF.type, KNOWROB.SemanticMapPerception)
            self.tell(event, KNOWROB.objectActedOn, obj)
            self.tell(event, KNOWROB.eventOccursAt, node)
            self.tell(point, RDF.type, KNOWROB.TimePoint)
            self.tell(event, KNOWROB.startTime, point)
            self.tell(node, RDF.type, KNOWROB.RotationMatrix3D)
            for prop, number in zip(MATRIX_PROPERTIES, matrix.ravel(), strict=True):
                literal = Literal(float(number), datatype=XSD.double)
                if (node, prop, literal) not in self.map:
                    self.forget(node, prop, None)
                    self.tell(node, prop, literal)

    def _next_time(self) -> float:
        if self._latest_time is None:
            self._latest_time = max(
                (time_of(p) for p in self.dataset.objects(None, KNOWROB.startTime)),
                default=0.0)
        self._clock = max(self._clock + 1.0, float(int(self._latest_time)) + 1.0,
                          float(int(time.time())))
        return self._clock

    # ------------------------------------------------------------------ joints
    def joint_value(self, joint: URIRef) -> float | None:
        """The joint's current value (metres or radians), or None when never set."""
        literal = self.value(joint, HOMEKB.jointValue)
        return None if literal is None else float(literal)  # type: ignore[arg-type]

    def joint_limits(self, joint: URIRef) -> tuple[float | None, float | None]:
        """The joint's ``minJointValue`` and ``maxJointValue`` (None where absent)."""
        low = self.value(joint, KNOWROB.minJointValue)
        high = self.value(joint, KNOWROB.maxJointValue)
        return (None if low is None else float(low),  # type: ignore[arg-type]
                None if high is None else float(high))  # type: ignore[arg-type]

    def set_joint_value(self, joint: URIRef, value: float) -> None:
        """Set a drawer's or door's joint value, checked against its limits."""
        if (joint, None, None) not in self.dataset:
            raise InputError(f"unknown joint {local_name(str(joint))!r}")
        low, high = self.joint_limits(joint)
        tolerance = 1e-9
        if (low is not None and value < low - tolerance) or (
                high is not None and value > high + tolerance):
            raise InputError(f"joint value {value} for {local_name(str(joint))} is outside "
                             f"its limits [{low}, {high}]")
        with self.transaction():
            self.forget(joint, HOMEKB.jointValue, None)
            self.tell(joint, HOMEKB.jointValue, Literal(float(value), datatype=XSD.double))

    # -------------------------------------------------------------- save, load
    def save(self, path: str | Path) -> Path:
        """Write the whole KB (all named graphs) to ``path`` as TriG, atomically.

        The data goes to a temporary file in the same folder first and is then
        renamed over ``path``, so a crash never leaves half a file behind.
        """
        target = Path(path)
        # Only the three graphs of truth: caches such as the directional graph stay out.
        saved = Dataset()
        for prefix, namespace in PREFIXES.items():
            saved.bind(prefix, namespace)
        for name in (ONTOLOGY_GRAPH, MAP_GRAPH, DERIVED_GRAPH):
            saved.graph(name).__iadd__(self.graph(name))
        if self.preferences is not None:
            from homekb.kb.preferences import preferences_triples

            for triple in preferences_triples(self.preferences):
                saved.graph(PREFERENCES_GRAPH).add(triple)
        return atomic_write(target, exact_serialize(saved, "trig"))

    @classmethod
    def open(cls, path: str | Path) -> KnowledgeBase:
        """Reopen a KB written by :meth:`save`."""
        source = Path(path)
        if not source.is_file():
            raise InputError("no such file", source=str(source))
        loaded = Dataset(default_union=True)
        try:
            loaded.parse(source, format="trig")
        except Exception as exc:  # rdflib raises many parser-specific types
            raise InputError(f"not a saved homekb KB: {exc}", source=str(source)) from exc
        kb = cls(ontology=False)
        for name in (ONTOLOGY_GRAPH, MAP_GRAPH, DERIVED_GRAPH):
            kb.add_triples(told_order(loaded.graph(name)), name)
        from homekb.kb.preferences import restore_preferences

        restore_preferences(kb, loaded.graph(PREFERENCES_GRAPH), str(source))
        kb.sources.append(str(source))
        return kb


def told_order(graph: Graph) -> list[Triple]:
    """A parsed graph's triples in a stable order to tell them in.

    A file keeps no insertion order, but the Prolog mirror answers in the order
    triples were told (as KnowRob does). Triples are sorted by subject and
    predicate, and a trajectory's ``pointOnTrajectory`` points by their
    ``homekb:pointIndex``, so a reopened KB lists them as the original did.
    """
    index: dict[Node, float] = {}
    for point, value in graph.subject_objects(HOMEKB.pointIndex):
        try:
            index[point] = float(value)  # type: ignore[arg-type]
        except (TypeError, ValueError):
            continue

    def key(triple: Triple) -> tuple[str, str, float, str]:
        s, p, o = triple
        rank = index.get(o, float("inf")) if p == KNOWROB.pointOnTrajectory else 0.0
        return str(s), str(p), rank, str(o)

    return sorted(graph, key=key)


def time_of(point: Node) -> float:
    """The time of a KnowRob time point: a number literal or an IRI ``..._<seconds>``."""
    if isinstance(point, Literal):
        try:
            return float(point)
        except (TypeError, ValueError):
            return float("-inf")
    name = local_name(str(point))
    try:
        return float(name.rsplit("_", 1)[-1])
    except ValueError:
        return float("-inf")
