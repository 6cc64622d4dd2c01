"""``homekb run "find OBJECT"`` and ``"bring OBJECT"``: the staged search carried out in pybullet.

The must-work case: on the demo home Cup67 is moved, in the simulation only, from
Drawer13 into the closed cutlery drawer Drawer50; the KB still believes the old place.
The run searches as ``homekb search`` plans, sees the cup with the camera, picks it and
brings it back. A small kitchen (one table, a counter, a drawer) keeps the other runs
short: a class found by the camera, and an object that is nowhere.
"""

from __future__ import annotations

import io
import json
import math
import re
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path

import numpy as np
import pytest
from rdflib import URIRef

from homekb.cli import main
from homekb.executor.faults import FaultInjector, Faults
from homekb.executor.run import Executor, RunOptions, check_goal, load_world, place_robot
from homekb.executor.search_run import START_TOLERANCE, parse_search_goal
from homekb.executor.state import held_object
from homekb.kb.computables import IN
from homekb.kb.errors import HomekbError
from homekb.kb.maps import open_kb
from homekb.kb.namespaces import KNOWROB, local_name
from homekb.kb.observe import not_seen
from homekb.planning.priors import PriorModel
from homekb.planning.search import plan_steps, problem, staged
from homekb.planning.search_space import SearchSpace

CUP = KNOWROB.Cup67
#: Inside Drawer50 (box centre 2.55, 3.70, 0.77; floor at 0.70), off the fork's side.
IN_DRAWER50 = (2.70, 3.62, 0.76)
#: A progress line of a step ("  3. look Drawer13: ok ...").
STEP_LINE = re.compile(r"^\s*\d+\. ")
#: The cup, held at the start, hangs over the chassis: this close (metres) to the start.
AT_START = 0.5

SMALL_HOME = """\
homekb: 1
map: SemanticEnvironmentMap_SmallKitchen
label: a kitchen with a table and a counter over one drawer
time: 1700000000
rooms:
  - {name: Kitchen1, class: Kitchen, box: {x: [0, 4], y: [0, 4]}}
furniture:
  - {name: Chest1, class: Cupboard, pose: {x: 2.55, y: 3.70, z: 0.30, facing: -90},
     size: {depth: 0.60, width: 0.60, height: 0.60}}
  - name: Drawer50
    class: Drawer
    pose: {x: 2.55, y: 3.70, z: 0.77, facing: -90}
    size: {depth: 0.60, width: 0.60, height: 0.18}
    parts:
      - name: Door51
        joint: {name: Slider52, type: prismatic, min: 0.0, max: 0.45}
        parts:
          - {name: Handle53, class: Handle, size: [0.03, 0.30, 0.02]}
  - {name: CounterTop80, class: CounterTop, pose: {x: 2.55, y: 3.675, z: 0.88, facing: -90},
     size: {depth: 0.65, width: 0.60, height: 0.04}}
  - {name: KitchenTable100, class: KitchenTable, pose: {x: 2.4, y: 1.5, yaw: 0},
     size: {depth: 0.80, width: 1.40, height: 0.75}}
objects:
  - {name: DinnerFork54, class: DinnerFork, in: Drawer50, at: {y: 0.10},
     size: [0.20, 0.03, 0.02]}
  - {name: Cup81, class: Cup, on: KitchenTable100, at: {x: 0.1, y: 0.3},
     size: [0.08, 0.08, 0.10]}
"""
#: The demo home's tall pull-out (1.32 m high, 0.29 m wide) with Cup67 on its floor.
TALL_HOME = """\
homekb: 1
map: SemanticEnvironmentMap_TallPullOut
label: a kitchen with a table and a tall pull-out
time: 1700000000
rooms:
  - {name: Kitchen1, class: Kitchen, box: {x: [0, 4], y: [0, 4]}}
furniture:
  - name: Drawer13
    class: Drawer
    pose: {x: 0.8445, y: 3.714, facing: -90}
    size: {depth: 0.572, width: 0.289, height: 1.318}
    parts:
      - name: Door16
        class: Door
        joint: {name: Slider17, type: prismatic, min: 0.0, max: 0.48}
        parts:
          - {name: Handle18, class: Handle, size: [0.03, 0.20, 0.02], at: {z: 0.55}}
  - {name: KitchenTable100, class: KitchenTable, pose: {x: 2.4, y: 1.5, yaw: 0},
     size: {depth: 0.80, width: 1.40, height: 0.75}}
objects:
  - {name: Cup67, class: Cup, in: Drawer13, at: {x: 0.05, y: 0.0}, size: [0.08, 0.08, 0.10]}
"""


