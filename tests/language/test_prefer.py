"""User preferences generalised by ontology categories (homekb.kb.preferences, homekb prefer)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from homekb.cli import main
from homekb.kb.errors import InputError, UnknownTermError
from homekb.kb.preferences import learn, place, prefer, read_examples, split_objects
from homekb.kb.store import KnowledgeBase

SCENARIOS = yaml.safe_load((Path(__file__).parent / "preference_scenarios.yaml").read_text())
KITCHEN = SCENARIOS["scenarios"][0]


@pytest.fixture(scope="module")
def kb() -> KnowledgeBase:
    return KnowledgeBase()


@pytest.fixture()
def examples_file(tmp_path: Path) -> Path:
    path = tmp_path / "kitchen.yml"
    path.write_text(yaml.safe_dump({"receptacles": KITCHEN["receptacles"],
                                    "examples": KITCHEN["examples"]}))
    return path


def test_issue_example(kb: KnowledgeBase) -> None:
    placements = prefer(kb, KITCHEN["receptacles"], KITCHEN["examples"],
                        ["bowl", "knife", "ladle", "conditioner"])
    where = {p.object: p.receptacle for p in placements}
    assert where == {"bowl": "upper cabinet", "knife": "drawer", "ladle": "drawer",
                     "conditioner": "shelf"}
    rules = {p.object: p for p in placements}
    assert "EatingVessel" in rules["bowl"].rule and "plate" in rules["bowl"].rule
    assert rules["knife"].category.endswith("#FoodUtensil")
    assert rules["ladle"].category.endswith("#FoodUtensil")
    assert rules["knife"].examples == ["fork", "spoon"]
    assert "shampoo" in rules["conditioner"].rule


def test_chopsticks_go_with_the_cutlery(kb: KnowledgeBase) -> None:
    # (WordNet alone would read them as tableware, a vessel, and send them with plates)
    placed = prefer(kb, KITCHEN["receptacles"], KITCHEN["examples"], ["chopsticks"])[0]
    assert placed.receptacle == "drawer" and placed.category.endswith("#FoodUtensil")


@pytest.mark.parametrize("scenario", SCENARIOS["scenarios"], ids=lambda s: s["name"])
def test_scenarios(kb: KnowledgeBase, scenario: dict) -> None:
    placements = prefer(kb, scenario["receptacles"], scenario["examples"],
                        list(scenario["expect"]))
    assert {p.object: p.receptacle for p in placements} == scenario["expect"]
    for p in placements:
        assert p.receptacle in scenario["receptacles"] and p.rule


def test_most_specific_category_wins(kb: KnowledgeBase) -> None:
    # a spoon goes to the spoon drawer, a fork with the other cutlery
    prefs = learn(kb, ["spoon drawer", "cutlery drawer"],
                  [["teaspoon", "spoon drawer"], ["soup spoon", "spoon drawer"],
                   ["fork", "cutlery drawer"]])
    assert place(kb, prefs, "cutlery spoon").receptacle == "spoon drawer"
    assert place(kb, prefs, "dinner fork").receptacle == "cutlery drawer"


def test_contradicted_category_is_skipped(kb: KnowledgeBase) -> None:
    # food utensils go to two places, so a knife takes no rule from FoodUtensil
    prefs = learn(kb, ["drawer", "rack"], [["fork", "drawer"], ["spatula", "rack"]])
    knife = place(kb, prefs, "knife")
    assert knife.category is None or not knife.category.endswith("#FoodUtensil")
    assert knife.receptacle in ("drawer", "rack") and knife.rule


def test_attribute_rule(kb: KnowledgeBase) -> None:
    # nothing but a purpose links a towel (a textile) with the soap (a toiletry)
    prefs = learn(kb, ["bathroom shelf", "cupboard"],
                  [["soap", "bathroom shelf"], ["plate", "cupboard"]])
    towel = place(kb, prefs, "towel")
    assert towel.kind == "attribute" and towel.receptacle == "bathroom shelf"
    assert "Hygiene" in towel.rule


def test_fallback_to_storage_axioms(kb: KnowledgeBase) -> None:
    prefs = learn(kb, ["fridge", "toolbox"], [["hammer", "toolbox"]])
    placement = place(kb, prefs, "cheese")
    assert placement.kind == "storage" and placement.receptacle == "fridge"
    assert "Refrigerator is a storage place for knowrob:Perishable" in placement.rule


def test_fallback_to_priors_names_it(kb: KnowledgeBase) -> None:
    prefs = learn(kb, ["bed", "kitchen counter"], [["pillow", "bed"]])
    placement = place(kb, prefs, "apple")
    assert placement.kind == "priors" and placement.receptacle in ("bed", "kitchen counter")
    assert "placement priors" in placement.rule
    # a best that is still implausible is said so, not passed off as a fit
    placement = place(kb, learn(kb, ["fridge"], [["milk", "fridge"]]), "hammer")
    assert placement.kind == "priors" and placement.receptacle == "fridge"
    assert "none of the receptacles suits it well" in placement.rule


def test_bad_input(kb: KnowledgeBase) -> None:
    with pytest.raises(InputError, match="not one of the receptacles"):
        learn(kb, ["drawer"], [["fork", "cupboard"]])
    with pytest.raises(UnknownTermError):
        learn(kb, ["flurbozz"], [["fork", "flurbozz"]])
    with pytest.raises(UnknownTermError):
        place(kb, learn(kb, ["drawer"], [["fork", "drawer"]]), "xyzzy")
    # one unknown object does not cost the others their places
    placed = prefer(kb, ["drawer"], [["fork", "drawer"]], ["xyzzy", "knife"])
    assert placed[0].receptacle is None and "unknown object 'xyzzy'" in placed[0].error
    assert placed[1].receptacle == "drawer" and placed[1].error is None
    with pytest.raises(InputError, match="examples 1 and 3 contradict each other"):
        learn(kb, ["drawer", "shelf"], [["mug", "shelf"], ["fork", "drawer"], ["mug", "drawer"]])
    with pytest.raises(InputError):
        learn(kb, ["drawer"], [])
    with pytest.raises(InputError):
        learn(kb, ["drawer"], [["fork"]])
    with pytest.raises(InputError):
        prefer(kb, ["drawer"], [["fork", "drawer"]], [" ", ""])


def test_split_objects() -> None:
    assert split_objects(" bowl,knife , a ladle,, ") == ["bowl", "knife", "a ladle"]
    assert split_objects("cup; bowl, salt and pepper shaker") == [
        "cup", "bowl", "salt and pepper shaker"]


def test_read_examples(tmp_path: Path, examples_file: Path) -> None:
    receptacles, examples = read_examples(examples_file)
    assert receptacles == KITCHEN["receptacles"] and len(examples) == 5
    bad = tmp_path / "bad.yml"
    bad.write_text("receptacles: [a\n")
    with pytest.raises(InputError):
        read_examples(bad)
    (tmp_path / "empty.yml").write_text("examples: []\n")
    with pytest.raises(InputError, match="receptacles"):
        read_examples(tmp_path / "empty.yml")


def test_cli_json(examples_file: Path, capsys) -> None:
    objects = "bowl, a knife, ladle, conditioner"
    assert main(["prefer", "--examples", str(examples_file), "--objects", objects,
                 "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    placements = data["placements"]
    assert [p["object"] for p in placements] == ["bowl", "a knife", "ladle", "conditioner"]
    assert [p["receptacle"] for p in placements] == ["upper cabinet", "drawer", "drawer",
                                                     "shelf"]
    assert all(p["rule"] for p in placements)


def test_cli_text(examples_file: Path, capsys) -> None:
    assert main(["prefer", "--examples", str(examples_file), "--objects", "bowl"]) == 0
    out = capsys.readouterr().out
    assert "bowl" in out and "upper cabinet" in out and "eating vessel" in out


def test_cli_bad_input(examples_file: Path, tmp_path: Path, capsys) -> None:
    assert main(["prefer", "--examples", str(examples_file), "--objects", "xyzzy, bowl",
                 "--json"]) == 2
    captured = capsys.readouterr()
    assert captured.err.startswith("homekb prefer: error:") and "Traceback" not in captured.err
    placements = json.loads(captured.out)["placements"]
    assert [p["receptacle"] for p in placements] == [None, "upper cabinet"]
    # an error in the examples names the file
    bad = tmp_path / "bad.yml"
    bad.write_text(yaml.safe_dump({"receptacles": ["drawer"], "examples": [["fork", "box"]]}))
    assert main(["prefer", "--examples", str(bad), "--objects", "bowl"]) == 2
    assert f"{bad}: example 1" in capsys.readouterr().err
    assert main(["prefer", "--examples", str(tmp_path / "missing.yml"),
                 "--objects", "bowl"]) == 2
    assert main(["prefer", "--objects", "bowl"]) == 2
    capsys.readouterr()


def test_cli_batch(tmp_path: Path, capsys) -> None:
    batch = tmp_path / "requests.jsonl"
    good = {"receptacles": KITCHEN["receptacles"], "examples": KITCHEN["examples"],
            "objects": ["bowl", "knife"]}
    batch.write_text(json.dumps(good) + "\n" + "not json\n"
                     + json.dumps({**good, "objects": "ladle, conditioner"}) + "\n")
    assert main(["prefer", "--batch", str(batch)]) == 2
    lines = [json.loads(x) for x in capsys.readouterr().out.splitlines()]
    assert len(lines) == 3
    assert [p["receptacle"] for p in lines[0]["placements"]] == ["upper cabinet", "drawer"]
    assert "error" in lines[1] and lines[1]["line"] == 2
    assert [p["receptacle"] for p in lines[2]["placements"]] == ["drawer", "shelf"]
