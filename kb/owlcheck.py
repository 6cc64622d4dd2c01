"""OWL consistency check and classification of the ontology plus a map (owlready2 + HermiT).

:func:`check` answers two questions about a knowledge base: is the map consistent
with the ontology, and what does the ontology let a reasoner infer about the map's
individuals (which types Cup67 gets)? It is a check, not a third store of truth:
nothing it infers is written back to the KB.

How a check runs
----------------
1. **Prepare.** The KB's ontology and map graphs are copied into one rdflib graph
   and repaired where real KnowRob data would make a reasoner fail rather than
   answer; every repair is reported in :attr:`OwlReport.messages`:

   * ``owl:imports`` and ``owl:Ontology`` headers are dropped (the ontology is
     already there; nothing is ever fetched);
   * literals whose lexical form does not fit their datatype (``"abc"^^xsd:double``)
     are dropped; literals of datatypes outside the OWL 2 datatype map
     (``xsd:date``, ad-hoc IRIs) are checked as plain strings;
   * a property declared with two kinds (KnowRob's ``mainColorOfObject`` is an
     object property, a map declares it an annotation property) keeps one kind,
     and values of the wrong kind (a literal for an object property, as homekb's
     own perception time stamps, or an IRI for a data property) are left out of
     the check, since OWL 2 DL forbids that punning;
   * undeclared properties and classes are declared from their use;
   * IRIs with characters that IRIs may not contain (quotes, spaces) are
     percent-encoded for the reasoner and reported under their original names.

2. **Reason.** The graph goes into a fresh owlready2 :class:`~owlready2.World`
   (so owlready2's parser vets it), is saved as N-Triples into a private
   temporary directory, and HermiT (the copy bundled with owlready2) classifies
   it and realises the individuals (``-c -I``). homekb runs HermiT itself rather
   than through ``owlready2.sync_reasoner``: that function leaves its temporary
   file behind when the ontology is inconsistent and has no timeout, and its
   output is needed for the explanation below. The temporary directory is
   removed after every call, so no files are left behind and no state is kept
   between checks.

3. **Explain.** HermiT only says *inconsistent*. The individuals to blame are
   found in two steps, each documented in the report's messages:

   a. *Isolation (one HermiT call).* Every map individual ``i`` becomes a fresh
      class ``C_i`` that is a subclass of each of ``i``'s asserted types, of
      ``p some (types of j)`` for each assertion ``i p j`` (and ``inverse(p)
      some (types of i)`` on ``C_j``), and of ``d value v`` for each data value.
      These classes are classified against the ontology alone. ``C_i``
      unsatisfiable means ``i``'s own description contradicts the ontology (two
      disjoint types, a data value outside a property's domain, ...): ``i`` is
      reported. One more call checks the map without those individuals.
   b. *Minimal conflict search (QuickXplain).* If the rest is still inconsistent
      (a conflict that needs several individuals, such as two values of a
      functional property spread over two assertions), the map's individuals
      (each with all the triples it is the subject of) are bisected with
      Junker's QuickXplain until a minimal inconsistent set remains; it is
      reported, removed, and the search repeats. Each step costs one HermiT
      call, so the search is bounded by ``max_reasoner_calls``.

Example (needs Java):

>>> from rdflib import RDF
>>> from homekb.kb.store import KnowledgeBase
>>> from homekb.kb.namespaces import KNOWROB
>>> kb = KnowledgeBase()
>>> _ = kb.tell(KNOWROB.Cup1, RDF.type, KNOWROB.Cup)
>>> report = check(kb)
>>> report.consistent, str(KNOWROB.FoodVessel) in report.inferred_types[str(KNOWROB.Cup1)]
(True, True)
"""

from __future__ import annotations

import io
import re
import shutil
import subprocess
import tempfile
import time
from collections import defaultdict
from collections.abc import Iterable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from urllib.parse import quote

from rdflib import OWL, RDF, RDFS, XSD, BNode, Graph, Literal, URIRef
from rdflib.term import Node

from homekb.kb.errors import HomekbError
from homekb.kb.namespaces import MAP_GRAPH, ONTOLOGY_GRAPH, short
from homekb.kb.store import KnowledgeBase

Triple = tuple[Node, Node, Node]

#: The IRI the checked ontology gets inside owlready2 and HermiT.
CHECK_ONTOLOGY = "urn:homekb:owlcheck"
#: Prefix of the classes that stand for individuals during the isolation step.
_PROXY = "urn:homekb:owlcheck:individual:"

