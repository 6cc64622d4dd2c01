"""Bad input to a run: unreachable goals, objects the hand cannot take, unknown names.

Each ends with a clear report naming the step (or the planning before it) and the
reason, never a hang: what no retry can change is not retried.
"""

from __future__ import annotations

import numpy as np
import pytest
from rdflib import RDF, Literal
from rdflib.namespace import XSD

from homekb.executor.faults import Faults
from homekb.executor.run import Executor, RunOptions, load_world, place_robot
from homekb.kb.errors import InputError, UnknownTermError
from homekb.kb.maps import open_kb
from homekb.kb.namespaces import KNOWROB


def run(goal: str, at=(2.25, 2.85), prepare=None, **options):
    kb = open_kb(["demo"])
    if prepare is not None:
        prepare(kb)
    world, _ = load_world(kb)
    robot = place_robot(world, at)
    try:
        return Executor(world, robot, RunOptions(**options)).run(goal)
    finally:
        robot.close()
        world.close()


def test_an_unreachable_goal_fails_before_the_first_step_with_the_reason():
    def big_box(kb):  # a 45 cm toy box on the kitchen table: larger than the drawer
        box = KNOWROB.Box_run_test
        kb.tell(box, RDF.type, KNOWROB.Toy)
        for prop in (KNOWROB.depthOfObject, KNOWROB.widthOfObject, KNOWROB.heightOfObject):
            kb.tell(box, prop, Literal(0.45, datatype=XSD.double))
        pose = np.eye(4)
        pose[:3, 3] = (2.4, 1.0, 0.75 + 0.225)
        kb.set_pose(box, pose)

    report = run("(in Box_run_test Drawer50)", prepare=big_box)
    assert report.status == "failed" and not report.verified and report.steps == []
    assert "planning before step 1" in report.reason
    assert "Box_run_test" in report.reason and "Drawer50" in report.reason


def test_an_object_too_heavy_to_lift_stops_at_its_pick():
    def heavy(kb):
        kb.tell(KNOWROB.Cup81, KNOWROB.massOfObject, Literal(12.0, datatype=XSD.double))

    report = run("(on Cup81 KitchenTable100)", prepare=heavy)
    assert report.status == "failed"
    assert report.failed_step["label"] == "pick-up Cup81 CounterTop80"
    assert "weighs 12.0 kg" in report.reason and "at most 3.0 kg" in report.reason
    assert len([s for s in report.steps if s.action == "pick-up"]) == 1


def test_an_object_too_large_to_grasp_stops_at_its_pick():
    def thick(kb):  # the plate 12 cm thick: too wide across and too thick by its rim
        plate = KNOWROB.DinnerPlate102
        kb.forget(plate, KNOWROB.heightOfObject)
        kb.tell(plate, KNOWROB.heightOfObject, Literal(0.12, datatype=XSD.double))
        pose = kb.pose(plate)
        pose[2, 3] = 0.75 + 0.06
        kb.set_pose(plate, pose)

    report = run("(on DinnerPlate102 CounterTop80)", at=(1.5, 1.5), prepare=thick)
    assert report.status == "failed"
    assert report.failed_step["label"] == "pick-up DinnerPlate102 KitchenTable100"
    assert "DinnerPlate102 is 0.25 m across at its narrowest" in report.reason
    assert "the hand opens 0.10 m" in report.reason


def test_a_flat_object_too_wide_for_the_hand_in_a_drawer_stops_at_its_pick_untried():
    # the saucer (15 cm) is taken only by its rim, over an edge: a drawer's sides leave none
    report = run("(on Saucer65 CounterTop80)")
    assert report.status == "failed"
    assert report.failed_step["label"] == "pick-from Saucer65 Drawer61"
    assert "Saucer65 is 0.15 m across at its narrowest" in report.reason
    assert "lies in Drawer61" in report.reason
    assert len([s for s in report.steps if s.action == "pick-from"]) == 1
    assert report.replans == 0


