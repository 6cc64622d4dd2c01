"""A plate picked by its rim and put into the dishwasher, executed: DinnerPlate102 from
the kitchen table into Dishwasher30.

The plate is held by its rim, the hand pitched down at its near rim
(:meth:`Primitives._rim_pick`). Level and low over the dishwasher's floor, the hand strikes
the let-down door in front of the dishwasher or the walls beside the plate, so the put
tries the plate tilted, its far rim down, and lets it fall flat
(:meth:`Primitives._put_down_by_rim_into`), every way checked clear before the base
drives. Two worlds, one run of ``(in DinnerPlate102 Dishwasher30)`` in each: the demo
home as it is, and with every object on a surface and the robot's start moved a few
centimetres (as one of the jittered runs of bench/bench_run.py moves them: held and
brought from there, the plate went in at the first spot only at tilts of 25 to 30
degrees, which the fixed tilts 0, 20 and 40 degrees missed); checked on the simulated
poses and the door's joint after it.
"""

from __future__ import annotations

import numpy as np
import pybullet as p
import pytest
from resting import assert_upright_inside, demo_run

from homekb.executor.state import read_back
from homekb.kb.computables import IN, relations_of
from homekb.kb.jitter import jitter
from homekb.kb.namespaces import KNOWROB
from homekb.kb.store import KnowledgeBase
from homekb.planning.problem import AJAR_SHARE

PLATE, DISHWASHER, OTHER = KNOWROB.DinnerPlate102, KNOWROB.Dishwasher30, KNOWROB.Cup34
#: The cup already in the dishwasher may move this far (metres).
MOVED_LIMIT = 0.02


#: The second world: every object on a surface and the robot's start moved by up to this
#: far (metres), with the random numbers of this seed, as bench/bench_run.py's seed 2
#: moves them.
JITTER, SEED = 0.05, 2


def moved(kb: KnowledgeBase) -> tuple[float, float]:
    """Move the objects on surfaces in ``kb`` (:func:`jitter`); the robot's start."""
    return jitter(kb, SEED, JITTER)


@pytest.fixture(scope="module", params=["as placed", "moved"])
def plate_run(request):
    yield from demo_run("(in DinnerPlate102 Dishwasher30)",
                        prepare=moved if request.param == "moved" else None)


def test_the_run_puts_the_plate_in_by_its_rim_and_its_goal_is_verified(plate_run):
    report = plate_run.report
    assert report.status == "success", report.reason
    assert report.verified
    picks = [s for s in report.steps if s.action == "pick-up"]
    assert "by its rim" in picks[-1].message
    puts = [s for s in report.steps if s.action == "place-in"]
    assert [s.outcome for s in puts] == ["succeeded"]
    assert plate_run.robot.grasp is None


def test_the_plate_lies_flat_on_the_dishwasher_floor(plate_run):
    kb, world = plate_run.kb, plate_run.world
    assert_upright_inside(kb, world, PLATE, DISHWASHER)
    box = relations_of(kb).box(DISHWASHER)
    low = p.getAABB(world.objects[PLATE].body, physicsClientId=world.client)[0]
    assert low[2] < box.center[2] - box.half[2] + 0.05
    speed = np.linalg.norm(p.getBaseVelocity(world.objects[PLATE].body,
                                             physicsClientId=world.client)[0])
    assert speed < 0.01


def test_the_door_is_closed_and_the_kb_has_the_plate_in_the_dishwasher(plate_run):
    kb, world = plate_run.kb, plate_run.world
    door = world.articulation_of(DISHWASHER)
    low, high = door.limits
    assert world.joint_value(door) - low <= AJAR_SHARE * (high - low)
    read_back(world)
    assert DISHWASHER in set(kb.derived.objects(PLATE, IN))


def test_the_cup_already_in_the_dishwasher_stays_where_it_was(plate_run):
    world, start = plate_run.world, plate_run.start
    moved = float(np.linalg.norm(world.object_pose(OTHER)[:3, 3] - start[OTHER][:3, 3]))
    assert moved <= MOVED_LIMIT


def test_no_other_object_is_moved(plate_run):
    world, start = plate_run.world, plate_run.start
    moved = {str(obj): round(float(np.linalg.norm(world.object_pose(obj)[:3, 3]
                                                   - start[obj][:3, 3])), 3)
             for obj in world.objects if obj != PLATE}
    assert {obj: d for obj, d in moved.items() if d > MOVED_LIMIT} == {}
