"""What an interpreted request is (homekb ask): grounded noun phrases, steps, the whole
interpretation with its goal and answer, and their JSON form."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from rdflib import URIRef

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
    #: Why each candidate fits (``reason`` is the first's): the JSON gives each
    #: individual meant its own.
    reasons: dict[URIRef, str] = field(default_factory=dict)
    alternatives: list[tuple[URIRef, float]] = field(default_factory=list)
    #: Why a phrase with a stated place meant nothing: "I see 7 cups, but none next to ..."
    misses: str = ""
    #: Individuals the phrase names that cannot play its part: furniture where a thing
    #: to carry was meant ("put the sofa in the fridge"), a thing where a place was.
    misfits: list[URIRef] = field(default_factory=list)
    #: The room or furniture a search for it is restricted to ("find a book in the
    #: kitchen"), which "it" in a later clause inherits ("... and then bring it").
    area: URIRef | None = None
    #: A pronoun with nothing named before it ("what is in it?" said first).
    unresolved: bool = False
    #: What the answer says of how the phrase was read ("there are 2 tables: ...; I took
    #: the left table, the nearest to me").
    note: str = ""

    def to_dicts(self) -> list[dict[str, Any]]:
        """One JSON entry per individual meant (one without an individual for a class)."""
        base = {"phrase": self.phrase, "class": None if self.cls is None else str(self.cls),
                "confidence": round(self.confidence, 3), "reason": self.reason,
                "other_classes": [{"class": str(c), "confidence": round(v, 3)}
                                  for c, v in self.alternatives]}
        if not self.individuals:
            return [{**base, "individual": None}]
        return [{**base, "reason": self.reasons.get(i, self.reason), "individual": str(i)}
                for i in self.individuals]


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
                "target": target_iri(self.target), "relation": self.relation,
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
        """The request's intent: its first step's that asks for something ("don't recycle
        the cans but recycle the bottles" is a dispose), else ``none``."""
        return next((s.intent for s in self.steps if s.intent != "none"), "none")

    def to_dict(self) -> dict[str, Any]:
        """The JSON form ``homekb ask --json`` prints."""
        first = next((s for s in self.steps if s.intent != "none"),
                     self.steps[0] if self.steps else Step("none"))
        return {"text": self.text, "intent": self.intent, "status": self.status,
                "objects": [d for s in self.steps for g in s.objects for d in g.to_dicts()],
                "target": target_iri(first.target),
                "except": [d for s in self.steps for g in s.excepted for d in g.to_dicts()],
                "steps": [s.to_dict() for s in self.steps], "goal": self.goal,
                "answer": self.answer,
                "negated": next((s.negated for s in self.steps if s.negated), None),
                "search": [t for s in self.steps for t in s.search],
                "query": first.query, "readings": self.readings, "timing": self.timing}


def target_iri(target: Grounded | None) -> str | None:
    if target is None:
        return None
    if target.individuals:
        return str(target.individuals[0])
    return None if target.cls is None else str(target.cls)
