"""The executor on the real IAI kitchen URDF with its room.owl semantic map."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from rdflib import RDF, Literal
from rdflib.namespace import XSD

from homekb.executor.primitives import Primitives
from homekb.executor.robot import Robot
from homekb.executor.state import read_back
from homekb.executor.urdf_world import iai_kitchen_paths, load_urdf_world
from homekb.kb.computables import IN
from homekb.kb.maps import open_kb
from homekb.kb.namespaces import KNOWROB, local_name

DATA = Path(__file__).resolve().parents[2].parent / "shared" / "data"
URDF, ROOM = iai_kitchen_paths(DATA)
pytestmark = pytest.mark.skipif(not URDF.exists() or not ROOM.exists(),
                                reason=f"the IAI kitchen is not in {DATA} (../shared/data)")

TRAY = "sink_area_dish_washer_tray_main"


@pytest.fixture(scope="module")
def kitchen():
    kb = open_kb([ROOM])
    world, report = load_urdf_world(kb, URDF)
    robot = Robot(world, 0.2, 1.0, 0.0)
    yield kb, world, report, Primitives(world, robot)
    robot.close()
    world.close()


def _drawers(kb):
    return sorted(kb.dataset.subjects(RDF.type, KNOWROB.Drawer), key=str)


def test_room_owl_drawers_match_urdf_prismatic_joints_one_to_one(kitchen):
    kb, world, report, _ = kitchen
    drawers = [local_name(str(d)) for d in _drawers(kb)]
    assert len(drawers) == 15
    joints = [report.pairs[d] for d in drawers]
    assert len(set(joints)) == 15
    assert all(world.articulations[j].kind == "prismatic" for j in joints)
    assert all(report.distances[d] < 0.25 for d in drawers)
    assert report.unmatched_kb == []
    assert TRAY in report.unmatched_urdf  # room.owl has no dishwasher tray
    assert report.pairs["drawer_fridge_upper"] == "iai_fridge_door_joint"
    assert report.pairs["drawer_sinkblock_dishwasher"] == "sink_area_dish_washer_door_joint"


def test_each_drawer_opens_to_80_percent_and_closes(kitchen):
    kb, world, _, prims = kitchen
    failures = []
    for drawer in _drawers(kb):
        joint = world.articulation_of(drawer)
        opened = prims.open(drawer)
        value = world.joint_value(joint)
        closed = prims.close(drawer)
        if not closed:  # the plan loop retries a failed step; allow it one more attempt
            closed = prims.close(drawer)
        after = world.joint_value(joint)
        if not (opened and value >= 0.8 * joint.limits[1] and closed and after <= 0.02):
            failures.append((local_name(str(drawer)), value, after, opened.message,
                             closed.message))
    assert failures == []


def test_dishwasher_door_opens_and_its_tray_pulls_out(kitchen):
    # the open door covers the floor in front of the tray: the stance is beside the door
    _, world, _, prims = kitchen
    dishwasher = KNOWROB.drawer_sinkblock_dishwasher
    door = world.articulation_of(dishwasher)
    opened = prims.open(dishwasher)
    assert opened.success, opened.message
    assert world.joint_value(door) >= 0.8 * door.limits[1]
    tray = world.articulations[TRAY]
    pulled = prims.open_joint(TRAY)
    assert pulled.success, pulled.message
    assert world.joint_value(tray) >= 0.8 * tray.limits[1]


def test_an_object_put_into_a_drawer_is_inside_it(kitchen):
    # place_in looks for the drawer's floor from under the counter top that covers it
    kb, world, _, prims = kitchen
    drawer = KNOWROB.drawer_island_left_upper
    cup = KNOWROB.Cup_executor_test
    kb.tell(cup, RDF.type, KNOWROB.Cup)
    for prop, value in ((KNOWROB.depthOfObject, 0.07), (KNOWROB.widthOfObject, 0.07),
                        (KNOWROB.heightOfObject, 0.09)):
        kb.tell(cup, prop, Literal(value, datatype=XSD.double))
    pose = np.eye(4)
    pose[:3, 3] = (-0.8, 1.3, 0.875 + 0.045)  # on the island's counter top
    kb.set_pose(cup, pose)
    world.add_object(cup, (0.07, 0.07, 0.09), pose, "cylinder")
    world.settle()
    assert prims.open(drawer).success
    picked = prims.pick(cup)
    assert picked.success, picked.message
    placed = prims.place_in(cup, drawer)
    assert placed.success, placed.message
    read_back(world)
    kb.refresh()
    assert (cup, IN, drawer) in kb.derived
