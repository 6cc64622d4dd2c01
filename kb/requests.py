"""Requests in natural language: what a person asks, grounded in the home and turned
into a planner goal, a search or an answer from the KB (``homekb ask``).

:class:`Interpreter` takes a request ("put the cup on the counter in the drawer",
"recycle a bottle and then a can", "could you get me some water?") through three
stages:

1. **parse** (:mod:`homekb.kb.request_grammar`): every reading the grammar allows,
   each a list of clauses (intent, objects, what is excepted, relation, target, area,
   negation);
2. **ground**: each noun phrase by :func:`homekb.kb.grounding.ground_individual` (map
   individuals, with a stated place such as "on the counter" checked by the computed
   relations) and :func:`homekb.kb.grounding.analyse` (ontology classes with their
   confidence); the reading whose phrases ground best is kept. "the cup" with several
   cups is ambiguous: the candidates are named and the one nearest the robot is taken
   (or ``choose`` asks); "a cup" takes the nearest, "a random cup" any, "all the cups"
   and plurals all of them, "two cups" the two nearest; "it" is the previous step's
   object;
3. **act**: a goal for the household planner (``(in Cup81 Drawer50)``, ``(or (in o p1)
   (in o p2))`` over an object's storage places that it fits, ``tidy``, ``(then G1
   G2)`` for sequences, ``bring NAME`` / ``find NAME`` for the executor), a search for
   things the map does not show (done by the caller, which may use the planning
   layer), or an answer from the KB (count, weigh, what is in, is there, is X in Y).

Nothing here builds a query from the text: words only select among the KB's
individuals and classes. Answers are sentences: "I don't see any dogs here", "There
are 7 cups: ...; I took Cup81, the nearest", "The cereal does not fit into the
cutlery drawer: ...".
"""

from __future__ import annotations

import math
import random
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

from rdflib import RDF, RDFS, URIRef

from homekb.kb.computables import IN, ON, relations_of
from homekb.kb.fit import fits, object_size
from homekb.kb.grounding import (
    OBJECTS,
    IndividualCandidate,
    analyse,
    ground_individual,
    is_a,
    lexicon,
    split_relation,
    words_of,
)
from homekb.kb.namespaces import HOMEKB, KNOWROB, local_name, short
from homekb.kb.request_grammar import RELATION_WORDS, Clause, NotUnderstood, Phrase, parse
from homekb.kb.storage import storage_classes_for, storage_places
from homekb.kb.store import KnowledgeBase
from homekb.kb.verify import movable_objects, wholes

INTENTS = ("bring", "find", "put", "put-away", "tidy", "dispose", "count", "weigh", "query",
           "none")
#: A class reading at least this sure names a kind of thing the home may hide (search
#: for it); below it, the phrase names nothing the home has ("I don't see any dogs").
KNOWN = 0.5
#: Individuals within this share of the best one's confidence are equally meant.
TIE = 0.97
#: Statuses of an interpretation; the command line exits 2 on the "bad input" ones.
OK, SEARCH, AMBIGUOUS, NEGATED = "ok", "search", "ambiguous", "negated"
UNKNOWN, NOT_UNDERSTOOD, IMPOSSIBLE = "unknown", "not-understood", "impossible"
BAD_INPUT = (UNKNOWN, NOT_UNDERSTOOD)

Chooser = Callable[[str, list[URIRef]], URIRef]


@dataclass
class Grounded:
    """A noun phrase grounded: its class, the individuals meant, how sure, and why."""

    phrase: str
    cls: URIRef | None = None
    individuals: list[URIRef] = field(default_factory=list)
    confidence: float = 0.0
    reason: str = ""
    candidates: list[URIRef] = field(default_factory=list)
    alternatives: list[tuple[URIRef, float]] = field(default_factory=list)
    #: Why a phrase with a stated place meant nothing: "I see 7 cups, but none next to ..."
    misses: str = ""

    def to_dicts(self) -> list[dict[str, Any]]:
        """One JSON entry per individual meant (one without an individual for a class)."""
        base = {"phrase": self.phrase, "class": None if self.cls is None else str(self.cls),
                "confidence": round(self.confidence, 3), "reason": self.reason,
                "other_classes": [{"class": str(c), "confidence": round(v, 3)}
                                  for c, v in self.alternatives]}
        if not self.individuals:
            return [{**base, "individual": None}]
        return [{**base, "individual": str(i)} for i in self.individuals]


