"""Parsing household requests: English text to the clauses it may say (no KB needed).

Two stages. :func:`lex` turns the words into tokens of word classes: the longest
fixed phrase of :data:`LEXICON` at each point ("could you" is POLITE, "get rid of"
DISPOSE, "in front of" REL, "a random" QUANT), else an open WORD; a verb that is also
a noun ("hand", "place", "count") is a verb only where a clause starts. The grammar
(``requests.lark``) over those classes is parsed by lark's Earley parser, which keeps
every reading of an ambiguous request ("put the cup on the counter in the drawer": the
cup that is on the counter goes into the drawer, or the cup goes onto "the counter in
the drawer"); :func:`parse` returns them all, as lists of :class:`Clause`, and
:mod:`homekb.kb.requests` keeps the reading whose noun phrases ground best.

Why a grammar and not spaCy: spaCy's English models are not on PyPI, and a request
to a household robot is a small language (a verb of a few kinds, noun phrases, a
place, negation, sequences) for which a hand-written grammar with the ontology as the
lexicon of nouns is exact. Why lark's Earley parser: it takes an ambiguous grammar as
written and returns every parse; an LALR or recursive-descent parser would need the
grammar rewritten to be unambiguous, which is exactly the information wanted here.
Why word classes: with every keyword a literal of the grammar, Earley's predictions
over hundreds of alternatives cost 5 to 15 ms per request on this project's machine;
over word classes the same grammar parses in about 1 to 5 ms, and step by step from
the rules each step can begin with (:mod:`homekb.kb.request_parser`) in 0.5 to 3 ms.

>>> [c.intent for c in parse("recycle a bottle and then a can")[0]]
['dispose', 'dispose']
"""

from __future__ import annotations

import itertools
import re
import unicodedata
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import NamedTuple

from lark import Token, Tree
from lark.exceptions import LarkError

from homekb.kb.colours import COLOURS
from homekb.kb.extremes import (
    MASS_WORDS,
    ORDINAL_WORDS,
    POSITION_WORDS,
    RANK_PHRASES,
    SIZE_WORDS,
)
from homekb.kb.request_parser import MAX_READINGS, combine, cut, fill, forget_parses, readings

#: Words of one request, at most: Earley parsing grows with the cube of the length, and
#: a longer request is better said in parts.
MAX_WORDS = 60
#: Longer requests are refused too (sixty words are rarely more than 400 letters; one
#: huge word would otherwise be echoed back in every answer).
MAX_CHARACTERS = 600

_CONTRACTIONS = {
    "don't": "do not", "dont": "do not", "doesn't": "does not", "didn't": "did not",
    "won't": "will not", "wont": "will not", "can't": "can not", "cannot": "can not",
    "shouldn't": "should not", "mustn't": "must not", "where's": "where is",
    "what's": "what is", "there's": "there is", "it's": "it is", "i'd": "i would",
    "i'm": "i am", "where'd": "where did", "let's": "let us", "we'd": "we would", "i've": "i have",
    "we've": "we have", "you've": "you have", "isn't": "is not", "aren't": "are not",
    "how's": "how is", "that's": "that is",
}
_NUMBERS = {"zero": "0", "two": "2", "three": "3", "four": "4", "five": "5", "six": "6",
            "seven": "7", "eight": "8", "nine": "9", "ten": "10", "eleven": "11", "twelve": "12"}
#: What "set the table for ..." may say besides a number: one person, or a meal (one
#: place setting; the map does not say how many live in the home).
_SETTING_FOR = {"one": 1, "myself": 1, "breakfast": 1, "lunch": 1, "dinner": 1,
                "supper": 1, "tea": 1}

#: The closed word classes of the grammar: class -> the words and fixed phrases of it.
#: Every other word is a WORD, an open noun-phrase word that grounding interprets.
LEXICON: dict[str, tuple[str, ...]] = {
    "POLITE": ("please", "could you", "can you", "would you", "will you", "would you mind",
               "do you mind", "kindly", "robot", "hey", "ok", "okay", "hi", "hello", "just",
               "only", "actually", "um", "uh", "hmm", "oh", "so", "well", "alright",
               "all right", "er", "erm", "maybe", "perhaps", "altogether", "all together",
               "in total", "sorry", "excuse me", "one by one", "one at a time",
               "quickly", "i want you to", "i would like you to", "i need you to", "go and",
               "go ahead and", "for me", "if you can",
               "when you can", "if possible", "right now", "now", "soon", "could you please",
               "tell me", "let me know", "find out", "too", "as well",
               "would you please", "can you please", "be so kind and",
               "would you be so kind as to", "could you be so kind as to",
               "be so kind as to", "would you kindly", "could you kindly", "anymore",
               "any more", "any longer", "when you get a chance", "when you have a chance",
               "if you get a chance", "when you have a moment", "if you have a moment",
               "when you have time", "if you have time", "at some point",
               # "when you're done with that, bring me the butter": after what it is doing
               "when you are done", "when you are done with that", "when you are done with this",
               "when you are finished", "when you are finished with that", "once you are done",
               "once you are done with that", "once you are finished", "when you have finished",
               "once you have finished", "when you are free", "when you are ready",
               "once you get a chance", "once you have a chance", "once you have a moment",
               "once you have time", "after you are done", "after you are finished",
               "after you have finished",
               # "is the milk still on the table": whether it is there now
               "still"),
    # alone, thanks are answered; with a request, polite words (see lex)
    "THANKS": ("thanks", "thank you", "thanks a lot", "thank you very much", "many thanks",
               "cheers", "thank you so much", "great thanks", "ok thanks", "okay thanks",
               # a closing word: nothing more is asked
               "that is all", "that is all for now", "that will be all", "that is it",
               "nothing else", "nothing more", "that is everything"),
    "NEG": ("do not", "never", "no need to", "you must not", "you should not",
            "please do not", "there is no need to", "i do not want you to",
            "i would rather you did not"),
    "THEN": ("then", "and then", "and after that", "after that", "and afterwards",
             "afterwards", "and next", "next", "and also", "also", "followed by",
             "finally", "and finally", "lastly", "and lastly", "and last", "after which"),
    # "first put the milk away, then ...": where a clause starts, an order already said
    # by the steps' order (see lex); elsewhere an open word ("the first drawer")
    "FIRST": ("first", "first of all", "to begin with", "to start with", "to start",
              "before anything else", "start by", "begin by"),
    "AND": ("and", "as well as", "plus"),
    # "after you bring me the milk, put the cup away", "put the cup away before you
    # ...": the steps in the order they are to be done (see _in_order); only before a
    # verb, elsewhere an open word
    "AFTER": ("after", "after you", "once", "once you", "once you have", "after you have",
              "as soon as", "as soon as you", "as soon as you have"),
    "BEFORE": ("before", "before you"),
    # "the fork goes in the drawer", "the milk should go in the fridge": a put said as
    # a statement (see _declared_puts); single "go", "goes" are BELONG words
    "GOES": ("should go", "must go", "needs to go", "need to go", "has to go", "have to go",
             "ought to go", "should be put", "should be kept", "should be stored",
             "belongs back", "should go back", "needs to go back"),
    # "the cheese or the butter": one of them
    "OR": ("or", "or else"),
    "NEG_WANT": ("i do not want", "i do not need", "we do not want", "we do not need",
                 "i would not like", "i no longer need", "i do not want any",
                 "i do not need any"),
    "BRING": ("bring", "fetch", "get", "grab", "bringing", "fetching", "getting",
              "go get", "go fetch", "go and get", "bring back"),
    "GIVE": ("give", "hand", "pass", "giving", "handing", "passing", "hand over",
             "pass over"),
    "WANT": ("i need", "i want", "i would like", "i would love", "we need", "we want",
             "i could use", "can i have", "could i have", "may i have", "can i get",
             "could i get", "can we have", "could we have", "i would like to have"),
    # a need said as a state: "I'm thirsty" asks for something to drink (see NEEDS)
    "NEED": ("i am thirsty", "i am hungry", "we are thirsty", "we are hungry",
             "i am so thirsty", "i am so hungry"),
    "ME": ("me", "us"),
    "HERE": ("to me", "to us", "here", "over here"),
    "FROM": ("from", "out of", "off", "off of"),
    "FIND": ("find", "locate", "look for", "search for", "search", "looking for",
             "i can not find", "we can not find", "i lost", "i have lost", "we lost",
             "i misplaced", "show me", "i cannot find", "we cannot find",
             "go find", "i am looking for", "help me find", "finding", "find me"),
    "WHERE": ("where",),
    # "where are you?" (and "where is the robot?", see lex): the robot itself
    "YOU": ("you",),
    "BE": ("is", "are", "was", "were"),
    # "where did I put", "where have we left", "where did you keep" ...
    "WHERE_PUT": (*(f"where {said}" for who in ("i", "we", "you") for said in (
                      *(f"did {who} {verb}" for verb in ("put", "leave", "keep", "place")),
                      *(f"have {who} {verb}" for verb in ("put", "left", "kept", "placed")))),
                  "have you seen", "did you see", "where did i last see",
                  "where can i find", "where could i find", "where do i find",
                  "where would i find", "where might i find", "where may i find",
                  "where will i find", "where should i look for"),
    # "where does the milk go?": where it belongs (see BELONG, SHOULD, KEPT)
    "WHERE_STORE": ("where should i put", "where do i put", "where shall i put",
                    "where should i keep", "where should i store", "where do i store",
                    "where should we put", "where should we keep", "where do we put",
                    "where do we keep", "where do you keep", "where do i keep",
                    "what should i do with", "what do i do with", "what shall i do with",
                    "what should we do with", "what do we do with"),
    "BELONG": ("go", "belong", "goes", "belongs", "be kept", "be stored", "be put away",
               "go back", "be put"),
    "SHOULD": ("should", "shall", "must", "ought to"),
    # "should the milk be in the fridge?" (only after SHOULD, see _CLOSED_AFTER)
    "BE_INF": ("be",),
    "KEPT": ("kept", "stored", "usually kept", "normally kept", "supposed to go",
             "supposed to be kept", "meant to go", "supposed to be"),
    "KNOW_WHERE": ("do you know where", "tell me where", "can you tell me where",
                   "could you tell me where", "let me know where", "any idea where",
                   "do you have any idea where", "have you any idea where", "show me where",
                   "can you show me where", "could you show me where", "find out where",
                   "i wonder where", "i am wondering where", "i was wondering where"),
    "PUT": ("put", "place", "move", "stick", "take", "carry", "putting", "placing",
            "moving", "taking", "pop", "return", "returning"),
    # "set the cup on the table" puts; "set the table (for two)" lays it (FOR only there)
    "SET": ("set", "lay", "setting", "laying"),
    "FOR": ("for",),
    "PICK": ("pick", "pick up", "lift", "grasp", "picking", "lift up"),
    # alone, a question about homekb itself; before a request, polite ("help me tidy up")
    # "never mind", "forget it": nothing to do, acknowledged
    "CANCEL": ("never mind", "nevermind", "forget it", "forget that", "cancel that",
               "cancel", "forget about it", "stop", "stop it", "stop that", "stop everything",
               "halt", "stop what you are doing", "abort"),
    "HELP": ("what can you do", "what do you do", "what can i ask", "what can i ask you",
             "what can you help with", "how can you help", "help", "help me", "help please",
             "what are you able to do"),
    # "load the dishwasher (with the cups)", "put the cup down": WITH and DOWN are closed
    # words only in such a clause (see _CLOSED_AFTER)
    "LOAD": ("load", "fill", "load up", "fill up", "loading", "filling"),
    "WITH": ("with",),
    "DOWN": ("down",),
    # "open the fridge", "close the drawer" (a verb only where a clause starts)
    "OPEN": ("open", "close", "shut", "open up", "close up"),
    # "is the dishwasher open or closed?": which of the two (OPEN_STATES)
    "OPEN_STATE": ("open or closed", "closed or open", "open or shut", "shut or open"),
    # "is the oven on?", "is the dishwasher switched off?" (POWER_STATES): a state the map
    # does not record, asked as an open state is, at the end of such a question only
    "POWER": ("turned on", "switched on", "turned off", "switched off", "on or off",
              "off or on"),
    # "which drawer is open?", "which of the drawers are empty?" (where a clause starts)
    "WHICH": ("which", "which of", "check which", "see which", "find out which",
              "let me know which", "look which"),
    "STORE": ("store", "stow"),
    "CLEAR": ("clear",),
    "EMPTY": ("empty", "unload", "empty out", "clear out", "emptying", "unloading"),
    "MAKE": ("make",),
    "TIDY": ("tidy", "straighten", "declutter", "clean", "tidying", "clear up", "sort out",
             "cleaning"),
    "UP": ("up",),
    "THROW": ("throw", "toss", "chuck", "throwing"),
    "DISPOSE": ("recycle", "discard", "trash", "bin", "dispose of", "get rid of",
                "recycling", "dump"),
    # "what is out of place?"; its opposite is AWAY ("is the milk where it belongs?")
    "MISPLACED": ("out of place", "misplaced", "in the wrong place", "not where it belongs",
                  "not where they belong", "not in its place", "not in their place",
                  "not put away"),
    "AWAY": ("away", "where it belongs", "where they belong", "where it goes",
             "where they go", "in its place", "in their place", "to its place",
             "to their place", "back where it belongs", "back where they belong"),
    "OUT": ("out",),
    "BACK": ("back",),
    "COUNT": ("count", "counting"),
    "HOW_MANY": ("how many", "count how many", "tell me how many", "do you know how many",
                 "find out how many"),
    # "how many cups there are": the statement's order, after "how many" or "check if"
    "THERE_ARE": ("there are", "there is", "there are still", "there is still"),
    # "check if the milk is in the fridge": a yes-or-no question in a statement's order
    "CHECK_IF": ("check if", "check whether", "see if", "see whether", "find out if",
                 "find out whether", "tell me if", "tell me whether", "let me know if",
                 "let me know whether", "look if", "look whether"),
    # "don't touch the milk", "leave the milk alone", "keep the mug where it is": nothing
    # to do, acknowledged
    "TOUCH": ("touch", "touching"),
    "LEAVE": ("leave", "keep"),
    "ALONE": ("alone", "where it is", "where they are", "as it is", "as they are"),
    "THERE_BE": ("is there", "are there", "are there still", "is there still"),
    "HAVE_Q": ("do we have", "do i have", "do you have", "have we got", "do we still have",
               "have you got"),
    "SEE": ("do you see", "can you see", "see"),
    "ARE_LEFT": ("are left", "are there left", "remain", "are remaining", "is left",
                 "is there left", "remains"),
    "WEIGH": ("weigh", "weighs"),
    "HOW_HEAVY": ("how heavy",),
    "HOW_MUCH": ("how much",),
    "DO": ("do", "does", "did"),
    "WHAT": ("what", "which things"),
    "WEIGHT_OF": ("what is the weight of", "the weight of", "what does it weigh"),
    # "what is the pouch's weight": the last word of a "what" question
    "WEIGHT": ("weight",),
    "CONTAIN": ("contain", "hold", "have in it", "have inside"),
    "EXCEPT": ("except", "except for", "but", "but not", "apart from", "other than",
               "excluding", "besides", "but leave", "and leave", "without", "not",
               "but not the", "leaving out", "instead of", "rather than", "but do not touch",
               "and do not touch", "without touching", "do not touch"),
    "EVERYTHING": ("everything", "all things", "all the things", "all objects",
                   "all the objects", "all of it", "it all", "all the stuff", "all stuff",
                   "things", "stuff", "anything", "every object", "every thing",
                   "whatever"),
    "QUANT": ("all", "all of", "every", "each", "both", "both of", "any", "some", "a", "an",
              "a random", "random", "one of", "any of", "some of", "a few", "several",
              "a couple of", "another"),
    "DET": ("the", "my", "your", "our", "his", "her", "their", "its", "this", "that",
            "these", "those"),
    "PRONOUN": ("it", "them", "they"),
    "OF": ("of",),
    # what a need asks for, said as a noun ("give me something to drink"): one open word
    "WORD": ("something to drink", "something to eat", "anything to drink",
             "anything to eat"),
    "THAT_BE": ("that is", "which is", "that are", "which are", "that was", "that were"),
    "REL": ("in", "into", "inside", "inside of", "in to", "on", "onto", "on to", "on top of",
            "to", "at", "under", "underneath", "below", "beneath", "above", "over", "behind",
            "beside", "next to", "near", "by", "in front of", "left of", "right of",
            "to the left of", "to the right of", "on the left of", "on the right of",
            "close to", "back in", "back on", "back into", "back onto", "back to"),
    # "put the book back where you found it": where the map has it now
    "FOUND_AT": ("where you found it", "where you found them", "where it was",
                 "where they were", "where you got it", "where you got them",
                 "where you got it from", "where you got them from", "where it came from",
                 "where they came from", "where you took it from",
                 "where you took them from"),
    # "the cup closest to the sofa": which one, never where something goes
    "RANK": tuple(RANK_PHRASES),
}
#: Verbs that are also nouns ("hand me the towel", "the hand towel"): verbs only where a
#: clause starts (after the start, a polite word, a negation, "and" or "then").
NOUN_VERBS = frozenset("""hand pass place set clear clean trash bin count store stick move take
carry pop dump search lift empty load help setting laying lay open close shut""".split())
#: Quantifiers that say all of them ("all the cups", "each drawer").
UNIVERSAL = frozenset({"all", "all of", "every", "each"})
#: The state of "which drawers are not empty?" (``Clause.state`` of an is_empty).
NOT_EMPTY = "not empty"
#: "Is the milk not in the fridge?": a check turned round (``Clause.state`` of a check).
NOT_THERE = "not there"
#: "Are there more cups than plates?": the words that compare two counts, and which way.
COMPARATIVES = {"more": "more", "fewer": "fewer", "less": "fewer"}
#: "Which is bigger, the cup or the plate?": what a choice among things measures, by the
#: word said (a size of :data:`homekb.kb.extremes.SIZE_WORDS`, or the mass).
CHOICE_MEASURES = {**{word: word for word, (_m, _s, superlative) in SIZE_WORDS.items()
                      if word.endswith("er")},
                   "heavier": "heavier", "lighter": "lighter"}
