"""Open-vocabulary grounding: English noun phrases to ontology classes and map individuals.

:func:`ground` turns a phrase ("the coffee mug", "knives", "a golf ball", "frisbee")
into ranked ontology classes, each with a confidence in (0, 1] and the reason it was
chosen; :func:`ground_individual` turns a phrase that names a thing in the map ("the
red cup", "the top drawer left of the sink", "the cup in the dishwasher") into ranked
individuals. A parser calls them with the noun phrases it found; nothing here builds
a query from the text.

Where the words come from, best first:

1. the ontology's names: ``rdfs:label`` (confidence 1.0), ``skos:altLabel`` (0.95)
   and, for classes without labels, the class's local name split into words (0.9);
   several classes sharing a name each keep their own entry;
2. plurals and other inflections, through WordNet's exception list and detachment
   rules (``knives`` -> ``knife``; x0.95), or simple English rules without WordNet;
3. compound nouns: English compounds put the head last, so the longest final run of
   words that the ontology names is the head ("water bottle", "golf ball" -> "ball");
   each extra noun in front costs x0.85, each adjective of colour, size, state or
   position ("red", "top", "empty") x0.98. A multi-word name that matches whole also
   lists its head noun's classes, lower (x0.75), as alternatives. "A cup of tea" is
   tea (the cup x0.7), "a drink of water" water; "soap bar" is read as "bar of soap"
   and "key chain" as "keychain" (x0.95) when only those are names;
4. WordNet (:mod:`homekb.kb.wordnet`), for words the ontology lacks: the word's
   noun senses for physical things (artifacts, food, objects, plants, substances),
   their synonyms (x0.85) and hypernyms, d steps up (x0.85 * 0.8^d), sense k of the
   word weighted 1 / (1 + k/2); very general synsets ("artifact", "device",
   "container", ...) are skipped, since every household thing is one;
5. when nothing names the head, a noun in front of it that the ontology knows gives
   an *associated* class, not a kind (a "toothbrush holder" goes with toothbrushes;
   x0.35), and a close spelling a weak guess (at most 0.45).

Readings under 0.4 of the best one's confidence are dropped. A phrase nothing matches
gets an empty list (:func:`analyse` says why in its ``note``); :func:`ground_or_fail`
turns that into an :class:`UnknownTermError` with the closest names. Nothing is ever
returned without its reason.

>>> from homekb.kb.store import KnowledgeBase
>>> kb = KnowledgeBase()
>>> best = ground(kb, "the coffee mugs")[0]
>>> best.cls.split("#")[1], best.confidence
('DrinkingMug', 0.902)
"""

from __future__ import annotations

import difflib
import math
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from typing import NamedTuple

import numpy as np
from rdflib import OWL, RDF, RDFS, Graph, Literal, URIRef
from rdflib.namespace import SKOS
from rdflib.term import Node

from homekb.kb.colours import COLOURS, colour_of, nearest_colour
from homekb.kb.errors import InputError, UnknownTermError
from homekb.kb.extremes import (
    MASS_WORDS,
    NOT_MEANT,
    ORDINAL_WORDS,
    POSITION_WORDS,
    RANK_PHRASES,
    SIZE_WORDS,
    apply_distance,
    apply_extremes,
)
from homekb.kb.namespaces import HOMEKB, KNOWROB, local_name, short
from homekb.kb.store import KnowledgeBase
from homekb.kb.wordnet import WordNet, default_wordnet

# ----------------------------------------------------------------- confidences
LABEL, ALT_LABEL, LOCAL_NAME = 1.0, 0.95, 0.9
INFLECTED = 0.95
#: An individual of the kind a phrase names, when another is labelled with the phrase
#: (below :data:`homekb.kb.request_types.TIE`: "the cupboard" is the one so labelled).
UNLABELLED = 0.9
MODIFIER_NOUN, MODIFIER_ADJECTIVE = 0.85, 0.98
HEAD_OF_NAME = 0.75
WORDNET_SYNONYM, WORDNET_STEP = 0.85, 0.8
ASSOCIATED = 0.35
SPELLING = 0.45
OTHER_SENSE = 0.5
#: A WordNet reading weaker than this also asks what the nouns in front name.
WEAK = 0.4
#: Readings under this share of the best one's confidence are dropped.
RELATIVE_CUTOFF = 0.4

#: Roots for the ``within`` argument of :func:`ground`.
OBJECTS = (HOMEKB.EverydayObject,)
FURNITURE = (HOMEKB.Furnishing,)
ROOMS = (KNOWROB.RoomInAConstruction,)

DETERMINERS = frozenset("""a an the my your our his her their its this that these those some
any all every each another me us them one please""".split())
ATTRIBUTES = frozenset([*"""red green blue yellow black white grey gray brown pink purple violet
silver golden beige turquoise big small large little tiny huge tall short long wide narrow
empty full clean dirty open closed opened new old wet dry broken used hot cold warm fresh
top bottom upper lower middle left right front back leftmost rightmost topmost highest
lowest nearest closest farthest furthest far near first second third last other
favourite favorite""".split(), *SIZE_WORDS, *POSITION_WORDS, *ORDINAL_WORDS, *MASS_WORDS])


#: Words WordNet knows only as adjectives that say how many or how much, which of those
#: said before, where, or what was done with it ("all", "several", "very", "a different
#: cup", "the cup on the table", "the milk kept in the fridge"), not what one is like.
NOT_ATTRIBUTES = frozenset("""all every each both any some several many most such only
another random certain less neither whatever very just pretty remaining additional
different lone about after ahead alone apart away next on off under together nearer
farther kept placed done finished moving supposed turned misplaced left""".split())


def one_slip(said: str, name: str) -> bool:
    """Whether ``said`` is ``name`` with one typing slip: a letter left out, added or
    changed, or two neighbours swapped."""
    if said == name:
        return False
    if len(said) == len(name):
        differ = [i for i, (a, b) in enumerate(zip(said, name, strict=True)) if a != b]
        return len(differ) == 1 or (len(differ) == 2 and differ[1] == differ[0] + 1
                                    and said[differ[0]] == name[differ[1]]
                                    and said[differ[1]] == name[differ[0]])
    short, long_ = sorted((said, name), key=len)
    if len(long_) - len(short) != 1:
        return False
    i = next((k for k, (a, b) in enumerate(zip(short, long_, strict=False)) if a != b),
             len(short))
    return short[i:] == long_[i + 1:]


@lru_cache(maxsize=4096)
def is_attribute(word: str) -> bool:
    """Whether ``word`` says what a thing is like rather than what it is: a word of
    :data:`ATTRIBUTES`, or one WordNet knows only as an adjective ("dusty", "heaviest",
    "sticky"), which names no kind (not one of :data:`NOT_ATTRIBUTES`)."""
    if word in ATTRIBUTES:
        return True
    if word in NOT_ATTRIBUTES:
        return False
    wordnet = default_wordnet()
    return wordnet is not None and wordnet.is_adjective_only(word)


def without_attributes(noun: str) -> str:
    """A noun without its attribute words, the kind its candidates are all of ("the dirty
    cup" among 7 cups names 7 cups, "the first drawer" 4 drawers, "the dusty cup" 7)."""
    return " ".join(w for w in noun.split() if not is_attribute(w)) or noun