@pytest.fixture(scope="module")
def homes(tmp_path_factory) -> dict[str, Path]:
    folder = tmp_path_factory.mktemp("homes")
    paths = {}
    for name, text in (("small", SMALL_HOME), ("tall", TALL_HOME)):
        paths[name] = folder / f"{name}.yaml"
        paths[name].write_text(text, encoding="utf-8")
    return paths


def test_goal_forms_are_recognised_and_bad_objects_rejected_before_simulation():
    kb = open_kb(["demo"])
    bring = parse_search_goal(kb, "bring Cup67")
    assert (bring.verb, bring.target, bring.instance) == ("bring", CUP, True)
    find = parse_search_goal(kb, "(find knowrob:Cup)")
    assert (find.verb, find.target, find.instance) == ("find", KNOWROB.Cup, False)
    assert parse_search_goal(kb, "find the cup").target == KNOWROB.Cup
    assert parse_search_goal(kb, "(in Cup81 Drawer50)") is None
    phases = check_goal(kb, "(then (bring Cup67) (closed Drawer50))")
    assert [parse_search_goal(kb, p) is not None for p in phases] == [True, False]
    for bad in ("find Cup6", "bring", "(find Cup67", "find Drawer50", "find xyzzy"):
        with pytest.raises(HomekbError):
            check_goal(kb, bad)


def test_bring_finds_the_moved_cup_in_another_closed_drawer_and_brings_it_back():
    kb = open_kb(["demo"])
    world, _ = load_world(kb)
    robot = place_robot(world)
    start = (robot.x, robot.y)
    FaultInjector(Faults(moved=[("Cup67", IN_DRAWER50)]), world, robot).install()
    # the search must not cheat: count the steps done whenever the simulated cup is read
    done: list[str] = []
    reads: list[int] = []
    true_pose = world.object_pose

    def object_pose(iri):
        if iri == CUP:
            reads.append(sum(1 for line in done if STEP_LINE.match(line)))
        return true_pose(iri)

    world.object_pose = object_pose  # type: ignore[method-assign]
    try:
        report = Executor(world, robot, RunOptions(progress=done.append)).run("bring Cup67")
        world.object_pose = true_pose  # type: ignore[method-assign]
        cup = world.object_pose(CUP)
        assert report.status == "success" and report.verified, report.reason
        search = report.searches[0]
        searched = [local_name(e["place"]) for e in search["searched"]]
        planned = [local_name(p["place"]) for p in search["plan"]]
        # searched as planned (the plan `homekb search Cup67` prints from the start), up
        # to the drawer where the camera saw the cup; the last-seen place first
        assert searched == planned[:len(searched)] and searched[-1] == "Drawer50"
        fresh = open_kb(["demo"])
        alone = plan_steps(problem(SearchSpace(fresh), PriorModel(fresh), ["Cup67"],
                                   start=start), staged)
        assert planned == [local_name(str(step.landmark)) for step, _, _ in alone]
        assert searched[0] == "Drawer13" and search["searched"][0]["not_seen"] == ["Cup67"]
        assert search["found"]["place"] == str(KNOWROB.Drawer50)
        # the first read of the simulated cup came after the look that saw it
        look = next(s for s in report.steps if s.action == "look"
                    and "Cup67" in s.observed.get("seen", {}))
        assert reads and min(reads) >= look.number
        # brought back: held, at the start
        assert held_object(world) == CUP
        assert math.dist((robot.x, robot.y), start) <= START_TOLERANCE
        assert math.dist(cup[:2, 3], start) <= AT_START and cup[2, 3] > 0.5
        # the KB's pose of the cup is the simulated one, no longer in Drawer13
        assert np.linalg.norm(kb.pose(CUP)[:3, 3] - cup[:3, 3]) < 0.01
        assert (CUP, IN, KNOWROB.Drawer13) not in kb.derived and not not_seen(kb, CUP)
        # every drawer opened was closed again
        opened = [URIRef(e["place"]) for e in search["searched"] if e["opened"]]
        assert all(e["closed"] for e in search["searched"] if e["opened"])
        assert {local_name(p) for p in opened} == {"Drawer13", "Drawer50"}
        for place in opened:
            art = world.articulation_of(place)
            assert world.joint_value(art) < 0.02 * (art.limits[1] - art.limits[0])
        actions = [s.action for s in report.steps]
        assert actions.count("open") == 2 and actions.count("close") == 2
        assert "pick-from" in actions and all(s.outcome == "succeeded" for s in report.steps)
    finally:
        world.object_pose = true_pose  # type: ignore[method-assign]
        robot.close()
        world.close()


