"""Import classic KnowRob semantic maps (OWL as RDF/XML, or Turtle) into the KB's map graph.

A KnowRob map (``ccrl2_semantic_map.owl``, ``room.owl`` ...) is parsed into a
temporary rdflib graph first, checked and repaired there, and only then added to
the KB's map graph inside one :meth:`KnowledgeBase.transaction`, so the KB is
unchanged when any file of a batch fails.

What the importer does with each part of a file:

* **Imports** are never fetched. ``package://knowrob_common/owl/knowrob.owl`` (and
  any other IRI ending in ``/knowrob.owl``) resolves to the ontology already in the
  KB, which is homekb's, or the file given as ``knowrob_owl`` (``--knowrob-owl``)
  when the KB was built. Every other import is reported in ``kb.warnings``.
* **The ontology header** (the ``owl:Ontology`` node with its imports and
  annotations) is dropped; the file is recorded in ``kb.sources`` instead.
* **Repeated declarations** (``X a owl:Class`` / ``owl:ObjectProperty`` /
  ``owl:DatatypeProperty`` / ``owl:AnnotationProperty``) are dropped when the
  ontology already describes ``X``: the map graph holds the map, the ontology graph
  the vocabulary. Declarations of terms the ontology does not know are kept, so the
  map stays self-describing, and a class used that the ontology does not know is
  reported with close matches.
* **Trajectory order.** KnowRob returns ``pointOnTrajectory`` points in insertion
  order, which is the order of the file; RDF itself has none. The importer adds
  triples in document order (so the Prolog mirror, which asserts them in that
  order, answers in that order too) and gives every point a
  ``homekb:pointIndex`` (0-based position on its trajectory, ``xsd:integer``) so
  the order survives save, export and SPARQL (``ORDER BY ?index``). Use
  :func:`trajectory_points` to read them back in order.
* **Poses** stay KnowRob's: ``SemanticMapPerception`` (or any event) with
  ``objectActedOn`` and ``eventOccursAt`` a ``RotationMatrix3D`` (m00..m33,
  row-major); :meth:`KnowledgeBase.pose` takes the latest by ``startTime``. Objects
  posed only by ``knowrob:pose`` (a translation and a quaternion, as the lights in
  the IAI kitchen) get an equivalent untimed perception so that one representation
  serves everything downstream.

Real-data glitches are warnings, never crashes (each names the file and line):

* a stray property element at the top level (``ccrl2_semantic_map_addons.owl``
  line 318 has a lone ``<rdf:type/>`` that strict RDF/XML rejects) is cut out;
* a block repeated for the same individual is merged;
* a perception or matrix whose IRI another file already uses for a different
  object (``SemanticMapPerception64`` is Drawer13's in ``ccrl2_semantic_map.owl``
  and a cup's in ``ccrl2_semantic_map_objects.owl``) is renamed in the later file,
  so both objects keep their own poses;
* a matrix typed in the wrong namespace (``test:RotationMatrix3D`` in
  ``test_comp_spatial.owl``) is retyped ``knowrob:RotationMatrix3D``;
* a matrix with missing or non-numeric entries is reported; the KB ignores it
  when it looks for an object's pose;
* objects with a zero dimension (joints excepted), objects of the same class
  with identical poses, names with quote characters, an event with several
  objects, places or start times, and a value that changes between files (the
  later file wins) are reported.

Example (needs ../shared/data):

>>> from homekb.kb.store import KnowledgeBase
>>> kb = KnowledgeBase()                                  # doctest: +SKIP
>>> load_knowrob_map(kb, "ccrl2_semantic_map.owl")        # doctest: +SKIP
LoadReport(source='ccrl2_semantic_map.owl', kind='knowrob-owl', added=..., ...)
"""

from __future__ import annotations

import difflib
import re
from collections import defaultdict
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any
from urllib.parse import urljoin
from xml.parsers import expat