#: Words before "of" that measure or hold what follows ("a cup of tea" is tea).
MEASURES = frozenset("""cup mug glass bottle can tin box bag pack packet jar bowl plate piece pouch
slice carton pair set bunch loaf bar tube roll sheet stack pile handful bit kind sort type
deck drink sip serving portion""".split())
#: Words before "of" that say how many of what follows ("one of the cups").
QUANTITIES = frozenset("""one ones few several both each none most rest couple lot lots
number many much half""".split())
#: WordNet synsets too general to name a class by ("every household thing is an artifact").
GENERIC_SYNSETS = frozenset("""entity physical_entity abstraction object whole artifact
instrumentality matter thing unit part device container covering structure equipment
material commodity article substance implement living_thing organism causal_agent
merchandise consumer_goods durables""".split())

# Relations a phrase may state about its landmark, longest first.
RELATION_WORDS: tuple[tuple[tuple[str, ...], str], ...] = (
    (("to", "the", "left", "of"), "left"), (("on", "the", "left", "of"), "left"),
    (("to", "the", "right", "of"), "right"), (("on", "the", "right", "of"), "right"),
    (("in", "front", "of"), "front"), (("on", "top", "of"), "on"), (("next", "to"), "side"),
    (("close", "to"), "near"), (("inside", "of"), "in"), (("left", "of"), "left"),
    (("right", "of"), "right"), (("inside",), "in"), (("in",), "in"), (("into",), "in"),
    (("on",), "on"), (("onto",), "on"), (("under",), "below"), (("underneath",), "below"),
    (("below",), "below"), (("beneath",), "below"), (("above",), "above"),
    (("over",), "above"), (("behind",), "behind"), (("beside",), "side"),
    (("by",), "side"), (("near",), "near"), (("at",), "near"),
    # "the cheese from the fridge" (a request's source, said of the thing): in or on it
    (("from",), "from"),
)
#: "Closest to", "farthest from" ...: which of them, by distance; these bind loosest ("the
#: cup in the wall cupboard closest to the fridge" is, of the cups in the wall cupboard,
#: the one closest to the fridge).
RANK_WORDS = tuple((tuple(said.split()), relation) for said, relation in RANK_PHRASES.items())


class Grounding(NamedTuple):
    """One reading of a phrase: a class, how sure, and why."""

    cls: URIRef
    confidence: float
    reason: str


class IndividualCandidate(NamedTuple):
    """One map individual a phrase may mean."""

    iri: URIRef
    confidence: float
    reason: str
    cls: URIRef | None


@dataclass
class Analysis:
    """What :func:`analyse` found in a phrase."""

    text: str
    words: list[str]
    head: list[str] = field(default_factory=list)
    modifiers: list[str] = field(default_factory=list)
    attributes: list[str] = field(default_factory=list)
    relation: str | None = None
    landmark: str | None = None
    groundings: list[Grounding] = field(default_factory=list)
    note: str = ""

    def to_dict(self) -> dict:
        """JSON-ready form."""
        return {"text": self.text, "head": " ".join(self.head), "modifiers": self.modifiers,
                "attributes": self.attributes, "relation": self.relation,
                "landmark": self.landmark, "note": self.note,
                "classes": [{"class": str(g.cls), "confidence": g.confidence,
                             "reason": g.reason} for g in self.groundings]}


# ------------------------------------------------------------------- words
#: What :func:`words_of` splits words at (and drops).
_NOT_WORD = re.compile(r"[^a-z0-9]+")


def words_of(text: str) -> list[str]:
    """Lower-case word tokens of ``text`` (possessive 's dropped, _ and - split words)."""
    text = text.lower().replace("\u2019", "'")
    text = re.sub(r"'s\b", "", text)
    return re.findall(r"[a-z0-9]+", text.replace("'", ""))


def _rule_singular(word: str) -> str:
    if len(word) <= 3 or word.endswith(("ss", "us", "is")):
        return word
    for suffix, ending in (("ies", "y"), ("ves", "fe"), ("ches", "ch"), ("shes", "sh"),
                           ("xes", "x"), ("ses", "s"), ("men", "man"), ("s", "")):
        if word.endswith(suffix):
            return word[: len(word) - len(suffix)] + ending
    return word


