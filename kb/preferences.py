"""User preferences: generalise example placements (``mug -> upper cabinet``) to new objects.

A person gives receptacles and examples ``[object, receptacle]``. For a new object,
homekb looks for the **most specific category that explains the examples without
contradicting any**:

1. the object is grounded to its ontology class (:func:`homekb.kb.grounding.ground`);
2. every class on the way up from it (itself first, then its superclasses by
   distance, at equal distance the one with fewer subclasses first) is a candidate
   category; a category *explains* the examples whose objects belong to it, and
   *contradicts* them when they go to different receptacles;
3. the first category that explains at least one example and contradicts none
   gives the receptacle ("bowl" is an eating vessel, as the plate is: upper
   cabinet); categories strictly under ``homekb:EverydayObject`` only ("every
   thing goes in the toolbox" is no rule a hammer alone teaches);
4. failing a class, an attribute: the object's purposes (``homekb:purpose*`` HIGH,
   as for "Hygiene"), when the examples with the same purpose all go to one place;
5. failing both, the ontology's storage axioms (a refrigerator is the storage place
   for perishable food), and failing those the placement priors of
   :mod:`homekb.kb.placement_priors`, choose among the receptacles; the rule says so.

Every answer names its rule. A receptacle homekb cannot ground (or a room), an example
whose receptacle is not among the receptacles, or an object it cannot ground is an
:class:`InputError`.

Preferences in use: attached to a KB (``--preferences FILE.yml``, a home file's
``preferences:`` section, a saved KB's preferences graph), they override the storage
axioms wherever steps 2-4 teach a rule for a map object (:func:`preferred_storage`; a
purpose rule only where no storage axiom covers it), so ``verify``, ``tidy`` goals,
``ask``'s put-away and "where does it go" follow them, and ``belongs`` moves its
judgements towards the preferred receptacle (:func:`with_preferences`).

>>> from homekb.kb.store import KnowledgeBase
>>> kb = KnowledgeBase()
>>> prefs = learn(kb, ["cabinet", "drawer"], [["plate", "cabinet"], ["fork", "drawer"]])
>>> place(kb, prefs, "bowl").receptacle, place(kb, prefs, "knife").receptacle
('cabinet', 'drawer')
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml
from rdflib import RDF, Literal, URIRef

from homekb.kb.errors import InputError
from homekb.kb.grounding import (
    FURNITURE,
    ROOMS,
    Grounding,
    ground,
    ground_or_fail,
    lexicon,
    words_of,
)
from homekb.kb.inputfiles import read_text
from homekb.kb.namespaces import HOMEKB, short
from homekb.kb.store import KnowledgeBase


@dataclass
class Example:
    """One example placement, grounded."""

    object: str
    receptacle: str
    grounding: Grounding


@dataclass
class Preferences:
    """The receptacles and the grounded examples."""

    receptacles: list[str]
    examples: list[Example]
    receptacle_classes: dict[str, list[Grounding]] = field(default_factory=dict)
    #: :func:`preferred_storage` per object class and the map's places per receptacle,
    #: for one state of the map ("stamp").
    cache: dict[Any, Any] = field(default_factory=dict, repr=False)


@dataclass
class Placement:
    """Where an object goes by the preferences, and why."""

    object: str
    receptacle: str | None  # None only when the object is unknown (``error`` says why)
    rule: str
    kind: str  # example, class, attribute, storage, priors, unknown
    category: str | None = None
    examples: list[str] = field(default_factory=list)
    confidence: float = 1.0
    error: str | None = None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: ``{object, receptacle, rule, kind, category, examples, confidence}``
        and, for an object homekb cannot ground, ``error``."""
        data = {"object": self.object, "receptacle": self.receptacle, "rule": self.rule,
                "kind": self.kind, "category": self.category, "examples": self.examples,
                "confidence": self.confidence}
        if self.error is not None:
            data["error"] = self.error
        return data


def _same(a: str, b: str) -> bool:
    return words_of(a) == words_of(b)