#: "Is the fridge full?": whether more fits, which the map does not say (``Clause.state``
#: of an is_empty; the answer says what is in it).
FULL = "full"
#: "Is the dishwasher not full?": whether more fits, turned round.
NOT_FULL = "not full"
#: The last word of "is the fridge open?" and of "... closed?": whether it is open
#: (None: "is it open or closed?" asks which).
OPEN_STATES: dict[str, bool | None] = {
    "open": True, "opened": True, "closed": False, "shut": False,
    **{phrase: None for phrase in LEXICON["OPEN_STATE"]}}
#: The last word of "is the oven on?": whether it is on (None: "on or off?" asks which).
#: The map records no such state; the answer says so.
POWER_STATES: dict[str, bool | None] = {
    "on": True, "off": False, "turned on": True, "switched on": True, "turned off": False,
    "switched off": False, "on or off": None, "off or on": None}


def state_value(state: str) -> bool | None:
    """Whether an open or power state said is the positive one (None: "open or
    closed?" asks which)."""
    return OPEN_STATES.get(state, POWER_STATES.get(state))


#: Words of where a thing lies that say no more than the place after them ("what is
#: lying on the sofa", "the book sitting on the shelf"): left out before a relation.
POSTURES = frozenset({"lying", "sitting", "standing", "resting", "lie", "sit", "stand"})
#: Determiners that stand for a noun phrase when no noun follows ("throw that away").
DEMONSTRATIVES = frozenset({"this", "that", "these", "those"})
#: Adjectives that make a definite noun phrase mean the nearest of its kind.
NEAREST = frozenset({"nearest", "closest"})
#: ... and the farthest.
FARTHEST = frozenset({"farthest", "furthest"})
#: Word classes that start a clause: a "but" before one of them joins two clauses
#: ("don't recycle the cans but recycle the bottles"), it excepts nothing.
VERBS = frozenset({"NEG", "NEG_WANT", "BRING", "GIVE", "WANT", "NEED", "FIND", "WHERE",
                   "WHERE_PUT", "WHERE_STORE", "KNOW_WHERE", "PUT", "PICK", "STORE", "CLEAR",
                   "EMPTY", "MAKE", "TIDY", "LOAD", "SET", "OPEN",
                   "THROW", "DISPOSE", "COUNT", "HOW_MANY", "WEIGH", "HOW_HEAVY", "LEAVE",
                   "POLITE"})
#: The words (verbs, and the "away" of "throw away") after which "what is in the drawer"
#: names the things there ("bring me what is in the drawer", "throw away whatever is on
#: the table").
_TAKES_THINGS = frozenset({"BRING", "GIVE", "WANT", "PUT", "PICK", "STORE", "THROW",
                           "DISPOSE", "AWAY", "COUNT"})
#: The verbs whose "from" places are each said of its own thing when several things are
#: put in one place, and always in a throw (see _own_sources).
_OWN_SOURCES = frozenset({"PUT", "THROW", "DISPOSE"})
#: The words after which "anything" means any one thing ("bring me anything").
_GIVES_ONE = frozenset({"ME", "BRING", "GIVE", "WANT"})
_CLAUSE_OPENERS = frozenset({None, "POLITE", "NEG", "THEN", "AND", "AFTER", "BEFORE"})
#: Word classes that separate clauses (a comma too).
_SEPARATORS = frozenset({"AND", "THEN", ",", "AFTER", "BEFORE"})
#: Word classes a noun phrase begins with: a clause that begins so and says "goes" is a
#: put said as a statement.
_NOUN_OPENERS = frozenset({"DET", "QUANT", "WORD", "NUMBER", "EVERYTHING", "PRONOUN"})
#: The BELONG words that, after a noun phrase, say where it goes ("the fork goes in").
GO_WORDS = frozenset({"go", "goes", "belong", "belongs", "go back"})
#: Word classes that are closed words only in a clause opened by one of the given
#: classes ("where is the milk kept", "load the dishwasher with the cups", "put the cup
#: down"); elsewhere they are open words ("bring me the stored milk", "the cup with the
#: handle", "the down pillow").
_CLOSED_AFTER = {"BELONG": {"WHERE", "DO", "WHAT", "SHOULD"},
                 "SHOULD": {"WHERE", "WHAT", None}, "KEPT": {"WHERE", "WHAT", "KNOW_WHERE"},
                 "BE_INF": {"SHOULD"},
                 "WITH": {"LOAD", "SET"}, "DOWN": {"PUT", "SET"}, "WEIGHT": {"WHAT", None},
                 "FOR": {"SET", "PUT", "LEAVE", "BRING", "GIVE"}}
_PHRASES: dict[tuple[str, ...], str] = {}
for _kind, _phrases in LEXICON.items():
    for _phrase in _phrases:
        _PHRASES.setdefault(tuple(_phrase.split()), _kind)
_LONGEST = max(len(p) for p in _PHRASES)


def grammar_words() -> frozenset[str]:
    """Every word of the grammar's fixed phrases (verbs, polite words, relations ...)."""
    return _GRAMMAR_WORDS


_GRAMMAR_WORDS = frozenset(w for phrase in _PHRASES for w in phrase)

#: Quantifiers that say how many: "one of the cups" is one, "a few" three.
COUNTS = {"one of": 1, "both": 2, "both of": 2, "a couple of": 2, "a few": 3, "several": 3}
#: What a need said as a state asks for.
NEEDS = {"thirsty": "something to drink", "hungry": "something to eat"}
#: Relations that say where something goes, not where it is: no part of a noun phrase.
DIRECTIONS = frozenset({"to", "into", "onto", "on to", "in to", "back to", "back into",
                        "back onto", "back in", "back on"})

#: Relation words of the grammar to the relation homekb computes or plans with.
RELATIONS = {
    "in": "in", "into": "in", "inside": "in", "inside of": "in", "in to": "in",
    "back in": "in", "back into": "in", "on": "on", "onto": "on", "on to": "on",
    "on top of": "on", "back on": "on", "back onto": "on", "to": "to", "back to": "to",
    "at": "near", "under": "below", "underneath": "below", "below": "below",
    "beneath": "below", "above": "above", "over": "above", "behind": "behind",
    "beside": "side", "next to": "side", "near": "near", "by": "side", "close to": "near",
    "in front of": "front", "left of": "left", "right of": "right",
    "to the left of": "left", "to the right of": "right", "on the left of": "left",
    "on the right of": "right",
}
#: How a relation reads in an answer.
RELATION_WORDS = {"in": "in", "on": "on", "to": "to", "near": "near", "below": "under",
                  "above": "above", "behind": "behind", "side": "next to",
                  "front": "in front of", "left": "left of", "right": "right of",
                  "from": "from", "part": "part of", "having": "with"}


@dataclass
class Phrase:
    """A noun phrase as said: its words (with any place it names: "cup on the counter"),
    the quantifier ("all", "a", "random", a number ...), whether it is definite, plural
    (decided later, from the lemma) or a pronoun, or "everything"."""

    text: str
    quant: str | None = None
    number: int | None = None
    definite: bool = False
    pronoun: str | None = None
    everything: bool = False
    location: tuple[str, Phrase] | None = None
    #: A direction inside the phrase ("the book to the living room"): not a noun phrase.
    odd: bool = False
    #: "a" or "an" as said ("bring me a cup"): kept for the answer, not for grounding.
    article: str | None = None
    #: Of a phrase that names a place of its thing ("the cups from the coffee table"):
    #: its words without the place ("the cups") and the relation said ("from").
    head_text: str | None = None
    place_relation: str | None = None

    def said(self) -> str:
        """The phrase as a person would repeat it."""
        if self.everything:
            return self.text
        if self.pronoun:
            return self.pronoun
        return f"{self.article} {self.text}" if self.article else self.text

    def says_none(self) -> bool:
        """Whether it names none of a thing ("no cups", "0 cups", "is there nothing")."""
        return self.text.split()[:1] == ["no"] or self.number == 0 \
            or self.everything and self.text == "nothing"


class Correction(NamedTuple):
    """Which request a reading of a correction is (:class:`EitherCorrection`)."""

    #: 0: the thing taken back, 1: the place.
    takes: int
    #: The words said instead ("the fridge"; none for "the one on the left").
    words: str
    #: What to say when it is unclear which was taken back.
    message: str


@dataclass
class Clause:
    """One request: its intent, the objects, what is excepted, where to (relation and
    target), the area (a room to tidy), a location the objects must be at, and whether
    it is negated. ``form`` says which query (contents, exists, check, is_empty, is_open,
    robot_place, belongs_where) or how it was said ("pick": picked up; "fetch": a bring
    not said to be for the speaker; "down", "back", ...)."""

    intent: str
    objects: list[Phrase] = field(default_factory=list)
    excepted: list[Phrase] = field(default_factory=list)
    relation: str | None = None
    relation_words: str | None = None
    target: Phrase | None = None
    area: Phrase | None = None
    source: Phrase | None = None
    negated: bool = False
    form: str | None = None
    ellipsis: bool = False
    #: The objects were joined by "or": one of them is meant.
    either: bool = False
    #: The state asked about ("open", "closed": ``form`` is_open).
    state: str | None = None
    #: "Which drawer is open?": the places in that state are asked for, not a yes or no.
    which: bool = False
    #: "Which drawers are empty and which are not": each of the two asks one state, and
    #: names only the places in it (alone, "which drawers are empty" says the others too).
    contrasted: bool = False
    #: "Open the drawer and take out the fork": ``source`` is what the open before it was
    #: of, as that step chose it.
    from_opened: bool = False
    #: The words that began ``excepted`` ("except", "but", "but leave", "without" ...).
    except_words: str | None = None
    #: "I'd like a cup": a want said, which the request after it may say again ("...,
    #: can you get me a cup?").
    wanted: bool = False
    #: Of a reading of a correction that may take back either of two phrases (see
    #: :class:`EitherCorrection`): which of its requests this is.
    correction: Correction | None = None
    #: Words said before the request that read as none ("my hands are full, ...").
    unread: str | None = None
    #: What misspelled grammar words were read as ("I read 'brign' as 'bring'").
    respelled: str | None = None
    #: Places said after "or", each with its relation: "is the yogurt in the fridge or in
    #: the cupboard" asks which of them (``target`` is the first).
    or_places: list[tuple[str, Phrase]] = field(default_factory=list)


def words(text: str) -> list[str]:
    """The words of a request, lower case, contractions expanded, numbers as digits;
    commas kept as words, other punctuation dropped."""
    # accents off ("crème brûlée" -> "creme brulee"), typographic quotes as plain ones
    text = unicodedata.normalize("NFKD", text.lower())
    text = "".join(c for c in text if not unicodedata.combining(c))
    text = text.replace("\u2019", "'").replace("\u2018", "'")
    # a sentence or clause mark between words joins like a comma ("bring the milk; then ...")
    text = re.sub(r"[.;:!?]+(?=\s)", " , ", text)
    text = re.sub(r"[a-z]+'[a-z]+", lambda m: _CONTRACTIONS.get(m.group(0), m.group(0)), text)
    text = re.sub(r"n't\b", " not", text)
    text = re.sub(r"'re\b", " are", text)
    text = re.sub(r"'ll\b", " will", text)
    text = re.sub(r"'ve\b", " have", text)
    text = re.sub(r"'s\b", "", text)
    found = re.findall(r"[a-z0-9][a-z0-9\-]*|,", text.replace("_", " ").replace("'", ""))
    # a word typed twice ("bring me the the milk") is said once
    found = [w for k, w in enumerate(found)
             if not (k and w == found[k - 1] and w in _SAID_ONCE)]
    return [_NUMBERS.get(w, _SHORT.get(w, w)) for w in found]


#: Words that are never meant twice in a row.
_SAID_ONCE = frozenset({"the", "a", "an", "my", "me", "to", "in", "on", "into", "of", "and",
                        "from", "is", "are", "it"})


#: Words written short in a hurry.
_SHORT = {"pls": "please", "plz": "please", "plez": "please", "thx": "thanks", "ty": "thanks"}


def lex(text: str) -> list[tuple[str, str]]:
    """The request as (word class, words) tokens: the longest fixed phrase of
    :data:`LEXICON` at each point, else a WORD (or a NUMBER). A verb that is also a noun
    is a verb only where a clause starts; a comma is an AND unless it stands next to a
    polite phrase, a "then" or an "except", or at either end. The words are first
    rewritten by :data:`_REWRITES`; raises :class:`NotUnderstood` when a correction
    ("..., no wait, ...") takes back nothing clear, and :class:`EitherCorrection` when it
    may take back the thing or the place (:func:`parse` reads both)."""
    return _lex_words(words(text))