class Lexicon:
    """The ontology's names of its classes, indexed by their words and their lemmas."""

    def __init__(self, kb: KnowledgeBase, wordnet: WordNet | None) -> None:
        self.wordnet = wordnet
        self._lemma_cache: dict[str, str] = {}
        graph = kb.ontology
        self.parents: dict[URIRef, set[URIRef]] = {}
        self.children: dict[URIRef, set[URIRef]] = {}
        for sub, sup in graph.subject_objects(RDFS.subClassOf):
            if isinstance(sub, URIRef) and isinstance(sup, URIRef):
                self.parents.setdefault(sub, set()).add(sup)
                self.children.setdefault(sup, set()).add(sub)
        classes = {c for c in graph.subjects(RDF.type, OWL.Class) if isinstance(c, URIRef)}
        classes |= set(self.parents) | {c for c in graph.subjects(RDF.type, RDFS.Class)
                                        if isinstance(c, URIRef)}
        self.classes = classes
        self.names: dict[URIRef, str] = {}
        self.surface: dict[str, list[tuple[URIRef, float, str, str]]] = {}
        self.lemmatized: dict[str, list[tuple[URIRef, float, str, str]]] = {}
        for cls in sorted(classes, key=str):
            labels = [str(x) for x in graph.objects(cls, RDFS.label) if isinstance(x, Literal)]
            alts = [str(x) for x in graph.objects(cls, SKOS.altLabel) if isinstance(x, Literal)]
            self.names[cls] = labels[0] if labels else _split_name(local_name(str(cls)))
            entries = [(text, LABEL, "label") for text in labels]
            entries += [(text, ALT_LABEL, "other name") for text in alts]
            if not labels:
                entries.append((_split_name(local_name(str(cls))), LOCAL_NAME, "name"))
            for text, weight, kind in entries:
                tokens = words_of(text.split("(")[0])
                if not tokens:
                    continue
                entry = (cls, weight, kind, text)
                self._add(self.surface, " ".join(tokens), entry)
                self._add(self.lemmatized, self.lemma_key(tokens), entry)
        self.keys = sorted(self.surface)
        self.class_keys: dict[URIRef, list[str]] = {}
        for key, bucket in self.surface.items():
            for cls, *_ in bucket:
                self.class_keys.setdefault(cls, []).append(key)
        self._spellings: dict[tuple[str, int, float], list[str]] = {}
        self._anchors: dict[int, list[tuple[URIRef, float, str, str]]] | None = None
        self._descendants: dict[tuple[URIRef, ...], frozenset[URIRef]] = {}
        self._ancestors: dict[URIRef, frozenset[URIRef]] = {}
        self._ancestor_distances: dict[URIRef, dict[URIRef, int]] = {}

    def close_spellings(self, text: str, n: int = 3, cutoff: float = 0.8) -> list[str]:
        """The names spelled most like ``text``, best first: those one typing slip away
        (of four letters or more: "mlik" and "milj" are milk, which difflib's ratio puts at
        only 0.75), then by difflib's ratio, at least ``cutoff``; kept per text until
        :meth:`forget_spellings`."""
        key = (text, n, cutoff)
        if key not in self._spellings:
            slipped = sorted(k for k in self.keys if abs(len(k) - len(text)) <= 1
                             and one_slip(text, k)) if len(text) >= 4 else []
            # a name this much shorter or longer cannot reach the cutoff (difflib's
            # real_quick_ratio bound), so the slow comparison skips it
            low = len(text) * cutoff / (2 - cutoff) - 1e-9
            high = len(text) * (2 - cutoff) / cutoff + 1e-9 if cutoff > 0 else math.inf
            near = [k for k in self.keys if low <= len(k) <= high]
            close = difflib.get_close_matches(text, near, n=n, cutoff=cutoff)
            self._spellings[key] = list(dict.fromkeys([*slipped, *close]))[:n]
        return self._spellings[key]

    def forget_spellings(self) -> None:
        """Forget the close spellings found so far (the benchmark times them afresh)."""
        self._spellings.clear()

    @staticmethod
    def _add(index: dict, key: str, entry: tuple) -> None:
        bucket = index.setdefault(key, [])
        if entry not in bucket:
            bucket.append(entry)

    def lemma(self, word: str) -> str:
        """The singular (base) form of a noun, WordNet's when it is installed."""
        cached = self._lemma_cache.get(word)
        if cached is not None:
            return cached
        result = word
        if self.wordnet is not None:
            forms = self.wordnet.base_forms(word)
            others = [f for f in forms if f != word]
            if others and (word not in forms or word.endswith("s")):
                result = others[0]
            elif not forms:
                result = _rule_singular(word)
        else:
            result = _rule_singular(word)
        self._lemma_cache[word] = result
        return result

    def lemma_key(self, tokens: Sequence[str]) -> str:
        """The words of a name with each reduced to its base form."""
        return " ".join(self.lemma(t) for t in tokens)

    def lookup(self, tokens: Sequence[str]) -> list[tuple[URIRef, float, str, str, bool]]:
        """Entries naming exactly these words: (class, weight, kind, name, inflected)."""
        key = " ".join(tokens)
        found = [(c, w, k, t, False) for c, w, k, t in self.surface.get(key, [])]
        lemma_key = self.lemma_key(tokens)
        if lemma_key != key or not found:
            seen = {f[0] for f in found}
            found += [(c, w, k, t, lemma_key != key) for c, w, k, t in
                      self.lemmatized.get(lemma_key, []) if c not in seen]
        return found

    def anchors(self) -> dict[int, list[tuple[URIRef, float, str, str]]]:
        """WordNet synsets the ontology's names stand for: offset -> (class, weight, kind,
        name).

        A name with several senses is anchored at the sense whose hypernyms share the
        most words with the names of the class's superclasses and direct subclasses
        ("plate" under "food vessel", "tableware", "dish" is the dish, not the sheet of
        metal), ties going to the more frequent sense; its other senses count at
        ``OTHER_SENSE / (1 + rank / 2)``. Built on first use.
        """
        if self._anchors is not None:
            return self._anchors
        anchors: dict[int, list] = {}
        wn = self.wordnet
        if wn is not None:
            for key, entries in self.surface.items():
                tokens = key.split()
                offsets = list(wn.offsets("_".join(tokens)))
                if not offsets and tokens:
                    for base in wn.base_forms(tokens[-1]):
                        offsets = list(wn.offsets("_".join([*tokens[:-1], base])))
                        if offsets:
                            break
                offsets = [o for o in offsets if wn.synset(o).physical]
                if not offsets:
                    continue
                for cls, weight, kind, name in entries:
                    if kind == "name":
                        continue
                    context = self._context_words(cls) - set(tokens)
                    best, best_overlap = offsets[0], 0
                    if len(offsets) > 1 and context:
                        for offset in offsets:
                            words = {part for o in wn.hypernym_closure(offset)
                                     for w in wn.synset(o).words for part in w.split("_")}
                            overlap = len((words - GENERIC_SYNSETS) & context)
                            if overlap > best_overlap:
                                best, best_overlap = offset, overlap
                    for rank, offset in enumerate(offsets):
                        # the sense that fits the class fully; the others weakly
                        share = 1.0 if offset == best else OTHER_SENSE / (1.0 + rank / 2.0)
                        # the strongest of a class's names anchored here counts (the
                        # order rdflib gives a class's altLabels in is arbitrary)
                        bucket = anchors.setdefault(offset, [])
                        old = next((k for k, e in enumerate(bucket) if e[0] == cls), None)
                        if old is None:
                            bucket.append((cls, weight * share, kind, name))
                        elif weight * share > bucket[old][1]:
                            bucket[old] = (cls, weight * share, kind, name)
        self._anchors = anchors
        return anchors

    def _context_words(self, cls: URIRef) -> set[str]:
        related = (self.ancestors(cls) - {cls}) | self.children.get(cls, set())
        words: set[str] = set()
        for other in related:
            for key in self.class_keys.get(other, ()):
                for token in key.split():
                    words.add(token)
                    words.add(self.lemma(token))
        return words - GENERIC_SYNSETS

    def descendants(self, roots: Iterable[URIRef]) -> frozenset[URIRef]:
        """The roots and all their subclasses."""
        key = tuple(sorted(roots, key=str))
        cached = self._descendants.get(key)
        if cached is None:
            found = set(key)
            frontier = list(key)
            while frontier:
                for child in self.children.get(frontier.pop(), ()):
                    if child not in found:
                        found.add(child)
                        frontier.append(child)
            cached = frozenset(found)
            self._descendants[key] = cached
        return cached

    def ancestors(self, cls: URIRef) -> frozenset[URIRef]:
        """The class and all its superclasses."""
        cached = self._ancestors.get(cls)
        if cached is None:
            found = {cls}
            frontier = [cls]
            while frontier:
                for parent in self.parents.get(frontier.pop(), ()):
                    if parent not in found:
                        found.add(parent)
                        frontier.append(parent)
            cached = frozenset(found)
            self._ancestors[cls] = cached
        return cached

    def ancestor_distances(self, cls: URIRef) -> dict[URIRef, int]:
        """The class and its superclasses, each with its fewest subclass steps up from
        ``cls`` (0 for itself). The dict is shared: do not change it."""
        cached = self._ancestor_distances.get(cls)
        if cached is None:
            cached = {cls: 0}
            frontier, depth = [cls], 0
            while frontier:
                depth += 1
                following = []
                for current in frontier:
                    for parent in self.parents.get(current, ()):
                        if parent not in cached:
                            cached[parent] = depth
                            following.append(parent)
                frontier = following
            self._ancestor_distances[cls] = cached
        return cached

    def name(self, cls: URIRef) -> str:
        """The class's label (or its local name in words)."""
        return self.names.get(cls) or _split_name(local_name(str(cls)))


def _split_name(name: str) -> str:
    name = name.split("-")[0]
    return re.sub(r"(?<=[a-z0-9])(?=[A-Z])", " ", name).lower()


def lexicon(kb: KnowledgeBase, wordnet: WordNet | None | bool = True) -> Lexicon:
    """The KB's lexicon, built once per state of its ontology.

    ``wordnet=True`` uses the installed WordNet when there is one; ``False`` or
    ``None`` grounds from the ontology alone; a :class:`WordNet` uses that one.
    """
    source = default_wordnet() if wordnet is True else (wordnet or None)
    stamp = (len(kb.ontology), id(source))
    cache = getattr(kb, "_homekb_lexicons", None)
    if cache is None:
        cache = {}
        kb._homekb_lexicons = cache  # type: ignore[attr-defined]
    built = cache.get(stamp)
    if built is None:
        cache.clear()
        built = Lexicon(kb, source)
        cache[stamp] = built
    return built


