"""Planning goals from what people and other commands give: formulas, placement tasks, tidy.

Three forms (:func:`parse_goal`):

- a **formula** over the household domain's predicates with KB names as
  arguments, in PDDL syntax: ``(in Cup67 Dishwasher30)``,
  ``(and (in Cup81 Drawer50) (on Book111 Shelf115))``, with ``and``, ``or``,
  ``not``. Names are resolved as ``homekb`` resolves them everywhere
  (``Cup67``, ``knowrob:Cup67`` or a full IRI); an unknown name or predicate
  raises :class:`~homekb.kb.errors.UnknownTermError` with the close matches;
  ``(open X)`` and ``(closed X)`` are accepted for ``(opened X)`` and
  ``(not (opened X))``;
- the **structured task** that ``homekb place-at`` produces
  (:meth:`homekb.kb.place_at.PlacementTask.to_dict`, as a dict, JSON text, or a
  ``.json`` file): the object in (or on) the target, and a container the task
  opens closed again afterwards;
- ``tidy``: every misplaced object into a storage place for it. Which storage
  place is left to the planner: :func:`tidy_targets` lists, for each misplaced
  object, *all* its storage places in the map, and the problem builder turns
  them into a disjunction ``(or (in o c1) (in o c2) ...)`` over those the object
  fits, so the planner picks the target that makes the cheapest plan.

"Misplaced" follows :func:`homekb.kb.verify.verify` (the tests check that both
agree); this module caches storage places per set of classes, since a home has
few kinds of object but many objects.
"""

from __future__ import annotations

import difflib
import json
import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from rdflib import RDF, URIRef

from homekb.kb.computables import IN, ON, relations_of
from homekb.kb.errors import InputError, UnknownTermError
from homekb.kb.names import resolve
from homekb.kb.namespaces import local_name
from homekb.kb.preferences import preferred_or_storage_classes, preferred_or_storage_places
from homekb.kb.store import KnowledgeBase
from homekb.kb.verify import movable_objects, placed_at, usual_places_unless_preferred

#: The goal predicates of the household domain and their arities.
GOAL_PREDICATES: dict[str, int] = {"in": 2, "on": 2, "opened": 1, "holding": 1, "hand-free": 0}
#: Friendlier spellings: name -> (domain predicate, negated).
ALIASES: dict[str, tuple[str, bool]] = {"open": ("opened", False), "closed": ("opened", True),
                                        "inside": ("in", False), "hold": ("holding", False)}
CONNECTIVES = ("and", "or", "not")


@dataclass(frozen=True)
class Atom:
    """A goal literal ``(predicate args...)``; arguments are KB IRIs."""

    predicate: str
    args: tuple[URIRef, ...]

    def __str__(self) -> str:
        return "(" + " ".join([self.predicate, *(local_name(str(a)) for a in self.args)]) + ")"


@dataclass(frozen=True)
class Not:
    """``(not f)``."""

    arg: Formula

    def __str__(self) -> str:
        return f"(not {self.arg})"


@dataclass(frozen=True)
class And:
    """``(and f ...)``."""

    args: tuple[Formula, ...]

    def __str__(self) -> str:
        return "(and " + " ".join(str(a) for a in self.args) + ")"


@dataclass(frozen=True)
class Or:
    """``(or f ...)``."""

    args: tuple[Formula, ...]

    def __str__(self) -> str:
        return "(or " + " ".join(str(a) for a in self.args) + ")"


Formula = Atom | Not | And | Or


@dataclass
class TidyTarget:
    """A misplaced object and every storage place for it in the map: ``(place, relation,
    reason class)``, relation ``in`` for a container and ``on`` for an open surface."""

    object: URIRef
    places: list[tuple[URIRef, str, URIRef]]
    located: list[tuple[str, URIRef]]


@dataclass
class Goal:
    """A parsed goal. ``kind`` is ``formula``, ``place-at`` or ``tidy``.

    For a formula or a placement task, ``formula`` holds it; for tidy, ``targets``
    lists the misplaced objects with their storage places and ``skipped`` the
    misplaced objects no plan can help (no storage place in the map, no known place
    to pick them from), each with the reason.
    """

    kind: str
    text: str
    formula: Formula | None = None
    task: dict[str, Any] | None = None
    targets: list[TidyTarget] = field(default_factory=list)
    skipped: list[tuple[URIRef, str]] = field(default_factory=list)

    def atoms(self) -> list[Atom]:
        """Every atom the formula mentions (empty for tidy)."""
        found: list[Atom] = []

        def walk(f: Formula) -> None:
            if isinstance(f, Atom):
                found.append(f)
            elif isinstance(f, Not):
                walk(f.arg)
            else:
                for a in f.args:
                    walk(a)

        if self.formula is not None:
            walk(self.formula)
        return found


# ----------------------------------------------------------------- formula syntax
_TOKEN = re.compile(r"\s*(?:(;[^\n]*)|(\()|(\))|([^\s()]+))")


