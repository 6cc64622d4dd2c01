"""SPARQL 1.1 queries over the knowledge base (rdflib), with homekb's prefixes predefined.

The default graph is the union of the ontology, the map and the derived facts, so
computed relations answer like asserted ones; ``GRAPH <http://homekb.org/graph/map>``
restricts a pattern to one of them. Values from users are passed as bindings,
never pasted into the query text.

>>> from homekb.kb.store import KnowledgeBase
>>> from homekb.kb.namespaces import KNOWROB
>>> from rdflib import RDF
>>> kb = KnowledgeBase(ontology=False)
>>> _ = kb.tell(KNOWROB.Cup1, RDF.type, KNOWROB.Cup)
>>> [str(row.t) for row in select(kb, "SELECT ?t WHERE { ?x a ?t }", {"x": KNOWROB.Cup1})]
['http://knowrob.org/kb/knowrob.owl#Cup']
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from functools import lru_cache
from typing import Any

from rdflib.plugins.sparql import prepareQuery
from rdflib.plugins.sparql.sparql import Query
from rdflib.query import Result
from rdflib.term import Node

from homekb.kb.errors import QueryError
from homekb.kb.namespaces import PREFIXES
from homekb.kb.store import KnowledgeBase


def run(kb: KnowledgeBase, text: str, bindings: Mapping[str, Node] | None = None) -> Result:
    """Run a SPARQL query (SELECT, ASK, CONSTRUCT or DESCRIBE) and return rdflib's result.

    A syntax error raises :class:`QueryError` naming the line and column.
    """
    if not text or not text.strip():
        raise QueryError("empty SPARQL query")
    kb.refresh()
    from homekb.kb.directional import materialize, mentions_directional

    if mentions_directional(text) or any(mentions_directional(str(v))
                                         for v in (bindings or {}).values()):
        materialize(kb)
    try:
        return kb.dataset.query(_prepared(text), initBindings=dict(bindings or {}))
    except Exception as exc:  # pyparsing and rdflib raise several types
        line = getattr(exc, "lineno", None)
        column = getattr(exc, "col", None)
        message = getattr(exc, "msg", None) or str(exc).splitlines()[0]
        raise QueryError(f"SPARQL error: {message}", source="query", line=line,
                         column=column) from exc


@lru_cache(maxsize=512)
def _prepared(text: str) -> Query:
    """A query parsed once: homekb asks its own queries again and again with new bindings,
    and parsing (pyparsing) took about 20 ms a time, more than answering."""
    return prepareQuery(text, initNs=PREFIXES)


def select(kb: KnowledgeBase, text: str, bindings: Mapping[str, Node] | None = None) -> list:
    """Rows of a SELECT query, each an rdflib ``ResultRow`` (attribute access by name)."""
    return list(run(kb, text, bindings))


def to_json(result: Result) -> dict[str, Any]:
    """The SPARQL 1.1 Query Results JSON format of a SELECT or ASK result."""
    if result.type in ("SELECT", "ASK"):
        return json.loads(result.serialize(format="json"))
    raise QueryError(f"{result.type} queries give a graph, not a result table; "
                     "use SELECT or ASK with --json")


def graph_text(result: Result, fmt: str = "turtle") -> str:
    """A CONSTRUCT or DESCRIBE result serialised as RDF text."""
    data = result.serialize(format=fmt)
    return data.decode() if isinstance(data, bytes) else str(data)
