"""The fork from the counter into the cutlery drawer right under it, executed.

The plan opens Drawer50 before the pick (open needs the free hand). Opened all the way
(0.43 m) the drawer keeps every base stance out of the arm's reach of the fork on the
counter above it; the executor opens it only as far as the fork needs to go in
(``Primitives.opening_for``), and the put-down takes only spots the counter does not
cover. Checked on the simulated poses after the run.
"""

from __future__ import annotations

import numpy as np
import pybullet as p
import pytest
from resting import demo_run

from homekb.executor.primitives import OPEN_FRACTION
from homekb.kb.computables import relations_of
from homekb.kb.namespaces import KNOWROB

FORK, DRAWER = KNOWROB.DinnerFork83, KNOWROB.Drawer50


@pytest.fixture(scope="module")
def fork_drawer_run():
    yield from demo_run("(in DinnerFork83 Drawer50)")


def test_the_fork_goes_into_the_drawer_without_a_failed_step(fork_drawer_run):
    report = fork_drawer_run.report
    assert report.status == "success" and report.verified, report.reason
    assert report.replans == 0
    assert all(s.outcome == "succeeded" for s in report.steps)
    assert [s.action for s in report.steps if s.action != "navigate"] == [
        "open", "pick-up", "place-in", "close"]


def test_the_drawer_is_opened_only_part_of_the_way(fork_drawer_run):
    world, report = fork_drawer_run.world, fork_drawer_run.report
    art = world.articulation_of(DRAWER)
    low, high = art.limits
    opened = next(s for s in report.steps if s.action == "open")
    reached = opened.observed["primitive"]["joint"]
    assert low + 0.5 * (high - low) <= reached < low + OPEN_FRACTION * (high - low) - 0.05


def _assert_inside(kb, world, obj) -> None:  # noqa: ANN001
    """``obj``'s centre and bounding box inside Drawer50's box, on its floor, upright, still."""
    box = relations_of(kb).box(DRAWER)
    pose = world.object_pose(obj)
    body = world.objects[obj].body
    low, high = (np.array(v) for v in p.getAABB(body, physicsClientId=world.client))
    for x, y, z in [pose[:3, 3], low, high]:
        local = box.rotation.T @ (np.array([x, y, z]) - box.center)
        assert np.all(np.abs(local) <= box.half + 0.005), (obj, x, y, z)
    floor = box.center[2] - box.half[2]
    assert low[2] - floor < 0.03  # on the drawer's floor, not on anything in it
    assert pose[2, 2] > 0.99
    speed = np.linalg.norm(p.getBaseVelocity(body, physicsClientId=world.client)[0])
    assert speed < 0.01


def test_the_fork_rests_inside_the_closed_drawer(fork_drawer_run):
    kb, world = fork_drawer_run.kb, fork_drawer_run.world
    art = world.articulation_of(DRAWER)
    assert world.joint_value(art) <= art.limits[0] + 0.01  # closed, as the plan left it
    _assert_inside(kb, world, FORK)


def test_nothing_else_moved(fork_drawer_run):
    kb, world, start = fork_drawer_run.kb, fork_drawer_run.world, fork_drawer_run.start
    fork54 = KNOWROB.DinnerFork54
    for obj in start:
        if obj in (FORK, fork54):
            continue
        shift = np.linalg.norm(world.object_pose(obj)[:3, 3] - start[obj][:3, 3])
        assert shift < 0.02, (obj, shift)
    # the fork already in the drawer rides out and back in with it and may slide along
    # its axis (here y) as it stops; it stays in the drawer, and does not move across it
    _assert_inside(kb, world, fork54)
    shift = world.object_pose(fork54)[:3, 3] - start[fork54][:3, 3]
    assert abs(shift[0]) < 0.005 and abs(shift[2]) < 0.005, shift