def _lex_words(found: list[str]) -> list[tuple[str, str]]:
    """The tokens of a request's words (see :func:`lex`)."""
    for rewrite in _REWRITES:
        found = rewrite(found)
    out: list[tuple[str, str]] = []
    i = 0
    while i < len(found):
        if found[i] == ",":
            out.append((",", ","))
            i += 1
            continue
        for n in range(min(_LONGEST, len(found) - i), 0, -1):
            kind = _PHRASES.get(tuple(found[i:i + n]))
            if kind is not None and "," not in found[i:i + n]:
                break
        else:
            kind, n = ("NUMBER" if found[i].isdigit() else "WORD"), 1
        purpose = _purpose_said(found, i)
        if purpose:
            kind, n = "WORD", purpose  # "something to eat with": one open word
        if kind == "THANKS" and i + n < len(found) and found[i + n] == "for":
            # "thank you for the milk": what the thanks are for is part of them, up to
            # a request ("thanks for the milk bring me the cheese"; "thanks for putting
            # it away" thanks for what was done)
            while i + n < len(found) and found[i + n] not in (",", "and", "then", "now") \
                    and not _begins_request(found[i + n]):
                n += 1
        opener = _clause_opener(out, len(out))
        if kind == "POLITE" and found[i] == "go" and opener == "WHERE":
            kind, n = "BELONG", 1  # "where does the milk go and then ...": not "go and"
        phrase = " ".join(found[i:i + n])
        previous = next((k for k, _ in reversed(out) if k != ","), None)
        # ("don't throw the mug away, but bin the pouch": after "but", a verb when a
        # determiner follows; "everything but bin bags" is a noun)
        after_but = previous == "EXCEPT" and out[-1][1] == "but" \
            and _PHRASES.get(tuple(found[i + n:i + n + 1])) == "DET"
        if (n == 1 and phrase in NOUN_VERBS or kind == "WHICH") \
                and previous not in _CLAUSE_OPENERS and not after_but:
            kind = "WORD"
        elif kind in ("AFTER", "BEFORE") and not _starts_clause(found[i + n:i + n + 1]):
            kind, n, phrase = "WORD", 1, found[i]  # "after dinner", "once more"
        elif (kind == "GOES" or kind == "BELONG" and phrase in GO_WORDS) \
                and opener in _NOUN_OPENERS:
            kind = "GOES"
        elif kind == "GOES" and opener == "WHAT" and found[i] in LEXICON["SHOULD"]:
            kind, n, phrase = "SHOULD", 1, found[i]  # "what should go in the fridge"
        elif kind == "GOES":
            kind, n, phrase = "WORD", 1, found[i]
        elif kind == "FIRST":
            if previous in _CLAUSE_OPENERS:
                kind = "POLITE"
            else:
                kind, n, phrase = "WORD", 1, found[i]
        elif kind in _CLOSED_AFTER and _last_verb(out, _CLOSED_AFTER[kind]) \
                not in _CLOSED_AFTER[kind]:
            # "the stored milk": only "where is it stored" asks where it goes; "the cup
            # with the handle" joins two nouns as "of" does
            kind = "OF" if kind == "WITH" else "WORD"
        elif kind == "THAT_BE" and phrase.startswith("which ") \
                and previous in _CLAUSE_OPENERS:
            out.append(("WHICH", "which"))  # "... and which are closed": a question
            kind, phrase = "BE", phrase.split()[1]
            if found[i + n:i + n + 1] == ["there"]:  # as _which_place says it
                kind, phrase, n = "THERE_BE", f"{phrase} there", n + 1
        elif kind == "EXCEPT" and phrase == "do not touch" and opener is None:
            out.append(("NEG", "do not"))  # "don't touch the books and tidy up": a step
            kind, phrase = "TOUCH", "touch"
        out.append((kind, phrase))
        i += n
    tokens: list[tuple[str, str]] = []
    what_is = _things_there(out)
    for index, (kind, phrase) in enumerate(out):
        after = out[index + 1][0] if index + 1 < len(out) else None
        before = out[index - 1][0] if index > 0 else None
        if index in what_is:
            if what_is[index] is not None:
                tokens.append(what_is[index])  # type: ignore[arg-type]
            continue
        if (kind, phrase) == ("WORD", "nothing") and before == "THERE_BE":
            kind = "EVERYTHING"  # "is there nothing on the fridge": says none (says_none)
        elif (kind, phrase) == ("WORD", "something") and before == "THERE_BE":
            kind, phrase = "EVERYTHING", "anything"  # "is there something on the sofa"
        elif (phrase in ("something", "anything") and before in _GIVES_ONE or (
                phrase == "something" and before in VERBS)) \
                and _clause_opener(out, index) not in ("NEG", "NEG_WANT"):
            # "bring me something from the fridge", "get me anything from it": any one
            # thing; "throw away anything on the table" is all of it, and "don't bring
            # me anything" nothing at all
            tokens += [("QUANT", "a"), ("WORD", "thing")]
            continue
        if kind == "EVERYTHING" and phrase in ("things", "stuff") and before == "DET" \
                and tokens[-1:] and tokens[-1][0] == "DET" \
                and after in ("REL", "THAT_BE", "FROM"):
            tokens.pop()  # "the things in the fridge": everything in it
            if tokens and tokens[-1] in (("QUANT", "one of"), ("QUANT", "any of")):
                tokens[-1:] = [("QUANT", "a"), ("WORD", "thing")]  # "one of the things"
                continue
            if tokens and tokens[-1] in (("QUANT", "all of"), ("QUANT", "all")):
                tokens.pop()  # "all (of) the things in the fridge": everything in it
            if [k for k, _ in tokens[-2:]] == ["WHAT", "BE"] and after == "REL":
                continue  # "what are the things on the sofa": what is on it
        if (kind, phrase) == ("WORD", "left") and before == "EVERYTHING":
            continue  # "is there anything left on the table": anything there now
        if kind == "WORD" and phrase in POSTURES and after == "REL":
            continue  # "what's lying on the sofa": what is on it
        if kind == "WORD" and phrase in COMPARATIVES \
                and before in ("THERE_BE", "HAVE_Q", "HOW_MANY") \
                and ("WORD", "than") in itertools.takewhile(
                    lambda t: t[0] not in _SEPARATORS, out[index + 1:]):
            kind = "COMPARE"  # "are there more cups than plates"
        elif (kind, phrase) == ("WORD", "than") and any(
                k == "COMPARE" or k == "MEASURE" or k == "RANK" and opener == "BE"
                for k, _ in itertools.takewhile(
                    lambda t: t[0] not in _SEPARATORS, reversed(tokens))
                for opener in [_clause_opener(out, index)]):
            kind = "THAN"  # of a COMPARE in the same clause, or of a measure asked of one
        if kind == "WORD" and phrase in CHOICE_MEASURES and before == "BE" \
                and after in ("AND", ",") and _clause_opener(out, index) == "WHICH":
            kind = "MEASURE"  # "which is bigger, the cup or the plate"
        elif kind == "WORD" and phrase in CHOICE_MEASURES \
                and out[index + 1:index + 2] == [("WORD", "than")] \
                and _clause_opener(out, index) == "BE":
            kind = "MEASURE"  # "is the cheese heavier than the butter"
        if kind == "PUT" and phrase in ("take", "taking") and _says_nowhere(out[index + 1:]):
            kind = "PICK"  # "take the cup (on the table) and throw it away": picked up
        elif kind == "PUT" and phrase in ("return", "returning") \
                and _says_nowhere(out[index + 1:]):
            kind = "STORE"  # "return the book": to where it belongs
        if (kind in VERBS or kind in _CLOSED_AFTER) and " " not in phrase \
                and before in ("DET", "QUANT"):
            kind = "WORD"  # "the robot", "the recycling"
        elif kind == "DET" and phrase in DEMONSTRATIVES and after not in ("WORD", "NUMBER"):
            kind = "PRONOUN"  # "throw that away"
        elif kind == "EXCEPT" and phrase == "but" and after in VERBS:
            kind = "AND"
        elif kind == "DOWN" and before == "WORD" and after == "WORD":
            kind = "WORD"  # "the goose down pillow"
        elif kind == "WEIGHT" and after not in (None, ",", "AND", "THEN", "POLITE"):
            kind = "WORD"  # "what is the weight limit": only a last "weight" asks it
        if (kind, phrase) == ("EXCEPT", "not") and _asks_negatively(out, index):
            continue  # "isn't the fridge open?" asks whether it is open
        if (kind, phrase) == ("EXCEPT", "not") and _negates_state(out, index):
            kind = "NOT"  # "which drawers are not empty", "... and which are not"
        elif (kind, phrase) == ("EXCEPT", "not") and after == "REL" and index > 1 \
                and _clause_opener(out, index) in ("BE", "WHICH", "THERE_BE") \
                and before in ("WORD", "PRONOUN", "EVERYTHING"):
            # "is the milk not in the fridge?", "which cups are not in the cupboard?"
            kind = "NOT"
        elif (kind, phrase) == ("EXCEPT", "not") and after == "REL" and before == "BE" \
                and _clause_opener(out, index) == "HOW_MANY":
            kind = "NOT"  # "how many cups are not in the dishwasher"
        elif (kind, phrase) == ("EXCEPT", "not") and after == "REL" \
                and before in ("THAT_BE", "WORD"):
            kind = "NOT_AT"  # "the books (that are) not on the shelf": where they are not
        elif (kind, phrase) == ("QUANT", "another") and after in _CLAUSE_ENDS:
            tokens += [("QUANT", "another"), ("WORD", "one")]  # "... and then another"
            continue
        elif phrase == "empty" and after in _CLAUSE_ENDS \
                and _clause_opener(out, index) in ("BE", "CHECK_IF", "WHICH"):
            kind = "EMPTY"  # "is the dishwasher empty": the adjective ends the question
        elif phrase == "full" and after in _CLAUSE_ENDS and index > 1 \
                and [k for k, _ in out[index - 2:index]] == ["WHICH", "BE"] \
                and any(k == "EMPTY" for k, _ in tokens):
            # "which drawers are empty and which are full": the ones not empty. Alone, or
            # with a noun ("... and which drawers are full"), "full" asks whether more
            # fits (FULL)
            tokens += [("NOT", "not"), ("EMPTY", "empty")]
            continue
        elif phrase == "full" and after in _CLAUSE_ENDS \
                and _clause_opener(out, index) in ("BE", "CHECK_IF", "WHICH"):
            kind = "EMPTY"  # "is the fridge full?": the state FULL of an is_empty
        elif (phrase in OPEN_STATES or kind == "POWER") and after in _CLAUSE_ENDS \
                and _clause_opener(out, index) in ("BE", "CHECK_IF", "WHICH") \
                or phrase in ("on", "off") and after in _CLAUSE_ENDS \
                and _clause_opener(out, index) in ("BE", "CHECK_IF"):
            # "is the fridge open", "are the drawers closed", "is the oven (turned) on"
            # (not "which table is the milk on": where)
            kind = "OPEN_STATE"
        elif kind == "WORD" and after in _CLAUSE_ENDS and _is_quality(phrase) and (
                _clause_opener(out, index) == "BE" and before == "WORD"
                or _clause_opener(out, index) == "CHECK_IF" and before == "BE"):
            kind = "QUALITY"  # "is the cup on the counter dirty?"
        if kind == "POLITE" and phrase in ("just", "only") and before in (",", "AND") \
                and after not in VERBS and _clause_opener(out, index - 1) == "NEG":
            kind, phrase = "EXCEPT", "but"  # "don't recycle the cans, just the bottles"
        if kind in ("HELP", "THANKS") and any(k not in ("POLITE", ",", "AND", "HELP", "THANKS")
                                              for k, _ in out):
            kind = "POLITE"  # "help me tidy up", "thanks, and bring me the milk"
        if kind == "THANKS" and any(k == "THANKS" for k, _ in tokens):
            while tokens and tokens[-1][0] in (",", "AND"):
                tokens.pop()  # "thanks, that's all": one word back
            continue
        if kind == "POLITE" and phrase in ("tell me", "let me know") \
                and _asks_weight(out[index + 1:]):
            tokens += [("WHAT", "what"), ("BE", "is")]  # "tell me the pouch's weight"
            continue
        if kind == "POLITE":
            continue  # "bring me please the milk": polite words carry no meaning here
        if kind != ",":
            tokens.append((kind, phrase))
            continue
        # "don't touch the books, just tidy up": a comma before polite words and a verb
        # still parts two steps
        verb_next = after == "POLITE" and next(
            (k for k, _ in out[index + 1:] if k != "POLITE"), None) in VERBS
        if before in (None, "POLITE", ",") or (after in (None, "POLITE", "THEN", "EXCEPT",
                                                          "AND", ",") and not verb_next):
            continue
        tokens.append(("AND", ","))
    tokens = _in_order(_said_before(_declared_puts(_own_sources(_for_compounds(tokens)))))
    while tokens and tokens[-1][0] in ("AND", "THEN"):
        tokens.pop()  # "... and thank you": the polite words went, the "and" goes too
    while tokens and tokens[0][0] in ("AND", "THEN"):
        tokens.pop(0)  # "thanks, and then bring me the milk"
    for i in range(2, len(tokens) - 1):
        # "where is the robot" asks where the robot is; "the robot vacuum" is a thing
        if [k for k, _ in tokens[i - 2:i]] == ["WHERE", "BE"] and tokens[i] == ("DET", "the") \
                and tokens[i + 1] == ("WORD", "robot") and (
                    i + 2 == len(tokens) or tokens[i + 2][0] in ("AND", "THEN")):
            tokens[i:i + 2] = [("YOU", "the robot")]
            break
    return tokens


#: The words after "which X" that ask where something goes or is kept.
_WHICH_ASKS = frozenset({"do", "does", "did", "should", "shall", "must", "is", "are"})


#: The states "how many drawers are empty?" may ask of, as the attribute that says it;
#: "how many cups are dirty?" and "... are red?" are read the same way (the map may not
#: decide "dirty", and the answer says so).
_STATE_ADJECTIVES = {"empty": "empty", "full": "full", "open": "open", "opened": "open",
                     "closed": "closed", "shut": "closed",
                     **{w: w for w in ("clean", "dirty", "wet", "dry", "broken", "used", "hot",
                                       "cold", "warm", "fresh", *COLOURS)}}


def _state_said_first(found: list[str]) -> list[str]:
    """A state question said with the state or the quantifier after the noun, read as
    if said before it: "how many drawers are empty?" as "how many empty drawers"
    (counting them), "are the drawers all closed?" as "are all the drawers closed?"."""
    if len(found) >= 5 and found[0] in ("are", "is") and found[1] == "the" \
            and found[-2] == "all" and (found[-1] in _STATE_ADJECTIVES
                                        or found[-1] in OPEN_STATES):
        return [found[0], "all", *found[1:-2], found[-1]]
    if len(found) < 5 or found[:2] != ["how", "many"] or found[-2] not in ("are", "is") \
            or found[-1] not in _STATE_ADJECTIVES:
        return found
    state = _STATE_ADJECTIVES[found[-1]]
    if found[2:4] == ["of", "the"]:  # "how many of the drawers are empty"
        return ["how", "many", state, *found[4:-2]]
    return ["how", "many", state, *found[2:-2]]


_RANK_FIRST = {tuple(p.split())[0]: tuple(p.split())[1] for p in RANK_PHRASES}


def _rank_order(found: list[str]) -> list[str]:
    """Other orders of "the cup closest to the sofa": "the closest cup to the sofa", "the
    cup nearest the sofa", "which cup is the closest to the sofa"."""
    out = list(found)
    i = 0
    while i < len(out):
        word, link = out[i], _RANK_FIRST.get(out[i])
        if link is None or i == 0:
            i += 1
            continue
        if out[i + 1:i + 2] == [link]:
            if i >= 2 and out[i - 1] == "the" and out[i - 2] in ("is", "are"):
                del out[i - 1]  # "which cup is the closest to the sofa"
            i += 1
            continue
        link_at = next((j for j in range(i + 2, min(i + 5, len(out))) if out[j] == link),
                       None)
        if link_at is not None and out[i - 1] in ("the", "a") \
                and all((w,) not in _PHRASES for w in out[i + 1:link_at]):
            # "the closest cup to the sofa": the rank after the noun
            out[i:link_at + 1] = [*out[i + 1:link_at], word, link]
        elif out[i + 1:i + 2] and out[i + 1] in ("the", "a", "my", "your") \
                and (out[i - 1],) not in _PHRASES:
            out.insert(i + 1, link)  # "the cup nearest the sofa"
        i += 1
    return out


#: Words between two clauses (as :func:`words` gives them).
CLAUSE_BREAKS = frozenset({",", "and", "then"})


def _clause_starts(out: list[str], start: int) -> bool:
    """Whether a clause begins at word ``start``."""
    return start == 0 or out[start - 1] in CLAUSE_BREAKS


def _clause_end(out: list[str], start: int) -> int:
    """Where the clause that word ``start`` is in ends (the next break, or the end)."""
    return next((i for i in range(start, len(out)) if out[i] in CLAUSE_BREAKS), len(out))


#: Words that take back what was just said: "bring me the cheese, no wait, the butter".
_SELF_CORRECTIONS = (("no", "wait"), ("wait", "no"), ("no", "i", "mean"),
                     ("sorry", "i", "mean"), ("i", "mean"), ("or", "rather"),
                     ("no", "sorry"), ("actually", "no"), ("no", "actually"),
                     (",", "actually", ","), (",", "sorry", ","))


def _corrected(found: list[str]) -> list[str]:
    """"Bring me the cheese, no wait, the butter": the noun phrase before the correction
    replaced by the one after it ("bring me the butter"); a whole request after it
    ("... no wait, put the milk away") replaces the clause. When the clause names a place
    too ("put the milk in the cupboard, sorry, I mean the fridge"), either may be taken
    back: :class:`EitherCorrection` says the requests it may mean."""
    out = list(found)
    dets = ("the", "a", "an", "my", "some", "your")
    for n in range(len(out) - 1, 0, -1):
        mark = next((m for m in _SELF_CORRECTIONS if tuple(out[n:n + len(m)]) == m), None)
        if mark is None and out[n - 1:n + 2] == [",", "no", ","]:
            mark = ("no",)  # "bring me the cheese, no, the butter"
        if mark is None:
            continue
        after = out[n + len(mark):]
        while after[:1] == [","]:
            after = after[1:]
        before = out[:n]
        while before[-1:] in ([","], ["no"], ["sorry"]):  # "no, i mean", "sorry, i mean"
            before = before[:-1]
        if not after or not before \
                or all(kind == "POLITE" for kind, _ in _word_classes(after)):
            continue  # ("bring me the milk, sorry, please": nothing said instead)
        start = next((i for i in range(len(before) - 1, -1, -1)
                      if before[i] in CLAUSE_BREAKS), -1) + 1
        if _begins_request(after[0]) or after[0] in ("please", "could", "can"):
            # "bring me the milk, no wait, put it in the fridge": "it" is the milk
            taken_back = _first_noun_phrase(before[start:], dets)
            if taken_back and "it" in after[:_clause_end(after, 0)]:
                k = after.index("it")
                after = after[:k] + taken_back + after[k + 1:]
            return before[:start] + after
        places = ("in", "into", "on", "onto", "inside")
        det = next((i for i in range(len(before) - 1, start - 1, -1)
                    if before[i] in dets or before[i].isdigit()), None)
        if det is not None and (after[0] in dets or after[0].isdigit()):
            # (the thing begins after the verb, with or without a determiner: "put milk in
            # the fridge", "put everything on the table in the sink")
            first = next((i for i in range(start, len(before)) if before[i] in dets), det)
            begins = _object_start(before, start)
            first = begins if begins is not None and begins < first else first
            verb = _clause_verb(before[start:first])
            if after[1:2] == ["one"] and first < det and verb not in _WHERE_TO_VERBS:
                # "bring me the plate from the table, no wait, the one in the cupboard":
                # the thing, said again with its place (in a put, the one or where to?)
                noun = before[first + 1:next(
                    (i for i in range(first + 1, len(before))
                     if _PHRASES.get((before[i],)) in ("REL", "FROM")), len(before))]
                return before[:first] + after[:1] + noun + after[2:]
            if first < det and any(w in places or w == "from" for w in before[start:]):
                # "put the cup in the dishwasher, no wait, the plate": the cup or the place?
                # Both are read; the reading that grounds better is taken
                raise EitherCorrection(
                    f"I could not tell what '{' '.join(mark)}' takes back in "
                    f"'{' '.join(found).replace(' ,', ',')}': say the request again "
                    f"as it should be", _either_corrected(before, first, det, after, verb),
                    [] if after[1:2] == ["one"] else after)
            return before[:det] + after
        rel = next((i for i in range(len(before) - 1, start, -1) if before[i] in places),
                   None)
        if rel is not None and after[0] in places:  # "in the fridge, no wait, in the ..."
            return before[:rel] + after
    return out


def _object_start(words: list[str], start: int) -> int | None:
    """Where the first verb's object begins in ``words`` from ``start`` (after the verb
    and any "me", "us" or "is"), or None when no verb is said."""
    end = next((end for kind, end in _word_classes(words[start:])
                if kind in VERBS and kind != "POLITE"), None)
    if end is None:
        return None
    i = start + end
    while i < len(words) and words[i] in ("me", "us", "up", "is", "are"):
        i += 1
    return i


def _either_corrected(before: list[str], first: int, det: int, after: list[str],
                      verb: str | None) -> list[tuple[int, list[str]]]:
    """The requests that ``before`` corrected by ``after`` may mean, each with 0 when
    ``after`` takes back the thing (the phrase from word ``first``) and 1 when it takes
    back the place (from word ``det``): "put the cup on the counter in the dishwasher" +
    "the plate" -> (0, "put the plate in the dishwasher"), (1, "put the cup on the counter
    in the plate"). The thing's own place stays, or goes with it; "the one on the coffee
    table" says the noun of the phrase it takes back."""
    places = [i for i in range(first + 1, len(before))
              if _PHRASES.get((before[i],)) in ("REL", "FROM")]
    thing_end = places[0] if places else len(before)
    thing, place = after, after
    if after[1:2] == ["one"]:
        thing = after[:1] + before[first + 1:thing_end] + after[2:]
        place = after[:1] + before[det + 1:] + after[2:]
    # the thing's own place kept first ("put everything on the table in the sink" + "the
    # cups": the cups on the table), then gone ("the plate" is not on the table)
    ends = [thing_end, places[-1]] if verb in _WHERE_TO_VERBS and places else \
        places[-1:] + [len(before)]
    if any(_PHRASES.get((w,)) in ("REL", "FROM") for w in after):
        ends = ends[-1:]  # ("the one on the coffee table" says where the thing is)
    return [(0, before[:first] + thing + before[end:]) for end in dict.fromkeys(ends)] \
        + [(1, before[:det] + place)]


