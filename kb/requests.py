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

The parts: :mod:`homekb.kb.request_grammar` (lexicon and grammar),
:mod:`homekb.kb.request_types` (what an interpretation is, its JSON),
:mod:`homekb.kb.request_goals` (the intents' goals and answers),
:mod:`homekb.kb.request_words` (wording); this module grounds and chooses.

Nothing here builds a query from the text: words only select among the KB's
individuals and classes. Answers are sentences: "I don't see any dogs here", "There
are 7 cups: ...; I took Cup81, the nearest", "The cereal does not fit into the
cutlery drawer: ...".
"""

from __future__ import annotations

import math
import random
import re
import time
from collections.abc import Callable, Sequence
from dataclasses import replace
from typing import Any

from rdflib import RDF, RDFS, URIRef

from homekb.kb.colours import COLOURS, colour_of, nearest_colour
from homekb.kb.computables import relations_of
from homekb.kb.extremes import (
    ALL_LEVEL,
    ALL_SAME_SIZE,
    ORDINALS,
    POSITION_WORDS,
    RANK_PHRASES,
    stack,
)
from homekb.kb.grounding import (
    ATTRIBUTES,
    OBJECTS,
    UNLABELLED,
    IndividualCandidate,
    analyse,
    ground_individual,
    is_a,
    lexicon,
    placed,
    said_not,
    split_rank,
    split_relation,
    without_attributes,
    words_of,
)
from homekb.kb.namespaces import HOMEKB, KNOWROB, local_name, short
from homekb.kb.preferences import preferred_or_storage_classes, preferred_or_storage_places
from homekb.kb.request_goals import Goals, chosen_objects, unjudged_words
from homekb.kb.request_grammar import (
    CLAUSE_BREAKS,
    FARTHEST,
    RELATION_WORDS,
    Clause,
    NotUnderstood,
    Phrase,
    grammar_words,
    parse,
    words,
)
from homekb.kb.request_spelling import (
    SHORTEST,
    allowed_slips,
    choices,
    respelled,
    respelling_note,
    respellings,
    within,
)
from homekb.kb.request_types import (
    AMBIGUOUS,
    BAD_INPUT,
    IMPOSSIBLE,
    INTENTS,
    KNOWN,
    NEGATED,
    NOT_UNDERSTOOD,
    OK,
    SEARCH,
    TIE,
    UNKNOWN,
    Chooser,
    Grounded,
    Interpretation,
    Step,
)
from homekb.kb.request_words import (
    COLLECTIVE,
    Wording,
    article,
    head_noun,
    join_words,
    place_cut,
    plural,
    singular,
    spoken_back,
    strip_det,
    without_quantity,
)
from homekb.kb.scene_graph import scene_graph
from homekb.kb.store import KnowledgeBase
from homekb.kb.verify import movable_objects


# ====================================================================== the interpreter
class Interpreter(Goals):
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
        self.words = Wording(kb)
        self._stamp: tuple[int, int] | None = None
        self._cache: dict[tuple, Any] = {}
        self.lexicon = lexicon(kb)
        self._ground_seconds = 0.0
        self._picked_up: set[URIRef] = set()
        #: The noun of the things the last step named ("recycle a bottle and then another
        #: one": a bottle).
        self._last_head: str | None = None
        #: The respelling note a step of the reading said already (one says it).
        self._respelled_said: str | None = None
        #: What an earlier step of the request carries somewhere ("... and then put it back
        #: where you found it" is not where it is then).
        self._moved: set[URIRef] = set()
        #: Where an earlier step leaves what it moves: "in the fridge (Refrigerator20),
        #: where step 1 puts it" (a later "bring it to me" starts there).
        self._moved_to: dict[URIRef, str] = {}
        self._opened_holding: set[URIRef] = set()
        self._fresh()

    def warm(self) -> None:
        """Do the work every request shares once, now: WordNet's anchors, the storage
        places of each kind of object in the map, the parser."""
        from homekb.kb.request_parser import parser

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
            self._physical = set(relations_of(self.kb).objects())
            self._rooms = {s for s in self.kb.map.subjects(RDF.type, None)
                           if isinstance(s, URIRef) and any(
                               is_a(self.kb, t, KNOWROB.RoomInAConstruction)
                               for t in self.kb.map.objects(s, RDF.type))}

    def forget_phrases(self) -> None:
        """Forget the noun phrases grounded so far (the benchmark times them from scratch);
        what :meth:`warm` built stays."""
        for key in [k for k in self._cache if k[0] in ("ind", "cls", "fit")]:
            del self._cache[key]
        lexicon(self.kb).forget_spellings()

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
        return self._cached(key, lambda: preferred_or_storage_places(self.kb, obj))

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
        return self._cached(key, lambda: preferred_or_storage_classes(self.kb, obj))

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
        self._names = _names_said(text) if isinstance(text, str) else set()
        self._parse_seconds = 0.0
        if not isinstance(text, str) or not words_of(text):
            return Interpretation(str(text), [Step("none", status=NOT_UNDERSTOOD,
                                                   answer="You did not ask anything.")],
                                  NOT_UNDERSTOOD, "You did not ask anything.", None)
        negative = re.search(r"(?<![\w-])-\s*\d+(?:\s+[A-Za-z]+)?", text)
        if negative:
            # "bring me -1 cups": read as "1 cups" it would be done
            answer = (f"'{negative.group(0)}' is fewer than none: say how many, as in "
                      "'bring me 2 cups'.")
            return Interpretation(text, [Step("none", status=NOT_UNDERSTOOD, answer=answer)],
                                  NOT_UNDERSTOOD, answer, None)
        began = time.perf_counter()
        try:
            readings = self._parse_respelled(text)
            self._parse_seconds = time.perf_counter() - began
        except NotUnderstood as exc:
            self._parse_seconds = time.perf_counter() - began
            wordnet = self.lexicon.wordnet
            if exc.first_word and wordnet is not None and wordnet.is_verb(exc.first_word):
                # ("turn off" is a verb with its particle, "cup on" none)
                # "feed the cat": a verb, but none homekb does
                answer = (f"I don't know how to {exc.first_word} (in {text.strip()!r}): I "
                          "can bring, find, put, put away, throw away, count and weigh "
                          "things, tidy up, set the table, load the dishwasher, and say "
                          "what is where.")
                rest = _readable_rest(text)
                if rest is not None:
                    answer += f" (The rest, '{rest}', reads as a request: ask for it on its own.)"
            elif re.match(r"\W*(?:(?:please|could|can|would|will|you|robot|hey)\W+)*"
                          r"(?:go|head|come|walk)\s+(?:over\s+)?(?:to|into)\b", text.lower()):
                # "go to the kitchen": a going with nothing to do there
                answer = ("I go somewhere only to do something there: say what, as in 'go "
                          "to the kitchen and bring me the milk'.")
            elif str(exc) == f"I could not read a request in {text.strip()!r}" \
                    and (placing := _place_left_out(text)) is not None:
                # "put the milk": where to is not said
                answer = (f"Where should I put {placing}? Say where (as in 'put {placing} "
                          f"on the table'), or 'put {placing} away'.")
            else:
                answer = (f"{exc}. I understand requests such as 'bring me the milk', "
                          "'where is my cup?', 'put the cup in the dishwasher', 'tidy up "
                          "the kitchen', 'throw away all the bottles' or 'count the cans'.")
            return Interpretation(text, [Step("none", status=NOT_UNDERSTOOD, answer=answer)],
                                  NOT_UNDERSTOOD, answer, None)
        respelled_words = {word for reading in readings for clause in reading
                           for word in re.findall(r"'([^']+)' as", clause.respelled or "")}
        typo = self._misspelled_modifier(text, respelled_words)
        if typo is not None:
            word, name = typo
            answer = (f"I don't know the word '{word}' (in {text.strip()!r}); did you mean "
                      f"{name}?")
            return Interpretation(text, [Step("none", status=NOT_UNDERSTOOD, answer=answer)],
                                  NOT_UNDERSTOOD, answer, None, len(readings))
        best: list[Step] | None = None
        best_reading: list[Clause] | None = None
        best_score = -math.inf
        # readings are compared without asking; only the chosen one asks which is meant
        choose, self.choose = self.choose, None
        readings = self._of_corrected_kind(readings)
        doable: dict[int, str] = {}  # of a correction's two requests, those that work
        try:
            for reading in readings:
                steps = self._reading(reading)
                score = sum(s.score for s in steps)
                if score > best_score + 1e-9:
                    best, best_reading, best_score = steps, reading, score
                said = next((c.correction for c in reading if c.correction), None)
                if said is not None and all(s.status not in _FAILED for s in steps):
                    doable[said.takes] = said.message
        finally:
            self.choose = choose
        assert best is not None and best_reading is not None
        if len(doable) > 1:
            # "put the cup in the drawer, no wait, the one on the left": the left cup or
            # the left drawer could both be done; not guessed
            answer = next(iter(doable.values())) + "."
            return Interpretation(text, [Step("none", status=NOT_UNDERSTOOD, answer=answer)],
                                  NOT_UNDERSTOOD, answer, None, len(readings))
        if choose is not None:
            best = self._reading(best_reading)
        return self._combine(text, best, len(readings))

    def _parse_respelled(self, text: str) -> list[list[Clause]]:
        """The readings of ``text``; when it has none, those of the first respelling of
        its misspelled grammar words that has some ("brign me the milk"; "thne" is "the"
        or "then", whichever reads), their clauses saying so. Raises the first
        :class:`NotUnderstood` when none does."""
        try:
            return self._attributes_respelled(text, parse(text))
        except NotUnderstood as exc:
            failure = exc
        tried: list[list[tuple[str, str]]] = []
        for as_near in (False, True):
            options = respellings(text, self._knows_word, self._names_of_length, as_near)
            for changes in choices(options):
                if changes in tried:
                    continue
                tried.append(changes)
                try:
                    readings = parse(respelled(text, changes))
                except NotUnderstood:
                    continue
                for reading in readings:
                    for clause in reading:  # (said once, by the first step: see _step)
                        clause.respelled = respelling_note(changes)
                return readings
        raise failure

    def _attributes_respelled(self, text: str, readings: list[list[Clause]]
                              ) -> list[list[Clause]]:
        """A request that reads with a word homekb does not know one slip from one
        attribute word ("the bottle on the rigth table") is read with that word (and says
        so): the reading would otherwise drop it and might take the left table. Kept as
        read when the respelled text does not parse."""
        names = _names_said(text)
        options = respellings(text, lambda w: w in names or self._knows_word(w),
                              self._names_of_length, targets=ATTRIBUTES)
        # ("others" is no misspelled "other": a word that is an attribute with an s is
        # read as it is)
        changes = [(word, near[0]) for word, near in options
                   if len(near) == 1 and word not in (near[0] + "s", near[0] + "es")]
        if not changes:
            return readings
        try:
            respelled_readings = parse(respelled(text, changes))
        except NotUnderstood:
            return readings
        for reading in respelled_readings:
            for clause in reading:
                clause.respelled = respelling_note(changes)
        return respelled_readings

    def _misspelled_modifier(self, text: str, respelled_words: set[str]
                             ) -> tuple[str, str] | None:
        """A word before a noun ("the cup on the coffe table") that homekb does not know
        and that is one slip from one name of the ontology or the map that makes a name
        with the noun ("coffee table"), nearer than to any other, and from no attribute
        word (those are read as the attribute): (word, name). Grounding would read the
        phrase by its head noun alone, any table; so it is asked back, as a misspelled
        head noun is by grounding ("the chese").
        ``respelled_words`` are those the reading took as grammar words already."""
        said = words(text)
        grammar = grammar_words()
        names = _names_said(text)
        for word, after in zip(said, said[1:], strict=False):
            if (after == "," or len(word) < SHORTEST or not word.isalpha()
                    or word in grammar or word in names or word in respelled_words
                    or self._knows_word(word)):
                continue
            limit = allowed_slips(word)
            if any(within(word, w, limit) is not None for w in ATTRIBUTES):
                continue  # (read as the attribute by _attributes_respelled)
            # only a name that makes a name with the next word ("coffee table"): "the
            # ipad charger" is a charger, whatever an ipad is
            near = sorted((n, name) for length in range(len(word) - limit,
                                                        len(word) + limit + 1)
                          for name in self._names_of_length(length)
                          if (n := within(word, name, limit)) is not None
                          and self.lexicon.lookup([name, after]))
            if near and (len(near) == 1 or near[0][0] < near[1][0]) \
                    and near[0][1] not in grammar:
                return word, near[0][1]
        return None

    def _note_moved_to(self, step: Step, number: int) -> None:
        """Remember where step ``number`` leaves each thing it moves."""
        target = step.target
        for obj in chosen_objects(step):
            if step.intent == "bring":
                self._moved_to[obj] = f"from you, where step {number} brings it"
            elif target is not None and len(target.individuals) == 1 \
                    and step.relation in ("in", "on"):
                self._moved_to[obj] = (f"from {self.words.name(target.individuals[0])}, "
                                       f"where step {number} puts it")
            else:
                self._moved_to[obj] = f"from where step {number} puts it"

    def _person(self, phrase: Phrase) -> str | None:
        """How the answer names the person a phrase means ("Fred", "your mum", "him"),
        or None: a name said as one that the home and the lexicon do not know, or a
        noun whose most frequent senses are people (WordNet's noun.person) and not an
        artifact first ("mum", not "dishwasher")."""
        said = phrase.text.split()
        head = said[-1] if said else ""
        if len(said) == 1 and head in _PEOPLE_PRONOUNS:
            return _PEOPLE_PRONOUNS[head]
        if any(c.confidence >= KNOWN for c in self._individuals(phrase.text)):
            return None
        if head in self._names and head not in self.lexicon.surface:
            return spoken_back(phrase.text).replace(head, head.capitalize())
        wordnet = self.lexicon.wordnet
        if wordnet is None or self.lexicon.lookup([head]):
            return None
        senses = wordnet.synsets(next(iter(wordnet.base_forms(head)), head))[:2]
        if senses and senses[0].lexfile != WORDNET_ARTIFACTS and any(
                s.lexfile == WORDNET_PEOPLE for s in senses):
            return spoken_back(phrase.text)
        return None

    def _knows_word(self, word: str) -> bool:
        """Whether ``word`` is a word homekb knows (a name in the ontology or the map, or
        a word of WordNet in any part of speech, inflected or not: "discarded",
        "thrown"): such a word is never respelled as a grammar word."""
        lemma = self.lexicon.lemma(word)
        wordnet = self.lexicon.wordnet
        return any(w in self.lexicon.surface for w in (word, lemma)) or \
            wordnet is not None and wordnet.knows(word)

    def _names_of_length(self, length: int) -> list[str]:
        """The one-word names of the ontology and the map with ``length`` letters."""
        def find() -> dict[int, list[str]]:
            by_length: dict[int, list[str]] = {}
            for key in self.lexicon.keys:
                if " " not in key:
                    by_length.setdefault(len(key), []).append(key)
            return by_length
        return self._cached(("names by length",), find).get(length, [])

    def _of_corrected_kind(self, readings: list[list[Clause]]) -> list[list[Clause]]:
        """Of the readings of a correction that may take back the thing or the place ("put
        the milk in the cupboard, sorry, I mean the fridge"), those in which what is said
        instead takes back a phrase of its own kind: a thing that moves replaces the thing,
        furniture the place. All of them when the words name neither for sure (then the
        reading that works is taken, and if both work, neither is)."""
        said = next((c.correction for r in readings for c in r if c.correction), None)
        if said is None or not said.words:
            return readings
        found = self._individuals(said.words)
        if not found or found[0].confidence < KNOWN:
            return readings
        best = [c.iri for c in found if c.confidence >= TIE * found[0].confidence]
        moves = {i in self._movable for i in best}
        if len(moves) > 1:
            return readings
        kind = 0 if moves.pop() else 1
        kept = [r for r in readings
                if next((c.correction.takes for c in r if c.correction), kind) == kind]
        return kept or readings

    def _combine(self, text: str, steps: list[Step], readings: int) -> Interpretation:
        # "I'd like a cup of something, can you get me a cup?": a move said again right
        # after itself is done once
        steps = [s for k, s in enumerate(steps) if not (
            k and s.goal and s.intent in ("bring", "put", "put-away", "dispose")
            and (s.intent, s.goal) == (steps[k - 1].intent, steps[k - 1].goal))]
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
            total = self._total(text, steps)
            if total is not None:
                answer += f" {total}"
        return Interpretation(text, steps, status, answer, goal, readings)

    def _total(self, text: str, steps: list[Step]) -> str | None:
        """"How many cups are in the cupboard and the dishwasher in total": of counts of
        one kind of thing in several places, with a total asked for, the things counted
        once each ("In all: 2 cups."); else None."""
        said = words_of(text)
        asked = {"total", "altogether"} & set(said) or said[-2:] == ["in", "all"] \
            or "all together" in " ".join(said)
        if not asked or any(s.intent != "count" or s.status != OK or len(s.objects) != 1
                            for s in steps):
            return None
        kinds = {s.objects[0].cls for s in steps}
        if len(kinds) != 1 or None in kinds:
            return None
        counted = {i for s in steps for i in s.objects[0].individuals}
        said = strip_det(head_noun(without_quantity(steps[0].objects[0].phrase)))
        noun = singular(self.lexicon, said) if len(counted) == 1 else said
        return f"In all: {len(counted)} {noun}."

    def _reading(self, clauses: list[Clause]) -> list[Step]:
        cancelled = [k for k, c in enumerate(clauses) if c.form == "cancel"]
        if cancelled:
            # "bring me the milk, never mind": nothing before it stands (what comes after
            # it is asked instead)
            clauses = clauses[cancelled[-1] + 1:] or clauses[cancelled[-1]:]
        steps: list[Step] = []
        context: list[Grounded] = []
        # the things of the steps of one verb in a row ("take the milk from the table and
        # the cheese from the fridge"), which a later "them" means together
        run: list[Grounded] = []
        # "leave the books alone and tidy up", "don't throw the bottle away and then
        # recycle everything": a step over many things leaves out what another said not
        # to move (not what it said not to bring or count)
        spared = [p for c in clauses if c.negated and c.intent in ("put", "put-away", "dispose")
                  for p in c.objects if not (p.everything or p.pronoun)]
        self._picked_up.clear()
        self._respelled_said = None
        self._last_head = None
        self._moved.clear()
        self._moved_to.clear()
        said_before: Clause | None = None
        folded = _fold_picks(_excepted_done(list(clauses)))
        for index, clause in enumerate(folded):
            clause = self._another_source(clause, said_before, context)
            if steps and said_before is not None and _restates(said_before, clause):
                # "I'd like a cup of something, can you get me a cup?": one cup, wanted
                # and then asked for ("... and then another one" is a second)
                self._moved.difference_update(chosen_objects(steps[-1]))
            said_before = clause
            if spared and not clause.negated and (
                    clause.intent == "tidy" or clause.form in ("load", "setting")
                    or any(p.everything or p.quant == "all" for p in clause.objects)):
                clause = replace(clause, excepted=[*clause.excepted, *spared])
            if clause.from_opened and steps and steps[-1].target is not None \
                    and len(steps[-1].target.individuals) == 1:
                opened = steps[-1].target.individuals[0]
                clause = replace(clause, source=Phrase(text=self._said_as(opened),
                                                       definite=True))
            self._opened_holding = self._holding_taken(
                clause, folded[index + 1] if index + 1 < len(folded) else None)
            step = self._step(clause, context)
            if clause.form in ("open", "close") and step.status == IMPOSSIBLE \
                    and step.target is not None and step.target.individuals \
                    and any(c.form not in ("open", "close") for c in clauses):
                # "open the fridge and bring me the milk": the bring opens it; the words
                # answered, the request stands
                step.status = OK
            if step.goal and step.goal.startswith("(holding "):
                # "pick up the cereal and then put it down": held, it is not down (only
                # the one held: of "pick up the cups", the others stay where they are)
                held = step.goal.removeprefix("(holding ").removesuffix(")")
                self._picked_up.update(o for o in chosen_objects(step)
                                       if local_name(str(o)) == held)
            if step.goal and step.intent in ("bring", "put", "put-away", "dispose"):
                self._moved.update(chosen_objects(step))
                self._note_moved_to(step, len(steps) + 1)
            # "it" may be the thing or the place named before: "what is in the fridge and
            # then put the milk in it"
            named = [*step.objects, *([step.target] if step.target is not None else [])]
            if clause.source is not None and not clause.source.pronoun:
                # "bring me the cup from the counter and put the fork there": the counter
                named.append(self._ground(clause.source, "target", context, None))
            found = [URIRef(o) for o in (step.query or {}).get("objects", [])]
            if found and not step.objects:
                # "what is on the counter and then bring them": the things found there
                named.insert(0, Grounded(FOUND_THERE, None, found, 1.0,
                                         "what I found there", candidates=found))
            if steps and step.intent == steps[-1].intent \
                    and not any(p.pronoun for p in clause.objects):
                run += step.objects
            else:
                run = list(step.objects)
            if named:
                # the things of the steps before count for "them" when each was one thing
                # ("the milk and then the cheese"), not after "... and then the forks"
                earlier = [g for g in run if all(g is not n for n in named)]
                singles = all(len(g.individuals or g.candidates) <= 1 for g in run)
                context = named + (earlier if singles else [])
            steps.append(step)
        return steps

    def _holding_taken(self, clause: Clause, following: Clause | None) -> set[URIRef]:
        """Of "open the drawer" followed by "and take out the fork" (``following``): the
        drawers the fork is in, which the open then takes ("the drawer" alone would be
        the nearest)."""
        if clause.form != "open" or clause.target is None or following is None \
                or not following.from_opened:
            return set()
        places = self._ground(clause.target, "target", [], None).candidates
        taken = [i for p in following.objects
                 for i in self._ground(replace(p, location=None), "object", [], None).candidates]
        return {p for p in places if any(self._at(o, "in", p) for o in taken)}

    def _said_as(self, iri: URIRef) -> str:
        """Words that ground to ``iri`` first: its label when that names it, else its
        name."""
        label = self.kb.map.value(iri, RDFS.label)
        if label is not None:
            found = self._individuals(str(label))
            if found and found[0].iri == iri and (len(found) == 1
                                                  or found[1].confidence < found[0].confidence):
                return str(label)
        return local_name(str(iri))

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
                # the first named before that can play the part: "put the milk in the
                # fridge and then the cheese in it" puts the cheese in the fridge
                fitting = [g for g in context if any(
                    self._fits_role(i, role) for i in g.individuals or g.candidates)]
                inherited = fitting[0] if fitting else context[0]
                if phrase.pronoun in PLURAL_PRONOUNS and len(fitting) > 1 and role == "object":
                    # "bring me the milk and the cheese and then put them in the fridge":
                    # every thing named before (a place they went to cannot be moved)
                    inherited = Grounded(
                        join_words([g.phrase for g in fitting]), fitting[0].cls,
                        list(dict.fromkeys(i for g in fitting for i in g.individuals)),
                        fitting[0].confidence,
                        "named before",
                        candidates=list(dict.fromkeys(
                            i for g in fitting for i in g.individuals or g.candidates)))
                named = join_words([local_name(str(i)) for i in inherited.individuals])
                meant = list(inherited.individuals or inherited.candidates)
                # "it" plays the part the new clause gives it, as a named phrase does:
                # the fridge found before cannot be brought, a cup is no place to put into
                fits = [i for i in meant if self._fits_role(i, role)]
                grounded = Grounded(phrase.said(), inherited.cls, [],
                                    inherited.confidence, f"'{phrase.said()}' is "
                                    f"{named or inherited.phrase}, named before")
                grounded.candidates = fits
                grounded.individuals = [i for i in inherited.individuals if i in fits]
                grounded.area = inherited.area
                if not fits and role in ("object", "target"):
                    grounded.misfits = meant
                elif meant and not fits:
                    grounded.reason += f", and it cannot be {_ROLE_WORDS.get(role, role)}"
                return grounded
            return Grounded(phrase.said(), reason=f"nothing was named before that "
                                                  f"'{phrase.said()}' could be",
                            unresolved=True)
        text = phrase.text
        if phrase.number is not None and split_rank(text.split()) is None:
            # "two cups" is about cups: the number chooses, it is no part of the noun (but
            # of "the 2 cups closest to the sofa" it says how many are closest)
            said = text.split()
            if str(phrase.number) in said:
                said.remove(str(phrase.number))
            text = " ".join(said)
        said = text.split()
        if head and any(w in ("one", "ones") for w in said):
            # "the red one" is the red cup; "one of the cups" says how many, not what
            text = " ".join(head if w in ("one", "ones") and said[i + 1:i + 2] != ["of"]
                            else w for i, w in enumerate(said))
        if phrase.location is not None:
            relation, where = phrase.location
            said = {"to": "in", "from": "from"}.get(relation) or RELATION_WORDS.get(relation,
                                                                             "in")
            text = f"{text} {said} {where.text}"
        landmark_note = ""
        said = text.split()
        named = next((g.individuals for g in context if len(g.individuals) == 1), None) \
            if len(said) > 1 and said[-1] == "it" else None
        if named:
            # "recycle the can next to it": the place is the one thing named before
            text = " ".join([*said[:-1], self._said_as(named[0])])
            landmark_note = f"'it' is {local_name(str(named[0]))}, named before"
        if phrase.everything:
            return self._everything(phrase)
        if phrase.odd:
            return Grounded(phrase.said(), reason="a direction is no part of a noun phrase")
        within = {"object": OBJECTS, "target": None, "area": None, "thing": None}[role]
        analysis = self._classes(without_quantity(text), within)
        if not analysis.groundings and within is not None:
            analysis = self._classes(without_quantity(text), None)
        classes = analysis.groundings
        named = self._individuals(without_quantity(text))
        if classes and classes[0].confidence < KNOWN:
            # a weak reading of the words ("creme brulee" as some food) means no individual
            # of it; one named by its label still counts
            named = [c for c in named if c.confidence >= KNOWN]
        found = [c for c in named if self._fits_role(c.iri, role)]
        # (what has no body, a point of a recorded trajectory, plays no part at all)
        misfits = [c for c in named if not self._fits_role(c.iri, role)
                   and c.iri in self._physical]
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
        wrong_colour = self._colour_missed(analysis.attributes, found)
        if wrong_colour:
            # "the green mug" where every mug has another colour: none is meant
            grounded.misses = wrong_colour
        elif found:
            top = found[0].confidence
            kept = [c for c in found if c.confidence >= TIE * top]
            if classes and self._any_of_class(phrase):
                # a labelled "cupboard" comes first, but "the cupboards" are all of them
                # (not those an attribute ruled out: "the blue cups")
                kinds = {classes[0].cls, *(c.cls for c in kept if c.cls is not None)}
                kept += [c for c in found if c not in kept and c.cls is not None
                         and c.confidence >= TIE * UNLABELLED * top
                         and any(is_a(self.kb, c.cls, k) for k in kinds)]
            if classes and classes[0].cls == KNOWROB.Food and "eat" in text.split():
                # food that is a drink too (milk) is drunk: "something to eat", "I'm
                # hungry" mean the rest, when there is any ("put the food away" is all)
                eaten = [c for c in kept if c.cls is None or not is_a(self.kb, c.cls,
                                                                      KNOWROB.Drink)]
                kept = eaten or kept
            found_there = next((g.candidates for g in context[:1] if g.phrase == FOUND_THERE),
                               [])
            just_named = [c for c in kept if c.iri in found_there]
            if role == "object" and phrase.definite and just_named and len(kept) > 1 \
                    and not self._plural(phrase):
                # "what is on the right table? throw the bottle away": the bottle just
                # found there, not the one nearest to me
                kept = just_named
            grounded.candidates = [c.iri for c in kept]
            grounded.reasons = {c.iri: c.reason for c in kept}
            grounded.confidence = top
            if not classes or not any(is_a(self.kb, c.cls, grounded.cls) for c in kept
                                      if c.cls is not None):
                grounded.cls = kept[0].cls
            grounded.reason = kept[0].reason
        elif misfits and role in ("object", "target"):
            grounded.misfits = [c.iri for c in misfits]
            grounded.reason = misfits[0].reason
            grounded.cls = grounded.cls or misfits[0].cls
        elif not classes:
            grounded.reason = analysis.note
        else:
            source = phrase.location is not None and phrase.location[0] == "from"
            grounded.misses = self._place_missed(text, role, source)
        if landmark_note:
            grounded.note = landmark_note
        return grounded

    def _place_missed(self, text: str, role: str, source: bool = False) -> str:
        """For a phrase with a stated place that holds for none: what there is instead."""
        words = [w for w in words_of(without_quantity(text))]
        target, relation, landmark = split_relation(words)
        if relation is None:
            return ""
        counted = next((w for w in target if w in ORDINALS), None)
        there = self._individuals(" ".join(w for w in words if w != counted)) \
            if counted is not None else []
        if there:
            # "the second cup on the coffee table", one there: no second one; counted in
            # the stack of them when some stand one over another (extremes.stack)
            noun = singular(self.lexicon, head_noun(" ".join(
                w for w in target if w != counted and w not in POSITION_WORDS)))
            pile = stack(self.kb, [c.iri for c in there])
            counted_in = pile if len(pile) > 1 else [c.iri for c in there]
            return (f"I see only {len(counted_in)} "
                    f"{noun if len(counted_in) == 1 else plural(noun)} "
                    + ("one over another " if len(pile) > 1 else "")
                    + f"{RELATION_WORDS.get(relation, relation)} the "
                    f"{strip_det(' '.join(landmark))}: "
                    + join_words([local_name(str(c)) for c in counted_in]))
        named = self._individuals(" ".join(target))
        readings = self._classes(" ".join(target), None).groundings
        if readings and readings[0].confidence < KNOWN:
            # a guess at the words ("cake" as some food) is not what they are: as in
            # _ground_phrase, only individuals named by their label count
            named = [c for c in named if c.confidence >= KNOWN]
        others = [c.iri for c in named if self._fits_role(c.iri, role)]
        if not others:
            return ""
        noun = singular(self.lexicon, head_noun(" ".join(target)))  # "books" -> "book"
        said = f"{len(others)} {plural(noun) if len(others) > 1 else noun}"
        where = " ".join(landmark)
        if len(others) == 1:
            said = self.words.name(others[0])
        if not self._individuals(where) and not self._individuals(head_noun(where)):
            return f"I see {said}, but there is no {head_noun(where)} here"
        landmark_said = strip_det(where) and "the " + strip_det(where)
        if said_not(words, target):
            # "the cheese not in the fridge", every cheese in it
            return (f"I see {said}, but {'it is' if len(others) == 1 else 'all are'} "
                    f"{RELATION_WORDS.get(relation, relation)} {landmark_said}")
        if relation == "having":
            return (f"I see {said}, but {'it does not have' if len(others) == 1 else 'none has'}"
                    f" {landmark_said}")
        how = "in or on" if source else RELATION_WORDS.get(relation, relation)
        if relation == "part" and all(o in self._movable for o in others):
            how = "in or on"  # "the milk of the fridge": a thing is no part of furniture
        return (f"I see {said}, but {'it' if len(others) == 1 else 'none'} is "
                f"{'not ' if len(others) == 1 else ''}{how} {landmark_said}")

    def _search_areas(self, phrase: Phrase) -> tuple[str | None, list[URIRef]]:
        """The relation and the rooms or pieces of furniture a phrase places its object
        in ("a book in the kitchen": in, [Kitchen1]; "the saucer in the drawers": every
        drawer), those a search could look at (with furniture in them)."""
        if phrase.location is not None:
            relation, where = phrase.location[0], phrase.location[1].text
        else:
            words = words_of(without_quantity(phrase.text))
            target, relation, landmark = split_relation(words)
            where = " ".join(landmark)
            if said_not(words, target):
                return None, []  # "a cup not in the dishwasher": anywhere else
        if relation not in ("in", "on", "from") or not where:
            return None, []
        found = [c for c in self._individuals(where) if c.iri not in self._movable]
        if not found or found[0].confidence < KNOWN:
            return relation, []
        graph = scene_graph(self.kb)
        return relation, [c.iri for c in found if c.confidence >= TIE * found[0].confidence
                          and graph.has_furniture_in(c.iri)]

    def _search_area(self, phrase: Phrase, holding: URIRef | None = None) -> URIRef | None:
        """The one room or piece of furniture a search for the phrase's object looks in
        ("find a book in the kitchen"), or None: no place named, several ("in the
        drawers", "in the room"), or none with anything to search. With ``holding``: the
        named place that holds that individual ("the saucer in the drawers": the drawer
        it is in)."""
        relation, areas = self._search_areas(phrase)
        if holding is not None:
            held = [a for a in areas if self._at(holding, relation or "in", a)]
            return held[0] if len(held) == 1 else None
        return areas[0] if len(areas) == 1 else None

    def _fits_role(self, iri: URIRef, role: str) -> bool:
        """Whether an individual can play the part: a thing to move is movable; a place
        (where to, from where, an area) is furniture or a room, with a pose and a size
        (not a point of a recorded trajectory)."""
        if role == "object":
            return iri in self._movable
        if role == "thing":
            return True
        return iri not in self._movable and iri in self._physical

    def _everything(self, phrase: Phrase) -> Grounded:
        """"Everything (on the table)": every movable object (there), and which place was
        taken when the words name several."""
        members = sorted(self._movable, key=str)
        reason = "every movable object of the map"
        note = ""
        if phrase.location is not None:
            relation, where = phrase.location
            places = self._individuals(where.text)
            if places:
                # "on the tables", "on a table": on any of them; "on the table": the best
                # named, the nearest of those named as well (and the answer says which)
                best = [c.iri for c in places if c.confidence >= TIE * places[0].confidence]
                any_of = self._plural(where) or where.quant == "any"
                named = best if any_of else self._nearest(best)[:1]
                if len(best) > 1 and not any_of:
                    note = (f"there are {len(best)} {plural(head_noun(strip_det(where.text)))}"
                            f": {join_words([self.words.name(p) for p in best])}; I took "
                            f"{self.words.name(named[0])}")
                    note += ", the nearest to me" if self.start is not None else ""
                members = [m for m in members if any(self._at(m, relation, place)
                                                     for place in named)]
                reason = (f"every movable object {relation} "
                          f"{join_words([local_name(str(p)) for p in named])}")
            else:
                members = []
                reason = f"nothing is called '{where.text}' here"
        grounded = Grounded(phrase.said(), HOMEKB.EverydayObject, [], 1.0, reason)
        grounded.candidates = members
        grounded.note = note
        return grounded

    def _at(self, obj: URIRef, relation: str, place: URIRef) -> bool:
        """Whether the computed relations put ``obj`` in or on ``place`` (:func:`placed`)."""
        return placed(self.kb, self.kb.derived, obj, relation, place)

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
        # an ordinal counted from an end is judged ("the second drawer": its reason says
        # "the second from the top", see extremes.apply_extremes)
        unjudged = unjudged_words(phrase, grounded, candidates)
        if unjudged:
            # "a clean cup", "the dirty plates", "a cold drink": the map does not say, and
            # the answer says so
            which = "whether it is" if len(candidates) == 1 else \
                "which are" if self._plural(phrase) or phrase.everything else "which is"
            step.notes.append(f"the map does not say {which} {join_words(unjudged)}")
        if phrase.number is not None:
            grounded.individuals = candidates[:phrase.number]
            if len(candidates) < phrase.number:
                # "a few plates" is about three, not a number said
                asked = next((q for q in ("a few", "several")
                              if phrase.text.startswith(f"{q} ")), phrase.number)
                step.notes.append(f"you asked for {asked}, there "
                                  f"{'is' if len(candidates) == 1 else 'are'} only "
                                  f"{len(candidates)}")
            return
        if phrase.everything or phrase.quant == "all" or self._plural(phrase):
            grounded.individuals = candidates
            return
        if phrase.quant == "random":
            grounded.individuals = [self.random.choice(sorted(candidates, key=str))]
            step.notes.append(f"picked {local_name(str(grounded.individuals[0]))} at random "
                              f"of {len(candidates)}")
            return
        # "the farthest cup" is the farthest from me; "the cup farthest from the sofa" not
        ranked = split_rank(phrase.text.split())
        farthest = [w for w in (ranked[0] if ranked else phrase.text.split()) if w in FARTHEST]
        known = [c for c in candidates if self._distance(c) < math.inf] if farthest else []
        known = self._nearest([c for c in known if prefer is None or prefer(c)] or known)
        if len(known) > 1:
            # "the farthest cup": of those whose place is known (and preferred), the last
            # by distance
            grounded.individuals = known[-1:]
            step.notes.append(f"I took {local_name(str(known[-1]))}, the {farthest[0]} of "
                              f"{len(candidates)} from me")
            return
        unseen = "colour is not known" in grounded.reason
        if len(candidates) == 1 or phrase.quant == "any" or not phrase.definite:
            # "recycle a bottle and then a bottle": one that no step before moves
            fresh = [c for c in candidates if c not in self._moved] \
                if phrase.quant == "any" or not phrase.definite else []
            grounded.individuals = (fresh or candidates)[:1]
            if unseen:
                # "the green mug": none is known to be green, this one may be
                step.notes.append(f"none is known to be {self._colour_said(phrase)}; the map "
                                  f"records no colour for {local_name(str(candidates[0]))}")
            return
        # "the cup" and there are several: ambiguous
        names = [f"{local_name(str(c))} {self.words.place(c)}" for c in candidates]
        if self.choose is not None:
            question = f"Which {head_noun(phrase.text)} do you mean: {join_words(names, 'or')}?"
            chosen = self.choose(question, candidates)
            grounded.individuals = [chosen]
            return
        grounded.individuals = candidates[:1]
        step.status = AMBIGUOUS
        extra = "" if self.start is None else ", the nearest to me"
        if prefer is not None and prefer(candidates[0]):
            extra = f", the nearest {why}" if self.start is not None else f", {why}"
        noun = head_noun(phrase.text)
        same_size = ALL_SAME_SIZE in grounded.reason
        # the candidates named are all of the kind: "the dirty cup" among 7 cups, of no
        # known colour or of one size, names 7 cups, not 7 dirty cups
        noun = without_attributes(noun)
        nouns = "things it could be" if phrase.pronoun else plural(noun)
        tie = next((said for said, relation in RANK_PHRASES.items()
                    if f"as {relation} as another" in grounded.reason
                    and f" {said} " in f" {phrase.text} "), None)
        if tie is not None:
            # "the bottle closest to the bin", two as close: the tie, then the choice
            landmark = phrase.text.split(f" {tie} ", 1)[1]
            nouns += (" as close to " if RANK_PHRASES[tie] == "nearest" else " as far from ") \
                + f"{landmark} as each other"
        step.notes.append(f"there are {len(candidates)} {nouns}: "
                          f"{join_words(names)}; I took {local_name(str(candidates[0]))}"
                          f"{extra}")
        if unseen:
            step.notes.append("the map records no colour for them")
        if same_size:
            step.notes.append(ALL_SAME_SIZE)
        level = re.search(ALL_LEVEL.format("[a-z ]+"), grounded.reason)
        if level:
            step.notes.append(level.group(0))

    def _colour_missed(self, attributes: Sequence[str], found: list[IndividualCandidate]
                       ) -> str:
        """When the phrase asks for a colour and every candidate is known to have another:
        what they are instead ("I see 2 mugs, but none is green: Mug1 is red ..."), else
        ""."""
        colour = next((w for w in attributes if w in COLOURS), None)
        if colour is None or not found:
            return ""
        seen = [(c, colour_of(self.kb, c.iri)) for c in found]
        if any(rgb is None or nearest_colour(rgb) == colour for _, rgb in seen):
            return ""
        if len(found) == 1:
            return (f"I see {local_name(str(found[0].iri))}, but it is "
                    f"{nearest_colour(seen[0][1])}, not {colour}")  # type: ignore[arg-type]
        noun = self.lexicon.name(found[0].cls) if found[0].cls is not None else "thing"
        return (f"I see {len(found)} {plural(noun)}, but none is {colour}: " + join_words(
            [f"{local_name(str(c.iri))} is {nearest_colour(rgb)}" for c, rgb in seen[:6]
             if rgb is not None]))

    @staticmethod
    def _colour_said(phrase: Phrase) -> str:
        return next((w for w in phrase.text.split() if w in COLOURS), "of that colour")

    def _any_of_class(self, phrase: Phrase) -> bool:
        """Whether the phrase may mean any or all individuals of its class ("the cups",
        "a cup", "two cups", "a random cup"), not one it names ("the cup")."""
        return (phrase.number is not None or phrase.quant in ("all", "any", "random")
                or not phrase.definite or self._plural(phrase))

    def _plural(self, phrase: Phrase) -> bool:
        if phrase.pronoun:
            return phrase.pronoun in PLURAL_PRONOUNS
        words = without_quantity(phrase.text).split()
        content = [w for w in words if w not in ("the", "my", "your", "our", "his", "her",
                                                 "their", "its", "these", "those")]
        if not content:
            return False
        if words and words[0] in ("these", "those"):
            return True
        if any(w in COLLECTIVE for w in content):
            return True
        # the head noun is the last word before any place ("cups on the table")
        cut = place_cut(content)
        head = content[cut - 1] if cut else content[-1]
        return self.lexicon.lemma(head) != head

    # ------------------------------------------------------------------ one clause
    def _step(self, clause: Clause, context: list[Grounded]) -> Step:
        step = Step(clause.intent)
        respelled = clause.respelled if clause.respelled != self._respelled_said else None
        if respelled:
            step.notes.append(respelled)
            self._respelled_said = respelled
        if clause.unread:
            step.notes.append(f"I took '{clause.unread}' as said to me, not as a request")
        head = None
        if clause.objects and not clause.objects[0].everything:
            head = head_noun(clause.objects[0].text)
        if head in ("one", "ones") and self._last_head:
            head = self._last_head  # "... and then another one": of the noun said before
        elif head is not None and not clause.objects[-1].pronoun \
                and not clause.objects[-1].everything:
            # (the last said: "a cup and a plate and then another one" is a plate)
            self._last_head = head_noun(clause.objects[-1].text)
        # finding, counting and asking may be about furniture too ("where is the top drawer")
        role = "thing" if clause.intent in ("find", "count", "query") else "object"
        if clause.source is not None and clause.source.pronoun and context:
            # "put the cup on the counter, then take the fork from it": the place named
            source = self._ground(clause.source, "target", context, None)
            if len(source.individuals) == 1:
                clause = replace(clause, source=Phrase(
                    text=self._said_as(source.individuals[0]), definite=True))
        for index, phrase in enumerate(clause.objects):
            sourced = clause.source is not None and phrase.location is None
            if sourced:
                # "the cup from the kitchen", "the plate from the table": in or on it
                phrase.location = ("from", clause.source)
            grounded = self._ground(phrase, role, context, head)
            if sourced and not grounded.candidates and index < len(clause.objects) - 1:
                # "bring me the remote and the book from the sofa", the remote elsewhere:
                # the place is said of the last of them
                phrase.location = None
                grounded = self._ground(phrase, role, context, head)
            furniture = grounded.misfits and not grounded.candidates or role != "object" \
                and grounded.candidates and not any(self._fits_role(c, "object")
                                                    for c in grounded.candidates)
            another = self._another_place(clause, index, role, context, head) \
                if index and furniture else None
            if another is not None:
                phrase, grounded = another
                clause = replace(clause, objects=[*clause.objects[:index], phrase,
                                                  *clause.objects[index + 1:]])
            step.objects.append(grounded)
            if grounded.note:
                step.notes.append(grounded.note)
        if clause.either and len(step.objects) > 1 and clause.form not in ("check", "exists"):
            # "bring me the cheese or the butter": one of them; "is the remote or the book
            # on the sofa?" asks of both
            self._one_of(clause, step)
        # "bring me 0 cups", "bring me no cups" (a question may ask about "no cups");
        # "bring me the milk and no cups" brings the milk
        zeros = [] if clause.form in ("check", "exists", "compare") else [
            k for k, p in enumerate(clause.objects) if p.says_none()]
        if zeros and len(zeros) < len(clause.objects):
            step.notes.append("no " + join_words([strip_det(without_quantity(
                clause.objects[k].text)) for k in zeros]) + ", as you said")
            kept = [k for k in range(len(clause.objects)) if k not in zeros]
            clause = replace(clause, objects=[clause.objects[k] for k in kept])
            step.objects = [step.objects[k] for k in kept]
            zeros = []
        zero = clause.objects[zeros[0]] if zeros else None
        if zero is not None:
            step.status = NOT_UNDERSTOOD
            step.answer = ("A table set for no one needs nothing on it." if clause.form ==
                           "setting" else f"You asked for {zero.said()}: there is nothing to do.")
            return step
        if clause.form == "setting" and clause.objects[0].number is None:
            step.status = NOT_UNDERSTOOD
            said = clause.objects[0].text.removeprefix("place setting for ")
            step.answer = (f"I don't know how many people '{said}' is; say how many, as in "
                           "'set the table for two'.")
            return step
        heads = [head_noun(p.text) for p in clause.objects if not p.everything]
        left = sum(_count_only(p) or 0 for p in clause.excepted)
        for phrase in clause.excepted:
            if not _count_only(phrase):
                step.excepted.append(self._except_phrase(phrase, context, heads or [head]))
        excluded = self._excluded(step)
        if left:
            excluded |= self._leave_some(step, excluded, left)
        for g in step.excepted:
            g.individuals = list(g.candidates)
        emptied, removed = [], []
        for g in step.objects:
            had = bool(g.candidates)
            removed += [c for c in g.candidates if c in excluded]
            g.candidates = [c for c in g.candidates if c not in excluded]
            if had and not g.candidates:
                emptied.append(g)
        step.score = sum(_score(g) for g in step.objects + step.excepted)
        if left and emptied and len(emptied) < len(step.objects) \
                and len(clause.objects) == len(step.objects):
            # "recycle the cans and the bottles except 2": the two left may be both cans,
            # which then are no part of the step (not missing)
            kept = [k for k, g in enumerate(step.objects) if all(g is not e for e in emptied)]
            step.objects = [step.objects[k] for k in kept]
            clause = replace(clause, objects=[clause.objects[k] for k in kept])
            emptied = []
        if emptied and len(emptied) == len(step.objects) and clause.form == "exists":
            # "is there anything on the sofa besides the book?": no, only the book ("is
            # there nothing ... except the book?": yes)
            step.query = {"exists": False, "objects": []}
            none = all(p.says_none() for p in clause.objects)
            step.answer = ("Yes, only " if none else "No, only ") + join_words(
                [local_name(str(i)) for i in dict.fromkeys(removed)]) + "."
            if none:
                step.query["none"] = True
            return step
        if emptied and len(emptied) == len(step.objects):
            # "bring me the cup except the cup": nothing named is left, nothing to search
            step.status = NOT_UNDERSTOOD
            step.score -= 3.0
            said = join_words([g.phrase for g in emptied])
            step.answer = (f"You excepted all of {said}: nothing is left, there is "
                           "nothing to do.")
            if left:  # "recycle all the bottles but 3", with 2 here
                there = len(set(removed))
                things = join_words([strip_det(without_quantity(g.phrase)) for g in emptied])
                step.answer = (f"There {'is' if there == 1 else 'are'} only {there} "
                               f"({things}) here: all but {_count_said(left)} leaves none.")
            return step
        person = self._person(clause.target) if clause.intent == "put" \
            and clause.relation == "to" and clause.target is not None else None
        if person is not None:
            # "give the cup to Fred", "take the milk to my mum": the map has no people
            things = join_words([g.phrase for g in step.objects]) or "it"
            step.status = IMPOSSIBLE
            head = person.split()[-1]
            are = head in ("they", "we") or self.lexicon.lemma(head.lower()) != head.lower()
            step.answer = (f"I can only bring things to you: the map does not say where "
                           f"{person} {'are' if are else 'is'} (say 'bring me "
                           f"{spoken_back(things)}').")
            return step
        if clause.target is not None:
            # a place beside or under which to put something may be a thing that moves
            # ("put the remote next to the book"): only in and on need a receptacle
            role = "target" if clause.relation in RECEPTACLE_RELATIONS else "thing"
            step.target = self._ground(clause.target, role, context, head)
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
        elif respelled:  # a refusal says too what it took the words as
            step.answer = f"{step.answer} ({respelled})".strip()
        return step

    def _another_source(self, clause: Clause, before: Clause | None,
                        context: list[Grounded]) -> Clause:
        """"Bring me the cups from the coffee table and the counter": a step said as
        only a piece of furniture after one that said where its things are from is those
        things from there (the clause before, from that place); the clause as it is
        otherwise."""
        if not clause.ellipsis or before is None or before.source is None \
                or clause.source is not None or not clause.objects:
            return clause
        for place in clause.objects:
            if place.everything or place.pronoun or place.quant or place.place_relation:
                return clause
            grounded = self._ground(place, "object", context, None)
            if grounded.candidates or not grounded.misfits:
                return clause
        # (the step before said its source of each of its things: not of these)
        things = [replace(p, location=None if p.location == ("from", before.source)
                          else p.location) for p in before.objects]
        if len(clause.objects) == 1:
            return replace(before, objects=things, source=clause.objects[0], ellipsis=True)
        # "... and the counter and the dishwasher": those things from each of them
        return replace(before, objects=[replace(p, location=("from", place))
                                        for place in clause.objects for p in things],
                       source=None, ellipsis=True)

    def _another_place(self, clause: Clause, index: int, role: str,
                       context: list[Grounded], head: str | None
                       ) -> tuple[Phrase, Grounded] | None:
        """"Put the cups from the coffee table and the counter in the dishwasher": a
        piece of furniture joined to a thing said with its place is another place of that
        thing ("the cups from the counter"), when the thing is found there: that phrase
        and its grounding; None otherwise."""
        phrase, before = clause.objects[index], clause.objects[index - 1]
        if before.head_text is None or before.place_relation is None or phrase.everything \
                or phrase.pronoun or phrase.place_relation is not None or phrase.quant:
            return None
        for relation in dict.fromkeys([before.place_relation, "from"]):
            # "the cups on the coffee table and the dishwasher": those in it, too
            there = replace(before, text=f"{before.head_text} {relation} {phrase.text}",
                            location=None, place_relation=relation)
            grounded = self._ground(there, role, context, head)
            if grounded.candidates:
                return there, grounded
        return None

    def _leave_some(self, step: Step, excluded: set[URIRef], count: int) -> set[URIRef]:
        """"Recycle all the bottles but one": of the things meant (less those excepted by
        name), the ``count`` farthest from me are left (the nearest are done), said in a
        note; all of them when there are no more than that."""
        meant = [c for g in step.objects for c in g.candidates if c not in excluded]
        ranked = self._nearest(list(dict.fromkeys(meant)))
        kept = set(ranked[max(0, len(ranked) - count):])
        if kept:
            names = join_words([local_name(str(i)) for i in ranked if i in kept])
            step.notes.append(f"I leave {names}, as you said all but {_count_said(count)}"
                              + (", the farthest from me" if self.start is not None else ""))
        return kept

    def _except_phrase(self, phrase: Phrase, context: list[Grounded],
                       heads: list[str | None]) -> Grounded:
        """An excepted phrase; "the one in the drawer" is one of the objects named, the
        first whose noun finds one ("the plates and the forks except the one in ..."), and
        "the ones on the table" those of every noun named ("recycle the cans and the
        bottles, except the ones on the right table")."""
        first = self._ground(phrase, "object", context, heads[0])
        said = phrase.text.split()
        if not first.candidates and not phrase.everything and "one" not in said \
                and "ones" not in said:
            held = self._held_by_place(phrase, context)
            if held is not None:
                return held
        if "ones" in said and len(heads) > 1:
            for head in heads[1:]:
                other = self._ground(phrase, "object", context, head)
                first.candidates = list(dict.fromkeys([*first.candidates, *other.candidates]))
                first.individuals = list(dict.fromkeys([*first.individuals,
                                                        *other.individuals]))
            return first
        if first.candidates or not any(w in ("one", "ones") for w in said):
            return first
        for head in heads[1:]:
            other = self._ground(phrase, "object", context, head)
            if other.candidates:
                return other
        return first

    def _held_by_place(self, phrase: Phrase, context: list[Grounded]) -> Grounded | None:
        """An excepted place, read as what is there ("tidy up everything except the living
        room": what is in it; "... except the sofa": what is on it); None when the words
        name no place."""
        place = self._ground(phrase, "area", context, None)
        places = place.individuals or place.candidates
        if not places:
            return None
        relation = "in" if places[0] in self._rooms or \
            relations_of(self.kb).is_container(places[0]) else "on"
        held = self._everything(Phrase(text="everything", everything=True, quant="all",
                                       location=(relation, phrase)))
        held.phrase = f"what is {relation} {phrase.said()}"
        return held

    def _one_of(self, clause: Clause, step: Step) -> None:
        """"the cheese or the butter": the first that the home has (the first said, when
        none is there)."""
        pairs = list(zip(clause.objects, step.objects, strict=False))
        chosen = next(((p, g) for p, g in pairs if g.candidates), pairs[0])
        said = [g.phrase for _, g in pairs]
        clause.objects, step.objects = [chosen[0]], [chosen[1]]
        step.notes.append(f"you said {join_words(said, 'or')}: I took {chosen[1].phrase}")

    def _select_objects(self, clause: Clause, step: Step, *, search: bool = False,
                        in_area: bool = False, prefer: Callable[[URIRef], bool] | None = None,
                        why: str = "") -> bool:
        """Select what each object phrase of the clause means (``prefer`` and ``why`` as
        in :meth:`_select`); True when one meant nothing and the step ends (see
        :meth:`_missing`)."""
        for phrase, grounded in zip(clause.objects, step.objects, strict=False):
            self._select(phrase, grounded, step, prefer, why)
        return self._missing(step, clause.objects, search=search, in_area=in_area)

    def _missing(self, step: Step, phrases: Sequence[Phrase],
                 grounded_as: Sequence[Grounded] | None = None, *, search: bool = False,
                 in_area: bool = False) -> bool:
        """Mark the step when an object phrase meant nothing; True when the step ends.
        ``grounded_as``: the phrases' groundings (the step's objects when not given).
        ``search``: a thing the map does not show is searched for; ``in_area``: a
        search looks only in the room or furniture the phrase names (a find: "find a
        book in the kitchen" searches the kitchen even when the map shows books
        elsewhere)."""
        pairs = zip(phrases, step.objects if grounded_as is None else grounded_as,
                    strict=False)
        for phrase, grounded in pairs:
            if grounded.individuals or grounded.candidates:
                continue
            said = without_quantity(phrase.said())
            area = self._search_area(phrase) if search and in_area else None
            if area is None and search:
                area = grounded.area  # "and then bring it": where the find looked
            # "everything on the oven" with nothing there names nothing to search for
            searchable = search and not phrase.everything and grounded.cls is not None \
                and grounded.confidence >= KNOWN and any(is_a(self.kb, grounded.cls, root)
                                                         for root in OBJECTS)
            if grounded.misses and area is not None and searchable:
                # "find a book in the kitchen": none there that the map shows; look there
                # (furniture is not searched for: the map says where it stands)
                grounded.area = area
                step.status = SEARCH
                step.search.append({"phrase": said, "class": str(grounded.cls),
                                    "confidence": grounded.confidence, "within": str(area),
                                    "elsewhere": grounded.misses})
                continue
            if grounded.misses:
                step.status = UNKNOWN
                step.answer = grounded.misses + "."
                return True
            if grounded.misfits:
                grounded.individuals = grounded.misfits[:1]
                step.status = IMPOSSIBLE
                step.answer = (f"I can't move {self.words.name(grounded.misfits[0])}: it is "
                               "furniture, not a thing I can carry.")
                return True
            if searchable:
                step.status = SEARCH
                grounded.area = area
                step.search.append({"phrase": said, "class": str(grounded.cls),
                                    "confidence": grounded.confidence,
                                    "within": None if area is None else str(area)})
                continue
            step.status = UNKNOWN
            noun = head_noun(said) if phrase.everything is False else "things"
            nearest = ""
            if grounded.cls is not None:
                nearest = (f" (the nearest thing I know is {self.lexicon.name(grounded.cls)},"
                           f" {short(str(grounded.cls))}, with confidence "
                           f"{grounded.confidence:.2f}: {grounded.reason})")
            elif grounded.reason:
                nearest = f" ({grounded.reason})"
            spelled = re.search(r"spelled like the [a-z ]+ '([^']+)'", grounded.reason)
            if phrase.pronoun:
                step.answer = f"I don't know what '{said}' means here: {grounded.reason}."
            elif spelled and grounded.cls is not None:
                # "the cerael": a guess by its spelling only, asked back, not acted on
                step.answer = (f"I don't know the word '{head_noun(said)}'; did you mean "
                               f"{spelled.group(1)}?{nearest}")
            elif phrase.everything and phrase.location is not None \
                    and grounded.reason.startswith("every movable object") \
                    and not any(c.iri in self._movable
                                for c in self._individuals(phrase.location[1].text)[:1]):
                # "empty the oven", "clear the table" with nothing there: nothing to do
                step.status = OK
                relation, where = phrase.location
                how = "in or on" if relation == "from" else RELATION_WORDS.get(relation,
                                                                               relation)
                step.answer = f"There is nothing {how} {where.text}."
            elif phrase.everything:
                step.answer = f"I don't see anything there: {grounded.reason}."
            else:
                noun = noun if self._plural(phrase) else plural(noun)
                kin = self._kin_in_map(grounded.cls) if grounded.confidence >= KNOWN else None
                if kin is not None:
                    # "put the mug in the dishwasher" with cups only: say what there is
                    things, kind = kin
                    step.answer = (f"I don't see any {noun} here, but I see {things} "
                                   f"({kind}): say which you mean.")
                else:
                    step.answer = f"I don't see any {noun} here{nearest}."
            return True
        return False

    def _kin_in_map(self, cls: URIRef | None) -> tuple[str, str] | None:
        """Things of the map of the kind just above ``cls`` (for a mug: the cups; for a
        glass: the cups, drinking vessels too), said as "7 cups" and how they are kin
        ("a mug is a kind of cup"); None when the map has none."""
        if cls is None:
            return None
        lex = self.lexicon
        for parent in sorted(lex.parents.get(cls, ()), key=str):
            if parent in OBJECTS or not lex.class_keys.get(parent):
                continue
            kin = sorted((o for o in self._movable if any(
                is_a(self.kb, t, parent) for t in self.kb.dataset.objects(o, RDF.type))),
                key=str)
            if not kin:
                continue
            kinds = sorted({t for o in kin for t in self.kb.dataset.objects(o, RDF.type)
                            if isinstance(t, URIRef) and is_a(self.kb, t, parent)
                            and t in lex.class_keys}, key=str)
            by_kind = [(k, sum(1 for o in kin if (o, RDF.type, k) in self.kb.dataset))
                       for k in kinds]
            things = join_words([f"{n} {plural(lex.name(k)) if n != 1 else lex.name(k)}"
                                 for k, n in by_kind if n])
            name, wanted = lex.name(parent), lex.name(cls)
            how = (f"{article(wanted)} is a kind of {name}" if kinds == [parent]
                   else f"{plural(name)}, as {article(wanted)} is")
            return things, how
        return None


def _names_said(text: str) -> set[str]:
    """Words of ``text`` that read as names of people or brands, lower case: written with
    a capital inside a sentence ("give it to Fred", "the Kallax shelf"), or owning
    something ("Tim's cup"). They are not respelled."""
    said = set(re.findall(r"([A-Za-z]+)['\u2019]s\b", text))
    for match in re.finditer(r"\b[A-Z][a-z]+\b", text):
        before = text[:match.start()].rstrip()
        if before and before[-1] not in ".!?;:":
            said.add(match.group(0))
    return {w.lower() for w in said}


def _restates(wanted: Clause, clause: Clause) -> bool:
    """Whether ``clause`` asks for what the want before it said ("I'd like a cup of
    something, can you get me a cup?"): a bring of the same noun, not "another"."""
    if not wanted.wanted or clause.wanted or clause.intent != "bring" \
            or not wanted.objects or not clause.objects:
        return False
    heads = [[head_noun(p.text) for p in c.objects if not p.everything and not p.pronoun]
             for c in (wanted, clause)]
    return bool(heads[0]) and heads[0] == heads[1] and not any(
        "another" in p.text.split() or p.quant == "another" for p in clause.objects)


#: The words that, after a refusal, say what is to be done instead ("don't recycle the
#: cans but the bottles"); the others ("but not", "and leave", "without" ...) spare more.
DONE_EXCEPT = frozenset({"but", "except", "except for", "apart from", "other than"})


def _excepted_done(clauses: list[Clause]) -> list[Clause]:
    """"Don't recycle the cans but the bottles", "don't throw anything away except the
    cans": what a refusal to move things excepts with :data:`DONE_EXCEPT` is to be
    moved, a step of its own after the refusal (its "one" is the refused thing: "don't
    recycle the cans except the one on the left table"); "don't throw anything away and
    don't touch the mug" spares the mug too."""
    out: list[Clause] = []
    for clause in clauses:
        if not (clause.negated and clause.excepted and clause.except_words in DONE_EXCEPT
                and clause.intent in ("put", "put-away", "dispose", "bring")):
            out.append(clause)
            continue
        head = next((head_noun(p.text) for p in clause.objects if not p.everything), None)
        done = [replace(p, text=" ".join(head if w in ("one", "ones") and head else w
                                          for w in p.text.split()))
                for p in clause.excepted]
        out += [replace(clause, excepted=[]),
                replace(clause, negated=False, objects=done, excepted=[], ellipsis=True,
                    except_words=None)]
    return out


def _count_only(phrase: Phrase) -> int | None:
    """How many an excepted phrase leaves when it names only a count ("but one", "except
    2 ones", as :func:`homekb.kb.request_grammar._all_but` says them), else None."""
    said = phrase.text.split()
    if said == ["one"]:
        return 1
    if len(said) == 2 and said[0].isdigit() and said[1] == "ones":
        return int(said[0])
    return None


def _count_said(count: int) -> str:
    """A count as a person says it after "all but": "one", "2"."""
    return "one" if count == 1 else str(count)


#: The phrase of the things a question found ("what is on the counter"), for a later
#: "them" to mean.
FOUND_THERE = "what is there"


def _fold_picks(clauses: list[Clause]) -> list[Clause]:
    """"Take the cup off the table and put it in the dishwasher" is one put: a pick (or
    a fetch not said to be for the speaker: "grab the milk and put it away") whose "it"
    the next clause puts, throws away, puts away or brings ("get the milk and give it to
    me") is how that clause begins, so it is no step of its own; the next clause moves
    what the pick named, from where it said. "Pick it up and put it down" stays two:
    putting down is about what is held."""
    folded: list[Clause] = []
    for index, clause in enumerate(clauses):
        following = clauses[index + 1] if index + 1 < len(clauses) else None
        if following is not None and clause.form in ("pick", "fetch") and not clause.negated \
                and not following.negated and following.form != "down" \
                and following.intent in ("put", "put-away", "dispose", "bring") \
                and following.objects and all(p.pronoun for p in following.objects):
            picks = [clause]
            if any(p.pronoun in PLURAL_PRONOUNS for p in following.objects):
                # "take the milk from the table and the cheese from the fridge and put
                # them on the counter": every pick in a row, each from its own place
                while folded and folded[-1].form == clause.form and not folded[-1].negated:
                    picks.insert(0, folded.pop())
            objects = [replace(p, location=("from", pick.source))
                       if len(picks) > 1 and pick.source is not None and p.location is None
                       else p for pick in picks for p in pick.objects]
            clauses[index + 1] = replace(
                following, objects=objects,
                excepted=[*(e for pick in picks for e in pick.excepted), *following.excepted],
                source=following.source or (clause.source if len(picks) == 1 else None))
            continue
        folded.append(clause)
    return folded


#: The relations of a clause's target that make it a receptacle (None: not said).
RECEPTACLE_RELATIONS = (None, "in", "on", "to", "from")
#: Pronouns that stand for all of what was named before ("count the cups and bring them").
PLURAL_PRONOUNS = ("them", "they", "those", "these")
#: Statuses of a step that cannot be done as read.
_FAILED = (UNKNOWN, IMPOSSIBLE, NOT_UNDERSTOOD)
_ROLE_WORDS = {"area": "a room or a piece of furniture to tidy"}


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


#: People said as pronouns, as the answer names them ("bring the cup to him").
_PEOPLE_PRONOUNS = {"him": "he", "her": "she", "them": "they", "us": "we"}
#: WordNet's lexicographer files of nouns for people and for artifacts.
WORDNET_PEOPLE, WORDNET_ARTIFACTS = 18, 6

#: Verbs that move a thing to a place, which a request must then say.
_PLACING_VERBS = frozenset({"put", "place", "move", "set", "stick", "pop"})


def _place_left_out(text: str) -> str | None:
    """"Put the milk": the thing said (as said: "the milk"), when the request reads once
    a place is given ("... away"), else None."""
    said = words(text)
    while said and said[0] in ("please", ","):
        said = said[1:]
    while said and said[-1] in ("please", ","):
        said = said[:-1]
    if len(said) < 2 or said[0] not in _PLACING_VERBS or "," in said:
        return None
    try:
        readings = parse(" ".join([*said, "away"]))
    except NotUnderstood:
        return None
    if not any(len(clauses) == 1 and clauses[0].intent == "put-away" and clauses[0].objects
               for clauses in readings):
        return None
    return " ".join(said[1:])


def _readable_rest(text: str) -> str | None:
    """Of a request refused for its first verb ("feed the cat, then bring me the milk"),
    the part after a clause break that reads as a request on its own ("bring me the
    milk"), or None. Not done in part: the steps were asked together, maybe in order."""
    said = words(text)
    for k, word in enumerate(said):
        if word not in CLAUSE_BREAKS:
            continue
        rest = said[k + 1:]
        while rest and rest[0] in CLAUSE_BREAKS:
            rest = rest[1:]
        if not rest:
            return None
        try:
            parse(" ".join(rest))
        except NotUnderstood:
            continue
        return " ".join(rest)
    return None
