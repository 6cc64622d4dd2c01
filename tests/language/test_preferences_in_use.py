"""A person's preferences in use: verify, tidy, put-away and belongs follow them where
they teach a rule, and the storage axioms decide elsewhere (homekb.kb.preferences)."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pytest
import yaml
from rdflib import URIRef

from homekb.cli import main
from homekb.commands.ask import Session
from homekb.kb.errors import InputError
from homekb.kb.homefile import load_home
from homekb.kb.maps import open_kb
from homekb.kb.namespaces import KNOWROB, local_name
from homekb.kb.preferences import load_preferences, preferred_storage
from homekb.kb.verify import CORRECT, MISPLACED, verify
from homekb.planning.goals import tidy_targets

#: Cups and plates in the wall cupboard, forks in the cutlery drawer, dairy in the fridge.
DEMO_PREFERENCES = {"receptacles": ["wall cupboard", "cutlery drawer", "fridge"],
                    "examples": [["mug", "wall cupboard"], ["plate", "wall cupboard"],
                                 ["fork", "cutlery drawer"], ["yogurt", "fridge"]]}


@pytest.fixture()
def preferences_file(tmp_path: Path) -> Path:
    path = tmp_path / "prefs.yml"
    path.write_text(yaml.safe_dump(DEMO_PREFERENCES), encoding="utf-8")
    return path


@pytest.fixture()
def demo(preferences_file: Path):
    kb = open_kb(["demo"])
    load_preferences(kb, preferences_file)
    return kb


def test_verify_follows_the_preferences(demo) -> None:
    # the storage axioms allow a cup in any cupboard, drawer or the dishwasher; this
    # person keeps cups in the wall cupboard only
    cup = verify(demo, KNOWROB.Cup81)
    assert cup.verdict == MISPLACED
    assert [local_name(b["place"]) for b in cup.belongs] == ["Cupboard90"]
    assert [local_name(s["place"]) for s in cup.suggestions] == ["Cupboard90"]
    assert "like mug -> wall cupboard" in cup.preference
    assert verify(demo, KNOWROB.Cup94).verdict == CORRECT  # in the wall cupboard
    assert verify(demo, KNOWROB.Cup46).verdict == MISPLACED  # in the other cupboard
    fork = verify(demo, KNOWROB.DinnerFork83)
    assert [local_name(b["place"]) for b in fork.belongs] == ["Drawer50"]
    # no example covers a book: the storage axioms decide, as without preferences
    book = verify(demo, KNOWROB.Book111)
    assert book.preference is None
    assert [local_name(b["place"]) for b in book.belongs] == ["Shelf115"]


def test_verify_suggests_a_preferred_counter(tmp_path: Path) -> None:
    """A surface (the counter) holds what is put on it: it is suggested, though nothing
    fits inside it."""
    path = tmp_path / "counter.yml"
    path.write_text(yaml.safe_dump({"receptacles": ["counter"],
                                    "examples": [["milk", "counter"]]}), encoding="utf-8")
    kb = open_kb(["demo"])
    load_preferences(kb, path)
    milk = verify(kb, URIRef(str(KNOWROB) + "CowsMilk-Product101"))
    assert milk.verdict == MISPLACED
    assert [local_name(s["place"]) for s in milk.suggestions] == ["CounterTop80"]
    assert milk.suggestions[0]["fit"] == "an open surface: it goes on top"


def test_without_preferences_the_axioms_decide() -> None:
    kb = open_kb(["demo"])
    assert preferred_storage(kb, KNOWROB.Cup81) is None
    assert verify(kb, KNOWROB.Cup46).verdict == CORRECT
    assert len(verify(kb, KNOWROB.Cup81).belongs) > 1


def test_tidy_targets_follow_the_preferences(demo) -> None:
    targets, _ = tidy_targets(demo)
    places = {local_name(str(t.object)): {local_name(str(p)) for p, _, _ in t.places}
              for t in targets}
    assert places["Cup81"] == places["Cup46"] == {"Cupboard90"}
    assert places["DinnerFork83"] == {"Drawer50"}
    assert places["CowsMilk-Product101"] == {"Refrigerator20"}
    assert "Cup94" not in places  # already where this person keeps it


def test_ask_puts_away_by_the_preferences(preferences_file: Path) -> None:
    session = Session(argparse.Namespace(start=None, seed=0, knowrob_owl=None,
                                         preferences=str(preferences_file)))
    data = session.answer("put away the cup on the counter")
    assert data["goal"] == "(in Cup81 Cupboard90)"
    data = session.answer("where do the cups belong?")
    assert {local_name(p) for row in data["query"]["belongs"] for p in row["places"]} == {
        "Cupboard90"}
    assert "belong in the wall cupboard (Cupboard90), by your preferences" in data["answer"]
    plain = Session(argparse.Namespace(start=None, seed=0, knowrob_owl=None))
    assert plain.answer("put away the cup on the counter")["goal"].startswith("(or ")


HOME = """\
homekb: 1
namespace: http://homekb.org/homes/prefs#
map: PrefsMap
rooms:
  - {name: Kitchen1, class: Kitchen, label: kitchen, box: {x: [0, 5], y: [0, 4]}}
