"""Typing slips in a request's grammar words (kb/request_spelling.py)."""

from __future__ import annotations

import pytest

from homekb.kb.request_spelling import respelled, respellings, slips


@pytest.mark.parametrize("a, b, expected", [
    ("bring", "bring", 0),
    ("brign", "bring", 1),   # two letters swapped
    ("bing", "bring", 1),    # one left out
    ("bringg", "bring", 1),  # one added
    ("brong", "bring", 1),   # one changed
    ("thne", "then", 1),
    ("recylce", "recycle", 1),
    ("tset", "test", 1),
    ("abc", "cba", 2),
    ("", "put", 3),
])
def test_slips_count_letters_and_swaps(a, b, expected):
    assert slips(a, b) == expected == slips(b, a)


def never(_word):
    return False


def no_names(_word):
    return []


def test_a_word_one_slip_from_one_grammar_word_is_respelled():
    changes = respellings("brign me the milk and thne put it away", never, no_names)
    assert changes == [("brign", "bring"), ("thne", "then")]
    assert respelled("Brign me the milk", changes) == "bring me the milk"


def test_known_nouns_short_words_and_grammar_words_stay():
    known = {"milk", "cup"}.__contains__
    assert respellings("bring me the milk", known, no_names) == []
    assert respellings("brng teh cup", known, no_names) == [("brng", "bring")]  # 'teh' short


def test_of_two_grammar_words_as_near_the_one_with_more_letters_in_order_is_taken():
    # "whre" is one slip from "were" and from "where"
    assert respellings("whre is the milk", never, no_names) == [("whre", "where")]


def test_a_name_as_near_keeps_the_word_unless_asked_for_as_near():
    def teddy(_word):
        return ["teddy"]
    assert respellings("tiddy up", never, teddy) == []
    assert respellings("tiddy up", never, teddy, as_near=True) == [("tiddy", "tidy")]


def test_a_name_as_near_is_respelled_only_when_asked_and_a_nearer_one_never():
    # "grabb" is one slip from "grab"; a name spelled "grabbe" is as near, "grabb" nearer
    assert respellings("grabb the cup", never, no_names) == [("grabb", "grab")]
    assert respellings("grabb the cup", never, lambda _w: ["grabbe"], as_near=True) == \
        [("grabb", "grab")]
    assert respellings("grabb the cup", never, lambda _w: ["grabb"], as_near=True) == []