#: Seconds one HermiT run may take before the check gives up.
DEFAULT_TIMEOUT = 300.0
#: Upper bound on HermiT runs spent explaining an inconsistency.
DEFAULT_MAX_CALLS = 24
#: Java heap for HermiT, in megabytes.
JAVA_MEMORY_MB = 2000

_OWL2_DATATYPES = {str(XSD[name]) for name in (
    "decimal", "integer", "nonNegativeInteger", "nonPositiveInteger", "positiveInteger",
    "negativeInteger", "long", "int", "short", "byte", "unsignedLong", "unsignedInt",
    "unsignedShort", "unsignedByte", "double", "float", "string", "normalizedString", "token",
    "language", "Name", "NCName", "NMTOKEN", "boolean", "hexBinary", "base64Binary", "anyURI",
    "dateTime", "dateTimeStamp")} | {
    str(RDF.PlainLiteral), str(RDF.XMLLiteral), str(RDFS.Literal), str(OWL.real),
    str(OWL.rational), "http://www.w3.org/1999/02/22-rdf-syntax-ns#langString"}

_OBJECT, _DATA, _ANNOTATION = "object", "data", "annotation"
_KIND_OF_TYPE = {OWL.ObjectProperty: _OBJECT, OWL.DatatypeProperty: _DATA,
                 OWL.AnnotationProperty: _ANNOTATION}
_PROPERTY_TYPES = {OWL.ObjectProperty, OWL.DatatypeProperty, OWL.AnnotationProperty,
                   OWL.FunctionalProperty, OWL.InverseFunctionalProperty,
                   OWL.TransitiveProperty, OWL.SymmetricProperty, OWL.AsymmetricProperty,
                   OWL.ReflexiveProperty, OWL.IrreflexiveProperty, RDF.Property,
                   OWL.OntologyProperty, OWL.DeprecatedProperty}
_SCHEMA_TYPES = _PROPERTY_TYPES | {
    OWL.Class, RDFS.Class, OWL.Restriction, RDFS.Datatype, OWL.AllDisjointClasses,
    OWL.AllDisjointProperties, OWL.AllDifferent, OWL.Axiom, OWL.Annotation, OWL.Ontology,
    OWL.NegativePropertyAssertion, RDF.List, OWL.DataRange}
_SCHEMA_PREDICATES = {
    RDFS.subClassOf, OWL.equivalentClass, OWL.disjointWith, OWL.disjointUnionOf,
    OWL.complementOf, OWL.unionOf, OWL.intersectionOf, OWL.oneOf, OWL.onProperty,
    OWL.onClass, OWL.onDataRange, OWL.onDatatype, OWL.withRestrictions, OWL.someValuesFrom,
    OWL.allValuesFrom, OWL.hasValue, OWL.hasSelf, OWL.cardinality, OWL.minCardinality,
    OWL.maxCardinality, OWL.qualifiedCardinality, OWL.minQualifiedCardinality,
    OWL.maxQualifiedCardinality, RDFS.subPropertyOf, RDFS.domain, RDFS.range, OWL.inverseOf,
    OWL.equivalentProperty, OWL.propertyDisjointWith, OWL.propertyChainAxiom, OWL.hasKey,
    OWL.members, OWL.distinctMembers, RDF.first, RDF.rest, OWL.imports, OWL.versionIRI,
    OWL.annotatedSource, OWL.annotatedProperty, OWL.annotatedTarget, OWL.sourceIndividual,
    OWL.assertionProperty, OWL.targetIndividual, OWL.targetValue, OWL.datatypeComplementOf}
_BUILTIN_NAMESPACES = (str(RDF), str(RDFS), str(OWL), str(XSD))
_BUILTIN_CLASSES = {OWL.Thing, OWL.Nothing, OWL.NamedIndividual, RDFS.Resource}
_IRI_FORBIDDEN = re.compile(r'[\x00-\x20<>"{}|\\^`]')
_HERMIT_LINE = re.compile(r"^([A-Za-z]+)\(\s*((?:<[^>]*>\s*)+)\)\s*$", re.MULTILINE)


class OwlCheckError(HomekbError):
    """The reasoner could not be run (no Java, a timeout, HermiT rejected the input)."""


