"""Typing slips in a request's grammar words (kb/request_spelling.py)."""

from __future__ import annotations

import pytest

from homekb.kb.request_spelling import choices, respelled, respellings, slips, within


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


def test_within_rules_out_by_length_and_letters_as_slips_would():
    assert within("brign", "bring", 1) == 1
    assert within("bring", "brought", 1) is None  # two letters longer
    assert within("abcd", "wxyz", 2) is None  # no letter shared
    assert within("thne", "then", 1) == 1


def never(_word):
    return False


def no_names(_length):
    return []


def names(*said):
    """The names callback of respellings: the names said, by length."""
    return lambda length: [n for n in said if len(n) == length]


def test_a_word_one_slip_from_grammar_words_may_be_each_nearest_first():
    options = respellings("brign me the milk and thne put it away", never, no_names)
    # "thne" is one slip from "the" and from "then": both, more letters in order first
    assert options == [("brign", ["bring"]), ("thne", ["the", "then"])]
    tried = list(choices(options))
    assert tried == [[("brign", "bring"), ("thne", "the")], [("brign", "bring"), ("thne", "then")]]
    assert respelled("Brign me the milk", tried[0][:1]) == "bring me the milk"


def test_known_words_and_grammar_words_stay():
    known = {"milk", "cup", "teh"}.__contains__
    assert respellings("bring me the milk", known, no_names) == []
    assert respellings("brng teh cup", known, no_names) == [("brng", ["bring"])]
    assert respellings("br teh cup", never, no_names) == [("teh", ["the"])]  # 'br' short


def test_of_two_grammar_words_as_near_the_one_with_more_letters_in_order_is_first():
    # "whre" is one slip from "were" and from "where"
    assert respellings("whre is the milk", never, no_names) == [("whre", ["where", "were"])]


def test_a_name_as_near_keeps_the_word_unless_asked_for_as_near():
    teddy = names("teddy")
    assert respellings("tiddy up", never, teddy) == []
    assert respellings("tiddy up", never, teddy, as_near=True) == [("tiddy", ["tidy"])]


def test_a_name_as_near_is_respelled_only_when_asked_and_a_nearer_one_never():
    # "grabb" is one slip from "grab"; a name spelled "grabbe" is as near, "grabb" nearer
    assert respellings("grabb the cup", never, no_names) == [("grabb", ["grab"])]
    assert respellings("grabb the cup", never, names("grabbe"), as_near=True) == \
        [("grabb", ["grab"])]
    assert respellings("grabb the cup", never, names("grabb"), as_near=True) == []


def test_choices_are_bounded():
    options = [(f"w{k}", ["a", "b"]) for k in range(6)]  # 64 combinations
    assert len(list(choices(options))) == 8
