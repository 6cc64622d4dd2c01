"""Where the base stands to open a door (:meth:`Primitives._stance`), on the demo home.

The dishwasher's door, let down, opens to about 1.34 of the 1.49 rad aimed for from any
stance: no stance reaches the whole path, and the search used to go through every spot
and then pull from straight in front, unchecked. Now the first stance from which the
path is in reach as far as the joint counts as there (:meth:`Primitives._there`) is
chosen, and the door opens from it.
"""

from __future__ import annotations

import pytest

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
    assert prims._there(door, low, low + 0.95 * (high - low), world.joint_value(door))