def _first_noun_phrase(clause: list[str], dets: tuple[str, ...]) -> list[str]:
    """The words of the first noun phrase with a determiner in ``clause``, with the place
    it is at: "bring me the cup on the table" -> "the cup on the table"; after a verb that
    says where to, up to the last place word ("put the cup on the table in the sink" ->
    "the cup on the table"). None without a determiner."""
    start = next((i for i, w in enumerate(clause) if w in dets), None)
    if start is None:
        return []
    stop = next((i for i in range(start + 1, len(clause))
                 if _PHRASES.get((clause[i],)) in ("FROM", "HERE", "POLITE")
                 or clause[i] in CLAUSE_BREAKS), len(clause))
    verb = next((kind for w in clause[:start] if (kind := _PHRASES.get((w,))) in VERBS
                 and kind != "POLITE"), None)  # after "could you", "please"
    if verb in _WHERE_TO_VERBS:
        stop = next((i for i in range(stop - 1, start, -1)
                     if _PHRASES.get((clause[i],)) == "REL"), stop)
    return clause[start:stop]


#: Verbs whose clause ends in where to: the last place said is not the thing's.
_WHERE_TO_VERBS = frozenset({"PUT", "SET", "THROW", "DISPOSE", "LOAD"})


def _neither(found: list[str]) -> list[str]:
    """"Is there neither milk nor cheese on the table?": read as "is there no milk or
    cheese on the table" (none of them)."""
    if "neither" not in found or "nor" not in found:
        return found
    out = list(found)
    at = out.index("neither")
    if "nor" in out[at + 2:]:
        nor = out.index("nor", at + 2)
        out[at], out[nor] = "no", "or"
    return out


def _and_from(found: list[str]) -> list[str]:
    """"Bring me the cheese from the fridge and the milk (from the table)": two fetches,
    each from its place, read as "... and then the milk from the table" (the verb not
    said again): an "and" after a "from" place, before a noun phrase alone or with a
    "from" place of its own."""
    out = list(found)
    for i in range(len(out) - 2, 0, -1):
        if out[i] != "and" or out[i + 1] in ("then", "from"):
            continue
        before = list(itertools.takewhile(lambda w: w not in CLAUSE_BREAKS,
                                          reversed(out[:i])))
        after = out[i + 1:_clause_end(out, i + 1)]
        if "from" not in before:
            continue
        # "... and the milk from the table", or "... and the milk" to the end of the clause
        said = after[:after.index("from")] if "from" in after[1:] else after
        verb = next((_PHRASES.get((w,)) for w in reversed(before)
                     if _PHRASES.get((w,)) != "POLITE"), None)
        if verb in _OWN_SOURCES and "from" in after[1:] and any(
                _PHRASES.get((w,)) in ("REL", "AWAY") for w in after[after.index("from"):]):
            continue  # "put the cup from the table and the plate from the counter in the
            # sink": one put, each thing from its place (see _own_sources)
        if said and all(_PHRASES.get((w,)) not in VERBS and _PHRASES.get((w,)) != "REL"
                        for w in said):
            out.insert(i + 1, "then")
    return out


def _at_least(found: list[str]) -> list[str]:
    """"Is there more than one book on the shelf?", "are there at least two cups?": the
    number they need at least ("2 books", "2 cups"), which a question counts."""
    out = list(found)
    for i in range(len(out) - 3, -1, -1):
        said = out[i + 2]
        n = 1 if said == "one" else int(said) if said.isdigit() else None
        if n is None or out[i + 3:i + 4] == [] or (out[i + 3],) in _PHRASES:
            continue
        if i == 0 or out[i - 1] not in ("there", "have", "has"):
            continue  # "is there more than one", "do we have at least two": how many
        if out[i:i + 2] == ["more", "than"]:
            out[i:i + 3] = [str(n + 1)]
        elif out[i:i + 2] == ["at", "least"] and n > 1:
            out[i:i + 3] = [str(n)]
    return out


def _what_ranked(found: list[str]) -> list[str]:
    """"What is closest to the sofa?", "what is the cup nearest to the fridge?", "which
    are the two cups closest to the sofa?": which ones are, read as "which thing is
    closest to the sofa", "which cup is nearest to the fridge" and "which two cups are
    closest to the sofa" (after :func:`_rank_order`, so "what is the closest cup to the
    sofa" too)."""
    def ranks(j: int) -> bool:  # "closest to" begins at j
        return j + 1 < len(out) and _RANK_FIRST.get(out[j]) == out[j + 1]

    out = list(found)
    for start in range(len(out) - 3, -1, -1):
        if out[start] not in ("what", "which") or out[start + 1] not in ("is", "are") \
                or not _clause_starts(out, start):
            continue
        begin = start + 2
        if out[start] == "what" and ranks(begin):
            out[start:begin] = ["which", "thing", out[start + 1]]  # "what is closest to"
            continue
        if out[begin] != "the":
            continue
        rank = next((j for j in range(begin + 2, min(begin + 6, len(out))) if ranks(j)), None)
        if rank is not None and all((w,) not in _PHRASES for w in out[begin + 1:rank]):
            out[start:rank] = ["which", *out[begin + 1:rank], out[start + 1]]
    return out


def _choice_first(found: list[str]) -> list[str]:
    """"Is the milk or the cheese heavier?", "is the cup on the table or the one on the
    counter closer to the sofa?": read as "which is heavier, the milk or the cheese" (a
    choice among the things named), when the comparative comes after the last "or" and
    ends the clause."""
    out = list(found)
    for start in range(len(out) - 4, -1, -1):
        if out[start] not in ("is", "are") or not _clause_starts(out, start) \
                or out[start + 1] == "there":
            continue
        stop = _clause_end(out, start + 1)
        ors = [k for k in range(start + 1, stop) if out[k] == "or"]
        if not ors:
            continue
        # only a comparative: "... or on the table closest to the sofa" is a place
        by = next((k for k in range(ors[-1] + 2, stop) if out[k] in CHOICE_MEASURES
                   and k == stop - 1 or tuple(out[k:k + 2]) in _COMPARED_PAIRS), None)
        if by is None:
            continue
        out[start:stop] = ["which", out[start], *out[by:stop], ",", *out[start + 1:by]]
    return out


#: The rank phrases said as comparatives ("closer to", "farther from").
_COMPARED_PAIRS = frozenset(tuple(p.split()) for p in RANK_PHRASES
                            if p.split()[0].endswith("er"))


def _which_extreme(found: list[str]) -> list[str]:
    """"Which cup is the biggest?", "which drawer is the top one?", "which plate is
    biggest?": read as "which is the biggest cup" (an identify question), when the clause
    ends in the size or position word (and "one")."""
    out = list(found)
    for start in range(len(out) - 3, -1, -1):
        if out[start] != "which" or not _clause_starts(out, start):
            continue
        stop = _clause_end(out, start + 1)
        if out[stop:stop + 1] == [","] and "or" in out[stop:_clause_end(out, stop + 1)]:
            continue  # "which plate is bigger, the one on the table or ...": a choice
        tail = out[start + 1:stop]
        if tail[-1:] in (["one"], ["ones"]):
            tail = tail[:-1]
        be = next((i for i, w in enumerate(tail) if w in ("is", "are")), None)
        if be is None or be == 0 or len(tail) - be not in (2, 3) \
                or any((w,) in _PHRASES for w in tail[:be]):
            continue
        extreme, one = tail[be + 1:], len(tail) < len(out[start + 1:stop])
        said_the = extreme[0] == "the"
        if said_the:
            extreme = extreme[1:]
        # "which cups are left" (remaining) is no position: only "the left one" is
        if len(extreme) == 1 and (extreme[0] in SIZE_WORDS or extreme[0] in MASS_WORDS
                                  or extreme[0] in POSITION_WORDS and (said_the or one)):
            out[start:stop] = ["which", tail[be], "the", extreme[0], *tail[:be]]
    return out


#: Verbs of "which drawer has the forks?" (asked as "which drawer are the forks in?").
_HOLDING_VERBS = frozenset({"has", "have", "contains", "contain", "holds", "hold"})


def _which_holds(found: list[str]) -> list[str]:
    """"Which drawer has the forks?", "which of the tables has the milk on it?", "in which
    drawer is the fork?": read as "which drawer is the fork in" (a check of each), when
    the clause is only that."""
    out = list(found)
    for start in range(len(out) - 3, -1, -1):
        if not _clause_starts(out, start):
            continue
        stop = _clause_end(out, start + 1)
        clause = out[start:stop]
        if clause[0] in ("in", "on") and clause[1:2] == ["which"]:
            be = next((i for i, w in enumerate(clause) if w in ("is", "are")), None)
            if be is not None and be > 2 and be + 1 < len(clause):
                # "in which drawer is the fork"
                out[start:stop] = ["which", *clause[2:be], clause[be], *clause[be + 1:],
                                   clause[0]]
            continue
        if clause[0] != "which":
            continue
        verb = next((i for i, w in enumerate(clause) if w in _HOLDING_VERBS), None)
        if verb is None or verb < 2 or verb + 1 >= len(clause) \
                or any((w,) in _PHRASES for w in clause[1:verb] if w not in ("of", "the")):
            continue
        held, relation = clause[verb + 1:], "in"
        ends_in_it = held[-2:] in (["in", "it"], ["on", "it"], ["in", "them"], ["on", "them"])
        if ends_in_it:
            held, relation = held[:-2], held[-2]
        if not ends_in_it and held[:1] not in (["the"], ["my"], ["your"], ["our"]) \
                and held not in (["something"], ["anything"], ["nothing"]):
            continue  # "which cup has a handle": a part, not what is kept in it
        if held in (["something"], ["anything"]):  # "which drawers have something in them"
            out[start:stop] = ["which", *clause[1:verb], "are", "not", "empty"]
        elif held == ["nothing"]:
            out[start:stop] = ["which", *clause[1:verb], "are", "empty"]
        elif held and not any(w in ("in", "on", "inside") for w in held):
            out[start:stop] = ["which", *clause[1:verb], "is", *held, relation]
    return out


def _have_in_it(found: list[str]) -> list[str]:
    """"Does the fridge have cheese in it?", "do the drawers have forks in them?": what
    "does the fridge contain cheese?" asks, in each clause that ends so; "does the fridge
    have room (for the milk) in it?" asks whether it is full. Left as said when the
    clause says "not"; "does the fridge have no cheese in it" asks what "does the fridge
    contain no cheese" does, and "... have nothing in it" whether it is empty."""
    ends = (("in", "it"), ("in", "them"), ("inside", "it"), ("inside", "them"), ("inside",))
    out = list(found)
    for stop in range(len(out), 0, -1):
        if stop < len(out) and out[stop] not in CLAUSE_BREAKS:
            continue
        end = next((e for e in ends if tuple(out[max(0, stop - len(e)):stop]) == e), None)
        if end is None:
            continue
        begin = next((i for i in range(stop - len(end) - 1, -1, -1)
                      if out[i] in ("do", "does", "did")), None)
        have = None if begin is None else next(
            (i for i in range(begin + 2, stop - len(end)) if out[i] in ("have", "has")), None)
        if have is None or have + 1 >= stop - len(end):
            continue
        held = out[have + 1:stop - len(end)]
        if held == ["nothing"]:  # "does the fridge have nothing in it": is it empty
            out[begin:stop] = ["is", *out[begin + 1:have], "empty"]
            continue
        if {"not", "nothing"} & set(out[begin:stop]):
            continue
        if held[0] in ("room", "space") or held[:2] in (
                ["any", "room"], ["any", "space"], ["no", "room"], ["no", "space"]):
            out[begin:stop] = ["is", *out[begin + 1:have], "full"]  # "have room in it"
        else:
            out[begin:stop] = [*out[begin:have], "contain", *held]
    return out


def _things_there(out: list[tuple[str, str]]) -> dict[int, tuple[str, str] | None]:
    """"Bring me what is in the drawer", "throw away whatever is on the table": the
    things there, said as "everything in the drawer"; "show me what is in the fridge"
    asks what is in it. Each token to replace by its index, None to drop."""
    changes: dict[int, tuple[str, str] | None] = {}
    for index in range(1, len(out) - 2):
        kind, phrase = out[index]
        if phrase not in ("what", "whatever") or out[index + 1][0] != "BE" \
                or out[index + 2][0] != "REL":
            continue
        verb = index - 2 if out[index - 1][0] == "ME" and index > 1 else index - 1
        if out[verb][0] in _TAKES_THINGS and (verb == index - 1 or out[verb][0] in (
                "BRING", "GIVE")):
            changes[index], changes[index + 1] = ("EVERYTHING", "everything"), None
        elif out[index - 1] == ("FIND", "show me"):
            changes[index - 1] = None
    return changes


def _own_sources(tokens: list[tuple[str, str]]) -> list[tuple[str, str]]:
    """"Put the cup from the table and the plate from the counter in the sink": each
    "from" place is said of its own thing (a "from" relation of the noun phrase: in or on
    it), not of the put, when things joined by "and" come before the one place they go;
    in a throw ("throw away the can from the left table") always."""
    out = list(tokens)
    start = 0
    while start < len(out):
        stop = next((k for k in range(start + 1, len(out)) if out[k][0] == "THEN" or (
            out[k][0] == "AND" and k + 1 < len(out) and out[k + 1][0] in VERBS
            and out[k + 1][0] != "POLITE")), len(out))
        verb = next((k for k, _ in out[start:stop] if k != "POLITE"), None)
        froms = [k for k in range(start, stop) if out[k][0] == "FROM"]
        # where they go: the first place (or "away") after the first "from"
        goes = next((k for k in range(froms[0], stop) if out[k][0] in ("REL", "AWAY")),
                    None) if froms else None
        if verb in ("THROW", "DISPOSE"):
            goes = stop  # a throw has no place it is from: each is its thing's
        if verb in _OWN_SOURCES and froms and goes is not None \
                and (verb != "PUT" or any(kind == "AND" for kind, _ in out[froms[0]:goes])):
            for k in froms:
                if k < goes and out[k - 1][0] != "EVERYTHING":
                    out[k] = ("OF_PLACE", "from")  # ("everything from it": its own rule)
        start = stop + 1
    return out


def _nothing_there(found: list[str]) -> list[str]:
    """"Is there nothing in the fridge?", "is nothing on the table?": whether it is empty,
    read as "is the fridge empty" (the place runs to the end of the clause); "on" it
    as "is there nothing on the table" (Phrase.says_none); "is anything on the oven" as
    "is there anything on the oven"."""
    out = list(found)
    for start in range(len(out) - 1, -1, -1):
        if out[start] != "is" or not _clause_starts(out, start):
            continue
        if out[start + 1:start + 2] in (["anything"], ["something"]) \
                and _PHRASES.get(tuple(out[start + 2:start + 3])) == "REL":
            out.insert(start + 1, "there")
            continue
        after = start + 2 if out[start + 1:start + 2] == ["there"] else start + 1
        if out[after:after + 2] not in (["nothing", "in"], ["nothing", "inside"],
                                         ["nothing", "on"]):
            continue
        stop = _clause_end(out, after + 2)
        place = out[after + 2:stop]
        if not place or {"or", "except", "but", "besides", "apart"} & set(place):
            continue
        if out[after + 1] == "on":  # on it, which for a fridge is not what is in it
            out[start:after] = ["is", "there"]
        else:
            out[start:stop] = ["is", *out[after + 2:stop], "empty"]
    return out


def _which_one(found: list[str]) -> list[str]:
    """"Which one is closed?", "... and which ones are empty?": "which" alone (of the
    ones meant)."""
    return [w for i, w in enumerate(found)
            if not (w in ("one", "ones") and i and found[i - 1] == "which"
                    and found[i + 1:i + 2] and found[i + 1] in _WHICH_ASKS)]


def _which_place(found: list[str]) -> list[str]:
    """"Which bin does the can go in?" asks where the can goes: read as "where does the
    can go" (so "which drawer are the forks kept in", "which shelf should the book go
    on"); "which bottle is on the table" as "is there a bottle on the table", which names
    them; any other "which" is left as it is."""
    if len(found) >= 4 and found[0] == "what" and found[-1] in ("in", "on") \
            and found[1] not in _WHICH_ASKS and (found[1],) not in _PHRASES:
        found = ["which", *found[1:]]  # "what room is the sofa in"
    elif len(found) >= 4 and found[0] == "what" and found[1] in ("is", "are") \
            and found[-1] in ("in", "on") and _PHRASES.get((found[2],)) != "REL":
        return ["where", *found[1:-1]]  # "what is the milk in": where it is
    if len(found) >= 5 and found[0] == "what" and found[1] in ("is", "are") \
            and found[2] == "not" and _PHRASES.get((found[3],)) == "REL" \
            and not _says_misplaced(found, 2):
        # "what is not in the fridge": the things elsewhere, named
        return ["which", found[1], "there", "everything", *found[2:]]
    if len(found) < 4 or found[0] != "which":
        return found
    has = next((i for i in range(2, len(found) - 2) if found[i] in ("has", "have")), None)
    if has is not None and found[-2] == "in" and found[-1] in ("it", "them") \
            and has + 1 < len(found) - 2:
        # "which drawers have something in them": the ones not empty; "... nothing in
        # them": the empty ones; "which drawer has the fork in it": where the fork is
        be = "is" if found[has] == "has" else "are"
        held = found[has + 1:-2]
        if held in (["something"], ["anything"], ["things"], ["stuff"]):
            return [*found[:has], be, "not", "empty"]
        if held in (["nothing"], ["no", "things"]):
            return [*found[:has], be, "empty"]
        return [*found[:has], be, *held, "in"]
    if found[1] == "of":  # "which of the cups is on the counter"
        found = [found[0], *found[2:]]
    asks = next((i for i in range(2, len(found) - 1) if found[i] in _WHICH_ASKS), None)
    if asks is None:
        return found
    negated = found[asks + 1:asks + 2] == ["not"]
    if negated and _says_misplaced(found, asks + 1):
        return found  # "which cups are not in their place": out of place
    if found[asks] in ("is", "are") and any(
            _PHRASES.get(tuple(found[asks + 1 + negated:asks + 1 + negated + n])) == "REL"
            for n in (1, 2, 3)):
        # "which cups are (not) in the cupboard": the ones there (or elsewhere), named
        return ["which", found[asks], "there", *found[1:asks], *found[asks + 1:]]
    if len(found) < 5 or found[-1] not in ("in", "on", "into", "onto"):
        return found
    if found[asks] in ("is", "are") and not any(
            _PHRASES.get((w,)) in ("KEPT", "BELONG") for w in found[asks + 1:]):
        return found  # "which drawer is the fork in": where it is among the drawers
    return ["where", *found[asks:-1]]


