"""Search priors: section 4's P_env by hand, the fuzzy similarity table, Lidstone, data.

The small home has one landmark of each of section 4's classes (Bed, Chair, Couch,
Table, TV) on a line, so that their footprint centres are 0.8 m (within 1 m), 2.0 m
and 2.8 m (between 1 and 3 m) and more than 3 m apart; the isOn priors are set by hand
and the isNear priors are the paper's table.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from rdflib import URIRef

from homekb.kb.homefile import compile_home
from homekb.kb.maps import open_kb
from homekb.kb.namespaces import HOMEKB, KNOWROB
from homekb.kb.storage import storage_classes_for
from homekb.kb.store import KnowledgeBase
from homekb.planning import priors_build
from homekb.planning.priors import (
    LEVEL_VALUE,
    SIMILARITY,
    ClassKnowledge,
    PriorModel,
    environment_prior,
    lidstone,
    memberships_of,
    room_purposes,
    sdf,
    similarity,
)

DATA = Path(__file__).resolve().parents[2].parent / "shared" / "data"
NS = "http://homekb.org/tests/section4#"
BED, CHAIR, COUCH, TABLE, TV = (URIRef(NS + n) for n in ("Bed1", "Chair1", "Couch1", "Table1",
                                                         "TV1"))
CLASSES = {BED: KNOWROB["Bed-PieceOfFurniture"], CHAIR: KNOWROB["Chair-PieceOfFurniture"],
           COUCH: KNOWROB["Sofa-PieceOfFurniture"], TABLE: HOMEKB.Table,
           TV: KNOWROB.TelevisionSet}
BACKPACK, BOTTLE, CUP = HOMEKB.Backpack, HOMEKB.Bottle, KNOWROB.Cup
REMOTE, PHONE = HOMEKB.RemoteControl, KNOWROB.CellularTelephone
#: Section 4's isNear priors, columns Bed, Chair, Couch, Table, TV.
NEAR = {BACKPACK: (.095, .466, .109, .193, .137), BOTTLE: (.042, .351, .087, .423, .097),
        CUP: (.024, .313, .077, .496, .091), REMOTE: (.057, .253, .332, .100, .258),
        PHONE: (.063, .360, .108, .282, .186)}
ORDER = (BED, CHAIR, COUCH, TABLE, TV)
#: Hand-set isOn priors, same columns.
ON = {REMOTE: (.05, .10, .30, .20, .35), CUP: (.02, .08, .05, .60, .25),
      BACKPACK: (.30, .40, .10, .15, .05), BOTTLE: (.05, .15, .05, .55, .20),
      PHONE: (.20, .20, .25, .25, .10)}

HOME = """\
homekb: 1
namespace: http://homekb.org/tests/section4#
map: Section4Home
rooms:
  - {name: Room1, class: homekb:LivingRoom, box: {x: [0, 16], y: [0, 4]}}
furniture:
  - {name: Bed1, class: Bed-PieceOfFurniture, pose: {x: 1.0, y: 2.0}, size: [0.6, 0.6, 0.5]}
  - {name: Chair1, class: Chair-PieceOfFurniture, pose: {x: 1.8, y: 2.0}, size: [0.6, 0.6, 0.5]}
  - {name: Couch1, class: Sofa-PieceOfFurniture, pose: {x: 3.8, y: 2.0}, size: [0.6, 0.6, 0.5]}
  - {name: TV1, class: TelevisionSet, pose: {x: 9.0, y: 2.0}, size: [0.6, 0.6, 0.5]}
  - {name: Table1, class: homekb:Table, pose: {x: 14.0, y: 2.0}, size: [0.6, 0.6, 0.5]}
