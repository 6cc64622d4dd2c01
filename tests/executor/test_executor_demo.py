"""The executor on the demo home: world build, navigation, opening, pick and place."""

from __future__ import annotations

import math

import numpy as np
import pytest
from shapely.geometry import LineString, Polygon

from homekb.executor.navigation import plan_path
from homekb.executor.primitives import Primitives
from homekb.executor.robot import FOOTPRINT_RADIUS, Robot
from homekb.executor.state import read_back
from homekb.executor.world import LinkRef, build_from_kb
from homekb.kb.computables import IN, relations_of
from homekb.kb.geometry import box_corners
from homekb.kb.maps import open_kb
from homekb.kb.namespaces import KNOWROB


@pytest.fixture()
def scene():
    kb = open_kb(["demo"])
    world = build_from_kb(kb)
    robot = Robot(world, 2.4, 2.6, 0.0)
    yield kb, world, robot, Primitives(world, robot)
    robot.close()
    world.close()


def _kb_pose(kb, iri):
    box = relations_of(kb).box(iri)
    pose = np.eye(4)
    pose[:3, :3], pose[:3, 3] = box.rotation, box.center
    return pose, 2 * box.half


def test_every_furniture_box_at_its_kb_pose_and_size(scene):
    kb, world, _, _ = scene
    furniture = [iri for iri in world.box_links if iri not in world.objects]
    assert len(furniture) >= 30
    for iri in furniture:
        ref, local, size = world.box_links[iri]
        pose, kb_size = _kb_pose(kb, iri)
        assert np.allclose(world.link_pose(ref) @ local, pose, atol=1e-4), iri
        assert np.allclose(size, kb_size, atol=1e-6), iri
    # the simulated geometry really has that extent (a solid table, a shell cupboard)
    for iri in (KNOWROB.KitchenTable100, KNOWROB.Cupboard40, KNOWROB.CounterTop80):
        pose, size = _kb_pose(kb, iri)
        corners = box_corners(pose, size)
        low, high = world.aabb(world.bodies[iri])
        assert np.allclose(low, corners.min(axis=0), atol=0.005)
        assert np.allclose(high, corners.max(axis=0), atol=0.005)


def test_navigation_path_never_crosses_a_footprint(scene):
    kb, world, robot, prims = scene
    start = prims.place_pose(KNOWROB.Drawer13)
    goal = prims.place_pose(KNOWROB.Shelf115)
    path = plan_path(prims.grid(), start[:2], goal[:2])
    assert path is not None and len(path) >= 2
    line = LineString(path)
    for iri in world.box_links:
        if iri in world.objects:
            continue
        pose, size = _kb_pose(kb, iri)
        footprint = Polygon(box_corners(pose, size)[::2, :2]).convex_hull
        assert not line.intersects(footprint), iri
        assert line.distance(footprint) >= FOOTPRINT_RADIUS - 0.03, iri
    robot.set_base(*start)
    result = prims.navigate(goal)
    assert result.success, result.message
    assert math.hypot(robot.x - goal[0], robot.y - goal[1]) < 1e-3
    assert result.sim_seconds > 1.0


def test_open_and_close_drawer13_moves_cup67_with_it(scene):
    kb, world, _, prims = scene
    drawer, cup = KNOWROB.Drawer13, KNOWROB.Cup67
    joint = world.articulation_of(drawer)
    before = kb.pose(cup)[:3, 3].copy()
    result = prims.open(drawer)
    assert result.success, result.message
    opened = world.joint_value(joint)
    assert opened >= 0.8 * joint.limits[1]
    read_back(world)
    assert kb.joint_value(KNOWROB.Slider17) == pytest.approx(opened, abs=0.003)
    moved = kb.pose(cup)[:3, 3] - before
    direction = np.array([0.0, -1.0, 0.0])  # Drawer13 slides out towards -y
    assert float(moved @ direction) == pytest.approx(opened, abs=0.06)
    kb.refresh()
    assert (cup, IN, drawer) in kb.derived
    result = prims.close(drawer)
    assert result.success, result.message
    assert world.joint_value(joint) <= 0.02
    read_back(world)
    kb.refresh()
    assert (cup, IN, drawer) in kb.derived
    assert np.linalg.norm(kb.pose(cup)[:3, 3] - before) < 0.06


def test_pick_cup81_and_place_it_in_drawer50(scene):
    kb, world, robot, prims = scene
    cup, drawer = KNOWROB.Cup81, KNOWROB.Drawer50
    assert prims.open(drawer).success
    picked = prims.pick(cup)
    assert picked.success, picked.message
    assert robot.held_body() == world.objects[cup].body
    report = read_back(world)
    assert report.held == "Cup81"
    placed = prims.place_in(cup, drawer)
    assert placed.success, placed.message
    assert robot.held_body() is None
    read_back(world)
    kb.refresh()
    assert (cup, IN, drawer) in kb.derived
    ref = LinkRef(world.objects[cup].body)
    assert world.link_pose(ref)[2, 3] < 0.86  # below the counter top, on the drawer's floor


def test_detect_sees_the_milk_on_the_table(scene):
    _, world, robot, prims = scene
    robot.set_base(1.2, 1.5, 0.0)
    seen = prims.detect(KNOWROB["CowsMilk-Product101"])
    assert seen.success and seen.data["pixels"] > 10
    world.objects.pop(KNOWROB.Cup114)  # an object the world does not have is not seen
    assert not prims.detect(KNOWROB.Cup114).success