def _tokens(text: str) -> list[tuple[str, int, int]]:
    """``(token, line, column)`` triples; comments (``; ...``) skipped."""
    out = []
    pos = 0
    while pos < len(text):
        match = _TOKEN.match(text, pos)
        if match is None or match.end() == pos:
            break
        pos = match.end()
        if match.group(1):
            continue
        tok = match.group(2) or match.group(3) or match.group(4)
        if tok is None:
            continue
        start = match.start(2) if match.group(2) else (match.start(3) if match.group(3)
                                                       else match.start(4))
        line = text.count("\n", 0, start) + 1
        column = start - (text.rfind("\n", 0, start) + 1) + 1
        out.append((tok, line, column))
    return out


def _sexpr(text: str) -> Any:
    """Parse one s-expression into nested lists of ``(token, line, column)``."""
    tokens = _tokens(text)
    if not tokens:
        raise InputError("empty goal", source="goal")
    stack: list[list] = []
    result = None
    for index, (tok, line, col) in enumerate(tokens):
        if tok == "(":
            stack.append([("(", line, col)])
        elif tok == ")":
            if not stack:
                raise InputError("unexpected ')'", source="goal", line=line, column=col)
            done = stack.pop()
            if stack:
                stack[-1].append(done)
            else:
                result = done
                if index + 1 < len(tokens):
                    _, l2, c2 = tokens[index + 1]
                    raise InputError("text after the end of the goal formula", source="goal",
                                     line=l2, column=c2)
        else:
            if not stack:
                raise InputError(f"expected '(' but found {tok!r}", source="goal", line=line,
                                 column=col)
            stack[-1].append((tok, line, col))
    if stack:
        _, line, col = stack[-1][0]
        raise InputError("unbalanced parenthesis: '(' is never closed", source="goal",
                         line=line, column=col)
    return result


def _formula(kb: KnowledgeBase, node: list, predicates: Mapping[str, int]) -> Formula:
    _, line, col = node[0]
    items = node[1:]
    if not items or isinstance(items[0], list):
        raise InputError("a formula starts with a predicate or and/or/not", source="goal",
                         line=line, column=col)
    head, hline, hcol = items[0]
    head = head.lower()
    rest = items[1:]
    if head in ("and", "or"):
        subs = []
        for sub in rest:
            if not isinstance(sub, list):
                raise InputError(f"'{head}' takes formulas, not {sub[0]!r}", source="goal",
                                 line=sub[1], column=sub[2])
            subs.append(_formula(kb, sub, predicates))
        if not subs:
            raise InputError(f"'{head}' needs at least one formula", source="goal",
                             line=hline, column=hcol)
        return And(tuple(subs)) if head == "and" else Or(tuple(subs))
    if head == "not":
        if len(rest) != 1 or not isinstance(rest[0], list):
            raise InputError("'not' takes exactly one formula", source="goal", line=hline,
                             column=hcol)
        return Not(_formula(kb, rest[0], predicates))
    negated = False
    if head in ALIASES and head not in predicates:
        head, negated = ALIASES[head]
    if head not in predicates:
        known = sorted([*predicates, *CONNECTIVES, *ALIASES])
        close = difflib.get_close_matches(head, known, n=5, cutoff=0.5) or sorted(predicates)
        raise UnknownTermError(head, close, kind="predicate", source="goal")
    args = []
    for arg in rest:
        if isinstance(arg, list):
            raise InputError(f"arguments of '{head}' are names, not formulas", source="goal",
                             line=arg[0][1], column=arg[0][2])
        args.append(resolve(kb, arg[0]))
    if len(args) != predicates[head]:
        raise InputError(f"'{head}' takes {predicates[head]} argument(s), got {len(args)}",
                         source="goal", line=hline, column=hcol)
    atom = Atom(head, tuple(args))
    return Not(atom) if negated else atom


def parse_formula(kb: KnowledgeBase, text: str,
                  predicates: Mapping[str, int] = GOAL_PREDICATES) -> Formula:
    """Parse a PDDL goal formula with KB names (see the module docstring)."""
    return _formula(kb, _sexpr(text), predicates)


# ----------------------------------------------------------------- placement tasks
def goal_from_task(kb: KnowledgeBase, task: Mapping[str, Any]) -> Goal:
    """The goal of a ``homekb place-at`` task: the object in/on the target, and each
    container the task opens closed again."""
    for key in ("object", "relation", "target"):
        if not task.get(key):
            raise InputError(f"a placement task needs {key!r} (as homekb place-at --json "
                             "writes it)", source="task")
    relation = str(task["relation"])
    if relation not in ("in", "on"):
        raise InputError(f"placement relation must be 'in' or 'on', not {relation!r}",
                         source="task")
    obj = resolve(kb, str(task["object"]))
    target = resolve(kb, str(task["target"]))
    parts: list[Formula] = [Atom(relation, (obj, target))]
    for step in task.get("steps") or []:
        if step.get("action") == "close" and step.get("container"):
            parts.append(Not(Atom("opened", (resolve(kb, str(step["container"])),))))
    formula: Formula = parts[0] if len(parts) == 1 else And(tuple(parts))
    return Goal("place-at", json.dumps(dict(task), default=str), formula=formula,
                task=dict(task))