def _either_relation(found: list[str]) -> list[str]:
    """"Is the cheese in or on the fridge?": each relation with the place, "in the
    fridge or on the fridge"; "are there cups in the dishwasher or in the cupboard": one
    relation of places said with "or" ("in the dishwasher or the cupboard"), as the
    grammar reads a question of what is there; another relation is of "one" ("is there a
    cup on the table or (one) in the dishwasher")."""
    def one_word_relation(k: int) -> bool:  # "in", not the "in" of "in front of"
        return _one_word_relation(out, k)

    out = list(found)
    for i in range(len(out) - 3, 0, -1):
        if out[i + 1] != "or" or not one_word_relation(i) or not one_word_relation(i + 2):
            continue
        stop = _clause_end(out, i + 3)
        place = out[i + 3:stop]
        if place and "or" not in place and _PHRASES.get((place[0],)) != "REL":
            out[i:i + 1] = [out[i], *place]
    start = next((k for k in range(len(out)) if _clause_starts(out, k)
                  and out[k + 1:k + 2] == ["there"] and out[k] in ("is", "are", "which")
                  or out[k:k + 3] in (["which", "are", "there"], ["which", "is", "there"])),
                 None)
    if start is None:
        return out
    for i in range(len(out) - 2, start, -1):
        if out[i] != "or" or _PHRASES.get((out[i + 1],)) != "REL":
            continue
        said = next((k for k in range(i - 1, start, -1)
                     if _PHRASES.get((out[k],)) == "REL"), None)
        if said is None:
            continue
        if out[said] == out[i + 1] and one_word_relation(said) and one_word_relation(i + 1):
            del out[i + 1]  # "in the dishwasher or (in) the cupboard"
        else:  # "a cup on the table or in the dishwasher": or one in it
            out.insert(i + 1, "the ones" if out[start] == "are" else "one")
    return [w for part in out for w in part.split()]


def _says_misplaced(found: list[str], start: int) -> bool:
    """Whether a MISPLACED phrase ("not in its place", "not where it belongs") begins at
    word ``start``."""
    return any(_PHRASES.get(tuple(found[start:start + n])) == "MISPLACED"
               for n in range(2, _LONGEST + 1))


def _starts_clause(following: list[str]) -> bool:
    """Whether the word after "after" or "before" begins a clause (a verb, its gerund
    too: "after bringing me the milk")."""
    kind = _PHRASES.get((following[0],)) if following else None
    return kind in VERBS and kind != "POLITE"


def _for_compounds(tokens: list[tuple[str, str]]) -> list[tuple[str, str]]:
    """"X for (the) Y" inside a noun phrase said as the compound "Y X": "where is the food
    for the cat" asks for the cat food. After a verb that takes a purpose ("bring me the
    milk for the kids") only where a place follows ("put the food for the cat in the
    cupboard"): a purpose comes last."""
    out = list(tokens)
    f = len(out) - 1
    while f > 0:
        kind, word = out[f]
        if word != "for" or kind not in ("WORD", "FOR") or out[f - 1][0] != "WORD":
            f -= 1
            continue
        start = f
        while start > 0 and out[start - 1][0] == "WORD":
            start -= 1
        end = f + 1
        if end < len(out) and out[end][0] in ("DET", "QUANT"):
            end += 1
        words_from = end
        while end < len(out) and out[end][0] == "WORD":
            end += 1
        followed = out[end][0] if end < len(out) else None
        if end == words_from or kind == "FOR" and followed != "REL":
            f -= 1
            continue
        out[start:end] = out[words_from:end] + out[start:f]
        f = start - 1
    return out


def _declared_puts(tokens: list[tuple[str, str]]) -> list[tuple[str, str]]:
    """Each put said as a statement made a request: "the fork goes in the drawer" reads
    as "put the fork in the drawer". The statement's noun phrases begin after the last
    separator that follows a verb ("bring me the milk and the fork goes in the drawer")
    or a statement ("the cup is dirty, it goes in the dishwasher"), or at the start; a
    place said in them is theirs; a "goes" with no place after it is an open word again."""
    out = list(tokens)
    for g in [i for i, (kind, _) in enumerate(out) if kind == "GOES"][::-1]:
        after = out[g + 1][0] if g + 1 < len(out) else None
        start = g
        while start > 0 and out[start - 1][0] not in VERBS and out[start - 1][0] not in (
                "THEN", "BE", "GOES"):
            start -= 1
        if start > 0 and out[start - 1][0] != "THEN":
            # after a verb, a statement ("the cup is dirty, it goes in ...") or another
            # "goes" ("the cup goes in the dishwasher, the milk goes in the fridge"): from
            # the last separator on
            joins = [i for i in range(start, g) if out[i][0] == "AND"]
            start = joins[-1] + 1 if joins else g
        if after != "REL" or start == g or out[start][0] not in _NOUN_OPENERS \
                or out[start][1] == "which":  # "which cup goes in ...": a question
            out[g] = ("WORD", out[g][1])
            continue
        out[start:g + 1] = [("PUT", "put"), *_own_places(out[start:g])]
    return out


def _own_places(phrase: list[tuple[str, str]]) -> list[tuple[str, str]]:
    """Noun phrases with each place said in them made theirs, "that is on", so that it
    cannot be read as the verb's: "the cup on the counter goes in the fridge" puts the
    cup that is on the counter in the fridge."""
    return [t for i, t in enumerate(phrase) for t in (
        [("THAT_BE", "that is"), t] if t[0] == "REL" and i and phrase[i - 1][0] != "THAT_BE"
        else [t])]


#: What "I ... X" says before a request about the X: "I left my book on the sofa, ...".
_TOLD = frozenset({"left", "dropped", "forgot", "placed", "found", "spilled", "spilt"})
_NOUN_PHRASE = frozenset({"DET", "QUANT", "NUMBER", "WORD", "REL", "RANK", "OF", "THAT_BE"})


def _said_before(tokens: list[tuple[str, str]]) -> list[tuple[str, str]]:
    """A statement before a request names what its "it" is: "the cup on the coffee table
    is dirty, put it in the dishwasher", "there is a cup on the table, ...", "I left my
    book on the sofa, can you put it on the bookshelf" read as "put the cup (that is) on
    the coffee table in the dishwasher". Where it was said to be stays a part of the
    noun phrase; what it was said to be ("dirty") is dropped. A statement with no "it"
    after it is left as it is (and not understood)."""
    verb = next((i for i, (kind, _) in enumerate(tokens) if kind in VERBS), None)
    if not verb:
        return tokens
    said, rest = _strip_joins(tokens[:verb]), tokens[verb:]
    while said and said[-1] == ("WORD", "so"):
        said = _strip_joins(said[:-1])
    pronoun = next((i for i, (kind, _) in enumerate(rest) if kind == "PRONOUN"), None)
    if pronoun is None or not said or any(kind in _NOUN_OPENERS for kind, _ in rest[:pronoun]):
        return tokens  # "..., put the milk on the table and bring it": it is the milk
    if said[0][0] == "THERE_ARE":
        phrase = said[1:]
    elif said[0] == ("WORD", "i") and len(said) > 2 and said[1][1] in _TOLD:
        phrase = said[2:]
    else:
        be = next((i for i, (kind, _) in enumerate(said) if kind == "BE"), None)
        if not be or be + 1 >= len(said):
            return tokens
        told = said[be + 1:]
        phrase = said[:be] + (told if told[0][0] == "REL" else [])
        if told[0][0] != "REL" and any(kind != "WORD" for kind, _ in told):
            return tokens  # "the milk is ... ": only a place or words of what it is
    if not phrase or phrase[0][0] not in _NOUN_OPENERS - {"PRONOUN", "EVERYTHING"} \
            or any(kind not in _NOUN_PHRASE for kind, _ in phrase):
        return tokens
    return rest[:pronoun] + _own_places(phrase) + rest[pronoun + 1:]


def _in_order(tokens: list[tuple[str, str]]) -> list[tuple[str, str]]:
    """The steps of a request with one "after" or "before" in the order they are to be
    done: "after you bring me the milk, put the cup away" and "put the cup away after you
    bring me the milk" both read as "bring me the milk then put the cup away"; "before"
    keeps the order of the words unless it leads its clause. Only the clauses next to
    the mark move ("bring me the milk, then after you put the cup away, tidy up" brings
    first). A leading "after" clause ends at the next clause (a comma or "and" before a
    verb, a "then"), else at its next verb; alone ("after you bring me the milk") it is
    the request. A request with two marks is left as it is (and not understood)."""
    marks = [i for i, (kind, _) in enumerate(tokens) if kind in ("AFTER", "BEFORE")]
    if len(marks) != 1:
        return tokens
    (mark,) = marks
    kind = tokens[mark][0]
    then = [("THEN", "then")]
    bounds = [i for i in range(len(tokens)) if _clause_bound(tokens, i)]
    before = max((b for b in bounds if b < mark), default=-1)
    after = min((b for b in bounds if b > mark), default=len(tokens))
    head = tokens[:before + 1]
    if mark > before + 1:  # "Y after you X": Y ends at the mark, X at the next clause
        main = _strip_joins(tokens[before + 1:mark])
        other = _strip_joins(tokens[mark + 1:after])
        ordered = other + then + main if kind == "AFTER" else main + then + other
        return head + ordered + tokens[after:]
    lead = _strip_joins(tokens[mark + 1:after])
    if after < len(tokens):
        following = min((b for b in bounds if b > after), default=len(tokens))
        other, rest = tokens[after + 1:following], tokens[following:]
    else:  # no comma: the leading clause ends at its next verb
        verb = next((i for i in range(1, len(lead)) if lead[i][0] in VERBS), len(lead))
        lead, other, rest = lead[:verb], lead[verb:], []
    if not other:
        return head + lead + rest
    ordered = lead + then + other if kind == "AFTER" else other + then + lead
    return head + ordered + rest


def _clause_bound(tokens: list[tuple[str, str]], index: int) -> bool:
    """Whether token ``index`` joins two clauses: a "then", or a comma or "and" before a
    verb."""
    kind = tokens[index][0]
    follows = tokens[index + 1][0] if index + 1 < len(tokens) else None
    return kind == "THEN" or kind == "AND" and follows in VERBS


def _strip_joins(tokens: list[tuple[str, str]]) -> list[tuple[str, str]]:
    """``tokens`` without the "and" or "then" at either end."""
    start, end = 0, len(tokens)
    while start < end and tokens[start][0] in ("AND", "THEN"):
        start += 1
    while end > start and tokens[end - 1][0] in ("AND", "THEN"):
        end -= 1
    return tokens[start:end]


def _last_verb(out: list[tuple[str, str]], also: set[str]) -> str | None:
    """The class of the last verb (or word of ``also``) before the end of ``out``: "put
    the cereal and the milk down" puts down, "where are the cups and plates kept" asks
    where."""
    return next((kind for kind, _ in reversed(out) if kind in VERBS and kind != "POLITE"
                 or kind in also), None)


#: Word classes of noun phrases and of where they are (not of where they go).
_NOUN_PHRASE_WORDS = frozenset({"DET", "QUANT", "WORD", "NUMBER", "OF", "PRONOUN",
                                "EVERYTHING", "THAT_BE", "FROM", "REL", "POLITE"})


def _says_nowhere(rest: list[tuple[str, str]]) -> bool:
    """Whether the clause that ``rest`` begins (up to the next "and", "then" or comma)
    is noun phrases alone, with no direction ("to", "into") among their places: after
    "take" it says what, not where to ("take the cup on the table" picks it up, "take
    the cup to the table" moves it)."""
    clause = list(itertools.takewhile(lambda t: t[0] not in ("AND", "THEN", ","), rest))
    return bool(clause) and all(kind in _NOUN_PHRASE_WORDS for kind, _ in clause) \
        and not any(kind == "REL" and words in DIRECTIONS for kind, words in clause)


def _begins_request(word: str) -> bool:
    """Whether ``word`` is a verb that begins a request ("bring", not "bringing")."""
    kind = _PHRASES.get((word,))
    gerund = word.endswith("ing") and len(word) > len("bring")
    return kind in VERBS and kind not in ("HELP", "POLITE") and not gerund


def _asks_weight(rest: list[tuple[str, str]]) -> bool:
    """Whether the clause that ``rest`` begins names no verb and ends in "weight"."""
    clause = list(itertools.takewhile(lambda t: t[0] not in ("AND", "THEN", ","), rest))
    kinds = [k for k, _ in clause if k != "POLITE"]
    return bool(kinds) and kinds[-1] == "WEIGHT" and not VERBS.intersection(kinds)


def _is_quality(word: str) -> bool:
    """Whether ``word`` says a quality of a thing that no map records ("dirty", "cold",
    "sticky"): an attribute word that is no colour, size, position, mass or ordinal, and
    none of the states the map holds (open, empty, full)."""
    from homekb.kb.grounding import is_attribute

    return is_attribute(word) and word not in COLOURS and word not in SIZE_WORDS \
        and word not in POSITION_WORDS and word not in MASS_WORDS \
        and word not in ORDINAL_WORDS and word not in OPEN_STATES \
        and word not in ("empty", "full", "other", "last", "favourite", "favorite", "new",
                         "old", "far", "near", "nearest", "closest", "farthest", "furthest")


#: The word classes after the last word of a clause (or None: the request's end).
_CLAUSE_ENDS = (None, ",", "AND", "THEN", "POLITE")


def _asks_negatively(out: list[tuple[str, str]], index: int) -> bool:
    """Whether the "not" at ``index`` makes a question about a state a negative question
    ("isn't the fridge open?", "aren't the drawers empty?"), which asks what the positive
    one does: it follows the "is" or "are" that opens the clause, and the clause ends in
    one state or checks a place ("isn't the milk in the fridge?")."""
    start = index - 1
    if start < 0 or out[start][0] != "BE" or (start > 0 and out[start - 1][0] not in (
            *_SEPARATORS, "POLITE")):
        return False
    end = next((j for j in range(index + 1, len(out)) if out[j][0] in _SEPARATORS), len(out))
    if end <= index + 1:
        return False
    state = out[end - 1][1]
    # "isn't the milk in the fridge?" asks whether it is
    checks = out[index + 1][0] in ("DET", "WORD", "QUANT", "NUMBER") and any(
        kind == "REL" for kind, _ in out[index + 2:end])
    return state in ("empty", "full") or state_value(state) is not None or checks


def _negates_state(out: list[tuple[str, str]], index: int) -> bool:
    """Whether the "not" at ``index`` turns round the state a question asks about: just
    before its last word, one state ("is the fridge not open", "which drawers are not
    empty"), or itself the last word after "is" / "are" ("... and which are not")."""
    if _clause_opener(out, index) not in ("BE", "CHECK_IF", "WHICH"):
        return False
    following = [kind for kind, _ in out[index + 1:index + 3]] + [None, None]
    if following[0] in _CLAUSE_ENDS:
        return out[index - 1][0] == "BE"
    state = out[index + 1][1]
    return following[1] in _CLAUSE_ENDS and (
        state in ("empty", "full") or state_value(state) is not None)


def _clause_opener(out: list[tuple[str, str]], index: int) -> str | None:
    """The word class that opens the clause token ``index`` is in (polite words and a
    leading "robot," skipped): clauses are separated by "and", "then" and commas."""
    start = index
    while start > 0 and out[start - 1][0] not in _SEPARATORS:
        start -= 1
    for kind, _ in out[start:index]:
        if kind != "POLITE":
            return kind
    return None


#: Words that ask a "which" question of someone ("tell me which cup is clean").
_ASKING = (["tell", "me"], ["can", "you", "tell", "me"], ["could", "you", "tell", "me"],
           ["show", "me"], ["do", "you", "know"], ["let", "me", "know"], ["i", "wonder"],
           ["i", "am", "wondering"], ["i", "was", "wondering"])


def _asked_which(found: list[str]) -> list[str]:
    """"Tell me which cups are clean": the question itself; said in the order of an
    indirect question ("tell me which drawer the fork is in"), in a question's order
    ("which drawer is the fork in")."""
    out = list(found)
    for start in range(len(out) - 1, -1, -1):
        said = next((a for a in _ASKING if out[start:start + len(a)] == a
                     and out[start + len(a):start + len(a) + 1] == ["which"]), None)
        if said is None or not (_clause_starts(out, start)
                                or out[start - 1] == "please" and _clause_starts(out, start - 1)):
            continue
        del out[start:start + len(said)]
        stop = _clause_end(out, start + 1)
        if out[stop - 1] == "please" and stop - 1 > start:
            del out[stop - 1]  # "tell me which drawer the fork is in, please"
            stop -= 1
        verb = next((k for k in range(stop - 1, start, -1) if out[k] in ("is", "are")), None)
        article = None if verb is None else next(
            (k for k in range(verb - 1, start + 1, -1) if out[k] in ("the", "my", "your")), None)
        if article is not None and verb is not None and article < verb \
                and stop - verb == 2 and _PHRASES.get((out[verb + 1],)) == "REL":
            out.insert(article, out.pop(verb))  # "which drawer is the fork in"
            continue
        belong = next((k for k in range(stop - 1, start, -1)
                       if out[k] in _BELONG_VERBS), None)
        article = None if belong is None else next(
            (k for k in range(start + 2, belong) if out[k] in ("the", "my", "your")), None)
        if article is not None and belong is not None and stop - belong == 2 \
                and _PHRASES.get((out[belong + 1],)) == "REL":
            # "which bin the cans belong in": "which bin do the cans belong in"
            does = out[belong] in ("belongs", "goes")
            out[belong] = {"belongs": "belong", "goes": "go"}.get(out[belong], out[belong])
            out.insert(article, "does" if does else "do")
    return out