# -------------------------------------------------------------- phrase parts
def _strip_determiners(words: list[str]) -> list[str]:
    start = 0
    while start < len(words) and words[start] in DETERMINERS:
        start += 1
    return words[start:]


def split_relation(words: Sequence[str]) -> tuple[list[str], str | None, list[str]]:
    """``words`` split at the first spatial preposition: (target, relation, landmark).
    "Of" after a word that does not measure ("the top shelf of the fridge", not "a cup of
    tea") is the relation ``part``: the target is a part of the landmark, or in it;
    "with" is ``having``, the converse ("the cup with the handle", "the bowl with the
    apples": the landmark is a part of the target, or in or on it). A rank phrase
    (:func:`split_rank`) binds loosest and comes first."""
    ranked = split_rank(words)
    if ranked is not None:
        return ranked
    for i in range(1, len(words)):
        for pattern, relation in RELATION_WORDS:
            if tuple(words[i:i + len(pattern)]) == pattern and len(words) > i + len(pattern):
                # "the books not on the shelf": the target without the "not"
                said_not = i > 1 and words[i - 1] == "not"
                return list(words[:i - said_not]), relation, list(words[i + len(pattern):])
        if words[i] == "for":
            return list(words[:i]), None, []  # "the food for the cat": what it is for
        if words[i] == "with" and i + 1 < len(words):
            return list(words[:i]), "having", list(words[i + 1:])
        before = words[i - 1]
        if words[i] == "of" and i + 1 < len(words) and before not in MEASURES \
                and before not in DETERMINERS and before not in QUANTITIES \
                and not before.isdigit():
            return list(words[:i]), "part", list(words[i + 1:])
    return list(words), None, []


def said_not(words: Sequence[str], target: Sequence[str]) -> bool:
    """Whether the relation after ``target`` (as :func:`split_relation` split ``words``)
    was said with "not": "the books not on the shelf"."""
    return list(words[len(target):len(target) + 1]) == ["not"]


class _Candidates:
    """Classes found so far, each with its best confidence and reason."""

    def __init__(self, allowed: frozenset[URIRef] | None) -> None:
        self.allowed = allowed
        self.best: dict[URIRef, tuple[float, str]] = {}

    def add(self, cls: URIRef, confidence: float, reason: str) -> None:
        if self.allowed is not None and cls not in self.allowed:
            return
        confidence = round(min(1.0, confidence), 3)
        old = self.best.get(cls)
        if old is None or confidence > old[0]:
            self.best[cls] = (confidence, reason)

    def ranked(self) -> list[Grounding]:
        if not self.best:
            return []
        floor = RELATIVE_CUTOFF * max(conf for conf, _ in self.best.values())
        return [Grounding(c, conf, why) for c, (conf, why) in
                sorted(self.best.items(), key=lambda kv: (-kv[1][0], str(kv[0])))
                if conf >= floor]

    def __bool__(self) -> bool:
        return bool(self.best)


def _entry_reason(kind: str, name: str, cls: URIRef, inflected: bool, words: str) -> str:
    what = {"label": "label", "other name": "other name (skos:altLabel)",
            "name": "class name"}[kind]
    base = f"{what} '{name}' of {short(str(cls))}"
    return f"'{words}' is an inflected form: {base}" if inflected else base


def _lexicon_matches(lex: Lexicon, tokens: list[str], found: _Candidates,
                     scale: float, context: str = "") -> bool:
    hits = lex.lookup(tokens)
    for cls, weight, kind, name, inflected in hits:
        confidence = weight * scale * (INFLECTED if inflected else 1.0)
        found.add(cls, confidence, context + _entry_reason(kind, name, cls, inflected,
                                                           " ".join(tokens)))
    return bool(hits)


def _modifier_factor(modifiers: Sequence[str]) -> float:
    factor = 1.0
    for word in modifiers:
        factor *= MODIFIER_ADJECTIVE if is_attribute(word) else MODIFIER_NOUN
    return factor


def _wordnet_matches(lex: Lexicon, tokens: list[str], found: _Candidates, scale: float,
                     phrase: str) -> bool:
    """Classes for ``tokens`` through WordNet: the synsets of the word for physical
    things and their hypernyms, mapped to the classes anchored at them."""
    wn = lex.wordnet
    if wn is None:
        return False
    offsets = list(wn.offsets("_".join(tokens)))
    if not offsets:
        for base in wn.base_forms(tokens[-1]):
            offsets = list(wn.offsets("_".join([*tokens[:-1], base])))
            if offsets:
                break
    anchors = lex.anchors()
    matched = False
    for rank, offset in enumerate(offsets):
        sense = wn.synset(offset)
        if not sense.physical:
            continue
        sense_weight = 1.0 / (1.0 + rank / 2.0)
        for ancestor, depth in sorted(wn.hypernym_closure(offset).items(),
                                      key=lambda kv: kv[1]):
            synset = wn.synset(ancestor)
            if synset.words[0] in GENERIC_SYNSETS:
                continue
            confidence = WORDNET_SYNONYM * WORDNET_STEP ** depth * sense_weight
            for cls, weight, kind, name in anchors.get(ancestor, ()):
                word = synset.words[0].replace("_", " ")
                if depth == 0:
                    how = f"WordNet: '{phrase}' means the same as '{name}'"
                else:
                    step = "step" if depth == 1 else "steps"
                    how = (f"WordNet: '{phrase}' ({sense.gloss.split(';')[0]}) is a kind "
                           f"of '{word}' ({depth} {step} up)")
                found.add(cls, confidence * scale * weight,
                          f"{how}, the {'label' if kind == 'label' else 'other name'} "
                          f"'{name}' of {short(str(cls))}")
                matched = True
    return matched


def _wordnet_synonym_swaps(lex: Lexicon, head: list[str], modifiers: list[str],
                           found: _Candidates, scale: float) -> None:
    """Replace a modifier by a WordNet synonym and look the whole name up again
    ("television room" -> "tv room")."""
    wn = lex.wordnet
    if wn is None or not modifiers:
        return
    for i, word in enumerate(modifiers):
        for sense in wn.synsets(word)[:3]:
            if not sense.physical:
                continue
            for synonym in sense.words:
                if synonym == word:
                    continue
                swapped = [*modifiers[:i], *synonym.split("_"), *modifiers[i + 1:], *head]
                _lexicon_matches(lex, swapped, found, scale * WORDNET_SYNONYM,
                                 f"WordNet: '{word}' is a synonym of "
                                 f"'{synonym.replace('_', ' ')}'; ")


def analyse(kb: KnowledgeBase, phrase: str, within: Iterable[URIRef] | None = None,
            *, wordnet: WordNet | None | bool = True, limit: int = 6) -> Analysis:
    """Take a noun phrase apart and ground it (see the module docstring for the rules).

    ``within`` limits the answer to subclasses of these roots (:data:`OBJECTS`,
    :data:`FURNITURE`, :data:`ROOMS`, or any classes).
    """
    lex = lexicon(kb, wordnet)
    allowed = lex.descendants(within) if within is not None else None
    words = _strip_determiners(words_of(phrase))
    analysis = Analysis(text=phrase, words=words)
    if not words:
        analysis.note = "no words to ground"
        return analysis
    target, relation, landmark = split_relation(words)
    if relation is not None:
        analysis.relation, analysis.landmark = relation, " ".join(landmark)
    found = _Candidates(allowed)
    _ground_words(lex, target, found, analysis)
    analysis.groundings = found.ranked()[:limit]
    if not analysis.groundings and not analysis.note:
        analysis.note = _unknown_note(lex, target)
    return analysis