# ----------------------------------------------------------------- tidy
class StorageCache:
    """Storage places and storage classes per set of an object's classes (the SPARQL rule
    is the same for two cups)."""

    def __init__(self, kb: KnowledgeBase) -> None:
        self.kb = kb
        self._places: dict[frozenset, list[tuple[URIRef, URIRef]]] = {}
        self._classes: dict[frozenset, list[tuple[URIRef, URIRef]]] = {}

    def _key(self, obj: URIRef) -> frozenset:
        return frozenset(self.kb.dataset.objects(obj, RDF.type))

    def places(self, obj: URIRef) -> list[tuple[URIRef, URIRef]]:
        """Where ``obj`` belongs (the person's preferences, else the storage axioms:
        :func:`homekb.kb.preferences.preferred_or_storage_places`), once per class set."""
        key = self._key(obj)
        if key not in self._places:
            self._places[key] = preferred_or_storage_places(self.kb, obj)
        return self._places[key]

    def classes(self, obj: URIRef) -> list[tuple[URIRef, URIRef]]:
        """The classes of place ``obj`` belongs in (preferences, else storage axioms),
        once per class set."""
        key = self._key(obj)
        if key not in self._classes:
            self._classes[key] = preferred_or_storage_classes(self.kb, obj)
        return self._classes[key]


def tidy_targets(kb: KnowledgeBase, cache: StorageCache | None = None
                 ) -> tuple[list[TidyTarget], list[tuple[URIRef, str]]]:
    """The misplaced objects, each with all its storage places in the map, and the
    misplaced objects left out, with the reason.

    An object is misplaced when a storage rule covers it but it is in (or on an open
    surface of) none of its storage places or their parts, nor at a usual place of its
    kind, as :func:`verify` decides.
    """
    cache = cache or StorageCache(kb)
    relations = relations_of(kb)
    relations.refresh()
    targets: list[TidyTarget] = []
    skipped: list[tuple[URIRef, str]] = []
    for obj in movable_objects(kb):
        places = cache.places(obj)
        if not places and not cache.classes(obj):
            continue  # no rule: neither correct nor misplaced
        allowed = {p for p, _ in places} | usual_places_unless_preferred(kb, obj)
        if placed_at(kb, obj) & allowed:
            continue  # correct, or at a usual place of its kind (the remote's coffee table)
        containers = sorted(kb.derived.objects(obj, IN), key=str)
        supports = sorted(kb.derived.objects(obj, ON), key=str)
        name = local_name(str(obj))
        if not places:
            kinds = ", ".join(sorted({local_name(str(c)) for c, _ in cache.classes(obj)}))
            skipped.append((obj, f"{name} belongs in a {kinds}, and this map has none"))
            continue
        located = ([("in", c) for c in containers]  # type: ignore[misc]
                   + [("on", s) for s in supports])
        options = []
        for place, reason in places:
            relation = "in" if relations.is_container(place) else "on"
            options.append((place, relation, reason))
        targets.append(TidyTarget(obj, options, located))  # type: ignore[arg-type]
    return targets, skipped


# ----------------------------------------------------------------- entry point
def parse_goal(kb: KnowledgeBase, goal: str | Mapping[str, Any],
               predicates: Mapping[str, int] = GOAL_PREDICATES) -> Goal:
    """Parse any goal form (see the module docstring).

    ``goal`` is ``"tidy"``, a formula (text starting with ``(``), a placement task
    (a dict, JSON text starting with ``{``, or the path of a ``.json`` file).
    """
    if isinstance(goal, Mapping):
        return goal_from_task(kb, goal)
    text = str(goal).strip()
    if not text:
        raise InputError("empty goal: give a formula such as '(in Cup67 Dishwasher30)', "
                         "a placement task (JSON) or 'tidy'", source="goal")
    if text.lower() == "tidy":
        targets, skipped = tidy_targets(kb)
        return Goal("tidy", "tidy", targets=targets, skipped=skipped)
    if text.startswith("{") or text.endswith(".json"):
        source = "task"
        if not text.startswith("{"):
            path = Path(text)
            if not path.is_file():
                raise InputError(f"no such task file: {text}")
            source, text = str(path), path.read_text(encoding="utf-8")
        try:
            data = json.loads(text)
        except json.JSONDecodeError as exc:
            raise InputError(f"malformed JSON: {exc.msg}", source=source, line=exc.lineno,
                             column=exc.colno) from exc
        if not isinstance(data, dict):
            raise InputError("a placement task is a JSON object", source=source)
        return goal_from_task(kb, data)
    if text.startswith("("):
        return Goal("formula", text, formula=parse_formula(kb, text, predicates))
    raise InputError(f"cannot read goal {text!r}: give a formula such as "
                     "'(in Cup67 Dishwasher30)', a placement task (JSON) or 'tidy'",
                     source="goal")
