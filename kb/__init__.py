"""The homekb knowledge base: one RDF dataset, its write API, map import/export and queries."""

from homekb.kb.errors import HomekbError
from homekb.kb.store import KnowledgeBase

__all__ = ["HomekbError", "KnowledgeBase"]