"""


def _table(values: dict) -> dict:
    return {obj: {CLASSES[lm]: v for lm, v in zip(ORDER, row, strict=True)}
            for obj, row in values.items()}


@pytest.fixture(scope="module")
def home() -> KnowledgeBase:
    kb = KnowledgeBase()
    triples, _ = compile_home(kb, HOME, "<section 4 home>")
    kb.add_triples(triples)
    return kb


def model_of(kb: KnowledgeBase) -> PriorModel:
    return PriorModel(kb, on_table=_table(ON), near_table=_table(NEAR))


def test_spatial_decay_and_lidstone_values():
    assert sdf(0.0) == 1.0 and sdf(1.0) == 1.0
    assert sdf(2.0) == pytest.approx(0.75)
    assert sdf(2.8) == pytest.approx(1 - 0.9 ** 2)
    assert sdf(3.0) == pytest.approx(0.0) and sdf(3.01) == 0.0
    # (N(O and L) + v) / (N(O) + v d), v = 0.5
    assert lidstone(22, 100, 26) == pytest.approx(22.5 / 113)
    assert lidstone(0, 100, 26) == pytest.approx(0.5 / 113)
    assert sum(lidstone(n, 10, 4) for n in (4, 3, 3, 0)) == pytest.approx(1.0)


def test_fuzzy_similarity_table_is_section_3s():
    expected = {("LOW", "LOW"): "HIGH", ("LOW", "MEDIUM"): "MEDIUM", ("LOW", "HIGH"): "LOW",
                ("MEDIUM", "LOW"): "MEDIUM", ("MEDIUM", "MEDIUM"): "HIGH",
                ("MEDIUM", "HIGH"): "MEDIUM", ("HIGH", "LOW"): "LOW",
                ("HIGH", "MEDIUM"): "MEDIUM", ("HIGH", "HIGH"): "HIGH"}
    assert SIMILARITY == expected
    assert all(similarity(a.lower(), b) == v for (a, b), v in expected.items())
    assert LEVEL_VALUE == {"LOW": 1 / 6, "MEDIUM": 1 / 2, "HIGH": 5 / 6}


def test_environment_prior_core_by_hand():
    d = np.array([[0, 0.8, 5.0], [0.8, 0, 2.0], [5.0, 2.0, 0]])
    p_on, p_near = np.array([0.2, 0.3, 0.5]), np.array([0.1, 0.4, 0.2])
    score = environment_prior(p_on, p_near, d, normalise=False)
    assert score == pytest.approx([0.2 + 0.5 * 0.4, 0.3 + 0.5 * (0.1 + 0.75 * 0.2),
                                   0.5 + 0.5 * 0.75 * 0.4])
    assert environment_prior(p_on, p_near, d) == pytest.approx(score / score.sum())


def test_section_4_priors_by_hand(home):
    model = model_of(home)
    prior = model.prior(REMOTE)
    s08, s20, s28 = 1.0, 0.75, 1 - 0.9 ** 2  # SDF of the three short distances
    near = dict(zip(ORDER, NEAR[REMOTE], strict=True))
    on = dict(zip(ORDER, ON[REMOTE], strict=True))
    by_hand = {
        BED: on[BED] + 0.5 * (near[CHAIR] * s08 + near[COUCH] * s28),
        CHAIR: on[CHAIR] + 0.5 * (near[BED] * s08 + near[COUCH] * s20),
        COUCH: on[COUCH] + 0.5 * (near[BED] * s28 + near[CHAIR] * s20),
        TV: on[TV],          # more than 3 m from everything
        TABLE: on[TABLE],
    }
    total = sum(by_hand.values())
    for landmark, value in by_hand.items():
        assert prior.score(landmark) == pytest.approx(value, abs=1e-12)
        assert prior.value(landmark) == pytest.approx(value / total, abs=1e-12)
    assert sum(prior.values) == pytest.approx(1.0)
    # every object of the table: the same formula
    for obj in NEAR:
        p = model.prior(obj)
        o = dict(zip(ORDER, ON[obj], strict=True))
        n = dict(zip(ORDER, NEAR[obj], strict=True))
        assert p.score(CHAIR) == pytest.approx(o[CHAIR] + 0.5 * (n[BED] + n[COUCH] * s20))


def test_moving_the_table_next_to_the_tv_raises_its_remote_prior(home):
    before = model_of(home).prior(REMOTE)
    old = home.pose(TABLE)
    moved = old.copy()
    moved[:3, 3] = (9.6, 2.0, old[2, 3])  # 0.6 m from the TV, 5.8 m from the couch
    home.set_pose(TABLE, moved)
    try:
        after = model_of(home).prior(REMOTE)
        tv_near = NEAR[REMOTE][ORDER.index(TV)]
        table_near = NEAR[REMOTE][ORDER.index(TABLE)]
        assert after.score(TABLE) - before.score(TABLE) == pytest.approx(0.5 * tv_near)
        assert after.score(TV) - before.score(TV) == pytest.approx(0.5 * table_near)
        assert after.value(TABLE) > before.value(TABLE)
        for other in (BED, CHAIR, COUCH):
            assert after.score(other) == pytest.approx(before.score(other))
    finally:
        home.set_pose(TABLE, old)


def test_instance_counts_share_a_class_prior():
    text = HOME.replace("  - {name: Table1", "  - {name: Table2, class: homekb:Table, "
                        "pose: {x: 14.0, y: 0.8}, size: [0.6, 0.6, 0.5]}\n  - {name: Table1")
    kb = KnowledgeBase()
    kb.add_triples(compile_home(kb, text, "<two tables>")[0])
    prior = PriorModel(kb, on_table=_table(ON)).prior(REMOTE)
    table2 = URIRef(NS + "Table2")
    # two tables share the table's isOn prior (and are 1.2 m apart: each is near the other)
    assert prior.p_on[prior.landmarks.index(TABLE)] == pytest.approx(0.20 / 2)
    assert prior.score(TABLE) == pytest.approx(0.10 + 0.5 * 0.10 * sdf(1.2))
    assert prior.score(table2) == pytest.approx(prior.score(TABLE))


def test_memberships_and_room_purposes_come_from_the_ontology(home):
    members, source = memberships_of(home, KNOWROB.CellularTelephone)
    assert members == {"Entertainment": "HIGH", "Work": "HIGH", "Hygiene": "LOW",
                       "Consumable": "LOW", "Essentials": "HIGH"}
    assert source == KNOWROB.CellularTelephone
    # an unannotated subclass inherits from the nearest annotated superclass
    inherited, _ = memberships_of(home, KNOWROB.Cup)
    assert inherited["Consumable"] == "HIGH"
    assert room_purposes(home, KNOWROB.BathRoom) == ("Hygiene",)
    assert room_purposes(home, KNOWROB.StorageRoom) == ("Consumable", "Essentials")
    assert room_purposes(home, None) == ("Entertainment", "Work", "Hygiene", "Consumable",
                                         "Essentials")


def test_bulk_storage_rule_agrees_with_the_storage_module(home):
    knowledge = ClassKnowledge.of(home)
    for cls in (KNOWROB.Cup, HOMEKB.RemoteControl, KNOWROB["CowsMilk-Product"], HOMEKB.Bottle,
                HOMEKB.Backpack):
        assert sorted(knowledge.storage(cls)) == sorted(storage_classes_for(home, cls))


TDP_HOME = """\
homekb: 1
namespace: http://homekb.org/tests/tdp#
rooms:
  - {name: Bath1, class: BathRoom, box: {x: [0, 3], y: [0, 3]}}
  - {name: Living1, class: homekb:LivingRoom, box: {x: [3, 8], y: [0, 3]}}
  - {name: Kitchen1, class: Kitchen, box: {x: [8, 12], y: [0, 3]}}
