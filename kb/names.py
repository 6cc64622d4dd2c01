"""Resolving names people type (``Cup67``, ``knowrob:Cup67``, a full IRI) to KB terms.

An unknown name raises :class:`UnknownTermError` listing the closest known names.
"""

from __future__ import annotations

import difflib

from rdflib import RDF, URIRef

from homekb.kb.errors import UnknownTermError
from homekb.kb.namespaces import PREFIXES, local_name
from homekb.kb.store import KnowledgeBase


def individuals(kb: KnowledgeBase) -> list[URIRef]:
    """The named individuals of the map graph (anything typed there)."""
    return sorted({s for s in kb.map.subjects(RDF.type, None) if isinstance(s, URIRef)}, key=str)


def resolve(kb: KnowledgeBase, name: str, kind: str = "object") -> URIRef:
    """The map individual called ``name`` (local name, ``prefix:local`` or full IRI)."""
    text = name.strip()
    candidates = individuals(kb)
    if text.startswith(("http://", "https://", "urn:")):
        iri = URIRef(text)
        if iri in set(candidates):
            return iri
    elif ":" in text and text.split(":", 1)[0] in PREFIXES:
        prefix, local = text.split(":", 1)
        iri = PREFIXES[prefix][local]
        if iri in set(candidates):
            return iri
        text = local
    by_local: dict[str, list[URIRef]] = {}
    for iri in candidates:
        by_local.setdefault(local_name(str(iri)), []).append(iri)
    if text in by_local and len(by_local[text]) == 1:
        return by_local[text][0]
    folded = {k.lower(): v for k, v in by_local.items()}
    if text.lower() in folded and len(folded[text.lower()]) == 1:
        return folded[text.lower()][0]
    if text in by_local:
        raise UnknownTermError(text, [str(i) for i in by_local[text]], kind=f"ambiguous {kind}")
    close = difflib.get_close_matches(text, list(by_local), n=5, cutoff=0.6)
    raise UnknownTermError(name, close, kind=kind)
