"""Placement verification and pointed placements, on the CCRL2 kitchen and the demo home."""

from pathlib import Path

import numpy as np
import pytest
from rdflib import Namespace

from homekb.kb import spatial
from homekb.kb.computables import IN, relations_of
from homekb.kb.errors import InputError, UnknownTermError
from homekb.kb.names import resolve
from homekb.kb.namespaces import KNOWROB
from homekb.kb.place_at import place_at
from homekb.kb.verify import CORRECT, MISPLACED, verify

DATA = Path(__file__).resolve().parents[2].parent / "shared" / "data" / "knowrob"
OBJ = Namespace("http://knowrob.org/kb/ccrl2_map_objects.owl#")


def ccrl2(knowrob_owl=None):
    files = [DATA / "ccrl2_semantic_map.owl", DATA / "ccrl2_map_objects.owl"]
    if not all(f.exists() for f in files):
        pytest.skip(f"shared data not found in {DATA}")
    from homekb.kb.maps import open_kb

    return open_kb([str(f) for f in files], knowrob_owl=knowrob_owl)


@pytest.mark.parametrize("vocabulary", ["homekb", "knowrob.owl"])
def test_ccrl2_objects_verify_as_knowrob_says(vocabulary):
    kb = ccrl2(None if vocabulary == "homekb" else str(DATA / "knowrob.owl"))
    for name in ("milk1", "cheese1", "sausage1"):
        verdict = verify(kb, OBJ[name])
        assert {"relation": "in", "place": str(KNOWROB.Refrigerator67)} in verdict.located
        assert verdict.verdict == CORRECT, name
    buttermilk = verify(kb, OBJ.buttermilk1)
    assert {"relation": "in", "place": str(KNOWROB.Oven19)} in buttermilk.located
    assert buttermilk.verdict == MISPLACED
    assert buttermilk.suggestions[0]["place"] == str(KNOWROB.Refrigerator67)


def test_ccrl2_containment_does_not_depend_on_its_five_degree_yaw():
    """Documents a finding: the CCRL2 poses are turned about 5 degrees, yet for its
    objects the exact oriented rule and KnowRob's axis-aligned one find the same
    in-ContGeneric pairs (the objects sit well inside their containers). The rotated
    rule matters on the synthetic 45-degree cupboard in test_spatial_rules.py."""
    kb = ccrl2()
    relations = relations_of(kb)
    boxes, ids = relations.boxes(), relations.objects()
    yaws = np.degrees(np.arctan2(boxes.rotations[:, 1, 0], boxes.rotations[:, 0, 0]))
    assert np.max(np.abs(yaws)) > 4.0
    aligned = spatial.Boxes(boxes.centers, np.repeat(np.eye(3)[None], len(boxes), 0),
                            boxes.halves)
    n = len(ids)
    inner, outer = (a.ravel() for a in np.meshgrid(np.arange(n), np.arange(n)))
    keep = (inner != outer) & np.array([relations.is_container(ids[k]) for k in outer])
    inner, outer = inner[keep], outer[keep]
    hits = spatial.inside_pairs(aligned, inner, outer)
    axis_aligned = {(ids[a], ids[b]) for a, b in zip(inner[hits], outer[hits], strict=True)
                    if ids[a] not in relations._parts_of(ids[b])}
    exact = set(kb.derived.subject_objects(IN))
    assert exact == axis_aligned
    assert (OBJ.buttermilk1, KNOWROB.Oven19) in exact


@pytest.fixture
def demo():
    from homekb.kb.maps import open_kb

    return open_kb(["demo"])


def test_demo_home_verdicts(demo):
    assert verify(demo, KNOWROB.Cup67).verdict == CORRECT
    milk = verify(demo, resolve(demo, "CowsMilk-Product101"))
    assert milk.verdict == MISPLACED
    assert milk.suggestions[0]["place"] == str(KNOWROB.Refrigerator20)
    cup = verify(demo, KNOWROB.Cup81)
    assert cup.verdict == MISPLACED
    # the remote's storage place, a TV stand, the demo home lacks; but the coffee table
    # is where a remote usually lies
    remote = verify(demo, KNOWROB.RemoteControl113)
    assert remote.verdict == CORRECT
    assert remote.message == "RemoteControl113 is at its usual place CoffeeTable112"
    assert {s["place"] for s in cup.suggestions} >= {str(KNOWROB.Dishwasher30)}
    distances = [s["distance"] for s in cup.suggestions]
    assert distances == sorted(distances)


def test_cup_released_in_the_refrigerator_is_warned_about(demo):
    fridge = relations_of(demo).box(KNOWROB.Refrigerator20)
    task = place_at(demo, KNOWROB.Cup81, tuple(fridge.center))
    assert task.relation == "in" and task.target == KNOWROB.Refrigerator20
    assert task.storage_ok is False
    assert any("not a storage place" in w for w in task.warnings)


def test_cup_released_in_the_dishwasher_opens_places_and_closes(demo):
    dishwasher = relations_of(demo).box(KNOWROB.Dishwasher30)
    task = place_at(demo, KNOWROB.Cup81, tuple(dishwasher.center))
    assert task.description == "in Dishwasher30"
    assert task.storage_ok and task.fits and not task.warnings
    actions = [step["action"] for step in task.steps]
    assert actions == ["open", "place-in", "close"]
    opening = task.steps[0]
    assert opening["container"] == str(KNOWROB.Dishwasher30)
    assert opening["front"] and opening["handle"] and opening["kind"] == "hinged"
    assert task.to_dict()["steps"][1] == {"action": "place-in", "object": str(KNOWROB.Cup81),
                                          "container": str(KNOWROB.Dishwasher30)}