#: Head nouns that name no kind of their own ("food items" are food).
GENERIC_HEADS = frozenset("item items thing things stuff product products object objects"
                          .split())


def _ground_words(lex: Lexicon, words: list[str], found: _Candidates,
                  analysis: Analysis) -> None:
    phrase = " ".join(words)
    # "a cup of tea" is tea; "the handle of the door" is a handle
    if "of" in words[1:-1] and not lex.lookup(words):
        at = words.index("of")
        first, second = _strip_determiners(words[:at]), _strip_determiners(words[at + 1:])
        inner = Analysis(text=phrase, words=words)
        if first and second and first[-1] in MEASURES:
            _ground_words(lex, second, found, inner)
            analysis.head, analysis.modifiers = inner.head, inner.modifiers
            analysis.attributes = inner.attributes
            container = _Candidates(found.allowed)
            _ground_words(lex, first, container, Analysis(text=phrase, words=first))
            for g in container.ranked()[:2]:
                found.add(g.cls, g.confidence * 0.7, f"what holds it ('{' '.join(first)}'): "
                          + g.reason)
            return
        if first:
            words = first
            phrase = " ".join(words)
    # "food items", "kitchen things": a head that names no kind says nothing the nouns
    # in front do not (when they name a kind)
    if len(words) >= 2 and words[-1] in GENERIC_HEADS:
        named, kinds = words[:-1], _Candidates(found.allowed)
        _lexicon_matches(lex, named, kinds, 1.0,
                         f"'{phrase}': '{words[-1]}' of a kind, '{' '.join(named)}': ")
        things = lex.descendants(OBJECTS)
        kept = [g for g in kinds.ranked() if g.cls in things]  # not "kitchen items"
        if kept:
            for g in kept:
                found.add(g.cls, g.confidence, g.reason)
            analysis.head, analysis.modifiers = named, []
            return
    # the longest final run of words the ontology names is the head
    for start in range(len(words)):
        head, modifiers = words[start:], words[:start]
        scale = _modifier_factor(modifiers)
        context = ""
        if modifiers:
            context = f"head noun '{' '.join(head)}' of '{phrase}': "
        if _lexicon_matches(lex, head, found, scale, context):
            analysis.head, analysis.modifiers = head, [w for w in modifiers
                                                       if not is_attribute(w)]
            analysis.attributes = [w for w in modifiers if is_attribute(w)]
            if modifiers:
                # WordNet names some kinds with an adjective: "wooden spoon"
                content = [w for w in modifiers if w not in ATTRIBUTES]
                if content:
                    _wordnet_matches(lex, [*content, *head], found, 1.0, phrase)
                    _wordnet_synonym_swaps(lex, head, content, found, 1.0)
            elif len(head) > 1:
                # a multi-word name also names a kind of its head noun
                for sub in range(1, len(head)):
                    inner = _Candidates(found.allowed)
                    if _lexicon_matches(lex, head[sub:], inner, HEAD_OF_NAME,
                                        f"head noun '{' '.join(head[sub:])}' of "
                                        f"'{phrase}': "):
                        for g in inner.ranked():
                            found.add(g.cls, g.confidence, g.reason)
                        break
            return
    # "soap bar" is a "bar of soap"; "key chain" a "keychain"
    if len(words) >= 2:
        content = [w for w in words if w not in ATTRIBUTES] or words
        variants = [([content[-1], "of", *content[:-1]], "'{0}' read as '{1}'"),
                    (["".join(content)], "'{0}' written as one word, '{1}'")]
        matched = False
        for variant, how in variants:
            matched |= _lexicon_matches(lex, variant, found, INFLECTED,
                                        how.format(phrase, " ".join(variant)) + ": ")
        if matched:
            analysis.head, analysis.modifiers = content, []
            analysis.attributes = [w for w in words if w in ATTRIBUTES]
            return
    # no ontology name: WordNet, on the longest final run WordNet knows
    attributes = [w for w in words if w in ATTRIBUTES]
    content = [w for w in words if w not in ATTRIBUTES] or words
    for start in range(len(content)):
        head, modifiers = content[start:], content[:start]
        if _wordnet_matches(lex, head, found, _modifier_factor(modifiers), phrase):
            analysis.head, analysis.modifiers, analysis.attributes = head, modifiers, attributes
            _wordnet_synonym_swaps(lex, head, modifiers, found, 1.0)
            if max((c for c, _ in found.best.values()), default=0.0) >= WEAK or len(content) < 2:
                return
            break  # a weak reading: what the nouns in front name may say more
        if lex.wordnet is not None and lex.wordnet.offsets("_".join(head)):
            break  # WordNet knows the longer name: its head's other senses do not apply
    # an associated class from a noun in front of an unknown head
    for i in range(len(content) - 1):
        inner = _Candidates(found.allowed)
        modifier = content[i:len(content) - 1]
        for start in range(len(modifier)):
            if _lexicon_matches(lex, modifier[start:], inner, ASSOCIATED,
                                f"associated, not a kind: '{phrase}' names something for or "
                                f"of a '{' '.join(modifier[start:])}'; "):
                break
        if inner:
            for g in inner.ranked():
                found.add(g.cls, g.confidence, g.reason)
            if not analysis.head:
                analysis.head, analysis.modifiers = [content[-1]], modifier
                analysis.note = (f"no class is a kind of '{content[-1]}'"
                                 + ("" if lex.wordnet is not None else
                                    " (WordNet is not installed)"))
            return
    if found:
        return
    # a close spelling
    key = " ".join(content)
    for close in lex.close_spellings(key):
        ratio = difflib.SequenceMatcher(None, key, close).ratio()
        for cls, _weight, kind, name in lex.surface[close]:
            found.add(cls, SPELLING * ratio, f"spelled like the {kind} '{name}' of "
                                             f"{short(str(cls))} (a guess)")
    if found:
        analysis.note = f"no name matches '{key}'; close spellings only"


def _unknown_note(lex: Lexicon, words: list[str]) -> str:
    text = " ".join(words)
    wn = lex.wordnet
    if wn is None:
        return f"no class is named '{text}' (WordNet is not installed for other words)"
    senses = wn.synsets("_".join(words)) or [s for b in wn.base_forms(words[-1])
                                             for s in wn.synsets(b)]
    if senses:
        return (f"WordNet knows '{text}' ({senses[0].gloss.split(';')[0]}), but no class of "
                f"the ontology is a kind of it that a home has")
    return f"neither the ontology nor WordNet knows '{text}'"


def ground(kb: KnowledgeBase, phrase: str, within: Iterable[URIRef] | None = None, *,
           wordnet: WordNet | None | bool = True, limit: int = 6) -> list[Grounding]:
    """The classes ``phrase`` may name, best first: (class IRI, confidence, reason).

    Empty when nothing names it (see :func:`analyse` for why). ``within`` limits the
    classes to subclasses of the given roots.
    """
    return analyse(kb, phrase, within, wordnet=wordnet, limit=limit).groundings