import numpy as np
from rdflib import OWL, RDF, RDFS, XSD, Graph, Literal, URIRef
from rdflib.term import Node

from homekb.kb.errors import InputError
from homekb.kb.inputfiles import require_file
from homekb.kb.namespaces import HOMEKB, KNOWROB, MAP_GRAPH, MATRIX_PROPERTIES, local_name, short
from homekb.kb.store import KnowledgeBase, Triple, time_of

RDF_NS = str(RDF)
XML_NS = "http://www.w3.org/XML/1998/namespace"

#: Types that only declare vocabulary.
DECLARATION_TYPES = frozenset({OWL.Class, OWL.ObjectProperty, OWL.DatatypeProperty,
                               OWL.AnnotationProperty, RDFS.Class, RDF.Property,
                               OWL.TransitiveProperty, OWL.FunctionalProperty})
#: Types that are OWL/RDF machinery rather than classes of the domain.
BUILTIN_TYPES = DECLARATION_TYPES | {OWL.NamedIndividual, OWL.Ontology, OWL.Thing,
                                     OWL.Restriction, RDF.List, RDF.Statement}
#: KnowRob pose vocabulary that a map may type in its own namespace by mistake.
POSE_VOCABULARY = frozenset({"RotationMatrix3D", "SemanticMapPerception", "TimePoint",
                             "Point3D", "ArmTrajectory", "TouchPerception",
                             "VisualPerception", "SemanticEnvironmentMap"})
DIMENSIONS = (KNOWROB.depthOfObject, KNOWROB.widthOfObject, KNOWROB.heightOfObject)
#: Properties that have one value per subject; a later file's value replaces an earlier one.
FUNCTIONAL = DIMENSIONS + (KNOWROB.minJointValue, KNOWROB.maxJointValue)
#: rdf: names that are properties, so never valid as node elements.
RDF_PROPERTY_NAMES = frozenset({"type", "first", "rest", "value", "subject", "predicate",
                                "object", "li"})
RDF_SUFFIXES = {".owl": "xml", ".rdf": "xml", ".xml": "xml", ".ttl": "turtle",
                ".nt": "nt", ".n3": "n3"}


@dataclass
class LoadReport:
    """What one loaded file contributed: triples added, warnings, maps it describes."""

    source: str
    kind: str
    added: int = 0
    warnings: list[str] = field(default_factory=list)
    maps: list[URIRef] = field(default_factory=list)
    imports: list[str] = field(default_factory=list)
    #: A home file's placement preferences, learned (:mod:`homekb.kb.preferences`).
    preferences: Any = None

    def warn(self, message: str, line: int | None = None) -> None:
        """Record a warning, prefixed with ``source:line:`` like an InputError."""
        where = self.source if line is None else f"{self.source}:{line}"
        self.warnings.append(f"{where}: {message}")


class _OrderedGraph(Graph):
    """An rdflib graph that remembers the order in which the parser added triples."""

    def __init__(self) -> None:
        super().__init__()
        self.order: dict[Triple, int] = {}

    def add(self, triple: Any) -> _OrderedGraph:  # type: ignore[override]
        if triple not in self.order:
            self.order[triple] = len(self.order)
        super().add(triple)
        return self


@dataclass
class _Scan:
    """What the XML pre-scan learned: block lines, stray elements, duplicates."""

    lines: dict[str, int] = field(default_factory=dict)
    stray: list[tuple[int, int, int, str]] = field(default_factory=list)
    duplicates: list[tuple[str, int, int]] = field(default_factory=list)


# ---------------------------------------------------------------------- public API
def load_knowrob_map(kb: KnowledgeBase, path: str | Path) -> LoadReport:
    """Import one KnowRob map file into ``kb``'s map graph; see the module docstring."""
    return load_knowrob_maps(kb, [path])[0]


