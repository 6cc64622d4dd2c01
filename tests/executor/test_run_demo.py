"""Plan and execute the demo task on the demo home, checked on the simulated poses.

The task (``make demo``): Cup81 from the counter into Drawer50, which must be
opened and closed, and the milk from the kitchen table into the refrigerator. The
run plans, executes, monitors; the checks read the whole simulation back into the
KB and ask the computables.
"""

from __future__ import annotations

import numpy as np
import pytest

from homekb.executor.run import DEMO_GOAL, Executor, load_world, place_robot
from homekb.executor.state import read_back
from homekb.kb.computables import IN
from homekb.kb.maps import open_kb
from homekb.kb.namespaces import KNOWROB, local_name
from homekb.planning.problem import is_opened

CUP, DRAWER = KNOWROB.Cup81, KNOWROB.Drawer50
MILK, FRIDGE = KNOWROB["CowsMilk-Product101"], KNOWROB.Refrigerator20


@pytest.fixture(scope="module")
def demo_run():
    kb = open_kb(["demo"])
    world, _ = load_world(kb)
    robot = place_robot(world)
    read_back(world)
    before = {iri: world.object_pose(iri)[:3, 3].copy() for iri in world.objects}
    assert (CUP, KNOWROB["on-Physical"], KNOWROB.CounterTop80) in kb.derived
    assert (MILK, IN, FRIDGE) not in kb.derived
    report = Executor(world, robot).run(DEMO_GOAL)
    read_back(world)  # the whole simulated state, not only what the robot knows
    kb.refresh()
    after = {iri: world.object_pose(iri)[:3, 3].copy() for iri in world.objects}
    yield kb, world, report, before, after
    robot.close()
    world.close()


def test_the_run_succeeds_and_verifies(demo_run):
    _, _, report, _, _ = demo_run
    assert report.status == "success", report.reason
    assert report.verified and report.unmet == []
    actions = [s.action for s in report.steps]
    assert {"open", "pick-up", "place-in", "close"} <= set(actions)
    assert all(s.outcome in ("succeeded", "failed") and s.attempts >= 1 for s in report.steps)
    data = report.to_dict()
    assert {"status", "steps", "replans", "verified"} <= set(data)
    assert all({"action", "args", "outcome", "attempts"} <= set(s) for s in data["steps"])
    assert report.sim_seconds > 30 and report.timing["simulation"] > 0


def test_the_cup_ends_inside_the_drawer_and_the_drawer_closed(demo_run):
    kb, world, _, _, after = demo_run
    assert (CUP, IN, DRAWER) in kb.derived
    joint = world.articulation_of(DRAWER)
    assert world.joint_value(joint) <= 0.02
    assert not is_opened(kb, DRAWER)
    # below the counter top, on the drawer's floor
    assert after[CUP][2] < 0.86


def test_the_milk_ends_inside_the_refrigerator_with_its_door_closed(demo_run):
    kb, world, _, _, after = demo_run
    assert (MILK, IN, FRIDGE) in kb.derived
    door = world.articulation_of(FRIDGE)
    assert world.joint_value(door) <= 0.05
    assert not is_opened(kb, FRIDGE)
    low, high = world.aabb(world.bodies[FRIDGE])
    assert np.all(after[MILK] > low) and np.all(after[MILK] < high)


def test_nothing_else_moved_more_than_2_cm(demo_run):
    _, _, _, before, after = demo_run
    moved = {local_name(str(iri)): round(float(np.linalg.norm(after[iri] - before[iri])), 3)
             for iri in before if iri not in (CUP, MILK)}
    assert {name: d for name, d in moved.items() if d > 0.02} == {}


def test_the_dishwasher_door_let_down_is_closed_again_by_a_plan():
    kb = open_kb(["demo"])
    world, _ = load_world(kb)
    robot = place_robot(world, (1.35, 2.7))
    try:
        report = Executor(world, robot).run("(then (opened Dishwasher30) (closed Dishwasher30))")
        assert report.status == "success" and report.verified, report.reason
        door = world.articulation_of(KNOWROB.Dishwasher30)
        opened = max(s.observed["state"]["joints"].get("Hinge32", (0, 0))[1]
                     for s in report.steps if "state" in s.observed)
        assert opened >= 0.5 * door.limits[1]
        assert world.joint_value(door) <= 0.05 * door.limits[1]
        close = [s for s in report.steps if s.action == "close"][-1]
        assert "door's edge" in close.message  # its handle faces the floor when let down
    finally:
        robot.close()
        world.close()
