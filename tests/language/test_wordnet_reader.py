"""homekb's reader of the WordNet noun database on disk (homekb.kb.wordnet)."""

from __future__ import annotations

import pytest

from homekb.kb.wordnet import WordNet, default_wordnet

wn = default_wordnet()
pytestmark = pytest.mark.skipif(wn is None, reason="WordNet (wordnet-base) not installed")


def test_lookup_and_sense_order() -> None:
    senses = wn.synsets("mug")
    assert len(senses) == 4
    assert any(s.words == ("mug",) and s.physical for s in senses)
    assert wn.synsets("tennis_ball")[0].gloss.startswith("ball about the size")
    assert wn.synsets("no_such_word_here") == []


def test_binary_search_finds_first_and_last_entries() -> None:
    assert wn.has("'hood")  # the first lemma after the licence header
    assert wn.has("zygote")


def test_hypernyms() -> None:
    frisbee = wn.synsets("frisbee")[0]
    closure = wn.hypernym_closure(frisbee.offset)
    words = {w for offset in closure for w in wn.synset(offset).words}
    assert {"plaything", "toy", "artifact", "entity"} <= words
    assert closure[frisbee.offset] == 0


def test_base_forms() -> None:
    assert wn.base_forms("knives") == ["knife"]
    assert wn.base_forms("dishes") == ["dish"]
    assert wn.base_forms("children") == ["child"]
    assert wn.base_forms("glasses")[:2] == ["glasses", "glass"]
    assert wn.base_forms("xyzzy") == []


def test_verbs_from_the_verb_index() -> None:
    assert wn.is_verb("feed") and wn.is_verb("cook") and wn.is_verb("zip")
    assert not wn.is_verb("cupboard") and not wn.is_verb("brign") and not wn.is_verb("")


def test_words_of_any_part_of_speech_inflected_or_not() -> None:
    for word in ("discarded", "thrown", "taken", "moved", "trashy", "loud", "gone", "cups"):
        assert wn.knows(word), word
    for word in ("brign", "plese", "thne", "recylce", ""):
        assert not wn.knows(word), word


def test_without_a_verb_index_nothing_is_a_verb(tmp_path) -> None:
    for name in ("index.noun", "data.noun"):
        (tmp_path / name).write_bytes((wn.root / name).read_bytes())
    nouns_only = WordNet(tmp_path)
    assert nouns_only.has("cup") and not nouns_only.is_verb("feed")
    nouns_only.close()


def test_missing_directory(tmp_path) -> None:
    with pytest.raises(FileNotFoundError):
        WordNet(tmp_path)
