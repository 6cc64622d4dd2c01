"""homekb ask: the request corpus, the must-work requests, and the command line."""

from __future__ import annotations

import argparse
import gc
import json
import random
from pathlib import Path

import pytest
import yaml

from homekb.cli import main
from homekb.commands.ask import AskError, Session
from homekb.kb.errors import InputError
from homekb.kb.namespaces import local_name, short
from homekb.kb.request_grammar import LEXICON

CORPUS = yaml.safe_load((Path(__file__).parent / "ask_corpus.yaml").read_text("utf-8"))
REQUESTS = CORPUS["requests"]
DATA = Path(__file__).resolve().parents[2].parent / "shared" / "data"


@pytest.fixture(scope="module")
def home_files(tmp_path_factory) -> dict[str, str]:
    folder = tmp_path_factory.mktemp("homes")
    files = {"demo": "demo"}
    for name, text in CORPUS["maps"].items():
        path = folder / f"{name}.yaml"
        path.write_text(text, encoding="utf-8")
        files[name] = str(path)
    for name, paths in CORPUS.get("shared_maps", {}).items():
        if all((DATA / p).is_file() for p in paths):
            files[name] = [str(DATA / p) for p in paths]
    return files


@pytest.fixture(scope="module")
def session() -> Session:
    return Session(argparse.Namespace(start=None, seed=0, knowrob_owl=None))


def _names(entries: list[dict]) -> list[str]:
    return [local_name(e["individual"]) for e in entries if e["individual"]]


def test_every_place_the_corpus_expects_on_the_demo_home_is_one_the_planner_takes():
    """A goal of ``ask`` must be plannable: (in X Y) with Y a container, (on X Y) with Y
    a surface ("on the bookshelf" was once (on Book111 Shelf115), which the planner
    refuses: the bookshelf is a container)."""
    import re

    from homekb.kb.maps import open_kb
    from homekb.planning.problem import build_problem

    atoms: set[str] = set()
    for entry in REQUESTS:
        if entry.get("map", "demo") != "demo" or entry.get("error"):
            continue
        for goal in [entry["goal"]] if entry.get("goal") else entry.get("goal_one_of", []):
            atoms |= set(re.findall(r"\((?:in|on) [^()\s]+ [^()\s]+\)", " ".join(goal.split())))
    assert len(atoms) > 40
    hp = build_problem(open_kb(["demo"]), "(and " + " ".join(sorted(atoms)) + ")")
    assert hp.goal_formula is not None


def check(entry: dict, session: Session, home_files: dict[str, str]) -> None:
    """Assert the interpretation of one corpus request."""
    name = entry.get("map", "demo")
    if name not in home_files:
        pytest.skip(f"../shared/data is needed for the map {name!r}")
    maps = home_files[name] if isinstance(home_files[name], list) else [home_files[name]]
    if entry.get("error"):
        with pytest.raises(AskError) as info:
            session.answer(entry["text"], maps)
        message = str(info.value)
        assert "\n" not in message and message
        for words in entry.get("answer", []):
            assert words in message
        for words in entry.get("answer_lacks", []):
            assert words not in message
        return
    data = session.answer(entry["text"], maps)
    if "intent" in entry:
        assert data["intent"] == entry["intent"]
    if "status" in entry:
        assert data["status"] == entry["status"]
    if "goal" in entry:
        expected = entry["goal"]
        assert data["goal"] == (" ".join(expected.split()).replace("( ", "(")
                                if expected else None)
    if "goal_one_of" in entry:
        assert data["goal"] in entry["goal_one_of"]
    for expected, got in zip(entry.get("objects", []), data["objects"], strict=False):
        if "individual" in expected:
            assert got["individual"] and local_name(got["individual"]) == expected["individual"]
        if "class" in expected:
            assert got["class"] and short(got["class"]) == expected["class"]
        assert 0.0 < got["confidence"] <= 1.0
        if "min_confidence" in expected:
            assert got["confidence"] >= expected["min_confidence"]
    if "objects" in entry:
        assert len(data["objects"]) >= len(entry["objects"])
    if "except" in entry:
        assert sorted(_names(data["except"])) == sorted(entry["except"])
    if "target" in entry:
        target = data["target"]
        if entry["target"] is None:
            assert target is None
        else:
            assert target is not None
            assert entry["target"] in (local_name(target), short(target))
    if "steps" in entry:
        assert [s["intent"] for s in data["steps"]] == entry["steps"]
    if "negated" in entry:
        assert data["negated"] == entry["negated"]
    for key, value in (entry.get("query") or {}).items():
        assert data["query"][key] == value
    for words in entry.get("answer", []):
        assert words in data["answer"]
    for words in entry.get("answer_lacks", []):
        assert words not in data["answer"]
    if entry.get("search"):
        assert data["search"] and all(s["plan"] for s in data["search"])
    else:
        assert not any("plan" in s for s in data["search"]) or data["intent"] == "find"


