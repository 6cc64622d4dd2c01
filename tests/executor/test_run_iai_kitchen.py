"""Plans executed in the real IAI kitchen (its URDF matched to room.owl).

Goal forms: a drawer opened and closed again is the sequence
``(then (opened D) (closed D))``; all 15 drawers are one run of 30 such goals.
The checks read the simulated joint values (after each step, as the read-back
wrote them, and at the end) and the computables on the simulated poses.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from rdflib import RDF, Literal
from rdflib.namespace import XSD

from homekb.executor.run import Executor, load_world, place_robot
from homekb.executor.state import read_back
from homekb.executor.urdf_world import iai_kitchen_paths
from homekb.kb.computables import IN
from homekb.kb.maps import open_kb
from homekb.kb.namespaces import KNOWROB, local_name

DATA = Path(__file__).resolve().parents[2].parent / "shared" / "data"
URDF, ROOM = iai_kitchen_paths(DATA)
pytestmark = pytest.mark.skipif(not URDF.exists() or not ROOM.exists(),
                                reason=f"the IAI kitchen is not in {DATA} (../shared/data)")
TRAY = "sink_area_dish_washer_tray_main"


def kitchen(urdf: Path = URDF):
    kb = open_kb([ROOM])
    world, match = load_world(kb, str(urdf))
    return kb, world, match, place_robot(world)


def drawers(kb, match):
    """room.owl's drawers (not the tray the executor told the KB about)."""
    return sorted((d for d in kb.dataset.subjects(RDF.type, KNOWROB.Drawer)
                   if local_name(str(d)) not in match["added_to_kb"]), key=str)


def opened_to(report, joint: str) -> list[float]:
    """The joint values the read-back wrote after each step that moved ``joint``."""
    return [s.observed["state"]["joints"][joint][1] for s in report.steps
            if joint in s.observed.get("state", {}).get("joints", {})]


def test_each_drawer_opens_to_80_percent_and_closes_by_a_plan():
    kb, world, match, robot = kitchen()
    try:
        names = [local_name(str(d)) for d in drawers(kb, match)]
        assert len(names) == 15
        goal = "(then " + " ".join(f"(opened {n}) (closed {n})" for n in names) + ")"
        report = Executor(world, robot).run(goal)
        assert report.status == "success" and report.verified, report.reason
        assert len(report.phases) == 30 and all(ph.verified for ph in report.phases)
        for drawer in drawers(kb, match):
            art = world.articulation_of(drawer)
            joint = local_name(str(art.joint_iri))
            values = opened_to(report, joint)
            name = local_name(str(drawer))
            assert max(values) >= 0.8 * art.limits[1], (name, values)
            assert world.joint_value(art) <= 0.02, name
        opens = [s for s in report.steps if s.action == "open"]
        assert sorted(local_name(s.args[0]) for s in opens) == names
    finally:
        robot.close()
        world.close()


def test_the_dishwasher_door_opens_and_its_tray_pulls_out():
    kb, world, match, robot = kitchen()
    try:
        assert TRAY in match["added_to_kb"].values()  # room.owl lacks it; told to the KB
        goal = f"(then (opened drawer_sinkblock_dishwasher) (opened {TRAY}))"
        report = Executor(world, robot).run(goal)
        assert report.status == "success" and report.verified, report.reason
        door = world.articulation_of(KNOWROB.drawer_sinkblock_dishwasher)
        tray = world.articulations[TRAY]
        assert world.joint_value(door) >= 0.8 * door.limits[1]
        assert world.joint_value(tray) >= 0.8 * tray.limits[1]
    finally:
        robot.close()
        world.close()


def test_an_object_put_into_a_drawer_by_a_plan_is_inside_it():
    kb, world, _, robot = kitchen()
    try:
        cup, drawer = KNOWROB.Cup_run_test, KNOWROB.drawer_island_left_upper
        kb.tell(cup, RDF.type, KNOWROB.Cup)
        for prop, value in ((KNOWROB.depthOfObject, 0.07), (KNOWROB.widthOfObject, 0.07),
                            (KNOWROB.heightOfObject, 0.09)):
            kb.tell(cup, prop, Literal(value, datatype=XSD.double))
        pose = np.eye(4)
        pose[:3, 3] = (-0.8, 1.3, 0.875 + 0.045)  # on the island's counter top
        kb.set_pose(cup, pose)
        world.add_object(cup, (0.07, 0.07, 0.09), pose, "cylinder")
        world.settle()
        report = Executor(world, robot).run("(in Cup_run_test drawer_island_left_upper)")
        assert report.status == "success" and report.verified, report.reason
        assert [s.action for s in report.steps if s.action != "navigate"] == [
            "open", "pick-up", "place-in", "close"]
        read_back(world)
        kb.refresh()
        assert (cup, IN, drawer) in kb.derived
        assert world.joint_value(world.articulation_of(drawer)) <= 0.02
        low, high = world.aabb(world.bodies[drawer])
        assert np.all(world.object_pose(cup)[:3, 3] > low)
        assert np.all(world.object_pose(cup)[:3, 3] < high)
    finally:
        robot.close()
        world.close()


def test_a_urdf_without_the_drawer_the_kb_names_fails_at_that_step(tmp_path):
    text = URDF.read_text(encoding="utf-8")
    joint = '<joint name="kitchen_island_left_upper_drawer_main_joint" type="prismatic">'
    assert joint in text
    urdf = tmp_path / "kitchen.urdf"
    urdf.write_text(text.replace(joint, joint.replace("prismatic", "fixed")), encoding="utf-8")
    (tmp_path / "iai_kitchen").symlink_to(URDF.parent / "iai_kitchen")  # its meshes, in place
    kb, world, match, robot = kitchen(urdf)
    try:
        assert "drawer_island_left_upper" in match["unmatched_kb"]
        report = Executor(world, robot).run("(opened drawer_island_left_upper)")
        assert report.status == "failed" and not report.verified
        step = report.failed_step
        assert step["label"] == "open drawer_island_left_upper"
        assert f"step {step['number']} (open drawer_island_left_upper)" in report.reason
        assert "no joint for drawer_island_left_upper" in report.reason
        assert len([s for s in report.steps if s.action == "open"]) == 1  # no retries
    finally:
        robot.close()
        world.close()
