"""Requests parsed step by step and kept by shape (homekb.kb.request_parser): the same
readings as the request parsed whole, each with its own words."""

from __future__ import annotations

import random
from pathlib import Path

import pytest
import yaml

from homekb.kb import request_grammar as grammar
from homekb.kb.request_grammar import (
    MAX_WORDS,
    EitherCorrection,
    NotUnderstood,
    corrected_readings,
    forget_parses,
    lex,
    parse,
    words,
)
from homekb.kb.request_parser import (
    MAX_READINGS,
    _parsed,
    combine,
    cut,
    fill,
    first_sets,
    parser,
    readings,
)

CORPUS = yaml.safe_load((Path(__file__).parent / "ask_corpus.yaml").read_text("utf-8"))
TEXTS = [entry["text"] for entry in CORPUS["requests"]
         if len(words(entry["text"])) <= MAX_WORDS]


def as_text(found: list[list]) -> list[list[str]]:
    return [[repr(clause) for clause in reading] for reading in found]


def whole(text: str) -> list[list[str]] | str:
    """The readings of the request parsed whole from ``start``, not cut into steps (of
    each request a correction may mean, "put the cup in the sink, no wait, the plate")."""
    try:
        tokens = lex(text)
    except EitherCorrection as either:
        try:
            return as_text(corrected_readings(either, _whole_readings))
        except NotUnderstood as exc:
            return f"none: {exc}"
    except NotUnderstood as exc:  # "..., no wait, ..." that takes back nothing clear
        return f"none: {exc}"
    try:
        return as_text(_whole_readings(tokens))
    except NotUnderstood as exc:
        return f"none: {exc}"


def _whole_readings(tokens: list[tuple[str, str]]) -> list[list]:
    try:
        trees = readings(tuple(kind for kind, _ in tokens), whole=True)
    except Exception as exc:  # noqa: BLE001 - lark's error: no reading
        # ("my hands are full, can you ...": the request after a statement)
        after = grammar.after_preamble(tokens, _whole_readings)
        if after is None:
            raise NotUnderstood(type(exc).__name__) from None
        return after
    phrases = [phrase for _, phrase in tokens]
    # (raises NotUnderstood on "... and which are not" after no state question)
    return [grammar.resolve_between(reading) for reading in combine(
        [[grammar._body(fill(tree, phrases)) for tree in trees]])]


def stepwise(text: str) -> list[list[str]] | str:
    try:
        return as_text(parse(text))
    except NotUnderstood:
        return "none"


def test_a_new_step_cuts_the_request_and_a_list_or_an_ellipsis_does_not():
    def parts(text: str) -> list[str]:
        return [" ".join(p for _, p in part) for part in cut(lex(text))]

    assert parts("bring me the cup and then recycle the can") == [
        "bring me the cup", "recycle the can"]
    assert parts("recycle a bottle and then a can") == ["recycle a bottle and then a can"]
    assert parts("bring me the cup and the plate") == ["bring me the cup and the plate"]
    assert parts("put the milk in the fridge and the cheese in the cupboard") == [
        "put the milk in the fridge and the cheese in the cupboard"]
    assert parts("recycle the cans and don't throw the bottle away") == [
        "recycle the cans", "do not throw the bottle away"]


def test_no_step_begins_as_an_item_does():
    """What makes the cut sound: after "and" or "then", an item and a step never begin
    with the same word class."""
    first = first_sets(parser().rules)
    assert {"DET", "WORD", "QUANT", "PRONOUN", "EVERYTHING"} <= first["item"]
    assert {"BRING", "PUT", "NEG", "WHERE", "TIDY", "THROW"} <= first["_step"]
    assert "BRING" not in first["item"] and "DET" not in first["_step"]
    assert not first["item"] & first["_step"]


@pytest.mark.parametrize("text", TEXTS)
def test_each_corpus_request_reads_as_when_parsed_whole(text):
    expected = whole(text)
    if isinstance(expected, str):
        assert stepwise(text) == "none"
    else:
        assert stepwise(text) == expected


def test_joined_corpus_requests_read_as_when_parsed_whole():
    rng = random.Random(3)
    readable = [t.rstrip("?.!") for t in TEXTS if not isinstance(whole(t), str)]
    checked = 0
    for _ in range(300):
        joiner = rng.choice([" and then ", " and ", ", then ", ", "])
        text = joiner.join(rng.choice(readable) for _ in range(rng.choice([2, 3])))
        if len(words(text)) > MAX_WORDS:
            continue
        expected = whole(text)
        if isinstance(expected, str):
            assert stepwise(text) == "none", text
            continue
        if len(expected) >= MAX_READINGS:
            continue  # capped: each side keeps its first readings, not the same ones
        # the same readings; in the order of the parts' product, not of lark's forest
        assert sorted(map(str, stepwise(text))) == sorted(map(str, expected)), text
        checked += 1
    assert checked >= 200