furniture:
  - {name: CupboardA, class: Cupboard, label: cupboard, pose: {x: 0.3, y: 1.5, facing: 0},
     size: {depth: 0.5, width: 0.8, height: 0.9}}
  - {name: DrawerB, class: Drawer, label: drawer, pose: {x: 0.3, y: 3.0, facing: 0},
     size: {depth: 0.5, width: 0.5, height: 0.2}}
  - {name: TableC, class: Table-PieceOfFurniture, label: table, pose: {x: 3, y: 3.4,
     facing: -90}, size: {depth: 0.8, width: 1.2, height: 0.75}}
objects:
  - {name: Mug1, class: DrinkingMug, on: TableC, size: [0.09, 0.09, 0.10]}
preferences:
  receptacles: [cupboard, drawer]
  examples: [[cup, drawer], [plate, cupboard]]
"""


def test_a_home_file_carries_preferences(tmp_path: Path) -> None:
    home = tmp_path / "home.yaml"
    home.write_text(HOME, encoding="utf-8")
    kb = open_kb([str(home)])
    mug = verify(kb, URIRef("http://homekb.org/homes/prefs#Mug1"))
    assert mug.verdict == MISPLACED
    assert [local_name(b["place"]) for b in mug.belongs] == ["DrawerB"]
    assert "like cup -> drawer" in mug.preference


def test_bad_preferences_in_a_home_file_name_the_line_and_change_nothing(tmp_path: Path
                                                                         ) -> None:
    home = tmp_path / "bad.yaml"
    home.write_text(HOME.replace("[[cup, drawer]", "[[cup, sofa]"), encoding="utf-8")
    kb = open_kb(["demo"])
    before = len(kb)
    with pytest.raises(InputError) as caught:
        load_home(kb, home)
    line = next(i for i, text in enumerate(HOME.splitlines(), 1) if "examples:" in text)
    assert str(caught.value).startswith(f"{home}:{line}: preferences: example 1")
    assert "'sofa' is not one of the receptacles" in str(caught.value)
    assert len(kb) == before and kb.preferences is None


def test_cli_verify_takes_a_preferences_file(preferences_file: Path, capsys) -> None:
    assert main(["verify", "Cup81", "--preferences", str(preferences_file), "--json"]) == 1
    (verdict,) = json.loads(capsys.readouterr().out)
    assert verdict["verdict"] == "misplaced" and verdict["preference"]
    assert main(["verify", "Cup81", "--preferences", str(preferences_file.parent / "no.yml")]
                ) == 2
    err = capsys.readouterr().err
    assert "no.yml: no such file" in err and "Traceback" not in err


def test_belongs_ranks_the_preferred_receptacle_first(tmp_path: Path, capsys) -> None:
    path = tmp_path / "kitchen.yml"
    path.write_text(yaml.safe_dump({
        "receptacles": ["upper cabinet", "drawer", "shelf"],
        "examples": [["mug", "upper cabinet"], ["plate", "upper cabinet"], ["fork", "drawer"],
                     ["spoon", "drawer"], ["shampoo", "shelf"]]}), encoding="utf-8")
    candidates = ["kitchen|drawer", "kitchen|upper_cabinet", "bathroom|toilet"]
    assert main(["belongs", "cup", "--candidates", *candidates, "--json"]) == 0
    plain = {c["candidate"]: c for c in json.loads(capsys.readouterr().out)["candidates"]}
    assert plain["kitchen|drawer"]["verdict"] == "correct"  # a storage place for cups
    assert main(["belongs", "cup", "--candidates", *candidates, "--preferences", str(path),
                 "--json"]) == 0
    judged = json.loads(capsys.readouterr().out)["candidates"]
    assert [c["candidate"] for c in judged][0] == "kitchen|upper_cabinet"
    verdicts = {c["candidate"]: c["verdict"] for c in judged}
    assert verdicts == {"kitchen|upper_cabinet": "correct", "kitchen|drawer": "misplaced",
                        "bathroom|toilet": "implausible"}
    preferred = next(c for c in judged if c["candidate"] == "kitchen|upper_cabinet")
    assert any(e["source"] == "preference" and "like mug" in e["detail"]
               for e in preferred["evidence"])
    for c in judged:  # the probabilities moved with the scores
        assert c["probabilities"]["correct"] == c["score"]
        assert sum(c["probabilities"].values()) == pytest.approx(1.0, abs=0.01)
    # a fork: the drawer, by the examples fork and spoon
    assert main(["belongs", "fork", "--candidates", *candidates, "--preferences", str(path),
                 "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["candidates"][0]["candidate"] == "kitchen|drawer"


def test_a_shared_purpose_does_not_override_a_storage_axiom(tmp_path: Path) -> None:
    path = tmp_path / "cups.yml"
    path.write_text(yaml.safe_dump({"receptacles": ["cupboard", "fridge"],
                                    "examples": [["cup", "cupboard"]]}), encoding="utf-8")
    kb = open_kb(["demo"], preferences=path)
    # cheese is for Consumable (HIGH) as a cup is, but the fridge is its storage place
    assert preferred_storage(kb, KNOWROB.Cheese25) is None
    assert verify(kb, KNOWROB.Cheese25).verdict == CORRECT
    # "cupboard" names a kind: the wall cupboard is one too
    cup = preferred_storage(kb, KNOWROB.Cup94)
    assert cup is not None and sorted(map(local_name, cup.places)) == ["Cupboard40",
                                                                         "Cupboard90"]
    assert verify(kb, KNOWROB.Cup94).verdict == CORRECT


def test_preferences_follow_a_changed_map(demo) -> None:
    from rdflib import RDFS, Literal

    assert [local_name(p) for p in preferred_storage(demo, KNOWROB.Cup46).places] == [
        "Cupboard90"]
    label = demo.value(KNOWROB.Cupboard90, RDFS.label)
    demo.forget(KNOWROB.Cupboard90, RDFS.label)
    demo.tell(KNOWROB.Cupboard40, RDFS.label, Literal("wall cupboard"))
    try:
        assert "Cupboard40" in [local_name(p)
                                for p in preferred_storage(demo, KNOWROB.Cup46).places]
    finally:
        demo.forget(KNOWROB.Cupboard40, RDFS.label, Literal("wall cupboard"))
        demo.tell(KNOWROB.Cupboard90, RDFS.label, label)


@pytest.mark.parametrize(("data", "words"), [
    ({"receptacles": ["kitchen", "shelf"], "examples": [["book", "kitchen"]]},
     "'kitchen' is a room"),
    ({"receptacles": ["shelf"], "examples": {"book": "shelf"}}, "examples must be a list"),
    ({"receptacles": ["shelf"], "examples": [["flurble", "shelf"]]}, "flurble"),
])
def test_bad_preferences_files_are_refused(tmp_path: Path, data: dict, words: str) -> None:
    path = tmp_path / "bad.yml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    with pytest.raises(InputError) as caught:
        open_kb(["demo"], preferences=path)
    assert str(caught.value).startswith(f"{path}: ") and words in str(caught.value)


def test_a_saved_kb_keeps_its_preferences(tmp_path: Path) -> None:
    home = tmp_path / "home.yaml"
    home.write_text(HOME, encoding="utf-8")
    kb = open_kb([str(home)])
    saved = kb.save(tmp_path / "saved.trig")
    for reopened in (open_kb([str(saved)]), open_kb(["demo", str(saved)])):
        mug = verify(reopened, URIRef("http://homekb.org/homes/prefs#Mug1"))
        assert "like cup -> drawer" in (mug.preference or "")
    # without preferences, nothing of them is saved
    plain = open_kb(["demo"]).save(tmp_path / "plain.trig")
    assert "preferences" not in plain.read_text(encoding="utf-8")