@dataclass
class OwlReport:
    """What HermiT says about the ontology plus a map.

    ``inconsistent_individuals`` names the map individuals found to cause an
    inconsistency (see the module docstring for how); ``inferred_types`` maps each
    map individual to the named classes HermiT infers for it beyond its asserted
    types (superclasses included, ``owl:Thing`` excluded), for the consistent part
    of the map; ``unsatisfiable_classes`` are classes that can have
    no instances; ``seconds`` is the wall time of the whole check and
    ``reasoner_calls`` the number of HermiT runs it took.
    """

    consistent: bool
    inconsistent_individuals: list[str] = field(default_factory=list)
    inferred_types: dict[str, list[str]] = field(default_factory=dict)
    unsatisfiable_classes: list[str] = field(default_factory=list)
    seconds: float = 0.0
    messages: list[str] = field(default_factory=list)
    reasoner_calls: int = 0
    reasoner_seconds: float = 0.0

    def to_dict(self) -> dict:
        """The report as plain JSON-ready data."""
        return asdict(self)

    def summary(self) -> str:
        """A few human-readable lines: the verdict, the culprits, the timing."""
        verdict = "consistent" if self.consistent else "INCONSISTENT"
        lines = [f"ontology + map: {verdict} ({self.reasoner_calls} HermiT call(s), "
                 f"{self.seconds:.1f} s)"]
        if self.inconsistent_individuals:
            lines.append("inconsistent individuals: "
                         + ", ".join(short(i) for i in self.inconsistent_individuals))
        if self.unsatisfiable_classes:
            lines.append("unsatisfiable classes: "
                         + ", ".join(short(c) for c in self.unsatisfiable_classes))
        lines.extend(f"note: {m}" for m in self.messages)
        return "\n".join(lines)


# --------------------------------------------------------------------- public API
def check(kb: KnowledgeBase, *, include_derived: bool = False,
          timeout: float = DEFAULT_TIMEOUT,
          max_reasoner_calls: int = DEFAULT_MAX_CALLS) -> OwlReport:
    """Check the KB's ontology plus map with HermiT and classify the map's individuals.

    Parameters
    ----------
    kb:
        The knowledge base; its ontology and map graphs are read, never changed.
    include_derived:
        Also give the reasoner the derived facts (computed spatial relations).
    timeout:
        Seconds each HermiT run may take; :class:`OwlCheckError` beyond that.
    max_reasoner_calls:
        At most this many HermiT runs in all (the first included); an
        inconsistency that needs more to explain is reported with a message.

    Returns
    -------
    OwlReport
        The verdict, the individuals to blame, inferred types and timings.

    Raises
    ------
    OwlCheckError
        When Java or HermiT cannot be run or does not finish in time.
    """
    abox = Graph()
    for triple in kb.graph(MAP_GRAPH):
        abox.add(triple)
    if include_derived:
        from homekb.kb.namespaces import DERIVED_GRAPH

        for triple in kb.graph(DERIVED_GRAPH):
            abox.add(triple)
    return check_graphs(kb.graph(ONTOLOGY_GRAPH), abox, timeout=timeout,
                        max_reasoner_calls=max_reasoner_calls)


def check_graphs(ontology: Graph, map_graph: Graph | None = None, *,
                 timeout: float = DEFAULT_TIMEOUT,
                 max_reasoner_calls: int = DEFAULT_MAX_CALLS) -> OwlReport:
    """:func:`check` on plain rdflib graphs: an ontology and (optionally) a map.

    Individuals of ``map_graph`` are the ones classified and, on an inconsistency,
    blamed; anything in ``ontology`` is background knowledge.
    """
    started = time.perf_counter()
    messages: list[str] = []
    prepared = _prepare(ontology, map_graph if map_graph is not None else Graph(), messages)
    runner = _Runner(timeout=timeout, max_calls=max_reasoner_calls)
    full = runner.run(prepared.all_triples())
    if full.consistent:
        report = OwlReport(True, [], prepared.inferred(full), prepared.unsat(full))
    else:
        report = _explain(prepared, runner, messages)
    report.messages = messages + runner.notes + report.messages
    report.reasoner_calls = runner.calls
    report.reasoner_seconds = round(runner.seconds, 3)
    report.seconds = round(time.perf_counter() - started, 3)
    return report


