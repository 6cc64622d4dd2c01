"""A summary of what a knowledge base holds, for ``homekb info``."""

from __future__ import annotations

from typing import Any

from rdflib import OWL, RDF, RDFS, URIRef

from homekb.kb.namespaces import KNOWROB
from homekb.kb.store import KnowledgeBase

_SCHEMA_TYPES = {OWL.Class, RDFS.Class, OWL.ObjectProperty, OWL.DatatypeProperty,
                 OWL.AnnotationProperty, OWL.TransitiveProperty, OWL.SymmetricProperty,
                 OWL.FunctionalProperty, OWL.InverseFunctionalProperty, RDF.Property,
                 OWL.Ontology, OWL.Restriction, OWL.AllDisjointClasses, RDFS.Datatype}


def summarize(kb: KnowledgeBase) -> dict[str, Any]:
    """Counts of classes, individuals and triples, and each map's root objects.

    Classes are the named ``owl:Class``/``rdfs:Class`` resources; individuals are
    the named resources of the map graph with a type that is not a schema type.
    """
    from homekb.kb.maps import map_root_objects

    kb.refresh()
    classes = {c for t in (OWL.Class, RDFS.Class) for c in kb.dataset.subjects(RDF.type, t)
               if isinstance(c, URIRef)}
    individuals = {s for s, _, t in kb.map.triples((None, RDF.type, None))
                   if isinstance(s, URIRef) and t not in _SCHEMA_TYPES}
    maps = sorted({str(m) for m in kb.map.subjects(RDF.type, KNOWROB.SemanticEnvironmentMap)})
    return {
        "sources": list(kb.sources),
        "classes": len(classes),
        "individuals": len(individuals),
        "triples": {"ontology": len(kb.ontology), "map": len(kb.map),
                    "derived": len(kb.derived), "total": len(kb)},
        "maps": [{"map": m, "root_objects": sorted(str(r) for r in
                                                   map_root_objects(kb, URIRef(m)))}
                 for m in maps],
        "warnings": list(kb.warnings),
    }
