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

Every answer names its rule. A receptacle homekb cannot ground, an example whose
receptacle is not among the receptacles, or an object it cannot ground is an
:class:`InputError`.

>>> from homekb.kb.store import KnowledgeBase
>>> kb = KnowledgeBase()
>>> prefs = learn(kb, ["cabinet", "drawer"], [["plate", "cabinet"], ["fork", "drawer"]])
>>> place(kb, prefs, "bowl").receptacle, place(kb, prefs, "knife").receptacle
('cabinet', 'drawer')
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml
from rdflib import URIRef

from homekb.kb.errors import InputError
from homekb.kb.grounding import FURNITURE, Grounding, ground, ground_or_fail, lexicon, words_of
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


@dataclass
class Placement:
    """Where an object goes by the preferences, and why."""

    object: str
    receptacle: str
    rule: str
    kind: str  # example, class, attribute, storage, priors
    category: str | None = None
    examples: list[str] = field(default_factory=list)
    confidence: float = 1.0

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: ``{object, receptacle, rule, kind, category, examples, confidence}``."""
        return {"object": self.object, "receptacle": self.receptacle, "rule": self.rule,
                "kind": self.kind, "category": self.category, "examples": self.examples,
                "confidence": self.confidence}


def _same(a: str, b: str) -> bool:
    return words_of(a) == words_of(b)


def learn(kb: KnowledgeBase, receptacles: list[str], examples: list[Any]) -> Preferences:
    """Ground the receptacles and the examples' objects; check the examples."""
    if not receptacles:
        raise InputError("no receptacles given")
    if not isinstance(receptacles, list) or not all(isinstance(r, str) for r in receptacles):
        raise InputError("receptacles must be a list of names")
    prefs = Preferences(list(receptacles), [])
    for receptacle in receptacles:
        found = ground(kb, receptacle, FURNITURE) or ground(kb, receptacle)
        if not found:
            ground_or_fail(kb, receptacle, FURNITURE, kind="receptacle")
        prefs.receptacle_classes[receptacle] = found
    for number, example in enumerate(examples or [], 1):
        if (not isinstance(example, list | tuple) or len(example) != 2
                or not all(isinstance(x, str) for x in example)):
            raise InputError(f"example {number} must be [object, receptacle], got {example!r}")
        obj, receptacle = example
        matches = [r for r in receptacles if _same(r, receptacle)]
        if not matches:
            raise InputError(f"example {number} ({obj} -> {receptacle}): {receptacle!r} is "
                             f"not one of the receptacles ({', '.join(receptacles)})")
        grounding = ground_or_fail(kb, obj, kind="object")[0]
        prefs.examples.append(Example(obj, matches[0], grounding))
    if not prefs.examples:
        raise InputError("no examples given: preferences need [object, receptacle] pairs")
    return prefs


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
    lex = lexicon(kb)
    grounding = ground_or_fail(kb, obj, kind="object")[0]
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
    if best is not None:
        return best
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
    return Placement(obj, top.candidate,
                     f"no example's category covers {obj} ({short(str(cls))}) without "
                     f"contradiction; the placement priors favour {top.candidate} "
                     f"(score {top.score:.2f}, {top.verdict})", "priors", None, [],
                     round(top.score, 3))


def prefer(kb: KnowledgeBase, receptacles: list[str], examples: list[Any],
           objects: list[str]) -> list[Placement]:
    """Learn the preferences and place each object (names kept verbatim)."""
    prefs = learn(kb, receptacles, examples)
    names = [o for o in objects if words_of(o)]
    if not names:
        raise InputError("no objects to place")
    return [place(kb, prefs, o) for o in names]


def read_examples(path: str | Path) -> tuple[list[str], list[Any]]:
    """``receptacles`` and ``examples`` from a preferences YAML file."""
    file = Path(path)
    if not file.is_file():
        raise InputError("no such file", source=str(path))
    try:
        data = yaml.safe_load(file.read_text(encoding="utf-8"))
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        raise InputError(f"not valid YAML: {getattr(exc, 'problem', exc)}", source=str(path),
                         line=mark.line + 1 if mark else None) from exc
    if not isinstance(data, dict) or "receptacles" not in data or "examples" not in data:
        raise InputError("a preferences file needs 'receptacles: [...]' and "
                         "'examples: [[object, receptacle], ...]'", source=str(path))
    return data["receptacles"], data["examples"]


def split_objects(text: str) -> list[str]:
    """``"a, b, c"`` -> ``["a", "b", "c"]`` (each name kept as written)."""
    return [part.strip() for part in text.split(",") if part.strip()]


__all__ = ["Example", "Placement", "Preferences", "learn", "place", "prefer", "read_examples",
           "split_objects"]
