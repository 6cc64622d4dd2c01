"""Storage places as KnowRob defines them, on KnowRob's object fixture and synthetic maps."""

from pathlib import Path

import pytest
from rdflib import RDF, Namespace

from homekb.kb.namespaces import KNOWROB
from homekb.kb.storage import storage_classes_for, storage_places, storage_reasons
from homekb.kb.store import KnowledgeBase

DATA = Path(__file__).resolve().parents[2].parent / "shared" / "data"
FIXTURE = DATA / "knowrob" / "test_knowrob_objects.owl"
TEST = Namespace("http://knowrob.org/kb/test_knowrob_objects.owl#")


@pytest.fixture(scope="module")
def fixture_kb():
    if not FIXTURE.exists():
        pytest.skip(f"shared data not found at {FIXTURE}")
    from homekb.kb.maps import open_kb

    return open_kb([str(FIXTURE)])


def test_knowrob_object_fixture_answers(fixture_kb):
    kb = fixture_kb
    assert storage_reasons(kb, TEST.Dishwasher1, TEST.Cup1) == [KNOWROB.FoodVessel]
    assert storage_reasons(kb, TEST.Dishwasher1, TEST.Cup2) == [KNOWROB.FoodVessel]
    assert storage_reasons(kb, TEST.Dishwasher1, KNOWROB.FoodVessel) == [KNOWROB.FoodVessel]
    assert (TEST.Dishwasher1, KNOWROB.FoodVessel) in storage_places(kb, TEST.Cup1)


def test_refrigerator_stores_perishables_not_cups():
    kb = KnowledgeBase()
    for name, cls in (("Fridge1", KNOWROB.Refrigerator), ("Cup1", KNOWROB.Cup),
                      ("Milk1", KNOWROB.Buttermilk), ("Drawer1", KNOWROB.Drawer),
                      ("Fork1", KNOWROB.DinnerFork), ("Cupboard1", KNOWROB.Cupboard)):
        kb.tell(KNOWROB[name], RDF.type, cls)
    assert storage_reasons(kb, KNOWROB.Fridge1, KNOWROB.Cup1) == []
    assert storage_reasons(kb, KNOWROB.Fridge1, KNOWROB.Milk1) == [KNOWROB.Perishable]
    # a drawer stores FoodUtensil or FoodVessel: a union, each member a reason
    assert storage_reasons(kb, KNOWROB.Drawer1, KNOWROB.Fork1) == [KNOWROB.FoodUtensil]
    assert storage_reasons(kb, KNOWROB.Drawer1, KNOWROB.Cup1) == [KNOWROB.FoodVessel]
    places = {place for place, _ in storage_places(kb, KNOWROB.Cup1)}
    assert places == {KNOWROB.Drawer1, KNOWROB.Cupboard1}
    kinds = {cls for cls, _ in storage_classes_for(kb, KNOWROB.Milk1)}
    assert KNOWROB.Refrigerator in kinds and KNOWROB.Cupboard not in kinds


def test_knowrob_object_fixture_answers_in_prolog(fixture_kb):
    from homekb.kb.prolog import prolog_query

    def ask(query, **bindings):
        return prolog_query(fixture_kb, query, bindings=bindings)

    assert len(ask("storagePlaceFor(S, O)", S=TEST.Dishwasher1, O=TEST.Cup1)) == 1
    assert len(ask("storagePlaceFor(S, O)", S=TEST.Dishwasher1, O=TEST.Cup2)) == 1
    assert len(ask("storagePlaceFor(S, knowrob:'FoodVessel')", S=TEST.Dishwasher1)) == 1
    [answer] = ask("storagePlaceForBecause(S, O, R)", S=TEST.Dishwasher1, O=TEST.Cup1)
    assert answer["R"] == str(KNOWROB.FoodVessel)
    assert ask("storagePlaceFor(S, O)", S=TEST.Cup1, O=TEST.Dishwasher1) == []


def test_python_and_prolog_storage_rules_agree_on_the_demo_home():
    from homekb.kb.maps import open_kb
    from homekb.kb.prolog import prolog_query

    kb = open_kb(["demo"])
    for obj in (KNOWROB.Cup67, KNOWROB.Cheese25, KNOWROB.DinnerFork54, KNOWROB.Book111):
        python = {(str(p), str(r)) for p, r in storage_places(kb, obj)}
        prolog = {(s["S"], s["R"]) for s in prolog_query(
            kb, "storagePlaceForBecause(S, O, R)", bindings={"O": obj})}
        assert python == prolog and python, obj