def ground_or_fail(kb: KnowledgeBase, phrase: str, within: Iterable[URIRef] | None = None,
                   *, kind: str = "object", wordnet: WordNet | None | bool = True,
                   limit: int = 6) -> list[Grounding]:
    """Like :func:`ground`, but an empty or unknown phrase raises a one-line error."""
    if not words_of(phrase):
        raise InputError(f"empty {kind} name {phrase!r}: nothing to ground")
    analysis = analyse(kb, phrase, within, wordnet=wordnet, limit=limit)
    if analysis.groundings:
        return analysis.groundings
    lex = lexicon(kb, wordnet)
    allowed = lex.descendants(within) if within is not None else None
    keys = [k for k in lex.keys if allowed is None
            or any(e[0] in allowed for e in lex.surface[k])]
    close = difflib.get_close_matches(" ".join(analysis.words), keys, n=4, cutoff=0.6)
    error = UnknownTermError(phrase, close, kind=kind)
    error.args = (f"{error.args[0]}: {analysis.note}",)
    raise error


# --------------------------------------------------------------- individuals
_RELATION_PROPERTIES = {
    "left": KNOWROB.toTheLeftOf, "right": KNOWROB.toTheRightOf,
    "front": KNOWROB["inFrontOf-Generally"], "behind": KNOWROB["behind-Generally"],
    "above": KNOWROB.aboveOf, "below": KNOWROB.belowOf, "near": HOMEKB.near,
}


def _individual_label_matches(kb: KnowledgeBase, lex: Lexicon, words: list[str]
                              ) -> dict[URIRef, tuple[float, str]]:
    exact, inflected = _label_index(kb, lex)
    found: dict[URIRef, tuple[float, str]] = {}
    for subject, label in inflected.get(lex.lemma_key(words), ()):
        found[subject] = (INFLECTED, f"its label is '{label}'")
    for subject, label in exact.get(" ".join(words), ()):
        found[subject] = (1.0, f"its label is '{label}'")
    for subject in _name_index(kb).get("".join(words), ()):
        found[subject] = (1.0, f"its name is {local_name(str(subject))}")
    return found


LabelIndex = dict[str, list[tuple[URIRef, Literal]]]


def _label_index(kb: KnowledgeBase, lex: Lexicon) -> tuple[LabelIndex, LabelIndex]:
    """The map's labelled individuals by their label's words and by the words' lemmas
    (kept until the KB changes; scanning every label took 2 ms a phrase)."""
    known = kb.derived_cache("labels")
    if id(lex) in known:
        return known[id(lex)]
    exact: LabelIndex = {}
    inflected: LabelIndex = {}
    for subject, label in kb.map.subject_objects(RDFS.label):
        if not isinstance(subject, URIRef) or not isinstance(label, Literal):
            continue
        tokens = words_of(str(label))
        exact.setdefault(" ".join(tokens), []).append((subject, label))
        if tokens:
            inflected.setdefault(lex.lemma_key(tokens), []).append((subject, label))
    known[id(lex)] = (exact, inflected)
    return exact, inflected


def _name_index(kb: KnowledgeBase) -> dict[str, list[URIRef]]:
    """The map's individuals by their KB name without the characters :func:`words_of`
    drops (CowsMilk-Product101 under "cowsmilkproduct101"), kept until the map changes."""
    known = kb.derived_cache("names")
    if "index" in known:
        return known["index"]
    index: dict[str, list[URIRef]] = {}
    for subject in set(kb.map.subjects(RDF.type, None)):
        if isinstance(subject, URIRef):
            key = _NOT_WORD.sub("", local_name(str(subject)).lower())
            index.setdefault(key, []).append(subject)
    known["index"] = index
    return index


def _types(kb: KnowledgeBase, iri: URIRef) -> list[URIRef]:
    return sorted((t for t in kb.map.objects(iri, RDF.type) if isinstance(t, URIRef)), key=str)


def _owned_by_modifiers(kb: KnowledgeBase, candidates: dict[URIRef, tuple[float, str,
                        URIRef | None]], modifiers: list[str], viewpoint: np.ndarray | None,
                        wordnet: WordNet | None | bool, limit: int) -> bool:
    """"The fridge door", "the kitchen drawers": when the words before the head noun name
    individuals of the map, keep (in place) the candidates that are a part of one of them
    or in or on it, and say True; when none is, keep all (a "water bottle" holds no water
    here)."""
    owners = ground_individual(kb, " ".join(modifiers), viewpoint, wordnet=wordnet,
                               limit=limit, by_modifiers=False)
    owners = [o for o in owners if o.confidence >= 0.5 * owners[0].confidence] if owners \
        else []
    owned = {}
    for iri, (conf, why, cls) in candidates.items():
        whole = next((o for o in owners if o.iri != iri
                      and _holds(kb, "part", iri, o.iri, viewpoint)), None)
        if whole is not None:
            owned[iri] = (conf, why + f"; part {short(str(whole.iri))}", cls)
    if owned:
        candidates.clear()
        candidates.update(owned)
    return bool(owned)


def _drop_other_kinds(lex: Lexicon,
                      candidates: dict[URIRef, tuple[float, str, URIRef | None]],
                      analysis: Analysis) -> None:
    """Leave out (in place) the candidates that are of another known kind than the
    phrase says: "cat food", which the ontology does not name, is a food, but the milk
    is a kind of food that is not cat food. For words before the head noun that say
    what kind, not whose (:func:`_owned_by_modifiers`), a candidate stays only if its
    class is one the phrase grounds to, or one whose names hold those words ("breakfast
    food": the breakfast cereal)."""
    modifiers = analysis.modifiers
    grounded = {g.cls for g in analysis.groundings}
    wanted = set(lex.lemma_key(modifiers).split())
    for iri, (_conf, _why, cls) in list(candidates.items()):
        if cls is None or cls in grounded:
            continue
        said = {word for key in lex.class_keys.get(cls, []) for word in
                lex.lemma_key(key.split()).split()}
        if not wanted <= said:
            del candidates[iri]


def placed(kb: KnowledgeBase, graph: Graph, subject: URIRef, relation: str,
           landmark: URIRef) -> bool:
    """Whether ``graph``'s in and on relations put ``subject`` "in" ``landmark`` (a room,
    or a part of it too), "from" it (in or on it), or "on" it: on it or in it ("the books
    on the shelf"), but only on top of what closes ("on the dishwasher" is not in it),
    and not when in something else (the fork in the top drawer, on its floor, is not on
    the drawer under it)."""
    from homekb.kb.articulation import openings
    from homekb.kb.computables import IN, ON
    from homekb.kb.verify import wholes

    if (subject, HOMEKB.inRoom, landmark) in kb.dataset:
        return True
    for prop in (IN,) if relation == "in" else (ON, IN):
        for place in graph.objects(subject, prop):
            if not (place == landmark or isinstance(place, URIRef)
                    and landmark in wholes(kb, place)):
                continue
            if prop == ON and any(p != landmark for p in graph.objects(subject, IN)):
                continue  # in a drawer, on its floor: not on the drawer under it
            if relation == "on" and prop == IN and openings(kb, landmark):
                continue  # it closes (a door or drawer front): "on" it is on top
            return True
    return False


def relation_holds(kb: KnowledgeBase, relation: str, subject: URIRef, landmark: URIRef,
                   viewpoint: np.ndarray | None = None) -> bool:
    """Whether ``subject`` stands in a phrase's ``relation`` (``split_relation``'s names:
    in, on, left, right, front, behind, above, below, side, near, part, having) to
    ``landmark``, in the map frame unless a ``viewpoint`` is given."""
    return _holds(kb, relation, subject, landmark, viewpoint)