#: Verbs of an indirect question about where a thing goes ("which bin the cans belong
#: in"), said back in a question's order with "do".
_BELONG_VERBS = frozenset({"belong", "belongs", "go", "goes"})


def _all_but(found: list[str]) -> list[str]:
    """"Recycle all but one of the bottles", "... all the bottles except 2": said as "all the
    bottles but one", "all the bottles but 2 ones", which the interpreter reads as all of
    them less that many (see ``Interpreter._leave_some``)."""
    out = list(found)
    i = 0
    while i < len(out) - 3:
        if out[i] == "all" and out[i + 1] in ("but", "except") \
                and (out[i + 2] == "one" or out[i + 2].isdigit()) and out[i + 3] == "of":
            end = _clause_end(out, i + 4)
            out[i:end] = ["all", *out[i + 4:end], "but", out[i + 2]]
        i += 1
    for i in range(len(out) - 2):
        # "put all the cups except 2 in the dishwasher": the place said first
        if out[i] in ("but", "except") and out[i + 1].isdigit() \
                and _PHRASES.get((out[i + 2],)) == "REL":
            end = _clause_end(out, i + 2)
            out[i:end] = [*out[i + 2:end], *out[i:i + 2]]
    for i in range(len(out) - 1):
        if out[i] in ("but", "except") and out[i + 1].isdigit() \
                and (i + 2 == len(out) or out[i + 2] in CLAUSE_BREAKS or out[i + 2] == "please"):
            out.insert(i + 2, "ones")
    return out


def _were_where(found: list[str]) -> list[str]:
    """"Were is the remote?", "were are the cups": a "where" typed without its "h" (a
    clause never begins "were is")."""
    return ["where" if w == "were" and _clause_starts(found, i)
            and found[i + 1:i + 2] in (["is"], ["are"], ["do"], ["does"], ["did"], ["should"])
            else w for i, w in enumerate(found)]


def _list_as_show(found: list[str]) -> list[str]:
    """"List what is in the fridge", "list the cups": said as "show me ..." where "list"
    begins the request (polite words before it aside); elsewhere it is a noun ("the
    shopping list")."""
    out: list[str] = []
    for i, w in enumerate(found):
        lead = i
        while lead > 0 and found[lead - 1] in _GOING_LEAD:
            lead -= 1
        out += ["show", "me"] if w == "list" and _clause_starts(found, lead) \
            and found[i + 1:i + 2] != ["of"] else [w]
    return out


#: Words that send the robot somewhere before the request proper ("go to the kitchen and").
_GOING = (["go", "to"], ["go", "into"], ["go", "over", "to"], ["head", "to"],
          ["head", "over", "to"], ["come", "to"], ["walk", "to"])
_GOING_LEAD = frozenset({"please", "could", "can", "would", "will", "you", "robot", "hey",
                         "ok", "okay", "first"})


def _going_first(found: list[str]) -> list[str]:
    """"Go to the living room and bring me the remote": the going is how the request is
    done, which the plan works out, so the request is the rest ("bring me the remote")."""
    out = list(found)
    start = 0
    while start < len(out):
        said = next((g for g in _GOING if out[start:start + len(g)] == g), None)
        lead = start  # "could you go to ...", "please go to ..."
        while lead > 0 and out[lead - 1] in _GOING_LEAD:
            lead -= 1
        if said is None or not _clause_starts(out, lead):
            start += 1
            continue
        stop = _clause_end(out, start + len(said))
        rest = stop
        while rest < len(out) and out[rest] in ("and", "then", ","):
            rest += 1
        if stop == len(out) or rest == len(out):
            start += 1  # "go to the kitchen" alone asks for nothing done there
            continue
        del out[start:rest]
    return out


def _purpose_after_noun(found: list[str]) -> list[str]:
    """"Bring me a book to read", "get me a cup to drink from": what the thing is for,
    said after it at the end of a fetch, names no place (a person, "to Fred", is no
    verb), and changes nothing in which thing is brought; it goes, as "for dinner" does."""
    from homekb.kb.wordnet import default_wordnet

    wordnet = default_wordnet()
    if wordnet is None:
        return found
    out = list(found)
    for i in range(len(out) - 2, 1, -1):
        if out[i] != "to" or not out[i + 1].isalpha() or (out[i + 1],) in _PHRASES:
            continue
        end = i + 2 + (out[i + 2:i + 3] in (["from"], ["with"], ["in"], ["on"], ["out"]))
        if not (end == len(out) or out[end] in CLAUSE_BREAKS) or not wordnet.is_verb(out[i + 1]):
            continue
        start = next((k for k in range(i - 1, -1, -1) if out[k] in CLAUSE_BREAKS), -1) + 1
        said = out[start:i]
        if _verb_before(said) in ("BRING", "GIVE", "FIND") and any(
                w in ("a", "an", "some", "another") for w in said[1:]):
            del out[i:end]
    return out


def _quality_before_purpose(found: list[str]) -> list[str]:
    """"Bring me something cold to drink", "anything hot to eat": said as "cold something
    to drink", the quality a word before the thing named by its purpose."""
    from homekb.kb.grounding import is_attribute

    out = list(found)
    for i in range(len(out) - 3):
        if out[i] in ("something", "anything") and out[i + 2] == "to" \
                and out[i + 1].isalpha() and is_attribute(out[i + 1]):
            out[i:i + 2] = [out[i + 1], out[i]]
    return out


def _with_the_others(found: list[str]) -> list[str]:
    """"Put it on the shelf with the others", "... with the rest (of them)": with no noun
    said, where the others are says no more than the place said before it, so a put's
    "with the others" at the end of its clause goes ("with the other cups" stays a part
    of the place: the drawer with cups in it)."""
    out = list(found)
    for i in range(len(out) - 2, 0, -1):
        if out[i:i + 2] != ["with", "the"]:
            continue
        start = next((k for k in range(i - 1, -1, -1) if out[k] in CLAUSE_BREAKS), -1) + 1
        end = _clause_end(out, i)
        said = out[i + 2:end]
        if said[-1:] == ["please"]:
            said = said[:-1]
        # ("with the other cups" may say which place: the drawer that has cups)
        others = said in (["others"], ["rest"], ["rest", "of", "them"])
        if others and _clause_verb(out[start:i]) in ("PUT", "STORE") \
                and any(_PHRASES.get((w,)) == "REL" for w in out[start:i]):
            del out[i:i + 2 + len(said)]
    return out


def _over_here(found: list[str]) -> list[str]:
    """"Bring the cheese over", "hand it over (please)": an "over" that ends its clause
    names no place, it says to me ("over here"); "bring it over to me" is "to me"."""
    out: list[str] = []
    for i, word in enumerate(found):
        after = found[i + 1:i + 2]
        if word == "over" and i and (not after or after[0] in CLAUSE_BREAKS
                                     or after == ["please"]):
            out += ["over", "here"]
        elif not (word == "over" and i and found[i + 1:i + 3] in (["to", "me"], ["to", "us"])):
            out.append(word)
    return out


def _like_said(found: list[str]) -> list[str]:
    """"Um, so, like, could you find the saucer", "find the saucer, like, now": a "like"
    between commas (or first, before one) is a filler and goes, with a comma beside it
    ("I'd like", "like the last time" stay)."""
    out = list(found)
    i = 0
    while i < len(out):
        if out[i] == "like" and out[i + 1:i + 2] == [","] and (i == 0 or out[i - 1] == ","):
            del out[i:i + 2]
            continue
        i += 1
    return out


def _place_one(found: list[str]) -> list[str]:
    """"Recycle the can on the left table and then the bottle on the right one": "one"
    after a relation, a determiner and a position or size word is the place said before
    it ("the right table"), not the thing's ("in the dishwasher one by one" stays)."""
    out = list(found)
    for i in range(3, len(out)):
        rel = i - 3
        if out[i] != "one" or _PHRASES.get((out[rel],)) != "REL" \
                or _PHRASES.get((out[rel + 1],)) != "DET" \
                or out[i - 1] not in POSITION_WORDS and out[i - 1] not in SIZE_WORDS:
            continue
        noun = _last_place_noun(out[:rel])
        if noun is not None:
            out[i] = noun
    return out


def _last_place_noun(words: list[str]) -> str | None:
    """The noun of the last place said in ``words`` (a relation and a determiner, then
    words up to the next fixed phrase or comma): "... on the left table and then" ->
    "table"."""
    for k in range(len(words) - 2, -1, -1):
        if _PHRASES.get((words[k],)) != "REL" or _PHRASES.get((words[k + 1],)) != "DET":
            continue
        end = next((m for m in range(k + 2, len(words))
                    if _PHRASES.get((words[m],)) is not None or words[m] == ","), len(words))
        if end > k + 2 and words[end - 1] != "one":
            return words[end - 1]
    return None


#: Sides a thing is said to be at after its noun ("the drawer on the left"), and the
#: position word said before it instead ("the left drawer").
_SIDES = {("on", "the", "left"): "left", ("on", "the", "right"): "right",
          ("at", "the", "top"): "top", ("at", "the", "bottom"): "bottom",
          ("at", "the", "front"): "front", ("at", "the", "back"): "back"}
_SIDE_DETS = frozenset({"the", "a", "an", "my", "this", "that", "these", "those"})


def _side_first(found: list[str]) -> list[str]:
    """"The drawer on the left", "the cup at the back": the side said as a position word
    before the noun ("the left drawer", "the back cup"). Not "on the left of the sink" (a
    relation), "on the left table" or "the one on the left" (a correction reads it), nor
    where to in a put or set ("put the cup on the left", "put the cup in the sink and the
    plate on the right": a place, not the thing's)."""
    out = list(found)
    i = 1
    while i < len(out) - 2:
        side = _SIDES.get(tuple(out[i:i + 3]))
        det = next((k for k in range(i - 1, -1, -1) if out[k] in _SIDE_DETS
                    or _PHRASES.get((out[k],)) is not None or out[k] in CLAUSE_BREAKS), None)
        said = 4 if out[i + 3:i + 4] == ["side"] else 3  # "on the left side"
        after = out[i + said:i + said + 1]
        if side is None or det is None or out[det] not in _SIDE_DETS or det == i - 1 \
                or out[det + 1:i] in (["one"], ["ones"]) \
                or after and (after == ["of"] or after[0] not in CLAUSE_BREAKS
                              and _PHRASES.get((after[0],)) is None):
            # (a noun after the side word is its own: "on the left table"; "on the left
            # of the sink" is a relation)
            i += 1
            continue
        start = next((k for k in range(det, -1, -1) if out[k] in CLAUSE_BREAKS), -1) + 1
        end = _clause_end(out, i + said)
        placed = any(_PHRASES.get((w,)) == "REL" for w in out[start:det]) \
            or any(_PHRASES.get((w,)) == "REL" for w in out[i + said:end])
        # (a clause with no verb of its own has the one before: "... and the plate")
        verb = _clause_verb(out[start:det]) or _verb_before(out[:start])
        if verb in ("PUT", "SET") and not placed:
            i += 1
            continue
        out[i:i + said] = []
        out.insert(det + 1, side)
        i += 1
    return out


#: Words after "something to VERB" that end the phrase with it ("something to eat with").
_PURPOSE_ENDS = frozenset({"with", "from", "on", "in", "out of"})


def _purpose_said(found: list[str], i: int) -> int:
    """The length of "something to VERB (PREPOSITION)" at word ``i`` ("something to read",
    "anything to eat with", "something to drink from"), a thing named by what it is for
    (the ontology's labels say which); 0 when there is none. The preposition is the
    phrase's only where the clause ends after it ("something to put the cup in" is not
    read); without one, a verb of the grammar's own is left to it ("is there something to
    recycle")."""
    if found[i] not in ("something", "anything") or found[i + 1:i + 2] != ["to"] \
            or i + 2 >= len(found):
        return 0
    verb = found[i + 2]
    if not verb.isalpha() or _PHRASES.get((verb,)) in ("DET", "PRONOUN", "REL", "QUANT") \
            or verb in ("the", "a", "an"):
        return 0
    n = 3
    if found[i + 3:i + 4] and found[i + 3] in _PURPOSE_ENDS and (
            i + 4 == len(found) or found[i + 4] in CLAUSE_BREAKS
            or _PHRASES.get((found[i + 4],)) in ("POLITE", "AND", "THEN")):
        n = 4
    if n == 3 and verb in _GRAMMAR_WORDS:
        return 0  # "is there something to recycle": the grammar's own verb, as before
    return n


def _verb_before(words: list[str]) -> str | None:
    """The word class of the last verb in ``words`` (polite words aside), or None."""
    return next((kind for kind, _ in reversed(_word_classes(words))
                 if kind in VERBS and kind != "POLITE"), None)


#: Words for the whole home, and what may stand between a place word and them.
_HOMES = frozenset({"house", "home", "apartment", "flat"})
_HOME_WORDS = frozenset({"the", "this", "my", "our", "your", "whole", "entire"})


def _whole_home(found: list[str]) -> list[str]:
    """"How many cups are there in the house", "is there any milk at home", "where in
    the house is the milk": the whole home is no place within it, and said as one the
    place goes ("in my home office" stays: a noun follows)."""
    out: list[str] = []
    i = 0
    while i < len(found):
        k = i + 1
        while k < len(found) and found[k] in _HOME_WORDS:
            k += 1
        after = found[k + 1:k + 2]
        if found[i] in ("in", "at", "around", "inside", "throughout") and k < len(found) \
                and found[k] in _HOMES and (not after or after[0] in CLAUSE_BREAKS
                                            or after[0] in ("is", "are", "please")):
            i = k + 1
            continue
        out.append(found[i])
        i += 1
    return out


#: The verbs whose things may be said with two places: "bring me the cups on the coffee
#: table and on the counter".
_PLACED_THINGS = frozenset({"BRING", "GIVE", "WANT", "FIND", "COUNT", "THROW", "DISPOSE",
                            "PUT", "PICK"})


def _same_place_again(found: list[str]) -> list[str]:
    """"Bring me the cups on the coffee table and on the counter": a relation of the
    things said again after "and" is said once ("the cups on the coffee table and the
    counter": each place is one of them, see ``Interpreter._another_place``); another
    relation, or "those" before one, is of "the ones" ("... and in the dishwasher", "...
    and those in the dishwasher"), but not in a put. In a put, only before where they go
    ("put the cups on the table and on the counter in the dishwasher")."""
    out = list(found)
    start = 0
    for i in range(1, len(out) - 2):
        if out[i] in (",", "then"):
            start = i + 1
        those = out[i + 1] in ("those", "these")
        if out[i] != "and" or not _one_word_relation(out, i + 1 + those):
            continue
        verb = _clause_verb(out[start:i])
        said = next((k for k in range(i - 1, start, -1) if _one_word_relation(out, k)), None)
        if verb not in _PLACED_THINGS or said is None \
                or said < i - 1 and _PHRASES.get((out[said - 1],)) in VERBS:
            continue
        end = next((k for k in range(i + 2, len(out)) if out[k] in (",", "then")), len(out))
        if verb == "PUT" and not any(_one_word_relation(out, k) for k in range(i + 3 + those,
                                                                             end)):
            continue
        if out[said] == out[i + 1]:
            out[i + 1] = ""
        elif verb != "PUT":
            # (not in a put: "put the cups on the table and the ones in the sink in the
            # drawer" is chosen as two puts, every cup onto the table first, since two
            # clauses ground more phrases than one)
            out[i + 1:i + 1 + those] = ["the ones"]
    return [w for part in out for w in part.split()]


def _word_classes(words: list[str]) -> list[tuple[str | None, int]]:
    """Each phrase of ``words`` read by its longest match: its word class (None for a
    word of no fixed phrase) and where it ends."""
    kinds: list[tuple[str | None, int]] = []
    i = 0
    while i < len(words):
        kind, n = next(((k, n) for n in range(_LONGEST, 0, -1)
                        if (k := _PHRASES.get(tuple(words[i:i + n]))) is not None), (None, 1))
        i += n
        kinds.append((kind, i))
    return kinds


#: Word classes a request said as a noun phrase and "please" may have ("the milk,
#: please", "a cup from the cupboard please").
_BARE_KINDS = frozenset({None, "DET", "QUANT", "REL", "POLITE", "THANKS", "AND", "THEN", "OF",
                         "FROM", "NUMBER"})
#: Words of a reply, not of a thing ("yes, please").
_REPLIES = frozenset({"yes", "yeah", "yep", "sure", "no", "nope", "same", "more"})


def _bare_request(found: list[str]) -> list[str]:
    """"The milk, please", "a cup and a plate please": a noun phrase with "please" and no
    verb or question word asks for it, read as "bring me ..." (said after the polite
    words it begins with)."""
    if "please" not in found or _REPLIES & set(found):
        return found  # ("yes please", "the same, please": replies to nothing asked)
    kinds = _word_classes(found)
    if any(kind not in _BARE_KINDS for kind, _ in kinds):
        return found
    ends = [end for _, end in kinds]
    starts = [0, *ends[:-1]]
    if not any(kind is None and found[start] != "," for (kind, _), start in zip(kinds, starts,
                                                                                  strict=True)):
        return found
    first = next((k for k, ((kind, _), start) in enumerate(zip(kinds, starts, strict=True))
                  if kind not in ("POLITE", "THANKS") and found[start] != ","), len(kinds))
    if first < len(kinds) - 1 and kinds[first][0] is None \
            and kinds[first + 1][0] in ("DET", "QUANT", "NUMBER"):
        return found  # "water the plants, please": a verb homekb lacks, not a noun
    at = starts[first] if first < len(kinds) else len(found)
    return [*found[:at], "bring", "me", *found[at:]]


