"""Parses kept by shape (homekb.kb.request_grammar): the words of a request of a shape
parsed before are its own, and its readings are those a fresh parse gives."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from homekb.kb.request_grammar import NotUnderstood, _shape_readings, forget_parses, parse

CORPUS = yaml.safe_load((Path(__file__).parent / "ask_corpus.yaml").read_text("utf-8"))


def readings(text: str) -> list[list[str]]:
    return [[repr(clause) for clause in reading] for reading in parse(text)]


def test_a_request_of_a_shape_seen_before_keeps_its_own_words():
    forget_parses()
    cup = parse("bring me the cup from the counter")
    plate = parse("bring me the plate from the table")
    info = _shape_readings.cache_info()
    assert info.misses == 1 and info.hits == 1
    assert [c.objects[0].text for c in cup[0]] == ["the cup"]
    assert [(c.objects[0].text, c.source.text) for c in plate[0]] == [("the plate", "the table")]


def test_kept_readings_equal_fresh_ones_over_the_corpus():
    texts = [entry["text"] for entry in CORPUS["requests"]]
    forget_parses()
    warm = {}
    for text in texts + texts:  # the second time round, every shape is kept
        try:
            warm[text] = readings(text)
        except NotUnderstood as exc:
            warm[text] = str(exc)
    assert _shape_readings.cache_info().hits >= len(texts)
    for text in texts:
        forget_parses()
        try:
            fresh = readings(text)
        except NotUnderstood as exc:
            fresh = str(exc)
        assert warm[text] == fresh, text


@pytest.mark.parametrize("text, lost", [
    ("bring me the cup and then and bring the plate", "and"),
    ("put the cup and bring me the plate", "bring"),
])
def test_a_request_not_understood_says_where_it_was_lost(text, lost):
    with pytest.raises(NotUnderstood, match=f"lost at '{lost}'"):
        parse(text)