def _holds(kb: KnowledgeBase, relation: str, subject: URIRef, landmark: URIRef,
           viewpoint: np.ndarray | None) -> bool:
    from homekb.kb.computables import IN
    from homekb.kb.verify import wholes

    if relation == "having":
        # "the drawer with the forks": the one they are in, not the one under it
        held = "in" if next(kb.dataset.objects(landmark, IN), None) is not None else "on"
        return subject in wholes(kb, landmark) or _holds(kb, held, landmark, subject,
                                                          viewpoint)
    if relation == "part":
        # "the shelf of the fridge": a part of it, or else in or on it
        return landmark in wholes(kb, subject) or _holds(kb, "on", subject, landmark,
                                                          viewpoint)
    if relation in ("in", "on", "from"):
        return placed(kb, kb.dataset, subject, relation, landmark)
    from homekb.kb.directional import pairs

    if relation == "side":
        # "next to", "beside", "by" say close by. KnowRob's toTheSideOf is a direction in
        # the viewpoint's frame with no bound on distance: the remote on the coffee table
        # was "next to" the book on the sofa 2 m behind it, and without the speaker's
        # viewpoint a side is no better known than a front
        relation = "near"
    prop = _RELATION_PROPERTIES[relation]
    return bool(pairs(kb, prop, subject, landmark, viewpoint))


def _add_members(kb: KnowledgeBase, lex: Lexicon,
                 candidates: dict[URIRef, tuple[float, str, URIRef | None]], cls: URIRef,
                 confidence: float, reason: str, ending: list[str] | None = None) -> None:
    """Add the map's individuals of ``cls`` and its subclasses not yet in ``candidates``
    (with ``ending``, the words of a label: of those with a label only those whose label
    ends in these words, since a "wall cupboard" is a "cupboard" but a "cupboard" is no
    "wall cupboard"; of those without, all when the words name ``cls``, else none)."""
    key = lex.lemma_key(ending) if ending else None
    # one with no label is of the kind the words say when they name its class: by its
    # label, or by another name of one word ("fridge"); a compound other name ("cutlery
    # drawer" for a drawer) names a sort of it, which an unlabelled one need not be
    ancestors = lex.ancestors(cls)
    names_class = ending is None or any(
        hit[0] in ancestors and (hit[2] == "label" or len(ending) == 1)
        for hit in lex.lookup(ending))
    for member in sorted(lex.descendants([cls]), key=str):
        for iri in kb.map.subjects(RDF.type, member):
            if not isinstance(iri, URIRef) or iri in candidates:
                continue
            label = kb.map.value(iri, RDFS.label)
            if key is not None and label is None and not names_class:
                continue
            if key is not None and label is not None:
                said = words_of(str(label))
                if len(said) < len(ending) or lex.lemma_key(said[-len(ending):]) != key:
                    continue
            candidates[iri] = (confidence, f"a {lex.name(member)} "
                                           f"({short(str(member))}); {reason}", member)


def ground_individual(kb: KnowledgeBase, phrase: str, viewpoint: np.ndarray | None = None,
                      *, wordnet: WordNet | None | bool = True, limit: int = 8,
                      others: bool = True, by_modifiers: bool = True
                      ) -> list[IndividualCandidate]:
    """The map individuals ``phrase`` may mean, best first.

    Individuals match by their ``rdfs:label`` or name (confidence 1.0) or by their
    class (the class's grounding confidence). Attributes narrow them down: a colour
    compares with ``knowrob:mainColorOfObject``; "top", "bottom", "left", "right",
    "front" and "back" pick the extreme one along z or the viewpoint's y or x (the
    others stay, at half confidence). A stated relation ("in the dishwasher", "left of
    the sink", "on the counter") must hold, by the computed in/on relations (and
    ``homekb:inRoom`` for rooms) or :func:`homekb.kb.directional.pairs` with the
    ``viewpoint``; individuals for which it does not hold are left out.

    When the phrase is an individual's label, the other individuals of its class that
    are of that kind too follow at :data:`UNLABELLED`: those whose label ends in the
    phrase (the "wall cupboard" after the one labelled "cupboard") and, when the phrase
    names the class, those with no label (see :func:`_add_members`). ``others=False``
    leaves them out: a stated place "in the cupboard" is the labelled one, "in the
    cupboards" all of them. Words before the head noun that name individuals pick
    their parts ("the fridge door"), unless ``by_modifiers`` is False (as when those
    words are grounded for it: once is enough).
    """
    from homekb.kb.computables import relations_of

    lex = lexicon(kb, wordnet)
    words = _strip_determiners(words_of(phrase))
    if not words:
        return []
    ranked = split_rank(words)
    if ranked is not None:
        return _ground_ranked(kb, ranked, viewpoint, wordnet=wordnet, limit=limit,
                              others=others, by_modifiers=by_modifiers)
    target, relation, landmark_words = split_relation(words)
    # "the books not on the shelf": those for which the relation holds of no landmark
    negated = relation is not None and said_not(words, target)
    labelled = _individual_label_matches(kb, lex, target)
    candidates: dict[URIRef, tuple[float, str, URIRef | None]] = {
        iri: (conf, why, (_types(kb, iri) or [None])[0]) for iri, (conf, why) in labelled.items()}
    analysis = analyse(kb, " ".join(target), wordnet=wordnet, limit=12)
    attributes = list(analysis.attributes)
    if not labelled:
        for grounding in analysis.groundings:
            _add_members(kb, lex, candidates, grounding.cls, grounding.confidence,
                         grounding.reason)
    elif others:
        # the one labelled "cupboard" is "the cupboard", but the one labelled "wall
        # cupboard" is a cupboard too, as is one with no label: "the cupboards" and "a
        # cupboard" may mean them; "the left table" is not the one labelled "table"
        for cls in sorted({c for _conf, _why, c in candidates.values() if c is not None},
                          key=str):
            _add_members(kb, lex, candidates, cls, UNLABELLED,
                         f"a kind of {' '.join(target)}", ending=target)
    if not candidates:
        return []
    relations_of(kb).refresh()
    owned = by_modifiers and relation is None and not labelled and analysis.modifiers \
        and len(candidates) > 1 and _owned_by_modifiers(kb, candidates, analysis.modifiers,
                                                        viewpoint, wordnet, limit)
    if not labelled and analysis.modifiers and not owned:
        _drop_other_kinds(lex, candidates, analysis)
        if not candidates:
            return []
    # colours
    for word in attributes:
        if word not in COLOURS:
            continue
        for iri, (conf, why, cls) in list(candidates.items()):
            rgb = colour_of(kb, iri)
            if rgb is None:
                candidates[iri] = (conf * 0.7, why + f"; its colour is not known ({word}?)", cls)
            elif nearest_colour(rgb) == word:
                candidates[iri] = (conf, why + f"; it is {word}", cls)
            else:
                candidates[iri] = (conf * 0.3, why + f"; it is {nearest_colour(rgb)}, "
                                                     f"not {word}", cls)
    _keep_in_state(kb, candidates, attributes)
    # a stated relation must hold
    if relation is not None:
        head = split_relation(landmark_words)[0][-1:]
        # "in the cupboards", "in a cupboard", "on any table": the labelled one and the
        # others of its kind
        any_of_kind = landmark_words[:1] in (["a"], ["an"], ["any"]) or (
            bool(head) and lex.lemma(head[0]) != head[0])
        # (all of them when none may hold: "the cups not in a drawer", of 9 drawers)
        landmarks = ground_individual(kb, " ".join(landmark_words), viewpoint,
                                      wordnet=wordnet, limit=max(limit, 1000) if negated
                                      else limit, others=any_of_kind)
        if landmarks:
            # within half of the best, but not those a position, size or distance word
            # set aside ("from the top drawer" is from that one, not from any drawer)
            top = landmarks[0].confidence
            landmarks = [lm for lm in landmarks if lm.confidence > NOT_MEANT * top]
        elif relation == "part":
            # "a book of poems", "the remote of the tv": of what the home has no such
            # thing, "of" says what it is about or for, no place
            relation = None
    if relation is not None and negated:
        # (of a place the home lacks, none: it is said as missing, not as every book)
        candidates = {iri: (conf, why + f"; not {relation} "
                                        + " or ".join(short(str(lm.iri)) for lm in landmarks),
                            cls)
                      for iri, (conf, why, cls) in candidates.items()
                      if landmarks and not any(lm.iri == iri or _holds(
                          kb, relation, iri, lm.iri, viewpoint) for lm in landmarks)}
    elif relation is not None:
        kept: dict[URIRef, tuple[float, str, URIRef | None]] = {}
        for iri, (conf, why, cls) in candidates.items():
            for lm in landmarks:
                if lm.iri != iri and _holds(kb, relation, iri, lm.iri, viewpoint):
                    kept[iri] = (conf * lm.confidence,
                                 why + f"; {relation} {short(str(lm.iri))}", cls)
                    break
        candidates = kept
    # positions and sizes: the extreme one ("the top drawer", "the big plate")
    apply_extremes(kb, candidates, attributes, viewpoint)
    ranked = sorted(candidates.items(), key=lambda kv: (-kv[1][0], str(kv[0])))
    return [IndividualCandidate(iri, round(conf, 3), why, cls)
            for iri, (conf, why, cls) in ranked[:limit]]


