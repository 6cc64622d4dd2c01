"""A cup put into the dishwasher, executed: Cup114 from the coffee table into Dishwasher30.

The dishwasher stands under the counter; its door, let down, lies 0.74 m out in front
of it, a few centimetres over the floor. An arm swinging down into it from the carrying
pose strikes the counter's edge, so the put comes in from the front
(:meth:`Primitives._in_from_front`): the hand out in front of a spot near the middle,
down there, level in over the door, down, and back out the same way. One world and one
run of ``(in Cup114 Dishwasher30)``; checked on the simulated poses and the door's joint
after it.
"""

from __future__ import annotations

import numpy as np
import pybullet as p
import pytest
from resting import assert_upright_inside, demo_run

from homekb.executor.state import read_back
from homekb.kb.computables import IN, relations_of
from homekb.kb.namespaces import KNOWROB
from homekb.planning.problem import AJAR_SHARE

CUP, DISHWASHER, OTHER = KNOWROB.Cup114, KNOWROB.Dishwasher30, KNOWROB.Cup34
#: The cup already in the dishwasher may move this far (metres).
MOVED_LIMIT = 0.02


@pytest.fixture(scope="module")
def dishwasher_run():
    yield from demo_run("(in Cup114 Dishwasher30)")


def test_the_run_puts_the_cup_in_and_its_goal_is_verified(dishwasher_run):
    report = dishwasher_run.report
    assert report.status == "success", report.reason
    assert report.verified
    puts = [s for s in report.steps if s.action == "place-in"]
    assert puts and puts[-1].outcome == "succeeded"
    assert "in Dishwasher30" in puts[-1].message


def test_the_cup_stands_upright_inside_the_dishwasher(dishwasher_run):
    kb, world = dishwasher_run.kb, dishwasher_run.world
    assert_upright_inside(kb, world, CUP, DISHWASHER)
    # on the floor of the dishwasher, not on the door or in the air
    box = relations_of(kb).box(DISHWASHER)
    low = p.getAABB(world.objects[CUP].body, physicsClientId=world.client)[0]
    assert low[2] < box.center[2] - box.half[2] + 0.1
    speed = np.linalg.norm(p.getBaseVelocity(world.objects[CUP].body,
                                             physicsClientId=world.client)[0])
    assert speed < 0.01


def test_the_door_is_closed_and_the_kb_has_the_cup_in_the_dishwasher(dishwasher_run):
    kb, world = dishwasher_run.kb, dishwasher_run.world
    door = world.articulation_of(DISHWASHER)
    low, high = door.limits
    assert world.joint_value(door) - low <= AJAR_SHARE * (high - low)
    read_back(world)
    assert DISHWASHER in set(kb.derived.objects(CUP, IN))


def test_the_cup_already_in_the_dishwasher_stays_where_it_was(dishwasher_run):
    world, start = dishwasher_run.world, dishwasher_run.start
    moved = float(np.linalg.norm(world.object_pose(OTHER)[:3, 3] - start[OTHER][:3, 3]))
    assert moved <= MOVED_LIMIT
