"""IRIs and prefixes shared by every part of homekb.

KnowRob's own vocabulary keeps KnowRob's namespace so that real KnowRob maps load
unchanged; homekb's additions live in ``HOMEKB``. Named graphs of the dataset are
IRIs under ``GRAPH``.
"""

from __future__ import annotations

from rdflib import OWL, RDF, RDFS, XSD, Namespace, URIRef
from rdflib.namespace import SKOS

KNOWROB = Namespace("http://knowrob.org/kb/knowrob.owl#")
HOMEKB = Namespace("http://homekb.org/ontology#")
GRAPH = Namespace("http://homekb.org/graph/")

ONTOLOGY_GRAPH: URIRef = GRAPH.ontology
MAP_GRAPH: URIRef = GRAPH.map
DERIVED_GRAPH: URIRef = GRAPH.derived
#: Where a saved KB keeps a person's placement preferences (:mod:`homekb.kb.preferences`).
PREFERENCES_GRAPH: URIRef = GRAPH.preferences

PREFIXES: dict[str, Namespace] = {
    "knowrob": KNOWROB,
    "homekb": HOMEKB,
    "rdf": Namespace(str(RDF)),
    "rdfs": Namespace(str(RDFS)),
    "owl": Namespace(str(OWL)),
    "xsd": Namespace(str(XSD)),
    "skos": Namespace(str(SKOS)),
}

#: The KnowRob URL by which maps import KnowRob's upper ontology.
KNOWROB_IMPORT = "package://knowrob_common/owl/knowrob.owl"

#: Row-major names of a RotationMatrix3D's entries, m00 .. m33.
MATRIX_PROPERTIES: tuple[URIRef, ...] = tuple(
    KNOWROB[f"m{row}{col}"] for row in range(4) for col in range(4)
)


def expand(name: str) -> URIRef:
    """Turn ``prefix:local`` or a full IRI into a URIRef; a bare name is a KnowRob term.

    >>> str(expand("knowrob:Cup"))
    'http://knowrob.org/kb/knowrob.owl#Cup'
    """
    if name.startswith(("http://", "https://", "urn:", "file:", "package:")):
        return URIRef(name)
    if ":" in name:
        prefix, local = name.split(":", 1)
        if prefix in PREFIXES:
            return PREFIXES[prefix][local]
        from homekb.kb.errors import UnknownTermError

        raise UnknownTermError(prefix, sorted(PREFIXES), kind="prefix")
    return KNOWROB[name]


def short(iri: str) -> str:
    """The shortest readable form of an IRI: ``knowrob:Cup67`` or the IRI itself."""
    for prefix, ns in PREFIXES.items():
        if iri.startswith(str(ns)):
            return f"{prefix}:{iri[len(str(ns)):]}"
    return iri


def local_name(iri: str) -> str:
    """The part of an IRI after its last ``#`` or ``/``."""
    for sep in ("#", "/"):
        if sep in iri:
            iri = iri.rsplit(sep, 1)[1]
    return iri
