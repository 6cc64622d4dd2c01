"""A plate picked by its rim, executed: DinnerPlate102 from the kitchen table onto the
counter top.

The plate is 0.25 m across, wider than the hand opens (0.10 m), but 2 cm thick. The
pick pulls it over the table's nearest edge and grasps the part that overhangs across
its thickness, the hand pitched down from outside the edge
(:meth:`Primitives._rim_pick`); the place puts it down level by its rim
(:meth:`Primitives._put_down_by_rim`). One world and one run of
``(on DinnerPlate102 CounterTop80)``; checked on the simulated poses after it.

The plate into Dishwasher30 (tilted, its far rim down): test_run_plate_dishwasher.py.
"""

from __future__ import annotations

import numpy as np
import pytest
from resting import assert_rests_on_top, demo_run

from homekb.executor.run import load_world
from homekb.kb.computables import relations_of
from homekb.kb.maps import open_kb
from homekb.kb.namespaces import KNOWROB

PLATE, TABLE, COUNTER = KNOWROB.DinnerPlate102, KNOWROB.KitchenTable100, KNOWROB.CounterTop80


@pytest.fixture(scope="module")
def plate_run():
    yield from demo_run("(on DinnerPlate102 CounterTop80)")


def test_the_plate_is_too_wide_for_the_hand_but_thin():
    kb = open_kb(["demo"])
    world, _ = load_world(kb)
    try:
        size = world.objects[PLATE].size
        assert min(size[0], size[1]) > 0.10 and size[2] <= 0.03
    finally:
        world.close()


def test_the_run_picks_the_plate_by_its_rim_and_its_goal_is_verified(plate_run):
    robot, report = plate_run.robot, plate_run.report
    assert report.status == "success", report.reason
    assert report.verified
    picks = [s for s in report.steps if s.action == "pick-up"]
    assert [s.outcome for s in picks] == ["succeeded"]
    assert "by its rim" in picks[0].message
    assert robot.grasp is None


def test_the_plate_rests_flat_on_the_counter_top(plate_run):
    kb, world = plate_run.kb, plate_run.world
    assert_rests_on_top(kb, world, PLATE, COUNTER)


def test_the_plate_left_the_table(plate_run):
    kb, world = plate_run.kb, plate_run.world
    table = relations_of(kb).box(TABLE)
    centre = world.object_pose(PLATE)[:3, 3]
    local = table.rotation.T @ (centre - table.center)
    assert np.any(np.abs(local[:2]) > table.half[:2])