def java_available() -> bool:
    """Whether a Java runtime for HermiT is on the PATH (owlready2's ``JAVA_EXE``)."""
    import owlready2

    return shutil.which(owlready2.JAVA_EXE) is not None


# ------------------------------------------------------------------ preparation
@dataclass
class _Prepared:
    """The repaired graph, split into background and per-individual modules."""

    background: list[Triple]
    modules: dict[Node, list[Triple]]
    types: dict[Node, list[Node]]
    object_assertions: list[Triple]
    data_assertions: list[Triple]
    original: dict[str, str]
    asserted: dict[str, set[str]]

    def all_triples(self, without: Iterable[Node] = ()) -> list[Triple]:
        skip = set(without)
        out = list(self.background)
        for node, triples in self.modules.items():
            if node not in skip:
                out.extend(triples)
        return out

    def name(self, iri: str) -> str:
        return self.original.get(iri, iri)

    def inferred(self, result: _HermitResult, without: Iterable[Node] = ()) -> dict[str, list[str]]:
        skip = {str(n) for n in without}
        inferred: dict[str, list[str]] = {}
        for node in self.modules:
            iri = str(node)
            if not isinstance(node, URIRef) or iri in skip:
                continue
            direct = result.types.get(iri, set())
            every = result.closure(direct)
            extra = sorted(self.name(c) for c in every - self.asserted.get(iri, set())
                           if c != str(OWL.Thing) and not c.startswith(_PROXY))
            if extra:
                inferred[self.name(iri)] = extra
        return inferred

    def unsat(self, result: _HermitResult) -> list[str]:
        return sorted(self.name(c) for c in result.unsatisfiable if not c.startswith(_PROXY))


def _prepare(ontology: Graph, map_graph: Graph, messages: list[str]) -> _Prepared:
    """Repair the union of both graphs for OWL 2 DL and split it into modules."""
    original: dict[str, str] = {}

    def clean(node: Node) -> Node:
        if isinstance(node, URIRef) and _IRI_FORBIDDEN.search(str(node)):
            encoded = URIRef(quote(str(node), safe=":/#?&=;,@!$'()*+~%-._"))
            original[str(encoded)] = str(node)
            return encoded
        return node

    graph = Graph()
    for s, p, o in ontology:
        graph.add((clean(s), clean(p), clean(o)))
    map_subjects: set[Node] = set()
    for s, p, o in map_graph:
        graph.add((clean(s), clean(p), clean(o)))
        map_subjects.add(clean(s))
    if original:
        messages.append(f"{len(original)} IRI(s) with characters IRIs may not contain were "
                        f"percent-encoded for HermiT (e.g. {next(iter(original.values()))!r})")

    # Ontology headers and imports: the ontology is already here, nothing is fetched.
    headers = set(graph.subjects(RDF.type, OWL.Ontology))
    dropped = [t for t in graph if t[0] in headers or t[1] == OWL.imports]
    for triple in dropped:
        graph.remove(triple)

    _repair_literals(graph, messages)
    kinds = _repair_properties(graph, messages)
    _declare_classes(graph, kinds, messages)

    schema = _schema_nodes(graph)
    properties = set(kinds)
    background: list[Triple] = []
    modules: dict[Node, list[Triple]] = defaultdict(list)
    types: dict[Node, list[Node]] = defaultdict(list)
    object_assertions: list[Triple] = []
    data_assertions: list[Triple] = []
    asserted: dict[str, set[str]] = defaultdict(set)
    owner = _bnode_owners(graph, schema)
    for triple in graph:
        s, p, o = triple
        subject = owner.get(s, s) if isinstance(s, BNode) else s
        individual = (subject in map_subjects and subject not in schema
                      and subject not in properties
                      and not (isinstance(subject, BNode) and subject not in owner))
        if not individual:
            background.append(triple)
            continue
        modules[subject].append(triple)
        if s != subject:
            continue
        if p == RDF.type:
            if o not in _BUILTIN_CLASSES:
                types[s].append(o)
                if isinstance(o, URIRef):
                    asserted[str(s)].add(str(o))
        elif kinds.get(p) == _OBJECT:
            object_assertions.append(triple)
        elif kinds.get(p) == _DATA:
            data_assertions.append(triple)
    for triple in object_assertions:
        target = triple[2]
        if target not in modules and isinstance(target, URIRef) and target not in schema:
            modules[target] = []
    return _Prepared(background, dict(modules), dict(types), object_assertions, data_assertions,
                     original, dict(asserted))