def test_the_corpus_covers_every_form():
    intents = {e.get("intent") for e in REQUESTS}
    assert len(REQUESTS) >= 80
    assert {"bring", "find", "put", "put-away", "tidy", "dispose", "count", "weigh", "query",
            "none"} <= intents
    assert any(e.get("except") for e in REQUESTS) and any(e.get("steps") for e in REQUESTS)
    assert any(e.get("negated") for e in REQUESTS) and any(e.get("error") for e in REQUESTS)
    assert any(e.get("status") == "ambiguous" for e in REQUESTS)
    assert any(e.get("status") == "impossible" for e in REQUESTS)


@pytest.mark.parametrize("entry", REQUESTS, ids=[f"{n}-{e['text'][:40]}" for n, e in
                                                  enumerate(REQUESTS)])
def test_corpus_request(entry, session, home_files):
    check(entry, session, home_files)


# ------------------------------------------------------------------ must work
def test_water_bottle_grounds_to_the_drinking_bottle_and_plans_a_search(session):
    data = session.answer("bring me the water bottle")
    obj = data["objects"][0]
    assert short(obj["class"]) == "knowrob:DrinkingBottle" and obj["individual"] is None
    assert obj["confidence"] >= 0.9 and "water bottle" in obj["reason"]
    assert data["goal"] == "bring knowrob:DrinkingBottle"
    plan = data["search"][0]["plan"]
    assert plan and plan[0]["action"] in ("inspect", "open")
    assert "To find the water bottle I'll" in data["answer"]


def test_tennis_ball_grounds_by_its_nearest_class_with_a_confidence(session):
    data = session.answer("where is my tennis ball?")
    obj = data["objects"][0]
    assert short(obj["class"]) == "knowrob:Ball"
    assert 0.5 < obj["confidence"] < 1.0
    assert data["intent"] == "find" and data["goal"] == "find knowrob:Ball"
    assert data["search"][0]["plan"] and data["search"][0]["expected_cost"] > 0


def test_a_find_in_a_room_searches_only_that_room(session):
    living_room = {"CoffeeTable112", "Sofa110", "Shelf115"}
    for text in ("look for a cup in the living room", "where is my tennis ball in the living room",
                 "find the milk in the living room"):
        data = session.answer(text)
        assert data["goal"].endswith(" within LivingRoom1"), (text, data["goal"])
        (search,) = data["search"]
        assert local_name(search["within"]) == "LivingRoom1"
        assert {local_name(s["place"]) for s in search["plan"]} == living_room, text
    # two finds: the plans in the order of the goal's phases
    data = session.answer("find a cup in the living room and a book in the kitchen")
    assert data["goal"] == ("(then (find Cup114 within LivingRoom1) "
                            "(find knowrob:BookCopy within Kitchen1))")
    assert [local_name(s["within"]) for s in data["search"]] == ["LivingRoom1", "Kitchen1"]
    assert data["answer"].index("To find a cup") < data["answer"].index("To find a book")

    # a find and then a bring of what it found: one search, said once, planned for each
    data = session.answer("find a book in the kitchen and then bring it")
    assert [local_name(s["within"]) for s in data["search"]] == ["Kitchen1", "Kitchen1"]
    assert all(s["plan"] for s in data["search"])
    assert data["answer"].count("To find") == 1


#: Two rooms, the hallway without furniture: nothing there to search.
HALLWAY_HOME = """\
homekb: 1
namespace: http://homekb.org/homes/hallway#
map: HallwayMap
label: a kitchen and an empty hallway
time: 1700000000
rooms:
  - {name: Kitchen1, class: Kitchen, label: kitchen, box: {x: [0, 4], y: [0, 4]}}
  - {name: Hallway1, class: Hallway, label: hallway, box: {x: [4, 8], y: [0, 4]}}
furniture:
  - {name: TableA, class: Table-PieceOfFurniture, label: table, pose: {x: 1.5, y: 3.4,
     facing: -90}, size: {depth: 0.8, width: 1.2, height: 0.75}}
objects:
  - {name: Mug1, class: DrinkingMug, on: TableA, at: {x: -0.2, y: 0.2},
     size: [0.09, 0.09, 0.10]}
"""