def test_find_a_class_by_its_phrase_updates_the_kb_from_the_camera(homes):
    kb = open_kb([str(homes["small"])])
    world, _ = load_world(kb)
    robot = place_robot(world)
    try:
        faults = Faults(moved=[("Cup81", (2.10, 1.20, 0.80))])  # 33 cm from the map's pose
        report = Executor(world, robot, RunOptions(), faults).run("find the cup")
        assert report.status == "success" and report.verified, report.reason
        found = report.searches[0]["found"]
        assert local_name(found["object"]) == "Cup81"
        assert found["place"] == str(KNOWROB.KitchenTable100)
        truth = world.object_pose(KNOWROB.Cup81)[:3, 3]
        assert np.linalg.norm(kb.pose(KNOWROB.Cup81)[:3, 3] - truth) < 0.05  # the camera's
        assert not [s for s in report.steps if s.action in ("open", "pick-up")]
    finally:
        robot.close()
        world.close()


def test_find_of_what_is_nowhere_fails_cleanly_with_the_places_searched(homes):
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        code = main(["run", "find tennis ball", "--map", str(homes["small"]), "--json"])
    assert code == 1
    data = json.loads(out.getvalue())
    assert data["status"] == "failed" and data["verified"] is False
    assert data["replans"] == 0
    assert "Ball not found: searched 4 places" in data["reason"]
    searched = data["searched"]
    assert [(local_name(e["place"]), e["action"]) for e in searched] == [
        ("CounterTop80", "inspect"), ("Chest1", "inspect"), ("KitchenTable100", "inspect"),
        ("Drawer50", "open")]
    assert searched[-1]["opened"] and searched[-1]["closed"]
    assert searched[-1]["seen"] == ["DinnerFork54"]
    for step in data["steps"]:
        assert {"action", "args", "outcome", "attempts"} <= set(step)
    assert [s["action"] for s in data["steps"]].count("look") == 4
    assert "search for Ball" in err.getvalue()


def test_the_hand_camera_looks_down_into_a_tall_pull_out_the_mast_camera_cannot(homes):
    kb = open_kb([str(homes["tall"])])
    world, _ = load_world(kb)
    robot = place_robot(world)
    try:
        executor = Executor(world, robot, RunOptions())
        synced: list[URIRef] = []  # what the run reads back from the simulation
        sync = executor._sync

        def recorded_sync(moved):
            synced.extend(moved)
            return sync(moved)

        executor._sync = recorded_sync  # type: ignore[method-assign]
        report = executor.run("find Cup67")
        assert report.status == "success" and report.verified, report.reason
        look = next(s for s in report.steps if s.action == "look")
        assert "then down from the hand" in look.message
        assert not look.observed["looks"][0].endswith("Cup67")  # the mast saw no cup
        assert "Cup67" in look.observed["seen"]
        assert report.searched[0]["opened"] and report.searched[0]["closed"]
        art = world.articulation_of(KNOWROB.Drawer13)
        assert world.joint_value(art) < 0.01
        # the KB's cup is what the camera saw, moved back with the drawer's front as
        # the robot closed it, never read back from the simulation: so this compares
        # the robot's belief with the truth
        assert CUP not in synced
        truth = world.object_pose(CUP)[:3, 3]
        assert np.linalg.norm(kb.pose(CUP)[:3, 3] - truth) < 0.05
    finally:
        robot.close()
        world.close()