def learn(kb: KnowledgeBase, receptacles: list[str], examples: list[Any]) -> Preferences:
    """Ground the receptacles and the examples' objects; check the examples."""
    if not receptacles:
        raise InputError("no receptacles given")
    if not isinstance(receptacles, list) or not all(isinstance(r, str) for r in receptacles):
        raise InputError("receptacles must be a list of names")
    if examples is not None and not isinstance(examples, list):
        raise InputError(f"examples must be a list of [object, receptacle] pairs, got "
                         f"{json.dumps(examples, default=str)}")
    prefs = Preferences(list(receptacles), [])
    for receptacle in receptacles:
        prefs.receptacle_classes[receptacle] = ground_receptacle(kb, receptacle)
    said: dict[tuple[str, ...], tuple[int, str]] = {}
    for number, example in enumerate(examples or [], 1):
        grounded = ground_example(kb, number, example, receptacles)
        key = tuple(words_of(grounded.object))
        if key in said and said[key][1] != grounded.receptacle:
            first, where = said[key]
            raise InputError(f"examples {first} and {number} contradict each other: "
                             f"{grounded.object} -> {where} and -> {grounded.receptacle}; "
                             f"give one receptacle per object")
        said.setdefault(key, (number, grounded.receptacle))
        prefs.examples.append(grounded)
    if not prefs.examples:
        raise InputError("no examples given: preferences need [object, receptacle] pairs")
    return prefs


def ground_receptacle(kb: KnowledgeBase, receptacle: str) -> list[Grounding]:
    """A receptacle's classes (furniture first); :class:`InputError` when none, or when it
    is a room (a room holds receptacles; it is none)."""
    found = ground(kb, receptacle, FURNITURE) or ground(kb, receptacle)
    if not found:
        ground_or_fail(kb, receptacle, FURNITURE, kind="receptacle")
    rooms = lexicon(kb).descendants(list(ROOMS))
    if found[0].cls in rooms:
        raise InputError(f"receptacle {receptacle!r} is a room ({short(str(found[0].cls))}): "
                         f"name the furniture in it where things go")
    return found


def ground_example(kb: KnowledgeBase, number: int, example: Any, receptacles: list[str]
                   ) -> Example:
    """Example ``number``, ``[object, receptacle]``, checked and grounded."""
    if (not isinstance(example, list | tuple) or len(example) != 2
            or not all(isinstance(x, str) for x in example)):
        raise InputError(f"example {number} must be [object, receptacle], got "
                         f"{json.dumps(example, default=str)}")
    obj, receptacle = example
    matches = [r for r in receptacles if _same(r, receptacle)]
    if not matches:
        raise InputError(f"example {number} ({obj} -> {receptacle}): {receptacle!r} is "
                         f"not one of the receptacles ({', '.join(receptacles)})")
    return Example(obj, matches[0], ground_or_fail(kb, obj, kind="object")[0])


def _categories(kb: KnowledgeBase, cls: URIRef) -> list[tuple[URIRef, int]]:
    """Ancestors of ``cls`` (itself included) strictly under EverydayObject, nearest and
    most specific first."""
    lex = lexicon(kb)
    allowed = lex.descendants([HOMEKB.EverydayObject])
    distances = lex.ancestor_distances(cls)
    found = [(c, d) for c, d in distances.items() if c in allowed and c != HOMEKB.EverydayObject]
    found.sort(key=lambda cd: (cd[1], len(lex.descendants([cd[0]])), str(cd[0])))
    return found


def _purposes(kb: KnowledgeBase, cls: URIRef) -> dict[str, float]:
    from homekb.kb.placement_priors import class_purposes

    return class_purposes(kb, cls)


def place(kb: KnowledgeBase, prefs: Preferences, obj: str) -> Placement:
    """Where ``obj`` goes by the preferences (see the module docstring)."""
    grounding = ground_or_fail(kb, obj, kind="object")[0]
    learned = learned_place(kb, prefs, obj, grounding)
    if learned is not None:
        return learned
    return _fallback(kb, prefs, obj, grounding.cls)


