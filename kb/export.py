"""Export a loaded KB to Turtle, RDF/XML (OWL), N-Triples or TriG, atomically.

By default the export holds what a map file should hold: the **map** graph (what
was loaded and told) and the **derived** graph (computed relations), merged into
one graph. The ontology is left out because it is homekb's (or the
``--knowrob-owl`` file) and not part of the home; ``with_ontology=True`` adds
it, and ``graphs=`` picks any set of named graphs. TriG keeps the named graphs
apart (that is what :meth:`KnowledgeBase.save` writes); the other formats merge
them. ``knowrob_header=IRI`` adds an ``owl:Ontology`` node importing
``package://knowrob_common/owl/knowrob.owl``, so that classic KnowRob loads an
RDF/XML export as a map.

The file is written to a temporary file in the target folder and renamed over
the target, so a crash never leaves half a file.

>>> import tempfile, pathlib
>>> from homekb.kb.maps import open_kb
>>> kb = open_kb(["demo"])
>>> target = pathlib.Path(tempfile.mkdtemp()) / "demo.ttl"
>>> export(kb, target, "turtle").name
'demo.ttl'
"""

from __future__ import annotations

import io
import os
import tempfile
from collections.abc import Iterable
from pathlib import Path
from typing import TYPE_CHECKING, Any

from rdflib import OWL, RDF, Dataset, Graph, Literal, URIRef
from rdflib.plugins.serializers.trig import TrigSerializer
from rdflib.plugins.serializers.turtle import TurtleSerializer
from rdflib.term import Node

from homekb.kb.errors import InputError
from homekb.kb.namespaces import (
    DERIVED_GRAPH,
    KNOWROB_IMPORT,
    MAP_GRAPH,
    ONTOLOGY_GRAPH,
    PREFIXES,
)

if TYPE_CHECKING:
    from homekb.kb.store import KnowledgeBase

#: Accepted format names and the rdflib serializer each maps to.
FORMATS: dict[str, str] = {"turtle": "turtle", "ttl": "turtle", "xml": "xml",
                           "rdfxml": "xml", "rdf/xml": "xml", "owl": "xml", "nt": "nt",
                           "ntriples": "nt", "trig": "trig"}
DEFAULT_GRAPHS: tuple[URIRef, ...] = (MAP_GRAPH, DERIVED_GRAPH)


class _ExactLiterals:
    """Write a number literal in its short Turtle form only when that keeps its lexical form.

    rdflib's Turtle and TriG writers print every ``xsd:double`` as ``%e`` (seven
    significant digits: ``0.57500005`` becomes ``5.75e-01``), which changes the
    literal; such literals are written in full (``"0.57500005"^^xsd:double``).
    """

    def label(self, node: Node, position: int) -> str:
        if isinstance(node, Literal) and node.datatype is not None:
            plain = node._literal_n3(use_plain=True)
            if not plain.startswith('"') and plain != str(node):
                return node._literal_n3(
                    use_plain=False,
                    qname_callback=lambda dt: self.get_pname(dt, False),  # type: ignore[attr-defined]
                )
        return super().label(node, position)  # type: ignore[misc]


class ExactTurtleSerializer(_ExactLiterals, TurtleSerializer):
    """rdflib's Turtle writer, with literals written so that they re-parse identical."""


class ExactTrigSerializer(_ExactLiterals, TrigSerializer):
    """rdflib's TriG writer, with literals written so that they re-parse identical."""


def exact_serialize(graph: Graph, fmt: str) -> str:
    """Serialize ``graph`` (a Dataset for ``trig``) so that every literal re-parses identical."""
    writer: Any
    if fmt == "turtle":
        writer = ExactTurtleSerializer(graph)
    elif fmt == "trig":
        writer = ExactTrigSerializer(graph)
    else:
        return graph.serialize(format=fmt)
    buffer = io.BytesIO()
    writer.serialize(buffer, encoding="utf-8")
    return buffer.getvalue().decode("utf-8")


def export_graphs(graphs: Iterable[URIRef] | None = None,
                  with_ontology: bool = False) -> tuple[URIRef, ...]:
    """The named graphs an export with these options contains."""
    chosen = tuple(graphs) if graphs is not None else DEFAULT_GRAPHS
    if with_ontology and ONTOLOGY_GRAPH not in chosen:
        chosen = (ONTOLOGY_GRAPH, *chosen)
    return chosen


def export_graph(kb: KnowledgeBase, graphs: Iterable[URIRef] | None = None,
                 with_ontology: bool = False, knowrob_header: str | None = None) -> Graph:
    """The merged graph an export writes (everything but TriG), as an rdflib Graph."""
    merged = Graph()
    for prefix, namespace in PREFIXES.items():
        merged.bind(prefix, namespace)
    for name in export_graphs(graphs, with_ontology):
        for triple in kb.graph(name):
            merged.add(triple)
    if knowrob_header:
        header = URIRef(knowrob_header)
        merged.add((header, RDF.type, OWL.Ontology))
        merged.add((header, OWL.imports, URIRef(KNOWROB_IMPORT)))
    return merged


def serialize(kb: KnowledgeBase, fmt: str = "turtle", graphs: Iterable[URIRef] | None = None,
              with_ontology: bool = False, knowrob_header: str | None = None) -> str:
    """The export as text (see :func:`export`)."""
    rdflib_format = _format(fmt)
    chosen = export_graphs(graphs, with_ontology)
    try:
        if rdflib_format == "trig":
            dataset = Dataset()
            for prefix, namespace in PREFIXES.items():
                dataset.bind(prefix, namespace)
            for name in chosen:
                target = dataset.graph(name)
                for triple in kb.graph(name):
                    target.add(triple)
            return exact_serialize(dataset, "trig")
        graph = export_graph(kb, chosen, False, knowrob_header)
        return exact_serialize(graph, rdflib_format)
    except Exception as exc:  # rdflib's serializers raise several types
        raise InputError(f"cannot write {fmt}: {exc}") from exc


def export(kb: KnowledgeBase, path: str | Path, fmt: str = "turtle",
           graphs: Iterable[URIRef] | None = None, with_ontology: bool = False,
           knowrob_header: str | None = None) -> Path:
    """Write the KB's map and derived graphs (by default) to ``path`` in ``fmt``, atomically.

    ``fmt`` is one of ``turtle``/``ttl``, ``xml``/``rdfxml``/``owl``, ``nt``, ``trig``.
    Returns the path written.
    """
    text = serialize(kb, fmt, graphs, with_ontology, knowrob_header)
    return atomic_write(path, text)


def atomic_write(path: str | Path, text: str) -> Path:
    """Write ``text`` to a temporary file beside ``path``, then rename it over ``path``,
    so that a crash never leaves half a file behind."""
    target = Path(path)
    if not target.parent.is_dir():
        raise InputError("no such folder", source=str(target.parent))
    handle, temp_name = tempfile.mkstemp(prefix=f".{target.name}.", dir=target.parent)
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as stream:
            stream.write(text)
            stream.flush()
            os.fsync(stream.fileno())
        os.replace(temp_name, target)
    except BaseException:
        Path(temp_name).unlink(missing_ok=True)
        raise
    return target


def _format(fmt: str) -> str:
    key = fmt.lower()
    if key not in FORMATS:
        raise InputError(f"unknown export format {fmt!r}; use one of "
                         f"{', '.join(sorted(set(FORMATS)))}")
    return FORMATS[key]


__all__ = ["DEFAULT_GRAPHS", "FORMATS", "ExactTrigSerializer", "ExactTurtleSerializer",
           "exact_serialize", "export", "export_graph", "export_graphs", "serialize"]