def test_a_place_outside_the_image_frame_is_not_in_view():
    # a NonDetection needs the believed point in the image, not only a free line of sight
    from homekb.executor.primitives import Primitives

    eye, target = (0.0, 0.0, 1.5), (1.0, 0.0, 0.8)
    assert Primitives.in_frame(eye, target, target)
    assert Primitives.in_frame(eye, target, (1.0, 0.3, 0.8))
    assert not Primitives.in_frame(eye, target, (-1.0, 0.0, 0.8))  # behind the camera
    assert not Primitives.in_frame(eye, target, (1.0, 1.5, 0.8))   # beside the frame
    assert not Primitives.in_frame(eye, target, (1.0, 0.0, 3.0))   # above it
    # looking straight down (the hand camera), upright along the heading
    down, up = (1.0, 1.0, 0.7), (1.0, 0.0, 0.0)
    assert Primitives.in_frame((1.0, 1.0, 1.5), down, (1.2, 1.1, 0.7), up)
    assert not Primitives.in_frame((1.0, 1.0, 1.5), down, (2.5, 1.0, 0.7), up)


def test_a_container_that_does_not_open_is_not_counted_as_searched(homes):
    kb = open_kb([str(homes["small"])])
    world, _ = load_world(kb)
    robot = place_robot(world)
    try:
        faults = Faults(stuck=["Drawer50"])
        report = Executor(world, robot, RunOptions(), faults).run("find tennis ball")
        assert report.status == "failed" and not report.verified
        drawer = [e for e in report.searched if local_name(e["place"]) == "Drawer50"]
        assert drawer and drawer[0]["skipped"] == "not opened"
        assert not drawer[0]["looked"] and not drawer[0]["seen"]
        assert "searched 3 places" in report.reason, report.reason
        assert "1 not looked at (open Drawer50: not opened)" in report.reason, report.reason
        # nothing recorded as not seen in a drawer the camera never looked into
        assert not not_seen(kb, KNOWROB.DinnerFork54)
    finally:
        robot.close()
        world.close()


def _run_on_demo(goal: str, options: RunOptions | None = None):
    """Run ``goal`` on a fresh demo home: (the report, where the robot started)."""
    kb = open_kb(["demo"])
    world, _ = load_world(kb)
    robot = place_robot(world)
    start = (robot.x, robot.y)
    try:
        return Executor(world, robot, options or RunOptions()).run(goal), start
    finally:
        robot.close()
        world.close()


def test_find_within_a_room_looks_only_there_as_search_within_plans_it():
    from homekb.planning.search import places_within

    # the kitchen's cups are nearer the start; the search may only look in the room
    report, start = _run_on_demo("find cup within LivingRoom1")
    assert report.status == "success" and report.verified, report.reason
    search = report.searches[0]
    planned = [local_name(p["place"]) for p in search["plan"]]
    assert sorted(planned) == ["CoffeeTable112", "Shelf115", "Sofa110"]
    assert local_name(search["found"]["object"]) == "Cup114"
    fresh = open_kb(["demo"])
    space = SearchSpace(fresh)
    alone = plan_steps(problem(space, PriorModel(fresh), ["cup"], start=start,
                               places=places_within(space, KNOWROB.LivingRoom1)), staged)
    assert planned == [local_name(str(step.landmark)) for step, _, _ in alone]


@pytest.mark.parametrize("goal, words", [
    ("find cup within Cup81", "Cup81 is a thing, not a room or furniture"),
    ("find cup within", "'within' needs a room or piece of furniture"),
    ("find cup within Garage", "unknown room or furniture 'Garage'"),
])
def test_a_bad_search_area_is_refused_before_simulation(goal, words):
    with pytest.raises(HomekbError) as info:
        parse_search_goal(open_kb(["demo"]), goal)
    assert words in str(info.value)


def test_what_the_camera_sees_outside_the_area_is_not_found():
    # the kitchen table's look also takes in the living room's book (Book111)
    report, _ = _run_on_demo("find book within Kitchen1", RunOptions(max_places=1))
    search = report.searches[0]
    assert local_name(search["searched"][0]["place"]) == "KitchenTable100"
    assert "Book111" in search["searched"][0]["seen"]
    assert report.status == "gave-up" and search["found"] is None, report.reason


def test_what_stands_on_the_counter_is_not_in_the_drawer_below():
    # looking into Drawer57 the camera also sees DinnerFork83 on the counter above it
    report, _ = _run_on_demo("find fork within Drawer57")
    search = report.searches[0]
    assert [local_name(e["place"]) for e in search["searched"]] == ["Drawer57"]
    assert "DinnerFork83" in search["searched"][0]["seen"]
    assert report.status == "failed" and search["found"] is None, report.reason
    assert search["searched"][0]["closed"]  # the drawer was closed again
