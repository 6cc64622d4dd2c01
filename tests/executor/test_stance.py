"""Where the base stands to open a door (:meth:`Primitives._stance`), on the demo home.

The dishwasher's door, let down, opens to about 1.34 of the 1.49 rad aimed for from any
stance: no stance reaches the whole path, and the search used to go through every spot
and then pull from straight in front, unchecked. Now the first stance from which the
path is in reach as far as the joint counts as there (:meth:`Primitives._there`) is
chosen, and the door opens from it. And after a put into the dishwasher, the stances to
close it from may all be reached only the long way round from where the base stands: it
goes in front of the door first.
"""

from __future__ import annotations

import pytest
from resting import demo_run

from homekb.executor.primitives import Primitives
from homekb.executor.robot import Robot
from homekb.executor.world import build_from_kb
from homekb.kb.maps import open_kb
from homekb.kb.namespaces import KNOWROB


@pytest.fixture()
def scene():
    kb = open_kb(["demo"])
    world = build_from_kb(kb)
    robot = Robot(world, 1.35, 2.2, 1.57)
    yield world, robot, Primitives(world, robot)
    robot.close()
    world.close()


def test_there_is_within_a_tenth_of_the_range_opening_and_a_twentieth_closing(scene):
    world, _, prims = scene
    door = world.articulation_of(KNOWROB.Dishwasher30)
    low, high = door.limits
    span = high - low
    goal = low + 0.95 * span
    assert prims._there(door, low, goal, goal - 0.09 * span)
    assert not prims._there(door, low, goal, goal - 0.11 * span)
    assert prims._there(door, goal, low, low + 0.04 * span)
    assert not prims._there(door, goal, low, low + 0.06 * span)


def test_the_dishwasher_opens_from_a_checked_stance(scene, monkeypatch):
    world, _, prims = scene
    chosen = []
    search = Primitives._stance

    def recorded(self, *args, **kwargs):  # noqa: ANN001, ANN002, ANN003, ANN202
        stance = search(self, *args, **kwargs)
        chosen.append(stance)
        return stance

    monkeypatch.setattr(Primitives, "_stance", recorded)
    door = world.articulation_of(KNOWROB.Dishwasher30)
    low, high = door.limits
    result = prims.open(KNOWROB.Dishwasher30)
    assert result.success, result.message
    assert chosen and chosen[0] is not None  # checked, not the unchecked fallback
    assert world.joint_value(door) >= low + 0.8 * (high - low)


@pytest.fixture(scope="module")
def counter_cup_run():
    searches = []  # each stance search: how many stances it set aside as far, and its answer
    search = Primitives._stance

    def recorded(self, *args, **kwargs):  # noqa: ANN001, ANN002, ANN003, ANN202
        stance = search(self, *args, **kwargs)
        far = args[8] if len(args) > 8 else kwargs.get("far")
        searches.append((len(far) if far else 0, stance))
        return stance

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(Primitives, "_stance", recorded)
        for run in demo_run("(in Cup81 Dishwasher30)"):
            yield run, searches


def test_the_dishwasher_is_closed_after_the_put_without_a_replan(counter_cup_run):
    # after the put of the cup from the counter, the stances to close the door let down
    # from were all on its far side, round the kitchen table; the base now goes in front
    # of the door first and asks again (Primitives._actuate), where the close failed from
    # straight in front and was tried again
    run, searches = counter_cup_run
    report = run.report
    assert report.status == "success", report.reason
    assert report.verified
    assert report.replans == 0, [(s.action, s.outcome, s.message) for s in report.steps]
    closes = [s for s in report.steps if s.action == "close"]
    assert len(closes) == 1 and closes[0].outcome == "succeeded"
    # the close's first search found stances only the long way round, the next one (from
    # in front of the door) one near
    detour = next(k for k, (far, stance) in enumerate(searches) if far and stance is None)
    assert searches[detour + 1][1] is not None