@dataclass
class Step:
    """One clause of a request, interpreted."""

    intent: str
    objects: list[Grounded] = field(default_factory=list)
    target: Grounded | None = None
    relation: str | None = None
    excepted: list[Grounded] = field(default_factory=list)
    goal: str | None = None
    answer: str = ""
    status: str = OK
    negated: str | None = None
    search: list[dict[str, Any]] = field(default_factory=list)
    query: dict[str, Any] | None = None
    notes: list[str] = field(default_factory=list)
    score: float = 0.0

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form."""
        return {"intent": self.intent, "status": self.status,
                "objects": [d for g in self.objects for d in g.to_dicts()],
                "target": _target_iri(self.target), "relation": self.relation,
                "except": [d for g in self.excepted for d in g.to_dicts()],
                "goal": self.goal, "answer": self.answer, "negated": self.negated,
                "search": self.search, "query": self.query, "notes": self.notes}


@dataclass
class Interpretation:
    """A whole request interpreted: its steps, the goal of all of them, and the answer."""

    text: str
    steps: list[Step]
    status: str
    answer: str
    goal: str | None
    readings: int = 1
    timing: dict[str, float] = field(default_factory=dict)

    @property
    def intent(self) -> str:
        """The request's intent: its first step's (``none`` when nothing is asked)."""
        return self.steps[0].intent if self.steps else "none"

    def to_dict(self) -> dict[str, Any]:
        """The JSON form ``homekb ask --json`` prints."""
        first = self.steps[0] if self.steps else Step("none")
        return {"text": self.text, "intent": self.intent, "status": self.status,
                "objects": [d for s in self.steps for g in s.objects for d in g.to_dicts()],
                "target": _target_iri(first.target),
                "except": [d for s in self.steps for g in s.excepted for d in g.to_dicts()],
                "steps": [s.to_dict() for s in self.steps], "goal": self.goal,
                "answer": self.answer, "negated": first.negated,
                "search": [t for s in self.steps for t in s.search],
                "query": first.query, "readings": self.readings, "timing": self.timing}


def _target_iri(target: Grounded | None) -> str | None:
    if target is None:
        return None
    if target.individuals:
        return str(target.individuals[0])
    return None if target.cls is None else str(target.cls)


# ====================================================================== wording
def plural(noun: str) -> str:
    """A noun (its last word) in the plural, by English spelling rules."""
    head, _, last = noun.rpartition(" ")
    if last.endswith(("s", "x", "z", "ch", "sh")):
        last += "es"
    elif last.endswith("y") and last[-2:-1] not in tuple("aeiou"):
        last = last[:-1] + "ies"
    elif last.endswith("fe"):
        last = last[:-2] + "ves"
    else:
        last += "s"
    return f"{head} {last}".strip()


def _join(items: Sequence[str], word: str = "and") -> str:
    items = list(items)
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + f" {word} " + items[-1]


class _Wording:
    """Names of things in answers: 'the counter (CounterTop80)', 'Cup81'."""

    def __init__(self, kb: KnowledgeBase) -> None:
        self.kb = kb

    def name(self, iri: URIRef) -> str:
        label = self.kb.map.value(iri, RDFS.label)
        local = local_name(str(iri))
        if label is not None and str(label).lower() != local.lower():
            return f"the {str(label).lower()} ({local})"
        return local

    def place(self, obj: URIRef, rooms_first: bool = False) -> str:
        """Where ``obj`` is: 'in the tall pull-out (Drawer13)', 'on the counter ...'
        (for furniture, ``rooms_first``: 'in the kitchen (Kitchen1)')."""
        room = self.kb.value(obj, HOMEKB.inRoom)
        if rooms_first and room is not None:
            return f"in {self.name(room)}"  # type: ignore[arg-type]
        for prop, word in ((IN, "in"), (ON, "on")):
            places = sorted(self.kb.derived.objects(obj, prop), key=str)
            if places:
                return f"{word} {self.name(places[0])}"  # type: ignore[arg-type]
        if room is not None:
            return f"in {self.name(room)}"  # type: ignore[arg-type]
        return "somewhere the map does not say"


# ====================================================================== the interpreter
class Interpreter:
    """Interprets requests in one KB (see the module docstring).

    ``start``: where the robot is (x, y), for "the nearest"; ``seed``: for "a random
    X"; ``choose(question, candidates)``: asks which of several individuals is meant
    (``None``: take the nearest and say so).
    """

    def __init__(self, kb: KnowledgeBase, start: Sequence[float] | None = None, *,
                 seed: int = 0, choose: Chooser | None = None) -> None:
        self.kb = kb
        self.start = (float(start[0]), float(start[1])) if start is not None else None
        self.random = random.Random(seed)
        self.choose = choose
        self.words = _Wording(kb)
        self._stamp: tuple[int, int] | None = None
        self._cache: dict[tuple, Any] = {}
        self.lexicon = lexicon(kb)
        self._ground_seconds = 0.0
        self._fresh()

    def warm(self) -> None:
        """Do the work every request shares once, now: WordNet's anchors, the storage
        places of each kind of object in the map, the parser."""
        from homekb.kb.request_grammar import parser

        parser()
        self.lexicon.anchors()
        analyse(self.kb, "thing")
        for obj in sorted(self._movable, key=str):
            self._storage(obj)
            self._storage_kinds(obj)

    # ------------------------------------------------------------------ caches
    def _fresh(self) -> None:
        stamp = (len(self.kb.changes), self.kb.changes.generation)
        if stamp != self._stamp:
            self._cache.clear()
            self._stamp = stamp
            relations_of(self.kb).refresh()
            self._movable = set(movable_objects(self.kb))
            self._rooms = {s for s in self.kb.map.subjects(RDF.type, None)
                           if isinstance(s, URIRef) and any(
                               is_a(self.kb, t, KNOWROB.RoomInAConstruction)
                               for t in self.kb.map.objects(s, RDF.type))}

    def forget_phrases(self) -> None:
        """Forget the noun phrases grounded so far (the benchmark times them from scratch);
        what :meth:`warm` built stays."""
        for key in [k for k in self._cache if k[0] in ("ind", "cls", "fit")]:
            del self._cache[key]

    def _cached(self, key: tuple, compute: Callable[[], Any]) -> Any:
        if key not in self._cache:
            self._cache[key] = compute()
        return self._cache[key]

    def _individuals(self, text: str) -> list[IndividualCandidate]:
        return self._cached(("ind", text), lambda: ground_individual(self.kb, text, limit=64))

    def _classes(self, text: str, within: tuple | None):
        return self._cached(("cls", text, within), lambda: analyse(self.kb, text, within))

    def _storage(self, obj: URIRef) -> list[tuple[URIRef, URIRef]]:
        key = ("storage", frozenset(self.kb.dataset.objects(obj, RDF.type)))
        return self._cached(key, lambda: storage_places(self.kb, obj))

    def _specific_storage(self, obj: URIRef) -> list[URIRef]:
        """The storage places of ``obj`` by its most specific rules: a can goes to the can
        bin, not to the general bin that takes any waste."""
        places = self._storage(obj)
        reasons = {r for _, r in places}
        specific = {r for r in reasons if not any(
            other != r and is_a(self.kb, other, r) for other in reasons)}
        return sorted({p for p, r in places if r in specific}, key=str)

    def _storage_kinds(self, obj: URIRef) -> list[tuple[URIRef, URIRef]]:
        key = ("kinds", frozenset(self.kb.dataset.objects(obj, RDF.type)))
        return self._cached(key, lambda: storage_classes_for(self.kb, obj))

    # ------------------------------------------------------------------ entry point
    def interpret(self, text: str) -> Interpretation:
        """The interpretation of one request (never raises on what a person says).

        ``timing`` has the milliseconds spent parsing, grounding noun phrases, and in
        all (choosing individuals and building the goal or answer included).
        """
        began = time.perf_counter()
        self._ground_seconds = 0.0
        result = self._interpret(text)
        parsed = getattr(self, "_parse_seconds", 0.0)
        result.timing = {"parse_ms": round(parsed * 1000, 3),
                         "ground_ms": round(self._ground_seconds * 1000, 3),
                         "total_ms": round((time.perf_counter() - began) * 1000, 3)}
        return result

    def _interpret(self, text: str) -> Interpretation:
        self._fresh()
        self._parse_seconds = 0.0
        if not isinstance(text, str) or not words_of(text):
            return Interpretation(str(text), [Step("none", status=NOT_UNDERSTOOD,
                                                   answer="You did not ask anything.")],
                                  NOT_UNDERSTOOD, "You did not ask anything.", None)
        began = time.perf_counter()
        try:
            readings = parse(text)
            self._parse_seconds = time.perf_counter() - began
        except NotUnderstood as exc:
            self._parse_seconds = time.perf_counter() - began
            answer = (f"{exc}. I understand requests such as 'bring me the milk', "
                      "'where is my cup?', 'put the cup in the dishwasher', 'tidy up the "
                      "kitchen', 'throw away all the bottles' or 'count the cans'.")
            return Interpretation(text, [Step("none", status=NOT_UNDERSTOOD, answer=answer)],
                                  NOT_UNDERSTOOD, answer, None)
        best: list[Step] | None = None
        best_score = -math.inf
        for reading in readings:
            steps = self._reading(reading)
            score = sum(s.score for s in steps)
            if score > best_score + 1e-9:
                best, best_score = steps, score
        assert best is not None
        return self._combine(text, best, len(readings))

    def _combine(self, text: str, steps: list[Step], readings: int) -> Interpretation:
        order = (NOT_UNDERSTOOD, UNKNOWN, IMPOSSIBLE, AMBIGUOUS, SEARCH, NEGATED, OK)
        status = min((s.status for s in steps), key=order.index)
        goals = [s.goal for s in steps if s.goal]
        if status in BAD_INPUT or status == IMPOSSIBLE:
            goal = None
        elif len(goals) == 1:
            goal = goals[0]
        elif goals:
            goal = "(then " + " ".join(g if g.startswith("(") or g == "tidy" else f"({g})"
                                       for g in goals) + ")"
        else:
            goal = None
        if len(steps) == 1:
            answer = steps[0].answer
        else:
            answer = " ".join(f"{n}. {s.answer}" for n, s in enumerate(steps, 1))
        return Interpretation(text, steps, status, answer, goal, readings)

    def _reading(self, clauses: list[Clause]) -> list[Step]:
        steps: list[Step] = []
        context: list[Grounded] = []
        for clause in clauses:
            step = self._step(clause, context)
            if step.objects:
                context = step.objects
            steps.append(step)
        return steps

    # ------------------------------------------------------------------ grounding
    def _ground(self, phrase: Phrase, role: str, context: list[Grounded],
                head: str | None = None) -> Grounded:
        """Ground a phrase as an object (role ``object``), a receptacle (``target``) or a
        room or piece of furniture (``area``)."""
        began = time.perf_counter()
        try:
            return self._ground_phrase(phrase, role, context, head)
        finally:
            self._ground_seconds += time.perf_counter() - began

    def _ground_phrase(self, phrase: Phrase, role: str, context: list[Grounded],
                       head: str | None) -> Grounded:
        if phrase.pronoun:
            if context:
                inherited = context[0]
                named = _join([local_name(str(i)) for i in inherited.individuals])
                grounded = Grounded(phrase.said(), inherited.cls, list(inherited.individuals),
                                    inherited.confidence, f"'{phrase.said()}' is "
                                    f"{named or inherited.phrase}, named before")
                grounded.candidates = list(inherited.individuals or inherited.candidates)
                return grounded
            return Grounded(phrase.said(), reason=f"nothing was named before that "
                                                  f"'{phrase.said()}' could be")
        text = phrase.text
        if head and any(w in ("one", "ones") for w in text.split()):
            text = " ".join(head if w in ("one", "ones") else w for w in text.split())
        if phrase.location is not None:
            relation, where = phrase.location
            said = {"to": "in", "from": "on"}.get(relation) or RELATION_WORDS.get(relation,
                                                                             "in")
            text = f"{text} {said} {where.text}"
        if phrase.everything:
            return self._everything(phrase)
        if phrase.odd:
            return Grounded(phrase.said(), reason="a direction is no part of a noun phrase")
        within = {"object": OBJECTS, "target": None, "area": None, "thing": None}[role]
        analysis = self._classes(_without_quantity(text), within)
        if not analysis.groundings and within is not None:
            analysis = self._classes(_without_quantity(text), None)
        classes = analysis.groundings
        found = [c for c in self._individuals(_without_quantity(text))
                 if self._fits_role(c.iri, role)]
        if classes and found:
            # individuals of a weaker reading ("a drink of water": the milk is a drink, but
            # water was asked for) are not meant
            best = classes[0]
            found = [c for c in found if c.confidence >= 0.9 * best.confidence
                     or (c.cls is not None and is_a(self.kb, c.cls, best.cls))]
        grounded = Grounded(phrase.said())
        if classes:
            grounded.cls, grounded.confidence = classes[0].cls, classes[0].confidence
            grounded.reason = classes[0].reason
            grounded.alternatives = [(g.cls, g.confidence) for g in classes[1:4]]
        if found:
            top = found[0].confidence
            kept = [c for c in found if c.confidence >= TIE * top]
            grounded.candidates = [c.iri for c in kept]
            grounded.confidence = top
            if not classes or not any(is_a(self.kb, c.cls, grounded.cls) for c in kept
                                      if c.cls is not None):
                grounded.cls = kept[0].cls
            grounded.reason = kept[0].reason
        elif not classes:
            grounded.reason = analysis.note
        else:
            source = phrase.location is not None and phrase.location[0] == "from"
            grounded.misses = self._place_missed(text, role, source)
        return grounded

    def _place_missed(self, text: str, role: str, source: bool = False) -> str:
        """For a phrase with a stated place that holds for none: what there is instead."""
        words = [w for w in words_of(_without_quantity(text))]
        target, relation, landmark = split_relation(words)
        if relation is None:
            return ""
        others = [c.iri for c in self._individuals(" ".join(target))
                  if self._fits_role(c.iri, role)]
        if not others:
            return ""
        noun = _head(" ".join(target))
        said = f"{len(others)} {plural(noun) if len(others) > 1 else noun}"
        where = " ".join(landmark)
        if not self._individuals(where):
            return f"I see {said}, but there is no {_head(where)} here"
        how = "in or on" if source else RELATION_WORDS.get(relation, relation)
        return (f"I see {said}, but none is {how} "
                f"{_strip_det(where) and 'the ' + _strip_det(where)}")

    def _fits_role(self, iri: URIRef, role: str) -> bool:
        if role == "object":
            return iri in self._movable
        if role == "target":
            return iri not in self._movable
        if role == "thing":
            return True
        return iri not in self._movable

    def _everything(self, phrase: Phrase) -> Grounded:
        members = sorted(self._movable, key=str)
        reason = "every movable object of the map"
        if phrase.location is not None:
            relation, where = phrase.location
            places = self._individuals(where.text)
            if places:
                place = places[0].iri
                members = [m for m in members if self._at(m, relation, place)]
                reason = f"every movable object {relation} {local_name(str(place))}"
            else:
                members = []
                reason = f"nothing is called '{where.text}' here"
        grounded = Grounded(phrase.said(), HOMEKB.EverydayObject, [], 1.0, reason)
        grounded.candidates = members
        return grounded

    def _at(self, obj: URIRef, relation: str, place: URIRef) -> bool:
        if (obj, HOMEKB.inRoom, place) in self.kb.dataset:
            return True
        for prop in ((IN,) if relation == "in" else (ON, IN)):
            for where in self.kb.derived.objects(obj, prop):
                if where == place or (isinstance(where, URIRef)
                                      and place in wholes(self.kb, where)):
                    return True
        return False

    # ------------------------------------------------------------------ choosing
    def _distance(self, iri: URIRef, origin: Sequence[float] | None = None) -> float:
        pose = self.kb.pose(iri)
        origin = origin if origin is not None else self.start
        if pose is None or origin is None:
            return math.inf
        return math.hypot(float(pose[0, 3]) - origin[0], float(pose[1, 3]) - origin[1])

    def _nearest(self, candidates: list[URIRef], origin: Sequence[float] | None = None
                 ) -> list[URIRef]:
        return sorted(candidates, key=lambda i: (self._distance(i, origin), str(i)))

    def _select(self, phrase: Phrase, grounded: Grounded, step: Step,
                prefer: Callable[[URIRef], bool] | None = None, why: str = "") -> None:
        """Which of the candidates are meant, by the quantifier and the number; ``prefer``
        ranks some first (``why`` says which, for the answer)."""
        candidates = self._nearest(grounded.candidates)
        if prefer is not None:
            candidates = sorted(candidates, key=lambda i: not prefer(i))
        if not candidates:
            return
        if phrase.everything or phrase.quant == "all" or self._plural(phrase):
            if phrase.number is not None:
                grounded.individuals = candidates[:phrase.number]
            else:
                grounded.individuals = candidates
            return
        if phrase.quant == "number" and phrase.number is not None:
            grounded.individuals = candidates[:phrase.number]
            if len(candidates) < phrase.number:
                step.notes.append(f"you asked for {phrase.number}, there are only "
                                  f"{len(candidates)}")
            return
        if phrase.quant == "random":
            grounded.individuals = [self.random.choice(sorted(candidates, key=str))]
            step.notes.append(f"picked {local_name(str(grounded.individuals[0]))} at random "
                              f"of {len(candidates)}")
            return
        if len(candidates) == 1 or phrase.quant == "any" or not phrase.definite:
            grounded.individuals = candidates[:1]
            return
        # "the cup" and there are several: ambiguous
        names = [f"{local_name(str(c))} ({self.words.place(c)})" for c in candidates]
        if self.choose is not None:
            chosen = self.choose(f"Which {_head(phrase.text)} do you mean: {_join(names, 'or')}?",
                                 candidates)
            grounded.individuals = [chosen]
            return
        grounded.individuals = candidates[:1]
        step.status = AMBIGUOUS
        extra = "" if self.start is None else ", the nearest to me"
        if prefer is not None and prefer(candidates[0]):
            extra = f", the nearest {why}" if self.start is not None else f", {why}"
        step.notes.append(f"there are {len(candidates)} {plural(_head(phrase.text))} "
                          f"({_join(names)}); I took {local_name(str(candidates[0]))}"
                          f"{extra}")

    def _plural(self, phrase: Phrase) -> bool:
        words = _without_quantity(phrase.text).split()
        content = [w for w in words if w not in ("the", "my", "your", "our", "his", "her",
                                                 "their", "its", "these", "those")]
        if not content:
            return False
        if words and words[0] in ("these", "those"):
            return True
        # the head noun is the last word before any place ("cups on the table")
        cut = next((k for k, w in enumerate(content) if w in _PLACE_WORDS), len(content))
        head = content[cut - 1] if cut else content[-1]
        return self.lexicon.lemma(head) != head

    # ------------------------------------------------------------------ one clause
    def _step(self, clause: Clause, context: list[Grounded]) -> Step:
        step = Step(clause.intent)
        head = None
        if clause.objects and not clause.objects[0].everything:
            head = _head(clause.objects[0].text)
        # finding, counting and asking may be about furniture too ("where is the top drawer")
        role = "thing" if clause.intent in ("find", "count", "query") else "object"
        for phrase in clause.objects:
            if clause.source is not None and phrase.location is None:
                # "the cup from the kitchen", "the plate from the table": in or on it
                phrase.location = ("from", clause.source)
            step.objects.append(self._ground(phrase, role, context, head))
        for phrase in clause.excepted:
            step.excepted.append(self._ground(phrase, "object", context, head))
        excluded = self._excluded(step)
        for g in step.excepted:
            g.individuals = list(g.candidates)
        for g in step.objects:
            g.candidates = [c for c in g.candidates if c not in excluded]
        step.score = sum(_score(g) for g in step.objects + step.excepted)
        if clause.target is not None:
            step.target = self._ground(clause.target, "target", context, head)
            step.relation = clause.relation
            step.score += _score(step.target)
        if clause.area is not None:
            step.target = self._ground(clause.area, "area", context, head)
            step.score += _score(step.target)
        if clause.negated:
            return self._negated(clause, step)
        getattr(self, "_" + clause.intent.replace("-", "_"))(clause, step)
        # a reading that leads nowhere loses against one that works
        step.score -= {UNKNOWN: 3.0, IMPOSSIBLE: 2.0}.get(step.status, 0.0)
        if step.notes and step.status in (OK, AMBIGUOUS, SEARCH):
            step.answer = (step.answer + " (" + "; ".join(step.notes) + ")").strip()
        return step

    def _missing(self, step: Step, phrases: Sequence[Phrase], *, search: bool = False
                 ) -> bool:
        """Mark the step when an object phrase meant nothing; True when the step ends."""
        for phrase, grounded in zip(phrases, step.objects, strict=False):
            if grounded.individuals or grounded.candidates:
                continue
            said = _without_quantity(phrase.said())
            if grounded.misses:
                step.status = UNKNOWN
                step.answer = grounded.misses + "."
                return True
            if search and grounded.cls is not None and grounded.confidence >= KNOWN:
                step.status = SEARCH
                step.search.append({"phrase": said, "class": str(grounded.cls),
                                    "confidence": grounded.confidence})
                continue
            step.status = UNKNOWN
            noun = _head(said) if phrase.everything is False else "things"
            nearest = ""
            if grounded.cls is not None:
                nearest = (f" (the nearest thing I know is {self.lexicon.name(grounded.cls)},"
                           f" {short(str(grounded.cls))}, with confidence "
                           f"{grounded.confidence:.2f}: {grounded.reason})")
            elif grounded.reason:
                nearest = f" ({grounded.reason})"
            if phrase.pronoun:
                step.answer = f"I don't know what '{said}' means here: {grounded.reason}."
            elif phrase.everything:
                step.answer = f"I don't see anything there: {grounded.reason}."
            else:
                noun = noun if self._plural(phrase) else plural(noun)
                step.answer = f"I don't see any {noun} here{nearest}."
            return True
        return False

    def _negated(self, clause: Clause, step: Step) -> Step:
        step.negated, step.intent, step.status = clause.intent, "none", NEGATED
        what = _join([g.phrase for g in step.objects]) or "that"
        verbs = {"dispose": "throw {} away", "bring": "bring {}", "find": "look for {}",
                 "put": "move {}", "put-away": "put {} away", "tidy": "tidy up",
                 "count": "count {}", "weigh": "weigh {}", "query": "look {} up"}
        step.answer = f"All right, I won't {verbs[clause.intent].format(what)}."
        for g in step.objects:
            g.individuals = self._nearest(g.candidates)[:1] if not g.individuals else \
                g.individuals
        return step

    # ------------------------------------------------------------------ intents
    def _bring(self, clause: Clause, step: Step) -> None:
        for phrase, g in zip(clause.objects, step.objects, strict=False):
            self._select(phrase, g, step)
        if self._missing(step, clause.objects, search=True):
            return
        names = [n for g in step.objects for n in self._goal_names(g)]
        if clause.form == "pick":
            objects = [i for g in step.objects for i in g.individuals]
            if not objects:
                self._missing(step, clause.objects)
                return
            step.goal = f"(holding {local_name(str(objects[0]))})"
            step.answer = f"I'll pick up {self.words.name(objects[0])}."
            if len(objects) > 1:
                step.notes.append("I have one hand: I'll pick up one thing")
            return
        step.goal = names and " ".join(f"bring {n}" for n in names[:1]) or None
        if len(names) > 1:
            step.goal = "(then " + " ".join(f"(bring {n})" for n in names) + ")"
        parts, missing = [], []
        for g in step.objects:
            if g.individuals:
                parts += [f"{self.words.name(i)}, {self.words.place(i)}" for i in g.individuals]
            else:
                missing.append(f"I don't see any {self.lexicon.name(g.cls)} in the map "
                               f"({short(str(g.cls))}, confidence {g.confidence:.2f}); I'll "
                               "search for it and bring it to you")
        sentences = ["I'll bring you " + _join(parts)] if parts else []
        step.answer = ". ".join(sentences + missing) + "."

    def _goal_names(self, g: Grounded) -> list[str]:
        if g.individuals:
            return [local_name(str(i)) for i in g.individuals]
        return [short(str(g.cls))] if g.cls is not None else []

    def _find(self, clause: Clause, step: Step) -> None:
        for phrase, g in zip(clause.objects, step.objects, strict=False):
            self._select(phrase, g, step)
        if self._missing(step, clause.objects, search=True):
            return
        # furniture does not move: the map says where it is; things are searched for
        fixed = [i for g in step.objects for i in g.individuals if i not in self._movable]
        movable = [[i for i in g.individuals if i in self._movable] for g in step.objects]
        names = [local_name(str(i)) for found in movable for i in found]
        names += [short(str(g.cls)) for g in step.objects if not g.individuals and g.cls]
        if names:
            step.goal = f"find {names[0]}" if len(names) == 1 else \
                "(then " + " ".join(f"(find {n})" for n in names) + ")"
        parts = [f"{self.words.name(i)} is {self.words.place(i, rooms_first=True)}"
                 for i in fixed]
        for g, found in zip(step.objects, movable, strict=True):
            for i in found:
                parts.append(f"{self.words.name(i)} was last seen {self.words.place(i)}")
                step.search.append({"phrase": g.phrase, "individual": str(i),
                                    "class": None if g.cls is None else str(g.cls),
                                    "confidence": g.confidence})
            if not g.individuals:
                said = _strip_det(_without_quantity(g.phrase))
                phrase = next((p for p in clause.objects if p.said() == g.phrase), None)
                what = f"any {said}" if phrase is not None and self._plural(phrase) else \
                    _article(g.phrase)
                parts.append(f"I don't see {what} in the map; I'll search for it as "
                             f"{short(str(g.cls))} (confidence {g.confidence:.2f})")
        step.answer = _capital(_join(parts)) + "."

    def _put(self, clause: Clause, step: Step) -> None:
        for phrase, g in zip(clause.objects, step.objects, strict=False):
            self._select(phrase, g, step)
        if self._missing(step, clause.objects):
            return
        objects = [i for g in step.objects for i in g.individuals]
        if not self._receptacle(clause, step, objects):
            return
        target = step.target.individuals[0]  # type: ignore[union-attr]
        if target in self._rooms:
            self._put_in_room(step, objects, target)
            return
        relation = self._relation(step.relation, target)
        if relation is None:
            step.status = IMPOSSIBLE
            step.answer = (f"I can put things in or on something, not "
                           f"{RELATION_WORDS.get(step.relation or '', step.relation)} it.")
            return
        step.relation = relation
        atoms = []
        for obj in objects:
            problem = self._fit_problem(obj, target) if relation == "in" else None
            if problem:
                step.status = IMPOSSIBLE
                step.answer = f"{_capital(self.words.name(obj))} does not fit: {problem}."
                return
            atoms.append(f"({relation} {local_name(str(obj))} {local_name(str(target))})")
            kinds = self._storage_kinds(obj)
            if kinds and not any(p == target for p, _ in self._storage(obj)):
                step.notes.append(f"{local_name(str(obj))} is usually kept in a "
                                  + " or ".join(sorted({self.lexicon.name(c)
                                                        for c, _ in kinds})))
        step.goal = atoms[0] if len(atoms) == 1 else "(and " + " ".join(atoms) + ")"
        step.answer = (f"I'll put {_join([self.words.name(o) for o in objects])} {relation} "
                       f"{self.words.name(target)}.")

    def _put_in_room(self, step: Step, objects: list[URIRef], room: URIRef) -> None:
        """Into a room: a storage place for the object there, else a table or counter."""
        furniture = sorted((f for f in self.kb.dataset.subjects(HOMEKB.inRoom, room)
                            if isinstance(f, URIRef) and f not in self._movable), key=str)
        surfaces = [f for f in furniture if not relations_of(self.kb).is_container(f)
                    and any(is_a(self.kb, t, c) for t in self.kb.map.objects(f, RDF.type)
                            for c in (KNOWROB["Table-PieceOfFurniture"], KNOWROB.CounterTop))]
        atoms, chosen = [], []
        for obj in objects:
            name = local_name(str(obj))
            options = [f"(in {name} {local_name(str(p))})" if relations_of(self.kb)
                       .is_container(p) else f"(on {name} {local_name(str(p))})"
                       for p in self._specific_storage(obj)
                       if p in furniture and not self._fit_problem(obj, p)]
            if options:
                chosen.append(f"{name} to where it belongs there")
            else:
                options = [f"(on {name} {local_name(str(p))})" for p in surfaces]
                chosen.append(f"{name} onto a table there")
            if not options:
                step.status = IMPOSSIBLE
                step.answer = (f"{_capital(self.words.name(room))} has no place for "
                               f"{self.words.name(obj)}: no storage place for it, no table.")
                return
            atoms.append(options[0] if len(options) == 1 else "(or " + " ".join(options) + ")")
        step.relation = "in"
        step.goal = atoms[0] if len(atoms) == 1 else "(and " + " ".join(atoms) + ")"
        step.answer = f"I'll take {_join(chosen)}, in {self.words.name(room)}."

    def _relation(self, relation: str | None, target: URIRef) -> str | None:
        container = relations_of(self.kb).is_container(target)
        if relation in ("in", "to"):
            return "in" if container else "on"
        if relation == "on":
            return "on"
        return None

    def _receptacle(self, clause: Clause, step: Step, objects: list[URIRef]) -> bool:
        """Choose the target individual: the one the objects fit, nearest to them."""
        target = step.target
        assert target is not None and clause.target is not None
        if not target.candidates:
            step.status = UNKNOWN
            said = clause.target.said()
            if target.cls is not None and target.confidence >= KNOWN:
                step.answer = (f"There is no {_head(_without_quantity(said))} here "
                               f"({short(str(target.cls))}) to put it {clause.relation_words}.")
            else:
                step.answer = (f"I don't know what '{said}' is"
                               + (f": {target.reason}" if target.reason else "") + ".")
            return False
        origin = None
        if objects:
            pose = self.kb.pose(objects[0])
            if pose is not None:
                origin = (float(pose[0, 3]), float(pose[1, 3]))
        ranked = self._nearest(target.candidates, origin)
        if len(ranked) > 1:
            fitting = [c for c in ranked if all(not self._fit_problem(o, c) for o in objects)
                       or not relations_of(self.kb).is_container(c)]
            chosen = (fitting or ranked)[0]
            if self.choose is not None and clause.target.definite:
                chosen = self.choose(f"Which {_head(clause.target.text)} do you mean: "
                                     f"{_join([local_name(str(c)) for c in ranked], 'or')}?",
                                     ranked)
            elif clause.target.definite:
                step.status = AMBIGUOUS if step.status == OK else step.status
                step.notes.append(f"there are {len(ranked)} {plural(_head(clause.target.text))}"
                                  f" ({_join([local_name(str(c)) for c in ranked])}); I took "
                                  f"{local_name(str(chosen))}, the nearest one "
                                  f"{'it fits into' if fitting else ''}".rstrip())
            target.individuals = [chosen]
        else:
            target.individuals = ranked
        return True

    def _fit_problem(self, obj: URIRef, container: URIRef) -> str:
        if not relations_of(self.kb).is_container(container):
            return ""
        if object_size(self.kb, obj) is None or object_size(self.kb, container) is None:
            return ""
        answer = self._cached(("fit", obj, container), lambda: fits(self.kb, obj, container))
        return "" if answer.fits else answer.reason

    def _in_place(self, obj: URIRef) -> bool:
        allowed = {p for p, _ in self._storage(obj)}
        if not allowed:
            return False
        where: set = set()
        for prop in (IN, ON):
            for place in self.kb.derived.objects(obj, prop):
                where.add(place)
                where.update(wholes(self.kb, place))  # type: ignore[arg-type]
        return bool(where & allowed)

    def _away_formula(self, obj: URIRef) -> tuple[str | None, str]:
        """``(or (in o p1) ...)`` over the storage places ``obj`` fits, or why none."""
        places = self._specific_storage(obj)
        name = local_name(str(obj))
        if not places:
            kinds = self._storage_kinds(obj)
            if kinds:
                return None, (f"{name} belongs in a "
                              + " or ".join(sorted({self.lexicon.name(c) for c, _ in kinds}))
                              + ", and this home has none")
            return None, f"I know no place where {name} belongs"
        options, reasons = [], []
        for place in sorted(places, key=lambda p: (self._distance(p, self._xy(obj)), str(p))):
            problem = self._fit_problem(obj, place)
            if problem:
                reasons.append(problem)
                continue
            relation = "in" if relations_of(self.kb).is_container(place) else "on"
            options.append(f"({relation} {name} {local_name(str(place))})")
        if not options:
            return None, f"{name} fits none of its storage places: " + "; ".join(reasons)
        return (options[0] if len(options) == 1 else "(or " + " ".join(options) + ")"), ""

    def _xy(self, obj: URIRef) -> tuple[float, float] | None:
        pose = self.kb.pose(obj)
        return None if pose is None else (float(pose[0, 3]), float(pose[1, 3]))

    def _excluded(self, step: Step) -> set[URIRef]:
        out: set[URIRef] = set()
        for g in step.excepted:
            out.update(g.candidates or g.individuals)
        return out

    def _put_away(self, clause: Clause, step: Step) -> None:
        for phrase, g in zip(clause.objects, step.objects, strict=False):
            self._select(phrase, g, step, prefer=lambda i: not self._in_place(i),
                         why="one out of place")
        for phrase, g in zip(clause.excepted, step.excepted, strict=False):
            g.individuals = list(g.candidates)
            if not g.candidates:
                noun = _head(_without_quantity(g.phrase))
                step.notes.append(f"there are no {noun if self._plural(phrase) else plural(noun)}"
                                  f" here to leave out")
        if self._missing(step, clause.objects):
            return
        excluded = self._excluded(step)
        everything = any(p.everything for p in clause.objects)
        if everything and not excluded and all(p.location is None for p in clause.objects):
            for g in step.objects:
                g.individuals = []
            step.goal = "tidy"
            step.answer = "I'll put everything that is out of place where it belongs."
            return
        self._away_goal(step, [i for g in step.objects for i in g.individuals
                               if i not in excluded], everything, excluded)

    def _away_goal(self, step: Step, objects: list[URIRef], only_misplaced: bool,
                   excluded: set[URIRef], where: str = "") -> None:
        parts, done, impossible = [], [], []
        for obj in objects:
            if self._in_place(obj):
                done.append(obj)
                continue
            formula, why = self._away_formula(obj)
            if formula is None:
                if not only_misplaced or self._storage_kinds(obj):
                    impossible.append(why)
                continue
            parts.append((obj, formula))
        leave = (f", leaving out {_join([local_name(str(e)) for e in sorted(excluded, key=str)])}"
                 if excluded else "")
        if not parts:
            if impossible:
                step.status = IMPOSSIBLE
                step.answer = _capital("; ".join(impossible)) + "."
            else:
                step.answer = (f"Everything{where} is already where it belongs{leave}." if
                               only_misplaced else _capital(_join(
                                   [local_name(str(o)) for o in done])) +
                               (" is" if len(done) == 1 else " are") +
                               " already where " + ("it belongs." if len(done) == 1 else
                                                    "they belong."))
            return
        formulas = [f for _, f in parts]
        for g in step.objects:
            if g.cls == HOMEKB.EverydayObject and not g.phrase.startswith(("the ", "a ")):
                g.individuals = [o for o, _ in parts]
        step.goal = formulas[0] if len(formulas) == 1 else "(and " + " ".join(formulas) + ")"
        step.answer = (f"I'll put {_join([local_name(str(o)) for o, _ in parts])} where "
                       f"{'it belongs' if len(parts) == 1 else 'they belong'}{leave}.")
        if done and not only_misplaced:
            step.notes.append(_join([local_name(str(o)) for o in done]) + " already "
                              + ("is" if len(done) == 1 else "are") + " in place")
        for why in impossible:
            step.notes.append(why)

    def _tidy(self, clause: Clause, step: Step) -> None:
        excluded = self._excluded(step)
        area = step.target
        if area is None:
            if not excluded:
                step.goal = "tidy"
                step.answer = "I'll tidy up: everything out of place goes where it belongs."
                return
            objects = sorted(self._movable, key=str)
            self._away_goal(step, [o for o in objects if o not in excluded], True, excluded)
            return
        if not area.candidates:
            step.status = UNKNOWN
            step.answer = f"I don't know a place called '{area.phrase}' here."
            return
        place = area.candidates[0]
        area.individuals = [place]
        relation = "in" if place in self._rooms or relations_of(self.kb).is_container(place) \
            else "on"
        objects = [o for o in sorted(self._movable, key=str)
                   if self._at(o, relation, place) and o not in excluded]
        step.notes.append(f"homekb's tidy goal covers the whole home; for "
                          f"{self.words.name(place)} the goal lists its objects that are out "
                          f"of place")
        self._away_goal(step, objects, True, excluded, where=f" {relation} "
                        f"{self.words.name(place)}")

    def _bins(self) -> list[URIRef]:
        bins = lexicon(self.kb).descendants([HOMEKB.Bin, KNOWROB.TrashContainer])
        return sorted({s for b in bins for s in self.kb.map.subjects(RDF.type, b)
                       if isinstance(s, URIRef)}, key=str)

    def _dispose(self, clause: Clause, step: Step) -> None:
        for phrase, g in zip(clause.objects, step.objects, strict=False):
            self._select(phrase, g, step)
        if self._missing(step, clause.objects):
            return
        objects = [i for g in step.objects for i in g.individuals]
        if clause.target is not None:
            if not self._receptacle(clause, step, objects):
                return
            chosen_bin = step.target.individuals[0]  # type: ignore[union-attr]
            if chosen_bin not in self._bins():
                # "recycle everything on the table": the table is where, not where to
                step.score -= 1.0
                step.status = IMPOSSIBLE
                step.answer = (f"{_capital(self.words.name(chosen_bin))} is no bin: I throw "
                               f"things into bins.")
                return
            for obj in objects:
                kinds = self._storage_kinds(obj)
                if kinds and not any(p == chosen_bin for p, _ in self._storage(obj)):
                    step.notes.append(f"{local_name(str(obj))} belongs in a " + " or ".join(
                        sorted({self.lexicon.name(c) for c, _ in kinds})))
            bins_for = {o: [chosen_bin] for o in objects}
        else:
            bins = self._bins()
            if not bins:
                step.status = IMPOSSIBLE
                step.answer = (f"There is no bin in this home to throw "
                               f"{_join([self.words.name(o) for o in objects])} into.")
                return
            bins_for = {}
            for obj in objects:
                own = [p for p in self._specific_storage(obj) if p in bins]
                general = [b for b in bins if any(
                    is_a(self.kb, t, KNOWROB.TrashContainer)
                    for t in self.kb.map.objects(b, RDF.type))]
                bins_for[obj] = own or general
                if not own and not general:
                    step.status = IMPOSSIBLE
                    step.answer = (f"There is no bin for {self.words.name(obj)} here (the "
                                   f"bins: {_join([local_name(str(b)) for b in bins])}).")
                    return
        atoms = []
        for obj in objects:
            options = [b for b in bins_for[obj] if not self._fit_problem(obj, b)]
            if not options:
                step.status = IMPOSSIBLE
                reasons = "; ".join(self._fit_problem(obj, b) for b in bins_for[obj])
                step.answer = f"{_capital(self.words.name(obj))} fits no bin: {reasons}."
                return
            name = local_name(str(obj))
            parts = [f"(in {name} {local_name(str(b))})" for b in options]
            atoms.append(parts[0] if len(parts) == 1 else "(or " + " ".join(parts) + ")")
        step.goal = atoms[0] if len(atoms) == 1 else "(and " + " ".join(atoms) + ")"
        chosen = sorted({local_name(str(b)) for o in objects for b in bins_for[o]})
        step.answer = (f"I'll throw {_join([local_name(str(o)) for o in objects])} into "
                       f"{_join(chosen, 'or')}.")
        if step.target is None and chosen:
            first = bins_for[objects[0]][0]
            step.target = Grounded("bin", next(iter(self.kb.map.objects(first, RDF.type)),
                                               None), [first], 1.0, "the bin it belongs in")

    def _count(self, clause: Clause, step: Step) -> None:
        lines = []
        total = 0
        for phrase, g in zip(clause.objects, step.objects, strict=False):
            g.individuals = self._nearest(g.candidates)
            total += len(g.individuals)
            noun = _without_quantity(phrase.said())
            noun = noun if self._plural(phrase) else plural(_head(noun))
            if phrase.everything:
                noun = "things"
            where = ""
            if phrase.location is not None:
                where = f" {RELATION_WORDS.get(phrase.location[0], 'at')} " \
                        f"{phrase.location[1].text}"
            if not g.individuals:
                if g.cls is None or g.confidence < KNOWN:
                    self._missing(step, [phrase])
                    return
                missing = g.misses.split(", but ")[-1] if "there is no" in g.misses else ""
                lines.append(f"I see no {_strip_det(noun)}{where}"
                             + (f" ({missing})" if missing else ""))
            else:
                count = len(g.individuals)
                word = _strip_det(noun) if count != 1 else _head(_strip_det(noun))
                word = word if count != 1 else _singular_word(self, word)
                lines.append(f"there {'is' if count == 1 else 'are'} {count} {word}{where}: "
                             + _join([local_name(str(i)) for i in g.individuals]))
        step.query = {"count": total}
        step.answer = _capital("; ".join(lines)) + "."

    def _weigh(self, clause: Clause, step: Step) -> None:
        for phrase, g in zip(clause.objects, step.objects, strict=False):
            self._select(phrase, g, step)
        if self._missing(step, clause.objects):
            return
        obj = step.objects[0].individuals[0]
        mass = self.kb.value(obj, KNOWROB.massOfObject)
        step.goal = f"(holding {local_name(str(obj))})"
        try:
            kg = float(mass)  # type: ignore[arg-type]
        except (TypeError, ValueError):
            kg = None
        step.query = {"object": str(obj), "mass_kg": kg}
        if kg is not None:
            step.answer = f"{_capital(self.words.name(obj))} weighs {kg:g} kg, says the map."
        else:
            step.answer = (f"The map does not say how heavy {self.words.name(obj)} is; I'll "
                           f"pick it up to weigh it.")

    def _query(self, clause: Clause, step: Step) -> None:
        getattr(self, "_" + (clause.form or "exists"))(clause, step)

    def _contents(self, clause: Clause, step: Step) -> None:
        step.objects = []
        target = step.target
        assert target is not None
        if not target.candidates:
            step.status = UNKNOWN
            step.answer = f"I don't know a '{target.phrase}' here."
            return
        place = self._nearest(target.candidates)[0]
        target.individuals = [place]
        relation = clause.relation if clause.relation in ("in", "on") else "in"
        inside = sorted({o for o in self._movable if self._at(o, relation, place)}, key=str)
        step.query = {"place": str(place), "relation": relation,
                      "objects": [str(o) for o in inside]}
        if len(target.candidates) > 1 and clause.target is not None and clause.target.definite:
            step.status = AMBIGUOUS
            step.notes.append(f"I looked at {local_name(str(place))}, the nearest of "
                              f"{_join([local_name(str(c)) for c in target.candidates])}")
        if inside:
            step.answer = (f"{_capital(relation)} {self.words.name(place)}: "
                           f"{_join([local_name(str(o)) for o in inside])}.")
        else:
            step.answer = f"There is nothing {relation} {self.words.name(place)}."

    def _exists(self, clause: Clause, step: Step) -> None:
        found = []
        for phrase, g in zip(clause.objects, step.objects, strict=False):
            g.individuals = self._nearest(g.candidates)
            found += g.individuals
            if not g.individuals and (g.cls is None or g.confidence < KNOWN):
                self._missing(step, [phrase])
                return
        said = _join([_strip_det(_without_quantity(p.said())) for p in clause.objects])
        where = "here"
        located = next((p.location for p in clause.objects if p.location), None)
        if located is not None:
            where = f"{RELATION_WORDS.get(located[0], 'at')} {located[1].text}"
        step.query = {"exists": bool(found), "objects": [str(i) for i in found]}
        if found:
            step.answer = "Yes: " + _join([f"{local_name(str(i))} {self.words.place(i)}"
                                           for i in found]) + "."
        else:
            step.answer = f"No, I don't see any {said} {where}."

    def _check(self, clause: Clause, step: Step) -> None:
        target = step.target
        assert target is not None and clause.target is not None
        for g in step.objects:
            g.individuals = self._nearest(g.candidates)
        if all(not g.individuals and not g.misses and g.cls is not None
               and g.confidence >= KNOWN for g in step.objects):
            said = _join([_strip_det(_without_quantity(p.said())) for p in clause.objects])
            step.query = {"holds": False, "objects": []}
            step.answer = f"No, I don't see any {said} in the map."
            return
        if self._missing(step, clause.objects):
            return
        if not target.candidates:
            step.status = UNKNOWN
            step.answer = f"I don't know a '{target.phrase}' here."
            return
        relation = clause.relation if clause.relation in ("in", "on") else "in"
        objects = [i for g in step.objects for i in g.individuals]
        holding = [o for o in objects if any(self._at(o, relation, p)
                                             for p in target.candidates)]
        target.individuals = sorted({p for o in holding for p in target.candidates
                                     if self._at(o, relation, p)}, key=str)
        step.query = {"holds": bool(holding), "objects": [str(o) for o in holding]}
        if holding:
            step.answer = "Yes: " + _join([f"{local_name(str(o))} is {self.words.place(o)}"
                                           for o in holding]) + "."
        else:
            step.answer = "No: " + _join([f"{local_name(str(o))} is {self.words.place(o)}"
                                          for o in objects[:3]]) + "."


# ====================================================================== helpers
_QUANTITY = ("all of", "both of", "one of", "any of", "some of", "a couple of", "a few", "all",
             "every", "each", "both", "any", "some", "several", "a random", "random")
_PLACE_WORDS = frozenset("""in into inside on onto under underneath below beneath above over
behind beside next near by at from of left right front""".split())


def _without_quantity(text: str) -> str:
    for q in _QUANTITY:
        if text == q or text.startswith(q + " "):
            return text[len(q):].strip()
    return text


def _strip_det(text: str) -> str:
    words = text.split()
    while words and words[0] in ("the", "my", "your", "our", "his", "her", "their", "its",
                                 "these", "those", "this", "that", "a", "an"):
        words = words[1:]
    return " ".join(words)


def _head(text: str) -> str:
    words = _strip_det(_without_quantity(text)).split()
    cut = next((k for k, w in enumerate(words) if w in _PLACE_WORDS and k > 0), len(words))
    return " ".join(words[:cut]) or text


def _singular_word(interpreter: Interpreter, noun: str) -> str:
    head, _, last = noun.rpartition(" ")
    return f"{head} {interpreter.lexicon.lemma(last)}".strip()


def _article(phrase: str) -> str:
    words = _strip_det(_without_quantity(phrase))
    return f"{'an' if words[:1] in tuple('aeiou') else 'a'} {words}" if words else phrase


def _capital(text: str) -> str:
    return text[:1].upper() + text[1:]


def _score(g: Grounded) -> float:
    """How well a phrase grounded, for choosing among readings."""
    if g.candidates:
        return 1.0 + g.confidence
    if g.cls is not None:
        return g.confidence
    return -1.0


__all__ = ["AMBIGUOUS", "BAD_INPUT", "Grounded", "IMPOSSIBLE", "INTENTS", "Interpretation",
           "Interpreter", "KNOWN", "NEGATED", "NOT_UNDERSTOOD", "OK", "SEARCH", "Step",
           "UNKNOWN", "plural"]
