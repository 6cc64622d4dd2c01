"""Words of a request misspelled from the grammar's own ("brign me the milk", "plese put
it away", "thne"): each word the grammar does not read and homekb knows as no noun, with
the grammar word it is one typing slip from, so that a request lost at a typo can be read
again (and the reading says what it took the word as).

Only a request that does not parse is respelled, only words of at least
:data:`SHORTEST` letters, only to the one grammar word within :func:`slips` of it (one
letter left out, added, changed, or two swapped; two such slips in words of
:data:`LONG` letters), and only where no name of the ontology is as near (a misspelled
noun, "the chese", is left to grounding, which asks back); a word as near a name is
respelled only when the request reads no other way."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from difflib import SequenceMatcher
from functools import lru_cache

from homekb.kb.request_grammar import grammar_words, words

#: Shorter words are not respelled (too many grammar words are one letter apart).
SHORTEST = 4
#: Words this long may have two slips.
LONG = 8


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


def respellings(text: str, known: Callable[[str], bool],
                near_names: Callable[[str], Iterable[str]],
                as_near: bool = False) -> list[tuple[str, str]]:
    """(word as said, grammar word) for each word of ``text`` taken as misspelled: not a
    grammar word, not ``known`` (a noun homekb knows), within :func:`allowed_slips` of
    exactly one nearest grammar word, and nearer to it than to any of ``near_names(word)``
    (names of the ontology spelled like it), or, with ``as_near``, as near ("tiddy up":
    "tidy" and "teddy")."""
    grammar = grammar_words()
    found: list[tuple[str, str]] = []
    for word in dict.fromkeys(words(text)):
        if len(word) < SHORTEST or not word.isalpha() or word in grammar or known(word):
            continue
        limit = allowed_slips(word)
        # nearest first, of those as near the one with more letters in order ("whre":
        # "where" before "were")
        scored = sorted((slips(word, c), -SequenceMatcher(None, word, c).ratio(), c)
                        for c in _candidates() if abs(len(c) - len(word)) <= limit)
        scored = [s for s in scored if s[0] <= limit]
        if not scored or len(scored) > 1 and scored[1][:2] == scored[0][:2]:
            continue  # nothing near, or two grammar words as near: not guessed
        distance, _, best = scored[0]
        nearest_name = min((slips(word, n) for n in near_names(word) if n != best),
                           default=limit + 1)
        if nearest_name > distance or as_near and nearest_name == distance:
            found.append((word, best))
    return found


def respelled(text: str, changes: list[tuple[str, str]]) -> str:
    """The request's words with each misspelled word replaced."""
    replace = dict(changes)
    return " ".join(replace.get(w, w) for w in words(text))


def respelling_note(changes: list[tuple[str, str]]) -> str:
    """What the reading took the words as: "I read 'brign' as 'bring'"."""
    return "I read " + ", ".join(f"'{said}' as '{taken}'" for said, taken in changes)
