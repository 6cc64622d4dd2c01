"""A small reader for the WordNet 3.0 noun database on disk (Debian's ``wordnet-base``).

homekb uses WordNet as its broader lexicon: words the ontology has no label for are
looked up here and walked up their hypernyms ("frisbee" is a kind of "plaything",
which is a label of ``knowrob:Toy``). The reader works the way WordNet's own C
library does: a binary search over the sorted ``index.noun`` file for a lemma, and a
seek to a byte offset in ``data.noun`` for a synset. Nothing is loaded up front
except the 38 kB exception list, so opening costs well under a millisecond and a
lookup a fraction of one.

Why not nltk: its ``WordNetCorpusReader`` pointed at ``/usr/share/wordnet`` fails
twice on Debian's package: the package ships no ``lexnames`` file, and the reader's
``map_wn`` compares the version "3.0" with the string "wordnet" and so always tries
to load a second WordNet through nltk's lazy loader, which only searches nltk's own
data path. Working around both (a shadow directory with a written ``lexnames`` and a
subclass) costs 2.1 s and ~100 MB at start-up to load every index into memory;
homekb needs nouns only, on demand.

The database is found at ``$HOMEKB_WORDNET``, ``/usr/share/wordnet`` (Debian and
Ubuntu) or ``/usr/local/share/wordnet``; :func:`default_wordnet` returns ``None``
when none is installed, and callers then work from the ontology alone.

>>> wn = default_wordnet()
>>> wn is None or "plaything" in {w for s in wn.hypernym_closure(wn.synsets("frisbee")[0].offset)
...                               for w in wn.synset(s).words}
True
"""

from __future__ import annotations

import mmap
import os
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

SEARCH_PATHS = ("/usr/share/wordnet", "/usr/local/share/wordnet", "/usr/share/wordnet/dict")

#: WordNet lexicographer files of nouns for physical things (wndb(5WN), lexnames).
PHYSICAL_LEXFILES = {
    3: "noun.Tops", 6: "noun.artifact", 13: "noun.food", 15: "noun.location",
    17: "noun.object", 20: "noun.plant", 21: "noun.possession", 27: "noun.substance",
}

# WordNet's detachment rules for nouns (morph.c).
_NOUN_SUFFIXES = (("s", ""), ("ses", "s"), ("xes", "x"), ("zes", "z"), ("ches", "ch"),
                  ("shes", "sh"), ("men", "man"), ("ies", "y"))
#: WordNet's detachment rules for verbs (morphy(7WN)): ending -> base ending.
_VERB_SUFFIXES = (("s", ""), ("ies", "y"), ("es", "e"), ("es", ""), ("ed", "e"), ("ed", ""),
                  ("ing", "e"), ("ing", ""))
#: WordNet's detachment rules for adjectives (morphy(7WN)); "bigger", "tidier" are in
#: adj.exc.
_ADJ_SUFFIXES = (("er", ""), ("est", ""), ("er", "e"), ("est", "e"))


@dataclass(frozen=True)
class Synset:
    """One noun synset: its byte offset (its id), lexicographer file, words and gloss."""

    offset: int
    lexfile: int
    words: tuple[str, ...]
    hypernyms: tuple[int, ...]
    gloss: str

    @property
    def name(self) -> str:
        """A readable id such as ``mug.n@03797390``."""
        return f"{self.words[0]}.n@{self.offset:08d}"

    @property
    def physical(self) -> bool:
        """Whether the synset names a physical thing (artifact, food, object, ...)."""
        return self.lexfile in PHYSICAL_LEXFILES


def _search(index: mmap.mmap, lemma: str) -> bytes | None:
    """The line of a sorted WordNet index file that begins with ``lemma``, or None."""
    key = lemma.encode("utf-8")
    lo, hi = 0, len(index)
    while lo < hi:
        mid = (lo + hi) // 2
        start = index.rfind(b"\n", 0, mid) + 1
        end = index.find(b"\n", start)
        if end < 0:
            end = len(index)
        line = index[start:end]
        word = b"" if line.startswith(b" ") else line.split(b" ", 1)[0]
        if word == key:
            return line
        if word < key:
            lo = end + 1
        else:
            hi = start
    return None