def _repair_literals(graph: Graph, messages: list[str]) -> None:
    """Drop ill-typed literals; check literals of non-OWL-2 datatypes as strings."""
    ill: list[Triple] = []
    foreign: dict[str, int] = defaultdict(int)
    for s, p, o in list(graph):
        if not isinstance(o, Literal) or o.datatype is None:
            continue
        if str(o.datatype) not in _OWL2_DATATYPES:
            foreign[str(o.datatype)] += 1
            graph.remove((s, p, o))
            graph.add((s, p, Literal(str(o), datatype=XSD.string)))
        elif o.ill_typed:
            ill.append((s, p, o))
    for triple in ill:
        graph.remove(triple)
    if ill:
        example = ill[0]
        messages.append(f"{len(ill)} literal(s) not valid for their datatype left out "
                        f"(e.g. {short(str(example[1]))} of {short(str(example[0]))}: "
                        f"{str(example[2])!r})")
    for datatype, count in sorted(foreign.items()):
        messages.append(f"{count} literal(s) of datatype {short(datatype)}, which OWL 2 does "
                        f"not support, checked as strings")


def _repair_properties(graph: Graph, messages: list[str]) -> dict[Node, str]:
    """Give every property exactly one kind (object, data, annotation); return the kinds."""
    declared: dict[Node, set[str]] = defaultdict(set)
    for rdf_type, kind in _KIND_OF_TYPE.items():
        for prop in graph.subjects(RDF.type, rdf_type):
            declared[prop].add(kind)
    literal_uses: dict[Node, int] = defaultdict(int)
    resource_uses: dict[Node, int] = defaultdict(int)
    for _, p, o in graph:
        if str(p).startswith(_BUILTIN_NAMESPACES):
            continue
        if isinstance(o, Literal):
            literal_uses[p] += 1
        else:
            resource_uses[p] += 1
    kinds: dict[Node, str] = {}
    undeclared: list[str] = []
    for prop in set(declared) | set(literal_uses) | set(resource_uses):
        if str(prop).startswith(_BUILTIN_NAMESPACES):
            continue
        have = declared.get(prop, set())
        lits, refs = literal_uses.get(prop, 0), resource_uses.get(prop, 0)
        logical = have - {_ANNOTATION}
        if len(logical) == 1:
            kind = next(iter(logical))
        elif len(logical) == 2:
            kind = _DATA if lits > refs else _OBJECT
        elif have:
            kind = _ANNOTATION
        else:
            kind = _DATA if lits > refs else _OBJECT
            undeclared.append(short(str(prop)))
        if len(have) > 1:
            messages.append(f"{short(str(prop))} is declared as {' and '.join(sorted(have))} "
                            f"property; checked as {kind} property")
        for rdf_type, other in _KIND_OF_TYPE.items():
            if other != kind:
                graph.remove((prop, RDF.type, rdf_type))
        graph.add((prop, RDF.type, {_OBJECT: OWL.ObjectProperty, _DATA: OWL.DatatypeProperty,
                                    _ANNOTATION: OWL.AnnotationProperty}[kind]))
        if kind == _ANNOTATION:
            for characteristic in _PROPERTY_TYPES - set(_KIND_OF_TYPE) - {RDF.Property}:
                graph.remove((prop, RDF.type, characteristic))
        wrong = [(s, p, o) for s, p, o in graph.triples((None, prop, None))
                 if (kind == _OBJECT and isinstance(o, Literal))
                 or (kind == _DATA and not isinstance(o, Literal))]
        for triple in wrong:
            graph.remove(triple)
        if wrong:
            value = "literal" if kind == _OBJECT else "resource"
            messages.append(f"{len(wrong)} {value} value(s) of {kind} property "
                            f"{short(str(prop))} left out of the check (e.g. on "
                            f"{short(str(wrong[0][0]))})")
        kinds[prop] = kind
    if undeclared:
        names = sorted(undeclared)
        messages.append(f"{len(names)} undeclared property(ies) declared from their use: "
                        f"{', '.join(names[:8])}" + (" ..." if len(names) > 8 else ""))
    return kinds


