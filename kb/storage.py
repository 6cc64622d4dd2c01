"""Storage places: which places an object belongs in, as KnowRob defines it.

A place St is a storage place for an object (or class) Obj because of a class
Reason when some class of St carries the restriction
``typePrimaryFunction-StoragePlaceFor some Reason`` (Reason may be a union, whose
members then each count) and Obj is an individual, or a subclass, of Reason.
The rule is one SPARQL query over the KB, with values passed as bindings; the
Prolog predicates ``storagePlaceFor/2`` and ``storagePlaceForBecause/3`` implement
the same rule over the mirror, and the tests check that both agree.

>>> from homekb.kb.store import KnowledgeBase
>>> from homekb.kb.namespaces import KNOWROB
>>> from rdflib import RDF
>>> kb = KnowledgeBase()
>>> _ = kb.tell(KNOWROB.Dishwasher1, RDF.type, KNOWROB.Dishwasher)
>>> _ = kb.tell(KNOWROB.Cup1, RDF.type, KNOWROB.Cup)
>>> [str(r).split('#')[1] for r in storage_reasons(kb, KNOWROB.Dishwasher1, KNOWROB.Cup1)]
['FoodVessel']
"""

from __future__ import annotations

from rdflib import OWL, RDF, RDFS, URIRef

from homekb.kb import sparql
from homekb.kb.namespaces import HOMEKB, KNOWROB
from homekb.kb.store import KnowledgeBase

STORAGE_PROPERTY = KNOWROB["typePrimaryFunction-StoragePlaceFor"]

# ?placeClass carries a storage restriction whose filler (or a union member of it) is
# ?reason, a class that ?object is an individual or a subclass of.
_RESTRICTION = """
  ?placeClass rdfs:subClassOf ?restriction .
  ?restriction owl:onProperty knowrob:typePrimaryFunction-StoragePlaceFor ;
               owl:someValuesFrom ?filler .
  ?filler (owl:unionOf/rdf:rest*/rdf:first)? ?reason .
  FILTER(isIRI(?reason))
  { ?object a/rdfs:subClassOf* ?reason } UNION { ?object rdfs:subClassOf* ?reason }
"""

#: The storage rule over individuals, public so that users can run or adapt it.
STORAGE_RULE_SPARQL = ("SELECT DISTINCT ?place ?reason WHERE {\n"
                       "  ?place a/rdfs:subClassOf* ?placeClass ." + _RESTRICTION + "}")

_STORAGE_CLASSES_SPARQL = ("SELECT DISTINCT ?placeClass ?reason WHERE {" + _RESTRICTION
                           + "  FILTER(isIRI(?placeClass))\n}")


# The same rule for any place property, the property passed as a binding (?property).
_PLACE_CLASSES_SPARQL = _STORAGE_CLASSES_SPARQL.replace(
    "knowrob:typePrimaryFunction-StoragePlaceFor", "?property")
_PLACE_RULE_SPARQL = STORAGE_RULE_SPARQL.replace(
    "knowrob:typePrimaryFunction-StoragePlaceFor", "?property")

#: Where things of a kind are kept while in use (a pillow on the bed).
USUAL_PLACE_PROPERTY = HOMEKB.usualPlaceFor
#: Where things of a kind go when dirty (a used cup into the dishwasher).
DIRTY_PLACE_PROPERTY = HOMEKB.placeWhenDirtyFor


def storage_reasons(kb: KnowledgeBase, place: URIRef, obj: URIRef) -> list[URIRef]:
    """The classes because of which ``place`` is a storage place for ``obj``.

    ``obj`` may be an individual or a class; the answer is empty when ``place``
    is no storage place for it.
    """
    rows = sparql.select(kb, STORAGE_RULE_SPARQL, {"place": place, "object": obj})
    return sorted({row.reason for row in rows}, key=str)


def storage_places(kb: KnowledgeBase, obj: URIRef) -> list[tuple[URIRef, URIRef]]:
    """Every individual that is a storage place for ``obj``, with the reason: (place, class)."""
    return _pairs(sparql.select(kb, STORAGE_RULE_SPARQL, {"object": obj}), "place")


def storage_classes_for(kb: KnowledgeBase, obj: URIRef) -> list[tuple[URIRef, URIRef]]:
    """Classes of storage place that ``obj`` belongs in, with the reason: (class, reason).

    Unlike :func:`storage_places` this does not need the map to have such a place.
    """
    return _pairs(sparql.select(kb, _STORAGE_CLASSES_SPARQL, {"object": obj}), "placeClass")


def place_classes_for(kb: KnowledgeBase, obj: URIRef, prop: URIRef
                      ) -> list[tuple[URIRef, URIRef]]:
    """Classes of place that carry a ``prop some Reason`` restriction with ``obj`` a
    Reason, by the storage rule: (class, reason). ``prop`` is
    :data:`USUAL_PLACE_PROPERTY` (where a thing is kept in use: a pillow on a bed, a
    toothbrush by the bathroom sink) or :data:`DIRTY_PLACE_PROPERTY` (where it goes
    dirty: the laundry basket, the dishwasher). Neither is where a thing is put away, so
    "put away" and the Prolog storage predicates do not use them."""
    return _pairs(sparql.select(kb, _PLACE_CLASSES_SPARQL, {"object": obj, "property": prop}),
                  "placeClass")


def usual_place_classes_for(kb: KnowledgeBase, obj: URIRef) -> list[tuple[URIRef, URIRef]]:
    """Classes of place where ``obj`` is usually kept while in use: (class, reason)."""
    return place_classes_for(kb, obj, USUAL_PLACE_PROPERTY)


def usual_places(kb: KnowledgeBase, obj: URIRef) -> list[tuple[URIRef, URIRef]]:
    """Every individual that is a usual place for ``obj``, with the reason: (place, class)."""
    return _pairs(sparql.select(kb, _PLACE_RULE_SPARQL, {"object": obj,
                                                         "property": USUAL_PLACE_PROPERTY}),
                  "place")


def places_when_dirty(kb: KnowledgeBase, obj: URIRef) -> list[tuple[URIRef, URIRef]]:
    """Every individual that is a place for ``obj`` when dirty (the dishwasher for a
    cup), with the reason: (place, class)."""
    return _pairs(sparql.select(kb, _PLACE_RULE_SPARQL, {"object": obj,
                                                         "property": DIRTY_PLACE_PROPERTY}),
                  "place")


def _pairs(rows: list, place: str) -> list[tuple[URIRef, URIRef]]:
    """The distinct (place, reason) of a rule's rows, sorted; places that are IRIs."""
    return sorted({(row[place], row.reason) for row in rows if isinstance(row[place], URIRef)},
                  key=lambda pair: (str(pair[0]), str(pair[1])))


def is_class(kb: KnowledgeBase, term: URIRef) -> bool:
    """Whether ``term`` is declared as a class in the KB."""
    return ((term, RDF.type, OWL.Class) in kb.dataset
            or (term, RDF.type, RDFS.Class) in kb.dataset
            or (term, RDFS.subClassOf, None) in kb.dataset)