def test_a_room_with_nothing_to_search_restricts_nothing(session, tmp_path):
    home = tmp_path / "hallway.yaml"
    home.write_text(HALLWAY_HOME, encoding="utf-8")
    with pytest.raises(AskError, match="I see Mug1, but it is not in the hallway"):
        session.answer("find a mug in the hallway", [str(home)])
    data = session.answer("where is my tennis ball in the hallway", [str(home)])
    assert data["goal"] == "find knowrob:Ball" and data["search"][0]["within"] is None
    assert [local_name(s["place"]) for s in data["search"][0]["plan"]] == ["TableA"]


#: Three mugs: a red one, a blue one (given as RGB) and one of no recorded colour.
COLOUR_HOME = HALLWAY_HOME.replace("""objects:
  - {name: Mug1, class: DrinkingMug, on: TableA, at: {x: -0.2, y: 0.2},
     size: [0.09, 0.09, 0.10]}
""", """objects:
  - {name: Mug1, class: DrinkingMug, colour: red, on: TableA, at: {x: -0.2, y: 0.2},
     size: [0.09, 0.09, 0.10]}
  - {name: Mug2, class: DrinkingMug, colour: [0.1, 0.2, 0.9], on: TableA,
     at: {x: 0.2, y: 0.2}, size: [0.09, 0.09, 0.10]}
  - {name: Mug3, class: DrinkingMug, on: TableA, at: {x: 0.0, y: -0.2},
     size: [0.09, 0.09, 0.10]}
""")


def test_colours_in_a_home_file_pick_the_mug(session, tmp_path):
    assert "colour: red" in COLOUR_HOME
    home = tmp_path / "colours.yaml"
    home.write_text(COLOUR_HOME, encoding="utf-8")
    assert session.answer("bring me the red mug", [str(home)])["goal"] == "bring Mug1"
    assert session.answer("bring me the blue mug", [str(home)])["goal"] == "bring Mug2"
    assert session.answer("count the blue mugs", [str(home)])["query"] == {"count": 1}
    # no mug is known to be green; the one of no known colour may be, and the answer says so
    data = session.answer("bring me the green mug", [str(home)])
    assert data["goal"] == "bring Mug3"
    assert "none is known to be green; the map records no colour for Mug3" in data["answer"]
    # with the colours of all known, a green one is none of them
    known = tmp_path / "known.yaml"
    known.write_text(COLOUR_HOME.split("  - {name: Mug3")[0], encoding="utf-8")
    with pytest.raises(AskError, match="I see 2 mugs, but none is green: Mug1 is red and "
                                       "Mug2 is blue"):
        session.answer("bring me the green mug", [str(known)])
    assert session.answer("count the green mugs", [str(known)])["query"] == {"count": 0}


#: Three mugs on one table: a small one, a tall one and a wide one.
SIZE_HOME = HALLWAY_HOME.replace("""objects:
  - {name: Mug1, class: DrinkingMug, on: TableA, at: {x: -0.2, y: 0.2},
     size: [0.09, 0.09, 0.10]}
""", """objects:
  - {name: Mug1, class: DrinkingMug, on: TableA, at: {x: -0.2, y: 0.2},
     size: [0.07, 0.07, 0.08]}
  - {name: Mug2, class: DrinkingMug, on: TableA, at: {x: 0.2, y: 0.2},
     size: [0.08, 0.08, 0.16]}
  - {name: Mug3, class: DrinkingMug, on: TableA, at: {x: 0.0, y: -0.2},
     size: [0.13, 0.13, 0.10]}
""")