def _clause_verb(words: list[str]) -> str | None:
    """The word class of the first verb in ``words`` (after any polite words), each
    phrase read by its longest match ("could you", "throw away"), or None."""
    return next((kind for kind, _ in _word_classes(words)
                 if kind in VERBS and kind != "POLITE"), None)


def _one_word_relation(out: list[str], k: int) -> bool:
    """Whether word ``k`` is a relation of one word ("in", not the "in" of "in front
    of")."""
    return _PHRASES.get((out[k],)) == "REL" and not any(
        _PHRASES.get(tuple(out[k:k + n])) == "REL" for n in range(2, _LONGEST + 1))


def _put_there(found: list[str]) -> list[str]:
    """"Put the cup in the wall cupboard, then put the fork there (too)": "there" ending
    a put is the place named before, said as "in it" (whose relation follows the place:
    on a counter, on it); a "too" or "as well" after it says nothing more."""
    out = list(found)
    start = 0
    for i, word in enumerate(found):
        if word in (",", "then", "and"):
            start = i + 1
        if word != "there" or i == start or found[i - 1] in (
                "is", "are", "over", "out", "in", "to", "down", "up", "right"):
            continue
        # (a place of a clause before: not "to" of "i want you to", nor the thing's own)
        named = any(kind in ("REL", "FROM") for kind, _ in _word_classes(found[:start]))
        rest = found[i + 1:]
        extra = 2 if rest[:2] == ["as", "well"] else 1 if rest[:1] in (["too"], ["also"]) \
            else 0
        after = rest[extra:extra + 1]
        ends = not after or after[0] in CLAUSE_BREAKS or after == ["please"]
        said = " ".join(w for w in found[start:i] if w != ",")
        if found[i - 1] == "from":  # "take the cup from there": from the place named
            if not named:
                raise NotUnderstood(f"{_NO_THERE} ('{said} ...')")
            out[i] = "it"
        elif _clause_verb(found[start:i]) in _WHERE_TO_VERBS and ends:
            if not named:
                raise NotUnderstood(f"{_NO_THERE} ('{said} in ...')")
            out[i] = "in it"
            for k in range(i + 1, i + 1 + extra):
                out[k] = ""
    return [w for part in out for w in part.split()]


_NO_THERE = "I don't know where 'there' is: no place was named before it; say the place"


def _each_place_asked(found: list[str]) -> list[str]:
    """"What is on the coffee table and (on) the kitchen table", "how many cups are (there)
    in the cupboard and (in) the dishwasher": the question asked of each place, one after
    the other ("what is on the table and bring it to me" stays: a verb follows)."""
    out = list(found)
    start = 0
    while start < len(out) - 3:
        asked = _place_question(out, start) if _clause_starts(out, start) else None
        if asked is None:
            start += 1
            continue
        k = start + len(asked)
        # "how many cups are in the cupboards and the drawers": after a place said as a
        # plural, a plural is another place
        places_plural = _counted_after(out, k)
        while k < len(out) - 1 and out[k] != "then" and _PHRASES.get((out[k],)) not in VERBS:
            # a noun phrase after "and" or a comma (not "can you ...", "tell me ...", "what
            # ...", "please")
            # (its own relation said again, or another: "... and in the fridge")
            relation = _one_word_relation(out, k + 1) and k + 2 < len(out)
            again = k + 1 + relation
            said = {_PHRASES.get(tuple(out[again:again + n])) for n in range(1, _LONGEST + 1)}
            joined = out[k] in ("and", ",") and said <= {None, "DET", "QUANT"} \
                and out[again] not in ("what", "where", "which", "how", "who", "i", "we") \
                and not (asked[0] == "how" and not relation and not places_plural
                         and _counted_after(out, again))
            if joined:
                here = asked[:-1] + [out[k + 1]] if relation else asked
                out[k + 1:again] = here
                k += len(here)
            elif out[k] == "," and out[k + 1] != "and":
                break
            k += 1
        start = k
    return out


def _counted_after(out: list[str], k: int) -> bool:
    """Whether the noun phrase at word ``k`` looks like more things counted, not another
    place ("how many cups are in the cupboard and the plates"): its last word is said as a
    plural. Without the lexicon this is a guess, so such a request is not read at all
    rather than read as "how many cups are in the plates" (unless the relation is said
    again, "... and in the drawers", or the first place was a plural too)."""
    end = next((m for m in range(k, len(out)) if _PHRASES.get((out[m],)) in ("REL", "AND")
                or out[m] in CLAUSE_BREAKS), len(out))
    last = out[end - 1] if end > k else ""
    return last.endswith("s") and not last.endswith("ss")


def _place_question(out: list[str], start: int) -> list[str] | None:
    """The words that ask of a place, up to its relation, when a clause at ``start`` begins
    with them: "what is on", "how many cups are (there) in"; else None."""
    if out[start] == "what":
        end = start + 2
    elif out[start:start + 2] == ["how", "many"]:
        be = next((k for k in range(start + 2, min(start + 2 + _LONGEST, len(out)))
                   if out[k] in ("is", "are")), None)
        if be is None:
            return None
        end = be + 1 + (out[be + 1:be + 2] == ["there"])
        while end < len(out):  # "how many cups are there altogether in ..."
            filler = next((n for n in (2, 1) if _PHRASES.get(tuple(out[end:end + n]))
                           == "POLITE"), 0)
            if not filler:
                break
            end += filler
    else:
        return None
    if out[start + 1:start + 2] == ["is"] or out[start + 1:start + 2] == ["are"] \
            or out[start] == "how":
        if end < len(out) and _one_word_relation(out, end):
            return out[start:end + 1]
    return None


#: The end counted from said as a word in front of the noun that is no place word ("the
#: second leftmost cup": "left" would end the noun phrase, see head_noun).
_END_WORDS = {"left": "leftmost", "right": "rightmost", "front": "frontmost"}


def _counted_from(found: list[str]) -> list[str]:
    """"The second drawer from the top", "the third cup from the left": the end counted
    from said as a position word after the ordinal ("the second top drawer"; "left",
    "right" and "front" as "leftmost" ..., :data:`_END_WORDS`), so that "from" is no
    source ("take the fork out of the second drawer from the top")."""
    out = list(found)
    i = 0
    while i < len(out):
        if out[i:i + 2] != ["from", "the"] or out[i + 2:i + 3] == [] \
                or out[i + 2] not in POSITION_WORDS:
            i += 1
            continue
        counted = next((k for k in range(i - 1, max(0, i - 5), -1)
                        if out[k] in ORDINAL_WORDS and out[k - 1] in ("the", "a", "my")),
                       None)  # "the second drawer", not "first take the cheese"
        after = out[i + 3:i + 4]
        if counted is not None and (not after or after[0] in CLAUSE_BREAKS
                                    or after[0] == "please"
                                    or _PHRASES.get((after[0],)) == "REL"):
            end = _END_WORDS.get(out[i + 2], out[i + 2])
            del out[i:i + 3]
            out.insert(counted + 1, end)
        i += 1
    return out


#: First words of a yes-or-no question.
_YES_NO_STARTS = frozenset({"is", "are", "was", "were", "does", "do", "did", "has", "have"})


def _or_not(found: list[str]) -> list[str]:
    """"Is the yogurt in the fridge or not?": the question without its "or not"."""
    out = list(found)
    for i in range(len(out) - 2, 0, -1):
        if out[i:i + 2] != ["or", "not"] or _clause_end(out, i) != i + 2:
            continue
        start = next((k for k in range(i, 0, -1) if _clause_starts(out, k)), 0)
        if out[start] in _YES_NO_STARTS:
            del out[i:i + 2]
    return out


#: The word-level rewrites :func:`lex` makes, in order: corrections taken back ("...,
#: no wait, ..."), then other ways of saying what the grammar reads in one way ("which
#: cup is the biggest" as "which is the biggest cup").
_REWRITES = (_were_where, _list_as_show, _going_first, _side_first, _corrected, _choice_first,
             _whole_home, _put_there, _each_place_asked,
             _same_place_again, _asked_which, _neither, _and_from, _at_least, _rank_order,
             _what_ranked, _which_extreme, _which_holds, _nothing_there, _have_in_it, _which_one,
             _which_place, _either_relation, _state_said_first, _over_here, _or_not,
             _counted_from, _like_said, _place_one, _bare_request, _purpose_after_noun,
             _quality_before_purpose,
             _with_the_others, _all_but)


class NotUnderstood(ValueError):
    """No reading of the request; ``first_word`` is the word it was lost at when that
    begins the request (polite words and thanks aside: "please feed the cat"), where
    a verb the grammar lacks would stand."""

    def __init__(self, message: str, first_word: str | None = None) -> None:
        super().__init__(message)
        self.first_word = first_word


class EitherCorrection(NotUnderstood):
    """A correction that may take back either of two phrases ("put the cup in the
    dishwasher, no wait, the plate": the cup or the place?): ``variants`` are the words of
    each request it may mean, each with what it takes back (0: the thing, 1: the place);
    ``said`` the words said instead ("the plate"; none for "the one on ...")."""

    def __init__(self, message: str, variants: list[tuple[int, list[str]]],
                 said: list[str]) -> None:
        super().__init__(message)
        self.variants = variants
        self.said = said


def parse(text: str) -> list[list[Clause]]:
    """Every reading of the request (each a list of clauses, one per step), at most
    :data:`MAX_READINGS`. Raises :class:`NotUnderstood` when there is none.

    The request is cut before each step that must begin where it does, and each part is
    parsed from the rules it can begin with, its readings kept by its word classes
    (:mod:`homekb.kb.request_parser`); if a part does not parse, the whole request is
    parsed at once, which also says where it was lost. A correction that may take back
    either of two phrases ("put the milk in the cupboard, sorry, I mean the fridge") gives
    the readings of both requests it may mean; grounding chooses."""
    if len(words(text)) > MAX_WORDS:
        raise NotUnderstood(f"The request has more than {MAX_WORDS} words; please say it in "
                            "shorter parts")
    if len(text) > MAX_CHARACTERS:
        raise NotUnderstood(f"The request has more than {MAX_CHARACTERS} characters; please "
                            "say it in shorter parts")
    try:
        return _parse_tokens(text, lex(text))
    except EitherCorrection as either:
        return corrected_readings(either, lambda tokens: _parse_tokens(text, tokens))


def corrected_readings(either: EitherCorrection,
                       parse_tokens: Callable[[list[tuple[str, str]]], list[list[Clause]]]
                       ) -> list[list[Clause]]:
    """The readings of each request a correction may mean (:class:`EitherCorrection`),
    each parsed by ``parse_tokens``, their clauses marked with which it is
    (``Clause.correction``). Raises :class:`NotUnderstood` when none parses."""
    found: list[list[Clause]] = []
    for index, variant in either.variants:
        try:
            variant_readings = parse_tokens(_lex_words(variant))
        except NotUnderstood:
            continue
        for reading in variant_readings:
            for clause in reading:
                clause.correction = Correction(index, " ".join(either.said), str(either))
        found += variant_readings
    if not found:
        raise NotUnderstood(str(either)) from None
    return found[:MAX_READINGS]


def _parse_tokens(text: str, tokens: list[tuple[str, str]]) -> list[list[Clause]]:
    """The readings of the request ``text``, lexed as ``tokens`` (see :func:`parse`)."""
    if not tokens:
        raise NotUnderstood(f"I could not read a request in {text.strip()!r}"
                            if words(text) else "There are no words in the request")
    parts = cut(tokens)
    try:
        shapes = [readings(_kinds(part)) for part in parts]
    except LarkError:
        parts = [tokens]
        try:
            shapes = [readings(_kinds(tokens), whole=True)]
        except LarkError as exc:
            after = after_preamble(tokens, lambda rest: _parse_tokens(text, rest))
            if after is not None:
                return after
            token = getattr(exc, "token", None)
            where, first = "", None
            if token is not None and str(token).isdigit():  # not the end of the input
                at = int(token)
                where = f" (lost at '{tokens[at][1]}')"
                following = tokens[at + 1] if at + 1 < len(tokens) else None
                if tokens[at][0] == "WORD" and all(kind in ("POLITE", "THANKS", ",")
                                                   for kind, _ in tokens[:at]):
                    first = _verb_said(tokens[at][1], following)
            raise NotUnderstood(f"I could not read a request in {text.strip()!r}{where}",
                                first) from None
    return [resolve_between(reading) for reading in combine(
        [[_body(fill(tree, [phrase for _, phrase in part])) for tree in trees]
         for part, trees in zip(parts, shapes, strict=True)])]


#: Words after a verb that are part of it ("turn off the oven").
_PARTICLES = frozenset({"on", "off", "up", "out", "down", "away", "over"})


def _verb_said(word: str, following: tuple[str, str] | None) -> str | None:
    """The verb a request that begins with the open word ``word`` may begin with, or None
    when no object follows it ("milk in the fridge": a noun, not a verb); with a particle
    after it, both ("turn off", or "cup on" in "cup on the table?": whether that is a
    verb is WordNet's to say)."""
    if following is not None and following[1] in _PARTICLES:
        return f"{word} {following[1]}"
    if following is None or following[0] not in ("DET", "QUANT", "NUMBER", "PRONOUN", "WORD",
                                                  "ME", "EVERYTHING"):
        return None
    return word


#: Words that make what is said a statement.
_STATED = frozenset({"is", "are", "am", "was", "were", "have", "has", "had"})


def after_preamble(tokens: list[tuple[str, str]],
                   parse_tokens: Callable[[list[tuple[str, str]]], list[list[Clause]]]
                   ) -> list[list[Clause]] | None:
    """"My hands are full, can you put the milk in the fridge": when the words before a
    comma are a statement (they say "is", "are", "have" ...) that reads as no request and
    a request begins after it (a verb or a polite word), the readings of that request (by
    ``parse_tokens``), its first clause saying what went unread; else None ("feed the cat,
    then bring me the milk" is not done in part)."""
    for k in range(1, len(tokens) - 1):
        if tokens[k][1] != "," or tokens[k + 1][0] not in VERBS:
            continue
        if not _STATED & {w for _, phrase in tokens[:k] for w in phrase.split()}:
            return None
        try:
            found = parse_tokens(tokens[k + 1:])
        except NotUnderstood:
            return None
        unread = " ".join(phrase for _, phrase in tokens[:k])
        for reading in found:
            reading[0].unread = unread
        return found
    return None


def _contraries(clauses: list[Clause]) -> list[Clause]:
    """"Which drawers are empty and which are not": a ``state_contrary`` clause asks,
    of the places the question before it named ("them"), for the other state. The two
    clauses (and those of "which drawers are open and which are closed") are marked
    ``contrasted``: each names only the places in its state."""
    for index, clause in enumerate(clauses):
        previous = clauses[index - 1] if index else None
        if clause.form in ("is_empty", "is_open") and clause.which and previous is not None \
                and previous.which and previous.form == clause.form \
                and previous.state != clause.state and clause.target is not None \
                and clause.target.pronoun == "them":
            # "which drawers are open and which are closed": the same, said in full
            previous.contrasted = clause.contrasted = True
        if clause.form != "state_contrary":
            continue
        if previous is None or previous.form not in ("is_empty", "is_open") or (
                previous.form == "is_open" and previous.state is not None
                and state_value(previous.state) is None):  # "open or closed": no other
            raise NotUnderstood(
                "'which are not' asks the other state of the question before it, and "
                + ("'open or closed' has no other" if previous is not None
                   and previous.form == "is_open" else
                   "there is none that asks whether something is empty, open or closed"))
        clause.form = previous.form
        clause.state = contrary_state(previous.form, previous.state)
        clause.target = Phrase(text="them", pronoun="them", definite=True)
        clause.which = clause.ellipsis = True
        previous.contrasted = clause.contrasted = True
    return clauses


def resolve_between(clauses: list[Clause]) -> list[Clause]:
    """What a clause takes from the one before it, once the request is parsed:
    :func:`_contraries` and :func:`_from_opened`."""
    return _from_opened(_contraries(clauses))


def _from_opened(clauses: list[Clause]) -> list[Clause]:
    """"Open the top drawer and take out the cup": the cup in that drawer. A take-out
    or pick with no place said, right after an "open", takes from what was opened
    ("open the fridge and bring me the milk" brings the milk from where it is)."""
    for previous, clause in zip(clauses, clauses[1:], strict=False):
        if previous.form != "open" or previous.target is None or clause.source is not None \
                or clause.form not in ("pick", "take_out") \
                or any(p.location is not None or p.pronoun for p in clause.objects):
            continue
        # grounded as the open's step chose it (homekb.kb.requests): "the drawer" there
        # is the nearest; grounded again here, any drawer with a fork would do
        clause.source = Phrase(text=previous.target.text, definite=True)
        clause.from_opened = True
    return clauses


def _kinds(tokens: list[tuple[str, str]]) -> tuple[str, ...]:
    return tuple(kind for kind, _ in tokens)


# ------------------------------------------------------------------- tree walking
def _child(tree: Tree, name: str) -> Tree | None:
    for child in tree.children:
        if isinstance(child, Tree) and child.data == name:
            return child
    return None


def _children(tree: Tree, name: str) -> list[Tree]:
    return [c for c in tree.children if isinstance(c, Tree) and c.data == name]


def _token(tree: Tree, kind: str) -> str | None:
    for child in tree.children:
        if isinstance(child, Token) and child.type == kind:
            return str(child)
    return None


def _words(tree: Tree | Token) -> list[str]:
    if isinstance(tree, Token):
        return [str(tree)]
    return [w for child in tree.children for w in _words(child)]