def load_knowrob_maps(kb: KnowledgeBase, paths: Sequence[str | Path]) -> list[LoadReport]:
    """Import several map files together (a map, its addons, its objects), all or nothing.

    Each file is checked against the KB as it stands after the files before it,
    which is how perception IRIs reused across files are detected. Loaded files
    are appended to ``kb.sources`` and their warnings to ``kb.warnings``.
    """
    reports: list[LoadReport] = []
    with kb.transaction():
        for path in paths:
            staged, report, replaced = _stage(kb, Path(path), str(path))
            for subject, predicate in replaced:
                kb.forget(subject, predicate, None, MAP_GRAPH)
            report.added = kb.add_triples(staged, MAP_GRAPH)
            reports.append(report)
    for report in reports:
        kb.sources.append(report.source)
        kb.warnings.extend(report.warnings)
    return reports


def parse_knowrob_map(kb: KnowledgeBase, path: str | Path) -> tuple[list[Triple], LoadReport]:
    """Parse and check one map file against ``kb`` without changing it.

    Returns the triples that loading would add, in document order, and the report.
    """
    staged, report, _ = _stage(kb, Path(path), str(path))
    return staged, report


def trajectory_points(kb: KnowledgeBase, trajectory: URIRef) -> list[URIRef]:
    """The points of a trajectory in order.

    Order: ``homekb:pointIndex`` where present, then the time of the point's
    perception, then the point's name (numbers compared as numbers).
    """
    points = [p for p in kb.dataset.objects(trajectory, KNOWROB.pointOnTrajectory)
              if isinstance(p, URIRef)]

    def key(point: URIRef) -> tuple[float, float, list[Any]]:
        index = kb.value(point, HOMEKB.pointIndex)
        try:
            position = float(index) if index is not None else float("inf")  # type: ignore[arg-type]
        except (TypeError, ValueError):
            position = float("inf")
        times = [time_of(t) for e in kb.dataset.subjects(KNOWROB.objectActedOn, point)
                 for t in kb.dataset.objects(e, KNOWROB.startTime)]
        return position, max(times, default=float("inf")), _natural_key(str(point))

    return sorted(set(points), key=key)


def is_knowrob_import(iri: str) -> bool:
    """Whether an ``owl:imports`` IRI names KnowRob's upper ontology."""
    return iri.rstrip("#/").endswith("/knowrob.owl") or iri == "knowrob.owl"


# ------------------------------------------------------------------------ staging
def _stage(kb: KnowledgeBase, path: Path, source: str
           ) -> tuple[list[Triple], LoadReport, list[tuple[Node, Node]]]:
    require_file(path, source)
    fmt = RDF_SUFFIXES.get(path.suffix.lower(), "xml")
    report = LoadReport(source=source, kind="knowrob-owl" if fmt == "xml" else fmt)
    data = path.read_bytes()
    scan = _Scan()
    if fmt == "xml":
        scan = _prescan(data, source, path.resolve().as_uri())
        data = _cut(data, scan, report)
        for iri, first, again in scan.duplicates:
            report.warn(f"{_name(iri)} is described again (first at line {first}); "
                        f"the blocks are merged", again)
    graph = _OrderedGraph()
    try:
        graph.parse(data=data, format=fmt, publicID=path.resolve().as_uri())
    except Exception as exc:  # rdflib's parsers raise many types
        raise parse_error(exc, source) from exc
    checker = _Checker(kb, graph, scan, report, path)
    staged = checker.run()
    return staged, report, checker.replaced


