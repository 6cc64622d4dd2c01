"""Injected faults on the demo home: slipping grasps, a stuck drawer, a moved object.

Each run is kept small (the robot starts at the counter; one pick and place, or one
drawer). The 40-run measurement of ``--fail-grasp 0.3`` is in bench/bench_run.py.
"""

from __future__ import annotations

import numpy as np
import pytest

from homekb.executor.faults import Faults
from homekb.executor.run import Executor, RunOptions, load_world, place_robot
from homekb.executor.state import read_back
from homekb.kb.computables import IN, ON
from homekb.kb.maps import open_kb
from homekb.kb.namespaces import KNOWROB
from homekb.kb.observe import not_seen
from homekb.planning.problem import STUCK

COUNTER_BASE = (2.25, 2.85)  # the base place in front of CounterTop80
CUP, DRAWER, TABLE = KNOWROB.Cup81, KNOWROB.Drawer50, KNOWROB.KitchenTable100


def run(goal: str, faults: Faults, at=COUNTER_BASE, **options):
    kb = open_kb(["demo"])
    world, _ = load_world(kb)
    robot = place_robot(world, at)
    try:
        report = Executor(world, robot, RunOptions(**options), faults).run(goal)
        read_back(world)
        kb.refresh()
        drawer = world.joint_value(world.articulation_of(DRAWER))
        return kb, drawer, report, world.object_pose(CUP)[:3, 3].copy()
    finally:
        robot.close()
        world.close()


@pytest.mark.parametrize("seed, slips", [(4, 2), (1, 1)])
def test_slipping_grasps_are_replanned_until_the_goal_holds(seed, slips):
    kb, _, report, cup = run("(on Cup81 KitchenTable100)", Faults(fail_grasp=0.3, seed=seed))
    assert report.status == "success" and report.verified, report.reason
    assert (CUP, ON, TABLE) in kb.derived
    low, high = 0.80 - 0.06, 0.80 + 0.06  # standing on the 0.75 m table top
    assert low < cup[2] < high
    slipped = [e for e in report.fault_events if e["kind"] == "grasp-slip"]
    assert len(slipped) == slips
    failed = [s for s in report.steps if s.outcome == "failed"]
    assert [s.action for s in failed] == ["pick-up"] * slips
    assert all(s.faults and s.faults[0]["kind"] == "grasp-slip" for s in failed)
    assert all("expected (holding Cup81), but the hand is empty" in s.mismatches
               for s in failed)
    assert report.replans == slips
    picks = [s for s in report.steps if s.action == "pick-up"]
    assert [s.attempts for s in picks] == list(range(1, slips + 2))


def test_a_grasp_that_always_slips_gives_up_within_the_bound():
    _, _, report, cup = run("(on Cup81 KitchenTable100)", Faults(fail_grasp=1.0, seed=0),
                            max_attempts=2)
    assert report.status == "gave-up" and not report.verified
    assert report.failed_step["action"] == "pick-up"
    assert "pick-up Cup81 CounterTop80" in report.reason and "failed 2 times" in report.reason
    assert [s.attempts for s in report.steps if s.action == "pick-up"] == [1, 2]
    assert cup[2] > 0.86  # still on the counter


def test_a_stuck_drawer_stops_the_run_naming_the_drawer_and_the_step():
    kb, drawer, report, cup = run("(in Cup81 Drawer50)", Faults(stuck=["Drawer50"]),
                                 at=(2.55, 2.90))
    assert report.status == "failed" and not report.verified
    opens = [s for s in report.steps if s.action == "open"]
    assert len(opens) == 2 and all(s.outcome == "failed" for s in opens)  # the bound is 4
    assert report.failed_step["label"] == "open Drawer50"
    assert f"step {opens[-1].number} (open Drawer50)" in report.reason
    assert "Drawer50" in report.reason and "stuck" in report.reason
    assert (KNOWROB.Slider52, STUCK, None) in kb.map
    assert drawer < 0.01
    assert (CUP, IN, DRAWER) not in kb.derived


def test_an_object_gone_from_its_place_fails_cleanly_and_the_kb_says_so():
    far = (7.5, 1.6, 0.50)  # onto the living room's coffee table, out of the robot's sight
    kb, _, report, cup = run("(in Cup81 Drawer50)", Faults(moved=[("Cup81", far)]))
    assert report.status == "failed" and not report.verified
    first_pick = next(s for s in report.steps if s.action == "pick-up")
    assert report.failed_step["number"] == first_pick.number
    assert "Cup81 is not where the map said (on CounterTop80)" in report.reason
    assert not_seen(kb, CUP) == [KNOWROB.CounterTop80]
    assert not any(s.action == "place-in" for s in report.steps)
    assert np.linalg.norm(cup[:2] - np.array(far[:2])) < 0.05


def test_an_object_found_elsewhere_is_picked_from_its_new_place():
    moved = (2.30, 1.55, 0.80)  # onto the kitchen table, in view of the counter
    kb, drawer, report, cup = run("(in Cup81 Drawer50)", Faults(moved=[("Cup81", moved)]))
    assert report.status == "success" and report.verified, report.reason
    picks = [s for s in report.steps if s.action == "pick-up"]
    assert picks[0].outcome == "failed" and "not where the map said" in picks[0].message
    assert picks[0].observed["moved_to"][:2] == pytest.approx(moved[:2], abs=0.05)
    assert picks[-1].outcome == "succeeded" and "KitchenTable100" in picks[-1].label
    assert report.replans >= 1
    assert (CUP, IN, DRAWER) in kb.derived
    assert drawer <= 0.02
    assert not_seen(kb, CUP) == []