def split_rank(words: Sequence[str]) -> tuple[list[str], str, list[str]] | None:
    """``words`` split at the first rank phrase (:data:`RANK_WORDS`): (what is ranked,
    relation, landmark), or None."""
    for i in range(1, len(words)):
        for pattern, relation in RANK_WORDS:
            if tuple(words[i:i + len(pattern)]) == pattern and len(words) > i + len(pattern):
                return list(words[:i]), relation, list(words[i + len(pattern):])
    return None


def _ground_ranked(kb: KnowledgeBase, ranked: tuple[list[str], str, list[str]],
                   viewpoint: np.ndarray | None, *, wordnet: WordNet | None | bool,
                   limit: int, others: bool, by_modifiers: bool
                   ) -> list[IndividualCandidate]:
    """"The cup (in the wall cupboard) closest to the fridge", "the 2 cups farthest from
    the sofa": the individuals the words before the rank phrase mean, the one (or the
    number said) at that distance from the landmark picked out
    (:func:`homekb.kb.extremes.apply_distance`). A landmark the home lacks means none."""
    before, relation, landmark_words = ranked
    count = 1
    if before[0].isdigit() and len(before) > 1:  # "the 2 cups closest to the sofa"
        count, before = int(before[0]), before[1:]
    found = ground_individual(kb, " ".join(before), viewpoint, wordnet=wordnet, limit=64,
                              others=others, by_modifiers=by_modifiers)
    landmarks = landmarks_of(kb, " ".join(landmark_words), viewpoint, wordnet=wordnet,
                             limit=limit)
    if not found or not landmarks:
        return []
    if before[-1] in GENERIC_HEADS:
        # "what is closest to the sofa": its neighbours, not what lies in or on it
        from homekb.kb.computables import IN, ON

        held = {o for lm in landmarks for prop in (IN, ON)
                for o in kb.derived.subjects(prop, lm)}
        found = [c for c in found if c.iri not in held] or found
    candidates = {c.iri: (c.confidence, c.reason, c.cls) for c in found}
    apply_distance(kb, candidates, relation, landmarks, count)
    ordered = sorted(candidates.items(), key=lambda kv: (-kv[1][0], str(kv[0])))
    return [IndividualCandidate(iri, round(conf, 3), why, cls)
            for iri, (conf, why, cls) in ordered[:limit]]


def landmarks_of(kb: KnowledgeBase, phrase: str, viewpoint: np.ndarray | None = None, *,
                 wordnet: WordNet | None | bool = True, limit: int = 8) -> list[URIRef]:
    """The individuals a rank phrase's landmark means: those of the best confidence ("the
    can bin" is that one, not any bin it might mean at a lower one; "the tables" all)."""
    found = ground_individual(kb, phrase, viewpoint, wordnet=wordnet, limit=limit)
    return [c.iri for c in found if c.confidence >= found[0].confidence] if found else []


#: Attributes that say a state the map holds: open or closed by the joints, empty or
#: full by what is in or on the thing.
STATE_WORDS = {"open": True, "opened": True, "closed": False, "empty": True, "full": False}


def _keep_in_state(kb: KnowledgeBase,
                   candidates: dict[URIRef, tuple[float, str, URIRef | None]],
                   attributes: list[str]) -> None:
    """"The open drawers", "an empty drawer": keep the candidates in that state. A thing
    with nothing to open is neither open nor closed, and stays. A thing that is carried
    (a cup, a bottle) and holds nothing in the map may still be full of a drink, which
    the map does not record: it stays, undecided (its reason does not say "it is
    full"), unless another candidate is shown in the state asked for."""
    from homekb.kb.articulation import container_is_open, openings
    from homekb.kb.computables import IN, ON
    from homekb.kb.verify import movable_objects

    asked = [w for w in attributes if w in STATE_WORDS]
    movable = set(movable_objects(kb)) if {"empty", "full"} & set(asked) else set()
    for word in asked:
        wanted = STATE_WORDS[word]
        undecided: list[URIRef] = []
        for iri, (conf, why, cls) in list(candidates.items()):
            if word in ("empty", "full"):
                # what lies in the drawer above is not "on" the one below
                held = {o for o in kb.derived.subjects(IN, iri) if o in movable} | {
                    o for o in kb.derived.subjects(ON, iri)
                    if o in movable and not any(kb.derived.objects(o, IN))}
                if not held and iri in movable:
                    undecided.append(iri)
                    continue
                state = not held
            elif openings(kb, iri):
                state = container_is_open(kb, iri)
            else:
                continue
            if state == wanted:
                candidates[iri] = (conf, why + f"; it is {word}", cls)
            else:
                del candidates[iri]
        if len(candidates) > len(undecided):
            for iri in undecided:
                del candidates[iri]


def is_a(kb: KnowledgeBase, cls: Node, ancestor: Node) -> bool:
    """Whether ``cls`` is ``ancestor`` or one of its subclasses (by the lexicon's taxonomy)."""
    if not isinstance(cls, URIRef) or not isinstance(ancestor, URIRef):
        return False
    return ancestor in lexicon(kb).ancestors(cls)


__all__ = ["ALT_LABEL", "Analysis", "FURNITURE", "Grounding", "IndividualCandidate", "LABEL",
           "Lexicon", "OBJECTS", "ROOMS", "STATE_WORDS", "UNLABELLED", "analyse", "ground",
           "ground_individual", "ground_or_fail", "is_a", "landmarks_of", "lexicon",
           "relation_holds", "split_rank",
           "split_relation", "without_attributes", "words_of"]
