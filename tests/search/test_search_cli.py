"""``homekb search`` and ``homekb observe`` on the demo home, and their bad input."""

from __future__ import annotations

import json

import pytest

from homekb.cli import main

K = "http://knowrob.org/kb/knowrob.owl#"


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_search_one_object_json(capsys):
    code, out, _ = run(capsys, "search", "Cup81", "--json")
    assert code == 0
    data = json.loads(out)
    assert set(data) >= {"hypotheses", "plan", "expected_cost", "targets"}
    first = data["hypotheses"][0]
    assert first["place"] == K + "CounterTop80" and "last seen here (Cup81)" in first["reasons"]
    assert all(set(h) >= {"place", "prior", "reasons"} for h in data["hypotheses"])
    assert data["plan"][0] == {**data["plan"][0], "place": K + "CounterTop80",
                               "action": "inspect", "stage": "spatial"}
    assert {s["action"] for s in data["plan"]} == {"inspect", "open"}
    assert all(s["cost"] > 0 for s in data["plan"])
    assert 0 < data["expected_cost"] < data["plan_cost"]
    fits = [h for h in data["hypotheses"] if h["action"] == "open"]
    assert all(any(r.startswith(("fits:", "does not fit:")) for r in h["reasons"]) for h in fits)


def test_search_two_phrases_with_priority(capsys):
    code, out, _ = run(capsys, "search", "tennis ball", "water bottle", "--priority", "0.7,0.3",
                       "--from", "7", "2", "--json")
    assert code == 0
    data = json.loads(out)
    assert data["strategy"] == "rollout" and data["priority"] == [0.7, 0.3]
    assert [t["text"] for t in data["targets"]] == ["tennis ball", "water bottle"]
    assert data["targets"][0]["class"] == K + "Ball"
    assert {h["object"] for h in data["hypotheses"]} == {"tennis ball", "water bottle"}
    places = [s["place"] for s in data["plan"]]
    assert len(places) == len(set(places)) == 14
    code, out, _ = run(capsys, "search", "tennis ball", "water bottle")
    assert code == 0 and "combined order (rollout):" in out
    assert "expected cost until found:" in out
    # the paper's heuristic alone, on request: the same places, in its own order
    code, out, _ = run(capsys, "search", "tennis ball", "water bottle", "--json")
    rollout = json.loads(out)
    code, out, _ = run(capsys, "search", "tennis ball", "water bottle", "--strategy",
                       "multi-object", "--json")
    h = json.loads(out)
    assert code == 0 and h["strategy"] == "multi-object"
    assert sorted(s["place"] for s in h["plan"]) == sorted(s["place"] for s in rollout["plan"])


def test_search_within_a_room_looks_only_there(capsys):
    code, out, _ = run(capsys, "search", "Cup81", "--within", "LivingRoom1", "--json")
    assert code == 0
    data = json.loads(out)
    assert data["within"] == K + "LivingRoom1"
    # Cup81 was last seen on the kitchen counter: that is outside, so no spatial stage
    assert sorted(s["place"] for s in data["plan"]) == [
        K + "CoffeeTable112", K + "Shelf115", K + "Sofa110"]
    assert all(s["stage"] != "spatial" for s in data["plan"])
    assert {h["place"] for h in data["hypotheses"]} == {
        K + "CoffeeTable112", K + "Shelf115", K + "Sofa110"}
    assert abs(sum(h["prior"] for h in data["hypotheses"]) - 1.0) < 1e-3


@pytest.mark.parametrize("argv, message", [
    (["search", "cup", "--priority", "0.5,0.5"], "2 weights for 1 objects"),
    (["search", "cup", "mug", "--priority", "a,b"], "numbers separated by commas"),
    (["search", "cup", "mug", "--priority", "0,0"], "not all zero"),
    (["search", "  "], "empty"),
    (["search", "cup", "--within", "Garage"], "unknown room or furniture 'Garage'"),
    (["search", "cup", "--within", "Cup81"], "Cup81 is a thing, not a room or furniture"),
])
def test_search_bad_input(capsys, argv, message):
    code, _, err = run(capsys, *argv)
    assert code == 2 and message in err and "Traceback" not in err


def test_observe_then_search_the_saved_map(capsys, tmp_path):
    batch = tmp_path / "seen.json"
    batch.write_text(json.dumps({
        "time": 1700000100, "observed": ["CounterTop80"],
        "detections": [{"class": "Cup", "position": [1.75, 3.58, 0.95],
                        "size": [0.08, 0.08, 0.1]},
                       {"class": "coffee mug", "position": [2.3, 1.5, 0.8]}]}))
    saved = tmp_path / "seen.trig"
    code, out, _ = run(capsys, "observe", str(batch), "--output", str(saved), "--json")
    assert code == 0
    data = json.loads(out)
    assert [m["object"] for m in data["matched"]] == [K + "Cup81"]
    assert data["created"][0]["class"] == K + "DrinkingMug"
    assert {m["object"] for m in data["missing"]} == {K + "DinnerFork83"}
    code, out, _ = run(capsys, "search", "DinnerFork83", "--map", str(saved), "--json")
    assert code == 0
    plan = json.loads(out)["plan"]
    # not seen on the counter: no spatial stage, the counter is no longer the first guess
    assert plan[0]["stage"] != "spatial"


def test_observe_bad_input(capsys, tmp_path):
    batch = tmp_path / "bad.json"
    batch.write_text(json.dumps({"detections": [{"class": "xqzzy", "position": [1, 2, 3]}]}))
    code, _, err = run(capsys, "observe", str(batch))
    assert code == 2 and "xqzzy" in err
    batch.write_text("{not json")
    code, _, err = run(capsys, "observe", str(batch))
    assert code == 2 and "not JSON" in err
    batch.write_text(json.dumps({"detections": [{"class": "Cup"}]}))
    code, _, err = run(capsys, "observe", str(batch))
    assert code == 2 and "needs 'class' and 'position'" in err
