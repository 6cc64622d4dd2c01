"""Grounding noun phrases to ontology classes and map individuals (homekb.kb.grounding)."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from homekb.kb.errors import InputError, UnknownTermError
from homekb.kb.grounding import (
    FURNITURE,
    ROOMS,
    analyse,
    ground,
    ground_individual,
    ground_or_fail,
    lexicon,
)
from homekb.kb.maps import open_kb
from homekb.kb.namespaces import HOMEKB, KNOWROB, local_name, short
from homekb.kb.store import KnowledgeBase
from homekb.kb.wordnet import default_wordnet

CORPUS = yaml.safe_load((Path(__file__).parent / "grounding_corpus.yaml").read_text())
HAS_WORDNET = default_wordnet() is not None
needs_wordnet = pytest.mark.skipif(not HAS_WORDNET, reason="WordNet (wordnet-base) not installed")


@pytest.fixture(scope="module")
def kb() -> KnowledgeBase:
    return KnowledgeBase()


@pytest.fixture(scope="module")
def demo() -> KnowledgeBase:
    return open_kb(["demo"])


def top(kb: KnowledgeBase, phrase: str, within=None) -> str | None:
    found = ground(kb, phrase, within)
    return short(str(found[0].cls)) if found else None


def test_corpus_is_large_enough() -> None:
    assert len(CORPUS["phrases"]) >= 80


def test_corpus_accuracy(kb: KnowledgeBase) -> None:
    phrases = [p for p in CORPUS["phrases"] if HAS_WORDNET or not p.get("wordnet")]
    misses = [(p["text"], top(kb, p["text"])) for p in phrases
              if top(kb, p["text"]) not in p["expect"]]
    accuracy = 1 - len(misses) / len(phrases)
    assert accuracy >= 0.9, misses


@pytest.mark.parametrize("phrase", CORPUS["unknown"])
def test_unknown_phrases_ground_to_nothing(kb: KnowledgeBase, phrase: str) -> None:
    assert ground(kb, phrase) == []


def test_water_bottle_is_a_bottle(kb: KnowledgeBase) -> None:
    found = ground(kb, "the water bottle")
    assert found[0].cls == KNOWROB.DrinkingBottle  # "water bottle" is its altLabel
    assert found[0].confidence == pytest.approx(0.95)
    # the one-way Bottle class is the head noun's reading, lower
    bottle = next(g for g in found if g.cls == HOMEKB.Bottle)
    assert bottle.confidence < found[0].confidence
    assert "head noun 'bottle'" in bottle.reason


def test_coffee_mug_is_a_mug(kb: KnowledgeBase) -> None:
    found = ground(kb, "coffee mug")
    assert found[0].cls == KNOWROB.DrinkingMug
    assert "coffee mug" in found[0].reason


def test_tennis_ball_gets_nearest_classes_with_confidence(kb: KnowledgeBase) -> None:
    found = ground(kb, "my tennis ball")
    assert found[0].cls == KNOWROB.Ball
    assert 0 < found[0].confidence <= 1
    assert found[0].reason


def test_plural_and_inflection(kb: KnowledgeBase) -> None:
    found = ground(kb, "spatulas")
    assert found[0].cls == KNOWROB.Spatula
    assert found[0].confidence < 1.0
    assert "inflected" in found[0].reason


def test_compound_head_costs_confidence(kb: KnowledgeBase) -> None:
    plain, golf = ground(kb, "ball")[0], ground(kb, "golf ball")[0]
    assert golf.cls == plain.cls == KNOWROB.Ball
    assert golf.confidence < plain.confidence
    assert "head noun 'ball'" in golf.reason


def test_colour_adjective_costs_little(kb: KnowledgeBase) -> None:
    red = ground(kb, "red cup")[0]
    assert red.cls == KNOWROB.Cup and red.confidence >= 0.95


def test_measure_of_content(kb: KnowledgeBase) -> None:
    found = ground(kb, "a cup of tea")
    assert found[0].cls == KNOWROB["Tea-Beverage"]
    assert any(g.cls == KNOWROB.Cup for g in found)


def test_within_limits_the_classes(kb: KnowledgeBase) -> None:
    assert top(kb, "toilet", FURNITURE) == "homekb:Toilet"
    assert top(kb, "toilet", ROOMS) == "knowrob:BathRoom"


@needs_wordnet
def test_wordnet_nearest_class_with_reason(kb: KnowledgeBase) -> None:
    found = ground(kb, "frisbee")
    assert found[0].cls == KNOWROB.Toy
    assert found[0].confidence < 0.9
    assert "WordNet" in found[0].reason and "plaything" in found[0].reason


@needs_wordnet
def test_wordnet_senses_are_anchored(kb: KnowledgeBase) -> None:
    # "plate" is anchored at the dish sense, so a metal sheet is no dinner plate
    assert all(g.cls != KNOWROB.DinnerPlate for g in ground(kb, "chopping board"))


def test_associated_class_is_flagged(kb: KnowledgeBase) -> None:
    found = ground(kb, "toothbrush holder")
    assert found[0].cls == HOMEKB.Toothbrush
    assert found[0].confidence <= 0.35
    assert "associated, not a kind" in found[0].reason


def test_unknown_word_says_why(kb: KnowledgeBase) -> None:
    analysis = analyse(kb, "xyzzy")
    assert analysis.groundings == [] and "xyzzy" in analysis.note
    with pytest.raises(UnknownTermError):
        ground_or_fail(kb, "xyzzy")
    with pytest.raises(InputError):
        ground_or_fail(kb, "   ")


def test_close_spelling_is_a_weak_guess(kb: KnowledgeBase) -> None:
    found = ground(kb, "mugg")
    assert found and found[0].cls == KNOWROB.DrinkingMug
    assert found[0].confidence < 0.5 and "spelled like" in found[0].reason


def test_ontology_only_grounding_without_wordnet(kb: KnowledgeBase) -> None:
    assert ground(kb, "coffee mugs", wordnet=False)[0].cls == KNOWROB.DrinkingMug
    assert ground(kb, "frisbee", wordnet=False) == []


def test_lexicon_is_cached(kb: KnowledgeBase) -> None:
    assert lexicon(kb) is lexicon(kb)


# ------------------------------------------------------------------ individuals
def names(candidates) -> list[str]:
    return [short(str(c.iri)) for c in candidates]


def test_individual_by_label(demo: KnowledgeBase) -> None:
    found = ground_individual(demo, "the cutlery drawer")
    assert names(found)[0] == "knowrob:Drawer50"
    assert found[0].confidence == 1.0
    assert names(ground_individual(demo, "milk"))[0] == "knowrob:CowsMilk-Product101"
    # a KB name with a hyphen, as the map spells it
    assert names(ground_individual(demo, "CowsMilk-Product101")) == \
        ["knowrob:CowsMilk-Product101"]


def test_individual_by_class_and_relation(demo: KnowledgeBase) -> None:
    assert names(ground_individual(demo, "the cup in the dishwasher")) == ["knowrob:Cup34"]
    assert names(ground_individual(demo, "the cup on the coffee table")) == ["knowrob:Cup114"]
    assert names(ground_individual(demo, "the book on the sofa")) == ["knowrob:Book111"]


def test_individual_in_a_room(demo: KnowledgeBase) -> None:
    found = names(ground_individual(demo, "the cup in the living room"))
    assert found == ["knowrob:Cup114"]


def test_individual_position_word(demo: KnowledgeBase) -> None:
    drawers = ground_individual(demo, "the top drawer")
    assert drawers[0].confidence > drawers[1].confidence
    z = {c.iri: demo.pose(c.iri)[2, 3] for c in drawers}
    assert z[drawers[0].iri] == max(z.values())


def test_individual_directional_relation(demo: KnowledgeBase) -> None:
    from homekb.kb.directional import pairs

    found = ground_individual(demo, "the drawer left of the fridge")
    for candidate in found:
        assert pairs(demo, KNOWROB.toTheLeftOf, candidate.iri, KNOWROB.Refrigerator20)
    right = ground_individual(demo, "the drawer right of the fridge")
    assert {c.iri for c in right}.isdisjoint({c.iri for c in found})


def test_individual_colour(demo: KnowledgeBase) -> None:
    from rdflib import Literal

    demo.tell(KNOWROB.Cup114, KNOWROB.mainColorOfObject, Literal("0.9 0.1 0.1 1"))
    try:
        found = ground_individual(demo, "the red cup")
        assert names(found)[0] == "knowrob:Cup114"
        assert found[0].confidence > found[1].confidence
    finally:
        demo.forget(KNOWROB.Cup114, KNOWROB.mainColorOfObject)


def test_individual_nothing_matches(demo: KnowledgeBase) -> None:
    assert ground_individual(demo, "the dog") == []
    assert ground_individual(demo, "the cup in the oven") == []


def test_a_label_that_names_the_kind_leaves_the_others_of_it_below(demo: KnowledgeBase) -> None:
    # Cupboard40 is labelled "cupboard", Cupboard90 "wall cupboard": both are cupboards,
    # the labelled one first; a wall cupboard is a cupboard, not the other way round
    found = {local_name(str(c.iri)): c.confidence
             for c in ground_individual(demo, "the cupboard")}
    assert found == {"Cupboard40": 1.0, "Cupboard90": 0.9}
    assert names(ground_individual(demo, "the wall cupboard")) == ["knowrob:Cupboard90"]
    # a compound other name of a class ("cutlery drawer") does not make every drawer one
    assert names(ground_individual(demo, "the cutlery drawer")) == ["knowrob:Drawer50"]
    # a stated place "in the cupboard" is the one so labelled, "in the cupboards" both
    assert names(ground_individual(demo, "the cup in the cupboard")) == ["knowrob:Cup46"]
    assert sorted(names(ground_individual(demo, "the cups in the cupboards"))) == [
        "knowrob:Cup46", "knowrob:Cup94", "knowrob:Cup95"]
