"""What each intent of a request asks for (homekb ask): the planner goal, or the answer
from the KB, for grounded noun phrases.

:class:`Goals` is the half of :class:`homekb.kb.requests.Interpreter` that knows the
intents: bring (``bring NAME``), find (``find NAME``, or where furniture is), put
(``(in o c)`` / ``(on o s)`` into what it fits, a room by a place there), put away and
tidy (the storage places an object fits, by the most specific storage rule, as
``(or (in o p1) ...)``; ``tidy`` for the whole home), dispose (the bin of the most
specific rule), pick up and weigh (``(holding o)``), count and the queries (answers
from the computed relations). The other half grounds and chooses; both share the KB
and the caches.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

from rdflib import OWL, RDF, RDFS, URIRef

from homekb.kb.colours import COLOURS
from homekb.kb.computables import IN, ON, relations_of
from homekb.kb.errors import InputError
from homekb.kb.extremes import (
    ALL_SAME_SIZE,
    MASS_WORDS,
    ORDINAL_WORDS,
    POSITION_WORDS,
    SAME_DISTANCE,
    SAME_SIZE,
    SIZE_WORDS,
    mass_of,
)
from homekb.kb.fit import fits, object_size
from homekb.kb.grounding import (
    ATTRIBUTES,
    STATE_WORDS,
    Lexicon,
    is_a,
    is_attribute,
    landmarks_of,
    lexicon,
    relation_holds,
    split_relation,
    without_attributes,
)
from homekb.kb.namespaces import HOMEKB, KNOWROB, local_name, short
from homekb.kb.request_grammar import (
    FARTHEST,
    FULL,
    NEAREST,
    NOT_EMPTY,
    NOT_FULL,
    NOT_THERE,
    OPEN_STATES,
    POWER_STATES,
    RELATION_WORDS,
    Clause,
    Phrase,
)
from homekb.kb.request_types import (
    AMBIGUOUS,
    IMPOSSIBLE,
    KNOWN,
    NEGATED,
    OK,
    UNKNOWN,
    Grounded,
    Step,
)
from homekb.kb.request_words import (
    SIDE_ONLY,
    Wording,
    article,
    capital,
    head_noun,
    join_words,
    plural,
    singular,
    spoken_back,
    strip_det,
    without_quantity,
)
from homekb.kb.scene_graph import scene_graph
from homekb.kb.storage import places_when_dirty
from homekb.kb.store import KnowledgeBase
from homekb.kb.verify import placed_at, usual_places_unless_preferred, wholes

#: Things a "where does it go" answer names at most (the JSON has the same rows).
SHOWN_PLACES = 5


def any_of(said: str) -> str:
    """"any cups", and for a thing named by what it is for "anything (cold) to drink"
    (not "any anything to drink")."""
    words = said.split()
    if "anything" not in words and "something" not in words:
        return f"any {said}"
    return " ".join(["anything", *(w for w in words if w not in ("anything", "something"))])


def unjudged_words(phrase: Phrase, grounded: Grounded, candidates: list[URIRef]) -> list[str]:
    """The attributes of a phrase that nothing in the map decides for these candidates
    ("clean", "broken", "cold"; "full" for a cup, which may hold a drink the map does
    not record): not a colour, a size, a position, a distance, "other", an ordinal the
    grounding judged or a state the map holds for each of them (open, empty ...)."""
    words = phrase.text.split()
    return [w for w in words if is_attribute(w) and w not in COLOURS
            and w not in SIZE_WORDS and w not in POSITION_WORDS and w not in NEAREST
            and w not in FARTHEST and w != "other" and w not in STATE_WORDS
            and not (w in ORDINAL_WORDS and f"; the {w}" in grounded.reason)
            and not (w in MASS_WORDS and f"; the {MASS_WORDS[w][1]}" in grounded.reason)] + [
        w for w in words if w in STATE_WORDS and not all(
            f"; it is {w}" in grounded.reasons.get(i, grounded.reason) for i in candidates)]


@dataclass
class Belonging:
    """Where a thing belongs: its places in the map (nearest first), why ("by the
    ontology's storage rules (...)"; "" when nothing says), the kind of place wanted
    when the home has none, the JSON row, and "in" or "on" the places."""

    places: list[URIRef]
    why: str
    wanted: str
    row: dict
    relation: str = "in"


class Goals:
    """The intents of :class:`homekb.kb.requests.Interpreter` (a base class of it; the
    grounding and choosing it uses, ``_select``, ``_missing``, ``_storage`` ..., are the
    interpreter's)."""

    kb: KnowledgeBase
    lexicon: Lexicon
    words: Wording
    _movable: set[URIRef]
    _rooms: set[URIRef]
    #: What an earlier step of the request being read picks up (its goal holds it).
    _picked_up: set[URIRef]
    _moved: set[URIRef]
    _moved_to: dict[URIRef, str]
    #: Of an "open" followed by a take-out: the places it may mean that hold what is
    #: taken out.
    _opened_holding: set[URIRef]

    def _negated(self, clause: Clause, step: Step) -> Step:
        step.negated, step.intent, step.status = clause.intent, "none", NEGATED
        what = join_words([g.phrase for g in step.objects]) or "that"
        verbs = {"dispose": "throw {} away", "bring": "bring {}", "find": "look for {}",
                 "put": "move {}", "put-away": "put {} away", "tidy": "tidy up",
                 "count": "count {}", "weigh": "weigh {}", "query": "look {} up"}
        said = ("touch {}" if clause.form == "touch" else verbs.get(clause.intent, "do {}")
                ).format(what)
        if clause.form in ("open", "close") and clause.target is not None:
            said = f"{clause.form} {clause.target.said()}"
        elif clause.form in ("setting", "load") and clause.target is not None:
            said = f"{'set' if clause.form == 'setting' else 'load'} {clause.target.said()}"
        elif clause.intent in ("put", "dispose") and clause.target is not None:
            verb = "put" if clause.intent == "put" else "throw"
            said = f"{verb} {what} {clause.relation_words} {clause.target.said()}"
        elif clause.intent == "tidy" and clause.area is not None:
            said = f"tidy up {clause.area.said()}"  # "don't tidy up the kitchen"
        step.answer = f"All right, I won't {spoken_back(said)}."
        target = step.target
        if clause.intent == "dispose" and target is not None and target.candidates \
                and not set(target.candidates) & set(self._bins()):
            # "don't recycle the cans except the one on the left table": the table is
            # where the one is, not a bin the cans would go into
            step.score -= 2.0
        for g in step.objects:
            g.individuals = self._nearest(g.candidates)[:1] if not g.individuals else \
                g.individuals
        if target is not None and not target.individuals and len(target.candidates) == 1:
            target.individuals = list(target.candidates)  # "the kitchen": Kitchen1
        return step

    # ------------------------------------------------------------------ intents
    def _bring(self, clause: Clause, step: Step) -> None:
        if self._select_objects(clause, step, search=True):
            return
        names = list(dict.fromkeys(n for g in step.objects for n in self._goal_names(g)))
        if clause.form == "pick":
            objects = chosen_objects(step)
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
        for i in chosen_objects(step):
            parts.append(f"{self.words.name(i)}, {self._moved_to.get(i) or self.words.place(i)}")
        for g in step.objects:
            if not g.individuals and g.area is not None:
                # "find a book in the kitchen and then bring it"
                missing.append(f"I'll bring you the {self.lexicon.name(g.cls)} I find in "
                               f"{self.words.name(g.area)} ({short(str(g.cls))})")
            elif not g.individuals:
                missing.append(f"I don't see any {self.lexicon.name(g.cls)} in the map "
                               f"({short(str(g.cls))}, confidence {g.confidence:.2f}); I'll "
                               "search for it and bring it to you")
        sentences = ["I'll bring you " + join_words(parts)] if parts else []
        step.answer = ". ".join(sentences + missing) + "."

    def _goal_names(self, g: Grounded) -> list[str]:
        if g.individuals:
            return [local_name(str(i)) for i in g.individuals]
        if g.cls is None:
            return []
        return [short(str(g.cls)) + (f" within {local_name(str(g.area))}" if g.area else "")]

    def _find(self, clause: Clause, step: Step) -> None:
        if self._select_objects(clause, step, search=True, in_area=True):
            return
        # furniture does not move: the map says where it is; things are searched for
        fixed = list(dict.fromkeys(i for g in step.objects for i in g.individuals
                                   if i not in self._movable))
        # "I can't find my book, the one that isn't on the shelf": one thing said twice is
        # searched for once
        seen: set[URIRef] = set()
        movable = []
        for g in step.objects:
            movable.append([i for i in g.individuals if i in self._movable and i not in seen])
            seen.update(movable[-1])
        phrases = list(clause.objects) + [None] * (len(step.objects) - len(clause.objects))
        for g, found, phrase in zip(step.objects, movable, phrases, strict=True):
            for i in found:
                # only the named place that holds it: "the saucer in the drawers" is
                # searched for in the drawer the map has it in
                area = self._search_area(phrase, holding=i) if phrase is not None else None
                step.search.append({"phrase": g.phrase, "individual": str(i),
                                    "class": None if g.cls is None else str(g.cls),
                                    "confidence": g.confidence,
                                    "within": None if area is None else str(area)})
        # what the map shows, then what it does not (searched as the class): the plans
        # in the order of the goal's phases
        shown = [e for e in step.search if e.get("individual")]
        searched = [e for e in step.search if not e.get("individual")]
        step.search[:] = shown + searched
        names = [(local_name(e["individual"]), e.get("within")) for e in shown]
        names += [(short(e["class"]), e.get("within")) for e in searched]
        if names:
            finds = [f"find {n}" + (f" within {local_name(w)}" if w else "") for n, w in names]
            step.goal = finds[0] if len(finds) == 1 else \
                "(then " + " ".join(f"({f})" for f in finds) + ")"
        parts = [f"{self.words.name(i)} is " + (self._room_place(i) if i in self._rooms
                                                 else self.words.place(i, rooms_first=True))
                 for i in fixed]
        for found in movable:
            for i in found:
                parts.append(f"{self.words.name(i)} was last seen {self.words.place(i)}")
        for g in step.objects:
            if g.individuals:
                continue
            said = strip_det(without_quantity(g.phrase))
            phrase = next((p for p in clause.objects if p.said() == g.phrase), None)
            plural_said = phrase is not None and self._plural(phrase)
            entry = next((e for e in searched if e["phrase"] == without_quantity(g.phrase)),
                         {})
            as_class = f"as {short(str(g.cls))} (confidence {g.confidence:.2f})"
            area = self.words.name(URIRef(entry["within"])) if entry.get("within") else None
            if area and entry.get("elsewhere"):
                # "find a book in the kitchen": the books the map shows are elsewhere
                one = "them" if plural_said else "it" if phrase is not None and \
                    phrase.definite else "one"
                parts.append(f"{entry['elsewhere']}; I'll search {area} for {one} {as_class}")
                continue
            if area:  # "where is my tennis ball in the living room"
                said = " ".join(split_relation(said.split())[0])
            what = f"any {said}" if plural_said else article(said)
            parts.append(f"I don't see {what} in the map; I'll search "
                         + (f"{area} " if area else "") + f"for {'them' if plural_said else 'it'}"
                         f" {as_class}")
        step.answer = capital(join_words(parts)) + "."

    def _room_place(self, room: URIRef) -> str:
        """Where a room is, said from its centre: 'a room of this home, around (2.5, 2.0)'."""
        pose = self.kb.pose(room)
        if pose is None:
            return "a room of this home"
        return f"a room of this home, around ({float(pose[0, 3]):.1f}, {float(pose[1, 3]):.1f})"

    def _put(self, clause: Clause, step: Step) -> None:
        if clause.form == "down":
            self._put_down(clause, step)
            return
        if clause.form == "load" and not clause.objects:
            self._load(clause, step)
            return
        if clause.form == "setting":
            self._set_table(clause, step)
            return
        if clause.form == "found_at":
            self._put_back(clause, step)
            return
        # "move the plate to the table": of several plates, one not on the table already;
        # "leave the cup on the counter": the one there, if one is
        places = step.target.candidates if step.target is not None else []

        def there(obj: URIRef) -> bool:
            return any(self._at(obj, relation, p) for p in places for relation in ("in", "on"))

        leave = clause.form == "leave" and len(places) == 1  # of several tables, none yet
        if self._select_objects(clause, step, prefer=there if leave else lambda o: not there(o),
                                why="there already" if leave else "not there already"):
            return
        objects = chosen_objects(step)
        if self._unplaceable(clause, step, "put", "in or on"):
            return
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
                step.answer = f"{capital(self.words.name(obj))} does not fit: {problem}."
                return
            atoms.append(f"({relation} {local_name(str(obj))} {local_name(str(target))})")
            if self._at(obj, relation, target) and obj not in self._moved:
                step.notes.append(f"{local_name(str(obj))} is already {relation} "
                                  f"{self.words.name(target)}")
            kinds = self._storage_kinds(obj)
            if kinds and not any(p == target for p, _ in self._storage(obj)):
                step.notes.append(f"{local_name(str(obj))} is usually kept in a "
                                  + join_words(sorted({self.lexicon.name(c)
                                                       for c, _ in kinds}), "or"))
        step.goal = conjunction(atoms)
        names = join_words([self.words.name(o) for o in objects])
        if clause.form == "leave" and all(self._at(o, relation, target) for o in objects):
            # "leave the cup on the counter", one is there: it stays
            step.notes[:] = [n for n in step.notes if "already" not in n]
            step.answer = (f"I'll leave {names} {relation} {self.words.name(target)}, where "
                           f"{'it is' if len(objects) == 1 else 'they are'}.")
            return
        step.answer = f"I'll put {names} {relation} {self.words.name(target)}."

    def _put_back(self, clause: Clause, step: Step) -> None:
        """"Put the book back where you found it": in or on what holds it in the map, which
        is where it was when asked (so "bring me the book from the sofa and then put it
        back where you found it" ends with the book on the sofa). Of a thing no step
        before carries anywhere, it is there already."""
        if self._select_objects(clause, step):
            return
        atoms, wheres, places, relations = [], [], [], []
        for obj in chosen_objects(step):
            holder = next(((relation, place) for prop, relation in ((IN, "in"), (ON, "on"))
                           for place in sorted(self.kb.derived.objects(obj, prop), key=str)
                           if isinstance(place, URIRef)), None)
            if holder is None:
                step.status = IMPOSSIBLE
                step.answer = (f"The map does not say where {self.words.name(obj)} was: "
                               f"say where it goes.")
                return
            relation, place = holder
            atoms.append(f"({relation} {local_name(str(obj))} {local_name(str(place))})")
            wheres.append((self.words.name(obj), f"{relation} {self.words.name(place)}"))
            places.append(place)
            relations.append(relation)
        step.goal = conjunction(atoms)
        step.relation = relations[0]
        if step.target is None:
            step.target = Grounded(phrase="where it was")
        step.target.individuals = list(dict.fromkeys(places))
        was = "it was" if len(atoms) == 1 else "they were"
        if not self._moved & set(chosen_objects(step)):
            step.answer = capital(join_words([f"{name} is {where}" for name, where in wheres])
                                  ) + f", where {was}: nothing to put back."
            return
        step.answer = ("I'll put " + join_words([f"{name} back {where}" for name, where in wheres])
                       + f", where {was}.")

    def _load(self, clause: Clause, step: Step) -> None:
        """"Load the dishwasher": the things out of place that are kept in it, and fit,
        go in (the excepted ones stay)."""
        if not self._receptacle(clause, step, []):
            return
        place = step.target.individuals[0]  # type: ignore[union-attr]
        relation = self._relation("in", place) or "in"
        step.relation = relation
        excluded = self._excluded(step)
        # what is kept there, or goes there to be washed (the dishes and the cutlery)
        out_of_place = [o for o in sorted(self._movable, key=str)
                        if not self._in_place(o) and any(
                            p == place for p, _ in [*self._storage(o),
                                                    *places_when_dirty(self.kb, o)])]
        kept_there = [o for o in out_of_place if o not in excluded]
        misfits = [o for o in kept_there if relation == "in" and self._fit_problem(o, place)]
        chosen = [o for o in kept_there if o not in misfits]
        where = self.words.name(place)
        step.objects = [Grounded("what is out of place and goes there", None, chosen, 1.0,
                                 f"out of place, and kept {relation} {local_name(str(place))}"
                                 " by the storage rules or put there when dirty",
                                 candidates=chosen)]
        if misfits:
            step.notes.append(join_words([local_name(str(o)) for o in misfits])
                              + f" would not fit {relation} {local_name(str(place))}")
        if not chosen:
            step.answer = (f"Nothing out of place that belongs {relation} {where} fits "
                           f"{relation} it." if misfits else
                           f"Nothing out of place belongs {relation} {where}.")
            return
        atoms = [f"({relation} {local_name(str(o))} {local_name(str(place))})" for o in chosen]
        step.goal = conjunction(atoms)
        left = [local_name(str(o)) for o in out_of_place if o in excluded]
        step.answer = (f"I'll load {where} with "
                       f"{join_words([local_name(str(o)) for o in chosen])}: what is out of "
                       f"place and goes there" + (f", leaving out {join_words(left)}"
                                                  if left else "") + ".")

    def _set_table(self, clause: Clause, step: Step) -> None:
        """"Set the table for two": of each kind a place setting has (the ontology's
        ``homekb:settingPart``, of the setting for the meal said if there is one), as many
        as there are people on the table, the nearest first, counting what is on it
        already. Of several tables, one to eat at, nearest to what goes on it."""
        target = step.target
        if target is None:
            self._receptacle(clause, step, [])
            return
        tables = [c for c in target.candidates if any(
            is_a(self.kb, t, KNOWROB["Table-PieceOfFurniture"])
            for t in self.kb.map.objects(c, RDF.type))]
        if target.candidates and not tables:
            step.status = IMPOSSIBLE
            step.answer = (f"I can set a table, and {self.words.name(target.candidates[0])} "
                           "is not one.")
            return
        if not tables:
            self._receptacle(clause, step, [])
            return
        people = clause.objects[0].number or 1
        setting = self._setting_for(clause.objects[0].text)
        parts = sorted(self.kb.ontology.objects(setting, HOMEKB.settingPart), key=str)
        kinds = {part: sorted(self.lexicon.descendants([part]), key=str) for part in parts}
        spared = self._excluded(step)
        members = {part: [o for o in self._of_kinds(kinds[part]) if o not in spared]
                   for part in parts}

        def cost(table: URIRef) -> float:
            xy = self._xy(table)
            return sum(self._distance(o, xy) for part in parts
                       for o in self._nearest(members[part], xy)[:people])

        def eaten_at(table: URIRef) -> bool:
            return any(is_a(self.kb, t, KNOWROB.EatingTable)
                       for t in self.kb.map.objects(table, RDF.type))

        # a table one eats at before another (a coffee table with a cup on it is not
        # "the table" set for breakfast), then the nearest to what goes on it
        table = min(tables, key=lambda t: (not eaten_at(t), cost(t), str(t)))
        target.individuals = [table]
        step.relation = "on"
        chosen: list[URIRef] = []
        short_of: list[str] = []
        already: list[str] = []
        grounded: list[Grounded] = []
        for part in parts:
            there = [o for o in members[part] if self._at(o, "on", table)]
            already += [local_name(str(o)) for o in there[:people]]
            wanted = max(0, people - len(there))
            found = [o for o in self._nearest(members[part], self._xy(table)) if o not in there]
            chosen += found[:wanted]
            if found[:wanted]:
                grounded.append(Grounded(self.lexicon.name(part), part, found[:wanted], 1.0,
                                         f"part of a place setting ({short(str(part))})",
                                         candidates=found[:wanted]))
            if len(found) < wanted:
                noun = self.lexicon.name(part)
                have = len(there) + len(found)
                short_of.append(f"no {noun}" if not have else
                                f"only {have} {noun if have == 1 else plural(noun)}")
                if spared & set(self._of_kinds(kinds[part])):
                    short_of[-1] += " I may move"
        step.objects = grounded or step.objects
        where = self.words.name(table)
        several = clause.target is not None and (
            self._plural(clause.target) or (clause.target.number or 1) > 1
            or clause.target.quant == "all")
        why = ("a table to eat at, nearest to what goes on it"
               if eaten_at(table) and not all(eaten_at(t) for t in tables)
               else "the table nearest to what goes on it")
        if len(tables) > 1 and several:
            # "set both tables": one setting is one table's; another is a step of its own
            step.notes.append(f"I set one table at a time: I took {local_name(str(table))}, "
                              f"{why}")
        elif len(tables) > 1 and clause.target is not None and clause.target.definite:
            step.notes.append(f"I took {local_name(str(table))}, {why}")
        if already:
            step.notes.append(f"{join_words(already)} {'is' if len(already) == 1 else 'are'}"
                              " on it already")
        if short_of:
            step.notes.append(f"there {'is' if short_of[0].startswith('no') else 'are'} "
                              f"{join_words(short_of)} here")
        if not chosen:
            if short_of:
                step.status = IMPOSSIBLE
                step.answer = (f"There is nothing {'more ' if already else ''}here to set "
                               f"{where} with ({'; '.join(step.notes)}).")
            else:
                step.answer = f"{capital(where)} is already set."
            return
        atoms = [f"(on {local_name(str(o))} {local_name(str(table))})" for o in chosen]
        step.goal = conjunction(atoms)
        meal = next(iter(self.kb.ontology.objects(setting, HOMEKB.settingMeal)), None)
        step.answer = (f"I'll set {where}{f' for {meal}' if meal else ''} for "
                       f"{'one person' if people == 1 else f'{people} people'}: "
                       f"{join_words([local_name(str(o)) for o in chosen])}.")

    def _setting_for(self, said: str) -> URIRef:
        """The kind of place setting for the meal said ("place setting for breakfast": the
        one whose ``homekb:settingMeal`` is breakfast), else ``homekb:PlaceSetting``."""
        said_words = set(said.split())
        for setting in sorted(self.kb.ontology.subjects(HOMEKB.settingMeal, None), key=str):
            if any(str(meal) in said_words
                   for meal in self.kb.ontology.objects(setting, HOMEKB.settingMeal)):
                return setting
        return HOMEKB.PlaceSetting

    def _of_kinds(self, kinds: list[URIRef]) -> list[URIRef]:
        """The movable things of any of ``kinds`` (by their asserted types), by name."""
        return [o for o in sorted(self._movable, key=str)
                if any(t in kinds for t in self.kb.map.objects(o, RDF.type))]

    def _surfaces(self) -> list[URIRef]:
        """The tables and counters of the home: where a thing is put down."""
        kinds = (KNOWROB["Table-PieceOfFurniture"], KNOWROB.CounterTop)
        return sorted((f for f in self._furniture()
                       if not relations_of(self.kb).is_container(f)
                       and any(is_a(self.kb, t, c) for t in self.kb.map.objects(f, RDF.type)
                               for c in kinds)), key=str)

    def _furniture(self) -> list[URIRef]:
        """The home's furniture: what stands in a room (``homekb:inRoom``) and what is of a
        furniture class (a KnowRob semantic map records no rooms)."""
        def find() -> list[URIRef]:
            placed = {f for f in self.kb.dataset.subjects(HOMEKB.inRoom, None)
                      if isinstance(f, URIRef)}
            typed = {f for f, cls in self.kb.map.subject_objects(RDF.type)
                     if isinstance(f, URIRef) and is_a(self.kb, cls, HOMEKB.Furnishing)}
            return sorted((placed | typed) - self._movable - self._rooms, key=str)
        return self._cached(("furniture",), find)

    def _holder(self, obj: URIRef) -> URIRef | None:
        """What ``obj`` is in or on (the first by name), or None: nothing holds it up."""
        places = [p for prop in (IN, ON) for p in self.kb.derived.objects(obj, prop)
                  if isinstance(p, URIRef)]
        return min(places, key=str) if places else None

    def _put_down(self, clause: Clause, step: Step) -> None:
        """"Put the cup down": onto the nearest table or counter, unless something holds it
        already (it is in or on a piece of furniture, and no earlier step of the request
        picks it up)."""
        held = self._picked_up

        def down(obj: URIRef) -> bool:
            return obj not in held and self._holder(obj) is not None

        if self._select_objects(clause, step, prefer=lambda o: not down(o),
                                why="not down already"):
            return
        surfaces = self._surfaces()
        atoms: list[str] = []
        done: list[str] = []
        chosen: dict[URIRef, list[str]] = {}
        for obj in chosen_objects(step):
            holder = None if obj in held else self._holder(obj)
            if holder is not None:
                relation = "in" if self._at(obj, "in", holder) else "on"
                done.append(f"{local_name(str(obj))} is already down, {relation} "
                            f"{self.words.name(holder)}")
                continue
            if not surfaces:
                step.status = IMPOSSIBLE
                step.answer = "This home has no table or counter to put things down on."
                return
            surface = self._nearest(surfaces, self._xy(obj))[0]
            atoms.append(f"(on {local_name(str(obj))} {local_name(str(surface))})")
            chosen.setdefault(surface, []).append(local_name(str(obj)))
        step.relation = "on"
        if not atoms and len(done) > 3:
            step.answer = (f"All {len(done)} of them are down already, in or on furniture: "
                           "I put down what I hold.")
            return
        if not atoms:
            step.answer = capital("; ".join(done)) + "."
            return
        step.goal = conjunction(atoms)
        put = [f"{join_words(names)} on {self.words.name(s)}" for s, names in chosen.items()]
        step.answer = (f"I'll put {join_words(put)}, the nearest table or counter"
                       f"{'' if len(atoms) == 1 else ' to each'}.")
        step.notes.extend(done)

    def _put_in_room(self, step: Step, objects: list[URIRef], room: URIRef) -> None:
        """Into a room: a storage place for the object there, else a table or counter."""
        furniture = sorted((f for f in self.kb.dataset.subjects(HOMEKB.inRoom, room)
                            if isinstance(f, URIRef) and f not in self._movable), key=str)
        surfaces = [f for f in self._surfaces() if f in furniture]
        atoms: list[str] = []
        chosen: dict[str, list[str]] = {}
        for obj in objects:
            name = local_name(str(obj))
            options = [f"(in {name} {local_name(str(p))})" if relations_of(self.kb)
                       .is_container(p) else f"(on {name} {local_name(str(p))})"
                       for p in self._specific_storage(obj)
                       if p in furniture and not self._fit_problem(obj, p)]
            if options:
                chosen.setdefault("to where {} there", []).append(name)
            else:
                options = [f"(on {name} {local_name(str(p))})" for p in surfaces]
                chosen.setdefault("onto a table there", []).append(name)
            if not options:
                step.status = IMPOSSIBLE
                step.answer = (f"{capital(self.words.name(room))} has no place for "
                               f"{self.words.name(obj)}: no storage place for it, no table.")
                return
            atoms.append(options[0] if len(options) == 1 else "(or " + " ".join(options) + ")")
        step.relation = "in"
        step.goal = conjunction(atoms)
        said = [f"{join_words(names)} "
                + how.format("it belongs" if len(names) == 1 else "they belong")
                for how, names in chosen.items()]
        step.answer = f"I'll take {join_words(said)}, in {self.words.name(room)}."

    def _relation(self, relation: str | None, target: URIRef) -> str | None:
        """The relation of the goal for a place said with ``relation``: "to" a container
        is in it, to anything else on it; "on" a container with nothing to open (a
        bookshelf, a rack) is on its shelves, which the map has as in it (the planner
        takes a container as a surface only when something stands on its top)."""
        from homekb.kb.articulation import openings

        container = relations_of(self.kb).is_container(target)
        if relation in ("in", "to"):
            return "in" if container else "on"
        if relation == "on":
            return "in" if container and not openings(self.kb, target) else "on"
        return None

    def _unplaceable(self, clause: Clause, step: Step, verb: str, how: str) -> bool:
        """A place said with a relation homekb does not plan with ("throw the can next to
        the mug"): impossible, and this reading loses against one where the place belongs
        to the noun ("the can next to the mug") and grounds, even when nothing fits there;
        it wins against one whose noun names nothing here ("put the remote next to the book
        on the sofa", the remote lying elsewhere) unless its own place names nothing here
        either ("put the fork in the drawer left of the sink" with no sink)."""
        if self._side_only(clause, step, verb):
            return True
        if clause.relation in ("in", "on", "to"):
            return False
        step.status = IMPOSSIBLE
        step.score -= 0.5 if step.target is not None and step.target.candidates else 2.0
        step.answer = (f"I can {verb} things {how} something, not "
                       f"{clause.relation_words} it.")
        return True

    def _side_only(self, clause: Clause, step: Step, verb: str) -> bool:
        """"Put the cup on the left", "... at the bottom": a side or part of a place said
        with no place, answered as such (its word would otherwise be grounded as a thing:
        the right as a point, the top as a shirt, the side as meat)."""
        if clause.target is None:
            return False
        said = clause.target.said()
        side = strip_det(without_quantity(said))
        if said == side or not all(word in SIDE_ONLY for word in side.split()):
            return False
        step.status = UNKNOWN
        relation = clause.relation_words if clause.relation_words in ("in", "on", "into",
                                                                     "onto") else "in or on"
        them = "them" if len(chosen_objects(step)) > 1 else "it"
        step.answer = (f"'{f'{clause.relation_words} {said}'.strip()}' says where on a "
                       f"place, not which place: say what to {verb} {them} {relation}"
                       + (f" (for example 'the table on the {side}')."
                          if side in ("left", "right") else "."))
        return True

    def _receptacle(self, clause: Clause, step: Step, objects: list[URIRef]) -> bool:
        """Choose the target individual: the one the objects fit, nearest to them."""
        target = step.target
        assert target is not None and clause.target is not None
        if not target.candidates and target.misfits:
            target.individuals = target.misfits[:1]
            step.status = IMPOSSIBLE
            step.answer = (f"{capital(self.words.name(target.misfits[0]))} is no place to "
                           f"put things: I put things in or on furniture.")
            return False
        if not target.candidates:
            step.status = UNKNOWN
            said = clause.target.said()
            if clause.form in ("load", "setting"):
                verb = "load" if clause.form == "load" else "set"
            else:
                verb = ("throw it " if clause.intent == "dispose" else "put it ") \
                    + (clause.relation_words or "")
            if target.misses:
                # "in the drawer left of the sink": drawers, but no sink (or none left of it)
                step.answer = f"{target.misses}."
            elif head_noun(without_quantity(said)) in ("floor", "ground"):
                # no map holds a floor to put things on (WordNet's nearest sense of
                # "floor" that the ontology knows is a trading floor: no help)
                step.status = IMPOSSIBLE
                step.answer = ("I don't put things on the floor: I put them in or on "
                               "furniture (say 'put it down' for the nearest table or counter).")
            elif target.cls is not None and target.confidence >= KNOWN:
                step.answer = (f"There is no {head_noun(without_quantity(said))} here "
                               f"({short(str(target.cls))}) to {verb}.")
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
        homes = {p for p, _ in self._storage(objects[0])} if objects else set()
        # "put the can in the bin": the can bin before the nearer bottle bin
        ranked = sorted(ranked, key=lambda c: c not in homes)
        if len(ranked) > 1:
            fitting = [c for c in ranked if all(not self._fit_problem(o, c) for o in objects)
                       or not relations_of(self.kb).is_container(c)]
            chosen = (fitting or ranked)[0]
            if self.choose is not None and clause.target.definite:
                chosen = self.choose(f"Which {head_noun(clause.target.text)} do you mean: "
                                     f"{join_words([local_name(str(c)) for c in ranked], 'or')}?",
                                     ranked)
            elif clause.target.definite:
                step.status = AMBIGUOUS if step.status == OK else step.status
                why = (f"where {local_name(str(objects[0]))} belongs" if objects
                       and chosen in homes else
                       f"the nearest one {'it fits' if len(objects) == 1 else 'they fit'} into"
                       if fitting else "the nearest one")
                kind = without_attributes(head_noun(clause.target.text))
                step.notes.append(f"there are {len(ranked)} {plural(kind)}"
                                  f" ({join_words([local_name(str(c)) for c in ranked])}); I took "
                                  f"{local_name(str(chosen))}, {why}")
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
        """Whether ``obj`` is in or on one of its storage places, or (unless a person's
        preference says where it goes) at a usual place of its kind, as ``verify``
        judges: the remote on the coffee table is where it belongs."""
        allowed = {p for p, _ in self._storage(obj)} | usual_places_unless_preferred(self.kb, obj)
        return bool(allowed and placed_at(self.kb, obj) & allowed)

    def _away_formula(self, obj: URIRef, avoid: URIRef | None = None
                      ) -> tuple[str | None, str]:
        """``(or (in o p1) ...)`` over the storage places ``obj`` fits (other than
        ``avoid`` and its parts), or why none."""
        places = self._specific_storage(obj)
        name = local_name(str(obj))
        if avoid is not None:
            def elsewhere(found: list[URIRef]) -> list[URIRef]:
                return [p for p in found if p != avoid and avoid not in wholes(self.kb, p)]
            places = elsewhere(places) or elsewhere(sorted({p for p, _ in self._storage(obj)},
                                                           key=str))
            if not places:
                return None, f"{name} has no storage place but {local_name(str(avoid))}"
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
        if clause.form == "back" and step.objects and all(
                (g.individuals or g.candidates) and all(
                    o in self._moved for o in g.individuals or g.candidates)
                for g in step.objects):
            # "bring me the remote and then put it back": where it was taken from
            self._put_back(replace(clause, form="found_at"), step)
            return
        for phrase, g in zip(clause.objects, step.objects, strict=False):
            # (of those out of place, one with a place to go: "what is on the coffee
            # table? put it away" puts the cup away, not the remote the home has no place for)
            self._select(phrase, g, step,
                         prefer=lambda i: not self._in_place(i) and bool(self._storage(i)),
                         why="one out of place")
        for phrase, g in zip(clause.excepted, step.excepted, strict=False):
            g.individuals = list(g.candidates)
            if not g.candidates:
                noun = head_noun(without_quantity(g.phrase))
                step.notes.append(f"there are no {noun if self._plural(phrase) else plural(noun)}"
                                  f" here to leave out")
        if self._missing(step, clause.objects):
            return
        excluded = self._excluded(step)
        everything = any(p.everything for p in clause.objects)
        if clause.form == "empty":
            self._empty(clause, step, excluded)
            return
        if everything and not excluded and all(p.location is None for p in clause.objects):
            for g in step.objects:
                g.individuals = []
            step.goal = "tidy"
            step.answer = "I'll put everything that is out of place where it belongs."
            return
        self._away_goal(step, [i for i in chosen_objects(step)
                               if i not in excluded], everything, excluded)

    def _empty(self, clause: Clause, step: Step, excluded: set[URIRef]) -> None:
        """"Empty the dishwasher": what is in it goes to its other storage places (the
        dishwasher is one for a cup: it must still leave)."""
        grounded = step.objects[0]
        location = clause.objects[0].location
        places = self._individuals(location[1].text) if location is not None else []
        if not places:
            step.status = UNKNOWN
            said = location[1].said() if location is not None else clause.objects[0].said()
            step.answer = f"I don't know any {strip_det(said)} here."
            return
        place = places[0].iri
        assert location is not None
        step.target = Grounded(location[1].said(), places[0].cls, [place],
                               places[0].confidence, places[0].reason)
        objects = [o for o in grounded.individuals if o not in excluded]
        if not objects:
            grounded.individuals = []
            step.answer = f"{capital(self.words.name(place))} is already empty."
            return
        self._away_goal(step, objects, False, excluded, avoid=place)
        if step.goal:
            moved = [o for o in objects if f" {local_name(str(o))} " in step.goal]
            left = join_words(sorted(local_name(str(e)) for e in excluded))
            step.answer = (f"I'll take {join_words([local_name(str(o)) for o in moved])} out of "
                           f"{self.words.name(place)} to where "
                           f"{'it belongs' if len(moved) == 1 else 'they belong'}"
                           + (f", leaving out {left}" if excluded else "") + ".")

    def _away_goal(self, step: Step, objects: list[URIRef], only_misplaced: bool,
                   excluded: set[URIRef], where: str = "", avoid: URIRef | None = None
                   ) -> None:
        parts, done, impossible = [], [], []
        for obj in objects:
            if avoid is None and self._in_place(obj):
                done.append(obj)
                continue
            formula, why = self._away_formula(obj, avoid)
            if formula is None:
                if not only_misplaced or self._storage_kinds(obj):
                    impossible.append(why)
                continue
            parts.append((obj, formula))
        left_out = [local_name(str(e)) for e in sorted(excluded, key=str)]
        leave = f", leaving out {join_words(left_out)}" if excluded else ""
        if not parts:
            if impossible:
                step.status = IMPOSSIBLE
                step.answer = capital("; ".join(impossible)) + "."
            else:
                step.answer = (f"Everything{where} is already where it belongs{leave}." if
                               only_misplaced else capital(join_words(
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
        # one place for each ("(in Mug1 Cupboard1)"): named; several: the plan chooses
        single = [re.fullmatch(r"\((in|on) (\S+) (\S+)\)", f) for f in formulas]
        places = (", " + join_words([f"{m.group(2)} {m.group(1)} {m.group(3)}"
                                    if len(parts) > 1 else f"{m.group(1)} {m.group(3)}"
                                    for m in single if m is not None])
                  if all(single) else "")
        step.answer = (f"I'll put {join_words([local_name(str(o)) for o, _ in parts])} where "
                       f"{'it belongs' if len(parts) == 1 else 'they belong'}{places}{leave}.")
        if done and not only_misplaced:
            step.notes.append(join_words([local_name(str(o)) for o in done]) + " already "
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
        step.notes.append(f"only what is {relation} {self.words.name(place)}; the rest of the "
                          f"home stays as it is")
        self._away_goal(step, objects, True, excluded, where=f" {relation} "
                        f"{self.words.name(place)}")

    def _bins(self) -> list[URIRef]:
        bins = lexicon(self.kb).descendants([HOMEKB.Bin, KNOWROB.TrashContainer])
        return sorted({s for b in bins for s in self.kb.map.subjects(RDF.type, b)
                       if isinstance(s, URIRef)}, key=str)

    def _dispose(self, clause: Clause, step: Step) -> None:
        if self._select_objects(clause, step):
            return
        objects = chosen_objects(step)
        if clause.form == "take_out" and objects and not all(
                set(self._bins()) & set(self._specific_storage(o)) for o in objects):
            # "take out the trash" throws it away; "open the drawer and take out the cup"
            # takes the cup, which belongs in no bin, out: a pick (and so "take out the
            # can and the mug": the mug is not thrown away on a guess)
            step.intent = "bring"
            step.notes.clear()  # the pick selects them again, and says so
            self._bring(replace(clause, intent="bring", form="pick"), step)
            return
        if clause.target is not None:
            if self._unplaceable(clause, step, "throw", "into"):
                return
            if not self._receptacle(clause, step, objects):
                return
            chosen_bin = step.target.individuals[0]  # type: ignore[union-attr]
            if chosen_bin not in self._bins():
                # "recycle everything on the table": the table is where, not where to
                step.score -= 1.0
                step.status = IMPOSSIBLE
                step.answer = (f"{capital(self.words.name(chosen_bin))} is no bin: I throw "
                               f"things into bins.")
                return
            for obj in objects:
                kinds = self._storage_kinds(obj)
                if kinds and not any(p == chosen_bin for p, _ in self._storage(obj)):
                    step.notes.append(f"{local_name(str(obj))} belongs in a " + join_words(
                        sorted({self.lexicon.name(c) for c, _ in kinds}), "or"))
            bins_for = {o: [chosen_bin] for o in objects}
        else:
            bins = self._bins()
            if not bins:
                step.status = IMPOSSIBLE
                step.answer = (f"There is no bin in this home to throw "
                               f"{join_words([self.words.name(o) for o in objects])} into.")
                return
            bins_for = {}
            if any(p.everything for p in clause.objects):
                # "recycle everything": what is waste, not the mug beside it
                kept = [o for o in objects if any(p in bins for p in self._specific_storage(o))]
                if not kept:
                    step.status = IMPOSSIBLE
                    step.answer = "Nothing here belongs in a bin."
                    return
                left = [local_name(str(o)) for o in objects if o not in kept]
                if left:
                    step.notes.append(f"{join_words(left)} {'is' if len(left) == 1 else 'are'}"
                                      " not waste: I leave " + ("it" if len(left) == 1 else
                                                                "them"))
                objects = kept
                for g in step.objects:
                    g.individuals = [i for i in g.individuals if i in kept]
            for obj in objects:
                own = [p for p in self._specific_storage(obj) if p in bins]
                general = [b for b in bins if any(
                    is_a(self.kb, t, KNOWROB.TrashContainer)
                    for t in self.kb.map.objects(b, RDF.type))]
                bins_for[obj] = own or general
                if not own and not general:
                    step.status = IMPOSSIBLE
                    step.answer = (f"There is no bin for {self.words.name(obj)} here (the "
                                   f"bins: {join_words([local_name(str(b)) for b in bins])}).")
                    return
                step.notes.extend(n for n in self._why_this_bin(obj, own, bins)
                                  if n not in step.notes)
        atoms = []
        for obj in objects:
            options = [b for b in bins_for[obj] if not self._fit_problem(obj, b)]
            if not options:
                step.status = IMPOSSIBLE
                reasons = "; ".join(self._fit_problem(obj, b) for b in bins_for[obj])
                step.answer = f"{capital(self.words.name(obj))} fits no bin: {reasons}."
                return
            name = local_name(str(obj))
            parts = [f"(in {name} {local_name(str(b))})" for b in options]
            atoms.append(parts[0] if len(parts) == 1 else "(or " + " ".join(parts) + ")")
        step.goal = conjunction(atoms)
        chosen = sorted({local_name(str(b)) for o in objects for b in bins_for[o]})
        by_bin: dict[str, list[str]] = {}
        for obj in objects:
            options = sorted(local_name(str(b)) for b in bins_for[obj]
                             if not self._fit_problem(obj, b))
            by_bin.setdefault(join_words(options, "or"), []).append(local_name(str(obj)))
        step.answer = "I'll throw " + join_words([f"{join_words(things)} into {where}"
                                                  for where, things in by_bin.items()]) + "."
        # (things that go to different bins have no one target: the goal says which)
        if step.target is None and len(chosen) == 1:
            first = bins_for[objects[0]][0]
            step.target = Grounded("bin", next(iter(self.kb.map.objects(first, RDF.type)),
                                               None), [first], 1.0, "the bin it belongs in")

    def _why_this_bin(self, obj: URIRef, own: list[URIRef], bins: list[URIRef]) -> list[str]:
        """What a person may not guess about the bin chosen for ``obj``: that a pouch
        goes to the can bin (its rule, when the bin's name does not say it), or that a
        mug thrown away is no waste (it goes to the general bin as asked)."""
        name = local_name(str(obj))
        if not own:
            kinds = self._storage_kinds(obj)
            if kinds and not any(p in bins for p, _ in self._storage(obj)):
                kept = join_words(sorted({self.lexicon.name(c) for c, _ in kinds}), "or")
                return [f"{name} is not waste but is usually kept in a {kept}; it goes "
                        f"into the general bin, as you asked"]
            return []
        place = own[0]
        reasons = sorted({self.lexicon.name(r) for p, r in self._storage(obj) if p == place})
        said = {w.lower() for w in re.findall(r"[A-Za-z][a-z]*", local_name(str(place)))}
        said.update(str(self.kb.map.value(place, RDFS.label) or "").lower().split())
        unsaid = [r for r in reasons if not set(r.split()) <= said]
        return [f"{local_name(str(place))} also takes "
                + join_words([plural(r) for r in unsaid])] if unsaid else []

    def _count(self, clause: Clause, step: Step) -> None:
        if clause.form == "out_of_place":  # "how many things are out of place?"
            self._out_of_place(clause, step)
            return
        lines = []
        total = 0
        heads = [h for p in clause.objects if (h := head_noun(p.text)) not in ("one", "ones")]
        for phrase, g in zip(clause.objects, step.objects, strict=False):
            g.individuals = self._nearest(g.candidates)
            total += len(g.individuals)
            if heads and head_noun(phrase.text) in ("one", "ones"):
                # "the cups on the table and the ones in the cupboard": cups, too
                one = singular(self.lexicon, heads[0])
                phrase = replace(phrase, text=_one_said_as(phrase.text, one) or "",
                                 head_text=_one_said_as(phrase.head_text, one))
            noun = without_quantity(phrase.said())
            noun = noun if self._plural(phrase) else plural(head_noun(noun))
            if phrase.everything:
                noun = "things"
            where = ""
            if phrase.location is not None:
                where = f" {RELATION_WORDS.get(phrase.location[0], 'at')} " \
                        f"{phrase.location[1].text}"
            if not g.individuals:
                if g.cls is None or g.confidence < KNOWN:
                    self._missing(step, [phrase], [g])
                    return
                missing = g.misses.split(", but ")[-1] if "there is no" in g.misses else ""
                if clause.form == "amount":  # "how much milk": no "milks"
                    noun = without_quantity(phrase.said())
                lines.append(f"I see no {strip_det(noun)}{where}"
                             + (f" ({missing})" if missing else ""))
            else:
                count = len(g.individuals)
                unknown = unjudged_words(phrase, g, g.individuals)
                if unknown:
                    # "how many dirty cups": all the cups are counted, and the answer
                    # says the map cannot tell which are dirty
                    noun = " ".join(w for w in noun.split() if w not in unknown)
                    step.notes.append(f"the map does not say which "
                                      f"{'is' if count == 1 else 'are'} {join_words(unknown)}")
                if "colour is not known" in g.reason:
                    # "how many red cups": of no known colour, they are counted as cups
                    noun = " ".join(w for w in noun.split() if w not in COLOURS)
                    step.notes.append("the map records no colour for them")
                word = strip_det(noun) if count != 1 else head_noun(strip_det(noun))
                word = word if count != 1 else singular(self.lexicon, word)
                if count == 1 and not where:
                    word += _own_place(phrase)
                lines.append(f"there {'is' if count == 1 else 'are'} {count} {word}{where}: "
                             + join_words([local_name(str(i)) for i in g.individuals]))
        step.query = {"count": total}
        step.answer = capital("; ".join(lines)) + "."
        if clause.form == "amount" and total:
            step.notes.append("the map says how many there are, not how much is in each")

    def _compare(self, clause: Clause, step: Step) -> None:
        """"Are there more cups than plates (in the kitchen)?": both counted (as
        :meth:`_count` counts), then compared."""
        self._count(clause, step)
        if step.status != OK or step.query is None or len(step.objects) != 2:
            return  # a phrase meant nothing
        first, second = (len(g.individuals) for g in step.objects)
        holds = first > second if clause.state == "more" else first < second
        step.query = {"holds": holds, "counts": [first, second]}
        counted = step.answer[0].lower() + step.answer[1:]
        if clause.which:  # "how many more cups than plates": the difference
            gap = first - second if clause.state == "more" else second - first
            step.query["difference"] = gap
            said = [strip_det(without_quantity(p.text)) for p in clause.objects]
            step.answer = (f"{gap} {clause.state} {said[0]} than {said[1]}: {counted}"
                           if gap > 0 else f"None: {counted}")
            return
        step.answer = f"{'Yes' if holds else 'No'}: " + counted

    def _weigh(self, clause: Clause, step: Step) -> None:
        if self._select_objects(clause, step):
            return
        chosen = chosen_objects(step)
        obj = chosen[0]
        if len(chosen) > 1:
            step.notes.append(f"I weigh one thing at a time: {local_name(str(obj))} first, "
                              f"of {len(chosen)}")
        mass = self.kb.value(obj, KNOWROB.massOfObject)
        step.goal = f"(holding {local_name(str(obj))})"
        try:
            kg = float(mass)  # type: ignore[arg-type]
        except (TypeError, ValueError):
            kg = None
        step.query = {"object": str(obj), "mass_kg": kg}
        if kg is not None:
            step.answer = f"{capital(self.words.name(obj))} weighs {kg:g} kg, says the map."
        else:
            step.answer = (f"The map does not say how heavy {self.words.name(obj)} is; I'll "
                           f"pick it up to weigh it.")

    def _none(self, clause: Clause, step: Step) -> None:
        """"Thank you", "never mind", "what can you do?": a word back, nothing to do."""
        if clause.form == "thanks":
            step.answer = "You're welcome."
            return
        if clause.form == "cancel":
            step.answer = "All right, I won't do anything."
            return
        if clause.form in ("open", "close"):
            # the planner opens and closes what a fetch or a put away needs (and closes
            # it again); a door left open on request would be a goal of its own
            target = step.target
            meant = (target.individuals or target.candidates) if target else []
            step.status = IMPOSSIBLE
            thing = self._ground(clause.target, "object", []) if not meant and clause.target \
                else None
            if thing is not None and thing.candidates:
                # "open the box of cereal": a thing, not furniture
                step.answer = (f"I can't {clause.form} {self.words.name(thing.candidates[0])}:"
                               f" I {clause.form} furniture only, when a fetch or a put "
                               f"needs it.")
                return
            if not meant:
                said = clause.target.said() if clause.target else "that"
                step.answer = (f"I don't {clause.form} things on request, and I see no "
                               f"{strip_det(said)} here.")
                return
            # ("open the drawer and take out the fork": the one the fork is in)
            meant = sorted(meant, key=lambda p: p not in self._opened_holding)
            target.individuals = meant[:1]  # type: ignore[union-attr]
            step.answer = (f"I don't {clause.form} things on request: I open "
                           f"{self.words.name(meant[0])} myself when I take something out "
                           f"of it or put something in, and close it after (say 'put the "
                           f"milk in the fridge').")
            return
        step.answer = ("I can bring or find things, put them somewhere or away, tidy up, "
                       "put them down, set the table, load or empty the dishwasher, throw "
                       "things away or recycle them, "
                       "count and weigh them, and say what is where: for example 'bring me "
                       "the milk', 'where is my cup?', 'put the cup in the dishwasher', "
                       "'tidy up the kitchen', 'throw away all the bottles' or 'count the "
                       "cans'.")

    def _query(self, clause: Clause, step: Step) -> None:
        getattr(self, "_" + (clause.form or "exists"))(clause, step)

    def _places_looked_at(self, clause: Clause, step: Step, indefinite_all: bool = False
                          ) -> tuple[list[URIRef], bool] | None:
        """The places a question about a place looks at, and whether it is each of them:
        "what is in the drawers" looks into each, "... the drawer" into the nearest, "what
        is in a drawer" or "is any drawer open" into each; with ``indefinite_all`` (a
        yes-or-no question) "is a drawer empty" looks at all too.
        None when the place is none (the step ended)."""
        step.objects = []
        target = step.target
        assert target is not None
        if self._no_place(step, target):
            return None
        said = clause.target
        # ("the nearest drawer" is any drawer, the nearest: one)
        nearest = said is not None and bool(said.article) and any(
            w in NEAREST or w in FARTHEST for w in said.article.split())
        every = said is not None and (self._plural(said) or said.quant in ("any", "all")
                                      and not nearest or indefinite_all and not said.definite)
        places = sorted(target.candidates, key=str) if every \
            else self._nearest(target.candidates)[:1]
        target.individuals = places
        return places, every

    def _contents(self, clause: Clause, step: Step) -> None:
        looked = self._places_looked_at(clause, step)
        if looked is None:
            return
        places, every = looked
        target = step.target
        assert target is not None
        place = places[0]
        relation = clause.relation or "in"
        if relation not in RELATION_WORDS or relation in ("to", "from", "part", "having"):
            step.status = IMPOSSIBLE
            step.answer = (f"I know what is in, on, under or next to "
                           f"{self.words.name(place)}, not what is {clause.relation_words} it.")
            return
        excluded = self._excluded(step)  # "what is in the fridge besides the cheese"
        holding = {p: sorted({o for o in self._movable if self._related(o, relation, p)
                              and o not in excluded}, key=str) for p in places}
        if relation in ("side", "near"):
            # "what is next to the fridge": the furniture beside it too, after the things
            for p in places:
                holding[p] += [f for f in self._furniture() if self._beside(f, relation, p)]
        said_relation = relation
        relation = RELATION_WORDS[relation]
        inside = sorted({o for p in places for o in holding[p]}, key=str)
        step.query = {"place": str(place), "relation": said_relation,
                      "objects": [str(o) for o in inside]}
        if every:
            step.query["places"] = [{"place": str(p), "objects": [str(o) for o in holding[p]]}
                                    for p in places]
        elif clause.target is not None and clause.target.definite:
            self._looked_at_nearest(step, place, target.candidates)
        if len(places) > 1:
            said = [f"{relation} {self.words.name(p)}: {self._listed(holding[p])}"
                    for p in places if holding[p]]
            bare = [self.words.name(p) for p in places if not holding[p]]
            if bare:
                said.append(f"nothing {relation} {join_words(bare)}")
            step.answer = capital("; ".join(said)) + "."
        elif inside:
            step.answer = f"{capital(relation)} {self.words.name(place)}: {self._listed(inside)}."
        else:
            step.answer = (f"There is nothing {'else ' if excluded else ''}{relation} "
                           f"{self.words.name(place)}.")
        besides = sorted((o for o in excluded if self._related(o, said_relation, place)),
                         key=str)
        if besides and len(places) == 1 and not step.answer.startswith("There is nothing"):
            step.answer = f"{step.answer[:-1]}, besides {self._listed(besides)}."

    def _listed(self, found: list[URIRef]) -> str:
        """Things by their names, then furniture as the answer names it ("Cup81 and the
        counter (CounterTop80)")."""
        things = [local_name(str(o)) for o in found if o in self._movable]
        return join_words(things + [self.words.name(o) for o in found
                                    if o not in self._movable])

    def _robot_place(self, clause: Clause, step: Step) -> None:
        """"Where are you?": where the robot stands (where requests are planned from)."""
        step.objects = []
        if self.start is None:
            step.status = UNKNOWN
            step.answer = "I don't know where I am: the map has no floor to stand on."
            return
        x, y = float(self.start[0]), float(self.start[1])
        room = scene_graph(self.kb).room_at((x, y))
        step.query = {"robot": [round(x, 3), round(y, 3)],
                      "room": None if room is None else str(room)}
        where = f", in {self.words.name(room)}" if room is not None else ""
        step.answer = f"I'm at ({x:.2f}, {y:.2f}){where}."

    def _belongs_where(self, clause: Clause, step: Step) -> None:
        """"Where does the milk go?": where each thing belongs, by the person's preferences,
        else the ontology's storage rules, else the placement judgement over the home's
        furniture; and whether it is there now. A thing the map does not show ("where
        does a vase go") is answered for its class."""
        for phrase, g in zip(clause.objects, step.objects, strict=False):
            if not g.candidates and g.cls is not None and g.confidence >= KNOWN \
                    and not g.misses and not g.misfits \
                    and is_a(self.kb, g.cls, HOMEKB.EverydayObject):
                g.candidates = [g.cls]  # the class stands for the things of it
            self._select(phrase, g, step, why="one out of place",
                         prefer=lambda i: i in self._movable and not self._in_place(i))
        if self._missing(step, clause.objects):
            return
        fixed = [i for i in chosen_objects(step) if any(self.kb.map.objects(i, RDF.type))
                 and i not in self._movable]
        if fixed:
            # "where does the fridge go": furniture and rooms stay where the map has them
            step.answer = " ".join(
                f"{capital(self.words.name(i))} is "
                f"{'a room' if i in self._rooms else 'furniture'}: it stays where it is, "
                f"and I don't move it." for i in fixed)
            return
        groups: dict[tuple, list[tuple[URIRef, Belonging]]] = {}
        for obj in chosen_objects(step):
            found = self._belonging(obj)
            groups.setdefault((tuple(sorted(map(str, found.places))), found.why), []).append(
                (obj, found))
        sentences = [self._belonging_sentence(members)
                     for members in list(groups.values())[:SHOWN_PLACES]]
        if len(groups) > SHOWN_PLACES:
            sentences.append(f"({len(groups) - SHOWN_PLACES} more in --json.)")
        step.query = {"belongs": [found.row for members in groups.values()
                                  for _, found in members]}
        step.answer = " ".join(sentences)

    def _out_of_place(self, clause: Clause, step: Step) -> None:
        """"What is out of place?", "is anything out of place in the kitchen?", "which cups
        are out of place?", "is the milk where it belongs?": which of the things are in
        none of their storage places (by the person's preferences or the ontology's
        storage rules), where each is and where it belongs. Things nothing says a place
        for are neither."""
        for phrase, g in zip(clause.objects, step.objects, strict=False):
            if not phrase.everything:  # "is the book where it belongs": the nearest one
                self._select(phrase, g, step)
        if self._missing(step, clause.objects):
            return
        things = list(dict.fromkeys(
            o for p, g in zip(clause.objects, step.objects, strict=False)
            for o in (g.candidates if p.everything else g.individuals or g.candidates)
            if o in self._movable))
        judged = [o for o in things if self._storage(o)]
        away = [o for o in judged if not self._in_place(o)]
        placed = [o for o in judged if o not in away]
        misplaced = clause.state == "misplaced"
        for g in step.objects:  # "... and then put them away": those asked about
            g.individuals = [o for o in g.candidates if o in (away if misplaced else placed)]
        step.query = {"out_of_place": [str(o) for o in away],
                      "in_place": [str(o) for o in placed],
                      "unknown": [str(o) for o in things if o not in judged]}
        # "are the cups where they belong?" asks of each; "is anything out of place?"
        # whether one is
        yes = bool(away) if misplaced else bool(placed) and not away
        step.query["answer"] = yes
        if not judged:  # "is the remote out of place": what is known of where it goes
            step.answer = " ".join(self._belonging_sentence([(o, self._belonging(o))])
                                   for o in things[:3]) if things else "There is nothing there."
            return
        said = [self._misplaced_sentence(o) for o in away[:SHOWN_PLACES]]
        if len(away) > SHOWN_PLACES:
            said.append(f"({len(away) - SHOWN_PLACES} more in --json.)")
        if clause.intent == "count":
            step.query["count"] = len(away if misplaced else placed)
            step.answer = self._counted_sentence(clause, len(away), len(placed), misplaced)
            if misplaced:
                step.answer = " ".join([step.answer, *said])
            return
        if placed and not (misplaced and clause.which):
            names = [capital(self.words.name(o)) for o in placed[:SHOWN_PLACES]]
            if len(placed) > SHOWN_PLACES:
                names.append(f"{len(placed) - SHOWN_PLACES} more")
            said.append(f"{join_words(names)} {'is' if len(placed) == 1 else 'are'} where "
                        f"{'it belongs' if len(placed) == 1 else 'they belong'}.")
        if clause.which:  # "what is out of place?", "which cups are ...?": those
            if misplaced and not away:
                said = ["Everything is where it belongs." if any(
                    p.everything for p in clause.objects) else
                    f"{capital(self._none_of(clause.objects[0]))} is out of place."]
            step.answer = " ".join(said)
            return
        said[0] = said[0][:1].lower() + said[0][1:] if said[0].startswith("The ") else said[0]
        step.answer = f"{'Yes' if yes else 'No'}: " + " ".join(said)

    def _counted_sentence(self, clause: Clause, away: int, placed: int, misplaced: bool
                          ) -> str:
        """"3 things are out of place.", "No cups are where they belong.": how many of
        the things asked about are in none of their places, or in one."""
        phrase = clause.objects[0]
        count = away if misplaced else placed
        noun = "thing" if phrase.everything else head_noun(strip_det(
            without_quantity(phrase.said())))
        if self._plural(phrase) and not phrase.everything:
            noun = noun if count != 1 else singular(self.lexicon, noun)
        elif count != 1:
            noun = plural(noun)
        state = ("out of place" if misplaced else
                 "where it belongs" if count == 1 else "where they belong")
        said = "No" if count == 0 else str(count)
        sentence = f"{said} {noun} {'is' if count == 1 else 'are'} {state}"
        other = placed if misplaced else away
        if other:
            sentence += (f"; {other} {'is' if other == 1 else 'are'} "
                         f"{'where they belong' if misplaced else 'out of place'}")
        return sentence + "."

    def _which_ranked(self, clause: Clause, step: Step) -> None:
        """"Which cup is closest to the sofa?": the one the grounding picked out by its
        distance (:func:`homekb.kb.extremes.apply_distance`), where it is and how far."""
        from homekb.kb.extremes import DISTANCE_RELATIONS, by_distance, distances_to

        for g in step.objects:  # a question: all that are as near, not one chosen
            g.individuals = list(g.candidates)
        if self._missing(step, clause.objects):
            return
        target = step.target
        assert target is not None and clause.target is not None
        if self._no_place(step, target):
            return
        landmarks = landmarks_of(self.kb, clause.target.said())
        chosen = chosen_objects(step)
        distances = distances_to(self.kb, chosen, landmarks)
        sign, word = DISTANCE_RELATIONS[clause.relation or "nearest"]
        chosen = by_distance(chosen, distances, clause.relation or "nearest") + [
            o for o in chosen if o not in distances]
        said, rows = [], []
        for obj in chosen:
            where = self.words.place(obj, rooms_first=obj not in self._movable)
            line = f"{self.words.name(obj)} is {where}"
            if obj in distances:
                gap, landmark = distances[obj]
                line += f", {gap:.2f} m from {self.words.name(landmark)}"
                rows.append({"object": str(obj), "landmark": str(landmark),
                             "distance_m": round(gap, 3)})
            said.append(line)
        target.individuals = list(dict.fromkeys(distances[o][1] for o in chosen
                                                if o in distances))
        step.query = {"relation": clause.relation, "objects": rows}
        step.answer = capital("; ".join(said)) + "."
        asked = clause.objects[0].number or 1
        if asked > len(chosen):  # "which 100 cups are closest to the sofa"
            step.answer = f"There are only {len(chosen)}, {word} first: " + "; ".join(
                said) + "."
        elif asked > 1:  # "which two cups are closest to the sofa": those, nearest first
            ties = f" ({len(chosen)}, with a tie)" if len(chosen) > asked else ""
            step.answer = f"The {asked} {word}{ties}: " + "; ".join(said) + "."
        elif len(chosen) > 1:
            how = "near" if sign < 0 else "far"
            step.answer = f"{len(chosen)} are equally {how}: " + "; ".join(said) + "."

    def _choice(self, clause: Clause, step: Step) -> None:
        """"Which is closer to the sofa, the cup or the milk?", "which is bigger, the cup or
        the plate?", "is the milk or the cheese heavier?": each thing named measured (of
        several it may mean, the one "the cup" means elsewhere: the nearest, said in a
        note), and the one that is so said, with the figures."""
        if self._missing(step, clause.objects):
            return
        measure = self._choice_measure(clause, step)
        if measure is None:
            return
        value_of, word, unit, sign = measure
        named: list[tuple[URIRef, float | None]] = []
        for phrase, g in zip(clause.objects, step.objects, strict=False):
            self._select(phrase, g, step)
            best = (g.individuals or g.candidates)[0]
            g.individuals = [best]
            named.append((best, value_of(best)))
        if len({obj for obj, _ in named}) < len(named):
            twice = next(o for k, (o, _) in enumerate(named) if o in {n for n, _ in named[:k]})
            step.answer = f"You named one thing twice: {self.words.name(twice)}."
            return
        unknown = [obj for obj, value in named if value is None]
        rows = [{"object": str(obj), "value": None if value is None else round(value, 4)}
                for obj, value in named]
        step.query = {"measure": word, "unit": unit.strip() or None, "objects": rows}
        if unknown:
            step.query["answer"] = None
            how = "heavy" if unit == " kg" else "far" if clause.target is not None else "big"
            step.answer = (f"The map does not say how {how} "
                           f"{join_words([self.words.name(o) for o in unknown])} "
                           f"{'is' if len(unknown) == 1 else 'are'}.")
            return
        ranked = sorted(named, key=lambda n: (-sign * n[1], str(n[0])))  # type: ignore
        first, first_value = ranked[0]
        said = [f"{self._choice_value(v, unit)} for {self.words.name(o)}" for o, v in ranked[1:]]
        step.query["answer"] = str(first)
        top, runner_up = abs(first_value), abs(ranked[1][1])  # type: ignore[arg-type]
        same = abs(top - runner_up) <= SAME_DISTANCE if unit == " m" else \
            max(top, runner_up) <= SAME_SIZE * min(top, runner_up)
        if same:
            step.query["answer"] = None
            step.answer = (f"They are about the same: {self._choice_value(first_value, unit)} "
                           f"for {self.words.name(first)}, {join_words(said)}.")
            return
        step.answer = (f"{capital(self.words.name(first))} is {word}: "
                       f"{self._choice_value(first_value, unit)}, against {join_words(said)}.")
        if not clause.which:  # "is the cheese heavier than the butter?"
            yes = first == named[0][0]
            step.query["answer"] = yes
            said = step.answer
            if said.startswith("The "):
                said = said[:1].lower() + said[1:]
            step.answer = f"{'Yes' if yes else 'No'}: {said}"

    def _choice_measure(self, clause: Clause, step: Step
                        ) -> tuple[Callable[[URIRef], float | None], str, str, int] | None:
        """What a choice measures each thing by: (value of a thing, the words said, the
        unit, +1 when the largest is the one meant, else -1); None when the landmark is
        no place here (the step ended)."""
        from homekb.kb.extremes import DISTANCE_RELATIONS, SIZE_WORDS, distances_to, size_of

        if clause.target is not None:
            target = step.target
            assert target is not None
            if self._no_place(step, target):
                return None
            landmarks = landmarks_of(self.kb, clause.target.said())
            sign = DISTANCE_RELATIONS[clause.relation or "nearest"][0]

            def gap(obj: URIRef) -> float | None:
                found = distances_to(self.kb, [obj], landmarks).get(obj)
                return None if found is None else found[0]

            target.individuals = landmarks
            return gap, f"{clause.relation_words} {self.words.name(landmarks[0])}", " m", sign
        word = clause.state or "bigger"
        if word in ("heavier", "lighter"):
            return (lambda obj: mass_of(self.kb, obj)), word, " kg", \
                1 if word == "heavier" else -1
        kind, sign, _ = SIZE_WORDS[word]

        def size(obj: URIRef) -> float | None:
            value = size_of(self.kb, obj, kind)
            return None if value is None else value * (1000 if kind == "volume" else 100)

        return size, word, " l" if kind == "volume" else " cm", sign

    @staticmethod
    def _choice_value(value: float | None, unit: str) -> str:
        """A measure as the answer says it: "1.23 m", "0.6 l", "unknown"."""
        if value is None:
            return "unknown"
        return f"{value:.2f}{unit}" if unit in (" m", " kg") else f"{value:.1f}{unit}"

    def _identify(self, clause: Clause, step: Step) -> None:
        """"Which is the biggest plate?", "what is the top drawer?": the individuals the
        words mean (a size or position word picks among them, as in any noun phrase:
        :mod:`homekb.kb.extremes`), and where each is."""
        for phrase, g in zip(clause.objects, step.objects, strict=False):
            if phrase.article or phrase.quant == "any" or FARTHEST & set(phrase.text.split()):
                self._select(phrase, g, step)  # "which is the nearest cup": to me
            else:  # a question: all that the words fit as well, not one chosen
                g.individuals = list(g.candidates)
                unjudged = unjudged_words(phrase, g, g.individuals)
                if unjudged:  # "what is the lightest book", no masses in the map
                    which = "which is" if len(g.individuals) > 1 else "whether it is"
                    step.notes.append(f"the map does not say {which} {join_words(unjudged)}")
            if "colour is not known" in g.reason:
                step.notes.append("the map records no colour for them")
        if self._missing(step, clause.objects):
            return
        chosen = chosen_objects(step)
        step.query = {"objects": [str(o) for o in chosen]}
        step.answer = capital("; ".join(
            f"{self.words.name(o)} is {self.words.place(o, rooms_first=o not in self._movable)}"
            for o in chosen)) + "."
        if len(chosen) > 1 and any(ALL_SAME_SIZE in g.reason for g in step.objects):
            step.notes.append(ALL_SAME_SIZE)  # "which is the biggest cup", of one size

    def _belongs_check(self, clause: Clause, step: Step) -> None:
        """"Does the milk belong in the fridge?", "should the milk be in the fridge?": yes
        when the place is one of those :meth:`_belonging` gives (the person's preferences,
        the storage rules or, when neither says, the best place by the placement
        judgement); else where it belongs instead."""
        for phrase, g in zip(clause.objects, step.objects, strict=False):
            if not g.candidates and g.cls is not None and g.confidence >= KNOWN \
                    and not g.misses and not g.misfits \
                    and is_a(self.kb, g.cls, HOMEKB.EverydayObject):
                g.candidates = [g.cls]  # "does a vase belong on the table": of the class
            self._select(phrase, g, step)
        if self._missing(step, clause.objects):
            return
        target = step.target
        assert target is not None
        if self._no_place(step, target):
            return
        places = set(target.candidates)
        target.individuals = self._nearest(target.candidates)[:1]
        rows, said, answers = [], [], []
        for obj in chosen_objects(step):
            found = self._belonging(obj)
            there = [p for p in found.places if self._belongs_at(p, places)]
            answers.append(bool(there))
            rows.append({**found.row, "belongs_there": bool(there)})
            name = self.words.name(obj) if obj in self._movable else \
                self._class_said(obj)[0]
            if there:
                said.append(f"{name} belongs {found.relation} "
                            f"{join_words([self.words.name(p) for p in there], 'or')}, "
                            f"{found.why}.")
            elif found.places:
                shown = join_words([self.words.name(p) for p in found.places[:3]], "or")
                asked = next((j for j, p in self._judged_places(obj) if p in places), None) \
                    if found.row.get("by") == "placement judgement" else None
                judged = (f"; {self.words.name(target.individuals[0])} scores "
                          f"{asked.score:.2f} ({asked.verdict})") if asked is not None else ""
                said.append(f"{name} belongs {found.relation} {shown}, {found.why}{judged}.")
            elif found.why:
                said.append(f"{name} belongs in a {found.wanted} {found.why}, and this home "
                            "has none.")
            else:
                said.append(f"I know no place where {self.words.name(obj)} belongs.")
        step.query = {"answer": all(answers), "belongs": rows}
        step.answer = f"{'Yes' if all(answers) else 'No'}: " + " ".join(said)

    def _belongs_in(self, clause: Clause, step: Step) -> None:
        """"What belongs in the fridge?": the home's things whose places (by
        :meth:`_belonging`) are it, and which of them are elsewhere now."""
        looked = self._places_looked_at(clause, step)
        if looked is None:
            return
        asked, every = looked  # "what belongs in the drawers": in any of them
        target = step.target
        assert target is not None
        place = asked[0]
        if not every and len(target.candidates) > 1 and clause.target is not None \
                and clause.target.definite:
            self._looked_at_nearest(step, place, target.candidates)
        members = [o for o in sorted(self._movable, key=str)
                   if any(self._belongs_at(p, set(asked)) for p in self._belonging(o).places)]
        # of those not there, the ones out of place (not those in another of theirs)
        elsewhere = [o for o in members if not any(
            self._at(o, "in", p) or self._at(o, "on", p) for p in asked)
            and not self._in_place(o)]
        step.query = {"place": str(place), "objects": [str(o) for o in members],
                      "elsewhere": [str(o) for o in elsewhere]}
        how = clause.relation_words or "in"
        said = join_words([self.words.name(p) for p in asked], "or")
        if not members:
            step.answer = f"Nothing here belongs {how} {said}, that I know of."
            return
        names = [local_name(str(o)) for o in members]
        verb = "belongs" if len(members) == 1 else "belong"
        step.answer = f"{join_words(names)} {verb} {how} {said}."
        if elsewhere:
            step.answer += " " + " ".join(
                f"{capital(self.words.name(o))} is {self.words.place(o)} now."
                for o in elsewhere[:SHOWN_PLACES])

    def _misplaced_sentence(self, obj: URIRef) -> str:
        """"The milk (CowsMilk-Product101) is on the kitchen table; it belongs in the
        fridge (Refrigerator20)."."""
        found = self._belonging(obj)
        shown = join_words([self.words.name(p) for p in found.places[:3]], "or")
        return (f"{capital(self.words.name(obj))} is {self.words.place(obj)}; it belongs "
                f"{found.relation} {shown}.")

    def _belonging(self, obj: URIRef) -> Belonging:
        """Where ``obj`` (an individual or a class) belongs, its places in the map (best
        first by the placement priors, then nearest first), and why."""
        from homekb.kb.preferences import (
            preferred_or_storage_classes,
            preferred_or_storage_places,
            preferred_storage,
        )

        individual = obj in self._movable
        places = self._by_judgement(obj, sorted(
            self._specific_storage(obj) if individual else
            {p for p, _ in preferred_or_storage_places(self.kb, obj)},
            key=lambda p: (self._distance(p, self._xy(obj)), str(p))))
        preferred = preferred_storage(self.kb, obj)
        row: dict = {"object": str(obj), "places": [str(p) for p in places],
                     "by": "preference" if preferred else "storage rule", "rule": None}
        if preferred is not None:
            row["rule"] = preferred.placement.rule
            return Belonging(places, f"by your preferences ({preferred.placement.rule})",
                             preferred.placement.receptacle, row)
        kinds = self._storage_kinds(obj) if individual else \
            preferred_or_storage_classes(self.kb, obj)
        if kinds:
            reasons = join_words(sorted({short(str(r)) for _, r in kinds}))
            wanted = " or ".join(sorted({self.lexicon.name(c) for c, _ in kinds}))
            return Belonging(places, f"by the ontology's storage rules ({reasons})", wanted,
                             row)
        judged = self._judged_places(obj)
        row.update(by="placement judgement", places=[str(f) for _, f in judged[:3]],
                   scores=[j.score for j, _ in judged[:3]])
        if not judged:
            return Belonging([], "", "", row)
        best, place = judged[0]
        return Belonging([place], f"by what people say of such things (the placement "
                                  f"priors score it {best.score:.2f} there)", "", row,
                         "in" if relations_of(self.kb).is_container(place) else "on")

    def _belonging_sentence(self, members: list[tuple[URIRef, Belonging]]) -> str:
        """One sentence for things that belong in the same places for the same reason."""
        first, found = members[0]
        individual = first in self._movable
        said = [(capital(self.words.name(m)), False) if individual else self._class_said(m)
                for m, _ in members]
        names = [name for name, _ in said]
        subject = join_words(names if len(names) <= 6 else
                             [*names[:6], f"{len(names) - 6} more"])
        verb = "belong" if len(members) > 1 or said[0][1] else "belongs"
        if not found.why:
            return f"I know no place where {subject} {verb}."
        if not found.places:
            return f"{subject} {verb} in a {found.wanted} {found.why}, and this home has none."
        shown = [self.words.name(p) for p in found.places[:4]]
        more = f" (and {len(found.places) - 4} more)" if len(found.places) > 4 else ""
        sentence = (f"{subject} {verb} {found.relation} {join_words(shown, 'or')}{more}, "
                    f"{found.why}.")
        if len(members) == 1 and individual:
            here = self.words.place(first)
            sentence += " It is there now." if self._in_place(first) else (
                "" if here.startswith("somewhere") else f" It is {here} now.")
        return sentence

    def _class_said(self, cls: URIRef) -> tuple[str, bool]:
        """A class as the subject of a sentence, and whether it is plural: ("A vase",
        False), ("Keys", True)."""
        name = self.lexicon.name(cls)
        if singular(self.lexicon, name) != name:
            return capital(name), True
        return capital(article(name)), False

    def _class_of(self, obj: URIRef) -> URIRef | None:
        """``obj`` itself when it is a class, else its first asserted class."""
        return obj if obj not in self._movable else next(
            (t for t in sorted(self.kb.map.objects(obj, RDF.type), key=str)
             if isinstance(t, URIRef) and t != OWL.NamedIndividual), None)

    def _by_judgement(self, obj: URIRef, places: list[URIRef]) -> list[URIRef]:
        """``places`` best first by the placement priors' score for ``obj``'s class, in
        the order given among equals: a cup on the coffee table "belongs in the cupboard,
        the wall cupboard or the cutlery drawer", not in the three drawers nearest it that
        its storage rule allows too."""
        cls = self._class_of(obj)
        if cls is None or len(places) < 2:
            return places
        try:
            judged = self._judge_places(cls, places)
        except InputError:  # no priors, or a place they cannot read: as given
            return places
        return sorted(places, key=lambda place: -judged[place].score)

    def _judge_places(self, cls: URIRef, places: list[URIRef]) -> dict[URIRef, Any]:
        """Each place's placement judgement for ``cls`` (:func:`homekb.kb.placement_priors.
        judge` over its "room|furniture"), kept until the KB changes."""
        from homekb.kb.placement_priors import judge, place_candidate

        texts = {place: place_candidate(self.kb, place) for place in places}
        key = (cls, tuple(sorted(set(texts.values()))))
        known = self.kb.derived_cache("place_judgements")
        if key not in known:
            known[key] = {j.candidate: j for j in judge(self.kb, self.lexicon.name(cls),
                                                        list(key[1]))}
        return {place: known[key][text] for place, text in texts.items()}

    def _judged_places(self, obj: URIRef) -> list[tuple[Any, URIRef]]:
        """No rule covers ``obj``: the home's furniture, best first by the placement
        priors (:func:`homekb.kb.placement_priors.judge` over "room|furniture")."""
        cls = self._class_of(obj)
        furniture = sorted({f for f in self.kb.dataset.subjects(HOMEKB.inRoom, None)
                            if isinstance(f, URIRef) and f not in self._movable
                            and f not in self._rooms}, key=str)
        if cls is None or not furniture:
            return []
        judged = self._judge_places(cls, furniture)
        return sorted(((judged[place], place) for place in furniture),
                      key=lambda jp: (-jp[0].score, str(jp[1])))

    def _places_asked(self, clause: Clause, step: Step) -> tuple[list[URIRef], bool] | None:
        """The places a yes-or-no question about a place looks at, and whether it asks
        about every one: "are the drawers empty" and "is a drawer empty" look at all of
        them (the second asks whether any is), "is the drawer empty" at the nearest (and
        the answer says so). None when the step ended: the place is none."""
        assert clause.target is not None
        looked = self._places_looked_at(clause, step, indefinite_all=True)
        if looked is not None and len(looked[0]) == 1 and clause.target.definite:
            self._looked_at_nearest(step, looked[0][0], step.target.candidates)  # type: ignore[union-attr]
        return looked

    def _is_empty(self, clause: Clause, step: Step) -> None:
        """"Is the dishwasher empty?": whether anything is in or on the place, yes or no;
        "are the drawers empty?" answers for each of them."""
        asked = self._places_asked(clause, step)
        if asked is None:
            return
        places, _every = asked
        holding = {p: sorted({o for o in self._movable if self._at(o, "in", p) or (
            self._at(o, "on", p) and not any(self.kb.derived.objects(o, IN)))}, key=str)
            for p in places}  # what lies in another drawer is not "on" the one below
        step.query = {"empty": not any(holding.values()), "places": [
            {"place": str(p), "objects": [str(o) for o in holding[p]]} for p in places]}
        full = [p for p in places if holding[p]]
        empty = [p for p in places if not holding[p]]
        contents = [f"{self._where_word(p, holding[p])} {self.words.name(p)}: "
                    f"{join_words([local_name(str(o)) for o in holding[p]])}" for p in full]
        if clause.state == NOT_EMPTY:
            self._not_empty(clause, step, empty, full, contents)
            return
        if clause.state in (FULL, NOT_FULL):
            # "is the fridge full?": whether more fits is not in the map; what is in it is
            emptied = [f"{join_words([self.words.name(p) for p in empty])} "
                       f"{'is' if len(empty) == 1 else 'are'} empty"] if empty else []
            if not full:  # empty, so not full
                step.query["full"] = False
                step.answer = f"{'No' if clause.state == FULL else 'Yes'}: {emptied[0]}."
                return
            step.query["full"] = None
            which = "whether more fits" if len(places) == 1 else "where more fits"
            cannot = (f"I can't tell {which}: the map says what is in a place, not how much "
                      f"room is left; ")
            if emptied and (clause.state == NOT_FULL or not clause.which
                            and not self._any_asked(clause.target)):
                # "which drawers are not full": the empty ones surely are not; "are the
                # drawers full": not all, when one is empty
                if clause.state == FULL:
                    step.query["full"] = False
                said = f"No: {emptied[0]}" if clause.state == FULL \
                    else capital(f"{emptied[0]}, so not full")
                step.answer = f"{said}; for the others {cannot}" + "; ".join(contents) + "."
                return
            if clause.contrasted:  # "which are empty and which are full": not those again
                emptied = []
            step.answer = cannot + "; ".join(contents + emptied) + "."
            return
        if clause.which:  # "which drawer is empty?": those, or none
            step.query["empty"] = bool(empty)
            said = [f"{join_words([self.words.name(p) for p in empty])} "
                    f"{'is' if len(empty) == 1 else 'are'} empty"] if empty \
                else [f"{self._none_of(clause.target)} is empty"]
            step.answer = capital("; ".join(said + ([] if clause.contrasted else contents))
                                  ) + "."
            return
        if not full:
            step.answer = "Yes, there is nothing in or on " + join_words(
                [self.words.name(p) for p in places]) + "."
            return
        if empty and self._any_asked(clause.target):
            # "is a drawer empty?": yes, when one of them is
            step.query["empty"] = True
            step.answer = "Yes: " + join_words([self.words.name(p) for p in empty]) + \
                f" {'is' if len(empty) == 1 else 'are'} empty."
            return
        rest = (f"; {join_words([self.words.name(p) for p in empty])} "
                f"{'is' if len(empty) == 1 else 'are'} empty") if empty else ""
        step.answer = f"No: {'; '.join(contents)}{rest}."

    def _not_empty(self, clause: Clause, step: Step, empty: list[URIRef],
                   full: list[URIRef], contents: list[str]) -> None:
        """"Which drawers are not empty?" names those with something in or on them, and
        what; "is the dishwasher not empty?" says yes when something is in it (for "a
        drawer", when one of them has something in it). ``query["empty"]`` keeps saying
        whether the places are empty."""
        emptied = (f"{join_words([self.words.name(p) for p in empty])} "
                   f"{'is' if len(empty) == 1 else 'are'} empty") if empty else ""
        if clause.which:
            step.query["not_empty"] = bool(full)
            said = contents or [f"{self._none_of(clause.target)} has anything in it"]
            step.answer = capital("; ".join(said)) + "."
            return
        yes = bool(full) if self._any_asked(clause.target) else bool(full) and not empty
        step.query["not_empty"] = yes
        step.answer = f"{'Yes' if yes else 'No'}: " + "; ".join(
            [*contents, *([emptied] if emptied else [])]) + "."

    def _quality(self, clause: Clause, step: Step) -> None:
        """"Is the cup on the counter dirty?", "is the milk cold?": a quality no map
        records, said so of the things meant (not a yes for being there)."""
        if self._select_objects(clause, step):
            return
        objects = chosen_objects(step)
        step.query = {"answer": None, "unknown": [str(o) for o in objects]}
        step.answer = (f"The map does not say whether "
                       f"{join_words([self.words.name(o) for o in objects])} "
                       f"{'is' if len(objects) == 1 else 'are'} {clause.state}: it knows "
                       f"where things are, their sizes and colours, and whether doors and "
                       f"drawers are open.")

    def _is_open(self, clause: Clause, step: Step) -> None:
        """"Is the fridge open?": by the positions of its doors' or drawers' joints, yes or
        no; "are the drawers closed?" answers for each of them. A place with nothing to
        open (a shelf, a table) is said to be so."""
        from homekb.kb.articulation import container_is_open, openings

        target = step.target
        if clause.state in POWER_STATES and target is not None and not target.candidates \
                and target.misfits:
            # "is the milk on?": a thing, not furniture, but the answer is the same
            target.candidates, target.misfits = target.misfits, []
        asked = self._places_asked(clause, step)
        if asked is None:
            return
        places, every = asked
        if clause.state in POWER_STATES:
            # "is the oven on?": a state the map does not record, said so (not guessed)
            step.status = OK
            step.query = {"answer": None, "unknown": [str(p) for p in places]}
            step.answer = (f"The map does not record whether "
                           f"{join_words([self.words.name(p) for p in places])} "
                           f"{'is' if len(places) == 1 else 'are'} on or off: it knows where "
                           f"things are and whether doors and drawers are open.")
            return
        asked_open = OPEN_STATES[clause.state or "open"]
        fixed = [p for p in places if not openings(self.kb, p)]
        opened = [p for p in places if p not in fixed and container_is_open(self.kb, p)]
        shut = [p for p in places if p not in fixed and p not in opened]
        step.query = {"open": [str(p) for p in opened], "closed": [str(p) for p in shut],
                      "nothing_to_open": [str(p) for p in fixed]}

        def said(group: list[URIRef], state: str | None) -> str:
            verb = ("is" if len(group) == 1 else "are") if state else \
                ("has" if len(group) == 1 else "have")
            return (f"{join_words([self.words.name(p) for p in group])} {verb} "
                    f"{state or 'nothing to open or close'}")

        if fixed and not opened and not shut:
            step.status = IMPOSSIBLE
            step.answer = capital(said(fixed, None)) + "."
            return
        parts = [said(opened, "open")] if opened else []
        parts += [said(shut, "closed")] if shut else []
        parts += [said(fixed, None)] if fixed else []
        if asked_open is None:  # "is it open or closed?": which, no yes or no
            step.query["answer"] = None
            step.answer = capital("; ".join(parts)) + "."
            return
        yes = (opened if asked_open else shut)
        no = (shut if asked_open else opened)
        if clause.which:  # "which drawer is open?": those, or none
            step.query["answer"] = bool(yes)
            state = "open" if asked_open else "closed"
            if clause.contrasted:  # "... and which are closed" names those
                parts = [said(yes, state)] if yes else []
            if not yes:
                parts.insert(0, f"{self._none_of(clause.target)} is {state}")
            step.answer = capital("; ".join(parts)) + "."
            return
        if every and self._any_asked(clause.target):
            verdict = "Yes" if yes else "No"  # "is a drawer open?": whether any is
        else:
            verdict = "Yes" if not no else "No"
        step.query["answer"] = verdict == "Yes"
        step.answer = f"{verdict}: " + "; ".join(parts) + "."

    def _any_asked(self, target: Phrase) -> bool:
        """Whether a yes-or-no question asks if one of the places is so: "is a drawer
        empty?", "are any drawers open?"; not "are (all) the drawers closed?"."""
        if target.quant is not None:
            return target.quant == "any"
        return not self._plural(target) and not target.definite

    def _none_of(self, target: Phrase) -> str:
        """"No drawer" ("which drawer is open?"), or "none of them" when the places were
        named before ("... and which are not?")."""
        if target.pronoun:
            return f"none of {target.pronoun}"
        return f"no {singular(self.lexicon, head_noun(target.text))}"

    def _beside(self, furniture: URIRef, relation: str, place: URIRef) -> bool:
        """Whether a piece of furniture stands next to or near ``place``: neither a part of
        it nor it a part of the furniture (the fridge's door is not beside the fridge), nor
        what ``place`` is in or on (the cupboard that holds the cup); nothing outside the
        box a thing is in is next to it."""
        if any(self.kb.derived.objects(place, IN)):
            return False
        return furniture != place and place not in wholes(self.kb, furniture) \
            and furniture not in wholes(self.kb, place) \
            and not self._at(place, "on", furniture) \
            and relation_holds(self.kb, relation, furniture, place)

    def _related(self, obj: URIRef, relation: str, place: URIRef) -> bool:
        """Whether ``obj`` is in or on ``place`` (a room: in it), or in another relation
        to it as computed ("next to the milk", "under the table", "left of the oven")."""
        if relation in ("in", "on"):
            return self._at(obj, relation, place)
        if self._at(obj, "in", place) or relation not in ("above", "below") \
                and self._at(obj, "on", place):
            return False  # "what is next to the fridge": not what is in it (or on it)
        if relation in ("side", "near") and any(
                not self._at(place, "in", box) for box in self.kb.derived.objects(obj, IN)):
            # nor the cup in the drawer beside it; the cups in one cupboard are next to
            # each other
            return False
        return obj != place and relation_holds(self.kb, relation, obj, place)

    def _belongs_at(self, place: URIRef, asked: set[URIRef]) -> bool:
        """Whether a place something belongs is one of those ``asked``, a part of one, or
        in one of them when they are rooms ("does the milk belong in the kitchen")."""
        return place in asked or bool(asked & set(wholes(self.kb, place))) or any(
            (place, HOMEKB.inRoom, room) in self.kb.dataset for room in asked)

    def _where_word(self, place: URIRef, objects: list[URIRef]) -> str:
        """"In" when something is inside the place, else "on"."""
        return "in" if any(self._at(o, "in", place) for o in objects) else "on"

    @staticmethod
    def _looked_at_nearest(step: Step, place: URIRef, candidates: list[URIRef]) -> None:
        """"The drawer" with several drawers: the answer is about the nearest, and says so."""
        if len(candidates) > 1:
            step.status = AMBIGUOUS
            step.notes.append(f"I looked at {local_name(str(place))}, the nearest of "
                              f"{join_words([local_name(str(c)) for c in candidates])}")

    def _no_place(self, step: Step, target: Grounded) -> bool:
        """Whether the step ends because the place asked about is none: a thing asked
        about as a place ("what is in the milk", "... what is in it" after the milk) is
        impossible, as putting something into it is; a place the map lacks is unknown."""
        if target.candidates:
            return False
        if not target.misfits:
            step.status = UNKNOWN
            step.answer = (f"I don't know what '{target.phrase}' means here: {target.reason}."
                           if target.unresolved
                           else f"I don't know any {strip_det(target.phrase)} here.")
            return True
        target.individuals = target.misfits[:1]
        step.status = IMPOSSIBLE
        step.answer = (f"{capital(self.words.name(target.misfits[0]))} is no place things "
                       "are kept in or on: I know what is in or on furniture.")
        return True

    def _exists(self, clause: Clause, step: Step) -> None:
        """"Is there milk in the fridge?": yes or no, and where it is instead; "is there milk
        and cheese in the fridge?" is yes when each of them is there; "is there no milk in
        the fridge?" when none is."""
        clause = self._places_either(clause, step)
        found_of: list[list[URIRef]] = []
        for phrase, g in zip(clause.objects, step.objects, strict=False):
            g.individuals = self._nearest(g.candidates)
            if not g.individuals and (g.cls is None or g.confidence < KNOWN):
                self._missing(step, [phrase], [g])
                return
            found_of.append(g.individuals)
        # ("a cup on the table or one in front of the sofa" may find the same cup twice)
        found = list(dict.fromkeys(i for individuals in found_of for i in individuals))
        where = "here"
        located = next((p.location for p in clause.objects if p.location), None)
        if located is not None:
            where = join_words(list(dict.fromkeys(
                f"{RELATION_WORDS.get(p.location[0], 'at')} {p.location[1].text}"
                for p in clause.objects if p.location)), "or")
        if clause.state == NOT_THERE:
            self._not_there(clause, step, found)
            return
        # "are there two cups on the counter": as many as said
        enough = [bool(f) and len(f) >= (p.number or 1)
                  for p, f in zip(clause.objects, found_of, strict=False)]
        step.query = {"exists": any(enough) if clause.either else all(enough),
                      "objects": [str(i) for i in found]}
        if _asks_for_none(clause):
            # "is there no milk in the fridge?": yes when there is none
            step.query["none"] = not found
            said = join_words([strip_det(without_quantity(p.said())).removeprefix("no ")
                               for p in clause.objects], "or")
            nothing = all(p.everything for p in clause.objects)
            step.answer = (("Yes: I see nothing" if nothing else f"Yes: I don't see {any_of(said)}")
                           + f" {where}." if not found else "No: "
                           + join_words([f"{local_name(str(i))} {self.words.place(i)}"
                                         for i in found]) + ".")
            return
        if step.query["exists"] and clause.which:  # "which cups are in the cupboard"
            step.answer = capital(self.words.where_each(found)) + "."
            return
        if step.query["exists"]:  # each of them, or one for "is there cheese or milk"
            step.answer = "Yes: " + join_words([
                f"{local_name(str(i))} " + (f"is {self._room_place(i)}" if i in self._rooms
                                            else self.words.place(i)) for i in found]) + "."
            return
        missing = [p for p, individuals in zip(clause.objects, found_of, strict=False)
                   if not individuals]
        lacking = []
        if missing:
            said = join_words([strip_det(without_quantity(p.said())) for p in missing], "or")
            instead = self._found_elsewhere(missing) if located is not None else []
            lacking.append(("I don't see anything" if all(p.everything for p in missing)
                            else f"I don't see {any_of(said)}") + f" {where}" + (
                ": " + join_words(instead) if instead else ""))
        for phrase, individuals, ok in zip(clause.objects, found_of, enough, strict=False):
            if individuals and not ok:  # "two cups", one there
                noun = singular(self.lexicon, head_noun(strip_det(without_quantity(
                    phrase.text))))
                nouns = plural(noun) if len(individuals) > 1 else noun
                lacking.append(f"I see only {len(individuals)} {nouns} {where}: "
                               + join_words([local_name(str(i)) for i in individuals]))
        there = [i for individuals, ok in zip(found_of, enough, strict=False) if ok
                 for i in individuals]
        if there:  # "is there milk and cheese in the fridge", the milk elsewhere
            step.answer = "Not all: " + join_words(
                [f"{local_name(str(i))} is {self.words.place(i)}" for i in there]) + \
                f", but {'; '.join(lacking)}."
        else:
            step.answer = f"{'None' if clause.which else 'No'}, {'; '.join(lacking)}."

    def _places_either(self, clause: Clause, step: Step) -> Clause:
        """"Is there anything on the oven or the dishwasher?": the second of two things
        joined by "or" is furniture, said with no place, the first with one: it is a
        second place for the first. The clause read so (the step's second grounding is
        changed to it), or the clause as it was."""
        if not clause.either or len(clause.objects) != 2:
            return clause
        (first, second), grounded = clause.objects, step.objects[1]
        said = first.text.split()
        _, relation, landmark = split_relation(said)
        if first.location is None and relation is None or second.location is not None \
                or not grounded.candidates and not grounded.misfits \
                or any(c in self._movable for c in grounded.candidates):
            return clause
        if first.location is not None:
            other = replace(first, location=(first.location[0], second))
        else:  # "a cup on the oven or the dishwasher": "a cup on the dishwasher"
            other = replace(first, text=" ".join(said[:len(said) - len(landmark)]
                                                 + second.text.split()))
        step.objects[1] = self._ground(other, "thing", [])
        return replace(clause, objects=[first, other])

    def _not_there(self, clause: Clause, step: Step, there: list[URIRef]) -> None:
        """"Which cups are not in the cupboard?", "are there cups not in the cupboard?":
        the things the phrases name that are elsewhere, and where each of them is."""
        elsewhere = list(dict.fromkeys(i for phrase in clause.objects
                                       for i in self._anywhere(phrase) if i not in there))
        step.query = {"exists": bool(elsewhere), "objects": [str(i) for i in elsewhere]}
        if elsewhere:
            step.answer = ("" if clause.which else "Yes: ") + \
                capital(self.words.where_each(elsewhere)) + "."
            return
        said = join_words([strip_det(without_quantity(p.said())) for p in clause.objects],
                          "or")
        step.answer = (f"{'None' if clause.which else 'No'}: "
                       + capital(self.words.where_each(there)) if there
                       else f"{'None' if clause.which else 'No'}, I don't see {any_of(said)} "
                            "here") + "."

    def _which_of_places(self, clause: Clause, step: Step) -> None:
        """"Is the yogurt in the fridge or in the cupboard?": which of the places said
        the things are at, and where they are; none of them: where they are instead."""
        if self._missing(step, clause.objects, step.objects):
            return
        objects = chosen_objects(step)
        assert step.target is not None and clause.target is not None
        places_said = [clause.target] + [phrase for _, phrase in clause.or_places]
        noun = next((p.text.split()[-1] for p in reversed(places_said)
                     if p.text.split()[-1] not in _NO_NOUN), None)
        first, grounded_first = _with_noun(clause.target, noun), step.target
        if first != clause.target:
            # "is the saucer in the second or the third drawer": the second drawer
            grounded_first = self._ground(first, "target", [])
        options = [(clause.relation or "in", first, grounded_first)] + [
            (relation, phrase, self._ground(phrase, "target", []))
            for relation, phrase in (
                (r, _with_noun(p, noun)) for r, p in clause.or_places)]
        things = [phrase for _, phrase, g in options[1:] if not g.candidates and g.misfits]
        if things and len(things) == len(options) - 1:
            # "is the milk in the fridge or the cheese": one of two things, one place
            step.objects += [self._ground(phrase, "object", []) for phrase in things]
            self._check(replace(clause, objects=[*clause.objects, *things], or_places=[],
                                either=True), step)
            return
        found: list[tuple[str, Phrase, list[URIRef]]] = []
        for relation, phrase, grounded in options:
            if not grounded.candidates:
                step.notes.append(f"I don't know any {strip_det(phrase.said())} here")
            places = [p for p in grounded.candidates
                      if any(self._related(o, relation, p) for o in objects)]
            if places:
                found.append((relation, phrase, places))
        step.query = {"holds": bool(found), "objects": [str(o) for o in objects],
                      "places": [str(p) for _, _, places in found for p in places]}
        there = [o for o in objects if any(self._related(o, relation, p)
                                           for relation, _, places in found for p in places)]
        # those at the places said first, then the others
        where = capital(self.words.where_each(there + [o for o in objects if o not in there]))
        where += "."
        if not found:
            step.answer = f"{'Neither' if len(options) == 2 else 'None of them'}: {where}"
            return
        said = join_words([f"{RELATION_WORDS.get(relation, relation)} {phrase.text}"
                           for relation, phrase, _ in found])
        # "are the cups in the cupboard or ...": not all ("the fork": one of them is)
        some = len(there) < len(objects) and any(self._plural(p) for p in clause.objects)
        step.answer = f"{capital(said)}{', not all' if some else ''}: {where}"

    def _found_elsewhere(self, phrases: list[Phrase]) -> list[str]:
        """Where the things the phrases name are when not where they were said to be
        ("CowsMilk-Product101 is on the kitchen table ..."), a few of each."""
        return [f"{local_name(str(i))} is {self.words.place(i)}"
                for phrase in phrases if not phrase.everything
                for i in self._anywhere(phrase)[:3]]

    def _anywhere(self, phrase: Phrase) -> list[URIRef]:
        """What the phrase names wherever it is (the place it says left out), nearest
        first."""
        said = split_relation(phrase.text.split())[0]
        found = self._ground(replace(phrase, text=" ".join(said), location=None), "thing", [])
        return self._nearest(found.candidates)

    def _check(self, clause: Clause, step: Step) -> None:
        target = step.target
        assert target is not None and clause.target is not None
        for g in step.objects:
            g.individuals = self._nearest(g.candidates)
        if clause.or_places:
            self._which_of_places(clause, step)
            return
        if all(not g.individuals and not g.misses and g.cls is not None
               and g.confidence >= KNOWN for g in step.objects):
            said = join_words([strip_det(without_quantity(p.said())) for p in clause.objects])
            step.query = {"holds": False, "objects": []}
            step.answer = f"No, I don't see {any_of(said)} in the map."
            return
        # "is the cheese in the fridge and the milk on the table": a thing said with its
        # own place is checked there (its grounding did), the others at the place said last
        own = [i < len(clause.objects) - 1 and not p.everything
               and split_relation(p.text.split())[1] is not None
               for i, p in enumerate(clause.objects)]
        pairs = list(zip(clause.objects, step.objects, own, strict=False))
        if self._missing(step, [p for p, g, mine in pairs if not (mine and g.misses)],
                         [g for p, g, mine in pairs if not (mine and g.misses)]):
            return
        if self._no_place(step, target):
            return
        relation = clause.relation or "in"
        if relation in ("to", "from", "part", "having") or relation not in RELATION_WORDS:
            step.status = IMPOSSIBLE  # "is the cup to the sofa": no relation that holds
            step.answer = (f"I can tell whether something is in, on, next to, under or left "
                           f"of {self.words.name(target.candidates[0])}, not whether it is "
                           f"{clause.relation_words} it.")
            return
        objects = chosen_objects(step)
        placed = {i for p, g, mine in pairs if mine for i in g.individuals}

        def related(obj: URIRef, place: URIRef) -> bool:
            if clause.which and relation in ("in", "on"):
                # "which table has the milk", "which drawer is it in": in or on it
                return self._at(obj, "in", place) or self._related(obj, "on", place)
            return self._related(obj, relation, place)

        holding = [o for o in objects if o not in placed
                   and any(related(o, p) for p in target.candidates)]
        target.individuals = sorted({p for o in holding for p in target.candidates
                                     if related(o, p)}, key=str)
        for phrase, g in zip(clause.objects, step.objects, strict=False):
            if phrase.everything:
                g.individuals = [o for o in g.individuals if o in holding]
        if not target.individuals:
            target.individuals = self._nearest(target.candidates)[:1]
        if placed:  # those said with their own place are checked there, by any relation
            holding += [o for o in objects if o in placed]
        elif clause.state == NOT_THERE:
            # "is the milk not in the fridge?": yes when none of what is named is there
            step.query = {"holds": not holding, "objects": [str(o) for o in holding]}
            step.answer = f"{'No' if holding else 'Yes'}: " + join_words(
                [f"{local_name(str(o))} is {self.words.place(o)}"
                 for o in (holding or objects[:3])]) + "."
            return
        elif relation not in ("in", "on"):
            landmark = self.words.name(target.individuals[0])
            how = RELATION_WORDS.get(relation, relation)
            step.query = {"holds": bool(holding), "objects": [str(o) for o in holding]}
            step.answer = (f"Yes: {join_words([self.words.name(o) for o in holding])} "
                           f"{'is' if len(holding) == 1 else 'are'} {how} {landmark}."
                           if holding else
                           f"No: {join_words([self.words.name(o) for o in objects[:3]])} "
                           f"{'is' if len(objects[:3]) == 1 else 'are'} not {how} {landmark}.")
            return
        verdicts = [self._own_place_holds(p, g) if mine else self._holds_for(p, g, holding)
                    for p, g, mine in pairs]
        either = clause.either or len(pairs) > 1 and clause.objects[0].quant == "any"
        holds = any(v[0] for v in verdicts) if either else all(v[0] for v in verdicts)
        elsewhere = [] if holds else [o for v in verdicts for o in v[1]]
        step.query = {"holds": holds, "objects": [str(o) for o in holding]}
        if not clause.which and _asks_for_none(clause):
            # "does the fridge contain no cheese?": yes when none of it is there
            step.query["holds"] = not holding
            said = join_words([f"{local_name(str(o))} is {self.words.place(o)}"
                               for o in (holding or objects[:3])])
            step.answer = f"{'No' if holding else 'Yes'}: {said}."
            return
        if clause.which:  # "which drawer is the fork in?": where it is, or none
            rooms = set(target.candidates) <= set(self._rooms)

            def where(obj: URIRef) -> str:  # "which room is the book in": the room
                room = next((r for r in target.candidates if self._at(obj, "in", r)), None)
                return f"in {self.words.name(room)}" if rooms and room is not None \
                    else self.words.place(obj)

            said = join_words([f"{local_name(str(o))} is {where(o)}"
                               for o in (holding + elsewhere or objects[:3])])
            step.answer = capital(said if holding else
                                  f"{self._none_of(clause.target)} has it: {said}") + "."
        elif holding and not holds:
            step.answer = "No, not all: " + join_words(
                [f"{local_name(str(o))} is {self.words.place(o)}"
                 for o in elsewhere + holding]) + "."
        elif holds:
            step.answer = "Yes: " + join_words([f"{local_name(str(o))} is {self.words.place(o)}"
                                           for o in holding]) + "."
        else:
            step.answer = "No: " + join_words([f"{local_name(str(o))} is {self.words.place(o)}"
                                          for o in (elsewhere or objects[:3])]) + "."

    def _own_place_holds(self, phrase: Phrase, grounded: Grounded
                         ) -> tuple[bool, list[URIRef]]:
        """A check of a thing said with its own place ("the cheese in the fridge", before
        "and the milk on the table"): whether one is there, else where it is instead."""
        if grounded.individuals:
            return True, []
        return False, self._anywhere(phrase)[:1]

    def _holds_for(self, phrase: Phrase, grounded: Grounded, holding: list[URIRef]
                   ) -> tuple[bool, list[URIRef]]:
        """Whether a check holds for one phrase, and which of its individuals it fails for:
        "are the forks in a drawer?" asks of each fork, "is a fork (are any of the forks)
        in a drawer?" and "is the cup on the counter?" (several cups) of any one."""
        mine = grounded.individuals
        held = [o for o in mine if o in holding]
        every = not phrase.everything and (phrase.quant == "all" or phrase.quant != "any"
                                           and self._plural(phrase) and phrase.definite)
        if every:
            missed = [o for o in mine if o not in holding]
            return not missed and bool(held), missed
        return bool(held), [] if held else mine[:1]


def _asks_for_none(clause: Clause) -> bool:
    """Whether a question asks about "no X" ("is there no milk in the fridge?", "does the
    fridge contain no cheese?"): yes when none is there."""
    return bool(clause.objects) and all(p.says_none() for p in clause.objects)


def conjunction(atoms: list[str]) -> str:
    """The planner goal that all of ``atoms`` hold: the one atom, or their ``(and ...)``."""
    return atoms[0] if len(atoms) == 1 else "(and " + " ".join(atoms) + ")"


#: Last words of a place said without its noun ("the bottom one", "the second").
_NO_NOUN = ATTRIBUTES | {"one", "ones"}


def _with_noun(phrase: Phrase, noun: str | None) -> Phrase:
    """An option said without its noun with the noun of another: "or the bottom one" of
    "in the middle drawer or the bottom one" is the bottom drawer."""
    words = phrase.text.split()
    if noun is None or words[-1] not in _NO_NOUN:
        return phrase
    return replace(phrase, text=" ".join(words[:-1] + [noun] if words[-1] in ("one", "ones")
                                         else words + [noun]))


def chosen_objects(step: Step) -> list[URIRef]:
    """The individuals the step's phrases chose, each once ("the milk and the milk")."""
    return list(dict.fromkeys(i for g in step.objects for i in g.individuals))


def _own_place(phrase: Phrase) -> str:
    """The place a phrase names of its thing, as said (" in the cupboard" of "the cups in
    the cupboard"), or "": what a count of one keeps when it says the noun alone."""
    if phrase.place_relation is None or phrase.head_text is None \
            or not phrase.text.startswith(phrase.head_text + " "):
        return ""
    return phrase.text[len(phrase.head_text):]


def _one_said_as(words: str | None, noun: str) -> str | None:
    """``words`` with "one" said as ``noun`` and "ones" as its plural."""
    if words is None:
        return None
    return " ".join(plural(noun) if w == "ones" else noun if w == "one" else w
                    for w in words.split())
