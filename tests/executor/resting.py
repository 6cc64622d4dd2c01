"""What the execution tests share: one run of a goal on the demo home (:func:`demo_run`),
the check of an object at rest on a piece of furniture's top in the simulation (its
bottom on the top, its whole footprint inside, upright, still), and of one upright
inside a container."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Any, NamedTuple

import numpy as np
import pybullet as p
from rdflib import URIRef

from homekb.executor.robot import Robot
from homekb.executor.run import Executor, RunReport, load_world, place_robot
from homekb.executor.state import read_back
from homekb.executor.world import World
from homekb.kb.computables import relations_of
from homekb.kb.maps import open_kb
from homekb.kb.store import KnowledgeBase

#: How far (metres) a resting object's bottom may be from the top it rests on.
RESTING = 0.01


def assert_rests_on_top(kb: KnowledgeBase, world: World, obj: URIRef, furniture: URIRef
                        ) -> None:
    """``obj``'s bottom within ``RESTING`` of ``furniture``'s top, its centre and its
    footprint's corners over the top, its z axis up and its speed near zero."""
    box = relations_of(kb).box(furniture)
    body = world.objects[obj].body
    low, high = (np.array(v) for v in p.getAABB(body, physicsClientId=world.client))
    top = box.center[2] + box.half[2]
    assert abs(low[2] - top) <= RESTING, (low[2], top)
    pose = world.object_pose(obj)
    assert pose[2, 2] > 0.99  # level or upright, not tilted
    for x, y in [pose[:2, 3], (low[0], low[1]), (low[0], high[1]), (high[0], low[1]),
                 (high[0], high[1])]:
        local = box.rotation.T @ (np.array([x, y, top]) - box.center)
        assert np.all(np.abs(local[:2]) <= box.half[:2]), (x, y)
    speed = np.linalg.norm(p.getBaseVelocity(body, physicsClientId=world.client)[0])
    assert speed < 0.01


def assert_upright_inside(kb: KnowledgeBase, world: World, obj: URIRef, container: URIRef
                          ) -> None:
    """``obj``'s centre inside ``container``'s box (as the KB has it), its z axis up."""
    box = relations_of(kb).box(container)
    pose = world.object_pose(obj)
    local = box.rotation.T @ (pose[:3, 3] - box.center)
    assert np.all(np.abs(local) <= box.half), local
    assert pose[2, 2] > 0.99


class DemoRun(NamedTuple):
    """A finished run: the KB and world after it, the robot, the report, every object's
    pose before it, and what ``before`` said of the KB and world before it."""

    kb: KnowledgeBase
    world: World
    robot: Robot
    report: RunReport
    start: dict[URIRef, np.ndarray]
    before: Any


def demo_run(goal: str, before: Callable[[KnowledgeBase, World], Any] | None = None,
             prepare: Callable[[KnowledgeBase], tuple[float, float] | None] | None = None
             ) -> Iterator[DemoRun]:
    """A module fixture's body: one world of the demo home, the robot at its default
    place, one run of ``goal``; the world and robot closed after the tests. ``prepare``
    changes the KB before the world is built from it and may say where the robot starts
    instead."""
    kb = open_kb(["demo"])
    at = prepare(kb) if prepare is not None else None
    world, _ = load_world(kb)
    robot = place_robot(world, at)
    read_back(world)
    noted = before(kb, world) if before is not None else None
    start = {obj: world.object_pose(obj) for obj in world.objects}
    report = Executor(world, robot).run(goal)
    yield DemoRun(kb, world, robot, report, start, noted)
    robot.close()
    world.close()