def _declare_classes(graph: Graph, kinds: dict[Node, str], messages: list[str]) -> None:
    """Declare classes that are used as types but never declared; drop impossible types."""
    declared = set(graph.subjects(RDF.type, OWL.Class)) | set(graph.subjects(RDF.type, RDFS.Class))
    missing: set[Node] = set()
    bad: list[Triple] = []
    for s, _, o in graph.triples((None, RDF.type, None)):
        if isinstance(o, Literal) or o in kinds:
            bad.append((s, RDF.type, o))
        elif (isinstance(o, URIRef) and o not in declared and o not in _BUILTIN_CLASSES
              and not str(o).startswith(_BUILTIN_NAMESPACES)):
            missing.add(o)
    for triple in bad:
        graph.remove(triple)
    if bad:
        messages.append(f"{len(bad)} rdf:type value(s) that are not classes left out (e.g. "
                        f"{short(str(bad[0][0]))} a {bad[0][2]!s})")
    for cls in missing:
        graph.add((cls, RDF.type, OWL.Class))
    if missing:
        names = sorted(short(str(c)) for c in missing)
        messages.append(f"{len(names)} class(es) used but not declared in the ontology: "
                        f"{', '.join(names[:8])}" + (" ..." if len(names) > 8 else ""))


def _schema_nodes(graph: Graph) -> set[Node]:
    """Classes, properties, restrictions and the like: everything that is not an individual."""
    schema: set[Node] = set()
    for rdf_type in _SCHEMA_TYPES:
        schema.update(graph.subjects(RDF.type, rdf_type))
    for predicate in _SCHEMA_PREDICATES:
        for s, o in graph.subject_objects(predicate):
            schema.add(s)
            if predicate in (RDFS.subClassOf, OWL.equivalentClass, OWL.disjointWith,
                             RDFS.subPropertyOf, OWL.inverseOf, OWL.equivalentProperty,
                             RDFS.domain) and not isinstance(o, Literal):
                schema.add(o)
    return schema


def _bnode_owners(graph: Graph, schema: set[Node]) -> dict[Node, Node]:
    """For each blank node of the map's assertions, the named individual that uses it."""
    owners: dict[Node, Node] = {}
    frontier = [(s, o) for s, _, o in graph if isinstance(o, BNode) and not isinstance(s, BNode)
                and s not in schema]
    while frontier:
        owner, node = frontier.pop()
        if node in owners or node in schema:
            continue
        owners[node] = owner
        frontier.extend((owner, o) for o in graph.objects(node, None) if isinstance(o, BNode))
    return owners


# ---------------------------------------------------------------- explanation
def _explain(prepared: _Prepared, runner: _Runner, messages: list[str]) -> OwlReport:
    """Find the map individuals that make the ontology plus map inconsistent."""
    report = OwlReport(False)
    candidates = [n for n, triples in prepared.modules.items() if triples]
    if not candidates:
        report.messages.append("the ontology is inconsistent without any map individual")
        return report
    try:
        isolated, tbox = _isolate(prepared, runner, candidates)
    except _OutOfCalls:
        report.messages.append("no HermiT calls left to explain the inconsistency")
        return report
    if not tbox.consistent:
        report.messages.append("the ontology (with the map's class and property axioms) is "
                               "inconsistent by itself; no individual is to blame")
        return report
    report.unsatisfiable_classes = prepared.unsat(tbox)
    culprits: list[Node] = list(isolated)
    if isolated:
        report.messages.append(
            f"{len(isolated)} individual(s) contradict the ontology by their own types, "
            f"values or relations (each classified in isolation)")
    remaining = [n for n in candidates if n not in set(culprits)]
    try:
        while True:
            rest = runner.run(prepared.all_triples(without=culprits))
            if rest.consistent:
                report.inferred_types = prepared.inferred(rest, without=culprits)
                report.unsatisfiable_classes = prepared.unsat(rest)
                break
            conflict = _quickxplain(prepared, runner, culprits, remaining)
            if not conflict:
                report.messages.append("the conflict could not be narrowed down to map "
                                       "individuals")
                break
            report.messages.append(
                "minimal conflict among several individuals (found by bisection): "
                + ", ".join(short(prepared.name(str(n))) for n in conflict))
            culprits.extend(conflict)
            remaining = [n for n in remaining if n not in set(conflict)]
    except _OutOfCalls:
        report.messages.append(f"stopped explaining after {runner.max_calls} HermiT calls; "
                               f"further culprits may remain")
    report.inconsistent_individuals = [prepared.name(str(n)) for n in culprits]
    return report