def test_size_words_pick_the_mug_by_its_box(session, tmp_path):
    assert "size: [0.08, 0.08, 0.16]" in SIZE_HOME
    home = tmp_path / "sizes.yaml"
    home.write_text(SIZE_HOME, encoding="utf-8")
    # volumes 0.39, 1.02 and 1.69 litres; heights 8, 16 and 10 cm
    assert session.answer("bring me the small mug", [str(home)])["goal"] == "bring Mug1"
    assert session.answer("bring me the biggest mug", [str(home)])["goal"] == "bring Mug3"
    assert session.answer("bring me the tall mug", [str(home)])["goal"] == "bring Mug2"
    data = session.answer("bring me the widest mug", [str(home)])
    assert data["goal"] == "bring Mug3" and "the widest" in data["objects"][0]["reason"]


def test_a_size_word_among_things_of_one_size_picks_none_and_says_so(session):
    # the demo's two dinner plates have the same box: "biggest" cannot tell them apart
    data = session.answer("bring me the biggest plate", ["demo"])
    assert data["goal"] in ("bring DinnerPlate102", "bring DinnerPlate44")
    assert "there are 2 plates:" in data["answer"]
    assert "they are all the same size" in data["answer"]


#: Three mugs of which two were weighed.
MASS_HOME = SIZE_HOME.replace("class: DrinkingMug, on: TableA, at: {x: -0.2, y: 0.2},",
                              "class: DrinkingMug, mass: 0.31, on: TableA, at: {x: -0.2, "
                              "y: 0.2},").replace(
    "class: DrinkingMug, on: TableA, at: {x: 0.2, y: 0.2},",
    "class: DrinkingMug, mass: 0.42, on: TableA, at: {x: 0.2, y: 0.2},")


def test_mass_words_pick_by_the_masses_the_map_records(session, tmp_path):
    assert MASS_HOME.count("mass: ") == 2
    home = tmp_path / "masses.yaml"
    home.write_text(MASS_HOME, encoding="utf-8")
    data = session.answer("bring me the heaviest mug", [str(home)])
    assert data["goal"] == "bring Mug2" and "the heaviest" in data["objects"][0]["reason"]
    assert "does not say" not in data["answer"]
    assert session.answer("bring me the lightest mug", [str(home)])["goal"] == "bring Mug1"
    data = session.answer("which mug is the heaviest", [str(home)])
    assert data["query"] == {"objects": [str(data["objects"][0]["individual"])]}
    assert local_name(data["objects"][0]["individual"]) == "Mug2"
    # a yes-or-no comparison of two: by the masses, with the figures
    data = session.answer("is Mug1 heavier than Mug2?", [str(home)])
    assert data["intent"] == "query" and data["query"]["answer"] is False
    assert data["answer"] == "No: Mug2 is heavier: 0.42 kg, against 0.31 kg for Mug1."
    data = session.answer("is Mug1 lighter than Mug2", [str(home)])
    assert data["query"]["answer"] is True and data["answer"].startswith("Yes: Mug1 is lighter")


def test_words_the_map_cannot_judge_are_said_not_carried_into_the_kind(session):
    # no masses in the demo, and nothing records dust: the word chooses none
    for text, word in (("bring me the heaviest cup", "heaviest"),
                       ("bring me the dusty cup", "dusty")):
        data = session.answer(text, ["demo"])
        assert data["goal"] == "bring Cup114"
        assert f"the map does not say which is {word}" in data["answer"]
        assert "there are 7 cups:" in data["answer"]
    data = session.answer("what is the heaviest thing in the fridge", ["demo"])
    assert sorted(local_name(o) for o in data["query"]["objects"]) == [
        "Butter26", "Cheese25", "Yogurt27"]
    assert "the map does not say which is heaviest" in data["answer"]


def test_a_mass_must_be_a_positive_number(session, tmp_path):
    home = tmp_path / "bad_mass.yaml"
    home.write_text(MASS_HOME.replace("mass: 0.42", "mass: -1"), encoding="utf-8")
    with pytest.raises(InputError, match=r"bad_mass.yaml:15: mass of Mug2 must be above 0 kg, "
                                         r"not -1"):
        session.answer("bring me the heaviest mug", [str(home)])


def test_start_coordinates_must_be_finite(capsys):
    assert main(["ask", "where are you", "--from", "nan", "1"]) == 2
    assert "--from needs finite coordinates" in capsys.readouterr().err


def test_a_spared_thing_is_left_out_of_a_later_tidy_as_an_except_would(session):
    spared = session.answer("leave the books alone and then tidy up")
    excepted = session.answer("tidy up but don't touch the books")
    assert [s["intent"] for s in spared["steps"]] == ["none", "tidy"]
    assert spared["steps"][1]["goal"] == excepted["goal"]
    assert "Book111" not in excepted["goal"]