def test_a_book_beyond_the_arms_reach_from_every_edge_of_the_sofa_is_not_pulled():
    def amid_a_deep_seat(kb):  # the sofa 1.5 m deep (its front kept), the book amid it
        sofa, book = KNOWROB.Sofa110, KNOWROB.Book111
        pose = kb.pose(sofa).copy()
        pose[:3, 3] += pose[:3, 0] * (1.5 - 0.9) / 2  # local x: from the front to the back
        kb.forget(sofa, KNOWROB.depthOfObject)
        kb.tell(sofa, KNOWROB.depthOfObject, Literal(1.5, datatype=XSD.double))
        kb.set_pose(sofa, pose)
        on_it = kb.pose(book).copy()
        on_it[:2, 3] = pose[:2, 3]
        kb.set_pose(book, on_it)

    # no stance reaches past it, from in front, from behind or from the ends, the arm
    # stretched or not: found before anything moves, so it is not tried again (on the
    # sofa as the map has it, the book is pulled from behind it: test_run_book.py)
    report = run("(in Book111 Shelf115)", at=(7.5, 2.0), prepare=amid_a_deep_seat)
    assert report.status == "failed"
    assert report.failed_step["label"] == "pick-up Book111 Sofa110"
    assert "in from every edge of Sofa110" in report.reason
    assert "from no side does the arm reach past its far rim" in report.reason
    assert "a retry would find the same" in report.reason
    assert len([s for s in report.steps if s.action == "pick-up"]) == 1
    assert report.replans == 0


def test_a_put_that_fails_the_same_way_twice_with_nothing_moved_is_not_tried_again():
    def blocked(kb):  # a heavy 45 cm box fills the front half of the dishwasher
        box = KNOWROB.Box_blocking_test
        kb.tell(box, RDF.type, KNOWROB.Toy)
        for prop, size in ((KNOWROB.depthOfObject, 0.25), (KNOWROB.widthOfObject, 0.50),
                           (KNOWROB.heightOfObject, 0.45)):
            kb.tell(box, prop, Literal(size, datatype=XSD.double))
        kb.tell(box, KNOWROB.massOfObject, Literal(20.0, datatype=XSD.double))
        pose = np.eye(4)
        pose[:3, 3] = (1.35, 3.56, 0.26)
        kb.set_pose(box, pose)

    # the free spots lie behind the box, where the hand coming in from the front cannot
    # get past it; the put moves the base and the arm before it fails, so it is tried
    # once more, and stops when that try fails as the first did
    report = run("(in Cup114 Dishwasher30)", at=(5.0, 2.0), prepare=blocked)
    assert report.status == "failed"
    assert report.failed_step["label"] == "place-in Cup114 Dishwasher30"
    assert "no reachable free spot in Dishwasher30" in report.reason
    assert "failed as it did the time before, with no object, door or drawer moved" \
        in report.reason
    puts = [s for s in report.steps if s.action == "place-in"]
    assert [s.attempts for s in puts] == [1, 2]
    assert report.replans == 1


def test_unknown_names_and_malformed_goals_are_input_errors():
    with pytest.raises(UnknownTermError, match="Cup999"):
        run("(in Cup999 Drawer50)")
    with pytest.raises(InputError, match="unbalanced"):
        run("(then (in Cup81 Drawer50)")


def test_unknown_fault_targets_are_input_errors():
    kb = open_kb(["demo"])
    world, _ = load_world(kb)
    robot = place_robot(world)
    try:
        for faults, words in ((Faults(stuck=["Drawer999"]), "Drawer999"),
                              (Faults(stuck=["CounterTop80"]), "no joint"),
                              (Faults(moved=[("Drawer50", (1.0, 1.0, 1.0))]), "no movable")):
            with pytest.raises(InputError, match=words):
                Executor(world, robot, faults=faults).run("(in Cup81 Drawer50)")
        with pytest.raises(InputError, match="probability"):
            Faults(fail_grasp=1.5)
    finally:
        robot.close()
        world.close()