def _isolate(prepared: _Prepared, runner: _Runner,
             candidates: list[Node]) -> tuple[list[Node], _HermitResult]:
    """Classify two proxy classes per individual against the ontology (one HermiT call).

    ``S_i`` is a subclass of the individual's asserted types and of ``d value v``
    for its data values; ``R_i`` has those axioms too and ``p some T_j`` for each
    assertion ``i p j``, ``T_j`` being ``j``'s asserted types. ``i`` is to blame
    when ``S_i`` is unsatisfiable, or when ``R_i`` is and no ``j`` it points to is
    to blame on its own (then the assertion clashes with a domain or range).
    Returns the individuals to blame and HermiT's classification.
    """
    own = {node: URIRef(f"{_PROXY}s{index}") for index, node in enumerate(candidates)}
    related = {node: URIRef(f"{_PROXY}r{index}") for index, node in enumerate(candidates)}
    triples: list[Triple] = list(prepared.background)
    counter = iter(range(10**9))

    def fresh() -> BNode:
        return BNode(f"owlcheck{next(counter)}")

    def types_of(node: Node) -> Node:
        kinds = prepared.types.get(node, [])
        if not kinds:
            return OWL.Thing
        if len(kinds) == 1:
            return kinds[0]
        head, items = fresh(), fresh()
        triples.extend([(head, RDF.type, OWL.Class), (head, OWL.intersectionOf, items)])
        for position, item in enumerate(kinds):
            rest = fresh() if position < len(kinds) - 1 else RDF.nil
            triples.extend([(items, RDF.first, item), (items, RDF.rest, rest)])
            items = rest
        return head

    def restriction(prop: Node, filler_kind: Node, filler: Node) -> BNode:
        node = fresh()
        triples.extend([(node, RDF.type, OWL.Restriction), (node, OWL.onProperty, prop),
                        (node, filler_kind, filler)])
        return node

    for node in candidates:
        triples.extend([(own[node], RDF.type, OWL.Class), (related[node], RDF.type, OWL.Class),
                        (related[node], RDFS.subClassOf, own[node])])
        for kind in prepared.types.get(node, []):
            triples.append((own[node], RDFS.subClassOf, kind))
    for s, p, o in prepared.data_assertions:
        if s in own:
            triples.append((own[s], RDFS.subClassOf, restriction(p, OWL.hasValue, o)))
    targets: dict[Node, set[Node]] = defaultdict(set)
    for s, p, o in prepared.object_assertions:
        if s in related:
            targets[s].add(o)
            triples.append((related[s], RDFS.subClassOf,
                            restriction(p, OWL.someValuesFrom, types_of(o))))
    result = runner.run(triples)
    if not result.consistent:
        return [], result
    unsat = result.unsatisfiable
    alone = {node for node in candidates if str(own[node]) in unsat}
    blamed = [node for node in candidates
              if node in alone or (str(related[node]) in unsat and not targets[node] & alone)]
    return blamed, result


def _quickxplain(prepared: _Prepared, runner: _Runner, excluded: list[Node],
                 candidates: list[Node]) -> list[Node]:
    """A minimal set of individuals whose modules, with the ontology, are inconsistent.

    Junker's QuickXplain over the individuals' modules; the background is the
    ontology (and the map's schema) without the ``excluded`` individuals.
    """
    base = list(prepared.background)

    def inconsistent(nodes: list[Node]) -> bool:
        triples = base + [t for n in nodes for t in prepared.modules[n]]
        return not runner.run(triples).consistent

    def qx(kept: list[Node], changed: bool, pool: list[Node]) -> list[Node]:
        if changed and inconsistent(kept):
            return []
        if len(pool) == 1:
            return list(pool)
        half = len(pool) // 2
        first, second = pool[:half], pool[half:]
        found_second = qx(kept + first, bool(first), second)
        found_first = qx(kept + found_second, bool(found_second), first)
        return found_first + found_second

    if not candidates:
        return []
    return qx([], False, candidates)


# ---------------------------------------------------------------------- HermiT
class _OutOfCalls(Exception):
    """The explanation used up its HermiT calls."""


