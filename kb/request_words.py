"""Wording of homekb ask's answers: plurals, lists, names of things and where they are,
and the small word surgery on noun phrases ("all the cups" -> "cups" -> "cup")."""

from __future__ import annotations

from collections.abc import Sequence

from rdflib import RDFS, URIRef

from homekb.kb.computables import IN, ON
from homekb.kb.grounding import Lexicon
from homekb.kb.namespaces import HOMEKB, local_name
from homekb.kb.store import KnowledgeBase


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


def join_words(items: Sequence[str], word: str = "and") -> str:
    """'a, b and c'."""
    items = list(items)
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + f" {word} " + items[-1]


class Wording:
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
        from homekb.kb.verify import wholes

        whole = wholes(self.kb, obj)
        if whole:  # a door, a handle: where its furniture is
            return f"part of {self.name(whole[0])}"
        return "somewhere the map does not say"

    def where_each(self, things: Sequence[URIRef]) -> str:
        """Where each thing is, those in one place together: 'Cup94 and Cup95 are in the
        wall cupboard (Cupboard90); Cup81 is on the counter (CounterTop80)'."""
        by_place: dict[str, list[str]] = {}
        for thing in things:
            by_place.setdefault(self.place(thing), []).append(local_name(str(thing)))
        return "; ".join(f"{join_words(names)} {'are' if len(names) > 1 else 'is'} {place}"
                         for place, names in by_place.items())


#: Nouns that name a collection ("take out the trash", "put the cutlery away"): all of
#: what they name is meant, as with a plural.
COLLECTIVE = frozenset("""trash garbage rubbish waste litter recycling junk clutter laundry
cutlery silverware crockery tableware dishware groceries""".split())

#: Quantifiers a phrase may start with, longest first where one starts another.
QUANTITY = ("all of", "both of", "one of", "any of", "some of", "a couple of", "a few", "all",
            "every", "each", "both", "any", "some", "several", "a random", "random", "another",
            "no")
#: Words that start the place a noun phrase states ("cups on the table").
PLACE_WORDS = frozenset("""in into inside on onto under underneath below beneath above over
behind beside next near by at from of with left right front closest nearest farthest
furthest""".split())


#: Words for a side or part of a place, not a place ("put the cup on the left").
SIDE_ONLY = frozenset("""left right top bottom front back middle side centre center corner
edge end far""".split())


def without_quantity(text: str) -> str:
    """The phrase without its quantifier or number: 'all the cups' -> 'the cups',
    '3 cups' -> 'cups'."""
    for q in QUANTITY:
        if text == q or text.startswith(q + " "):
            return text[len(q):].strip()
    first, _, rest = text.partition(" ")
    return rest if first.isdigit() and rest else text


def strip_det(text: str) -> str:
    """The phrase without its determiners: 'the cups' -> 'cups'."""
    words = text.split()
    while words and (words[0] in ("the", "my", "your", "our", "his", "her", "their", "its",
                                  "these", "those", "this", "that", "a", "an")
                     or words[0].isdigit() and len(words) > 1):
        words = words[1:]
    return " ".join(words)


#: The possessives a reply turns round ("where is my cup" -> "your cup").
_SPOKEN_BACK = {"my": "your", "our": "your", "your": "my", "mine": "yours", "yours": "mine"}


def spoken_back(text: str) -> str:
    """Words of the person's repeated in a reply: 'my books' -> 'your books'."""
    return " ".join(_SPOKEN_BACK.get(w, w) for w in text.split(" "))


def head_noun(text: str) -> str:
    """The noun a phrase is about, without what it says of the place: 'all the cups on
    the table' -> 'cups', 'the books not on the shelf' -> 'books'."""
    words = strip_det(without_quantity(text)).split()
    return " ".join(words[:place_cut(words)]) or text


def place_cut(words: Sequence[str]) -> int:
    """Where the place said in a phrase's words begins (after the first word): at a
    place word, or at the "not" before one ("cups not on the table"); the length when
    it says none."""
    return next((k for k, w in enumerate(words) if k > 0 and (w in PLACE_WORDS or (
        w == "not" and k + 1 < len(words) and words[k + 1] in PLACE_WORDS))), len(words))


def article(phrase: str) -> str:
    """The phrase with 'a' or 'an': 'tennis ball' -> 'a tennis ball'."""
    words = strip_det(without_quantity(phrase))
    return f"{'an' if words[:1] in tuple('aeiou') else 'a'} {words}" if words else phrase


def capital(text: str) -> str:
    """The text with its first letter in upper case, unless it starts with a name of the
    map ('milk1', 'cowsMilk'): a word with a digit or an inner capital is a name, and a
    name keeps its spelling."""
    first = text.split(" ", 1)[0]
    if any(c.isdigit() for c in first) or any(c.isupper() for c in first[1:]):
        return text
    return text[:1].upper() + text[1:]


def singular(lexicon: Lexicon, noun: str) -> str:
    """A noun (its last word) in the singular, by the lexicon's lemmas."""
    head, _, last = noun.rpartition(" ")
    return f"{head} {lexicon.lemma(last)}".strip()
