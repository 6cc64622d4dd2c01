"""Placement verification: is each object where it belongs? (``homekb verify``)

For an object: where it is (its computed in/on relations), where it belongs (the
storage places for it, with the reason class), and a verdict:

* ``correct``: it is in a storage place for it (or on one that is an open surface,
  such as a shelf; also when it is in a part of such a place), or, unless a
  person's preference covers it, on a usual place for it (a pillow on a bed);
* ``misplaced``: a storage rule covers it, but it is in none of its storage places;
  then the suggestions are storage places of the map that it fits into, nearest
  first;
* ``no-rule``: no storage axiom covers its class.

An object no storage axiom covers, or whose storage places the home lacks (a remote
control with no TV stand), is judged where it is by the placement priors instead.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from rdflib import RDF, URIRef

from homekb.kb.computables import IN, ON, SpatialRelations, relations_of, subclasses
from homekb.kb.fit import fits, object_size
from homekb.kb.namespaces import HOMEKB, KNOWROB, local_name
from homekb.kb.preferences import (
    preferred_or_storage_classes,
    preferred_or_storage_places,
    preferred_storage,
)
from homekb.kb.storage import usual_places
from homekb.kb.store import KnowledgeBase

CORRECT, MISPLACED, NO_RULE = "correct", "misplaced", "no-rule"


@dataclass
class Verdict:
    """The verification of one object."""

    object: str
    types: list[str]
    located: list[dict] = field(default_factory=list)
    belongs: list[dict] = field(default_factory=list)
    verdict: str = NO_RULE
    suggestions: list[dict] = field(default_factory=list)
    message: str = ""
    evidence: dict | None = None
    #: The rule of the person's preferences that says where it belongs, when one does.
    preference: str | None = None


def wholes(kb: KnowledgeBase, part: URIRef) -> list[URIRef]:
    """What ``part`` is a part of, transitively (a drawer's cupboard)."""
    known = kb.derived_cache("wholes")  # kept until the KB changes
    if part not in known:
        known[part] = _find_wholes(kb, part)
    return list(known[part])


def placed_at(kb: KnowledgeBase, obj: URIRef) -> set[URIRef]:
    """The places ``obj`` is in, or on an open surface of, with the wholes they are part
    of (a cup in a drawer is also in the drawer's cupboard); derived relations must be
    fresh."""
    relations = relations_of(kb)
    where: set[URIRef] = set()
    for container in kb.derived.objects(obj, IN):
        where.add(container)  # type: ignore[arg-type]
        where.update(wholes(kb, container))  # type: ignore[arg-type]
    for support in kb.derived.objects(obj, ON):
        if not relations.is_container(support):  # type: ignore[arg-type]
            where.add(support)  # type: ignore[arg-type]
            where.update(wholes(kb, support))  # type: ignore[arg-type]
    return where


def usual_places_unless_preferred(kb: KnowledgeBase, obj: URIRef) -> set[URIRef]:
    """The usual places of ``obj``'s kind (a pillow's bed), unless a person's preference
    says where it goes: being there is not being misplaced."""
    if preferred_storage(kb, obj) is not None:
        return set()
    return {place for place, _ in usual_places(kb, obj)}


def _find_wholes(kb: KnowledgeBase, part: URIRef) -> list[URIRef]:
    found: list[URIRef] = []
    frontier = [part]
    while frontier:
        current = frontier.pop()
        for whole in kb.dataset.subjects(KNOWROB.properPhysicalParts, current):
            if isinstance(whole, URIRef) and whole not in found:
                found.append(whole)
                frontier.append(whole)
    return found


def movable_objects(kb: KnowledgeBase) -> list[URIRef]:
    """The objects verification looks at by default: every individual of an everyday
    object class (``homekb:EverydayObject`` and its subclasses) that has a size and a
    pose and is not a part of something."""
    relations = relations_of(kb)
    relations.refresh()
    known = kb.derived_cache("movable objects")
    if "all" not in known:  # kept until the KB changes
        known["all"] = _find_movable(kb, relations)
    return list(known["all"])


def _find_movable(kb: KnowledgeBase, relations: SpatialRelations) -> list[URIRef]:
    everyday = subclasses(kb, [HOMEKB.EverydayObject])
    parts = set(kb.dataset.objects(None, KNOWROB.properPhysicalParts))
    return [obj for obj in relations.objects() if obj not in parts
            and any(t in everyday for t in kb.dataset.objects(obj, RDF.type))]


def _a(kinds: str) -> str:
    return "an" if kinds[:1].lower() in tuple("aeiou") else "a"


def _usual_kinds(kb: KnowledgeBase, obj: URIRef) -> str:
    """The classes of the object's usual places ("KeyHook"), named for a sentence."""
    from homekb.kb.storage import usual_place_classes_for

    return ", ".join(sorted({local_name(str(place)) for t in kb.dataset.objects(obj, RDF.type)
                             if isinstance(t, URIRef)
                             for place, _ in usual_place_classes_for(kb, t)}))


def _at_usual_place(verdict: Verdict, name: str, place: URIRef) -> Verdict:
    verdict.verdict = CORRECT
    verdict.message = f"{name} is at its usual place {local_name(str(place))}"
    return verdict


def _judge_by_priors(kb: KnowledgeBase, obj: URIRef, verdict: Verdict,
                     places: list[URIRef], lacking: str | None = None,
                     usually: str | None = None) -> Verdict:
    """No storage axiom covers the object (or the home has none of its storage places,
    ``lacking``: "a TVStand"; or none of its usual places, ``usually``: "a KeyHook"):
    judge where it is by the placement priors (co-occurrence, room and Housekeep train
    priors; :mod:`homekb.kb.placement_priors`). ``correct`` stays correct;
    ``misplaced`` and ``implausible`` count as misplaced."""
    name = local_name(str(obj))
    why = (f"{name} belongs in {lacking}, and this home has none" if lacking
           else f"{name} is usually on or in {usually}, and this home has none; no "
                f"storage rule covers it" if usually
           else f"no storage rule covers {name}")
    if not places:
        verdict.verdict = MISPLACED if lacking else NO_RULE
        verdict.message = f"{why}, and it is in or on nothing known"
        return verdict
    from homekb.kb.placement_priors import judge_place

    judgement = judge_place(kb, obj, places[0])
    verdict.evidence = judgement.to_dict()
    verdict.verdict = CORRECT if judgement.verdict == "correct" else MISPLACED
    verdict.message = (f"{why}; by the placement priors it is "
                       f"{judgement.verdict} on or in {local_name(str(places[0]))} "
                       f"(score {judgement.score:.2f})")
    return verdict


def _distance(kb: KnowledgeBase, a: URIRef, b: URIRef) -> float:
    pa, pb = kb.pose(a), kb.pose(b)
    if pa is None or pb is None:
        return float("inf")
    return float(np.linalg.norm(pa[:3, 3] - pb[:3, 3]))


def verify(kb: KnowledgeBase, obj: URIRef) -> Verdict:
    """Verify one object's placement against the storage knowledge."""
    relations = relations_of(kb)
    relations.refresh()
    types = sorted(str(t) for t in kb.dataset.objects(obj, RDF.type))
    verdict = Verdict(str(obj), types)
    containers = sorted(kb.derived.objects(obj, IN), key=str)
    supports = sorted(kb.derived.objects(obj, ON), key=str)
    verdict.located = ([{"relation": "in", "place": str(c)} for c in containers]
                       + [{"relation": "on", "place": str(s)} for s in supports])
    # a person's preference is more specific than the ontology's storage axioms
    preferred = preferred_storage(kb, obj)
    places = preferred_or_storage_places(kb, obj)
    classes = preferred_or_storage_classes(kb, obj)
    if preferred is not None:
        verdict.preference = preferred.placement.rule
    verdict.belongs = [{"place": str(p), "reason": str(r)} for p, r in places]
    where = placed_at(kb, obj)
    name = local_name(str(obj))
    # where a kind of thing is kept in use (a pillow on the bed) is not misplaced
    usual = sorted(where & usual_places_unless_preferred(kb, obj), key=str)
    if preferred is None and not classes:
        if usual:
            return _at_usual_place(verdict, name, usual[0])
        kinds = _usual_kinds(kb, obj)
        if kinds:
            # keys with no key hook in the home: where they are may still be good
            return _judge_by_priors(kb, obj, verdict, containers + supports,
                                    usually=f"{_a(kinds)} {kinds}")
        return _judge_by_priors(kb, obj, verdict, containers + supports)
    allowed = {p for p, _ in places}
    good = sorted(where & allowed, key=str)
    rule = f" (by your preferences: {preferred.placement.rule})" if preferred else ""
    if good:
        verdict.verdict = CORRECT
        verdict.message = f"{name} is in its storage place {local_name(str(good[0]))}{rule}"
        return verdict
    if usual:
        return _at_usual_place(verdict, name, usual[0])
    kinds = (preferred.placement.receptacle if preferred is not None
             else ", ".join(sorted({local_name(str(c)) for c, _ in classes})))
    an = _a(kinds)
    if preferred is None and not places:
        # a remote with no TV stand in the home: where it is may still be a good place
        return _judge_by_priors(kb, obj, verdict, containers + supports, f"{an} {kinds}")
    verdict.verdict = MISPLACED
    here = ", ".join(f"{e['relation']} {local_name(e['place'])}" for e in verdict.located)
    verdict.message = f"{name} is {here or 'nowhere known'}, but belongs in {an} {kinds}{rule}"
    if preferred is not None and not places:
        verdict.message += ", and this home has none"
    if object_size(kb, obj) is None:
        return verdict
    for place in sorted(allowed, key=lambda p: (_distance(kb, obj, p), str(p))):
        if object_size(kb, place) is None:
            continue
        # a counter or shelf top holds what is put on it; a container must fit it inside
        answer = fits(kb, obj, place) if relations.is_container(place) else None
        if answer is None or answer.fits:
            verdict.suggestions.append({"place": str(place),
                                        "distance": round(_distance(kb, obj, place), 3),
                                        "reason": next(str(r) for p, r in places if p == place),
                                        "fit": answer.reason if answer is not None else
                                        "an open surface: it goes on top"})
    return verdict