@dataclass
class _HermitResult:
    consistent: bool
    supers: dict[str, set[str]] = field(default_factory=dict)
    types: dict[str, set[str]] = field(default_factory=dict)
    unsatisfiable: set[str] = field(default_factory=set)

    def closure(self, classes: Iterable[str]) -> set[str]:
        seen: set[str] = set()
        frontier = list(classes)
        while frontier:
            current = frontier.pop()
            if current in seen:
                continue
            seen.add(current)
            frontier.extend(self.supers.get(current, ()))
        return seen


class _Runner:
    """Runs HermiT on lists of triples, counting calls and time."""

    def __init__(self, timeout: float, max_calls: int) -> None:
        self.timeout = timeout
        self.max_calls = max(1, max_calls)
        self.calls = 0
        self.seconds = 0.0
        self.notes: list[str] = []

    def run(self, triples: list[Triple]) -> _HermitResult:
        if self.calls >= self.max_calls:
            raise _OutOfCalls
        self.calls += 1
        started = time.perf_counter()
        try:
            with tempfile.TemporaryDirectory(prefix="homekb-owlcheck-") as folder:
                path = Path(folder) / "check.nt"
                problem = _write_for_hermit(triples, path)
                if problem and not self.notes:
                    self.notes.append(f"owlready2 could not read the graph ({problem}); "
                                      f"HermiT read rdflib's N-Triples instead")
                output = _hermit(path, self.timeout)
        finally:
            self.seconds += time.perf_counter() - started
        return _parse_hermit(output)


def _write_for_hermit(triples: list[Triple], path: Path) -> str | None:
    """Load the triples into a fresh owlready2 World and save them as N-Triples.

    Returns None, or owlready2's complaint when it could not read the graph (the
    file then holds rdflib's N-Triples).
    """
    import owlready2

    graph = Graph()
    graph.add((URIRef(CHECK_ONTOLOGY), RDF.type, OWL.Ontology))
    for triple in triples:
        graph.add(triple)
    data = graph.serialize(format="nt", encoding="utf-8")
    world = owlready2.World()
    try:
        ontology = world.get_ontology(CHECK_ONTOLOGY)
        ontology.load(fileobj=io.BytesIO(data), format="ntriples")
        with open(path, "wb") as stream:
            world.save(stream, format="ntriples")
    except Exception as exc:  # owlready2 rejected the graph: HermiT reads rdflib's N-Triples
        path.write_bytes(data)
        return f"{type(exc).__name__}: {str(exc)[:200]}"
    finally:
        world.close()
    return None


def _hermit(path: Path, timeout: float) -> str:
    """Run HermiT's command line on ``path``; return its output ('' if inconsistent)."""
    import owlready2
    from owlready2.reasoning import _HERMIT_CLASSPATH

    java = shutil.which(owlready2.JAVA_EXE)
    if java is None:
        raise OwlCheckError(f"Java ({owlready2.JAVA_EXE!r}) is not installed; HermiT needs it")
    command = [java, f"-Xmx{JAVA_MEMORY_MB}M", "-cp", _HERMIT_CLASSPATH,
               "org.semanticweb.HermiT.cli.CommandLine", "-c", "-I",
               "--ignoreUnsupportedDatatypes", path.resolve().as_uri()]
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired as exc:
        raise OwlCheckError(f"HermiT did not finish within {timeout:.0f} s") from exc
    if done.returncode == 0:
        return done.stdout
    text = done.stdout + done.stderr
    if "InconsistentOntologyException" in text or "Inconsistent ontology" in text:
        return "INCONSISTENT"
    first = next((line for line in text.splitlines() if "Exception" in line), text.strip()[:300])
    raise OwlCheckError(f"HermiT failed: {first.strip()}")


def _parse_hermit(output: str) -> _HermitResult:
    """Read HermiT's functional-syntax taxonomy and realisation output."""
    if output == "INCONSISTENT":
        return _HermitResult(False)
    result = _HermitResult(True)
    nothing = str(OWL.Nothing)
    for relation, iris in _HERMIT_LINE.findall(output):
        names = re.findall(r"<([^>]*)>", iris)
        if relation == "SubClassOf" and len(names) == 2:
            result.supers.setdefault(names[0], set()).add(names[1])
        elif relation == "EquivalentClasses":
            if nothing in names:
                result.unsatisfiable.update(n for n in names if n != nothing)
            else:
                for name in names:
                    result.supers.setdefault(name, set()).update(n for n in names if n != name)
        elif relation in ("Type", "ClassAssertion") and len(names) == 2:
            result.types.setdefault(names[0], set()).add(names[1])
    return result