def _prescan(data: bytes, source: str, file_uri: str) -> _Scan:
    """Check well-formedness with expat and note top-level blocks and stray elements."""
    scan = _Scan()
    parser = expat.ParserCreate(namespace_separator=" ")
    depth = 0
    base = file_uri
    pending: dict[int, tuple[int, int, str]] = {}

    def start(name: str, attrs: dict[str, str]) -> None:
        nonlocal depth, base
        depth += 1
        if depth == 1:
            if name != f"{RDF_NS} RDF":
                raise InputError(f"not an RDF/XML document: the root element is "
                                 f"<{name.rpartition(' ')[2]}>, not <rdf:RDF>", source=source,
                                 line=parser.CurrentLineNumber)
            base = attrs.get(f"{XML_NS} base", base)
            return
        if depth != 2:
            return
        namespace, _, local = name.rpartition(" ")
        line = parser.CurrentLineNumber
        if namespace == RDF_NS and local in RDF_PROPERTY_NAMES:
            pending[depth] = (parser.CurrentByteIndex, line, f"rdf:{local}")
            return
        about = attrs.get(f"{RDF_NS} about")
        if about is None and f"{RDF_NS} ID" in attrs:
            about = "#" + attrs[f"{RDF_NS} ID"]
        if about is None:
            return
        iri = urljoin(base, about) if about else base
        if iri in scan.lines:
            scan.duplicates.append((iri, scan.lines[iri], line))
        else:
            scan.lines[iri] = line

    def end(name: str) -> None:
        nonlocal depth
        if depth in pending:
            begin, line, what = pending.pop(depth)
            scan.stray.append((begin, _element_end(data, begin, parser.CurrentByteIndex),
                               line, what))
        depth -= 1

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    try:
        parser.Parse(data, True)
    except expat.ExpatError as exc:
        raise InputError(f"malformed XML: {expat.ErrorString(exc.code)}", source=source,
                         line=exc.lineno, column=exc.offset + 1) from exc
    return scan


def _element_end(data: bytes, start: int, index: int) -> int:
    """The offset just past an element, given expat's offsets of its start and end events.

    For ``<x>..</x>`` the end event is at ``</x>``; for an empty ``<x/>`` it is just
    past the tag.
    """
    if data[index:index + 2] == b"</":
        return _tag_end(data, index)
    if index > start and data[index - 2:index] == b"/>":
        return index
    return _tag_end(data, start)


def _tag_end(data: bytes, index: int) -> int:
    """The offset just past the tag that starts at ``index`` (quotes respected)."""
    quote = 0
    for position in range(index, len(data)):
        byte = data[position]
        if quote:
            if byte == quote:
                quote = 0
        elif byte in (0x22, 0x27):
            quote = byte
        elif byte == 0x3E:
            return position + 1
    return len(data)


def _cut(data: bytes, scan: _Scan, report: LoadReport) -> bytes:
    """Blank out stray top-level elements, keeping line and column numbers intact."""
    if not scan.stray:
        return data
    buffer = bytearray(data)
    for begin, end, line, what in scan.stray:
        for position in range(begin, end):
            if buffer[position] not in (0x0A, 0x0D):
                buffer[position] = 0x20
        report.warn(f"stray <{what}> outside any individual ignored", line)
    return bytes(buffer)


_LOCATED = re.compile(r"^(?P<sys>.*?):(?P<line>\d+):(?P<col>\d+):\s*(?P<msg>.*)$", re.S)


def parse_error(exc: Exception, source: str) -> InputError:
    """An InputError with the file, line and column of an rdflib/expat parser exception."""
    line = column = None
    message = str(exc)
    if hasattr(exc, "getLineNumber"):
        line, column = exc.getLineNumber(), exc.getColumnNumber()
        message = exc.getMessage() if hasattr(exc, "getMessage") else message
    elif getattr(exc, "lines", None) is not None and hasattr(exc, "_why"):
        line, message = exc.lines + 1, exc._why  # type: ignore[attr-defined]
    else:
        match = _LOCATED.match(message)
        if match:
            line, column, message = int(match["line"]), int(match["col"]), match["msg"]
    message = message.strip().splitlines()[0] if message.strip() else type(exc).__name__
    return InputError(f"cannot parse: {message}", source=source, line=line,
                      column=None if column is None else column + 1)


def _natural_key(text: str) -> list[Any]:
    return [int(part) if part.isdigit() else part for part in re.split(r"(\d+)", text)]


def _name(iri: Node | str) -> str:
    return short(str(iri))