def learned_place(kb: KnowledgeBase, prefs: Preferences, obj: str, grounding: Grounding
                  ) -> Placement | None:
    """Where ``obj`` (of the grounded class) goes by a rule the examples teach (steps 2
    to 4 of the module docstring: a category, else an attribute), or None."""
    lex = lexicon(kb)
    cls = grounding.cls
    for category, distance in _categories(kb, cls):
        covered = [e for e in prefs.examples if category in lex.ancestors(e.grounding.cls)]
        if not covered:
            continue
        places = sorted({e.receptacle for e in covered})
        if len(places) > 1:
            continue  # contradicts some examples
        names = [e.object for e in covered]
        what = f"{short(str(category))} ({lex.name(category)})"
        if distance == 0 and all(e.grounding.cls == category for e in covered):
            rule = f"same kind as {', '.join(names)}: {what} -> {places[0]}"
            kind = "example"
        else:
            rule = f"{obj} is a {what}, like {', '.join(names)} -> {places[0]}"
            kind = "class"
        return Placement(obj, places[0], rule, kind, str(category), names,
                         grounding.confidence)
    memberships = _purposes(kb, cls)
    best: Placement | None = None
    for purpose, value in sorted(memberships.items()):
        if value < 1.0:
            continue
        covered = [e for e in prefs.examples
                   if _purposes(kb, e.grounding.cls).get(purpose, 0.0) >= 1.0]
        places = sorted({e.receptacle for e in covered})
        if len(places) != 1:
            continue
        names = [e.object for e in covered]
        candidate = Placement(obj, places[0], f"{obj} is for {purpose} (HIGH), like "
                                              f"{', '.join(names)} -> {places[0]}",
                              "attribute", f"purpose:{purpose}", names,
                              round(grounding.confidence * 0.8, 3))
        if best is None or len(names) > len(best.examples):
            best = candidate
    return best


def _fallback(kb: KnowledgeBase, prefs: Preferences, obj: str, cls: URIRef) -> Placement:
    """No rule of the examples: the storage axioms, else the placement priors, choose
    among the receptacles."""
    from homekb.kb.placement_priors import judge, load_model

    model = load_model()
    objects = ground_or_fail(kb, obj, kind="object")
    axioms = [(model.storage(kb, objects, prefs.receptacle_classes[r]), r)
              for r in prefs.receptacles]
    (strength, why), receptacle = max(axioms, key=lambda a: a[0][0])
    if strength > 0 and why:
        return Placement(obj, receptacle,
                         f"no example's category covers {obj} ({short(str(cls))}) without "
                         f"contradiction; by the ontology's storage axioms: {why}",
                         "storage", None, [], round(strength, 3))
    judged = judge(kb, obj, list(prefs.receptacles))
    top = judged[0]
    favour = (f"the placement priors favour {top.candidate} (score {top.score:.2f}, "
              f"{top.verdict})" if top.verdict == "correct" else
              f"none of the receptacles suits it well: the placement priors judge even the "
              f"best, {top.candidate}, {top.verdict} (score {top.score:.2f})")
    return Placement(obj, top.candidate,
                     f"no example's category covers {obj} ({short(str(cls))}) without "
                     f"contradiction; {favour}", "priors", None, [], round(top.score, 3))


def prefer(kb: KnowledgeBase, receptacles: list[str], examples: list[Any],
           objects: list[str]) -> list[Placement]:
    """Learn the preferences and place each object (names kept verbatim)."""
    return place_all(kb, learn(kb, receptacles, examples), objects)


def place_all(kb: KnowledgeBase, prefs: Preferences, objects: list[str]) -> list[Placement]:
    """Place each object by learned preferences (names kept verbatim; empty names left
    out)."""
    names = [o for o in objects if words_of(o)]
    if not names:
        raise InputError("no objects to place")
    return [_place_or_say(kb, prefs, o) for o in names]


