"""Words of a request misspelled from the grammar's own ("brign me the milk", "plese put
it away", "thne", "adn"): each word the grammar does not read and homekb does not know,
with the grammar words it is one typing slip from, so that a request lost at a typo can
be read again (and the reading says what it took the word as).

Only a request that does not parse is respelled, only words of at least
:data:`SHORTEST` letters, only to the grammar words nearest by :func:`slips` (one letter
left out, added, changed, or two swapped; two such slips in words of :data:`LONG`
letters), the first of them that parses, and only where no name of the ontology is as
near (a misspelled noun, "the chese", is left to grounding, which asks back); a word as
near a name is respelled only when the request reads no other way."""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterable, Iterator
from difflib import SequenceMatcher
from functools import lru_cache

from homekb.kb.request_grammar import grammar_words, words

#: Shorter words are not respelled (too many words are one letter apart).
SHORTEST = 3
#: Words this long may have two slips.
LONG = 8
#: Respellings tried at most, of a request with words that may be more than one word.
MAX_CHOICES = 8


def slips(a: str, b: str) -> int:
    """Typing slips between two words: letters left out, added or changed, and two
    neighbours swapped, each one (the optimal string alignment distance)."""
    previous2: list[int] = []
    previous = list(range(len(b) + 1))
    for i in range(1, len(a) + 1):
        current = [i] + [0] * len(b)
        for j in range(1, len(b) + 1):
            cost = a[i - 1] != b[j - 1]
            current[j] = min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost)
            if i > 1 and j > 1 and a[i - 1] == b[j - 2] and a[i - 2] == b[j - 1]:
                current[j] = min(current[j], previous2[j - 2] + 1)
        previous2, previous = previous, current
    return previous[-1]


def allowed_slips(word: str) -> int:
    """How many slips a word of this length may have and still be read as another."""
    return 2 if len(word) >= LONG else 1


@lru_cache(maxsize=1)
def _candidates() -> tuple[str, ...]:
    return tuple(sorted(w for w in grammar_words() if len(w) >= SHORTEST and w.isalpha()))


@lru_cache(maxsize=4)
def _targets(words_said: frozenset[str]) -> tuple[str, ...]:
    return tuple(sorted(w for w in words_said if len(w) >= SHORTEST and w.isalpha()))


def within(word: str, other: str, limit: int) -> int | None:
    """The slips between two words when they are at most ``limit``, else None; words
    whose lengths or letters differ by more are ruled out before counting (a slip changes
    at most two of the letters the words have)."""
    if abs(len(word) - len(other)) > limit or len(set(word) ^ set(other)) > 2 * limit:
        return None
    found = slips(word, other)
    return found if found <= limit else None


def respellings(text: str, known: Callable[[str], bool],
                names: Callable[[int], Iterable[str]],
                as_near: bool = False, targets: frozenset[str] | None = None
                ) -> list[tuple[str, list[str]]]:
    """(word as said, grammar words it may be) for each word of ``text`` taken as
    misspelled: not a grammar word, not ``known`` (a word homekb knows), within
    :func:`allowed_slips` of a grammar word, and nearer to it than to any of
    ``names(length)`` (the one-word names of the ontology of that length), or, with
    ``as_near``, as near ("tiddy up": "tidy" and "teddy"). The grammar words are those
    as near as the nearest, the one with more letters in order first ("whre": "where",
    then "were"); which reads is for the parser to say (:func:`choices`). ``targets``
    replaces the grammar words as what a word may be misspelled from (the attribute
    words: "the rigth table")."""
    grammar = grammar_words()
    candidates = _candidates() if targets is None else _targets(targets)
    found: list[tuple[str, list[str]]] = []
    for word in dict.fromkeys(words(text)):
        if len(word) < SHORTEST or not word.isalpha() or word in grammar or known(word) \
                or word in candidates:
            continue
        limit = allowed_slips(word)
        near = [(n, c) for c in candidates if (n := within(word, c, limit)) is not None]
        if not near:
            continue
        distance = min(n for n, _ in near)
        nearest = sorted((c for n, c in near if n == distance),
                         key=lambda c: (-SequenceMatcher(None, word, c).ratio(), c))
        nearest_name = min((n for length in range(len(word) - distance,
                                                  len(word) + distance + 1)
                            for name in names(length) if name not in nearest
                            and (n := within(word, name, distance)) is not None),
                           default=limit + 1)
        if nearest_name > distance or as_near and nearest_name == distance:
            found.append((word, nearest))
    return found


def choices(options: list[tuple[str, list[str]]], limit: int = MAX_CHOICES
            ) -> Iterator[list[tuple[str, str]]]:
    """The respellings to try, each a (word, grammar word) per misspelled word: the
    first grammar word of each first, at most ``limit`` of them."""
    words_said = [word for word, _ in options]
    for picked in itertools.islice(itertools.product(*(o for _, o in options)), limit):
        yield list(zip(words_said, picked, strict=True))


def respelled(text: str, changes: list[tuple[str, str]]) -> str:
    """The request's words with each misspelled word replaced."""
    replace = dict(changes)
    return " ".join(replace.get(w, w) for w in words(text))


def respelling_note(changes: list[tuple[str, str]]) -> str:
    """What the reading took the words as: "I read 'brign' as 'bring'"."""
    return "I read " + ", ".join(f"'{said}' as '{taken}'" for said, taken in changes)