# ------------------------------------------------------------------------ checks
class _Checker:
    """Checks and repairs one parsed file against the KB; produces the triples to add."""

    def __init__(self, kb: KnowledgeBase, graph: _OrderedGraph, scan: _Scan,
                 report: LoadReport, path: Path) -> None:
        self.kb = kb
        self.graph = graph
        self.scan = scan
        self.report = report
        self.path = path
        self.known = set(kb.ontology.subjects())
        self.replaced: list[tuple[Node, Node]] = []
        self.renames: dict[Node, URIRef] = {}
        self.extra: list[Triple] = []
        self.drop: set[Triple] = set()
        index = {p: i for i, p in enumerate(MATRIX_PROPERTIES)}
        self.entries: dict[Node, list[float | None]] = {}
        for subject, predicate, obj in graph:
            if predicate in index:
                row = self.entries.setdefault(subject, [None] * 16)
                row[index[predicate]] = _number(obj)

    def matrix_of(self, node: Node) -> list[float | None] | None:
        """This file's entries m00..m33 of ``node`` (None where missing), or None."""
        return self.entries.get(node)

    def kb_matrix_of(self, node: Node) -> list[float | None] | None:
        """The KB's entries of ``node``, or None when the KB does not describe it."""
        if (node, None, None) not in self.kb.map:
            return None
        values = [_number(self.kb.value(node, p, MAP_GRAPH)) for p in MATRIX_PROPERTIES]
        return values if any(v is not None for v in values) else None

    def line(self, node: Node) -> int | None:
        return self.scan.lines.get(str(node))

    def warn(self, message: str, node: Node | None = None) -> None:
        self.report.warn(message, None if node is None else self.line(node))

    def run(self) -> list[Triple]:
        self.header()
        self.declarations()
        self.pose_types()
        self.collisions()
        self.unknown_classes()
        self.numbers()
        self.events()
        self.identical_poses()
        self.quotes()
        self.trajectories()
        self.pose_nodes()
        self.functional_changes()
        self.report.maps = sorted({s for s in self.graph.subjects(RDF.type,
                                                                   KNOWROB.SemanticEnvironmentMap)
                                   if isinstance(s, URIRef)}, key=str)
        order = self.graph.order
        ordered = sorted((t for t in self.graph if t not in self.drop),
                         key=lambda t: order.get(t, len(order)))
        return [self.rename(t) for t in ordered] + self.extra

    def rename(self, triple: Triple) -> Triple:
        if not self.renames:
            return triple
        s, p, o = triple
        return (self.renames.get(s, s), p, self.renames.get(o, o))

    # -- header and vocabulary
    def header(self) -> None:
        for onto in set(self.graph.subjects(RDF.type, OWL.Ontology)):
            for imported in self.graph.objects(onto, OWL.imports):
                iri = str(imported)
                self.report.imports.append(iri)
                if not is_knowrob_import(iri):
                    self.warn(f"import {iri} not loaded (homekb never fetches imports; "
                              f"load the file with --map if it is needed)", onto)
            self.drop.update(self.graph.triples((onto, None, None)))

    def declarations(self) -> None:
        for subject, kind in self.graph.subject_objects(RDF.type):
            if kind in DECLARATION_TYPES and subject in self.known:
                self.drop.add((subject, RDF.type, kind))

    def pose_types(self) -> None:
        wrong: dict[URIRef, list[Node]] = defaultdict(list)
        for subject, kind in list(self.graph.subject_objects(RDF.type)):
            if (isinstance(kind, URIRef) and not str(kind).startswith(str(KNOWROB))
                    and local_name(str(kind)) in POSE_VOCABULARY and kind not in self.known):
                wrong[kind].append(subject)
        for kind, subjects in wrong.items():
            right = KNOWROB[local_name(str(kind))]
            for subject in subjects:
                self.drop.add((subject, RDF.type, kind))
                self.extra.append((subject, RDF.type, right))
            first = min(subjects, key=lambda s: self.line(s) or 0)
            self.warn(f"{len(subjects)} individual(s) typed {_name(kind)}, which is not "
                      f"KnowRob's namespace; retyped {_name(right)}", first)

    def unknown_classes(self) -> None:
        if not self.known:
            return
        declared = {s for s, k in self.graph.subject_objects(RDF.type) if k == OWL.Class}
        used: dict[Node, list[Node]] = defaultdict(list)
        for subject, kind in self.graph.subject_objects(RDF.type):
            if (kind in BUILTIN_TYPES or not isinstance(kind, URIRef) or kind in self.known
                    or (subject, RDF.type, kind) in self.drop):
                continue
            used[kind].append(subject)
        names = sorted({local_name(str(k)) for k in self.known if isinstance(k, URIRef)})
        for kind, subjects in sorted(used.items(), key=lambda item: str(item[0])):
            close = difflib.get_close_matches(local_name(str(kind)), names, n=3, cutoff=0.8)
            hint = f" (did you mean: {', '.join(close)}?)" if close else ""
            origin = "declared only by this map" if kind in declared else "not declared"
            first = min(subjects, key=lambda s: self.line(s) or 0)
            self.warn(f"class {_name(kind)} is not in the ontology ({origin}; "
                      f"{len(subjects)} individual(s)){hint}", first)

    # -- values
    def numbers(self) -> None:
        joints = self.joints()
        numeric = FUNCTIONAL + MATRIX_PROPERTIES
        for subject, predicate, obj in self.graph:
            if predicate not in numeric:
                continue
            number = _number(obj)
            if number is None:
                self.warn(f"{_name(predicate)} of {_name(subject)} is not a number: {obj!s}",
                          subject)
            elif predicate in DIMENSIONS and number < 0:
                self.warn(f"{_name(subject)} has a negative {local_name(str(predicate))}",
                          subject)
        for subject in sorted({s for s, p, _ in self.graph if p in DIMENSIONS}, key=str):
            if subject in joints:
                continue
            zero = [local_name(str(p)).replace("OfObject", "") for p in DIMENSIONS
                    if any(_number(v) == 0.0 for v in self.graph.objects(subject, p))]
            if zero:
                self.warn(f"{_name(subject)} has {' and '.join(zero)} 0; spatial relations "
                          f"leave it out", subject)

    def joints(self) -> set[Node]:
        result = set()
        for subject, kind in self.graph.subject_objects(RDF.type):
            if local_name(str(kind)).endswith("Joint") or self.is_joint_class(kind):
                result.add(subject)
        return result

    def is_joint_class(self, kind: Node) -> bool:
        target = KNOWROB["Joint-Physical"]
        seen: set[Node] = set()
        stack = [kind]
        while stack:
            current = stack.pop()
            if current == target:
                return True
            if current in seen:
                continue
            seen.add(current)
            stack.extend(self.kb.ontology.objects(current, RDFS.subClassOf))
        return False

    # -- poses
    def events(self) -> None:
        for event in sorted(set(self.graph.subjects(KNOWROB.eventOccursAt, None)), key=str):
            for prop in (KNOWROB.objectActedOn, KNOWROB.eventOccursAt, KNOWROB.startTime):
                values = sorted(self.graph.objects(event, prop), key=str)
                if len(values) > 1:
                    self.warn(f"{_name(event)} has {len(values)} values for "
                              f"{local_name(str(prop))} ({', '.join(map(_name, values))}); "
                              f"the pose it gives is ambiguous", event)
            for matrix in self.graph.objects(event, KNOWROB.eventOccursAt):
                mine = self.matrix_of(matrix)
                theirs = self.kb_matrix_of(matrix) if mine is None or None in mine else None
                if mine is None and theirs is None:
                    if (matrix, KNOWROB.translation, None) in self.graph:
                        continue
                    self.warn(f"{_name(event)} is located at {_name(matrix)}, which has no "
                              f"matrix entries", event)
                    continue
                missing = [local_name(str(p)) for i, p in enumerate(MATRIX_PROPERTIES)
                           if (mine is None or mine[i] is None)
                           and (theirs is None or theirs[i] is None)]
                if missing:
                    objects = ", ".join(_name(o) for o in self.graph.objects(
                        event, KNOWROB.objectActedOn))
                    self.warn(f"matrix {_name(matrix)} (pose of {objects}) lacks "
                              f"{', '.join(missing)}; the perception is ignored for poses",
                              matrix)

    def collisions(self) -> None:
        """Rename matrices and perceptions whose IRIs the KB already uses differently."""
        for matrix in sorted(self.entries, key=str):
            if not isinstance(matrix, URIRef):
                continue
            theirs = self.kb_matrix_of(matrix)
            if theirs is not None and self.entries[matrix] != theirs:
                self.rename_node(matrix, "matrix")
        for event in sorted(set(self.graph.subjects(KNOWROB.objectActedOn, None)), key=str):
            if not isinstance(event, URIRef):
                continue
            before = set(self.kb.map.objects(event, KNOWROB.objectActedOn))
            now = set(self.graph.objects(event, KNOWROB.objectActedOn))
            if before and not now <= before:
                self.rename_node(event, "perception")

    def rename_node(self, node: URIRef, what: str) -> None:
        stem = re.sub(r"[^A-Za-z0-9_]", "_", self.path.stem)
        candidate = URIRef(f"{node}_{stem}")
        count = 1
        while (candidate, None, None) in self.kb.dataset or candidate in self.renames.values():
            count += 1
            candidate = URIRef(f"{node}_{stem}{count}")
        self.renames[node] = candidate
        self.warn(f"{what} {_name(node)} is already used in the KB for something else; "
                  f"renamed {_name(candidate)} here so both keep their poses", node)

    def latest_matrices(self) -> dict[Node, Node]:
        best: dict[Node, tuple[float, str, Node]] = {}
        for event, obj in self.graph.subject_objects(KNOWROB.objectActedOn):
            times = [time_of(t) for t in self.graph.objects(event, KNOWROB.startTime)]
            when = max(times, default=float("-inf"))
            for matrix in self.graph.objects(event, KNOWROB.eventOccursAt):
                entries = self.matrix_of(matrix)
                if entries is None or None in entries:
                    continue
                key = (when, str(event), matrix)
                if obj not in best or key[:2] > best[obj][:2]:
                    best[obj] = key
        return {obj: key[2] for obj, key in best.items()}

    def identical_poses(self) -> None:
        joints = self.joints()
        groups: dict[tuple[Any, ...], list[Node]] = defaultdict(list)
        for obj, matrix in self.latest_matrices().items():
            types = frozenset(t for t in self.graph.objects(obj, RDF.type)
                              if t not in BUILTIN_TYPES)
            if obj in joints or KNOWROB.Point3D in types or not types:
                continue
            values = tuple(round(float(v or 0.0), 6) for v in self.entries[matrix])
            groups[(types, values)].append(obj)
        for (_, values), objects in groups.items():
            if len(objects) > 1:
                objects.sort(key=str)
                self.warn(f"{', '.join(map(_name, objects))} have identical poses "
                          f"(at {values[3]:g}, {values[7]:g}, {values[11]:g}) and the same "
                          f"class; a copy-paste glitch?", objects[0])

    def pose_nodes(self) -> None:
        """Give objects posed by ``knowrob:pose`` (translation + quaternion) a perception."""
        converted = []
        for obj, pose in self.graph.subject_objects(KNOWROB.pose):
            if (None, KNOWROB.objectActedOn, obj) in self.graph:
                continue
            translation = _floats(self.graph.value(pose, KNOWROB.translation), 3)
            quaternion = _floats(self.graph.value(pose, KNOWROB.quaternion), 4)
            if translation is None or quaternion is None:
                self.warn(f"pose {_name(pose)} of {_name(obj)} has no usable translation and "
                          f"quaternion", pose)
                continue
            matrix = np.eye(4)
            matrix[:3, :3] = _quaternion_matrix(quaternion)
            matrix[:3, 3] = translation
            event = URIRef(f"{pose}_Perception")
            node = URIRef(f"{pose}_Matrix")
            self.extra += [(event, RDF.type, KNOWROB.SemanticMapPerception),
                           (event, KNOWROB.objectActedOn, obj),
                           (event, KNOWROB.eventOccursAt, node),
                           (node, RDF.type, KNOWROB.RotationMatrix3D)]
            self.extra += [(node, p, Literal(float(v), datatype=XSD.double))
                           for p, v in zip(MATRIX_PROPERTIES, matrix.ravel(), strict=True)]
            converted.append(obj)
        if converted:
            first = min(converted, key=lambda s: self.line(s) or 0)
            self.warn(f"{len(converted)} object(s) posed by knowrob:pose (translation and "
                      f"quaternion) were given an equivalent RotationMatrix3D perception", first)

    # -- names, trajectories, values that change between files
    def quotes(self) -> None:
        for node in sorted({n for t in self.graph for n in t if isinstance(n, URIRef)}, key=str):
            if any(ch in str(node) for ch in "'\"`"):
                self.warn(f"name {str(node)!r} contains a quote character; in Prolog write it "
                          f"quoted with the quote doubled", node)

    def trajectories(self) -> None:
        order = self.graph.order
        owner: dict[Node, Node] = {}
        for trajectory in sorted(set(self.graph.subjects(KNOWROB.pointOnTrajectory, None)),
                                 key=str):
            links = sorted(self.graph.triples((trajectory, KNOWROB.pointOnTrajectory, None)),
                           key=lambda t: order.get(t, 0))
            for index, (_, _, point) in enumerate(links):
                if point in owner:
                    self.warn(f"{_name(point)} is on both {_name(owner[point])} and "
                              f"{_name(trajectory)}; its index is from the first", trajectory)
                    continue
                owner[point] = trajectory
                if (point, HOMEKB.pointIndex, None) not in self.graph:
                    self.extra.append((point, HOMEKB.pointIndex,
                                       Literal(index, datatype=XSD.integer)))

    def functional_changes(self) -> None:
        for subject, predicate, obj in list(self.graph):
            if predicate not in FUNCTIONAL or (subject, predicate, obj) in self.drop:
                continue
            subject = self.renames.get(subject, subject)
            before = [o for o in self.kb.map.objects(subject, predicate) if o != obj]
            if before and _number(before[0]) != _number(obj):
                self.replaced.append((subject, predicate))
                self.warn(f"{local_name(str(predicate))} of {_name(subject)} changes from "
                          f"{before[0]} to {obj}; the later file wins", subject)


# ---------------------------------------------------------------------- helpers
def _number(node: Node | None) -> float | None:
    if not isinstance(node, Literal):
        return None
    try:
        value = float(node)
    except (TypeError, ValueError):
        return None
    return value if np.isfinite(value) else None


def _floats(node: Node | None, count: int) -> list[float] | None:
    if node is None:
        return None
    try:
        values = [float(v) for v in str(node).replace(",", " ").split()]
    except ValueError:
        return None
    return values if len(values) == count else None


def _quaternion_matrix(q: Iterable[float]) -> np.ndarray:
    """A rotation matrix from a quaternion given as x y z w (ROS order, as in room.owl)."""
    x, y, z, w = q
    norm = float(np.sqrt(x * x + y * y + z * z + w * w)) or 1.0
    x, y, z, w = x / norm, y / norm, z / norm, w / norm
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


__all__ = ["LoadReport", "load_knowrob_map", "load_knowrob_maps", "parse_knowrob_map",
           "trajectory_points", "is_knowrob_import", "parse_error"]