def _place_or_say(kb: KnowledgeBase, prefs: Preferences, obj: str) -> Placement:
    """:func:`place`, or for an object homekb cannot ground a placement that says so
    (receptacle None), so that one unknown word does not cost the others theirs."""
    try:
        return place(kb, prefs, obj)
    except InputError as exc:
        return Placement(obj, None, f"not placed: {exc}", "unknown", confidence=0.0,
                         error=str(exc))


def read_examples(path: str | Path) -> tuple[list[str], list[Any]]:
    """``receptacles`` and ``examples`` from a preferences YAML file."""
    text = read_text(path)
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        raise InputError(f"not valid YAML: {getattr(exc, 'problem', exc)}", source=str(path),
                         line=mark.line + 1 if mark else None) from exc
    if not isinstance(data, dict) or "receptacles" not in data or "examples" not in data:
        raise InputError("a preferences file needs 'receptacles: [...]' and "
                         "'examples: [[object, receptacle], ...]'", source=str(path))
    return data["receptacles"], data["examples"]


def attach(kb: KnowledgeBase, receptacles: Any, examples: Any, *, source: str | None = None,
           line: int | None = None) -> Preferences:
    """Learn preferences and give them to ``kb``: from then on :func:`preferred_storage`
    answers for its objects (``source`` and ``line`` name where they were written, for
    errors)."""
    try:
        prefs = learn(kb, receptacles, examples)
    except InputError as exc:
        if exc.source is None and source is not None:
            raise InputError(f"preferences: {exc}", source=source, line=line) from None
        raise
    kb.preferences = prefs
    return prefs


def load_preferences(kb: KnowledgeBase, path: str | Path) -> Preferences:
    """Read a preferences file (``receptacles`` and ``examples``) and attach it to ``kb``."""
    receptacles, examples = read_examples(path)
    return attach(kb, receptacles, examples, source=str(path))


def preferences_triples(prefs: Preferences) -> list[tuple[URIRef, URIRef, Literal]]:
    """The preferences as written (receptacles and examples), as one JSON literal, for a
    saved KB (:meth:`homekb.kb.store.KnowledgeBase.save`)."""
    written = {"receptacles": prefs.receptacles,
               "examples": [[e.object, e.receptacle] for e in prefs.examples]}
    return [(HOMEKB.placementPreferences, HOMEKB.preferencesWritten,
             Literal(json.dumps(written, sort_keys=True)))]


def restore_preferences(kb: KnowledgeBase, graph: Any, source: str) -> None:
    """Attach the preferences a saved KB's preferences graph holds, if any."""
    written = graph.value(HOMEKB.placementPreferences, HOMEKB.preferencesWritten)
    if written is None:
        return
    try:
        data = json.loads(str(written))
    except json.JSONDecodeError as exc:
        raise InputError(f"its preferences are not JSON: {exc.msg}", source=source) from None
    if not isinstance(data, dict):
        raise InputError("its preferences are not a JSON object", source=source)
    attach(kb, data.get("receptacles"), data.get("examples"), source=source)


#: Kinds of placement a person's examples teach; the others (the ontology's storage
#: axioms and the placement priors choosing among the receptacles) are no preference.
LEARNED = ("example", "class", "attribute")


@dataclass
class PreferredStorage:
    """Where a map object belongs by the preferences: the rule, and the map's places
    that are the preferred receptacle (none when the home has no such receptacle)."""

    placement: Placement
    places: list[URIRef]
    classes: list[URIRef]

    @property
    def reason(self) -> URIRef:
        """The class the rule is about (the example's category), as a storage reason."""
        category = self.placement.category or ""
        return URIRef(category) if category.startswith("http") else HOMEKB.PreferredPlace