def test_release_on_a_surface_and_outside_the_map(demo):
    counter = relations_of(demo).box(KNOWROB.CounterTop80)
    task = place_at(demo, KNOWROB.Cup67, (counter.center[0], counter.center[1], counter.top + 0.2))
    assert task.relation == "on" and task.target == KNOWROB.CounterTop80
    assert [s["action"] for s in task.steps] == ["place-on"]
    with pytest.raises(InputError, match="outside the map"):
        place_at(demo, KNOWROB.Cup67, (100.0, 100.0, 1.0))


def test_unknown_object_names_close_matches(demo):
    with pytest.raises(UnknownTermError) as error:
        resolve(demo, "Cup68")
    assert "Cup67" in str(error.value)


def test_objects_without_a_storage_axiom_are_judged_by_the_placement_priors(demo):
    from rdflib import RDF, XSD, Literal

    from homekb.kb.namespaces import HOMEKB

    verdicts = {}
    for place in ("CoffeeTable112", "Refrigerator20"):
        laptop = KNOWROB[f"Laptop_{place}"]
        demo.tell(laptop, RDF.type, HOMEKB.Laptop)
        for prop, value in ((KNOWROB.depthOfObject, 0.25), (KNOWROB.widthOfObject, 0.35),
                            (KNOWROB.heightOfObject, 0.02)):
            demo.tell(laptop, prop, Literal(value, datatype=XSD.double))
        box = relations_of(demo).box(KNOWROB[place])
        z = box.top + 0.01 if place.startswith("Coffee") else box.center[2]
        demo.set_pose(laptop, (box.center[0], box.center[1], z))
        verdicts[place] = verify(demo, laptop)
    on_table, in_fridge = verdicts["CoffeeTable112"], verdicts["Refrigerator20"]
    assert {"relation": "on", "place": str(KNOWROB.CoffeeTable112)} in on_table.located
    assert "placement priors" in on_table.message
    assert in_fridge.evidence["verdict"] == "implausible"
    assert in_fridge.verdict == MISPLACED
    assert in_fridge.evidence["score"] < on_table.evidence["score"]


BEDROOM = """\
homekb: 1
namespace: http://homekb.org/homes/bedroom#
map: BedroomMap
rooms:
  - {name: Bedroom1, class: BedRoom, box: {x: [0, 4], y: [0, 4]}}
furniture:
  - {name: Bed1, class: Bed-PieceOfFurniture, pose: {x: 1.0, y: 2.0},
     size: [2.0, 1.4, 0.5]}
  - {name: Wardrobe1, class: "homekb:Wardrobe", pose: {x: 3.5, y: 3.6, facing: -90},
     size: [0.6, 1.2, 2.0]}
  - {name: Table1, class: Table-PieceOfFurniture, pose: {x: 3.0, y: 1.0},
     size: [0.6, 0.6, 0.7]}
objects:
  - {name: Pillow1, class: "homekb:Pillow", on: Bed1, size: [0.45, 0.45, 0.15]}
  - {name: Pillow2, class: "homekb:Pillow", on: Table1, size: [0.45, 0.45, 0.15]}
"""


def test_an_object_on_its_usual_place_is_not_misplaced(tmp_path):
    """A pillow on the bed is where it belongs (homekb:usualPlaceFor), though it is
    stored in the wardrobe; a pillow on a table is misplaced and goes to the
    wardrobe, its storage place."""
    from homekb.kb.maps import open_kb

    path = tmp_path / "bedroom.yaml"
    path.write_text(BEDROOM, encoding="utf-8")
    kb = open_kb([str(path)])
    home = Namespace("http://homekb.org/homes/bedroom#")
    on_bed = verify(kb, home.Pillow1)
    assert on_bed.verdict == CORRECT
    assert "usual place Bed1" in on_bed.message
    on_table = verify(kb, home.Pillow2)
    assert on_table.verdict == MISPLACED
    assert on_table.belongs == [{"place": str(home.Wardrobe1),
                                 "reason": "http://homekb.org/ontology#HouseholdTextile"}]


#: A hallway with a side table, and keys on it: their usual place, a key hook, the home
#: lacks.
KEYS_HOME = """\
homekb: 1
namespace: http://homekb.org/homes/keys#
map: KeysMap
rooms:
  - {name: Hallway1, class: Hallway, label: hallway, box: {x: [0, 4], y: [0, 3]}}
furniture:
  - {name: SideTable1, class: Table-PieceOfFurniture, label: side table,
     pose: {x: 1.0, y: 2.6, facing: -90}, size: {depth: 0.4, width: 0.8, height: 0.75}}
objects:
  - {name: Keys1, class: "homekb:Keys", on: SideTable1, size: [0.08, 0.04, 0.02]}
"""


def test_places_the_home_lacks_leave_the_judgement_to_the_priors(tmp_path: Path) -> None:
    from homekb.kb.maps import open_kb

    home = tmp_path / "keys.yaml"
    home.write_text(KEYS_HOME, encoding="utf-8")
    kb = open_kb([str(home)])
    keys = verify(kb, Namespace("http://homekb.org/homes/keys#").Keys1)
    assert keys.message.startswith("Keys1 is usually on or in a KeyHook, and this home has none; "
                                   "no storage rule covers it; by the placement priors it is ")
    assert keys.evidence["candidate"] == "hallway|table"  # not "table (piece of furniture)"