def test_a_request_of_a_shape_seen_before_keeps_its_own_words():
    forget_parses()
    cup = parse("bring me the cup from the counter")
    plate = parse("bring me the plate from the table")
    info = _parsed.cache_info()
    assert info.misses == 1 and info.hits == 1
    assert [c.objects[0].text for c in cup[0]] == ["the cup"]
    assert [(c.objects[0].text, c.source.text) for c in plate[0]] == [("the plate", "the table")]


def test_steps_of_one_shape_are_parsed_once():
    forget_parses()
    found = parse(" and ".join(["bring me the cup on the counter"] * 4))
    assert _parsed.cache_info().misses == 1
    assert [[c.intent for c in reading] for reading in found] == [["bring"] * 4]


@pytest.mark.parametrize("text, lost", [
    ("bring me the cup and then and bring the plate", "and"),
    ("put the cup and bring me the plate", "bring"),
    # a noun phrase alone is no request ("the cup, please" asks for it)
    ("the cup", "the"),
])
def test_a_request_not_understood_says_where_it_was_lost(text, lost):
    with pytest.raises(NotUnderstood, match=f"lost at '{lost}'"):
        parse(text)


def test_a_shape_that_does_not_parse_is_kept_too():
    forget_parses()
    for text in ("put the cup and bring me the plate", "put the mug and bring me the fork"):
        with pytest.raises(NotUnderstood, match="lost at 'bring'"):
            parse(text)
    info = _parsed.cache_info()
    assert info.misses == 2 and info.hits == 2  # the first part, then the whole request


@pytest.mark.parametrize(("rewrite", "said", "read"), [
    # a side after the noun is a position word before it, but not where a put goes
    (grammar._side_first, "what is in the drawer on the left", "what is in the left drawer"),
    (grammar._side_first, "put the cup on the left", "put the cup on the left"),
    (grammar._side_first, "put the cup in the sink and the plate on the right",
     "put the cup in the sink and the plate on the right"),
    (grammar._side_first, "bring me the cup on the left table",
     "bring me the cup on the left table"),
    (grammar._side_first, "the one on the left", "the one on the left"),
    (grammar._side_first, "what is on the left of the sink", "what is on the left of the sink"),
    # "one" of a place, after a position word only
    (grammar._place_one, "recycle the can on the left table and then the bottle on the right one",
     "recycle the can on the left table and then the bottle on the right table"),
    (grammar._place_one, "put the cups in the dishwasher one by one",
     "put the cups in the dishwasher one by one"),
    # "like" between commas is a filler; "I'd like" stays
    (grammar._like_said, "so , like , find the cup", "so , find the cup"),
    (grammar._like_said, "i would like the cup", "i would like the cup"),
    # a question asked of each place, with its own relation or another
    (grammar._each_place_asked, "how many cups are in the sink and the oven",
     "how many cups are in the sink and how many cups are in the oven"),
    (grammar._each_place_asked, "what is on the table and in the fridge",
     "what is on the table and what is in the fridge"),
    (grammar._each_place_asked, "how many cups are in the sink and the plates",
     "how many cups are in the sink and the plates"),
    # after a plural place a plural is another place; a filler after "are there" is skipped
    (grammar._each_place_asked, "how many cups are in the cupboards and the drawers",
     "how many cups are in the cupboards and how many cups are in the drawers"),
    (grammar._each_place_asked, "how many cups are there altogether in the sink and the oven",
     "how many cups are there altogether in the sink and how many cups are there altogether "
     "in the oven"),
    # a choice among things said as a yes-or-no question is asked as "which"
    (grammar._choice_first, "is the milk or the cheese heavier",
     "which is heavier , the milk or the cheese"),
    (grammar._choice_first, "is the cup or the plate closer to the sofa",
     "which is closer to the sofa , the cup or the plate"),
    (grammar._choice_first, "is the cup closer to the sofa or the fridge",
     "is the cup closer to the sofa or the fridge"),
    (grammar._choice_first, "is the milk in the fridge or the cupboard",
     "is the milk in the fridge or the cupboard"),
    # a noun phrase with "please" asks for it; a verb homekb lacks before a noun phrase stays
    (grammar._bare_request, "the milk , please", "bring me the milk , please"),
    (grammar._bare_request, "please , milk and cheese", "please , bring me milk and cheese"),
    (grammar._bare_request, "the milk", "the milk"),
    (grammar._bare_request, "please water the plants", "please water the plants"),
    (grammar._bare_request, "where is the milk please", "where is the milk please"),
])
def test_word_rewrites(rewrite, said, read):
    assert " ".join(rewrite(words(said))) == read