def _object_class(kb: KnowledgeBase, obj: URIRef) -> URIRef | None:
    """The most specific everyday-object class of an individual (or ``obj`` itself when
    it is such a class)."""
    lex = lexicon(kb)
    everyday = lex.descendants([HOMEKB.EverydayObject])
    if obj in everyday:
        return obj
    types = sorted((t for t in kb.dataset.objects(obj, RDF.type)
                    if isinstance(t, URIRef) and t in everyday), key=str)
    # the most specific of its classes
    return max(types, key=lambda t: (len(lex.ancestors(t)), str(t)), default=None)


def preferred_storage(kb: KnowledgeBase, obj: URIRef) -> PreferredStorage | None:
    """Where ``obj`` (a map individual, or an object class) belongs by ``kb``'s
    preferences, when they teach a rule for it; None without preferences or rule (then the
    storage axioms decide)."""
    prefs: Preferences | None = kb.preferences
    if prefs is None:
        return None
    cls = _object_class(kb, obj)
    if cls is None:
        return None
    stamp = kb.stamp()
    if prefs.cache.get("stamp") != stamp:
        prefs.cache = {"stamp": stamp}
    cache = prefs.cache
    if cls not in cache:
        learned = _learned_rule(kb, prefs, lexicon(kb).name(cls),
                                Grounding(cls, 1.0, f"its class {short(cls)}"))
        if learned is None:
            cache[cls] = None
        else:
            key = ("receptacle", learned.receptacle)  # many classes share a receptacle
            if key not in cache:
                cache[key] = _receptacle_places(kb, prefs, learned.receptacle)
            cache[cls] = PreferredStorage(learned, *cache[key])
    return cache[cls]


def _learned_rule(kb: KnowledgeBase, prefs: Preferences, obj: str, grounding: Grounding
                  ) -> Placement | None:
    """The placement the examples teach for the object, when it should override the
    ontology: a category rule always (the person said so of things of that kind); an
    attribute rule (a shared purpose, a weaker reason) only when no storage axiom covers
    the object (cheese is for Consumable as a cup is, but belongs in the fridge)."""
    from homekb.kb.storage import storage_classes_for

    learned = learned_place(kb, prefs, obj, grounding)
    if learned is None or learned.kind not in LEARNED:
        return None
    if learned.kind == "attribute" and storage_classes_for(kb, grounding.cls):
        return None
    return learned


def preferred_or_storage_places(kb: KnowledgeBase, obj: URIRef
                                ) -> list[tuple[URIRef, URIRef]]:
    """Where ``obj`` belongs, (place, reason): by the preferences when they teach a rule
    for it, else by the storage axioms (:func:`homekb.kb.storage.storage_places`)."""
    from homekb.kb.storage import storage_places

    preferred = preferred_storage(kb, obj)
    if preferred is None:
        return storage_places(kb, obj)
    return [(p, preferred.reason) for p in preferred.places]


def preferred_or_storage_classes(kb: KnowledgeBase, obj: URIRef
                                 ) -> list[tuple[URIRef, URIRef]]:
    """The classes of place ``obj`` belongs in, (class, reason), as
    :func:`preferred_or_storage_places` decides."""
    from homekb.kb.storage import storage_classes_for

    preferred = preferred_storage(kb, obj)
    if preferred is None:
        return storage_classes_for(kb, obj)
    return [(c, preferred.reason) for c in preferred.classes]


def _receptacle_places(kb: KnowledgeBase, prefs: Preferences, receptacle: str
                       ) -> tuple[list[URIRef], list[URIRef]]:
    """The map's furniture (and parts) that a receptacle of the preferences names, by
    label or class ("upper cabinet": the cabinets so labelled, else of its class), and
    the receptacle's classes."""
    from homekb.kb.grounding import UNLABELLED, ground_individual
    from homekb.kb.verify import movable_objects

    classes = prefs.receptacle_classes.get(receptacle) or []
    top = classes[0].confidence if classes else 0.0
    best = [g.cls for g in classes if g.confidence >= top - 1e-9]
    movable = set(movable_objects(kb))
    rooms = lexicon(kb).descendants(list(ROOMS))
    found = [c for c in ground_individual(kb, receptacle, limit=64)
             if c.iri not in movable and c.cls not in rooms]
    if found:
        # a receptacle named by its kind ("cupboard") is every one of that kind, also when
        # one of them is labelled so; an attribute ("upper cabinet") still picks
        most = found[0].confidence
        found = [c for c in found if c.confidence >= UNLABELLED * most - 1e-9]
    return sorted((c.iri for c in found), key=str), best