def test_polite_and_indirect_forms_mean_the_same(session):
    a = session.answer("could you get me some water?")
    b = session.answer("I need a drink of water")
    assert (a["intent"], a["goal"]) == (b["intent"], b["goal"]) == ("bring",
                                                                      "bring knowrob:Water")


def test_each_individual_meant_has_its_own_reason(session):
    one = session.answer("bring me a thing from the fridge")["objects"]
    assert len(one) == 1
    kind = {"Yogurt27": "a yogurt", "Butter26": "a butter", "Cheese25": "a cheese"}[
        local_name(one[0]["individual"])]
    assert one[0]["reason"].startswith(kind + " (")
    things = session.answer("bring me all the food in the fridge")["steps"]
    reasons = {local_name(o["individual"]): o["reason"] for step in things
               for o in step["objects"]}
    assert sorted(reasons) == ["Butter26", "Cheese25", "Yogurt27"]
    assert reasons["Butter26"].startswith("a butter (")
    assert reasons["Cheese25"].startswith("a cheese (")
    assert reasons["Yogurt27"].startswith("a yogurt (")


def test_a_stated_place_picks_the_reading(session):
    data = session.answer("put the cup on the counter in the drawer")
    assert data["readings"] == 2
    assert data["steps"][0]["objects"][0]["phrase"] == "the cup on the counter"


def test_interactive_choice_is_asked(monkeypatch, capsys):
    import io

    monkeypatch.setattr("sys.stdin", io.StringIO("2\n"))
    assert main(["ask", "bring me the cup", "--interactive", "--json"]) == 0
    out = capsys.readouterr()
    data = json.loads(out.out)
    assert "Which cup do you mean" in out.err
    assert data["goal"] == "bring Cup46" and data["status"] == "ok"


def test_interactive_asks_only_for_the_reading_chosen(monkeypatch, capsys):
    import io

    # the reading "the drawer in the kitchen" would ask which cup and which drawer; the
    # reading kept ("the cup in the drawer", unique, to the kitchen) asks nothing
    monkeypatch.setattr("sys.stdin", io.StringIO("2\n2\n2\n"))
    assert main(["ask", "put the cup in the drawer in the kitchen", "--interactive",
                 "--json"]) == 0
    out = capsys.readouterr()
    assert "do you mean" not in out.err
    assert json.loads(out.out)["objects"][0]["individual"].endswith("#Cup67")


# ------------------------------------------------------------------ command line
@pytest.mark.parametrize("text, words", [
    ("", "You did not ask anything"),
    ("blorf florb", "I could not read a request"),
    ("bring me the dog", "I don't see any dogs here"),
    ("put the cup in the flurble", "I don't know what 'the flurble' is"),
    ("where is knowrob:Cup67') , shell('ls", "I don't see any"),
    ("bring me the " + "x" * 20000, "more than 600 characters"),
])
def test_bad_input_is_one_line_and_exit_2(capsys, text, words):
    assert main(["ask", text]) == 2
    out = capsys.readouterr()
    assert out.out == ""
    lines = out.err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("homekb ask: error: ")
    assert words in lines[0] and "Traceback" not in out.err
    assert len(lines[0]) < 1000  # (a huge request is not echoed back)


def test_bad_input_with_json_is_a_json_error_and_exit_2(capsys):
    assert main(["ask", "bring me the dog", "--json"]) == 2
    data = json.loads(capsys.readouterr().out)
    assert data["error"].startswith("I don't see any dogs here")
    # with the interpretation: what the phrase was taken as, and why it failed
    assert data["intent"] == "bring" and data["status"] == "unknown" and data["goal"] is None
    assert data["objects"][0]["phrase"] == "the dog" and data["objects"][0]["individual"] is None


def test_impossible_exits_1_with_the_reason(capsys):
    assert main(["ask", "throw away the milk"]) == 1
    assert "no bin in this home" in capsys.readouterr().out