class WordNet:
    """WordNet's noun database in a directory, read on demand."""

    def __init__(self, root: str | Path) -> None:
        self.root = Path(root)
        index, data = self.root / "index.noun", self.root / "data.noun"
        if not index.is_file() or not data.is_file():
            raise FileNotFoundError(f"no WordNet noun database in {self.root}")
        self._index_file = open(index, "rb")  # noqa: SIM115 - kept open for the mmap
        self._data_file = open(data, "rb")  # noqa: SIM115
        self._index = mmap.mmap(self._index_file.fileno(), 0, access=mmap.ACCESS_READ)
        self._data = mmap.mmap(self._data_file.fileno(), 0, access=mmap.ACCESS_READ)
        self._synsets: dict[int, Synset] = {}
        self._lookups: dict[str, tuple[int, ...]] = {}
        self._pos_files: list[Any] = []
        self._pos_indexes: dict[str, mmap.mmap | None] = {}
        self._pos_exception_maps: dict[str, dict[str, list[str]]] = {}

    # ------------------------------------------------------------------ index
    def _index_line(self, lemma: str) -> bytes | None:
        return _search(self._index, lemma)

    def _pos_index(self, pos: str) -> mmap.mmap | None:
        """The index file of a part of speech (verb, adj, adv), opened on first use; None
        when it is missing."""
        if pos not in self._pos_indexes:
            path = self.root / f"index.{pos}"
            found = None
            if path.is_file():
                handle = open(path, "rb")  # noqa: SIM115 - kept open for the mmap
                self._pos_files.append(handle)
                found = mmap.mmap(handle.fileno(), 0, access=mmap.ACCESS_READ)
            self._pos_indexes[pos] = found
        return self._pos_indexes[pos]

    def is_verb(self, word: str) -> bool:
        """Whether ``word``, as said, is a verb's base form in WordNet (``index.verb``,
        read on first use; False when the file is missing)."""
        index = self._pos_index("verb")
        key = word.strip().lower().replace(" ", "_")
        return bool(key) and index is not None and _search(index, key) is not None

    def knows(self, word: str) -> bool:
        """Whether ``word`` is a word of WordNet in any part of speech, as said or
        inflected ("discarded", "thrown", "trashy", "cups", "lightest", "bigger")."""
        key = word.strip().lower()
        if not key:
            return False
        if self.base_forms(key):
            return True
        return any(self._in_pos(pos, key) for pos in ("verb", "adj", "adv"))

    def is_adjective_only(self, word: str) -> bool:
        """Whether ``word`` is an adjective, as said or inflected ("dusty", "heaviest",
        "chipped"), and neither a noun nor a verb's base form: it says what a thing is like,
        never what it is ("plastic", "coffee" and "clean" are not)."""
        key = word.strip().lower()
        return bool(key) and not self.base_forms(key) and not self.is_verb(key) \
            and self._in_pos("adj", key)

    def _in_pos(self, pos: str, key: str) -> bool:
        """Whether ``key`` is a word of the part of speech ``pos`` (verb, adj, adv), as
        said or inflected by WordNet's exceptions and detachment rules."""
        index = self._pos_index(pos)
        if index is None:
            return False
        forms = [key, *self._pos_exceptions(pos).get(key, [])]
        suffixes = {"verb": _VERB_SUFFIXES, "adj": _ADJ_SUFFIXES}.get(pos, ())
        forms += [key[:-len(suffix)] + ending for suffix, ending in suffixes
                  if key.endswith(suffix) and len(key) > len(suffix) + 1]
        return any(_search(index, form) is not None for form in forms)

    def _pos_exceptions(self, pos: str) -> dict[str, list[str]]:
        """WordNet's exception list of a part of speech (``noun.exc``, ``verb.exc`` ...):
        inflected form -> base forms, read on first use."""
        if pos not in self._pos_exception_maps:
            found: dict[str, list[str]] = {}
            path = self.root / f"{pos}.exc"
            if path.is_file():
                for line in path.read_text(encoding="utf-8").splitlines():
                    parts = line.split()
                    if len(parts) >= 2:
                        found[parts[0]] = parts[1:]
            self._pos_exception_maps[pos] = found
        return self._pos_exception_maps[pos]

    def offsets(self, lemma: str) -> tuple[int, ...]:
        """The noun synsets of an exact lemma (``tennis_ball``), most frequent sense first."""
        key = lemma.strip().lower().replace(" ", "_")
        cached = self._lookups.get(key)
        if cached is not None:
            return cached
        line = self._index_line(key) if key else None
        found: tuple[int, ...] = ()
        if line is not None:
            fields = line.decode("utf-8").split()
            synset_count, pointer_count = int(fields[2]), int(fields[3])
            first = 4 + pointer_count + 2
            found = tuple(int(x) for x in fields[first:first + synset_count])
        self._lookups[key] = found
        return found

    def has(self, lemma: str) -> bool:
        """Whether ``lemma`` is a noun in WordNet."""
        return bool(self.offsets(lemma))

    # ------------------------------------------------------------------- data
    def synset(self, offset: int) -> Synset:
        """The synset at a byte offset of ``data.noun``."""
        cached = self._synsets.get(offset)
        if cached is not None:
            return cached
        end = self._data.find(b"\n", offset)
        line = self._data[offset:end if end >= 0 else len(self._data)].decode("utf-8")
        body, _, gloss = line.partition(" | ")
        fields = body.split()
        lexfile = int(fields[1])
        word_count = int(fields[3], 16)
        words = tuple(fields[4 + 2 * i].lower().split("(")[0] for i in range(word_count))
        at = 4 + 2 * word_count
        pointer_count = int(fields[at])
        hypernyms = []
        for i in range(pointer_count):
            symbol, target, pos = fields[at + 1 + 4 * i: at + 4 + 4 * i]
            if symbol in ("@", "@i") and pos == "n":
                hypernyms.append(int(target))
        synset = Synset(offset, lexfile, words, tuple(hypernyms), gloss.strip())
        self._synsets[offset] = synset
        return synset

    def synsets(self, lemma: str) -> list[Synset]:
        """The noun synsets of ``lemma`` (exact form), most frequent first."""
        return [self.synset(o) for o in self.offsets(lemma)]

    def hypernym_closure(self, offset: int, max_depth: int = 12) -> dict[int, int]:
        """Every hypernym of a synset with its distance in steps (the synset itself at 0)."""
        depths = {offset: 0}
        frontier = [offset]
        for depth in range(1, max_depth + 1):
            following = []
            for current in frontier:
                for parent in self.synset(current).hypernyms:
                    if parent not in depths:
                        depths[parent] = depth
                        following.append(parent)
            if not following:
                break
            frontier = following
        return depths

    # -------------------------------------------------------------- morphology
    def base_forms(self, word: str) -> list[str]:
        """WordNet's noun base forms of ``word`` (``knives`` -> ``knife``), itself first
        when it is a noun; empty when WordNet has none."""
        word = word.lower()
        forms: list[str] = []
        if self.has(word):
            forms.append(word)
        for base in self._pos_exceptions("noun").get(word, []):
            if base not in forms:
                forms.append(base)
        for suffix, ending in _NOUN_SUFFIXES:
            if word.endswith(suffix) and len(word) > len(suffix) + 1:
                base = word[: len(word) - len(suffix)] + ending
                if base not in forms and self.has(base):
                    forms.append(base)
        return forms

    def close(self) -> None:
        """Release the files."""
        self._index.close()
        self._data.close()
        for index in self._pos_indexes.values():
            if index is not None:
                index.close()
        for handle in self._pos_files:
            handle.close()
        self._index_file.close()
        self._data_file.close()


def find_database() -> Path | None:
    """The first directory with WordNet's noun database, or ``None``."""
    candidates = [os.environ["HOMEKB_WORDNET"]] if os.environ.get("HOMEKB_WORDNET") else []
    candidates += list(SEARCH_PATHS)
    for candidate in candidates:
        path = Path(candidate)
        if (path / "index.noun").is_file() and (path / "data.noun").is_file():
            return path
    return None


@lru_cache(maxsize=1)
def default_wordnet() -> WordNet | None:
    """The installed WordNet (shared by the process), or ``None`` when there is none."""
    root = find_database()
    return WordNet(root) if root is not None else None


__all__ = ["PHYSICAL_LEXFILES", "Synset", "WordNet", "default_wordnet", "find_database"]