def _np(tree: Tree) -> Phrase:
    pronoun = _token(tree, "PRONOUN")
    det = _token(tree, "DET")
    nominal = _child(tree, "nominal")
    if pronoun is not None or (det is not None and nominal is None):
        said = pronoun or det or ""
        return Phrase(text=said, pronoun=said, definite=True)
    number = _token(tree, "NUMBER")
    nouns = _words(nominal)
    # "the nearest cup" is any cup, the nearest: what "a cup" means
    nearest = f"{det} {nouns[0]}" if det and len(nouns) > 1 and nouns[0] in NEAREST else None
    if nearest:
        det, nouns = None, nouns[1:]
    parts = [det] if det else []
    if number:
        parts.append(number)
    parts += nouns
    pp = _child(tree, "pp")
    odd = False
    head_text = relation = None
    if pp is not None:
        said = _token(pp, "REL") or _token(pp, "RANK") or ""
        odd = said in DIRECTIONS
        # (not of a place it is not at: "the cups not on the table and the counter")
        relation = None if _token(pp, "NOT_AT") else _token(pp, "REL") or _token(pp, "OF_PLACE")
        head_text = " ".join(parts)
        parts += [w for w in _words(pp) if w not in LEXICON["THAT_BE"]]
    phrase = Phrase(text=" ".join(parts), definite=det is not None,
                    number=int(number) if number else None, odd=odd, head_text=head_text,
                    place_relation=relation)
    if nearest:
        phrase.quant, phrase.article = "any", nearest
    return phrase


def _item(tree: Tree) -> Phrase:
    location = _child(tree, "location")
    everything = _token(tree, "EVERYTHING")
    if tree.data == "what_there":
        everything = "everything"  # "(except) what is on the table": all that is there
    if everything is not None:
        phrase = Phrase(text=everything, everything=True, quant="all")
        source = _child(tree, "source")
        if location is not None:
            phrase.location = _location(location)
        elif source is not None:
            phrase.location = ("from", _place(source))
        return phrase
    phrase = _np(_child(tree, "np"))
    said = _token(tree, "QUANT")
    if said is not None:
        if "random" in said:
            phrase.quant = "random"
        elif said in COUNTS:
            phrase.quant, phrase.number = "number", COUNTS[said]
        elif said in UNIVERSAL:
            phrase.quant = "all"
        else:
            phrase.quant = "any"
        if said not in ("a", "an"):
            phrase.text = f"{said} {phrase.text}"
        else:
            phrase.article = said
    elif phrase.number is not None:
        phrase.quant = "number"
    return phrase


def _target(tree: Tree) -> Phrase:
    """Where to: a noun phrase, with "a" / "any" saying that any of them will do."""
    phrase = _np(_child(tree, "np"))
    said = _token(tree, "QUANT")
    if said is not None:
        phrase.definite = False
        if said in ("a", "an"):
            phrase.article = said
        else:
            phrase.text = f"{said} {phrase.text}"
    return phrase


def _location(tree: Tree) -> tuple[str, Phrase]:
    """Where a thing is: the relation and the place."""
    return RELATIONS[_token(tree, "REL") or "in"], _place(tree)


def _place(tree: Tree) -> Phrase:
    """The place of a location or a source; with a quantifier ("in a cupboard", "from
    any drawer", "on all the tables") any of them."""
    place = _np(_child(tree, "np"))
    said = _token(tree, "QUANT")
    if said is not None:
        place.definite, place.quant = False, "any"
        place.text = f"{said} {place.text}"
    return place


def _share_place(phrases: list[Phrase], items: list[Tree]) -> None:
    """"Is there milk and cheese in the fridge": the place said after the last noun is
    said of each one before it that has none of its own."""
    def place_of(item: Tree) -> Tree | None:
        np = item if item.data == "np" else _child(item, "np")
        pp = None if np is None else _child(np, "pp")
        return pp if pp is not None and _token(pp, "REL") is not None else None

    last = place_of(items[-1]) if items else None
    if last is None:
        return
    place_words = [w for w in _words(last) if w not in LEXICON["THAT_BE"]]
    for phrase, item in zip(phrases[:-1], items[:-1], strict=True):
        if not phrase.everything and not phrase.pronoun and place_of(item) is None:
            phrase.text = " ".join([phrase.text, *place_words])


def _objects(tree: Tree | None) -> tuple[list[Phrase], list[Phrase]]:
    if tree is None:
        return [], []
    items = [_item(t) for t in _children(tree, "item")]
    return items, _except(_child(tree, "except"))


def _except(tree: Tree | None) -> list[Phrase]:
    return [] if tree is None else [_item(t) for t in tree.children
                                    if isinstance(t, Tree) and t.data in ("item", "what_there")]


_INTENTS = {"bring": "bring", "pick": "bring", "find": "find", "put": "put",
            "put_away": "put-away", "clear": "put-away", "empty": "put-away", "tidy": "tidy",
            "dispose": "dispose", "count": "count", "weigh": "weigh", "contents": "query",
            "exists": "query", "check": "query", "is_empty": "query", "is_open": "query",
            "quality": "query",
            "robot_place": "query", "state_contrary": "query", "out_of_place": "query",
            "belongs_check": "query", "belongs_in": "query",
            "belongs_where": "query", "which_ranked": "query", "identify": "query",
            "compare": "query", "choice": "query",
            "put_back": "put",
            "unwanted": "bring", "untouched": "put", "put_down": "put", "load": "put",
            "help": "none", "setting": "put", "open_close": "none"}


def contrary_state(form: str, state: str | None) -> str | None:
    """The state a question with "not" asks about: for ``form`` is_empty "not empty"
    (None: empty) and "not full" (FULL: full) turned round, else the other of open and
    closed."""
    if form == "is_empty":
        return {NOT_EMPTY: None, FULL: NOT_FULL, NOT_FULL: FULL}.get(state or "", NOT_EMPTY)
    if state in POWER_STATES:
        return "off" if POWER_STATES[state] else "on"
    return "closed" if OPEN_STATES[state or "open"] else "open"


def _clause(tree: Tree) -> Clause:
    negated = tree.data == "negated"
    if negated:
        tree = next(c for c in tree.children if isinstance(c, Tree))
    kind = str(tree.data)
    clause = Clause(intent=_INTENTS[kind], negated=negated)
    clause.objects, excepted = _objects(_child(tree, "objects"))
    holder_of_objects = _child(tree, "objects")
    clause.either = holder_of_objects is not None and _token(holder_of_objects, "OR") is not None
    if clause.either and clause.objects[0].says_none():
        # "is there no milk or cheese": neither of them, not a choice
        clause.either = False
        for phrase in clause.objects[1:]:
            if phrase.text.split()[:1] != ["no"]:
                phrase.text = "no " + phrase.text
    if kind == "exists" and holder_of_objects is not None:
        _share_place(clause.objects, _children(holder_of_objects, "item"))
    clause.excepted = excepted + _except(_child(tree, "except"))
    for holder_of_except in (_child(tree, "objects"), tree):
        said_except = None if holder_of_except is None else _child(holder_of_except, "except")
        if said_except is not None:
            clause.except_words = _token(said_except, "EXCEPT")
    holder = _child(tree, "relation_target") or tree
    said = _token(holder, "REL")
    if said is not None:
        clause.relation, clause.relation_words = RELATIONS[said], said
    target = _child(holder, "target")
    if target is not None:
        clause.target = _target(target)
    source = _child(tree, "source")
    if source is not None:
        clause.source = _place(source)
    area = _child(tree, "area")
    if area is not None:
        clause.area = _np(_child(area, "np"))
    location = _child(tree, "location")
    if location is not None and kind == "count" and _token(tree, "NOT") is not None:
        # "how many cups are not in the dishwasher": the cups not in it
        said = [w for w in _words(location) if w not in LEXICON["THAT_BE"]]
        for phrase in clause.objects:
            phrase.text = " ".join([phrase.text, "not", *said])
    elif location is not None:
        where = _location(location)
        for phrase in clause.objects:
            phrase.location = where
    if kind == "put" and _token(tree, "LEAVE") is not None:
        clause.form = "leave"  # "leave the cup on the counter": the one there, if one is
    if kind in ("clear", "empty"):
        # what is in or on it ("on" the dishwasher is on top of it only)
        clause.objects = [Phrase(text="everything", everything=True, quant="all",
                                 location=("from", _np(_child(tree, "np"))))]
        clause.form = "empty" if kind == "empty" else None
    elif kind in ("contents", "check", "is_empty", "is_open"):
        clause.form = kind
        target = _child(tree, "np")
        # "... and which are closed": of those named before, as "which of them"
        clause.target = (_np(target) if target is not None
                         else Phrase(text="them", pronoun="them", definite=True))
        said = _token(tree, "QUANT")  # "are any drawers open", "are all the drawers shut"
        if said is not None:
            clause.target.quant = "all" if said in UNIVERSAL else "any"
        state = _token(tree, "OPEN_STATE")
        if state is not None:
            clause.state = state
        if _token(tree, "EMPTY") == FULL:
            clause.state = FULL
        if _token(tree, "NOT") is not None:
            # "is the milk not in the fridge?": the check turned round (NOT_THERE)
            clause.state = NOT_THERE if kind == "check" else contrary_state(kind, clause.state)
        clause.which = _token(tree, "WHICH") is not None
        for said in _children(tree, "or_place"):
            rel = _token(said, "REL")
            clause.or_places.append((RELATIONS[rel] if rel else clause.relation or "in",
                                     _np(_child(said, "np"))))
    elif kind == "belongs_where" and _token(tree, "DO") == "did" \
            and _token(tree, "BELONG") == "go":
        clause.intent = "find"  # "where did the butter go": where it went, not belongs
    elif kind == "dispose" and _token(tree, "PUT") is not None:
        clause.form = "take_out"  # "take out the trash"; "take out the cup" is a pick
    elif kind == "which_ranked":
        # "which cup is closest to the sofa": the one meant, and where it is
        clause.form = kind
        said, landmark = (_np(np) for np in tree.children if isinstance(np, Tree))
        rank = _token(tree, "RANK") or ""
        # said as "the two cups closest to the sofa", so that the number stays the count
        # (a phrase's leading number is its quantity, cut before grounding)
        meant = said.text if said.definite else f"the {said.text}"
        clause.objects = [Phrase(text=f"{meant} {rank} {landmark.text}", definite=True,
                                 number=said.number)]
        clause.relation, clause.relation_words = RANK_PHRASES[rank], rank
        clause.target = landmark
    elif kind == "choice":
        # "which cup is bigger, the one on the table or the one in the cupboard": the
        # things named ("one" said as the noun asked of), and what they are measured by
        clause.form = kind
        clause.which = _token(tree, "THAN") is None  # "is the cup bigger than ...": yes or no
        nps = [c for c in tree.children if isinstance(c, Tree) and c.data == "np"]
        asked = nps[0] if nps and tree.children.index(nps[0]) == 1 else None
        clause.objects = [_item(t) for t in _children(tree, "item")]
        if asked is not None:
            noun = _np(asked).text.split()[-1]
            for phrase in clause.objects:
                phrase.text = " ".join(noun if w == "one" else w for w in phrase.text.split())
        rank = _token(tree, "RANK")
        if rank is not None:
            clause.relation, clause.relation_words = RANK_PHRASES[rank], rank
            clause.target = _np(nps[-1])
        else:
            clause.state = CHOICE_MEASURES[_token(tree, "MEASURE") or ""]
    elif kind in ("robot_place", "belongs_where", "state_contrary"):
        clause.form = kind
    elif kind == "compare":
        clause.form, clause.state = kind, COMPARATIVES[_token(tree, "COMPARE") or "more"]
        clause.which = _token(tree, "HOW_MANY") is not None  # "how many more": by how many
        nps = _children(tree, "np")
        clause.objects = [_np(np) for np in nps]
        _share_place(clause.objects, nps)
        location = _child(tree, "location")
        if location is not None:  # "... than plates in the kitchen", said of both
            for phrase in clause.objects:
                phrase.location = _location(location)
    elif kind == "identify":
        clause.form = kind
        clause.objects = [_np(_child(tree, "np"))]
    elif kind in ("belongs_check", "belongs_in"):
        clause.form = kind
        clause.relation = RELATIONS[_token(tree, "REL") or "in"]
        clause.relation_words = _token(tree, "REL")
        clause.target = _np(_child(tree, "np"))
    elif kind == "out_of_place":
        clause.form = kind
        clause.state = "misplaced" if _token(tree, "MISPLACED") is not None else "in place"
        clause.which = _token(tree, "WHICH") is not None or _token(tree, "WHAT") is not None
        if _token(tree, "HOW_MANY") is not None:  # "how many cups are out of place": count
            clause.intent, clause.which = "count", True
        if not clause.objects:  # "what is out of place (in the kitchen)?": of everything
            where = _child(tree, "location")
            clause.objects = [Phrase(text="everything", everything=True, quant="all",
                                     location=None if where is None else _location(where))]
    elif kind == "quality":
        clause.form, clause.state = kind, _token(tree, "QUALITY")
    elif kind == "load":
        clause.form = "load"
        clause.relation, clause.relation_words = "in", "in"
        clause.target = _np(_child(tree, "np"))
    elif kind == "put_down":
        clause.form = "down"
    elif kind == "setting" and clause.objects:
        # "set the table with the plates": those, on it
        clause.relation, clause.relation_words = "on", "on"
        clause.target = _np(_child(tree, "np"))
    elif kind == "setting":
        clause.form = "setting"
        clause.relation, clause.relation_words = "on", "on"
        clause.target = _np(_child(tree, "np"))
        people, said = _people(tree)
        clause.objects = [Phrase(text="place setting" + (f" for {said}" if said else ""),
                                 quant="number", number=people)]
    elif kind == "open_close":
        clause.form = "open" if str(_token(tree, "OPEN")).startswith("open") else "close"
        clause.target = _np(_child(tree, "np"))
    elif kind == "help":
        clause.form = "thanks" if _token(tree, "THANKS") is not None else \
            "cancel" if _token(tree, "CANCEL") is not None else "help"
    elif kind == "exists":
        clause.form = "exists"
        clause.which = _token(tree, "WHICH") is not None
        if _token(tree, "NOT") is not None:
            clause.state = NOT_THERE  # "are there cups not in the cupboard"
    if kind == "put_back":
        clause.form = "found_at"
    if kind == "put_away" and _token(tree, "BACK") is not None:
        clause.form = "back"
    if kind == "pick":
        clause.form = "pick"
    if kind == "bring" and _token(tree, "BRING") is not None and _token(tree, "ME") is None \
            and _token(tree, "HERE") is None:
        clause.form = "fetch"  # "grab the milk (and put it away)": not said to be for me
    if kind == "untouched" and _token(tree, "PUT") is None:
        clause.form = "touch"  # "don't move the milk" keeps its verb
    clause.wanted = kind == "bring" and _token(tree, "WANT") is not None
    if kind == "count" and _token(tree, "HOW_MUCH") is not None:
        clause.form = "amount"
    need = _token(tree, "NEED")
    if need is not None:
        clause.objects = [Phrase(text=NEEDS[need.split()[-1]], quant="any")]
    return clause


def _people(tree: Tree) -> tuple[int | None, str]:
    """How many "set the table for ..." sets it for (one unless it says a number; None
    when what it says is no number) and the words said after "for"."""
    groups: list[list[str]] = []  # the words of each "for ..." ("for dinner for two")
    for token in tree.children:
        if isinstance(token, Token) and token.type == "FOR":
            groups.append([])
        elif isinstance(token, Token) and token.type in ("NUMBER", "WORD") and groups:
            groups[-1].append(str(token))
    said = " ".join(w for group in groups for w in group)
    firsts = [group[0] for group in groups if group]
    if not firsts:
        return 1, ""
    number = next((int(w) for w in firsts if w.isdigit()), None)
    if number is not None:
        return number, said
    unknown = next((g for g in groups if g and g[0] not in _SETTING_FOR), None)
    if unknown is not None:
        return None, " ".join(unknown)  # the words it cannot count: "kids"
    return _SETTING_FOR[firsts[0]], said


def _body(tree: Tree) -> list[Clause]:
    clauses: list[Clause] = []
    for child in tree.children:
        if not isinstance(child, Tree):
            continue
        if child.data == "gap":
            previous = clauses[-1]
            objects, excepted = _objects(_child(child, "objects"))
            said = _token(child, "REL") or "in"
            clauses.append(Clause(intent=previous.intent, objects=objects, excepted=excepted,
                                  relation=RELATIONS[said], relation_words=said,
                                  target=_target(_child(child, "target")),
                                  negated=previous.negated, form=previous.form,
                                  ellipsis=True))
        elif child.data == "ellipsis" and clauses[-1].intent == "tidy" and \
                clauses[-1].area is not None:
            # "tidy the kitchen and then the living room": the next area, not objects
            previous = clauses[-1]
            objects, excepted = _objects(_child(child, "objects"))
            clauses.append(Clause(intent="tidy", excepted=excepted, area=objects[0],
                                  negated=previous.negated, ellipsis=True))
        elif child.data == "ellipsis" and clauses[-1].form == "empty":
            # "empty the dishwasher and then the fridge": the next one to empty
            previous = clauses[-1]
            objects, excepted = _objects(_child(child, "objects"))
            clauses.append(Clause(intent=previous.intent, excepted=excepted, form="empty",
                                  objects=[Phrase(text="everything", everything=True,
                                                  quant="all", location=("from", objects[0]))],
                                  negated=previous.negated, ellipsis=True))
        elif child.data == "ellipsis":
            objects, excepted = _objects(_child(child, "objects") or child)
            previous = clauses[-1]
            source = _child(child, "source")  # "... and then the book from the sofa"
            clauses.append(Clause(intent=previous.intent, objects=objects, excepted=excepted,
                                  relation=previous.relation,
                                  relation_words=previous.relation_words,
                                  target=previous.target, negated=previous.negated,
                                  form=previous.form, ellipsis=True,
                                  source=None if source is None else _place(source)))
        else:
            clauses.append(_clause(child))
    return clauses


__all__ = ["FULL", "NOT_FULL", "NOT_THERE", "Clause", "LEXICON", "MAX_READINGS", "NotUnderstood",
           "Phrase",
           "RELATIONS", "RELATION_WORDS", "forget_parses", "lex", "parse", "resolve_between",
           "words"]