#: How far a preference moves a judgement (the share of the way to certainty), as far as
#: a strong storage axiom does (:data:`homekb.kb.placement_priors.KNOWLEDGE_TRUST`).
PREFERENCE_TRUST = 0.8


def with_preferences(kb: KnowledgeBase, obj: str, judgements: list[Any]) -> list[Any]:
    """``homekb belongs`` under ``kb``'s preferences: when they teach a rule for ``obj``,
    the candidates whose receptacle is the preferred one (by its words, else by its
    class) become correct and score higher; the other candidates judged correct become
    misplaced (found there, but not where this person keeps it) and score lower. Each
    changed judgement names the rule in its evidence. Best first."""
    from homekb.kb.placement_priors import parse_candidate

    prefs: Preferences | None = kb.preferences
    if prefs is None or not judgements:
        return judgements
    learned = _learned_rule(kb, prefs, obj, ground_or_fail(kb, obj, kind="object")[0])
    if learned is None:
        return judgements
    wanted = {g.cls for g in prefs.receptacle_classes.get(learned.receptacle, [])[:1]}
    texts = [parse_candidate(j.candidate)[1].replace("_", " ") for j in judgements]
    matched = [_same(t, learned.receptacle) for t in texts]
    if not any(matched):
        matched = [bool(wanted & {g.cls for g in (ground(kb, t, FURNITURE) or [])[:1]})
                   for t in texts]
    for judgement, preferred in zip(judgements, matched, strict=True):
        before = judgement.score
        if preferred:
            judgement.score = round(before + PREFERENCE_TRUST * (1 - before), 3)
            judgement.verdict = "correct"
        elif judgement.verdict == "correct":
            judgement.score = round(before * (1 - PREFERENCE_TRUST), 3)
            judgement.verdict = "misplaced"
        else:
            continue
        _move_probabilities(judgement.probabilities, judgement.score, preferred)
        judgement.evidence.append({"source": "preference", "detail": learned.rule,
                                   "value": learned.receptacle})
    return sorted(judgements, key=lambda j: -j.score)


def _move_probabilities(probabilities: dict[str, float], correct: float,
                        preferred: bool) -> None:
    """P(correct) becomes ``correct``: a preferred place takes the mass from misplaced and
    implausible alike; a place the preference passes over gives it to misplaced."""
    if "correct" not in probabilities:
        return
    moved = correct - probabilities["correct"]
    probabilities["correct"] = correct
    if preferred:
        rest = probabilities.get("misplaced", 0.0) + probabilities.get("implausible", 0.0)
        for verdict in ("misplaced", "implausible"):
            if rest > 0 and verdict in probabilities:
                probabilities[verdict] = round(probabilities[verdict] * (1 - moved / rest), 3)
    elif "misplaced" in probabilities:
        probabilities["misplaced"] = round(probabilities["misplaced"] - moved, 3)


def split_objects(text: str) -> list[str]:
    """``"a, b, c"`` -> ``["a", "b", "c"]`` (each name kept as written; a semicolon
    separates too, "and" does not: "salt and pepper shaker" is one thing)."""
    return [part.strip() for part in re.split(r"[,;]", text) if part.strip()]


__all__ = ["LEARNED", "Example", "Placement", "PreferredStorage", "Preferences", "attach",
           "ground_example", "ground_receptacle", "learn", "learned_place", "load_preferences",
           "place", "place_all", "prefer", "preferred_or_storage_classes",
           "preferred_or_storage_places", "preferences_triples", "preferred_storage",
           "read_examples", "restore_preferences",
           "split_objects", "with_preferences"]