furniture:
  - {name: Sink1, class: Sink, pose: {x: 0.5, y: 2.6, facing: -90},
     size: [0.5, 0.6, 0.85]}
  - {name: Toilet1, class: homekb:Toilet, pose: {x: 2.4, y: 2.6, facing: -90},
     size: [0.6, 0.4, 0.45]}
  - {name: Sofa1, class: Sofa-PieceOfFurniture, pose: {x: 5.5, y: 2.5, facing: -90},
     size: [0.9, 2.0, 0.45]}
  - {name: Coffee1, class: CoffeeTable-PieceOfFurniture, pose: {x: 5.5, y: 1.0},
     size: [0.6, 1.1, 0.45]}
  - {name: Counter1, class: CounterTop, pose: {x: 10, y: 2.7, z: 0.88, facing: -90},
     size: [0.6, 2.0, 0.04]}
  - {name: Table1, class: KitchenTable, pose: {x: 10, y: 1.0}, size: [0.8, 1.2, 0.75]}
"""


def test_task_driven_prior_sends_a_toothbrush_to_the_bathroom():
    kb = KnowledgeBase()
    kb.add_triples(compile_home(kb, TDP_HOME, "<tdp home>")[0])
    model = PriorModel(kb)
    prior = model.prior("toothbrush")
    assert prior.target.cls == HOMEKB.Toothbrush and not prior.target.known
    assert "task_driven" in prior.parts
    mass = {}
    for landmark, value in prior.as_dict().items():
        room = model.rooms[model.index[landmark]]
        mass[room] = mass.get(room, 0.0) + value
    assert max(mass, key=mass.get) == URIRef("http://homekb.org/tests/tdp#Bath1")
    bath = URIRef("http://homekb.org/tests/tdp#Bath1")
    # D* in the bathroom: dictionary objects whose Hygiene membership is the toothbrush's
    chosen = prior.similar[bath]
    assert chosen and all(memberships_of(kb, d)[0]["Hygiene"] == "HIGH" for d in chosen)
    # a dictionary object gets no task-driven prior
    assert "task_driven" not in model.prior("remote control").parts


def test_demo_priors_name_their_sources():
    kb = open_kb(["demo"])
    model = PriorModel(kb)
    prior = model.prior("remote control")
    best = max(prior.landmarks, key=prior.value)
    assert best == KNOWROB.CoffeeTable112
    reasons = model.reasons(prior, best, limit=0)
    assert any(r.startswith("co-occurrence (ProcTHOR): 22 of") for r in reasons)
    cup = model.prior("cup")
    assert any("storage place: a Dishwasher" in r
               for r in model.reasons(cup, KNOWROB.Dishwasher30, limit=0))


@pytest.mark.skipif(not (DATA / "procthor" / "receptacles.json").is_file(),
                    reason="../shared/data/procthor is not there")
def test_shipped_priors_are_what_the_build_script_makes():
    fresh = priors_build.render(priors_build.build(DATA / "procthor"))
    assert priors_build.OUTPUT.read_text(encoding="utf-8") == fresh
    data = json.loads(fresh)
    remote, coffee = str(HOMEKB.RemoteControl), str(KNOWROB["CoffeeTable-PieceOfFurniture"])
    raw = json.loads((DATA / "procthor" / "receptacles.json").read_text())
    assert data["counts"][remote][coffee] == raw["CoffeeTable"]["RemoteControl"]["count"]
    assert data["receptacle_types"] == len(raw)
    assert data["objects"]["CreditCard"] is None  # a credit card is no playing card
