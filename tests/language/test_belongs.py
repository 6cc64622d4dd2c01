"""Placement judgement for named objects (homekb.kb.placement_priors, homekb belongs)."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest

from homekb.cli import main
from homekb.kb.errors import InputError, UnknownTermError
from homekb.kb.placement_priors import (
    PRIORS_FILE,
    judge,
    judge_place,
    load_model,
    parse_candidate,
)
from homekb.kb.store import KnowledgeBase

DATA = Path(__file__).resolve().parents[2].parent / "shared" / "data"
HOUSEKEEP = DATA / "housekeep" / "annotations_trainval.csv"
CUP = ["kitchen|top_cabinet", "kitchen|fridge", "bathroom|toilet"]


@pytest.fixture(scope="module")
def kb() -> KnowledgeBase:
    return KnowledgeBase()


def test_cup_must_work(kb: KnowledgeBase) -> None:
    ranked = judge(kb, "cup", CUP)
    assert ranked[0].candidate == "kitchen|top_cabinet"
    assert ranked[0].verdict == "correct"
    toilet = next(j for j in ranked if j.candidate == "bathroom|toilet")
    assert toilet.verdict == "implausible"
    assert all(0.0 <= j.score <= 1.0 for j in ranked)
    sources = {e["source"] for e in ranked[0].evidence}
    assert {"storage axiom", "housekeep co-occurrence", "housekeep popularity"} <= sources
    assert any(s.startswith("room prior") for s in sources)


def test_scores_are_probabilities(kb: KnowledgeBase) -> None:
    for j in judge(kb, "towel", ["bathroom|shelf", "kitchen|oven", "garage|shelf"]):
        assert sum(j.probabilities.values()) == pytest.approx(1.0, abs=2e-3)
        assert j.score == j.probabilities["correct"]


def test_intuitive_rankings(kb: KnowledgeBase) -> None:
    best = judge(kb, "milk", ["kitchen|fridge", "living_room|sofa", "bathroom|toilet"])[0]
    assert best.candidate == "kitchen|fridge"
    best = judge(kb, "toothbrush", ["bathroom|top_cabinet", "kitchen|oven", "bedroom|bed"])[0]
    assert best.candidate == "bathroom|top_cabinet"
    ranked = judge(kb, "cheese", ["kitchen|top_cabinet", "kitchen|fridge", "kitchen|counter"])
    assert ranked[0].candidate == "kitchen|fridge" and ranked[0].verdict == "correct"
    cabinet = next(j for j in ranked if j.candidate == "kitchen|top_cabinet")
    assert any("none of them" in e["detail"] for e in cabinet.evidence)


def test_names_outside_housekeep(kb: KnowledgeBase) -> None:
    # rooms and receptacles Housekeep lacks are matched through their classes
    ranked = judge(kb, "shirt", ["laundry room|wardrobe", "kitchen|cooker"])
    wardrobe = ranked[0]
    assert wardrobe.candidate == "laundry room|wardrobe"
    details = " ".join(e["detail"] for e in wardrobe.evidence)
    assert "nearest Housekeep room by class: utility_room" in details
    assert "Wardrobe is a storage place for homekb:Clothing" in details
    ranked = judge(kb, "hammer", ["kitchen|drawer", "garage|workbench"])
    assert ranked[0].candidate == "garage|workbench" and ranked[0].verdict == "correct"


@pytest.mark.parametrize(("obj", "usual", "other"), [
    ("toothbrush", "bathroom|sink", "kitchen|fridge"),
    ("shampoo", "bathroom|bathtub", "kitchen|fridge"),
    ("dish soap", "kitchen|sink", "bedroom|bed"),
    ("pillow", "bedroom|bed", "kitchen|sink"),
    ("blanket", "living_room|sofa", "bathroom|bathtub"),
    ("apple", "kitchen|fruit_bowl", "kitchen|fridge"),
    ("keys", "hallway|key_hook", "kitchen|fridge"),
    ("cutting board", "kitchen|counter", "bedroom|bed"),
    ("towel", "bathroom|towel_rack", "kitchen|oven"),
    ("phone charger", "bedroom|nightstand", "bathroom|bathtub"),
    ("remote control", "living_room|coffee_table", "kitchen|fridge"),
    ("dish rack", "kitchen|counter", "bedroom|bed"),
])
def test_usual_places_count_as_belonging(kb: KnowledgeBase, obj: str, usual: str,
                                         other: str) -> None:
    """Housekeep's train objects hold no toiletries or bedding; the ontology's usual
    places (homekb:usualPlaceFor) say where such things are kept in use."""
    ranked = {j.candidate: j for j in judge(kb, obj, [usual, other])}
    assert ranked[usual].verdict == "correct"
    assert ranked[usual].score > ranked[other].score
    assert any("is a usual place for" in (e["detail"] or "")
               for e in ranked[usual].evidence)


def test_the_ice_cube_tray_is_kept_in_the_freezer(kb: KnowledgeBase) -> None:
    ranked = judge(kb, "ice cube tray", ["living_room|sofa", "kitchen|freezer"])
    assert ranked[0].candidate == "kitchen|freezer" and ranked[0].verdict == "correct"
    assert ranked[1].verdict == "implausible"


def test_usual_places_alone_do_not_count_against_other_places(kb: KnowledgeBase) -> None:
    """Keys hang on a key hook, but the ontology names no place they are put away in:
    a hallway table is not judged against them for being no key hook (as a wardrobe
    is for a shirt, which has a storage place)."""
    table = judge(kb, "keys", ["hallway|table"])[0]
    assert not any("none of them" in (e["detail"] or "") for e in table.evidence)
    shirt = judge(kb, "shirt", ["bedroom|table"])[0]
    assert any("none of them" in (e["detail"] or "") for e in shirt.evidence)


def test_dirty_things_go_where_dirty_things_go(kb: KnowledgeBase) -> None:
    """homekb:placeWhenDirtyFor: said to be dirty, socks belong in the laundry basket
    rather than the dresser they are stored in, a used cup in the dishwasher rather than
    the cupboard."""
    places = ["bedroom|dresser", "bathroom|laundry basket"]
    assert judge(kb, "socks", places)[0].candidate == "bedroom|dresser"
    dirty = judge(kb, "dirty socks", places)
    assert dirty[0].candidate == "bathroom|laundry basket"
    assert any("is a place when dirty for" in (e["detail"] or "") for e in dirty[0].evidence)
    places = ["kitchen|top_cabinet", "kitchen|dishwasher"]
    assert judge(kb, "cup", places)[0].candidate == "kitchen|top_cabinet"
    assert judge(kb, "a used cup", places)[0].candidate == "kitchen|dishwasher"
    # (the same process judging a clean cup next calls the dishwasher its storage place)
    clean = {j.candidate: j for j in judge(kb, "cup", places)}["kitchen|dishwasher"]
    assert any("Dishwasher is a storage place for" in (e["detail"] or "")
               for e in clean.evidence)


def test_parse_candidate() -> None:
    assert parse_candidate("kitchen|fridge") == ("kitchen", "fridge")
    assert parse_candidate("fridge") == (None, "fridge")
    with pytest.raises(InputError):
        parse_candidate("kitchen|")
    with pytest.raises(InputError):
        parse_candidate("  ")
    with pytest.raises(InputError, match="no room before"):
        parse_candidate("|fridge")
    with pytest.raises(InputError, match="more than one"):
        parse_candidate("kitchen|fridge|x")


def test_bad_input(kb: KnowledgeBase) -> None:
    with pytest.raises(UnknownTermError, match="receptacle"):
        judge(kb, "cup", ["kitchen|flurbozz"])
    with pytest.raises(UnknownTermError, match="room"):
        judge(kb, "cup", ["flurbozz|shelf"])
    with pytest.raises(UnknownTermError):
        judge(kb, "xyzzy", CUP)
    with pytest.raises(InputError):
        judge(kb, "", CUP)
    with pytest.raises(InputError):
        judge(kb, "cup", [])
    with pytest.raises(InputError, match="names a room, not a receptacle"):
        judge(kb, "milk", ["kitchen"])


def test_judge_place_for_verify() -> None:
    from homekb.kb.maps import open_kb
    from homekb.kb.namespaces import KNOWROB

    demo = open_kb(["demo"])
    judgement = judge_place(demo, KNOWROB.Book111, KNOWROB.Sofa110)
    assert judgement.candidate == "living room|sofa"
    assert judgement.verdict in ("correct", "misplaced", "implausible")
    shelf = judge_place(demo, KNOWROB.Book116, KNOWROB.Shelf115)
    assert shelf.score > judgement.score


def test_priors_file_names_its_sources() -> None:
    data = load_model().data
    assert data["generated_by"] == "python -m homekb.kb.build_priors"
    assert "train objects only" in data["sources"]["housekeep"]["used"]
    assert data["sources"]["procthor"]["license"] == "Apache-2.0"
    assert PRIORS_FILE.is_file()


@pytest.mark.skipif(not HOUSEKEEP.is_file(), reason="../shared/data (Housekeep) not present")
def test_priors_hold_train_objects_only() -> None:
    with open(HOUSEKEEP, newline="") as handle:
        split = {row["object"]: row["split"] for row in csv.DictReader(handle)}
    objects = load_model().objects
    assert len(objects) == sum(1 for s in split.values() if s == "train")
    assert all(split[o] == "train" for o in objects)


# ------------------------------------------------------------------------ CLI
def test_cli_json(capsys) -> None:
    assert main(["belongs", "cup", "--candidates", *CUP, "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["object"] == "cup"
    assert data["candidates"][0]["candidate"] == "kitchen|top_cabinet"
    assert {c["candidate"] for c in data["candidates"]} == set(CUP)
    for c in data["candidates"]:
        assert set(c) >= {"candidate", "score", "verdict", "evidence"}
    verdicts = {c["candidate"]: c["verdict"] for c in data["candidates"]}
    assert verdicts["bathroom|toilet"] == "implausible"


def test_cli_text(capsys) -> None:
    assert main(["belongs", "cup", "--candidates", *CUP]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[1].startswith("1. kitchen|top_cabinet") and "correct" in out[1]


@pytest.mark.parametrize("args", [
    ["belongs", "cup", "--candidates", "kitchen|flurbozz"],
    ["belongs", "", "--candidates", "kitchen|fridge"],
    ["belongs", "xyzzy blorf", "--candidates", "kitchen|fridge"],
    ["belongs", "cup"],
    ["belongs", "cup", "--candidates", "|"],
])
def test_cli_bad_input(args: list[str], capsys) -> None:
    assert main(args) == 2
    err = capsys.readouterr().err
    assert err.startswith("homekb belongs: error:") and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1


def test_cli_batch(tmp_path: Path, capsys) -> None:
    batch = tmp_path / "requests.jsonl"
    batch.write_text("\n".join([
        json.dumps({"object": "cup", "candidates": CUP}),
        json.dumps({"object": "towel", "candidates": ["bathroom|shelf", "kitchen|oven"]}),
        json.dumps({"object": "cup", "candidates": ["kitchen|flurbozz"]}),
        "[1, 2]",
        '{"object": "cup", "candidates": ["kitchen|top_cabinet"]',
    ]) + "\n")
    assert main(["belongs", "--batch", str(batch)]) == 2
    lines = [json.loads(x) for x in capsys.readouterr().out.splitlines()]
    assert len(lines) == 5
    assert lines[0]["candidates"][0]["candidate"] == "kitchen|top_cabinet"
    assert lines[1]["object"] == "towel" and len(lines[1]["candidates"]) == 2
    assert "receptacle" in lines[2]["error"] and lines[3]["line"] == 4
    # the column where the line stops being JSON, not the next line's first
    assert lines[4]["error"] == "not JSON: Expecting ',' delimiter at column 56"
