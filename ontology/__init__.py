"""homekb's OWL TBox files and a tiny loader for them.

``knowrob-home.ttl`` defines, under KnowRob's IRIs, the KnowRob vocabulary homekb
uses (classes, properties, the spatial property hierarchy, storage axioms), so that
real KnowRob maps load unchanged: it declares every class and property the maps in
``../shared/data`` use. ``homekb.ttl`` holds homekb's own additions in its
namespace: the umbrella classes ``homekb:EverydayObject`` and ``homekb:Furnishing``
with their disjointness axioms, rooms, furniture and object classes KnowRob lacks,
storage restrictions for them, refinements of KnowRob's taxonomy, and the
annotations used for language grounding and search priors (``skos:altLabel``,
``homekb:typicalDepth``/``Width``/``Height``, ``homekb:mayLieDown``, the five
``homekb:purpose*`` memberships, ``homekb:roomPurpose``). It refers only to terms
KnowRob's own ``knowrob.owl`` defines, so it holds on top of that file too.

Both are Turtle because it is the OWL syntax a person can read and review;
:func:`load_ontology` returns them as one rdflib graph.

>>> from homekb.kb.namespaces import HOMEKB, KNOWROB
>>> from rdflib import RDFS
>>> graph = load_ontology()
>>> (KNOWROB.Cup, RDFS.subClassOf, KNOWROB.DrinkingVessel) in graph
True
>>> str(graph.value(KNOWROB.Cup, HOMEKB.typicalHeight))
'0.09'
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

from rdflib import Graph

ONTOLOGY_DIR = Path(__file__).resolve().parent
KNOWROB_TERMS = ONTOLOGY_DIR / "knowrob-home.ttl"
HOMEKB_TERMS = ONTOLOGY_DIR / "homekb.ttl"


@lru_cache(maxsize=8)
def _parse(path: str, mtime: float, fmt: str) -> tuple:
    graph = Graph()
    graph.parse(path, format=fmt)
    return tuple(graph)


def _format_of(path: Path) -> str:
    return {".ttl": "turtle", ".nt": "nt", ".n3": "n3"}.get(path.suffix.lower(), "xml")


def load_ontology(knowrob_owl: str | Path | None = None) -> Graph:
    """homekb's ontology as one graph.

    With ``knowrob_owl``, that KnowRob OWL file provides KnowRob's vocabulary in
    place of ``knowrob-home.ttl``; homekb's additions are loaded either way.
    A missing or malformed file raises :class:`homekb.kb.errors.InputError`.
    """
    from homekb.kb.errors import InputError

    sources = [Path(knowrob_owl) if knowrob_owl else KNOWROB_TERMS, HOMEKB_TERMS]
    graph = Graph()
    for source in sources:
        if not source.is_file():
            raise InputError("no such file", source=str(source))
        try:
            triples = _parse(str(source), source.stat().st_mtime, _format_of(source))
        except Exception as exc:  # rdflib's parsers raise many types
            raise InputError(f"cannot parse ontology: {exc}", source=str(source)) from exc
        for triple in triples:
            graph.add(triple)
    return graph