def test_text_answer_has_the_goal(capsys):
    assert main(["ask", "put the milk in the fridge"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("I'll put the milk") and out[1] == \
        "goal: (in CowsMilk-Product101 Refrigerator20)"


def test_batch_answers_each_line_with_a_kb_per_map(tmp_path, capsys, home_files):
    batch = tmp_path / "requests.jsonl"
    lines = [{"text": "count the cups"},
             {"text": "recycle a bottle and then a can", "map": home_files["recycling"]},
             {"text": "bring me the dog"}, {"text": 3},
             {"text": "count the cans", "map": [home_files["recycling"]]}]
    batch.write_text("\n".join(json.dumps(x) for x in lines) + "\nnot json\n")
    frozen = gc.get_freeze_count()
    try:
        assert main(["ask", "--batch", str(batch)]) == 2
        # a batch process keeps its homes: they are frozen out of the collector's sight
        assert gc.get_freeze_count() > frozen
    finally:
        gc.unfreeze()  # the test process builds and drops many homes
    answers = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert [a["line"] for a in answers] == [1, 2, 3, 4, 5, 6]
    assert answers[0]["query"] == {"count": 7}
    assert answers[1]["goal"] == "(then (in Bottle1 BottleBin1) (in Can1 CanBin1))"
    assert "I don't see any dogs here" in answers[2]["error"]
    # a line homekb cannot act on carries its interpretation, as ask --json does
    assert answers[2]["status"] == "unknown" and answers[2]["intent"] == "bring"
    assert "text" in answers[3]["error"] and "not JSON" in answers[5]["error"]
    assert answers[4]["query"] == {"count": 2}


def test_a_session_freezes_its_homes_only_when_asked():
    frozen = gc.get_freeze_count()
    Session(argparse.Namespace(start=None, seed=0, knowrob_owl=None)).home(None)
    assert gc.get_freeze_count() == frozen


def test_run_carries_a_put_goal_out(capsys):
    status = main(["ask", "put the cup on the counter on the kitchen table", "--run", "--json"])
    data = json.loads(capsys.readouterr().out)
    assert data["goal"] == "(on Cup81 KitchenTable100)"
    assert data["run"]["status"] == "success" and data["run"]["verified"] is True
    assert status == 0
    actions = [step["action"] for step in data["run"]["steps"]]
    assert "pick-up" in actions and "place-on" in actions


def test_run_without_a_goal_answers_and_exits_0(capsys):
    # "count the cups" --run: understood, nothing for the robot to carry out; not bad input
    status = main(["ask", "count the cups", "--run"])
    out = capsys.readouterr()
    assert status == 0
    assert "There are 7 cups" in out.out and "goal:" not in out.out
    assert "nothing to carry out" in out.err


def _mutated(text: str, rng, pool: list[str]) -> str:
    """``text`` with one word dropped, inserted, swapped or replaced, or its end taken
    from another request."""
    said = text.split()
    how = rng.randrange(5)
    if how == 0 and len(said) > 1:
        del said[rng.randrange(len(said))]
    elif how == 1:
        said.insert(rng.randrange(len(said) + 1), rng.choice(pool))
    elif how == 2 and len(said) > 1:
        i, j = rng.randrange(len(said)), rng.randrange(len(said))
        said[i], said[j] = said[j], said[i]
    elif how == 3:
        other = rng.choice(REQUESTS)["text"].split()
        said = said[:rng.randrange(len(said) + 1)] + other[rng.randrange(len(other) + 1):]
    elif said:
        said[rng.randrange(len(said))] = rng.choice(pool)
    return " ".join(said)


def test_mutated_corpus_requests_get_an_answer_or_a_plain_error(session, home_files):
    """Requests the corpus does not hold (its own, a word dropped, added, swapped or
    replaced by one of the lexicon's phrases or a noun): each is answered or refused
    with a one-line sentence, never a traceback."""
    rng = random.Random(7)
    pool = [p for phrases in LEXICON.values() for p in phrases] + \
        "cup milk fridge drawer table sofa it them cans everything".split()
    usable = [e for e in REQUESTS if e.get("map", "demo") in ("demo", "recycling")]
    answered = refused = 0
    for _ in range(400):
        entry = rng.choice(usable)
        text = _mutated(entry["text"], rng, pool)
        maps = [home_files[entry.get("map", "demo")]]
        try:
            data = session.answer(text, maps)
        except AskError as exc:
            assert str(exc) and "\n" not in str(exc) and "Traceback" not in str(exc), text
            refused += 1
            continue
        assert isinstance(data["answer"], str) and data["answer"], text
        answered += 1
    assert answered > 50 and refused > 50  # both paths were taken
